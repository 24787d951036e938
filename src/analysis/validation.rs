//! `kind: validation` — predicted modes beside measured natural frequencies (thesis 5.2, Table 5-9): the
//! model's frequencies and mode types, the measured frequency paired with each by mode number or nearest,
//! and the difference |predicted − measured| / measured in %.

use super::{Analysis, Block, Cell, Column, Output, RunCtx, Table};
use crate::error::Result;
use crate::model::{self, Frame};
use crate::num;
use crate::input::{CheckCtx, S};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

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
    pub at: crate::input::values::CoordSpec,
}

/// How measured modes of a file are paired with the predicted ones.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Pairing {
    /// Each measured mode with the nearest predicted frequency not yet taken, closest pairs first.
    Nearest,
    /// By the file's mode numbers.
    Number,
    /// By the MAC of the identified shapes with the model's at the channels' coordinates (each mode once,
    /// highest MAC first, at or above `mac_threshold`, the frequencies within `mac_frequency_window`):
    /// the modes of a `modal_identification` analysis (`identification: <id>`).
    Mac,
}

/// `measured_modes: {file, pairing}`: modes from a UFF file (datasets 55, as test software exports them);
/// or `{identification, pairing: mac}`: the modes a `modal_identification` analysis of this spec
/// identified, paired by their shapes.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModesFile {
    /// The UFF file, relative to the spec.
    #[serde(default)]
    pub file: Option<S<String>>,
    /// Or the id of a `modal_identification` analysis whose channels name their model coordinates, or a
    /// list of them (e.g. one per band).
    #[serde(default)]
    pub identification: Option<S<Ids>>,
    /// `nearest` (default for a file), `number`, or `mac` (default for an identification).
    #[serde(default)]
    pub pairing: Option<S<Pairing>>,
    /// The least MAC of a pair (default 0.8).
    #[serde(default)]
    pub mac_threshold: Option<S<f64>>,
    /// The largest relative frequency difference of a MAC pair (default 0.2).
    #[serde(default)]
    pub mac_frequency_window: Option<S<f64>>,
}

/// One analysis id or several.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum Ids {
    /// One id.
    One(String),
    /// Several.
    Many(Vec<String>),
}

impl Ids {
    fn list(&self) -> Vec<String> {
        match self {
            Ids::One(s) => vec![s.clone()],
            Ids::Many(v) => v.clone(),
        }
    }
}

/// A measured mode paired with a predicted one: (predicted mode, 1-based; measured Hz; MAC if by shape).
type Paired = (usize, f64, Option<f64>);

impl ModesFile {
    fn path(&self, spec_path: &std::path::Path) -> Option<std::path::PathBuf> {
        let base = spec_path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(std::path::Path::new("."));
        self.file.as_ref().map(|f| base.join(&f.value))
    }

    fn pairing(&self) -> Pairing {
        self.pairing.as_ref().map(|p| p.value).unwrap_or(if self.identification.is_some() { Pairing::Mac } else { Pairing::Nearest })
    }

    /// The measured modes paired with the predicted ones (`predicted`: the model's undamped modes).
    pub(crate) fn pairs(&self, ctx: Option<&RunCtx>, spec_path: &std::path::Path, max_bytes: u64, predicted: &[crate::model::modes::Mode]) -> Result<Vec<Paired>> {
        if let Some(id) = &self.identification {
            let ctx = ctx.ok_or_else(|| crate::error::Error::Numerical("the identification runs with the analyses".into()))?;
            // Every identification's modes with their MAC against every predicted mode at its channels.
            let (mut freq, mut mac) = (Vec::new(), Vec::new());
            for name in id.value.list() {
                let a = ctx.peers.analysis(&name).ok_or_else(|| crate::error::Error::Numerical(format!("no analysis `{name}`")))?;
                let found = a.identified_modes(ctx)?;
                let at = |v: &[crate::numerics::C64]| -> Vec<crate::numerics::C64> { found.coordinates.iter().map(|&i| v[i]).collect() };
                let ident: Vec<Vec<crate::numerics::C64>> = found.modes.iter().map(|m| m.2.clone()).collect();
                let model: Vec<Vec<crate::numerics::C64>> = predicted.iter().map(|m| at(&m.shape)).collect();
                mac.extend(super::mac::mac_matrix(&ident, &model, &vec![1.0; found.coordinates.len()]));
                freq.extend(found.modes.iter().map(|m| m.0));
            }
            let thr = self.mac_threshold.as_ref().map_or(0.8, |t| t.value);
            let window = self.mac_frequency_window.as_ref().map_or(0.2, |w| w.value);
            let fmax = predicted.iter().map(|m| m.frequency_hz).fold(0.0, f64::max);
            let pairs = super::modal_identification::pair_by_mac(&mac, thr, |i, j| {
                let (fi, fp) = (freq[i], predicted[j].frequency_hz);
                fp > 1e-6 * fmax.max(1.0) && (fp - fi).abs() <= window * fi
            });
            return Ok(pairs.into_iter().map(|(i, j, v)| (j + 1, freq[i], Some(v))).collect());
        }
        let Some(p) = self.path(spec_path) else { return Ok(Vec::new()) };
        let bytes = crate::recording::read_data_file(&p, max_bytes, "cannot read the modes file")?;
        let modes = crate::recording::uff::read_modes(&p, &bytes)?;
        let predicted: Vec<f64> = predicted.iter().map(|m| m.frequency_hz).collect();
        Ok(match self.pairing() {
            Pairing::Number => modes.iter().filter(|m| (1..=predicted.len()).contains(&m.number)).map(|m| (m.number, m.frequency_hz, None)).collect(),
            Pairing::Nearest | Pairing::Mac => {
                let mut cand: Vec<(f64, usize, usize)> = Vec::new();
                for (mi, m) in modes.iter().enumerate() {
                    for (pi, f) in predicted.iter().enumerate() {
                        cand.push(((f - m.frequency_hz).abs() / m.frequency_hz.max(1e-9), mi, pi));
                    }
                }
                cand.sort_by(|a, b| a.0.total_cmp(&b.0));
                let (mut used_m, mut used_p) = (vec![false; modes.len()], vec![false; predicted.len()]);
                let mut out = Vec::new();
                for (_, mi, pi) in cand {
                    if !used_m[mi] && !used_p[pi] {
                        used_m[mi] = true;
                        used_p[pi] = true;
                        out.push((pi + 1, modes[mi].frequency_hz, None));
                    }
                }
                out
            }
        })
    }

    /// Checks the source of the modes and the pairing.
    pub(crate) fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let field = "measured_modes";
        match (&self.file, &self.identification) {
            (Some(f), Some(_)) => return Err(ctx.error(f, field, "give a UFF `file` of modes or an `identification`, not both", None)),
            (None, None) => return Err(ctx.error(ctx.kind, field, "give a UFF `file` of modes (datasets 55) or the id of a `modal_identification` analysis (`identification`)", None)),
            (Some(f), None) => {
                if let Some(p) = self.pairing.as_ref().filter(|p| p.value == Pairing::Mac) {
                    return Err(ctx.error(p, &format!("{field}.pairing"), "pairing by MAC takes the shapes of a `modal_identification` analysis (`identification: <id>`); a UFF file's modes pair by `nearest` frequency or mode `number`", None));
                }
                crate::input::resolve(ctx.source, f, &format!("{}.{field}.file", ctx.at), false)?;
                let predicted = super::fit::undamped_modes(ctx.gear()?)?;
                self.pairs(None, &ctx.source.path, ctx.limits.file_bytes, &predicted).map_err(|e| e.in_field(|| format!("{}.{field}.file", ctx.at)))?;
            }
            (None, Some(id)) => {
                let ids = id.value.list();
                if ids.is_empty() {
                    return Err(ctx.error(id, &format!("{field}.identification"), "lists no analysis", None));
                }
                if let Some(missing) = ids.iter().find(|i| !ctx.identifications.contains(i)) {
                    return Err(ctx.error(
                        id,
                        &format!("{field}.identification"),
                        format!("no `modal_identification` analysis `{missing}` whose channels all name their model coordinate (`at`)"),
                        Some(if ctx.identifications.is_empty() { "add one, with `at: {body, dir}` on every channel".to_string() } else { format!("such analyses: {}", ctx.identifications.join(", ")) }),
                    ));
                }
                if let Some(p) = self.pairing.as_ref().filter(|p| p.value != Pairing::Mac) {
                    return Err(ctx.error(p, &format!("{field}.pairing"), "identified modes are paired by their shapes: `pairing: mac` (or leave it out)", None));
                }
            }
        }
        if let Some(t) = &self.mac_threshold {
            if !(t.value > 0.0 && t.value <= 1.0) {
                return Err(ctx.error(t, &format!("{field}.mac_threshold"), format!("must be a MAC between 0 and 1, got {}", t.value), None));
            }
        }
        if let Some(w) = &self.mac_frequency_window {
            if !(w.value > 0.0 && w.value.is_finite()) {
                return Err(ctx.error(w, &format!("{field}.mac_frequency_window"), format!("must be a positive fraction (0.2 for 20 %), got {}", w.value), None));
            }
        }
        Ok(())
    }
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

impl Analysis for Spec {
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

    fn run(&self, ctx: &RunCtx) -> Result<Output> {
        let m = model::build(ctx.gear()?);
        let ms = super::fit::undamped_modes(ctx.gear()?)?;
        let pairs: Vec<Paired> = match &self.measured_modes {
            Some(m) => m.pairs(Some(ctx), ctx.spec_path, ctx.limits.file_bytes, &ms)?,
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
        Output::new(&r, present(&r))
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
        Block::Text(format!("Undamped fixed-frame predictions against {measured} measured natural frequencies{}; mean difference {} %.", if by_mac { ", each identified mode paired with the model mode whose shape it matches best at the measured coordinates (MAC)" } else { "" }, num::fixed(r.mean_difference_percent, 2))),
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
