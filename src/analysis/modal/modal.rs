//! `kind: modal` — natural frequencies, damping ratios, mode shapes, mode types and multiplicities
//! (thesis 3.4, 4.8, 5.2), in the fixed or rotating frame at one carrier speed, optionally repeated
//! `over` a parameter (Table 3-2's layout: one column per value).

use crate::analysis::{Kind, Block, Cell, Column, Datum, RunCtx, Table, Tidy};
use crate::error::Result;
use crate::model::modes::{self, Mode, ModeType, Solver};
use crate::model::{self, BodyId, Dir, Frame, GearModel};
use crate::num;
use crate::plot::{BodyDraw, ModeShape, Plot, Series, Shape, Style, XyPlot};
use crate::input::budget::{self, Cost};
use crate::input::{CheckCtx, S};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use crate::analysis::common::TYPES;
use crate::analysis::common::check_frame_speed;
use crate::analysis::common::type_colour;

/// `modal` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// `fixed` or `rotating` (default: rotating when `speed_rpm` is not 0, fixed otherwise).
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

pub use crate::input::values::FrameSpec;

impl Spec {
    fn frame(&self) -> Frame {
        crate::input::values::frame_or_default(self.frame.as_ref(), &[self.speed()])
    }
    fn speed(&self) -> f64 {
        self.speed_rpm.as_ref().map(|s| s.value).unwrap_or(0.0)
    }
    fn tol(&self) -> f64 {
        self.multiplicity_rel_tol.as_ref().map(|t| t.value).unwrap_or(modes::MULTIPLICITY_REL_TOL)
    }
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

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

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        self.solve(ctx)
    }
}

/// Natural frequencies, damping ratios, types and shapes, for the gear or for each `over` value.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The frame of the equations.
    pub frame: Frame,
    /// Carrier speed, rpm.
    pub speed_rpm: f64,
    /// Whether the Coriolis term is kept.
    pub coriolis: bool,
    /// Which eigensolver gave the modes.
    pub solver: Solver,
    /// The degrees of freedom, in the order of each shape's components (without `over`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub dofs: Option<Vec<String>>,
    /// The planets' angles, degrees (without `over`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub planet_angles_deg: Option<Vec<f64>>,
    /// The modes in frequency order (without `over`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub modes: Option<Vec<ModeResult>>,
    /// The radii the geometry file places the bodies at (without `over`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub radii: Option<crate::model::geometry::Radii>,
    /// The parameter `over` varies.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub over: Option<OverPath>,
    /// One case per `over` value.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cases: Option<Vec<OverCase>>,
    /// The mode numbers whose shapes are drawn.
    pub shapes_drawn: Vec<usize>,
    /// With `over`: the index of the case whose shapes are drawn.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shapes_case: Option<usize>,
}

/// The parameter of an `over` sweep.
#[derive(Debug, Serialize, JsonSchema)]
pub struct OverPath {
    /// Its spec path, e.g. `gear.planets`.
    pub path: String,
}

/// The modes at one `over` value.
#[derive(Debug, Serialize, JsonSchema)]
pub struct OverCase {
    /// The parameter's value.
    pub value: Option<f64>,
    /// The degrees of freedom.
    pub dofs: Vec<String>,
    /// The planets' angles, degrees.
    pub planet_angles_deg: Vec<f64>,
    /// The modes in frequency order.
    pub modes: Vec<ModeResult>,
}

/// One mode.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct ModeResult {
    /// Mode number (1-based, frequency order).
    pub index: usize,
    /// Natural frequency, Hz (damped: Im(s)/2π).
    pub frequency_hz: Option<f64>,
    /// Damping ratio ζ = −Re(s)/|s|.
    pub damping_ratio: Option<f64>,
    /// How its pole behaves.
    pub stability: modes::Stability,
    /// Its Lin & Parker type.
    #[serde(rename = "type")]
    pub kind: ModeType,
    /// How many modes share its frequency.
    pub multiplicity: usize,
    /// The pole s [Re 1/s, Im rad/s].
    pub pole: [Option<f64>; 2],
    /// Whether its pole pair is real (no oscillation).
    pub real_pole: bool,
    /// The shape (real part), largest component +1, in the order of `dofs`.
    pub shape: Vec<Option<f64>>,
    /// The shape's imaginary part, when it has one.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub shape_imag: Option<Vec<Option<f64>>>,
}

impl ModeResult {
    fn frequency(&self) -> f64 {
        self.frequency_hz.unwrap_or(f64::NAN)
    }
}

/// The typed modes of one solve.
pub fn mode_results(modes: &[Mode]) -> Vec<ModeResult> {
    let stab = modes::stabilities(modes);
    modes
        .iter()
        .enumerate()
        .map(|(i, m)| ModeResult {
            index: i + 1,
            frequency_hz: num::json(m.frequency_hz),
            damping_ratio: num::json(m.damping_ratio),
            stability: stab[i],
            kind: m.kind,
            multiplicity: m.multiplicity,
            pole: [num::json(m.pole.re), num::json(m.pole.im)],
            real_pole: m.real_pair,
            shape: m.shape.iter().map(|c| num::json(c.re)).collect(),
            shape_imag: m.shape.iter().any(|c| c.im != 0.0).then(|| m.shape.iter().map(|c| num::json(c.im)).collect()),
        })
        .collect()
}

fn dof_labels(m: &GearModel) -> Vec<String> {
    m.dofs.iter().map(|d| d.label()).collect()
}

fn angles_deg(m: &GearModel) -> Vec<f64> {
    m.psi.iter().map(|p| p.to_degrees()).collect()
}

impl Spec {
    fn solve(&self, ctx: &RunCtx) -> Result<Results> {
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
        let mut r = Results { frame, speed_rpm: rpm, coriolis, solver, dofs: None, planet_angles_deg: None, modes: None, radii: None, over: None, cases: None, shapes_drawn: Vec::new(), shapes_case: None };
        match ctx.over {
            None => {
                let (_, m, modes) = &cases[0];
                r.dofs = Some(dof_labels(m));
                r.planet_angles_deg = Some(angles_deg(m));
                r.modes = Some(mode_results(modes));
                r.radii = Some(crate::model::geometry::radii(ctx.gear()?));
                r.shapes_drawn = self.shape_list(modes.len());
            }
            Some((path, _)) => {
                let want = self.shapes_case.as_ref().map(|s| s.value);
                let pick = cases.iter().position(|(v, _, _)| want.is_none() || *v == want).unwrap_or(0);
                r.shapes_drawn = self.shape_list(cases[pick].2.len());
                r.shapes_case = Some(pick);
                r.over = Some(OverPath { path: path.clone() });
                r.cases = Some(cases.iter().map(|(v, m, modes)| OverCase { value: *v, dofs: dof_labels(m), planet_angles_deg: angles_deg(m), modes: mode_results(modes) }).collect());
            }
        }
        Ok(r)
    }

    fn shape_list(&self, n: usize) -> Vec<usize> {
        match &self.shapes {
            Some(s) => s.value.iter().map(|&i| i as usize).filter(|&i| i <= n).collect(),
            None => (1..=n.min(6)).collect(),
        }
    }
}

/// The text, the tables of modes, the `over` table and figure, and the mode shapes.
pub fn present(r: &Results) -> Vec<Block> {
    let mut blocks = vec![Block::Text(describe(r.frame, r.speed_rpm, r.coriolis, r.solver))];
    if let (Some(dofs), Some(angles), Some(modes), Some(radii)) = (&r.dofs, &r.planet_angles_deg, &r.modes, &r.radii) {
        blocks.push(Block::Table(modes_table(modes, "Natural frequencies and mode types", r.solver)));
        blocks.push(shapes_block(dofs, angles, modes, &r.shapes_drawn));
        let (bodies, list) = on_geometry(dofs, angles, radii, modes);
        blocks.push(Block::File {
            path: "modes.uff".into(),
            caption: format!("The gear's geometry (UFF 2420, 2411 and 82: nodes carrier 1, ring 2, sun 3, planet n 3 + n at their centres, body b's rim nodes 1000·b + 1, … on its base circle, the carrier's at its pins; {}) and the modes as UFF 55 nodal translations in the global axes (normal modes, or complex modes with their poles where the shapes are complex; a body's rotation u = r·θ is its rim's tangential motion), for test software to animate and to compare with identified modes", crate::analysis::common::geometry::radii_text(radii)),
            contents: crate::analysis::common::geometry::modes_uff("gearlab model modes", &bodies, dofs, &list).into_bytes(),
        });
        blocks.push(Block::File {
            path: "modes.mat".into(),
            caption: "The same geometry and modes for MATLAB (MAT level 5: load modes.mat in MATLAB): node, node_xyz (m), trace_lines (node pairs), dof_node and dof_dir (each row of a shape: 1 x, 2 y, 3 z), mode, frequency_hz, damping_ratio, pole (rad/s, where the shapes are complex) and shapes (nodal translations, a column a mode), in double precision".into(),
            contents: crate::analysis::common::geometry::modes_mat("gearlab model modes", &bodies, dofs, &list),
        });
    }
    if let (Some(over), Some(cases)) = (&r.over, &r.cases) {
        let path = &over.path;
        blocks.push(Block::Table(over_table(path, cases)));
        blocks.push(Block::Figures { caption: format!("Natural frequencies against {path}, by mode type"), plots: vec![over_plot(path, cases)] });
        let pick = &cases[r.shapes_case.unwrap_or(0).min(cases.len() - 1)];
        blocks.push(Block::Text(format!("Mode shapes below are for {path} = {}.", num::short(pick.value.unwrap_or(0.0)))));
        blocks.push(shapes_block(&pick.dofs, &pick.planet_angles_deg, &pick.modes, &r.shapes_drawn));
        for c in cases {
            blocks.push(Block::Table(modes_table(&c.modes, &format!("All modes for {path} = {}", num::short(c.value.unwrap_or(0.0))), r.solver)));
        }
    }
    blocks
}

/// The gear's bodies and its modes on their coordinates, for the geometry files.
fn on_geometry(
    dofs: &[String],
    angles_deg: &[f64],
    radii: &crate::model::geometry::Radii,
    modes: &[ModeResult],
) -> (Vec<crate::recording::uff::geometry::Body>, Vec<crate::analysis::common::geometry::ModeOut>) {
    use crate::analysis::common::geometry::bodies;
    use crate::numerics::C64;
    let ring = dofs.iter().any(|d| d.starts_with("ring."));
    let list: Vec<_> = modes
        .iter()
        .map(|m| {
            let imag = |k: usize| m.shape_imag.as_ref().and_then(|v| v.get(k).copied().flatten()).unwrap_or(0.0);
            let shape: Vec<C64> = m.shape.iter().enumerate().map(|(k, v)| C64::new(v.unwrap_or(0.0), imag(k))).collect();
            let pole = match (&m.shape_imag, m.pole) {
                (Some(_), [Some(re), Some(im)]) => Some(C64::new(re, im)),
                _ => None,
            };
            (m.index, m.frequency_hz.unwrap_or(0.0), m.damping_ratio.unwrap_or(0.0), pole, shape)
        })
        .collect();
    (bodies(angles_deg, radii, ring), list)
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

/// The table of modes (shared with the kinds that list modes).
pub fn modes_table(modes: &[ModeResult], caption: &str, solver: Solver) -> Table {
    let mut columns = vec![Column::new("Mode"), Column::new("Frequency (Hz)")];
    if solver == Solver::StateSpace {
        columns.push(Column::keyed("Damping ratio (–)", "damping_ratio"));
        columns.push(Column::new("Stability"));
    }
    columns.extend([Column::new("Type"), Column::new("Multiplicity")]);
    let rows = modes
        .iter()
        .map(|m| {
            let mut r = vec![Cell::int(m.index), Cell::fixed(m.frequency(), 2)];
            if solver == Solver::StateSpace {
                // A rigid-body or divergent real pair has no damping ratio to show.
                let none = m.real_pole && matches!(m.stability, modes::Stability::RigidBody | modes::Stability::Divergence);
                r.push(if none { Cell::missing("—") } else { Cell::fixed(m.damping_ratio.unwrap_or(f64::NAN), 5) });
                r.push(Cell::text(m.stability.word()));
            }
            r.push(Cell::text(m.kind.name()));
            r.push(Cell::int(m.multiplicity));
            r
        })
        .collect();
    Table::new(caption, columns, rows)
}

/// Distinct frequencies of one type (one entry per multiplicity group).
fn distinct(modes: &[ModeResult], kind: ModeType) -> Vec<&ModeResult> {
    let mut out: Vec<&ModeResult> = Vec::new();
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

/// Table 3-2's layout: rows grouped by mode type, one column per `over` value, each distinct frequency once;
/// as data, one row per value, type and distinct frequency.
fn over_table(path: &str, cases: &[OverCase]) -> Table {
    let mut columns = vec![Column::keyed("Mode type", "type"), Column::keyed("Multiplicity", "multiplicity")];
    columns.extend(cases.iter().map(|c| Column::new(format!("{} = {} (Hz)", param_label(path), num::short(c.value.unwrap_or(0.0))))));
    let mut rows = Vec::new();
    let mut tidy = Vec::new();
    for kind in TYPES {
        let lists: Vec<Vec<&ModeResult>> = cases.iter().map(|c| distinct(&c.modes, kind)).collect();
        let len = lists.iter().map(|l| l.len()).max().unwrap_or(0);
        for r in 0..len {
            let mults: std::collections::BTreeSet<usize> = lists.iter().filter_map(|l| l.get(r)).map(|m| m.multiplicity).collect();
            let mult = mults.iter().map(|m| m.to_string()).collect::<Vec<_>>().join("/");
            let mut row = vec![Cell::text(if r == 0 { kind.name() } else { "" }), Cell::text(mult)];
            row.extend(lists.iter().map(|l| l.get(r).map(|m| Cell::fixed(m.frequency(), 1)).unwrap_or_else(|| Cell::missing(""))));
            rows.push(row);
            for (c, l) in cases.iter().zip(&lists) {
                if let Some(m) = l.get(r) {
                    tidy.push(vec![Datum::Num(c.value.unwrap_or(f64::NAN)), Datum::Text(kind.name().into()), Datum::Num((r + 1) as f64), Datum::Num(m.multiplicity as f64), Datum::Num(m.frequency())]);
                }
            }
        }
    }
    let value_key = num::snake(path);
    Table::new(format!("Distinct natural frequencies by mode type for each value of {path} (the layout of thesis Table 3-2)"), columns, rows)
        .with_tidy(Tidy { columns: vec![value_key, "type".into(), "rank".into(), "multiplicity".into(), "frequency_hz".into()], rows: tidy })
}

fn over_plot(path: &str, cases: &[OverCase]) -> Plot {
    let series = TYPES
        .iter()
        .enumerate()
        .filter_map(|(ci, &kind)| {
            let points: Vec<(f64, f64)> = cases
                .iter()
                .flat_map(|c| distinct(&c.modes, kind).into_iter().map(move |mm| (c.value.unwrap_or(0.0), mm.frequency())))
                .collect();
            (!points.is_empty()).then(|| Series { name: kind.name().into(), colour: ci, points, style: Style::Points })
        })
        .collect();
    let mut p = XyPlot::new("Natural frequencies by mode type", model::param_axis_label(path, path), "Frequency (Hz)", series);
    p.x_integer = path == "gear.planets";
    Plot::Xy(p)
}

/// A short label for a parameter path in table headers: `gear.planets` reads as N.
fn param_label(path: &str) -> &str {
    if path == "gear.planets" {
        "N"
    } else {
        path
    }
}

fn shapes_block(dofs: &[String], angles_deg: &[f64], modes: &[ModeResult], which: &[usize]) -> Block {
    let plots = which.iter().filter_map(|&i| modes.get(i - 1).map(|mode| Plot::ModeShape(drawing(dofs, angles_deg, mode)))).collect();
    Block::Figures {
        caption: "Mode shapes: undeformed gear in grey, displaced gear in colour (carrier as the polygon through the planet pins, radial ticks show rotation; schematic radii, displacements scaled to the largest component)".into(),
        plots,
    }
}

/// A schematic drawing of the gear displaced by a mode, from the degrees of freedom (`sun.x`,
/// `planet1.tangential`, …), the planets' angles and the mode's shape.
pub fn drawing(dofs: &[String], angles_deg: &[f64], mode: &ModeResult) -> ModeShape {
    const R_PIN: f64 = 0.62;
    const R_SUN: f64 = 0.3;
    const R_PLANET: f64 = 0.28;
    const SCALE: f64 = 0.14;
    let index = |b: BodyId, d: Dir| dofs.iter().position(|l| *l == model::Dof { body: b, dir: d }.label());
    let q = |b: BodyId, d: Dir| index(b, d).and_then(|i| mode.shape.get(i).copied().flatten()).unwrap_or(0.0);
    let big = mode.shape.iter().fold(0.0f64, |a, c| a.max(c.unwrap_or(0.0).abs())).max(1e-300);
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
    if index(BodyId::Ring, Dir::X).is_some() {
        bodies.push(central(BodyId::Ring, 1.0, Shape::Circle));
    }
    bodies.push(central(BodyId::Carrier, R_PIN, Shape::Carrier));
    bodies.push(central(BodyId::Sun, R_SUN, Shape::Circle));
    let mut pins = Vec::new();
    for (n, &deg) in angles_deg.iter().enumerate() {
        let psi = deg.to_radians();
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
        title: format!("Mode {}: {} Hz", mode.index, num::fixed(mode.frequency(), 1)),
        subtitle: format!("{} mode, multiplicity {}", mode.kind.name(), mode.multiplicity),
        bodies,
        pins,
    }
}
