//! Golden reports: every shipped spec is regenerated and its results.json compared number by number with
//! the checked-in `reports/<name>/results.json`, by the comparison `gearlab test` makes
//! (`expect::regression`, tolerances and their tests there). After an intended change, refresh them with
//! `cargo run --release -- publish` and review the diff.

use serde_json::Value;
use std::path::Path;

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
        // The comparison `gearlab test` makes, with the spec's own `regression:` tolerances.
        let reg = gearlab::plan(&spec).unwrap().regression;
        let c = gearlab::expect::regression::compare(&want, &got, &reg);
        if !c.differences.is_empty() {
            let lines: Vec<String> = c.differences.iter().take(5).map(|d| d.line()).collect();
            failures.push(format!("{name}: {} differences, first: {}", c.differences.len(), lines.join("; ")));
        }
        let html = std::fs::read_to_string(out.join("index.html")).unwrap();
        assert!(!html.contains("NaN") && !html.contains("inf<"), "{name}: a non-finite number reached the report");
        // One inline script, the datatips (the report reads the same without it), and no network in it.
        assert_eq!(html.matches("<script").count(), 1, "{name}: scripts beyond the datatips");
        let script = html.split("<script>").nth(1).and_then(|s| s.split("</script>").next()).unwrap_or("");
        // (The SVG namespace is a name, not an address it loads.)
        let script = script.replace("\"http://www.w3.org/2000/svg\"", "");
        assert!(script.starts_with("\n/* gearlab datatips"), "{name}: the one script is the datatips");
        for net in ["fetch(", "XMLHttpRequest", "http:", "https:", "import(", "localStorage", "WebSocket", "eval("] {
            assert!(!script.contains(net), "{name}: the datatip script reaches for `{net}`");
        }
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
