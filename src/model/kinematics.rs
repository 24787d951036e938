//! Gear kinematics shared by every analysis: the speeds of the members (Willis' equation), the mesh
//! frequency (the one function for it), contact ratios and Parker's planet-phasing rule.

use super::{GearParams, Teeth};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A member of the gear train.
#[derive(Debug, Clone, Copy, Deserialize, Serialize, PartialEq, Eq, schemars::JsonSchema)]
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
///
/// A stepped planet (Z_p1 meshing with the sun, Z_p2 with the ring, on one shaft) turns relative to the
/// carrier at Ω_p − Ω_c = −(Z_s/Z_p1)(Ω_s − Ω_c) = (Z_r/Z_p2)(Ω_r − Ω_c), so Willis' equation holds with
/// the ring's teeth taken as Z_r·Z_p1/Z_p2: Z_s(Ω_s − Ω_c) = −Z_r(Z_p1/Z_p2)(Ω_r − Ω_c).
pub fn speeds(t: Teeth, fixed: Member, input: Member, rpm: f64) -> Option<Speeds> {
    let zs = t.sun as f64;
    let zr = t.ring as f64 * t.planet as f64 / t.planet_ring_side() as f64;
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
    let p = c + t.ring as f64 * (r - c) / t.planet_ring_side() as f64;
    Some(Speeds { carrier: c, sun: s, ring: r, planet: p })
}

/// Mesh frequency Z_r·|Ω_r − Ω_c|/60 in Hz (eqs. 4.4, 6.1).
pub fn mesh_hz(t: Teeth, s: &Speeds) -> f64 {
    mesh_frequency_hz(t.ring, s.ring - s.carrier)
}

/// The mesh frequency in Hz of a ring of `ring_teeth` turning at `ring_rpm_relative` to the carrier,
/// Z_r·|Ω_r − Ω_c|/60: the one formula of it (with the ring fixed, Ω_r − Ω_c is minus the carrier speed).
pub fn mesh_frequency_hz(ring_teeth: u32, ring_rpm_relative: f64) -> f64 {
    ring_teeth as f64 * ring_rpm_relative.abs() / 60.0
}

/// Textbook transverse contact ratios (sun–planet, ring–planet) for standard full-depth teeth
/// (addendum = m): path of contact over the base pitch πm·cos α; the ring's tip circle is D_r − 2m.
pub fn contact_ratios(t: Teeth, m: f64, alpha_sun_deg: f64, alpha_ring_deg: f64) -> (f64, f64) {
    let (rs, rp, rr) = (m * t.sun as f64 / 2.0, m * t.planet as f64 / 2.0, m * t.ring as f64 / 2.0);
    let path_ext = |r1: f64, r2: f64, a: f64| {
        ((r1 + m).powi(2) - (r1 * a.cos()).powi(2)).sqrt() + ((r2 + m).powi(2) - (r2 * a.cos()).powi(2)).sqrt()
            - (r1 + r2) * a.sin()
    };
    let (a_s, a_r) = (alpha_sun_deg.to_radians(), alpha_ring_deg.to_radians());
    let sun = path_ext(rs, rp, a_s) / (std::f64::consts::PI * m * a_s.cos());
    let ring_path = ((rp + m).powi(2) - (rp * a_r.cos()).powi(2)).sqrt()
        - ((rr - m).powi(2) - (rr * a_r.cos()).powi(2)).sqrt()
        + (rr - rp) * a_r.sin();
    let ring = ring_path / (std::f64::consts::PI * m * a_r.cos());
    (sun, ring)
}

/// Which mode families a mesh harmonic can excite.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, JsonSchema)]
pub struct PhasingRule {
    /// The mesh harmonic l.
    pub harmonic: u32,
    /// Rotational modes (l·Z_s/N whole).
    pub rotational: bool,
    /// Translational modes ((l·Z_s ± 1)/N whole).
    pub translational: bool,
    /// Planet modes (neither; they exist for N ≥ 4).
    pub planet: bool,
}

/// Parker's planet-phasing rule ("A physical explanation for the effectiveness of planet phasing to
/// suppress planetary gear vibration", J. Sound Vib. 236, 2000) for N equally spaced planets and Z_s sun
/// teeth: the l-th mesh harmonic of the sun and ring mesh forces excites only rotational modes where
/// l·Z_s/N is whole, only translational modes where (l·Z_s ± 1)/N is, and only planet modes otherwise;
/// the other families get no modal force at all.
pub fn phasing_rule(harmonic: u32, sun_teeth: u32, planets: usize) -> PhasingRule {
    let n = planets as u64;
    let r = (harmonic as u64 * sun_teeth as u64) % n;
    let rotational = r == 0;
    let translational = n > 1 && (r == 1 || r == n - 1);
    PhasingRule { harmonic, rotational, translational, planet: !rotational && !translational }
}

/// [`phasing_rule`] for the gear's mesh harmonic `harmonic`, where the rule applies: teeth known, planets
/// equally spaced and able to assemble so ((Z_s + Z_r)/N whole).
pub fn gear_phasing_rule(g: &GearParams, harmonic: u32) -> Option<PhasingRule> {
    let (Some(t), super::Planets::Equal(n)) = (g.teeth, &g.planets) else { return None };
    (*n > 0 && ((t.sun + t.ring) as usize).is_multiple_of(*n)).then(|| phasing_rule(harmonic, t.sun, *n))
}

impl PhasingRule {
    /// Whether the harmonic can excite modes of this family (a mixed mode, of unequally spaced planets, can
    /// be excited by any).
    pub fn excites(&self, kind: super::modes::ModeType) -> bool {
        use super::modes::ModeType;
        match kind {
            ModeType::Rotational => self.rotational,
            ModeType::Translational => self.translational,
            ModeType::Planet => self.planet,
            ModeType::Mixed => true,
        }
    }
}

/// The textbook contact ratios (sun–planet, ring–planet) of a gear with teeth and a module (standard
/// full-depth teeth); `None` without them.
pub(crate) fn gear_contact_ratios(g: &GearParams) -> Option<(f64, f64)> {
    match (g.teeth, g.module_mm) {
        (Some(t), Some(m)) => Some(contact_ratios(t, m, g.alpha_sun_deg, g.alpha_ring_deg)),
        _ => None,
    }
}

/// A characteristic frequency of a planetary gear with the ring fixed, at a fixed sensor.
#[derive(Debug, Clone, PartialEq, Serialize, JsonSchema)]
pub struct FaultFrequency {
    /// What it is.
    pub name: String,
    /// Its symbol on the figures.
    pub symbol: String,
    /// Hz.
    pub frequency_hz: f64,
    /// Multiples of the carrier's rotation frequency.
    pub carrier_order: f64,
}

/// The characteristic frequencies of a gear of `planets` planets with the ring fixed and the carrier at
/// `carrier_rpm`: rotations (f_c; the sun's f_s and relative f_sr = f_c·Z_r/Z_s; a planet's relative
/// f_pr = f_c·Z_r/Z_p), the mesh f_m = Z_r·f_c, the planet pass N·f_c, and where local faults repeat: a
/// sun tooth meets the N planets N·f_sr times a second, a planet tooth the sun and the ring f_pr times
/// each (2·f_pr with both flanks damaged), a ring tooth is passed N·f_c times (Randall 1982; McFadden &
/// Smith 1985).
pub fn fault_frequencies(t: Teeth, planets: usize, carrier_rpm: f64) -> Vec<FaultFrequency> {
    let fc = carrier_rpm.abs() / 60.0;
    let (zs, zp, zr) = (t.sun as f64, t.planet as f64, t.ring as f64);
    let n = planets as f64;
    let f = |name: &str, symbol: &str, order: f64| FaultFrequency {
        name: name.into(),
        symbol: symbol.into(),
        frequency_hz: order * fc,
        carrier_order: order,
    };
    vec![
        f("carrier rotation", "f_c", 1.0),
        f("sun rotation", "f_s", 1.0 + zr / zs),
        f("sun rotation relative to the carrier", "f_sr", zr / zs),
        f("planet rotation relative to the carrier", "f_pr", zr / zp),
        f("planet pass", "N·f_c", n),
        f("mesh", "f_m", zr),
        f("sun local fault", "N·f_sr", n * zr / zs),
        f("planet local fault, one flank", "f_pr", zr / zp),
        f("planet local fault, both flanks", "2f_pr", 2.0 * zr / zp),
        f("ring local fault", "N·f_c", n),
    ]
}

/// Whether a fixed sensor on the ring sees carrier order `order` from N equally spaced, identical planets
/// of a healthy gear (McFadden & Smith 1985): planet n's vibration is its mesh harmonics Σ_p A_p·e^{ip·Z_r(θ_c + ψ_n)}
/// through the window w(θ_c + ψ_n − φ) = Σ_q W_q·e^{iq(θ_c + ψ_n − φ)}, and Σ_n e^{i(pZ_r + q)ψ_n} is N where
/// (pZ_r + q)/N is whole and 0 otherwise: only multiples of N·f_c survive.
pub fn healthy_sensor_line(order: i64, planets: usize) -> bool {
    planets > 0 && order.rem_euclid(planets as i64) == 0
}

/// Which teeth of a planet an average windowed at a fixed sensor covers (McFadden 1994): the planet's
/// tooth at the ring mesh as it passes the window's centre moves by Z_r (mod Z_p) each carrier
/// revolution, so it lands on Z_p/gcd(Z_r, Z_p) of the teeth; a window `window_deg` wide sweeps
/// Z_r·W/360° teeth through the mesh on each pass, which covers every tooth when it is at least
/// gcd(Z_r, Z_p). Returns (teeth at the centre, teeth swept a pass, every tooth covered).
pub fn planet_coverage(t: Teeth, window_deg: f64) -> (usize, f64, bool) {
    fn gcd(a: u64, b: u64) -> u64 {
        if b == 0 {
            a.max(1)
        } else {
            gcd(b, a % b)
        }
    }
    let (zr, zp) = (t.ring as u64, t.planet as u64);
    let g = gcd(zr, zp);
    let swept = zr as f64 * window_deg / 360.0;
    ((zp / g) as usize, swept, swept >= g as f64)
}

/// The carrier orders p·Z_r + q about the mesh harmonics p = 1…`harmonics` (|q| ≤ N), and whether a fixed
/// sensor sees each from a healthy gear of N equally spaced planets ([`healthy_sensor_line`]).
pub fn fixed_sensor_lines(ring_teeth: u32, planets: usize, harmonics: u32) -> Vec<(u32, i64, i64, bool)> {
    let (zr, n) = (ring_teeth as i64, planets as i64);
    (1..=harmonics)
        .flat_map(|p| (-n..=n).map(move |q| (p, q)))
        .map(|(p, q)| (p, q, p as i64 * zr + q, healthy_sensor_line(p as i64 * zr + q, planets)))
        .collect()
}
