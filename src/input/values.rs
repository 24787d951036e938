//! Value types shared by several analysis kinds: grids of speeds or frequencies, body coordinates.

use super::{CheckCtx, S};
use crate::error::Result;
use crate::model::{BodyId, Dir, GearModel};
use serde::de::{self, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer};
use std::fmt;

/// A list of values, `[0, 500, 1000]`, or an evenly spaced range, `{from: 0, to: 2000, points: 5}`; a
/// single number is a list of one.
#[derive(Debug, Clone, PartialEq)]
pub enum Grid {
    /// Explicit values.
    List(Vec<f64>),
    /// `points` values from `from` to `to` inclusive.
    Range {
        /// First value.
        from: f64,
        /// Last value.
        to: f64,
        /// Number of values (≥ 2).
        points: usize,
    },
}

impl schemars::JsonSchema for Grid {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        "Grid".into()
    }
    fn json_schema(_: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({
            "description": "A list of values, or an evenly spaced range {from, to, points}, or one value",
            "oneOf": [
                {"type": "number"},
                {"type": "array", "items": {"type": "number"}},
                {"type": "object", "additionalProperties": false, "required": ["from", "to", "points"],
                 "properties": {"from": {"type": "number"}, "to": {"type": "number"}, "points": {"type": "integer", "minimum": 2}}}
            ]
        })
    }
}

impl<'de> Deserialize<'de> for Grid {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Grid;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a list of numbers or a range {from, to, points}")
            }
            fn visit_f64<E: de::Error>(self, x: f64) -> Result<Grid, E> {
                Ok(Grid::List(vec![x]))
            }
            fn visit_i64<E: de::Error>(self, x: i64) -> Result<Grid, E> {
                Ok(Grid::List(vec![x as f64]))
            }
            fn visit_u64<E: de::Error>(self, x: u64) -> Result<Grid, E> {
                Ok(Grid::List(vec![x as f64]))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut s: A) -> Result<Grid, A::Error> {
                let mut v = Vec::new();
                while let Some(x) = s.next_element::<f64>()? {
                    v.push(x);
                }
                Ok(Grid::List(v))
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Grid, A::Error> {
                let (mut from, mut to, mut points) = (None, None, None);
                while let Some(k) = m.next_key::<String>()? {
                    match k.as_str() {
                        "from" => from = Some(m.next_value::<f64>()?),
                        "to" => to = Some(m.next_value::<f64>()?),
                        "points" => points = Some(m.next_value::<u64>()?),
                        other => return Err(de::Error::unknown_field(other, &["from", "to", "points"])),
                    }
                }
                Ok(Grid::Range {
                    from: from.ok_or_else(|| de::Error::missing_field("from"))?,
                    to: to.ok_or_else(|| de::Error::missing_field("to"))?,
                    points: points.ok_or_else(|| de::Error::missing_field("points"))? as usize,
                })
            }
        }
        d.deserialize_any(V)
    }
}

impl Grid {
    /// The number of values (without building them).
    pub fn len(&self) -> usize {
        match self {
            Grid::List(v) => v.len(),
            Grid::Range { points, .. } => (*points).max(2),
        }
    }

    /// Whether there are no values.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The values.
    pub fn values(&self) -> Vec<f64> {
        match self {
            Grid::List(v) => v.clone(),
            Grid::Range { from, to, points } => {
                let n = (*points).max(2);
                (0..n).map(|i| from + (to - from) * i as f64 / (n - 1) as f64).collect()
            }
        }
    }
}

/// Checks a grid: finite values within `[lo, hi]`, 1 to `max_points` of them, a range with from < to.
pub fn check_grid(
    ctx: &CheckCtx,
    g: &S<Grid>,
    field: &str,
    lo: f64,
    hi: f64,
    max_points: usize,
    unit: &str,
) -> Result<()> {
    let bad = |msg: String| {
        Err(ctx.error(g, field, msg, Some(format!("a list like [0, 500, 1000] or a range like {{from: 0, to: 2000, points: 201}}, in {unit}, from {lo} to {hi}"))))
    };
    if let Grid::Range { from, to, points } = &g.value {
        if from >= to || from.is_nan() || to.is_nan() || *points < 2 {
            return bad(format!(
                "a range needs from < to and at least 2 points (got from {from}, to {to}, points {points})"
            ));
        }
    }
    if g.value.is_empty() || g.value.len() > max_points {
        return bad(format!("needs 1 to {max_points} values, got {}", g.value.len()));
    }
    let v = g.value.values();
    if let Some(x) = v.iter().find(|x| !(x.is_finite() && **x >= lo && **x <= hi)) {
        return bad(format!("value {x} is out of range"));
    }
    Ok(())
}

/// A coordinate of the model: `{body: sun, dir: x}`; planets are `planet1`…`planetN` with directions
/// `radial` (= x), `tangential` (= y) or `u`. For a plain `system:` spec, `{dof: 1}` (1-based); `dof`
/// also works for gears (in the DOF order of results.json).
#[derive(Debug, Clone, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct CoordSpec {
    /// carrier, ring, sun, planet1, …
    #[serde(default)]
    pub body: Option<S<String>>,
    /// x, y, u (planets also radial, tangential).
    #[serde(default)]
    pub dir: Option<S<String>>,
    /// A DOF number, 1-based.
    #[serde(default)]
    pub dof: Option<S<usize>>,
}

/// Why a coordinate does not exist.
enum Missing {
    Form,
    Dof(usize, usize),
    Body(String),
    Dir(String, bool),
    Removed,
}

impl CoordSpec {
    fn lookup_in(&self, model: Option<&GearModel>, n: usize) -> std::result::Result<usize, Missing> {
        match (&self.dof, &self.body, &self.dir, model) {
            (Some(d), None, None, _) => {
                if (1..=n).contains(&d.value) {
                    Ok(d.value - 1)
                } else {
                    Err(Missing::Dof(d.value, n))
                }
            }
            (None, Some(b), Some(d), Some(model)) => {
                let np = model.psi.len();
                let body = match b.value.as_str() {
                    "carrier" => BodyId::Carrier,
                    "ring" => BodyId::Ring,
                    "sun" => BodyId::Sun,
                    s => match s.strip_prefix("planet").and_then(|k| k.parse::<usize>().ok()) {
                        Some(k) if (1..=np).contains(&k) => BodyId::Planet(k),
                        _ => return Err(Missing::Body(s.to_string())),
                    },
                };
                let planet = !body.is_central();
                let dir = match (d.value.as_str(), planet) {
                    ("x", _) | ("radial", true) => Dir::X,
                    ("y", _) | ("tangential", true) => Dir::Y,
                    ("u", _) => Dir::U,
                    (other, _) => return Err(Missing::Dir(other.to_string(), planet)),
                };
                model.index(body, dir).ok_or(Missing::Removed)
            }
            _ => Err(Missing::Form),
        }
    }

    /// The coordinate as the spec writes it: `body.dir` or `dof N` (the name under which an analysis
    /// offers an FRF at it, known before the model is built).
    pub fn written(&self) -> String {
        match (&self.body, &self.dir, &self.dof) {
            (Some(b), Some(d), _) => format!("{}.{}", b.value, d.value),
            (_, _, Some(n)) => format!("dof {}", n.value),
            (Some(b), None, None) => b.value.clone(),
            (None, Some(d), None) => d.value.clone(),
            (None, None, None) => String::new(),
        }
    }

    /// The DOF index in `model`, if the coordinate exists (checked once by [`CoordSpec::resolve`]).
    pub fn index(&self, model: &GearModel) -> Option<usize> {
        self.lookup_in(Some(model), model.n()).ok()
    }

    /// The DOF index in a gear model (`Some`) or a plain system of `n` DOFs (`None`), if it exists.
    pub fn index_in(&self, model: Option<&GearModel>, n: usize) -> Option<usize> {
        self.lookup_in(model, n).ok()
    }

    /// Checks the coordinate against the model (`None`: a plain system of `n` DOFs) and returns its index.
    pub fn resolve_in(&self, ctx: &CheckCtx, model: Option<&GearModel>, n: usize, field: &str) -> Result<usize> {
        let np = model.map_or(0, |m| m.psi.len());
        let at_body = || self.body.as_ref().or(self.dir.as_ref());
        match self.lookup_in(model, n) {
            Ok(i) => Ok(i),
            Err(Missing::Form) => {
                let hint = if model.is_some() {
                    "write `{body: sun, dir: x}` or `{dof: 7}`"
                } else {
                    "a plain system's coordinates are `{dof: 1}` … by number"
                };
                let msg = "a coordinate needs `body` and `dir`, or `dof` alone";
                Err(match (at_body(), &self.dof) {
                    (Some(b), _) => ctx.error(b, field, msg, Some(hint.into())),
                    (None, Some(d)) => ctx.error(d, field, msg, Some(hint.into())),
                    (None, None) => ctx.error(ctx.kind, field, msg, Some(hint.into())),
                })
            }
            Err(Missing::Dof(d, n)) => Err(ctx.error(
                self.dof.as_ref().expect("dof given"),
                &format!("{field}.dof"),
                format!("DOF {d} does not exist; DOFs are 1 to {n}"),
                None,
            )),
            Err(Missing::Body(s)) => Err(ctx.error(
                self.body.as_ref().expect("body given"),
                &format!("{field}.body"),
                format!("no body `{s}` in this gear"),
                Some(format!("bodies: carrier, ring, sun, planet1 … planet{np}")),
            )),
            Err(Missing::Dir(d, planet)) => {
                let allowed = if planet { "x (radial), y (tangential), u" } else { "x, y, u" };
                Err(ctx.error(
                    self.dir.as_ref().expect("dir given"),
                    &format!("{field}.dir"),
                    format!("unknown direction `{d}`"),
                    Some(format!("directions: {allowed}")),
                ))
            }
            Err(Missing::Removed) => {
                let b = self.body.as_ref().expect("body given");
                Err(ctx.error(b, &format!("{field}.body"), format!("`{}` is removed from this model", b.value), None))
            }
        }
    }

    /// Checks the coordinate against a gear model.
    pub fn resolve(&self, ctx: &CheckCtx, model: &GearModel, field: &str) -> Result<(BodyId, Dir)> {
        let i = self.resolve_in(ctx, Some(model), model.n(), field)?;
        Ok((model.dofs[i].body, model.dofs[i].dir))
    }
}

/// The frame as written in specs.
#[derive(Debug, Clone, Copy, Deserialize, PartialEq, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum FrameSpec {
    /// Fixed frame.
    Fixed,
    /// Rotating frame.
    Rotating,
}

impl FrameSpec {
    /// The model's frame.
    pub fn frame(self) -> crate::model::Frame {
        match self {
            FrameSpec::Fixed => crate::model::Frame::Fixed,
            FrameSpec::Rotating => crate::model::Frame::Rotating,
        }
    }
}

/// The frame of an operating point: the one default of every kind with a `frame` option. The frame given,
/// else the rotating frame when the carrier turns at some speed of the operating point and the fixed frame
/// when it does not (at 0 rpm the rotating-frame equations, eq. 3.50, are the fixed-frame ones, eq. 3.23,
/// so the default never changes a result; it only spares writing `frame: rotating` beside a speed).
pub fn frame_or_default(frame: Option<&S<FrameSpec>>, carrier_rpm: &[f64]) -> crate::model::Frame {
    match frame {
        Some(f) => f.value.frame(),
        None if carrier_rpm.iter().any(|s| *s != 0.0) => crate::model::Frame::Rotating,
        None => crate::model::Frame::Fixed,
    }
}

/// The operating point of a result: the frame of the equations, the carrier speeds and whether the
/// Coriolis term is kept — three fields spelt the same in every kind's results (flattened into them).
#[derive(Debug, Clone, PartialEq, serde::Serialize, schemars::JsonSchema)]
pub struct OperatingPoint {
    /// The frame of the equations.
    pub frame: crate::model::Frame,
    /// Whether the Coriolis term Ω·G is kept.
    pub coriolis: bool,
    /// The carrier speeds, rpm.
    pub speeds_rpm: Vec<f64>,
}

/// `input: {member, rpm}`.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct InputSpec {
    /// The driven member.
    pub member: S<crate::model::kinematics::Member>,
    /// Its speed, rpm.
    pub rpm: S<f64>,
}
