//! `kind: frame_comparison` — natural frequencies from the fixed frame beside those of the rotating frame at
//! several carrier speeds, with absolute and relative differences per mode type (thesis 3.4, 4.8, 5.2): the
//! frames agree at 0 rpm and, with speed, only the translational modes split.

use crate::analysis::{Kind, Block, Cell, Column, RunCtx, Table};
use crate::error::Result;
use crate::model::{self, modes, Frame};
use crate::num;
use crate::input::budget::{self, Cost};
use crate::input::values::{check_grid, Grid};
use crate::input::{CheckCtx, S};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `frame_comparison` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Rotating-frame carrier speeds, rpm (0 is always included first).
    #[serde(default)]
    pub speeds_rpm: Option<S<Grid>>,
    /// Keep the Coriolis term (default true).
    #[serde(default)]
    pub coriolis: Option<bool>,
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let count = 2.0 * self.speeds_rpm.as_ref().map_or(1, |s| s.value.len()) as f64;
        let (bytes, flops) = budget::eigen_cost(count, ctx.dofs());
        Cost { bytes, flops, driver: None, detail: format!("{count:.0} eigenproblems of a {} DOF model", ctx.dofs()) }
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        if let Some(s) = &self.speeds_rpm {
            check_grid(ctx, s, "speeds_rpm", -1e6, 1e6, 100, "rpm")?;
            if s.value.values().iter().any(|v| *v != 0.0) {
                crate::analysis::common::check_isotropic(ctx, s, "speeds_rpm")?;
            }
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        self.solve(ctx)
    }
}

/// Fixed- and rotating-frame natural frequencies, mode by mode.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The rotating-frame carrier speeds, rpm (0 first).
    pub speeds_rpm: Vec<f64>,
    /// The fixed-frame modes in order of frequency, each with its tracked rotating-frame branch.
    pub modes: Vec<ComparedMode>,
    /// The largest |relative difference| per mode type, at each speed.
    pub max_relative_difference: Vec<MaxDifference>,
}

/// One fixed-frame mode and its rotating-frame branch.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ComparedMode {
    /// Its Lin & Parker type.
    #[serde(rename = "type")]
    pub kind: modes::ModeType,
    /// Its fixed-frame natural frequency, Hz.
    pub fixed_hz: Option<f64>,
    /// Its rotating-frame frequency at each speed.
    pub rotating: Vec<RotatingFrequency>,
}

/// A rotating-frame frequency at one speed.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RotatingFrequency {
    /// Carrier speed, rpm.
    pub speed_rpm: f64,
    /// Rotating-frame natural frequency, Hz.
    pub frequency_hz: Option<f64>,
    /// Rotating minus fixed frequency, Hz.
    pub difference_hz: Option<f64>,
    /// The difference over the fixed frequency (null for a rigid-body mode at 0 Hz).
    pub relative_difference: Option<f64>,
}

/// The largest |relative difference| of each mode type at one speed.
#[derive(Debug, Serialize, JsonSchema)]
pub struct MaxDifference {
    /// Carrier speed, rpm.
    pub speed_rpm: f64,
    /// Over the rotational modes.
    pub rotational: f64,
    /// Over the translational modes.
    pub translational: f64,
    /// Over the planet modes.
    pub planet: f64,
}

impl Spec {
    fn solve(&self, ctx: &RunCtx) -> Result<Results> {
        let m = model::build(ctx.gear()?);
        let mut speeds = vec![0.0];
        if let Some(s) = &self.speeds_rpm {
            speeds.extend(s.value.values().into_iter().filter(|v| *v != 0.0));
        }
        let coriolis = self.coriolis.unwrap_or(true);
        let (fixed, _) = modes::solve(&m, &m.system(Frame::Fixed, 0.0, true), modes::MULTIPLICITY_REL_TOL)?;
        // Track the rotating-frame branches from the fixed-frame modes so each row is one physical mode.
        let mut rot = modes::sweep(&m, Frame::Rotating, &speeds, coriolis, 25.0, &|| {})?;
        let f0: Vec<f64> = fixed.iter().map(|x| x.frequency_hz).collect();
        for r in rot.iter_mut() {
            *r = modes::track(&fixed, &f0, std::mem::take(r));
        }
        // At 0 rpm the two frames are the same equations: the tracked order matches by construction.
        let mut max_rel = vec![[0.0f64; 4]; speeds.len()];
        let mut out = Vec::new();
        for (i, md) in fixed.iter().enumerate() {
            let mut rotating = Vec::new();
            for (k, rr) in rot.iter().enumerate() {
                let f = rr[i].frequency_hz;
                let d = f - md.frequency_hz;
                let rel = (md.frequency_hz > 0.0).then(|| d / md.frequency_hz);
                let t = md.kind as usize;
                max_rel[k][t] = max_rel[k][t].max(rel.unwrap_or(0.0).abs());
                rotating.push(RotatingFrequency { speed_rpm: speeds[k], frequency_hz: num::json(f), difference_hz: num::json(d), relative_difference: rel.and_then(num::json) });
            }
            out.push(ComparedMode { kind: md.kind, fixed_hz: num::json(md.frequency_hz), rotating });
        }
        let max_relative_difference = speeds.iter().zip(&max_rel).map(|(s, mr)| MaxDifference { speed_rpm: *s, rotational: mr[0], translational: mr[1], planet: mr[2] }).collect();
        Ok(Results { speeds_rpm: speeds, modes: out, max_relative_difference })
    }
}

/// The text with the largest differences per mode type, and the table.
pub fn present(r: &Results) -> Vec<Block> {
    let at = |v: Option<f64>| v.unwrap_or(f64::NAN);
    let mut columns = vec![Column::new("Mode"), Column::new("Type"), Column::keyed("Fixed frame (Hz)", "fixed_hz")];
    for s in &r.speeds_rpm {
        let k = num::short(*s).replace('-', "minus_").replace('.', "_");
        columns.push(Column::keyed(format!("Rotating, {} rpm (Hz)", num::short(*s)), &format!("rotating_{k}_rpm_hz")));
        columns.push(Column::keyed("Difference (Hz)", &format!("difference_{k}_rpm_hz")));
        columns.push(Column::keyed("Difference (%)", &format!("difference_{k}_rpm_percent")));
    }
    let rows = r
        .modes
        .iter()
        .enumerate()
        .map(|(i, md)| {
            let mut row = vec![Cell::int(i + 1), Cell::text(md.kind.name()), Cell::fixed(at(md.fixed_hz), 2)];
            for f in &md.rotating {
                row.push(Cell::fixed(at(f.frequency_hz), 2));
                row.push(Cell::fixed(at(f.difference_hz), 3));
                row.push(Cell::fixed(f.relative_difference.map_or(f64::NAN, |x| 100.0 * x), 4));
            }
            row
        })
        .collect();
    let summary: Vec<String> = r
        .max_relative_difference
        .iter()
        .map(|m| format!("at {} rpm the largest relative difference is {} % (rotational), {} % (translational), {} % (planet)", num::short(m.speed_rpm), num::sig(100.0 * m.rotational, 3), num::sig(100.0 * m.translational, 3), num::sig(100.0 * m.planet, 3)))
        .collect();
    vec![
        Block::Text(format!("Fixed frame (eq. 3.23) against the rotating frame (eq. 3.50) with its speed terms; rows are the fixed-frame modes and each rotating-frame frequency is the branch tracked from it by mode shape. By mode type, {}.", summary.join("; "))),
        Block::Table(Table::new("Natural frequencies in the fixed and the rotating frame", columns, rows)),
    ]
}
