//! Speed-dependent analyses against the thesis's statements (chapter 3.4, 4.7–4.9) and
//! `shared/notes/conventions.md`, on the shipped specs `campbell-four-planet` and `test-rig-speed`.

use gearlab::model::modes::{self, ModeType};
use gearlab::model::{self, Frame};
use serde_json::Value;
use std::path::Path;

fn run(spec: &Path) -> Value {
    let plan = gearlab::plan(spec).expect("valid spec");
    let r = gearlab::execute(&plan);
    for a in &r.analyses {
        assert!(a.result.is_ok(), "{}: {:?}", a.id, a.result.as_ref().err());
    }
    r.results_json()
}

fn analysis(r: &Value, id: &str) -> Value {
    r["analyses"].as_array().unwrap().iter().find(|a| a["id"] == id).unwrap().clone()
}

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

#[test]
fn four_planet_campbell_splits_every_translational_pair_and_nothing_else() {
    let r = run(Path::new("specs/campbell-four-planet.yaml"));
    let c = analysis(&r, "campbell");
    let splits = c["splits"].as_array().unwrap();
    // Lin & Parker N = 4: six translational pairs; the planet modes have multiplicity N − 3 = 1.
    assert_eq!(splits.len(), 6);
    assert!(splits.iter().all(|s| s["type"] == "translational"));
    // Section 3.4.3 / figure 3-21: 727.3 Hz becomes 711.9 and 742.6 Hz at 1000 rpm.
    let table = c["table"].as_array().unwrap();
    let at = |rpm: f64| {
        table.iter().find(|t| t["speed_rpm"].as_f64().unwrap() == rpm).map(|t| f64s(&t["frequencies_hz"])).unwrap()
    };
    let f1000 = at(1000.0);
    let b = splits[0]["branches"].as_array().unwrap().iter().map(|x| x.as_u64().unwrap() as usize).collect::<Vec<_>>();
    assert!((splits[0]["frequency_hz_at_start"].as_f64().unwrap() - 727.3).abs() < 0.05);
    let mut pair = [f1000[b[0]], f1000[b[1]]];
    pair.sort_by(f64::total_cmp);
    assert!((pair[0] - 711.9).abs() < 0.05 && (pair[1] - 742.6).abs() < 0.05, "{pair:?}");
    // Rotational and planet modes do not split and change only slightly: at most about 0.02 % at
    // 2000 rpm, 0.13 % at 5000 rpm and 2 % at 20000 rpm (the numbers the report states).
    let branches = c["branches"].as_array().unwrap();
    for (rpm, bound) in [(2000.0, 0.025), (5000.0, 0.135), (20000.0, 2.05)] {
        let f = at(rpm);
        let worst = branches
            .iter()
            .enumerate()
            .filter(|(_, br)| br["type"] != "translational" && br["frequency_hz_at_start"].as_f64().unwrap() > 0.0)
            .map(|(i, br)| {
                100.0
                    * ((f[i] - br["frequency_hz_at_start"].as_f64().unwrap())
                        / br["frequency_hz_at_start"].as_f64().unwrap())
                    .abs()
            })
            .fold(0.0f64, f64::max);
        assert!(worst < bound && worst > 0.5 * bound, "{rpm} rpm: largest change {worst} %");
    }
}

#[test]
fn test_rig_statements_of_chapter_4() {
    let r = run(Path::new("specs/test-rig-speed.yaml"));
    // At 0 rpm the rotating frame equals the fixed frame (to 1e-9 relative).
    let frames = analysis(&r, "frames");
    for m in frames["modes"].as_array().unwrap() {
        let f0 = m["fixed_hz"].as_f64().unwrap();
        let rot0 = m["rotating"][0]["frequency_hz"].as_f64().unwrap();
        assert!((f0 - rot0).abs() <= 1e-9 * f0.max(1.0), "{f0} vs {rot0}");
    }
    // The 162.5/162.9 Hz pair splits apart with speed (figure 4-20).
    let camp = analysis(&r, "campbell-zoom");
    let s = &camp["splits"].as_array().unwrap()[0];
    assert!((s["frequency_hz_at_start"].as_f64().unwrap() - 162.5).abs() < 0.05);
    assert!(s["split_hz"].as_f64().unwrap() > 10.0);
    // Sun receptance (figures 4-18): the peak near 105.7 Hz moves down by about 4–5 Hz at 500 rpm and the
    // one near 113.7 Hz moves up.
    let frf = analysis(&r, "receptances");
    let sun = frf["curves"].as_array().unwrap().iter().find(|c| c["label"] == "sun.x").unwrap();
    let peaks = |k: usize| f64s(&sun["speeds"][k]["peaks_hz"]);
    let near = |p: &[f64], f: f64| p.iter().copied().min_by(|a, b| (a - f).abs().total_cmp(&(b - f).abs())).unwrap();
    let (a0, b0) = (near(&peaks(0), 105.7), near(&peaks(0), 113.7));
    let (a1, b1) = (near(&peaks(1), 101.0), near(&peaks(1), 118.0));
    assert!((a0 - 105.7).abs() < 1.0 && (b0 - 113.7).abs() < 0.5, "{a0} {b0}");
    assert!(a0 - a1 > 3.5 && a0 - a1 < 5.5, "moved down by {}", a0 - a1);
    assert!(b1 > b0 + 1.0, "{b0} → {b1}");
    // Modal damping of the modes above 900 Hz is constant with speed to 1 % (figure 4-14).
    let damping = analysis(&r, "damping");
    for m in damping["modes"].as_array().unwrap() {
        if m["frequency_hz_at_0"].as_f64().unwrap() > 900.0 {
            let z = f64s(&m["damping_ratio"]);
            for x in &z {
                assert!((x - z[0]).abs() <= 0.01 * z[0], "{z:?}");
            }
        }
    }
}

#[test]
fn the_thesis_stability_claim_is_false_in_its_own_model() {
    // conventions.md: the rigid-body mode becomes a real divergent pole s ≈ +0.3·Ω for every Ω > 0
    // (+17.6 s⁻¹ at 500 rpm, +60.2 at 2000), all oscillatory poles stay stable to 2000 rpm, and the first
    // oscillatory crossing is near 2840 rpm.
    let r = run(Path::new("specs/test-rig-speed.yaml"));
    let p = analysis(&r, "poles");
    let unstable = p["unstable"].as_array().unwrap();
    let speeds: Vec<f64> = unstable.iter().map(|u| u["speed_rpm"].as_f64().unwrap()).collect();
    assert_eq!(speeds, vec![500.0, 1000.0, 1500.0, 2000.0]);
    for u in unstable {
        assert_eq!(u["kind"], "divergence (real pole)");
        assert_eq!(u["mode_type"], "rotational");
        let om = u["speed_rpm"].as_f64().unwrap() * std::f64::consts::TAU / 60.0;
        let re = u["pole"][0].as_f64().unwrap();
        assert!(re / om > 0.25 && re / om < 0.36, "{re} at {om}");
        assert_eq!(u["pole"][1].as_f64().unwrap(), 0.0);
    }
    assert!((unstable[0]["pole"][0].as_f64().unwrap() - 17.6).abs() < 0.05);
    assert!((unstable[3]["pole"][0].as_f64().unwrap() - 60.2).abs() < 0.05);
    let st = &p["stability"];
    let osc = st["first_oscillatory_instability_rpm"].as_f64().unwrap();
    assert!((osc - 2840.0).abs() < 10.0, "{osc}");
    assert!(st["first_divergence_rpm"].as_f64().unwrap() < 10.0);
    // With the centrifugal preload of the pins the divergence disappears over the listed speeds.
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("specs/test-rig-speed.yaml").unwrap();
    assert!(text.contains("\n  centrifugal_preload: false\n"));
    std::fs::write(
        dir.path().join("spec.yaml"),
        text.replace("\n  centrifugal_preload: false\n", "\n  centrifugal_preload: true\n"),
    )
    .unwrap();
    let r = run(&dir.path().join("spec.yaml"));
    let p = analysis(&r, "poles");
    assert!(p["unstable"].as_array().unwrap().is_empty(), "{}", p["unstable"]);
    assert!(p["stability"]["first_divergence_rpm"].as_f64().unwrap() > 2000.0);
}

#[test]
fn crossing_branches_keep_their_identity() {
    // In the two-planet test rig the rotational branch from 34.7 Hz and the translational one from 44.0 Hz
    // cross below 2000 rpm; the 180° symmetry decouples them at every speed, so a correct tracker keeps
    // each branch's type all the way through.
    let plan = gearlab::plan(Path::new("specs/test-rig-speed.yaml")).unwrap();
    let m = model::build(plan.gear().unwrap());
    let speeds: Vec<f64> = (0..=80).map(|i| 25.0 * i as f64).collect();
    let tracked = modes::sweep(&m, Frame::Rotating, &speeds, true, 25.0, &|| {}).unwrap();
    let find = |f: f64| tracked[0].iter().position(|md| (md.frequency_hz - f).abs() < 0.1).unwrap();
    let (rot, tra) = (find(34.67), find(44.05));
    for (k, ms) in tracked.iter().enumerate() {
        assert_eq!(ms[rot].kind, ModeType::Rotational, "{} rpm", speeds[k]);
        assert_eq!(ms[tra].kind, ModeType::Translational, "{} rpm", speeds[k]);
    }
    let last = tracked.last().unwrap();
    assert!(tracked[0][rot].frequency_hz < tracked[0][tra].frequency_hz);
    assert!(last[rot].frequency_hz > last[tra].frequency_hz, "the branches cross");
}

#[test]
fn modal_superposition_receptances_equal_the_direct_solve() {
    // FRFs from one eigen-decomposition per speed (issue "Speed at scale"): every receptance of the test
    // rig at 800 frequencies and five speeds, against a dynamic-stiffness solve per frequency, to 1e-9 of
    // the largest receptance at each frequency.
    let plan = gearlab::plan(Path::new("specs/test-rig-speed.yaml")).unwrap();
    let m = model::build(plan.gear().unwrap());
    let inputs: Vec<usize> = (0..m.n()).collect();
    for rpm in [0.0, 250.0, 500.0, 750.0, 1000.0] {
        let sys = m.system(Frame::Rotating, rpm * std::f64::consts::TAU / 60.0, true);
        let e = gearlab::numerics::ModalReceptance::new(&sys, &inputs)
            .unwrap()
            .expect("viscous damping: the expansion applies");
        let mut worst = 0.0f64;
        for k in 0..800 {
            let w = std::f64::consts::TAU * (1.0 + 399.0 * k as f64 / 799.0);
            let direct = gearlab::numerics::receptance(&sys, w, &inputs).unwrap();
            let modal = e.at(w);
            let scale = direct.iter().flatten().fold(0.0f64, |a, c| a.max(c.norm()));
            for (a, b) in direct.iter().flatten().zip(modal.iter().flatten()) {
                worst = worst.max((a - b).norm() / scale);
            }
        }
        assert!(worst < 1e-9, "{rpm} rpm: {worst:e}");
    }
    // Hysteretic damping has no frequency-independent state matrix: the direct solve stays.
    let mut g = plan.gear().unwrap().clone();
    g.set("gear.mesh.sun_planet.loss_factor", 0.02).unwrap();
    let mh = model::build(&g);
    let sys = mh.system(Frame::Fixed, 0.0, true);
    assert!(gearlab::numerics::ModalReceptance::new(&sys, &inputs).unwrap().is_none());
    // The report says which method gave each speed's receptances.
    let r = run(Path::new("specs/test-rig-speed.yaml"));
    let frf = r["analyses"].as_array().unwrap().iter().find(|a| a["kind"] == "frf").unwrap();
    assert!(frf["method"].as_array().unwrap().iter().all(|m| m == "modal"), "{}", frf["method"]);
}

/// A damped stage with teeth and module, as a `gear:` block's body (indented by `pad`).
fn damped_stage(pad: &str) -> String {
    [
        "planets: 4",
        "pressure_angle_deg: 20",
        "teeth: {sun: 21, planet: 27, ring: 75}",
        "module_mm: 2",
        "carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8, damping_ratio: 0.02}}",
        "ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8, damping_ratio: 0.02}, torsion: {k: 1.0e9}}",
        "sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8, damping_ratio: 0.02}}",
        "planet:  {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8, damping_ratio: 0.02}}",
        "mesh:    {sun_planet: {k: 5.0e8, damping_ratio: 0.05}, ring_planet: {k: 5.0e8, damping_ratio: 0.05}}",
    ]
    .iter()
    .map(|l| format!("{pad}{l}\n"))
    .collect()
}

#[test]
fn damping_vs_speed_of_a_one_stage_train_is_the_stage_s() {
    // The train's input is the carrier (ρ = 1), so its input speed is the stage's carrier speed and its
    // model is the stage model exactly: every tracked frequency, damping ratio and type must agree.
    let dir = tempfile::tempdir().unwrap();
    let analysis = "analyses:\n  - id: d\n    kind: damping_vs_speed\n    speeds_rpm: [0, 3000, 6000, 9000]\n";
    let gear = dir.path().join("gear.yaml");
    std::fs::write(&gear, format!("title: stage\ngear:\n{}{analysis}", damped_stage("  "))).unwrap();
    let train = dir.path().join("train.yaml");
    let block = format!("title: train\ntrain:\n  input: s.carrier\n  output: s.sun\n  stages:\n    - id: s\n      fixed: ring\n      planetary:\n{}", damped_stage("        "));
    std::fs::write(&train, format!("{block}{analysis}")).unwrap();
    let (g, t) = (analysis_of(&run(&gear)), analysis_of(&run(&train)));
    assert_eq!(t["input"], "s.carrier");
    let (gm, tm) = (g["modes"].as_array().unwrap(), t["modes"].as_array().unwrap());
    assert_eq!(gm.len(), tm.len());
    for (a, b) in gm.iter().zip(tm) {
        assert_eq!(a["type"], b["type"], "{a} vs {b}");
        assert_eq!(b.get("stage").is_some(), b["type"] != "rotational", "a confined mode names its stage: {b}");
    }
    // The poles at each speed, sorted by frequency: the stage's sweep solves cyclic blocks, the train's the
    // dense problem, so a split pair may be tracked the other way round; the poles are the same to rounding
    // (the near-rigid-body ones below 1 Hz excepted, which rounding moves in either solver).
    let poles = |modes: &[Value], s: usize| -> Vec<(f64, f64)> {
        let mut v: Vec<(f64, f64)> = modes
            .iter()
            .map(|m| (m["frequencies_hz"][s].as_f64().unwrap_or(0.0), m["damping_ratio"][s].as_f64().unwrap_or(0.0)))
            .filter(|p| p.0 >= 1.0)
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v
    };
    let mut damped = 0;
    for s in 0..4 {
        let (a, b) = (poles(gm, s), poles(tm, s));
        assert_eq!(a.len(), b.len(), "speed {s}");
        for (x, y) in a.iter().zip(&b) {
            assert!((x.0 - y.0).abs() <= 1e-9 * x.0, "speed {s}: {} vs {} Hz", x.0, y.0);
            assert!((x.1 - y.1).abs() <= 1e-9 * x.1.abs().max(1e-3), "speed {s}: ζ {} vs {}", x.1, y.1);
            damped += usize::from(y.1 > 1e-3);
        }
    }
    assert!(damped > 20, "the modes are damped ({damped})");
}

fn analysis_of(r: &Value) -> Value {
    r["analyses"][0].clone()
}
