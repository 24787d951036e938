//! `gearlab._native`: the thin PyO3 layer of the Python package. Everything numerical, every check and
//! every file written is the core crate's (the CLI's); this module moves text in and results out, releases
//! the GIL while the core works, and turns the core's errors into one exception type whose arguments the
//! Python layer (`gearlab/__init__.py`) maps onto `SpecError`, `AnalysisError` and `OutputError`.

use gearlab::error::Error;
use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use std::path::{Path, PathBuf};

create_exception!(
    _native,
    NativeError,
    PyException,
    "An error of the gearlab core: args are (kind, message, file, line, column, path, hint)."
);

/// The core's error as a Python exception: (kind, message, file, line, column, path, hint), with the
/// message exactly as the CLI prints it.
fn py_err(e: Error) -> PyErr {
    let message = e.to_string();
    let first = match &e {
        Error::Spec(d) => Some(d.as_ref().clone()),
        Error::Many(v) => v.iter().find_map(|x| match x {
            Error::Spec(d) => Some(d.as_ref().clone()),
            _ => None,
        }),
        _ => None,
    };
    let kind = match &e {
        Error::Spec(_) | Error::Many(_) => "spec",
        Error::Io { .. } | Error::Usage(_) => "output",
        _ => "analysis",
    };
    let (file, line, column, path, hint) = match first {
        Some(d) => (
            Some(d.file),
            (d.pos.line > 0).then_some(d.pos.line),
            (d.pos.line > 0).then_some(d.pos.column),
            (!d.path.is_empty()).then_some(d.path),
            d.hint,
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

/// A finished run: the core's report, kept to render or write on request.
#[pyclass(module = "gearlab._native")]
struct NativeReport {
    report: gearlab::report::Report,
    inputs: Vec<PathBuf>,
}

#[pymethods]
impl NativeReport {
    /// results.json's text, exactly as the CLI writes it.
    fn results_json(&self) -> String {
        self.report.results_json_text()
    }

    /// The ids of the analyses that failed, with their messages.
    fn failures(&self) -> Vec<(String, String)> {
        self.report.analyses.iter().filter_map(|a| a.result.as_ref().err().map(|e| (a.id.clone(), e.clone()))).collect()
    }

    /// index.html's text (self-contained: inline CSS and SVG).
    fn html(&self, py: Python<'_>) -> PyResult<String> {
        let rendered = py.detach(|| gearlab::report::render(&self.report)).map_err(py_err)?;
        let page = rendered.files.iter().find(|(n, _)| n == "index.html").map(|(_, b)| b.clone()).unwrap_or_default();
        Ok(String::from_utf8_lossy(&page).into_owned())
    }

    /// Writes the report folder with the CLI's safety: an existing folder is replaced only when it is a
    /// gearlab report (or empty), and never when it holds the spec or its data.
    fn write(&self, py: Python<'_>, out: &str) -> PyResult<String> {
        let out = PathBuf::from(out);
        py.detach(|| -> gearlab::error::Result<()> {
            gearlab::report::check_out(&out, &self.inputs)?;
            let rendered = gearlab::report::render(&self.report)?;
            gearlab::report::write(&rendered, &out)
        })
        .map_err(py_err)?;
        Ok(out.display().to_string())
    }
}

/// Plans and runs a spec's text (only the analyses named, when some are), with the GIL released; progress
/// lines on stderr when asked.
#[pyfunction]
#[pyo3(signature = (name, text, overrides, analyses=None, progress=false))]
fn run(
    py: Python<'_>,
    name: &str,
    text: String,
    overrides: Vec<(String, f64)>,
    analyses: Option<Vec<String>>,
    progress: bool,
) -> PyResult<NativeReport> {
    let name = PathBuf::from(name);
    let (report, inputs) = py
        .detach(move || -> gearlab::error::Result<_> {
            let mut plan = gearlab::plan_text(Path::new(&name), text, options(overrides))?;
            if let Some(ids) = &analyses {
                gearlab::select_analyses(&mut plan, ids)?;
            }
            gearlab::progress::set_always(progress);
            gearlab::progress::set_quiet(!progress);
            let report = gearlab::execute(&plan);
            gearlab::progress::set_always(false);
            Ok((report, plan.inputs()))
        })
        .map_err(py_err)?;
    Ok(NativeReport { report, inputs })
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
    m.add_function(wrap_pyfunction!(results_schema, m)?)?;
    m.add_class::<NativeReport>()?;
    Ok(())
}
