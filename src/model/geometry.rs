//! The gear's drawn geometry: the radii at which a test engineer's software places the bodies of the
//! lumped model (UFF geometry, [`crate::recording::uff::geometry`]). The model itself has no radii: its
//! rotations are u = r_b·θ, displacements along each body's base circle (the carrier's: its pin circle).

use super::GearParams;

/// The base radii of the sun, planets and ring and the carrier's pin-circle radius, metres.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct Radii {
    /// Sun base radius.
    pub sun: f64,
    /// Planet base radius (of a stepped planet, its sun-side step).
    pub planet: f64,
    /// Ring base radius.
    pub ring: f64,
    /// Carrier: the radius of the circle through the planet pins (the standard centre distance).
    pub carrier: f64,
    /// How they were found: `module` (teeth and module: the gear's own base radii), `teeth` (teeth
    /// without a module: the teeth's proportions, ring pitch radius 0.1 m) or `schematic` (no teeth:
    /// a drawing's proportions, ring base radius 0.1 m).
    pub source: RadiiSource,
}

/// Where the radii come from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum RadiiSource {
    /// The teeth and the module.
    Module,
    /// The teeth's proportions (no module).
    Teeth,
    /// Schematic proportions (no teeth).
    Schematic,
}

/// The ring pitch radius of a gear given without a module, metres.
const RING_RADIUS_M: f64 = 0.1;

/// The radii of a gear: its base radii from teeth and module (pitch radius m·Z/2 times the cosine of the
/// mesh's pressure angle; the carrier's pin circle at the sun–planet centre distance (Z_s + Z_p)·m/2),
/// the teeth's proportions at a ring pitch radius of 0.1 m without a module, or a drawing's proportions
/// (those of the report's mode-shape figures) without teeth.
pub fn radii(p: &GearParams) -> Radii {
    let (cs, cr) = (p.alpha_sun_deg.to_radians().cos(), p.alpha_ring_deg.to_radians().cos());
    match p.teeth {
        Some(t) => {
            let (module, source) = match p.module_mm {
                Some(m) => (m * 1e-3, RadiiSource::Module),
                None => (2.0 * RING_RADIUS_M / f64::from(t.ring.max(1)), RadiiSource::Teeth),
            };
            let pitch = |z: u32| 0.5 * module * f64::from(z);
            Radii {
                sun: pitch(t.sun) * cs,
                planet: pitch(t.planet) * cs,
                ring: pitch(t.ring) * cr,
                carrier: pitch(t.sun) + pitch(t.planet),
                source,
            }
        }
        None => Radii { sun: 0.03, planet: 0.028, ring: RING_RADIUS_M, carrier: 0.062, source: RadiiSource::Schematic },
    }
}
