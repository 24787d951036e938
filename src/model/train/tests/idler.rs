//! Idlers: a parallel stage as a chain of gears. The rigid-body motion against −Z_j/Z_{j+1} per mesh, the
//! static bearing load of a straight idler against the textbook 2·F·cos α (which needs the alternating
//! line of action), and the torsional frequencies of a chain on stiff bearings against its closed form.

use super::*;

/// A chain of gears `z` (module 2 mm, α = 20°) on bearings `k_bearing`, each mesh 2e8 N/m, centre lines
/// `lines` (degrees, one per mesh).
fn chain(z: &[u32], lines: &[f64], k_bearing: f64) -> Stage {
    let (m, alpha) = (2e-3, 20f64);
    let beta = m * alpha.to_radians().cos() / 2.0;
    let gears = z
        .iter()
        .enumerate()
        .map(|(i, &zi)| {
            let r = beta * f64::from(zi);
            let (mass, j) = (0.4 + 0.1 * i as f64, 2e-4 * (1.0 + i as f64));
            PairGear { name: format!("g{i}"), teeth: zi, base_radius: r, body: body(mass, j / (r * r), k_bearing) }
        })
        .collect();
    Stage {
        name: "c".into(),
        kind: StageKind::Parallel(Box::new(Parallel {
            gears,
            mesh: Mesh::spring(2e8),
            pressure_angle_deg: alpha,
            centre_lines_deg: lines.to_vec(),
        })),
    }
}

fn alone(st: Stage) -> TrainParams {
    TrainParams {
        stages: vec![st],
        inertias: vec![],
        shafts: vec![],
        input: MemberRef::Gear { stage: 0, gear: 0 },
        output: MemberRef::Gear { stage: 0, gear: 0 },
    }
}

/// The free chain's one rigid-body mode turns gear j + 1 at −Z_j/Z_{j+1} times gear j (the kinematics'
/// ratios, to 1e-9), its bearings at rest; every mesh of the chain at the first gear's mesh frequency.
#[test]
fn a_chain_s_rigid_body_mode_turns_each_gear_against_the_last() {
    let z = [23, 41, 17, 60];
    let mut p = alone(chain(&z, &[0.0, 70.0, -40.0], 1e8));
    p.output = MemberRef::Gear { stage: 0, gear: 3 };
    let t = build(&p);
    let speeds = kinematics::solve(&p).unwrap();
    let mode = rigid_body_mode(&t);
    let (i0, r0) = t.rotation(&p, p.input);
    let theta0 = mode[i0] / r0;
    for g in 0..4 {
        let m = MemberRef::Gear { stage: 0, gear: g };
        let (i, rad) = t.rotation(&p, m);
        let want = z[0] as f64 / z[g] as f64 * if g % 2 == 0 { 1.0 } else { -1.0 };
        assert!((mode[i] / rad / theta0 - want).abs() < 1e-9, "gear {g}");
        assert!((speeds.ratio(m) - want).abs() < 1e-12, "kinematics, gear {g}");
        for k in [i - 2, i - 1] {
            assert!(mode[k].abs() < 1e-9 * mode[i0].abs(), "a bearing moves");
        }
    }
    let meshes = kinematics::meshes(&p, &speeds);
    assert_eq!(meshes.len(), 1, "one mesh frequency for the chain");
    assert_eq!(meshes[0].name, "g0–g1–g2–g3 meshes");
    assert!((meshes[0].hz_per_rpm - 23.0 / 60.0).abs() < 1e-12);
}

/// A straight chain (gear, idler, gear on one line) with a torque T on the first gear, the last held: the
/// two mesh forces are F = T/r_b1 each, and the idler's bearing carries their sum, 2·F·cos α across the
/// centre line and nothing along it (a tooth force's tangential components add, its radial ones cancel).
/// With one handedness of the line of action on both meshes the idler could not be in equilibrium; the
/// model's alternating lines give the textbook load, to 1e-9, at any direction of the line.
#[test]
fn a_straight_idler_s_bearing_carries_twice_the_tangential_tooth_force() {
    for psi in [0.0, 35.0] {
        let mut st = chain(&[20, 33, 47], &[psi, psi], 1e9);
        if let StageKind::Parallel(pp) = &mut st.kind {
            pp.gears[2].body.u = Axis::spring(1e10);
        }
        let p = alone(st);
        let t = build(&p);
        let pp = match &p.stages[0].kind {
            StageKind::Parallel(pp) => pp.clone(),
            _ => unreachable!(),
        };
        let torque = 50.0;
        let r1 = pp.gears[0].base_radius;
        // u = r_b·θ, so a torque T does work T·θ = (T/r_b)·u: the force on u is T/r_b.
        let mut f = Mat::<f64>::zeros(t.n(), 1);
        f[(2, 0)] = torque / r1;
        let x = crate::numerics::solve(&t.model.k, &f);
        let force = |j: usize| pp.mesh.k * pp.mesh_vector(0, j).iter().map(|&(i, c)| c * x[(i, 0)]).sum::<f64>();
        let want = torque / r1;
        for j in 0..2 {
            assert!((force(j) - want).abs() < 1e-9 * want, "mesh {j}: {} against {want}", force(j));
        }
        let (bx, by) = (1e9 * x[(3, 0)], 1e9 * x[(4, 0)]);
        let (c, s) = (psi.to_radians().cos(), psi.to_radians().sin());
        let (along, across) = (bx * c + by * s, -bx * s + by * c);
        let alpha = 20f64.to_radians();
        assert!(along.abs() < 1e-9 * want, "along the centre line: {along}");
        assert!(
            (across.abs() - 2.0 * want * alpha.cos()).abs() < 1e-9 * want,
            "{across} against {}",
            2.0 * want * alpha.cos()
        );
    }
}

/// On bearings 1e7 times the mesh stiffness a chain is torsional: u_j with masses J_j/r_j² and a mesh
/// spring k on u_j + u_{j+1}; three gears have ω² = 0 and the roots of
/// m₀m₁m₂ω⁴ − k(m₀m₁ + 2m₀m₂ + m₁m₂)ω² + k²(m₀ + m₁ + m₂) = 0, to 1e-6 (the bearings' compliance).
#[test]
fn a_chain_on_stiff_bearings_has_the_torsional_closed_form() {
    let p = alone(chain(&[25, 31, 52], &[0.0, 120.0], 2e15));
    let t = build(&p);
    let pp = match &p.stages[0].kind {
        StageKind::Parallel(pp) => pp.clone(),
        _ => unreachable!(),
    };
    let [m0, m1, m2] = [0, 1, 2].map(|g| pp.gears[g].body.inertia_r2);
    let k = pp.mesh.k;
    let (a, b, c) = (m0 * m1 * m2, k * (m0 * m1 + 2.0 * m0 * m2 + m1 * m2), k * k * (m0 + m1 + m2));
    let d = (b * b - 4.0 * a * c).sqrt();
    let want = [(b - d) / (2.0 * a), (b + d) / (2.0 * a)];
    let w2 = omega2(&t.model);
    assert!(w2[0].abs() < 1e-9 * want[1]);
    for (i, w) in want.iter().enumerate() {
        assert!((w2[i + 1] - w).abs() < 1e-6 * w, "{} against {w}", w2[i + 1]);
    }
}
