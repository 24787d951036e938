//! What simulated transducers add to a computed response: seeded noise on each channel and a magnetic
//! pickup's tacho.

use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};

/// Adds Gaussian noise (ChaCha8, seeded) of RMS `fraction` × each channel's own RMS, channel by channel.
pub fn add_noise(channels: &mut [Vec<f64>], fraction: f64, seed: u64) {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    if fraction > 0.0 {
        for a in channels.iter_mut() {
            let rms = (a.iter().map(|x| x * x).sum::<f64>() / a.len().max(1) as f64).sqrt();
            for x in a.iter_mut() {
                let z: f64 = StandardNormal.sample(&mut rng);
                *x += fraction * rms * z;
            }
        }
    }
}

/// A magnetic pickup's tacho over `samples` samples: a sine from 0 to 5 V rising through 2.5 V at each
/// of `pulses_per_rev` pulses a revolution, `revs(k)` the shaft's revolutions at sample k.
pub fn pickup(samples: usize, pulses_per_rev: usize, revs: impl Fn(usize) -> f64) -> Vec<f64> {
    (0..samples).map(|k| 2.5 + 2.5 * (std::f64::consts::TAU * revs(k) * pulses_per_rev as f64).sin()).collect()
}
