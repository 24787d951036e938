//! What analyses of several chapters share: the frame and speed checks, the colours of the mode types, the
//! reading and writing of poles, and measured FRFs.

pub mod geometry;
pub mod measured_frf;

use crate::error::Result;
use crate::input::{CheckCtx, S};
use crate::model::modes::ModeType;
use crate::model::{self, Frame};
use crate::num;
use crate::numerics::C64;

/// The rotating frame at non-zero speed needs isotropic central bearings: anisotropic ones make the
/// equations time-periodic. Shared by every analysis that uses the rotating frame.
pub(crate) fn check_isotropic<T>(ctx: &CheckCtx, at: &S<T>, field: &str) -> Result<()> {
    let anisotropic = match ctx.train() {
        Ok(t) => t.anisotropic_central(),
        Err(_) => model::build(ctx.gear()?).anisotropic_central,
    };
    if anisotropic {
        return Err(ctx.error(at, field, "anisotropic central bearings make the rotating-frame equations time-periodic, not time-invariant", Some("use isotropic bearings (`k`, `c`) in the rotating frame, or `frame: fixed` (the thesis evaluates anisotropic cases only in the fixed frame)".into())));
    }
    Ok(())
}

/// Checks frame/speed combinations shared by every analysis that solves modes at a speed.
pub(crate) fn check_frame_speed(ctx: &CheckCtx, frame: Frame, speed: Option<&S<f64>>) -> Result<()> {
    let Some(s) = speed else { return Ok(()) };
    if !s.value.is_finite() || s.value.abs() > 1e6 {
        return Err(ctx.error(
            s,
            "speed_rpm",
            format!("must be a finite carrier speed up to 1e6 rpm, got {}", s.value),
            None,
        ));
    }
    if frame == Frame::Fixed && s.value != 0.0 {
        return Err(ctx.error(
            s,
            "speed_rpm",
            "the fixed-frame equations (eq. 3.23) have no speed terms",
            Some("use `frame: rotating` to include Coriolis and centripetal terms, or drop `speed_rpm`".into()),
        ));
    }
    if frame == Frame::Rotating && s.value != 0.0 {
        check_isotropic(ctx, s, "speed_rpm")?;
    }
    Ok(())
}

/// Where the excitation line f = order·n/60 crosses a branch whose frequencies `f` (Hz; NaN where
/// unknown) are sampled at the speeds `grid` (rpm): (speed, frequency) interpolated linearly between two
/// speeds where the branch's frequencies are positive and the line passes from one side to the other.
pub(crate) fn line_crossings(order: f64, grid: &[f64], f: &[f64]) -> Vec<(f64, f64)> {
    let line = |s: f64| order * s / 60.0;
    let mut out = Vec::new();
    for k in 1..grid.len().min(f.len()) {
        let (d0, d1) = (f[k - 1] - line(grid[k - 1]), f[k] - line(grid[k]));
        if f[k - 1] > 0.0 && f[k] > 0.0 && d0 != 0.0 && d0.signum() != d1.signum() {
            let t = d0 / (d0 - d1);
            let s = grid[k - 1] + t * (grid[k] - grid[k - 1]);
            out.push((s, line(s)));
        }
    }
    out
}

pub(crate) const TYPES: [ModeType; 4] =
    [ModeType::Rotational, ModeType::Translational, ModeType::Planet, ModeType::Mixed];

/// Colour index of a mode type, the same in every figure.
pub fn type_colour(kind: ModeType) -> usize {
    TYPES.iter().position(|&t| t == kind).unwrap_or(3)
}

/// Parses "-7 ± 265i", "-7+-265i", "-7 + 265i", "-2.5" (a real pole) into s.
pub fn parse_pole(s: &str) -> Option<(C64, bool)> {
    let t: String = s.chars().filter(|c| !c.is_whitespace()).collect();
    let t = t.replace('j', "i").replace("+-", "±").replace("-+", "±");
    let (re, im, pair) = if let Some((a, b)) = t.split_once('±') {
        (a.to_string(), b.trim_end_matches('i').to_string(), true)
    } else if t.ends_with('i') {
        let body = &t[..t.len() - 1];
        let pos = body
            .char_indices()
            .skip(1)
            .filter(|(_, c)| *c == '+' || *c == '-')
            .filter(|(i, _)| !body[..*i].ends_with(['e', 'E']))
            .map(|(i, _)| i)
            .last()?;
        (body[..pos].to_string(), body[pos..].trim_start_matches('+').to_string(), true)
    } else {
        (t.clone(), "0".into(), false)
    };
    let (re, im): (f64, f64) = (re.parse().ok()?, im.parse().ok()?);
    (re.is_finite() && im.is_finite()).then_some((C64::new(re, im.abs()), pair && im != 0.0))
}

/// A pole for reports: `a ± bi` (its conjugate implied) or a real `a`.
pub(crate) fn fmt_pole(p: C64) -> String {
    if p.im.abs() > 0.0 {
        format!("{} ± {}i", num::sig(p.re, 5), num::sig(p.im.abs(), 5))
    } else {
        num::sig(p.re, 5)
    }
}

/// The train's coordinate a spec names: `{body: low_speed.sun, dir: x}` (a planet's `radial`,
/// `tangential`), `{body: generator, dir: u}` (a lumped inertia's rotation, also `θ`), or `{dof: N}`, among
/// the train's coordinate `labels` ([`crate::model::train::TrainModel::labels`]).
pub(crate) fn train_coordinate(
    labels: &[String],
    c: &crate::input::values::CoordSpec,
) -> std::result::Result<usize, String> {
    if let (Some(d), None, None) = (&c.dof, &c.body, &c.dir) {
        return (1..=labels.len())
            .contains(&d.value)
            .then(|| d.value - 1)
            .ok_or_else(|| format!("DOF {} does not exist; DOFs are 1 to {}", d.value, labels.len()));
    }
    let (Some(b), Some(d)) = (&c.body, &c.dir) else {
        return Err("a coordinate needs `body` and `dir`, or `dof` alone".into());
    };
    let lumped = labels.iter().any(|l| *l == format!("{}.θ", b.value));
    let planet = labels.iter().any(|l| *l == format!("{}.radial", b.value));
    let dir = match (d.value.as_str(), lumped, planet) {
        ("u" | "θ" | "theta", true, _) => "θ",
        ("x" | "radial", false, true) => "radial",
        ("y" | "tangential", false, true) => "tangential",
        (x @ ("x" | "y" | "u"), false, _) => x,
        (other, ..) => return Err(format!("unknown direction `{other}` of `{}`", b.value)),
    };
    labels.iter().position(|l| *l == format!("{}.{dir}", b.value)).ok_or_else(|| {
        let mut bodies: Vec<&str> = labels.iter().filter_map(|l| l.rsplit_once('.').map(|(b, _)| b)).collect();
        bodies.dedup();
        format!("no body `{}` in this train; bodies: {}", b.value, bodies.join(", "))
    })
}

/// [`train_coordinate`] with a located error at the coordinate's field.
pub(crate) fn resolve_train_coordinate(
    ctx: &CheckCtx,
    labels: &[String],
    c: &crate::input::values::CoordSpec,
    field: &str,
) -> Result<usize> {
    train_coordinate(labels, c).map_err(|why| {
        let hint =
            Some("write `{body: <stage>.<member>, dir: x}`, `{body: <inertia>, dir: u}` or `{dof: N}`".to_string());
        match (c.body.as_ref().or(c.dir.as_ref()), &c.dof) {
            (Some(at), _) => ctx.error(at, field, why, hint),
            (None, Some(d)) => ctx.error(d, field, why, hint),
            (None, None) => ctx.error(ctx.kind, field, why, hint),
        }
    })
}
