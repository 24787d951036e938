//! Quadratic eigenproblems (λ²M + λC + K)·x = 0 of one small block: solved densely through the state
//! matrix, or continued from nearby eigenpairs by Newton's method, which is how a Campbell sweep gets from
//! one speed to the next without a new eigen-decomposition.
//!
//! Continuation is only trusted where it cannot have gone wrong: every eigenpair must converge
//! (quadratically, to a correction below 1e-10 of its size), the converged eigenvalues must be distinct,
//! and each must have moved from its prediction by less than a fifth of its distance to any other. Then the
//! converged set is the whole spectrum (2n distinct eigenvalues of a problem that has 2n) and each
//! eigenvalue is the one its branch leads to. Anything else (a Jordan block such as a rigid-body double
//! zero, two branches close together, a step too long) makes the caller solve the block densely.

use super::{Mat, Pole, SecondOrder, C64};
use crate::error::Result;

/// Relative size of the last Newton correction at which an eigenvalue counts as converged: the error left
/// is then of the order of its square.
const CONVERGED: f64 = 1e-10;
/// Newton steps before a continuation is given up (a good prediction needs one or two).
const MAX_STEPS: usize = 6;
/// The largest move from the prediction, as a fraction of the distance to the nearest other eigenvalue,
/// for the converged eigenvalue to count as the continuation of its branch.
const BASIN: f64 = 0.2;
/// The largest move of an eigenvalue over one step, as a fraction of its distance to the nearest other
/// eigenvalue of its block, for the step to count as continuing its branch.
const MOVE: f64 = 0.25;
/// Eigenvalues closer than this (relative to the block's largest) count as not distinct.
const DISTINCT: f64 = 1e-7;
/// The largest relative rounding sensitivity of a continued eigenvalue (see `continue_poles`).
const CONDITION: f64 = 1e-10;

/// The matrices of a quadratic eigenproblem, column-major; real when every entry is.
#[derive(Debug, Clone)]
pub enum Matrices {
    Real { m: Vec<f64>, c: Vec<f64>, k: Vec<f64> },
    Complex { m: Vec<C64>, c: Vec<C64>, k: Vec<C64> },
}

/// One quadratic eigenproblem of size n.
#[derive(Debug, Clone)]
pub struct Quadratic {
    pub n: usize,
    pub mats: Matrices,
}

/// Scratch space for continuation, sized once for the largest block (nothing is allocated per step).
#[derive(Debug, Default)]
pub struct Workspace {
    a: Vec<C64>,
    b: Vec<C64>,
    w: Vec<C64>,
    /// The eigenvalues at the last speed.
    last: Vec<C64>,
}

impl Workspace {
    fn ready(&mut self, n: usize) {
        let k = n + 1;
        let z = C64::new(0.0, 0.0);
        if self.a.len() < k * k {
            self.a.resize(k * k, z);
            self.b.resize(k, z);
            self.w.resize(k, z);
        }
    }
}

/// The poles a continuation carries: for a real problem only those with Im s ≥ 0 (the others are their
/// conjugates), for a complex one all 2n. Shapes are the displacement vectors, any scaling.
pub fn carried(q: &Quadratic, all: Vec<Pole>) -> Vec<Pole> {
    match q.mats {
        Matrices::Real { .. } => all.into_iter().filter(|p| p.s.im >= 0.0).collect(),
        Matrices::Complex { .. } => all,
    }
}

impl Quadratic {
    pub fn is_real(&self) -> bool {
        matches!(self.mats, Matrices::Real { .. })
    }

    /// All 2n eigenpairs (shapes left empty when `vectors` is false), densely through the state matrix.
    pub fn dense(&self, vectors: bool) -> Result<Vec<Pole>> {
        let n = self.n;
        match &self.mats {
            Matrices::Real { m, c, k } => {
                let f = |a: &[f64]| Mat::<f64>::from_fn(n, n, |i, j| a[i + j * n]);
                let sys = SecondOrder { m: f(m), c: f(c), k: f(k), kh: None };
                if vectors {
                    super::state_space(&sys)
                } else {
                    Ok(super::state_space_eigenvalues(&sys)?
                        .into_iter()
                        .map(|s| Pole { s, shape: Vec::new() })
                        .collect())
                }
            }
            Matrices::Complex { m, c, k } => {
                let f = |a: &[C64]| Mat::<C64>::from_fn(n, n, |i, j| a[i + j * n]);
                super::complex_state_space(&f(m), &f(c), &f(k), vectors)
            }
        }
    }

    /// Continues `poles` (the carried set of the last speed, see [`carried`]) to this problem from the
    /// predicted eigenvalues `predicted`, in place. False when the continuation cannot be trusted (see
    /// the module's notes); `poles` are then left in an unspecified state and the caller solves densely.
    pub fn continue_poles(&self, poles: &mut [Pole], predicted: &[C64], ws: &mut Workspace) -> bool {
        ws.ready(self.n);
        let real = self.is_real();
        let top = predicted.iter().fold(0.0f64, |a, s| a.max(s.norm()));
        if top == 0.0 || !top.is_finite() {
            return false;
        }
        ws.last.clear();
        ws.last.extend(poles.iter().map(|p| p.s));
        for (i, (p, &pred)) in poles.iter_mut().zip(predicted).enumerate() {
            let was_real = p.s.im == 0.0;
            let scale = pred.norm().max(1e-6 * top);
            // The distance to the nearest other predicted eigenvalue: Newton's error after a correction
            // Δ is about |Δ|²/gap.
            let mut gap2 = f64::INFINITY;
            for (j, &q) in predicted.iter().enumerate() {
                if j != i {
                    gap2 = gap2.min((pred - q).norm_sqr());
                }
                if real && q.im != 0.0 {
                    gap2 = gap2.min((pred - q.conj()).norm_sqr());
                }
            }
            let gap = gap2.sqrt().min(scale);
            let Some(s) = (match &self.mats {
                Matrices::Real { m, c, k } => newton(self.n, m, c, k, pred, &mut p.shape, scale, gap, ws),
                Matrices::Complex { m, c, k } => newton(self.n, m, c, k, pred, &mut p.shape, scale, gap, ws),
            }) else {
                return false;
            };
            // A real problem's carried poles stay on their side of the real axis.
            if real && (was_real != (s.im == 0.0) || s.im < 0.0) {
                return false;
            }
            p.s = s;
        }
        // Distinct, and each the continuation of its own branch.
        for (i, (p, &pred)) in poles.iter().zip(predicted).enumerate() {
            let mut gap2 = f64::INFINITY;
            for (j, q) in poles.iter().enumerate() {
                if j != i {
                    gap2 = gap2.min((p.s - q.s).norm_sqr());
                }
                if real && q.s.im != 0.0 {
                    gap2 = gap2.min((p.s - q.s.conj()).norm_sqr());
                }
            }
            let gap = gap2.sqrt();
            // Two branches of one block near each other (a veering): left to the dense solve and the
            // tracker's pairing by shape, as everywhere branches come close.
            if gap <= DISTINCT * top || (p.s - pred).norm() > BASIN * gap || (p.s - ws.last[i]).norm() > MOVE * gap {
                return false;
            }
            // A small eigenvalue close to another (the two halves of a split Jordan block, such as the
            // rigid-body rotation's ±σ at low speed) is sensitive to rounding as ε·|λ|max²/gap: solved
            // individually the two drift apart by that much, so the block is solved densely instead.
            if f64::EPSILON * top * top / gap > CONDITION * p.s.norm() {
                return false;
            }
        }
        true
    }
}

/// Newton's method on the bordered system [[T(λ), T'(λ)x], [wᴴ, 0]]·[Δx; Δλ] = −[T(λ)x; wᴴx − 1] with
/// w = x₀/|x₀|², from λ₀ = `lam` and x₀ = `x` (updated in place). The converged λ, or `None`. Converged
/// means a correction below `CONVERGED·scale`, or one small enough that the error it leaves (about
/// |Δλ|²/`gap`, quadratic convergence) is below 1e-3 of that.
#[allow(clippy::too_many_arguments)]
fn newton<T: Entry>(
    n: usize,
    m: &[T],
    c: &[T],
    k: &[T],
    lam: C64,
    x: &mut [C64],
    scale: f64,
    gap: f64,
    ws: &mut Workspace,
) -> Option<C64> {
    let ld = n + 1;
    let nx2: f64 = x.iter().map(|v| v.norm_sqr()).sum();
    if nx2 == 0.0 || !nx2.is_finite() {
        return None;
    }
    // Fix the scaling wᴴx = 1 with w = x₀/|x₀|² (so the start satisfies it).
    let inv = 1.0 / nx2;
    for (w, v) in ws.w.iter_mut().zip(x.iter()) {
        *w = v.conj() * inv;
    }
    let mut lam = lam;
    for _ in 0..MAX_STEPS {
        let (a, b, w) = (&mut ws.a, &mut ws.b, &ws.w);
        let l2 = lam * lam;
        let dl = lam + lam;
        for v in b[..n].iter_mut() {
            *v = C64::new(0.0, 0.0);
        }
        // Column n of A accumulates T'(λ)·x, b accumulates −T(λ)·x.
        for i in 0..n {
            a[i + n * ld] = C64::new(0.0, 0.0);
        }
        for j in 0..n {
            let xj = x[j];
            let col = j * n;
            for i in 0..n {
                let (mm, cc, kk) = (m[col + i], c[col + i], k[col + i]);
                let t = kk.plus(mm.times(l2) + cc.times(lam));
                let d = cc.plus(mm.times(dl));
                a[i + j * ld] = t;
                b[i] -= t * xj;
                a[i + n * ld] += d * xj;
            }
            a[n + j * ld] = w[j];
        }
        a[n + n * ld] = C64::new(0.0, 0.0);
        let wx: C64 = (0..n).map(|j| a[n + j * ld] * x[j]).sum();
        b[n] = C64::new(1.0, 0.0) - wx;
        if !lu_solve(ld, a, b) {
            return None;
        }
        let step = b[n];
        lam += step;
        let mut dx = 0.0f64;
        let mut xn = 0.0f64;
        for (xi, d) in x.iter_mut().zip(b.iter()) {
            *xi += *d;
            dx = dx.max(d.norm_sqr());
            xn = xn.max(xi.norm_sqr());
        }
        if !lam.re.is_finite() || !lam.im.is_finite() || !xn.is_finite() {
            return None;
        }
        let st = step.norm();
        let small = st <= CONVERGED * scale || st * st <= 1e-3 * CONVERGED * scale * gap;
        if small && dx <= 1e-3 * CONVERGED * xn {
            return Some(lam);
        }
    }
    None
}

/// A matrix entry, real or complex, multiplied into complex numbers.
trait Entry: Copy {
    fn times(self, z: C64) -> C64;
    fn plus(self, z: C64) -> C64;
}

impl Entry for f64 {
    #[inline(always)]
    fn times(self, z: C64) -> C64 {
        z * self
    }
    #[inline(always)]
    fn plus(self, z: C64) -> C64 {
        C64::new(z.re + self, z.im)
    }
}

impl Entry for C64 {
    #[inline(always)]
    fn times(self, z: C64) -> C64 {
        z * self
    }
    #[inline(always)]
    fn plus(self, z: C64) -> C64 {
        z + self
    }
}

/// Solves A·y = b in place (b becomes y) by Gaussian elimination with partial pivoting; A (column-major,
/// size `ld`) is overwritten. False for a zero pivot.
fn lu_solve(ld: usize, a: &mut [C64], b: &mut [C64]) -> bool {
    let n = ld;
    let l1 = |z: C64| z.re.abs() + z.im.abs();
    for col in 0..n {
        let mut p = col;
        let mut best = l1(a[col + col * ld]);
        for r in col + 1..n {
            let v = l1(a[r + col * ld]);
            if v > best {
                best = v;
                p = r;
            }
        }
        if best == 0.0 || !best.is_finite() {
            return false;
        }
        if p != col {
            for j in col..n {
                a.swap(col + j * ld, p + j * ld);
            }
            b.swap(col, p);
        }
        // The multipliers, stored in the column; then the trailing columns updated column by column
        // (contiguous inner loops).
        let inv = a[col + col * ld].inv();
        let bc = b[col];
        for r in col + 1..n {
            let f = a[r + col * ld] * inv;
            a[r + col * ld] = f;
            b[r] -= f * bc;
        }
        for j in col + 1..n {
            let v = a[col + j * ld];
            if v == C64::new(0.0, 0.0) {
                continue;
            }
            let (head, tail) = a.split_at_mut(j * ld);
            let lcol = &head[col * ld + col + 1..col * ld + n];
            for (x, &f) in tail[col + 1..n].iter_mut().zip(lcol) {
                *x -= f * v;
            }
        }
    }
    for col in (0..n).rev() {
        let v = b[col] / a[col + col * ld];
        b[col] = v;
        for r in 0..col {
            b[r] -= a[r + col * ld] * v;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped gyroscopic 3-DOF problem, complex when `complex`.
    fn problem(omega: f64, complex: bool) -> Quadratic {
        let n = 3;
        let m = [2.0, 0.0, 0.0, 0.0, 1.5, 0.0, 0.0, 0.0, 1.0];
        let k = [900.0, -300.0, 0.0, -300.0, 700.0, -200.0, 0.0, -200.0, 400.0];
        let c = [0.4, 0.0, 0.0, 0.0, 0.3, 0.0, 0.0, 0.0, 0.2];
        let g = [0.0, -2.0, 0.0, 2.0, 0.0, 0.5, 0.0, -0.5, 0.0];
        if complex {
            let cm = |a: &[f64]| a.iter().map(|&v| C64::new(v, 0.0)).collect::<Vec<_>>();
            let cc: Vec<C64> = (0..9).map(|i| C64::new(c[i], omega * g[i] * 0.3)).collect();
            Quadratic { n, mats: Matrices::Complex { m: cm(&m), c: cc, k: cm(&k) } }
        } else {
            let cc: Vec<f64> = (0..9).map(|i| c[i] + omega * g[i]).collect();
            Quadratic { n, mats: Matrices::Real { m: m.to_vec(), c: cc, k: k.to_vec() } }
        }
    }

    fn sorted(mut v: Vec<C64>) -> Vec<C64> {
        v.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
        v
    }

    #[test]
    fn continuation_reaches_the_dense_poles_and_shapes() {
        for complex in [false, true] {
            let mut ws = Workspace::default();
            let q0 = problem(1.0, complex);
            let mut poles = carried(&q0, q0.dense(true).unwrap());
            for step in 1..=40 {
                let q = problem(1.0 + 0.05 * step as f64, complex);
                let pred: Vec<C64> = poles.iter().map(|p| p.s).collect();
                assert!(q.continue_poles(&mut poles, &pred, &mut ws), "step {step}");
                let dense = sorted(carried(&q, q.dense(true).unwrap()).into_iter().map(|p| p.s).collect());
                let got = sorted(poles.iter().map(|p| p.s).collect());
                assert_eq!(dense.len(), got.len());
                for (a, b) in dense.iter().zip(&got) {
                    assert!((a - b).norm() <= 1e-12 * a.norm(), "{a} vs {b}");
                }
                // Each shape is an eigenvector: |T(λ)x| ≤ 1e-12 |T||x|.
                for p in &poles {
                    let (m, c, k): (Vec<C64>, Vec<C64>, Vec<C64>) = match &q.mats {
                        Matrices::Real { m, c, k } => {
                            let z = |a: &Vec<f64>| a.iter().map(|&v| C64::new(v, 0.0)).collect();
                            (z(m), z(c), z(k))
                        }
                        Matrices::Complex { m, c, k } => (m.clone(), c.clone(), k.clone()),
                    };
                    let t: Vec<C64> = (0..9).map(|i| p.s * p.s * m[i] + p.s * c[i] + k[i]).collect();
                    let tn = t.iter().fold(0.0f64, |a, v| a.max(v.norm()));
                    let xn = p.shape.iter().fold(0.0f64, |a, v| a.max(v.norm()));
                    for i in 0..3 {
                        let r: C64 = (0..3).map(|j| t[i + 3 * j] * p.shape[j]).sum();
                        assert!(r.norm() <= 1e-12 * tn * xn);
                    }
                }
            }
        }
    }

    #[test]
    fn a_jump_too_long_or_a_double_root_is_refused() {
        let mut ws = Workspace::default();
        let q0 = problem(1.0, false);
        let poles0 = carried(&q0, q0.dense(true).unwrap());
        // Two branches predicted at the same eigenvalue: both converge to it (not distinct), or one leaves
        // its prediction by more than the basin allows.
        let mut poles = poles0.clone();
        let mut pred: Vec<C64> = poles.iter().map(|p| p.s).collect();
        pred[0] = pred[1];
        let q = problem(1.0, false);
        assert!(!q.continue_poles(&mut poles, &pred, &mut ws));
        // A double zero (no stiffness): Newton's Jacobian is singular there.
        let n = 1;
        let z = Quadratic { n, mats: Matrices::Real { m: vec![1.0], c: vec![0.0], k: vec![0.0] } };
        let mut p = vec![Pole { s: C64::new(1e-9, 0.0), shape: vec![C64::new(1.0, 0.0)] }];
        assert!(!z.continue_poles(&mut p, &[C64::new(1e-9, 0.0)], &mut ws));
    }
}
