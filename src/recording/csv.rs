//! CSV recordings: a header or none; comma, semicolon, tab or whitespace separated (found on the first
//! row); RFC 4180 quotes; decimal commas with `;` or tab; read in one streaming pass that keeps only the
//! requested columns, every line bounded in length. And the CSV text of a recording.

use super::{file_error, open_data, Bounded, Columns, Raw, ReadSpec, MAX_ABS_SAMPLE, MAX_LINE_BYTES};
use crate::error::{Error, Result};
use std::io::BufRead;
use std::path::Path;

/// Channels sampled at `times` as a CSV recording: a `t` column (s) and one column per channel (its name
/// a CSV cell by [`crate::num::csv_cell`]), every number in full (shortest round-trip) precision.
pub fn csv_text(names: &[String], times: &[f64], channels: &[Vec<f64>]) -> String {
    let mut csv = String::from("t");
    for n in names {
        csv.push(',');
        // Quoted where it must be (RFC 4180), never a formula a spreadsheet would run.
        csv.push_str(&crate::num::csv_cell(n));
    }
    csv.push('\n');
    for (s, t) in times.iter().enumerate() {
        csv.push_str(&format!("{t}"));
        for c in channels {
            csv.push_str(&format!(",{}", c[s]));
        }
        csv.push('\n');
    }
    csv
}

/// How the fields of a CSV row are separated: found once, on the first row, and kept for the file.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Sep {
    /// A character (`,`, `;`, tab).
    Char(char),
    /// Runs of spaces or tabs.
    Whitespace,
}

impl Sep {
    /// The separator of a row: `;` where it has one outside quotes (the European export, whose numbers may
    /// then have decimal commas), else a tab, else `,`, else whitespace.
    fn detect(line: &str) -> Sep {
        let mut quoted = false;
        let (mut semi, mut tab, mut comma) = (false, false, false);
        for c in line.chars() {
            match c {
                '"' => quoted = !quoted,
                ';' if !quoted => semi = true,
                '\t' if !quoted => tab = true,
                ',' if !quoted => comma = true,
                _ => {}
            }
        }
        if semi {
            Sep::Char(';')
        } else if tab {
            Sep::Char('\t')
        } else if comma {
            Sep::Char(',')
        } else {
            Sep::Whitespace
        }
    }

    fn name(self) -> &'static str {
        match self {
            Sep::Char(';') => "`;`",
            Sep::Char('\t') => "tab",
            Sep::Char(_) => "`,`",
            Sep::Whitespace => "spaces",
        }
    }
}

/// A number of a data field: `1.5`, `-2e-3`, and with a `;` or tab separator also `1,5` (a decimal comma);
/// `decimal_comma` stated in the spec forces (`Some(true)`: `1.5` is then not a number) or forbids it.
pub(super) fn number(f: &str, sep: Sep, decimal_comma: Option<bool>) -> Option<f64> {
    let f = f.trim();
    let comma =
        || (f.matches(',').count() == 1 && !f.contains('.')).then(|| f.replace(',', ".").parse::<f64>().ok()).flatten();
    match decimal_comma {
        Some(true) => f.parse::<f64>().ok().filter(|_| !f.contains('.')).or_else(comma),
        Some(false) => f.parse::<f64>().ok(),
        None => f.parse::<f64>().ok().or_else(|| if sep != Sep::Char(',') { comma() } else { None }),
    }
}

/// A reader that refuses a line longer than `max` bytes as it streams (so one endless line is refused at the
/// limit, not buffered whole by the CSV parser), and drops a leading UTF-8 byte-order mark (spreadsheet
/// exports), which is not part of the first header.
pub(super) struct LineLimit<R> {
    inner: R,
    max: usize,
    since_newline: usize,
    line: u64,
    /// The line found too long, if any (the error the parser returns is then this one's).
    too_long: TooLong,
    start: bool,
}

/// Where a [`LineLimit`] records the line it found too long.
pub(super) type TooLong = std::rc::Rc<std::cell::Cell<Option<u64>>>;

impl LineLimit<std::io::BufReader<Bounded>> {
    /// A data file (bounded by `max_bytes`, regular files only) behind a line limit of [`MAX_LINE_BYTES`],
    /// buffered by `capacity` bytes, and the cell that names the line found too long.
    fn open(path: &Path, max_bytes: u64, capacity: usize) -> Result<(Self, TooLong)> {
        let file = open_data(path, max_bytes)?;
        let too_long = TooLong::default();
        let limit = LineLimit {
            inner: std::io::BufReader::with_capacity(capacity, file),
            max: MAX_LINE_BYTES,
            since_newline: 0,
            line: 1,
            too_long: too_long.clone(),
            start: true,
        };
        Ok((limit, too_long))
    }
}

impl<R: BufRead> std::io::Read for LineLimit<R> {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        if self.start {
            self.start = false;
            let head = self.inner.fill_buf()?;
            if head.starts_with(&[0xef, 0xbb, 0xbf]) {
                self.inner.consume(3);
            }
        }
        let n = self.inner.read(buf)?;
        for &b in &buf[..n] {
            if b == b'\n' {
                self.since_newline = 0;
                self.line += 1;
            } else {
                self.since_newline += 1;
                if self.since_newline > self.max {
                    self.too_long.set(Some(self.line));
                    return Err(std::io::Error::other("line too long"));
                }
            }
        }
        Ok(n)
    }
}

/// The separator a CSV file is split by: the stated one, or the one found on its first row that is
/// neither blank nor a `#` comment.
pub(super) fn csv_separator(path: &Path, spec: &ReadSpec) -> Result<Sep> {
    match spec.dialect.delimiter {
        Some(' ') => return Ok(Sep::Whitespace),
        Some(c) => return Ok(Sep::Char(c)),
        None => {}
    }
    let (limit, too_long) = LineLimit::open(path, spec.max_bytes, 1 << 16)?;
    let mut r = std::io::BufReader::new(limit);
    let mut raw = Vec::new();
    loop {
        raw.clear();
        if let Err(e) = r.read_until(b'\n', &mut raw) {
            return Err(match too_long.get() {
                Some(line) => line_too_long(path, line),
                None => Error::io(path, "cannot read the recording", e),
            });
        }
        if raw.is_empty() {
            return Ok(Sep::Char(','));
        }
        let text = String::from_utf8_lossy(&raw);
        let text = text.trim();
        if !text.is_empty() && !text.starts_with('#') {
            return Ok(Sep::detect(text));
        }
    }
}

pub(super) fn line_too_long(path: &Path, line: u64) -> Error {
    file_error(
        path,
        line,
        format!("the line is longer than {} kiB; this is not a CSV of numbers", MAX_LINE_BYTES >> 10),
        Some("give a CSV of numbers, or a .wav file"),
    )
}

/// Reads a CSV file (RFC 4180 through the `csv` crate: quoted fields may hold the separator, `""` and line
/// breaks): returns (time or None, columns in `spec.channels` order).
#[allow(clippy::too_many_lines)] // 201 lines: to be split (issue #34, item 7)
pub fn read_csv(path: &Path, spec: &ReadSpec) -> Result<Columns> {
    let sep = csv_separator(path, spec)?;
    let dc = spec.dialect.decimal_comma;
    let (limit, too_long) = LineLimit::open(path, spec.max_bytes, 1 << 20)?;
    let delimiter = match sep {
        Sep::Char(c) if c.is_ascii() => c as u8,
        Sep::Char(c) => {
            return Err(file_error(
                path,
                0,
                format!("the delimiter `{c}` is not an ASCII character"),
                Some("use `,`, `;`, a tab or ' '"),
            ));
        }
        Sep::Whitespace => b' ',
    };
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .delimiter(delimiter)
        .comment(Some(b'#'))
        .trim(csv::Trim::All)
        .from_reader(limit);
    let not_text = |line: u64, what: &str| {
        file_error(
            path,
            line,
            format!("this is not a text (CSV) file: {what}"),
            Some("give a CSV of numbers, or a .wav file"),
        )
    };
    let mut header: Option<Vec<String>> = None;
    let mut idx: Vec<usize> = Vec::new();
    let mut t_idx: Option<usize> = None;
    let mut time = Vec::new();
    let mut cols: Vec<Vec<f64>> = vec![Vec::new(); spec.channels.len()];
    let mut rows = 0usize;
    let mut width = 0usize;
    let mut last_line = 1u64;
    // The file line of each time stamp, to point at a non-increasing one.
    let mut time_lines: Vec<u64> = Vec::new();
    let mut record = csv::ByteRecord::new();
    loop {
        match reader.read_byte_record(&mut record) {
            Ok(false) => break,
            Ok(true) => {}
            Err(e) => {
                return Err(match (too_long.get(), e.kind()) {
                    (Some(line), _) => line_too_long(path, line),
                    (None, csv::ErrorKind::Io(_)) => {
                        Error::io(path, "cannot read the recording", std::io::Error::other(e.to_string()))
                    }
                    (None, _) => file_error(path, e.position().map_or(0, |p| p.line()), e.to_string(), None),
                });
            }
        }
        let lineno = record.position().map_or(last_line, |p| p.line());
        let mut fields = Vec::with_capacity(record.len());
        for f in record.iter() {
            if f.contains(&0) {
                return Err(not_text(lineno, "it contains NUL bytes"));
            }
            let f = std::str::from_utf8(f).map_err(|_| not_text(lineno, "the line is not UTF-8"))?;
            // Runs of spaces separate once.
            if sep == Sep::Whitespace && f.is_empty() {
                continue;
            }
            fields.push(f.to_string());
        }
        if fields.iter().all(|f| f.is_empty()) {
            continue;
        }
        if header.is_none() && idx.is_empty() {
            // The first row: a header if any field is not a number.
            let is_header = fields.iter().any(|f| number(f, sep, dc).is_none());
            let names: Vec<String> =
                if is_header { fields.clone() } else { (1..=fields.len()).map(|i| i.to_string()).collect() };
            width = names.len();
            let find = |c: &str| -> Option<usize> {
                names
                    .iter()
                    .position(|n| n == c)
                    .or_else(|| c.parse::<usize>().ok().filter(|&k| k >= 1 && k <= names.len()).map(|k| k - 1))
            };
            // A header whose last field runs over lines and swallowed what should be the data: a quote
            // left open (a closed one holding line breaks is fine).
            let open_quote = || {
                Err(file_error(
                    path,
                    lineno,
                    "a quoted field opened on this line is not closed (it runs on to the end of the file)",
                    Some("close the quote, or remove it"),
                ))
            };
            let swallowed = names.last().is_some_and(|n| n.contains('\n'));
            for (name, col) in spec.channels {
                match find(col) {
                    Some(i) => idx.push(i),
                    None if swallowed => return open_quote(),
                    None => {
                        let mut have =
                            if is_header { names.join(", ") } else { format!("columns 1 to {}", names.len()) };
                        if names.len() == 1 && names[0].contains([',', ';', '\t']) {
                            have.push_str(&format!(
                                " (one column when split by {}: is `delimiter:` right?)",
                                sep.name()
                            ));
                        }
                        return Err(file_error(
                            path,
                            lineno,
                            format!("channel `{name}` asks for column `{col}`, which is not in the file"),
                            Some(&format!("the file has {have}")),
                        ));
                    }
                }
            }
            if let Some(tc) = spec.time_column {
                if swallowed && find(tc).is_none() {
                    return open_quote();
                }
                t_idx = Some(find(tc).ok_or_else(|| {
                    file_error(
                        path,
                        lineno,
                        format!("the time column `{tc}` is not in the file"),
                        Some(&format!("the file has {}", names.join(", "))),
                    )
                })?);
            }
            header = Some(names);
            if is_header {
                continue;
            }
        }
        if fields.len() != width {
            let open = fields.iter().any(|f| f.contains('\n'));
            return Err(file_error(
                path,
                lineno,
                format!(
                    "has {} fields where the first row has {width} (fields separated by {})",
                    fields.len(),
                    sep.name()
                ),
                Some(if open {
                    "a quoted field runs over several lines here: is a quote left open?"
                } else {
                    "every row needs the same number of columns; quote a field that holds the separator"
                }),
            ));
        }
        let num = |k: usize| -> Result<f64> {
            let f = fields[k].as_str();
            match number(f, sep, dc).ok_or(()) {
                Ok(v) if v.is_finite() && v.abs() <= MAX_ABS_SAMPLE => Ok(v),
                Ok(v) if v.is_finite() => Err(file_error(
                    path,
                    lineno,
                    format!("column {} holds {v:e}, beyond ±{MAX_ABS_SAMPLE:e}", k + 1),
                    Some("such a value overflows every power spectrum; the file is corrupt or in the wrong unit"),
                )),
                _ => Err(file_error(
                    path,
                    lineno,
                    format!("column {} holds `{f}`, not a finite number", k + 1),
                    Some("missing values, NaN and text are not allowed in recordings"),
                )),
            }
        };
        if let Some(ti) = t_idx {
            time.push(num(ti)?);
            time_lines.push(lineno);
        }
        last_line = lineno;
        for (c, &k) in idx.iter().enumerate() {
            cols[c].push(num(k)?);
        }
        rows += 1;
        if rows > spec.max_rows {
            return Err(file_error(
                path,
                lineno,
                format!("has more than {} rows", spec.max_rows),
                Some("split the recording or raise the limit"),
            ));
        }
    }
    if rows < 2 {
        return Err(file_error(
            path,
            last_line,
            if rows == 0 { "the recording is empty".to_string() } else { "the recording has a single row".to_string() },
            Some("a recording needs at least two samples"),
        ));
    }
    if t_idx.is_some() {
        if let Some(k) = (1..time.len()).find(|&k| time[k] <= time[k - 1]) {
            return Err(file_error(
                path,
                time_lines[k],
                format!("time is not increasing at sample {} ({} after {})", k + 1, time[k], time[k - 1]),
                Some("sort the rows by time and remove duplicates"),
            ));
        }
    }
    Ok((t_idx.map(|_| time), cols))
}

/// A CSV recording.
pub(super) fn read_recording(path: &Path, spec: &ReadSpec) -> Result<Raw> {
    Ok(Raw::columns(read_csv(path, spec)?, spec))
}
