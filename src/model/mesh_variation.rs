//! Time-varying mesh stiffness: each sun–planet and ring–planet mesh's stiffness varies over the mesh
//! cycle as the number of tooth pairs in contact changes, phased from planet to planet by the tooth counts.
//!
//! Over one mesh cycle (period T = 1/f_mesh, position x = t/T) a mesh of contact ratio c carries ⌊c⌋ + 1
//! pairs for the fraction d = c − ⌊c⌋ of the cycle and ⌊c⌋ pairs for the rest. With the mean stiffness k̄
//! (the gear's mesh stiffness) and a peak-to-peak variation v·k̄ the rectangular wave is
//! k = k̄·(1 + v·(1 − d)) on 0 ≤ x < d and k̄·(1 − v·d) on d ≤ x < 1, whose mean is k̄. The `sine` wave is the
//! first harmonic alone, k̄·(1 + v/2·cos 2πx). The `fourier` wave is a given sum of harmonics of the mesh
//! frequency, Σ a_j·cos(2π·j·x + φ_j), scaled so that its peak to peak over the cycle is v.
//!
//! Planet n's mesh leads planet 1's by its mesh phase γ (a fraction of a cycle, [`super::excitation::mesh_phase`],
//! from Z·ψ_n and the direction the mesh turns), so its stiffness is k(x + γ); the ring meshes are shifted
//! by the sun–ring phase γ_rs as well (a property of the tooth geometry, given). The stiffness matrix is
//! K(t) = K̄ + Σ_meshes (k_m(t) − k̄_m)·b_m·b_mᵀ with b_m the mesh's deflection vector (the one that builds K̄).

use super::excitation::{mesh_phase, mesh_vector, MeshKind, MeshSense};
use super::{GearModel, GearParams};
use crate::numerics::Mat;

/// The shape of the stiffness variation over a mesh cycle.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Waveform {
    /// Single and double tooth contact alternating, from the contact ratio (default).
    Rectangular,
    /// The first harmonic only.
    Sine,
    /// Given harmonics of the mesh frequency (`fourier:`), scaled to the peak-to-peak variation.
    Fourier,
}

/// One harmonic of a `fourier` stiffness wave, relative to the others.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Harmonic {
    /// Its order j (a whole multiple of the mesh frequency).
    pub order: u32,
    /// Its amplitude a_j, scaled so that the wave's peak to peak is 1.
    pub amplitude: f64,
    /// Its phase φ_j, rad.
    pub phase: f64,
}

/// Samples of a Fourier wave over the cycle when finding its peaks: 64 per period of the highest harmonic,
/// at least 4096 (the sampled extremes are within (π/64)²/2 ≈ 1.2e-3 of the amplitude, relative).
fn shape_samples(h: &[Harmonic]) -> usize {
    (64 * h.iter().map(|t| t.order as usize).max().unwrap_or(1)).max(4096)
}

fn shape_at(h: &[Harmonic], x: f64) -> f64 {
    h.iter().map(|t| t.amplitude * (std::f64::consts::TAU * t.order as f64 * x + t.phase).cos()).sum()
}

/// The harmonics (order, amplitude, phase in rad) scaled to a peak to peak of 1, with the lowest value of
/// the scaled wave; `None` where the wave is flat.
pub fn normalise(terms: &[(u32, f64, f64)]) -> Option<(Vec<Harmonic>, f64)> {
    let h: Vec<Harmonic> =
        terms.iter().map(|&(order, amplitude, phase)| Harmonic { order, amplitude, phase }).collect();
    let n = shape_samples(&h);
    let (lo, hi) = (0..n)
        .map(|i| shape_at(&h, i as f64 / n as f64))
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
    let pp = hi - lo;
    let top = h.iter().map(|t| t.amplitude.abs()).fold(0.0, f64::max);
    if !(pp > 1e-9 * top && pp.is_finite()) {
        return None;
    }
    Some((h.iter().map(|t| Harmonic { amplitude: t.amplitude / pp, ..*t }).collect(), lo / pp))
}

/// One mesh of the gear with its variation.
#[derive(Debug, Clone)]
pub struct Mesh {
    /// Which mesh.
    pub kind: MeshKind,
    /// Its planet (1-based).
    pub planet: usize,
    /// Its mean stiffness k̄, N/m.
    pub k_mean: f64,
    /// Its lead over the cycle of planet 1's sun mesh, a fraction of a cycle in [0, 1).
    pub phase: f64,
    /// Its deflection vector (index, coefficient).
    pub b: Vec<(usize, f64)>,
}

/// The variation of every mesh of a gear.
#[derive(Debug, Clone)]
pub struct Variation {
    /// The waveform.
    pub waveform: Waveform,
    /// Contact ratios (sun–planet, ring–planet).
    pub contact_ratio: (f64, f64),
    /// Peak-to-peak variation over the mean stiffness.
    pub peak_to_peak: f64,
    /// The harmonics of a `fourier` wave (peak to peak 1) and its lowest value; empty otherwise.
    pub fourier: (Vec<Harmonic>, f64),
    /// The meshes.
    pub meshes: Vec<Mesh>,
}

/// The fraction of the cycle with one more pair in contact.
fn duty(c: f64) -> f64 {
    c - c.floor()
}

impl Variation {
    /// A variation of no mesh: the shape alone, to check its values.
    pub fn shape(
        waveform: Waveform,
        contact_ratio: (f64, f64),
        peak_to_peak: f64,
        fourier: &[(u32, f64, f64)],
    ) -> Variation {
        Variation {
            waveform,
            contact_ratio,
            peak_to_peak,
            fourier: normalise(fourier).unwrap_or_default(),
            meshes: Vec::new(),
        }
    }

    /// The meshes of `model` with their phases: from the tooth counts where `sense` is given (mesh
    /// phasing), all in phase otherwise; the ring meshes shifted by `sun_ring_phase` (cycles).
    pub fn new(
        model: &GearModel,
        p: &GearParams,
        shape: Variation,
        sense: Option<MeshSense>,
        sun_ring_phase: f64,
    ) -> Variation {
        let mut meshes = Vec::new();
        for kind in [MeshKind::SunPlanet, MeshKind::RingPlanet] {
            let k_mean = match kind {
                MeshKind::SunPlanet => p.sun_planet.k,
                MeshKind::RingPlanet => p.ring_planet.k,
            };
            for n in 1..=model.psi.len() {
                let b = mesh_vector(model, p, kind, n);
                if b.is_empty() || k_mean == 0.0 {
                    continue;
                }
                let own = sense.map_or(0.0, |s| mesh_phase(p, kind, n, s));
                let shift = if kind == MeshKind::RingPlanet { sun_ring_phase } else { 0.0 };
                meshes.push(Mesh { kind, planet: n, k_mean, phase: (own + shift).rem_euclid(1.0) + 0.0, b });
            }
        }
        Variation { meshes, ..shape }
    }

    fn ratio(&self, kind: MeshKind) -> f64 {
        match kind {
            MeshKind::SunPlanet => self.contact_ratio.0,
            MeshKind::RingPlanet => self.contact_ratio.1,
        }
    }

    /// k(x)/k̄ of a mesh kind at cycle position `x` (any real: taken modulo 1).
    pub fn factor(&self, kind: MeshKind, x: f64) -> f64 {
        let v = self.peak_to_peak;
        match self.waveform {
            Waveform::Sine => 1.0 + 0.5 * v * (std::f64::consts::TAU * x).cos(),
            Waveform::Fourier => 1.0 + v * shape_at(&self.fourier.0, x),
            Waveform::Rectangular => {
                let d = duty(self.ratio(kind));
                if d == 0.0 {
                    1.0
                } else if x.rem_euclid(1.0) < d {
                    1.0 + v * (1.0 - d)
                } else {
                    1.0 - v * d
                }
            }
        }
    }

    /// The lowest stiffness over the cycle relative to the mean (a tooth pair never pulls).
    pub fn min_factor(&self) -> f64 {
        [MeshKind::SunPlanet, MeshKind::RingPlanet]
            .iter()
            .map(|&k| match self.waveform {
                Waveform::Sine => 1.0 - 0.5 * self.peak_to_peak,
                Waveform::Fourier => 1.0 + self.peak_to_peak * self.fourier.1,
                Waveform::Rectangular => 1.0 - self.peak_to_peak * duty(self.ratio(k)),
            })
            .fold(f64::INFINITY, f64::min)
    }

    /// The cycle positions in [0, 1] at which some mesh's rectangular wave switches, with 0 and 1: the
    /// stiffness matrix is constant between them. The smooth waves have none but 0 and 1.
    pub fn breakpoints(&self) -> Vec<f64> {
        let mut x = vec![0.0, 1.0];
        if self.waveform == Waveform::Rectangular {
            for m in &self.meshes {
                let d = duty(self.ratio(m.kind));
                if d > 0.0 {
                    // k(x + γ) switches where x + γ crosses 0 and d.
                    x.push((-m.phase).rem_euclid(1.0));
                    x.push((d - m.phase).rem_euclid(1.0));
                }
            }
        }
        x.sort_by(f64::total_cmp);
        x.dedup_by(|a, b| (*a - *b).abs() < 1e-15);
        x
    }

    /// K(x) = K̄ + Σ (k_m(x) − k̄_m)·b_m·b_mᵀ at cycle position `x`.
    pub fn stiffness(&self, k_mean: &Mat<f64>, x: f64) -> Mat<f64> {
        let mut k = k_mean.clone();
        for m in &self.meshes {
            let dk = (self.factor(m.kind, x + m.phase) - 1.0) * m.k_mean;
            if dk == 0.0 {
                continue;
            }
            for &(i, bi) in &m.b {
                for &(j, bj) in &m.b {
                    k[(i, j)] += dk * bi * bj;
                }
            }
        }
        k
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_rectangular_wave_keeps_the_mean_and_switches_at_the_contact_ratio() {
        let v = Variation::shape(Waveform::Rectangular, (1.6, 1.85), 0.4, &[]);
        for (kind, d) in [(MeshKind::SunPlanet, 0.6), (MeshKind::RingPlanet, 0.85)] {
            let n = 100_000;
            let mean = (0..n).map(|i| v.factor(kind, (i as f64 + 0.5) / n as f64)).sum::<f64>() / n as f64;
            assert!((mean - 1.0).abs() < 1e-4, "{mean}");
            let (hi, lo) = (v.factor(kind, d - 1e-9), v.factor(kind, d + 1e-9));
            assert!((hi - lo - 0.4).abs() < 1e-12, "peak to peak {}", hi - lo);
        }
        assert!((v.min_factor() - (1.0 - 0.4 * 0.85)).abs() < 1e-12);
    }

    #[test]
    fn a_fourier_wave_keeps_the_mean_and_its_peak_to_peak() {
        // 1 + v·(cos 2πx + 0.5·cos(4πx + 1))/pp: mean 1, peak to peak v, lowest value as sampled finely.
        let v = Variation::shape(Waveform::Fourier, (1.5, 1.5), 0.3, &[(1, 1.0, 0.0), (2, 0.5, 1.0)]);
        let n = 200_000;
        let xs: Vec<f64> = (0..n).map(|i| v.factor(MeshKind::SunPlanet, i as f64 / n as f64)).collect();
        let mean = xs.iter().sum::<f64>() / n as f64;
        let (lo, hi) = xs.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
        assert!((mean - 1.0).abs() < 1e-12, "{mean}");
        assert!((hi - lo - 0.3).abs() < 0.3 * 2e-3, "peak to peak {}", hi - lo);
        assert!((v.min_factor() - lo).abs() < 0.3 * 2e-3, "{} against {lo}", v.min_factor());
        // A single harmonic is the sine wave.
        let one = Variation::shape(Waveform::Fourier, (1.5, 1.5), 0.3, &[(1, 2.0, 0.0)]);
        let sine = Variation::shape(Waveform::Sine, (1.5, 1.5), 0.3, &[]);
        for x in [0.0, 0.1, 0.37, 0.8] {
            assert!((one.factor(MeshKind::RingPlanet, x) - sine.factor(MeshKind::RingPlanet, x)).abs() < 1e-12);
        }
        assert!(normalise(&[(3, 0.0, 0.0)]).is_none());
    }
}
