//! Gear faults as transmission error: local tooth faults (a crack or a broken tooth as a loss of the tooth
//! pair's mesh stiffness over that tooth's engagement, a spall as a bump of the transmission error) on
//! the sun, a planet or the ring, and the eccentricity (run-out) of a member; each mesh's loaded
//! transmission error over time at a constant carrier speed with the ring fixed.
//!
//! Kinematics (ring fixed, carrier at Ω_c from angle 0, ψ_n the planet angles, counter-clockwise positive):
//! planet n's ring mesh has passed c_r,n = Z_r·(Ω_c·t + ψ_n)/2π ring teeth and its sun mesh
//! c_s,n = Z_s·(θ_sr − ψ_n)/2π sun teeth, with θ_sr = Ω_c·(Z_r/Z_s)·t the sun's angle relative to the
//! carrier (the signs of [`super::excitation::mesh_phase`]: the ring mesh leads, the sun mesh lags). Both
//! counts advance at the mesh frequency Z_r·Ω_c/2π. Sun tooth k is in mesh with planet n while
//! (c_s,n − k) mod Z_s lies in [0, ε_s) (ε the mesh's contact ratio), ring tooth k while (c_r,n − k) mod Z_r
//! lies in [0, ε_r); a planet's tooth k meets the ring while (c_r,n − k) mod Z_p lies in [0, ε_r) and the sun
//! half a planet revolution later, while (c_s,n − Z_p/2 − k) mod Z_p lies in [0, ε_s) (a constant phase of
//! the tooth geometry that shifts no frequency). So a sun fault meets each planet in turn, N times a
//! relative revolution of the sun, a ring fault is met by every planet as it passes, and a planet fault
//! once a planet revolution at each of its meshes.
//!
//! Loss of stiffness: the mesh of mean stiffness k̄ and contact ratio ε has ε tooth pairs in contact on
//! average, each of stiffness k̄/ε; a tooth whose pair loses the fraction L of its stiffness lowers the mesh
//! stiffness to k̄·(1 − L·g/ε) while it is engaged (g a flat-topped profile over the engagement, ramps of a
//! quarter mesh cycle at each end). Under the mesh's static load W the deflection W/k grows, so the loaded
//! transmission error grows by (W/k̄)·(1/(1 − L·g/ε) − 1): the stiffness fault enters the linear model as
//! the transmission error it causes (the loaded-transmission-error approach; the parametric effect of
//! the stiffness change on the dynamics is left out). A broken tooth is L = 1 and needs ε > 1.
//! A spall of depth d over the fraction w of the engagement adds d·hann over that part of it.
//! Eccentricity e at phase φ of a member adds e·sin(θ − φ) along each of its meshes' lines of action, θ the
//! member's angle relative to that mesh (the sun's relative angle less ψ_n on its meshes; the carrier's
//! angle plus ψ_n for a ring's run-out; a planet's own angle on both of its meshes, opposite in sign).

/// Which member carries a fault.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Member {
    /// The sun.
    Sun,
    /// Planet n (1-based).
    Planet(usize),
    /// The ring.
    Ring,
}

/// What is wrong with a tooth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ToothDamage {
    /// The tooth pair loses this fraction of its stiffness while the tooth is engaged (a crack; 1: broken).
    StiffnessLoss(f64),
    /// A bump of the transmission error of this depth (m) over this fraction of the engagement.
    Spall {
        /// Depth, m.
        depth_m: f64,
        /// Fraction of the engagement.
        width: f64,
    },
}

/// A local fault of one tooth.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ToothFault {
    /// The member.
    pub member: Member,
    /// The tooth (0-based, counted from the member's angle origin).
    pub tooth: usize,
    /// The damage.
    pub damage: ToothDamage,
}

/// The eccentricity (run-out) of a member.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Eccentricity {
    /// The member.
    pub member: Member,
    /// Amplitude, m.
    pub amplitude_m: f64,
    /// Phase, rad.
    pub phase_rad: f64,
}

/// The faults of a gear.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Faults {
    /// Local tooth faults.
    pub teeth: Vec<ToothFault>,
    /// Eccentricities.
    pub eccentricities: Vec<Eccentricity>,
}

/// The gear's geometry as the faults see it.
#[derive(Debug, Clone)]
pub struct Geometry {
    /// Teeth (sun, planet, ring).
    pub teeth: (u32, u32, u32),
    /// Planet angles ψ_n, rad.
    pub psi: Vec<f64>,
    /// Contact ratios (sun–planet, ring–planet).
    pub contact: (f64, f64),
    /// Static deflection W/k̄ of each mesh under the load (sun–planet, ring–planet), m.
    pub static_deflection: (f64, f64),
    /// Amplitude of the healthy first-harmonic transmission error of every mesh, m.
    pub healthy_te_m: f64,
}

/// The flat-topped profile over an engagement x ∈ [0, 1) of `cycles` mesh cycles: cosine ramps of a
/// quarter mesh cycle (at most a third of the engagement) at each end, 1 between.
fn flat_top(x: f64, cycles: f64) -> f64 {
    if !(0.0..1.0).contains(&x) {
        return 0.0;
    }
    let ramp = (0.25 / cycles).min(1.0 / 3.0);
    let edge = x.min(1.0 - x);
    if edge >= ramp {
        1.0
    } else {
        0.5 - 0.5 * (std::f64::consts::PI * edge / ramp).cos()
    }
}

/// Where tooth `k` of a member of `z` teeth stands in an engagement of ε cycles, at mesh count `c`:
/// the fraction of the engagement in [0, 1), or `None` when out of mesh.
fn engagement(c: f64, k: usize, z: u32, eps: f64) -> Option<f64> {
    let x = (c - k as f64).rem_euclid(z as f64);
    (x < eps).then_some(x / eps)
}

/// The transmission-error increase of `d` on a mesh of contact ratio ε and static deflection δ, at the
/// fraction `x` of the tooth's engagement.
fn damage_te(d: ToothDamage, x: f64, eps: f64, delta: f64) -> f64 {
    match d {
        ToothDamage::StiffnessLoss(loss) => {
            let g = flat_top(x, eps);
            delta * (1.0 / (1.0 - loss * g / eps) - 1.0)
        }
        ToothDamage::Spall { depth_m, width } => {
            let u = (x - 0.5) / width.max(1e-9) + 0.5;
            if (0.0..1.0).contains(&u) {
                depth_m * (0.5 - 0.5 * (std::f64::consts::TAU * u).cos())
            } else {
                0.0
            }
        }
    }
}

impl Geometry {
    /// Mesh counts (sun mesh, ring mesh) of planet n (0-based) at carrier angle θ_c (rad).
    pub fn counts(&self, n: usize, theta_c: f64) -> (f64, f64) {
        let (zs, _, zr) = (self.teeth.0 as f64, self.teeth.1, self.teeth.2 as f64);
        let tau = std::f64::consts::TAU;
        let theta_sr = theta_c * zr / zs;
        (zs * (theta_sr - self.psi[n]) / tau, zr * (theta_c + self.psi[n]) / tau)
    }

    /// The loaded transmission errors (sun–planet, ring–planet) of planet n (0-based) at carrier angle θ_c,
    /// with `faults`, m.
    pub fn te(&self, faults: &Faults, n: usize, theta_c: f64) -> (f64, f64) {
        let tau = std::f64::consts::TAU;
        let (cs, cr) = self.counts(n, theta_c);
        let (zs, zp, zr) = self.teeth;
        let (es, er) = self.contact;
        let (ds, dr) = self.static_deflection;
        let mut sun = self.healthy_te_m * (tau * cs).sin();
        let mut ring = self.healthy_te_m * (tau * cr).sin();
        for f in &faults.teeth {
            match f.member {
                Member::Sun => {
                    if let Some(x) = engagement(cs, f.tooth, zs, es) {
                        sun += damage_te(f.damage, x, es, ds);
                    }
                }
                Member::Ring => {
                    if let Some(x) = engagement(cr, f.tooth, zr, er) {
                        ring += damage_te(f.damage, x, er, dr);
                    }
                }
                Member::Planet(p) if p == n + 1 => {
                    if let Some(x) = engagement(cr, f.tooth, zp, er) {
                        ring += damage_te(f.damage, x, er, dr);
                    }
                    if let Some(x) = engagement(cs - zp as f64 / 2.0, f.tooth, zp, es) {
                        sun += damage_te(f.damage, x, es, ds);
                    }
                }
                Member::Planet(_) => {}
            }
        }
        for e in &faults.eccentricities {
            match e.member {
                Member::Sun => sun += e.amplitude_m * (tau * cs / zs as f64 - e.phase_rad).sin(),
                Member::Ring => ring += e.amplitude_m * (tau * cr / zr as f64 - e.phase_rad).sin(),
                Member::Planet(p) if p == n + 1 => {
                    let th = tau * cr / zp as f64 - e.phase_rad;
                    ring += e.amplitude_m * th.sin();
                    sun -= e.amplitude_m * th.sin();
                }
                Member::Planet(_) => {}
            }
        }
        (sun, ring)
    }
}

/// The most a stiffness loss may take from a mesh: the faulty mesh keeps at least 5 % of its stiffness.
pub fn max_loss(contact_ratio: f64) -> f64 {
    (0.95 * contact_ratio).min(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rig() -> Geometry {
        Geometry {
            teeth: (95, 45, 185),
            psi: vec![0.0, std::f64::consts::PI],
            contact: (1.6, 1.8),
            static_deflection: (10e-6, 10e-6),
            healthy_te_m: 0.0,
        }
    }

    /// A sun tooth meets each planet once a relative revolution of the sun, for ε mesh cycles, and a broken
    /// tooth raises the error by δ/(ε − 1) at the top of its profile.
    #[test]
    fn a_sun_fault_meets_every_planet_in_turn() {
        let g = rig();
        let f = Faults {
            teeth: vec![ToothFault { member: Member::Sun, tooth: 0, damage: ToothDamage::StiffnessLoss(1.0) }],
            ..Default::default()
        };
        // Sun-relative revolution = Z_s/Z_r carrier revolutions.
        let rev = std::f64::consts::TAU * 95.0 / 185.0;
        let steps = 20_000;
        let mut engaged = [0usize; 2];
        let mut top: f64 = 0.0;
        for i in 0..steps {
            let th = rev * i as f64 / steps as f64;
            for (n, count) in engaged.iter_mut().enumerate() {
                let (s, r) = g.te(&f, n, th);
                assert_eq!(r, 0.0);
                if s > 0.0 {
                    *count += 1;
                }
                top = top.max(s);
            }
        }
        // ε/Z_s of the revolution each (the ramps' ends are zero, so a little less).
        for e in engaged {
            let share = e as f64 / steps as f64;
            assert!(share < 1.6 / 95.0 && share > 1.5 / 95.0, "{share}");
        }
        assert!((top - 10e-6 / 0.6).abs() < 1e-12, "{top}");
        assert!(max_loss(1.6) == 1.0 && (max_loss(0.9) - 0.855).abs() < 1e-12);
    }
}
