//! The input boundary for the data files analyses name (measured FRFs, files of measured modes): each is
//! opened, size-checked and read once, while the spec is checked, by [`Files`], and handed to the analyses'
//! computations as [`Loaded`]; a computation never opens a file. (Recordings are loaded the same way, by
//! the spec's `recordings:` at plan time, through [`crate::recording::load`].)

use crate::error::{Error, Result};
use crate::numerics::C64;
use crate::recording::uff::Mode;
use crate::recording::{read_csv, ReadSpec};
use serde::Deserialize;
use std::cell::RefCell;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// What an FRF file holds.
#[derive(Debug, Clone, Copy, Deserialize, serde::Serialize, PartialEq, Eq, PartialOrd, Ord, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Quantity {
    /// Displacement per force, m/N.
    Receptance,
    /// Velocity per force, (m/s)/N.
    Mobility,
    /// Acceleration per force, (m/s²)/N.
    Accelerance,
}

impl Quantity {
    /// Times differentiated from receptance: 0, 1, 2.
    pub fn order(self) -> i32 {
        match self {
            Quantity::Receptance => 0,
            Quantity::Mobility => 1,
            Quantity::Accelerance => 2,
        }
    }
}

/// A receptance over frequency.
#[derive(Debug, Clone)]
pub struct Measured {
    /// Frequencies, Hz.
    pub f: Vec<f64>,
    /// Receptance, m/N (complex; real when only magnitudes were given).
    pub h: Vec<C64>,
    /// True when phases are known.
    pub complex: bool,
    /// The time constant of an exponential window the FRF was estimated with, s: it adds 2/(τ·ω) to the
    /// loss factor of a mode at ω, which the analyses take away again.
    pub exponential_window_s: Option<f64>,
}

impl Measured {
    /// A loss factor identified at `f_hz` with the exponential window's share taken out.
    pub fn corrected_loss_factor(&self, eta: f64, f_hz: f64) -> f64 {
        match self.exponential_window_s {
            Some(tau) if f_hz > 0.0 => eta - crate::numerics::estimate::exponential_correction(f_hz, tau),
            _ => eta,
        }
    }
}

/// How to read one FRF from a file: the file and, for a CSV file, its columns; for a UFF file, which FRF.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord)]
pub struct FrfRead {
    /// The file, resolved against the spec's folder.
    pub path: PathBuf,
    /// Frequency column (Hz) of a CSV file.
    pub frequency: Option<String>,
    /// Which FRF of a UFF file: its name or 1-based number among the FRFs (default the first).
    pub function: Option<String>,
    /// Real-part column.
    pub real: Option<String>,
    /// Imaginary-part column.
    pub imag: Option<String>,
    /// Magnitude column (instead of real and imaginary parts).
    pub magnitude: Option<String>,
    /// Receptance, mobility or accelerance (default: the UFF file's, or receptance).
    pub quantity: Option<Quantity>,
}

impl FrfRead {
    /// Whether the file is UFF (`.uff`, `.unv`).
    pub fn is_uff(&self) -> bool {
        self.path.extension().is_some_and(|e| e.eq_ignore_ascii_case("uff") || e.eq_ignore_ascii_case("unv"))
    }
}

/// The data files read while the spec is checked, each once: the one loader of the input boundary.
#[derive(Default)]
pub struct Files {
    frfs: RefCell<BTreeMap<FrfRead, Measured>>,
    modes: RefCell<BTreeMap<PathBuf, Vec<Mode>>>,
}

impl Files {
    /// Reads the FRF (once: a second analysis naming the same FRF gets the first reading), at most
    /// `max_bytes` of file.
    pub fn load_frf(&self, read: &FrfRead, max_bytes: u64) -> Result<Measured> {
        if let Some(m) = self.frfs.borrow().get(read) {
            return Ok(m.clone());
        }
        let m = read_frf(read, max_bytes)?;
        self.frfs.borrow_mut().insert(read.clone(), m.clone());
        Ok(m)
    }

    /// Reads the modes of a UFF file (datasets 55), once, at most `max_bytes` of file.
    pub fn load_modes(&self, path: &Path, max_bytes: u64) -> Result<Vec<Mode>> {
        if let Some(m) = self.modes.borrow().get(path) {
            return Ok(m.clone());
        }
        let bytes = crate::recording::read_data_file(path, max_bytes, "cannot read the modes file")?;
        let modes = crate::recording::uff::read_modes(path, &bytes)?;
        self.modes.borrow_mut().insert(path.to_path_buf(), modes.clone());
        Ok(modes)
    }

    /// What was read, for the computations.
    pub fn into_loaded(self) -> Loaded {
        Loaded { frfs: self.frfs.into_inner(), modes: self.modes.into_inner() }
    }
}

/// The data files of a checked spec, as read: what computations take instead of opening files.
#[derive(Default)]
pub struct Loaded {
    frfs: BTreeMap<FrfRead, Measured>,
    modes: BTreeMap<PathBuf, Vec<Mode>>,
}

impl Loaded {
    /// The FRF read at plan time.
    pub fn frf(&self, read: &FrfRead) -> Result<&Measured> {
        self.frfs
            .get(read)
            .ok_or_else(|| Error::Internal(format!("{} was not read when the spec was checked", read.path.display())))
    }

    /// The modes of a file read at plan time.
    pub fn modes(&self, path: &Path) -> Result<&[Mode]> {
        self.modes
            .get(path)
            .map(|m| m.as_slice())
            .ok_or_else(|| Error::Internal(format!("{} was not read when the spec was checked", path.display())))
    }
}

/// Reads an FRF file (CSV or UFF), converted to receptance.
fn read_frf(read: &FrfRead, max_bytes: u64) -> Result<Measured> {
    let path = &read.path;
    if read.is_uff() {
        let (f, mut h, q) = read_uff_frf(read, max_bytes)?;
        for (v, fk) in h.iter_mut().zip(&f) {
            *v = to_receptance(*v, *fk, q);
        }
        return Ok(Measured { f, h, complex: true, exponential_window_s: None });
    }
    let cols: Vec<(String, String)> = match (&read.real, &read.imag, &read.magnitude) {
        (Some(r), Some(i), _) => vec![("re".into(), r.clone()), ("im".into(), i.clone())],
        (_, _, Some(m)) => vec![("mag".into(), m.clone())],
        _ => return Err(Error::Internal("no FRF columns".into())),
    };
    let spec = ReadSpec {
        format: None,
        time_column: read.frequency.as_deref(),
        sample_rate_hz: None,
        channels: &cols,
        resample_hz: None,
        max_rows: 10_000_000,
        max_bytes,
        // Read, never resampled: no work beyond the reading.
        max_flops: f64::INFINITY,
        dialect: Default::default(),
    };
    let (f, c) = read_csv(path, &spec)?;
    let f = f.unwrap_or_default();
    let complex = c.len() == 2;
    let mut h: Vec<C64> =
        (0..f.len()).map(|k| if complex { C64::new(c[0][k], c[1][k]) } else { C64::new(c[0][k], 0.0) }).collect();
    for (k, v) in h.iter_mut().enumerate() {
        *v = to_receptance(*v, f[k], read.quantity.unwrap_or(Quantity::Receptance));
        if !complex {
            *v = C64::new(v.norm(), 0.0);
        }
    }
    Ok(Measured { f, h, complex, exponential_window_s: None })
}

/// Reads an FRF of a UFF file; its quantity from the numerator's data type (8 displacement, 11 velocity,
/// 12 acceleration) unless `quantity` says it.
fn read_uff_frf(read: &FrfRead, max_bytes: u64) -> Result<(Vec<f64>, Vec<C64>, Quantity)> {
    let path = &read.path;
    let bad = |m: String, hint: Option<String>| crate::recording::file_error(path, 0, m, hint.as_deref());
    let all = crate::recording::read_uff(path, max_bytes)?;
    let frfs: Vec<&crate::recording::uff::Function> = all.iter().filter(|f| f.function_type == 4).collect();
    if frfs.is_empty() {
        return Err(bad(
            "the file holds no FRF (UFF 58 function type 4)".into(),
            Some(format!("it holds {}", crate::recording::uff::function_types(&all))),
        ));
    }
    let names: Vec<String> = frfs.iter().map(|f| f.id[0].trim().to_string()).collect();
    let k = match &read.function {
        None => 0,
        Some(want) => names
            .iter()
            .position(|n| n == want)
            .or_else(|| want.parse::<usize>().ok().filter(|&k| k >= 1 && k <= frfs.len()).map(|k| k - 1))
            .ok_or_else(|| {
                bad(
                    format!("no FRF `{want}` in the file"),
                    Some(format!("its FRFs: {} (or 1 to {})", names.join(", "), frfs.len())),
                )
            })?,
    };
    let f = frfs.get(k).ok_or_else(|| bad("the file holds no FRF (UFF 58 function type 4)".into(), None))?;
    // From the numerator's data type, else from the dimension of its unit over the denominator's
    // (`m/N`, `in/s/lbf`, `(1/N)*(m/s²)`).
    let from_units = || {
        use crate::recording::units::{parse, Unit};
        let label = |a: &crate::recording::uff::AxisInfo| {
            let u = a.units.trim();
            if u.is_empty() || u.eq_ignore_ascii_case("none") {
                Some(Unit::ONE)
            } else {
                parse(u)
            }
        };
        let u = label(&f.axes[1])?.times(label(&f.axes[2])?.pow(-1)?)?;
        [Quantity::Receptance, Quantity::Mobility, Quantity::Accelerance]
            .into_iter()
            .find(|q| Some(q.order()) == u.frf_order())
    };
    let from_file = match f.axes[1].data_type {
        8 => Some(Quantity::Receptance),
        11 => Some(Quantity::Mobility),
        12 => Some(Quantity::Accelerance),
        _ => from_units(),
    };
    let q = match (read.quantity, from_file) {
        (Some(a), Some(b)) if a != b => {
            return Err(bad(
                format!("`quantity` says {a:?} but the file's ordinate is {b:?}").to_lowercase(),
                Some("leave `quantity` out to take the file's".into()),
            ))
        }
        (Some(a), _) => a,
        (None, Some(b)) => b,
        (None, None) => Quantity::Receptance,
    };
    // To SI by the ordinate's units (labels, or the file's dataset 164 and the unit exponents).
    let k = f.ordinate_si().map_err(|unit| {
        bad(
            format!("the FRF `{}` is in `{unit}`, a unit gearlab does not convert", f.id[0].trim()),
            Some(crate::recording::UNITS_READ.into()),
        )
    })?;
    Ok((f.x.clone(), f.y.iter().map(|v| v * k).collect(), q))
}

/// A mobility or accelerance at `f` Hz as receptance: x = v/(iω) = a/(iω)² (0 at 0 Hz).
fn to_receptance(v: C64, f: f64, q: Quantity) -> C64 {
    let w = std::f64::consts::TAU * f;
    match q.order() {
        0 => v,
        _ if w > 0.0 => v / C64::new(0.0, w).powi(q.order()),
        _ => C64::new(0.0, 0.0),
    }
}

/// What a data file is now, for `gearlab watch` to tell whether it changed: its length and modification
/// time (`None` where it cannot be read).
pub fn stamp(path: &Path) -> Option<(u64, std::time::SystemTime)> {
    let m = std::fs::metadata(path).ok()?;
    Some((m.len(), m.modified().ok()?))
}
