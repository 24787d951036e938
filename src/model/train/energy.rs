//! Where a mode's energy sits in a train: the kinetic energy share of every body and stage, the strain
//! energy share of every element (each stage's sun–planet meshes, ring–planet meshes, planet pins and
//! central supports; a parallel stage's mesh and bearings; each shaft; the lumped inertias' supports), and
//! the mode's type: a translational or planet mode confined to one planetary stage (Lin & Parker's
//! structure holds there, since shafts couple only rotations), or a rotational mode of the whole train.

use super::{shaft_vector, StageKind, TrainModel, TrainParams};
use crate::model::modes::{self, ModeType};
use crate::model::{BodyId, Dir, GearParams};
use crate::numerics::{Mat, C64};

/// One elastic element: the coordinates it acts on and its stiffness there.
#[derive(Debug, Clone)]
pub struct Element {
    /// `low_speed: sun–planet meshes`, `shaft rotor–low_speed.carrier`.
    pub name: String,
    /// The coordinates.
    pub dofs: Vec<usize>,
    /// Its stiffness on those coordinates.
    pub k: Mat<f64>,
}

/// A stage's stiffness with only one group of its springs kept.
fn stage_part(g: &GearParams, keep: &str) -> Mat<f64> {
    let mut p = g.clone();
    let zero_body = |b: &mut crate::model::Body, trans: bool, rot: bool| {
        if !trans {
            b.x.k = 0.0;
            b.y.k = 0.0;
        }
        if !rot {
            b.u.k = 0.0;
        }
    };
    let supports = keep == "supports";
    for b in [&mut p.carrier, &mut p.ring, &mut p.sun] {
        zero_body(b, supports, supports);
    }
    let pins = keep == "pins";
    zero_body(&mut p.planet, pins, supports);
    if keep != "sun_planet" {
        p.sun_planet.k = 0.0;
    }
    if keep != "ring_planet" {
        p.ring_planet.k = 0.0;
    }
    crate::model::build(&p).k
}

/// Every elastic element of the train; their stiffnesses sum to the train's K.
pub fn elements(t: &TrainModel, p: &TrainParams) -> Vec<Element> {
    let mut out = Vec::new();
    for (si, st) in p.stages.iter().enumerate() {
        let off = t.stage_blocks[si].0;
        match &st.kind {
            StageKind::Planetary(pl) => {
                let n = crate::model::build(&pl.gear).n();
                let dofs: Vec<usize> = (off..off + n).collect();
                let mut groups = vec![("sun_planet", "sun–planet meshes")];
                if !pl.gear.remove_ring {
                    groups.push(("ring_planet", "ring–planet meshes"));
                }
                groups.extend([("pins", "planet pins"), ("supports", "central supports")]);
                for (keep, what) in groups {
                    out.push(Element {
                        name: format!("{}: {what}", st.name),
                        dofs: dofs.clone(),
                        k: stage_part(&pl.gear, keep),
                    });
                }
            }
            StageKind::Parallel(pp) => {
                let n = 3 * pp.gears.len();
                let dofs: Vec<usize> = (off..off + n).collect();
                for j in 0..pp.mesh_count() {
                    let mut mesh = Mat::zeros(n, n);
                    super::add(&mut mesh, pp.mesh.k, &pp.mesh_vector(0, j));
                    let name = match pp.mesh_count() {
                        1 => format!("{}: mesh", st.name),
                        _ => format!("{}: {} mesh", st.name, pp.mesh_name(j)),
                    };
                    out.push(Element { name, dofs: dofs.clone(), k: mesh });
                }
                let mut bearings = Mat::zeros(n, n);
                for (g, gear) in pp.gears.iter().enumerate() {
                    for (k, a) in [&gear.body.x, &gear.body.y, &gear.body.u].into_iter().enumerate() {
                        bearings[(3 * g + k, 3 * g + k)] = a.k;
                    }
                }
                out.push(Element { name: format!("{}: bearings", st.name), dofs, k: bearings });
            }
        }
    }
    for s in &p.shafts {
        let b = shaft_vector(t, p, s);
        let dofs: Vec<usize> = b.iter().map(|x| x.0).collect();
        let mut k = Mat::zeros(2, 2);
        let local: Vec<(usize, f64)> = b.iter().enumerate().map(|(i, x)| (i, x.1)).collect();
        super::add(&mut k, s.k, &local);
        out.push(Element { name: format!("shaft {}", s.name), dofs, k });
    }
    let first_lumped = t.n() - p.inertias.len();
    for (i, l) in p.inertias.iter().enumerate() {
        if l.torsion.k > 0.0 {
            let mut k = Mat::zeros(1, 1);
            k[(0, 0)] = l.torsion.k;
            out.push(Element { name: format!("{}: support", l.name), dofs: vec![first_lumped + i], k });
        }
    }
    out
}

/// ½·Re(φᴴKφ) of one element.
fn strain(e: &Element, shape: &[C64]) -> f64 {
    let mut s = 0.0;
    for (a, &i) in e.dofs.iter().enumerate() {
        for (b, &j) in e.dofs.iter().enumerate() {
            s += e.k[(a, b)] * (shape[i].conj() * shape[j]).re;
        }
    }
    0.5 * s
}

/// The energy shares of one mode.
#[derive(Debug, Clone, PartialEq)]
pub struct Shares {
    /// Kinetic energy share of each group (`TrainModel::groups`), summing to 1.
    pub kinetic: Vec<f64>,
    /// Strain energy share of each element, summing to 1 (all 0 for a rigid-body mode).
    pub strain: Vec<f64>,
}

impl TrainModel {
    /// The kinetic-energy groups: each stage by name, then each lumped inertia.
    pub fn groups(&self, p: &TrainParams) -> Vec<String> {
        p.stages.iter().map(|s| s.name.clone()).chain(p.inertias.iter().map(|l| l.name.clone())).collect()
    }

    /// The group (stage, then lumped inertia) of each coordinate.
    fn group_of(&self, p: &TrainParams, i: usize) -> usize {
        match self.model.dofs[i].body {
            BodyId::Member(b) => match self.bodies[b as usize].stage {
                Some(s) => s,
                None => p.stages.len() + (i - (self.n() - p.inertias.len())),
            },
            _ => 0,
        }
    }
}

/// The kinetic and strain energy shares of a mode shape.
pub fn shares(t: &TrainModel, p: &TrainParams, elements: &[Element], shape: &[C64]) -> Shares {
    let groups = p.stages.len() + p.inertias.len();
    let mut kinetic = vec![0.0; groups];
    for (i, z) in shape.iter().enumerate() {
        kinetic[t.group_of(p, i)] += t.model.m[(i, i)] * z.norm_sqr();
    }
    let total: f64 = kinetic.iter().sum();
    if total > 0.0 {
        kinetic.iter_mut().for_each(|x| *x /= total);
    }
    let mut strain: Vec<f64> = elements.iter().map(|e| strain(e, shape).max(0.0)).collect();
    let total: f64 = strain.iter().sum();
    // A rigid-body mode stores no strain energy: its shares are all zero, not rounding noise.
    let k_top = (0..t.n()).fold(0.0f64, |a, i| a.max(t.model.k[(i, i)].abs()));
    let norm: f64 = shape.iter().map(|z| z.norm_sqr()).sum();
    if total > 1e-12 * k_top * norm {
        strain.iter_mut().for_each(|x| *x /= total);
    } else {
        strain.iter_mut().for_each(|x| *x = 0.0);
    }
    Shares { kinetic, strain }
}

use crate::model::modes::REST;

/// The type of a train mode and, for a mode confined to one planetary stage, that stage: a stage's
/// translational and planet modes keep Lin & Parker's structure inside it; a mode in which no central
/// member and no parallel stage's gear translates is rotational (the whole train twists); anything else is
/// mixed (a parallel stage's mesh along its line of action couples its gears' rotations with their
/// translations, so a mode that moves a parallel stage is in general mixed).
pub fn classify(t: &TrainModel, shares: &Shares, shape: &[C64]) -> (ModeType, Option<usize>) {
    if let Some(s) = shares.kinetic.iter().position(|&e| e >= 1.0 - REST) {
        if let Some((off, Some(gm))) = t.stage_blocks.get(s) {
            let sub: Vec<C64> = shape[*off..*off + gm.n()].to_vec();
            let kind = modes::classify(gm, &sub);
            if matches!(kind, ModeType::Translational | ModeType::Planet) {
                return (kind, Some(s));
            }
        }
    }
    let (mut trans, mut total) = (0.0, 0.0);
    for (i, d) in t.model.dofs.iter().enumerate() {
        let e = t.model.m[(i, i)] * shape[i].norm_sqr();
        total += e;
        if let BodyId::Member(b) = d.body {
            let body = &t.bodies[b as usize];
            // A planetary stage's central member or a parallel stage's gear (a planet's translations are
            // the planet modes' and are typed inside its stage).
            let central = body.stage.is_some() && !body.planet;
            if central && d.dir != Dir::U {
                trans += e;
            }
        }
    }
    if total > 0.0 && trans / total < REST {
        (ModeType::Rotational, None)
    } else {
        (ModeType::Mixed, None)
    }
}

/// The type (and stage of a confined mode) of each of `freqs` (Hz), from the mode of `solved` nearest in
/// frequency (a branch of a sweep at the speed `solved` was solved at).
pub fn types_by_frequency(
    t: &TrainModel,
    p: &TrainParams,
    solved: &[modes::Mode],
    freqs: &[f64],
) -> Vec<(ModeType, Option<usize>)> {
    let elements = elements(t, p);
    freqs
        .iter()
        .map(|&f0| {
            let m = solved.iter().min_by(|x, y| (x.frequency_hz - f0).abs().total_cmp(&(y.frequency_hz - f0).abs()));
            m.map_or((ModeType::Mixed, None), |m| classify(t, &shares(t, p, &elements, &m.shape), &m.shape))
        })
        .collect()
}
