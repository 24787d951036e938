//! `gear_test:` the spec's gear running at a constant speed under load, healthy or with faults, seen by
//! fixed sensors on the ring and transducers on its members, with a carrier tacho: a recording like the
//! measured ones ([`crate::model::simulate::sensors`], [`crate::model::faults`]).

use super::simulated::{
    accelerations_and_tacho, coordinate_ctx, max_samples, positive, pulses_per_rev, rate, tacho_name, unit_fraction,
};
use super::{Source, S};
use crate::error::Result;
use crate::input::Ordered;
use crate::model::faults::{Eccentricity, Faults, Geometry, Member, ToothDamage, ToothFault};
use crate::model::simulate::sensors::{self, GearTest, Sensor};
use crate::recording::Recording;
use serde::Deserialize;
use std::collections::BTreeMap;

/// `crack:` a cracked tooth.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CrackSpec {
    /// The fraction of the tooth pair's mesh stiffness the crack takes while the tooth is engaged, 0 to 1
    /// (from a tooth-stiffness calculation such as the potential-energy method; 1 is a broken tooth).
    pub stiffness_loss: S<f64>,
}

/// `spall:` a spalled or pitted tooth flank.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SpallSpec {
    /// Depth: the bump of the transmission error, µm.
    pub depth_um: S<f64>,
    /// The fraction of the tooth's engagement it covers, 0 to 1 (default 0.5).
    #[serde(default)]
    pub width: Option<S<f64>>,
}

/// `eccentricity:` a member's run-out.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct EccentricitySpec {
    /// Amplitude along the lines of action, µm.
    pub um: S<f64>,
    /// Phase, degrees (default 0).
    #[serde(default)]
    pub phase_deg: Option<S<f64>>,
}

/// One fault: a member and one of `crack`, `broken`, `spall` (on a tooth) or `eccentricity`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FaultSpec {
    /// sun, ring or planet1, planet2, …
    pub member: S<String>,
    /// The faulty tooth, 1 to the member's tooth count (tooth 1 at the member's angle origin).
    #[serde(default)]
    pub tooth: Option<S<usize>>,
    /// A cracked tooth.
    #[serde(default)]
    pub crack: Option<CrackSpec>,
    /// A broken (missing) tooth: its pair's whole stiffness lost while it would be engaged.
    #[serde(default)]
    pub broken: Option<S<bool>>,
    /// A spall.
    #[serde(default)]
    pub spall: Option<SpallSpec>,
    /// Eccentricity of the member.
    #[serde(default)]
    pub eccentricity: Option<EccentricitySpec>,
}

/// One sensor: on the ring (`ring_angle_deg`, optionally `window_deg` and `gain`) or a coordinate
/// (`body` and `dir`, or `dof`).
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SensorSpec {
    /// A radial sensor on the ring (housing) at this angle from the first planet's position at t = 0, degrees.
    #[serde(default)]
    pub ring_angle_deg: Option<S<f64>>,
    /// The width of its Hann transfer window, degrees (default and at most the planet spacing 360/N).
    #[serde(default)]
    pub window_deg: Option<S<f64>>,
    /// The transfer path's gain from a passing planet's ring-mesh force, (m/s²)/N (default 1/m_ring).
    #[serde(default)]
    pub gain: Option<S<f64>>,
    /// Or a coordinate's acceleration: carrier, ring, sun, planet1, …
    #[serde(default)]
    pub body: Option<S<String>>,
    /// x, y, u (planets also radial, tangential).
    #[serde(default)]
    pub dir: Option<S<String>>,
    /// Or a DOF number, 1-based.
    #[serde(default)]
    pub dof: Option<S<usize>>,
}

/// `gear_test:` the gear at a constant carrier speed under a sun torque (ring fixed), with faults.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GearTestSpec {
    /// Carrier speed, rpm.
    pub carrier_rpm: S<f64>,
    /// Torque on the sun, N·m (the static mesh load W = T/(N·r_b,sun) that stiffness faults act under).
    pub torque_nm: S<f64>,
    /// Duration recorded, s.
    pub duration_s: S<f64>,
    /// Sample rate, Hz.
    pub sample_rate_hz: S<f64>,
    /// Amplitude of the healthy first-harmonic transmission error of every mesh, µm (default 0.5).
    #[serde(default)]
    pub transmission_error_um: Option<S<f64>>,
    /// The faults (default none: a healthy gear).
    #[serde(default)]
    pub faults: Option<Vec<FaultSpec>>,
    /// Channel name → sensor.
    pub sensors: S<Ordered<SensorSpec>>,
    /// The tacho channel's name (default `tacho`).
    #[serde(default)]
    pub tacho_channel: Option<S<String>>,
    /// Tacho pulses a carrier revolution (default 1).
    #[serde(default)]
    pub pulses_per_rev: Option<S<usize>>,
    /// Noise RMS on each sensor as a fraction of its RMS (default 0.01).
    #[serde(default)]
    pub noise: Option<S<f64>>,
    /// Seed (default 1).
    #[serde(default)]
    pub seed: Option<u64>,
}

/// The largest time the transient may need to decay before the record starts, s.
const MAX_SETTLE_S: f64 = 60.0;

fn member_of(src: &Source, v: &S<String>, at: &str, planets: usize) -> Result<Member> {
    let w = v.value.trim();
    let planet = w.strip_prefix("planet").and_then(|n| n.parse::<usize>().ok());
    match (w, planet) {
        ("sun", _) => Ok(Member::Sun),
        ("ring", _) => Ok(Member::Ring),
        (_, Some(n)) if (1..=planets).contains(&n) => Ok(Member::Planet(n)),
        _ => Err(src.error(
            v,
            format!("{at}.member"),
            format!("no member `{w}`"),
            Some(format!("one of sun, ring, planet1 … planet{planets}")),
        )),
    }
}

fn fraction(src: &Source, v: &S<f64>, at: &str, max: f64, why: &str) -> Result<f64> {
    if v.value.is_finite() && v.value > 0.0 && v.value <= max {
        Ok(v.value)
    } else {
        Err(src.error(v, at, format!("must be above 0 and at most {max} ({why}), got {}", v.value), None))
    }
}

/// One fault, checked against the gear (`teeth`: sun, planet, ring; `contact`: the meshes' ratios).
fn fault_of(
    src: &Source,
    f: &FaultSpec,
    at: &str,
    planets: usize,
    teeth: (u32, u32, u32),
    contact: (f64, f64),
) -> Result<(Option<ToothFault>, Option<Eccentricity>)> {
    let member = member_of(src, &f.member, at, planets)?;
    let given =
        [f.crack.is_some(), f.broken.as_ref().is_some_and(|b| b.value), f.spall.is_some(), f.eccentricity.is_some()];
    if given.iter().filter(|g| **g).count() != 1 {
        return Err(src.error(
            &f.member,
            at,
            "needs exactly one of `crack`, `broken: true`, `spall` or `eccentricity`",
            None,
        ));
    }
    if let Some(e) = &f.eccentricity {
        let um = e.um.value;
        if !(um.is_finite() && (0.0..=1000.0).contains(&um)) {
            return Err(src.error(
                &e.um,
                format!("{at}.eccentricity.um"),
                format!("must be 0 to 1000 µm, got {um}"),
                None,
            ));
        }
        let phase = e.phase_deg.as_ref().map_or(0.0, |p| p.value);
        if !phase.is_finite() {
            return Err(src.error(
                &e.um,
                format!("{at}.eccentricity.phase_deg"),
                "must be a finite angle in degrees",
                None,
            ));
        }
        if let Some(t) = &f.tooth {
            return Err(src.error(
                t,
                format!("{at}.tooth"),
                "an eccentricity belongs to the member, not to a tooth",
                None,
            ));
        }
        return Ok((None, Some(Eccentricity { member, amplitude_m: um * 1e-6, phase_rad: phase.to_radians() })));
    }
    let z = match member {
        Member::Sun => teeth.0,
        Member::Planet(_) => teeth.1,
        Member::Ring => teeth.2,
    };
    let Some(tooth) = &f.tooth else {
        return Err(src.error(
            &f.member,
            format!("{at}.tooth"),
            format!("a tooth fault needs `tooth:`, 1 to {z}"),
            None,
        ));
    };
    if !(1..=z as usize).contains(&tooth.value) {
        return Err(src.error(
            tooth,
            format!("{at}.tooth"),
            format!("the {} has {z} teeth; tooth must be 1 to {z}, got {}", f.member.value.trim(), tooth.value),
            None,
        ));
    }
    // The smaller contact ratio of the member's meshes bounds the stiffness it may lose.
    let eps = match member {
        Member::Sun => contact.0,
        Member::Ring => contact.1,
        Member::Planet(_) => contact.0.min(contact.1),
    };
    let damage = damage_of(src, f, at, eps)?;
    Ok((Some(ToothFault { member, tooth: tooth.value - 1, damage }), None))
}

/// Simulates the gear test on the spec's gear.
/// A tooth's damage (`crack`, `spall` or `broken`) on a member whose meshes have the contact ratio ε.
fn damage_of(src: &Source, f: &FaultSpec, at: &str, eps: f64) -> Result<ToothDamage> {
    let limit = crate::model::faults::max_loss(eps);
    Ok(if let Some(c) = &f.crack {
        let why = format!(
            "a tooth pair cannot lose more than its whole stiffness, and a mesh of contact ratio {eps:.3} keeps 5 %"
        );
        ToothDamage::StiffnessLoss(fraction(
            src,
            &c.stiffness_loss,
            &format!("{at}.crack.stiffness_loss"),
            limit,
            &why,
        )?)
    } else if let Some(s) = &f.spall {
        let depth = s.depth_um.value;
        if !(depth.is_finite() && depth > 0.0 && depth <= 1000.0) {
            return Err(src.error(
                &s.depth_um,
                format!("{at}.spall.depth_um"),
                format!("must be above 0 and at most 1000 µm, got {depth}"),
                None,
            ));
        }
        let width = match &s.width {
            Some(w) => fraction(src, w, &format!("{at}.spall.width"), 1.0, "a fraction of the tooth's engagement")?,
            None => 0.5,
        };
        ToothDamage::Spall { depth_m: depth * 1e-6, width }
    } else {
        if limit < 1.0 {
            return Err(src.error(
                &f.member,
                format!("{at}.broken"),
                format!("a broken tooth leaves a mesh of contact ratio {eps:.3} without contact for part of its cycle, which the linear model cannot represent"),
                Some("give a `crack: {stiffness_loss: …}` below 0.95 × the contact ratio".into()),
            ));
        }
        ToothDamage::StiffnessLoss(1.0)
    })
}

#[allow(clippy::too_many_arguments)]
pub(super) fn load(
    r: &GearTestSpec,
    id: &S<String>,
    write: bool,
    src: &Source,
    at: &str,
    limits: &super::budget::Limits,
    plant: &crate::input::Plant,
    mut condition: BTreeMap<String, f64>,
) -> Result<Recording> {
    let at = format!("{at}.gear_test");
    let crate::input::Plant::Gear(g) = plant else {
        return Err(src.error(
            &r.duration_s,
            at,
            "a gear test is simulated on the spec's `gear:`, and this spec has none",
            None,
        ));
    };
    let (Some(t), Some(module_mm), Some(contact)) =
        (g.teeth, g.module_mm, crate::model::kinematics::gear_contact_ratios(g))
    else {
        return Err(src.error(
            &r.carrier_rpm,
            format!("{at}.carrier_rpm"),
            "a gear test needs the gear's teeth and module (the mesh counts, the contact ratios and the static mesh load)",
            Some("add `teeth: {sun: …, planet: …, ring: …}` and `module_mm:` to `gear:`".into()),
        ));
    };
    let planets = g.planet_count();
    let (rpm, torque, fs, duration) = operating_point(src, r, &at, t)?;
    let teeth = (t.sun, t.planet, t.ring);
    let mut faults = Faults::default();
    for (i, f) in r.faults.iter().flatten().enumerate() {
        let (tooth, ecc) = fault_of(src, f, &format!("{at}.faults[{i}]"), planets, teeth, contact)?;
        faults.teeth.extend(tooth);
        faults.eccentricities.extend(ecc);
    }
    let m = crate::model::build(g);
    let warnings = std::cell::RefCell::new(Vec::new());
    let files = crate::input::files::Files::default();
    let ctx = coordinate_ctx(id, src, &at, limits, plant, &warnings, &files);
    let list = sensors_of(src, r, &at, g, &m, &ctx)?;
    let (tacho, ppr, noise, te) = extras(src, r, &at, fs, rpm)?;
    // The static mesh load of each planet: the sun torque over N base radii.
    let base_radius = module_mm * 1e-3 * t.sun as f64 / 2.0 * g.alpha_sun_deg.to_radians().cos();
    let load = torque / (planets as f64 * base_radius);
    let geometry = Geometry {
        teeth,
        psi: m.psi.clone(),
        contact,
        static_deflection: (
            load / g.sun_planet.k.max(f64::MIN_POSITIVE),
            load / g.ring_planet.k.max(f64::MIN_POSITIVE),
        ),
        healthy_te_m: te,
    };
    let sys = m.system(crate::model::Frame::Rotating, rpm * std::f64::consts::TAU / 60.0, true);
    let modal = sensors::modes(&sys).map_err(|e| {
        src.error(&r.carrier_rpm, at.clone(), e.to_string().trim_start_matches("numerical error: ").to_string(), None)
    })?;
    let (samples, settle) = budget(src, r, &at, limits, &modal, m.n(), planets, list.len(), (fs, duration))?;
    let test = GearTest {
        carrier_rpm: rpm,
        sample_rate_hz: fs,
        samples,
        settle,
        geometry,
        faults,
        sensors: list,
        pulses_per_rev: ppr,
        noise,
        seed: r.seed.unwrap_or(1),
    };
    let (acc, tacho_signal) = sensors::simulate(&m, g, &sys, &modal, &test)
        .map_err(|e| src.error(&r.duration_s, at.clone(), e.to_string(), None))?;
    condition.entry("carrier_rpm".into()).or_insert(rpm);
    condition.entry("torque_nm".into()).or_insert(torque);
    Ok(recording(id, write, r, &test, &m, acc, (tacho, tacho_signal), condition))
}

/// The carrier speed, the torque, the sample rate and the duration, checked.
fn operating_point(src: &Source, r: &GearTestSpec, at: &str, t: crate::model::Teeth) -> Result<(f64, f64, f64, f64)> {
    let rpm = r.carrier_rpm.value;
    if !(rpm.is_finite() && rpm != 0.0 && rpm.abs() <= 1e5) {
        return Err(src.error(
            &r.carrier_rpm,
            format!("{at}.carrier_rpm"),
            format!("must be a non-zero speed up to 100000 rpm, got {rpm}"),
            None,
        ));
    }
    let torque = positive(src, &r.torque_nm, &format!("{at}.torque_nm"), "torque in N·m")?;
    let fs = rate(src, &r.sample_rate_hz, &format!("{at}.sample_rate_hz"))?;
    let duration = positive(src, &r.duration_s, &format!("{at}.duration_s"), "time in s")?;
    let fm = crate::model::kinematics::mesh_frequency_hz(t.ring, rpm);
    if fs < 2.5 * fm {
        return Err(src.error(
            &r.sample_rate_hz,
            format!("{at}.sample_rate_hz"),
            format!("{fs} Hz samples the mesh frequency ({fm:.1} Hz) fewer than 2.5 times a cycle"),
            Some(format!(
                "at least {:.0} Hz; tooth faults need several mesh harmonics, so 10 × is better",
                (2.5 * fm).ceil()
            )),
        ));
    }
    Ok((rpm, torque, fs, duration))
}

/// The sensors: on the ring or at coordinates.
fn sensors_of(
    src: &Source,
    r: &GearTestSpec,
    at: &str,
    g: &crate::model::GearParams,
    m: &crate::model::GearModel,
    ctx: &crate::input::CheckCtx,
) -> Result<Vec<Sensor>> {
    let (planets, n) = (g.planet_count(), m.n());
    let spacing = 360.0 / planets as f64;
    let mut list = Vec::new();
    for (name, s) in &r.sensors.value.0 {
        let field = format!("{at}.sensors.{name}");
        list.push(match &s.ring_angle_deg {
                Some(a) => {
                    if s.body.is_some() || s.dir.is_some() || s.dof.is_some() {
                        return Err(src.error(a, field, "a sensor is on the ring (`ring_angle_deg`) or at a coordinate (`body`/`dir` or `dof`), not both", None));
                    }
                    if !a.value.is_finite() {
                        return Err(src.error(a, format!("{field}.ring_angle_deg"), "must be a finite angle in degrees", None));
                    }
                    let window = match &s.window_deg {
                        Some(w) => fraction(src, w, &format!("{field}.window_deg"), spacing, &format!("the planet spacing 360/{planets}, so that one planet at a time is seen"))?,
                        None => spacing,
                    };
                    let gain = match &s.gain {
                        Some(v) => positive(src, v, &format!("{field}.gain"), "gain in (m/s²)/N")?,
                        None => 1.0 / g.ring.mass.max(f64::MIN_POSITIVE),
                    };
                    Sensor::Ring { angle_rad: a.value.to_radians(), window_rad: window.to_radians(), gain }
                }
                None => {
                    if let Some(w) = s.window_deg.as_ref().or(s.gain.as_ref()) {
                        return Err(src.error(w, field, "`window_deg` and `gain` belong to a ring sensor (`ring_angle_deg`)", None));
                    }
                    let c = crate::input::values::CoordSpec { body: s.body.clone(), dir: s.dir.clone(), dof: s.dof.clone() };
                    Sensor::Coordinate(c.resolve_in(ctx, Some(m), n, &format!("sensors.{name}"))?)
                }
            });
    }
    if list.is_empty() {
        return Err(src.error(&r.sensors, format!("{at}.sensors"), "needs at least one sensor", None));
    }
    Ok(list)
}

/// The tacho's name and pulses, the noise and the healthy transmission error, checked.
fn extras(src: &Source, r: &GearTestSpec, at: &str, fs: f64, rpm: f64) -> Result<(String, usize, f64, f64)> {
    let tacho = tacho_name(
        src,
        r.tacho_channel.as_ref(),
        r.sensors.value.0.iter().map(|x| &x.0),
        &r.sensors,
        (at, "sensors", "sensor"),
    )?;
    let ppr = pulses_per_rev(src, r.pulses_per_rev.as_ref(), at, fs, rpm.abs())?;
    let noise = unit_fraction(src, r.noise.as_ref(), &format!("{at}.noise"), 0.01)?;
    let te = match &r.transmission_error_um {
        Some(v) if v.value.is_finite() && (0.0..=1000.0).contains(&v.value) => v.value * 1e-6,
        Some(v) => {
            return Err(src.error(
                v,
                format!("{at}.transmission_error_um"),
                format!("must be 0 to 1000 µm, got {}", v.value),
                None,
            ))
        }
        None => 0.5e-6,
    };
    Ok((tacho, ppr, noise, te))
}

/// The samples recorded and those of settling before them, within the budgets.
#[allow(clippy::too_many_arguments)]
fn budget(
    src: &Source,
    r: &GearTestSpec,
    at: &str,
    limits: &super::budget::Limits,
    modal: &crate::numerics::ModalReceptance,
    n: usize,
    planets: usize,
    sensors: usize,
    (fs, duration): (f64, f64),
) -> Result<(usize, usize)> {
    let settle_s = 25.0 / modal.slowest_decay();
    if settle_s.is_nan() || settle_s > MAX_SETTLE_S {
        return Err(src.error(
                &r.carrier_rpm,
                at.to_string(),
                format!("the slowest mode decays by e⁻²⁵ only after {settle_s:.0} s (more than {MAX_SETTLE_S} s of transient before the record)"),
                Some("give the bearings and meshes more damping".into()),
            ));
    }
    let samples = duration * fs;
    let settle = (settle_s * fs).ceil();
    let max = max_samples(limits, sensors + 2 + planets);
    if !(samples >= 64.0 && samples <= max as f64) {
        return Err(src.error(
            &r.duration_s,
            format!("{at}.duration_s"),
            format!("{duration} s at {fs} Hz is {samples:.0} samples; allowed 64 to {max}"),
            None,
        ));
    }
    let modes = 2.0 * n as f64;
    let flops = (samples + settle) * (8.0 * modes * n as f64 * 3.0 + 2.0 * n as f64 * n as f64 + 40.0 * planets as f64);
    if flops > limits.flops {
        return Err(src.error(
                &r.duration_s,
                format!("{at}.duration_s"),
                format!("{:.0} samples (with {settle_s:.2} s of settling) of a {n}-coordinate model take {:.1} G floating-point operations, beyond the work budget of {:.0} G", samples + settle, flops / 1e9, limits.flops / 1e9),
                Some("shorten `duration_s`, lower the sample rate, or raise `limits: {work_gflop: …}`".into()),
            ));
    }
    Ok((samples.round() as usize, settle as usize))
}

/// The recording of the test's channels and its tacho.
#[allow(clippy::too_many_arguments)]
fn recording(
    id: &S<String>,
    write: bool,
    r: &GearTestSpec,
    test: &GearTest,
    m: &crate::model::GearModel,
    acc: Vec<Vec<f64>>,
    tacho: (String, Vec<f64>),
    condition: BTreeMap<String, f64>,
) -> Recording {
    let channels = r
        .sensors
        .value
        .0
        .iter()
        .zip(acc)
        .zip(&test.sensors)
        .map(|((x, a), s)| {
            let dof = match s {
                Sensor::Coordinate(o) => crate::recording::uff::gear_dof(&m.dofs[*o].label()),
                Sensor::Ring { .. } => ("ring".into(), 1, 1),
            };
            (x.0.clone(), a, dof)
        })
        .collect();
    accelerations_and_tacho(id, write, "simulated gear test", test.sample_rate_hz, channels, tacho, condition)
}
