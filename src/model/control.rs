//! Receptance-method pole placement (thesis chapter 7, eqs. 7.11–7.32, rotating frame 7.21–7.37, after
//! Ram & Mottershead): collocated actuators and sensors on chosen coordinates, diagonal displacement gains G
//! and velocity gains F, u = −(G + Ω·F·J + s·F)·D·q. The closed-loop poles μ satisfy
//! det(I + H(μ)·B·(G + Ω·F·J + μ·F)·D) = 0 (eq. 7.19 / 7.31), which by Sylvester's identity is the m×m
//! determinant det(I_m + H_a(μ)·K(μ)) with H_a = D·H·B: cheap, and affine in each actuator's (g_k, f_k).
//!
//! The assignment equations are solved by Levenberg–Marquardt (the `levenberg-marquardt` crate, a port of
//! MINPACK's lmder: trust-region steps on the real and imaginary parts, robust where plain Newton diverges
//! from a poor start) from several starts; every solution is validated by the eigenvalues of the closed-loop
//! state matrix (eq. 7.32 / 7.37).

use super::SecondOrder;
use crate::error::{Error, Result};
use crate::numerics::Mat;
use crate::numerics::{self, C64};
use nalgebra::{DMatrix, DVector, Dyn, Owned};

/// Diagonal feedback gains.
#[derive(Debug, Clone, PartialEq)]
pub struct Gains {
    /// Displacement gains G (N/m), one per actuator.
    pub stiffness: Vec<f64>,
    /// Velocity gains F (N·s/m), one per actuator.
    pub damping: Vec<f64>,
}

/// The actuator/sensor arrangement and frame.
#[derive(Debug, Clone)]
pub struct ControlLoop {
    /// Actuated (and sensed) DOF indices.
    pub inputs: Vec<usize>,
    /// The m×m matrix J of eq. 7.25 in actuator coordinates (zero in the fixed frame).
    pub j: Vec<Vec<f64>>,
    /// Carrier speed Ω, rad/s (0 in the fixed frame).
    pub omega: f64,
    /// Displacement feedback is used.
    pub displacement: bool,
    /// Velocity feedback is used.
    pub velocity: bool,
}

impl ControlLoop {
    /// Number of actuators.
    pub fn m(&self) -> usize {
        self.inputs.len()
    }

    /// Number of unknown gains.
    pub fn unknowns(&self) -> usize {
        self.m() * (usize::from(self.displacement) + usize::from(self.velocity))
    }

    /// K(μ) = diag(g + μ·f) + Ω·diag(f)·J (m×m).
    pub fn gain_matrix(&self, g: &Gains, mu: C64) -> Mat<C64> {
        let m = self.m();
        Mat::from_fn(m, m, |i, k| {
            let diag = if i == k { C64::new(g.stiffness[i], 0.0) + mu * g.damping[i] } else { C64::new(0.0, 0.0) };
            diag + C64::new(self.omega * g.damping[i] * self.j[i][k], 0.0)
        })
    }

    /// The closed-loop system: K + B(G + Ω·F·J)D and C + B·F·D (eqs. 7.15, 7.27).
    pub fn closed(&self, sys: &SecondOrder, g: &Gains) -> SecondOrder {
        let mut out = sys.clone();
        for (a, &i) in self.inputs.iter().enumerate() {
            out.k[(i, i)] += g.stiffness[a];
            out.c[(i, i)] += g.damping[a];
            for (b, &k) in self.inputs.iter().enumerate() {
                out.k[(i, k)] += self.omega * g.damping[a] * self.j[a][b];
            }
        }
        out
    }

    /// Gains from the unknown vector (scaled) of the solver.
    fn gains_of(&self, x: &[f64], scale: (f64, f64)) -> Gains {
        let m = self.m();
        let mut g = Gains { stiffness: vec![0.0; m], damping: vec![0.0; m] };
        let mut at = 0;
        if self.displacement {
            for k in 0..m {
                g.stiffness[k] = x[at + k] * scale.0;
            }
            at += m;
        }
        if self.velocity {
            for k in 0..m {
                g.damping[k] = x[at + k] * scale.1;
            }
        }
        g
    }

    fn vector_of(&self, g: &Gains, scale: (f64, f64)) -> Vec<f64> {
        let mut v = Vec::new();
        if self.displacement {
            v.extend(g.stiffness.iter().map(|x| x / scale.0));
        }
        if self.velocity {
            v.extend(g.damping.iter().map(|x| x / scale.1));
        }
        v
    }
}

/// H_a(μ) = D·(μ²M + μC + K)⁻¹·B, the open-loop receptance between the actuated coordinates.
pub fn actuated_receptance(sys: &SecondOrder, inputs: &[usize], mu: C64) -> Result<Mat<C64>> {
    let n = sys.n();
    let d = numerics::dynamic_stiffness(sys, mu);
    let rhs = Mat::<C64>::from_fn(n, inputs.len(), |i, j| C64::new(f64::from(i == inputs[j]), 0.0));
    let x = numerics::solve_complex(&d, &rhs);
    let h = Mat::from_fn(inputs.len(), inputs.len(), |a, b| x[(inputs[a], b)]);
    if (0..inputs.len()).any(|a| (0..inputs.len()).any(|b| !(h[(a, b)].re.is_finite() && h[(a, b)].im.is_finite()))) {
        return Err(Error::singular(
            "open-loop receptance",
            format!(
                "the open-loop receptance is singular at the assigned pole {mu}: it coincides with an open-loop pole"
            ),
        ));
    }
    Ok(h)
}

/// det(I + H_a(μ)·K(μ)) for each assigned pole: the characteristic equations.
fn residuals(lp: &ControlLoop, ha: &[Mat<C64>], poles: &[C64], g: &Gains) -> Vec<f64> {
    let m = lp.m();
    let mut r = Vec::with_capacity(2 * poles.len());
    for (h, &mu) in ha.iter().zip(poles) {
        let k = lp.gain_matrix(g, mu);
        let a = Mat::<C64>::identity(m, m) + h * &k;
        let d = a.determinant();
        r.push(d.re);
        r.push(d.im);
    }
    r
}

struct Problem<'a> {
    lp: &'a ControlLoop,
    ha: &'a [Mat<C64>],
    poles: &'a [C64],
    scale: (f64, f64),
    x: DVector<f64>,
}

impl levenberg_marquardt::LeastSquaresProblem<f64, Dyn, Dyn> for Problem<'_> {
    type ResidualStorage = Owned<f64, Dyn>;
    type JacobianStorage = Owned<f64, Dyn, Dyn>;
    type ParameterStorage = Owned<f64, Dyn>;
    fn set_params(&mut self, x: &DVector<f64>) {
        self.x.copy_from(x);
    }
    fn params(&self) -> DVector<f64> {
        self.x.clone()
    }
    fn residuals(&self) -> Option<DVector<f64>> {
        let g = self.lp.gains_of(self.x.as_slice(), self.scale);
        let r = residuals(self.lp, self.ha, self.poles, &g);
        r.iter().all(|v| v.is_finite()).then(|| DVector::from_vec(r))
    }
    fn jacobian(&self) -> Option<DMatrix<f64>> {
        // The determinant is affine in each gain, so a central difference is exact up to rounding.
        let n = self.x.len();
        let rows = 2 * self.poles.len();
        let mut jac = DMatrix::zeros(rows, n);
        for c in 0..n {
            let h = 1e-3 * self.x[c].abs().max(1.0);
            let mut xp = self.x.clone();
            let mut xm = self.x.clone();
            xp[c] += h;
            xm[c] -= h;
            let rp = residuals(self.lp, self.ha, self.poles, &self.lp.gains_of(xp.as_slice(), self.scale));
            let rm = residuals(self.lp, self.ha, self.poles, &self.lp.gains_of(xm.as_slice(), self.scale));
            for r in 0..rows {
                jac[(r, c)] = (rp[r] - rm[r]) / (2.0 * h);
            }
        }
        jac.iter().all(|v| v.is_finite()).then_some(jac)
    }
}

fn polish(p: &mut Problem) {
    use levenberg_marquardt::LeastSquaresProblem;
    let norm = |r: &DVector<f64>| r.norm();
    for _ in 0..8 {
        let (Some(r), Some(j)) = (p.residuals(), p.jacobian()) else { return };
        if j.nrows() != j.ncols() {
            return;
        }
        let Some(step) = j.lu().solve(&r) else { return };
        let before = norm(&r);
        let x_old = p.x.clone();
        p.x -= &step;
        match p.residuals() {
            Some(r2) if norm(&r2) < before => {}
            _ => {
                p.x = x_old;
                return;
            }
        }
    }
}

/// One solution of the assignment equations.
#[derive(Debug, Clone)]
pub struct Solution {
    /// The gains.
    pub gains: Gains,
    /// Largest |det| over the assigned poles at the solution.
    pub residual: f64,
    /// Index of the start it was found from.
    pub start: usize,
}

/// Typical scales of the unknowns: a stiffness from the inverse actuated receptance, a damping from that
/// over the poles' frequency.
pub fn scales(ha: &[Mat<C64>], poles: &[C64]) -> (f64, f64) {
    let mut s = 0.0;
    for h in ha {
        for i in 0..h.nrows() {
            s += 1.0 / h[(i, i)].norm().max(1e-300);
        }
    }
    let gs = (s / ha.iter().map(|h| h.nrows()).sum::<usize>().max(1) as f64).max(1e-12);
    let w = poles.iter().map(|p| p.norm()).sum::<f64>() / poles.len().max(1) as f64;
    (gs, gs / w.max(1e-12))
}

/// Solves the assignment equations from each start; returns the distinct converged solutions in the order
/// found (a start's solution first). `tol` is the largest accepted |det|.
pub fn solve(
    sys: &SecondOrder,
    lp: &ControlLoop,
    poles: &[C64],
    starts: &[Gains],
    tol: f64,
) -> Result<(Vec<Solution>, (f64, f64))> {
    if 2 * poles.len() != lp.unknowns() {
        return Err(Error::Unsupported(format!(
            "{} pole pairs give {} equations for {} unknown gains",
            poles.len(),
            2 * poles.len(),
            lp.unknowns()
        )));
    }
    let ha: Vec<Mat<C64>> = poles.iter().map(|&mu| actuated_receptance(sys, &lp.inputs, mu)).collect::<Result<_>>()?;
    let scale = scales(&ha, poles);
    let mut found: Vec<Solution> = Vec::new();
    for (k, s0) in starts.iter().enumerate() {
        let x0 = DVector::from_vec(lp.vector_of(s0, scale));
        let problem = Problem { lp, ha: &ha, poles, scale, x: x0 };
        let (mut p, _report) =
            levenberg_marquardt::LevenbergMarquardt::new().with_patience(400).with_tol(1e-15).minimize(problem);
        // Polish with Newton steps on the square system (the Jacobian is exact): LM stops at its tolerances,
        // which on a flat direction can leave the gains short in the 5th digit.
        polish(&mut p);
        let gains = lp.gains_of(p.x.as_slice(), scale);
        let r = residuals(lp, &ha, poles, &gains);
        let res = r.chunks(2).map(|c| (c[0] * c[0] + c[1] * c[1]).sqrt()).fold(0.0f64, f64::max);
        if !(res.is_finite() && res <= tol) {
            continue;
        }
        let same = |a: &Gains| {
            a.stiffness.iter().zip(&gains.stiffness).all(|(x, y)| (x - y).abs() <= 1e-6 * scale.0)
                && a.damping.iter().zip(&gains.damping).all(|(x, y)| (x - y).abs() <= 1e-6 * scale.1)
        };
        if !found.iter().any(|f| same(&f.gains)) {
            found.push(Solution { gains, residual: res, start: k });
        }
    }
    Ok((found, scale))
}

/// All 2n closed-loop poles (eq. 7.32 / 7.37), sorted by imaginary then real part.
pub fn closed_loop_poles(sys: &SecondOrder, lp: &ControlLoop, g: &Gains) -> Result<Vec<C64>> {
    let mut p: Vec<C64> = numerics::state_space(&lp.closed(sys, g))?.into_iter().map(|p| p.s).collect();
    p.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
    Ok(p)
}

/// Deterministic pseudo-random starts (SplitMix64), log-uniform magnitudes within two decades of the scale,
/// either sign for displacement gains, positive for velocity gains.
pub fn random_starts(lp: &ControlLoop, scale: (f64, f64), count: usize, seed: u64) -> Vec<Gains> {
    let mut state = seed;
    let mut next = || {
        state = state.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        ((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64
    };
    let m = lp.m();
    (0..count)
        .map(|_| {
            let mut g = Gains { stiffness: vec![0.0; m], damping: vec![0.0; m] };
            for k in 0..m {
                if lp.displacement {
                    let mag = scale.0 * 10f64.powf(2.0 * next() - 1.5);
                    g.stiffness[k] = if next() < 0.5 { -mag } else { mag };
                }
                if lp.velocity {
                    g.damping[k] = scale.1 * 10f64.powf(2.0 * next() - 1.5);
                }
            }
            g
        })
        .collect()
}
