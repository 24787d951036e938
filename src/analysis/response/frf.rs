//! `kind: frf` — receptances (displacement per unit force) between chosen coordinates over a frequency
//! range, at one or more carrier speeds (thesis 4.8, figures 4-16…4-19), magnitude in dB re 1 m/N and
//! phase, with the resonance peaks listed. Viscous damping, Coriolis (Ω·G) and hysteretic loss factors all
//! enter the dynamic stiffness K − ω²M + iω·C + i·K_h. On a gear train the speeds are its input speeds and
//! every planetary stage is in its own carrier frame; coordinates are the train's (`low_speed.sun.x`).

use crate::analysis::common::check_frame_speed;
use crate::input::values::FrameSpec;
use crate::analysis::{FrfSource, Kind, Block, Cell, Datum, RunCtx, Table, Tidy};
use crate::error::Result;
use crate::model::{self, Frame};
use crate::num;
use crate::numerics::{self, C64};
use crate::plot::{Plot, Series, Style, XyPlot};
use crate::input::budget::{self, Cost};
use crate::input::values::{check_grid, CoordSpec, Grid, OperatingPoint};
use crate::input::{CheckCtx, S};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use crate::numerics::spectral::peaks;

/// `frf` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// `fixed` or `rotating` (default: rotating when some speed is not 0, fixed otherwise).
    #[serde(default)]
    pub frame: Option<S<FrameSpec>>,
    /// Carrier speeds, rpm (default [0]).
    #[serde(default)]
    pub speeds_rpm: Option<S<Grid>>,
    /// Frequencies, Hz, e.g. `{from: 1, to: 400, points: 800}`.
    pub frequency_hz: S<Grid>,
    /// Point receptances: each coordinate excited and measured at itself.
    #[serde(default)]
    pub points: Vec<CoordSpec>,
    /// Transfer receptances.
    #[serde(default)]
    pub transfers: Vec<TransferSpec>,
    /// Keep the Coriolis term (default true).
    #[serde(default)]
    pub coriolis: Option<bool>,
    /// Minimum prominence of a listed peak, dB (default 1).
    #[serde(default)]
    pub peak_prominence_db: Option<S<f64>>,
    /// Complex noise on every receptance, to make synthetic measurements: each value times
    /// 1 + level·(n₁ + i·n₂)/√2 with n₁, n₂ standard normal (seeded, so reruns are identical).
    #[serde(default)]
    pub noise: Option<Noise>,
    /// The receptances once computed (the analysis's own run and every analysis that takes them share one
    /// computation).
    #[serde(skip)]
    #[schemars(skip)]
    computed: std::sync::OnceLock<(Receptances, Vec<Method>)>,
}

/// `noise: {level, seed}`.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Noise {
    /// The relative RMS of the complex noise, e.g. 0.01 for 1 %.
    pub level: S<f64>,
    /// The seed of the random stream (default 1).
    #[serde(default)]
    pub seed: Option<u64>,
}

/// A transfer receptance.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TransferSpec {
    /// Where the displacement is taken.
    pub response: CoordSpec,
    /// Where the unit force acts.
    pub excitation: CoordSpec,
}

impl Spec {
    fn frame(&self) -> Frame {
        crate::input::values::frame_or_default(self.frame.as_ref(), &self.speeds())
    }
    fn speeds(&self) -> Vec<f64> {
        self.speeds_rpm.as_ref().map(|g| g.value.values()).unwrap_or_else(|| vec![0.0])
    }
    /// The names under which the receptances are offered to other analyses (`frf: {estimate: <id>,
    /// response: <name>}`): the coordinates as written, `response / excitation` for a transfer.
    fn offered(&self) -> Vec<String> {
        self.points
            .iter()
            .map(|p| p.written())
            .chain(self.transfers.iter().map(|t| format!("{} / {}", t.response.written(), t.excitation.written())))
            .collect()
    }
    /// (response, excitation) DOF indices and labels.
    fn curves(&self, s: &Subject) -> Vec<(usize, usize, String)> {
        let mut v = Vec::new();
        for p in &self.points {
            if let Some(i) = s.index(p) {
                v.push((i, i, s.labels[i].clone()));
            }
        }
        for t in &self.transfers {
            if let (Some(r), Some(e)) = (s.index(&t.response), s.index(&t.excitation)) {
                v.push((r, e, format!("{} / {}", s.labels[r], s.labels[e])));
            }
        }
        v
    }
}

/// What the receptances are computed on: a gear's model, or a train's (its stages each in their own carrier
/// frame, its speeds the input's), with the coordinates' labels.
struct Subject {
    model: model::GearModel,
    labels: Vec<String>,
    /// A train's model, whose bodies name the UFF nodes.
    train: Option<model::train::TrainModel>,
}

impl Subject {
    fn of(plant: &crate::input::Plant) -> Result<Subject> {
        use crate::input::Plant;
        match plant {
            Plant::Train(t) => {
                let tm = model::train::build(t);
                Ok(Subject { model: tm.model.clone(), labels: tm.labels(), train: Some(tm) })
            }
            Plant::Gear(g) => {
                let m = model::build(g);
                Ok(Subject { labels: m.dofs.iter().map(|d| d.label()).collect(), model: m, train: None })
            }
            _ => Err(crate::error::Error::Internal("frf runs on a gear or a train".into())),
        }
    }
    fn index(&self, c: &CoordSpec) -> Option<usize> {
        match self.train {
            Some(_) => crate::analysis::common::train_coordinate(&self.labels, c).ok(),
            None => c.index(&self.model),
        }
    }
    /// The equations at `rpm` (a train's input speed: each stage at its carrier's).
    fn system(&self, frame: Frame, rpm: f64, coriolis: bool) -> crate::model::SecondOrder {
        match &self.train {
            Some(t) => t.system(crate::num::rad_s(rpm), coriolis),
            None => self.model.system(frame, crate::num::rad_s(rpm), coriolis),
        }
    }
}

/// Largest error of the modal expansion against the direct solve that is accepted.
const MODAL_TOL: f64 = 1e-9;

/// The modal expansion of the receptances, when it applies and reproduces the direct solve to
/// [`MODAL_TOL`] at the grid frequencies nearest to every lightly damped pole and at both ends of the grid
/// (where an expansion goes wrong first); `None` means: solve directly at every frequency.
fn modal_expansion(sys: &crate::model::SecondOrder, inputs: &[usize], freqs: &[f64]) -> Result<Option<numerics::ModalReceptance>> {
    if freqs.len() < 8 {
        return Ok(None);
    }
    let Some(e) = numerics::ModalReceptance::new(sys, inputs)? else { return Ok(None) };
    let ws: Vec<f64> = freqs.iter().map(|f| f * std::f64::consts::TAU).collect();
    let nearest = |w: f64| ws.iter().copied().min_by(|a, b| (a - w).abs().total_cmp(&(b - w).abs())).unwrap_or(w);
    let mut check: Vec<f64> = vec![ws[0], ws[ws.len() - 1]];
    check.extend(e.poles().iter().filter(|p| p.im > 0.0 && -p.re < 0.2 * p.norm()).map(|p| nearest(p.im)));
    check.sort_by(f64::total_cmp);
    check.dedup();
    match e.check(sys, inputs, &check) {
        Ok(err) if err <= MODAL_TOL => Ok(Some(e)),
        _ => Ok(None),
    }
}

impl FrfSource for Spec {
    fn responses(&self) -> Vec<String> {
        self.offered()
    }

    fn frf(&self, ctx: &RunCtx, response: &str) -> Result<crate::analysis::common::measured_frf::Measured> {
        let c = self.offered().iter().position(|r| r == response).ok_or_else(|| crate::error::Error::Internal(format!("no receptance `{response}`")))?;
        let (h, _) = self.receptances(ctx)?;
        Ok(crate::analysis::common::measured_frf::Measured { f: self.frequency_hz.value.values(), h: h[0][c].clone(), complex: true, exponential_window_s: None })
    }
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn cost(&self, ctx: &CheckCtx) -> Cost {
        let speeds = self.speeds_rpm.as_ref().map_or(1, |s| s.value.len()) as f64;
        let freqs = self.frequency_hz.value.len() as f64;
        let kept = (self.points.len() + self.transfers.len()) as f64 * 3.0;
        let (bytes, flops) = budget::solve_cost(speeds * freqs, ctx.dofs(), kept);
        Cost::of(&self.frequency_hz, "frequency_hz", bytes, flops, format!("{speeds:.0} speeds × {freqs:.0} frequencies of a {} DOF model", ctx.dofs()))
    }

    fn needs_gear(&self) -> bool {
        false
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let frame = self.frame();
        let train = ctx.train().ok();
        if train.is_none() {
            ctx.gear()?;
        }
        if let (Some(_), Some(f)) = (train, self.frame.as_ref().filter(|f| f.value == FrameSpec::Fixed)) {
            return Err(ctx.error(f, "frame", "a train's stages each turn in their own carrier frame", Some("drop `frame` (the rotating frames, at the input speeds)".into())));
        }
        if let Some(s) = &self.speeds_rpm {
            check_grid(ctx, s, "speeds_rpm", -1e6, 1e6, 100, "rpm")?;
            for v in s.value.values() {
                let sp = crate::input::S { value: v, referenced: s.referenced, defined: s.defined };
                match train {
                    Some(t) => crate::analysis::train::common::check_speed(ctx, t, &sp, "speeds_rpm")?,
                    None => check_frame_speed(ctx, frame, Some(&sp))?,
                }
            }
        }
        check_grid(ctx, &self.frequency_hz, "frequency_hz", 0.0, 1e7, 100_000, "Hz")?;
        let coords = self.points.iter().enumerate().map(|(i, p)| (p, format!("points[{i}]"))).chain(self.transfers.iter().enumerate().flat_map(|(i, t)| [(&t.response, format!("transfers[{i}].response")), (&t.excitation, format!("transfers[{i}].excitation"))]));
        match train {
            Some(t) => {
                let labels = model::train::build(t).labels();
                for (c, field) in coords {
                    crate::analysis::common::resolve_train_coordinate(ctx, &labels, c, &field)?;
                }
            }
            None => {
                let m = model::build(ctx.gear()?);
                for (c, field) in coords {
                    c.resolve(ctx, &m, &field)?;
                }
            }
        }
        if let Some(nz) = &self.noise {
            if !(nz.level.value.is_finite() && (0.0..=1.0).contains(&nz.level.value)) {
                return Err(ctx.error(&nz.level, "noise.level", format!("must be a relative noise level from 0 to 1 (0.01 for 1 %), got {}", nz.level.value), None));
            }
        }
        if self.points.is_empty() && self.transfers.is_empty() {
            return Err(ctx.error(&self.frequency_hz, "points", "no receptance asked for", Some("list `points: [{body: sun, dir: x}]` or `transfers: [{response: …, excitation: …}]`".into())));
        }
        Ok(())
    }

    fn frf_source(&self) -> Option<&dyn FrfSource> {
        (self.speeds().len() == 1).then_some(self as &dyn FrfSource)
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        let frame = self.frame();
        let speeds = self.speeds();
        let freqs = self.frequency_hz.value.values();
        let subject = Subject::of(ctx.plant)?;
        let curves = self.curves(&subject);
        let prom = self.peak_prominence_db.as_ref().map(|p| p.value).unwrap_or(1.0);
        let (h, methods) = self.receptances(ctx)?;
        let db = |c: C64| 20.0 * c.norm().max(1e-300).log10();
        let curves = curves
            .iter()
            .enumerate()
            .map(|(ci, (_, _, label))| Curve {
                label: label.clone(),
                speeds: speeds
                    .iter()
                    .enumerate()
                    .map(|(si, &rpm)| {
                        let mags: Vec<f64> = h[si][ci].iter().map(|&c| db(c)).collect();
                        let pk = peaks(&freqs, &mags, prom);
                        CurveAtSpeed {
                            speed_rpm: rpm,
                            peaks_hz: pk.iter().map(|p| p.0).collect(),
                            peaks_db: pk.iter().map(|p| p.1).collect(),
                            magnitude_db: mags.iter().map(|&x| num::json(x)).collect(),
                            phase_deg: h[si][ci].iter().map(|c| num::json(c.arg().to_degrees())).collect(),
                        }
                    })
                    .collect(),
            })
            .collect();
        let train_bodies = subject.train.as_ref().map(|t| t.bodies.iter().map(|b| b.name.clone()).collect());
        let frame = if subject.train.is_some() { Frame::Rotating } else { frame };
        let r = Results { train_bodies, at: OperatingPoint { frame, coriolis: self.coriolis.unwrap_or(true), speeds_rpm: speeds }, frequencies_hz: freqs, method: methods, curves, peak_prominence_db: prom, noise: self.noise.as_ref().map(|n| NoiseResult { level: n.level.value, seed: n.seed.unwrap_or(1) }) };
        Ok(r)
    }
}

/// Receptances h[speed][curve][frequency].
type Receptances = Vec<Vec<Vec<C64>>>;

impl Spec {
    /// The receptances h[speed][curve][frequency] (with the noise, if asked for) and how each speed's
    /// were computed.
    fn receptances(&self, ctx: &RunCtx) -> Result<(Receptances, Vec<Method>)> {
        if let Some(r) = self.computed.get() {
            return Ok(r.clone());
        }
        let r = self.solve(ctx)?;
        Ok(self.computed.get_or_init(|| r).clone())
    }

    /// Computes [`Spec::receptances`].
    fn solve(&self, ctx: &RunCtx) -> Result<(Receptances, Vec<Method>)> {
        let subject = Subject::of(ctx.plant)?;
        let frame = self.frame();
        let speeds = self.speeds();
        let freqs = self.frequency_hz.value.values();
        let curves = self.curves(&subject);
        let inputs: Vec<usize> = {
            let mut v: Vec<usize> = curves.iter().map(|c| c.1).collect();
            v.sort_unstable();
            v.dedup();
            v
        };
        let bar = ctx.bar(speeds.len() * freqs.len(), "frf");
        let mut h: Vec<Vec<Vec<C64>>> = Vec::new();
        let mut methods = Vec::new();
        for &rpm in &speeds {
            let sys = subject.system(frame, rpm, self.coriolis.unwrap_or(true));
            let modal = modal_expansion(&sys, &inputs, &freqs)?;
            methods.push(if modal.is_some() { Method::Modal } else { Method::Direct });
            let pairs: Vec<(usize, usize)> = curves
                .iter()
                .map(|(r, e, _)| (*r, inputs.iter().position(|i| i == e).expect("input listed")))
                .collect();
            let ws: Vec<f64> = freqs.iter().map(|f| f * std::f64::consts::TAU).collect();
            h.push(match &modal {
                // By modal superposition: only the asked-for receptances, a few µs for the whole grid.
                Some(e) => {
                    let c = e.curves(&ws, &pairs);
                    bar.add(ws.len());
                    c
                }
                None => {
                    use rayon::prelude::*;
                    let cols: Vec<Vec<Vec<C64>>> = ws
                        .par_iter()
                        .map(|&w| {
                            let r = numerics::receptance(&sys, w, &inputs);
                            bar.tick();
                            r
                        })
                        .collect::<Result<_>>()?;
                    pairs.iter().map(|&(r, j)| cols.iter().map(|c| c[j][r]).collect()).collect()
                }
            });
        }
        if let Some(nz) = &self.noise {
            use rand::SeedableRng;
            use rand_distr::{Distribution, StandardNormal};
            let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(nz.seed.unwrap_or(1));
            for v in h.iter_mut().flatten().flatten() {
                let (a, b): (f64, f64) = (StandardNormal.sample(&mut rng), StandardNormal.sample(&mut rng));
                *v *= C64::new(1.0, 0.0) + C64::new(a, b) * (nz.level.value / std::f64::consts::SQRT_2);
            }
        }
        Ok((h, methods))
    }
}

/// How the receptances at one speed were computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Method {
    /// Modal superposition of the state-space modes (checked against the direct solve).
    Modal,
    /// A direct solve of the dynamic stiffness at every frequency.
    Direct,
}

/// Receptance curves at every speed, with their peaks.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The frame of the equations, the speeds and the Coriolis switch.
    #[serde(flatten)]
    pub at: OperatingPoint,
    /// The frequencies, Hz.
    pub frequencies_hz: Vec<f64>,
    /// How each speed's receptances were computed.
    pub method: Vec<Method>,
    /// One curve per receptance asked for.
    pub curves: Vec<Curve>,
    /// The least prominence of a listed peak, dB.
    pub peak_prominence_db: f64,
    /// The synthetic noise on the receptances, if any.
    pub noise: Option<NoiseResult>,
    /// On a train: its bodies in order, whose positions (from 1) are the UFF file's node numbers.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub train_bodies: Option<Vec<String>>,
}

/// The noise put on synthetic receptances.
#[derive(Debug, Serialize, JsonSchema)]
pub struct NoiseResult {
    /// Relative RMS of the complex noise.
    pub level: f64,
    /// The seed.
    pub seed: u64,
}

/// One receptance.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Curve {
    /// `response / excitation` coordinates (one label for a point receptance).
    pub label: String,
    /// At each speed.
    pub speeds: Vec<CurveAtSpeed>,
}

/// One receptance at one speed.
#[derive(Debug, Serialize, JsonSchema)]
pub struct CurveAtSpeed {
    /// Carrier speed, rpm.
    pub speed_rpm: f64,
    /// Peak frequencies, Hz.
    pub peaks_hz: Vec<f64>,
    /// Peak magnitudes, dB re 1 m/N.
    pub peaks_db: Vec<f64>,
    /// Magnitude at each frequency, dB re 1 m/N.
    pub magnitude_db: Vec<Option<f64>>,
    /// Phase at each frequency, degrees.
    pub phase_deg: Vec<Option<f64>>,
}

/// The text, the table of peaks (one row per peak as data) and the magnitude plots.
pub fn present(r: &Results) -> Vec<Block> {
    let freqs = &r.frequencies_hz;
    let mut rows = Vec::new();
    let mut tidy = Vec::new();
    let mut bode = Vec::new();
    for c in &r.curves {
        let mut series = Vec::new();
        let mut phase = Vec::new();
        let mut peaks = Vec::new();
        // One row per receptance, one column per speed (the tidy CSV is long: one row per peak).
        let mut row = vec![Cell::text(c.label.clone())];
        row.extend(c.speeds.iter().map(|cs| Cell::values(&cs.peaks_hz, cs.peaks_hz.iter().map(|p| num::fixed(*p, 2)).collect::<Vec<_>>().join(", "))));
        rows.push(row);
        for (si, cs) in c.speeds.iter().enumerate() {
            for (k, (f, d)) in cs.peaks_hz.iter().zip(&cs.peaks_db).enumerate() {
                tidy.push(vec![Datum::Text(c.label.clone()), Datum::Num(cs.speed_rpm), Datum::Num((k + 1) as f64), Datum::Num(*f), Datum::Num(*d)]);
            }
            series.push(Series { name: format!("{} rpm", num::short(cs.speed_rpm)), colour: si, points: freqs.iter().copied().zip(cs.magnitude_db.iter().map(|x| x.unwrap_or(f64::NAN))).collect(), style: Style::Line });
            phase.push(Series { name: format!("{} rpm", num::short(cs.speed_rpm)), colour: si, points: wrapped(freqs, &cs.phase_deg), style: Style::Line });
            peaks.push(Series { name: format!("peaks, {} rpm", num::short(cs.speed_rpm)), colour: si, points: cs.peaks_hz.iter().copied().zip(cs.peaks_db.iter().copied()).collect(), style: Style::Peak });
        }
        series.append(&mut peaks);
        let mut mag = XyPlot::new(format!("Receptance {}", c.label), "Frequency (Hz)", "Receptance (dB re 1 m/N)", series);
        let mut ph = XyPlot::new(format!("Phase of {}", c.label), "Frequency (Hz)", "Phase (°)", phase);
        ph.y_range = Some((-180.0, 180.0));
        // A log-frequency axis where the band spans a decade or more (the Bode convention).
        let log = freqs[0] > 0.0 && freqs[freqs.len() - 1] >= 10.0 * freqs[0];
        mag.x_log = log;
        ph.x_log = log;
        bode.push(vec![mag, ph]);
    }

    let methods = &r.method;
    let uff = Block::File {
        path: "receptances.uff".into(),
        caption: match &r.train_bodies {
            None => "The model's receptances as UFF 58 (complex, one function per receptance and speed; nodes: carrier 1, ring 2, sun 3, planet n 3 + n; directions x 1, y 2 (radial 1, tangential 2 for planets), u 6), for test software to overlay on measurements".into(),
            Some(b) => format!("The model's receptances as UFF 58 (complex, one function per receptance and speed; nodes: the train's bodies {}; directions x 1, y 2 (radial 1, tangential 2 for planets), u and θ 6), for test software to overlay on measurements", b.iter().enumerate().map(|(i, b)| format!("{b} {}", i + 1)).collect::<Vec<_>>().join(", ")),
        },
        contents: uff_file(r).into_bytes(),
    };
    vec![
        Block::Text(format!(
            "Receptances H = x/F = (K − ω²M + iωC + iK_h)⁻¹ in the {} frame{}; {} frequencies from {} to {} Hz, {}. Peaks are local maxima at least {} dB prominent, refined by a parabola.",
            r.at.frame.name(),
            if r.at.frame == Frame::Rotating { " (Coriolis, damping cross and centripetal terms at each speed)" } else { "" },
            freqs.len(),
            num::short(freqs[0]),
            num::short(freqs[freqs.len() - 1]),
            match (methods.iter().filter(|m| **m == Method::Modal).count(), methods.len()) {
                (0, _) => "by a direct solve at every frequency".to_string(),
                (a, b) if a == b => "by modal superposition of the state-space modes, one eigen-decomposition per speed (checked against the direct solve to 1e-9 near every lightly damped pole and at the ends of the range)".to_string(),
                (a, b) => format!("by modal superposition at {a} of the {b} speeds (checked against the direct solve to 1e-9) and a direct solve at every frequency where the expansion does not apply"),
            },
            num::short(r.peak_prominence_db)
        ) + &r.noise.as_ref().map(|n| format!(" Synthetic measurements: every receptance carries complex noise of {} % RMS (each value times 1 + {}·(n₁ + i·n₂)/√2, n₁ and n₂ standard normal, seed {}), here and in the UFF file.", num::short(100.0 * n.level), num::short(n.level), n.seed)).unwrap_or_default()),
        Block::Table(
            Table::new(if r.train_bodies.is_some() { "Receptance peaks (Hz) at each input speed" } else { "Receptance peaks (Hz) at each carrier speed" }, std::iter::once("Receptance".to_string()).chain(r.curves.first().into_iter().flat_map(|c| &c.speeds).map(|s| format!("{} rpm", num::short(s.speed_rpm)))).map(Into::into).collect(), rows)
                .with_tidy(Tidy { columns: ["receptance", "speed_rpm", "peak", "frequency_hz", "magnitude_db"].map(String::from).to_vec(), rows: tidy }),
        ),
    ]
    .into_iter()
    .chain(std::iter::once(uff))
    .chain(small_multiples(r, bode))
    .collect()
}

/// The receptances' Bode plots as small multiples: one figure, one Bode plot each, on the same magnitude
/// axis so that they compare at a glance, the speeds' legend under the first only.
fn small_multiples(r: &Results, bode: Vec<Vec<XyPlot>>) -> Option<Block> {
    let finite = r.curves.iter().flat_map(|c| &c.speeds).flat_map(|s| s.magnitude_db.iter().flatten()).filter(|v| v.is_finite());
    let (lo, hi) = finite.fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(*v), b.max(*v)));
    let shared = (bode.len() > 1 && hi > lo).then(|| ((lo / 10.0).floor() * 10.0, (hi / 10.0).ceil() * 10.0 + 0.06 * (hi - lo)));
    let several = bode.len() > 1;
    let plots: Vec<Plot> = bode
        .into_iter()
        .enumerate()
        .map(|(k, mut stack)| {
            if let Some(range) = shared {
                stack[0].y_range = Some(range);
            }
            if k > 0 {
                stack.iter_mut().for_each(|p| p.legend = false);
            }
            Plot::Stack(stack)
        })
        .collect();
    (!plots.is_empty()).then(|| Block::Figures {
        caption: if several {
            format!("Receptances {}: one Bode plot each, magnitude in dB with its peaks (▽) above the phase on one frequency axis, every magnitude on the same scale; one colour per carrier speed, named under the first (cf. thesis figures 4-16 to 4-19)", r.curves.iter().map(|c| c.label.as_str()).collect::<Vec<_>>().join(", "))
        } else {
            format!("Receptance {}: magnitude in dB with its peaks (▽) above the phase on one frequency axis (Bode), one colour per carrier speed (cf. thesis figures 4-16 to 4-19)", r.curves.iter().map(|c| c.label.as_str()).collect::<String>())
        },
        plots,
    })
}

/// The receptances as UFF 58: magnitude and phase back to complex values (frequencies where either is
/// undefined, such as 0 Hz, are left out).
fn uff_file(r: &Results) -> String {
    use crate::recording::uff::Function;
    // A train's coordinate `stage.body.dir` is node (its body's position) and direction.
    let dof = |c: &str| match &r.train_bodies {
        None => crate::recording::uff::gear_dof(c),
        Some(bodies) => {
            let (body, dir) = c.rsplit_once('.').unwrap_or((c, ""));
            let node = bodies.iter().position(|b| b == body).map_or(0, |i| i as i64 + 1);
            let dir = match dir {
                "x" | "radial" => 1,
                "y" | "tangential" => 2,
                "u" | "θ" => 6,
                _ => 0,
            };
            (body.chars().take(10).collect(), node, dir)
        }
    };
    let mut out = Vec::new();
    for c in &r.curves {
        let (resp, exc) = c.label.split_once(" / ").unwrap_or((&c.label, &c.label));
        for cs in &c.speeds {
            let (mut x, mut y) = (Vec::new(), Vec::new());
            for ((f, m), p) in r.frequencies_hz.iter().zip(&cs.magnitude_db).zip(&cs.phase_deg) {
                if let (Some(m), Some(p)) = (m, p) {
                    x.push(*f);
                    y.push(C64::from_polar(10f64.powf(m / 20.0), p.to_radians()));
                }
            }
            if x.is_empty() {
                continue;
            }
            out.push(Function::frf(
                format!("{} at {} rpm", c.label, num::short(cs.speed_rpm)),
                "gearlab model receptance",
                dof(resp),
                dof(exc),
                x,
                y,
                8,
            ));
        }
    }
    crate::recording::uff::write(&out)
}

/// A phase curve (degrees, wrapped to ±180°) broken where it wraps, so no vertical line joins +180° and
/// −180°.
fn wrapped(freqs: &[f64], phase: &[Option<f64>]) -> Vec<(f64, f64)> {
    let mut out = Vec::with_capacity(freqs.len());
    let mut last: Option<f64> = None;
    for (f, p) in freqs.iter().zip(phase) {
        let p = p.unwrap_or(f64::NAN);
        if last.is_some_and(|l| (p - l).abs() > 180.0) {
            out.push((f64::NAN, f64::NAN));
        }
        out.push((*f, p));
        last = p.is_finite().then_some(p);
    }
    out
}
