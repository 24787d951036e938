//! `kind: mesh_forces` — dynamic mesh forces under a mean input torque with time-varying mesh stiffness
//! (beyond the thesis): the dynamic factor (peak dynamic over static mesh force) of the sun–planet and
//! ring–planet meshes, the planet load-sharing factor, and tooth separation, against carrier speed or load.
//!
//! The sun carries the input torque T and the carrier the output torque −T·(1 + Z_r/Z_s) (ring fixed), so
//! the train's rigid-body rotation has no net force. The static deflection q_s of the mean system under
//! those torques (u = r_b·θ: a force T/r_b on u_s and the carrier's torque over the planet-centre radius on
//! u_c) sets the loaded flank of every mesh, s_m = sign(b_m·q_s). With δ_m = s_m·b_m·q the mesh carries
//! f_m = k_m(t)·δ_m while δ_m > 0; with `separation` it carries nothing while the teeth are apart
//! (0 ≥ δ_m ≥ −backlash) and k_m(t)·(δ_m + backlash) on the back flank beyond the backlash; without it the
//! contact stays linear. The equations M·q'' + C·q' + (K̄ − Σ k̄_m·b_m·b_mᵀ)·q + Σ s_m·f_m·b_m = F are
//! integrated by Dormand–Prince 5(4) from the steady state of the mean linear system (the static
//! deflection plus the exact response to the transmission error), piece by piece between the switching
//! times of the stiffness waves ([`crate::model::mesh_variation`], as in `parametric_stability`), over
//! `cycles` mesh cycles; the peaks and the separation are taken over the last `record_cycles`. The speed
//! sets the mesh frequency f_mesh = Z_r·|Ω_c|/60; the speed terms of the rotating frame are left out.

use crate::analysis::{Kind, Block, Cell, Column, Datum, RunCtx, Table, Tidy};
use crate::model::kinematics::{self, Member};
use crate::error::{Error, Result};
use crate::input::budget::Cost;
use crate::input::values::{check_grid, Grid};
use crate::input::{CheckCtx, S};
use crate::model::excitation::{MeshKind, MeshSense};
use super::common::{FourierTerm, Wave};
use crate::model::mesh_variation::{Variation, Waveform};
use crate::model::{self, BodyId, Dir};
use crate::numerics::ode::{integrate, Tolerances};
use crate::numerics::{Scale, C64};
use crate::plot::{Plot, Series, Style, XyPlot};
use rayon::prelude::*;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Output samples per mesh cycle over the recorded cycles.
const SAMPLES_PER_CYCLE: usize = 96;

/// Mesh cycles drawn in the time-history figure (the last ones integrated).
const SHOWN_CYCLES: u32 = 3;

/// The longest period, in mesh cycles, looked for in the recorded response.
const MAX_PERIOD: usize = 8;

/// The recorded mesh forces repeat after p cycles where every sample is within this fraction of the
/// largest peak of the one p cycles before: 1 %, above the ~0.1 % that an undamped bearing mode's free
/// vibration from the start leaves on the test rig, well below the tens of percent of a chaotic response.
const PERIOD_TOL: f64 = 1e-2;

/// `mesh_forces` parameters.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Carrier speeds, rpm (ring fixed, sun driven).
    pub carrier_rpm: S<Grid>,
    /// Sun input torques, N·m.
    pub torque_nm: S<Grid>,
    /// Peak-to-peak mesh-stiffness variation over the mean (default 0.3).
    #[serde(default)]
    pub variation: Option<S<f64>>,
    /// `rectangular` (default), `sine` or `fourier` (the harmonics in `fourier:`).
    #[serde(default)]
    pub waveform: Option<S<Waveform>>,
    /// The harmonics of a `fourier` wave, scaled to the peak-to-peak `variation`.
    #[serde(default)]
    pub fourier: Option<S<Vec<FourierTerm>>>,
    /// The ring meshes' phase behind the sun meshes, a fraction of a mesh cycle (default 0; a property of
    /// the tooth geometry).
    #[serde(default)]
    pub sun_ring_phase: Option<S<f64>>,
    /// Let the teeth separate (default true); false keeps the contact linear.
    #[serde(default)]
    pub separation: Option<bool>,
    /// Backlash, m: beyond it the back flanks touch (default: none, the teeth never meet on the back).
    #[serde(default)]
    pub backlash_m: Option<S<f64>>,
    /// Transmission error of every mesh, m: a sinusoid at the mesh frequency, each mesh at its mesh phase,
    /// independent of the load (default 0). It adds to the loaded-flank deflection (it presses the teeth
    /// together where positive).
    #[serde(default)]
    pub transmission_error_m: Option<S<f64>>,
    /// Mesh cycles integrated (default 300).
    #[serde(default)]
    pub cycles: Option<S<u32>>,
    /// The last cycles over which peaks and separation are taken (default 60).
    #[serde(default)]
    pub record_cycles: Option<S<u32>>,
}

impl Spec {
    fn cycles(&self) -> (u32, u32) {
        (self.cycles.as_ref().map_or(300, |c| c.value), self.record_cycles.as_ref().map_or(60, |c| c.value))
    }
    fn variation(&self) -> f64 {
        self.variation.as_ref().map_or(0.3, |v| v.value)
    }
    fn wave(&self) -> Wave<'_> {
        Wave { waveform: &self.waveform, fourier: &self.fourier }
    }
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let Ok(g) = ctx.gear() else { return Cost::default() };
        let m = model::build(g);
        let points = (self.carrier_rpm.value.values().len() * self.torque_nm.value.values().len()) as f64;
        let (cycles, _) = self.cycles();
        // Steps per cycle at each speed: the output samples or the stability bound at the highest natural
        // frequency, whichever is more; a slow speed has long mesh cycles and so many steps in each (the
        // estimate takes every speed as it is, so 0.01 rpm is counted, not floored).
        let teeth = g.teeth.map_or(100, |t| t.ring);
        let w_max = crate::input::budget::omega_max(&m);
        let torques = self.torque_nm.value.values().len() as f64;
        let steps: f64 = self
            .carrier_rpm
            .value
            .values()
            .iter()
            .map(|r| {
                let fm = crate::model::kinematics::mesh_frequency_hz(teeth, *r).max(f64::MIN_POSITIVE);
                torques * cycles as f64 * (SAMPLES_PER_CYCLE as f64).max(w_max / fm / 3.0)
            })
            .sum();
        let s = 2.0 * m.n() as f64;
        Cost::of(&self.carrier_rpm, "carrier_rpm", points * 4096.0, steps * 7.0 * 2.0 * s * s, format!("{points:.0} time simulations of {cycles} mesh cycles"))
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let g = ctx.gear()?;
        check_grid(ctx, &self.carrier_rpm, "carrier_rpm", -1e5, 1e5, 200, "rpm")?;
        check_grid(ctx, &self.torque_nm, "torque_nm", -1e7, 1e7, 200, "N·m")?;
        if self.carrier_rpm.value.values().contains(&0.0) {
            return Err(ctx.error(&self.carrier_rpm, "carrier_rpm", "a speed of 0 has no mesh cycle", None));
        }
        if self.torque_nm.value.values().contains(&0.0) {
            return Err(ctx.error(&self.torque_nm, "torque_nm", "a torque of 0 leaves the meshes unloaded: no static mesh force to compare with", None));
        }
        let (Some(_), Some(_)) = (g.teeth, g.module_mm) else {
            return Err(ctx.error(&self.torque_nm, "torque_nm", "mesh forces need the teeth and the module (base radii, contact ratios, mesh phases)", Some("add `teeth: {sun: …, planet: …, ring: …}` and `module_mm` to `gear:`".into())));
        };
        self.wave().check(ctx)?;
        if let Some(v) = &self.variation {
            let probe = self.wave().shape(contact(g), v.value);
            if !(v.value.is_finite() && v.value >= 0.0) || probe.min_factor() <= 0.0 {
                return Err(ctx.error(v, "variation", format!("must be a peak-to-peak variation ≥ 0 that keeps the single-contact stiffness positive, got {}", v.value), None));
            }
        }
        if let Some(e) = &self.transmission_error_m {
            if !(e.value.is_finite() && (0.0..1e-3).contains(&e.value)) {
                return Err(ctx.error(e, "transmission_error_m", format!("must be an amplitude in m from 0 to 0.001, got {}", e.value), None));
            }
        }
        if let Some(p) = &self.sun_ring_phase {
            if !(p.value.is_finite() && (0.0..1.0).contains(&p.value)) {
                return Err(ctx.error(p, "sun_ring_phase", format!("must be a fraction of a mesh cycle in [0, 1), got {}", p.value), None));
            }
        }
        if let Some(b) = &self.backlash_m {
            if !(b.value.is_finite() && b.value > 0.0 && b.value < 1e-2) {
                return Err(ctx.error(b, "backlash_m", format!("must be a backlash in m between 0 and 0.01, got {}", b.value), None));
            }
        }
        let (c, r) = self.cycles();
        if let Some(cy) = &self.cycles {
            if !(10..=100_000).contains(&c) {
                return Err(ctx.error(cy, "cycles", format!("must be 10 to 100000 mesh cycles, got {c}"), None));
            }
        }
        if let Some(rc) = &self.record_cycles {
            if r == 0 || r >= c {
                return Err(ctx.error(rc, "record_cycles", format!("must be at least 1 and fewer than the {c} cycles integrated, got {r}"), None));
            }
        }
        if g.planet_count() == 0 {
            return Err(ctx.error(&self.torque_nm, "torque_nm", "the gear has no planet, so no mesh", None));
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        self.solve(ctx)
    }
}

/// The gear's contact ratios (checked to exist: `check` requires teeth and module).
fn contact(g: &model::GearParams) -> (f64, f64) {
    crate::model::kinematics::gear_contact_ratios(g).unwrap_or((1.5, 1.5))
}

/// The results at every operating point.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The stiffness waveform.
    pub waveform: Waveform,
    /// Peak-to-peak stiffness variation over the mean.
    pub variation: f64,
    /// Whether the teeth may separate.
    pub separation: bool,
    /// Backlash, m (none: the back flanks never touch).
    pub backlash_m: Option<f64>,
    /// Transmission error amplitude, m.
    pub transmission_error_m: f64,
    /// The ring meshes' phase behind the sun meshes, cycles.
    pub sun_ring_phase: f64,
    /// Static mesh force per N·m of input torque (sun–planet, ring–planet, the mean over planets), N.
    pub static_force_per_nm: [f64; 2],
    /// The points, speeds in the outer and torques in the inner order.
    pub points: Vec<PointResult>,
    /// Per carrier speed with several torques: up to which torque the teeth separate.
    pub separation_onset: Vec<Onset>,
    /// The mesh forces over the last cycles at one point: where the teeth only just separate (the largest
    /// torque with separation), or the largest dynamic factor where they never separate.
    pub history: History,
}

/// Where separation starts at one speed.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Onset {
    /// Carrier speed, rpm.
    pub carrier_rpm: f64,
    /// The largest torque of the grid at which some mesh separates, N·m (none: no separation).
    pub separates_up_to_nm: Option<f64>,
    /// The next torque of the grid, at and above which the teeth stay together, N·m (none: they separate
    /// at every torque given).
    pub in_contact_from_nm: Option<f64>,
}

/// Mesh forces against time at one operating point.
#[derive(Debug, Serialize, JsonSchema)]
pub struct History {
    /// Carrier speed, rpm.
    pub carrier_rpm: f64,
    /// Sun input torque, N·m.
    pub torque_nm: f64,
    /// Time from the start of the shown cycles, s.
    pub time_s: Vec<f64>,
    /// Each mesh's force.
    pub meshes: Vec<MeshHistory>,
}

/// One mesh's force against time.
#[derive(Debug, Serialize, JsonSchema)]
pub struct MeshHistory {
    /// Which mesh.
    pub mesh: MeshKind,
    /// Its planet (1-based).
    pub planet: usize,
    /// Its static force, N.
    pub static_force_n: f64,
    /// Its force at each time, N.
    pub force_n: Vec<f64>,
}

/// One operating point.
#[derive(Debug, Serialize, JsonSchema)]
pub struct PointResult {
    /// Carrier speed, rpm.
    pub carrier_rpm: f64,
    /// Sun input torque, N·m.
    pub torque_nm: f64,
    /// Mesh frequency, Hz.
    pub mesh_frequency_hz: f64,
    /// The number of mesh cycles after which every mesh force repeats over the record (to 1 % of the
    /// largest peak), up to 8; none: the response has not settled or is not periodic (separating teeth can
    /// make it chaotic), so its peaks depend on the record.
    pub period_cycles: Option<u32>,
    /// Sun–planet meshes.
    pub sun_planet: MeshResult,
    /// Ring–planet meshes.
    pub ring_planet: MeshResult,
}

/// One mesh kind's results (over its planets).
#[derive(Debug, Serialize, JsonSchema)]
pub struct MeshResult {
    /// Static mesh force of each planet, N.
    pub static_force_n: Vec<f64>,
    /// Peak dynamic mesh force of each planet, N.
    pub peak_force_n: Vec<f64>,
    /// Dynamic factor: the largest peak over the static force.
    pub dynamic_factor: f64,
    /// Load-sharing factor: the largest planet peak over the mean of the planets' peaks.
    pub load_sharing_factor: f64,
    /// The largest fraction of the recorded time any of these meshes spends with its teeth apart.
    pub separation_fraction: f64,
    /// Whether some mesh touched on its back flank.
    pub back_contact: bool,
}

struct MeshState {
    kind: MeshKind,
    /// (sin, cos) of 2π·phase: the error sin(2π(t/T + phase)) from one sine and cosine of 2πt/T.
    rot: (f64, f64),
    b: Vec<(usize, f64)>,
    sign: f64,
    k_mean: f64,
    phase: f64,
}

impl Spec {
    #[allow(clippy::too_many_lines)] // 274 lines: to be split (issue #34, item 7)
    fn solve(&self, ctx: &RunCtx) -> Result<Results> {
        let g = ctx.gear()?;
        let m = model::build(g);
        let n = m.n();
        let t = g.teeth.ok_or_else(|| Error::Internal("no teeth".into()))?;
        let module = g.module_mm.ok_or_else(|| Error::Internal("no module".into()))? * 1e-3;
        let sp = kinematics::speeds(t, Member::Ring, Member::Sun, 1.0).ok_or_else(|| Error::Internal("inconsistent members".into()))?;
        let sense = MeshSense::from_speeds(sp.carrier, sp.sun, sp.ring);
        let cr = contact(g);
        let var = Variation::new(&m, g, self.wave().shape(cr, self.variation()), Some(sense), self.sun_ring_phase.as_ref().map_or(0.0, |p| p.value));
        // Forces per N·m of sun torque: T/r_b,sun on u_s, the carrier's −T·(1 + Z_r/Z_s) over r_c on u_c.
        let r_bs = module * t.sun as f64 / 2.0 * g.alpha_sun_deg.to_radians().cos();
        let r_c = module * (t.sun + t.planet) as f64 / 2.0;
        let mut f_unit = vec![0.0; n];
        let (us, uc) = (m.index(BodyId::Sun, Dir::U), m.index(BodyId::Carrier, Dir::U));
        let (Some(us), Some(uc)) = (us, uc) else { return Err(Error::Unsupported("the model has no sun or carrier rotation".into())) };
        f_unit[us] = 1.0 / r_bs;
        f_unit[uc] = -(1.0 + t.ring as f64 / t.sun as f64) / r_c;
        // Static deflection of the mean system by modal superposition over the elastic modes; the torques
        // must leave every rigid-body mode unforced.
        let sm = crate::numerics::sym_definite(&m.k, &m.m)?;
        let w2max = sm.omega2.iter().copied().fold(0.0, f64::max).max(1.0);
        let fmax = f_unit.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let mut q_unit = vec![0.0; n];
        for j in 0..n {
            let phi: Vec<f64> = (0..n).map(|i| sm.shapes[(i, j)]).collect();
            let gen: f64 = phi.iter().zip(&f_unit).map(|(a, b)| a * b).sum();
            if sm.omega2[j] <= 1e-10 * w2max {
                let size = phi.iter().map(|v| v.abs()).fold(0.0, f64::max);
                if gen.abs() > 1e-9 * fmax * size {
                    return Err(Error::Unsupported("the input and output torques drive a rigid-body mode (a member without support that the train does not hold)".into()));
                }
                continue;
            }
            for i in 0..n {
                q_unit[i] += phi[i] * gen / sm.omega2[j];
            }
        }
        let meshes: Vec<MeshState> = var
            .meshes
            .iter()
            .map(|ms| {
                let d: f64 = ms.b.iter().map(|&(i, c)| c * q_unit[i]).sum();
                MeshState { kind: ms.kind, rot: (std::f64::consts::TAU * ms.phase).sin_cos(), b: ms.b.clone(), sign: if d >= 0.0 { 1.0 } else { -1.0 }, k_mean: ms.k_mean, phase: ms.phase }
            })
            .collect();
        let static_unit: Vec<f64> = meshes.iter().map(|ms| ms.k_mean * ms.sign * ms.b.iter().map(|&(i, c)| c * q_unit[i]).sum::<f64>()).collect();
        let mean_of = |kind: MeshKind| {
            let v: Vec<f64> = meshes.iter().zip(&static_unit).filter(|(ms, _)| ms.kind == kind).map(|(_, f)| *f).collect();
            v.iter().sum::<f64>() / v.len().max(1) as f64
        };
        // K̄ without the meshes: the mesh forces are added by the contact law.
        let mut k_rest = m.k.clone();
        for ms in &meshes {
            for &(i, bi) in &ms.b {
                for &(j, bj) in &ms.b {
                    k_rest[(i, j)] -= ms.k_mean * bi * bj;
                }
            }
        }
        let separation = self.separation.unwrap_or(true);
        let te = self.transmission_error_m.as_ref().map_or(0.0, |e| e.value);
        let backlash = self.backlash_m.as_ref().map(|b| b.value);
        let (cycles, record) = self.cycles();
        let breaks = var.breakpoints();
        let has_kh = m.has_hysteresis();
        let minv: Vec<f64> = (0..n).map(|i| 1.0 / m.m[(i, i)]).collect();
        let sys = m.system(model::Frame::Fixed, 0.0, false);
        let grid: Vec<(f64, f64)> = self
            .carrier_rpm
            .value
            .values()
            .into_iter()
            .flat_map(|rpm| self.torque_nm.value.values().into_iter().map(move |tq| (rpm, tq)))
            .collect();
        let points = grid
            .par_iter()
            .map(|&(rpm, torque)| {
                let fm = crate::model::kinematics::mesh_frequency_hz(t.ring, rpm);
                let period = 1.0 / fm;
                let c = if has_kh { &m.c + &m.kh * Scale(1.0 / (std::f64::consts::TAU * fm)) } else { m.c.clone() };
                let force: Vec<f64> = f_unit.iter().map(|v| v * torque).collect();
                // Row-major [K_rest C], n × 2n, for the right-hand side.
                let mut kc = vec![0.0; 2 * n * n];
                for i in 0..n {
                    for j in 0..n {
                        kc[i * 2 * n + j] = k_rest[(i, j)];
                        kc[i * 2 * n + n + j] = c[(i, j)];
                    }
                }
                // The contact law and its force on the coordinates.
                let law = |d: f64| -> f64 {
                    if !separation || d > 0.0 {
                        d
                    } else {
                        match backlash {
                            Some(bl) if d < -bl => d + bl,
                            _ => 0.0,
                        }
                    }
                };
                // A mesh's loaded-flank deflection with the transmission error te·sin(2π(t/T + γ)) added, from
                // (sin, cos) of 2πt/T: one sine per evaluation serves every mesh.
                let deflection = |ms: &MeshState, q: &[f64], (sn, cs): (f64, f64)| {
                    ms.sign * ms.b.iter().map(|&(i, cf)| cf * q[i]).sum::<f64>() + te * (sn * ms.rot.1 + cs * ms.rot.0)
                };
                let cycle = |time: f64| (std::f64::consts::TAU * time / period).sin_cos();
                let factors = |x: f64| -> Vec<f64> { meshes.iter().map(|ms| var.factor(ms.kind, x + ms.phase)).collect() };
                // Start on the steady state of the mean, linear system: the static deflection plus the
                // exact response to the transmission error, X = H(iω)·F with F = −Σ s_m·k̄_m·e·e^{i2πγ_m}·b_m
                // (the Im convention), so lightly damped modes carry no start-up transient.
                let mut y: Vec<f64> = q_unit.iter().map(|v| v * torque).chain(std::iter::repeat_n(0.0, n)).collect();
                if te != 0.0 {
                    let w = std::f64::consts::TAU * fm;
                    let mut f = vec![C64::new(0.0, 0.0); n];
                    for ms in &meshes {
                        let e = C64::from_polar(te, std::f64::consts::TAU * ms.phase);
                        for &(i, cf) in &ms.b {
                            f[i] -= e * (ms.sign * ms.k_mean * cf);
                        }
                    }
                    let x = crate::numerics::solve_harmonic(&sys, C64::new(0.0, w), &f);
                    if x.iter().all(|c| c.re.is_finite() && c.im.is_finite()) {
                        for i in 0..n {
                            y[i] += x[i].im;
                            y[n + i] = w * x[i].re;
                        }
                    }
                }
                let scale = q_unit.iter().map(|v| (v * torque).abs()).fold(0.0, f64::max).max(1e-30);
                let tol = Tolerances { rtol: 1e-8, atol: 1e-8 * scale, max_steps: 50_000_000 };
                let mut apart = vec![0usize; meshes.len()];
                let mut back = false;
                // Every mesh's force at the output samples of the recorded cycles.
                let mut recorded: Vec<Vec<f64>> = vec![Vec::with_capacity(record as usize * SAMPLES_PER_CYCLE); meshes.len()];
                for cyc in 0..cycles {
                    let recording = cyc >= cycles - record;
                    for w in breaks.windows(2) {
                        if w[1] <= w[0] {
                            continue;
                        }
                        let (t0, t1) = ((cyc as f64 + w[0]) * period, (cyc as f64 + w[1]) * period);
                        let kf = factors(0.5 * (w[0] + w[1]));
                        let mut rhs = |time: f64, y: &[f64], dy: &mut [f64]| {
                            let q = &y[..n];
                            // The linear part, one contiguous dot product per row: [K_rest C]·[q; v].
                            for i in 0..n {
                                let row = &kc[i * 2 * n..(i + 1) * 2 * n];
                                dy[n + i] = force[i] - row.iter().zip(y).map(|(a, b)| a * b).sum::<f64>();
                            }
                            let at = cycle(time);
                            for (mi, ms) in meshes.iter().enumerate() {
                                let f = kf[mi] * ms.k_mean * law(deflection(ms, q, at));
                                for &(i, cf) in &ms.b {
                                    dy[n + i] -= ms.sign * f * cf;
                                }
                            }
                            dy[..n].copy_from_slice(&y[n..]);
                            for i in 0..n {
                                dy[n + i] *= minv[i];
                            }
                        };
                        let times: Vec<f64> = if recording {
                            let k0 = (w[0] * SAMPLES_PER_CYCLE as f64).ceil() as usize;
                            let k1 = (w[1] * SAMPLES_PER_CYCLE as f64).ceil() as usize;
                            (k0..k1).map(|k| (cyc as f64 + k as f64 / SAMPLES_PER_CYCLE as f64) * period).filter(|&s| s >= t0 && s < t1).chain(std::iter::once(t1)).collect()
                        } else {
                            vec![t1]
                        };
                        let ys = integrate(&mut rhs, t0, &y, &times, tol)?;
                        if recording {
                            for (yk, &tk) in ys[..ys.len() - 1].iter().zip(&times) {
                                let at = cycle(tk);
                                for (mi, ms) in meshes.iter().enumerate() {
                                    let dm = deflection(ms, &yk[..n], at);
                                    recorded[mi].push(kf[mi] * ms.k_mean * law(dm));
                                    if separation && dm <= 0.0 {
                                        apart[mi] += 1;
                                        back |= backlash.is_some_and(|bl| dm < -bl);
                                    }
                                }
                            }
                        }
                        y = ys.last().cloned().unwrap_or_default();
                        if y.iter().any(|v| !v.is_finite()) {
                            return Err(Error::Diverged(format!("the response diverged at {rpm} rpm, {torque} N·m")));
                        }
                    }
                }
                let samples = recorded.first().map_or(0, Vec::len);
                let peaks: Vec<f64> = recorded.iter().map(|r| r.iter().copied().fold(0.0, f64::max)).collect();
                // The period of the recorded forces: the fewest cycles after which every sample repeats.
                let scale = peaks.iter().copied().fold(0.0, f64::max).max(1e-300);
                let period_cycles = (1..=MAX_PERIOD.min(record as usize - 1))
                    .find(|&p| {
                        let lag = p * SAMPLES_PER_CYCLE;
                        recorded.iter().all(|r| (lag..r.len()).all(|k| (r[k] - r[k - lag]).abs() <= PERIOD_TOL * scale))
                    })
                    .map(|p| p as u32);
                let per_kind = |kind: MeshKind| {
                    let idx: Vec<usize> = (0..meshes.len()).filter(|&i| meshes[i].kind == kind).collect();
                    let stat: Vec<f64> = idx.iter().map(|&i| static_unit[i] * torque).collect();
                    let pk: Vec<f64> = idx.iter().map(|&i| peaks[i]).collect();
                    let top = pk.iter().copied().fold(0.0, f64::max);
                    let mean_pk = pk.iter().sum::<f64>() / pk.len().max(1) as f64;
                    let st_mean = mean_of(kind) * torque;
                    MeshResult {
                        dynamic_factor: if st_mean != 0.0 { top / st_mean.abs() } else { 0.0 },
                        load_sharing_factor: if mean_pk > 0.0 { top / mean_pk } else { 1.0 },
                        separation_fraction: idx.iter().map(|&i| apart[i] as f64 / samples.max(1) as f64).fold(0.0, f64::max),
                        back_contact: back && idx.iter().any(|&i| apart[i] > 0),
                        static_force_n: stat,
                        peak_force_n: pk,
                    }
                };
                // The last cycles of the record, timed from their start.
                let shown = samples.min(SHOWN_CYCLES as usize * SAMPLES_PER_CYCLE);
                let history = History {
                    carrier_rpm: rpm,
                    torque_nm: torque,
                    time_s: (0..shown).map(|k| k as f64 / SAMPLES_PER_CYCLE as f64 * period).collect(),
                    meshes: meshes
                        .iter()
                        .zip(&recorded)
                        .enumerate()
                        .map(|(mi, (ms, r))| MeshHistory { mesh: ms.kind, planet: var.meshes[mi].planet, static_force_n: static_unit[mi] * torque, force_n: r[samples - shown..].to_vec() })
                        .collect(),
                };
                Ok((
                    PointResult {
                        carrier_rpm: rpm,
                        torque_nm: torque,
                        mesh_frequency_hz: fm,
                        period_cycles,
                        sun_planet: per_kind(MeshKind::SunPlanet),
                        ring_planet: per_kind(MeshKind::RingPlanet),
                    },
                    history,
                ))
            })
            .collect::<Result<Vec<_>>>()?;
        let (points, histories): (Vec<PointResult>, Vec<History>) = points.into_iter().unzip();
        let sep_of = |p: &PointResult| p.sun_planet.separation_fraction.max(p.ring_planet.separation_fraction);
        let df_of = |p: &PointResult| p.sun_planet.dynamic_factor.max(p.ring_planet.dynamic_factor);
        // The point shown: where the teeth only just separate (the separating point of the largest torque,
        // then the least separation), else the largest dynamic factor (the first of equals).
        let separating: Vec<usize> = (0..points.len()).filter(|&i| sep_of(&points[i]) > 0.0).collect();
        let shown = if separating.is_empty() {
            (0..points.len()).reduce(|a, b| if df_of(&points[b]) > df_of(&points[a]) { b } else { a }).unwrap_or(0)
        } else {
            separating
                .into_iter()
                .reduce(|a, b| {
                    let key = |i: usize| (points[i].torque_nm.abs(), -sep_of(&points[i]));
                    if key(b) > key(a) {
                        b
                    } else {
                        a
                    }
                })
                .unwrap_or(0)
        };
        let history = histories.into_iter().nth(shown).ok_or_else(|| Error::Internal("no operating point".into()))?;
        let mut separation_onset = Vec::new();
        for rpm in self.carrier_rpm.value.values() {
            let mut at: Vec<&PointResult> = points.iter().filter(|p| p.carrier_rpm == rpm).collect();
            if at.len() < 2 {
                continue;
            }
            at.sort_by(|a, b| a.torque_nm.abs().total_cmp(&b.torque_nm.abs()));
            let last = at.iter().rposition(|p| sep_of(p) > 0.0);
            separation_onset.push(Onset {
                carrier_rpm: rpm,
                separates_up_to_nm: last.map(|i| at[i].torque_nm),
                in_contact_from_nm: match last {
                    None => Some(at[0].torque_nm),
                    Some(i) => at.get(i + 1).map(|p| p.torque_nm),
                },
            });
        }
        Ok(Results {
            waveform: self.wave().form(),
            variation: self.variation(),
            separation,
            backlash_m: backlash,
            transmission_error_m: te,
            sun_ring_phase: self.sun_ring_phase.as_ref().map_or(0.0, |p| p.value),
            static_force_per_nm: [mean_of(MeshKind::SunPlanet).abs(), mean_of(MeshKind::RingPlanet).abs()],
            points,
            separation_onset,
            history,
        })
    }
}

/// The text, the table of every point and the figures against the grid that varies.
#[allow(clippy::too_many_lines)] // 165 lines: to be split (issue #34, item 7)
pub fn present(r: &Results) -> Vec<Block> {
    let by_torque = {
        let first = r.points.first().map_or(0.0, |p| p.carrier_rpm);
        r.points.iter().all(|p| p.carrier_rpm == first) && r.points.len() > 1
    };
    let (x_label, x_of): (&str, fn(&PointResult) -> f64) =
        if by_torque { ("Sun input torque (N·m)", |p| p.torque_nm) } else { ("Carrier speed (rpm)", |p| p.carrier_rpm) };
    let text = format!(
        "Dynamic mesh forces under a mean input torque on the sun (ring fixed, carrier output), with {} mesh stiffness ({:.0} % peak to peak) and a transmission error of {} µm at the mesh frequency, both phased from planet to planet by the tooth counts, integrated by Dormand–Prince from the steady state of the mean linear system. The stiffness variation alone scales with the load; the transmission error does not, so at light load it can open the teeth. {} The static mesh force is {:.4} N (sun–planet) and {:.4} N (ring–planet) per N·m of input torque. Dynamic factor: the largest peak mesh force over the static force; load-sharing factor: the largest planet's peak over the planets' mean peak; separation: the fraction of the recorded time the teeth are apart.",
        match r.waveform {
            Waveform::Rectangular => "rectangular-wave",
            Waveform::Sine => "sinusoidal",
            Waveform::Fourier => "Fourier-series",
        },
        100.0 * r.variation,
        crate::num::short(r.transmission_error_m * 1e6),
        if r.separation {
            match r.backlash_m {
                Some(b) => format!("The teeth may separate, and touch on the back flank beyond a backlash of {} µm.", crate::num::short(b * 1e6)),
                None => "The teeth may separate (no force while apart; no back-flank contact).".to_string(),
            }
        } else {
            "The contact is kept linear (no separation).".to_string()
        },
        r.static_force_per_nm[0],
        r.static_force_per_nm[1],
    );
    let mut text = text;
    let aperiodic: Vec<&PointResult> = r.points.iter().filter(|p| p.period_cycles.is_none()).collect();
    if !aperiodic.is_empty() {
        text.push_str(&format!(
            " At {} of the {} operating points the mesh forces do not repeat within {MAX_PERIOD} mesh cycles over the record, to 1 % of their peak ({}): where the teeth separate the response can be chaotic, so there the peaks, dynamic factors and separation times are those of this record and change with its length or with rounding (a longer `record_cycles` gives a better estimate of the largest peak).",
            aperiodic.len(),
            r.points.len(),
            aperiodic.iter().take(6).map(|p| format!("{} rpm, {} N·m", crate::num::short(p.carrier_rpm), crate::num::short(p.torque_nm))).collect::<Vec<_>>().join("; ")
                + if aperiodic.len() > 6 { "; …" } else { "" }
        ));
    }
    for o in &r.separation_onset {
        let rpm = crate::num::short(o.carrier_rpm);
        text.push_str(&match (o.separates_up_to_nm, o.in_contact_from_nm) {
            (None, _) => format!(" At {rpm} rpm the teeth stay in contact at every torque given."),
            (Some(t), None) => format!(" At {rpm} rpm the teeth separate at every torque given, up to {} N·m.", crate::num::short(t)),
            (Some(t), Some(c)) => format!(" At {rpm} rpm the teeth separate at {} N·m and below and stay in contact from {} N·m: separation starts between the two.", crate::num::short(t), crate::num::short(c)),
        });
    }
    let rows: Vec<Vec<Cell>> = r
        .points
        .iter()
        .map(|p| {
            vec![
                Cell::short(p.carrier_rpm),
                Cell::short(p.torque_nm),
                Cell::fixed(p.mesh_frequency_hz, 1),
                Cell::fixed(p.sun_planet.dynamic_factor, 3),
                Cell::fixed(p.ring_planet.dynamic_factor, 3),
                Cell::fixed(p.sun_planet.load_sharing_factor, 3),
                Cell::fixed(p.ring_planet.load_sharing_factor, 3),
                Cell::fixed(100.0 * p.sun_planet.separation_fraction, 1),
                Cell::fixed(100.0 * p.ring_planet.separation_fraction, 1),
                match p.period_cycles {
                    Some(k) => Cell::int(k as usize),
                    None => Cell::missing("not periodic"),
                },
            ]
        })
        .collect();
    let tidy = Tidy {
        columns: ["carrier_rpm", "torque_nm", "mesh_frequency_hz", "mesh", "planet", "static_force_n", "peak_force_n"].map(String::from).to_vec(),
        rows: r
            .points
            .iter()
            .flat_map(|p| {
                [("sun_planet", &p.sun_planet), ("ring_planet", &p.ring_planet)].into_iter().flat_map(move |(name, mr)| {
                    mr.static_force_n.iter().zip(&mr.peak_force_n).enumerate().map(move |(i, (s, k))| {
                        vec![Datum::Num(p.carrier_rpm), Datum::Num(p.torque_nm), Datum::Num(p.mesh_frequency_hz), Datum::Text(name.into()), Datum::Num((i + 1) as f64), Datum::Num(*s), Datum::Num(*k)]
                    })
                })
            })
            .collect(),
    };
    let table = Table::new(
        "Dynamic factor DF (peak over static mesh force), load-sharing factor LSF (largest planet peak over the planets' mean peak) and the time the teeth spend apart, of the sun–planet and ring–planet meshes at every operating point, and the period of the response in mesh cycles",
        vec![
            Column::keyed("Carrier (rpm)", "carrier_rpm"),
            Column::keyed("Torque (N·m)", "torque_nm"),
            Column::keyed("f_mesh (Hz)", "mesh_frequency_hz"),
            Column::keyed("DF sun (–)", "dynamic_factor_sun"),
            Column::keyed("DF ring (–)", "dynamic_factor_ring"),
            Column::keyed("LSF sun (–)", "load_sharing_sun"),
            Column::keyed("LSF ring (–)", "load_sharing_ring"),
            Column::keyed("Apart sun (%)", "separation_sun_percent"),
            Column::keyed("Apart ring (%)", "separation_ring_percent"),
            Column::keyed("Period (cycles)", "period_cycles"),
        ],
        rows,
    )
    .with_tidy(tidy);
    let line = |name: &str, colour: usize, f: &dyn Fn(&PointResult) -> f64| Series {
        name: name.into(),
        colour,
        points: r.points.iter().map(|p| (x_of(p), f(p))).collect(),
        style: Style::LinePoints,
    };
    let mut df = XyPlot::new(
        "Dynamic factor",
        x_label,
        "Peak over static mesh force (–)",
        vec![line("sun–planet", 0, &|p| p.sun_planet.dynamic_factor), line("ring–planet", 1, &|p| p.ring_planet.dynamic_factor)],
    );
    df.x_log = by_torque && r.points.iter().all(|p| p.torque_nm > 0.0);
    // Where the light-load points (teeth apart, impacts) reach tens while loaded meshes stay near 1, a log
    // axis shows both; the static force (DF = 1) is the reference line.
    let dfs = r.points.iter().flat_map(|p| [p.sun_planet.dynamic_factor, p.ring_planet.dynamic_factor]).filter(|v| v.is_finite());
    let (lo, hi) = dfs.fold((f64::INFINITY, 0.0f64), |a, v| (a.0.min(v), a.1.max(v)));
    df.y_log = lo > 0.0 && hi >= 8.0 * lo;
    // The range holds the reference line DF = 1.
    let base = lo.min(1.0);
    if hi > 0.0 && base.is_finite() {
        let span = (hi - base).max(0.1);
        df.y_range = Some(if df.y_log { (base / 1.15, hi * 1.15) } else { ((base - 0.05 * span).max(0.0), hi + 0.05 * span) });
    }
    let xs = r.points.iter().map(x_of).filter(|x| x.is_finite());
    let (x0, x1) = xs.fold((f64::INFINITY, f64::NEG_INFINITY), |a, x| (a.0.min(x), a.1.max(x)));
    if x1 > x0 {
        df.lines.push(crate::plot::RefLine { name: "static (DF = 1)".into(), from: (x0, 1.0), to: (x1, 1.0), colour: 7, dash: 1 });
    }
    let mut sep = XyPlot::new(
        "Tooth separation",
        x_label,
        "Time with the teeth apart (%)",
        vec![line("sun–planet", 0, &|p| 100.0 * p.sun_planet.separation_fraction), line("ring–planet", 1, &|p| 100.0 * p.ring_planet.separation_fraction)],
    );
    sep.x_log = df.x_log;
    sep.y_range = Some((0.0, 100.0));
    let h = &r.history;
    let period_ms = h.time_s.get(1).map_or(1.0, |dt| dt * 1e3 * SAMPLES_PER_CYCLE as f64);
    let mut hist_series: Vec<Series> = Vec::new();
    for (mi, mh) in h.meshes.iter().enumerate() {
        let sun = mh.mesh == MeshKind::SunPlanet;
        hist_series.push(Series {
            name: format!("{} {}", if sun { "sun–planet" } else { "ring–planet" }, mh.planet),
            colour: mi,
            points: h.time_s.iter().zip(&mh.force_n).map(|(t, f)| (t * 1e3, *f)).collect(),
            style: Style::Line,
        });
    }
    let statics: Vec<f64> = h.meshes.iter().map(|mh| mh.static_force_n).collect();
    let mut hist = XyPlot::new(
        format!("Mesh forces at {} rpm, {} N·m", crate::num::short(h.carrier_rpm), crate::num::short(h.torque_nm)),
        "Time (ms)",
        "Mesh force (N)",
        hist_series,
    );
    // The static forces as dashed lines, one per distinct value.
    let mut levels: Vec<(String, f64)> = Vec::new();
    for mh in &h.meshes {
        if !levels.iter().any(|(_, f)| (f - mh.static_force_n).abs() <= 1e-6 * f.abs()) {
            levels.push((String::new(), mh.static_force_n));
        }
    }
    let t_end = h.time_s.last().map_or(1.0, |t| t * 1e3);
    for (k, (_, f)) in levels.iter().enumerate() {
        let name = if levels.len() == 1 { "static force".to_string() } else { format!("static force {}", crate::num::sig(*f, 4)) };
        hist.lines.push(crate::plot::RefLine { name, from: (0.0, *f), to: (t_end, *f), colour: 7, dash: k + 1 });
    }
    let top = h.meshes.iter().flat_map(|mh| mh.force_n.iter().copied()).chain(statics.iter().copied()).fold(0.0, f64::max);
    hist.y_range = Some((0.0, top * 1.08 + 1e-12));
    vec![
        Block::Text(text),
        Block::Table(table),
        Block::Figures {
            caption: format!(
                "Mesh forces over the last {} mesh cycles ({} ms each) at the operating point with {}; dashed: the static forces ({} N). A force of zero: the teeth are apart",
                (h.time_s.len() / SAMPLES_PER_CYCLE).max(1),
                crate::num::sig(period_ms, 3),
                if r.points.iter().any(|p| p.sun_planet.separation_fraction.max(p.ring_planet.separation_fraction) > 0.0) { "the largest torque at which the teeth separate" } else { "the largest dynamic factor" },
                levels.iter().map(|(_, f)| crate::num::sig(*f, 4)).collect::<Vec<_>>().join(", "),
            ),
            plots: vec![Plot::Xy(hist)],
        },
        Block::Figures { caption: format!("Dynamic factor of the sun–planet and ring–planet meshes{} and the time their teeth spend apart, against {}", if df.y_log { " (logarithmic: the light-load points with the teeth apart are tens of times the loaded ones)" } else { "" }, if by_torque { "the input torque" } else { "carrier speed" }), plots: vec![Plot::Xy(df), Plot::Xy(sep)] },
    ]
}
