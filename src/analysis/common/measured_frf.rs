//! A measured FRF as a spec names it: a CSV file (frequency, real and imaginary parts or magnitude), a
//! UFF file (dataset 58, function type 4), or an FRF another analysis of the spec estimates (`frf_estimate`,
//! or `frf` at one speed: its receptances, the synthetic measurements of a test). The file is read once at
//! plan time by the input boundary ([`crate::input::files`]); `load` takes that reading, or asks the analysis
//! that estimates it. The identification chapter's kinds take their FRFs through it.

use crate::error::{Error, Result};
use crate::input::files::FrfRead;
pub use crate::input::files::{Measured, Quantity};
use crate::input::{CheckCtx, S};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// `frf: {file, frequency, real, imag | magnitude, quantity}` for a CSV file, `frf: {file, function}` for a
/// UFF file, `frf: {estimate, response}` for an FRF a `frf_estimate` analysis estimates.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FrfFile {
    /// CSV or UFF (`.uff`, `.unv`) file relative to the spec.
    #[serde(default)]
    pub file: Option<S<String>>,
    /// Or the id of a `frf_estimate` analysis of this spec (or of a `frf` analysis at one speed: its receptances, the synthetic measurements of a test).
    #[serde(default)]
    pub estimate: Option<S<String>>,
    /// With `estimate`: which response channel (default its only one).
    #[serde(default)]
    pub response: Option<S<String>>,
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

impl FrfFile {
    /// The file, relative to the spec's folder (none for an estimated FRF).
    pub fn path(&self, ctx_spec: &Path) -> Option<PathBuf> {
        let base = ctx_spec.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
        self.file.as_ref().map(|f| base.join(&f.value))
    }

    /// The file's name as written (`estimate` for an estimated FRF).
    fn file_value(&self) -> &str {
        self.file.as_ref().map_or("", |f| f.value.as_str())
    }

    /// Checks an estimated FRF's analysis and channel.
    fn check_estimate(&self, ctx: &CheckCtx, field: &str, id: &S<String>) -> Result<()> {
        if self.file.is_some()
            || self.frequency.is_some()
            || self.real.is_some()
            || self.imag.is_some()
            || self.magnitude.is_some()
            || self.function.is_some()
            || self.quantity.is_some()
        {
            return Err(ctx.error(
                id,
                field,
                "an estimated FRF takes `estimate` and `response` only (the file's fields do not apply)",
                None,
            ));
        }
        let Some((_, responses)) = ctx.estimates.iter().find(|e| e.0 == id.value) else {
            let have: Vec<&str> = ctx.estimates.iter().map(|e| e.0.as_str()).collect();
            return Err(ctx.error(
                id,
                &format!("{field}.estimate"),
                format!("no analysis `{}` in this spec gives FRFs", id.value),
                Some(if have.is_empty() {
                    "FRFs come from a `kind: frf_estimate` analysis, or a `kind: frf` analysis at one speed; add one with that id".to_string()
                } else {
                    format!("analyses that give FRFs (frf_estimate, frf at one speed): {}", have.join(", "))
                }),
            ));
        };
        match &self.response {
            Some(r) if !responses.contains(&r.value) => Err(ctx.error(
                r,
                &format!("{field}.response"),
                format!("`{}` estimates no FRF of `{}`", id.value, r.value),
                Some(format!("its responses: {}", responses.join(", "))),
            )),
            None if responses.len() > 1 => Err(ctx.error(
                id,
                &format!("{field}.response"),
                format!("`{}` estimates several FRFs; say which `response`", id.value),
                Some(format!("its responses: {}", responses.join(", "))),
            )),
            _ => Ok(()),
        }
    }

    /// Checks the columns and that the file reads.
    pub fn check(&self, ctx: &CheckCtx, field: &str) -> Result<()> {
        if let Some(id) = &self.estimate {
            return self.check_estimate(ctx, field, id);
        }
        if let Some(r) = &self.response {
            return Err(ctx.error(
                r,
                &format!("{field}.response"),
                "`response` chooses the channel of an estimated FRF (`estimate`)",
                None,
            ));
        }
        let Some(file) = &self.file else {
            return Err(ctx.error(
                ctx.kind,
                field,
                "give the FRF's `file`, or `estimate` with the id of a `frf_estimate` analysis",
                None,
            ));
        };
        if self.is_uff() {
            if self.frequency.is_some() || self.real.is_some() || self.imag.is_some() || self.magnitude.is_some() {
                return Err(ctx.error(
                    file,
                    field,
                    "a UFF file names its FRF with `function`, not columns",
                    Some("e.g. `frf: {file: hammer.uff, function: 2}`".into()),
                ));
            }
        } else if self.function.is_some() {
            return Err(ctx.error(
                file,
                field,
                "`function` chooses an FRF of a UFF file; a CSV file has columns",
                None,
            ));
        } else if self.frequency.is_none() {
            return Err(ctx.error(file, field, "give the `frequency` column", None));
        } else if !matches!((&self.real, &self.imag, &self.magnitude), (Some(_), Some(_), None) | (None, None, Some(_)))
        {
            return Err(ctx.error(file, field, "give `real` and `imag` columns, or `magnitude`", None));
        }
        let p = Path::new(&file.value);
        let at = format!("{}.{field}.file", ctx.at);
        if p.is_absolute() {
            return Err(ctx.error(
                file,
                &format!("{field}.file"),
                "the FRF file must lie in the spec's folder (no absolute path)",
                None,
            ));
        }
        // The same resolution as recordings: links resolved before the containment check, regular files only.
        crate::input::resolve(ctx.source, file, &at, false)?;
        let read = self.read(&ctx.source.path).ok_or_else(|| Error::Internal("the FRF has no file".into()))?;
        ctx.files.load_frf(&read, ctx.limits.file_bytes).map(|_| ()).map_err(|e| e.in_field(|| at))
    }

    /// Whether the FRF has phases (real and imaginary parts, a UFF FRF or an estimate, which are complex).
    pub fn has_phase(&self) -> bool {
        self.estimate.is_some() || self.is_uff() || self.real.is_some()
    }

    fn is_uff(&self) -> bool {
        let p = Path::new(self.file_value());
        p.extension().is_some_and(|e| e.eq_ignore_ascii_case("uff") || e.eq_ignore_ascii_case("unv"))
    }

    /// How the file is read (none for an estimated FRF).
    pub fn read(&self, spec_path: &Path) -> Option<FrfRead> {
        Some(FrfRead {
            path: self.path(spec_path)?,
            frequency: self.frequency.clone(),
            function: self.function.clone(),
            real: self.real.clone(),
            imag: self.imag.clone(),
            magnitude: self.magnitude.clone(),
            quantity: self.quantity,
        })
    }

    /// The FRF: estimated by the analysis `estimate` names, or read from the file.
    pub fn load(&self, ctx: &crate::analysis::RunCtx) -> Result<Measured> {
        match &self.estimate {
            Some(id) => {
                let a = ctx
                    .peers
                    .analysis(&id.value)
                    .ok_or_else(|| Error::Internal(format!("no analysis `{}`", id.value)))?;
                let source = a
                    .frf_source()
                    .ok_or_else(|| Error::Internal(format!("analysis `{}` estimates no FRF", id.value)))?;
                let response = match &self.response {
                    Some(r) => r.value.clone(),
                    None => source.responses().first().cloned().unwrap_or_default(),
                };
                source.frf(ctx, &response)
            }
            None => {
                let read = self.read(ctx.spec_path).ok_or_else(|| Error::Internal("the FRF has no file".into()))?;
                ctx.files.frf(&read).cloned()
            }
        }
    }
}
