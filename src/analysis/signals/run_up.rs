//! `kind: run_up` — a run-up (or run-down) recording against the model's Campbell diagram, beyond the
//! thesis's fixed-speed recordings of chapter 6: the carrier's speed from a tacho channel (rising edges
//! through a level, the shaft angle through them by cubic Hermite interpolation), a speed–frequency colour
//! map of the short-time spectra (dB) with the tracked excitation lines and the model's natural frequencies
//! drawn over it, computed order tracking (each response resampled band-limited at equal carrier angles,
//! order spectra of blocks of whole revolutions) giving order cuts (the amplitude of each order against
//! speed), and the resonances the cuts show listed against the speeds where the model's Campbell diagram
//! has each order cross a natural frequency, with the planet-phasing rule saying which crossings the
//! transmission error excites. The ring is taken as fixed and the tacho on the carrier: the l-th mesh
//! harmonic is carrier order l·Z_r.

use crate::analysis::{Kind, Block, Cell, Column, RunCtx, Table};
use crate::error::{Error, Result};
use crate::input::{CheckCtx, S};
use crate::num;
use crate::numerics::tracking;
use crate::plot::{Mark, Plot, Raster, RefLine, Series, Style, XyPlot};
use crate::recording::Recording;
use super::common::{Tacho, TachoKind};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The highest carrier speed a speed channel may read, rpm (as for every speed of a spec).
const MAX_TACHO_RPM: f64 = 1e5;

/// `run_up` parameters.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// The recording's id.
    pub recording: S<String>,
    /// The tacho.
    pub tacho: Tacho,
    /// The response channels (default: every channel but the tacho).
    #[serde(default)]
    pub responses: Option<S<Vec<String>>>,
    /// Mesh harmonics to track (default [1]).
    #[serde(default)]
    pub mesh_harmonics: Option<S<Vec<u32>>>,
    /// Carrier orders to track besides (default none).
    #[serde(default)]
    pub carrier_orders: Option<S<Vec<f64>>>,
    /// Revolutions of the carrier in each order-tracking block (default 4: orders resolved to 1/4).
    #[serde(default)]
    pub revolutions: Option<S<usize>>,
    /// The colour map's window, s (default 0.25).
    #[serde(default)]
    pub window_s: Option<S<f64>>,
    /// The colour map's highest frequency, Hz (default: 1.1 × the highest tracked order at the top speed,
    /// at most half the sample rate).
    #[serde(default)]
    pub max_frequency_hz: Option<S<f64>>,
}

const MAX_ANGLE_SAMPLES: usize = 40_000_000;

impl Spec {
    fn recording<'a>(&self, recs: &'a [Recording]) -> Option<&'a Recording> {
        recs.iter().find(|r| r.id == self.recording.value)
    }
    fn responses(&self, rec: &Recording) -> Vec<String> {
        match &self.responses {
            Some(r) => r.value.clone(),
            None => rec.channels.iter().map(|c| c.0.clone()).filter(|c| *c != self.tacho.channel.value).collect(),
        }
    }
    /// The tracked orders: (carrier order, label, mesh harmonic if it is one).
    fn orders(&self, ring_teeth: u32) -> Vec<(f64, String, Option<u32>)> {
        let mut v: Vec<(f64, String, Option<u32>)> = self
            .mesh_harmonics
            .as_ref()
            .map_or_else(|| vec![1], |h| h.value.clone())
            .into_iter()
            .map(|h| (h as f64 * ring_teeth as f64, format!("{h}× mesh"), Some(h)))
            .collect();
        for &o in self.carrier_orders.as_ref().map_or(&[][..], |c| &c.value[..]) {
            v.push((o, format!("{}× carrier", num::short(o)), None));
        }
        v
    }
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    #[allow(clippy::too_many_lines)] // 104 lines: to be split (issue #34, item 7)
    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let g = ctx.gear()?;
        let Some(teeth) = g.teeth else {
            return Err(ctx.error(&self.recording, "recording", "a run-up is compared with the mesh orders, which need the gear's teeth", Some("add `teeth: {sun: …, planet: …, ring: …}` to `gear:`".into())));
        };
        let Some(rec) = self.recording(ctx.recordings) else {
            let have: Vec<&str> = ctx.recordings.iter().map(|r| r.id.as_str()).collect();
            return Err(ctx.error(&self.recording, "recording", format!("no recording `{}`", self.recording.value), Some(format!("recordings: {}", have.join(", ")))));
        };
        let names: Vec<&str> = rec.channels.iter().map(|c| c.0.as_str()).collect();
        let Some(x) = rec.channel(&self.tacho.channel.value) else {
            return Err(ctx.error(&self.tacho.channel, "tacho.channel", format!("recording `{}` has no channel `{}`", rec.id, self.tacho.channel.value), Some(format!("its channels: {}", names.join(", ")))));
        };
        match (self.tacho.kind(), &self.tacho.pulses_per_rev) {
            (TachoKind::Pulses, None) => return Err(ctx.error(&self.tacho.channel, "tacho.pulses_per_rev", "a pulse tacho needs its pulses per revolution", Some("or `kind: speed` for a channel in rpm".into()))),
            (TachoKind::Pulses, Some(p)) if !(1..=4096).contains(&p.value) => return Err(ctx.error(p, "tacho.pulses_per_rev", format!("must be 1 to 4096, got {}", p.value), None)),
            (TachoKind::Speed, Some(p)) => return Err(ctx.error(p, "tacho.pulses_per_rev", "a speed channel has no pulses (leave `pulses_per_rev` out)", None)),
            _ => {}
        }
        if let Some(l) = &self.tacho.level {
            if !l.value.is_finite() || self.tacho.kind() == TachoKind::Speed {
                return Err(ctx.error(l, "tacho.level", "a finite level, for a pulse tacho only", None));
            }
        }
        if self.tacho.kind() == TachoKind::Speed {
            // Read as it is before any pulse is made of it: every sample a forward speed the model can turn
            // at (so the virtual pulses, SPEED_PULSES a revolution, stay within what the samples can carry).
            let bad = x.iter().enumerate().find(|(_, v)| !(v.is_finite() && **v >= 0.0 && **v <= MAX_TACHO_RPM));
            if let Some((k, v)) = bad {
                let t = k as f64 / rec.sample_rate_hz;
                let msg = if v.is_finite() && *v < 0.0 {
                    format!("the speed channel `{}` reads {} rpm at t = {} s: the carrier turns backwards there, and a run-up is tracked in one direction", self.tacho.channel.value, num::short(*v), num::short(t))
                } else {
                    format!("the speed channel `{}` reads {} rpm at t = {} s; speeds are 0 to {MAX_TACHO_RPM} rpm", self.tacho.channel.value, num::short(*v), num::short(t))
                };
                let hint = if v.is_finite() && *v < 0.0 { "give the speed's magnitude (a run-up the other way has the same orders), or cut the recording where it reverses" } else { "check the channel's unit (rpm) and the recording" };
                return Err(ctx.error(&self.tacho.channel, "tacho.channel", msg, Some(hint.into())));
            }
        }
        let (pulses, ppr, level) = self.tacho.pulses(x, rec.sample_rate_hz);
        if pulses.len() < 3 {
            let msg = match level {
                Some(level) => format!("the tacho channel `{}` has {} pulse{} (rising through {}); a run-up needs at least 3", self.tacho.channel.value, pulses.len(), if pulses.len() == 1 { "" } else { "s" }, num::short(level)),
                None => format!("the speed channel `{}` turns the carrier by {:.3} revolutions; a run-up needs at least {:.3}", self.tacho.channel.value, pulses.len() as f64 / ppr as f64, 3.0 / ppr as f64),
            };
            return Err(ctx.error(&self.tacho.channel, "tacho.channel", msg, Some("check the channel and `tacho.level` (the signal must rise through it once a pulse), or its `kind`".into())));
        }
        let responses = self.responses(rec);
        if responses.is_empty() {
            return Err(ctx.error(&self.recording, "responses", "the recording has no channel besides the tacho", None));
        }
        for r in &responses {
            if rec.channel(r).is_none() || *r == self.tacho.channel.value {
                let msg = format!("`{r}` is not a response channel of recording `{}`", rec.id);
                let hint = Some(format!("its channels: {}", names.join(", ")));
                return Err(match &self.responses {
                    Some(list) => ctx.error(list, "responses", msg, hint),
                    None => ctx.error(&self.recording, "responses", msg, hint),
                });
            }
        }
        if let Some(h) = &self.mesh_harmonics {
            if h.value.iter().any(|&x| x == 0 || x > 20) {
                return Err(ctx.error(h, "mesh_harmonics", "harmonics are 1 to 20", None));
            }
        }
        if let Some(c) = &self.carrier_orders {
            if c.value.iter().any(|&x| !(x.is_finite() && x > 0.0 && x <= 10_000.0)) {
                return Err(ctx.error(c, "carrier_orders", "orders are positive, up to 10000", None));
            }
        }
        let orders = self.orders(teeth.ring);
        if orders.is_empty() {
            let at = self.mesh_harmonics.as_ref().map_or(&self.recording, |_| &self.recording);
            return Err(ctx.error(at, "mesh_harmonics", "no order to track", None));
        }
        if let Some(r) = &self.revolutions {
            if !(1..=64).contains(&r.value) {
                return Err(ctx.error(r, "revolutions", format!("must be 1 to 64 revolutions a block, got {}", r.value), None));
            }
        }
        // The top order must stay below half the sample rate at the top speed.
        let top_rpm = pulses.windows(2).map(|w| 60.0 / (ppr as f64 * (w[1] - w[0]))).fold(0.0, f64::max);
        let top_order = orders.iter().map(|o| o.0).fold(0.0, f64::max);
        if top_order * top_rpm / 60.0 >= 0.5 * rec.sample_rate_hz {
            return Err(ctx.error(&self.recording, "recording", format!("order {} at {:.0} rpm is {:.0} Hz, beyond half the sample rate ({} Hz)", num::short(top_order), top_rpm, top_order * top_rpm / 60.0, num::short(rec.sample_rate_hz)), None));
        }
        let revs = (pulses.len() - 1) as f64 / ppr as f64;
        let per_rev = per_rev(top_order);
        if revs * per_rev as f64 * responses.len() as f64 > MAX_ANGLE_SAMPLES as f64 {
            return Err(ctx.error(&self.recording, "recording", format!("{revs:.0} revolutions at {per_rev} samples each for {} channels exceed the {MAX_ANGLE_SAMPLES} angle samples allowed", responses.len()), None));
        }
        let block = self.revolutions.as_ref().map_or(4, |r| r.value);
        if revs < block as f64 {
            return Err(ctx.error(&self.recording, "recording", format!("the tacho spans {revs:.1} revolutions, fewer than a block of {block}"), Some("record longer or lower `revolutions`".into())));
        }
        if let Some(w) = &self.window_s {
            let dur = x.len() as f64 / rec.sample_rate_hz;
            if !(w.value.is_finite() && w.value > 0.0 && w.value * rec.sample_rate_hz >= 16.0 && w.value <= 0.5 * dur) {
                return Err(ctx.error(w, "window_s", format!("must be at least 16 samples and at most half the record ({} s)", num::short(dur)), None));
            }
        }
        if let Some(f) = &self.max_frequency_hz {
            if !(f.value.is_finite() && f.value > 0.0 && f.value <= 0.5 * rec.sample_rate_hz) {
                return Err(ctx.error(f, "max_frequency_hz", format!("must be above 0 and at most half the sample rate ({} Hz)", num::short(0.5 * rec.sample_rate_hz)), None));
            }
        }
        Ok(())
    }

    #[allow(clippy::too_many_lines)] // 150 lines: to be split (issue #34, item 7)
    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let g = ctx.gear()?;
        let teeth = g.teeth.ok_or_else(|| Error::Internal("the gear has no teeth".into()))?;
        let rec = self.recording(ctx.recordings).ok_or_else(|| Error::Internal("no recording".into()))?;
        let fs = rec.sample_rate_hz;
        let x = rec.channel(&self.tacho.channel.value).ok_or_else(|| Error::Internal("no tacho channel".into()))?;
        let (pulses, ppr, level) = self.tacho.pulses(x, fs);
        let angle = tracking::Angle::new(&pulses, ppr).ok_or_else(|| Error::InsufficientData("the tacho has fewer than 3 increasing pulses".into()))?;
        let (t0, t1) = angle.span();
        let responses = self.responses(rec);
        let orders = self.orders(teeth.ring);
        let top_order = orders.iter().map(|o| o.0).fold(0.0, f64::max);
        let per_rev = per_rev(top_order);
        let block = self.revolutions.as_ref().map_or(4, |r| r.value);
        let revs = angle.at(t1).floor() as usize;
        // Angular resampling and order spectra of every response.
        let bar = ctx.bar(responses.len(), "order tracking");
        let times: Vec<f64> = (0..revs * per_rev).map(|j| angle.time_of(j as f64 / per_rev as f64)).collect();
        let mut cuts: Vec<Vec<(f64, Vec<f64>)>> = Vec::new();
        let map_top = 1.25 * top_order;
        let mut order_power: Vec<Vec<f64>> = Vec::new();
        for r in &responses {
            let sig = rec.channel(r).unwrap_or(&[]);
            let y: Vec<f64> = times.iter().map(|&t| tracking::lanczos(sig, fs, t)).collect();
            let spectra = tracking::order_spectra(&y, per_rev, block, map_top);
            cuts.push(tracking::pick_orders(&spectra, block, &orders.iter().map(|o| o.0).collect::<Vec<_>>()));
            if order_power.is_empty() {
                order_power = spectra.iter().map(|(_, s)| s.iter().map(|a| a * a).collect()).collect();
            } else {
                for (p, (_, s)) in order_power.iter_mut().zip(&spectra) {
                    for (a, b) in p.iter_mut().zip(s) {
                        *a += b * b;
                    }
                }
            }
            bar.tick();
        }
        drop(bar);
        let centres: Vec<f64> = cuts.first().map_or(Vec::new(), |c| c.iter().map(|b| b.0).collect());
        let block_rpm: Vec<f64> = centres.iter().map(|&rv| angle.rpm(angle.time_of(rv))).collect();
        let order_cuts: Vec<OrderCut> = orders
            .iter()
            .enumerate()
            .map(|(k, (o, label, h))| {
                let per: Vec<Vec<f64>> = cuts.iter().map(|c| c.iter().map(|b| b.1[k]).collect()).collect();
                let combined: Vec<f64> = (0..centres.len()).map(|i| per.iter().map(|p| p[i] * p[i]).sum::<f64>().sqrt()).collect();
                OrderCut {
                    order: *o,
                    label: label.clone(),
                    mesh_harmonic: *h,
                    rpm: block_rpm.clone(),
                    channels: responses.iter().zip(per).map(|(c, a)| ChannelCut { channel: c.clone(), peaks: peaks(&block_rpm, &a), amplitude: a }).collect(),
                    peaks: peaks(&block_rpm, &combined),
                    combined,
                }
            })
            .collect();
        // The model's crossings in the speed range.
        let (rmin, rmax) = block_rpm.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, v| (a.0.min(*v), a.1.max(*v)));
        let modes = crate::model::modes::undamped_modes(g)?;
        let fmax_model = modes.iter().map(|m| m.frequency_hz).fold(0.0, f64::max);
        let elastic: Vec<&crate::model::modes::Mode> = modes.iter().filter(|m| m.frequency_hz > 1e-6 * fmax_model.max(1.0)).collect();
        let mut crossings = Vec::new();
        for cut in &order_cuts {
            let rule = cut.mesh_harmonic.and_then(|h| crate::model::kinematics::gear_phasing_rule(g, h));
            for (mi, m) in elastic.iter().enumerate() {
                let rpm = 60.0 * m.frequency_hz / cut.order;
                if rpm < rmin || rpm > rmax {
                    continue;
                }
                let excited = rule.as_ref().is_none_or(|r| r.excites(m.kind));
                // The nearest peak of the combined cut or of a channel's, within 5 %, and only if no other
                // crossing of the order lies nearer to it.
                let all = cut.all_peaks();
                let others: Vec<f64> = elastic.iter().map(|m| 60.0 * m.frequency_hz / cut.order).collect();
                let near = all
                    .iter()
                    .filter(|p| others.iter().all(|o| (p.1 - o).abs() >= (p.1 - rpm).abs()))
                    .min_by(|a, b| (a.1 - rpm).abs().total_cmp(&(b.1 - rpm).abs()))
                    .filter(|p| (p.1 - rpm).abs() <= 0.05 * rpm);
                crossings.push(Crossing {
                    order: cut.label.clone(),
                    mode: mi + 1,
                    mode_hz: m.frequency_hz,
                    kind: m.kind,
                    predicted_rpm: rpm,
                    excited,
                    measured_rpm: near.map(|p| p.1),
                    seen_in: near.map(|p| p.0.map_or_else(|| "all channels".to_string(), str::to_string)),
                    difference_percent: near.map(|p| 100.0 * (p.1 - rpm) / rpm),
                });
            }
        }
        // The speed–frequency map: short-time spectra, power averaged over the responses, on a uniform
        // speed grid (each row the frame nearest its speed).
        let win = self.window_s.as_ref().map_or(0.25, |w| w.value);
        let len = ((win * fs).round() as usize).max(16);
        let n = x.len();
        let hop = (len / 4).max(n / 400).max(1);
        let fmax = self.max_frequency_hz.as_ref().map_or_else(|| (1.1 * top_order * rmax.max(1.0) / 60.0).min(0.5 * fs), |f| f.value);
        let mut power: Vec<Vec<f64>> = Vec::new();
        let (mut ftimes, mut freqs) = (Vec::new(), Vec::new());
        for r in &responses {
            let (t, f, s) = tracking::stft(rec.channel(r).unwrap_or(&[]), fs, len, hop, fmax);
            if power.is_empty() {
                power = s.iter().map(|row| row.iter().map(|a| a * a).collect()).collect();
            } else {
                for (p, row) in power.iter_mut().zip(&s) {
                    for (a, b) in p.iter_mut().zip(row) {
                        *a += b * b;
                    }
                }
            }
            ftimes = t;
            freqs = f;
        }
        let frame_rpm: Vec<Option<f64>> = ftimes.iter().map(|&t| (t >= t0 && t <= t1).then(|| angle.rpm(t))).collect();
        let rows = 160usize;
        let (m_lo, m_hi) = frame_rpm.iter().flatten().fold((f64::INFINITY, f64::NEG_INFINITY), |a, v| (a.0.min(*v), a.1.max(*v)));
        // At most 400 columns: each the largest of the bins it covers (peaks stay).
        let stride = freqs.len().div_ceil(400).max(1);
        let cols: Vec<f64> = freqs.chunks(stride).map(|c| c.iter().sum::<f64>() / c.len() as f64).collect();
        let db = |p: f64| 10.0 * (p / responses.len().max(1) as f64).max(1e-30).log10();
        let mut map_rpm = Vec::new();
        let mut map_db = Vec::new();
        if m_hi > m_lo {
            for i in 0..rows {
                let want = m_lo + (m_hi - m_lo) * i as f64 / (rows - 1) as f64;
                let Some(best) = frame_rpm.iter().enumerate().filter_map(|(k, r)| r.map(|r| (k, r))).min_by(|a, b| (a.1 - want).abs().total_cmp(&(b.1 - want).abs())) else { continue };
                map_rpm.push(want);
                map_db.push(power[best.0].chunks(stride).map(|c| db(c.iter().copied().fold(0.0, f64::max))).collect());
            }
        }
        // The order map: the blocks' order spectra on a uniform speed grid, columns pooled to at most 400.
        let order_bins: Vec<f64> = order_power.first().map_or(Vec::new(), |s| (0..s.len()).map(|b| b as f64 / block as f64).collect());
        let ostride = order_bins.len().div_ceil(400).max(1);
        let ocols: Vec<f64> = order_bins.chunks(ostride).map(|c| c.iter().sum::<f64>() / c.len() as f64).collect();
        let (mut orpm, mut odb) = (Vec::new(), Vec::new());
        if rmax > rmin && !order_power.is_empty() {
            for i in 0..rows {
                let want = rmin + (rmax - rmin) * i as f64 / (rows - 1) as f64;
                let Some(best) = (0..block_rpm.len()).min_by(|&a, &b| (block_rpm[a] - want).abs().total_cmp(&(block_rpm[b] - want).abs())) else { continue };
                orpm.push(want);
                odb.push(order_power[best].chunks(ostride).map(|c| db(c.iter().copied().fold(0.0, f64::max))).collect());
            }
        }
        let r = Results {
            order_map: OrderMap { rpm: orpm, order: ocols, db: odb },
            recording: rec.id.clone(),
            tacho: TachoResult { channel: self.tacho.channel.value.clone(), kind: self.tacho.kind(), pulses_per_rev: ppr, level, pulses: pulses.len(), revolutions: revs },
            speed: Speed { time_s: pulses.iter().step_by(ppr.max(1)).copied().collect(), rpm: pulses.iter().step_by(ppr.max(1)).map(|&t| angle.rpm(t)).collect() },
            samples_per_rev: per_rev,
            block_revolutions: block,
            orders: order_cuts,
            crossings,
            map: SpeedMap { rpm: map_rpm, frequency_hz: cols, db: map_db, window_s: len as f64 / fs },
            model_hz: elastic.iter().map(|m| m.frequency_hz).collect(),
        };
        Ok(r)
    }
}

/// Samples per revolution of the angle resampling: a power of two at least 2.56 × the top order (and 64).
fn per_rev(top_order: f64) -> usize {
    ((2.56 * top_order).ceil() as usize).max(64).next_power_of_two()
}

/// Peaks of an order cut: local maxima at least 3 dB above the lowest point between them and the next
/// higher point on each side, and above 1 % of the cut's maximum, refined by a parabola in dB.
fn peaks(rpm: &[f64], a: &[f64]) -> Vec<Peak> {
    let top = a.iter().copied().fold(0.0, f64::max);
    let db: Vec<f64> = a.iter().map(|v| 20.0 * v.max(1e-300).log10()).collect();
    crate::numerics::spectral::peaks(rpm, &db, 3.0)
        .into_iter()
        .filter_map(|(r, d)| {
            let amp = 10f64.powf(d / 20.0);
            (amp >= 0.01 * top).then_some(Peak { rpm: r, amplitude: amp })
        })
        .collect()
}

/// The run-up against the model.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The recording.
    pub recording: String,
    /// The tacho and what it gave.
    pub tacho: TachoResult,
    /// The carrier's speed at each revolution's first pulse.
    pub speed: Speed,
    /// Samples per revolution of the angle resampling.
    pub samples_per_rev: usize,
    /// Revolutions in each order-tracking block.
    pub block_revolutions: usize,
    /// The order cuts.
    pub orders: Vec<OrderCut>,
    /// Each tracked order's crossings with the model's natural frequencies in the speed range.
    pub crossings: Vec<Crossing>,
    /// The speed–frequency map.
    pub map: SpeedMap,
    /// The speed–order map (order spectra of the blocks).
    pub order_map: OrderMap,
    /// The model's undamped natural frequencies (fixed frame), Hz.
    pub model_hz: Vec<f64>,
}

/// The tacho.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TachoResult {
    /// Channel.
    pub channel: String,
    /// Pulses or a speed.
    pub kind: TachoKind,
    /// Pulses per revolution (of a speed channel: the virtual pulses of its integrated angle).
    pub pulses_per_rev: usize,
    /// Trigger level (a pulse tacho).
    pub level: Option<f64>,
    /// Pulses found.
    pub pulses: usize,
    /// Whole revolutions tracked.
    pub revolutions: usize,
}

/// Speed against time.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Speed {
    /// Time, s.
    pub time_s: Vec<f64>,
    /// Carrier speed, rpm.
    pub rpm: Vec<f64>,
}

/// One order against speed.
#[derive(Debug, Serialize, JsonSchema)]
pub struct OrderCut {
    /// Carrier order.
    pub order: f64,
    /// Its name, e.g. "1× mesh".
    pub label: String,
    /// The mesh harmonic it is, if one.
    pub mesh_harmonic: Option<u32>,
    /// Each block's mean speed, rpm.
    pub rpm: Vec<f64>,
    /// Amplitude (peak) of the order at each block, per channel, m/s².
    pub channels: Vec<ChannelCut>,
    /// √(Σ amplitude²) over the channels, m/s².
    pub combined: Vec<f64>,
    /// The resonance peaks of `combined`.
    pub peaks: Vec<Peak>,
}

impl OrderCut {
    /// Every peak of the combined cut and of each channel's, with the channel (none: combined).
    fn all_peaks(&self) -> Vec<(Option<&str>, f64)> {
        let mut v: Vec<(Option<&str>, f64)> = self.peaks.iter().map(|p| (None, p.rpm)).collect();
        for c in &self.channels {
            v.extend(c.peaks.iter().map(|p| (Some(c.channel.as_str()), p.rpm)));
        }
        v
    }
}

/// One channel's order cut.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ChannelCut {
    /// Channel.
    pub channel: String,
    /// Amplitude at each block, m/s².
    pub amplitude: Vec<f64>,
    /// Its resonance peaks.
    pub peaks: Vec<Peak>,
}

/// A peak of an order cut.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Peak {
    /// Speed, rpm.
    pub rpm: f64,
    /// Combined amplitude, m/s².
    pub amplitude: f64,
}

/// A crossing of an order with a model natural frequency.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Crossing {
    /// The order's name.
    pub order: String,
    /// Model mode (elastic, by frequency).
    pub mode: usize,
    /// Its natural frequency, Hz.
    pub mode_hz: f64,
    /// Its type.
    #[serde(rename = "type")]
    pub kind: crate::model::modes::ModeType,
    /// Where the order crosses it, rpm.
    pub predicted_rpm: f64,
    /// Whether the order can excite the mode (the planet-phasing rule for a mesh harmonic).
    pub excited: bool,
    /// The nearest peak of the order cut (combined or of one channel) within 5 %, rpm.
    pub measured_rpm: Option<f64>,
    /// Where that peak is: a channel, or `all channels` (the combined cut).
    pub seen_in: Option<String>,
    /// (measured − predicted)/predicted, %.
    pub difference_percent: Option<f64>,
}

/// The speed–order map.
#[derive(Debug, Serialize, JsonSchema)]
pub struct OrderMap {
    /// Row speeds, rpm.
    pub rpm: Vec<f64>,
    /// Column orders (of the carrier).
    pub order: Vec<f64>,
    /// Amplitude, dB re 1 m/s² (power mean over the channels) [row][column].
    pub db: Vec<Vec<f64>>,
}

/// The speed–frequency map.
#[derive(Debug, Serialize, JsonSchema)]
pub struct SpeedMap {
    /// Row speeds, rpm.
    pub rpm: Vec<f64>,
    /// Column frequencies, Hz.
    pub frequency_hz: Vec<f64>,
    /// Amplitude, dB re 1 m/s² (power mean over the channels) [row][column].
    pub db: Vec<Vec<f64>>,
    /// The short-time window, s.
    pub window_s: f64,
}

/// The text, the tables and the figures.
#[allow(clippy::too_many_lines)] // 106 lines: to be split (issue #34, item 7)
pub fn present(r: &Results) -> Vec<Block> {
    let (rmin, rmax) = r.speed.rpm.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |a, v| (a.0.min(*v), a.1.max(*v)));
    let excited: Vec<&Crossing> = r.crossings.iter().filter(|c| c.excited).collect();
    let confirmed = excited.iter().filter(|c| c.measured_rpm.is_some()).count();
    let source = match (r.tacho.kind, r.tacho.level) {
        (TachoKind::Pulses, Some(l)) => format!("the tacho `{}` ({} pulses a revolution, rising through {})", r.tacho.channel, r.tacho.pulses_per_rev, num::short(l)),
        _ => format!("the speed channel `{}` (rpm, integrated to the carrier angle, {} virtual pulses a revolution)", r.tacho.channel, r.tacho.pulses_per_rev),
    };
    let mut text = format!(
        "Recording `{}`: {} gives {} pulses, {} whole carrier revolutions from {} to {} rpm. Each response is resampled at {} samples a revolution (band-limited, Lanczos), and order spectra of {}-revolution blocks (Hann, a quarter block apart) give the order cuts. The ring is fixed: the l-th mesh harmonic is carrier order {}·l.",
        r.recording,
        source,
        r.tacho.pulses,
        r.tacho.revolutions,
        num::fixed(rmin, 0),
        num::fixed(rmax, 0),
        r.samples_per_rev,
        r.block_revolutions,
        r.orders.iter().find_map(|o| o.mesh_harmonic.map(|h| num::short(o.order / h as f64))).unwrap_or_else(|| "Z_r".into()),
    );
    text.push_str(&format!(
        " The model predicts {} crossing{} of the tracked orders with its natural frequencies in this range that the transmission error excites (planet phasing){}; an order cut (of all channels together or of one) peaks within 5 % of {} of them.",
        excited.len(),
        if excited.len() == 1 { "" } else { "s" },
        if r.crossings.len() > excited.len() { format!(", and {} it cannot excite", r.crossings.len() - excited.len()) } else { String::new() },
        confirmed
    ));
    let mut blocks = vec![Block::Text(text)];
    let rows: Vec<Vec<Cell>> = r
        .crossings
        .iter()
        .enumerate()
        .map(|(i, c)| {
            vec![
                Cell::int(i + 1),
                Cell::text(c.order.clone()),
                Cell::text(format!("{} ({})", c.mode, c.kind.name())),
                Cell::fixed(c.mode_hz, 1),
                Cell::fixed(c.predicted_rpm, 1),
                Cell::flag(c.excited, "yes", "no (phasing)"),
                c.measured_rpm.map_or_else(|| Cell::missing("—"), |v| Cell::fixed(v, 1)),
                c.difference_percent.map_or_else(|| Cell::missing(""), |v| Cell::fixed(v, 2)),
                c.seen_in.as_ref().map_or_else(|| Cell::missing(""), |v| Cell::text(v.clone())),
            ]
        })
        .collect();
    blocks.push(Block::Table(Table::new(
        "Predicted crossings (model) and the resonances the order cuts show",
        vec![Column::keyed("#", "crossing"), Column::keyed("Order", "order"), Column::keyed("Mode", "mode"), Column::keyed("f (Hz)", "mode_hz"), Column::keyed("Predicted (rpm)", "predicted_rpm"), Column::keyed("Excited", "excited"), Column::keyed("Measured (rpm)", "measured_rpm"), Column::keyed("Difference (%)", "difference_percent"), Column::keyed("Peak in", "seen_in")],
        rows,
    )));
    // The map with the orders and the model's frequencies over it.
    if r.map.rpm.len() >= 2 && r.map.frequency_hz.len() >= 2 {
        let top = r.map.db.iter().flatten().copied().filter(|v| v.is_finite()).fold(f64::NEG_INFINITY, f64::max);
        let (f0, f1) = (r.map.frequency_hz[0], r.map.frequency_hz[r.map.frequency_hz.len() - 1]);
        let (y0, y1) = (r.map.rpm[0], r.map.rpm[r.map.rpm.len() - 1]);
        let mut p = XyPlot::new("Speed–frequency map of the run-up", "Frequency (Hz)", "Carrier speed (rpm)", Vec::new());
        let dy = 0.5 * (y1 - y0) / (r.map.rpm.len() - 1) as f64;
        let dx = 0.5 * (f1 - f0) / (r.map.frequency_hz.len() - 1) as f64;
        p.x_range = Some((f0 - dx, f1 + dx));
        p.y_range = Some((y0 - dy, y1 + dy));
        p.raster = Some(Box::new(Raster { label: "Acceleration (dB re 1 m/s²)".into(), x: r.map.frequency_hz.clone(), y: r.map.rpm.clone(), values: r.map.db.clone(), range: (top - 60.0, top) }));
        p.lines = r.orders.iter().enumerate().map(|(k, o)| RefLine { name: o.label.clone(), from: (o.order * y0 / 60.0, y0), to: (o.order * y1 / 60.0, y1), colour: 1, dash: k }).collect();
        p.markers = r.model_hz.iter().filter(|f| **f >= f0 && **f <= f1).map(|f| (*f, String::new())).collect();
        p.marks = r.crossings.iter().enumerate().filter(|(_, c)| c.excited).map(|(i, c)| Mark { at: (c.mode_hz, c.predicted_rpm), label: (i + 1).to_string() }).collect();
        p.legend = false;
        blocks.push(Block::Figures {
            caption: format!("Speed–frequency map (colour: acceleration amplitude in dB re 1 m/s², {} s windows, the top 60 dB), with the tracked orders (dashed), the model's natural frequencies (grey verticals) and the crossings the transmission error excites circled, numbered as in the table", num::short(r.map.window_s)),
            plots: vec![Plot::Xy(p)],
        });
    }
    if r.order_map.rpm.len() >= 2 && r.order_map.order.len() >= 2 {
        let om = &r.order_map;
        let top = om.db.iter().flatten().copied().filter(|v| v.is_finite()).fold(f64::NEG_INFINITY, f64::max);
        let (o0, o1) = (om.order[0], om.order[om.order.len() - 1]);
        let (y0, y1) = (om.rpm[0], om.rpm[om.rpm.len() - 1]);
        let dy = 0.5 * (y1 - y0) / (om.rpm.len() - 1) as f64;
        let dx = 0.5 * (o1 - o0) / (om.order.len() - 1) as f64;
        let mut p = XyPlot::new("Order map of the run-up", "Carrier order (–)", "Carrier speed (rpm)", Vec::new());
        p.x_range = Some((o0 - dx, o1 + dx));
        p.y_range = Some((y0 - dy, y1 + dy));
        p.raster = Some(Box::new(Raster { label: "Acceleration (dB re 1 m/s²)".into(), x: om.order.clone(), y: om.rpm.clone(), values: om.db.clone(), range: (top - 60.0, top) }));
        p.markers = r.orders.iter().map(|o| (o.order, o.label.clone())).collect();
        p.legend = false;
        blocks.push(Block::Figures {
            caption: format!("Order map: the order spectra of the {}-revolution blocks against carrier speed (colour: dB re 1 m/s², the top 60 dB), the tracked orders marked; an order excitation is a vertical line, a resonance a spot on it", r.block_revolutions),
            plots: vec![Plot::Xy(p)],
        });
    }
    let cuts: Vec<Plot> = r
        .orders
        .iter()
        .map(|o| {
            let db = |v: f64| 20.0 * v.max(1e-12).log10();
            let mut series: Vec<Series> = o.channels.iter().enumerate().map(|(k, c)| Series { name: c.channel.clone(), colour: k, points: o.rpm.iter().copied().zip(c.amplitude.iter().map(|v| db(*v))).collect(), style: Style::Line }).collect();
            for (k, c) in o.channels.iter().enumerate() {
                series.push(Series { name: String::new(), colour: k, points: c.peaks.iter().map(|p| (p.rpm, db(p.amplitude))).collect(), style: Style::Peak });
            }
            let mut p = XyPlot::new(format!("Order cut: {} (order {})", o.label, num::short(o.order)), "Carrier speed (rpm)", "Amplitude (dB re 1 m/s²)", series);
            p.markers = r.crossings.iter().filter(|c| c.order == o.label && c.excited).map(|c| (c.predicted_rpm, format!("{} Hz", num::fixed(c.mode_hz, 0)))).collect();
            Plot::Xy(p)
        })
        .collect();
    blocks.push(Block::Figures { caption: "Order cuts: each tracked order's amplitude against carrier speed, per channel, with the resonance peaks (△) and the speeds where the model predicts an excited crossing (grey verticals, labelled with the natural frequency)".into(), plots: cuts });
    let mut sp = XyPlot::new("Carrier speed from the tacho", "Time (s)", "Carrier speed (rpm)", vec![Series { name: "speed".into(), colour: 0, points: r.speed.time_s.iter().copied().zip(r.speed.rpm.iter().copied()).collect(), style: Style::Line }]);
    sp.legend = false;
    blocks.push(Block::Figures { caption: "The carrier's speed against time, from the tacho pulses".into(), plots: vec![Plot::Xy(sp)] });
    blocks
}
