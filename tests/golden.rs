//! Golden reports: every shipped spec is regenerated and its results.json compared number by number with
//! the checked-in `reports/<name>/results.json`. After an intended change, refresh them with
//! `cargo run --release -- publish` and review the diff.

use serde_json::Value;
use std::path::Path;

/// Relative tolerance on every number (plus an absolute floor for values that are zero up to rounding).
const REL: f64 = 1e-7;
const ABS: f64 = 1e-9;

/// Relative tolerance inside an operating point whose response the report marks as not periodic
/// (`period_cycles: null`, separating teeth in `mesh_forces`): a chaotic response amplifies rounding, so its
/// peaks are statistics of the record that differ from one floating-point path (CPU, SIMD width) to another.
const REL_APERIODIC: f64 = 0.5;

fn compare(path: &str, got: &Value, want: &Value, errors: &mut Vec<String>) {
    compare_with(path, got, want, REL, errors)
}

fn compare_with(path: &str, got: &Value, want: &Value, rel: f64, errors: &mut Vec<String>) {
    match (got, want) {
        (Value::Number(a), Value::Number(b)) => {
            let (a, b) = (a.as_f64().unwrap(), b.as_f64().unwrap());
            if (a - b).abs() > rel * a.abs().max(b.abs()) + ABS {
                errors.push(format!("{path}: {a} != {b}"));
            }
        }
        (Value::Array(a), Value::Array(b)) => {
            if a.len() != b.len() {
                errors.push(format!("{path}: length {} != {}", a.len(), b.len()));
            } else {
                for (i, (x, y)) in a.iter().zip(b).enumerate() {
                    compare_with(&format!("{path}[{i}]"), x, y, rel, errors);
                }
            }
        }
        (Value::Object(a), Value::Object(b)) => {
            let (ka, kb): (Vec<_>, Vec<_>) = (a.keys().collect(), b.keys().collect());
            if ka != kb {
                errors.push(format!("{path}: keys {ka:?} != {kb:?}"));
            } else {
                let aperiodic = b.get("period_cycles").is_some_and(Value::is_null);
                let rel = if aperiodic { REL_APERIODIC } else { rel };
                for k in ka {
                    if aperiodic && k == "period_cycles" {
                        continue;
                    }
                    compare_with(&format!("{path}.{k}"), &a[k], &b[k], rel, errors);
                }
            }
        }
        (a, b) if a == b => {}
        (a, b) => errors.push(format!("{path}: {a} != {b}")),
    }
}

#[test]
fn every_shipped_spec_reproduces_its_golden_report() {
    let specs = gearlab::specs_in(Path::new("specs")).unwrap();
    assert!(specs.len() >= 4, "the shipped specs are missing");
    let tmp = tempfile::tempdir().unwrap();
    let mut failures = Vec::new();
    for spec in specs {
        let name = spec.file_stem().unwrap().to_string_lossy().to_string();
        let out = tmp.path().join(&name);
        let summary = gearlab::run(&spec, Some(&out)).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(summary.failed, 0, "{name}: an analysis failed");
        let got: Value = serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
        let golden = Path::new("reports").join(&name).join("results.json");
        let want: Value = match std::fs::read_to_string(&golden) {
            Ok(s) => serde_json::from_str(&s).unwrap(),
            Err(_) => panic!("{} is missing; run `cargo run --release -- publish`", golden.display()),
        };
        let mut errors = Vec::new();
        compare(&name, &got, &want, &mut errors);
        if !errors.is_empty() {
            failures.push(format!(
                "{name}: {} differences, first: {}",
                errors.len(),
                errors[..errors.len().min(5)].join("; ")
            ));
        }
        let html = std::fs::read_to_string(out.join("index.html")).unwrap();
        assert!(!html.contains("NaN") && !html.contains("inf<"), "{name}: a non-finite number reached the report");
        assert!(!html.contains("<script"), "{name}: the report must not need scripts");
        for link in ["src=\"http", "href=\"http", "url(http"] {
            assert!(!html.contains(link), "{name}: the report is not self-contained ({link})");
        }
        assert!(html.contains("<svg"), "{name}: no figures");
    }
    assert!(
        failures.is_empty(),
        "golden reports differ (refresh with `cargo run --release -- publish` if intended):\n{}",
        failures.join("\n")
    );
}

#[test]
fn the_comparison_catches_a_changed_number() {
    let a: Value = serde_json::json!({"modes": [{"frequency_hz": 743.2}]});
    let b: Value = serde_json::json!({"modes": [{"frequency_hz": 743.3}]});
    let mut e = Vec::new();
    compare("x", &a, &b, &mut e);
    assert_eq!(e.len(), 1);
    let mut e = Vec::new();
    compare("x", &a, &a, &mut e);
    assert!(e.is_empty());
}

#[test]
fn an_aperiodic_point_is_compared_loosely_and_only_there() {
    // A point marked not periodic tolerates its record's scatter; a periodic one next to it does not.
    let want: Value =
        serde_json::json!({"points": [{"period_cycles": null, "peak": 10.0}, {"period_cycles": 1, "peak": 10.0}]});
    let got: Value =
        serde_json::json!({"points": [{"period_cycles": 2, "peak": 12.0}, {"period_cycles": 1, "peak": 10.0}]});
    let mut e = Vec::new();
    compare("x", &got, &want, &mut e);
    assert!(e.is_empty(), "{e:?}");
    let got: Value =
        serde_json::json!({"points": [{"period_cycles": null, "peak": 10.0}, {"period_cycles": null, "peak": 10.001}]});
    let mut e = Vec::new();
    compare("x", &got, &want, &mut e);
    assert_eq!(e.len(), 2, "{e:?}");
}
