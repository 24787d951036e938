//! Universal File Format, dataset 58 (function at nodal DOF), ASCII: what Simcenter Testlab, LMS, B&K and
//! m+p export for time histories and FRFs. A file is a sequence of datasets, each between lines holding
//! `-1` in columns 5–6, the first line after the opening `-1` giving the dataset type. Dataset 151 (the
//! header: model, description, programs and dates) is read for the recording's provenance ([`header`]);
//! dataset 164 (units: code, description, and the factors that divide file values into SI) applies to the
//! datasets 58 after it ([`Function::units`], [`Function::ordinate_si`]); 55 (modes) is read by
//! [`read_modes`]; others are skipped. Record layout (fixed columns) as in the SDRC
//! "Universal Dataset Number 58" description:
//!
//! 1–5: ID lines (80A); 6: function type, id, version, load case, response entity/node/direction, reference
//! entity/node/direction — `2(I5,I10),2(1X,10A1,I10,I4)`; 7: ordinate data type (2 real single, 4 real
//! double, 5 complex single, 6 complex double), number of values, abscissa spacing (1 even, 0 uneven),
//! abscissa minimum, increment, z value — `3I10,3E13.5`; 8–11: abscissa, ordinate numerator, ordinate
//! denominator and z axis: data type, length/force/temperature unit exponents, label, units —
//! `I10,3I5,2(1X,20A1)`; 12: the values (for uneven spacing each preceded by its abscissa; complex values
//! as real, imaginary).
//!
//! Numbers are read as tokens rather than by column, so fields that touch (`-1.2E+00-3.4E+00`) split
//! correctly. Binary 58b (the same records 1–11, then the values as IEEE numbers) is read from the file's
//! bytes ([`read_bytes`]).

pub mod encoding;
pub mod geometry;
pub(super) mod inspect;
mod modes;
mod types;
mod write;

pub use encoding::{Encoding, Header58, Verbatim};
pub use modes::{read_modes, write55, Mode};
pub use types::{function_type_name, function_types};
pub use write::{gear_dof, write, write_bytes, write_header};

use crate::error::{Diagnostic, Error, Pos, Result};
use crate::numerics::C64;
use crate::recording::ambiguous;
use crate::recording::file_error;
use crate::recording::read_data_file;
use crate::recording::ReadSpec;
use crate::recording::MAX_SAMPLE_RATE_HZ;
use crate::recording::UNITS_READ;
use std::path::Path;

/// The most values a dataset may announce (a file's size is bounded before it is read, too).
pub const MAX_VALUES: usize = 20_000_000;

/// One axis's description (records 8–11).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct AxisInfo {
    /// Specific data type: 0 unknown, 1 general, 8 displacement, 11 velocity, 12 acceleration, 13 force,
    /// 17 time, 18 frequency, …
    pub data_type: i32,
    /// Length unit exponent.
    pub length_exp: i32,
    /// Force unit exponent.
    pub force_exp: i32,
    /// Temperature unit exponent.
    pub temperature_exp: i32,
    /// Label.
    pub label: String,
    /// Units label.
    pub units: String,
}

/// The axes of a receptance: frequency (Hz), displacement (m) over force (N).
pub fn receptance_axes() -> [AxisInfo; 4] {
    frf_axes(8)
}

/// The axes of an FRF over frequency (Hz) of displacement (data type 8, m), velocity (11, m/s) or
/// acceleration (12, m/s²) over force (N).
pub fn frf_axes(data_type: i32) -> [AxisInfo; 4] {
    let (label, units) = match data_type {
        11 => ("Velocity", "m/s"),
        12 => ("Acceleration", "m/s^2"),
        _ => ("Displacement", "m"),
    };
    [
        AxisInfo { data_type: 18, label: "Frequency".into(), units: "Hz".into(), ..Default::default() },
        AxisInfo { data_type, length_exp: 1, label: label.into(), units: units.into(), ..Default::default() },
        AxisInfo { data_type: 13, force_exp: 1, label: "Force".into(), units: "N".into(), ..Default::default() },
        AxisInfo::default(),
    ]
}

/// Dataset 164, units: record 1 `I10,20A1,I10` (code, description, temperature mode 1 absolute / 2
/// relative), record 2 `3D25.17` (length, force and temperature factors), record 3 `D25.17` (temperature
/// offset). "To convert from universal file units to SI divide by the appropriate factor": a file in
/// millimetres has the length factor 1000.
#[derive(Debug, Clone, PartialEq)]
pub struct Units {
    /// Units code (1 SI metre/newton, 2 BG foot/pound, 3 MG metre/kgf, 4 BA foot/poundal, 5 MM mm/milli-newton,
    /// 6 CM cm/centi-newton, 7 IN inch/pound, 8 GM mm/kgf, 9 user).
    pub code: i32,
    /// Its description.
    pub description: String,
    /// Temperature mode (1 absolute, 2 relative).
    pub temperature_mode: i32,
    /// Length, force and temperature factors (file units per SI unit).
    pub length: f64,
    /// Force factor.
    pub force: f64,
    /// Temperature factor.
    pub temperature: f64,
    /// Temperature offset.
    pub temperature_offset: f64,
}

impl Units {
    /// SI (code 1), as gearlab writes.
    pub fn si() -> Units {
        Units {
            code: 1,
            description: "SI - mks (Newton)".into(),
            temperature_mode: 2,
            length: 1.0,
            force: 1.0,
            temperature: 1.0,
            temperature_offset: 273.15,
        }
    }
}

/// Dataset 151, the header: records 1–3 and 6 (`80A1`: model file name, its description, the program that
/// created the database, the program that wrote the universal file) and the dates of records 4, 5 and 7
/// (`10A1,10A1`: date, time).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Header {
    /// Model file name.
    pub model: String,
    /// Model file description.
    pub description: String,
    /// Program which created the database.
    pub program: String,
    /// Date and time the database was created.
    pub created: String,
    /// Program which wrote the universal file.
    pub written_by: String,
    /// Date and time the universal file was written.
    pub written: String,
}

impl Header {
    /// One line for a report: the description (or model), the program that wrote the file and when.
    pub fn summary(&self) -> String {
        let real = |s: &str| !s.is_empty() && !s.eq_ignore_ascii_case("none");
        let mut parts: Vec<String> = Vec::new();
        if real(&self.description) {
            parts.push(self.description.clone());
        } else if real(&self.model) {
            parts.push(self.model.clone());
        }
        let by = if real(&self.written_by) { &self.written_by } else { &self.program };
        if real(by) {
            parts.push(by.clone());
        }
        if real(&self.written) {
            parts.push(self.written.clone());
        }
        parts.join(", ")
    }
}

/// One dataset 58.
#[derive(Debug, Clone, PartialEq)]
pub struct Function {
    /// ID lines 1–5 (line 1 usually names the function).
    pub id: [String; 5],
    /// Function type: 1 time response, 2 auto spectrum, 3 cross spectrum, 4 FRF, …
    pub function_type: i32,
    /// Response entity name, node and direction (±1…±6 for X…RZ).
    pub response: (String, i64, i32),
    /// Reference entity name, node and direction.
    pub reference: (String, i64, i32),
    /// The abscissa of each value.
    pub x: Vec<f64>,
    /// The values (imaginary parts 0 for a real function).
    pub y: Vec<C64>,
    /// Whether the ordinate is complex.
    pub complex: bool,
    /// Whether the abscissa was written as minimum and increment.
    pub even: bool,
    /// Abscissa, numerator, denominator and z-axis descriptions.
    pub axes: [AxisInfo; 4],
    /// The units (dataset 164) in force where the dataset stands: the last one before it in the file.
    pub units: Option<Units>,
    /// A read dataset's header records as the file holds them (`None` for a function gearlab made).
    pub verbatim: Option<Box<Verbatim>>,
}

fn bad(path: &Path, line: usize, message: impl Into<String>) -> Error {
    bad_with(path, line, message, "a UFF file of datasets 58 (ASCII or binary 58b), as test software exports them")
}

fn bad_with(path: &Path, line: usize, message: impl Into<String>, hint: &str) -> Error {
    Error::Spec(Box::new(Diagnostic {
        file: path.display().to_string(),
        pos: Pos { line: line.max(1) as u64, column: 1 },
        path: String::new(),
        message: message.into(),
        hint: Some(hint.into()),
        snippet: None,
    }))
}

/// An error in a dataset 55.
fn bad55(path: &Path, line: usize, message: impl Into<String>) -> Error {
    bad_with(path, line, message, "a UFF file of datasets 55 (modes), as modal analysis software exports them")
}

/// Characters `a..b` of a line (0-based, clipped), trimmed. Fields are counted in characters, as the
/// format's fixed columns are (one byte a character in the Latin-1 files test software writes; a UTF-8 `µ`
/// is one character too), never sliced inside one.
fn cols(line: &str, a: usize, b: usize) -> &str {
    let at = |k: usize| line.char_indices().nth(k).map_or(line.len(), |(i, _)| i);
    let (from, to) = (at(a), at(b));
    line.get(from..to.max(from)).unwrap_or("").trim()
}

/// A UFF file's text: UTF-8 where the bytes are UTF-8, else Windows-1252 ([`encoding`]: Latin-1 with
/// 0x80–0x9F printable, each byte one character: what Windows acquisition software writes, e.g. a `²` or
/// `µ` in a unit label). `None` for a file with NUL or other control bytes that no text file has.
pub fn text(b: &[u8]) -> Option<std::borrow::Cow<'_, str>> {
    text_in(b).map(|t| t.0)
}

/// [`text`] with the encoding found.
fn text_in(b: &[u8]) -> Option<(std::borrow::Cow<'_, str>, Encoding)> {
    if b.iter().any(|&c| c < 0x20 && !matches!(c, b'\n' | b'\r' | b'\t' | 0x0c | 0x1a)) {
        return None;
    }
    Some(encoding::decode(b))
}

/// The numbers of a data line, as tokens (Fortran `D` exponents read too).
fn numbers(line: &str) -> std::result::Result<Vec<f64>, String> {
    let mut out = Vec::new();
    let b = line.as_bytes();
    let mut i = 0;
    while i < b.len() {
        if b[i] == b' ' {
            i += 1;
            continue;
        }
        let start = i;
        if b[i] == b'+' || b[i] == b'-' {
            i += 1;
        }
        while i < b.len() && (b[i].is_ascii_digit() || b[i] == b'.') {
            i += 1;
        }
        if i < b.len() && matches!(b[i], b'E' | b'e' | b'D' | b'd') {
            i += 1;
            if i < b.len() && (b[i] == b'+' || b[i] == b'-') {
                i += 1;
            }
            while i < b.len() && b[i].is_ascii_digit() {
                i += 1;
            }
        }
        let tok = line[start..i].replace(['D', 'd'], "E");
        match tok.parse::<f64>() {
            Ok(v) if v.is_finite() && i > start => out.push(v),
            _ => {
                // The token as written: up to the next space, whole characters (a `µ` is not cut).
                let word = line[start..].split(' ').next().unwrap_or("");
                let word: String = word.chars().take(40).collect();
                return Err(format!("`{word}` is not a number"));
            }
        }
    }
    Ok(out)
}

/// Dataset 164 of `lines[a..b]` (records 1–3 after the type line), line numbers in messages counted from
/// `base` (as for [`read58`]).
fn read164(path: &Path, lines: &[&str], a: usize, b: usize, base: usize) -> Result<Units> {
    let bad_with = |path: &Path, line: usize, m: &str, hint: &str| bad_with(path, base + line, m, hint);
    let hint = "a dataset 164: `I10,20A1,I10` (code, description, temperature mode), then `3D25.17` (length, \
                force and temperature factors) and `D25.17` (temperature offset)";
    if b < a + 2 {
        return Err(bad_with(path, a, "a dataset 164 needs its code and factor records", hint));
    }
    let r1 = lines[a];
    let code = cols(r1, 0, 10)
        .parse::<i32>()
        .map_err(|_| bad_with(path, a + 1, "the units code is not a whole number", hint))?;
    let nums = numbers(&lines[a + 1..b.min(a + 3)].join(" ")).map_err(|m| bad_with(path, a + 2, &m, hint))?;
    let positive = |v: Option<&f64>| v.copied().filter(|v| v.is_finite() && *v > 0.0);
    let (Some(length), Some(force), Some(temperature)) =
        (positive(nums.first()), positive(nums.get(1)), positive(nums.get(2)))
    else {
        return Err(bad_with(path, a + 2, "the length, force and temperature factors must be positive numbers", hint));
    };
    Ok(Units {
        code,
        description: cols(r1, 10, 30).to_string(),
        temperature_mode: cols(r1, 30, 40).parse().unwrap_or(0),
        length,
        force,
        temperature,
        temperature_offset: nums.get(3).copied().filter(|v| v.is_finite()).unwrap_or(0.0),
    })
}

/// Dataset 151 of `lines[a..b]`: text records, each whatever the writer put (missing ones blank).
fn read151(lines: &[&str], a: usize, b: usize) -> Header {
    let rec = |k: usize| if a + k < b { lines[a + k].trim().to_string() } else { String::new() };
    let date = |k: usize| {
        let l = if a + k < b { lines[a + k] } else { "" };
        format!("{} {}", cols(l, 0, 10), cols(l, 10, 20)).trim().to_string()
    };
    Header {
        model: rec(0),
        description: rec(1),
        program: rec(2),
        created: date(3),
        written_by: rec(5),
        written: date(6),
    }
}

/// The header (dataset 151) of a UFF file's bytes, where the file has one among its text datasets.
pub fn header(b: &[u8]) -> Option<Header> {
    // The header comes first; a binary payload later in the file is not scanned as text.
    let head = &b[..b.len().min(64 * 1024)];
    let text = text(head).unwrap_or_else(|| String::from_utf8_lossy(head));
    let lines: Vec<&str> = text.lines().map(|l| l.trim_end_matches('\r')).collect();
    let mut i = 0;
    while i + 1 < lines.len() {
        if lines[i].trim() == "-1" {
            let kind = lines[i + 1].split_whitespace().next().unwrap_or("");
            let end = (i + 2..lines.len()).find(|&k| lines[k].trim() == "-1")?;
            if kind == "151" {
                return Some(read151(&lines, i + 2, end));
            }
            if kind.starts_with("58") {
                return None;
            }
            i = end + 1;
        } else {
            i += 1;
        }
    }
    None
}

/// The SI factor of an axis: from its units label where it names a unit ([`super::si_factor`]), else from
/// the file's dataset 164 and the axis's unit exponents, else 1 (a blank or `NONE` label, no 164: SI).
/// `Err` names a label gearlab does not convert.
fn axis_si(a: &AxisInfo, units: Option<&Units>) -> std::result::Result<f64, String> {
    let label = a.units.trim();
    if !(label.is_empty() || label.eq_ignore_ascii_case("none")) {
        return super::si_factor(label).ok_or_else(|| label.to_string());
    }
    Ok(units.map_or(1.0, |u| {
        1.0 / (u.length.powi(a.length_exp) * u.force.powi(a.force_exp) * u.temperature.powi(a.temperature_exp))
    }))
}

/// Reads every dataset 58 of a UFF file, ASCII or binary (58b: the ASCII records 1–11, then the values as
/// IEEE numbers of the stated byte order, `n bytes` of them, then the closing `-1`), in file order.
#[allow(clippy::too_many_lines)] // 128 lines: to be split (issue #34, item 7)
pub fn read_bytes(path: &Path, b: &[u8]) -> Result<Vec<Function>> {
    // A file without a 58b dataset is text.
    let has_binary = b.windows(3).any(|w| w == b"58b");
    if !has_binary {
        let (text, enc) =
            text_in(b).ok_or_else(|| bad(path, 1, "this is not a text (UFF) file: it holds control bytes"))?;
        return Ok(read(path, &text)?.into_iter().map(|f| f.in_encoding(enc)).collect());
    }
    let mut out = Vec::new();
    let mut units: Option<Units> = None;
    let mut pos = 0usize;
    let mut line = 0usize;
    // Windows-1252 once a text line is not UTF-8 (ASCII records read and write the same in either).
    let encoding = std::cell::Cell::new(Encoding::Utf8);
    // The next line (without its end) and where the one after starts.
    let next = |pos: usize| -> (String, usize) {
        let end = b[pos..].iter().position(|&c| c == b'\n').map_or(b.len(), |k| pos + k);
        let l = match text_in(&b[pos..end]) {
            Some((t, e)) => {
                if e == Encoding::Windows1252 {
                    encoding.set(e);
                }
                t.to_string()
            }
            None => String::from_utf8_lossy(&b[pos..end]).to_string(),
        };
        (l.trim_end_matches('\r').to_string(), (end + 1).min(b.len()))
    };
    while pos < b.len() {
        let (l, after) = next(pos);
        line += 1;
        if l.trim().is_empty() {
            pos = after;
            continue;
        }
        if l.trim() != "-1" {
            return Err(bad(path, line, "expected `-1`, the start of a dataset"));
        }
        pos = after;
        if pos >= b.len() {
            break;
        }
        let (kind_line, after) = next(pos);
        line += 1;
        pos = after;
        let kind = kind_line.split_whitespace().next().unwrap_or("").to_string();
        if kind == "58b" {
            let field =
                |a: usize, z: usize| kind_line.get(a..z.min(kind_line.len())).unwrap_or("").trim().parse::<i64>().ok();
            let (order, fp, n_lines, stated) = (field(7, 13), field(13, 19), field(19, 31), field(31, 43));
            let (Some(order), Some(n_lines), Some(_)) = (order, n_lines, stated) else {
                return Err(bad(path, line, "the 58b line does not give byte order, number of ASCII lines and bytes"));
            };
            if !(order == 1 || order == 2) || fp.is_some_and(|f| f != 2 && f != 0) || n_lines != 11 {
                return Err(bad(path, line, format!("58b with byte order {order}, floating-point format {fp:?} and {n_lines} ASCII lines; byte order 1 or 2, IEEE (2) and 11 lines are read")));
            }
            let first = line + 1;
            let mut header = Vec::new();
            for _ in 0..11 {
                if pos >= b.len() {
                    return Err(bad(path, line, "the file ends inside a 58b header"));
                }
                let (h, after) = next(pos);
                header.push(h);
                line += 1;
                pos = after;
            }
            // The payload's size follows from record 7 (values, real or complex, even or not): writers
            // disagree on the 58b line's byte count (pyuff counts one number per value even for complex
            // data), so the records decide and the count is only checked against the file's end.
            let rec7 = header.get(6).map(String::as_str).unwrap_or("");
            let num = |a: usize, z: usize| rec7.get(a..z.min(rec7.len())).and_then(|s| s.trim().parse::<i64>().ok());
            let (ord, count, spacing) = (num(0, 10).unwrap_or(0), num(10, 20).unwrap_or(0), num(20, 30).unwrap_or(1));
            let size = if matches!(ord, 2 | 5) { 4 } else { 8 };
            let per = (if matches!(ord, 5 | 6) { 2 } else { 1 }) + usize::from(spacing == 0);
            let n_bytes =
                usize::try_from(count).ok().filter(|c| (1..=MAX_VALUES).contains(c)).map_or(0, |c| c * per * size);
            if n_bytes > b.len() - pos {
                return Err(bad(
                    path,
                    line,
                    format!(
                        "the 58b dataset holds {n_bytes} bytes of values but {} follow: the file is truncated",
                        b.len() - pos
                    ),
                ));
            }
            let payload = &b[pos..pos + n_bytes];
            pos += n_bytes;
            let vals: Vec<f64> = payload
                .chunks_exact(size)
                .map(|c| match (size, order) {
                    (4, 1) => f32::from_le_bytes([c[0], c[1], c[2], c[3]]) as f64,
                    (4, _) => f32::from_be_bytes([c[0], c[1], c[2], c[3]]) as f64,
                    (_, 1) => f64::from_le_bytes(c.try_into().unwrap_or_default()),
                    _ => f64::from_be_bytes(c.try_into().unwrap_or_default()),
                })
                .collect();
            if vals.iter().any(|v| !v.is_finite()) {
                return Err(bad(path, line, "the 58b values hold NaN or infinity"));
            }
            let refs: Vec<&str> = header.iter().map(String::as_str).collect();
            let f = read58(path, &refs, 0, 11, first - 1, Some(vals))?.in_encoding(encoding.get());
            out.push(Function { units: units.clone(), ..f });
            // The closing `-1` (after the payload, perhaps on the same line).
            let (rest, after) = next(pos);
            if rest.trim() != "-1" {
                let (l2, after2) = next(after);
                if !(rest.trim().is_empty() && l2.trim() == "-1") {
                    return Err(bad(path, line + 1, "a 58b dataset must close with `-1` right after its bytes"));
                }
                pos = after2;
                line += 2;
            } else {
                pos = after;
                line += 1;
            }
            continue;
        }
        // An ASCII dataset: its lines up to the closing `-1`.
        let from = line;
        let mut lines = vec![kind_line.clone()];
        loop {
            if pos >= b.len() {
                return Err(bad(path, from, "the dataset has no closing `-1` line (a truncated file?)"));
            }
            let (l, after) = next(pos);
            line += 1;
            pos = after;
            if l.trim() == "-1" {
                break;
            }
            lines.push(l);
        }
        let refs: Vec<&str> = lines.iter().map(String::as_str).collect();
        match kind.as_str() {
            "58" => {
                let f = read58(path, &refs, 1, refs.len(), from - 1, None)?.in_encoding(encoding.get());
                out.push(Function { units: units.clone(), ..f });
            }
            "164" => {
                units = Some(read164(path, &refs, 1, refs.len(), from - 1)?);
            }
            k if k.parse::<u32>().is_ok() => {}
            k => return Err(bad(path, from, format!("`{k}` is not a dataset number"))),
        }
    }
    if out.is_empty() {
        return Err(bad(path, 1, "the file holds no dataset 58 (function at nodal DOF)"));
    }
    Ok(out)
}

/// The datasets of a UFF file's lines: (dataset type, first line after the type line, closing `-1` line),
/// each between `-1` lines; `strict` refuses text between datasets (for 58, whose files hold nothing else).
fn datasets<'a>(
    path: &Path,
    lines: &[&'a str],
    strict: bool,
    bad: fn(&Path, usize, &str) -> Error,
) -> Result<Vec<(&'a str, usize, usize)>> {
    let delim = |l: &str| l.trim() == "-1";
    let mut out = Vec::new();
    let mut i = 0;
    while i < lines.len() {
        if !delim(lines[i]) {
            if strict && !lines[i].trim().is_empty() {
                return Err(bad(path, i + 1, "expected `-1`, the start of a dataset"));
            }
            i += 1;
            continue;
        }
        let start = i + 1;
        let Some(kind_line) = lines.get(start) else { break };
        let Some(end) = (start + 1..lines.len()).find(|&k| delim(lines[k])) else {
            return Err(bad(path, start + 1, "the dataset has no closing `-1` line (a truncated file?)"));
        };
        out.push((kind_line.split_whitespace().next().unwrap_or(""), start + 1, end));
        i = end + 1;
    }
    Ok(out)
}

/// Reads every dataset 58 of a UFF file's text, in file order.
pub fn read(path: &Path, text: &str) -> Result<Vec<Function>> {
    let lines: Vec<&str> = text.lines().map(|l| l.trim_end_matches('\r')).collect();
    let mut out = Vec::new();
    let mut units = None;
    let sets = datasets(path, &lines, true, |p, l, m| bad(p, l, m))?;
    let mut kinds: Vec<&str> = sets.iter().map(|s| s.0).collect();
    kinds.dedup();
    for (kind, a, end) in sets {
        match kind {
            "58" => out.push(Function { units: units.clone(), ..read58(path, &lines, a, end, 0, None)? }),
            "164" => units = Some(read164(path, &lines, a, end, 0)?),
            "58b" => {
                return Err(bad(path, a, "a binary dataset 58b in text; read the file's bytes (`read_bytes`)"));
            }
            _ if kind.parse::<u32>().is_ok() => {}
            _ => return Err(bad(path, a, format!("`{kind}` is not a dataset number"))),
        }
    }
    if out.is_empty() {
        return Err(bad_with(
            path,
            1,
            format!("the file holds no dataset 58 (function at nodal DOF); its datasets: {}", kinds.join(", ")),
            "recordings and FRFs are datasets 58; modes (datasets 55) are read by `measured_modes`; geometry (15, 2411, 2412) is not read",
        ));
    }
    Ok(out)
}

/// Records 1–12 of one dataset 58: `lines[a..b]`, line numbers in messages counted from `base`; the values
/// are read from records 12 on, or given (`binary`, the payload of a dataset 58b).
#[allow(clippy::too_many_lines)] // 97 lines: to be split (issue #34, item 7)
fn read58(path: &Path, lines: &[&str], a: usize, b: usize, base: usize, binary: Option<Vec<f64>>) -> Result<Function> {
    let bad = |path: &Path, line: usize, m: String| bad(path, base + line, m);
    if b < a + 11 {
        return Err(bad(path, b + 1, format!("a dataset 58 needs 11 header records, this one has {}", b - a)));
    }
    let int = |k: usize, s: &str, what: &str| -> Result<i64> {
        if s.is_empty() {
            return Ok(0);
        }
        s.parse::<i64>().map_err(|_| bad(path, k + 1, format!("{what}: `{s}` is not a whole number")))
    };
    let real = |k: usize, s: &str, what: &str| -> Result<f64> {
        s.replace(['D', 'd'], "E")
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| bad(path, k + 1, format!("{what}: `{s}` is not a number")))
    };
    let id: [String; 5] = std::array::from_fn(|k| lines[a + k].trim_end().to_string());
    let r6 = lines[a + 5];
    let function_type = int(a + 5, cols(r6, 0, 5), "function type")? as i32;
    let response = (
        cols(r6, 31, 41).to_string(),
        int(a + 5, cols(r6, 41, 51), "response node")?,
        int(a + 5, cols(r6, 51, 55), "response direction")? as i32,
    );
    let reference = (
        cols(r6, 56, 66).to_string(),
        int(a + 5, cols(r6, 66, 76), "reference node")?,
        int(a + 5, cols(r6, 76, 80), "reference direction")? as i32,
    );
    let r7 = lines[a + 6];
    let ord = int(a + 6, cols(r7, 0, 10), "ordinate data type")?;
    let n = int(a + 6, cols(r7, 10, 20), "number of values")?;
    let spacing = int(a + 6, cols(r7, 20, 30), "abscissa spacing")?;
    let complex = match ord {
        2 | 4 => false,
        5 | 6 => true,
        _ => return Err(bad(path, a + 7, format!("ordinate data type {ord}; 2, 4 (real) or 5, 6 (complex) are read"))),
    };
    if !(1..=MAX_VALUES as i64).contains(&n) {
        return Err(bad(path, a + 7, format!("{n} values; from 1 to {} are read", MAX_VALUES)));
    }
    let n = n as usize;
    let even = match spacing {
        1 => true,
        0 => false,
        _ => return Err(bad(path, a + 7, format!("abscissa spacing {spacing}; 1 (even) or 0 (uneven)"))),
    };
    let (x0, dx) = if even {
        (real(a + 6, cols(r7, 30, 43), "abscissa minimum")?, real(a + 6, cols(r7, 43, 56), "abscissa increment")?)
    } else {
        (0.0, 0.0)
    };
    let axes: [AxisInfo; 4] = {
        let mut v = Vec::new();
        for k in 0..4 {
            let r = lines[a + 7 + k];
            v.push(AxisInfo {
                data_type: int(a + 7 + k, cols(r, 0, 10), "data type")? as i32,
                length_exp: int(a + 7 + k, cols(r, 10, 15), "length exponent")? as i32,
                force_exp: int(a + 7 + k, cols(r, 15, 20), "force exponent")? as i32,
                temperature_exp: int(a + 7 + k, cols(r, 20, 25), "temperature exponent")? as i32,
                label: cols(r, 26, 46).to_string(),
                units: cols(r, 47, 67).to_string(),
            });
        }
        v.try_into().map_err(|_| bad(path, a + 8, "axis records".to_string()))?
    };
    let per = (if complex { 2 } else { 1 }) + usize::from(!even);
    let vals = match binary {
        Some(v) => v,
        None => {
            let mut vals = Vec::with_capacity(n * per);
            for (k, l) in lines.iter().enumerate().take(b).skip(a + 11) {
                vals.extend(numbers(l).map_err(|m| bad(path, k + 1, m))?);
                if vals.len() > n * per {
                    break;
                }
            }
            vals
        }
    };
    if vals.len() != n * per {
        return Err(bad(
            path,
            b,
            format!("the dataset announces {n} values ({} numbers) but holds {}", n * per, vals.len()),
        ));
    }
    // Each value's numbers: [x,] re [, im]; the abscissa formed as x0 + k·dx where it is even.
    let x: Vec<f64> =
        if even { (0..n).map(|k| x0 + k as f64 * dx).collect() } else { vals.iter().step_by(per).copied().collect() };
    let skip = usize::from(!even);
    let y: Vec<C64> = vals
        .chunks_exact(per)
        .map(|v| if complex { C64::new(v[skip], v[skip + 1]) } else { C64::new(v[skip], 0.0) })
        .collect();
    let records = lines[a..a + 11].iter().map(|l| (*l).to_string()).collect();
    let fields = Header58 {
        id: id.clone(),
        function_type,
        response: response.clone(),
        reference: reference.clone(),
        axes: axes.clone(),
    };
    let verbatim = Some(Box::new(Verbatim { records, encoding: Encoding::Utf8, fields }));
    Ok(Function { id, function_type, response, reference, x, y, complex, even, axes, units: None, verbatim })
}

/// Time stamps, the sample rate where they are even, the channels, and the file's header (dataset 151) in
/// one line.
pub(super) type UffTime = (Vec<f64>, Option<f64>, Vec<Vec<f64>>, Option<String>);

/// The time-response functions (UFF 58, function type 1) of a UFF file chosen by `spec.channels` (by the
/// function's name, its ID line 1, or its 1-based number among the time responses): their common time
/// stamps, the sample rate when the abscissa is even, and the channels.
#[allow(clippy::too_many_lines)] // 85 lines: to be split (issue #34, item 7)
pub(super) fn read_uff_time(path: &Path, spec: &ReadSpec) -> Result<UffTime> {
    let bytes = read_data_file(path, spec.max_bytes, "cannot read the UFF file")?;
    let all = read_bytes(path, &bytes)?;
    let header = header(&bytes).map(|h| h.summary()).filter(|s| !s.is_empty());
    let times: Vec<&Function> = all.iter().filter(|f| f.function_type == 1).collect();
    if times.is_empty() {
        return Err(file_error(
            path,
            0,
            "the file holds no time response (UFF 58 function type 1)",
            Some("FRFs from UFF are read by `frf: {file}` of the analyses that take one"),
        ));
    }
    let names: Vec<String> = times.iter().map(|f| f.id[0].trim().to_string()).collect();
    let mut picked = Vec::new();
    for (name, col) in spec.channels {
        let same: Vec<usize> = (0..names.len()).filter(|&k| names[k] == *col).collect();
        if same.len() > 1 {
            let c: Vec<String> = same
                .iter()
                .map(|k| {
                    format!("{} (response node {} direction {})", k + 1, times[*k].response.1, times[*k].response.2)
                })
                .collect();
            return Err(ambiguous(path, &format!("channel `{name}`"), col, "time responses", &c));
        }
        let k = same
            .first()
            .copied()
            .or_else(|| col.parse::<usize>().ok().filter(|&k| k >= 1 && k <= times.len()).map(|k| k - 1));
        match k {
            Some(k) => picked.push(times[k]),
            None => {
                return Err(file_error(
                    path,
                    0,
                    format!("channel `{name}` asks for `{col}`, which is not a time response of the file"),
                    Some(&format!("the file's time responses: {} (or 1 to {})", names.join(", "), times.len())),
                ))
            }
        }
    }
    let first = picked[0];
    if first.x.len() > spec.max_rows {
        return Err(file_error(
            path,
            0,
            format!("has more than {} samples", spec.max_rows),
            Some("split the recording or raise the limit"),
        ));
    }
    for f in &picked[1..] {
        if f.x != first.x {
            return Err(file_error(
                path,
                0,
                format!("the time responses `{}` and `{}` are sampled differently", first.id[0].trim(), f.id[0].trim()),
                Some("channels of one recording share their time axis"),
            ));
        }
    }
    if first.x.len() < 2 || first.x.windows(2).any(|w| w[1] <= w[0]) {
        return Err(file_error(path, 0, "the time axis has fewer than two samples or is not increasing", None));
    }
    let rate = first.even.then(|| (first.x.len() - 1) as f64 / (first.x[first.x.len() - 1] - first.x[0]));
    if let Some(r) = rate.filter(|r| !(r.is_finite() && *r <= MAX_SAMPLE_RATE_HZ)) {
        return Err(file_error(
            path,
            0,
            format!("a sample rate of {r:e} Hz, which no instrument records"),
            Some("the abscissa must be in seconds"),
        ));
    }
    let mut cols = Vec::new();
    for f in &picked {
        // The ordinate's units label (or the file's dataset 164 with the axis's exponents), to SI.
        let k = f.ordinate_si().map_err(|unit| {
            file_error(
                path,
                0,
                format!("the time response `{}` is in `{unit}`, a unit gearlab does not convert", f.id[0].trim()),
                Some(UNITS_READ),
            )
        })?;
        cols.push(f.y.iter().map(|v| v.re * k).collect());
    }
    Ok((first.x.clone(), rate, cols, header))
}

/// A UFF recording (datasets 58 of time responses): at the files' common rate where they have one, else
/// at their time stamps.
pub(super) fn read_recording(path: &Path, spec: &ReadSpec) -> Result<super::Raw> {
    let (t, even_rate, cols, header) = read_uff_time(path, spec)?;
    let timing = even_rate.map_or(super::Timing::Stamps(t, None), |fs| super::Timing::Rate(fs, true));
    Ok(super::Raw { timing, cols, provenance: header, warnings: Vec::new() })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frf() -> Function {
        Function {
            id: ["sun.x / sun.x".into(), "model receptance".into(), String::new(), String::new(), String::new()],
            function_type: 4,
            response: ("sun".into(), 3, 1),
            reference: ("sun".into(), 3, 1),
            x: (0..7).map(|k| 10.0 + 2.5 * k as f64).collect(),
            y: (0..7).map(|k| C64::new(1e-7 / (1.0 + k as f64), -3e-8 * k as f64)).collect(),
            complex: true,
            even: true,
            axes: receptance_axes(),
            units: None,
            verbatim: None,
        }
    }

    #[test]
    fn a_written_dataset_reads_back_exactly_even_and_uneven_real_and_complex() {
        let p = Path::new("t.uff");
        let mut uneven = frf();
        uneven.x[3] = 17.9;
        uneven.even = false;
        let mut time = frf();
        time.function_type = 1;
        time.complex = false;
        time.y.iter_mut().for_each(|v| v.im = 0.0);
        let all = vec![frf(), uneven, time];
        let text = write(&all);
        assert!(text.contains("E+01") && text.contains("E-07"), "{text}");
        for l in text.lines() {
            assert!(l.len() <= 80, "{l:?}");
        }
        let back = read(p, &text).unwrap();
        assert_eq!(back.len(), 3);
        for (a, b) in all.iter().zip(&back) {
            assert_eq!(a.function_type, b.function_type);
            assert_eq!((&a.response, &a.reference), (&b.response, &b.reference));
            assert_eq!(a.complex, b.complex);
            for (x, y) in a.x.iter().zip(&b.x) {
                assert!((x - y).abs() <= 1e-11 * x.abs(), "{x} {y}");
            }
            for (x, y) in a.y.iter().zip(&b.y) {
                assert!((x - y).norm() <= 1e-11 * x.norm(), "{x} {y}");
            }
            assert_eq!(a.axes[1].units, b.axes[1].units);
        }
        assert!(back[0].even && !back[1].even);
    }

    #[test]
    fn touching_fields_and_truncated_files() {
        assert_eq!(numbers("-1.25000E+00-2.50000E-01 3.0D+00").unwrap(), vec![-1.25, -0.25, 3.0]);
        assert!(numbers("1.0E+00 abc").is_err());
        let p = Path::new("t.uff");
        let text = write(&[frf()]);
        let cut: String = text.lines().take(14).map(|l| format!("{l}\n")).collect();
        let e = read(p, &cut).unwrap_err().to_string();
        assert!(e.contains("no closing `-1`"), "{e}");
        let short = text.replacen("         6         7", "         6         9", 1);
        let e = read(p, &short).unwrap_err().to_string();
        assert!(e.contains("announces 9 values"), "{e}");
        let e = read(
            p,
            "    -1\n    58b     1     1          11        1000     0     0           0           0\n    -1\n",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("58b"), "{e}");
        assert!(read(p, "    -1\n   151\nx\n    -1\n").unwrap_err().to_string().contains("no dataset 58"));
    }
}
