//! gearlab: planetary-gear vibration experiments from a YAML spec to a self-contained HTML report.
//!
//! The pipeline, one module per stage:
//! 1. [`plan`] — `load` a YAML spec into `*Spec` types (every value keeps its line and column, see
//!    [`input`]), then `check` it once into a validated [`plan::Plan`], reading every data file it names
//!    once; `expect:` selectors are resolved against each kind's results schema then.
//! 2. [`model`] — `build` the Lin & Parker lumped-parameter matrices (M, K, C, G, K_d, K_Ω) of the gear;
//!    `system` forms the equations of motion in the fixed or rotating frame at a carrier speed.
//! 3. [`analysis`] — each kind (one file in its chapter, one word in the chapter's registry) computes a typed result (`Results`:
//!    results.json is its serialisation) and presents it as blocks of [`present`] (text, tables with
//!    their data, figures); [`numerics`] is the only place that calls the linear-algebra library.
//! 4. [`report`] — `render` the blocks into index.html (minijinja templates, SVG from [`plot`]), results.json,
//!    the tidy CSVs and files, and `write` them atomically.
//!
//! Layers, top to bottom (a module uses only modules below it; `tests/layering.rs` reads every
//! `crate::` path and fails on one that points up or sideways):
//! watch → report → plan → expect → analysis → present → plot → input → model → recording → numerics → progress → num → error

// No function over 80 lines in the library (clippy.toml); those still longer say so where they stand.
#![deny(clippy::too_many_lines)]

pub mod analysis;
pub mod error;
pub mod expect;
pub mod input;
pub mod model;
pub mod num;
pub mod numerics;
pub mod plan;
pub mod plot;
pub mod present;
pub mod progress;
pub mod recording;
pub mod report;
/// The spec stage under its earlier name (`gearlab::spec::Plan`, `gearlab::spec::load`): the folder is
/// `src/plan/`, a name that does not read as a test folder.
pub use plan as spec;

use analysis::RunCtx;
use error::{Error, Result};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// The SHA-256 of a spec's text, in hex: names the exact spec a report or a partial result came from.
pub fn spec_hash(text: &str) -> String {
    use sha2::Digest;
    sha2::Sha256::digest(text.as_bytes()).iter().map(|b| format!("{b:02x}")).collect()
}

/// Loads and validates a spec.
pub fn plan(path: &Path) -> Result<spec::Plan> {
    plan_with(path, spec::CheckOptions::default())
}

/// [`plan`] with options from the command line (e.g. `--max-memory`).
pub fn plan_with(path: &Path, opts: spec::CheckOptions) -> Result<spec::Plan> {
    let (source, parsed) = spec::load(path)?;
    spec::check_with(source, parsed, opts)
}

/// Loads and validates a spec from its text (`name` stands for its file in messages, and relative paths
/// of data files are read from its folder).
pub fn plan_text(name: &Path, text: String, opts: spec::CheckOptions) -> Result<spec::Plan> {
    let source = input::Source { path: name.to_path_buf(), text };
    let parsed = spec::parse(&source)?;
    spec::check_with(source, parsed, opts)
}

/// Keeps only the analyses with these ids, in the spec's order; an id the spec lacks is an error naming
/// the ids it has.
pub fn select_analyses(plan: &mut spec::Plan, ids: &[String]) -> Result<()> {
    for id in ids {
        if !plan.analyses.iter().any(|a| &a.id == id) {
            let have: Vec<&str> = plan.analyses.iter().map(|a| a.id.as_str()).collect();
            return Err(Error::Spec(Box::new(error::Diagnostic {
                file: plan.source.path.display().to_string(),
                pos: Default::default(),
                path: "analyses".into(),
                message: format!("no analysis with id `{id}`"),
                hint: Some(format!("ids: {}", have.join(", "))),
                snippet: None,
            })));
        }
    }
    // The others stay in the plan (not run), so a selected analysis that takes another's result (an
    // estimated FRF, an identification for validation) still has it.
    plan.run_only = Some(ids.to_vec());
    Ok(())
}

/// Runs every analysis of a plan; an analysis that fails is recorded and the others still run.
pub fn execute(plan: &spec::Plan) -> report::Report {
    execute_with(plan, None)
}

/// What an analysis of a plan runs with.
fn run_ctx<'a>(plan: &'a spec::Plan, a: &'a spec::PlannedAnalysis) -> RunCtx<'a> {
    RunCtx {
        plant: a.stage.as_ref().map_or(&plan.plant, |s| &s.1),
        recordings: &plan.recordings,
        spec_path: &plan.source.path,
        over: a.over.as_ref(),
        files: &plan.files,
        limits: &plan.limits,
        peers: plan,
        reporter: &progress::Terminal,
    }
}

/// Renders a report and writes it atomically into `out`.
fn write_report(report: report::Report, out: PathBuf) -> Result<RunSummary> {
    let rendered = report::render(&report)?;
    report::write(&rendered, &out)?;
    Ok(RunSummary::new(out, report))
}

/// [`execute`], with the merged partial results of sharded analyses (by analysis id, in shard order).
fn execute_with(plan: &spec::Plan, parts: Option<&BTreeMap<String, Vec<Value>>>) -> report::Report {
    let analyses = plan
        .analyses
        .iter()
        .filter(|a| plan.run_only.as_ref().is_none_or(|ids| ids.contains(&a.id)))
        .map(|a| {
            let ctx = run_ctx(plan, a);
            let t = std::time::Instant::now();
            let result = match (parts.and_then(|p| p.get(&a.id)), a.analysis.sharded()) {
                (Some(p), Some(s)) => s.run_merged(&ctx, p),
                _ => a.analysis.run(&ctx),
            }
            .map(|mut out| {
                if let Some((stage, _)) = &a.stage {
                    out.blocks.insert(0, analysis::Block::Text(format!("On stage `{stage}` of the train alone, as a gear: the rest of the train is held, each shaft from one of the stage's members a torsional support to the ground (its far end at rest). Speeds here are the stage's carrier speeds; `train_kinematics` gives each carrier's speed per input speed.")));
                }
                out
            })
            .map_err(report::Failure::from);
            let seconds = t.elapsed().as_secs_f64();
            let expectations = match &a.expect {
                None => Vec::new(),
                Some(e) => {
                    let obj = result.as_ref().ok().map(|out| report::analysis_json(&a.id, &a.kind, out));
                    e.evaluate(obj.as_ref())
                }
            };
            report::AnalysisReport { id: a.id.clone(), kind: a.kind.clone(), result, expectations, seconds }
        })
        .collect();
    report::Report {
        title: plan.title.clone(),
        description: plan.description.clone(),
        reproduces: plan.reproduces.clone(),
        spec_name: plan.source.path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default(),
        spec_text: plan.source.text.clone(),
        spec_sha256: spec_hash(&plan.source.text),
        plant: plan.plant.clone(),
        analyses,
        recording_files: plan
            .recordings
            .iter()
            .flat_map(|r| {
                r.files.iter().map(|(ext, caption, bytes)| (r.id.clone(), ext.clone(), caption.clone(), bytes.clone()))
            })
            .collect(),
    }
}

/// Where `gearlab run` writes a spec's report by default: `reports/<name>` beside the `specs/` folder the
/// spec is in, or `reports/<name>` in the spec's own folder otherwise.
pub fn default_out(spec: &Path) -> PathBuf {
    let stem = spec.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_else(|| "report".into());
    let dir = spec.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    if dir.file_name().is_some_and(|n| n == "specs") {
        dir.parent().unwrap_or(Path::new(".")).join("reports").join(stem)
    } else {
        dir.join("reports").join(stem)
    }
}

/// What a run produced.
pub struct RunSummary {
    /// The report folder.
    pub out: PathBuf,
    /// The report.
    pub report: report::Report,
    /// How many analyses failed.
    pub failed: usize,
    /// The spec's warnings (deprecated spellings), `file:line:col: `path`: message`.
    pub warnings: Vec<String>,
}

impl RunSummary {
    fn new(out: PathBuf, report: report::Report) -> RunSummary {
        let failed = report.analyses.iter().filter(|a| a.result.is_err()).count();
        RunSummary { out, report, failed, warnings: Vec::new() }
    }

    /// The expectations that failed, with their analysis ids.
    pub fn failed_expectations(&self) -> Vec<(&str, &expect::Check)> {
        self.report
            .analyses
            .iter()
            .flat_map(|a| a.expectations.iter().filter(|c| !c.pass).map(move |c| (a.id.as_str(), c)))
            .collect()
    }
}

/// `gearlab run`: plan, check that the output folder may be written (before anything is computed),
/// execute, render and write.
pub fn run(spec_path: &Path, out: Option<&Path>) -> Result<RunSummary> {
    run_with(spec_path, out, spec::CheckOptions::default())
}

/// [`run`] with options from the command line.
pub fn run_with(spec_path: &Path, out: Option<&Path>, opts: spec::CheckOptions) -> Result<RunSummary> {
    let plan = plan_with(spec_path, opts)?;
    let out = out.map(Path::to_path_buf).unwrap_or_else(|| default_out(spec_path));
    report::check_out(&out, &plan.inputs())?;
    let report = execute(&plan);
    let mut s = write_report(report, out)?;
    s.warnings = plan.warnings;
    Ok(s)
}

/// How a partial result begins: a file that begins otherwise is not replaced by `--shard`.
const PART_SIGNATURE: &[u8] = b"{\"gearlab\":\"";

pub use spec::specs_in;

/// A partial result written by `gearlab run --shard K/N`.
#[derive(Debug, Serialize, Deserialize)]
pub struct Part {
    /// The gearlab version that wrote it.
    pub gearlab: String,
    /// The spec the shard ran, as an absolute path (for people: `merge` reads the spec it is given and
    /// checks its hash, never this path).
    pub spec: PathBuf,
    /// The SHA-256 of the spec text.
    pub spec_sha256: String,
    /// This shard, 0-based.
    pub shard: u64,
    /// The number of shards.
    pub of: u64,
    /// Each sharded analysis's part, by analysis id.
    pub analyses: BTreeMap<String, Value>,
}

/// Parses `K/N` (0 ≤ K < N).
pub fn parse_shard(s: &str) -> Result<(u64, u64)> {
    let bad = || {
        Error::Usage(format!("--shard `{s}`: expected K/N with 0 ≤ K < N, e.g. `--shard 3/100` (K is 0-based, as $SLURM_ARRAY_TASK_ID with --array=0-99)"))
    };
    let (k, n) = s.split_once('/').ok_or_else(bad)?;
    let (k, n): (u64, u64) = (k.trim().parse().map_err(|_| bad())?, n.trim().parse().map_err(|_| bad())?);
    if n == 0 || k >= n {
        return Err(bad());
    }
    Ok((k, n))
}

/// `gearlab run SPEC --shard K/N`: computes shard `k` of `n` of every sharded analysis (`study`) and
/// writes `part-K-of-N.json` into `out_dir` (default: `<report folder>-parts`). Returns its path.
pub fn run_shard(spec_path: &Path, k: u64, n: u64, out_dir: Option<&Path>) -> Result<PathBuf> {
    let plan = plan(spec_path)?;
    if let Some(d) = out_dir.filter(|d| d.symlink_metadata().is_ok_and(|m| !m.is_dir())) {
        return Err(Error::Usage(format!("--out {}: is a file, not a folder for partial results", d.display())));
    }
    let mut analyses = BTreeMap::new();
    for a in &plan.analyses {
        let ctx = run_ctx(&plan, a);
        if let Some(s) = a.analysis.sharded() {
            let part = s.run_part(&ctx, k, n).map_err(|e| e.at(format!("analysis `{}`", a.id)))?;
            analyses.insert(a.id.clone(), part);
        }
    }
    if analyses.is_empty() {
        return Err(Error::Usage(format!(
            "{}: no analysis of this spec shards (only `study` does); run it without --shard",
            spec_path.display()
        )));
    }
    let spec = spec::canonical(spec_path)?;
    let part = Part {
        gearlab: env!("CARGO_PKG_VERSION").into(),
        spec,
        spec_sha256: spec_hash(&plan.source.text),
        shard: k,
        of: n,
        analyses,
    };
    let dir = out_dir.map(Path::to_path_buf).unwrap_or_else(|| {
        let d = default_out(spec_path);
        d.with_file_name(format!(
            "{}-parts",
            d.file_name().map(|f| f.to_string_lossy().to_string()).unwrap_or_default()
        ))
    });
    let width = (n - 1).to_string().len();
    let file = dir.join(format!("part-{k:0width$}-of-{n}.json"));
    let text = serde_json::to_string(&part)
        .map_err(|e| Error::Internal(format!("cannot serialise the partial result: {e}")))?;
    report::write_file_atomic(&file, text.as_bytes(), PART_SIGNATURE)?;
    Ok(file)
}

/// The partial results of `merge`, read and checked to be this spec's and one run's: every shard of the
/// same count once, in shard order.
fn read_parts(plan: &spec::Plan, spec_path: &Path, part_files: &[PathBuf]) -> Result<Vec<(PathBuf, Part)>> {
    let hash = spec_hash(&plan.source.text);
    let short = |h: &str| h.chars().take(12).collect::<String>();
    let mut parts: Vec<(PathBuf, Part)> = Vec::new();
    for f in part_files {
        let text = spec::read_text(f, 1 << 30, "partial result")?;
        let p: Part = serde_json::from_str(&text)
            .map_err(|e| Error::Usage(format!("{}: not a gearlab partial result ({e})", f.display())))?;
        if p.spec_sha256 != hash {
            return Err(Error::Usage(format!(
                "{}: is a partial result of another spec (SHA-256 {}), not of {} ({}); merge the parts of this spec, \
                 and rerun every shard if the spec has changed",
                f.display(),
                short(&p.spec_sha256),
                spec_path.display(),
                short(&hash)
            )));
        }
        parts.push((f.clone(), p));
    }
    let (first_file, of) = (parts[0].0.clone(), parts[0].1.of);
    let mut by_shard: BTreeMap<u64, &PathBuf> = BTreeMap::new();
    for (f, p) in &parts {
        if p.of != of {
            return Err(Error::Usage(format!(
                "{} is shard {}/{}, but {} is one of {of} shards; merge the parts of one run only",
                f.display(),
                p.shard,
                p.of,
                first_file.display()
            )));
        }
        if p.shard >= p.of {
            return Err(Error::Usage(format!("{}: shard {} of {} does not exist", f.display(), p.shard, p.of)));
        }
        if let Some(other) = by_shard.insert(p.shard, f) {
            return Err(Error::Usage(format!(
                "shard {}/{} is given twice: {} and {}",
                p.shard,
                p.of,
                other.display(),
                f.display()
            )));
        }
    }
    let n_missing = of - by_shard.len() as u64;
    if n_missing > 0 {
        // The first few missing shards, without enumerating all of a forged count.
        let shown: Vec<String> =
            (0..of).filter(|k| !by_shard.contains_key(k)).take(20).map(|k| k.to_string()).collect();
        let more = if n_missing > shown.len() as u64 { format!(" … ({n_missing} in all)") } else { String::new() };
        return Err(Error::Usage(format!(
            "{n_missing} of {of} shards are missing: {}{more}; rerun them with --shard K/{of}",
            shown.join(", ")
        )));
    }
    parts.sort_by_key(|p| p.1.shard);
    Ok(parts)
}

/// `gearlab merge OUT --spec SPEC PART...`: checks that the parts are every shard of this spec exactly once
/// (by the SHA-256 of the spec the merge command is given — never a path taken from a part), that each
/// holds only its own cases with the inputs the seeded design gives and physical numbers, then writes the
/// same report as an unsharded run into `out`.
pub fn merge(out: &Path, spec_path: &Path, part_files: &[PathBuf]) -> Result<RunSummary> {
    if part_files.is_empty() {
        return Err(Error::Usage("merge: give the partial results (part-*.json) to merge".into()));
    }
    let plan = plan(spec_path)?;
    let mut inputs = plan.inputs();
    inputs.extend(part_files.iter().cloned());
    report::check_out(out, &inputs)?;
    let parts = read_parts(&plan, spec_path, part_files)?;
    let mut merged: BTreeMap<String, Vec<Value>> = BTreeMap::new();
    for (f, p) in &parts {
        if let Some(id) =
            p.analyses.keys().find(|id| !plan.analyses.iter().any(|a| a.analysis.sharded().is_some() && &a.id == *id))
        {
            return Err(Error::Usage(format!(
                "{}: holds analysis `{id}`, which this spec does not shard",
                f.display()
            )));
        }
    }
    for (a, s) in plan.analyses.iter().filter_map(|a| Some((a, a.analysis.sharded()?))) {
        let ctx = run_ctx(&plan, a);
        let mut v = Vec::new();
        for (f, p) in &parts {
            let part = p
                .analyses
                .get(&a.id)
                .ok_or_else(|| Error::Usage(format!("{}: holds no part of analysis `{}`", f.display(), a.id)))?;
            s.verify_part(&ctx, p.shard, p.of, part)
                .map_err(|m| Error::Usage(format!("{}: analysis `{}`: {m}", f.display(), a.id)))?;
            v.push(part.clone());
        }
        merged.insert(a.id.clone(), v);
    }
    let report = execute_with(&plan, Some(&merged));
    write_report(report, out.to_path_buf())
}

/// Writes the gallery `index.html` of published reports into the folder that holds them (the parent of
/// their report folders; `reports/` when there are none). Returns its path.
pub fn write_gallery(done: &[(PathBuf, RunSummary)]) -> Result<PathBuf> {
    let dir = done
        .first()
        .and_then(|(_, s)| s.out.parent().map(Path::to_path_buf))
        .unwrap_or_else(|| PathBuf::from("reports"));
    let entries: Vec<report::GalleryEntry> = done
        .iter()
        .map(|(spec, s)| {
            let (passed, total) = s.report.expectation_counts();
            let folder = s.out.file_name().map(|f| f.to_string_lossy().to_string()).unwrap_or_default();
            report::GalleryEntry {
                href: format!("./{}/index.html", url_path_segment(&folder)),
                spec: spec.file_name().map(|f| f.to_string_lossy().to_string()).unwrap_or_default(),
                title: s.report.title.clone(),
                reproduces: s.report.reproduces.clone().unwrap_or_default(),
                analyses: s.report.analyses.len(),
                failed: s.failed,
                passed,
                total,
            }
        })
        .collect();
    let html = report::gallery(&entries)?;
    let path = dir.join("index.html");
    report::write_file_atomic(&path, html.as_bytes(), report::GALLERY_SIGNATURE.as_bytes())?;
    Ok(path)
}

/// A path segment percent-encoded (RFC 3986: only unreserved characters stay), so a link built from it is
/// always relative: no scheme (`javascript:`), host or query can appear.
pub fn url_path_segment(s: &str) -> String {
    s.bytes()
        .map(|b| {
            if b.is_ascii_alphanumeric() || b"-._~".contains(&b) {
                (b as char).to_string()
            } else {
                format!("%{b:02X}")
            }
        })
        .collect()
}

/// `gearlab new NAME`: writes a commented starter spec (`NAME.yaml` unless NAME ends in .yaml/.yml);
/// refuses to overwrite. Returns its path.
pub fn new_spec(name: &Path) -> Result<(PathBuf, Option<PathBuf>)> {
    if name.to_string_lossy().chars().any(char::is_control) {
        return Err(Error::Usage(format!(
            "{:?}: a spec name may not hold line breaks or other control characters",
            name.display().to_string()
        )));
    }
    let path = if name.extension().is_some_and(|e| e == "yaml" || e == "yml") {
        name.to_path_buf()
    } else {
        let mut p = name.as_os_str().to_owned();
        p.push(".yaml");
        PathBuf::from(p)
    };
    if path.exists() {
        return Err(Error::Usage(format!(
            "{} exists; choose another name (gearlab new never overwrites)",
            path.display()
        )));
    }
    let stem = path.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_else(|| "study".into());
    let title: String = stem.replace(['-', '_'], " ");
    let text = include_str!("../templates/starter.yaml")
        .replace("__FILE__", &path.display().to_string())
        .replace("__TITLE__", &spec::yaml_string(&title));
    report::create_new(&path, text.as_bytes())?;
    // The schema its first line names, for the editor, beside it where none is there yet (an existing one
    // is the user's: never replaced).
    let schema_path = path.with_file_name("gearlab.schema.json");
    let schema_written = !schema_path.exists() && report::create_new(&schema_path, schema().as_bytes()).is_ok();
    Ok((path, schema_written.then_some(schema_path)))
}

/// `gearlab schema --results`: the JSON Schema (draft-07) of results.json, generated from every kind's
/// typed result.
pub fn results_schema() -> String {
    let mut s = analysis::results_schema();
    if let Some(o) = s.as_object_mut() {
        let v = env!("CARGO_PKG_VERSION");
        o.insert("$id".into(), serde_json::json!(format!("urn:gearlab:schema:results:{v}")));
        o.insert("x-gearlab-version".into(), serde_json::json!(v));
    }
    serde_json::to_string_pretty(&s).unwrap_or_default()
}

/// `gearlab schema`: the JSON Schema (draft-07) of a spec, generated from the spec types.
pub fn schema() -> String {
    let g = schemars::generate::SchemaSettings::draft07().into_generator();
    let mut s = g.into_root_schema_for::<spec::SpecFile>().to_value();
    if let Some(o) = s.as_object_mut() {
        o.insert("$id".into(), serde_json::json!(format!("urn:gearlab:schema:spec:{}", env!("CARGO_PKG_VERSION"))));
        o.insert("title".into(), serde_json::json!("gearlab spec"));
        o.insert("x-gearlab-version".into(), serde_json::json!(env!("CARGO_PKG_VERSION")));
    }
    serde_json::to_string_pretty(&s).unwrap_or_default()
}

/// The specs `gearlab test` and `publish` take from paths: a folder gives its specs (sorted by name), a
/// file itself; each spec once.
pub fn specs_of(paths: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut v: Vec<PathBuf> = Vec::new();
    for p in paths {
        let more = if p.is_dir() { specs_in(p)? } else { vec![p.clone()] };
        for s in more {
            if !v.contains(&s) {
                v.push(s);
            }
        }
    }
    Ok(v)
}

/// The golden report folder of a spec: `<golden>/<name>` with `--golden`, else where `run` writes it.
pub fn golden_dir(spec: &Path, golden: Option<&Path>) -> PathBuf {
    match golden {
        Some(g) => g.join(spec.file_stem().unwrap_or_default()),
        None => default_out(spec),
    }
}

/// `gearlab test`: reruns a spec (nothing is written) and compares its results with its golden report's,
/// number by number with the spec's `regression:` tolerances. A golden report that is missing is an
/// error unless `missing_ok` (`--accept` writes it).
pub fn test_spec(spec: &Path, golden: Option<&Path>, missing_ok: bool) -> report::regress::SpecTest {
    let t = std::time::Instant::now();
    let dir = golden_dir(spec, golden);
    let outcome = (|| {
        let plan = plan(spec)?;
        let old = report::read_golden(&dir)?;
        if old.is_none() && !missing_ok {
            return Err(Error::Usage(format!(
                "no golden report at {}: write it with `gearlab publish` or `gearlab test --accept {}`",
                dir.display(),
                spec.display()
            )));
        }
        let report = execute(&plan);
        let new = report.results_json();
        let reg = &plan.regression;
        let comparison = old.as_ref().map(|g| expect::regression::compare(g, &new, reg));
        Ok(report::regress::Tested {
            comparison,
            golden: old,
            new,
            report,
            inputs: plan.inputs(),
            rtol: reg.rtol,
            atol: reg.atol,
            ignored: reg.ignored().into_iter().map(str::to_string).collect(),
        })
    })();
    report::regress::SpecTest { spec: spec.to_path_buf(), golden: dir, seconds: t.elapsed().as_secs_f64(), outcome }
}

/// `gearlab test --accept`: writes the new report of a spec whose results differ from its golden report
/// (or that has none) over the golden folder, by the rules of every report write (only a folder gearlab
/// wrote is replaced). Returns the folder written, or `None` where the results hold.
pub fn accept(t: &report::regress::SpecTest) -> Result<Option<PathBuf>> {
    use report::regress::Status;
    let tested = match (&t.outcome, t.status()) {
        (_, Status::Holds) => return Ok(None),
        (Err(e), _) => return Err(Error::Usage(format!("{}: not accepted: {e}", t.spec.display()))),
        (Ok(tested), _) => tested,
    };
    report::check_out(&t.golden, &tested.inputs)?;
    let rendered = report::render(&tested.report)?;
    report::write(&rendered, &t.golden)?;
    Ok(Some(t.golden.clone()))
}

/// `gearlab test --report DIR`: the difference report (an index and a page per spec that moved), written
/// as a report folder. Returns its index page.
pub fn write_difference_report(tests: &[report::regress::SpecTest], dir: &Path) -> Result<PathBuf> {
    let mut inputs: Vec<PathBuf> = tests.iter().map(|t| t.spec.clone()).collect();
    inputs.extend(tests.iter().filter_map(|t| t.outcome.as_ref().ok()).flat_map(|t| t.inputs.iter().cloned()));
    report::check_out(dir, &inputs)?;
    report::write(&report::regress::difference_report(tests)?, dir)?;
    Ok(dir.join("index.html"))
}

/// `gearlab test --junit FILE`: JUnit XML of the tests (a file that exists is replaced only when gearlab
/// wrote it).
pub fn write_junit(tests: &[report::regress::SpecTest], file: &Path) -> Result<()> {
    let xml = report::regress::junit(tests)?;
    report::write_file_atomic(file, xml.as_bytes(), report::regress::JUNIT_SIGNATURE.as_bytes())
}

/// What `gearlab watch` keeps between reruns: each analysis's report under the key of what it depends on
/// ([`analysis_keys`]), so an edit reruns only the analyses whose inputs changed.
#[derive(Default)]
pub struct Cache {
    by_key: std::collections::HashMap<String, report::AnalysisReport>,
}

/// One rerun of `gearlab watch`.
pub struct Rerun {
    /// The run, as `run` gives it.
    pub summary: RunSummary,
    /// The ids of the analyses computed (the others came from the cache).
    pub computed: Vec<String>,
    /// Every file the run read (the spec and its data files), for the watcher.
    pub inputs: Vec<PathBuf>,
}

/// The key of each analysis of a plan: a hash of the spec's model sections (everything but the analyses
/// and the report's texts), the analysis's own entry, the length and modification time of its data files
/// and of the recordings' files, and the keys of the analyses whose ids its entry names (whose results it
/// takes), so that a change to any of them changes it.
pub fn analysis_keys(plan: &spec::Plan) -> Vec<String> {
    let yaml: Value = serde_saphyr::from_str(&plan.source.text).unwrap_or(Value::Null);
    // Where the text does not read as plain data here, the whole text stands for the model, so any edit
    // reruns everything rather than reusing a result it should not.
    let mut common = if yaml.is_object() { yaml.clone() } else { Value::String(plan.source.text.clone()) };
    if let Some(o) = common.as_object_mut() {
        for k in ["analyses", "title", "description", "reproduces", "regression"] {
            o.remove(k);
        }
    }
    let stamps = |files: Vec<PathBuf>| -> String {
        files.iter().map(|f| format!("{}:{:?};", f.display(), input::files::stamp(f))).collect()
    };
    let recordings = stamps(plan.recordings.iter().filter_map(|r| r.file.clone()).collect());
    let items: Vec<Value> = yaml.get("analyses").and_then(Value::as_array).cloned().unwrap_or_default();
    let item = |id: &str| items.iter().find(|i| i.get("id").and_then(Value::as_str) == Some(id)).cloned();
    let own: Vec<String> = plan
        .analyses
        .iter()
        .map(|a| {
            let text = format!(
                "{}|{}|{common}|{recordings}|{}|{}",
                env!("CARGO_PKG_VERSION"),
                a.id,
                item(&a.id).unwrap_or(Value::Null),
                stamps(a.analysis.inputs(&plan.source.path))
            );
            spec_hash(&text)
        })
        .collect();
    // The analyses an entry names by id (a string value anywhere in it equal to the id).
    fn names(v: &Value, id: &str) -> bool {
        match v {
            Value::String(s) => s == id,
            Value::Array(a) => a.iter().any(|x| names(x, id)),
            Value::Object(o) => o.values().any(|x| names(x, id)),
            _ => false,
        }
    }
    let mut keys = own.clone();
    for _ in 0..plan.analyses.len().min(8) {
        keys = plan
            .analyses
            .iter()
            .enumerate()
            .map(|(i, a)| {
                let entry = item(&a.id).unwrap_or(Value::Null);
                let deps: String = plan
                    .analyses
                    .iter()
                    .enumerate()
                    .filter(|(j, b)| *j != i && names(&entry, &b.id))
                    .map(|(j, _)| keys[j].as_str())
                    .collect();
                spec_hash(&format!("{}{deps}", own[i]))
            })
            .collect();
    }
    keys
}

/// `gearlab watch`: plans the spec, computes the analyses whose key is not in the cache, takes the others
/// from it, and writes the report into `out` as `run` does (the same nothing-lost rules).
pub fn run_cached(spec_path: &Path, out: &Path, cache: &mut Cache) -> Result<Rerun> {
    let mut plan = plan(spec_path)?;
    let inputs = plan.inputs();
    report::check_out(out, &inputs)?;
    let keys = analysis_keys(&plan);
    let computed: Vec<String> = plan
        .analyses
        .iter()
        .zip(&keys)
        .filter(|(_, k)| !cache.by_key.contains_key(*k))
        .map(|(a, _)| a.id.clone())
        .collect();
    plan.run_only = Some(computed.clone());
    let mut report = execute(&plan);
    let mut fresh = std::mem::take(&mut report.analyses);
    let mut kept = std::collections::HashMap::new();
    for (a, k) in plan.analyses.iter().zip(&keys) {
        let r = match cache.by_key.remove(k) {
            Some(r) => Some(r),
            None => fresh.iter().position(|r| r.id == a.id).map(|i| fresh.remove(i)),
        };
        if let Some(r) = r {
            kept.insert(k.clone(), r.clone());
            report.analyses.push(r);
        }
    }
    cache.by_key = kept;
    let mut summary = write_report(report, out.to_path_buf())?;
    summary.warnings = plan.warnings;
    Ok(Rerun { summary, computed, inputs })
}
