//! The JSON Schema of results.json, generated from every kind's typed result.

use super::{result_schemas, KIND_NAMES};

/// The JSON Schema (draft-07) of results.json, generated from every kind's typed result: the top-level
/// object, and one variant per kind for the analyses (its result's fields with `id`, `kind` and
/// `expectations`), or an analysis that failed (`id`, `kind`, `error`). Every object is closed
/// (`additionalProperties: false`) except the maps keyed by name (channels, grid values).
pub fn results_schema() -> serde_json::Value {
    use serde_json::{json, Value};
    let mut g = schemars::generate::SchemaSettings::draft07().into_generator();
    let expectation = json!({
        "type": "object",
        "description": "One `expect:` selector and what it found",
        "required": ["selector", "expected", "got", "rel_tol", "abs_tol", "pass"],
        "properties": {
            "selector": {"type": "string"},
            "expected": {"type": "array"},
            "got": {"type": "array"},
            "rel_tol": {"type": "number"},
            "abs_tol": {"type": "number"},
            "pass": {"type": "boolean"}
        }
    });
    let expectations = json!({"type": "array", "items": expectation});
    let mut variants: Vec<Value> = result_schemas(&mut g)
        .into_iter()
        .map(|(name, s)| {
            let mut v = s.to_value();
            if let Some(o) = v.as_object_mut() {
                let props = o.entry("properties").or_insert_with(|| json!({}));
                if let Some(p) = props.as_object_mut() {
                    let mut with = serde_json::Map::new();
                    with.insert("id".into(), json!({"type": "string", "description": "The analysis's id"}));
                    with.insert("kind".into(), json!({"const": name}));
                    with.extend(std::mem::take(p));
                    with.insert("expectations".into(), expectations.clone());
                    *p = with;
                }
                let req = o.entry("required").or_insert_with(|| json!([]));
                if let Some(r) = req.as_array_mut() {
                    r.insert(0, json!("kind"));
                    r.insert(0, json!("id"));
                }
                o.insert("title".into(), json!(format!("kind: {name}")));
            }
            v
        })
        .collect();
    variants.push(json!({
        "title": "an analysis that failed",
        "type": "object",
        "required": ["id", "kind", "error", "failure"],
        "properties": {
            "id": {"type": "string"},
            "kind": {"enum": *KIND_NAMES},
            "error": {"type": "string", "description": "Why it failed (the other analyses still ran)"},
            "failure": {
                "enum": crate::error::Error::FAILURE_KINDS,
                "description": "What kind of error it was (the Python package's exception class)"
            },
            "expectations": expectations
        }
    }));
    let mut schema = json!({
        "$schema": "http://json-schema.org/draft-07/schema#",
        "title": "gearlab results",
        "description": "results.json of a gearlab report: every number the report shows",
        "type": "object",
        "required": ["gearlab_version", "title", "spec", "spec_sha256", "analyses"],
        "properties": {
            "gearlab_version": {"type": "string"},
            "title": {"type": "string"},
            "spec": {"type": "string", "description": "The spec's file name"},
            "spec_sha256": {"type": "string", "pattern": "^[0-9a-f]{64}$"},
            "expectations": {
                "type": "object",
                "required": ["passed", "total"],
                "properties": {"passed": {"type": "integer", "minimum": 0}, "total": {"type": "integer", "minimum": 0}}
            },
            "analyses": {"type": "array", "items": {"oneOf": variants}}
        }
    });
    let defs: serde_json::Map<String, Value> = g.take_definitions(true).into_iter().collect();
    if !defs.is_empty() {
        schema["definitions"] = Value::Object(defs);
    }
    close_objects(&mut schema);
    schema
}

/// Sets `additionalProperties: false` on every object schema that lists its properties and says nothing
/// about others (schemars leaves them open).
fn close_objects(v: &mut serde_json::Value) {
    use serde_json::Value;
    match v {
        Value::Object(o) => {
            if o.contains_key("properties") && !o.contains_key("additionalProperties") {
                o.insert("additionalProperties".into(), Value::Bool(false));
            }
            for (_, x) in o.iter_mut() {
                close_objects(x);
            }
        }
        Value::Array(a) => a.iter_mut().for_each(close_objects),
        _ => {}
    }
}

/// The results schema (built once) and, for a kind, its variant: the object schema of one analysis of that
/// kind in results.json; `$ref`s point into the schema's `definitions`.
pub fn result_schema_of(kind: &str) -> Option<(&'static serde_json::Value, &'static serde_json::Value)> {
    static SCHEMA: std::sync::OnceLock<serde_json::Value> = std::sync::OnceLock::new();
    let root = SCHEMA.get_or_init(results_schema);
    let variant = root["properties"]["analyses"]["items"]["oneOf"]
        .as_array()?
        .iter()
        .find(|v| v["properties"]["kind"]["const"].as_str() == Some(kind))?;
    Some((root, variant))
}
