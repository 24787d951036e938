//! Stage 1: the spec. YAML-facing types (`*Spec`, unknown keys rejected, values carrying their source
//! position), [`load`] to parse a file, and [`check`] to validate it once into a [`Plan`] that the rest
//! of the pipeline trusts.

pub(crate) mod analyses;
mod gear;
pub mod gear_test;
pub mod recordings;
pub mod run_up;
mod simulated;
mod stage;
mod system;
mod train;

pub use crate::input::validate_params;
pub use crate::input::{budget, closest, values, CheckCtx, Plant, Source, S};
pub use analyses::{AnalysisSpec, OverSpec};
pub use gear::GearSpec;
pub use system::SystemSpec;
pub use train::TrainSpec;

use crate::analysis::Analysis;
use crate::error::{Error, Pos, Result};
use crate::model::GearParams;
use serde::Deserialize;

use std::cell::RefCell;
use std::path::{Path, PathBuf};

/// The largest number of planets a spec may ask for.
pub use crate::model::MAX_PLANETS;

/// The whole spec file.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct SpecFile {
    /// Report title.
    pub title: S<String>,
    /// Free text shown under the title.
    #[serde(default)]
    pub description: Option<String>,
    /// What the spec reproduces (thesis table or figure), shown in the report.
    #[serde(default)]
    pub reproduces: Option<String>,
    /// The gear.
    #[serde(default)]
    pub gear: Option<GearSpec>,
    /// A plain M, C, K system instead of a gear (section 7.1.1).
    #[serde(default)]
    pub system: Option<SystemSpec>,
    /// A gear train: planetary and parallel stages, lumped inertias and shafts, instead of one `gear:`.
    #[serde(default)]
    pub train: Option<TrainSpec>,
    /// Measured or simulated recordings.
    #[serde(default)]
    pub recordings: Vec<recordings::RecordingSpec>,
    /// The analyses to run, in order.
    pub analyses: Vec<AnalysisSpec>,
    /// The work budget (memory, floating-point work, data-file size) over the defaults.
    #[serde(default)]
    pub limits: Option<budget::LimitsSpec>,
    /// How `gearlab test` compares this spec's report with its golden report: tolerances and quantities
    /// left out.
    #[serde(default)]
    pub regression: Option<crate::expect::regression::RegressionSpec>,
}

/// One analysis, validated.
pub struct PlannedAnalysis {
    /// The user's id (unique in the spec).
    pub id: String,
    /// The kind name.
    pub kind: String,
    /// `over`: the parameter path and its values.
    pub over: Option<(String, Vec<f64>)>,
    /// The analysis itself.
    pub analysis: Box<dyn Analysis>,
    /// Its `expect:` block.
    pub expect: Option<crate::expect::Expectations>,
    /// With `stage:` on a train: the stage's id and the stage alone as a gear, which it runs on.
    pub stage: Option<(String, Plant)>,
}

/// A validated spec: what `run` executes.
pub struct Plan {
    /// Where it came from.
    pub source: Source,
    /// Title.
    pub title: String,
    /// Description.
    pub description: Option<String>,
    /// What it reproduces.
    pub reproduces: Option<String>,
    /// The gear, or a plain system.
    pub plant: Plant,
    /// The loaded recordings.
    pub recordings: Vec<crate::recording::Recording>,
    /// The analyses.
    pub analyses: Vec<PlannedAnalysis>,
    /// The work budget in force.
    pub limits: budget::Limits,
    /// Warnings (deprecated spellings), each `file:line:col: `path`: message`.
    pub warnings: Vec<String>,
    /// The data files the analyses name, read once while the spec was checked.
    pub files: crate::input::files::Loaded,
    /// The analyses run (`None`: all); the others stay in the plan, so an analysis that takes another's
    /// result (an estimated FRF, an identification) still finds it.
    pub run_only: Option<Vec<String>>,
    /// How `gearlab test` compares its report with the golden one.
    pub regression: crate::expect::regression::Regression,
}

impl crate::analysis::Peers for Plan {
    fn analysis(&self, id: &str) -> Option<&dyn Analysis> {
        self.analyses.iter().find(|a| a.id == id).map(|a| a.analysis.as_ref())
    }
}

impl Plan {
    /// Every file the plan reads: the spec, recordings and data files of analyses.
    pub fn inputs(&self) -> Vec<PathBuf> {
        let mut v = vec![self.source.path.clone()];
        v.extend(self.recordings.iter().filter_map(|r| r.file.clone()));
        for a in &self.analyses {
            v.extend(a.analysis.inputs(&self.source.path));
        }
        v
    }

    /// The gear, if the spec describes one.
    pub fn gear(&self) -> Option<&GearParams> {
        match &self.plant {
            Plant::Gear(g) => Some(g),
            _ => None,
        }
    }

    /// The train, if the spec describes one.
    pub fn train(&self) -> Option<&crate::model::train::TrainParams> {
        match &self.plant {
            Plant::Train(t) => Some(t),
            _ => None,
        }
    }
}

/// Reads and parses a spec file.
pub fn load(path: &Path) -> Result<(Source, SpecFile)> {
    let text = read_text(path, budget::MAX_SPEC_BYTES, "spec")?;
    let source = Source { path: path.to_path_buf(), text };
    let spec = parse(&source)?;
    Ok((source, spec))
}

/// Reads a text file that must be a regular file of at most `max` bytes (a FIFO, a device or a folder is
/// refused before it is opened, so nothing blocks or reads without end).
pub fn read_text(path: &Path, max: u64, what: &'static str) -> Result<String> {
    use std::io::Read;
    let meta = std::fs::metadata(path).map_err(|e| Error::io(path, "cannot read the spec", e))?;
    if !meta.is_file() {
        return Err(Error::Usage(format!(
            "{}: the {what} is not a regular file (a folder, FIFO or device); give a file",
            path.display()
        )));
    }
    let f = std::fs::File::open(path).map_err(|e| Error::io(path, "cannot read the spec", e))?;
    let mut bytes = Vec::new();
    f.take(max + 1).read_to_end(&mut bytes).map_err(|e| Error::io(path, "cannot read the spec", e))?;
    if bytes.len() as u64 > max {
        return Err(Error::Usage(format!(
            "{}: the {what} is larger than {} MiB; a spec is a short text file",
            path.display(),
            max >> 20
        )));
    }
    String::from_utf8(bytes).map_err(|_| Error::Usage(format!("{}: the {what} is not UTF-8 text", path.display())))
}

/// Parses spec text (YAML) into [`SpecFile`], with errors carrying file, line, column and field path.
/// Every block with an error is reported in one run (as a compiler does): after an error, the block that
/// holds it — an item of a top-level list (`analyses`, `recordings`) or else a top-level key — is set aside
/// (its lines read as comments, so every line keeps its number) and the rest is parsed again, up to
/// [`MAX_PARSE_ERRORS`] errors. Errors within one block are reported one at a time.
pub fn parse(source: &Source) -> Result<SpecFile> {
    let first = match parse_once(source) {
        Ok(spec) => return Ok(spec),
        Err(e) => e,
    };
    let mut errors = vec![first];
    let mut text = source.text.clone();
    // The lines of the blocks set aside, and the top-level key lines above them: an error there follows
    // from the setting aside (a list left empty), not from the user's text.
    let mut aside: Vec<Aside> = Vec::new();
    while errors.len() < MAX_PARSE_ERRORS {
        // Only after an error in the data (a wrong type, an unknown or missing field) is the rest still
        // YAML that reads as the user meant; after a syntax error it is not.
        let Some(line) = errors.last().filter(|e| is_data_error(e)).and_then(error_line) else { break };
        let Some((masked, block)) = mask_block(&text, line) else { break };
        text = masked;
        aside.push(block);
        match parse_once(&Source { path: source.path.clone(), text: text.clone() }) {
            Ok(_) => break,
            Err(e) => {
                let follows = !is_data_error(&e)
                    || error_line(&e)
                        .is_none_or(|l| aside.iter().any(|a| l == a.top + 1 || (a.from + 1..=a.to).contains(&l)));
                if follows {
                    break;
                }
                // Positions and snippets are of the user's own text (the masked lines are comments).
                let e = match e {
                    Error::Spec(mut d) => {
                        d.snippet = crate::error::snippet(&source.text, d.pos);
                        d.path = unshift(&d.path, &aside);
                        Error::Spec(d)
                    }
                    other => other,
                };
                if errors.iter().any(|x| x.to_string() == e.to_string()) {
                    break;
                }
                errors.push(e);
            }
        }
    }
    if errors.len() == 1 {
        return Err(errors.remove(0));
    }
    Err(Error::Many(errors))
}

/// Whether a parse error is one of the data, at a field (not of the YAML's syntax, not of the document).
fn is_data_error(e: &Error) -> bool {
    let Error::Spec(d) = e else { return false };
    let data = [
        "unknown field",
        "missing field",
        "invalid type",
        "invalid value",
        "invalid length",
        "unknown variant",
        "expected a number",
        "expected a whole number",
        "expected a single value",
        "unknown analysis kind",
    ];
    !d.path.is_empty() && d.path != "." && data.iter().any(|p| d.message.starts_with(p))
}

/// The most parse errors one run reports.
pub const MAX_PARSE_ERRORS: usize = 20;

/// The 1-based line of a located spec error.
fn error_line(e: &Error) -> Option<usize> {
    match e {
        Error::Spec(d) if d.pos.line > 0 => Some(d.pos.line as usize),
        _ => None,
    }
}

/// `text` with the block holding `line` (1-based) turned into comment lines — the item of a block list
/// under a top-level key, or the whole top-level key — and that block; `None` where the line is in no such
/// block (a document-level error).
fn mask_block(text: &str, line: usize) -> Option<(String, Aside)> {
    let lines: Vec<&str> = text.lines().collect();
    let idx = line.checked_sub(1).filter(|&i| i < lines.len())?;
    let content = |l: &str| !l.trim().is_empty() && !l.trim_start().starts_with('#');
    // Indentation in spaces; a line that starts with a tab is never at the top level.
    let indent = |l: &str| if l.starts_with('\t') { usize::MAX } else { l.len() - l.trim_start_matches(' ').len() };
    // The top-level key: the last line at column 1 with content at or before the error line.
    let top = (0..=idx).rev().find(|&i| content(lines[i]) && indent(lines[i]) == 0)?;
    let top_end = (top + 1..lines.len()).find(|&i| content(lines[i]) && indent(lines[i]) == 0).unwrap_or(lines.len());
    // Within it, a block list's item: the last `- ` line at the list's indentation at or before the line.
    let item_indent = (top + 1..top_end).find(|&i| content(lines[i])).and_then(|i| {
        let t = lines[i].trim_start_matches(' ');
        (t.starts_with("- ") || t == "-").then(|| indent(lines[i]))
    });
    let mut item = None;
    let (from, to) = match item_indent {
        Some(w) => {
            let is_item = |i: usize| {
                content(lines[i]) && indent(lines[i]) == w && lines[i].trim_start_matches(' ').starts_with('-')
            };
            match (top + 1..=idx).rev().find(|&i| is_item(i)) {
                Some(start) => {
                    item = Some((top + 1..start).filter(|&i| is_item(i)).count());
                    (start, (start + 1..top_end).find(|&i| is_item(i)).unwrap_or(top_end))
                }
                None => (top, top_end),
            }
        }
        None => (top, top_end),
    };
    let key = lines[top].split(':').next().unwrap_or("").trim().to_string();
    let mut out = String::with_capacity(text.len());
    for (i, l) in lines.iter().enumerate() {
        if (from..to).contains(&i) && content(l) {
            out.push('#');
            out.push_str(&" ".repeat(l.len().saturating_sub(1)));
        } else {
            out.push_str(l);
        }
        out.push('\n');
    }
    Some((out, Aside { top, from, to, list_item: item.map(|k| (key, k)) }))
}

/// A block [`mask_block`] set aside: its top-level key's line, its first and one past its last line
/// (0-based), and, for an item of a list, the list's key and the item's index in the user's text.
struct Aside {
    top: usize,
    from: usize,
    to: usize,
    list_item: Option<(String, usize)>,
}

/// A field path of the text with items set aside (`analyses[1]` where `analyses[0]` is set aside) as it
/// is in the user's text (`analyses[2]`).
fn unshift(path: &str, aside: &[Aside]) -> String {
    for key in aside.iter().filter_map(|a| a.list_item.as_ref().map(|l| &l.0)) {
        let Some(rest) = path.strip_prefix(&format!("{key}[")) else { continue };
        let Some((k, tail)) = rest.split_once(']') else { continue };
        let Ok(mut k) = k.parse::<usize>() else { continue };
        let mut gone: Vec<usize> =
            aside.iter().filter_map(|a| a.list_item.as_ref().filter(|l| &l.0 == key).map(|l| l.1)).collect();
        gone.sort_unstable();
        for g in gone {
            if g <= k {
                k += 1;
            }
        }
        return format!("{key}[{k}]{tail}");
    }
    path.to_string()
}

/// One parse of the text, stopping at its first error.
fn parse_once(source: &Source) -> Result<SpecFile> {
    let opts = serde_saphyr::options! { strict_booleans: true };
    let path = RefCell::new(String::new());
    let text = source.text.as_str();
    let r = serde_saphyr::with_deserializer_from_str_with_options(text, opts, |de| {
        serde_path_to_error::deserialize::<_, SpecFile>(de).map_err(|e| {
            *path.borrow_mut() = e.path().to_string();
            e.into_inner()
        })
    });
    r.map_err(|e| {
        let pos = e.location().map(|l| Pos::from_location(&l)).unwrap_or_default();
        let mut message = e.without_snippet().to_string();
        // serde-saphyr prefixes "error: line L column C: "; the position is shown separately.
        if let Some(rest) = message.strip_prefix("error: ") {
            message = rest.to_string();
        }
        if let Some(i) = message.find(": ").filter(|_| message.starts_with("line ")) {
            message = message[i + 2..].to_string();
        }
        // serde-saphyr repeats the position at the end; it is shown separately.
        if let Some(i) = message.rfind(" at line ") {
            if message[i..].contains(", column ") {
                message.truncate(i);
            }
        }
        message = message.replace(", set DuplicateKeyPolicy in Options if acceptable", "");
        // The YAML reader's own limits, said in words (it prints its Rust value, `Nodes { nodes: 250001 }`).
        if let Some(rest) = message.strip_prefix("budget breached: ") {
            let what = rest.split_whitespace().next().unwrap_or("").to_ascii_lowercase();
            let count: String = rest.chars().filter(|c| c.is_ascii_digit()).collect();
            message = format!(
                "the spec is too large to read: more than {} YAML {what} (a spec is a short text; give long data in a file)",
                count.parse::<u64>().map_or(count.clone(), |n| n.saturating_sub(1).to_string())
            );
        }
        if message == "invalid floating point" {
            message = "expected a number".into();
        }
        if message == "expected string scalar" {
            message = "expected a single value here, not a list or a map".into();
        }
        if message == "invalid i64" || message == "invalid u64" {
            message = "expected a whole number".into();
        }
        let path = path.into_inner().replace(".?", "").replace('?', "");
        let path = path.strip_suffix(".value").unwrap_or(&path).replace(".value[", "[").replace(".value.", ".");
        if let Some(e) = indentation_slip(source, &message, pos, &path) {
            return e;
        }
        let hint = hint_for(&message);
        source.error_at(pos, path, message, hint)
    })
}

/// A field reported missing that stands in the file at another indentation than its siblings (an
/// indentation slip): the error points at that line instead of at the end of the mapping.
fn indentation_slip(source: &Source, message: &str, pos: Pos, path: &str) -> Option<Error> {
    let field = message.strip_prefix("missing field `")?.split('`').next()?;
    let lines: Vec<&str> = source.text.lines().collect();
    let indent = |l: &str| l.len() - l.trim_start_matches(' ').len();
    let sibling = lines.get(pos.line.checked_sub(1)? as usize).map(|l| indent(l))?;
    // The slipped key follows the last sibling that was read (where the mapping is reported to end).
    let (i, line) = lines.iter().enumerate().skip(pos.line as usize).find(|(_, l)| {
        let t = l.trim_start_matches(' ');
        (t.starts_with(&format!("{field}:")) || t.starts_with(&format!("- {field}:"))) && indent(l) != sibling
    })?;
    let at = Pos { line: i as u64 + 1, column: indent(line) as u64 + 1 };
    let spaces = |n: usize| if n == 1 { "1 space".to_string() } else { format!("{n} spaces") };
    Some(source.error_at(
        at,
        if path.is_empty() { field.to_string() } else { format!("{path}.{field}") },
        format!(
            "`{field}` is indented by {} where the other keys of this mapping are indented by {}, so it is not read as one of them",
            spaces(indent(line)),
            spaces(sibling)
        ),
        Some(format!("YAML nests by indentation: align `{field}:` with its siblings ({})", spaces(sibling))),
    ))
}

/// A hint for common parse errors.
fn hint_for(message: &str) -> Option<String> {
    // A misspelt field first: its list of fields may hold any word (`stable`, `table_speeds_rpm`).
    if message.starts_with("unknown field") || message.starts_with("unknown variant") {
        return did_you_mean(message);
    }
    if message.contains("expected a number")
        || message.contains("expected f64")
        || message.contains("invalid type: string")
    {
        Some("numbers are plain SI values without units, e.g. `k: 1.0e8` for 100 MN/m".into())
    } else if message.contains("duplicate mapping key") {
        Some("each key may appear once in a mapping".into())
    } else if message.starts_with("tabs disallowed") || message.contains("tab character") {
        Some("indent YAML with spaces, not tabs".into())
    } else {
        None
    }
}

/// "did you mean" for `unknown field `x`, expected one of a, b, c`.
fn did_you_mean(message: &str) -> Option<String> {
    let got = message.split('`').nth(1)?;
    let list = message.split("expected ").nth(1)?;
    closest(got, list.split([',', ' ', '`']).filter(|s| !s.is_empty() && *s != "one" && *s != "of" && *s != "or"))
}

/// Options of [`check`] from outside the spec (the command line, the Python package).
#[derive(Debug, Clone, Default)]
pub struct CheckOptions {
    /// `--max-memory`, MiB: overrides `limits.memory_mib`.
    pub max_memory_mib: Option<f64>,
    /// Parameter values set over the spec's gear (the paths of `over:`), in order, before the analyses
    /// are checked against it (Python's `Spec.with_value`).
    pub overrides: Vec<(String, f64)>,
}

/// Sets each override on the gear and checks the result as `over:` checks its cases.
fn apply_overrides(source: &Source, plant: Plant, overrides: &[(String, f64)]) -> Result<Plant> {
    if overrides.is_empty() {
        return Ok(plant);
    }
    let Plant::Gear(mut g) = plant else {
        return Err(Error::Spec(Box::new(crate::error::Diagnostic {
            file: source.path.display().to_string(),
            pos: Default::default(),
            path: overrides[0].0.clone(),
            message: "a parameter value can only be set on a spec with a `gear:`".into(),
            hint: None,
            snippet: None,
        })));
    };
    for (path, value) in overrides {
        let fail = |message: String| {
            Error::Spec(Box::new(crate::error::Diagnostic {
                file: source.path.display().to_string(),
                pos: Default::default(),
                path: path.clone(),
                message,
                hint: None,
                snippet: None,
            }))
        };
        if !value.is_finite() {
            return Err(fail(format!("the value must be a finite number, got {value}")));
        }
        g.set(path, *value).map_err(fail)?;
        crate::input::validate_params(&g).map_err(|m| fail(format!("with {path} = {value}: {m}")))?;
    }
    Ok(Plant::Gear(g))
}

/// Validates a parsed spec into a [`Plan`].
pub fn check(source: Source, spec: SpecFile) -> Result<Plan> {
    check_with(source, spec, CheckOptions::default())
}

/// [`check`] with options from the command line. Independent errors are all reported (as a compiler
/// does): the gear, each recording and each analysis is checked on its own; an analysis that needs a gear
/// whose check failed is skipped, since its errors would follow from the gear's.
#[allow(clippy::too_many_lines)] // 144 lines: to be split (issue #34, item 7)
pub fn check_with(source: Source, spec: SpecFile, opts: CheckOptions) -> Result<Plan> {
    let mut errors: Vec<Error> = Vec::new();
    let limits = match &spec.limits {
        Some(l) => l.check(&source, opts.max_memory_mib),
        None => budget::LimitsSpec::default().check(&source, opts.max_memory_mib),
    }
    .unwrap_or_else(|e| {
        errors.push(e);
        budget::Limits::default()
    });
    let plant = match (&spec.gear, &spec.system, &spec.train) {
        (Some(g), None, None) => g.check(&source).map(Plant::Gear),
        (None, Some(sys), None) => sys.check(&source).map(Plant::System),
        (None, None, Some(t)) => t.check(&source).map(|t| Plant::Train(Box::new(t))),
        (_, Some(sys), _) if spec.gear.is_some() || spec.train.is_some() => {
            Err(source.error(&sys.mass, "system", "give one of `gear:`, `train:` or `system:`", None))
        }
        (Some(_), _, Some(t)) => Err(source.error(
            &t.input,
            "train",
            "give one of `gear:` or `train:`: a one-stage train is a `gear:`",
            None,
        )),
        // A signals-only or data-only spec: analyses that need a gear say so at their `kind`.
        _ => Ok(Plant::None),
    };
    let plant = plant.and_then(|p| apply_overrides(&source, p, &opts.overrides));
    let (plant, plant_ok) = match plant {
        Ok(p) => (p, true),
        Err(e) => {
            errors.push(e);
            (Plant::None, false)
        }
    };
    let mut recs = Vec::new();
    let mut early_warnings: Vec<String> = match (&spec.gear, &plant) {
        (Some(g), Plant::Gear(p)) => g.plausibility(&source, p),
        _ => Vec::new(),
    };
    let mut rec_ids = std::collections::BTreeSet::new();
    let mut recs_ok = true;
    for (i, r) in spec.recordings.iter().enumerate() {
        // An id names the recording's files (`write: true`) and is shown in the page: one rule for both.
        let written = r.write.as_ref().is_some_and(|w| w.value);
        let id_rule = if written {
            crate::input::names::file_stem(&r.id.value).err()
        } else {
            crate::input::names::id_problem(&r.id.value)
        };
        if let Some(why) = id_rule {
            errors.push(source.error(
                &r.id,
                format!("recordings[{i}].id"),
                why,
                Some(if written {
                    "a written recording's id is its file name in the report's `recordings/` folder: use letters, digits, `-`, `_`, e.g. `run-1`".into()
                } else {
                    "use letters, digits, `-` and `_`, e.g. `run-1`".into()
                }),
            ));
            continue;
        }
        if !rec_ids.insert(r.id.value.clone()) {
            errors.push(source.error(
                &r.id,
                format!("recordings[{i}].id"),
                format!("the id `{}` is used twice", r.id.value),
                None,
            ));
            continue;
        }
        if r.hammer_test.is_some() && !plant_ok {
            // Simulated on the model, whose own errors are already reported.
            recs_ok = false;
            continue;
        }
        match r.load(&source, &format!("recordings[{i}]"), &limits, &plant) {
            Ok(rec) => {
                let at = r
                    .resample_hz
                    .as_ref()
                    .map_or(Pos::from_location(&r.id.referenced), |v| Pos::from_location(&v.referenced));
                for w in &rec.warnings {
                    early_warnings.push(format!(
                        "{}:{}:{}: `recordings[{i}]`: {w}",
                        source.path.display(),
                        at.line,
                        at.column
                    ));
                }
                recs.push(rec)
            }
            Err(e) => {
                errors.push(e);
                recs_ok = false;
            }
        }
    }
    if spec.analyses.is_empty() {
        errors.push(source.error(
            &spec.title,
            "analyses",
            "the spec lists no analyses",
            Some(format!("add e.g. `- {{id: modes, kind: modal}}`; kinds: {}", crate::analysis::KIND_NAMES.join(", "))),
        ));
    }
    let mut analyses = Vec::new();
    let mut seen = std::collections::BTreeSet::new();
    // The FRFs that `frf_estimate` analyses offer to others, by analysis id.
    let estimates: Vec<(String, Vec<String>)> = spec
        .analyses
        .iter()
        .filter_map(|a| Some((a.id.value.clone(), a.params.as_ref()?.frf_source()?.responses())))
        .collect();
    // The analyses that identify modes at model coordinates, for `validation` to pair by MAC.
    let identifications: Vec<String> = spec
        .analyses
        .iter()
        .filter(|a| a.params.as_ref().is_some_and(|p| p.mode_source().is_some()))
        .map(|a| a.id.value.clone())
        .collect();
    let warnings = std::cell::RefCell::new(early_warnings);
    let files = crate::input::files::Files::default();
    let ids: Vec<(String, String)> = spec.analyses.iter().map(|a| (a.id.value.clone(), a.kind.value.clone())).collect();
    let regression = match &spec.regression {
        None => Default::default(),
        Some(r) => r.check(&source, &ids).unwrap_or_else(|e| {
            errors.push(e);
            Default::default()
        }),
    };
    for (i, a) in spec.analyses.into_iter().enumerate() {
        let at = format!("analyses[{i}]");
        let ctx = Inputs {
            source: &source,
            plant: &plant,
            plant_ok,
            recs: &recs,
            recs_ok,
            limits: &limits,
            warnings: &warnings,
            estimates: &estimates,
            identifications: &identifications,
            files: &files,
        };
        match check_analysis(&ctx, a, &at, &mut seen) {
            Ok(Some(p)) => analyses.push(p),
            Ok(None) => {}
            Err(e) => errors.push(e),
        }
    }
    match errors.len() {
        0 => Ok(Plan {
            title: spec.title.value,
            description: spec.description,
            reproduces: spec.reproduces,
            plant,
            analyses,
            recordings: recs,
            source,
            limits,
            warnings: warnings.into_inner(),
            files: files.into_loaded(),
            run_only: None,
            regression,
        }),
        1 => Err(errors.remove(0)),
        _ => Err(Error::Many(errors)),
    }
}

/// What every analysis is checked against.
struct Inputs<'a> {
    warnings: &'a std::cell::RefCell<Vec<String>>,
    source: &'a Source,
    plant: &'a Plant,
    /// False when the gear (or system) had errors: analyses that need it are not checked.
    plant_ok: bool,
    recs: &'a [crate::recording::Recording],
    /// False when a recording had errors.
    recs_ok: bool,
    limits: &'a budget::Limits,
    estimates: &'a [(String, Vec<String>)],
    identifications: &'a [String],
    files: &'a crate::input::files::Files,
}

/// Checks one analysis; `Ok(None)` when it cannot be checked because the gear or a recording it needs
/// failed its own check (already reported).
fn check_analysis(
    inp: &Inputs,
    a: AnalysisSpec,
    at: &str,
    seen: &mut std::collections::BTreeSet<String>,
) -> Result<Option<PlannedAnalysis>> {
    let source = inp.source;
    if let Some(why) = crate::input::names::id_problem(&a.id.value) {
        return Err(source.error(
            &a.id,
            format!("{at}.id"),
            why,
            Some("give each analysis a short unique id of visible characters, e.g. `modes`".into()),
        ));
    }
    if !seen.insert(a.id.value.clone()) {
        return Err(source.error(
            &a.id,
            format!("{at}.id"),
            format!("the id `{}` is used twice", a.id.value),
            Some("ids must be unique within a spec".into()),
        ));
    }
    let Some(params) = a.params else {
        let kinds = crate::analysis::KIND_NAMES.join(", ");
        let hint = match closest(&a.kind.value, crate::analysis::KIND_NAMES.iter().copied()) {
            Some(h) => h,
            None => format!("kinds: {kinds}"),
        };
        return Err(source.error(
            &a.kind,
            format!("{at}.kind"),
            format!("unknown analysis kind `{}`", a.kind.value),
            Some(hint),
        ));
    };
    let expect =
        a.expect.as_ref().map(|e| e.check(source, at, crate::analysis::result_schema_of(&a.kind.value))).transpose()?;
    if !inp.plant_ok || (!inp.recs_ok && !params.needs_gear()) {
        return Ok(None);
    }
    let stage = stage::plant(inp.source, inp.plant, &a.kind, a.stage.as_ref(), at)?;
    let plant = stage.as_ref().map_or(inp.plant, |s| &s.1);
    let over = match &a.over {
        None => None,
        Some(o) => match plant {
            Plant::Gear(gear) => Some(o.check(source, gear, &format!("{at}.over"))?),
            _ => {
                return Err(source.error(
                    &o.path,
                    format!("{at}.over"),
                    "`over` varies gear parameters; this spec has no `gear:`",
                    None,
                ))
            }
        },
    };
    let ctx = CheckCtx {
        source,
        plant,
        at,
        kind: &a.kind,
        recordings: inp.recs,
        limits: inp.limits,
        over: over.as_ref(),
        warnings: inp.warnings,
        estimates: inp.estimates,
        identifications: inp.identifications,
        files: inp.files,
    };
    if params.needs_gear() {
        ctx.gear()?;
    }
    params.check(&ctx)?;
    let cases = over.as_ref().map_or(1, |o: &(String, Vec<f64>)| o.1.len());
    ctx.within_budget(&params.cost(&ctx).times(cases as f64, &format!("{cases} `over` values")))?;
    Ok(Some(PlannedAnalysis { id: a.id.value, kind: a.kind.value, over, analysis: params, expect, stage }))
}

/// The specs in a folder (`.yaml`, `.yml`), sorted by name.
pub fn specs_in(dir: &Path) -> Result<Vec<PathBuf>> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| Error::io(dir, "cannot list specs", e))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "yaml" || x == "yml"))
        .collect();
    v.sort();
    Ok(v)
}

/// The spec's absolute path, links resolved (a partial result names the spec it came from).
pub fn canonical(spec_path: &Path) -> Result<PathBuf> {
    std::fs::canonicalize(spec_path).map_err(|e| Error::io(spec_path, "cannot resolve the spec path", e))
}

/// A string as a YAML scalar: plain when safe, double-quoted (JSON escapes are valid YAML) otherwise.
pub fn yaml_string(s: &str) -> String {
    let plain = !s.is_empty()
        && s.chars().all(|c| c.is_alphanumeric() || " -_.()".contains(c))
        && !s.starts_with(|c: char| c == '-' || c == ' ' || c.is_ascii_digit())
        && !s.ends_with(' ')
        && !["true", "false", "null", "yes", "no", "on", "off", "~"].contains(&s.to_ascii_lowercase().as_str());
    if plain {
        s.to_string()
    } else {
        serde_json::to_string(s).unwrap_or_else(|_| "\"spec\"".into())
    }
}
