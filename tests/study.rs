//! `kind: study`: sampling, statistics, resonance risk and sharding. Sharded runs are separate processes
//! (as a job array runs them); merging them must give byte-identical results to one run.

use gearlab::model::modes::{self, ModeType};
use gearlab::model::{self, Frame, GearParams};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Command;

const RIG: &str = r#"
gear:
  planets: 2
  pressure_angle_deg: 20
  teeth: {sun: 95, planet: 45, ring: 185}
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7}, torsion: {k: 2.54e8}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6}}
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
"#;

fn spec(dir: &Path, name: &str, analyses: &str) -> PathBuf {
    let p = dir.join(format!("{name}.yaml"));
    std::fs::write(&p, format!("title: {name}\n{RIG}analyses:\n{analyses}")).unwrap();
    p
}

fn gearlab(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_gearlab")).args(args).output().unwrap()
}

fn results(dir: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap()
}

fn study(r: &Value) -> &Value {
    &r["analyses"][0]
}

fn mode<'a>(s: &'a Value, label: &str) -> &'a Value {
    s["modes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| format!("{} {}", m["type"].as_str().unwrap(), m["order"]) == label)
        .unwrap_or_else(|| panic!("no mode {label}"))
}

/// The distinct non-zero frequencies of a gear by (type, order), as the study tracks them.
fn tracked(g: &GearParams) -> Vec<(ModeType, usize, f64)> {
    let m = model::build(g);
    let (ms, _) = modes::solve(&m, &m.system(Frame::Fixed, 0.0, true), 1e-6).unwrap();
    let mut out: Vec<(ModeType, usize, f64)> = Vec::new();
    let mut j = 0;
    while j < ms.len() {
        if ms[j].frequency_hz > 0.0 {
            let order = out.iter().filter(|o| o.0 == ms[j].kind).count() + 1;
            out.push((ms[j].kind, order, ms[j].frequency_hz));
        }
        j += ms[j].multiplicity;
    }
    out
}

fn rig(dir: &Path) -> GearParams {
    let p = spec(dir, "probe", "  - {id: m, kind: modal}\n");
    gearlab::plan(&p).unwrap().gear().unwrap().clone()
}

const SHARDED: &str = r#"  - id: u
    kind: study
    vary:
      - {paths: [gear.mesh.sun_planet.k, gear.mesh.ring_planet.k], dist: {lognormal: {median: 1.25e7, cv: 0.2}}}
      - {path: gear.planet.bearing.k, dist: {uniform: [3.0e4, 4.6e4]}}
      - {path: gear.planets, values: [2, 3]}
    samples: 301
    seed: 11
    analysis: {kind: modal, frame: fixed}
    operating_range: {carrier_rpm: [77, 132], harmonics: {mesh: [1, 2], carrier: [1]}}
  - {id: plain, kind: modal}
"#;

#[test]
fn shards_run_as_separate_processes_merge_to_byte_identical_results() {
    let t = tempfile::tempdir().unwrap();
    let s = spec(t.path(), "sharded", SHARDED);
    let whole = t.path().join("whole");
    let run = gearlab(&["run", s.to_str().unwrap(), "--out", whole.to_str().unwrap(), "-q"]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let parts = t.path().join("parts");
    let children: Vec<_> = (0..4)
        .map(|k| {
            Command::new(env!("CARGO_BIN_EXE_gearlab"))
                .args(["run", s.to_str().unwrap(), "--shard", &format!("{k}/4"), "--out", parts.to_str().unwrap()])
                .output()
                .unwrap()
        })
        .collect();
    let mut files = Vec::new();
    for c in children {
        assert!(c.status.success(), "{}", String::from_utf8_lossy(&c.stderr));
        files.push(String::from_utf8(c.stdout).unwrap().trim().to_string());
    }
    assert_eq!(files[2], parts.join("part-2-of-4.json").to_str().unwrap());
    let merged = t.path().join("merged");
    // Parts in any order.
    let sp = s.to_str().unwrap();
    let mut args = vec!["merge", merged.to_str().unwrap(), "--spec", sp, "-q"];
    args.extend(files.iter().rev().map(String::as_str));
    let m = gearlab(&args);
    assert!(m.status.success(), "{}", String::from_utf8_lossy(&m.stderr));
    let a = std::fs::read(whole.join("results.json")).unwrap();
    let b = std::fs::read(merged.join("results.json")).unwrap();
    assert!(a == b, "merged results.json differs from the single run");
    assert_eq!(std::fs::read(whole.join("index.html")).unwrap(), std::fs::read(merged.join("index.html")).unwrap());
    let r = results(&whole);
    assert_eq!(study(&r)["cases"], 602);
    // Every grid combination is tracked on its own: two planets have 14 distinct non-zero frequencies.
    let n2 = study(&r)["modes"].as_array().unwrap().iter().filter(|m| m["grid"]["gear.planets"] == 2.0).count();
    assert_eq!(n2, 14);

    // A missing shard and a duplicated shard are errors naming the shards, exit code 2.
    let miss = gearlab(&["merge", t.path().join("x").to_str().unwrap(), "--spec", sp, &files[0], &files[2], &files[3]]);
    assert_eq!(miss.status.code(), Some(2));
    let err = String::from_utf8_lossy(&miss.stderr);
    assert!(err.contains("1 of 4 shards are missing: 1;"), "{err}");
    let dup = gearlab(&[
        "merge",
        t.path().join("x").to_str().unwrap(),
        "--spec",
        sp,
        &files[0],
        &files[1],
        &files[1],
        &files[2],
        &files[3],
    ]);
    assert_eq!(dup.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&dup.stderr).contains("shard 1/4 is given twice"),
        "{}",
        String::from_utf8_lossy(&dup.stderr)
    );
    assert!(!t.path().join("x").exists(), "a failed merge wrote a report");

    // Parts of different shard counts do not mix.
    let other =
        gearlab(&["run", s.to_str().unwrap(), "--shard", "0/2", "--out", t.path().join("p2").to_str().unwrap()]);
    assert!(other.status.success());
    let other_file = String::from_utf8(other.stdout).unwrap().trim().to_string();
    let mix = gearlab(&["merge", t.path().join("x").to_str().unwrap(), "--spec", sp, &files[0], &other_file]);
    assert_eq!(mix.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&mix.stderr).contains("parts of one run only"));

    // Forged parts are refused, naming the part file, and no report is written: fabricated frequencies,
    // non-finite ones, a case that belongs to another shard, parameters the seeded design does not give,
    // an empty parameter list.
    let x = t.path().join("x");
    let original = std::fs::read_to_string(&files[1]).unwrap();
    let part: serde_json::Value = serde_json::from_str(&original).unwrap();
    let forge = |what: &str, f: &dyn Fn(&mut serde_json::Value)| {
        let mut p = part.clone();
        f(&mut p["analyses"]["u"]["cases"]);
        std::fs::write(&files[1], serde_json::to_string(&p).unwrap()).unwrap();
        let mut args = vec!["merge", x.to_str().unwrap(), "--spec", sp];
        args.extend(files.iter().map(String::as_str));
        let o = gearlab(&args);
        let err = String::from_utf8_lossy(&o.stderr).to_string();
        assert_eq!(o.status.code(), Some(2), "{what}: {err}");
        assert!(err.contains(&files[1]) && !err.contains("panicked"), "{what}: {err}");
        assert!(!x.exists(), "{what}: a forged part gave a report");
        err
    };
    let e = forge("355 Hz everywhere", &|c| {
        for case in c.as_array_mut().unwrap() {
            for m in case[2].as_array_mut().unwrap() {
                m[1] = serde_json::json!(355.0);
            }
        }
    });
    assert!(e.contains("differ from the model") || e.contains("ascending"), "{e}");
    let e = forge("1e308", &|c| c[0][2][0][1] = serde_json::json!(-1e308));
    assert!(e.contains("is not a natural frequency"), "{e}");
    let e = forge("foreign case", &|c| c[0][0] = serde_json::json!(0));
    assert!(e.contains("is not case 1 of shard 1/4"), "{e}");
    let e = forge("other parameters", &|c| c[0][1][0] = serde_json::json!(1.0e7));
    assert!(e.contains("not the ones the seeded design gives"), "{e}");
    let e = forge("params: []", &|c| c[0][1] = serde_json::json!([]));
    assert!(e.contains("not the ones the seeded design gives"), "{e}");
    let e = forge("missing cases", &|c| {
        c.as_array_mut().unwrap().pop();
    });
    assert!(e.contains("shard 1 of 4 has"), "{e}");
    std::fs::write(&files[1], &original).unwrap();
    // A part whose `spec` field names another spec (with that spec's hash) is refused: merge reads only the
    // spec it is given.
    let other_spec = spec(t.path(), "other", &SHARDED.replace("seed: 11", "seed: 99"));
    let mut p = part.clone();
    p["spec"] = serde_json::json!(other_spec.to_str().unwrap());
    p["spec_sha256"] = serde_json::json!(gearlab::spec_hash(&std::fs::read_to_string(&other_spec).unwrap()));
    std::fs::write(&files[1], serde_json::to_string(&p).unwrap()).unwrap();
    let mut args = vec!["merge", x.to_str().unwrap(), "--spec", sp];
    args.extend(files.iter().map(String::as_str));
    let o = gearlab(&args);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("is a partial result of another spec"));
    std::fs::write(&files[1], &original).unwrap();
    // A forged shard count is refused at once, without enumerating it.
    let mut p = part.clone();
    p["of"] = serde_json::json!(1_000_000_000_000u64);
    std::fs::write(&files[1], serde_json::to_string(&p).unwrap()).unwrap();
    let o = gearlab(&["merge", x.to_str().unwrap(), "--spec", sp, &files[1]]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("999999999999 of 1000000000000 shards are missing"));
    std::fs::write(&files[1], &original).unwrap();
    // Merging into the folder that holds the parts is refused and the parts survive.
    let mut args = vec!["merge", parts.to_str().unwrap(), "--spec", sp];
    args.extend(files.iter().map(String::as_str));
    let o = gearlab(&args);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("gearlab did not write"),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(files.iter().all(|f| std::path::Path::new(f).exists()));
    // `--shard` never overwrites a file gearlab did not write.
    std::fs::write(parts.join("part-3-of-4.json"), "my notes").unwrap();
    let o = gearlab(&["run", sp, "--shard", "3/4", "--out", parts.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert_eq!(std::fs::read_to_string(parts.join("part-3-of-4.json")).unwrap(), "my notes");

    // A spec edited after the shards ran is refused.
    std::fs::write(&s, std::fs::read_to_string(&s).unwrap().replace("seed: 11", "seed: 12")).unwrap();
    let mut args = vec!["merge", x.to_str().unwrap(), "--spec", sp];
    args.extend(files.iter().map(String::as_str));
    let changed = gearlab(&args);
    assert_eq!(changed.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&changed.stderr).contains("is a partial result of another spec"));

    // Bad shard arguments.
    for bad in ["4/4", "1", "a/b", "0/0"] {
        let o = gearlab(&["run", s.to_str().unwrap(), "--shard", bad]);
        assert_eq!(o.status.code(), Some(2), "{bad}");
        assert!(String::from_utf8_lossy(&o.stderr).contains("expected K/N"), "{bad}");
    }
}

fn type_7(sorted: &[f64], p: f64) -> f64 {
    let h = (sorted.len() - 1) as f64 * p;
    let lo = h.floor() as usize;
    if lo + 1 < sorted.len() {
        sorted[lo] + (h - lo as f64) * (sorted[lo + 1] - sorted[lo])
    } else {
        sorted[lo]
    }
}

#[test]
fn statistics_follow_from_the_cases_and_the_median_of_a_monotone_mode_is_the_mode_at_the_median() {
    let t = tempfile::tempdir().unwrap();
    let s = spec(
        t.path(),
        "stats",
        "  - id: u\n    kind: study\n    vary:\n      - {path: gear.planet.bearing.k, dist: {uniform: [3.0e4, 4.6e4]}}\n    samples: 2001\n    seed: 3\n    analysis: {kind: modal}\n    write_samples: true\n",
    );
    let out = t.path().join("out");
    assert!(gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]).status.success());
    let r = results(&out);
    let st = study(&r);
    let csv = std::fs::read_to_string(out.join("files/u/study/samples.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let rows: Vec<Vec<f64>> = lines.map(|l| l.split(',').map(|c| c.parse().unwrap()).collect()).collect();
    assert_eq!(rows.len(), 2001);
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap_or_else(|| panic!("no column {name}"));
    let k: Vec<f64> = rows.iter().map(|r| r[col("gear.planet.bearing.k")]).collect();
    // Uniform draws: inside the bounds, mean within 4σ of the middle (σ = width/√12/√n).
    assert!(k.iter().all(|&v| (3.0e4..4.6e4).contains(&v)));
    let mean_k = k.iter().sum::<f64>() / k.len() as f64;
    assert!((mean_k - 3.8e4).abs() < 4.0 * 1.6e4 / 12f64.sqrt() / (2001f64).sqrt(), "{mean_k}");
    let f: Vec<f64> = rows.iter().map(|r| r[col("rotational 1 (Hz)")]).collect();
    let m = mode(st, "rotational 1");
    let n = f.len() as f64;
    let mean = f.iter().sum::<f64>() / n;
    let sd = (f.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    let mut sorted = f.clone();
    sorted.sort_by(f64::total_cmp);
    for (key, want) in [
        ("mean_hz", mean),
        ("std_hz", sd),
        ("q05_hz", type_7(&sorted, 0.05)),
        ("q50_hz", type_7(&sorted, 0.5)),
        ("q95_hz", type_7(&sorted, 0.95)),
    ] {
        let got = m[key].as_f64().unwrap();
        assert!((got - want).abs() <= 1e-12 * want.abs(), "{key}: {got} vs {want}");
    }
    // The rotational 1 frequency rises monotonically with k_p, so its median (the 1001st of 2001 values)
    // is exactly the frequency of the gear at the median k_p.
    let mut ks = k.clone();
    ks.sort_by(f64::total_cmp);
    let mut g = rig(t.path());
    g.set("gear.planet.bearing.k", ks[1000]).unwrap();
    let at_median = tracked(&g).into_iter().find(|m| m.0 == ModeType::Rotational && m.1 == 1).unwrap().2;
    let q50 = m["q50_hz"].as_f64().unwrap();
    assert!((q50 - at_median).abs() <= 1e-9 * at_median, "{q50} vs {at_median}");
    // Influence: ρ = 1 for a monotone dependence (ties aside), share 100 %.
    let infl = st["influence"].as_array().unwrap().iter().find(|i| i["mode"] == "rotational 1").unwrap();
    assert!((infl["value"].as_f64().unwrap() - 1.0).abs() < 1e-12, "{infl}");
    // The ring-dominated translational 3 does not depend on k_p at all: ρ is 0, not rank noise.
    let flat = st["influence"].as_array().unwrap().iter().find(|i| i["mode"] == "translational 3").unwrap();
    assert_eq!(flat["value"].as_f64().unwrap(), 0.0, "{flat}");
}

#[test]
fn lognormal_draws_have_the_asked_median_and_cv() {
    let t = tempfile::tempdir().unwrap();
    let s = spec(
        t.path(),
        "lognormal",
        "  - id: u\n    kind: study\n    vary:\n      - {path: gear.mesh.sun_planet.k, dist: {lognormal: {median: 1.25e7, cv: 0.2}}}\n    samples: 20000\n    seed: 5\n    analysis: {kind: modal}\n    write_samples: true\n",
    );
    let out = t.path().join("out");
    assert!(gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]).status.success());
    let csv = std::fs::read_to_string(out.join("files/u/study/samples.csv")).unwrap();
    let mut k: Vec<f64> = csv.lines().skip(1).map(|l| l.split(',').nth(1).unwrap().parse().unwrap()).collect();
    let n = k.len() as f64;
    let mean = k.iter().sum::<f64>() / n;
    let sd = (k.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0)).sqrt();
    k.sort_by(f64::total_cmp);
    // Sampling error of the median ≈ 1.25·σ/√n ≈ 0.18 %, of the cv ≈ 0.5 %·cv: 1 % and 3 % are > 5σ.
    assert!((type_7(&k, 0.5) / 1.25e7 - 1.0).abs() < 0.01, "median {}", type_7(&k, 0.5));
    assert!((sd / mean / 0.2 - 1.0).abs() < 0.03, "cv {}", sd / mean);
}

#[test]
fn resonance_probability_matches_the_analytic_fraction_of_the_parameter_range() {
    // 1× carrier over 1000–2000 rpm sweeps 16.7–33.3 Hz; rotational 1 (≈31–38 Hz) is within ±5 % of it
    // somewhere iff f·0.95 ≤ 33.33 Hz. f rises with k_p, so the probability is the fraction of the
    // uniform k_p range below the k* where f(k*) = 33.33/0.95 Hz.
    let t = tempfile::tempdir().unwrap();
    let s = spec(
        t.path(),
        "risk",
        "  - id: u\n    kind: study\n    vary:\n      - {path: gear.planet.bearing.k, dist: {uniform: [3.0e4, 4.6e4]}}\n    samples: 20000\n    seed: 9\n    analysis: {kind: modal}\n    operating_range: {carrier_rpm: [1000, 2000], harmonics: {carrier: [1]}}\n",
    );
    let out = t.path().join("out");
    assert!(gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]).status.success());
    let r = results(&out);
    let risk = study(&r)["resonance"].as_array().unwrap().iter().find(|x| x["mode"] == "rotational 1").unwrap().clone();
    let target = 2000.0 / 60.0 / 0.95;
    let mut g = rig(t.path());
    let f_at = |g: &mut GearParams, k: f64| {
        g.set("gear.planet.bearing.k", k).unwrap();
        tracked(g).into_iter().find(|m| m.0 == ModeType::Rotational && m.1 == 1).unwrap().2
    };
    let (mut lo, mut hi) = (3.0e4, 4.6e4);
    assert!(f_at(&mut g, lo) < target && f_at(&mut g, hi) > target);
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if f_at(&mut g, mid) < target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let p = (lo - 3.0e4) / 1.6e4;
    let got = risk["probability"].as_f64().unwrap();
    let sigma = (p * (1.0 - p) / 20000.0).sqrt();
    assert!((got - p).abs() < 4.0 * sigma, "probability {got} vs analytic {p} (σ {sigma})");
    // The most likely speed is where 1× carrier meets the lowest frequencies: the top of the range.
    assert!(risk["worst_rpm"].as_f64().unwrap() > 1900.0, "{risk}");
}

#[test]
fn a_pure_grid_gives_each_grid_point_its_exact_modal_frequencies() {
    let t = tempfile::tempdir().unwrap();
    let s = spec(t.path(), "grid", "  - id: u\n    kind: study\n    vary:\n      - {path: gear.planets, values: [3, 4, 5]}\n    analysis: {kind: modal}\n");
    let out = t.path().join("out");
    assert!(gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]).status.success());
    let r = results(&out);
    let st = study(&r);
    assert_eq!(st["cases"], 3);
    for n in [3usize, 4, 5] {
        let mut g = rig(t.path());
        g.set("gear.planets", n as f64).unwrap();
        let want = tracked(&g);
        let got: Vec<&Value> =
            st["modes"].as_array().unwrap().iter().filter(|m| m["grid"]["gear.planets"] == n as f64).collect();
        assert_eq!(got.len(), want.len(), "N = {n}");
        for (kind, order, f) in want {
            let m = got.iter().find(|m| m["type"] == serde_json::json!(kind) && m["order"] == order).unwrap();
            for key in ["mean_hz", "q05_hz", "q50_hz", "q95_hz", "nominal_hz"] {
                assert!((m[key].as_f64().unwrap() - f).abs() <= 1e-12 * f, "N = {n} {kind:?} {order} {key}");
            }
            assert_eq!(m["std_hz"], 0.0);
        }
    }
}

#[test]
fn the_shipped_uncertainty_study_cannot_explain_the_355_hz_resonance() {
    // With ±20 % on the mesh and planet bearing stiffnesses the rig's modes near the mesh frequency
    // (298.7 and 310.8 Hz) barely move; the 1× mesh line (237–407 Hz over 77–132 rpm) crosses both in
    // every case, and no mode comes within ±5 % of 355 Hz.
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("u");
    assert!(gearlab(&["run", "specs/test-rig-uncertainty.yaml", "--out", out.to_str().unwrap(), "-q"])
        .status
        .success());
    let r = results(&out);
    let st = study(&r);
    assert_eq!(st["samples"], 20000);
    assert_eq!(st["observed"][0]["explained"], false);
    assert_eq!(st["observed"][0]["nearest_mode"], "translational 7");
    let risk = |m: &str, h: &str| {
        st["resonance"].as_array().unwrap().iter().find(|x| x["mode"] == m && x["harmonic"] == h).unwrap()
            ["probability"]
            .as_f64()
            .unwrap()
    };
    assert_eq!(risk("translational 6", "1× mesh"), 1.0);
    assert_eq!(risk("translational 7", "1× mesh"), 1.0);
    assert_eq!(risk("rotational 3", "2× mesh"), 0.0);
    // The nominal column is the thesis's Table 4-7 (to its printed 0.1 Hz).
    for (label, hz) in [("translational 6", 298.7), ("translational 7", 310.8), ("rotational 3", 959.7)] {
        assert!((mode(st, label)["nominal_hz"].as_f64().unwrap() - hz).abs() < 0.05, "{label}");
    }
}

const CAMPBELL: &str = r#"  - id: c
    kind: study
    vary:
      - {path: gear.planet.bearing.k, values: [3.82e4, 6.0e4]}
    analysis: {kind: campbell, speed_rpm: {from: 0, to: 1500, points: 61}}
    operating_range: {carrier_rpm: [50, 1400], harmonics: {mesh: [1], carrier: [2]}}
  - id: cb
    kind: campbell
    speeds_rpm: {from: 0, to: 1500, points: 61}
    excitations: {mesh_harmonics: [1], carrier_orders: [2]}
"#;

#[test]
fn a_campbell_study_finds_the_critical_speeds_the_campbell_analysis_finds() {
    // A pure grid of two planet-bearing stiffnesses, the first the spec's own: the study's critical speeds
    // of that grid point (one case, so every quantile is the speed) are the first crossings in the
    // operating range that the `campbell` analysis of the same gear, swept over the same speeds, lists.
    let t = tempfile::tempdir().unwrap();
    let s = spec(t.path(), "campbell", CAMPBELL);
    let out = t.path().join("out");
    let run = gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let r = results(&out);
    let st = study(&r);
    let cb = &r["analyses"][1];
    assert_eq!(st["campbell_speeds_rpm"].as_array().unwrap().len(), 61);
    let crit: Vec<&Value> = st["critical_speeds"]
        .as_array()
        .unwrap()
        .iter()
        .filter(|c| c["grid"]["gear.planet.bearing.k"] == 3.82e4)
        .collect();
    assert!(crit.len() >= 5, "{crit:?}");
    let crossings = cb["crossings"].as_array().unwrap();
    for c in &crit {
        let speed = c["q50_rpm"].as_f64().unwrap();
        assert_eq!(c["samples"], 1);
        assert_eq!(c["q05_rpm"], c["q95_rpm"]);
        let is_mesh = c["harmonic"].as_str().unwrap().contains("mesh");
        let hit = crossings.iter().any(|x| {
            x["excitation"].as_str().unwrap().contains("mesh") == is_mesh
                && (x["speed_rpm"].as_f64().unwrap() - speed).abs() <= 1e-9 * speed
        });
        assert!(
            hit,
            "the study's critical speed {speed} rpm ({}, {}) is not a crossing of the campbell analysis",
            c["mode"], c["harmonic"]
        );
    }
    // And every crossing of the analysis inside the range is the first of its branch there, or a later one.
    let inside = crossings
        .iter()
        .filter(|x| {
            (50.0..=1400.0).contains(&x["speed_rpm"].as_f64().unwrap()) && x["frequency_hz"].as_f64().unwrap() > 0.0
        })
        .count();
    assert!(inside >= crit.len(), "{inside} crossings in the range, {} critical speeds", crit.len());
    // Stiffer planet bearings raise the lowest rotational branch, so twice the carrier speed meets it later.
    let first = |k: f64, mode: &str| {
        st["critical_speeds"]
            .as_array()
            .unwrap()
            .iter()
            .find(|c| c["grid"]["gear.planet.bearing.k"] == k && c["mode"] == mode && c["harmonic"] == "2× carrier")
            .map(|c| c["q50_rpm"].as_f64().unwrap())
    };
    let (a, b) = (first(3.82e4, "rotational 1"), first(6.0e4, "rotational 1"));
    assert!(a.is_some() && b.is_some() && b > a, "{a:?} {b:?}");
}

#[test]
fn a_sharded_campbell_study_merges_to_the_single_run() {
    let t = tempfile::tempdir().unwrap();
    let s = spec(
        t.path(),
        "cs",
        r#"  - id: c
    kind: study
    vary:
      - {paths: [gear.mesh.sun_planet.k, gear.mesh.ring_planet.k], dist: {lognormal: {median: 1.25e7, cv: 0.2}}}
    samples: 11
    seed: 3
    analysis: {kind: campbell, speed_rpm: {from: 0, to: 1200, points: 25}}
    operating_range: {carrier_rpm: [77, 1100], harmonics: {mesh: [1, 2]}}
"#,
    );
    let whole = t.path().join("whole");
    assert!(gearlab(&["run", s.to_str().unwrap(), "--out", whole.to_str().unwrap(), "-q"]).status.success());
    let parts = t.path().join("parts");
    let mut files = Vec::new();
    for k in 0..8 {
        let c = gearlab(&["run", s.to_str().unwrap(), "--shard", &format!("{k}/8"), "--out", parts.to_str().unwrap()]);
        assert!(c.status.success(), "{}", String::from_utf8_lossy(&c.stderr));
        files.push(String::from_utf8(c.stdout).unwrap().trim().to_string());
    }
    let merged = t.path().join("merged");
    let mut args = vec!["merge", merged.to_str().unwrap(), "--spec", s.to_str().unwrap(), "-q"];
    args.extend(files.iter().map(String::as_str));
    let m = gearlab(&args);
    assert!(m.status.success(), "{}", String::from_utf8_lossy(&m.stderr));
    assert!(std::fs::read(whole.join("results.json")).unwrap() == std::fs::read(merged.join("results.json")).unwrap());
    let r = results(&whole);
    assert!(!study(&r)["critical_speeds"].as_array().unwrap().is_empty());
}

#[test]
fn the_ten_thousand_sample_campbell_study_of_issue_20_fits_the_default_budget() {
    // 10,000 samples × 200 speeds of the test rig with a Campbell sweep in each case: the budget counts the
    // continued cyclic blocks (≈ 5e11 flops), not a dense eigenproblem per speed (3.5e12, over the 3e12
    // default), so the study is accepted; ten times as many samples are still refused.
    let text = std::fs::read_to_string("specs/test-rig-speed.yaml").unwrap();
    let gear = &text[text.find("gear:").unwrap()..text.find("analyses:").unwrap()];
    let study = "analyses:\n  - id: s\n    kind: study\n    vary:\n      - {path: gear.planet.bearing.k, dist: {uniform: [3.0e4, 4.6e4]}}\n    samples: 10000\n    seed: 5\n    analysis: {kind: campbell, speed_rpm: {from: 0, to: 2000, points: 200}}\n    operating_range: {carrier_rpm: [20, 2000], harmonics: {mesh: [1]}}\n";
    let spec = format!("title: budget\n{gear}{study}");
    let plan = gearlab::plan_text(Path::new("budget.yaml"), spec.clone(), Default::default());
    assert!(plan.is_ok(), "{:?}", plan.err().map(|e| e.to_string()));
    let dense = spec.replace("samples: 10000", "samples: 100000");
    let err = gearlab::plan_text(Path::new("budget.yaml"), dense, Default::default()).err().expect("over the budget");
    assert!(err.to_string().contains("over the budget"), "{err}");
}

/// The NREL 5 MW gearbox's `train:` block with `analyses`.
fn nrel(dir: &Path, analyses: &str) -> PathBuf {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/specs/nrel-5mw-gearbox.yaml")).unwrap();
    let head = &text[..text.find("\nanalyses:").unwrap()];
    let p = dir.join("nrel.yaml");
    std::fs::write(&p, format!("{head}\nanalyses:\n{analyses}")).unwrap();
    p
}

/// Every stiffness of the NREL train, for one factor on all of them.
const NREL_STIFFNESSES: &str = "[train.stages.low_speed.carrier.bearing.k, train.stages.low_speed.ring.bearing.k, train.stages.low_speed.ring.torsion.k, train.stages.low_speed.planet.bearing.kx, train.stages.low_speed.planet.bearing.ky, train.stages.low_speed.mesh.sun_planet.k, train.stages.low_speed.mesh.ring_planet.k, train.stages.intermediate.carrier.bearing.k, train.stages.intermediate.ring.bearing.k, train.stages.intermediate.ring.torsion.k, train.stages.intermediate.planet.bearing.kx, train.stages.intermediate.planet.bearing.ky, train.stages.intermediate.mesh.sun_planet.k, train.stages.intermediate.mesh.ring_planet.k, train.stages.high_speed.mesh.k, train.stages.high_speed.wheel.bearing.kx, train.stages.high_speed.wheel.bearing.ky, train.stages.high_speed.pinion.bearing.kx, train.stages.high_speed.pinion.bearing.ky, train.shafts.main_shaft.k, train.shafts.low_speed_shaft.k, train.shafts.intermediate_shaft.k, train.shafts.high_speed_shaft.k]";

#[test]
fn a_train_study_scaling_every_stiffness_moves_every_mode_by_its_square_root() {
    // K → s·K with M unchanged (and no damping) gives ω → √s·ω for every mode: the exact answer.
    let dir = tempfile::tempdir().unwrap();
    let analyses = format!(
        "  - {{id: modes, kind: train_modal}}\n  - id: stiffer\n    kind: study\n    vary:\n      - {{label: all stiffnesses, scale: true, values: [1.3], paths: {NREL_STIFFNESSES}}}\n    analysis: {{kind: modal}}\n"
    );
    let spec = nrel(dir.path(), &analyses);
    let out = dir.path().join("out");
    let o = gearlab(&["run", spec.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r = results(&out);
    let modal: Vec<f64> = r["analyses"][0]["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["frequency_hz"].as_f64().unwrap())
        .filter(|f| *f > 0.0)
        .collect();
    let s = &r["analyses"][1];
    assert_eq!(s["parameters"][0]["nominal"], 1.0, "a factor's nominal is 1");
    let studied = s["modes"].as_array().unwrap();
    assert!(studied.len() >= 25, "{} distinct modes", studied.len());
    for m in studied {
        let f = m["q50_hz"].as_f64().unwrap();
        let want =
            modal.iter().map(|x| x * 1.3f64.sqrt()).min_by(|a, b| (a - f).abs().total_cmp(&(b - f).abs())).unwrap();
        assert!((f - want).abs() <= 1e-9 * want, "{}: {f} Hz, want √1.3 × a modal frequency = {want}", m["type"]);
        assert_eq!(m["nominal_hz"].as_f64().unwrap(), f, "the grid value is the nominal case");
        // A confined mode names its stage; a rotational one none.
        assert_eq!(m.get("stage").is_some(), m["type"] == "translational", "{m}");
    }
}

#[test]
fn a_stage_mesh_carries_no_resonance_risk_for_a_mode_confined_to_another_stage() {
    let dir = tempfile::tempdir().unwrap();
    let analyses = format!(
        "  - id: s\n    kind: study\n    samples: 60\n    vary:\n      - {{scale: true, dist: {{uniform: [0.8, 1.2]}}, paths: {NREL_STIFFNESSES}}}\n    analysis: {{kind: modal}}\n    operating_range: {{input_rpm: [6.9, 12.1], harmonics: {{mesh: [1, 2, 3, 4, 5, 6]}}}}\n    margin: 0.2\n"
    );
    let spec = nrel(dir.path(), &analyses);
    let out = dir.path().join("out");
    let o = gearlab(&["run", spec.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r = results(&out);
    let s = &r["analyses"][0];
    let stages = ["low_speed", "intermediate", "high_speed"];
    let (mut confined, mut whole) = (0, 0);
    for risk in s["resonance"].as_array().unwrap() {
        let (mode, harmonic) = (risk["mode"].as_str().unwrap(), risk["harmonic"].as_str().unwrap());
        let of = |t: &str| stages.iter().find(|st| t.split(' ').any(|w| w == **st)).copied();
        match of(mode) {
            Some(st) => {
                confined += 1;
                assert_eq!(of(harmonic), Some(st), "{mode} is confined to {st}; {harmonic} cannot reach it");
            }
            None => whole += 1,
        }
    }
    assert!(confined > 0 && whole > 0, "both kinds of mode meet a harmonic here ({confined}, {whole})");
    // Harmonics of every stage's mesh.
    let names: Vec<&str> = s["any_mode"].as_array().unwrap().iter().map(|a| a["harmonic"].as_str().unwrap()).collect();
    for st in stages {
        assert!(names.iter().any(|n| n.contains(st)), "{st} in {names:?}");
    }
}

#[test]
fn a_single_stage_kind_runs_on_one_stage_of_a_train_with_the_rest_held() {
    let dir = tempfile::tempdir().unwrap();
    let spec =
        nrel(dir.path(), "  - {id: train, kind: train_modal}\n  - {id: alone, kind: modal, stage: intermediate}\n");
    let out = dir.path().join("out");
    let o = gearlab(&["run", spec.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let r = results(&out);
    let freqs = |a: &Value, ty: &str, stage: Option<&str>| -> Vec<f64> {
        a["modes"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|m| m["type"] == ty && stage.is_none_or(|s| m["stage"] == s))
            .map(|m| m["frequency_hz"].as_f64().unwrap())
            .collect()
    };
    // Shafts couple only rotations: the stage's translational modes are the train's, to rounding.
    let (train, alone) = (
        freqs(&r["analyses"][0], "translational", Some("intermediate")),
        freqs(&r["analyses"][1], "translational", None),
    );
    assert_eq!(train.len(), alone.len());
    assert!(!alone.is_empty());
    for (a, b) in alone.iter().zip(&train) {
        assert!((a - b).abs() <= 1e-9 * a, "{a} vs {b}");
    }
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(html.contains("On stage `intermediate` of the train alone"), "the report says what it ran on");
}

#[test]
fn a_ten_thousand_speed_train_campbell_fits_the_default_budget() {
    // Issue #36: Campbell of 10,000 speeds of the three-stage train, within the default 1 GiB.
    let dir = tempfile::tempdir().unwrap();
    let spec = nrel(dir.path(), "  - {id: c, kind: train_campbell, speeds_rpm: {from: 0, to: 12.1, points: 10000}}\n");
    let o = gearlab(&["validate", spec.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}
