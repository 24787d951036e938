//! `kind: validation` — predicted modes beside measured natural frequencies (thesis 5.2, Table 5-9): the
//! model's frequencies and mode types, the measured frequency paired with each by mode number or nearest,
//! and the difference |predicted − measured| / measured in %.

use super::{Analysis, Block, Output, RunCtx, Table};
use crate::error::Result;
use crate::model::{self, modes, Frame};
use crate::num;
use crate::spec::{CheckCtx, S};
use serde::Deserialize;
use serde_json::json;

/// One measured frequency, attached to a predicted mode number.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Measured {
    /// Predicted mode (1-based, frequency order).
    pub mode: S<usize>,
    /// Measured frequency, Hz.
    pub hz: S<f64>,
}

/// `validation` parameters.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Measured frequencies by mode.
    pub measured: Vec<Measured>,
}

impl Analysis for Spec {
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
        Ok(())
    }

    fn run(&self, ctx: &RunCtx) -> Result<Output> {
        let m = model::build(ctx.gear()?);
        let (ms, _) = modes::solve(&m, &m.system(Frame::Fixed, 0.0, true), 1e-6)?;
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
        Ok(Output {
            data,
            blocks: vec![
                Block::Figures { caption: "Predicted against measured frequencies; points on the line agree".into(), plots: vec![crate::plot::Plot::Xy(plot)] },
                Block::Text(format!("Fixed-frame predictions against {} measured natural frequencies; mean difference {} %.", diffs.len(), num::fixed(mean, 2))),
                Block::Table(Table { caption: "Predicted and measured natural frequencies (the layout of thesis Table 5-9)".into(), columns: vec!["Mode".into(), "Predicted (Hz)".into(), "Type".into(), "Measured (Hz)".into(), "Difference (%)".into()], rows }),
            ],
        })
    }
}
