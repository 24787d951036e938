//! Run-up signal processing: tacho pulses to shaft angle and speed, computed order tracking by angular
//! resampling (each channel interpolated, band-limited, at equal angle steps), order spectra of blocks of
//! whole revolutions, and short-time spectra for a speed–frequency map.

use super::C64;
use realfft::RealFftPlanner;

/// The times of the rising edges of a tacho signal through `level` (linearly interpolated between the
/// samples), s.
pub fn rising_edges(x: &[f64], fs: f64, level: f64) -> Vec<f64> {
    let mut out = Vec::new();
    for k in 1..x.len() {
        let (a, b) = (x[k - 1], x[k]);
        if a < level && b >= level {
            let frac = if b != a { (level - a) / (b - a) } else { 0.0 };
            out.push((k as f64 - 1.0 + frac) / fs);
        }
    }
    out
}

/// Pulse times of a virtual `ppr`-pulse tacho from a speed channel (rpm, sampled at fs): the angle is the
/// speed's running integral (trapezoids), and a pulse falls wherever it passes a whole 1/ppr revolution
/// (interpolated linearly within the sample). A speed that falls below zero turns the angle back; only
/// forward passes count.
pub fn pulses_from_speed(rpm: &[f64], fs: f64, ppr: usize) -> Vec<f64> {
    let mut out = Vec::new();
    let mut a = 0.0f64;
    let mut next = 1.0f64;
    for k in 1..rpm.len() {
        let step = 0.5 * (rpm[k - 1] + rpm[k]) / 60.0 / fs * ppr as f64;
        if !step.is_finite() {
            continue;
        }
        let b = a + step;
        while step > 0.0 && b >= next {
            out.push((k as f64 - 1.0 + (next - a) / step) / fs);
            next += 1.0;
        }
        a = b;
    }
    out
}

/// The shaft angle (revolutions) through the pulse times: pulse k at k/ppr revolutions, a cubic Hermite
/// curve between pulses with slopes from the neighbouring intervals (exact for a constant acceleration).
pub struct Angle {
    t: Vec<f64>,
    slope: Vec<f64>,
    ppr: f64,
}

impl Angle {
    /// From at least three pulse times.
    pub fn new(pulses: &[f64], ppr: usize) -> Option<Angle> {
        let n = pulses.len();
        if n < 3 || pulses.windows(2).any(|w| w[1] <= w[0] || w[1].is_nan()) {
            return None;
        }
        let step = 1.0 / ppr as f64;
        // Three-point slope (revolutions per second) of the parabola through each pulse and its neighbours.
        let slope: Vec<f64> = (0..n)
            .map(|k| {
                let (a, b, c) = match k {
                    0 => (0, 1, 2),
                    k if k == n - 1 => (n - 3, n - 2, n - 1),
                    k => (k - 1, k, k + 1),
                };
                let (ta, tb, tc) = (pulses[a], pulses[b], pulses[c]);
                let t = pulses[k];
                // d/dt of the Lagrange parabola through (ta, 0), (tb, step), (tc, 2·step) (the first term is 0).
                let lb = (2.0 * t - ta - tc) / ((tb - ta) * (tb - tc));
                let lc = (2.0 * t - ta - tb) / ((tc - ta) * (tc - tb));
                step * (lb + 2.0 * lc)
            })
            .collect();
        Some(Angle { t: pulses.to_vec(), slope, ppr: ppr as f64 })
    }
    /// The first and last pulse times, s.
    pub fn span(&self) -> (f64, f64) {
        (self.t[0], self.t[self.t.len() - 1])
    }
    /// Revolutions since the first pulse at time t (inside the span).
    pub fn at(&self, t: f64) -> f64 {
        let k = match self.t.binary_search_by(|x| x.total_cmp(&t)) {
            Ok(k) => k.min(self.t.len() - 2),
            Err(k) => k.clamp(1, self.t.len() - 1) - 1,
        };
        let (t0, t1) = (self.t[k], self.t[k + 1]);
        let h = t1 - t0;
        let s = (t - t0) / h;
        let (y0, y1) = (k as f64 / self.ppr, (k + 1) as f64 / self.ppr);
        let (m0, m1) = (self.slope[k] * h, self.slope[k + 1] * h);
        let (s2, s3) = (s * s, s * s * s);
        (2.0 * s3 - 3.0 * s2 + 1.0) * y0 + (s3 - 2.0 * s2 + s) * m0 + (-2.0 * s3 + 3.0 * s2) * y1 + (s3 - s2) * m1
    }
    /// Speed at time t, rpm.
    pub fn rpm(&self, t: f64) -> f64 {
        let d = 1e-4 * (self.t[1] - self.t[0]);
        (self.at(t + d) - self.at(t - d)) / (2.0 * d) * 60.0
    }
    /// The time at which the angle is `rev` revolutions (inside the span), by bisection then Newton.
    pub fn time_of(&self, rev: f64) -> f64 {
        let k = ((rev * self.ppr).floor() as usize).min(self.t.len() - 2);
        let (mut a, mut b) = (self.t[k], self.t[k + 1]);
        for _ in 0..60 {
            let m = 0.5 * (a + b);
            if self.at(m) < rev {
                a = m;
            } else {
                b = m;
            }
            if b - a < 1e-12 * self.t[self.t.len() - 1].abs().max(1.0) {
                break;
            }
        }
        0.5 * (a + b)
    }
}

/// The signal at time t by Lanczos (a = 8) interpolation of its samples at rate fs (band-limited; zero
/// outside the record).
pub fn lanczos(x: &[f64], fs: f64, t: f64) -> f64 {
    const A: i64 = 8;
    let u = t * fs;
    let k0 = u.floor() as i64;
    let mut s = 0.0;
    for k in (k0 - A + 1)..=(k0 + A) {
        if k < 0 || k as usize >= x.len() {
            continue;
        }
        let d = u - k as f64;
        let w = if d.abs() < 1e-12 {
            1.0
        } else {
            let p = std::f64::consts::PI * d;
            A as f64 * p.sin() * (p / A as f64).sin() / (p * p)
        };
        s += x[k as usize] * w;
    }
    s
}

/// Amplitude spectra of Hann-windowed frames of `len` samples hopping by `hop` (the amplitude of a
/// sinusoid at its bin: 2|X|/Σw), bins 0..`bins`; with each frame's first sample.
fn hann_frames(x: &[f64], len: usize, hop: usize, bins: usize) -> Vec<(usize, Vec<f64>)> {
    if x.len() < len || len < 4 || hop == 0 {
        return Vec::new();
    }
    let w: Vec<f64> = (0..len).map(|i| 0.5 - 0.5 * (std::f64::consts::TAU * i as f64 / len as f64).cos()).collect();
    let sw: f64 = w.iter().sum();
    let mut planner = RealFftPlanner::<f64>::new();
    let fft = planner.plan_fft_forward(len);
    let mut buf = fft.make_input_vec();
    let mut spec = fft.make_output_vec();
    let bins = bins.min(spec.len());
    let mut out = Vec::new();
    let mut start = 0;
    while start + len <= x.len() {
        for (b, (v, wi)) in buf.iter_mut().zip(x[start..start + len].iter().zip(&w)) {
            *b = v * wi;
        }
        if fft.process(&mut buf, &mut spec).is_err() {
            break;
        }
        out.push((start, spec[..bins].iter().map(|z: &C64| 2.0 * z.norm() / sw).collect()));
        start += hop;
    }
    out
}

/// Order spectra of blocks of `revs` revolutions of an angle-resampled signal (`per_rev` samples a
/// revolution), Hann-windowed, hopping by a quarter block, up to order `max_order` (bins 1/revs apart):
/// the amplitude (peak) of each order, with the block's centre revolution.
pub fn order_spectra(y: &[f64], per_rev: usize, revs: usize, max_order: f64) -> Vec<(f64, Vec<f64>)> {
    let len = per_rev * revs;
    let bins = (max_order * revs as f64).ceil() as usize + 1;
    hann_frames(y, len, (len / 4).max(1), bins)
        .into_iter()
        .map(|(start, spec)| ((start + len / 2) as f64 / per_rev as f64, spec))
        .collect()
}

/// The amplitudes of `orders` in the blocks of [`order_spectra`] (orders are read at their bins, multiples
/// of 1/revs).
pub fn order_amplitudes(y: &[f64], per_rev: usize, revs: usize, orders: &[f64]) -> Vec<(f64, Vec<f64>)> {
    let top = orders.iter().copied().fold(0.0, f64::max);
    pick_orders(&order_spectra(y, per_rev, revs, top), revs, orders)
}

/// Each block's amplitudes at `orders` from its order spectrum.
pub fn pick_orders(spectra: &[(f64, Vec<f64>)], revs: usize, orders: &[f64]) -> Vec<(f64, Vec<f64>)> {
    let bins: Vec<usize> = orders.iter().map(|o| (o * revs as f64).round() as usize).collect();
    spectra.iter().map(|(c, spec)| (*c, bins.iter().map(|&b| spec.get(b).copied().unwrap_or(0.0)).collect())).collect()
}

/// Short-time amplitude spectra of `x` (rate fs): Hann windows of `len` samples hopping by `hop`, the
/// amplitude of a sinusoid at each bin up to `fmax`. Returns the window centres (s), the bin frequencies
/// and the spectra [frame][bin].
pub fn stft(x: &[f64], fs: f64, len: usize, hop: usize, fmax: f64) -> (Vec<f64>, Vec<f64>, Vec<Vec<f64>>) {
    let nb = ((fmax / fs * len as f64).floor() as usize).min(len / 2) + 1;
    let frames = hann_frames(x, len, hop, nb);
    let freqs: Vec<f64> = (0..nb).map(|k| k as f64 * fs / len as f64).collect();
    let times = frames.iter().map(|(s, _)| (*s as f64 + len as f64 / 2.0) / fs).collect();
    (times, freqs, frames.into_iter().map(|f| f.1).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A shaft accelerating uniformly from 300 to 700 rpm with a 60-pulse pickup (a sine through 2.5 V): the
    /// angle between the pulses to 1e-6 revolutions, and order 185 of a signal locked to the angle tracked at its amplitude
    /// (0.1 %) through angular resampling, although its frequency sweeps from 925 to 2158 Hz.
    #[test]
    fn a_uniform_ramp_is_tracked_exactly() {
        let (fs, dur) = (16384.0, 4.0);
        let rev = |t: f64| (300.0 * t + 0.5 * 400.0 * t * t / dur) / 60.0;
        let n = (fs * dur) as usize;
        let tacho: Vec<f64> =
            (0..n).map(|k| 2.5 + 2.5 * (std::f64::consts::TAU * 60.0 * rev(k as f64 / fs)).sin()).collect();
        let pulses = rising_edges(&tacho, fs, 2.5);
        let a = Angle::new(&pulses, 60).unwrap();
        let t0 = pulses[0];
        for k in 0..200 {
            let t = t0 + 0.01 * k as f64;
            let want = rev(t) - rev(t0);
            assert!((a.at(t) - want).abs() < 1e-6, "{t}: {} against {want}", a.at(t));
        }
        assert!((a.rpm(2.0) - 500.0).abs() < 0.5, "{}", a.rpm(2.0));
        let x: Vec<f64> = (0..n).map(|k| 3.0 * (std::f64::consts::TAU * 185.0 * rev(k as f64 / fs)).sin()).collect();
        let per_rev = 1024;
        let (_, t1) = a.span();
        let revs = a.at(t1).floor() as usize;
        let y: Vec<f64> = (0..revs * per_rev).map(|j| lanczos(&x, fs, a.time_of(j as f64 / per_rev as f64))).collect();
        let amps = order_amplitudes(&y, per_rev, 4, &[185.0, 100.0]);
        assert!(!amps.is_empty());
        for (_, v) in &amps {
            assert!((v[0] - 3.0).abs() < 3e-3, "{}", v[0]);
            assert!(v[1] < 1e-3, "{}", v[1]);
        }
    }
}
