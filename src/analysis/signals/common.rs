//! What the signal chapter's kinds share: the recordings they name, the Welch resolution check and the
//! gear's frequencies marked on spectra.

use crate::error::Result;
use crate::input::{CheckCtx, Plant, S};
use crate::recording::Recording;
use schemars::JsonSchema;
use serde::Serialize;
use crate::num;

pub(crate) fn check_recordings<'a>(ctx: &CheckCtx<'a>, ids: &S<Vec<String>>, field: &str) -> Result<Vec<&'a Recording>> {
    let mut out = Vec::new();
    for id in &ids.value {
        match ctx.recordings.iter().find(|r| &r.id == id) {
            Some(r) => out.push(r),
            None => {
                let have: Vec<&str> = ctx.recordings.iter().map(|r| r.id.as_str()).collect();
                return Err(ctx.error(ids, field, format!("no recording `{id}`"), Some(format!("recordings: {}", have.join(", ")))));
            }
        }
    }
    if out.is_empty() {
        return Err(ctx.error(ids, field, "needs at least one recording", None));
    }
    Ok(out)
}

pub(crate) fn check_welch(ctx: &CheckCtx, r: &Recording, res: &S<f64>) -> Result<()> {
    if !(res.value.is_finite() && res.value > 0.0 && res.value < r.sample_rate_hz / 2.0) {
        return Err(ctx.error(res, "resolution_hz", format!("must be between 0 and {} Hz", r.sample_rate_hz / 2.0), None));
    }
    let nper = (r.sample_rate_hz / res.value).round() as usize;
    let len = r.channels.first().map_or(0, |c| c.1.len());
    if nper > len {
        return Err(ctx.error(res, "resolution_hz", format!("{} Hz needs segments of {nper} samples; recording `{}` has {len}", res.value, r.id), Some(format!("use at least {} Hz", num::sig(r.sample_rate_hz / len as f64, 3)))));
    }
    Ok(())
}

/// Carrier rotation, sun and planet (relative) rotation and mesh frequencies of a recording's condition.
pub(crate) fn gear_markers(plant: &Plant, r: &Recording, harmonics: u32) -> Vec<(f64, String)> {
    let (Plant::Gear(g), Some(&rpm)) = (plant, r.condition.get("carrier_rpm")) else { return vec![] };
    let Some(t) = g.teeth else { return vec![] };
    let fc = rpm.abs() / 60.0;
    let fm = crate::model::kinematics::mesh_frequency_hz(t.ring, rpm);
    let mut v = vec![(fc, "f_c".to_string()), (fc * (1.0 + t.ring as f64 / t.sun as f64), "f_s".into())];
    for h in 1..=harmonics {
        v.push((h as f64 * fm, if h == 1 { "f_m".into() } else { format!("{h}f_m") }));
    }
    v
}

/// A frequency marked on the plots.
#[derive(Debug, Serialize, JsonSchema)]
pub struct Marker {
    /// Hz.
    pub frequency_hz: f64,
    /// Its label (empty for a natural frequency).
    pub label: String,
}
