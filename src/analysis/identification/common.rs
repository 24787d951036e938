//! What the identification chapter's kinds share: the one-mode rational fit of a measured FRF and the
//! measured modes (a UFF file of modes, or an identification of this spec) with their pairing.

use crate::analysis::RunCtx;
use crate::error::{Error, Result};
use crate::input::{CheckCtx, S};
use crate::numerics::{Mat, C64};
use crate::numerics::identify::Pole;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// SDOF-plus-residual fit H = A/(λ − ω²) + R with λ = ω_r²(1 + iη), linear in (λ, C = A + λR, R):
/// H·λ − C + R·ω² = H·ω², solved in least squares. Returns (ω_r², η, A).
pub fn rational_fit(f: &[f64], h: &[C64]) -> Result<(f64, f64, C64)> {
    let n = h.len();
    let w2: Vec<f64> = f.iter().map(|x| (std::f64::consts::TAU * x).powi(2)).collect();
    let scale = w2.iter().fold(0.0f64, |a, b| a.max(*b)).max(1e-300);
    // Columns scaled to comparable size (ω² by its maximum).
    let a = Mat::<C64>::from_fn(n, 3, |i, j| match j {
        0 => h[i],
        1 => C64::new(-1.0 / scale, 0.0),
        _ => C64::new(w2[i] / scale, 0.0),
    });
    let b = Mat::<C64>::from_fn(n, 1, |i, _| h[i] * (w2[i] / scale));
    // Columns to unit norm, then QR least squares (the normal equations lose the small modes).
    let norms: Vec<f64> = (0..3).map(|j| (0..n).map(|i| a[(i, j)].norm_sqr()).sum::<f64>().sqrt().max(1e-300)).collect();
    let an = Mat::<C64>::from_fn(n, 3, |i, j| a[(i, j)] / norms[j]);
    let y = crate::numerics::least_squares_complex(&an, &b);
    let x = Mat::<C64>::from_fn(3, 1, |j, _| y[(j, 0)] / norms[j]);
    let lam = x[(0, 0)] * scale;
    if !(lam.re > 0.0 && lam.re.is_finite() && lam.im.is_finite()) {
        return Err(Error::InsufficientData("the SDOF fit found no resonance in the band".into()));
    }
    let r = x[(2, 0)];
    Ok((lam.re, lam.im / lam.re, x[(1, 0)] - lam * r))
}

/// How measured modes of a file are paired with the predicted ones.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Pairing {
    /// Each measured mode with the nearest predicted frequency not yet taken, closest pairs first.
    Nearest,
    /// By the file's mode numbers.
    Number,
    /// By the MAC of the identified shapes with the model's at the channels' coordinates (each mode once,
    /// highest MAC first, at or above `mac_threshold`, the frequencies within `mac_frequency_window`):
    /// the modes of a `modal_identification` analysis (`identification: <id>`).
    Mac,
}

/// `measured_modes: {file, pairing}`: modes from a UFF file (datasets 55, as test software exports them);
/// or `{identification, pairing: mac}`: the modes a `modal_identification` analysis of this spec
/// identified, paired by their shapes.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ModesFile {
    /// The UFF file, relative to the spec.
    #[serde(default)]
    pub file: Option<S<String>>,
    /// Or the id of a `modal_identification` analysis whose channels name their model coordinates, or a
    /// list of them (e.g. one per band).
    #[serde(default)]
    pub identification: Option<S<Ids>>,
    /// `nearest` (default for a file), `number`, or `mac` (default for an identification).
    #[serde(default)]
    pub pairing: Option<S<Pairing>>,
    /// The least MAC of a pair (default 0.8).
    #[serde(default)]
    pub mac_threshold: Option<S<f64>>,
    /// The largest relative frequency difference of a MAC pair (default 0.2).
    #[serde(default)]
    pub mac_frequency_window: Option<S<f64>>,
}

/// One analysis id or several.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum Ids {
    /// One id.
    One(String),
    /// Several.
    Many(Vec<String>),
}

impl Ids {
    fn list(&self) -> Vec<String> {
        match self {
            Ids::One(s) => vec![s.clone()],
            Ids::Many(v) => v.clone(),
        }
    }
}

/// A measured mode paired with a predicted one: (predicted mode, 1-based; measured Hz; MAC if by shape).
pub(crate) type Paired = (usize, f64, Option<f64>);

impl ModesFile {
    pub(crate) fn path(&self, spec_path: &std::path::Path) -> Option<std::path::PathBuf> {
        let base = spec_path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(std::path::Path::new("."));
        self.file.as_ref().map(|f| base.join(&f.value))
    }

    fn pairing(&self) -> Pairing {
        self.pairing.as_ref().map(|p| p.value).unwrap_or(if self.identification.is_some() { Pairing::Mac } else { Pairing::Nearest })
    }

    /// The measured modes paired with the predicted ones (`predicted`: the model's undamped modes).
    /// `modes_of` gives the modes of a file: read by the loader at check time, the loaded ones at run time.
    pub(crate) fn pairs(
        &self,
        ctx: Option<&RunCtx>,
        modes_of: impl Fn(&std::path::Path) -> Result<Vec<crate::recording::uff::Mode>>,
        spec_path: &std::path::Path,
        predicted: &[crate::model::modes::Mode],
    ) -> Result<Vec<Paired>> {
        if let Some(id) = &self.identification {
            let ctx = ctx.ok_or_else(|| crate::error::Error::Internal("the identification runs with the analyses".into()))?;
            // Every identification's modes with their MAC against every predicted mode at its channels.
            let (mut freq, mut mac) = (Vec::new(), Vec::new());
            for name in id.value.list() {
                let a = ctx.peers.analysis(&name).ok_or_else(|| crate::error::Error::Internal(format!("no analysis `{name}`")))?;
                let found = a.mode_source().ok_or_else(|| Error::Internal(format!("analysis `{name}` identifies no modes")))?.identified_modes(ctx)?;
                let at = |v: &[crate::numerics::C64]| -> Vec<crate::numerics::C64> { found.coordinates.iter().map(|&i| v[i]).collect() };
                let ident: Vec<Vec<crate::numerics::C64>> = found.modes.iter().map(|m| m.2.clone()).collect();
                let model: Vec<Vec<crate::numerics::C64>> = predicted.iter().map(|m| at(&m.shape)).collect();
                mac.extend(crate::numerics::mac::mac_matrix(&ident, &model, None));
                freq.extend(found.modes.iter().map(|m| m.0));
            }
            let thr = self.mac_threshold.as_ref().map_or(0.8, |t| t.value);
            let window = self.mac_frequency_window.as_ref().map_or(0.2, |w| w.value);
            let fmax = predicted.iter().map(|m| m.frequency_hz).fold(0.0, f64::max);
            let pairs = crate::numerics::mac::pair_by_mac(&mac, thr, |i, j| {
                let (fi, fp) = (freq[i], predicted[j].frequency_hz);
                fp > 1e-6 * fmax.max(1.0) && (fp - fi).abs() <= window * fi
            });
            return Ok(pairs.into_iter().map(|(i, j, v)| (j + 1, freq[i], Some(v))).collect());
        }
        let Some(p) = self.path(spec_path) else { return Ok(Vec::new()) };
        let modes = modes_of(&p)?;
        let predicted: Vec<f64> = predicted.iter().map(|m| m.frequency_hz).collect();
        Ok(match self.pairing() {
            Pairing::Number => modes.iter().filter(|m| (1..=predicted.len()).contains(&m.number)).map(|m| (m.number, m.frequency_hz, None)).collect(),
            Pairing::Nearest | Pairing::Mac => {
                let mut cand: Vec<(f64, usize, usize)> = Vec::new();
                for (mi, m) in modes.iter().enumerate() {
                    for (pi, f) in predicted.iter().enumerate() {
                        cand.push(((f - m.frequency_hz).abs() / m.frequency_hz.max(1e-9), mi, pi));
                    }
                }
                cand.sort_by(|a, b| a.0.total_cmp(&b.0));
                let (mut used_m, mut used_p) = (vec![false; modes.len()], vec![false; predicted.len()]);
                let mut out = Vec::new();
                for (_, mi, pi) in cand {
                    if !used_m[mi] && !used_p[pi] {
                        used_m[mi] = true;
                        used_p[pi] = true;
                        out.push((pi + 1, modes[mi].frequency_hz, None));
                    }
                }
                out
            }
        })
    }

    /// Checks the source of the modes and the pairing.
    pub(crate) fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let field = "measured_modes";
        match (&self.file, &self.identification) {
            (Some(f), Some(_)) => return Err(ctx.error(f, field, "give a UFF `file` of modes or an `identification`, not both", None)),
            (None, None) => return Err(ctx.error(ctx.kind, field, "give a UFF `file` of modes (datasets 55) or the id of a `modal_identification` analysis (`identification`)", None)),
            (Some(f), None) => {
                if let Some(p) = self.pairing.as_ref().filter(|p| p.value == Pairing::Mac) {
                    return Err(ctx.error(p, &format!("{field}.pairing"), "pairing by MAC takes the shapes of a `modal_identification` analysis (`identification: <id>`); a UFF file's modes pair by `nearest` frequency or mode `number`", None));
                }
                crate::input::resolve(ctx.source, f, &format!("{}.{field}.file", ctx.at), false)?;
                let predicted = crate::model::modes::undamped_modes(ctx.gear()?)?;
                self.pairs(None, |p| ctx.files.load_modes(p, ctx.limits.file_bytes), &ctx.source.path, &predicted).map_err(|e| e.in_field(|| format!("{}.{field}.file", ctx.at)))?;
            }
            (None, Some(id)) => {
                let ids = id.value.list();
                if ids.is_empty() {
                    return Err(ctx.error(id, &format!("{field}.identification"), "lists no analysis", None));
                }
                if let Some(missing) = ids.iter().find(|i| !ctx.identifications.contains(i)) {
                    return Err(ctx.error(
                        id,
                        &format!("{field}.identification"),
                        format!("no `modal_identification` analysis `{missing}` whose channels all name their model coordinate (`at`)"),
                        Some(if ctx.identifications.is_empty() { "add one, with `at: {body, dir}` on every channel".to_string() } else { format!("such analyses: {}", ctx.identifications.join(", ")) }),
                    ));
                }
                if let Some(p) = self.pairing.as_ref().filter(|p| p.value != Pairing::Mac) {
                    return Err(ctx.error(p, &format!("{field}.pairing"), "identified modes are paired by their shapes: `pairing: mac` (or leave it out)", None));
                }
            }
        }
        if let Some(t) = &self.mac_threshold {
            if !(t.value > 0.0 && t.value <= 1.0) {
                return Err(ctx.error(t, &format!("{field}.mac_threshold"), format!("must be a MAC between 0 and 1, got {}", t.value), None));
            }
        }
        if let Some(w) = &self.mac_frequency_window {
            if !(w.value > 0.0 && w.value.is_finite()) {
                return Err(ctx.error(w, &format!("{field}.mac_frequency_window"), format!("must be a positive fraction (0.2 for 20 %), got {}", w.value), None));
            }
        }
        Ok(())
    }
}

/// The labels of a MAC matrix's modes: each mode's natural frequency in Hz, to whole hertz from 100 Hz and
/// three significant figures below, with more decimals where two modes would share a label (the figure's
/// data CSV is keyed by them), so the matrix reads in the units the modes are known by.
pub fn frequency_labels(frequencies_hz: impl IntoIterator<Item = f64>) -> Vec<String> {
    let f: Vec<f64> = frequencies_hz.into_iter().collect();
    let at = |extra: usize| -> Vec<String> {
        f.iter()
            .map(|&x| if x.abs() >= 100.0 { crate::num::fixed(x, extra) } else { crate::num::sig(x, 3 + extra) })
            .collect()
    };
    (0..4)
        .map(at)
        .find(|l| l.iter().collect::<std::collections::HashSet<_>>().len() == l.len())
        .unwrap_or_else(|| at(4))
}

/// How a pole compares with the nearest pole of the order below.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// No pole of the order below within the frequency tolerance.
    New,
    /// Frequency stable only.
    Frequency,
    /// Frequency and damping stable.
    Damping,
    /// Frequency and participation vector stable (damping not).
    Vector,
    /// Stable in every criterion.
    Stable,
}

impl Status {
    pub(crate) fn name(self) -> &'static str {
        match self {
            Status::New => "new",
            Status::Frequency => "stable in frequency",
            Status::Damping => "in frequency and damping",
            Status::Vector => "in frequency and vector",
            Status::Stable => "stable in every criterion",
        }
    }
}

/// The least number of orders a cluster of poles spans to be a mode: `min_orders`, and 40 % of the orders
/// (a noise pole that the fit places at some orders in a row stays below it).
pub(crate) fn cluster_size(min_orders: usize, max_order: usize) -> usize {
    min_orders.max((0.4 * max_order as f64).ceil() as usize)
}

/// How poles are selected automatically.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum AutoSelection {
    /// Poles stable over `min_orders` successive orders, at the order that has most.
    Runs,
    /// Clusters of frequency-stable poles across orders.
    Clusters,
}

/// Each order's poles classified against the nearest pole of the order below (frequency, damping and, with
/// several references, participation-vector tolerances `tol`), with the number of successive orders each
/// has been stable in every criterion.
pub(crate) fn statuses(orders: &[Vec<Pole>], tol: (f64, f64, f64), m: usize) -> Vec<Vec<(Status, usize)>> {
    let (tf, tz, tv) = tol;
    let mut status: Vec<Vec<(Status, usize)>> = Vec::with_capacity(orders.len());
    for (k, poles) in orders.iter().enumerate() {
        let below: &[Pole] = if k == 0 { &[] } else { &orders[k - 1] };
        let st: Vec<(Status, usize)> = poles
            .iter()
            .map(|pl| {
                let fr = pl.frequency_hz();
                let near = below.iter().enumerate().min_by(|a, b| (a.1.frequency_hz() - fr).abs().total_cmp(&(b.1.frequency_hz() - fr).abs()));
                let Some((bi, q)) = near else { return (Status::New, 0) };
                if (q.frequency_hz() - fr).abs() > tf * fr {
                    return (Status::New, 0);
                }
                let z_ok = (q.damping_ratio() - pl.damping_ratio()).abs() <= tz * pl.damping_ratio().abs().max(1e-12);
                let v_ok = m == 1 || 1.0 - crate::numerics::mac::mac(&pl.participation, &q.participation) <= tv;
                let s = match (z_ok, v_ok) {
                    (true, true) => Status::Stable,
                    (true, false) => Status::Damping,
                    (false, true) if m > 1 => Status::Vector,
                    _ => Status::Frequency,
                };
                let run = if s == Status::Stable { 1 + status[k - 1][bi].1 } else { 0 };
                (s, run)
            })
            .collect();
        status.push(st);
    }
    status
}

/// Each representative pole's (order index, pole index) and the size of its cluster.
pub(crate) type ClusterSizes = std::collections::HashMap<(usize, usize), usize>;

/// The automatic selection by clusters ([`crate::numerics::identify::cluster_poles`]): the frequency-stable
/// poles inside the band less its outer 1 % at either end, clusters of at least `need` poles within the
/// relative frequency tolerance `tf`; each cluster's representative pole ([`crate::numerics::identify::representative`],
/// from the stable poles of the upper half of its orders) and its size; clusters without a
/// pole stable in every criterion are left out.
pub(crate) fn cluster_picks(
    orders: &[Vec<Pole>],
    status: &[Vec<(Status, usize)>],
    [lo, hi]: [f64; 2],
    tf: f64,
    need: usize,
) -> (Vec<(usize, usize)>, ClusterSizes) {
    use crate::numerics::identify;
    let edge = 0.01 * (hi - lo);
    let keep = |k: usize, i: usize| {
        let f = orders[k][i].frequency_hz();
        status[k][i].0 != Status::New && f >= lo + edge && f <= hi - edge
    };
    let mut sizes = std::collections::HashMap::new();
    let picks = identify::cluster_poles(orders, keep, tf, need)
        .iter()
        // A cluster none of whose poles is stable in every criterion is a pole drifting with the order
        // (its shape or damping never settles), not a mode.
        .filter(|m| m.iter().any(|&(k, i)| status[k][i].0 == Status::Stable))
        .map(|m| {
            // The upper half of the cluster's orders first: there the estimates have converged with the order.
            let mut ks: Vec<usize> = m.iter().map(|&(k, _)| k).collect();
            ks.sort_unstable();
            let mid = ks[ks.len() / 2];
            let rank = |k: usize, i: usize| u8::from(k >= mid) + u8::from(status[k][i].0 == Status::Stable && k >= mid);
            let r = identify::representative(orders, m, rank);
            sizes.insert(r, m.len());
            r
        })
        .collect();
    (picks, sizes)
}
