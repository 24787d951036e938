//! `kind: damping_vs_speed` — the modal damping ratio ζ = −Re(s)/|s| (eq. 4.24) of every mode at several
//! carrier speeds in the rotating frame (thesis 4.7.1, figure 4-14). Modes are tracked across speed, so
//! "mode m" is the same physical mode in every column.

use super::{Analysis, Block, Output, RunCtx, Table};
use crate::error::Result;
use crate::model::{self, modes, Frame};
use crate::num;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::spec::budget::{self, Cost};
use crate::spec::values::{check_grid, Grid};
use crate::spec::{CheckCtx, S};
use serde::Deserialize;
use serde_json::json;

/// `damping_vs_speed` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Carrier speeds, rpm (the first is the reference, normally 0).
    pub speeds_rpm: S<Grid>,
    /// Keep the Coriolis term (default true).
    #[serde(default)]
    pub coriolis: Option<bool>,
}

impl Analysis for Spec {
    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let count = budget::refined_count(&self.speeds_rpm.value.values(), 25.0);
        let (bytes, flops) = budget::eigen_cost(count, ctx.dofs());
        Cost::of(&self.speeds_rpm, "speeds_rpm", bytes, flops, format!("{count:.0} speeds (tracked in steps of 25 rpm) of a {} DOF model", ctx.dofs()))
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        check_grid(ctx, &self.speeds_rpm, "speeds_rpm", -1e6, 1e6, 1000, "rpm")?;
        super::modal::check_isotropic(ctx, &self.speeds_rpm, "speeds_rpm")?;
        Ok(())
    }

    fn run(&self, ctx: &RunCtx) -> Result<Output> {
        let m = model::build(ctx.gear()?);
        let speeds = self.speeds_rpm.value.values();
        let coriolis = self.coriolis.unwrap_or(true);
        let tracked = modes::sweep(&m, Frame::Rotating, &speeds, coriolis, 25.0, &|| {})?;
        let stab: Vec<Vec<modes::Stability>> = tracked.iter().map(|ms| modes::stabilities(ms)).collect();
        let first = &tracked[0];
        let mut order: Vec<usize> = (0..first.len()).collect();
        order.sort_by(|&a, &b| first[a].frequency_hz.total_cmp(&first[b].frequency_hz).then(first[b].damping_ratio.total_cmp(&first[a].damping_ratio)));
        let zeta = |s: usize, b: usize| tracked[s][b].damping_ratio;
        let mut data = serde_json::Map::new();
        data.insert("frame".into(), json!("rotating"));
        data.insert("speeds_rpm".into(), json!(speeds));
        data.insert(
            "modes".into(),
            json!(order
                .iter()
                .map(|&b| json!({
                    "frequency_hz_at_0": num::json(first[b].frequency_hz),
                    "type": first[b].kind,
                    "frequencies_hz": (0..speeds.len()).map(|s| num::json(tracked[s][b].frequency_hz)).collect::<Vec<_>>(),
                    "damping_ratio": (0..speeds.len()).map(|s| num::json(zeta(s, b))).collect::<Vec<_>>(),
                    "stability": (0..speeds.len()).map(|s| stab[s][b]).collect::<Vec<_>>(),
                }))
                .collect::<Vec<_>>()),
        );
        let mut columns = vec!["Mode".to_string(), format!("Frequency at {} rpm (Hz)", num::short(speeds[0])), "Type".into()];
        columns.extend(speeds.iter().map(|s| format!("ζ at {} rpm (–)", num::short(*s))));
        let rows = order
            .iter()
            .enumerate()
            .map(|(i, &b)| {
                let mut r = vec![(i + 1).to_string(), num::fixed(first[b].frequency_hz, 2), first[b].kind.name().into()];
                for (s, ms) in tracked.iter().enumerate() {
                    let md = &ms[b];
                    r.push(match stab[s][b] {
                        st @ (modes::Stability::RigidBody | modes::Stability::Divergence) if md.real_pair => st.word().into(),
                        _ => num::fixed(md.damping_ratio, 5),
                    });
                }
                r
            })
            .collect();
        let series = (0..speeds.len())
            .map(|s| Series {
                name: format!("{} rpm", num::short(speeds[s])),
                colour: s,
                points: order.iter().enumerate().filter(|(_, &b)| !tracked[s][b].real_pair).map(|(i, &b)| ((i + 1) as f64, zeta(s, b))).collect(),
                style: Style::LinePoints,
            })
            .collect();
        let blocks = vec![
            Block::Text("Modal damping ratios ζ = −Re(s)/|s| (eq. 4.24) from the rotating-frame state-space poles; modes are numbered by frequency at the first speed and tracked across speed by their shapes. A real pole pair has no damping ratio to show where it is a rigid-body pole (|s| below 1e-6 of the largest pole) or a divergence (a positive real pole, see the pole map); the same classification is used by every analysis of the report.".into()),
            Block::Table(Table { caption: "Modal damping ratio of every mode against carrier speed".into(), columns, rows }),
            Block::Figures { caption: "Modal damping ratio against mode number, one line per carrier speed (cf. thesis figure 4-14)".into(), plots: vec![Plot::Xy(XyPlot::new("Modal damping ratio against carrier speed", "Mode number", "Damping ratio ζ (–)", series))] },
        ];
        Ok(Output { data, blocks })
    }
}
