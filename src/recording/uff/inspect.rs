//! A UFF file's datasets from their headers, streamed: the values of an ASCII dataset are passed over line
//! by line and a 58b dataset's bytes are skipped by seeking, so memory is bounded by a header, whatever the
//! file's size (`gearlab inspect`).

use super::{bad, cols, function_type_name, text};
use crate::error::Result;
use crate::recording::contents::Entry;
use std::io::{BufRead, BufReader, Read, Seek};
use std::path::Path;

/// The longest line read (a UFF line is 80 columns; a 58b's payload is skipped, not read as a line).
const MAX_LINE: usize = 64 * 1024;

/// What a UFF file holds: its header (dataset 151's summary), one entry per dataset 58/58b/55 and per
/// geometry dataset, and a warning per dataset type gearlab does not read.
pub fn inspect(path: &Path) -> Result<(Option<String>, Vec<Entry>, Vec<String>)> {
    let io = |e: std::io::Error| crate::recording::read_error(path, "cannot read the UFF file", e);
    let f = std::fs::File::open(path).map_err(io)?;
    let size = f.metadata().map_err(io)?.len();
    let mut r = BufReader::with_capacity(1 << 16, f);
    let (mut header, mut out, mut warnings) = (None, Vec::new(), Vec::new());
    let mut lineno = 0usize;
    let mut buf = Vec::new();
    let mut next = |r: &mut BufReader<std::fs::File>, lineno: &mut usize| -> Result<Option<String>> {
        buf.clear();
        let n = r.by_ref().take(MAX_LINE as u64).read_until(b'\n', &mut buf).map_err(io)?;
        if n == 0 {
            return Ok(None);
        }
        *lineno += 1;
        let t = text(&buf).ok_or_else(|| bad(path, *lineno, "this line holds control bytes: not a text (UFF) line"))?;
        Ok(Some(t.trim_end_matches(['\n', '\r']).to_string()))
    };
    while let Some(l) = next(&mut r, &mut lineno)? {
        if l.trim() != "-1" {
            continue;
        }
        let Some(kind_line) = next(&mut r, &mut lineno)? else { break };
        let at = lineno;
        let kind = kind_line.split_whitespace().next().unwrap_or("").to_string();
        let mut lines = Vec::new();
        let binary = kind == "58b";
        let want = match kind.as_str() {
            "58" | "58b" => 11,
            "151" | "164" => usize::MAX,
            "55" => 8,
            _ => 0,
        };
        while lines.len() < want {
            match next(&mut r, &mut lineno)? {
                Some(x) if x.trim() == "-1" && !binary && want == usize::MAX => {
                    lines.push(x);
                    break;
                }
                Some(x) => lines.push(x),
                None => {
                    return Err(bad(
                        path,
                        lineno,
                        format!("the file ends inside the header of dataset {kind} (line {at})"),
                    ))
                }
            }
        }
        // The rest of the dataset: a 58b's bytes skipped, any other's lines counted up to its `-1`.
        let mut rest = 0usize;
        if binary {
            let pos = r.stream_position().map_err(io)?;
            let bytes = payload_58b(path, &lines[6], size - pos, lineno)?;
            r.seek_relative(bytes as i64).map_err(io)?;
        }
        if want != usize::MAX {
            loop {
                match next(&mut r, &mut lineno)? {
                    Some(x) if x.trim() == "-1" => break,
                    Some(_) => rest += 1,
                    None => break,
                }
            }
        }
        found(path, (&kind, at, binary), &lines, rest, (&mut header, &mut out, &mut warnings))?;
    }
    Ok((header, out, warnings))
}

/// What one dataset adds: an entry, the file's header (151) or a warning (a dataset gearlab does not read);
/// `rest` is the number of lines after its header.
fn found(
    path: &Path,
    (kind, at, binary): (&str, usize, bool),
    lines: &[String],
    rest: usize,
    (header, out, warnings): (&mut Option<String>, &mut Vec<Entry>, &mut Vec<String>),
) -> Result<()> {
    match kind {
        "58" | "58b" => out.push(function(path, at, lines, binary)?),
        "151" => {
            let mut b = b"    -1\n   151\n".to_vec();
            for x in lines {
                b.extend(x.as_bytes());
                b.push(b'\n');
            }
            *header = super::header(&b).map(|h| h.summary()).filter(|s| !s.is_empty());
        }
        "55" => {
            let r6 = super::numbers(&lines[5]).unwrap_or_default();
            let (data_type, per) =
                (r6.get(4).copied().unwrap_or(2.0) as usize, r6.get(5).copied().unwrap_or(6.0) as usize);
            let per_line = if data_type >= 5 { per.div_ceil(3) } else { per.div_ceil(6) };
            out.push(Entry {
                name: lines[1].trim().to_string(),
                kind: format!("{} (dataset 55)", if r6.get(1).copied() == Some(3.0) { "complex mode" } else { "mode" }),
                length: (rest / (1 + per_line)) as u64,
                value_type: Some(format!("{per} {} values a node", if data_type >= 5 { "complex" } else { "real" })),
                ..Entry::default()
            });
        }
        "15" | "2411" => out.push(Entry {
            name: "nodes".into(),
            kind: format!("geometry: nodes (dataset {kind})"),
            length: (if kind == "15" { rest } else { rest / 2 }) as u64,
            ..Entry::default()
        }),
        "82" => out.push(Entry {
            name: "trace line".into(),
            kind: "geometry: trace line (dataset 82)".into(),
            ..Entry::default()
        }),
        "2420" | "18" | "164" => {}
        _ => warnings.push(format!("dataset {kind} at line {at} is not read by gearlab (skipped)")),
    }
    Ok(())
}

/// The bytes of a 58b dataset's values, from its record 7 (values, real or complex, even or not; writers
/// disagree on the 58b line's count), checked against the `left` bytes of the file.
fn payload_58b(path: &Path, rec7: &str, left: u64, lineno: usize) -> Result<u64> {
    let num = |a: usize, z: usize| cols(rec7, a, z).parse::<u64>().unwrap_or(0);
    let (ord, count, spacing) = (num(0, 10), num(10, 20), num(20, 30));
    let bytes = count
        .saturating_mul(if matches!(ord, 2 | 5) { 4 } else { 8 })
        .saturating_mul((if matches!(ord, 5 | 6) { 2 } else { 1 }) + u64::from(spacing == 0));
    if bytes > left {
        return Err(bad(
            path,
            lineno,
            format!("the 58b dataset holds {bytes} bytes of values but {left} follow: the file is truncated"),
        ));
    }
    Ok(bytes)
}

/// A dataset 58's entry from its records 1–11.
fn function(path: &Path, at: usize, l: &[String], binary: bool) -> Result<Entry> {
    let int = |s: &str| s.parse::<i64>().unwrap_or(0);
    let (r6, r7) = (l[5].as_str(), l[6].as_str());
    let t = int(cols(r6, 0, 5)) as i32;
    let (ord, n, even) = (int(cols(r7, 0, 10)), int(cols(r7, 10, 20)), int(cols(r7, 20, 30)) == 1);
    if n < 0 {
        return Err(bad(path, at + 7, format!("{n} values")));
    }
    let dx = cols(r7, 43, 56).replace(['D', 'd'], "E").parse::<f64>().ok().filter(|v| v.is_finite() && *v > 0.0);
    let axis = |k: usize| {
        (int(cols(&l[7 + k], 0, 10)), cols(&l[7 + k], 26, 46).to_string(), cols(&l[7 + k], 47, 67).to_string())
    };
    let (x, y, den) = (axis(0), axis(1), axis(2));
    let dof = |a: usize| {
        let (name, node, dir) = (cols(r6, a, a + 10), int(cols(r6, a + 10, a + 20)), int(cols(r6, a + 20, a + 24)));
        format!("{} node {node} direction {dir}", if name.is_empty() || name == "NONE" { "" } else { name })
            .trim()
            .to_string()
    };
    let time = x.0 == 17 || t == 1;
    let units = match (y.2.is_empty() || y.2 == "NONE", den.0 != 0 && !(den.2.is_empty() || den.2 == "NONE")) {
        (false, true) => Some(format!("{}/{}", y.2, den.2)),
        (false, false) => Some(y.2.clone()),
        _ => None,
    };
    Ok(Entry {
        name: l[0].trim().to_string(),
        kind: format!("{} (type {t}{})", function_type_name(t), if binary { ", binary 58b" } else { "" }),
        length: n as u64,
        rate_hz: if time && even { dx.map(|d| 1.0 / d) } else { None },
        abscissa: Some(format!(
            "{}{}{}",
            if x.1.is_empty() || x.1 == "NONE" {
                if time {
                    "time"
                } else {
                    "abscissa"
                }
            } else {
                x.1.as_str()
            },
            if x.2.is_empty() || x.2 == "NONE" || x.1.contains(&format!("({})", x.2)) {
                String::new()
            } else {
                format!(" ({})", x.2)
            },
            match (even, dx) {
                (true, Some(d)) => format!(", step {d}"),
                (true, None) => String::new(),
                (false, _) => ", uneven".into(),
            }
        )),
        units,
        response: Some(dof(31)).filter(|s| !s.is_empty()),
        // A time response or an auto-spectrum has no reference, whatever its record 6 says.
        reference: Some(dof(56)).filter(|s| !s.is_empty() && !matches!(t, 1 | 2) && !s.ends_with("node 0 direction 0")),
        value_type: Some(
            match ord {
                2 => "real single",
                4 => "real double",
                5 => "complex single",
                6 => "complex double",
                _ => "unknown",
            }
            .into(),
        ),
    })
}
