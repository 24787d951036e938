//! `kind: validation` — predicted modes beside measured natural frequencies (thesis 5.2, Table 5-9): the
//! model's frequencies and mode types, the measured frequency paired with each by mode number or nearest,
//! and the difference |predicted − measured| / measured in %.

use crate::analysis::{Kind, Block, Cell, Column, RunCtx, Table};
use crate::error::Result;
use crate::model::{self, Frame};
use crate::num;
use crate::input::{CheckCtx, S};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use crate::analysis::identification::common::ModesFile;
use crate::analysis::identification::common::Paired;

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
    pub frf: crate::analysis::common::measured_frf::FrfFile,
    /// The coordinate it was measured at (point receptance).
    pub at: crate::input::values::CoordSpec,
}

/// `validation` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Measured frequencies by mode.
    #[serde(default)]
    pub measured: Vec<Measured>,
    /// Or measured modes from a UFF file (datasets 55).
    #[serde(default)]
    pub measured_modes: Option<ModesFile>,
    /// Measured receptances overlaid on the model's (fixed frame, the spec's damping).
    #[serde(default)]
    pub receptances: Vec<Overlay>,
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn inputs(&self, spec_path: &std::path::Path) -> Vec<std::path::PathBuf> {
        let mut v: Vec<std::path::PathBuf> = self.receptances.iter().filter_map(|o| o.frf.path(spec_path)).collect();
        v.extend(self.measured_modes.as_ref().and_then(|m| m.path(spec_path)));
        v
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
        match (&self.measured_modes, self.measured.is_empty()) {
            (Some(m), false) => return Err(ctx.error(m.file.as_ref().unwrap_or(ctx.kind), "measured_modes", "give `measured` or `measured_modes`, not both", None)),
            (None, true) => return Err(ctx.error(ctx.kind, "measured", "give the measured frequencies (`measured: [{mode, hz}]`), a UFF file of modes (`measured_modes: {file}`) or identified modes (`measured_modes: {identification: <id>}`)", None)),
            (Some(m), true) => m.check(ctx)?,
            (None, false) => {}
        }
        for (i, o) in self.receptances.iter().enumerate() {
            o.frf.check(ctx, &format!("receptances[{i}].frf"))?;
            o.at.resolve(ctx, &model::build(ctx.gear()?), &format!("receptances[{i}].at"))?;
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let m = model::build(ctx.gear()?);
        let ms = crate::model::modes::undamped_modes(ctx.gear()?)?;
        let pairs: Vec<Paired> = match &self.measured_modes {
            Some(m) => m.pairs(Some(ctx), |p| Ok(ctx.files.modes(p)?.to_vec()), ctx.spec_path, &ms)?,
            None => self.measured.iter().map(|x| (x.mode.value, x.hz.value, None)).collect(),
        };
        let rows: Vec<Row> = ms
            .iter()
            .enumerate()
            .map(|(i, md)| {
                let p = pairs.iter().find(|x| x.0 == i + 1);
                let meas = p.map(|x| x.1);
                Row { mode: i + 1, predicted_hz: md.frequency_hz, kind: md.kind, measured_hz: meas, difference_percent: meas.map(|x| 100.0 * (md.frequency_hz - x).abs() / x), mac: p.and_then(|x| x.2) }
            })
            .collect();
        let diffs: Vec<f64> = rows.iter().filter_map(|r| r.difference_percent).collect();
        let mean = diffs.iter().sum::<f64>() / diffs.len().max(1) as f64;
        let mut receptances = Vec::new();
        let sys = m.system(Frame::Fixed, 0.0, true);
        for o in &self.receptances {
            let meas = o.frf.load(ctx)?;
            let Some(i) = o.at.index(&m) else { continue };
            let db = |h: crate::numerics::C64| 20.0 * h.norm().max(1e-300).log10();
            let model_db = meas
                .f
                .iter()
                .map(|&f| if f > 0.0 { crate::numerics::receptance(&sys, std::f64::consts::TAU * f, &[i]).map(|h| Some(db(h[0][i]))) } else { Ok(None) })
                .collect::<Result<_>>()?;
            receptances.push(Overlaid { coordinate: m.dofs[i].label(), frequencies_hz: meas.f.clone(), measured_db: meas.h.iter().map(|h| db(*h)).collect(), model_db });
        }
        let r = Results { rows, mean_difference_percent: mean, receptances };
        Ok(r)
    }
}

/// Predicted against measured natural frequencies and receptances.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// One row per predicted mode.
    pub rows: Vec<Row>,
    /// The mean |difference| over the measured modes, %.
    pub mean_difference_percent: f64,
    /// The measured receptances beside the model's.
    pub receptances: Vec<Overlaid>,
}

/// One predicted mode and the frequency measured for it.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Row {
    /// Mode number.
    pub mode: usize,
    /// Predicted (undamped, fixed frame), Hz.
    pub predicted_hz: f64,
    /// Its type.
    #[serde(rename = "type")]
    pub kind: crate::model::modes::ModeType,
    /// Measured, Hz.
    pub measured_hz: Option<f64>,
    /// |predicted − measured|/measured, %.
    pub difference_percent: Option<f64>,
    /// The MAC of the pair, where the modes were paired by shape.
    pub mac: Option<f64>,
}

/// A measured point receptance and the model's at the same frequencies.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Overlaid {
    /// `body.dir`.
    pub coordinate: String,
    /// The measured frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Measured magnitude, dB re 1 m/N.
    pub measured_db: Vec<f64>,
    /// The model's magnitude, dB re 1 m/N (null at 0 Hz).
    pub model_db: Vec<Option<f64>>,
}

/// The text, the table (Table 5-9's layout) and the figures.
pub fn present(r: &Results) -> Vec<Block> {
    let by_mac = r.rows.iter().any(|x| x.mac.is_some());
    let rows = r
        .rows
        .iter()
        .map(|x| {
            let mut c = vec![Cell::int(x.mode), Cell::fixed(x.predicted_hz, 2), Cell::text(x.kind.name()), x.measured_hz.map_or_else(|| Cell::missing("—"), |v| Cell::fixed(v, 2)), x.difference_percent.map_or_else(|| Cell::missing(""), |d| Cell::fixed(d, 2))];
            if by_mac {
                c.push(x.mac.map_or_else(|| Cell::missing(""), |v| Cell::fixed(v, 3)));
            }
            c
        })
        .collect();
    let pts: Vec<(f64, f64)> = r.rows.iter().filter_map(|x| Some((x.measured_hz?, x.predicted_hz))).collect();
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
    let overlays: Vec<crate::plot::Plot> = r
        .receptances
        .iter()
        .map(|o| {
            crate::plot::Plot::Xy(crate::plot::XyPlot::new(
                format!("Point receptance {}", o.coordinate),
                "Frequency (Hz)",
                "Receptance (dB re 1 m/N)",
                vec![
                    crate::plot::Series { name: "measured".into(), colour: 0, points: o.frequencies_hz.iter().copied().zip(o.measured_db.iter().copied()).collect(), style: crate::plot::Style::Line },
                    crate::plot::Series { name: "model".into(), colour: 1, points: o.frequencies_hz.iter().zip(&o.model_db).filter_map(|(f, d)| Some((*f, (*d)?))).collect(), style: crate::plot::Style::Line },
                ],
            ))
        })
        .collect();
    let measured = r.rows.iter().filter(|x| x.difference_percent.is_some()).count();
    let mut blocks = vec![
        Block::Text(format!("Undamped fixed-frame predictions against {measured} measured natural frequencies{}; mean difference {} %.{}", if by_mac { ", each identified mode paired with the model mode whose shape it matches best at the measured coordinates (MAC)" } else { "" }, num::fixed(r.mean_difference_percent, 2), if by_mac { " Both sides are undamped natural frequencies: the model's from its mass and stiffness, an identified mode's |λ|/2π (its damped frequency Im λ/2π is lower by the factor √(1 − ζ²))." } else { "" })),
        Block::Table(Table::new("Predicted and measured natural frequencies (the layout of thesis Table 5-9)", {
            let mut cols = vec!["Mode".into(), Column::keyed("Predicted (Hz)", "predicted_hz"), "Type".into(), Column::keyed("Measured (Hz)", "measured_hz"), "Difference (%)".into()];
            if by_mac {
                cols.push(Column::keyed("MAC (–)", "mac"));
            }
            cols
        }, rows)),
        Block::Figures { caption: "Predicted against measured frequencies; points on the line agree".into(), plots: vec![crate::plot::Plot::Xy(plot)] },
    ];
    if !overlays.is_empty() {
        blocks.push(Block::Figures { caption: "Measured against predicted point receptances (fixed frame, the spec's damping; cf. figures 5-10 to 5-13)".into(), plots: overlays });
    }
    blocks
}
