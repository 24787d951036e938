//! Puts the git commit gearlab is built from into `gearlab --version` (`GEARLAB_COMMIT`: the short hash of
//! the checked-out commit, uncommitted changes not counted; `unknown` outside a git checkout, e.g. a crate
//! tarball; a packager may set it).

use std::process::Command;

fn git(args: &[&str]) -> Option<String> {
    let o = Command::new("git").args(args).output().ok()?;
    o.status.success().then(|| String::from_utf8_lossy(&o.stdout).trim().to_string())
}

fn main() {
    // Rebuilt when the checked-out commit changes (HEAD, or the branch it points to).
    println!("cargo:rerun-if-changed=.git/HEAD");
    if let Some(r) = git(&["symbolic-ref", "-q", "HEAD"]) {
        println!("cargo:rerun-if-changed=.git/{r}");
    }
    println!("cargo:rerun-if-changed=.git/packed-refs");
    println!("cargo:rerun-if-env-changed=GEARLAB_COMMIT");
    let commit = std::env::var("GEARLAB_COMMIT").ok().or_else(|| git(&["rev-parse", "--short=12", "HEAD"]));
    println!("cargo:rustc-env=GEARLAB_COMMIT={}", commit.unwrap_or_else(|| "unknown".into()));
}
