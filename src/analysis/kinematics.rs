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

use super::{Analysis, Block, Output, RunCtx, Table};
use crate::error::Result;
use crate::model::{GearParams, Teeth};
use crate::num;
use crate::spec::{CheckCtx, S};
use serde::Deserialize;
use serde_json::json;

/// A member of the gear train.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Member {
    /// Carrier.
    Carrier,
    /// Sun.
    Sun,
    /// Ring.
    Ring,
    /// A planet (absolute speed); only as an operating-point reading.
    Planet,
}

impl Member {
    /// The spec word.
    pub fn name(self) -> &'static str {
        match self {
            Member::Carrier => "carrier",
            Member::Sun => "sun",
            Member::Ring => "ring",
            Member::Planet => "planet",
        }
    }
}

/// `input: {member, rpm}`.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InputSpec {
    /// The driven member.
    pub member: S<Member>,
    /// Its speed, rpm.
    pub rpm: S<f64>,
}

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

/// Speeds (rpm) of every member.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Speeds {
    /// Carrier.
    pub carrier: f64,
    /// Sun.
    pub sun: f64,
    /// Ring.
    pub ring: f64,
    /// Planet, absolute.
    pub planet: f64,
}

impl Speeds {
    /// The speed of one member (planet: absolute).
    pub fn of(&self, m: Member) -> f64 {
        match m {
            Member::Carrier => self.carrier,
            Member::Sun => self.sun,
            Member::Ring => self.ring,
            Member::Planet => self.planet,
        }
    }

    /// Planet spin relative to the carrier.
    pub fn planet_relative(&self) -> f64 {
        self.planet - self.carrier
    }
}

/// Solves Willis' equation Z_s(Ω_s − Ω_c) = −Z_r(Ω_r − Ω_c) for the member that is neither fixed nor
/// driven; the planet follows from Z_p(Ω_p − Ω_c) = Z_r(Ω_r − Ω_c).
pub fn speeds(t: Teeth, fixed: Member, input: Member, rpm: f64) -> Option<Speeds> {
    let (zs, zr) = (t.sun as f64, t.ring as f64);
    let (mut c, mut s, mut r) = (None, None, None);
    for (m, v) in [(fixed, 0.0), (input, rpm)] {
        match m {
            Member::Carrier => c = Some(v),
            Member::Sun => s = Some(v),
            Member::Ring => r = Some(v),
            Member::Planet => return None,
        }
    }
    let (c, s, r) = match (c, s, r) {
        (Some(c), Some(s), None) => (c, s, c - zs * (s - c) / zr),
        (Some(c), None, Some(r)) => (c, c - zr * (r - c) / zs, r),
        (None, Some(s), Some(r)) => ((zs * s + zr * r) / (zs + zr), s, r),
        _ => return None,
    };
    let p = c + zr * (r - c) / t.planet as f64;
    Some(Speeds { carrier: c, sun: s, ring: r, planet: p })
}

/// Mesh frequency Z_r·|Ω_r − Ω_c|/60 in Hz (eqs. 4.4, 6.1).
pub fn mesh_hz(t: Teeth, s: &Speeds) -> f64 {
    t.ring as f64 * (s.ring - s.carrier).abs() / 60.0
}

/// Textbook transverse contact ratios (sun–planet, ring–planet) for standard full-depth teeth
/// (addendum = m): path of contact over the base pitch πm·cos α; the ring's tip circle is D_r − 2m.
pub fn contact_ratios(t: Teeth, m: f64, alpha_sun_deg: f64, alpha_ring_deg: f64) -> (f64, f64) {
    let (rs, rp, rr) = (m * t.sun as f64 / 2.0, m * t.planet as f64 / 2.0, m * t.ring as f64 / 2.0);
    let path_ext = |r1: f64, r2: f64, a: f64| {
        ((r1 + m).powi(2) - (r1 * a.cos()).powi(2)).sqrt() + ((r2 + m).powi(2) - (r2 * a.cos()).powi(2)).sqrt() - (r1 + r2) * a.sin()
    };
    let (a_s, a_r) = (alpha_sun_deg.to_radians(), alpha_ring_deg.to_radians());
    let sun = path_ext(rs, rp, a_s) / (std::f64::consts::PI * m * a_s.cos());
    let ring_path = ((rp + m).powi(2) - (rp * a_r.cos()).powi(2)).sqrt() - ((rr - m).powi(2) - (rr * a_r.cos()).powi(2)).sqrt() + (rr - rp) * a_r.sin();
    let ring = ring_path / (std::f64::consts::PI * m * a_r.cos());
    (sun, ring)
}

fn teeth(g: &GearParams) -> Option<Teeth> {
    g.teeth
}

impl Analysis for Spec {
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

    fn run(&self, ctx: &RunCtx) -> Result<Output> {
        let g = ctx.gear()?;
        let t = teeth(g).ok_or_else(|| crate::error::Error::Numerical("no teeth".into()))?;
        let n = g.planet_count();
        let (fixed, input, rpm) = (self.fixed.value, self.input.member.value, self.input.rpm.value);
        let sp = speeds(t, fixed, input, rpm).ok_or_else(|| crate::error::Error::Numerical("inconsistent members".into()))?;
        let fm = mesh_hz(t, &sp);
        // The planets ride on the carrier: a fixed transducer sees them pass at N·|Ω_c| (none in a star
        // train); relative to the ring they pass at N·|Ω_r − Ω_c|.
        let fc = sp.carrier.abs() / 60.0;
        let fpp = n as f64 * fc;
        let fpp_ring = n as f64 * (sp.ring - sp.carrier).abs() / 60.0;
        let output = [Member::Carrier, Member::Sun, Member::Ring].into_iter().find(|m| *m != fixed && *m != input).expect("three members");
        let mut data = serde_json::Map::new();
        data.insert("fixed".into(), json!(fixed.name()));
        data.insert("input".into(), json!({"member": input.name(), "rpm": rpm}));
        data.insert("output".into(), json!(output.name()));
        data.insert("speeds_rpm".into(), json!({"carrier": sp.carrier, "sun": sp.sun, "ring": sp.ring, "planet_absolute": sp.planet, "planet_relative": sp.planet_relative()}));
        // A ratio to a member that does not turn does not exist: null in JSON, "—" in the report.
        let ratio = |a: f64, b: f64| (b != 0.0).then(|| a / b);
        let shown = |r: Option<f64>, d: usize| r.map_or_else(|| "—".to_string(), |v| num::fixed(v, d));
        let io = ratio(sp.of(input), sp.of(output));
        data.insert("ratios".into(), json!({"input_to_output": io, "carrier_to_sun": ratio(sp.carrier, sp.sun), "sun_to_carrier": ratio(sp.sun, sp.carrier), "carrier_to_planet": ratio(sp.carrier, sp.planet), "planet_to_carrier": ratio(sp.planet, sp.carrier)}));
        data.insert("mesh_frequency_hz".into(), json!(fm));
        data.insert("planet_pass_frequency_hz".into(), json!(fpp));
        data.insert("planet_pass_relative_to_ring_hz".into(), json!(fpp_ring));
        let mut blocks = Vec::new();
        let speed_rows = vec![
            vec!["Carrier".into(), num::fixed(sp.carrier, 3), num::fixed(sp.carrier / 60.0, 4)],
            vec!["Sun".into(), num::fixed(sp.sun, 3), num::fixed(sp.sun / 60.0, 4)],
            vec!["Ring".into(), num::fixed(sp.ring, 3), num::fixed(sp.ring / 60.0, 4)],
            vec!["Planet (absolute)".into(), num::fixed(sp.planet, 3), num::fixed(sp.planet / 60.0, 4)],
            vec!["Planet (relative to the carrier)".into(), num::fixed(sp.planet_relative(), 3), num::fixed(sp.planet_relative() / 60.0, 4)],
        ];
        let kind = match fixed {
            Member::Ring => "planetary (ring fixed)",
            Member::Sun => "solar (sun fixed)",
            _ => "star (carrier fixed)",
        };
        blocks.push(Block::Text(format!(
            "A {kind} train with Z_sun = {}, Z_planet = {}, Z_ring = {} and {n} planets; the {} is driven at {} rpm and the {} is the output: input/output speed ratio {}. Speed ratios: carrier/sun = {}, sun/carrier = {}, carrier/planet = {} (planet/carrier = {}); — where the member divided by does not turn. Mesh frequency f_m = Z_ring·|Ω_r − Ω_c|/60 = {} Hz; planet-pass frequency at a fixed transducer N·|Ω_c|/60 = {} Hz (relative to the ring N·|Ω_r − Ω_c|/60 = {} Hz).",
            t.sun, t.planet, t.ring, input.name(), num::short(rpm), output.name(), shown(io, 4),
            shown(ratio(sp.carrier, sp.sun), 4), shown(ratio(sp.sun, sp.carrier), 3), shown(ratio(sp.carrier, sp.planet), 3), shown(ratio(sp.planet, sp.carrier), 3),
            num::fixed(fm, 2), num::fixed(fpp, 3), num::fixed(fpp_ring, 3)
        )));
        blocks.push(Block::Table(Table { caption: "Speeds of the members (signed, counter-clockwise positive)".into(), columns: vec!["Member".into(), "Speed (rpm)".into(), "Rotation frequency (Hz)".into()], rows: speed_rows }));

        // Tooth-count and assembly conditions, mesh phasing (section 6.5.6), for any planet angles.
        let ok_teeth = t.ring == t.sun + 2 * t.planet;
        let angles = g.planet_angles_deg();
        let whole = |x: f64| (x - x.round()).abs() < 1e-9 * x.abs().max(1.0);
        // Planet n assembles at ψ_n when (Z_s + Z_r)·ψ_n/2π is whole; the planets mesh in phase when
        // Z_r·ψ_n/2π and Z_s·ψ_n/2π are whole for every n.
        let assembles: Vec<bool> = angles.iter().map(|a| whole((t.sun + t.ring) as f64 * a / 360.0)).collect();
        let assembly = assembles.iter().all(|&b| b);
        let in_phase = angles.iter().all(|a| whole(t.ring as f64 * a / 360.0) && whole(t.sun as f64 * a / 360.0));
        let sense = crate::model::excitation::MeshSense::from_speeds(sp.carrier, sp.sun, sp.ring);
        let phases: Vec<(f64, f64)> = (1..=n)
            .map(|k| {
                (
                    crate::model::excitation::mesh_phase(g, crate::model::excitation::MeshKind::RingPlanet, k, sense),
                    crate::model::excitation::mesh_phase(g, crate::model::excitation::MeshKind::SunPlanet, k, sense),
                )
            })
            .collect();
        let equal = matches!(g.planets, crate::model::Planets::Equal(_));
        blocks.push(Block::Text(format!(
            "Checks: Z_ring = Z_sun + 2·Z_planet is {} ({} vs {}); planet n can be assembled at ψ_n when (Z_sun + Z_ring)·ψ_n/360° is whole: {}{}. The planets mesh {}.",
            if ok_teeth { "satisfied" } else { "NOT satisfied" }, t.ring, t.sun + 2 * t.planet,
            if assembly { "yes for every planet".to_string() } else { format!("no for planet(s) {}", assembles.iter().enumerate().filter(|(_, b)| !**b).map(|(i, _)| (i + 1).to_string()).collect::<Vec<_>>().join(", ")) },
            if equal { format!(" (for {n} equally spaced planets: (Z_sun + Z_ring)/N = {}/{n} = {})", t.sun + t.ring, num::short((t.sun + t.ring) as f64 / n as f64)) } else { String::new() },
            if in_phase { "in phase (Z_ring·ψ_n/360° and Z_sun·ψ_n/360° whole for every planet: all at the same point of the mesh cycle)" } else { "out of phase (sequentially phased): their mesh forces partly cancel" }
        )));
        blocks.push(Block::Table(Table {
            caption: format!("Mesh phase of each planet: its lead over planet 1 as a fraction of a mesh cycle, for the directions the meshes turn here (ring meshes {} by Z_ring·ψ_n/360°, sun meshes {} by Z_sun·ψ_n/360°)", if sense.ring >= 0.0 { "lead" } else { "lag" }, if sense.sun >= 0.0 { "lead" } else { "lag" }),
            columns: vec!["Planet".into(), "Angle (°)".into(), "Ring–planet lead (cycles)".into(), "Sun–planet lead (cycles)".into(), "Assembles".into()],
            rows: phases.iter().enumerate().map(|(i, (r, s))| vec![(i + 1).to_string(), num::short(angles[i]), num::fixed(*r, 3), num::fixed(*s, 3), if assembles[i] { "yes".into() } else { "no".into() }]).collect(),
        }));
        data.insert("checks".into(), json!({"ring_equals_sun_plus_two_planets": ok_teeth, "equal_spacing_assembly": assembly, "assembles": assembles, "planets_in_phase": in_phase, "mesh_phase_ring": phases.iter().map(|p| p.0).collect::<Vec<_>>(), "mesh_phase_sun": phases.iter().map(|p| p.1).collect::<Vec<_>>()}));

        // Sidebands.
        let h_max = self.mesh_harmonics.as_ref().map_or(3, |h| h.value).max(1);
        let k_max = self.sideband_orders.as_ref().map_or(3, |k| k.value);
        let f_sun_rel = (sp.sun - sp.carrier).abs() / 60.0;
        let f_pl_rel = sp.planet_relative().abs() / 60.0;
        let mut sb_rows = Vec::new();
        let mut sb_json = Vec::new();
        for h in 1..=h_max {
            let fh = h as f64 * fm;
            let mut row = vec![h.to_string(), num::fixed(fh, 2)];
            let mut lists = Vec::new();
            for (name, f) in [("carrier", fc), ("sun (relative)", f_sun_rel), ("planet (relative)", f_pl_rel)] {
                // A member that does not turn modulates nothing: no sidebands (a star train's carrier).
                let v: Vec<f64> = if f > 0.0 { (1..=k_max).flat_map(|k| [fh - k as f64 * f, fh + k as f64 * f]).collect() } else { Vec::new() };
                row.push(if v.is_empty() { "—".into() } else { v.iter().map(|x| num::fixed(*x, 1)).collect::<Vec<_>>().join(", ") });
                lists.push(json!({"rotation": name, "frequencies_hz": v}));
            }
            sb_rows.push(row);
            sb_json.push(json!({"harmonic": h, "frequency_hz": fh, "sidebands": lists}));
        }
        data.insert("sidebands".into(), json!(sb_json));
        blocks.push(Block::Table(Table {
            caption: format!("Mesh harmonics h·f_m and their sidebands h·f_m ± k·f_rot, k = 1…{k_max} (the carrier, which carries the planets, at its absolute rotation — none when it is fixed; sun and planet relative to the carrier; multiples of N·f_carrier are planet-pass sidebands)"),
            columns: vec!["h".into(), "h·f_m (Hz)".into(), "± k·f_carrier (Hz)".into(), "± k·f_sun,rel (Hz)".into(), "± k·f_planet,rel (Hz)".into()],
            rows: sb_rows,
        }));

        // Torques and powers: lossless, equilibrium T_c + T_s + T_r = 0, power balance Σ T·Ω = 0.
        if let Some(p) = &self.input_power_w {
            let w = crate::num::rad_s;
            let t_in = p.value / w(sp.of(input));
            let t_out = -p.value / w(sp.of(output));
            let t_fix = -(t_in + t_out);
            data.insert("torques_nm".into(), json!({input.name(): t_in, output.name(): t_out, fixed.name(): t_fix}));
            data.insert("powers_w".into(), json!({"input": p.value, "output": -p.value}));
            blocks.push(Block::Table(Table {
                caption: format!("Torques for {} W input (lossless; eq. 4.5 for the input; the thesis's eq. 4.7, T_c = −T_s, would break the power balance)", num::short(p.value)),
                columns: vec!["Member".into(), "Role".into(), "Torque (N·m)".into(), "Power (W)".into()],
                rows: vec![
                    vec![input.name().into(), "input".into(), num::sig(t_in, 5), num::short(p.value)],
                    vec![output.name().into(), "output".into(), num::sig(t_out, 5), num::short(-p.value)],
                    vec![fixed.name().into(), "reaction (fixed)".into(), num::sig(t_fix, 5), "0".into()],
                ],
            }));
        }

        // Geometry and contact ratios.
        if let Some(m) = g.module_mm {
            let (a_s, a_r) = (g.alpha_sun_deg.to_radians(), g.alpha_ring_deg.to_radians());
            let d = |z: u32| m * z as f64;
            let geo = [
                ("Sun", d(t.sun), d(t.sun) + 2.0 * m, d(t.sun) - 2.5 * m, d(t.sun) * a_s.cos()),
                ("Planet", d(t.planet), d(t.planet) + 2.0 * m, d(t.planet) - 2.5 * m, d(t.planet) * a_s.cos()),
                ("Ring (internal)", d(t.ring), d(t.ring) - 2.0 * m, d(t.ring) + 2.5 * m, d(t.ring) * a_r.cos()),
            ];
            let (cr_s, cr_r) = contact_ratios(t, m, g.alpha_sun_deg, g.alpha_ring_deg);
            data.insert("contact_ratio".into(), json!({"sun_planet": cr_s, "ring_planet": cr_r}));
            data.insert("diameters_mm".into(), json!(geo.iter().map(|(n, p, a, r, b)| json!({"gear": n, "pitch": p, "tip": a, "root": r, "base": b})).collect::<Vec<_>>()));
            let centre = (d(t.sun) + d(t.planet)) / 2.0;
            data.insert("planet_centre_radius_mm".into(), json!(centre));
            data.insert("circular_pitch_mm".into(), json!(std::f64::consts::PI * m));
            blocks.push(Block::Table(Table {
                caption: format!("Diameters for module {} mm, standard full-depth teeth (addendum m, dedendum 1.25m; cf. Tables 4-1 and 4-2)", num::short(m)),
                columns: vec!["Gear".into(), "Pitch (mm)".into(), "Tip (mm)".into(), "Root (mm)".into(), "Base (mm)".into()],
                rows: geo.iter().map(|(n, p, a, r, b)| vec![n.to_string(), num::fixed(*p, 2), num::fixed(*a, 2), num::fixed(*r, 3), num::fixed(*b, 2)]).collect(),
            }));
            blocks.push(Block::Text(format!(
                "Tooth thickness πm/2 = {} mm, tooth depth 2.25m = {} mm, planet centre circle diameter D_s + D_p = {} mm (Table 4-2's c). Contact ratios (path of contact ÷ base pitch πm·cos α): sun–planet {}, ring–planet {}. The thesis's section 4.3.4 prints 3.125 and 3.29: its lengths of path are computed with diameters where radii belong and divided by πM instead of the base pitch; those values are impossible for standard 20° teeth, which have contact ratios below 2.",
                num::fixed(std::f64::consts::PI * m / 2.0, 3), num::fixed(2.25 * m, 3), num::fixed(2.0 * centre, 1), num::fixed(cr_s, 3), num::fixed(cr_r, 3)
            )));
        }

        // Operating points (Tables 6-1…6-4).
        let mut op_json = Vec::new();
        for op in &self.operating_points {
            let mut rows = Vec::new();
            let mut preds = Vec::new();
            for (i, &r) in op.rpm.value.iter().enumerate() {
                // The carrier speed that gives the measured member speed, with the same fixed member.
                let unit = speeds(t, fixed, input, 1.0).expect("checked");
                let per = unit.of(op.member.value);
                // Tachometers read magnitudes: a measured planet speed is |Ω_p|.
                let s = speeds(t, fixed, input, r / per.abs()).expect("checked");
                let f = mesh_hz(t, &s);
                preds.push(f);
                let mut row = vec![num::short(r), num::fixed(s.carrier, 2), num::fixed(f, 2)];
                if let Some(mm) = &op.measured_mesh_hz {
                    let meas = mm.value[i];
                    row.push(num::short(meas));
                    row.push(num::fixed(100.0 * (meas - f) / f, 2));
                }
                rows.push(row);
            }
            let mut columns = vec![format!("{} speed (rpm)", op.member.value.name()), "Carrier speed (rpm)".into(), "Mesh frequency from eq. 6.1 (Hz)".into()];
            if op.measured_mesh_hz.is_some() {
                columns.push("Measured (Hz)".into());
                columns.push("Difference (%)".into());
            }
            op_json.push(json!({"label": op.label, "member": op.member.value.name(), "rpm": op.rpm.value, "mesh_frequency_hz": preds, "measured_mesh_hz": op.measured_mesh_hz.as_ref().map(|m| m.value.clone())}));
            blocks.push(Block::Table(Table { caption: format!("{}: mesh frequencies from the measured speeds", op.label), columns, rows }));
        }
        data.insert("operating_points".into(), json!(op_json));
        // Mesh frequency against carrier speed: eq. 6.1 as a line, the measured points of each table.
        let mut series = Vec::new();
        let unit = speeds(t, fixed, input, 1.0).expect("checked");
        let mut cmax = 1.5 * sp.carrier.abs();
        for (k, op) in self.operating_points.iter().enumerate() {
            let per = unit.of(op.member.value);
            if let Some(mm) = &op.measured_mesh_hz {
                let pts: Vec<(f64, f64)> = op.rpm.value.iter().zip(&mm.value).map(|(r, f)| ((r / per.abs()) * unit.carrier.signum(), *f)).collect();
                cmax = pts.iter().fold(cmax, |a, p| a.max(1.1 * p.0.abs()));
                series.push(crate::plot::Series { name: format!("measured, {}", op.label), colour: k + 1, points: pts, style: crate::plot::Style::Points });
            }
        }
        let line: Vec<(f64, f64)> = (0..=50).map(|i| {
            let c = cmax * i as f64 / 50.0;
            let s = speeds(t, fixed, input, c / unit.carrier.abs().max(1e-300)).expect("checked");
            (c, mesh_hz(t, &s))
        }).collect();
        series.insert(0, crate::plot::Series { name: "eq. 6.1: Z_ring·|Ω_r − Ω_c|/60".into(), colour: 0, points: line, style: crate::plot::Style::Line });
        blocks.push(Block::Figures {
            caption: "Mesh frequency against carrier speed: eq. 6.1 and the frequencies read off the measured spectra".into(),
            plots: vec![crate::plot::Plot::Xy(crate::plot::XyPlot::new("Mesh frequency against carrier speed", "Carrier speed (rpm)", "Mesh frequency (Hz)", series))],
        });
        Ok(Output { data, blocks })
    }
}
