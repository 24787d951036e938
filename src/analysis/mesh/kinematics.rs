//! `kind: kinematics` — gear kinematics from the teeth, module and pressure angle (thesis 1.2, 4.3, 6.2,
//! eqs. 4.1–4.14, 6.1): speeds of every member for a fixed member and a driven one (Willis' equation, the
//! tabular method of Table 4-3), mesh and planet-pass frequencies, sidebands, torques and powers, pitch /
//! base / tip diameters (Tables 4-1, 4-2), contact ratios, the tooth-count and assembly conditions and the
//! mesh phasing of the planets (section 6.5.6).
//!
//! Two of the thesis's numbers are not reproduced on purpose: its contact ratios (3.125, 3.29) divide the
//! path of contact, computed with diameters for radii, by πM; the textbook ratio divides the true path by
//! the base pitch πM·cos α (1.791 and 1.903 for this rig). And its eq. 4.7 (T_c = −T_s) breaks the power
//! balance; torques here follow from power conservation and equilibrium.

use crate::analysis::{Kind, Block, Cell, Column, Datum, RunCtx, Table, Tidy};
use crate::error::Result;
use crate::model::{GearParams, Teeth};
use crate::num;
use crate::input::{CheckCtx, S};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use crate::model::kinematics::mesh_hz;
use crate::model::kinematics::Member;
use crate::model::kinematics::PhasingRule;
use crate::model::kinematics::Speeds;
use crate::model::kinematics::contact_ratios;
use crate::model::kinematics::gear_phasing_rule;
use crate::model::kinematics::speeds;
use crate::input::values::InputSpec;

/// Measured speeds of one member, with the mesh frequencies seen in the spectra (Tables 6-1…6-4).
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OperatingPoints {
    /// A caption, e.g. "Table 6-1 (carrier)".
    pub label: String,
    /// Which member's speed was measured.
    pub member: S<Member>,
    /// The speeds, rpm.
    pub rpm: S<Vec<f64>>,
    /// Mesh frequencies measured at those speeds, Hz (optional).
    #[serde(default)]
    pub measured_mesh_hz: Option<S<Vec<f64>>>,
}

/// `kinematics` parameters.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct Spec {
    /// The fixed member: ring (planetary), sun (solar) or carrier (star).
    pub fixed: S<Member>,
    /// The driven member and its speed.
    pub input: InputSpec,
    /// Input power, W (for torques).
    #[serde(default)]
    pub input_power_w: Option<S<f64>>,
    /// Mesh harmonics listed with sidebands (default 3).
    #[serde(default)]
    pub mesh_harmonics: Option<S<u32>>,
    /// Sideband orders k in h·f_m ± k·f (default 3).
    #[serde(default)]
    pub sideband_orders: Option<S<u32>>,
    /// Measured operating points.
    #[serde(default)]
    pub operating_points: Vec<OperatingPoints>,
}


fn teeth(g: &GearParams) -> Option<Teeth> {
    g.teeth
}

impl Kind for Spec {
    type Results = Results;

    fn present(r: &Results) -> Vec<Block> {
        present(r)
    }

    fn check(&self, ctx: &CheckCtx) -> Result<()> {
        for (v, field, max) in [(&self.mesh_harmonics, "mesh_harmonics", 1000), (&self.sideband_orders, "sideband_orders", 100)] {
            if let Some(v) = v.as_ref().filter(|v| v.value > max) {
                return Err(ctx.error(v, field, format!("must be at most {max}, got {}", v.value), None));
            }
        }
        let Some(_) = teeth(ctx.gear()?) else {
            return Err(ctx.error(&self.fixed, "fixed", "kinematics needs the numbers of teeth", Some("add `teeth: {sun: 95, planet: 45, ring: 185}` (and `module_mm`) to `gear:`".into())));
        };
        if self.fixed.value == Member::Planet || self.input.member.value == Member::Planet {
            return Err(ctx.error(&self.fixed, "fixed", "the fixed and the driven member must be the carrier, the sun or the ring", None));
        }
        if self.fixed.value == self.input.member.value {
            return Err(ctx.error(&self.input.member, "input.member", "the driven member cannot be the fixed one", Some("ring fixed: drive the carrier or the sun".into())));
        }
        if !self.input.rpm.value.is_finite() || self.input.rpm.value == 0.0 || self.input.rpm.value.abs() > 1e6 {
            return Err(ctx.error(&self.input.rpm, "input.rpm", format!("must be a non-zero speed up to 1e6 rpm, got {}", self.input.rpm.value), None));
        }
        if let Some(p) = &self.input_power_w {
            if !(p.value.is_finite() && p.value > 0.0) {
                return Err(ctx.error(p, "input_power_w", "must be a positive power in W", None));
            }
        }
        for (i, op) in self.operating_points.iter().enumerate() {
            if op.rpm.value.iter().any(|x| !x.is_finite()) || op.rpm.value.is_empty() {
                return Err(ctx.error(&op.rpm, &format!("operating_points[{i}].rpm"), "needs finite speeds in rpm", None));
            }
            if let Some(mm) = &op.measured_mesh_hz {
                if mm.value.len() != op.rpm.value.len() {
                    return Err(ctx.error(mm, &format!("operating_points[{i}].measured_mesh_hz"), format!("has {} values for {} speeds", mm.value.len(), op.rpm.value.len()), None));
                }
            }
            if op.member.value == self.fixed.value {
                return Err(ctx.error(&op.member, &format!("operating_points[{i}].member"), "the fixed member does not turn", None));
            }
        }
        Ok(())
    }

    fn compute(&self, ctx: &RunCtx) -> Result<Results> {
        self.solve(ctx)
    }
}

/// Speeds, frequencies, checks, sidebands, torques, geometry and operating points of the train.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Results {
    /// The numbers of teeth.
    pub teeth: TeethResult,
    /// The number of planets.
    pub planets: usize,
    /// The planets' angles, degrees.
    pub planet_angles_deg: Vec<f64>,
    /// The fixed member.
    pub fixed: Member,
    /// The driven member and its speed.
    pub input: InputResult,
    /// The output member.
    pub output: Member,
    /// Every member's speed, rpm (signed, counter-clockwise positive).
    pub speeds_rpm: MemberSpeeds,
    /// Speed ratios (null where the member divided by does not turn).
    pub ratios: Ratios,
    /// Mesh frequency Z_ring·|Ω_r − Ω_c|/60, Hz.
    pub mesh_frequency_hz: f64,
    /// Planet-pass frequency at a fixed transducer N·|Ω_c|/60, Hz.
    pub planet_pass_frequency_hz: f64,
    /// Planet-pass frequency relative to the ring N·|Ω_r − Ω_c|/60, Hz.
    pub planet_pass_relative_to_ring_hz: f64,
    /// Tooth-count, assembly and phasing checks.
    pub checks: Checks,
    /// Mesh harmonics and their sidebands.
    pub sidebands: Vec<Harmonic>,
    /// Which mode families each mesh harmonic can excite (equally spaced planets that assemble; see
    /// [`phasing_rule`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub phasing_rules: Option<Vec<PhasingRule>>,
    /// The sideband orders k listed (1…k).
    pub sideband_orders: u32,
    /// Torques, N·m (with `input_power_w`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub torques_nm: Option<Torques>,
    /// Input and output power, W (with `input_power_w`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub powers_w: Option<Powers>,
    /// The gear module, mm (with `gear.module_mm`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub module_mm: Option<f64>,
    /// Transverse contact ratios (with `gear.module_mm`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact_ratio: Option<ContactRatios>,
    /// Diameters (with `gear.module_mm`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub diameters_mm: Option<Vec<Diameters>>,
    /// The planet centre circle's radius, mm (with `gear.module_mm`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub planet_centre_radius_mm: Option<f64>,
    /// The circular pitch πm, mm (with `gear.module_mm`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub circular_pitch_mm: Option<f64>,
    /// Measured operating points and the mesh frequencies eq. 6.1 gives for them.
    pub operating_points: Vec<OperatingPoint>,
    /// Eq. 6.1 as a line: mesh frequency against carrier speed.
    pub mesh_line: Vec<[f64; 2]>,
}

/// Numbers of teeth.
#[derive(Debug, Serialize, JsonSchema)]
pub struct TeethResult {
    /// Sun.
    pub sun: u32,
    /// Planet.
    pub planet: u32,
    /// Ring.
    pub ring: u32,
}

/// The driven member.
#[derive(Debug, Serialize, JsonSchema)]
pub struct InputResult {
    /// Which.
    pub member: Member,
    /// Its speed, rpm.
    pub rpm: f64,
}

/// Every member's speed, rpm.
#[derive(Debug, Serialize, JsonSchema)]
pub struct MemberSpeeds {
    /// Carrier.
    pub carrier: f64,
    /// Sun.
    pub sun: f64,
    /// Ring.
    pub ring: f64,
    /// Planet, absolute.
    pub planet_absolute: f64,
    /// Planet relative to the carrier.
    pub planet_relative: f64,
}

/// Speed ratios (null where the member divided by does not turn).
#[derive(Debug, Serialize, JsonSchema)]
pub struct Ratios {
    /// Input over output.
    pub input_to_output: Option<f64>,
    /// Carrier over sun.
    pub carrier_to_sun: Option<f64>,
    /// Sun over carrier.
    pub sun_to_carrier: Option<f64>,
    /// Carrier over planet (absolute).
    pub carrier_to_planet: Option<f64>,
    /// Planet (absolute) over carrier.
    pub planet_to_carrier: Option<f64>,
}


/// Tooth-count, assembly and phasing checks.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Checks {
    /// Z_ring = Z_sun + 2·Z_planet.
    pub ring_equals_sun_plus_two_planets: bool,
    /// Every planet can be assembled at its angle.
    pub equal_spacing_assembly: bool,
    /// Whether each planet can be assembled at its angle.
    pub assembles: Vec<bool>,
    /// Whether the planets mesh in phase.
    pub planets_in_phase: bool,
    /// Each planet's ring-mesh lead over planet 1, cycles.
    pub mesh_phase_ring: Vec<f64>,
    /// Each planet's sun-mesh lead over planet 1, cycles.
    pub mesh_phase_sun: Vec<f64>,
    /// Whether the planets are equally spaced.
    pub equally_spaced: bool,
    /// The sign of Ω_c − Ω_r: the ring meshes lead (+1) or lag (−1).
    pub ring_mesh_sense: f64,
    /// The sign of Ω_c − Ω_s: the sun meshes lead (+1) or lag (−1).
    pub sun_mesh_sense: f64,
}

/// A mesh harmonic and its sidebands.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Harmonic {
    /// The harmonic h.
    pub harmonic: u32,
    /// h·f_m, Hz.
    pub frequency_hz: f64,
    /// Sidebands by the rotation that modulates.
    pub sidebands: Vec<Sidebands>,
}

/// Sidebands h·f_m ± k·f_rot of one rotation.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Sidebands {
    /// `carrier`, `sun (relative)` or `planet (relative)`.
    pub rotation: String,
    /// h·f_m − f, h·f_m + f, h·f_m − 2f, … Hz (none when the member does not turn).
    pub frequencies_hz: Vec<f64>,
}

/// Torques, N·m (equilibrium and power balance, lossless).
#[derive(Debug, Serialize, JsonSchema)]
pub struct Torques {
    /// Carrier.
    pub carrier: f64,
    /// Sun.
    pub sun: f64,
    /// Ring.
    pub ring: f64,
}

/// Powers, W.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Powers {
    /// In.
    pub input: f64,
    /// Out (negative: delivered).
    pub output: f64,
}

/// Contact ratios.
#[derive(Debug, Serialize, JsonSchema)]
pub struct ContactRatios {
    /// Sun–planet.
    pub sun_planet: f64,
    /// Ring–planet.
    pub ring_planet: f64,
}

/// A gear's diameters, mm.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Diameters {
    /// Which gear.
    pub gear: String,
    /// Pitch.
    pub pitch: f64,
    /// Tip.
    pub tip: f64,
    /// Root.
    pub root: f64,
    /// Base.
    pub base: f64,
}

/// A table of measured operating points.
#[derive(Debug, Serialize, JsonSchema)]
pub struct OperatingPoint {
    /// Its caption.
    pub label: String,
    /// Which member's speed was measured.
    pub member: Member,
    /// The measured speeds, rpm.
    pub rpm: Vec<f64>,
    /// The carrier speeds they give, rpm.
    pub carrier_rpm: Vec<f64>,
    /// Mesh frequencies from eq. 6.1, Hz.
    pub mesh_frequency_hz: Vec<f64>,
    /// Mesh frequencies read off the spectra, Hz.
    pub measured_mesh_hz: Option<Vec<f64>>,
}

impl Spec {
    #[allow(clippy::too_many_lines)] // 124 lines: to be split (issue #34, item 7)
    fn solve(&self, ctx: &RunCtx) -> Result<Results> {
        let g = ctx.gear()?;
        let t = teeth(g).ok_or_else(|| crate::error::Error::Internal("no teeth".into()))?;
        let n = g.planet_count();
        let (fixed, input, rpm) = (self.fixed.value, self.input.member.value, self.input.rpm.value);
        let inconsistent = || crate::error::Error::Internal("inconsistent members".into());
        let sp = speeds(t, fixed, input, rpm).ok_or_else(inconsistent)?;
        let fm = mesh_hz(t, &sp);
        // The planets ride on the carrier: a fixed transducer sees them pass at N·|Ω_c| (none in a star
        // train); relative to the ring they pass at N·|Ω_r − Ω_c|.
        let fc = sp.carrier.abs() / 60.0;
        let fpp = n as f64 * fc;
        let fpp_ring = n as f64 * (sp.ring - sp.carrier).abs() / 60.0;
        let output = [Member::Carrier, Member::Sun, Member::Ring].into_iter().find(|m| *m != fixed && *m != input).ok_or_else(inconsistent)?;
        // A ratio to a member that does not turn does not exist: null in JSON, "—" in the report.
        let ratio = |a: f64, b: f64| (b != 0.0).then(|| a / b);
        let ratios = Ratios { input_to_output: ratio(sp.of(input), sp.of(output)), carrier_to_sun: ratio(sp.carrier, sp.sun), sun_to_carrier: ratio(sp.sun, sp.carrier), carrier_to_planet: ratio(sp.carrier, sp.planet), planet_to_carrier: ratio(sp.planet, sp.carrier) };

        // Tooth-count and assembly conditions, mesh phasing (section 6.5.6), for any planet angles.
        let angles = g.planet_angles_deg();
        let whole = |x: f64| (x - x.round()).abs() < 1e-9 * x.abs().max(1.0);
        // Planet n assembles at ψ_n when (Z_s + Z_r)·ψ_n/2π is whole; the planets mesh in phase when
        // Z_r·ψ_n/2π and Z_s·ψ_n/2π are whole for every n.
        let assembles: Vec<bool> = angles.iter().map(|a| whole((t.sun + t.ring) as f64 * a / 360.0)).collect();
        let sense = crate::model::excitation::MeshSense::from_speeds(sp.carrier, sp.sun, sp.ring);
        let phase = |k: usize, kind| crate::model::excitation::mesh_phase(g, kind, k, sense);
        let checks = Checks {
            ring_equals_sun_plus_two_planets: t.ring == t.sun + 2 * t.planet,
            equal_spacing_assembly: assembles.iter().all(|&b| b),
            planets_in_phase: angles.iter().all(|a| whole(t.ring as f64 * a / 360.0) && whole(t.sun as f64 * a / 360.0)),
            assembles,
            mesh_phase_ring: (1..=n).map(|k| phase(k, crate::model::excitation::MeshKind::RingPlanet)).collect(),
            mesh_phase_sun: (1..=n).map(|k| phase(k, crate::model::excitation::MeshKind::SunPlanet)).collect(),
            equally_spaced: matches!(g.planets, crate::model::Planets::Equal(_)),
            ring_mesh_sense: sense.ring,
            sun_mesh_sense: sense.sun,
        };

        // Sidebands.
        let h_max = self.mesh_harmonics.as_ref().map_or(3, |h| h.value).max(1);
        let k_max = self.sideband_orders.as_ref().map_or(3, |k| k.value);
        let f_sun_rel = (sp.sun - sp.carrier).abs() / 60.0;
        let f_pl_rel = sp.planet_relative().abs() / 60.0;
        let phasing_rules: Option<Vec<PhasingRule>> = (1..=h_max).map(|l| gear_phasing_rule(g, l)).collect();
        let sidebands = (1..=h_max)
            .map(|h| {
                let fh = h as f64 * fm;
                let sidebands = [("carrier", fc), ("sun (relative)", f_sun_rel), ("planet (relative)", f_pl_rel)]
                    .into_iter()
                    .map(|(name, f)| Sidebands {
                        rotation: name.into(),
                        // A member that does not turn modulates nothing: no sidebands (a star train's carrier).
                        frequencies_hz: if f > 0.0 { (1..=k_max).flat_map(|k| [fh - k as f64 * f, fh + k as f64 * f]).collect() } else { Vec::new() },
                    })
                    .collect();
                Harmonic { harmonic: h, frequency_hz: fh, sidebands }
            })
            .collect();

        // Torques and powers: lossless, equilibrium T_c + T_s + T_r = 0, power balance Σ T·Ω = 0.
        let (torques_nm, powers_w) = match &self.input_power_w {
            Some(p) => {
                let w = crate::num::rad_s;
                let t_in = p.value / w(sp.of(input));
                let t_out = -p.value / w(sp.of(output));
                let t_fix = -(t_in + t_out);
                let of = |m: Member| if m == input { t_in } else if m == output { t_out } else { t_fix };
                (Some(Torques { carrier: of(Member::Carrier), sun: of(Member::Sun), ring: of(Member::Ring) }), Some(Powers { input: p.value, output: -p.value }))
            }
            None => (None, None),
        };

        let mut r = Results {
            teeth: TeethResult { sun: t.sun, planet: t.planet, ring: t.ring },
            planets: n,
            planet_angles_deg: angles,
            fixed,
            input: InputResult { member: input, rpm },
            output,
            speeds_rpm: MemberSpeeds { carrier: sp.carrier, sun: sp.sun, ring: sp.ring, planet_absolute: sp.planet, planet_relative: sp.planet_relative() },
            ratios,
            mesh_frequency_hz: fm,
            planet_pass_frequency_hz: fpp,
            planet_pass_relative_to_ring_hz: fpp_ring,
            checks,
            sidebands,
            phasing_rules,
            sideband_orders: k_max,
            torques_nm,
            powers_w,
            module_mm: None,
            contact_ratio: None,
            diameters_mm: None,
            planet_centre_radius_mm: None,
            circular_pitch_mm: None,
            operating_points: Vec::new(),
            mesh_line: Vec::new(),
        };

        // Geometry and contact ratios.
        if let Some(m) = g.module_mm {
            let (a_s, a_r) = (g.alpha_sun_deg.to_radians(), g.alpha_ring_deg.to_radians());
            let d = |z: u32| m * z as f64;
            let dia = |gear: &str, pitch: f64, tip: f64, root: f64, base: f64| Diameters { gear: gear.into(), pitch, tip, root, base };
            r.diameters_mm = Some(vec![
                dia("Sun", d(t.sun), d(t.sun) + 2.0 * m, d(t.sun) - 2.5 * m, d(t.sun) * a_s.cos()),
                dia("Planet", d(t.planet), d(t.planet) + 2.0 * m, d(t.planet) - 2.5 * m, d(t.planet) * a_s.cos()),
                dia("Ring (internal)", d(t.ring), d(t.ring) - 2.0 * m, d(t.ring) + 2.5 * m, d(t.ring) * a_r.cos()),
            ]);
            let (cr_s, cr_r) = contact_ratios(t, m, g.alpha_sun_deg, g.alpha_ring_deg);
            r.module_mm = Some(m);
            r.contact_ratio = Some(ContactRatios { sun_planet: cr_s, ring_planet: cr_r });
            r.planet_centre_radius_mm = Some((d(t.sun) + d(t.planet)) / 2.0);
            r.circular_pitch_mm = Some(std::f64::consts::PI * m);
        }

        // Operating points (Tables 6-1…6-4): the carrier speed that gives the measured member speed, with
        // the same fixed member (tachometers read magnitudes: a measured planet speed is |Ω_p|).
        let unit = speeds(t, fixed, input, 1.0).ok_or_else(inconsistent)?;
        let mut cmax = 1.5 * sp.carrier.abs();
        for op in &self.operating_points {
            let per = unit.of(op.member.value);
            let at: Vec<Speeds> = op.rpm.value.iter().map(|&x| speeds(t, fixed, input, x / per.abs()).ok_or_else(inconsistent)).collect::<Result<_>>()?;
            if op.measured_mesh_hz.is_some() {
                cmax = at.iter().fold(cmax, |a, s| a.max(1.1 * s.carrier.abs()));
            }
            r.operating_points.push(OperatingPoint {
                label: op.label.clone(),
                member: op.member.value,
                rpm: op.rpm.value.clone(),
                carrier_rpm: at.iter().map(|s| s.carrier).collect(),
                mesh_frequency_hz: at.iter().map(|s| mesh_hz(t, s)).collect(),
                measured_mesh_hz: op.measured_mesh_hz.as_ref().map(|m| m.value.clone()),
            });
        }
        // Mesh frequency against carrier speed: eq. 6.1 as a line.
        r.mesh_line = (0..=50)
            .map(|i| {
                let c = cmax * i as f64 / 50.0;
                let s = speeds(t, fixed, input, c / unit.carrier.abs().max(1e-300)).ok_or_else(inconsistent)?;
                Ok([c, mesh_hz(t, &s)])
            })
            .collect::<Result<_>>()?;
        Ok(r)
    }
}

/// The text and tables of speeds, checks, phases, sidebands, torques, diameters, operating points and the
/// mesh-frequency figure.
#[allow(clippy::too_many_lines)] // 134 lines: to be split (issue #34, item 7)
pub fn present(r: &Results) -> Vec<Block> {
    let t = &r.teeth;
    let n = r.planets;
    let sp = &r.speeds_rpm;
    let (fixed, input, output) = (r.fixed, r.input.member, r.output);
    let shown = |v: Option<f64>, d: usize| v.map_or_else(|| "—".to_string(), |v| num::fixed(v, d));
    let ra = &r.ratios;
    let mut blocks = Vec::new();
    let kind = match fixed {
        Member::Ring => "planetary (ring fixed)",
        Member::Sun => "solar (sun fixed)",
        _ => "star (carrier fixed)",
    };
    blocks.push(Block::Text(format!(
        "A {kind} train with Z_sun = {}, Z_planet = {}, Z_ring = {} and {n} planets; the {} is driven at {} rpm and the {} is the output: input/output speed ratio {}. Speed ratios: carrier/sun = {}, sun/carrier = {}, carrier/planet = {} (planet/carrier = {}); — where the member divided by does not turn. Mesh frequency f_m = Z_ring·|Ω_r − Ω_c|/60 = {} Hz; planet-pass frequency at a fixed transducer N·|Ω_c|/60 = {} Hz (relative to the ring N·|Ω_r − Ω_c|/60 = {} Hz).",
        t.sun, t.planet, t.ring, input.name(), num::short(r.input.rpm), output.name(), shown(ra.input_to_output, 4),
        shown(ra.carrier_to_sun, 4), shown(ra.sun_to_carrier, 3), shown(ra.carrier_to_planet, 3), shown(ra.planet_to_carrier, 3),
        num::fixed(r.mesh_frequency_hz, 2), num::fixed(r.planet_pass_frequency_hz, 3), num::fixed(r.planet_pass_relative_to_ring_hz, 3)
    )));
    let speed_row = |name: &str, v: f64| vec![Cell::text(name), Cell::fixed(v, 3), Cell::fixed(v / 60.0, 4)];
    blocks.push(Block::Table(Table::new(
        "Speeds of the members (signed, counter-clockwise positive)",
        vec!["Member".into(), "Speed (rpm)".into(), "Rotation frequency (Hz)".into()],
        vec![
            speed_row("Carrier", sp.carrier),
            speed_row("Sun", sp.sun),
            speed_row("Ring", sp.ring),
            speed_row("Planet (absolute)", sp.planet_absolute),
            speed_row("Planet (relative to the carrier)", sp.planet_relative),
        ],
    )));
    let c = &r.checks;
    blocks.push(Block::Text(format!(
        "Checks: Z_ring = Z_sun + 2·Z_planet is {} ({} vs {}); planet n can be assembled at ψ_n when (Z_sun + Z_ring)·ψ_n/360° is whole: {}{}. The planets mesh {}.",
        if c.ring_equals_sun_plus_two_planets { "satisfied" } else { "NOT satisfied" }, t.ring, t.sun + 2 * t.planet,
        if c.equal_spacing_assembly { "yes for every planet".to_string() } else { format!("no for planet(s) {}", c.assembles.iter().enumerate().filter(|(_, b)| !**b).map(|(i, _)| (i + 1).to_string()).collect::<Vec<_>>().join(", ")) },
        if c.equally_spaced { format!(" (for {n} equally spaced planets: (Z_sun + Z_ring)/N = {}/{n} = {})", t.sun + t.ring, num::short((t.sun + t.ring) as f64 / n as f64)) } else { String::new() },
        if c.planets_in_phase { "in phase (Z_ring·ψ_n/360° and Z_sun·ψ_n/360° whole for every planet: all at the same point of the mesh cycle)" } else { "out of phase (sequentially phased): their mesh forces partly cancel" }
    )));
    blocks.push(Block::Table(Table::new(
        format!("Mesh phase of each planet: its lead over planet 1 as a fraction of a mesh cycle, for the directions the meshes turn here (ring meshes {} by Z_ring·ψ_n/360°, sun meshes {} by Z_sun·ψ_n/360°)", if c.ring_mesh_sense >= 0.0 { "lead" } else { "lag" }, if c.sun_mesh_sense >= 0.0 { "lead" } else { "lag" }),
        vec!["Planet".into(), Column::keyed("Angle (°)", "angle_deg"), Column::keyed("Ring–planet lead (cycles)", "ring_planet_lead_cycles"), Column::keyed("Sun–planet lead (cycles)", "sun_planet_lead_cycles"), "Assembles".into()],
        (0..n).map(|i| vec![Cell::int(i + 1), Cell::short(r.planet_angles_deg[i]), Cell::fixed(c.mesh_phase_ring[i], 3), Cell::fixed(c.mesh_phase_sun[i], 3), Cell::flag(c.assembles[i], "yes", "no")]).collect(),
    )));

    if let Some(rules) = &r.phasing_rules {
        let yes = |b: bool| Cell::flag(b, "excited", "—");
        blocks.push(Block::Table(Table::new(
            format!("Planet phasing: the mode families each mesh harmonic can excite ({n} equally spaced planets, Z_sun = {}; Parker 2000: rotational where l·Z_sun/N is whole, translational where (l·Z_sun ± 1)/N is, planet modes otherwise; the others get no modal force)", t.sun),
            vec![Column::keyed("Harmonic l", "harmonic"), Column::keyed("l·Z_sun mod N", "l_z_sun_mod_n"), Column::keyed("Rotational", "rotational"), Column::keyed("Translational", "translational"), Column::keyed("Planet", "planet")],
            rules.iter().map(|p| vec![Cell::int(p.harmonic as usize), Cell::int(((p.harmonic as u64 * t.sun as u64) % n as u64) as usize), yes(p.rotational), yes(p.translational), yes(p.planet)]).collect(),
        )));
    }

    // Sidebands: one row per harmonic on the page; one row per sideband as data.
    let k_max = r.sideband_orders;
    let mut rows = Vec::new();
    let mut tidy = Vec::new();
    for h in &r.sidebands {
        let mut row = vec![Cell::int(h.harmonic as usize), Cell::fixed(h.frequency_hz, 2)];
        for sb in &h.sidebands {
            row.push(if sb.frequencies_hz.is_empty() { Cell::missing("—") } else { Cell::text(sb.frequencies_hz.iter().map(|x| num::fixed(*x, 1)).collect::<Vec<_>>().join(", ")) });
            for (j, f) in sb.frequencies_hz.iter().enumerate() {
                let k = j / 2 + 1;
                tidy.push(vec![Datum::Num(h.harmonic as f64), Datum::Num(h.frequency_hz), Datum::Text(sb.rotation.clone()), Datum::Num(if j % 2 == 0 { -(k as f64) } else { k as f64 }), Datum::Num(*f)]);
            }
        }
        rows.push(row);
    }
    blocks.push(Block::Table(
        Table::new(
            format!("Mesh harmonics h·f_m and their sidebands h·f_m ± k·f_rot, k = 1…{k_max} (the carrier, which carries the planets, at its absolute rotation — none when it is fixed; sun and planet relative to the carrier; multiples of N·f_carrier are planet-pass sidebands)"),
            vec!["h".into(), "h·f_m (Hz)".into(), "± k·f_carrier (Hz)".into(), "± k·f_sun,rel (Hz)".into(), "± k·f_planet,rel (Hz)".into()],
            rows,
        )
        .with_tidy(Tidy { columns: ["harmonic", "harmonic_hz", "rotation", "order", "sideband_hz"].map(String::from).to_vec(), rows: tidy }),
    ));

    if let (Some(tq), Some(p)) = (&r.torques_nm, &r.powers_w) {
        let of = |m: Member| match m {
            Member::Carrier => tq.carrier,
            Member::Sun => tq.sun,
            _ => tq.ring,
        };
        blocks.push(Block::Table(Table::new(
            format!("Torques for {} W input (lossless; eq. 4.5 for the input; the thesis's eq. 4.7, T_c = −T_s, would break the power balance)", num::short(p.input)),
            vec!["Member".into(), "Role".into(), Column::keyed("Torque (N·m)", "torque_n_m"), "Power (W)".into()],
            vec![
                vec![Cell::text(input.name()), Cell::text("input"), Cell::sig(of(input), 5), Cell::short(p.input)],
                vec![Cell::text(output.name()), Cell::text("output"), Cell::sig(of(output), 5), Cell::short(p.output)],
                vec![Cell::text(fixed.name()), Cell::text("reaction (fixed)"), Cell::sig(of(fixed), 5), Cell::short(0.0)],
            ],
        )));
    }

    if let (Some(m), Some(geo), Some(cr), Some(centre)) = (r.module_mm, &r.diameters_mm, &r.contact_ratio, r.planet_centre_radius_mm) {
        blocks.push(Block::Table(Table::new(
            format!("Diameters for module {} mm, standard full-depth teeth (addendum m, dedendum 1.25m; cf. Tables 4-1 and 4-2)", num::short(m)),
            vec!["Gear".into(), "Pitch (mm)".into(), "Tip (mm)".into(), "Root (mm)".into(), "Base (mm)".into()],
            geo.iter().map(|d| vec![Cell::text(d.gear.clone()), Cell::fixed(d.pitch, 2), Cell::fixed(d.tip, 2), Cell::fixed(d.root, 3), Cell::fixed(d.base, 2)]).collect(),
        )));
        blocks.push(Block::Text(format!(
            "Tooth thickness πm/2 = {} mm, tooth depth 2.25m = {} mm, planet centre circle diameter D_s + D_p = {} mm (Table 4-2's c). Contact ratios (path of contact ÷ base pitch πm·cos α): sun–planet {}, ring–planet {}.{}",
            num::fixed(std::f64::consts::PI * m / 2.0, 3),
            num::fixed(2.25 * m, 3),
            num::fixed(2.0 * centre, 1),
            num::fixed(cr.sun_planet, 3),
            num::fixed(cr.ring_planet, 3),
            // The thesis's own rig (Table 4-3's teeth): say why its printed contact ratios differ.
            if (r.teeth.sun, r.teeth.planet, r.teeth.ring) == (95, 45, 185) {
                " The thesis's section 4.3.4 prints 3.125 and 3.29 for these gears: its lengths of path are computed with diameters where radii belong and divided by πM instead of the base pitch; those values are impossible for standard 20° teeth, which have contact ratios below 2."
            } else {
                ""
            }
        )));
    }

    let mut series = vec![crate::plot::Series { name: "eq. 6.1: Z_ring·|Ω_r − Ω_c|/60".into(), colour: 0, points: r.mesh_line.iter().map(|p| (p[0], p[1])).collect(), style: crate::plot::Style::Line }];
    for (k, op) in r.operating_points.iter().enumerate() {
        let mut rows = Vec::new();
        for i in 0..op.rpm.len() {
            let f = op.mesh_frequency_hz[i];
            let mut row = vec![Cell::short(op.rpm[i]), Cell::fixed(op.carrier_rpm[i], 2), Cell::fixed(f, 2)];
            if let Some(mm) = &op.measured_mesh_hz {
                row.push(Cell::short(mm[i]));
                row.push(Cell::fixed(100.0 * (mm[i] - f) / f, 2));
            }
            rows.push(row);
        }
        let mut columns = vec![Column::keyed(format!("{} speed (rpm)", op.member.name()), "measured_speed_rpm"), "Carrier speed (rpm)".into(), Column::keyed("Mesh frequency from eq. 6.1 (Hz)", "mesh_frequency_hz")];
        if let Some(mm) = &op.measured_mesh_hz {
            columns.push(Column::keyed("Measured (Hz)", "measured_mesh_hz"));
            columns.push("Difference (%)".into());
            // Measured points against the carrier speed they give.
            series.push(crate::plot::Series { name: format!("measured, {}", op.label), colour: k + 1, points: op.carrier_rpm.iter().copied().zip(mm.iter().copied()).collect(), style: crate::plot::Style::Points });
        }
        blocks.push(Block::Table(Table::new(format!("{}: mesh frequencies from the measured speeds", op.label), columns, rows)));
    }
    blocks.push(Block::Figures {
        caption: "Mesh frequency against carrier speed: eq. 6.1 and the frequencies read off the measured spectra".into(),
        plots: vec![crate::plot::Plot::Xy(crate::plot::XyPlot::new("Mesh frequency against carrier speed", "Carrier speed (rpm)", "Mesh frequency (Hz)", series))],
    });
    blocks
}
