//! `kind: condition_monitoring` — gear condition from recordings (the thesis's chapter-8 future work: a
//! broken sun tooth found with the chapter-6 signal methods), as a monitoring system does it on measured
//! or simulated data: time-synchronous averaging of one member (carrier, sun relative to the carrier, or
//! a planet through the window of its passes at the sensor, McFadden 1994) from a carrier tacho with the
//! ring fixed; the regular, residual and difference signals; the condition indicators RMS, peak, crest
//! factor, kurtosis, FM0, FM4, M6A, M8A, NA4, NB4, ER and SLF ([`crate::numerics::condition`] gives their
//! definitions and sources); thresholds from a healthy baseline (mean + k·σ of the indicators of blocks of
//! the baseline recordings); the kurtogram (Antoni's spectral kurtosis) choosing the band of an envelope
//! spectrum, with the gear's fault frequencies marked; and the trend of every indicator over the
//! recordings in the order given.

use super::common::{check_recordings, Tacho};
use crate::analysis::{Block, Cell, Column, Kind, RunCtx, Table};
use crate::error::{Error, Result};
use crate::input::{CheckCtx, Plant, S};
use crate::model::kinematics::{fault_frequencies, FaultFrequency};
use crate::num;
use crate::numerics::condition::{self as cm, Baseline, Meshing, MemberAngle};
use crate::numerics::tracking::Angle;
use crate::plot::{Plot, Raster, Series, Style, XyPlot};
use crate::recording::Recording;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `condition_monitoring` parameters.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// The recordings to judge, in the order of the trend (e.g. by date or running hours).
    pub recordings: S<Vec<String>>,
    /// The healthy recordings the thresholds and NA4/NB4 are taken from (of the same gear and channel).
    pub baseline: S<Vec<String>>,
    /// The vibration channel.
    pub channel: S<String>,
    /// The carrier tacho (pulses; the ring is fixed).
    pub tacho: Tacho,
    /// The member averaged: `sun` (default, over its revolutions relative to the carrier), `carrier`, or
    /// `planet1`, `planet2`, … (windowed as it passes the sensor).
    #[serde(default)]
    pub average: Option<S<String>>,
    /// A planet's average: the sensor's angle from the first planet's position at the tacho's pulse, degrees.
    #[serde(default)]
    pub sensor_angle_deg: Option<S<f64>>,
    /// A planet's average: the width of its Hann window, degrees (default and at most the planet spacing).
    #[serde(default)]
    pub window_deg: Option<S<f64>>,
    /// Samples a revolution of the average (default: a power of two of at least 8 a mesh cycle).
    #[serde(default)]
    pub samples_per_rev: Option<S<usize>>,
    /// Shaft orders counted as regular meshing (default 2).
    #[serde(default)]
    pub shaft_orders: Option<S<usize>>,
    /// Blocks each baseline recording is cut into for the indicators' spread (default 4).
    #[serde(default)]
    pub blocks: Option<S<usize>>,
    /// Revolutions of each average the indicators are taken from, in the baseline and in every recording
    /// alike, since noise left in an average changes them (default: the shortest baseline recording's
    /// revolutions over `blocks`).
    #[serde(default)]
    pub block_revolutions: Option<S<usize>>,
    /// A threshold is the baseline's mean + this many standard deviations (default 3).
    #[serde(default)]
    pub threshold_sigma: Option<S<f64>>,
    /// The envelope's band, Hz (default: the kurtogram's).
    #[serde(default)]
    pub envelope_band_hz: Option<S<[f64; 2]>>,
    /// The envelope spectra's upper frequency, Hz (default 4 × the highest local-fault frequency).
    #[serde(default)]
    pub max_envelope_hz: Option<S<f64>>,
}

/// The names of the indicators, in the order of [`values`].
pub const INDICATORS: [&str; 12] =
    ["RMS", "peak", "crest factor", "kurtosis", "FM0", "FM4", "M6A", "M8A", "NA4", "NB4", "ER", "SLF"];

fn values(i: &cm::Indicators) -> [f64; 12] {
    [i.rms, i.peak, i.crest_factor, i.kurtosis, i.fm0, i.fm4, i.m6a, i.m8a, i.na4, i.nb4, i.er, i.slf]
}

/// The averaged member.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Averaged {
    Carrier,
    Sun,
    Planet(usize),
}

impl Averaged {
    fn name(self) -> String {
        match self {
            Averaged::Carrier => "carrier".into(),
            Averaged::Sun => "sun".into(),
            Averaged::Planet(n) => format!("planet{n}"),
        }
    }
}

/// Smallest revolutions a baseline block must hold.
const MIN_BLOCK_REVS: f64 = 2.0;
/// The kurtogram's frame lengths, 2^4 … 2^10.
const LEVELS: std::ops::RangeInclusive<u32> = 4..=10;
/// The most samples of a recording the kurtogram and the envelope read (the first ones).
const MAX_ENVELOPE_SAMPLES: usize = 1 << 21;

impl Spec {
    fn averaged(&self, planets: usize) -> std::result::Result<Averaged, String> {
        let w = self.average.as_ref().map_or("sun", |a| a.value.trim());
        match (w, w.strip_prefix("planet").and_then(|n| n.parse::<usize>().ok())) {
            ("sun", _) => Ok(Averaged::Sun),
            ("carrier", _) => Ok(Averaged::Carrier),
            (_, Some(n)) if (1..=planets).contains(&n) => Ok(Averaged::Planet(n)),
            _ => Err(format!("one of sun, carrier, planet1 … planet{planets}")),
        }
    }
    /// Member revolutions a carrier revolution and mesh cycles a member revolution.
    fn member(&self, g: &crate::model::GearParams, who: Averaged) -> (f64, usize) {
        let t = g.teeth.expect("checked");
        match who {
            Averaged::Carrier => (1.0, t.ring as usize),
            Averaged::Sun => (t.ring as f64 / t.sun as f64, t.sun as usize),
            Averaged::Planet(_) => (t.ring as f64 / t.planet as f64, t.planet as usize),
        }
    }
    fn per_rev(&self, mesh: usize) -> usize {
        self.samples_per_rev.as_ref().map_or_else(|| (8 * mesh.max(1)).next_power_of_two(), |s| s.value)
    }
    fn all_ids(&self) -> Vec<String> {
        let mut v = self.baseline.value.clone();
        for id in &self.recordings.value {
            if !v.contains(id) {
                v.push(id.clone());
            }
        }
        v
    }
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn cost(&self, ctx: &CheckCtx) -> crate::input::budget::Cost {
        let samples: f64 = ctx
            .recordings
            .iter()
            .filter(|r| self.all_ids().contains(&r.id))
            .map(|r| r.channels.first().map_or(0.0, |c| c.1.len() as f64))
            .sum();
        // Angular resampling (bisection for each angle, 16-tap Lanczos) of the whole record and of its
        // blocks, the kurtogram's levels of FFT frames, the envelope's FFTs.
        let flops = samples * (2.0 * 400.0 + LEVELS.count() as f64 * 4.0 * 60.0 + 200.0);
        let bytes = samples * 8.0 * 6.0;
        crate::input::budget::Cost::of(&self.recordings, "recordings", bytes, flops, format!("{samples:.0} samples"))
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let Plant::Gear(g) = ctx.plant else { return Err(ctx.error(&self.channel, "channel", "needs the spec's `gear:`", None)) };
        if g.teeth.is_none() {
            return Err(ctx.error(&self.channel, "channel", "needs the gear's teeth (the orders of the average and the fault frequencies)", Some("add `teeth: {sun: …, planet: …, ring: …}` to `gear:`".into())));
        }
        let planets = g.planet_count();
        let who = match self.averaged(planets) {
            Ok(w) => w,
            Err(allowed) => {
                let a = self.average.as_ref().expect("only a given word fails");
                return Err(ctx.error(a, "average", format!("no member `{}` to average", a.value.trim()), Some(allowed)));
            }
        };
        if let Averaged::Planet(_) = who {
            if self.sensor_angle_deg.as_ref().is_none_or(|a| !a.value.is_finite()) {
                return Err(ctx.error(self.average.as_ref().expect("a planet was named"), "sensor_angle_deg", "a planet's average needs the sensor's angle (degrees from the first planet at the tacho's pulse)", None));
            }
        } else if let Some(a) = &self.sensor_angle_deg {
            return Err(ctx.error(a, "sensor_angle_deg", "only a planet's average is windowed at the sensor", None));
        }
        let spacing = 360.0 / planets as f64;
        if let Some(w) = self.window_deg.as_ref().filter(|w| !(w.value.is_finite() && w.value > 0.0 && w.value <= spacing)) {
            return Err(ctx.error(w, "window_deg", format!("must be above 0 and at most the planet spacing, {} degrees, got {}", num::short(spacing), w.value), None));
        }
        let recs = check_recordings(ctx, &self.recordings, "recordings")?;
        let base = check_recordings(ctx, &self.baseline, "baseline")?;
        let (ratio, mesh) = self.member(g, who);
        let per_rev = self.per_rev(mesh);
        if let Some(s) = self.samples_per_rev.as_ref().filter(|s| !(s.value >= 4 * mesh.max(1) && s.value <= 1 << 16)) {
            return Err(ctx.error(s, "samples_per_rev", format!("must be 4 × the {mesh} mesh cycles a revolution ({}) to 65536, got {}", 4 * mesh, s.value), None));
        }
        let blocks = self.blocks.as_ref().map_or(4, |b| b.value);
        if let Some(b) = self.blocks.as_ref().filter(|b| !(2..=64).contains(&b.value)) {
            return Err(ctx.error(b, "blocks", format!("must be 2 to 64, got {}", b.value), None));
        }
        if let Some(k) = self.threshold_sigma.as_ref().filter(|k| !(k.value.is_finite() && k.value > 0.0 && k.value <= 10.0)) {
            return Err(ctx.error(k, "threshold_sigma", format!("must be above 0 and at most 10, got {}", k.value), None));
        }
        let _ = per_rev;
        for (r, is_base) in recs.iter().map(|r| (*r, false)).chain(base.iter().map(|r| (*r, true))) {
            let field = if is_base { "baseline" } else { "recordings" };
            if r.channel(&self.channel.value).is_none() {
                return Err(ctx.error(&self.channel, "channel", format!("recording `{}` has no channel `{}`", r.id, self.channel.value), Some(format!("channels: {}", r.channels.iter().map(|c| c.0.as_str()).collect::<Vec<_>>().join(", ")))));
            }
            let Some(x) = r.channel(&self.tacho.channel.value) else {
                return Err(ctx.error(&self.tacho.channel, "tacho.channel", format!("recording `{}` has no tacho channel `{}`: a synchronous average needs a tacho", r.id, self.tacho.channel.value), None));
            };
            let (pulses, ppr, _) = self.tacho.pulses(x, r.sample_rate_hz);
            let revs = if pulses.len() >= 3 { (pulses.len() - 1) as f64 / ppr as f64 * ratio } else { 0.0 };
            let need = if is_base { MIN_BLOCK_REVS * blocks as f64 + 1.0 } else { 2.0 + 1.0 };
            if revs < need {
                return Err(ctx.error(
                    if is_base { &self.baseline } else { &self.recordings },
                    field,
                    format!("recording `{}` holds {revs:.1} revolutions of the {}; the average needs at least {need:.0}{}", r.id, who.name(), if is_base { format!(" ({blocks} blocks of {MIN_BLOCK_REVS})") } else { String::new() }),
                    Some("record longer, or check the tacho's `pulses_per_rev`".into()),
                ));
            }
        }
        if let Some(b) = &self.envelope_band_hz {
            let fs = recs[0].sample_rate_hz;
            let [lo, hi] = b.value;
            if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo < hi && hi <= fs / 2.0) {
                return Err(ctx.error(b, "envelope_band_hz", format!("needs [low, high] within 0 to {} Hz", fs / 2.0), None));
            }
        }
        if let Some(f) = self.max_envelope_hz.as_ref().filter(|f| !(f.value.is_finite() && f.value > 0.0)) {
            return Err(ctx.error(f, "max_envelope_hz", format!("must be a positive frequency in Hz, got {}", f.value), None));
        }
        Ok(())
    }

    #[allow(clippy::too_many_lines)] // new in #37: to be split as #34 item 7 asks
    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let Plant::Gear(g) = ctx.plant else { return Err(Error::Internal("no gear".into())) };
        let t = g.teeth.ok_or_else(|| Error::Internal("no teeth".into()))?;
        let planets = g.planet_count();
        let who = self.averaged(planets).map_err(Error::Internal)?;
        let (ratio, mesh) = self.member(g, who);
        let meshing = Meshing { mesh, shaft: self.shaft_orders.as_ref().map_or(2, |s| s.value) };
        let per_rev = self.per_rev(mesh);
        let blocks = self.blocks.as_ref().map_or(4, |b| b.value);
        let sigma = self.threshold_sigma.as_ref().map_or(3.0, |k| k.value);
        let find = |id: &String| ctx.recordings.iter().find(|r| &r.id == id).ok_or_else(|| Error::Internal(format!("recording `{id}` vanished")));
        let psi: Vec<f64> = g.planet_angles_deg().iter().map(|a| a.to_radians()).collect();
        let window = |tacho_rev: f64| -> f64 {
            match who {
                Averaged::Planet(n) => {
                    let phi = self.sensor_angle_deg.as_ref().map_or(0.0, |a| a.value).to_radians();
                    let width = self.window_deg.as_ref().map_or(360.0 / planets as f64, |w| w.value).to_radians();
                    crate::model::simulate::sensors::window(std::f64::consts::TAU * tacho_rev + psi[n - 1] - phi, width)
                }
                _ => 1.0,
            }
        };
        let angle_of = |r: &Recording| -> Result<Angle> {
            let tacho = r.channel(&self.tacho.channel.value).ok_or_else(|| Error::Internal("no tacho".into()))?;
            let (pulses, ppr, _) = self.tacho.pulses(tacho, r.sample_rate_hz);
            Angle::new(&pulses, ppr).ok_or_else(|| Error::InsufficientData(format!("recording `{}`: the tacho has fewer than 3 increasing pulses", r.id)))
        };
        let average = |r: &Recording, angle: &Angle, revs: std::ops::Range<usize>| -> Result<cm::Tsa> {
            let x = r.channel(&self.channel.value).ok_or_else(|| Error::Internal("no channel".into()))?;
            cm::tsa(x, r.sample_rate_hz, &MemberAngle { tacho: angle, ratio }, per_rev, &window, revs)
                .ok_or_else(|| Error::InsufficientData(format!("recording `{}`: fewer than two revolutions of the {} to average", r.id, who.name())))
        };
        let revolutions = |a: &Angle| MemberAngle { tacho: a, ratio }.revolutions();
        let base_angles: Vec<(&Recording, Angle)> = self.baseline.value.iter().map(|id| Ok((find(id)?, angle_of(find(id)?)?))).collect::<Result<_>>()?;
        let shortest = base_angles.iter().map(|(_, a)| revolutions(a)).min().unwrap_or(0);
        let block_revs = self.block_revolutions.as_ref().map_or(shortest / blocks, |b| b.value).max(2);
        let bar = ctx.bar(base_angles.len() * blocks + self.recordings.value.len() * 3, "condition monitoring");
        // The baseline's blocks: their variances normalise NA4 and NB4, their indicators give the spread.
        let mut base_tsa = Vec::new();
        for (r, a) in &base_angles {
            for b in 0..blocks {
                base_tsa.push(average(r, a, b * block_revs..(b + 1) * block_revs)?.average);
                bar.tick();
            }
        }
        let nb = base_tsa.len().max(1) as f64;
        let parts: Vec<Baseline> = base_tsa.iter().map(|x| cm::baseline_of(x, meshing)).collect();
        let base = Baseline {
            residual_variance: parts.iter().map(|b| b.residual_variance).sum::<f64>() / nb,
            envelope_variance: parts.iter().map(|b| b.envelope_variance).sum::<f64>() / nb,
        };
        let block_values: Vec<[f64; 12]> = base_tsa.iter().map(|x| values(&cm::indicators(x, meshing, base))).collect();
        let thresholds: Vec<Threshold> = (0..12)
            .map(|i| {
                let v: Vec<f64> = block_values.iter().map(|b| b[i]).collect();
                let mean = v.iter().sum::<f64>() / v.len().max(1) as f64;
                let sd = (v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (v.len().max(2) - 1) as f64).sqrt();
                Threshold { indicator: INDICATORS[i].into(), baseline_mean: mean, baseline_sd: sd, threshold: mean + sigma * sd }
            })
            .collect();
        let mut out = Vec::new();
        let mut top_fault = 0.0f64;
        let mut freqs: Vec<FaultFrequency> = Vec::new();
        for id in &self.recordings.value {
            let r = find(id)?;
            let angle = angle_of(r)?;
            let tsa = average(r, &angle, 0..usize::MAX)?;
            bar.tick();
            // The indicators: the mean over blocks of as many revolutions as the baseline's.
            let count = (revolutions(&angle) / block_revs).max(1);
            let mut v = [0.0; 12];
            for b in 0..count {
                let part = values(&cm::indicators(&average(r, &angle, b * block_revs..(b + 1) * block_revs)?.average, meshing, base));
                for (acc, x) in v.iter_mut().zip(part) {
                    *acc += x / count as f64;
                }
            }
            bar.tick();
            let rpm = speed_rpm(self, r);
            let ff = fault_frequencies(t, planets, rpm);
            top_fault = top_fault.max(ff.iter().filter(|f| f.name.contains("fault")).map(|f| f.frequency_hz).fold(0.0, f64::max));
            if freqs.is_empty() {
                freqs = ff;
            }
            let x = r.channel(&self.channel.value).ok_or_else(|| Error::Internal("no channel".into()))?;
            let x = &x[..x.len().min(MAX_ENVELOPE_SAMPLES)];
            let fs = r.sample_rate_hz;
            let kg = cm::kurtogram(x, LEVELS);
            let band = self.envelope_band_hz.as_ref().map_or_else(|| kg.band(fs), |b| (b.value[0], b.value[1]));
            let fmax = self.max_envelope_hz.as_ref().map_or(4.0 * top_fault, |f| f.value).min(fs / 2.0);
            let (ef, ea) = cm::envelope_spectrum(x, fs, band, fmax);
            bar.tick();
            let exceeded: Vec<String> = (0..12).filter(|&i| v[i] > thresholds[i].threshold).map(|i| INDICATORS[i].to_string()).collect();
            out.push(RecordingResult {
                recording: id.clone(),
                carrier_rpm: rpm,
                revolutions: tsa.revolutions,
                blocks: count,
                effective_averages: tsa.effective_averages,
                noise_reduction_db: 10.0 * tsa.effective_averages.max(1.0).log10(),
                asynchronous_rms: tsa.asynchronous_rms,
                indicators: INDICATORS.iter().zip(v).map(|(n, value)| IndicatorValue { indicator: (*n).into(), value }).collect(),
                exceeded: exceeded.clone(),
                verdict: if exceeded.is_empty() { "healthy".into() } else { "alarm".into() },
                tsa: tsa.average.clone(),
                difference: cm::difference(&tsa.average, meshing),
                kurtogram: Kurtogram {
                    frame_lengths: kg.frames.clone(),
                    spectral_kurtosis: kg.sk.clone(),
                    best_frame_length: kg.frames.get(kg.best.0).copied().unwrap_or(0),
                    best_sk: kg.sk.get(kg.best.0).and_then(|r| r.get(kg.best.1)).copied().unwrap_or(0.0),
                },
                envelope_band_hz: [band.0, band.1],
                envelope_frequencies_hz: ef,
                envelope_amplitude: ea,
                sample_rate_hz: fs,
            });
        }
        Ok(Results {
            channel: self.channel.value.clone(),
            average: who.name(),
            mesh_cycles_per_rev: mesh,
            samples_per_rev: per_rev,
            shaft_orders: meshing.shaft,
            threshold_sigma: sigma,
            baseline: self.baseline.value.clone(),
            blocks,
            block_revolutions: block_revs,
            thresholds,
            fault_frequencies: freqs,
            recordings: out,
        })
    }
}

/// The mean carrier speed from the tacho, rpm.
fn speed_rpm(s: &Spec, r: &Recording) -> f64 {
    let Some(x) = r.channel(&s.tacho.channel.value) else { return 0.0 };
    let (p, ppr, _) = s.tacho.pulses(x, r.sample_rate_hz);
    match (p.first(), p.last()) {
        (Some(a), Some(b)) if b > a => (p.len() - 1) as f64 / ppr as f64 / (b - a) * 60.0,
        _ => 0.0,
    }
}

/// Condition of the gear in each recording.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The channel.
    pub channel: String,
    /// The averaged member.
    pub average: String,
    /// Mesh cycles a revolution of the average (the member's teeth).
    pub mesh_cycles_per_rev: usize,
    /// Samples a revolution of the average.
    pub samples_per_rev: usize,
    /// Shaft orders counted as regular.
    pub shaft_orders: usize,
    /// The thresholds' number of standard deviations.
    pub threshold_sigma: f64,
    /// The baseline recordings.
    pub baseline: Vec<String>,
    /// Blocks of each baseline recording.
    pub blocks: usize,
    /// Revolutions of each block.
    pub block_revolutions: usize,
    /// The thresholds.
    pub thresholds: Vec<Threshold>,
    /// The gear's characteristic frequencies at the first recording's speed.
    pub fault_frequencies: Vec<FaultFrequency>,
    /// Each recording.
    pub recordings: Vec<RecordingResult>,
}

/// One indicator's threshold.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Threshold {
    /// The indicator.
    pub indicator: String,
    /// Mean over the baseline's blocks.
    pub baseline_mean: f64,
    /// Standard deviation over them.
    pub baseline_sd: f64,
    /// Mean + k·σ.
    pub threshold: f64,
}

/// One indicator's value.
#[derive(Debug, Serialize, JsonSchema)]
pub struct IndicatorValue {
    /// The indicator.
    pub indicator: String,
    /// Its value.
    pub value: f64,
}

/// A kurtogram.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Kurtogram {
    /// Frame lengths, samples.
    pub frame_lengths: Vec<usize>,
    /// spectral_kurtosis[level][bin], bins k·fs/N_w.
    pub spectral_kurtosis: Vec<Vec<f64>>,
    /// The frame length of the maximum.
    pub best_frame_length: usize,
    /// The maximum.
    pub best_sk: f64,
}

/// One recording's condition.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RecordingResult {
    /// The recording.
    pub recording: String,
    /// Mean carrier speed from the tacho, rpm.
    pub carrier_rpm: f64,
    /// Revolutions averaged (the figure's average).
    pub revolutions: usize,
    /// Blocks of `block_revolutions` whose indicators are averaged.
    pub blocks: usize,
    /// Effective number of averages.
    pub effective_averages: f64,
    /// The reduction of asynchronous noise power, 10·log10 of the averages, dB.
    pub noise_reduction_db: f64,
    /// RMS of the asynchronous part in one revolution.
    pub asynchronous_rms: f64,
    /// The indicators.
    pub indicators: Vec<IndicatorValue>,
    /// The indicators above their thresholds.
    pub exceeded: Vec<String>,
    /// `healthy` or `alarm` (some indicator above its threshold).
    pub verdict: String,
    /// The average, one revolution.
    pub tsa: Vec<f64>,
    /// Its difference signal.
    pub difference: Vec<f64>,
    /// The kurtogram of the raw channel.
    pub kurtogram: Kurtogram,
    /// The envelope's band, Hz.
    pub envelope_band_hz: [f64; 2],
    /// Envelope spectrum frequencies, Hz.
    pub envelope_frequencies_hz: Vec<f64>,
    /// Envelope spectrum amplitudes, channel unit.
    pub envelope_amplitude: Vec<f64>,
    /// The recording's sample rate, Hz.
    pub sample_rate_hz: f64,
}

/// The text, the tables and the figures.
#[allow(clippy::too_many_lines)] // new in #37: to be split as #34 item 7 asks
pub fn present(r: &Results) -> Vec<Block> {
    let mut blocks = vec![Block::Text(format!(
        "Time-synchronous average of the {} over its revolutions{} ({} samples a revolution, {} mesh cycles), from the carrier tacho with the ring fixed. Regular signal: shaft orders 1–{}, the mesh harmonics and their first-order sidebands; the difference signal is the average less the regular signal, the residual less shaft orders and mesh harmonics only. Indicators are taken from averages of {} revolutions each (a recording's value is the mean over its blocks), since the noise left in an average changes them; thresholds are the mean + {}σ of the indicators of {} such blocks of each baseline recording ({}); NA4 and NB4 are normalised by the baseline's variances. Envelope spectra of the raw channel `{}` in the band of the kurtogram's maximum (spectral kurtosis over Hann frames of 2⁴–2¹⁰ samples).",
        r.average,
        if r.average == "sun" { " relative to the carrier" } else { "" },
        r.samples_per_rev,
        r.mesh_cycles_per_rev,
        r.shaft_orders,
        r.block_revolutions,
        num::short(r.threshold_sigma),
        r.blocks,
        r.baseline.join(", "),
        r.channel
    ))];
    blocks.push(Block::Table(Table::new(
        "Verdict of each recording: the averaged revolutions, the noise reduction of the average (10·log₁₀ of the effective number of averages) and the indicators above their thresholds",
        vec!["Recording".into(), "Carrier (rpm)".into(), "Revolutions".into(), Column::keyed("Noise reduction (dB)", "noise_reduction_db"), Column::split("Envelope band (Hz)", &["band_from_hz", "band_to_hz"]), "Verdict".into(), Column::keyed("Indicators above threshold", "indicators_above")],
        r.recordings
            .iter()
            .map(|x| vec![Cell::text(x.recording.clone()), Cell::fixed(x.carrier_rpm, 1), Cell::int(x.revolutions), Cell::fixed(x.noise_reduction_db, 1), Cell::values(&x.envelope_band_hz, format!("{}–{}", num::short(x.envelope_band_hz[0]), num::short(x.envelope_band_hz[1]))), Cell::text(x.verdict.clone()), Cell::text(if x.exceeded.is_empty() { "none".to_string() } else { format!("{} of {}", x.exceeded.len(), INDICATORS.len()) })])
            .collect(),
    )));
    let mut rows = Vec::new();
    for (i, th) in r.thresholds.iter().enumerate() {
        for x in &r.recordings {
            let v = x.indicators[i].value;
            rows.push(vec![Cell::text(th.indicator.clone()), Cell::text(x.recording.clone()), Cell::num(v, num::sig(v, 4)), Cell::num(th.threshold, num::sig(th.threshold, 4)), Cell::text(if v > th.threshold { "above" } else { "below" })]);
        }
    }
    blocks.push(Block::Table(Table::new(
        "Condition indicators of each recording against the baseline's thresholds (mean + kσ of its blocks)",
        vec!["Indicator".into(), "Recording".into(), "Value".into(), "Threshold".into(), "Against threshold".into()],
        rows,
    )));
    blocks.push(Block::Table(Table::new(
        "The gear's characteristic frequencies at the first recording's speed (ring fixed)",
        vec!["Frequency".into(), "Symbol".into(), Column::keyed("Hz", "frequency_hz"), "Carrier orders".into()],
        r.fault_frequencies.iter().map(|f| vec![Cell::text(f.name.clone()), Cell::text(f.symbol.clone()), Cell::num(f.frequency_hz, num::sig(f.frequency_hz, 5)), Cell::num(f.carrier_order, num::sig(f.carrier_order, 5))]).collect(),
    )));
    let z = r.mesh_cycles_per_rev as f64;
    let tsa_plots = r
        .recordings
        .iter()
        .map(|x| {
            let n = x.tsa.len().max(1) as f64;
            let pts = |v: &[f64]| v.iter().enumerate().map(|(j, y)| (z * j as f64 / n, *y)).collect();
            let mut p = XyPlot::new(format!("{}: {} average", x.recording, r.average), "Angle (mesh cycles = teeth)", format!("{} (m/s²)", r.channel), vec![Series { name: "average".into(), colour: 0, points: pts(&x.tsa), style: Style::Line }, Series { name: "difference signal".into(), colour: 1, points: pts(&x.difference), style: Style::Line }]);
            p.x_range = Some((0.0, z));
            Plot::Xy(p)
        })
        .collect();
    blocks.push(Block::Figures { caption: format!("Time-synchronous averages of the {} over one revolution and their difference signals: a local tooth fault shows as an impulse each time a planet meets the faulty tooth", r.average), plots: tsa_plots });
    let trend = XyPlot {
        x_integer: true,
        y_log: true,
        ..XyPlot::new(
            "Indicators over the recordings",
            "Recording (in the order given)",
            "Indicator / threshold (–)",
            ["FM4", "M6A", "NA4", "NB4", "ER", "crest factor"]
                .iter()
                .enumerate()
                .filter_map(|(c, name)| {
                    let i = INDICATORS.iter().position(|n| n == name)?;
                    let th = r.thresholds[i].threshold;
                    (th > 0.0).then(|| Series { name: (*name).into(), colour: c, points: r.recordings.iter().enumerate().map(|(k, x)| ((k + 1) as f64, x.indicators[i].value / th)).filter(|p| p.1 > 0.0).collect(), style: Style::LinePoints })
                })
                .collect(),
        )
    };
    blocks.push(Block::Figures { caption: format!("Trend of the indicators over the recordings ({}), each over its threshold on a log scale: above 1 is an alarm", r.recordings.iter().map(|x| x.recording.as_str()).collect::<Vec<_>>().join(", ")), plots: vec![Plot::Xy(trend)] });
    let kg_plots = r
        .recordings
        .iter()
        .filter_map(|x| {
            let k = &x.kurtogram;
            let finest = *k.frame_lengths.last()?;
            let cols = finest / 2 + 1;
            let fs = x.sample_rate_hz;
            let xs: Vec<f64> = (0..cols).map(|c| c as f64 * fs / finest as f64).collect();
            let ys: Vec<f64> = k.frame_lengths.iter().map(|n| (*n as f64).log2()).collect();
            let values: Vec<Vec<f64>> = k
                .frame_lengths
                .iter()
                .zip(&k.spectral_kurtosis)
                .map(|(n, row)| xs.iter().map(|f| row[((f * *n as f64 / fs).round() as usize).min(row.len() - 1)]).collect())
                .collect();
            let top = values.iter().flatten().copied().fold(0.0f64, f64::max).max(1e-3);
            let mut p = XyPlot::new(format!("{}: kurtogram", x.recording), "Frequency (Hz)", "Frame length (log₂ samples)", vec![]);
            let (y0, y1) = (ys.first().copied().unwrap_or(0.0) - 0.5, ys.last().copied().unwrap_or(1.0) + 0.5);
            p.x_range = Some((0.0, fs / 2.0));
            p.y_range = Some((y0, y1));
            p.raster = Some(Box::new(Raster { label: "Spectral kurtosis (–)".into(), x: xs, y: ys, values, range: (0.0, top) }));
            p.legend = false;
            Some(Plot::Xy(p))
        })
        .collect();
    blocks.push(Block::Figures { caption: "Kurtograms of the raw channel: the spectral kurtosis over frequency and frame length; the envelope's band is taken at the maximum".into(), plots: kg_plots });
    let markers: Vec<(f64, String)> = r.fault_frequencies.iter().filter(|f| f.name.contains("fault") && !f.name.contains("both")).map(|f| (f.frequency_hz, f.symbol.clone())).collect();
    let env_plots = r
        .recordings
        .iter()
        .map(|x| {
            let mut p = XyPlot::new(format!("{}: envelope spectrum", x.recording), "Frequency (Hz)", format!("Envelope amplitude (m/s²), band {}–{} Hz", num::short(x.envelope_band_hz[0]), num::short(x.envelope_band_hz[1])), vec![Series { name: "envelope".into(), colour: 0, points: x.envelope_frequencies_hz.iter().copied().zip(x.envelope_amplitude.iter().copied()).skip(1).collect(), style: Style::Line }]);
            p.markers = markers.clone();
            p.legend = false;
            Plot::Xy(p)
        })
        .collect();
    blocks.push(Block::Figures { caption: "Envelope spectra with the local-fault frequencies marked (N·f_sr: a sun tooth, f_pr: a planet tooth, N·f_c: a ring tooth)".into(), plots: env_plots });
    blocks
}
