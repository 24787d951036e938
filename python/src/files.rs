//! `gearlab.read`: an instrument file through the core's readers (the ones `gearlab run` and `inspect`
//! use), its arrays as NumPy arrays that own the readers' buffers, and its metadata as JSON.

use gearlab::error::{Error, Result};
use gearlab::numerics::C64;
use gearlab::recording::{self, uff, Format, ReadSpec};
use numpy::PyArray1;
use pyo3::prelude::*;
use serde_json::{json, Value};
use std::path::Path;

/// The values of one array, as the reader gave them; handed to NumPy without a copy where they are
/// already float64 or complex128 in memory.
enum Values {
    Real(Vec<f64>),
    /// A UFF function's values: real parts only, or real and imaginary parts.
    Uff(Vec<C64>, bool),
}

impl Values {
    /// The values as a NumPy array that owns the reader's buffer (a real UFF function's real parts are
    /// gathered once).
    fn array<'py>(self, py: Python<'py>) -> Bound<'py, PyAny> {
        match self {
            Values::Real(v) => PyArray1::from_vec(py, v).into_any(),
            Values::Uff(v, true) => PyArray1::from_vec(py, v).into_any(),
            Values::Uff(v, false) => PyArray1::from_vec(py, v.iter().map(|c| c.re).collect::<Vec<f64>>()).into_any(),
        }
    }
}

/// One array of a file: name, metadata JSON, abscissa, values, whether complex, shape. An evenly spaced
/// abscissa travels as its metadata's `x0` and `dx` (NumPy forms it as x0 + k·dx, the reader's formula).
type Entry = (String, String, Option<Values>, Values, bool, (usize, usize));

fn axis(a: &uff::AxisInfo) -> Value {
    json!({"data_type": a.data_type, "label": a.label, "units": a.units,
           "length_exp": a.length_exp, "force_exp": a.force_exp, "temperature_exp": a.temperature_exp})
}

fn uff_entries(path: &Path, max_bytes: u64) -> Result<Vec<Entry>> {
    let functions = recording::read_uff(path, max_bytes)?;
    Ok(functions
        .into_iter()
        .map(|f| {
            let dof = |(name, node, dir): &(String, i64, i32)| json!({"name": name, "node": node, "direction": dir});
            let dx = (f.even && f.x.len() > 1).then(|| f.x[1] - f.x[0]);
            let rate = dx.filter(|_| f.function_type == 1).map(|dx| 1.0 / dx);
            let meta = json!({
                "x0": f.x.first().filter(|_| dx.is_some()),
                "dx": dx,
                "function_type": f.function_type,
                "function": uff::function_type_name(f.function_type),
                "id_lines": f.id,
                "response": dof(&f.response),
                "reference": dof(&f.reference),
                "abscissa": axis(&f.axes[0]),
                "ordinate": axis(&f.axes[1]),
                "denominator": axis(&f.axes[2]),
                "units": f.axes[1].units,
                "sample_rate_hz": rate,
                "file_units": f.units.as_ref().map(|u| json!({"code": u.code, "description": u.description,
                    "length": u.length, "force": u.force, "temperature": u.temperature})),
            });
            let n = f.y.len();
            let x = if dx.is_some() { None } else { Some(Values::Real(f.x)) };
            (f.id[0].clone(), meta.to_string(), x, Values::Uff(f.y, f.complex), f.complex, (n, 1))
        })
        .collect())
}

fn mat_entries(path: &Path, max_bytes: u64, max_values: usize) -> Result<(Vec<Entry>, Vec<String>)> {
    let raw = recording::read_data_file(path, max_bytes, "cannot read the MAT file")?;
    let vars = recording::mat::read(path, &raw, max_values)?;
    let mut warnings = Vec::new();
    let mut out = Vec::new();
    for v in vars {
        if v.name.is_empty() {
            // The subsystem block behind function handles and objects (scipy's `__function_workspace__`).
            warnings.push(format!(
                "an unnamed {} {}×{} block skipped: MATLAB's subsystem data (function handles, objects)",
                v.class, v.dims.0, v.dims.1
            ));
            continue;
        }
        if !v.is_numeric() {
            let why = if v.complex { "complex values are not read" } else { "not a real numeric array" };
            warnings.push(format!("`{}` ({} {}×{}) skipped: {why}", v.name, v.class, v.dims.0, v.dims.1));
            continue;
        }
        let meta = json!({"class": v.class, "order": "F"});
        out.push((v.name.clone(), meta.to_string(), None, Values::Real(v.data), false, v.dims));
    }
    Ok((out, warnings))
}

fn tdms_entries(path: &Path, max_bytes: u64, max_values: usize) -> Result<(Vec<Entry>, Vec<String>)> {
    let channels = recording::tdms::read_file(path, max_bytes, max_values, max_values)?;
    let mut warnings = Vec::new();
    let mut out = Vec::new();
    for c in channels {
        let name = format!("{}/{}", c.group, c.name);
        if let Some(why) = &c.unread {
            warnings.push(format!("`{name}` skipped: {why}"));
            continue;
        }
        if !c.numeric {
            continue;
        }
        let props: serde_json::Map<String, Value> = c
            .props
            .iter()
            .map(|(k, p)| {
                let v = match p {
                    recording::tdms::Prop::Num(x) => json!(x),
                    recording::tdms::Prop::Text(s) => json!(s),
                    recording::tdms::Prop::Bool(b) => json!(b),
                    recording::tdms::Prop::Time(s, f) => json!({"seconds_since_1904": s, "fraction_2_64": f}),
                };
                (k.clone(), v)
            })
            .collect();
        let rate = c.num("wf_increment").filter(|d| *d > 0.0).map(|d| 1.0 / d);
        let meta = json!({"group": c.group, "channel": c.name, "units": c.text("unit_string"),
                          "sample_rate_hz": rate, "properties": props});
        let n = c.data.len();
        out.push((name, meta.to_string(), None, Values::Real(c.data), false, (n, 1)));
    }
    Ok((out, warnings))
}

fn cwa_entries(path: &Path, max_bytes: u64, max_values: usize) -> Result<Vec<Entry>> {
    let c = recording::cwa::read_file(path, max_bytes, max_values)?;
    Ok(c.channels
        .into_iter()
        .map(|(name, data)| {
            let units = if name.starts_with('g') { "rad/s" } else { "m/s^2" };
            let meta = json!({"device": c.device, "units": units, "sample_rate_hz": c.rate_hz,
                              "configured_rate_hz": c.configured_rate_hz, "clock_departure_s": c.clock_departure_s});
            let n = data.len();
            (name.to_string(), meta.to_string(), Some(Values::Real(c.time.clone())), Values::Real(data), false, (n, 1))
        })
        .collect())
}

/// Columns of a CSV or channels of a WAV file, named as `inspect` names them (every one of them).
fn columns_entries(path: &Path, format: Format, max_bytes: u64, max_values: usize) -> Result<Vec<Entry>> {
    let listed = recording::inspect::inspect(path)?;
    let names: Vec<(String, String)> = listed
        .entries
        .iter()
        .enumerate()
        .map(|(k, e)| (e.name.clone(), if format == Format::Wav { (k + 1).to_string() } else { e.name.clone() }))
        .collect();
    if names.is_empty() {
        return Ok(Vec::new());
    }
    let spec = ReadSpec {
        format: Some(format),
        time_column: None,
        sample_rate_hz: None,
        channels: &names,
        resample_hz: None,
        max_rows: max_values / (2 * (names.len() + 1)),
        max_bytes,
        max_flops: 0.0,
        dialect: Default::default(),
    };
    let (cols, rate, units) = if format == Format::Wav {
        let (fmt, cols, _) = recording::read_wav_file(path, &spec)?;
        (cols, Some(f64::from(fmt.sample_rate)), Some("full scale"))
    } else {
        let (_, cols) = recording::read_csv(path, &spec)?;
        (cols, None, None)
    };
    Ok(names
        .into_iter()
        .zip(cols)
        .map(|((name, _), data)| {
            let n = data.len();
            let meta = json!({"sample_rate_hz": rate, "units": units});
            (name, meta.to_string(), None, Values::Real(data), false, (n, 1))
        })
        .collect())
}

/// Reads a file by its format (its extension, as for recordings): its format's name, its arrays and what
/// was skipped. At most `max_mib` MiB of file, and at most as many values as it has bytes.
#[pyfunction]
#[pyo3(signature = (path, max_mib=4096.0))]
#[allow(clippy::type_complexity)] // the tuple Python unpacks
pub fn read<'py>(
    py: Python<'py>,
    path: &str,
    max_mib: f64,
) -> PyResult<(
    String,
    Vec<(String, String, Option<Bound<'py, PyAny>>, Bound<'py, PyAny>, bool, (usize, usize))>,
    Vec<String>,
)> {
    let p = Path::new(path).to_path_buf();
    if !(max_mib.is_finite() && max_mib > 0.0) {
        return Err(crate::py_err(Error::Usage(format!("max_mib is a positive number of MiB, got {max_mib}"))));
    }
    let max_bytes = (max_mib * 1048576.0) as u64;
    // Every value takes at least a byte of the file: a file within its budget holds at most this many.
    let max_values = usize::try_from(max_bytes).unwrap_or(usize::MAX);
    let format = Format::of(&p, None);
    let (entries, warnings) = py
        .detach(|| -> Result<(Vec<Entry>, Vec<String>)> {
            match format {
                Format::Uff => Ok((uff_entries(&p, max_bytes)?, Vec::new())),
                Format::Mat => mat_entries(&p, max_bytes, max_values),
                Format::Tdms => tdms_entries(&p, max_bytes, max_values),
                Format::Cwa => Ok((cwa_entries(&p, max_bytes, max_values)?, Vec::new())),
                Format::Csv | Format::Wav => Ok((columns_entries(&p, format, max_bytes, max_values)?, Vec::new())),
            }
        })
        .map_err(crate::py_err)?;
    let mut out = Vec::with_capacity(entries.len());
    for (name, meta, x, y, complex, shape) in entries {
        out.push((name, meta, x.map(|x| x.array(py)), y.array(py), complex, shape));
    }
    Ok((format.name().to_string(), out, warnings))
}
