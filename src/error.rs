//! Typed errors of every stage. A [`Diagnostic`] says *where* (file, line, column and the field path),
//! *what*, and gives a `hint:`; only `main.rs` prints them or turns them into exit codes.

use std::fmt;
use std::path::PathBuf;

/// A position in a source file, 1-based; `line == 0` means "unknown".
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Pos {
    /// 1-based line.
    pub line: u64,
    /// 1-based column.
    pub column: u64,
}

impl Pos {
    /// Converts a serde-saphyr location.
    pub(crate) fn from_location(l: &serde_saphyr::Location) -> Pos {
        Pos { line: l.line(), column: l.column() }
    }
}

/// One error in a user's file, with enough context to fix it without reading the source code.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    /// The file the error is in.
    pub file: String,
    /// Where in that file.
    pub pos: Pos,
    /// The field path, e.g. `gear.carrier.mass` or `analyses[1].frame`.
    pub path: String,
    /// What is wrong (lowercase, no trailing period).
    pub message: String,
    /// What is allowed, or how to fix it.
    pub hint: Option<String>,
    /// The offending source line with a caret under the column, when known.
    pub snippet: Option<String>,
}

impl fmt::Display for Diagnostic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}", self.file)?;
        if self.pos.line > 0 {
            write!(f, ":{}:{}", self.pos.line, self.pos.column)?;
        }
        write!(f, ": ")?;
        if !self.path.is_empty() {
            write!(f, "`{}`: ", self.path)?;
        }
        write!(f, "{}", self.message)?;
        if let Some(s) = &self.snippet {
            write!(f, "\n{s}")?;
        }
        if let Some(h) = &self.hint {
            write!(f, "\n  hint: {h}")?;
        }
        Ok(())
    }
}

/// Every error gearlab returns.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The spec (or a data file) is malformed or asks for something impossible.
    #[error("{0}")]
    Spec(Box<Diagnostic>),
    /// Several independent errors in one spec, each located.
    #[error("{}", many(.0))]
    Many(Vec<Error>),
    /// A file could not be read or written.
    #[error("{path}: {what}: {source}")]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// What gearlab was doing.
        what: &'static str,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// A numerical method did not converge (an eigen-solver, an integrator, an optimiser).
    #[error("{message}")]
    NotConverged {
        /// The method, e.g. `eigensolver (real Schur)`, `integrator`, `Nelder–Mead`.
        method: &'static str,
        /// The iterations or steps it was allowed, where it counts them.
        iterations: Option<u64>,
        /// What happened, in words.
        message: String,
    },
    /// A matrix that must be invertible (or positive definite) is not.
    #[error("{message}")]
    Singular {
        /// Which matrix, e.g. `mass matrix`, `dynamic stiffness`, `open-loop receptance`.
        matrix: &'static str,
        /// What happened, in words.
        message: String,
    },
    /// An identification found no pole stable over the required successive orders.
    #[error("{message}")]
    NoStablePole {
        /// The band searched, Hz.
        band_hz: [f64; 2],
        /// The highest model order tried.
        max_order: usize,
        /// What happened and what to change, in words.
        message: String,
    },
    /// A response or a solution grew without bound or became non-finite.
    #[error("{0}")]
    Diverged(String),
    /// The data holds too little for the method (points in a band, frequency lines, tacho pulses, pairs).
    #[error("{0}")]
    InsufficientData(String),
    /// The method does not apply to this model or these inputs (a rigid-body mode where an impulse response
    /// must decay, no elastic mode, equations that do not match the unknowns).
    #[error("{0}")]
    Unsupported(String),
    /// A model parameter could not be set to a value (an optimiser's trial value, a study's case).
    #[error("{0}")]
    Parameter(String),
    /// An error in one place of a larger run: a study's case, a band, a frequency, an analysis.
    #[error("{place}: {source}")]
    At {
        /// Where, e.g. `case 3 (gear.sun.mass = 0.4)` or `band \`first\``.
        place: String,
        /// The error there.
        #[source]
        source: Box<Error>,
    },
    /// Something gearlab's checks should have made impossible (a bug in gearlab, not in the spec).
    #[error("{0}")]
    Internal(String),
    /// A report template failed to render (a bug in a template, not in the user's spec).
    #[error("report template: {0}")]
    Template(String),
    /// The command line asks for something impossible (e.g. shards that do not fit together).
    #[error("{0}")]
    Usage(String),
    /// One or more expectations of `expect:` blocks failed; the report was still written.
    #[error("{0} expectation(s) failed; see the report")]
    ExpectationsFailed(usize),
    /// One or more analyses failed; the report was still written.
    #[error("{0} analysis(es) failed; see the report")]
    AnalysesFailed(usize),
}

impl Error {
    /// A data file's located error with the spec field that named the file (`recordings[0].file`), where
    /// the reader left the field out; other errors unchanged.
    pub(crate) fn in_field(self, field: impl FnOnce() -> String) -> Error {
        match self {
            Error::Spec(mut d) if d.path.is_empty() => {
                d.path = field();
                Error::Spec(d)
            }
            other => other,
        }
    }

    /// [`Error::NotConverged`].
    pub fn not_converged(method: &'static str, iterations: Option<u64>, message: impl Into<String>) -> Error {
        Error::NotConverged { method, iterations, message: message.into() }
    }

    /// [`Error::Singular`].
    pub fn singular(matrix: &'static str, message: impl Into<String>) -> Error {
        Error::Singular { matrix, message: message.into() }
    }

    /// This error at a place of a larger run (a case, a band, an analysis).
    pub fn at(self, place: impl Into<String>) -> Error {
        Error::At { place: place.into(), source: Box::new(self) }
    }

    /// The words [`Error::kind`] gives for an error that can stop one analysis (all but the two run-level
    /// summaries, `expectations_failed` and `analyses_failed`): the results schema's `failure` values, and
    /// the Python package's exception classes.
    pub const FAILURE_KINDS: &'static [&'static str] = &[
        "not_converged",
        "singular",
        "no_stable_pole",
        "diverged",
        "insufficient_data",
        "unsupported",
        "parameter",
        "internal",
        "spec",
        "io",
        "template",
        "usage",
    ];

    /// What kind of error this is, as one word for callers that tell them apart (the Python package's
    /// exception classes, results.json's `failure`): the kind of the innermost error of an [`Error::At`].
    pub fn kind(&self) -> &'static str {
        match self {
            Error::Spec(_) | Error::Many(_) => "spec",
            Error::Io { .. } => "io",
            Error::NotConverged { .. } => "not_converged",
            Error::Singular { .. } => "singular",
            Error::NoStablePole { .. } => "no_stable_pole",
            Error::Diverged(_) => "diverged",
            Error::InsufficientData(_) => "insufficient_data",
            Error::Unsupported(_) => "unsupported",
            Error::Parameter(_) => "parameter",
            Error::At { source, .. } => source.kind(),
            Error::Internal(_) => "internal",
            Error::Template(_) => "template",
            Error::Usage(_) => "usage",
            Error::ExpectationsFailed(_) => "expectations_failed",
            Error::AnalysesFailed(_) => "analyses_failed",
        }
    }

    /// Shorthand for an I/O error.
    pub(crate) fn io(path: impl Into<PathBuf>, what: &'static str, source: std::io::Error) -> Error {
        Error::Io { path: path.into(), what, source }
    }
}

fn many(errors: &[Error]) -> String {
    let list: Vec<String> = errors.iter().map(|e| e.to_string()).collect();
    format!("{}\n\n{} errors in the spec", list.join("\n\nerror: "), errors.len())
}

/// The result type of the library.
pub type Result<T, E = Error> = std::result::Result<T, E>;

/// Renders `line` of `source` with a caret under `column`, compiler style.
/// Characters of the line shown on either side of an error's column.
const SNIPPET_HALF_WIDTH: usize = 100;

pub(crate) fn snippet(source: &str, pos: Pos) -> Option<String> {
    if pos.line == 0 {
        return None;
    }
    let line = source.lines().nth(pos.line as usize - 1)?;
    let num = pos.line.to_string();
    let pad = " ".repeat(num.len());
    // A long line (a 100 MB list on one line) is shown around the column only, `…` where it is cut.
    let col = pos.column.saturating_sub(1) as usize;
    let count = line.chars().count();
    let (from, to) = if count <= 2 * SNIPPET_HALF_WIDTH {
        (0, count)
    } else {
        let from = col.saturating_sub(SNIPPET_HALF_WIDTH).min(count.saturating_sub(2 * SNIPPET_HALF_WIDTH));
        (from, (from + 2 * SNIPPET_HALF_WIDTH).min(count))
    };
    let cut: String = line.chars().skip(from).take(to - from).collect();
    let text = format!("{}{cut}{}", if from > 0 { "…" } else { "" }, if to < count { "…" } else { "" });
    let caret_at: usize = usize::from(from > 0)
        + line.chars().skip(from).take(col.saturating_sub(from)).map(|c| if c == '\t' { 4 } else { 1 }).sum::<usize>();
    let shown = text.replace('\t', "    ");
    Some(format!("{pad} |\n{num} | {shown}\n{pad} | {}^", " ".repeat(caret_at)))
}
