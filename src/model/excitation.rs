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
    /// Each planet delayed by its mesh phase: Z_ring·ψ_n/2π (ring) or −Z_sun·ψ_n/2π (sun), needs teeth.
    Mesh,
}

/// The deflection vector b of a mesh of planet `n` (1-based), as (index, coefficient) pairs: the same
/// vector that builds the mesh stiffness.
pub fn mesh_vector(model: &GearModel, p: &GearParams, mesh: MeshKind, n: usize) -> Vec<(usize, f64)> {
    let alpha = match mesh {
        MeshKind::SunPlanet => p.alpha_sun_deg,
        MeshKind::RingPlanet => p.alpha_ring_deg,
    }
    .to_radians();
    super::mesh_deflection(&|b, d| model.index(b, d), mesh, model.psi[n - 1], alpha, n)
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

/// Mesh phase of planet n as a fraction of a mesh cycle.
pub fn mesh_phase(p: &GearParams, mesh: MeshKind, n: usize) -> f64 {
    let Some(t) = p.teeth else { return 0.0 };
    let psi = p.planet_angles_deg()[n - 1] / 360.0;
    match mesh {
        MeshKind::RingPlanet => (t.ring as f64 * psi).rem_euclid(1.0),
        MeshKind::SunPlanet => (-(t.sun as f64) * psi).rem_euclid(1.0),
    }
}

/// Complex force amplitude of harmonic `harmonic` for errors of amplitude `amplitude` (m) on the given
/// meshes and planets: the force is Im(F·e^{i·h·ω_m·t}). `unit_force` leaves out k·e (the thesis's "per
/// unit mesh force" reading of chapter 7).
#[allow(clippy::too_many_arguments)]
pub fn te_force(
    model: &GearModel,
    p: &GearParams,
    meshes: &[MeshKind],
    planets: &[usize],
    amplitude: f64,
    harmonic: u32,
    phasing: Phasing,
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
            let phase = match phasing {
                Phasing::InPhase => 0.0,
                Phasing::Mesh => mesh_phase(p, mesh, n),
            };
            let rot = C64::from_polar(1.0, -std::f64::consts::TAU * harmonic as f64 * phase);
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
