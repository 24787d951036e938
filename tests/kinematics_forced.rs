//! Kinematics (thesis section 4.3, Tables 4-1…4-3, 6-1…6-4) and the forced response to transmission error
//! (section 5.3), on the shipped specs `test-rig-kinematics` and `test-rig-forced`.

use gearlab::model::excitation::{te_force, ForceConvention, MeshKind};
use gearlab::model::{self, Frame};
use gearlab::numerics::C64;
use serde_json::Value;
use std::path::Path;

fn first(spec: &str) -> Value {
    let plan = gearlab::plan(Path::new(&format!("specs/{spec}.yaml"))).unwrap();
    let r = gearlab::execute(&plan);
    assert!(r.analyses[0].result.is_ok(), "{:?}", r.analyses[0].result.as_ref().err());
    r.results_json()["analyses"][0].clone()
}

fn close(a: f64, b: f64, decimals: i32) -> bool {
    let s = 10f64.powi(decimals);
    (a * s).round() / s == b
}

#[test]
fn section_4_3_to_the_printed_digits() {
    let k = first("test-rig-kinematics");
    let r = &k["ratios"];
    // Eq. 4.2: carrier/sun 0.3393; the sun turns 2.947 rpm per carrier rpm; eq. 4.3: |carrier/planet| 0.321,
    // the planet turns 3.11 rpm per carrier rpm.
    assert!(close(r["carrier_to_sun"].as_f64().unwrap(), 0.3393, 4));
    assert!(close(r["sun_to_carrier"].as_f64().unwrap(), 2.947, 3));
    assert!(close(r["carrier_to_planet"].as_f64().unwrap().abs(), 0.321, 3));
    assert!(close(r["planet_to_carrier"].as_f64().unwrap().abs(), 3.11, 2));
    // conventions.md: planet absolute −3.1111·Ω_c, spin relative to the carrier −4.111·Ω_c.
    let s = &k["speeds_rpm"];
    assert!((s["planet_absolute"].as_f64().unwrap() + 311.111).abs() < 1e-3);
    assert!((s["planet_relative"].as_f64().unwrap() + 411.111).abs() < 1e-3);
    // Eq. 4.4: 100 rpm carrier → 308.3 Hz; Z_r = Z_s + 2 Z_p = 185.
    assert!(close(k["mesh_frequency_hz"].as_f64().unwrap(), 308.3, 1));
    assert_eq!(k["checks"]["ring_equals_sun_plus_two_planets"], true);
    // Tables 4-1 and 4-2 (mm).
    let d = k["diameters_mm"].as_array().unwrap();
    let get = |g: usize, f: &str| d[g][f].as_f64().unwrap();
    assert!(close(get(0, "tip"), 145.5, 1) && close(get(0, "pitch"), 142.5, 1) && close(get(0, "base"), 133.91, 2));
    assert!(close(get(1, "tip"), 70.5, 1) && close(get(1, "pitch"), 67.5, 1) && close(get(1, "base"), 63.43, 2));
    assert!(close(get(2, "pitch"), 277.5, 1) && close(get(2, "base"), 260.76, 2));
    assert!(close(k["planet_centre_radius_mm"].as_f64().unwrap() * 2.0, 210.0, 0));
    assert!(close(k["circular_pitch_mm"].as_f64().unwrap() / 2.0, 2.356, 3));
    // Contact ratios: the textbook values (conventions.md), not the thesis's 3.125 and 3.29.
    assert!(close(k["contact_ratio"]["sun_planet"].as_f64().unwrap(), 1.791, 3));
    assert!(close(k["contact_ratio"]["ring_planet"].as_f64().unwrap(), 1.903, 3));
    // Two planets on 185 ring teeth mesh out of phase (185/2 is not whole), equal spacing is possible.
    assert_eq!(k["checks"]["planets_in_phase"], false);
    assert_eq!(k["checks"]["equal_spacing_assembly"], true);
    // Torques: equilibrium and power balance (eq. 4.5 for the input).
    let t = &k["torques_nm"];
    let (tc, ts, tr) = (t["carrier"].as_f64().unwrap(), t["sun"].as_f64().unwrap(), t["ring"].as_f64().unwrap());
    assert!((tc + ts + tr).abs() < 1e-9 * tc.abs());
    assert!((tc - 60.0 * 745.7 / (std::f64::consts::TAU * 100.0)).abs() < 1e-9 * tc);
    assert!((tc * 100.0 + ts * s["sun"].as_f64().unwrap()).abs() < 1e-9 * tc * 100.0);
}

#[test]
fn tables_6_1_to_6_4_mesh_frequencies_from_speeds() {
    let k = first("test-rig-kinematics");
    let ops = k["operating_points"].as_array().unwrap();
    // Table 6-4 (carrier speeds at 100 Ω): eq. 6.1 gives 237.4 … 407.0 Hz; the thesis's text quotes 407 Hz at
    // 132 rpm and its spectra show the printed values within 1.1 %.
    let t64: Vec<f64> = ops[3]["mesh_frequency_hz"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert!(close(t64[5], 407.0, 0));
    assert!(close(t64[2], 308.3, 1));
    for op in ops {
        let pred = op["mesh_frequency_hz"].as_array().unwrap();
        let meas = op["measured_mesh_hz"].as_array().unwrap();
        for (p, m) in pred.iter().zip(meas) {
            let (p, m) = (p.as_f64().unwrap(), m.as_f64().unwrap());
            // Measured spectral peaks agree with eq. 6.1 within 4.2 % (the sun tachometer at 267 rpm is the worst).
            assert!((p - m).abs() / m < 0.042, "{}: {p} vs {m}", op["label"]);
        }
    }
    // Eq. 6.1 is the same through any member: 332 rpm sun ↔ carrier 332·0.3393 rpm.
    let sun = ops[1]["mesh_frequency_hz"][0].as_f64().unwrap();
    assert!((sun - 185.0 * 332.0 * 95.0 / 280.0 / 60.0).abs() < 1e-9);
}

#[test]
fn steady_state_and_time_domain_agree_to_one_percent() {
    let f = first("test-rig-forced");
    assert!(close(f["mesh_frequency_hz"].as_f64().unwrap(), 308.3, 1));
    for a in f["time_domain"]["amplitudes"].as_array().unwrap() {
        assert!(a["difference_percent"].as_f64().unwrap().abs() < 1.0, "{a}");
    }
    // Figures 5-15/5-16: the mesh frequency dominates every acceleration PSD; in the carrier's x PSD the
    // transient shows 44 Hz and 162 Hz peaks.
    let psd = &f["time_domain"]["psd"];
    let freqs: Vec<f64> = psd["frequencies_hz"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    for c in psd["channels"].as_array().unwrap() {
        assert!((c["peak_hz"].as_f64().unwrap() - 308.3).abs() <= 2.0, "{}", c["coordinate"]);
    }
    let cx: Vec<f64> =
        psd["channels"][0]["psd_m2_s4_per_hz"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    let level = |f0: f64| {
        let i = freqs.iter().position(|f| (f - f0).abs() < 1e-9).unwrap();
        10.0 * cx[i].log10()
    };
    assert!(level(44.0) > level(36.0) + 5.0 && level(44.0) > level(52.0) + 5.0);
    assert!(level(164.0) > level(140.0) + 20.0 && level(164.0) > level(190.0) + 20.0);
}

#[test]
fn in_phase_errors_on_both_planets_give_no_translation() {
    // conventions.md: in-phase transmission error on both planets gives exactly zero x, y response.
    let plan = gearlab::plan(Path::new("specs/test-rig-forced.yaml")).unwrap();
    let m = model::build(plan.gear().unwrap());
    let sys = m.system(Frame::Fixed, 0.0, true);
    let f = te_force(
        &m,
        plan.gear().unwrap(),
        &[MeshKind::SunPlanet, MeshKind::RingPlanet],
        &[1, 2],
        1e-6,
        1,
        None,
        ForceConvention::Consistent,
        false,
    );
    let n = m.n();
    let w = std::f64::consts::TAU * 308.3;
    let d = faer::Mat::<C64>::from_fn(n, n, |i, j| C64::new(sys.k[(i, j)] - w * w * sys.m[(i, j)], w * sys.c[(i, j)]));
    let rhs = faer::Mat::<C64>::from_fn(n, 1, |i, _| f[i]);
    use faer::linalg::solvers::Solve;
    let x = d.partial_piv_lu().solve(&rhs);
    let big = (0..n).map(|i| x[(i, 0)].norm()).fold(0.0, f64::max);
    for (i, dof) in m.dofs.iter().enumerate() {
        if dof.body.is_central() && dof.dir != model::Dir::U {
            assert!(x[(i, 0)].norm() <= 1e-9 * big, "{}: {}", dof.label(), x[(i, 0)]);
        }
    }
    assert!(big > 0.0);
}
