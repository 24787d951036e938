//! `run_up:` a run-up simulated on the spec's gear, a recording like the measured ones.

use super::simulated::{
    accelerations_and_tacho, coordinate_ctx, max_samples, positive, pulses_per_rev, rate, tacho_name, unit_fraction,
};
use super::{Source, S};
use crate::error::Result;
use crate::input::Ordered;
use crate::recording::Recording;
use serde::Deserialize;
use std::collections::BTreeMap;

/// `run_up:` a run-up simulated on the spec's gear (fixed frame, stationary matrices, ring fixed, the
/// carrier's speed ramping): the first-harmonic transmission error on every mesh (with the planets' mesh
/// phasing) at the mesh frequency, accelerations at the response coordinates and a carrier tacho.
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RunUpSpec {
    /// The carrier's speed at the start and the end of the linear ramp, rpm.
    pub carrier_rpm: S<[f64; 2]>,
    /// Duration of the ramp, s.
    pub duration_s: S<f64>,
    /// Sample rate, Hz.
    pub sample_rate_hz: S<f64>,
    /// Amplitude of the transmission error on every sun–planet and ring–planet mesh, µm (default 1).
    #[serde(default)]
    pub transmission_error_um: Option<S<f64>>,
    /// Response channel name → coordinate (accelerations in the fixed frame).
    pub responses: S<Ordered<crate::input::values::CoordSpec>>,
    /// The tacho channel's name (default `tacho`).
    #[serde(default)]
    pub tacho_channel: Option<S<String>>,
    /// Tacho pulses per carrier revolution (default 1).
    #[serde(default)]
    pub pulses_per_rev: Option<S<usize>>,
    /// Noise RMS on each acceleration as a fraction of its RMS (default 0.001).
    #[serde(default)]
    pub noise: Option<S<f64>>,
    /// Seed (default 1).
    #[serde(default)]
    pub seed: Option<u64>,
}

/// Simulates the run-up on the spec's gear.
#[allow(clippy::too_many_lines)] // 163 lines: to be split (issue #34, item 7)
#[allow(clippy::too_many_arguments)]
pub(super) fn load(
    r: &RunUpSpec,
    id: &S<String>,
    write: bool,
    src: &Source,
    at: &str,
    limits: &super::budget::Limits,
    plant: &crate::input::Plant,
    condition: BTreeMap<String, f64>,
) -> Result<Recording> {
    use crate::model::excitation::{te_force, ForceConvention, MeshKind, MeshSense};
    let at = format!("{at}.run_up");
    let crate::input::Plant::Gear(g) = plant else {
        return Err(src.error(
            &r.duration_s,
            at,
            "a run-up is simulated on the spec's `gear:`, and this spec has none",
            None,
        ));
    };
    let Some(teeth) = g.teeth else {
        return Err(src.error(
            &r.carrier_rpm,
            format!("{at}.carrier_rpm"),
            "a run-up needs the gear's teeth (the mesh frequency and the planets' mesh phases)",
            Some("add `teeth: {sun: …, planet: …, ring: …}` to `gear:`".into()),
        ));
    };
    let warnings = std::cell::RefCell::new(Vec::new());
    let files = crate::input::files::Files::default();
    let ctx = coordinate_ctx(id, src, &at, limits, plant, &warnings, &files);
    let m = crate::model::build(g);
    let n = m.n();
    let mut outputs = Vec::new();
    for (name, c) in &r.responses.value.0 {
        outputs.push(c.resolve_in(&ctx, Some(&m), n, &format!("responses.{name}"))?);
    }
    if outputs.is_empty() {
        return Err(src.error(&r.responses, format!("{at}.responses"), "needs at least one response channel", None));
    }
    let tacho = tacho_name(
        src,
        r.tacho_channel.as_ref(),
        r.responses.value.0.iter().map(|x| &x.0),
        &r.duration_s,
        (&at, "responses", "response"),
    )?;
    let [a, b] = r.carrier_rpm.value;
    if !(a.is_finite() && b.is_finite() && a > 0.0 && b > 0.0 && a != b && a.max(b) <= 1e5) {
        return Err(src.error(
            &r.carrier_rpm,
            format!("{at}.carrier_rpm"),
            format!("needs two different positive speeds up to 100000 rpm, got [{a}, {b}]"),
            None,
        ));
    }
    let fs = rate(src, &r.sample_rate_hz, &format!("{at}.sample_rate_hz"))?;
    let duration = positive(src, &r.duration_s, &format!("{at}.duration_s"), "time in s")?;
    let order = teeth.ring as f64;
    let top = order * a.max(b) / 60.0;
    if fs < 2.5 * top {
        return Err(src.error(
            &r.sample_rate_hz,
            format!("{at}.sample_rate_hz"),
            format!(
                "{fs} Hz samples the mesh frequency ({top:.0} Hz at {} rpm) fewer than 2.5 times a cycle",
                a.max(b)
            ),
            Some(format!("at least {:.0} Hz", (2.5 * top).ceil())),
        ));
    }
    let ppr = pulses_per_rev(src, r.pulses_per_rev.as_ref(), &at, fs, a.max(b))?;
    let max = max_samples(limits, outputs.len() + 1);
    let samples = duration * fs;
    if !(samples >= 64.0 && samples <= max as f64) {
        return Err(src.error(
            &r.duration_s,
            format!("{at}.duration_s"),
            format!("{duration} s at {fs} Hz is {samples:.0} samples; allowed 64 to {max}"),
            None,
        ));
    }
    let noise = unit_fraction(src, r.noise.as_ref(), &format!("{at}.noise"), 0.001)?;
    let te = match &r.transmission_error_um {
        Some(v) => positive(src, v, &format!("{at}.transmission_error_um"), "amplitude in µm")?,
        None => 1.0,
    };
    let planets: Vec<usize> = (1..=g.planet_count()).collect();
    // Ring fixed, carrier turning: the sun turns at 1 + Z_r/Z_s times the carrier.
    let sense = MeshSense::from_speeds(1.0, 1.0 + teeth.ring as f64 / teeth.sun as f64, 0.0);
    let force = te_force(
        &m,
        g,
        &[MeshKind::SunPlanet, MeshKind::RingPlanet],
        &planets,
        te * 1e-6,
        1,
        Some(sense),
        ForceConvention::Consistent,
        false,
    );
    let sys = m.system(crate::model::Frame::Fixed, 0.0, false);
    let test = crate::model::simulate::runup::RunUp {
        sample_rate_hz: fs,
        duration_s: duration,
        rpm: (a, b),
        order,
        pulses_per_rev: ppr,
        noise,
        seed: r.seed.unwrap_or(1),
    };
    let (acc, tacho_signal) = crate::model::simulate::runup::simulate(&sys, &force, &outputs, &test).map_err(|e| {
        src.error(&r.duration_s, at.clone(), e.to_string().trim_start_matches("numerical error: ").to_string(), None)
    })?;
    let channels = r
        .responses
        .value
        .0
        .iter()
        .zip(acc)
        .zip(&outputs)
        .map(|((x, a), &o)| (x.0.clone(), a, crate::recording::uff::gear_dof(&m.dofs[o].label())))
        .collect();
    Ok(accelerations_and_tacho(id, write, "simulated run-up", fs, channels, (tacho, tacho_signal), condition))
}
