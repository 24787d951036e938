//! What several test files share.

use std::path::PathBuf;

/// Headless Chromium (`GEARLAB_CHROMIUM`, else the first of Debian's and Google's names on PATH).
#[allow(dead_code)] // not every test binary that shares this module opens a browser
pub fn browser() -> Option<PathBuf> {
    if let Some(p) = std::env::var_os("GEARLAB_CHROMIUM") {
        return Some(PathBuf::from(p));
    }
    let path = std::env::var_os("PATH")?;
    ["chromium", "chromium-browser", "google-chrome", "google-chrome-stable"]
        .iter()
        .flat_map(|b| std::env::split_paths(&path).map(move |d| d.join(b)))
        .find(|p| p.is_file())
}

/// The browser, or `None` after saying the test was skipped; where `GEARLAB_REQUIRE_BROWSER` is set (CI
/// installs Chromium) a missing browser fails instead.
#[allow(dead_code)]
pub fn browser_or_skip() -> Option<PathBuf> {
    let b = browser();
    if b.is_none() {
        assert!(
            std::env::var_os("GEARLAB_REQUIRE_BROWSER").is_none(),
            "GEARLAB_REQUIRE_BROWSER is set but no Chromium was found (apt-get install chromium)"
        );
        eprintln!(
            "SKIPPED: no Chromium on PATH (apt-get install chromium, or GEARLAB_CHROMIUM=...); .ci/run installs it"
        );
    }
    b
}

/// Runs the Python oracle `script` (under `tests/oracles/`) with `input` as JSON on stdin and gives its JSON
/// answer; `None` (the comparison skipped, said on stderr) where python3 or numpy is missing, unless
/// GEARLAB_REQUIRE_NUMPY is set (CI), where that fails the test.
#[allow(dead_code)] // not every test binary that shares this module runs an oracle
pub fn numpy_oracle(script: &str, input: &serde_json::Value) -> Option<serde_json::Value> {
    use std::io::Write;
    use std::process::{Command, Stdio};
    let required = std::env::var("GEARLAB_REQUIRE_NUMPY").is_ok();
    let mut child = match Command::new("python3")
        .arg(script)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
    {
        Ok(c) => c,
        Err(e) => {
            assert!(!required, "GEARLAB_REQUIRE_NUMPY is set but python3 did not start: {e}");
            eprintln!("python3 not available: the numpy comparison was skipped");
            return None;
        }
    };
    // A python3 without numpy exits before reading: its status (below) says so, not the broken pipe.
    let _ = child.stdin.take().unwrap().write_all(input.to_string().as_bytes());
    let o = child.wait_with_output().unwrap();
    if !o.status.success() {
        let why = String::from_utf8_lossy(&o.stderr);
        assert!(!required, "GEARLAB_REQUIRE_NUMPY is set but the oracle failed: {why}");
        // Where numpy imports, the oracle's failure is the test's, never a silent skip.
        let importable =
            Command::new("python3").args(["-c", "import numpy"]).output().is_ok_and(|o| o.status.success());
        assert!(!importable, "numpy is installed but the oracle {script} failed: {why}");
        eprintln!("numpy not available ({why}): the comparison was skipped");
        return None;
    }
    Some(serde_json::from_slice(&o.stdout).unwrap())
}

/// Runs python3 with `args` where pyuff is needed: its output, or `None` where Python or pyuff is missing
/// (a failure when `GEARLAB_REQUIRE_PYUFF` is set, with Python's error).
#[allow(dead_code)] // not every test binary that shares this module runs pyuff
pub fn with_pyuff(args: &[&str]) -> Option<std::process::Output> {
    with_python("pyuff", "GEARLAB_REQUIRE_PYUFF", args)
}

/// Runs python3 with `args` where the Python `module` is needed: its output, or `None` (said on stderr)
/// where Python or the module is missing. A failure where `require` is set in the environment (CI), and
/// wherever the module imports: then the script's failure is the test's, never a silent skip.
#[allow(dead_code)] // not every test binary that shares this module runs Python
pub fn with_python(module: &str, require: &str, args: &[&str]) -> Option<std::process::Output> {
    let out = std::process::Command::new("python3").args(args).output();
    match out {
        Ok(o) if o.status.success() => Some(o),
        other => {
            let why = match &other {
                Ok(o) => String::from_utf8_lossy(&o.stderr).to_string(),
                Err(e) => e.to_string(),
            };
            assert!(std::env::var(require).is_err(), "{require} is set but {module} did not run: {why}");
            let importable = std::process::Command::new("python3")
                .args(["-c", &format!("import {module}")])
                .output()
                .is_ok_and(|o| o.status.success());
            assert!(!importable, "{module} is installed but the script failed: {why}");
            eprintln!("{module} not available ({why}): the comparison was skipped");
            None
        }
    }
}
