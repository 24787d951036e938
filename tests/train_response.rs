//! Responses of gear trains:
//! - `train_forced_response`: a one-stage train responds to transmission error exactly as `forced_response`
//!   on the same gear (to 1e-9), and a parallel pair on stiff bearings has the closed-form dynamic factor
//!   of a two-inertia mesh, ω²/|ω_n² − ω²|;
//! - `frf` on a train: two inertias on a shaft against the closed-form receptances, and a one-stage train
//!   as its gear.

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
        // A response the planets' phasing cancels is rounding in forced_response (1e-21 m) and exactly 0 here
        // (below 1e-9 of the error).
        assert!((a - b).abs() <= 1e-9 * a + 1e-9 * 1e-6, "{coordinate} ×{h}: forced_response {a}, train {b}");
        let (pa, pb) = (f(&s["phase_rad"]), f(&r["phase_rad"][0]));
        assert!(b == 0.0 || (C(pa) - C(pb)).norm() < 1e-7, "{coordinate} ×{h}: phase {pa} vs {pb}");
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

/// `frf` on a train: two inertias on a shaft (motor J₁, load J₂, k) against the closed form of the 2×2
/// dynamic stiffness, det = ω⁴J₁J₂ − ω²k(J₁ + J₂): H₁₁ = (k − ω²J₂)/det at the motor, H₂₁ = k/det across
/// (to 1e-8 dB).
#[test]
fn frf_on_a_train_gives_the_two_inertia_receptances() {
    let t = run("title: two inertias
train:
  input: motor
  output: load
  # A train needs a stage: a small pair hangs on the load by a shaft of 1e-9 N·m/rad, which moves the two
  # inertias' receptances by ~1e-9/(ω²·J₂) ≈ 5e-11 at 1 Hz and less above.
  stages:
    - id: pair
      parallel:
        pressure_angle_deg: 20
        module_mm: 2
        mesh: {k: 1.0e8}
        gears:
          - {name: wheel, teeth: 40, mass: 0.5, inertia: 1.0e-4, bearing: {k: 1.0e8}}
          - {name: pinion, teeth: 20, mass: 0.2, inertia: 1.0e-5, bearing: {k: 1.0e8}}
  inertias:
    - {id: motor, inertia: 0.02}
    - {id: load, inertia: 0.5}
  shafts:
    - {between: [motor, load], k: 4.0e4}
    - {between: [load, pair.wheel], k: 1.0e-9}
analyses:
  - id: h
    kind: frf
    frequency_hz: {from: 1, to: 400, points: 57}
    points: [{body: motor, dir: u}]
    transfers: [{response: {body: load, dir: θ}, excitation: {body: motor, dir: u}}]
");
    let r = &t[0];
    let (j1, j2, k) = (0.02, 0.5, 4.0e4);
    assert_eq!(r["curves"][0]["label"], "motor.θ");
    assert_eq!(r["curves"][1]["label"], "load.θ / motor.θ");
    for (i, fq) in r["frequencies_hz"].as_array().unwrap().iter().enumerate() {
        let w2 = (std::f64::consts::TAU * f(fq)).powi(2);
        let det = w2 * w2 * j1 * j2 - w2 * k * (j1 + j2);
        for (c, want) in [(0, (k - w2 * j2) / det), (1, k / det)] {
            let db = f(&r["curves"][c]["speeds"][0]["magnitude_db"][i]);
            let want_db = 20.0 * want.abs().log10();
            assert!((db - want_db).abs() < 1e-8, "curve {c} at {} Hz: {db} dB against {want_db} dB", f(fq));
        }
    }
}

/// `frf` on a one-stage train is `frf` on its gear: the same receptances at the same coordinates and
/// (carrier input) speeds, to 1e-9 dB.
#[test]
fn frf_on_a_one_stage_train_is_frf_on_its_gear() {
    let body = "
    frequency_hz: {from: 100, to: 5000, points: 200}
    speeds_rpm: [0, 2000]";
    let gear = run(&format!("title: gear\ngear:\n    {GEAR}\nanalyses:\n  - id: h\n    kind: frf{body}\n    frame: rotating\n    points: [{{body: sun, dir: x}}, {{body: planet2, dir: tangential}}]\n"));
    let train = run(&format!(
        "title: train\ntrain:\n  input: s.carrier\n  output: s.sun\n  stages:\n    - id: s\n      fixed: ring\n      planetary:\n        {}\nanalyses:\n  - id: h\n    kind: frf{body}\n    points: [{{body: s.sun, dir: x}}, {{body: s.planet2, dir: y}}]\n",
        GEAR.replace("\n    ", "\n        ")
    ));
    for c in 0..2 {
        for s in 0..2 {
            let (a, b) = (
                &gear[0]["curves"][c]["speeds"][s]["magnitude_db"],
                &train[0]["curves"][c]["speeds"][s]["magnitude_db"],
            );
            for (x, y) in a.as_array().unwrap().iter().zip(b.as_array().unwrap()) {
                assert!((f(x) - f(y)).abs() < 1e-9, "curve {c}, speed {s}: {x} vs {y}");
            }
        }
    }
    assert_eq!(train[0]["curves"][1]["label"], "s.planet2.tangential");
    assert_eq!(train[0]["frame"], "rotating");
}

/// A chain through an idler on bearings 1e9 times its meshes is torsional: u_j (masses J_j/r_j²) and a mesh
/// spring k on u₀ + u₁ and on u₁ + u₂. Each idler mesh's error is an excitation of its own, and the error
/// E on mesh 0 gives −k·E·b₀ and the mesh forces k·(b₀·u + E) and k·(b₁·u), against the 3×3 solve here (to
/// 1e-6: the bearings' compliance); `train_kinematics` gives one mesh frequency for the chain, 21·n/60, and
/// the wheel at +21/55 of the pinion.
#[test]
fn an_idler_chain_s_meshes_are_excited_one_at_a_time() {
    let spec = "title: idler
train:
  input: drive.pinion
  output: drive.wheel
  stages:
    - id: drive
      parallel:
        module_mm: 2
        pressure_angle_deg: 20
        centre_lines_deg: [10, -50]
        mesh: {k: 2.0e8}
        gears:
          - {name: pinion, teeth: 21, mass: 0.4, inertia: 2.0e-4, bearing: {k: 2.0e17}}
          - {name: idler, teeth: 34, mass: 0.7, inertia: 8.0e-4, bearing: {k: 2.0e17}}
          - {name: wheel, teeth: 55, mass: 1.6, inertia: 4.0e-3, bearing: {k: 2.0e17}}
analyses:
  - id: kin
    kind: train_kinematics
    speed_rpm: 3000
  - id: te
    kind: train_forced_response
    speeds_rpm: [500, 1500, 4000, 9000]
    transmission_error: {amplitude_m: 1.0e-6}
    responses: [{body: drive.idler, dir: u}]
  - id: modes
    kind: train_modal
";
    let r = run(spec);
    // On such bearings the torsional modes are rotational (the bearings' share of their energy is
    // ~(k/k_b)² ≈ 1e-18), the bearing modes (near √(k_b/m)/2π ≈ 1e8 Hz) mixed.
    for m in r[2]["modes"].as_array().unwrap() {
        let want = if f(&m["frequency_hz"]) < 1e6 { "rotational" } else { "mixed" };
        assert_eq!(m["type"], want, "mode at {} Hz", m["frequency_hz"]);
    }
    assert_eq!(r[2]["modes"].as_array().unwrap().len(), 9);
    let kin = &r[0];
    assert_eq!(kin["meshes"].as_array().unwrap().len(), 1);
    assert_eq!(kin["meshes"][0]["mesh"], "pinion–idler–wheel meshes");
    assert!((f(&kin["meshes"][0]["mesh_hz"]) - 21.0 * 3000.0 / 60.0).abs() < 1e-9);
    assert!((f(&kin["output_per_input"]) - 21.0 / 55.0).abs() < 1e-12);
    let te = &r[1];
    let names: Vec<&str> = te["excitations"].as_array().unwrap().iter().map(|e| e["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["drive pinion–idler mesh ×1", "drive idler–wheel mesh ×1"]);
    let (k, e) = (2.0e8, 1.0e-6);
    let rb = |z: f64| 2e-3 * z * 20f64.to_radians().cos() / 2.0;
    let m = [(2.0e-4, 21.0), (8.0e-4, 34.0), (4.0e-3, 55.0)].map(|(j, z)| j / (rb(z) * rb(z)));
    for (s, rpm) in te["speeds_rpm"].as_array().unwrap().iter().enumerate() {
        let w2 = (std::f64::consts::TAU * 21.0 * f(rpm) / 60.0).powi(2);
        for (ex, b) in [(0usize, [1.0, 1.0, 0.0]), (1, [0.0, -1.0, -1.0])] {
            // D = k(b₀b₀ᵀ + b₁b₁ᵀ) − ω²M, D·u = −k·E·b_ex.
            let d = [[k - w2 * m[0], k, 0.0], [k, 2.0 * k - w2 * m[1], k], [0.0, k, k - w2 * m[2]]];
            let rhs = b.map(|c| -k * e * c);
            let u = solve3(d, rhs);
            let force =
                [k * (u[0] + u[1] + if ex == 0 { e } else { 0.0 }), k * (-u[1] - u[2] + if ex == 1 { e } else { 0.0 })];
            let got: Vec<&Value> =
                te["mesh_forces"].as_array().unwrap().iter().filter(|m| m["excitation"] == ex).collect();
            assert_eq!(got.len(), 2);
            for (j, mf) in got.iter().enumerate() {
                assert_eq!(mf["excited"], j == ex, "mesh {j} under excitation {ex}");
                let a = f(&mf["amplitude_n"][s]);
                assert!(
                    (a - force[j].abs()).abs() <= 1e-6 * force[j].abs(),
                    "{rpm} rpm, excitation {ex}, mesh {j}: {a} against {}",
                    force[j].abs()
                );
            }
            let idler = te["responses"].as_array().unwrap().iter().find(|x| x["excitation"] == ex).unwrap();
            assert!((f(&idler["amplitude"][s]) - u[1].abs()).abs() <= 1e-6 * u[1].abs());
        }
    }
}

/// Cramer's rule for a 3×3 system.
fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> [f64; 3] {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(a);
    [0, 1, 2].map(|c| {
        let mut m = a;
        for r in 0..3 {
            m[r][c] = b[r];
        }
        det(m) / d
    })
}
