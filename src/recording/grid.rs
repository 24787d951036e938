//! Resampling a recording onto the uniform grid of its rate: linear interpolation (as MATLAB's interp1 in
//! the thesis) where the rate rises, band-limited reconstruction where it falls (no aliasing), and the
//! work this costs, for the budget.

/// The number of samples of [`resample`] onto `fs` over the span `t0..=t1`, if it is at most `max`.
pub fn resampled_len(t0: f64, t1: f64, fs: f64, max: usize) -> Option<usize> {
    let n = ((t1 - t0) * fs).floor() + 1.0;
    (n.is_finite() && n >= 1.0 && n <= max as f64).then_some(n as usize)
}

/// Linear interpolation of (t, x) onto t0 + k/fs for k = 0.. while ≤ t_end (MATLAB's interp1). The
/// caller bounds the length with [`resampled_len`].
pub fn resample(t: &[f64], x: &[f64], fs: f64) -> Vec<f64> {
    let (t0, t1) = (t[0], t[t.len() - 1]);
    let n = resampled_len(t0, t1, fs, usize::MAX).unwrap_or(0);
    let mut out = Vec::with_capacity(n);
    let mut j = 0;
    for k in 0..n {
        let tk = t0 + k as f64 / fs;
        while j + 2 < t.len() && t[j + 1] < tk {
            j += 1;
        }
        let (ta, tb) = (t[j], t[(j + 1).min(t.len() - 1)]);
        let w = if tb > ta { ((tk - ta) / (tb - ta)).clamp(0.0, 1.0) } else { 0.0 };
        out.push(x[j] + w * (x[(j + 1).min(x.len() - 1)] - x[j]));
    }
    out
}

/// Below this fraction of the raw rate a new rate is reached by band-limited resampling; at or above it,
/// by linear interpolation (what folds then lies within the top 2 % below the new Nyquist frequency). The
/// margin keeps the choice away from the few ppm by which a logger's achieved rate differs from its
/// nominal one, so the same file at 999.997 or 1000.003 Hz, resampled to 1000 Hz, takes the same path.
pub const BAND_LIMIT_BELOW: f64 = 0.98;

/// Whether resampling from `raw_rate` to `fs` takes the band-limited path ([`BAND_LIMIT_BELOW`]).
pub fn band_limited(fs: f64, raw_rate: f64) -> bool {
    fs < BAND_LIMIT_BELOW * raw_rate
}

/// Resamples (t, x) onto t0 + k/fs: linear interpolation where the new rate is at least
/// [`BAND_LIMIT_BELOW`] of the raw one (MATLAB's interp1, as in the thesis); below it, band-limited
/// ([`resample_band_limited`]), since linear interpolation would fold everything above the new Nyquist
/// frequency into the band.
pub fn resample_to(t: &[f64], x: &[f64], fs: f64, raw_rate: f64) -> (Vec<f64>, Option<String>) {
    if band_limited(fs, raw_rate) {
        resample_band_limited_noted(t, x, fs)
    } else {
        (resample(t, x, fs), None)
    }
}

/// Whether time stamps are regular: each within 1e-9 of a step of its place on the grid of their mean rate.
pub(super) fn regular(t: &[f64]) -> bool {
    let n = t.len();
    if n < 3 {
        return true;
    }
    let step = (t[n - 1] - t[0]) / (n - 1) as f64;
    t.iter().enumerate().all(|(k, v)| (v - (t[0] + k as f64 * step)).abs() <= 1e-9 * step)
}

/// Band-limited resampling of (t, x), time stamps increasing and possibly irregular, onto t0 + k/fs
/// ([`crate::numerics::resample`]): irregular stamps are first reconstructed onto the grid of their mean
/// rate (band-limited least squares; a cubic spline where that does not converge), then a Kaiser-windowed
/// sinc low-pass (passband to 0.4·fs, −100 dB from fs/2) takes them to the new rate. A constant stays exact
/// to the ends, and nothing above the new Nyquist frequency folds into the band by more than −100 dB.
pub fn resample_band_limited(t: &[f64], x: &[f64], fs: f64) -> Vec<f64> {
    resample_band_limited_noted(t, x, fs).0
}

/// [`resample_band_limited`], and the note for irregular stamps the reconstruction could not take
/// (a cubic spline stood in: [`spline_note`]).
pub(super) fn resample_band_limited_noted(t: &[f64], x: &[f64], fs: f64) -> (Vec<f64>, Option<String>) {
    use crate::numerics::resample as rs;
    let n = t.len();
    if n < 2 {
        return (x.to_vec(), None);
    }
    let rate = (n - 1) as f64 / (t[n - 1] - t[0]);
    let low_pass = rs::LowPass::new(fs);
    if regular(t) {
        return (low_pass.apply(x, rate), None);
    }
    match rs::reconstruct(t, x, rate, rs::RECON_MAX_ITER) {
        Some(u) => (low_pass.apply(&u, rate), None),
        None => (low_pass.apply(&rs::spline_to_grid(t, x, rate), rate), spline_note(t, fs)),
    }
}

/// The work of resampling `channels` channels of `n` samples at `raw_rate` to `fs`, floating-point
/// operations (what the budget is checked against before it is done).
pub fn resampling_flops(n: usize, channels: usize, fs: f64, raw_rate: f64) -> f64 {
    use crate::numerics::resample as rs;
    let per = if band_limited(fs, raw_rate) {
        rs::LowPass::flops(fs, n, raw_rate) + rs::reconstruct_flops(n, rs::RECON_MAX_ITER)
    } else {
        10.0 * (n as f64 + (n as f64 / raw_rate * fs))
    };
    per * channels as f64
}

/// The note for irregular stamps the reconstruction could not take onto a regular grid, so a cubic spline
/// stood in: its bound 5/384·(2π·f·h)⁴ at the top of the band (0.4·fs) for the longest step h.
pub(super) fn spline_note(t: &[f64], fs: f64) -> Option<String> {
    let h = t.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
    let top = crate::numerics::resample::PASSBAND * fs;
    let e = crate::numerics::resample::spline_error(top, h);
    Some(format!(
        "the time stamps are too unevenly spread (steps up to {} s) for a band-limited reconstruction; they were interpolated by a cubic spline before the rate was reduced, whose error at the top of the band ({} Hz) may reach {:.3} % of a tone there (less below it, as the fourth power of the frequency), and content far above the band may fold in",
        crate::num::short(h),
        crate::num::short(top),
        100.0 * e.min(1.0)
    ))
}

/// Every channel resampled ([`resample_to`]); a rate reduction that removes more than 1 % of a channel's
/// power (content above the new Nyquist frequency, which linear interpolation would have folded into the
/// band) is noted.
pub(super) fn resample_all(
    t: &[f64],
    cols: &[Vec<f64>],
    fs: f64,
    raw_rate: f64,
    names: &[String],
    notes: &mut Vec<String>,
) -> Vec<Vec<f64>> {
    let power = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>() / x.len().max(1) as f64;
    cols.iter()
        .zip(names)
        .map(|(c, name)| {
            let (y, note) = resample_to(t, c, fs, raw_rate);
            if let Some(note) = note.filter(|n| !notes.contains(n)) {
                notes.push(note);
            }
            if band_limited(fs, raw_rate) {
                let (p0, p1) = (power(c), power(&y));
                if p0 > 0.0 && p1 < 0.99 * p0 {
                    notes.push(format!(
                        "channel `{name}`: {:.1} % of its power lies above {} Hz, the Nyquist frequency of the new rate {} Hz, and is removed by the anti-aliasing filter (not folded into the band)",
                        100.0 * (1.0 - p1 / p0),
                        crate::num::short(fs / 2.0),
                        crate::num::short(fs)
                    ));
                }
            }
            y
        })
        .collect()
}
