//! What a study computes for each case: the subject (a gear or a train) with the case's values, its
//! natural frequencies with their types at one speed, or its branches tracked over speed with the speed
//! bands where an excitation comes within the margin of one.

use serde::{Deserialize, Serialize};
use crate::error::Result;
use crate::input::validate_params;
use crate::model::modes::{self, ModeType};
use crate::model::train::{self, energy, kinematics as train_kinematics, TrainParams};
use crate::model::{self, Frame, GearParams};

/// What a study varies: a gear or a train.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)] // one per study, cloned per case
pub(super) enum Subject {
    /// A planetary stage (`gear:`).
    Gear(GearParams),
    /// A gear train (`train:`).
    Train(Box<TrainParams>),
}

impl Subject {
    /// The spec's train, or else its gear (whose absence `gear` reports).
    pub(super) fn of<'a>(train: Option<&TrainParams>, gear: impl FnOnce() -> Result<&'a GearParams>) -> Result<Subject> {
        Ok(match train {
            Some(t) => Subject::Train(Box::new(t.clone())),
            None => Subject::Gear(gear()?.clone()),
        })
    }
    /// Sets a parameter path (`gear.…` or `train.…`).
    pub(super) fn set(&mut self, path: &str, v: f64) -> std::result::Result<(), String> {
        match self {
            Subject::Gear(g) => g.set(path, v),
            Subject::Train(t) => t.set(path, v),
        }
    }
    /// Reads a parameter path.
    pub(super) fn get(&self, path: &str) -> std::result::Result<f64, String> {
        match self {
            Subject::Gear(g) => g.get(path),
            Subject::Train(t) => t.get(path),
        }
    }
    /// Checks the values a case may have changed.
    pub(super) fn validate(&self) -> std::result::Result<(), String> {
        match self {
            Subject::Gear(g) => validate_params(g),
            Subject::Train(t) => {
                for (i, st) in t.stages.iter().enumerate() {
                    if let Some(p) = t.planetary(i) {
                        validate_params(&p.gear).map_err(|e| format!("stage `{}`: {e}", st.name))?;
                    }
                }
                t.validate()
            }
        }
    }
    /// The stage names of a train (none for a gear): a mode's stage number n names stage n − 1.
    pub(super) fn stages(&self) -> Vec<String> {
        match self {
            Subject::Gear(_) => Vec::new(),
            Subject::Train(t) => t.stages.iter().map(|s| s.name.clone()).collect(),
        }
    }
    /// The excitation of every mesh at harmonic `order`: for a gear its one mesh frequency per carrier rpm
    /// (`fixed` held), for a train each mesh's per input rpm, named by stage.
    pub(super) fn meshes(&self, order: u32, fixed: model::kinematics::Member) -> Vec<Harmonic> {
        match self {
            Subject::Gear(g) => {
                let Some(t) = g.teeth else { return Vec::new() };
                let beta = model::kinematics::speeds(t, fixed, model::kinematics::Member::Carrier, 1.0)
                    .map(|s| model::kinematics::mesh_hz(t, &s))
                    .unwrap_or(0.0);
                vec![Harmonic { name: format!("{order}× mesh"), order: order as f64, beta, mesh: true, stage: 0 }]
            }
            Subject::Train(p) => {
                let Ok(s) = train_kinematics::solve(p) else { return Vec::new() };
                train_kinematics::meshes(p, &s)
                    .into_iter()
                    .map(|m| Harmonic {
                        name: format!("{order}× {} {}", p.stages[m.stage].name, m.name),
                        order: order as f64,
                        beta: m.hz_per_rpm,
                        mesh: true,
                        stage: m.stage as u8 + 1,
                    })
                    .collect()
            }
        }
    }
}

/// An excitation: order × base frequency, base = β·speed (carrier rpm of a gear, input rpm of a train).
#[derive(Debug, Clone)]
pub(super) struct Harmonic {
    pub name: String,
    pub order: f64,
    /// Base frequency per rpm, Hz/rpm.
    pub beta: f64,
    pub mesh: bool,
    /// A train's mesh: its stage number (stage index + 1); 0 reaches every mode.
    pub stage: u8,
}

impl Harmonic {
    pub(super) fn hz(&self, rpm: f64) -> f64 {
        self.order * self.beta * rpm
    }
    /// Whether it can excite a mode of stage number `stage` (0: a mode of the whole train): a stage's mesh
    /// does not reach a mode confined to another stage (its shape is zero at that mesh).
    pub(super) fn reaches(&self, stage: u8) -> bool {
        self.stage == 0 || stage == 0 || self.stage == stage
    }
}

/// A case's modes: (type, frequency) ascending, and for a train each one's stage number (stage index + 1;
/// 0 for a mode of the whole train), empty for a gear.
pub(super) type Typed = (Vec<(ModeType, f64)>, Vec<u8>);

/// A case's modes and, with `kind: campbell`, its speed bands near the excitations.
pub(super) type Tracked = (Typed, Vec<Band>);

/// What the per-case analysis needs.
pub(super) struct Inner {
    pub frame: Frame,
    pub omega: f64,
    pub coriolis: bool,
    /// With `kind: campbell`: the swept speeds, rpm, and the largest tracking step.
    pub sweep: Option<(Vec<f64>, f64)>,
}

/// The stage number of a confined mode (0 otherwise).
fn stage_number(s: Option<usize>) -> u8 {
    s.map_or(0, |s| s as u8 + 1)
}

impl Inner {
    /// The natural frequencies with their types, ascending: at the speed for `modal`; every elastic branch
    /// at the first swept speed for `campbell`.
    pub(super) fn modes(&self, s: &Subject) -> Result<Typed> {
        if self.sweep.is_some() {
            return self.campbell(s, &[], None, 0.0).map(|c| c.0);
        }
        let (m, train) = match s {
            Subject::Gear(g) => (model::build(g), None),
            Subject::Train(p) => {
                let t = train::build(p);
                (t.model.clone(), Some((t, p)))
            }
        };
        let (solved, _) = modes::solve(&m, &m.system(self.frame, self.omega, self.coriolis), modes::MULTIPLICITY_REL_TOL)?;
        let mut out = (Vec::new(), Vec::new());
        let elements = train.as_ref().map(|(t, p)| energy::elements(t, p));
        let mut j = 0;
        while j < solved.len() {
            let md = &solved[j];
            if md.frequency_hz > 0.0 {
                match (&train, &elements) {
                    (Some((t, p)), Some(el)) => {
                        let (kind, stage) = energy::classify(t, &energy::shares(t, p, el, &md.shape), &md.shape);
                        out.0.push((kind, md.frequency_hz));
                        out.1.push(stage_number(stage));
                    }
                    _ => out.0.push((md.kind, md.frequency_hz)),
                }
            }
            j += md.multiplicity.max(1);
        }
        Ok(out)
    }

    /// The tracked branches of the subject over the swept speeds: the elastic ones (positive frequency at
    /// the first speed) ascending by that frequency, and for each excitation the bands of the operating
    /// range `range` where |f_b(Ω) − h(Ω)| ≤ margin·f_b(Ω), with f_b interpolated linearly between swept
    /// speeds.
    pub(super) fn campbell(&self, s: &Subject, harmonics: &[Harmonic], range: Option<(f64, f64)>, margin: f64) -> Result<Tracked> {
        let Some((speeds, step)) = &self.sweep else { return Ok(((Vec::new(), Vec::new()), Vec::new())) };
        let (m, train) = match s {
            Subject::Gear(g) => (model::build(g), None),
            Subject::Train(p) => {
                let t = train::build(p);
                (t.model.clone(), Some((t, p)))
            }
        };
        let tracked = modes::sweep(&m, Frame::Rotating, speeds, self.coriolis, *step, &|| {})?;
        let first = &tracked[0];
        let mut elastic: Vec<usize> = (0..first.len()).filter(|&b| first[b].frequency_hz > 0.0).collect();
        elastic.sort_by(|&a, &b| first[a].frequency_hz.total_cmp(&first[b].frequency_hz).then(a.cmp(&b)));
        let freqs: Vec<f64> = elastic.iter().map(|&b| first[b].frequency_hz).collect();
        let typed: Typed = match &train {
            None => (elastic.iter().map(|&b| (first[b].kind, first[b].frequency_hz)).collect(), Vec::new()),
            Some((t, p)) => {
                let (solved, _) = modes::solve(&t.model, &t.system(crate::num::rad_s(speeds[0]), self.coriolis), modes::MULTIPLICITY_REL_TOL)?;
                let types = energy::types_by_frequency(t, p, &solved, &freqs);
                (types.iter().zip(&freqs).map(|(k, &f)| (k.0, f)).collect(), types.iter().map(|k| stage_number(k.1)).collect())
            }
        };
        let mut bands = Vec::new();
        let Some((lo, hi)) = range else { return Ok((typed, bands)) };
        for (bi, &b) in elastic.iter().enumerate() {
            let f: Vec<f64> = tracked.iter().map(|ms| ms[b].frequency_hz).collect();
            let stage = typed.1.get(bi).copied().unwrap_or(0);
            for (hi_, h) in harmonics.iter().enumerate().filter(|(_, h)| h.reaches(stage)) {
                branch_bands(&mut bands, (bi, hi_), &f, speeds, h.order * h.beta, margin, (lo, hi));
            }
        }
        Ok((typed, bands))
    }
}

/// The bands where the line f = rate·Ω comes within `margin` of the branch `f` (Hz at `speeds`), kept
/// inside the operating range.
fn branch_bands(bands: &mut Vec<Band>, (bi, hi_): (usize, usize), f: &[f64], speeds: &[f64], rate: f64, margin: f64, (lo, hi): (f64, f64)) {
    if rate <= 0.0 {
        return;
    }
    // g(Ω) = |f − rate·Ω| − margin·f ≤ 0 inside a band; d(Ω) = f − rate·Ω changes sign at a crossing.
    let at = |k: usize| (f[k] - rate * speeds[k], margin * f[k]);
    let mut open: Option<f64> = None;
    let mut crossing: Option<f64> = None;
    for k in 0..speeds.len() {
        let (d, w) = at(k);
        let inside = d.abs() <= w;
        if k > 0 {
            let (d0, w0) = at(k - 1);
            let (s0, s1) = (speeds[k - 1], speeds[k]);
            let lerp = |a: f64, b: f64| if a == b { s1 } else { s0 + (s1 - s0) * a / (a - b) };
            if d0 != 0.0 && d0.signum() != d.signum() {
                crossing = crossing.or(Some(lerp(d0, d)));
            }
            let was = d0.abs() <= w0;
            if !was && inside {
                // Entering: where |d| − w changes sign.
                open = Some(lerp(d0.abs() - w0, d.abs() - w));
            } else if was && !inside {
                let end = lerp(d0.abs() - w0, d.abs() - w);
                push_band(bands, bi, hi_, open.take().unwrap_or(s0), end, crossing.take(), lo, hi);
            }
        } else if inside {
            open = Some(speeds[0]);
        }
    }
    if let Some(a) = open {
        push_band(bands, bi, hi_, a, *speeds.last().unwrap_or(&a), crossing, lo, hi);
    }
}

/// With `kind: campbell`: a speed band in the operating range where branch `0` (an index into the case's
/// modes) is within the margin of excitation `1` (an index into the harmonics), from `2` to `3` rpm, and the
/// critical speed `4` where the line crosses the branch inside the band (none where the band only grazes it).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq, schemars::JsonSchema)]
pub struct Band(pub usize, pub usize, pub f64, pub f64, pub Option<f64>);

/// Keeps the part of a band inside the operating range [lo, hi] (its crossing only if inside too).
#[allow(clippy::too_many_arguments)]
fn push_band(bands: &mut Vec<Band>, branch: usize, harmonic: usize, a: f64, b: f64, crossing: Option<f64>, lo: f64, hi: f64) {
    let (a, b) = (a.max(lo), b.min(hi));
    if a <= b {
        bands.push(Band(branch, harmonic, a, b, crossing.filter(|c| (lo..=hi).contains(c))));
    }
}
