//! Validated physical parameters of a planetary gear: what the spec stage produces and the model consumes.

use super::BodyId;

/// Viscous damping of one support axis: a coefficient, or a damping ratio converted by eq. 4.20,
/// c = 2ζ√(k·m) with m the body's mass (the thesis applies it with the mass to torsion too: 661 N·s/m).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Damping {
    /// No viscous damping.
    None,
    /// A coefficient in N·s/m.
    Coefficient(f64),
    /// A damping ratio ζ.
    Ratio(f64),
}

/// One support axis of a body: stiffness, viscous damping and hysteretic loss factor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// Stiffness, N/m.
    pub k: f64,
    /// Viscous damping.
    pub damping: Damping,
    /// Hysteretic loss factor η (stiffness k·(1 + iη)).
    pub loss_factor: f64,
}

impl Axis {
    /// A bare spring.
    pub fn spring(k: f64) -> Axis {
        Axis { k, damping: Damping::None, loss_factor: 0.0 }
    }
    /// The viscous coefficient (N·s/m) for a body of `mass`.
    pub fn c(&self, mass: f64) -> f64 {
        match self.damping {
            Damping::None => 0.0,
            Damping::Coefficient(c) => c,
            Damping::Ratio(z) => 2.0 * z * (self.k * mass).sqrt(),
        }
    }
}

/// One body: mass, I/r², and its supports. For planets x/y are the radial/tangential pin and u a torsional
/// support (normally none); for central members x/y the bearing and u the torsional support.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Mass, kg.
    pub mass: f64,
    /// I/r², kg.
    pub inertia_r2: f64,
    /// x (planets: radial) support.
    pub x: Axis,
    /// y (planets: tangential) support.
    pub y: Axis,
    /// Torsional support acting on u.
    pub u: Axis,
}

/// A mesh (all planets share it): stiffness, viscous damping along the line of action, loss factor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mesh {
    /// Mesh stiffness, N/m.
    pub k: f64,
    /// Viscous mesh damping: a coefficient in N·s/m, or a damping ratio on the mesh's equivalent mass.
    pub damping: Damping,
    /// Hysteretic loss factor.
    pub loss_factor: f64,
}

impl Mesh {
    /// An undamped mesh of stiffness `k`.
    pub fn spring(k: f64) -> Mesh {
        Mesh { k, damping: Damping::None, loss_factor: 0.0 }
    }
    /// The viscous coefficient along the line of action (N·s/m) of a mesh between members whose inertias
    /// are `j_a` and `j_b` (I/r², kg). A damping ratio ζ gives c = 2ζ√(k·m_e) with the mesh's equivalent
    /// mass m_e = I_a·I_b/(I_a·r_b² + I_b·r_a²) = J_a·J_b/(J_a + J_b), as in Kahraman & Singh (1990) and
    /// Parker, Agashe & Vijayakar (2000); zero when either inertia is zero.
    pub fn c(&self, j_a: f64, j_b: f64) -> f64 {
        match self.damping {
            Damping::None => 0.0,
            Damping::Coefficient(c) => c,
            Damping::Ratio(z) => 2.0 * z * (self.k * Mesh::equivalent_mass(j_a, j_b)).sqrt(),
        }
    }
    /// The mesh's equivalent mass J_a·J_b/(J_a + J_b), kg (zero when either inertia is zero).
    pub fn equivalent_mass(j_a: f64, j_b: f64) -> f64 {
        if j_a > 0.0 && j_b > 0.0 {
            j_a * j_b / (j_a + j_b)
        } else {
            0.0
        }
    }
}

/// How the planets are placed.
#[derive(Debug, Clone, PartialEq)]
pub enum Planets {
    /// N planets equally spaced, ψ_1 = 0.
    Equal(usize),
    /// Explicit angles in degrees, counter-clockwise from x.
    Angles(Vec<f64>),
}

/// Where the planet-pin dampers act (matters in the rotating frame).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlanetDamping {
    /// The thesis's model: each planet damped in its own coordinates against the ground, with the damping
    /// cross term Ω·K_d on the planets too (reproduces the thesis, Table 7-1).
    Ground,
    /// Physically consistent: the dampers act on the pin deflection relative to the carrier; K_d only on
    /// the central members.
    Relative,
}

/// Numbers of teeth.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Teeth {
    /// Sun teeth Z_s.
    pub sun: u32,
    /// Planet teeth Z_p (of a stepped planet, the step that meshes with the sun).
    pub planet: u32,
    /// Ring teeth Z_r.
    pub ring: u32,
    /// A stepped (compound) planet's teeth on the step that meshes with the ring, Z_p2; `None` for a
    /// simple planet.
    pub planet_ring: Option<u32>,
}

impl Teeth {
    /// Simple planets' teeth.
    pub fn simple(sun: u32, planet: u32, ring: u32) -> Teeth {
        Teeth { sun, planet, ring, planet_ring: None }
    }
    /// The teeth of the planet's step that meshes with the ring (Z_p for a simple planet).
    pub fn planet_ring_side(&self) -> u32 {
        self.planet_ring.unwrap_or(self.planet)
    }
    /// Whether the planets are stepped.
    pub fn stepped(&self) -> bool {
        self.planet_ring.is_some()
    }
}

/// The validated gear.
#[derive(Debug, Clone, PartialEq)]
pub struct GearParams {
    /// Planet placement.
    pub planets: Planets,
    /// Sun–planet pressure angle α_s, degrees.
    pub alpha_sun_deg: f64,
    /// Ring–planet pressure angle α_r, degrees.
    pub alpha_ring_deg: f64,
    /// Carrier.
    pub carrier: Body,
    /// Ring.
    pub ring: Body,
    /// Sun.
    pub sun: Body,
    /// Every planet.
    pub planet: Body,
    /// Sun–planet mesh.
    pub sun_planet: Mesh,
    /// Ring–planet mesh.
    pub ring_planet: Mesh,
    /// Model variant without the ring (its three DOFs and the ring–planet meshes deleted; thesis 4.5).
    pub remove_ring: bool,
    /// Planet damping model.
    pub planet_damping: PlanetDamping,
    /// Add the geometric stiffness of the centrifugal preload of the planet pins (m_p·Ω² acting on the
    /// tangential pin deflection instead of the absolute planet motion), which removes the thesis model's
    /// spurious divergence of the rigid-body mode in the rotating frame.
    pub centrifugal_preload: bool,
    /// Numbers of teeth, when given (kinematics, mesh frequency).
    pub teeth: Option<Teeth>,
    /// Module in mm, when given (diameters, contact ratios).
    pub module_mm: Option<f64>,
    /// A stepped planet's base radius on its ring-side step over its sun-side one, ρ = r_bp2/r_bp1 (its u
    /// is r_bp1·θ, so the ring mesh sees ρ·u); `None` for simple planets. Only a train's planetary stage
    /// sets it ([`crate::plan`]), from its centre distance and operating pressure angles.
    pub planet_step: Option<f64>,
}

/// Every numeric path that [`GearParams::set`] accepts, for error messages.
pub const SETTABLE: &str = "gear.planets, gear.pressure_angle_deg, gear.pressure_angle_deg.{sun,ring}, \
gear.{carrier,ring,sun,planet}.{mass,inertia_r2}, gear.{carrier,ring,sun,planet}.bearing.{k,kx,ky,c,cx,cy,damping_ratio,loss_factor}, \
gear.{carrier,ring,sun,planet}.torsion.{k,c,damping_ratio,loss_factor}, gear.mesh.{sun_planet,ring_planet}.{k,c,damping_ratio,loss_factor}";

/// The unit of a settable parameter path (`gear.mesh.sun_planet.k` → `N/m`), from its last part.
pub fn unit_of(path: &str) -> &'static str {
    let last = path.rsplit('.').next().unwrap_or(path);
    match last {
        "planets" | "damping_ratio" | "loss_factor" => "–",
        "k" | "kx" | "ky" => "N/m",
        "c" | "cx" | "cy" => "N·s/m",
        "mass" | "inertia_r2" => "kg",
        "sun" | "ring" | "pressure_angle_deg" => "°",
        _ => "–",
    }
}

/// The name of a settable parameter path in words: `gear.mesh.sun_planet.k` reads "Sun–planet mesh
/// stiffness", `gear.planet.bearing.kx` "Planet bearing stiffness, x"; an unknown path is returned as it is.
pub fn param_name(path: &str) -> String {
    let parts: Vec<&str> = path.split('.').collect();
    let body = |b: &str| match b {
        "carrier" => Some("Carrier"),
        "ring" => Some("Ring"),
        "sun" => Some("Sun"),
        "planet" => Some("Planet"),
        _ => None,
    };
    let quantity = |f: &str| match f {
        "k" | "kx" | "ky" => Some("stiffness"),
        "c" | "cx" | "cy" => Some("damping"),
        "damping_ratio" => Some("damping ratio"),
        "loss_factor" => Some("loss factor"),
        _ => None,
    };
    let axis = |f: &str| match f.chars().last() {
        Some(c @ ('x' | 'y')) if f.len() == 2 => format!(", {c}"),
        _ => String::new(),
    };
    let named = match parts.as_slice() {
        ["gear", "planets"] => Some("Planets N".to_string()),
        ["gear", "pressure_angle_deg"] => Some("Pressure angle".to_string()),
        ["gear", "pressure_angle_deg", m] => body(m).map(|b| format!("{b} pressure angle")),
        ["gear", "mesh", m, f] => {
            let mesh = match *m {
                "sun_planet" => Some("Sun–planet"),
                "ring_planet" => Some("Ring–planet"),
                _ => None,
            };
            mesh.zip(quantity(f)).map(|(m, q)| format!("{m} mesh {q}"))
        }
        ["gear", b, "mass"] => body(b).map(|b| format!("{b} mass")),
        ["gear", b, "inertia_r2"] => body(b).map(|b| format!("{b} inertia I/r²")),
        ["gear", b, "bearing", f] => body(b).zip(quantity(f)).map(|(b, q)| format!("{b} bearing {q}{}", axis(f))),
        ["gear", b, "torsion", f] => body(b).zip(quantity(f)).map(|(b, q)| format!("{b} torsional {q}")),
        _ => None,
    };
    named.unwrap_or_else(|| path.to_string())
}

/// A parameter as an axis label: its name (the words for a spec path, or the label the user gave) with
/// its unit, e.g. `Planets N (–)`, `Sun–planet mesh stiffness (N/m)`, `mesh stiffness k_sp (N/m)`.
pub fn param_axis_label(name: &str, path: &str) -> String {
    let name = if name == path { param_name(path) } else { name.to_string() };
    format!("{name} ({})", unit_of(path))
}

impl GearParams {
    /// The viscous damping coefficient of one mesh along its line of action (N·s/m), a damping ratio
    /// resolved on the equivalent mass of that mesh's member and a planet ([`Mesh::c`]).
    pub fn mesh_c(&self, mesh: super::excitation::MeshKind) -> f64 {
        use super::excitation::MeshKind;
        match mesh {
            MeshKind::SunPlanet => self.sun_planet.c(self.sun.inertia_r2, self.planet.inertia_r2),
            // A stepped planet's ring-side roll is ρ·u: its equivalent mass along that line is I/(r_bp1·ρ)².
            MeshKind::RingPlanet => {
                self.ring_planet.c(self.ring.inertia_r2, self.planet.inertia_r2 / self.step().powi(2))
            }
        }
    }

    /// The planets' step ratio ρ = r_bp2/r_bp1 (1 for simple planets).
    pub fn step(&self) -> f64 {
        self.planet_step.unwrap_or(1.0)
    }

    /// True when a central member's bearing differs in x and y (stiffness or damping): the rotating-frame
    /// equations are then time-periodic.
    pub fn anisotropic_central(&self) -> bool {
        [&self.carrier, &self.ring, &self.sun].iter().any(|b| b.x.k != b.y.k || b.x.c(b.mass) != b.y.c(b.mass))
    }

    /// Planet angles in degrees.
    pub fn planet_angles_deg(&self) -> Vec<f64> {
        match &self.planets {
            Planets::Equal(n) => (0..*n).map(|i| 360.0 * i as f64 / *n as f64).collect(),
            Planets::Angles(a) => a.clone(),
        }
    }

    /// Number of planets.
    pub fn planet_count(&self) -> usize {
        match &self.planets {
            Planets::Equal(n) => *n,
            Planets::Angles(a) => a.len(),
        }
    }

    /// The parameters of a body (all planets share `planet`).
    pub fn body(&self, id: BodyId) -> &Body {
        match id {
            BodyId::Carrier => &self.carrier,
            BodyId::Ring => &self.ring,
            BodyId::Sun => &self.sun,
            // A train's body is never looked up in one stage's parameters; planets are all alike.
            BodyId::Planet(_) | BodyId::Member(_) => &self.planet,
        }
    }

    /// Sets the parameter at a spec path such as `gear.mesh.sun_planet.k` (used by `over`, fits and studies).
    /// The caller validates the value's range; this only knows the paths.
    pub fn set(&mut self, path: &str, value: f64) -> Result<(), String> {
        let unknown = || format!("`{path}` is not a parameter that can be varied; allowed: {SETTABLE}");
        let parts: Vec<&str> = path.split('.').collect();
        if parts.first() != Some(&"gear") {
            return Err(unknown());
        }
        match parts[1..] {
            ["planets"] => {
                if value.fract() != 0.0 || !(1.0..=super::MAX_PLANETS as f64).contains(&value) {
                    return Err(format!(
                        "`{path}` must be a whole number from 1 to {}, got {value}",
                        super::MAX_PLANETS
                    ));
                }
                self.planets = Planets::Equal(value as usize);
            }
            ["pressure_angle_deg"] => {
                self.alpha_sun_deg = value;
                self.alpha_ring_deg = value;
            }
            ["pressure_angle_deg", "sun"] => self.alpha_sun_deg = value,
            ["pressure_angle_deg", "ring"] => self.alpha_ring_deg = value,
            ["mesh", mesh, field] => {
                let m = match mesh {
                    "sun_planet" => &mut self.sun_planet,
                    "ring_planet" => &mut self.ring_planet,
                    _ => return Err(unknown()),
                };
                match field {
                    "k" => m.k = value,
                    "c" => m.damping = Damping::Coefficient(value),
                    "damping_ratio" => m.damping = Damping::Ratio(value),
                    "loss_factor" => m.loss_factor = value,
                    _ => return Err(unknown()),
                }
            }
            [body, field] | [body, _, field] if ["carrier", "ring", "sun", "planet"].contains(&body) => {
                let b = match body {
                    "carrier" => &mut self.carrier,
                    "ring" => &mut self.ring,
                    "sun" => &mut self.sun,
                    _ => &mut self.planet,
                };
                let axes: Vec<&mut Axis> = match (parts.len(), parts.get(2).copied()) {
                    (3, _) => {
                        match field {
                            "mass" => b.mass = value,
                            "inertia_r2" => b.inertia_r2 = value,
                            _ => return Err(unknown()),
                        }
                        return Ok(());
                    }
                    (4, Some("bearing")) => match field {
                        "kx" | "cx" => vec![&mut b.x],
                        "ky" | "cy" => vec![&mut b.y],
                        _ => vec![&mut b.x, &mut b.y],
                    },
                    (4, Some("torsion")) => vec![&mut b.u],
                    _ => return Err(unknown()),
                };
                for a in axes {
                    match field {
                        "k" | "kx" | "ky" => a.k = value,
                        "c" | "cx" | "cy" => a.damping = Damping::Coefficient(value),
                        "damping_ratio" => a.damping = Damping::Ratio(value),
                        "loss_factor" => a.loss_factor = value,
                        _ => return Err(unknown()),
                    }
                }
            }
            _ => return Err(unknown()),
        }
        Ok(())
    }

    /// Reads the parameter at a spec path (the inverse of [`GearParams::set`]; x is read for a `k` pair).
    pub fn get(&self, path: &str) -> Result<f64, String> {
        let mut probe = self.clone();
        // Setting a sentinel and finding which field changed would be clumsy; read directly instead.
        let parts: Vec<&str> = path.split('.').collect();
        probe.set(path, 1.0)?; // validates the path
        let v = match parts[1..] {
            ["planets"] => self.planet_count() as f64,
            ["pressure_angle_deg"] | ["pressure_angle_deg", "sun"] => self.alpha_sun_deg,
            ["pressure_angle_deg", "ring"] => self.alpha_ring_deg,
            ["mesh", mesh, field] => {
                use super::excitation::MeshKind;
                let (m, kind, member) = if mesh == "sun_planet" {
                    (&self.sun_planet, MeshKind::SunPlanet, &self.sun)
                } else {
                    (&self.ring_planet, MeshKind::RingPlanet, &self.ring)
                };
                match field {
                    "k" => m.k,
                    "c" => self.mesh_c(kind),
                    "damping_ratio" => match m.damping {
                        Damping::Ratio(z) => z,
                        // ζ = c/(2√(k·m_e)).
                        _ => {
                            let unit =
                                2.0 * (m.k * Mesh::equivalent_mass(member.inertia_r2, self.planet.inertia_r2)).sqrt();
                            if unit > 0.0 {
                                self.mesh_c(kind) / unit
                            } else {
                                0.0
                            }
                        }
                    },
                    _ => m.loss_factor,
                }
            }
            [body, field] => {
                let b = self.body_by_name(body);
                if field == "mass" {
                    b.mass
                } else {
                    b.inertia_r2
                }
            }
            [body, group, field] => {
                let b = self.body_by_name(body);
                let a = match (group, field) {
                    ("torsion", _) => &b.u,
                    (_, "ky" | "cy") => &b.y,
                    _ => &b.x,
                };
                match field {
                    "k" | "kx" | "ky" => a.k,
                    "c" | "cx" | "cy" => a.c(b.mass),
                    "damping_ratio" => match a.damping {
                        Damping::Ratio(z) => z,
                        _ => a.c(b.mass) / (2.0 * (a.k * b.mass).sqrt()),
                    },
                    _ => a.loss_factor,
                }
            }
            _ => unreachable!("validated by set"),
        };
        Ok(v)
    }

    fn body_by_name(&self, name: &str) -> &Body {
        match name {
            "carrier" => &self.carrier,
            "ring" => &self.ring,
            "sun" => &self.sun,
            _ => &self.planet,
        }
    }
}

#[cfg(test)]
mod name_tests {
    use super::{param_axis_label, param_name};

    #[test]
    fn parameter_paths_read_as_words_with_units() {
        assert_eq!(
            param_axis_label("gear.mesh.sun_planet.k", "gear.mesh.sun_planet.k"),
            "Sun–planet mesh stiffness (N/m)"
        );
        assert_eq!(param_axis_label("gear.planets", "gear.planets"), "Planets N (–)");
        assert_eq!(param_name("gear.planet.bearing.kx"), "Planet bearing stiffness, x");
        assert_eq!(param_name("gear.sun.torsion.k"), "Sun torsional stiffness");
        assert_eq!(param_name("gear.ring.mass"), "Ring mass");
        assert_eq!(param_axis_label("k_sp", "gear.mesh.sun_planet.k"), "k_sp (N/m)");
        assert_eq!(param_name("gear.nonsense"), "gear.nonsense");
    }
}
