//! The results schema: `gearlab schema --results` is current in `schema/`, and every golden results.json
//! validates against it. The validator here covers the draft-07 keywords the schema uses (`$ref`, `type`,
//! `properties`, `required`, `additionalProperties`, `items`, `minItems`/`maxItems`, `enum`, `const`,
//! `oneOf`/`anyOf`/`allOf`, `minimum`/`maximum`, `pattern` by prefix class); `.ci/run` also validates
//! with Python's jsonschema as an independent implementation.

use serde_json::Value;
use std::process::Command;

fn gearlab(args: &[&str]) -> String {
    let o = Command::new(env!("CARGO_BIN_EXE_gearlab")).args(args).output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8(o.stdout).unwrap()
}

fn resolve<'a>(root: &'a Value, s: &'a Value) -> &'a Value {
    match s.get("$ref").and_then(Value::as_str) {
        Some(r) => {
            let name = r.strip_prefix("#/definitions/").unwrap_or_else(|| panic!("unsupported $ref {r}"));
            resolve(root, &root["definitions"][name])
        }
        None => s,
    }
}

fn type_ok(t: &str, v: &Value) -> bool {
    match t {
        "object" => v.is_object(),
        "array" => v.is_array(),
        "string" => v.is_string(),
        "boolean" => v.is_boolean(),
        "null" => v.is_null(),
        "number" => v.is_number(),
        "integer" => v.as_f64().is_some_and(|x| x.fract() == 0.0),
        other => panic!("unsupported type {other}"),
    }
}

/// The errors of `v` against schema `s` (empty: valid).
fn validate(root: &Value, s: &Value, v: &Value, at: &str, errors: &mut Vec<String>) {
    let s = resolve(root, s);
    if s == &Value::Bool(true) {
        return;
    }
    if s == &Value::Bool(false) {
        errors.push(format!("{at}: not allowed"));
        return;
    }
    match s.get("type") {
        Some(Value::String(t)) if !type_ok(t, v) => return errors.push(format!("{at}: not of type {t}: {v}")),
        Some(Value::Array(ts)) if !ts.iter().any(|t| type_ok(t.as_str().unwrap(), v)) => {
            return errors.push(format!("{at}: not of types {ts:?}"))
        }
        _ => {}
    }
    if let Some(c) = s.get("const") {
        if c != v {
            errors.push(format!("{at}: {v} is not {c}"));
        }
    }
    if let Some(Value::Array(e)) = s.get("enum") {
        if !e.contains(v) {
            errors.push(format!("{at}: {v} is not one of {e:?}"));
        }
    }
    if let (Some(min), Some(x)) = (s.get("minimum").and_then(Value::as_f64), v.as_f64()) {
        if x < min {
            errors.push(format!("{at}: {x} < {min}"));
        }
    }
    if let (Some(max), Some(x)) = (s.get("maximum").and_then(Value::as_f64), v.as_f64()) {
        if x > max {
            errors.push(format!("{at}: {x} > {max}"));
        }
    }
    if let (Some(Value::String(p)), Some(text)) = (s.get("pattern"), v.as_str()) {
        // The one pattern the schema uses: a SHA-256 in hex.
        assert_eq!(p, "^[0-9a-f]{64}$", "unsupported pattern");
        if !(text.len() == 64 && text.chars().all(|c| c.is_ascii_hexdigit() && !c.is_ascii_uppercase())) {
            errors.push(format!("{at}: {text} does not match {p}"));
        }
    }
    if let Some(Value::Array(all)) = s.get("allOf") {
        for x in all {
            validate(root, x, v, at, errors);
        }
    }
    for (key, exactly_one) in [("oneOf", true), ("anyOf", false)] {
        if let Some(Value::Array(alts)) = s.get(key) {
            let results: Vec<Vec<String>> = alts
                .iter()
                .map(|x| {
                    let mut e = Vec::new();
                    validate(root, x, v, at, &mut e);
                    e
                })
                .collect();
            let ok = results.iter().filter(|e| e.is_empty()).count();
            if ok == 0 || (exactly_one && ok > 1) {
                let closest = results.iter().min_by_key(|e| e.len()).cloned().unwrap_or_default();
                errors.push(format!("{at}: {ok} of the {key} alternatives match (closest: {})", closest.join("; ")));
            }
        }
    }
    if let Some(o) = v.as_object() {
        let props = s.get("properties").and_then(Value::as_object);
        for r in s.get("required").and_then(Value::as_array).into_iter().flatten() {
            let r = r.as_str().unwrap();
            if !o.contains_key(r) {
                errors.push(format!("{at}: `{r}` is missing"));
            }
        }
        for (k, x) in o {
            match props.and_then(|p| p.get(k)) {
                Some(ps) => validate(root, ps, x, &format!("{at}.{k}"), errors),
                None => match s.get("additionalProperties") {
                    Some(Value::Bool(false)) => errors.push(format!("{at}: `{k}` is not allowed")),
                    Some(ap) => validate(root, ap, x, &format!("{at}.{k}"), errors),
                    None => {}
                },
            }
        }
    }
    if let Some(a) = v.as_array() {
        if let Some(n) = s.get("minItems").and_then(Value::as_u64) {
            if (a.len() as u64) < n {
                errors.push(format!("{at}: fewer than {n} items"));
            }
        }
        if let Some(n) = s.get("maxItems").and_then(Value::as_u64) {
            if (a.len() as u64) > n {
                errors.push(format!("{at}: more than {n} items"));
            }
        }
        match s.get("items") {
            Some(Value::Array(each)) => {
                for (i, (x, si)) in a.iter().zip(each).enumerate() {
                    validate(root, si, x, &format!("{at}[{i}]"), errors);
                }
            }
            Some(item) => {
                for (i, x) in a.iter().enumerate() {
                    validate(root, item, x, &format!("{at}[{i}]"), errors);
                }
            }
            None => {}
        }
    }
}

fn errors_of(schema: &Value, v: &Value) -> Vec<String> {
    let mut e = Vec::new();
    validate(schema, schema, v, "", &mut e);
    e
}

#[test]
fn the_committed_results_schema_is_current() {
    let out = gearlab(&["schema", "--results"]);
    let committed = std::fs::read_to_string("schema/gearlab.results.schema.json").unwrap();
    assert_eq!(
        out.trim_end(),
        committed.trim_end(),
        "schema/gearlab.results.schema.json is stale: `cargo run --release -- schema --results > schema/gearlab.results.schema.json`"
    );
    let s: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(s["$schema"], "http://json-schema.org/draft-07/schema#");
    let kinds: Vec<&str> = s["properties"]["analyses"]["items"]["oneOf"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(|v| v["properties"]["kind"]["const"].as_str())
        .collect();
    assert_eq!(kinds.len(), gearlab::analysis::KIND_NAMES.len(), "one variant per kind");
}

#[test]
fn every_golden_results_json_validates_against_the_results_schema() {
    let schema: Value = serde_json::from_str(&gearlab(&["schema", "--results"])).unwrap();
    let mut checked = 0;
    let mut kinds = std::collections::BTreeSet::new();
    for entry in std::fs::read_dir("reports").unwrap() {
        let path = entry.unwrap().path().join("results.json");
        let Ok(text) = std::fs::read_to_string(&path) else { continue };
        let v: Value = serde_json::from_str(&text).unwrap();
        for a in v["analyses"].as_array().unwrap() {
            kinds.insert(a["kind"].as_str().unwrap().to_string());
        }
        let e = errors_of(&schema, &v);
        assert!(e.is_empty(), "{}: {}", path.display(), e[..e.len().min(5)].join("\n"));
        checked += 1;
    }
    assert!(checked >= 18, "only {checked} golden reports");
    assert_eq!(kinds.len(), gearlab::analysis::KIND_NAMES.len(), "the golden reports cover every kind: {kinds:?}");
}

#[test]
fn the_schema_rejects_a_wrong_type_an_unknown_field_and_a_wrong_kind() {
    let schema: Value = serde_json::from_str(&gearlab(&["schema", "--results"])).unwrap();
    let good: Value = serde_json::from_str(&std::fs::read_to_string("reports/test-rig/results.json").unwrap()).unwrap();
    assert!(errors_of(&schema, &good).is_empty());
    let mut bad = good.clone();
    bad["analyses"][0]["modes"][0]["frequency_hz"] = Value::String("34.7".into());
    assert!(!errors_of(&schema, &bad).is_empty(), "a string frequency passed");
    let mut bad = good.clone();
    bad["analyses"][0]["mdoes"] = Value::from(1);
    assert!(!errors_of(&schema, &bad).is_empty(), "an unknown field passed");
    let mut bad = good.clone();
    bad["analyses"][0]["kind"] = Value::String("campbell".into());
    assert!(!errors_of(&schema, &bad).is_empty(), "a modal result passed as a Campbell one");
    let mut bad = good;
    bad["analyses"][0]["modes"][0]["frequency_hz"] = Value::Null;
    assert!(errors_of(&schema, &bad).is_empty(), "a missing (non-finite) frequency is null and allowed");
}

/// A failed analysis's `failure` is one of the schema's kinds, for every kind of error the core has (the
/// Python package maps the same words to its exception classes).
#[test]
fn every_kind_of_error_is_a_failure_the_schema_names() {
    use gearlab::error::Error;
    let schema = gearlab::analysis::results_schema();
    let failed = schema["properties"]["analyses"]["items"]["oneOf"]
        .as_array()
        .unwrap()
        .iter()
        .find(|v| v["properties"].get("failure").is_some())
        .expect("a variant for a failed analysis");
    let kinds: Vec<&str> =
        failed["properties"]["failure"]["enum"].as_array().unwrap().iter().map(|k| k.as_str().unwrap()).collect();
    let inner = || Box::new(Error::Diverged("x".into()));
    let all = [
        Error::not_converged("eigensolver", Some(10), "x"),
        Error::singular("mass matrix", "x"),
        Error::NoStablePole { band_hz: [1.0, 2.0], max_order: 40, message: "x".into() },
        Error::Diverged("x".into()),
        Error::InsufficientData("x".into()),
        Error::Unsupported("x".into()),
        Error::Parameter("x".into()),
        Error::Internal("x".into()),
        Error::Usage("x".into()),
        Error::Template("x".into()),
        Error::Io { path: "f".into(), what: "reading", source: std::io::Error::other("x") },
        Error::At { place: "case 3".into(), source: inner() },
    ];
    for e in &all {
        assert!(kinds.contains(&e.kind()), "`{}` is not in the schema's failure kinds {kinds:?}", e.kind());
    }
    // A place wraps the message and keeps the kind of the error there.
    let at = Error::Diverged("the response grew".into()).at("case 3 (gear.sun.mass = 0.4)");
    assert_eq!(at.kind(), "diverged");
    assert_eq!(at.to_string(), "case 3 (gear.sun.mass = 0.4): the response grew");
}
