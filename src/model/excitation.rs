//! Transmission-error excitation: the generalized force of a mesh whose deflection is offset by e(t)
//! (thesis eqs. 5.2–5.6 and 7.11).
//!
//! The consistent force follows from the mesh potential ½k(δ + e)²: F = −k·e·b with b the mesh's deflection
//! vector (the same b that builds K). The thesis prints a different vector (eq. 5.3–5.5 and 7.11:
//! [sin ψ, cos ψ, 1] on the central member, −[sin α, cos α, 1] on the planet), which is not consistent with
//! its own deflections; it is offered as an explicit option to reproduce chapter 7.

use super::{BodyId, Dir, GearModel, GearParams};
use crate::numerics::C64;

/// Which mesh.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum MeshKind {
    /// Sun–planet.
    SunPlanet,
    /// Ring–planet.
    RingPlanet,
}

/// Which force vector.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ForceConvention {
    /// F = −k·e·b, consistent with the mesh deflection (default).
    Consistent,
    /// The vector printed in the thesis (eqs. 5.3–5.5, 7.11).
    Printed,
}

/// Planet phasing of the transmission error.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Phasing {
    /// Every planet's error in phase (the thesis's assumption).
    InPhase,
    /// Each planet's error shifted by its mesh phase, from the tooth counts, the planet angles and the
    /// direction in which each mesh turns (see [`MeshSense`]); needs teeth.
    Mesh,
}

/// The direction in which each mesh's engagement advances: the sign of Ω_c − Ω_r for the ring meshes and
/// of Ω_c − Ω_s for the sun meshes (speeds counter-clockwise positive, the sense of ψ_n).
///
/// Planet n sits at the absolute angle θ_c + ψ_n. Its ring–planet contact has passed
/// Z_r·(θ_c + ψ_n − θ_r)/2π ring teeth: planet 1's count plus Z_r·ψ_n/2π. While that count grows
/// (Ω_c > Ω_r: a counter-clockwise carrier in a fixed ring) planet n's mesh function runs ahead of planet
/// 1's by Z_r·ψ_n/2π of a mesh cycle (a lead); while it falls it runs behind (a lag). The sun–planet
/// count is Z_s·(θ_c + ψ_n − θ_s)/2π: with the sun turning faster than the carrier (Ω_c < Ω_s, every
/// forward-driven planetary or star train) planet n's sun mesh lags planet 1's by Z_s·ψ_n/2π.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeshSense {
    /// sign(Ω_c − Ω_r): +1, −1 (0 when the ring mesh does not turn).
    pub ring: f64,
    /// sign(Ω_c − Ω_s).
    pub sun: f64,
}

impl MeshSense {
    /// From the absolute speeds of carrier, sun and ring (any unit, counter-clockwise positive).
    pub fn from_speeds(carrier: f64, sun: f64, ring: f64) -> MeshSense {
        let sign = |x: f64| {
            if x > 0.0 {
                1.0
            } else if x < 0.0 {
                -1.0
            } else {
                0.0
            }
        };
        MeshSense { ring: sign(carrier - ring), sun: sign(carrier - sun) }
    }
}

/// The deflection vector b of a mesh of planet `n` (1-based), as (index, coefficient) pairs: the same
/// vector that builds the mesh stiffness.
pub fn mesh_vector(model: &GearModel, p: &GearParams, mesh: MeshKind, n: usize) -> Vec<(usize, f64)> {
    let alpha = match mesh {
        MeshKind::SunPlanet => p.alpha_sun_deg,
        MeshKind::RingPlanet => p.alpha_ring_deg,
    }
    .to_radians();
    super::mesh_deflection(&|b, d| model.index(b, d), mesh, model.psi[n - 1], alpha, n, p.step())
}

/// The thesis's printed force vector per unit k·e (eqs. 5.3–5.5, 7.11).
fn printed_vector(model: &GearModel, p: &GearParams, mesh: MeshKind, n: usize) -> Vec<(usize, f64)> {
    let psi = model.psi[n - 1];
    let pl = BodyId::Planet(n);
    let (central, a, psi_m) = match mesh {
        MeshKind::SunPlanet => (BodyId::Sun, p.alpha_sun_deg.to_radians(), psi - p.alpha_sun_deg.to_radians()),
        MeshKind::RingPlanet => (BodyId::Ring, p.alpha_ring_deg.to_radians(), psi + p.alpha_ring_deg.to_radians()),
    };
    let mut v = Vec::new();
    for (b, d, c) in [
        (central, Dir::X, psi_m.sin()),
        (central, Dir::Y, psi_m.cos()),
        (central, Dir::U, 1.0),
        (pl, Dir::X, -a.sin()),
        (pl, Dir::Y, -a.cos()),
        (pl, Dir::U, -1.0),
    ] {
        if let Some(i) = model.index(b, d) {
            v.push((i, c));
        }
    }
    v
}

/// The lead of planet n's mesh over planet 1's, as a fraction of a mesh cycle in [0, 1): ±Z·ψ_n/2π with
/// the sign of the mesh's [`MeshSense`] (a lag of γ is a lead of 1 − γ).
pub fn mesh_phase(p: &GearParams, mesh: MeshKind, n: usize, sense: MeshSense) -> f64 {
    let Some(t) = p.teeth else { return 0.0 };
    let psi = p.planet_angles_deg()[n - 1] / 360.0;
    let lead = match mesh {
        MeshKind::RingPlanet => sense.ring * t.ring as f64 * psi,
        MeshKind::SunPlanet => sense.sun * t.sun as f64 * psi,
    };
    // + 0.0 turns −0 into 0 for reports.
    lead.rem_euclid(1.0) + 0.0
}

/// Complex force amplitude of harmonic `harmonic` for errors of amplitude `amplitude` (m) on the given
/// meshes and planets: the force is Im(F·e^{i·h·ω_m·t}); planet 1's error is e·sin(h·ω_m·t), and with
/// `phases` (mesh phasing) planet n's leads it by its [`mesh_phase`] γ_n: a factor e^{+i·2π·h·γ_n}.
/// `unit_force` leaves out k·e (the thesis's "per unit mesh force" reading of chapter 7).
#[allow(clippy::too_many_arguments)]
pub fn te_force(
    model: &GearModel,
    p: &GearParams,
    meshes: &[MeshKind],
    planets: &[usize],
    amplitude: f64,
    harmonic: u32,
    phases: Option<MeshSense>,
    convention: ForceConvention,
    unit_force: bool,
) -> Vec<C64> {
    let mut f = vec![C64::new(0.0, 0.0); model.n()];
    for &mesh in meshes {
        let k = match mesh {
            MeshKind::SunPlanet => p.sun_planet.k,
            MeshKind::RingPlanet => p.ring_planet.k,
        };
        let scale = if unit_force { 1.0 } else { k * amplitude };
        for &n in planets {
            let phase = phases.map_or(0.0, |sense| mesh_phase(p, mesh, n, sense));
            let rot = C64::from_polar(1.0, std::f64::consts::TAU * harmonic as f64 * phase);
            let (b, sign) = match convention {
                ForceConvention::Consistent => (mesh_vector(model, p, mesh, n), -1.0),
                ForceConvention::Printed => (printed_vector(model, p, mesh, n), 1.0),
            };
            for (i, c) in b {
                f[i] += rot * (sign * scale * c);
            }
        }
    }
    f
}
