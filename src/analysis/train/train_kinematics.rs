//! `kind: train_kinematics` — the speeds of every member of a train at one input speed (Willis' equation
//! per planetary stage, −Z₁/Z₂ per parallel pair, equal speeds across shafts), the total ratio, every
//! mesh frequency, each planetary stage's planet spin and planet-pass frequency, and each member's rotation
//! frequency.

use crate::analysis::{Block, Cell, Column, Kind, RunCtx, Table};
use crate::error::Result;
use crate::input::{CheckCtx, S};
use crate::model::train::{kinematics, Central, MemberRef, StageKind};
use crate::num;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `train_kinematics` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Input speed, rpm.
    pub speed_rpm: S<f64>,
}

/// One member's speed.
#[derive(Debug, Serialize, JsonSchema)]
pub struct MemberSpeed {
    /// `stage.member` or a lumped inertia's id.
    pub member: String,
    /// Speed, rpm (signed: negative turns against the input).
    pub speed_rpm: f64,
    /// Rotation frequency |n|/60, Hz.
    pub rotation_hz: f64,
}

/// One stage's mesh.
#[derive(Debug, Serialize, JsonSchema)]
pub struct StageMesh {
    /// The stage.
    pub stage: String,
    /// Which mesh.
    pub mesh: String,
    /// Mesh frequency, Hz.
    pub mesh_hz: f64,
    /// Planet spin relative to the carrier, rpm (planetary stages).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub planet_spin_rpm: Option<f64>,
    /// Planet-pass frequency N·|Ω_c − Ω_fixed|/60, Hz (planetary stages).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub planet_pass_hz: Option<f64>,
}

/// A train's kinematics.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// Input speed, rpm.
    pub speed_rpm: f64,
    /// The input member.
    pub input: String,
    /// The output member.
    pub output: String,
    /// The total ratio i = n_in/n_out (signed: negative when the output turns against the input); a speed
    /// increaser has |i| < 1 (the NREL 5 MW gearbox's 1 : 96.354).
    pub total_ratio: f64,
    /// Output speed per unit input speed, 1/i (signed).
    pub output_per_input: f64,
    /// Every member.
    pub members: Vec<MemberSpeed>,
    /// Every mesh.
    pub meshes: Vec<StageMesh>,
}

impl Kind for Spec {
    type Results = Results;

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        ctx.train()?;
        let s = self.speed_rpm.value;
        if !s.is_finite() || s.abs() > 1e6 {
            return Err(ctx.error(&self.speed_rpm, "speed_rpm", format!("must be a finite input speed up to 1e6 rpm, got {s}"), None));
        }
        Ok(())
    }

    fn needs_gear(&self) -> bool {
        false
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let p = ctx.train()?;
        let s = kinematics::solve(p).map_err(crate::error::Error::Unsupported)?;
        let n = self.speed_rpm.value;
        let members = s.members.iter().map(|(m, r)| MemberSpeed { member: p.member_name(*m), speed_rpm: r * n, rotation_hz: (r * n).abs() / 60.0 }).collect();
        let meshes = kinematics::meshes(p, &s)
            .into_iter()
            .map(|m| {
                let (spin, pass) = match &p.stages[m.stage].kind {
                    StageKind::Planetary(pl) => {
                        let c = s.ratio(MemberRef::Central { stage: m.stage, member: Central::Carrier });
                        let f = s.ratio(MemberRef::Central { stage: m.stage, member: pl.fixed });
                        (Some((s.planets[m.stage] - c) * n), Some(pl.gear.planet_count() as f64 * ((c - f) * n).abs() / 60.0))
                    }
                    StageKind::Parallel(_) => (None, None),
                };
                StageMesh { stage: p.stages[m.stage].name.clone(), mesh: m.name, mesh_hz: m.hz_per_rpm * n.abs(), planet_spin_rpm: spin, planet_pass_hz: pass }
            })
            .collect();
        Ok(Results { speed_rpm: n, input: p.member_name(p.input), output: p.member_name(p.output), total_ratio: kinematics::total_ratio(&s, p.output), output_per_input: s.ratio(p.output), members, meshes })
    }

    fn present(r: &Results) -> Vec<Block> {
        let mut blocks = vec![Block::Text(format!(
            "At {} rpm of `{}` the train turns `{}` at {} rpm: a total ratio n_in : n_out of {} (the output {} the input).",
            num::short(r.speed_rpm),
            r.input,
            r.output,
            num::sig(r.speed_rpm * r.output_per_input, 6),
            // A reducer reads i : 1 (8 : 1), a speed increaser 1 : 1/i (the NREL gearbox's 1 : 96.354).
            if r.output_per_input.abs() < 1.0 {
                format!("{} : 1", num::sig(1.0 / r.output_per_input.abs(), 6))
            } else {
                format!("1 : {}", num::sig(r.output_per_input.abs(), 6))
            },
            if r.output_per_input < 0.0 { "turning against" } else { "turning with" }
        ))];
        blocks.push(Block::Table(Table::new(
            format!("Member speeds at {} rpm input (negative: against the input)", num::short(r.speed_rpm)),
            vec![Column::keyed("Member", "member"), Column::keyed("Speed (rpm)", "speed_rpm"), Column::keyed("Rotation frequency (Hz)", "rotation_hz")],
            r.members.iter().map(|m| vec![Cell::text(m.member.clone()), Cell::sig(m.speed_rpm, 6), Cell::sig(m.rotation_hz, 6)]).collect(),
        )));
        let opt = |v: Option<f64>| v.map_or(Cell::missing("—"), |x| Cell::sig(x, 6));
        blocks.push(Block::Table(Table::new(
            "Meshes: mesh frequency, planet spin relative to the carrier, planet-pass frequency (relative to the fixed member)",
            vec![Column::keyed("Stage", "stage"), Column::keyed("Mesh", "mesh"), Column::keyed("Mesh frequency (Hz)", "mesh_hz"), Column::keyed("Planet spin (rpm)", "planet_spin_rpm"), Column::keyed("Planet pass (Hz)", "planet_pass_hz")],
            r.meshes.iter().map(|m| vec![Cell::text(m.stage.clone()), Cell::text(m.mesh.clone()), Cell::sig(m.mesh_hz, 6), opt(m.planet_spin_rpm), opt(m.planet_pass_hz)]).collect(),
        )));
        blocks
    }
}
