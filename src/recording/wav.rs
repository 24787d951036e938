//! WAV recordings, read in one streaming pass that keeps only the requested channels, every variant that
//! acquisition software and audio tools write (as `scipy.io.wavfile` reads them):
//!
//! - containers `RIFF` (little-endian), `RIFX` (big-endian: sizes and samples) and `RF64` (EBU Tech 3306:
//!   the sizes above 4 GiB in a `ds64` chunk);
//! - `fmt ` tags PCM (1), IEEE float (3) and `WAVE_FORMAT_EXTENSIBLE` (0xFFFE, the format in the first two
//!   bytes of its sub-format GUID);
//! - integer samples in containers of 1 to 8 bytes (the block align over the channels), of any valid bit
//!   depth up to the container's (12, 20, 24-in-32, 36 …): the valid bits are left-justified, so a sample is
//!   its container's value over 2^(8·bytes − 1), and ±1 is full scale at any depth; 8-bit samples are
//!   unsigned (offset 128), all others two's complement;
//! - float samples of 32 or 64 bits, as they are.
//!
//! A data chunk cut short by the end of the file (a recorder that stopped) is read up to its last whole
//! frame, with a warning, as scipy does. Compressed formats (μ-law, A-law, ADPCM, MPEG) are refused by name.

use super::{file_error, open_data, Raw, ReadSpec};
use crate::error::Result;
use crate::recording::MAX_ABS_SAMPLE;
use crate::recording::MAX_SAMPLE_RATE_HZ;
use std::io::Read;
use std::path::Path;

/// What a WAV header says.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WavFormat {
    /// The container: `RIFF`, `RIFX` or `RF64`.
    pub container: &'static str,
    /// Whether samples are IEEE floats (else integers).
    pub float: bool,
    /// Channels.
    pub channels: usize,
    /// Sample rate, Hz.
    pub sample_rate: u32,
    /// Bytes of one sample's container.
    pub bytes: usize,
    /// Its valid bits.
    pub bits: u16,
    /// Whether sizes and samples are big-endian (`RIFX`).
    pub big: bool,
}

/// The name of a `fmt ` tag gearlab does not read.
fn format_name(tag: u16) -> String {
    match tag {
        2 => "Microsoft ADPCM (format 2)".into(),
        6 => "A-law (format 6)".into(),
        7 => "μ-law (format 7)".into(),
        0x11 => "IMA ADPCM (format 0x11)".into(),
        0x50 | 0x55 => format!("MPEG audio (format 0x{tag:x})"),
        t => format!("format 0x{t:04x}"),
    }
}

/// A reader of the file's chunks.
struct Chunks<R> {
    r: R,
    big: bool,
}

impl<R: Read> Chunks<R> {
    fn u16(&self, b: &[u8]) -> u16 {
        let a = [b[0], b[1]];
        if self.big {
            u16::from_be_bytes(a)
        } else {
            u16::from_le_bytes(a)
        }
    }

    fn u32(&self, b: &[u8]) -> u32 {
        let a = [b[0], b[1], b[2], b[3]];
        if self.big {
            u32::from_be_bytes(a)
        } else {
            u32::from_le_bytes(a)
        }
    }

    /// Fills `buf`; the number of bytes read (fewer only at the end of the file).
    fn fill(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        let mut n = 0;
        while n < buf.len() {
            match self.r.read(&mut buf[n..]) {
                Ok(0) => break,
                Ok(k) => n += k,
                Err(e) if e.kind() == std::io::ErrorKind::Interrupted => {}
                Err(e) => return Err(e),
            }
        }
        Ok(n)
    }

    /// Skips `n` bytes; whether they were all there.
    fn skip(&mut self, n: u64) -> std::io::Result<bool> {
        let got = std::io::copy(&mut (&mut self.r).take(n), &mut std::io::sink())?;
        Ok(got == n)
    }
}

/// The format a `fmt ` chunk's bytes `d` declare (at least 16 of them), checked.
fn fmt_chunk<R: Read>(path: &Path, c: &Chunks<R>, d: &[u8], container: &'static str) -> Result<WavFormat> {
    let bad = |m: String| file_error(path, 0, m, Some("a RIFF/RIFX/RF64 WAVE file of PCM or float samples"));
    let mut tag = c.u16(&d[0..2]);
    let channels = c.u16(&d[2..4]) as usize;
    let sample_rate = c.u32(&d[4..8]);
    let byte_rate = c.u32(&d[8..12]);
    let align = c.u16(&d[12..14]) as usize;
    let mut bits = c.u16(&d[14..16]);
    if tag == 0xfffe {
        if d.len() < 40 {
            return Err(bad("has a WAVE_FORMAT_EXTENSIBLE `fmt ` chunk shorter than 40 bytes".into()));
        }
        let valid = c.u16(&d[18..20]);
        if valid != 0 {
            bits = valid;
        }
        // The format code is the low 16 bits of the GUID's first field (in the file's byte order).
        tag = (c.u32(&d[24..28]) & 0xffff) as u16;
    }
    if tag != 1 && tag != 3 {
        return Err(file_error(
            path,
            0,
            format!("is a WAV file of {}, which gearlab does not read", format_name(tag)),
            Some("convert it to PCM or float samples first, e.g. `sox in.wav -e signed-integer -b 24 out.wav`"),
        ));
    }
    if channels == 0 || align == 0 || !align.is_multiple_of(channels) {
        return Err(bad(format!(
            "declares {channels} channels in frames of {align} bytes (a whole number of bytes per channel is needed)"
        )));
    }
    let bytes = align / channels;
    if !(1..=8).contains(&bytes) || bits == 0 || usize::from(bits) > 8 * bytes {
        return Err(bad(format!(
            "declares {bits} bits per sample in {bytes}-byte containers (1 to 8 bytes, at most 8 bits each)"
        )));
    }
    if tag == 3 && bytes != 4 && bytes != 8 {
        return Err(bad(format!("declares float samples of {} bits (32 or 64)", 8 * bytes)));
    }
    if sample_rate == 0 || sample_rate as f64 > MAX_SAMPLE_RATE_HZ {
        return Err(file_error(
            path,
            0,
            format!("declares a sample rate of {sample_rate} Hz; allowed 1 Hz to {MAX_SAMPLE_RATE_HZ:e} Hz"),
            Some("the WAV header is corrupt"),
        ));
    }
    if u64::from(byte_rate) != u64::from(sample_rate) * align as u64 {
        return Err(bad(format!(
                "is inconsistent: its byte rate {byte_rate} is not its sample rate {sample_rate} Hz × its {align}-byte frames"
            )));
    }
    Ok(WavFormat { container, float: tag == 3, channels, sample_rate, bytes, bits, big: c.big })
}

/// The header up to the first byte of the samples: the format, the data chunk's length in bytes, and
/// the reader positioned at its first byte.
/// A WAV file's format and the bytes of its data the file holds (the data chunk's size, or less where the
/// file ends first), from its chunks' headers (`gearlab inspect`).
pub(super) fn format_of(path: &Path, f: std::fs::File) -> Result<(WavFormat, u64, bool)> {
    use std::io::Seek;
    let size = f.metadata().map_err(|e| super::read_error(path, "cannot read the WAV file", e))?.len();
    let (w, n, mut c) = header(path, f)?;
    let at = c.r.stream_position().map_err(|e| super::read_error(path, "cannot read the WAV file", e))?;
    let held = n.min(size.saturating_sub(at));
    Ok((w, held, held < n))
}

fn header<R: Read>(path: &Path, r: R) -> Result<(WavFormat, u64, Chunks<R>)> {
    let bad = |m: String| file_error(path, 0, m, Some("a RIFF/RIFX/RF64 WAVE file of PCM or float samples"));
    let io = |e: std::io::Error| super::read_error(path, "cannot read the WAV file", e);
    let mut c = Chunks { r, big: false };
    let mut riff = [0u8; 12];
    if c.fill(&mut riff).map_err(io)? < 12 || &riff[8..12] != b"WAVE" {
        return Err(bad("is not a WAV file (no `RIFF`, `RIFX` or `RF64` … `WAVE` header)".into()));
    }
    let container = match &riff[0..4] {
        b"RIFF" => "RIFF",
        b"RIFX" => "RIFX",
        b"RF64" | b"BW64" => "RF64",
        other => return Err(bad(format!("is not a WAV file (it starts with {:?})", String::from_utf8_lossy(other)))),
    };
    c.big = container == "RIFX";
    let mut ds64_data: Option<u64> = None;
    let mut fmt: Option<WavFormat> = None;
    loop {
        let mut head = [0u8; 8];
        let got = c.fill(&mut head).map_err(io)?;
        if got == 0 {
            return Err(bad(
                "holds no `data` chunk: the file ends after its header (truncated, or no samples were written)".into(),
            ));
        }
        if got < 8 {
            return Err(bad("ends inside a chunk header before any `data` chunk: the file is truncated".into()));
        }
        let id = [head[0], head[1], head[2], head[3]];
        let size32 = c.u32(&head[4..8]);
        match &id {
            b"ds64" => {
                let mut d = vec![0u8; (size32 as usize).clamp(0, 4096)];
                if size32 < 24 || c.fill(&mut d).map_err(io)? < d.len() {
                    return Err(bad("has a `ds64` chunk shorter than its 24 bytes of sizes".into()));
                }
                c.skip(u64::from(size32) - d.len() as u64 + u64::from(size32 % 2)).map_err(io)?;
                ds64_data = Some(u64::from_le_bytes(d[8..16].try_into().unwrap_or_default()));
            }
            b"fmt " => {
                if size32 < 16 {
                    return Err(bad(format!("has a `fmt ` chunk of {size32} bytes (at least 16)")));
                }
                let mut d = vec![0u8; (size32 as usize).min(4096)];
                if c.fill(&mut d).map_err(io)? < d.len() {
                    return Err(bad("ends inside its `fmt ` chunk: the file is truncated".into()));
                }
                c.skip(u64::from(size32) - d.len() as u64 + u64::from(size32 % 2)).map_err(io)?;
                fmt = Some(fmt_chunk(path, &c, &d, container)?);
            }
            b"data" => {
                let Some(f) = fmt else {
                    return Err(bad("has its `data` chunk before its `fmt ` chunk".into()));
                };
                let len = match (container, size32) {
                    ("RF64", 0xffff_ffff) => ds64_data
                        .ok_or_else(|| bad("is an RF64 file without the `ds64` chunk that gives its size".into()))?,
                    _ => u64::from(size32),
                };
                return Ok((f, len, c));
            }
            _ => {
                if !c.skip(u64::from(size32) + u64::from(size32 % 2)).map_err(io)? {
                    return Err(bad(format!(
                        "ends inside its `{}` chunk before any `data` chunk: the file is truncated",
                        String::from_utf8_lossy(&id)
                    )));
                }
            }
        }
    }
}

/// A sample's value (full scale ±1 for integers) from its container's bytes.
fn sample(f: &WavFormat, b: &[u8]) -> f64 {
    let mut a = [0u8; 8];
    // Into the top bytes of a little-endian u64, so the sign is the container's top bit.
    let n = f.bytes;
    if f.big {
        for (i, &v) in b.iter().enumerate() {
            a[7 - i] = v;
        }
    } else {
        a[8 - n..].copy_from_slice(b);
    }
    if f.float {
        return if n == 4 { f32::from_le_bytes([a[4], a[5], a[6], a[7]]) as f64 } else { f64::from_le_bytes(a) };
    }
    if n == 1 {
        return (a[7] as f64 - 128.0) / 128.0;
    }
    // Two's complement in the top n bytes: as an i64 it is the value × 2^(64 − 8n), full scale 2^63.
    i64::from_le_bytes(a) as f64 / 9_223_372_036_854_775_808.0
}

/// Reads a WAV file: (its format, the channels in `spec.channels` order (column = 1-based channel number),
/// and a warning where the data ends early).
pub fn read_wav_file(path: &Path, spec: &ReadSpec) -> Result<(WavFormat, Vec<Vec<f64>>, Option<String>)> {
    let file = std::io::BufReader::with_capacity(1 << 16, open_data(path, spec.max_bytes)?);
    let (f, len, mut c) = header(path, file)?;
    let nch = f.channels;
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
    let frame = f.bytes * nch;
    // A size of 2^32 − 1 outside RF64: a recorder that streamed without coming back to write it; the data
    // runs to the end of the file.
    let to_end = len == u64::from(u32::MAX) && f.container != "RF64";
    let frames = if to_end { spec.max_rows as u64 + 1 } else { len / frame as u64 };
    if frames > spec.max_rows as u64 && !to_end {
        return Err(file_error(path, 0, format!("has more than {} samples per channel", spec.max_rows), None));
    }
    let cap = if to_end { 1 << 16 } else { frames as usize };
    let mut cols: Vec<Vec<f64>> = idx.iter().map(|_| Vec::with_capacity(cap)).collect();
    // About 1 MiB of frames at a time, whatever the frame (up to 65535 bytes).
    let per = ((1usize << 20) / frame).clamp(1, 4096);
    let mut buf = vec![0u8; frame * per];
    let mut read = 0u64;
    while read < frames {
        let want = usize::try_from(frames - read).unwrap_or(usize::MAX).min(per);
        let got =
            c.fill(&mut buf[..want * frame]).map_err(|e| super::read_error(path, "cannot read the WAV file", e))?;
        let whole = got / frame;
        for fr in buf[..whole * frame].chunks_exact(frame) {
            for (col, &i) in cols.iter_mut().zip(&idx) {
                let v = sample(&f, &fr[i * f.bytes..(i + 1) * f.bytes]);
                if !(v.is_finite() && v.abs() <= MAX_ABS_SAMPLE) {
                    return Err(file_error(
                        path,
                        0,
                        format!("sample {} of channel {} is {v}, not a finite number", read + 1, i + 1),
                        Some("NaN and infinite samples are not allowed in recordings"),
                    ));
                }
                col.push(v);
            }
            read += 1;
        }
        if whole < want {
            break;
        }
    }
    if read > spec.max_rows as u64 {
        return Err(file_error(path, 0, format!("has more than {} samples per channel", spec.max_rows), None));
    }
    let short = (read < frames && !to_end).then(|| {
        format!(
            "the WAV file's data chunk announces {frames} samples per channel but the file ends after {read}: the {read} were read"
        )
    });
    if cols.first().map_or(0, |c| c.len()) < 2 {
        return Err(file_error(path, 0, "the WAV file has fewer than two samples", None));
    }
    Ok((f, cols, short))
}

/// Reads a WAV file: (sample rate, channels in `spec.channels` order; column = 1-based channel number).
pub fn read_wav(path: &Path, spec: &ReadSpec) -> Result<(f64, Vec<Vec<f64>>)> {
    let (f, cols, _) = read_wav_file(path, spec)?;
    Ok((f.sample_rate as f64, cols))
}

/// A WAV recording.
pub(super) fn read_recording(path: &Path, spec: &ReadSpec) -> Result<Raw> {
    let (f, cols, short) = read_wav_file(path, spec)?;
    let mut raw = Raw::sampled(path, (f.sample_rate as f64, cols))?;
    raw.warnings.extend(short);
    Ok(raw)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn fmt(bytes: usize, float: bool, big: bool) -> WavFormat {
        WavFormat { container: "RIFF", float, channels: 1, sample_rate: 8000, bytes, bits: 8 * bytes as u16, big }
    }

    #[test]
    fn samples_are_full_scale_at_every_container_size() {
        // The most negative value of every container is −1; 8-bit samples are offset by 128.
        for n in 2..=8 {
            let mut b = vec![0u8; n];
            b[n - 1] = 0x80;
            assert_eq!(sample(&fmt(n, false, false), &b), -1.0, "{n} bytes");
            b.reverse();
            assert_eq!(sample(&fmt(n, false, true), &b), -1.0, "{n} bytes, big-endian");
        }
        assert_eq!(sample(&fmt(1, false, false), &[0]), -1.0);
        assert_eq!(sample(&fmt(1, false, false), &[192]), 0.5);
        // 0x4000 in 16 bits is one half; 24 bits 0x200000 likewise.
        assert_eq!(sample(&fmt(2, false, false), &[0x00, 0x40]), 0.5);
        assert_eq!(sample(&fmt(3, false, false), &[0x00, 0x00, 0x20]), 0.25);
        assert_eq!(sample(&fmt(4, true, false), &0.75f32.to_le_bytes()), 0.75);
        assert_eq!(sample(&fmt(8, true, true), &(-0.1f64).to_be_bytes()), -0.1);
    }
}
