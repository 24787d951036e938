//! MATLAB MAT-files, level 5 (what `save` writes up to `-v7`, and `scipy.io.savemat`), read as described in
//! MathWorks' "MAT-File Format" (R2024): a 128-byte header (text, subsystem offset, version 0x0100 and the
//! endian indicator `IM`/`MI`), then data elements, each an 8-byte tag (type, bytes) or a small element
//! (bytes in the tag's upper half, up to four bytes of data in its lower word), padded to 8 bytes; a
//! `miCOMPRESSED` element (15) is one zlib stream holding one element (MATLAB's default since v7). A
//! `miMATRIX` (14) holds the array flags (class, complex bit), the dimensions, the name and the real (and
//! imaginary) parts in any numeric storage type, column by column.
//!
//! Numeric arrays (double, single, integer classes) of one or two dimensions are read into `f64`; other
//! classes (char, struct, cell, sparse, objects) are listed by name and class so an error can say what the
//! file holds.
//!
//! v7.3 files (`save -v7.3`, hdf5storage) are HDF5 behind a 512-byte user block holding the same text
//! header; they are read with the pure-Rust `hdf5-reader` crate as MathWorks and hdf5storage lay them out:
//! every variable is a dataset (or a group, for a struct) of the root group, its class in the string
//! attribute `MATLAB_class`, its dimensions reversed (HDF5's row-major `[columns, rows]` over the same
//! bytes as MATLAB's column-major `rows × columns`), a complex array a compound of `real` and `imag`, and
//! an empty one a dataset of its dimensions flagged `MATLAB_empty`. Chunked, gzip-compressed, shuffled
//! and Fletcher-32 checked datasets (MATLAB's default for v7.3) are decoded by the crate.

use crate::error::{Error, Result};
use crate::recording::ambiguous;
use crate::recording::file_error;
use crate::recording::Columns;
use crate::recording::ReadSpec;
use crate::recording::MAX_ABS_SAMPLE;
use std::path::Path;

/// One variable of a MAT-file.
#[derive(Debug, Clone, PartialEq)]
pub struct Variable {
    /// Its name.
    pub name: String,
    /// MATLAB's class name: `double`, `single`, `int16`, …, `char`, `struct`, `cell`, `sparse`, ….
    pub class: &'static str,
    /// Rows and columns (a variable of more dimensions has its trailing ones folded into the columns).
    pub dims: (usize, usize),
    /// The values, column by column, for numeric real classes (empty otherwise).
    pub data: Vec<f64>,
    /// Whether it is complex (its values are then not read).
    pub complex: bool,
}

impl Variable {
    /// Whether it holds real numbers gearlab can read.
    pub fn is_numeric(&self) -> bool {
        matches!(
            self.class,
            "double" | "single" | "int8" | "uint8" | "int16" | "uint16" | "int32" | "uint32" | "int64" | "uint64"
        ) && !self.complex
    }

    /// Column `c` (0-based) of a matrix, or the whole of a vector for `c = 0`.
    pub fn column(&self, c: usize) -> Option<&[f64]> {
        let (r, n) = self.dims;
        if r == 1 || n == 1 {
            return (c == 0).then_some(&self.data[..]);
        }
        (c < n).then(|| &self.data[c * r..(c + 1) * r])
    }
}

fn class_name(c: u8) -> &'static str {
    match c {
        1 => "cell",
        2 => "struct",
        3 => "object",
        4 => "char",
        5 => "sparse",
        6 => "double",
        7 => "single",
        8 => "int8",
        9 => "uint8",
        10 => "int16",
        11 => "uint16",
        12 => "int32",
        13 => "uint32",
        14 => "int64",
        15 => "uint64",
        16 => "function handle",
        17 => "opaque",
        _ => "unknown",
    }
}

/// A cursor over the bytes of one level of elements.
struct Reader<'a> {
    b: &'a [u8],
    at: usize,
    big: bool,
    /// Offset of `b` in the file (for messages), or `None` inside a decompressed element.
    base: Option<usize>,
}

impl Reader<'_> {
    fn bad(&self, path: &Path, what: impl Into<String>) -> Error {
        let at = match self.base {
            Some(b) => format!(" (at byte {})", b + self.at),
            None => " (inside a compressed variable)".to_string(),
        };
        super::file_error(
            path,
            0,
            format!("{}{at}", what.into()),
            Some("save it again with `save -v7` or scipy.io.savemat"),
        )
    }

    fn u32_at(&self, i: usize) -> Option<u32> {
        let s: [u8; 4] = self.b.get(i..i + 4)?.try_into().ok()?;
        Some(if self.big { u32::from_be_bytes(s) } else { u32::from_le_bytes(s) })
    }

    /// The next element: (type, data).
    fn element(&mut self, path: &Path) -> Result<Option<(u32, &[u8])>> {
        if self.at >= self.b.len() {
            return Ok(None);
        }
        let first = self.u32_at(self.at).ok_or_else(|| self.bad(path, "the file ends inside an element's tag"))?;
        // Small element: bytes in the upper 16 bits (on either byte order's reading of the word).
        let small = first >> 16;
        if small != 0 {
            let (ty, n) = (first & 0xffff, small as usize);
            if n > 4 {
                return Err(self.bad(path, format!("a small element announces {n} bytes (at most 4)")));
            }
            let data = self
                .b
                .get(self.at + 4..self.at + 4 + n)
                .ok_or_else(|| self.bad(path, "the file ends inside a small element"))?;
            self.at += 8;
            return Ok(Some((ty, data)));
        }
        let n =
            self.u32_at(self.at + 4).ok_or_else(|| self.bad(path, "the file ends inside an element's tag"))? as usize;
        let start = self.at + 8;
        if n > self.b.len().saturating_sub(start) {
            return Err(self.bad(
                path,
                format!(
                    "an element announces {n} bytes but only {} follow: the file is truncated",
                    self.b.len().saturating_sub(start)
                ),
            ));
        }
        let data = &self.b[start..start + n];
        // Compressed elements are not padded; all others to 8 bytes.
        self.at = if first == 15 { start + n } else { start + n.div_ceil(8) * 8 };
        Ok(Some((first, data)))
    }
}

/// The numbers of a numeric element of storage type `ty`.
fn numbers(ty: u32, d: &[u8], big: bool, max: usize) -> Option<Vec<f64>> {
    use super::numbers::{value, Stored};
    let kind = match ty {
        1 | 2 => Stored::Int { size: 1, signed: ty == 1 },
        3 | 4 => Stored::Int { size: 2, signed: ty == 3 },
        5 | 6 => Stored::Int { size: 4, signed: ty == 5 },
        7 => Stored::Float { size: 4 },
        9 => Stored::Float { size: 8 },
        12 | 13 => Stored::Int { size: 8, signed: ty == 12 },
        _ => return None,
    };
    let n = d.len() / kind.size();
    if n > max {
        return None;
    }
    Some(d.chunks_exact(kind.size()).map(|c| value(kind, c, big)).collect())
}

/// One `miMATRIX` element's variable.
/// A variable's array flags, dimensions and name: its class, whether it is complex, its dimensions and
/// its name (the reader left at its values).
fn head(path: &Path, r: &mut Reader, big: bool) -> Result<(&'static str, bool, Vec<f64>, String)> {
    let bad = |m: &str| {
        super::file_error(
            path,
            0,
            format!("a variable is malformed: {m}"),
            Some("save it again with `save -v7` or scipy.io.savemat"),
        )
    };
    let Some((6, flags)) = r.element(path)? else { return Err(bad("no array flags")) };
    if flags.len() < 8 {
        return Err(bad("short array flags"));
    }
    let f0 = if big {
        u32::from_be_bytes(flags[..4].try_into().unwrap_or_default())
    } else {
        u32::from_le_bytes(flags[..4].try_into().unwrap_or_default())
    };
    let class = class_name((f0 & 0xff) as u8);
    let complex = f0 & 0x0800 != 0;
    // miINT32 as the format says, or miUINT32 as some writers store them (scipy reads both).
    let Some((dims_type @ (5 | 6), dims)) = r.element(path)? else { return Err(bad("no dimensions")) };
    let dims = numbers(dims_type, dims, big, 64).ok_or_else(|| bad("unreadable dimensions"))?;
    if dims.iter().any(|&d| d < 0.0) {
        return Err(bad("a negative dimension"));
    }
    if dims.is_empty() {
        return Err(bad("no dimensions"));
    }
    let name = match r.element(path)? {
        Some((1, n)) | Some((16, n)) => String::from_utf8_lossy(n).to_string(),
        _ => return Err(bad("no name")),
    };
    Ok((class, complex, dims, name))
}

/// A variable's class, dimensions and name from the first bytes of its `miMATRIX` data (what `gearlab
/// inspect` shows), or `None` where they do not hold them.
pub(super) fn matrix_header(d: &[u8], big: bool) -> Option<(&'static str, Vec<usize>, String)> {
    let mut r = Reader { b: d, at: 0, big, base: None };
    let (class, complex, dims, name) = head(Path::new(""), &mut r, big).ok()?;
    Some((if complex { "complex" } else { class }, dims.iter().map(|&d| d as usize).collect(), name))
}

fn matrix(path: &Path, d: &[u8], big: bool, max: usize) -> Result<Variable> {
    let mut r = Reader { b: d, at: 0, big, base: None };
    let bad = |m: &str| {
        super::file_error(
            path,
            0,
            format!("a variable is malformed: {m}"),
            Some("save it again with `save -v7` or scipy.io.savemat"),
        )
    };
    let (class, complex, dims, name) = head(path, &mut r, big)?;
    let rows = dims[0] as usize;
    let cols = dims[1..].iter().product::<f64>().min(usize::MAX as f64) as usize;
    let mut v = Variable { name, class, dims: (rows, cols), data: Vec::new(), complex };
    if v.is_numeric() {
        let Some((ty, real)) = r.element(path)? else { return Err(bad(&format!("`{}` has no values", v.name))) };
        let data = numbers(ty, real, big, max)
            .ok_or_else(|| bad(&format!("`{}` holds values of storage type {ty}, or more than {max}", v.name)))?;
        if data.len() != rows.saturating_mul(cols) {
            return Err(bad(&format!("`{}` is {rows}×{cols} but holds {} values", v.name, data.len())));
        }
        v.data = data;
    }
    Ok(v)
}

/// Whether a level-5 MAT-file's 128-byte header (`head`) says big-endian (`MI`) or little-endian (`IM`).
pub(super) fn level5_big_endian(path: &Path, head: &[u8]) -> Result<bool> {
    match head.get(126..128) {
        Some(b"IM") => Ok(false),
        Some(b"MI") => Ok(true),
        _ => Err(super::file_error(
            path,
            0,
            "is not a MAT-file level 5 (no endian indicator at bytes 126–127)",
            Some("a MAT-file level 5 starts with `MATLAB 5.0 MAT-file` and ends its header with `IM`"),
        )),
    }
}

/// Whether the bytes begin as a MATLAB level-4 MAT-file does: a matrix header whose type word `MOPT`
/// (little- or big-endian) has M ≤ 4, O = 0, P ≤ 5, T ≤ 2, then rows, columns, imaginary flag (0 or 1)
/// and the name's length.
pub(super) fn is_level4(b: &[u8]) -> bool {
    let word = |i: usize, big: bool| -> Option<u32> {
        let s: [u8; 4] = b.get(i..i + 4)?.try_into().ok()?;
        Some(if big { u32::from_be_bytes(s) } else { u32::from_le_bytes(s) })
    };
    [false, true].iter().any(|&big| {
        let (Some(t), Some(imag), Some(len)) = (word(0, big), word(12, big), word(16, big)) else { return false };
        let (m, o, p, kind) = (t / 1000, t / 100 % 10, t / 10 % 10, t % 10);
        t < 5000 && m <= 4 && o == 0 && p <= 5 && kind <= 2 && imag <= 1 && (1..=4096).contains(&len)
    })
}

/// Every variable of a level-4 MAT-file (MATLAB 4, `save -v4`, Octave and scipy's `format='4'`), as
/// MathWorks' "MAT-File Format" describes it: matrices one after the other, each a header of five 32-bit
/// words (type MOPT, rows, columns, imaginary flag, the name's length with its NUL), the name, then the
/// real part and, if flagged, the imaginary part, column by column in the storage type P (0 double,
/// 1 single, 2 int32, 3 int16, 4 uint16, 5 uint8), little-endian for M = 0 and big-endian for M = 1. T = 0
/// is a numeric matrix (class double: level 4 has no other), 1 text (class char), 2 sparse (its triplets,
/// class sparse); none of these last two is read. At most `max` values in all.
fn read_level4(path: &Path, bytes: &[u8], max: usize) -> Result<Vec<Variable>> {
    let bad = |at: usize, m: String| {
        super::file_error(
            path,
            0,
            format!("a MATLAB level-4 variable at byte {at} {m}"),
            Some("save it again with `save -v7` or scipy.io.savemat"),
        )
    };
    let mut out = Vec::new();
    let mut at = 0;
    let mut values = 0usize;
    while at < bytes.len() {
        let head = bytes.get(at..at + 20).ok_or_else(|| bad(at, "is cut short inside its header".into()))?;
        let le = |i: usize| u32::from_le_bytes(head[4 * i..4 * i + 4].try_into().unwrap_or_default());
        // The byte order is the one in which the type word reads as MOPT with M of 0 or 1.
        let big = le(0) > 9999;
        let word = |i: usize| {
            let w: [u8; 4] = head[4 * i..4 * i + 4].try_into().unwrap_or_default();
            if big {
                u32::from_be_bytes(w)
            } else {
                u32::from_le_bytes(w)
            }
        };
        let t = word(0);
        let (m, p, kind) = (t / 1000, t / 10 % 10, t % 10);
        if m > 1 || t / 100 % 10 != 0 || p > 5 || kind > 2 {
            let what = match m {
                2 => "VAX D-float".to_string(),
                3 => "VAX G-float".to_string(),
                4 => "Cray".to_string(),
                _ => format!("type word {t}"),
            };
            return Err(bad(
                at,
                format!("is stored as {what}, which gearlab does not read (IEEE little- or big-endian only)"),
            ));
        }
        if (m == 1) != big {
            return Err(bad(at, format!("says byte order M = {m} in a word of the other order")));
        }
        let (rows, cols, imag, namlen) = (word(1) as usize, word(2) as usize, word(3), word(4) as usize);
        if imag > 1 || namlen == 0 || namlen > 4096 {
            return Err(bad(at, format!("has an imaginary flag {imag} and a name of {namlen} bytes")));
        }
        let name_bytes =
            bytes.get(at + 20..at + 20 + namlen).ok_or_else(|| bad(at, "is cut short in its name".into()))?;
        let name = String::from_utf8_lossy(name_bytes.split(|&c| c == 0).next().unwrap_or_default()).to_string();
        let size = [8usize, 4, 4, 2, 2, 1][p as usize];
        let n = rows.checked_mul(cols).ok_or_else(|| bad(at, format!("`{name}` is {rows}×{cols}")))?;
        let part = n.checked_mul(size).ok_or_else(|| bad(at, format!("`{name}` is {rows}×{cols}")))?;
        let data_at = at + 20 + namlen;
        let end = data_at.checked_add(part * (1 + imag as usize)).filter(|&e| e <= bytes.len()).ok_or_else(|| {
            bad(at, format!("`{name}` is {rows}×{cols} but the file ends before its values: the file is truncated"))
        })?;
        let class = ["double", "char", "sparse"][kind as usize];
        let mut v = Variable { name, class, dims: (rows, cols), data: Vec::new(), complex: imag == 1 };
        if v.is_numeric() {
            if values + n > max {
                return Err(bad(
                    at,
                    format!("`{}` holds {n} values, more than the {} the memory budget leaves", v.name, max - values),
                ));
            }
            // Storage types of level 4 as level-5 types: double 9, single 7, int32 5, int16 3, uint16 4, uint8 2.
            let ty = [9u32, 7, 5, 3, 4, 2][p as usize];
            v.data = numbers(ty, &bytes[data_at..data_at + part], big, n).unwrap_or_default();
            values += n;
        } else if kind == 2 && rows >= 1 && cols >= 3 && p <= 1 {
            // A sparse matrix is its triplets (row, column, value), the last row its size.
            let ty = [9u32, 7][p as usize];
            let col = |c: usize| numbers(ty, &bytes[data_at + (c * rows + rows - 1) * size..][..size], big, 1);
            if let (Some(r), Some(c)) = (col(0), col(1)) {
                v.dims = (r[0].max(0.0) as usize, c[0].max(0.0) as usize);
            }
        }
        out.push(v);
        at = end;
    }
    Ok(out)
}

/// Every variable of a level-5 MAT-file's bytes, numeric ones read in full with at most `max` values in
/// all (the budget of the whole file, so many variables cannot add up past it).
pub fn read(path: &Path, bytes: &[u8], max: usize) -> Result<Vec<Variable>> {
    if !bytes.starts_with(b"MATLAB") && is_level4(bytes) {
        return read_level4(path, bytes, max);
    }
    if bytes.len() < 128 {
        return Err(super::file_error(path, 0, "is too short for a MAT-file (no 128-byte header)", None));
    }
    if bytes.starts_with(b"MATLAB 7.3")
        || bytes.starts_with(b"\x89HDF")
        || bytes.get(512..520).is_some_and(|s| s.starts_with(b"\x89HDF"))
    {
        return read_v73(path, bytes, max);
    }
    let big = level5_big_endian(path, bytes)?;
    let mut r = Reader { b: &bytes[128..], at: 0, big, base: Some(128) };
    let mut out: Vec<Variable> = Vec::new();
    let left = |out: &[Variable]| max.saturating_sub(out.iter().map(|v| v.data.len()).sum());
    while let Some((ty, data)) = r.element(path)? {
        match ty {
            14 => out.push(matrix(path, data, big, left(&out))?),
            15 => {
                let inflated = inflate(data, left(&out)).map_err(|m| r.bad(path, m))?;
                let mut inner = Reader { b: &inflated, at: 0, big, base: None };
                if let Some((14, d)) = inner.element(path)? {
                    let v = matrix(path, d, big, left(&out))?;
                    out.push(v);
                }
            }
            _ => {}
        }
    }
    Ok(out)
}

/// One `miCOMPRESSED` element's zlib stream inflated, streaming, stopped at the bytes `max` values (and a
/// variable's tags and name) can take: a small file that inflates to gigabytes is refused once it passes
/// the budget, before that much is held.
fn inflate(data: &[u8], max: usize) -> std::result::Result<Vec<u8>, String> {
    use std::io::Read;
    let limit = (max as u64).saturating_mul(8).saturating_add(1 << 16);
    let mut inflated = Vec::new();
    let mut z = flate2::read::ZlibDecoder::new(data).take(limit + 1);
    let mut chunk = vec![0u8; 1 << 16];
    loop {
        let n = z.read(&mut chunk).map_err(|e| format!("a compressed variable does not inflate: {e}"))?;
        if n == 0 {
            break;
        }
        if (inflated.len() + n) as u64 > limit {
            return Err(format!(
                "a compressed variable inflates to more than {limit} bytes, past the memory budget of the recording"
            ));
        }
        inflated.extend_from_slice(&chunk[..n]);
    }
    Ok(inflated)
}

/// MATLAB's class of a v7.3 `MATLAB_class` attribute, as the level-5 reader names it.
fn class_of(name: &str) -> &'static str {
    const NAMES: [&str; 18] = [
        "cell",
        "struct",
        "object",
        "char",
        "sparse",
        "double",
        "single",
        "int8",
        "uint8",
        "int16",
        "uint16",
        "int32",
        "uint32",
        "int64",
        "uint64",
        "logical",
        "function_handle",
        "opaque",
    ];
    NAMES.iter().find(|n| **n == name).copied().unwrap_or("unknown")
}

/// The numbers of `n` elements of an HDF5 integer or float type, in the type's byte order.
fn hdf5_numbers(raw: &[u8], dtype: &hdf5_reader::Datatype, n: usize) -> Option<Vec<f64>> {
    use super::numbers::{value, Stored};
    use hdf5_reader::{ByteOrder, Datatype};
    let (kind, order) = match dtype {
        Datatype::FixedPoint { size, signed, byte_order } => {
            (Stored::Int { size: *size as usize, signed: *signed }, *byte_order)
        }
        Datatype::FloatingPoint { size, byte_order } => (Stored::Float { size: *size as usize }, *byte_order),
        _ => return None,
    };
    let size = kind.size();
    if !matches!(size, 1 | 2 | 4 | 8)
        || raw.len() != n.checked_mul(size)?
        || (matches!(kind, Stored::Float { .. }) && size < 4)
    {
        return None;
    }
    let big = matches!(order, ByteOrder::BigEndian);
    Some(raw.chunks_exact(size).map(|c| value(kind, c, big)).collect())
}

/// The raw bytes of a dataset whose object header (version 1, at `address` from the HDF5 base) holds a
/// data layout message of version 1 or 2 (HDF5 1.6 and older, MATLAB R2007a–R2010), contiguous or compact:
/// the layout of the HDF5 File Format Specification, section IV.A.2.i (version, dimensionality, class,
/// five reserved bytes, the data address for contiguous storage, the dimensions as 32-bit sizes whose last
/// is the element size, and for compact storage the data's size and the data). `None` where the header is
/// not of that form or the data lies outside the file.
fn old_layout_data(bytes: &[u8], address: u64) -> Option<Vec<u8>> {
    // The superblock is at 0 or after a user block of 512 · 2^k bytes (MATLAB writes 512).
    let base = std::iter::once(0usize)
        .chain((0..20).map(|k| 512usize << k))
        .take_while(|&b| b + 8 <= bytes.len())
        .find(|&b| bytes[b..].starts_with(b"\x89HDF\r\n\x1a\n"))?;
    let sb = &bytes[base..];
    let offset_size = match sb.get(8)? {
        0 | 1 => *sb.get(13)? as usize,
        _ => *sb.get(9)? as usize,
    };
    if !matches!(offset_size, 2 | 4 | 8) {
        return None;
    }
    let word = |b: &[u8], i: usize, n: usize| -> Option<u64> {
        let mut a = [0u8; 8];
        a[..n].copy_from_slice(b.get(i..i + n)?);
        Some(u64::from_le_bytes(a))
    };
    let at = |a: u64| base.checked_add(usize::try_from(a).ok()?);
    // The version-1 object header: its messages from byte 16, and those of its continuation blocks.
    let oh = at(address)?;
    if *bytes.get(oh)? != 1 {
        return None;
    }
    let mut blocks = vec![(oh + 16, word(bytes, oh + 8, 4)? as usize)];
    let mut k = 0;
    while k < blocks.len() && k < 64 {
        let (start, len) = blocks[k];
        let mut p = start;
        while p + 8 <= start.checked_add(len)?.min(bytes.len()) {
            let (ty, size) = (word(bytes, p, 2)?, word(bytes, p + 2, 2)? as usize);
            let m = bytes.get(p + 8..p + 8 + size)?;
            match ty {
                0x10 => blocks.push((at(word(m, 0, offset_size)?)?, word(m, offset_size, offset_size)? as usize)),
                8 if matches!(m.first(), Some(1 | 2)) => {
                    let (ndims, class) = (*m.get(1)? as usize, *m.get(2)?);
                    let dims_at = if class == 0 { 8 } else { 8 + offset_size };
                    let dims: Vec<u64> = (0..ndims).map(|i| word(m, dims_at + 4 * i, 4)).collect::<Option<_>>()?;
                    let size = dims.iter().try_fold(1u64, |s, d| s.checked_mul(*d))? as usize;
                    return match class {
                        0 => {
                            let n = word(m, dims_at + 4 * ndims, 4)? as usize;
                            m.get(dims_at + 4 * ndims + 4..dims_at + 4 * ndims + 4 + n).map(<[u8]>::to_vec)
                        }
                        1 => {
                            let a = at(word(m, 8, offset_size)?)?;
                            bytes.get(a..a.checked_add(size)?).map(<[u8]>::to_vec)
                        }
                        _ => None,
                    };
                }
                _ => {}
            }
            p += 8 + size;
        }
        k += 1;
    }
    None
}

/// Every variable of a MAT-file v7.3 (HDF5), numeric real ones with at most `max` values each read in full.
fn read_v73(path: &Path, bytes: &[u8], max: usize) -> Result<Vec<Variable>> {
    let hint = Some("save it again with `save -v7.3` (or `-v7`), or with hdf5storage.savemat");
    let bad = |what: String| super::file_error(path, 0, what, hint);
    let hdf = |e: hdf5_reader::error::Error| {
        bad(format!("is a MAT-file v7.3 of {} bytes whose HDF5 structure cannot be read: {e}", bytes.len()))
    };
    // Reads are bounded by the values allowed (complex: two numbers of 8 bytes each).
    let budget = max.saturating_mul(16).max(1 << 16);
    let options = hdf5_reader::OpenOptions::default().with_max_read_bytes(budget).with_max_chunk_bytes(budget);
    let file = hdf5_reader::Hdf5File::from_bytes_with_options(bytes, options).map_err(hdf)?;
    let root = file.root_group().map_err(hdf)?;
    let (groups, datasets) = root.members().map_err(hdf)?;
    let class_attr = |a: Option<hdf5_reader::Attribute>| {
        a.and_then(|a| a.read_string().ok()).map(|s| class_of(s.trim_end_matches('\0'))).unwrap_or("unknown")
    };
    let mut out = Vec::new();
    for g in groups {
        // `#refs#` holds the elements of cell arrays and `#subsystem#` MATLAB's objects: not variables.
        if g.name().starts_with('#') {
            continue;
        }
        let class = class_attr(g.attribute("MATLAB_class").ok());
        out.push(Variable { name: g.name().to_string(), class, dims: (1, 1), data: Vec::new(), complex: false });
    }
    for d in datasets {
        let name = d.name().rsplit('/').next().unwrap_or(d.name()).to_string();
        let class = class_attr(d.attribute("MATLAB_class").ok());
        let empty = d.attribute("MATLAB_empty").ok().and_then(|a| a.read_scalar::<u8>().ok()).unwrap_or(0) != 0;
        let shape = d.shape().to_vec();
        let complex = matches!(d.dtype(), hdf5_reader::Datatype::Compound { fields, .. }
            if fields.len() == 2 && fields[0].name == "real" && fields[1].name == "imag");
        let (rows, cols) = match (empty, shape.as_slice()) {
            (true, _) => (0, 0),
            (_, []) => (1, 1),
            (_, [n]) => (*n as usize, 1),
            (_, [rest @ .., r]) => (*r as usize, rest.iter().product::<u64>() as usize),
        };
        let mut v = Variable { name, class, dims: (rows, cols), data: Vec::new(), complex };
        if v.is_numeric() && !empty {
            let n = rows.saturating_mul(cols);
            let left = max.saturating_sub(out.iter().map(|v: &Variable| v.data.len()).sum());
            if n > left {
                return Err(bad(format!(
                    "`{}` holds {n} values, more than the {left} the memory budget leaves for it",
                    v.name
                )));
            }
            // HDF5 1.6-era files (MATLAB R2007a–R2010) store layout messages of version 1 or 2, which the
            // crate misreads; their contiguous and compact data are found from the message itself.
            let raw = match d.read_raw_bytes() {
                Ok(raw) => raw,
                Err(e) => old_layout_data(bytes, d.address()).ok_or_else(|| hdf(e))?,
            };
            v.data = hdf5_numbers(&raw, d.dtype(), n).ok_or_else(|| {
                bad(format!("`{}` (class {class}) is stored as HDF5 type {:?}, not numbers", v.name, d.dtype()))
            })?;
        }
        out.push(v);
    }
    out.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(out)
}

/// The variables of a MAT-file (of at most `max_bytes`, checked before it is read).
pub fn read_file(path: &Path, max_bytes: u64, max_values: usize) -> Result<Vec<Variable>> {
    let bytes = super::read_data_file(path, max_bytes, "cannot read the MAT-file")?;
    read(path, &bytes, max_values)
}

/// The time variable (if `spec.time_column` names one) and the channels of a MAT-file: each a variable
/// holding a vector, or `name:k` for column k (1-based) of a matrix.
#[allow(clippy::too_many_lines)] // 129 lines: to be split (issue #34, item 7)
pub(super) fn read_mat_columns(path: &Path, spec: &ReadSpec) -> Result<Columns> {
    let vars = read_file(path, spec.max_bytes, spec.max_values())?;
    let numeric: Vec<&Variable> = vars.iter().filter(|v| v.is_numeric()).collect();
    let list = || {
        vars.iter()
            .map(|v| {
                format!(
                    "{} ({}×{} {}{})",
                    v.name,
                    v.dims.0,
                    v.dims.1,
                    v.class,
                    if v.complex { ", complex" } else { "" }
                )
            })
            .collect::<Vec<_>>()
            .join(", ")
    };
    let pick = |what: &str, col: &str| -> Result<Vec<f64>> {
        let (name, k) = match col.rsplit_once(':') {
            Some((n, k)) if k.parse::<usize>().is_ok_and(|k| k >= 1) => (n, k.parse::<usize>().unwrap_or(1) - 1),
            _ => (col, 0),
        };
        let same: Vec<&Variable> = vars.iter().filter(|v| v.name == name).collect();
        if same.len() > 1 {
            // Two variables of one name (a file appended to by hand): which one is meant cannot be told.
            let c: Vec<String> = same
                .iter()
                .enumerate()
                .map(|(i, v)| format!("#{} ({}×{} {})", i + 1, v.dims.0, v.dims.1, v.class))
                .collect();
            return Err(ambiguous(path, what, name, "variables (save them under distinct names)", &c));
        }
        let Some(v) = same.first().copied() else {
            return Err(file_error(
                path,
                0,
                format!("{what} asks for the variable `{name}`, which is not in the file"),
                Some(&format!("the file holds: {}", list())),
            ));
        };
        if !v.is_numeric() {
            return Err(file_error(
                path,
                0,
                format!(
                    "{what} asks for `{name}`, a {}{} variable, not real numbers",
                    v.class,
                    if v.complex { " (complex)" } else { "" }
                ),
                Some(&format!(
                    "numeric variables: {}",
                    numeric.iter().map(|v| v.name.as_str()).collect::<Vec<_>>().join(", ")
                )),
            ));
        }
        let (r, c) = v.dims;
        let matrix_without_column = r > 1 && c > 1 && !col.contains(':');
        match v.column(k) {
            Some(x) if !matrix_without_column => {
                if x.len() > spec.max_rows {
                    return Err(file_error(
                        path,
                        0,
                        format!("`{name}` has more than {} samples", spec.max_rows),
                        Some("split the recording or raise the limit"),
                    ));
                }
                if let Some(bad) = x.iter().find(|v| !(v.is_finite() && v.abs() <= MAX_ABS_SAMPLE)) {
                    return Err(file_error(
                        path,
                        0,
                        format!("`{name}` holds {bad}, not a finite sample"),
                        Some("NaN and infinite samples are not allowed in recordings"),
                    ));
                }
                Ok(x.to_vec())
            }
            _ => Err(file_error(
                path,
                0,
                format!("{what} asks for `{col}`, but `{name}` is {r}×{c}"),
                Some(&format!("give a column of the matrix as `{name}:k` with k from 1 to {c}")),
            )),
        }
    };
    let mut cols = Vec::new();
    for (name, col) in spec.channels {
        cols.push(pick(&format!("channel `{name}`"), col)?);
    }
    if let Some(c) = cols.iter().position(|c| c.len() != cols[0].len()) {
        return Err(file_error(
            path,
            0,
            format!(
                "the channels `{}` ({} samples) and `{}` ({} samples) differ in length",
                spec.channels[0].0,
                cols[0].len(),
                spec.channels[c].0,
                cols[c].len()
            ),
            Some("channels of one recording are sampled together"),
        ));
    }
    let time = match spec.time_column {
        Some(t) => {
            let t = pick("the time column", t)?;
            if t.len() != cols[0].len() {
                return Err(file_error(
                    path,
                    0,
                    format!("the time has {} samples, the channels {}", t.len(), cols[0].len()),
                    None,
                ));
            }
            if let Some(k) = (1..t.len()).find(|&k| t[k] <= t[k - 1]) {
                return Err(file_error(
                    path,
                    0,
                    format!("time is not increasing at sample {} ({} after {})", k + 1, t[k], t[k - 1]),
                    Some("sort the samples by time and remove duplicates"),
                ));
            }
            Some(t)
        }
        None => None,
    };
    if cols[0].len() < 2 {
        return Err(file_error(path, 0, "a recording needs at least two samples", None));
    }
    Ok((time, cols))
}

/// A MAT-file recording.
pub(super) fn read_recording(path: &Path, spec: &ReadSpec) -> Result<super::Raw> {
    Ok(super::Raw::columns(read_mat_columns(path, spec)?, spec))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A level-5 file with one uncompressed double matrix, written by hand from the format description.
    fn file(name: &str, rows: u32, cols: u32, data: &[f64]) -> Vec<u8> {
        let mut h = b"MATLAB 5.0 MAT-file, written by hand".to_vec();
        h.resize(116, b' ');
        h.extend([0u8; 8]);
        h.extend([0x00, 0x01]);
        h.extend(b"IM");
        let mut m = Vec::new();
        let el = |m: &mut Vec<u8>, ty: u32, d: &[u8]| {
            m.extend(ty.to_le_bytes());
            m.extend((d.len() as u32).to_le_bytes());
            m.extend(d);
            while !m.len().is_multiple_of(8) {
                m.push(0);
            }
        };
        el(&mut m, 6, &[6, 0, 0, 0, 0, 0, 0, 0]);
        el(&mut m, 5, &[rows.to_le_bytes(), cols.to_le_bytes()].concat());
        el(&mut m, 1, name.as_bytes());
        el(&mut m, 9, &data.iter().flat_map(|v| v.to_le_bytes()).collect::<Vec<u8>>());
        el(&mut h, 14, &m);
        h
    }

    #[test]
    fn a_hand_written_matrix_reads_column_by_column() {
        let b = file("data", 2, 3, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        let v = read(Path::new("x.mat"), &b, 100).unwrap();
        assert_eq!(v.len(), 1);
        assert_eq!((v[0].name.as_str(), v[0].class, v[0].dims), ("data", "double", (2, 3)));
        assert_eq!(v[0].column(1).unwrap(), &[3.0, 4.0]);
        assert!(v[0].column(3).is_none());
    }

    #[test]
    fn a_truncated_file_is_an_error_not_a_panic() {
        let b = file("data", 2, 3, &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0]);
        for cut in [0, 100, 131, 140, 170, b.len() - 1] {
            let r = read(Path::new("x.mat"), &b[..cut], 100);
            assert!(r.is_err(), "cut at {cut}");
        }
        let mut wrong = b.clone();
        wrong[126] = b'X';
        assert!(read(Path::new("x.mat"), &wrong, 100).unwrap_err().to_string().contains("not a MAT-file"));
    }
}
