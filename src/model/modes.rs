//! Modes of a gear model: natural frequencies, damping ratios (eq. 4.24), normalised shapes, the
//! Lin & Parker mode type (rotational / translational / planet) and multiplicity.

use super::{GearModel, SecondOrder};
use crate::error::Result;
use crate::numerics::{self, C64};

/// The Lin & Parker mode classes, decided by which central-member coordinates move.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, PartialOrd, Ord)]
#[serde(rename_all = "lowercase")]
pub enum ModeType {
    /// Central members rotate only (x, y of carrier, ring, sun at rest).
    Rotational,
    /// Central members translate only (u of carrier, ring, sun at rest).
    Translational,
    /// Central members at rest; only the planets move.
    Planet,
    /// None of the above (e.g. unequally spaced planets).
    Mixed,
}

impl ModeType {
    /// The word used in reports.
    pub fn name(&self) -> &'static str {
        match self {
            ModeType::Rotational => "rotational",
            ModeType::Translational => "translational",
            ModeType::Planet => "planet",
            ModeType::Mixed => "mixed",
        }
    }
}

/// Which eigensolver produced the modes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Solver {
    /// Symmetric-definite generalized problem (undamped, non-gyroscopic).
    Symmetric,
    /// First-order state-space form (damped or gyroscopic).
    StateSpace,
}

/// One mode.
#[derive(Debug, Clone)]
pub struct Mode {
    /// Natural frequency in Hz: √ω² for the symmetric problem, Im(s)/2π (damped) for the state-space form.
    pub frequency_hz: f64,
    /// Modal damping ratio ζ = −Re(s)/|s| (eq. 4.24); 0 for the symmetric problem.
    pub damping_ratio: f64,
    /// The pole s in rad/s (the symmetric problem gives s = iω).
    pub pole: C64,
    /// Mode class.
    pub kind: ModeType,
    /// How many modes share this frequency (within the relative tolerance).
    pub multiplicity: usize,
    /// Shape: the largest component is +1 (complex shapes are rotated so it is real).
    pub shape: Vec<C64>,
    /// True for a real pole pair (an overdamped or divergent motion, e.g. the rigid-body mode).
    pub real_pair: bool,
}

/// Relative energy below which a group of coordinates counts as "at rest" in a mode.
const REST: f64 = 1e-6;

/// Classifies a shape by the kinetic-energy share of the central members' translations and rotations.
pub fn classify(model: &GearModel, shape: &[C64]) -> ModeType {
    let (mut trans, mut rot, mut total) = (0.0, 0.0, 0.0);
    for (i, d) in model.dofs.iter().enumerate() {
        let e = model.m[(i, i)] * shape[i].norm_sqr();
        total += e;
        if d.body.is_central() {
            match d.dir {
                super::Dir::U => rot += e,
                _ => trans += e,
            }
        }
    }
    if total == 0.0 {
        return ModeType::Mixed;
    }
    let (t, r) = (trans / total, rot / total);
    match (t < REST, r < REST) {
        (true, true) => ModeType::Planet,
        (true, false) => ModeType::Rotational,
        (false, true) => ModeType::Translational,
        (false, false) => ModeType::Mixed,
    }
}

/// Scales a shape so its largest component is exactly +1 (a defined sign and phase, for determinism).
pub fn normalise(shape: &mut [C64]) {
    let Some(big) = shape.iter().copied().max_by(|a, b| a.norm_sqr().total_cmp(&b.norm_sqr())) else {
        return;
    };
    if big.norm_sqr() == 0.0 {
        return;
    }
    // Ties in magnitude (symmetric planets) are broken by the lowest index for determinism.
    let max = big.norm();
    let first = shape.iter().copied().find(|c| c.norm() >= max * (1.0 - 1e-9)).unwrap_or(big);
    let inv = first.inv();
    for c in shape.iter_mut() {
        *c *= inv;
        // Clean rounding noise so golden files and reports do not show 1e-17 or −0.
        if c.re.abs() < 1e-12 {
            c.re = 0.0;
        }
        if c.im.abs() < 1e-12 {
            c.im = 0.0;
        }
    }
}

/// Solves the modes of `sys` (built from `model`), sorted by frequency, with types and multiplicities.
pub fn solve(model: &GearModel, sys: &SecondOrder, rel_tol: f64) -> Result<(Vec<Mode>, Solver)> {
    let (mut modes, solver) = if sys.is_conservative_symmetric() {
        let r = numerics::sym_definite(&sys.k, &sys.m)?;
        let top = r.omega2.iter().fold(0.0f64, |a, &b| a.max(b.abs()));
        let modes = r
            .omega2
            .iter()
            .enumerate()
            .map(|(j, &w2)| {
                // |ω²| below 1e-12 of the largest is a rigid-body mode: exactly 0 Hz.
                let w2 = if w2.abs() <= 1e-12 * top { 0.0 } else { w2 };
                let shape: Vec<C64> = (0..sys.n()).map(|i| C64::new(r.shapes[(i, j)], 0.0)).collect();
                let (pole, f) = if w2 >= 0.0 {
                    (C64::new(0.0, w2.sqrt()), w2.sqrt() / std::f64::consts::TAU)
                } else {
                    (C64::new((-w2).sqrt(), 0.0), 0.0)
                };
                mode_from(model, pole, f, if w2 < 0.0 { -1.0 } else { 0.0 }, shape, w2 < 0.0)
            })
            .collect::<Vec<_>>();
        (modes, Solver::Symmetric)
    } else {
        (from_poles(model, numerics::state_space(sys)?), Solver::StateSpace)
    };
    modes.sort_by(|a, b| a.frequency_hz.total_cmp(&b.frequency_hz).then(b.pole.re.total_cmp(&a.pole.re)));
    group(&mut modes, rel_tol);
    Ok((modes, solver))
}

fn mode_from(model: &GearModel, pole: C64, f: f64, zeta: f64, mut shape: Vec<C64>, real_pair: bool) -> Mode {
    normalise(&mut shape);
    let kind = classify(model, &shape);
    Mode { frequency_hz: f, damping_ratio: zeta, pole, kind, multiplicity: 1, shape, real_pair }
}

/// Turns 2n state-space poles into n modes: one per complex-conjugate pair (Im s > 0), and one per pair of
/// real poles (paired in descending order), whose frequency is 0 and whose damping ratio follows from
/// s₁s₂ = ωₙ², s₁ + s₂ = −2ζωₙ (−1 marks a divergent pair with a positive pole).
pub fn from_poles(model: &GearModel, poles: Vec<numerics::Pole>) -> Vec<Mode> {
    let scale = poles.iter().fold(0.0f64, |a, p| a.max(p.s.norm())).max(1.0);
    // A double zero (rigid-body) eigenvalue is a Jordan block: rounding splits it by ~√ε·|A|.
    let is_real = |s: C64| s.im.abs() <= 1e-7 * scale;
    let mut modes = Vec::new();
    let mut reals = Vec::new();
    for p in poles {
        if is_real(p.s) {
            reals.push(p);
        } else if p.s.im > 0.0 {
            let zeta = if p.s.norm() > 0.0 { -p.s.re / p.s.norm() } else { 0.0 };
            modes.push(mode_from(model, p.s, p.s.im / std::f64::consts::TAU, zeta, p.shape, false));
        }
    }
    reals.sort_by(|a, b| b.s.re.total_cmp(&a.s.re));
    for pair in reals.chunks(2) {
        let s1 = C64::new(pair[0].s.re, 0.0);
        let zeta = match pair {
            [a, b] => {
                let (p, q) = (a.s.re, b.s.re);
                if p > 1e-9 * scale || q > 1e-9 * scale {
                    -1.0
                } else if p * q > 0.0 {
                    -(p + q) / (2.0 * (p * q).sqrt())
                } else {
                    1.0
                }
            }
            _ => 1.0,
        };
        modes.push(mode_from(model, s1, 0.0, zeta, pair[0].shape.clone(), true));
    }
    modes
}

/// Sets multiplicities: consecutive modes whose frequencies agree within `rel_tol` (relative to the larger;
/// frequencies below 1e-9 of the largest count as equal zeros) form one group.
pub fn group(modes: &mut [Mode], rel_tol: f64) {
    let top = modes.iter().fold(0.0f64, |a, m| a.max(m.frequency_hz.abs()));
    let same = |a: f64, b: f64| (a - b).abs() <= rel_tol * a.abs().max(b.abs()) || a.abs().max(b.abs()) <= 1e-9 * top;
    let mut start = 0;
    while start < modes.len() {
        let mut end = start + 1;
        while end < modes.len() && same(modes[end].frequency_hz, modes[start].frequency_hz) {
            end += 1;
        }
        for m in &mut modes[start..end] {
            m.multiplicity = end - start;
        }
        start = end;
    }
}
