//! FRF estimation from force (reference) and response records (Bendat & Piersol, ch. 6–7; Ewins 3.11): the
//! averaged auto and cross spectra of windowed records, the H1 (Gff⁻¹·Gfy, noise on the response), H2
//! (Gyy/Gyf, noise on the force) and Hv (total least squares: the eigenvector of the smallest eigenvalue of
//! the spectral matrix of references and response) estimators, ordinary and multiple coherence and the
//! random error of |H1| implied by the coherence; impact-test records found by a trigger on the force, with
//! double hits and overloaded (clipped) channels detected.
//!
//! Spectra follow `scipy.signal.csd`: G_ab = mean over records of conj(Z_a)·Z_b, one-sided, density-scaled
//! by the response window (so with equal windows every value is scipy's; the estimators are ratios and do not
//! depend on the scaling).

use super::{Mat, C64};
use realfft::RealFftPlanner;

/// The averaged spectra of records of references and responses, bin by bin.
#[derive(Debug, Clone)]
pub struct Spectra {
    /// Bin frequencies, Hz (0 to fs/2 in steps of fs/n).
    pub f: Vec<f64>,
    /// Records averaged.
    pub records: usize,
    /// References.
    pub ni: usize,
    /// Responses.
    pub no: usize,
    /// Gff per bin, ni × ni row-major (G_ab = E[conj(F_a)·F_b]).
    gff: Vec<Vec<C64>>,
    /// Gfy per bin, ni × no row-major (E[conj(F_a)·Y_o]).
    gfy: Vec<Vec<C64>>,
    /// Gyy per bin, no (real).
    gyy: Vec<Vec<f64>>,
}

/// The three estimators.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Estimator {
    /// Gff⁻¹·Gfy: unbiased by noise on the response.
    H1,
    /// Gyy/Gyf: unbiased by noise on the force (one reference only).
    H2,
    /// Total least squares between H1 and H2.
    Hv,
}

impl Spectra {
    /// Averages the spectra of the records of `n` samples starting at `starts` (each inside every channel),
    /// the reference channels multiplied by `w_ref` and the responses by `w_resp` (both of length `n`).
    pub fn of_records(
        refs: &[&[f64]],
        resps: &[&[f64]],
        starts: &[usize],
        n: usize,
        w_ref: &[f64],
        w_resp: &[f64],
        fs: f64,
    ) -> Spectra {
        let (ni, no) = (refs.len(), resps.len());
        let nb = n / 2 + 1;
        let mut planner = RealFftPlanner::<f64>::new();
        let fft = planner.plan_fft_forward(n);
        let mut buf = fft.make_input_vec();
        let mut out = fft.make_output_vec();
        let mut gff = vec![vec![C64::new(0.0, 0.0); ni * ni]; nb];
        let mut gfy = vec![vec![C64::new(0.0, 0.0); ni * no]; nb];
        let mut gyy = vec![vec![0.0; no]; nb];
        let mut zf: Vec<Vec<C64>> = vec![Vec::new(); ni];
        let spectrum = |x: &[f64], w: &[f64], buf: &mut Vec<f64>, out: &mut Vec<C64>| {
            for i in 0..n {
                buf[i] = x[i] * w[i];
            }
            fft.process(buf, out).expect("buffer sizes from the plan");
            out.clone()
        };
        for &s in starts {
            for (a, r) in refs.iter().enumerate() {
                zf[a] = spectrum(&r[s..s + n], w_ref, &mut buf, &mut out);
            }
            for (o, y) in resps.iter().enumerate() {
                let zy = spectrum(&y[s..s + n], w_resp, &mut buf, &mut out);
                for k in 0..nb {
                    gyy[k][o] += zy[k].norm_sqr();
                    for a in 0..ni {
                        gfy[k][a * no + o] += zf[a][k].conj() * zy[k];
                    }
                }
            }
            for k in 0..nb {
                for a in 0..ni {
                    for b in 0..ni {
                        gff[k][a * ni + b] += zf[a][k].conj() * zf[b][k];
                    }
                }
            }
        }
        let scale = 1.0 / (fs * w_resp.iter().map(|v| v * v).sum::<f64>().max(f64::MIN_POSITIVE));
        let m = starts.len().max(1) as f64;
        for k in 0..nb {
            let one_sided = if k == 0 || (n.is_multiple_of(2) && k == nb - 1) { 1.0 } else { 2.0 };
            let c = scale * one_sided / m;
            gff[k].iter_mut().for_each(|v| *v *= c);
            gfy[k].iter_mut().for_each(|v| *v *= c);
            gyy[k].iter_mut().for_each(|v| *v *= c);
        }
        Spectra { f: (0..nb).map(|k| k as f64 * fs / n as f64).collect(), records: starts.len(), ni, no, gff, gfy, gyy }
    }

    /// The average over the records of both (same record length, rate and channels): each weighted by its
    /// number of records, as if all had been averaged at once.
    pub fn pooled_with(&self, other: &Spectra) -> Spectra {
        let (a, b) = (self.records as f64, other.records as f64);
        let (wa, wb) = (a / (a + b), b / (a + b));
        let mix = |x: &[Vec<C64>], y: &[Vec<C64>]| -> Vec<Vec<C64>> {
            x.iter().zip(y).map(|(p, q)| p.iter().zip(q).map(|(u, v)| u * wa + v * wb).collect()).collect()
        };
        Spectra {
            f: self.f.clone(),
            records: self.records + other.records,
            ni: self.ni,
            no: self.no,
            gff: mix(&self.gff, &other.gff),
            gfy: mix(&self.gfy, &other.gfy),
            gyy: self
                .gyy
                .iter()
                .zip(&other.gyy)
                .map(|(p, q)| p.iter().zip(q).map(|(u, v)| u * wa + v * wb).collect())
                .collect(),
        }
    }

    /// Auto spectrum of reference `a` at bin `k`.
    pub fn gff(&self, k: usize, a: usize) -> f64 {
        self.gff[k][a * self.ni + a].re
    }

    /// Auto spectrum of response `o` at bin `k`.
    pub fn gyy(&self, k: usize, o: usize) -> f64 {
        self.gyy[k][o]
    }

    /// Cross spectrum E[conj(F_a)·Y_o] at bin `k`.
    pub fn gfy(&self, k: usize, a: usize, o: usize) -> C64 {
        self.gfy[k][a * self.no + o]
    }

    /// The FRFs of response `o` to every reference at bin `k` by `est`; `None` where the estimate is
    /// undefined (no force in the bin, H2 with more than one reference, Hv without a unique smallest
    /// eigenvalue).
    pub fn frf(&self, k: usize, o: usize, est: Estimator) -> Option<Vec<C64>> {
        let ni = self.ni;
        let ok = |v: &[C64]| v.iter().all(|c| c.re.is_finite() && c.im.is_finite());
        let h = match est {
            Estimator::H1 => {
                if ni == 1 {
                    let g = self.gff(k, 0);
                    (g > 0.0).then(|| vec![self.gfy(k, 0, o) / g])?
                } else {
                    let a = Mat::<C64>::from_fn(ni, ni, |i, j| self.gff[k][i * ni + j]);
                    let b = Mat::<C64>::from_fn(ni, 1, |i, _| self.gfy(k, i, o));
                    let x = super::solve_complex(&a, &b);
                    (0..ni).map(|i| x[(i, 0)]).collect()
                }
            }
            Estimator::H2 => {
                let gyf = self.gfy(k, 0, o).conj();
                (ni == 1 && gyf.norm() > 0.0).then(|| vec![C64::new(self.gyy(k, o), 0.0) / gyf])?
            }
            Estimator::Hv => {
                if ni == 1 {
                    // The smallest eigenvector of [[Gff, Gfy], [Gyf, Gyy]] in closed form.
                    // Hv = (Gyy − Gff + √D) / (2·Gyf), D = (Gff − Gyy)² + 4|Gfy|², cancels catastrophically
                    // where Gff ≫ Gyy (a receptance in SI units, |H| ~ 1e-8); multiplied out by its conjugate
                    // it is 2·Gfy / (Gff − Gyy + √D), which subtracts nothing there. Each form is used where
                    // its sum has terms of one sign.
                    let (gf, gy, gfy) = (self.gff(k, 0), self.gyy(k, o), self.gfy(k, 0, o));
                    let root = (gf - gy).hypot(2.0 * gfy.norm());
                    if gfy.norm() == 0.0 {
                        return None;
                    }
                    if gf >= gy {
                        vec![2.0 * gfy / (gf - gy + root)]
                    } else {
                        vec![C64::new(gy - gf + root, 0.0) / (2.0 * gfy.conj())]
                    }
                } else {
                    let c = Mat::<C64>::from_fn(ni + 1, ni + 1, |i, j| match (i < ni, j < ni) {
                        (true, true) => self.gff[k][i * ni + j],
                        (true, false) => self.gfy(k, i, o),
                        (false, true) => self.gfy(k, j, o).conj(),
                        (false, false) => C64::new(self.gyy(k, o), 0.0),
                    });
                    let (vals, vecs) = super::hermitian_eigen(&c).ok()?;
                    if vals.len() > 1 && vals[1] - vals[0] <= 1e-12 * vals[vals.len() - 1].abs() {
                        return None;
                    }
                    let last = vecs[(ni, 0)];
                    if last.norm() == 0.0 {
                        return None;
                    }
                    (0..ni).map(|i| -vecs[(i, 0)] / last).collect()
                }
            }
        };
        ok(&h).then_some(h)
    }

    /// Ordinary coherence of reference `a` and response `o` at bin `k` (0 where either has no power).
    pub fn coherence(&self, k: usize, a: usize, o: usize) -> f64 {
        let d = self.gff(k, a) * self.gyy(k, o);
        if d > 0.0 {
            (self.gfy(k, a, o).norm_sqr() / d).clamp(0.0, 1.0)
        } else {
            0.0
        }
    }

    /// Multiple coherence of response `o` with all references at bin `k`: the share of its power that
    /// the references explain linearly (the ordinary coherence for one reference).
    pub fn multiple_coherence(&self, k: usize, o: usize) -> f64 {
        if self.ni == 1 {
            return self.coherence(k, 0, o);
        }
        let gy = self.gyy(k, o);
        match self.frf(k, o, Estimator::H1) {
            Some(h) if gy > 0.0 => {
                let explained: C64 = (0..self.ni).map(|a| self.gfy(k, a, o).conj() * h[a]).sum();
                (explained.re / gy).clamp(0.0, 1.0)
            }
            _ => 0.0,
        }
    }

    /// The normalised random error of |H1| at coherence γ² over `records` averages:
    /// √(1 − γ²) / (|γ|·√(2·records)) (Bendat & Piersol eq. 9.90); infinite at zero coherence.
    pub fn random_error(coherence: f64, records: usize) -> f64 {
        if coherence <= 0.0 {
            return f64::INFINITY;
        }
        (1.0 - coherence).max(0.0).sqrt() / (coherence.sqrt() * (2.0 * records.max(1) as f64).sqrt())
    }
}

/// The periodic Hann window of `n` samples (scipy's `get_window('hann', n)`).
pub fn hann(n: usize) -> Vec<f64> {
    (0..n).map(|i| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / n as f64).cos()).collect()
}

/// The start of every segment of `n` samples with `overlap` samples shared between neighbours (Welch),
/// inside a signal of `len` samples.
pub fn segments(len: usize, n: usize, overlap: usize) -> Vec<usize> {
    let step = n.saturating_sub(overlap).max(1);
    (0..).map(|k| k * step).take_while(|s| s + n <= len).collect()
}

/// An impact found by the trigger.
#[derive(Debug, Clone, PartialEq)]
pub struct Impact {
    /// The sample where |force| first reached the trigger level.
    pub trigger: usize,
    /// The first sample of its record (the trigger less the pre-trigger samples).
    pub start: usize,
    /// The largest |force| in the record.
    pub peak: f64,
    /// Samples from the trigger to a second impact within the record, if there is one.
    pub double_hit: Option<usize>,
}

/// The impacts of a force signal: a record of `n` samples (`pre` of them before the trigger) starts at every
/// sample where |force| reaches `level` after the previous record has ended and the force has fallen below
/// the level again; an impact whose record would not fit in the signal is left out. A second impact in a
/// record: after the force of the first pulse (from its peak on) has fallen below 5 % of the peak, |force|
/// rises again to `double_fraction` of the peak.
pub fn impacts(force: &[f64], level: f64, pre: usize, n: usize, double_fraction: f64) -> Vec<Impact> {
    let mut out = Vec::new();
    let mut k = 0;
    let mut armed = true;
    while k < force.len() {
        let a = force[k].abs();
        if !armed {
            armed = a < level;
            k += 1;
            continue;
        }
        if a < level {
            k += 1;
            continue;
        }
        if k < pre || k - pre + n > force.len() {
            // The record would not fit: re-arm after this pulse.
            armed = false;
            k += 1;
            continue;
        }
        let start = k - pre;
        let rec = &force[start..start + n];
        let peak = rec.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        let double_hit = double_hit(&force[k..start + n], double_fraction);
        out.push(Impact { trigger: k, start, peak, double_hit });
        k = start + n;
        armed = false;
    }
    out
}

/// A second impact in a force record: after the first pulse (from the largest |force| on) has fallen below
/// 5 % of its peak, |force| rises again to `fraction` of the peak; the samples from the first one at 5 % of
/// the peak to the second impact.
pub fn double_hit(rec: &[f64], fraction: f64) -> Option<usize> {
    let (pk_at, peak) =
        rec.iter().enumerate().fold((0, 0.0f64), |b, (i, v)| if v.abs() > b.1 { (i, v.abs()) } else { b });
    if peak == 0.0 {
        return None;
    }
    let first = rec.iter().position(|v| v.abs() >= 0.05 * peak).unwrap_or(0);
    let end = (pk_at..rec.len()).find(|&i| rec[i].abs() < 0.05 * peak)?;
    (end..rec.len()).find(|&i| rec[i].abs() >= fraction * peak).map(|i| i - first)
}

/// Whether a record is clipped: at least three consecutive samples at its largest |value| (the flat top
/// an overloaded input stage leaves).
pub fn clipped(x: &[f64]) -> bool {
    let top = x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    if top == 0.0 {
        return false;
    }
    let mut run = 0;
    for v in x {
        if v.abs() >= top * (1.0 - 1e-12) {
            run += 1;
            if run >= 3 {
                return true;
            }
        } else {
            run = 0;
        }
    }
    false
}

/// The force window of an impact record: 1 up to `keep` samples and 0 after (the hammer's noise after its
/// pulse removed).
pub fn force_window(n: usize, keep: usize) -> Vec<f64> {
    (0..n).map(|i| if i < keep { 1.0 } else { 0.0 }).collect()
}

/// The exponential window e^(−i/(τ·fs)) of `n` samples: applied to force and response alike it adds
/// exactly 1/τ to the decay rate of every pole, which [`exponential_correction`] takes away again.
pub fn exponential_window(n: usize, tau_s: f64, fs: f64) -> Vec<f64> {
    (0..n).map(|i| (-(i as f64) / (tau_s * fs)).exp()).collect()
}

/// The loss factor added to a mode at `f_hz` by an exponential window of time constant `tau_s`:
/// the window adds 1/τ to the decay rate σ = ζ·ω_n, so ζ grows by 1/(τ·ω_n) and η ≈ 2ζ by 2/(τ·ω_n).
pub fn exponential_correction(f_hz: f64, tau_s: f64) -> f64 {
    2.0 / (tau_s * std::f64::consts::TAU * f_hz)
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// Circular convolution of x with the FIR h over a record: X_k = H_k·F_k exactly per record.
    fn circ(x: &[f64], h: &[f64]) -> Vec<f64> {
        let n = x.len();
        (0..n).map(|i| (0..h.len()).map(|j| h[j] * x[(i + n - j) % n]).sum()).collect()
    }

    fn dft(h: &[f64], n: usize, k: usize) -> C64 {
        (0..h.len()).map(|j| C64::from_polar(h[j], -std::f64::consts::TAU * (j * k) as f64 / n as f64)).sum()
    }

    #[test]
    fn hv_of_a_receptance_in_si_units_is_exact() {
        // A noise-free record of a tiny receptance (|H| from 1e-12 to 1e3 m/N): Hv must equal H to 1e-9
        // (the textbook form (Gyy − Gff + √D)/(2·Gyf) loses every digit where |H| ≪ 1).
        let n = 64;
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let f: Vec<f64> = (0..4 * n).map(|_| rng.random::<f64>() - 0.5).collect();
        let ones = vec![1.0; n];
        for scale in [1e-12, 1e-8, 1e-3, 1.0, 1e3] {
            let h = [0.5 * scale, -0.3 * scale, 0.2 * scale, 0.1 * scale];
            let y: Vec<f64> = (0..4).flat_map(|r| circ(&f[r * n..(r + 1) * n], &h)).collect();
            let s = Spectra::of_records(&[&f], &[&y], &[0, n, 2 * n, 3 * n], n, &ones, &ones, 100.0);
            for k in 1..n / 2 {
                let want = dft(&h, n, k);
                let got = s.frf(k, 0, Estimator::Hv).unwrap()[0];
                assert!((got - want).norm() <= 1e-9 * want.norm(), "scale {scale}, bin {k}: {got} against {want}");
            }
        }
    }

    #[test]
    fn noise_free_records_give_the_system_exactly() {
        // Periodic records through an FIR: H1 = H2 = Hv = the FIR's DFT, coherence 1 (to rounding).
        let n = 64;
        let h = [0.5, -0.3, 0.2, 0.1];
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let (mut f, mut y) = (Vec::new(), Vec::new());
        for _ in 0..4 {
            let rec: Vec<f64> = (0..n).map(|_| rng.random::<f64>() - 0.5).collect();
            y.extend(circ(&rec, &h));
            f.extend(rec);
        }
        let ones = vec![1.0; n];
        let s = Spectra::of_records(&[&f], &[&y], &[0, n, 2 * n, 3 * n], n, &ones, &ones, 100.0);
        for k in 1..n / 2 {
            let want = dft(&h, n, k);
            for est in [Estimator::H1, Estimator::H2, Estimator::Hv] {
                let got = s.frf(k, 0, est).unwrap()[0];
                assert!((got - want).norm() < 1e-12 * want.norm().max(1.0), "{est:?} bin {k}: {got} vs {want}");
            }
            assert!((s.coherence(k, 0, 0) - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn two_references_are_separated() {
        // y = h1*f1 + h2*f2 from uncorrelated forces: H1 and Hv give both FRFs, multiple coherence 1,
        // ordinary coherence with one force alone below 1.
        let n = 32;
        let (h1, h2) = ([1.0, 0.4], [-0.2, 0.7, 0.1]);
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(5);
        let (mut f1, mut f2, mut y) = (Vec::new(), Vec::new(), Vec::new());
        let recs = 6;
        for _ in 0..recs {
            let a: Vec<f64> = (0..n).map(|_| rng.random::<f64>() - 0.5).collect();
            let b: Vec<f64> = (0..n).map(|_| rng.random::<f64>() - 0.5).collect();
            let ya = circ(&a, &h1);
            let yb = circ(&b, &h2);
            y.extend(ya.iter().zip(&yb).map(|(p, q)| p + q));
            f1.extend(a);
            f2.extend(b);
        }
        let ones = vec![1.0; n];
        let starts: Vec<usize> = (0..recs).map(|r| r * n).collect();
        let s = Spectra::of_records(&[&f1, &f2], &[&y], &starts, n, &ones, &ones, 1.0);
        for k in 1..n / 2 {
            for est in [Estimator::H1, Estimator::Hv] {
                let got = s.frf(k, 0, est).unwrap();
                assert!((got[0] - dft(&h1, n, k)).norm() < 1e-10, "{est:?} bin {k}");
                assert!((got[1] - dft(&h2, n, k)).norm() < 1e-10, "{est:?} bin {k}");
            }
            assert!(s.frf(k, 0, Estimator::H2).is_none());
            assert!((s.multiple_coherence(k, 0) - 1.0).abs() < 1e-9);
            assert!(s.coherence(k, 0, 0) < 0.999);
        }
    }

    #[test]
    fn noise_on_the_response_biases_h2_not_h1() {
        // Response noise: H1 stays unbiased, H2 overestimates |H|, Hv lies between; coherence < 1.
        let n = 128;
        let h = [1.0];
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(9);
        let recs = 400;
        let (mut f, mut y) = (Vec::new(), Vec::new());
        for _ in 0..recs {
            let a: Vec<f64> = (0..n).map(|_| rng.random::<f64>() - 0.5).collect();
            let clean = circ(&a, &h);
            y.extend(clean.iter().map(|v| v + 0.5 * (rng.random::<f64>() - 0.5)));
            f.extend(a);
        }
        let ones = vec![1.0; n];
        let starts: Vec<usize> = (0..recs).map(|r| r * n).collect();
        let s = Spectra::of_records(&[&f], &[&y], &starts, n, &ones, &ones, 1.0);
        let mean =
            |e: Estimator| (1..n / 2).map(|k| s.frf(k, 0, e).unwrap()[0].norm()).sum::<f64>() / (n / 2 - 1) as f64;
        let (a, b, c) = (mean(Estimator::H1), mean(Estimator::H2), mean(Estimator::Hv));
        assert!((a - 1.0).abs() < 0.02, "H1 {a}");
        assert!(b > 1.15, "H2 {b}");
        assert!(c > a && c < b, "Hv {c}");
        // The noise has 1/4 of the force's power: γ² = 1/1.25 = 0.8.
        let g = (1..n / 2).map(|k| s.coherence(k, 0, 0)).sum::<f64>() / (n / 2 - 1) as f64;
        assert!((g - 0.8).abs() < 0.02, "coherence {g}");
    }

    #[test]
    fn impacts_double_hits_and_clipping_are_found() {
        let mut f = vec![0.0; 3000];
        let pulse = |f: &mut Vec<f64>, at: usize, peak: f64| {
            for i in 0..5 {
                f[at + i] += peak * (std::f64::consts::PI * (i as f64 + 0.5) / 5.0).sin();
            }
        };
        pulse(&mut f, 100, 10.0);
        pulse(&mut f, 1100, 8.0);
        pulse(&mut f, 1120, 4.0);
        pulse(&mut f, 2900, 9.0); // too late for a full record
        let hits = impacts(&f, 1.0, 10, 500, 0.1);
        assert_eq!(hits.len(), 2, "{hits:?}");
        assert_eq!(hits[0].trigger, 100);
        assert_eq!(hits[0].start, 90);
        assert_eq!(hits[0].double_hit, None);
        assert_eq!(hits[1].double_hit, Some(20));
        let mut x: Vec<f64> = (0..100).map(|i| (i as f64 * 0.3).sin()).collect();
        assert!(!clipped(&x));
        x.iter_mut().for_each(|v| *v = v.clamp(-0.8, 0.8));
        assert!(clipped(&x));
    }

    #[test]
    fn the_exponential_window_adds_its_decay_rate() {
        // A decaying oscillation e^(−σt)·sin(ω_d t) times the window: one period later (an exact number of
        // samples) it has decayed by e^(−(σ + 1/τ)·T), so the window adds 1/τ to σ; at ω_n that is the loss
        // factor 2/(τ·ω_n) that `exponential_correction` takes out.
        let (fd, zeta, tau, fs) = (50.0, 0.01, 0.1, 5000.0);
        let wd = std::f64::consts::TAU * fd;
        let wn = wd / (1.0f64 - zeta * zeta).sqrt();
        let sigma = zeta * wn;
        let n = 1000;
        let w = exponential_window(n, tau, fs);
        let x: Vec<f64> =
            (0..n).map(|k| (-sigma * k as f64 / fs).exp() * (wd * k as f64 / fs + 0.3).sin() * w[k]).collect();
        let period = (fs / fd) as usize;
        let sigma_w = -(x[period + 25] / x[25]).ln() * fs / period as f64;
        assert!((sigma_w - sigma - 1.0 / tau).abs() < 1e-9, "{sigma_w}");
        let eta_added = 2.0 * (sigma_w - sigma) / wn;
        assert!((exponential_correction(wn / std::f64::consts::TAU, tau) - eta_added).abs() < 1e-9);
    }

    #[test]
    fn welch_segments_and_hann_match_scipy() {
        assert_eq!(segments(10, 4, 2), vec![0, 2, 4, 6]);
        assert_eq!(segments(3, 4, 2), Vec::<usize>::new());
        let w = hann(4);
        // scipy.signal.get_window('hann', 4) = [0, 0.5, 1, 0.5]
        for (a, b) in w.iter().zip([0.0, 0.5, 1.0, 0.5]) {
            assert!((a - b).abs() < 1e-15);
        }
    }
}
