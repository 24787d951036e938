//! Measured (or simulated) multichannel recordings (thesis chapter 6): CSV (header or not; comma, semicolon,
//! tab or whitespace separated, found on the first row; RFC 4180 quotes; decimal commas with `;` or tab) and
//! WAV files, read in one streaming pass that keeps only the requested columns; UFF 58 time responses,
//! MATLAB level-5 MAT-files, NI TDMS and Axivity `.cwa` files, with units converted to SI ([`si_factor`]);
//! irregular time stamps resampled onto a uniform grid by linear interpolation (as MATLAB's interp1 in the
//! thesis) where the rate rises and by band-limited interpolation where it falls (no aliasing), with the
//! achieved against the nominal rate reported.

pub mod cwa;
pub mod hammer;
pub mod mat;
pub mod runup;
pub mod simulate;
pub mod tdms;
pub mod uff;

use crate::error::{Diagnostic, Error, Pos, Result};
use std::collections::BTreeMap;
use std::io::BufRead;
use std::path::Path;

/// A loaded recording: uniformly sampled channels.
#[derive(Debug, Clone)]
pub struct Recording {
    /// The spec's id.
    pub id: String,
    /// Sample rate of `channels`, Hz.
    pub sample_rate_hz: f64,
    /// The mean rate of the raw time stamps (before resampling), Hz, when the file had a time column.
    pub achieved_rate_hz: Option<f64>,
    /// Channel names and samples, in spec order.
    pub channels: Vec<(String, Vec<f64>)>,
    /// Operating condition (e.g. carrier_rpm, load_ohm).
    pub condition: BTreeMap<String, f64>,
    /// Where it came from (file name or "simulated").
    pub source: String,
    /// The file read, if any.
    pub file: Option<std::path::PathBuf>,
    /// What the reading noticed (content removed by the anti-aliasing filter of a rate reduction).
    pub warnings: Vec<String>,
    /// A simulated recording's files to write beside the report (`write: true`): (extension, caption,
    /// contents); the report names them `recordings/<id>.<extension>`.
    pub files: Vec<(String, String, Vec<u8>)>,
}

impl Recording {
    /// With `write`, the recording's files for the report: CSV and UFF (named `recordings/<id>.csv`, `.uff`)
    /// (each channel with its UFF DOF and axis, the last of `axes` for the rest).
    pub fn written(mut self, write: bool, dofs: &[(String, i64, i32)], axes: &[(i32, &str, &str)]) -> Recording {
        if !write {
            return self;
        }
        let n = self.channels.first().map_or(0, |c| c.1.len());
        let times: Vec<f64> = (0..n).map(|k| k as f64 / self.sample_rate_hz).collect();
        let names: Vec<String> = self.channels.iter().map(|c| c.0.clone()).collect();
        let cols: Vec<Vec<f64>> = self.channels.iter().map(|c| c.1.clone()).collect();
        let csv = csv_text(&names, &times, &cols);
        let uff =
            uff_text(&names, dofs, axes, &times, &cols, &format!("gearlab {} recording {}", self.source, self.id));
        // The report names the files (`recordings/<id>.<ext>`, through its one rule for names from ids).
        self.files.push((
            "csv".into(),
            format!("The {} recording `{}` as CSV (t in s)", self.source, self.id),
            csv.into_bytes(),
        ));
        self.files.push((
            "uff".into(),
            format!("The {} recording `{}` as UFF 58 time responses, one function per channel", self.source, self.id),
            uff.into_bytes(),
        ));
        self
    }

    /// A channel by name.
    pub fn channel(&self, name: &str) -> Option<&[f64]> {
        self.channels.iter().find(|c| c.0 == name).map(|c| c.1.as_slice())
    }
}

/// A data file's format: stated in the spec (`format:`) or taken from its extension.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Format {
    /// Text columns (any other extension).
    Csv,
    /// RIFF WAVE.
    Wav,
    /// Universal File Format, datasets 58 (`.uff`, `.unv`).
    Uff,
    /// MATLAB MAT-file level 5.
    Mat,
    /// NI TDMS.
    Tdms,
    /// Axivity AX3/AX6.
    Cwa,
}

impl Format {
    /// The format `stated`, else the one `path`'s extension names (CSV for any other).
    pub fn of(path: &Path, stated: Option<Format>) -> Format {
        stated.unwrap_or_else(|| {
            let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
            match ext.as_str() {
                "wav" => Format::Wav,
                "uff" | "unv" => Format::Uff,
                "mat" => Format::Mat,
                "tdms" => Format::Tdms,
                "cwa" => Format::Cwa,
                _ => Format::Csv,
            }
        })
    }

    /// Its name in messages.
    pub fn name(self) -> &'static str {
        match self {
            Format::Csv => "CSV",
            Format::Wav => "WAV",
            Format::Uff => "UFF",
            Format::Mat => "MAT",
            Format::Tdms => "TDMS",
            Format::Cwa => "CWA",
        }
    }
}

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

/// Channels sampled at `times` as UFF 58 time responses (function type 1, real, even abscissa), one per
/// channel named by ID line 1, with each channel's response DOF and ordinate axis (`units` as labelled).
pub fn uff_text(
    names: &[String],
    dofs: &[(String, i64, i32)],
    axes: &[(i32, &str, &str)],
    times: &[f64],
    channels: &[Vec<f64>],
    what: &str,
) -> String {
    use uff::{AxisInfo, Function};
    let functions: Vec<Function> = names
        .iter()
        .enumerate()
        .map(|(k, n)| {
            let (data_type, label, units) = axes[k.min(axes.len() - 1)];
            Function {
                id: [n.clone(), what.to_string(), "NONE".into(), "NONE".into(), "NONE".into()],
                function_type: 1,
                response: dofs.get(k).cloned().unwrap_or(("NONE".into(), 0, 0)),
                reference: ("NONE".into(), 0, 0),
                x: times.to_vec(),
                y: channels[k].iter().map(|v| crate::numerics::C64::new(*v, 0.0)).collect(),
                complex: false,
                even: true,
                axes: [
                    AxisInfo { data_type: 17, label: "Time".into(), units: "s".into(), ..Default::default() },
                    AxisInfo {
                        data_type,
                        length_exp: i32::from(data_type != 13 && data_type != 0),
                        force_exp: i32::from(data_type == 13),
                        label: label.into(),
                        units: units.into(),
                        ..Default::default()
                    },
                    AxisInfo::default(),
                    AxisInfo::default(),
                ],
                units: None,
            }
        })
        .collect();
    uff::write(&functions)
}

/// How to read a file.
pub struct ReadSpec<'a> {
    /// The format (default: from the extension).
    pub format: Option<Format>,
    /// Time column (name or 1-based number), or `None` with `sample_rate_hz`.
    pub time_column: Option<&'a str>,
    /// Sample rate for files without a time column.
    pub sample_rate_hz: Option<f64>,
    /// (channel name, column name or 1-based number).
    pub channels: &'a [(String, String)],
    /// Resample to this rate (default: the nominal rate).
    pub resample_hz: Option<f64>,
    /// Largest number of rows accepted.
    pub max_rows: usize,
    /// Largest file accepted, bytes.
    pub max_bytes: u64,
    /// Work budget of the resampling, floating-point operations (checked before it is done).
    pub max_flops: f64,
    /// The CSV dialect where the spec states it (default: found on the first row).
    pub dialect: Dialect,
}

impl ReadSpec<'_> {
    /// The values a reader may hold for the whole file, all channels and variables together: the
    /// recording's memory budget over 8 bytes (`max_rows` is that budget over 16 bytes for each requested
    /// channel and the time column).
    fn max_values(&self) -> usize {
        self.max_rows.saturating_mul(2 * (self.channels.len() + 1))
    }
}

/// A CSV dialect stated in the spec; what is not stated is found on the file's first row.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Dialect {
    /// The separator: `,`, `;`, a tab, or `' '` for runs of spaces and tabs.
    pub delimiter: Option<char>,
    /// Whether numbers have a decimal comma (`1,5`): `Some(true)` always, `Some(false)` never, `None` where
    /// the separator is not `,` and a field reads so.
    pub decimal_comma: Option<bool>,
}

/// The largest magnitude a sample may have: beyond it squares and sums overflow (a PSD of ±1e308 is
/// all zeros or infinite), so such a value is a corrupt file, not a measurement.
pub const MAX_ABS_SAMPLE: f64 = 1e100;
/// The longest line a text data file may have, bytes.
pub const MAX_LINE_BYTES: usize = 1 << 20;
/// The highest sample rate accepted, Hz (instrument DAQs stay far below).
pub const MAX_SAMPLE_RATE_HZ: f64 = 1e7;

/// A data file opened for reading that refuses to yield more than its budget: the size is counted while
/// reading, not taken from the file's metadata (which says 0 for `/proc` files and may change while a file
/// grows), so no file is read past `limits: {file_mib}`.
pub(crate) struct Bounded {
    file: std::fs::File,
    /// Bytes still allowed.
    left: u64,
    /// The budget, for the message.
    max: u64,
}

impl std::io::Read for Bounded {
    fn read(&mut self, buf: &mut [u8]) -> std::io::Result<usize> {
        if buf.is_empty() {
            return Ok(0);
        }
        // One byte more than allowed is asked for, so a file of exactly the budget reads whole.
        let want = (buf.len() as u64).min(self.left.saturating_add(1)) as usize;
        let n = self.file.read(&mut buf[..want])?;
        if n as u64 > self.left {
            return Err(std::io::Error::other(TooLarge(self.max)));
        }
        self.left -= n as u64;
        Ok(n)
    }
}

/// A file read past its budget of this many bytes (the error inside the reader's `io::Error`).
#[derive(Debug)]
pub(crate) struct TooLarge(u64);

impl std::fmt::Display for TooLarge {
    fn fmt(&self, f: &mut std::fmt::Formatter) -> std::fmt::Result {
        let max = self.0;
        let size = if max >= 1 << 20 { format!("{} MiB", max >> 20) } else { format!("{max} bytes") };
        write!(f, "the file is larger than the {size} allowed (counted while reading)")
    }
}

impl std::error::Error for TooLarge {}

/// The located error for an `io::Error` of reading `path`: a [`TooLarge`] says so with the way out.
pub(crate) fn read_error(path: &Path, what: &'static str, e: std::io::Error) -> Error {
    match e.get_ref().and_then(|i| i.downcast_ref::<TooLarge>()) {
        Some(t) => file_error(
            path,
            0,
            t.to_string(),
            Some("split the file, or raise the limit with `limits: {file_mib: N}` in the spec"),
        ),
        None => Error::io(path, what, e),
    }
}

/// Opens a data file that must be a regular file of at most `max_bytes` (checked before it is opened, so a
/// FIFO or a device never blocks and a huge file is refused at once, and counted again while it is read).
pub(crate) fn open_data(path: &Path, max_bytes: u64) -> Result<Bounded> {
    let meta = std::fs::metadata(path).map_err(|e| Error::io(path, "cannot open the data file", e))?;
    if !meta.is_file() {
        return Err(file_error(
            path,
            0,
            "is not a regular file (a folder, FIFO or device)",
            Some("give a CSV or WAV file"),
        ));
    }
    if meta.len() > max_bytes {
        return Err(file_error(
            path,
            0,
            format!("is {} MiB, larger than the {} MiB allowed", meta.len() >> 20, max_bytes >> 20),
            Some("split the file, or raise the limit with `limits: {file_mib: N}` in the spec"),
        ));
    }
    let file = std::fs::File::open(path).map_err(|e| Error::io(path, "cannot open the data file", e))?;
    Ok(Bounded { file, left: max_bytes, max: max_bytes })
}

/// A whole data file of at most `max_bytes` (checked before it is opened: regular files only; and counted
/// while it is read).
pub fn read_data_file(path: &Path, max_bytes: u64, what: &'static str) -> Result<Vec<u8>> {
    use std::io::Read;
    let mut bytes = Vec::new();
    open_data(path, max_bytes)?.read_to_end(&mut bytes).map_err(|e| read_error(path, what, e))?;
    Ok(bytes)
}

pub(crate) fn file_error(path: &Path, line: u64, message: impl Into<String>, hint: Option<&str>) -> Error {
    let line = line.max(1);
    Error::Spec(Box::new(Diagnostic {
        file: path.display().to_string(),
        pos: Pos { line, column: 1 },
        path: String::new(),
        message: message.into(),
        hint: hint.map(str::to_string),
        snippet: None,
    }))
}

/// How the fields of a CSV row are separated: found once, on the first row, and kept for the file.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Sep {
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
fn number(f: &str, sep: Sep, decimal_comma: Option<bool>) -> Option<f64> {
    let f = f.trim();
    let comma =
        || (f.matches(',').count() == 1 && !f.contains('.')).then(|| f.replace(',', ".").parse::<f64>().ok()).flatten();
    match decimal_comma {
        Some(true) => f.parse::<f64>().ok().filter(|_| !f.contains('.')).or_else(comma),
        Some(false) => f.parse::<f64>().ok(),
        None => f.parse::<f64>().ok().or_else(|| if sep != Sep::Char(',') { comma() } else { None }),
    }
}

/// The time stamps (if the file has a time column) and the channel columns, in `ReadSpec::channels` order.
pub type Columns = (Option<Vec<f64>>, Vec<Vec<f64>>);

/// A reader that refuses a line longer than `max` bytes as it streams (so one endless line is refused at the
/// limit, not buffered whole by the CSV parser), and drops a leading UTF-8 byte-order mark (spreadsheet
/// exports), which is not part of the first header.
struct LineLimit<R> {
    inner: R,
    max: usize,
    since_newline: usize,
    line: u64,
    /// The line found too long, if any (the error the parser returns is then this one's).
    too_long: TooLong,
    start: bool,
}

/// Where a [`LineLimit`] records the line it found too long.
type TooLong = std::rc::Rc<std::cell::Cell<Option<u64>>>;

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
fn csv_separator(path: &Path, spec: &ReadSpec) -> Result<Sep> {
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

fn line_too_long(path: &Path, line: u64) -> Error {
    file_error(
        path,
        line,
        format!("the line is longer than {} kiB; this is not a CSV of numbers", MAX_LINE_BYTES >> 10),
        Some("give a CSV of numbers, or a .wav file"),
    )
}

/// Reads a CSV file (RFC 4180 through the `csv` crate: quoted fields may hold the separator, `""` and line
/// breaks): returns (time or None, columns in `spec.channels` order).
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

/// The number of samples of [`resample`] onto `fs` over the span `t0..=t1`, if it is at most `max`.
pub fn resampled_len(t0: f64, t1: f64, fs: f64, max: usize) -> Option<usize> {
    let n = ((t1 - t0) * fs).floor() + 1.0;
    (n.is_finite() && n >= 1.0 && n <= max as f64).then_some(n as usize)
}

/// Linear interpolation of (t, x) onto t0 + k/fs for k = 0.. while ≤ t_end (MATLAB's interp1). The
/// caller bounds the length with [`resampled_len`].
pub fn resample(t: &[f64], x: &[f64], fs: f64) -> Vec<f64> {
    let (t0, t1) = (t[0], t[t.len() - 1]);
    let n = resampled_len(t0, t1, fs, usize::MAX).unwrap_or(0);
    let mut out = Vec::with_capacity(n);
    let mut j = 0;
    for k in 0..n {
        let tk = t0 + k as f64 / fs;
        while j + 2 < t.len() && t[j + 1] < tk {
            j += 1;
        }
        let (ta, tb) = (t[j], t[(j + 1).min(t.len() - 1)]);
        let w = if tb > ta { ((tk - ta) / (tb - ta)).clamp(0.0, 1.0) } else { 0.0 };
        out.push(x[j] + w * (x[(j + 1).min(x.len() - 1)] - x[j]));
    }
    out
}

/// Below this fraction of the raw rate a new rate is reached by band-limited resampling; at or above it,
/// by linear interpolation (what folds then lies within the top 2 % below the new Nyquist frequency). The
/// margin keeps the choice away from the few ppm by which a logger's achieved rate differs from its
/// nominal one, so the same file at 999.997 or 1000.003 Hz, resampled to 1000 Hz, takes the same path.
pub const BAND_LIMIT_BELOW: f64 = 0.98;

/// Whether resampling from `raw_rate` to `fs` takes the band-limited path ([`BAND_LIMIT_BELOW`]).
pub fn band_limited(fs: f64, raw_rate: f64) -> bool {
    fs < BAND_LIMIT_BELOW * raw_rate
}

/// Resamples (t, x) onto t0 + k/fs: linear interpolation where the new rate is at least
/// [`BAND_LIMIT_BELOW`] of the raw one (MATLAB's interp1, as in the thesis); below it, band-limited
/// ([`resample_band_limited`]), since linear interpolation would fold everything above the new Nyquist
/// frequency into the band.
pub fn resample_to(t: &[f64], x: &[f64], fs: f64, raw_rate: f64) -> (Vec<f64>, Option<String>) {
    if band_limited(fs, raw_rate) {
        resample_band_limited_noted(t, x, fs)
    } else {
        (resample(t, x, fs), None)
    }
}

/// Whether time stamps are regular: each within 1e-9 of a step of its place on the grid of their mean rate.
fn regular(t: &[f64]) -> bool {
    let n = t.len();
    if n < 3 {
        return true;
    }
    let step = (t[n - 1] - t[0]) / (n - 1) as f64;
    t.iter().enumerate().all(|(k, v)| (v - (t[0] + k as f64 * step)).abs() <= 1e-9 * step)
}

/// Band-limited resampling of (t, x), time stamps increasing and possibly irregular, onto t0 + k/fs
/// ([`crate::numerics::resample`]): irregular stamps are first reconstructed onto the grid of their mean
/// rate (band-limited least squares; a cubic spline where that does not converge), then a Kaiser-windowed
/// sinc low-pass (passband to 0.4·fs, −100 dB from fs/2) takes them to the new rate. A constant stays exact
/// to the ends, and nothing above the new Nyquist frequency folds into the band by more than −100 dB.
pub fn resample_band_limited(t: &[f64], x: &[f64], fs: f64) -> Vec<f64> {
    resample_band_limited_noted(t, x, fs).0
}

/// [`resample_band_limited`], and the note for irregular stamps the reconstruction could not take
/// (a cubic spline stood in: [`spline_note`]).
fn resample_band_limited_noted(t: &[f64], x: &[f64], fs: f64) -> (Vec<f64>, Option<String>) {
    use crate::numerics::resample as rs;
    let n = t.len();
    if n < 2 {
        return (x.to_vec(), None);
    }
    let rate = (n - 1) as f64 / (t[n - 1] - t[0]);
    let low_pass = rs::LowPass::new(fs);
    if regular(t) {
        return (low_pass.apply(x, rate), None);
    }
    match rs::reconstruct(t, x, rate, rs::RECON_MAX_ITER) {
        Some(u) => (low_pass.apply(&u, rate), None),
        None => (low_pass.apply(&rs::spline_to_grid(t, x, rate), rate), spline_note(t, fs)),
    }
}

/// The work of resampling `channels` channels of `n` samples at `raw_rate` to `fs`, floating-point
/// operations (what the budget is checked against before it is done).
pub fn resampling_flops(n: usize, channels: usize, fs: f64, raw_rate: f64) -> f64 {
    use crate::numerics::resample as rs;
    let per = if band_limited(fs, raw_rate) {
        rs::LowPass::flops(fs, n, raw_rate) + rs::reconstruct_flops(n, rs::RECON_MAX_ITER)
    } else {
        10.0 * (n as f64 + (n as f64 / raw_rate * fs))
    };
    per * channels as f64
}

/// The note for irregular stamps the reconstruction could not take onto a regular grid, so a cubic spline
/// stood in: its bound 5/384·(2π·f·h)⁴ at the top of the band (0.4·fs) for the longest step h.
fn spline_note(t: &[f64], fs: f64) -> Option<String> {
    let h = t.windows(2).map(|w| w[1] - w[0]).fold(0.0, f64::max);
    let top = crate::numerics::resample::PASSBAND * fs;
    let e = crate::numerics::resample::spline_error(top, h);
    Some(format!(
        "the time stamps are too unevenly spread (steps up to {} s) for a band-limited reconstruction; they were interpolated by a cubic spline before the rate was reduced, whose error at the top of the band ({} Hz) may reach {:.3} % of a tone there (less below it, as the fourth power of the frequency), and content far above the band may fold in",
        crate::num::short(h),
        crate::num::short(top),
        100.0 * e.min(1.0)
    ))
}

/// Every dataset 58 (ASCII or binary 58b) of a UFF file of at most `max_bytes` (checked before it is read,
/// as for CSV).
pub fn read_uff(path: &Path, max_bytes: u64) -> Result<Vec<uff::Function>> {
    uff::read_bytes(path, &read_data_file(path, max_bytes, "cannot read the UFF file")?)
}

/// Time stamps, the sample rate where they are even, the channels, and the file's header (dataset 151) in
/// one line.
type UffTime = (Vec<f64>, Option<f64>, Vec<Vec<f64>>, Option<String>);

/// The time-response functions (UFF 58, function type 1) of a UFF file chosen by `spec.channels` (by the
/// function's name, its ID line 1, or its 1-based number among the time responses): their common time
/// stamps, the sample rate when the abscissa is even, and the channels.
fn read_uff_time(path: &Path, spec: &ReadSpec) -> Result<UffTime> {
    let bytes = read_data_file(path, spec.max_bytes, "cannot read the UFF file")?;
    let all = uff::read_bytes(path, &bytes)?;
    let header = uff::header(&bytes).map(|h| h.summary()).filter(|s| !s.is_empty());
    let times: Vec<&uff::Function> = all.iter().filter(|f| f.function_type == 1).collect();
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

/// The time variable (if `spec.time_column` names one) and the channels of a MAT-file: each a variable
/// holding a vector, or `name:k` for column k (1-based) of a matrix.
fn read_mat_columns(path: &Path, spec: &ReadSpec) -> Result<Columns> {
    let vars = mat::read_file(path, spec.max_bytes, spec.max_values())?;
    let numeric: Vec<&mat::Variable> = vars.iter().filter(|v| v.is_numeric()).collect();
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
        let same: Vec<&mat::Variable> = vars.iter().filter(|v| v.name == name).collect();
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

/// The time base and the chosen axes of an Axivity `.cwa` file (`x`, `y`, `z` in m/s², `gx`, `gy`, `gz` in
/// rad/s, or their 1-based numbers).
fn read_cwa_columns(path: &Path, spec: &ReadSpec) -> Result<Columns> {
    let c = cwa::read_file(path, spec.max_bytes, spec.max_rows)?;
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
    Ok((Some(c.time), cols))
}

/// The units [`si_factor`] converts, for hints.
pub const UNITS_READ: &str =
    "units read: g, m/s^2, mm/s^2, m/s, mm/s, in/s, m, mm, um, in, N, kN, lbf, V, mV, Pa, rad/s, deg/s, rpm";

/// The factor that takes a value in `unit` to SI (m, m/s, m/s², N, rad/s, V, Pa, s), for the units
/// instrument files name; `None` for a unit gearlab does not know (refused rather than guessed).
pub fn si_factor(unit: &str) -> Option<f64> {
    let u = unit.trim();
    Some(match u {
        "" | "m/s^2" | "m/s2" | "m/s²" | "m s^-2" | "m/(s^2)" | "m/s/s" => 1.0,
        "g" | "gn" | "g_n" | "g0" => cwa::G,
        "mm/s^2" | "mm/s2" | "mm/s²" => 1e-3,
        "m/s" | "m s^-1" => 1.0,
        "mm/s" => 1e-3,
        "in/s" | "ips" => 0.0254,
        "m" => 1.0,
        "mm" => 1e-3,
        "um" | "µm" | "μm" | "micron" => 1e-6,
        "in" => 0.0254,
        "N" | "newton" => 1.0,
        "kN" => 1e3,
        "lbf" => 4.448_221_615_260_5,
        "V" | "Volts" | "volts" => 1.0,
        "mV" => 1e-3,
        "Pa" => 1.0,
        "rad/s" => 1.0,
        "deg/s" | "°/s" | "dps" => std::f64::consts::PI / 180.0,
        "rpm" | "RPM" | "rev/min" => std::f64::consts::TAU / 60.0,
        "s" => 1.0,
        "ms" => 1e-3,
        _ => return None,
    })
}

/// The sample rate and the chosen channels of a TDMS file: each `group/channel`, a channel name that is
/// unique in the file, or a 1-based number among its numeric channels; timing from `wf_increment` (or the
/// spec's `sample_rate_hz`), values converted to SI from `unit_string`.
fn read_tdms_columns(path: &Path, spec: &ReadSpec) -> Result<(f64, Vec<Vec<f64>>)> {
    let all = tdms::read_file(path, spec.max_bytes, spec.max_rows, spec.max_values())?;
    let numeric: Vec<&tdms::Channel> = all.iter().filter(|c| c.numeric && !c.data.is_empty()).collect();
    let names = || numeric.iter().map(|c| format!("{}/{}", c.group, c.name)).collect::<Vec<_>>().join(", ");
    let mut picked = Vec::new();
    for (name, col) in spec.channels {
        // `group/channel`, or the TDMS object path `/'group'/'channel'` (which names a channel whose group
        // or name holds a `/` apart from another).
        let object = |c: &tdms::Channel| format!("/'{}'/'{}'", c.group.replace('\'', "''"), c.name.replace('\'', "''"));
        let by_object: Vec<&&tdms::Channel> = numeric.iter().filter(|c| object(c) == *col).collect();
        let by_paths: Vec<&&tdms::Channel> =
            numeric.iter().filter(|c| format!("{}/{}", c.group, c.name) == *col).collect();
        if by_object.is_empty() && by_paths.len() > 1 {
            let c: Vec<String> = by_paths.iter().map(|c| format!("\"{}\"", object(c))).collect();
            return Err(ambiguous(
                path,
                &format!("channel `{name}`"),
                col,
                "channels (a `/` inside a group or channel name)",
                &c,
            ));
        }
        let by_path = by_object.first().or(by_paths.first()).copied();
        let by_name: Vec<&&tdms::Channel> = numeric.iter().filter(|c| c.name == *col).collect();
        let c = match (by_path, by_name.len()) {
            (Some(c), _) => *c,
            (None, 1) => *by_name[0],
            (None, 0) => match col.parse::<usize>().ok().filter(|&k| k >= 1 && k <= numeric.len()) {
                Some(k) => numeric[k - 1],
                None => {
                    return Err(file_error(
                        path,
                        0,
                        format!("channel `{name}` asks for `{col}`, which is not a numeric channel of the file"),
                        Some(&format!("its channels: {} (or 1 to {})", names(), numeric.len())),
                    ))
                }
            },
            (None, _) => {
                return Err(file_error(
                    path,
                    0,
                    format!("channel `{name}` asks for `{col}`, a name several groups use"),
                    Some(&format!(
                        "name it with its group: {}",
                        by_name.iter().map(|c| format!("{}/{}", c.group, c.name)).collect::<Vec<_>>().join(", ")
                    )),
                ))
            }
        };
        picked.push(c);
    }
    let first = picked[0];
    for c in &picked[1..] {
        if c.data.len() != first.data.len() {
            return Err(file_error(
                path,
                0,
                format!(
                    "the channels `{}/{}` ({} values) and `{}/{}` ({} values) differ in length",
                    first.group,
                    first.name,
                    first.data.len(),
                    c.group,
                    c.name,
                    c.data.len()
                ),
                Some("channels of one recording are sampled together"),
            ));
        }
    }
    let rate = match spec.sample_rate_hz {
        Some(r) => r,
        None => {
            let inc = |c: &tdms::Channel| c.num("wf_increment").filter(|v| v.is_finite() && *v > 0.0);
            let Some(dt) = inc(first) else {
                return Err(file_error(
                    path,
                    0,
                    format!(
                        "the channel `{}/{}` has no timing (no positive `wf_increment` property)",
                        first.group, first.name
                    ),
                    Some("give `sample_rate_hz` in the spec, or write the channel as a waveform"),
                ));
            };
            if let Some(c) = picked.iter().find(|c| inc(c).is_none_or(|d| (d - dt).abs() > 1e-9 * dt)) {
                return Err(file_error(
                    path,
                    0,
                    format!(
                        "the channels `{}/{}` and `{}/{}` are sampled at different rates",
                        first.group, first.name, c.group, c.name
                    ),
                    None,
                ));
            }
            1.0 / dt
        }
    };
    if !(rate.is_finite() && rate <= MAX_SAMPLE_RATE_HZ) {
        return Err(file_error(
            path,
            0,
            format!("a sample rate of {rate:e} Hz, which no instrument records"),
            Some("`wf_increment` must be in seconds"),
        ));
    }
    let mut cols = Vec::new();
    for c in picked {
        let unit = c.text("unit_string").unwrap_or("");
        let Some(k) = si_factor(unit) else {
            return Err(file_error(
                path,
                0,
                format!("the channel `{}/{}` is in `{unit}`, a unit gearlab does not convert", c.group, c.name),
                Some(UNITS_READ),
            ));
        };
        if let Some(v) = c.data.iter().find(|v| !(v.is_finite() && (**v * k).abs() <= MAX_ABS_SAMPLE)) {
            return Err(file_error(
                path,
                0,
                format!("the channel `{}/{}` holds {v}, not a finite sample", c.group, c.name),
                None,
            ));
        }
        cols.push(c.data.iter().map(|v| v * k).collect());
    }
    Ok((rate, cols))
}

/// Every channel resampled ([`resample_to`]); a rate reduction that removes more than 1 % of a channel's
/// power (content above the new Nyquist frequency, which linear interpolation would have folded into the
/// band) is noted.
fn resample_all(
    t: &[f64],
    cols: &[Vec<f64>],
    fs: f64,
    raw_rate: f64,
    names: &[String],
    notes: &mut Vec<String>,
) -> Vec<Vec<f64>> {
    let power = |x: &[f64]| x.iter().map(|v| v * v).sum::<f64>() / x.len().max(1) as f64;
    cols.iter()
        .zip(names)
        .map(|(c, name)| {
            let (y, note) = resample_to(t, c, fs, raw_rate);
            if let Some(note) = note.filter(|n| !notes.contains(n)) {
                notes.push(note);
            }
            if band_limited(fs, raw_rate) {
                let (p0, p1) = (power(c), power(&y));
                if p0 > 0.0 && p1 < 0.99 * p0 {
                    notes.push(format!(
                        "channel `{name}`: {:.1} % of its power lies above {} Hz, the Nyquist frequency of the new rate {} Hz, and is removed by the anti-aliasing filter (not folded into the band)",
                        100.0 * (1.0 - p1 / p0),
                        crate::num::short(fs / 2.0),
                        crate::num::short(fs)
                    ));
                }
            }
            y
        })
        .collect()
}

/// The error for a channel asked for by a name that several of the file's channels have: a lookup never
/// takes the first of them silently; `candidates` are the ways to name each one apart.
fn ambiguous(path: &Path, what: &str, col: &str, kind: &str, candidates: &[String]) -> Error {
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
fn check_samples(path: &Path, names: &[String], cols: &[Vec<f64>]) -> Result<()> {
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
fn check_rate(path: &Path, rate: f64, what: &str, hint: &str) -> Result<()> {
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
fn check_stamps(path: &Path, t: &[f64], hint: &str) -> Result<()> {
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

/// How a file's samples are timed: a rate (and whether, once resampled, it is reported as the achieved
/// one), or time stamps (with the hint for an absurd mean rate, where the reader has not checked it).
enum Timing {
    Rate(f64, bool),
    Stamps(Vec<f64>, Option<&'static str>),
}

/// Loads a recording file into uniformly sampled channels.
pub fn load(id: &str, path: &Path, spec: &ReadSpec, condition: BTreeMap<String, f64>) -> Result<Recording> {
    let format = Format::of(path, spec.format);
    let mut notes = Vec::new();
    let names: Vec<String> = spec.channels.iter().map(|c| c.0.clone()).collect();
    // The resampled length is bounded before anything is allocated for it.
    // ... and its work, within the spec's work budget, before it is done.
    let bounded = |t0: f64, t1: f64, n: usize, fs: f64, raw: f64| -> Result<()> {
        let what = "resampling";
        let flops = resampling_flops(n, spec.channels.len(), fs, raw);
        if flops > spec.max_flops {
            return Err(file_error(
                path,
                0,
                format!(
                    "{what} {} channels of {n} samples from {} Hz to {} Hz needs about {} floating-point operations, over the work budget of {}",
                    spec.channels.len(),
                    crate::num::short(raw),
                    crate::num::short(fs),
                    crate::num::short(flops),
                    crate::num::short(spec.max_flops)
                ),
                Some("reduce the rate in a tool of your acquisition system first, or raise the budget with `limits: {work_gflop: N}`"),
            ));
        }
        match resampled_len(t0, t1, fs, spec.max_rows) {
            Some(_) => Ok(()),
            None => Err(file_error(
                path,
                0,
                format!(
                    "{what}: {} s at {fs} Hz would be {:.3e} samples; at most {} are allowed",
                    t1 - t0,
                    ((t1 - t0) * fs).floor() + 1.0,
                    spec.max_rows
                ),
                Some("choose a lower `resample_hz`, or check the time stamps"),
            )),
        }
    };
    let mut provenance = None;
    let (timing, cols) = match format {
        Format::Uff => {
            let (t, even_rate, cols, header) = read_uff_time(path, spec)?;
            provenance = header;
            (even_rate.map_or(Timing::Stamps(t, None), |fs| Timing::Rate(fs, true)), cols)
        }
        Format::Wav | Format::Tdms => {
            let (fs, cols) = if format == Format::Wav { read_wav(path, spec)? } else { read_tdms_columns(path, spec)? };
            if cols[0].len() < 2 {
                return Err(file_error(path, 0, "a recording needs at least two samples", None));
            }
            (Timing::Rate(fs, true), cols)
        }
        Format::Mat | Format::Cwa | Format::Csv => {
            let (time, cols) = match format {
                Format::Mat => read_mat_columns(path, spec)?,
                Format::Cwa => read_cwa_columns(path, spec)?,
                _ => read_csv(path, spec)?,
            };
            let timing = match time {
                Some(t) => Timing::Stamps(t, Some("the time column must be in seconds; check `time_column`")),
                None => Timing::Rate(spec.sample_rate_hz.unwrap_or(1.0), false),
            };
            (timing, cols)
        }
    };
    // Whatever the reader, the samples and the time base are checked alike, and blamed on the file.
    check_samples(path, &names, &cols)?;
    match &timing {
        Timing::Rate(fs, _) => check_rate(
            path,
            *fs,
            "the file's header and the spec",
            "check the file's sample interval (seconds) or `sample_rate_hz`",
        )?,
        Timing::Stamps(t, hint) => check_stamps(path, t, hint.unwrap_or("the time axis must be in seconds"))?,
    }
    // Onto the uniform grid of the recording's rate, the resampled length bounded before anything is
    // allocated for it.
    let (fs, achieved, cols) = match timing {
        Timing::Rate(fs, report) => match spec.resample_hz {
            Some(r) if (r - fs).abs() > 1e-9 * fs => {
                bounded(0.0, (cols[0].len() - 1) as f64 / fs, cols[0].len(), r, fs)?;
                let t: Vec<f64> = (0..cols[0].len()).map(|k| k as f64 / fs).collect();
                (r, report.then_some(fs), resample_all(&t, &cols, r, fs, &names, &mut notes))
            }
            _ => (fs, None, cols),
        },
        Timing::Stamps(t, _) => {
            let (t0, t1) = (t[0], t[t.len() - 1]);
            let achieved = (t.len() - 1) as f64 / (t1 - t0);
            let fs = spec.resample_hz.unwrap_or(achieved);
            bounded(t0, t1, t.len(), fs, achieved)?;
            (fs, Some(achieved), resample_all(&t, &cols, fs, achieved, &names, &mut notes))
        }
    };
    Ok(Recording {
        id: id.to_string(),
        sample_rate_hz: fs,
        achieved_rate_hz: achieved,
        channels: names.into_iter().zip(cols).collect(),
        condition,
        source: {
            let name = path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
            match provenance {
                Some(p) => format!("{name}: {p}"),
                None => name,
            }
        },
        file: Some(path.to_path_buf()),
        warnings: notes,
        files: Vec::new(),
    })
}
