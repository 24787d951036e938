//! Stage 4: the report. Results → view structs → minijinja templates → files. Everything is written to a
//! temporary folder beside the target and renamed into place, so a crash never leaves a half-written
//! report and never destroys the previous good one.

use crate::analysis::Output;
use crate::error::{Error, Result};
use crate::model::excitation::MeshKind;
use crate::model::{Axis, Damping, GearParams};
use crate::num;
use crate::plot;
use crate::present::{Block, Cell, Column, Datum, Table, Tidy};
use minijinja::{context, Environment, UndefinedBehavior};
use serde::Serialize;
use serde_json::{json, Value};

mod out;
pub mod regress;
mod train;
pub use out::{
    check_out, create_new, is_report_dir, read_golden, read_report_file, write, write_file_atomic, DataFile, Rendered,
    MARKER,
};

/// Why an analysis failed: what kind of error ([`crate::error::Error::kind`]) and its message.
#[derive(Debug, Clone, PartialEq)]
pub struct Failure {
    /// The error's kind, e.g. `not_converged`, `singular`, `no_stable_pole`.
    pub kind: &'static str,
    /// The message, as the CLI prints it.
    pub message: String,
}

impl From<crate::error::Error> for Failure {
    fn from(e: crate::error::Error) -> Failure {
        Failure { kind: e.kind(), message: e.to_string() }
    }
}

impl std::fmt::Display for Failure {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.message)
    }
}

/// The outcome of one analysis.
#[derive(Clone)]
pub struct AnalysisReport {
    /// Its id.
    pub id: String,
    /// Its kind.
    pub kind: String,
    /// Its output, or the error that stopped it (the other analyses still run).
    pub result: std::result::Result<Output, Failure>,
    /// Its `expect:` checks.
    pub expectations: Vec<crate::expect::Check>,
    /// Wall time of the analysis, s (shown on the terminal only: reports stay reproducible).
    pub seconds: f64,
}

impl AnalysisReport {
    /// Its object in results.json: its results (or its error) and its expectations.
    pub fn json(&self) -> Value {
        let mut o = match &self.result {
            Ok(out) => analysis_json(&self.id, &self.kind, out),
            Err(e) => json!({"id": self.id, "kind": self.kind, "error": e.message, "failure": e.kind}),
        };
        if !self.expectations.is_empty() {
            o["expectations"] = Value::Array(self.expectations.iter().map(|c| c.json()).collect());
        }
        o
    }
}

/// The object of one analysis in results.json (without its expectations).
pub fn analysis_json(id: &str, kind: &str, out: &Output) -> Value {
    let mut o = serde_json::Map::new();
    o.insert("id".into(), json!(id));
    o.insert("kind".into(), json!(kind));
    o.extend(out.data.clone());
    Value::Object(o)
}

/// Everything a report shows.
pub struct Report {
    /// Title.
    pub title: String,
    /// Description.
    pub description: Option<String>,
    /// What the spec reproduces.
    pub reproduces: Option<String>,
    /// The spec's file name.
    pub spec_name: String,
    /// The spec's text.
    pub spec_text: String,
    /// SHA-256 of the spec's text.
    pub spec_sha256: String,
    /// The gear or system.
    pub plant: crate::plan::Plant,
    /// Per-analysis outcomes.
    pub analyses: Vec<AnalysisReport>,
    /// Files of simulated recordings to write beside the report: (recording id, extension, caption,
    /// contents), named `recordings/<id>.<extension>`.
    pub recording_files: Vec<(String, String, String, Vec<u8>)>,
}

pub use crate::plot::escape;

impl Report {
    /// results.json: every number the report shows.
    pub fn results_json(&self) -> Value {
        let analyses: Vec<Value> = self.analyses.iter().map(AnalysisReport::json).collect();
        let (passed, total) = self.expectation_counts();
        let mut top = json!({
            "gearlab_version": env!("CARGO_PKG_VERSION"),
            "title": self.title,
            "spec": self.spec_name,
            "spec_sha256": self.spec_sha256,
        });
        if total > 0 {
            top["expectations"] = json!({"passed": passed, "total": total});
        }
        top["analyses"] = Value::Array(analyses);
        top
    }

    /// results.json as written.
    pub fn results_json_text(&self) -> String {
        let mut json = String::new();
        json_text(&self.results_json(), 0, &mut json);
        json
    }

    /// (passed, total) expectations over every analysis.
    pub fn expectation_counts(&self) -> (usize, usize) {
        let all = self.analyses.iter().flat_map(|a| a.expectations.iter());
        let total = all.clone().count();
        (all.filter(|c| c.pass).count(), total)
    }
}

#[derive(Serialize)]
struct BlockView {
    kind: &'static str,
    text: String,
    number: usize,
    caption: String,
    columns: Vec<String>,
    rows: Vec<Vec<String>>,
    svgs: Vec<String>,
    csv: String,
    files: Vec<String>,
    /// The figure-data CSVs, one per plot.
    data: Vec<String>,
}

impl BlockView {
    /// A paragraph.
    fn text(text: String) -> BlockView {
        BlockView {
            kind: "text",
            text,
            number: 0,
            caption: String::new(),
            columns: vec![],
            rows: vec![],
            svgs: vec![],
            csv: String::new(),
            files: vec![],
            data: vec![],
        }
    }

    /// A link to a file beside the report, with its caption.
    fn file(name: String, caption: String) -> BlockView {
        BlockView { kind: "file", csv: name, ..BlockView::text(caption) }
    }
}

#[derive(Serialize)]
struct SectionView {
    anchor: String,
    id: String,
    kind: String,
    error: Option<String>,
    expect_passed: usize,
    expect_total: usize,
    blocks: Vec<BlockView>,
}

fn parameter_table(g: &GearParams) -> Table {
    let axis = |a: &Axis, m: f64| -> (Cell, Cell) { (Cell::sig(a.k, 4), Cell::sig(a.c(m), 4)) };
    let mut rows = Vec::new();
    for (name, b) in [("carrier", &g.carrier), ("ring", &g.ring), ("sun", &g.sun), ("planet", &g.planet)] {
        if name == "ring" && g.remove_ring {
            let mut r = vec![Cell::text(name), Cell::missing("removed from the model")];
            r.extend((0..7).map(|_| Cell::missing("")));
            rows.push(r);
            continue;
        }
        let (kx, cx) = axis(&b.x, b.mass);
        let (ky, cy) = axis(&b.y, b.mass);
        let (ku, cu) = axis(&b.u, b.mass);
        rows.push(vec![Cell::text(name), Cell::sig(b.mass, 4), Cell::sig(b.inertia_r2, 4), kx, ky, cx, cy, ku, cu]);
    }
    let col = Column::keyed;
    Table::new(
        "Body parameters (for planets x is the radial and y the tangential pin direction)",
        vec![
            col("Body", "body"),
            col("Mass (kg)", "mass_kg"),
            col("I/r² (kg)", "inertia_over_radius2_kg"),
            col("k_x (N/m)", "k_x_n_per_m"),
            col("k_y (N/m)", "k_y_n_per_m"),
            col("c_x (N·s/m)", "c_x_n_s_per_m"),
            col("c_y (N·s/m)", "c_y_n_s_per_m"),
            col("k_u (N/m)", "k_u_n_per_m"),
            col("c_u (N·s/m)", "c_u_n_s_per_m"),
        ],
        rows,
    )
}

/// The gear layout as shown (one parameter per row) and as data (`parameter,value` with the value a
/// number and the parameter's unit in its name).
fn gear_table(g: &GearParams) -> Table {
    let angles: Vec<String> = g.planet_angles_deg().iter().map(|a| num::short(*a)).collect();
    let mut rows = vec![
        (
            "Planets".to_string(),
            format!("{} at {}°", g.planet_count(), angles.join("°, ")),
            vec![("planets".to_string(), g.planet_count() as f64)],
        ),
        (
            "Pressure angle, sun–planet / ring–planet (°)".into(),
            format!("{} / {}", num::sig(g.alpha_sun_deg, 4), num::sig(g.alpha_ring_deg, 4)),
            vec![
                ("pressure_angle_sun_planet_deg".into(), g.alpha_sun_deg),
                ("pressure_angle_ring_planet_deg".into(), g.alpha_ring_deg),
            ],
        ),
        (
            "Sun–planet mesh stiffness (N/m)".into(),
            num::sig(g.sun_planet.k, 4),
            vec![("sun_planet_mesh_stiffness_n_per_m".into(), g.sun_planet.k)],
        ),
    ];
    rows.extend(
        g.planet_angles_deg()
            .iter()
            .enumerate()
            .map(|(i, a)| (String::new(), String::new(), vec![(format!("planet_{}_angle_deg", i + 1), *a)])),
    );
    if !g.remove_ring {
        rows.push((
            "Ring–planet mesh stiffness (N/m)".into(),
            num::sig(g.ring_planet.k, 4),
            vec![("ring_planet_mesh_stiffness_n_per_m".into(), g.ring_planet.k)],
        ));
    }
    for (name, key, m, kind) in [
        ("Sun–planet", "sun_planet", &g.sun_planet, MeshKind::SunPlanet),
        ("Ring–planet", "ring_planet", &g.ring_planet, MeshKind::RingPlanet),
    ] {
        let c = g.mesh_c(kind);
        if c != 0.0 {
            let ratio = match m.damping {
                Damping::Ratio(z) => format!(" (ζ = {} on the mesh's equivalent mass)", num::sig(z, 3)),
                _ => String::new(),
            };
            rows.push((
                format!("{name} mesh damping (N·s/m)"),
                format!("{}{ratio}", num::sig(c, 4)),
                vec![(format!("{key}_mesh_damping_n_s_per_m"), c)],
            ));
        }
        if m.loss_factor != 0.0 {
            rows.push((
                format!("{name} mesh loss factor"),
                num::sig(m.loss_factor, 4),
                vec![(format!("{key}_mesh_loss_factor"), m.loss_factor)],
            ));
        }
    }
    let tidy = Tidy {
        columns: vec!["parameter".into(), "value".into()],
        rows: rows
            .iter()
            .flat_map(|(_, _, d)| d.iter().map(|(k, v)| vec![Datum::Text(k.clone()), Datum::Num(*v)]))
            .collect(),
    };
    let shown = rows
        .into_iter()
        .filter(|(l, _, _)| !l.is_empty())
        .map(|(l, v, _)| vec![Cell::text(l), Cell::text(v)])
        .collect();
    Table::new("Gear layout and meshes", vec!["Parameter".into(), "Value".into()], shown).with_tidy(tidy)
}

fn system_table(s: &crate::model::SecondOrder) -> Table {
    let n = s.n();
    let mut rows = Vec::new();
    let mut tidy = Vec::new();
    for (name, key, a) in [("M (kg)", "m", &s.m), ("C (N·s/m)", "c", &s.c), ("K (N/m)", "k", &s.k)] {
        for i in 0..n {
            let mut r = vec![if i == 0 { Cell::text(name) } else { Cell::text("") }];
            r.extend((0..n).map(|j| Cell::sig(a[(i, j)], 5)));
            rows.push(r);
            tidy.extend((0..n).map(|j| {
                vec![
                    Datum::Text(key.into()),
                    Datum::Num((i + 1) as f64),
                    Datum::Num((j + 1) as f64),
                    Datum::Num(a[(i, j)]),
                ]
            }));
        }
    }
    let mut columns = vec![Column::new("Matrix")];
    columns.extend((1..=n).map(|j| Column::new(format!("q{j}"))));
    Table::new("System matrices", columns, rows)
        .with_tidy(Tidy { columns: ["matrix", "row", "column", "value_si"].map(String::from).to_vec(), rows: tidy })
}

/// Pretty JSON with arrays of plain values on one line: readable, diffable, and a third of the size of
/// one number per line.
pub fn json_text(v: &Value, indent: usize, out: &mut String) {
    let pad = |n: usize| "  ".repeat(n);
    match v {
        Value::Object(o) if !o.is_empty() => {
            out.push_str("{\n");
            for (i, (k, x)) in o.iter().enumerate() {
                out.push_str(&pad(indent + 1));
                out.push_str(&Value::String(k.clone()).to_string());
                out.push_str(": ");
                json_text(x, indent + 1, out);
                out.push_str(if i + 1 < o.len() { ",\n" } else { "\n" });
            }
            out.push_str(&pad(indent));
            out.push('}');
        }
        Value::Array(a)
            if a.iter().any(|x| {
                x.is_object()
                    || x.is_array() && x.as_array().is_some_and(|y| y.iter().any(|z| z.is_object() || z.is_array()))
            }) =>
        {
            out.push_str("[\n");
            for (i, x) in a.iter().enumerate() {
                out.push_str(&pad(indent + 1));
                json_text(x, indent + 1, out);
                out.push_str(if i + 1 < a.len() { ",\n" } else { "\n" });
            }
            out.push_str(&pad(indent));
            out.push(']');
        }
        other => out.push_str(&other.to_string()),
    }
}

fn env() -> Environment<'static> {
    let mut env = Environment::new();
    env.set_undefined_behavior(UndefinedBehavior::Strict);
    // HTML-escaped as by default, and every hidden character of the user's text (NUL, bidirectional
    // overrides, zero-width marks) shown as its code point, so the page shows what the spec holds.
    env.set_formatter(|out, state, value| {
        if value.is_safe() || value.as_str().is_none() {
            return minijinja::escape_formatter(out, state, value);
        }
        let shown = crate::input::names::visible(value.as_str().unwrap_or_default());
        minijinja::escape_formatter(out, state, &minijinja::Value::from(shown.as_ref()))
    });
    env.add_template("head.html", include_str!("../../templates/head.html")).expect("built-in template parses");
    env.add_template("report.html", include_str!("../../templates/report.html")).expect("built-in template parses");
    env.add_template("block.html", include_str!("../../templates/block.html")).expect("built-in template parses");
    env.add_template("style.css", include_str!("../../templates/style.css")).expect("built-in template parses");
    env.add_template("gallery.html", include_str!("../../templates/gallery.html")).expect("built-in template parses");
    env.add_template("difference.html", include_str!("../../templates/difference.html"))
        .expect("built-in template parses");
    env.add_template("difference-index.html", include_str!("../../templates/difference-index.html"))
        .expect("built-in template parses");
    env
}

/// The stylesheet shared by reports and the gallery, inlined into each page.
fn style(env: &Environment) -> Result<String> {
    env.get_template("style.css").and_then(|t| t.render(context! {})).map_err(|e| Error::Template(e.to_string()))
}

/// One report in the gallery.
#[derive(Debug, Serialize)]
pub struct GalleryEntry {
    /// Link relative to the gallery, e.g. `test-rig/index.html`.
    pub href: String,
    /// Spec file name.
    pub spec: String,
    /// Title.
    pub title: String,
    /// What it reproduces.
    pub reproduces: String,
    /// Number of analyses.
    pub analyses: usize,
    /// Failed analyses.
    pub failed: usize,
    /// Expectations passed.
    pub passed: usize,
    /// Expectations in all.
    pub total: usize,
}

/// How the gallery page begins (up to its generator line): an `index.html` that begins otherwise is not
/// gearlab's and is never replaced.
pub const GALLERY_SIGNATURE: &str = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<meta name=\"generator\" content=\"gearlab ";

/// The gallery page `reports/index.html`.
pub fn gallery(entries: &[GalleryEntry]) -> Result<String> {
    let env = env();
    let css = style(&env)?;
    env.get_template("gallery.html")
        .and_then(|t| {
            t.render(context! {
                version => env!("CARGO_PKG_VERSION"),
                date => today(),
                css => css,
                reports => minijinja::value::Serde(entries),
                passed => entries.iter().map(|e| e.passed).sum::<usize>(),
                total => entries.iter().map(|e| e.total).sum::<usize>(),
            })
        })
        .map_err(|e| Error::Template(format!("{e:#}")))
}

static STAMP: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Puts the generation date into reports (`--stamp`). Without it (and without `SOURCE_DATE_EPOCH`) a
/// report holds no date, so the same spec and the same gearlab give byte-identical folders.
pub fn set_stamp(on: bool) {
    STAMP.store(on, std::sync::atomic::Ordering::Relaxed);
}

/// The generation date (UTC) as YYYY-MM-DD when asked for: `SOURCE_DATE_EPOCH` (as reproducible-build
/// tools set it) or `--stamp` (today); otherwise none.
fn today() -> Option<String> {
    let epoch = std::env::var("SOURCE_DATE_EPOCH").ok().and_then(|s| s.parse::<i64>().ok());
    if epoch.is_none() && !STAMP.load(std::sync::atomic::Ordering::Relaxed) {
        return None;
    }
    let secs = epoch.unwrap_or_else(|| {
        std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map(|d| d.as_secs() as i64).unwrap_or(0)
    });
    // Civil from days (H. Hinnant's algorithm).
    let z = secs.div_euclid(86_400) + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let d = doy - (153 * mp + 2) / 5 + 1;
    let m = if mp < 10 { mp + 3 } else { mp - 9 };
    let y = yoe + era * 400 + i64::from(m <= 2);
    Some(format!("{y:04}-{m:02}-{d:02}"))
}

/// A folder name for an analysis id: ASCII letters, digits, `-` and `_` kept, anything else `-`; made
/// unique among the report's folders.
fn slug(id: &str, taken: &mut std::collections::BTreeSet<String>) -> String {
    let mut s: String =
        id.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' || c == '_' { c } else { '-' }).collect();
    while s.contains("--") {
        s = s.replace("--", "-");
    }
    let s = s.trim_matches('-').to_string();
    let base = match s.as_str() {
        "" => "analysis".to_string(),
        "gear" => "analysis-gear".to_string(),
        _ => s,
    };
    let mut name = base.clone();
    let mut k = 2;
    while !taken.insert(name.clone()) {
        name = format!("{base}-{k}");
        k += 1;
    }
    name
}

/// Renders the report's files: index.html, results.json, and per analysis (in a folder named by its id,
/// so no two analyses write the same path and adding one renames no other file)
/// `tables/<id>/table-K.csv`, `figures/<id>/figure-K-J.svg` with the numbers of each plot in
/// `figures/<id>/figure-K-J.csv`, and `files/<id>/…` (e.g. a simulated recording). The gear's own tables are
/// `tables/gear/`. Table and figure numbers in the page run through the report.
#[allow(clippy::too_many_lines)] // 133 lines: to be split (issue #34, item 7)
pub fn render(r: &Report) -> Result<Rendered> {
    let mut files = Vec::new();
    let (mut table_no, mut fig_no) = (0usize, 0usize);
    let mut table_view = |t: &Table, dir: &str, key: usize, files: &mut Vec<(String, Vec<u8>)>| {
        table_no += 1;
        let c = t.csv();
        let name = format!("tables/{dir}/table-{key}.csv");
        files.push((name.clone(), c.clone().into_bytes()));
        BlockView {
            kind: "table",
            text: String::new(),
            number: table_no,
            caption: t.caption.clone(),
            columns: t.labels(),
            rows: t.texts(),
            svgs: vec![],
            csv: name,
            files: vec![],
            data: vec![],
        }
    };
    let params = match &r.plant {
        crate::plan::Plant::Gear(g) => {
            vec![
                table_view(&gear_table(g), "gear", 1, &mut files),
                table_view(&parameter_table(g), "gear", 2, &mut files),
            ]
        }
        crate::plan::Plant::System(s) => vec![table_view(&system_table(s), "gear", 1, &mut files)],
        crate::plan::Plant::Train(t) => {
            let mut v: Vec<BlockView> = Vec::new();
            let mut key = 0;
            let mut push = |table: &Table, files: &mut Vec<(String, Vec<u8>)>| {
                key += 1;
                v.push(table_view(table, "gear", key, files));
            };
            for table in train::tables(t) {
                push(&table, &mut files);
            }
            for s in &t.stages {
                if let crate::model::train::StageKind::Planetary(p) = &s.kind {
                    for mut table in [gear_table(&p.gear), parameter_table(&p.gear)] {
                        table.caption = format!("Stage `{}`: {}", s.name, table.caption);
                        push(&table, &mut files);
                    }
                }
            }
            v
        }
        crate::plan::Plant::None => vec![],
    };
    let mut params = params;
    for (id, ext, caption, contents) in &r.recording_files {
        // Checked at validate time; checked again here so no id can name a file outside the folder.
        let stem = crate::input::names::file_stem(id)
            .map_err(|why| Error::Usage(format!("recording `{id}` cannot be written: {why}")))?;
        let name = format!("recordings/{stem}.{ext}");
        files.push((name.clone(), contents.clone()));
        params.push(BlockView::file(name.clone(), caption.clone()));
    }
    let mut data = data_files(None, &params);
    let mut taken = std::collections::BTreeSet::from(["gear".to_string()]);
    let mut sections = Vec::new();
    for a in &r.analyses {
        let dir = slug(&a.id, &mut taken);
        let (mut t_key, mut f_key) = (0usize, 0usize);
        let mut blocks = Vec::new();
        let passed = a.expectations.iter().filter(|c| c.pass).count();
        if !a.expectations.is_empty() {
            let t = crate::expect::table(&a.expectations);
            blocks.push(table_view(&t, &dir, 0, &mut files));
        }
        if let Ok(out) = &a.result {
            for b in &out.blocks {
                blocks.push(match b {
                    Block::Text(t) => BlockView::text(t.clone()),
                    Block::Table(t) => {
                        t_key += 1;
                        table_view(t, &dir, t_key, &mut files)
                    }
                    Block::File { path, caption, contents } => {
                        let name = format!("files/{dir}/{path}");
                        files.push((name.clone(), contents.clone()));
                        BlockView::file(name, caption.clone())
                    }
                    // No figure asked for (e.g. `shapes: []`): nothing to say.
                    Block::Figures { plots, .. } if plots.is_empty() => continue,
                    Block::Figures { caption, plots } if !plots.iter().any(plot::Plot::shows_data) => BlockView::text(
                        format!("{caption}: no point falls inside the figure's range, so the figure is not drawn."),
                    ),
                    Block::Figures { caption, plots } => {
                        // A panel with nothing inside its range is not drawn.
                        let plots: Vec<&plot::Plot> = plots.iter().filter(|p| p.shows_data()).collect();
                        fig_no += 1;
                        f_key += 1;
                        let svgs: Vec<String> = plots.iter().map(|p| plot::svg(p)).collect();
                        let stem = |j: usize| format!("figures/{dir}/figure-{f_key}-{}", j + 1);
                        let names: Vec<String> = (0..svgs.len()).map(|j| format!("{}.svg", stem(j))).collect();
                        let data: Vec<String> = (0..svgs.len()).map(|j| format!("{}.csv", stem(j))).collect();
                        for (n, s) in names.iter().zip(&svgs) {
                            files.push((n.clone(), s.clone().into_bytes()));
                        }
                        for (n, p) in data.iter().zip(plots) {
                            files.push((n.clone(), plot::data_csv(p).into_bytes()));
                        }
                        BlockView {
                            kind: "figures",
                            text: String::new(),
                            number: fig_no,
                            caption: caption.clone(),
                            columns: vec![],
                            rows: vec![],
                            svgs,
                            csv: String::new(),
                            files: names,
                            data,
                        }
                    }
                });
            }
        }
        data.extend(data_files(Some(&a.id), &blocks));
        sections.push(SectionView {
            // The section's folder name is unique among the report's, so its anchor is too.
            anchor: format!("a-{dir}"),
            id: a.id.clone(),
            kind: a.kind.clone(),
            error: a.result.as_ref().err().map(|e| e.message.clone()),
            expect_passed: passed,
            expect_total: a.expectations.len(),
            blocks,
        });
    }
    let env = env();
    let css = style(&env)?;
    let html = env
        .get_template("report.html")
        .and_then(|t| {
            t.render(context! {
                title => &r.title,
                description => &r.description,
                reproduces => &r.reproduces,
                version => env!("CARGO_PKG_VERSION"),
                date => today(),
                spec_name => &r.spec_name,
                spec_text => &r.spec_text,
                spec_sha256 => &r.spec_sha256,
                expect_passed => r.expectation_counts().0,
                expect_total => r.expectation_counts().1,
                params => minijinja::value::Serde(&params),
                sections => minijinja::value::Serde(&sections),
                css => css,
                datatip => include_str!("../../templates/datatip.js"),
            })
        })
        .map_err(|e| Error::Template(format!("{e:#}")))?;
    let mut json = r.results_json_text();
    json.push('\n');
    files.insert(0, ("results.json".into(), json.into_bytes()));
    files.insert(0, ("index.html".into(), html.into_bytes()));
    Ok(Rendered { files, data })
}

/// The data CSVs of a section's blocks (its tables, each figure's panels, and files that are CSV tables),
/// with their captions.
fn data_files(analysis: Option<&str>, blocks: &[BlockView]) -> Vec<DataFile> {
    let file = |path: &String, caption: &String| DataFile {
        analysis: analysis.map(str::to_string),
        path: path.clone(),
        caption: caption.clone(),
    };
    blocks
        .iter()
        .flat_map(|b| match b.kind {
            "table" => vec![file(&b.csv, &b.caption)],
            "figures" => b.data.iter().map(|d| file(d, &b.caption)).collect(),
            // A file beside the report that is a table (a study's every case), its caption as the text.
            "file" if b.csv.ends_with(".csv") => vec![file(&b.csv, &b.text)],
            _ => vec![],
        })
        .collect()
}
