//! `kind: sensitivity` — d(frequency)/d(parameter) of every mode (thesis 5.2, figure 5-14): analytic
//! eigenvalue derivatives of the undamped problem, dλ = φᵀ(dK − λ·dM)φ for mass-normalised φ (for a
//! repeated frequency, the eigenvalues of that form over the whole group), checked against central finite
//! differences; and the frequencies against a parameter over a range.

use crate::analysis::{Kind, Block, Cell, Column, RunCtx, Table};
use crate::error::{Error, Result};
use crate::model::modes::ModeType;
use crate::model::{self, Frame, GearParams};
use crate::num;
use crate::numerics::sym_definite;
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::input::budget::{self, Cost};
use crate::input::values::{check_grid, Grid};
use crate::input::{CheckCtx, S};
use crate::numerics::{Mat, Scale};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `sensitivity` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Parameter paths.
    pub parameters: S<Vec<String>>,
    /// Frequencies against the first parameter over these values (figure 5-14).
    #[serde(default)]
    pub range: Option<S<Grid>>,
}

fn matrices(g: &GearParams) -> (Mat<f64>, Mat<f64>) {
    let m = model::build(g);
    let s = m.system(Frame::Fixed, 0.0, true);
    (s.k, s.m)
}

/// (ω², dω²/dp) of every mode at `g` for parameter `path` (relative step 1e-6 for dK, dM, which are linear
/// in stiffness and mass parameters, so the difference is exact up to rounding).
pub fn derivatives(g: &GearParams, path: &str) -> Result<(Vec<f64>, Vec<f64>)> {
    let (k, m) = matrices(g);
    let r = sym_definite(&k, &m)?;
    let p0 = g.get(path).map_err(Error::Parameter)?;
    let h = 1e-6 * p0.abs().max(1e-12);
    let (mut gp, mut gm) = (g.clone(), g.clone());
    gp.set(path, p0 + h).map_err(Error::Parameter)?;
    gm.set(path, p0 - h).map_err(Error::Parameter)?;
    let ((kp, mp), (km, mm)) = (matrices(&gp), matrices(&gm));
    let dk = (&kp - &km) * Scale(0.5 / h);
    let dm = (&mp - &mm) * Scale(0.5 / h);
    let n = k.nrows();
    let top = r.omega2.iter().fold(0.0f64, |a, b| a.max(b.abs()));
    let mut d = vec![0.0; n];
    let mut i = 0;
    while i < n {
        let mut j = i + 1;
        while j < n && (r.omega2[j] - r.omega2[i]).abs() <= 1e-8 * r.omega2[i].abs().max(1e-12 * top) {
            j += 1;
        }
        // Degenerate perturbation: eigenvalues of Φᵀ(dK − λ dM)Φ over the group.
        let lam = r.omega2[i];
        let g = Mat::<f64>::from_fn(j - i, j - i, |a, b| {
            let (pa, pb) = (i + a, i + b);
            let mut s = 0.0;
            for x in 0..n {
                for y in 0..n {
                    s += r.shapes[(x, pa)] * (dk[(x, y)] - lam * dm[(x, y)]) * r.shapes[(y, pb)];
                }
            }
            s
        });
        let g = (&g + g.transpose()) * Scale(0.5);
        let ev = crate::numerics::symmetric_eigenvalues(&g)?;
        for (a, v) in ev.into_iter().enumerate() {
            d[i + a] = v;
        }
        i = j;
    }
    Ok((r.omega2, d))
}

/// df/dp in Hz per parameter unit from (ω², dω²/dp); 0 for a rigid-body mode.
pub fn dfdp(w2: f64, dw2: f64) -> f64 {
    if w2 > 0.0 {
        dw2 / (4.0 * std::f64::consts::PI * w2.sqrt())
    } else {
        0.0
    }
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let points = self.range.as_ref().map_or(0, |r| r.value.len()) as f64;
        let count = self.parameters.value.len() as f64 * (points + 4.0);
        let (bytes, flops) = budget::eigen_cost(count, ctx.dofs());
        Cost::of(&self.parameters, "parameters", bytes, flops, format!("{count:.0} eigenproblems of a {} DOF model", ctx.dofs()))
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let g = ctx.gear()?;
        if self.parameters.value.is_empty() {
            return Err(ctx.error(&self.parameters, "parameters", "needs at least one parameter path", None));
        }
        for p in &self.parameters.value {
            match g.get(p) {
                Err(e) => return Err(ctx.error(&self.parameters, "parameters", e, None)),
                Ok(v) if v == 0.0 || p == "gear.planets" => return Err(ctx.error(&self.parameters, "parameters", format!("`{p}` is {v}: derivatives need a non-zero continuous parameter"), None)),
                _ => {}
            }
        }
        if let Some(r) = &self.range {
            check_grid(ctx, r, "range", f64::MIN_POSITIVE, 1e15, 2000, "the parameter's unit")?;
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let g = ctx.gear()?;
        let mut rows = Vec::new();
        let mut worst = 0.0f64;
        for p in &self.parameters.value {
            let (w2, d) = derivatives(g, p)?;
            // Finite-difference check of the frequencies.
            let p0 = g.get(p).map_err(Error::Parameter)?;
            let h = 1e-4 * p0.abs();
            let (mut a, mut b) = (g.clone(), g.clone());
            a.set(p, p0 + h).map_err(Error::Parameter)?;
            b.set(p, p0 - h).map_err(Error::Parameter)?;
            let fa = crate::model::modes::frequencies(&a)?;
            let fb = crate::model::modes::frequencies(&b)?;
            // Differences are measured against the largest sensitivity to this parameter: modes that barely
            // depend on it have derivatives at the level of rounding noise.
            let big = w2.iter().zip(&d).map(|(&l, &dl)| dfdp(l, dl).abs()).fold(0.0f64, f64::max).max(1e-300);
            for (i, (&l, &dl)) in w2.iter().zip(&d).enumerate() {
                let f = if l > 0.0 { l.sqrt() / std::f64::consts::TAU } else { 0.0 };
                let an = dfdp(l, dl);
                let fd = (fa[i] - fb[i]) / (2.0 * h);
                if f > 1e-6 {
                    worst = worst.max((an - fd).abs() / big);
                }
                rows.push(Derivative { parameter: p.clone(), mode: i + 1, frequency_hz: f, dfdp: an, dfdp_finite_difference: fd, normalised: (f > 0.0).then(|| an * p0 / f) });
            }
        }
        let mut range = None;
        if let Some(r) = &self.range {
            let p = &self.parameters.value[0];
            let xs = r.value.values();
            let mut curves: Vec<Vec<f64>> = Vec::new();
            let mut types: Vec<Vec<ModeType>> = Vec::new();
            for &x in &xs {
                let mut gg = g.clone();
                gg.set(p, x).map_err(Error::Parameter)?;
                let f = crate::model::modes::undamped_modes(&gg)?;
                if curves.is_empty() {
                    curves = vec![Vec::new(); f.len()];
                    types = vec![Vec::new(); f.len()];
                }
                for (i, m) in f.iter().enumerate() {
                    curves[i].push(m.frequency_hz);
                    types[i].push(m.kind);
                }
            }
            range = Some(Range { parameter: p.clone(), values: xs, frequencies_hz: curves, mode_types: types });
        }
        let r = Results { derivatives: rows, max_relative_difference_to_finite_differences: worst, range };
        Ok(r)
    }
}

/// Frequency derivatives, checked by finite differences, and the frequencies over a range.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// One per parameter and mode.
    pub derivatives: Vec<Derivative>,
    /// The largest |analytic − finite difference| over the largest sensitivity to the same parameter.
    pub max_relative_difference_to_finite_differences: f64,
    /// The frequencies against the first parameter (with `range`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub range: Option<Range>,
}

/// df/dp of one mode.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Derivative {
    /// The parameter path.
    pub parameter: String,
    /// Mode number.
    pub mode: usize,
    /// Its frequency, Hz.
    pub frequency_hz: f64,
    /// Analytic df/dp, Hz per parameter unit.
    pub dfdp: f64,
    /// Central finite difference, Hz per parameter unit.
    pub dfdp_finite_difference: f64,
    /// (p/f)·df/dp (null for a rigid-body mode).
    pub normalised: Option<f64>,
}

/// Frequencies against one parameter.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Range {
    /// The parameter path.
    pub parameter: String,
    /// Its values.
    pub values: Vec<f64>,
    /// Per mode (sorted), the frequency at each value, Hz.
    pub frequencies_hz: Vec<Vec<f64>>,
    /// Per mode (sorted), its type at each value (a sorted mode changes type where branches veer).
    pub mode_types: Vec<Vec<ModeType>>,
}

/// The text, the table and the range figure.
pub fn present(r: &Results) -> Vec<Block> {
    let rows = r
        .derivatives
        .iter()
        .map(|d| vec![Cell::text(d.parameter.clone()), Cell::int(d.mode), Cell::fixed(d.frequency_hz, 2), Cell::sig(d.dfdp, 4), Cell::sig(d.dfdp_finite_difference, 4), d.normalised.map_or_else(|| Cell::missing("—"), |x| Cell::fixed(x, 4))])
        .collect();
    let mut blocks = vec![
        Block::Text(format!("Analytic derivatives dλ = φᵀ(dK − λ·dM)φ of the undamped fixed-frame problem, df = dλ/(4π√λ); the normalised sensitivity (p/f)·df/dp is the % change of the frequency per % change of the parameter. Central finite differences (±0.01 %) agree to {} of the largest sensitivity.", num::sig(r.max_relative_difference_to_finite_differences, 2))),
        Block::Table(Table::new(
            "Sensitivity of every natural frequency",
            vec!["Parameter".into(), "Mode".into(), "Frequency (Hz)".into(), Column::keyed("df/dp analytic (Hz per unit)", "dfdp_hz_per_unit"), Column::keyed("df/dp finite difference", "dfdp_finite_difference_hz_per_unit"), Column::keyed("(p/f)·df/dp (–)", "normalised_sensitivity")],
            rows,
        )),
    ];
    if let Some(rg) = &r.range {
        let p = &rg.parameter;
        // One series per mode type (the colours of every figure), each point where a sorted mode has it.
        let series = crate::analysis::common::TYPES
            .iter()
            .filter_map(|&kind| {
                let points: Vec<(f64, f64)> = rg
                    .frequencies_hz
                    .iter()
                    .zip(&rg.mode_types)
                    .flat_map(|(f, t)| rg.values.iter().zip(f).zip(t).filter(|(_, t)| **t == kind).map(|((x, f), _)| (*x, *f)))
                    .collect();
                (!points.is_empty()).then(|| Series { name: kind.name().into(), colour: crate::analysis::common::type_colour(kind), points, style: Style::Dots })
            })
            .collect();
        let mut plot = XyPlot::new("Frequencies against the parameter", crate::model::param_axis_label(p, p), "Frequency (Hz)", series);
        plot.x_log = XyPlot::spans_decades(rg.values.iter().copied());
        blocks.push(Block::Figures { caption: format!("Natural frequencies against {p}, coloured by mode type (cf. figure 5-14)"), plots: vec![Plot::Xy(plot)] });
    }
    blocks
}
