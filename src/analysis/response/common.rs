//! What the response chapter's kinds share: the steady mesh forces of a response to transmission error.

use crate::model::excitation::{mesh_phase, MeshKind, MeshSense};
use crate::model;
use crate::numerics::C64;
use schemars::JsonSchema;
use serde::Serialize;

/// f(t) = F·sin(h·ω_m·t + φ), the elastic force of one mesh: k times its deflection b·x plus its error.
#[derive(Debug, Serialize, JsonSchema)]
pub struct SteadyMeshForce {
    /// Which mesh.
    pub mesh: MeshKind,
    /// Its planet (1-based).
    pub planet: usize,
    /// The mesh harmonic h.
    pub harmonic: u32,
    /// Amplitude F, N.
    pub amplitude_n: f64,
    /// Phase φ, rad.
    pub phase_rad: f64,
}

/// The elastic force k·(b·x̂ + ê) of every mesh of the gear at each harmonic of the steady state, with ê
/// the mesh's own error (zero on meshes and planets without one): the force vector −k·e·b of
/// [`te_force`] is the mesh force of a deflection b·x + e.
#[allow(clippy::too_many_arguments)]
pub(crate) fn steady_mesh_forces(
    m: &model::GearModel,
    g: &model::GearParams,
    steady: &[(u32, f64, Vec<C64>)],
    harmonics: &[(u32, f64)],
    amplitude: f64,
    meshes: &[MeshKind],
    planets: &[usize],
    phases: Option<MeshSense>,
) -> Vec<SteadyMeshForce> {
    let mut out = Vec::new();
    for ((h, _, xs), &(_, rel)) in steady.iter().zip(harmonics) {
        for kind in [MeshKind::SunPlanet, MeshKind::RingPlanet] {
            let k = match kind {
                MeshKind::SunPlanet => g.sun_planet.k,
                MeshKind::RingPlanet => g.ring_planet.k,
            };
            for n in 1..=g.planet_count() {
                let b = crate::model::excitation::mesh_vector(m, g, kind, n);
                if b.is_empty() || k == 0.0 {
                    continue;
                }
                let e = if meshes.contains(&kind) && planets.contains(&n) {
                    let phase = phases.map_or(0.0, |sense| mesh_phase(g, kind, n, sense));
                    C64::from_polar(amplitude * rel, std::f64::consts::TAU * *h as f64 * phase)
                } else {
                    C64::new(0.0, 0.0)
                };
                let f = (b.iter().map(|&(i, c)| xs[i] * c).sum::<C64>() + e) * k;
                out.push(SteadyMeshForce { mesh: kind, planet: n, harmonic: *h, amplitude_n: f.norm(), phase_rad: if f.norm() > 0.0 { f.arg() } else { 0.0 } });
            }
        }
    }
    out
}
