//! `mesh_forces` against what is known without it: the static mesh forces of N equally loaded planets,
//! T/(N·r_b,sun) on both meshes (equal pressure angles); the linear limit (constant stiffness, no error:
//! the static state is the solution, dynamic and load-sharing factors 1); linearity in the load without
//! separation (the transmission error's dynamic force does not scale with the torque, so DF − 1 ∝ 1/T);
//! and tooth separation only at light load.

use std::path::Path;

fn run(analyses: &str) -> Vec<serde_json::Value> {
    let s = std::fs::read_to_string("specs/test-rig-mesh-forces.yaml").unwrap();
    let gear = &s[s.find("gear:").unwrap()..s.find("analyses:").unwrap()];
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("m.yaml");
    std::fs::write(&p, format!("title: mesh forces check\n{gear}analyses:\n{analyses}")).unwrap();
    let out = dir.path().join("out");
    let s = gearlab::run(Path::new(&p), Some(&out)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.failed, 0);
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    r["analyses"].as_array().unwrap().clone()
}

fn num(v: &serde_json::Value) -> f64 {
    v.as_f64().unwrap()
}

#[test]
fn static_forces_and_the_linear_limit() {
    let a = run("  - {id: lin, kind: mesh_forces, carrier_rpm: [100, 700], torque_nm: [3, 20], variation: 0}\n");
    // Sun base radius: m·Z_s/2·cos α = 1.5 mm · 95/2 · cos 20°; two planets share the torque.
    let r_bs = 1.5e-3 * 95.0 / 2.0 * 20f64.to_radians().cos();
    let per_nm = 1.0 / (2.0 * r_bs);
    for (k, want) in [(0, per_nm), (1, per_nm)] {
        let got = num(&a[0]["static_force_per_nm"][k]);
        assert!((got - want).abs() <= 1e-9 * want, "mesh {k}: {got} N/N·m against {want}");
    }
    for p in a[0]["points"].as_array().unwrap() {
        let t = num(&p["torque_nm"]);
        for mesh in ["sun_planet", "ring_planet"] {
            let m = &p[mesh];
            for (s, pk) in m["static_force_n"].as_array().unwrap().iter().zip(m["peak_force_n"].as_array().unwrap()) {
                assert!((num(s) - t * per_nm).abs() <= 1e-9 * t * per_nm, "{p}");
                assert!((num(pk) - num(s)).abs() <= 1e-6 * num(s), "{mesh} at {t} N·m: peak {pk} against static {s}");
            }
            assert!(
                (num(&m["dynamic_factor"]) - 1.0).abs() < 1e-6 && (num(&m["load_sharing_factor"]) - 1.0).abs() < 1e-6
            );
            assert_eq!(num(&m["separation_fraction"]), 0.0);
        }
    }
}

#[test]
fn without_separation_the_dynamic_part_does_not_scale_with_the_load() {
    // Constant stiffness, a 2 µm error, linear contact: the dynamic force is the same at every torque.
    let a = run("  - {id: te, kind: mesh_forces, carrier_rpm: [100], torque_nm: [1, 4, 16], variation: 0, transmission_error_m: 2e-6, separation: false}\n");
    let pts = a[0]["points"].as_array().unwrap();
    let dynamic: Vec<f64> = pts
        .iter()
        .map(|p| {
            let m = &p["sun_planet"];
            num(&m["peak_force_n"][0]) - num(&m["static_force_n"][0])
        })
        .collect();
    assert!(dynamic[0] > 0.0);
    for d in &dynamic[1..] {
        assert!((d - dynamic[0]).abs() <= 1e-5 * dynamic[0], "{dynamic:?}");
    }
}

#[test]
fn teeth_separate_only_at_light_load() {
    let a = run(
        "  - {id: load, kind: mesh_forces, carrier_rpm: [100], torque_nm: [0.2, 0.5, 24], transmission_error_m: 5e-6}\n",
    );
    let pts = a[0]["points"].as_array().unwrap();
    let sep = |k: usize| num(&pts[k]["sun_planet"]["separation_fraction"]);
    let df = |k: usize| num(&pts[k]["sun_planet"]["dynamic_factor"]);
    assert!(sep(0) > sep(1) && sep(1) > 0.0 && sep(2) == 0.0, "{pts:?}");
    assert!(df(0) > df(1) && df(1) > df(2) && df(2) > 1.0, "{pts:?}");
    // The report states where separation starts: between the last torque that separates and the next.
    let onset = &a[0]["separation_onset"][0];
    assert_eq!((num(&onset["separates_up_to_nm"]), num(&onset["in_contact_from_nm"])), (0.5, 24.0), "{onset}");
    // The history shown is that of the largest torque at which the teeth separate, and it has force-free spans.
    let h = &a[0]["history"];
    assert_eq!(num(&h["torque_nm"]), 0.5);
    assert!(h["meshes"].as_array().unwrap().iter().any(|m| m["force_n"]
        .as_array()
        .unwrap()
        .iter()
        .any(|f| num(f) == 0.0)));
}

#[test]
fn with_constant_stiffness_the_time_domain_forces_are_the_forced_response_steady_state() {
    // Constant stiffness, linear contact, a 2 µm error on every mesh at its mesh phase: after integrating 300
    // mesh cycles, each mesh's dynamic force (peak less static) is the amplitude of the exact steady state
    // that `forced_response` (fixed frame, the same phasing) gives for the same error. Tolerance 1 %; the
    // 96 samples per cycle alone can miss a peak by 1 − cos(π/96) ≈ 5e-4.
    let speeds = [100.0, 700.0, 1500.0];
    let mut specs = String::from("  - {id: td, kind: mesh_forces, carrier_rpm: [100, 700, 1500], torque_nm: [10], variation: 0, transmission_error_m: 2e-6, separation: false}\n");
    for s in speeds {
        specs.push_str(&format!("  - {{id: fr{s}, kind: forced_response, frame: fixed, speed_rpm: {s}, transmission_error: {{amplitude_m: 2e-6, phasing: mesh}}, responses: [{{body: sun, dir: x}}]}}\n"));
    }
    let a = run(&specs);
    let pts = a[0]["points"].as_array().unwrap();
    for (k, s) in speeds.iter().enumerate() {
        let fr = a[1 + k]["steady_mesh_forces"].as_array().unwrap();
        assert_eq!(fr.len(), 4);
        for f in fr {
            let (mesh, planet) = (f["mesh"].as_str().unwrap(), f["planet"].as_u64().unwrap() as usize - 1);
            let m = &pts[k][mesh];
            let dynamic = num(&m["peak_force_n"][planet]) - num(&m["static_force_n"][planet]);
            let want = num(&f["amplitude_n"]);
            assert!(
                (dynamic - want).abs() <= 0.01 * want,
                "{s} rpm, {mesh} {}: time domain {dynamic} N against steady state {want} N",
                planet + 1
            );
        }
    }
}

#[test]
fn without_separation_doubling_the_torque_and_the_error_doubles_every_force() {
    let a = run("  - {id: one, kind: mesh_forces, carrier_rpm: [100, 400], torque_nm: [3], transmission_error_m: 2e-6, separation: false}\n  - {id: two, kind: mesh_forces, carrier_rpm: [100, 400], torque_nm: [6], transmission_error_m: 4e-6, separation: false}\n");
    let (p1, p2) = (a[0]["points"].as_array().unwrap(), a[1]["points"].as_array().unwrap());
    for (x, y) in p1.iter().zip(p2) {
        // Linear contact with damped mesh modes: the forces repeat every mesh cycle.
        assert_eq!((x["period_cycles"].as_u64(), y["period_cycles"].as_u64()), (Some(1), Some(1)), "{x}");
        for mesh in ["sun_planet", "ring_planet"] {
            assert_eq!(num(&x[mesh]["separation_fraction"]), 0.0);
            for key in ["static_force_n", "peak_force_n"] {
                for (f1, f2) in x[mesh][key].as_array().unwrap().iter().zip(y[mesh][key].as_array().unwrap()) {
                    assert!((num(f2) - 2.0 * num(f1)).abs() <= 1e-7 * num(f2), "{mesh} {key}: {f1} and {f2}");
                }
            }
            assert!((num(&x[mesh]["dynamic_factor"]) - num(&y[mesh]["dynamic_factor"])).abs() < 1e-7);
        }
    }
    // The dynamic part is not trivially small: the variation and the error raise the peaks well above static.
    assert!(num(&p1[0]["sun_planet"]["dynamic_factor"]) > 1.05);
}
