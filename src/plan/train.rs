//! The `train:` section: a gear train of planetary and parallel stages, lumped inertias and the shafts
//! between them, validated into [`TrainParams`].

use super::gear::{number, opt, BearingSpec};
use super::{GearSpec, Source, S};
use crate::error::Result;
use crate::model::train::{
    Central, Lumped, MemberRef, PairGear, Parallel, Planetary, Shaft, Stage, StageKind, StageRadii, TrainParams,
};
use crate::model::{Axis, Body, Damping};
use serde::Deserialize;

/// The most stages, inertias and shafts a train may have.
pub const MAX_PARTS: usize = 32;

/// `train:`
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TrainSpec {
    /// The member whose speed the analyses give (`speed_rpm`, `speeds_rpm`): a lumped inertia's id or
    /// `stage.member` (`low_speed.carrier`, `high_speed.pinion`).
    pub input: S<String>,
    /// The member the total ratio is taken to (e.g. `generator`).
    pub output: S<String>,
    /// The stages, each `{id, planetary: {…}, fixed}` or `{id, parallel: {…}}`.
    pub stages: S<Vec<StageSpec>>,
    /// Lumped rotating inertias: a rotor, a generator.
    #[serde(default)]
    pub inertias: Vec<LumpedSpec>,
    /// Torsional shafts between two members' rotations.
    #[serde(default)]
    pub shafts: Vec<ShaftSpec>,
}

/// One stage.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct StageSpec {
    /// Its id (letters, digits, `_`, `-`), used in member names `id.sun`.
    pub id: S<String>,
    /// A planetary stage: a `gear:` block (teeth and module required).
    #[serde(default)]
    pub planetary: Option<GearSpec>,
    /// A planetary stage's member held by the housing: `ring` (the usual), `carrier` (a star stage) or
    /// `sun`; its torsional support in the block is the housing's stiffness.
    #[serde(default)]
    pub fixed: Option<S<String>>,
    /// A planetary stage's sun–planet centre distance, mm (default m·(Z_s + Z_p)/2, standard gears); with
    /// profile-shifted gears give it and the operating pressure angles.
    #[serde(default)]
    pub centre_distance_mm: Option<S<f64>>,
    /// A parallel stage: an external gear pair.
    #[serde(default)]
    pub parallel: Option<ParallelSpec>,
}

/// `parallel:`
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ParallelSpec {
    /// Transverse operating pressure angle, degrees.
    pub pressure_angle_deg: S<f64>,
    /// Module, mm.
    pub module_mm: S<f64>,
    /// Centre distance, mm (default m·(Z₁ + Z₂)/2).
    #[serde(default)]
    pub centre_distance_mm: Option<S<f64>>,
    /// Direction of the centre line from the first gear to the second, degrees from x (default 0); with
    /// idlers, every mesh's (a straight chain).
    #[serde(default)]
    pub centre_line_deg: Option<S<f64>>,
    /// With idlers: each mesh's centre line from gear j to gear j + 1, degrees from x, one per mesh
    /// (instead of `centre_line_deg`).
    #[serde(default)]
    pub centre_lines_deg: Option<S<Vec<f64>>>,
    /// The mesh (every mesh of a chain).
    pub mesh: super::gear::MeshSpec,
    /// The gears in mesh order: two, or more with idlers between them (each meshes with the next).
    pub gears: S<Vec<PairGearSpec>>,
}

/// One gear of a parallel stage.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct PairGearSpec {
    /// Its name in member names (`wheel`, `pinion`).
    pub name: S<String>,
    /// Number of teeth.
    pub teeth: S<u32>,
    /// Mass, kg.
    pub mass: S<f64>,
    /// Polar moment of inertia, kg·m².
    pub inertia: S<f64>,
    /// Its bearings (x, y), N/m.
    #[serde(default)]
    pub bearing: Option<BearingSpec>,
}

/// A lumped inertia.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct LumpedSpec {
    /// Its id.
    pub id: S<String>,
    /// Polar moment of inertia, kg·m².
    pub inertia: S<f64>,
    /// Torsional support to the ground (a generator's electrical stiffness, a brake).
    #[serde(default)]
    pub torsion: Option<TorsionalSpec>,
}

/// A torsional spring and damper in N·m/rad and N·m·s/rad.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct TorsionalSpec {
    /// Stiffness, N·m/rad.
    pub k: S<f64>,
    /// Viscous damping, N·m·s/rad.
    #[serde(default)]
    pub c: Option<S<f64>>,
    /// Hysteretic loss factor.
    #[serde(default)]
    pub loss_factor: Option<S<f64>>,
}

/// A shaft.
#[derive(Debug, Deserialize, schemars::JsonSchema)]
#[serde(deny_unknown_fields)]
pub struct ShaftSpec {
    /// Its id (default `a–b`).
    #[serde(default)]
    pub id: Option<S<String>>,
    /// The two members it joins.
    pub between: S<Vec<String>>,
    /// Torsional stiffness, N·m/rad.
    pub k: S<f64>,
    /// Torsional viscous damping, N·m·s/rad.
    #[serde(default)]
    pub c: Option<S<f64>>,
    /// Hysteretic loss factor.
    #[serde(default)]
    pub loss_factor: Option<S<f64>>,
}

fn optional(src: &Source, v: &Option<S<f64>>, path: &str, what: &str) -> Result<f64> {
    Ok(opt(src, v, path, what)?.unwrap_or(0.0))
}

fn id_ok(src: &Source, id: &S<String>, path: &str) -> Result<()> {
    let s = &id.value;
    if s.is_empty() || s.len() > 64 || !s.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-') {
        return Err(src.error(
            id,
            path,
            format!("`{s}` is not an id"),
            Some("use letters, digits, `_` and `-`, e.g. `low_speed`".into()),
        ));
    }
    Ok(())
}

impl TorsionalSpec {
    fn check(&self, src: &Source, at: &str) -> Result<Axis> {
        Ok(Axis {
            k: number(src, &self.k, &format!("{at}.k"), false, "a torsional stiffness in N·m/rad")?,
            damping: match &self.c {
                Some(c) => Damping::Coefficient(number(src, c, &format!("{at}.c"), false, "damping in N·m·s/rad")?),
                None => Damping::None,
            },
            loss_factor: optional(src, &self.loss_factor, &format!("{at}.loss_factor"), "a loss factor")?,
        })
    }
}

impl StageSpec {
    fn check(&self, src: &Source, at: &str) -> Result<Stage> {
        id_ok(src, &self.id, &format!("{at}.id"))?;
        let kind = match (&self.planetary, &self.parallel) {
            (Some(g), None) => StageKind::Planetary(Box::new(self.planetary(src, g, at)?)),
            (None, Some(p)) => {
                if let Some(f) = &self.fixed {
                    return Err(src.error(
                        f,
                        format!("{at}.fixed"),
                        "a parallel stage has no fixed member",
                        Some("its gears turn on housing-fixed bearings; `fixed` belongs to a planetary stage".into()),
                    ));
                }
                StageKind::Parallel(Box::new(p.check(src, &format!("{at}.parallel"))?))
            }
            _ => {
                return Err(src.error(
                    &self.id,
                    at,
                    "a stage is either `planetary: {…}` or `parallel: {…}`",
                    Some(
                        "`planetary` takes a `gear:` block with `fixed: ring`; `parallel` an external gear pair".into(),
                    ),
                ))
            }
        };
        Ok(Stage { name: self.id.value.clone(), kind })
    }

    fn planetary(&self, src: &Source, g: &GearSpec, at: &str) -> Result<Planetary> {
        let prefix = format!("{at}.planetary");
        let gear = g.check_at(src, &prefix)?;
        let Some(teeth) = gear.teeth else {
            return Err(src.error(
                &self.id,
                &prefix,
                "a train's planetary stage needs `teeth: {sun, planet, ring}`",
                Some("the train's speeds and mesh frequencies follow from the teeth".into()),
            ));
        };
        let Some(module) = gear.module_mm else {
            return Err(src.error(
                &self.id,
                &prefix,
                "a train's planetary stage needs `module_mm`",
                Some("the radii that turn rotations into the model's u = r·θ follow from the module".into()),
            ));
        };
        stage_teeth(
            src,
            g.teeth.as_ref().map_or(&self.id.referenced, |t| &t.referenced),
            &prefix,
            teeth,
            gear.remove_ring,
        )?;
        let fixed = self.fixed_member(src, at, gear.remove_ring)?;
        let (zs, zp, zr) = (f64::from(teeth.sun), f64::from(teeth.planet), f64::from(teeth.ring));
        let a = match &self.centre_distance_mm {
            Some(d) => {
                number(src, d, &format!("{at}.centre_distance_mm"), true, "the sun–planet centre distance in mm")?
            }
            None => module * (zs + zp) / 2.0,
        } * 1e-3;
        let a_s = gear.alpha_sun_deg.to_radians();
        // Base radii in proportion to the teeth, scaled so r_bs + r_bp = a·cos α_s (the sun–planet line of
        // action); the ring–planet line of action then needs r_br − r_bp = a·cos α_r. Otherwise the model's
        // rolling motion would not be Willis' kinematics.
        let beta = a * a_s.cos() / (zs + zp);
        let mut gear = gear;
        if teeth.stepped() {
            // A stepped planet's ring-side mesh has its own base pitch (its own module): its base radii are in
            // proportion to its teeth with r_br − r_bp2 = a·cos α_r, the same centre distance.
            let zp2 = f64::from(teeth.planet_ring_side());
            let beta_r = a * gear.alpha_ring_deg.to_radians().cos() / (zr - zp2);
            let radii = StageRadii { sun: beta * zs, planet: beta * zp, ring: beta_r * zr, carrier: a };
            gear.planet_step = Some(beta_r * zp2 / (beta * zp));
            return Ok(Planetary { gear, fixed, radii });
        }
        let radii = StageRadii { sun: beta * zs, planet: beta * zp, ring: beta * zr, carrier: a };
        if !gear.remove_ring {
            let want = ((zr - zp) * beta / a).clamp(-1.0, 1.0).acos().to_degrees();
            if (want - gear.alpha_ring_deg).abs() > 1e-3 {
                return Err(src.error(
                    &g.pressure_angle_deg,
                    format!("{prefix}.pressure_angle_deg"),
                    format!(
                        "the ring–planet pressure angle {}° does not fit the teeth and the centre distance: the ring–planet line of action of these gears is at {:.4}°",
                        crate::num::short(gear.alpha_ring_deg),
                        want
                    ),
                    Some("give the operating pressure angles `{sun, ring}` of the meshes (with profile shift they differ), and `centre_distance_mm`".into()),
                ));
            }
        }
        Ok(Planetary { gear, fixed, radii })
    }

    /// The member the housing holds.
    fn fixed_member(&self, src: &Source, at: &str, remove_ring: bool) -> Result<Central> {
        Ok(match &self.fixed {
            None => {
                return Err(src.error(
                    &self.id,
                    format!("{at}.fixed"),
                    "missing `fixed`: which member the housing holds",
                    Some("`fixed: ring` for the usual stage, `carrier` for a star stage".into()),
                ))
            }
            Some(f) => match f.value.as_str() {
                "ring" if !remove_ring => Central::Ring,
                "carrier" => Central::Carrier,
                "sun" => Central::Sun,
                other => {
                    return Err(src.error(
                        f,
                        format!("{at}.fixed"),
                        format!("`{other}` cannot be the fixed member"),
                        Some("one of `ring`, `carrier`, `sun` (a removed ring cannot be held)".into()),
                    ))
                }
            },
        })
    }
}

/// The teeth of a planetary stage against its ring: the ring larger than the planet's step that meshes with
/// it, and a stepped planet only with its ring.
fn stage_teeth(
    src: &Source,
    at: &serde_saphyr::Location,
    prefix: &str,
    teeth: crate::model::Teeth,
    remove_ring: bool,
) -> Result<()> {
    let at_teeth = crate::error::Pos::from_location(at);
    if !remove_ring && teeth.ring <= teeth.planet_ring_side() {
        return Err(src.error_at(
            at_teeth,
            format!("{prefix}.teeth"),
            format!(
                "the ring ({}) must have more teeth than the planet's step that meshes with it ({})",
                teeth.ring,
                teeth.planet_ring_side()
            ),
            None,
        ));
    }
    if teeth.stepped() && remove_ring {
        return Err(src.error_at(
            at_teeth,
            format!("{prefix}.teeth.planet_ring_side"),
            "a stepped planet's ring-side step meshes with the ring, which `remove: [ring]` takes away",
            Some("drop `planet_ring_side` or keep the ring".into()),
        ));
    }
    Ok(())
}

impl ParallelSpec {
    fn check(&self, src: &Source, at: &str) -> Result<Parallel> {
        let alpha = self.pressure_angle_deg.value;
        if !(alpha.is_finite() && (0.0..90.0).contains(&alpha)) {
            return Err(src.error(
                &self.pressure_angle_deg,
                format!("{at}.pressure_angle_deg"),
                format!("must be from 0 to 90 degrees, got {alpha}"),
                None,
            ));
        }
        let module = number(src, &self.module_mm, &format!("{at}.module_mm"), true, "the module in mm")?;
        let g = &self.gears.value;
        if !(2..=MAX_CHAIN).contains(&g.len()) {
            return Err(src.error(
                &self.gears,
                format!("{at}.gears"),
                format!(
                    "a parallel stage has 2 to {MAX_CHAIN} gears (a pair, or a chain through idlers), got {}",
                    g.len()
                ),
                None,
            ));
        }
        let z: Vec<f64> = g.iter().map(|x| f64::from(x.teeth.value)).collect();
        for (i, x) in g.iter().enumerate() {
            if !(3..=100_000).contains(&x.teeth.value) {
                return Err(src.error(
                    &x.teeth,
                    format!("{at}.gears[{i}].teeth"),
                    format!("must be from 3 to 100000, got {}", x.teeth.value),
                    None,
                ));
            }
            id_ok(src, &x.name, &format!("{at}.gears[{i}].name"))?;
            if let Some(j) = g[..i].iter().position(|y| y.name.value == x.name.value) {
                return Err(src.error(
                    &x.name,
                    format!("{at}.gears[{i}].name"),
                    format!("gears {j} and {i} are both called `{}`", x.name.value),
                    None,
                ));
            }
        }
        if g.len() > 2 {
            if let Some(d) = &self.centre_distance_mm {
                return Err(src.error(
                    d,
                    format!("{at}.centre_distance_mm"),
                    "a chain through idlers takes each mesh's standard centre distance m·(Z_j + Z_j+1)/2",
                    Some("drop `centre_distance_mm`".into()),
                ));
            }
        }
        let a = match &self.centre_distance_mm {
            Some(d) => number(src, d, &format!("{at}.centre_distance_mm"), true, "the centre distance in mm")?,
            None => module * (z[0] + z[1]) / 2.0,
        } * 1e-3;
        let beta = a * alpha.to_radians().cos() / (z[0] + z[1]);
        let gears = pair_gears(src, at, g, beta)?;
        let lines = self.centre_lines(src, at, g.len() - 1)?;
        if let Some(why) = chain_collision(g, &z, module, &lines) {
            let hint = Some("turn the centre lines apart (`centre_lines_deg`) or change the teeth".to_string());
            return Err(match &self.centre_lines_deg {
                Some(l) => src.error(l, format!("{at}.centre_lines_deg"), why, hint),
                None => src.error(&self.gears, format!("{at}.gears"), format!("{why} on a straight chain"), hint),
            });
        }
        Ok(Parallel {
            gears,
            mesh: self.mesh.check(src, &format!("{at}.mesh"))?,
            pressure_angle_deg: alpha,
            centre_lines_deg: lines,
        })
    }

    /// Each mesh's centre line, degrees: `centre_lines_deg`, or `centre_line_deg` (default 0) for all.
    fn centre_lines(&self, src: &Source, at: &str, meshes: usize) -> Result<Vec<f64>> {
        match (&self.centre_line_deg, &self.centre_lines_deg) {
            (Some(one), Some(_)) => Err(src.error(
                one,
                format!("{at}.centre_line_deg"),
                "give `centre_line_deg` (every mesh's) or `centre_lines_deg` (one per mesh), not both",
                None,
            )),
            (_, Some(list)) => {
                if list.value.len() != meshes {
                    return Err(src.error(
                        list,
                        format!("{at}.centre_lines_deg"),
                        format!(
                            "one centre line per mesh: {meshes} for {} gears, got {}",
                            meshes + 1,
                            list.value.len()
                        ),
                        None,
                    ));
                }
                if let Some(bad) = list.value.iter().find(|v| !v.is_finite()) {
                    return Err(src.error(
                        list,
                        format!("{at}.centre_lines_deg"),
                        format!("must be finite angles in degrees, got {bad}"),
                        None,
                    ));
                }
                Ok(list.value.clone())
            }
            (one, None) => {
                let line = one.as_ref().map_or(0.0, |v| v.value);
                if !line.is_finite() {
                    return Err(src.error(
                        one.as_ref().expect("set"),
                        format!("{at}.centre_line_deg"),
                        "must be a finite angle in degrees",
                        None,
                    ));
                }
                Ok(vec![line; meshes])
            }
        }
    }
}

/// A parallel stage's gears, base radii β·Z (β the base radius per tooth).
fn pair_gears(src: &Source, at: &str, g: &[PairGearSpec], beta: f64) -> Result<Vec<PairGear>> {
    let mut gears = Vec::new();
    for (i, x) in g.iter().enumerate() {
        let gat = format!("{at}.gears[{i}]");
        let r = beta * f64::from(x.teeth.value);
        let mass = number(src, &x.mass, &format!("{gat}.mass"), true, "a mass in kg")?;
        let inertia = number(src, &x.inertia, &format!("{gat}.inertia"), true, "a polar moment of inertia in kg·m²")?;
        let (bx, by) = match &x.bearing {
            Some(b) => b.check(src, &format!("{gat}.bearing"))?,
            None => (Axis::spring(0.0), Axis::spring(0.0)),
        };
        gears.push(PairGear {
            name: x.name.value.clone(),
            teeth: x.teeth.value,
            base_radius: r,
            body: Body { mass, inertia_r2: inertia / (r * r), x: bx, y: by, u: Axis::spring(0.0) },
        });
    }
    Ok(gears)
}

/// The most gears of a parallel chain.
const MAX_CHAIN: usize = 10;

/// Two gears of a chain that would run into each other, if any: every two gears that do not mesh must have
/// their centres farther apart than the sum of their tip radii (m·Z/2 + m each, standard addendum), the
/// centres laid out along the centre lines at the standard centre distances.
fn chain_collision(gears: &[PairGearSpec], z: &[f64], module: f64, lines: &[f64]) -> Option<String> {
    let mut centres = vec![(0.0_f64, 0.0_f64)];
    for (j, psi) in lines.iter().enumerate() {
        let d = module * (z[j] + z[j + 1]) / 2.0;
        let (x, y) = centres[j];
        centres.push((x + d * psi.to_radians().cos(), y + d * psi.to_radians().sin()));
    }
    for i in 0..z.len() {
        for j in i + 2..z.len() {
            let dist = (centres[i].0 - centres[j].0).hypot(centres[i].1 - centres[j].1);
            let tips = module * (z[i] + z[j]) / 2.0 + 2.0 * module;
            if dist < tips {
                return Some(format!(
                    "gears `{}` and `{}` do not mesh but their centres are {} mm apart, less than their tip radii's sum ({} mm): they would collide",
                    gears[i].name.value,
                    gears[j].name.value,
                    crate::num::sig(dist, 4),
                    crate::num::sig(tips, 4)
                ));
            }
        }
    }
    None
}

impl TrainSpec {
    /// The lumped inertias, their ids unique among the stages' and theirs.
    fn inertias(&self, src: &Source, names: &mut std::collections::BTreeSet<String>) -> Result<Vec<Lumped>> {
        let mut inertias = Vec::new();
        for (i, l) in self.inertias.iter().enumerate() {
            let at = format!("train.inertias[{i}]");
            id_ok(src, &l.id, &format!("{at}.id"))?;
            if !names.insert(l.id.value.clone()) {
                return Err(src.error(
                    &l.id,
                    format!("{at}.id"),
                    format!("the id `{}` is used twice", l.id.value),
                    None,
                ));
            }
            inertias.push(Lumped {
                name: l.id.value.clone(),
                inertia: number(src, &l.inertia, &format!("{at}.inertia"), true, "a polar moment of inertia in kg·m²")?,
                torsion: match &l.torsion {
                    Some(t) => t.check(src, &format!("{at}.torsion"))?,
                    None => Axis::spring(0.0),
                },
            });
        }
        Ok(inertias)
    }

    /// Validates the train: every part, the member names, and the kinematics (every member driven, every
    /// loop closing).
    pub fn check(&self, src: &Source) -> Result<TrainParams> {
        let n = self.stages.value.len();
        if n == 0 || n > MAX_PARTS || self.inertias.len() > MAX_PARTS || self.shafts.len() > 4 * MAX_PARTS {
            return Err(src.error(
                &self.stages,
                "train.stages",
                format!("a train has 1 to {MAX_PARTS} stages, {MAX_PARTS} inertias and {} shafts", 4 * MAX_PARTS),
                None,
            ));
        }
        let mut stages = Vec::new();
        let mut names = std::collections::BTreeSet::new();
        for (i, s) in self.stages.value.iter().enumerate() {
            let st = s.check(src, &format!("train.stages[{i}]"))?;
            if !names.insert(st.name.clone()) {
                return Err(src.error(
                    &s.id,
                    format!("train.stages[{i}].id"),
                    format!("the id `{}` is used twice", st.name),
                    None,
                ));
            }
            stages.push(st);
        }
        let inertias = self.inertias(src, &mut names)?;
        let mut p = TrainParams {
            stages,
            inertias,
            shafts: Vec::new(),
            input: MemberRef::Lumped(0),
            output: MemberRef::Lumped(0),
        };
        for (i, s) in self.shafts.iter().enumerate() {
            let at = format!("train.shafts[{i}]");
            let [a, b] = s.between.value.as_slice() else {
                return Err(src.error(
                    &s.between,
                    format!("{at}.between"),
                    "a shaft joins two members: `between: [a, b]`",
                    None,
                ));
            };
            let ends = [
                member(src, &p, &s.between, a, &format!("{at}.between"))?,
                member(src, &p, &s.between, b, &format!("{at}.between"))?,
            ];
            if ends[0] == ends[1] {
                return Err(src.error(
                    &s.between,
                    format!("{at}.between"),
                    format!("a shaft joins two different members, got `{a}` twice"),
                    None,
                ));
            }
            let name = match &s.id {
                Some(id) => {
                    id_ok(src, id, &format!("{at}.id"))?;
                    id.value.clone()
                }
                None => format!("{a}–{b}"),
            };
            p.shafts.push(Shaft {
                name,
                ends,
                k: number(src, &s.k, &format!("{at}.k"), true, "a torsional stiffness in N·m/rad")?,
                c: optional(src, &s.c, &format!("{at}.c"), "damping in N·m·s/rad")?,
                loss_factor: optional(src, &s.loss_factor, &format!("{at}.loss_factor"), "a loss factor")?,
            });
        }
        p.input = member(src, &p, &self.input, &self.input.value, "train.input")?;
        p.output = member(src, &p, &self.output, &self.output.value, "train.output")?;
        if let Err(why) = crate::model::train::kinematics::solve(&p) {
            return Err(src.error(&self.stages, "train", why, Some("each planetary stage holds one member (`fixed`) and is driven through one other; shafts join the stages".into())));
        }
        Ok(p)
    }
}

/// The member `name` written at `v`, or an error listing the members.
fn member<T>(src: &Source, p: &TrainParams, v: &S<T>, name: &str, path: &str) -> Result<MemberRef> {
    resolve(p, name).ok_or_else(|| {
        src.error(
            v,
            path,
            format!("`{name}` is not a member of the train"),
            Some(format!("members: {}", all_members(p).join(", "))),
        )
    })
}

/// Every member's name, for hints.
fn all_members(p: &TrainParams) -> Vec<String> {
    crate::model::train::kinematics::members(p).into_iter().map(|m| p.member_name(m)).collect()
}

/// The member a name means: a lumped inertia's id, `stage.carrier|ring|sun`, `stage.<gear name>`.
fn resolve(p: &TrainParams, name: &str) -> Option<MemberRef> {
    if let Some(n) = p.inertias.iter().position(|l| l.name == name) {
        return Some(MemberRef::Lumped(n));
    }
    let (stage, member) = name.split_once('.')?;
    let si = p.stages.iter().position(|s| s.name == stage)?;
    match &p.stages[si].kind {
        StageKind::Planetary(pl) => {
            let m = match member {
                "carrier" => Central::Carrier,
                "sun" => Central::Sun,
                "ring" if !pl.gear.remove_ring => Central::Ring,
                _ => return None,
            };
            Some(MemberRef::Central { stage: si, member: m })
        }
        StageKind::Parallel(pp) => {
            pp.gears.iter().position(|g| g.name == member).map(|gear| MemberRef::Gear { stage: si, gear })
        }
    }
}
