//! A two-stage train with random parameters, read from a spec as users write it, assembled by gearlab and
//! by an independent numpy assembly from Lin & Parker's equations (tests/oracles/train.py): M, C, K, G,
//! K_d and K_Ω at unit input speed agree to 1e-9 of each matrix's largest entry.

mod common;

use gearlab::input::Plant;

/// A small deterministic generator (xorshift), so the case is random but reproducible.
struct Rng(u64);
impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn a_random_two_stage_train_is_assembled_as_numpy_assembles_it() {
    compare(false);
}

#[test]
fn a_random_train_with_stepped_planets_is_assembled_as_numpy_assembles_it() {
    compare(true);
}

fn compare(stepped: bool) {
    let mut r = Rng(if stepped { 0x2545_f491_4f6c_dd1d } else { 0x9e37_79b9_7f4a_7c15 });
    let mut v = |lo: f64, hi: f64| r.uniform(lo, hi);
    let (alpha, alpha_pair, line) = (v(18.0, 26.0), v(18.0, 25.0), v(-40.0, 40.0));
    let body = |v: &mut dyn FnMut(f64, f64) -> f64| (v(0.5, 8.0), v(0.3, 6.0), v(1e7, 1e9), v(0.0, 200.0));
    let (carrier, ring, sun, planet) = (body(&mut v), body(&mut v), body(&mut v), body(&mut v));
    let (ku_ring, k_sp, k_rp) = (v(1e8, 1e10), v(1e8, 1e9), v(1e8, 1e9));
    let (wheel, pinion) = ((v(2.0, 9.0), v(0.01, 0.08), v(1e8, 1e9)), (v(0.3, 2.0), v(0.001, 0.01), v(1e8, 1e9)));
    let (k_mesh, j_rotor, j_gen) = (v(1e8, 1e9), v(0.5, 5.0), v(0.01, 0.1));
    let shafts = [v(1e4, 1e6), v(1e4, 1e6), v(1e4, 1e6)];
    // Stepped planets: a ring-side step of 17 teeth (the ring's module then 2·a/(80 − 17)) at its own
    // operating pressure angle.
    let alpha_ring = if stepped { v(19.0, 27.0) } else { alpha };
    let teeth = if stepped {
        "{sun: 22, planet: 29, planet_ring_side: 17, ring: 80}"
    } else {
        "{sun: 22, planet: 29, ring: 80}"
    };
    let b = |(m, j, k, c): (f64, f64, f64, f64)| format!("{{mass: {m}, inertia_r2: {j}, bearing: {{k: {k}, c: {c}}}}}");
    let spec = format!(
        "title: oracle
train:
  input: rotor
  output: generator
  stages:
    - id: pair
      parallel:
        pressure_angle_deg: {alpha_pair}
        module_mm: 3
        centre_line_deg: {line}
        mesh: {{k: {k_mesh}}}
        gears:
          - {{name: wheel, teeth: 67, mass: {wm}, inertia: {wj}, bearing: {{k: {wk}}}}}
          - {{name: pinion, teeth: 23, mass: {pm}, inertia: {pj}, bearing: {{k: {pk}}}}}
    - id: planetary
      fixed: ring
      planetary:
        planets: 4
        pressure_angle_deg: {{sun: {alpha}, ring: {alpha_ring}}}
        teeth: {teeth}
        module_mm: 2
        carrier: {carrier}
        ring: {{mass: {rm}, inertia_r2: {rj}, bearing: {{k: {rk}, c: {rc}}}, torsion: {{k: {ku_ring}}}}}
        sun: {sun}
        planet: {planet}
        mesh: {{sun_planet: {{k: {k_sp}}}, ring_planet: {{k: {k_rp}}}}}
        centrifugal_preload: false
  inertias:
    - {{id: rotor, inertia: {j_rotor}}}
    - {{id: generator, inertia: {j_gen}}}
  shafts:
    - {{between: [rotor, pair.pinion], k: {s0}}}
    - {{between: [pair.wheel, planetary.carrier], k: {s1}}}
    - {{between: [planetary.sun, generator], k: {s2}}}
analyses:
  - {{id: modes, kind: train_modal}}
",
        wm = wheel.0,
        wj = wheel.1,
        wk = wheel.2,
        pm = pinion.0,
        pj = pinion.1,
        pk = pinion.2,
        carrier = b(carrier),
        rm = ring.0,
        rj = ring.1,
        rk = ring.2,
        rc = ring.3,
        sun = b(sun),
        planet = b(planet),
        s0 = shafts[0],
        s1 = shafts[1],
        s2 = shafts[2],
    );
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("train.yaml");
    std::fs::write(&path, &spec).unwrap();
    let (src, file) = gearlab::plan::load(&path).unwrap();
    let plan = gearlab::plan::check(src, file).unwrap();
    let Plant::Train(p) = &plan.plant else { panic!("a train") };
    let t = gearlab::model::train::build(p);
    // I/r² of the pair's gears as gearlab resolved them from the inertias and base radii.
    let pair_j: Vec<f64> = match &p.stages[0].kind {
        gearlab::model::train::StageKind::Parallel(pp) => pp.gears.iter().map(|g| g.body.inertia_r2).collect(),
        _ => unreachable!(),
    };
    let bj =
        |(m, j, k, c): (f64, f64, f64, f64), ku: f64| serde_json::json!({"m": m, "j": j, "k": k, "c": c, "ku": ku});
    let input = serde_json::json!({
        "planetary": {
            "psi_deg": [0.0, 90.0, 180.0, 270.0], "alpha_deg": alpha, "teeth": if stepped { serde_json::json!([22, 29, 80, 17]) } else { serde_json::json!([22, 29, 80]) },
            "alpha_ring_deg": alpha_ring, "module_mm": 2.0,
            "carrier": bj(carrier, 0.0), "ring": bj(ring, ku_ring), "sun": bj(sun, 0.0), "planet": bj(planet, 0.0),
            "k_sp": k_sp, "k_rp": k_rp,
        },
        "parallel": {
            "teeth": [67, 23], "module_mm": 3.0, "alpha_deg": alpha_pair, "centre_line_deg": line, "k_mesh": k_mesh,
            "gears": [{"m": wheel.0, "j": pair_j[0], "k": wheel.2}, {"m": pinion.0, "j": pair_j[1], "k": pinion.2}],
        },
        "rotor_inertia": j_rotor, "generator_inertia": j_gen, "shafts": shafts,
    });
    let Some(theirs) = common::numpy_oracle("tests/oracles/train.py", &input) else { return };
    let m = &t.model;
    assert_eq!(m.n(), 6 + 3 * 7 + 2);
    for (name, ours) in [("m", &m.m), ("c", &m.c), ("k", &m.k), ("g", &m.g), ("kd", &m.kd), ("k_omega", &m.k_omega)] {
        let rows = theirs[name].as_array().unwrap();
        let top = (0..m.n())
            .flat_map(|i| (0..m.n()).map(move |j| (i, j)))
            .fold(0.0f64, |a, (i, j)| a.max(ours[(i, j)].abs()));
        assert!(top > 0.0, "{name} is not all zero");
        for (i, row) in rows.iter().enumerate() {
            for (j, x) in row.as_array().unwrap().iter().enumerate() {
                let x = x.as_f64().unwrap();
                assert!(
                    (ours[(i, j)] - x).abs() <= 1e-9 * top,
                    "{name}[{i}, {j}]: gearlab {} against numpy {x}",
                    ours[(i, j)]
                );
            }
        }
    }
}
