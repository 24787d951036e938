//! Axivity AX3/AX6 `.cwa` files (the wireless MEMS accelerometers of thesis chapter 6), read as the Open
//! Movement project documents them (`cwa.h`, and its `openmovement` loader): a 1024-byte header block (`MD`,
//! hardware type, the configured rate code at byte 36) and 512-byte data blocks (`AX`, length 508): at
//! byte 4 a 15-bit fraction of a second (top bit set), 14 the packed date-time (year − 2000, month, day,
//! hour, minute, second in 6/4/5/5/6/6 bits), 18 the light word whose top three bits give the accelerometer
//! unit (1 g = 2^(8 + n)), 24 the rate code (3200 / 2^(15 − (code & 15)) Hz), 25 axes and packing (3 axes
//! packed as 10-bit values with a shared 2-bit exponent in one 32-bit word, or 16-bit values; 6 axes: gyro
//! then accelerometer), 26 the index of the sample the time stamp belongs to, 28 the sample count, 30 the
//! samples, and a 16-bit word sum of zero over the block.
//!
//! The time base is the loggers' own. Each block's time stamp anchors one sample; [`Cwa::time`] gives
//! every sample the time Open Movement's loader gives it, interpolated between the anchors of neighbouring
//! blocks (and, where the loader holds the last samples at the last anchor, extrapolated at the last
//! blocks' rate). As a recording, the samples are taken as they were sampled: evenly, by the sensor's own
//! clock, at the anchors' mean rate [`Cwa::rate_hz`] (the thesis's "number of the sampled data points
//! divided by the sampled time", section 6.2), which differs from the configured rate. They are not
//! interpolated onto a grid of that rate: an AX3 of older firmware stamps whole seconds only, so the
//! anchors jitter by up to a sample and the local rate between neighbouring blocks by ±1/120 (98 to 99.5 Hz
//! on a 100 Hz logger), and linear interpolation through that jitter loses up to 14 % of the power at a
//! tenth of the rate (−12 % at 12 Hz of a 98.5 Hz recording, measured on Open Movement's own example file).
//! Where the anchors depart from one steady rate by more than [`MAX_CLOCK_DEPARTURE_S`] (a pause in
//! logging, a clock reset), the time stamps are used instead and resampled, so a gap is found and named.
//! Accelerations are converted from g to m/s², gyro rates from °/s to rad/s.

use crate::error::Result;
use crate::recording::file_error;
use crate::recording::ReadSpec;
use std::path::Path;

/// Standard gravity, m/s² per g.
pub const G: f64 = 9.80665;

/// The largest departure of the block time stamps from one steady rate, s, for which the samples are taken
/// as evenly spaced (a logger's clock drifts by tens of milliseconds over minutes; a pause is seconds).
pub const MAX_CLOCK_DEPARTURE_S: f64 = 1.0;

/// A `.cwa` file's samples.
#[derive(Debug, Clone, PartialEq)]
pub struct Cwa {
    /// Hardware: `AX3` or `AX6`.
    pub device: &'static str,
    /// The configured rate, Hz.
    pub configured_rate_hz: f64,
    /// Time of every sample from the first, s, as Open Movement's loader gives it.
    pub time: Vec<f64>,
    /// The rate of the sensor's clock: samples between the first and the last block time stamp over the
    /// time between them, Hz (the configured rate where the file has one block).
    pub rate_hz: f64,
    /// The largest departure of a block's time stamp from the steady rate `rate_hz`, s.
    pub clock_departure_s: f64,
    /// Channels by name: `x`, `y`, `z` (m/s²), and for six axes `gx`, `gy`, `gz` (rad/s).
    pub channels: Vec<(&'static str, Vec<f64>)>,
}

/// The seconds since 2000-01-01 of a packed CWA date-time (`YYYYYYMM MMDDDDDh hhhhmmmm mmssssss`).
pub fn seconds(packed: u32) -> Option<i64> {
    let year = 2000 + ((packed >> 26) & 0x3f) as i64;
    let month = ((packed >> 22) & 0x0f) as i64;
    let day = ((packed >> 17) & 0x1f) as i64;
    let (h, m, s) = (((packed >> 12) & 0x1f) as i64, ((packed >> 6) & 0x3f) as i64, (packed & 0x3f) as i64);
    if !(1..=12).contains(&month) || day < 1 || h > 23 || m > 59 || s > 59 {
        return None;
    }
    // Days from 2000-01-01 (civil-from-days inverse, Howard Hinnant's algorithm).
    let (y, mo) = if month <= 2 { (year - 1, month + 9) } else { (year, month - 3) };
    let era = y.div_euclid(400);
    let yoe = y - era * 400;
    let doy = (153 * mo + 2) / 5 + day - 1;
    let doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    let days = era * 146097 + doe - 730425; // 730425: days from 0000-03-01 to 2000-01-01
    Some(((days * 24 + h) * 60 + m) * 60 + s)
}

fn u16le(b: &[u8], i: usize) -> u16 {
    u16::from_le_bytes([b[i], b[i + 1]])
}

fn u32le(b: &[u8], i: usize) -> u32 {
    u32::from_le_bytes([b[i], b[i + 1], b[i + 2], b[i + 3]])
}

/// The samples of a `.cwa` file's bytes (at most `max` samples).
#[allow(clippy::too_many_lines)] // 139 lines: to be split (issue #34, item 7)
pub fn read(path: &Path, b: &[u8], max: usize) -> Result<Cwa> {
    let bad = |block: Option<usize>, m: String| {
        let at = block.map(|k| format!("block {} (byte {}): ", k + 1, 1024 + 512 * k)).unwrap_or_default();
        super::file_error(
            path,
            0,
            format!("{at}{m}"),
            Some("a .cwa file as an AX3 or AX6 logger writes it (OmGui exports it unchanged)"),
        )
    };
    if b.len() < 1024 || &b[0..2] != b"MD" {
        return Err(bad(None, "is not an Axivity .cwa file (no `MD` header block)".into()));
    }
    let device = match b[4] {
        0x00 | 0xff | 0x17 => "AX3",
        0x64 => "AX6",
        other => return Err(bad(None, format!("hardware type 0x{other:02x} is neither an AX3 nor an AX6"))),
    };
    let rate_of = |code: u8| 3200.0 / (1u32 << (15 - (code & 0x0f)).min(15)) as f64;
    let configured = rate_of(b[36]);
    let data = &b[1024..];
    if !data.len().is_multiple_of(512) {
        return Err(bad(
            None,
            format!("its data is {} bytes, not whole 512-byte blocks: the file is truncated", data.len()),
        ));
    }
    let nblocks = data.len() / 512;
    if nblocks == 0 {
        return Err(bad(None, "holds no data blocks".into()));
    }
    let mut anchors: Vec<(f64, f64)> = Vec::new(); // (sample index, time from the first anchor's second)
    let mut first_second: Option<i64> = None;
    let mut axes: Option<(usize, bool)> = None;
    let mut raw: Vec<[f64; 6]> = Vec::new();
    for k in 0..nblocks {
        let blk = &data[512 * k..512 * (k + 1)];
        if &blk[0..2] != b"AX" || u16le(blk, 2) != 508 {
            return Err(bad(Some(k), "is not a data block (`AX`, length 508)".into()));
        }
        let sum = (0..256).fold(0u16, |s, i| s.wrapping_add(u16le(blk, 2 * i)));
        if sum != 0 {
            return Err(bad(Some(k), "fails its checksum: the file is corrupt".into()));
        }
        let nab = blk[25];
        let (n_axes, packed) = ((nab >> 4) as usize, nab & 0x0f == 0);
        match axes {
            None => axes = Some((n_axes, packed)),
            Some(a) if a != (n_axes, packed) => {
                return Err(bad(Some(k), "changes the number of axes or the packing".into()))
            }
            _ => {}
        }
        if !(n_axes == 3 || (n_axes == 6 && !packed)) || (!packed && nab & 0x0f != 2) {
            return Err(bad(
                Some(k),
                format!(
                    "has axes/packing code 0x{nab:02x}; gearlab reads 3 axes (packed or 16-bit) and 6 axes (16-bit)"
                ),
            ));
        }
        let count = u16le(blk, 28) as usize;
        let per = if packed { 4 } else { 2 * n_axes };
        if count * per > 480 {
            return Err(bad(Some(k), format!("announces {count} samples, more than its 480 bytes hold")));
        }
        if raw.len() + count > max {
            return Err(bad(Some(k), format!("the file holds more than {max} samples")));
        }
        let light = u16le(blk, 18);
        let accel_unit = (1u32 << (8 + ((light >> 13) & 0x07))) as f64;
        let gyro_range =
            if (light >> 10) & 0x07 != 0 { 8000.0 / (1u32 << ((light >> 10) & 0x07)) as f64 } else { 2000.0 };
        let rate = rate_of(blk[24]);
        // The time stamp and the sample it belongs to.
        let Some(sec) = seconds(u32le(blk, 14)) else {
            return Err(bad(Some(k), format!("has an invalid time stamp 0x{:08x}", u32le(blk, 14))));
        };
        let frac = u16le(blk, 4);
        let mut offset = i16::from_le_bytes([blk[26], blk[27]]) as f64;
        let mut t = 0.0;
        if frac & 0x8000 != 0 {
            let f16 = ((frac & 0x7fff) as u64) << 1;
            // Undo the backwards-compatible shift of the offset (as `openmovement` does).
            offset += ((f16 * rate as u64) >> 16) as f64;
            t = f16 as f64 / 65536.0;
        }
        let s0 = *first_second.get_or_insert(sec);
        anchors.push((raw.len() as f64 + offset, (sec - s0) as f64 + t));
        for i in 0..count {
            let at = 30 + i * per;
            let mut v = [0.0; 6];
            if packed {
                let w = u32le(blk, at);
                let e = w >> 30;
                let axis = |shift: u32| (((((w >> shift) & 0x3ff) ^ 0x200) as i32 - 0x200) << e) as f64;
                v[0] = axis(0) / accel_unit * G;
                v[1] = axis(10) / accel_unit * G;
                v[2] = axis(20) / accel_unit * G;
            } else {
                let val = |j: usize| i16::from_le_bytes([blk[at + 2 * j], blk[at + 2 * j + 1]]) as f64;
                if n_axes == 3 {
                    for (j, x) in v.iter_mut().take(3).enumerate() {
                        *x = val(j) / accel_unit * G;
                    }
                } else {
                    // Gyro first (32768 = range °/s), then the accelerometer.
                    for j in 0..3 {
                        v[3 + j] = val(j) * gyro_range / 32768.0 * std::f64::consts::PI / 180.0;
                        v[j] = val(3 + j) / accel_unit * G;
                    }
                }
            }
            raw.push(v);
        }
    }
    let n = raw.len();
    if n < 2 {
        return Err(bad(None, "holds fewer than two samples".into()));
    }
    if anchors.windows(2).any(|w| !(w[1].0 > w[0].0 && w[1].1 > w[0].1)) {
        return Err(bad(None, "its block time stamps do not increase".into()));
    }
    // Every sample's time between the anchors of its neighbouring blocks.
    let mut time = Vec::with_capacity(n);
    let mut j = 0;
    for i in 0..n {
        let x = i as f64;
        while j + 2 < anchors.len() && anchors[j + 1].0 < x {
            j += 1;
        }
        let (a, b2) = if anchors.len() == 1 {
            (anchors[0], (anchors[0].0 + 1.0, anchors[0].1 + 1.0 / configured))
        } else {
            (anchors[j], anchors[j + 1])
        };
        time.push(a.1 + (x - a.0) * (b2.1 - a.1) / (b2.0 - a.0));
    }
    let t0 = time[0];
    time.iter_mut().for_each(|t| *t -= t0);
    let (first, last) = (anchors[0], anchors[anchors.len() - 1]);
    let rate_hz = if anchors.len() > 1 { (last.0 - first.0) / (last.1 - first.1) } else { configured };
    let clock_departure_s =
        anchors.iter().map(|a| (a.1 - first.1 - (a.0 - first.0) / rate_hz).abs()).fold(0.0, f64::max);
    let (n_axes, _) = axes.unwrap_or((3, true));
    let names: &[&'static str] = if n_axes == 6 { &["x", "y", "z", "gx", "gy", "gz"] } else { &["x", "y", "z"] };
    let channels = names.iter().enumerate().map(|(c, name)| (*name, raw.iter().map(|v| v[c]).collect())).collect();
    Ok(Cwa { device, configured_rate_hz: configured, time, rate_hz, clock_departure_s, channels })
}

/// Reads a `.cwa` file of at most `max_bytes` (checked before it is read).
pub fn read_file(path: &Path, max_bytes: u64, max: usize) -> Result<Cwa> {
    let bytes = super::read_data_file(path, max_bytes, "cannot read the .cwa file")?;
    read(path, &bytes, max)
}

/// The file and the chosen axes of an Axivity `.cwa` file (`x`, `y`, `z` in m/s², `gx`, `gy`, `gz` in
/// rad/s, or their 1-based numbers).
fn read_cwa_columns(path: &Path, spec: &ReadSpec) -> Result<(Cwa, Vec<Vec<f64>>)> {
    let c = read_file(path, spec.max_bytes, spec.max_rows)?;
    let names: Vec<&str> = c.channels.iter().map(|c| c.0).collect();
    let mut cols = Vec::new();
    for (name, col) in spec.channels {
        let k = names
            .iter()
            .position(|n| n == col)
            .or_else(|| col.parse::<usize>().ok().filter(|&k| k >= 1 && k <= names.len()).map(|k| k - 1));
        match k {
            Some(k) => cols.push(c.channels[k].1.clone()),
            None => {
                return Err(file_error(
                    path,
                    0,
                    format!("channel `{name}` asks for `{col}`, which this {} file does not have", c.device),
                    Some(&format!("its axes: {} (or 1 to {})", names.join(", "), names.len())),
                ))
            }
        }
    }
    Ok((c, cols))
}

/// A CWA recording: the samples evenly spaced at the sensor clock's rate, or on their time stamps where
/// the clock departs from a steady rate by more than [`MAX_CLOCK_DEPARTURE_S`].
pub(super) fn read_recording(path: &Path, spec: &ReadSpec) -> Result<super::Raw> {
    let (c, cols) = read_cwa_columns(path, spec)?;
    if c.clock_departure_s > MAX_CLOCK_DEPARTURE_S {
        return Ok(super::Raw::columns((Some(c.time), cols), spec));
    }
    let mut raw = super::Raw::sampled(path, (c.rate_hz, cols))?;
    raw.provenance = Some(format!(
        "{}, configured at {} Hz; its clock ran at {} Hz (the block time stamps' mean rate; steady to {} ms)",
        c.device,
        crate::num::short(c.configured_rate_hz),
        crate::num::sig(c.rate_hz, 6),
        crate::num::short(1e3 * c.clock_departure_s)
    ));
    Ok(raw)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn packed_date_times_count_seconds_from_2000() {
        // 2000-01-01 00:00:00 and 2024-02-29 12:34:56 (a leap day).
        let pack = |y: u32, mo: u32, d: u32, h: u32, mi: u32, s: u32| {
            ((y - 2000) << 26) | (mo << 22) | (d << 17) | (h << 12) | (mi << 6) | s
        };
        assert_eq!(seconds(pack(2000, 1, 1, 0, 0, 0)), Some(0));
        // 2024-02-29 is day 8825 after 2000-01-01 (datetime(2024,2,29) - datetime(2000,1,1)).
        assert_eq!(seconds(pack(2024, 2, 29, 12, 34, 56)), Some(8825 * 86400 + 12 * 3600 + 34 * 60 + 56));
        assert_eq!(seconds(pack(2024, 13, 1, 0, 0, 0)), None);
    }

    #[test]
    fn a_file_without_its_header_is_refused() {
        let e = read(Path::new("x.cwa"), &[0u8; 2048], 100).unwrap_err().to_string();
        assert!(e.contains("not an Axivity"), "{e}");
    }
}
