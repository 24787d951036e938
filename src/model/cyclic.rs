//! Cyclic symmetry of equally spaced, identical planets (Lin & Parker 1999): in a basis of discrete
//! Fourier components over the planets, the equations of motion split into independent blocks — the
//! rotational (k = 0, with the central members' u), translational (k = 1, with their x and y) and planet
//! (other k) subspaces — in the fixed and the rotating frame alike, gyroscopic terms included.
//!
//! The basis T is orthogonal and exact; the blocks are found numerically from the model's matrices (which
//! entries of TᵀAT are non-zero), so whatever breaks the symmetry (unequal spacing, a coupling the theory
//! does not foresee) merges blocks instead of being dropped. Every system is checked to be block-diagonal
//! in T before the blocks are used; otherwise the caller solves it densely. A 54-state eigenproblem of a
//! six-planet gear becomes problems of 24, 12, 12 and 6 states: about a ninth of the flops.

use super::{BodyId, Dir, Frame, GearModel, SecondOrder, SpeedTerms};
use crate::error::Result;
use crate::numerics::Mat;
use crate::numerics::{self, Pole, C64};

/// Relative size below which an entry of TᵀAT counts as zero (rounding of an exact zero is ~1e-16).
const ZERO: f64 = 1e-12;

/// The Fourier basis and the blocks it splits the model into.
#[derive(Debug, Clone)]
pub struct Blocks {
    /// Orthogonal basis: column j is the j-th new coordinate in the model's coordinates.
    t: Mat<f64>,
    /// The blocks: indices into T's columns.
    blocks: Vec<Vec<usize>>,
    /// The model's matrices in the Fourier basis, block by block (for systems at any speed without
    /// transforming again).
    parts: Vec<Parts>,
}

/// One block of the model's matrices.
#[derive(Debug, Clone)]
struct Parts {
    m: Mat<f64>,
    k: Mat<f64>,
    kh: Option<Mat<f64>>,
    c: Mat<f64>,
    g: Mat<f64>,
    kd: Mat<f64>,
    k_omega: Mat<f64>,
    k_preload: Mat<f64>,
}

fn equally_spaced(psi: &[f64]) -> bool {
    let n = psi.len() as f64;
    psi.iter().enumerate().all(|(i, &p)| {
        let d = (p - psi[0] - std::f64::consts::TAU * i as f64 / n).rem_euclid(std::f64::consts::TAU);
        d.min(std::f64::consts::TAU - d) < 1e-12
    })
}

fn transform(t: &Mat<f64>, a: &Mat<f64>) -> Mat<f64> {
    t.transpose() * a * t
}

/// The square sub-matrix of `a` on the indices `idx`.
fn sub(a: &Mat<f64>, idx: &[usize]) -> Mat<f64> {
    Mat::from_fn(idx.len(), idx.len(), |i, j| a[(idx[i], idx[j])])
}

fn max_abs(a: &Mat<f64>) -> f64 {
    let mut m = 0.0f64;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            m = m.max(a[(i, j)].abs());
        }
    }
    m
}

impl Blocks {
    /// The blocks of a model with two or more equally spaced planets, if there is more than one.
    pub fn of(model: &GearModel) -> Option<Blocks> {
        let np = model.psi.len();
        if np < 2 || !equally_spaced(&model.psi) {
            return None;
        }
        let n = model.n();
        let mut cols: Vec<Vec<f64>> = Vec::new();
        let planet_dof = |p: usize, d: Dir| model.index(BodyId::Planet(p + 1), d);
        for (i, dof) in model.dofs.iter().enumerate() {
            if !matches!(dof.body, BodyId::Planet(_)) {
                let mut c = vec![0.0; n];
                c[i] = 1.0;
                cols.push(c);
            }
        }
        let nf = np as f64;
        for d in [Dir::X, Dir::Y, Dir::U] {
            let idx: Vec<usize> = (0..np).filter_map(|p| planet_dof(p, d)).collect();
            if idx.len() != np {
                return None;
            }
            let mut push = |f: &dyn Fn(usize) -> f64| {
                let mut c = vec![0.0; n];
                for (p, &i) in idx.iter().enumerate() {
                    c[i] = f(p);
                }
                cols.push(c);
            };
            push(&|_| 1.0 / nf.sqrt());
            for k in 1..np.div_ceil(2) {
                let w = std::f64::consts::TAU * k as f64 / nf;
                push(&|p| (2.0 / nf).sqrt() * (w * p as f64).cos());
                push(&|p| (2.0 / nf).sqrt() * (w * p as f64).sin());
            }
            if np.is_multiple_of(2) {
                push(&|p| if p % 2 == 0 { 1.0 } else { -1.0 } / nf.sqrt());
            }
        }
        if cols.len() != n {
            return None;
        }
        let t = Mat::from_fn(n, n, |i, j| cols[j][i]);
        // Connected components of the union of the transformed matrices' patterns.
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(p: &mut [usize], i: usize) -> usize {
            let mut r = i;
            while p[r] != r {
                r = p[r];
            }
            p[i] = r;
            r
        }
        let transformed: Vec<Mat<f64>> =
            [&model.m, &model.k, &model.kh, &model.c, &model.g, &model.kd, &model.k_omega, &model.k_preload]
                .iter()
                .map(|a| transform(&t, a))
                .collect();
        for ta in &transformed {
            let tol = ZERO * max_abs(ta);
            for i in 0..n {
                for j in 0..n {
                    if ta[(i, j)].abs() > tol {
                        let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
                        parent[ri] = rj;
                    }
                }
            }
        }
        let mut blocks: Vec<Vec<usize>> = Vec::new();
        let mut root_of: Vec<Option<usize>> = vec![None; n];
        for i in 0..n {
            let r = find(&mut parent, i);
            match root_of[r] {
                Some(b) => blocks[b].push(i),
                None => {
                    root_of[r] = Some(blocks.len());
                    blocks.push(vec![i]);
                }
            }
        }
        if blocks.len() < 2 {
            return None;
        }
        let has_kh = model.has_hysteresis();
        let parts = blocks
            .iter()
            .map(|idx| Parts {
                m: sub(&transformed[0], idx),
                k: sub(&transformed[1], idx),
                kh: has_kh.then(|| sub(&transformed[2], idx)),
                c: sub(&transformed[3], idx),
                g: sub(&transformed[4], idx),
                kd: sub(&transformed[5], idx),
                k_omega: sub(&transformed[6], idx),
                k_preload: sub(&transformed[7], idx),
            })
            .collect();
        Some(Blocks { t, blocks, parts })
    }

    /// The blocks of `model.system(frame, omega, coriolis)`, formed from the stored transformed matrices
    /// exactly as [`GearModel::system`] forms the full system.
    fn system(&self, frame: Frame, omega: f64, coriolis: bool) -> Vec<SecondOrder> {
        self.parts
            .iter()
            .map(|p| {
                SpeedTerms {
                    m: &p.m,
                    c: &p.c,
                    g: &p.g,
                    k: &p.k,
                    kd: &p.kd,
                    k_omega: &p.k_omega,
                    k_preload: &p.k_preload,
                    kh: p.kh.as_ref(),
                }
                .at(frame, omega, coriolis)
            })
            .collect()
    }

    /// The sizes of the blocks (DOFs).
    pub fn sizes(&self) -> Vec<usize> {
        self.blocks.iter().map(|b| b.len()).collect()
    }

    /// The system in the Fourier basis, split into its blocks; `None` when it is not block-diagonal there
    /// (e.g. a closed loop that breaks the symmetry).
    fn split(&self, sys: &SecondOrder) -> Option<Vec<SecondOrder>> {
        let n = sys.n();
        if n != self.t.nrows() {
            return None;
        }
        let mut owner = vec![0usize; n];
        for (b, idx) in self.blocks.iter().enumerate() {
            for &i in idx {
                owner[i] = b;
            }
        }
        let mats: Vec<Mat<f64>> = [Some(&sys.m), Some(&sys.c), Some(&sys.k), sys.kh.as_ref()]
            .into_iter()
            .flatten()
            .map(|a| transform(&self.t, a))
            .collect();
        for ta in &mats {
            let tol = ZERO * max_abs(ta);
            for i in 0..n {
                for j in 0..n {
                    if owner[i] != owner[j] && ta[(i, j)].abs() > tol {
                        return None;
                    }
                }
            }
        }
        Some(
            self.blocks
                .iter()
                .map(|idx| SecondOrder {
                    m: sub(&mats[0], idx),
                    c: sub(&mats[1], idx),
                    k: sub(&mats[2], idx),
                    kh: sys.kh.as_ref().map(|_| sub(&mats[3], idx)),
                })
                .collect(),
        )
    }

    /// All 2n eigenpairs of `sys` block by block (shapes in the model's coordinates), or `None` when `sys`
    /// is not block-diagonal in the Fourier basis.
    pub fn state_space(&self, sys: &SecondOrder) -> Option<Result<Vec<Pole>>> {
        let parts = self.split(sys)?;
        Some(self.poles_of(&parts))
    }

    /// The eigenpairs of the blocks, shapes mapped back to the model's coordinates.
    fn poles_of(&self, parts: &[SecondOrder]) -> Result<Vec<Pole>> {
        let n = self.t.nrows();
        let mut out = Vec::with_capacity(2 * n);
        for (idx, part) in self.blocks.iter().zip(parts) {
            let poles = numerics::state_space(part)?;
            for p in poles {
                let shape: Vec<C64> = (0..n)
                    .map(|i| idx.iter().zip(&p.shape).fold(C64::new(0.0, 0.0), |acc, (&j, v)| acc + v * self.t[(i, j)]))
                    .collect();
                out.push(Pole { s: p.s, shape });
            }
        }
        Ok(out)
    }

    /// The 2n eigenvalues of `sys` block by block, or `None` when it is not block-diagonal.
    pub fn eigenvalues(&self, sys: &SecondOrder) -> Option<Result<Vec<C64>>> {
        let parts = self.split(sys)?;
        Some(eigenvalues_of(&parts))
    }
}

fn eigenvalues_of(parts: &[SecondOrder]) -> Result<Vec<C64>> {
    let mut out = Vec::new();
    for part in parts {
        out.extend(numerics::state_space_eigenvalues(part)?);
    }
    Ok(out)
}

/// The poles of `model.system(frame, omega, coriolis)`: block by block from the stored blocks when the
/// planets make the model cyclic (no transform per speed), densely otherwise.
pub fn state_space_at(model: &GearModel, frame: Frame, omega: f64, coriolis: bool) -> Result<Vec<Pole>> {
    match &model.cyclic {
        Some(b) => b.poles_of(&b.system(frame, omega, coriolis)),
        None => numerics::state_space(&model.system(frame, omega, coriolis)),
    }
}

/// The eigenvalues of `model.system(frame, omega, coriolis)`, block by block when possible.
pub fn eigenvalues_at(model: &GearModel, frame: Frame, omega: f64, coriolis: bool) -> Result<Vec<C64>> {
    match &model.cyclic {
        Some(b) => eigenvalues_of(&b.system(frame, omega, coriolis)),
        None => numerics::state_space_eigenvalues(&model.system(frame, omega, coriolis)),
    }
}

/// The poles of a system of `model`: block by block when the planets make it cyclic, densely otherwise.
pub fn state_space(model: &GearModel, sys: &SecondOrder) -> Result<Vec<Pole>> {
    match model.cyclic.as_ref().and_then(|b| b.state_space(sys)) {
        Some(r) => r,
        None => numerics::state_space(sys),
    }
}

/// The eigenvalues of a system of `model`: block by block when possible, densely otherwise.
pub fn eigenvalues(model: &GearModel, sys: &SecondOrder) -> Result<Vec<C64>> {
    match model.cyclic.as_ref().and_then(|b| b.eigenvalues(sys)) {
        Some(r) => r,
        None => numerics::state_space_eigenvalues(sys),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{build, GearParams};

    /// Lin & Parker's gear; damped: viscous bearings (c = 500 N·s/m on carrier, sun and planets) and a
    /// sun–planet loss factor 0.02.
    fn gear(planets: usize, damped: bool) -> GearParams {
        let mut g = crate::model::tests::lin_parker(planets);
        if damped {
            for b in [&mut g.carrier, &mut g.sun, &mut g.planet] {
                for a in [&mut b.x, &mut b.y] {
                    a.damping = crate::model::Damping::Coefficient(500.0);
                }
            }
            g.sun_planet.loss_factor = 0.02;
        }
        g
    }

    fn sorted(mut v: Vec<C64>) -> Vec<C64> {
        v.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
        v
    }

    #[test]
    fn blocks_give_the_dense_poles_to_1e_9_and_the_same_shapes() {
        for (planets, damped) in [(6, false), (3, true), (4, false), (5, true), (2, false)] {
            let m = build(&gear(planets, damped));
            let blocks = m.cyclic.as_ref().expect("equally spaced planets are cyclic");
            assert_eq!(blocks.sizes().iter().sum::<usize>(), m.n());
            assert!(blocks.sizes().iter().all(|&s| s < m.n()), "{planets}: {:?}", blocks.sizes());
            for rpm in [0.0, 1000.0, 6000.0] {
                let sys = m.system(Frame::Rotating, crate::num::rad_s(rpm), true);
                let dense = sorted(numerics::state_space(&sys).unwrap().into_iter().map(|p| p.s).collect());
                let scale = dense.iter().fold(1.0f64, |a, s| a.max(s.norm()));
                let fast = sorted(eigenvalues(&m, &sys).unwrap());
                let at = sorted(eigenvalues_at(&m, Frame::Rotating, crate::num::rad_s(rpm), true).unwrap());
                assert_eq!(fast.len(), at.len());
                for (a, b) in fast.iter().zip(&at) {
                    assert!((a - b).norm() <= 1e-9 * a.norm().max(1e-6 * scale) || a.norm() < 1e-6 * scale);
                }
                let scale = dense.iter().fold(1.0f64, |a, s| a.max(s.norm()));
                for (a, b) in dense.iter().zip(&fast) {
                    // The rigid-body double zero is a Jordan block: rounding splits it by ~√ε·|A| in
                    // either method, so poles that small are only checked to be that small.
                    if a.norm() < 1e-6 * scale && b.norm() < 1e-6 * scale {
                        continue;
                    }
                    assert!((a - b).norm() <= 1e-9 * a.norm(), "N={planets} {rpm} rpm: {a} vs {b}");
                }
                // Each block pole's shape is an eigenvector of the full quadratic problem.
                let at = state_space_at(&m, Frame::Rotating, crate::num::rad_s(rpm), true).unwrap();
                for p in state_space(&m, &sys).unwrap().into_iter().chain(at) {
                    let d = numerics::dynamic_stiffness(&sys, p.s);
                    let x = Mat::<C64>::from_fn(m.n(), 1, |i, _| p.shape[i]);
                    let r = &d * &x;
                    let rn = (0..m.n()).map(|i| r[(i, 0)].norm()).fold(0.0f64, f64::max);
                    let dn = (0..m.n())
                        .flat_map(|i| (0..m.n()).map(move |j| (i, j)))
                        .map(|(i, j)| d[(i, j)].norm())
                        .fold(0.0f64, f64::max);
                    let xn = p.shape.iter().map(|c| c.norm()).fold(0.0f64, f64::max);
                    assert!(rn <= 1e-9 * dn * xn, "N={planets} {rpm} rpm, pole {}: residual {rn}", p.s);
                }
            }
        }
    }

    #[test]
    fn a_campbell_sweep_labels_its_branches_the_same_with_and_without_the_blocks() {
        let fast = build(&gear(4, false));
        let mut dense = fast.clone();
        dense.cyclic = None;
        let speeds: Vec<f64> = (0..=20).map(|i| 500.0 * i as f64).collect();
        let a = crate::model::modes::sweep(&fast, Frame::Rotating, &speeds, true, 100.0, &|| {}).unwrap();
        let b = crate::model::modes::sweep(&dense, Frame::Rotating, &speeds, true, 100.0, &|| {}).unwrap();
        for (k, (x, y)) in a.iter().zip(&b).enumerate() {
            for (j, (p, q)) in x.iter().zip(y).enumerate() {
                let tol = 1e-8 * p.frequency_hz.max(1.0);
                assert!(
                    (p.frequency_hz - q.frequency_hz).abs() <= tol,
                    "{} rpm branch {j}: {} vs {}",
                    speeds[k],
                    p.frequency_hz,
                    q.frequency_hz
                );
            }
        }
    }

    #[test]
    fn unequal_spacing_is_not_cyclic_and_a_broken_symmetry_falls_back() {
        let mut g = gear(3, false);
        g.planets = crate::model::Planets::Angles(vec![0.0, 100.0, 240.0]);
        assert!(build(&g).cyclic.is_none());
        let m = build(&gear(3, false));
        let mut sys = m.system(Frame::Fixed, 0.0, true);
        let p1 = m.index(BodyId::Planet(1), Dir::X).unwrap();
        sys.k[(p1, p1)] *= 1.5; // one planet stiffer than the others: not cyclic any more
        let b = m.cyclic.as_ref().unwrap();
        assert!(b.eigenvalues(&sys).is_none());
        let dense = sorted(numerics::state_space_eigenvalues(&sys).unwrap());
        let via = sorted(eigenvalues(&m, &sys).unwrap());
        assert_eq!(dense, via);
    }
}
