//! What the user wrote and what checking it needs, shared by the spec loader and the analysis kinds: a
//! value with its position ([`S`]), the spec's text for located errors ([`Source`]), the check context
//! of one analysis ([`CheckCtx`]) with its plant and budget ([`budget`]), the value types kinds share
//! ([`values`]: grids, coordinates), ordered maps, data-file resolution and the gear's validity rules.
//! It sits below `analysis` and `spec` (which loads a file into these types and dispatches to the kinds),
//! so neither imports the other's internals.

pub mod budget;
pub mod files;
pub mod names;
pub mod values;

use crate::error::{snippet, Diagnostic, Error, Pos, Result};
use crate::model::excitation::MeshKind;
use crate::model::GearParams;
use serde::de::{self, MapAccess, Visitor};
use serde::{Deserialize, Deserializer};
use serde_saphyr::{Location, Spanned};
use std::fmt;
use std::path::{Path, PathBuf};

/// A value with its position in the spec (serde-saphyr's `Spanned`, plus a JSON Schema that is the
/// value's own).
#[derive(Debug, Clone, PartialEq)]
pub struct S<T> {
    /// The value.
    pub value: T,
    /// Where it is referenced (an alias's use, or the value itself).
    pub referenced: Location,
    /// Where it is defined.
    pub defined: Location,
}

impl<'de, T: Deserialize<'de>> Deserialize<'de> for S<T> {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> std::result::Result<Self, D::Error> {
        let s = Spanned::<T>::deserialize(d)?;
        Ok(S { value: s.value, referenced: s.referenced, defined: s.defined })
    }
}

impl<T: schemars::JsonSchema> schemars::JsonSchema for S<T> {
    fn inline_schema() -> bool {
        true
    }
    fn schema_name() -> std::borrow::Cow<'static, str> {
        T::schema_name()
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        g.subschema_for::<T>()
    }
}

/// A parsed spec with its source, for positions in later errors.
pub struct Source {
    /// Path as given by the user.
    pub path: PathBuf,
    /// File contents.
    pub text: String,
}

impl Source {
    /// A diagnostic at the position of a spanned value.
    pub fn error<T>(
        &self,
        at: &S<T>,
        path: impl Into<String>,
        message: impl Into<String>,
        hint: Option<String>,
    ) -> Error {
        self.error_at(Pos::from_location(&at.referenced), path, message, hint)
    }

    /// A diagnostic at a position.
    pub fn error_at(
        &self,
        pos: Pos,
        path: impl Into<String>,
        message: impl Into<String>,
        hint: Option<String>,
    ) -> Error {
        Error::Spec(Box::new(Diagnostic {
            file: self.path.display().to_string(),
            pos,
            path: path.into(),
            message: message.into(),
            hint,
            snippet: snippet(&self.text, pos),
        }))
    }
}

/// What an analysis's `check` receives.
pub struct CheckCtx<'a> {
    /// The spec source, to build located errors.
    pub source: &'a Source,
    /// The validated gear or system.
    pub plant: &'a Plant,
    /// The analysis's path, e.g. `analyses[2]`.
    pub at: &'a str,
    /// The analysis's `kind` (for errors about the analysis as a whole).
    pub kind: &'a S<String>,
    /// The loaded recordings.
    pub recordings: &'a [crate::recording::Recording],
    /// The work budget.
    pub limits: &'a budget::Limits,
    /// `over`: the parameter path and its values.
    pub over: Option<&'a (String, Vec<f64>)>,
    /// Warnings collected while checking (a deprecated spelling): printed on the terminal, never fatal.
    pub warnings: &'a std::cell::RefCell<Vec<String>>,
    /// The FRFs other analyses estimate (`frf_estimate`): (analysis id, its response channels).
    pub estimates: &'a [(String, Vec<String>)],
    /// The analyses that identify modes with shapes at model coordinates (`modal_identification` whose
    /// channels all name their coordinate), by id.
    pub identifications: &'a [String],
    /// The loader of the data files the analyses name (each read once, here at check time).
    pub files: &'a files::Files,
}

/// What the analyses run on: a gear, or a plain second-order system.
#[derive(Debug, Clone)]
#[allow(clippy::large_enum_variant)] // a plan holds exactly one plant
pub enum Plant {
    /// A planetary gear.
    Gear(GearParams),
    /// `system: {mass, damping, stiffness}`.
    System(crate::model::SecondOrder),
    /// `train:` a gear train.
    Train(Box<crate::model::train::TrainParams>),
    /// Neither: a signals-only spec (recordings and signal analyses).
    None,
}

impl Plant {
    /// The number of coordinates (DOFs) of the model, 3·(N + 3) for a gear (less 3 without the ring),
    /// without building it.
    pub fn dofs(&self) -> usize {
        match self {
            Plant::Gear(g) => 3 * (g.planet_count() + if g.remove_ring { 2 } else { 3 }),
            Plant::System(s) => s.n(),
            Plant::Train(t) => t.dofs(),
            Plant::None => 0,
        }
    }
}

impl CheckCtx<'_> {
    /// The number of coordinates (DOFs) of the model (0 without a gear or system).
    pub fn dofs(&self) -> usize {
        self.plant.dofs()
    }

    /// The gear, or an error at the analysis's kind when the spec has a plain `system:`.
    pub fn gear(&self) -> Result<&GearParams> {
        match self.plant {
            Plant::Gear(g) => Ok(g),
            Plant::None => Err(self.error(
                self.kind,
                "kind",
                format!("`{}` needs a `gear:`, and this spec has none", self.kind.value),
                Some("describe the gear: planets, pressure_angle_deg, carrier, ring, sun, planet, mesh; without a gear only `spectra`, `pca`, `bearing_stiffness` and `modal_parameters` run".into()),
            )),
            Plant::System(_) => Err(self.error(
                self.kind,
                "kind",
                format!("`{}` needs a `gear:`; this spec has a plain `system:`", self.kind.value),
                Some("plain systems support `pole_placement`".into()),
            )),
            Plant::Train(_) => Err(self.error(
                self.kind,
                "kind",
                format!("`{}` works on one planetary stage (`gear:`); this spec has a `train:`", self.kind.value),
                Some("a train runs `train_modal`, `train_campbell`, `train_kinematics`, `damping_vs_speed` and `study`".into()),
            )),
        }
    }

    /// The train, or an error at the analysis's kind when the spec has none.
    pub fn train(&self) -> Result<&crate::model::train::TrainParams> {
        match self.plant {
            Plant::Train(t) => Ok(t),
            _ => Err(self.error(
                self.kind,
                "kind",
                format!("`{}` needs a `train:`, and this spec has none", self.kind.value),
                Some("describe the train: `train: {input, output, stages, inertias, shafts}`; a single stage's analyses are `modal`, `campbell`, `kinematics`".into()),
            )),
        }
    }

    /// The key a value was written under (the name before its `:`), to tell an old spelling read through
    /// a serde alias from the current one; `None` when it cannot be read (e.g. an alias `*a`).
    pub fn written_key<T>(&self, at: &S<T>) -> Option<String> {
        let pos = Pos::from_location(&at.referenced);
        let line_start: usize =
            self.source.text.split_inclusive('\n').take(pos.line.saturating_sub(1) as usize).map(str::len).sum();
        let line = self.source.text.get(line_start..)?.lines().next()?;
        let col = line.char_indices().nth(pos.column.saturating_sub(1) as usize).map_or(line.len(), |(i, _)| i);
        let before = self.source.text.get(..line_start + col)?;
        let before = before.trim_end().strip_suffix(':')?.trim_end();
        let key: String = before.chars().rev().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
        (!key.is_empty()).then(|| key.chars().rev().collect())
    }

    /// The name a field was written under: `old` when the spec used that deprecated spelling, else `new`
    /// (so errors name what the user wrote).
    pub fn field_name<T>(&self, at: &S<T>, old: &'static str, new: &'static str) -> &'static str {
        if self.written_key(at).as_deref() == Some(old) {
            old
        } else {
            new
        }
    }

    /// Warns when `at` was written under `old`, the deprecated spelling of `new` (read through a serde alias).
    pub fn deprecated_key<T>(&self, at: &S<T>, old: &str, new: &str) {
        if self.written_key(at).as_deref() == Some(old) {
            self.warn(at, old, format!("`{old}` is the old spelling of `{new}` (a list of speeds); it is still read in this release, write `{new}`"));
        }
    }

    /// A warning at a spanned value of this analysis, as `file:line:col: `path`: message`.
    pub fn warn<T>(&self, at: &S<T>, field: &str, message: impl Into<String>) {
        let pos = Pos::from_location(&at.referenced);
        self.warnings.borrow_mut().push(format!(
            "{}:{}:{}: `{}.{field}`: {}",
            self.source.path.display(),
            pos.line,
            pos.column,
            self.at,
            message.into()
        ));
    }

    /// An error at a spanned value of this analysis; `field` is appended to the analysis path.
    pub fn error<T>(
        &self,
        at: &S<T>,
        field: &str,
        message: impl Into<String>,
        hint: impl Into<Option<String>>,
    ) -> Error {
        self.source.error(at, format!("{}.{field}", self.at), message, hint.into())
    }
}

/// "did you mean `x`?" for the candidate closest to `got`, if it is close enough.
pub fn closest<'a>(got: &str, candidates: impl Iterator<Item = &'a str>) -> Option<String> {
    let best = candidates.map(|c| (strsim(got, c), c)).min()?;
    (best.0 <= 2 + got.len() / 4).then(|| format!("did you mean `{}`?", best.1))
}

/// Edit distance with adjacent transpositions (optimal string alignment; short keys only): `mdoes` is one
/// edit from `modes`.
fn strsim(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, x) in d[0].iter_mut().enumerate() {
        *x = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            d[i][j] = (d[i - 1][j] + 1).min(d[i][j - 1] + 1).min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                d[i][j] = d[i][j].min(d[i - 2][j - 2] + 1);
            }
        }
    }
    d[a.len()][b.len()]
}

/// A map that keeps the order of the YAML (channel order matters in reports).
#[derive(Debug, Clone, Default)]
pub struct Ordered<T>(pub Vec<(String, T)>);

impl<'de, T: Deserialize<'de>> Deserialize<'de> for Ordered<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        struct V<T>(std::marker::PhantomData<T>);
        impl<'de, T: Deserialize<'de>> Visitor<'de> for V<T> {
            type Value = Ordered<T>;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a map")
            }
            fn visit_map<A: MapAccess<'de>>(self, mut m: A) -> Result<Ordered<T>, A::Error> {
                let mut v: Vec<(String, T)> = Vec::new();
                while let Some((k, x)) = m.next_entry::<String, T>()? {
                    if v.iter().any(|e| e.0 == k) {
                        return Err(de::Error::custom(format!("duplicate key `{k}`")));
                    }
                    v.push((k, x));
                }
                Ok(Ordered(v))
            }
        }
        d.deserialize_map(V(std::marker::PhantomData))
    }
}

impl<T: schemars::JsonSchema> schemars::JsonSchema for Ordered<T> {
    fn schema_name() -> std::borrow::Cow<'static, str> {
        format!("Map_of_{}", T::schema_name()).into()
    }
    fn json_schema(g: &mut schemars::SchemaGenerator) -> schemars::Schema {
        schemars::json_schema!({"type": "object", "additionalProperties": g.subschema_for::<T>()})
    }
}

/// Resolves a data file relative to the spec (links resolved before the containment check), refusing to
/// leave the spec's folder unless allowed, and anything but a regular file (a FIFO, device or folder is
/// refused before it is opened). `at` is the field path of the file.
pub fn resolve(src: &Source, f: &S<String>, at: &str, allow: bool) -> Result<PathBuf> {
    let given = Path::new(&f.value);
    let base = src.path.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let path = if given.is_absolute() { given.to_path_buf() } else { base.join(given) };
    let canon = path.canonicalize().map_err(|e| {
        src.error(
            f,
            at.to_string(),
            format!("cannot open `{}`: {e}", path.display()),
            Some("the path is relative to the spec's folder".into()),
        )
    })?;
    if !given.is_absolute() && !allow {
        let root = base.canonicalize().map_err(|e| Error::io(base, "cannot resolve the spec's folder", e))?;
        if !canon.starts_with(&root) {
            return Err(src.error(
                f,
                at.to_string(),
                format!("`{}` lies outside the spec's folder", f.value),
                Some(
                    "move the data next to the spec, give an absolute path, or set `allow_outside_spec_folder: true`"
                        .into(),
                ),
            ));
        }
    }
    if !canon.is_file() {
        return Err(src.error(
            f,
            at.to_string(),
            format!("`{}` is not a regular file (a folder, FIFO or device)", f.value),
            Some("give a data file; gearlab does not read pipes or devices".into()),
        ));
    }
    // Read (and report) the path as the user wrote it, relative to where gearlab runs: messages stay the
    // same on every machine.
    Ok(path)
}

/// Checks a gear after a parameter was changed by `over`, a fit or a study: the same rules as the spec.
pub fn validate_params(p: &GearParams) -> std::result::Result<(), String> {
    let bodies = [("carrier", &p.carrier), ("ring", &p.ring), ("sun", &p.sun), ("planet", &p.planet)];
    for (name, b) in bodies {
        if !(b.mass.is_finite() && b.mass > 0.0 && b.inertia_r2.is_finite() && b.inertia_r2 > 0.0) {
            return Err(format!("the {name}'s mass and inertia_r2 must be positive"));
        }
        for a in [&b.x, &b.y, &b.u] {
            let c = a.c(b.mass);
            if !(a.k.is_finite() && a.k >= 0.0 && c.is_finite() && c >= 0.0 && a.loss_factor >= 0.0) {
                return Err(format!("the {name}'s stiffness, damping and loss factor must be non-negative"));
            }
        }
    }
    for (m, kind) in [(&p.sun_planet, MeshKind::SunPlanet), (&p.ring_planet, MeshKind::RingPlanet)] {
        if !(m.k.is_finite() && m.k >= 0.0 && p.mesh_c(kind) >= 0.0 && m.loss_factor >= 0.0) {
            return Err("mesh stiffness and damping must be non-negative".into());
        }
    }
    for a in [p.alpha_sun_deg, p.alpha_ring_deg] {
        if !(a.is_finite() && (0.0..90.0).contains(&a)) {
            return Err("pressure angles must be from 0 to 90 degrees".into());
        }
    }
    conditioning(p).map_err(|(m, _)| m)
}

/// The largest stiffness/mass ratio (ω², s⁻²) a model may have: ω = 1e15 rad/s is no mechanical mode,
/// and beyond it the eigenproblem's entries approach the range of double precision.
pub const MAX_OMEGA2: f64 = 1e30;
/// The largest spread of stiffness/mass ratios: double precision resolves about 16 digits of the largest
/// eigenvalue, so with a wider spread the lowest modes are rounding noise (reported as 0 Hz).
pub const MAX_RATIO_SPREAD: f64 = 1e14;

/// Refuses physically absurd but finite parameters (a stiffness 1e200, a mass 1e-30) whose eigenproblem
/// double precision cannot resolve, with the ratio that makes it meaningless.
/// The error names the body whose parameter is furthest from the others (where to point).
pub(crate) fn conditioning(p: &GearParams) -> std::result::Result<(), (String, &'static str)> {
    let mut bodies = vec![("carrier", &p.carrier), ("sun", &p.sun), ("planet", &p.planet)];
    if !p.remove_ring {
        bodies.push(("ring", &p.ring));
    }
    type Entry = (String, f64, &'static str);
    let mut masses: Vec<Entry> = Vec::new();
    let mut stiff: Vec<Entry> = Vec::new();
    for (name, b) in &bodies {
        masses.push((format!("the {name}'s mass"), b.mass, name));
        masses.push((format!("the {name}'s inertia_r2"), b.inertia_r2, name));
        for (d, a) in [("x", &b.x), ("y", &b.y), ("u", &b.u)] {
            stiff.push((format!("the {name}'s {d} stiffness"), a.k, name));
        }
    }
    stiff.push(("the sun–planet mesh stiffness".into(), p.sun_planet.k, "mesh"));
    if !p.remove_ring {
        stiff.push(("the ring–planet mesh stiffness".into(), p.ring_planet.k, "mesh"));
    }
    let pos = |v: &[Entry]| -> Vec<Entry> { v.iter().filter(|x| x.1 > 0.0).cloned().collect() };
    let (masses, stiff) = (pos(&masses), pos(&stiff));
    let by = |v: &[Entry], max: bool| -> Option<Entry> {
        v.iter().cloned().reduce(|a, b| if (b.1 > a.1) == max { b } else { a })
    };
    // Point at the parameter furthest (in decades) from the median of its kind.
    let median = |v: &[Entry]| -> f64 {
        let mut x: Vec<f64> = v.iter().map(|e| e.1.ln()).collect();
        x.sort_by(f64::total_cmp);
        x[x.len() / 2]
    };
    let culprit = |k: &Entry, m: &Entry| -> &'static str {
        if (k.1.ln() - median(&stiff)).abs() >= (m.1.ln() - median(&masses)).abs() {
            k.2
        } else {
            m.2
        }
    };
    let (Some(kmax), Some(kmin), Some(mmin), Some(mmax)) =
        (by(&stiff, true), by(&stiff, false), by(&masses, false), by(&masses, true))
    else {
        return Ok(());
    };
    let hi = kmax.1 / mmin.1;
    if hi.is_nan() || hi > MAX_OMEGA2 {
        return Err((format!(
            "{} ({:e}) over {} ({:e}) is a stiffness/mass ratio of {hi:e} s⁻² (a natural frequency near {:.1e} Hz), beyond the {MAX_OMEGA2:e} s⁻² a mechanical model can have",
            kmax.0,
            kmax.1,
            mmin.0,
            mmin.1,
            hi.sqrt() / std::f64::consts::TAU
        ), culprit(&kmax, &mmin)));
    }
    let lo = kmin.1 / mmax.1;
    if hi / lo > MAX_RATIO_SPREAD {
        let c = if (kmin.1.ln() - median(&stiff)).abs() > (kmax.1.ln() - median(&stiff)).abs() {
            culprit(&kmin, &mmax)
        } else {
            culprit(&kmax, &mmin)
        };
        return Err((format!(
            "the stiffness/mass ratios span {:.1e} ({} over {} to {} over {}); double precision resolves about 16 digits, so beyond {MAX_RATIO_SPREAD:e} the lowest modes would be rounding noise",
            hi / lo,
            kmin.0,
            mmax.0,
            kmax.0,
            mmin.0
        ), c));
    }
    Ok(())
}
