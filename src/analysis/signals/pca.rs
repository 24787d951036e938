//! `kind: pca` — principal components of synchronised channels (thesis 6.5, eqs. 6.3–6.6): the Welch
//! cross-spectral matrix S(f), its Hermitian eigen-decomposition at every frequency (eigenvalues in
//! descending order are the principal-component spectra), the virtual coherence of every component with
//! every channel, γ²_ij(f) = |v_ij|²·λ_j / S_ii (which sums to 1 over the components), and the absolute
//! eigenvector components; per frequency band, the dominant component and the channel it relates to.

use super::common::{check_recordings, check_welch, gear_markers};
use crate::analysis::{Kind, Block, Cell, Column, RunCtx, Table};
use crate::error::{Error, Result};
use crate::num;
use crate::numerics::spectral::Welch;
use crate::numerics::C64;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::input::Ordered;
use crate::input::{CheckCtx, S};
use crate::numerics::Mat;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `pca` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// The recording.
    pub recording: S<String>,
    /// Channels (default all).
    #[serde(default)]
    pub channels: Option<S<Vec<String>>>,
    /// Frequency resolution, Hz.
    pub resolution_hz: S<f64>,
    /// Named bands `{rotation: [1, 10], mesh: [300, 340]}` summarised in the report.
    #[serde(default)]
    pub bands: Option<S<Ordered<[f64; 2]>>>,
    /// Plot up to this frequency (default Nyquist).
    #[serde(default)]
    pub max_frequency_hz: Option<S<f64>>,
    /// Draw a component's virtual coherence and eigenvector only where its eigenvalue is at least this many
    /// dB above the noise floor (the median over frequency of the smallest eigenvalue); default 10, 0 draws
    /// everything.
    #[serde(default)]
    pub noise_floor_db: Option<S<f64>>,
}

/// The PCA of a set of channels.
pub struct Pca {
    /// Frequencies, Hz.
    pub frequencies: Vec<f64>,
    /// eigenvalues[f][j], descending.
    pub eigenvalues: Vec<Vec<f64>>,
    /// vc[i][j][f]: virtual coherence of component j with channel i.
    pub virtual_coherence: Vec<Vec<Vec<f64>>>,
    /// vec_abs[j][i][f]: |v_ij| of component j.
    pub vectors_abs: Vec<Vec<Vec<f64>>>,
    /// vectors[f][j]: the unit eigenvectors (complex).
    pub vectors: Vec<Vec<Vec<C64>>>,
}

/// Principal components of `channels` with Welch options `w`.
pub fn pca(w: &Welch, channels: &[&[f64]]) -> Result<Pca> {
    let s = w.csd_matrix(channels);
    let m = channels.len();
    let freqs = w.frequencies();
    let nf = freqs.len();
    let mut ev = Vec::with_capacity(nf);
    let mut vc = vec![vec![vec![0.0; nf]; m]; m];
    let mut va = vec![vec![vec![0.0; nf]; m]; m];
    let mut vecs = Vec::with_capacity(nf);
    for f in 0..nf {
        let a = Mat::<C64>::from_fn(m, m, |i, j| s[i][j][f]);
        let (values, u) = crate::numerics::hermitian_eigen(&a).map_err(|e| e.at(format!("at {} Hz", freqs[f])))?;
        // Ascending from the solver; principal components are descending.
        let lam: Vec<f64> = (0..m).rev().map(|j| values[j].max(0.0)).collect();
        let cols: Vec<Vec<C64>> = (0..m).rev().map(|j| (0..m).map(|i| u[(i, j)]).collect()).collect();
        for i in 0..m {
            let sii = s[i][i][f].re;
            for j in 0..m {
                va[j][i][f] = cols[j][i].norm();
                vc[i][j][f] = if sii > 0.0 { (cols[j][i].norm_sqr() * lam[j] / sii).clamp(0.0, 1.0) } else { 0.0 };
            }
        }
        ev.push(lam);
        vecs.push(cols);
    }
    Ok(Pca { frequencies: freqs, eigenvalues: ev, virtual_coherence: vc, vectors_abs: va, vectors: vecs })
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn needs_gear(&self) -> bool {
        false
    }

    fn cost(&self, ctx: &CheckCtx) -> crate::input::budget::Cost {
        let Some(r) = ctx.recordings.iter().find(|r| r.id == self.recording.value) else { return Default::default() };
        let m = self.channels.as_ref().map_or(r.channels.len(), |c| c.value.len()) as f64;
        let nf = (r.sample_rate_hz / self.resolution_hz.value.max(1e-300) / 2.0 + 1.0).min(1e12);
        // Per frequency: the cross-spectral matrix, its eigenvectors (complex and magnitudes) and the
        // virtual coherences.
        let bytes = nf * m * m * (16.0 * 3.0 + 8.0 * 2.0);
        let segments = r.channels.first().map_or(0.0, |c| c.1.len() as f64) / (nf * 2.0) * 2.0;
        let flops = nf * (30.0 * m.powi(3) + segments * m * m * 8.0);
        crate::input::budget::Cost::of(&self.resolution_hz, "resolution_hz", bytes, flops, format!("{nf:.0} frequencies × {m:.0}² channel pairs"))
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let ids = S { value: vec![self.recording.value.clone()], referenced: self.recording.referenced, defined: self.recording.defined };
        let r = check_recordings(ctx, &ids, "recording")?[0];
        check_welch(ctx, r, &self.resolution_hz)?;
        let chans: Vec<String> = self.channels.as_ref().map(|c| c.value.clone()).unwrap_or_else(|| r.channels.iter().map(|c| c.0.clone()).collect());
        if chans.len() < 2 {
            return Err(ctx.error(&self.recording, "channels", "PCA needs at least two channels", None));
        }
        if let Some(ch) = &self.channels {
            for c in &ch.value {
                if r.channel(c).is_none() {
                    return Err(ctx.error(ch, "channels", format!("recording `{}` has no channel `{c}`", r.id), None));
                }
            }
        }
        if let Some(n) = self.noise_floor_db.as_ref().filter(|n| !(0.0..=200.0).contains(&n.value)) {
            return Err(ctx.error(n, "noise_floor_db", format!("must be from 0 (draw everything) to 200 dB, got {}", n.value), None));
        }
        if let Some(b) = &self.bands {
            for (name, [lo, hi]) in &b.value.0 {
                if !(lo.is_finite() && hi.is_finite() && *lo >= 0.0 && lo < hi && *hi <= r.sample_rate_hz / 2.0) {
                    return Err(ctx.error(b, &format!("bands.{name}"), format!("needs [low, high] within 0 to {} Hz", r.sample_rate_hz / 2.0), None));
                }
            }
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let r = ctx.recordings.iter().find(|r| r.id == self.recording.value).ok_or_else(|| Error::Internal("recording vanished".into()))?;
        let names: Vec<String> = self.channels.as_ref().map(|c| c.value.clone()).unwrap_or_else(|| r.channels.iter().map(|c| c.0.clone()).collect());
        let chans: Vec<&[f64]> = names.iter().map(|n| r.channel(n).expect("checked")).collect();
        let w = Welch::for_resolution(r.sample_rate_hz, self.resolution_hz.value);
        let p = pca(&w, &chans)?;
        let m = names.len();
        let f = &p.frequencies;
        // Band summary (section 6.5.7).
        let mut bands = Vec::new();
        if let Some(b) = &self.bands {
            for (name, [lo, hi]) in &b.value.0 {
                let idx: Vec<usize> = (0..f.len()).filter(|&k| f[k] >= *lo && f[k] <= *hi).collect();
                if idx.is_empty() {
                    continue;
                }
                let share: Vec<f64> = (0..m).map(|j| idx.iter().map(|&k| p.eigenvalues[k][j]).sum::<f64>()).collect();
                let total: f64 = share.iter().sum::<f64>().max(1e-300);
                let (dom, dshare) = share.iter().enumerate().fold((0, 0.0), |a, (j, s)| if *s > a.1 { (j, *s) } else { a });
                // The channel the component relates to: the largest power share |v_ij|²·λ_j over the band.
                let power: Vec<f64> = (0..m).map(|i| idx.iter().map(|&k| p.vectors_abs[dom][i][k].powi(2) * p.eigenvalues[k][dom]).sum::<f64>()).collect();
                let Some(ch) = (0..m).max_by(|&a, &b2| power[a].total_cmp(&power[b2])) else { continue };
                let vcm = idx.iter().map(|&k| p.virtual_coherence[ch][dom][k]).sum::<f64>() / idx.len() as f64;
                // The frequency in the band where the dominant component peaks.
                let Some(kpk) = idx.iter().copied().max_by(|&a, &b2| p.eigenvalues[a][dom].total_cmp(&p.eigenvalues[b2][dom])) else { continue };
                bands.push(Band { band: name.clone(), from_hz: *lo, to_hz: *hi, dominant_component: dom + 1, share: dshare / total, channel: names[ch].clone(), mean_virtual_coherence: vcm, peak_hz: f[kpk] });
            }
        }
        // The noise floor: the median over frequency (0 Hz aside) of the smallest eigenvalue.
        let mut smallest: Vec<f64> = p.eigenvalues.iter().skip(1).filter_map(|e| e.last().copied()).filter(|v| v.is_finite()).collect();
        smallest.sort_by(f64::total_cmp);
        let noise_floor = smallest.get(smallest.len() / 2).copied().unwrap_or(0.0);
        let res = Results {
            noise_floor,
            noise_floor_db: self.noise_floor_db.as_ref().map_or(10.0, |n| n.value),
            recording: r.id.clone(),
            frequencies_hz: f.clone(),
            channels: names,
            eigenvalues: p.eigenvalues,
            virtual_coherence: p.virtual_coherence,
            eigenvector_abs: p.vectors_abs,
            bands,
            nperseg: w.nperseg,
            resolution_hz: w.fs / w.nperseg as f64,
            markers: gear_markers(ctx.plant, r, 2).into_iter().map(|(frequency_hz, label)| super::common::Marker { frequency_hz, label }).collect(),
            max_frequency_hz: self.max_frequency_hz.as_ref().map(|x| x.value).unwrap_or(w.fs / 2.0),
        };
        Ok(res)
    }
}

/// Principal components of the channels' cross-spectral matrix.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The recording.
    pub recording: String,
    /// The frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// The channels, in order.
    pub channels: Vec<String>,
    /// Per frequency, the eigenvalues in descending order, unit²/Hz.
    pub eigenvalues: Vec<Vec<f64>>,
    /// virtual_coherence[channel][component][frequency].
    pub virtual_coherence: Vec<Vec<Vec<f64>>>,
    /// eigenvector_abs[component][channel][frequency].
    pub eigenvector_abs: Vec<Vec<Vec<f64>>>,
    /// The band summaries.
    pub bands: Vec<Band>,
    /// Samples per Welch segment.
    pub nperseg: usize,
    /// Frequency resolution, Hz.
    pub resolution_hz: f64,
    /// Frequencies marked on the plots.
    pub markers: Vec<super::common::Marker>,
    /// The plots' upper frequency, Hz.
    pub max_frequency_hz: f64,
    /// The noise floor: the median over frequency of the smallest eigenvalue, unit²/Hz.
    pub noise_floor: f64,
    /// A component's coherence and eigenvector are drawn where its eigenvalue is this many dB above the
    /// noise floor (0: everywhere).
    pub noise_floor_db: f64,
}

/// The dominant component of one band.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Band {
    /// Its name.
    pub band: String,
    /// Low edge, Hz.
    pub from_hz: f64,
    /// High edge, Hz.
    pub to_hz: f64,
    /// The dominant component (1-based).
    pub dominant_component: usize,
    /// Its share of the summed eigenvalues.
    pub share: f64,
    /// The channel carrying most of its power.
    pub channel: String,
    /// Their mean virtual coherence.
    pub mean_virtual_coherence: f64,
    /// Where the component peaks, Hz.
    pub peak_hz: f64,
}

/// The text, the band table and the three figures.
pub fn present(p: &Results) -> Vec<Block> {
    let (f, names) = (&p.frequencies_hz, &p.channels);
    let m = names.len();
    let mut blocks = vec![Block::Text(format!(
        "Cross-spectral matrix of {} channels of `{}` by Welch ({} samples per segment, {} Hz resolution, Hamming, 50 % overlap), eigen-decomposed at each of {} frequencies; principal components in descending order of eigenvalue. Virtual coherence γ²_ij = |v_ij|²·λ_j/S_ii (eq. 6.5) sums to 1 over the components for each channel.",
        m, p.recording, p.nperseg, num::short(p.resolution_hz), f.len()
    ))];
    if !p.bands.is_empty() {
        blocks.push(Block::Table(Table::new(
            "Per band: the dominant principal component (share of the summed eigenvalues), the channel carrying most of its power (largest |v_ij|²·λ_j) with their mean virtual coherence, and where it peaks (cf. thesis 6.5.7)",
            vec!["Band".into(), Column::split("Range (Hz)", &["from_hz", "to_hz"]), Column::keyed("Dominant", "dominant_component"), Column::keyed("Share (%)", "share_percent"), "Channel".into(), "Mean virtual coherence".into(), "Peak (Hz)".into()],
            p.bands.iter().map(|b| vec![Cell::text(b.band.clone()), Cell::values(&[b.from_hz, b.to_hz], format!("{}–{}", num::short(b.from_hz), num::short(b.to_hz))), Cell::num(b.dominant_component as f64, format!("PC{}", b.dominant_component)), Cell::fixed(100.0 * b.share, 1), Cell::text(b.channel.clone()), Cell::fixed(b.mean_virtual_coherence, 3), Cell::fixed(b.peak_hz, 1)]).collect(),
        )));
    }
    let fmax = p.max_frequency_hz;
    let markers: Vec<(f64, String)> = p.markers.iter().map(|m| (m.frequency_hz, m.label.clone())).collect();
    let mut ev_plot = XyPlot::new("Principal-component spectra (eigenvalues)", "Frequency (Hz)", "Eigenvalue (dB re 1 unit²/Hz)", (0..m).map(|j| Series { name: format!("PC{}", j + 1), colour: j, points: f.iter().enumerate().skip(1).map(|(k, x)| (*x, 10.0 * p.eigenvalues[k][j].max(1e-300).log10())).collect(), style: Style::Line }).collect());
    ev_plot.x_range = Some((0.0, fmax));
    ev_plot.markers = markers;
    // Where a component is at the noise floor its coherence and shape are noise: drawn only above it.
    let threshold = p.noise_floor * 10f64.powf(p.noise_floor_db / 10.0);
    let masked = p.noise_floor_db > 0.0 && p.noise_floor > 0.0;
    let above = |k: usize, j: usize| !masked || p.eigenvalues[k][j] >= threshold;
    if masked {
        let db = 10.0 * threshold.log10();
        ev_plot.lines.push(crate::plot::RefLine { name: format!("noise floor + {} dB", num::short(p.noise_floor_db)), from: (0.0, db), to: (fmax, db), colour: 7, dash: 1 });
    }
    let mask_note = if masked {
        format!("; drawn only where the component's eigenvalue is at least {} dB above the noise floor ({} dB re 1 unit²/Hz, the median of the smallest eigenvalue; dashed in the eigenvalue plot): below it the component is noise and so are its coherence and shape", num::short(p.noise_floor_db), num::fixed(10.0 * p.noise_floor.log10(), 1))
    } else {
        String::new()
    };
    blocks.push(Block::Figures { caption: "Eigenvalues of the cross-spectral matrix in descending order (cf. figure 6-18b)".into(), plots: vec![Plot::Xy(ev_plot)] });
    let shown = |j: usize, v: &[f64]| -> Vec<(f64, f64)> { f.iter().zip(v).enumerate().skip(1).map(|(k, (x, y))| (*x, if above(k, j) { *y } else { f64::NAN })).collect() };
    let vc_plots = (0..m)
        .map(|i| {
            let mut pl = XyPlot::new(format!("Virtual coherence with {}", names[i]), "Frequency (Hz)", "Virtual coherence (–)", (0..m).map(|j| Series { name: format!("PC{}", j + 1), colour: j, points: shown(j, &p.virtual_coherence[i][j]), style: Style::Line }).collect());
            pl.x_range = Some((0.0, fmax));
            pl.y_range = Some((0.0, 1.05));
            Plot::Xy(pl)
        })
        .collect();
    blocks.push(Block::Figures { caption: format!("Virtual coherence of each principal component with each channel (cf. figures 6-19, 6-20){mask_note}"), plots: vc_plots });
    let vec_plots = (0..m.min(2))
        .map(|j| {
            let mut pl = XyPlot::new(format!("|eigenvector| of PC{}", j + 1), "Frequency (Hz)", "|v_ij| (–)", (0..m).map(|i| Series { name: names[i].clone(), colour: i, points: shown(j, &p.eigenvector_abs[j][i]), style: Style::Line }).collect());
            pl.x_range = Some((0.0, fmax));
            pl.y_range = Some((0.0, 1.05));
            Plot::Xy(pl)
        })
        // A component at the noise floor everywhere has no shape to draw.
        .filter(Plot::shows_data)
        .collect();
    let vec_plots: Vec<Plot> = vec_plots;
    if !vec_plots.is_empty() {
        blocks.push(Block::Figures { caption: format!("Absolute eigenvector components of the first principal components (cf. figures 6-21, 6-22){mask_note}"), plots: vec_plots });
    }
    blocks
}
