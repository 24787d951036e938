//! Welch power and cross spectral densities, defined and scaled exactly as `scipy.signal.welch` / `csd`
//! (`window='hamming'` periodic, `noverlap = nperseg // 2`, `detrend='constant'`, `scaling='density'`,
//! one-sided), on realfft.

use super::C64;
use realfft::RealFftPlanner;

/// Welch options.
#[derive(Debug, Clone, Copy)]
pub struct Welch {
    /// Sample rate, Hz.
    pub fs: f64,
    /// Segment length.
    pub nperseg: usize,
    /// Overlap in samples.
    pub noverlap: usize,
    /// Symmetric window (MATLAB's `hamming`) instead of scipy's periodic one.
    pub symmetric: bool,
    /// Subtract each segment's mean.
    pub detrend: bool,
}

impl Welch {
    /// scipy's defaults for a frequency resolution `resolution_hz`: nperseg = fs/resolution, 50 % overlap.
    pub fn for_resolution(fs: f64, resolution_hz: f64) -> Welch {
        let nperseg = ((fs / resolution_hz).round() as usize).max(2);
        Welch { fs, nperseg, noverlap: nperseg / 2, symmetric: false, detrend: true }
    }

    /// The Hamming window.
    pub fn window(&self) -> Vec<f64> {
        let n = self.nperseg;
        let d = if self.symmetric { (n - 1).max(1) } else { n } as f64;
        (0..n).map(|i| 0.54 - 0.46 * (std::f64::consts::TAU * i as f64 / d).cos()).collect()
    }

    /// The frequencies of the one-sided spectrum.
    pub fn frequencies(&self) -> Vec<f64> {
        (0..=self.nperseg / 2).map(|k| k as f64 * self.fs / self.nperseg as f64).collect()
    }

    /// Windowed, detrended FFTs of every segment of every channel: `out[channel][segment][bin]`.
    fn segment_ffts(&self, channels: &[&[f64]]) -> Vec<Vec<Vec<C64>>> {
        let n = self.nperseg;
        let w = self.window();
        let step = n - self.noverlap.min(n - 1);
        let mut planner = RealFftPlanner::<f64>::new();
        let fft = planner.plan_fft_forward(n);
        let mut buf = fft.make_input_vec();
        let mut spec = fft.make_output_vec();
        channels
            .iter()
            .map(|x| {
                let mut segs = Vec::new();
                let mut start = 0;
                while start + n <= x.len() {
                    let seg = &x[start..start + n];
                    let mean = if self.detrend { seg.iter().sum::<f64>() / n as f64 } else { 0.0 };
                    for i in 0..n {
                        buf[i] = (seg[i] - mean) * w[i];
                    }
                    fft.process(&mut buf, &mut spec).expect("buffer sizes from the plan");
                    segs.push(spec.clone());
                    start += step;
                }
                segs
            })
            .collect()
    }

    /// Cross spectral density matrix S[i][j][f] = mean over segments of conj(X_i)·X_j, density-scaled and
    /// one-sided (scipy's `csd(x_i, x_j)` convention). S[i][i] is the PSD (real).
    pub fn csd_matrix(&self, channels: &[&[f64]]) -> Vec<Vec<Vec<C64>>> {
        let ffts = self.segment_ffts(channels);
        let w = self.window();
        let scale = 1.0 / (self.fs * w.iter().map(|v| v * v).sum::<f64>());
        let nb = self.nperseg / 2 + 1;
        let nseg = ffts.first().map_or(0, |s| s.len()).max(1) as f64;
        let even = self.nperseg.is_multiple_of(2);
        let m = channels.len();
        let mut s = vec![vec![vec![C64::new(0.0, 0.0); nb]; m]; m];
        for i in 0..m {
            for j in i..m {
                for f in 0..nb {
                    let mut acc = C64::new(0.0, 0.0);
                    for (a, b) in ffts[i].iter().zip(&ffts[j]) {
                        acc += a[f].conj() * b[f];
                    }
                    let one_sided = if f == 0 || (even && f == nb - 1) { 1.0 } else { 2.0 };
                    let v = acc * (scale * one_sided / nseg);
                    s[i][j][f] = v;
                    s[j][i][f] = v.conj();
                }
            }
        }
        s
    }

    /// Power spectral density of one signal (scipy's `welch`).
    pub fn psd(&self, x: &[f64]) -> Vec<f64> {
        self.csd_matrix(&[x]).remove(0).remove(0).into_iter().map(|c| c.re).collect()
    }
}

/// Peaks of a magnitude curve (dB): local maxima at least `prominence` dB above the lowest point between
/// them and the next higher curve point on each side, refined by a parabola through three points.
pub fn peaks(f: &[f64], db: &[f64], prominence: f64) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for i in 1..db.len().saturating_sub(1) {
        if !(db[i] > db[i - 1] && db[i] >= db[i + 1]) {
            continue;
        }
        let left = db[..i].iter().rev().take_while(|&&x| x <= db[i]).fold(db[i], |a, &x| a.min(x));
        let right = db[i + 1..].iter().take_while(|&&x| x <= db[i]).fold(db[i], |a, &x| a.min(x));
        if db[i] - left.max(right) < prominence {
            continue;
        }
        let (a, b, c) = (db[i - 1], db[i], db[i + 1]);
        let den = a - 2.0 * b + c;
        let t = if den != 0.0 { (0.5 * (a - c) / den).clamp(-0.5, 0.5) } else { 0.0 };
        let h = f[i + 1] - f[i];
        out.push((f[i] + t * h, b - 0.25 * (a - c) * t));
    }
    out
}

/// Least-squares amplitude and phase of a sinusoid at `w` (rad/s) in samples (t, x), with the other listed
/// frequencies fitted alongside so harmonics do not leak into each other.
pub fn fit_sines(t: &[f64], x: &[f64], ws: &[f64]) -> Vec<C64> {
    let m = 2 * ws.len();
    let a = super::Mat::<f64>::from_fn(t.len(), m, |i, j| {
        let w = ws[j / 2];
        if j % 2 == 0 {
            (w * t[i]).sin()
        } else {
            (w * t[i]).cos()
        }
    });
    let b = super::Mat::<f64>::from_fn(t.len(), 1, |i, _| x[i]);
    let ata = a.transpose() * &a;
    let atb = a.transpose() * &b;
    let sol = crate::numerics::solve(&ata, &atb);
    // x ≈ s·sin + c·cos = Im((s + i·c)·e^{iwt}).
    (0..ws.len()).map(|k| C64::new(sol[(2 * k, 0)], sol[(2 * k + 1, 0)])).collect()
}
