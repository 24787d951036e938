//! Parameter paths of a train, for studies: `train.stages.<id>.<gear path>` (a planetary stage: a
//! `gear.` path of [`GearParams::set`] after the stage's id, its geometry excepted),
//! `train.stages.<id>.mesh.<field>` and `train.stages.<id>.<gear>.{mass, inertia, bearing.<f>,
//! torsion.<f>}` (a parallel stage), `train.inertias.<id>.{inertia, torsion.<f>}` and
//! `train.shafts.<id>.{k, c, loss_factor}`.

use super::{Body, StageKind, TrainParams};
use crate::model::{Axis, Damping, GearParams, Mesh};

/// The paths a train study can vary.
pub const SETTABLE: &str = "train.stages.<planetary id>.{carrier,ring,sun,planet}.{mass,inertia_r2}, \
train.stages.<planetary id>.{carrier,ring,sun,planet}.{bearing,torsion}.{k,kx,ky,c,cx,cy,damping_ratio,loss_factor}, \
train.stages.<planetary id>.mesh.{sun_planet,ring_planet}.{k,c,damping_ratio,loss_factor}, \
train.stages.<parallel id>.mesh.{k,c,damping_ratio,loss_factor}, \
train.stages.<parallel id>.<gear>.{mass,inertia}, train.stages.<parallel id>.<gear>.{bearing,torsion}.{k,kx,ky,c,cx,cy,damping_ratio,loss_factor}, \
train.inertias.<id>.inertia, train.inertias.<id>.torsion.{k,c,loss_factor}, train.shafts.<id>.{k,c,loss_factor}";

/// Read or write.
#[derive(Clone, Copy)]
enum Op {
    Get,
    Set(f64),
}

impl TrainParams {
    /// Sets the parameter at `path` (see the module's list).
    pub fn set(&mut self, path: &str, value: f64) -> Result<(), String> {
        self.access(path, Op::Set(value)).map(|_| ())
    }

    /// Reads the parameter at `path` (the inverse of [`TrainParams::set`]; x is read for a `k` pair).
    pub fn get(&self, path: &str) -> Result<f64, String> {
        self.clone().access(path, Op::Get)
    }

    /// Checks what a study may have changed outside the planetary stages (whose gears the caller checks as
    /// gears): every value finite and non-negative, masses and inertias positive.
    pub fn validate(&self) -> Result<(), String> {
        for st in &self.stages {
            match &st.kind {
                StageKind::Planetary(_) => {}
                StageKind::Parallel(pp) => {
                    for g in &pp.gears {
                        body_ok(&g.body).map_err(|e| format!("`{}.{}`: {e}", st.name, g.name))?;
                    }
                    let c_ok = (0..pp.mesh_count()).all(|j| nonneg(pp.mesh_c(j)));
                    if !(nonneg(pp.mesh.k) && c_ok && nonneg(pp.mesh.loss_factor)) {
                        return Err(format!("stage `{}`: mesh stiffness and damping must be non-negative", st.name));
                    }
                }
            }
        }
        for l in &self.inertias {
            let a = &l.torsion;
            if !(l.inertia.is_finite()
                && l.inertia > 0.0
                && nonneg(a.k)
                && nonneg(a.c(l.inertia))
                && nonneg(a.loss_factor))
            {
                return Err(format!("`{}`: its inertia must be positive, its support non-negative", l.name));
            }
        }
        for s in &self.shafts {
            if !(nonneg(s.k) && nonneg(s.c) && nonneg(s.loss_factor)) {
                return Err(format!("shaft `{}`: stiffness and damping must be non-negative", s.name));
            }
        }
        Ok(())
    }

    fn access(&mut self, path: &str, op: Op) -> Result<f64, String> {
        let unknown = || format!("`{path}` is not a parameter that can be varied; allowed: {SETTABLE}");
        let parts: Vec<&str> = path.split('.').collect();
        match parts.as_slice() {
            ["train", "stages", id, rest @ ..] if !rest.is_empty() => {
                let st = self
                    .stages
                    .iter_mut()
                    .find(|s| s.name == *id)
                    .ok_or_else(|| format!("`{path}`: the train has no stage `{id}`"))?;
                match &mut st.kind {
                    StageKind::Planetary(p) => planetary(&mut p.gear, rest, op).ok_or_else(unknown)?,
                    StageKind::Parallel(pp) => match rest {
                        ["mesh", field] => {
                            // A chain's meshes share the mesh spec; its `c` reads (and a ratio scales) on
                            // the first mesh's pair of gears.
                            let (ja, jb) = (pp.gears[0].body.inertia_r2, pp.gears[1].body.inertia_r2);
                            mesh(&mut pp.mesh, (ja, jb), field, op).ok_or_else(unknown)
                        }
                        [gear, tail @ ..] => {
                            let g = pp.gears.iter_mut().find(|g| g.name == *gear).ok_or_else(unknown)?;
                            let r2 = g.base_radius * g.base_radius;
                            match tail {
                                ["mass"] => Ok(scalar(&mut g.body.mass, op)),
                                ["inertia"] => {
                                    let mut j = g.body.inertia_r2 * r2;
                                    let old = scalar(&mut j, op);
                                    g.body.inertia_r2 = j / r2;
                                    Ok(old)
                                }
                                _ => body_axes(&mut g.body, tail, op).ok_or_else(unknown),
                            }
                        }
                        [] => Err(unknown()),
                    },
                }
            }
            ["train", "inertias", id, rest @ ..] => {
                let l = self
                    .inertias
                    .iter_mut()
                    .find(|l| l.name == *id)
                    .ok_or_else(|| format!("`{path}`: the train has no inertia `{id}`"))?;
                match rest {
                    ["inertia"] => Ok(scalar(&mut l.inertia, op)),
                    ["torsion", field @ ("k" | "c" | "loss_factor")] => {
                        axis(&mut l.torsion, l.inertia, field, op).ok_or_else(unknown)
                    }
                    _ => Err(unknown()),
                }
            }
            ["train", "shafts", id, field] => {
                let s = self
                    .shafts
                    .iter_mut()
                    .find(|s| s.name == *id)
                    .ok_or_else(|| format!("`{path}`: the train has no shaft `{id}` (give the shaft an `id`)"))?;
                match *field {
                    "k" => Ok(scalar(&mut s.k, op)),
                    "c" => Ok(scalar(&mut s.c, op)),
                    "loss_factor" => Ok(scalar(&mut s.loss_factor, op)),
                    _ => Err(unknown()),
                }
            }
            _ => Err(unknown()),
        }
    }
}

/// A planetary stage's path after its id, through [`GearParams`]; its geometry (planets, pressure angles)
/// is fixed by the train's kinematics.
fn planetary(g: &mut GearParams, rest: &[&str], op: Op) -> Option<Result<f64, String>> {
    if matches!(rest.first(), Some(&("planets" | "pressure_angle_deg"))) {
        return None;
    }
    let path = format!("gear.{}", rest.join("."));
    let old = match g.get(&path) {
        Ok(v) => v,
        Err(_) => return None,
    };
    if let Op::Set(v) = op {
        if let Err(e) = g.set(&path, v) {
            return Some(Err(e));
        }
    }
    Some(Ok(old))
}

fn nonneg(x: f64) -> bool {
    x.is_finite() && x >= 0.0
}

fn body_ok(b: &Body) -> Result<(), String> {
    if !(b.mass.is_finite() && b.mass > 0.0 && b.inertia_r2.is_finite() && b.inertia_r2 > 0.0) {
        return Err("its mass and inertia must be positive".into());
    }
    if [&b.x, &b.y, &b.u].iter().any(|a| !(nonneg(a.k) && nonneg(a.c(b.mass)) && nonneg(a.loss_factor))) {
        return Err("its stiffness, damping and loss factor must be non-negative".into());
    }
    Ok(())
}

fn scalar(x: &mut f64, op: Op) -> f64 {
    let old = *x;
    if let Op::Set(v) = op {
        *x = v;
    }
    old
}

/// `bearing.<field>` (x and y, or one of them by `kx`/`cx`, `ky`/`cy`) or `torsion.<field>` of a body.
fn body_axes(b: &mut Body, tail: &[&str], op: Op) -> Option<f64> {
    let mass = b.mass;
    match tail {
        ["bearing", field] => {
            let axes: Vec<&mut Axis> = match *field {
                "kx" | "cx" => vec![&mut b.x],
                "ky" | "cy" => vec![&mut b.y],
                _ => vec![&mut b.x, &mut b.y],
            };
            let mut old = None;
            for a in axes {
                let o = axis(a, mass, field, op)?;
                old = old.or(Some(o));
            }
            old
        }
        ["torsion", field] if !field.ends_with('x') && !field.ends_with('y') => axis(&mut b.u, mass, field, op),
        _ => None,
    }
}

/// One support axis's field (`k`, `c`, `damping_ratio`, `loss_factor`; `kx`, `cy`… for a bearing).
fn axis(a: &mut Axis, mass: f64, field: &str, op: Op) -> Option<f64> {
    let (c, unit) = (a.c(mass), 2.0 * (a.k * mass).sqrt());
    let field = match field {
        "kx" | "ky" => "k",
        "cx" | "cy" => "c",
        f => f,
    };
    spring(&mut a.k, &mut a.damping, &mut a.loss_factor, (c, unit), field, op)
}

/// A parallel mesh's field, `j` its gears' I/r_b² (for a damping ratio).
fn mesh(m: &mut Mesh, j: (f64, f64), field: &str, op: Op) -> Option<f64> {
    let (c, unit) = (m.c(j.0, j.1), 2.0 * (m.k * Mesh::equivalent_mass(j.0, j.1)).sqrt());
    spring(&mut m.k, &mut m.damping, &mut m.loss_factor, (c, unit), field, op)
}

/// A spring's `k`, `c`, `damping_ratio` or `loss_factor`, read and (with `Op::Set`) written; `c` is its
/// viscous coefficient and `unit` the coefficient of ζ = 1.
fn spring(
    k: &mut f64,
    damping: &mut Damping,
    loss: &mut f64,
    (c, unit): (f64, f64),
    field: &str,
    op: Op,
) -> Option<f64> {
    let old = match field {
        "k" => *k,
        "c" => c,
        "damping_ratio" => match damping {
            Damping::Ratio(z) => *z,
            _ if unit > 0.0 => c / unit,
            _ => 0.0,
        },
        "loss_factor" => *loss,
        _ => return None,
    };
    if let Op::Set(v) = op {
        match field {
            "k" => *k = v,
            "c" => *damping = Damping::Coefficient(v),
            "damping_ratio" => *damping = Damping::Ratio(v),
            _ => *loss = v,
        }
    }
    Some(old)
}
