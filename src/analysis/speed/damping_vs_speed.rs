//! `kind: damping_vs_speed` — the modal damping ratio ζ = −Re(s)/|s| (eq. 4.24) of every mode at several
//! carrier speeds in the rotating frame (thesis 4.7.1, figure 4-14). Modes are tracked across speed, so
//! "mode m" is the same physical mode in every column. On a train the speeds are its input speeds, every
//! planetary stage in its own carrier frame.

use crate::analysis::{Kind, Block, Cell, Column, Datum, RunCtx, Table, Tidy};
use crate::error::Result;
use crate::model::{self, modes, Frame};
use crate::num;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::input::budget::{self, Cost};
use crate::input::values::{check_grid, Grid, OperatingPoint};
use crate::input::{CheckCtx, S};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `damping_vs_speed` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Carrier speeds (a train: input speeds), rpm (the first is the reference, normally 0).
    pub speeds_rpm: S<Grid>,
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
        let count = budget::refined_count(&self.speeds_rpm.value.values(), 25.0);
        let (bytes, flops) = budget::eigen_cost(count, ctx.dofs());
        Cost::of(&self.speeds_rpm, "speeds_rpm", bytes, flops, format!("{count:.0} speeds (tracked in steps of 25 rpm) of a {} DOF model", ctx.dofs()))
    }

    fn needs_gear(&self) -> bool {
        false
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        if ctx.train().is_err() {
            ctx.gear()?;
        }
        check_grid(ctx, &self.speeds_rpm, "speeds_rpm", -1e6, 1e6, 1000, "rpm")?;
        crate::analysis::common::check_isotropic(ctx, &self.speeds_rpm, "speeds_rpm")?;
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        self.solve(ctx)
    }
}

/// The damping ratio of every mode at every speed.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The frame (always the rotating frame), the speeds and the Coriolis switch.
    #[serde(flatten)]
    pub at: OperatingPoint,
    /// The modes, in order of frequency at the first speed, each tracked across speed.
    pub modes: Vec<TrackedMode>,
    /// On a train: its input member, whose speeds `speeds_rpm` are.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub input: Option<String>,
}

/// One mode tracked across speed.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TrackedMode {
    /// Its natural frequency at the first speed, Hz.
    pub frequency_hz_at_0: Option<f64>,
    /// Its Lin & Parker type at the first speed.
    #[serde(rename = "type")]
    pub kind: modes::ModeType,
    /// On a train: the stage a translational or planet mode is confined to.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stage: Option<String>,
    /// Its natural frequency at each speed, Hz.
    pub frequencies_hz: Vec<Option<f64>>,
    /// Its damping ratio ζ = −Re(s)/|s| at each speed.
    pub damping_ratio: Vec<Option<f64>>,
    /// How its pole behaves at each speed.
    pub stability: Vec<modes::Stability>,
    /// Whether its pole pair is real at each speed (no oscillation, so no damping ratio to show).
    pub real_pole: Vec<bool>,
}

impl Spec {
    fn solve(&self, ctx: &RunCtx) -> Result<Results> {
        let train = ctx.train().ok().map(|p| (p, crate::model::train::build(p)));
        let m = match &train {
            Some((_, t)) => t.model.clone(),
            None => model::build(ctx.gear()?),
        };
        let speeds = self.speeds_rpm.value.values();
        let coriolis = self.coriolis.unwrap_or(true);
        let tracked = modes::sweep(&m, Frame::Rotating, &speeds, coriolis, 25.0, &|| {})?;
        // A train's types (and stages) from the shapes at the first speed.
        let types: Vec<(modes::ModeType, Option<String>)> = match &train {
            Some((p, t)) => {
                let (solved, _) = modes::solve(&t.model, &t.system(num::rad_s(speeds[0]), coriolis), modes::MULTIPLICITY_REL_TOL)?;
                let f0: Vec<f64> = tracked[0].iter().map(|b| b.frequency_hz).collect();
                crate::model::train::energy::types_by_frequency(t, p, &solved, &f0).into_iter().map(|(k, s)| (k, s.map(|s| p.stages[s].name.clone()))).collect()
            }
            None => tracked[0].iter().map(|b| (b.kind, None)).collect(),
        };
        let stab: Vec<Vec<modes::Stability>> = tracked.iter().map(|ms| modes::stabilities(ms)).collect();
        let first = &tracked[0];
        let mut order: Vec<usize> = (0..first.len()).collect();
        order.sort_by(|&a, &b| first[a].frequency_hz.total_cmp(&first[b].frequency_hz).then(first[b].damping_ratio.total_cmp(&first[a].damping_ratio)));
        let modes = order
            .iter()
            .map(|&b| TrackedMode {
                frequency_hz_at_0: num::json(first[b].frequency_hz),
                kind: types[b].0,
                stage: types[b].1.clone(),
                frequencies_hz: tracked.iter().map(|ms| num::json(ms[b].frequency_hz)).collect(),
                damping_ratio: tracked.iter().map(|ms| num::json(ms[b].damping_ratio)).collect(),
                stability: stab.iter().map(|st| st[b]).collect(),
                real_pole: tracked.iter().map(|ms| ms[b].real_pair).collect(),
            })
            .collect();
        let input = train.map(|(p, _)| p.member_name(p.input));
        Ok(Results { at: OperatingPoint { frame: Frame::Rotating, coriolis, speeds_rpm: speeds }, modes, input })
    }
}

/// The text, the mode × speed table (in long form as data) and the figure.
pub fn present(r: &Results) -> Vec<Block> {
    let speeds = &r.at.speeds_rpm;
    let at = |v: Option<f64>| v.unwrap_or(f64::NAN);
    let speed = if r.input.is_some() { "input" } else { "carrier" };
    let type_name = |md: &TrackedMode| match &md.stage {
        Some(s) => format!("{} ({s})", md.kind.name()),
        None => md.kind.name().to_string(),
    };
    let mut columns = vec![Column::keyed("Mode", "mode"), Column::keyed(format!("Frequency at {} rpm (Hz)", num::short(speeds[0])), "frequency_hz_at_first_speed"), Column::keyed("Type", "type")];
    columns.extend(speeds.iter().map(|s| Column::new(format!("ζ at {} rpm (–)", num::short(*s)))));
    let shown = |md: &TrackedMode, s: usize| match md.stability[s] {
        st @ (modes::Stability::RigidBody | modes::Stability::Divergence) if md.real_pole[s] => Cell::missing(st.word()),
        _ => Cell::fixed(at(md.damping_ratio[s]), 5),
    };
    let rows = r
        .modes
        .iter()
        .enumerate()
        .map(|(i, md)| {
            let mut row = vec![Cell::int(i + 1), Cell::fixed(at(md.frequency_hz_at_0), 2), Cell::text(type_name(md))];
            row.extend((0..speeds.len()).map(|s| shown(md, s)));
            row
        })
        .collect();
    let train = r.input.is_some();
    let mut tidy_columns = ["mode", "type", "speed_rpm", "frequency_hz", "damping_ratio", "stability"].map(String::from).to_vec();
    if train {
        tidy_columns.push("stage".into());
    }
    let tidy = Tidy {
        columns: tidy_columns,
        rows: r
            .modes
            .iter()
            .enumerate()
            .flat_map(|(i, md)| {
                speeds.iter().enumerate().map(move |(s, &rpm)| {
                    let mut row = vec![
                        Datum::Num((i + 1) as f64),
                        Datum::Text(md.kind.name().into()),
                        Datum::Num(rpm),
                        Datum::Num(at(md.frequencies_hz[s])),
                        shown(md, s).data.into_iter().next().unwrap_or(Datum::Missing),
                        Datum::Text(md.stability[s].word().into()),
                    ];
                    if train {
                        row.push(md.stage.as_ref().map_or(Datum::Missing, |st| Datum::Text(st.clone())));
                    }
                    row
                })
            })
            .collect(),
    };
    let series = (0..speeds.len())
        .map(|s| Series {
            name: format!("{} rpm", num::short(speeds[s])),
            colour: s,
            points: r.modes.iter().enumerate().filter(|(_, md)| !md.real_pole[s]).map(|(i, md)| ((i + 1) as f64, at(md.damping_ratio[s]))).collect(),
            style: Style::Points,
        })
        .collect();
    // Modes are discrete: whole-number ticks and markers only (a line between mode 3 and mode 4 means nothing).
    let chart = XyPlot { x_integer: true, ..XyPlot::new(format!("Modal damping ratio of each mode at each {speed} speed"), "Mode number (–)", "Damping ratio ζ (–)", series) };
    vec![
        Block::Text("Modal damping ratios ζ = −Re(s)/|s| (eq. 4.24) from the rotating-frame state-space poles; modes are numbered by frequency at the first speed and tracked across speed by their shapes. A real pole pair has no damping ratio to show where it is a rigid-body pole (|s| below 1e-6 of the largest pole) or a divergence (a positive real pole, see the pole map); the same classification is used by every analysis of the report.".into()),
        Block::Table(Table::new(format!("Modal damping ratio of every mode against {speed} speed"), columns, rows).with_tidy(tidy)),
        Block::Figures { caption: format!("Modal damping ratio against mode number, one marker colour per {speed} speed (cf. thesis figure 4-14)"), plots: vec![Plot::Xy(chart)] },
    ]
}
