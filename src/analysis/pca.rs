//! `kind: pca` — principal components of synchronised channels (thesis 6.5, eqs. 6.3–6.6): the Welch
//! cross-spectral matrix S(f), its Hermitian eigen-decomposition at every frequency (eigenvalues in
//! descending order are the principal-component spectra), the virtual coherence of every component with
//! every channel, γ²_ij(f) = |v_ij|²·λ_j / S_ii (which sums to 1 over the components), and the absolute
//! eigenvector components; per frequency band, the dominant component and the channel it relates to.

use super::spectra::{check_recordings, check_welch, gear_markers};
use super::{Analysis, Block, Output, RunCtx, Table};
use crate::error::{Error, Result};
use crate::num;
use crate::numerics::spectral::Welch;
use crate::numerics::C64;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::spec::recordings::Ordered;
use crate::spec::{CheckCtx, S};
use faer::{Mat, Side};
use serde::Deserialize;
use serde_json::json;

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
        let e = a.self_adjoint_eigen(Side::Lower).map_err(|e| Error::Numerical(format!("eigensolver failed at {} Hz: {e:?}", freqs[f])))?;
        // faer sorts ascending; principal components are descending.
        let lam: Vec<f64> = (0..m).rev().map(|j| e.S()[j].re.max(0.0)).collect();
        let u = e.U();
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

impl Analysis for Spec {
    fn needs_gear(&self) -> bool {
        false
    }

    fn cost(&self, ctx: &CheckCtx) -> crate::spec::budget::Cost {
        let Some(r) = ctx.recordings.iter().find(|r| r.id == self.recording.value) else { return Default::default() };
        let m = self.channels.as_ref().map_or(r.channels.len(), |c| c.value.len()) as f64;
        let nf = (r.sample_rate_hz / self.resolution_hz.value.max(1e-300) / 2.0 + 1.0).min(1e12);
        // Per frequency: the cross-spectral matrix, its eigenvectors (complex and magnitudes) and the
        // virtual coherences.
        let bytes = nf * m * m * (16.0 * 3.0 + 8.0 * 2.0);
        let segments = r.channels.first().map_or(0.0, |c| c.1.len() as f64) / (nf * 2.0) * 2.0;
        let flops = nf * (30.0 * m.powi(3) + segments * m * m * 8.0);
        crate::spec::budget::Cost::of(&self.resolution_hz, "resolution_hz", bytes, flops, format!("{nf:.0} frequencies × {m:.0}² channel pairs"))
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
        if let Some(b) = &self.bands {
            for (name, [lo, hi]) in &b.value.0 {
                if !(lo.is_finite() && hi.is_finite() && *lo >= 0.0 && lo < hi && *hi <= r.sample_rate_hz / 2.0) {
                    return Err(ctx.error(b, &format!("bands.{name}"), format!("needs [low, high] within 0 to {} Hz", r.sample_rate_hz / 2.0), None));
                }
            }
        }
        Ok(())
    }

    fn run(&self, ctx: &RunCtx) -> Result<Output> {
        let r = ctx.recordings.iter().find(|r| r.id == self.recording.value).ok_or_else(|| Error::Numerical("recording vanished".into()))?;
        let names: Vec<String> = self.channels.as_ref().map(|c| c.value.clone()).unwrap_or_else(|| r.channels.iter().map(|c| c.0.clone()).collect());
        let chans: Vec<&[f64]> = names.iter().map(|n| r.channel(n).expect("checked")).collect();
        let w = Welch::for_resolution(r.sample_rate_hz, self.resolution_hz.value);
        let p = pca(&w, &chans)?;
        let m = names.len();
        let f = &p.frequencies;
        let mut data = serde_json::Map::new();
        data.insert("recording".into(), json!(r.id));
        data.insert("frequencies_hz".into(), json!(f));
        data.insert("channels".into(), json!(names));
        data.insert("eigenvalues".into(), json!(p.eigenvalues));
        data.insert("virtual_coherence".into(), json!(p.virtual_coherence));
        data.insert("eigenvector_abs".into(), json!(p.vectors_abs));
        let mut blocks = vec![Block::Text(format!(
            "Cross-spectral matrix of {} channels of `{}` by Welch ({} samples per segment, {} Hz resolution, Hamming, 50 % overlap), eigen-decomposed at each of {} frequencies; principal components in descending order of eigenvalue. Virtual coherence γ²_ij = |v_ij|²·λ_j/S_ii (eq. 6.5) sums to 1 over the components for each channel.",
            m, r.id, w.nperseg, num::short(w.fs / w.nperseg as f64), f.len()
        ))];
        // Band summary (section 6.5.7).
        let mut band_json = Vec::new();
        if let Some(b) = &self.bands {
            let mut rows = Vec::new();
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
                let ch = (0..m).max_by(|&a, &b2| power[a].total_cmp(&power[b2])).expect("channels");
                let vcm = idx.iter().map(|&k| p.virtual_coherence[ch][dom][k]).sum::<f64>() / idx.len() as f64;
                // The frequency in the band where the dominant component peaks.
                let kpk = idx.iter().copied().max_by(|&a, &b2| p.eigenvalues[a][dom].total_cmp(&p.eigenvalues[b2][dom])).expect("non-empty");
                rows.push(vec![name.clone(), format!("{}–{}", num::short(*lo), num::short(*hi)), format!("PC{}", dom + 1), num::fixed(100.0 * dshare / total, 1), names[ch].clone(), num::fixed(vcm, 3), num::fixed(f[kpk], 1)]);
                band_json.push(json!({"band": name, "from_hz": lo, "to_hz": hi, "dominant_component": dom + 1, "share": dshare / total, "channel": names[ch], "mean_virtual_coherence": vcm, "peak_hz": f[kpk]}));
            }
            blocks.push(Block::Table(Table {
                caption: "Per band: the dominant principal component (share of the summed eigenvalues), the channel carrying most of its power (largest |v_ij|²·λ_j) with their mean virtual coherence, and where it peaks (cf. thesis 6.5.7)".into(),
                columns: vec!["Band".into(), "Range (Hz)".into(), "Dominant".into(), "Share (%)".into(), "Channel".into(), "Mean virtual coherence".into(), "Peak (Hz)".into()],
                rows,
            }));
        }
        data.insert("bands".into(), json!(band_json));
        let fmax = self.max_frequency_hz.as_ref().map(|x| x.value).unwrap_or(w.fs / 2.0);
        let markers = gear_markers(ctx.plant, r, 2);
        let mut ev_plot = XyPlot::new("Principal-component spectra (eigenvalues)", "Frequency (Hz)", "Eigenvalue (dB re 1 unit²/Hz)", (0..m).map(|j| Series { name: format!("PC{}", j + 1), colour: j, points: f.iter().enumerate().skip(1).map(|(k, x)| (*x, 10.0 * p.eigenvalues[k][j].max(1e-300).log10())).collect(), style: Style::Line }).collect());
        ev_plot.x_range = Some((0.0, fmax));
        ev_plot.markers = markers.clone();
        blocks.push(Block::Figures { caption: "Eigenvalues of the cross-spectral matrix in descending order (cf. figure 6-18b)".into(), plots: vec![Plot::Xy(ev_plot)] });
        let vc_plots = (0..m)
            .map(|i| {
                let mut pl = XyPlot::new(format!("Virtual coherence with {}", names[i]), "Frequency (Hz)", "Virtual coherence (–)", (0..m).map(|j| Series { name: format!("PC{}", j + 1), colour: j, points: f.iter().copied().zip(p.virtual_coherence[i][j].iter().copied()).skip(1).collect(), style: Style::Line }).collect());
                pl.x_range = Some((0.0, fmax));
                pl.y_range = Some((0.0, 1.05));
                Plot::Xy(pl)
            })
            .collect();
        blocks.push(Block::Figures { caption: "Virtual coherence of each principal component with each channel (cf. figures 6-19, 6-20)".into(), plots: vc_plots });
        let vec_plots = (0..m.min(2))
            .map(|j| {
                let mut pl = XyPlot::new(format!("|eigenvector| of PC{}", j + 1), "Frequency (Hz)", "|v_ij| (–)", (0..m).map(|i| Series { name: names[i].clone(), colour: i, points: f.iter().copied().zip(p.vectors_abs[j][i].iter().copied()).skip(1).collect(), style: Style::Line }).collect());
                pl.x_range = Some((0.0, fmax));
                pl.y_range = Some((0.0, 1.05));
                Plot::Xy(pl)
            })
            .collect();
        blocks.push(Block::Figures { caption: "Absolute eigenvector components of the first principal components (cf. figures 6-21, 6-22)".into(), plots: vec_plots });
        Ok(Output { data, blocks })
    }
}
