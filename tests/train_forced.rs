//! `train_forced_response`: a one-stage train responds to transmission error exactly as `forced_response`
//! on the same gear (to 1e-9), and a parallel pair on stiff bearings has the closed-form dynamic factor of
//! a two-inertia mesh, ω²/|ω_n² − ω²|.

use serde_json::Value;

fn run(spec: &str) -> Value {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("spec.yaml");
    std::fs::write(&path, spec).unwrap();
    let plan = gearlab::plan(&path).unwrap();
    let r = gearlab::execute(&plan);
    for a in &r.analyses {
        assert!(a.result.is_ok(), "{:?}", a.result.as_ref().err());
    }
    r.results_json()["analyses"].clone()
}

const GEAR: &str = "planets: 4
    pressure_angle_deg: 24.6
    teeth: {sun: 20, planet: 30, ring: 80}
    module_mm: 2
    carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8}}
    ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8}, torsion: {k: 1.0e9}}
    sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8}}
    planet:  {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8}}
    mesh:    {sun_planet: {k: 5.0e8, damping_ratio: 0.03}, ring_planet: {k: 5.0e8, damping_ratio: 0.02}}";

fn f(v: &Value) -> f64 {
    v.as_f64().unwrap()
}

#[test]
fn a_one_stage_train_responds_as_forced_response_on_its_gear() {
    let gear = run(&format!(
        "title: gear
gear:
    {GEAR}
analyses:
  - id: te
    kind: forced_response
    speed_rpm: 1000
    transmission_error: {{amplitude_m: 1.0e-6, phasing: mesh}}
    harmonics: [1, 2]
    responses: [{{body: sun, dir: x}}, {{body: sun, dir: u}}, {{body: planet1, dir: radial}}, {{body: carrier, dir: y}}]
"
    ));
    let train = run(&format!(
        "title: train
train:
  input: s.carrier
  output: s.sun
  stages:
    - id: s
      fixed: ring
      planetary:
        {}
analyses:
  - id: te
    kind: train_forced_response
    speeds_rpm: [1000]
    transmission_error: {{amplitude_m: 1.0e-6}}
    harmonics: [1, 2]
    responses: [{{body: s.sun, dir: x}}, {{body: s.sun, dir: u}}, {{body: s.planet1, dir: x}}, {{body: s.carrier, dir: y}}]
",
        GEAR.replace("\n    ", "\n        ")
    ));
    let (g, t) = (&gear[0], &train[0]);
    let ex = t["excitations"].as_array().unwrap();
    assert_eq!(ex.len(), 2, "one excitation per harmonic: both meshes share the mesh frequency");
    // 80 ring teeth at 1000 rpm of the carrier: 1333.3 Hz, as forced_response's mesh frequency.
    assert!((f(&ex[0]["frequency_hz"][0]) - f(&g["mesh_frequency_hz"])).abs() < 1e-9);
    let mut compared = 0;
    for s in g["steady_state"].as_array().unwrap() {
        let coordinate = format!("s.{}", s["coordinate"].as_str().unwrap());
        let h = s["harmonic"].as_u64().unwrap();
        let r = t["responses"]
            .as_array()
            .unwrap()
            .iter()
            .find(|r| {
                r["coordinate"] == coordinate.as_str()
                    && ex[r["excitation"].as_u64().unwrap() as usize]["harmonic"] == h
            })
            .unwrap_or_else(|| panic!("{coordinate} ×{h}"));
        let (a, b) = (f(&s["amplitude_m"]), f(&r["amplitude"][0]));
        assert!((a - b).abs() <= 1e-9 * a, "{coordinate} ×{h}: forced_response {a}, train {b}");
        let (pa, pb) = (f(&s["phase_rad"]), f(&r["phase_rad"][0]));
        assert!((C(pa) - C(pb)).norm() < 1e-7, "{coordinate} ×{h}: phase {pa} vs {pb}");
        compared += 1;
    }
    assert_eq!(compared, 8);
    // Each mesh's largest force over the planets.
    for (mesh, name) in [("sun_planet", "s sun–planet"), ("ring_planet", "s ring–planet")] {
        for h in [1u64, 2] {
            let top = g["steady_mesh_forces"]
                .as_array()
                .unwrap()
                .iter()
                .filter(|m| m["mesh"] == mesh && m["harmonic"] == h)
                .map(|m| f(&m["amplitude_n"]))
                .fold(0.0, f64::max);
            let ours = t["mesh_forces"]
                .as_array()
                .unwrap()
                .iter()
                .find(|m| m["mesh"] == name && ex[m["excitation"].as_u64().unwrap() as usize]["harmonic"] == h)
                .unwrap();
            assert!((f(&ours["amplitude_n"][0]) - top).abs() <= 1e-9 * top, "{name} ×{h}");
        }
    }
}

/// e^{iφ} of a phase, so phases compare modulo 2π.
#[allow(non_snake_case)]
fn C(phi: f64) -> gearlab::numerics::C64 {
    gearlab::numerics::C64::from_polar(1.0, phi)
}

#[test]
fn a_pair_on_stiff_bearings_has_the_two_inertia_dynamic_factor() {
    let t = run("title: pair
train:
  input: pair.wheel
  output: pair.pinion
  stages:
    - id: pair
      parallel:
        pressure_angle_deg: 20
        module_mm: 3
        mesh: {k: 3.0e8}
        gears:
          - {name: wheel, teeth: 61, mass: 3.0, inertia: 0.02, bearing: {k: 1.0e16}}
          - {name: pinion, teeth: 19, mass: 0.8, inertia: 0.002, bearing: {k: 1.0e16}}
analyses:
  - id: te
    kind: train_forced_response
    speeds_rpm: {from: 100, to: 6000, points: 60}
    transmission_error: {amplitude_m: 1.0e-6}
    responses: [{body: pair.pinion, dir: u}]
");
    let r = &t[0];
    // m_i = J_i/r_bi², r_b = m·Z·cos α/2; the mesh's ω_n² = k(1/m₁ + 1/m₂).
    let rb = |z: f64| 3e-3 * z * 20f64.to_radians().cos() / 2.0;
    let (m1, m2) = (0.02 / rb(61.0).powi(2), 0.002 / rb(19.0).powi(2));
    let wn2 = 3.0e8 * (1.0 / m1 + 1.0 / m2);
    let ex = &r["excitations"][0];
    let force = r["mesh_forces"].as_array().unwrap().iter().find(|m| m["excited"] == true).unwrap();
    for (k, rpm) in r["speeds_rpm"].as_array().unwrap().iter().enumerate() {
        let w = std::f64::consts::TAU * f(&ex["hz_per_rpm"]) * f(rpm);
        let want = w * w / (wn2 - w * w).abs();
        let got = f(&force["factor"][k]);
        // The ω_n² the factor implies, ω²(1 ± 1/factor), against the closed form: the bearings' compliance
        // (k/k_b = 3e-8) moves it by less than 1e-6, while near the resonance the factor itself is that
        // much more sensitive.
        let implied = w * w * (1.0 + if w * w < wn2 { 1.0 } else { -1.0 } / got);
        assert!((implied - wn2).abs() <= 1e-6 * wn2, "{} rpm: factor {got} against {want}", f(rpm));
    }
}
