//! What `gearlab test` shows: the summary lines on the terminal, JUnit XML for CI, a JSON summary, and the
//! difference report (an HTML page per spec whose results moved, with the changed numbers in tables and
//! the changed figures drawn over their golden curves).

mod figures;

use super::{Rendered, Report};
use crate::error::{Error, Result};
use crate::expect::regression::{shown, Change, Comparison, Difference};
use minijinja::context;
use serde_json::{json, Value};
use std::path::PathBuf;

/// How many moved quantities the terminal and JUnit list per analysis.
pub const SHOWN: usize = 20;

/// One spec of `gearlab test`.
pub struct SpecTest {
    /// The spec file.
    pub spec: PathBuf,
    /// Its golden report folder.
    pub golden: PathBuf,
    /// Seconds to rerun and compare it.
    pub seconds: f64,
    /// The rerun and its comparison, or why there is none (the spec does not load, the golden report is
    /// not readable or missing).
    pub outcome: Result<Tested>,
}

/// A spec that was rerun.
pub struct Tested {
    /// The comparison with the golden results (`None`: there are none yet; only `--accept` writes them).
    pub comparison: Option<Comparison>,
    /// The golden results.
    pub golden: Option<Value>,
    /// The new results.
    pub new: Value,
    /// The new report (what `--accept` writes).
    pub report: Report,
    /// The run's inputs (the spec, its data files): never inside the report folder it writes.
    pub inputs: Vec<PathBuf>,
    /// Tolerances in force (rtol, atol) and the ignore entries.
    pub rtol: f64,
    /// Absolute floor.
    pub atol: f64,
    /// `regression.ignore` as written.
    pub ignored: Vec<String>,
}

/// A spec's verdict.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Every compared value holds.
    Holds,
    /// Some value moved.
    Moved,
    /// No golden report yet.
    NoGolden,
    /// The spec or its golden report could not be read or run.
    Error,
}

impl SpecTest {
    /// The spec's name (its file stem).
    pub fn name(&self) -> String {
        self.spec.file_stem().map(|s| s.to_string_lossy().to_string()).unwrap_or_default()
    }

    /// Its verdict.
    pub fn status(&self) -> Status {
        match &self.outcome {
            Err(_) => Status::Error,
            Ok(t) => match &t.comparison {
                None => Status::NoGolden,
                Some(c) if c.differences.is_empty() => Status::Holds,
                Some(_) => Status::Moved,
            },
        }
    }

    /// The lines `gearlab test` prints for it: `ok NAME`, or the moved quantities grouped by analysis.
    pub fn lines(&self) -> Vec<String> {
        let name = self.spec.display();
        match &self.outcome {
            Err(e) => vec![format!("ERROR  {name}: {e}")],
            Ok(t) => match &t.comparison {
                None => vec![format!(
                    "NEW    {name}: no golden report at {} (`gearlab test --accept {name}` writes it)",
                    self.golden.display()
                )],
                Some(c) => {
                    let mut v = Vec::new();
                    let n = c.differences.len();
                    if n == 0 {
                        v.push(format!("ok     {name} ({} numbers, {:.2} s)", c.numbers, self.seconds));
                    } else {
                        v.push(format!(
                            "MOVED  {name}: {n} difference{} from {}",
                            if n == 1 { "" } else { "s" },
                            self.golden.display()
                        ));
                        for (id, diffs) in grouped(c) {
                            v.push(format!("  {}", analysis_label(id, t)));
                            v.extend(diffs.iter().take(SHOWN).map(|d| format!("    {}", d.line())));
                            if diffs.len() > SHOWN {
                                v.push(format!("    … and {} more", diffs.len() - SHOWN));
                            }
                        }
                    }
                    if !c.schema.is_empty() {
                        v.push(format!(
                            "  note: the golden results were written by gearlab {} (this is {}): compared where both have a field; {} field{} on one side only: {}",
                            c.golden_version,
                            env!("CARGO_PKG_VERSION"),
                            c.schema.len(),
                            if c.schema.len() == 1 { " is" } else { "s are" },
                            c.schema.iter().take(5).cloned().collect::<Vec<_>>().join("; ")
                        ));
                    }
                    v
                }
            },
        }
    }
}

/// The differences grouped by analysis, in results order.
fn grouped(c: &Comparison) -> Vec<(Option<&str>, Vec<&Difference>)> {
    c.analyses()
        .into_iter()
        .map(|id| (id, c.differences.iter().filter(|d| d.analysis.as_deref() == id).collect()))
        .collect()
}

fn kind_of(t: &Tested, id: &str) -> String {
    let find = |v: &Value| {
        v.get("analyses")?.as_array()?.iter().find(|a| a["id"] == id)?.get("kind")?.as_str().map(str::to_string)
    };
    find(&t.new).or_else(|| t.golden.as_ref().and_then(find)).unwrap_or_default()
}

fn analysis_label(id: Option<&str>, t: &Tested) -> String {
    match id {
        None => "the report".into(),
        Some(id) => format!("{id} ({})", kind_of(t, id)),
    }
}

/// `--json`: a machine-readable summary of every spec.
pub fn json_summary(tests: &[SpecTest]) -> Value {
    let specs: Vec<Value> = tests
        .iter()
        .map(|s| {
            let status = match s.status() {
                Status::Holds => "ok",
                Status::Moved => "moved",
                Status::NoGolden => "no_golden",
                Status::Error => "error",
            };
            let mut o = json!({"spec": s.spec.display().to_string(), "golden": s.golden.display().to_string(),
                               "status": status, "seconds": s.seconds});
            match &s.outcome {
                Err(e) => o["error"] = json!(e.to_string()),
                Ok(t) => {
                    if let Some(c) = &t.comparison {
                        o["numbers"] = json!(c.numbers);
                        o["golden_version"] = json!(c.golden_version);
                        o["differences"] = json!(c.differences);
                        o["schema"] = json!(c.schema);
                    }
                    o["rtol"] = json!(t.rtol);
                    o["atol"] = json!(t.atol);
                    o["ignore"] = json!(t.ignored);
                }
            }
            o
        })
        .collect();
    let count = |st: Status| tests.iter().filter(|s| s.status() == st).count();
    json!({"gearlab_version": env!("CARGO_PKG_VERSION"), "specs": specs,
           "ok": count(Status::Holds), "moved": count(Status::Moved),
           "no_golden": count(Status::NoGolden), "errors": count(Status::Error)})
}

/// How JUnit XML from `gearlab test --junit` begins (after the XML declaration): a file that begins
/// otherwise is never replaced.
pub const JUNIT_SIGNATURE: &str = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<!-- gearlab test -->\n";

/// `--junit`: one test suite per spec, one test case per analysis (a failure lists its moved quantities),
/// plus a case for the report's own fields where they moved and one for a spec that could not run.
pub fn junit(tests: &[SpecTest]) -> Result<String> {
    use quick_junit::{NonSuccessKind, TestCase, TestCaseStatus, TestSuite};
    let mut report = quick_junit::Report::new("gearlab test");
    for s in tests {
        let mut suite = TestSuite::new(s.name());
        suite.set_time(std::time::Duration::from_secs_f64(s.seconds.max(0.0)));
        suite.add_property(("spec", s.spec.display().to_string().as_str()));
        suite.add_property(("golden", s.golden.display().to_string().as_str()));
        let failing = |message: String, body: String| {
            let mut st = TestCaseStatus::non_success(NonSuccessKind::Failure);
            st.set_message(message);
            st.set_description(body);
            st
        };
        match &s.outcome {
            Err(e) => {
                let mut st = TestCaseStatus::non_success(NonSuccessKind::Error);
                st.set_message(e.to_string());
                suite.add_test_case(TestCase::new("spec", st));
            }
            Ok(t) => {
                let ids: Vec<String> = t
                    .new
                    .get("analyses")
                    .and_then(Value::as_array)
                    .into_iter()
                    .flatten()
                    .filter_map(|a| a["id"].as_str().map(str::to_string))
                    .chain(t.comparison.iter().flat_map(|c| c.analyses().into_iter().flatten().map(str::to_string)))
                    .fold(Vec::new(), |mut v, id| {
                        if !v.contains(&id) {
                            v.push(id);
                        }
                        v
                    });
                let mut case = |name: &str, label: String, diffs: Vec<&Difference>| {
                    let status = match &t.comparison {
                        None => failing(
                            format!("no golden report at {}", s.golden.display()),
                            format!("`gearlab test --accept {}` writes it", s.spec.display()),
                        ),
                        Some(_) if diffs.is_empty() => TestCaseStatus::success(),
                        Some(_) => {
                            let mut body: Vec<String> = diffs.iter().take(SHOWN).map(|d| d.line()).collect();
                            if diffs.len() > SHOWN {
                                body.push(format!("… and {} more", diffs.len() - SHOWN));
                            }
                            failing(format!("{label}: {} moved", diffs.len()), body.join("\n"))
                        }
                    };
                    let mut tc = TestCase::new(name, status);
                    tc.set_classname(s.name());
                    suite.add_test_case(tc);
                };
                let diffs = |id: Option<&str>| -> Vec<&Difference> {
                    t.comparison
                        .iter()
                        .flat_map(|c| c.differences.iter().filter(move |d| d.analysis.as_deref() == id))
                        .collect()
                };
                if !diffs(None).is_empty() {
                    case("report", "the report".into(), diffs(None));
                }
                for id in &ids {
                    case(id, analysis_label(Some(id), t), diffs(Some(id)));
                }
            }
        }
        report.add_test_suite(suite);
    }
    let xml = report.to_string().map_err(|e| Error::Template(format!("JUnit XML: {e}")))?;
    let body = xml.strip_prefix("<?xml version=\"1.0\" encoding=\"UTF-8\"?>").unwrap_or(&xml).trim_start();
    Ok(format!("{JUNIT_SIGNATURE}{body}"))
}

/// One row of a difference table.
#[derive(serde::Serialize)]
struct Row {
    path: String,
    golden: String,
    new: String,
    change: String,
    moved: String,
}

fn row(d: &Difference) -> Row {
    let (golden, new) = match d.change {
        Change::Missing => ("present".into(), "—".into()),
        Change::Added => ("—".into(), "present".into()),
        _ => shown(&d.golden, &d.new),
    };
    let change = match (d.change, d.rel) {
        (_, Some(r)) => format!("{} %", crate::expect::regression::percent(r)),
        (Change::Moved, None) => "from 0".into(),
        (Change::Changed, _) => "changed".into(),
        (Change::Shape, _) => "length".into(),
        (Change::Missing, _) => "missing".into(),
        (Change::Added, _) => "added".into(),
    };
    let moved =
        if d.of > 1 { format!("{} of {} (most: [{}])", d.moved, d.of, d.index.unwrap_or(0)) } else { String::new() };
    Row { path: if d.path.is_empty() { "(the analysis)".into() } else { d.path.clone() }, golden, new, change, moved }
}

#[derive(serde::Serialize)]
struct Section {
    title: String,
    rows: Vec<Row>,
    /// Rows left out of the table (all are in the CSV).
    more: usize,
    figures: Vec<String>,
}

/// Rows a section's table shows (every difference is in the page's CSV).
const ROWS: usize = 40;

/// Every difference of a spec as a tidy CSV: one row per value or list, golden and new as stored.
fn differences_csv(c: &Comparison) -> String {
    let cell = |v: &Value| match v {
        Value::Number(n) => n.as_f64().map(crate::num::data_cell).unwrap_or_default(),
        Value::String(s) => crate::num::csv_cell(s),
        Value::Null => String::new(),
        other => crate::num::csv_cell(&other.to_string()),
    };
    let mut out = String::from("analysis,path,change,golden,new,relative_change,index,moved,of\n");
    for d in &c.differences {
        let change =
            serde_json::to_value(d.change).ok().and_then(|v| v.as_str().map(str::to_string)).unwrap_or_default();
        out.push_str(&format!(
            "{},{},{change},{},{},{},{},{},{}\n",
            crate::num::csv_cell(d.analysis.as_deref().unwrap_or("")),
            crate::num::csv_cell(&d.path),
            cell(&d.golden),
            cell(&d.new),
            d.rel.map(crate::num::data_cell).unwrap_or_default(),
            d.index.map(|i| i.to_string()).unwrap_or_default(),
            d.moved,
            d.of
        ));
    }
    out
}

#[derive(serde::Serialize)]
struct Entry {
    name: String,
    spec: String,
    status: &'static str,
    differences: usize,
    href: String,
}

fn analysis_of<'a>(v: Option<&'a Value>, id: &str) -> Option<&'a Value> {
    v?.get("analyses")?.as_array()?.iter().find(|a| a["id"] == id)
}

/// The page of one spec whose results moved (`csv`: the name of its CSV of every difference).
fn page(s: &SpecTest, t: &Tested, c: &Comparison, csv: &str) -> Result<String> {
    let env = super::env();
    let sections: Vec<Section> = grouped(c)
        .into_iter()
        .map(|(id, diffs)| {
            let figures = match id {
                Some(id) => {
                    figures::overlays(analysis_of(t.golden.as_ref(), id), analysis_of(Some(&t.new), id), &diffs)
                        .iter()
                        .map(crate::plot::svg)
                        .collect()
                }
                None => Vec::new(),
            };
            let more = diffs.len().saturating_sub(ROWS);
            Section {
                title: analysis_label(id, t),
                rows: diffs.iter().take(ROWS).map(|d| row(d)).collect(),
                more,
                figures,
            }
        })
        .collect();
    env.get_template("difference.html")
        .and_then(|tpl| {
            tpl.render(context! {
                version => env!("CARGO_PKG_VERSION"),
                css => super::style(&env).unwrap_or_default(),
                name => s.name(),
                spec => s.spec.display().to_string(),
                golden => s.golden.display().to_string(),
                golden_version => c.golden_version.clone(),
                title => t.new.get("title").and_then(Value::as_str).unwrap_or(""),
                differences => c.differences.len(),
                numbers => c.numbers,
                rtol => format!("{:e}", t.rtol),
                atol => format!("{:e}", t.atol),
                ignored => t.ignored.clone(),
                schema => c.schema.clone(),
                sections => minijinja::value::Serde(&sections),
                csv => csv,
            })
        })
        .map_err(|e| Error::Template(format!("{e:#}")))
}

/// `--report DIR`: an index page of every spec and a page per spec whose results moved.
pub fn difference_report(tests: &[SpecTest]) -> Result<Rendered> {
    let mut files = Vec::new();
    let mut entries = Vec::new();
    for (i, s) in tests.iter().enumerate() {
        let (status, n) = match (s.status(), &s.outcome) {
            (Status::Holds, _) => ("ok", 0),
            (Status::Moved, Ok(t)) => {
                let c = t.comparison.as_ref().ok_or_else(|| Error::Template("no comparison".into()))?;
                let stem = format!("{}-{}", i + 1, crate::num::snake(&s.name()));
                let (file, csv) = (format!("{stem}.html"), format!("{stem}.csv"));
                files.push((file.clone(), page(s, t, c, &csv)?.into_bytes()));
                files.push((csv, differences_csv(c).into_bytes()));
                entries.push(Entry {
                    name: s.name(),
                    spec: s.spec.display().to_string(),
                    status: "moved",
                    differences: c.differences.len(),
                    href: format!("./{file}"),
                });
                continue;
            }
            (Status::NoGolden, _) => ("no golden report", 0),
            _ => ("error", 0),
        };
        entries.push(Entry {
            name: s.name(),
            spec: s.spec.display().to_string(),
            status,
            differences: n,
            href: String::new(),
        });
    }
    let env = super::env();
    let index = env
        .get_template("difference-index.html")
        .and_then(|tpl| {
            tpl.render(context! {
                version => env!("CARGO_PKG_VERSION"),
                css => super::style(&env).unwrap_or_default(),
                specs => minijinja::value::Serde(&entries),
                moved => entries.iter().filter(|e| e.status == "moved").count(),
            })
        })
        .map_err(|e| Error::Template(format!("{e:#}")))?;
    files.push(("index.html".into(), index.into_bytes()));
    Ok(Rendered::files(files))
}
