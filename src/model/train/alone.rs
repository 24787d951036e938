//! One planetary stage of a train on its own, as a gear: what the single-stage analyses (parametric
//! stability, mesh forces, FRF, forced response, …) run on with `stage: <id>`.
//!
//! The rest of the train is held: each shaft from one of the stage's central members to another stage or to
//! a lumped inertia becomes a torsional support of that member, its far end at rest: k_t/r² on the member's
//! u = r·θ (r its base radius, a carrier's its centre distance), damping c_t/r², and its loss factor kept as
//! the hysteretic stiffness k_t·η_t. This is the stage as it sits in the train where the rest of the train
//! barely moves at the frequencies studied (behind a rotor of 5.7e7 kg·m², or above the far side's own
//! modes). It is also the only place Floquet theory applies: a stage's mesh stiffness is periodic in its
//! own mesh period, while a train's several meshes turn at frequencies whose ratios are in general not
//! rational (the NREL gearbox's 11.3, 74.3 and 354 Hz at rated speed), so the whole train's equations are
//! quasi-periodic and have no monodromy matrix.

use super::{radius, Central, MemberRef, TrainParams};
use crate::model::{Axis, Damping, GearParams};

/// Stage `s` (a planetary stage) alone, the rest of the train held; `None` for a parallel stage.
pub fn stage_alone(p: &TrainParams, s: usize) -> Option<GearParams> {
    let mut g = p.planetary(s)?.gear.clone();
    for sh in &p.shafts {
        let inside = |m: MemberRef| matches!(m, MemberRef::Central { stage, .. } if stage == s);
        let end = match (inside(sh.ends[0]), inside(sh.ends[1])) {
            (true, false) => sh.ends[0],
            (false, true) => sh.ends[1],
            // A shaft between two members of the stage (or none of it) is no support.
            _ => continue,
        };
        let MemberRef::Central { member, .. } = end else { continue };
        let r = radius(p, end);
        let body = match member {
            Central::Carrier => &mut g.carrier,
            Central::Ring => &mut g.ring,
            Central::Sun => &mut g.sun,
        };
        // The model turns a support's damping ratio into a coefficient with the body's mass on every axis.
        let mass = body.mass;
        body.u = held(&body.u, mass, sh.k / (r * r), sh.c / (r * r), sh.loss_factor);
    }
    Some(g)
}

/// A support `a` with a held shaft of stiffness `k`, damping `c` and loss factor `eta` (all on u) added;
/// `mass` turns a damping ratio into a coefficient as the model does.
fn held(a: &Axis, mass: f64, k: f64, c: f64, eta: f64) -> Axis {
    let total = a.k + k;
    let c_total = a.c(mass) + c;
    let hysteretic = a.k * a.loss_factor + k * eta;
    Axis {
        k: total,
        damping: if c_total > 0.0 { Damping::Coefficient(c_total) } else { Damping::None },
        loss_factor: if total > 0.0 { hysteretic / total } else { 0.0 },
    }
}
