//! `kind: forced_response` — response to transmission error at the mesh frequency (thesis 5.3, eqs. 5.1–5.6):
//! the exact steady state in the frequency domain (receptance times force) for the mesh harmonic and any
//! higher harmonics, and the time-domain response from rest by Dormand–Prince (eq. 5.1, as the thesis's
//! ode45), its acceleration histories and Welch PSDs (figures 5-15, 5-16). The simulated accelerations can
//! be written as a recording (CSV) that signal analyses read.

use crate::input::values::InputSpec;
use crate::model::kinematics::{self, Member, Speeds};
use crate::analysis::common::check_isotropic;
use crate::input::values::FrameSpec;
use crate::analysis::{Kind, Block, Cell, Column, RunCtx, Table};
use crate::model::modes::{ModeType, Stability};
use crate::error::{Error, Result};
use crate::model::excitation::{mesh_phase, te_force, ForceConvention, MeshKind, MeshSense, Phasing};
use crate::model::{self, Frame};
use crate::num;
use crate::numerics::ode::{integrate_with, Tolerances};
use crate::numerics::spectral::Welch;
use crate::numerics::C64;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::input::values::CoordSpec;
use crate::input::budget::{self, Cost};
use crate::input::{CheckCtx, S};
use crate::numerics::{Lu, Mat, Scale};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use crate::analysis::response::common::SteadyMeshForce;
use crate::analysis::response::common::steady_mesh_forces;
use crate::numerics::spectral::fit_sines;

/// `transmission_error:` — e(t) = E·sin(h·ω_m·t) on chosen meshes and planets.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TeSpec {
    /// Amplitude E, m (section 5.3: 1.05×10⁻³ mm = 1.05e-6 m).
    pub amplitude_m: S<f64>,
    /// Meshes carrying the error (default both).
    #[serde(default)]
    pub meshes: Option<Vec<MeshKind>>,
    /// Planets (1-based; default all).
    #[serde(default)]
    pub planets: Option<S<Vec<usize>>>,
    /// `in_phase` (default, the thesis) or `mesh` (each planet delayed by its mesh phase; needs teeth).
    #[serde(default)]
    pub phasing: Option<Phasing>,
    /// `consistent` (default) or `printed` (the thesis's eqs. 5.3–5.5).
    #[serde(default)]
    pub force: Option<ForceConvention>,
}

/// `time_domain:` options.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TimeSpec {
    /// Simulated time from rest, s.
    pub duration_s: S<f64>,
    /// Output sample rate, Hz.
    pub sample_rate_hz: S<f64>,
    /// Welch resolution of the PSDs, Hz (default 2).
    #[serde(default)]
    pub psd_resolution_hz: Option<S<f64>>,
    /// The steady amplitude is fitted over this final fraction of the record (default 0.25).
    #[serde(default)]
    pub fit_fraction: Option<S<f64>>,
    /// Write the accelerations as `recordings/<id>.csv` beside the report.
    #[serde(default)]
    pub write_recording: Option<bool>,
}

/// `forced_response` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// `rotating` (as section 5.3) or `fixed` (no speed terms in the equations; the speed sets only the
    /// mesh frequency); default: rotating when the carrier turns, fixed otherwise.
    #[serde(default)]
    pub frame: Option<S<FrameSpec>>,
    /// Carrier speed, rpm, counter-clockwise positive (ring or sun fixed); or give `input`.
    #[serde(default)]
    pub speed_rpm: Option<S<f64>>,
    /// The fixed member: `ring` (default, a planetary train), `sun` (solar) or `carrier` (star).
    #[serde(default)]
    pub fixed: Option<S<Member>>,
    /// The driven member and its speed (rpm, counter-clockwise positive), instead of `speed_rpm`; needed
    /// for a star train, whose carrier does not turn.
    #[serde(default)]
    pub input: Option<InputSpec>,
    /// The error.
    pub transmission_error: TeSpec,
    /// Mesh harmonics h with their relative amplitudes (default `[1]`, amplitude 1).
    #[serde(default)]
    pub harmonics: Option<S<Vec<u32>>>,
    /// Relative amplitudes of the harmonics (default all 1).
    #[serde(default)]
    pub harmonic_amplitudes: Option<S<Vec<f64>>>,
    /// Coordinates whose response is reported.
    pub responses: Vec<CoordSpec>,
    /// The time-domain simulation (omit for steady state only).
    #[serde(default)]
    pub time_domain: Option<TimeSpec>,
    /// Keep the Coriolis term (default true).
    #[serde(default)]
    pub coriolis: Option<bool>,
}

impl Spec {
    /// Parker's rule per harmonic against the modal forces of `forces` (with mesh phasing on equally
    /// spaced planets that assemble, every planet excited).
    fn phasing_check(
        &self,
        g: &crate::model::GearParams,
        forces: &[Vec<C64>],
        harmonics: &[(u32, f64)],
        planets: &[usize],
        phasing: Phasing,
    ) -> Result<Option<Vec<PhasingCheck>>> {
        let rules: Option<Vec<kinematics::PhasingRule>> = harmonics.iter().map(|&(h, _)| kinematics::gear_phasing_rule(g, h)).collect();
        let Some(rules) = rules.filter(|_| phasing == Phasing::Mesh && planets.len() == g.planet_count()) else { return Ok(None) };
        let modes = crate::model::modes::undamped_modes(g)?;
        let top_f = modes.iter().map(|md| md.frequency_hz).fold(0.0, f64::max);
        let elastic: Vec<&crate::model::modes::Mode> = modes.iter().filter(|md| md.frequency_hz > 1e-6 * top_f.max(1.0)).collect();
        Ok(Some(
            rules
                .into_iter()
                .zip(forces)
                .map(|(rule, f)| {
                    let modal = |md: &crate::model::modes::Mode| {
                        let dot: C64 = md.shape.iter().zip(f).map(|(a, b)| a.conj() * b).sum();
                        dot.norm() / md.shape.iter().map(|a| a.norm_sqr()).sum::<f64>().sqrt().max(f64::MIN_POSITIVE)
                    };
                    let top = elastic.iter().map(|md| modal(md)).fold(0.0, f64::max).max(f64::MIN_POSITIVE);
                    let family = |k: ModeType| {
                        let v: Vec<f64> = elastic.iter().filter(|md| md.kind == k).map(|md| modal(md) / top).collect();
                        (!v.is_empty()).then(|| v.into_iter().fold(0.0, f64::max))
                    };
                    PhasingCheck {
                        rule,
                        relative_modal_force: [family(ModeType::Rotational), family(ModeType::Translational), family(ModeType::Planet)],
                    }
                })
                .collect(),
        ))
    }

    /// The driven member, its speed, and where to point an error about it.
    fn drive(&self) -> Option<(Member, &S<f64>)> {
        match (&self.speed_rpm, &self.input) {
            (Some(s), None) => Some((Member::Carrier, s)),
            (None, Some(i)) => Some((i.member.value, &i.rpm)),
            _ => None,
        }
    }

    fn fixed(&self) -> Member {
        self.fixed.as_ref().map_or(Member::Ring, |f| f.value)
    }

    /// The speeds of every member (rpm) at this operating point.
    fn speeds(&self, g: &crate::model::GearParams) -> Result<Speeds> {
        let t = g.teeth.ok_or_else(|| Error::Internal("no teeth".into()))?;
        let (member, rpm) = self.drive().ok_or_else(|| Error::Internal("no speed".into()))?;
        kinematics::speeds(t, self.fixed(), member, rpm.value).ok_or_else(|| Error::Internal("inconsistent members".into()))
    }

    fn frame(&self, g: &crate::model::GearParams) -> Frame {
        let carrier = self.speeds(g).map_or(0.0, |s| s.carrier);
        crate::input::values::frame_or_default(self.frame.as_ref(), &[carrier])
    }
    fn harmonics(&self) -> Vec<(u32, f64)> {
        let h = self.harmonics.as_ref().map(|h| h.value.clone()).unwrap_or_else(|| vec![1]);
        let a = self.harmonic_amplitudes.as_ref().map(|a| a.value.clone()).unwrap_or_default();
        h.iter().enumerate().map(|(i, &h)| (h, a.get(i).copied().unwrap_or(1.0))).collect()
    }
}

fn lead_word(sign: f64) -> &'static str {
    if sign >= 0.0 {
        "lead"
    } else {
        "lag"
    }
}

fn positive(ctx: &CheckCtx, v: &S<f64>, field: &str, what: &str) -> Result<()> {
    if v.value.is_finite() && v.value > 0.0 {
        Ok(())
    } else {
        Err(ctx.error(v, field, format!("must be a positive {what}, got {}", v.value), None))
    }
}

/// The second-order system the time domain integrates: `sys` with its damping replaced by `c` (the
/// hysteretic part turned into its viscous equivalent).
fn sys_td(sys: &crate::model::SecondOrder, c: &Mat<f64>) -> crate::model::SecondOrder {
    crate::model::SecondOrder { m: sys.m.clone(), c: c.clone(), k: sys.k.clone(), kh: None }
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let Ok(g) = ctx.gear() else { return Cost::default() };
        let m = model::build(g);
        let n = m.n() as f64;
        let Some(td) = &self.time_domain else {
            let (bytes, flops) = budget::solve_cost(self.harmonics().len() as f64, m.n(), n);
            return Cost { bytes, flops, driver: None, detail: "the steady state".into() };
        };
        let (dur, fs) = (td.duration_s.value, td.sample_rate_hz.value);
        let samples = dur * fs;
        // Dormand–Prince keeps every output state; its step is bounded by stability at the highest
        // natural frequency (|h·ω| ≲ 3.3), whatever the output rate.
        let steps = samples.max(dur * budget::omega_max(&m) / 3.0);
        let bytes = samples * (2.0 * n * 8.0 + 24.0 + 8.0 * 6.0 * self.responses.len() as f64);
        let flops = steps * 7.0 * 2.0 * (2.0 * n).powi(2);
        Cost::of(&td.duration_s, "time_domain.duration_s", bytes, flops, format!("{samples:.0} samples and ≈ {steps:.3e} integrator steps of a {n} DOF model"))
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let (member, rpm) = match (&self.speed_rpm, &self.input) {
            (Some(s), Some(_)) => return Err(ctx.error(s, "speed_rpm", "give `speed_rpm` (the carrier's) or `input: {member, rpm}`, not both", None)),
            (None, None) => return Err(ctx.error(ctx.kind, "speed_rpm", "needs the operating speed: `speed_rpm` (the carrier's) or `input: {member, rpm}`", Some("e.g. `speed_rpm: 100`; for a star train `fixed: carrier` with `input: {member: sun, rpm: 1000}`".into()))),
            _ => self.drive().expect("one of them"),
        };
        let fixed = self.fixed();
        let fixed_at = self.fixed.as_ref().map(|f| f.referenced).unwrap_or(rpm.referenced);
        let at_fixed = S { value: (), referenced: fixed_at, defined: fixed_at };
        if fixed == Member::Planet || member == Member::Planet {
            return Err(ctx.error(&at_fixed, "fixed", "the fixed and the driven member must be the carrier, the sun or the ring", None));
        }
        if member == fixed {
            let hint = if fixed == Member::Carrier { "a star train (carrier fixed): give `input: {member: sun, rpm: …}` instead of `speed_rpm`" } else { "drive another member" };
            return Err(ctx.error(rpm, if self.input.is_some() { "input.member" } else { "speed_rpm" }, format!("the {} is fixed and cannot be driven", fixed.name()), Some(hint.into())));
        }
        let field = if self.input.is_some() { "input.rpm" } else { "speed_rpm" };
        if !rpm.value.is_finite() || rpm.value.abs() > 1e6 {
            return Err(ctx.error(rpm, field, format!("must be a finite speed up to 1e6 rpm, got {}", rpm.value), None));
        }
        if ctx.gear()?.teeth.is_none() {
            return Err(ctx.error(rpm, field, "the mesh frequency needs the numbers of teeth", Some("add `teeth: {sun, planet, ring}` to `gear:`".into())));
        }
        if rpm.value == 0.0 {
            return Err(ctx.error(rpm, field, "at 0 rpm there is no mesh excitation", Some("give the operating speed, e.g. 100".into())));
        }
        let carrier_rpm = self.speeds(ctx.gear()?)?.carrier;
        if self.frame(ctx.gear()?) == Frame::Rotating && carrier_rpm != 0.0 {
            check_isotropic(ctx, rpm, field)?;
        }
        positive(ctx, &self.transmission_error.amplitude_m, "transmission_error.amplitude_m", "amplitude in m")?;
        let n = ctx.gear()?.planet_count();
        if let Some(p) = &self.transmission_error.planets {
            if p.value.is_empty() || p.value.iter().any(|&k| k < 1 || k > n) {
                return Err(ctx.error(p, "transmission_error.planets", format!("planets are numbered 1 to {n}"), None));
            }
        }
        if let Some(h) = &self.harmonics {
            if h.value.is_empty() || h.value.iter().any(|&k| k == 0 || k > 50) {
                return Err(ctx.error(h, "harmonics", "harmonics are whole numbers from 1 to 50", None));
            }
            if let Some(a) = &self.harmonic_amplitudes {
                if a.value.len() != h.value.len() || a.value.iter().any(|x| !x.is_finite() || *x < 0.0) {
                    return Err(ctx.error(a, "harmonic_amplitudes", "needs one non-negative amplitude per harmonic", None));
                }
            }
        }
        let m = model::build(ctx.gear()?);
        for (i, r) in self.responses.iter().enumerate() {
            r.resolve(ctx, &m, &format!("responses[{i}]"))?;
        }
        if let Some(td) = &self.time_domain {
            positive(ctx, &td.duration_s, "time_domain.duration_s", "duration in s")?;
            positive(ctx, &td.sample_rate_hz, "time_domain.sample_rate_hz", "sample rate in Hz")?;
            let samples = td.duration_s.value * td.sample_rate_hz.value;
            if samples > 2.0e6 {
                return Err(ctx.error(&td.duration_s, "time_domain.duration_s", format!("{samples:.0} samples is more than the 2,000,000 allowed"), Some("shorten the duration or lower the sample rate".into())));
            }
            let hmax = self.harmonics().iter().map(|h| h.0).max().unwrap_or(1) as f64;
            let t = ctx.gear()?.teeth.expect("checked");
            let fm = kinematics::mesh_hz(t, &self.speeds(ctx.gear()?)?);
            if td.sample_rate_hz.value <= 2.0 * hmax * fm {
                return Err(ctx.error(&td.sample_rate_hz, "time_domain.sample_rate_hz", format!("must exceed twice the highest excited frequency ({} Hz)", num::fixed(hmax * fm, 1)), None));
            }
            if let Some(r) = &td.psd_resolution_hz {
                positive(ctx, r, "time_domain.psd_resolution_hz", "resolution in Hz")?;
                if r.value * td.duration_s.value < 2.0 {
                    return Err(ctx.error(r, "time_domain.psd_resolution_hz", "the record is shorter than two Welch segments at this resolution", Some(format!("use at least {} Hz", num::sig(2.0 / td.duration_s.value, 3)))));
                }
            }
            if let Some(f) = &td.fit_fraction {
                if !(f.value > 0.0 && f.value <= 0.9) {
                    return Err(ctx.error(f, "time_domain.fit_fraction", "must be between 0 and 0.9", None));
                }
            }
        }
        Ok(())
    }

    #[allow(clippy::too_many_lines)] // 160 lines: to be split (issue #34, item 7)
    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let g = ctx.gear()?;
        let m = model::build(g);
        let frame = self.frame(g);
        let sp = self.speeds(g)?;
        let rpm = sp.carrier;
        let omega_c = crate::num::rad_s(rpm);
        let teeth = g.teeth.ok_or_else(|| Error::Internal("no teeth".into()))?;
        let fm = kinematics::mesh_hz(teeth, &sp);
        let wm = std::f64::consts::TAU * fm;
        // The fixed frame has no speed terms (eq. 3.23); the speed sets the mesh frequency only.
        let sys = m.system(frame, if frame == Frame::Rotating { omega_c } else { 0.0 }, self.coriolis.unwrap_or(true));
        let sense = MeshSense::from_speeds(sp.carrier, sp.sun, sp.ring);
        let te = &self.transmission_error;
        let meshes = te.meshes.clone().unwrap_or_else(|| vec![MeshKind::SunPlanet, MeshKind::RingPlanet]);
        let planets = te.planets.as_ref().map(|p| p.value.clone()).unwrap_or_else(|| (1..=g.planet_count()).collect());
        let phasing = te.phasing.unwrap_or(Phasing::InPhase);
        let phases = (phasing == Phasing::Mesh).then_some(sense);
        let convention = te.force.unwrap_or(ForceConvention::Consistent);
        let harmonics = self.harmonics();
        let idx: Vec<usize> = self.responses.iter().filter_map(|r| r.index(&m)).collect();
        let labels: Vec<String> = idx.iter().map(|&i| m.dofs[i].label()).collect();

        // Steady state: X_h = H(h·ω_m)·F_h for each harmonic.
        let n = m.n();
        let mut forces = Vec::new();
        let mut steady = Vec::new();
        for &(h, rel) in &harmonics {
            let f: Vec<C64> = te_force(&m, g, &meshes, &planets, te.amplitude_m.value * rel, h, phases, convention, false);
            let w = h as f64 * wm;
            let xs = crate::numerics::solve_harmonic(&sys, C64::new(0.0, w), &f);
            if xs.iter().any(|c| !c.re.is_finite() || !c.im.is_finite()) {
                return Err(Error::singular("dynamic stiffness", format!("the dynamic stiffness is singular at {} Hz", num::fixed(h as f64 * fm, 2))));
            }
            steady.push((h, w, xs));
            forces.push(f);
        }
        let steady_mesh_forces = if convention == ForceConvention::Consistent { steady_mesh_forces(&m, g, &steady, &harmonics, te.amplitude_m.value, &meshes, &planets, phases) } else { Vec::new() };
        let dofs = &m.dofs;
        let steady_state = steady
            .iter()
            .flat_map(|(h, w, xs)| {
                idx.iter().zip(&labels).map(move |(&i, l)| {
                    let x = xs[i];
                    SteadyState { coordinate: l.clone(), body: dofs[i].body.name(), dir: dofs[i].dir.name(!dofs[i].body.is_central()).into(), harmonic: *h, frequency_hz: w / std::f64::consts::TAU, amplitude_m: x.norm(), phase_rad: x.arg(), acceleration_amplitude_m_s2: w * w * x.norm() }
                })
            })
            .collect();
        let mut r = Results {
            frame,
            speed_rpm: rpm,
            fixed: self.fixed(),
            speeds_rpm: TrainSpeeds { carrier: sp.carrier, sun: sp.sun, ring: sp.ring },
            mesh_frequency_hz: fm,
            mesh_phase_lead_cycles: phases.map(|sense| {
                let lead = |mesh| planets.iter().map(|&n| mesh_phase(g, mesh, n, sense)).collect::<Vec<_>>();
                Leads { ring_planet: lead(MeshKind::RingPlanet), sun_planet: lead(MeshKind::SunPlanet) }
            }),
            force_convention: convention,
            steady_state,
            steady_mesh_forces,
            time_domain: None,
            transmission_error: TeResult { amplitude_m: te.amplitude_m.value, meshes: meshes.clone(), planets: planets.clone(), phasing },
            ring_mesh_sense: sense.ring,
            sun_mesh_sense: sense.sun,
            centrifugal_preload: g.centrifugal_preload,
            phasing_check: self.phasing_check(g, &forces, &harmonics, &planets, phasing)?,
        };
        if let Some(td) = &self.time_domain {
            let (dur, fs) = (td.duration_s.value, td.sample_rate_hz.value);
            let ns = (dur * fs).round() as usize;
            let times: Vec<f64> = (1..=ns).map(|i| i as f64 / fs).collect();
            let lu = Lu::new(&sys.m);
            let mk = lu.solve(&sys.k);
            // Hysteretic damping i·K_h has no time-domain form; at the excitation frequency ω it is the
            // viscous C_eq = K_h/ω (exact for a steady sinusoid at ω), taken at the lowest excited harmonic.
            let w_eq = steady.iter().map(|s| s.1).fold(f64::INFINITY, f64::min);
            let c_td = match &sys.kh {
                Some(kh) => &sys.c + kh * Scale(1.0 / w_eq),
                None => sys.c.clone(),
            };
            let mc = lu.solve(&c_td);
            let mf: Vec<(f64, Vec<C64>)> = steady
                .iter()
                .zip(&forces)
                .map(|((_, w, _), f)| {
                    let re = Mat::<f64>::from_fn(n, 1, |i, _| f[i].re);
                    let im = Mat::<f64>::from_fn(n, 1, |i, _| f[i].im);
                    let (a, b) = (lu.solve(&re), lu.solve(&im));
                    (*w, (0..n).map(|i| C64::new(a[(i, 0)], b[(i, 0)])).collect())
                })
                .collect();
            let accel = |t: f64, y: &[f64], out: &mut [f64]| {
                for i in 0..n {
                    let mut a = 0.0;
                    for (w, f) in &mf {
                        // Im(F·e^{iwt})
                        let (s, c) = (w * t).sin_cos();
                        a += f[i].re * s + f[i].im * c;
                    }
                    for j in 0..n {
                        a -= mk[(i, j)] * y[j] + mc[(i, j)] * y[n + j];
                    }
                    out[i] = a;
                }
            };
            let mut rhs = |t: f64, y: &[f64], dy: &mut [f64]| {
                dy[..n].copy_from_slice(&y[n..]);
                accel(t, y, &mut dy[n..]);
            };
            let scale = steady.iter().flat_map(|(_, _, x)| x.iter()).fold(0.0f64, |a, c| a.max(c.norm())).max(1e-300);
            let tol = Tolerances { rtol: 1e-8, atol: 1e-8 * scale, max_steps: 50_000_000 };
            let bar = ctx.bar(times.len(), "forced response");
            let ys = integrate_with(&mut rhs, 0.0, &vec![0.0; 2 * n], &times, tol, &|| bar.tick())?;
            drop(bar);
            let mut acc = vec![vec![0.0; ns]; idx.len()];
            let mut disp = vec![vec![0.0; ns]; idx.len()];
            let mut a_all = vec![0.0; n];
            for (s, (t, y)) in times.iter().zip(&ys).enumerate() {
                accel(*t, y, &mut a_all);
                for (k, &i) in idx.iter().enumerate() {
                    acc[k][s] = a_all[i];
                    disp[k][s] = y[i];
                }
            }
            // A time history is a response only where the model is stable: any right-half-plane pole grows
            // from rest and dominates the record; the coordinates its mode moves are marked.
            let (poles, _) = crate::model::modes::solve(&m, &sys_td(&sys, &c_td), crate::model::modes::MULTIPLICITY_REL_TOL)?;
            let stab = crate::model::modes::stabilities(&poles);
            let growing: Vec<(&crate::model::modes::Mode, crate::model::modes::Stability)> =
                poles.iter().zip(stab).filter(|(_, s)| s.unstable()).collect();
            let diverges = |i: usize| growing.iter().any(|(md, _)| md.shape[i].norm() > 1e-6);
            let frac = td.fit_fraction.as_ref().map(|f| f.value).unwrap_or(0.25);
            let from = ((1.0 - frac) * ns as f64) as usize;
            let ws: Vec<f64> = steady.iter().map(|s| s.1).collect();
            let mut amplitudes = Vec::new();
            for (k, &i) in idx.iter().enumerate() {
                let fit = fit_sines(&times[from..], &disp[k][from..], &ws);
                for (hk, (h, _, xs)) in steady.iter().enumerate() {
                    let (a_td, a_ss) = (fit[hk].norm(), xs[i].norm());
                    let d = diverges(i);
                    let diff = if a_ss > 0.0 { 100.0 * (a_td - a_ss) / a_ss } else { 0.0 };
                    amplitudes.push(Amplitude { coordinate: labels[k].clone(), harmonic: *h, steady_state_m: a_ss, time_domain_m: (!d).then_some(a_td), difference_percent: (!d).then_some(diff), diverges: d });
                }
            }
            let welch = Welch::for_resolution(fs, td.psd_resolution_hz.as_ref().map(|r| r.value).unwrap_or(2.0));
            let freqs = welch.frequencies();
            let psds: Vec<Vec<f64>> = acc.iter().map(|a| welch.psd(a)).collect();
            let peak = |p: &[f64]| freqs.iter().zip(p).skip(1).fold((0.0, 0.0), |b, (f, v)| if *v > b.1 { (*f, *v) } else { b });
            r.time_domain = Some(TimeDomain {
                duration_s: dur,
                sample_rate_hz: fs,
                fit_from_s: times[from],
                fit_fraction: frac,
                hysteretic_equivalent_viscous_at_rad_s: sys.kh.as_ref().map(|_| w_eq),
                unstable_poles: growing.iter().map(|(md, st)| GrowingPole { pole: [md.pole.re, md.pole.im], stability: *st, mode_type: md.kind, frequency_hz: md.frequency_hz }).collect(),
                amplitude_after_transient_m: amplitudes.iter().map(|a| a.time_domain_m).collect(),
                amplitudes,
                psd: Psd {
                    resolution_hz: welch.fs / welch.nperseg as f64,
                    channels: labels.iter().zip(&psds).map(|(l, p)| PsdChannel { coordinate: l.clone(), psd_m2_s4_per_hz: p.clone(), peak_hz: peak(p).0 }).collect(),
                    frequencies_hz: freqs,
                },
                times,
                accelerations: acc,
                write_recording: td.write_recording.unwrap_or(false),
            });
        }
        Ok(r)
    }
}

/// Steady state and, with `time_domain`, the response from rest.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The frame of the equations.
    pub frame: Frame,
    /// Carrier speed, rpm.
    pub speed_rpm: f64,
    /// The fixed member.
    pub fixed: Member,
    /// The members' speeds, rpm.
    pub speeds_rpm: TrainSpeeds,
    /// Mesh frequency, Hz.
    pub mesh_frequency_hz: f64,
    /// Each excited planet's mesh lead over planet 1, cycles (with `phasing: mesh`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub mesh_phase_lead_cycles: Option<Leads>,
    /// The force vector's convention.
    pub force_convention: ForceConvention,
    /// The exact steady state per coordinate and harmonic.
    pub steady_state: Vec<SteadyState>,
    /// The elastic force of every mesh at each harmonic, k·(b·x + e) (the consistent convention only).
    pub steady_mesh_forces: Vec<SteadyMeshForce>,
    /// The time-domain response (with `time_domain`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub time_domain: Option<TimeDomain>,
    /// The excitation.
    pub transmission_error: TeResult,
    /// The sign of Ω_c − Ω_r (ring meshes lead or lag).
    pub ring_mesh_sense: f64,
    /// The sign of Ω_c − Ω_s (sun meshes lead or lag).
    pub sun_mesh_sense: f64,
    /// Whether the pins' centrifugal preload is modelled.
    pub centrifugal_preload: bool,
    /// With mesh phasing on equally spaced planets that assemble, every planet excited: Parker's rule for
    /// each harmonic and the modal forces it gives each mode family, as a check that the rule holds.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phasing_check: Option<Vec<PhasingCheck>>,
}

/// One harmonic's phasing rule against the modal forces of the computed force vector.
#[derive(Debug, Serialize, JsonSchema)]
pub struct PhasingCheck {
    /// The rule (`kinematics::phasing_rule`).
    pub rule: kinematics::PhasingRule,
    /// The largest modal force |φᴴF|/|φ| on rotational, translational and planet modes (undamped modes at
    /// zero speed), over the largest on any mode: zero to rounding for a family the rule excludes; null
    /// for a family the gear has no elastic mode of.
    pub relative_modal_force: [Option<f64>; 3],
}

/// The members' speeds, rpm.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TrainSpeeds {
    /// Carrier.
    pub carrier: f64,
    /// Sun.
    pub sun: f64,
    /// Ring.
    pub ring: f64,
}

/// Mesh leads, cycles.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Leads {
    /// Ring–planet meshes.
    pub ring_planet: Vec<f64>,
    /// Sun–planet meshes.
    pub sun_planet: Vec<f64>,
}

/// The transmission error as applied.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TeResult {
    /// Amplitude, m.
    pub amplitude_m: f64,
    /// The meshes carrying it.
    pub meshes: Vec<MeshKind>,
    /// The planets carrying it.
    pub planets: Vec<usize>,
    /// How the planets are phased.
    pub phasing: Phasing,
}

/// x(t) = A·sin(h·ω_m·t + φ) of one coordinate.
#[derive(Debug, Serialize, JsonSchema)]
pub struct SteadyState {
    /// `body.dir`.
    pub coordinate: String,
    /// The body.
    pub body: String,
    /// The direction.
    pub dir: String,
    /// The mesh harmonic h.
    pub harmonic: u32,
    /// h·f_m, Hz.
    pub frequency_hz: f64,
    /// Amplitude A, m.
    pub amplitude_m: f64,
    /// Phase φ, rad.
    pub phase_rad: f64,
    /// (h·ω_m)²·A, m/s².
    pub acceleration_amplitude_m_s2: f64,
}

/// The response from rest.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TimeDomain {
    /// Simulated time, s.
    pub duration_s: f64,
    /// Output sample rate, Hz.
    pub sample_rate_hz: f64,
    /// The steady amplitude is fitted from this time on, s.
    pub fit_from_s: f64,
    /// The fraction of the record fitted.
    pub fit_fraction: f64,
    /// The frequency at which hysteretic damping is integrated as viscous K_h/ω, rad/s.
    pub hysteretic_equivalent_viscous_at_rad_s: Option<f64>,
    /// The growing poles of the model at this operating point.
    pub unstable_poles: Vec<GrowingPole>,
    /// The time-domain amplitude of each entry of `amplitudes`, m (null where it diverges).
    pub amplitude_after_transient_m: Vec<Option<f64>>,
    /// Steady-state against time-domain amplitude.
    pub amplitudes: Vec<Amplitude>,
    /// Welch PSDs of the accelerations.
    pub psd: Psd,
    /// Sample times, s (in the recording file, not in results.json).
    #[serde(skip)]
    pub times: Vec<f64>,
    /// Accelerations per coordinate, m/s² (in the recording file, not in results.json).
    #[serde(skip)]
    pub accelerations: Vec<Vec<f64>>,
    /// Whether the accelerations are written as a recording.
    pub write_recording: bool,
}

/// A growing pole.
#[derive(Debug, Serialize, JsonSchema)]
pub struct GrowingPole {
    /// [Re(s) 1/s, Im(s) rad/s].
    pub pole: [f64; 2],
    /// How it grows.
    pub stability: Stability,
    /// Its mode's type.
    pub mode_type: ModeType,
    /// Its frequency, Hz.
    pub frequency_hz: f64,
}

/// One coordinate and harmonic after the transient.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Amplitude {
    /// `body.dir`.
    pub coordinate: String,
    /// The harmonic.
    pub harmonic: u32,
    /// Exact steady amplitude, m.
    pub steady_state_m: f64,
    /// Fitted time-domain amplitude, m (null where a growing mode moves the coordinate).
    pub time_domain_m: Option<f64>,
    /// (time domain − steady state)/steady state, %.
    pub difference_percent: Option<f64>,
    /// Whether a growing mode moves the coordinate.
    pub diverges: bool,
}

/// Welch PSDs.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Psd {
    /// Frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// Resolution, Hz.
    pub resolution_hz: f64,
    /// One per coordinate.
    pub channels: Vec<PsdChannel>,
}

/// The PSD of one coordinate's acceleration.
#[derive(Debug, Serialize, JsonSchema)]
pub struct PsdChannel {
    /// `body.dir`.
    pub coordinate: String,
    /// PSD, (m/s²)²/Hz.
    pub psd_m2_s4_per_hz: Vec<f64>,
    /// Its highest peak above 0 Hz, Hz.
    pub peak_hz: f64,
}

/// The text, tables, histories, PSDs and the recording file.
#[allow(clippy::too_many_lines)] // 94 lines: to be split (issue #34, item 7)
pub fn present(r: &Results) -> Vec<Block> {
    let te = &r.transmission_error;
    let (rpm, sp) = (r.speed_rpm, &r.speeds_rpm);
    let mut blocks = vec![Block::Text(format!(
        "Transmission error e(t) = {} m·sin(h·ω_m·t) on the {} mesh(es) of planet(s) {}, {}, with the {} force vector{}; {} at carrier {} rpm (sun {} rpm, ring {} rpm; counter-clockwise positive), mesh frequency f_m = Z_ring·|Ω_r − Ω_c|/60 = {} Hz.",
        num::sig(te.amplitude_m, 4),
        te.meshes.iter().map(|m| if *m == MeshKind::SunPlanet { "sun–planet" } else { "ring–planet" }).collect::<Vec<_>>().join(" and "),
        te.planets.iter().map(|p| p.to_string()).collect::<Vec<_>>().join(", "),
        if te.phasing == Phasing::Mesh { format!("each planet shifted by its mesh phase (ring meshes {} and sun meshes {} planet 1 by Z·ψ_n/2π of a mesh cycle, as the meshes turn at these speeds)", lead_word(r.ring_mesh_sense), lead_word(r.sun_mesh_sense)) } else { "all planets in phase".to_string() },
        if r.force_convention == ForceConvention::Consistent { "consistent (F = −k·e·b, from the mesh deflection)" } else { "thesis-printed (eqs. 5.3–5.5)" },
        if r.force_convention == ForceConvention::Printed { ", which is not consistent with the model's mesh deflections" } else { "" },
        if r.frame == Frame::Rotating { "rotating frame".to_string() } else { "fixed frame (no speed terms in the equations, eq. 3.23; the speed sets only the mesh frequency)".to_string() },
        num::short(rpm),
        num::short(sp.sun),
        num::short(sp.ring),
        num::fixed(r.mesh_frequency_hz, 2)
    ))];
    blocks.push(Block::Table(Table::new(
        "Steady-state response (exact, frequency domain): x(t) = A·sin(h·ω_m·t + φ)",
        vec!["Coordinate".into(), "Harmonic".into(), "Frequency (Hz)".into(), Column::keyed("Amplitude A (m)", "amplitude_m"), Column::keyed("Phase φ (rad)", "phase_rad"), Column::keyed("Acceleration amplitude (m/s²)", "acceleration_amplitude_m_s2")],
        r.steady_state.iter().map(|x| vec![Cell::text(x.coordinate.clone()), Cell::int(x.harmonic as usize), Cell::fixed(x.frequency_hz, 2), Cell::sig(x.amplitude_m, 4), Cell::fixed(x.phase_rad, 4), Cell::sig(x.acceleration_amplitude_m_s2, 4)]).collect(),
    )));
    if !r.steady_mesh_forces.is_empty() {
        blocks.push(Block::Table(Table::new(
            "Steady-state dynamic mesh forces: the elastic force k·(b·x + e) of every mesh, f(t) = F·sin(h·ω_m·t + φ)",
            vec!["Mesh".into(), "Planet".into(), "Harmonic".into(), Column::keyed("Amplitude F (N)", "mesh_force_amplitude_n"), Column::keyed("Phase φ (rad)", "mesh_force_phase_rad")],
            r.steady_mesh_forces.iter().map(|f| vec![Cell::text(if f.mesh == MeshKind::SunPlanet { "sun–planet" } else { "ring–planet" }), Cell::int(f.planet), Cell::int(f.harmonic as usize), Cell::sig(f.amplitude_n, 4), Cell::fixed(f.phase_rad, 4)]).collect(),
        )));
    }
    if let Some(pc) = &r.phasing_check {
        let cell = |allowed: bool, v: Option<f64>| match v {
            None => Cell::missing("no such modes"),
            Some(x) => Cell::num(x, format!("{} ({})", num::sig(x, 3), if allowed { "excited" } else { "excluded" })),
        };
        blocks.push(Block::Table(Table::new(
            "Planet phasing against the force vector: for each harmonic, Parker's rule (rotational modes where h·Z_sun/N is whole, translational where (h·Z_sun ± 1)/N is, planet modes otherwise) and the largest modal force on each family over the largest on any mode (undamped modes at zero speed): a family the rule excludes gets no force, to rounding",
            vec![Column::keyed("Harmonic", "harmonic"), Column::keyed("Rotational", "rotational_relative_modal_force"), Column::keyed("Translational", "translational_relative_modal_force"), Column::keyed("Planet", "planet_relative_modal_force")],
            pc.iter()
                .map(|c| vec![Cell::int(c.rule.harmonic as usize), cell(c.rule.rotational, c.relative_modal_force[0]), cell(c.rule.translational, c.relative_modal_force[1]), cell(c.rule.planet, c.relative_modal_force[2])])
                .collect(),
        )));
    }
    let Some(td) = &r.time_domain else { return blocks };
    let (dur, fs) = (td.duration_s, td.sample_rate_hz);
    blocks.push(Block::Text(format!(
        "Time domain: eq. 5.1 integrated from rest for {} s by Dormand–Prince 5(4) (rtol 1e-8), sampled at {} Hz. The steady amplitude is fitted by least squares over the last {} % of the record and compared with the exact steady state.{}",
        num::short(dur), num::short(fs), num::short(100.0 * td.fit_fraction),
        match td.hysteretic_equivalent_viscous_at_rad_s { Some(w_eq) => format!(" The hysteretic (loss-factor) damping i·K_h is integrated as the equivalent viscous damping K_h/ω at ω = {} rad/s ({} Hz), the lowest excited frequency: exact for the steady response at that frequency, an approximation for the transient and for higher harmonics.", num::sig(w_eq, 6), num::fixed(w_eq / std::f64::consts::TAU, 2)), None => String::new() }
    )));
    let growing = &td.unstable_poles;
    if !growing.is_empty() {
        let list: Vec<String> = growing.iter().map(|p| format!("s = {} s⁻¹ ({}, {} mode{})", crate::analysis::common::fmt_pole(C64::new(p.pole[0], p.pole[1])), p.stability.word(), p.mode_type.name(), if p.frequency_hz > 0.0 { format!(" at {} Hz", num::fixed(p.frequency_hz, 2)) } else { String::new() })).collect();
        let marked = td.amplitudes.iter().any(|a| a.diverges);
        let rate = growing.iter().map(|p| p.pole[0]).fold(0.0, f64::max);
        blocks.push(Block::Text(format!(
            "Warning: the model is unstable at this operating point — {}. Its motion grows as e^({}·t) from rest, so over {} s it dominates every coordinate it moves: {} {}",
            list.join("; "),
            num::sig(rate, 4),
            num::short(dur),
            if marked { "those are marked \"diverges\" below instead of showing an amplitude after the transient, which does not exist." } else { "none of the coordinates listed here moves in it, so their amplitudes below are responses; unlisted ones it moves (rotations) grow." },
            if growing.iter().any(|p| p.stability == Stability::Divergence && p.mode_type == ModeType::Rotational) && !r.centrifugal_preload { "The divergent rotational pole is the thesis model's centripetal artefact (see the pole map); `gear.centrifugal_preload: true` adds the pins' geometric stiffness that removes it." } else { "" }
        )));
    }
    let amp_rows = td
        .amplitudes
        .iter()
        .map(|a| match (a.time_domain_m, a.difference_percent) {
            (Some(t), Some(d)) => vec![Cell::text(a.coordinate.clone()), Cell::int(a.harmonic as usize), Cell::sig(a.steady_state_m, 5), Cell::sig(t, 5), Cell::fixed(d, 3)],
            _ => vec![Cell::text(a.coordinate.clone()), Cell::int(a.harmonic as usize), Cell::sig(a.steady_state_m, 5), Cell::missing("diverges"), Cell::missing("—")],
        })
        .collect();
    blocks.push(Block::Table(Table::new("Steady-state against time-domain amplitude after the transient", vec!["Coordinate".into(), "Harmonic".into(), Column::keyed("Steady state (m)", "steady_state_m"), Column::keyed("Time domain (m)", "time_domain_m"), "Difference (%)".into()], amp_rows)));
    let labels: Vec<&String> = td.psd.channels.iter().map(|c| &c.coordinate).collect();
    let ns = td.times.len();
    let show = ns.min((0.25 * fs) as usize).max(2);
    let hist = labels.iter().zip(&td.accelerations).enumerate().map(|(k, (l, a))| Plot::Xy(XyPlot::new(format!("Acceleration {l}, first {} s", num::short(show as f64 / fs)), "Time (s)", "Acceleration (m/s²)", vec![Series { name: l.to_string(), colour: k, points: td.times.iter().copied().zip(a.iter().copied()).take(show).collect(), style: Style::Line }]))).collect();
    blocks.push(Block::Figures { caption: "Acceleration from rest: the transient at the natural frequencies, then the steady mesh response".into(), plots: hist });
    let freqs = &td.psd.frequencies_hz;
    let psd_plots = td
        .psd
        .channels
        .iter()
        .enumerate()
        .map(|(k, c)| {
            Plot::Xy(XyPlot::new(format!("PSD of acceleration {}", c.coordinate), "Frequency (Hz)", "PSD (dB re 1 (m/s²)²/Hz)", vec![Series { name: c.coordinate.clone(), colour: k, points: freqs.iter().copied().zip(c.psd_m2_s4_per_hz.iter().map(|v| 10.0 * v.max(1e-300).log10())).skip(1).collect(), style: Style::Line }]))
        })
        .collect();
    blocks.push(Block::Figures { caption: format!("Welch PSDs of the accelerations (Hamming, 50 % overlap, {} Hz resolution; cf. thesis figures 5-15, 5-16): the mesh frequency dominates, the transient shows the natural frequencies", num::short(td.psd.resolution_hz)), plots: psd_plots });
    if td.write_recording {
        let names: Vec<String> = labels.iter().map(|l| l.replace('.', "_")).collect();
        let csv = crate::recording::csv_text(&names, &td.times, &td.accelerations);
        blocks.push(Block::File { path: "recordings/accelerations.csv".into(), caption: "Simulated accelerations (m/s²) as a recording, time in s".into(), contents: csv.into_bytes() });
        blocks.push(Block::File { path: "recordings/accelerations.uff".into(), caption: "The same accelerations as UFF 58 time responses (one function per coordinate, named as the CSV's columns)".into(), contents: accelerations_uff(&labels, &td.times, &td.accelerations).into_bytes() });
    }
    blocks
}

/// Simulated accelerations as UFF 58 time responses (function type 1, real, the time axis as written).
fn accelerations_uff(labels: &[&String], times: &[f64], accelerations: &[Vec<f64>]) -> String {
    let names: Vec<String> = labels.iter().map(|l| l.replace('.', "_")).collect();
    let dofs: Vec<(String, i64, i32)> = labels.iter().map(|l| crate::recording::uff::gear_dof(l)).collect();
    crate::recording::uff_text(&names, &dofs, &[(12, "Acceleration", "m/s^2")], times, accelerations, "gearlab simulated acceleration")
}
