//! `gearlab test` on a user's folder of specs with goldens, as a user's CI runs it: exit codes, the moved
//! quantities named, JUnit XML, the difference report, `--accept`, and bad goldens refused clearly with
//! nothing written.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

fn gearlab(dir: &Path, args: &[&str]) -> (i32, String, String) {
    let o = Command::new(env!("CARGO_BIN_EXE_gearlab")).current_dir(dir).args(args).output().unwrap();
    (
        o.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&o.stdout).into(),
        String::from_utf8_lossy(&o.stderr).into(),
    )
}

const SPECS: [&str; 3] = ["campbell-four-planet", "test-rig-kinematics", "lin-parker-two-planet"];

/// A folder `specs/` with three shipped specs and their goldens in `reports/`, written by `publish`.
fn folder() -> tempfile::TempDir {
    let t = tempfile::tempdir().unwrap();
    std::fs::create_dir(t.path().join("specs")).unwrap();
    for s in SPECS {
        std::fs::copy(format!("specs/{s}.yaml"), t.path().join(format!("specs/{s}.yaml"))).unwrap();
    }
    let (code, _, err) = gearlab(t.path(), &["publish", "-q", "specs"]);
    assert_eq!(code, 0, "{err}");
    t
}

fn bytes_of(dir: &Path) -> Vec<(PathBuf, Vec<u8>)> {
    let mut v = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for e in std::fs::read_dir(&d).unwrap() {
            let p = e.unwrap().path();
            if p.is_dir() {
                stack.push(p);
            } else {
                v.push((p.clone(), std::fs::read(&p).unwrap()));
            }
        }
    }
    v.sort();
    v
}

#[test]
fn a_one_percent_stiffness_change_moves_that_spec_only_and_accept_makes_it_hold_again() {
    let t = folder();
    let d = t.path();
    // Untouched: every spec holds.
    let (code, _, err) = gearlab(d, &["test"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("3 specs: 3 hold"), "{err}");
    // One stiffness up by 1 %.
    let spec = d.join("specs/campbell-four-planet.yaml");
    let text = std::fs::read_to_string(&spec).unwrap();
    std::fs::write(&spec, text.replace("sun_planet: {k: 5.0e8}", "sun_planet: {k: 5.05e8}")).unwrap();
    let (code, out, err) = gearlab(d, &["test", "specs", "--junit", "junit.xml", "--report", "diff", "--json"]);
    assert_eq!(code, 1, "{err}");
    assert!(err.contains("MOVED  specs/campbell-four-planet.yaml"), "{err}");
    assert!(
        err.contains("campbell (campbell)") && err.contains("branches[3].frequencies_hz: 201 of 201 moved"),
        "{err}"
    );
    assert!(err.contains("… and ") && err.contains("more"), "the first 20 and a count of the rest: {err}");
    assert!(
        err.contains("ok     specs/test-rig-kinematics.yaml")
            && err.contains("ok     specs/lin-parker-two-planet.yaml")
    );
    assert_eq!(err.matches("MOVED").count(), 1, "{err}");
    // The JSON summary.
    let j: serde_json::Value = serde_json::from_str(&out).unwrap();
    assert_eq!((j["ok"].as_u64(), j["moved"].as_u64()), (Some(2), Some(1)));
    let moved = j["specs"].as_array().unwrap().iter().find(|s| s["status"] == "moved").unwrap();
    assert!(moved["differences"].as_array().unwrap().iter().any(|d| d["path"] == "branches[3].frequencies_hz"));
    // JUnit XML, read back by a JUnit reader: three suites, one failing case naming the moved quantities.
    let xml = std::fs::read_to_string(d.join("junit.xml")).unwrap();
    let report = quick_junit::Report::deserialize_from_str(&xml).unwrap();
    assert_eq!(report.test_suites.len(), 3);
    let failing: Vec<_> = report
        .test_suites
        .iter()
        .flat_map(|s| s.test_cases.iter().map(move |c| (s.name.as_str(), c)))
        .filter(|(_, c)| !matches!(c.status, quick_junit::TestCaseStatus::Success { .. }))
        .collect();
    assert_eq!(failing.len(), 1, "{xml}");
    assert_eq!((failing[0].0, failing[0].1.name.as_str()), ("campbell-four-planet", "campbell"));
    assert!(xml.contains("branches[3].frequencies_hz: 201 of 201 moved"), "{xml}");
    junitparser_reads(&d.join("junit.xml"));
    // The difference report: an index linking the page of the moved spec, whose Campbell figure draws the
    // golden curves (grey) under the new ones and the change below.
    let index = std::fs::read_to_string(d.join("diff/index.html")).unwrap();
    assert!(index.contains("1 of 3 specs moved") && index.contains("1-campbell_four_planet.html\""), "{index}");
    let page = std::fs::read_to_string(d.join("diff/1-campbell_four_planet.html")).unwrap();
    assert!(page.contains("branches[*].frequencies_hz") && page.contains("new − golden (frequencies_hz)"));
    assert!(page.contains("rgb(185,185,185)") || page.contains("#b9b9b9"), "golden curves in grey");
    assert!(!page.contains("NaN") && !page.contains("<script"));
    // Accept: only the moved golden is rewritten, and then everything holds.
    let others: Vec<_> =
        ["test-rig-kinematics", "lin-parker-two-planet"].map(|s| bytes_of(&d.join("reports").join(s))).into();
    let (code, _, err) = gearlab(d, &["test", "--accept"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("accepted specs/campbell-four-planet.yaml: replaced reports/campbell-four-planet"), "{err}");
    assert!(err.contains("1 of 3 golden reports accepted"), "{err}");
    let after: Vec<_> =
        ["test-rig-kinematics", "lin-parker-two-planet"].map(|s| bytes_of(&d.join("reports").join(s))).into();
    assert_eq!(others, after, "the goldens that held are untouched");
    let (code, _, err) = gearlab(d, &["test"]);
    assert_eq!(code, 0, "{err}");
}

/// Python's junitparser (the reader many CI plugins use) reads the file: 3 suites, 1 failure, no errors.
/// Required where `GEARLAB_REQUIRE_JUNITPARSER` is set (CI installs it); skipped, saying so, elsewhere.
fn junitparser_reads(file: &Path) {
    let script = "import sys, junitparser\n\
x = junitparser.JUnitXml.fromfile(sys.argv[1])\n\
suites = list(x)\n\
cases = [c for s in suites for c in s]\n\
fails = [(s.name, c.name) for s in suites for c in s if c.result and isinstance(c.result[0], junitparser.Failure)]\n\
print(len(suites), len(cases), fails)\n";
    let f = file.to_str().unwrap();
    if let Some(o) = common::with_python("junitparser", "GEARLAB_REQUIRE_JUNITPARSER", &["-c", script, f]) {
        let out = String::from_utf8_lossy(&o.stdout);
        assert!(out.trim().starts_with("3 ") && out.contains("[('campbell-four-planet', 'campbell')]"), "{out}");
    }
}

#[test]
fn bad_goldens_and_folders_are_refused_clearly_and_nothing_is_written() {
    let t = folder();
    let d = t.path();
    // A golden folder the user wrote (no marker) is no golden, and --accept does not replace it.
    std::fs::create_dir(d.join("mine")).unwrap();
    std::fs::create_dir(d.join("mine/campbell-four-planet")).unwrap();
    std::fs::write(d.join("mine/campbell-four-planet/notes.txt"), "my notes").unwrap();
    let (code, _, err) = gearlab(d, &["test", "specs/campbell-four-planet.yaml", "--golden", "mine"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("is not a report folder gearlab wrote") && err.contains(".gearlab-report"), "{err}");
    let (code, _, err) = gearlab(d, &["test", "specs/campbell-four-planet.yaml", "--golden", "mine", "--accept"]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(std::fs::read_to_string(d.join("mine/campbell-four-planet/notes.txt")).unwrap(), "my notes");
    assert_eq!(std::fs::read_dir(d.join("mine/campbell-four-planet")).unwrap().count(), 1);
    // Goldens that are not gearlab results.
    let golden = d.join("reports/test-rig-kinematics/results.json");
    for (text, want) in [("[1, 2]", "not a JSON object"), ("{\"a\": 1}", "gearlab_version"), ("{", "not JSON")] {
        std::fs::write(&golden, text).unwrap();
        let (code, _, err) = gearlab(d, &["test", "specs/test-rig-kinematics.yaml"]);
        assert_eq!(code, 2, "{text}: {err}");
        assert!(err.contains("golden results") && err.contains(want), "{text}: {err}");
    }
    // A missing golden: exit 1 with the command that writes it; --accept writes it.
    std::fs::remove_dir_all(d.join("reports/lin-parker-two-planet")).unwrap();
    let (code, _, err) = gearlab(d, &["test", "specs/lin-parker-two-planet.yaml"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("no golden report at reports/lin-parker-two-planet") && err.contains("--accept"), "{err}");
    let (code, _, err) = gearlab(d, &["test", "specs/lin-parker-two-planet.yaml", "--accept"]);
    assert_eq!(code, 0, "{err}");
    assert!(err.contains("wrote reports/lin-parker-two-planet"), "{err}");
    // JUnit over a file gearlab did not write, and a difference report into a folder it did not write.
    std::fs::write(d.join("results.xml"), "<mine/>").unwrap();
    let (code, _, err) =
        gearlab(d, &["test", "specs/lin-parker-two-planet.yaml", "--junit", "results.xml", "--report", "mine"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("results.xml exists and is not a file gearlab wrote"), "{err}");
    assert!(err.contains("output folder mine"), "{err}");
    assert_eq!(std::fs::read_to_string(d.join("results.xml")).unwrap(), "<mine/>");
    // A spec with a misspelt ignore entry: a located error.
    let spec = d.join("specs/test-rig-kinematics.yaml");
    let text = std::fs::read_to_string(&spec).unwrap();
    std::fs::write(&spec, format!("{text}\nregression:\n  ignore:\n    - nosuch.x\n")).unwrap();
    let (code, _, err) = gearlab(d, &["test", "specs/test-rig-kinematics.yaml"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("regression.ignore[0]") && err.contains("test-rig-kinematics.yaml:"), "{err}");
    // No specs at all.
    std::fs::create_dir(d.join("empty")).unwrap();
    let (code, _, err) = gearlab(d, &["test", "empty"]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("no specs"), "{err}");
}

#[test]
fn a_regression_block_loosens_and_ignores() {
    let t = folder();
    let d = t.path();
    let spec = d.join("specs/campbell-four-planet.yaml");
    let text = std::fs::read_to_string(&spec).unwrap();
    let moved = text.replace("sun_planet: {k: 5.0e8}", "sun_planet: {k: 5.005e8}");
    std::fs::write(&spec, &moved).unwrap();
    let (code, _, err) = gearlab(d, &["test", "specs/campbell-four-planet.yaml"]);
    assert_eq!(code, 1, "a 0.1 % stiffness change is seen at the default tolerance: {err}");
    std::fs::write(&spec, format!("{moved}\nregression:\n  rtol: 1.0e-3\n")).unwrap();
    let (code, _, err) = gearlab(d, &["test", "specs/campbell-four-planet.yaml"]);
    assert_eq!(code, 0, "{err}");
    let big = text.replace("sun_planet: {k: 5.0e8}", "sun_planet: {k: 5.05e8}");
    std::fs::write(&spec, format!("{big}\nregression:\n  ignore:\n    - campbell\n")).unwrap();
    let (code, _, err) = gearlab(d, &["test", "specs/campbell-four-planet.yaml"]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn completions_man_page_version_and_schema_ids() {
    let d = Path::new(".");
    let (code, out, _) = gearlab(d, &["--version"]);
    assert_eq!(code, 0);
    assert!(out.starts_with(&format!("gearlab {} (commit ", env!("CARGO_PKG_VERSION"))), "{out}");
    for (shell, mark) in [
        ("bash", "_gearlab()"),
        ("zsh", "#compdef gearlab"),
        ("fish", "complete -c gearlab"),
        ("powershell", "Register-ArgumentCompleter"),
    ] {
        let (code, out, err) = gearlab(d, &["completions", shell]);
        assert_eq!(code, 0, "{err}");
        assert!(
            out.contains(mark) && out.contains("accept") && out.contains("junit"),
            "{shell}: {}",
            &out[..out.len().min(300)]
        );
    }
    let (code, out, _) = gearlab(d, &["completions", "tcsh"]);
    assert_eq!(code, 2, "an unknown shell is a usage error: {out}");
    let (code, out, _) = gearlab(d, &["man"]);
    assert_eq!(code, 0);
    assert!(out.contains(".TH gearlab 1") && out.contains("test") && out.contains("publish"), "{}", &out[..300]);
    for args in [&["schema"][..], &["schema", "--results"][..]] {
        let (_, out, _) = gearlab(d, args);
        let s: serde_json::Value = serde_json::from_str(&out).unwrap();
        let id = s["$id"].as_str().unwrap();
        assert!(id.starts_with("urn:gearlab:schema:") && id.ends_with(env!("CARGO_PKG_VERSION")), "{id}");
        assert_eq!(s["x-gearlab-version"], env!("CARGO_PKG_VERSION"));
    }
}

#[test]
fn watch_keys_change_with_what_an_analysis_reads_and_only_that() {
    let text = std::fs::read_to_string("specs/test-rig-speed.yaml").unwrap();
    let keys = |t: &str| {
        let plan =
            gearlab::plan_text(Path::new("specs/test-rig-speed.yaml"), t.to_string(), Default::default()).unwrap();
        gearlab::analysis_keys(&plan)
    };
    let base = keys(&text);
    assert_eq!(base.len(), 5);
    assert_eq!(base.iter().collect::<std::collections::HashSet<_>>().len(), 5, "every analysis has its own key");
    // A comment and the title change nothing; one analysis's entry changes its key only; the gear all.
    assert_eq!(keys(&text.replacen("analyses:", "# a note\nanalyses:", 1)), base);
    assert_eq!(keys(&text.replacen("title: ", "title: Edited ", 1)), base);
    let one = keys(&text.replacen("speeds_rpm: [500, 1000, 2000]", "speeds_rpm: [500, 1000, 1900]", 1));
    assert_eq!(one.iter().zip(&base).filter(|(a, b)| a != b).count(), 1);
    assert_ne!(one[0], base[0]);
    let gear = keys(&text.replacen("sun_planet: {k: 1.25e7}", "sun_planet: {k: 1.3e7}", 1));
    assert!(gear.iter().zip(&base).all(|(a, b)| a != b));
}
