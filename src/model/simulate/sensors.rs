//! A gear running at a constant carrier speed under load (ring fixed), seen by fixed sensors: every mesh
//! driven by its loaded transmission error with the gear's faults ([`crate::model::faults`]), the
//! response of the model in the carrier's frame (Coriolis and centripetal terms at the carrier speed),
//! and what transducers record.
//!
//! - A sensor on the ring (the housing) at the angle φ, measuring radially, records the ring's
//!   acceleration on its direction, Re[(z̈ + 2iΩż − Ω²z)·e^{i(θ_c − φ)}] with z = x_r + i·y_r in the
//!   carrier frame (the fixed-frame acceleration of the ring's centre), plus g·Σ_n w(θ_c + ψ_n − φ)·F̃_rn(t):
//!   the dynamic ring–planet mesh force of each planet, F̃ = k_r·(δ_rn + e_rn) less its mean over the
//!   record, through a transfer window w that is 1 when the planet is at the sensor and falls to 0 at
//!   half its width (Hann: w = cos²(πΔ/W) for |Δ| < W/2), with the path's gain g (m/s² per N; by default
//!   1/m_ring, the acceleration the force would give the ring as a rigid mass). This is the
//!   transfer-path model of McFadden & Smith (1985) and Inalpolat & Kahraman (2009).
//! - A coordinate sensor records that coordinate's acceleration: for a central member's x or y the
//!   fixed-frame acceleration (as on the ring), for anything else the acceleration in the carrier's frame
//!   (a transducer on the carrier or a planet pin).
//! - A tacho of `pulses_per_rev` pulses a carrier revolution (a pickup's 0–5 V sine).
//!
//! The response starts from rest `settle` samples before the record, so that the transient has decayed.

use super::super::excitation::{mesh_vector, MeshKind};
use super::super::faults::{Faults, Geometry};
use super::super::{BodyId, Dir, GearModel, GearParams};
use crate::error::{Error, Result};
use crate::numerics::{ModalReceptance, SecondOrder};

/// One transducer.
#[derive(Debug, Clone, PartialEq)]
pub enum Sensor {
    /// On the ring at `angle_rad`, radial, with a Hann transfer window `window_rad` wide and the path's gain.
    Ring {
        /// Angle, rad (the planets' ψ reference, at t = 0).
        angle_rad: f64,
        /// Window width, rad.
        window_rad: f64,
        /// Path gain, (m/s²)/N.
        gain: f64,
    },
    /// The acceleration of a coordinate.
    Coordinate(usize),
}

/// The test.
#[derive(Debug, Clone)]
pub struct GearTest {
    /// Carrier speed, rpm (counter-clockwise positive).
    pub carrier_rpm: f64,
    /// Sample rate, Hz.
    pub sample_rate_hz: f64,
    /// Samples recorded.
    pub samples: usize,
    /// Samples simulated before the record.
    pub settle: usize,
    /// The gear's geometry, load and healthy error.
    pub geometry: Geometry,
    /// Its faults.
    pub faults: Faults,
    /// The transducers.
    pub sensors: Vec<Sensor>,
    /// Tacho pulses a carrier revolution.
    pub pulses_per_rev: usize,
    /// Noise RMS on each sensor as a fraction of its RMS.
    pub noise: f64,
    /// Seed.
    pub seed: u64,
}

/// A mesh: its kind, its planet (1-based), its stiffness and its deflection vector.
type MeshOf = (MeshKind, usize, f64, Vec<(usize, f64)>);

/// Wraps an angle into (−π, π].
fn wrap(a: f64) -> f64 {
    let t = std::f64::consts::TAU;
    let x = a.rem_euclid(t);
    if x > std::f64::consts::PI {
        x - t
    } else {
        x
    }
}

/// The Hann transfer window at the angle Δ from the sensor.
pub fn window(delta: f64, width: f64) -> f64 {
    let d = wrap(delta);
    if d.abs() < width / 2.0 {
        (std::f64::consts::PI * d / width).cos().powi(2)
    } else {
        0.0
    }
}

/// The modes of `sys` for a test (every coordinate an input), refused where a mode does not decay.
pub fn modes(sys: &SecondOrder) -> Result<ModalReceptance> {
    let inputs: Vec<usize> = (0..sys.n()).collect();
    let modal = ModalReceptance::new(sys, &inputs)?.ok_or_else(|| {
        Error::Unsupported(
            "a gear test is simulated on the model's damped modes: it needs viscous damping (no hysteretic loss factors) and no rigid-body mode (give the sun and the carrier a torsional support)".into(),
        )
    })?;
    if let Some(p) = modal.poles().iter().find(|p| p.re >= 0.0) {
        return Err(Error::Unsupported(format!(
            "the model has a mode that does not decay at this speed (pole {:.4} {:+.4}i rad/s): give every mode damping and support",
            p.re, p.im
        )));
    }
    Ok(modal)
}

/// The recorded sensor signals (m/s²) and the tacho (V) of `test` on the model `m` of `p`, whose
/// equations in the carrier frame at the test's speed are `sys`, with their modes `modal`.
pub fn simulate(
    m: &GearModel,
    p: &GearParams,
    sys: &SecondOrder,
    modal: &ModalReceptance,
    test: &GearTest,
) -> Result<(Vec<Vec<f64>>, Vec<f64>)> {
    let n = m.n();
    let planets = m.psi.len();
    let omega = test.carrier_rpm * std::f64::consts::TAU / 60.0;
    let h = 1.0 / test.sample_rate_hz;
    let total = test.settle + test.samples;
    let meshes = meshes_of(m, p);
    let te_at = |step: usize| errors_at(test, &meshes, omega * step as f64 * h);
    // The stepper forms the force at sample k before it reports sample k (and k + 1 after): the last
    // force and errors formed are those of the sample being reported.
    let last_f = std::cell::RefCell::new(vec![0.0; n]);
    let last_e = std::cell::RefCell::new(vec![0.0; meshes.len()]);
    let mut force = |step: usize, f: &mut [f64]| {
        f.fill(0.0);
        let e = te_at(step);
        for ((_, _, k, b), ei) in meshes.iter().zip(&e) {
            for &(i, c) in b {
                f[i] -= k * ei * c;
            }
        }
        last_f.borrow_mut().copy_from_slice(f);
        *last_e.borrow_mut() = e;
    };
    let minv: Vec<f64> = (0..n).map(|i| 1.0 / sys.m[(i, i)]).collect();
    let ring_xy = (m.index(BodyId::Ring, Dir::X), m.index(BodyId::Ring, Dir::Y));
    let central = central_pairs(m);
    let ring_meshes: Vec<usize> = (0..meshes.len()).filter(|&j| meshes[j].0 == MeshKind::RingPlanet).collect();
    let mut channels = vec![vec![0.0; test.samples]; test.sensors.len()];
    let mut forces = vec![vec![0.0; test.samples]; planets];
    let mut ring_part = vec![vec![0.0; test.samples]; test.sensors.len()];
    let mut acc = vec![0.0; n];
    let mut record = |k: usize, q: &[f64], qd: &[f64]| {
        if k < test.settle {
            return;
        }
        let s = k - test.settle;
        let f = last_f.borrow();
        let errors = last_e.borrow();
        accelerations(sys, &minv, &f, q, qd, &mut acc);
        let th = omega * k as f64 * h;
        // z̈ + 2iΩż − Ω²z rotated by the carrier angle: the fixed-frame acceleration of a central member.
        let fixed = |x: usize, y: usize| {
            let (re, im) = (
                acc[x] - 2.0 * omega * qd[y] - omega * omega * q[x],
                acc[y] + 2.0 * omega * qd[x] - omega * omega * q[y],
            );
            (re * th.cos() - im * th.sin(), re * th.sin() + im * th.cos())
        };
        for (pl, &j) in ring_meshes.iter().enumerate() {
            let (_, _, kk, b) = &meshes[j];
            let d: f64 = b.iter().map(|&(i, c)| c * q[i]).sum();
            forces[pl][s] = kk * (d + errors.get(j).copied().unwrap_or(0.0));
        }
        for (c, sensor) in test.sensors.iter().enumerate() {
            match *sensor {
                Sensor::Ring { angle_rad, .. } => {
                    if let (Some(x), Some(y)) = ring_xy {
                        let (ax, ay) = fixed(x, y);
                        ring_part[c][s] = ax * angle_rad.cos() + ay * angle_rad.sin();
                    }
                }
                Sensor::Coordinate(i) => {
                    channels[c][s] = match central[i] {
                        Some((x, y, is_y)) => {
                            let (ax, ay) = fixed(x, y);
                            if is_y {
                                ay
                            } else {
                                ax
                            }
                        }
                        None => acc[i],
                    };
                }
            }
        }
    };
    modal.respond(h, total, &mut force, &mut record);
    let tacho = finish(m, test, &mut forces, &ring_part, &mut channels);
    Ok((channels, tacho))
}

/// Every mesh of the model: sun–planet ones, then ring–planet ones, planet by planet.
fn meshes_of(m: &GearModel, p: &GearParams) -> Vec<MeshOf> {
    let planets = m.psi.len();
    [MeshKind::SunPlanet, MeshKind::RingPlanet]
        .iter()
        .flat_map(|&kind| {
            let k = match kind {
                MeshKind::SunPlanet => p.sun_planet.k,
                MeshKind::RingPlanet => p.ring_planet.k,
            };
            (1..=planets).map(move |pl| (kind, pl, k))
        })
        .map(|(kind, pl, k)| (kind, pl, k, mesh_vector(m, p, kind, pl)))
        .collect()
}

/// For each coordinate that is a central member's x or y: its member's (x, y) indices and whether it is y.
fn central_pairs(m: &GearModel) -> Vec<Option<(usize, usize, bool)>> {
    (0..m.n())
        .map(|i| {
            let d = &m.dofs[i];
            let planet = matches!(d.body, BodyId::Planet(_));
            match (planet, d.dir, m.index(d.body, Dir::X), m.index(d.body, Dir::Y)) {
                (false, Dir::X, Some(x), Some(y)) => Some((x, y, false)),
                (false, Dir::Y, Some(x), Some(y)) => Some((x, y, true)),
                _ => None,
            }
        })
        .collect()
}

/// The ring sensors' windowed mesh forces added to their ring part, the noise, and the tacho.
fn finish(
    m: &GearModel,
    test: &GearTest,
    forces: &mut [Vec<f64>],
    ring_part: &[Vec<f64>],
    channels: &mut [Vec<f64>],
) -> Vec<f64> {
    let omega = test.carrier_rpm * std::f64::consts::TAU / 60.0;
    let h = 1.0 / test.sample_rate_hz;
    for f in forces.iter_mut() {
        let mean = f.iter().sum::<f64>() / f.len().max(1) as f64;
        f.iter_mut().for_each(|v| *v -= mean);
    }
    for (c, sensor) in test.sensors.iter().enumerate() {
        if let Sensor::Ring { angle_rad, window_rad, gain } = *sensor {
            for s in 0..test.samples {
                let th = omega * (s + test.settle) as f64 * h;
                let mut v = ring_part[c][s];
                for (pl, f) in forces.iter().enumerate() {
                    v += gain * window(th + m.psi[pl] - angle_rad, window_rad) * f[s];
                }
                channels[c][s] = v;
            }
        }
    }
    super::instruments::add_noise(channels, test.noise, test.seed);
    let revs_per_s = test.carrier_rpm.abs() / 60.0;
    super::instruments::pickup(test.samples, test.pulses_per_rev, |s| revs_per_s * (s + test.settle) as f64 * h)
}

/// Each mesh's loaded transmission error at carrier angle θ_c, in the order of `meshes`.
fn errors_at(test: &GearTest, meshes: &[MeshOf], theta_c: f64) -> Vec<f64> {
    let errs: Vec<(f64, f64)> =
        (0..test.geometry.psi.len()).map(|pl| test.geometry.te(&test.faults, pl, theta_c)).collect();
    meshes
        .iter()
        .map(|(kind, pl, _, _)| match kind {
            MeshKind::SunPlanet => errs[pl - 1].0,
            MeshKind::RingPlanet => errs[pl - 1].1,
        })
        .collect()
}

/// q̈ = M⁻¹(f − C·q̇ − K·q) for a diagonal M (its inverse `minv`).
fn accelerations(sys: &SecondOrder, minv: &[f64], f: &[f64], q: &[f64], qd: &[f64], acc: &mut [f64]) {
    for (i, a) in acc.iter_mut().enumerate() {
        let mut r = f[i];
        for j in 0..q.len() {
            r -= sys.c[(i, j)] * qd[j] + sys.k[(i, j)] * q[j];
        }
        *a = r * minv[i];
    }
}
