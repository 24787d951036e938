//! `gearlab._native`: the thin PyO3 layer of the Python package. Everything numerical, every check and
//! every file written is the core crate's (the CLI's); this module moves text in and results out, runs the
//! core on a thread and a thread pool of the run's own (so the GIL is free, Ctrl-C stops the run within a
//! loop step, and a process made by `fork` computes with fresh threads), and turns the core's errors into
//! one exception type whose arguments the Python layer (`gearlab/__init__.py`) maps onto `SpecError`,
//! `AnalysisError` and `OutputError`.

use gearlab::error::Error;
use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use std::path::{Path, PathBuf};

mod files;
mod matrices;

create_exception!(
    _native,
    NativeError,
    PyException,
    "An error of the gearlab core: args are (kind, message, file, line, column, path, hint)."
);

/// The longest message handed to Python, in characters: a spec of one 100 MB line must not give an
/// exception of 100 MB (the core already cuts snippets; this bounds anything else that quotes input).
const MAX_MESSAGE_CHARS: usize = 4000;

/// `s` cut to `max` characters (on a character boundary), saying how much was cut.
fn bounded(s: String, max: usize) -> String {
    match s.char_indices().nth(max) {
        None => s,
        Some((i, _)) => format!("{}… ({} more characters)", &s[..i], s[i..].chars().count()),
    }
}

/// The core's error as a Python exception: (kind, message, file, line, column, path, hint), with the
/// message as the CLI prints it (bounded in length).
pub(crate) fn py_err(e: Error) -> PyErr {
    let message = bounded(e.to_string(), MAX_MESSAGE_CHARS);
    let first = match &e {
        Error::Spec(d) => Some(d.as_ref().clone()),
        Error::Many(v) => v.iter().find_map(|x| match x {
            Error::Spec(d) => Some(d.as_ref().clone()),
            _ => None,
        }),
        _ => None,
    };
    // The kind of error, one word (`spec`, `io`, `usage`, `not_converged`, `singular`, …): the package's
    // exception class.
    let kind = e.kind();
    let (file, line, column, path, hint) = match first {
        Some(d) => (
            Some(d.file),
            (d.pos.line > 0).then_some(d.pos.line),
            (d.pos.line > 0).then_some(d.pos.column),
            (!d.path.is_empty()).then_some(d.path),
            d.hint.map(|h| bounded(h, MAX_MESSAGE_CHARS)),
        ),
        None => (None, None, None, None, None),
    };
    NativeError::new_err((kind, message, file, line, column, path, hint))
}

fn options(overrides: Vec<(String, f64)>) -> gearlab::spec::CheckOptions {
    gearlab::spec::CheckOptions { overrides, ..Default::default() }
}

/// Validates a spec's text; returns results-free facts about it as JSON: its title, its analyses (id and
/// kind) and its warnings.
#[pyfunction]
fn check(py: Python<'_>, name: &str, text: String, overrides: Vec<(String, f64)>) -> PyResult<String> {
    let name = PathBuf::from(name);
    py.detach(move || {
        let plan = gearlab::plan_text(&name, text, options(overrides))?;
        let analyses: Vec<serde_json::Value> =
            plan.analyses.iter().map(|a| serde_json::json!({"id": a.id, "kind": a.kind})).collect();
        Ok(serde_json::json!({"title": plan.title, "analyses": analyses, "warnings": plan.warnings}).to_string())
    })
    .map_err(py_err)
}

/// What a report holds: the core's report (rendered on request), or its rendered files (a report that
/// came back through pickle).
enum Held {
    Live(Box<gearlab::report::Report>),
    Stored { files: Vec<(String, Vec<u8>)>, data: Vec<DataFile>, json: String, failures: Vec<(String, String)> },
}

/// A data CSV of a report as Python takes it: (analysis id or None for the gear's tables, path, caption).
type DataFile = (Option<String>, String, String);

/// A finished run: its report, kept to render or write on request, and the files it read (resolved when
/// it ran, so a later change of the working folder cannot hide them from the write's check).
#[pyclass(module = "gearlab._native")]
struct NativeReport {
    held: Held,
    inputs: Vec<PathBuf>,
}

impl NativeReport {
    fn rendered(&self) -> gearlab::error::Result<gearlab::report::Rendered> {
        match &self.held {
            Held::Live(r) => gearlab::report::render(r),
            Held::Stored { files, data, .. } => Ok(gearlab::report::Rendered {
                files: files.clone(),
                data: data
                    .iter()
                    .map(|(analysis, path, caption)| gearlab::report::DataFile {
                        analysis: analysis.clone(),
                        path: path.clone(),
                        caption: caption.clone(),
                    })
                    .collect(),
            }),
        }
    }
}

#[pymethods]
impl NativeReport {
    /// A report from its rendered files, its data index, results.json's text, its failures and its inputs
    /// (pickle).
    #[new]
    fn new(
        files: Vec<(String, Vec<u8>)>,
        data: Vec<DataFile>,
        json: String,
        failures: Vec<(String, String)>,
        inputs: Vec<String>,
    ) -> NativeReport {
        NativeReport {
            held: Held::Stored { files, data, json, failures },
            inputs: inputs.into_iter().map(PathBuf::from).collect(),
        }
    }

    /// results.json's text, exactly as the CLI writes it (formed with the GIL released: a large result
    /// takes a while, and other threads go on).
    fn results_json(&self, py: Python<'_>) -> String {
        match &self.held {
            Held::Live(r) => py.detach(|| r.results_json_text()),
            Held::Stored { json, .. } => json.clone(),
        }
    }

    /// The report's title and its analyses: (id, kind), in the spec's order (None for a report that came
    /// back through pickle: its results.json says).
    fn outline(&self) -> Option<(String, Vec<(String, String)>)> {
        match &self.held {
            Held::Live(r) => {
                Some((r.title.clone(), r.analyses.iter().map(|a| (a.id.clone(), a.kind.clone())).collect()))
            }
            Held::Stored { .. } => None,
        }
    }

    /// One analysis's object of results.json, as text (None for a report that came back through pickle).
    fn analysis_json(&self, py: Python<'_>, id: &str) -> Option<String> {
        match &self.held {
            Held::Live(r) => py.detach(|| {
                r.analyses.iter().find(|a| a.id == id).map(|a| serde_json::to_string(&a.json()).unwrap_or_default())
            }),
            Held::Stored { .. } => None,
        }
    }

    /// The ids of the analyses that failed, with their messages.
    fn failures(&self) -> Vec<(String, String)> {
        match &self.held {
            Held::Live(r) => r
                .analyses
                .iter()
                .filter_map(|a| a.result.as_ref().err().map(|e| (a.id.clone(), e.message.clone())))
                .collect(),
            Held::Stored { failures, .. } => failures.clone(),
        }
    }

    /// The rendered files of the report folder: (relative path, bytes).
    fn files<'py>(&self, py: Python<'py>) -> PyResult<Vec<(String, Bound<'py, PyBytes>)>> {
        let rendered = py.detach(|| self.rendered()).map_err(py_err)?;
        Ok(rendered.files.into_iter().map(|(n, b)| (n, PyBytes::new(py, &b))).collect())
    }

    /// The rendered files and, from the same rendering, the data CSVs among them: (analysis id or None for
    /// the gear's tables, path, caption).
    #[allow(clippy::type_complexity)] // the pair Python unpacks
    fn files_and_data<'py>(&self, py: Python<'py>) -> PyResult<(Vec<(String, Bound<'py, PyBytes>)>, Vec<DataFile>)> {
        let rendered = py.detach(|| self.rendered()).map_err(py_err)?;
        let data = rendered.data.into_iter().map(|d| (d.analysis, d.path, d.caption)).collect();
        Ok((rendered.files.into_iter().map(|(n, b)| (n, PyBytes::new(py, &b))).collect(), data))
    }

    /// The inputs (absolute paths) the write is checked against.
    fn inputs(&self) -> Vec<String> {
        self.inputs.iter().map(|p| p.display().to_string()).collect()
    }

    /// index.html's text (self-contained: inline CSS and SVG).
    fn html(&self, py: Python<'_>) -> PyResult<String> {
        let rendered = py.detach(|| self.rendered()).map_err(py_err)?;
        let page = rendered.files.iter().find(|(n, _)| n == "index.html").map(|(_, b)| b.clone()).unwrap_or_default();
        Ok(String::from_utf8_lossy(&page).into_owned())
    }

    /// Writes the report folder with the CLI's safety: an existing folder is replaced only when it is a
    /// gearlab report (or empty), and never when it holds the spec or its data.
    fn write(&self, py: Python<'_>, out: &str) -> PyResult<String> {
        let out = PathBuf::from(out);
        py.detach(|| -> gearlab::error::Result<()> {
            gearlab::report::check_out(&out, &self.inputs)?;
            let rendered = self.rendered()?;
            gearlab::report::write(&rendered, &out)
        })
        .map_err(py_err)?;
        Ok(out.display().to_string())
    }
}

/// The inputs of a plan that are files now, as absolute resolved paths (a spec given as text has no file).
fn resolved_inputs(plan: &gearlab::spec::Plan) -> Vec<PathBuf> {
    plan.inputs().iter().filter_map(|p| p.canonicalize().ok()).collect()
}

/// What the run thread sends back.
type Outcome = std::thread::Result<gearlab::error::Result<(gearlab::report::Report, Vec<PathBuf>)>>;

/// Plans and runs a spec's text (only the analyses named, when some are), on a thread of its own with a
/// thread pool of its own: the GIL is released, Ctrl-C (any Python signal handler's exception) stops the
/// run at its next loop step and is raised here, and after `fork` the child builds its own threads. With
/// `out`, the output folder is checked before anything is computed. Progress lines on stderr when asked.
#[pyfunction]
#[pyo3(signature = (name, text, overrides, analyses=None, progress=false, out=None, watch=None))]
#[allow(clippy::too_many_arguments)] // the Python call's keywords, one each
fn run(
    py: Python<'_>,
    name: &str,
    text: String,
    overrides: Vec<(String, f64)>,
    analyses: Option<Vec<String>>,
    progress: bool,
    out: Option<String>,
    watch: Option<Bound<'_, PyAny>>,
) -> PyResult<NativeReport> {
    let name = PathBuf::from(name);
    let cancel =
        if watch.is_some() { gearlab::progress::Cancel::watched() } else { gearlab::progress::Cancel::default() };
    // What the watcher was last told, so it hears of each change once.
    let mut told: Vec<(String, usize, usize)> = Vec::new();
    let (tx, rx) = std::sync::mpsc::channel::<Outcome>();
    // Waited on with the GIL released, so shared with the waiting closure behind a lock.
    let rx = std::sync::Mutex::new(rx);
    let token = cancel.clone();
    let worker = std::thread::Builder::new()
        .name("gearlab-run".into())
        .spawn(move || {
            token.enter();
            let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| -> gearlab::error::Result<_> {
                let mut plan = gearlab::plan_text(Path::new(&name), text, options(overrides))?;
                if let Some(ids) = &analyses {
                    gearlab::select_analyses(&mut plan, ids)?;
                }
                let inputs = resolved_inputs(&plan);
                if let Some(out) = &out {
                    gearlab::report::check_out(Path::new(out), &inputs)?;
                }
                gearlab::progress::set_always(progress);
                gearlab::progress::set_quiet(!progress);
                let pool_token = token.clone();
                let pool = rayon::ThreadPoolBuilder::new()
                    .thread_name(|k| format!("gearlab-{k}"))
                    .start_handler(move |_| pool_token.enter())
                    .build()
                    .map_err(|e| Error::Usage(format!("cannot start the run's threads: {e}")))?;
                let report = pool.install(|| gearlab::execute(&plan));
                gearlab::progress::set_always(false);
                Ok((report, inputs))
            }));
            let _ = tx.send(outcome);
        })
        .map_err(|e| py_err(Error::Usage(format!("cannot start the run's thread: {e}"))))?;
    let outcome = loop {
        match py.detach(|| {
            rx.lock().map_or(Err(std::sync::mpsc::RecvTimeoutError::Disconnected), |r| {
                r.recv_timeout(std::time::Duration::from_millis(50))
            })
        }) {
            Ok(o) => break o,
            Err(std::sync::mpsc::RecvTimeoutError::Timeout) => {
                let heard = match &watch {
                    Some(w) => tell(w, &cancel, &mut told),
                    None => Ok(()),
                };
                if let Err(interrupt) = py.check_signals().and(heard) {
                    // Stop the run at its next step and wait for its threads: nothing is left running
                    // or half-written when the exception reaches the caller.
                    cancel.set();
                    py.detach(|| {
                        let _ = worker.join();
                    });
                    return Err(interrupt);
                }
            }
            Err(std::sync::mpsc::RecvTimeoutError::Disconnected) => {
                return Err(py_err(Error::Internal("the run's thread ended without a result".into())));
            }
        }
    };
    let _ = worker.join();
    if let (Some(w), Ok(Ok(_))) = (&watch, &outcome) {
        tell(w, &cancel, &mut told)?;
    }
    match outcome {
        Ok(Ok((report, inputs))) => Ok(NativeReport { held: Held::Live(Box::new(report)), inputs }),
        Ok(Err(e)) => Err(py_err(e)),
        Err(payload) => {
            let what = payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_else(|| "an internal error".into());
            Err(py_err(Error::Internal(format!("the run stopped on an internal error (a bug in gearlab): {what}"))))
        }
    }
}

/// Calls the watcher with every loop's (label, done, steps) when something changed since it was last told;
/// its exception stops the run like Ctrl-C.
fn tell(
    watch: &Bound<'_, PyAny>,
    cancel: &gearlab::progress::Cancel,
    told: &mut Vec<(String, usize, usize)>,
) -> PyResult<()> {
    let now = cancel.progress();
    if now != *told {
        watch.call1((now.clone(),))?;
        *told = now;
    }
    Ok(())
}

/// The model of a spec (its gear, train or system), checked as `run` checks it.
#[pyfunction]
fn model(py: Python<'_>, name: &str, text: String, overrides: Vec<(String, f64)>) -> PyResult<matrices::NativeModel> {
    let name = PathBuf::from(name);
    py.detach(move || {
        let plan = gearlab::plan_text(&name, text, options(overrides))?;
        matrices::NativeModel::of(&plan)
    })
    .map_err(py_err)
}

/// The JSON Schema of the spec (draft-07), as text (what editors validate specs with).
#[pyfunction]
fn spec_schema() -> String {
    gearlab::schema()
}

/// The JSON Schema of results.json (draft-07), as text.
#[pyfunction]
fn results_schema() -> String {
    serde_json::to_string(&gearlab::analysis::results_schema()).unwrap_or_default()
}

/// The module.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("NativeError", m.py().get_type::<NativeError>())?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(check, m)?)?;
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(model, m)?)?;
    m.add_function(wrap_pyfunction!(files::read, m)?)?;
    m.add_function(wrap_pyfunction!(results_schema, m)?)?;
    m.add_function(wrap_pyfunction!(spec_schema, m)?)?;
    m.add_class::<NativeReport>()?;
    m.add_class::<matrices::NativeModel>()?;
    Ok(())
}
