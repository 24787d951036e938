//! `kind: actuator_comparison` — where to actuate (thesis 7.5.3): the same poles assigned with each
//! candidate set of actuators; the candidates ranked by total active control power (∫ Σ|P_active| dω over
//! the frequency range) and peak control force, and the recommended location stated.

use super::common::{control_loop, effort, excitation_vector, feedback_flags, is_stable, plant_system, select, ExcitationSpec, Feedback};
use crate::analysis::{Kind, Block, Cell, Datum, RunCtx, Table, Tidy};
use crate::error::{Error, Result};
use crate::model::control::{self, Gains, Solution};
use crate::model::{self, Frame};
use crate::num;
use crate::numerics::C64;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::input::budget::{self, Cost};
use crate::input::values::{check_grid, CoordSpec, Grid};
use crate::input::{CheckCtx, Plant, S};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `actuator_comparison` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Candidate actuator sets.
    pub candidates: Vec<Vec<CoordSpec>>,
    /// Poles to assign with every candidate, rad/s.
    pub assign_poles: S<Vec<String>>,
    /// `[displacement, velocity]` (default both).
    #[serde(default)]
    pub feedback: Option<S<Vec<Feedback>>>,
    /// Excitation for the effort (as in `pole_placement`).
    pub excitation: ExcitationSpec,
    /// Frequencies, rad/s.
    pub frequency_rad_s: S<Grid>,
    /// Random starts per candidate (default 24).
    #[serde(default)]
    pub starts: Option<S<usize>>,
    /// The primary ranking metric (default `peak_force`, the actuator's rating); the others break ties and
    /// are reported beside it.
    #[serde(default)]
    pub rank_by: Option<RankBy>,
}

/// Ranking metrics.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq, Eq, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RankBy {
    /// Largest control force over the frequency range.
    PeakForce,
    /// ∫ Σ |P_active| dω.
    ActivePower,
    /// ∫ Σ mean-square force dω.
    MeanSquareForce,
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let count = self.candidates.len() as f64 * self.frequency_rad_s.value.len() as f64;
        // Each candidate is solved from every start (≈ 50 Levenberg–Marquardt steps, a solve per pole).
        let solving = self.candidates.len() as f64 * (self.starts.as_ref().map_or(24, |s| s.value) as f64 + 1.0) * 50.0 * self.assign_poles.value.len().max(1) as f64;
        let (bytes, flops) = budget::solve_cost(count + solving, ctx.dofs(), 12.0);
        Cost::of(&self.frequency_rad_s, "frequency_rad_s", bytes, flops, format!("{} candidates × {} frequencies of a {} DOF model", self.candidates.len(), self.frequency_rad_s.value.len(), ctx.dofs()))
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let Plant::Gear(g) = ctx.plant else {
            return Err(ctx.error(ctx.kind, "kind", "`actuator_comparison` needs a `gear:`", None));
        };
        let m = model::build(g);
        if let Some(s) = self.starts.as_ref().filter(|s| s.value > 10_000) {
            return Err(ctx.error(s, "starts", format!("at most 10000 starts, got {}", s.value), None));
        }
        if self.candidates.len() < 2 {
            return Err(ctx.error(ctx.kind, "candidates", "needs at least two candidate actuator sets to compare", None));
        }
        let pairs = self.assign_poles.value.len();
        for (i, c) in self.candidates.iter().enumerate() {
            for (k, a) in c.iter().enumerate() {
                a.resolve(ctx, &m, &format!("candidates[{i}][{k}]"))?;
            }
            let (d, v) = feedback_flags(self.feedback.as_ref());
            let per = usize::from(d) + usize::from(v);
            if c.len() * per != 2 * pairs {
                return Err(ctx.error(&self.assign_poles, &format!("candidates[{i}]"), format!("{} actuator(s) need {} pole pair(s), {pairs} given", c.len(), c.len() * per / 2), None));
            }
        }
        for s in &self.assign_poles.value {
            match crate::analysis::common::parse_pole(s) {
                Some((z, true)) if z.re < 0.0 => {}
                _ => return Err(ctx.error(&self.assign_poles, "assign_poles", format!("`{s}` is not a left-half-plane complex pole pair like \"-7 ± 265i\""), None)),
            }
        }
        check_grid(ctx, &self.frequency_rad_s, "frequency_rad_s", 0.0, 1e8, 200_000, "rad/s")?;
        if self.excitation.transmission_error.is_none() && self.excitation.force.is_none() {
            return Err(ctx.error(ctx.kind, "excitation", "needs an excitation", None));
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let poles: Vec<C64> = self.assign_poles.value.iter().filter_map(|s| crate::analysis::common::parse_pole(s).map(|p| p.0)).collect();
        let fb = feedback_flags(self.feedback.as_ref());
        let freqs = self.frequency_rad_s.value.values();
        let (model, sys) = plant_system(ctx.plant, Frame::Fixed, 0.0, true)?;
        let n = sys.n();
        let mut cands = Vec::new();
        for cand in &self.candidates {
            let lp = control_loop(model.as_ref(), n, cand, 0.0, fb);
            let labels: Vec<String> = lp.inputs.iter().map(|&i| model.as_ref().map(|m| m.dofs[i].label()).unwrap_or_default()).collect();
            let name = labels.join(" + ");
            let m = lp.m();
            let ha: Vec<_> = poles.iter().map(|&mu| control::actuated_receptance(&sys, &lp.inputs, mu)).collect::<Result<_>>()?;
            let scale = control::scales(&ha, &poles);
            let mut starts = vec![Gains { stiffness: vec![0.0; m], damping: vec![0.0; m] }];
            starts.extend(control::random_starts(&lp, scale, self.starts.as_ref().map_or(24, |s| s.value), 1));
            let (sols, scale) = control::solve(&sys, &lp, &poles, &starts, 1e-9)?;
            let judged: Vec<(Solution, bool)> = sols.into_iter().map(|s| {
                let st = control::closed_loop_poles(&sys, &lp, &s.gains).map(|p| is_stable(&p)).unwrap_or(false);
                (s, st)
            }).collect();
            let Some((pick, _)) = select(&judged, false, scale) else {
                return Err(Error::Unsupported(format!("no solution for the candidate {name}")));
            };
            let g = judged[pick].0.gains.clone();
            let (f, per, _) = excitation_vector(ctx.plant, model.as_ref(), n, &self.excitation);
            let e = effort(&sys, &lp, &g, &f, &freqs, per);
            let dw: Vec<f64> = (0..freqs.len()).map(|i| if i + 1 < freqs.len() { freqs[i + 1] - freqs[i] } else { 0.0 }).collect();
            let total_active: f64 = e.active.iter().map(|a| a.iter().zip(&dw).map(|(p, d)| p.abs() * d).sum::<f64>()).sum();
            let peak_force = e.force.iter().flatten().fold(0.0f64, |a, b| a.max(*b));
            let ms: f64 = e.mean_square.iter().map(|a| a.iter().zip(&dw).map(|(p, d)| p * d).sum::<f64>()).sum();
            cands.push(Candidate {
                actuators: labels,
                gains: GainsResult { stiffness: g.stiffness, damping: g.damping },
                stable: judged[pick].1,
                total_active_power: total_active,
                peak_force_n: peak_force,
                integrated_mean_square_force: ms,
                solutions_found: judged.len(),
                active_power_w: (0..freqs.len()).map(|i| e.active.iter().map(|a| a[i].abs()).sum::<f64>()).collect(),
            });
        }
        let rank_by = self.rank_by.unwrap_or(RankBy::PeakForce);
        let mut order: Vec<usize> = (0..cands.len()).collect();
        order.sort_by(|&a, &b| cands[a].metric(rank_by).total_cmp(&cands[b].metric(rank_by)).then(cands[a].total_active_power.total_cmp(&cands[b].total_active_power)).then(cands[a].peak_force_n.total_cmp(&cands[b].peak_force_n)));
        let r = Results {
            recommended: cands[order[0]].name(),
            candidates: cands,
            ranking: order,
            rank_by: rank_by.words().into(),
            ranked_by: rank_by,
            assign_poles: self.assign_poles.value.clone(),
            frequencies_rad_s: freqs,
        };
        Ok(r)
    }
}

impl RankBy {
    fn words(self) -> &'static str {
        match self {
            RankBy::PeakForce => "peak control force",
            RankBy::ActivePower => "total active control power",
            RankBy::MeanSquareForce => "integrated mean-square control force",
        }
    }
}

/// The candidates with the same assigned poles, ranked.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// One per candidate, in spec order.
    pub candidates: Vec<Candidate>,
    /// Candidate indices, best first.
    pub ranking: Vec<usize>,
    /// The best candidate's actuators.
    pub recommended: String,
    /// The ranking metric in words.
    pub rank_by: String,
    /// The ranking metric.
    pub ranked_by: RankBy,
    /// The poles assigned with every candidate.
    pub assign_poles: Vec<String>,
    /// The frequencies of the effort, rad/s.
    pub frequencies_rad_s: Vec<f64>,
}

/// The gains.
#[derive(Debug, Serialize, JsonSchema)]
pub struct GainsResult {
    /// Displacement gains, N/m.
    pub stiffness: Vec<f64>,
    /// Velocity gains, N·s/m.
    pub damping: Vec<f64>,
}

/// One candidate set of actuators.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Candidate {
    /// Its actuators (`body.dir`).
    pub actuators: Vec<String>,
    /// The selected gains.
    pub gains: GainsResult,
    /// Whether the closed loop is stable.
    pub stable: bool,
    /// ∫ Σ |P_active| dω, W·rad/s.
    pub total_active_power: f64,
    /// The largest control force, N.
    pub peak_force_n: f64,
    /// ∫ Σ mean-square force dω, N²·rad/s.
    pub integrated_mean_square_force: f64,
    /// Gain sets that assign the poles.
    pub solutions_found: usize,
    /// Σ |P_active| at each frequency, W.
    pub active_power_w: Vec<f64>,
}

impl Candidate {
    fn name(&self) -> String {
        self.actuators.join(" + ")
    }
    fn metric(&self, by: RankBy) -> f64 {
        match by {
            RankBy::PeakForce => self.peak_force_n,
            RankBy::ActivePower => self.total_active_power,
            RankBy::MeanSquareForce => self.integrated_mean_square_force,
        }
    }
}

/// The text with the verdict of every metric, the ranking table (one row per actuator as data) and the
/// power figure.
pub fn present(r: &Results) -> Vec<Block> {
    let c = &r.candidates;
    let freqs = &r.frequencies_rad_s;
    let mut verdicts = Vec::new();
    for by in [RankBy::PeakForce, RankBy::ActivePower, RankBy::MeanSquareForce] {
        let key = |i: usize| c[i].metric(by);
        let (Some(w), Some(worst)) = ((0..c.len()).min_by(|&a, &b| key(a).total_cmp(&key(b))), (0..c.len()).max_by(|&a, &b| key(a).total_cmp(&key(b)))) else { continue };
        let ratio = key(worst) / key(w).max(1e-300);
        verdicts.push(format!("by {} {} is best ({}× less than {})", by.words(), c[w].name(), num::sig(ratio, 3), c[worst].name()));
    }
    let list = |v: &[f64]| v.iter().map(|x| num::sig(*x, 5)).collect::<Vec<_>>().join(", ");
    let rows = r
        .ranking
        .iter()
        .enumerate()
        .map(|(k, &i)| {
            let x = &c[i];
            vec![Cell::int(k + 1), Cell::text(x.name()), Cell::text(list(&x.gains.stiffness)), Cell::text(list(&x.gains.damping)), Cell::sig(x.total_active_power, 4), Cell::sig(x.peak_force_n, 4), Cell::sig(x.integrated_mean_square_force, 4), Cell::flag(x.stable, "yes", "no")]
        })
        .collect();
    let mut tidy = Vec::new();
    for (k, &i) in r.ranking.iter().enumerate() {
        let x = &c[i];
        for (j, a) in x.actuators.iter().enumerate() {
            let gain = |v: &[f64]| v.get(j).map_or(Datum::Missing, |g| Datum::Num(*g));
            tidy.push(vec![Datum::Num((k + 1) as f64), Datum::Text(x.name()), Datum::Text(a.clone()), gain(&x.gains.stiffness), gain(&x.gains.damping), Datum::Num(x.total_active_power), Datum::Num(x.peak_force_n), Datum::Num(x.integrated_mean_square_force), Datum::Text(x.stable.to_string())]);
        }
    }
    let series = c.iter().enumerate().map(|(ci, x)| Series { name: x.name(), colour: ci, points: freqs.iter().copied().zip(x.active_power_w.iter().copied()).collect(), style: Style::Line }).collect();
    vec![
        Block::Text(format!(
            "Each candidate receives the same assigned poles ({}); gains by the pole-placement selection rule; effort over {} to {} rad/s. Ranked by {}: recommended location {}. The metrics need not agree: {}. (The thesis, section 7.7, concludes that the carrier, with the softer bearing, is the better place.)",
            r.assign_poles.join(", "), num::short(freqs[0]), num::short(freqs[freqs.len() - 1]), r.rank_by, r.recommended, verdicts.join("; ")
        )),
        Block::Table(
            Table::new(
                "Candidate actuator locations, best first",
                vec!["Rank".into(), "Actuators".into(), "Displacement gains (N/m)".into(), "Velocity gains (N·s/m)".into(), "Total active power (W·rad/s)".into(), "Peak force (N)".into(), "∫ mean-square force dω (N²·rad/s)".into(), "Stable".into()],
                rows,
            )
            .with_tidy(Tidy {
                columns: ["rank", "candidate", "actuator", "displacement_gain_n_per_m", "velocity_gain_n_s_per_m", "total_active_power_w_rad_s", "peak_force_n", "integrated_mean_square_force_n2_rad_s", "stable"].map(String::from).to_vec(),
                rows: tidy,
            }),
        ),
        Block::Figures { caption: "Total |active control power| of each candidate against frequency".into(), plots: vec![Plot::Xy(XyPlot::new("Active control power by actuator location", "Frequency (rad/s)", "Σ |P_active| (W)", series))] },
    ]
}
