//! A measured FRF read from a CSV file (frequency, real and imaginary parts or magnitude), converted to
//! receptance; shared by `bearing_stiffness` and `modal_parameters`.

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

/// `frf: {file, frequency, real, imag | magnitude, quantity}`.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FrfFile {
    /// CSV file relative to the spec.
    pub file: S<String>,
    /// Frequency column (Hz).
    pub frequency: String,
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
        if !matches!((&self.real, &self.imag, &self.magnitude), (Some(_), Some(_), None) | (None, None, Some(_))) {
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

    /// Reads the file.
    pub fn load(&self, spec_path: &Path, max_bytes: u64) -> Result<Measured> {
        let cols: Vec<(String, String)> = match (&self.real, &self.imag, &self.magnitude) {
            (Some(r), Some(i), _) => vec![("re".into(), r.clone()), ("im".into(), i.clone())],
            (_, _, Some(m)) => vec![("mag".into(), m.clone())],
            _ => return Err(Error::Numerical("no FRF columns".into())),
        };
        let path = self.path(spec_path);
        let spec = ReadSpec {
            time_column: Some(&self.frequency),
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
            let w = std::f64::consts::TAU * f[k];
            match self.quantity.unwrap_or(Quantity::Receptance) {
                Quantity::Receptance => {}
                // x = v/(iω) = a/(−ω²).
                Quantity::Mobility => *v = if w > 0.0 { *v / C64::new(0.0, w) } else { C64::new(0.0, 0.0) },
                Quantity::Accelerance => *v = if w > 0.0 { -*v / (w * w) } else { C64::new(0.0, 0.0) },
            }
            if !complex {
                *v = C64::new(v.norm(), 0.0);
            }
        }
        Ok(Measured { f, h, complex })
    }
}
