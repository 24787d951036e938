//! Modes on the gear's geometry for test software (shared by the model's modes and the identified ones):
//! the bodies of a planetary stage as UFF rigid bodies ([`crate::recording::uff::geometry`]) and a shape
//! given on the model's coordinates as their nodal translations.
//!
//! Nodes: carrier 1, ring 2, sun 3, planet n 3 + n at their centres (the numbers of the UFF 58 files
//! gearlab writes); body b's rim nodes 1000·b + 1, …. Central gears have 8 rim nodes on their base circle,
//! planets 6 on theirs, the carrier one at each pin (its pin circle). A shape's x, y of a central member
//! are the global axes (in the rotating frame, the carrier's axes at the instant they coincide); a planet's
//! radial and tangential components turn by its angle ψ_n into the global axes; u is the displacement
//! along the body's base circle (pin circle), which is exactly the tangential displacement of its rim.

use crate::model::geometry::{Radii, RadiiSource};
use crate::model::{self, BodyId, Dir};
use crate::numerics::C64;
use crate::recording::uff::geometry::{translations, write_geometry, Body, Motion};
use crate::recording::uff::Mode;

/// The bodies of a stage with `angles_deg` planets (`ring`: whether the model has the ring).
pub fn bodies(angles_deg: &[f64], radii: &Radii, ring: bool) -> Vec<Body> {
    let even = |n: usize| (0..n).map(|k| k as f64 * std::f64::consts::TAU / n as f64).collect::<Vec<f64>>();
    let pins: Vec<f64> = angles_deg.iter().map(|a| a.to_radians()).collect();
    let gear = |node: i64, name: &str, centre: [f64; 2], radius: f64, n: usize| Body {
        node,
        name: name.into(),
        centre,
        radius,
        rim: even(n),
        circle: true,
    };
    let mut out = vec![Body {
        node: 1,
        name: "carrier".into(),
        centre: [0.0, 0.0],
        radius: radii.carrier,
        rim: pins.clone(),
        circle: false,
    }];
    if ring {
        out.push(gear(2, "ring", [0.0, 0.0], radii.ring, 8));
    }
    out.push(gear(3, "sun", [0.0, 0.0], radii.sun, 8));
    for (n, psi) in pins.iter().enumerate() {
        let (s, c) = psi.sin_cos();
        out.push(gear(
            4 + n as i64,
            &format!("planet{}", n + 1),
            [radii.carrier * c, radii.carrier * s],
            radii.planet,
            6,
        ));
    }
    out
}

fn body_id(node: i64) -> BodyId {
    match node {
        1 => BodyId::Carrier,
        2 => BodyId::Ring,
        3 => BodyId::Sun,
        n => BodyId::Planet((n - 3) as usize),
    }
}

/// The motion of each body under a shape on the coordinates `dofs` (`sun.x`, `planet1.radial`, …);
/// coordinates the shape does not give (an identified mode's unmeasured ones) are zero.
pub fn motions(bodies: &[Body], dofs: &[String], shape: &[C64]) -> Vec<Motion> {
    let q = |b: BodyId, d: Dir| {
        let label = model::Dof { body: b, dir: d }.label();
        dofs.iter().position(|l| *l == label).and_then(|i| shape.get(i).copied()).unwrap_or_default()
    };
    bodies
        .iter()
        .map(|body| {
            let b = body_id(body.node);
            let (a, t, u) = (q(b, Dir::X), q(b, Dir::Y), q(b, Dir::U));
            if let BodyId::Planet(_) = b {
                let psi = body.centre[1].atan2(body.centre[0]);
                let (s, c) = psi.sin_cos();
                Motion { x: a * c - t * s, y: a * s + t * c, u }
            } else {
                Motion { x: a, y: t, u }
            }
        })
        .collect()
}

/// A mode for [`modes_uff`]: number, frequency (Hz), damping ratio, pole where the shape is complex, and
/// the shape on the coordinates.
pub type ModeOut = (usize, f64, f64, Option<C64>, Vec<C64>);

/// One UFF file: the header, the stage's geometry and every mode (`(number, frequency Hz, damping ratio,
/// pole where the shape is complex, shape on `dofs`)`) as a dataset 55 of nodal translations.
pub fn modes_uff(title: &str, bodies: &[Body], dofs: &[String], modes: &[ModeOut]) -> String {
    let mut geometry = String::new();
    write_geometry(&mut geometry, title, bodies);
    let zero = C64::new(0.0, 0.0);
    let list: Vec<Mode> = modes
        .iter()
        .map(|(number, f, z, pole, shape)| Mode {
            number: *number,
            frequency_hz: *f,
            damping_ratio: *z,
            pole: *pole,
            nodes: translations(bodies, &motions(bodies, dofs, shape))
                .into_iter()
                .map(|(n, v)| (n, [v[0], v[1], v[2], zero, zero, zero]))
                .collect(),
        })
        .collect();
    crate::recording::uff::write55(title, &geometry, &list)
}

/// The same geometry and modes as [`modes_uff`] in one MAT level-5 file for MATLAB (`load modes.mat`):
/// `node` (N × 1 numbers), `node_xyz` (N × 3, m, the global axes), `trace_lines` (segments, L × 2 node
/// numbers), `dof_node` and `dof_dir` (3N × 1: each row of a shape, direction 1 x, 2 y, 3 z), `mode`,
/// `frequency_hz`, `damping_ratio` (M × 1), `pole` (M × 1, rad/s, where the shapes are complex; a real
/// mode's from its frequency and damping ratio) and
/// `shapes` (3N × M nodal translations, real or complex), in double precision.
pub fn modes_mat(title: &str, bodies: &[Body], dofs: &[String], modes: &[ModeOut]) -> Vec<u8> {
    use crate::recording::mat_out::{write, Value};
    use crate::recording::uff::geometry::{nodes, trace_segments};
    let at = nodes(bodies);
    let n = at.len();
    let segments = trace_segments(bodies);
    let complex = modes.iter().any(|m| m.3.is_some());
    let (mut re, mut im) = (Vec::with_capacity(3 * n * modes.len()), Vec::new());
    for (_, _, _, _, shape) in modes {
        for (_, v) in translations(bodies, &motions(bodies, dofs, shape)) {
            re.extend(v.iter().map(|c| c.re));
            im.extend(v.iter().map(|c| c.im));
        }
    }
    let column = |f: &dyn Fn(&ModeOut) -> f64| Value::column(modes.iter().map(f).collect());
    let mut vars = vec![
        ("description", Value::Text(title.into())),
        ("node", Value::column(at.iter().map(|(k, _)| *k as f64).collect())),
        (
            "node_xyz",
            Value::Real(
                n,
                3,
                [0, 1].iter().flat_map(|&d| at.iter().map(move |(_, p)| p[d])).chain(vec![0.0; n]).collect(),
            ),
        ),
        (
            "trace_lines",
            Value::Real(
                segments.len(),
                2,
                [0, 1].iter().flat_map(|&d| segments.iter().map(move |s| s[d] as f64)).collect(),
            ),
        ),
        ("dof_node", Value::column(at.iter().flat_map(|(k, _)| [*k as f64; 3]).collect())),
        ("dof_dir", Value::column((0..3 * n).map(|k| (k % 3 + 1) as f64).collect())),
        ("mode", column(&|m| m.0 as f64)),
        ("frequency_hz", column(&|m| m.1)),
        ("damping_ratio", column(&|m| m.2)),
    ];
    if complex {
        // A real mode among complex ones: its pole from its frequency and damping ratio.
        let pole = |m: &ModeOut| {
            let w = std::f64::consts::TAU * m.1;
            m.3.unwrap_or(C64::new(-m.2 * w, w * (1.0 - m.2 * m.2).max(0.0).sqrt()))
        };
        vars.push((
            "pole",
            Value::Complex(
                modes.len(),
                1,
                modes.iter().map(|m| pole(m).re).collect(),
                modes.iter().map(|m| pole(m).im).collect(),
            ),
        ));
        vars.push(("shapes", Value::Complex(3 * n, modes.len(), re, im)));
    } else {
        vars.push(("shapes", Value::Real(3 * n, modes.len(), re)));
    }
    // Every name above is a MATLAB identifier and every matrix is filled: the writer cannot refuse them.
    write(title, &vars).unwrap_or_default()
}

/// How the geometry's radii were found, for captions: `base radii from the teeth and module (sun 21.1 mm,
/// …)`.
pub fn radii_text(r: &Radii) -> String {
    let mm = |v: f64| crate::num::sig(v * 1e3, 4);
    let list = format!(
        "sun {} mm, planet {} mm, ring {} mm, pin circle {} mm",
        mm(r.sun),
        mm(r.planet),
        mm(r.ring),
        mm(r.carrier)
    );
    match r.source {
        RadiiSource::Module => format!("base radii from the teeth and the module: {list}"),
        RadiiSource::Teeth => {
            format!("no module given: the teeth's proportions at a ring pitch radius of 100 mm ({list})")
        }
        RadiiSource::Schematic => format!("no teeth given: schematic radii ({list})"),
    }
}
