//! Tests of the train assembly and kinematics against the stage model, closed forms and the kinematics.

use super::*;
use crate::model::{Axis, Body, Damping, Mesh, PlanetDamping, Planets, Teeth};

fn body(mass: f64, j: f64, k: f64) -> Body {
    Body { mass, inertia_r2: j, x: Axis::spring(k), y: Axis::spring(k), u: Axis::spring(0.0) }
}

fn gear(planets: usize, teeth: Teeth, alpha: f64, ring_torsion: f64) -> GearParams {
    let mut ring = body(2.35, 3.0, 1e8);
    ring.u = Axis::spring(ring_torsion);
    GearParams {
        planets: Planets::Equal(planets),
        alpha_sun_deg: alpha,
        alpha_ring_deg: alpha,
        carrier: body(5.43, 6.29, 1e8),
        ring,
        sun: body(0.4, 0.39, 1e8),
        planet: body(0.66, 0.61, 1e8),
        sun_planet: Mesh::spring(5e8),
        ring_planet: Mesh { k: 5e8, damping: Damping::Ratio(0.02), loss_factor: 0.0 },
        remove_ring: false,
        planet_damping: PlanetDamping::Ground,
        centrifugal_preload: true,
        teeth: Some(teeth),
        module_mm: Some(2.0),
        planet_step: None,
    }
}

fn planetary(g: GearParams) -> Stage {
    let t = g.teeth.unwrap();
    let m = g.module_mm.unwrap() * 1e-3;
    let a = m * f64::from(t.sun + t.planet) / 2.0;
    let beta = a * g.alpha_sun_deg.to_radians().cos() / f64::from(t.sun + t.planet);
    let radii = StageRadii {
        sun: beta * f64::from(t.sun),
        planet: beta * f64::from(t.planet),
        ring: beta * f64::from(t.ring),
        carrier: a,
    };
    Stage {
        name: "s1".into(),
        kind: StageKind::Planetary(Box::new(Planetary { gear: g, fixed: Central::Ring, radii })),
    }
}

fn pair(name: &str, z: [u32; 2], k_bearing: f64) -> Stage {
    let (m, alpha) = (3e-3, 20f64);
    let a = m * f64::from(z[0] + z[1]) / 2.0;
    let beta = a * alpha.to_radians().cos() / f64::from(z[0] + z[1]);
    let g = |n: &str, zi: u32, mass: f64, j: f64| {
        let r = beta * f64::from(zi);
        PairGear { name: n.into(), teeth: zi, base_radius: r, body: body(mass, j / (r * r), k_bearing) }
    };
    Stage {
        name: name.into(),
        kind: StageKind::Parallel(Box::new(Parallel {
            gears: vec![g("wheel", z[0], 3.0, 0.02), g("pinion", z[1], 0.8, 0.002)],
            mesh: Mesh::spring(3e8),
            pressure_angle_deg: alpha,
            centre_lines_deg: vec![30.0],
        })),
    }
}

fn lumped(name: &str, j: f64) -> Lumped {
    Lumped { name: name.into(), inertia: j, torsion: Axis::spring(0.0) }
}

fn shaft(a: MemberRef, b: MemberRef, k: f64) -> Shaft {
    Shaft { name: "s".into(), ends: [a, b], k, c: 0.0, loss_factor: 0.0 }
}

/// A planetary stage driven at the carrier by a rotor, its sun driving a parallel stage whose pinion drives
/// a generator.
fn two_stage() -> TrainParams {
    let t = Teeth::simple(21, 27, 75);
    TrainParams {
        stages: vec![planetary(gear(3, t, 22.0, 1e9)), pair("hs", [61, 19], 2e8)],
        inertias: vec![lumped("rotor", 0.9), lumped("generator", 0.05)],
        shafts: vec![
            shaft(MemberRef::Lumped(0), MemberRef::Central { stage: 0, member: Central::Carrier }, 2e5),
            shaft(MemberRef::Central { stage: 0, member: Central::Sun }, MemberRef::Gear { stage: 1, gear: 0 }, 8e4),
            shaft(MemberRef::Gear { stage: 1, gear: 1 }, MemberRef::Lumped(1), 3e4),
        ],
        input: MemberRef::Lumped(0),
        output: MemberRef::Lumped(1),
    }
}

#[test]
fn a_one_stage_train_is_the_stage_model_exactly() {
    let g = gear(4, Teeth::simple(20, 30, 80), 24.6, 1e9);
    let p = TrainParams {
        stages: vec![planetary(g.clone())],
        inertias: vec![],
        shafts: vec![],
        input: MemberRef::Central { stage: 0, member: Central::Carrier },
        output: MemberRef::Central { stage: 0, member: Central::Sun },
    };
    let t = build(&p);
    let m = crate::model::build(&g);
    assert_eq!(t.carrier_ratio, vec![1.0]);
    for (a, b) in [
        (&t.model.m, &m.m),
        (&t.model.k, &m.k),
        (&t.model.c, &m.c),
        (&t.model.g, &m.g),
        (&t.model.kd, &m.kd),
        (&t.model.k_omega, &m.k_omega),
        (&t.model.k_preload, &m.k_preload),
        (&t.model.kh, &m.kh),
    ] {
        assert_eq!(a, b, "the matrices are the stage's, bit for bit");
    }
    let sys_t = t.system(300.0, true);
    let sys_m = m.system(crate::model::Frame::Rotating, 300.0, true);
    assert_eq!(sys_t.k, sys_m.k);
    assert_eq!(sys_t.c, sys_m.c);
}

/// The free train's rigid-body motion (the null vector of K) turns every member at its kinematic speed:
/// the assembly's signs, radii and shafts against Willis' equation and −Z₁/Z₂, to 1e-9.
#[test]
fn the_rigid_body_mode_turns_every_member_at_its_kinematic_speed() {
    let p = two_stage();
    let t = build(&p);
    let speeds = kinematics::solve(&p).unwrap();
    let mode = rigid_body_mode(&t);
    let (i_in, r_in) = t.rotation(&p, p.input);
    let theta_in = mode[i_in] / r_in;
    for (m, ratio) in &speeds.members {
        let (i, rad) = t.rotation(&p, *m);
        let theta = mode[i] / rad;
        assert!(
            (theta / theta_in - ratio).abs() < 1e-9 * ratio.abs().max(1.0),
            "{}: {} against {}",
            p.member_name(*m),
            theta / theta_in,
            ratio
        );
    }
    // Willis: the sun turns 1 + Z_r/Z_s times the carrier; the pinion −61/19 times the wheel.
    assert!((speeds.ratio(MemberRef::Central { stage: 0, member: Central::Sun }) - (1.0 + 75.0 / 21.0)).abs() < 1e-12);
    assert!((kinematics::total_ratio(&speeds, p.output) - 1.0 / (-(1.0 + 75.0 / 21.0) * 61.0 / 19.0)).abs() < 1e-12);
}

/// The one rigid-body mode of a train (the null vector of K at rest), asserting there is exactly one.
fn rigid_body_mode(t: &TrainModel) -> Vec<f64> {
    let sys = t.system(0.0, false);
    let r = crate::numerics::sym_definite(&sys.k, &sys.m).unwrap();
    let top = r.omega2.iter().fold(0.0f64, |a, &b| a.max(b.abs()));
    let zero: Vec<usize> = (0..t.n()).filter(|&j| r.omega2[j].abs() < 1e-10 * top).collect();
    assert_eq!(zero.len(), 1, "one rigid-body mode");
    (0..t.n()).map(|i| r.shapes[(i, zero[0])]).collect()
}

/// ω² of a chain of lumped inertias `j` joined by shafts `k` (k[i] between j[i] and j[i + 1]), sorted.
fn chain_omega2(j: &[f64], k: &[f64]) -> Vec<f64> {
    let names = ["a", "b", "c", "d"];
    let p = TrainParams {
        stages: vec![],
        inertias: j.iter().zip(names).map(|(&j, n)| lumped(n, j)).collect(),
        shafts: k.iter().enumerate().map(|(i, &k)| shaft(MemberRef::Lumped(i), MemberRef::Lumped(i + 1), k)).collect(),
        input: MemberRef::Lumped(0),
        output: MemberRef::Lumped(j.len() - 1),
    };
    let t = build(&p);
    let sys = t.system(0.0, false);
    let r = crate::numerics::sym_definite(&sys.k, &sys.m).unwrap();
    let mut w2: Vec<f64> = r.omega2.to_vec();
    w2.sort_by(f64::total_cmp);
    w2
}

/// Two lumped inertias on one shaft: ω² = k·(1/J₁ + 1/J₂); three in a chain against the closed form of
/// the 2×2 eigenproblem.
#[test]
fn a_purely_torsional_train_has_its_closed_form_frequencies() {
    let (j1, j2, j3, k1, k2) = (2.0, 0.5, 0.25, 4e4, 1e4);
    let w2 = chain_omega2(&[j1, j2, j3], &[k1, k2]);
    // det(K − ω²M) = 0 for the free–free chain: ω²·(J₁J₂J₃ω⁴ − (k₁(J₁+J₂)J₃ + k₂(J₂+J₃)J₁)ω² + k₁k₂(J₁+J₂+J₃)) = 0.
    let (a, b, c) = (j1 * j2 * j3, k1 * (j1 + j2) * j3 + k2 * (j2 + j3) * j1, k1 * k2 * (j1 + j2 + j3));
    let d = (b * b - 4.0 * a * c).sqrt();
    let want = [0.0, (b - d) / (2.0 * a), (b + d) / (2.0 * a)];
    assert!(w2[0].abs() < 1e-9 * want[2]);
    for k in 1..3 {
        assert!((w2[k] - want[k]).abs() < 1e-10 * want[k], "{} against {}", w2[k], want[k]);
    }
}

/// A shaft made stiff joins two inertias into one: the train's frequencies tend to those of the merged
/// inertia (J₁ + J₂ on the other shaft), the stiff shaft's own mode going to infinity.
#[test]
fn a_rigid_shaft_reduces_to_the_merged_inertia() {
    let (j1, j2, j3, k) = (1.0, 0.3, 0.5, 2e4);
    let merged = k * (1.0 / (j1 + j2) + 1.0 / j3);
    let w2 = chain_omega2(&[j1, j2, j3], &[2e12, k]);
    assert!((w2[1] - merged).abs() < 1e-6 * merged, "{} against {merged}", w2[1]);
}

/// The train's speed terms: each planetary stage's G, K_d, K_Ω at its own carrier speed ratio.
#[test]
fn each_stage_turns_at_its_own_carrier_speed() {
    let p = two_stage();
    let t = build(&p);
    let g = crate::model::build(&p.planetary(0).unwrap().gear);
    let rho = kinematics::solve(&p).unwrap().ratio(MemberRef::Central { stage: 0, member: Central::Carrier });
    assert_eq!(rho, 1.0);
    for i in 0..g.n() {
        for j in 0..g.n() {
            assert_eq!(t.model.g[(i, j)], g.g[(i, j)]);
            assert_eq!(t.model.k_omega[(i, j)], g.k_omega[(i, j)]);
        }
    }
    // The parallel stage and the inertias have no speed terms.
    let off = g.n();
    for i in off..t.n() {
        for j in 0..t.n() {
            assert_eq!(t.model.g[(i, j)], 0.0);
            assert_eq!(t.model.k_omega[(i, j)], 0.0);
        }
    }
    // A train whose carrier turns −2.5 times the input (a 25:10 pair before it) carries −2.5·G and 6.25·K_Ω.
    let mut p2 = p.clone();
    p2.inertias[0].name = "rotor".into();
    p2.stages.insert(0, pair("pre", [10, 25], 2e8));
    p2.shafts[0] = shaft(MemberRef::Lumped(0), MemberRef::Gear { stage: 0, gear: 1 }, 2e5);
    p2.shafts.push(shaft(
        MemberRef::Gear { stage: 0, gear: 0 },
        MemberRef::Central { stage: 1, member: Central::Carrier },
        2e5,
    ));
    for s in &mut p2.shafts[1..3] {
        for e in &mut s.ends {
            *e = match *e {
                MemberRef::Central { member, .. } => MemberRef::Central { stage: 1, member },
                MemberRef::Gear { gear, .. } => MemberRef::Gear { stage: 2, gear },
                x => x,
            };
        }
    }
    let t2 = build(&p2);
    assert!((t2.carrier_ratio[1] + 2.5).abs() < 1e-12, "{:?}", t2.carrier_ratio);
    let off = 6;
    for i in 0..g.n() {
        for j in 0..g.n() {
            assert!((t2.model.g[(off + i, off + j)] + 2.5 * g.g[(i, j)]).abs() <= 1e-12 * g.g[(i, j)].abs());
            assert!(
                (t2.model.k_omega[(off + i, off + j)] - 6.25 * g.k_omega[(i, j)]).abs()
                    <= 1e-12 * g.k_omega[(i, j)].abs()
            );
        }
    }
}

#[test]
fn a_train_that_cannot_turn_or_is_not_driven_is_refused() {
    let mut p = two_stage();
    // A shaft from the rotor straight to the generator locks the train.
    p.shafts.push(shaft(MemberRef::Lumped(0), MemberRef::Lumped(1), 1e3));
    assert!(kinematics::solve(&p).unwrap_err().contains("cannot turn"));
    let mut p = two_stage();
    p.shafts.pop();
    assert!(kinematics::solve(&p).unwrap_err().contains("`generator` is not driven"));
}

/// Every stiffness path of [`two_stage`] (shafts named by their index in the test's list).
fn stiffness_paths() -> Vec<String> {
    let mut v: Vec<String> = Vec::new();
    for b in ["carrier", "ring", "sun", "planet"] {
        v.push(format!("train.stages.s1.{b}.bearing.kx"));
        v.push(format!("train.stages.s1.{b}.bearing.ky"));
        v.push(format!("train.stages.s1.{b}.torsion.k"));
    }
    v.extend(
        ["train.stages.s1.mesh.sun_planet.k", "train.stages.s1.mesh.ring_planet.k", "train.stages.hs.mesh.k"]
            .map(String::from),
    );
    for g in ["wheel", "pinion"] {
        v.push(format!("train.stages.hs.{g}.bearing.kx"));
        v.push(format!("train.stages.hs.{g}.bearing.ky"));
        v.push(format!("train.stages.hs.{g}.torsion.k"));
    }
    v.extend(["train.inertias.rotor.torsion.k", "train.inertias.generator.torsion.k"].map(String::from));
    v.extend((0..3).map(|i| format!("train.shafts.s{i}.k")));
    v
}

#[test]
fn every_stiffness_path_scales_its_part_of_k() {
    let mut p = two_stage();
    for (i, s) in p.shafts.iter_mut().enumerate() {
        s.name = format!("s{i}");
    }
    let k0 = build(&p).model.k;
    let mut scaled = p.clone();
    for path in stiffness_paths() {
        let v = p.get(&path).unwrap();
        scaled.set(&path, 1.3 * v).unwrap();
        assert_eq!(scaled.get(&path).unwrap(), 1.3 * v, "{path}");
    }
    scaled.validate().unwrap();
    let k1 = build(&scaled).model.k;
    let big = (0..k0.nrows())
        .flat_map(|i| (0..k0.ncols()).map(move |j| (i, j)))
        .fold(0.0f64, |a, (i, j)| a.max(k0[(i, j)].abs()));
    for i in 0..k0.nrows() {
        for j in 0..k0.ncols() {
            assert!(
                (k1[(i, j)] - 1.3 * k0[(i, j)]).abs() <= 1e-12 * big,
                "K[{i},{j}]: {} vs 1.3 × {}",
                k1[(i, j)],
                k0[(i, j)]
            );
        }
    }
    // The masses are untouched.
    assert_eq!(build(&scaled).model.m, build(&p).model.m);
}

#[test]
fn train_paths_read_back_and_refuse_what_they_cannot_vary() {
    let mut p = two_stage();
    p.shafts[0].name = "main".into();
    // A parallel gear's inertia is kg·m² in the spec, I/r_b² inside.
    let j = p.get("train.stages.hs.pinion.inertia").unwrap();
    assert!((j - 0.002).abs() < 1e-15, "{j}");
    p.set("train.stages.hs.pinion.inertia", 0.004).unwrap();
    assert!((p.get("train.stages.hs.pinion.inertia").unwrap() - 0.004).abs() < 1e-15);
    p.set("train.stages.hs.mesh.damping_ratio", 0.03).unwrap();
    assert!((p.get("train.stages.hs.mesh.damping_ratio").unwrap() - 0.03).abs() < 1e-15);
    p.set("train.shafts.main.c", 12.0).unwrap();
    assert_eq!(p.shafts[0].c, 12.0);
    p.set("train.inertias.rotor.inertia", 1.1).unwrap();
    assert_eq!(p.inertias[0].inertia, 1.1);
    for bad in [
        "train.stages.s1.planets",
        "train.stages.s1.pressure_angle_deg",
        "train.stages.nope.mesh.k",
        "train.stages.hs.gear.mass",
        "train.shafts.other.k",
        "gear.mesh.sun_planet.k",
        "train.stages.hs.mesh.kx",
    ] {
        let e = p.set(bad, 1.0).unwrap_err();
        assert!(e.contains(bad), "{bad}: {e}");
    }
    p.set("train.stages.hs.wheel.mass", -1.0).unwrap();
    assert!(p.validate().unwrap_err().contains("hs.wheel"));
}

/// Sorted ω² of a gear or train model at rest.
fn omega2(m: &GearModel) -> Vec<f64> {
    let sys = m.system(super::super::Frame::Fixed, 0.0, false);
    let mut w2: Vec<f64> = crate::numerics::sym_definite(&sys.k, &sys.m).unwrap().omega2.to_vec();
    w2.sort_by(f64::total_cmp);
    w2
}

#[test]
fn a_stage_alone_is_the_stage_in_a_train_whose_rest_is_held() {
    let p = two_stage();
    let alone = super::super::build(&alone::stage_alone(&p, 0).unwrap());
    assert!(alone::stage_alone(&p, 1).is_none(), "a parallel stage is no gear");
    // The shafts become supports: carrier 2e5/a², sun 8e4/r_bs² on u.
    let r = p.planetary(0).unwrap().radii;
    let g = alone::stage_alone(&p, 0).unwrap();
    assert!((g.carrier.u.k - 2e5 / (r.carrier * r.carrier)).abs() < 1e-9 * g.carrier.u.k);
    assert!((g.sun.u.k - 8e4 / (r.sun * r.sun)).abs() < 1e-9 * g.sun.u.k);
    // The limit: every body outside the stage 1e8 times heavier, so it stays at rest at the stage's
    // frequencies; the train then has the stage alone's modes, plus the heavy bodies' own far below.
    let mut heavy = p.clone();
    if let StageKind::Parallel(pp) = &mut heavy.stages[1].kind {
        for gear in &mut pp.gears {
            gear.body.mass *= 1e8;
            gear.body.inertia_r2 *= 1e8;
        }
    }
    for l in &mut heavy.inertias {
        l.inertia *= 1e8;
    }
    let (w_alone, w_train) = (omega2(&alone), omega2(&build(&heavy).model));
    let elastic: Vec<f64> = w_train.iter().copied().filter(|w| *w > 1e-3 * w_alone[0]).collect();
    assert_eq!(elastic.len(), w_alone.len(), "{w_alone:?}\n{w_train:?}");
    for (a, t) in w_alone.iter().zip(&elastic) {
        assert!((a - t).abs() <= 1e-6 * a, "{a} vs {t}");
    }
    // Without the limit, the stage's translational modes are the train's exactly (shafts couple only
    // rotations) and its rotational ones move.
    let w_real = omega2(&build(&p).model);
    let shared = w_alone.iter().filter(|a| w_real.iter().any(|t| (*a - t).abs() <= 1e-9 * *a)).count();
    assert!(shared >= 2 * 2 && shared < w_alone.len(), "{shared} of {} shared", w_alone.len());
}

#[test]
fn a_train_splits_into_each_stage_s_blocks_and_gives_the_dense_poles() {
    let mut p = two_stage();
    // Damped and with a loss factor, so every block is a general one.
    p.shafts[0].c = 30.0;
    let t = build(&p);
    let sizes = t.model.cyclic.as_ref().expect("the stage's symmetry splits the train").sizes();
    // Three planets: the stage's translational pair of blocks (its central x, y with the planets' k = ±1
    // components) apart from the rest, which the shafts join into one block.
    assert_eq!(sizes.iter().sum::<usize>(), t.n());
    assert_eq!(sizes.iter().filter(|&&s| s == 6).count(), 2, "{sizes:?}");
    let mut dense = t.model.clone();
    dense.cyclic = None;
    let rpm: Vec<f64> = (0..40).map(|i| 3000.0 * i as f64 / 39.0).collect();
    let fast = crate::model::modes::sweep(&t.model, super::super::Frame::Rotating, &rpm, true, 80.0, &|| {}).unwrap();
    let slow = crate::model::modes::sweep(&dense, super::super::Frame::Rotating, &rpm, true, 80.0, &|| {}).unwrap();
    for (k, (a, b)) in fast.iter().zip(&slow).enumerate() {
        let sorted = |v: &[crate::model::modes::Mode]| {
            let mut f: Vec<(f64, f64)> =
                v.iter().map(|m| (m.frequency_hz, m.damping_ratio)).filter(|x| x.0 > 1.0).collect();
            f.sort_by(|x, y| x.0.total_cmp(&y.0));
            f
        };
        let (a, b) = (sorted(a), sorted(b));
        assert_eq!(a.len(), b.len(), "speed {k}");
        for (x, y) in a.iter().zip(&b) {
            assert!((x.0 - y.0).abs() <= 1e-9 * x.0 && (x.1 - y.1).abs() <= 1e-9, "speed {k}: {x:?} vs {y:?}");
        }
    }
}

mod idler;
mod stepped;
