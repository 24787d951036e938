//! A simulated run-up: a linear model driven by a force Im(F·e^{iφ(t)}) whose phase φ follows a speed ramp
//! (the transmission error at the mesh frequency while the carrier speeds up), the accelerations at chosen
//! coordinates, and a tacho channel: a square wave of `pulses_per_rev` pulses per revolution of the member
//! whose speed ramps (a magnetic pickup's sine from 0 to 5 V, rising through 2.5 V at each pulse). Seeded noise on the accelerations.
//!
//! The response is the superposition of the state-space modes (viscous damping), each integrated exactly
//! from rest over every sample step with the phase linear within the step (the frequency changes by a
//! millionth of a cycle over a step at the ramp rates of a test): η̇_r = λ_r η_r + (β_r e^{iφ} − γ_r e^{−iφ})/2i,
//! β = V⁻¹B·F, γ = V⁻¹B·F̄; the accelerations are V_q·η̈.

use crate::error::{Error, Result};
use crate::numerics::{ModalReceptance, SecondOrder, C64};

/// A run-up test.
#[derive(Debug, Clone)]
pub struct RunUp {
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Duration, s.
    pub duration_s: f64,
    /// Speed of the tacho's member at the start and the end (linear ramp), rpm.
    pub rpm: (f64, f64),
    /// Force cycles per revolution of the member (the mesh order: ring teeth for a fixed ring and the
    /// carrier's tacho).
    pub order: f64,
    /// Tacho pulses per revolution.
    pub pulses_per_rev: usize,
    /// Noise RMS on each acceleration as a fraction of its RMS.
    pub noise: f64,
    /// Seed.
    pub seed: u64,
}

impl RunUp {
    /// Samples per channel.
    pub fn samples(&self) -> usize {
        (self.duration_s * self.sample_rate_hz).round() as usize
    }
    /// Revolutions of the member at time t (the ramp's integral).
    pub fn revolutions(&self, t: f64) -> f64 {
        let (a, b) = self.rpm;
        (a * t + 0.5 * (b - a) * t * t / self.duration_s) / 60.0
    }
    /// Speed at time t, rpm.
    pub fn rpm_at(&self, t: f64) -> f64 {
        self.rpm.0 + (self.rpm.1 - self.rpm.0) * t / self.duration_s
    }
}

/// The accelerations at `outputs` (m/s²) and the tacho signal (V) of the run-up of `sys` under the force
/// amplitudes `force` (one per coordinate; the force is Im(F·e^{iφ}), φ = 2π·order·revolutions).
pub fn simulate(sys: &SecondOrder, force: &[C64], outputs: &[usize], t: &RunUp) -> Result<(Vec<Vec<f64>>, Vec<f64>)> {
    let n = sys.n();
    let inputs: Vec<usize> = (0..n).filter(|&j| force[j].norm() > 0.0).collect();
    let modal = ModalReceptance::new(sys, &inputs)?.ok_or_else(|| {
        Error::Unsupported(
            "a run-up is simulated on the model's damped modes: it needs viscous damping (no hysteretic loss factors) and no rigid-body mode (give the input and output members a torsional support)"
                .into(),
        )
    })?;
    let poles = modal.poles().to_vec();
    if let Some(p) = poles.iter().find(|p| p.re >= 0.0) {
        return Err(Error::Unsupported(format!(
            "the model has a mode that does not decay (pole {:.4} {:+.4}i rad/s): give every mode damping and support",
            p.re, p.im
        )));
    }
    let fs = t.sample_rate_hz;
    let h = 1.0 / fs;
    let ns = t.samples();
    // Modal forces: β_r = Σ_j R-left[r][j]·F_j and γ_r with F̄, from the residues of a unit output (the
    // right vectors are applied below through the residues of each output).
    let rows = outputs;
    // R[o][j][r] = right[o][r]·left[r][j]; x_o = Σ_r right[o][r]·η_r with η driven by left·f.
    let res: Vec<Vec<Vec<C64>>> = (0..inputs.len()).map(|j| modal.residues(j, rows)).collect();
    let nm = poles.len();
    // Per output and mode: the drive coefficients b_or = Σ_j R[o][j][r]·F_j and c_or with F̄_j.
    let mut b = vec![vec![C64::new(0.0, 0.0); nm]; rows.len()];
    let mut c = vec![vec![C64::new(0.0, 0.0); nm]; rows.len()];
    for (j, &jj) in inputs.iter().enumerate() {
        for o in 0..rows.len() {
            for r in 0..nm {
                b[o][r] += res[j][o][r] * force[jj];
                c[o][r] += res[j][o][r] * force[jj].conj();
            }
        }
    }
    let decay: Vec<C64> = poles.iter().map(|p| (p * h).exp()).collect();
    let i2 = C64::new(0.0, 2.0);
    // ζ_r: the response of mode r to e^{iφ} (and ξ_r to e^{−iφ}), so that η_r·(per output) = b·ζ − c·ξ over 2i.
    let mut zeta = vec![C64::new(0.0, 0.0); nm];
    let mut xi = vec![C64::new(0.0, 0.0); nm];
    let mut acc = vec![vec![0.0; ns]; rows.len()];
    let tau = std::f64::consts::TAU;
    for k in 0..ns {
        let tk = k as f64 * h;
        let phase = tau * t.order * t.revolutions(tk);
        let w = tau * t.order * t.rpm_at(tk) / 60.0;
        let e = C64::from_polar(1.0, phase);
        // η̈ of each unit drive at t_k: λ²ζ + λ·e^{iφ} + iω·e^{iφ} (and the conjugate drive).
        for (o, a) in acc.iter_mut().enumerate() {
            let mut s = C64::new(0.0, 0.0);
            for r in 0..nm {
                let l = poles[r];
                let zpp = l * l * zeta[r] + (l + C64::new(0.0, w)) * e;
                let xpp = l * l * xi[r] + (l - C64::new(0.0, w)) * e.conj();
                s += (b[o][r] * zpp - c[o][r] * xpp) / i2;
            }
            a[k] = s.re;
        }
        // One step: ∫₀ʰ e^{λ(h−s)} e^{±i(φ+ωs)} ds = e^{±iφ}·(e^{±iωh} − e^{λh})/(±iω − λ).
        let (ep, em) = (C64::from_polar(1.0, w * h), C64::from_polar(1.0, -w * h));
        for r in 0..nm {
            let l = poles[r];
            let d = decay[r];
            let gp = C64::new(0.0, w) - l;
            let gm = C64::new(0.0, -w) - l;
            zeta[r] = d * zeta[r]
                + e * if gp.norm() > 1e-12 * l.norm().max(1.0) { (ep - d) / gp } else { C64::new(h, 0.0) * d };
            xi[r] = d * xi[r]
                + e.conj() * if gm.norm() > 1e-12 * l.norm().max(1.0) { (em - d) / gm } else { C64::new(h, 0.0) * d };
        }
    }
    super::instruments::add_noise(&mut acc, t.noise, t.seed);
    // The tacho: a magnetic pickup's sine from 0 to 5 V, rising through 2.5 V at each pulse.
    let tacho = super::instruments::pickup(ns, t.pulses_per_rev, |k| t.revolutions(k as f64 * h));
    Ok((acc, tacho))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::numerics::Mat;

    /// One oscillator at a constant speed (rpm from = to): after the transient the exact step gives the
    /// steady amplitude |H(iω)|·ω²·|F| of the acceleration.
    #[test]
    fn a_constant_speed_gives_the_steady_harmonic_response() {
        let (m, c, k) = (2.0, 30.0, 4.0e6);
        let sys = SecondOrder {
            m: Mat::from_fn(1, 1, |_, _| m),
            c: Mat::from_fn(1, 1, |_, _| c),
            k: Mat::from_fn(1, 1, |_, _| k),
            kh: None,
        };
        let t = RunUp {
            sample_rate_hz: 20_000.0,
            duration_s: 4.0,
            rpm: (600.0, 600.0),
            order: 20.0,
            pulses_per_rev: 1,
            noise: 0.0,
            seed: 1,
        };
        let (acc, tacho) = simulate(&sys, &[C64::new(0.0, 3.0)], &[0], &t).unwrap();
        let w = std::f64::consts::TAU * 200.0;
        let want = 3.0 * w * w / ((k - m * w * w).powi(2) + (c * w).powi(2)).sqrt();
        let tail = &acc[0][acc[0].len() - 2000..];
        let peak = tail.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        assert!((peak - want).abs() < 2e-3 * want, "{peak} against {want}");
        // 10 revolutions per second: 40 rising edges in 4 s.
        let edges = tacho.windows(2).filter(|w| w[0] < 2.5 && w[1] >= 2.5).count();
        assert_eq!(edges, 39);
    }
}
