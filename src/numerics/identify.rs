//! Modal identification from FRFs: the polyreference least-squares complex-frequency method (pLSCF,
//! "PolyMAX"; Guillaume et al. 2003, Peeters et al. 2004) for the poles and participation vectors at a
//! range of model orders, and the least-squares frequency-domain fit (LSFD) of the residues with lower and
//! upper residuals. With one reference pLSCF is the common-denominator LSCF.
//!
//! The FRFs H(ω) (outputs × references) are written as a right matrix fraction H = B(ω)·A(ω)⁻¹ with real
//! matrix coefficients in the z-domain basis Ωʳ = exp(iωΔt·r), Δt = 1/(2 f_max) of the band. Per output o
//! the linearised error W_o·(Ω·β_o − (Ω⊗H_o)·α) gives the normal matrices R_o, S_o, T_o (block Toeplitz,
//! built from lag sums over the frequencies); eliminating the numerator coefficients leaves
//! M = Σ_o (T_o − S_oᵀ R_o⁻¹ S_o), solved for α with the highest coefficient fixed to the identity. The
//! poles are the eigenvalues of the block companion matrix, λ = ln(z)/Δt, and its eigenvectors' first block
//! the participation vectors.

use super::{Mat, C64};
use crate::error::{Error, Result};

/// One pole of a model order.
#[derive(Debug, Clone)]
pub struct Pole {
    /// λ = −ζω_n + iω_d, rad/s (positive imaginary part).
    pub lambda: C64,
    /// The participation vector (one entry per reference), unit norm.
    pub participation: Vec<C64>,
}

impl Pole {
    /// Natural frequency |λ|/2π, Hz.
    pub fn frequency_hz(&self) -> f64 {
        self.lambda.norm() / std::f64::consts::TAU
    }
    /// Damping ratio −Re λ/|λ|.
    pub fn damping_ratio(&self) -> f64 {
        -self.lambda.re / self.lambda.norm().max(f64::MIN_POSITIVE)
    }
}

/// FRFs over a band: `h[o][j][k]` is output o, reference j, frequency k.
pub struct Frfs<'a> {
    /// Frequencies, Hz (ascending).
    pub f: &'a [f64],
    /// The FRFs.
    pub h: &'a [Vec<Vec<C64>>],
    /// How the frequency lines of each output are weighted.
    pub weighting: Weighting,
}

/// The weight of each output's frequency lines in the least-squares fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Weighting {
    /// One weight per output, the inverse of its RMS over the band: every channel counts alike, and
    /// within a channel the large values (the resonances) dominate.
    Rms,
    /// The inverse of the output's magnitude at each line (summed over references): a relative error, so
    /// weak modes and anti-resonances count as much as strong resonances.
    Magnitude,
}

impl Frfs<'_> {
    fn outputs(&self) -> usize {
        self.h.len()
    }
    fn references(&self) -> usize {
        self.h.first().map_or(0, |o| o.len())
    }
    /// The weight of output o at line k.
    fn weights(&self) -> Vec<Vec<f64>> {
        let inv = |v: f64| if v > 0.0 && v.is_finite() { 1.0 / v } else { 0.0 };
        self.h
            .iter()
            .map(|o| {
                let nf = self.f.len();
                match self.weighting {
                    Weighting::Rms => {
                        let (s, n) = o.iter().flatten().fold((0.0, 0usize), |(s, n), z| (s + z.norm_sqr(), n + 1));
                        vec![inv((s / n.max(1) as f64).sqrt()); nf]
                    }
                    Weighting::Magnitude => (0..nf).map(|k| inv(o.iter().map(|h| h[k].norm()).sum::<f64>())).collect(),
                }
            })
            .collect()
    }
}

/// The poles of every model order 1..=`max_order` (orders of the matrix polynomial; each gives up to
/// order·references poles), physical ones only: positive frequency inside the band, stable, damping ratio
/// below 1. Returns, per order, its poles ascending in frequency.
#[allow(clippy::too_many_lines)] // 117 lines: to be split (issue #34, item 7)
pub fn plscf(d: &Frfs, max_order: usize) -> Result<Vec<Vec<Pole>>> {
    let (l, m, nf) = (d.outputs(), d.references(), d.f.len());
    let fmax = d.f.last().copied().unwrap_or(0.0);
    let fmin = d.f.first().copied().unwrap_or(0.0);
    if l == 0 || m == 0 || nf < 2 || fmax <= 0.0 {
        return Err(Error::InsufficientData("the identification needs FRFs with at least two frequencies".into()));
    }
    let dt = 0.5 / fmax;
    let p = max_order;
    let w = d.weights();
    // Lag sums for d = −p..=p at index d + p: r(d) = Σ e^{iθd}, s_oj(d) = Σ H_oj e^{iθd},
    // t_oij(d) = Σ conj(H_oi) H_oj e^{iθd}, θ = ωΔt.
    let lags = 2 * p + 1;
    let zero = C64::new(0.0, 0.0);
    let mut r = vec![vec![zero; lags]; l];
    let mut s = vec![vec![vec![zero; lags]; m]; l];
    let mut t = vec![vec![vec![vec![zero; lags]; m]; m]; l];
    let mut pw = vec![zero; lags];
    #[allow(clippy::needless_range_loop)] // k indexes the frequencies of every output and reference
    for k in 0..nf {
        let step = C64::from_polar(1.0, std::f64::consts::TAU * d.f[k] * dt);
        let mut e = C64::new(1.0, 0.0);
        for dd in 0..=p {
            pw[p + dd] = e;
            pw[p - dd] = e.conj();
            e *= step;
        }
        for o in 0..l {
            let w2 = w[o][k] * w[o][k];
            if w2 == 0.0 {
                continue;
            }
            for (x, z) in r[o].iter_mut().zip(&pw) {
                *x += z * w2;
            }
            for j in 0..m {
                let hj = d.h[o][j][k] * w2;
                for (x, z) in s[o][j].iter_mut().zip(&pw) {
                    *x += hj * z;
                }
                for i in 0..m {
                    let hh = d.h[o][i][k].conj() * hj;
                    for (x, z) in t[o][i][j].iter_mut().zip(&pw) {
                        *x += hh * z;
                    }
                }
            }
        }
    }
    // The real part of a lag sum at the lag b − a of a Toeplitz entry (a, b).
    let toe = |x: &[C64], a: usize, b: usize| x[p + b - a].re;
    let mut out = Vec::with_capacity(p);
    for order in 1..=p {
        let n = order + 1;
        let mut mm = Mat::<f64>::zeros(m * n, m * n);
        for o in 0..l {
            if r[o][p].re <= 0.0 {
                continue;
            }
            let r0 = Mat::<f64>::from_fn(n, n, |a, b| toe(&r[o], a, b));
            let lu = super::Lu::new(&r0);
            // S (n × m·n): column (b, j) = −Re Σ H_oj e^{iθ(b−a)}; T (m·n × m·n): (a,i),(b,j) = Re Σ conj(H_oi)H_oj e^{iθ(b−a)}.
            let so = Mat::<f64>::from_fn(n, m * n, |a, c| {
                let (b, j) = (c / m, c % m);
                -toe(&s[o][j], a, b)
            });
            let x = lu.solve(&so);
            let corr = so.transpose() * &x;
            for c1 in 0..m * n {
                let (a, i) = (c1 / m, c1 % m);
                for c2 in 0..m * n {
                    let (b, j) = (c2 / m, c2 % m);
                    let tv = toe(&t[o][i][j], a, b);
                    mm[(c1, c2)] += tv - corr[(c1, c2)];
                }
            }
        }
        // α_order = I: M₁₁·[α_0; …; α_{order−1}] = −M₁₂.
        let k = m * order;
        let m11 = Mat::<f64>::from_fn(k, k, |a, b| mm[(a, b)]);
        let m12 = Mat::<f64>::from_fn(k, m, |a, b| -mm[(a, k + b)]);
        let alpha = super::solve(&m11, &m12);
        if !(0..k).all(|a| (0..m).all(|b| alpha[(a, b)].is_finite())) {
            out.push(Vec::new());
            continue;
        }
        // Block companion: rows of blocks shift up; the last block row is −[α_0ᵀ … α_{order−1}ᵀ].
        let comp = Mat::<f64>::from_fn(k, k, |a, b| {
            if a < k - m {
                f64::from(b == a + m)
            } else {
                let (ra, rb) = (a - (k - m), b % m);
                -alpha[((b / m) * m + rb, ra)]
            }
        });
        let (zs, vecs) = super::real_eigen(&comp)?;
        let mut poles: Vec<Pole> = zs
            .iter()
            .enumerate()
            .filter_map(|(c, z)| {
                if z.norm() <= 0.0 || z.norm().is_nan() {
                    return None;
                }
                let lambda = z.ln() / dt;
                let pole = Pole { lambda, participation: Vec::new() };
                let f = pole.frequency_hz();
                let zeta = pole.damping_ratio();
                if !(lambda.im > 0.0 && lambda.re < 0.0 && zeta < 1.0 && f >= fmin && f <= fmax && f.is_finite()) {
                    return None;
                }
                let mut lv: Vec<C64> = (0..m).map(|i| vecs[(i, c)]).collect();
                let nrm = lv.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
                // Unit norm, the largest entry real and positive.
                let big = lv.iter().copied().fold(C64::new(0.0, 0.0), |a, x| if x.norm() > a.norm() { x } else { a });
                let ph = if big.norm() > 0.0 { big.conj() / big.norm() } else { C64::new(1.0, 0.0) };
                for x in lv.iter_mut() {
                    *x = *x * ph / nrm.max(f64::MIN_POSITIVE);
                }
                Some(Pole { lambda, participation: lv })
            })
            .collect();
        poles.sort_by(|a, b| a.frequency_hz().total_cmp(&b.frequency_hz()));
        out.push(poles);
    }
    Ok(out)
}

/// The LSFD fit of one FRF with the poles fixed: H(ω) ≈ Σ_r [R_r/(iω − λ_r) + R_r*/(iω − λ_r*)]
/// plus LR/(iω)² + UR, with complex residues R_r and real lower (LR) and upper (UR) residuals, in least squares
/// over the band. Returns (residues, LR, UR).
pub fn lsfd(f: &[f64], h: &[C64], poles: &[C64], residuals: bool) -> Result<(Vec<C64>, f64, f64)> {
    let np = poles.len();
    let extra = if residuals { 2 } else { 0 };
    let cols = 2 * np + extra;
    let nf = f.len();
    if nf * 2 < cols {
        return Err(Error::InsufficientData(format!(
            "the band holds {nf} frequencies, too few for {np} modes and the residuals"
        )));
    }
    // Real unknowns: Re R_r, Im R_r, then LR, UR; real rows: Re and Im of each frequency.
    let scale = h.iter().map(|z| z.norm()).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
    let mut a = Mat::<f64>::zeros(2 * nf, cols);
    let mut b = Mat::<f64>::zeros(2 * nf, 1);
    for k in 0..nf {
        let s = C64::new(0.0, std::f64::consts::TAU * f[k]);
        for (r, lam) in poles.iter().enumerate() {
            let g1 = (s - lam).inv();
            let g2 = (s - lam.conj()).inv();
            // R·g1 + conj(R)·g2 with R = x + iy: x·(g1 + g2) + y·i(g1 − g2).
            let cx = g1 + g2;
            let cy = C64::new(0.0, 1.0) * (g1 - g2);
            a[(2 * k, 2 * r)] = cx.re;
            a[(2 * k + 1, 2 * r)] = cx.im;
            a[(2 * k, 2 * r + 1)] = cy.re;
            a[(2 * k + 1, 2 * r + 1)] = cy.im;
        }
        if residuals {
            a[(2 * k, 2 * np)] = 1.0 / (s * s).re;
            a[(2 * k, 2 * np + 1)] = 1.0;
        }
        b[(2 * k, 0)] = h[k].re / scale;
        b[(2 * k + 1, 0)] = h[k].im / scale;
    }
    let norms: Vec<f64> = (0..cols)
        .map(|c| (0..2 * nf).map(|i| a[(i, c)] * a[(i, c)]).sum::<f64>().sqrt().max(f64::MIN_POSITIVE))
        .collect();
    let an = Mat::<f64>::from_fn(2 * nf, cols, |i, c| a[(i, c)] / norms[c]);
    let x = super::least_squares(&an, &b);
    let val = |c: usize| x[(c, 0)] / norms[c] * scale;
    let res: Vec<C64> = (0..np).map(|r| C64::new(val(2 * r), val(2 * r + 1))).collect();
    if !res.iter().all(|z| z.re.is_finite() && z.im.is_finite()) {
        return Err(Error::singular("residue fit", "the residue fit is singular (two selected poles coincide?)"));
    }
    let (lr, ur) = if residuals { (val(2 * np), val(2 * np + 1)) } else { (0.0, 0.0) };
    Ok((res, lr, ur))
}

/// The FRF synthesised from poles, residues and residuals at `f` (the model of [`lsfd`]).
pub fn synthesise(f: &[f64], poles: &[C64], residues: &[C64], lr: f64, ur: f64) -> Vec<C64> {
    f.iter()
        .map(|&fk| {
            let s = C64::new(0.0, std::f64::consts::TAU * fk);
            let mut h = C64::new(ur, 0.0) + if fk > 0.0 { C64::new(lr, 0.0) / (s * s) } else { C64::new(0.0, 0.0) };
            for (lam, r) in poles.iter().zip(residues) {
                h += r / (s - lam) + r.conj() / (s - lam.conj());
            }
            h
        })
        .collect()
}

/// Clusters of poles across model orders, the way automated modal analysis groups a stabilisation
/// diagram (after Reynders, Houbrechts & De Roeck 2012, with their rule that one cluster holds at most one
/// pole of each order, since two poles of one order are two modes). From the highest order down, each
/// order's candidate poles (`keep(order index, pole index)`) are paired one to one with the clusters so far
/// by the relative distance |λ − λ̄|/|λ̄| to a cluster's mean pole λ̄, nearest pairs first and only within
/// `tol`; a pole left over starts a cluster. Clusters of at least `min_size` poles are returned, each as its
/// (order index, pole index) members, ascending in frequency.
pub fn cluster_poles(
    orders: &[Vec<Pole>],
    keep: impl Fn(usize, usize) -> bool,
    tol: f64,
    min_size: usize,
) -> Vec<Vec<(usize, usize)>> {
    // (members, Σλ).
    let mut clusters: Vec<(Vec<(usize, usize)>, C64)> = Vec::new();
    for k in (0..orders.len()).rev() {
        let poles: Vec<usize> = (0..orders[k].len()).filter(|&i| keep(k, i)).collect();
        let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
        for &i in &poles {
            let lambda = orders[k][i].lambda;
            for (c, (members, sum)) in clusters.iter().enumerate() {
                let mean = sum / members.len() as f64;
                let d = (lambda - mean).norm() / mean.norm().max(f64::MIN_POSITIVE);
                if d <= tol {
                    pairs.push((d, i, c));
                }
            }
        }
        pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (mut pole_used, mut cluster_used) = (vec![false; orders[k].len()], vec![false; clusters.len()]);
        for (_, i, c) in pairs {
            if !pole_used[i] && !cluster_used[c] {
                pole_used[i] = true;
                cluster_used[c] = true;
                clusters[c].0.push((k, i));
                clusters[c].1 += orders[k][i].lambda;
            }
        }
        for &i in poles.iter().filter(|&&i| !pole_used[i]) {
            clusters.push((vec![(k, i)], orders[k][i].lambda));
        }
    }
    let mut out: Vec<(f64, Vec<(usize, usize)>)> = clusters
        .into_iter()
        .filter(|(m, _)| m.len() >= min_size)
        .map(|(m, sum)| ((sum / m.len() as f64).norm(), m))
        .collect();
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out.into_iter().map(|(_, m)| m).collect()
}

/// The member of a cluster that represents it: among the members of the highest `rank` (e.g. 2 for a
/// stable pole in the upper half of the cluster's orders, where the estimates have converged with the
/// order, 1 for one of the others there, 0 the rest), the pole nearest their median frequency (and, among equals, their median
/// damping ratio; relative distances): robust to the stray poles at the cluster's edges and to damping
/// estimates that jitter, or have not yet converged, at the lower orders.
pub fn representative(
    orders: &[Vec<Pole>],
    members: &[(usize, usize)],
    rank: impl Fn(usize, usize) -> u8,
) -> (usize, usize) {
    let top = members.iter().map(|&(k, i)| rank(k, i)).max().unwrap_or(0);
    let members: Vec<(usize, usize)> = members.iter().copied().filter(|&(k, i)| rank(k, i) == top).collect();
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        let n = v.len();
        if n % 2 == 1 {
            v[n / 2]
        } else {
            0.5 * (v[n / 2 - 1] + v[n / 2])
        }
    };
    let f = median(members.iter().map(|&(k, i)| orders[k][i].frequency_hz()).collect());
    let z = median(members.iter().map(|&(k, i)| orders[k][i].damping_ratio()).collect());
    let dist = |&(k, i): &(usize, usize)| {
        let p = &orders[k][i];
        ((p.frequency_hz() - f) / f.max(f64::MIN_POSITIVE)).powi(2)
            + ((p.damping_ratio() - z) / z.abs().max(1e-12) * 0.01).powi(2)
    };
    *members.iter().min_by(|a, b| dist(a).total_cmp(&dist(b))).expect("a cluster has members")
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Three modes, two of them 0.25 % apart (the test rig's 162.5/162.9 Hz pair), seen by three outputs
    /// and two references, without noise: at order 16 the poles come back to 1e-6 (the z-domain basis
    /// approximates the continuous-time FRF, so the error falls with the order: 1e-4 at order 6) and the
    /// residues of the close pair to 2e-4.
    #[test]
    fn plscf_and_lsfd_recover_close_modes_exactly() {
        let tau = std::f64::consts::TAU;
        let modes = [(120.0, 0.01), (162.5, 0.005), (162.9, 0.005)];
        let lam: Vec<C64> = modes
            .iter()
            .map(|&(f, z): &(f64, f64)| {
                let w = tau * f;
                C64::new(-z * w, w * (1.0 - z * z).sqrt())
            })
            .collect();
        let shape = [[1.0, 0.5, -0.3], [0.4, -1.0, 0.8], [0.7, 0.9, 1.0]];
        let f: Vec<f64> = (0..=1200).map(|i| 100.0 + 0.1 * i as f64).collect();
        // H_oj = Σ_r ψ_or ψ_jr /(iω − λ_r) + c.c. with unit modal scaling.
        let frf = |o: usize, j: usize| -> Vec<C64> {
            let res: Vec<C64> =
                (0..3).map(|r| C64::new(0.0, -1.0) * shape[o][r] * shape[j][r] / (2.0 * lam[r].im)).collect();
            synthesise(&f, &lam, &res, 0.0, 0.0)
        };
        let h: Vec<Vec<Vec<C64>>> = (0..3).map(|o| (0..2).map(|j| frf(o, j)).collect()).collect();
        let orders = plscf(&Frfs { f: &f, h: &h, weighting: Weighting::Rms }, 16).unwrap();
        let at = &orders[15];
        for l in &lam {
            let best = at.iter().map(|p| (p.lambda - l).norm() / l.norm()).fold(f64::INFINITY, f64::min);
            assert!(best < 1e-6, "pole {l} missed by {best}");
        }
        let picked: Vec<C64> = lam
            .iter()
            .map(|l| at.iter().min_by(|a, b| (a.lambda - l).norm().total_cmp(&(b.lambda - l).norm())).unwrap().lambda)
            .collect();
        let (res, lr, ur) = lsfd(&f, &h[1][0], &picked, true).unwrap();
        for r in 0..3 {
            let want = C64::new(0.0, -1.0) * shape[1][r] * shape[0][r] / (2.0 * lam[r].im);
            assert!((res[r] - want).norm() < 2e-4 * want.norm(), "residue {r}: {} against {want}", res[r]);
        }
        assert!(lr.abs() < 1e-3 && ur.abs() < 1e-9, "{lr} {ur}");
    }
}
