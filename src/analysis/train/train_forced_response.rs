//! `kind: train_forced_response` — the steady response of a gear train to the transmission error of every
//! mesh, over the input speed: each stage's meshes excited at their own mesh frequency and its harmonics,
//! each planet's error at its mesh phase, the response at chosen coordinates and every mesh's dynamic force.
//!
//! A mesh whose deflection is offset by e(t) = E·sin(h·ω_m·t) gets the force −k·e·b (its deflection vector
//! b, [`crate::model::excitation::te_force`]); the steady state of the train's equations at the input speed
//! (every planetary stage in its own carrier frame) is X = D(i·h·ω_m)⁻¹·F. Each stage's meshes turn at their
//! own frequency (a stepped planet's two meshes at two), and the frequencies of different stages are in
//! general incommensurate, so their responses are lines at different frequencies: they are reported apart,
//! one excitation at a time, never summed into one amplitude. Within a planetary stage of simple planets
//! the sun and ring meshes share the mesh frequency and are excited together, planet 1's two errors in
//! phase (as `forced_response`), planet n's at its mesh phase (Parker's rule then holds). The meshes of a
//! parallel chain through idlers share one frequency but are excited one at a time: their relative phase
//! depends on the idlers' tooth geometry, which the spec does not hold.

use crate::analysis::{Block, Cell, Column, Kind, RunCtx, Table};
use crate::error::Result;
use crate::input::budget::{self, Cost};
use crate::input::values::{check_grid, CoordSpec, Grid};
use crate::input::{CheckCtx, S};
use crate::model::excitation::{mesh_phase, te_force, ForceConvention, MeshKind, MeshSense, Phasing};
use crate::model::train::{self, kinematics, Central, MemberRef, StageKind, TrainModel, TrainParams};
use crate::num;
use crate::numerics::C64;
use crate::plot::{Plot, Series, Style, XyPlot};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `transmission_error:` of a train.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TeSpec {
    /// Amplitude E of every excited mesh's error, m (e.g. 1e-6).
    pub amplitude_m: S<f64>,
    /// The stages whose meshes carry it (default every stage).
    #[serde(default)]
    pub stages: Option<S<Vec<String>>>,
    /// `mesh` (default: each planet's error at its mesh phase, from the teeth and the planet angles) or
    /// `in_phase`.
    #[serde(default)]
    pub phasing: Option<Phasing>,
}

/// `train_forced_response` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Input speeds, rpm: a list or `{from, to, points}`.
    pub speeds_rpm: S<Grid>,
    /// The error.
    pub transmission_error: TeSpec,
    /// Mesh harmonics h (default [1]).
    #[serde(default)]
    pub harmonics: Option<S<Vec<u32>>>,
    /// Coordinates whose response is reported: `{body: low_speed.sun, dir: x}`, `{body: generator, dir: u}`.
    pub responses: Vec<CoordSpec>,
    /// Keep the Coriolis terms (default true).
    #[serde(default)]
    pub coriolis: Option<bool>,
}

/// The most speeds of one analysis.
const MAX_SPEEDS: usize = 100_000;

impl Spec {
    fn harmonics(&self) -> Vec<u32> {
        self.harmonics.as_ref().map_or(vec![1], |h| h.value.clone())
    }
    /// The excited stages' indices.
    fn stages(&self, p: &TrainParams) -> Vec<usize> {
        match &self.transmission_error.stages {
            None => (0..p.stages.len()).collect(),
            Some(s) => (0..p.stages.len()).filter(|&i| s.value.contains(&p.stages[i].name)).collect(),
        }
    }
}

/// One excitation: a stage's mesh (or its two meshes of one frequency) at one harmonic.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct Excitation {
    /// `low_speed planet meshes ×1`.
    pub name: String,
    /// Its stage.
    pub stage: String,
    /// `planet meshes`, `sun–planet mesh`, `wheel–pinion mesh`.
    pub mesh: String,
    /// The harmonic h.
    pub harmonic: u32,
    /// Its frequency per input rpm, Hz/rpm.
    pub hz_per_rpm: f64,
    /// Its frequency at each speed, Hz.
    pub frequency_hz: Vec<f64>,
}

/// The response of one coordinate to one excitation over the speeds.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Response {
    /// The coordinate: `low_speed.sun.x`, `generator.θ` (m, or rad for a lumped inertia).
    pub coordinate: String,
    /// The excitation (index into `excitations`).
    pub excitation: usize,
    /// Displacement amplitude at each speed (m, rad for a lumped inertia); null where the excitation's
    /// frequency is 0 (no steady state of a train free to turn).
    pub amplitude: Vec<Option<f64>>,
    /// Phase against planet 1's error of the excited mesh, rad.
    pub phase_rad: Vec<Option<f64>>,
    /// The speed of the largest amplitude, rpm (none where it is 0 at every speed).
    pub peak_speed_rpm: Option<f64>,
}

/// The dynamic force of one mesh of the train under one excitation.
#[derive(Debug, Serialize, JsonSchema)]
pub struct MeshForce {
    /// The excitation (index into `excitations`).
    pub excitation: usize,
    /// `low_speed sun–planet`, `high_speed wheel–pinion`.
    pub mesh: String,
    /// Its stage.
    pub stage: String,
    /// The largest amplitude over the stage's planets of k·(b·x + e), N, at each speed.
    pub amplitude_n: Vec<Option<f64>>,
    /// The same over k·E (k the excited mesh's stiffness), the force of the error on a rigid train: the
    /// dynamic factor of the error.
    pub factor: Vec<Option<f64>>,
    /// Whether this mesh carries the excitation's error.
    pub excited: bool,
}

/// `train_forced_response` results.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// Input speeds, rpm.
    pub speeds_rpm: Vec<f64>,
    /// Coriolis terms kept.
    pub coriolis: bool,
    /// Error amplitude E, m.
    pub amplitude_m: f64,
    /// The planets' phasing.
    pub phasing: Phasing,
    /// Every excitation.
    pub excitations: Vec<Excitation>,
    /// Every coordinate's response to every excitation.
    pub responses: Vec<Response>,
    /// Every mesh's dynamic force under every excitation.
    pub mesh_forces: Vec<MeshForce>,
}

/// An excitation as computed: its meshes' force builder.
struct Source {
    ex: Excitation,
    stage: usize,
    /// The planetary meshes it carries (empty for a parallel stage).
    meshes: Vec<MeshKind>,
    /// The parallel stage's mesh it carries (none for a planetary stage).
    pair_mesh: Option<usize>,
}

/// Every excitation of the excited stages: a stage of simple planets is one (both meshes at one
/// frequency), a stage of stepped planets two, a parallel stage one; times each harmonic.
fn sources(p: &TrainParams, stages: &[usize], harmonics: &[u32], speeds: &[f64]) -> Vec<Source> {
    let Ok(s) = kinematics::solve(p) else { return Vec::new() };
    let mut v = Vec::new();
    for m in kinematics::meshes(p, &s).into_iter().filter(|m| stages.contains(&m.stage)) {
        // (mesh name, planetary meshes, parallel mesh): a chain's meshes share one frequency but each is an
        // excitation of its own (their relative phase is a property of the idlers' teeth, not modelled).
        let parts: Vec<(String, Vec<MeshKind>, Option<usize>)> = match (&p.stages[m.stage].kind, m.name.as_str()) {
            (StageKind::Parallel(pp), _) if pp.mesh_count() == 1 => vec![(m.name.clone(), Vec::new(), Some(0))],
            (StageKind::Parallel(pp), _) => (0..pp.mesh_count()).map(|j| (format!("{} mesh", pp.mesh_name(j)), Vec::new(), Some(j))).collect(),
            (_, "sun–planet mesh") => vec![(m.name.clone(), vec![MeshKind::SunPlanet], None)],
            (_, "ring–planet mesh") => vec![(m.name.clone(), vec![MeshKind::RingPlanet], None)],
            _ => vec![(m.name.clone(), vec![MeshKind::SunPlanet, MeshKind::RingPlanet], None)],
        };
        for (mesh, meshes, pair_mesh) in parts {
            for &h in harmonics {
                let stage = p.stages[m.stage].name.clone();
                let hz = f64::from(h) * m.hz_per_rpm;
                v.push(Source {
                    ex: Excitation {
                        name: format!("{stage} {mesh} ×{h}"),
                        stage,
                        mesh: mesh.clone(),
                        harmonic: h,
                        hz_per_rpm: hz,
                        frequency_hz: speeds.iter().map(|r| hz * r.abs()).collect(),
                    },
                    stage: m.stage,
                    meshes: meshes.clone(),
                    pair_mesh,
                });
            }
        }
    }
    v
}

/// A planetary stage's mesh senses at input speed `rpm` (the signs of Ω_c − Ω_r and Ω_c − Ω_s).
fn sense(s: &kinematics::TrainSpeeds, stage: usize, rpm: f64) -> MeshSense {
    let at = |member| s.ratio(MemberRef::Central { stage, member }) * rpm;
    MeshSense::from_speeds(at(Central::Carrier), at(Central::Sun), at(Central::Ring))
}

/// The force of source `src` at input speed `rpm`, in the train's coordinates.
fn force(t: &TrainModel, p: &TrainParams, src: &Source, rpm: f64, e: f64, phasing: Phasing) -> Vec<C64> {
    let mut f = vec![C64::new(0.0, 0.0); t.n()];
    let (off, gm) = &t.stage_blocks[src.stage];
    match (&p.stages[src.stage].kind, gm) {
        (StageKind::Planetary(pl), Some(gm)) => {
            let speeds = kinematics::solve(p).expect("checked");
            let phases = (phasing == Phasing::Mesh).then(|| sense(&speeds, src.stage, rpm));
            let planets: Vec<usize> = (1..=pl.gear.planet_count()).collect();
            let local = te_force(gm, &pl.gear, &src.meshes, &planets, e, src.ex.harmonic, phases, ForceConvention::Consistent, false);
            for (i, c) in local.into_iter().enumerate() {
                f[off + i] = c;
            }
        }
        (StageKind::Parallel(pp), _) => {
            for (i, c) in pp.mesh_vector(*off, src.pair_mesh.unwrap_or(0)) {
                f[i] -= C64::new(pp.mesh.k * e * c, 0.0);
            }
        }
        _ => {}
    }
    f
}

/// One mesh of the train (a planetary stage's sun–planet or ring–planet meshes of all its planets).
struct MeshPart {
    stage: usize,
    name: String,
    k: f64,
    /// Each planet's deflection vector and its own error at the source's harmonic (0 where it carries none).
    planets: Vec<(Vec<(usize, f64)>, C64)>,
}

impl MeshPart {
    /// Whether it carries the source's error.
    fn excited(&self) -> bool {
        self.planets.iter().any(|(_, own)| own.norm() > 0.0)
    }
    /// The largest force amplitude over its planets, k·(b·x + e), N.
    fn force(&self, x: &[C64]) -> f64 {
        self.planets.iter().map(|(b, own)| ((b.iter().map(|&(i, c)| x[i] * c).sum::<C64>() + own) * self.k).norm()).fold(0.0, f64::max)
    }
}

/// Every mesh of the train.
type MeshParts = Vec<MeshPart>;

/// The meshes of the train with their errors under `src` at input speed `rpm`.
fn meshes(t: &TrainModel, p: &TrainParams, src: &Source, rpm: f64, e: f64, phasing: Phasing) -> MeshParts {
    let speeds = kinematics::solve(p).expect("checked");
    let mut v = Vec::new();
    for (si, st) in p.stages.iter().enumerate() {
        let (off, gm) = &t.stage_blocks[si];
        match (&st.kind, gm) {
            (StageKind::Planetary(pl), Some(gm)) => {
                let phases = (phasing == Phasing::Mesh).then(|| sense(&speeds, si, rpm));
                for (kind, name, k) in [(MeshKind::SunPlanet, "sun–planet", pl.gear.sun_planet.k), (MeshKind::RingPlanet, "ring–planet", pl.gear.ring_planet.k)] {
                    let parts: Vec<(Vec<(usize, f64)>, C64)> = (1..=pl.gear.planet_count())
                        .map(|n| {
                            let b: Vec<(usize, f64)> = crate::model::excitation::mesh_vector(gm, &pl.gear, kind, n).into_iter().map(|(i, c)| (off + i, c)).collect();
                            let own = si == src.stage && src.meshes.contains(&kind);
                            let phase = phases.map_or(0.0, |sense| mesh_phase(&pl.gear, kind, n, sense));
                            (b, if own { C64::from_polar(e, std::f64::consts::TAU * f64::from(src.ex.harmonic) * phase) } else { C64::new(0.0, 0.0) })
                        })
                        .filter(|(b, _)| !b.is_empty())
                        .collect();
                    if k > 0.0 && !parts.is_empty() {
                        v.push(MeshPart { stage: si, name: format!("{} {name}", st.name), k, planets: parts });
                    }
                }
            }
            (StageKind::Parallel(pp), _) => {
                for j in 0..pp.mesh_count() {
                    let own = if si == src.stage && src.pair_mesh == Some(j) { C64::new(e, 0.0) } else { C64::new(0.0, 0.0) };
                    let name = format!("{} {}", st.name, pp.mesh_name(j));
                    v.push(MeshPart { stage: si, name, k: pp.mesh.k, planets: vec![(pp.mesh_vector(*off, j).to_vec(), own)] });
                }
            }
            _ => {}
        }
    }
    v
}

impl Kind for Spec {
    type Results = Results;

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let p = ctx.train()?;
        check_grid(ctx, &self.speeds_rpm, "speeds_rpm", -1e6, 1e6, MAX_SPEEDS, "rpm")?;
        for v in self.speeds_rpm.value.values() {
            super::common::check_speed(ctx, p, &S { value: v, referenced: self.speeds_rpm.referenced, defined: self.speeds_rpm.defined }, "speeds_rpm")?;
        }
        let te = &self.transmission_error;
        let a = te.amplitude_m.value;
        if !(a.is_finite() && a > 0.0 && a < 1e-2) {
            return Err(ctx.error(&te.amplitude_m, "transmission_error.amplitude_m", format!("must be a positive amplitude in m below 1 cm, got {a}"), Some("e.g. 1e-6 for 1 µm".into())));
        }
        if let Some(s) = &te.stages {
            let names: Vec<&str> = p.stages.iter().map(|s| s.name.as_str()).collect();
            if let Some(bad) = s.value.iter().find(|x| !names.contains(&x.as_str())) {
                return Err(ctx.error(s, "transmission_error.stages", format!("`{bad}` is not a stage of the train"), Some(format!("stages: {}", names.join(", ")))));
            }
            if s.value.is_empty() {
                return Err(ctx.error(s, "transmission_error.stages", "no stage listed", Some("drop `stages` to excite every stage".into())));
            }
        }
        if let Some(h) = &self.harmonics {
            if h.value.is_empty() || h.value.len() > 50 || h.value.iter().any(|&x| x == 0 || x > 1000) {
                return Err(ctx.error(h, "harmonics", "must list 1 to 50 harmonics from 1 to 1000", None));
            }
        }
        if self.responses.is_empty() {
            return Err(ctx.error(&self.speeds_rpm, "responses", "no response coordinate asked for", Some("list `responses: [{body: low_speed.sun, dir: x}]`".into())));
        }
        let labels = train::build(p).labels();
        for (i, c) in self.responses.iter().enumerate() {
            crate::analysis::common::resolve_train_coordinate(ctx, &labels, c, &format!("responses[{i}]"))?;
        }
        Ok(())
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let speeds = self.speeds_rpm.value.len() as f64;
        let per = self.harmonics().len() as f64 * 3.0 * ctx.train().map_or(1.0, |p| p.stages.len() as f64);
        let (bytes, flops) = budget::solve_cost(speeds * per, ctx.dofs(), 2.0 * (self.responses.len() as f64 + 8.0));
        Cost::of(&self.speeds_rpm, "speeds_rpm", bytes, flops, format!("{speeds:.0} speeds × {per:.0} excitations of a {} DOF train", ctx.dofs()))
    }

    fn needs_gear(&self) -> bool {
        false
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let p = ctx.train()?;
        let t = train::build(p);
        let speeds = self.speeds_rpm.value.values();
        let coriolis = self.coriolis.unwrap_or(true);
        let e = self.transmission_error.amplitude_m.value;
        let phasing = self.transmission_error.phasing.unwrap_or(Phasing::Mesh);
        let srcs = sources(p, &self.stages(p), &self.harmonics(), &speeds);
        let labels = t.labels();
        let coords: Vec<usize> = self.responses.iter().filter_map(|c| crate::analysis::common::train_coordinate(&labels, c).ok()).collect();
        let bar = ctx.bar(speeds.len(), "train forced response");
        // x[speed][source]: the steady state, None at a zero frequency.
        let solved: Vec<Vec<Option<Vec<C64>>>> = {
            use rayon::prelude::*;
            speeds
                .par_iter()
                .map(|&rpm| {
                    let sys = t.system(num::rad_s(rpm), coriolis);
                    let row = srcs
                        .iter()
                        .map(|src| {
                            let w = std::f64::consts::TAU * src.ex.hz_per_rpm * rpm.abs();
                            (w > 0.0).then(|| crate::numerics::solve_harmonic(&sys, C64::new(0.0, w), &force(&t, p, src, rpm, e, phasing))).filter(|x| x.iter().all(|c| c.re.is_finite() && c.im.is_finite()))
                        })
                        .collect();
                    bar.tick();
                    row
                })
                .collect()
        };
        drop(bar);
        let responses = responses(&speeds, srcs.len(), &coords, &labels, &solved, e);
        let mut mesh_forces = Vec::new();
        for (j, src) in srcs.iter().enumerate() {
            let parts: Vec<MeshParts> = speeds.iter().map(|&rpm| meshes(&t, p, src, rpm, e, phasing)).collect();
            for (m, part) in parts[0].iter().enumerate() {
                let amp: Vec<Option<f64>> = (0..speeds.len()).map(|s| solved[s][j].as_ref().map(|x| parts[s][m].force(x))).collect();
                let k_own = parts[0].iter().filter(|x| x.excited()).map(|x| x.k).fold(0.0, f64::max);
                let factor = amp.iter().map(|a| a.map(|a| a / (k_own * e))).collect();
                mesh_forces.push(MeshForce { excitation: j, mesh: part.name.clone(), stage: p.stages[part.stage].name.clone(), factor, amplitude_n: amp, excited: part.excited() });
            }
        }
        Ok(Results { speeds_rpm: speeds, coriolis, amplitude_m: e, phasing, excitations: srcs.into_iter().map(|s| s.ex).collect(), responses, mesh_forces })
    }

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }
}

/// A response below this fraction of the error E is rounding (a mesh phasing that cancels it): exactly 0.
const NONE: f64 = 1e-9;

/// Each coordinate's response to each source over the speeds (`solved[speed][source]`), errors of
/// amplitude `e`.
fn responses(speeds: &[f64], n_src: usize, coords: &[usize], labels: &[String], solved: &[Vec<Option<Vec<C64>>>], e: f64) -> Vec<Response> {
    let one = |i: usize, j: usize| {
        let at: Vec<Option<C64>> =
            solved.iter().map(|row| row[j].as_ref().map(|x| if x[i].norm() < NONE * e { C64::new(0.0, 0.0) } else { x[i] })).collect();
        let amplitude: Vec<Option<f64>> = at.iter().map(|x| x.map(|x| x.norm())).collect();
        let peak = amplitude.iter().zip(speeds).filter_map(|(a, &s)| a.filter(|a| *a > 0.0).map(|a| (s, a))).max_by(|a, b| a.1.total_cmp(&b.1)).map(|(s, _)| s);
        Response {
            coordinate: labels[i].clone(),
            excitation: j,
            amplitude,
            phase_rad: at.iter().map(|x| x.map(|x| if x.norm() > 0.0 { x.arg() } else { 0.0 })).collect(),
            peak_speed_rpm: peak,
        }
    };
    coords.iter().flat_map(|&i| (0..n_src).map(move |j| one(i, j))).collect()
}

/// The report: what was excited, the peak of each response, the responses and the dynamic factors against
/// speed.
fn present(r: &Results) -> Vec<Block> {
    let unit = |c: &str| if c.ends_with(".θ") { "rad" } else { "m" };
    let mut blocks = vec![Block::Text(format!(
        "Steady response to a transmission error of {} µm on {} over {} input speeds from {} to {} rpm, every planetary stage in its own carrier frame{}; planets {}. Each stage's meshes are excited at their own mesh frequency (the stages' frequencies are in general incommensurate, so each excitation is a line of its own and the responses are not summed). A zero frequency (the input at rest) has no steady state and is left blank; a response below 1e-9 of the error is 0, where the planets' mesh phasing cancels the force on that coordinate's modes (Parker's rule).",
        num::sig(r.amplitude_m * 1e6, 4),
        r.excitations.iter().map(|x| x.name.as_str()).collect::<Vec<_>>().join(", "),
        r.speeds_rpm.len(),
        num::short(r.speeds_rpm.first().copied().unwrap_or(0.0)),
        num::short(r.speeds_rpm.last().copied().unwrap_or(0.0)),
        if r.coriolis { " with Coriolis terms" } else { ", without Coriolis terms" },
        match r.phasing {
            Phasing::Mesh => "at their mesh phases",
            Phasing::InPhase => "in phase",
        }
    ))];
    let rows = r
        .responses
        .iter()
        .map(|x| {
            let top = x.amplitude.iter().flatten().copied().fold(None, |a: Option<f64>, v| Some(a.map_or(v, |a| a.max(v))));
            let at = x.peak_speed_rpm;
            let ex = &r.excitations[x.excitation];
            vec![
                Cell::text(format!("{} ({})", x.coordinate, unit(&x.coordinate))),
                Cell::text(ex.name.clone()),
                top.map_or(Cell::missing("—"), |v| Cell::sig(v, 4)),
                at.map_or(Cell::missing("—"), |v| Cell::sig(v, 6)),
                at.map_or(Cell::missing("—"), |v| Cell::sig(ex.hz_per_rpm * v.abs(), 6)),
            ]
        })
        .collect();
    blocks.push(Block::Table(Table::new(
        "The largest response of each coordinate to each excitation over the speeds: where a mesh harmonic meets a mode the coordinate takes part in",
        vec![Column::keyed("Coordinate (unit)", "coordinate"), Column::keyed("Excitation", "excitation"), Column::keyed("Largest amplitude", "peak_amplitude"), Column::keyed("At input speed (rpm)", "peak_speed_rpm"), Column::keyed("Excitation frequency (Hz)", "peak_frequency_hz")],
        rows,
    )));
    blocks.extend(figures(r));
    blocks
}

/// One figure per response coordinate (amplitude against input speed, one line per excitation) and the
/// dynamic factor of each excited mesh.
fn figures(r: &Results) -> Vec<Block> {
    let mut coords: Vec<&str> = r.responses.iter().map(|x| x.coordinate.as_str()).collect();
    coords.dedup();
    let plots = coords
        .iter()
        .map(|c| {
            let series = r
                .responses
                .iter()
                .filter(|x| x.coordinate == *c)
                .map(|x| Series { name: r.excitations[x.excitation].name.clone(), colour: x.excitation, points: line(&r.speeds_rpm, &x.amplitude), style: Style::Line })
                .collect();
            let unit = if c.ends_with(".θ") { "rad" } else { "m" };
            Plot::Xy(XyPlot { y_log: true, ..XyPlot::new(format!("Response of {c}"), "Input speed (rpm)", format!("Amplitude ({unit})"), series) })
        })
        .collect();
    let mut out = vec![Block::Figures { caption: "Steady amplitude of each response coordinate against the input speed, one line per excitation (a stage's mesh at one harmonic, its own frequency); the peaks are where that harmonic meets a mode of the train".into(), plots }];
    let own: Vec<Series> = r
        .mesh_forces
        .iter()
        .filter(|m| m.excited && r.excitations[m.excitation].harmonic == r.excitations.iter().filter(|x| x.stage == m.stage).map(|x| x.harmonic).min().unwrap_or(1))
        .map(|m| Series { name: format!("{} under {}", m.mesh, r.excitations[m.excitation].name), colour: m.excitation, points: line(&r.speeds_rpm, &m.factor), style: Style::Line })
        .collect();
    if !own.is_empty() {
        out.push(Block::Figures {
            caption: "Dynamic factor of each excited mesh under its own error at its lowest harmonic: the largest mesh force over its planets divided by k·E, the force of the same error on a rigid train (1 far below every mode)".into(),
            plots: vec![Plot::Xy(XyPlot { y_log: true, ..XyPlot::new("Dynamic factor of the excited meshes", "Input speed (rpm)", "Mesh force / k·E (–)", own) })],
        });
    }
    out
}

/// (speed, value) points, skipping the missing ones.
fn line(speeds: &[f64], v: &[Option<f64>]) -> Vec<(f64, f64)> {
    speeds.iter().zip(v).filter_map(|(&s, a)| a.filter(|a| *a > 0.0).map(|a| (s, a))).collect()
}
