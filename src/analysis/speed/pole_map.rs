//! `kind: pole_map` — the damped poles in the s-plane at several carrier speeds (thesis 4.9, figure 4-21),
//! with every right-half-plane pole flagged and classified (real divergence or oscillatory flutter, and
//! which mode it belongs to), and a stability summary: the threshold speeds found by bisection.
//!
//! The thesis claims stability up to 2000 rpm. In its own model that is false: the rigid-body mode becomes
//! a real divergent pole s ≈ +0.3·Ω for every Ω > 0 (the −Ω²·m_p centripetal term acts on a mode with no
//! stiffness). The report shows and explains it; `gear.centrifugal_preload: true` removes it.

use crate::analysis::{Kind, Block, Cell, Column, RunCtx, Table};
use crate::error::Result;
use crate::model::modes::{self, Mode, ModeType, Stability};
use crate::model::{self, Frame, GearModel};
use crate::num;
use crate::plot::{Plot, Series, Shades, Style, XyPlot};
use crate::input::budget::{self, Cost};
use crate::input::values::{check_grid, Grid, OperatingPoint};
use crate::input::{CheckCtx, S};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `pole_map` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// Carrier speeds, rpm.
    pub speeds_rpm: S<Grid>,
    /// Keep the Coriolis term (default true).
    #[serde(default)]
    pub coriolis: Option<bool>,
    /// Search for threshold speeds up to this speed (default twice the highest listed speed).
    #[serde(default)]
    pub search_to_rpm: Option<S<f64>>,
    /// Scan step of the threshold search, rpm (default 10; refined by bisection to 0.01 rpm).
    #[serde(default)]
    pub search_step_rpm: Option<S<f64>>,
}


fn modes_at(m: &GearModel, rpm: f64, coriolis: bool) -> Result<Vec<Mode>> {
    Ok(modes::solve(m, &m.system(Frame::Rotating, crate::num::rad_s(rpm), coriolis), modes::MULTIPLICITY_REL_TOL)?.0)
}

/// Right-half-plane modes: (is_real, growth rate Re(s), the mode).
/// The growing poles, with their class (the classification every analysis shares).
fn unstable(modes: &[Mode]) -> Vec<(&Mode, Stability)> {
    modes.iter().zip(modes::stabilities(modes)).filter(|(_, s)| s.unstable()).collect()
}

/// The first speed in (from, to] at which `bad` holds, by a scan with `step` and bisection to 0.01 rpm.
fn threshold(from: f64, to: f64, step: f64, bad: &dyn Fn(f64) -> Result<bool>) -> Result<Option<f64>> {
    let mut lo = from;
    let mut s = from;
    while s < to {
        let next = (s + step).min(to);
        if bad(next)? {
            let mut hi = next;
            while hi - lo > 0.01 {
                let mid = 0.5 * (lo + hi);
                if bad(mid)? {
                    hi = mid;
                } else {
                    lo = mid;
                }
            }
            return Ok(Some(hi));
        }
        lo = next;
        s = next;
    }
    Ok(None)
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let to = self.search_to_rpm.as_ref().map_or(0.0, |s| s.value.abs());
        let step = self.search_step_rpm.as_ref().map_or(100.0, |s| s.value.abs()).max(1e-300);
        let count = self.speeds_rpm.value.len() as f64 + (to / step).ceil() + 200.0;
        let (bytes, flops) = budget::eigen_cost(count, ctx.dofs());
        let field = if self.search_step_rpm.is_some() { "search_step_rpm" } else { "speeds_rpm" };
        let at = self.search_step_rpm.as_ref().map_or(self.speeds_rpm.referenced, |s| s.referenced);
        Cost::of(&S { value: (), referenced: at, defined: at }, field, bytes, flops, format!("{count:.0} eigenproblems of a {} DOF model", ctx.dofs()))
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        check_grid(ctx, &self.speeds_rpm, "speeds_rpm", 0.0, 1e6, 1000, "rpm")?;
        crate::analysis::common::check_isotropic(ctx, &self.speeds_rpm, "speeds_rpm")?;
        for (v, f) in [(&self.search_to_rpm, "search_to_rpm"), (&self.search_step_rpm, "search_step_rpm")] {
            if let Some(v) = v {
                if !(v.value > 0.0 && v.value <= 1e6) {
                    return Err(ctx.error(v, f, format!("must be a positive speed up to 1e6 rpm, got {}", v.value), None));
                }
            }
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let m = model::build(ctx.gear()?);
        let coriolis = self.coriolis.unwrap_or(true);
        let speeds = self.speeds_rpm.value.values();
        let per_speed: Vec<Vec<Mode>> = speeds.iter().map(|&s| modes_at(&m, s, coriolis)).collect::<Result<_>>()?;
        let all_poles = |rpm: f64| -> Result<Vec<num_complex::Complex<f64>>> {
            let mut p: Vec<_> = crate::model::cyclic::eigenvalues_at(&m, Frame::Rotating, crate::num::rad_s(rpm), coriolis)?;
            // Parts below 1e-11 of the largest pole are rounding (the rigid-body double zero splits by
            // ~√ε·|A| in any method): written as 0 so reports do not carry noise.
            let scale = p.iter().fold(1.0f64, |a, s| a.max(s.norm()));
            for s in p.iter_mut() {
                if s.re.abs() < 1e-11 * scale {
                    s.re = 0.0;
                }
                if s.im.abs() < 1e-11 * scale {
                    s.im = 0.0;
                }
            }
            p.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
            Ok(p)
        };
        let poles: Vec<Vec<[f64; 2]>> = speeds.iter().map(|&s| all_poles(s).map(|v| v.iter().map(|c| [c.re, c.im]).collect())).collect::<Result<_>>()?;

        // Flag and classify right-half-plane poles.
        let mut unstable_poles = Vec::new();
        for (k, ms) in per_speed.iter().enumerate() {
            for (md, st) in unstable(ms) {
                let kind = if st == Stability::Divergence { Instability::Divergence } else { Instability::Flutter };
                unstable_poles.push(UnstablePole { speed_rpm: speeds[k], pole: [md.pole.re, md.pole.im], kind, mode_type: md.kind, frequency_hz: md.frequency_hz });
            }
        }
        let top = speeds.iter().copied().fold(0.0f64, f64::max);
        let to = self.search_to_rpm.as_ref().map(|s| s.value).unwrap_or((2.0 * top).max(1.0));
        let step = self.search_step_rpm.as_ref().map(|s| s.value).unwrap_or(10.0);
        let oscillatory = threshold(0.0, to, step, &|s| Ok(unstable(&modes_at(&m, s, coriolis)?).iter().any(|u| u.1 == Stability::Flutter)))?;
        let divergence = threshold(0.0, to, step, &|s| Ok(unstable(&modes_at(&m, s, coriolis)?).iter().any(|u| u.1 == Stability::Divergence)))?;
        let r = Results {
            at: OperatingPoint { frame: Frame::Rotating, coriolis, speeds_rpm: speeds },
            poles,
            unstable: unstable_poles,
            stability: Thresholds { search_to_rpm: to, search_step_rpm: step, first_oscillatory_instability_rpm: oscillatory, first_divergence_rpm: divergence },
        };
        Ok(r)
    }
}

/// The poles at every speed, the growing ones, and the threshold speeds.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The frame (always the rotating frame), the speeds and the Coriolis switch.
    #[serde(flatten)]
    pub at: OperatingPoint,
    /// Every pole [Re(s) 1/s, Im(s) rad/s] at each speed, by Im(s) then Re(s).
    pub poles: Vec<Vec<[f64; 2]>>,
    /// The growing poles at the listed speeds.
    pub unstable: Vec<UnstablePole>,
    /// The threshold speeds found by a scan and bisection.
    pub stability: Thresholds,
}

/// How a pole grows.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub enum Instability {
    /// A real pole: grows without oscillating.
    #[serde(rename = "divergence (real pole)")]
    Divergence,
    /// A complex pole: an oscillation that grows.
    #[serde(rename = "flutter (oscillatory)")]
    Flutter,
}

impl Instability {
    fn words(self) -> &'static str {
        match self {
            Instability::Divergence => "divergence (real pole)",
            Instability::Flutter => "flutter (oscillatory)",
        }
    }
}

/// A growing pole.
#[derive(Debug, Serialize, JsonSchema)]
pub struct UnstablePole {
    /// Carrier speed, rpm.
    pub speed_rpm: f64,
    /// The pole [Re(s) 1/s, Im(s) rad/s].
    pub pole: [f64; 2],
    /// How it grows.
    pub kind: Instability,
    /// The Lin & Parker type of its mode.
    pub mode_type: ModeType,
    /// Its frequency, Hz.
    pub frequency_hz: f64,
}

/// The threshold speeds.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Thresholds {
    /// The search ran from 0 to this speed, rpm.
    pub search_to_rpm: f64,
    /// Its scan step, rpm (refined by bisection to 0.01 rpm).
    pub search_step_rpm: f64,
    /// The lowest speed with a growing complex pole, rpm (null: none up to `search_to_rpm`).
    pub first_oscillatory_instability_rpm: Option<f64>,
    /// The lowest speed with a growing real pole, rpm (null: none up to `search_to_rpm`).
    pub first_divergence_rpm: Option<f64>,
}

/// The text, the table of growing poles and the two pole maps.
pub fn present(r: &Results) -> Vec<Block> {
    let (speeds, poles, flagged) = (&r.at.speeds_rpm, &r.poles, &r.unstable);
    let (to, step) = (r.stability.search_to_rpm, r.stability.search_step_rpm);
    let mut blocks = vec![Block::Text(format!(
        "Poles s of the rotating-frame equations{} at {} speeds. A pole with Re(s) > 0 grows: a real one is a divergence, a complex one a flutter-type instability.",
        if r.at.coriolis { " with Coriolis, damping cross and centripetal terms" } else { "" },
        speeds.len()
    ))];
    let mut summary = match r.stability.first_oscillatory_instability_rpm {
        Some(s) => format!("The first oscillatory pole crosses into the right half-plane at {} rpm (bisection to 0.01 rpm).", num::fixed(s, 1)),
        None => format!("No oscillatory pole crosses into the right half-plane up to {} rpm.", num::short(to)),
    };
    match r.stability.first_divergence_rpm {
        Some(s) if s < step => summary.push_str(&format!(" A real pole is positive at every speed above 0 rpm: a divergence (resolved down to {} rpm, where its growth rate reaches the numerical resolution).", num::sig(s, 2))),
        Some(s) => summary.push_str(&format!(" A real divergent pole appears at {} rpm.", num::fixed(s, 1))),
        None => summary.push_str(&format!(" No real pole becomes positive up to {} rpm.", num::short(to))),
    }
    blocks.push(Block::Text(summary));
    let rigid: Vec<_> = flagged.iter().filter(|f| f.kind == Instability::Divergence && f.mode_type == ModeType::Rotational && f.speed_rpm > 0.0).collect();
    if !rigid.is_empty() {
        let ratios: Vec<String> = rigid.iter().map(|f| format!("s = +{} s⁻¹ at {} rpm ({}·Ω)", num::sig(f.pole[0], 3), num::short(f.speed_rpm), num::fixed(f.pole[0] / crate::num::rad_s(f.speed_rpm), 3))).collect();
        blocks.push(Block::Text(format!(
            "The divergent pole belongs to the rigid-body rotational mode: {}. Its cause is the centripetal term −Ω²·m_p acting on the planets' tangential motion, which this mode carries with no restoring stiffness (no torsional support on carrier and sun). This contradicts the thesis's statement (section 4.9) that the system is stable up to 2000 rpm. Physically it is an artefact: the centrifugal preload m_p·Ω²·r_c of the planet pins turns with the carrier and cancels it. Set `gear.centrifugal_preload: true` to include that geometric stiffness, under which this pole vanishes (the relative planet-damping model alone, `gear.planet_damping: relative`, does not remove it).",
            ratios.join("; ")
        )));
    }
    if !flagged.is_empty() {
        blocks.push(Block::Table(Table::new(
            "Right-half-plane poles at the listed speeds",
            vec![Column::keyed("Speed (rpm)", "speed_rpm"), Column::keyed("Re(s) (1/s)", "pole_real_per_s"), Column::keyed("Im(s) (rad/s)", "pole_imag_rad_s"), Column::keyed("Instability", "instability"), Column::keyed("Mode type", "mode_type")],
            flagged.iter().map(|f| vec![Cell::short(f.speed_rpm), Cell::sig(f.pole[0], 4), Cell::fixed(f.pole[1], 2), Cell::text(f.kind.words()), Cell::text(f.mode_type.name())]).collect(),
        )));
    }
    let series: Vec<Series> = speeds
        .iter()
        .zip(poles)
        .enumerate()
        .map(|(k, (s, p))| Series { name: format!("{} rpm", num::short(*s)), colour: k, points: p.iter().filter(|q| q[1] >= 0.0).map(|q| (q[0], q[1])).collect(), style: Style::Points })
        .collect();
    let shades = (speeds.len() > 1).then(|| Shades { label: "Carrier speed (rpm)".into(), values: speeds.to_vec() });
    let mut full = XyPlot::new("Poles in the s-plane (upper half)", "Re(s) (1/s)", "Im(s) (rad/s)", series);
    full.s_plane = true;
    full.shades = shades.clone();
    // The lightly damped region, as modal testing reads it: each oscillatory pole's damping ratio
    // ζ = −Re(s)/|s| against its natural frequency |s|/2π, so poles that the s-plane squeezes onto its
    // imaginary axis spread apart; a growing pole falls below ζ = 0.
    let light: Vec<Series> = speeds
        .iter()
        .zip(poles)
        .enumerate()
        .map(|(k, (s, p))| Series {
            name: format!("{} rpm", num::short(*s)),
            colour: k,
            points: p.iter().filter(|q| q[1] > 0.0).map(|q| (q[0].hypot(q[1]) / std::f64::consts::TAU, -100.0 * q[0] / q[0].hypot(q[1]))).collect(),
            style: Style::Points,
        })
        .collect();
    let mut zoom = XyPlot::new("Damping ratio against natural frequency", "Natural frequency (Hz)", "Damping ratio ζ (%)", light);
    zoom.shades = shades.clone();
    let (f_lo, f_hi) = zoom.series.iter().flat_map(|s| &s.points).fold((f64::INFINITY, 0.0f64), |a, q| (a.0.min(q.0), a.1.max(q.0)));
    zoom.x_log = f_lo > 0.0 && f_hi >= 10.0 * f_lo;
    let zetas = zoom.series.iter().flat_map(|s| &s.points).map(|q| q.1);
    if zetas.fold(f64::INFINITY, f64::min) < 0.0 {
        let top = zoom.series.iter().flat_map(|s| &s.points).map(|q| q.0).fold(0.0, f64::max);
        zoom.lines.push(crate::plot::RefLine { name: "ζ = 0: growing below".into(), from: (0.0, 0.0), to: (top * 1.05, 0.0), colour: 0, dash: 1 });
        zoom.lines[0].from.0 = if zoom.x_log { f_lo / 1.05 } else { 0.0 };
    }
    let plots: Vec<Plot> = [full, zoom].into_iter().map(Plot::Xy).filter(Plot::shows_data).collect();
    blocks.push(Block::Figures {
        caption: format!(
            "Pole maps: all poles with Im(s) ≥ 0{} in the s-plane with lines of constant damping ratio ζ and arcs of constant |s| (cf. thesis figure 4-21); beside it the oscillatory poles' damping ratio ζ = −Re(s)/|s| against their natural frequency |s|/2π, where the lightly damped poles the s-plane squeezes onto its imaginary axis spread apart (real poles are in the s-plane and the table only)",
            if shades.is_some() { ", coloured by carrier speed (colour bar)" } else { "" }
        ),
        plots,
    });
    blocks
}
