//! `kind: frame_comparison` — natural frequencies from the fixed frame beside those of the rotating frame at
//! several carrier speeds, with absolute and relative differences per mode type (thesis 3.4, 4.8, 5.2): the
//! frames agree at 0 rpm and, with speed, only the translational modes split.

use super::{Analysis, Block, Output, RunCtx, Table};
use crate::error::Result;
use crate::model::{self, modes, Frame};
use crate::num;
use crate::spec::budget::{self, Cost};
use crate::spec::values::{check_grid, Grid};
use crate::spec::{CheckCtx, S};
use serde::Deserialize;
use serde_json::json;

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

impl Analysis for Spec {
    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let count = 2.0 * self.speeds_rpm.as_ref().map_or(1, |s| s.value.len()) as f64;
        let (bytes, flops) = budget::eigen_cost(count, ctx.dofs());
        Cost { bytes, flops, driver: None, detail: format!("{count:.0} eigenproblems of a {} DOF model", ctx.dofs()) }
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        if let Some(s) = &self.speeds_rpm {
            check_grid(ctx, s, "speeds_rpm", -1e6, 1e6, 100, "rpm")?;
            if s.value.values().iter().any(|v| *v != 0.0) {
                super::modal::check_isotropic(ctx, s, "speeds_rpm")?;
            }
        }
        Ok(())
    }

    fn run(&self, ctx: &RunCtx) -> Result<Output> {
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
        let mut columns = vec!["Mode".to_string(), "Type".into(), "Fixed frame (Hz)".into()];
        for s in &speeds {
            columns.push(format!("Rotating, {} rpm (Hz)", num::short(*s)));
            columns.push("Difference (Hz)".into());
            columns.push("Difference (%)".into());
        }
        let mut rows = Vec::new();
        let mut json_modes = Vec::new();
        let mut max_rel = vec![[0.0f64; 4]; speeds.len()];
        for (i, md) in fixed.iter().enumerate() {
            let mut r = vec![(i + 1).to_string(), md.kind.name().into(), num::fixed(md.frequency_hz, 2)];
            let mut fr = Vec::new();
            for (k, rr) in rot.iter().enumerate() {
                let f = rr[i].frequency_hz;
                let d = f - md.frequency_hz;
                let rel = if md.frequency_hz > 0.0 { d / md.frequency_hz } else { 0.0 };
                let t = md.kind as usize;
                max_rel[k][t] = max_rel[k][t].max(rel.abs());
                r.push(num::fixed(f, 2));
                r.push(num::fixed(d, 3));
                r.push(if md.frequency_hz > 0.0 { num::fixed(100.0 * rel, 4) } else { "—".into() });
                fr.push(json!({"speed_rpm": speeds[k], "frequency_hz": num::json(f), "difference_hz": num::json(d), "relative_difference": num::json(rel)}));
            }
            rows.push(r);
            json_modes.push(json!({"type": md.kind, "fixed_hz": num::json(md.frequency_hz), "rotating": fr}));
        }
        let mut data = serde_json::Map::new();
        data.insert("speeds_rpm".into(), json!(speeds));
        data.insert("modes".into(), json!(json_modes));
        let summary: Vec<String> = speeds
            .iter()
            .zip(&max_rel)
            .map(|(s, mr)| format!("at {} rpm the largest relative difference is {} % (rotational), {} % (translational), {} % (planet)", num::short(*s), num::sig(100.0 * mr[0], 3), num::sig(100.0 * mr[1], 3), num::sig(100.0 * mr[2], 3)))
            .collect();
        data.insert("max_relative_difference".into(), json!(speeds.iter().zip(&max_rel).map(|(s, mr)| json!({"speed_rpm": s, "rotational": mr[0], "translational": mr[1], "planet": mr[2]})).collect::<Vec<_>>()));
        let blocks = vec![
            Block::Text(format!("Fixed frame (eq. 3.23) against the rotating frame (eq. 3.50) with its speed terms; rows are the fixed-frame modes and each rotating-frame frequency is the branch tracked from it by mode shape. By mode type, {}.", summary.join("; "))),
            Block::Table(Table { caption: "Natural frequencies in the fixed and the rotating frame".into(), columns, rows }),
        ];
        Ok(Output { data, blocks })
    }
}
