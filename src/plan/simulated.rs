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

/// The tacho channel's name (`tacho_channel`, default `tacho`), refused where a channel of the recording
/// (a `noun` in `section`) has it.
pub(super) fn tacho_name<'a>(
    src: &Source,
    given: Option<&S<String>>,
    mut names: impl Iterator<Item = &'a String>,
    anchor: &S<impl Sized>,
    (at, section, noun): (&str, &str, &str),
) -> Result<String> {
    let tacho = given.map_or("tacho".to_string(), |t| t.value.clone());
    if names.any(|x| *x == tacho) {
        return Err(src.error(
            anchor,
            format!("{at}.{section}.{tacho}"),
            format!("`{tacho}` is the tacho channel's name"),
            Some(format!("rename the {noun}, or give `tacho_channel:` another name")),
        ));
    }
    Ok(tacho)
}

/// Tacho pulses a revolution (default 1): 1 to 4096, with at least 4 samples a pulse at `top_rpm`.
pub(super) fn pulses_per_rev(src: &Source, given: Option<&S<usize>>, at: &str, fs: f64, top_rpm: f64) -> Result<usize> {
    match given {
        Some(p) if !(1..=4096).contains(&p.value) || fs < 4.0 * p.value as f64 * top_rpm / 60.0 => Err(src.error(
            p,
            format!("{at}.pulses_per_rev"),
            format!(
                "must be 1 to 4096 with at least 4 samples a pulse ({} at {fs} Hz), got {}",
                (fs * 60.0 / (4.0 * top_rpm)).floor(),
                p.value
            ),
            None,
        )),
        Some(p) => Ok(p.value),
        None => Ok(1),
    }
}

/// A fraction from 0 to 1 (`default` where none is given).
pub(super) fn unit_fraction(src: &Source, given: Option<&S<f64>>, at: &str, default: f64) -> Result<f64> {
    match given {
        Some(v) if v.value.is_finite() && (0.0..=1.0).contains(&v.value) => Ok(v.value),
        Some(v) => Err(src.error(v, at, format!("must be a fraction from 0 to 1, got {}", v.value), None)),
        None => Ok(default),
    }
}

/// A simulated acceleration channel: its name, its samples and its UFF DOF (node name, node, direction).
pub(super) type Channel = (String, Vec<f64>, (String, i64, i32));

/// A simulated recording of acceleration channels (each with its UFF DOF) and a tacho, written beside the
/// report where `write` asks.
pub(super) fn accelerations_and_tacho(
    id: &S<String>,
    write: bool,
    source: &str,
    fs: f64,
    channels: Vec<Channel>,
    tacho: (String, Vec<f64>),
    condition: std::collections::BTreeMap<String, f64>,
) -> recording::Recording {
    let mut dofs: Vec<(String, i64, i32)> = channels.iter().map(|c| c.2.clone()).collect();
    dofs.push(("tacho".into(), 1, 0));
    let mut axes: Vec<(i32, &str, &str)> = channels.iter().map(|_| (12, "Acceleration", "m/s^2")).collect();
    axes.push((1, "Tacho", "V"));
    let mut chans: Vec<(String, Vec<f64>)> = channels.into_iter().map(|c| (c.0, c.1)).collect();
    chans.push(tacho);
    recording::Recording {
        id: id.value.clone(),
        sample_rate_hz: fs,
        achieved_rate_hz: None,
        channels: chans,
        condition,
        source: source.into(),
        file: None,
        warnings: Vec::new(),
        files: Vec::new(),
    }
    .written(write, &dofs, &axes)
}
