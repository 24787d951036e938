//! Parameter fits, sensitivities and validation (thesis 4.5, 5.2, Table 5-9, tables B1/B2) against the
//! shipped specs and `shared/notes/conventions.md`.

use serde_json::Value;
use std::path::Path;

fn results(spec: &Path) -> Value {
    let plan = gearlab::plan(spec).unwrap();
    let r = gearlab::execute(&plan);
    for a in &r.analyses {
        assert!(a.result.is_ok(), "{}: {:?}", a.id, a.result.as_ref().err());
    }
    r.results_json()
}

fn analysis(r: &Value, id: &str) -> Value {
    r["analyses"].as_array().unwrap().iter().find(|a| a["id"] == id).unwrap().clone()
}

#[test]
fn sun_planet_mesh_fit_of_table_b1() {
    let r = results(Path::new("specs/mesh-stiffness-fit.yaml"));
    let a = analysis(&r, "sun-planet-fit");
    let k = a["parameters"][0]["value"].as_f64().unwrap();
    // conventions.md: the continuous minimum of eq. 4.19 over B1's four modes is 6.17e6 N/m (±1 %).
    assert!((k - 6.17e6).abs() <= 0.01 * 6.17e6, "{k}");
    assert_eq!(a["parameters"][0]["at_bound"], false);
    // A decade grid returns 1e7, the thesis's value.
    assert_eq!(a["decade_grid"]["value"].as_f64().unwrap(), 1.0e7);
    // At 1e7 the ring-less model gives B1's predicted column (51.0, 92.0, 121.9, 1394 Hz) within 2 %.
    let p: Vec<f64> =
        a["evaluated"][0]["predicted_hz"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    for (got, want) in p.iter().zip([51.0, 92.0, 121.9, 1394.0]) {
        assert!((got - want).abs() <= 0.02 * want, "{got} vs {want}");
    }
    // Table B2's predicted 519 and 712 Hz modes do not exist in the printed model (with the ring).
    let b2 = analysis(&r, "ring-planet-fit");
    let f: Vec<f64> = b2["model_frequencies_hz"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert!(f.iter().all(|x| (x - 712.0).abs() > 50.0), "{f:?}");
}

#[test]
fn table_5_9_differences() {
    // Table 5-9's % difference column, |predicted − measured| / measured, to 0.25 percentage points.
    let r = results(Path::new("specs/test-rig-validation.yaml"));
    let rows = analysis(&r, "table-5-9")["rows"].as_array().unwrap().clone();
    let printed = [
        (5, 1.48),
        (6, 15.17),
        (7, 14.47),
        (8, 4.14),
        (9, 8.65),
        (10, 12.83),
        (12, 10.77),
        (13, 2.25),
        (14, 8.43),
        (15, 7.74),
    ];
    for (mode, d) in printed {
        let got = rows[mode - 1]["difference_percent"].as_f64().unwrap();
        assert!((got - d).abs() <= 0.25, "mode {mode}: {got} vs {d}");
    }
    assert!(rows[0]["measured_hz"].is_null());
}

#[test]
fn analytic_sensitivities_match_finite_differences() {
    for spec in ["specs/test-rig-validation.yaml", "specs/mesh-stiffness-fit.yaml"] {
        let r = results(Path::new(spec));
        for a in r["analyses"].as_array().unwrap().iter().filter(|a| a["kind"] == "sensitivity") {
            assert!(a["max_relative_difference_to_finite_differences"].as_f64().unwrap() < 1e-6);
        }
    }
    // Repeated frequencies (Lin & Parker, N = 4): the group derivative is right too.
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("specs/campbell-four-planet.yaml").unwrap();
    let text = text.split("analyses:").next().unwrap().to_string()
        + "analyses:\n  - {id: s, kind: sensitivity, parameters: [gear.mesh.sun_planet.k, gear.planet.mass]}\n";
    std::fs::write(dir.path().join("s.yaml"), text).unwrap();
    let r = results(&dir.path().join("s.yaml"));
    assert!(r["analyses"][0]["max_relative_difference_to_finite_differences"].as_f64().unwrap() < 1e-6);
}

#[test]
fn two_parameter_fit_recovers_known_values() {
    // Frequencies of the test rig with known mesh and pin stiffnesses, fitted back with Nelder–Mead.
    let plan = gearlab::plan(Path::new("specs/test-rig.yaml")).unwrap();
    let mut g = plan.gear().unwrap().clone();
    for (p, v) in
        [("gear.mesh.sun_planet.k", 2.0e7), ("gear.mesh.ring_planet.k", 2.0e7), ("gear.planet.bearing.k", 5.0e4)]
    {
        g.set(p, v).unwrap();
    }
    let m = gearlab::model::build(&g);
    let (ms, _) = gearlab::model::modes::solve(&m, &m.system(gearlab::model::Frame::Fixed, 0.0, true), 1e-6).unwrap();
    let pick = [3usize, 4, 12, 14];
    let measured: Vec<String> = pick.iter().map(|&i| format!("{}", ms[i - 1].frequency_hz)).collect();
    let text = std::fs::read_to_string("specs/test-rig.yaml").unwrap();
    let text = text.split("analyses:").next().unwrap().to_string()
        + &format!(
            "analyses:\n  - id: f\n    kind: fit\n    parameters:\n      - {{path: gear.mesh.sun_planet.k, tie: [gear.mesh.ring_planet.k], bounds: [1.0e6, 1.0e9]}}\n      - {{path: gear.planet.bearing.k, bounds: [1.0e4, 1.0e6]}}\n    measured_hz: [{}]\n    pairing: {{modes: [{}]}}\n",
            measured.join(", "),
            pick.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(", ")
        );
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("f.yaml"), text).unwrap();
    let r = results(&dir.path().join("f.yaml"));
    let p = r["analyses"][0]["parameters"].as_array().unwrap();
    let (k, kp) = (p[0]["value"].as_f64().unwrap(), p[1]["value"].as_f64().unwrap());
    assert!((k - 2.0e7).abs() < 0.01 * 2.0e7, "{k}");
    assert!((kp - 5.0e4).abs() < 0.01 * 5.0e4, "{kp}");
    assert!(r["analyses"][0]["objective"].as_f64().unwrap() < 1e-8);
}

fn write_frf(path: &Path, f: &[f64], h: &[(f64, f64)]) {
    let mut s = String::from("frequency_hz,re,im\n");
    for (x, (re, im)) in f.iter().zip(h) {
        s.push_str(&format!("{x},{re:e},{im:e}\n"));
    }
    std::fs::write(path, s).unwrap();
}

#[test]
fn bearing_stiffness_and_modal_parameters_recover_known_values() {
    // Noise-free synthetic receptances: recovered to 0.5 % (0.1 % for frequencies).
    let dir = tempfile::tempdir().unwrap();
    let f: Vec<f64> = (0..1191).map(|i| 5.0 + 0.5 * i as f64).collect();
    let tau = std::f64::consts::TAU;
    let (k, m, eta) = (0.965e6, 1.0, 0.02);
    let sdof: Vec<(f64, f64)> = f
        .iter()
        .map(|x| {
            let w = tau * x;
            let d = num_complex::Complex::new(k - m * w * w, k * eta).inv();
            (d.re, d.im)
        })
        .collect();
    write_frf(&dir.path().join("b.csv"), &f, &sdof);
    let modes = [(92.0, 0.03, 1.0e-6), (195.0, 0.02, 0.6e-6), (311.0, 0.015, 0.3e-6)];
    let multi: Vec<(f64, f64)> = f
        .iter()
        .map(|x| {
            let w2 = (tau * x).powi(2);
            let h: num_complex::Complex<f64> = modes
                .iter()
                .map(|&(fr, e, s): &(f64, f64, f64)| {
                    let wr2 = (tau * fr).powi(2);
                    num_complex::Complex::new(s * wr2, 0.0) / num_complex::Complex::new(wr2 - w2, e * wr2)
                })
                .sum();
            (h.re, h.im)
        })
        .collect();
    write_frf(&dir.path().join("m.csv"), &f, &multi);
    let spec = std::fs::read_to_string("specs/frf-identification.yaml")
        .unwrap()
        .replace("data/carrier_bearing_frf.csv", "b.csv")
        .replace("data/sun_point_frf.csv", "m.csv");
    std::fs::write(dir.path().join("s.yaml"), spec).unwrap();
    for (file, tol_k, tol_eta, tol_f) in [
        (dir.path().join("s.yaml"), 0.005, 0.005, 0.001),
        (Path::new("specs/frf-identification.yaml").to_path_buf(), 0.02, 0.02, 0.005),
    ] {
        // The shipped file carries 5 % complex noise: stiffness, mass and loss factors to 2 %.
        let r = results(&file);
        let b = analysis(&r, "carrier-bearing");
        let got = |key: &str| b[key].as_f64().unwrap();
        assert!(
            (got("stiffness_n_per_m") - k).abs() <= tol_k * k,
            "{}: k {}",
            file.display(),
            got("stiffness_n_per_m")
        );
        assert!((got("mass_kg") - m).abs() <= tol_k * m, "m {}", got("mass_kg"));
        assert!((got("loss_factor") - eta).abs() <= tol_eta * eta, "eta {}", got("loss_factor"));
        let ms = analysis(&r, "sun-modes")["modes"].as_array().unwrap().clone();
        for (md, (fr, e, _)) in ms.iter().zip(modes) {
            let (gf, ge) = (md["natural_frequency_hz"].as_f64().unwrap(), md["loss_factor"].as_f64().unwrap());
            assert!((gf - fr).abs() <= tol_f * fr, "{}: {gf} vs {fr}", file.display());
            assert!((ge - e).abs() <= tol_eta * e, "{}: η {ge} vs {e}", file.display());
        }
    }
}
