//! `kind: parametric_stability` — parametric instability of the gear under time-varying mesh stiffness
//! (beyond the thesis, which keeps the mesh stiffness constant): the Floquet multipliers of
//! M·q'' + C·q' + K(t)·q = 0 over one mesh period on a chart of mesh frequency against the peak-to-peak
//! stiffness variation, with the modes that each unstable region involves and the effect of planet phasing.
//!
//! K(t) is [`crate::model::mesh_variation`]: each mesh's stiffness a rectangular wave from its contact ratio
//! (or a sine), planet n's mesh shifted by its mesh phase from the tooth counts. The monodromy matrix is the
//! product of the exact transition matrices between the waves' switching times (4th-order Magnus steps for
//! the sine), [`crate::numerics::floquet`]. Instabilities of the mean system's modes appear near the mesh
//! frequencies f_mesh = (f_i + f_j)/k: primary instabilities at 2f_i/k (i = j) and combination ones
//! (i ≠ j). The equations are those of the rotating frame without the speed terms (Ω·G and Ω²·K_Ω are small
//! against the mesh stiffness variation at the speeds where these mesh frequencies occur; the Campbell kind
//! shows their effect on the frequencies). A loss factor η enters as its viscous equivalent η·k/ω at the
//! response frequency of the primary instabilities, ω = π·f_mesh.

use crate::analysis::{Kind, Block, Cell, Column, Datum, RunCtx, Table, Tidy};
use crate::model::kinematics::{self, Member};
use crate::error::{Error, Result};
use crate::input::budget::Cost;
use crate::input::values::{check_grid, Grid};
use crate::input::{CheckCtx, S};
use crate::model::excitation::{MeshKind, MeshSense, Phasing};
use crate::model::mesh_variation::{Variation, Waveform};
use crate::model::{self, modes, GearParams};
use crate::num;
use crate::numerics::{floquet, Mat, Scale};
use crate::plot::Plot;
use rayon::prelude::*;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use crate::analysis::mesh::common::FourierTerm;
use crate::analysis::mesh::common::Wave;
use crate::model::kinematics::gear_contact_ratios;

mod figures;
use crate::numerics::floquet::state;

/// A multiplier this far outside the unit circle is an instability (rounding of an undamped system's
/// multipliers, which lie on the circle, stays below 1e-9; a rigid-body mode's double multiplier 1 below 1e-7).
pub const UNSTABLE_ABOVE: f64 = 1e-6;

/// Contact ratios of the two mesh kinds.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ContactRatios {
    /// Sun–planet contact ratio.
    pub sun: S<f64>,
    /// Ring–planet contact ratio.
    pub ring: S<f64>,
}

/// `parametric_stability` parameters.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Mesh frequencies, Hz; or give `carrier_rpm`.
    #[serde(default)]
    pub mesh_frequency_hz: Option<S<Grid>>,
    /// Carrier speeds, rpm (positive), instead of `mesh_frequency_hz`: the mesh frequency follows from the
    /// teeth and the fixed member, f_mesh = Z_ring·|Ω_ring − Ω_carrier|/60, and the chart is drawn against speed.
    #[serde(default)]
    pub carrier_rpm: Option<S<Grid>>,
    /// Peak-to-peak mesh-stiffness variation over the mean (e.g. 0.2 for ±10 %).
    pub variation: S<Grid>,
    /// `rectangular` (default: single and double tooth contact from the contact ratio), `sine`, or
    /// `fourier` (the harmonics in `fourier:`).
    #[serde(default)]
    pub waveform: Option<S<Waveform>>,
    /// The harmonics of a `fourier` wave, scaled to each peak-to-peak `variation`.
    #[serde(default)]
    pub fourier: Option<S<Vec<FourierTerm>>>,
    /// Contact ratios; default from the teeth and module for standard full-depth teeth.
    #[serde(default)]
    pub contact_ratio: Option<ContactRatios>,
    /// `mesh` (default where the gear has teeth: each planet's meshes shifted by their mesh phase) or
    /// `in_phase`.
    #[serde(default)]
    pub phasing: Option<S<Phasing>>,
    /// The ring meshes' phase behind the sun meshes, a fraction of a mesh cycle (default 0).
    #[serde(default)]
    pub sun_ring_phase: Option<S<f64>>,
    /// With mesh phasing, also compute the chart with every planet in phase, to show the instabilities the
    /// tooth counts suppress (default true).
    #[serde(default)]
    pub compare_in_phase: Option<bool>,
    /// Keep the gear's damping (default true; false: the undamped chart).
    #[serde(default)]
    pub damping: Option<bool>,
    /// The fixed member (default ring): with the driven one it sets the direction each mesh turns.
    #[serde(default)]
    pub fixed: Option<S<Member>>,
    /// The driven member (default sun).
    #[serde(default)]
    pub input: Option<S<Member>>,
}

impl Spec {
    /// Checks the chart's axis: mesh frequencies or carrier speeds (with what those need), not both.
    fn check_axis(&self, ctx: &CheckCtx, g: &GearParams) -> Result<()> {
    match (&self.mesh_frequency_hz, &self.carrier_rpm) {
        (Some(_), Some(r)) => return Err(ctx.error(r, "carrier_rpm", "give the mesh frequencies or the carrier speeds, not both", None)),
        (None, None) => {
            return Err(ctx.error(
                &self.variation,
                "mesh_frequency_hz",
                "the chart needs its mesh frequencies or carrier speeds",
                Some("add `mesh_frequency_hz: {from: 20, to: 6000, points: 300}` or `carrier_rpm: {from: 10, to: 2000, points: 200}`".into()),
            ))
        }
        (Some(f), None) => {
            check_grid(ctx, f, "mesh_frequency_hz", 1e-3, 1e6, 2000, "Hz")?;
            if f.value.values().iter().any(|f| *f <= 0.0) {
                return Err(ctx.error(f, "mesh_frequency_hz", "mesh frequencies must be positive", None));
            }
        }
        (None, Some(r)) => {
            check_grid(ctx, r, "carrier_rpm", 1e-3, 1e6, 2000, "rpm")?;
            if r.value.values().iter().any(|f| *f <= 0.0) {
                return Err(ctx.error(r, "carrier_rpm", "carrier speeds must be positive (the direction follows from `fixed` and `input`)", None));
            }
            if g.teeth.is_none() {
                return Err(ctx.error(r, "carrier_rpm", "carrier speeds need the numbers of teeth to give the mesh frequency", Some("add `teeth: {sun: …, planet: …, ring: …}` to `gear:`, or give `mesh_frequency_hz`".into())));
            }
            if self.members().0 == Member::Carrier {
                return Err(ctx.error(r, "carrier_rpm", "with `fixed: carrier` (a star train) the carrier does not turn", Some("give `mesh_frequency_hz` instead".into())));
            }
        }
    }
        Ok(())
    }

    fn wave(&self) -> Wave<'_> {
        Wave { waveform: &self.waveform, fourier: &self.fourier }
    }

    fn waveform(&self) -> Waveform {
        self.wave().form()
    }

    /// Magnus steps per piece: one on the constant pieces of a rectangular wave, 64 per period of the
    /// highest harmonic of a smooth wave.
    fn steps(&self) -> usize {
        match self.waveform() {
            Waveform::Rectangular => 1,
            Waveform::Sine => 64,
            Waveform::Fourier => 64 * self.wave().terms().iter().map(|t| t.0 as usize).max().unwrap_or(1),
        }
    }

    /// The swept grid and its field name.
    fn axis(&self) -> Option<(&S<Grid>, &'static str)> {
        match (&self.mesh_frequency_hz, &self.carrier_rpm) {
            (Some(f), _) => Some((f, "mesh_frequency_hz")),
            (None, Some(r)) => Some((r, "carrier_rpm")),
            (None, None) => None,
        }
    }

    /// Mesh frequency per carrier rpm with the spec's fixed and driven members (`None` without teeth or
    /// with a carrier that does not turn).
    fn hz_per_rpm(&self, g: &GearParams) -> Option<f64> {
        let t = g.teeth?;
        let (fixed, input) = self.members();
        let sp = kinematics::speeds(t, fixed, input, 1.0)?;
        (sp.carrier != 0.0).then(|| kinematics::mesh_hz(t, &sp) / sp.carrier.abs())
    }

    /// The mesh frequencies, Hz, and with `carrier_rpm` the carrier speeds.
    fn frequencies(&self, g: &GearParams) -> (Vec<f64>, Option<Vec<f64>>) {
        match (&self.mesh_frequency_hz, &self.carrier_rpm) {
            (Some(f), _) => (f.value.values(), None),
            (None, Some(r)) => {
                let rpm = r.value.values();
                let per = self.hz_per_rpm(g).unwrap_or(1.0);
                (rpm.iter().map(|x| x * per).collect(), Some(rpm))
            }
            (None, None) => (Vec::new(), None),
        }
    }

    fn phasing(&self, g: &GearParams) -> Phasing {
        self.phasing.as_ref().map_or(if g.teeth.is_some() { Phasing::Mesh } else { Phasing::InPhase }, |p| p.value)
    }

    fn compare(&self, g: &GearParams) -> bool {
        self.phasing(g) == Phasing::Mesh && self.compare_in_phase.unwrap_or(true)
    }

    /// Contact ratios: given, or from the teeth and module.
    fn contact_ratios(&self, g: &GearParams) -> Option<(f64, f64)> {
        match &self.contact_ratio {
            Some(c) => Some((c.sun.value, c.ring.value)),
            None => gear_contact_ratios(g),
        }
    }

    fn members(&self) -> (Member, Member) {
        (self.fixed.as_ref().map_or(Member::Ring, |f| f.value), self.input.as_ref().map_or(Member::Sun, |i| i.value))
    }

    fn sense(&self, g: &GearParams) -> Option<MeshSense> {
        let t = g.teeth?;
        let (fixed, input) = self.members();
        let sp = kinematics::speeds(t, fixed, input, 1.0)?;
        Some(MeshSense::from_speeds(sp.carrier, sp.sun, sp.ring))
    }

    fn pieces(&self, g: &GearParams) -> usize {
        let n = g.planet_count();
        match self.waveform() {
            Waveform::Rectangular => 4 * n + 1,
            _ => self.steps(),
        }
    }
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let Ok(g) = ctx.gear() else { return Cost::default() };
        let Some((axis, field)) = self.axis() else { return Cost::default() };
        let points = (axis.value.values().len() * self.variation.value.values().len()) as f64
            * if self.compare(g) { 2.0 } else { 1.0 };
        let s = 2.0 * ctx.dofs() as f64;
        // Per piece: a Padé exponential (≈ 10 products with the squarings) and the product into Φ.
        let flops = points * self.pieces(g) as f64 * 11.0 * 2.0 * s.powi(3);
        let bytes = points * 64.0 + 64.0 * s * s * 8.0;
        Cost::of(axis, field, bytes, flops, format!("{points:.0} monodromy matrices of {s:.0} states"))
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let g = ctx.gear()?;
        self.check_axis(ctx, g)?;
        check_grid(ctx, &self.variation, "variation", 0.0, 1.99, 200, "fractions of the mean stiffness")?;
        self.wave().check(ctx)?;
        let cr = match (&self.contact_ratio, self.contact_ratios(g)) {
            (Some(c), Some(r)) => {
                for (v, f) in [(&c.sun, "contact_ratio.sun"), (&c.ring, "contact_ratio.ring")] {
                    if !(v.value.is_finite() && (1.0..=5.0).contains(&v.value)) {
                        return Err(ctx.error(v, f, format!("must be a contact ratio from 1 to 5, got {}: below 1 no tooth pair is in contact for part of each mesh cycle", v.value), None));
                    }
                }
                r
            }
            (None, Some(r)) => r,
            (_, None) if self.waveform() != Waveform::Rectangular => (1.5, 1.5),
            (_, None) => {
                return Err(ctx.error(
                    &self.variation,
                    "contact_ratio",
                    "the rectangular stiffness wave needs the contact ratios",
                    Some("give `contact_ratio: {sun: 1.6, ring: 1.8}`, or `teeth` and `module_mm` in `gear:`, or use `waveform: sine`".into()),
                ))
            }
        };
        if let Some(p) = self.phasing.as_ref().filter(|p| p.value == Phasing::Mesh && g.teeth.is_none()) {
            return Err(ctx.error(
                p,
                "phasing",
                "mesh phasing needs the numbers of teeth",
                Some("add `teeth: {sun: …, planet: …, ring: …}` to `gear:`, or use `phasing: in_phase`".into()),
            ));
        }
        let (fixed, input) = self.members();
        if fixed == input || fixed == Member::Planet || input == Member::Planet {
            let (at, field) = match (&self.input, &self.fixed) {
                (Some(i), _) => (i, "input"),
                (None, Some(f)) => (f, "fixed"),
                (None, None) => unreachable!("the defaults (ring fixed, sun driven) differ"),
            };
            return Err(ctx.error(at, field, "the fixed and the driven member must be two of carrier, sun and ring", None));
        }
        if let Some(p) = &self.sun_ring_phase {
            if !(p.value.is_finite() && (0.0..1.0).contains(&p.value)) {
                return Err(ctx.error(p, "sun_ring_phase", format!("must be a fraction of a mesh cycle in [0, 1), got {}", p.value), None));
            }
        }
        // Teeth never pull: the lowest stiffness over the cycle stays positive.
        let top = self.variation.value.values().into_iter().fold(0.0, f64::max);
        let probe = self.wave().shape(cr, top);
        if probe.min_factor() <= 0.0 {
            return Err(ctx.error(
                &self.variation,
                "variation",
                format!("a peak-to-peak variation of {top} makes the single-contact stiffness {:.3} of the mean: not positive", probe.min_factor()),
                Some("keep the variation below 1/d for a rectangular wave (d: the contact ratio less its whole part), below 2 for a sine, and below 1/|m| for a Fourier wave (m: its lowest value when scaled to a peak to peak of 1)".into()),
            ));
        }
        if g.planet_count() == 0 || (g.sun_planet.k == 0.0 && g.ring_planet.k == 0.0) {
            return Err(ctx.error(&self.variation, "variation", "the gear has no mesh whose stiffness could vary", None));
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        self.solve(ctx)
    }
}

/// The chart and what it shows.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The waveform.
    pub waveform: Waveform,
    /// Contact ratios used (sun–planet, ring–planet).
    pub contact_ratio: [f64; 2],
    /// The phasing of the chart.
    pub phasing: Phasing,
    /// Whether damping was kept.
    pub damped: bool,
    /// Every mesh's phase (lead over planet 1's sun mesh, fraction of a cycle).
    pub meshes: Vec<MeshPhase>,
    /// The mean system's elastic natural frequencies, Hz, with their types (the modes the regions name).
    pub modes: Vec<MeanMode>,
    /// Mesh frequencies, Hz.
    pub mesh_frequency_hz: Vec<f64>,
    /// The carrier speeds of those mesh frequencies, rpm (with `carrier_rpm`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub carrier_rpm: Option<Vec<f64>>,
    /// Peak-to-peak variations over the mean.
    pub variation: Vec<f64>,
    /// The chart with the spec's phasing: one row per variation, one entry per mesh frequency.
    pub chart: Vec<Vec<Point>>,
    /// The same chart with every planet in phase (with `compare_in_phase`).
    pub in_phase_chart: Option<Vec<Vec<Point>>>,
    /// The unstable regions at the largest variation, with the modes they involve.
    pub regions: Vec<Region>,
}

/// One mesh's phase.
#[derive(Debug, Serialize, JsonSchema)]
pub struct MeshPhase {
    /// Which mesh.
    pub mesh: MeshKind,
    /// Its planet.
    pub planet: usize,
    /// Its lead, a fraction of a cycle in [0, 1).
    pub phase: f64,
}

/// A mode of the mean system.
#[derive(Debug, Serialize, JsonSchema)]
pub struct MeanMode {
    /// Its number among the elastic modes (by frequency).
    pub mode: usize,
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Lin & Parker type.
    #[serde(rename = "type")]
    pub kind: modes::ModeType,
}

/// One point of the chart.
#[derive(Debug, Clone, Copy, Serialize, JsonSchema)]
pub struct Point {
    /// The largest Floquet multiplier's modulus (the rigid-body drift multiplier 1 left out).
    pub max_multiplier: f64,
    /// The growth rate ln|μ|max·f_mesh, 1/s (negative: decaying).
    pub growth_rate_per_s: f64,
    /// Whether some multiplier lies outside the unit circle (by more than [`UNSTABLE_ABOVE`]).
    pub unstable: bool,
}

/// A run of unstable mesh frequencies at the largest variation.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Region {
    /// Its lowest and highest unstable mesh frequency on the grid, Hz.
    pub from_hz: f64,
    /// Highest.
    pub to_hz: f64,
    /// The carrier speeds of `from_hz` and `to_hz`, rpm (with `carrier_rpm`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub rpm: Option<[f64; 2]>,
    /// The largest multiplier in it.
    pub max_multiplier: f64,
    /// The largest growth rate in it, 1/s (the response grows as e^{rate·t}).
    pub max_growth_rate_per_s: f64,
    /// The combination (f_i + f_j)/k of mean-system modes nearest its centre.
    pub resonance: Resonance,
    /// Whether the chart with every planet in phase has it too (false: only the phasing brings it).
    pub also_in_phase: Option<bool>,
}

/// A parametric resonance condition f_mesh = (f_i + f_j)/k.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct Resonance {
    /// Mode i (1-based among the elastic modes).
    pub i: usize,
    /// Mode j (j = i: primary).
    pub j: usize,
    /// The order k.
    pub k: usize,
    /// (f_i + f_j)/k, Hz.
    pub mesh_frequency_hz: f64,
    /// A label, e.g. "2·f5 (primary, k = 1)".
    pub label: String,
}

/// A region of the in-phase chart that the tooth counts suppress.
fn nearest(modes: &[MeanMode], f: f64) -> Option<Resonance> {
    let mut best: Option<Resonance> = None;
    for (a, mi) in modes.iter().enumerate() {
        for mj in &modes[a..] {
            for k in 1..=2 {
                let fm = (mi.frequency_hz + mj.frequency_hz) / k as f64;
                if best.as_ref().is_none_or(|b| (fm - f).abs() < (b.mesh_frequency_hz - f).abs()) {
                    let label = if mi.mode == mj.mode {
                        format!("2·f{} (primary, k = {k})", mi.mode)
                    } else {
                        format!("f{} + f{} (combination, k = {k})", mi.mode, mj.mode)
                    };
                    best = Some(Resonance { i: mi.mode, j: mj.mode, k, mesh_frequency_hz: fm, label });
                }
            }
        }
    }
    best
}

/// The runs of unstable points of one row: (first, last) indices.
fn runs(row: &[Point]) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, p) in row.iter().enumerate() {
        match (p.unstable, start) {
            (true, None) => start = Some(i),
            (false, Some(s)) => {
                out.push((s, i - 1));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s, row.len() - 1));
    }
    out
}

impl Spec {
    #[allow(clippy::too_many_lines)] // 115 lines: to be split (issue #34, item 7)
    fn solve(&self, ctx: &RunCtx) -> Result<Results> {
        let g = ctx.gear()?;
        let m = model::build(g);
        let n = m.n();
        let cr = self.contact_ratios(g).unwrap_or((1.5, 1.5));
        let phasing = self.phasing(g);
        let damped = self.damping.unwrap_or(true);
        let sense = self.sense(g);
        let srp = self.sun_ring_phase.as_ref().map_or(0.0, |p| p.value);
        let (fs, rpm) = self.frequencies(g);
        let vs = self.variation.value.values();
        // Modal coordinates of the mean system, q = Φ·y (Φᵀ·M·Φ = I): K(t) becomes Λ + Σ (k_m(t) − k̄_m)·p_m·p_mᵀ
        // with p_m = Φᵀ·b_m. A rigid-body mode that no mesh deflects and no damper touches (the gear
        // turning as a train) is decoupled from the others at every instant and left out: its double
        // multiplier 1 (a Jordan block: drift, not growth) would otherwise read as a marginal instability.
        let sm = crate::numerics::sym_definite(&m.k, &m.m)?;
        let w2max = sm.omega2.iter().copied().fold(0.0, f64::max).max(1.0);
        let probe = Variation::new(&m, g, self.wave().shape(cr, 0.0), None, 0.0);
        let coupled = |j: usize| {
            let col: Vec<f64> = (0..n).map(|i| sm.shapes[(i, j)]).collect();
            let size = col.iter().map(|v| v.abs()).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
            let mesh = probe.meshes.iter().any(|ms| ms.b.iter().map(|&(i, c)| c * col[i]).sum::<f64>().abs() > 1e-9 * size);
            // (A hysteretic stiffness η·k·b·bᵀ vanishes on such a mode with its stiffness.)
            let damper = (0..n).any(|i| (0..n).map(|k| m.c[(i, k)] * col[k]).sum::<f64>().abs() > 1e-12 * size * (0..n).map(|k| m.c[(i, k)].abs()).sum::<f64>().max(f64::MIN_POSITIVE));
            mesh || damper
        };
        let keep: Vec<usize> = (0..n).filter(|&j| sm.omega2[j] > 1e-10 * w2max || coupled(j)).collect();
        let r_n = keep.len();
        // A kept rigid-body mode (coupled by a damper, not deflecting any spring of the mean system, so of no
        // spring at any instant) has the solution x = φ at rest: a multiplier exactly 1 whatever the
        // damping. It is drift, not growth, and is left out of the largest multiplier (else a damped gear
        // could never show its margin below 1).
        let rigid = keep.iter().filter(|&&j| sm.omega2[j] <= 1e-10 * w2max).count();
        let phi = Mat::<f64>::from_fn(n, r_n, |i, j| sm.shapes[(i, keep[j])]);
        let lambda = Mat::<f64>::from_fn(r_n, r_n, |i, j| if i == j { sm.omega2[keep[i]].max(0.0) } else { 0.0 });
        let project = |a: &Mat<f64>| phi.transpose() * a * &phi;
        let (c_modal, kh_modal) = (project(&m.c), project(&m.kh));
        let ws = w2max.sqrt().max(1.0);
        let has_kh = m.has_hysteresis();
        let chart = |sense: Option<MeshSense>| -> Result<Vec<Vec<Point>>> {
            vs.iter()
                .map(|&v| {
                    let var = Variation::new(&m, g, self.wave().shape(cr, v), sense, srp);
                    let p: Vec<Vec<f64>> = var
                        .meshes
                        .iter()
                        .map(|ms| (0..r_n).map(|j| ms.b.iter().map(|&(i, c)| c * phi[(i, j)]).sum()).collect())
                        .collect();
                    let k_at = |x: f64| {
                        let mut k = lambda.clone();
                        for (ms, pm) in var.meshes.iter().zip(&p) {
                            let dk = (var.factor(ms.kind, x + ms.phase) - 1.0) * ms.k_mean;
                            if dk != 0.0 {
                                for i in 0..r_n {
                                    for j in 0..r_n {
                                        k[(i, j)] += dk * pm[i] * pm[j];
                                    }
                                }
                            }
                        }
                        k
                    };
                    let breaks = var.breakpoints();
                    fs.par_iter()
                        .map(|&f| {
                            let period = 1.0 / f;
                            let c = if !damped {
                                Mat::<f64>::zeros(r_n, r_n)
                            } else if has_kh {
                                &c_modal + &kh_modal * Scale(1.0 / (std::f64::consts::PI * f))
                            } else {
                                c_modal.clone()
                            };
                            let a = |t: f64| state(&k_at(t / period), &c, ws);
                            let times: Vec<f64> = breaks.iter().map(|x| x * period).collect();
                            let steps = self.steps();
                            let phi = floquet::monodromy(&a, &times, steps);
                            let mut mu = floquet::multipliers(&phi)?;
                            for _ in 0..rigid {
                                let near = (0..mu.len()).min_by(|&a, &b| (mu[a] - 1.0).norm().total_cmp(&(mu[b] - 1.0).norm()));
                                if let Some(i) = near.filter(|&i| (mu[i] - 1.0).norm() < 1e-6) {
                                    mu.swap_remove(i);
                                }
                            }
                            let top = mu.iter().map(|z| z.norm()).fold(0.0, f64::max);
                            Ok(Point {
                                max_multiplier: top,
                                growth_rate_per_s: top.ln() * f,
                                unstable: top > 1.0 + UNSTABLE_ABOVE,
                            })
                        })
                        .collect::<Result<Vec<Point>>>()
                })
                .collect()
        };
        let phased = chart(if phasing == Phasing::Mesh { sense } else { None })?;
        let in_phase = if self.compare(g) { Some(chart(None)?) } else { None };
        let mean = crate::model::modes::undamped_modes(g)?;
        let top_f = mean.iter().map(|md| md.frequency_hz).fold(0.0, f64::max);
        let modes: Vec<MeanMode> = mean
            .iter()
            .filter(|md| md.frequency_hz > 1e-6 * top_f.max(1.0))
            .enumerate()
            .map(|(i, md)| MeanMode { mode: i + 1, frequency_hz: md.frequency_hz, kind: md.kind })
            .collect();
        let last = vs.len() - 1;
        let regions = runs(&phased[last])
            .into_iter()
            .map(|(a, b)| {
                let centre = 0.5 * (fs[a] + fs[b]);
                let max_multiplier = phased[last][a..=b].iter().map(|p| p.max_multiplier).fold(0.0, f64::max);
                let max_growth_rate_per_s = phased[last][a..=b].iter().map(|p| p.growth_rate_per_s).fold(f64::NEG_INFINITY, f64::max);
                let also = in_phase.as_ref().map(|ip| ip[last][a..=b].iter().any(|p| p.unstable));
                let resonance = nearest(&modes, centre).ok_or_else(|| Error::Unsupported("the gear has no elastic mode".into()))?;
                Ok(Region { from_hz: fs[a], to_hz: fs[b], rpm: rpm.as_ref().map(|r| [r[a], r[b]]), max_multiplier, max_growth_rate_per_s, resonance, also_in_phase: also })
            })
            .collect::<Result<Vec<Region>>>()?;
        let var = Variation::new(&m, g, self.wave().shape(cr, 0.0), if phasing == Phasing::Mesh { sense } else { None }, srp);
        Ok(Results {
            waveform: self.waveform(),
            contact_ratio: [cr.0, cr.1],
            phasing,
            damped,
            meshes: var.meshes.iter().map(|ms| MeshPhase { mesh: ms.kind, planet: ms.planet, phase: ms.phase }).collect(),
            modes,
            mesh_frequency_hz: fs,
            carrier_rpm: rpm,
            variation: vs,
            chart: phased,
            in_phase_chart: in_phase,
            regions,
        })
    }
}

/// The regions of the in-phase chart (at the largest variation) that the phased chart does not have.
fn suppressed(r: &Results) -> Vec<(f64, f64, Resonance)> {
    let Some(ip) = &r.in_phase_chart else { return Vec::new() };
    let last = r.variation.len() - 1;
    runs(&ip[last])
        .into_iter()
        .filter(|&(a, b)| !r.chart[last][a..=b].iter().any(|p| p.unstable))
        .filter_map(|(a, b)| {
            let centre = 0.5 * (r.mesh_frequency_hz[a] + r.mesh_frequency_hz[b]);
            nearest(&r.modes, centre).map(|res| (r.mesh_frequency_hz[a], r.mesh_frequency_hz[b], res))
        })
        .collect()
}

/// Text, the mesh phases, the regions, the chart and the growth rate at the largest variation.
#[allow(clippy::too_many_lines)] // 205 lines: to be split (issue #34, item 7)
pub fn present(r: &Results) -> Vec<Block> {
    let pct = |v: f64| 100.0 * v;
    // With `carrier_rpm` the figures are drawn against the carrier speed (the mesh frequency is proportional).
    let per = r.carrier_rpm.as_ref().and_then(|rpm| (r.mesh_frequency_hz[0] > 0.0).then(|| rpm[0] / r.mesh_frequency_hz[0]));
    let to_x = |f: f64| per.map_or(f, |p| f * p);
    let x_label = if per.is_some() { "Carrier speed (rpm)" } else { "Mesh frequency (Hz)" };
    let top = r.variation.last().copied().unwrap_or(0.0);
    let mut text = format!(
        "Floquet multipliers of the gear with time-varying mesh stiffness ({} wave, contact ratios {:.3} sun–planet and {:.3} ring–planet, {}), over one mesh period, at {} mesh frequencies × {} stiffness variations. A multiplier outside the unit circle (by more than {UNSTABLE_ABOVE:e}) is a parametric instability: the response grows without an external force. The planets' meshes are {}.",
        match r.waveform { Waveform::Rectangular => "rectangular", Waveform::Sine => "sine", Waveform::Fourier => "Fourier" },
        r.contact_ratio[0],
        r.contact_ratio[1],
        if r.damped { "with the gear's damping" } else { "undamped" },
        r.mesh_frequency_hz.len(),
        r.variation.len(),
        match r.phasing { Phasing::Mesh => "phased by the tooth counts (mesh phasing)", Phasing::InPhase => "all in phase" },
    );
    if let Some(p) = per {
        text.push_str(&format!(" The mesh frequencies are those of carrier speeds from {} to {} rpm (f_mesh = {} Hz per rpm from the teeth and the fixed member).", num::short(to_x(r.mesh_frequency_hz[0])), num::short(to_x(*r.mesh_frequency_hz.last().unwrap_or(&0.0))), num::sig(1.0 / p, 5)));
    }
    let sup = suppressed(r);
    if r.in_phase_chart.is_some() {
        text.push_str(&format!(
            " At {:.0} % variation the phased gear has {} unstable region(s); with every planet in phase it would have {} more that the tooth counts suppress.",
            pct(top),
            r.regions.len(),
            sup.len()
        ));
    }
    text.push_str(&figures::margin_text(r, x_label, per));
    let phase_rows = r
        .meshes
        .iter()
        .map(|ms| {
            vec![
                Cell::text(match ms.mesh { MeshKind::SunPlanet => "sun–planet", MeshKind::RingPlanet => "ring–planet" }),
                Cell::int(ms.planet),
                Cell::fixed(ms.phase, 4),
            ]
        })
        .collect();
    let phases = Table::new(
        "Mesh phases: each mesh's lead over planet 1's sun–planet mesh (fraction of a mesh cycle)",
        vec![Column::keyed("Mesh", "mesh"), Column::keyed("Planet", "planet"), Column::keyed("Phase (cycles)", "phase_cycles")],
        phase_rows,
    );
    let mut region_rows: Vec<Vec<Cell>> = r
        .regions
        .iter()
        .map(|g| {
            let mut row = vec![
                Cell::fixed(g.from_hz, 1),
                Cell::fixed(g.to_hz, 1),
                Cell::fixed(g.max_multiplier, 6),
                Cell::sig(g.max_growth_rate_per_s, 3),
                Cell::text(&g.resonance.label),
                Cell::fixed(g.resonance.mesh_frequency_hz, 1),
                Cell::text(match g.also_in_phase {
                    Some(true) => "in phase too",
                    Some(false) => "phasing only",
                    None => "—",
                }),
            ];
            if per.is_some() {
                row.splice(2..2, [Cell::fixed(to_x(g.from_hz), 1), Cell::fixed(to_x(g.to_hz), 1)]);
            }
            row
        })
        .collect();
    for (a, b, res) in &sup {
        let mut row = vec![
            Cell::fixed(*a, 1),
            Cell::fixed(*b, 1),
            Cell::missing("stable"),
            Cell::missing("—"),
            Cell::text(&res.label),
            Cell::fixed(res.mesh_frequency_hz, 1),
            Cell::text("suppressed"),
        ];
        if per.is_some() {
            row.splice(2..2, [Cell::fixed(to_x(*a), 1), Cell::fixed(to_x(*b), 1)]);
        }
        region_rows.push(row);
    }
    let mut region_columns = vec![
        Column::keyed("From (Hz)", "from_hz"),
        Column::keyed("To (Hz)", "to_hz"),
        Column::keyed("Largest |μ| (–)", "max_multiplier"),
        Column::keyed("Largest growth rate (1/s)", "max_growth_rate_per_s"),
        Column::keyed("Nearest resonance", "resonance"),
        Column::keyed("(f_i + f_j)/k (Hz)", "resonance_hz"),
        Column::keyed("Planets in phase", "phasing_effect"),
    ];
    if per.is_some() {
        region_columns.splice(2..2, [Column::keyed("From (rpm)", "from_rpm"), Column::keyed("To (rpm)", "to_rpm")]);
    }
    let regions = Table::new(
        format!("Unstable regions at {:.0} % peak-to-peak variation and the mean-system modes they involve; last column: whether the gear with every planet in phase is unstable there too (\"phasing only\": the tooth counts bring it), or \"suppressed\": a region of the in-phase gear that the tooth counts remove", pct(top)),
        region_columns,
        region_rows,
    );
    // Every point of the chart(s) as tidy data.
    let mut tidy_rows = Vec::new();
    for (name, ch) in [("spec", Some(&r.chart)), ("in_phase", r.in_phase_chart.as_ref())] {
        let Some(ch) = ch else { continue };
        for (vi, row) in ch.iter().enumerate() {
            for (fi, p) in row.iter().enumerate() {
                let mut row = vec![
                    Datum::Text(name.into()),
                    Datum::Num(r.mesh_frequency_hz[fi]),
                    Datum::Num(r.variation[vi]),
                    Datum::Num(p.max_multiplier),
                    Datum::Num(p.growth_rate_per_s),
                    Datum::Text(if p.unstable { "unstable" } else { "stable" }.into()),
                ];
                if let Some(rpm) = &r.carrier_rpm {
                    row.insert(1, Datum::Num(rpm[fi]));
                }
                tidy_rows.push(row);
            }
        }
    }
    let mut tidy_columns: Vec<String> = ["phasing", "mesh_frequency_hz", "variation", "max_multiplier", "growth_rate_per_s", "stability"].map(String::from).to_vec();
    if r.carrier_rpm.is_some() {
        tidy_columns.insert(1, "carrier_rpm".into());
    }
    let regions = regions.with_tidy(Tidy { columns: tidy_columns, rows: tidy_rows });
    let (chart, rate) = figures::charts(r, &sup, x_label, per);
    let modes_text = r
        .modes
        .iter()
        .map(|md| format!("f{} = {} Hz ({})", md.mode, num::fixed(md.frequency_hz, 1), md.kind.name()))
        .collect::<Vec<_>>()
        .join(", ");
    vec![
        Block::Text(text),
        Block::Table(phases),
        Block::Text(format!("Mean-system elastic modes (undamped, mean mesh stiffness): {modes_text}.")),
        Block::Table(regions),
        Block::Figures { caption: figures::chart_caption(r), plots: vec![chart] },
        Block::Figures {
            caption: format!("Growth rate of the largest Floquet multiplier against {} at the largest variation (above 0: unstable; below: the slowest decay)", if per.is_some() { "carrier speed" } else { "mesh frequency" }),
            plots: vec![Plot::Xy(rate)],
        },
    ]
}
