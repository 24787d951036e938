//! A measured FRF read from a CSV file (frequency, real and imaginary parts or magnitude) or from a UFF file
//! (dataset 58, function type 4), converted to receptance; shared by `bearing_stiffness` and
//! `modal_parameters`.

use crate::error::{Error, Result};
use crate::input::{CheckCtx, S};
use crate::numerics::C64;
use crate::recording::{read_csv, ReadSpec};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// What the file holds.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, Eq, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Quantity {
    /// Displacement per force, m/N.
    Receptance,
    /// Velocity per force, (m/s)/N.
    Mobility,
    /// Acceleration per force, (m/s²)/N.
    Accelerance,
}

/// `frf: {file, frequency, real, imag | magnitude, quantity}` for a CSV file, `frf: {file, function}` for a
/// UFF file.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FrfFile {
    /// CSV or UFF (`.uff`, `.unv`) file relative to the spec.
    pub file: S<String>,
    /// Frequency column (Hz) of a CSV file.
    #[serde(default)]
    pub frequency: Option<String>,
    /// Which FRF of a UFF file: its name (ID line 1) or 1-based number among the FRFs (default the first).
    #[serde(default)]
    pub function: Option<String>,
    /// Real-part column.
    #[serde(default)]
    pub real: Option<String>,
    /// Imaginary-part column.
    #[serde(default)]
    pub imag: Option<String>,
    /// Magnitude column (instead of real and imaginary parts).
    #[serde(default)]
    pub magnitude: Option<String>,
    /// Receptance (default), mobility or accelerance.
    #[serde(default)]
    pub quantity: Option<Quantity>,
}

/// A receptance over frequency.
pub struct Measured {
    /// Frequencies, Hz.
    pub f: Vec<f64>,
    /// Receptance, m/N (complex; real when only magnitudes were given).
    pub h: Vec<C64>,
    /// True when phases are known.
    pub complex: bool,
}

impl FrfFile {
    /// The file, relative to the spec's folder.
    pub fn path(&self, ctx_spec: &Path) -> PathBuf {
        let base = ctx_spec.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
        base.join(&self.file.value)
    }

    /// Checks the columns and that the file reads.
    pub fn check(&self, ctx: &CheckCtx, field: &str) -> Result<()> {
        if self.is_uff() {
            if self.frequency.is_some() || self.real.is_some() || self.imag.is_some() || self.magnitude.is_some() {
                return Err(ctx.error(
                    &self.file,
                    field,
                    "a UFF file names its FRF with `function`, not columns",
                    Some("e.g. `frf: {file: hammer.uff, function: 2}`".into()),
                ));
            }
        } else if self.function.is_some() {
            return Err(ctx.error(
                &self.file,
                field,
                "`function` chooses an FRF of a UFF file; a CSV file has columns",
                None,
            ));
        } else if self.frequency.is_none() {
            return Err(ctx.error(&self.file, field, "give the `frequency` column", None));
        } else if !matches!((&self.real, &self.imag, &self.magnitude), (Some(_), Some(_), None) | (None, None, Some(_)))
        {
            return Err(ctx.error(&self.file, field, "give `real` and `imag` columns, or `magnitude`", None));
        }
        let p = Path::new(&self.file.value);
        let at = format!("{}.{field}.file", ctx.at);
        if p.is_absolute() {
            return Err(ctx.error(
                &self.file,
                &format!("{field}.file"),
                "the FRF file must lie in the spec's folder (no absolute path)",
                None,
            ));
        }
        // The same resolution as recordings: links resolved before the containment check, regular files only.
        crate::input::resolve(ctx.source, &self.file, &at, false)?;
        self.load(&ctx.source.path, ctx.limits.file_bytes).map(|_| ())
    }

    /// Whether the file gives phases (real and imaginary parts, or a UFF FRF, which is complex).
    pub fn has_phase(&self) -> bool {
        self.is_uff() || self.real.is_some()
    }

    fn is_uff(&self) -> bool {
        let p = Path::new(&self.file.value);
        p.extension().is_some_and(|e| e.eq_ignore_ascii_case("uff") || e.eq_ignore_ascii_case("unv"))
    }

    /// Reads an FRF of a UFF file; its quantity from the numerator's data type (8 displacement, 11
    /// velocity, 12 acceleration) unless `quantity` says it.
    fn load_uff(&self, path: &Path, max_bytes: u64) -> Result<(Vec<f64>, Vec<C64>, Quantity)> {
        let bad = |m: String, hint: Option<String>| {
            Error::Spec(Box::new(crate::error::Diagnostic {
                file: path.display().to_string(),
                pos: Default::default(),
                path: String::new(),
                message: m,
                hint,
                snippet: None,
            }))
        };
        let all = crate::recording::read_uff(path, max_bytes)?;
        let frfs: Vec<&crate::recording::uff::Function> = all.iter().filter(|f| f.function_type == 4).collect();
        let names: Vec<String> = frfs.iter().map(|f| f.id[0].trim().to_string()).collect();
        let k = match &self.function {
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
        let from_file = match f.axes[1].data_type {
            8 => Some(Quantity::Receptance),
            11 => Some(Quantity::Mobility),
            12 => Some(Quantity::Accelerance),
            _ => None,
        };
        let q = match (self.quantity, from_file) {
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
        Ok((f.x.clone(), f.y.clone(), q))
    }

    /// Reads the file.
    pub fn load(&self, spec_path: &Path, max_bytes: u64) -> Result<Measured> {
        if self.is_uff() {
            let (f, mut h, q) = self.load_uff(&self.path(spec_path), max_bytes)?;
            for (v, fk) in h.iter_mut().zip(&f) {
                *v = to_receptance(*v, *fk, q);
            }
            return Ok(Measured { f, h, complex: true });
        }
        let cols: Vec<(String, String)> = match (&self.real, &self.imag, &self.magnitude) {
            (Some(r), Some(i), _) => vec![("re".into(), r.clone()), ("im".into(), i.clone())],
            (_, _, Some(m)) => vec![("mag".into(), m.clone())],
            _ => return Err(Error::Numerical("no FRF columns".into())),
        };
        let path = self.path(spec_path);
        let spec = ReadSpec {
            time_column: self.frequency.as_deref(),
            sample_rate_hz: None,
            channels: &cols,
            resample_hz: None,
            max_rows: 10_000_000,
            max_bytes,
            dialect: Default::default(),
        };
        let (f, c) = read_csv(&path, &spec)?;
        let f = f.unwrap_or_default();
        let complex = c.len() == 2;
        let mut h: Vec<C64> =
            (0..f.len()).map(|k| if complex { C64::new(c[0][k], c[1][k]) } else { C64::new(c[0][k], 0.0) }).collect();
        for (k, v) in h.iter_mut().enumerate() {
            *v = to_receptance(*v, f[k], self.quantity.unwrap_or(Quantity::Receptance));
            if !complex {
                *v = C64::new(v.norm(), 0.0);
            }
        }
        Ok(Measured { f, h, complex })
    }
}

/// A mobility or accelerance at `f` Hz as receptance: x = v/(iω) = a/(−ω²) (0 at 0 Hz).
fn to_receptance(v: C64, f: f64, q: Quantity) -> C64 {
    let w = std::f64::consts::TAU * f;
    match q {
        Quantity::Receptance => v,
        Quantity::Mobility => {
            if w > 0.0 {
                v / C64::new(0.0, w)
            } else {
                C64::new(0.0, 0.0)
            }
        }
        Quantity::Accelerance => {
            if w > 0.0 {
                -v / (w * w)
            } else {
                C64::new(0.0, 0.0)
            }
        }
    }
}
