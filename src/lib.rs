//! gearlab: planetary-gear vibration experiments from a YAML spec to a self-contained HTML report.
//!
//! The pipeline, one module per stage:
//! 1. [`spec`] — `load` a YAML file into `*Spec` types (every value keeps its line and column), then
//!    `check` it once into a validated [`spec::Plan`].
//! 2. [`model`] — `build` the Lin & Parker lumped-parameter matrices (M, K, C, G, K_d, K_Ω) of the gear;
//!    `system` forms the equations of motion in the fixed or rotating frame at a carrier speed.
//! 3. [`analysis`] — each kind (one file, one registry line) turns the model into numbers, tables and
//!    figures; [`numerics`] is the only place that calls the linear-algebra library.
//! 4. [`report`] — `render` results into results.json, index.html (minijinja templates, SVG from
//!    [`plot`]), CSV and SVG files, and `write` them atomically.

pub mod analysis;
pub mod error;
pub mod model;
pub mod num;
pub mod numerics;
pub mod plot;
pub mod progress;
pub mod recording;
pub mod report;
pub mod spec;

use analysis::RunCtx;
use error::{Error, Result};
use std::path::{Path, PathBuf};

/// Loads and validates a spec.
pub fn plan(path: &Path) -> Result<spec::Plan> {
    let (source, parsed) = spec::load(path)?;
    spec::check(source, parsed)
}

/// Runs every analysis of a plan; an analysis that fails is recorded and the others still run.
pub fn execute(plan: &spec::Plan) -> report::Report {
    let analyses = plan
        .analyses
        .iter()
        .map(|a| {
            let ctx = RunCtx {
                plant: &plan.plant,
                recordings: &plan.recordings,
                spec_path: &plan.source.path,
                over: a.over.as_ref(),
            };
            report::AnalysisReport {
                id: a.id.clone(),
                kind: a.kind.clone(),
                result: a.analysis.run(&ctx).map_err(|e| e.to_string()),
            }
        })
        .collect();
    report::Report {
        title: plan.title.clone(),
        description: plan.description.clone(),
        reproduces: plan.reproduces.clone(),
        spec_name: plan.source.path.file_name().map(|n| n.to_string_lossy().to_string()).unwrap_or_default(),
        spec_text: plan.source.text.clone(),
        plant: plan.plant.clone(),
        analyses,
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
}

/// `gearlab run`: plan, execute, render and write.
pub fn run(spec_path: &Path, out: Option<&Path>) -> Result<RunSummary> {
    let plan = plan(spec_path)?;
    let report = execute(&plan);
    let out = out.map(Path::to_path_buf).unwrap_or_else(|| default_out(spec_path));
    let rendered = report::render(&report)?;
    report::write(&rendered, &out)?;
    let failed = report.analyses.iter().filter(|a| a.result.is_err()).count();
    Ok(RunSummary { out, report, failed })
}

/// The shipped specs in a folder, sorted by name.
pub fn specs_in(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| Error::io(dir, "cannot list specs", e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "yaml" || x == "yml"))
        .collect();
    v.sort();
    Ok(v)
}
