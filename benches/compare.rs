//! `cargo bench --bench compare`: gearlab's heavy paths beside the same work in numpy/scipy, in one run.
//!
//! Workloads (issue #7): 1. Campbell sweep of the Lin & Parker gear with N = 6 (27 DOF, state size 54) over
//! 10,000 speeds, eigenvalues only and with eigenvectors + mode-type classification + tracking;
//! 2. 10,000 undamped symmetric modal solves of the same gear; 3. PCA of 4 × 96,000 samples at 1 Hz
//! resolution; 4. receptance pole placement with 2 and 4 actuators on the test rig; 5. `gearlab publish`
//! of every shipped spec: wall time and peak memory; 6. the Python package's overhead; 7. the test rig's
//! FRF by modal superposition against numpy's solve per frequency; 8. a design study with a Campbell sweep
//! inside each case.
//!
//! gearlab runs on one thread first (rayon and faer pinned to one), then on all cores for workload 1. The
//! peer, `bench/peer.py`, gets the same matrices through `target/bench/inputs.json` and runs with
//! OPENBLAS_NUM_THREADS=1 (two BLAS threads on two cores make numpy's small eigensolves far slower, which
//! would flatter gearlab). The table goes to stdout and `bench/RESULTS.md`. Nothing here is asserted.

use gearlab::model::control::{self, ControlLoop, Gains};
use gearlab::model::{self, modes, BodyId, Dir, Frame, GearModel};
use gearlab::numerics::{self, spectral::Welch, C64};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

const SPEEDS: usize = 10_000;
const MODAL_REPS: usize = 10_000;

fn time<T>(reps: usize, mut f: impl FnMut() -> T) -> (f64, T) {
    // Best of `reps` runs (the first also warms caches).
    let mut best = f64::INFINITY;
    let mut out = None;
    for _ in 0..reps {
        let t = Instant::now();
        let r = f();
        best = best.min(t.elapsed().as_secs_f64());
        out = Some(r);
    }
    (best, out.expect("reps ≥ 1"))
}

fn mat_json(m: &faer::Mat<f64>) -> Value {
    json!((0..m.nrows()).map(|i| (0..m.ncols()).map(|j| m[(i, j)]).collect::<Vec<_>>()).collect::<Vec<_>>())
}

fn six_planets() -> GearModel {
    let mut g =
        gearlab::plan(Path::new("specs/lin-parker-1999.yaml")).expect("shipped spec").gear().expect("a gear").clone();
    g.set("gear.planets", 6.0).expect("settable");
    model::build(&g)
}

fn speeds() -> Vec<f64> {
    (0..SPEEDS).map(|i| 10_000.0 * i as f64 / (SPEEDS - 1) as f64).collect()
}

fn campbell_eigenvalues(m: &GearModel, rpm: &[f64]) -> Vec<Vec<f64>> {
    use rayon::prelude::*;
    let omegas: Vec<f64> = rpm.iter().map(|r| r * std::f64::consts::TAU / 60.0).collect();
    model::cyclic::eigenvalue_sweep(m, Frame::Rotating, &omegas, true)
        .expect("converges")
        .into_par_iter()
        .map(|s| {
            let mut f: Vec<f64> = s.iter().filter(|s| s.im > 0.0).map(|s| s.im / std::f64::consts::TAU).collect();
            f.sort_by(f64::total_cmp);
            f
        })
        .collect()
}

fn campbell_tracked(m: &GearModel, rpm: &[f64]) -> usize {
    let step = rpm[1] - rpm[0];
    modes::sweep(m, Frame::Rotating, rpm, true, step * 1.0001, &|| {}).expect("converges").len()
}

/// Peak single-core double-precision GFLOP/s of a 384×384 matrix product (faer, one thread): the scale for
/// the dense-eigensolver floor.
fn peak_gflops() -> f64 {
    let n = 384;
    let a = faer::Mat::<f64>::from_fn(n, n, |i, j| ((i * 7 + j * 3) % 11) as f64 - 5.0);
    let b = a.transpose().to_owned();
    let (t, c) = time(5, || &a * &b);
    std::hint::black_box(c);
    2.0 * (n * n * n) as f64 / t / 1e9
}

struct Row {
    workload: String,
    gearlab_s: f64,
    peer_s: Option<f64>,
    peer_name: String,
    note: String,
}

fn main() {
    let quick = std::env::args().any(|a| a == "--quick");
    let (speeds_n, modal_n) = if quick { (1000, 1000) } else { (SPEEDS, MODAL_REPS) };
    let out = PathBuf::from("target/bench");
    std::fs::create_dir_all(&out).expect("target/bench");
    let cores = std::thread::available_parallelism().map(|n| n.get()).unwrap_or(1);
    let one = rayon::ThreadPoolBuilder::new().num_threads(1).build().expect("pool");
    faer::set_global_parallelism(faer::Par::Seq);
    let mut rows: Vec<Row> = Vec::new();
    let m6 = six_planets();
    let rpm: Vec<f64> = speeds().into_iter().step_by(SPEEDS / speeds_n).take(speeds_n).collect();
    let gflops = peak_gflops();
    let n_state = 2 * m6.n();
    let floor_vals = 10.0 * (n_state as f64).powi(3) / (gflops * 1e9);
    let floor_vecs = 25.0 * (n_state as f64).powi(3) / (gflops * 1e9);

    // 1. Campbell.
    eprintln!("1. Campbell, N = 6, {speeds_n} speeds");
    let (t1, vals) = one.install(|| time(2, || campbell_eigenvalues(&m6, &rpm)));
    let (t1p, _) = time(2, || campbell_eigenvalues(&m6, &rpm));
    let (t1v, n_tracked) = one.install(|| time(1, || campbell_tracked(&m6, &rpm)));
    let (t1vp, _) = time(1, || campbell_tracked(&m6, &rpm));
    assert_eq!(n_tracked, rpm.len());
    // Exactness of the eigenvalues-only path against the full eigen-decomposition (to 1e-9 relative).
    let mut worst = 0.0f64;
    for (k, &r) in rpm.iter().enumerate().step_by((rpm.len() / 50).max(1)) {
        let sys = m6.system(Frame::Rotating, r * std::f64::consts::TAU / 60.0, true);
        let mut full: Vec<f64> = numerics::state_space(&sys)
            .expect("converges")
            .iter()
            .filter(|p| p.s.im > 0.0)
            .map(|p| p.s.im / std::f64::consts::TAU)
            .collect();
        full.sort_by(f64::total_cmp);
        // Above 1 Hz: the rigid-body double zero splits by rounding (±1e-4 Hz) in either method.
        let (a, b): (Vec<f64>, Vec<f64>) =
            (full.into_iter().filter(|f| *f > 1.0).collect(), vals[k].iter().copied().filter(|f| *f > 1.0).collect());
        assert_eq!(a.len(), b.len());
        for (a, b) in a.iter().zip(&b) {
            worst = worst.max((a - b).abs() / a);
        }
    }

    // 2. Modal.
    eprintln!("2. modal, N = 6, {modal_n} symmetric solves");
    let sys0 = m6.system(Frame::Fixed, 0.0, true);
    let (t2, _) = one.install(|| {
        time(2, || (0..modal_n).map(|_| numerics::sym_definite(&sys0.k, &sys0.m).expect("SPD").omega2[1]).sum::<f64>())
    });

    // 3. PCA.
    eprintln!("3. PCA, 4 × 96000");
    let fs = 1600.0;
    let samples = 96_000;
    let channels: Vec<Vec<f64>> = (0..4)
        .map(|c| {
            (0..samples)
                .map(|i| {
                    let t = i as f64 / fs;
                    (std::f64::consts::TAU * 317.5 * t).sin() * (1.0 + c as f64 * 0.3)
                        + 0.3 * (std::f64::consts::TAU * 85.0 * t + c as f64).sin()
                        + 0.05 * (((i * 7919 + c * 104729) % 1000) as f64 / 500.0 - 1.0)
                })
                .collect()
        })
        .collect();
    std::fs::write(out.join("pca.json"), json!({"fs": fs, "channels": channels}).to_string()).expect("write");
    let refs: Vec<&[f64]> = channels.iter().map(|c| c.as_slice()).collect();
    let w = Welch::for_resolution(fs, 1.0);
    let (t3, pca) = one.install(|| time(3, || gearlab::analysis::signals::pca::pca(&w, &refs).expect("pca")));
    std::hint::black_box(&pca);

    // 4. Pole placement on the test rig, fixed frame: sun (2 actuators) and carrier + sun (4).
    eprintln!("4. pole placement");
    let rig = gearlab::plan(Path::new("specs/pole-placement-carrier-sun.yaml")).expect("shipped spec");
    let rig_model = model::build(rig.gear().expect("a gear"));
    let rig_sys = rig_model.system(Frame::Fixed, 0.0, true);
    let idx = |b, d| rig_model.index(b, d).expect("dof");
    let cases = [
        (
            "2 actuators (sun x, y)",
            vec![idx(BodyId::Sun, Dir::X), idx(BodyId::Sun, Dir::Y)],
            vec![C64::new(-7.0, 265.0), C64::new(-15.661, 800.0)],
            Gains { stiffness: vec![2.0e5, -6.0e5], damping: vec![25.0, 7.0] },
        ),
        (
            "4 actuators (carrier, sun x, y)",
            vec![
                idx(BodyId::Carrier, Dir::X),
                idx(BodyId::Carrier, Dir::Y),
                idx(BodyId::Sun, Dir::X),
                idx(BodyId::Sun, Dir::Y),
            ],
            vec![
                C64::new(-2.9588, 278.11),
                C64::new(-23.326, 705.97),
                C64::new(-27.170, 762.17),
                C64::new(-34.651, 1081.7),
            ],
            Gains { stiffness: vec![1.0e5, 1.0e5, 1.0e4, 2.5e5], damping: vec![40.0, 40.0, 60.0, 80.0] },
        ),
    ];
    let mut pp_inputs = Vec::new();
    let mut pp_times = Vec::new();
    for (name, inputs, poles, start) in &cases {
        let lp = ControlLoop {
            inputs: inputs.clone(),
            j: vec![vec![0.0; inputs.len()]; inputs.len()],
            omega: 0.0,
            displacement: true,
            velocity: true,
        };
        let (t, sol) = one.install(|| {
            time(20, || control::solve(&rig_sys, &lp, poles, std::slice::from_ref(start), 1e-9).expect("solves"))
        });
        let g = sol.0.first().map(|s| s.gains.clone());
        pp_times.push((name.to_string(), t, g.clone()));
        pp_inputs.push(json!({"name": name, "inputs": inputs, "poles": poles.iter().map(|p| [p.re, p.im]).collect::<Vec<_>>(), "start": [start.stiffness, start.damping], "gearlab_gains": g.map(|g| [g.stiffness, g.damping])}));
    }

    // 7. FRF of the test rig by modal superposition: 12 driving-point receptances × 800 frequencies × 5
    // speeds (specs/test-rig-speed.yaml's `receptances`), one state-space eigen-decomposition per speed, with
    // the check against the direct solve near every lightly damped pole that `frf` makes.
    eprintln!("7. FRF of the test rig, 12 receptances × 800 frequencies × 5 speeds");
    let speed_plan = gearlab::plan(Path::new("specs/test-rig-speed.yaml")).expect("shipped spec");
    let speed_model = model::build(speed_plan.gear().expect("a gear"));
    let frf_inputs: Vec<usize> = (0..12.min(speed_model.n())).collect();
    let frf_speeds = [0.0, 500.0, 1000.0, 1500.0, 2000.0];
    let frf_w: Vec<f64> = (0..800).map(|i| std::f64::consts::TAU * (1.0 + 399.0 * i as f64 / 799.0)).collect();
    let frf_systems: Vec<_> = frf_speeds
        .iter()
        .map(|r| speed_model.system(Frame::Rotating, r * std::f64::consts::TAU / 60.0, true))
        .collect();
    let frf = || -> Vec<Vec<Vec<C64>>> {
        frf_systems
            .iter()
            .map(|sys| {
                let e = numerics::ModalReceptance::new(sys, &frf_inputs).expect("decomposes").expect("viscous damping");
                let near =
                    |w: f64| frf_w.iter().copied().min_by(|a, b| (a - w).abs().total_cmp(&(b - w).abs())).unwrap_or(w);
                let mut check: Vec<f64> = vec![frf_w[0], frf_w[frf_w.len() - 1]];
                check.extend(e.poles().iter().filter(|p| p.im > 0.0 && -p.re < 0.2 * p.norm()).map(|p| near(p.im)));
                check.sort_by(f64::total_cmp);
                check.dedup();
                assert!(e.check(sys, &frf_inputs, &check).expect("solves") < 1e-9);
                let pairs: Vec<(usize, usize)> = frf_inputs.iter().enumerate().map(|(j, &i)| (i, j)).collect();
                let curves = e.curves(&frf_w, &pairs);
                (0..frf_w.len()).map(|k| curves.iter().map(|c| c[k]).collect()).collect()
            })
            .collect()
    };
    let (t7, frf_vals) = one.install(|| time(3, frf));
    // Against the direct solve at every point, relative to the largest receptance at that frequency.
    let mut frf_worst = 0.0f64;
    for (sys, vals) in frf_systems.iter().zip(&frf_vals) {
        for (&w, v) in frf_w.iter().zip(vals) {
            let direct = numerics::receptance(sys, w, &frf_inputs).expect("solves");
            let top = direct.iter().enumerate().map(|(j, c)| c[frf_inputs[j]].norm()).fold(0.0, f64::max);
            for (j, c) in direct.iter().enumerate() {
                frf_worst = frf_worst.max((c[frf_inputs[j]] - v[j]).norm() / top);
            }
        }
    }

    // 8. A design study with `kind: campbell` inside: the test rig, random mesh and bearing stiffnesses,
    // 200 speeds per case, on all cores, as `gearlab run` (report included).
    let study_samples = if quick { 20 } else { 200 };
    eprintln!("8. study of {study_samples} samples × 200 speeds with kind: campbell, {cores} cores");
    // The rig with its teeth (Table 4-3), for the mesh harmonics.
    let rig_spec = std::fs::read_to_string("specs/test-rig-speed.yaml").expect("shipped spec");
    let gear = &rig_spec[rig_spec.find("gear:").expect("gear")..rig_spec.find("analyses:").expect("analyses")];
    let study_spec = out.join("study-campbell.yaml");
    std::fs::write(
        &study_spec,
        format!("title: campbell study benchmark\n{gear}analyses:\n  - id: s\n    kind: study\n    vary:\n      - {{paths: [gear.mesh.sun_planet.k, gear.mesh.ring_planet.k], dist: {{lognormal: {{median: 1.25e7, cv: 0.2}}}}}}\n      - {{path: gear.planet.bearing.k, dist: {{uniform: [3.0e4, 4.6e4]}}}}\n    samples: {study_samples}\n    seed: 5\n    analysis: {{kind: campbell, speed_rpm: {{from: 0, to: 2000, points: 200}}}}\n    operating_range: {{carrier_rpm: [20, 2000], harmonics: {{mesh: [1, 2], carrier: [1]}}}}\n"),
    )
    .expect("write the study spec");
    let bin = std::env::var("GEARLAB_BIN").unwrap_or_else(|_| "target/release/gearlab".into());
    let study_out = out.join("study-campbell");
    let _ = std::fs::remove_dir_all(&study_out);
    let t = Instant::now();
    let st = Command::new(&bin)
        .args(["run", study_spec.to_str().expect("utf-8"), "--out", study_out.to_str().expect("utf-8"), "-q"])
        .status();
    let t8 = t.elapsed().as_secs_f64();
    let study_ok = st.map(|s| s.success()).unwrap_or(false);

    // 1c. A whole `gearlab run` of a 10,000-speed N = 6 Campbell (report included), run by the peer script
    // (wall time and peak memory of the child), beside numpy's bare eig loop over the same speeds.
    let lp = std::fs::read_to_string("specs/lin-parker-1999.yaml").expect("shipped spec");
    let lp_gear = lp[lp.find("gear:").expect("gear")..lp.find("analyses:").expect("analyses")]
        .replace("planets: 4", "planets: 6");
    let campbell_spec = out.join("campbell-10000.yaml");
    std::fs::write(
        &campbell_spec,
        format!("title: Campbell benchmark, six planets, {speeds_n} speeds\n{lp_gear}analyses:\n  - id: campbell\n    kind: campbell\n    speeds_rpm: {{from: 0, to: 10000, points: {speeds_n}}}\n"),
    )
    .expect("write the Campbell spec");
    let campbell_out = out.join("campbell-10000");
    let _ = std::fs::remove_dir_all(&campbell_out);

    // 9. The NREL 5 MW train (three stages, 44 DOF, state size 88): Campbell over 10,000 input speeds
    // 0–12.1 rpm, every planetary stage at its own carrier speed; eigenvalues only, and with eigenvectors
    // + tracking (the `train_campbell` path), one core and all cores.
    eprintln!("9. Campbell of the NREL 5 MW train, {speeds_n} speeds");
    let nrel = gearlab::plan(Path::new("specs/nrel-5mw-gearbox.yaml")).expect("shipped spec");
    let tm = gearlab::model::train::build(nrel.train().expect("a train"));
    let train_rpm: Vec<f64> = (0..speeds_n).map(|i| 12.1 * i as f64 / (speeds_n - 1) as f64).collect();
    let (t9, train_vals) = one.install(|| time(1, || campbell_eigenvalues(&tm.model, &train_rpm)));
    let (t9v, n9) = one.install(|| time(1, || campbell_tracked(&tm.model, &train_rpm)));
    let (t9vp, _) = time(1, || campbell_tracked(&tm.model, &train_rpm));
    assert_eq!(n9, train_rpm.len());
    let tmm = &tm.model;

    // Inputs for the peer.
    let inputs = json!({
        "train": {"M": mat_json(&tmm.m), "C": mat_json(&tmm.c), "G": mat_json(&tmm.g), "K": mat_json(&tmm.k), "Kd": mat_json(&tmm.kd), "Komega": mat_json(&tmm.k_omega), "Kpre": mat_json(&tmm.k_preload), "rpm": train_rpm, "first_frequencies_hz": train_vals[train_rpm.len() / 2]},
        "frf": {"systems": frf_systems.iter().map(|s| json!({"M": mat_json(&s.m), "C": mat_json(&s.c), "K": mat_json(&s.k)})).collect::<Vec<_>>(), "inputs": frf_inputs, "omega": frf_w, "gearlab": frf_vals.iter().map(|v| v.iter().map(|r| r.iter().map(|c| [c.re, c.im]).collect::<Vec<_>>()).collect::<Vec<_>>()).collect::<Vec<_>>()},
        "campbell_run": {"spec": campbell_spec, "out": campbell_out},
        "campbell": {"M": mat_json(&m6.m), "C": mat_json(&m6.c), "G": mat_json(&m6.g), "K": mat_json(&m6.k), "Kd": mat_json(&m6.kd), "Komega": mat_json(&m6.k_omega), "Kpre": mat_json(&m6.k_preload), "rpm": rpm, "first_frequencies_hz": vals[rpm.len() / 2]},
        "modal": {"M": mat_json(&sys0.m), "K": mat_json(&sys0.k), "reps": modal_n},
        "pca": {"file": out.join("pca.json"), "resolution_hz": 1.0},
        "pole_placement": {"M": mat_json(&rig_sys.m), "C": mat_json(&rig_sys.c), "K": mat_json(&rig_sys.k), "cases": pp_inputs},
    });
    std::fs::write(out.join("inputs.json"), inputs.to_string()).expect("write inputs");

    // 5. publish, in a copy of specs/ (so reports/ is untouched), with wall time and peak memory measured
    // by the peer script's helper (getrusage of the child).
    eprintln!("peer: bench/peer.py (numpy/scipy, OPENBLAS_NUM_THREADS=1)");
    let bin = std::env::var("GEARLAB_BIN").unwrap_or_else(|_| "target/release/gearlab".into());
    let peer = Command::new("python3")
        .args(["bench/peer.py", out.join("inputs.json").to_str().expect("utf-8"), &bin])
        .env("OPENBLAS_NUM_THREADS", "1")
        .env("OMP_NUM_THREADS", "1")
        .env("MKL_NUM_THREADS", "1")
        .output();
    let peer: Value = match peer {
        Ok(o) if o.status.success() => serde_json::from_slice(&o.stdout).unwrap_or(Value::Null),
        Ok(o) => {
            eprintln!("peer failed: {}", String::from_utf8_lossy(&o.stderr));
            Value::Null
        }
        Err(e) => {
            eprintln!("peer not run: {e}");
            Value::Null
        }
    };
    let p = |k: &str| peer.get(k).and_then(|v| v.as_f64());
    let per = |t: f64, n: usize| format!("{:.1} µs/point", 1e6 * t / n as f64);
    rows.push(Row {
        workload: format!("1a. Campbell N=6, {speeds_n} speeds, eigenvalues, 1 core"),
        gearlab_s: t1,
        peer_s: p("campbell_eigvals_loop"),
        peer_name: "numpy.linalg.eigvals, loop".into(),
        note: format!(
            "{}; dense floor {:.1} µs; max rel. diff to full eig {:.1e}; numpy batched {}",
            per(t1, rpm.len()),
            1e6 * floor_vals,
            worst,
            p("campbell_eigvals_batched").map(|x| format!("{x:.3} s")).unwrap_or("—".into())
        ),
    });
    rows.push(Row {
        workload: format!("1a'. same, {cores} cores (segments of {} speeds in parallel)", model::cyclic::SEGMENT),
        gearlab_s: t1p,
        peer_s: p("campbell_eigvals_loop"),
        peer_name: "numpy.linalg.eigvals, loop".into(),
        note: format!("{}; {:.2}× the 1-core rate (target ≥ 1.8×)", per(t1p, rpm.len()), t1 / t1p),
    });
    rows.push(Row {
        workload: "1b. Campbell, eigenvectors + types + tracking, 1 core".into(),
        gearlab_s: t1v,
        peer_s: p("campbell_eig_track_loop"),
        peer_name: "numpy.linalg.eig + MAC tracking, loop".into(),
        note: format!("{}; targets ≤ 80 µs and ≥ 10×", per(t1v, rpm.len())),
    });
    rows.push(Row {
        workload: format!("1b'. same, {cores} cores"),
        gearlab_s: t1vp,
        peer_s: p("campbell_eig_track_loop"),
        peer_name: "numpy.linalg.eig + MAC tracking, loop".into(),
        note: format!("{}; {:.2}× the 1-core rate (target ≥ 1.8×)", per(t1vp, rpm.len()), t1v / t1vp),
    });
    if let Some(cr) = peer.get("campbell_run") {
        rows.push(Row {
            workload: format!(
                "1c. whole `gearlab run` of a {speeds_n}-speed N=6 Campbell, report included, {cores} cores"
            ),
            gearlab_s: cr["seconds"].as_f64().unwrap_or(0.0),
            peer_s: p("campbell_eig_loop"),
            peer_name: "numpy.linalg.eig, bare loop".into(),
            note: format!(
                "peak memory {:.0} MB{}; target ≥ 5×",
                cr["max_rss_mb"].as_f64().unwrap_or(0.0),
                if cr["ok"].as_bool() == Some(true) { "" } else { "; THE RUN FAILED" }
            ),
        });
    }
    rows.push(Row {
        workload: format!("2. modal N=6, {modal_n} × eigh(K, M), 1 core"),
        gearlab_s: t2,
        peer_s: p("modal_eigh_loop"),
        peer_name: "scipy.linalg.eigh(K, M), loop".into(),
        note: per(t2, modal_n).replace("point", "solve"),
    });
    rows.push(Row {
        workload: "3. PCA 4 × 96000, 1 Hz: CSD + eig + virtual coherence, 1 core".into(),
        gearlab_s: t3,
        peer_s: p("pca"),
        peer_name: "scipy.signal.csd ×16 + numpy.linalg.eigh".into(),
        note: format!("{} frequencies", pca.eigenvalues.len()),
    });
    for (k, (name, t, g)) in pp_times.iter().enumerate() {
        let agree = peer
            .get("pole_placement")
            .and_then(|v| v.get(k))
            .and_then(|v| v.get("max_rel_diff_to_gearlab"))
            .and_then(|v| v.as_f64());
        rows.push(Row {
            workload: format!("4. pole placement, {name}, 1 core"),
            gearlab_s: *t,
            peer_s: peer
                .get("pole_placement")
                .and_then(|v| v.get(k))
                .and_then(|v| v.get("seconds"))
                .and_then(|v| v.as_f64()),
            peer_name: "scipy.optimize.fsolve, same equations and start".into(),
            note: format!(
                "Levenberg–Marquardt + Newton polish; gains {}; peer's gains differ by {}",
                if g.is_some() { "found" } else { "NOT found" },
                agree.map(|a| format!("{a:.1e} rel.")).unwrap_or("—".into())
            ),
        });
    }
    let publish = peer.get("publish");
    if let Some(pb) = publish {
        rows.push(Row {
            workload: format!("5. gearlab publish, every shipped spec ({} specs), {cores} cores", pb["specs"]),
            gearlab_s: pb["seconds"].as_f64().unwrap_or(0.0),
            peer_s: None,
            peer_name: "—".into(),
            note: format!("peak memory {:.0} MB; targets < 5 s, < 200 MB", pb["max_rss_mb"].as_f64().unwrap_or(0.0)),
        });
    }

    // 6. A modal analysis of the test rig as one call: from the spec's text to results.json (Rust) and to
    // typed results with NumPy arrays (Python package), per call, best of five batches of 200.
    eprintln!("6. modal of the test rig, Rust call against the Python package");
    let rig_text = std::fs::read_to_string("specs/test-rig.yaml").expect("shipped spec");
    let modes_only = ["modes".to_string()];
    let one_call = || {
        let mut plan =
            gearlab::plan_text(Path::new("specs/test-rig.yaml"), rig_text.clone(), Default::default()).expect("plans");
        gearlab::select_analyses(&mut plan, &modes_only).expect("has modes");
        gearlab::execute(&plan).results_json_text()
    };
    let calls = 200;
    let mut t6 = f64::INFINITY;
    for _ in 0..5 {
        let t = Instant::now();
        for _ in 0..calls {
            std::hint::black_box(one.install(one_call));
        }
        t6 = t6.min(t.elapsed().as_secs_f64() / calls as f64);
    }
    let python = std::env::var("GEARLAB_PYTHON").unwrap_or_else(|_| "target/py-venv/bin/python".into());
    let py: Option<Value> = Command::new(&python)
        .args(["bench/python_call.py", &calls.to_string()])
        .env("RAYON_NUM_THREADS", "1")
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| serde_json::from_slice(&o.stdout).ok());
    rows.push(Row {
        workload: "6. modal of the test rig, one call: spec text → results (Rust) / → NumPy arrays (Python), 1 core"
            .into(),
        gearlab_s: t6,
        peer_s: py.as_ref().and_then(|v| v["seconds"].as_f64()),
        peer_name: "the same run from Python (`gearlab` package)".into(),
        note: match &py {
            Some(_) => "here the ratio is the Python package's overhead (target ≤ 1.5×)".into(),
            None => {
                format!("Python package not found at {python} (`pip install ./python` there, or set GEARLAB_PYTHON)")
            }
        },
    });

    rows.push(Row {
        workload: "7. FRF of the test rig, 12 receptances × 800 frequencies × 5 speeds, 1 core".into(),
        gearlab_s: t7,
        peer_s: p("frf_solve_loop"),
        peer_name: "numpy.linalg.solve per frequency (12 columns)".into(),
        note: format!(
            "modal superposition, one eigen-decomposition per speed (checked near every lightly damped pole); max diff to gearlab's direct solve {:.1e}, to numpy's {}, relative to the largest receptance at each frequency; target 10×",
            frf_worst,
            p("frf_max_rel_diff_to_gearlab").map(|x| format!("{x:.1e}")).unwrap_or("—".into())
        ),
    });
    let per_solve = t8 / (study_samples as f64 * 200.0);
    rows.push(Row {
        workload: format!("8. study, {study_samples} samples × 200 speeds, kind: campbell inside (test rig), {cores} cores"),
        gearlab_s: t8,
        peer_s: None,
        peer_name: "—".into(),
        note: format!(
            "{}whole `gearlab run` with report; {:.1} µs per case and speed; 10,000 samples would take ≈ {:.0} s (target < 60 s)",
            if study_ok { "" } else { "FAILED; " },
            1e6 * per_solve,
            per_solve * 10_000.0 * 200.0
        ),
    });

    rows.push(Row {
        workload: format!("9a. Campbell of the NREL 5 MW train (44 DOF), {speeds_n} input speeds, eigenvalues, 1 core"),
        gearlab_s: t9,
        peer_s: p("train_eigvals_loop"),
        peer_name: "numpy.linalg.eigvals, loop".into(),
        note: format!(
            "{}; max rel. diff of numpy's frequencies at the middle speed {}",
            per(t9, train_rpm.len()),
            p("train_max_rel_diff_to_gearlab").map(|x| format!("{x:.1e}")).unwrap_or("—".into())
        ),
    });
    rows.push(Row {
        workload: "9b. the same, eigenvectors + tracking (`train_campbell`), 1 core".into(),
        gearlab_s: t9v,
        peer_s: p("train_eig_track_loop"),
        peer_name: "numpy.linalg.eig + MAC tracking, loop".into(),
        note: format!("{}; target ≥ 5×", per(t9v, train_rpm.len())),
    });
    rows.push(Row {
        workload: format!("9b'. same, {cores} cores"),
        gearlab_s: t9vp,
        peer_s: p("train_eig_track_loop"),
        peer_name: "numpy.linalg.eig + MAC tracking, loop".into(),
        note: format!("{}; {:.2}× the 1-core rate", per(t9vp, train_rpm.len()), t9v / t9vp),
    });

    // 10. Reading instrument files from Python: `gearlab.read` beside pyuff and npTDMS on the same 100 MB
    // files (bench/python_read.py: each reader in a fresh child, best of three, its peak memory).
    eprintln!("10. reading a 100 MB UFF 58b and TDMS file from Python, beside pyuff and npTDMS");
    let mb = if quick { "10" } else { "100" };
    let reads: Option<Value> = Command::new(&python)
        .args(["bench/python_read.py", mb])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| serde_json::from_slice(&o.stdout).ok());
    for (key, peer_key, peer_name) in
        [("uff", "pyuff", "pyuff.UFF(path).read_sets()"), ("tdms", "nptdms", "nptdms.TdmsFile.read(path)")]
    {
        let Some(r) = reads.as_ref().filter(|r| r.get(key).is_some()) else {
            rows.push(Row {
                workload: format!("10. `gearlab.read` of a {mb} MB {} file from Python", key.to_uppercase()),
                gearlab_s: f64::NAN,
                peer_s: None,
                peer_name: peer_name.into(),
                note: format!("not run: bench/python_read.py needs the Python package, pyuff and npTDMS at {python}"),
            });
            continue;
        };
        let g = &r[key]["gearlab"];
        let pr = &r[key][peer_key];
        let equal = r[format!("{key}_equal")].as_bool().unwrap_or(false);
        rows.push(Row {
            workload: format!(
                "10. `gearlab.read` of a {:.0} MB {} file ({} float64 channels) from Python",
                r[format!("{key}_mb")].as_f64().unwrap_or(0.0),
                if key == "uff" { "UFF 58b" } else { "TDMS" },
                r["functions"]
            ),
            gearlab_s: g["seconds"].as_f64().unwrap_or(f64::NAN),
            peer_s: pr["seconds"].as_f64(),
            peer_name: peer_name.into(),
            note: format!(
                "values {}; peak memory {:.0} MB (peer {:.0} MB){}",
                if equal { "equal (sum and first values)" } else { "DIFFER" },
                g["max_rss_mb"].as_f64().unwrap_or(0.0),
                pr["max_rss_mb"].as_f64().unwrap_or(0.0),
                if key == "uff" { "; target ≥ 10×" } else { "" }
            ),
        });
    }

    // 11. Two specs from two Python threads at once against the same two in a row, one core per run.
    eprintln!("11. two Python threads running two specs at once, against the same two in a row");
    let threads: Option<Value> = Command::new(&python)
        .args(["bench/python_threads.py"])
        .env("RAYON_NUM_THREADS", "1")
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| serde_json::from_slice(&o.stdout).ok());
    let (serial, parallel) = threads.as_ref().map_or((f64::NAN, f64::NAN), |t| {
        (t["serial"].as_f64().unwrap_or(f64::NAN), t["threads"].as_f64().unwrap_or(f64::NAN))
    });
    rows.push(Row {
        workload: format!(
            "11. two 6001-speed Campbell runs from two Python threads at once, one core each ({cores} cores)"
        ),
        gearlab_s: parallel,
        peer_s: Some(serial).filter(|s| s.is_finite()),
        peer_name: "the same two runs in a row".into(),
        note: format!("{:.2}× the serial time (target < 0.65×)", parallel / serial),
    });

    // The table.
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|c| {
            c.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let mut md = String::new();
    md.push_str("# Benchmarks: gearlab beside numpy/scipy\n\n");
    md.push_str(&format!(
        "Written by `cargo bench --bench compare` (or `bench/compare.sh`){}.\n\n",
        if quick { " with --quick (1/10 sizes)" } else { "" }
    ));
    md.push_str(&format!(
        "- machine: {cpu}, {cores} cores; single-core matmul peak measured {gflops:.1} GFLOP/s (faer, 384×384)\n"
    ));
    md.push_str(&format!(
        "- peer: {} (OPENBLAS_NUM_THREADS=1)\n",
        peer.get("versions").and_then(|v| v.as_str()).unwrap_or("not run")
    ));
    md.push_str(&format!("- dense floor for one 54×54 eig at that peak: {:.1} µs eigenvalues (10n³ flops), {:.1} µs with vectors (25n³)\n\n", 1e6 * floor_vals, 1e6 * floor_vecs));
    md.push_str("| workload | gearlab (s) | peer (s) | peer / gearlab | peer | notes |\n| --- | ---: | ---: | ---: | --- | --- |\n");
    for r in &rows {
        let ratio = r.peer_s.map(|p| format!("{:.1}×", p / r.gearlab_s)).unwrap_or("—".into());
        md.push_str(&format!(
            "| {} | {:.4} | {} | {} | {} | {} |\n",
            r.workload,
            r.gearlab_s,
            r.peer_s.map(|p| format!("{p:.4}")).unwrap_or("—".into()),
            ratio,
            r.peer_name,
            r.note
        ));
    }
    println!("{md}");
    if !quick {
        let notes = std::fs::read_to_string("bench/NOTES.md").unwrap_or_default();
        std::fs::write("bench/RESULTS.md", format!("{md}\n{notes}")).expect("write bench/RESULTS.md");
        eprintln!("wrote bench/RESULTS.md");
    }
}
