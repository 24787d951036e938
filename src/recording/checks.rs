//! The checks every recording passes, whatever its format: finite, bounded samples; a plausible rate;
//! time stamps that rise without long gaps; and no channel name that means two channels.

use super::file_error;
use crate::error::{Error, Result};
use crate::recording::MAX_ABS_SAMPLE;
use crate::recording::MAX_SAMPLE_RATE_HZ;
use std::path::Path;

/// The error for a channel asked for by a name that several of the file's channels have: a lookup never
/// takes the first of them silently; `candidates` are the ways to name each one apart.
pub(super) fn ambiguous(path: &Path, what: &str, col: &str, kind: &str, candidates: &[String]) -> Error {
    file_error(
        path,
        0,
        format!("{what} asks for `{col}`, a name {} {kind} of the file have", candidates.len()),
        Some(&format!("name one of them: {}", candidates.join(", "))),
    )
}

/// The lowest sample rate accepted, Hz (one sample in about eleven days: slow loggers stay above it).
pub const MIN_SAMPLE_RATE_HZ: f64 = 1e-6;

/// The largest step between two time stamps, in multiples of their median step, before the stamps are
/// taken for a glitch or a gap (a logger paused, a stamp mistyped) rather than jitter.
pub const MAX_STEP_RATIO: f64 = 100.0;

/// Every sample of every channel a finite number within ±[`MAX_ABS_SAMPLE`] (after conversion to SI,
/// so an absurd unit factor is caught too), for every reader alike; the error names the file and the
/// channel.
pub(super) fn check_samples(path: &Path, names: &[String], cols: &[Vec<f64>]) -> Result<()> {
    for (name, c) in names.iter().zip(cols) {
        if let Some((k, v)) = c.iter().enumerate().find(|(_, v)| !(v.is_finite() && v.abs() <= MAX_ABS_SAMPLE)) {
            return Err(file_error(
                path,
                0,
                format!(
                    "channel `{name}`: sample {} is {} (in SI units), not a measured value (at most ±{} is read)",
                    k + 1,
                    crate::num::told(*v),
                    crate::num::short(MAX_ABS_SAMPLE)
                ),
                Some("the file is damaged, or its unit or scale factor is wrong"),
            ));
        }
    }
    Ok(())
}

/// A sample rate a file gives (its header, or its time stamps' mean), within what instruments record;
/// the error names the file, the rate and where it came from (`what`), and says what to check (`hint`).
pub(super) fn check_rate(path: &Path, rate: f64, what: &str, hint: &str) -> Result<()> {
    if rate.is_finite() && (MIN_SAMPLE_RATE_HZ..=MAX_SAMPLE_RATE_HZ).contains(&rate) {
        return Ok(());
    }
    Err(file_error(
        path,
        0,
        format!(
            "{what} give a sample rate of {} Hz, which no instrument records (read: {} Hz to {} Hz)",
            crate::num::told(rate),
            crate::num::short(MIN_SAMPLE_RATE_HZ),
            crate::num::short(MAX_SAMPLE_RATE_HZ)
        ),
        Some(hint),
    ))
}

/// Time stamps that are a time base: increasing, finite, with a mean rate instruments record, and no step
/// more than [`MAX_STEP_RATIO`] times the median step (one glitched stamp would otherwise stretch the whole
/// recording onto a grid of microhertz); the error names the samples and the times.
pub(super) fn check_stamps(path: &Path, t: &[f64], hint: &str) -> Result<()> {
    let short = crate::num::told;
    if let Some(k) = (1..t.len()).find(|&k| !(t[k].is_finite() && t[k - 1].is_finite() && t[k] > t[k - 1])) {
        return Err(file_error(
            path,
            0,
            format!(
                "the time stamps are not increasing at sample {} ({} s after {} s)",
                k + 1,
                short(t[k]),
                short(t[k - 1])
            ),
            Some("sort the samples by time and remove duplicates"),
        ));
    }
    let span = t[t.len() - 1] - t[0];
    check_rate(
        path,
        (t.len() - 1) as f64 / span,
        &format!("the {} time stamps over {} s", t.len(), short(span)),
        hint,
    )?;
    if t.len() >= 3 {
        let mut steps: Vec<f64> = t.windows(2).map(|w| w[1] - w[0]).collect();
        let (k, &widest) = steps.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1)).unwrap_or((0, &0.0));
        let mid = steps.len() / 2;
        let median = *steps.select_nth_unstable_by(mid, f64::total_cmp).1;
        if widest > MAX_STEP_RATIO * median {
            return Err(file_error(
                path,
                0,
                format!(
                    "the time stamps jump by {} s from sample {} ({} s) to sample {} ({} s), {} times their median step of {} s: a glitched stamp or a gap in the recording",
                    short(widest),
                    k + 1,
                    short(t[k]),
                    k + 2,
                    short(t[k + 1]),
                    short((widest / median).round()),
                    short(median)
                ),
                Some("correct the stamp, or split the recording at the gap into two recordings"),
            ));
        }
    }
    Ok(())
}
