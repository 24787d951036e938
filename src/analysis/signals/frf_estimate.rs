//! `kind: frf_estimate` — FRFs estimated from force (reference) and response channels of recordings, as a
//! signal analyser does in an impact or shaker test (thesis 4.4, 5.1: hammer tests, coherence ≥ 90 %):
//! records found by a trigger on the force (impact), each recording taken as one record, or a continuous
//! record cut into Hann-windowed segments (shaker, Welch); force and exponential windows for impacts; H1, H2
//! and Hv with ordinary (and for several references multiple) coherence and the random error the coherence
//! implies; double hits and overloaded (clipped) channels detected and their records rejected; the result as
//! receptance, mobility or accelerance. `bearing_stiffness` and `modal_parameters` take an estimated FRF as
//! `frf: {estimate: <this analysis's id>, response: <channel>}` exactly as a measured file, with the
//! exponential window's added damping taken out of the loss factors they identify.

use crate::analysis::common::measured_frf::{Measured, Quantity};
use crate::analysis::{FrfSource, Kind, Block, Cell, Datum, RunCtx, Table, Tidy};
use crate::error::{Error, Result};
use crate::input::{CheckCtx, S};
use crate::num;
use crate::numerics::estimate::{self, Estimator, Spectra};
use crate::numerics::C64;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::recording::Recording;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

pub use crate::model::simulate::hammer::Measure;

/// The estimator the FRF used downstream is taken from.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq, Eq, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum EstimatorSpec {
    /// Gff⁻¹·Gfy (noise on the response; the default).
    H1,
    /// Gyy/Gyf (noise on the force; one reference).
    H2,
    /// Total least squares.
    Hv,
}

/// `trigger:` how impacts start their records.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TriggerSpec {
    /// Level as a fraction of the largest |force| of the recording (default 0.05).
    #[serde(default)]
    pub level: Option<S<f64>>,
    /// Or an absolute level, N.
    #[serde(default)]
    pub level_n: Option<S<f64>>,
    /// Samples kept before the trigger, s (default 1 % of the record).
    #[serde(default)]
    pub pretrigger_s: Option<S<f64>>,
}

/// `segment:` a continuous (shaker) record cut into Hann-windowed segments.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SegmentSpec {
    /// Segment length, s (the resolution is its inverse).
    pub length_s: S<f64>,
    /// Overlap fraction (default 0.5).
    #[serde(default)]
    pub overlap: Option<S<f64>>,
}

/// `frf_estimate` parameters.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Recording ids: each holds impacts found by `trigger`, or is one record, or is cut by `segment`.
    pub recordings: S<Vec<String>>,
    /// Force channels (one for a hammer test; several for multi-shaker tests).
    pub references: S<Vec<String>>,
    /// Response channels.
    pub responses: S<Vec<String>>,
    /// What the responses measure (default acceleration).
    #[serde(default)]
    pub measure: Option<Measure>,
    /// What the FRF is given as (default receptance).
    #[serde(default)]
    pub output: Option<Quantity>,
    /// The estimator of the FRF passed on (default h1; all three are reported).
    #[serde(default)]
    pub estimator: Option<S<EstimatorSpec>>,
    /// Impact records from a trigger on the first force channel.
    #[serde(default)]
    pub trigger: Option<TriggerSpec>,
    /// Length of an impact record, s (with `trigger`; default: the whole recording is one record).
    #[serde(default)]
    pub record_s: Option<S<f64>>,
    /// A continuous record cut into segments instead.
    #[serde(default)]
    pub segment: Option<SegmentSpec>,
    /// Force window: the force kept up to this time after the trigger (or the record's start), s.
    #[serde(default)]
    pub force_window_s: Option<S<f64>>,
    /// Exponential window on force and responses, time constant τ, s (adds 2/(τ·ω) to loss factors,
    /// taken away again where the FRF is used).
    #[serde(default)]
    pub exponential_window_s: Option<S<f64>>,
    /// A second impact this fraction of the first one's peak marks a double hit (default 0.1).
    #[serde(default)]
    pub double_hit_fraction: Option<S<f64>>,
    /// Reject records with a double hit or an overloaded channel (default true).
    #[serde(default)]
    pub reject: Option<bool>,
    /// Frequencies reported, Hz (default: above 0 up to the Nyquist frequency).
    #[serde(default)]
    pub band_hz: Option<S<[f64; 2]>>,
}

/// One record.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct RecordInfo {
    /// The recording it comes from.
    pub recording: String,
    /// Its first sample's time, s.
    pub start_s: f64,
    /// The largest |force| in it (first reference), N.
    pub peak_force_n: f64,
    /// Time from the trigger to a second impact, s, if there is one.
    pub double_hit_s: Option<f64>,
    /// Channels clipped in it.
    pub overloaded: Vec<String>,
    /// Whether it is averaged.
    pub accepted: bool,
}

/// One estimated FRF (response to one reference).
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct Frf {
    /// Response channel.
    pub response: String,
    /// Reference channel.
    pub reference: String,
    /// H1, real and imaginary parts, in the output quantity per newton.
    pub h1_re: Vec<f64>,
    /// H1, imaginary parts.
    pub h1_im: Vec<f64>,
    /// H2 (one reference only), real parts.
    pub h2_re: Option<Vec<Option<f64>>>,
    /// H2, imaginary parts.
    pub h2_im: Option<Vec<Option<f64>>>,
    /// Hv, real parts.
    pub hv_re: Vec<Option<f64>>,
    /// Hv, imaginary parts.
    pub hv_im: Vec<Option<f64>>,
    /// Ordinary coherence γ².
    pub coherence: Vec<f64>,
    /// The random error of |H1| that the coherence implies (normalised; null where γ² = 0).
    pub random_error: Vec<Option<f64>>,
    /// The lowest frequency from which γ² stays ≥ 0.9 over at least 90 % of the band above, Hz.
    pub coherent_from_hz: Option<f64>,
    /// Share of the band with γ² ≥ 0.9.
    pub coherent_share: f64,
}

/// The first averaged record as recorded (before the windows), for the figure of time histories.
#[derive(Debug, Clone, Serialize, JsonSchema)]
pub struct ExampleRecord {
    /// Its number in `records` (1-based).
    pub record: usize,
    /// Time from the record's start, s.
    pub time_s: Vec<f64>,
    /// The first reference, N.
    pub force_n: Vec<f64>,
    /// The first response's name.
    pub response: String,
    /// The first response, in what it measures (m, m/s or m/s²).
    pub response_values: Vec<f64>,
}

/// The estimated FRFs.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// `impact` (triggered or one record per recording) or `continuous` (Welch segments).
    pub mode: String,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Samples per record.
    pub record_samples: usize,
    /// Frequency resolution, Hz.
    pub resolution_hz: f64,
    /// Every record found, accepted or not.
    pub records: Vec<RecordInfo>,
    /// Records averaged.
    pub averages: usize,
    /// What the responses measure.
    pub measure: Measure,
    /// What the FRFs are given as.
    pub output: Quantity,
    /// The estimator passed on.
    pub estimator: EstimatorSpec,
    /// Force window, s after the trigger.
    pub force_window_s: Option<f64>,
    /// Exponential window time constant, s.
    pub exponential_window_s: Option<f64>,
    /// The frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// One per response and reference.
    pub frfs: Vec<Frf>,
    /// Multiple coherence per response (several references only).
    pub multiple_coherence: Vec<Vec<f64>>,
    /// The first averaged impact record (impact mode only).
    pub example: Option<ExampleRecord>,
}

/// The records and their spectra.
struct Estimate {
    /// (index in `records`, recording index, start) of the first accepted record.
    first: (usize, usize, usize),
    spectra: Spectra,
    records: Vec<RecordInfo>,
    bins: Vec<usize>,
    continuous: bool,
    n: usize,
    fs: f64,
}

impl Spec {
    fn recs<'a>(&self, all: &'a [Recording]) -> Vec<&'a Recording> {
        self.recordings.value.iter().filter_map(|id| all.iter().find(|r| &r.id == id)).collect()
    }

    fn estimator(&self) -> EstimatorSpec {
        self.estimator.as_ref().map_or(EstimatorSpec::H1, |e| e.value)
    }

    /// Record length in samples.
    fn record_samples(&self, fs: f64, shortest: usize) -> usize {
        match (&self.segment, &self.record_s) {
            (Some(s), _) => (s.length_s.value * fs).round() as usize,
            (None, Some(r)) => (r.value * fs).round() as usize,
            (None, None) => shortest,
        }
    }

    #[allow(clippy::too_many_lines)] // 101 lines: to be split (issue #34, item 7)
    fn estimate(&self, recs: &[&Recording]) -> Result<Estimate> {
        let fs = recs[0].sample_rate_hz;
        let shortest = recs.iter().map(|r| r.channels.first().map_or(0, |c| c.1.len())).min().unwrap_or(0);
        let n = self.record_samples(fs, shortest);
        let reject = self.reject.unwrap_or(true);
        let mut records = Vec::new();
        // (recording index, start) of the accepted records.
        let mut accepted: Vec<(usize, usize)> = Vec::new();
        let pre = self.pretrigger(n, fs);
        let dh = self.double_hit_fraction.as_ref().map_or(0.1, |d| d.value);
        for (ri, r) in recs.iter().enumerate() {
            let force = r.channel(&self.references.value[0]).unwrap_or(&[]);
            let starts: Vec<(usize, Option<usize>)> = if let Some(s) = &self.segment {
                let ov = s.overlap.as_ref().map_or(0.5, |o| o.value);
                estimate::segments(force.len(), n, (ov * n as f64).floor() as usize).into_iter().map(|s| (s, None)).collect()
            } else if let Some(t) = &self.trigger {
                let peak = force.iter().fold(0.0f64, |a, v| a.max(v.abs()));
                let level = match (&t.level_n, &t.level) {
                    (Some(l), _) => l.value,
                    (None, l) => l.as_ref().map_or(0.05, |l| l.value) * peak,
                };
                estimate::impacts(force, level, pre, n, dh).into_iter().map(|i| (i.start, i.double_hit)).collect()
            } else {
                vec![(0, None)]
            };
            for (start, double) in starts {
                let mut overloaded = Vec::new();
                if self.segment.is_none() {
                    for name in self.references.value.iter().chain(&self.responses.value) {
                        if r.channel(name).is_some_and(|x| estimate::clipped(&x[start..start + n])) {
                            overloaded.push(name.clone());
                        }
                    }
                }
                let double = if self.segment.is_none() && self.trigger.is_none() {
                    // One record per recording: a second pulse after the first.
                    estimate::double_hit(&force[start..start + n], dh)
                } else {
                    double
                };
                let peak = force[start..start + n].iter().fold(0.0f64, |a, v| a.max(v.abs()));
                let ok = !reject || (double.is_none() && overloaded.is_empty());
                records.push(RecordInfo {
                    recording: r.id.clone(),
                    start_s: start as f64 / fs,
                    peak_force_n: peak,
                    double_hit_s: double.map(|d| d as f64 / fs),
                    overloaded,
                    accepted: ok,
                });
                if ok {
                    accepted.push((ri, start));
                }
            }
        }
        if records.is_empty() && self.trigger.is_some() {
            let peak = recs.iter().filter_map(|r| r.channel(&self.references.value[0])).flatten().fold(0.0f64, |a, v| a.max(v.abs()));
            return Err(Error::InsufficientData(format!(
                "no impact reaches the trigger with a whole record after it (the largest |{}| is {} N); lower the level or shorten `record_s`",
                self.references.value[0],
                num::sig(peak, 4)
            )));
        }
        if accepted.is_empty() {
            return Err(Error::InsufficientData(format!(
                "no record to average: {} found, {} rejected (double hits or overloads); see `reject:`",
                records.len(),
                records.iter().filter(|r| !r.accepted).count()
            )));
        }
        // Windows.
        let (w_ref, w_resp) = if self.segment.is_some() {
            let w = estimate::hann(n);
            (w.clone(), w)
        } else {
            let exp = self
                .exponential_window_s
                .as_ref()
                .map_or_else(|| vec![1.0; n], |t| estimate::exponential_window(n, t.value, fs));
            let keep = self.force_window_s.as_ref().map_or(n, |w| (pre + (w.value * fs).round() as usize).min(n));
            let fw = estimate::force_window(n, keep);
            (fw.iter().zip(&exp).map(|(a, b)| a * b).collect(), exp)
        };
        // Spectra of the accepted records, recording by recording (each its own channels), then pooled.
        let mut pooled: Option<Spectra> = None;
        let mut total = 0usize;
        for (ri, r) in recs.iter().enumerate() {
            let starts: Vec<usize> = accepted.iter().filter(|a| a.0 == ri).map(|a| a.1).collect();
            if starts.is_empty() {
                continue;
            }
            let refs: Vec<&[f64]> = self.references.value.iter().map(|c| r.channel(c).unwrap_or(&[])).collect();
            let resps: Vec<&[f64]> = self.responses.value.iter().map(|c| r.channel(c).unwrap_or(&[])).collect();
            let s = Spectra::of_records(&refs, &resps, &starts, n, &w_ref, &w_resp, fs);
            total += starts.len();
            pooled = Some(match pooled {
                None => s,
                Some(p) => p.pooled_with(&s),
            });
        }
        let spectra = pooled.expect("at least one accepted record");
        debug_assert_eq!(spectra.records, total);
        let (lo, hi) = self.band_hz.as_ref().map_or((0.0, fs / 2.0), |b| (b.value[0], b.value[1]));
        let bins: Vec<usize> = (1..spectra.f.len()).filter(|&k| spectra.f[k] >= lo && spectra.f[k] <= hi).collect();
        let first = records.iter().position(|r| r.accepted).map(|i| (i, accepted[0].0, accepted[0].1)).expect("one accepted");
        Ok(Estimate { first, spectra, records, bins, continuous: self.segment.is_some(), n, fs })
    }

    fn pretrigger(&self, n: usize, fs: f64) -> usize {
        match self.trigger.as_ref().and_then(|t| t.pretrigger_s.as_ref()) {
            Some(p) => (p.value * fs).round() as usize,
            None if self.trigger.is_some() => n / 100,
            None => 0,
        }
    }

    /// The factor from what the responses measure to the output quantity at ω: s^(out − in) with s = iω, or
    /// s = iω + 1/τ under an exponential window: the windowed record is the response of the system with every
    /// pole moved by −1/τ, at s = iω + 1/τ, and dividing its accelerance by (iω)² instead would add an error
    /// of 2/(τ·ω) to the receptance (16 % at 20 Hz with τ = 0.1 s).
    fn conversion(&self, w: f64) -> C64 {
        self.conversion_between(w, self.output.unwrap_or(Quantity::Receptance))
    }

    fn conversion_between(&self, w: f64, output: Quantity) -> C64 {
        let d = output.order() - self.measure.unwrap_or(Measure::Acceleration).order();
        let sigma = if self.segment.is_none() { self.exponential_window_s.as_ref().map_or(0.0, |t| 1.0 / t.value) } else { 0.0 };
        C64::new(sigma, w).powi(d)
    }
}

impl FrfSource for Spec {
    fn responses(&self) -> Vec<String> {
        self.responses.value.clone()
    }

    fn frf(&self, ctx: &RunCtx, response: &str) -> Result<Measured> {
        let recs = self.recs(ctx.recordings);
        let e = self.estimate(&recs)?;
        let o = self.responses.value.iter().position(|r| r == response).ok_or_else(|| Error::Internal(format!("no response `{response}`")))?;
        let est = match self.estimator() {
            EstimatorSpec::H1 => Estimator::H1,
            EstimatorSpec::H2 => Estimator::H2,
            EstimatorSpec::Hv => Estimator::Hv,
        };
        let (mut f, mut h) = (Vec::new(), Vec::new());
        for &k in &e.bins {
            let w = std::f64::consts::TAU * e.spectra.f[k];
            if let Some(v) = e.spectra.frf(k, o, est) {
                // Receptance for the analyses that take it, whatever `output` says.
                f.push(e.spectra.f[k]);
                h.push(v[0] * self.conversion_between(w, Quantity::Receptance));
            }
        }
        Ok(Measured { f, h, complex: true, exponential_window_s: self.exponential_window_s.as_ref().map(|t| t.value) })
    }
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn needs_gear(&self) -> bool {
        false
    }

    fn frf_source(&self) -> Option<&dyn FrfSource> {
        Some(self)
    }

    #[allow(clippy::too_many_lines)] // 102 lines: to be split (issue #34, item 7)
    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let recs = super::common::check_recordings(ctx, &self.recordings, "recordings")?;
        let fs = recs[0].sample_rate_hz;
        if let Some(r) = recs.iter().find(|r| (r.sample_rate_hz - fs).abs() > 1e-9 * fs) {
            return Err(ctx.error(&self.recordings, "recordings", format!("recording `{}` is sampled at {} Hz, `{}` at {fs} Hz", r.id, r.sample_rate_hz, recs[0].id), Some("resample them to one rate (`resample_hz`)".into())));
        }
        if self.references.value.is_empty() {
            return Err(ctx.error(&self.references, "references", "needs at least one force channel", None));
        }
        if self.responses.value.is_empty() {
            return Err(ctx.error(&self.responses, "responses", "needs at least one response channel", None));
        }
        if self.references.value.len() > 16 {
            return Err(ctx.error(&self.references, "references", "at most 16 references", None));
        }
        for (list, field) in [(&self.references, "references"), (&self.responses, "responses")] {
            for c in &list.value {
                if let Some(r) = recs.iter().find(|r| r.channel(c).is_none()) {
                    return Err(ctx.error(list, field, format!("recording `{}` has no channel `{c}`", r.id), Some(format!("channels: {}", r.channels.iter().map(|c| c.0.as_str()).collect::<Vec<_>>().join(", ")))));
                }
            }
        }
        if let Some(c) = self.responses.value.iter().find(|c| self.references.value.contains(c)) {
            return Err(ctx.error(&self.responses, "responses", format!("`{c}` is also a reference"), None));
        }
        // A force channel that never varies has no spectrum: every FRF over it would be 0/0.
        for c in &self.references.value {
            for r in recs.iter() {
                let x = r.channel(c).unwrap_or_default();
                let first = x.first().copied().unwrap_or(0.0);
                if x.iter().all(|v| *v == first) {
                    let what = if first == 0.0 { "is zero throughout".to_string() } else { format!("is constant ({}) throughout", crate::num::short(first)) };
                    return Err(ctx.error(&self.references, "references", format!("the force channel `{c}` of recording `{}` {what}: it has no spectrum to divide by", r.id), Some("check the channel mapping (is the force on another column?) and the hammer's cable".into())));
                }
            }
        }
        if let Some(e) = self.estimator.as_ref().filter(|e| e.value == EstimatorSpec::H2 && self.references.value.len() > 1) {
            return Err(ctx.error(e, "estimator", "H2 is defined for one reference; with several use h1 or hv", None));
        }
        let shortest = recs.iter().map(|r| r.channels.first().map_or(0, |c| c.1.len())).min().unwrap_or(0);
        let time = |v: &S<f64>, field: &str| -> Result<f64> {
            if v.value.is_finite() && v.value > 0.0 {
                Ok(v.value)
            } else {
                Err(ctx.error(v, field, format!("must be a positive time in s, got {}", v.value), None))
            }
        };
        if let Some(s) = &self.segment {
            time(&s.length_s, "segment.length_s")?;
            for (v, field) in [(self.trigger.as_ref().map(|_| &s.length_s), "trigger"), (self.record_s.as_ref(), "record_s"), (self.force_window_s.as_ref(), "force_window_s"), (self.exponential_window_s.as_ref(), "exponential_window_s")] {
                if let Some(v) = v {
                    return Err(ctx.error(v, field, "applies to impact records; `segment` cuts a continuous record into Hann-windowed segments", None));
                }
            }
            if let Some(o) = s.overlap.as_ref().filter(|o| !(0.0..0.95).contains(&o.value)) {
                return Err(ctx.error(o, "segment.overlap", "must be from 0 to 0.95", None));
            }
        }
        if let Some(r) = &self.record_s {
            time(r, "record_s")?;
        }
        if self.trigger.is_some() && self.record_s.is_none() {
            return Err(ctx.error(&self.references, "record_s", "a trigger needs the record length `record_s`", Some("e.g. `record_s: 0.64` (the thesis's 640 ms)".into())));
        }
        let n = self.record_samples(fs, shortest);
        let at = self.segment.as_ref().map(|s| (&s.length_s, "segment.length_s")).or(self.record_s.as_ref().map(|r| (r, "record_s")));
        if n < 16 || n > shortest {
            let msg = format!("a record of {n} samples; the recordings have {shortest} (at {fs} Hz), and a record needs at least 16");
            return Err(match at {
                Some((v, field)) => ctx.error(v, field, msg, None),
                None => ctx.error(&self.recordings, "recordings", msg, None),
            });
        }
        if let Some(t) = &self.trigger {
            if let Some(l) = t.level.as_ref().filter(|l| !(l.value > 0.0 && l.value < 1.0)) {
                return Err(ctx.error(l, "trigger.level", format!("must be a fraction of the peak force between 0 and 1, got {}", l.value), None));
            }
            if let (Some(a), Some(_)) = (&t.level, &t.level_n) {
                return Err(ctx.error(a, "trigger.level", "give `level` (a fraction of the peak) or `level_n`, not both", None));
            }
            if let Some(l) = t.level_n.as_ref().filter(|l| !(l.value.is_finite() && l.value > 0.0)) {
                return Err(ctx.error(l, "trigger.level_n", "must be a positive force in N", None));
            }
            if let Some(p) = &t.pretrigger_s {
                if !(p.value.is_finite() && p.value >= 0.0 && p.value * fs < n as f64 / 2.0) {
                    return Err(ctx.error(p, "trigger.pretrigger_s", "must be from 0 to half the record", None));
                }
            }
        }
        if let Some(w) = &self.force_window_s {
            time(w, "force_window_s")?;
        }
        if let Some(t) = &self.exponential_window_s {
            time(t, "exponential_window_s")?;
        }
        if let Some(d) = self.double_hit_fraction.as_ref().filter(|d| !(d.value > 0.0 && d.value < 1.0)) {
            return Err(ctx.error(d, "double_hit_fraction", "must be between 0 and 1", None));
        }
        if let Some(b) = &self.band_hz {
            if !(b.value[0] >= 0.0 && b.value[0] < b.value[1] && b.value[1] <= fs / 2.0 + 1e-9) {
                return Err(ctx.error(b, "band_hz", format!("needs [low, high] in Hz with low < high ≤ the Nyquist frequency {} Hz", fs / 2.0), None));
            }
        }
        // The records themselves: at least one found and accepted.
        self.estimate(&recs).map(|_| ()).map_err(|e| ctx.error(&self.recordings, "recordings", e.to_string(), Some("check the trigger level, the record length and the channels".into())))
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let recs = self.recs(ctx.recordings);
        let e = self.estimate(&recs)?;
        let s = &e.spectra;
        let ni = self.references.value.len();
        let f: Vec<f64> = e.bins.iter().map(|&k| s.f[k]).collect();
        let mut frfs = Vec::new();
        let mut multiple = Vec::new();
        for (o, resp) in self.responses.value.iter().enumerate() {
            let conv: Vec<C64> = f.iter().map(|x| self.conversion(std::f64::consts::TAU * x)).collect();
            let h1: Vec<Vec<C64>> = e.bins.iter().map(|&k| s.frf(k, o, Estimator::H1).unwrap_or_else(|| vec![C64::new(0.0, 0.0); ni])).collect();
            let hv: Vec<Option<Vec<C64>>> = e.bins.iter().map(|&k| s.frf(k, o, Estimator::Hv)).collect();
            let h2: Vec<Option<Vec<C64>>> = e.bins.iter().map(|&k| s.frf(k, o, Estimator::H2)).collect();
            for (a, reference) in self.references.value.iter().enumerate() {
                let coh: Vec<f64> = e.bins.iter().map(|&k| s.coherence(k, a, o)).collect();
                let opt = |v: &[Option<Vec<C64>>], part: fn(C64) -> f64| -> Vec<Option<f64>> {
                    v.iter().zip(&conv).map(|(h, c)| h.as_ref().map(|h| part(h[a] * c)).and_then(num::json)).collect()
                };
                let good: Vec<bool> = coh.iter().map(|g| *g >= 0.9).collect();
                let share = good.iter().filter(|g| **g).count() as f64 / good.len().max(1) as f64;
                let coherent_from_hz = (0..good.len()).find(|&i| {
                    let above = &good[i..];
                    above[0] && above.iter().filter(|g| **g).count() as f64 >= 0.9 * above.len() as f64
                }).map(|i| f[i]);
                frfs.push(Frf {
                    response: resp.clone(),
                    reference: reference.clone(),
                    h1_re: h1.iter().zip(&conv).map(|(h, c)| (h[a] * c).re).collect(),
                    h1_im: h1.iter().zip(&conv).map(|(h, c)| (h[a] * c).im).collect(),
                    h2_re: (ni == 1).then(|| opt(&h2, |c| c.re)),
                    h2_im: (ni == 1).then(|| opt(&h2, |c| c.im)),
                    hv_re: opt(&hv, |c| c.re),
                    hv_im: opt(&hv, |c| c.im),
                    random_error: coh.iter().map(|g| num::json(Spectra::random_error(*g, s.records))).collect(),
                    coherence: coh,
                    coherent_from_hz,
                    coherent_share: share,
                });
            }
            if ni > 1 {
                multiple.push(e.bins.iter().map(|&k| s.multiple_coherence(k, o)).collect());
            }
        }
        let r = Results {
            mode: if e.continuous { "continuous".into() } else { "impact".into() },
            sample_rate_hz: e.fs,
            record_samples: e.n,
            resolution_hz: e.fs / e.n as f64,
            averages: s.records,
            records: e.records.clone(),
            measure: self.measure.unwrap_or(Measure::Acceleration),
            output: self.output.unwrap_or(Quantity::Receptance),
            estimator: self.estimator(),
            force_window_s: self.force_window_s.as_ref().map(|w| w.value),
            exponential_window_s: self.exponential_window_s.as_ref().map(|t| t.value),
            frequencies_hz: f,
            frfs,
            multiple_coherence: multiple,
            example: (!e.continuous).then(|| {
                let (i, ri, start) = e.first;
                let r = recs[ri];
                let seg = |c: &str| r.channel(c).map(|x| x[start..start + e.n].to_vec()).unwrap_or_default();
                ExampleRecord {
                    record: i + 1,
                    time_s: (0..e.n).map(|k| k as f64 / e.fs).collect(),
                    force_n: seg(&self.references.value[0]),
                    response: self.responses.value[0].clone(),
                    response_values: seg(&self.responses.value[0]),
                }
            }),
        };
        Ok(r)
    }
}

/// The unit of an FRF in `q` per newton, for axis labels.
fn unit(q: Quantity) -> &'static str {
    match q {
        Quantity::Receptance => "m/N",
        Quantity::Mobility => "(m/s)/N",
        Quantity::Accelerance => "(m/s²)/N",
    }
}

/// The text, the records, the coherence summary, the Bode plots with coherence and the UFF file.
#[allow(clippy::too_many_lines)] // 119 lines: to be split (issue #34, item 7)
pub fn present(r: &Results) -> Vec<Block> {
    let q = format!("{:?}", r.output).to_lowercase();
    let mut blocks = vec![Block::Text(format!(
        "{} FRF{} ({q}, {}) estimated from {} of {} records of {} samples at {} Hz (resolution {} Hz){}{}. H1 = Gff⁻¹·Gfy is unbiased by noise on the responses, H2 = Gyy/Gyf by noise on the force, Hv (total least squares) lies between; the coherence γ² = |Gfy|²/(Gff·Gyy) shows where the response is explained by the force (the thesis accepts γ² ≥ 0.9), and the normalised random error of |H1| is √(1 − γ²)/(|γ|·√(2·records)). The estimator passed on to other analyses is {}.",
        r.frfs.len(),
        if r.frfs.len() == 1 { "" } else { "s" },
        unit(r.output),
        r.averages,
        r.records.len(),
        r.record_samples,
        num::short(r.sample_rate_hz),
        num::sig(r.resolution_hz, 4),
        if r.mode == "continuous" { ", continuous record cut into Hann-windowed segments (Welch, as scipy.signal.csd)".to_string() } else { String::new() },
        match (r.force_window_s, r.exponential_window_s) {
            (None, None) => String::new(),
            (fw, ew) => format!(
                "; {}{}",
                fw.map(|w| format!("force window {} ms after the trigger", num::short(w * 1e3))).unwrap_or_default(),
                ew.map(|t| format!("{}exponential window τ = {} s on force and responses (adds 2/(τ·ω) to every loss factor, e.g. {} at 100 Hz, taken out where the FRF is used)", if fw.is_some() { ", " } else { "" }, num::short(t), num::sig(estimate::exponential_correction(100.0, t), 3))).unwrap_or_default()
            ),
        },
        format!("{:?}", r.estimator).to_uppercase(),
    ))];
    let rows: Vec<Vec<Cell>> = r
        .records
        .iter()
        .enumerate()
        .map(|(i, rec)| {
            let why = match (rec.double_hit_s, rec.overloaded.is_empty()) {
                (Some(d), true) => format!("double hit after {} ms", num::fixed(d * 1e3, 1)),
                (Some(d), false) => format!("double hit after {} ms; overload on {}", num::fixed(d * 1e3, 1), rec.overloaded.join(", ")),
                (None, false) => format!("overload (clipped) on {}", rec.overloaded.join(", ")),
                (None, true) => String::new(),
            };
            vec![
                Cell::short((i + 1) as f64),
                Cell::text(rec.recording.clone()),
                Cell::fixed(rec.start_s, 3),
                Cell::sig(rec.peak_force_n, 4),
                Cell::text(if rec.accepted { "averaged".to_string() } else { "rejected".to_string() }),
                Cell::text(why),
            ]
        })
        .collect();
    blocks.push(Block::Table(Table::new(
        "Records",
        ["Record", "Recording", "Start (s)", "Peak force (N)", "Used", "Found"].map(crate::analysis::Column::new).to_vec(),
        rows,
    )));
    let rows: Vec<Vec<Cell>> = r
        .frfs
        .iter()
        .map(|h| {
            vec![
                Cell::text(format!("{} / {}", h.response, h.reference)),
                h.coherent_from_hz.map_or(Cell::text("—"), |x| Cell::fixed(x, 1)),
                Cell::fixed(100.0 * h.coherent_share, 1),
            ]
        })
        .collect();
    let tidy = r
        .frfs
        .iter()
        .map(|h| vec![Datum::Text(format!("{} / {}", h.response, h.reference)), h.coherent_from_hz.map_or(Datum::Text(String::new()), Datum::Num), Datum::Num(h.coherent_share)])
        .collect();
    blocks.push(Block::Table(
        Table::new("Coherence", ["FRF", "γ² ≥ 0.9 from (Hz)", "Band with γ² ≥ 0.9 (%)"].map(crate::analysis::Column::new).to_vec(), rows)
            .with_tidy(Tidy { columns: ["frf", "coherent_from_hz", "coherent_share"].map(String::from).to_vec(), rows: tidy }),
    ));
    let f = &r.frequencies_hz;
    let log = f.first().is_some_and(|&a| a > 0.0 && f[f.len() - 1] >= 10.0 * a);
    let db = |re: f64, im: f64| 20.0 * C64::new(re, im).norm().max(1e-300).log10();
    for h in &r.frfs {
        let name = format!("{} / {}", h.response, h.reference);
        let curve = |re: &[Option<f64>], im: &[Option<f64>]| -> Vec<(f64, f64)> {
            f.iter().zip(re.iter().zip(im)).map(|(x, (a, b))| (*x, match (a, b) { (Some(a), Some(b)) => db(*a, *b), _ => f64::NAN })).collect()
        };
        let some = |v: &[f64]| v.iter().map(|x| Some(*x)).collect::<Vec<_>>();
        let mut mag_series = vec![Series { name: "H1".into(), colour: 0, points: curve(&some(&h.h1_re), &some(&h.h1_im)), style: Style::Line }];
        if let (Some(re), Some(im)) = (&h.h2_re, &h.h2_im) {
            mag_series.push(Series { name: "H2".into(), colour: 1, points: curve(re, im), style: Style::Line });
        }
        mag_series.push(Series { name: "Hv".into(), colour: 2, points: curve(&h.hv_re, &h.hv_im), style: Style::Line });
        let mut mag = XyPlot::new(format!("FRF {name}"), "Frequency (Hz)", format!("{} (dB re 1 {})", capital(&q), unit(r.output)), mag_series);
        let phase: Vec<(f64, f64)> = f.iter().zip(h.h1_re.iter().zip(&h.h1_im)).map(|(x, (a, b))| (*x, C64::new(*a, *b).arg().to_degrees())).collect();
        let mut ph = XyPlot::new(format!("Phase of {name}"), "Frequency (Hz)", "Phase (°)", vec![Series { name: "H1".into(), colour: 0, points: break_wraps(&phase), style: Style::Line }]);
        ph.y_range = Some((-180.0, 180.0));
        let mut coh = XyPlot::new(format!("Coherence of {name}"), "Frequency (Hz)", "Coherence γ² (–)", vec![Series { name: "γ²".into(), colour: 3, points: f.iter().copied().zip(h.coherence.iter().copied()).collect(), style: Style::Line }]);
        coh.y_range = Some((0.0, 1.0));
        if let (Some(a), Some(b)) = (f.first(), f.last()) {
            coh.lines.push(crate::plot::RefLine { name: "γ² = 0.9".into(), from: (*a, 0.9), to: (*b, 0.9), colour: 7, dash: 1 });
        }
        for p in [&mut mag, &mut ph, &mut coh] {
            p.x_log = log;
        }
        blocks.push(Block::Figures {
            caption: format!("Estimated FRF {name}: H1, H2 and Hv magnitude above the H1 phase and the coherence (the thesis accepts γ² ≥ 0.9)"),
            plots: vec![Plot::Stack(vec![mag, ph, coh])],
        });
    }
    if let Some(x) = &r.example {
        let (_, label, unit) = r.measure.axis();
        let unit = unit.replace("^2", "²");
        // Drawn through 500 columns of first, lowest, highest and last points (the impact stays); every
        // sample is in results.json.
        let span = (0.0, x.time_s.last().copied().unwrap_or(1.0));
        let line = |v: &[f64], c: usize, name: &str| Series { name: name.into(), colour: c, points: crate::plot::decimate(x.time_s.iter().copied().zip(v.iter().copied()).collect(), span, 500), style: Style::Line };
        let mut force = XyPlot::new(format!("Record {}: force", x.record), "Time from the record's start (s)", "Force (N)", vec![line(&x.force_n, 0, "force")]);
        force.legend = false;
        let mut resp = XyPlot::new(format!("Record {}: {}", x.record, x.response), "Time from the record's start (s)", format!("{label} ({unit})"), vec![line(&x.response_values, 1, &x.response)]);
        resp.legend = false;
        blocks.push(Block::Figures {
            caption: format!("Record {} as recorded (before the windows): the impact and the response of {}", x.record, x.response),
            plots: vec![Plot::Stack(vec![force, resp])],
        });
    }
    blocks.push(Block::File {
        path: "estimated-frfs.uff".into(),
        caption: format!("The estimated FRFs ({}, {q}) as UFF 58, one function per response and reference, for test software and for `frf: {{file}}`", format!("{:?}", r.estimator).to_uppercase()),
        contents: uff_file(r).into_bytes(),
    });
    blocks
}

fn capital(s: &str) -> String {
    let mut c = s.chars();
    c.next().map(|f| f.to_uppercase().chain(c).collect()).unwrap_or_default()
}

/// A phase curve broken where it wraps (no vertical line from +180° to −180°).
fn break_wraps(p: &[(f64, f64)]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(p.len());
    for (i, &(x, y)) in p.iter().enumerate() {
        if i > 0 && (y - p[i - 1].1).abs() > 180.0 {
            out.push((f64::NAN, f64::NAN));
        }
        out.push((x, y));
    }
    out
}

/// The FRFs of the estimator passed on, as UFF 58 (function type 4).
fn uff_file(r: &Results) -> String {
    use crate::recording::uff::Function;
    let data_type = match r.output {
        Quantity::Receptance => 8,
        Quantity::Mobility => 11,
        Quantity::Accelerance => 12,
    };
    let functions: Vec<Function> = r
        .frfs
        .iter()
        .filter_map(|h| {
            let (re, im): (Vec<Option<f64>>, Vec<Option<f64>>) = match r.estimator {
                EstimatorSpec::H1 => (h.h1_re.iter().map(|v| Some(*v)).collect(), h.h1_im.iter().map(|v| Some(*v)).collect()),
                EstimatorSpec::H2 => (h.h2_re.clone()?, h.h2_im.clone()?),
                EstimatorSpec::Hv => (h.hv_re.clone(), h.hv_im.clone()),
            };
            let (mut x, mut y) = (Vec::new(), Vec::new());
            for (f, (a, b)) in r.frequencies_hz.iter().zip(re.iter().zip(&im)) {
                if let (Some(a), Some(b)) = (a, b) {
                    x.push(*f);
                    y.push(C64::new(*a, *b));
                }
            }
            (!x.is_empty()).then(|| {
                let what = format!("gearlab {} estimate", format!("{:?}", r.estimator).to_uppercase());
                Function::frf(format!("{} / {}", h.response, h.reference), &what, (h.response.clone(), 1, 1), (h.reference.clone(), 1, 1), x, y, data_type)
            })
        })
        .collect();
    crate::recording::uff::write(&functions)
}
