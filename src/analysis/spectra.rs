//! `kind: spectra` — Welch PSDs of recordings (thesis 6.3–6.4, figures 6-5…6-15), identical in definition
//! and scaling to scipy.signal.welch with the same arguments, overlaid for several recordings, with markers at
//! the rotation and mesh frequencies (eq. 6.1) from the gear's teeth and each recording's `carrier_rpm`, mesh
//! sidebands, and the gear's natural frequencies; a table of the detected mesh peaks.

use super::{Analysis, Block, Output, RunCtx, Table};
use crate::error::Result;
use crate::model::{self, modes, Frame};
use crate::num;
use crate::numerics::spectral::Welch;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::recording::Recording;
use crate::spec::{CheckCtx, Plant, S};
use serde::Deserialize;
use serde_json::json;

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
}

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

impl Spec {
    fn welch(&self, fs: f64) -> Welch {
        let mut w = Welch::for_resolution(fs, self.resolution_hz.value);
        w.noverlap = ((self.overlap.as_ref().map(|o| o.value).unwrap_or(0.5)) * w.nperseg as f64).floor() as usize;
        w.symmetric = self.symmetric_window.unwrap_or(false);
        w.detrend = self.detrend.unwrap_or(true);
        w
    }
}

/// Carrier rotation, sun and planet (relative) rotation and mesh frequencies of a recording's condition.
pub(crate) fn gear_markers(plant: &Plant, r: &Recording, harmonics: u32) -> Vec<(f64, String)> {
    let (Plant::Gear(g), Some(&rpm)) = (plant, r.condition.get("carrier_rpm")) else { return vec![] };
    let Some(t) = g.teeth else { return vec![] };
    let fc = rpm.abs() / 60.0;
    let fm = t.ring as f64 * fc;
    let mut v = vec![(fc, "f_c".to_string()), (fc * (1.0 + t.ring as f64 / t.sun as f64), "f_s".into())];
    for h in 1..=harmonics {
        v.push((h as f64 * fm, if h == 1 { "f_m".into() } else { format!("{h}f_m") }));
    }
    v
}

/// The mesh frequency of a recording (needs gear teeth and `carrier_rpm`).
pub(crate) fn mesh_hz(plant: &Plant, r: &Recording) -> Option<f64> {
    let (Plant::Gear(g), Some(&rpm)) = (plant, r.condition.get("carrier_rpm")) else { return None };
    g.teeth.map(|t| t.ring as f64 * rpm.abs() / 60.0)
}

impl Analysis for Spec {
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
        Ok(())
    }

    fn run(&self, ctx: &RunCtx) -> Result<Output> {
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
        let mut data = serde_json::Map::new();
        let mut rec_json = Vec::new();
        let mut rows = Vec::new();
        let mut per_channel: Vec<Vec<Series>> = vec![Vec::new(); channels.len()];
        let mut freqs_out = Vec::new();
        let mut welch_used = None;
        for (ri, r) in recs.iter().enumerate() {
            let w = self.welch(r.sample_rate_hz);
            let f = w.frequencies();
            let fm = mesh_hz(ctx.plant, r);
            let mut chans = serde_json::Map::new();
            let mut mesh_json = serde_json::Map::new();
            for (ci, c) in channels.iter().enumerate() {
                let x = r.channel(c).expect("checked");
                let p = w.psd(x);
                let db: Vec<f64> = p.iter().map(|v| 10.0 * v.max(1e-300).log10()).collect();
                if let Some(fm) = fm {
                    let (lo, hi) = (0.95 * fm, 1.05 * fm);
                    let band = f.iter().enumerate().filter(|(_, v)| **v >= lo && **v <= hi).max_by(|a, b| p[a.0].total_cmp(&p[b.0]));
                    if band.is_some_and(|(k, _)| p[k] <= 0.0) {
                        // No power in the band (a silent channel): there is no peak to report, not one at −3000 dB.
                        mesh_json.insert(c.clone(), json!({"frequency_hz": null, "level_db": null, "predicted_hz": fm, "note": "the PSD is zero near the mesh frequency"}));
                        rows.push(vec![r.id.clone(), c.clone(), num::fixed(fm, 2), "—".into(), "no signal".into(), String::new()]);
                    } else if let Some((k, _)) = band {
                        mesh_json.insert(c.clone(), json!({"frequency_hz": f[k], "level_db": db[k], "predicted_hz": fm}));
                        let near: Vec<String> = modes_hz
                            .iter()
                            .filter(|m| **m < f[f.len() - 1])
                            .take(6)
                            .map(|m| {
                                let (lo, hi) = (0.97 * m, 1.03 * m);
                                let k = f.iter().enumerate().filter(|(_, v)| **v >= lo && **v <= hi).max_by(|a, b| p[a.0].total_cmp(&p[b.0])).map(|x| x.0).unwrap_or(0);
                                format!("{} Hz: {} dB at {}", num::fixed(*m, 1), num::fixed(db[k], 1), num::fixed(f[k], 1))
                            })
                            .collect();
                        rows.push(vec![r.id.clone(), c.clone(), num::fixed(fm, 2), num::fixed(f[k], 2), num::fixed(db[k], 1), near.join("; ")]);
                    }
                }
                // Zero PSD values have no level in dB: left out of the plot rather than drawn at −3000 dB.
                per_channel[ci].push(Series { name: r.id.clone(), colour: ri, points: f.iter().copied().zip(db.iter().copied()).zip(&p).skip(1).filter(|(_, v)| **v > 0.0).map(|(x, _)| x).collect(), style: Style::Line });
                chans.insert(c.clone(), json!(p.iter().map(|v| num::json(*v)).collect::<Vec<_>>()));
            }
            rec_json.push(json!({"id": r.id, "sample_rate_hz": r.sample_rate_hz, "achieved_rate_hz": r.achieved_rate_hz, "condition": r.condition, "channels": chans, "mesh_peak": mesh_json}));
            if ri == 0 {
                freqs_out = f;
                welch_used = Some(w);
            }
        }
        let w = welch_used.expect("one recording");
        data.insert("frequencies_hz".into(), json!(freqs_out));
        data.insert("welch".into(), json!({"window": if w.symmetric { "hamming (symmetric)" } else { "hamming (periodic, scipy)" }, "nperseg": w.nperseg, "noverlap": w.noverlap, "detrend": if w.detrend { "constant" } else { "none" }, "scaling": "density", "onesided": true}));
        data.insert("recordings".into(), json!(rec_json));
        let mut blocks = vec![Block::Text(format!(
            "Welch power spectral densities: {} Hamming window of {} samples ({} Hz resolution at {} Hz), {} samples overlap, {}, one-sided density scaling — scipy.signal.welch's definition. Recordings: {}.",
            if w.symmetric { "symmetric (MATLAB)" } else { "periodic (scipy)" },
            w.nperseg,
            num::short(w.fs / w.nperseg as f64),
            num::short(w.fs),
            w.noverlap,
            if w.detrend { "segment means removed" } else { "no detrending" },
            recs.iter().map(|r| {
                let cond: Vec<String> = r.condition.iter().map(|(k, v)| format!("{k} {}", num::short(*v))).collect();
                let rate = r.achieved_rate_hz.map(|a| format!(", raw rate {} Hz resampled to {} Hz", num::sig(a, 6), num::short(r.sample_rate_hz))).unwrap_or_default();
                format!("{} ({}{}{})", r.id, r.source, if cond.is_empty() { String::new() } else { format!(", {}", cond.join(", ")) }, rate)
            }).collect::<Vec<_>>().join("; ")
        ))];
        if !rows.is_empty() {
            blocks.push(Block::Table(Table {
                caption: "Mesh-frequency peak (largest PSD within ±5 % of eq. 6.1) and the PSD near the model's natural frequencies".into(),
                columns: vec!["Recording".into(), "Channel".into(), "Predicted f_m (Hz)".into(), "Peak (Hz)".into(), "Level (dB re 1 unit²/Hz)".into(), "Near natural frequencies".into()],
                rows,
            }));
        }
        let fmax = self.max_frequency_hz.as_ref().map(|m| m.value).unwrap_or(w.fs / 2.0);
        let mut markers: Vec<(f64, String)> = recs.first().map(|r| gear_markers(ctx.plant, r, self.mesh_harmonics.as_ref().map_or(2, |h| h.value))).unwrap_or_default();
        markers.extend(modes_hz.iter().filter(|m| **m <= fmax).map(|m| (*m, String::new())));
        let plots = channels
            .iter()
            .zip(per_channel)
            .map(|(c, series)| {
                let mut p = XyPlot::new(format!("PSD, {c}"), "Frequency (Hz)", "PSD (dB re 1 unit²/Hz)", series);
                let lo = p.series.iter().flat_map(|s| s.points.iter().filter(|q| q.0 <= fmax).map(|q| q.1)).fold(f64::INFINITY, f64::min);
                let hi = p.series.iter().flat_map(|s| s.points.iter().filter(|q| q.0 <= fmax).map(|q| q.1)).fold(f64::NEG_INFINITY, f64::max);
                p.x_range = Some((0.0, fmax));
                if lo.is_finite() && hi.is_finite() {
                    p.y_range = Some((lo - 3.0, hi + 6.0));
                }
                p.markers = markers.clone();
                Plot::Xy(p)
            })
            .collect();
        blocks.push(Block::Figures { caption: "PSDs, one colour per recording; grey lines: carrier (f_c) and sun (f_s) rotation, mesh frequency and harmonics (labelled), natural frequencies of the model (unlabelled)".into(), plots });
        Ok(Output { data, blocks })
    }
}
