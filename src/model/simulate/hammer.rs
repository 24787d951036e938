//! A simulated impact-hammer test (thesis 4.4, 5.1): half-sine force pulses of given width and peak struck
//! at one coordinate of a linear model, the responses at others as displacement, velocity or acceleration,
//! sampled as a data-acquisition system with ideal anti-aliasing filters would record them, plus noise and,
//! on request, a double hit or an overloaded (clipped) response channel. Seeded (ChaCha8), so reproducible.
//!
//! The responses are exact for the sampled force: the force samples are taken as a band-limited signal, and
//! each response is its spectrum times the model's receptance (the modal expansion of the state-space modes,
//! exact for viscous damping) over a transform long enough that every mode has decayed below 10⁻⁹ before the
//! periodic transform wraps around.

use crate::error::{Error, Result};
use crate::numerics::{ModalReceptance, SecondOrder, C64};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use realfft::RealFftPlanner;

/// What response channels measure (of a simulated test, or of a recording an FRF is estimated from).
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Measure {
    /// Displacement, m.
    Displacement,
    /// Velocity, m/s.
    Velocity,
    /// Acceleration, m/s² (accelerometers; the default).
    Acceleration,
}

impl Measure {
    /// Times differentiated from displacement: 0, 1, 2.
    pub fn order(self) -> i32 {
        match self {
            Measure::Displacement => 0,
            Measure::Velocity => 1,
            Measure::Acceleration => 2,
        }
    }

    /// UFF 58 data type, axis label and SI unit.
    pub fn axis(self) -> (i32, &'static str, &'static str) {
        match self {
            Measure::Displacement => (8, "Displacement", "m"),
            Measure::Velocity => (11, "Velocity", "m/s"),
            Measure::Acceleration => (12, "Acceleration", "m/s^2"),
        }
    }
}

/// The test.
#[derive(Debug, Clone)]
pub struct Test {
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Number of impacts.
    pub hits: usize,
    /// Time between impacts (and before the first one: a tenth of it), s.
    pub spacing_s: f64,
    /// Width of each half-sine pulse, s.
    pub pulse_width_s: f64,
    /// Peak force, N.
    pub peak_n: f64,
    /// Each peak varies uniformly by ± this fraction.
    pub peak_variation: f64,
    /// Noise RMS on the force as a fraction of its peak.
    pub force_noise: f64,
    /// Noise RMS on each response as a fraction of its peak.
    pub response_noise: f64,
    /// A second impact: (hit index from 0, delay after the first, s; its peak as a fraction of the first's).
    pub double_hit: Option<(usize, f64, f64)>,
    /// An overloaded channel: (hit index from 0, response index, clipping level as a fraction of the
    /// channel's peak within that hit).
    pub overload: Option<(usize, usize, f64)>,
    /// What the responses measure.
    pub measure: Measure,
    /// Seed.
    pub seed: u64,
}

/// The largest transform length of a simulation (2²⁴ samples: 128 MiB per signal at most).
pub const MAX_TRANSFORM: usize = 1 << 24;

impl Test {
    /// Samples of the recording.
    pub fn samples(&self) -> usize {
        (self.hits as f64 * self.spacing_s * self.sample_rate_hz).round() as usize
    }

    /// The instant of impact `j`, s.
    pub fn hit_time(&self, j: usize) -> f64 {
        self.spacing_s * (0.1 + j as f64)
    }
}

/// The force and the responses at `outputs` to impacts at coordinate `input` of `sys`.
#[allow(clippy::too_many_lines)] // 100 lines: to be split (issue #34, item 7)
pub fn simulate(sys: &SecondOrder, input: usize, outputs: &[usize], t: &Test) -> Result<(Vec<f64>, Vec<Vec<f64>>)> {
    let fs = t.sample_rate_hz;
    let n = t.samples();
    let modal = ModalReceptance::new(sys, &[input])?.ok_or_else(|| {
        Error::Unsupported(
            "a hammer test needs a viscously damped model whose modes are independent (hysteretic loss factors and \
             rigid-body modes have no impulse response that decays)"
                .into(),
        )
    })?;
    let poles = modal.poles().to_vec();
    // The slowest decay: every mode must decay, or the response to an impact never ends.
    let sigma = poles.iter().map(|p| -p.re).fold(f64::INFINITY, f64::min);
    let decays = sigma > 1e-9 * poles.iter().map(|p| p.norm()).fold(0.0, f64::max).max(1.0);
    if !decays {
        return Err(Error::Unsupported(
            "the model has an undamped or rigid-body mode (a pole on the imaginary axis): its response to an impact \
             never decays, so no hammer test can be simulated; give every mode damping and support"
                .into(),
        ));
    }
    let tail = (9.0 * std::f64::consts::LN_10 / sigma * fs).ceil();
    let need = n as f64 + tail;
    let fits = need <= MAX_TRANSFORM as f64;
    if !fits {
        return Err(Error::Unsupported(format!(
            "the slowest mode decays to 10⁻⁹ only after {:.3} s; with the {:.3} s of the test at {fs} Hz that is \
             {need:.3e} samples, beyond the {MAX_TRANSFORM} a simulation may use (more damping, a lower sample \
             rate or fewer hits)",
            tail / fs,
            n as f64 / fs
        )));
    }
    let len = (need as usize).next_power_of_two().max(16);
    let mut rng = ChaCha8Rng::seed_from_u64(t.seed);
    // The force: half-sine pulses.
    let mut force = vec![0.0; n];
    let pulse = |force: &mut Vec<f64>, at: f64, peak: f64| {
        let first = (at * fs).ceil() as usize;
        let last = ((at + t.pulse_width_s) * fs).floor() as usize;
        for (k, v) in force.iter_mut().enumerate().take(last.min(n.saturating_sub(1)) + 1).skip(first) {
            let tau = k as f64 / fs - at;
            *v += peak * (std::f64::consts::PI * tau / t.pulse_width_s).sin().max(0.0);
        }
    };
    let peaks: Vec<f64> =
        (0..t.hits).map(|_| t.peak_n * (1.0 + t.peak_variation * (2.0 * rng.random::<f64>() - 1.0))).collect();
    for (j, &p) in peaks.iter().enumerate() {
        pulse(&mut force, t.hit_time(j), p);
        if let Some((h, delay, ratio)) = t.double_hit.filter(|d| d.0 == j) {
            pulse(&mut force, t.hit_time(h) + delay, ratio * p);
        }
    }
    // The responses: spectrum of the force times the receptance (as measured).
    let mut planner = RealFftPlanner::<f64>::new();
    let fwd = planner.plan_fft_forward(len);
    let inv = planner.plan_fft_inverse(len);
    let mut buf = fwd.make_input_vec();
    buf[..n].copy_from_slice(&force);
    let mut spec = fwd.make_output_vec();
    fwd.process(&mut buf, &mut spec).map_err(|e| Error::Internal(format!("FFT failed: {e}")))?;
    let residues = modal.residues(0, outputs);
    let nb = spec.len();
    let mut responses = Vec::with_capacity(outputs.len());
    for res in &residues {
        let mut y: Vec<C64> = (0..nb)
            .map(|k| {
                let w = std::f64::consts::TAU * k as f64 * fs / len as f64;
                let s = C64::new(0.0, w);
                let h: C64 = res.iter().zip(&poles).map(|(r, p)| r / (s - p)).sum();
                let factor = match t.measure {
                    Measure::Displacement => C64::new(1.0, 0.0),
                    Measure::Velocity => s,
                    Measure::Acceleration => s * s,
                };
                spec[k] * h * factor
            })
            .collect();
        // A real signal's first and (even length) last bins are real.
        y[0].im = 0.0;
        y[nb - 1].im = 0.0;
        let mut out = inv.make_output_vec();
        inv.process(&mut y, &mut out).map_err(|e| Error::Internal(format!("inverse FFT failed: {e}")))?;
        responses.push(out[..n].iter().map(|v| v / len as f64).collect::<Vec<f64>>());
    }
    // Noise, then the input stage's range (clipping happens after the noise, as in an instrument).
    let mut add_noise = |x: &mut Vec<f64>, fraction: f64| {
        let peak = x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
        for v in x.iter_mut() {
            let g: f64 = StandardNormal.sample(&mut rng);
            *v += fraction * peak * g;
        }
    };
    add_noise(&mut force, t.force_noise);
    for r in responses.iter_mut() {
        add_noise(r, t.response_noise);
    }
    if let Some((j, ch, level)) = t.overload {
        let from = ((t.hit_time(j) - 0.1 * t.spacing_s) * fs).max(0.0) as usize;
        let to = (((t.hit_time(j) + 0.9 * t.spacing_s) * fs) as usize).min(n);
        if let Some(r) = responses.get_mut(ch) {
            let top = r[from..to].iter().fold(0.0f64, |a, v| a.max(v.abs())) * level;
            r[from..to].iter_mut().for_each(|v| *v = v.clamp(-top, top));
        }
    }
    Ok((force, responses))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::Mat;

    fn sdof(m: f64, c: f64, k: f64) -> SecondOrder {
        SecondOrder {
            m: Mat::from_fn(1, 1, |_, _| m),
            c: Mat::from_fn(1, 1, |_, _| c),
            k: Mat::from_fn(1, 1, |_, _| k),
            kh: None,
        }
    }

    fn test(measure: Measure) -> Test {
        Test {
            sample_rate_hz: 5000.0,
            hits: 1,
            spacing_s: 1.0,
            pulse_width_s: 1e-3,
            peak_n: 100.0,
            peak_variation: 0.0,
            force_noise: 0.0,
            response_noise: 0.0,
            double_hit: None,
            overload: None,
            measure,
            seed: 1,
        }
    }

    #[test]
    fn an_impulse_gives_the_sdof_impulse_response() {
        // A short pulse of impulse I on m x'' + c x' + k x: x(t) ≈ I/(m ω_d)·e^(−σt)·sin(ω_d t) after it.
        let (m, k, zeta): (f64, f64, f64) = (1.0, 4.0e5, 0.02);
        let c = 2.0 * zeta * (k * m).sqrt();
        let t = test(Measure::Displacement);
        let (f, x) = simulate(&sdof(m, c, k), 0, &[0], &t).unwrap();
        let fs = t.sample_rate_hz;
        let impulse: f64 = f.iter().sum::<f64>() / fs;
        // A half-sine of peak P and width T has impulse 2PT/π; the sum over its five samples at 5 kHz is
        // that integral to the Riemann sum's error, (πΔt/T)²/12 ≈ 3 % at most.
        let want = 2.0 * 100.0 * 1e-3 / std::f64::consts::PI;
        assert!((impulse - want).abs() < 0.035 * want, "{impulse} vs {want}");
        let wn = (k / m).sqrt();
        let (sigma, wd) = (zeta * wn, wn * (1.0 - zeta * zeta).sqrt());
        let t0 = t.hit_time(0) + 0.5e-3; // the pulse's centre
                                         // The response follows the sampled force's impulse.
        let peak = impulse / (m * wd);
        for i in [600usize, 800, 1500, 3000] {
            let tt = i as f64 / fs - t0;
            let want = peak * (-sigma * tt).exp() * (wd * tt).sin();
            // The pulse is not a Dirac: ω·T/2 = 0.32 rad of spread costs (1 − cos)/… about 1 % of the peak.
            assert!((x[0][i] - want).abs() < 0.02 * peak, "sample {i}: {} vs {want}", x[0][i]);
        }
    }

    #[test]
    fn acceleration_is_the_second_difference_of_displacement() {
        let s = sdof(2.0, 30.0, 1.0e6);
        let (_, d) = simulate(&s, 0, &[0], &test(Measure::Displacement)).unwrap();
        let (_, a) = simulate(&s, 0, &[0], &test(Measure::Acceleration)).unwrap();
        let fs: f64 = 5000.0;
        let peak = a[0].iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for i in 1000..1100 {
            let dd = (d[0][i + 1] - 2.0 * d[0][i] + d[0][i - 1]) * fs * fs;
            assert!((dd - a[0][i]).abs() < 0.02 * peak, "{i}");
        }
    }

    #[test]
    fn undamped_and_rigid_models_are_refused() {
        let e = simulate(&sdof(1.0, 0.0, 1e4), 0, &[0], &test(Measure::Acceleration)).unwrap_err();
        assert!(e.to_string().contains("never decays") || e.to_string().contains("independent"), "{e}");
    }
}
