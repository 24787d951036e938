//! `regression:` blocks and the number-by-number comparison of a run's results with a golden
//! results.json: what `gearlab test` reports, and what gearlab's own golden tests use.
//!
//! ```yaml
//! regression:
//!   rtol: 1e-6                      # relative tolerance of every number (default 1e-7)
//!   atol: 1e-9                      # absolute floor (default 1e-9)
//!   ignore:
//!     - fit.iterations              # <analysis id>.<selector>, the selector as in `expect:`
//!     - run_up                      # a whole analysis
//! ```
//!
//! A number holds when |new − golden| ≤ rtol·max(|new|, |golden|) + max(atol, rtol·scale), where scale is
//! the largest magnitude the same quantity (the same field name, e.g. `amplitude_m`, `frequency_hz`) has
//! anywhere in the analysis's results, golden or new. So the absolute floor of each quantity is in its own
//! unit and at its own size: a displacement of 1e-9 m is compared at 1e-16 m, a growth rate that is zero up
//! to rounding beside rates of 10 s⁻¹ holds at 1e-6 s⁻¹, and a component of an eigenvector at the rounding
//! level beside components of order one holds, whatever the units. Inside an operating point the report marks as not periodic
//! (`period_cycles: null`: a chaotic response, whose peaks are statistics of the record and differ between
//! floating-point paths) the relative tolerance is [`RTOL_APERIODIC`]. Text, booleans, the presence of a
//! field or an analysis, and the length of a list must be equal.

use super::{parse_selector, resolve, select, Step};
use crate::input::{Source, S};
use serde::{Deserialize, Serialize};
use serde_json::Value;
use std::collections::{HashMap, HashSet};

/// Default relative tolerance. Tighter than any physical claim and looser than the 1e-9 a single machine
/// would allow: the same eigenproblem solved with another SIMD width or thread split moves close modes'
/// frequencies by up to a few 1e-9 and their shapes by more, and goldens travel between machines.
pub const RTOL: f64 = 1e-7;
/// Default absolute floor, below each quantity's own floor (rtol times its scale): it only decides for a
/// quantity that is zero everywhere up to rounding.
pub const ATOL: f64 = 1e-12;
/// Relative tolerance inside an operating point whose response is marked not periodic.
pub const RTOL_APERIODIC: f64 = 0.5;

/// A spec's `regression:` block, as written: how `gearlab test` compares its report with the golden one.
#[derive(Debug, Clone, Default, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct RegressionSpec {
    /// Relative tolerance of every number (default 1e-7).
    #[serde(default)]
    pub rtol: Option<S<f64>>,
    /// Absolute floor of every number (default 1e-12); each quantity also has its own floor, rtol times the
    /// largest magnitude it has in the analysis.
    #[serde(default)]
    pub atol: Option<S<f64>>,
    /// Quantities left out of the comparison: `<analysis id>` (a whole analysis) or
    /// `<analysis id>.<selector>` with the selector grammar of `expect:` (e.g. `fit.iterations`,
    /// `campbell.crossings[*].label`).
    #[serde(default)]
    pub ignore: Vec<S<String>>,
}

/// A validated `regression:` block (the defaults where a spec has none).
#[derive(Debug, Clone)]
pub struct Regression {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute floor.
    pub atol: f64,
    /// (analysis id, selector steps; empty: the whole analysis), as written.
    ignore: Vec<(String, Vec<Step>, String)>,
}

impl Default for Regression {
    fn default() -> Regression {
        Regression { rtol: RTOL, atol: ATOL, ignore: Vec::new() }
    }
}

impl Regression {
    /// The ignore entries as written.
    pub fn ignored(&self) -> Vec<&str> {
        self.ignore.iter().map(|(_, _, s)| s.as_str()).collect()
    }
}

impl RegressionSpec {
    /// Checks tolerances and ignore entries; `analyses` are the spec's (id, kind), so an entry names an
    /// analysis the spec has and a field its kind's results have.
    pub fn check(&self, src: &Source, analyses: &[(String, String)]) -> crate::error::Result<Regression> {
        let tol = |t: &Option<S<f64>>, name: &str, default: f64| -> crate::error::Result<f64> {
            match t {
                None => Ok(default),
                Some(t) if t.value.is_finite() && t.value >= 0.0 && t.value < 1.0 => Ok(t.value),
                Some(t) => Err(src.error(
                    t,
                    format!("regression.{name}"),
                    "must be a number from 0 up to (not including) 1",
                    Some(format!("the default is {default:e}")),
                )),
            }
        };
        let mut r = Regression {
            rtol: tol(&self.rtol, "rtol", RTOL)?,
            atol: tol(&self.atol, "atol", ATOL)?,
            ignore: Vec::new(),
        };
        for (i, e) in self.ignore.iter().enumerate() {
            let path = format!("regression.ignore[{i}]");
            let text = e.value.trim();
            let cut = text.find(['.', '[']).unwrap_or(text.len());
            let (id, rest) = (&text[..cut], text[cut..].trim_start_matches('.'));
            let Some((_, kind)) = analyses.iter().find(|(a, _)| a == id) else {
                let ids: Vec<&str> = analyses.iter().map(|(a, _)| a.as_str()).collect();
                let mean = crate::input::closest(id, ids.iter().copied()).map(|m| format!("{m} ")).unwrap_or_default();
                return Err(src.error(
                    e,
                    path,
                    format!("`{text}` does not begin with the id of an analysis of this spec"),
                    Some(format!("{mean}Write `<analysis id>` or `<analysis id>.<selector>`; ids: {}", ids.join(", "))),
                ));
            };
            if text[cut..].starts_with('[') {
                return Err(src.error(
                    e,
                    path,
                    format!("`{text}`: an analysis is not a list"),
                    Some(format!("e.g. `{id}.modes[0]`")),
                ));
            }
            let steps = if rest.is_empty() {
                Vec::new()
            } else {
                let steps = parse_selector(rest)
                    .map_err(|m| src.error(e, &path, format!("the selector `{rest}` {m}"), None))?;
                if let Some((root, object)) = crate::analysis::result_schema_of(kind) {
                    resolve(&steps, root, object).map_err(|m| {
                        src.error(
                            e,
                            &path,
                            format!("the selector `{rest}` does not fit the results of `{id}` ({kind}): {m}"),
                            Some("`gearlab schema --results` lists every field of every kind".into()),
                        )
                    })?;
                }
                steps
            };
            r.ignore.push((id.to_string(), steps, text.to_string()));
        }
        Ok(r)
    }
}

/// What differs at one place.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Change {
    /// Numbers outside the tolerance.
    Moved,
    /// Text, a boolean, or a value's type.
    Changed,
    /// A list's length.
    Shape,
    /// In the golden results, not in the new ones.
    Missing,
    /// In the new results, not in the golden ones.
    Added,
}

/// One difference between golden and new results. A list of numbers gives at most one: how many of its
/// elements moved, and the one that moved most.
#[derive(Debug, Clone, Serialize)]
pub struct Difference {
    /// The analysis id (`None`: the report's own fields, e.g. the title).
    pub analysis: Option<String>,
    /// The place in the analysis's results (or in the report), in the selector grammar.
    pub path: String,
    /// What differs.
    pub change: Change,
    /// The golden value (of the element that moved most).
    pub golden: Value,
    /// The new value.
    pub new: Value,
    /// (new − golden)/|golden| of that element, where golden is not 0.
    pub rel: Option<f64>,
    /// The index of that element in its list.
    pub index: Option<usize>,
    /// How many elements of the list moved (1 for a single value).
    pub moved: usize,
    /// How many elements the list has (1 for a single value).
    pub of: usize,
}

impl Difference {
    /// One line: `modes[*].frequency_hz: 3 of 12 moved, most [4]: 1476.2 → 1483.6 (+0.50 %)`.
    pub fn line(&self) -> String {
        let (g, n) = shown(&self.golden, &self.new);
        let rel = self.rel.map(|r| format!(" ({} %)", percent(r))).unwrap_or_default();
        match self.change {
            Change::Moved if self.of > 1 => format!(
                "{}: {} of {} moved, most [{}]: {g} → {n}{rel}",
                self.path,
                self.moved,
                self.of,
                self.index.unwrap_or(0),
            ),
            Change::Moved | Change::Changed => format!("{}: {g} → {n}{rel}", self.path),
            Change::Shape => format!("{}: {g} → {n}", self.path),
            Change::Missing => format!("{}: in the golden results only", self.path),
            Change::Added => format!("{}: new (not in the golden results)", self.path),
        }
    }
}

/// A relative change in per cent with its sign and three significant figures (`+1.00`, `-0.000427`).
pub fn percent(r: f64) -> String {
    let p = 100.0 * r;
    let s = crate::num::sig(p.abs(), 3);
    format!("{}{s}", if p < 0.0 { "-" } else { "+" })
}

/// Golden and new values as text; numbers with as many significant figures (6 to 17) as it takes to
/// tell them apart, trailing zeros dropped.
pub fn shown(g: &Value, n: &Value) -> (String, String) {
    let text = |x: &Value, digits: usize| match x {
        Value::Number(v) => match v.as_f64() {
            Some(f) => {
                let s = crate::num::sig(f, digits);
                match s.split_once('e') {
                    Some((m, e)) if m.contains('.') => format!("{}e{e}", m.trim_end_matches('0').trim_end_matches('.')),
                    _ if s.contains('.') && !s.contains('e') => {
                        s.trim_end_matches('0').trim_end_matches('.').to_string()
                    }
                    _ => s,
                }
            }
            None => v.to_string(),
        },
        Value::String(s) => format!("{s:?}"),
        Value::Null => "null".into(),
        other => other.to_string(),
    };
    let mut digits = 6;
    while digits < 17 && text(g, digits) == text(n, digits) && g != n {
        digits += 1;
    }
    (text(g, digits), text(n, digits))
}

/// The outcome of comparing one report's results with its golden results.
#[derive(Debug, Clone, Default, Serialize)]
pub struct Comparison {
    /// The differences, in results order.
    pub differences: Vec<Difference>,
    /// Fields present on one side only because the golden results come from another gearlab version
    /// (compared where the paths exist on both sides, so not differences).
    pub schema: Vec<String>,
    /// How many numbers were compared.
    pub numbers: usize,
    /// The gearlab version that wrote the golden results.
    pub golden_version: String,
}

impl Comparison {
    /// The ids of the analyses with differences (in order, once each; `None` for the report's own fields).
    pub fn analyses(&self) -> Vec<Option<&str>> {
        let mut v: Vec<Option<&str>> = Vec::new();
        for d in &self.differences {
            if !v.contains(&d.analysis.as_deref()) {
                v.push(d.analysis.as_deref());
            }
        }
        v
    }
}

/// Why a value is not gearlab's results.json (`None`: it is).
pub fn not_results(v: &Value) -> Option<String> {
    let Some(o) = v.as_object() else { return Some("it is not a JSON object".into()) };
    if !o.get("gearlab_version").is_some_and(Value::is_string) {
        return Some("it has no `gearlab_version` field".into());
    }
    match o.get("analyses") {
        Some(Value::Array(a)) if a.iter().all(|x| x.get("id").is_some_and(Value::is_string)) => None,
        _ => Some("it has no list `analyses` of objects with an `id`".into()),
    }
}

/// Fields of the report that say where it came from rather than what it computed.
const PROVENANCE: [&str; 3] = ["gearlab_version", "spec_sha256", "generated"];

/// Compares new results with golden ones (both gearlab results.json, see [`not_results`]).
pub fn compare(golden: &Value, new: &Value, reg: &Regression) -> Comparison {
    let version = |v: &Value| v.get("gearlab_version").and_then(Value::as_str).unwrap_or("").to_string();
    let mut w = Walk {
        out: Comparison { golden_version: version(golden), ..Default::default() },
        reg,
        ignored: HashSet::new(),
        schema_drift: version(golden) != version(new),
        analysis: None,
        scale: HashMap::new(),
    };
    let empty = Vec::new();
    let list = |v: &Value| v.get("analyses").and_then(Value::as_array).unwrap_or(&empty).clone();
    let (ga, na) = (list(golden), list(new));
    let id = |a: &Value| a.get("id").and_then(Value::as_str).unwrap_or("").to_string();
    let kind = |a: &Value| a.get("kind").and_then(Value::as_str).unwrap_or("").to_string();
    // The report's own fields.
    if let (Some(g), Some(n)) = (golden.as_object(), new.as_object()) {
        for k in g.keys().chain(n.keys().filter(|k| !g.contains_key(*k))) {
            if PROVENANCE.contains(&k.as_str()) || k == "analyses" {
                continue;
            }
            w.field(k, g.get(k), n.get(k), reg.rtol);
        }
    }
    for g in &ga {
        let gid = id(g);
        w.analysis = Some(gid.clone());
        match na.iter().find(|n| id(n) == gid) {
            None => w.push(String::new(), Change::Missing, Value::String(kind(g)), Value::Null),
            Some(n) => {
                w.ignored.clear();
                let mut whole = false;
                for (aid, steps, _) in &reg.ignore {
                    if *aid != gid {
                        continue;
                    }
                    whole |= steps.is_empty();
                    for side in [g, n] {
                        if let Ok((sel, _)) = select(side, steps) {
                            w.ignored.extend(sel.into_iter().map(|v| v as *const Value as usize));
                        }
                    }
                }
                if !whole {
                    w.scale.clear();
                    scales(g, "", &mut w.scale);
                    scales(n, "", &mut w.scale);
                    w.value("", g, n, reg.rtol);
                }
            }
        }
    }
    for n in &na {
        if !ga.iter().any(|g| id(g) == id(n)) {
            w.analysis = Some(id(n));
            w.push(String::new(), Change::Added, Value::Null, Value::String(kind(n)));
        }
    }
    w.out
}

struct Walk<'a> {
    out: Comparison,
    reg: &'a Regression,
    /// Addresses of the values an ignore entry selects (in either tree), for this analysis.
    ignored: HashSet<usize>,
    /// The golden results come from another gearlab version: fields on one side only are schema notes.
    schema_drift: bool,
    analysis: Option<String>,
    /// The largest magnitude of each field name in the analysis (golden and new).
    scale: HashMap<String, f64>,
}

/// Records the largest magnitude of every number under each field name (numbers in lists count for the
/// field that holds the list).
fn scales(v: &Value, key: &str, out: &mut HashMap<String, f64>) {
    match v {
        Value::Number(n) => {
            let m = out.entry(key.to_string()).or_insert(0.0);
            *m = m.max(n.as_f64().unwrap_or(0.0).abs());
        }
        Value::Array(a) => a.iter().for_each(|x| scales(x, key, out)),
        Value::Object(o) => o.iter().for_each(|(k, x)| scales(x, k, out)),
        _ => {}
    }
}

/// The field name a path ends in (`modes[3].frequency_hz[2]` → `frequency_hz`).
fn last_key(path: &str) -> String {
    let mut bare = String::new();
    let mut depth = 0;
    for c in path.chars() {
        match c {
            '[' => depth += 1,
            ']' => depth -= 1,
            c if depth == 0 => bare.push(c),
            _ => {}
        }
    }
    bare.rsplit('.').next().unwrap_or("").to_string()
}

fn join(path: &str, key: &str) -> String {
    if path.is_empty() {
        key.to_string()
    } else {
        format!("{path}.{key}")
    }
}

impl Walk<'_> {
    fn push(&mut self, path: String, change: Change, golden: Value, new: Value) {
        let rel = match (golden.as_f64(), new.as_f64()) {
            (Some(g), Some(n)) if g != 0.0 && change == Change::Moved => Some((n - g) / g.abs()),
            _ => None,
        };
        self.out.differences.push(Difference {
            analysis: self.analysis.clone(),
            path,
            change,
            golden,
            new,
            rel,
            index: None,
            moved: 1,
            of: 1,
        });
    }

    fn skip(&self, g: &Value, n: &Value) -> bool {
        !self.ignored.is_empty()
            && (self.ignored.contains(&(g as *const Value as usize))
                || self.ignored.contains(&(n as *const Value as usize)))
    }

    /// A field of an object, present on one side or both.
    fn field(&mut self, path: &str, g: Option<&Value>, n: Option<&Value>, rtol: f64) {
        match (g, n) {
            (Some(g), Some(n)) => self.value(path, g, n, rtol),
            (Some(_), None) | (None, Some(_)) if self.schema_drift => {
                let at = match &self.analysis {
                    Some(a) => format!("{a}.{path}"),
                    None => path.to_string(),
                };
                let side = if g.is_some() { "only in the golden results" } else { "new in this version" };
                self.out.schema.push(format!("{at}: {side}"));
            }
            (Some(g), None) => self.push(path.to_string(), Change::Missing, g.clone(), Value::Null),
            (None, Some(n)) => self.push(path.to_string(), Change::Added, Value::Null, n.clone()),
            (None, None) => {}
        }
    }

    fn value(&mut self, path: &str, g: &Value, n: &Value, rtol: f64) {
        if self.skip(g, n) {
            return;
        }
        match (g, n) {
            (Value::Object(go), Value::Object(no)) => {
                let rtol = if go.get("period_cycles").is_some_and(Value::is_null) { RTOL_APERIODIC } else { rtol };
                for k in go.keys().chain(no.keys().filter(|k| !go.contains_key(*k))) {
                    if rtol == RTOL_APERIODIC && k == "period_cycles" {
                        continue;
                    }
                    self.field(&join(path, k), go.get(k), no.get(k), rtol);
                }
            }
            (Value::Array(ga), Value::Array(na)) if ga.len() != na.len() => self.push(
                path.to_string(),
                Change::Shape,
                Value::String(format!("{} elements", ga.len())),
                Value::String(format!("{} elements", na.len())),
            ),
            (Value::Array(ga), Value::Array(na)) if numeric(ga) && numeric(na) => self.numbers(path, ga, na, rtol),
            (Value::Array(ga), Value::Array(na)) => {
                for (i, (x, y)) in ga.iter().zip(na).enumerate() {
                    self.value(&format!("{path}[{i}]"), x, y, rtol);
                }
            }
            (Value::Number(_), Value::Number(_)) => {
                self.numbers(path, std::slice::from_ref(g), std::slice::from_ref(n), rtol)
            }
            (a, b) if a == b => {}
            (a, b) => self.push(path.to_string(), Change::Changed, a.clone(), b.clone()),
        }
    }

    /// A list of numbers (or one number; `null` stands for an undefined value).
    fn numbers(&mut self, path: &str, g: &[Value], n: &[Value], rtol: f64) {
        let scale = self.scale.get(&last_key(path)).copied().unwrap_or(0.0);
        let floor = self.reg.atol.max(rtol * scale);
        let (mut moved, mut worst) = (0usize, None::<(usize, f64)>);
        for (i, (x, y)) in g.iter().zip(n).enumerate() {
            if self.skip(x, y) {
                continue;
            }
            self.out.numbers += 1;
            let excess = match (x.as_f64(), y.as_f64()) {
                (Some(a), Some(b)) => {
                    let d = (a - b).abs();
                    let tol = rtol * a.abs().max(b.abs()) + floor;
                    if d > tol {
                        d / tol
                    } else {
                        continue;
                    }
                }
                _ if x == y => continue,
                _ => f64::INFINITY,
            };
            moved += 1;
            if worst.is_none_or(|(_, e)| excess > e) {
                worst = Some((i, excess));
            }
        }
        if let Some((i, _)) = worst {
            self.push(path.to_string(), Change::Moved, g[i].clone(), n[i].clone());
            if let Some(d) = self.out.differences.last_mut() {
                d.moved = moved;
                d.of = g.len();
                d.index = (g.len() > 1).then_some(i);
            }
        }
    }
}

/// A list of numbers (with `null` for undefined values), at least one a number.
fn numeric(v: &[Value]) -> bool {
    v.iter().all(|x| x.is_number() || x.is_null()) && v.iter().any(Value::is_number)
}

#[cfg(test)]
mod tests;
