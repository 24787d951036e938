//! Condition monitoring of gears: time-synchronous averaging (TSA) by angular resampling, the regular,
//! residual and difference signals, the condition indicators of the gear-diagnostics literature, the
//! spectral kurtosis (kurtogram) and envelope spectra.
//!
//! Definitions (N samples x_i of one averaged revolution, x̄ its mean, m_k = Σ(x_i − x̄)^k / N):
//! - RMS √(Σx²/N), peak max|x|, crest factor peak/RMS, kurtosis m_4/m_2² (3 for Gaussian noise);
//! - FM0 = (max x − min x) / Σ_h A(h·Z): the TSA's peak to peak over the summed amplitudes of the mesh
//!   harmonics (Stewart 1977; Lebold et al. 2000, eq. 10);
//! - the regular signal: the shaft orders 1…S, the mesh harmonics h·Z and their first-order sidebands
//!   h·Z ± 1; the difference signal d: the TSA less the regular signal (and its mean); the residual signal r:
//!   the TSA less the shaft orders and the mesh harmonics only (Lebold et al. 2000, §3);
//! - FM4 = kurtosis of d (Stewart 1977); M6A = m_6/m_2³ and M8A = m_8/m_2⁴ of d (Martin 1989; 15 and 105
//!   for Gaussian noise);
//! - NA4 = m_4(r) / σ̄_r⁴ and NB4 = m_4(e) / σ̄_e⁴ with e the envelope of the TSA band-passed about the
//!   mesh frequency, the variances σ̄² those of a healthy baseline (Zakrajsek, Townsend & Decker 1993, the
//!   NA4* normalisation of Decker 1994);
//! - ER = RMS(d) / RMS(regular) (Swansson 1980); SLF = (A(Z−1) + A(Z+1)) / σ_x, the first-order sidebands of
//!   the mesh frequency over the TSA's standard deviation (Lebold et al. 2000, eq. 18).
//!
//! The spectral kurtosis is Antoni's STFT estimator (Antoni 2006; Antoni & Randall 2006):
//! SK(f) = ⟨|X(t,f)|⁴⟩ / ⟨|X(t,f)|²⟩² − 2 over Hann frames of N_w samples hopping by N_w/4, on a dyadic
//! ladder of frame lengths; the kurtogram is SK over (N_w, f), and the band of its maximum, f ± f_s/N_w,
//! is where an envelope spectrum best shows repetitive impacts.

use super::tracking::{lanczos, Angle};
use super::C64;
use realfft::RealFftPlanner;

/// The central moments m_2, m_4, m_6, m_8 and the mean.
fn moments(x: &[f64]) -> (f64, [f64; 4]) {
    let n = x.len().max(1) as f64;
    let mean = x.iter().sum::<f64>() / n;
    let mut m = [0.0; 4];
    for v in x {
        let d2 = (v - mean) * (v - mean);
        m[0] += d2;
        m[1] += d2 * d2;
        m[2] += d2 * d2 * d2;
        m[3] += d2 * d2 * d2 * d2;
    }
    (mean, m.map(|s| s / n))
}

/// The normalised central moment m_k / m_2^(k/2) for k = 4, 6, 8; 0 for a constant.
fn normalised_moment(x: &[f64], k: usize) -> f64 {
    let (_, m) = moments(x);
    if m[0] > 0.0 {
        m[k / 2 - 1] / m[0].powi(k as i32 / 2)
    } else {
        0.0
    }
}

/// m_4 / m_2²: 3 for Gaussian noise, 1.5 for a sine, 1 for a square wave; 0 for a constant.
pub fn kurtosis(x: &[f64]) -> f64 {
    normalised_moment(x, 4)
}

/// m_6 / m_2³ (M6A of a difference signal): 15 for Gaussian noise.
pub fn sixth_moment(x: &[f64]) -> f64 {
    normalised_moment(x, 6)
}

/// m_8 / m_2⁴ (M8A of a difference signal): 105 for Gaussian noise.
pub fn eighth_moment(x: &[f64]) -> f64 {
    normalised_moment(x, 8)
}

/// The variance m_2.
pub fn variance(x: &[f64]) -> f64 {
    moments(x).1[0]
}

/// Root mean square.
pub fn rms(x: &[f64]) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / x.len().max(1) as f64).sqrt()
}

/// A time-synchronous average over whole revolutions of a member.
#[derive(Debug, Clone)]
pub struct Tsa {
    /// One revolution, `per_rev` samples at equal angles (the first at the angle origin).
    pub average: Vec<f64>,
    /// Revolutions averaged.
    pub revolutions: usize,
    /// The effective number of averages (Σw)²/Σw² (the revolutions where every weight is 1).
    pub effective_averages: f64,
    /// RMS of what is not synchronous in one revolution: √(Σw(x − x̄)² / Σw), over every sample.
    pub asynchronous_rms: f64,
}

/// The member's angle, in revolutions since the tacho's first pulse: `ratio` revolutions of the member per
/// revolution of the tacho's shaft.
pub struct MemberAngle<'a> {
    /// The tacho shaft's angle.
    pub tacho: &'a Angle,
    /// Member revolutions per tacho revolution.
    pub ratio: f64,
}

impl MemberAngle<'_> {
    /// The whole revolutions of the member inside the tacho's span.
    pub fn revolutions(&self) -> usize {
        let (t0, t1) = self.tacho.span();
        let span = (self.tacho.at(t1) - self.tacho.at(t0)) * self.ratio.abs();
        if span.is_finite() && span > 0.0 {
            span.floor() as usize
        } else {
            0
        }
    }
}

/// TSA of `x` (sampled at `fs`) over the member's whole revolutions `revs` (counted from the tacho's first
/// pulse; those past the tacho's span are left out):
/// the signal is interpolated (Lanczos, band-limited) at `per_rev` equal angles a revolution, and each
/// angle's samples are averaged with the weights `weight(tacho revolutions)` (a planet's window as it
/// passes the sensor; 1 for a plain average). `None` when fewer than two revolutions are available or
/// the weights vanish.
pub fn tsa(
    x: &[f64],
    fs: f64,
    angle: &MemberAngle,
    per_rev: usize,
    weight: &dyn Fn(f64) -> f64,
    revs: std::ops::Range<usize>,
) -> Option<Tsa> {
    let r0 = angle.tacho.at(angle.tacho.span().0);
    let revs = revs.start..revs.end.min(angle.revolutions());
    let first = revs.start;
    let revs = revs.len();
    if revs < 2 || per_rev < 4 || !(angle.ratio.is_finite() && angle.ratio != 0.0) {
        return None;
    }
    let mut sum = vec![0.0; per_rev];
    let mut sum_sq = vec![0.0; per_rev];
    let mut wsum = vec![0.0; per_rev];
    let mut w2sum = 0.0;
    let mut wtot = 0.0;
    let dt_end = (x.len() as f64 - 1.0) / fs;
    for m in 0..revs {
        for (j, ((s, q), ws)) in sum.iter_mut().zip(sum_sq.iter_mut()).zip(wsum.iter_mut()).enumerate() {
            let member = (first + m) as f64 + j as f64 / per_rev as f64;
            let tacho_rev = r0 + member / angle.ratio.abs();
            let t = angle.tacho.time_of(tacho_rev).min(dt_end);
            let w = weight(tacho_rev);
            if !(w.is_finite() && w > 0.0) {
                continue;
            }
            let v = lanczos(x, fs, t);
            *s += w * v;
            *q += w * v * v;
            *ws += w;
            w2sum += w * w;
            wtot += w;
        }
    }
    if wsum.iter().any(|&w| w <= 0.0) {
        return None;
    }
    let average: Vec<f64> = sum.iter().zip(&wsum).map(|(s, w)| s / w).collect();
    let spread: f64 = (0..per_rev).map(|j| (sum_sq[j] - wsum[j] * average[j] * average[j]).max(0.0)).sum();
    Some(Tsa {
        average,
        revolutions: revs,
        effective_averages: wtot * wtot / (w2sum * per_rev as f64).max(f64::MIN_POSITIVE),
        asynchronous_rms: (spread / wtot).sqrt(),
    })
}

/// The complex amplitudes of the orders 0…N/2 of one revolution of N samples: x = Σ_k |A_k|·cos(kθ + arg A_k)
/// (A_0 the mean).
pub fn orders(x: &[f64]) -> Vec<C64> {
    let n = x.len();
    if n < 2 {
        return x.iter().map(|v| C64::new(*v, 0.0)).collect();
    }
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(n);
    let mut buf = x.to_vec();
    let mut spec = fft.make_output_vec();
    if fft.process(&mut buf, &mut spec).is_err() {
        return vec![C64::new(0.0, 0.0); n / 2 + 1];
    }
    spec.iter()
        .enumerate()
        .map(|(k, z)| if k == 0 || (n.is_multiple_of(2) && k == n / 2) { z / n as f64 } else { z * (2.0 / n as f64) })
        .collect()
}

/// The revolution rebuilt from its order amplitudes with `keep(order)` true.
pub fn keep_orders(x: &[f64], keep: &dyn Fn(usize) -> bool) -> Vec<f64> {
    let n = x.len();
    let a = orders(x);
    let mut planner = RealFftPlanner::<f64>::new();
    let inv = planner.plan_fft_inverse(n.max(2));
    let mut spec: Vec<C64> = a
        .iter()
        .enumerate()
        .map(|(k, z)| {
            if !keep(k) {
                C64::new(0.0, 0.0)
            } else if k == 0 || (n.is_multiple_of(2) && k == n / 2) {
                z * n as f64
            } else {
                z * (n as f64 / 2.0)
            }
        })
        .collect();
    // A real signal's DC (and, for even N, Nyquist) bin has no imaginary part.
    if let Some(z) = spec.first_mut() {
        z.im = 0.0;
    }
    if n.is_multiple_of(2) {
        if let Some(z) = spec.last_mut() {
            z.im = 0.0;
        }
    }
    let mut out = inv.make_output_vec();
    if inv.process(&mut spec, &mut out).is_err() {
        return vec![0.0; n];
    }
    out.iter().map(|v| v / n as f64).collect()
}

/// Which orders of a member's revolution are regular meshing: `mesh` teeth (mesh cycles a revolution)
/// and shaft orders 1…`shaft`.
#[derive(Debug, Clone, Copy)]
pub struct Meshing {
    /// Mesh cycles per revolution of the averaged member (its tooth count, or the relative count).
    pub mesh: usize,
    /// Shaft orders counted as regular.
    pub shaft: usize,
}

impl Meshing {
    fn is_mesh(&self, k: usize) -> bool {
        k > 0 && self.mesh > 0 && k.is_multiple_of(self.mesh)
    }
    fn is_sideband(&self, k: usize) -> bool {
        self.mesh > 0 && k > 0 && (self.is_mesh(k + 1) || (k > 1 && self.is_mesh(k - 1)))
    }
    fn is_shaft(&self, k: usize) -> bool {
        (1..=self.shaft).contains(&k)
    }
}

/// The residual signal: the revolution less its mean, shaft orders and mesh harmonics.
pub fn residual(x: &[f64], g: Meshing) -> Vec<f64> {
    keep_orders(x, &|k| k > 0 && !g.is_mesh(k) && !g.is_shaft(k))
}

/// The difference signal: the residual less the mesh harmonics' first-order sidebands too.
pub fn difference(x: &[f64], g: Meshing) -> Vec<f64> {
    keep_orders(x, &|k| k > 0 && !g.is_mesh(k) && !g.is_shaft(k) && !g.is_sideband(k))
}

/// The regular signal: shaft orders, mesh harmonics and their first-order sidebands.
pub fn regular(x: &[f64], g: Meshing) -> Vec<f64> {
    keep_orders(x, &|k| g.is_mesh(k) || g.is_shaft(k) || g.is_sideband(k))
}

/// The envelope |x + i·H[x]| of the part of `x` between bins `lo` and `hi` (inclusive) of its DFT.
pub fn band_envelope(x: &[f64], lo: usize, hi: usize) -> Vec<f64> {
    let n = x.len();
    if n < 4 {
        return vec![0.0; n];
    }
    let mut planner = RealFftPlanner::<f64>::new();
    let fwd = planner.plan_fft_forward(n);
    let inv = planner.plan_fft_inverse(n);
    let mut buf = x.to_vec();
    let mut spec = fwd.make_output_vec();
    if fwd.process(&mut buf, &mut spec).is_err() {
        return vec![0.0; n];
    }
    let last = spec.len() - 1;
    let inside = |k: usize| k >= lo.max(1) && k <= hi && !(n.is_multiple_of(2) && k == last);
    let mut real: Vec<C64> =
        spec.iter().enumerate().map(|(k, z)| if inside(k) { *z } else { C64::new(0.0, 0.0) }).collect();
    // The Hilbert transform: −i·sign(f) on every bin (DC and Nyquist are outside the band).
    let mut quad: Vec<C64> = real.iter().map(|z| C64::new(z.im, -z.re)).collect();
    let mut a = inv.make_output_vec();
    let mut b = inv.make_output_vec();
    if inv.process(&mut real, &mut a).is_err() || inv.process(&mut quad, &mut b).is_err() {
        return vec![0.0; n];
    }
    a.iter().zip(&b).map(|(p, q)| (p * p + q * q).sqrt() / n as f64).collect()
}

/// The statistics of a healthy baseline that NA4 and NB4 are normalised by.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Baseline {
    /// Mean variance of the baseline's residual signals.
    pub residual_variance: f64,
    /// Mean variance of the baseline's mesh-band envelopes.
    pub envelope_variance: f64,
}

/// The condition indicators of one averaged revolution (definitions in the module's text).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Indicators {
    /// RMS.
    pub rms: f64,
    /// Peak |x|.
    pub peak: f64,
    /// Peak over RMS.
    pub crest_factor: f64,
    /// Kurtosis of the TSA.
    pub kurtosis: f64,
    /// FM0.
    pub fm0: f64,
    /// FM4.
    pub fm4: f64,
    /// M6A.
    pub m6a: f64,
    /// M8A.
    pub m8a: f64,
    /// NA4 against the baseline.
    pub na4: f64,
    /// NB4 against the baseline.
    pub nb4: f64,
    /// Energy ratio.
    pub er: f64,
    /// Sideband level factor.
    pub slf: f64,
}

/// The mesh band of NB4: the first mesh harmonic ± half a mesh order (the neighbouring harmonics' midpoints).
fn mesh_band(g: Meshing) -> (usize, usize) {
    let half = (g.mesh / 2).max(1);
    (g.mesh.saturating_sub(half).max(1), g.mesh + half)
}

/// The variances a baseline revolution contributes: of its residual and of its mesh-band envelope.
pub fn baseline_of(x: &[f64], g: Meshing) -> Baseline {
    let (lo, hi) = mesh_band(g);
    Baseline { residual_variance: variance(&residual(x, g)), envelope_variance: variance(&band_envelope(x, lo, hi)) }
}

/// The indicators of `x` (one averaged revolution) for meshing `g`, NA4 and NB4 against `base`.
pub fn indicators(x: &[f64], g: Meshing, base: Baseline) -> Indicators {
    let r = rms(x);
    let peak = x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    let (lo, hi) = x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    let amps = orders(x);
    let mesh_sum: f64 = amps.iter().enumerate().filter(|(k, _)| g.is_mesh(*k)).map(|(_, a)| a.norm()).sum();
    let d = difference(x, g);
    let reg = regular(x, g);
    let res = residual(x, g);
    let (blo, bhi) = mesh_band(g);
    let env = band_envelope(x, blo, bhi);
    let ratio = |a: f64, b: f64| if b > 0.0 && a.is_finite() { a / b } else { 0.0 };
    let sd = variance(x).sqrt();
    let side = |k: Option<usize>| k.and_then(|k| amps.get(k)).map_or(0.0, |a| a.norm());
    Indicators {
        rms: r,
        peak,
        crest_factor: ratio(peak, r),
        kurtosis: kurtosis(x),
        fm0: ratio(hi - lo, mesh_sum),
        fm4: kurtosis(&d),
        m6a: sixth_moment(&d),
        m8a: eighth_moment(&d),
        na4: ratio(moments(&res).1[1], base.residual_variance * base.residual_variance),
        nb4: ratio(moments(&env).1[1], base.envelope_variance * base.envelope_variance),
        er: ratio(rms(&d), rms(&reg)),
        slf: ratio(side(g.mesh.checked_sub(1)) + side(Some(g.mesh + 1)), sd),
    }
}

/// A kurtogram: SK over frame lengths (rows) and frequency (columns of each row's own bins).
#[derive(Debug, Clone)]
pub struct Kurtogram {
    /// Frame lengths N_w, ascending.
    pub frames: Vec<usize>,
    /// sk[row][bin]: bins k·f_s/N_w for k = 0…N_w/2.
    pub sk: Vec<Vec<f64>>,
    /// The maximum: (row, bin).
    pub best: (usize, usize),
}

impl Kurtogram {
    /// The band of the maximum, Hz: its centre ± f_s/N_w (the Hann frame's main lobe to −6 dB), within 0…f_s/2.
    pub fn band(&self, fs: f64) -> (f64, f64) {
        let nw = self.frames[self.best.0] as f64;
        let f = self.best.1 as f64 * fs / nw;
        ((f - fs / nw).max(0.0), (f + fs / nw).min(fs / 2.0))
    }
}

/// The spectral kurtosis of `x` for Hann frames of `nw` samples hopping by nw/4; bins 0…nw/2 (DC and
/// Nyquist set to 0).
pub fn spectral_kurtosis(x: &[f64], nw: usize) -> Vec<f64> {
    let bins = nw / 2 + 1;
    let mut p2 = vec![0.0; bins];
    let mut p4 = vec![0.0; bins];
    if nw < 4 || x.len() < nw {
        return vec![0.0; bins];
    }
    let w: Vec<f64> = (0..nw).map(|i| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / nw as f64).cos()).collect();
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(nw);
    let mut buf = fft.make_input_vec();
    let mut spec = fft.make_output_vec();
    let hop = (nw / 4).max(1);
    let mut frames = 0usize;
    let mut start = 0;
    while start + nw <= x.len() {
        for (b, (v, wi)) in buf.iter_mut().zip(x[start..start + nw].iter().zip(&w)) {
            *b = v * wi;
        }
        if fft.process(&mut buf, &mut spec).is_err() {
            break;
        }
        for (k, z) in spec.iter().enumerate() {
            let e = z.norm_sqr();
            p2[k] += e;
            p4[k] += e * e;
        }
        frames += 1;
        start += hop;
    }
    let f = frames.max(1) as f64;
    (0..bins)
        .map(|k| {
            let (m2, m4) = (p2[k] / f, p4[k] / f);
            if k == 0 || k == bins - 1 || m2 <= 0.0 {
                0.0
            } else {
                m4 / (m2 * m2) - 2.0
            }
        })
        .collect()
}

/// The kurtogram of `x` over frame lengths 2^k for k in `levels`.
pub fn kurtogram(x: &[f64], levels: std::ops::RangeInclusive<u32>) -> Kurtogram {
    let frames: Vec<usize> = levels.map(|k| 1usize << k).filter(|&n| n >= 8 && 4 * n <= x.len()).collect();
    let sk: Vec<Vec<f64>> = frames.iter().map(|&n| spectral_kurtosis(x, n)).collect();
    let mut best = (0, 1);
    let mut top = f64::NEG_INFINITY;
    for (i, row) in sk.iter().enumerate() {
        for (k, v) in row.iter().enumerate() {
            if *v > top {
                top = *v;
                best = (i, k);
            }
        }
    }
    Kurtogram { frames, sk, best }
}

/// A kurtogram's rows on the finest row's frequencies (each row's nearest bin), for a colour map: the
/// frequencies (Hz) and values[row][column]; `None` without rows.
pub fn kurtogram_grid(frames: &[usize], sk: &[Vec<f64>], fs: f64) -> Option<(Vec<f64>, Vec<Vec<f64>>)> {
    let finest = *frames.last()?;
    let xs: Vec<f64> = (0..finest / 2 + 1).map(|c| c as f64 * fs / finest as f64).collect();
    let values = frames
        .iter()
        .zip(sk)
        .map(|(n, row)| {
            xs.iter().map(|f| row[((f * *n as f64 / fs).round() as usize).min(row.len().max(1) - 1)]).collect()
        })
        .collect();
    Some((xs, values))
}

/// The one-sided amplitude spectrum of the envelope of `x`'s band [lo, hi] Hz (the envelope's mean
/// removed, Hann window, amplitude-corrected): frequencies (Hz) and amplitudes up to `fmax`.
pub fn envelope_spectrum(x: &[f64], fs: f64, band: (f64, f64), fmax: f64) -> (Vec<f64>, Vec<f64>) {
    let n = x.len();
    if n < 8 {
        return (Vec::new(), Vec::new());
    }
    let df = fs / n as f64;
    let lo = (band.0 / df).floor() as usize;
    let hi = ((band.1 / df).ceil() as usize).min(n / 2);
    let env = band_envelope(x, lo, hi);
    let mean = env.iter().sum::<f64>() / n as f64;
    let w: Vec<f64> = (0..n).map(|i| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / n as f64).cos()).collect();
    let sw: f64 = w.iter().sum();
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(n);
    let mut buf: Vec<f64> = env.iter().zip(&w).map(|(e, wi)| (e - mean) * wi).collect();
    let mut spec = fft.make_output_vec();
    if fft.process(&mut buf, &mut spec).is_err() {
        return (Vec::new(), Vec::new());
    }
    let bins = ((fmax / df).floor() as usize + 1).min(spec.len());
    ((0..bins).map(|k| k as f64 * df).collect(), spec[..bins].iter().map(|z| 2.0 * z.norm() / sw).collect())
}

/// The mean and the sample standard deviation (n − 1) of `v`.
pub fn mean_sd(v: &[f64]) -> (f64, f64) {
    let mean = v.iter().sum::<f64>() / v.len().max(1) as f64;
    let sd = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len().max(2) - 1) as f64).sqrt();
    (mean, sd)
}

/// Each value standardised, (v − mean)/σ, and compressed by asinh (linear within ±1σ, logarithmic
/// beyond); 0 where σ is 0.
pub fn standardise_asinh(v: &[f64], mean: &[f64], sd: &[f64]) -> Vec<f64> {
    v.iter().zip(mean.iter().zip(sd)).map(|(x, (m, s))| if *s > 0.0 { ((x - m) / s).asinh() } else { 0.0 }).collect()
}

/// Principal components of the rows of `z` (observations × variables, centred here): the share of the
/// variance of each component (descending) and every row's scores on them.
pub fn principal_components(z: &[Vec<f64>]) -> crate::error::Result<(Vec<f64>, Vec<Vec<f64>>)> {
    let (n, m) = (z.len(), z.first().map_or(0, |r| r.len()));
    if n < 2 || m == 0 {
        return Ok((vec![0.0; m], vec![vec![0.0; m]; n]));
    }
    let mean: Vec<f64> = (0..m).map(|j| z.iter().map(|r| r[j]).sum::<f64>() / n as f64).collect();
    let cov = super::Mat::<C64>::from_fn(m, m, |a, b| {
        C64::new(z.iter().map(|r| (r[a] - mean[a]) * (r[b] - mean[b])).sum::<f64>() / (n - 1) as f64, 0.0)
    });
    let (values, vectors) = super::hermitian_eigen(&cov)?;
    let order: Vec<usize> = (0..m).rev().collect();
    let total: f64 = values.iter().map(|v| v.max(0.0)).sum::<f64>().max(f64::MIN_POSITIVE);
    let explained = order.iter().map(|&j| values[j].max(0.0) / total).collect();
    // Each eigenvector real, its largest component positive (the solver leaves a phase free).
    let real: Vec<Vec<f64>> = order
        .iter()
        .map(|&j| {
            let top = (0..m).max_by(|&a, &b| vectors[(a, j)].norm().total_cmp(&vectors[(b, j)].norm())).unwrap_or(0);
            let phase = vectors[(top, j)].conj() / vectors[(top, j)].norm().max(f64::MIN_POSITIVE);
            (0..m).map(|i| (vectors[(i, j)] * phase).re).collect()
        })
        .collect();
    let scores =
        z.iter().map(|r| real.iter().map(|v| (0..m).map(|i| (r[i] - mean[i]) * v[i]).sum()).collect()).collect();
    Ok((explained, scores))
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;
    use rand_distr::{Distribution, StandardNormal};

    fn noise(n: usize, seed: u64) -> Vec<f64> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        (0..n).map(|_| StandardNormal.sample(&mut rng)).collect()
    }

    /// Closed forms: Gaussian noise 3, 15, 105 (within the estimators' sampling error at 2·10⁶ samples);
    /// a sine 3/2 (exactly, over whole periods); a square wave 1.
    #[test]
    fn moments_have_their_closed_forms() {
        let g = noise(2_000_000, 5);
        assert!((kurtosis(&g) - 3.0).abs() < 0.02, "{}", kurtosis(&g));
        assert!((sixth_moment(&g) - 15.0).abs() < 0.4, "{}", sixth_moment(&g));
        assert!((eighth_moment(&g) - 105.0).abs() < 6.0, "{}", eighth_moment(&g));
        let n = 4096;
        let sine: Vec<f64> = (0..n).map(|i| (std::f64::consts::TAU * 8.0 * i as f64 / n as f64).sin()).collect();
        assert!((kurtosis(&sine) - 1.5).abs() < 1e-12);
        let square: Vec<f64> = (0..n).map(|i| if (i / 64) % 2 == 0 { 1.0 } else { -1.0 }).collect();
        assert!((kurtosis(&square) - 1.0).abs() < 1e-12);
        assert_eq!(kurtosis(&[2.0; 10]), 0.0);
    }

    /// Orders come back as amplitudes and phases; keeping every order rebuilds the revolution.
    #[test]
    fn orders_and_filtering_are_exact() {
        let n = 256;
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let th = std::f64::consts::TAU * i as f64 / n as f64;
                0.5 + 2.0 * (20.0 * th + 0.3).cos() + 0.7 * (21.0 * th).cos() + 0.1 * (7.0 * th).cos()
            })
            .collect();
        let a = orders(&x);
        assert!((a[0].re - 0.5).abs() < 1e-12);
        assert!((a[20].norm() - 2.0).abs() < 1e-12 && (a[20].arg() - 0.3).abs() < 1e-12);
        assert!((a[21].norm() - 0.7).abs() < 1e-12);
        let all = keep_orders(&x, &|_| true);
        assert!(all.iter().zip(&x).all(|(a, b)| (a - b).abs() < 1e-12));
        let g = Meshing { mesh: 20, shaft: 1 };
        // The difference keeps order 7 only; the residual keeps 7 and the sideband 21.
        let d = difference(&x, g);
        let r = residual(&x, g);
        for i in 0..n {
            let th = std::f64::consts::TAU * i as f64 / n as f64;
            assert!((d[i] - 0.1 * (7.0 * th).cos()).abs() < 1e-12);
            assert!((r[i] - 0.1 * (7.0 * th).cos() - 0.7 * (21.0 * th).cos()).abs() < 1e-12);
        }
        // ER and SLF of this signal, by hand.
        let ind = indicators(&x, g, baseline_of(&x, g));
        let reg_rms = ((2.0f64.powi(2) + 0.7f64.powi(2)) / 2.0).sqrt();
        assert!((ind.er - 0.1 / 2f64.sqrt() / reg_rms).abs() < 1e-12);
        let sd = ((4.0 + 0.49 + 0.01) / 2.0f64).sqrt();
        assert!((ind.slf - 0.7 / sd).abs() < 1e-12);
    }

    /// The envelope of an amplitude-modulated carrier is the modulation.
    #[test]
    fn the_envelope_of_am_is_its_modulation() {
        let n = 4096;
        let x: Vec<f64> = (0..n)
            .map(|i| {
                let t = i as f64 / n as f64;
                (1.0 + 0.5 * (std::f64::consts::TAU * 4.0 * t).cos()) * (std::f64::consts::TAU * 400.0 * t).cos()
            })
            .collect();
        let e = band_envelope(&x, 300, 500);
        for (i, v) in e.iter().enumerate() {
            let t = i as f64 / n as f64;
            assert!((v - (1.0 + 0.5 * (std::f64::consts::TAU * 4.0 * t).cos())).abs() < 1e-9);
        }
    }

    /// Impulses every 10 ms ringing at 3 kHz in white noise: the kurtogram's band holds 3 kHz and the
    /// envelope spectrum peaks at 100 Hz.
    #[test]
    fn the_kurtogram_finds_the_band_of_impacts() {
        let fs = 20_000.0;
        let n = 40_000;
        let mut x = noise(n, 9);
        for v in x.iter_mut() {
            *v *= 0.2;
        }
        for p in (0..n).step_by(200) {
            for k in 0..200.min(n - p) {
                let t = k as f64 / fs;
                x[p + k] += (-800.0 * t).exp() * (std::f64::consts::TAU * 3000.0 * t).sin();
            }
        }
        let kg = kurtogram(&x, 3..=9);
        let (lo, hi) = kg.band(fs);
        assert!(lo < 3000.0 && hi > 3000.0, "{lo}–{hi}");
        let (f, a) = envelope_spectrum(&x, fs, (lo, hi), 500.0);
        let top = (1..a.len()).max_by(|&i, &j| a[i].total_cmp(&a[j])).unwrap();
        assert!((f[top] - 100.0).abs() < 1.0, "{}", f[top]);
    }
}
