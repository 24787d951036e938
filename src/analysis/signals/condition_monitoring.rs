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

use super::common::{check_recordings, check_same_condition, check_synchronous, Tacho};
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
            .filter(|r| self.baseline.value.contains(&r.id) || self.recordings.value.contains(&r.id))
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
        let mut speeds = Vec::new();
        for (r, is_base) in recs.iter().map(|r| (*r, false)).chain(base.iter().map(|r| (*r, true))) {
            let field = if is_base { &self.baseline } else { &self.recordings };
            let need = if is_base { MIN_BLOCK_REVS * blocks as f64 + 1.0 } else { 3.0 };
            let revs = check_synchronous(ctx, r, &self.channel, &self.tacho, ratio)?;
            if revs < need {
                let blocks = if is_base { format!(" ({blocks} blocks of {MIN_BLOCK_REVS})") } else { String::new() };
                let msg = format!("recording `{}` holds {revs:.1} revolutions of the {}; the average needs at least {need:.0}{blocks}", r.id, who.name());
                return Err(ctx.error(field, if is_base { "baseline" } else { "recordings" }, msg, Some("record longer, or check the tacho's `pulses_per_rev`".into())));
            }
            speeds.push((r, is_base, self.tacho.mean_rpm(r.channel(&self.tacho.channel.value).unwrap_or(&[]), r.sample_rate_hz)));
        }
        check_same_condition(ctx, &self.recordings, &speeds)?;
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

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let Plant::Gear(g) = ctx.plant else { return Err(Error::Internal("no gear".into())) };
        let s = self.setup(g)?;
        let bar = ctx.bar(self.baseline.value.len() * s.blocks + self.recordings.value.len() * 3, "condition monitoring");
        let (base, block_revs, base_blocks) = self.baseline(ctx, &s, &bar)?;
        let thresholds = thresholds(&base_blocks, s.sigma);
        let mut out = Vec::new();
        let mut blocks: Vec<(String, Vec<[f64; 12]>)> = Vec::new();
        for id in &self.recordings.value {
            let (res, parts) = self.judge(find(ctx, id)?, &s, base, block_revs, &thresholds, &bar)?;
            out.push(res);
            blocks.push((id.clone(), parts));
        }
        let freqs = fault_frequencies(s.teeth, s.planets, out.first().map_or(0.0, |x| x.carrier_rpm));
        Ok(Results {
            channel: self.channel.value.clone(),
            average: s.who.name(),
            mesh_cycles_per_rev: s.meshing.mesh,
            samples_per_rev: s.per_rev,
            shaft_orders: s.meshing.shaft,
            threshold_sigma: s.sigma,
            baseline: self.baseline.value.clone(),
            blocks: s.blocks,
            block_revolutions: block_revs,
            coverage: coverage(&s, self.window_deg.as_ref().map(|w| w.value)),
            indicator_pca: indicator_pca(&self.baseline.value, &base_blocks, s.blocks, &blocks, &thresholds)?,
            sidebands: sidebands(&s),
            thresholds,
            fault_frequencies: freqs,
            recordings: out,
        })
    }
}

/// What every average of an analysis shares.
struct Setup {
    who: Averaged,
    teeth: crate::model::Teeth,
    planets: usize,
    ratio: f64,
    meshing: Meshing,
    per_rev: usize,
    blocks: usize,
    sigma: f64,
    /// A planet's window: the sensor's angle and the window's width, rad, and the planets' angles.
    window: Option<(f64, f64, Vec<f64>)>,
}

fn find<'a>(ctx: &RunCtx<'a>, id: &str) -> Result<&'a Recording> {
    ctx.recordings.iter().find(|r| r.id == id).ok_or_else(|| Error::Internal(format!("recording `{id}` vanished")))
}

impl Spec {
    fn setup(&self, g: &crate::model::GearParams) -> Result<Setup> {
        let teeth = g.teeth.ok_or_else(|| Error::Internal("no teeth".into()))?;
        let planets = g.planet_count();
        let who = self.averaged(planets).map_err(Error::Internal)?;
        let (ratio, mesh) = self.member(g, who);
        let window = matches!(who, Averaged::Planet(_)).then(|| {
            let phi = self.sensor_angle_deg.as_ref().map_or(0.0, |a| a.value).to_radians();
            let width = self.window_deg.as_ref().map_or(360.0 / planets as f64, |w| w.value).to_radians();
            (phi, width, g.planet_angles_deg().iter().map(|a| a.to_radians()).collect())
        });
        Ok(Setup {
            who,
            teeth,
            planets,
            ratio,
            meshing: Meshing { mesh, shaft: self.shaft_orders.as_ref().map_or(2, |s| s.value) },
            per_rev: self.per_rev(mesh),
            blocks: self.blocks.as_ref().map_or(4, |b| b.value),
            sigma: self.threshold_sigma.as_ref().map_or(3.0, |k| k.value),
            window,
        })
    }

    fn angle_of(&self, r: &Recording) -> Result<Angle> {
        let tacho = r.channel(&self.tacho.channel.value).ok_or_else(|| Error::Internal("no tacho".into()))?;
        let (pulses, ppr, _) = self.tacho.pulses(tacho, r.sample_rate_hz);
        Angle::new(&pulses, ppr).ok_or_else(|| Error::InsufficientData(format!("recording `{}`: the tacho has fewer than 3 increasing pulses", r.id)))
    }

    /// The average of the member's revolutions `revs` of `r`.
    fn average(&self, s: &Setup, r: &Recording, angle: &Angle, revs: std::ops::Range<usize>) -> Result<cm::Tsa> {
        let x = r.channel(&self.channel.value).ok_or_else(|| Error::Internal("no channel".into()))?;
        let weight = |tacho_rev: f64| match (&s.window, s.who) {
            (Some((phi, width, psi)), Averaged::Planet(n)) => {
                crate::model::simulate::sensors::window(std::f64::consts::TAU * tacho_rev + psi[n - 1] - phi, *width)
            }
            _ => 1.0,
        };
        cm::tsa(x, r.sample_rate_hz, &MemberAngle { tacho: angle, ratio: s.ratio }, s.per_rev, &weight, revs)
            .ok_or_else(|| Error::InsufficientData(format!("recording `{}`: fewer than two revolutions of the {} to average", r.id, s.who.name())))
    }

    /// The baseline: the blocks' variances normalise NA4 and NB4, their indicators give the spread.
    fn baseline(&self, ctx: &RunCtx, s: &Setup, bar: &crate::progress::Progress) -> Result<(Baseline, usize, Vec<[f64; 12]>)> {
        let angles: Vec<(&Recording, Angle)> =
            self.baseline.value.iter().map(|id| find(ctx, id).and_then(|r| Ok((r, self.angle_of(r)?)))).collect::<Result<_>>()?;
        let shortest = angles.iter().map(|(_, a)| MemberAngle { tacho: a, ratio: s.ratio }.revolutions()).min().unwrap_or(0);
        let block_revs = self.block_revolutions.as_ref().map_or(shortest / s.blocks, |b| b.value).max(2);
        let mut averages = Vec::new();
        for (r, a) in &angles {
            for b in 0..s.blocks {
                averages.push(self.average(s, r, a, b * block_revs..(b + 1) * block_revs)?.average);
                bar.tick();
            }
        }
        let nb = averages.len().max(1) as f64;
        let parts: Vec<Baseline> = averages.iter().map(|x| cm::baseline_of(x, s.meshing)).collect();
        let base = Baseline {
            residual_variance: parts.iter().map(|b| b.residual_variance).sum::<f64>() / nb,
            envelope_variance: parts.iter().map(|b| b.envelope_variance).sum::<f64>() / nb,
        };
        let values = averages.iter().map(|x| values(&cm::indicators(x, s.meshing, base))).collect();
        Ok((base, block_revs, values))
    }

    /// One recording: its average over every revolution (the figure's), its indicators (the mean over
    /// blocks of the baseline's length), the verdict, the kurtogram and the envelope spectrum.
    fn judge(
        &self,
        r: &Recording,
        s: &Setup,
        base: Baseline,
        block_revs: usize,
        thresholds: &[Threshold],
        bar: &crate::progress::Progress,
    ) -> Result<(RecordingResult, Vec<[f64; 12]>)> {
        let angle = self.angle_of(r)?;
        let tsa = self.average(s, r, &angle, 0..usize::MAX)?;
        bar.tick();
        let count = (MemberAngle { tacho: &angle, ratio: s.ratio }.revolutions() / block_revs).max(1);
        let parts: Vec<[f64; 12]> = (0..count)
            .map(|b| Ok(values(&cm::indicators(&self.average(s, r, &angle, b * block_revs..(b + 1) * block_revs)?.average, s.meshing, base))))
            .collect::<Result<_>>()?;
        let v: Vec<f64> = (0..12).map(|i| parts.iter().map(|p| p[i]).sum::<f64>() / count as f64).collect();
        bar.tick();
        let rpm = r.channel(&self.tacho.channel.value).map_or(0.0, |x| self.tacho.mean_rpm(x, r.sample_rate_hz));
        let (kurtogram, band, (ef, ea)) = self.envelope(r, s, rpm)?;
        bar.tick();
        let exceeded: Vec<String> = (0..12).filter(|&i| v[i] > thresholds[i].threshold).map(|i| INDICATORS[i].to_string()).collect();
        let result = RecordingResult {
            recording: r.id.clone(),
            carrier_rpm: rpm,
            revolutions: tsa.revolutions,
            blocks: count,
            effective_averages: tsa.effective_averages,
            noise_reduction_db: 10.0 * tsa.effective_averages.max(1.0).log10(),
            asynchronous_rms: tsa.asynchronous_rms,
            indicators: INDICATORS.iter().zip(&v).map(|(n, value)| IndicatorValue { indicator: (*n).into(), value: *value }).collect(),
            verdict: if exceeded.is_empty() { "healthy".into() } else { "alarm".into() },
            exceeded,
            difference: cm::difference(&tsa.average, s.meshing),
            order_amplitudes: cm::orders(&tsa.average).iter().map(|a| a.norm()).collect(),
            tsa: tsa.average,
            kurtogram,
            envelope_band_hz: [band.0, band.1],
            envelope_frequencies_hz: ef,
            envelope_amplitude: ea,
            sample_rate_hz: r.sample_rate_hz,
        };
        Ok((result, parts))
    }

    /// The kurtogram of the raw channel, the envelope's band and its spectrum.
    #[allow(clippy::type_complexity)]
    fn envelope(&self, r: &Recording, s: &Setup, rpm: f64) -> Result<(Kurtogram, (f64, f64), (Vec<f64>, Vec<f64>))> {
        let x = r.channel(&self.channel.value).ok_or_else(|| Error::Internal("no channel".into()))?;
        let x = &x[..x.len().min(MAX_ENVELOPE_SAMPLES)];
        let fs = r.sample_rate_hz;
        let kg = cm::kurtogram(x, LEVELS);
        let band = self.envelope_band_hz.as_ref().map_or_else(|| kg.band(fs), |b| (b.value[0], b.value[1]));
        let top_fault = fault_frequencies(s.teeth, s.planets, rpm)
            .iter()
            .filter(|f| f.name.contains("fault"))
            .map(|f| f.frequency_hz)
            .fold(0.0, f64::max);
        let fmax = self.max_envelope_hz.as_ref().map_or(4.0 * top_fault, |f| f.value).min(fs / 2.0);
        let k = Kurtogram {
            best_frame_length: kg.frames.get(kg.best.0).copied().unwrap_or(0),
            best_sk: kg.sk.get(kg.best.0).and_then(|r| r.get(kg.best.1)).copied().unwrap_or(0.0),
            best_frequency_hz: kg.frames.get(kg.best.0).map_or(0.0, |n| kg.best.1 as f64 * fs / *n as f64),
            frame_lengths: kg.frames,
            spectral_kurtosis: kg.sk,
        };
        Ok((k, band, cm::envelope_spectrum(x, fs, band, fmax)))
    }
}

/// Each indicator's mean + k·σ over the baseline's blocks.
fn thresholds(blocks: &[[f64; 12]], sigma: f64) -> Vec<Threshold> {
    (0..12)
        .map(|i| {
            let (mean, sd) = cm::mean_sd(&blocks.iter().map(|b| b[i]).collect::<Vec<_>>());
            Threshold { indicator: INDICATORS[i].into(), baseline_mean: mean, baseline_sd: sd, threshold: mean + sigma * sd }
        })
        .collect()
}

/// Principal components of the blocks' indicators, each standardised by the baseline's mean and σ and
/// compressed by asinh (so that one gross fault does not hide the others; linear within ±1σ,
/// logarithmic beyond): the share of the variance of the first two and every block's scores on them.
fn indicator_pca(
    baseline: &[String],
    base_blocks: &[[f64; 12]],
    per_baseline: usize,
    judged: &[(String, Vec<[f64; 12]>)],
    th: &[Threshold],
) -> Result<IndicatorPca> {
    let mut rows: Vec<(String, Vec<f64>)> = Vec::new();
    for (k, b) in base_blocks.iter().enumerate() {
        rows.push((baseline[k / per_baseline.max(1)].clone(), b.to_vec()));
    }
    for (id, parts) in judged {
        if !baseline.contains(id) {
            rows.extend(parts.iter().map(|p| (id.clone(), p.to_vec())));
        }
    }
    let (mean, sd): (Vec<f64>, Vec<f64>) = th.iter().map(|t| (t.baseline_mean, t.baseline_sd)).unzip();
    let z: Vec<Vec<f64>> = rows.iter().map(|(_, v)| cm::standardise_asinh(v, &mean, &sd)).collect();
    let (explained, scores) = cm::principal_components(&z)?;
    Ok(IndicatorPca {
        explained: explained.into_iter().take(2).collect(),
        scores: rows.iter().zip(scores).map(|((id, _), s)| PcaScore { recording: id.clone(), pc1: s[0], pc2: s[1] }).collect(),
    })
}

/// Which teeth a planet's windowed average covers ([`crate::model::kinematics::planet_coverage`]).
fn coverage(s: &Setup, window_deg: Option<f64>) -> Option<Coverage> {
    let Averaged::Planet(_) = s.who else { return None };
    let width = window_deg.unwrap_or(360.0 / s.planets as f64);
    let (centre, swept, every) = crate::model::kinematics::planet_coverage(s.teeth, width);
    Some(Coverage { teeth_at_window_centre: centre, teeth_swept_per_pass: swept, every_tooth: every })
}

/// The carrier orders about the first two mesh harmonics, and whether a fixed sensor sees them from a
/// healthy gear with equally spaced planets; `None` where the planets are not.
fn sidebands(s: &Setup) -> Vec<Sideband> {
    let lines = crate::model::kinematics::fixed_sensor_lines(s.teeth.ring, s.planets, 2);
    lines.into_iter().map(|(p, q, order, healthy)| Sideband { mesh_harmonic: p, offset: q, carrier_order: order, healthy }).collect()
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
    /// A planet's average: which of its teeth it covers.
    pub coverage: Option<Coverage>,
    /// Principal components of the blocks' standardised indicators.
    pub indicator_pca: IndicatorPca,
    /// The lines about the mesh harmonics a healthy gear shows at a fixed sensor.
    pub sidebands: Vec<Sideband>,
    /// The gear's characteristic frequencies at the first recording's speed.
    pub fault_frequencies: Vec<FaultFrequency>,
    /// Each recording.
    pub recordings: Vec<RecordingResult>,
}

/// Which teeth a planet's windowed average covers.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Coverage {
    /// Teeth met at the window's centre, Z_p / gcd(Z_r, Z_p).
    pub teeth_at_window_centre: usize,
    /// Teeth swept through the mesh while the planet is in the window, Z_r·W/2π.
    pub teeth_swept_per_pass: f64,
    /// Whether the passes cover every tooth.
    pub every_tooth: bool,
}

/// The PCA of the indicators.
#[derive(Debug, Serialize, JsonSchema)]
pub struct IndicatorPca {
    /// The share of the variance of PC1 and PC2.
    pub explained: Vec<f64>,
    /// Every block's scores.
    pub scores: Vec<PcaScore>,
}

/// One block's principal-component scores.
#[derive(Debug, Serialize, JsonSchema)]
pub struct PcaScore {
    /// Its recording.
    pub recording: String,
    /// Score on PC1.
    pub pc1: f64,
    /// Score on PC2.
    pub pc2: f64,
}

/// A line about a mesh harmonic at a fixed sensor.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Sideband {
    /// The mesh harmonic p.
    pub mesh_harmonic: u32,
    /// The offset q in carrier orders.
    pub offset: i64,
    /// The carrier order p·Z_r + q.
    pub carrier_order: i64,
    /// Whether a healthy gear with equally spaced planets shows it ((p·Z_r + q)/N whole).
    pub healthy: bool,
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
    /// Where it is, Hz.
    pub best_frequency_hz: f64,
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
    /// The amplitudes of its orders 0…N/2 (the order spectrum).
    pub order_amplitudes: Vec<f64>,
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
pub fn present(r: &Results) -> Vec<Block> {
    let mut blocks = vec![Block::Text(method_text(r))];
    blocks.extend(tables(r));
    blocks.push(tsa_figure(r));
    blocks.push(order_figure(r));
    blocks.push(trend_figure(r));
    blocks.push(pca_figure(r));
    blocks.push(kurtogram_figure(r));
    blocks.push(envelope_figure(r));
    blocks
}

fn method_text(r: &Results) -> String {
    let cover = r.coverage.as_ref().map_or(String::new(), |c| {
        format!(
            " The planet's tooth at the window's centre steps by Z_r teeth each carrier revolution and so lands on {} of its teeth; the window sweeps {} teeth through the mesh on each pass, {}.",
            c.teeth_at_window_centre,
            num::sig(c.teeth_swept_per_pass, 3),
            if c.every_tooth { "so every tooth is averaged" } else { "so some teeth are never averaged: widen the window" }
        )
    });
    format!(
        "Time-synchronous average of the {} over its revolutions{} ({} samples a revolution, {} mesh cycles), from the carrier tacho with the ring fixed.{} Regular signal: shaft orders 1–{}, the mesh harmonics and their first-order sidebands; the difference signal is the average less the regular signal, the residual less shaft orders and mesh harmonics only. Indicators are taken from averages of {} revolutions each (a recording's value is the mean over its blocks), since the noise left in an average changes them; thresholds are the mean + {}σ of the indicators of {} such blocks of each baseline recording ({}); NA4 and NB4 are normalised by the baseline's variances. Envelope spectra of the raw channel `{}` in the band of the kurtogram's maximum (spectral kurtosis over Hann frames of 2⁴–2¹⁰ samples).",
        r.average,
        if r.average == "sun" { " relative to the carrier" } else { "" },
        r.samples_per_rev,
        r.mesh_cycles_per_rev,
        cover,
        r.shaft_orders,
        r.block_revolutions,
        num::short(r.threshold_sigma),
        r.blocks,
        r.baseline.join(", "),
        r.channel
    )
}

fn tables(r: &Results) -> Vec<Block> {
    let verdicts = Table::new(
        "Verdict of each recording: the averaged revolutions, the noise reduction of the average (10·log₁₀ of the effective number of averages) and how many indicators are above their thresholds (results.json lists them)",
        vec!["Recording".into(), "Carrier (rpm)".into(), "Revolutions".into(), Column::keyed("Noise reduction (dB)", "noise_reduction_db"), Column::split("Envelope band (Hz)", &["band_from_hz", "band_to_hz"]), "Verdict".into(), Column::keyed("Indicators above threshold", "indicators_above")],
        r.recordings
            .iter()
            .map(|x| vec![Cell::text(x.recording.clone()), Cell::fixed(x.carrier_rpm, 1), Cell::int(x.revolutions), Cell::fixed(x.noise_reduction_db, 1), Cell::values(&x.envelope_band_hz, format!("{}–{}", num::short(x.envelope_band_hz[0]), num::short(x.envelope_band_hz[1]))), Cell::text(x.verdict.clone()), Cell::text(if x.exceeded.is_empty() { "none".to_string() } else { format!("{} of {}", x.exceeded.len(), INDICATORS.len()) })])
            .collect(),
    );
    let mut rows = Vec::new();
    for (i, th) in r.thresholds.iter().enumerate() {
        for x in &r.recordings {
            let v = x.indicators[i].value;
            rows.push(vec![Cell::text(th.indicator.clone()), Cell::text(x.recording.clone()), Cell::num(v, num::sig(v, 4)), Cell::num(th.threshold, num::sig(th.threshold, 4)), Cell::text(if v > th.threshold { "above" } else { "below" })]);
        }
    }
    let indicators = Table::new(
        "Condition indicators of each recording against the baseline's thresholds (mean + kσ of its blocks)",
        vec!["Indicator".into(), "Recording".into(), "Value".into(), "Threshold".into(), "Against threshold".into()],
        rows,
    );
    let freqs = Table::new(
        "The gear's characteristic frequencies at the first recording's speed (ring fixed)",
        vec!["Frequency".into(), "Symbol".into(), Column::keyed("Hz", "frequency_hz"), "Carrier orders".into()],
        r.fault_frequencies.iter().map(|f| vec![Cell::text(f.name.clone()), Cell::text(f.symbol.clone()), Cell::num(f.frequency_hz, num::sig(f.frequency_hz, 5)), Cell::num(f.carrier_order, num::sig(f.carrier_order, 5))]).collect(),
    );
    let sidebands = Table::new(
        "Lines about the mesh harmonics at a fixed ring sensor (McFadden & Smith 1985): with equally spaced, identical planets a healthy gear shows carrier order p·Z_r + q only where it is a multiple of the planet count; a local fault fills in the others",
        vec![Column::keyed("Mesh harmonic p", "mesh_harmonic"), Column::keyed("Offset q", "offset"), Column::keyed("Carrier order", "carrier_order"), Column::keyed("Healthy gear shows it", "healthy")],
        r.sidebands.iter().map(|b| vec![Cell::int(b.mesh_harmonic as usize), Cell::num(b.offset as f64, format!("{:+}", b.offset)), Cell::num(b.carrier_order as f64, b.carrier_order.to_string()), Cell::text(if b.healthy { "yes" } else { "no" })]).collect(),
    );
    vec![Block::Table(verdicts), Block::Table(indicators), Block::Table(freqs), Block::Table(sidebands)]
}

fn tsa_figure(r: &Results) -> Block {
    let z = r.mesh_cycles_per_rev as f64;
    let plots = r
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
    Block::Figures { caption: format!("Time-synchronous averages of the {} over one revolution and their difference signals: a local tooth fault shows as an impulse each time a planet meets the faulty tooth", r.average), plots }
}

fn order_figure(r: &Results) -> Block {
    let z = r.mesh_cycles_per_rev;
    let top = (2 * z + z / 2).max(8);
    let series = r
        .recordings
        .iter()
        .enumerate()
        .map(|(c, x)| Series { name: x.recording.clone(), colour: c, points: x.order_amplitudes.iter().enumerate().skip(1).take(top).map(|(k, a)| (k as f64, *a)).filter(|p| p.1 > 0.0).collect(), style: Style::Line })
        .collect();
    let mut p = XyPlot::new(format!("Order spectra of the {} averages", r.average), format!("Order (per {} revolution)", r.average), format!("{} amplitude (m/s²)", r.channel), series);
    p.y_log = true;
    p.markers = (1..=2).map(|h| ((h * z) as f64, if h == 1 { "mesh".to_string() } else { format!("{h}× mesh") })).collect();
    Block::Figures { caption: format!("Order spectra of the averages: the mesh harmonics (orders {z}, {}) and, with a local fault, the sidebands and low orders it fills in", 2 * z), plots: vec![Plot::Xy(p)] }
}

fn trend_figure(r: &Results) -> Block {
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
    Block::Figures { caption: format!("Trend of the indicators over the recordings ({}), each over its threshold on a log scale: above 1 is an alarm", r.recordings.iter().map(|x| x.recording.as_str()).collect::<Vec<_>>().join(", ")), plots: vec![Plot::Xy(trend)] }
}

fn pca_figure(r: &Results) -> Block {
    let mut ids: Vec<&str> = Vec::new();
    for s in &r.indicator_pca.scores {
        if !ids.contains(&s.recording.as_str()) {
            ids.push(&s.recording);
        }
    }
    let series = ids
        .iter()
        .enumerate()
        .map(|(c, id)| Series { name: (*id).into(), colour: c, points: r.indicator_pca.scores.iter().filter(|s| s.recording == *id).map(|s| (s.pc1, s.pc2)).collect(), style: Style::Points })
        .collect();
    let share = |k: usize| r.indicator_pca.explained.get(k).map_or(0.0, |v| 100.0 * v);
    let p = XyPlot::new("Indicators in principal components", format!("PC1, {:.0} % of the variance (–)", share(0)), format!("PC2, {:.0} % (–)", share(1)), series);
    Block::Figures { caption: format!("Principal components of the twelve indicators of every block of {} revolutions, each standardised by the baseline's mean and σ and compressed by asinh (linear within ±1σ, logarithmic beyond): the healthy blocks gather together and each fault stands apart from them", r.block_revolutions), plots: vec![Plot::Xy(p)] }
}

fn kurtogram_figure(r: &Results) -> Block {
    let plots = r
        .recordings
        .iter()
        .filter_map(|x| {
            let k = &x.kurtogram;
            let fs = x.sample_rate_hz;
            let (xs, values) = cm::kurtogram_grid(&k.frame_lengths, &k.spectral_kurtosis, fs)?;
            let ys: Vec<f64> = k.frame_lengths.iter().map(|n| (*n as f64).log2()).collect();
            let top = values.iter().flatten().copied().fold(0.0f64, f64::max).max(1e-3);
            let best = (k.best_frequency_hz, (k.best_frame_length.max(1) as f64).log2());
            let mut p = XyPlot::new(format!("{}: kurtogram", x.recording), "Frequency (Hz)", "Frame length (log₂ samples)", vec![Series { name: format!("maximum, SK {}", num::sig(k.best_sk, 3)), colour: 3, points: vec![best], style: Style::Hollow }]);
            let (y0, y1) = (ys.first().copied().unwrap_or(0.0) - 0.5, ys.last().copied().unwrap_or(1.0) + 0.5);
            p.x_range = Some((0.0, fs / 2.0));
            p.y_range = Some((y0, y1));
            p.raster = Some(Box::new(Raster { label: "Spectral kurtosis (–)".into(), x: xs, y: ys, values, range: (0.0, top) }));
            Some(Plot::Xy(p))
        })
        .collect();
    Block::Figures { caption: "Kurtograms of the raw channel: the spectral kurtosis over frequency and frame length; the envelope's band is taken at the maximum (○)".into(), plots }
}

fn envelope_figure(r: &Results) -> Block {
    let markers: Vec<(f64, String)> = r.fault_frequencies.iter().filter(|f| f.name.contains("fault") && !f.name.contains("both")).map(|f| (f.frequency_hz, f.symbol.clone())).collect();
    let plots = r
        .recordings
        .iter()
        .map(|x| {
            let mut p = XyPlot::new(format!("{}: envelope of {}–{} Hz", x.recording, num::short(x.envelope_band_hz[0]), num::short(x.envelope_band_hz[1])), "Frequency (Hz)", "Envelope amplitude (m/s²)", vec![Series { name: "envelope".into(), colour: 0, points: x.envelope_frequencies_hz.iter().copied().zip(x.envelope_amplitude.iter().copied()).skip(1).collect(), style: Style::Line }]);
            p.markers = markers.clone();
            p.legend = false;
            Plot::Xy(p)
        })
        .collect();
    Block::Figures { caption: "Envelope spectra with the local-fault frequencies marked (N·f_sr: a sun tooth, f_pr: a planet tooth, N·f_c: a ring tooth)".into(), plots }
}
