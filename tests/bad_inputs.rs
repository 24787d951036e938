//! Malformed specs in `tests/bad_inputs/`: each `NAME.yaml` must be rejected with exactly the diagnostic in
//! `NAME.err` (file, line, column, field path, message, snippet, hint). Refresh the expectations after an
//! intended wording change with `GEARLAB_BLESS=1 cargo test --release --test bad_inputs`.

use gearlab::error::Error;
use std::collections::BTreeSet;
use std::path::Path;

#[test]
fn every_bad_spec_gets_its_exact_error() {
    let dir = Path::new("tests/bad_inputs");
    let mut specs: Vec<_> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .collect();
    specs.sort();
    assert!(specs.len() >= 60, "the catalogue has {} cases", specs.len());
    let bless = std::env::var_os("GEARLAB_BLESS").is_some();
    let mut seen = BTreeSet::new();
    let mut failures = Vec::new();
    for spec in specs {
        let text = match gearlab::plan(&spec) {
            Ok(_) => panic!("{} was accepted", spec.display()),
            Err(Error::Spec(d)) => {
                assert!(d.pos.line > 0, "{}: no line number", spec.display());
                assert!(!d.path.is_empty() || d.message.contains("duplicate"), "{}: no field path", spec.display());
                d.to_string()
            }
            Err(e) => panic!("{}: not a spec error: {e}", spec.display()),
        };
        assert!(
            seen.insert(text.lines().next().unwrap().split_once(": ").unwrap().1.to_string()),
            "{}: same error as another case",
            spec.display()
        );
        let expect = spec.with_extension("err");
        if bless {
            std::fs::write(&expect, format!("{text}\n")).unwrap();
            continue;
        }
        let want = std::fs::read_to_string(&expect).unwrap_or_else(|_| panic!("{} is missing", expect.display()));
        if want.trim_end() != text {
            failures.push(format!("{}:\n--- want\n{want}--- got\n{text}", spec.display()));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n\n"));
}

#[test]
fn the_binary_exits_2_without_a_panic_on_a_bad_spec() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_gearlab"))
        .args(["validate", "tests/bad_inputs/03-negative-mass.yaml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.starts_with("error: tests/bad_inputs/03-negative-mass.yaml:5:19: `gear.carrier.mass`"), "{err}");
    assert!(!err.contains("panicked") && !err.contains("RUST_BACKTRACE"), "{err}");
}

#[test]
fn a_missing_spec_file_is_an_io_error_with_exit_3() {
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_gearlab"))
        .args(["validate", "tests/bad_inputs/no-such-file.yaml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(3));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no-such-file.yaml: cannot read the spec"));
}
