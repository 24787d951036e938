//! `gearlab inspect FILE`: what an instrument file holds — its datasets, channels or variables with their
//! kinds, lengths, rates, units and reference/response ids — from its headers alone, as `tdmsinfo` and
//! `h5ls` do: no samples are read, and time and memory are bounded by the headers, not the file's size.

use super::Format;
use crate::error::Result;
use serde::Serialize;
use std::io::{BufRead, Read, Seek, SeekFrom};
use std::path::Path;

pub use super::contents::Entry;

/// What a file holds.
#[derive(Debug, Clone, Serialize, PartialEq)]
pub struct Inspection {
    /// The file, as given.
    pub file: String,
    /// Its format, with its variant where it has several (`WAV (RIFF, PCM)`, `MAT level 5`).
    pub format: String,
    /// Its size, bytes.
    pub bytes: u64,
    /// Its own description (a UFF 151 header; a CWA device and session).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub header: Option<String>,
    /// Its datasets, channels or variables, in file order.
    pub entries: Vec<Entry>,
    /// What was skipped and why.
    pub warnings: Vec<String>,
}

/// The most bytes of one segment's or variable's header that are read (TDMS metadata, a MAT variable's tags).
const MAX_HEADER: u64 = 64 << 20;

/// Inspects a file by its format (its extension, as for recordings).
pub fn inspect(path: &Path) -> Result<Inspection> {
    let io = |e: std::io::Error| super::read_error(path, "cannot read the file", e);
    let bytes = std::fs::metadata(path).map_err(io)?.len();
    let mut i = Inspection {
        file: path.display().to_string(),
        format: Format::of(path, None).name().into(),
        bytes,
        header: None,
        entries: Vec::new(),
        warnings: Vec::new(),
    };
    match Format::of(path, None) {
        Format::Uff => {
            let (h, e, w) = super::uff::inspect::inspect(path)?;
            (i.header, i.entries, i.warnings) = (h, e, w);
        }
        Format::Tdms => {
            for c in super::tdms::inspect_file(path, MAX_HEADER)? {
                let rate = c.channel.num("wf_increment").filter(|d| *d > 0.0).map(|d| 1.0 / d);
                i.entries.push(Entry {
                    name: format!("{}/{}", c.channel.group, c.channel.name),
                    kind: if c.data_type == 0xFFFF_FFFF {
                        "DAQmx raw samples".into()
                    } else {
                        format!("{} samples", super::tdms::type_name(c.data_type))
                    },
                    length: c.values,
                    rate_hz: rate,
                    units: c.channel.text("unit_string").or(c.channel.text("NI_UnitDescription")).map(String::from),
                    ..Entry::default()
                });
            }
        }
        Format::Wav => {
            let f = std::fs::File::open(path).map_err(io)?;
            let (w, data, short) = super::wav::format_of(path, f)?;
            if short {
                i.warnings
                    .push("the data chunk is cut short by the end of the file: its whole samples are counted".into());
            }
            i.format = format!("WAV ({}, {})", w.container, if w.float { "float" } else { "PCM" });
            let frames = data / (w.bytes * w.channels).max(1) as u64;
            for k in 0..w.channels {
                i.entries.push(Entry {
                    name: format!("{}", k + 1),
                    kind: format!("{}-bit {} samples", w.bits, if w.float { "float" } else { "integer" }),
                    length: frames,
                    rate_hz: Some(f64::from(w.sample_rate)),
                    ..Entry::default()
                });
            }
        }
        Format::Csv => csv(path, &mut i)?,
        Format::Mat => mat(path, &mut i)?,
        Format::Cwa => cwa(path, &mut i)?,
    }
    Ok(i)
}

/// A CSV file's columns from its first lines; its rows counted without holding them.
fn csv(path: &Path, i: &mut Inspection) -> Result<()> {
    let io = |e: std::io::Error| super::read_error(path, "cannot read the CSV file", e);
    let mut r = std::io::BufReader::new(std::fs::File::open(path).map_err(io)?);
    let mut first = String::new();
    r.by_ref().take(1 << 20).read_line(&mut first).map_err(io)?;
    let delim = [',', ';', '\t'].into_iter().max_by_key(|d| first.matches(*d).count()).unwrap_or(',');
    let names: Vec<String> = first.trim_end().split(delim).map(|s| s.trim().trim_matches('"').to_string()).collect();
    let numeric = names.iter().all(|n| n.parse::<f64>().is_ok());
    let (mut rows, mut t) = (u64::from(numeric), Vec::new());
    let mut line = Vec::new();
    loop {
        line.clear();
        if r.read_until(b'\n', &mut line).map_err(io)? == 0 {
            break;
        }
        if line.iter().all(|c| c.is_ascii_whitespace()) {
            continue;
        }
        rows += 1;
        if t.len() < 2 {
            t.push(String::from_utf8_lossy(&line).split(delim).next().and_then(|s| s.trim().parse::<f64>().ok()));
        }
    }
    let rate = match t.as_slice() {
        [Some(a), Some(b)] if b > a => Some(1.0 / (b - a)),
        _ => None,
    };
    for (k, n) in names.iter().enumerate() {
        let name = if numeric { format!("{}", k + 1) } else { n.clone() };
        i.entries.push(Entry {
            name,
            kind: "text column".into(),
            length: rows,
            rate_hz: rate.filter(|_| k > 0),
            ..Entry::default()
        });
    }
    if rate.is_some() {
        i.warnings.push("the rate is from the first column's first two rows (a time column in seconds)".into());
    }
    Ok(())
}

/// A MAT-file's variables from their tags: level 5 (each compressed variable's first bytes inflated for its
/// class, size and name); v7.3 (HDF5) is named.
fn mat(path: &Path, i: &mut Inspection) -> Result<()> {
    let io = |e: std::io::Error| super::read_error(path, "cannot read the MAT-file", e);
    let mut f = std::fs::File::open(path).map_err(io)?;
    let mut head = [0u8; 520];
    let mut n = 0;
    while n < head.len() {
        match f.read(&mut head[n..]).map_err(io)? {
            0 => break,
            k => n += k,
        }
    }
    if !head.starts_with(b"MATLAB") && super::mat::is_level4(&head[..n]) {
        return mat4(path, f, i);
    }
    if n < 128
        || head.starts_with(b"MATLAB 7.3")
        || head.starts_with(b"\x89HDF")
        || (n == 520 && head[512..].starts_with(b"\x89HDF"))
    {
        i.format = "MAT v7.3 (HDF5)".into();
        i.warnings.push(
            "a v7.3 (HDF5) file's variables are listed by `h5ls`; gearlab reads them when a spec names them".into(),
        );
        return Ok(());
    }
    let big = super::mat::level5_big_endian(path, &head[..n])?;
    i.format = "MAT level 5".into();
    i.header = Some(String::from_utf8_lossy(&head[..116]).trim_end_matches([' ', '\0']).to_string());
    let u32_at = |b: &[u8], k: usize| {
        b.get(k..k + 4).map(|s| {
            let s: [u8; 4] = s.try_into().unwrap_or_default();
            if big {
                u32::from_be_bytes(s)
            } else {
                u32::from_le_bytes(s)
            }
        })
    };
    let mut at = 128u64;
    while at + 8 <= i.bytes {
        f.seek(SeekFrom::Start(at)).map_err(io)?;
        let mut tag = [0u8; 8];
        f.read_exact(&mut tag).map_err(io)?;
        let (ty, len) = (u32_at(&tag, 0).unwrap_or(0), u64::from(u32_at(&tag, 4).unwrap_or(0)));
        if at + 8 + len > i.bytes {
            return Err(super::file_error(
                path,
                0,
                format!(
                    "the element at byte {at} announces {len} bytes but {} follow: the file is truncated",
                    i.bytes - at - 8
                ),
                None,
            ));
        }
        let mut d = vec![0u8; len.min(4096) as usize];
        f.read_exact(&mut d).map_err(io)?;
        let body = matrix_bytes(ty, d, &u32_at);
        if let Some((class, dims, name)) = body.as_deref().and_then(|b| super::mat::matrix_header(b, big)) {
            i.entries.push(Entry {
                name,
                kind: format!("{class} array{}", if ty == 15 { " (compressed)" } else { "" }),
                length: dims.iter().map(|&d| d as u64).product(),
                value_type: Some(dims.iter().map(|d| d.to_string()).collect::<Vec<_>>().join(" × ")),
                ..Entry::default()
            });
        } else if ty == 14 || ty == 15 {
            i.warnings.push(format!("the variable at byte {at} has no readable header (skipped)"));
        }
        at += 8 + len + if ty == 14 { (8 - len % 8) % 8 } else { 0 };
    }
    Ok(())
}

/// The first bytes of a level-5 element's `miMATRIX` data: as they are (type 14), or the start of a
/// compressed element (15) inflated, 4 KiB at most.
fn matrix_bytes(ty: u32, d: Vec<u8>, u32_at: &dyn Fn(&[u8], usize) -> Option<u32>) -> Option<Vec<u8>> {
    match ty {
        14 => Some(d),
        15 => {
            let mut out = vec![0u8; 4096];
            let mut z = flate2::read::ZlibDecoder::new(d.as_slice());
            let mut got = 0;
            while got < out.len() {
                match z.read(&mut out[got..]) {
                    Ok(0) | Err(_) => break,
                    Ok(k) => got += k,
                }
            }
            out.truncate(got);
            (u32_at(&out, 0) == Some(14)).then(|| out[8.min(out.len())..].to_vec())
        }
        _ => None,
    }
}

/// A level-4 MAT-file's matrices from their 20-byte headers (type MOPT, rows, columns, imaginary flag,
/// name length), each name read and each matrix's values skipped.
fn mat4(path: &Path, mut f: std::fs::File, i: &mut Inspection) -> Result<()> {
    let io = |e: std::io::Error| super::read_error(path, "cannot read the MAT-file", e);
    i.format = "MAT level 4".into();
    let mut at = 0u64;
    while at + 20 <= i.bytes {
        f.seek(SeekFrom::Start(at)).map_err(io)?;
        let mut h = [0u8; 20];
        f.read_exact(&mut h).map_err(io)?;
        let big = u32::from_le_bytes([h[0], h[1], h[2], h[3]]) > 9999;
        let w = |k: usize| {
            let b: [u8; 4] = h[4 * k..4 * k + 4].try_into().unwrap_or_default();
            u64::from(if big { u32::from_be_bytes(b) } else { u32::from_le_bytes(b) })
        };
        let (t, rows, cols, imag, len) = (w(0), w(1), w(2), w(3), w(4).min(4096));
        let size = [8u64, 4, 4, 2, 2, 1].get((t / 10 % 10) as usize).copied().unwrap_or(8);
        let mut name = vec![0u8; len as usize];
        f.read_exact(&mut name).map_err(|_| {
            super::file_error(path, 0, format!("the matrix at byte {at} is cut short inside its name"), None)
        })?;
        let class = match t % 10 {
            1 => "char",
            2 => "sparse",
            _ if imag == 1 => "complex",
            _ => "double",
        };
        i.entries.push(Entry {
            name: String::from_utf8_lossy(&name).trim_end_matches('\0').to_string(),
            kind: format!("{class} array"),
            length: rows * cols,
            value_type: Some(format!("{rows} × {cols}")),
            ..Entry::default()
        });
        at += 20 + len + rows.saturating_mul(cols).saturating_mul(size).saturating_mul(1 + imag.min(1));
    }
    Ok(())
}

/// An Axivity file from its header block and its first data block; its samples counted from its blocks.
fn cwa(path: &Path, i: &mut Inspection) -> Result<()> {
    let io = |e: std::io::Error| super::read_error(path, "cannot read the CWA file", e);
    let mut f = std::fs::File::open(path).map_err(io)?;
    let mut b = vec![0u8; 1536];
    let n = f.read(&mut b).map_err(io)?;
    b.truncate(n);
    if n < 1024 || &b[0..2] != b"MD" {
        return Err(super::file_error(path, 0, "is not an Axivity .cwa file (no `MD` header block)", None));
    }
    let device = if b[4] == 0x64 { "AX6" } else { "AX3" };
    let id = u32::from(u16::from_le_bytes([b[5], b[6]]));
    let session = u32::from_le_bytes([b[7], b[8], b[9], b[10]]);
    i.header = Some(format!("{device}, device {id}, session {session}"));
    let blocks = i.bytes.saturating_sub(1024) / 512;
    let rate = 3200.0 / f64::from(1u32 << (15 - (b[36] & 0x0f)).min(15));
    let (axes, per) = match b.get(1024..1536) {
        Some(blk) if &blk[0..2] == b"AX" => ((blk[25] >> 4) as u64, u64::from(u16::from_le_bytes([blk[28], blk[29]]))),
        _ => (3, 0),
    };
    for k in 0..axes {
        let name = ["x", "y", "z", "gx", "gy", "gz"].get(k as usize).copied().unwrap_or("?");
        i.entries.push(Entry {
            name: name.into(),
            kind: if k < 3 { "acceleration samples".into() } else { "angular rate samples".into() },
            length: blocks * per,
            rate_hz: Some(rate),
            units: Some(if k < 3 { "g" } else { "°/s" }.into()),
            ..Entry::default()
        });
    }
    Ok(())
}

/// The inspection as a table for a terminal.
pub fn text(i: &Inspection) -> String {
    let mut s = format!("{}: {}, {} bytes\n", i.file, i.format, i.bytes);
    if let Some(h) = &i.header {
        s.push_str(&format!("  {h}\n"));
    }
    for (k, e) in i.entries.iter().enumerate() {
        s.push_str(&format!("  {:>4}  {}  {}  {} values", k + 1, e.name, e.kind, e.length));
        for (label, v) in [
            ("", e.rate_hz.map(|r| format!("{} Hz", crate::num::short(r)))),
            ("", e.abscissa.clone()),
            ("unit ", e.units.clone()),
            ("response ", e.response.clone()),
            ("reference ", e.reference.clone()),
            ("", e.value_type.clone()),
        ] {
            if let Some(v) = v {
                s.push_str(&format!(", {label}{v}"));
            }
        }
        s.push('\n');
    }
    for w in &i.warnings {
        s.push_str(&format!("  warning: {w}\n"));
    }
    s
}
