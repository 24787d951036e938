//! Unit tests of the model against analytic results.

use super::*;
use crate::model::modes::{self, ModeType};
use crate::numerics;

/// Lin & Parker's benchmark gear (thesis Table 3-1, carrier 5.43 kg).
pub(crate) fn lin_parker(n: usize) -> GearParams {
    let body =
        |mass, inertia_r2, k| Body { mass, inertia_r2, x: Axis::spring(k), y: Axis::spring(k), u: Axis::spring(0.0) };
    let mut ring = body(2.35, 3.0, 1e8);
    ring.u = Axis::spring(1e9);
    GearParams {
        planets: Planets::Equal(n),
        alpha_sun_deg: 24.6,
        alpha_ring_deg: 24.6,
        carrier: body(5.43, 6.29, 1e8),
        ring,
        sun: body(0.4, 0.39, 1e8),
        planet: body(0.66, 0.61, 1e8),
        sun_planet: Mesh::spring(5e8),
        ring_planet: Mesh::spring(5e8),
        remove_ring: false,
        planet_damping: PlanetDamping::Ground,
        centrifugal_preload: false,
        teeth: None,
        module_mm: None,
        planet_step: None,
    }
}

fn max_abs(m: &Mat<f64>) -> f64 {
    let mut a = 0.0f64;
    for i in 0..m.nrows() {
        for j in 0..m.ncols() {
            a = a.max(m[(i, j)].abs());
        }
    }
    a
}

fn freqs(p: &GearParams) -> Vec<f64> {
    let m = build(p);
    let (modes, _) = modes::solve(&m, &m.system(Frame::Fixed, 0.0, true), 1e-6).unwrap();
    modes.iter().map(|m| m.frequency_hz).collect()
}

#[test]
fn single_mass_on_isotropic_springs() {
    // ω = √(k/m): m = 2 kg, k = 2e6 N/m → 1000 rad/s (thesis 3.4.1).
    let (m, k) = (2.0, 2.0e6);
    let sys = SecondOrder {
        m: Mat::from_fn(2, 2, |i, j| if i == j { m } else { 0.0 }),
        c: Mat::zeros(2, 2),
        k: Mat::from_fn(2, 2, |i, j| if i == j { k } else { 0.0 }),
        kh: None,
    };
    let r = numerics::sym_definite(&sys.k, &sys.m).unwrap();
    for w2 in r.omega2 {
        assert!((w2.sqrt() - 1000.0).abs() < 1e-9 * 1000.0);
    }
}

#[test]
fn single_mass_in_rotating_frame_splits_into_omega_plus_minus_speed() {
    // Thesis 3.4.1: a mass on isotropic springs seen from a frame rotating at Ω has poles i(ω ± Ω), exactly.
    let (m, k, om) = (2.0, 2.0e6, 150.0);
    let sys = SecondOrder {
        m: Mat::from_fn(2, 2, |i, j| if i == j { m } else { 0.0 }),
        c: Mat::from_fn(2, 2, |i, j| match (i, j) {
            (0, 1) => -2.0 * m * om,
            (1, 0) => 2.0 * m * om,
            _ => 0.0,
        }),
        k: Mat::from_fn(2, 2, |i, j| if i == j { k - om * om * m } else { 0.0 }),
        kh: None,
    };
    let mut w: Vec<f64> =
        numerics::state_space(&sys).unwrap().iter().filter(|p| p.s.im > 0.0).map(|p| p.s.im).collect();
    w.sort_by(f64::total_cmp);
    assert_eq!(w.len(), 2);
    assert!((w[0] - (1000.0 - om)).abs() < 1e-9 * 1000.0, "{w:?}");
    assert!((w[1] - (1000.0 + om)).abs() < 1e-9 * 1000.0, "{w:?}");
}

#[test]
fn matrices_have_the_right_symmetry() {
    for n in 1..=7 {
        let mut p = lin_parker(n);
        p.carrier.x.damping = Damping::Coefficient(30.0);
        p.carrier.y.damping = Damping::Coefficient(30.0);
        p.planet.x.damping = Damping::Ratio(0.01);
        p.planet.y.damping = Damping::Ratio(0.01);
        p.sun_planet.loss_factor = 0.02;
        let m = build(&p);
        assert_eq!(m.n(), 3 * (n + 3));
        for (name, a, sign) in [
            ("M", &m.m, 1.0),
            ("K", &m.k, 1.0),
            ("C", &m.c, 1.0),
            ("K_h", &m.kh, 1.0),
            ("K_Ω", &m.k_omega, 1.0),
            ("G", &m.g, -1.0),
            ("K_d", &m.kd, -1.0),
        ] {
            let asym = &a.transpose().to_owned() - &(a * crate::numerics::Scale(sign));
            assert!(
                max_abs(&asym) <= 1e-12 * max_abs(a).max(1.0),
                "{name} is not {} for N = {n}",
                if sign > 0.0 { "symmetric" } else { "skew" }
            );
        }
        assert!(max_abs(&m.g) > 0.0 && max_abs(&m.kd) > 0.0);
    }
}

#[test]
fn frequencies_do_not_depend_on_where_the_first_planet_is() {
    // Rotating every planet by the same angle rotates the whole gear: eigenvalues are invariant.
    let base = freqs(&lin_parker(4));
    for shift in [13.0, 45.0, 97.5, 200.0] {
        let mut p = lin_parker(4);
        p.planets = Planets::Angles((0..4).map(|i| shift + 90.0 * i as f64).collect());
        for (a, b) in base.iter().zip(freqs(&p)) {
            assert!((a - b).abs() <= 1e-9 * a.max(1.0), "shift {shift}: {a} vs {b}");
        }
    }
    // Unequal spacing too.
    let mut p = lin_parker(3);
    p.planets = Planets::Angles(vec![0.0, 100.0, 230.0]);
    let a = freqs(&p);
    p.planets = Planets::Angles(vec![30.0, 130.0, 260.0]);
    for (x, y) in a.iter().zip(freqs(&p)) {
        assert!((x - y).abs() <= 1e-9 * x.max(1.0));
    }
}

#[test]
fn rotating_frame_at_zero_speed_equals_fixed_frame() {
    let m = build(&lin_parker(4));
    let fixed = m.system(Frame::Fixed, 0.0, true);
    let rot = m.system(Frame::Rotating, 0.0, true);
    assert!(max_abs(&(&fixed.k - &rot.k)) == 0.0 && max_abs(&(&fixed.c - &rot.c)) == 0.0);
}

#[test]
fn state_space_agrees_with_the_symmetric_solver_when_undamped() {
    let m = build(&lin_parker(4));
    let sys = m.system(Frame::Fixed, 0.0, true);
    let sym = numerics::sym_definite(&sys.k, &sys.m).unwrap();
    let mut ss: Vec<f64> =
        numerics::state_space(&sys).unwrap().iter().filter(|p| p.s.im > 1.0).map(|p| p.s.im).collect();
    ss.sort_by(f64::total_cmp);
    let sym: Vec<f64> = sym.omega2.iter().filter(|w| **w > 1.0).map(|w| w.sqrt()).collect();
    assert_eq!(ss.len(), sym.len());
    for (a, b) in ss.iter().zip(&sym) {
        assert!((a - b).abs() <= 1e-8 * b, "{a} vs {b}");
    }
}

#[test]
fn classifies_lin_parker_modes_with_the_right_counts() {
    // Lin & Parker: N+... 6 rotational, 12 translational (6 pairs), 3(N−3) planet modes for N ≥ 4.
    for n in 3..=6 {
        let m = build(&lin_parker(n));
        let (modes, _) = modes::solve(&m, &m.system(Frame::Fixed, 0.0, true), 1e-6).unwrap();
        let count = |t| modes.iter().filter(|m| m.kind == t).count();
        assert_eq!(count(ModeType::Rotational), 6, "N = {n}");
        assert_eq!(count(ModeType::Translational), 12, "N = {n}");
        assert_eq!(count(ModeType::Planet), 3 * (n - 3), "N = {n}");
        for md in &modes {
            let expect = match md.kind {
                ModeType::Rotational => 1,
                ModeType::Translational => 2,
                _ => n - 3,
            };
            assert_eq!(md.multiplicity, expect, "N = {n}, {} Hz", md.frequency_hz);
        }
    }
}

#[test]
fn removing_the_ring_removes_its_dofs() {
    let mut p = lin_parker(2);
    p.remove_ring = true;
    let m = build(&p);
    assert_eq!(m.n(), 12);
    assert!(m.index(BodyId::Ring, Dir::X).is_none());
}

#[test]
fn damping_ratio_converts_by_eq_4_20() {
    // Table 4-6: ring torsional damping 661 = 2·0.01·√(2.54e8 · 4.30); carrier 19.65 = 2·0.01·√(0.965e6 · 1).
    let a = Axis { k: 2.54e8, damping: Damping::Ratio(0.01), loss_factor: 0.0 };
    assert!((a.c(4.30) - 661.0).abs() < 0.5);
    let a = Axis { k: 0.965e6, damping: Damping::Ratio(0.01), loss_factor: 0.0 };
    assert!((a.c(1.0) - 19.65).abs() < 0.005);
}

#[test]
fn tracker_follows_shapes_through_a_crossing() {
    // Two uncoupled oscillators whose frequencies cross: sorted by frequency they swap, tracked they don't.
    use crate::numerics::C64;
    let mode = |f: f64, which: usize| modes::Mode {
        frequency_hz: f,
        damping_ratio: 0.0,
        pole: C64::new(0.0, f),
        kind: ModeType::Mixed,
        multiplicity: 1,
        shape: (0..2).map(|i| C64::new(f64::from(i == which), 0.0)).collect(),
        real_pair: false,
    };
    let mut prev = vec![mode(10.0, 0), mode(20.0, 1)];
    for step in 1..=20 {
        let t = step as f64;
        let (fa, fb) = (10.0 + t, 20.0 - t);
        let mut next = vec![mode(fa, 0), mode(fb, 1)];
        next.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz));
        let predicted: Vec<f64> = prev.iter().map(|m| m.frequency_hz).collect();
        prev = modes::track(&prev, &predicted, next);
        assert_eq!(prev[0].shape[0].re, 1.0, "step {step}");
        assert!((prev[0].frequency_hz - fa).abs() < 1e-12);
    }
}

#[test]
fn hysteretic_receptance_peak_is_one_over_k_eta() {
    // SDOF with stiffness k(1 + iη): |H(ω_n)| = 1/(kη) exactly at ω_n = √(k/m).
    let (m, k, eta) = (2.0, 8.0e6, 0.02);
    let sys = SecondOrder {
        m: Mat::from_fn(1, 1, |_, _| m),
        c: Mat::zeros(1, 1),
        k: Mat::from_fn(1, 1, |_, _| k),
        kh: Some(Mat::from_fn(1, 1, |_, _| k * eta)),
    };
    let h = numerics::receptance(&sys, (k / m).sqrt(), &[0]).unwrap();
    assert!((h[0][0].norm() - 1.0 / (k * eta)).abs() < 1e-12 / (k * eta));
    // And the state-space pole: s² = −(k/m)(1 + iη).
    let p = numerics::state_space(&sys).unwrap();
    for pole in p {
        let s2 = pole.s * pole.s;
        assert!((s2 + numerics::C64::new(k / m, k / m * eta)).norm() < 1e-9 * k / m);
    }
}
