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
    Ok(Some((s.value.clone(), Plant::Gear(gear))))
}
