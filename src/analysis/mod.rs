//! Stage 3: analyses. Each kind is one file here implementing [`Analysis`] and one line in the
//! [`kinds!`] registry below, which generates the kind names and the kind-first deserializer.
//!
//! Each kind's file holds its `Spec` (parameters), its `Results` (a typed result, `Serialize +
//! JsonSchema`: results.json is its serialisation), the solver that computes it, and a `present` step that
//! builds the report's blocks (text, tables, figures as [`crate::present`] data) from the result alone;
//! only `plot` and `report` turn those into markup.

use crate::error::Result;
use crate::input::CheckCtx;
use crate::model::GearParams;

/// What every analysis kind implements.
pub trait Analysis: Send + Sync {
    /// Validates the kind's parameters against the gear (called once, by `spec::check`).
    fn check(&self, ctx: &CheckCtx) -> Result<()>;
    /// What the analysis will cost (memory, work), estimated at check time from the spec and the model's
    /// size; [`crate::input::CheckCtx::within_budget`] refuses a cost over the budget.
    fn cost(&self, _ctx: &CheckCtx) -> crate::input::budget::Cost {
        crate::input::budget::Cost::default()
    }
    /// The files the analysis reads (relative to the spec's folder resolved), so that no report replaces them.
    fn inputs(&self, _spec_path: &std::path::Path) -> Vec<std::path::PathBuf> {
        Vec::new()
    }
    /// Whether the kind needs a gear (most do); a kind that also runs on a plain `system:` says false.
    fn needs_gear(&self) -> bool {
        true
    }
    /// Runs the analysis.
    fn run(&self, ctx: &RunCtx) -> Result<Output>;
    /// The response channels whose FRFs the analysis estimates, for other analyses to take as
    /// `frf: {estimate: <id>, response: <channel>}` (only `frf_estimate` has any).
    fn estimated_responses(&self) -> Option<Vec<String>> {
        None
    }
    /// The estimated receptance of `response` (with [`Analysis::estimated_responses`]).
    fn estimated_frf(&self, _ctx: &RunCtx, _response: &str) -> Result<measured_frf::Measured> {
        Err(crate::error::Error::Numerical("this analysis estimates no FRF".into()))
    }
    /// Whether the analysis identifies modes with shapes at model coordinates, for `validation` to pair
    /// by MAC (`modal_identification` whose channels all name their coordinate).
    fn identifies_modes(&self) -> bool {
        false
    }
    /// The identified modes (with [`Analysis::identifies_modes`]).
    fn identified_modes(&self, _ctx: &RunCtx) -> Result<modal_identification::IdentifiedModes> {
        Err(crate::error::Error::Numerical("this analysis identifies no modes".into()))
    }
    /// Whether the kind shards (`run --shard K/N`); one that does not runs whole at `merge`.
    fn shards(&self) -> bool {
        false
    }
    /// Sharding: computes part `k` of `n` of the work as JSON (called only when [`Analysis::shards`]).
    fn run_part(&self, _ctx: &RunCtx, _k: u64, _n: u64) -> Result<serde_json::Value> {
        Err(crate::error::Error::Numerical("this analysis kind does not shard".into()))
    }
    /// `merge`: checks one part (shard `k` of `n`) before it is trusted: which cases it holds, that their
    /// inputs are the ones this spec gives, that its numbers are physical. The message names what is wrong.
    fn verify_part(
        &self,
        _ctx: &RunCtx,
        _k: u64,
        _n: u64,
        _part: &serde_json::Value,
    ) -> std::result::Result<(), String> {
        Ok(())
    }
    /// `merge`: the result from every part `run_part` produced, in shard order; gives the same output as
    /// `run`.
    fn run_merged(&self, ctx: &RunCtx, _parts: &[serde_json::Value]) -> Result<Output> {
        self.run(ctx)
    }
}

/// What `run` receives.
pub struct RunCtx<'a> {
    /// The gear or system as specified.
    pub plant: &'a crate::input::Plant,
    /// The loaded recordings.
    pub recordings: &'a [crate::recording::Recording],
    /// The spec file (data paths are relative to its folder).
    pub spec_path: &'a std::path::Path,
    /// `over`: the parameter path and its values.
    pub over: Option<&'a (String, Vec<f64>)>,
    /// The work budget.
    pub limits: &'a crate::input::budget::Limits,
    /// The spec's other analyses, by id (an estimated FRF is another analysis's result).
    pub peers: &'a dyn Peers,
}

/// The analyses of a spec, found by id.
pub trait Peers {
    /// The analysis with this id, if the spec has one.
    fn analysis(&self, id: &str) -> Option<&dyn Analysis>;
}

/// One case of an analysis: the gear with the `over` value applied.
pub struct Case {
    /// The `over` value, if any.
    pub value: Option<f64>,
    /// The gear for this case.
    pub gear: GearParams,
}

impl RunCtx<'_> {
    /// The gear (checked to exist by the analysis's `check`).
    pub fn gear(&self) -> Result<&GearParams> {
        match self.plant {
            crate::input::Plant::Gear(g) => Ok(g),
            _ => Err(crate::error::Error::Numerical("this analysis needs a gear".into())),
        }
    }

    /// The cases to run: one per `over` value, or the gear itself.
    pub fn cases(&self) -> Result<Vec<Case>> {
        match self.over {
            None => Ok(vec![Case { value: None, gear: self.gear()?.clone() }]),
            Some((path, values)) => values
                .iter()
                .map(|&v| {
                    let mut gear = self.gear()?.clone();
                    gear.set(path, v).map_err(crate::error::Error::Numerical)?;
                    Ok(Case { value: Some(v), gear })
                })
                .collect(),
        }
    }
}

pub use crate::present::{Block, Cell, Column, Datum, Table, Tidy};

/// The result of an analysis.
#[derive(Debug, Clone)]
pub struct Output {
    /// The kind's typed result serialised: its object in results.json (after `id` and `kind`).
    pub data: serde_json::Map<String, serde_json::Value>,
    /// What the report shows, built by the kind's `present` from the typed result.
    pub blocks: Vec<Block>,
}

impl Output {
    /// The output of a kind: its typed result (results.json is its serialisation and nothing else) and
    /// the blocks its `present` step built from it.
    pub fn new<R: serde::Serialize>(result: &R, blocks: Vec<Block>) -> Result<Output> {
        match serde_json::to_value(result) {
            Ok(serde_json::Value::Object(data)) => Ok(Output { data, blocks }),
            Ok(_) => Err(crate::error::Error::Numerical("a result did not serialise to an object".into())),
            Err(e) => Err(crate::error::Error::Numerical(format!("a result did not serialise: {e}"))),
        }
    }
}

/// The JSON Schema (draft-07) of results.json, generated from every kind's typed result: the top-level
/// object, and one variant per kind for the analyses (its result's fields with `id`, `kind` and
/// `expectations`), or an analysis that failed (`id`, `kind`, `error`). Every object is closed
/// (`additionalProperties: false`) except the maps keyed by name (channels, grid values).
pub fn results_schema() -> serde_json::Value {
    use serde_json::{json, Value};
    let mut g = schemars::generate::SchemaSettings::draft07().into_generator();
    let expectation = json!({
        "type": "object",
        "description": "One `expect:` selector and what it found",
        "required": ["selector", "expected", "got", "rel_tol", "abs_tol", "pass"],
        "properties": {
            "selector": {"type": "string"},
            "expected": {"type": "array"},
            "got": {"type": "array"},
            "rel_tol": {"type": "number"},
            "abs_tol": {"type": "number"},
            "pass": {"type": "boolean"}
        }
    });
    let expectations = json!({"type": "array", "items": expectation});
    let mut variants: Vec<Value> = result_schemas(&mut g)
        .into_iter()
        .map(|(name, s)| {
            let mut v = s.to_value();
            if let Some(o) = v.as_object_mut() {
                let props = o.entry("properties").or_insert_with(|| json!({}));
                if let Some(p) = props.as_object_mut() {
                    let mut with = serde_json::Map::new();
                    with.insert("id".into(), json!({"type": "string", "description": "The analysis's id"}));
                    with.insert("kind".into(), json!({"const": name}));
                    with.extend(std::mem::take(p));
                    with.insert("expectations".into(), expectations.clone());
                    *p = with;
                }
                let req = o.entry("required").or_insert_with(|| json!([]));
                if let Some(r) = req.as_array_mut() {
                    r.insert(0, json!("kind"));
                    r.insert(0, json!("id"));
                }
                o.insert("title".into(), json!(format!("kind: {name}")));
            }
            v
        })
        .collect();
    variants.push(json!({
        "title": "an analysis that failed",
        "type": "object",
        "required": ["id", "kind", "error"],
        "properties": {
            "id": {"type": "string"},
            "kind": {"enum": KIND_NAMES},
            "error": {"type": "string", "description": "Why it failed (the other analyses still ran)"},
            "expectations": expectations
        }
    }));
    let mut schema = json!({
        "$schema": "http://json-schema.org/draft-07/schema#",
        "title": "gearlab results",
        "description": "results.json of a gearlab report: every number the report shows",
        "type": "object",
        "required": ["gearlab_version", "title", "spec", "spec_sha256", "analyses"],
        "properties": {
            "gearlab_version": {"type": "string"},
            "title": {"type": "string"},
            "spec": {"type": "string", "description": "The spec's file name"},
            "spec_sha256": {"type": "string", "pattern": "^[0-9a-f]{64}$"},
            "expectations": {
                "type": "object",
                "required": ["passed", "total"],
                "properties": {"passed": {"type": "integer", "minimum": 0}, "total": {"type": "integer", "minimum": 0}}
            },
            "analyses": {"type": "array", "items": {"oneOf": variants}}
        }
    });
    let defs: serde_json::Map<String, Value> = g.take_definitions(true).into_iter().collect();
    if !defs.is_empty() {
        schema["definitions"] = Value::Object(defs);
    }
    close_objects(&mut schema);
    schema
}

/// Sets `additionalProperties: false` on every object schema that lists its properties and says nothing
/// about others (schemars leaves them open).
fn close_objects(v: &mut serde_json::Value) {
    use serde_json::Value;
    match v {
        Value::Object(o) => {
            if o.contains_key("properties") && !o.contains_key("additionalProperties") {
                o.insert("additionalProperties".into(), Value::Bool(false));
            }
            for (_, x) in o.iter_mut() {
                close_objects(x);
            }
        }
        Value::Array(a) => a.iter_mut().for_each(close_objects),
        _ => {}
    }
}

/// The results schema (built once) and, for a kind, its variant: the object schema of one analysis of that
/// kind in results.json; `$ref`s point into the schema's `definitions`.
pub fn result_schema_of(kind: &str) -> Option<(&'static serde_json::Value, &'static serde_json::Value)> {
    static SCHEMA: std::sync::OnceLock<serde_json::Value> = std::sync::OnceLock::new();
    let root = SCHEMA.get_or_init(results_schema);
    let variant = root["properties"]["analyses"]["items"]["oneOf"]
        .as_array()?
        .iter()
        .find(|v| v["properties"]["kind"]["const"].as_str() == Some(kind))?;
    Some((root, variant))
}

pub mod measured_frf;

macro_rules! kinds {
    ($($name:ident),* $(,)?) => {
        $(pub mod $name;)*
        /// Every analysis kind, as written in specs.
        pub const KIND_NAMES: &[&str] = &[$(stringify!($name)),*];
        /// The JSON Schema of every kind's result (its object in results.json, without `id` and `kind`),
        /// by kind name.
        pub(crate) fn result_schemas(g: &mut schemars::SchemaGenerator) -> Vec<(&'static str, schemars::Schema)> {
            vec![$((stringify!($name), <$name::Results as schemars::JsonSchema>::json_schema(g))),*]
        }
        /// The JSON Schema of every kind's parameters, by kind name.
        pub(crate) fn kind_schemas(g: &mut schemars::SchemaGenerator) -> Vec<(&'static str, schemars::Schema)> {
            vec![$((stringify!($name), <$name::Spec as schemars::JsonSchema>::json_schema(g))),*]
        }
        /// Deserializes the parameters of `kind` from the rest of its map (the spec loader passes the map
        /// after `kind`, so errors inside keep their exact position).
        pub fn deserialize_kind<'de, M: serde::de::MapAccess<'de>>(
            kind: &str,
            rest: M,
        ) -> std::result::Result<Box<dyn Analysis>, M::Error> {
            use serde::Deserialize;
            let d = || serde::de::value::MapAccessDeserializer::new(rest);
            match kind {
                $(stringify!($name) => Ok(Box::new($name::Spec::deserialize(d())?)),)*
                other => Err(serde::de::Error::custom(format!("unknown analysis kind `{other}`"))),
            }
        }
    };
}

// The registry: one line per analysis kind.
kinds!(
    modal,
    frame_comparison,
    campbell,
    damping_vs_speed,
    pole_map,
    frf,
    kinematics,
    forced_response,
    pole_placement,
    actuator_comparison,
    spectra,
    pca,
    fit,
    sensitivity,
    validation,
    bearing_stiffness,
    modal_parameters,
    study,
    frf_estimate,
    parametric_stability,
    mesh_forces,
    mac,
    modal_identification,
    run_up,
);
