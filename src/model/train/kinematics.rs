//! Kinematics of a train: every member's speed from the input's, by propagation along the constraints
//! (Willis' equation per planetary stage with its fixed member at rest, Ω_{j+1} = −(Z_j/Z_{j+1})·Ω_j per
//! mesh of a parallel stage, equal speeds across a shaft), the total ratio, every mesh frequency, and each member's rotation
//! frequency, all per unit input speed.

use super::{Central, MemberRef, StageKind, TrainParams};
use crate::model::kinematics as stage_kin;

/// The speeds of a train's members per unit input speed.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainSpeeds {
    /// Every member and its speed per unit input speed (signed: negative turns against the input).
    pub members: Vec<(MemberRef, f64)>,
    /// Each planetary stage's planet speed per unit input speed, absolute (0 for parallel stages).
    pub planets: Vec<f64>,
}

impl TrainSpeeds {
    /// The speed ratio of `m` (its speed per unit input speed); 0 for a member not in the train.
    pub fn ratio(&self, m: MemberRef) -> f64 {
        self.members.iter().find(|(x, _)| *x == m).map_or(0.0, |(_, r)| *r)
    }
}

/// One mesh of the train and its frequency per input rpm.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainMesh {
    /// Its stage.
    pub stage: usize,
    /// `sun–planet`, `ring–planet` or `pinion–wheel`.
    pub name: String,
    /// Mesh frequency per input rpm, Hz/rpm: Z·|Ω − Ω_c|/60 per rpm.
    pub hz_per_rpm: f64,
}

/// Every rotating member of the train: each planetary stage's carrier, ring and sun, each parallel stage's
/// gears, each lumped inertia.
pub fn members(p: &TrainParams) -> Vec<MemberRef> {
    let mut v = Vec::new();
    for (stage, s) in p.stages.iter().enumerate() {
        match &s.kind {
            StageKind::Planetary(pl) => {
                for member in [Central::Carrier, Central::Ring, Central::Sun] {
                    if !(member == Central::Ring && pl.gear.remove_ring) {
                        v.push(MemberRef::Central { stage, member });
                    }
                }
            }
            StageKind::Parallel(pp) => {
                v.extend((0..pp.gears.len()).map(|gear| MemberRef::Gear { stage, gear }));
            }
        }
    }
    v.extend((0..p.inertias.len()).map(MemberRef::Lumped));
    v
}

/// Relative tolerance of two speeds one member gets from two paths (a locked train otherwise).
const CONSISTENT: f64 = 1e-9;

/// Every member's speed per unit input speed. Errors name a member the input does not reach (a train in
/// two pieces, a planetary stage whose two free members are both undriven) or a loop whose ratios do not
/// close (a train that cannot turn).
pub fn solve(p: &TrainParams) -> Result<TrainSpeeds, String> {
    let members = members(p);
    let mut known = Known::new();
    set(p, &mut known, p.input, 1.0, "the input")?;
    for (fixed, why) in fixed_members(p)? {
        set(p, &mut known, fixed, 0.0, why)?;
    }
    let mut changed = true;
    while changed {
        changed = false;
        for s in &p.shafts {
            let (a, b) = (s.ends[0], s.ends[1]);
            let why = format!("shaft `{}`", s.name);
            if let Some(&v) = known.get(&a) {
                changed |= set(p, &mut known, b, v, &why)?;
            } else if let Some(&v) = known.get(&b) {
                changed |= set(p, &mut known, a, v, &why)?;
            }
        }
        for (stage, st) in p.stages.iter().enumerate() {
            match &st.kind {
                StageKind::Parallel(pp) => changed |= chain(p, &mut known, stage, pp)?,
                StageKind::Planetary(pl) => {
                    let teeth = pl.gear.teeth.expect("a train's planetary stage has teeth");
                    let driven = [Central::Carrier, Central::Ring, Central::Sun]
                        .into_iter()
                        .filter(|&m| m != pl.fixed)
                        .find_map(|m| known.get(&MemberRef::Central { stage, member: m }).map(|&v| (m, v)));
                    let Some((m, v)) = driven else { continue };
                    let Some(sp) = stage_kin::speeds(teeth, pl.fixed.member(), m.member(), v) else { continue };
                    let why = format!("stage `{}`'s Willis equation", st.name);
                    for (member, speed) in
                        [(Central::Carrier, sp.carrier), (Central::Ring, sp.ring), (Central::Sun, sp.sun)]
                    {
                        if member == Central::Ring && pl.gear.remove_ring {
                            continue;
                        }
                        changed |= set(p, &mut known, MemberRef::Central { stage, member }, speed, &why)?;
                    }
                }
            }
        }
    }
    if let Some(m) = members.iter().find(|m| !known.contains_key(m)) {
        return Err(format!(
            "`{}` is not driven: no shaft or mesh connects it to the input `{}`",
            p.member_name(*m),
            p.member_name(p.input)
        ));
    }
    let planets = planet_speeds(p, &known);
    Ok(TrainSpeeds { members: members.into_iter().map(|m| (m, known[&m])).collect(), planets })
}

/// The speeds found so far.
type Known = std::collections::HashMap<MemberRef, f64>;

/// Records `m` turning at `v` (per unit input speed), true when new; an error when `m` already turns at
/// another speed (a train that cannot turn).
fn set(p: &TrainParams, known: &mut Known, m: MemberRef, v: f64, why: &str) -> Result<bool, String> {
    match known.get(&m) {
        Some(&old) if (old - v).abs() > CONSISTENT * old.abs().max(v.abs()).max(1e-300) => Err(format!(
            "the train cannot turn: `{}` would turn at {} and at {} times the input speed ({why})",
            p.member_name(m),
            crate::num::short(old),
            crate::num::short(v)
        )),
        Some(_) => Ok(false),
        None => {
            known.insert(m, v);
            Ok(true)
        }
    }
}

/// Propagates speeds along parallel stage `stage`'s chain of meshes, Ω_{j+1} = −(Z_j/Z_{j+1})·Ω_j; true
/// when a speed was new.
fn chain(p: &TrainParams, known: &mut Known, stage: usize, pp: &super::Parallel) -> Result<bool, String> {
    let mut changed = false;
    for j in 0..pp.mesh_count() {
        let why = match pp.mesh_count() {
            1 => format!("stage `{}`'s mesh", p.stages[stage].name),
            _ => format!("stage `{}`'s {} mesh", p.stages[stage].name, pp.mesh_name(j)),
        };
        let (a, b) = (MemberRef::Gear { stage, gear: j }, MemberRef::Gear { stage, gear: j + 1 });
        let ratio = -f64::from(pp.gears[j].teeth) / f64::from(pp.gears[j + 1].teeth);
        if let Some(&v) = known.get(&a) {
            changed |= set(p, known, b, v * ratio, &why)?;
        } else if let Some(&v) = known.get(&b) {
            changed |= set(p, known, a, v / ratio, &why)?;
        }
    }
    Ok(changed)
}

/// The total ratio: input speed over the speed of `output` (infinite when `output` is held).
pub fn total_ratio(s: &TrainSpeeds, output: MemberRef) -> f64 {
    let r = s.ratio(output);
    if r == 0.0 {
        f64::INFINITY
    } else {
        1.0 / r
    }
}

/// Every mesh of the train and its frequency per input rpm.
pub fn meshes(p: &TrainParams, s: &TrainSpeeds) -> Vec<TrainMesh> {
    let mut v = Vec::new();
    for (stage, st) in p.stages.iter().enumerate() {
        match &st.kind {
            StageKind::Planetary(pl) => {
                let teeth = pl.gear.teeth.expect("teeth");
                let c = s.ratio(MemberRef::Central { stage, member: Central::Carrier });
                let sun = s.ratio(MemberRef::Central { stage, member: Central::Sun });
                // One mesh frequency for both meshes of a stage of simple planets: Z_s·|Ω_s − Ω_c| =
                // Z_p·|Ω_p − Ω_c| = Z_r·|Ω_r − Ω_c|.
                let hz = stage_kin::mesh_frequency_hz(teeth.sun, sun - c);
                if teeth.stepped() {
                    // A stepped planet's two meshes turn at Z_p1·|Ω_p − Ω_c| and Z_p2·|Ω_p − Ω_c|: their
                    // frequencies are in the ratio Z_p1 : Z_p2.
                    let ring = hz * f64::from(teeth.planet_ring_side()) / f64::from(teeth.planet);
                    v.push(TrainMesh { stage, name: "sun–planet mesh".into(), hz_per_rpm: hz });
                    v.push(TrainMesh { stage, name: "ring–planet mesh".into(), hz_per_rpm: ring });
                } else {
                    v.push(TrainMesh { stage, name: "planet meshes".into(), hz_per_rpm: hz });
                }
            }
            StageKind::Parallel(pp) => {
                let g0 = s.ratio(MemberRef::Gear { stage, gear: 0 });
                let hz = stage_kin::mesh_frequency_hz(pp.gears[0].teeth, g0);
                // Z_j·|Ω_j| is the same for every mesh of a chain: one frequency.
                let names: Vec<&str> = pp.gears.iter().map(|g| g.name.as_str()).collect();
                let name = if pp.mesh_count() == 1 {
                    format!("{} mesh", names.join("–"))
                } else {
                    format!("{} meshes", names.join("–"))
                };
                v.push(TrainMesh { stage, name, hz_per_rpm: hz });
            }
        }
    }
    v
}

/// Each planetary stage's planet speed, absolute, from its members' (0 for parallel stages).
fn planet_speeds(p: &TrainParams, known: &Known) -> Vec<f64> {
    p.stages
        .iter()
        .enumerate()
        .map(|(stage, st)| match &st.kind {
            StageKind::Planetary(pl) => {
                let teeth = pl.gear.teeth.expect("teeth");
                let at = |member| known[&MemberRef::Central { stage, member }];
                let (c, r) = (at(Central::Carrier), if pl.gear.remove_ring { 0.0 } else { at(Central::Ring) });
                let s = at(Central::Sun);
                // Z_p1(Ω_p − Ω_c) = −Z_s(Ω_s − Ω_c) and Z_p2(Ω_p − Ω_c) = Z_r(Ω_r − Ω_c) (Z_p2 = Z_p1 for a
                // simple planet).
                if pl.gear.remove_ring {
                    c - f64::from(teeth.sun) * (s - c) / f64::from(teeth.planet)
                } else {
                    c + f64::from(teeth.ring) * (r - c) / f64::from(teeth.planet_ring_side())
                }
            }
            StageKind::Parallel(_) => 0.0,
        })
        .collect()
}

/// Each planetary stage's fixed member, at rest; an error when it is the input.
fn fixed_members(p: &TrainParams) -> Result<Vec<(MemberRef, &'static str)>, String> {
    let mut v = Vec::new();
    for (stage, s) in p.stages.iter().enumerate() {
        if let StageKind::Planetary(pl) = &s.kind {
            let fixed = MemberRef::Central { stage, member: pl.fixed };
            if fixed == p.input {
                return Err(format!("the input `{}` is the stage's fixed member", p.member_name(fixed)));
            }
            v.push((fixed, "its stage's fixed member"));
        }
    }
    Ok(v)
}
