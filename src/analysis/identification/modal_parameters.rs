//! `kind: modal_parameters` — natural frequency, loss factor, modal diameter and phase of each resonance of
//! a measured receptance by the SDOF circle fit (thesis 5.1, Tables 5-1…5-8, figures 5-3/5-4; Ewins'
//! method): near a hysteretically damped resonance the Nyquist plot of the receptance is a circle. A
//! least-squares (Kåsa) circle through the points of each band; the natural frequency where the angle
//! around the centre sweeps fastest against ω²; the loss factor from points either side,
//! η = (ω_b² − ω_a²) / (ω_r²·(tan(θ_a/2) + tan(θ_b/2))); the modal constant A = D·ω_r²·η.

use crate::analysis::common::measured_frf::FrfFile;
use crate::analysis::{Kind, Block, Cell, Column, RunCtx, Table};
use crate::error::{Error, Result};
use crate::num;
use crate::numerics::C64;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::input::Ordered;
use crate::input::{CheckCtx, S};
use crate::numerics::Mat;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use crate::analysis::identification::common::rational_fit;

/// `modal_parameters` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// The measured FRF (complex).
    pub frf: FrfFile,
    /// Bands around each resonance, e.g. `{mode 1: [85, 100]}`.
    pub bands: S<Ordered<[f64; 2]>>,
}

/// One circle-fit result.
#[derive(Debug, Clone)]
pub struct CircleFit {
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Loss factor.
    pub loss_factor: f64,
    /// Modal diameter, m/N.
    pub diameter: f64,
    /// Phase of the diameter, rad.
    pub phase_rad: f64,
    /// Modal constant A = D·ω_r²·η.
    pub modal_constant: f64,
    /// Circle centre and radius.
    pub centre: C64,
    /// Radius.
    pub radius: f64,
}

/// Circle fit of the points (f Hz, H) of one resonance.
pub fn circle_fit(f: &[f64], h: &[C64]) -> Result<CircleFit> {
    let n = h.len();
    if n < 5 {
        return Err(Error::InsufficientData("a circle fit needs at least 5 points in the band".into()));
    }
    // x² + y² + D x + E y + F = 0 in least squares.
    let a = Mat::<f64>::from_fn(n, 3, |i, j| match j {
        0 => h[i].re,
        1 => h[i].im,
        _ => 1.0,
    });
    let b = Mat::<f64>::from_fn(n, 1, |i, _| -(h[i].norm_sqr()));
    let sol = crate::numerics::solve(&(a.transpose() * &a), &(a.transpose() * &b));
    let centre = C64::new(-sol[(0, 0)] / 2.0, -sol[(1, 0)] / 2.0);
    let radius = (centre.norm_sqr() - sol[(2, 0)]).max(0.0).sqrt();
    let w2: Vec<f64> = f.iter().map(|x| (std::f64::consts::TAU * x).powi(2)).collect();
    let theta: Vec<f64> = h.iter().map(|z| (z - centre).arg()).collect();
    // Sweep rate of the angle against ω² between neighbours; the resonance is at its maximum.
    let mut best = (0usize, 0.0);
    for k in 0..n - 1 {
        let mut d = theta[k + 1] - theta[k];
        while d > std::f64::consts::PI {
            d -= std::f64::consts::TAU;
        }
        while d < -std::f64::consts::PI {
            d += std::f64::consts::TAU;
        }
        let rate = d.abs() / (w2[k + 1] - w2[k]).max(1e-300);
        if rate > best.1 {
            best = (k, rate);
        }
    }
    let k = best.0;
    let wr2 = 0.5 * (w2[k] + w2[k + 1]);
    // The resonance point on the circle: interpolate the angle between the two points.
    let zr = 0.5 * (h[k] + h[k + 1]);
    let tr = (zr - centre).arg();
    let ang = |z: C64| {
        let mut d = (z - centre).arg() - tr;
        while d > std::f64::consts::PI {
            d -= std::f64::consts::TAU;
        }
        while d < -std::f64::consts::PI {
            d += std::f64::consts::TAU;
        }
        d.abs()
    };
    // Average η over pairs of points below/above the resonance (skipping the two nearest).
    let mut etas = Vec::new();
    for i in 0..k.saturating_sub(0) {
        for j in (k + 2)..n {
            let (ta, tb) = (ang(h[i]), ang(h[j]));
            if ta > 0.3 && tb > 0.3 && ta < 2.6 && tb < 2.6 {
                etas.push((w2[j] - w2[i]) / (wr2 * ((ta / 2.0).tan() + (tb / 2.0).tan())));
            }
        }
    }
    if etas.is_empty() {
        return Err(Error::InsufficientData("the band holds too few points either side of the resonance for a loss factor; widen it".into()));
    }
    etas.sort_by(f64::total_cmp);
    let eta_angles = etas[etas.len() / 2];
    // The angle-spacing estimates are limited by the frequency grid; the linear SDOF fit through the same
    // points is exact for a hysteretic mode plus a constant residual, so it gives ω_r and η.
    let (wr2, eta) = match rational_fit(f, h) {
        Ok((w, e, _)) if e > 0.0 => (w, e),
        _ => (wr2, eta_angles),
    };
    let diameter = 2.0 * radius;
    Ok(CircleFit {
        frequency_hz: wr2.sqrt() / std::f64::consts::TAU,
        loss_factor: eta,
        diameter,
        phase_rad: (zr - centre).arg() + 0.0,
        modal_constant: diameter * wr2 * eta,
        centre,
        radius,
    })
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn needs_gear(&self) -> bool {
        false
    }

    fn inputs(&self, spec_path: &std::path::Path) -> Vec<std::path::PathBuf> {
        self.frf.path(spec_path).into_iter().collect()
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        self.frf.check(ctx, "frf")?;
        if !self.frf.has_phase() {
            return Err(ctx.error(self.frf.file.as_ref().map_or(ctx.kind, |f| f), "frf", "a circle fit needs the phase: give `real` and `imag` columns (or a UFF file)", None));
        }
        for (name, [lo, hi]) in &self.bands.value.0 {
            if !(lo.is_finite() && *lo >= 0.0 && lo < hi) {
                return Err(ctx.error(&self.bands, &format!("bands.{name}"), "needs [low, high] in Hz", None));
            }
        }
        if self.bands.value.0.is_empty() {
            return Err(ctx.error(&self.bands, "bands", "needs at least one band", None));
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let m = self.frf.load(ctx)?;
        let mut modes = Vec::new();
        for (name, [lo, hi]) in &self.bands.value.0 {
            let idx: Vec<usize> = (0..m.f.len()).filter(|&k| m.f[k] >= *lo && m.f[k] <= *hi).collect();
            let f: Vec<f64> = idx.iter().map(|&k| m.f[k]).collect();
            let h: Vec<C64> = idx.iter().map(|&k| m.h[k]).collect();
            let c = circle_fit(&f, &h).map_err(|e| e.at(format!("band `{name}`")))?;
            modes.push(BandFit {
                band: name.clone(),
                natural_frequency_hz: c.frequency_hz,
                loss_factor: m.corrected_loss_factor(c.loss_factor, c.frequency_hz),
                modal_diameter: c.diameter,
                phase_deg: c.phase_rad.to_degrees(),
                modal_constant: c.modal_constant,
                band_hz: [*lo, *hi],
                circle_centre: [c.centre.re, c.centre.im],
                circle_radius: c.radius,
                receptance_real: h.iter().map(|z| z.re).collect(),
                receptance_imag: h.iter().map(|z| z.im).collect(),
            });
        }
        let r = Results { modes, exponential_window_s: m.exponential_window_s };
        Ok(r)
    }
}

/// The circle fit of every band.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// One per band.
    pub modes: Vec<BandFit>,
    /// The exponential window of an estimated FRF, s, whose added loss factor 2/(τ·ω_r) is taken out of
    /// each mode's (the circle and the modal constant are the windowed FRF's).
    pub exponential_window_s: Option<f64>,
}

/// The circle fit of one band.
#[derive(Debug, Serialize, JsonSchema)]
pub struct BandFit {
    /// The band's name.
    pub band: String,
    /// Natural frequency, Hz.
    pub natural_frequency_hz: f64,
    /// Loss factor η.
    pub loss_factor: f64,
    /// The circle's diameter, m/N.
    pub modal_diameter: f64,
    /// The phase of the resonance point seen from the centre, degrees.
    pub phase_deg: f64,
    /// Modal constant A = D·ω_r²·η, 1/kg.
    pub modal_constant: f64,
    /// The band, Hz.
    pub band_hz: [f64; 2],
    /// The circle's centre [Re, Im], m/N.
    pub circle_centre: [f64; 2],
    /// The circle's radius, m/N.
    pub circle_radius: f64,
    /// The band's receptance, real part, m/N.
    pub receptance_real: Vec<f64>,
    /// The band's receptance, imaginary part, m/N.
    pub receptance_imag: Vec<f64>,
}

/// The text, the table and the Nyquist plots.
pub fn present(r: &Results) -> Vec<Block> {
    let rows = r
        .modes
        .iter()
        .map(|c| vec![Cell::text(c.band.clone()), Cell::values(&c.band_hz, format!("{}–{}", num::short(c.band_hz[0]), num::short(c.band_hz[1]))), Cell::fixed(c.natural_frequency_hz, 2), Cell::sig(c.loss_factor, 4), Cell::sig(c.modal_diameter, 4), Cell::fixed(c.phase_deg, 1), Cell::sig(c.modal_constant, 4)])
        .collect();
    let plots = r
        .modes
        .iter()
        .enumerate()
        .map(|(bi, c)| {
            let circle: Vec<(f64, f64)> = (0..=72)
                .map(|i| {
                    let t = std::f64::consts::TAU * i as f64 / 72.0;
                    (c.circle_centre[0] + c.circle_radius * t.cos(), c.circle_centre[1] + c.circle_radius * t.sin())
                })
                .collect();
            Plot::Xy(XyPlot {
                equal_aspect: true,
                ..XyPlot::new(format!("Nyquist plot, {}", c.band), "Re H (m/N)", "Im H (m/N)", vec![
                    Series { name: "measured".into(), colour: bi, points: c.receptance_real.iter().copied().zip(c.receptance_imag.iter().copied()).collect(), style: Style::Points },
                    Series { name: "fitted circle".into(), colour: 7, points: circle, style: Style::Line },
                ])
            })
        })
        .collect();
    vec![
        Block::Text("Per band: a least-squares (Kåsa) circle through the receptance points gives the modal diameter and its phase; the natural frequency and loss factor come from a linear least-squares fit of H = A/(ω_r²(1 + iη) − ω²) + R through the same points (exact for a hysteretic mode with a constant residual, and free of the frequency-grid limit of the classic angle-spacing estimate, which is used only if that fit fails).".to_string() + &r.exponential_window_s.map(|t| format!(" The FRF was estimated with an exponential window (τ = {} s): it adds 2/(τ·ω_r) to each mode's loss factor, which is taken out of the loss factors listed (the circles are the windowed FRF's).", num::short(t))).unwrap_or_default()),
        Block::Table(Table::new(
            "Modal parameters by circle fit (cf. Tables 5-1 to 5-8)",
            vec!["Band".into(), Column::split("Range (Hz)", &["band_low_hz", "band_high_hz"]), Column::keyed("Natural frequency (Hz)", "natural_frequency_hz"), Column::keyed("Loss factor (–)", "loss_factor"), Column::keyed("Modal diameter (m/N)", "modal_diameter_m_per_n"), Column::keyed("Phase (°)", "phase_deg"), Column::keyed("Modal constant A (1/kg)", "modal_constant_per_kg")],
            rows,
        )),
        Block::Figures { caption: "Nyquist plots with the fitted circles (cf. figures 5-3, 5-4)".into(), plots },
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn rational_fit_is_exact_on_a_hysteretic_mode_with_residual() {
        let (fr, eta, a) = (92.0f64, 0.03, 1.0e-6 * (std::f64::consts::TAU * 92.0).powi(2));
        let f: Vec<f64> = (0..25).map(|i| 86.0 + 0.5 * i as f64).collect();
        let h: Vec<C64> = f.iter().map(|x| {
            let w2 = (std::f64::consts::TAU * x).powi(2);
            let wr2 = (std::f64::consts::TAU * fr).powi(2);
            C64::new(a, 0.0) / C64::new(wr2 - w2, eta * wr2) + C64::new(2e-7, -1e-8)
        }).collect();
        let (w, e, _) = rational_fit(&f, &h).unwrap();
        assert!((w.sqrt() / std::f64::consts::TAU - fr).abs() < 1e-6 * fr);
        assert!((e - eta).abs() < 1e-6 * eta);
    }
}
