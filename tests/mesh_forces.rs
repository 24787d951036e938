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
        "  - {id: load, kind: mesh_forces, carrier_rpm: [100], torque_nm: [0.2, 1, 24], transmission_error_m: 5e-6}\n",
    );
    let pts = a[0]["points"].as_array().unwrap();
    let sep = |k: usize| num(&pts[k]["sun_planet"]["separation_fraction"]);
    let df = |k: usize| num(&pts[k]["sun_planet"]["dynamic_factor"]);
    assert!(sep(0) > sep(1) && sep(1) > 0.0 && sep(2) == 0.0, "{pts:?}");
    assert!(df(0) > df(1) && df(1) > df(2) && df(2) > 1.0, "{pts:?}");
}
