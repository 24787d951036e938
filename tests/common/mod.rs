//! What several test files share.

use std::path::PathBuf;

/// Headless Chromium (`GEARLAB_CHROMIUM`, else the first of Debian's and Google's names on PATH).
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
