//! What the mesh chapter's kinds share: the waveform of the time-varying mesh stiffness.

use crate::error::Result;
use crate::input::{CheckCtx, S};
use crate::model::mesh_variation::{Variation, Waveform};
use schemars::JsonSchema;
use serde::Deserialize;

/// One harmonic of a `fourier` stiffness wave: a·cos(2π·order·x + φ) over the mesh cycle x ∈ [0, 1).
#[derive(Debug, Deserialize, JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct FourierTerm {
    /// Its order: a whole multiple of the mesh frequency (1, 2, …).
    pub order: S<f64>,
    /// Its amplitude relative to the other harmonics (the wave is scaled to the peak-to-peak `variation`).
    pub amplitude: S<f64>,
    /// Its phase φ, degrees (default 0).
    #[serde(default)]
    pub phase_deg: Option<S<f64>>,
}

/// The stiffness wave of an analysis: `waveform:` and, for `waveform: fourier`, its harmonics.
#[derive(Clone, Copy)]
pub(crate) struct Wave<'a> {
    pub waveform: &'a Option<S<Waveform>>,
    pub fourier: &'a Option<S<Vec<FourierTerm>>>,
}

impl Wave<'_> {
    /// The waveform: as given; `fourier` where only harmonics are given; rectangular otherwise.
    pub fn form(&self) -> Waveform {
        match (self.waveform, self.fourier) {
            (Some(w), _) => w.value,
            (None, Some(_)) => Waveform::Fourier,
            (None, None) => Waveform::Rectangular,
        }
    }

    /// The harmonics as (order, amplitude, phase in rad).
    pub fn terms(&self) -> Vec<(u32, f64, f64)> {
        self.fourier.as_ref().map_or_else(Vec::new, |f| {
            f.value.iter().map(|t| (t.order.value as u32, t.amplitude.value, t.phase_deg.as_ref().map_or(0.0, |p| p.value).to_radians())).collect()
        })
    }

    /// The shape alone at a peak-to-peak variation, to check the lowest stiffness.
    pub fn shape(&self, contact_ratio: (f64, f64), peak_to_peak: f64) -> Variation {
        Variation::shape(self.form(), contact_ratio, peak_to_peak, &self.terms())
    }

    /// Located errors for a harmonic list that does not fit the waveform or does not repeat every mesh cycle.
    pub fn check(&self, ctx: &CheckCtx) -> Result<()> {
        let example = "give `fourier: [{order: 1, amplitude: 1}, {order: 2, amplitude: 0.3, phase_deg: 90}]`";
        match (self.waveform, self.fourier) {
            (Some(w), None) if w.value == Waveform::Fourier => {
                return Err(ctx.error(w, "waveform", "`waveform: fourier` needs the harmonics of the wave", Some(example.into())));
            }
            (Some(w), Some(f)) if w.value != Waveform::Fourier => {
                return Err(ctx.error(f, "fourier", format!("harmonics are only used by `waveform: fourier`, and this analysis has `waveform: {}`", if w.value == Waveform::Sine { "sine" } else { "rectangular" }), Some("remove `fourier:`, or set `waveform: fourier`".into())));
            }
            _ => {}
        }
        let Some(f) = self.fourier else { return Ok(()) };
        if f.value.is_empty() || f.value.len() > 100 {
            return Err(ctx.error(f, "fourier", format!("must list 1 to 100 harmonics, got {}", f.value.len()), Some(example.into())));
        }
        for (i, t) in f.value.iter().enumerate() {
            let o = t.order.value;
            if !(o.is_finite() && (1.0..=100.0).contains(&o)) {
                return Err(ctx.error(&t.order, &format!("fourier[{i}].order"), format!("must be a harmonic of the mesh frequency from 1 to 100, got {o}"), None));
            }
            if o.fract() != 0.0 {
                return Err(ctx.error(
                    &t.order,
                    &format!("fourier[{i}].order"),
                    format!("must be a whole multiple of the mesh frequency, got {o}: a stiffness at {o} × f_mesh does not repeat every mesh cycle, so the equations are not periodic over the mesh period"),
                    Some("a wave that repeats only every few mesh cycles (a hunting-tooth pattern) has no place in a one-period analysis: give the harmonics of the mesh frequency".into()),
                ));
            }
            if !(t.amplitude.value.is_finite() && t.amplitude.value >= 0.0) {
                return Err(ctx.error(&t.amplitude, &format!("fourier[{i}].amplitude"), format!("must be a relative amplitude ≥ 0 (a sign is a phase of 180°), got {}", t.amplitude.value), None));
            }
            if let Some(p) = &t.phase_deg {
                if !(p.value.is_finite() && p.value.abs() <= 3600.0) {
                    return Err(ctx.error(p, &format!("fourier[{i}].phase_deg"), format!("must be a phase in degrees, got {}", p.value), None));
                }
            }
        }
        if crate::model::mesh_variation::normalise(&self.terms()).is_none() {
            return Err(ctx.error(f, "fourier", "every amplitude is zero: the wave does not vary", None));
        }
        Ok(())
    }
}
