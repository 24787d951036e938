//! WAV recordings (RIFF WAVE, PCM and float): every channel, scaled to ±1.

use super::{file_error, open_data, Raw, ReadSpec};
use crate::error::Result;
use crate::recording::MAX_ABS_SAMPLE;
use crate::recording::MAX_SAMPLE_RATE_HZ;
use std::path::Path;

/// Reads a WAV file: (sample rate, channels in `spec.channels` order; column = 1-based channel number).
pub fn read_wav(path: &Path, spec: &ReadSpec) -> Result<(f64, Vec<Vec<f64>>)> {
    let file = open_data(path, spec.max_bytes)?;
    let mut r = hound::WavReader::new(std::io::BufReader::new(file))
        .map_err(|e| file_error(path, 0, format!("cannot read the WAV file: {e}"), None))?;
    let h = r.spec();
    if h.sample_rate == 0 || h.sample_rate as f64 > MAX_SAMPLE_RATE_HZ {
        return Err(file_error(
            path,
            0,
            format!("declares a sample rate of {} Hz; allowed 1 Hz to {MAX_SAMPLE_RATE_HZ:e} Hz", h.sample_rate),
            Some("the WAV header is corrupt"),
        ));
    }
    let nch = h.channels as usize;
    let mut idx = Vec::new();
    for (name, col) in spec.channels {
        match col.parse::<usize>().ok().filter(|&k| k >= 1 && k <= nch) {
            Some(k) => idx.push(k - 1),
            None => {
                return Err(file_error(
                    path,
                    0,
                    format!("channel `{name}` asks for `{col}`; the WAV file has channels 1 to {nch}"),
                    None,
                ))
            }
        }
    }
    if r.len() as usize / nch.max(1) > spec.max_rows {
        return Err(file_error(path, 0, format!("has more than {} samples per channel", spec.max_rows), None));
    }
    let mut cols = vec![Vec::new(); idx.len()];
    let scale = match h.sample_format {
        hound::SampleFormat::Float => 1.0,
        hound::SampleFormat::Int => 1.0 / (1u64 << (h.bits_per_sample.max(1) - 1)) as f64,
    };
    let mut push = |k: usize, v: f64| {
        let ch = k % nch;
        for (c, &i) in idx.iter().enumerate() {
            if i == ch {
                cols[c].push(v);
            }
        }
    };
    match h.sample_format {
        hound::SampleFormat::Float => {
            for (k, s) in r.samples::<f32>().enumerate() {
                let v = s.map_err(|e| file_error(path, 0, format!("corrupt WAV data: {e}"), None))? as f64;
                if !(v.is_finite() && v.abs() <= MAX_ABS_SAMPLE) {
                    return Err(file_error(
                        path,
                        0,
                        format!("sample {} of channel {} is {v}, not a finite number", k / nch + 1, k % nch + 1),
                        Some("NaN and infinite samples are not allowed in recordings"),
                    ));
                }
                push(k, v);
            }
        }
        hound::SampleFormat::Int => {
            for (k, s) in r.samples::<i32>().enumerate() {
                push(k, s.map_err(|e| file_error(path, 0, format!("corrupt WAV data: {e}"), None))? as f64 * scale);
            }
        }
    }
    if cols.first().map_or(0, |c| c.len()) < 2 {
        return Err(file_error(path, 0, "the WAV file has fewer than two samples", None));
    }
    Ok((h.sample_rate as f64, cols))
}

/// A WAV recording.
pub(super) fn read_recording(path: &Path, spec: &ReadSpec) -> Result<Raw> {
    Raw::sampled(path, read_wav(path, spec)?)
}
