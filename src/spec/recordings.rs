//! The `recordings:` section: measured files or simulated signals, validated and loaded once.

use super::{Source, S};
use crate::error::{Error, Result};
use crate::input::{resolve, Ordered};
use crate::recording::simulate::{self, Source as Sig};
use crate::recording::{self, ReadSpec, Recording};
use serde::de::{self, Visitor};
use serde::{Deserialize, Deserializer};
use std::collections::BTreeMap;
use std::fmt;

/// A column reference: a header name or a 1-based column number.
#[derive(Debug, Clone, PartialEq)]
pub struct Column(pub String);

impl schemars::JsonSchema for Column {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Column".into()
    }
    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({"description": "A column name or a 1-based column number", "type": ["string", "integer"]})
    }
}

impl<'de> Deserialize<'de> for Column {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = Column;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a column name or a 1-based column number")
            }
            fn visit_str<E: de::Error>(self, v: &str) -> Result<Column, E> {
                Ok(Column(v.to_string()))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<Column, E> {
                Ok(Column(v.to_string()))
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<Column, E> {
                Ok(Column(v.to_string()))
            }
        }
        d.deserialize_any(V)
    }
}

/// Source kinds of `simulate`.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum SourceKind {
    /// A sinusoid, optionally amplitude-modulated.
    Sine,
    /// Noise in a narrow band.
    Narrowband,
    /// Broadband white noise.
    Noise,
}

/// `delimiter:` of a CSV recording.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, schemars::JsonSchema)]
pub enum Delimiter {
    /// `,`
    #[serde(rename = ",")]
    Comma,
    /// `;`
    #[serde(rename = ";")]
    Semicolon,
    /// A tab.
    #[serde(rename = "tab")]
    Tab,
    /// Runs of spaces or tabs.
    #[serde(rename = "space")]
    Space,
}

/// `decimal:` of a CSV recording.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, schemars::JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Decimal {
    /// `1.5`
    Point,
    /// `1,5`
    Comma,
}

/// `am: {frequency_hz, depth}`.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct AmSpec {
    /// Modulation frequency, Hz.
    pub frequency_hz: f64,
    /// Depth (0…1).
    pub depth: f64,
}

/// One simulated source.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SourceSpec {
    /// Name (for the report).
    pub name: String,
    /// Kind.
    pub kind: S<SourceKind>,
    /// Sine frequency, Hz.
    #[serde(default)]
    pub frequency_hz: Option<f64>,
    /// Amplitude (sine) or RMS (noise).
    pub amplitude: S<f64>,
    /// Sine phase, degrees.
    #[serde(default)]
    pub phase_deg: Option<f64>,
    /// Amplitude modulation of a sine.
    #[serde(default)]
    pub am: Option<AmSpec>,
    /// Narrow-band centre, Hz.
    #[serde(default)]
    pub centre_hz: Option<f64>,
    /// Narrow-band bandwidth, Hz.
    #[serde(default)]
    pub bandwidth_hz: Option<f64>,
}

/// `simulate:` a recording from sources and a mixing matrix.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SimulateSpec {
    /// Sample rate, Hz.
    pub sample_rate_hz: S<f64>,
    /// Duration, s.
    pub duration_s: S<f64>,
    /// Seed (default 1).
    #[serde(default)]
    pub seed: Option<u64>,
    /// The sources.
    pub sources: Vec<SourceSpec>,
    /// Channel name → one weight per source.
    pub mixing: S<Ordered<Vec<f64>>>,
}

/// One recording.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RecordingSpec {
    /// Its id.
    pub id: S<String>,
    /// A CSV, WAV or UFF (`.uff`/`.unv`, datasets 58 of time responses) file, relative to the spec's folder.
    #[serde(default)]
    pub file: Option<S<String>>,
    /// Or simulated signals.
    #[serde(default)]
    pub simulate: Option<SimulateSpec>,
    /// Time column (name or number); or give `sample_rate_hz`.
    #[serde(default)]
    pub time_column: Option<S<Column>>,
    /// Sample rate of a file without time column, Hz.
    #[serde(default)]
    pub sample_rate_hz: Option<S<f64>>,
    /// Channel name → column (name or number).
    #[serde(default)]
    pub channels: Option<S<Ordered<Column>>>,
    /// Resample to this rate, Hz.
    #[serde(default)]
    pub resample_hz: Option<S<f64>>,
    /// Operating condition: numbers such as carrier_rpm, load_ohm.
    #[serde(default)]
    pub condition: Option<BTreeMap<String, f64>>,
    /// Allow a relative path that leaves the spec's folder (`..`).
    #[serde(default)]
    pub allow_outside_spec_folder: Option<bool>,
    /// A CSV's field separator (default: found on its first row: `;`, else a tab, else `,`, else spaces).
    #[serde(default)]
    pub delimiter: Option<S<Delimiter>>,
    /// A CSV's decimal mark (default: a point, and a comma where the separator is not `,` and a field
    /// reads so).
    #[serde(default)]
    pub decimal: Option<S<Decimal>>,
}

/// The largest number of samples per channel accepted (about 100 MB of CSV per channel).
pub const MAX_SAMPLES: usize = 20_000_000;

/// The most samples per channel the memory budget allows for `channels` channels (raw and resampled, and
/// a time column), at most [`MAX_SAMPLES`].
fn max_samples(limits: &super::budget::Limits, channels: usize) -> usize {
    let per_sample = 8.0 * 2.0 * (channels as f64 + 1.0);
    ((limits.memory_bytes / per_sample) as usize).min(MAX_SAMPLES)
}

fn positive(src: &Source, v: &S<f64>, path: &str, what: &str) -> Result<f64> {
    if v.value.is_finite() && v.value > 0.0 {
        Ok(v.value)
    } else {
        Err(src.error(v, path, format!("must be a positive {what}, got {}", v.value), None))
    }
}

/// A sample rate: positive and at most [`recording::MAX_SAMPLE_RATE_HZ`].
fn rate(src: &Source, v: &S<f64>, path: &str) -> Result<f64> {
    let fs = positive(src, v, path, "sample rate in Hz")?;
    if fs > recording::MAX_SAMPLE_RATE_HZ {
        return Err(src.error(
            v,
            path,
            format!(
                "{fs} Hz is beyond the {:e} Hz that any vibration instrument records",
                recording::MAX_SAMPLE_RATE_HZ
            ),
            Some("sample rates are in Hz, e.g. 1600".into()),
        ));
    }
    Ok(fs)
}

impl RecordingSpec {
    /// Validates and loads (or simulates) the recording.
    pub fn load(&self, src: &Source, at: &str, limits: &super::budget::Limits) -> Result<Recording> {
        let condition = self.condition.clone().unwrap_or_default();
        if let Some((k, v)) = condition.iter().find(|(_, v)| !v.is_finite()) {
            return Err(src.error(
                &self.id,
                format!("{at}.condition.{k}"),
                format!("must be a finite number, got {v}"),
                None,
            ));
        }
        match (&self.file, &self.simulate) {
            (Some(f), None) => {
                let path = resolve(src, f, &format!("{at}.file"), self.allow_outside_spec_folder.unwrap_or(false))?;
                let Some(ch) = &self.channels else {
                    return Err(src.error(
                        f,
                        format!("{at}.channels"),
                        "name the channels to read",
                        Some(
                            "e.g. `channels: {carrier_radial: ax, carrier_tangential: ay}` (column names or numbers)"
                                .into(),
                        ),
                    ));
                };
                if ch.value.0.is_empty() {
                    return Err(src.error(ch, format!("{at}.channels"), "needs at least one channel", None));
                }
                let is_wav = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("wav"));
                // A UFF file's time responses carry their own time axis.
                let is_uff =
                    path.extension().is_some_and(|e| e.eq_ignore_ascii_case("uff") || e.eq_ignore_ascii_case("unv"));
                if !is_wav && !is_uff && self.time_column.is_none() && self.sample_rate_hz.is_none() {
                    return Err(src.error(
                        f,
                        format!("{at}.time_column"),
                        "give `time_column` or `sample_rate_hz`",
                        None,
                    ));
                }
                let fs =
                    self.sample_rate_hz.as_ref().map(|s| rate(src, s, &format!("{at}.sample_rate_hz"))).transpose()?;
                let rs = self.resample_hz.as_ref().map(|s| rate(src, s, &format!("{at}.resample_hz"))).transpose()?;
                let chans: Vec<(String, String)> = ch.value.0.iter().map(|(n, c)| (n.clone(), c.0.clone())).collect();
                let tc = self.time_column.as_ref().map(|t| t.value.0.clone());
                let delimiter = self.delimiter.as_ref().map(|d| match d.value {
                    Delimiter::Comma => ',',
                    Delimiter::Semicolon => ';',
                    Delimiter::Tab => '\t',
                    Delimiter::Space => ' ',
                });
                let decimal_comma = self.decimal.as_ref().map(|d| d.value == Decimal::Comma);
                if let Some(d) = self.delimiter.as_ref().filter(|_| is_wav) {
                    return Err(src.error(
                        d,
                        format!("{at}.delimiter"),
                        "applies to CSV files, not to a .wav file",
                        None,
                    ));
                }
                if let (Some(d), Some(true)) = (&self.decimal, decimal_comma) {
                    if delimiter == Some(',') {
                        return Err(src.error(
                            d,
                            format!("{at}.decimal"),
                            "a decimal comma needs a separator other than `,`",
                            Some("give `delimiter: \";\"` (the usual partner of decimal commas) or `tab`".into()),
                        ));
                    }
                }
                let spec = ReadSpec {
                    dialect: recording::Dialect { delimiter, decimal_comma },
                    time_column: tc.as_deref(),
                    sample_rate_hz: fs,
                    channels: &chans,
                    resample_hz: rs,
                    max_rows: max_samples(limits, chans.len()),
                    max_bytes: limits.file_bytes,
                };
                recording::load(&self.id.value, &path, &spec, condition).map_err(|e| match e {
                    Error::Spec(mut d) if d.path.is_empty() => {
                        d.path = format!("{at}.file");
                        Error::Spec(d)
                    }
                    other => other,
                })
            }
            (None, Some(sim)) => {
                let fs = rate(src, &sim.sample_rate_hz, &format!("{at}.simulate.sample_rate_hz"))?;
                let dur = positive(src, &sim.duration_s, &format!("{at}.simulate.duration_s"), "duration in s")?;
                let nf = (fs * dur).round();
                let max = max_samples(limits, sim.mixing.value.0.len() + sim.sources.len());
                if !(nf >= 2.0 && nf <= max as f64) {
                    return Err(src.error(
                        &sim.duration_s,
                        format!("{at}.simulate.duration_s"),
                        format!("{nf:.0} samples; allowed 2 to {max}"),
                        None,
                    ));
                }
                let n = nf as usize;
                let mut list = Vec::new();
                for (k, s) in sim.sources.iter().enumerate() {
                    let p = format!("{at}.simulate.sources[{k}]");
                    let amp = s.amplitude.value;
                    if !(amp.is_finite() && amp >= 0.0) {
                        return Err(src.error(
                            &s.amplitude,
                            format!("{p}.amplitude"),
                            "must be a non-negative number",
                            None,
                        ));
                    }
                    let need = |v: Option<f64>, name: &str| -> Result<f64> {
                        match v {
                            Some(x) if x.is_finite() && x > 0.0 && x < fs / 2.0 => Ok(x),
                            Some(x) => Err(src.error(
                                &s.kind,
                                format!("{p}.{name}"),
                                format!("must be between 0 and the Nyquist frequency {} Hz, got {x}", fs / 2.0),
                                None,
                            )),
                            None => Err(src.error(
                                &s.kind,
                                format!("{p}.{name}"),
                                format!("a {:?} source needs `{name}`", s.kind.value).to_lowercase(),
                                None,
                            )),
                        }
                    };
                    let finite = |v: Option<f64>, name: &str| -> Result<()> {
                        match v {
                            Some(x) if !x.is_finite() => Err(src.error(
                                &s.kind,
                                format!("{p}.{name}"),
                                format!("must be a finite number, got {x}"),
                                None,
                            )),
                            _ => Ok(()),
                        }
                    };
                    finite(s.phase_deg, "phase_deg")?;
                    if let Some(am) = &s.am {
                        finite(Some(am.frequency_hz), "am.frequency_hz")?;
                        if !(am.frequency_hz >= 0.0 && am.frequency_hz < fs / 2.0) {
                            return Err(src.error(
                                &s.kind,
                                format!("{p}.am.frequency_hz"),
                                format!(
                                    "must be between 0 and the Nyquist frequency {} Hz, got {}",
                                    fs / 2.0,
                                    am.frequency_hz
                                ),
                                None,
                            ));
                        }
                        if !(am.depth.is_finite() && (0.0..=1.0).contains(&am.depth)) {
                            return Err(src.error(
                                &s.kind,
                                format!("{p}.am.depth"),
                                format!("must be a modulation depth from 0 to 1, got {}", am.depth),
                                None,
                            ));
                        }
                    }
                    list.push(match s.kind.value {
                        SourceKind::Sine => Sig::Sine {
                            frequency_hz: need(s.frequency_hz, "frequency_hz")?,
                            amplitude: amp,
                            phase_rad: s.phase_deg.unwrap_or(0.0).to_radians(),
                            am: s.am.as_ref().map(|a| (a.frequency_hz, a.depth)),
                        },
                        SourceKind::Narrowband => Sig::NarrowBand {
                            centre_hz: need(s.centre_hz, "centre_hz")?,
                            bandwidth_hz: need(s.bandwidth_hz, "bandwidth_hz")?,
                            amplitude: amp,
                        },
                        SourceKind::Noise => Sig::Noise { amplitude: amp },
                    });
                }
                if list.is_empty() {
                    return Err(src.error(
                        &sim.sample_rate_hz,
                        format!("{at}.simulate.sources"),
                        "needs at least one source",
                        None,
                    ));
                }
                for (name, row) in &sim.mixing.value.0 {
                    if row.len() != list.len() || row.iter().any(|w| !w.is_finite()) {
                        return Err(src.error(
                            &sim.mixing,
                            format!("{at}.simulate.mixing.{name}"),
                            format!("needs {} finite weights, one per source", list.len()),
                            None,
                        ));
                    }
                }
                if sim.mixing.value.0.is_empty() {
                    return Err(src.error(
                        &sim.mixing,
                        format!("{at}.simulate.mixing"),
                        "needs at least one channel",
                        None,
                    ));
                }
                let s = simulate::sources(&list, fs, n, sim.seed.unwrap_or(1));
                let rows: Vec<Vec<f64>> = sim.mixing.value.0.iter().map(|r| r.1.clone()).collect();
                let ch = simulate::mix(&s, &rows);
                Ok(Recording {
                    id: self.id.value.clone(),
                    sample_rate_hz: fs,
                    achieved_rate_hz: None,
                    channels: sim.mixing.value.0.iter().map(|r| r.0.clone()).zip(ch).collect(),
                    condition,
                    source: "simulated".into(),
                    file: None,
                })
            }
            (Some(f), Some(_)) => {
                Err(src.error(f, format!("{at}.file"), "give either `file` or `simulate`, not both", None))
            }
            (None, None) => Err(src.error(&self.id, at, "needs `file` or `simulate`", None)),
        }
    }
}
