//! A measured FRF read from a CSV file (frequency, real and imaginary parts or magnitude) or from a UFF file
//! (dataset 58, function type 4), or estimated by a `frf_estimate` analysis of the same spec (or computed, optionally with synthetic noise, by a `frf` analysis at one speed), converted to
//! receptance; shared by `bearing_stiffness` and `modal_parameters`.

use crate::error::{Error, Result};
use crate::input::{CheckCtx, S};
use crate::numerics::C64;
use crate::recording::{read_csv, ReadSpec};
use serde::Deserialize;
use std::path::{Path, PathBuf};

/// What the file holds.
#[derive(Debug, Clone, Copy, Deserialize, serde::Serialize, PartialEq, Eq, schemars::JsonSchema)]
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

/// A receptance over frequency.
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
        self.load_file(&ctx.source.path, ctx.limits.file_bytes).map(|_| ()).map_err(|e| e.in_field(|| at))
    }

    /// Whether the FRF has phases (real and imaginary parts, a UFF FRF or an estimate, which are complex).
    pub fn has_phase(&self) -> bool {
        self.estimate.is_some() || self.is_uff() || self.real.is_some()
    }

    fn is_uff(&self) -> bool {
        let p = Path::new(self.file_value());
        p.extension().is_some_and(|e| e.eq_ignore_ascii_case("uff") || e.eq_ignore_ascii_case("unv"))
    }

    /// Reads an FRF of a UFF file; its quantity from the numerator's data type (8 displacement, 11
    /// velocity, 12 acceleration) unless `quantity` says it.
    fn load_uff(&self, path: &Path, max_bytes: u64) -> Result<(Vec<f64>, Vec<C64>, Quantity)> {
        let bad = |m: String, hint: Option<String>| crate::recording::file_error(path, 0, m, hint.as_deref());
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
        // To SI by the ordinate's units (labels, or the file's dataset 164 and the unit exponents).
        let k = f.ordinate_si().map_err(|unit| {
            bad(
                format!("the FRF `{}` is in `{unit}`, a unit gearlab does not convert", f.id[0].trim()),
                Some(crate::recording::UNITS_READ.into()),
            )
        })?;
        Ok((f.x.clone(), f.y.iter().map(|v| v * k).collect(), q))
    }

    /// The FRF: estimated by the analysis `estimate` names, or read from the file.
    pub fn load(&self, ctx: &super::RunCtx) -> Result<Measured> {
        match &self.estimate {
            Some(id) => {
                let a = ctx
                    .peers
                    .analysis(&id.value)
                    .ok_or_else(|| Error::Numerical(format!("no analysis `{}`", id.value)))?;
                let response = match &self.response {
                    Some(r) => r.value.clone(),
                    None => a.estimated_responses().and_then(|r| r.first().cloned()).unwrap_or_default(),
                };
                a.estimated_frf(ctx, &response)
            }
            None => self.load_file(ctx.spec_path, ctx.limits.file_bytes),
        }
    }

    /// Reads the file.
    fn load_file(&self, spec_path: &Path, max_bytes: u64) -> Result<Measured> {
        let path = self.path(spec_path).ok_or_else(|| Error::Numerical("the FRF has no file".into()))?;
        if self.is_uff() {
            let (f, mut h, q) = self.load_uff(&path, max_bytes)?;
            for (v, fk) in h.iter_mut().zip(&f) {
                *v = to_receptance(*v, *fk, q);
            }
            return Ok(Measured { f, h, complex: true, exponential_window_s: None });
        }
        let cols: Vec<(String, String)> = match (&self.real, &self.imag, &self.magnitude) {
            (Some(r), Some(i), _) => vec![("re".into(), r.clone()), ("im".into(), i.clone())],
            (_, _, Some(m)) => vec![("mag".into(), m.clone())],
            _ => return Err(Error::Numerical("no FRF columns".into())),
        };
        let spec = ReadSpec {
            format: None,
            time_column: self.frequency.as_deref(),
            sample_rate_hz: None,
            channels: &cols,
            resample_hz: None,
            max_rows: 10_000_000,
            max_bytes,
            // Read, never resampled: no work beyond the reading.
            max_flops: f64::INFINITY,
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
        Ok(Measured { f, h, complex, exponential_window_s: None })
    }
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
