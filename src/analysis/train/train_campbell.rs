//! `kind: train_campbell` — the Campbell diagram of a gear train over its input speed: every branch
//! tracked (each planetary stage at its own carrier speed), every mesh's harmonics and every member's
//! rotation as excitation lines named by stage, where they cross a branch, and the resonance risk over the
//! operating range: for each excitation line the nearest branch and its frequency margin.

use crate::analysis::common::type_colour;
use crate::analysis::{Block, Cell, Column, Kind, RunCtx, Table};
use crate::error::Result;
use crate::input::budget::{self, Cost};
use crate::input::values::{check_grid, Grid};
use crate::input::{CheckCtx, S};
use crate::model::modes::{self, ModeType};
use crate::model::train::{self, energy};
use crate::model::Frame;
use crate::num;
use crate::plot::{Band, Mark, Plot, RefLine, Series, Style, XyPlot};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

use super::common::Line;

/// `train_campbell` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Input speeds, rpm: a list or `{from, to, points}`.
    pub speeds_rpm: S<Grid>,
    /// The largest tracking step, rpm (default a 400th of the range).
    #[serde(default)]
    pub max_step_rpm: Option<S<f64>>,
    /// Keep the Coriolis terms (default true).
    #[serde(default)]
    pub coriolis: Option<bool>,
    /// Mesh harmonics drawn for every mesh (default [1, 2, 3]).
    #[serde(default)]
    pub mesh_harmonics: Option<S<Vec<f64>>>,
    /// Draw each member speed's 1× line (default true).
    #[serde(default)]
    pub rotations: Option<bool>,
    /// The input speeds the train runs at in service, `[low, high]` rpm: shaded, and the resonance risk
    /// is judged there.
    #[serde(default)]
    pub operating_range_rpm: Option<S<[f64; 2]>>,
    /// The frequency margin, %, under which an excitation line is a resonance risk (default 10).
    #[serde(default)]
    pub margin_pct: Option<S<f64>>,
    /// The highest frequency of the diagram, Hz (default the highest branch).
    #[serde(default)]
    pub max_frequency_hz: Option<S<f64>>,
}

impl Spec {
    fn grid(&self) -> Vec<f64> {
        self.speeds_rpm.value.values()
    }
    fn step(&self) -> f64 {
        let g = self.grid();
        let span = g.iter().copied().fold(f64::NEG_INFINITY, f64::max) - g.iter().copied().fold(f64::INFINITY, f64::min);
        self.max_step_rpm.as_ref().map_or((span / 400.0).max(1e-6), |s| s.value)
    }
    fn harmonics(&self) -> Vec<f64> {
        self.mesh_harmonics.as_ref().map_or(vec![1.0, 2.0, 3.0], |h| h.value.clone())
    }
}

/// One branch.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Branch {
    /// Its type at the first speed.
    #[serde(rename = "type")]
    pub kind: ModeType,
    /// The stage a confined branch lives in.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stage: Option<String>,
    /// Its frequency at each speed, Hz.
    pub frequencies_hz: Vec<Option<f64>>,
}

/// Where an excitation line crosses a branch.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Crossing {
    /// The line's name.
    pub excitation: String,
    /// The branch (0-based).
    pub branch: usize,
    /// Input speed, rpm.
    pub speed_rpm: f64,
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// Whether it lies in the operating range (null without one).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub in_operating_range: Option<bool>,
}

/// The resonance margin of one excitation line over the operating range.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Margin {
    /// The line's name.
    pub excitation: String,
    /// The nearest branch (0-based).
    pub branch: usize,
    /// The smallest |f_line − f_branch|/f_branch over the operating range, %.
    pub margin_pct: f64,
    /// The input speed where it is smallest, rpm.
    pub speed_rpm: f64,
    /// Whether the margin is under the risk threshold.
    pub risk: bool,
}

/// A train's Campbell diagram.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// Input speeds, rpm.
    pub speeds_rpm: Vec<f64>,
    /// Whether the Coriolis terms are kept.
    pub coriolis: bool,
    /// The largest tracking step, rpm.
    pub max_step_rpm: f64,
    /// Every branch.
    pub branches: Vec<Branch>,
    /// The excitation lines.
    pub excitations: Vec<Line>,
    /// Every crossing of a line and a branch it can excite (a stage's mesh does not excite a mode confined
    /// to another stage).
    pub crossings: Vec<Crossing>,
    /// The operating range, rpm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub operating_range_rpm: Option<[f64; 2]>,
    /// The risk threshold, %.
    pub margin_threshold_pct: f64,
    /// Each excitation line's margin over the operating range to the branches it can excite (empty without
    /// one).
    pub margins: Vec<Margin>,
    /// The diagram's highest frequency, Hz.
    pub max_frequency_hz: f64,
}

impl Kind for Spec {
    type Results = Results;

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let t = ctx.train()?;
        check_grid(ctx, &self.speeds_rpm, "speeds_rpm", -1e6, 1e6, 200_000, "rpm")?;
        let probe = S { value: self.grid().iter().copied().fold(0.0f64, |a, b| a.max(b.abs())), referenced: self.speeds_rpm.referenced, defined: self.speeds_rpm.defined };
        super::common::check_speed(ctx, t, &probe, "speeds_rpm")?;
        if let Some(s) = &self.max_step_rpm {
            if !(s.value > 0.0 && s.value.is_finite()) {
                return Err(ctx.error(s, "max_step_rpm", "must be a positive speed step in rpm", None));
            }
        }
        if let Some(h) = &self.mesh_harmonics {
            if let Some(x) = h.value.iter().find(|x| !(x.is_finite() && **x > 0.0 && **x <= 1000.0)) {
                return Err(ctx.error(h, "mesh_harmonics", format!("harmonic orders are positive numbers up to 1000, got {x}"), None));
            }
            if h.value.len() > 50 {
                return Err(ctx.error(h, "mesh_harmonics", "at most 50 harmonics", None));
            }
        }
        if let Some(o) = &self.operating_range_rpm {
            let g = self.grid();
            let (lo, hi) = (g.iter().copied().fold(f64::INFINITY, f64::min), g.iter().copied().fold(f64::NEG_INFINITY, f64::max));
            if !(o.value[0].is_finite() && o.value[1].is_finite() && o.value[0] < o.value[1]) || o.value[0] < lo || o.value[1] > hi {
                return Err(ctx.error(o, "operating_range_rpm", format!("must be [low, high] rpm inside the swept {}–{} rpm", num::short(lo), num::short(hi)), None));
            }
        }
        if let Some(m) = &self.margin_pct {
            if !(m.value > 0.0 && m.value < 100.0) {
                return Err(ctx.error(m, "margin_pct", format!("must be between 0 and 100 %, got {}", m.value), None));
            }
        }
        if let Some(f) = &self.max_frequency_hz {
            if !(f.value > 0.0 && f.value.is_finite()) {
                return Err(ctx.error(f, "max_frequency_hz", "must be a positive frequency", None));
            }
        }
        Ok(())
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let count = budget::refined_count(&self.grid(), self.step());
        let (_, flops) = budget::eigen_cost(count, ctx.dofs());
        // The sweep keeps no shapes between its segments' joins: per speed its n tracked modes (≈ 100 bytes
        // each), the branches' frequencies and the figure's points, ≈ 400·n bytes with the report (the
        // NREL train's 10,000 speeds measured at 175 MB peak, estimated 240 MB).
        let bytes = 400.0 * count * ctx.dofs() as f64 + 64.0e6;
        Cost::of(&self.speeds_rpm, "speeds_rpm", bytes, flops, format!("{count:.0} speeds × {} modes of a {} DOF train", 2 * ctx.dofs(), ctx.dofs()))
    }

    fn needs_gear(&self) -> bool {
        false
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let p = ctx.train()?;
        let t = train::build(p);
        let grid = self.grid();
        let coriolis = self.coriolis.unwrap_or(true);
        let bar = ctx.bar(grid.len(), "train_campbell");
        let tracked = modes::sweep(&t.model, Frame::Rotating, &grid, coriolis, self.step(), &|| bar.tick())?;
        drop(bar);
        // Types from the shapes at the first speed, solved once more with their shapes.
        let sys = t.system(num::rad_s(grid[0]), coriolis);
        let (first, _) = modes::solve(&t.model, &sys, modes::MULTIPLICITY_REL_TOL)?;
        let nb = tracked[0].len();
        let f0: Vec<f64> = tracked[0].iter().map(|b| b.frequency_hz).collect();
        let types: Vec<(ModeType, Option<String>)> =
            energy::types_by_frequency(&t, p, &first, &f0).into_iter().map(|(k, s)| (k, s.map(|s| p.stages[s].name.clone()))).collect();
        let branches: Vec<Branch> = (0..nb)
            .map(|b| Branch { kind: types[b].0, stage: types[b].1.clone(), frequencies_hz: tracked.iter().map(|row| num::json(row[b].frequency_hz)).collect() })
            .collect();
        let lines = super::common::lines(p, &self.harmonics(), self.rotations.unwrap_or(true));
        let operating = self.operating_range_rpm.as_ref().map(|o| o.value);
        let mut crossings = Vec::new();
        for l in &lines {
            for (b, br) in branches.iter().enumerate().filter(|(_, br)| reaches(l, br)) {
                let f: Vec<f64> = br.frequencies_hz.iter().map(|f| f.unwrap_or(f64::NAN)).collect();
                for (speed, hz) in crate::analysis::common::line_crossings(l.order, &grid, &f) {
                    let in_operating_range = operating.map(|o| speed >= o[0] && speed <= o[1]);
                    crossings.push(Crossing { excitation: l.name.clone(), branch: b, speed_rpm: speed, frequency_hz: hz, in_operating_range });
                }
            }
        }
        crossings.sort_by(|a, b| a.speed_rpm.total_cmp(&b.speed_rpm));
        let threshold = self.margin_pct.as_ref().map_or(10.0, |m| m.value);
        let margins = operating.map_or_else(Vec::new, |o| margins(&lines, &branches, &grid, o, threshold));
        let top = branches.iter().flat_map(|b| b.frequencies_hz.iter().flatten()).fold(0.0f64, |a, &f| a.max(f));
        Ok(Results {
            speeds_rpm: grid,
            coriolis,
            max_step_rpm: self.step(),
            branches,
            excitations: lines,
            crossings,
            operating_range_rpm: operating,
            margin_threshold_pct: threshold,
            margins,
            max_frequency_hz: self.max_frequency_hz.as_ref().map_or(top * 1.05, |f| f.value).max(1e-9),
        })
    }

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }
}

/// The fraction of the frequency axis under which an excitation line that never rises above it is left out
/// of the figure.
const FLAT: f64 = 0.03;

/// For each line, the branch it comes nearest over the operating range (grid speeds inside it and its
/// ends), relative to the branch's frequency.
fn margins(lines: &[Line], branches: &[Branch], grid: &[f64], o: [f64; 2], threshold: f64) -> Vec<Margin> {
    let inside: Vec<usize> = (0..grid.len()).filter(|&k| grid[k] >= o[0] && grid[k] <= o[1]).collect();
    lines
        .iter()
        .filter_map(|l| {
            let mut best: Option<(f64, usize, f64)> = None;
            for (b, br) in branches.iter().enumerate().filter(|(_, br)| reaches(l, br)) {
                for &k in &inside {
                    let Some(f) = br.frequencies_hz[k].filter(|f| *f > 0.0) else { continue };
                    let m = 100.0 * (l.order * grid[k] / 60.0 - f).abs() / f;
                    if best.is_none_or(|x| m < x.0) {
                        best = Some((m, b, grid[k]));
                    }
                }
            }
            best.map(|(m, b, s)| Margin { excitation: l.name.clone(), branch: b, margin_pct: m, speed_rpm: s, risk: m < threshold })
        })
        .collect()
}

/// Whether a line can excite a branch: a stage's mesh cannot excite a mode confined to another stage
/// (its shape is zero at the mesh), every other pairing can.
fn reaches(l: &Line, br: &Branch) -> bool {
    match (&l.stage, &br.stage) {
        (Some(a), Some(b)) => a == b,
        _ => true,
    }
}

fn branch_name(r: &Results, b: usize) -> String {
    let br = &r.branches[b];
    match &br.stage {
        Some(s) => format!("{} ({} in {s})", b + 1, br.kind.name()),
        None => format!("{} ({})", b + 1, br.kind.name()),
    }
}

/// The resonance risk over the operating range: in words and as a table.
fn risk_blocks(r: &Results) -> Vec<Block> {
    let mut blocks = Vec::new();
    if let Some([lo, hi]) = r.operating_range_rpm {
        let risks: Vec<&Margin> = r.margins.iter().filter(|m| m.risk).collect();
        blocks.push(Block::Text(if risks.is_empty() {
            format!("Over the operating range {}–{} rpm every excitation line keeps at least {} % from every branch.", num::short(lo), num::short(hi), num::short(r.margin_threshold_pct))
        } else {
            format!(
                "Over the operating range {}–{} rpm {} within {} % of a branch: {}.",
                num::short(lo),
                num::short(hi),
                num::count(risks.len(), "excitation line comes", "excitation lines come"),
                num::short(r.margin_threshold_pct),
                risks.iter().map(|m| format!("{} near branch {} ({} % at {} rpm)", m.excitation, branch_name(r, m.branch), num::fixed(m.margin_pct, 1), num::fixed(m.speed_rpm, 1))).collect::<Vec<_>>().join("; ")
            )
        }));
        let rows = r
            .margins
            .iter()
            .map(|m| vec![Cell::text(m.excitation.clone()), Cell::text(branch_name(r, m.branch)), Cell::fixed(m.margin_pct, 2), Cell::fixed(m.speed_rpm, 2), Cell::text(if m.risk { "risk" } else { "clear" })])
            .collect();
        blocks.push(Block::Table(Table::new(
            format!("Resonance risk over the operating range: each excitation line's nearest branch and smallest frequency margin |f_line − f_branch|/f_branch (risk under {} %)", num::short(r.margin_threshold_pct)),
            vec![Column::keyed("Excitation", "excitation"), Column::keyed("Nearest branch", "branch"), Column::keyed("Margin (%)", "margin_pct"), Column::keyed("At (rpm)", "speed_rpm"), Column::keyed("Verdict", "verdict")],
            rows,
        )));
    }
    blocks
}

fn present(r: &Results) -> Vec<Block> {
    let g = &r.speeds_rpm;
    let (s0, s1) = (g[0], g[g.len() - 1]);
    let mut blocks = vec![Block::Text(format!(
        "{} branches of the train over {} input speeds from {} to {} rpm, every planetary stage in its own carrier frame{} at its own carrier speed, tracked with steps of at most {} rpm; {} excitation lines (every mesh's harmonics and each member speed's 1×), {} crossings of a line with a branch it can excite (a stage's mesh does not excite a translational or planet mode confined to another stage, whose shape is zero at that mesh).",
        r.branches.len(),
        g.len(),
        num::short(s0),
        num::short(s1),
        if r.coriolis { " with Coriolis and centripetal terms" } else { " with centripetal terms only" },
        num::short(r.max_step_rpm),
        r.excitations.len(),
        r.crossings.len()
    ))];
    let series = r
        .branches
        .iter()
        .enumerate()
        .map(|(b, br)| Series { name: format!("branch {}", branch_name(r, b)), colour: type_colour(br.kind), points: g.iter().zip(&br.frequencies_hz).map(|(&s, f)| (s, f.unwrap_or(f64::NAN))).collect(), style: Style::Line })
        .collect();
    let mut p = XyPlot::new("Campbell diagram of the train", "Input speed (rpm)", "Frequency (Hz)", series);
    // A line that stays in the bottom 3 % of the frequency axis over the whole range cannot be read (nor its
    // label placed) beside the others there: it is left out of the figure and named in the caption.
    let top = |l: &Line| l.order * s0.abs().max(s1.abs()) / 60.0;
    type Numbered<'a> = Vec<(usize, &'a Line)>;
    let (shown, flat): (Numbered, Numbered) = r.excitations.iter().enumerate().partition(|(_, l)| top(l) >= FLAT * r.max_frequency_hz);
    p.lines = shown.iter().map(|&(k, l)| RefLine { name: l.name.clone(), from: (s0, l.order * s0 / 60.0), to: (s1, l.order * s1 / 60.0), colour: if l.mesh { 5 } else { 3 }, dash: k }).collect();
    let flat_note = if flat.is_empty() {
        String::new()
    } else {
        format!("; left out, as they stay below {} % of the frequency axis: {} (their crossings and margins are in the tables)", num::short(FLAT * 100.0), flat.iter().map(|(_, l)| l.name.as_str()).collect::<Vec<_>>().join("; "))
    };
    p.legend = false;
    for t in [ModeType::Rotational, ModeType::Translational, ModeType::Planet, ModeType::Mixed] {
        if r.branches.iter().any(|b| b.kind == t) {
            p.key.push((format!("{} branch", t.name()), Style::Line, type_colour(t)));
        }
    }
    p.key.push(("mesh harmonic".into(), Style::Line, 5));
    if shown.iter().any(|(_, l)| !l.mesh) {
        p.key.push(("member rotation 1×".into(), Style::Line, 3));
    }
    let marked: Vec<&Crossing> = r.crossings.iter().filter(|c| c.in_operating_range != Some(false) && c.frequency_hz <= r.max_frequency_hz).collect();
    p.marks = marked.iter().enumerate().map(|(i, c)| Mark { at: (c.speed_rpm, c.frequency_hz), label: (i + 1).to_string() }).collect();
    if !p.marks.is_empty() {
        p.key.push(("critical speed".into(), Style::Hollow, 7));
    }
    if let Some([lo, hi]) = r.operating_range_rpm {
        p.bands.push(Band { from: lo, to: hi, label: "operating range".into() });
    }
    p.x_range = Some((s0, s1));
    p.y_range = Some((0.0, r.max_frequency_hz));
    blocks.push(Block::Figures {
        caption: format!(
            "Campbell diagram of the train: branches coloured by mode type (blue rotational, vermillion translational, green planet, grey mixed); mesh harmonics brown{}, dashed and named where they leave the frame; {} numbered as in the table{flat_note}",
            if shown.iter().any(|(_, l)| !l.mesh) { " and member rotations reddish purple" } else { "" },
            if r.operating_range_rpm.is_some() { "the critical speeds in the shaded operating range" } else { "every critical speed" }
        ),
        plots: vec![Plot::Xy(p)],
    });
    blocks.extend(risk_blocks(r));
    let rows = marked
        .iter()
        .enumerate()
        .map(|(i, c)| vec![Cell::int(i + 1), Cell::text(c.excitation.clone()), Cell::text(branch_name(r, c.branch)), Cell::fixed(c.speed_rpm, 2), Cell::fixed(c.frequency_hz, 2)])
        .collect();
    blocks.push(Block::Table(Table::new(
        if r.operating_range_rpm.is_some() { "Critical speeds in the operating range (every crossing is in results.json)" } else { "Critical speeds: where an excitation line crosses a branch" },
        vec![Column::keyed("#", "crossing"), Column::keyed("Excitation", "excitation"), Column::keyed("Branch", "branch"), Column::keyed("Input speed (rpm)", "speed_rpm"), Column::keyed("Frequency (Hz)", "frequency_hz")],
        rows,
    )));
    blocks
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_stage_mesh_excites_no_mode_confined_to_another_stage() {
        let line = |stage: Option<&str>| Line { name: "l".into(), stage: stage.map(String::from), order: 1.0, mesh: stage.is_some() };
        let branch = |stage: Option<&str>, kind| Branch { kind, stage: stage.map(String::from), frequencies_hz: vec![] };
        let low = line(Some("low"));
        assert!(reaches(&low, &branch(Some("low"), ModeType::Translational)));
        assert!(!reaches(&low, &branch(Some("mid"), ModeType::Translational)));
        assert!(reaches(&low, &branch(None, ModeType::Rotational)));
        assert!(reaches(&line(None), &branch(Some("mid"), ModeType::Planet)));
    }
}
