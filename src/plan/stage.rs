//! `stage: <id>` on an analysis of a train: which planetary stage a single-stage kind runs on.

use super::{Plant, Source, S};
use crate::error::Result;

/// `stage: <id>` on a train: the planetary stage alone as a gear ([`crate::model::train::alone`]), for a
/// single-stage kind.
pub(super) fn plant(
    source: &Source,
    plant: &Plant,
    kind: &S<String>,
    stage: Option<&S<String>>,
    at: &str,
) -> Result<Option<(String, Plant)>> {
    let Some(s) = stage else { return Ok(None) };
    let field = format!("{at}.stage");
    let Plant::Train(t) = plant else {
        return Err(source.error(
            s,
            field,
            "`stage` picks a stage of a `train:`; this spec has none",
            Some("drop `stage`".into()),
        ));
    };
    if kind.value.starts_with("train_") || kind.value == "study" || kind.value == "damping_vs_speed" {
        return Err(source.error(
            s,
            field,
            format!("`{}` runs on the whole train", kind.value),
            Some("drop `stage`".into()),
        ));
    }
    let planetary: Vec<&str> =
        (0..t.stages.len()).filter(|&i| t.planetary(i).is_some()).map(|i| t.stages[i].name.as_str()).collect();
    let Some(i) = t.stages.iter().position(|st| st.name == s.value).filter(|&i| t.planetary(i).is_some()) else {
        let what = if t.stages.iter().any(|st| st.name == s.value) {
            "is a parallel stage"
        } else {
            "is not a stage of the train"
        };
        return Err(source.error(
            s,
            field,
            format!("`{}` {what}; the single-stage kinds run on a planetary stage", s.value),
            Some(format!("planetary stages: {}", planetary.join(", "))),
        ));
    };
    let gear = crate::model::train::alone::stage_alone(t, i).expect("a planetary stage");
    if gear.planet_step.is_some() && ONE_MESH_FREQUENCY.contains(&kind.value.as_str()) {
        return Err(source.error(
            s,
            field,
            format!(
                "`{}` takes one mesh frequency per stage, and the stepped planets of `{}` mesh with the sun and the ring at two (in the ratio of the steps' teeth)",
                kind.value, s.value
            ),
            Some("the whole-train kinds (`train_campbell`, `train_kinematics`, `study`) list both meshes; `modal`, `frf`, `frame_comparison`, `sensitivity` and `pole_map` run on a stepped stage".into()),
        ));
    }
    Ok(Some((s.value.clone(), Plant::Gear(gear))))
}

/// The single-stage kinds that take the stage's one mesh frequency (Z_r·|Ω_r − Ω_c|) or its transmission
/// error at it, which a stage of stepped planets does not have.
const ONE_MESH_FREQUENCY: [&str; 9] = [
    "kinematics",
    "campbell",
    "parametric_stability",
    "mesh_forces",
    "forced_response",
    "spectra",
    "pca",
    "condition_monitoring",
    "run_up",
];

#[cfg(test)]
mod tests {
    #[test]
    fn every_kind_refused_on_stepped_planets_is_a_kind() {
        for k in super::ONE_MESH_FREQUENCY {
            assert!(crate::analysis::KIND_NAMES.contains(&k), "{k}");
        }
    }
}
