//! `kind: spectra` — Welch PSDs of recordings (thesis 6.3–6.4, figures 6-5…6-15), identical in definition
//! and scaling to scipy.signal.welch with the same arguments, overlaid for several recordings, with markers at
//! the rotation and mesh frequencies (eq. 6.1) from the gear's teeth and each recording's `carrier_rpm`, mesh
//! sidebands, and the gear's natural frequencies; a table of the detected mesh peaks.

use crate::analysis::{Kind, Block, Cell, Column, RunCtx, Table};
use std::collections::BTreeMap;
use crate::error::Result;
use crate::model::{self, modes, Frame};
use crate::num;
use crate::numerics::spectral::Welch;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::recording::Recording;
use crate::input::{CheckCtx, Plant, S};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use crate::analysis::signals::common::Marker;
use crate::analysis::signals::common::check_recordings;
use crate::analysis::signals::common::check_welch;
use crate::analysis::signals::common::gear_markers;
use crate::analysis::signals::common::{ShownUnits, UnitsSpec};

/// `spectra` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Recording ids.
    pub recordings: S<Vec<String>>,
    /// Channels (default: every channel of the first recording).
    #[serde(default)]
    pub channels: Option<S<Vec<String>>>,
    /// Frequency resolution, Hz: nperseg = fs / resolution.
    pub resolution_hz: S<f64>,
    /// Overlap fraction (default 0.5).
    #[serde(default)]
    pub overlap: Option<S<f64>>,
    /// MATLAB's symmetric Hamming window instead of scipy's periodic one (default false).
    #[serde(default)]
    pub symmetric_window: Option<bool>,
    /// Subtract each segment's mean (default true, scipy's `detrend='constant'`).
    #[serde(default)]
    pub detrend: Option<bool>,
    /// Mesh harmonics marked (default 2).
    #[serde(default)]
    pub mesh_harmonics: Option<S<u32>>,
    /// Mark the gear's fixed-frame natural frequencies (default true when the spec has a gear).
    #[serde(default)]
    pub mark_modes: Option<bool>,
    /// Plot up to this frequency (default Nyquist).
    #[serde(default)]
    pub max_frequency_hz: Option<S<f64>>,
    /// Plot over a logarithmic frequency axis, from the first frequency above 0 (default false: linear).
    #[serde(default)]
    pub log_frequency: Option<bool>,
    /// What the channels measure and the units and dB reference to show their PSDs in, e.g.
    /// `{acceleration: g}` or `{acceleration: m/s^2, db_reference: 1 µm/s^2}` (default: the recordings'
    /// SI values, dB re 1 unit²/Hz).
    #[serde(default)]
    pub units: Option<S<UnitsSpec>>,
}

impl Spec {
    fn welch(&self, fs: f64) -> Welch {
        let mut w = Welch::for_resolution(fs, self.resolution_hz.value);
        w.noverlap = ((self.overlap.as_ref().map(|o| o.value).unwrap_or(0.5)) * w.nperseg as f64).floor() as usize;
        w.symmetric = self.symmetric_window.unwrap_or(false);
        w.detrend = self.detrend.unwrap_or(true);
        w
    }
}

/// The mesh frequency of a recording (needs gear teeth and `carrier_rpm`).
pub(crate) fn mesh_hz(plant: &Plant, r: &Recording) -> Option<f64> {
    let (Plant::Gear(g), Some(&rpm)) = (plant, r.condition.get("carrier_rpm")) else { return None };
    g.teeth.map(|t| crate::model::kinematics::mesh_frequency_hz(t.ring, rpm))
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn needs_gear(&self) -> bool {
        false
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        if let Some(h) = self.mesh_harmonics.as_ref().filter(|h| h.value > 1000) {
            return Err(ctx.error(h, "mesh_harmonics", format!("must be at most 1000, got {}", h.value), None));
        }
        let recs = check_recordings(ctx, &self.recordings, "recordings")?;
        for r in &recs {
            check_welch(ctx, r, &self.resolution_hz)?;
            if let Some(ch) = &self.channels {
                for c in &ch.value {
                    if r.channel(c).is_none() {
                        return Err(ctx.error(ch, "channels", format!("recording `{}` has no channel `{c}`", r.id), Some(format!("channels: {}", r.channels.iter().map(|c| c.0.as_str()).collect::<Vec<_>>().join(", ")))));
                    }
                }
            }
        }
        if let Some(o) = &self.overlap {
            if !(0.0..0.95).contains(&o.value) {
                return Err(ctx.error(o, "overlap", "must be from 0 to 0.95", None));
            }
        }
        if let Some(u) = &self.units {
            UnitsSpec::resolve(u, ctx)?;
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let recs: Vec<&Recording> = self.recordings.value.iter().filter_map(|id| ctx.recordings.iter().find(|r| &r.id == id)).collect();
        let channels: Vec<String> = match &self.channels {
            Some(c) => c.value.clone(),
            None => recs[0].channels.iter().map(|c| c.0.clone()).filter(|c| recs.iter().all(|r| r.channel(c).is_some())).collect(),
        };
        let modes_hz: Vec<f64> = match (ctx.plant, self.mark_modes.unwrap_or(true)) {
            (Plant::Gear(g), true) => {
                let m = model::build(g);
                modes::solve(&m, &m.system(Frame::Fixed, 0.0, true), modes::MULTIPLICITY_REL_TOL)?.0.iter().map(|md| md.frequency_hz).filter(|f| *f > 0.0).collect()
            }
            _ => vec![],
        };
        let mut out = Vec::new();
        let mut first = None;
        let harmonics = self.mesh_harmonics.as_ref().map_or(2, |h| h.value);
        // Checked in `check`: a block that does not resolve never gets here.
        let shown = self.units.as_ref().and_then(|u| u.value.shown().ok());
        let scale = shown.as_ref().map_or(1.0, |u| 1.0 / (u.si_factor * u.si_factor));
        for r in &recs {
            let w = self.welch(r.sample_rate_hz);
            first.get_or_insert(w);
            let f = w.frequencies();
            let fm = mesh_hz(ctx.plant, r);
            let mut chans = BTreeMap::new();
            let mut peaks = BTreeMap::new();
            for c in &channels {
                let x = r.channel(c).ok_or_else(|| crate::error::Error::Internal(format!("recording `{}` has no channel `{c}`", r.id)))?;
                let p = w.psd(x);
                let db = |k: usize| shown.as_ref().map_or_else(|| 10.0 * p[k].max(1e-300).log10(), |u| u.db(p[k]));
                if let Some(fm) = fm {
                    let (lo, hi) = (0.95 * fm, 1.05 * fm);
                    let band = f.iter().enumerate().filter(|(_, v)| **v >= lo && **v <= hi).max_by(|a, b| p[a.0].total_cmp(&p[b.0]));
                    if band.is_some_and(|(k, _)| p[k] <= 0.0) {
                        // No power in the band (a silent channel): there is no peak to report, not one at −3000 dB.
                        peaks.insert(c.clone(), MeshPeak { frequency_hz: None, level_db: None, predicted_hz: fm, note: Some("the PSD is zero near the mesh frequency".into()), near_modes: Vec::new() });
                    } else if let Some((k, _)) = band {
                        let near_modes = modes_hz
                            .iter()
                            .filter(|m| **m < f[f.len() - 1])
                            .take(6)
                            .map(|m| {
                                let (lo, hi) = (0.97 * m, 1.03 * m);
                                let k = f.iter().enumerate().filter(|(_, v)| **v >= lo && **v <= hi).max_by(|a, b| p[a.0].total_cmp(&p[b.0])).map(|x| x.0).unwrap_or(0);
                                NearMode { natural_frequency_hz: *m, level_db: db(k), at_hz: f[k] }
                            })
                            .collect();
                        peaks.insert(c.clone(), MeshPeak { frequency_hz: Some(f[k]), level_db: Some(db(k)), predicted_hz: fm, note: None, near_modes });
                    }
                }
                chans.insert(c.clone(), p.iter().map(|v| num::json(*v * scale)).collect());
            }
            out.push(RecordingPsd { id: r.id.clone(), source: r.source.clone(), sample_rate_hz: r.sample_rate_hz, achieved_rate_hz: r.achieved_rate_hz, condition: r.condition.clone(), frequencies_hz: f, channels: chans, mesh_peak: peaks, markers: gear_markers(ctx.plant, r, harmonics).into_iter().map(|(frequency_hz, label)| Marker { frequency_hz, label }).collect() });
        }
        let w = first.ok_or_else(|| crate::error::Error::Internal("no recording".into()))?;
        let fmax = self.max_frequency_hz.as_ref().map(|m| m.value).unwrap_or(w.fs / 2.0);
        let mut markers: Vec<Marker> = recs.first().map(|r| gear_markers(ctx.plant, r, harmonics)).unwrap_or_default().into_iter().map(|(frequency_hz, label)| Marker { frequency_hz, label }).collect();
        markers.extend(modes_hz.iter().enumerate().filter(|(_, m)| **m <= fmax).map(|(i, m)| Marker { frequency_hz: *m, label: format!("n{}", i + 1) }));
        let r = Results {
            frequencies_hz: out[0].frequencies_hz.clone(),
            welch: WelchResult { window: if w.symmetric { "hamming (symmetric)" } else { "hamming (periodic, scipy)" }.into(), nperseg: w.nperseg, noverlap: w.noverlap, detrend: if w.detrend { "constant" } else { "none" }.into(), scaling: "density".into(), onesided: true, sample_rate_hz: w.fs },
            recordings: out,
            channels,
            markers,
            max_frequency_hz: fmax,
            log_frequency: self.log_frequency.unwrap_or(false),
            units: shown,
        };
        Ok(r)
    }
}

/// Welch PSDs of the recordings, mesh peaks and the markers drawn.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The frequencies of the first recording's PSDs, Hz.
    pub frequencies_hz: Vec<f64>,
    /// The Welch settings (of the first recording).
    pub welch: WelchResult,
    /// One per recording.
    pub recordings: Vec<RecordingPsd>,
    /// The channels analysed, in order.
    pub channels: Vec<String>,
    /// Frequencies marked on the plots: the first recording's rotation, mesh and harmonics, and the model's
    /// natural frequencies labelled n1, n2, … (with several recordings each marks its own as ▽ on its curve).
    pub markers: Vec<Marker>,
    /// The plots' upper frequency, Hz.
    pub max_frequency_hz: f64,
    /// Whether the plots' frequency axis is logarithmic.
    pub log_frequency: bool,
    /// The units the PSDs and levels are in (`units:`); none: the recordings' SI values, dB re 1 unit²/Hz.
    pub units: Option<ShownUnits>,
}

/// Welch's settings.
#[derive(Debug, Serialize, JsonSchema)]
pub struct WelchResult {
    /// The window.
    pub window: String,
    /// Samples per segment.
    pub nperseg: usize,
    /// Samples of overlap.
    pub noverlap: usize,
    /// `constant` or `none`.
    pub detrend: String,
    /// Always `density`.
    pub scaling: String,
    /// Always true.
    pub onesided: bool,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
}

/// The PSDs of one recording.
#[derive(Debug, Serialize, JsonSchema)]
pub struct RecordingPsd {
    /// Its id.
    pub id: String,
    /// Where it came from.
    pub source: String,
    /// Its sample rate, Hz.
    pub sample_rate_hz: f64,
    /// The raw rate before resampling, Hz.
    pub achieved_rate_hz: Option<f64>,
    /// Its operating condition (e.g. `carrier_rpm`).
    pub condition: BTreeMap<String, f64>,
    /// Its PSD frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// PSD per channel, in the units shown (`units.psd_unit`; without `units:`, SI unit²/Hz).
    pub channels: BTreeMap<String, Vec<Option<f64>>>,
    /// The mesh peak per channel (with teeth and `carrier_rpm`).
    pub mesh_peak: BTreeMap<String, MeshPeak>,
    /// Its own carrier and sun rotation, mesh frequency and harmonics (from its `carrier_rpm`), Hz.
    pub markers: Vec<Marker>,
}

/// The largest PSD within ±5 % of the predicted mesh frequency.
#[derive(Debug, Serialize, JsonSchema)]
pub struct MeshPeak {
    /// Its frequency, Hz (null without power in the band).
    pub frequency_hz: Option<f64>,
    /// Its level, dB re `units.db_reference` (without `units:`, 1 unit²/Hz).
    pub level_db: Option<f64>,
    /// Eq. 6.1's mesh frequency, Hz.
    pub predicted_hz: f64,
    /// Why there is no peak.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub note: Option<String>,
    /// The PSD near the model's first natural frequencies.
    pub near_modes: Vec<NearMode>,
}

/// The largest PSD within ±3 % of a natural frequency.
#[derive(Debug, Serialize, JsonSchema)]
pub struct NearMode {
    /// The model's natural frequency, Hz.
    pub natural_frequency_hz: f64,
    /// The level there, dB re `units.db_reference` (without `units:`, 1 unit²/Hz).
    pub level_db: f64,
    /// Where, Hz.
    pub at_hz: f64,
}

/// The text, the mesh-peak table and the PSD plots.
pub fn present(r: &Results) -> Vec<Block> {
    let w = &r.welch;
    // A PSD value as stored (in the units shown) to its level in dB re the reference.
    let level = |v: f64| r.units.as_ref().map_or_else(|| 10.0 * v.log10(), |u| u.db(v * u.si_factor * u.si_factor));
    let db_label = format!("dB re {}", r.units.as_ref().map_or("1 unit²/Hz", |u| u.db_reference.as_str()));
    let mut rows = Vec::new();
    let mut per_channel: Vec<Vec<Series>> = vec![Vec::new(); r.channels.len()];
    for (ri, rec) in r.recordings.iter().enumerate() {
        for (ci, c) in r.channels.iter().enumerate() {
            if let Some(pk) = rec.mesh_peak.get(c) {
                match (pk.frequency_hz, pk.level_db) {
                    (Some(f), Some(l)) => {
                        let near: Vec<String> = pk.near_modes.iter().map(|m| format!("{} Hz: {} dB at {}", num::fixed(m.natural_frequency_hz, 1), num::fixed(m.level_db, 1), num::fixed(m.at_hz, 1))).collect();
                        rows.push(vec![Cell::text(rec.id.clone()), Cell::text(c.clone()), Cell::fixed(pk.predicted_hz, 2), Cell::fixed(f, 2), Cell::fixed(l, 1), Cell::text(near.join("; "))]);
                    }
                    _ => rows.push(vec![Cell::text(rec.id.clone()), Cell::text(c.clone()), Cell::fixed(pk.predicted_hz, 2), Cell::missing("—"), Cell::missing("no signal"), Cell::text("")]),
                }
            }
            let p = rec.channels.get(c).map(Vec::as_slice).unwrap_or_default();
            // Zero PSD values have no level in dB: left out of the plot rather than drawn at −3000 dB.
            let points = rec.frequencies_hz.iter().zip(p).skip(1).filter_map(|(f, v)| v.filter(|v| *v > 0.0).map(|v| (*f, level(v)))).collect();
            per_channel[ci].push(Series { name: rec.id.clone(), colour: ri, points, style: Style::Line });
        }
    }
    let mut blocks = vec![Block::Text(format!(
        "Welch power spectral densities: {} Hamming window of {} samples ({} Hz resolution at {} Hz), {} samples overlap, {}, one-sided density scaling — scipy.signal.welch's definition{}. Recordings: {}.",
        if w.window.contains("symmetric") { "symmetric (MATLAB)" } else { "periodic (scipy)" },
        w.nperseg,
        num::short(w.sample_rate_hz / w.nperseg as f64),
        num::short(w.sample_rate_hz),
        w.noverlap,
        if w.detrend == "constant" { "segment means removed" } else { "no detrending" },
        r.units.as_ref().map_or_else(
            || "; the recordings' values as read (SI where the file names its units), levels in dB re 1 unit²/Hz".to_string(),
            |u| {
                let si = match u.quantity.as_str() { "acceleration" => "m/s²", "velocity" => "m/s", "displacement" => "m", "force" => "N", "pressure" => "Pa", _ => "V" };
                format!("; the channels are {}s, shown in {} (1 {} = {} {si}), levels in dB re {}", u.quantity, u.psd_unit, u.unit, num::sig(u.si_factor, 6), u.db_reference)
            }
        ),
        r.recordings.iter().map(|rec| {
            let cond: Vec<String> = rec.condition.iter().map(|(k, v)| format!("{k} {}", num::short(*v))).collect();
            let rate = rec.achieved_rate_hz.map(|a| format!(", raw rate {} Hz resampled to {} Hz", num::sig(a, 6), num::short(rec.sample_rate_hz))).unwrap_or_default();
            format!("{} ({}{}{})", rec.id, rec.source, if cond.is_empty() { String::new() } else { format!(", {}", cond.join(", ")) }, rate)
        }).collect::<Vec<_>>().join("; ")
    ))];
    if !rows.is_empty() {
        blocks.push(Block::Table(Table::new(
            "Mesh-frequency peak (largest PSD within ±5 % of eq. 6.1) and the PSD near the model's natural frequencies",
            vec!["Recording".into(), "Channel".into(), Column::keyed("Predicted f_m (Hz)", "predicted_mesh_hz"), Column::keyed("Peak (Hz)", "peak_hz"), Column::keyed(format!("Level ({db_label})"), "level_db"), Column::keyed("Near natural frequencies", "near_natural_frequencies")],
            rows,
        )));
    }
    let several = r.recordings.len() > 1;
    let plots = psd_plots(r, per_channel, &db_label);
    let maps = colour_maps(r, &level, &db_label);
    blocks.push(Block::Figures { caption: if several { "PSDs, one colour per recording (legend under the first panel); ▽ in a recording's colour: its own carrier and sun rotation, mesh frequency and harmonics (from its speed); grey lines: the model's natural frequencies n1, n2, …" } else { "PSDs; grey lines: carrier (f_c) and sun (f_s) rotation, mesh frequency (f_m) and harmonics, and the model's natural frequencies n1, n2, …" }.into(), plots });
    if let Some((key, plots)) = maps {
        blocks.push(Block::Figures {
            caption: format!(
                "The PSDs as a colour map over the recordings' {key} (one band per recording, reaching halfway to its neighbours; colour: {db_label}, the top 60 dB){}",
                if key == "carrier_rpm" { "; dashed: the carrier and sun rotation and the mesh frequency and harmonics, which move with speed" } else { "" }
            ),
            plots,
        });
    }
    blocks
}

/// One PSD plot per channel: every recording's curve; with one recording its rotation and mesh lines, with
/// several each recording's own as ▽ on its curve in its colour; one legend, under the first.
fn psd_plots(r: &Results, per_channel: Vec<Vec<Series>>, db_label: &str) -> Vec<Plot> {
    let fmax = r.max_frequency_hz;
    let several = r.recordings.len() > 1;
    let markers: Vec<(f64, String)> = r.markers.iter().filter(|m| !several || m.label.starts_with('n')).map(|m| (m.frequency_hz, m.label.clone())).collect();
    r.channels
        .iter()
        .zip(per_channel)
        .enumerate()
        .map(|(ci, (c, series))| {
            let mut p = XyPlot::new(format!("PSD, {c}"), "Frequency (Hz)", format!("PSD ({db_label})"), series);
            let lo = p.series.iter().flat_map(|s| s.points.iter().filter(|q| q.0 <= fmax).map(|q| q.1)).fold(f64::INFINITY, f64::min);
            let hi = p.series.iter().flat_map(|s| s.points.iter().filter(|q| q.0 <= fmax).map(|q| q.1)).fold(f64::NEG_INFINITY, f64::max);
            p.x_range = Some((0.0, fmax));
            if r.log_frequency {
                let first = r.frequencies_hz.iter().copied().find(|f| *f > 0.0).unwrap_or(fmax / 100.0);
                p.x_range = Some((first, fmax));
                p.x_log = true;
            }
            if lo.is_finite() && hi.is_finite() {
                p.y_range = Some((lo - 3.0, hi + 6.0));
            }
            p.markers = markers.clone();
            if several {
                for (ri, rec) in r.recordings.iter().enumerate() {
                    let curve = &p.series[ri].points;
                    let at = |f: f64| curve.iter().min_by(|a, b| (a.0 - f).abs().total_cmp(&(b.0 - f).abs())).map(|q| (f, q.1));
                    let points = rec.markers.iter().filter(|m| m.frequency_hz <= fmax).filter_map(|m| at(m.frequency_hz)).collect();
                    p.series.push(Series { name: String::new(), colour: ri, points, style: Style::Peak });
                }
            }
            // One legend, under the first panel.
            p.legend = ci == 0;
            Plot::Xy(p)
        })
        .collect()
}

/// An axis label for a recording condition: its name with the unit its suffix names.
fn condition_label(key: &str) -> String {
    let units = [("_rpm", "rpm"), ("_ohm", "Ω"), ("_nm", "N·m"), ("_hz", "Hz"), ("_kw", "kW"), ("_w", "W"), ("_c", "°C")];
    match units.iter().find(|(s, _)| key.ends_with(s)) {
        Some((s, u)) => {
            let name = key[..key.len() - s.len()].replace('_', " ");
            let name = if name == "carrier" { "carrier speed".to_string() } else { name };
            let mut c = name.chars();
            format!("{}{} ({u})", c.next().map(|c| c.to_uppercase().to_string()).unwrap_or_default(), c.as_str())
        }
        None => format!("{} (–)", key.replace('_', " ")),
    }
}

/// The condition the recordings differ in, for a colour map: `carrier_rpm` when it differs, else the first
/// that differs among those every recording has; none with fewer than three recordings.
fn map_key(r: &Results) -> Option<String> {
    if r.recordings.len() < 3 {
        return None;
    }
    let keys = r.recordings[0].condition.keys().filter(|k| r.recordings.iter().all(|rec| rec.condition.contains_key(*k)));
    let varies = |k: &String| {
        let mut v: Vec<f64> = r.recordings.iter().map(|rec| rec.condition[k]).collect();
        v.sort_by(f64::total_cmp);
        v.dedup();
        v.len() == r.recordings.len()
    };
    let keys: Vec<&String> = keys.filter(|k| varies(k)).collect();
    keys.iter().find(|k| k.as_str() == "carrier_rpm").or(keys.first()).map(|k| k.to_string())
}

/// One colour map per channel: frequency across, the recordings' condition up, the PSD level as colour,
/// on a regular grid of rows each taking the nearest recording (so unevenly spaced conditions keep their
/// places); over carrier speed, the rotation and mesh lines of the gear.
fn colour_maps(r: &Results, level: &dyn Fn(f64) -> f64, db_label: &str) -> Option<(String, Vec<Plot>)> {
    let key = map_key(r)?;
    let mut recs: Vec<(f64, &RecordingPsd)> = r.recordings.iter().map(|rec| (rec.condition[&key], rec)).collect();
    recs.sort_by(|a, b| a.0.total_cmp(&b.0));
    let f = &recs[0].1.frequencies_hz;
    if recs.iter().any(|(_, rec)| rec.frequencies_hz != *f) {
        return None;
    }
    let cols: Vec<usize> = (1..f.len()).filter(|&k| f[k] <= r.max_frequency_hz).collect();
    let (y0, y1) = (recs[0].0, recs[recs.len() - 1].0);
    let gap = recs.windows(2).map(|w| w[1].0 - w[0].0).fold(f64::INFINITY, f64::min);
    let (lo, hi) = (y0 - gap / 2.0, y1 + gap / 2.0);
    let rows = 120usize;
    let ys: Vec<f64> = (0..rows).map(|i| lo + (i as f64 + 0.5) * (hi - lo) / rows as f64).collect();
    let nearest = |y: f64| recs.iter().min_by(|a, b| (a.0 - y).abs().total_cmp(&(b.0 - y).abs())).map(|x| x.1);
    let plots = r
        .channels
        .iter()
        .map(|c| {
            let values: Vec<Vec<f64>> = ys
                .iter()
                .map(|&y| {
                    let p = nearest(y).and_then(|rec| rec.channels.get(c));
                    cols.iter().map(|&k| p.and_then(|p| p[k]).filter(|v| *v > 0.0).map_or(f64::NAN, level)).collect()
                })
                .collect();
            let top = values.iter().flatten().copied().filter(|v| v.is_finite()).fold(f64::NEG_INFINITY, f64::max);
            let mut p = XyPlot::new(format!("PSD map, {c}"), "Frequency (Hz)", condition_label(&key), Vec::new());
            let xs: Vec<f64> = cols.iter().map(|&k| f[k]).collect();
            let dx = 0.5 * (xs[xs.len().saturating_sub(1)] - xs[0]) / (xs.len().max(2) - 1) as f64;
            p.x_range = Some((xs[0] - dx, xs[xs.len() - 1] + dx));
            p.y_range = Some((lo, hi));
            p.raster = Some(Box::new(crate::plot::Raster { label: format!("PSD ({db_label})"), x: xs, y: ys.clone(), values, range: (top - 60.0, top) }));
            if key == "carrier_rpm" {
                let first = recs[0].1;
                let rpm0 = recs[0].0;
                for (k, m) in first.markers.iter().enumerate().filter(|_| rpm0 > 0.0) {
                    let per = m.frequency_hz / rpm0;
                    p.lines.push(crate::plot::RefLine { name: m.label.clone(), from: (per * lo, lo), to: (per * hi, hi), colour: 1, dash: k });
                }
            }
            p.legend = false;
            Plot::Xy(p)
        })
        .collect();
    Some((key, plots))
}
