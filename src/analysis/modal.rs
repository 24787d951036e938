//! `kind: modal` — natural frequencies, damping ratios, mode shapes, mode types and multiplicities
//! (thesis 3.4, 4.8, 5.2), in the fixed or rotating frame at one carrier speed, optionally repeated
//! `over` a parameter (Table 3-2's layout: one column per value).

use super::{Analysis, Block, Output, RunCtx, Table};
use crate::error::Result;
use crate::model::modes::{self, Mode, ModeType, Solver};
use crate::model::{self, BodyId, Dir, Frame, GearModel};
use crate::num;
use crate::plot::{BodyDraw, ModeShape, Plot, Series, Shape, Style, XyPlot};
use crate::spec::budget::{self, Cost};
use crate::spec::{CheckCtx, S};
use serde::Deserialize;
use serde_json::{json, Value};

/// `modal` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// `fixed` (default) or `rotating`.
    #[serde(default)]
    pub frame: Option<S<FrameSpec>>,
    /// Carrier speed in rpm (rotating frame only; default 0).
    #[serde(default)]
    pub speed_rpm: Option<S<f64>>,
    /// Keep the Coriolis term Ω·G (default true); false is the thesis's eq. 3.72 reading.
    #[serde(default)]
    pub coriolis: Option<bool>,
    /// Relative tolerance for grouping repeated frequencies (default 1e-6).
    #[serde(default)]
    pub multiplicity_rel_tol: Option<S<f64>>,
    /// Mode numbers (1-based, in frequency order) whose shapes are drawn (default 1–6).
    #[serde(default)]
    pub shapes: Option<S<Vec<i64>>>,
    /// With `over`: the value whose shapes are drawn (default the first).
    #[serde(default)]
    pub shapes_case: Option<S<f64>>,
}

/// The frame as written in specs.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum FrameSpec {
    /// Fixed frame.
    Fixed,
    /// Rotating frame.
    Rotating,
}

impl FrameSpec {
    /// The model's frame.
    pub fn frame(self) -> Frame {
        match self {
            FrameSpec::Fixed => Frame::Fixed,
            FrameSpec::Rotating => Frame::Rotating,
        }
    }
}

impl Spec {
    fn frame(&self) -> Frame {
        self.frame.as_ref().map(|f| f.value.frame()).unwrap_or(Frame::Fixed)
    }
    fn speed(&self) -> f64 {
        self.speed_rpm.as_ref().map(|s| s.value).unwrap_or(0.0)
    }
    fn tol(&self) -> f64 {
        self.multiplicity_rel_tol.as_ref().map(|t| t.value).unwrap_or(modes::MULTIPLICITY_REL_TOL)
    }
}

/// The rotating frame at non-zero speed needs isotropic central bearings: anisotropic ones make the
/// equations time-periodic. Shared by every analysis that uses the rotating frame.
pub(crate) fn check_isotropic<T>(ctx: &CheckCtx, at: &S<T>, field: &str) -> Result<()> {
    if model::build(ctx.gear()?).anisotropic_central {
        return Err(ctx.error(at, field, "anisotropic central bearings make the rotating-frame equations time-periodic, not time-invariant", Some("use isotropic bearings (`k`, `c`) in the rotating frame, or `frame: fixed` (the thesis evaluates anisotropic cases only in the fixed frame)".into())));
    }
    Ok(())
}

/// Checks frame/speed combinations shared by every analysis that solves modes at a speed.
pub(crate) fn check_frame_speed(ctx: &CheckCtx, frame: Frame, speed: Option<&S<f64>>) -> Result<()> {
    let Some(s) = speed else { return Ok(()) };
    if !s.value.is_finite() || s.value.abs() > 1e6 {
        return Err(ctx.error(s, "speed_rpm", format!("must be a finite carrier speed up to 1e6 rpm, got {}", s.value), None));
    }
    if frame == Frame::Fixed && s.value != 0.0 {
        return Err(ctx.error(s, "speed_rpm", "the fixed-frame equations (eq. 3.23) have no speed terms", Some("use `frame: rotating` to include Coriolis and centripetal terms, or drop `speed_rpm`".into())));
    }
    if frame == Frame::Rotating && s.value != 0.0 {
        check_isotropic(ctx, s, "speed_rpm")?;
    }
    Ok(())
}

impl Analysis for Spec {
    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let (bytes, flops) = budget::eigen_cost(1.0, ctx.dofs());
        Cost { bytes, flops, driver: None, detail: format!("one eigenproblem of a {} DOF model", ctx.dofs()) }
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        check_frame_speed(ctx, self.frame(), self.speed_rpm.as_ref())?;
        if let Some(t) = &self.multiplicity_rel_tol {
            if !(t.value > 0.0 && t.value < 0.1) {
                return Err(ctx.error(t, "multiplicity_rel_tol", format!("must be between 0 and 0.1, got {}", t.value), Some("1e-6 groups numerically equal frequencies".into())));
            }
        }
        if let Some(c) = &self.shapes_case {
            match ctx.over {
                None => return Err(ctx.error(c, "shapes_case", "`shapes_case` picks one `over` value; this analysis has no `over`", None)),
                Some((path, values)) if !values.contains(&c.value) => {
                    return Err(ctx.error(c, "shapes_case", format!("{} is not one of the `over` values of {path}", c.value), Some(format!("one of {}", values.iter().take(12).map(|v| num::short(*v)).collect::<Vec<_>>().join(", ")))));
                }
                _ => {}
            }
        }
        if let Some(s) = &self.shapes {
            let n = model::build(ctx.gear()?).n() as i64;
            if let Some(bad) = s.value.iter().find(|&&i| i < 1 || i > n) {
                return Err(ctx.error(s, "shapes", format!("mode {bad} does not exist; this gear has modes 1 to {n}"), None));
            }
        }
        Ok(())
    }

    fn run(&self, ctx: &RunCtx) -> Result<Output> {
        let (frame, rpm) = (self.frame(), self.speed());
        let omega = crate::num::rad_s(rpm);
        let coriolis = self.coriolis.unwrap_or(true);
        let mut cases = Vec::new();
        let mut solver = Solver::Symmetric;
        for case in ctx.cases()? {
            let m = model::build(&case.gear);
            let (modes, s) = modes::solve(&m, &m.system(frame, omega, coriolis), self.tol())?;
            if s == Solver::StateSpace {
                solver = s;
            }
            cases.push((case.value, m, modes));
        }
        let mut data = serde_json::Map::new();
        data.insert("frame".into(), json!(frame.name()));
        data.insert("speed_rpm".into(), json!(rpm));
        data.insert("coriolis".into(), json!(coriolis));
        data.insert("solver".into(), json!(solver));
        let mut blocks = vec![Block::Text(describe(frame, rpm, coriolis, solver))];
        match ctx.over {
            None => {
                let (_, m, modes) = &cases[0];
                data.insert("dofs".into(), json!(m.dofs.iter().map(|d| d.label()).collect::<Vec<_>>()));
                data.insert("modes".into(), modes_json(modes));
                blocks.push(Block::Table(modes_table(modes, "Natural frequencies and mode types", solver)));
                blocks.push(shapes_block(m, modes, self.shape_list(modes.len())));
            }
            Some((path, _)) => {
                data.insert("over".into(), json!({"path": path}));
                let arr: Vec<Value> = cases
                    .iter()
                    .map(|(v, m, modes)| json!({"value": v, "dofs": m.dofs.iter().map(|d| d.label()).collect::<Vec<_>>(), "modes": modes_json(modes)}))
                    .collect();
                data.insert("cases".into(), Value::Array(arr));
                blocks.push(Block::Table(over_table(path, &cases)));
                blocks.push(Block::Figures { caption: format!("Natural frequencies against {path}, by mode type"), plots: vec![over_plot(path, &cases)] });
                let want = self.shapes_case.as_ref().map(|s| s.value);
                let pick = cases.iter().find(|(v, _, _)| want.is_none() || *v == want).unwrap_or(&cases[0]);
                let (v, m, modes) = pick;
                blocks.push(Block::Text(format!("Mode shapes below are for {path} = {}.", num::short(v.unwrap_or(0.0)))));
                blocks.push(shapes_block(m, modes, self.shape_list(modes.len())));
                for (v, _, modes) in &cases {
                    blocks.push(Block::Table(modes_table(modes, &format!("All modes for {path} = {}", num::short(v.unwrap_or(0.0))), solver)));
                }
            }
        }
        Ok(Output { data, blocks })
    }
}

impl Spec {
    fn shape_list(&self, n: usize) -> Vec<usize> {
        match &self.shapes {
            Some(s) => s.value.iter().map(|&i| i as usize).filter(|&i| i <= n).collect(),
            None => (1..=n.min(6)).collect(),
        }
    }
}

fn describe(frame: Frame, rpm: f64, coriolis: bool, solver: Solver) -> String {
    let frame_txt = match frame {
        Frame::Fixed => "Fixed frame of reference (eq. 3.23).".to_string(),
        Frame::Rotating => format!(
            "Rotating (carrier) frame of reference (eq. 3.50) at {} rpm{}.",
            num::sig(rpm, 6),
            if coriolis { ", Coriolis and centripetal terms included" } else { ", Coriolis term neglected (eq. 3.72)" }
        ),
    };
    let solver_txt = match solver {
        Solver::Symmetric => "Undamped and non-gyroscopic: solved as the symmetric generalized eigenproblem K φ = ω² M φ.",
        Solver::StateSpace => "Damped or gyroscopic: solved in first-order state-space form; frequencies are damped frequencies Im(s)/2π and damping ratios ζ = −Re(s)/|s| (eq. 4.24).",
    };
    format!("{frame_txt} {solver_txt} Mode types follow Lin & Parker: rotational (central members do not translate), translational (central members do not rotate), planet (central members at rest).")
}

fn modes_json(modes: &[Mode]) -> Value {
    let stab = modes::stabilities(modes);
    Value::Array(
        modes
            .iter()
            .enumerate()
            .map(|(i, m)| {
                let mut o = serde_json::Map::new();
                o.insert("index".into(), json!(i + 1));
                o.insert("frequency_hz".into(), json!(num::json(m.frequency_hz)));
                o.insert("damping_ratio".into(), json!(num::json(m.damping_ratio)));
                o.insert("stability".into(), json!(stab[i]));
                o.insert("type".into(), json!(m.kind));
                o.insert("multiplicity".into(), json!(m.multiplicity));
                o.insert("pole".into(), json!([num::json(m.pole.re), num::json(m.pole.im)]));
                o.insert("shape".into(), json!(m.shape.iter().map(|c| num::json(c.re)).collect::<Vec<_>>()));
                if m.shape.iter().any(|c| c.im != 0.0) {
                    o.insert("shape_imag".into(), json!(m.shape.iter().map(|c| num::json(c.im)).collect::<Vec<_>>()));
                }
                Value::Object(o)
            })
            .collect(),
    )
}

fn modes_table(modes: &[Mode], caption: &str, solver: Solver) -> Table {
    let mut columns = vec!["Mode".to_string(), "Frequency (Hz)".into()];
    if solver == Solver::StateSpace {
        columns.push("Damping ratio (–)".into());
        columns.push("Stability".into());
    }
    columns.extend(["Type".to_string(), "Multiplicity".into()]);
    let stab = modes::stabilities(modes);
    let rows = modes
        .iter()
        .enumerate()
        .map(|(i, m)| {
            let mut r = vec![(i + 1).to_string(), num::fixed(m.frequency_hz, 2)];
            if solver == Solver::StateSpace {
                // A rigid-body or divergent real pair has no damping ratio to show.
                let none = m.real_pair && matches!(stab[i], modes::Stability::RigidBody | modes::Stability::Divergence);
                r.push(if none { "—".into() } else { num::fixed(m.damping_ratio, 5) });
                r.push(stab[i].word().into());
            }
            r.push(m.kind.name().into());
            r.push(m.multiplicity.to_string());
            r
        })
        .collect();
    Table { caption: caption.into(), columns, rows }
}

/// Distinct frequencies of one type (one entry per multiplicity group).
fn distinct(modes: &[Mode], kind: ModeType) -> Vec<&Mode> {
    let mut out: Vec<&Mode> = Vec::new();
    let mut i = 0;
    while i < modes.len() {
        let m = &modes[i];
        let group = &modes[i..i + m.multiplicity];
        if let Some(first) = group.iter().find(|g| g.kind == kind) {
            out.push(first);
        }
        i += m.multiplicity.max(1);
    }
    out
}

const TYPES: [ModeType; 4] = [ModeType::Rotational, ModeType::Translational, ModeType::Planet, ModeType::Mixed];

/// Table 3-2's layout: rows grouped by mode type, one column per `over` value, each distinct frequency once.
fn over_table(path: &str, cases: &[(Option<f64>, GearModel, Vec<Mode>)]) -> Table {
    let mut columns = vec!["Mode type".to_string(), "Multiplicity".into()];
    columns.extend(cases.iter().map(|(v, _, _)| format!("{} = {} (Hz)", param_label(path), num::short(v.unwrap_or(0.0)))));
    let mut rows = Vec::new();
    for kind in TYPES {
        let lists: Vec<Vec<&Mode>> = cases.iter().map(|(_, _, m)| distinct(m, kind)).collect();
        let len = lists.iter().map(|l| l.len()).max().unwrap_or(0);
        for r in 0..len {
            let mults: std::collections::BTreeSet<usize> = lists.iter().filter_map(|l| l.get(r)).map(|m| m.multiplicity).collect();
            let mult = mults.iter().map(|m| m.to_string()).collect::<Vec<_>>().join("/");
            let mut row = vec![if r == 0 { kind.name().to_string() } else { String::new() }, mult];
            row.extend(lists.iter().map(|l| l.get(r).map(|m| num::fixed(m.frequency_hz, 1)).unwrap_or_default()));
            rows.push(row);
        }
    }
    Table { caption: format!("Distinct natural frequencies by mode type for each value of {path} (the layout of thesis Table 3-2)"), columns, rows }
}

fn over_plot(path: &str, cases: &[(Option<f64>, GearModel, Vec<Mode>)]) -> Plot {
    let series = TYPES
        .iter()
        .enumerate()
        .filter_map(|(ci, &kind)| {
            let points: Vec<(f64, f64)> = cases
                .iter()
                .flat_map(|(v, _, m)| distinct(m, kind).into_iter().map(move |mm| (v.unwrap_or(0.0), mm.frequency_hz)))
                .collect();
            (!points.is_empty()).then(|| Series { name: kind.name().into(), colour: ci, points, style: Style::Points })
        })
        .collect();
    Plot::Xy(XyPlot::new("Natural frequencies by mode type", path, "Frequency (Hz)", series))
}

/// A short label for a parameter path in table headers: `gear.planets` reads as N.
fn param_label(path: &str) -> &str {
    if path == "gear.planets" {
        "N"
    } else {
        path
    }
}

/// Colour index of a mode type, the same in every figure.
pub fn type_colour(kind: ModeType) -> usize {
    TYPES.iter().position(|&t| t == kind).unwrap_or(3)
}

fn shapes_block(m: &GearModel, modes: &[Mode], which: Vec<usize>) -> Block {
    let plots = which.iter().filter_map(|&i| modes.get(i - 1).map(|mode| Plot::ModeShape(drawing(m, mode, i)))).collect();
    Block::Figures {
        caption: "Mode shapes: undeformed gear in grey, displaced gear in colour (carrier as the polygon through the planet pins, radial ticks show rotation; schematic radii, displacements scaled to the largest component)".into(),
        plots,
    }
}

/// A schematic drawing of the gear displaced by a mode.
pub fn drawing(m: &GearModel, mode: &Mode, index: usize) -> ModeShape {
    const R_PIN: f64 = 0.62;
    const R_SUN: f64 = 0.3;
    const R_PLANET: f64 = 0.28;
    const SCALE: f64 = 0.14;
    let q = |b: BodyId, d: Dir| m.index(b, d).map(|i| mode.shape[i].re).unwrap_or(0.0);
    let big = mode.shape.iter().fold(0.0f64, |a, c| a.max(c.re.abs())).max(1e-300);
    let k = SCALE / big;
    let colour = type_colour(mode.kind);
    let mut bodies = Vec::new();
    let central = |b: BodyId, radius: f64, shape: Shape| BodyDraw {
        name: b.name(),
        shape,
        centre: (0.0, 0.0),
        radius,
        shift: (k * q(b, Dir::X), k * q(b, Dir::Y)),
        turn: k * q(b, Dir::U) / radius.max(R_PIN),
        colour,
    };
    if m.index(BodyId::Ring, Dir::X).is_some() {
        bodies.push(central(BodyId::Ring, 1.0, Shape::Circle));
    }
    bodies.push(central(BodyId::Carrier, R_PIN, Shape::Carrier));
    bodies.push(central(BodyId::Sun, R_SUN, Shape::Circle));
    let mut pins = Vec::new();
    for (n, &psi) in m.psi.iter().enumerate() {
        let b = BodyId::Planet(n + 1);
        let (zeta, eta) = (q(b, Dir::X), q(b, Dir::Y));
        let (s, c) = psi.sin_cos();
        let centre = (R_PIN * c, R_PIN * s);
        pins.push(centre);
        bodies.push(BodyDraw {
            name: b.name(),
            shape: Shape::Circle,
            centre,
            radius: R_PLANET,
            shift: (k * (zeta * c - eta * s), k * (zeta * s + eta * c)),
            turn: psi + k * q(b, Dir::U) / R_PLANET,
            colour,
        });
    }
    // Central circles' ticks start at angle 0; planets' ticks point outwards.
    ModeShape {
        title: format!("Mode {index}: {} Hz", num::fixed(mode.frequency_hz, 1)),
        subtitle: format!("{} mode, multiplicity {}", mode.kind.name(), mode.multiplicity),
        bodies,
        pins,
    }
}
