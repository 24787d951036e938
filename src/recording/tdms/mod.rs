//! NI TDMS files (LabVIEW, DAQmx loggers), read as NI's "TDMS File Format Internal Structure" describes
//! them: segments of a 28-byte lead-in (`TDSm`, table-of-contents flags, version, next-segment and raw-data
//! offsets), metadata (objects by path `/'group'/'channel'`, each with a raw-data index — new, "same as
//! before" or none — and properties) and raw data in chunks, channel after channel or interleaved, either
//! byte order. The object list carries over from segment to segment unless a segment starts a new one, as
//! appended files do. Numeric channels (integer and floating types) are read into `f64`; a channel's
//! `wf_increment` and `wf_start_offset` give its timing and `unit_string` its unit. DAQmx raw data (scaled
//! by the driver's own tables) is refused with a located error.

mod daqmx;
use crate::error::Result;
use crate::recording::ambiguous;
use crate::recording::file_error;
use crate::recording::si_factor;
use crate::recording::ReadSpec;
use crate::recording::MAX_ABS_SAMPLE;
use crate::recording::MAX_SAMPLE_RATE_HZ;
use crate::recording::UNITS_READ;
use std::collections::HashMap;
use std::path::Path;

/// Puts `entry` into the object list: in its place where its path is there, else at the end.
fn set(list: &mut Vec<(String, u32, u64)>, at: &mut HashMap<String, usize>, entry: (String, u32, u64)) {
    match at.get(&entry.0) {
        Some(&k) => list[k] = entry,
        None => {
            at.insert(entry.0.clone(), list.len());
            list.push(entry);
        }
    }
}

/// A property value.
#[derive(Debug, Clone, PartialEq)]
pub enum Prop {
    /// Any numeric type.
    Num(f64),
    /// A string.
    Text(String),
    /// A boolean.
    Bool(bool),
    /// A time stamp: seconds since 1904-01-01 UTC and 2⁻⁶⁴ fractions.
    Time(i64, u64),
}

/// One channel.
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// Its group.
    pub group: String,
    /// Its name.
    pub name: String,
    /// Its values (numeric channels).
    pub data: Vec<f64>,
    /// Whether its data type is numeric (else `data` is empty).
    pub numeric: bool,
    /// Its properties, last value of each.
    pub props: Vec<(String, Prop)>,
    /// Why its values are not read, where they are not (an NI scale gearlab does not apply).
    pub unread: Option<String>,
}

impl Channel {
    /// A numeric property.
    pub fn num(&self, name: &str) -> Option<f64> {
        self.props.iter().rev().find(|p| p.0 == name).and_then(|p| if let Prop::Num(v) = p.1 { Some(v) } else { None })
    }

    /// A text property.
    pub fn text(&self, name: &str) -> Option<&str> {
        self.props.iter().rev().find(|p| p.0 == name).and_then(|p| {
            if let Prop::Text(v) = &p.1 {
                Some(v.as_str())
            } else {
                None
            }
        })
    }
}

const TOC_META: u32 = 1 << 1;
const TOC_NEW_LIST: u32 = 1 << 2;
const TOC_RAW: u32 = 1 << 3;
const TOC_INTERLEAVED: u32 = 1 << 5;
const TOC_BIG_ENDIAN: u32 = 1 << 6;

/// A data type's name, as NI's documentation calls it.
pub fn type_name(t: u32) -> &'static str {
    match t {
        1 => "int8",
        2 => "int16",
        3 => "int32",
        4 => "int64",
        5 => "uint8",
        6 => "uint16",
        7 => "uint32",
        8 => "uint64",
        9 => "single",
        10 => "double",
        0x19 => "single with unit",
        0x1A => "double with unit",
        0x20 => "string",
        0x21 => "boolean",
        0x44 => "timestamp",
        _ => "unknown-type",
    }
}

/// Size in bytes of a fixed-size data type, and whether it is numeric.
fn type_size(t: u32) -> Option<(usize, bool)> {
    Some(match t {
        1 | 5 => (1, true),
        2 | 6 => (2, true),
        3 | 7 | 9 => (4, true),
        4 | 8 | 10 => (8, true),
        0x21 => (1, false),
        0x44 => (16, false),
        0x08000c => (8, false),
        0x10000d => (16, false),
        _ => return None,
    })
}

/// A cursor over a file's bytes in its byte order.
pub(super) struct Cur<'a> {
    pub(super) b: &'a [u8],
    pub(super) at: usize,
    pub(super) big: bool,
}

impl Cur<'_> {
    pub(super) fn take(&mut self, n: usize) -> Option<&[u8]> {
        let s = self.b.get(self.at..self.at.checked_add(n)?)?;
        self.at += n;
        Some(s)
    }
    pub(super) fn u32(&mut self) -> Option<u32> {
        let s: [u8; 4] = self.take(4)?.try_into().ok()?;
        Some(if self.big { u32::from_be_bytes(s) } else { u32::from_le_bytes(s) })
    }
    pub(super) fn u64(&mut self) -> Option<u64> {
        let s: [u8; 8] = self.take(8)?.try_into().ok()?;
        Some(if self.big { u64::from_be_bytes(s) } else { u64::from_le_bytes(s) })
    }
    fn string(&mut self) -> Option<String> {
        let n = self.u32()? as usize;
        Some(String::from_utf8_lossy(self.take(n)?).to_string())
    }
    /// One value of a numeric type.
    pub(super) fn number(&mut self, t: u32) -> Option<f64> {
        let kind = stored(t)?;
        let big = self.big;
        Some(crate::recording::numbers::value(kind, self.take(kind.size())?, big))
    }
}

/// How a numeric data type is stored.
fn stored(t: u32) -> Option<crate::recording::numbers::Stored> {
    use crate::recording::numbers::Stored;
    Some(match t {
        1..=4 => Stored::Int { size: 1 << (t - 1), signed: true },
        5..=8 => Stored::Int { size: 1 << (t - 5), signed: false },
        9 => Stored::Float { size: 4 },
        10 => Stored::Float { size: 8 },
        _ => return None,
    })
}

/// A channel's path `/'group'/'channel'` split into its parts (`''` is a quote).
fn parts(path: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut cur = String::new();
    let mut quoted = false;
    let mut chars = path.chars().peekable();
    while let Some(c) = chars.next() {
        match c {
            '\'' if quoted && chars.peek() == Some(&'\'') => {
                cur.push('\'');
                chars.next();
            }
            '\'' => {
                if quoted {
                    out.push(std::mem::take(&mut cur));
                }
                quoted = !quoted;
            }
            c if quoted => cur.push(c),
            _ => {}
        }
    }
    out
}

/// Every channel of a TDMS file's bytes (numeric channels with at most `max` values each).
pub fn read(path: &Path, b: &[u8], max: usize) -> Result<Vec<Channel>> {
    read_within(path, b, max, max.saturating_mul(64))
}

/// [`read`] with at most `total` values in all channels together (the memory budget).
#[allow(clippy::too_many_lines)] // 158 lines: to be split (issue #34, item 7)
pub fn read_within(path: &Path, b: &[u8], max: usize, total: usize) -> Result<Vec<Channel>> {
    let bad = |at: usize, m: String| {
        super::file_error(
            path,
            0,
            format!("{m} (segment at byte {at})"),
            Some("a .tdms file as LabVIEW or nptdms writes it"),
        )
    };
    if !b.starts_with(b"TDSm") {
        return Err(super::file_error(path, 0, "is not a TDMS file (no `TDSm` segment at its start)", None));
    }
    let mut meta = Meta::default();
    // Values read in all channels together, against `total`.
    let mut held = 0usize;
    // DAQmx objects' scalers' values by channel (scaled at the end).
    let mut daq_values: HashMap<usize, daqmx::ScalerValues> = HashMap::new();
    let mut at = 0usize;
    while at < b.len() {
        let lead = b
            .get(at..at + 28)
            .ok_or_else(|| bad(at, "the file ends inside a segment's lead-in: it is truncated".into()))?;
        if &lead[0..4] != b"TDSm" {
            return Err(bad(at, "a segment does not start with `TDSm`".into()));
        }
        let (toc, big, next, raw_off) = lead_in(lead);
        let start = at + 28;
        // An unfinished last segment (next offset all ones) runs to the end of the file.
        let end = if next == u64::MAX { b.len() } else { start.saturating_add(next as usize) };
        let raw_at = usize::try_from(raw_off).ok().and_then(|o| start.checked_add(o));
        if end > b.len() || raw_off > next && next != u64::MAX || raw_at.is_none_or(|r| r > end) {
            return Err(bad(
                at,
                format!("a segment announces {next} bytes but {} follow: the file is truncated", b.len() - start),
            ));
        }
        if toc & TOC_NEW_LIST != 0 {
            meta.list.clear();
            meta.list_at.clear();
        }
        if toc & TOC_META != 0 {
            read_meta(&mut Cur { b: &b[..end], at: start, big }, &mut meta, &|m| bad(at, m))?;
        }
        let Meta { channels, channel_at, list, daq_index, .. } = &mut meta;
        if toc & TOC_RAW != 0 && list.iter().any(|l| l.1 == DAQMX_RAW) {
            let raw_at = raw_at.unwrap_or(end);
            daqmx_segment(list, daq_index, channel_at, (&b[raw_at..end], big), (&mut held, total), &mut daq_values)
                .map_err(|m| bad(at, m))?;
        } else if toc & TOC_RAW != 0 && !list.is_empty() {
            let raw_at = raw_at.unwrap_or(end);
            let mut r = Cur { b: &b[..end], at: raw_at, big };
            let mut chunk = 0usize;
            for (p, t, n) in list.iter() {
                let (size, _) = type_size(*t)
                    .ok_or_else(|| bad(at, format!("`{p}` has data type 0x{t:x}, which is not numeric")))?;
                chunk = chunk.saturating_add(size.saturating_mul(usize::try_from(*n).unwrap_or(usize::MAX)));
            }
            let bytes = end - raw_at;
            let chunks = bytes.checked_div(chunk).unwrap_or(0);
            // Every value read is a byte of the file or more, so the values are bounded by the file; the
            // budget of all channels together is checked before they are read.
            let values = chunks.saturating_mul(list.iter().map(|l| l.2 as usize).fold(0, usize::saturating_add));
            if held.saturating_add(values) > total {
                return Err(bad(
                    at,
                    format!("the segment holds {values} values, past the memory budget of {total} for the file"),
                ));
            }
            held += values;
            let index: Vec<Option<usize>> = list.iter().map(|l| channel_at.get(&l.0).copied()).collect();
            for _ in 0..chunks {
                if toc & TOC_INTERLEAVED != 0 {
                    let rows = list.first().map_or(0, |l| l.2);
                    for _ in 0..rows {
                        for ((p, t, _), k) in list.iter().zip(&index) {
                            push(channels, *k, p, *t, &mut r, max).map_err(|m| bad(at, m))?;
                        }
                    }
                } else {
                    for ((p, t, n), k) in list.iter().zip(&index) {
                        let n = usize::try_from(*n).unwrap_or(usize::MAX);
                        push_run(channels, *k, p, *t, &mut r, n, max).map_err(|m| bad(at, m))?;
                    }
                }
            }
        }
        if next == u64::MAX {
            break;
        }
        at = end;
    }
    // NI scaling (DAQmx scalers, and any channel stored unscaled with its scales).
    let mut channels = meta.channels;
    for (k, (_, c)) in channels.iter_mut().enumerate() {
        let scalers = daq_values.remove(&k).unwrap_or_default();
        match daqmx::scaled(&c.props, &c.data, &scalers) {
            Ok(Some(v)) => c.data = v,
            Ok(None) => {}
            Err(why) => {
                c.data.clear();
                c.unread = Some(why);
            }
        }
    }
    Ok(channels.into_iter().map(|c| c.1).collect())
}

/// A segment's lead-in (28 bytes): its table-of-contents flags, byte order, next-segment and raw-data
/// offsets.
fn lead_in(lead: &[u8]) -> (u32, bool, u64, u64) {
    let toc = u32::from_le_bytes([lead[4], lead[5], lead[6], lead[7]]);
    let big = toc & TOC_BIG_ENDIAN != 0;
    let mut c = Cur { b: lead, at: 12, big };
    (toc, big, c.u64().unwrap_or(0), c.u64().unwrap_or(0))
}

/// One channel of a file as its metadata describes it, without its values: the channel (no data), its
/// data type and how many values it holds in all.
pub struct ChannelInfo {
    /// The channel, its properties (its `data` empty).
    pub channel: Channel,
    /// Its data type code (0x20 string, 0xFFFFFFFF DAQmx raw, else numeric).
    pub data_type: u32,
    /// Its values in all segments.
    pub values: u64,
}

/// The channels of a TDMS file from its segments' lead-ins and metadata alone, reading no raw data (each
/// segment's raw data is skipped by its offsets and counted from the object list): what `gearlab inspect`
/// shows, in time and memory bounded by the metadata, whatever the file's size. A segment's metadata of
/// more than `max_meta` bytes is refused.
pub fn inspect_file(path: &Path, max_meta: u64) -> Result<Vec<ChannelInfo>> {
    use std::io::{Read, Seek, SeekFrom};
    let fail = |e: std::io::Error| super::read_error(path, "cannot read the TDMS file", e);
    let mut f = std::fs::File::open(path).map_err(fail)?;
    let size = f.metadata().map_err(fail)?.len();
    let bad = |at: u64, m: String| {
        super::file_error(
            path,
            0,
            format!("{m} (segment at byte {at})"),
            Some("a .tdms file as LabVIEW or nptdms writes it"),
        )
    };
    let mut meta = Meta::default();
    let mut counts: HashMap<String, u64> = HashMap::new();
    let mut at = 0u64;
    while at < size {
        let mut lead = [0u8; 28];
        f.seek(SeekFrom::Start(at)).map_err(fail)?;
        f.read_exact(&mut lead)
            .map_err(|_| bad(at, "the file ends inside a segment's lead-in: it is truncated".into()))?;
        if &lead[0..4] != b"TDSm" {
            return Err(if at == 0 {
                super::file_error(path, 0, "is not a TDMS file (no `TDSm` segment at its start)", None)
            } else {
                bad(at, "a segment does not start with `TDSm`".into())
            });
        }
        let (toc, big, next, raw_off) = lead_in(&lead);
        let start = at + 28;
        let end = if next == u64::MAX { size } else { start.saturating_add(next) };
        if end > size || raw_off > end - start {
            return Err(bad(
                at,
                format!("a segment announces {next} bytes but {} follow: the file is truncated", size - start),
            ));
        }
        if toc & TOC_NEW_LIST != 0 {
            meta.list.clear();
            meta.list_at.clear();
        }
        if toc & TOC_META != 0 {
            if raw_off > max_meta {
                return Err(bad(at, format!("the segment's metadata is {raw_off} bytes, past the {max_meta} read")));
            }
            let mut b = vec![0u8; raw_off as usize];
            f.read_exact(&mut b).map_err(fail)?;
            read_meta(&mut Cur { b: &b, at: 0, big }, &mut meta, &|m| bad(at, m))?;
        }
        if toc & TOC_RAW != 0 && !meta.list.is_empty() {
            let bytes = (end - start - raw_off) as usize;
            let chunk = if meta.list.iter().any(|l| l.1 == DAQMX_RAW) {
                let ixs: Vec<&daqmx::Index> = meta.list.iter().filter_map(|l| meta.daq_index.get(&l.0)).collect();
                daqmx::chunk_bytes(&ixs).unwrap_or(0)
            } else {
                meta.list
                    .iter()
                    .map(|(_, t, n)| type_size(*t).map_or(0, |s| s.0).saturating_mul(*n as usize))
                    .fold(0, usize::saturating_add)
            };
            let chunks = bytes.checked_div(chunk).unwrap_or(0) as u64;
            for (p, _, n) in &meta.list {
                *counts.entry(p.clone()).or_default() += chunks.saturating_mul(*n);
            }
        }
        if next == u64::MAX {
            break;
        }
        at = end;
    }
    let types: HashMap<String, u32> = meta.known.iter().map(|(p, (t, _))| (p.clone(), *t)).collect();
    Ok(meta
        .channels
        .into_iter()
        .map(|(p, channel)| ChannelInfo {
            data_type: types.get(&p).copied().unwrap_or(0xFFFF_FFFF),
            values: counts.get(&p).copied().unwrap_or(0),
            channel,
        })
        .collect())
}

/// What a file's metadata has told so far: the channels by path, the active object list of (path, data
/// type, values per chunk) with each path's position, the last raw-data index of each object (for "same as
/// before") and the DAQmx objects' indexes.
#[derive(Default)]
struct Meta {
    channels: Vec<(String, Channel)>,
    channel_at: HashMap<String, usize>,
    list: Vec<(String, u32, u64)>,
    list_at: HashMap<String, usize>,
    known: HashMap<String, (u32, u64)>,
    daq_index: HashMap<String, daqmx::Index>,
}

/// One segment's metadata (the cursor at its start): objects, raw-data indexes and properties into `meta`.
fn read_meta(m: &mut Cur, meta: &mut Meta, bad: &dyn Fn(String) -> crate::error::Error) -> Result<()> {
    let Meta { channels, channel_at, list, list_at, known, daq_index } = meta;
    let short = || bad("the metadata ends early: the file is truncated or corrupt".into());
    let n = m.u32().ok_or_else(&short)?;
    for _ in 0..n {
        let p = m.string().ok_or_else(&short)?;
        let idx = m.u32().ok_or_else(&short)?;
        match idx {
            0xFFFF_FFFF => {}
            0 => {
                // Same index as before: the object (re)joins the list with it.
                let Some(&(t, count)) = known.get(&p) else {
                    return Err(bad(format!("`{p}` reuses a raw-data index it never had")));
                };
                set(list, list_at, (p.clone(), t, count));
            }
            daqmx::FORMAT_CHANGING | daqmx::DIGITAL_LINE => {
                let ix = daqmx::index(m, idx).map_err(bad)?;
                set(list, list_at, (p.clone(), DAQMX_RAW, ix.count));
                known.insert(p.clone(), (DAQMX_RAW, ix.count));
                daq_index.insert(p.clone(), ix);
            }
            _ => {
                let t = m.u32().ok_or_else(&short)?;
                let _dim = m.u32().ok_or_else(&short)?;
                let count = m.u64().ok_or_else(&short)?;
                if t == 0x20 {
                    let _total = m.u64().ok_or_else(&short)?;
                }
                set(list, list_at, (p.clone(), t, count));
                known.insert(p.clone(), (t, count));
            }
        }
        let np = m.u32().ok_or_else(&short)?;
        let mut props = Vec::new();
        for _ in 0..np {
            let name = m.string().ok_or_else(&short)?;
            let t = m.u32().ok_or_else(&short)?;
            let v = match t {
                0x20 => Prop::Text(m.string().ok_or_else(&short)?),
                0x21 => Prop::Bool(m.take(1).ok_or_else(&short)?[0] != 0),
                0x44 => {
                    let frac = m.u64().ok_or_else(&short)?;
                    let secs = m.u64().ok_or_else(&short)? as i64;
                    Prop::Time(secs, frac)
                }
                _ => Prop::Num(
                    m.number(t)
                        .ok_or_else(|| bad(format!("property `{name}` of `{p}` has the unknown type 0x{t:x}")))?,
                ),
            };
            props.push((name, v));
        }
        let pp = parts(&p);
        if pp.len() == 2 {
            match channel_at.get(&p) {
                Some(&k) => channels[k].1.props.extend(props),
                None => {
                    channel_at.insert(p.clone(), channels.len());
                    channels.push((
                        p.clone(),
                        Channel {
                            group: pp[0].clone(),
                            name: pp[1].clone(),
                            data: Vec::new(),
                            numeric: true,
                            props,
                            unread: None,
                        },
                    ))
                }
            }
        }
    }
    Ok(())
}

/// The data type code that marks a DAQmx object in the list.
const DAQMX_RAW: u32 = 0xFFFF_FFFF;

/// One segment's raw data of DAQmx objects: every chunk's scaler values appended to their channels'
/// (`out`, by channel position), the values counted against the file's budget (`held` of `total`).
fn daqmx_segment(
    list: &[(String, u32, u64)],
    index: &HashMap<String, daqmx::Index>,
    channel_at: &HashMap<String, usize>,
    (raw, big): (&[u8], bool),
    (held, total): (&mut usize, usize),
    out: &mut HashMap<usize, daqmx::ScalerValues>,
) -> std::result::Result<(), String> {
    let ixs: Vec<&daqmx::Index> = list
        .iter()
        .map(|l| index.get(&l.0).ok_or_else(|| format!("`{}` mixes DAQmx and other raw data in one segment", l.0)))
        .collect::<std::result::Result<_, _>>()?;
    let chunk = daqmx::chunk_bytes(&ixs).ok_or("DAQmx objects of one segment disagree on their raw buffers")?;
    let chunks = raw.len().checked_div(chunk).unwrap_or(0);
    let per: usize = ixs.iter().map(|ix| ix.count as usize).fold(0, usize::saturating_add);
    let values = chunks.saturating_mul(per);
    if held.saturating_add(values) > total {
        return Err(format!("the segment holds {values} values, past the memory budget of {total} for the file"));
    }
    *held += values;
    for c in 0..chunks {
        let data = daqmx::read_chunk(&ixs, &raw[c * chunk..(c + 1) * chunk], big).ok_or("a DAQmx chunk is short")?;
        for ((p, _, _), scalers) in list.iter().zip(data) {
            let k = *channel_at.get(p).ok_or_else(|| format!("raw data for `{p}`, which is no channel"))?;
            let slot = out.entry(k).or_default();
            for (id, v) in scalers {
                match slot.iter_mut().find(|s| s.0 == id) {
                    Some(s) => s.1.extend(v),
                    None => slot.push((id, v)),
                }
            }
        }
    }
    Ok(())
}

/// Appends one value to a channel (a non-numeric type marks the channel and skips the value).
fn push(
    channels: &mut [(String, Channel)],
    k: Option<usize>,
    p: &str,
    t: u32,
    r: &mut Cur,
    max: usize,
) -> std::result::Result<(), String> {
    let Some(ch) = k.and_then(|k| channels.get_mut(k)) else {
        return Err(format!("raw data for `{p}`, which is no channel"));
    };
    let (size, numeric) = type_size(t).ok_or_else(|| format!("`{p}` has data type 0x{t:x}"))?;
    if !numeric {
        ch.1.numeric = false;
        r.take(size).ok_or("the raw data ends early")?;
        return Ok(());
    }
    let v = r.number(t).ok_or("the raw data ends early: the file is truncated")?;
    if ch.1.data.len() >= max {
        return Err(format!("`{p}` holds more than {max} values"));
    }
    ch.1.data.push(v);
    Ok(())
}

/// Appends a run of `n` successive values to a channel (non-interleaved raw data), decoded together: as
/// [`push`] value by value, with the channel's bound checked once for the run.
fn push_run(
    channels: &mut [(String, Channel)],
    k: Option<usize>,
    p: &str,
    t: u32,
    r: &mut Cur,
    n: usize,
    max: usize,
) -> std::result::Result<(), String> {
    let Some(ch) = k.and_then(|k| channels.get_mut(k)) else {
        return Err(format!("raw data for `{p}`, which is no channel"));
    };
    let (size, numeric) = type_size(t).ok_or_else(|| format!("`{p}` has data type 0x{t:x}"))?;
    let big = r.big;
    if !numeric {
        ch.1.numeric = false;
        size.checked_mul(n).and_then(|b| r.take(b)).ok_or("the raw data ends early")?;
        return Ok(());
    }
    if ch.1.data.len().saturating_add(n) > max {
        return Err(format!("`{p}` holds more than {max} values"));
    }
    let kind = stored(t).ok_or_else(|| format!("`{p}` has data type 0x{t:x}"))?;
    let bytes = size.checked_mul(n).and_then(|b| r.take(b)).ok_or("the raw data ends early: the file is truncated")?;
    ch.1.data.reserve(n);
    match (kind, big) {
        // The common case, little-endian doubles, without the general decoder's byte shuffling.
        (crate::recording::numbers::Stored::Float { size: 8 }, false) => {
            ch.1.data.extend(bytes.chunks_exact(8).map(|c| <[u8; 8]>::try_from(c).map_or(0.0, f64::from_le_bytes)));
        }
        _ => ch.1.data.extend(bytes.chunks_exact(size).map(|c| crate::recording::numbers::value(kind, c, big))),
    }
    Ok(())
}

/// Reads a TDMS file of at most `max_bytes` (checked before it is read).
pub fn read_file(path: &Path, max_bytes: u64, max: usize, total: usize) -> Result<Vec<Channel>> {
    let bytes = super::read_data_file(path, max_bytes, "cannot read the TDMS file")?;
    read_within(path, &bytes, max, total)
}

/// The sample rate and the chosen channels of a TDMS file: each `group/channel`, a channel name that is
/// unique in the file, or a 1-based number among its numeric channels; timing from `wf_increment` (or the
/// spec's `sample_rate_hz`), values converted to SI from `unit_string`.
#[allow(clippy::too_many_lines)] // 126 lines: to be split (issue #34, item 7)
pub(super) fn read_tdms_columns(path: &Path, spec: &ReadSpec) -> Result<(f64, Vec<Vec<f64>>)> {
    let all = read_file(path, spec.max_bytes, spec.max_rows, spec.max_values())?;
    let numeric: Vec<&Channel> = all.iter().filter(|c| c.numeric && !c.data.is_empty()).collect();
    let names = || numeric.iter().map(|c| format!("{}/{}", c.group, c.name)).collect::<Vec<_>>().join(", ");
    let mut picked = Vec::new();
    for (name, col) in spec.channels {
        // `group/channel`, or the TDMS object path `/'group'/'channel'` (which names a channel whose group
        // or name holds a `/` apart from another).
        let object = |c: &Channel| format!("/'{}'/'{}'", c.group.replace('\'', "''"), c.name.replace('\'', "''"));
        let by_object: Vec<&&Channel> = numeric.iter().filter(|c| object(c) == *col).collect();
        let by_paths: Vec<&&Channel> = numeric.iter().filter(|c| format!("{}/{}", c.group, c.name) == *col).collect();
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
        let by_name: Vec<&&Channel> = numeric.iter().filter(|c| c.name == *col).collect();
        let c = match (by_path, by_name.len()) {
            (Some(c), _) => *c,
            (None, 1) => *by_name[0],
            (None, 0)
                if all
                    .iter()
                    .any(|c| c.unread.is_some() && (c.name == *col || format!("{}/{}", c.group, c.name) == *col)) =>
            {
                let c = all
                    .iter()
                    .find(|c| c.unread.is_some() && (c.name == *col || format!("{}/{}", c.group, c.name) == *col));
                return Err(file_error(
                    path,
                    0,
                    format!(
                        "channel `{name}` asks for `{col}`, whose values are stored unscaled with {}",
                        c.and_then(|c| c.unread.as_deref()).unwrap_or("")
                    ),
                    Some("let DAQmx or LabVIEW store the channel scaled, or export it scaled (CSV)"),
                ));
            }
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
            let inc = |c: &Channel| c.num("wf_increment").filter(|v| v.is_finite() && *v > 0.0);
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

/// A TDMS recording.
pub(super) fn read_recording(path: &Path, spec: &ReadSpec) -> Result<super::Raw> {
    super::Raw::sampled(path, read_tdms_columns(path, spec)?)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_split_into_group_and_channel() {
        assert_eq!(parts("/'Group'/'Ch 1'"), vec!["Group", "Ch 1"]);
        assert_eq!(parts("/'it''s'/'a/b'"), vec!["it's", "a/b"]);
        assert_eq!(parts("/"), Vec::<String>::new());
    }

    #[test]
    fn a_file_that_is_not_tdms_is_refused() {
        let e = read(Path::new("x.tdms"), b"hello world, this is not a TDMS file at all", 10).unwrap_err().to_string();
        assert!(e.contains("not a TDMS file"), "{e}");
    }
}
