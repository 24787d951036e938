//! The `gear:` section: YAML types and their validation into [`GearParams`].

use super::{Source, MAX_PLANETS, S};
use crate::error::Result;
use crate::input::conditioning;
use crate::model::{Axis, Body, Damping, GearParams, Mesh, PlanetDamping, Planets, Teeth};
use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer};
use std::fmt;

/// `gear:`
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct GearSpec {
    /// Number of equally spaced planets.
    #[serde(default)]
    pub planets: Option<S<i64>>,
    /// Explicit planet angles (degrees, counter-clockwise from x); instead of `planets`.
    #[serde(default)]
    pub planet_angles_deg: Option<S<Vec<f64>>>,
    /// Pressure angle: one number or `{sun, ring}`.
    pub pressure_angle_deg: S<PressureAngleSpec>,
    /// Carrier.
    pub carrier: BodySpec,
    /// Ring.
    pub ring: BodySpec,
    /// Sun.
    pub sun: BodySpec,
    /// The planets (all alike).
    pub planet: BodySpec,
    /// Meshes.
    pub mesh: MeshesSpec,
    /// Bodies removed from the model (only `ring` may be removed: the thesis's sun–planet test, 4.5).
    #[serde(default)]
    pub remove: Option<Vec<S<String>>>,
    /// `ground` (the thesis's model, default) or `relative` (planet dampers on the pin deflections).
    #[serde(default)]
    pub planet_damping: Option<PlanetDampingSpec>,
    /// Add the centrifugal preload's geometric stiffness on the planet pins (default true; `false` is the
    /// thesis's model, whose rigid-body mode diverges in the rotating frame at every speed).
    #[serde(default)]
    pub centrifugal_preload: Option<bool>,
    /// Numbers of teeth `{sun, planet, ring}` (kinematics, mesh frequency).
    #[serde(default)]
    pub teeth: Option<S<TeethSpec>>,
    /// Module in mm.
    #[serde(default)]
    pub module_mm: Option<S<f64>>,
}

/// `teeth: {sun, planet, ring}`.
#[derive(Debug, Clone, Copy, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TeethSpec {
    /// Z_s.
    pub sun: u32,
    /// Z_p.
    pub planet: u32,
    /// Z_r.
    pub ring: u32,
    /// A stepped (compound) planet, in a train's planetary stage only: the teeth of its step that meshes
    /// with the ring, Z_p2 (`planet` is then its sun-side step's). The planet's `inertia_r2` is then
    /// I/r_bp1², on the sun-side step's base radius.
    #[serde(default)]
    pub planet_ring_side: Option<u32>,
}

/// `planet_damping:` values.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum PlanetDampingSpec {
    /// Ground-referenced (thesis).
    Ground,
    /// Relative to the carrier.
    Relative,
}

/// `pressure_angle_deg: 20` or `{sun: 20, ring: 21}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PressureAngleSpec {
    /// α_s, degrees.
    pub sun: f64,
    /// α_r, degrees.
    pub ring: f64,
}

impl schemars::JsonSchema for PressureAngleSpec {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "PressureAngle".into()
    }
    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "description": "Pressure angle in degrees, or {sun, ring} when the meshes differ",
            "oneOf": [
                {"type": "number"},
                {"type": "object", "additionalProperties": false, "required": ["sun", "ring"],
                 "properties": {"sun": {"type": "number"}, "ring": {"type": "number"}}}
            ]
        })
    }
}

impl<'de> Deserialize<'de> for PressureAngleSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = PressureAngleSpec;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number of degrees or a map {sun: degrees, ring: degrees}")
            }
            fn visit_f64<E: de::Error>(self, v: f64) -> Result<Self::Value, E> {
                Ok(PressureAngleSpec { sun: v, ring: v })
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Self::Value, E> {
                self.visit_f64(v as f64)
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Self::Value, E> {
                self.visit_f64(v as f64)
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Self::Value, A::Error> {
                let (mut sun, mut ring) = (None, None);
                while let Some(k) = m.next_key::<String>()? {
                    match k.as_str() {
                        "sun" if sun.is_none() => sun = Some(m.next_value::<f64>()?),
                        "ring" if ring.is_none() => ring = Some(m.next_value::<f64>()?),
                        "sun" | "ring" => {
                            return Err(de::Error::duplicate_field(if k == "sun" { "sun" } else { "ring" }))
                        }
                        other => return Err(de::Error::unknown_field(other, &["sun", "ring"])),
                    }
                }
                match (sun, ring) {
                    (Some(sun), Some(ring)) => Ok(PressureAngleSpec { sun, ring }),
                    (None, _) => Err(de::Error::missing_field("sun")),
                    (_, None) => Err(de::Error::missing_field("ring")),
                }
            }
        }
        d.deserialize_any(V)
    }
}

/// A body: carrier, ring, sun or planet.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BodySpec {
    /// Mass, kg.
    pub mass: S<f64>,
    /// I/r², kg (the thesis tables' form).
    pub inertia_r2: S<f64>,
    /// Translational bearing (planets: the pin, x radial and y tangential).
    #[serde(default)]
    pub bearing: Option<BearingSpec>,
    /// Torsional support on u (N/m directly in the u coordinate, as the thesis's tables are read).
    #[serde(default)]
    pub torsion: Option<TorsionSpec>,
}

/// `bearing: {k}` or `{kx, ky}`, with damping `{c}`/`{cx, cy}` or `damping_ratio`, and `loss_factor`.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct BearingSpec {
    /// Isotropic stiffness, N/m.
    #[serde(default)]
    pub k: Option<S<f64>>,
    /// x (planets: radial) stiffness, N/m.
    #[serde(default)]
    pub kx: Option<S<f64>>,
    /// y (planets: tangential) stiffness, N/m.
    #[serde(default)]
    pub ky: Option<S<f64>>,
    /// Isotropic viscous damping, N·s/m.
    #[serde(default)]
    pub c: Option<S<f64>>,
    /// x viscous damping, N·s/m.
    #[serde(default)]
    pub cx: Option<S<f64>>,
    /// y viscous damping, N·s/m.
    #[serde(default)]
    pub cy: Option<S<f64>>,
    /// Damping ratio ζ, converted by eq. 4.20: c = 2ζ√(k·m).
    #[serde(default)]
    pub damping_ratio: Option<S<f64>>,
    /// Hysteretic loss factor η.
    #[serde(default)]
    pub loss_factor: Option<S<f64>>,
}

/// `torsion: {k, c | damping_ratio, loss_factor}`.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TorsionSpec {
    /// Stiffness in the u coordinate, N/m.
    pub k: S<f64>,
    /// Viscous damping, N·s/m.
    #[serde(default)]
    pub c: Option<S<f64>>,
    /// Damping ratio ζ, c = 2ζ√(k·m) with the body's mass (eq. 4.20; reproduces the thesis's 661 N·s/m).
    #[serde(default)]
    pub damping_ratio: Option<S<f64>>,
    /// Hysteretic loss factor.
    #[serde(default)]
    pub loss_factor: Option<S<f64>>,
}

/// `mesh:`
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MeshesSpec {
    /// Sun–planet mesh.
    pub sun_planet: MeshSpec,
    /// Ring–planet mesh (may be omitted only when the ring is removed).
    #[serde(default)]
    pub ring_planet: Option<MeshSpec>,
}

/// One mesh.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct MeshSpec {
    /// Mesh stiffness, N/m.
    pub k: S<f64>,
    /// Viscous damping along the line of action, N·s/m.
    #[serde(default)]
    pub c: Option<S<f64>>,
    /// Viscous damping as a damping ratio on the mesh's equivalent mass, c = 2ζ√(k·m_e) with
    /// m_e = J_a·J_b/(J_a + J_b) from the two members' I/r² (instead of `c`).
    #[serde(default)]
    pub damping_ratio: Option<S<f64>>,
    /// Hysteretic loss factor.
    #[serde(default)]
    pub loss_factor: Option<S<f64>>,
}

/// Checks a number: finite, and positive (`strict`) or non-negative.
pub(super) fn number(src: &Source, v: &S<f64>, path: &str, strict: bool, what: &str) -> Result<f64> {
    let x = v.value;
    let ok = x.is_finite() && if strict { x > 0.0 } else { x >= 0.0 };
    if ok {
        Ok(x)
    } else {
        let need = if strict { "a positive" } else { "a non-negative" };
        Err(src.error(v, path, format!("must be {need} finite number, got {x}"), Some(what.to_string())))
    }
}

/// Viscous damping given as `c` (N·s/m) or `damping_ratio`, at most one of them.
fn viscous(src: &Source, c: &Option<S<f64>>, z: &Option<S<f64>>, at: &str, hint: Option<&str>) -> Result<Damping> {
    let cv = opt(src, c, &format!("{at}.c"), "damping in N·s/m")?;
    let zv = opt(src, z, &format!("{at}.damping_ratio"), "a damping ratio, e.g. 0.01")?;
    Ok(match (cv, zv, c) {
        (None, None, _) => Damping::None,
        (Some(c), None, _) => Damping::Coefficient(c),
        (None, Some(z), _) => Damping::Ratio(z),
        (Some(_), Some(_), c) => {
            let first = c.as_ref().expect("c is set");
            return Err(src.error(first, at, "give either `c` or `damping_ratio`, not both", hint.map(String::from)));
        }
    })
}

pub(super) fn opt(src: &Source, v: &Option<S<f64>>, path: &str, what: &str) -> Result<Option<f64>> {
    v.as_ref().map(|v| number(src, v, path, false, what)).transpose()
}

impl BearingSpec {
    pub(super) fn check(&self, src: &Source, at: &str) -> Result<(Axis, Axis)> {
        let p = |f: &str| format!("{at}.{f}");
        let stiff = "stiffness in N/m";
        let (kx, ky) = match (&self.k, &self.kx, &self.ky) {
            (Some(k), None, None) => {
                let k = number(src, k, &p("k"), false, stiff)?;
                (k, k)
            }
            (None, Some(x), Some(y)) => {
                (number(src, x, &p("kx"), false, stiff)?, number(src, y, &p("ky"), false, stiff)?)
            }
            (Some(k), _, _) => {
                return Err(src.error(
                    k,
                    p("k"),
                    "give either `k` or both `kx` and `ky`, not both",
                    Some("`k` is the isotropic stiffness; `kx`/`ky` an anisotropic pair".into()),
                ))
            }
            (None, Some(v), None) | (None, None, Some(v)) => {
                return Err(src.error(
                    v,
                    at,
                    "an anisotropic bearing needs both `kx` and `ky`",
                    Some("or give one isotropic `k`".into()),
                ))
            }
            (None, None, None) => (0.0, 0.0),
        };
        let damp = "damping in N·s/m";
        let ratio = opt(src, &self.damping_ratio, &p("damping_ratio"), "a damping ratio, e.g. 0.01")?;
        let (dx, dy) = match (&self.c, &self.cx, &self.cy, ratio) {
            (None, None, None, None) => (Damping::None, Damping::None),
            (None, None, None, Some(z)) => (Damping::Ratio(z), Damping::Ratio(z)),
            (Some(c), None, None, None) => {
                let c = number(src, c, &p("c"), false, damp)?;
                (Damping::Coefficient(c), Damping::Coefficient(c))
            }
            (None, Some(x), Some(y), None) => (
                Damping::Coefficient(number(src, x, &p("cx"), false, damp)?),
                Damping::Coefficient(number(src, y, &p("cy"), false, damp)?),
            ),
            (None, Some(v), None, None) | (None, None, Some(v), None) => {
                return Err(src.error(
                    v,
                    at,
                    "anisotropic damping needs both `cx` and `cy`",
                    Some("or give one isotropic `c`".into()),
                ))
            }
            _ => {
                let first = self
                    .c
                    .as_ref()
                    .or(self.cx.as_ref())
                    .or(self.cy.as_ref())
                    .or(self.damping_ratio.as_ref())
                    .expect("some damping key is set");
                return Err(src.error(first, at, "give damping once: `c`, or `cx` and `cy`, or `damping_ratio`", None));
            }
        };
        let loss = opt(src, &self.loss_factor, &p("loss_factor"), "a loss factor, e.g. 0.02")?.unwrap_or(0.0);
        Ok((Axis { k: kx, damping: dx, loss_factor: loss }, Axis { k: ky, damping: dy, loss_factor: loss }))
    }
}

impl TorsionSpec {
    fn check(&self, src: &Source, at: &str) -> Result<Axis> {
        let k = number(src, &self.k, &format!("{at}.k"), false, "torsional stiffness in N/m in the u coordinate")?;
        let damping = viscous(src, &self.c, &self.damping_ratio, at, None)?;
        let loss = opt(src, &self.loss_factor, &format!("{at}.loss_factor"), "a loss factor")?.unwrap_or(0.0);
        Ok(Axis { k, damping, loss_factor: loss })
    }
}

impl BodySpec {
    fn check(&self, src: &Source, at: &str) -> Result<Body> {
        let mass = number(
            src,
            &self.mass,
            &format!("{at}.mass"),
            true,
            "a mass in kg; a zero or negative mass makes the mass matrix singular",
        )?;
        let inertia_r2 = number(
            src,
            &self.inertia_r2,
            &format!("{at}.inertia_r2"),
            true,
            "I/r² in kg; zero makes the mass matrix singular",
        )?;
        let (x, y) = match &self.bearing {
            Some(b) => b.check(src, &format!("{at}.bearing"))?,
            None => (Axis::spring(0.0), Axis::spring(0.0)),
        };
        let u = match &self.torsion {
            Some(t) => t.check(src, &format!("{at}.torsion"))?,
            None => Axis::spring(0.0),
        };
        Ok(Body { mass, inertia_r2, x, y, u })
    }
}

impl MeshSpec {
    pub(super) fn check(&self, src: &Source, at: &str) -> Result<Mesh> {
        let hint = "a mesh's damping: `c` in N·s/m, or `damping_ratio` on its equivalent mass";
        let damping = viscous(src, &self.c, &self.damping_ratio, at, Some(hint))?;
        Ok(Mesh {
            k: number(src, &self.k, &format!("{at}.k"), false, "mesh stiffness in N/m")?,
            damping,
            loss_factor: opt(src, &self.loss_factor, &format!("{at}.loss_factor"), "a loss factor")?.unwrap_or(0.0),
        })
    }
}

impl GearSpec {
    /// Values that are valid but whose size suggests a unit slip, as located warnings: a module far outside
    /// any gear's (0.1 to 100 mm; `0.0015` is metres), and members whose masses differ by more than 1000×
    /// (grams or tonnes written as kilograms). Nothing is changed; the run goes on.
    pub fn plausibility(&self, src: &Source, p: &GearParams) -> Vec<String> {
        let at = |v: &S<f64>, field: &str, m: String| {
            let pos = crate::error::Pos::from_location(&v.referenced);
            format!("{}:{}:{}: `gear.{field}`: {m}", src.path.display(), pos.line, pos.column)
        };
        let mut out = Vec::new();
        if let (Some(m), Some(spec)) = (p.module_mm, &self.module_mm) {
            if !(0.1..=100.0).contains(&m) {
                out.push(at(
                    spec,
                    "module_mm",
                    format!(
                        "a module of {} mm is outside any gear's (0.1 to 100 mm){}",
                        crate::num::short(m),
                        if m < 0.1 { "; it is given in mm: 1.5 mm is written 1.5, not 0.0015" } else { "" }
                    ),
                ));
            }
        }
        let bodies = [
            ("carrier", &p.carrier, &self.carrier),
            ("ring", &p.ring, &self.ring),
            ("sun", &p.sun, &self.sun),
            ("planet", &p.planet, &self.planet),
        ];
        let light = bodies.iter().filter(|b| b.1.mass > 0.0).min_by(|a, b| a.1.mass.total_cmp(&b.1.mass));
        if let Some((lname, l, _)) = light {
            for (name, b, spec) in &bodies {
                if b.mass > 1000.0 * l.mass {
                    out.push(at(
                        &spec.mass,
                        &format!("{name}.mass"),
                        format!(
                            "the {name}'s {} kg is {}× the {lname}'s {} kg; check the unit (kg, not g)",
                            crate::num::short(b.mass),
                            crate::num::short((b.mass / l.mass).round()),
                            crate::num::short(l.mass)
                        ),
                    ));
                }
            }
        }
        out.extend(self.stiffness_plausibility(src));
        out
    }

    /// Stiffnesses far below any gear's, the trace of N/mm or N/µm written as N/m: meshes under 10⁵ N/m
    /// (real meshes are 10⁷ to 10¹⁰ N/m, about 14 N/(mm·µm) per mm of face width; ISO 6336-1) or over 10¹¹ N/m,
    /// and supports under 10³ N/m (a bearing of 1 N/mm is already soft).
    fn stiffness_plausibility(&self, src: &Source) -> Vec<String> {
        let at = |v: &S<f64>, field: &str, m: String| {
            let pos = crate::error::Pos::from_location(&v.referenced);
            format!("{}:{}:{}: `gear.{field}`: {m}", src.path.display(), pos.line, pos.column)
        };
        let short = crate::num::short;
        let mut out = Vec::new();
        let meshes = [("sun_planet", Some(&self.mesh.sun_planet)), ("ring_planet", self.mesh.ring_planet.as_ref())];
        for (name, m) in meshes {
            let Some(m) = m else { continue };
            let k = m.k.value;
            if k > 0.0 && k < 1e5 {
                out.push(at(
                    &m.k,
                    &format!("mesh.{name}.k"),
                    format!(
                        "a mesh stiffness of {} N/m is far below any gear mesh's (10⁷ to 10¹⁰ N/m); stiffnesses are \
                         in N/m: {} N/mm is written {}",
                        short(k),
                        short(k),
                        short(k * 1e3)
                    ),
                ));
            } else if k > 1e11 {
                out.push(at(
                    &m.k,
                    &format!("mesh.{name}.k"),
                    format!("a mesh stiffness of {} N/m is far above any gear mesh's (10⁷ to 10¹⁰ N/m)", short(k)),
                ));
            }
        }
        let bodies = [("carrier", &self.carrier), ("ring", &self.ring), ("sun", &self.sun), ("planet", &self.planet)];
        for (name, b) in bodies {
            let ks = b.bearing.iter().flat_map(|s| [("k", &s.k), ("kx", &s.kx), ("ky", &s.ky)]);
            let torsion = b.torsion.iter().map(|t| ("k", &t.k)).collect::<Vec<_>>();
            for (group, (field, v)) in ks
                .map(|(f, v)| ("bearing", (f, v.as_ref())))
                .chain(torsion.into_iter().map(|(f, v)| ("torsion", (f, Some(v)))))
            {
                let Some(v) = v else { continue };
                if v.value > 0.0 && v.value < 1e3 {
                    out.push(at(
                        v,
                        &format!("{name}.{group}.{field}"),
                        format!(
                            "a support stiffness of {} N/m is far below any bearing's (10⁵ to 10¹⁰ N/m); stiffnesses \
                             are in N/m: {} N/mm is written {}",
                            short(v.value),
                            short(v.value),
                            short(v.value * 1e3)
                        ),
                    ));
                }
            }
        }
        out
    }

    /// Validates the gear.
    pub fn check(&self, src: &Source) -> Result<GearParams> {
        if let Some(t) = self.teeth.as_ref().filter(|t| t.value.planet_ring_side.is_some()) {
            return Err(src.error(
                t,
                "gear.teeth.planet_ring_side",
                "stepped planets are a train's planetary stage: their ring-side base radius follows from the stage's centre distance and its ring–planet pressure angle",
                Some("write the gear as a one-stage `train:` (`stages: [{id: …, fixed: ring, planetary: {…}}]`), or drop `planet_ring_side`".into()),
            ));
        }
        self.check_at(src, "gear")
    }

    /// Validates the gear written at `prefix` (`gear`, or a train's `train.stages[0].planetary`): errors
    /// name the fields under it.
    #[allow(clippy::too_many_lines)] // 163 lines: to be split (issue #34, item 7)
    pub fn check_at(&self, src: &Source, prefix: &str) -> Result<GearParams> {
        let planets = match (&self.planets, &self.planet_angles_deg) {
            (Some(n), None) => {
                if n.value < 1 || n.value > MAX_PLANETS as i64 {
                    return Err(src.error(
                        n,
                        format!("{prefix}.planets"),
                        format!("must be from 1 to {MAX_PLANETS}, got {}", n.value),
                        Some("the number of equally spaced planets".into()),
                    ));
                }
                Planets::Equal(n.value as usize)
            }
            (None, Some(a)) => {
                let angles = &a.value;
                if angles.is_empty() || angles.len() > MAX_PLANETS {
                    return Err(src.error(
                        a,
                        format!("{prefix}.planet_angles_deg"),
                        format!("needs 1 to {MAX_PLANETS} angles, got {}", angles.len()),
                        None,
                    ));
                }
                if let Some(x) = angles.iter().find(|x| !x.is_finite()) {
                    return Err(src.error(
                        a,
                        format!("{prefix}.planet_angles_deg"),
                        format!("angles must be finite numbers of degrees, got {x}"),
                        None,
                    ));
                }
                for i in 0..angles.len() {
                    for j in 0..i {
                        let d = (angles[i] - angles[j]).rem_euclid(360.0);
                        if d.min(360.0 - d) < 1e-6 {
                            return Err(src.error(
                                a,
                                format!("{prefix}.planet_angles_deg"),
                                format!("planets {} and {} coincide ({}° and {}°)", j + 1, i + 1, angles[j], angles[i]),
                                Some("each planet needs its own angle".into()),
                            ));
                        }
                    }
                }
                Planets::Angles(angles.clone())
            }
            (Some(n), Some(_)) => {
                return Err(src.error(
                    n,
                    format!("{prefix}.planets"),
                    "give either `planets` or `planet_angles_deg`, not both",
                    None,
                ))
            }
            (None, None) => {
                return Err(src.error(
                    &self.pressure_angle_deg,
                    prefix,
                    "missing `planets` (or `planet_angles_deg`)",
                    Some("e.g. `planets: 4` for four equally spaced planets".into()),
                ))
            }
        };
        let pa = &self.pressure_angle_deg;
        for (v, name) in [(pa.value.sun, "sun"), (pa.value.ring, "ring")] {
            if !(v.is_finite() && (0.0..90.0).contains(&v)) {
                return Err(src.error(
                    pa,
                    format!("{prefix}.pressure_angle_deg"),
                    format!("the {name} pressure angle must be from 0 to 90 degrees, got {v}"),
                    Some("standard gears use 20°; Lin & Parker 24.6°".into()),
                ));
            }
        }
        let mut remove_ring = false;
        for r in self.remove.iter().flatten() {
            match r.value.as_str() {
                "ring" => remove_ring = true,
                other => {
                    return Err(src.error(
                        r,
                        format!("{prefix}.remove"),
                        format!("cannot remove `{other}`"),
                        Some("only `ring` can be removed (the sun–planet test of thesis 4.5)".into()),
                    ))
                }
            }
        }
        let ring_planet = match &self.mesh.ring_planet {
            Some(m) => m.check(src, &format!("{prefix}.mesh.ring_planet"))?,
            None if remove_ring => Mesh::spring(0.0),
            None => {
                return Err(src.error(
                    &self.mesh.sun_planet.k,
                    format!("{prefix}.mesh"),
                    "missing `ring_planet`",
                    Some("give `ring_planet: {k: ...}`, or `remove: [ring]`".into()),
                ))
            }
        };
        let p = GearParams {
            planets,
            alpha_sun_deg: pa.value.sun,
            alpha_ring_deg: pa.value.ring,
            carrier: self.carrier.check(src, &format!("{prefix}.carrier"))?,
            ring: self.ring.check(src, &format!("{prefix}.ring"))?,
            sun: self.sun.check(src, &format!("{prefix}.sun"))?,
            planet: self.planet.check(src, &format!("{prefix}.planet"))?,
            sun_planet: self.mesh.sun_planet.check(src, &format!("{prefix}.mesh.sun_planet"))?,
            ring_planet,
            remove_ring,
            planet_damping: match self.planet_damping {
                Some(PlanetDampingSpec::Relative) => PlanetDamping::Relative,
                _ => PlanetDamping::Ground,
            },
            centrifugal_preload: self.centrifugal_preload.unwrap_or(true),
            teeth: match &self.teeth {
                None => None,
                Some(t) => {
                    let v = t.value;
                    let step = v.planet_ring_side.unwrap_or(v.planet);
                    if [v.sun, v.planet, v.ring, step].iter().any(|z| !(3..=100_000).contains(z)) {
                        let stepped = v.planet_ring_side.map_or(String::new(), |z| format!(", planet_ring_side {z}"));
                        return Err(src.error(
                            t,
                            format!("{prefix}.teeth"),
                            format!(
                                "tooth counts must be from 3 to 100000, got sun {}, planet {}, ring {}{stepped}",
                                v.sun, v.planet, v.ring
                            ),
                            None,
                        ));
                    }
                    Some(Teeth { sun: v.sun, planet: v.planet, ring: v.ring, planet_ring: v.planet_ring_side })
                }
            },
            module_mm: match &self.module_mm {
                None => None,
                Some(m) => Some(number(src, m, &format!("{prefix}.module_mm"), true, "the module in mm, e.g. 1.5")?),
            },
            planet_step: None,
        };
        if let Err((msg, body)) = conditioning(&p) {
            let (at, path) = match body {
                "carrier" => (&self.carrier.mass, format!("{prefix}.carrier")),
                "ring" => (&self.ring.mass, format!("{prefix}.ring")),
                "sun" => (&self.sun.mass, format!("{prefix}.sun")),
                "planet" => (&self.planet.mass, format!("{prefix}.planet")),
                _ => (&self.sun.mass, format!("{prefix}.mesh")),
            };
            return Err(src.error(
                at,
                path,
                msg,
                Some(
                    "check the units (SI: kg, N/m) and the exponent; the eigenproblem of such a model means nothing"
                        .into(),
                ),
            ));
        }
        Ok(p)
    }
}
