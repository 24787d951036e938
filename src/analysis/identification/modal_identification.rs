//! `kind: modal_identification` — several modes at once from one or more FRFs (measured, estimated by
//! `frf_estimate`, computed by `frf`, or read from UFF), beyond the thesis's one-mode circle fit: the
//! polyreference least-squares complex-frequency method (pLSCF, "PolyMAX") over a band and a range of model
//! orders, a stabilisation diagram (frequency, damping and participation-vector criteria), automatic or
//! listed pole selection, residues and mode shapes by least-squares frequency-domain fitting (LSFD) with
//! lower and upper residuals, the synthesised FRFs over the measured ones with the fit error per channel,
//! and, where each channel names the model coordinate it measures, the MAC of the identified modes against
//! the model's with pairing by MAC.

use crate::analysis::common::measured_frf::FrfFile;
use crate::numerics::mac::{mpc, mpd_deg};
use super::correlation::{ChannelFit, IdentifiedMode, ModelComparison, ShapeEntry};
use crate::analysis::{IdentifiedModes, ModeSource, Kind, Block, Cell, Column, RunCtx, Table};
use crate::error::{Error, Result};
use crate::input::budget::Cost;
use crate::input::values::CoordSpec;
use crate::input::{CheckCtx, S};
use crate::model;
use crate::num;
use super::common::{cluster_picks, cluster_size, statuses, AutoSelection, Status};
use crate::numerics::identify::{self, Frfs};
use crate::numerics::C64;
use crate::plot::{Backdrop, Mark, Plot, Series, Style, XyPlot};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// One FRF: a response channel (to one reference) and, for the MAC with the model, where it measures.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Channel {
    /// The FRF (receptance; mobility and accelerance are converted).
    pub frf: FrfFile,
    /// The response channel's name (default `channel N`).
    #[serde(default)]
    pub channel: Option<S<String>>,
    /// The reference (excitation) it is measured to (default `1`): several references make the fit
    /// polyreference, and every channel then needs an FRF to each.
    #[serde(default)]
    pub reference: Option<S<String>>,
    /// The model coordinate the channel measures, e.g. `{body: sun, dir: x}` (for the MAC with the model).
    #[serde(default)]
    pub at: Option<CoordSpec>,
}

/// `stability:` criteria between successive model orders.
#[derive(Debug, Default, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Stability {
    /// Largest relative change of the natural frequency (default 0.01).
    #[serde(default)]
    pub frequency: Option<S<f64>>,
    /// Largest relative change of the damping ratio (default 0.05).
    #[serde(default)]
    pub damping: Option<S<f64>>,
    /// Largest 1 − MAC of the participation vectors (default 0.02; several references only).
    #[serde(default)]
    pub vector: Option<S<f64>>,
    /// Automatic selection: a pole stable over at least this many successive orders (default 5).
    #[serde(default)]
    pub min_orders: Option<S<usize>>,
}

/// `modal_identification` parameters.
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// The FRFs, one per response channel (and reference).
    pub frfs: S<Vec<Channel>>,
    /// The band of the fit, Hz.
    pub band_hz: S<[f64; 2]>,
    /// The highest model order (default 40): orders 1 to it are fitted and drawn.
    #[serde(default)]
    pub max_order: Option<S<usize>>,
    /// The stability criteria.
    #[serde(default)]
    pub stability: Option<Stability>,
    /// The poles to take, by approximate frequency, Hz (default: automatic, as `selection` says).
    #[serde(default)]
    pub poles_hz: Option<S<Vec<f64>>>,
    /// The automatic selection: `clusters` (default: the diagram's frequency-stable poles clustered across
    /// orders, one pole per order in a cluster, each cluster of at least `min_orders` and of 40 % of the
    /// orders a mode; robust to damping estimates that jitter from order to order under noise, and it
    /// separates close modes that the runs merge) or `runs` (the poles stable in every criterion over
    /// `stability.min_orders` successive orders, at the order that has most).
    #[serde(default)]
    pub selection: Option<S<AutoSelection>>,
    /// Fit lower and upper residuals (the modes outside the band) with the residues (default true).
    #[serde(default)]
    pub residuals: Option<bool>,
    /// An identified mode pairs with a model mode at this MAC or above (default 0.8).
    #[serde(default)]
    pub mac_threshold: Option<S<f64>>,
    /// A pair by MAC also needs the model's frequency within this fraction of the identified one (default
    /// 0.2): a few channels cannot tell every mode apart by shape alone.
    #[serde(default)]
    pub mac_frequency_window: Option<S<f64>>,
    /// How each channel's frequency lines are weighted: `rms` (default; one weight per channel, the
    /// inverse of its RMS, so every channel counts alike and the resonances dominate within it) or
    /// `magnitude` (the inverse of the FRF's magnitude at each line: a relative error, so weak modes and
    /// anti-resonances count as much as strong resonances).
    #[serde(default)]
    pub weighting: Option<WeightingSpec>,
    /// The modes once identified (the analysis's own run, `validation` and `fit` share one fit).
    #[serde(skip)]
    #[schemars(skip)]
    identified: std::sync::OnceLock<std::sync::Arc<Results>>,
}

/// `weighting:` of the LSCF fit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum WeightingSpec {
    /// The inverse of each line's magnitude.
    Magnitude,
    /// The inverse of each channel's RMS.
    Rms,
}

const MAX_CHANNELS: usize = 256;
const MAX_ORDER: usize = 200;

impl Spec {
    fn max_order(&self) -> usize {
        self.max_order.as_ref().map_or(40, |o| o.value)
    }
    fn tol(&self) -> (f64, f64, f64, usize) {
        let s = self.stability.as_ref();
        let g = |x: Option<&S<f64>>, d: f64| x.map_or(d, |v| v.value);
        (
            g(s.and_then(|s| s.frequency.as_ref()), 0.01),
            g(s.and_then(|s| s.damping.as_ref()), 0.05),
            g(s.and_then(|s| s.vector.as_ref()), 0.02),
            s.and_then(|s| s.min_orders.as_ref()).map_or(5, |v| v.value),
        )
    }
    fn threshold(&self) -> f64 {
        self.mac_threshold.as_ref().map_or(0.8, |t| t.value)
    }
    /// The channel names, the reference names (in order of appearance) and each FRF's (output, reference).
    fn layout(&self) -> (Vec<String>, Vec<String>, Vec<(usize, usize)>) {
        let (mut outs, mut refs, mut at) = (Vec::<String>::new(), Vec::<String>::new(), Vec::new());
        for (i, c) in self.frfs.value.iter().enumerate() {
            let name = c.channel.as_ref().map_or_else(|| format!("channel {}", i + 1), |s| s.value.clone());
            let rf = c.reference.as_ref().map_or_else(|| "1".to_string(), |s| s.value.clone());
            let o = outs.iter().position(|x| *x == name).unwrap_or_else(|| {
                outs.push(name);
                outs.len() - 1
            });
            let j = refs.iter().position(|x| *x == rf).unwrap_or_else(|| {
                refs.push(rf);
                refs.len() - 1
            });
            at.push((o, j));
        }
        (outs, refs, at)
    }
}

impl Kind for Spec {
    type Results = std::sync::Arc<Results>;

    fn present(r: &std::sync::Arc<Results>) -> Vec<Block> {
        present(r)
    }

    fn needs_gear(&self) -> bool {
        false
    }

    fn inputs(&self, spec_path: &std::path::Path) -> Vec<std::path::PathBuf> {
        self.frfs.value.iter().filter_map(|c| c.frf.path(spec_path)).collect()
    }

    fn mode_source(&self) -> Option<&dyn ModeSource> {
        self.identifies_modes().then_some(self as &dyn ModeSource)
    }

    fn cost(&self, _ctx: &CheckCtx) -> Cost {
        let (outs, refs, _) = self.layout();
        let (l, m, p) = (outs.len() as f64, refs.len() as f64, self.max_order() as f64);
        // Lag sums over (assumed ≤ 100,000) frequencies, then per order the reduced normal matrix and the
        // companion eigenproblem.
        let nf = 1e5;
        let flops = nf * (2.0 * p + 1.0) * l * (m + m * m) * 8.0 + (1..=self.max_order()).map(|q| { let q = q as f64; l * m * m * (q + 1.0).powi(3) * 4.0 + 25.0 * (m * q).powi(3) }).sum::<f64>();
        let bytes = 16.0 * (l * m * m * (2.0 * p + 1.0) + (m * p).powi(2) * 4.0);
        match &self.max_order {
            Some(o) => Cost::of(o, "max_order", bytes, flops, format!("{} orders × {} channels × {} references", p, l, m)),
            None => Cost::of(&self.frfs, "frfs", bytes, flops, format!("{} orders × {} channels × {} references", p, l, m)),
        }
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let list = &self.frfs.value;
        if list.is_empty() || list.len() > MAX_CHANNELS {
            return Err(ctx.error(&self.frfs, "frfs", format!("must list 1 to {MAX_CHANNELS} FRFs, got {}", list.len()), None));
        }
        self.check_channels(ctx)?;
        let (_, refs, _) = self.layout();
        let [lo, hi] = self.band_hz.value;
        if !(lo.is_finite() && hi.is_finite() && lo >= 0.0 && lo < hi) {
            return Err(ctx.error(&self.band_hz, "band_hz", format!("needs [low, high] in Hz with 0 ≤ low < high, got [{lo}, {hi}]"), None));
        }
        if let Some(o) = &self.max_order {
            if o.value < 2 || o.value > MAX_ORDER || o.value * refs.len() > 2 * MAX_ORDER {
                return Err(ctx.error(o, "max_order", format!("must be 2 to {} (orders × references ≤ {}), got {}", MAX_ORDER.min(2 * MAX_ORDER / refs.len().max(1)), 2 * MAX_ORDER, o.value), None));
            }
        }
        if let Some(s) = &self.stability {
            for (v, name) in [(&s.frequency, "frequency"), (&s.damping, "damping"), (&s.vector, "vector")] {
                if let Some(v) = v {
                    if !(v.value > 0.0 && v.value < 1.0) {
                        return Err(ctx.error(v, &format!("stability.{name}"), format!("must be a relative tolerance between 0 and 1, got {}", v.value), None));
                    }
                }
            }
            if let Some(n) = &s.min_orders {
                if n.value < 1 || n.value >= self.max_order() {
                    return Err(ctx.error(n, "stability.min_orders", format!("must be 1 to {} (below max_order), got {}", self.max_order() - 1, n.value), None));
                }
            }
        }
        if let Some(p) = &self.poles_hz {
            if p.value.is_empty() {
                return Err(ctx.error(p, "poles_hz", "lists no pole; leave it out for the automatic selection", None));
            }
            if let Some(f) = p.value.iter().find(|f| !(f.is_finite() && **f >= lo && **f <= hi)) {
                return Err(ctx.error(p, "poles_hz", format!("{f} Hz lies outside the band {lo}–{hi} Hz"), None));
            }
        }
        if let Some(w) = &self.mac_frequency_window {
            if !(w.value > 0.0 && w.value.is_finite()) {
                return Err(ctx.error(w, "mac_frequency_window", format!("must be a positive fraction (0.2 for 20 %), got {}", w.value), None));
            }
        }
        if let Some(t) = &self.mac_threshold {
            if !(t.value > 0.0 && t.value <= 1.0) {
                return Err(ctx.error(t, "mac_threshold", format!("must be a MAC between 0 and 1, got {}", t.value), None));
            }
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<std::sync::Arc<Results>> {
        self.identified(ctx)
    }
}

impl ModeSource for Spec {
    fn identified_modes(&self, ctx: &RunCtx) -> Result<IdentifiedModes> {
        let r = self.identified(ctx)?;
        let gm = model::build(ctx.gear()?);
        Ok(IdentifiedModes {
            coordinates: self.coordinates(&gm)?,
            modes: r.modes.iter().map(|md| (md.frequency_hz, md.damping_ratio, md.shape.iter().map(|s| C64::new(s.re, s.im)).collect())).collect(),
        })
    }
}

/// The stabilisation diagram, each identified mode, the fits and the comparison with the model.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The band, Hz.
    pub band_hz: [f64; 2],
    /// The highest model order.
    pub max_order: usize,
    /// The stability tolerances: frequency, damping (relative), vector (1 − MAC), and the least number of
    /// successive stable orders of an automatically selected pole.
    pub stability: StabilityUsed,
    /// The reference names.
    pub references: Vec<String>,
    /// The weighting of the fit.
    pub weighting: WeightingSpec,
    /// How the poles were selected.
    pub selection: Selection,
    /// The order the automatic selection took its poles at.
    pub selected_order: Option<usize>,
    /// Every physical pole of every order (the stabilisation diagram).
    pub diagram: Vec<DiagramPole>,
    /// The frequencies of the band, Hz.
    pub frequencies_hz: Vec<f64>,
    /// The sum of the FRFs' magnitudes over channels and references, dB re 1 m/N (drawn behind the diagram).
    pub summed_frf_db: Vec<f64>,
    /// The identified modes, ascending in frequency.
    pub modes: Vec<IdentifiedMode>,
    /// One per FRF: its residuals, the fit error and the measured and synthesised curves.
    pub channels: Vec<ChannelFit>,
    /// The identified modes against the model's (when every channel names its coordinate and the spec has
    /// a gear).
    pub model: Option<ModelComparison>,
    /// Why no mode was identified, when the automatic selection found no pole stable enough (the diagram
    /// is still drawn and the run goes on).
    pub warning: Option<String>,
}

/// The stability tolerances used.
#[derive(Debug, Serialize, JsonSchema)]
pub struct StabilityUsed {
    /// Relative frequency change.
    pub frequency: f64,
    /// Relative damping change.
    pub damping: f64,
    /// 1 − MAC of the participation vectors.
    pub vector: f64,
    /// Successive stable orders of an automatically selected pole.
    pub min_orders: usize,
}

/// How the poles were selected.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Selection {
    /// Every pole stable over `min_orders` successive orders at the order with most of them.
    Automatic,
    /// The stable pole nearest each frequency of `poles_hz`.
    Listed,
    /// The representative pole of each cluster of frequency-stable poles across orders.
    Clusters,
}

/// One pole of the stabilisation diagram.
#[derive(Debug, Serialize, JsonSchema)]
pub struct DiagramPole {
    /// Model order.
    pub order: usize,
    /// Natural frequency, Hz.
    pub frequency_hz: f64,
    /// Damping ratio.
    pub damping_ratio: f64,
    /// Against the order below.
    pub status: Status,
    /// Successive orders (this one included) over which the pole has been stable.
    pub stable_orders: usize,
}

impl Spec {
    /// Checks the channels: each FRF complex and readable, its model coordinate (all or none), every
    /// channel's FRF to every reference once.
    fn check_channels(&self, ctx: &CheckCtx) -> Result<()> {
        let list = &self.frfs.value;
        let model = match ctx.plant {
            crate::input::Plant::Gear(g) => Some(model::build(g)),
            _ => None,
        };
        for (i, c) in list.iter().enumerate() {
            let field = format!("frfs[{i}].frf");
            c.frf.check(ctx, &field)?;
            if !c.frf.has_phase() {
                let msg = "modal identification needs complex FRFs: give `real` and `imag` columns (or a UFF file, or an estimated FRF)";
                return Err(match &c.frf.file {
                    Some(f) => ctx.error(f, &field, msg, None),
                    None => ctx.error(&self.frfs, &field, msg, None),
                });
            }
            if let Some(at) = &c.at {
                match &model {
                    Some(m) => {
                        at.resolve(ctx, m, &format!("frfs[{i}].at"))?;
                    }
                    None => {
                        return Err(ctx.error(&self.frfs, &format!("frfs[{i}].at"), "a channel's model coordinate (`at`) needs a `gear:` in the spec", Some("leave `at` out to identify without the model".into())));
                    }
                }
            }
        }
        let (outs, refs, at) = self.layout();
        for (i, pair) in at.iter().enumerate() {
            if at[..i].contains(pair) {
                let msg = format!("channel `{}` to reference `{}` is given twice", outs[pair.0], refs[pair.1]);
                let hint = Some("name each FRF's `channel` (and `reference`) so that each pair appears once".to_string());
                return Err(match &list[i].channel {
                    Some(c) => ctx.error(c, &format!("frfs[{i}].channel"), msg, hint),
                    None => ctx.error(&self.frfs, &format!("frfs[{i}]"), msg, hint),
                });
            }
        }
        if at.len() != outs.len() * refs.len() {
            let missing: Vec<String> = (0..outs.len()).flat_map(|o| (0..refs.len()).map(move |j| (o, j))).filter(|p| !at.contains(p)).map(|(o, j)| format!("{} to {}", outs[o], refs[j])).collect();
            return Err(ctx.error(&self.frfs, "frfs", format!("a polyreference fit needs every channel's FRF to every reference; missing {}", missing.join(", ")), None));
        }
        // Every channel with a coordinate names a different one; all or none have one.
        let with_at = list.iter().filter(|c| c.at.is_some()).count();
        if with_at != 0 && with_at != list.len() {
            let i = list.iter().position(|c| c.at.is_none()).unwrap_or(0);
            return Err(ctx.error(&self.frfs, &format!("frfs[{i}].at"), "give every channel its model coordinate (`at`), or none", Some("the MAC with the model compares shapes at all the channels".into())));
        }
        Ok(())
    }

    /// Whether the identified modes have shapes at model coordinates (every channel names its coordinate).
    fn identifies_modes(&self) -> bool {
        !self.frfs.value.is_empty() && self.frfs.value.iter().all(|c| c.at.is_some())
    }

    /// The identification, computed once.
    fn identified(&self, ctx: &RunCtx) -> Result<std::sync::Arc<Results>> {
        if let Some(r) = self.identified.get() {
            return Ok(r.clone());
        }
        let r = std::sync::Arc::new(self.identify(ctx)?);
        Ok(self.identified.get_or_init(|| r).clone())
    }

    /// Loads the FRFs, fits every order, classifies and selects the poles, fits the residues.
    #[allow(clippy::too_many_lines)] // 176 lines: to be split (issue #34, item 7)
    fn identify(&self, ctx: &RunCtx) -> Result<Results> {
        let (outs, refs, layout) = self.layout();
        let [lo, hi] = self.band_hz.value;
        let (tf, tz, tv, min_orders) = self.tol();
        let (l, m) = (outs.len(), refs.len());
        let mut grid: Option<Vec<f64>> = None;
        let mut h = vec![vec![Vec::new(); m]; l];
        for (i, (c, &(o, j))) in self.frfs.value.iter().zip(&layout).enumerate() {
            let meas = c.frf.load(ctx)?;
            if !meas.complex {
                return Err(Error::Unsupported(format!("frfs[{i}]: the FRF has no phase")));
            }
            let idx: Vec<usize> = (0..meas.f.len()).filter(|&k| meas.f[k] >= lo && meas.f[k] <= hi).collect();
            let f: Vec<f64> = idx.iter().map(|&k| meas.f[k]).collect();
            match &grid {
                None => grid = Some(f),
                Some(g) => {
                    if g.len() != f.len() || g.iter().zip(&f).any(|(a, b)| (a - b).abs() > 1e-9 * a.abs().max(1.0)) {
                        return Err(Error::Unsupported(format!("frfs[{i}] (`{}`) has other frequencies in the band than frfs[0]: every FRF of an identification needs the same frequency lines", outs[o])));
                    }
                }
            }
            h[o][j] = idx.iter().map(|&k| meas.h[k]).collect();
            if h[o][j].iter().any(|z: &C64| !(z.re.is_finite() && z.im.is_finite())) {
                return Err(Error::Unsupported(format!("frfs[{i}] holds a non-finite value in the band")));
            }
        }
        let f = grid.unwrap_or_default();
        let p = self.max_order();
        let need = 2 * p * m + 4;
        if f.len() < need {
            return Err(Error::InsufficientData(format!("the band {lo}–{hi} Hz holds {} frequency lines of the FRFs; order {p} with {m} reference{} needs at least {need}: widen the band or lower max_order", f.len(), if m == 1 { "" } else { "s" })));
        }
        let weighting = self.weighting.unwrap_or(WeightingSpec::Rms);
        let orders = identify::plscf(&Frfs { f: &f, h: &h, weighting: match weighting { WeightingSpec::Magnitude => identify::Weighting::Magnitude, WeightingSpec::Rms => identify::Weighting::Rms } }, p)?;
        let status = statuses(&orders, (tf, tz, tv), m);
        // Select.
        let mut warning = None;
        let clusters = !matches!(self.selection.as_ref().map(|s| s.value), Some(AutoSelection::Runs));
        let mut cluster_sizes = std::collections::HashMap::new();
        let (selection, selected_order, picks): (Selection, Option<usize>, Vec<(usize, usize)>) = match &self.poles_hz {
            None if clusters => {
                let need = cluster_size(min_orders, p);
                let (picks, sizes) = cluster_picks(&orders, &status, [lo, hi], tf, need);
                if picks.is_empty() {
                    warning = Some(format!("`band_hz` [{lo}, {hi}]: no cluster of frequency-stable poles spans {need} orders up to order {p} (`max_order`), so no mode was selected: read the diagram, then raise max_order, move or widen the band, or list the poles in `poles_hz`"));
                }
                cluster_sizes = sizes;
                (Selection::Clusters, None, picks)
            }
            None => {
                // Poles in the outer 1 % of the band at either end are left out: there the fit bends to
                // the truncated modes outside, and spurious poles gather.
                let edge = 0.01 * (hi - lo);
                let inner = |k: usize, i: usize| {
                    let f = orders[k][i].frequency_hz();
                    f >= lo + edge && f <= hi - edge
                };
                let chosen = |k: usize, i: usize| status[k][i].1 >= min_orders && inner(k, i);
                let counts: Vec<usize> = (0..status.len()).map(|k| (0..status[k].len()).filter(|&i| chosen(k, i)).count()).collect();
                let best = counts.iter().copied().max().unwrap_or(0);
                if best == 0 {
                    // Not an error: the stabilisation diagram shows what there is, and the run goes on.
                    warning = Some(format!("`band_hz` [{lo}, {hi}]: no pole in the band is stable over {min_orders} successive orders up to order {p} (`max_order`), so no mode was selected: read the diagram, then raise max_order, move or widen the band, loosen `stability`, or list the poles in `poles_hz`"));
                    (Selection::Automatic, None, Vec::new())
                } else {
                    let k = counts.iter().rposition(|&c| c == best).unwrap_or(0);
                    (Selection::Automatic, Some(k + 1), (0..orders[k].len()).filter(|&i| chosen(k, i)).map(|i| (k, i)).collect())
                }
            }
            Some(list) => {
                let mut v = Vec::new();
                for &want in &list.value {
                    // The stable pole nearest the frequency, the highest order of equals.
                    let best = status
                        .iter()
                        .enumerate()
                        .flat_map(|(k, s)| s.iter().enumerate().filter(|(_, x)| x.0 == Status::Stable).map(move |(i, _)| (k, i)))
                        .min_by(|a, b| {
                            let da = (orders[a.0][a.1].frequency_hz() - want).abs();
                            let db = (orders[b.0][b.1].frequency_hz() - want).abs();
                            da.total_cmp(&db).then(b.0.cmp(&a.0))
                        });
                    match best {
                        Some((k, i)) if (orders[k][i].frequency_hz() - want).abs() <= 0.05 * want.max(1e-9) => v.push((k, i)),
                        _ => return Err(Error::NoStablePole { band_hz: [lo, hi], max_order: p, message: format!("poles_hz: no stable pole within 5 % of {want} Hz up to order {p}: raise max_order or check the frequency against the stabilisation diagram") }),
                    }
                }
                v.sort_by(|a, b| orders[a.0][a.1].frequency_hz().total_cmp(&orders[b.0][b.1].frequency_hz()));
                v.dedup();
                (Selection::Listed, None, v)
            }
        };
        let lambdas: Vec<C64> = picks.iter().map(|&(k, i)| orders[k][i].lambda).collect();
        let residuals = self.residuals.unwrap_or(true);
        // LSFD per FRF; residues[o][j][r].
        let mut fits = Vec::new();
        let mut residues = vec![vec![Vec::new(); m]; l];
        let gm = match ctx.plant {
            crate::input::Plant::Gear(g) => Some(model::build(g)),
            _ => None,
        };
        for (&(o, j), c) in layout.iter().zip(&self.frfs.value) {
            // With no pole selected the fit is the residuals alone (never nothing, so the figures have a curve).
            let (res, lr, ur) = identify::lsfd(&f, &h[o][j], &lambdas, residuals || lambdas.is_empty())?;
            let syn = identify::synthesise(&f, &lambdas, &res, lr, ur);
            let num: f64 = syn.iter().zip(&h[o][j]).map(|(a, b)| (a - b).norm_sqr()).sum();
            let den: f64 = h[o][j].iter().map(|b| b.norm_sqr()).sum();
            let db = |z: &C64| 20.0 * z.norm().max(1e-300).log10();
            let deg = |z: &C64| z.arg().to_degrees();
            let coordinate = c.at.as_ref().zip(gm.as_ref()).and_then(|(a, gm)| a.index(gm).map(|i| gm.dofs[i].label()));
            fits.push(ChannelFit {
                channel: outs[o].clone(),
                reference: refs[j].clone(),
                coordinate,
                lower_residual: lr,
                upper_residual: ur,
                fit_error_percent: 100.0 * (num / den.max(f64::MIN_POSITIVE)).sqrt(),
                measured_db: h[o][j].iter().map(db).collect(),
                synthesised_db: syn.iter().map(db).collect(),
                measured_phase_deg: h[o][j].iter().map(deg).collect(),
                synthesised_phase_deg: syn.iter().map(deg).collect(),
            });
            residues[o][j] = res;
        }
        let modes: Vec<IdentifiedMode> = picks
            .iter()
            .enumerate()
            .map(|(r, &(k, i))| {
                let pl = &orders[k][i];
                // ψ_o = Σ_j R_oj·conj(l_j) (with one reference: the residues).
                let mut psi: Vec<C64> = (0..l).map(|o| (0..m).map(|j| residues[o][j][r] * if m == 1 { C64::new(1.0, 0.0) } else { pl.participation[j].conj() }).sum()).collect();
                let big = psi.iter().copied().fold(C64::new(0.0, 0.0), |a, x| if x.norm() > a.norm() { x } else { a });
                if big.norm() > 0.0 {
                    for x in psi.iter_mut() {
                        *x /= big;
                    }
                }
                IdentifiedMode {
                    mode: r + 1,
                    frequency_hz: pl.frequency_hz(),
                    damping_ratio: pl.damping_ratio(),
                    pole: [pl.lambda.re, pl.lambda.im],
                    order: k + 1,
                    stable_orders: cluster_sizes.get(&(k, i)).copied().unwrap_or(status[k][i].1),
                    participation: pl.participation.iter().map(|z| [z.re, z.im]).collect(),
                    mpc: mpc(&psi),
                    mpd_deg: mpd_deg(&psi),
                    shape: psi.iter().zip(&outs).map(|(z, c)| ShapeEntry { channel: c.clone(), re: z.re, im: z.im }).collect(),
                    residues: (0..l).flat_map(|o| (0..m).map(move |j| (o, j))).map(|(o, j)| [residues[o][j][r].re, residues[o][j][r].im]).collect(),
                }
            })
            .collect();
        let diagram: Vec<DiagramPole> = orders
            .iter()
            .enumerate()
            .flat_map(|(k, ps)| ps.iter().zip(&status[k]).map(move |(pl, s)| DiagramPole { order: k + 1, frequency_hz: pl.frequency_hz(), damping_ratio: pl.damping_ratio(), status: s.0, stable_orders: s.1 }))
            .collect();
        let summed_frf_db: Vec<f64> = (0..f.len()).map(|k| 20.0 * h.iter().flatten().map(|c| c[k].norm()).sum::<f64>().max(1e-300).log10()).collect();
        let model = match ctx.plant {
            crate::input::Plant::Gear(g) if self.identifies_modes() => Some(super::correlation::compare(g, &self.coordinates(&model::build(g))?, self.band_hz.value, (self.threshold(), self.mac_frequency_window.as_ref().map_or(0.2, |w| w.value)), &modes)?),
            _ => None,
        };
        Ok(Results {
            band_hz: [lo, hi],
            max_order: p,
            stability: StabilityUsed { frequency: tf, damping: tz, vector: tv, min_orders },
            references: refs,
            weighting,
            selection,
            selected_order,
            diagram,
            frequencies_hz: f,
            summed_frf_db,
            modes,
            channels: fits,
            model,
            warning,
        })
    }

    /// The model coordinate (DOF index) of each output channel.
    fn coordinates(&self, gm: &crate::model::GearModel) -> Result<Vec<usize>> {
        let (outs, _, layout) = self.layout();
        (0..outs.len())
            .map(|o| {
                let c = self.frfs.value.iter().zip(&layout).find(|(_, p)| p.0 == o).map(|(c, _)| c);
                c.and_then(|c| c.at.as_ref()).and_then(|a| a.index(gm)).ok_or_else(|| Error::Internal(format!("channel `{}` has no model coordinate", outs[o])))
            })
            .collect()
    }
}

/// The text, the tables and the figures.
#[allow(clippy::too_many_lines)] // 153 lines: to be split (issue #34, item 7)
pub fn present(r: &Results) -> Vec<Block> {
    let (lo, hi) = (r.band_hz[0], r.band_hz[1]);
    let m = r.references.len();
    let mut text = format!(
        "{} FRF{} ({} reference{}) from {} to {} Hz, {} frequency lines, fitted by {} at model orders 1 to {} (z-domain basis, Δt = 1/(2·{} Hz); {}). A pole is stable against the order below when its frequency changes by at most {} %, its damping ratio by at most {} %{}. ",
        r.channels.len(),
        if r.channels.len() == 1 { "" } else { "s" },
        m,
        if m == 1 { "" } else { "s" },
        num::short(lo),
        num::short(hi),
        r.frequencies_hz.len(),
        if m == 1 { "the least-squares complex-frequency method (LSCF, common denominator)" } else { "the polyreference least-squares complex-frequency method (pLSCF)" },
        r.max_order,
        num::short(hi),
        match r.weighting { WeightingSpec::Rms => "each channel weighted by the inverse of its RMS", WeightingSpec::Magnitude => "each frequency line weighted by the inverse of the FRF's magnitude" },
        num::short(100.0 * r.stability.frequency),
        num::short(100.0 * r.stability.damping),
        if m > 1 { format!(" and its participation vector's MAC stays at or above {}", num::short(1.0 - r.stability.vector)) } else { String::new() },
    );
    text.push_str(&match (&r.selection, &r.warning) {
        (_, Some(w)) => format!("Warning — no mode was identified: {w}. The stabilisation diagram below shows every pole of every order."),
        (Selection::Automatic, None) => format!(
            "The poles stable over at least {} successive orders (outside the outer 1 % of the band at either end, where spurious poles gather) were taken at order {}, the lowest order with most of them: {} mode{}.",
            r.stability.min_orders,
            r.selected_order.unwrap_or(0),
            r.modes.len(),
            if r.modes.len() == 1 { "" } else { "s" }
        ),
        (Selection::Clusters, None) => format!(
            "The poles stable in frequency against the order below (outside the outer 1 % of the band at either end) were clustered across orders, at most one pole of each order in a cluster and a pole joining the cluster whose mean pole is nearest within {} %; each cluster spanning at least {} orders and holding a pole stable in every criterion is a mode, represented by the pole stable in every criterion nearest the median frequency in the upper half of its orders (where the estimates have converged with the order): {} mode{}.",
            num::short(100.0 * r.stability.frequency),
            cluster_size(r.stability.min_orders, r.max_order),
            r.modes.len(),
            if r.modes.len() == 1 { "" } else { "s" }
        ),
        (Selection::Listed, None) => format!("The stable pole nearest each listed frequency was taken: {} mode{}.", r.modes.len(), if r.modes.len() == 1 { "" } else { "s" }),
    });
    text.push_str(&format!(
        " Residues by least squares in the frequency domain (LSFD) with the poles fixed{}; the worst fit error of a channel is {} %.",
        if r.channels.iter().any(|c| c.lower_residual != 0.0 || c.upper_residual != 0.0) { ", with a lower residual LR/(iω)² for the modes below the band and a constant upper residual for those above" } else { "" },
        num::fixed(r.channels.iter().map(|c| c.fit_error_percent).fold(0.0, f64::max), 2)
    ));
    let close: Vec<String> = r.modes.windows(2).filter(|w| w[1].frequency_hz - w[0].frequency_hz < 2.0 * (w[0].damping_ratio * w[0].frequency_hz).max(w[1].damping_ratio * w[1].frequency_hz)).map(|w| format!("{} and {} Hz", num::fixed(w[0].frequency_hz, 2), num::fixed(w[1].frequency_hz, 2))).collect();
    if !close.is_empty() {
        text.push_str(&format!(" Modes closer than their half-power bandwidths, which a one-mode circle fit would merge, are separated: {}.", close.join("; ")));
    }
    let mut blocks = vec![Block::Text(text)];
    let paired = |i: usize| r.model.as_ref().and_then(|c| c.pairs.iter().find(|p| p.identified == i));
    let mut columns = vec![
        Column::keyed("Mode", "mode"),
        Column::keyed("f (Hz)", "frequency_hz"),
        Column::keyed("ζ (%)", "damping_ratio_percent"),
        Column::keyed("Order", "order"),
        Column::keyed("Stable over (orders)", "stable_orders"),
        Column::keyed("MPC (–)", "mpc"),
        Column::keyed("MPD (°)", "mpd_deg"),
    ];
    if r.model.is_some() {
        columns.extend([Column::keyed("Model mode", "model_mode"), Column::keyed("Model f (Hz)", "model_hz"), Column::keyed("MAC (–)", "mac"), Column::keyed("Δf (%)", "difference_percent")]);
    }
    let rows: Vec<Vec<Cell>> = r
        .modes
        .iter()
        .map(|md| {
            let mut c = vec![Cell::int(md.mode), Cell::fixed(md.frequency_hz, 2), Cell::sig(100.0 * md.damping_ratio, 3), Cell::int(md.order), Cell::int(md.stable_orders), Cell::fixed(md.mpc, 3), Cell::fixed(md.mpd_deg, 1)];
            if let Some(cmp) = &r.model {
                match paired(md.mode) {
                    Some(p) => {
                        let mm = &cmp.model_modes[p.model - 1];
                        c.extend([Cell::text(format!("{} ({})", p.model, mm.kind.name())), Cell::fixed(p.model_hz, 2), Cell::fixed(p.mac, 3), Cell::fixed(p.difference_percent, 2)]);
                    }
                    None => c.extend([Cell::missing("—"), Cell::missing(""), Cell::missing(""), Cell::missing("")]),
                }
            }
            c
        })
        .collect();
    if !r.modes.is_empty() {
        blocks.push(Block::Table(Table::new("Identified modes", columns, rows)));
    }
    // Shapes: one row per mode and channel.
    let shape_rows: Vec<Vec<Cell>> = r
        .modes
        .iter()
        .flat_map(|md| {
            md.shape.iter().map(move |s| {
                let z = C64::new(s.re, s.im);
                vec![Cell::int(md.mode), Cell::text(s.channel.clone()), Cell::sig(s.re, 4), Cell::sig(s.im, 4), Cell::fixed(z.norm(), 3), Cell::fixed(z.arg().to_degrees(), 1)]
            })
        })
        .collect();
    blocks.extend((!shape_rows.is_empty()).then(|| Block::Table(Table::new(
        "Mode shapes at the channels (residues scaled so that the largest entry is 1)",
        vec![Column::keyed("Mode", "mode"), Column::keyed("Channel", "channel"), Column::keyed("Re (–)", "re"), Column::keyed("Im (–)", "im"), Column::keyed("|φ| (–)", "magnitude"), Column::keyed("Phase (°)", "phase_deg")],
        shape_rows,
    ))));
    blocks.push(Block::Table(Table::new(
        "The LSFD fit of each FRF",
        vec![Column::keyed("Channel", "channel"), Column::keyed("Reference", "reference"), Column::keyed("Coordinate", "coordinate"), Column::keyed("Fit error (%)", "fit_error_percent"), Column::keyed("Lower residual (N⁻¹·m·s⁻²)", "lower_residual"), Column::keyed("Upper residual (m/N)", "upper_residual")],
        r.channels.iter().map(|c| vec![Cell::text(c.channel.clone()), Cell::text(c.reference.clone()), c.coordinate.as_ref().map_or_else(|| Cell::missing("—"), |x| Cell::text(x.clone())), Cell::fixed(c.fit_error_percent, 2), Cell::sig(c.lower_residual, 4), Cell::sig(c.upper_residual, 4)]).collect(),
    )));
    // The stabilisation diagram.
    let styles = [(Status::New, Style::Dots, 7usize), (Status::Frequency, Style::Hollow, 0), (Status::Damping, Style::Diamond, 2), (Status::Vector, Style::Cross, 4), (Status::Stable, Style::Points, 3)];
    let series: Vec<Series> = styles
        .iter()
        .filter(|(s, _, _)| r.diagram.iter().any(|d| d.status == *s))
        .map(|(s, style, colour)| Series { name: s.name().into(), colour: *colour, points: r.diagram.iter().filter(|d| d.status == *s).map(|d| (d.frequency_hz, d.order as f64)).collect(), style: *style })
        .collect();
    let mut diag = XyPlot::new("Stabilisation diagram", "Frequency (Hz)", "Model order (–)", series);
    diag.x_range = Some((lo, hi));
    diag.y_range = Some((0.0, (r.max_order as f64 * 1.12).ceil() + 2.0)); // room above for the numbers
    diag.backdrop = Some(Backdrop { label: "Summed FRF (dB re 1 m/N)".into(), points: r.frequencies_hz.iter().copied().zip(r.summed_frf_db.iter().copied()).collect() });
    diag.marks = r.modes.iter().map(|md| Mark { at: (md.frequency_hz, md.order as f64), label: md.mode.to_string() }).collect();
    blocks.push(Block::Figures {
        caption: format!("Stabilisation diagram: the poles of every model order (● reddish purple: stable in every criterion; ○ blue: stable in frequency only{}; · grey: new), the summed FRF behind in light grey on the right-hand axis{}", if m > 1 { "; ◇ green: in frequency and damping; × orange: in frequency and vector" } else { "" }, if r.modes.is_empty() { "; no pole was selected" } else { ", and the selected poles circled in black with their mode numbers" }),
        plots: vec![Plot::Xy(diag)],
    });
    let fits: Vec<Plot> = r
        .channels
        .iter()
        .map(|c| {
            let pts = |v: &[f64]| r.frequencies_hz.iter().copied().zip(v.iter().copied()).collect::<Vec<_>>();
            let mag = XyPlot::new(
                format!("{} / {}: measured and synthesised ({} % error)", c.channel, c.reference, num::fixed(c.fit_error_percent, 2)),
                "Frequency (Hz)",
                "Receptance (dB re 1 m/N)",
                vec![Series { name: "measured".into(), colour: 0, points: pts(&c.measured_db), style: Style::Dots }, Series { name: "synthesised".into(), colour: 1, points: pts(&c.synthesised_db), style: Style::Line }],
            );
            let mut ph = XyPlot::new("", "Frequency (Hz)", "Phase (°)", vec![Series { name: "measured".into(), colour: 0, points: pts(&c.measured_phase_deg), style: Style::Dots }, Series { name: "synthesised".into(), colour: 1, points: pts(&c.synthesised_phase_deg), style: Style::Line }]);
            ph.y_range = Some((-180.0, 180.0));
            ph.legend = false;
            Plot::Stack(vec![mag, ph])
        })
        .collect();
    blocks.push(Block::Figures { caption: "Each FRF against the one synthesised from the identified poles, residues and residuals".into(), plots: fits });
    if let Some(cmp) = &r.model {
        blocks.extend(super::correlation::present(&r.modes, cmp));
    }
    blocks.extend(super::correlation::files(&r.modes, r.model.as_ref(), &r.channels, &r.frequencies_hz));
    blocks
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mpc_is_one_for_real_shapes_and_low_for_complex_ones() {
        let real = [C64::new(1.0, 0.0), C64::new(-0.5, 0.0), C64::new(0.2, 0.0)];
        assert!((mpc(&real) - 1.0).abs() < 1e-12);
        let rot: Vec<C64> = real.iter().map(|z| z * C64::from_polar(1.0, 0.7)).collect();
        assert!((mpc(&rot) - 1.0).abs() < 1e-12);
        let circ = [C64::new(1.0, 0.0), C64::new(0.0, 1.0)];
        assert!(mpc(&circ) < 1e-12);
    }
}
