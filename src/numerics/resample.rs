//! Resampling onto a uniform grid, for recordings whose rate is reduced (`resample_hz`) or whose time
//! stamps are irregular (logger files):
//!
//! 1. Irregular stamps are first taken onto a regular grid at their mean rate by a nonuniform
//!    reconstruction ([`reconstruct`]): the regular samples of the signal band-limited to the grid's
//!    Nyquist frequency that passes through the irregular ones, in the least-squares sense over a
//!    windowed-sinc basis (conjugate gradients; stamps on the grid give the samples back). Where it does
//!    not converge (samples far too unevenly spread), a natural cubic spline ([`spline_to_grid`]) stands in,
//!    whose error on a tone of f Hz is at most 5/384·(2π·f·h)⁴ of it, h the longest step between stamps
//!    (de Boor, "A Practical Guide to Splines", ch. V), and the recording says so.
//! 2. The regular samples are low-passed and decimated by a Kaiser-windowed sinc ([`LowPass`]): passband to
//!    0.4 of the new rate (ripple below 1e-5), stopband from half the new rate at −100 dB, so nothing above
//!    the new Nyquist frequency folds into the band by more than −100 dB.
//!
//! Tabulated kernel, linear interpolation between 1024 points per output sample: the weights are exact to
//! about 1e-6, below the stopband. The work is counted before it is done ([`LowPass::flops`],
//! [`reconstruct_flops`]).

/// Stopband attenuation of the low-pass, dB.
pub const STOPBAND_DB: f64 = 100.0;
/// Passband edge, as a fraction of the new rate.
pub const PASSBAND: f64 = 0.4;
/// Table points per output sample period.
const TABLE_PER_SAMPLE: usize = 1024;

/// Natural cubic spline through (t, x) (t increasing, at least two points), evaluated at t[0] + k/rate for
/// k = 0.. while within t[last]. O(n) memory and time (the tridiagonal system of the second derivatives by
/// the Thomas algorithm, which is stable here: the matrix is strictly diagonally dominant).
pub fn spline_to_grid(t: &[f64], x: &[f64], rate: f64) -> Vec<f64> {
    let n = t.len();
    if n < 2 || x.len() != n {
        return x.to_vec();
    }
    // Second derivatives m with m[0] = m[n-1] = 0 (natural ends).
    let mut m = vec![0.0; n];
    if n > 2 {
        let h = |i: usize| t[i + 1] - t[i];
        let mut c = vec![0.0; n];
        let mut d = vec![0.0; n];
        for i in 1..n - 1 {
            let (a, b, cc) = (h(i - 1), 2.0 * (h(i - 1) + h(i)), h(i));
            let r = 6.0 * ((x[i + 1] - x[i]) / h(i) - (x[i] - x[i - 1]) / h(i - 1));
            let denom = b - a * c[i - 1];
            c[i] = cc / denom;
            d[i] = (r - a * d[i - 1]) / denom;
        }
        for i in (1..n - 1).rev() {
            m[i] = d[i] - c[i] * m[i + 1];
        }
    }
    let (t0, t1) = (t[0], t[n - 1]);
    let count = ((t1 - t0) * rate).floor() as usize + 1;
    let mut out = Vec::with_capacity(count);
    let mut j = 0usize;
    for k in 0..count {
        let tk = (t0 + k as f64 / rate).min(t1);
        while j + 2 < n && t[j + 1] < tk {
            j += 1;
        }
        let h = t[j + 1] - t[j];
        let (a, b) = ((t[j + 1] - tk) / h, (tk - t[j]) / h);
        out.push(a * x[j] + b * x[j + 1] + ((a * a * a - a) * m[j] + (b * b * b - b) * m[j + 1]) * h * h / 6.0);
    }
    out
}

/// Iterations [`reconstruct`] is given (±0.3-sample jitter converges in about 90).
pub const RECON_MAX_ITER: usize = 300;
/// Half-width of the reconstruction kernel, in samples of the regular grid.
const RECON_HALF: usize = 16;
/// Kaiser β of the reconstruction kernel.
const RECON_BETA: f64 = 8.0;

/// The reconstruction kernel: a Kaiser-windowed sinc of the grid's own Nyquist band, interpolating (1 at
/// 0, 0 at every other whole sample), `s` in samples.
fn recon_kernel(s: f64, i0b: f64) -> f64 {
    let u = s / RECON_HALF as f64;
    if u.abs() >= 1.0 {
        return 0.0;
    }
    let sinc = if s.abs() < 1e-12 { 1.0 } else { (std::f64::consts::PI * s).sin() / (std::f64::consts::PI * s) };
    sinc * bessel_i0(RECON_BETA * (1.0 - u * u).sqrt()) / i0b
}

/// The regular samples u at t[0] + k/rate (k = 0..=⌊(t_last − t0)·rate⌋) of the band-limited signal that
/// passes through the irregular samples (t, x): the least-squares solution of x_j = Σ_k u_k·φ(rate·(t_j −
/// t0) − k), φ the windowed sinc of [`recon_kernel`] (so stamps on the grid give u = x), by conjugate
/// gradients on the normal equations from u = x, to a residual of 1e-10 of |x| or `max_iter` iterations.
/// `None` when it does not converge to 1e-6 (samples too unevenly spread for the grid: the caller falls
/// back to [`spline_to_grid`]). Every product is O(n·33); the memory is six vectors of length n.
pub fn reconstruct(t: &[f64], x: &[f64], rate: f64, max_iter: usize) -> Option<Vec<f64>> {
    let n = t.len();
    if n < 2 {
        return Some(x.to_vec());
    }
    let t0 = t[0];
    let cols = ((t[n - 1] - t0) * rate).floor() as usize + 1;
    // The kernel tabulated (one side, TABLE_PER_SAMPLE points a sample) and its weights formed on the fly,
    // so the matrix is never held: the memory is a few vectors of the recording's length.
    let i0b = bessel_i0(RECON_BETA);
    let len = RECON_HALF * TABLE_PER_SAMPLE + 1;
    let table: Vec<f64> = (0..len).map(|k| recon_kernel(k as f64 / TABLE_PER_SAMPLE as f64, i0b)).collect();
    let phi = |d: f64| {
        let u = d.abs() * TABLE_PER_SAMPLE as f64;
        let k = u.floor() as usize;
        if k + 1 >= len {
            return 0.0;
        }
        table[k] + (u - k as f64) * (table[k + 1] - table[k])
    };
    let pos: Vec<f64> = t.iter().map(|tj| (tj - t0) * rate).collect();
    let span = |j: usize| {
        let c = pos[j].round() as i64;
        let lo = (c - RECON_HALF as i64).max(0) as usize;
        let hi = ((c + RECON_HALF as i64 + 1).max(0) as usize).min(cols);
        (lo, hi)
    };
    let apply = |u: &[f64], out: &mut [f64]| {
        for j in 0..n {
            let (lo, hi) = span(j);
            out[j] = (lo..hi).map(|k| phi(pos[j] - k as f64) * u[k]).sum();
        }
    };
    let apply_t = |r: &[f64], out: &mut [f64]| {
        out.iter_mut().for_each(|v| *v = 0.0);
        for j in 0..n {
            let (lo, hi) = span(j);
            for (k, o) in out.iter_mut().enumerate().take(hi).skip(lo) {
                *o += phi(pos[j] - k as f64) * r[j];
            }
        }
    };
    let dot = |p: &[f64], q: &[f64]| p.iter().zip(q).map(|(a, b)| a * b).sum::<f64>();
    let norm_x = dot(x, x).sqrt();
    if norm_x == 0.0 {
        return Some(vec![0.0; cols]);
    }
    // CGNR (CG on AᵀA u = Aᵀx).
    let mut u: Vec<f64> = (0..cols).map(|k| x[k.min(n - 1)]).collect();
    let mut au = vec![0.0; n];
    apply(&u, &mut au);
    let mut r: Vec<f64> = x.iter().zip(&au).map(|(a, b)| a - b).collect();
    let mut z = vec![0.0; cols];
    apply_t(&r, &mut z);
    let mut p = z.clone();
    let mut zz = dot(&z, &z);
    let mut ap = vec![0.0; n];
    for _ in 0..max_iter {
        if dot(&r, &r).sqrt() <= 1e-10 * norm_x {
            return Some(u);
        }
        crate::progress::check();
        apply(&p, &mut ap);
        let alpha = zz / dot(&ap, &ap);
        if !alpha.is_finite() {
            break;
        }
        u.iter_mut().zip(&p).for_each(|(u, p)| *u += alpha * p);
        r.iter_mut().zip(&ap).for_each(|(r, a)| *r -= alpha * a);
        apply_t(&r, &mut z);
        let zz_new = dot(&z, &z);
        let beta = zz_new / zz;
        zz = zz_new;
        p.iter_mut().zip(&z).for_each(|(p, z)| *p = z + beta * *p);
    }
    (dot(&r, &r).sqrt() <= 1e-6 * norm_x).then_some(u)
}

/// Floating-point operations of [`reconstruct`] on `n` samples at most `iter` iterations (two products a
/// iteration, each a table look-up, an interpolation and a multiply-add per weight).
pub fn reconstruct_flops(n: usize, iter: usize) -> f64 {
    n as f64 * (2 * RECON_HALF + 1) as f64 * 12.0 * (iter as f64 + 2.0)
}

/// The largest relative error [`spline_to_grid`] may make on a tone of `f` Hz between stamps at most `h` s
/// apart: 5/384·(2π·f·h)⁴.
pub fn spline_error(f: f64, h: f64) -> f64 {
    5.0 / 384.0 * (std::f64::consts::TAU * f * h).powi(4)
}

/// A Kaiser-windowed sinc low-pass for a rate reduction to `fs`: cutoff halfway between [`PASSBAND`]·fs and
/// fs/2, window β and half-length from Kaiser's formulas for [`STOPBAND_DB`] over that transition.
pub struct LowPass {
    fs: f64,
    /// Half-length of the kernel, s.
    half: f64,
    /// Kernel values at τ = k·half/(len − 1), k = 0..len (one side; the kernel is even).
    table: Vec<f64>,
}

impl LowPass {
    /// The kernel's half-length in output samples: Kaiser's length for a transition of
    /// (0.5 − PASSBAND)·fs, N = (A − 8)/(2.285·Δω) with Δω in rad per output sample.
    fn half_samples() -> f64 {
        let dw = std::f64::consts::TAU * (0.5 - PASSBAND);
        let taps = ((STOPBAND_DB - 8.0) / (2.285 * dw)).ceil() + 1.0;
        (taps / 2.0).ceil()
    }

    /// The low-pass for a new rate `fs`.
    pub fn new(fs: f64) -> LowPass {
        let beta = 0.1102 * (STOPBAND_DB - 8.7);
        let half_samples = Self::half_samples();
        let half = half_samples / fs;
        let fc = 0.5 * (PASSBAND + 0.5) * fs;
        let len = half_samples as usize * TABLE_PER_SAMPLE + 1;
        let i0b = bessel_i0(beta);
        let table = (0..len)
            .map(|k| {
                let tau = k as f64 * half / (len - 1) as f64;
                let u = tau / half;
                let arg = 2.0 * fc * tau;
                let sinc = if arg.abs() < 1e-12 {
                    1.0
                } else {
                    (std::f64::consts::PI * arg).sin() / (std::f64::consts::PI * arg)
                };
                2.0 * fc * sinc * bessel_i0(beta * (1.0 - u * u).max(0.0).sqrt()) / i0b
            })
            .collect();
        LowPass { fs, half, table }
    }

    /// The kernel at τ (s), by linear interpolation in the table; 0 outside the half-length.
    fn at(&self, tau: f64) -> f64 {
        let u = tau.abs() / self.half * (self.table.len() - 1) as f64;
        let k = u.floor() as usize;
        if k + 1 >= self.table.len() {
            return if k + 1 == self.table.len() { self.table[k] } else { 0.0 };
        }
        let w = u - k as f64;
        self.table[k] + w * (self.table[k + 1] - self.table[k])
    }

    /// Floating-point operations to reduce `n` regular samples at `rate` to `fs` (about eight per tap: the
    /// table look-up, the interpolation and the two sums), without building the kernel.
    pub fn flops(fs: f64, n: usize, rate: f64) -> f64 {
        let outputs = n as f64 / rate * fs + 1.0;
        outputs * (2.0 * Self::half_samples() / fs * rate + 1.0) * 8.0
    }

    /// `x`, regular samples at `rate` from t = 0, low-passed and sampled at k/fs for k = 0.. while within
    /// the samples: each output the kernel-weighted sum of the samples within its half-length, normalised
    /// by the sum of its weights (so a constant stays exact to the ends, where the kernel is cut).
    pub fn apply(&self, x: &[f64], rate: f64) -> Vec<f64> {
        let n = x.len();
        if n == 0 {
            return Vec::new();
        }
        let span = (n - 1) as f64 / rate;
        let count = (span * self.fs).floor() as usize + 1;
        let mut out = Vec::with_capacity(count);
        for k in 0..count {
            let tk = k as f64 / self.fs;
            let lo = ((tk - self.half) * rate).ceil().max(0.0) as usize;
            let hi = (((tk + self.half) * rate).floor() as usize).min(n - 1);
            let (mut num, mut den) = (0.0, 0.0);
            for (j, xj) in x.iter().enumerate().take(hi + 1).skip(lo) {
                let h = self.at(tk - j as f64 / rate);
                num += h * xj;
                den += h;
            }
            out.push(if den.abs() > 0.0 { num / den } else { x[lo.min(n - 1)] });
        }
        out
    }
}

/// The modified Bessel function I₀ by its power series (to 1e-16 relative for the β of a Kaiser window).
fn bessel_i0(x: f64) -> f64 {
    let (mut sum, mut term) = (1.0, 1.0);
    let q = x * x / 4.0;
    for k in 1..200 {
        term *= q / (k * k) as f64;
        sum += term;
        if term < 1e-17 * sum {
            break;
        }
    }
    sum
}

#[cfg(test)]
mod jitter_tests {
    use super::*;

    #[test]
    fn jittered_stamps_keep_in_band_tones_and_fold_nothing_in() {
        // Stamps at a mean 10 kHz with ±0.3-sample uniform jitter (as logger files have), reduced to 500 Hz
        // (band to 200 Hz): in-band tones within 0.1 %, tones above the new Nyquist frequency (up to 0.3 of
        // the raw rate) folded in below −100 dB, and the power of broadband content in the band kept to
        // 0.2 % (a cubic spline in place of the reconstruction gives 0.7–1.4 % more).
        let (raw, fs) = (10_000.0, 500.0);
        let mut seed = 7u64;
        let mut rnd = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let n = 100_000;
        let t: Vec<f64> = (0..n).map(|k| (k as f64 + 0.6 * (rnd() - 0.5)) / raw).collect();
        let lp = LowPass::new(fs);
        for f in [20.0, 180.0, 300.0, 700.0, 1500.0, 3000.0] {
            let x: Vec<f64> = t.iter().map(|t| (std::f64::consts::TAU * f * t).sin()).collect();
            let rate = (n - 1) as f64 / (t[n - 1] - t[0]);
            let y = lp.apply(&reconstruct(&t, &x, rate, 400).unwrap(), rate);
            let y = &y[100..y.len() - 100];
            let alias = super::tests::alias_of(f, fs);
            let a = super::tests::tone_of(y, fs, alias);
            if f < PASSBAND * fs {
                assert!((a - 1.0).abs() < 1e-3, "{f} Hz kept at {a}");
            } else {
                // Measured: −119, −127, −145 and −143 dB at 300, 700, 1500 and 3000 Hz (a cubic spline
                // in place of the reconstruction folds 3 kHz in at −75 dB: its error grows as f⁴).
                eprintln!("{f} Hz folds in at {:.1} dB", 20.0 * a.log10());
                assert!(a <= 1e-5, "{f} Hz folds in at {:.1} dB", 20.0 * a.log10());
            }
        }
        // Broadband content (60 tones of random frequency up to 0.45 of the raw rate, random phase): the
        // power that comes out in the band is the power of the tones in the band.
        // (None in the low-pass's transition band from 0.4·fs to 0.5·fs, where "in the band" is not defined.)
        let tones: Vec<(f64, f64)> = (0..60)
            .map(|_| {
                let f = rnd() * 0.45 * raw;
                (if (0.38 * fs..0.52 * fs).contains(&f) { f + 0.2 * fs } else { f }, rnd() * std::f64::consts::TAU)
            })
            .collect();
        let x: Vec<f64> =
            t.iter().map(|t| tones.iter().map(|(f, p)| (std::f64::consts::TAU * f * t + p).sin()).sum()).collect();
        let rate = (n - 1) as f64 / (t[n - 1] - t[0]);
        let y = lp.apply(&reconstruct(&t, &x, rate, 400).unwrap(), rate);
        let y = &y[100..y.len() - 100];
        let inside: Vec<f64> = tones.iter().filter(|(f, _)| *f < PASSBAND * fs).map(|t| t.0).collect();
        let power = y.iter().map(|v| v * v).sum::<f64>() / y.len() as f64;
        let want = inside.len() as f64 * 0.5;
        let spline = lp.apply(&spline_to_grid(&t, &x, rate), rate);
        let spline = &spline[100..spline.len() - 100];
        let spline_power = spline.iter().map(|v| v * v).sum::<f64>() / spline.len() as f64;
        eprintln!(
            "broadband: {} tones in the band, power {power:.5} (spline {spline_power:.5}), in the band {want}",
            inside.len()
        );
        assert!((power / want - 1.0).abs() < 2e-3, "in-band power {power} against {want}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Where a tone of `f` Hz lands after sampling at `fs` (folded into 0..fs/2).
    pub(super) fn alias_of(f: f64, fs: f64) -> f64 {
        let r = f % fs;
        if r > fs / 2.0 {
            fs - r
        } else {
            r
        }
    }

    pub(super) fn tone_of(x: &[f64], fs: f64, f: f64) -> f64 {
        tone(x, fs, f)
    }

    fn tone(x: &[f64], fs: f64, f: f64) -> f64 {
        // Amplitude of a tone by a Hann-windowed projection (the tone's frequency need not be on a bin).
        let n = x.len();
        let (mut c, mut s, mut w_sum) = (0.0, 0.0, 0.0);
        for (k, v) in x.iter().enumerate() {
            let w = 0.5 - 0.5 * (std::f64::consts::TAU * k as f64 / (n - 1) as f64).cos();
            let a = std::f64::consts::TAU * f * k as f64 / fs;
            c += w * v * a.cos();
            s += w * v * a.sin();
            w_sum += w;
        }
        2.0 * c.hypot(s) / w_sum
    }

    #[test]
    fn i0_matches_its_known_values() {
        // Abramowitz & Stegun table 9.8: I0(1) = 1.266065878, I0(5) = 27.23987182, I0(10) = 2815.716628.
        for (x, want) in [(1.0, 1.266_065_878), (5.0, 27.239_871_82), (10.0, 2_815.716_628)] {
            assert!((bessel_i0(x) / want - 1.0).abs() < 1e-9, "I0({x}) = {}", bessel_i0(x));
        }
    }

    #[test]
    fn the_spline_through_regular_samples_returns_them_and_fits_a_cubic() {
        let t: Vec<f64> = (0..50).map(|k| k as f64 * 0.01).collect();
        let x: Vec<f64> = t.iter().map(|t| (7.0 * t).sin()).collect();
        let y = spline_to_grid(&t, &x, 100.0);
        assert_eq!(y.len(), x.len());
        for (a, b) in x.iter().zip(&y) {
            assert!((a - b).abs() < 1e-12);
        }
        // A straight line is reproduced exactly between irregular stamps (natural ends: m = 0).
        let t = [0.0, 0.13, 0.2, 0.41, 0.5, 0.77, 1.0];
        let x: Vec<f64> = t.iter().map(|t| 3.0 * t - 1.0).collect();
        for (k, v) in spline_to_grid(&t, &x, 20.0).iter().enumerate() {
            assert!((v - (3.0 * k as f64 / 20.0 - 1.0)).abs() < 1e-12);
        }
    }

    #[test]
    fn the_low_pass_keeps_its_passband_and_stops_above_nyquist() {
        // 100 kHz down to 1 kHz: tones at 0.1 and 0.39 of the new rate kept within 1e-4, tones at 0.52,
        // 0.7, 3 and 20 times the new Nyquist frequency below −100 dB.
        let (rate, fs) = (100_000.0, 1000.0);
        let lp = LowPass::new(fs);
        let n = 400_000;
        for (f, want) in [(100.0, 1.0), (390.0, 1.0), (520.0, 0.0), (700.0, 0.0), (3000.0, 0.0), (20_000.0, 0.0)] {
            let x: Vec<f64> = (0..n).map(|k| (std::f64::consts::TAU * f * k as f64 / rate).sin()).collect();
            let y = lp.apply(&x, rate);
            let y = &y[100..y.len() - 100];
            let alias = alias_of(f, fs);
            let a = tone(y, fs, alias);
            if want > 0.0 {
                assert!((a - want).abs() < 1e-4, "{f} Hz kept at {a}");
            } else {
                assert!(a < 1e-5, "{f} Hz folds in at {:.1} dB", 20.0 * a.log10());
            }
        }
        // A constant is exact, to the ends.
        assert!(lp.apply(&vec![2.5; 10_000], rate).iter().all(|v| (v - 2.5).abs() < 1e-12));
    }
}
