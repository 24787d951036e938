//! `kind: bearing_stiffness` — a bearing's stiffness from a measured point receptance (thesis 4.4,
//! figure 4-8): the stiffness line below resonance and the mass line above it. The dynamic stiffness
//! D = 1/H of a body on its bearing is k − m·ω² (+ i·k·η), so k and m follow from a linear least-squares fit
//! of Re D (|D| with magnitudes only) against ω² over both bands; the loss factor from Im D / k. The thesis's
//! own estimate (mean receptance over the stiffness band, inverted) is reported beside it. The SDOF model is
//! overlaid on the measurement.

use crate::analysis::common::measured_frf::FrfFile;
use crate::analysis::{Kind, Block, RunCtx, Table};
use crate::error::{Error, Result};
use crate::num;
use crate::numerics::C64;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::input::{CheckCtx, S};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `bearing_stiffness` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// The measured FRF.
    pub frf: FrfFile,
    /// Band of the stiffness line, Hz (thesis: 20–50 Hz).
    pub stiffness_band_hz: S<[f64; 2]>,
    /// Band of the mass line, Hz (optional, above the resonance).
    #[serde(default)]
    pub mass_band_hz: Option<S<[f64; 2]>>,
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
        for (b, name) in [(Some(&self.stiffness_band_hz), "stiffness_band_hz"), (self.mass_band_hz.as_ref(), "mass_band_hz")] {
            if let Some(b) = b {
                if !(b.value[0] >= 0.0 && b.value[0] < b.value[1]) {
                    return Err(ctx.error(b, name, "needs [low, high] in Hz with low < high", None));
                }
            }
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let m = self.frf.load(ctx)?;
        let inside = |b: &[f64; 2]| (0..m.f.len()).filter(|&k| m.f[k] >= b[0] && m.f[k] <= b[1] && m.f[k] > 0.0).collect::<Vec<_>>();
        let sb = inside(&self.stiffness_band_hz.value);
        let mb = self.mass_band_hz.as_ref().map(|b| inside(&b.value)).unwrap_or_default();
        if sb.len() < 2 {
            return Err(Error::InsufficientData("fewer than two FRF points in the stiffness band".into()));
        }
        // The stiffness is the dynamic stiffness 1/H: a receptance of zero (a dead channel, a blank column)
        // at a point of the bands has none, and would read as a stiffness of 0 or infinity.
        if let Some(&k) = sb.iter().chain(&mb).find(|&&k| !(m.h[k].norm() > 0.0 && m.h[k].norm().is_finite())) {
            return Err(Error::InsufficientData(format!(
                "the receptance is {} at {} Hz, inside the bands: a stiffness is its inverse, so this FRF gives none (a dead channel or a blank column?)",
                crate::num::short(m.h[k].norm()),
                crate::num::short(m.f[k])
            )));
        }
        let d: Vec<C64> = m.h.iter().map(|h| if h.norm() > 0.0 { h.inv() } else { C64::new(0.0, 0.0) }).collect();
        // Least squares for Re D (or |D|, signed by side of resonance) = k − m ω².
        let sign = |k: usize| if mb.contains(&k) { -1.0 } else { 1.0 };
        let pts: Vec<(f64, f64)> = sb.iter().chain(&mb).map(|&k| {
            let w2 = (std::f64::consts::TAU * m.f[k]).powi(2);
            (w2, if m.complex { d[k].re } else { sign(k) * d[k].norm() })
        }).collect();
        let n = pts.len() as f64;
        let (sx, sy) = (pts.iter().map(|p| p.0).sum::<f64>(), pts.iter().map(|p| p.1).sum::<f64>());
        let (sxx, sxy) = (pts.iter().map(|p| p.0 * p.0).sum::<f64>(), pts.iter().map(|p| p.0 * p.1).sum::<f64>());
        let det = n * sxx - sx * sx;
        let (k, mass) = if det.abs() > 0.0 && !mb.is_empty() || det.abs() > 0.0 && pts.len() > 2 {
            let slope = (n * sxy - sx * sy) / det;
            ((sy - slope * sx) / n, -slope)
        } else {
            (sy / n, 0.0)
        };
        // The loss factor from the resonance (the stiffness line's Im D is buried in noise at η ~ 0.01):
        // an SDOF fit over ±6 % around the receptance peak.
        let eta = if m.complex {
            let pk = (0..m.f.len()).max_by(|&a, &b| m.h[a].norm().total_cmp(&m.h[b].norm())).unwrap_or(0);
            let fp = m.f[pk];
            let idx: Vec<usize> = (0..m.f.len()).filter(|&i| m.f[i] >= 0.94 * fp && m.f[i] <= 1.06 * fp).collect();
            let (f, h): (Vec<f64>, Vec<C64>) = idx.iter().map(|&i| (m.f[i], m.h[i])).unzip();
            super::common::rational_fit(&f, &h)
                .map(|r| m.corrected_loss_factor(r.1, r.0.sqrt() / std::f64::consts::TAU))
                .unwrap_or(0.0)
        } else {
            0.0
        };
        let thesis_k = 1.0 / (sb.iter().map(|&i| m.h[i].norm()).sum::<f64>() / sb.len() as f64);
        let fn_hz = if mass > 0.0 && k > 0.0 { (k / mass).sqrt() / std::f64::consts::TAU } else { 0.0 };
        let model: Vec<(f64, f64)> = m.f.iter().map(|&f| {
            let w = std::f64::consts::TAU * f;
            (f, 20.0 * (C64::new(k - mass * w * w, k * eta).inv().norm()).max(1e-300).log10())
        }).collect();
        let meas: Vec<(f64, f64)> = m.f.iter().zip(&m.h).map(|(&f, h)| (f, 20.0 * h.norm().max(1e-300).log10())).collect();
        let r = Results {
            stiffness_n_per_m: k,
            mass_kg: mass,
            loss_factor: eta,
            natural_frequency_hz: fn_hz,
            mean_receptance_stiffness_n_per_m: thesis_k,
            stiffness_band_hz: self.stiffness_band_hz.value,
            mass_band_hz: self.mass_band_hz.as_ref().map(|b| b.value),
            points_fitted: pts.len(),
            complex: m.complex,
            exponential_window_s: m.exponential_window_s,
            frequencies_hz: m.f.clone(),
            measured_db: meas.iter().map(|p| p.1).collect(),
            model_db: model.iter().map(|p| p.1).collect(),
        };
        Ok(r)
    }
}

/// The identified single-degree-of-freedom bearing.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// Stiffness k, N/m.
    pub stiffness_n_per_m: f64,
    /// Effective mass m, kg.
    pub mass_kg: f64,
    /// Loss factor η.
    pub loss_factor: f64,
    /// √(k/m)/2π, Hz (0 without a mass line).
    pub natural_frequency_hz: f64,
    /// The thesis's estimate: 1 / mean |H| over the stiffness band, N/m.
    pub mean_receptance_stiffness_n_per_m: f64,
    /// The stiffness band, Hz.
    pub stiffness_band_hz: [f64; 2],
    /// The mass band, Hz.
    pub mass_band_hz: Option<[f64; 2]>,
    /// FRF points in the fit.
    pub points_fitted: usize,
    /// Whether the FRF is complex (else magnitudes only).
    pub complex: bool,
    /// The exponential window of an estimated FRF, s: its added loss factor 2/(τ·ω) is taken out of η.
    pub exponential_window_s: Option<f64>,
    /// The measured frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Measured magnitude, dB re 1 m/N.
    pub measured_db: Vec<f64>,
    /// The SDOF model's magnitude, dB re 1 m/N.
    pub model_db: Vec<f64>,
}

/// The text, the parameters and the overlay.
pub fn present(r: &Results) -> Vec<Block> {
    let (k, mass, fn_hz, eta, thesis_k) = (r.stiffness_n_per_m, r.mass_kg, r.natural_frequency_hz, r.loss_factor, r.mean_receptance_stiffness_n_per_m);
    vec![
        Block::Text(format!(
            "Dynamic stiffness D = 1/H fitted as k − m·ω² over the stiffness band {}–{} Hz{} ({} points{}).",
            num::short(r.stiffness_band_hz[0]), num::short(r.stiffness_band_hz[1]),
            r.mass_band_hz.map(|b| format!(" and the mass band {}–{} Hz", num::short(b[0]), num::short(b[1]))).unwrap_or_default(),
            r.points_fitted,
            if r.complex { ", real part; loss factor from an SDOF fit around the resonance peak" } else { ", magnitudes" }
        ) + &r.exponential_window_s.map(|t| format!(" The FRF was estimated with an exponential window (τ = {} s), which adds 2/(τ·ω_n) = {} to the loss factor at the natural frequency; it is taken out of η.", num::short(t), num::sig(crate::numerics::estimate::exponential_correction(r.natural_frequency_hz.max(1e-9), t), 3))).unwrap_or_default()),
        Block::Table(Table::quantities(
            "Identified single-degree-of-freedom parameters",
            vec![
                ("Stiffness k (N/m)".into(), "stiffness_n_per_m", k, num::sig(k, 5)),
                ("Effective mass m (kg)".into(), "mass_kg", mass, num::sig(mass, 5)),
                ("Natural frequency √(k/m)/2π (Hz)".into(), "natural_frequency_hz", fn_hz, num::fixed(fn_hz, 2)),
                ("Loss factor η (–)".into(), "loss_factor", eta, num::sig(eta, 4)),
                ("Thesis's estimate: 1 / mean |H| over the stiffness band (N/m)".into(), "mean_receptance_stiffness_n_per_m", thesis_k, num::sig(thesis_k, 5)),
            ],
        )),
        Block::Figures {
            caption: format!(
                "Measured receptance with the identified SDOF model (cf. figure 4-8), the bands the fit uses shaded, and the two asymptotes it stands on: the stiffness line 1/k (k = {} N/m) below resonance{}",
                num::sig(k, 4),
                if mass > 0.0 { format!(" and the mass line 1/(m·ω²) (m = {} kg, −40 dB per decade) above it; they meet at √(k/m)/2π = {} Hz", num::sig(mass, 4), num::fixed(fn_hz, 1)) } else { String::new() }
            ),
            plots: vec![Plot::Xy(figure(r))],
        },
    ]
}

/// The point receptance with its model, the fit's bands and the stiffness and mass lines (in dB re 1 m/N:
/// −20·log10 k, and −20·log10(m·ω²), a straight line of −40 dB per decade on the log-frequency axis).
fn figure(r: &Results) -> XyPlot {
    let xy = |v: &[f64]| r.frequencies_hz.iter().copied().zip(v.iter().copied()).collect::<Vec<_>>();
    let (k, mass) = (r.stiffness_n_per_m, r.mass_kg);
    let mut p = XyPlot::new("Point receptance", "Frequency (Hz)", "Receptance (dB re 1 m/N)", vec![
        // The smooth model over the noisy measurement, so both show where they coincide.
        Series { name: if r.exponential_window_s.is_some() { "estimated (windowed)".into() } else { "measured".into() }, colour: 0, points: xy(&r.measured_db), style: Style::Line },
        Series { name: "SDOF model".into(), colour: 1, points: xy(&r.model_db), style: Style::Line },
    ]);
    let (f0, f1) = (r.frequencies_hz.first().copied().unwrap_or(1.0), r.frequencies_hz.last().copied().unwrap_or(1.0));
    p.x_log = f0 > 0.0 && f1 >= 10.0 * f0;
    // The receptance's own range: the asymptotes are drawn inside it (clipped), never widen it.
    let finite = r.measured_db.iter().chain(&r.model_db).copied().filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |a, v| (a.0.min(v), a.1.max(v)));
    if hi > lo {
        p.y_range = Some(((lo / 10.0).floor() * 10.0, (hi / 10.0).ceil() * 10.0));
    }
    p.bands.push(crate::plot::Band { from: r.stiffness_band_hz[0], to: r.stiffness_band_hz[1], label: "stiffness band".into() });
    if let Some(b) = r.mass_band_hz {
        p.bands.push(crate::plot::Band { from: b[0], to: b[1], label: "mass band".into() });
    }
    let db = |x: f64| -20.0 * x.log10();
    if k > 0.0 {
        p.lines.push(crate::plot::RefLine { name: "1/k".into(), from: (f0, db(k)), to: (f1, db(k)), colour: 2, dash: 1 });
    }
    if mass > 0.0 && p.x_log {
        let at = |f: f64| db(mass * (std::f64::consts::TAU * f).powi(2));
        p.lines.push(crate::plot::RefLine { name: "1/(m·ω²)".into(), from: (f0, at(f0)), to: (f1, at(f1)), colour: 3, dash: 2 });
    } else if mass > 0.0 {
        // On a linear frequency axis the mass line is a curve.
        let pts = r.frequencies_hz.iter().filter(|f| **f > 0.0).map(|&f| (f, db(mass * (std::f64::consts::TAU * f).powi(2)))).collect();
        p.series.push(Series { name: "mass line 1/(m·ω²)".into(), colour: 3, points: pts, style: Style::Line });
    }
    p
}
