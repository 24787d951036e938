//! Value types shared by several analysis kinds: grids of speeds or frequencies, body coordinates.

use super::{CheckCtx, S};
use crate::error::Result;
use crate::model::{BodyId, Dir, GearModel};
use serde::de::{self, MapAccess, SeqAccess, Visitor};
use serde::{Deserialize, Deserializer};
use std::fmt;

/// A list of values, `[0, 500, 1000]`, or an evenly spaced range, `{from: 0, to: 2000, points: 5}`.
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

impl<'de> Deserialize<'de> for Grid {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V;
        impl<'de> Visitor<'de> for V {
            type Value = Grid;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a list of numbers or a range {from, to, points}")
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
    let v = g.value.values();
    if v.is_empty() || v.len() > max_points {
        return bad(format!("needs 1 to {max_points} values, got {}", v.len()));
    }
    if let Some(x) = v.iter().find(|x| !(x.is_finite() && **x >= lo && **x <= hi)) {
        return bad(format!("value {x} is out of range"));
    }
    Ok(())
}

/// A coordinate of the model: `{body: sun, dir: x}`; planets are `planet1`…`planetN` with directions
/// `radial` (= x), `tangential` (= y) or `u`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CoordSpec {
    /// carrier, ring, sun, planet1, …
    pub body: S<String>,
    /// x, y, u (planets also radial, tangential).
    pub dir: S<String>,
}

/// Why a coordinate does not exist.
enum Missing {
    Body(String),
    Dir(String, bool),
    Removed,
}

impl CoordSpec {
    fn lookup(&self, model: &GearModel) -> std::result::Result<(BodyId, Dir, usize), Missing> {
        let n = model.psi.len();
        let body = match self.body.value.as_str() {
            "carrier" => BodyId::Carrier,
            "ring" => BodyId::Ring,
            "sun" => BodyId::Sun,
            s => match s.strip_prefix("planet").and_then(|k| k.parse::<usize>().ok()) {
                Some(k) if (1..=n).contains(&k) => BodyId::Planet(k),
                _ => return Err(Missing::Body(s.to_string())),
            },
        };
        let planet = !body.is_central();
        let dir = match (self.dir.value.as_str(), planet) {
            ("x", _) | ("radial", true) => Dir::X,
            ("y", _) | ("tangential", true) => Dir::Y,
            ("u", _) => Dir::U,
            (d, _) => return Err(Missing::Dir(d.to_string(), planet)),
        };
        model.index(body, dir).map(|i| (body, dir, i)).ok_or(Missing::Removed)
    }

    /// The DOF index in `model`, if the coordinate exists (checked once by [`CoordSpec::resolve`]).
    pub fn index(&self, model: &GearModel) -> Option<usize> {
        self.lookup(model).ok().map(|x| x.2)
    }

    /// The body and direction, checked against the model.
    pub fn resolve(&self, ctx: &CheckCtx, model: &GearModel, field: &str) -> Result<(BodyId, Dir)> {
        let n = model.psi.len();
        match self.lookup(model) {
            Ok((b, d, _)) => Ok((b, d)),
            Err(Missing::Body(s)) => Err(ctx.error(
                &self.body,
                &format!("{field}.body"),
                format!("no body `{s}` in this gear"),
                Some(format!("bodies: carrier, ring, sun, planet1 … planet{n}")),
            )),
            Err(Missing::Dir(d, planet)) => {
                let allowed = if planet { "x (radial), y (tangential), u" } else { "x, y, u" };
                Err(ctx.error(
                    &self.dir,
                    &format!("{field}.dir"),
                    format!("unknown direction `{d}`"),
                    Some(format!("directions: {allowed}")),
                ))
            }
            Err(Missing::Removed) => Err(ctx.error(
                &self.body,
                &format!("{field}.body"),
                format!("`{}` is removed from this model", self.body.value),
                None,
            )),
        }
    }
}
