//! What the signal chapter's kinds share: the recordings they name, the Welch resolution check and the
//! gear's frequencies marked on spectra.

use crate::error::Result;
use crate::input::{CheckCtx, Plant, S};
use crate::recording::Recording;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use crate::numerics::tracking;
use crate::num;

pub(crate) fn check_recordings<'a>(ctx: &CheckCtx<'a>, ids: &S<Vec<String>>, field: &str) -> Result<Vec<&'a Recording>> {
    let mut out = Vec::new();
    for id in &ids.value {
        match ctx.recordings.iter().find(|r| &r.id == id) {
            Some(r) => out.push(r),
            None => {
                let have: Vec<&str> = ctx.recordings.iter().map(|r| r.id.as_str()).collect();
                return Err(ctx.error(ids, field, format!("no recording `{id}`"), Some(format!("recordings: {}", have.join(", ")))));
            }
        }
    }
    if out.is_empty() {
        return Err(ctx.error(ids, field, "needs at least one recording", None));
    }
    Ok(out)
}

pub(crate) fn check_welch(ctx: &CheckCtx, r: &Recording, res: &S<f64>) -> Result<()> {
    if !(res.value.is_finite() && res.value > 0.0 && res.value < r.sample_rate_hz / 2.0) {
        return Err(ctx.error(res, "resolution_hz", format!("must be between 0 and {} Hz", r.sample_rate_hz / 2.0), None));
    }
    let nper = (r.sample_rate_hz / res.value).round() as usize;
    let len = r.channels.first().map_or(0, |c| c.1.len());
    if nper > len {
        return Err(ctx.error(res, "resolution_hz", format!("{} Hz needs segments of {nper} samples; recording `{}` has {len}", res.value, r.id), Some(format!("use at least {} Hz", num::sig(r.sample_rate_hz / len as f64, 3)))));
    }
    Ok(())
}

/// That a recording has the vibration `channel` and the `tacho`'s channel: the revolutions of a member
/// turning `ratio` times a tacho revolution that its pulses span.
pub(crate) fn check_synchronous(ctx: &CheckCtx, r: &Recording, channel: &S<String>, tacho: &Tacho, ratio: f64) -> Result<f64> {
    if r.channel(&channel.value).is_none() {
        let have: Vec<&str> = r.channels.iter().map(|c| c.0.as_str()).collect();
        return Err(ctx.error(channel, "channel", format!("recording `{}` has no channel `{}`", r.id, channel.value), Some(format!("channels: {}", have.join(", ")))));
    }
    let Some(x) = r.channel(&tacho.channel.value) else {
        return Err(ctx.error(&tacho.channel, "tacho.channel", format!("recording `{}` has no tacho channel `{}`: a synchronous average needs a tacho", r.id, tacho.channel.value), None));
    };
    let (pulses, ppr, _) = tacho.pulses(x, r.sample_rate_hz);
    Ok(if pulses.len() >= 3 { (pulses.len() - 1) as f64 / ppr as f64 * ratio } else { 0.0 })
}

/// A quantity of a recording and its tacho's mean speed.
type Reading<'a> = &'a dyn Fn(&Recording, f64) -> Option<f64>;

/// How far the speed (and a `torque_nm` condition) of a recording may be from its baseline's for the
/// baseline's thresholds to hold.
pub(crate) const SAME_CONDITION: f64 = 0.1;

/// That every recording runs at its baseline's mean speed (from the tacho, rpm) and, where both give one,
/// its `torque_nm`, within [`SAME_CONDITION`]: indicators and thresholds compare averages of one
/// operating condition. `speeds`: (recording, in the baseline, rpm).
pub(crate) fn check_same_condition(ctx: &CheckCtx, field: &S<Vec<String>>, speeds: &[(&Recording, bool, f64)]) -> Result<()> {
    let base: Vec<&(&Recording, bool, f64)> = speeds.iter().filter(|s| s.1).collect();
    let mean = |f: Reading| {
        let v: Vec<f64> = base.iter().filter_map(|(r, _, rpm)| f(r, *rpm)).collect();
        (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64)
    };
    let quantities: [(&str, &str, Reading); 2] =
        [("speed", "rpm", &|_, rpm| Some(rpm)), ("torque", "N·m", &|r, _| r.condition.get("torque_nm").copied())];
    for (what, unit, get) in quantities {
        let Some(m) = mean(get) else { continue };
        for (r, _, rpm) in speeds {
            if let Some(v) = get(r, *rpm).filter(|v| (v - m).abs() > SAME_CONDITION * m.abs()) {
                return Err(ctx.error(field, "recordings", format!("recording `{}` runs at a {what} of {v:.1} {unit} and the baseline at {m:.1} {unit}: thresholds hold for one operating condition (within {} %)", r.id, 100.0 * SAME_CONDITION), Some("give a baseline recorded at the same speed and load".into())));
            }
        }
    }
    Ok(())
}

/// Carrier rotation, sun and planet (relative) rotation and mesh frequencies of a recording's condition.
pub(crate) fn gear_markers(plant: &Plant, r: &Recording, harmonics: u32) -> Vec<(f64, String)> {
    let (Plant::Gear(g), Some(&rpm)) = (plant, r.condition.get("carrier_rpm")) else { return vec![] };
    let Some(t) = g.teeth else { return vec![] };
    let fc = rpm.abs() / 60.0;
    let fm = crate::model::kinematics::mesh_frequency_hz(t.ring, rpm);
    let mut v = vec![(fc, "f_c".to_string()), (fc * (1.0 + t.ring as f64 / t.sun as f64), "f_s".into())];
    for h in 1..=harmonics {
        v.push((h as f64 * fm, if h == 1 { "f_m".into() } else { format!("{h}f_m") }));
    }
    v
}

/// A frequency marked on the plots.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Marker {
    /// Hz.
    pub frequency_hz: f64,
    /// Its label (empty for a natural frequency).
    pub label: String,
}

/// `tacho:` the channel that gives the carrier's angle: a pulse tacho (`pulses_per_rev`), or a channel that
/// holds the carrier's speed in rpm (`kind: speed`, a given speed profile).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Tacho {
    /// The tacho channel of the recording.
    pub channel: S<String>,
    /// `pulses` (default) or `speed` (the channel is the carrier speed in rpm).
    #[serde(default)]
    pub kind: Option<S<TachoKind>>,
    /// Pulses per carrier revolution (a pulse tacho).
    #[serde(default)]
    pub pulses_per_rev: Option<S<usize>>,
    /// The trigger level, in the channel's unit (default: halfway between its lowest and highest value).
    #[serde(default)]
    pub level: Option<S<f64>>,
}

/// What a tacho channel holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum TachoKind {
    /// Pulses, rising through a level once per 1/pulses_per_rev revolution.
    Pulses,
    /// The carrier's speed, rpm.
    Speed,
}

/// The virtual pulses per revolution of a speed channel's integrated angle.
pub(crate) const SPEED_PULSES: usize = 64;

impl Tacho {
    pub fn kind(&self) -> TachoKind {
        self.kind.as_ref().map_or(TachoKind::Pulses, |k| k.value)
    }
    /// The pulse times, the pulses per revolution and the trigger level (none for a speed channel).
    pub fn pulses(&self, x: &[f64], fs: f64) -> (Vec<f64>, usize, Option<f64>) {
        match self.kind() {
            TachoKind::Speed => (tracking::pulses_from_speed(x, fs, SPEED_PULSES), SPEED_PULSES, None),
            TachoKind::Pulses => {
                let level = self.level(x);
                (tracking::rising_edges(x, fs, level), self.pulses_per_rev.as_ref().map_or(1, |p| p.value), Some(level))
            }
        }
    }
    pub fn level(&self, x: &[f64]) -> f64 {
        self.level.as_ref().map_or_else(
            || {
                let (lo, hi) = x.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, v| (a.0.min(*v), a.1.max(*v)));
                0.5 * (lo + hi)
            },
            |l| l.value,
        )
    }

    /// The mean speed over the pulses of tacho channel `x` (sampled at `fs`), rpm; 0 with fewer than two.
    pub fn mean_rpm(&self, x: &[f64], fs: f64) -> f64 {
        let (p, ppr, _) = self.pulses(x, fs);
        match (p.first(), p.last()) {
            (Some(a), Some(b)) if b > a => (p.len() - 1) as f64 / ppr as f64 / (b - a) * 60.0,
            _ => 0.0,
        }
    }
}

/// `units:` what a kind's channels measure and how their spectra are shown: `{acceleration: g}`,
/// `{velocity: mm/s, db_reference: 1e-9 m/s}`. The readers deliver SI (a file's units converted; a CSV
/// or WAV without units read as SI), so the channels are in the quantity's SI unit.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct UnitsSpec {
    /// The channels are accelerations, shown in this unit (`g`, `m/s^2`, `mm/s^2`, …).
    #[serde(default)]
    pub acceleration: Option<S<String>>,
    /// The channels are velocities, shown in this unit (`m/s`, `mm/s`, `in/s`, …).
    #[serde(default)]
    pub velocity: Option<S<String>>,
    /// The channels are displacements, shown in this unit (`m`, `mm`, `µm`, …).
    #[serde(default)]
    pub displacement: Option<S<String>>,
    /// The channels are forces, shown in this unit (`N`, `kN`, `lbf`).
    #[serde(default)]
    pub force: Option<S<String>>,
    /// The channels are pressures, shown in this unit (`Pa`, …).
    #[serde(default)]
    pub pressure: Option<S<String>>,
    /// The channels are voltages, shown in this unit (`V`, `mV`).
    #[serde(default)]
    pub voltage: Option<S<String>>,
    /// The reference of the dB levels: a number and a unit of the same quantity (`1 µm/s^2`, `1e-6 m/s^2`,
    /// `1 g`); default 1 of the unit shown.
    #[serde(default)]
    pub db_reference: Option<S<String>>,
}

/// The units a spectrum is shown in, resolved from [`UnitsSpec`].
#[derive(Debug, Clone, Serialize, schemars::JsonSchema)]
pub struct ShownUnits {
    /// What the channels measure: `acceleration`, `velocity`, ….
    pub quantity: String,
    /// The unit shown, as given (e.g. `g`).
    pub unit: String,
    /// What one of it is in SI (g: 9.80665).
    pub si_factor: f64,
    /// The PSD unit shown, e.g. `g²/Hz`.
    pub psd_unit: String,
    /// The dB reference of a PSD level, e.g. `1 g²/Hz` or `1 (µm/s²)²/Hz`.
    pub db_reference: String,
    /// The reference amplitude in SI (its square per hertz is 0 dB).
    pub reference_si: f64,
}

impl ShownUnits {
    /// A PSD level in dB re the reference, from the PSD in SI units²/Hz.
    pub fn db(&self, psd_si: f64) -> f64 {
        10.0 * (psd_si / (self.reference_si * self.reference_si)).max(1e-300).log10()
    }
}

/// A unit's text with its powers as superscripts (`m/s^2` → `m/s²`).
fn pretty(unit: &str) -> String {
    unit.replace("^-2", "⁻²").replace("^-1", "⁻¹").replace("^2", "²").replace("^3", "³").replace("**2", "²")
}

/// `u²` for a unit's text: `g²`, `(m/s²)²`.
fn squared(unit: &str) -> String {
    if unit.chars().any(|c| matches!(c, '/' | ' ' | '*' | '·' | '^' | '²' | '³' | '⁻')) {
        format!("({unit})²")
    } else {
        format!("{unit}²")
    }
}

/// Why a `units:` block is refused: the field at fault (none: the block), its path under `units`, the
/// message and a hint.
type UnitsError<'a> = (Option<&'a S<String>>, String, String, Option<String>);

impl UnitsSpec {
    /// Checks and resolves a `units:` block, with a located error.
    pub fn resolve(spec: &S<UnitsSpec>, ctx: &CheckCtx) -> Result<ShownUnits> {
        spec.value.shown().map_err(|(at, field, msg, hint)| match at {
            Some(at) => ctx.error(at, &field, msg, hint),
            None => ctx.error(spec, &field, msg, hint),
        })
    }

    /// The units: one quantity, a unit of its dimension, a reference of the same dimension.
    pub fn shown(&self) -> std::result::Result<ShownUnits, UnitsError<'_>> {
        use crate::recording::units::parse;
        let given: Vec<(&str, &S<String>, [i8; 4])> = [
            ("acceleration", &self.acceleration, [1, 0, -2, 0]),
            ("velocity", &self.velocity, [1, 0, -1, 0]),
            ("displacement", &self.displacement, [1, 0, 0, 0]),
            ("force", &self.force, [1, 1, -2, 0]),
            ("pressure", &self.pressure, [-1, 1, -2, 0]),
            ("voltage", &self.voltage, [2, 1, -3, -1]),
        ]
        .into_iter()
        .filter_map(|(q, u, d)| u.as_ref().map(|u| (q, u, d)))
        .collect();
        let [(quantity, unit, dim)] = given[..] else {
            let msg = format!("give one quantity and the unit to show it in, got {}", given.len());
            let hint = "e.g. `units: {acceleration: g}`; quantities: acceleration, velocity, displacement, force, pressure, voltage";
            return Err((given.get(1).map(|g| g.1), "units".into(), msg, Some(hint.into())));
        };
        let u = parse(&unit.value).filter(|u| u.dim == dim).ok_or_else(|| {
            let msg = format!("`{}` is not a unit of {quantity}", unit.value);
            (Some(unit), format!("units.{quantity}"), msg, Some(crate::recording::UNITS_READ.to_string()))
        })?;
        let (reference_si, reference) = match &self.db_reference {
            None => (u.factor, format!("1 {}", pretty(&unit.value))),
            Some(r) => {
                let text = r.value.trim();
                let (number, rest) = match text.split_once(char::is_whitespace) {
                    Some((a, b)) if a.parse::<f64>().is_ok() => (a.parse::<f64>().unwrap_or(1.0), b.trim()),
                    _ => (1.0, text),
                };
                let ru = parse(rest).filter(|ru| ru.dim == dim && number.is_finite() && number > 0.0).ok_or_else(|| {
                    let msg = format!("`{text}` is not a positive amount of {quantity}");
                    (Some(r), "units.db_reference".to_string(), msg, Some(format!("e.g. `1 {}`", unit.value)))
                })?;
                (number * ru.factor, format!("{} {}", num::short(number), pretty(rest)))
            }
        };
        let (n, ref_unit) = reference.split_once(' ').unwrap_or(("1", ""));
        Ok(ShownUnits {
            quantity: quantity.into(),
            unit: unit.value.clone(),
            si_factor: u.factor,
            psd_unit: format!("{}/Hz", squared(&pretty(&unit.value))),
            db_reference: format!("{n} {}/Hz", squared(ref_unit)),
            reference_si,
        })
    }
}
