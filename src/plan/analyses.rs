//! The `analyses:` list. Each item is read `kind`-first: the keys common to every kind (`id`, `over`) may
//! stand anywhere; once `kind` is read, the rest of the map streams into that kind's own struct, so errors
//! inside it keep their exact line and column (serde's internally tagged enums would lose them).

use super::{Source, S};
use crate::analysis::{self, Analysis};
use crate::error::Result;
use crate::model::GearParams;
use serde::de::{self, DeserializeSeed, IntoDeserializer, MapAccess, Visitor};
use serde::{Deserialize, Deserializer};
use std::fmt;

/// The largest number of `over` values.
pub const MAX_OVER: usize = 10_000;

/// `over: {path, values}`: repeat the analysis for each value of one parameter.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct OverSpec {
    /// A parameter path, e.g. `gear.planets`.
    pub path: S<String>,
    /// The values.
    pub values: S<Vec<f64>>,
}

impl OverSpec {
    /// Checks the path and every value against the gear.
    pub fn check(&self, src: &Source, gear: &GearParams, at: &str) -> Result<(String, Vec<f64>)> {
        if self.values.value.is_empty() {
            return Err(src.error(&self.values, format!("{at}.values"), "needs at least one value", None));
        }
        if self.values.value.len() > MAX_OVER {
            return Err(src.error(
                &self.values,
                format!("{at}.values"),
                format!("has {} values; at most {MAX_OVER} are allowed", self.values.value.len()),
                Some("for a large design, use `kind: study` (grid or Monte Carlo, shardable)".into()),
            ));
        }
        for &v in &self.values.value {
            let mut g = gear.clone();
            if let Err(msg) = g.set(&self.path.value, v) {
                let at_value =
                    if msg.contains("not a parameter") { (&self.path, "path") } else { (&self.path, "values") };
                return Err(src.error(at_value.0, format!("{at}.{}", at_value.1), msg, None));
            }
            if let Err(msg) = crate::input::validate_params(&g) {
                return Err(src.error(
                    &self.values,
                    format!("{at}.values"),
                    format!("value {v} is not allowed: {msg}"),
                    None,
                ));
            }
        }
        Ok((self.path.value.clone(), self.values.value.clone()))
    }
}

/// One analysis as written.
pub struct AnalysisSpec {
    /// Its id.
    pub id: S<String>,
    /// Its kind.
    pub kind: S<String>,
    /// `over`, if given.
    pub over: Option<OverSpec>,
    /// `expect`, if given.
    pub expect: Option<crate::expect::ExpectSpec>,
    /// `stage`: on a train, the planetary stage a single-stage kind runs on.
    pub stage: Option<S<String>>,
    /// The kind's own parameters, already deserialized; `None` for an unknown kind (reported by `check`
    /// at the kind's position).
    pub params: Option<Box<dyn Analysis>>,
}

impl fmt::Debug for AnalysisSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("AnalysisSpec").field("id", &self.id.value).field("kind", &self.kind.value).finish()
    }
}

impl schemars::JsonSchema for AnalysisSpec {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Analysis".into()
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        let over = g.subschema_for::<OverSpec>();
        let expect = schemars::json_schema!({
            "description": "Values the results must reproduce: selector (e.g. `modes[0..6].frequency_hz`, `modes[type=rotational].frequency_hz`) → expected value or list; `rel_tol` (default 1e-3) and `abs_tol` (default 1e-9) apply to all; a value may also be {value, rel_tol, abs_tol}",
            "type": "object",
            "properties": {"rel_tol": {"type": "number", "minimum": 0}, "abs_tol": {"type": "number", "minimum": 0}},
            "additionalProperties": {"oneOf": [
                {"type": ["number", "string", "boolean"]},
                {"type": "array", "items": {"type": ["number", "string", "boolean"]}},
                {"type": "object", "required": ["value"], "additionalProperties": false,
                 "properties": {"value": {}, "rel_tol": {"type": "number", "minimum": 0}, "abs_tol": {"type": "number", "minimum": 0}}}
            ]}
        });
        let variants: Vec<serde_json::Value> = analysis::kind_schemas(g)
            .into_iter()
            .map(|(name, s)| {
                let mut v = s.to_value();
                if let Some(o) = v.as_object_mut() {
                    let props = o.entry("properties").or_insert_with(|| serde_json::json!({}));
                    if let Some(p) = props.as_object_mut() {
                        p.insert("kind".into(), serde_json::json!({"const": name}));
                        p.insert("id".into(), serde_json::json!({"type": "string", "description": "A short unique id; the report's section name"}));
                        p.insert("over".into(), over.clone().to_value());
                        p.insert("expect".into(), expect.clone().to_value());
                        p.insert("stage".into(), serde_json::json!({"type": "string", "description": "On a train: the id of the planetary stage this single-stage kind runs on, alone, the rest of the train held (each shaft to it a torsional support); its speeds are that stage's carrier speeds"}));
                    }
                    let req = o.entry("required").or_insert_with(|| serde_json::json!([]));
                    if let Some(r) = req.as_array_mut() {
                        r.insert(0, serde_json::json!("kind"));
                        r.insert(0, serde_json::json!("id"));
                    }
                    o.insert("title".into(), serde_json::json!(format!("kind: {name}")));
                }
                v
            })
            .collect();
        let kinds: Vec<&str> = analysis::KIND_NAMES.to_vec();
        schemars::json_schema!({
            "type": "object",
            "required": ["id", "kind"],
            "properties": {"kind": {"enum": kinds}},
            "oneOf": variants
        })
    }
}

/// Keys every analysis accepts, whatever its kind.
const COMMON: &[&str] = &["id", "kind", "over", "expect", "stage"];

#[derive(Default)]
struct Common {
    id: Option<S<String>>,
    over: Option<OverSpec>,
    expect: Option<crate::expect::ExpectSpec>,
    stage: Option<S<String>>,
}

impl Common {
    fn take<'de, A: MapAccess<'de>>(&mut self, key: &str, map: &mut A) -> Result<bool, A::Error> {
        match key {
            "id" if self.id.is_none() => self.id = Some(map.next_value()?),
            "over" if self.over.is_none() => self.over = Some(map.next_value()?),
            "expect" if self.expect.is_none() => self.expect = Some(map.next_value()?),
            "stage" if self.stage.is_none() => self.stage = Some(map.next_value()?),
            "id" | "over" | "expect" | "stage" => return Err(de::Error::custom(format!("duplicate field `{key}`"))),
            _ => return Ok(false),
        }
        Ok(true)
    }
}

impl<'de> Deserialize<'de> for AnalysisSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        d.deserialize_map(ItemVisitor)
    }
}

struct ItemVisitor;

impl<'de> Visitor<'de> for ItemVisitor {
    type Value = AnalysisSpec;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("an analysis: a map with `id` and `kind`")
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<AnalysisSpec, A::Error> {
        let mut common = Common::default();
        loop {
            let Some(key) = map.next_key::<String>()? else {
                return Err(de::Error::custom(format!(
                    "missing field `kind`; kinds: {}",
                    analysis::KIND_NAMES.join(", ")
                )));
            };
            if key == "kind" {
                let kind: S<String> = map.next_value()?;
                let params = if analysis::KIND_NAMES.contains(&kind.value.as_str()) {
                    Some(analysis::deserialize_kind(&kind.value, Rest { map: &mut map, common: &mut common })?)
                } else {
                    while map.next_entry::<de::IgnoredAny, de::IgnoredAny>()?.is_some() {}
                    None
                };
                let id = common.id.take().ok_or_else(|| de::Error::missing_field("id"))?;
                return Ok(AnalysisSpec {
                    id,
                    kind,
                    over: common.over.take(),
                    expect: common.expect.take(),
                    stage: common.stage.take(),
                    params,
                });
            }
            if !common.take(&key, &mut map)? {
                return Err(de::Error::custom(format!(
                    "`kind` must come before `{key}` (only {} may stand before it)",
                    COMMON.iter().filter(|k| **k != "kind").map(|k| format!("`{k}`")).collect::<Vec<_>>().join(", ")
                )));
            }
        }
    }
}

/// The rest of an analysis map after `kind`, with the common keys filtered out.
struct Rest<'a, A> {
    map: &'a mut A,
    common: &'a mut Common,
}

impl<'de, A: MapAccess<'de>> MapAccess<'de> for Rest<'_, A> {
    type Error = A::Error;
    fn next_key_seed<K: DeserializeSeed<'de>>(&mut self, seed: K) -> Result<Option<K::Value>, A::Error> {
        loop {
            let Some(key) = self.map.next_key::<String>()? else {
                return Ok(None);
            };
            if key == "kind" {
                return Err(de::Error::duplicate_field("kind"));
            }
            if !self.common.take(&key, self.map)? {
                let d: de::value::StringDeserializer<A::Error> = key.into_deserializer();
                return seed.deserialize(d).map(Some);
            }
        }
    }
    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, A::Error> {
        self.map.next_value_seed(seed)
    }
}
