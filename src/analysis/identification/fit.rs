//! `kind: fit` — model parameters fitted to measured natural frequencies (thesis 4.5, eq. 4.19, figure 4-13,
//! tables B1/B2): ε = Σ (ω_exp − ω_pred)² / ω_pred², each measured frequency paired with the nearest
//! predicted one (or given mode numbers). One parameter (with any tied to it): a coarse grid over the
//! bounds (log-spaced by default) finds the global basin, then Brent's method (argmin) polishes it; several
//! parameters: Nelder–Mead (argmin) in the scaled coordinates from the best grid point, because ε is cheap,
//! non-smooth where the pairing switches, and gradient-free simplex steps cope with that.

use crate::analysis::{Kind, Block, Cell, Column, RunCtx, Table};
use crate::error::{Error, Result};
use crate::model::{self, GearParams};
use crate::num;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::input::budget::{self, Cost};
use crate::input::{CheckCtx, S};
use argmin::core::{CostFunction, Executor};
use argmin::solver::brent::BrentOpt;
use argmin::solver::neldermead::NelderMead;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use crate::model::modes::frequencies;
use crate::model::modes::undamped_modes;
use crate::present::Datum;

/// One fitted parameter.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ParamSpec {
    /// Spec path, e.g. `gear.mesh.sun_planet.k`.
    pub path: S<String>,
    /// Paths set to the same value.
    #[serde(default)]
    pub tie: Vec<S<String>>,
    /// [lower, upper].
    pub bounds: S<[f64; 2]>,
    /// `log` (default) or `linear`.
    #[serde(default)]
    pub scale: Option<Scale>,
}

/// Search scale.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Scale {
    /// Logarithmic.
    Log,
    /// Linear.
    Linear,
}

/// `pairing: nearest` or `{modes: [2, 5, 6, 12]}`.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(untagged)]
pub enum PairingSpec {
    /// `nearest`.
    Word(String),
    /// Explicit 1-based mode numbers.
    Modes {
        /// Mode numbers (1-based, in frequency order).
        modes: Vec<usize>,
    },
}

/// `model: {remove: [ring]}`.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct VariantSpec {
    /// Bodies to remove (only `ring`).
    #[serde(default)]
    pub remove: Vec<S<String>>,
}

/// The most grid points per fitted parameter.
const MAX_GRID_POINTS: usize = 10_000;

/// `fit` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// The parameters.
    pub parameters: Vec<ParamSpec>,
    /// Measured natural frequencies, Hz.
    #[serde(default)]
    pub measured_hz: Option<S<Vec<f64>>>,
    /// Or identified modes paired with the model's by MAC at the starting parameters (`{identification:
    /// [<modal_identification ids>], pairing: mac}`): their frequencies, each with its model mode.
    #[serde(default)]
    pub measured_modes: Option<super::common::ModesFile>,
    /// Pairing rule (default nearest).
    #[serde(default)]
    pub pairing: Option<PairingSpec>,
    /// Model variant for this analysis.
    #[serde(default)]
    pub model: Option<VariantSpec>,
    /// Curves of ε over the first parameter for subsets of the measured frequencies (1-based), figure 4-13.
    #[serde(default)]
    pub curves: Option<S<Vec<Vec<usize>>>>,
    /// Grid points per parameter (default 61).
    #[serde(default)]
    pub grid_points: Option<S<usize>>,
    /// Also tabulate the paired predictions at these values of the (first) parameter.
    #[serde(default)]
    pub evaluate_at: Option<S<Vec<f64>>>,
}

/// Pairs measured with predicted frequencies: nearest (each measured to the closest non-zero predicted
/// one, as the thesis does) or by mode number.
pub(crate) fn pair(measured: &[f64], predicted: &[f64], modes: Option<&[usize]>) -> Pairs {
    match modes {
        Some(ix) => measured.iter().zip(ix).filter_map(|(&m, &i)| predicted.get(i - 1).map(|&p| (m, p, i))).collect(),
        None => measured
            .iter()
            .map(|&m| {
                let (i, p) = predicted.iter().enumerate().filter(|(_, p)| **p > 0.0).min_by(|a, b| (a.1 - m).abs().total_cmp(&(b.1 - m).abs())).map(|(i, p)| (i, *p)).unwrap_or((0, f64::NAN));
                (m, p, i + 1)
            })
            .collect(),
    }
}

/// (measured, predicted, mode number) pairs.
pub(crate) type Pairs = Vec<(f64, f64, usize)>;

/// Eq. 4.19.
pub(crate) fn epsilon(pairs: &[(f64, f64, usize)]) -> f64 {
    pairs.iter().map(|(m, p, _)| (m - p).powi(2) / (p * p)).sum()
}

struct Problem<'a> {
    spec: &'a Spec,
    base: &'a GearParams,
    subset: Option<Vec<usize>>,
    /// The measured frequencies and, where given or paired by MAC, their mode numbers.
    measured: &'a [f64],
    modes: Option<&'a [usize]>,
}

impl Problem<'_> {
    fn to_value(&self, k: usize, u: f64) -> f64 {
        let p = &self.spec.parameters[k];
        let [lo, hi] = p.bounds.value;
        let u = u.clamp(0.0, 1.0);
        match p.scale.unwrap_or(Scale::Log) {
            Scale::Log => (lo.ln() + u * (hi.ln() - lo.ln())).exp(),
            Scale::Linear => lo + u * (hi - lo),
        }
    }
    fn gear(&self, values: &[f64]) -> Result<GearParams> {
        let mut g = self.base.clone();
        for (p, &v) in self.spec.parameters.iter().zip(values) {
            g.set(&p.path.value, v).map_err(Error::Parameter)?;
            for t in &p.tie {
                g.set(&t.value, v).map_err(Error::Parameter)?;
            }
        }
        Ok(g)
    }
    fn eval(&self, values: &[f64]) -> Result<(f64, Pairs)> {
        let f = frequencies(&self.gear(values)?)?;
        let measured: Vec<f64> = match &self.subset {
            Some(s) => s.iter().map(|&i| self.measured[i - 1]).collect(),
            None => self.measured.to_vec(),
        };
        let modes = self.modes.map(|modes| match &self.subset {
            Some(s) => s.iter().map(|&i| modes[i - 1]).collect::<Vec<_>>(),
            None => modes.to_vec(),
        });
        let pairs = pair(&measured, &f, modes.as_deref());
        Ok((epsilon(&pairs), pairs))
    }
}

impl CostFunction for Problem<'_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, u: &Vec<f64>) -> std::result::Result<f64, argmin::core::Error> {
        let v: Vec<f64> = u.iter().enumerate().map(|(k, &x)| self.to_value(k, x)).collect();
        // Outside the box the simplex sees a steep wall (values are clamped, the penalty keeps it inside).
        let pen: f64 = u.iter().map(|x| (x.clamp(0.0, 1.0) - x).powi(2)).sum::<f64>() * 1e3;
        self.eval(&v).map(|r| r.0 + pen).map_err(|e| argmin::core::Error::msg(e.to_string()))
    }
}

struct OneD<'a>(&'a Problem<'a>);

impl CostFunction for OneD<'_> {
    type Param = f64;
    type Output = f64;
    fn cost(&self, u: &f64) -> std::result::Result<f64, argmin::core::Error> {
        self.0.cost(&vec![*u])
    }
}

impl Spec {
    /// The parameters' paths and bounds, and the model variant.
    fn check_parameters(&self, ctx: &CheckCtx, g: &GearParams) -> Result<()> {
        for (i, p) in self.parameters.iter().enumerate() {
            for path in std::iter::once(&p.path).chain(&p.tie) {
                let mut t = g.clone();
                if let Err(e) = t.set(&path.value, p.bounds.value[0]) {
                    return Err(ctx.error(path, &format!("parameters[{i}].path"), e, None));
                }
            }
            let [lo, hi] = p.bounds.value;
            let log = p.scale.unwrap_or(Scale::Log) == Scale::Log;
            if !(lo.is_finite() && hi.is_finite() && lo < hi) || (log && lo <= 0.0) {
                return Err(ctx.error(&p.bounds, &format!("parameters[{i}].bounds"), format!("needs [lower, upper] with lower < upper{}", if log { " and lower > 0 on a log scale" } else { "" }), None));
            }
            for v in [lo, hi] {
                let mut t = g.clone();
                let _ = t.set(&p.path.value, v);
                if let Err(e) = crate::input::validate_params(&t) {
                    return Err(ctx.error(&p.bounds, &format!("parameters[{i}].bounds"), format!("{v} is not allowed: {e}"), None));
                }
            }
        }
        for r in self.model.iter().flat_map(|m| &m.remove) {
            if r.value != "ring" {
                return Err(ctx.error(r, "model.remove", format!("cannot remove `{}`", r.value), Some("only `ring` can be removed".into())));
            }
        }
        Ok(())
    }

    fn variant(&self, g: &GearParams) -> GearParams {
        let mut g = g.clone();
        if self.model.as_ref().is_some_and(|m| m.remove.iter().any(|r| r.value == "ring")) {
            g.remove_ring = true;
        }
        g
    }
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let gp = self.grid_points.as_ref().map_or(61, |g| g.value).max(5) as f64;
        let np = self.parameters.len() as f64;
        // The coarse grid per axis, then at most a few thousand optimiser evaluations.
        let count = gp * np.max(1.0) + 4000.0;
        let (bytes, flops) = budget::eigen_cost(1.0, ctx.dofs());
        let detail = format!("{count:.0} eigenproblems of a {} DOF model", ctx.dofs());
        match &self.grid_points {
            Some(g) => Cost::of(g, "grid_points", bytes + gp * 8.0 * np, flops * count, detail),
            None => Cost { bytes, flops: flops * count, driver: None, detail },
        }
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        if let Some(g) = &self.grid_points {
            if !(5..=MAX_GRID_POINTS).contains(&g.value) {
                return Err(ctx.error(g, "grid_points", format!("must be 5 to {MAX_GRID_POINTS}, got {}", g.value), None));
            }
        }
        let g = self.variant(ctx.gear()?);
        let measured_hz = match (&self.measured_hz, &self.measured_modes) {
            (Some(m), None) => m,
            (Some(m), Some(_)) => return Err(ctx.error(m, "measured_hz", "give `measured_hz` or `measured_modes`, not both", None)),
            (None, Some(mm)) => {
                mm.check(ctx)?;
                if mm.identification.is_none() {
                    return Err(ctx.error(mm.file.as_ref().unwrap_or(ctx.kind), "measured_modes", "a fit takes identified modes (`identification: <id>`), paired by MAC", Some("or give `measured_hz`".into())));
                }
                if self.pairing.is_some() || self.curves.is_some() {
                    return Err(ctx.error(ctx.kind, "measured_modes", "identified modes are paired by MAC: leave out `pairing` and `curves`", None));
                }
                if self.parameters.is_empty() {
                    return Err(ctx.error(ctx.kind, "parameters", "no parameter to fit", None));
                }
                return self.check_parameters(ctx, &g);
            }
            (None, None) => return Err(ctx.error(ctx.kind, "measured_hz", "give the measured frequencies (`measured_hz`) or identified modes (`measured_modes: {identification: <id>}`)", None)),
        };
        if self.parameters.is_empty() {
            return Err(ctx.error(measured_hz, "parameters", "no parameter to fit", None));
        }
        self.check_parameters(ctx, &g)?;
        if measured_hz.value.is_empty() || measured_hz.value.iter().any(|f| !(f.is_finite() && *f > 0.0)) {
            return Err(ctx.error(measured_hz, "measured_hz", "needs positive frequencies in Hz", None));
        }
        let n = model::build(&g).n();
        match &self.pairing {
            Some(PairingSpec::Word(w)) if w != "nearest" => return Err(ctx.error(measured_hz, "pairing", format!("unknown pairing `{w}`"), Some("`nearest`, or `{modes: [2, 5, 6]}`".into()))),
            Some(PairingSpec::Modes { modes }) if modes.len() != measured_hz.value.len() || modes.iter().any(|&m| m < 1 || m > n) => {
                return Err(ctx.error(measured_hz, "pairing.modes", format!("needs one mode number (1 to {n}) per measured frequency"), None));
            }
            _ => {}
        }
        if let Some(c) = &self.curves {
            let nm = measured_hz.value.len();
            if c.value.iter().flatten().any(|&i| i < 1 || i > nm) || c.value.iter().any(|s| s.is_empty()) {
                return Err(ctx.error(c, "curves", format!("subsets of measured frequencies are lists of numbers 1 to {nm}"), None));
            }
        }
        Ok(())
    }

    #[allow(clippy::too_many_lines)] // 118 lines: to be split (issue #34, item 7)
    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let base = self.variant(ctx.gear()?);
        let np = self.parameters.len();
        // The measured frequencies and their mode numbers: given, or identified and paired by MAC with the
        // model at the starting parameters.
        let (measured, modes): (Vec<f64>, Option<Vec<usize>>) = match (&self.measured_modes, &self.measured_hz) {
            (Some(mm), _) => {
                let mut p = mm.pairs(Some(ctx), |p| Ok(ctx.files.modes(p)?.to_vec()), ctx.spec_path, &undamped_modes(&base)?)?;
                if p.is_empty() {
                    return Err(Error::InsufficientData("no identified mode pairs with a model mode by MAC (raise the threshold or the frequency window)".into()));
                }
                p.sort_by_key(|x| x.0);
                (p.iter().map(|x| x.1).collect(), Some(p.iter().map(|x| x.0).collect()))
            }
            (None, Some(m)) => (
                m.value.clone(),
                match &self.pairing {
                    Some(PairingSpec::Modes { modes }) => Some(modes.clone()),
                    _ => None,
                },
            ),
            (None, None) => return Err(Error::Internal("no measured frequencies".into())),
        };
        let pr = Problem { spec: self, base: &base, subset: None, measured: &measured, modes: modes.as_deref() };
        let gp = self.grid_points.as_ref().map_or(61, |g| g.value).max(5);
        // Coarse grid (full for one parameter; per-axis through the centre otherwise).
        let grid: Vec<f64> = (0..gp).map(|i| i as f64 / (gp - 1) as f64).collect();
        let (best_u, curve) = if np == 1 {
            let costs: Vec<f64> = grid.iter().map(|&u| pr.cost(&vec![u]).unwrap_or(f64::INFINITY)).collect();
            let i = (0..gp).min_by(|&a, &b| costs[a].total_cmp(&costs[b])).expect("grid");
            let (a, b) = (grid[i.saturating_sub(1)], grid[(i + 1).min(gp - 1)]);
            let solver = BrentOpt::new(a, b).set_tolerance(1e-12, 1e-14);
            let res = Executor::new(OneD(&pr), solver).configure(|s| s.max_iters(200)).run().map_err(|e| Error::not_converged("Brent", None, format!("Brent's method failed: {e}")))?;
            let u = res.state().best_param.unwrap_or(grid[i]);
            let u = if pr.cost(&vec![u]).unwrap_or(f64::INFINITY) <= costs[i] { u } else { grid[i] };
            (vec![u], Some(costs))
        } else {
            let mut x0 = vec![0.5; np];
            for k in 0..np {
                let best = grid.iter().copied().min_by(|&a, &b| {
                    let mut xa = x0.clone();
                    xa[k] = a;
                    let mut xb = x0.clone();
                    xb[k] = b;
                    pr.cost(&xa).unwrap_or(f64::INFINITY).total_cmp(&pr.cost(&xb).unwrap_or(f64::INFINITY))
                });
                x0[k] = best.unwrap_or(0.5);
            }
            let mut simplex = vec![x0.clone()];
            for k in 0..np {
                let mut v = x0.clone();
                v[k] = (v[k] + 0.1).min(1.0);
                simplex.push(v);
            }
            let solver = NelderMead::new(simplex).with_sd_tolerance(1e-12).map_err(|e| Error::Internal(e.to_string()))?;
            let res = Executor::new(Problem { spec: self, base: &base, subset: None, measured: &measured, modes: modes.as_deref() }, solver).configure(|s| s.max_iters(2000)).run().map_err(|e| Error::not_converged("Nelder–Mead", None, format!("Nelder–Mead failed: {e}")))?;
            (res.state().best_param.clone().unwrap_or(x0).into_iter().map(|u| u.clamp(0.0, 1.0)).collect(), None)
        };
        let values: Vec<f64> = best_u.iter().enumerate().map(|(k, &u)| pr.to_value(k, u)).collect();
        let (eps, pairs) = pr.eval(&values)?;
        let at_bound: Vec<bool> = best_u.iter().map(|u| *u < 1e-6 || *u > 1.0 - 1e-6).collect();
        // Flat: the objective changes by less than 1e-9 over ±10 % of the scaled range.
        let flat: Vec<bool> = (0..np)
            .map(|k| {
                let probe = |d: f64| {
                    let mut u = best_u.clone();
                    u[k] = (u[k] + d).clamp(0.0, 1.0);
                    pr.cost(&u).unwrap_or(eps)
                };
                (probe(0.1) - eps).abs().max((probe(-0.1) - eps).abs()) < 1e-9 * eps.max(1e-12)
            })
            .collect();
        let parameters = self
            .parameters
            .iter()
            .zip(&values)
            .zip(at_bound.iter().zip(&flat))
            .map(|((p, v), (b, fl))| FittedParameter { path: p.path.value.clone(), tie: p.tie.iter().map(|t| t.value.clone()).collect(), value: *v, lower: p.bounds.value[0], upper: p.bounds.value[1], at_bound: *b, flat: *fl })
            .collect();
        // The decade grid the thesis effectively used (10⁶, 10⁷, …), for one log-scaled parameter.
        let mut decade_grid = None;
        if np == 1 && self.parameters[0].scale.unwrap_or(Scale::Log) == Scale::Log {
            let [lo, hi] = self.parameters[0].bounds.value;
            let decades: Vec<f64> = (lo.log10().ceil() as i32..=hi.log10().floor() as i32).map(|e| 10f64.powi(e)).collect();
            decade_grid = decades.iter().map(|&d| (d, pr.eval(&[d]).map(|r| r.0).unwrap_or(f64::INFINITY))).min_by(|a, b| a.1.total_cmp(&b.1)).map(|(value, objective)| DecadeGrid { value, objective: num::json(objective) });
        }
        // Every model frequency across the measured range at the fit, so missing modes are visible.
        let all = frequencies(&pr.gear(&values)?)?;
        let top = measured.iter().fold(0.0f64, |a, b| a.max(*b));
        let listed: Vec<f64> = all.iter().copied().filter(|f| *f > 0.0 && *f <= 1.5 * top).collect();
        let mut evaluated = None;
        if let Some(at) = &self.evaluate_at {
            let mut ev = Vec::new();
            for &v in &at.value {
                let mut vals = values.clone();
                vals[0] = v;
                let (e, pp) = pr.eval(&vals)?;
                ev.push(Evaluated { value: v, objective: e, predicted_hz: pp.iter().map(|q| q.1).collect(), measured_hz: pp.iter().map(|q| q.0).collect(), modes: pp.iter().map(|q| q.2).collect() });
            }
            evaluated = Some(ev);
        }
        let mut curve_out = None;
        if let Some(costs) = curve {
            let xs: Vec<f64> = grid.iter().map(|&u| pr.to_value(0, u)).collect();
            let mut subsets = vec![Subset { subset: (1..=measured.len()).collect(), objective: costs.iter().map(|c| num::json(*c)).collect() }];
            for sub in self.curves.iter().flat_map(|c| c.value.iter()) {
                let p = Problem { spec: self, base: &base, subset: Some(sub.clone()), measured: &measured, modes: modes.as_deref() };
                subsets.push(Subset { subset: sub.clone(), objective: grid.iter().map(|&u| num::json(p.cost(&vec![u]).unwrap_or(f64::INFINITY))).collect() });
            }
            curve_out = Some(Curve { values: xs, objective: subsets[0].objective.clone(), subsets });
        }
        let r = Results {
            parameters,
            objective: eps,
            residuals: pairs.iter().map(|(m, p, i)| Residual { measured_hz: *m, predicted_hz: *p, mode: *i }).collect(),
            decade_grid,
            model_frequencies_hz: listed,
            evaluated,
            curve: curve_out,
            ring_removed: base.remove_ring,
            paired_by_modes: modes.is_some(),
            paired_by_mac: self.measured_modes.is_some(),
            grid_points: gp,
        };
        Ok(r)
    }
}

/// The fitted parameters, the residuals and the objective's curves.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The parameters at the minimum.
    pub parameters: Vec<FittedParameter>,
    /// ε = Σ(ω_exp − ω_pred)²/ω_pred² at the minimum.
    pub objective: f64,
    /// Measured against predicted frequencies at the minimum.
    pub residuals: Vec<Residual>,
    /// The best power of ten (one log-scaled parameter).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub decade_grid: Option<DecadeGrid>,
    /// Model frequencies up to 1.5× the highest measured one at the fit, Hz.
    pub model_frequencies_hz: Vec<f64>,
    /// The pairings at the `evaluate_at` values.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub evaluated: Option<Vec<Evaluated>>,
    /// ε over the grid (one parameter).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub curve: Option<Curve>,
    /// Whether the ring is removed from the model (thesis 4.5).
    pub ring_removed: bool,
    /// Whether measured frequencies are paired by mode number (else with the nearest prediction).
    pub paired_by_modes: bool,
    /// Whether the mode numbers come from pairing identified shapes with the model's by MAC (at the
    /// starting parameters).
    pub paired_by_mac: bool,
    /// Grid points per parameter.
    pub grid_points: usize,
}

/// A fitted parameter.
#[derive(Debug, Serialize, JsonSchema)]
pub struct FittedParameter {
    /// Its spec path.
    pub path: String,
    /// Paths tied to it.
    pub tie: Vec<String>,
    /// The value at the minimum.
    pub value: f64,
    /// Lower bound.
    pub lower: f64,
    /// Upper bound.
    pub upper: f64,
    /// Whether the minimum is at a bound.
    pub at_bound: bool,
    /// Whether ε is flat around the minimum (the frequencies do not determine it).
    pub flat: bool,
}

/// A measured frequency and its predicted partner.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Residual {
    /// Measured, Hz.
    pub measured_hz: f64,
    /// Predicted, Hz.
    pub predicted_hz: f64,
    /// The predicted mode's number.
    pub mode: usize,
}

/// The best power of ten.
#[derive(Debug, Serialize, JsonSchema)]
pub struct DecadeGrid {
    /// The value.
    pub value: f64,
    /// ε there.
    pub objective: Option<f64>,
}

/// The pairing at one parameter value.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Evaluated {
    /// The first parameter's value.
    pub value: f64,
    /// ε there.
    pub objective: f64,
    /// Predicted partners, Hz.
    pub predicted_hz: Vec<f64>,
    /// The measured frequencies, Hz.
    pub measured_hz: Vec<f64>,
    /// The predicted modes' numbers.
    pub modes: Vec<usize>,
}

/// ε over the grid.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Curve {
    /// Parameter values.
    pub values: Vec<f64>,
    /// ε with every measured frequency (null where the model cannot be solved).
    pub objective: Vec<Option<f64>>,
    /// ε with each subset of measured frequencies.
    pub subsets: Vec<Subset>,
}

/// ε with a subset of the measured frequencies.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Subset {
    /// Measured frequencies used (1-based).
    pub subset: Vec<usize>,
    /// ε at each grid value.
    pub objective: Vec<Option<f64>>,
}

/// The text, the tables and the objective figure.
pub fn present(r: &Results) -> Vec<Block> {
    let np = r.parameters.len();
    let gp = r.grid_points;
    let mut blocks = vec![Block::Text(format!(
        "Minimising ε = Σ(ω_exp − ω_pred)²/ω_pred² (eq. 4.19) over {} measured frequencies{}, pairing {}. {}",
        r.residuals.len(),
        if r.ring_removed { " with the ring removed from the model (thesis 4.5)" } else { "" },
        if r.paired_by_mac { "each identified mode with the model mode its shape matches (MAC at the measured coordinates, at the starting parameters)" } else if r.paired_by_modes { "by the given mode numbers" } else { "each measured frequency with the nearest predicted one" },
        if np == 1 { format!("A {gp}-point grid over the bounds, then Brent's method.") } else { format!("Per-axis {gp}-point grids, then Nelder–Mead.") }
    ))];
    let mut rows: Vec<Vec<Cell>> = r
        .parameters
        .iter()
        .map(|p| {
            let mut name = p.path.clone();
            if !p.tie.is_empty() {
                name.push_str(&format!(" (= {})", p.tie.join(", ")));
            }
            vec![Cell::text(name), Cell::sig(p.value, 4), Cell::values(&[p.lower, p.upper], format!("[{}, {}]", num::sig(p.lower, 3), num::sig(p.upper, 3))), Cell::text(if p.at_bound { "AT A BOUND: widen the bounds" } else { "inside" })]
        })
        .collect();
    if let (Some(d), Some(p)) = (&r.decade_grid, r.parameters.first()) {
        let e = d.objective.unwrap_or(f64::NAN);
        rows.push(vec![Cell::text(format!("{} on a decade grid", p.path)), Cell::sig(d.value, 4), Cell { text: format!("ε = {}", num::sig(e, 4)), data: vec![Datum::Missing, Datum::Missing] }, Cell::text("what a grid of powers of ten returns")]);
    }
    blocks.push(Block::Table(Table::new(format!("Fitted parameters (ε = {})", num::sig(r.objective, 4)), vec!["Parameter".into(), "Value".into(), Column::split("Bounds", &["lower", "upper"]), "Note".into()], rows)));
    if r.parameters.iter().any(|p| p.flat) {
        blocks.push(Block::Text("Warning: the objective is flat around the minimum for some parameter: the measured frequencies do not determine it.".into()));
    }
    blocks.push(Block::Table(Table::new(
        "Measured against predicted frequencies at the fit",
        vec!["Measured (Hz)".into(), "Predicted (Hz)".into(), "Mode".into(), "Difference (%)".into(), Column::keyed("Contribution to ε", "contribution_to_objective")],
        r.residuals.iter().map(|x| vec![Cell::fixed(x.measured_hz, 2), Cell::fixed(x.predicted_hz, 2), Cell::int(x.mode), Cell::fixed(100.0 * (x.measured_hz - x.predicted_hz) / x.predicted_hz, 2), Cell::sig((x.measured_hz - x.predicted_hz).powi(2) / (x.predicted_hz * x.predicted_hz), 3)]).collect(),
    )));
    blocks.push(Block::Text(format!("Model frequencies up to 1.5× the highest measured one at the fit: {} Hz.", r.model_frequencies_hz.iter().map(|f| num::fixed(*f, 1)).collect::<Vec<_>>().join(", "))));
    let path = r.parameters.first().map(|p| p.path.as_str()).unwrap_or_default();
    for ev in r.evaluated.iter().flatten() {
        blocks.push(Block::Table(Table::new(
            format!("Paired predictions at {path} = {} (ε = {})", num::sig(ev.value, 4), num::sig(ev.objective, 4)),
            vec!["Measured (Hz)".into(), "Predicted (Hz)".into(), "Mode".into()],
            (0..ev.modes.len()).map(|k| vec![Cell::fixed(ev.measured_hz[k], 2), Cell::fixed(ev.predicted_hz[k], 1), Cell::int(ev.modes[k])]).collect(),
        )));
    }
    if let Some(c) = &r.curve {
        let series = c
            .subsets
            .iter()
            .enumerate()
            .map(|(ci, sub)| Series {
                name: if ci == 0 { format!("all {} frequencies", r.residuals.len()) } else { format!("frequencies {}", sub.subset.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(", ")) },
                colour: if ci == 0 { 1 } else { 1 + ci },
                points: c.values.iter().copied().zip(sub.objective.iter().map(|o| o.unwrap_or(f64::INFINITY))).collect(),
                style: Style::Line,
            })
            .collect();
        let mut plot = XyPlot::new("Fit objective", crate::model::param_axis_label(path, path), "ε (–)", series);
        plot.x_log = XyPlot::spans_decades(c.values.iter().copied());
        blocks.push(Block::Figures {
            caption: "The objective ε against the parameter (cf. figure 4-13), one line per set of measured frequencies".into(),
            plots: vec![Plot::Xy(plot)],
        });
    }
    blocks
}

