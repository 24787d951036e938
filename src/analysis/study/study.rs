//! `kind: study` — design studies beyond the thesis's single-point analyses: a parameter grid and/or a
//! Monte Carlo sample over gear parameters, the natural frequencies of every case (tracked by mode type
//! and order within the type, not by sorted index), their statistics, the influence of each random
//! parameter, and the risk that a mesh or carrier harmonic meets a resonance anywhere in the operating
//! speed range.
//!
//! Cases are numbered `g·samples + i` (grid combination g, draw i). Draw i's random values come from
//! ChaCha8 seeded with `seed`, stream i, so every case is reproducible on its own: `--shard K/N` computes
//! the cases with number ≡ K (mod N) and `merge` reassembles exactly the same list, hence the same report.

use crate::model::kinematics::Member;
use crate::analysis::common::type_colour;
use crate::input::values::FrameSpec;
use crate::analysis::{Sharded, Kind, Block, Cell, Column, Datum, Output, RunCtx, Table};
use schemars::JsonSchema;
use crate::error::{Error, Result};
use crate::model::modes::ModeType;
use crate::model::Frame;
use crate::num;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::input::budget::Cost;
use crate::input::values::{check_grid, Grid};
use crate::input::{CheckCtx, S};
pub use super::inner::Band;
use super::inner::{Harmonic, Inner, Subject};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use serde_json::{json, Value};
use std::collections::BTreeMap;

/// The most cases one study may ask for (grid combinations × samples).
const MAX_CASES: u64 = 10_000_000;
/// The largest number of grid combinations (each gets its own statistics).
const MAX_GRID: u64 = 10_000;

/// `study` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// The varied parameters: random (`dist`) or grid (`values`) axes.
    pub vary: S<Vec<VarySpec>>,
    /// Random draws per grid combination (default 1000 with a random axis, 1 for a pure grid).
    #[serde(default)]
    pub samples: Option<S<u64>>,
    /// Seed of the random draws (default 0).
    #[serde(default)]
    pub seed: Option<u64>,
    /// The analysis run for every case: `{kind: modal, frame, speed_rpm, coriolis}`, or
    /// `{kind: campbell, speed_rpm: {from, to, points}, coriolis}` (tracked branches over speed).
    pub analysis: InnerSpec,
    /// The operating range and the excitation harmonics for the resonance risk.
    #[serde(default)]
    pub operating_range: Option<RangeSpec>,
    /// Relative margin around a natural frequency that counts as resonance (default 0.05, i.e. ±5 %).
    #[serde(default)]
    pub margin: Option<S<f64>>,
    /// Observed resonances to set beside the study (e.g. a measured peak at a speed).
    #[serde(default)]
    pub observed: Vec<ObservedSpec>,
    /// Write every case as `study-<id>-samples.csv` beside the report (default false).
    #[serde(default)]
    pub write_samples: Option<bool>,
}

/// One varied parameter.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VarySpec {
    /// A parameter path, e.g. `gear.mesh.sun_planet.k`.
    #[serde(default)]
    pub path: Option<S<String>>,
    /// Several paths that take the same value (e.g. both mesh stiffnesses).
    #[serde(default)]
    pub paths: Option<S<Vec<String>>>,
    /// A distribution (random axis).
    #[serde(default)]
    pub dist: Option<S<DistSpec>>,
    /// Grid values (grid axis).
    #[serde(default)]
    pub values: Option<S<Vec<f64>>>,
    /// A short name for tables and plots (default: the path).
    #[serde(default)]
    pub label: Option<String>,
    /// The drawn value multiplies each path's spec value (e.g. `dist: {uniform: [0.8, 1.2]}` for ±20 % on
    /// stiffnesses that differ); default false, the value replaces them.
    #[serde(default)]
    pub scale: Option<bool>,
}

/// A distribution.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase", deny_unknown_fields)]
pub enum DistSpec {
    /// Log-normal with a median and a coefficient of variation (std / mean).
    Lognormal {
        /// Median.
        median: f64,
        /// Coefficient of variation.
        cv: f64,
    },
    /// Uniform on [low, high].
    Uniform(f64, f64),
}

/// The analysis run per case.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InnerSpec {
    /// `modal` (the modes at one speed) or `campbell` (the modes tracked over carrier speed, rotating frame).
    pub kind: S<String>,
    /// `fixed` or `rotating` (default: rotating when `speed_rpm` is not 0, fixed otherwise).
    #[serde(default)]
    pub frame: Option<S<FrameSpec>>,
    /// Carrier speed, rpm: one value for `modal` (rotating frame); the swept speeds for `campbell`, e.g.
    /// `{from: 0, to: 2000, points: 200}`, which must cover `operating_range`.
    #[serde(default)]
    pub speed_rpm: Option<S<Grid>>,
    /// Keep the Coriolis term (default true).
    #[serde(default)]
    pub coriolis: Option<bool>,
}

/// `operating_range: {carrier_rpm: [lo, hi], harmonics: {mesh: [...], carrier: [...]}, fixed}`; a train's
/// `{input_rpm: [lo, hi], harmonics: {mesh: [...]}}`.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RangeSpec {
    /// Carrier speed range of a gear, rpm.
    #[serde(default)]
    pub carrier_rpm: Option<S<Vec<f64>>>,
    /// Input speed range of a train, rpm.
    #[serde(default)]
    pub input_rpm: Option<S<Vec<f64>>>,
    /// Excitation harmonics.
    pub harmonics: HarmonicsSpec,
    /// The fixed member (default ring); the carrier is driven.
    #[serde(default)]
    pub fixed: Option<S<Member>>,
}

impl RangeSpec {
    /// The speed range given (`carrier_rpm` or `input_rpm`).
    fn speeds(&self) -> Option<&S<Vec<f64>>> {
        self.carrier_rpm.as_ref().or(self.input_rpm.as_ref())
    }
    /// Its field name for errors.
    fn field(&self) -> String {
        format!("operating_range.{}", if self.input_rpm.is_some() { "input_rpm" } else { "carrier_rpm" })
    }
}

/// Harmonic orders of the mesh frequency and of the carrier rotation.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct HarmonicsSpec {
    /// Mesh harmonics (need `gear.teeth`).
    #[serde(default)]
    pub mesh: Option<S<Vec<u32>>>,
    /// Carrier rotation harmonics.
    #[serde(default)]
    pub carrier: Option<S<Vec<u32>>>,
}

/// An observed resonance.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ObservedSpec {
    /// Carrier speed, rpm.
    pub carrier_rpm: S<f64>,
    /// Frequency, Hz.
    pub frequency_hz: S<f64>,
    /// What it is.
    #[serde(default)]
    pub label: Option<String>,
}

/// One axis of the design.
#[derive(Debug, Clone)]
enum Draw {
    Grid(Vec<f64>),
    Lognormal { mu: f64, sigma: f64 },
    Uniform(f64, f64),
}

#[derive(Debug, Clone)]
struct Axis {
    paths: Vec<String>,
    draw: Draw,
    name: Option<String>,
    /// The value multiplies each path's spec value.
    scale: bool,
}

impl Axis {
    /// The parameter path(s), as in results.json.
    fn path(&self) -> String {
        self.paths.join(" = ")
    }
    /// The name in tables and plots.
    fn label(&self) -> String {
        self.name.clone().unwrap_or_else(|| self.path())
    }
    fn describe(&self) -> String {
        let of = if self.scale { "a factor on the spec's values, " } else { "" };
        of.to_string() + &match &self.draw {
            Draw::Grid(v) => format!("grid: {}", v.iter().map(|x| num::short(*x)).collect::<Vec<_>>().join(", ")),
            Draw::Lognormal { mu, sigma } => {
                format!("log-normal, median {}, cv {}", num::sig(mu.exp(), 4), num::sig(((sigma * sigma).exp() - 1.0).sqrt(), 3))
            }
            Draw::Uniform(a, b) => format!("uniform on [{}, {}]", num::sig(*a, 4), num::sig(*b, 4)),
        }
    }
    /// Sets the axis's value `v` on `s`, a factor on `base`'s values with `scale`.
    fn apply(&self, s: &mut Subject, base: &Subject, v: f64) -> std::result::Result<(), String> {
        for p in &self.paths {
            let x = if self.scale { base.get(p)? * v } else { v };
            s.set(p, x)?;
        }
        Ok(())
    }
}

/// The validated design.
#[derive(Debug, Clone)]
struct Design {
    axes: Vec<Axis>,
    samples: u64,
    seed: u64,
    /// Grid combinations, each a value per grid axis (one empty combination without grid axes); built
    /// only when there are at most [`MAX_GRID`] of them.
    grid: Vec<Vec<f64>>,
    /// The number of grid combinations (`None`: beyond 64 bits).
    grid_total: Option<u64>,
}

impl Design {
    /// The number of cases, `None` beyond 64 bits.
    fn total(&self) -> Option<u64> {
        self.grid_total.and_then(|g| g.checked_mul(self.samples))
    }
    /// The number of cases of a checked design.
    fn cases(&self) -> u64 {
        self.total().unwrap_or(u64::MAX)
    }
    fn random_axes(&self) -> Vec<usize> {
        (0..self.axes.len()).filter(|&a| !matches!(self.axes[a].draw, Draw::Grid(_))).collect()
    }
    fn grid_axes(&self) -> Vec<usize> {
        (0..self.axes.len()).filter(|&a| matches!(self.axes[a].draw, Draw::Grid(_))).collect()
    }
    /// The value of every axis for case `c`, in axis order.
    fn values(&self, c: u64) -> Vec<f64> {
        let (g, i) = ((c / self.samples) as usize, c % self.samples);
        let mut rng = ChaCha8Rng::seed_from_u64(self.seed);
        rng.set_stream(i);
        let mut grid = self.grid[g].iter();
        self.axes
            .iter()
            .map(|a| match a.draw {
                Draw::Grid(_) => *grid.next().expect("one value per grid axis"),
                Draw::Uniform(lo, hi) => lo + (hi - lo) * rng.random::<f64>(),
                Draw::Lognormal { mu, sigma } => {
                    let z: f64 = StandardNormal.sample(&mut rng);
                    (mu + sigma * z).exp()
                }
            })
            .collect()
    }
    /// The gear or train of a case with axis values `values`.
    fn subject(&self, base: &Subject, values: &[f64]) -> std::result::Result<Subject, String> {
        let mut g = base.clone();
        for (a, &v) in self.axes.iter().zip(values) {
            a.apply(&mut g, base, v)?;
        }
        g.validate()?;
        Ok(g)
    }
}

/// The natural frequencies of one case: distinct frequencies (one per multiplicity group) with their
/// types, ascending; rigid-body (0 Hz) modes left out; with `kind: campbell` its speed bands; for a train each
/// mode's stage number (stage index + 1, 0 for a mode of the whole train).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, schemars::JsonSchema)]
pub struct CaseResult(pub u64, pub Vec<f64>, pub Vec<(ModeType, f64)>, #[serde(default)] pub Vec<Band>, #[serde(default)] pub Vec<u8>);


impl Spec {
    fn margin(&self) -> f64 {
        self.margin.as_ref().map(|m| m.value).unwrap_or(0.05)
    }

    fn is_campbell(&self) -> bool {
        self.analysis.kind.value == "campbell"
    }

    fn inner(&self) -> Inner {
        let speeds = self.analysis.speed_rpm.as_ref().map(|s| s.value.values()).unwrap_or_default();
        let rpm = speeds.first().copied().unwrap_or(0.0);
        let coriolis = self.analysis.coriolis.unwrap_or(true);
        if self.is_campbell() {
            // Track in steps no larger than the grid's own, at most 100 rpm (as `campbell` does).
            let step = match self.analysis.speed_rpm.as_ref().map(|s| &s.value) {
                Some(Grid::Range { from, to, points }) => ((to - from) / (*points as f64 - 1.0).max(1.0)).abs().min(100.0),
                _ => 100.0,
            };
            return Inner { frame: Frame::Rotating, omega: crate::num::rad_s(rpm), coriolis, sweep: Some((speeds, step.max(1e-6))) };
        }
        let frame = crate::input::values::frame_or_default(self.analysis.frame.as_ref(), &[rpm]);
        Inner { frame, omega: crate::num::rad_s(rpm), coriolis, sweep: None }
    }

    fn design(&self) -> Design {
        let axes: Vec<Axis> = self
            .vary
            .value
            .iter()
            .map(|v| {
                let paths = match (&v.path, &v.paths) {
                    (Some(p), _) => vec![p.value.clone()],
                    (None, Some(p)) => p.value.clone(),
                    (None, None) => Vec::new(),
                };
                let draw = match (&v.dist, &v.values) {
                    (Some(d), _) => match d.value {
                        DistSpec::Lognormal { median, cv } => {
                            Draw::Lognormal { mu: median.ln(), sigma: (1.0 + cv * cv).ln().sqrt() }
                        }
                        DistSpec::Uniform(a, b) => Draw::Uniform(a, b),
                    },
                    (None, Some(vals)) => Draw::Grid(vals.value.clone()),
                    (None, None) => Draw::Grid(Vec::new()),
                };
                Axis { paths, draw, name: v.label.clone(), scale: v.scale.unwrap_or(false) }
            })
            .collect();
        let sizes: Vec<u64> =
            axes.iter().filter_map(|a| if let Draw::Grid(v) = &a.draw { Some(v.len() as u64) } else { None }).collect();
        let grid_total = crate::input::budget::checked_count(&sizes);
        let mut grid = vec![Vec::new()];
        if grid_total.is_some_and(|g| g <= MAX_GRID) {
            for a in &axes {
                if let Draw::Grid(vals) = &a.draw {
                    grid = grid.iter().flat_map(|g| vals.iter().map(move |&v| [g.clone(), vec![v]].concat())).collect();
                }
            }
        }
        let has_random = axes.iter().any(|a| !matches!(a.draw, Draw::Grid(_)));
        let samples = self.samples.as_ref().map(|s| s.value).unwrap_or(if has_random { 1000 } else { 1 });
        Design { axes, samples, seed: self.seed.unwrap_or(0), grid, grid_total }
    }

    /// The excitations: every mesh's harmonics (a train's named by stage), the carrier's.
    fn harmonics(&self, subject: &Subject) -> Vec<Harmonic> {
        let Some(r) = &self.operating_range else { return Vec::new() };
        let mut out = Vec::new();
        if let Some(h) = &r.harmonics.mesh {
            let fixed = r.fixed.as_ref().map(|f| f.value).unwrap_or(Member::Ring);
            for &o in &h.value {
                out.extend(subject.meshes(o, fixed));
            }
        }
        if let Some(h) = &r.harmonics.carrier {
            for &o in &h.value {
                out.push(Harmonic { name: format!("{o}× carrier"), order: o as f64, beta: 1.0 / 60.0, mesh: false, stage: 0 });
            }
        }
        out
    }

    /// The spec's gear or train.
    fn base(ctx: &RunCtx) -> Result<Subject> {
        Subject::of(ctx.train().ok(), || ctx.gear())
    }

    fn range(&self) -> Option<(f64, f64)> {
        self.operating_range.as_ref().and_then(|r| r.speeds()).filter(|v| v.value.len() == 2).map(|v| (v.value[0], v.value[1]))
    }

    /// Computes the cases with number ≡ k (mod n), in order.
    fn cases(&self, ctx: &RunCtx, k: u64, n: u64) -> Result<Vec<CaseResult>> {
        let base = Spec::base(ctx)?;
        let design = self.design();
        let inner = self.inner();
        let harmonics = self.harmonics(&base);
        let (range, margin) = (self.range(), self.margin());
        let total = design.cases();
        let mine: Vec<u64> = (k..total).step_by(n as usize).collect();
        let bar = ctx.bar(mine.len(), "study");
        mine.par_iter()
            .map(|&c| {
                let values = design.values(c);
                let subject = design.subject(&base, &values).map_err(|e| {
                    Error::Parameter(e).at(format!("case {c} ({})", describe_values(&design, &values)))
                })?;
                let ((modes, stages), bands) = if inner.sweep.is_some() { inner.campbell(&subject, &harmonics, range, margin)? } else { (inner.modes(&subject)?, Vec::new()) };
                bar.tick();
                Ok(CaseResult(c, values, modes, bands, stages))
            })
            .collect()
    }
}

impl Spec {
    /// The inner analysis's speed: one value for `modal` (checked as `modal` checks it); a sweep in the
    /// rotating frame for `campbell` that covers the operating range.
    fn check_speeds(&self, ctx: &CheckCtx) -> Result<()> {
        let sp = self.analysis.speed_rpm.as_ref();
        let one = |s: &S<Grid>, v: f64| S { value: v, referenced: s.referenced, defined: s.defined };
        if !self.is_campbell() {
            let Some(s) = sp else { return Ok(()) };
            let v = s.value.values();
            if v.len() != 1 {
                return Err(ctx.error(s, "analysis.speed_rpm", format!("`kind: modal` solves at one speed, got {} values", v.len()), Some("give one speed, or use `kind: campbell` to track the modes over a speed range".into())));
            }
            return crate::analysis::common::check_frame_speed(ctx, self.inner().frame, Some(&one(s, v[0])));
        }
        let Some(s) = sp else {
            return Err(ctx.error(&self.analysis.kind, "analysis.speed_rpm", "`kind: campbell` needs the swept carrier speeds", Some("add `speed_rpm: {from: 0, to: 2000, points: 200}`".into())));
        };
        check_grid(ctx, s, "analysis.speed_rpm", -1e6, 1e6, 5000, "rpm")?;
        let v = s.value.values();
        if v.len() < 2 || v.windows(2).any(|w| w[1] <= w[0]) {
            return Err(ctx.error(s, "analysis.speed_rpm", "a Campbell sweep needs two or more speeds in ascending order", None));
        }
        if let Some(f) = self.analysis.frame.as_ref().filter(|f| f.value.frame() == Frame::Fixed) {
            return Err(ctx.error(f, "analysis.frame", "a Campbell sweep runs in the rotating frame: the fixed-frame equations have no speed terms", Some("drop `frame`".into())));
        }
        if v.iter().any(|x| *x != 0.0) {
            crate::analysis::common::check_isotropic(ctx, s, "analysis.speed_rpm")?;
        }
        if let (Some(r), Some((lo, hi))) = (&self.operating_range, self.range()) {
            if let (Some(sp), true) = (r.speeds(), lo < v[0] || hi > v[v.len() - 1]) {
                return Err(ctx.error(
                    sp,
                    &r.field(),
                    format!("the operating range {}–{} rpm reaches beyond the Campbell sweep ({}–{} rpm)", num::short(lo), num::short(hi), num::short(v[0]), num::short(v[v.len() - 1])),
                    Some("widen `analysis.speed_rpm` to cover the operating range".into()),
                ));
            }
        }
        Ok(())
    }
}

fn describe_values(d: &Design, values: &[f64]) -> String {
    d.axes.iter().zip(values).map(|(a, v)| format!("{} = {}", a.label(), num::sig(*v, 6))).collect::<Vec<_>>().join(", ")
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    #[allow(clippy::too_many_lines)] // 110 lines: to be split (issue #34, item 7)
    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let base = Subject::of(ctx.train().ok(), || ctx.gear())?;
        if self.vary.value.is_empty() {
            return Err(ctx.error(&self.vary, "vary", "lists no parameters", Some("e.g. `- {path: gear.mesh.sun_planet.k, dist: {uniform: [1.0e7, 1.5e7]}}`".into())));
        }
        for (i, v) in self.vary.value.iter().enumerate() {
            let at = format!("vary[{i}]");
            let (paths, err_at): (Vec<String>, Box<dyn Fn(String) -> Error + '_>) = match (&v.path, &v.paths) {
                (Some(p), None) => (vec![p.value.clone()], Box::new(|m| ctx.error(p, &format!("{at}.path"), m, None))),
                (None, Some(ps)) if !ps.value.is_empty() => (ps.value.clone(), Box::new(|m| ctx.error(ps, &format!("{at}.paths"), m, None))),
                _ => return Err(ctx.error(&self.vary, &at, "give either `path` (one parameter) or `paths` (parameters that take the same value)", None)),
            };
            let mut probe_values: Vec<f64> = Vec::new();
            match (&v.dist, &v.values) {
                (Some(d), None) => match d.value {
                    DistSpec::Lognormal { median, cv } => {
                        if !(median.is_finite() && median > 0.0 && cv.is_finite() && cv > 0.0 && cv <= 10.0) {
                            return Err(ctx.error(d, &format!("{at}.dist.lognormal"), format!("needs a positive median and a cv between 0 and 10, got median {median}, cv {cv}"), Some("cv 0.2 is a 20 % coefficient of variation".into())));
                        }
                        probe_values.push(median);
                    }
                    DistSpec::Uniform(a, b) => {
                        if !(a.is_finite() && b.is_finite() && a < b) {
                            return Err(ctx.error(d, &format!("{at}.dist.uniform"), format!("needs [low, high] with low < high, got [{a}, {b}]"), None));
                        }
                        probe_values.extend([a, b]);
                    }
                },
                (None, Some(vals)) => {
                    if vals.value.is_empty() {
                        return Err(ctx.error(vals, &format!("{at}.values"), "needs at least one value", None));
                    }
                    probe_values.extend(vals.value.iter().copied());
                }
                (Some(d), Some(_)) => return Err(ctx.error(d, &at, "give either `dist` (a random axis) or `values` (a grid axis), not both", None)),
                (None, None) => return Err(ctx.error(&self.vary, &at, "needs `dist` (a random axis) or `values` (a grid axis)", Some("e.g. `dist: {lognormal: {median: 1.25e7, cv: 0.2}}`, `dist: {uniform: [3.0e4, 4.6e4]}` or `values: [2, 3, 4]`".into()))),
            }
            let scale = v.scale.unwrap_or(false);
            for p in &paths {
                for &x in &probe_values {
                    let mut g = base.clone();
                    let value = if scale { base.get(p).map(|b| b * x) } else { Ok(x) };
                    if let Err(msg) = value.and_then(|value| g.set(p, value)) {
                        return Err(err_at(msg));
                    }
                    if let Err(msg) = g.validate() {
                        let what = if scale { format!("factor {x}") } else { format!("value {x}") };
                        return Err(err_at(format!("{what} is not allowed: {msg}")));
                    }
                }
            }
        }
        let design = self.design();
        if let Some(s) = &self.samples {
            if s.value == 0 {
                return Err(ctx.error(s, "samples", "must be at least 1", None));
            }
        }
        if design.grid_total.is_none_or(|g| g > MAX_GRID) {
            let n = design.grid_total.map_or("more than 2^64".to_string(), |g| g.to_string());
            return Err(ctx.error(&self.vary, "vary", format!("the grid axes make {n} combinations; at most {MAX_GRID} are allowed"), Some("each grid combination gets its own statistics: use fewer grid values, or random axes (`dist`) for wide ranges".into())));
        }
        if design.total().is_none_or(|c| c > MAX_CASES) {
            let at = self.samples.as_ref().map(|s| s.referenced);
            let total = design.total().map_or("more than 2^64".to_string(), |c| c.to_string());
            let msg = format!("{} grid combinations × {} samples = {total} cases; at most {MAX_CASES} are allowed", design.grid.len(), design.samples);
            return Err(match (&self.samples, at) {
                (Some(s), Some(_)) => ctx.error(s, "samples", msg, Some("split the grid over several studies (each can be sharded)".into())),
                _ => ctx.error(&self.vary, "vary", msg, None),
            });
        }
        if !matches!(self.analysis.kind.value.as_str(), "modal" | "campbell") {
            return Err(ctx.error(&self.analysis.kind, "analysis.kind", format!("a study runs `modal` or `campbell` for every case; `{}` is not supported here", self.analysis.kind.value), Some("use `analysis: {kind: modal, frame: fixed}`, or `{kind: campbell, speed_rpm: {from: 0, to: 2000, points: 200}}` for speed-dependent frequencies".into())));
        }
        self.check_speeds(ctx)?;
        if let Some(m) = &self.margin {
            if !(m.value > 0.0 && m.value < 0.5) {
                return Err(ctx.error(m, "margin", format!("must be a relative margin between 0 and 0.5, got {}", m.value), Some("0.05 counts excitations within ±5 % of a natural frequency".into())));
            }
        }
        if let Some(r) = &self.operating_range {
            let train = matches!(base, Subject::Train(_));
            let (want, other) = if train { ("input_rpm", &r.carrier_rpm) } else { ("carrier_rpm", &r.input_rpm) };
            if let Some(o) = other {
                let what = if train { "a train's operating range is its input speed" } else { "a gear's operating range is its carrier speed" };
                return Err(ctx.error(o, "operating_range", what, Some(format!("write `{want}: [low, high]`"))));
            }
            let Some(speeds) = r.speeds() else {
                return Err(ctx.error(&self.analysis.kind, "operating_range", format!("needs `{want}: [low, high]`"), None));
            };
            let v = &speeds.value;
            if v.len() != 2 || !(v[0].is_finite() && v[1].is_finite() && 0.0 <= v[0] && v[0] < v[1] && v[1] <= 1e6) {
                return Err(ctx.error(speeds, &r.field(), format!("needs [low, high] {} speeds in rpm with 0 ≤ low < high", if train { "input" } else { "carrier" }), Some(format!("e.g. `{want}: [77, 132]`"))));
            }
            if let (Some(f), Subject::Train(_)) = (&r.fixed, &base) {
                return Err(ctx.error(f, "operating_range.fixed", "a train's members are fixed in its stages (`fixed:` of each planetary stage)", Some("drop `fixed`".into())));
            }
            if let Some(f) = &r.fixed {
                if !matches!(f.value, Member::Ring | Member::Sun) {
                    return Err(ctx.error(f, "operating_range.fixed", "the carrier is the driven member here; the fixed one must be `ring` or `sun`", None));
                }
            }
            for (h, name) in [(&r.harmonics.mesh, "mesh"), (&r.harmonics.carrier, "carrier")] {
                if let Some(h) = h {
                    if h.value.is_empty() || h.value.contains(&0) || h.value.iter().any(|&o| o > 1000) {
                        return Err(ctx.error(h, &format!("operating_range.harmonics.{name}"), "needs harmonic orders from 1 to 1000", None));
                    }
                }
            }
            match (&r.harmonics.mesh, &r.harmonics.carrier) {
                (None, None) => return Err(ctx.error(speeds, "operating_range.harmonics", "lists no harmonics", Some("e.g. `harmonics: {mesh: [1, 2], carrier: [1]}`".into()))),
                (Some(h), _) if matches!(&base, Subject::Gear(g) if g.teeth.is_none()) => {
                    return Err(ctx.error(h, "operating_range.harmonics.mesh", "mesh harmonics need the numbers of teeth", Some("add `teeth: {sun: 95, planet: 45, ring: 185}` to the gear".into())));
                }
                (_, Some(h)) if matches!(base, Subject::Train(_)) => {
                    return Err(ctx.error(h, "operating_range.harmonics.carrier", "a train has a carrier per planetary stage; its studies take every mesh's harmonics", Some("use `harmonics: {mesh: [1, 2, 3]}`; `train_campbell` draws every member's 1× line".into())));
                }
                _ => {}
            }
        }
        for (i, o) in self.observed.iter().enumerate() {
            if !(o.frequency_hz.value.is_finite() && o.frequency_hz.value > 0.0) {
                return Err(ctx.error(&o.frequency_hz, &format!("observed[{i}].frequency_hz"), "must be a positive frequency in Hz", None));
            }
            if !(o.carrier_rpm.value.is_finite() && o.carrier_rpm.value >= 0.0) {
                return Err(ctx.error(&o.carrier_rpm, &format!("observed[{i}].carrier_rpm"), "must be a carrier speed ≥ 0 rpm", None));
            }
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let cases = self.cases(ctx, 0, 1)?;
        self.summarise(ctx, cases)
    }

    fn needs_gear(&self) -> bool {
        false
    }

    fn sharded(&self) -> Option<&dyn Sharded> {
        Some(self)
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let n = ctx.dofs() as f64;
        let cases = self.design().cases() as f64;
        let states = 2.0 * n;
        // Per case: one eigenproblem (≈ 30·s³), and the n frequencies with their types and the case's
        // values kept for the statistics, with their sorted copies (≈ 32·n + 16 per axis + 96 bytes; a
        // 10-million-case study of the 18-DOF rig was measured at 3.8 GiB, this estimates 6.4 GiB).
        let bytes = cases * (32.0 * n + self.vary.value.len() as f64 * 16.0 + 96.0);
        let mut flops = cases * 30.0 * states.powi(3);
        if let Some((speeds, step)) = &self.inner().sweep {
            // Per swept (and refined) speed: the sweep's solve (continued cyclic blocks, or a dense
            // eigenproblem with vectors) and the tracking MACs.
            let span = speeds.last().copied().unwrap_or(0.0) - speeds.first().copied().unwrap_or(0.0);
            let solves = (speeds.len() as f64).max(span / step + 1.0);
            let per_speed = ctx
                .gear()
                .ok()
                .map(|g| crate::model::cyclic::sweep_flops_per_speed(&crate::model::build(g)))
                .unwrap_or(60.0 * states.powi(3));
            flops = cases * solves * (per_speed + 4.0 * n * n * n);
        }
        match &self.samples {
            Some(s) => Cost::of(s, "samples", bytes, flops, format!("{} cases of a {} DOF model", cases, n)),
            None => Cost::of(&self.vary, "vary", bytes, flops, format!("{} cases of a {} DOF model", cases, n)),
        }
    }

}

impl Sharded for Spec {
    fn verify_part(&self, ctx: &RunCtx, k: u64, n: u64, part: &Value) -> std::result::Result<(), String> {
        let cases: Vec<CaseResult> = serde_json::from_value(part.get("cases").cloned().unwrap_or(Value::Null))
            .map_err(|e| format!("the part is malformed: {e}"))?;
        let design = self.design();
        let total = design.cases();
        let expected = if k < total { (total - k).div_ceil(n) } else { 0 };
        if cases.len() as u64 != expected {
            return Err(format!("holds {} cases; shard {k} of {n} has {expected}", cases.len()));
        }
        for (i, c) in cases.iter().enumerate() {
            let want = k + i as u64 * n;
            if c.0 != want {
                return Err(format!("case {} is not case {want} of shard {k}/{n} (cases k, k+n, k+2n, … in order)", c.0));
            }
            let values = design.values(c.0);
            if c.1.len() != values.len() || c.1.iter().zip(&values).any(|(a, b)| a.to_bits() != b.to_bits()) {
                return Err(format!("case {}: its parameters are not the ones the seeded design gives for it", c.0));
            }
            if c.2.is_empty() {
                return Err(format!("case {}: holds no natural frequency", c.0));
            }
            if let Some((_, f)) = c.2.iter().find(|(_, f)| !(f.is_finite() && *f > 0.0 && *f < 1e9)) {
                return Err(format!("case {}: frequency {f} Hz is not a natural frequency (finite, positive)", c.0));
            }
            if c.2.windows(2).any(|w| w[1].1 < w[0].1) {
                return Err(format!("case {}: the frequencies are not in ascending order", c.0));
            }
        }
        // Spot checks: the first, middle and last case recomputed (three eigenproblems) must agree.
        let base = Spec::base(ctx).map_err(|e| e.to_string())?;
        let inner = self.inner();
        let mut picks: Vec<usize> = if cases.is_empty() { vec![] } else { vec![0, cases.len() / 2, cases.len() - 1] };
        picks.dedup();
        for i in picks {
            let c = &cases[i];
            let subject = design.subject(&base, &c.1).map_err(|e| format!("case {}: {e}", c.0))?;
            let ((modes, stages), bands) = if inner.sweep.is_some() {
                inner.campbell(&subject, &self.harmonics(&base), self.range(), self.margin()).map_err(|e| format!("case {}: {e}", c.0))?
            } else {
                (inner.modes(&subject).map_err(|e| format!("case {}: {e}", c.0))?, Vec::new())
            };
            let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(1.0);
            let agree = modes.len() == c.2.len()
                && stages == c.4
                && modes.iter().zip(&c.2).all(|(a, b)| a.0 == b.0 && close(a.1, b.1))
                && bands.len() == c.3.len()
                && bands.iter().zip(&c.3).all(|(a, b)| a.0 == b.0 && a.1 == b.1 && close(a.2, b.2) && close(a.3, b.3) && a.4.is_some() == b.4.is_some() && close(a.4.unwrap_or(0.0), b.4.unwrap_or(0.0)));
            if !agree {
                return Err(format!("case {}: its frequencies or speed bands differ from the model's (recomputed to check the part)", c.0));
            }
        }
        Ok(())
    }

    fn run_part(&self, ctx: &RunCtx, k: u64, n: u64) -> Result<Value> {
        self.cases(ctx, k, n).map(|c| json!({ "cases": c }))
    }

    fn run_merged(&self, ctx: &RunCtx, parts: &[Value]) -> Result<Output> {
        let mut cases: Vec<CaseResult> = Vec::new();
        for p in parts {
            let c: Vec<CaseResult> = serde_json::from_value(p.get("cases").cloned().unwrap_or(Value::Null))
                .map_err(|e| Error::Usage(format!("a partial result is malformed: {e}")))?;
            cases.extend(c);
        }
        cases.sort_by_key(|c| c.0);
        let total = self.design().cases();
        let complete = cases.len() as u64 == total && cases.iter().enumerate().all(|(i, c)| c.0 == i as u64);
        if !complete {
            return Err(Error::Usage(format!(
                "the partial results hold {} cases of {total}, or some twice; every shard must be merged exactly once",
                cases.len()
            )));
        }
        Output::of::<Spec>(&self.summarise(ctx, cases)?)
    }
}

/// A mode tracked across cases: grid combination, type, order within the type (1-based) and, in a train,
/// the stage number (stage index + 1) of a confined mode (0 otherwise; the order counts within the stage).
type ModeKey = (usize, ModeType, usize, u8);

/// Ascending (type, frequency) pairs with each one's order within its type (and a train's stage,
/// `stages[i]` for mode i), 1-based, and its stage number: the tracking key.
fn by_type_order(modes: &[(ModeType, f64)], stages: &[u8]) -> Vec<(ModeType, usize, u8, f64)> {
    let mut order: BTreeMap<(ModeType, u8), usize> = BTreeMap::new();
    modes
        .iter()
        .enumerate()
        .map(|(i, &(kind, f))| {
            let st = stages.get(i).copied().unwrap_or(0);
            let o = order.entry((kind, st)).or_insert(0);
            *o += 1;
            (kind, *o, st, f)
        })
        .collect()
}

/// `translational 3`; in a train `low_speed translational 1` for a mode confined to a stage.
fn mode_label(kind: ModeType, order: usize, stage: u8, stages: &[String]) -> String {
    match stage.checked_sub(1).and_then(|s| stages.get(s as usize)) {
        Some(name) => format!("{name} {} {order}", kind.name()),
        None => format!("{} {order}", kind.name()),
    }
}

/// Summary statistics of one tracked mode.
struct ModeStats {
    key: ModeKey,
    /// Its name in tables and plots.
    label: String,
    /// (case position in the case list, frequency), in case order.
    values: Vec<(usize, f64)>,
    mean: f64,
    std: f64,
    q: [f64; 3],
    min: f64,
    max: f64,
    nominal: Option<f64>,
}

/// The `p`-quantile of sorted data, linear interpolation between order statistics (numpy's default).
pub fn quantile(sorted: &[f64], p: f64) -> f64 {
    if sorted.is_empty() {
        return 0.0;
    }
    let h = (sorted.len() - 1) as f64 * p;
    let (lo, frac) = (h.floor() as usize, h - h.floor());
    if lo + 1 < sorted.len() {
        sorted[lo] + frac * (sorted[lo + 1] - sorted[lo])
    } else {
        sorted[lo]
    }
}

/// Ranks 1..n with ties given their mean rank.
fn ranks(x: &[f64]) -> Vec<f64> {
    let mut idx: Vec<usize> = (0..x.len()).collect();
    idx.sort_by(|&a, &b| x[a].total_cmp(&x[b]).then(a.cmp(&b)));
    let mut r = vec![0.0; x.len()];
    let mut i = 0;
    while i < idx.len() {
        let mut j = i;
        while j + 1 < idx.len() && x[idx[j + 1]] == x[idx[i]] {
            j += 1;
        }
        let mean = (i + j) as f64 / 2.0 + 1.0;
        for &k in &idx[i..=j] {
            r[k] = mean;
        }
        i = j + 1;
    }
    r
}

/// Pearson correlation; 0 when either side is constant.
fn pearson(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    if x.len() < 2 {
        return 0.0;
    }
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let (mut sxy, mut sxx, mut syy) = (0.0, 0.0, 0.0);
    for (a, b) in x.iter().zip(y) {
        sxy += (a - mx) * (b - my);
        sxx += (a - mx) * (a - mx);
        syy += (b - my) * (b - my);
    }
    if sxx <= 0.0 || syy <= 0.0 {
        0.0
    } else {
        sxy / (sxx * syy).sqrt()
    }
}

/// Spearman's rank correlation; 0 when either side is constant up to rounding (varies by less than 1e-9
/// of its mean), whose ranks would only order rounding noise.
pub fn spearman(x: &[f64], y: &[f64]) -> f64 {
    let flat = |v: &[f64]| {
        let (lo, hi) = v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), &a| (l.min(a), h.max(a)));
        hi - lo <= 1e-9 * lo.abs().max(hi.abs())
    };
    if x.len() < 2 || flat(x) || flat(y) {
        return 0.0;
    }
    pearson(&ranks(x), &ranks(y))
}

/// The resonance risk of one tracked mode under one harmonic.
struct Risk {
    mode: usize,
    harmonic: usize,
    probability: f64,
    worst_rpm: f64,
    peak_probability: f64,
    /// Per speed of the grid: the fraction of cases within the margin.
    at_speed: Vec<f64>,
}

const SPEED_POINTS: usize = 241;

/// With `kind: campbell`: the critical speeds of one tracked mode and excitation over the cases.
struct CriticalSpeeds {
    mode: usize,
    harmonic: usize,
    /// Cases in which the line crosses the branch inside the operating range.
    samples: usize,
    probability: f64,
    /// 5 %, 50 % and 95 % quantiles of the (first) critical speed, rpm.
    q: [f64; 3],
    min: f64,
    max: f64,
}

impl Spec {
    #[allow(clippy::too_many_lines)] // 250 lines: to be split (issue #34, item 7)
    fn summarise(&self, ctx: &RunCtx, cases: Vec<CaseResult>) -> Result<Results> {
        let base = Spec::base(ctx)?;
        let stage_names = base.stages();
        let design = self.design();
        let inner = self.inner();
        let margin = self.margin();
        let random = design.random_axes();
        let grid_axes = design.grid_axes();
        let harmonics = self.harmonics(&base);
        // Tracked modes: by grid combination, type and order within the type (and stage).
        let mut by_key: BTreeMap<ModeKey, Vec<(usize, f64)>> = BTreeMap::new();
        for (ci, c) in cases.iter().enumerate() {
            let g = (c.0 / design.samples) as usize;
            for (kind, o, st, f) in by_type_order(&c.2, &c.4) {
                by_key.entry((g, kind, o, st)).or_default().push((ci, f));
            }
        }
        // Nominal frequencies: the spec's gear or train with each grid combination applied.
        let mut nominal: BTreeMap<ModeKey, f64> = BTreeMap::new();
        for (g, combo) in design.grid.iter().enumerate() {
            let mut ng = base.clone();
            for (&a, &v) in grid_axes.iter().zip(combo) {
                design.axes[a].apply(&mut ng, &base, v).map_err(Error::Parameter)?;
            }
            let (modes, stages) = inner.modes(&ng)?;
            for (kind, o, st, f) in by_type_order(&modes, &stages) {
                nominal.insert((g, kind, o, st), f);
            }
        }
        let mut stats: Vec<ModeStats> = by_key
            .into_iter()
            .map(|(key, values)| {
                let n = values.len() as f64;
                let mean = values.iter().map(|v| v.1).sum::<f64>() / n;
                let var = if values.len() > 1 {
                    values.iter().map(|v| (v.1 - mean).powi(2)).sum::<f64>() / (n - 1.0)
                } else {
                    0.0
                };
                let mut sorted: Vec<f64> = values.iter().map(|v| v.1).collect();
                sorted.sort_by(f64::total_cmp);
                ModeStats {
                    key,
                    label: mode_label(key.1, key.2, key.3, &stage_names),
                    mean,
                    std: var.sqrt(),
                    q: [quantile(&sorted, 0.05), quantile(&sorted, 0.5), quantile(&sorted, 0.95)],
                    min: sorted[0],
                    max: sorted[sorted.len() - 1],
                    nominal: nominal.get(&key).copied(),
                    values,
                }
            })
            .collect();
        stats.sort_by(|a, b| a.key.0.cmp(&b.key.0).then(a.q[1].total_cmp(&b.q[1])).then(a.key.cmp(&b.key)));

        // Influence: Spearman's ρ of each random parameter with each mode's frequency.
        let influence: Vec<Vec<f64>> = stats
            .iter()
            .map(|s| {
                let y: Vec<f64> = s.values.iter().map(|v| v.1).collect();
                random
                    .iter()
                    .map(|&a| {
                        let x: Vec<f64> = s.values.iter().map(|v| cases[v.0].1[a]).collect();
                        spearman(&x, &y)
                    })
                    .collect()
            })
            .collect();

        // Resonance risk over the operating range.
        let mut risks: Vec<Risk> = Vec::new();
        let mut any_hit: Vec<Vec<bool>> = vec![vec![false; cases.len()]; harmonics.len()];
        let speeds: Vec<f64> = match self.range() {
            Some((lo, hi)) => (0..SPEED_POINTS).map(|j| lo + (hi - lo) * j as f64 / (SPEED_POINTS - 1) as f64).collect(),
            None => Vec::new(),
        };
        // With `kind: campbell`: each case's branch index of a tracked (type, order), for its bands.
        let branch_of: Vec<BTreeMap<(ModeType, usize, u8), usize>> = if inner.sweep.is_some() {
            cases.iter().map(|c| by_type_order(&c.2, &c.4).into_iter().enumerate().map(|(i, (k, o, st, _))| ((k, o, st), i)).collect()).collect()
        } else {
            Vec::new()
        };
        let mut critical: Vec<CriticalSpeeds> = Vec::new();
        if let Some((lo, hi)) = self.range() {
            let ds = (hi - lo) / (SPEED_POINTS - 1) as f64;
            for (mi, s) in stats.iter().enumerate() {
                for (hi_, h) in harmonics.iter().enumerate().filter(|(_, h)| h.reaches(s.key.3)) {
                    let rate = h.order * h.beta; // Hz per rpm
                    if rate <= 0.0 {
                        continue;
                    }
                    let mut hits = 0usize;
                    let mut diff = vec![0i64; SPEED_POINTS + 1];
                    let mut crossings: Vec<f64> = Vec::new();
                    for &(ci, f) in &s.values {
                        // The speed bands within the margin: from the tracked branch (campbell), or from the
                        // one frequency f (modal: f·(1 ± margin)/rate).
                        let bands: Vec<(f64, f64)> = match branch_of.get(ci).and_then(|m| m.get(&(s.key.1, s.key.2, s.key.3))) {
                            Some(&b) => {
                                let mine: Vec<&Band> = cases[ci].3.iter().filter(|x| x.0 == b && x.1 == hi_).collect();
                                if let Some(c) = mine.iter().filter_map(|x| x.4).reduce(f64::min) {
                                    crossings.push(c);
                                }
                                mine.iter().map(|x| (x.2, x.3)).collect()
                            }
                            None if branch_of.is_empty() => vec![(f * (1.0 - margin) / rate, f * (1.0 + margin) / rate)],
                            None => Vec::new(),
                        };
                        let mut hit = false;
                        for (a, b) in bands {
                            if !(b >= lo && a <= hi) {
                                continue;
                            }
                            hit = true;
                            let j0 = ((a - lo) / ds).ceil().max(0.0) as usize;
                            let j1 = (((b - lo) / ds).floor() as i64).min(SPEED_POINTS as i64 - 1);
                            if j1 >= 0 && j0 as i64 <= j1 {
                                diff[j0] += 1;
                                diff[j1 as usize + 1] -= 1;
                            }
                        }
                        if hit {
                            hits += 1;
                            any_hit[hi_][ci] = true;
                        }
                    }
                    if !crossings.is_empty() {
                        let count = crossings.len();
                        crossings.sort_by(f64::total_cmp);
                        critical.push(CriticalSpeeds {
                            mode: mi,
                            harmonic: hi_,
                            samples: count,
                            probability: count as f64 / s.values.len() as f64,
                            q: [quantile(&crossings, 0.05), quantile(&crossings, 0.5), quantile(&crossings, 0.95)],
                            min: crossings[0],
                            max: crossings[count - 1],
                        });
                    }
                    let n = s.values.len() as f64;
                    let mut run = 0i64;
                    let at_speed: Vec<f64> = (0..SPEED_POINTS)
                        .map(|j| {
                            run += diff[j];
                            run as f64 / n
                        })
                        .collect();
                    // The most likely speed; among equally likely ones, where the excitation is nearest the median.
                    let peak = at_speed.iter().copied().fold(0.0f64, f64::max);
                    let best = (0..SPEED_POINTS)
                        .filter(|&j| at_speed[j] == peak)
                        .min_by(|&a, &b| (rate * speeds[a] - s.q[1]).abs().total_cmp(&(rate * speeds[b] - s.q[1]).abs()))
                        .unwrap_or(0);
                    let worst_rpm = if peak > 0.0 { speeds[best] } else { (s.q[1] / rate).clamp(lo, hi) };
                    risks.push(Risk { mode: mi, harmonic: hi_, probability: hits as f64 / n, worst_rpm, peak_probability: peak, at_speed });
                }
            }
        }

        let label = |s: &ModeStats| s.label.clone();
        let grid_map = |g: usize| -> BTreeMap<String, f64> { grid_axes.iter().zip(&design.grid[g]).map(|(&a, &v)| (design.axes[a].path(), v)).collect() };
        let has_grid = !grid_axes.is_empty();
        let grid_of = |s: &ModeStats| has_grid.then(|| grid_map(s.key.0));
        let modes = stats
            .iter()
            .map(|s| ModeSummary {
                grid: grid_of(s),
                kind: s.key.1,
                order: s.key.2,
                stage: s.key.3.checked_sub(1).and_then(|i| stage_names.get(i as usize).cloned()),
                count: s.values.len(),
                nominal_hz: s.nominal.and_then(num::json),
                mean_hz: num::json(s.mean),
                std_hz: num::json(s.std),
                q05_hz: num::json(s.q[0]),
                q50_hz: num::json(s.q[1]),
                q95_hz: num::json(s.q[2]),
                min_hz: num::json(s.min),
                max_hz: num::json(s.max),
            })
            .collect();
        let mut influence_out = Vec::new();
        for (mi, s) in stats.iter().enumerate() {
            let total: f64 = influence[mi].iter().map(|r| r * r).sum();
            for (ai, &a) in random.iter().enumerate() {
                let r = influence[mi][ai];
                influence_out.push(Influence { grid: grid_of(s), path: design.axes[a].path(), mode: label(s), value: num::json(r), share: num::json(if total > 0.0 { r * r / total } else { 0.0 }) });
            }
        }
        let resonance = risks
            .iter()
            .map(|r| {
                let s = &stats[r.mode];
                Resonance { grid: grid_of(s), mode: label(s), harmonic: harmonics[r.harmonic].name.clone(), probability: num::json(r.probability), worst_rpm: num::json(r.worst_rpm), peak_probability: num::json(r.peak_probability) }
            })
            .collect();
        let n_cases = cases.len().max(1) as f64;
        let any: Vec<f64> = any_hit.iter().map(|h| h.iter().filter(|&&b| b).count() as f64 / n_cases).collect();
        let observed = self.observations(&stats, &harmonics, margin);
        let highlighted = self.highlighted(&stats, &risks, &observed);
        let parameters = design
            .axes
            .iter()
            .enumerate()
            .map(|(a, ax)| {
                let (lo, hi) = cases.iter().map(|c| c.1[a]).fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), v| (l.min(v), h.max(v)));
                Parameter { path: ax.path(), label: ax.label(), distribution: ax.describe(), nominal: if ax.scale { Some(1.0) } else { base.get(&ax.paths[0]).ok() }, drawn_min: num::json(lo), drawn_max: num::json(hi) }
            })
            .collect();
        let r = Results {
            samples: design.samples,
            cases: cases.len(),
            seed: design.seed,
            frame: inner.frame,
            parameters,
            margin,
            modes,
            influence: influence_out,
            resonance,
            any_mode: (!harmonics.is_empty()).then(|| harmonics.iter().zip(&any).map(|(h, p)| AnyMode { harmonic: h.name.clone(), probability: num::json(*p) }).collect()),
            observed: (!observed.is_empty()).then(|| observed.iter().map(|o| o.result.clone()).collect()),
            speed_rpm: num::rpm(inner.omega),
            speed_range_rpm: self.range().map(|(a, b)| [a, b]),
            campbell_speeds_rpm: inner.sweep.as_ref().map(|(v, _)| v.clone()),
            critical_speeds: inner.sweep.is_some().then(|| {
                critical
                    .iter()
                    .map(|c| {
                        let s = &stats[c.mode];
                        CriticalSpeedSummary {
                            grid: grid_of(s),
                            mode: label(s),
                            harmonic: harmonics[c.harmonic].name.clone(),
                            samples: c.samples,
                            probability: num::json(c.probability),
                            q05_rpm: num::json(c.q[0]),
                            q50_rpm: num::json(c.q[1]),
                            q95_rpm: num::json(c.q[2]),
                            min_rpm: num::json(c.min),
                            max_rpm: num::json(c.max),
                        }
                    })
                    .collect()
            }),
            detail: Detail {
                design,
                cases,
                stats,
                influence,
                risks,
                harmonics,
                speeds,
                any,
                observed,
                highlighted,
                observed_points: self.observed.iter().map(|o| (o.carrier_rpm.value, o.frequency_hz.value)).collect(),
                write_samples: self.write_samples.unwrap_or(false),
                sweep: inner.sweep.map(|(v, _)| v),
                critical,
                stages: stage_names,
            },
        };
        Ok(r)
    }

    fn highlighted(&self, stats: &[ModeStats], risks: &[Risk], observed: &[Observation]) -> Vec<usize> {
        let mut order: Vec<usize> = Vec::new();
        let mut by_risk: Vec<&Risk> = risks.iter().filter(|r| r.probability > 0.0).collect();
        by_risk.sort_by(|a, b| b.probability.total_cmp(&a.probability).then(a.mode.cmp(&b.mode)));
        order.extend(by_risk.iter().map(|r| r.mode));
        order.extend(observed.iter().filter_map(|o| o.nearest));
        order.extend(0..stats.len());
        let mut seen = std::collections::BTreeSet::new();
        order.into_iter().filter(|m| seen.insert(*m)).take(4).collect()
    }

    fn observations(&self, stats: &[ModeStats], harmonics: &[Harmonic], margin: f64) -> Vec<Observation> {
        self.observed
            .iter()
            .map(|o| {
                let (rpm, f0) = (o.carrier_rpm.value, o.frequency_hz.value);
                let what = o.label.clone().unwrap_or_else(|| format!("the observed resonance at {} Hz, {} rpm", num::short(f0), num::short(rpm)));
                let within: Vec<(usize, f64)> = stats
                    .iter()
                    .enumerate()
                    .map(|(mi, s)| (mi, s.values.iter().filter(|v| (v.1 - f0).abs() <= margin * v.1).count() as f64 / s.values.len() as f64))
                    .collect();
                let nearest = stats.iter().enumerate().min_by(|a, b| (a.1.q[1] - f0).abs().total_cmp(&(b.1.q[1] - f0).abs())).map(|(i, _)| i);
                let exc = harmonics.iter().min_by(|a, b| (a.hz(rpm) - f0).abs().total_cmp(&(b.hz(rpm) - f0).abs()));
                let exc_text = match exc {
                    Some(h) => format!("At {} rpm the {} excitation is at {} Hz ({:+.1} % from the observed {} Hz).", num::short(rpm), h.name, num::fixed(h.hz(rpm), 1), 100.0 * (h.hz(rpm) - f0) / f0, num::short(f0)),
                    None => String::new(),
                };
                let best = within.iter().copied().max_by(|a, b| a.1.total_cmp(&b.1).then(b.0.cmp(&a.0)));
                let verdict = match (best, nearest) {
                    (Some((mi, p)), _) if p > 0.0 => {
                        let s = &stats[mi];
                        format!("{} lies within ±{} % of {} Hz in {} % of the cases (its 5–95 % band is {}–{} Hz): with this uncertainty the model can explain {what}.", cap(&s.label), num::short(margin * 100.0), num::short(f0), num::fixed(100.0 * p, 2), num::fixed(s.q[0], 1), num::fixed(s.q[2], 1))
                    }
                    (_, Some(mi)) => {
                        let s = &stats[mi];
                        format!("No mode comes within ±{} % of {} Hz in any case. The nearest, {}, spans {}–{} Hz over all cases (5–95 %: {}–{} Hz): with this uncertainty the model cannot explain {what}; a mode at that frequency needs parameters outside the varied ranges, or a part of the rig the model leaves out.", num::short(margin * 100.0), num::short(f0), s.label.clone(), num::fixed(s.min, 1), num::fixed(s.max, 1), num::fixed(s.q[0], 1), num::fixed(s.q[2], 1))
                    }
                    _ => "No modes to compare with.".into(),
                };
                let text = format!("Observed: {what}. {exc_text} {verdict}");
                let result = ObservedResult {
                    carrier_rpm: rpm,
                    frequency_hz: f0,
                    nearest_mode: nearest.map(|i| stats[i].label.clone()),
                    modes_within_margin: within.iter().filter(|w| w.1 > 0.0).map(|&(mi, p)| WithinMargin { mode: stats[mi].label.clone(), probability: num::json(p) }).collect(),
                    explained: best.is_some_and(|b| b.1 > 0.0),
                };
                Observation { nearest, text, result }
            })
            .collect()
    }
}

/// The summary of a study (its object in results.json), with the per-case detail its figures and the
/// samples file need.
#[derive(Serialize, JsonSchema)]
pub struct Results {
    /// Random samples per grid combination.
    pub samples: u64,
    /// Cases in all.
    pub cases: usize,
    /// The random seed.
    pub seed: u64,
    /// The frame of every case's modes.
    pub frame: Frame,
    /// The varied parameters.
    pub parameters: Vec<Parameter>,
    /// The resonance margin (relative).
    pub margin: f64,
    /// Statistics of every tracked mode.
    pub modes: Vec<ModeSummary>,
    /// Spearman's ρ of each random parameter with each mode.
    pub influence: Vec<Influence>,
    /// The resonance risk of each mode under each harmonic.
    pub resonance: Vec<Resonance>,
    /// The probability that a harmonic meets any mode.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub any_mode: Option<Vec<AnyMode>>,
    /// The observed resonances and whether the model explains them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub observed: Option<Vec<ObservedResult>>,
    /// The carrier speed of the rotating-frame cases, rpm.
    pub speed_rpm: f64,
    /// The operating range, rpm.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub speed_range_rpm: Option<[f64; 2]>,
    /// With `kind: campbell`: the swept carrier speeds, rpm (the modes are tracked over them; `modes`
    /// gives each branch at the first).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub campbell_speeds_rpm: Option<Vec<f64>>,
    /// With `kind: campbell`: per tracked branch and excitation, how often and at which speeds the line
    /// crosses the branch inside the operating range.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub critical_speeds: Option<Vec<CriticalSpeedSummary>>,
    /// Every case and the statistics' working data (for the figures and `study/samples.csv`; not in
    /// results.json).
    #[serde(skip)]
    #[schemars(skip)]
    detail: Detail,
}

/// A varied parameter.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Parameter {
    /// Its path(s).
    pub path: String,
    /// Its name in tables and plots.
    pub label: String,
    /// How it is drawn.
    pub distribution: String,
    /// The spec's value.
    pub nominal: Option<f64>,
    /// The smallest value drawn.
    pub drawn_min: Option<f64>,
    /// The largest value drawn.
    pub drawn_max: Option<f64>,
}

/// Statistics of one tracked mode over the cases.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ModeSummary {
    /// The grid combination (with grid axes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grid: Option<BTreeMap<String, f64>>,
    /// Its type.
    #[serde(rename = "type")]
    pub kind: ModeType,
    /// Its order within the type (1-based; in a train within the type and stage).
    pub order: usize,
    /// In a train: the stage a translational or planet mode is confined to.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub stage: Option<String>,
    /// Cases it appears in.
    pub count: usize,
    /// At the spec's values, Hz.
    pub nominal_hz: Option<f64>,
    /// Mean, Hz.
    pub mean_hz: Option<f64>,
    /// Standard deviation, Hz.
    pub std_hz: Option<f64>,
    /// 5 % quantile, Hz.
    pub q05_hz: Option<f64>,
    /// Median, Hz.
    pub q50_hz: Option<f64>,
    /// 95 % quantile, Hz.
    pub q95_hz: Option<f64>,
    /// Smallest, Hz.
    pub min_hz: Option<f64>,
    /// Largest, Hz.
    pub max_hz: Option<f64>,
}

/// Spearman's ρ of one parameter with one mode.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Influence {
    /// The grid combination (with grid axes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grid: Option<BTreeMap<String, f64>>,
    /// The parameter.
    pub path: String,
    /// The mode, e.g. `translational 3`.
    pub mode: String,
    /// ρ.
    pub value: Option<f64>,
    /// ρ² over the mode's Σρ².
    pub share: Option<f64>,
}

/// The resonance risk of one mode under one harmonic.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Resonance {
    /// The grid combination (with grid axes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grid: Option<BTreeMap<String, f64>>,
    /// The mode.
    pub mode: String,
    /// The harmonic.
    pub harmonic: String,
    /// The fraction of cases in which it comes within the margin somewhere in the range.
    pub probability: Option<f64>,
    /// The speed where that is most likely, rpm.
    pub worst_rpm: Option<f64>,
    /// The fraction there.
    pub peak_probability: Option<f64>,
}

/// With `kind: campbell`: where one excitation line crosses one tracked branch in the operating range.
#[derive(Debug, Serialize, JsonSchema)]
pub struct CriticalSpeedSummary {
    /// The grid combination (with grid axes).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub grid: Option<BTreeMap<String, f64>>,
    /// The tracked branch (type and order at the first swept speed).
    pub mode: String,
    /// The excitation.
    pub harmonic: String,
    /// Cases in which the line crosses the branch inside the operating range.
    pub samples: usize,
    /// Their fraction of the cases.
    pub probability: Option<f64>,
    /// 5 % quantile of the critical speed (the first crossing in the range), rpm.
    pub q05_rpm: Option<f64>,
    /// Median, rpm.
    pub q50_rpm: Option<f64>,
    /// 95 % quantile, rpm.
    pub q95_rpm: Option<f64>,
    /// Lowest, rpm.
    pub min_rpm: Option<f64>,
    /// Highest, rpm.
    pub max_rpm: Option<f64>,
}

/// The probability that a harmonic meets any mode.
#[derive(Debug, Serialize, JsonSchema)]
pub struct AnyMode {
    /// The harmonic.
    pub harmonic: String,
    /// The fraction of cases.
    pub probability: Option<f64>,
}

/// An observed resonance against the model.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct ObservedResult {
    /// Carrier speed, rpm.
    pub carrier_rpm: f64,
    /// Frequency, Hz.
    pub frequency_hz: f64,
    /// The mode whose median is nearest.
    pub nearest_mode: Option<String>,
    /// The modes within the margin in some case.
    pub modes_within_margin: Vec<WithinMargin>,
    /// Whether some mode comes within the margin.
    pub explained: bool,
}

/// A mode within the margin of an observation.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct WithinMargin {
    /// The mode.
    pub mode: String,
    /// The fraction of cases.
    pub probability: Option<f64>,
}

struct Detail {
    design: Design,
    cases: Vec<CaseResult>,
    stats: Vec<ModeStats>,
    influence: Vec<Vec<f64>>,
    risks: Vec<Risk>,
    harmonics: Vec<Harmonic>,
    speeds: Vec<f64>,
    any: Vec<f64>,
    observed: Vec<Observation>,
    highlighted: Vec<usize>,
    observed_points: Vec<(f64, f64)>,
    write_samples: bool,
    /// The swept speeds with `kind: campbell`.
    sweep: Option<Vec<f64>>,
    critical: Vec<CriticalSpeeds>,
    /// A train's stage names (none for a gear).
    stages: Vec<String>,
}

/// The text, tables and figures of a study, from its result.
#[allow(clippy::too_many_lines)] // 211 lines: to be split (issue #34, item 7)
pub fn present(r: &Results) -> Vec<Block> {
    let d = &r.detail;
    let (design, cases, stats, influence, risks, harmonics, speeds, any, observed) = (&d.design, &d.cases, &d.stats, &d.influence, &d.risks, &d.harmonics, &d.speeds, &d.any, &d.observed);
    let margin = r.margin;
    let random = design.random_axes();
    let grid_axes = design.grid_axes();
    let has_grid = !grid_axes.is_empty();
    let label = |s: &ModeStats| s.label.clone();
    let speed = if d.stages.is_empty() { "carrier" } else { "input" };
    let mut blocks = Vec::new();
    let how = match (&d.sweep, r.frame) {
        (Some(v), _) => format!(
            "the rotating-frame modes are tracked over {} {speed} speeds from {} to {} rpm (Campbell sweep, MAC tracking) and every branch is followed across the cases by its mode type and its order within that type at {} rpm (a repeated mode's branches count separately, as they split with speed)",
            v.len(),
            num::short(v[0]),
            num::short(v[v.len() - 1]),
            num::short(v[0])
        ),
        (None, frame) => format!(
            "the {} modes are solved and every distinct natural frequency is tracked by its mode type and its order within that type",
            match frame {
                Frame::Fixed => "fixed-frame".to_string(),
                Frame::Rotating => format!("rotating-frame ({} rpm)", num::short(r.speed_rpm)),
            }
        ),
    };
    blocks.push(Block::Text(format!(
        "{} case{} ({} grid combination{} × {} sample{}, seed {}); for each case {how} \
         (\"translational 3\" is the third translational frequency), not by its place in the sorted list. \
         Rigid-body (0 Hz) modes are left out. Quantiles interpolate linearly between order statistics; \
         influence is Spearman's rank correlation ρ between a parameter and a frequency, and its share is \
         ρ² over the sum of ρ² of that mode.",
        cases.len(),
        if cases.len() == 1 { "" } else { "s" },
        design.grid.len(),
        if design.grid.len() == 1 { "" } else { "s" },
        design.samples,
        if design.samples == 1 { "" } else { "s" },
        design.seed,
    )));
    if d.sweep.is_some() {
        blocks.push(Block::Text(format!(
            "The resonance risk uses the speed-dependent frequencies: a case counts at a speed where an excitation line lies within ±{} % of the tracked branch there (Coriolis splitting and centripetal softening included), and a critical speed is where the line crosses the branch.",
            num::short(margin * 100.0)
        )));
    }
    blocks.push(Block::Table(Table::new(
        "Varied parameters",
        vec!["Parameter".into(), "Nominal".into(), "Variation".into(), Column::keyed("Drawn: min", "drawn_min"), Column::keyed("Drawn: max", "drawn_max")],
        r.parameters
            .iter()
            .map(|p| vec![Cell::text(p.label.clone()), p.nominal.map_or_else(|| Cell::missing(""), |v| Cell::sig(v, 4)), Cell::text(p.distribution.clone()), Cell::sig(p.drawn_min.unwrap_or(f64::NAN), 4), Cell::sig(p.drawn_max.unwrap_or(f64::NAN), 4)])
            .collect(),
    )));
    let mut cols: Vec<Column> = Vec::new();
    if has_grid {
        cols.push("Grid".into());
    }
    cols.extend([Column::new("Mode"), "Nominal (Hz)".into(), "Mean (Hz)".into(), "Std (Hz)".into(), Column::keyed("5 % (Hz)", "q05_hz"), Column::keyed("50 % (Hz)", "q50_hz"), Column::keyed("95 % (Hz)", "q95_hz")]);
    if !random.is_empty() {
        cols.push(Column::split("Most influential (ρ)", &["most_influential", "rho"]));
    }
    let grid_text = |g: usize| -> String {
        grid_axes.iter().zip(&design.grid[g]).map(|(&a, v)| format!("{} = {}", design.axes[a].label(), num::short(*v))).collect::<Vec<_>>().join(", ")
    };
    let rows = stats
        .iter()
        .enumerate()
        .map(|(mi, s)| {
            let mut r = Vec::new();
            if has_grid {
                r.push(Cell::text(grid_text(s.key.0)));
            }
            r.push(Cell::text(label(s)));
            r.push(s.nominal.map_or_else(|| Cell::missing(""), |v| Cell::fixed(v, 1)));
            r.extend([s.mean, s.std, s.q[0], s.q[1], s.q[2]].iter().map(|v| Cell::fixed(*v, 1)));
            if !random.is_empty() {
                let best = (0..random.len()).max_by(|&a, &b| influence[mi][a].abs().total_cmp(&influence[mi][b].abs()).then(b.cmp(&a)));
                r.push(match best {
                    Some(b) => Cell { text: format!("{} ({})", design.axes[random[b]].label(), num::fixed(influence[mi][b], 2)), data: vec![Datum::Text(design.axes[random[b]].label()), Datum::Num(influence[mi][b])] },
                    None => Cell::missing(""),
                });
            }
            r
        })
        .collect();
    blocks.push(Block::Table(Table::new("Natural frequencies over the cases, by mode type and order", cols, rows)));
    if let Some([lo, hi]) = r.speed_range_rpm.filter(|_| d.sweep.is_none()) {
        blocks.push(Block::Figures {
            caption: format!("Campbell interference map over the operating range: each mode's 5–95 % band (two lines in its type's colour: blue rotational, vermillion translational, green planet), excitation harmonics in {}; resonance counts within ±{} % of a natural frequency", match (harmonics.iter().any(|h| !h.mesh), harmonics.iter().any(|h| h.stage > 0)) {
                (true, _) => "brown (mesh) and pink (carrier)",
                (false, true) => "brown (every stage's mesh)",
                (false, false) => "brown (mesh)",
            }, num::short(margin * 100.0)),
            plots: vec![interference_plot(stats, harmonics, &d.observed_points, (lo, hi), speed)],
        });
    }
    if let Some([lo, hi]) = r.speed_range_rpm {
        blocks.push(Block::Text(risk_text(stats, harmonics, risks, any, margin, &grid_text, has_grid)));
        let hit: Vec<&Risk> = risks.iter().filter(|r| r.probability > 0.0).collect();
        if !hit.is_empty() {
            let mut cols: Vec<Column> = Vec::new();
            if has_grid {
                cols.push("Grid".into());
            }
            cols.extend([Column::new("Mode"), "Harmonic".into(), "Probability (%)".into(), "Worst speed (rpm)".into(), "Probability at the worst speed (%)".into(), Column::split("Mode 5–95 % (Hz)", &["q05_hz", "q95_hz"])]);
            let rows = hit
                .iter()
                .map(|r| {
                    let s = &stats[r.mode];
                    let mut row = Vec::new();
                    if has_grid {
                        row.push(Cell::text(grid_text(s.key.0)));
                    }
                    row.extend([Cell::text(label(s)), Cell::text(harmonics[r.harmonic].name.clone()), Cell::fixed(100.0 * r.probability, 2), Cell::fixed(r.worst_rpm, 1), Cell::fixed(100.0 * r.peak_probability, 2), Cell::values(&[s.q[0], s.q[2]], format!("{}–{}", num::fixed(s.q[0], 1), num::fixed(s.q[2], 1)))]);
                    row
                })
                .collect();
            blocks.push(Block::Table(Table::new("Resonance risk: the probability that a harmonic comes within the margin of the mode somewhere in the operating range, and the speed where that is most likely", cols, rows)));
            let plots = hit
                .iter()
                .take(6)
                .map(|r| {
                    let s = &stats[r.mode];
                    let pts: Vec<(f64, f64)> = speeds.iter().zip(&r.at_speed).map(|(&x, &p)| (x, 100.0 * p)).collect();
                    let mut p = XyPlot::new(format!("{} × {}", label(s), harmonics[r.harmonic].name), format!("{} speed (rpm)", cap(speed)), "Probability of resonance (%)", vec![Series { name: String::new(), colour: type_colour(s.key.1), points: pts, style: Style::Line }]);
                    p.x_range = Some((lo, hi));
                    p.y_range = Some((0.0, (100.0 * r.peak_probability * 1.15).clamp(1.0, 100.0)));
                    Plot::Xy(p)
                })
                .collect();
            blocks.push(Block::Figures { caption: format!("Probability of resonance against {speed} speed"), plots });
        }
    }
    if let Some(cs) = &r.critical_speeds {
        let mut cols: Vec<Column> = Vec::new();
        if has_grid {
            cols.push("Grid".into());
        }
        cols.extend([Column::new("Branch"), "Excitation".into(), Column::keyed("Cases crossing (%)", "probability_percent"), Column::keyed("5 % (rpm)", "q05_rpm"), Column::keyed("50 % (rpm)", "q50_rpm"), Column::keyed("95 % (rpm)", "q95_rpm"), Column::split("Range (rpm)", &["min_rpm", "max_rpm"])]);
        let rows: Vec<Vec<Cell>> = d
            .critical
            .iter()
            .zip(cs)
            .map(|(c, x)| {
                let mut row = Vec::new();
                if has_grid {
                    row.push(Cell::text(grid_text(stats[c.mode].key.0)));
                }
                row.extend([Cell::text(x.mode.clone()), Cell::text(x.harmonic.clone()), Cell::fixed(100.0 * c.probability, 2), Cell::fixed(c.q[0], 1), Cell::fixed(c.q[1], 1), Cell::fixed(c.q[2], 1), Cell::values(&[c.min, c.max], format!("{}–{}", num::fixed(c.min, 1), num::fixed(c.max, 1)))]);
                row
            })
            .collect();
        if rows.is_empty() {
            blocks.push(Block::Text("No excitation line crosses a tracked branch inside the operating range in any case.".into()));
        } else {
            blocks.push(Block::Table(Table::new("Critical speeds: where each excitation line crosses each tracked branch inside the operating range (the first crossing of a case), over the cases that have one", cols, rows)));
        }
    }
    for o in observed {
        blocks.push(Block::Text(o.text.clone()));
    }
    let shown = &d.highlighted;
    if !shown.is_empty() {
        blocks.push(Block::Figures { caption: "Distribution of the natural frequencies of the highlighted modes (30 equal bins between the smallest and largest value)".into(), plots: shown.iter().map(|&mi| histogram(&stats[mi])).collect() });
        if !random.is_empty() {
            for &mi in shown {
                let s = &stats[mi];
                let step = s.values.len().div_ceil(500).max(1);
                let plots = random
                    .iter()
                    .enumerate()
                    .map(|(ai, &a)| {
                        let pts: Vec<(f64, f64)> = s.values.iter().step_by(step).map(|v| (cases[v.0].1[a], v.1)).collect();
                        let mut p = XyPlot::new(format!("{}: ρ = {}", label(s), num::fixed(influence[mi][ai], 2)), crate::model::param_axis_label(&design.axes[a].label(), &design.axes[a].paths[0]), "Frequency (Hz)", vec![Series { name: String::new(), colour: type_colour(s.key.1), points: pts, style: Style::Dots }]);
                        p.y_range = Some(pad(s.min, s.max));
                        p.x_log = XyPlot::spans_decades(p.series[0].points.iter().map(|q| q.0));
                        Plot::Xy(p)
                    })
                    .collect();
                blocks.push(Block::Figures { caption: format!("{} against each random parameter ({})", label(s), if step == 1 { "every case".to_string() } else { format!("one case in {step} shown") }), plots });
            }
        }
    }
    if !random.is_empty() {
        let mut cols = vec![Column::new("Mode")];
        if has_grid {
            cols.insert(0, "Grid".into());
        }
        for &a in &random {
            let key = num::snake(&design.axes[a].label());
            cols.push(Column::keyed(format!("ρ: {}", design.axes[a].label()), &format!("rho_{key}")));
            cols.push(Column::keyed("share (%)", &format!("share_{key}_percent")));
        }
        let rows = stats
            .iter()
            .enumerate()
            .map(|(mi, s)| {
                let total: f64 = influence[mi].iter().map(|r| r * r).sum();
                let mut row = Vec::new();
                if has_grid {
                    row.push(Cell::text(grid_text(s.key.0)));
                }
                row.push(Cell::text(label(s)));
                for r in &influence[mi] {
                    row.push(Cell::fixed(*r, 3));
                    row.push(Cell::fixed(if total > 0.0 { 100.0 * r * r / total } else { 0.0 }, 1));
                }
                row
            })
            .collect();
        blocks.push(Block::Table(Table::new("Influence of each random parameter on each mode (Spearman's ρ and its share of Σρ²)", cols, rows)));
    }
    if d.write_samples {
        blocks.push(samples_csv(design, cases, &d.stages));
    }
blocks
}

struct Observation {
    nearest: Option<usize>,
    text: String,
    result: ObservedResult,
}

fn cap(s: &str) -> String {
    let mut c = s.chars();
    c.next().map(|f| f.to_uppercase().collect::<String>() + c.as_str()).unwrap_or_default()
}

fn pad(lo: f64, hi: f64) -> (f64, f64) {
    // A mode that barely moves gets a ±0.05 % window, so its ticks stay distinct and short.
    let d = (hi - lo).max(1e-3 * hi.abs().max(1e-9));
    (lo - 0.05 * d, hi + 0.05 * d)
}

fn risk_text(stats: &[ModeStats], harmonics: &[Harmonic], risks: &[Risk], any: &[f64], margin: f64, grid_text: &dyn Fn(usize) -> String, has_grid: bool) -> String {
    let mut parts = Vec::new();
    for (h, p) in harmonics.iter().zip(any) {
        let hit: Vec<String> = risks
            .iter()
            .filter(|r| harmonics[r.harmonic].name == h.name && r.probability > 0.0)
            .map(|r| {
                let s = &stats[r.mode];
                let g = if has_grid { format!(" [{}]", grid_text(s.key.0)) } else { String::new() };
                format!("{}{g} {} %", s.label.clone(), num::fixed(100.0 * r.probability, 1))
            })
            .collect();
        parts.push(if hit.is_empty() {
            format!("the {} excitation never comes within ±{} % of a natural frequency in any case", h.name, num::short(margin * 100.0))
        } else {
            format!("the {} excitation meets a resonance in {} % of the cases ({})", h.name, num::fixed(100.0 * p, 1), hit.join(", "))
        });
    }
    format!("Over the operating range, {}.", parts.join("; "))
}

fn interference_plot(stats: &[ModeStats], harmonics: &[Harmonic], observed: &[(f64, f64)], (lo, hi): (f64, f64), speed: &str) -> Plot {
    let top = harmonics.iter().map(|h| h.hz(hi)).fold(0.0f64, f64::max) * 1.15;
    let mut series = Vec::new();
    let mut named = std::collections::BTreeSet::new();
    for s in stats.iter().filter(|s| s.q[0] <= top) {
        for (k, q) in [s.q[0], s.q[2]].into_iter().enumerate() {
            let name = if k == 0 && named.insert(s.key.1) { format!("{} (5–95 %)", s.key.1.name()) } else { String::new() };
            series.push(Series { name, colour: type_colour(s.key.1), points: vec![(lo, q), (hi, q)], style: Style::Line });
        }
    }
    for h in harmonics {
        series.push(Series { name: h.name.clone(), colour: if h.mesh { 5 } else { 6 }, points: vec![(lo, h.hz(lo)), (hi, h.hz(hi))], style: Style::Line });
    }
    if !observed.is_empty() {
        series.push(Series { name: "observed".into(), colour: 4, points: observed.to_vec(), style: Style::Points });
    }
    let mut p = XyPlot::new("Natural-frequency bands and excitation harmonics", format!("{} speed (rpm)", cap(speed)), "Frequency (Hz)", series);
    p.x_range = Some((lo, hi));
    p.y_range = Some((0.0, top.max(1.0)));
    Plot::Xy(p)
}

fn histogram(s: &ModeStats) -> Plot {
    const BINS: usize = 30;
    // A mode that does not move (up to rounding) is one bar at its mean, on a ±1 % axis.
    let flat = s.max - s.min <= 1e-9 * s.max.abs();
    let (lo, hi) = if flat { (s.mean, s.mean) } else { (s.min, s.max) };
    let w = (hi - lo) / BINS as f64;
    let mut counts = vec![0usize; BINS];
    for v in &s.values {
        let b = if w > 0.0 { (((v.1 - lo) / w) as usize).min(BINS - 1) } else { 0 };
        counts[b] += 1;
    }
    let mut pts = vec![(lo, 0.0)];
    for (b, &c) in counts.iter().enumerate() {
        let (x0, x1) = (lo + w * b as f64, lo + w * (b + 1) as f64);
        pts.extend([(x0, c as f64), (x1, c as f64)]);
    }
    pts.push((hi, 0.0));
    let top = counts.iter().copied().max().unwrap_or(1) as f64;
    let mut p = XyPlot::new(s.label.clone(), "Frequency (Hz)", "Cases (count)", vec![Series { name: String::new(), colour: type_colour(s.key.1), points: pts, style: Style::Line }]);
    p.x_range = Some(if flat { (0.99 * lo, 1.01 * hi) } else { pad(lo, hi) });
    p.y_range = Some((0.0, top * 1.1));
    Plot::Xy(p)
}

fn samples_csv(d: &Design, cases: &[CaseResult], stages: &[String]) -> Block {
    let mut keys: Vec<(ModeType, usize, u8)> = Vec::new();
    for c in cases {
        for (k, o, st, _) in by_type_order(&c.2, &c.4) {
            if !keys.contains(&(k, o, st)) {
                keys.push((k, o, st));
            }
        }
    }
    keys.sort();
    let mut out = String::from("case");
    for a in &d.axes {
        out.push(',');
        out.push_str(&num::csv_cell(&a.label()));
    }
    for &(k, o, st) in &keys {
        out.push_str(&format!(",{} (Hz)", mode_label(k, o, st, stages)));
    }
    out.push('\n');
    for c in cases {
        out.push_str(&c.0.to_string());
        for v in &c.1 {
            out.push_str(&format!(",{v}"));
        }
        let row: BTreeMap<(ModeType, usize, u8), f64> = by_type_order(&c.2, &c.4).into_iter().map(|(k, o, st, f)| ((k, o, st), f)).collect();
        for key in &keys {
            out.push(',');
            if let Some(f) = row.get(key) {
                out.push_str(&f.to_string());
            }
        }
        out.push('\n');
    }
    Block::File { path: "study/samples.csv".into(), caption: "Every case: the varied values and the natural frequencies by type and order".into(), contents: out.into_bytes() }
}
