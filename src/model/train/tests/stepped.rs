//! Stepped (compound) planets: the rigid-body motion against the stepped Willis equation, the mode structure
//! of Kiracofe & Parker's theorem, and the two mesh frequencies.

use super::*;
use crate::model::modes::{self, ModeType};

/// A stage of `planets` equally spaced stepped planets: Z_s = 24, the sun-side step Z_p1 = 38 and the
/// ring-side step Z_p2 = 21 (modules 2 and 3 mm), Z_r = 79, with the sun–planet and ring–planet operating
/// pressure angles 22° and 24.5°; radii as the planner resolves them.
fn stepped(planets: usize, ring_torsion: f64) -> Stage {
    let t = Teeth { sun: 24, planet: 38, ring: 79, planet_ring: Some(21) };
    let mut g = gear(planets, t, 22.0, ring_torsion);
    g.alpha_ring_deg = 24.5;
    let a = 2e-3 * f64::from(t.sun + t.planet) / 2.0;
    let beta = a * 22f64.to_radians().cos() / f64::from(t.sun + t.planet);
    let beta_r = a * 24.5f64.to_radians().cos() / f64::from(t.ring - 21);
    g.planet_step = Some(beta_r * 21.0 / (beta * f64::from(t.planet)));
    let radii = StageRadii { sun: beta * 24.0, planet: beta * 38.0, ring: beta_r * 79.0, carrier: a };
    Stage {
        name: "s1".into(),
        kind: StageKind::Planetary(Box::new(Planetary { gear: g, fixed: Central::Ring, radii })),
    }
}

fn one_stage(st: Stage) -> TrainParams {
    TrainParams {
        stages: vec![st],
        inertias: vec![],
        shafts: vec![],
        input: MemberRef::Central { stage: 0, member: Central::Carrier },
        output: MemberRef::Central { stage: 0, member: Central::Sun },
    }
}

/// The free stage's rigid-body motion (the null vector of K, ring held) turns the sun and the planets at
/// the stepped Willis speeds: the sun 1 + Z_r·Z_p1/(Z_s·Z_p2) times the carrier, a planet relative to the
/// carrier −(Z_s/Z_p1)(Ω_s − Ω_c); so the model's ρ·u_n on the ring mesh rolls as the kinematics do, to 1e-9.
#[test]
fn a_stepped_stage_s_rigid_body_mode_turns_at_the_stepped_willis_speeds() {
    let p = one_stage(stepped(4, 1e9));
    let t = build(&p);
    let speeds = kinematics::solve(&p).unwrap();
    let (zs, zp1, zp2, zr) = (24.0, 38.0, 21.0, 79.0);
    let sun = speeds.ratio(MemberRef::Central { stage: 0, member: Central::Sun });
    assert!((sun - (1.0 + zr * zp1 / (zs * zp2))).abs() < 1e-12, "{sun}");
    assert!((speeds.planets[0] - (1.0 - zs / zp1 * (sun - 1.0))).abs() < 1e-12);
    let mode = rigid_body_mode(&t);
    let (i_c, r_c) = t.rotation(&p, p.input);
    let theta_c = mode[i_c] / r_c;
    let (i_s, r_s) = t.rotation(&p, MemberRef::Central { stage: 0, member: Central::Sun });
    assert!((mode[i_s] / r_s / theta_c - sun).abs() < 1e-9 * sun);
    // A planet's u = r_bp1·θ_p, θ_p its absolute rotation in the carrier frame.
    let labels = t.labels();
    let i_p = labels.iter().position(|l| l == "s1.planet1.u").unwrap();
    let r_p1 = p.planetary(0).unwrap().radii.planet;
    let planet = mode[i_p] / r_p1 / theta_c;
    assert!((planet - speeds.planets[0]).abs() < 1e-9 * speeds.planets[0].abs(), "{planet} vs {}", speeds.planets[0]);
}

/// Kiracofe & Parker (2007, J. Vib. Acoust. 129, "Structured vibration modes of general compound planetary
/// gear systems"): with N equally spaced planets per set, every mode is rotational (the central members
/// only rotate, every planet moves as planet 1; multiplicity 1), translational (the central members only
/// translate; multiplicity 2) or a planet mode (the central members at rest; multiplicity N − 3). A stage
/// of K = 3 central members and one set of stepped planets has 3(N + 3) coordinates: 6 rotational modes,
/// 6 translational pairs and 3 planet frequencies. Checked for N = 4, 5 and 6.
#[test]
fn stepped_planets_have_kiracofe_and_parker_s_mode_structure() {
    for n in [4usize, 5, 6] {
        let StageKind::Planetary(pl) = stepped(n, 1e9).kind else { unreachable!() };
        let m = crate::model::build(&pl.gear);
        assert!(m.cyclic.is_some(), "stepped planets keep the cyclic symmetry");
        let sys = m.system(crate::model::Frame::Fixed, 0.0, false);
        let (modes, _) = modes::solve(&m, &sys, modes::MULTIPLICITY_REL_TOL).unwrap();
        assert_eq!(modes.len(), 3 * (n + 3));
        let count = |k: ModeType| modes.iter().filter(|x| x.kind == k).count();
        let (rot, tr, pm) = (count(ModeType::Rotational), count(ModeType::Translational), count(ModeType::Planet));
        assert_eq!((rot, tr, pm, count(ModeType::Mixed)), (6, 12, 3 * (n - 3), 0), "N = {n}");
        for x in &modes {
            let want = match x.kind {
                ModeType::Rotational => 1,
                ModeType::Translational => 2,
                _ => n - 3,
            };
            // Planet modes of N = 6 have multiplicity 3; a planet frequency may coincide with nothing else.
            assert_eq!(x.multiplicity, want, "N = {n}: {:?} at {} Hz", x.kind, x.frequency_hz);
            if x.kind == ModeType::Rotational {
                let planet = |q: usize, d: usize| x.shape[3 * (3 + q) + d];
                let big = x.shape.iter().fold(0.0f64, |a, c| a.max(c.norm()));
                for q in 1..n {
                    for d in 0..3 {
                        assert!((planet(q, d) - planet(0, d)).norm() < 1e-8 * big, "N = {n}: planet {q}");
                    }
                }
            }
        }
    }
}

/// A step of ratio 1 (equal base radii on both steps) is the simple planet exactly, and a stepped stage's
/// two meshes turn at frequencies in the ratio of the steps' teeth.
#[test]
fn a_step_of_one_is_the_simple_planet_and_the_meshes_turn_at_the_steps_ratio() {
    let g = gear(4, Teeth::simple(20, 30, 80), 24.6, 1e9);
    let mut unit = g.clone();
    unit.planet_step = Some(1.0);
    assert_eq!(crate::model::build(&unit).k, crate::model::build(&g).k);
    let p = one_stage(stepped(4, 1e9));
    let s = kinematics::solve(&p).unwrap();
    let meshes = kinematics::meshes(&p, &s);
    assert_eq!(meshes.len(), 2);
    assert!((meshes[1].hz_per_rpm / meshes[0].hz_per_rpm - 21.0 / 38.0).abs() < 1e-12);
    // The sun mesh: Z_s·|Ω_s − Ω_c| per input (carrier) rpm.
    let sun = s.ratio(MemberRef::Central { stage: 0, member: Central::Sun });
    assert!((meshes[0].hz_per_rpm - 24.0 * (sun - 1.0) / 60.0).abs() < 1e-12);
}
