//! `expect:` blocks: values an analysis's results must reproduce (e.g. the thesis's table), checked on
//! every run, shown as a pass/fail table in the report and turned into a non-zero exit code.
//!
//! ```yaml
//! expect:
//!   modes[0..6].frequency_hz: [0, 1476, 1930, 2658, 7463, 11775]
//!   modes[6].type: translational
//!   solver: {value: symmetric}
//!   rel_tol: 0.005
//! ```
//!
//! A key selects values in the analysis's object of results.json: dotted field names, `[i]` one element,
//! `[a..b]` elements a to b−1, `[*]` every element, `[field=value]` the elements whose field equals value. Numbers pass when |got − want| ≤ max(rel_tol·|want|,
//! abs_tol); strings and booleans must be equal.

pub mod regression;

use crate::error::{Error, Pos};
use crate::input::{Source, S};
use crate::num;
use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer};
use serde_json::{json, Value};
use std::fmt;

/// Default relative tolerance.
pub const REL_TOL: f64 = 1e-3;
/// Default absolute tolerance (so that an expected 0 passes a computed 1e-12).
pub const ABS_TOL: f64 = 1e-9;

/// An `expect:` block as written.
#[derive(Debug, Clone, Default)]
pub struct ExpectSpec {
    /// (selector, expected value, position of the value).
    pub items: Vec<(String, S<Value>)>,
    /// `rel_tol`.
    pub rel_tol: Option<S<f64>>,
    /// `abs_tol`.
    pub abs_tol: Option<S<f64>>,
}

impl<'de> Deserialize<'de> for ExpectSpec {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = ExpectSpec;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a map from result selectors (e.g. `modes[0..6].frequency_hz`) to expected values")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<ExpectSpec, A::Error> {
                let mut e = ExpectSpec::default();
                while let Some(key) = map.next_key::<String>()? {
                    match key.as_str() {
                        "rel_tol" => e.rel_tol = Some(map.next_value()?),
                        "abs_tol" => e.abs_tol = Some(map.next_value()?),
                        _ => {
                            if e.items.iter().any(|(k, _)| *k == key) {
                                return Err(de::Error::custom(format!("duplicate expectation `{key}`")));
                            }
                            let v: S<Value> = map.next_value()?;
                            e.items.push((key, v));
                        }
                    }
                }
                Ok(e)
            }
        }
        d.deserialize_map(V)
    }
}

/// One step of a selector.
#[derive(Debug, Clone, PartialEq)]
enum Step {
    Field(String),
    Index(usize),
    Range(usize, usize),
    All,
    /// `[field=value]`: the elements whose field equals value.
    Filter(String, String),
}

fn parse_selector(s: &str) -> Result<Vec<Step>, String> {
    let mut steps = Vec::new();
    // Split at the dots outside brackets (`[0..6]` holds dots of its own).
    let mut parts = Vec::new();
    let (mut depth, mut start) = (0i32, 0usize);
    for (i, c) in s.char_indices() {
        match c {
            '[' => depth += 1,
            ']' => depth -= 1,
            '.' if depth == 0 => {
                parts.push(&s[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    parts.push(&s[start..]);
    for part in parts {
        let (name, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if name.is_empty() && steps.is_empty() {
            return Err("starts with no field name".into());
        }
        if !name.is_empty() {
            if !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') {
                return Err(format!("`{name}` is not a field name"));
            }
            steps.push(Step::Field(name.to_string()));
        }
        while !rest.is_empty() {
            let close = rest.find(']').ok_or("an unclosed `[`")?;
            let inner = &rest[1..close];
            let bad = || format!("`[{inner}]` is not an index: use [i], [a..b], [*] or [field=value]");
            steps.push(if inner == "*" {
                Step::All
            } else if let Some((f, v)) = inner.split_once('=') {
                if f.is_empty() || !f.chars().all(|c| c.is_ascii_alphanumeric() || c == '_') || v.is_empty() {
                    return Err(bad());
                }
                Step::Filter(f.to_string(), v.to_string())
            } else if let Some((a, b)) = inner.split_once("..") {
                let (a, b): (usize, usize) = (a.parse().map_err(|_| bad())?, b.parse().map_err(|_| bad())?);
                if b <= a {
                    return Err(format!("`[{inner}]` is an empty range"));
                }
                Step::Range(a, b)
            } else {
                Step::Index(inner.parse().map_err(|_| bad())?)
            });
            rest = &rest[close + 1..];
            if !rest.is_empty() && !rest.starts_with('[') {
                return Err(format!("unexpected `{rest}` after `]`"));
            }
        }
    }
    Ok(steps)
}

/// A validated block.
#[derive(Debug, Clone)]
pub struct Expectations {
    items: Vec<Item>,
}

#[derive(Debug, Clone)]
struct Item {
    selector: String,
    steps: Vec<Step>,
    want: Value,
    rel_tol: f64,
    abs_tol: f64,
    line: u64,
}

fn scalar_ok(v: &Value) -> bool {
    matches!(v, Value::Number(_) | Value::String(_) | Value::Bool(_))
}

/// The schemas a selector step may land on: `$ref`s resolved, `anyOf`/`oneOf` alternatives and `allOf`
/// parts (draft-07's wrapper of a described `$ref`) expanded, and `null` (a missing value) left out.
fn alternatives<'a>(root: &'a Value, s: &'a Value, out: &mut Vec<&'a Value>) {
    if let Some(r) = s.get("$ref").and_then(Value::as_str) {
        if let Some(d) = r.strip_prefix("#/definitions/").and_then(|n| root.get("definitions")?.get(n)) {
            alternatives(root, d, out);
        }
        return;
    }
    let mut split = false;
    for key in ["anyOf", "oneOf", "allOf"] {
        if let Some(Value::Array(alts)) = s.get(key) {
            split = true;
            for a in alts {
                alternatives(root, a, out);
            }
        }
    }
    if !split && s.get("type") != Some(&json!("null")) {
        out.push(s);
    }
}

fn of_type(s: &Value, t: &str) -> bool {
    match s.get("type") {
        Some(Value::String(x)) => x == t,
        Some(Value::Array(xs)) => xs.iter().any(|x| x == t),
        None => t == "object" && s.get("properties").is_some(),
        _ => false,
    }
}

/// Resolves a parsed selector against the schema of the analysis's results (`object`, with `$ref`s into
/// `root`): every field must exist and every index must be possible for a fixed-length list; the error
/// says which step is wrong, what is there and, for a misspelt field, the nearest name.
#[allow(clippy::too_many_lines)] // 93 lines: to be split (issue #34, item 7)
fn resolve(steps: &[Step], root: &Value, object: &Value) -> Result<(), String> {
    let mut cur = Vec::new();
    alternatives(root, object, &mut cur);
    let mut many = false;
    let mut at = String::new();
    for s in steps {
        let mut next = Vec::new();
        match s {
            Step::Field(f) => {
                let mut names = Vec::new();
                for c in &cur {
                    match c.get("properties").and_then(|p| p.get(f)) {
                        Some(p) => alternatives(root, p, &mut next),
                        None => match c.get("additionalProperties") {
                            Some(ap) if ap.is_object() => alternatives(root, ap, &mut next),
                            _ => names.extend(
                                c.get("properties")
                                    .and_then(Value::as_object)
                                    .into_iter()
                                    .flat_map(|p| p.keys().cloned()),
                            ),
                        },
                    }
                }
                if next.is_empty() {
                    names.sort();
                    names.dedup();
                    if names.is_empty() {
                        return Err(format!("`{at}` is a value or a list, not an object: it has no field `{f}`"));
                    }
                    let here =
                        if at.is_empty() { "this kind's results have".to_string() } else { format!("`{at}` has") };
                    let mean = crate::input::closest(f, names.iter().map(String::as_str))
                        .map(|m| format!(" — {m}"))
                        .unwrap_or_default();
                    return Err(format!("{here} no field `{f}`{mean} (fields: {})", names.join(", ")));
                }
            }
            Step::Index(_) | Step::Range(..) | Step::All | Step::Filter(..) => {
                let lists: Vec<&Value> = cur.iter().copied().filter(|c| of_type(c, "array")).collect();
                if lists.is_empty() {
                    // An index after a selection of several values applies to that selection.
                    if many && matches!(s, Step::Index(_) | Step::Range(..)) {
                        next = cur.clone();
                        if matches!(s, Step::Index(_)) {
                            many = false;
                        }
                    } else {
                        return Err(format!("`{at}` is not a list, so it takes no `[…]`"));
                    }
                }
                for l in lists {
                    let len =
                        l.get("maxItems").and_then(Value::as_u64).filter(|_| l.get("minItems") == l.get("maxItems"));
                    match (s, len) {
                        (Step::Index(i), Some(n)) if *i as u64 >= n => {
                            return Err(format!(
                                "`{at}` always has {n} elements, so `[{i}]` selects nothing (indices run from 0 to {})",
                                n - 1
                            ))
                        }
                        (Step::Range(_, hi), Some(n)) if *hi as u64 > n => {
                            return Err(format!("`{at}` always has {n} elements, so a range cannot end at {hi}"))
                        }
                        _ => {}
                    }
                    match l.get("items") {
                        Some(Value::Array(each)) => each.iter().for_each(|x| alternatives(root, x, &mut next)),
                        Some(x) => alternatives(root, x, &mut next),
                        None => {}
                    }
                }
                if let Step::Filter(f, _) = s {
                    if !next.iter().any(|c| c.get("properties").and_then(|p| p.get(f)).is_some()) {
                        let names: Vec<String> = next
                            .iter()
                            .filter_map(|c| c.get("properties").and_then(Value::as_object))
                            .flat_map(|p| p.keys().cloned())
                            .collect();
                        let mean = crate::input::closest(f, names.iter().map(String::as_str))
                            .map(|m| format!(" — {m}"))
                            .unwrap_or_default();
                        return Err(format!(
                            "the elements of `{at}` have no field `{f}` to filter on{mean} (fields: {})",
                            names.join(", ")
                        ));
                    }
                }
            }
        }
        many |= matches!(s, Step::Range(..) | Step::All | Step::Filter(..));
        at = extend(&at, s);
        cur = next;
    }
    Ok(())
}

impl ExpectSpec {
    /// Checks selector syntax, values and tolerances; `at` is the analysis path (e.g. `analyses[2]`);
    /// with `schema` (the results schema and the kind's variant, see
    /// [`crate::analysis::result_schema_of`]) every selector is also resolved against the fields the kind's
    /// results have, so a misspelt field fails here, before anything is computed.
    pub fn check(
        &self,
        src: &Source,
        at: &str,
        schema: Option<(&Value, &Value)>,
    ) -> crate::error::Result<Expectations> {
        let tol = |t: &Option<S<f64>>, name: &str, default: f64| -> crate::error::Result<f64> {
            match t {
                None => Ok(default),
                Some(t) if t.value.is_finite() && t.value >= 0.0 && t.value < 1.0e300 => Ok(t.value),
                Some(t) => Err(src.error(t, format!("{at}.expect.{name}"), "must be a non-negative number", None)),
            }
        };
        let (rel, abs) = (tol(&self.rel_tol, "rel_tol", REL_TOL)?, tol(&self.abs_tol, "abs_tol", ABS_TOL)?);
        if self.items.is_empty() {
            let at_pos = self.rel_tol.as_ref().or(self.abs_tol.as_ref());
            let pos = at_pos.map(|t| Pos::from_location(&t.referenced)).unwrap_or_default();
            return Err(src.error_at(
                pos,
                format!("{at}.expect"),
                "lists no expectations",
                Some("e.g. `modes[0..3].frequency_hz: [0, 1476, 1930]`".into()),
            ));
        }
        let mut items = Vec::new();
        for (sel, v) in &self.items {
            let path = format!("{at}.expect.{sel}");
            let steps = parse_selector(sel).map_err(|m| {
                src.error(v, &path, format!("the selector {m}"), Some("select fields of this analysis's results.json, e.g. `modes[0..6].frequency_hz`, `modes[2].type`, `cases[*].value`".into()))
            })?;
            if let Some((root, object)) = schema {
                resolve(&steps, root, object).map_err(|m| {
                    src.error(
                        v,
                        &path,
                        format!("the selector `{sel}` does not fit this kind's results: {m}"),
                        Some("`gearlab schema --results` lists every field of every kind".into()),
                    )
                })?;
            }
            let (mut want, mut rt, mut at_) = (v.value.clone(), rel, abs);
            if let Value::Object(o) = &v.value {
                for k in o.keys() {
                    if !["value", "rel_tol", "abs_tol"].contains(&k.as_str()) {
                        return Err(src.error(
                            v,
                            &path,
                            format!("unknown key `{k}`"),
                            Some("the long form is `{value: ..., rel_tol: ..., abs_tol: ...}`".into()),
                        ));
                    }
                }
                want =
                    o.get("value").cloned().ok_or_else(|| src.error(v, &path, "the long form needs `value`", None))?;
                for (k, slot) in [("rel_tol", &mut rt), ("abs_tol", &mut at_)] {
                    if let Some(t) = o.get(k) {
                        match t.as_f64() {
                            Some(x) if x.is_finite() && x >= 0.0 => *slot = x,
                            _ => return Err(src.error(v, &path, format!("`{k}` must be a non-negative number"), None)),
                        }
                    }
                }
            }
            let ok = match &want {
                Value::Array(a) => !a.is_empty() && a.iter().all(scalar_ok),
                w => scalar_ok(w),
            };
            if !ok {
                return Err(src.error(v, &path, "expected a number, a string, a boolean or a list of them", None));
            }
            items.push(Item {
                selector: sel.clone(),
                steps,
                want,
                rel_tol: rt,
                abs_tol: at_,
                line: v.referenced.line(),
            });
        }
        Ok(Expectations { items })
    }
}

/// The outcome of one expectation.
#[derive(Debug, Clone)]
pub struct Check {
    /// The selector as written.
    pub selector: String,
    /// Its line in the spec.
    pub line: u64,
    /// Expected values.
    pub want: Vec<Value>,
    /// Computed values (empty when the selector found nothing).
    pub got: Vec<Value>,
    /// Tolerances.
    pub rel_tol: f64,
    /// Absolute tolerance.
    pub abs_tol: f64,
    /// Whether every value agrees.
    pub pass: bool,
    /// Why it failed, if it did.
    pub why: Option<String>,
    /// Largest relative deviation over the numbers.
    pub worst_rel: f64,
}

/// The selector `at` extended by one step, as written (`modes[2]`, `modes[type=planet].frequency_hz`).
fn extend(at: &str, s: &Step) -> String {
    match s {
        Step::Field(f) if at.is_empty() => f.clone(),
        Step::Field(f) => format!("{at}.{f}"),
        Step::Index(i) => format!("{at}[{i}]"),
        Step::Range(a, b) => format!("{at}[{a}..{b}]"),
        Step::All => format!("{at}[*]"),
        Step::Filter(f, v) => format!("{at}[{f}={v}]"),
    }
}

/// `[i]` or `[a..b]` of a list; `what` says what the list is, for errors ("`x` has 3 elements").
fn slice<'a>(list: &[&'a Value], s: &Step, what: &str) -> Result<Vec<&'a Value>, String> {
    match *s {
        Step::Index(i) => list.get(i).map(|v| vec![*v]).ok_or_else(|| format!("{what}, no [{i}]")),
        Step::Range(lo, hi) if hi <= list.len() => Ok(list[lo..hi].to_vec()),
        Step::Range(_, hi) => Err(format!("{what}, not {hi}")),
        _ => Ok(list.to_vec()),
    }
}

fn select<'a>(v: &'a Value, steps: &[Step]) -> Result<(Vec<&'a Value>, bool), String> {
    let mut cur = vec![v];
    let mut many = false;
    let mut at = String::new();
    for s in steps {
        // An index or a range applies to each selected list, or, after a selection of several values that
        // are not lists (e.g. `modes[type=rotational].frequency_hz[0..3]`), to that selection.
        let on_selection = matches!(s, Step::Index(_) | Step::Range(..)) && many && !cur.iter().all(|c| c.is_array());
        let mut next = Vec::new();
        if on_selection {
            next = slice(&cur, s, &format!("`{at}` selects {} values", cur.len()))?;
            if let Step::Index(_) = s {
                many = false;
            }
        }
        let each = if on_selection { Vec::new() } else { cur };
        for c in each {
            match s {
                Step::Field(f) => next.push(c.get(f).ok_or_else(|| {
                    let keys =
                        c.as_object().map(|o| o.keys().cloned().collect::<Vec<_>>().join(", ")).unwrap_or_default();
                    format!(
                        "`{at}{}{f}` does not exist{}",
                        if at.is_empty() { "" } else { "." },
                        if keys.is_empty() { String::new() } else { format!(" (fields here: {keys})") }
                    )
                })?),
                Step::Index(_) | Step::Range(..) => {
                    let a: Vec<&Value> = c.as_array().ok_or_else(|| format!("`{at}` is not a list"))?.iter().collect();
                    next.extend(slice(&a, s, &format!("`{at}` has {} elements", a.len()))?);
                }
                Step::All => next.extend(c.as_array().ok_or_else(|| format!("`{at}` is not a list"))?.iter()),
                Step::Filter(f, want) => {
                    let a = c.as_array().ok_or_else(|| format!("`{at}` is not a list"))?;
                    next.extend(a.iter().filter(|e| match e.get(f) {
                        Some(Value::String(s)) => s == want,
                        Some(Value::Number(n)) => want.parse::<f64>().ok() == n.as_f64(),
                        Some(Value::Bool(b)) => want.parse::<bool>().ok() == Some(*b),
                        _ => false,
                    }));
                }
            }
        }
        many |= matches!(s, Step::Range(..) | Step::All | Step::Filter(..));
        at = extend(&at, s);
        cur = next;
    }
    Ok((cur, many))
}

impl Expectations {
    /// Checks the analysis's results object (`None`: the analysis failed).
    pub fn evaluate(&self, results: Option<&Value>) -> Vec<Check> {
        self.items
            .iter()
            .map(|it| {
                let want: Vec<Value> = match &it.want {
                    Value::Array(a) => a.clone(),
                    w => vec![w.clone()],
                };
                let mut c = Check {
                    selector: it.selector.clone(),
                    line: it.line,
                    want: want.clone(),
                    got: Vec::new(),
                    rel_tol: it.rel_tol,
                    abs_tol: it.abs_tol,
                    pass: false,
                    why: None,
                    worst_rel: 0.0,
                };
                let Some(results) = results else {
                    c.why = Some("the analysis failed".into());
                    return c;
                };
                match select(results, &it.steps) {
                    Err(e) => c.why = Some(e),
                    Ok((got, _)) => {
                        // A selector that ends on a list of values compares element by element.
                        c.got = match got.as_slice() {
                            [Value::Array(a)] => a.clone(),
                            _ => got.into_iter().cloned().collect(),
                        };
                        if c.got.len() != want.len() {
                            c.why = Some(format!("selects {} value(s), {} expected", c.got.len(), want.len()));
                            return c;
                        }
                        let mut bad = Vec::new();
                        for (i, (g, w)) in c.got.iter().zip(&want).enumerate() {
                            let ok = match (g.as_f64(), w.as_f64()) {
                                (Some(g), Some(w)) => {
                                    let dev = (g - w).abs();
                                    if w != 0.0 {
                                        c.worst_rel = c.worst_rel.max(dev / w.abs());
                                    }
                                    dev <= (it.rel_tol * w.abs()).max(it.abs_tol)
                                }
                                _ => g == w,
                            };
                            if !ok {
                                bad.push(i);
                            }
                        }
                        c.pass = bad.is_empty();
                        if !c.pass {
                            c.why = Some(format!(
                                "{} of {} outside the tolerance (element{} {})",
                                bad.len(),
                                want.len(),
                                if bad.len() == 1 { "" } else { "s" },
                                bad.iter().map(|i| i.to_string()).collect::<Vec<_>>().join(", ")
                            ));
                        }
                    }
                }
                c
            })
            .collect()
    }
}

fn show(v: &Value) -> String {
    match v {
        Value::Number(n) => n.as_f64().map(|x| num::sig(x, 7)).unwrap_or_else(|| n.to_string()),
        Value::String(s) => s.clone(),
        other => other.to_string(),
    }
}

impl Check {
    /// The row of the report's table: selector, expected, computed, tolerance, result.
    pub fn row(&self) -> Vec<String> {
        let list = |v: &[Value]| v.iter().map(show).collect::<Vec<_>>().join(", ");
        let tol = if self.want.iter().any(|w| w.is_number()) {
            format!("{} % rel, {} abs", num::short(100.0 * self.rel_tol), num::short(self.abs_tol))
        } else {
            "equal".into()
        };
        let result = match (&self.why, self.pass) {
            (_, true) => "pass".to_string(),
            (Some(w), false) => format!("FAIL: {w}"),
            (None, false) => "FAIL".into(),
        };
        vec![
            format!("{} (line {})", self.selector, self.line),
            list(&self.want),
            if self.got.is_empty() { "—".into() } else { list(&self.got) },
            tol,
            result,
        ]
    }

    /// The entry in results.json.
    pub fn json(&self) -> Value {
        json!({
            "selector": self.selector,
            "expected": self.want,
            "got": self.got.iter().map(|g| g.as_f64().map(|x| json!(num::json(x))).unwrap_or_else(|| g.clone())).collect::<Vec<_>>(),
            "rel_tol": self.rel_tol,
            "abs_tol": self.abs_tol,
            "pass": self.pass,
        })
    }
}

/// The report's table of an analysis's expectations: one row per selector on the page; the data CSV has one
/// row per compared value (`selector, line, element`, the expected and computed value as a number or as
/// text, the tolerances, and whether the selector passed).
pub fn table(checks: &[Check]) -> crate::present::Table {
    use crate::present::{Cell, Column, Datum, Table, Tidy};
    let passed = checks.iter().filter(|c| c.pass).count();
    let rows = checks.iter().map(|c| c.row().into_iter().map(Cell::text).collect()).collect();
    let split = |v: Option<&Value>| match v {
        Some(Value::Number(n)) => (n.as_f64().map_or(Datum::Missing, Datum::Num), Datum::Missing),
        Some(Value::String(s)) => (Datum::Missing, Datum::Text(s.clone())),
        Some(other) => (Datum::Missing, Datum::Text(other.to_string())),
        None => (Datum::Missing, Datum::Missing),
    };
    let mut tidy = Vec::new();
    for c in checks {
        for i in 0..c.want.len().max(c.got.len()) {
            let (wn, wt) = split(c.want.get(i));
            let (gn, gt) = split(c.got.get(i));
            tidy.push(vec![
                Datum::Text(c.selector.clone()),
                Datum::Num(c.line as f64),
                Datum::Num(i as f64),
                wn,
                wt,
                gn,
                gt,
                Datum::Num(c.rel_tol),
                Datum::Num(c.abs_tol),
                Datum::Text(c.pass.to_string()),
            ]);
        }
    }
    let columns = ["Selector", "Expected", "Computed", "Tolerance", "Result"].map(Column::new).to_vec();
    Table::new(
        format!("Expectations from the spec's `expect:` block: {passed} of {} pass", checks.len()),
        columns,
        rows,
    )
    .with_tidy(Tidy {
        columns: [
            "selector",
            "line",
            "element",
            "expected_number",
            "expected_text",
            "computed_number",
            "computed_text",
            "rel_tol",
            "abs_tol",
            "pass",
        ]
        .map(String::from)
        .to_vec(),
        rows: tidy,
    })
}

/// A failed expectation as an error (for messages on the terminal).
pub fn failure(id: &str, c: &Check) -> Error {
    Error::Usage(format!(
        "`{id}` expectation `{}` (line {}) failed: {}",
        c.selector,
        c.line,
        c.why.clone().unwrap_or_default()
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn selectors_parse_and_select() {
        assert_eq!(
            parse_selector("modes[0..2].frequency_hz").unwrap(),
            vec![Step::Field("modes".into()), Step::Range(0, 2), Step::Field("frequency_hz".into())]
        );
        assert!(parse_selector("modes[2..1]").is_err());
        assert!(parse_selector("modes[x]").is_err());
        assert!(parse_selector("[0]").is_err());
        let v = json!({"modes": [{"f": 1.0}, {"f": 2.0}, {"f": 3.0}], "cases": [{"modes": [{"f": 9.0}]}]});
        let (got, many) = select(&v, &parse_selector("modes[1..3].f").unwrap()).unwrap();
        assert_eq!((got, many), (vec![&json!(2.0), &json!(3.0)], true));
        let (got, _) = select(&v, &parse_selector("cases[*].modes[0].f").unwrap()).unwrap();
        assert_eq!(got, vec![&json!(9.0)]);
        let t = json!({"modes": [{"t": "rot", "f": 1}, {"t": "tr", "f": 2}, {"t": "rot", "f": 3}], "n": [{"k": 2, "x": 5}]});
        assert_eq!(select(&t, &parse_selector("modes[t=rot].f").unwrap()).unwrap().0, vec![&json!(1), &json!(3)]);
        assert_eq!(select(&t, &parse_selector("n[k=2].x").unwrap()).unwrap().0, vec![&json!(5)]);
        assert!(parse_selector("modes[=x]").is_err());
        assert_eq!(select(&t, &parse_selector("modes[t=rot].f[1]").unwrap()).unwrap().0, vec![&json!(3)]);
        assert_eq!(select(&t, &parse_selector("modes[*].f[0..2]").unwrap()).unwrap().0, vec![&json!(1), &json!(2)]);
        let err = select(&v, &parse_selector("mode[0]").unwrap()).unwrap_err();
        assert!(err.contains("`mode` does not exist (fields here: modes, cases)"), "{err}");
        assert!(select(&v, &parse_selector("modes[0..4].f").unwrap()).unwrap_err().contains("has 3 elements, not 4"));
    }

    #[test]
    fn tolerances_are_relative_with_an_absolute_floor() {
        let e = Expectations {
            items: vec![Item {
                selector: "a".into(),
                steps: parse_selector("a").unwrap(),
                want: json!([0.0, 100.0, "x"]),
                rel_tol: 0.01,
                abs_tol: 1e-9,
                line: 1,
            }],
        };
        assert!(e.evaluate(Some(&json!({"a": [1e-12, 100.99, "x"]})))[0].pass);
        let c = &e.evaluate(Some(&json!({"a": [0.0, 101.01, "x"]})))[0];
        assert!(!c.pass && c.why.as_deref().unwrap().contains("element 1"));
        assert!(!e.evaluate(Some(&json!({"a": [0.0, 100.0, "y"]})))[0].pass);
        assert!(!e.evaluate(Some(&json!({"a": [0.0, 100.0]})))[0].pass);
        assert!(!e.evaluate(None)[0].pass);
    }
}
