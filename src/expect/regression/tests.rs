use super::*;
use serde_json::json;

fn results(analyses: Value) -> Value {
    json!({"gearlab_version": "0.1.0", "title": "T", "spec_sha256": "x", "analyses": analyses})
}

fn modal(f: &[f64]) -> Value {
    json!([{"id": "modal", "kind": "modal", "modes": f.iter().map(|x| json!({"frequency_hz": x, "type": "planet"})).collect::<Vec<_>>(),
            "campbell": {"speeds_rpm": [0.0, 100.0, 200.0], "frequency_hz": f}}])
}

#[test]
fn equal_results_have_no_difference_and_every_number_is_counted() {
    let g = results(modal(&[0.0, 1476.0, 1930.0]));
    let c = compare(&g, &g, &Regression::default());
    assert!(c.differences.is_empty(), "{:?}", c.differences);
    assert_eq!(c.numbers, 3 + 3 + 3);
}

#[test]
fn a_moved_frequency_is_named_with_golden_new_and_relative_change() {
    let g = results(modal(&[0.0, 1476.0, 1930.0]));
    let n = results(modal(&[0.0, 1476.0 * 1.01, 1930.0]));
    let c = compare(&g, &n, &Regression::default());
    let lines: Vec<String> = c.differences.iter().map(Difference::line).collect();
    assert_eq!(c.differences.len(), 2, "{lines:?}");
    let d = &c.differences[0];
    assert_eq!(
        (d.analysis.as_deref(), d.path.as_str(), d.change),
        (Some("modal"), "modes[1].frequency_hz", Change::Moved)
    );
    assert!((d.rel.unwrap() - 0.01).abs() < 1e-12);
    // A list of numbers gives one line: how many moved and the element that moved most.
    let d = &c.differences[1];
    assert_eq!((d.path.as_str(), d.moved, d.of, d.index), ("campbell.frequency_hz", 1, 3, Some(1)));
    assert_eq!(lines[1], "campbell.frequency_hz: 1 of 3 moved, most [1]: 1476 → 1490.76 (+1.000 %)");
}

#[test]
fn tolerances_are_relative_with_a_floor_in_each_quantitys_own_scale() {
    // 1e-8 relative holds at the default 1e-7; 1e-6 does not.
    let g = results(modal(&[0.0, 1476.0, 1930.0]));
    let hold = results(modal(&[0.0, 1476.0 * (1.0 + 1e-8), 1930.0]));
    assert!(compare(&g, &hold, &Regression::default()).differences.is_empty());
    let moved = results(modal(&[0.0, 1476.0 * (1.0 + 1e-6), 1930.0]));
    assert!(!compare(&g, &moved, &Regression::default()).differences.is_empty());
    let loose = Regression { rtol: 1e-5, ..Default::default() };
    assert!(compare(&g, &moved, &loose).differences.is_empty());
    // A rigid-body frequency of 1e-9 Hz (zero up to rounding) beside 1930 Hz holds.
    let noise = results(modal(&[1e-9, 1476.0, 1930.0]));
    assert!(compare(&g, &noise, &Regression::default()).differences.is_empty());
    // Displacements of 1e-9 m are compared in metres at their own size: a 1 % change is seen, although
    // it is far below any fixed absolute floor such as 1e-9.
    let amp = |a: f64| {
        results(
            json!([{"id": "f", "kind": "forced_response", "steady_state": [{"amplitude_m": a}, {"amplitude_m": 3e-9}]}]),
        )
    };
    let c = compare(&amp(1.7e-9), &amp(1.7e-9 * 1.01), &Regression::default());
    assert_eq!(c.differences.len(), 1);
    assert_eq!(c.differences[0].path, "steady_state[0].amplitude_m");
    assert!(compare(&amp(1.7e-9), &amp(1.7e-9 * (1.0 + 1e-9)), &Regression::default()).differences.is_empty());
}

#[test]
fn text_shape_and_presence_are_differences() {
    let g = results(modal(&[0.0, 1476.0, 1930.0]));
    let mut n = g.clone();
    n["analyses"][0]["modes"][1]["type"] = json!("rotational");
    n["analyses"][0]["campbell"]["speeds_rpm"] = json!([0.0, 100.0]);
    n["analyses"][0]["modes"][0].as_object_mut().unwrap().remove("type");
    n["analyses"][0]["solver"] = json!("symmetric");
    n["analyses"].as_array_mut().unwrap().push(json!({"id": "extra", "kind": "campbell"}));
    n["title"] = json!("U");
    let c = compare(&g, &n, &Regression::default());
    let got: Vec<(Option<&str>, &str, Change)> =
        c.differences.iter().map(|d| (d.analysis.as_deref(), d.path.as_str(), d.change)).collect();
    assert_eq!(
        got,
        vec![
            (None, "title", Change::Changed),
            (Some("modal"), "modes[0].type", Change::Missing),
            (Some("modal"), "modes[1].type", Change::Changed),
            (Some("modal"), "campbell.speeds_rpm", Change::Shape),
            (Some("modal"), "solver", Change::Added),
            (Some("extra"), "", Change::Added),
        ]
    );
    // An analysis the new run lacks.
    let c = compare(&n, &g, &Regression::default());
    assert!(c.differences.iter().any(|d| d.analysis.as_deref() == Some("extra") && d.change == Change::Missing));
    // The provenance fields never count.
    let mut v = g.clone();
    v["spec_sha256"] = json!("other");
    assert!(compare(&g, &v, &Regression::default()).differences.is_empty());
}

#[test]
fn golden_results_of_another_version_are_compared_where_the_paths_exist() {
    let g = results(modal(&[0.0, 1476.0, 1930.0]));
    let mut n = results(modal(&[0.0, 1476.0, 1931.0]));
    n["gearlab_version"] = json!("0.2.0");
    n["analyses"][0]["solver"] = json!("symmetric");
    let c = compare(&g, &n, &Regression::default());
    assert_eq!(c.schema, vec!["modal.solver: new in this version".to_string()]);
    assert_eq!(c.differences.len(), 2, "the moved frequency still counts: {:?}", c.differences);
    assert_eq!(c.golden_version, "0.1.0");
}

#[test]
fn an_aperiodic_operating_point_is_compared_loosely() {
    let op = |p: f64, period: Value| {
        results(json!([{"id": "m", "kind": "mesh_forces", "points": [{"peak_n": p, "period_cycles": period}]}]))
    };
    assert!(compare(&op(100.0, Value::Null), &op(130.0, Value::Null), &Regression::default()).differences.is_empty());
    assert_eq!(compare(&op(100.0, json!(1)), &op(130.0, json!(1)), &Regression::default()).differences.len(), 1);
}

fn source(text: &str) -> Source {
    Source { path: "s.yaml".into(), text: text.into() }
}

fn block(text: &str) -> (Source, RegressionSpec) {
    let src = source(text);
    let spec: RegressionSpec = serde_saphyr::from_str(text).unwrap();
    (src, spec)
}

#[test]
fn ignore_entries_leave_out_what_they_select() {
    let (src, spec) = block("ignore:\n  - 'modal.modes[*].type'\n  - 'modal.campbell'\n");
    let analyses = vec![("modal".to_string(), "modal".to_string())];
    // The kind's schema is consulted: `campbell` is no field of a modal result, so use a free-form check.
    let err = spec.check(&src, &analyses).unwrap_err().to_string();
    assert!(err.contains("regression.ignore[1]") && err.contains("campbell"), "{err}");
    let (src, spec) = block("ignore:\n  - 'modal.modes[*].type'\nrtol: 1e-3\n");
    let reg = spec.check(&src, &analyses).unwrap();
    assert_eq!((reg.rtol, reg.ignored()), (1e-3, vec!["modal.modes[*].type"]));
    let g = results(modal(&[0.0, 1476.0, 1930.0]));
    let mut n = g.clone();
    n["analyses"][0]["modes"][1]["type"] = json!("rotational");
    assert!(compare(&g, &n, &reg).differences.is_empty());
    // A whole analysis.
    let (src, spec) = block("ignore:\n  - 'modal'\n");
    let reg = spec.check(&src, &analyses).unwrap();
    n["analyses"][0]["modes"][1]["frequency_hz"] = json!(1.0);
    assert!(compare(&g, &n, &reg).differences.is_empty());
}

#[test]
fn bad_blocks_are_located_errors_naming_what_is_allowed() {
    let analyses = vec![("modal".to_string(), "modal".to_string())];
    for (text, want) in [
        ("ignore:\n  - 'modl.modes'\n", "ids: modal"),
        ("ignore:\n  - 'modal.modes[x]'\n", "is not an index"),
        ("ignore:\n  - 'modal.mdes'\n", "modes"),
        ("rtol: 2\n", "regression.rtol"),
        ("atol: -1\n", "regression.atol"),
    ] {
        let (src, spec) = block(text);
        let err = spec.check(&src, &analyses).unwrap_err().to_string();
        assert!(err.contains(want) && err.contains("s.yaml:"), "{text}: {err}");
    }
}

#[test]
fn what_is_not_gearlab_results_is_named() {
    assert!(not_results(&json!([1, 2])).unwrap().contains("not a JSON object"));
    assert!(not_results(&json!({"analyses": []})).unwrap().contains("gearlab_version"));
    assert!(not_results(&json!({"gearlab_version": "0.1.0", "analyses": [{"x": 1}]})).unwrap().contains("analyses"));
    assert_eq!(not_results(&results(modal(&[1.0]))), None);
}
