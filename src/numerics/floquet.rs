//! Floquet theory of linear periodic systems x' = A(t)·x, A(t + T) = A(t): the monodromy matrix Φ(T)
//! (the state transition over one period) and its eigenvalues, the Floquet multipliers μ. The system is
//! stable when every |μ| < 1, has bounded solutions on the unit circle (undamped, no parametric
//! resonance), and grows as |μ|^(t/T) when some |μ| > 1.
//!
//! Φ(T) is the ordered product of the transition matrices of the steps between breakpoints. On a step of
//! length h the 4th-order Magnus integrator with two Gauss points (t₁,₂ = t + h/2 ∓ h√3/6) gives
//! exp(h/2·(A₁ + A₂) + √3·h²/12·[A₂, A₁]); where A is constant on the step (a rectangular mesh-stiffness
//! wave between its switching times) the commutator vanishes and the step is exact, so such a period needs
//! one step per piece. The exponential is Higham's scaling and squaring with the [13/13] Padé approximant
//! ("The scaling and squaring method for the matrix exponential revisited", SIAM J. Matrix Anal. Appl. 26,
//! 2005), accurate to rounding.

use super::{Mat, Scale};
use crate::error::{Error, Result};
use crate::numerics::C64;

/// e^A by scaling and squaring with the [13/13] Padé approximant.
pub fn expm(a: &Mat<f64>) -> Mat<f64> {
    const B: [f64; 14] = [
        64764752532480000.0,
        32382376266240000.0,
        7771770303897600.0,
        1187353796428800.0,
        129060195264000.0,
        10559470521600.0,
        670442572800.0,
        33522128640.0,
        1323241920.0,
        40840800.0,
        960960.0,
        16380.0,
        182.0,
        1.0,
    ];
    const THETA13: f64 = 5.371920351148152;
    let n = a.nrows();
    let norm1 = (0..n).map(|j| (0..n).map(|i| a[(i, j)].abs()).sum::<f64>()).fold(0.0, f64::max);
    let s = if norm1 > THETA13 { (norm1 / THETA13).log2().ceil().max(0.0) as i32 } else { 0 };
    let a = a * Scale(0.5f64.powi(s));
    let id = Mat::<f64>::identity(n, n);
    let a2 = &a * &a;
    let a4 = &a2 * &a2;
    let a6 = &a4 * &a2;
    let u_inner = &a6 * (&a6 * Scale(B[13]) + &a4 * Scale(B[11]) + &a2 * Scale(B[9]))
        + &a6 * Scale(B[7])
        + &a4 * Scale(B[5])
        + &a2 * Scale(B[3])
        + &id * Scale(B[1]);
    let u = &a * u_inner;
    let v = &a6 * (&a6 * Scale(B[12]) + &a4 * Scale(B[10]) + &a2 * Scale(B[8]))
        + &a6 * Scale(B[6])
        + &a4 * Scale(B[4])
        + &a2 * Scale(B[2])
        + &id * Scale(B[0]);
    let mut r = super::solve(&(&v - &u), &(&v + &u));
    for _ in 0..s {
        r = &r * &r;
    }
    r
}

/// The monodromy matrix of x' = A(t)·x over the pieces between `breaks` (increasing, first the start and
/// last the end of the period), `steps` Magnus steps per piece (1 where A is constant on each piece).
pub fn monodromy(a: &dyn Fn(f64) -> Mat<f64>, breaks: &[f64], steps: usize) -> Mat<f64> {
    let n = a(breaks[0]).nrows();
    let mut phi = Mat::<f64>::identity(n, n);
    let g = 3f64.sqrt() / 6.0;
    for w in breaks.windows(2) {
        // A run may be stopped between pieces (Ctrl-C from Python).
        crate::progress::check();
        let (t0, t1) = (w[0], w[1]);
        if t1 <= t0 {
            continue;
        }
        let h = (t1 - t0) / steps as f64;
        for k in 0..steps {
            let mid = t0 + (k as f64 + 0.5) * h;
            let omega = if steps == 1 && h > 0.0 && is_constant_piece(a, t0, t1) {
                a(mid) * Scale(h)
            } else {
                let (a1, a2) = (a(mid - g * h), a(mid + g * h));
                let comm = &a2 * &a1 - &a1 * &a2;
                (&a1 + &a2) * Scale(h / 2.0) + comm * Scale(3f64.sqrt() * h * h / 12.0)
            };
            phi = expm(&omega) * &phi;
        }
    }
    phi
}

/// Whether A is the same at both Gauss points of a piece (a constant piece: one exact step).
fn is_constant_piece(a: &dyn Fn(f64) -> Mat<f64>, t0: f64, t1: f64) -> bool {
    let g = 3f64.sqrt() / 6.0;
    let (mid, h) = (0.5 * (t0 + t1), t1 - t0);
    let (a1, a2) = (a(mid - g * h), a(mid + g * h));
    (0..a1.nrows()).all(|i| (0..a1.ncols()).all(|j| a1[(i, j)] == a2[(i, j)]))
}

/// The Floquet multipliers (the eigenvalues of the monodromy matrix).
pub fn multipliers(phi: &Mat<f64>) -> Result<Vec<C64>> {
    let n = phi.nrows();
    if (0..n).any(|i| (0..n).any(|j| !phi[(i, j)].is_finite())) {
        return Err(Error::Diverged(
            "the monodromy matrix is not finite (the solution overflows in one period)".into(),
        ));
    }
    let m = nalgebra::DMatrix::<f64>::from_fn(n, n, |i, j| phi[(i, j)]);
    let schur = nalgebra::linalg::Schur::try_new(m, f64::EPSILON, 1000 * n.max(1)).ok_or_else(|| {
        Error::not_converged(
            "eigensolver (real Schur)",
            None,
            "eigensolver (real Schur) of the monodromy matrix did not converge",
        )
    })?;
    Ok(schur.complex_eigenvalues().iter().map(|c| C64::new(c.re, c.im)).collect())
}

/// The state matrix [[0, ω_s·I], [−K/ω_s, −C]] of the scaled modal state (y, y'/ω_s) (unit modal masses),
/// which keeps the exponential's scaling from growing with the stiffness.
pub fn state(k: &Mat<f64>, c: &Mat<f64>, ws: f64) -> Mat<f64> {
    let n = k.nrows();
    let mut a = Mat::<f64>::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = ws;
        for j in 0..n {
            a[(n + i, j)] = -k[(i, j)] / ws;
            a[(n + i, n + j)] = -c[(i, j)];
        }
    }
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    fn mat(rows: &[&[f64]]) -> Mat<f64> {
        Mat::from_fn(rows.len(), rows[0].len(), |i, j| rows[i][j])
    }

    #[test]
    fn the_exponential_of_an_oscillator_is_its_rotation() {
        // x'' + w²x = 0 over t: [[cos wt, sin wt / w], [−w sin wt, cos wt]], for small and large wt.
        for (w, t) in [(1.0, 0.3), (3.0, 2.0), (2000.0, 0.05), (1e-3, 1.0)] {
            let e = expm(&mat(&[&[0.0, t], &[-w * w * t, 0.0]]));
            let (c, s) = ((w * t).cos(), (w * t).sin());
            let want = [[c, s / w], [-w * s, c]];
            for i in 0..2 {
                for j in 0..2 {
                    // Rounding grows with the phase wt (100 rad in the third case).
                    let scale = (if i == j {
                        1.0
                    } else if i == 0 {
                        1.0 / w
                    } else {
                        w
                    }) * (1.0 + w * t);
                    assert!((e[(i, j)] - want[i][j]).abs() <= 1e-11 * scale, "w {w} t {t}: {:?}", e);
                }
            }
        }
        // A nilpotent matrix: e^N = I + N.
        let e = expm(&mat(&[&[0.0, 5.0], &[0.0, 0.0]]));
        for (got, want) in [(e[(0, 0)], 1.0), (e[(0, 1)], 5.0), (e[(1, 0)], 0.0), (e[(1, 1)], 1.0)] {
            assert!((got - want).abs() <= 4.0 * f64::EPSILON * want.abs().max(1.0), "{got} against {want}");
        }
    }

    /// Mathieu's equation x'' + (δ + ε cos t)x = 0: the largest multiplier's modulus.
    fn mathieu(delta: f64, eps: f64, damping: f64) -> f64 {
        let a = move |t: f64| mat(&[&[0.0, 1.0], &[-(delta + eps * t.cos()), -damping]]);
        let phi = monodromy(&a, &[0.0, std::f64::consts::TAU], 200);
        multipliers(&phi).unwrap().iter().map(|m| m.norm()).fold(0.0, f64::max)
    }

    /// The first tongue's edge on one side of δ = 1/4, by bisection between a stable and an unstable δ.
    fn edge(eps: f64, mut stable: f64, mut unstable: f64) -> f64 {
        for _ in 0..50 {
            let mid = 0.5 * (stable + unstable);
            if mathieu(mid, eps, 0.0) > 1.0 + 1e-9 {
                unstable = mid;
            } else {
                stable = mid;
            }
        }
        0.5 * (stable + unstable)
    }

    #[test]
    fn mathieus_first_tongue_has_its_known_boundaries() {
        // δ = 1/4 ± ε/2 − ε²/8 + O(ε³) (the transition curves of the first tongue).
        for eps in [0.02, 0.05, 0.1] {
            let upper = edge(eps, 0.25 + eps, 0.25);
            let lower = edge(eps, 0.25 - eps, 0.25);
            for (got, want) in
                [(upper, 0.25 + eps / 2.0 - eps * eps / 8.0), (lower, 0.25 - eps / 2.0 - eps * eps / 8.0)]
            {
                assert!((got - want).abs() <= 0.1 * eps.powi(3) + 1e-9, "ε {eps}: edge {got}, expected {want}");
            }
        }
        // At the tongue's centre the growth rate is Landau & Lifshitz's s = h·ω₀/4 (ω₀ = 1/2, h = 4ε):
        // s = ε/2, so |μ| = e^{s·2π} = e^{πε} (to O(ε²)).
        let mu = mathieu(0.25, 0.02, 0.0);
        assert!((mu.ln() - std::f64::consts::PI * 0.02).abs() < 2e-4, "{mu}");
    }

    #[test]
    fn constant_stiffness_has_no_parametric_instability() {
        for delta in [0.1, 0.25, 1.0, 2.3] {
            // Undamped: on the unit circle; damped: inside it, as e^{−cT/2}.
            assert!((mathieu(delta, 0.0, 0.0) - 1.0).abs() < 1e-10, "δ {delta}");
            let mu = mathieu(delta, 0.0, 0.05);
            assert!((mu - (-0.05 * std::f64::consts::PI).exp()).abs() < 1e-10, "δ {delta}: {mu}");
        }
        // Damping closes the tongue where ε is small against it.
        assert!(mathieu(0.25, 0.02, 0.05) < 1.0);
    }

    #[test]
    fn a_rectangular_wave_is_exact_in_one_step_per_piece() {
        // Meissner's equation: x'' + w²(t)x = 0 with w² = a on [0, T/2), b on [T/2, T): the product of the
        // two rotations, in closed form.
        let (a2, b2, t) = (1.3f64, 0.4f64, 2.0f64);
        let f = move |s: f64| mat(&[&[0.0, 1.0], &[-(if s < t / 2.0 { a2 } else { b2 }), 0.0]]);
        let phi = monodromy(&f, &[0.0, t / 2.0, t], 1);
        let rot = |w2: f64, h: f64| {
            let w = w2.sqrt();
            mat(&[&[(w * h).cos(), (w * h).sin() / w], &[-w * (w * h).sin(), (w * h).cos()]])
        };
        let want = rot(b2, t / 2.0) * rot(a2, t / 2.0);
        for i in 0..2 {
            for j in 0..2 {
                assert!((phi[(i, j)] - want[(i, j)]).abs() < 1e-13, "{i}{j}: {:?} {:?}", phi, want);
            }
        }
        // Its trace decides stability (|tr Φ| > 2: unstable), and the multipliers' product is det Φ = 1.
        let mu = multipliers(&phi).unwrap();
        let prod = mu[0] * mu[1];
        assert!((prod.re - 1.0).abs() < 1e-12 && prod.im.abs() < 1e-12);
    }
}
