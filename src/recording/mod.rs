//! Measured (or simulated) multichannel recordings (thesis chapter 6): CSV (header or not; comma, semicolon,
//! tab or whitespace separated, found on the first row; RFC 4180 quotes; decimal commas with `;` or tab) and
//! WAV files, read in one streaming pass that keeps only the requested columns; UFF 58 time responses,
//! MATLAB level-5 MAT-files, NI TDMS and Axivity `.cwa` files, with units converted to SI ([`si_factor`]);
//! irregular time stamps resampled onto a uniform grid by linear interpolation (as MATLAB's interp1 in the
//! thesis) where the rate rises and by band-limited interpolation where it falls (no aliasing), with the
//! achieved against the nominal rate reported.

mod checks;
pub mod contents;
mod csv;
pub mod cwa;
mod grid;
pub mod inspect;
pub mod mat;
pub mod mat_out;
mod numbers;
pub mod tdms;
pub mod uff;
pub mod units;
mod wav;

use checks::{ambiguous, check_rate, check_samples, check_stamps};
pub use checks::{MAX_STEP_RATIO, MIN_SAMPLE_RATE_HZ};
pub use csv::{csv_text, read_csv};
use grid::resample_all;
pub use grid::{
    band_limited, resample, resample_band_limited, resample_to, resampled_len, resampling_flops, BAND_LIMIT_BELOW,
};
pub use wav::{read_wav, read_wav_file, WavFormat};

use crate::error::{Diagnostic, Error, Pos, Result};
use std::collections::BTreeMap;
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

/// The formats, one line each: the variant (as written in specs, lowercase), its name in messages, the
/// file extensions that select it, its reader (in the format's own file) and what it is. A new format is
/// its file and one line here.
macro_rules! formats {
    ($($variant:ident $name:literal [$($ext:literal),*] $read:path, $doc:literal;)*) => {
        /// A data file's format: stated in the spec (`format:`) or taken from its extension.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Deserialize, schemars::JsonSchema)]
        #[serde(rename_all = "lowercase")]
        pub enum Format {
            $(#[doc = $doc] $variant,)*
        }

        impl Format {
            /// The format `stated`, else the one `path`'s extension names (CSV for any other).
            pub fn of(path: &Path, stated: Option<Format>) -> Format {
                stated.unwrap_or_else(|| {
                    let ext = path.extension().map(|e| e.to_string_lossy().to_ascii_lowercase()).unwrap_or_default();
                    match ext.as_str() {
                        $($($ext)|* => Format::$variant,)*
                        _ => Format::Csv,
                    }
                })
            }

            /// Its name in messages.
            pub fn name(self) -> &'static str {
                match self {
                    $(Format::$variant => $name,)*
                }
            }

            /// Reads a recording of this format: its channels and how they are timed.
            fn read(self, path: &Path, spec: &ReadSpec) -> Result<Raw> {
                match self {
                    $(Format::$variant => $read(path, spec),)*
                }
            }
        }
    };
}

formats! {
    Csv "CSV" ["csv"] csv::read_recording, "Text columns (any other extension).";
    Wav "WAV" ["wav"] wav::read_recording, "RIFF WAVE.";
    Uff "UFF" ["uff", "unv"] uff::read_recording, "Universal File Format, datasets 58 (`.uff`, `.unv`).";
    Mat "MAT" ["mat"] mat::read_recording, "MATLAB MAT-file level 5, or v7.3 (HDF5).";
    Tdms "TDMS" ["tdms"] tdms::read_recording, "NI TDMS.";
    Cwa "CWA" ["cwa"] cwa::read_recording, "Axivity AX3/AX6.";
}

/// What a format's reader gives: the requested channels in SI units, how they are timed, and where they
/// came from (a file header's words, where it has them).
pub(super) struct Raw {
    timing: Timing,
    cols: Vec<Vec<f64>>,
    provenance: Option<String>,
    /// What the reader noticed that the report should say (a data chunk cut short).
    warnings: Vec<String>,
}

impl Raw {
    /// Columns with a time column (s) or none (the spec's `sample_rate_hz`): CSV, MAT, CWA.
    fn columns((time, cols): Columns, spec: &ReadSpec) -> Raw {
        let timing = match time {
            Some(t) => Timing::Stamps(t, Some("the time column must be in seconds; check `time_column`")),
            None => Timing::Rate(spec.sample_rate_hz.unwrap_or(1.0), false),
        };
        Raw { timing, cols, provenance: None, warnings: Vec::new() }
    }

    /// Channels at the file's rate (WAV, TDMS): at least two samples.
    fn sampled(path: &Path, (fs, cols): (f64, Vec<Vec<f64>>)) -> Result<Raw> {
        if cols[0].len() < 2 {
            return Err(file_error(path, 0, "a recording needs at least two samples", None));
        }
        Ok(Raw { timing: Timing::Rate(fs, true), cols, provenance: None, warnings: Vec::new() })
    }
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
                verbatim: None,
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

/// The time stamps (if the file has a time column) and the channel columns, in `ReadSpec::channels` order.
pub type Columns = (Option<Vec<f64>>, Vec<Vec<f64>>);

/// Every dataset 58 (ASCII or binary 58b) of a UFF file of at most `max_bytes` (checked before it is read,
/// as for CSV).
pub fn read_uff(path: &Path, max_bytes: u64) -> Result<Vec<uff::Function>> {
    uff::read_bytes(path, &read_data_file(path, max_bytes, "cannot read the UFF file")?)
}

/// The units [`si_factor`] converts, for hints (the whole table: [`units::UNITS`], and README).
pub const UNITS_READ: &str = "units read: m, mm, µm, in, mil, s, ms, g, mg, m/s^2, ips, N, kN, lbf, kgf, Pa, kPa, bar, psi, V, mV, rad, deg, rev, rpm, dps, and their products, quotients and powers (`m/s^2/N`, `(1/N)*(m/s²)`, `g/lbf`, `m s^-2`, `mm/s2`)";

/// The factor that takes a value in `unit` to SI (m, m/s, m/s², N, rad/s, V, Pa, s, and their
/// compounds), for the units instrument files name ([`units::parse`]); `None` for a unit gearlab does not
/// know (refused rather than guessed).
pub fn si_factor(unit: &str) -> Option<f64> {
    units::parse(unit).map(|u| u.factor)
}

/// How a file's samples are timed: a rate (and whether, once resampled, it is reported as the achieved
/// one), or time stamps (with the hint for an absurd mean rate, where the reader has not checked it).
pub(super) enum Timing {
    Rate(f64, bool),
    Stamps(Vec<f64>, Option<&'static str>),
}

/// Resampling `n` samples over `t0..=t1` from `raw` Hz to `fs` Hz: its length bounded before anything is
/// allocated for it, and its work within the spec's work budget before it is done.
fn check_resampling(path: &Path, spec: &ReadSpec, (t0, t1): (f64, f64), n: usize, fs: f64, raw: f64) -> Result<()> {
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
}

/// Loads a recording file into uniformly sampled channels.
pub fn load(id: &str, path: &Path, spec: &ReadSpec, condition: BTreeMap<String, f64>) -> Result<Recording> {
    let format = Format::of(path, spec.format);
    let mut notes = Vec::new();
    let names: Vec<String> = spec.channels.iter().map(|c| c.0.clone()).collect();
    let bounded = |t0: f64, t1: f64, n: usize, fs: f64, raw: f64| check_resampling(path, spec, (t0, t1), n, fs, raw);
    let Raw { timing, cols, provenance, warnings } = format.read(path, spec)?;
    notes.extend(warnings);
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
