//! What the simulated recordings share: the sample budget, positive values and sample rates, and the
//! context their coordinates resolve in.

use super::{Source, S};
use crate::error::Result;
use crate::recording;

/// The largest number of samples per channel accepted (about 100 MB of CSV per channel).
pub const MAX_SAMPLES: usize = 20_000_000;

/// The most samples per channel the memory budget allows for `channels` channels (raw and resampled, and
/// a time column), at most [`MAX_SAMPLES`].
pub(super) fn max_samples(limits: &super::budget::Limits, channels: usize) -> usize {
    let per_sample = 8.0 * 2.0 * (channels as f64 + 1.0);
    ((limits.memory_bytes / per_sample) as usize).min(MAX_SAMPLES)
}

pub(super) fn positive(src: &Source, v: &S<f64>, path: &str, what: &str) -> Result<f64> {
    if v.value.is_finite() && v.value > 0.0 {
        Ok(v.value)
    } else {
        Err(src.error(v, path, format!("must be a positive {what}, got {}", v.value), None))
    }
}

/// A sample rate: positive and at most [`recording::MAX_SAMPLE_RATE_HZ`].
pub(super) fn rate(src: &Source, v: &S<f64>, path: &str) -> Result<f64> {
    let fs = positive(src, v, path, "sample rate in Hz")?;
    if fs > recording::MAX_SAMPLE_RATE_HZ {
        return Err(src.error(
            v,
            path,
            format!(
                "{fs} Hz is beyond the {:e} Hz that any vibration instrument records",
                recording::MAX_SAMPLE_RATE_HZ
            ),
            Some("sample rates are in Hz, e.g. 1600".into()),
        ));
    }
    Ok(fs)
}

/// The context in which a simulated recording resolves its coordinates (`{body, dir}` errors located
/// at `at`).
pub(super) fn coordinate_ctx<'a>(
    id: &'a S<String>,
    src: &'a Source,
    at: &'a str,
    limits: &'a super::budget::Limits,
    plant: &'a crate::input::Plant,
    warnings: &'a std::cell::RefCell<Vec<String>>,
    files: &'a crate::input::files::Files,
) -> crate::input::CheckCtx<'a> {
    crate::input::CheckCtx {
        source: src,
        plant,
        at,
        kind: id,
        recordings: &[],
        limits,
        over: None,
        warnings,
        estimates: &[],
        identifications: &[],
        files,
    }
}
