//! Where reports go, and what gearlab may replace there. The rule: gearlab replaces only what it made
//! itself. Every report folder carries the marker file [`MARKER`]; an existing `--out` is replaced only
//! when it carries the marker (or is an empty folder), never when it is a file, a link, a folder that
//! holds an input of the run, or any other folder. The new report is written into a hidden sibling and
//! swapped into place (an atomic exchange where the system has one), so a report stays at `--out` at every
//! instant; what a killed run leaves behind (`.NAME.tmp-PID-N`, `.NAME.old-PID-N`, N unique per writer in
//! the process, so two threads never share one) is cleaned, or restored, by the next run into the same place.

use crate::error::{Error, Result};
use std::path::{Path, PathBuf};

/// The marker file in every report folder gearlab writes.
pub const MARKER: &str = ".gearlab-report";
const MARKER_TEXT: &str =
    "This folder was written by gearlab. `gearlab run --out` replaces a folder only when this file is in it.\n";

/// Whether `dir` is a report folder gearlab wrote (it holds the marker as a regular file).
pub fn is_report_dir(dir: &Path) -> bool {
    dir.join(MARKER).symlink_metadata().is_ok_and(|m| m.is_file())
}

/// A report folder written by gearlab before the marker existed: an `index.html` and a `results.json` that
/// begin as gearlab writes them, and, at every depth, nothing but the files that version wrote
/// ([`legacy_name`]): so a folder with anything of the user's in it, even deep in `figures/`, is never
/// taken for one.
fn is_legacy_report(dir: &Path) -> bool {
    use std::io::Read;
    let begins = |f: &str, sig: &[u8]| {
        let mut head = vec![0u8; sig.len()];
        std::fs::File::open(dir.join(f)).and_then(|mut h| h.read_exact(&mut head)).is_ok() && head == sig
    };
    only_legacy_files(dir, "")
        && begins("index.html", super::GALLERY_SIGNATURE.as_bytes())
        && begins("results.json", b"{\n  \"gearlab_version\"")
}

/// Whether a path (relative, `/`-separated) is one that gearlab wrote before the marker: `index.html`,
/// `results.json`, `tables/table-N.csv`, `figures/figure-N-M.svg`, `recordings/accelerations.csv`,
/// `study/samples.csv` (its folders: `tables`, `figures`, `recordings`, `study`).
fn legacy_name(rel: &str, is_dir: bool) -> bool {
    let numbered = |s: &str, parts: usize| {
        let v: Vec<&str> = s.split('-').collect();
        v.len() == parts && v.iter().all(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()))
    };
    if is_dir {
        return matches!(rel, "tables" | "figures" | "recordings" | "study");
    }
    match rel.split_once('/') {
        None => matches!(rel, "index.html" | "results.json"),
        Some(("tables", f)) => {
            f.strip_prefix("table-").and_then(|f| f.strip_suffix(".csv")).is_some_and(|n| numbered(n, 1))
        }
        Some(("figures", f)) => {
            f.strip_prefix("figure-").and_then(|f| f.strip_suffix(".svg")).is_some_and(|n| numbered(n, 2))
        }
        Some(("recordings", f)) => f == "accelerations.csv",
        Some(("study", f)) => f == "samples.csv",
        _ => false,
    }
}

/// Whether every entry under `dir` (its path `rel` in the report) is a regular file or folder that
/// [`legacy_name`] allows; links and anything else make it not a legacy report.
fn only_legacy_files(dir: &Path, rel: &str) -> bool {
    let Ok(rd) = std::fs::read_dir(dir) else { return false };
    let mut count = 0usize;
    for e in rd {
        count += 1;
        // A report of that version had a few hundred files at most.
        if count > 100_000 {
            return false;
        }
        let Ok(e) = e else { return false };
        let Ok(name) = e.file_name().into_string() else { return false };
        let path = if rel.is_empty() { name } else { format!("{rel}/{name}") };
        let Ok(t) = e.file_type() else { return false };
        let ok = if t.is_dir() {
            legacy_name(&path, true) && only_legacy_files(&e.path(), &path)
        } else {
            t.is_file() && legacy_name(&path, false)
        };
        if !ok {
            return false;
        }
    }
    true
}

fn is_empty_dir(dir: &Path) -> bool {
    std::fs::read_dir(dir).is_ok_and(|mut d| d.next().is_none())
}

/// `out` made absolute, with its existing part resolved (links, `.`, `..`), so its parent and name are
/// those of the folder that is really replaced.
fn resolved(out: &Path) -> Result<PathBuf> {
    let abs = std::path::absolute(out).map_err(|e| Error::io(out, "cannot resolve the output path", e))?;
    if abs.symlink_metadata().is_ok() {
        // A link itself is refused by `check_out`; the rest resolves to the real folder.
        if abs.symlink_metadata().is_ok_and(|m| m.file_type().is_symlink()) {
            return Ok(abs);
        }
        return abs.canonicalize().map_err(|e| Error::io(out, "cannot resolve the output path", e));
    }
    // Resolve the longest existing ancestor and append the rest.
    let mut rest = Vec::new();
    let mut cur = abs.as_path();
    while cur.symlink_metadata().is_err() {
        match (cur.parent(), cur.file_name()) {
            (Some(p), Some(n)) => {
                rest.push(n.to_owned());
                cur = p;
            }
            _ => return Ok(abs.clone()),
        }
    }
    let mut p = cur.canonicalize().map_err(|e| Error::io(cur, "cannot resolve the output path", e))?;
    for n in rest.iter().rev() {
        p.push(n);
    }
    Ok(p)
}

/// Checks that a report may be written to `out` without losing anything: `out` does not exist, or is a
/// report folder gearlab wrote, or an empty folder; and it holds none of `inputs` (the spec, data files,
/// partial results). Anything else is a usage error (exit 2) and nothing is touched.
pub fn check_out(out: &Path, inputs: &[PathBuf]) -> Result<()> {
    let refuse = |why: String| -> Result<()> {
        Err(Error::Usage(format!("output folder {}: {why}; nothing was written", out.display())))
    };
    let target = resolved(out)?;
    if target.file_name().is_none() {
        return refuse("is a file-system root; give a new folder for the report, e.g. `--out reports/run1`".into());
    }
    match std::fs::symlink_metadata(&target) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
        Err(e) => return Err(Error::io(out, "cannot inspect the output folder", e)),
        Ok(m) if m.file_type().is_symlink() => {
            return refuse("is a symbolic link; gearlab does not replace links (give the folder itself)".into())
        }
        Ok(m) if !m.is_dir() => {
            return refuse("is a file, not a report folder; gearlab never replaces a file with a report".into())
        }
        Ok(_) => {
            if !is_report_dir(&target) && !is_empty_dir(&target) && !is_legacy_report(&target) {
                return refuse(format!(
                    "is a folder that gearlab did not write (it has no {MARKER} file), and the report would \
                     replace everything in it; give a new folder, e.g. `--out {}`",
                    Path::new(out).join("report").display()
                ));
            }
        }
    }
    for i in inputs {
        // An input as it resolves now, and (an absolute path) as it was given: a file that has gone since
        // the run still counts where it was. A relative input that no longer resolves cannot be placed,
        // so the write is refused rather than the input skipped.
        let now = i.canonicalize().ok();
        if now.is_none() && !i.is_absolute() {
            return refuse(format!(
                "an input of this command, {}, cannot be found from the current folder any more, so gearlab cannot tell whether the report would replace it",
                i.display()
            ));
        }
        let within = |p: &Path| p.starts_with(&target);
        if now.as_deref().is_some_and(within) || (i.is_absolute() && within(i)) {
            return refuse(format!("holds {}, an input of this command, which the report would replace", i.display()));
        }
    }
    Ok(())
}

/// Whether a process with this id is running (where the system tells; elsewhere: assume it is).
fn alive(pid: u32) -> bool {
    if Path::new("/proc/self").exists() {
        Path::new("/proc").join(pid.to_string()).exists()
    } else {
        true
    }
}

/// A name for a hidden sibling of `name` that no other writer uses at the same time: `.NAME.<tag>-PID-N`,
/// N counted in this process (threads of one process share its id).
fn sibling(parent: &Path, name: &str, tag: &str) -> PathBuf {
    static N: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
    let n = N.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    parent.join(format!(".{name}.{tag}-{}-{n}", std::process::id()))
}

/// The `.NAME.<tag>-PID[-N]` siblings of `name` in `parent` whose process has ended.
fn stale(parent: &Path, name: &str, tag: &str) -> Vec<PathBuf> {
    let prefix = format!(".{name}.{tag}-");
    let Ok(rd) = std::fs::read_dir(parent) else { return Vec::new() };
    let mut v: Vec<PathBuf> = rd
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let f = e.file_name().to_string_lossy().to_string();
            let rest = f.strip_prefix(&prefix)?;
            let pid: u32 = rest.split('-').next()?.parse().ok()?;
            (pid != std::process::id() && !alive(pid)).then(|| e.path())
        })
        .collect();
    v.sort();
    v
}

/// Cleans what killed runs left beside `out`: a report moved aside (`.old-PID`) is restored when `out` is
/// missing, otherwise removed; unfinished reports (`.tmp-PID`) are removed. Only folders with the marker.
fn recover(parent: &Path, name: &str, out: &Path) {
    for old in stale(parent, name, "old") {
        if !is_report_dir(&old) {
            continue;
        }
        if out.symlink_metadata().is_err() && std::fs::rename(&old, out).is_ok() {
            continue;
        }
        let _ = std::fs::remove_dir_all(&old);
    }
    for tmp in stale(parent, name, "tmp") {
        let m = tmp.symlink_metadata();
        if m.as_ref().is_ok_and(|m| m.is_dir()) && is_report_dir(&tmp) {
            let _ = std::fs::remove_dir_all(&tmp);
        } else if m.is_ok_and(|m| m.is_file()) {
            // A file written by `write_file_atomic` of a process that has ended.
            let _ = std::fs::remove_file(&tmp);
        }
    }
}

/// Exchanges two paths atomically where the system can (Linux `renameat2(RENAME_EXCHANGE)`); `false` when
/// it cannot, and nothing happened.
fn exchange(a: &Path, b: &Path) -> bool {
    #[cfg(target_os = "linux")]
    {
        rustix::fs::renameat_with(rustix::fs::CWD, a, rustix::fs::CWD, b, rustix::fs::RenameFlags::EXCHANGE).is_ok()
    }
    #[cfg(not(target_os = "linux"))]
    {
        let _ = (a, b);
        false
    }
}

/// A writer's claim on a report folder while it fills and swaps it: the file `.NAME.lock` beside it,
/// created only if absent and holding the writer's process id, removed when the claim is dropped. A second
/// writer to the same folder at the same time (another process, or another thread of this one) is refused
/// with a clear error instead of racing; a claim left by a process that has ended is taken over.
struct Claim(PathBuf);

impl Drop for Claim {
    fn drop(&mut self) {
        let _ = std::fs::remove_file(&self.0);
    }
}

fn claim(parent: &Path, name: &str, out: &Path) -> Result<Claim> {
    use std::io::Write;
    let lock = parent.join(format!(".{name}.lock"));
    for _ in 0..3 {
        match std::fs::OpenOptions::new().write(true).create_new(true).open(&lock) {
            Ok(mut f) => {
                let _ = write!(f, "{}", std::process::id());
                return Ok(Claim(lock));
            }
            Err(e) if e.kind() == std::io::ErrorKind::AlreadyExists => {
                let owner = std::fs::read_to_string(&lock).ok().and_then(|s| s.trim().parse::<u32>().ok());
                match owner {
                    Some(pid) if pid != std::process::id() && !alive(pid) => {
                        let _ = std::fs::remove_file(&lock);
                    }
                    _ => {
                        return Err(Error::Usage(format!(
                            "output folder {}: another gearlab run is writing a report there now ({} is held); nothing was written",
                            out.display(),
                            lock.display()
                        )))
                    }
                }
            }
            Err(e) => return Err(Error::io(&lock, "cannot claim the output folder", e)),
        }
    }
    Err(Error::Usage(format!("output folder {}: cannot claim it for writing; nothing was written", out.display())))
}

/// Files of a rendered report, relative to its folder.
pub struct Rendered {
    /// (relative path, contents).
    pub files: Vec<(String, Vec<u8>)>,
    /// What each data CSV among the files holds (the Python package's DataFrames are read from them).
    pub data: Vec<DataFile>,
}

/// One data CSV of a report: whose it is and what it holds.
#[derive(Debug, Clone, PartialEq)]
pub struct DataFile {
    /// The analysis's id; `None` for the gear's own tables (`tables/gear/`).
    pub analysis: Option<String>,
    /// Its path in the report folder (`tables/<id>/table-K.csv`, `figures/<id>/figure-K-J.csv`).
    pub path: String,
    /// The caption of its table or figure on the page.
    pub caption: String,
}

impl Rendered {
    /// Files with no data index (a page of its own, such as the difference report).
    pub fn files(files: Vec<(String, Vec<u8>)>) -> Rendered {
        Rendered { files, data: Vec::new() }
    }
}

/// Writes the files into `out`: a hidden sibling is filled (the marker first), then swapped into place.
/// Call [`check_out`] first; this re-checks that an existing `out` is a report folder or empty.
pub fn write(rendered: &Rendered, out: &Path) -> Result<()> {
    let target = resolved(out)?;
    let (Some(parent), Some(name)) = (target.parent(), target.file_name()) else {
        return Err(Error::Usage(format!("output folder {}: names no folder", out.display())));
    };
    let name = name.to_string_lossy().to_string();
    std::fs::create_dir_all(parent).map_err(|e| Error::io(parent, "cannot create the output folder", e))?;
    let _claim = claim(parent, &name, out)?;
    recover(parent, &name, &target);
    check_out(&target, &[])?;
    // Every file lands inside the folder: a path from the analyses or from an id is a plain relative name.
    if let Some((rel, _)) = rendered.files.iter().find(|(rel, _)| !crate::input::names::is_confined(rel)) {
        return Err(Error::Usage(format!(
            "output folder {}: the report would write `{}`, which is not a plain name inside it; nothing was written",
            out.display(),
            crate::input::names::visible(rel)
        )));
    }
    let tmp = sibling(parent, &name, "tmp");
    if tmp.symlink_metadata().is_ok() {
        if !is_report_dir(&tmp) {
            return Err(Error::Usage(format!("{} exists and gearlab did not write it; remove it", tmp.display())));
        }
        std::fs::remove_dir_all(&tmp).map_err(|e| Error::io(&tmp, "cannot remove an unfinished report", e))?;
    }
    let fill = || -> Result<()> {
        std::fs::create_dir(&tmp).map_err(|e| Error::io(&tmp, "cannot create a folder", e))?;
        let marker = tmp.join(MARKER);
        std::fs::write(&marker, MARKER_TEXT).map_err(|e| Error::io(&marker, "cannot write", e))?;
        for (rel, bytes) in &rendered.files {
            let p = tmp.join(rel);
            if let Some(d) = p.parent() {
                std::fs::create_dir_all(d).map_err(|e| Error::io(d, "cannot create a folder", e))?;
            }
            std::fs::write(&p, bytes).map_err(|e| Error::io(&p, "cannot write", e))?;
        }
        Ok(())
    };
    if let Err(e) = fill() {
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(e);
    }
    if target.symlink_metadata().is_err() {
        return std::fs::rename(&tmp, &target).map_err(|e| {
            let _ = std::fs::remove_dir_all(&tmp);
            Error::io(out, "cannot move the new report into place", e)
        });
    }
    if exchange(&tmp, &target) {
        // `tmp` now holds the previous report (it had the marker, was empty, or was a legacy report).
        if is_report_dir(&tmp) || is_empty_dir(&tmp) || is_legacy_report(&tmp) {
            let _ = std::fs::remove_dir_all(&tmp);
        }
        return Ok(());
    }
    // No atomic exchange: move the old report aside only now that the new one is complete, and put it
    // back if the new one cannot take its place (a later run restores it if this one is killed between).
    let old = sibling(parent, &name, "old");
    if let Err(e) = std::fs::rename(&target, &old) {
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(Error::io(out, "cannot move the previous report aside", e));
    }
    if let Err(e) = std::fs::rename(&tmp, &target) {
        let _ = std::fs::rename(&old, &target);
        let _ = std::fs::remove_dir_all(&tmp);
        return Err(Error::io(out, "cannot move the new report into place", e));
    }
    let _ = std::fs::remove_dir_all(&old);
    Ok(())
}

/// Writes one file atomically: to a temporary name beside it, then renamed into place. An existing file
/// Creates `gearlab new`'s starter spec (and its folder) with `bytes`, never replacing a file: it is opened
/// with `create_new`, so a file that appeared since any check is not overwritten.
pub fn create_new(path: &Path, bytes: &[u8]) -> Result<()> {
    use std::io::Write;
    if let Some(d) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(d).map_err(|e| Error::io(d, "cannot create the folder", e))?;
    }
    let mut f = std::fs::OpenOptions::new()
        .write(true)
        .create_new(true)
        .open(path)
        .map_err(|e| Error::io(path, "cannot create the spec", e))?;
    f.write_all(bytes).map_err(|e| Error::io(path, "cannot write the spec", e))
}

/// is replaced only when it begins with `signature` (a file gearlab wrote); anything else is an error.
pub fn write_file_atomic(path: &Path, bytes: &[u8], signature: &[u8]) -> Result<()> {
    let dir = path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, "cannot create the output folder", e))?;
    let name = path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default();
    recover(dir, &name, path);
    if let Ok(m) = path.symlink_metadata() {
        let ours = m.is_file() && {
            use std::io::Read;
            let mut head = vec![0u8; signature.len()];
            std::fs::File::open(path).and_then(|mut f| f.read_exact(&mut head)).is_ok() && head == signature
        };
        if !ours {
            return Err(Error::Usage(format!(
                "{} exists and is not a file gearlab wrote; gearlab never overwrites it (move it, or choose another place)",
                path.display()
            )));
        }
    }
    let tmp = sibling(dir, &name, "tmp");
    std::fs::write(&tmp, bytes).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::io(&tmp, "cannot write", e)
    })?;
    std::fs::rename(&tmp, path).map_err(|e| {
        let _ = std::fs::remove_file(&tmp);
        Error::io(path, "cannot move the new file into place", e)
    })
}

/// The largest golden results.json `gearlab test` reads (a shipped spec's is a few MB).
const GOLDEN_BUDGET: u64 = 1 << 30;

/// The golden results of a report folder for `gearlab test`: `None` where the folder does not exist; an
/// error where it is not a report folder gearlab wrote (no marker), or its results.json is missing, too
/// large, not JSON or not gearlab results.
pub fn read_golden(dir: &Path) -> Result<Option<serde_json::Value>> {
    match dir.symlink_metadata() {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) => return Err(Error::io(dir, "cannot inspect the golden report folder", e)),
        Ok(m) if !m.is_dir() => {
            return Err(Error::Usage(format!(
            "golden report {}: is not a folder (a report folder `gearlab publish` or `gearlab run` wrote is expected)",
            dir.display()
        )))
        }
        Ok(_) => {}
    }
    if !is_report_dir(dir) && !is_legacy_report(dir) {
        return Err(Error::Usage(format!(
            "golden report {}: is not a report folder gearlab wrote (it has no {MARKER} file); give the folder `gearlab publish` writes, or `--golden DIR` with one folder per spec",
            dir.display()
        )));
    }
    let path = dir.join("results.json");
    let size = std::fs::metadata(&path).map_err(|e| Error::io(&path, "cannot read the golden results", e))?.len();
    if size > GOLDEN_BUDGET {
        return Err(Error::Usage(format!(
            "golden results {}: {size} bytes, over the {} bytes gearlab test reads",
            path.display(),
            GOLDEN_BUDGET
        )));
    }
    let text = std::fs::read_to_string(&path).map_err(|e| Error::io(&path, "cannot read the golden results", e))?;
    let v: serde_json::Value = serde_json::from_str(&text).map_err(|e| {
        Error::Usage(format!("golden results {}:{}:{}: not JSON: {e}", path.display(), e.line(), e.column()))
    })?;
    if let Some(why) = crate::expect::regression::not_results(&v) {
        return Err(Error::Usage(format!("golden results {}: not gearlab results: {why}", path.display())));
    }
    Ok(Some(v))
}

/// The largest file `gearlab watch` serves from a report folder.
const SERVE_BUDGET: u64 = 1 << 30;

/// A file of a report folder gearlab wrote, for `gearlab watch` to serve: `rel` is a plain relative path
/// inside it (no `..`, no absolute path, no link on the way); `None` for anything else or a missing file.
pub fn read_report_file(dir: &Path, rel: &str) -> Option<Vec<u8>> {
    if !crate::input::names::is_confined(rel) || !is_report_dir(dir) {
        return None;
    }
    let mut p = dir.to_path_buf();
    for part in rel.split('/') {
        p.push(part);
        if p.symlink_metadata().ok()?.file_type().is_symlink() {
            return None;
        }
    }
    let m = p.symlink_metadata().ok()?;
    (m.is_file() && m.len() <= SERVE_BUDGET).then(|| std::fs::read(&p).ok()).flatten()
}
