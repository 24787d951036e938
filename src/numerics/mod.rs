//! The only module that talks to faer: eigenproblems and linear solves. Everything above works with plain
//! `Vec`s of `f64`/[`C64`] and the dense matrix type [`Mat`] (re-exported here with [`Scale`]), and calls
//! the decompositions through the functions below (a test in `tests/layering.rs` keeps it so).

pub mod condition;
pub mod estimate;
pub mod floquet;
pub mod identify;
pub mod mac;
pub mod ode;
pub mod quadratic;
pub mod resample;
pub mod spectral;
pub mod tracking;
pub mod transient;

use crate::error::{Error, Result};
use faer::linalg::solvers::{Solve, SolveLstsq};
use faer::Side;
pub use faer::{Mat, Scale};

/// A·X = B by LU with partial pivoting (a singular A gives non-finite entries, which callers check).
pub fn solve(a: &Mat<f64>, b: &Mat<f64>) -> Mat<f64> {
    a.partial_piv_lu().solve(b)
}

/// A·X = B for complex A and B by LU with partial pivoting.
pub fn solve_complex(a: &Mat<C64>, b: &Mat<C64>) -> Mat<C64> {
    a.partial_piv_lu().solve(b)
}

/// An LU factorisation (partial pivoting) kept to solve with several right-hand sides.
pub struct Lu(faer::linalg::solvers::PartialPivLu<f64>);

impl Lu {
    /// Factorises A.
    pub fn new(a: &Mat<f64>) -> Lu {
        Lu(a.partial_piv_lu())
    }
    /// A⁻¹·B.
    pub fn solve(&self, b: &Mat<f64>) -> Mat<f64> {
        self.0.solve(b)
    }
}

/// The least-squares solution of A·x ≈ b (complex, by Householder QR).
pub fn least_squares_complex(a: &Mat<C64>, b: &Mat<C64>) -> Mat<C64> {
    a.qr().solve_lstsq(b)
}

/// The least-squares solution of A·x ≈ b (real, by Householder QR).
pub fn least_squares(a: &Mat<f64>, b: &Mat<f64>) -> Mat<f64> {
    a.qr().solve_lstsq(b)
}

/// The eigenvalues and right eigenvectors (columns) of a general real matrix.
pub fn real_eigen(a: &Mat<f64>) -> Result<(Vec<C64>, Mat<C64>)> {
    let e = a.eigen().map_err(not_converged)?;
    let (s, u) = (e.S(), e.U());
    Ok(((0..a.nrows()).map(|j| s[j]).collect(), u.to_owned()))
}

/// The eigenvalues of a real symmetric matrix (its lower triangle is read), ascending.
pub fn symmetric_eigenvalues(a: &Mat<f64>) -> Result<Vec<f64>> {
    a.self_adjoint_eigenvalues(Side::Lower).map_err(|e| {
        Error::not_converged("symmetric eigensolver", None, format!("symmetric eigensolver failed: {e:?}"))
    })
}

/// The eigen-decomposition of a Hermitian matrix (its lower triangle is read): eigenvalues ascending and
/// the orthonormal eigenvectors as columns.
pub fn hermitian_eigen(a: &Mat<C64>) -> Result<(Vec<f64>, Mat<C64>)> {
    let e = a.self_adjoint_eigen(Side::Lower).map_err(|e| {
        Error::not_converged("Hermitian eigensolver", None, format!("Hermitian eigensolver failed: {e:?}"))
    })?;
    Ok(((0..a.nrows()).map(|j| e.S()[j].re).collect(), e.U().to_owned()))
}

/// Whether a real symmetric matrix (its lower triangle) is positive definite (a Cholesky factor exists).
pub fn positive_definite(a: &Mat<f64>) -> bool {
    a.llt(Side::Lower).is_ok()
}

/// A linear second-order system M q'' + C q' + (K + i·K_h) q = f; K_h is the hysteretic part.
#[derive(Debug, Clone)]
pub struct SecondOrder {
    /// Mass matrix.
    pub m: Mat<f64>,
    /// Viscous (and gyroscopic) matrix.
    pub c: Mat<f64>,
    /// Stiffness matrix.
    pub k: Mat<f64>,
    /// Hysteretic stiffness (loss factor × stiffness), if any.
    pub kh: Option<Mat<f64>>,
}

impl SecondOrder {
    /// Number of degrees of freedom.
    pub fn n(&self) -> usize {
        self.m.nrows()
    }
    /// True when C and K_h vanish and the problem is a symmetric generalized eigenproblem.
    pub fn is_conservative_symmetric(&self) -> bool {
        let n = self.n();
        let c_zero = (0..n).all(|i| (0..n).all(|j| self.c[(i, j)] == 0.0));
        let k_sym = (0..n).all(|i| (0..i).all(|j| self.k[(i, j)] == self.k[(j, i)]));
        c_zero && self.kh.is_none() && k_sym
    }
}

/// Complex double.
pub type C64 = num_complex::Complex<f64>;

/// A solution of the symmetric-definite problem K φ = ω² M φ.
#[derive(Debug, Clone)]
pub struct SymModes {
    /// Eigenvalues ω² in ascending order.
    pub omega2: Vec<f64>,
    /// Mass-normalised mode shapes (φᵀ M φ = 1), one column per eigenvalue.
    pub shapes: Mat<f64>,
}

/// Solves K φ = ω² M φ for symmetric K and symmetric positive-definite M (Cholesky of M, then a
/// symmetric eigenproblem: the standard reduction, since faer has no generalized symmetric solver).
pub fn sym_definite(k: &Mat<f64>, m: &Mat<f64>) -> Result<SymModes> {
    let llt =
        m.llt(Side::Lower).map_err(|_| Error::singular("mass matrix", "the mass matrix is not positive definite"))?;
    let l = llt.L().to_owned();
    // A = L⁻¹ K L⁻ᵀ = L⁻¹ (L⁻¹ K)ᵀ, since K is symmetric.
    let mut x = k.clone();
    l.solve_lower_triangular_in_place(x.as_mut());
    let mut a = x.transpose().to_owned();
    l.solve_lower_triangular_in_place(a.as_mut());
    // Symmetrise against rounding so the solver sees an exactly symmetric matrix.
    let a = (&a + a.transpose()) * faer::Scale(0.5);
    let evd = a.self_adjoint_eigen(Side::Lower).map_err(|e| {
        Error::not_converged("symmetric eigensolver", None, format!("symmetric eigensolver failed: {e:?}"))
    })?;
    let omega2: Vec<f64> = (0..a.nrows()).map(|i| evd.S()[i]).collect();
    let mut shapes = evd.U().to_owned();
    l.transpose().solve_upper_triangular_in_place(shapes.as_mut());
    Ok(SymModes { omega2, shapes })
}

/// One eigenpair of the first-order (state-space) form.
#[derive(Debug, Clone)]
pub struct Pole {
    /// The eigenvalue s (rad/s).
    pub s: C64,
    /// Displacement part of the eigenvector (the first n of 2n components), unnormalised.
    pub shape: Vec<C64>,
}

/// The balanced state matrix of M q'' + C q' + (K + iK_h) q = 0: A = [[0, w0·I], [−M⁻¹K/w0, −M⁻¹C]]
/// (eq. 3.71b with the state [q; q'/w0], w0² the largest diagonal of M⁻¹K: A's blocks then have comparable
/// norms, which keeps repeated eigenvalues accurate to ~1e-12 instead of ~1e-8).
enum StateMatrix {
    Real(Mat<f64>),
    Complex(Mat<C64>),
}

fn state_matrix(sys: &SecondOrder) -> Result<StateMatrix> {
    let n = sys.n();
    let lu = sys.m.partial_piv_lu();
    let minv_k = lu.solve(&sys.k);
    let minv_c = lu.solve(&sys.c);
    if !(0..n).all(|i| (0..n).all(|j| minv_k[(i, j)].is_finite() && minv_c[(i, j)].is_finite())) {
        return Err(Error::singular("mass matrix", "the mass matrix is singular"));
    }
    let w0 = (0..n).map(|i| minv_k[(i, i)].abs()).fold(0.0f64, f64::max).sqrt().max(1.0);
    Ok(match &sys.kh {
        None => StateMatrix::Real(Mat::<f64>::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
            (true, true) => 0.0,
            (true, false) => w0 * f64::from(i + n == j),
            (false, true) => -minv_k[(i - n, j)] / w0,
            (false, false) => -minv_c[(i - n, j - n)],
        })),
        Some(kh) => {
            let minv_kh = lu.solve(kh);
            StateMatrix::Complex(Mat::<C64>::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
                (true, true) => C64::new(0.0, 0.0),
                (true, false) => C64::new(w0 * f64::from(i + n == j), 0.0),
                (false, true) => -C64::new(minv_k[(i - n, j)], minv_kh[(i - n, j)]) / w0,
                (false, false) => C64::new(-minv_c[(i - n, j - n)], 0.0),
            }))
        }
    })
}

fn not_converged(e: impl std::fmt::Debug) -> Error {
    Error::not_converged("eigensolver", None, format!("eigensolver did not converge: {e:?}"))
}

/// All 2n eigenpairs of M q'' + C q' + (K + iK_h) q = 0 through the state matrix (eq. 3.71b); complex
/// arithmetic only when K_h is present.
pub fn state_space(sys: &SecondOrder) -> Result<Vec<Pole>> {
    let n = sys.n();
    let eig = match state_matrix(sys)? {
        StateMatrix::Real(a) => a.eigen(),
        StateMatrix::Complex(a) => a.eigen(),
    }
    .map_err(not_converged)?;
    let (s, u) = (eig.S(), eig.U());
    Ok((0..2 * n).map(|j| Pole { s: s[j], shape: (0..n).map(|i| u[(i, j)]).collect() }).collect())
}

/// The 2n eigenvalues only, of the same state matrix as [`state_space`]. A real state matrix goes to
/// nalgebra's real Schur form (Francis double-shift QR), which at the sizes of gear models (≤ 60 states)
/// is about twice as fast as faer's eigenvalue routine, tuned for large matrices; a complex one
/// (hysteretic damping) to faer.
pub fn state_space_eigenvalues(sys: &SecondOrder) -> Result<Vec<C64>> {
    match state_matrix(sys)? {
        StateMatrix::Real(a) => {
            let n = a.nrows();
            let m = nalgebra::DMatrix::<f64>::from_fn(n, n, |i, j| a[(i, j)]);
            let schur = nalgebra::linalg::Schur::try_new(m, f64::EPSILON, 1000 * n.max(1)).ok_or_else(|| {
                Error::not_converged("eigensolver (real Schur)", None, "eigensolver (real Schur) did not converge")
            })?;
            Ok(schur.complex_eigenvalues().iter().map(|c| C64::new(c.re, c.im)).collect())
        }
        StateMatrix::Complex(a) => a.eigenvalues().map_err(not_converged),
    }
}

/// All 2n eigenpairs (shapes left empty when `vectors` is false) of (s²M + sC + K)·x = 0 with complex
/// matrices (a block of the complex Fourier basis), through the same balanced state matrix as
/// [`state_space`].
pub fn complex_state_space(m: &Mat<C64>, c: &Mat<C64>, k: &Mat<C64>, vectors: bool) -> Result<Vec<Pole>> {
    let n = m.nrows();
    let lu = m.partial_piv_lu();
    let minv_k = lu.solve(k);
    let minv_c = lu.solve(c);
    if !(0..n).all(|i| (0..n).all(|j| minv_k[(i, j)].is_finite() && minv_c[(i, j)].is_finite())) {
        return Err(Error::singular("mass matrix", "the mass matrix is singular"));
    }
    let w0 = (0..n).map(|i| minv_k[(i, i)].norm()).fold(0.0f64, f64::max).sqrt().max(1.0);
    let a = Mat::<C64>::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => C64::new(0.0, 0.0),
        (true, false) => C64::new(w0 * f64::from(i + n == j), 0.0),
        (false, true) => -minv_k[(i - n, j)] / w0,
        (false, false) => -minv_c[(i - n, j - n)],
    });
    if !vectors {
        let s = a.eigenvalues().map_err(not_converged)?;
        return Ok(s.into_iter().map(|s| Pole { s, shape: Vec::new() }).collect());
    }
    let eig = a.eigen().map_err(not_converged)?;
    let (s, u) = (eig.S(), eig.U());
    Ok((0..2 * n).map(|j| Pole { s: s[j], shape: (0..n).map(|i| u[(i, j)]).collect() }).collect())
}

/// The dynamic stiffness s²M + sC + K + iK_h at a complex frequency s (s = iω for harmonic motion).
pub fn dynamic_stiffness(sys: &SecondOrder, s: C64) -> Mat<C64> {
    let n = sys.n();
    Mat::<C64>::from_fn(n, n, |i, j| {
        let kh = sys.kh.as_ref().map_or(0.0, |k| k[(i, j)]);
        s * s * sys.m[(i, j)] + s * sys.c[(i, j)] + C64::new(sys.k[(i, j)], kh)
    })
}

/// The response x to a harmonic force F·e^{st}: (s²M + sC + K + iK_h)·x = F.
pub fn solve_harmonic(sys: &SecondOrder, s: C64, f: &[C64]) -> Vec<C64> {
    let rhs = Mat::<C64>::from_fn(sys.n(), 1, |i, _| f[i]);
    let x = solve_complex(&dynamic_stiffness(sys, s), &rhs);
    (0..sys.n()).map(|i| x[(i, 0)]).collect()
}

/// Receptances from one eigen-decomposition (modal superposition of the state-space modes): with
/// A = V·Λ·V⁻¹ the state matrix and B = [0; M⁻¹/w0] its force input, H(s) = V_q·(sI − Λ)⁻¹·V⁻¹·B, so each
/// frequency costs 2n terms per receptance instead of an n×n solve. Exact for viscous and gyroscopic
/// damping; hysteretic damping (K_h) has no frequency-independent state matrix and is not offered here.
pub struct ModalReceptance {
    poles: Vec<C64>,
    /// V_q: the displacement rows of the right eigenvectors (n × 2n).
    right: Mat<C64>,
    /// V⁻¹·B restricted to the excitation coordinates (2n × inputs).
    left: Mat<C64>,
}

impl ModalReceptance {
    /// The decomposition of `sys` for excitations at `inputs`, or `None` when it does not apply (hysteretic
    /// damping) or the eigenvectors are too close to dependent (a defective eigenvalue such as a rigid-body
    /// double zero) for the expansion to be accurate.
    pub fn new(sys: &SecondOrder, inputs: &[usize]) -> Result<Option<ModalReceptance>> {
        if sys.kh.is_some() {
            return Ok(None);
        }
        let n = sys.n();
        let StateMatrix::Real(a) = state_matrix(sys)? else { return Ok(None) };
        let eig = a.eigen().map_err(not_converged)?;
        let (lam, u) = (eig.S(), eig.U());
        let poles: Vec<C64> = (0..2 * n).map(|j| lam[j]).collect();
        let v = Mat::<C64>::from_fn(2 * n, 2 * n, |i, j| u[(i, j)]);
        let lu = sys.m.partial_piv_lu();
        let w0 = {
            let minv_k = lu.solve(&sys.k);
            (0..n).map(|i| minv_k[(i, i)].abs()).fold(0.0f64, f64::max).sqrt().max(1.0)
        };
        let minv = lu.solve(Mat::<f64>::identity(n, n));
        let b = Mat::<C64>::from_fn(2 * n, inputs.len(), |i, j| {
            if i < n {
                C64::new(0.0, 0.0)
            } else {
                C64::new(minv[(i - n, inputs[j])] / w0, 0.0)
            }
        });
        let left = solve_complex(&v, &b);
        if !(0..2 * n).all(|i| (0..inputs.len()).all(|j| left[(i, j)].re.is_finite() && left[(i, j)].im.is_finite())) {
            return Ok(None);
        }
        let right = Mat::<C64>::from_fn(n, 2 * n, |i, j| v[(i, j)]);
        Ok(Some(ModalReceptance { poles, right, left }))
    }

    /// The receptance columns at ω (rad/s), as [`receptance`] returns them.
    pub fn at(&self, omega: f64) -> Vec<Vec<C64>> {
        let s = C64::new(0.0, omega);
        let (n, m) = (self.right.nrows(), self.left.ncols());
        let weights: Vec<C64> = self.poles.iter().map(|p| (s - p).inv()).collect();
        (0..m)
            .map(|j| {
                let col: Vec<C64> = (0..self.poles.len()).map(|r| weights[r] * self.left[(r, j)]).collect();
                (0..n)
                    .map(|i| {
                        col.iter().enumerate().fold(C64::new(0.0, 0.0), |acc, (r, c)| acc + self.right[(i, r)] * c)
                    })
                    .collect()
            })
            .collect()
    }

    /// The receptances H[out, inputs[col]] for the `pairs` (out, col) at every ω of `omegas` (rad/s), one
    /// curve per pair: each pair's 2n residues are formed once, so each frequency costs 2n reciprocals and
    /// 2n multiply–adds per pair, whatever the size of the model.
    pub fn curves(&self, omegas: &[f64], pairs: &[(usize, usize)]) -> Vec<Vec<C64>> {
        let np = self.poles.len();
        let residues: Vec<C64> =
            pairs.iter().flat_map(|&(o, c)| (0..np).map(move |r| self.right[(o, r)] * self.left[(r, c)])).collect();
        let mut out: Vec<Vec<C64>> = pairs.iter().map(|_| Vec::with_capacity(omegas.len())).collect();
        let mut weights = vec![C64::new(0.0, 0.0); np];
        for &w in omegas {
            let s = C64::new(0.0, w);
            for (x, p) in weights.iter_mut().zip(&self.poles) {
                *x = (s - p).inv();
            }
            for (curve, res) in out.iter_mut().zip(residues.chunks_exact(np.max(1))) {
                curve.push(res.iter().zip(&weights).fold(C64::new(0.0, 0.0), |acc, (r, x)| acc + r * x));
            }
        }
        out
    }

    /// Checks the expansion against the direct solve at `omegas` (e.g. near every lightly damped pole):
    /// the largest error relative to the largest receptance at each frequency.
    pub fn check(&self, sys: &SecondOrder, inputs: &[usize], omegas: &[f64]) -> Result<f64> {
        let mut worst = 0.0f64;
        for &w in omegas {
            let direct = receptance(sys, w, inputs)?;
            let modal = self.at(w);
            let scale = direct.iter().flatten().fold(0.0f64, |a, c| a.max(c.norm())).max(f64::MIN_POSITIVE);
            for (a, b) in direct.iter().flatten().zip(modal.iter().flatten()) {
                worst = worst.max((a - b).norm() / scale);
            }
        }
        Ok(worst)
    }

    /// The poles of the decomposition (rad/s).
    pub fn poles(&self) -> &[C64] {
        &self.poles
    }

    /// The residues of the receptances of `rows` to input `j` (its index in `inputs`): H_ij(s) =
    /// Σ_r R[i][r] / (s − λ_r) with λ_r = [`ModalReceptance::poles`].
    pub fn residues(&self, j: usize, rows: &[usize]) -> Vec<Vec<C64>> {
        rows.iter().map(|&i| (0..self.poles.len()).map(|r| self.right[(i, r)] * self.left[(r, j)]).collect()).collect()
    }
}

/// Receptance columns at circular frequency ω (rad/s): solves (K − ω²M + iωC + iK_h) x = e_j for every
/// excitation coordinate j in `inputs`; returns one response vector per input.
pub fn receptance(sys: &SecondOrder, omega: f64, inputs: &[usize]) -> Result<Vec<Vec<C64>>> {
    let n = sys.n();
    let d = dynamic_stiffness(sys, C64::new(0.0, omega));
    let lu = d.partial_piv_lu();
    let rhs = Mat::<C64>::from_fn(n, inputs.len(), |i, j| C64::new(f64::from(i == inputs[j]), 0.0));
    let x = lu.solve(&rhs);
    let cols: Vec<Vec<C64>> = (0..inputs.len()).map(|j| (0..n).map(|i| x[(i, j)]).collect()).collect();
    // |x|·|D| far beyond any physical quality factor means D is singular up to rounding.
    let dmax = (0..n).flat_map(|i| (0..n).map(move |j| (i, j))).fold(0.0f64, |a, (i, j)| a.max(d[(i, j)].norm()));
    let xmax = cols.iter().flatten().fold(0.0f64, |a, c| a.max(c.norm()));
    if cols.iter().flatten().any(|c| !(c.re.is_finite() && c.im.is_finite())) || xmax * dmax > 1e12 {
        return Err(Error::singular(
            "dynamic stiffness",
            format!(
                "the dynamic stiffness is singular at {:.6} Hz (an undamped resonance or a rigid-body mode at 0 Hz)",
                omega / std::f64::consts::TAU
            ),
        ));
    }
    Ok(cols)
}
