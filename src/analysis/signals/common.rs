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
