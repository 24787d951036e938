//! `kind: validation` — predicted modes beside measured natural frequencies (thesis 5.2, Table 5-9): the
//! model's frequencies and mode types, the measured frequency paired with each by mode number or nearest,
//! and the difference |predicted − measured| / measured in %.

use super::{Analysis, Block, Output, RunCtx, Table};
use crate::error::Result;
use crate::model::{self, Frame};
use crate::num;
use crate::spec::{CheckCtx, S};
use serde::Deserialize;
use serde_json::json;

/// One measured frequency, attached to a predicted mode number.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Measured {
    /// Predicted mode (1-based, frequency order).
    pub mode: S<usize>,
    /// Measured frequency, Hz.
    pub hz: S<f64>,
}

/// A measured point receptance to overlay on the model's.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Overlay {
    /// The measured FRF.
    pub frf: super::measured_frf::FrfFile,
    /// The coordinate it was measured at (point receptance).
    pub at: crate::spec::values::CoordSpec,
}

/// `validation` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Measured frequencies by mode.
    pub measured: Vec<Measured>,
    /// Measured receptances overlaid on the model's (fixed frame, the spec's damping).
    #[serde(default)]
    pub receptances: Vec<Overlay>,
}

impl Analysis for Spec {
    fn inputs(&self, spec_path: &std::path::Path) -> Vec<std::path::PathBuf> {
        self.receptances.iter().map(|o| o.frf.path(spec_path)).collect()
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let n = model::build(ctx.gear()?).n();
        for (i, m) in self.measured.iter().enumerate() {
            if m.mode.value < 1 || m.mode.value > n {
                return Err(ctx.error(&m.mode, &format!("measured[{i}].mode"), format!("modes are 1 to {n}"), None));
            }
            if !(m.hz.value.is_finite() && m.hz.value > 0.0) {
                return Err(ctx.error(&m.hz, &format!("measured[{i}].hz"), "must be a positive frequency in Hz", None));
            }
        }
        for (i, o) in self.receptances.iter().enumerate() {
            o.frf.check(ctx, &format!("receptances[{i}].frf"))?;
            o.at.resolve(ctx, &model::build(ctx.gear()?), &format!("receptances[{i}].at"))?;
        }
        Ok(())
    }

    fn run(&self, ctx: &RunCtx) -> Result<Output> {
        let m = model::build(ctx.gear()?);
        let ms = super::fit::undamped_modes(ctx.gear()?)?;
        let mut rows = Vec::new();
        let mut json_rows = Vec::new();
        for (i, md) in ms.iter().enumerate() {
            let meas = self.measured.iter().find(|x| x.mode.value == i + 1).map(|x| x.hz.value);
            let diff = meas.map(|x| 100.0 * (md.frequency_hz - x).abs() / x);
            rows.push(vec![(i + 1).to_string(), num::fixed(md.frequency_hz, 2), md.kind.name().into(), meas.map(|x| num::fixed(x, 2)).unwrap_or_else(|| "—".into()), diff.map(|d| num::fixed(d, 2)).unwrap_or_default()]);
            json_rows.push(json!({"mode": i + 1, "predicted_hz": md.frequency_hz, "type": md.kind, "measured_hz": meas, "difference_percent": diff}));
        }
        let mut data = serde_json::Map::new();
        data.insert("rows".into(), json!(json_rows));
        let diffs: Vec<f64> = json_rows.iter().filter_map(|r| r["difference_percent"].as_f64()).collect();
        let mean = diffs.iter().sum::<f64>() / diffs.len().max(1) as f64;
        data.insert("mean_difference_percent".into(), json!(mean));
        let pts: Vec<(f64, f64)> = json_rows.iter().filter_map(|r| Some((r["measured_hz"].as_f64()?, r["predicted_hz"].as_f64()?))).collect();
        let top = pts.iter().fold(1.0f64, |a, p| a.max(p.0).max(p.1)) * 1.05;
        let plot = crate::plot::XyPlot::new(
            "Predicted against measured natural frequencies",
            "Measured (Hz)",
            "Predicted (Hz)",
            vec![
                crate::plot::Series { name: "equality".into(), colour: 7, points: vec![(0.0, 0.0), (top, top)], style: crate::plot::Style::Line },
                crate::plot::Series { name: "modes".into(), colour: 0, points: pts, style: crate::plot::Style::Points },
            ],
        );
        let mut overlays = Vec::new();
        let sys = m.system(Frame::Fixed, 0.0, true);
        for o in &self.receptances {
            let meas = o.frf.load(ctx.spec_path, ctx.limits.file_bytes)?;
            let Some(i) = o.at.index(&m) else { continue };
            let mut pred = Vec::new();
            for &f in &meas.f {
                if f <= 0.0 {
                    continue;
                }
                let h = crate::numerics::receptance(&sys, std::f64::consts::TAU * f, &[i])?;
                pred.push((f, 20.0 * h[0][i].norm().max(1e-300).log10()));
            }
            let label = m.dofs[i].label();
            overlays.push(crate::plot::Plot::Xy(crate::plot::XyPlot::new(
                format!("Point receptance {label}"),
                "Frequency (Hz)",
                "Receptance (dB re 1 m/N)",
                vec![
                    crate::plot::Series { name: "measured".into(), colour: 0, points: meas.f.iter().zip(&meas.h).map(|(f, h)| (*f, 20.0 * h.norm().max(1e-300).log10())).collect(), style: crate::plot::Style::Line },
                    crate::plot::Series { name: "model".into(), colour: 1, points: pred, style: crate::plot::Style::Line },
                ],
            )));
        }
        let mut blocks = vec![Block::Figures { caption: "Predicted against measured frequencies; points on the line agree".into(), plots: vec![crate::plot::Plot::Xy(plot)] }];
        if !overlays.is_empty() {
            blocks.push(Block::Figures { caption: "Measured against predicted point receptances (fixed frame, the spec's damping; cf. figures 5-10 to 5-13)".into(), plots: overlays });
        }
        Ok(Output {
            data,
            blocks: vec![
                Block::Text(format!("Undamped fixed-frame predictions against {} measured natural frequencies; mean difference {} %.", diffs.len(), num::fixed(mean, 2))),
                Block::Table(Table { caption: "Predicted and measured natural frequencies (the layout of thesis Table 5-9)".into(), columns: vec!["Mode".into(), "Predicted (Hz)".into(), "Type".into(), "Measured (Hz)".into(), "Difference (%)".into()], rows }),
            ]
            .into_iter()
            .chain(blocks)
            .collect(),
        })
    }
}
