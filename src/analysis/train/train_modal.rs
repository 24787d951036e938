//! `kind: train_modal` — the modes of a whole gear train at one input speed (every planetary stage in its
//! own carrier frame), each with its type (a translational or planet mode confined to one stage, or a
//! rotational mode of the train) and where its energy sits: the kinetic energy share of every stage and
//! lumped inertia and the strain energy share of every element (meshes, pins, supports, shafts).

use crate::analysis::{Block, Cell, Column, Datum, Kind, RunCtx, Table, Tidy};
use crate::error::Result;
use crate::input::budget::{self, Cost};
use crate::input::{CheckCtx, S};
use crate::model::modes::{self, ModeType, Solver};
use crate::model::train::{self, energy, StageKind};
use crate::num;
use crate::plot::{MatrixPlot, Plot};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `train_modal` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Input speed in rpm (default 0): each planetary stage's Coriolis and centripetal terms at its own
    /// carrier speed.
    #[serde(default)]
    pub speed_rpm: Option<S<f64>>,
    /// Keep the Coriolis terms (default true).
    #[serde(default)]
    pub coriolis: Option<bool>,
    /// How many modes, from the lowest, the energy maps show (default 24; the tables list every mode).
    #[serde(default)]
    pub energy_modes: Option<S<i64>>,
}

impl Spec {
    fn speed(&self) -> f64 {
        self.speed_rpm.as_ref().map_or(0.0, |s| s.value)
    }
    fn shown(&self) -> usize {
        self.energy_modes.as_ref().map_or(24, |n| n.value.clamp(1, 1000) as usize)
    }
}

/// One mode of the train.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TrainMode {
    /// 1-based, in frequency order.
    pub number: usize,
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Damping ratio ζ (−1 for a divergent real pair).
    pub damping_ratio: f64,
    /// Rotational (the train twists), translational or planet (confined to `stage`), or mixed.
    #[serde(rename = "type")]
    pub kind: ModeType,
    /// The planetary stage a translational or planet mode is confined to.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stage: Option<String>,
    /// How many modes share the frequency.
    pub multiplicity: usize,
    /// Kinetic energy share of each group (`groups`), summing to 1.
    pub kinetic_energy: Vec<f64>,
    /// Strain energy share of each element (`elements`), summing to 1 (all 0 for a rigid-body mode).
    pub strain_energy: Vec<f64>,
}

/// The modes of a train.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// Input speed, rpm.
    pub speed_rpm: f64,
    /// Whether the Coriolis terms are kept.
    pub coriolis: bool,
    /// The eigensolver used.
    pub solver: Solver,
    /// Each planetary stage's carrier speed per unit input speed (the scale of its speed terms).
    pub carrier_speed_ratios: Vec<f64>,
    /// The kinetic-energy groups: every stage, then every lumped inertia.
    pub groups: Vec<String>,
    /// The elastic elements.
    pub elements: Vec<String>,
    /// The coordinates, in matrix order.
    pub coordinates: Vec<String>,
    /// The modes.
    pub modes: Vec<TrainMode>,
    /// How many modes the energy maps show.
    pub energy_modes: usize,
    /// Whether the train has a parallel stage (a mode that moves one is mixed: its mesh couples rotation
    /// and translation).
    pub parallel_stages: bool,
}

impl Kind for Spec {
    type Results = Results;

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let t = ctx.train()?;
        if let Some(s) = &self.speed_rpm {
            super::common::check_speed(ctx, t, s, "speed_rpm")?;
        }
        if let Some(n) = &self.energy_modes {
            if !(1..=1000).contains(&n.value) {
                return Err(ctx.error(n, "energy_modes", format!("must be from 1 to 1000, got {}", n.value), None));
            }
        }
        Ok(())
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let (bytes, flops) = budget::eigen_cost(1.0, ctx.dofs());
        Cost::of(ctx.kind, "kind", bytes, flops, format!("one eigenproblem of a {} DOF train", ctx.dofs()))
    }

    fn needs_gear(&self) -> bool {
        false
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let p = ctx.train()?;
        let t = train::build(p);
        let coriolis = self.coriolis.unwrap_or(true);
        let sys = t.system(num::rad_s(self.speed()), coriolis);
        let (found, solver) = modes::solve(&t.model, &sys, modes::MULTIPLICITY_REL_TOL)?;
        let elements = energy::elements(&t, p);
        let modes = found
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let sh = energy::shares(&t, p, &elements, &m.shape);
                let (kind, stage) = energy::classify(&t, &sh, &m.shape);
                TrainMode {
                    number: i + 1,
                    frequency_hz: m.frequency_hz,
                    damping_ratio: m.damping_ratio,
                    kind,
                    stage: stage.map(|s| p.stages[s].name.clone()),
                    multiplicity: m.multiplicity,
                    kinetic_energy: sh.kinetic,
                    strain_energy: sh.strain,
                }
            })
            .collect();
        Ok(Results {
            speed_rpm: self.speed(),
            coriolis,
            solver,
            carrier_speed_ratios: t.carrier_ratio.clone(),
            groups: t.groups(p),
            elements: elements.into_iter().map(|e| e.name).collect(),
            coordinates: t.labels(),
            modes,
            energy_modes: self.shown(),
            parallel_stages: p.stages.iter().any(|s| matches!(s.kind, StageKind::Parallel(_))),
        })
    }

    fn present(r: &Results) -> Vec<Block> {
        present(r, r.energy_modes)
    }
}

/// The largest share and its name.
fn top(shares: &[f64], names: &[String]) -> (String, f64) {
    shares.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).map_or((String::new(), 0.0), |(i, &s)| (names[i].clone(), s))
}

/// The table of modes with their types and largest energy shares, every share in its data file.
fn mode_table(r: &Results) -> Block {
    let rows = r
        .modes
        .iter()
        .map(|m| {
            let (kg, ks) = top(&m.kinetic_energy, &r.groups);
            let strain = if m.strain_energy.iter().all(|&s| s == 0.0) {
                Cell::missing("— (rigid body)")
            } else {
                let (eg, es) = top(&m.strain_energy, &r.elements);
                Cell::text(format!("{eg} ({} %)", num::fixed(100.0 * es, 0)))
            };
            vec![
                Cell::int(m.number),
                Cell::fixed(m.frequency_hz, 2),
                                Cell::text(m.stage.as_ref().map_or(m.kind.name().to_string(), |st| format!("{} in {st}", m.kind.name()))),
                Cell::int(m.multiplicity),
                Cell::text(format!("{kg} ({} %)", num::fixed(100.0 * ks, 0))),
                strain,
            ]
        })
        .collect();
    let tidy = Tidy {
        columns: ["mode", "frequency_hz", "damping_ratio", "type", "stage", "multiplicity", "energy", "part", "share"].map(String::from).to_vec(),
        rows: r
            .modes
            .iter()
            .flat_map(|m| {
                let base = move || {
                    vec![Datum::Num(m.number as f64), Datum::Num(m.frequency_hz), Datum::Num(m.damping_ratio), Datum::Text(m.kind.name().into()), Datum::Text(m.stage.clone().unwrap_or_default()), Datum::Num(m.multiplicity as f64)]
                };
                let kin = r.groups.iter().zip(&m.kinetic_energy).map(move |(g, s)| {
                    let mut v = base();
                    v.extend([Datum::Text("kinetic".into()), Datum::Text(g.clone()), Datum::Num(*s)]);
                    v
                });
                let strain = r.elements.iter().zip(&m.strain_energy).map(move |(g, s)| {
                    let mut v = base();
                    v.extend([Datum::Text("strain".into()), Datum::Text(g.clone()), Datum::Num(*s)]);
                    v
                });
                kin.chain(strain).collect::<Vec<_>>()
            })
            .collect(),
    };
    Block::Table(
        Table::new(
            "Modes of the train: type, the stage a confined mode lives in, and where the most kinetic and strain energy sits (the data file has every share)",
            vec![
                Column::keyed("Mode", "mode"),
                Column::keyed("Frequency (Hz)", "frequency_hz"),
                Column::keyed("Type", "type"),
                Column::keyed("×", "multiplicity"),
                Column::keyed("Kinetic energy", "kinetic"),
                Column::keyed("Strain energy", "strain"),
            ],
            rows,
        )
        .with_tidy(tidy),
    )
}

fn present(r: &Results, shown: usize) -> Vec<Block> {
    let count = |k: ModeType| r.modes.iter().filter(|m| m.kind == k).count();
    let mut blocks = vec![Block::Text(format!(
        "{} modes of the train at {} rpm input speed, every planetary stage in its own carrier frame{}: {} rotational (the whole train twists), {} translational and {} planet modes each confined to one stage (shafts couple only rotations, so Lin & Parker's structure holds inside each stage), {} mixed{}.",
        r.modes.len(),
        num::short(r.speed_rpm),
        if r.speed_rpm != 0.0 { if r.coriolis { " with Coriolis and centripetal terms" } else { " with centripetal terms only" } } else { "" },
        count(ModeType::Rotational),
        count(ModeType::Translational),
        count(ModeType::Planet),
        count(ModeType::Mixed),
        if r.parallel_stages { " (rotation and translation together: a parallel stage's mesh couples its gears' rotations with their bearings, so a mode that moves a parallel stage is mixed)" } else { "" },
    ))];
    blocks.push(mode_table(r));
    let n = r.modes.len().min(shown);
    let columns: Vec<String> = r.modes[..n].iter().map(|m| m.number.to_string()).collect();
    let matrix = |title: &str, rows: &[String], values: Vec<Vec<f64>>| {
        Plot::Matrix(MatrixPlot { title: title.into(), x_label: "Mode".into(), y_label: String::new(), columns: columns.clone(), rows: rows.to_vec(), values, scale_label: "Share".into(), marked: Vec::new() })
    };
    let kinetic = (0..r.groups.len()).map(|g| r.modes[..n].iter().map(|m| m.kinetic_energy[g]).collect()).collect();
    let strain = (0..r.elements.len())
        .map(|e| r.modes[..n].iter().map(|m| if m.strain_energy.iter().all(|&s| s == 0.0) { f64::NAN } else { m.strain_energy[e] }).collect())
        .collect();
    blocks.push(Block::Figures {
        caption: format!(
            "Where the energy of modes 1–{n} sits: the kinetic energy share of each stage and lumped inertia (left) and the strain energy share of each element (right), each column summing to 1; a rigid-body mode stores no strain energy (blank); the modes' types are in the table above"
        ),
        plots: vec![matrix("Kinetic energy by stage", &r.groups, kinetic), matrix("Strain energy by element", &r.elements, strain)],
    });
    blocks
}
