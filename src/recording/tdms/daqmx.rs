//! TDMS files that NI-DAQmx logs (`DAQmxConfigureLogging`, LabVIEW's "TDMS logging"): raw ADC codes with
//! the scaling that turns them into volts or engineering units, as npTDMS reads them (`nptdms/daqmx.py`,
//! `nptdms/scaling.py`), and the NI scaling properties of any TDMS channel stored unscaled.
//!
//! A DAQmx object's raw-data index is the header 0x1269 (format-changing scaler) or 0x126A (digital line
//! scaler), then the data type (0xFFFFFFFF: DAQmx raw), the dimension (1), the values per chunk (u64), the
//! scalers (each: data type, raw buffer index, byte offset in the buffer's row — a bit offset for a digital
//! line —, sample format bitmap, scale id; 20 bytes, or 17 with a one-byte bitmap for a digital line) and
//! the widths of the raw buffers (bytes per row). A segment's raw data is, per chunk, each buffer in turn:
//! its rows of `width` bytes, every scaler reading its type at its offset in each row.
//!
//! Scaling (channel properties, unless `NI_Scaling_Status` is `scaled`): `NI_Number_Of_Scales` scales
//! `NI_Scale[k]_…`, each taking the output of scale `Input_Source` (0xFFFFFFFF: the raw data); a scale
//! without a `Scale_Type` is the DAQmx scaler of id k; `Linear` is slope · x + intercept, `Polynomial` is
//! Σ cᵢ xⁱ. The last scale's output is the channel's value. Other scale types (thermocouple, RTD, strain,
//! thermistor, table) are refused by name.

use super::{Cur, Prop};
use crate::recording::numbers::{value, Stored};

/// The 16-bit magic of a DAQmx raw-data index.
pub(super) const FORMAT_CHANGING: u32 = 0x1269;
/// The digital-line scaler's.
pub(super) const DIGITAL_LINE: u32 = 0x126A;
const RAW_SOURCE: f64 = 4_294_967_295.0;

/// A channel's DAQmx scaler values: (scale id, values).
pub(super) type ScalerValues = Vec<(u32, Vec<f64>)>;

/// One scaler: where its values lie in the raw buffers.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Scaler {
    ty: u32,
    buffer: usize,
    /// Byte offset in the row (for a digital line, the bit offset).
    offset: usize,
    digital: bool,
    id: u32,
}

/// A DAQmx object's raw-data index.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Index {
    /// Values per chunk.
    pub(super) count: u64,
    scalers: Vec<Scaler>,
    widths: Vec<usize>,
}

/// How a DAQmx scaler's data type is stored (0 u8, 1 i8, 2 u16, 3 i16, 4 u32, 5 i32, 6 u64, 7 i64, 8 f32,
/// 9 f64, as npTDMS's `DAQMX_TYPES`).
fn stored(t: u32) -> Option<Stored> {
    Some(match t {
        0..=7 => Stored::Int { size: 1 << (t / 2), signed: t % 2 == 1 },
        8 => Stored::Float { size: 4 },
        9 => Stored::Float { size: 8 },
        _ => return None,
    })
}

fn type_size(t: u32) -> Option<usize> {
    stored(t).map(Stored::size)
}

/// The raw-data index after its header `kind` ([`FORMAT_CHANGING`] or [`DIGITAL_LINE`]).
pub(super) fn index(m: &mut Cur, kind: u32) -> Result<Index, String> {
    let short = || "the DAQmx raw-data index ends early: the file is truncated or corrupt".to_string();
    let _data_type = m.u32().ok_or_else(short)?;
    let dim = m.u32().ok_or_else(short)?;
    if dim != 1 {
        return Err(format!("a DAQmx raw-data index has dimension {dim} (1 is read)"));
    }
    let count = m.u64().ok_or_else(short)?;
    let n = m.u32().ok_or_else(short)? as usize;
    if n > 4096 {
        return Err(format!("a DAQmx raw-data index announces {n} scalers"));
    }
    let mut scalers = Vec::with_capacity(n);
    for _ in 0..n {
        let ty = m.u32().ok_or_else(short)?;
        let buffer = m.u32().ok_or_else(short)? as usize;
        let offset = m.u32().ok_or_else(short)? as usize;
        let digital = kind == DIGITAL_LINE;
        if digital {
            m.take(1).ok_or_else(short)?;
        } else {
            m.u32().ok_or_else(short)?;
        }
        let id = m.u32().ok_or_else(short)?;
        if type_size(ty).is_none() {
            return Err(format!("a DAQmx scaler has the data type {ty}, which gearlab does not read"));
        }
        scalers.push(Scaler { ty, buffer, offset, digital, id });
    }
    let nw = m.u32().ok_or_else(short)? as usize;
    if nw > 4096 {
        return Err(format!("a DAQmx raw-data index announces {nw} raw buffers"));
    }
    let widths = (0..nw).map(|_| m.u32().map(|w| w as usize)).collect::<Option<Vec<_>>>().ok_or_else(short)?;
    for s in &scalers {
        let w = *widths.get(s.buffer).ok_or("a DAQmx scaler names a raw buffer the index does not have")?;
        let end = if s.digital { s.offset / 8 } else { s.offset } + type_size(s.ty).unwrap_or(8);
        if end > w {
            return Err(format!("a DAQmx scaler reads bytes {}..{end} of a {w}-byte row", end - 1));
        }
    }
    Ok(Index { count, scalers, widths })
}

/// The bytes of one chunk of a segment whose objects are `list`: each raw buffer holds as many rows as
/// the most values any object takes from it.
pub(super) fn chunk_bytes(list: &[&Index]) -> Option<usize> {
    let rows = buffer_rows(list)?;
    rows.iter().try_fold(0usize, |s, (n, w)| s.checked_add(n.checked_mul(*w)?))
}

fn buffer_rows(list: &[&Index]) -> Option<Vec<(usize, usize)>> {
    let first = list.first()?;
    let mut rows: Vec<(usize, usize)> = first.widths.iter().map(|w| (0, *w)).collect();
    for ix in list {
        if ix.widths != first.widths {
            return None;
        }
        for s in &ix.scalers {
            let r = rows.get_mut(s.buffer)?;
            r.0 = r.0.max(usize::try_from(ix.count).ok()?);
        }
    }
    Some(rows)
}

/// One chunk's scaler values of every object of `list`, from `raw` (the chunk's bytes, in the file's byte
/// order `big`): for each object, (scale id, values).
pub(super) fn read_chunk(list: &[&Index], raw: &[u8], big: bool) -> Option<Vec<ScalerValues>> {
    let rows = buffer_rows(list)?;
    let mut starts = Vec::with_capacity(rows.len());
    let mut at = 0usize;
    for (n, w) in &rows {
        starts.push(at);
        at = at.checked_add(n.checked_mul(*w)?)?;
    }
    (at <= raw.len()).then_some(())?;
    let out = list
        .iter()
        .map(|ix| {
            ix.scalers
                .iter()
                .map(|s| {
                    let (n, w) = rows[s.buffer];
                    let byte = if s.digital { s.offset / 8 } else { s.offset };
                    let size = type_size(s.ty).unwrap_or(8);
                    let values = (0..n.min(ix.count as usize))
                        .map(|r| {
                            let at = starts[s.buffer] + r * w + byte;
                            let v = stored(s.ty).map_or(0.0, |k| value(k, &raw[at..at + size], big));
                            if s.digital {
                                ((v as u64 >> (s.offset % 8)) & 1) as f64
                            } else {
                                v
                            }
                        })
                        .collect();
                    (s.id, values)
                })
                .collect()
        })
        .collect();
    Some(out)
}

/// The channel's values after its NI scaling: `raw` (its stored values), `scalers` (DAQmx scaler values
/// by scale id). `Ok(None)`: no scaling (or the data were stored scaled). `Err` names a scale gearlab does
/// not apply.
pub(super) fn scaled(
    props: &[(String, Prop)],
    raw: &[f64],
    scalers: &[(u32, Vec<f64>)],
) -> Result<Option<Vec<f64>>, String> {
    let prop = |name: &str| props.iter().rev().find(|p| p.0 == name).map(|p| &p.1);
    let num = |name: &str| match prop(name) {
        Some(Prop::Num(v)) => Some(*v),
        _ => None,
    };
    let text = |name: &str| match prop(name) {
        Some(Prop::Text(t)) => Some(t.as_str()),
        _ => None,
    };
    if text("NI_Scaling_Status") == Some("scaled") {
        return Ok(None);
    }
    let n = match num("NI_Number_Of_Scales") {
        Some(n) => n as usize,
        None => props
            .iter()
            .filter_map(|p| p.0.strip_prefix("NI_Scale[")?.split_once("]_Scale_Type")?.0.parse::<usize>().ok())
            .max()
            .map_or(0, |k| k + 1),
    };
    if n == 0 {
        return Ok(None);
    }
    if n > 64 {
        return Err(format!("{n} NI scales"));
    }
    fn eval(
        k: usize,
        depth: usize,
        raw: &[f64],
        scalers: &[(u32, Vec<f64>)],
        num: &dyn Fn(&str) -> Option<f64>,
        text: &dyn Fn(&str) -> Option<String>,
    ) -> Result<Vec<f64>, String> {
        if depth > 64 {
            return Err("NI scales whose inputs form a loop".into());
        }
        let input = |kind: &str| -> Result<Vec<f64>, String> {
            let src = num(&format!("NI_Scale[{k}]_{kind}_Input_Source")).unwrap_or(RAW_SOURCE);
            if src == RAW_SOURCE || src < 0.0 {
                if raw.is_empty() {
                    return Err("an NI scale reads the raw data of a DAQmx channel, which has only scalers".into());
                }
                return Ok(raw.to_vec());
            }
            eval(src as usize, depth + 1, raw, scalers, num, text)
        };
        match text(&format!("NI_Scale[{k}]_Scale_Type")).as_deref() {
            None => scalers
                .iter()
                .find(|s| s.0 as usize == k)
                .map(|s| s.1.clone())
                .ok_or_else(|| format!("NI scale {k} has no type and no DAQmx scaler of its id")),
            Some("Linear") => {
                let slope = num(&format!("NI_Scale[{k}]_Linear_Slope")).unwrap_or(1.0);
                let b = num(&format!("NI_Scale[{k}]_Linear_Y_Intercept")).unwrap_or(0.0);
                Ok(input("Linear")?.iter().map(|x| slope * x + b).collect())
            }
            Some("Polynomial") => {
                let m = num(&format!("NI_Scale[{k}]_Polynomial_Coefficients_Size")).unwrap_or(0.0) as usize;
                let c: Vec<f64> = (0..m.min(64))
                    .map(|i| num(&format!("NI_Scale[{k}]_Polynomial_Coefficients[{i}]")).unwrap_or(0.0))
                    .collect();
                Ok(input("Polynomial")?.iter().map(|x| c.iter().rev().fold(0.0, |s, ci| s * x + ci)).collect())
            }
            Some("AdvancedAPI") => input("AdvancedAPI"),
            Some(other) => Err(format!(
                "an NI scale of type `{other}` (gearlab applies Linear and Polynomial scales and DAQmx scalers)"
            )),
        }
    }
    let text_owned = |name: &str| text(name).map(str::to_string);
    eval(n - 1, 0, raw, scalers, &num, &text_owned).map(Some)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scales_chain_through_their_input_sources() {
        let p = |k: &str, v: Prop| (k.to_string(), v);
        let props = vec![
            p("NI_Number_Of_Scales", Prop::Num(3.0)),
            p("NI_Scale[1]_Scale_Type", Prop::Text("Linear".into())),
            p("NI_Scale[1]_Linear_Slope", Prop::Num(2.0)),
            p("NI_Scale[1]_Linear_Y_Intercept", Prop::Num(1.0)),
            p("NI_Scale[1]_Linear_Input_Source", Prop::Num(0.0)),
            p("NI_Scale[2]_Scale_Type", Prop::Text("Polynomial".into())),
            p("NI_Scale[2]_Polynomial_Coefficients_Size", Prop::Num(3.0)),
            p("NI_Scale[2]_Polynomial_Coefficients[0]", Prop::Num(0.5)),
            p("NI_Scale[2]_Polynomial_Coefficients[1]", Prop::Num(0.0)),
            p("NI_Scale[2]_Polynomial_Coefficients[2]", Prop::Num(1.0)),
            p("NI_Scale[2]_Polynomial_Input_Source", Prop::Num(1.0)),
        ];
        // Scale 0 is the DAQmx scaler of id 0: x; scale 1: 2x + 1; scale 2: 0.5 + (2x + 1)².
        let v = scaled(&props, &[], &[(0, vec![0.0, 1.0, -2.0])]).unwrap().unwrap();
        assert_eq!(v, vec![1.5, 9.5, 9.5]);
        let mut stored = props.clone();
        stored.push(p("NI_Scaling_Status", Prop::Text("scaled".into())));
        assert_eq!(scaled(&stored, &[1.0], &[]).unwrap(), None);
        let odd = vec![p("NI_Number_Of_Scales", Prop::Num(1.0)), p("NI_Scale[0]_Scale_Type", Prop::Text("RTD".into()))];
        assert!(scaled(&odd, &[1.0], &[]).unwrap_err().contains("`RTD`"));
    }
}
