//! Synthetic recordings: named sources (sinusoids with amplitude modulation, narrow-band noise around a
//! frequency, broadband noise) mixed into channels by a given matrix; seeded (ChaCha8) and so reproducible
//! on every machine. The test oracle of the PCA, and the data of specs that have no measurements.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// One source signal.
#[derive(Debug, Clone, PartialEq)]
pub enum Source {
    /// a·(1 + d·sin(2π f_am t))·sin(2π f t + φ).
    Sine {
        /// Frequency, Hz.
        frequency_hz: f64,
        /// Amplitude.
        amplitude: f64,
        /// Phase, rad.
        phase_rad: f64,
        /// Amplitude modulation (frequency, depth).
        am: Option<(f64, f64)>,
    },
    /// Gaussian noise through a two-pole resonator at `centre_hz` with −3 dB bandwidth `bandwidth_hz`,
    /// scaled to RMS `amplitude`.
    NarrowBand {
        /// Centre, Hz.
        centre_hz: f64,
        /// Bandwidth, Hz.
        bandwidth_hz: f64,
        /// RMS.
        amplitude: f64,
    },
    /// White Gaussian noise of RMS `amplitude`.
    Noise {
        /// RMS.
        amplitude: f64,
    },
}

/// Generates `n` samples at `fs` of each source, each from its own seeded stream.
pub fn sources(list: &[Source], fs: f64, n: usize, seed: u64) -> Vec<Vec<f64>> {
    list.iter()
        .enumerate()
        .map(|(k, s)| {
            let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_mul(1_000_003).wrapping_add(k as u64));
            let tau = std::f64::consts::TAU;
            match *s {
                Source::Sine { frequency_hz, amplitude, phase_rad, am } => (0..n)
                    .map(|i| {
                        let t = i as f64 / fs;
                        let m = am.map_or(1.0, |(f, d)| 1.0 + d * (tau * f * t).sin());
                        amplitude * m * (tau * frequency_hz * t + phase_rad).sin()
                    })
                    .collect(),
                Source::Noise { amplitude } => (0..n)
                    .map(|_| {
                        let x: f64 = StandardNormal.sample(&mut rng);
                        amplitude * x
                    })
                    .collect::<Vec<f64>>(),
                Source::NarrowBand { centre_hz, bandwidth_hz, amplitude } => {
                    // Two-pole resonator y[k] = x[k] + 2r·cos(θ)·y[k−1] − r²·y[k−2].
                    let r = (-std::f64::consts::PI * bandwidth_hz / fs).exp();
                    let th = tau * centre_hz / fs;
                    let (a1, a2) = (2.0 * r * th.cos(), -r * r);
                    let (mut y1, mut y2) = (0.0, 0.0);
                    // Let the filter settle for ~5 time constants before keeping samples.
                    let settle = ((5.0 * fs / (std::f64::consts::PI * bandwidth_hz)).ceil() as usize).min(1_000_000);
                    let mut out = Vec::with_capacity(n);
                    for i in 0..n + settle {
                        let x: f64 = StandardNormal.sample(&mut rng);
                        let y = x + a1 * y1 + a2 * y2;
                        y2 = y1;
                        y1 = y;
                        if i >= settle {
                            out.push(y);
                        }
                    }
                    let rms = (out.iter().map(|v| v * v).sum::<f64>() / n.max(1) as f64).sqrt().max(1e-300);
                    out.iter().map(|v| amplitude * v / rms).collect()
                }
            }
        })
        .collect()
}

/// Mixes sources into channels: channel_i = Σ_k mixing[i][k]·source_k.
pub fn mix(src: &[Vec<f64>], mixing: &[Vec<f64>]) -> Vec<Vec<f64>> {
    let n = src.first().map_or(0, |s| s.len());
    mixing.iter().map(|row| (0..n).map(|t| row.iter().zip(src).map(|(w, s)| w * s[t]).sum()).collect()).collect()
}
