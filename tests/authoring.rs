//! Authoring and publishing: `expect:` blocks and exit codes, `--json`, `gearlab new`, `gearlab schema`,
//! and the `publish` gallery.

use serde_json::Value;
use std::path::Path;
use std::process::Command;

fn gearlab(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_gearlab")).args(args).output().unwrap()
}

const GEAR: &str = "gear:
  planets: 3
  pressure_angle_deg: 24.6
  carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8}}
  ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8}, torsion: {k: 1.0e9}}
  sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8}}
  planet:  {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8}}
  mesh:    {sun_planet: {k: 5.0e8}, ring_planet: {k: 5.0e8}}
";

fn spec_with(dir: &Path, expect: &str) -> std::path::PathBuf {
    let p = dir.join("e.yaml");
    std::fs::write(
        &p,
        format!("title: expectations\n{GEAR}analyses:\n  - id: modes\n    kind: modal\n    expect:\n{expect}"),
    )
    .unwrap();
    p
}

#[test]
fn a_failed_expectation_is_reported_and_exits_4_unless_no_fail() {
    let t = tempfile::tempdir().unwrap();
    // Table 3-2, N = 3: rotational 1476 and 1930 Hz, translational pairs 743 and 1102 Hz; 1500 is wrong.
    let s = spec_with(
        t.path(),
        "      modes[type=rotational].frequency_hz[0..3]: [0, 1476, 1930]\n      modes[1..5].frequency_hz: [743, 743, 1102, 1500]\n      modes[1].type: translational\n      rel_tol: 0.0005\n",
    );
    let out = t.path().join("r");
    let o = gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(4), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("expectations 2/3"), "{err}");
    assert!(
        err.contains(
            "`modes` expectation `modes[1..5].frequency_hz` (line 15) failed: 1 of 4 outside the tolerance (element 3)"
        ),
        "{err}"
    );
    let r: Value = serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    assert_eq!(r["expectations"], serde_json::json!({"passed": 2, "total": 3}));
    let ex = r["analyses"][0]["expectations"].as_array().unwrap();
    assert_eq!(ex.iter().map(|e| e["pass"].as_bool().unwrap()).collect::<Vec<_>>(), vec![true, false, true]);
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(html.contains("Expectations:</strong> 2 of 3 pass — 1 FAILED"), "summary missing");
    assert!(html.contains("FAIL: 1 of 4 outside the tolerance"), "row missing");
    assert!(html.contains(&gearlab::spec_hash(&std::fs::read_to_string(&s).unwrap())), "spec hash missing");
    let o = gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--no-fail", "-q"]);
    assert_eq!(o.status.code(), Some(0));
    // A selector naming a field the kind's results do not have is a spec error (exit 2) before anything
    // runs, with the nearest field and the fields that exist; the report folder is left as it was.
    let before = std::fs::read_to_string(out.join("results.json")).unwrap();
    let s = spec_with(t.path(), "      mode[0].frequency_hz: 0\n");
    let o = gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("no field `mode` — did you mean `modes`? (fields: "), "{err}");
    assert_eq!(std::fs::read_to_string(out.join("results.json")).unwrap(), before);
    // One that fits the schema but selects nothing in this result still fails at the run (exit 4).
    let s = spec_with(t.path(), "      modes[40].frequency_hz: 0\n");
    let o = gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(4), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn json_prints_results_json_to_stdout() {
    let t = tempfile::tempdir().unwrap();
    let s = spec_with(t.path(), "      modes[0].frequency_hz: 0\n");
    let out = t.path().join("r");
    let o = gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "--json", "-q"]);
    assert!(o.status.success());
    let file = std::fs::read_to_string(out.join("results.json")).unwrap();
    assert_eq!(String::from_utf8(o.stdout).unwrap(), file);
}

#[test]
fn new_writes_a_commented_starter_that_runs_and_never_overwrites() {
    let t = tempfile::tempdir().unwrap();
    let name = t.path().join("my-first_gear");
    let o = gearlab(&["new", name.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let file = t.path().join("my-first_gear.yaml");
    let text = std::fs::read_to_string(&file).unwrap();
    assert!(text.starts_with("# yaml-language-server: $schema="));
    assert!(text.contains("title: my first gear\n"));
    assert!(text.lines().filter(|l| l.trim_start().starts_with('#')).count() >= 10, "not commented");
    // The schema its modeline names is beside it, the same as `gearlab schema` prints.
    let schema = std::fs::read_to_string(t.path().join("gearlab.schema.json")).unwrap();
    assert_eq!(schema, String::from_utf8(gearlab(&["schema"]).stdout).unwrap().trim_end());
    // It runs without a warning (no old spellings).
    let run = gearlab(&["run", file.to_str().unwrap(), "--out", t.path().join("r").to_str().unwrap(), "-q"]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    assert!(!String::from_utf8_lossy(&run.stderr).contains("warning"), "{}", String::from_utf8_lossy(&run.stderr));
    // Its pole map shows no growing pole: the default model has no spurious divergence, and it is damped.
    let r: Value = serde_json::from_str(&std::fs::read_to_string(t.path().join("r/results.json")).unwrap()).unwrap();
    let poles = r["analyses"].as_array().unwrap().iter().find(|a| a["kind"] == "pole_map").expect("a pole map");
    assert_eq!(poles["unstable"], serde_json::json!([]), "{}", poles["unstable"]);
    assert!(poles["stability"]["first_divergence_rpm"].is_null(), "{}", poles["stability"]);
    // A second spec in the folder leaves the schema there alone (it may be the user's).
    std::fs::write(t.path().join("gearlab.schema.json"), "{}").unwrap();
    assert!(gearlab(&["new", t.path().join("second").to_str().unwrap()]).status.success());
    assert_eq!(std::fs::read_to_string(t.path().join("gearlab.schema.json")).unwrap(), "{}");
    let again = gearlab(&["new", file.to_str().unwrap()]);
    assert_eq!(again.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&again.stderr).contains("exists"));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), text);
}

#[test]
fn the_schema_covers_every_kind_and_the_committed_copy_is_current() {
    let o = gearlab(&["schema"]);
    assert!(o.status.success());
    let text = String::from_utf8(o.stdout).unwrap();
    let s: Value = serde_json::from_str(&text).unwrap();
    assert_eq!(s["$schema"], "http://json-schema.org/draft-07/schema#");
    let defs = &s["definitions"];
    let analysis = &defs["Analysis"];
    let kinds: Vec<&str> = analysis["oneOf"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v["properties"]["kind"]["const"].as_str().unwrap())
        .collect();
    assert_eq!(kinds, *gearlab::analysis::KIND_NAMES);
    // Unknown keys are errors in editors too.
    assert_eq!(s["additionalProperties"], false);
    for v in analysis["oneOf"].as_array().unwrap() {
        assert_eq!(v["additionalProperties"], false, "{}", v["title"]);
        assert!(v["properties"]["expect"].is_object() && v["properties"]["id"].is_object());
    }
    let committed = std::fs::read_to_string("schema/gearlab.schema.json").unwrap();
    assert_eq!(
        committed, text,
        "schema/gearlab.schema.json is stale: `cargo run --release -- schema > schema/gearlab.schema.json`"
    );
}

#[test]
fn publish_writes_every_report_and_a_gallery_with_relative_links() {
    let t = tempfile::tempdir().unwrap();
    let specs = t.path().join("specs");
    std::fs::create_dir(&specs).unwrap();
    for s in ["test-rig", "lin-parker-two-planet"] {
        std::fs::copy(format!("specs/{s}.yaml"), specs.join(format!("{s}.yaml"))).unwrap();
    }
    let o = gearlab(&["publish", specs.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let gallery = std::fs::read_to_string(t.path().join("reports/index.html")).unwrap();
    // minijinja escapes `/` as `&#x2f;` in attributes; browsers decode it.
    let gallery = gallery.replace("&#x2f;", "/");
    let hrefs: Vec<&str> = gallery.split("href=\"").skip(1).map(|h| h.split('"').next().unwrap()).collect();
    assert_eq!(hrefs, vec!["./lin-parker-two-planet/index.html", "./test-rig/index.html"]);
    for h in hrefs {
        assert!(t.path().join("reports").join(h).is_file(), "{h}");
    }
    assert!(gallery.contains("Thesis Table 4-7"));
    assert!(gallery.contains("4/4 pass") && gallery.contains("2/2 pass"), "expectation status missing");
}

#[test]
fn the_shipped_gallery_is_current() {
    // reports/index.html is regenerated by `gearlab publish`; its rows follow the shipped specs.
    let g = std::fs::read_to_string("reports/index.html").unwrap().replace("&#x2f;", "/");
    for s in gearlab::specs_in(Path::new("specs")).unwrap() {
        let name = s.file_stem().unwrap().to_string_lossy().to_string();
        assert!(g.contains(&format!("href=\"./{name}/index.html\"")), "{name} missing from reports/index.html");
    }
    assert!(!g.contains("fail\">"), "a shipped report fails an expectation");
}

/// One operating-point vocabulary: the old list spelling `speed_rpm` of `campbell` is still read with a
/// warning at its line (exit 0), and a speed without `frame` means the rotating frame in every kind.
#[test]
fn an_old_spelling_warns_and_a_speed_implies_the_rotating_frame() {
    let t = tempfile::tempdir().unwrap();
    let p = t.path().join("old.yaml");
    std::fs::write(
        &p,
        format!(
            "title: old spelling\n{GEAR}analyses:\n  - id: map\n    kind: campbell\n    speed_rpm: {{from: 0, to: 1000, points: 3}}\n  - id: spin\n    kind: modal\n    speed_rpm: 500\n"
        ),
    )
    .unwrap();
    let o = gearlab(&["validate", p.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    let line = GEAR.lines().count() + 5;
    assert!(
        err.contains(&format!(
            "warning: {}:{line}:16: `analyses[0].speed_rpm`: `speed_rpm` is the old spelling of `speeds_rpm`",
            p.display()
        )),
        "{err}"
    );
    let out = t.path().join("r");
    let o = gearlab(&["run", p.to_str().unwrap(), "--out", out.to_str().unwrap(), "--json", "-q"]);
    assert_eq!(o.status.code(), Some(0), "{}", String::from_utf8_lossy(&o.stderr));
    let r: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(r["analyses"][0]["speeds_rpm"], serde_json::json!([0.0, 500.0, 1000.0]));
    assert_eq!(r["analyses"][1]["frame"], "rotating", "a speed without `frame` is the rotating frame");
    // The same spec in the current spelling gives the same numbers and no warning.
    std::fs::write(&p, std::fs::read_to_string(&p).unwrap().replace("    speed_rpm: {", "    speeds_rpm: {")).unwrap();
    let o = gearlab(&["validate", p.to_str().unwrap()]);
    assert!(!String::from_utf8_lossy(&o.stderr).contains("warning"));
}

/// Values that pass every check but whose size says a unit slipped get a located warning, and the run goes
/// on: a module written in metres, a carrier in grams as kilograms.
#[test]
fn implausible_sizes_are_warned_of_where_they_stand() {
    let t = tempfile::tempdir().unwrap();
    let spec = t.path().join("slip.yaml");
    std::fs::write(
        &spec,
        "title: slip\ngear:\n  planets: 3\n  pressure_angle_deg: 20\n  module_mm: 0.0015\n  carrier: {mass: 5430, inertia_r2: 6.29, bearing: {k: 1.0e8}}\n  ring: {mass: 2.35, inertia_r2: 3.0, bearing: {k: 1.0e8}, torsion: {k: 1.0e9}}\n  sun: {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8}}\n  planet: {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8}}\n  mesh: {sun_planet: {k: 5.0e8}, ring_planet: {k: 5.0e8}}\nanalyses:\n  - {id: m, kind: modal, frame: fixed}\n",
    )
    .unwrap();
    let o = gearlab(&["validate", spec.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("slip.yaml:5:14: `gear.module_mm`: a module of 0.0015 mm is outside any gear's"), "{e}");
    assert!(e.contains("slip.yaml:6:19: `gear.carrier.mass`: the carrier's 5430 kg is 13575× the sun's 0.4 kg"), "{e}");
    // Stiffnesses in N/mm: a mesh of 5e5 N/mm written 5e5, a planet pin of 38.2 N/mm written 38.2.
    let text = std::fs::read_to_string(&spec).unwrap();
    let text = text
        .replace("module_mm: 0.0015", "module_mm: 1.5")
        .replace("mass: 5430", "mass: 5.43")
        .replace("sun_planet: {k: 5.0e8}", "sun_planet: {k: 5.0e4}")
        .replace(
            "planet: {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8}}",
            "planet: {mass: 0.66, inertia_r2: 0.61, bearing: {k: 38.2}}",
        );
    std::fs::write(&spec, text).unwrap();
    let o = gearlab(&["validate", spec.to_str().unwrap()]);
    assert!(o.status.success());
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(e.contains("slip.yaml:10:26: `gear.mesh.sun_planet.k`: a mesh stiffness of 50000 N/m is far below"), "{e}");
    assert!(e.contains("50000 N/mm is written 5e7"), "{e}");
    assert!(e.contains("slip.yaml:9:55: `gear.planet.bearing.k`: a support stiffness of 38.2 N/m"), "{e}");
    assert_eq!(e.matches("warning").count(), 2, "{e}");
    // No shipped spec and not the starter has any.
    for s in std::fs::read_dir("specs").unwrap() {
        let s = s.unwrap().path();
        if s.extension().is_some_and(|e| e == "yaml") {
            let ok = gearlab(&["validate", s.to_str().unwrap()]);
            let e = String::from_utf8_lossy(&ok.stderr);
            assert!(
                !e.contains("far below") && !e.contains("outside any gear") && !e.contains("check the unit"),
                "{e}"
            );
        }
    }
}

/// The README's tutorial, run as written: its shell lines in order (with `gearlab` this build), its YAML
/// blocks written to the file their first line names (or appended where it says so), in an empty folder.
#[test]
fn the_readme_tutorial_runs_as_written() {
    let readme = std::fs::read_to_string("README.md").unwrap();
    let (a, b) = (readme.find("<!-- tutorial:start -->").unwrap(), readme.find("<!-- tutorial:end -->").unwrap());
    let tutorial = &readme[a..b];
    let t = tempfile::tempdir().unwrap();
    let (mut commands, mut files) = (0, 0);
    let mut last_stdout = String::new();
    for block in tutorial.split("```").skip(1).step_by(2) {
        let (lang, body) = block.split_once('\n').unwrap();
        // The blocks sit in a numbered list: three spaces of indentation belong to the list.
        let body: String = body.lines().map(|l| l.strip_prefix("   ").unwrap_or(l)).collect::<Vec<_>>().join("\n");
        match lang.trim() {
            "sh" => {
                for line in body.lines().map(str::trim).filter(|l| !l.is_empty()) {
                    let words: Vec<&str> = line.split_whitespace().collect();
                    assert_eq!(words[0], "gearlab", "{line}");
                    let o = Command::new(env!("CARGO_BIN_EXE_gearlab"))
                        .args(&words[1..])
                        .current_dir(t.path())
                        .output()
                        .unwrap();
                    assert!(o.status.success(), "`{line}`: {}", String::from_utf8_lossy(&o.stderr));
                    assert!(
                        !String::from_utf8_lossy(&o.stderr).contains("warning"),
                        "`{line}`: {}",
                        String::from_utf8_lossy(&o.stderr)
                    );
                    last_stdout =
                        format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
                    if words[1] == "run" {
                        let report = t.path().join(String::from_utf8_lossy(&o.stdout).trim());
                        assert!(report.ends_with("reports/my-gear/index.html") && report.is_file(), "{last_stdout}");
                    }
                    commands += 1;
                }
            }
            "yaml" => {
                let (first, rest) = body.split_once('\n').unwrap();
                let name = first.trim_start_matches('#').trim();
                if let Some(target) = name.strip_prefix("append to ") {
                    let mut text = std::fs::read_to_string(t.path().join(target)).unwrap();
                    text.push_str(rest);
                    text.push('\n');
                    std::fs::write(t.path().join(target), text).unwrap();
                } else {
                    std::fs::write(t.path().join(name), format!("{rest}\n")).unwrap();
                }
                files += 1;
            }
            other => panic!("a block of {other:?} in the tutorial"),
        }
    }
    assert_eq!((commands, files), (3, 2));
    assert!(last_stdout.contains("1 specs: 1 hold"), "{last_stdout}");
    // What step 4 promises: the Campbell diagram, its operating range and its named critical speeds.
    let r: Value =
        serde_json::from_str(&std::fs::read_to_string(t.path().join("reports/my-gear/results.json")).unwrap()).unwrap();
    let c = r["analyses"].as_array().unwrap().iter().find(|a| a["kind"] == "campbell").unwrap();
    assert_eq!(c["operating_range_rpm"], serde_json::json!([600.0, 1500.0]));
    let inside = c["crossings"].as_array().unwrap().iter().filter(|x| x["in_operating_range"] == true).count();
    assert!(inside > 0, "the tutorial's gear crosses resonances in operation");
    let html = std::fs::read_to_string(t.path().join("reports/my-gear/index.html")).unwrap();
    assert!(html.contains("In the operating range 600–1500 rpm"), "the critical speeds in operation are named");
}

/// The README's table of kinds lists every kind once, with exactly the options the spec schema requires
/// (`required` of its variant, `id` and `kind` aside), and links to the kind's paragraph below it.
#[test]
fn the_readme_kinds_table_marks_exactly_the_required_options() {
    let readme = std::fs::read_to_string("README.md").unwrap();
    let s: Value = serde_json::from_str(&std::fs::read_to_string("schema/gearlab.schema.json").unwrap()).unwrap();
    let table = readme
        .split("| kind | what | required options |")
        .nth(1)
        .expect("the kinds table")
        .split("\n\n")
        .next()
        .unwrap();
    let rows: Vec<&str> = table.lines().skip(2).collect();
    let mut listed = Vec::new();
    for v in s["definitions"]["Analysis"]["oneOf"].as_array().unwrap() {
        let kind = v["properties"]["kind"]["const"].as_str().unwrap();
        let want: Vec<String> = v["required"]
            .as_array()
            .into_iter()
            .flatten()
            .filter_map(|r| r.as_str())
            .filter(|r| !["id", "kind"].contains(r))
            .map(|r| format!("`{r}`"))
            .collect();
        let row = rows
            .iter()
            .find(|r| r.starts_with(&format!("| [`{kind}`]")))
            .unwrap_or_else(|| panic!("no row for `{kind}`"));
        let got = row.trim_end_matches('|').rsplit('|').next().unwrap().trim();
        let want = if want.is_empty() { "—".to_string() } else { want.join(", ") };
        assert_eq!(got, want, "the required options of `{kind}`");
        let anchor = format!("<a id=\"kind-{}\"></a>**`{kind}`**", kind.replace('_', "-"));
        assert!(readme.contains(&anchor), "no paragraph for `{kind}`");
        listed.push(kind);
    }
    assert_eq!(rows.len(), listed.len(), "one row per kind");
}
