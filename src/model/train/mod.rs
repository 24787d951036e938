//! Gear trains: planetary stages, parallel (external) gear pairs, lumped inertias (a rotor, a generator)
//! and the torsional shafts between them, assembled into one model.
//!
//! # The assembly
//!
//! * **Planetary stage:** today's Lin & Parker stage ([`super::build`]) in its own carrier frame. Its
//!   speed terms are formed at its own carrier speed Ω_c = ρ·Ω, with Ω the train's input speed and ρ the
//!   carrier's speed ratio from the train's kinematics ([`kinematics`]): the train stores ρ·G, ρ·K_d,
//!   ρ²·K_Ω and ρ²·K_pre of the stage, so `M q'' + (C + Ω·G) q' + (K + Ω·K_d − Ω²·K_Ω + Ω²·K_pre) q` at
//!   the input speed Ω is every stage at its own carrier speed (a negative ρ, a carrier turning against
//!   the input, flips the Coriolis sign as it must). A stage whose carrier is held (a star stage) has
//!   ρ = 0: its rotating frame is the fixed frame.
//! * **Parallel stage:** two gears on bearings fixed in the housing (no speed terms), each with x, y and
//!   u = r_b·θ. The mesh deflection along the line of action is the Lin & Parker sun–planet deflection
//!   with the planet's radial/tangential coordinates turned into the fixed x, y (ζ = x₂cos ψ + y₂sin ψ,
//!   η = −x₂sin ψ + y₂cos ψ, ψ the direction of the centre line from gear 1 to gear 2):
//!   δ = −(x₁ − x₂)·sin(ψ − α) + (y₁ − y₂)·cos(ψ − α) + u₁ + u₂,
//!   so rolling without deflection is r_b1·θ₁ = −r_b2·θ₂, θ₂/θ₁ = −Z₁/Z₂.
//! * **Idlers:** a parallel stage may be a chain of gears, each meshing with the next (mesh j between
//!   gears j and j + 1, its centre line at ψ_j). An idler is driven on one flank and drives on the other
//!   (its teeth see fully reversed bending), so the loaded line of action alternates: it is the line
//!   tangent to the base circles on one side of the centre line for gears turning with gear 1 and its
//!   mirror across the centre line for gears turning against it. Mirroring the derivation above
//!   (CW rotation positive, the contact on the base circles' other side) gives the compression
//!   −[δ with α replaced by −α], so mesh j, with s_j = (−1)^j and α_j = s_j·α, has
//!   δ_j = s_j·[−(x_j − x_{j+1})·sin(ψ_j − α_j) + (y_j − y_{j+1})·cos(ψ_j − α_j) + u_j + u_{j+1}],
//!   positive in compression on every mesh when gear 1 drives counter-clockwise (the rolling condition
//!   u_j + u_{j+1} = 0 is unchanged). The mesh forces on an idler then turn it in opposite
//!   senses (no net torque in steady state), and on a straight chain (every ψ_j equal) their components
//!   along the centre line cancel while the perpendicular ones add (a bearing load 2·F·cos α). Every mesh
//!   of a chain turns at the first gear's mesh frequency Z₁·|Ω₁|.
//! * **Lumped inertia:** one rotation θ (rad) with inertia J (kg·m²), optionally on a torsional support.
//! * **Shaft:** a torsional spring k_t (N·m/rad) and damper between two members' rotations, with
//!   potential ½·k_t·(θ_a − θ_b)², θ = u/r for a gear member (r its base radius, the carrier's its centre
//!   distance), so its deflection vector is (1/r_a, −1/r_b). Every rotation is counter-clockwise positive
//!   seen from the same end of the train, and perturbations of rotation are the same in every uniformly
//!   rotating frame, so a shaft couples stages in different frames exactly; translations are not coupled
//!   by shafts.
//!
//! A one-stage train is exactly today's stage model (the same matrices, bit for bit).

pub mod alone;
pub mod energy;
pub mod kinematics;
pub mod paths;

pub(crate) use super::add;
use super::{Axis, Body, BodyId, Dir, Dof, GearModel, GearParams, Mesh, SecondOrder};
use crate::numerics::Mat;

/// A central member of a planetary stage.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Central {
    /// The carrier.
    Carrier,
    /// The ring gear.
    Ring,
    /// The sun gear.
    Sun,
}

impl Central {
    /// The spec word.
    pub fn name(self) -> &'static str {
        match self {
            Central::Carrier => "carrier",
            Central::Ring => "ring",
            Central::Sun => "sun",
        }
    }
    fn member(self) -> super::kinematics::Member {
        match self {
            Central::Carrier => super::kinematics::Member::Carrier,
            Central::Ring => super::kinematics::Member::Ring,
            Central::Sun => super::kinematics::Member::Sun,
        }
    }
}

/// The radii that turn a planetary stage's u coordinates into rotations, m.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StageRadii {
    /// Sun base radius.
    pub sun: f64,
    /// Planet base radius (of a stepped planet, its sun-side step's).
    pub planet: f64,
    /// Ring base radius.
    pub ring: f64,
    /// Carrier radius: the centre distance sun–planet.
    pub carrier: f64,
}

/// A planetary stage.
#[derive(Debug, Clone, PartialEq)]
pub struct Planetary {
    /// The stage's Lin & Parker parameters (teeth required).
    pub gear: GearParams,
    /// The member held by the housing (its torsional support in `gear` is the housing's stiffness).
    pub fixed: Central,
    /// Its radii.
    pub radii: StageRadii,
}

/// One gear of a parallel stage.
#[derive(Debug, Clone, PartialEq)]
pub struct PairGear {
    /// Its name in the spec (e.g. `wheel`, `pinion`).
    pub name: String,
    /// Number of teeth.
    pub teeth: u32,
    /// Base radius, m.
    pub base_radius: f64,
    /// Mass, I/r_b² and its bearings (x, y) and torsional support (u), as a stage's central member.
    pub body: Body,
}

/// A parallel stage: an external gear pair, or a chain of gears through idlers, on housing-fixed bearings.
#[derive(Debug, Clone, PartialEq)]
pub struct Parallel {
    /// The gears in mesh order (two, or more with idlers); gear j meshes with gear j + 1.
    pub gears: Vec<PairGear>,
    /// Every mesh's stiffness, damping and loss (a chain's meshes share them; a damping ratio is taken on
    /// each mesh's own pair of gears).
    pub mesh: Mesh,
    /// Transverse operating pressure angle α, degrees.
    pub pressure_angle_deg: f64,
    /// Direction of each mesh's centre line from gear j to gear j + 1, degrees from x (one per mesh).
    pub centre_lines_deg: Vec<f64>,
}

impl Parallel {
    /// The number of meshes (gears − 1).
    pub fn mesh_count(&self) -> usize {
        self.gears.len() - 1
    }
    /// Mesh j's name, `pinion–idler`.
    pub fn mesh_name(&self, j: usize) -> String {
        format!("{}–{}", self.gears[j].name, self.gears[j + 1].name)
    }
    /// Mesh j's viscous damping, N·s/m (a ratio taken on its two gears).
    pub fn mesh_c(&self, j: usize) -> f64 {
        self.mesh.c(self.gears[j].body.inertia_r2, self.gears[j + 1].body.inertia_r2)
    }
    /// Mesh j's deflection vector with the stage's coordinates from `off` (gear g at off + 3g: x, y, u);
    /// α alternates along a chain (see the module's derivation).
    pub fn mesh_vector(&self, off: usize, j: usize) -> [(usize, f64); 6] {
        let at = |g: usize| [off + 3 * g, off + 3 * g + 1, off + 3 * g + 2];
        let s = if j.is_multiple_of(2) { 1.0 } else { -1.0 };
        parallel_mesh(
            at(j),
            at(j + 1),
            self.centre_lines_deg[j].to_radians(),
            (s * self.pressure_angle_deg).to_radians(),
        )
        .map(|(i, c)| (i, s * c))
    }
}

/// What a stage is.
#[derive(Debug, Clone, PartialEq)]
pub enum StageKind {
    /// A planetary stage.
    Planetary(Box<Planetary>),
    /// An external gear pair.
    Parallel(Box<Parallel>),
}

/// A stage with its name.
#[derive(Debug, Clone, PartialEq)]
pub struct Stage {
    /// Its id in the spec.
    pub name: String,
    /// Planetary or parallel.
    pub kind: StageKind,
}

/// A lumped rotating inertia (a rotor, a generator, a brake).
#[derive(Debug, Clone, PartialEq)]
pub struct Lumped {
    /// Its id in the spec.
    pub name: String,
    /// Polar moment of inertia, kg·m².
    pub inertia: f64,
    /// Torsional support to the ground, N·m/rad (N·m·s/rad for its damping).
    pub torsion: Axis,
}

/// A rotating member of the train.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum MemberRef {
    /// A central member of planetary stage `stage`.
    Central { stage: usize, member: Central },
    /// Gear `gear` (from 0, in mesh order) of parallel stage `stage`.
    Gear { stage: usize, gear: usize },
    /// Lumped inertia `n`.
    Lumped(usize),
}

/// A torsional shaft between two members.
#[derive(Debug, Clone, PartialEq)]
pub struct Shaft {
    /// Its name (its id, or `a–b`).
    pub name: String,
    /// The two ends.
    pub ends: [MemberRef; 2],
    /// Torsional stiffness, N·m/rad.
    pub k: f64,
    /// Torsional viscous damping, N·m·s/rad.
    pub c: f64,
    /// Hysteretic loss factor.
    pub loss_factor: f64,
}

/// A validated gear train.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainParams {
    /// The stages, in the spec's order.
    pub stages: Vec<Stage>,
    /// The lumped inertias.
    pub inertias: Vec<Lumped>,
    /// The shafts.
    pub shafts: Vec<Shaft>,
    /// The member whose speed the analyses give (`speed_rpm`, `speeds_rpm`).
    pub input: MemberRef,
    /// The member whose speed the total ratio is taken to.
    pub output: MemberRef,
}

impl TrainParams {
    /// The number of coordinates: 3·(N + 3) per planetary stage (less 3 without its ring), 3 per gear of a
    /// parallel stage, 1 per lumped inertia.
    pub fn dofs(&self) -> usize {
        let stages: usize = self
            .stages
            .iter()
            .map(|s| match &s.kind {
                StageKind::Planetary(p) => 3 * (p.gear.planet_count() + if p.gear.remove_ring { 2 } else { 3 }),
                StageKind::Parallel(pp) => 3 * pp.gears.len(),
            })
            .sum();
        stages + self.inertias.len()
    }

    /// The name of a member as the spec writes it: `low_speed.sun`, `hss.pinion`, `rotor`.
    pub fn member_name(&self, m: MemberRef) -> String {
        match m {
            MemberRef::Central { stage, member } => format!("{}.{}", self.stages[stage].name, member.name()),
            MemberRef::Gear { stage, gear } => match &self.stages[stage].kind {
                StageKind::Parallel(p) => format!("{}.{}", self.stages[stage].name, p.gears[gear].name),
                StageKind::Planetary(_) => format!("{}.gear{gear}", self.stages[stage].name),
            },
            MemberRef::Lumped(n) => self.inertias[n].name.clone(),
        }
    }

    /// True when a planetary stage's central bearing is anisotropic: its rotating-frame equations are then
    /// time-periodic.
    pub fn anisotropic_central(&self) -> bool {
        (0..self.stages.len()).filter_map(|s| self.planetary(s)).any(|p| p.gear.anisotropic_central())
    }

    /// The planetary stage `s`, if it is one.
    pub fn planetary(&self, s: usize) -> Option<&Planetary> {
        match &self.stages.get(s)?.kind {
            StageKind::Planetary(p) => Some(p),
            StageKind::Parallel(_) => None,
        }
    }
}

/// Where a body of the train sits.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainBody {
    /// `stage.sun`, `stage.planet2`, `hss.pinion`, `rotor`.
    pub name: String,
    /// Its stage (none for a lumped inertia).
    pub stage: Option<usize>,
    /// Whether it is a planet.
    pub planet: bool,
}

/// The assembled train: its model (in the form every solver takes) and what each coordinate is.
#[derive(Debug, Clone)]
pub struct TrainModel {
    /// The matrices at unit input speed, as a [`GearModel`] whose bodies are [`BodyId::Member`] (an index
    /// into `bodies`); it has no cyclic blocks.
    pub model: GearModel,
    /// Every body.
    pub bodies: Vec<TrainBody>,
    /// The first coordinate and the model of each planetary stage (none for a parallel stage), for
    /// classifying a mode confined to it.
    pub stage_blocks: Vec<(usize, Option<GearModel>)>,
    /// Each stage's carrier speed per input speed (0 for parallel stages).
    pub carrier_ratio: Vec<f64>,
}

impl TrainModel {
    /// The number of coordinates.
    pub fn n(&self) -> usize {
        self.model.n()
    }
    /// Coordinate labels: `low_speed.sun.x`, `low_speed.planet1.radial`, `hss.pinion.u`, `rotor.θ`.
    pub fn labels(&self) -> Vec<String> {
        self.model
            .dofs
            .iter()
            .map(|d| match d.body {
                BodyId::Member(b) => {
                    let body = &self.bodies[b as usize];
                    if body.stage.is_none() {
                        format!("{}.θ", body.name)
                    } else {
                        format!("{}.{}", body.name, d.dir.name(body.planet))
                    }
                }
                other => Dof { body: other, dir: d.dir }.label(),
            })
            .collect()
    }
    /// The equations of motion at input speed `omega` (rad/s), every planetary stage in its carrier frame.
    pub fn system(&self, omega: f64, coriolis: bool) -> SecondOrder {
        self.model.system(super::Frame::Rotating, omega, coriolis)
    }
    /// The coordinate of a member's rotation and the radius that turns it into an angle (θ = q/r).
    pub fn rotation(&self, p: &TrainParams, m: MemberRef) -> (usize, f64) {
        let body = self.body_of(p, m);
        let i = self.model.index(BodyId::Member(body as u16), Dir::U).expect("every member has a rotation");
        (i, radius(p, m))
    }
    fn body_of(&self, p: &TrainParams, m: MemberRef) -> usize {
        let name = p.member_name(m);
        self.bodies.iter().position(|b| b.name == name).expect("every member is a body")
    }
}

/// The radius of a member's u coordinate: base radius of a gear, centre distance of a carrier, 1 for a
/// lumped inertia (whose coordinate is θ itself).
pub fn radius(p: &TrainParams, m: MemberRef) -> f64 {
    match m {
        MemberRef::Central { stage, member } => {
            let r = p.planetary(stage).expect("a central member is in a planetary stage").radii;
            match member {
                Central::Carrier => r.carrier,
                Central::Ring => r.ring,
                Central::Sun => r.sun,
            }
        }
        MemberRef::Gear { stage, gear } => match &p.stages[stage].kind {
            StageKind::Parallel(pp) => pp.gears[gear].base_radius,
            StageKind::Planetary(_) => 1.0,
        },
        MemberRef::Lumped(_) => 1.0,
    }
}

/// The deflection vector of a parallel mesh (see the module's derivation), gear 1 at coordinates
/// `g1 = (x, y, u)` and gear 2 at `g2`.
pub fn parallel_mesh(g1: [usize; 3], g2: [usize; 3], psi: f64, alpha: f64) -> [(usize, f64); 6] {
    let (s, c) = ((psi - alpha).sin(), (psi - alpha).cos());
    [(g1[0], -s), (g1[1], c), (g1[2], 1.0), (g2[0], s), (g2[1], -c), (g2[2], 1.0)]
}

/// The matrices being assembled.
struct Parts {
    m: Mat<f64>,
    k: Mat<f64>,
    kh: Mat<f64>,
    c: Mat<f64>,
    g: Mat<f64>,
    kd: Mat<f64>,
    k_omega: Mat<f64>,
    k_preload: Mat<f64>,
}

impl Parts {
    fn zeros(n: usize) -> Parts {
        let z = || Mat::<f64>::zeros(n, n);
        Parts { m: z(), k: z(), kh: z(), c: z(), g: z(), kd: z(), k_omega: z(), k_preload: z() }
    }
    /// Places a stage's model at `off`, its speed terms scaled to its carrier speed ratio `rho`.
    fn place(&mut self, gm: &GearModel, off: usize, rho: f64) {
        let n = gm.n();
        for i in 0..n {
            for j in 0..n {
                let (a, b) = (off + i, off + j);
                self.m[(a, b)] = gm.m[(i, j)];
                self.k[(a, b)] = gm.k[(i, j)];
                self.kh[(a, b)] = gm.kh[(i, j)];
                self.c[(a, b)] = gm.c[(i, j)];
                self.g[(a, b)] = rho * gm.g[(i, j)];
                self.kd[(a, b)] = rho * gm.kd[(i, j)];
                self.k_omega[(a, b)] = rho * rho * gm.k_omega[(i, j)];
                self.k_preload[(a, b)] = rho * rho * gm.k_preload[(i, j)];
            }
        }
    }
    /// A parallel stage's gear at coordinates `at` (x, y, u): its masses and supports.
    fn place_gear(&mut self, at: [usize; 3], b: &Body) {
        for (k, mass) in [b.mass, b.mass, b.inertia_r2].into_iter().enumerate() {
            self.m[(at[k], at[k])] = mass;
        }
        self.support(at[0], &b.x, b.mass);
        self.support(at[1], &b.y, b.mass);
        self.support(at[2], &b.u, b.mass);
    }
    /// A parallel stage's meshes, its gears' coordinates from `off`.
    fn place_meshes(&mut self, pp: &Parallel, off: usize) {
        for j in 0..pp.mesh_count() {
            let bm = pp.mesh_vector(off, j);
            add(&mut self.k, pp.mesh.k, &bm);
            add(&mut self.kh, pp.mesh.k * pp.mesh.loss_factor, &bm);
            add(&mut self.c, pp.mesh_c(j), &bm);
        }
    }
    /// The assembled matrices as a model with `dofs` (no cyclic blocks).
    fn into_model(self, dofs: Vec<Dof>) -> GearModel {
        GearModel {
            dofs,
            psi: Vec::new(),
            m: self.m,
            k: self.k,
            kh: self.kh,
            c: self.c,
            g: self.g,
            kd: self.kd,
            k_omega: self.k_omega,
            k_preload: self.k_preload,
            anisotropic_central: false,
            cyclic: None,
        }
    }
    /// A support of stiffness, damping and loss factor on one coordinate.
    fn support(&mut self, i: usize, a: &Axis, mass: f64) {
        add(&mut self.k, a.k, &[(i, 1.0)]);
        add(&mut self.kh, a.k * a.loss_factor, &[(i, 1.0)]);
        add(&mut self.c, a.c(mass), &[(i, 1.0)]);
    }
}

/// Assembles the train (see the module's documentation). The kinematics must have been checked
/// ([`kinematics::solve`] succeeds), as [`crate::plan`] does.
pub fn build(p: &TrainParams) -> TrainModel {
    let speeds = kinematics::solve(p).ok();
    let n = p.dofs();
    let mut parts = Parts::zeros(n);
    let mut dofs = Vec::with_capacity(n);
    let mut bodies: Vec<TrainBody> = Vec::new();
    let mut stage_blocks = Vec::new();
    let mut carrier_ratio = Vec::new();
    let mut off = 0;
    let push_body = |bodies: &mut Vec<TrainBody>, name: String, stage: Option<usize>, planet: bool| {
        bodies.push(TrainBody { name, stage, planet });
        BodyId::Member((bodies.len() - 1) as u16)
    };
    for (si, st) in p.stages.iter().enumerate() {
        match &st.kind {
            StageKind::Planetary(pl) => {
                let gm = super::build(&pl.gear);
                let rho = speeds
                    .as_ref()
                    .map_or(0.0, |s| s.ratio(MemberRef::Central { stage: si, member: Central::Carrier }));
                parts.place(&gm, off, rho);
                let mut ids = std::collections::HashMap::new();
                for d in &gm.dofs {
                    let id = *ids.entry(d.body).or_insert_with(|| {
                        push_body(&mut bodies, format!("{}.{}", st.name, d.body.name()), Some(si), !d.body.is_central())
                    });
                    dofs.push(Dof { body: id, dir: d.dir });
                }
                stage_blocks.push((off, Some(gm.clone())));
                carrier_ratio.push(rho);
                off += gm.n();
            }
            StageKind::Parallel(pp) => {
                for (g, gear) in pp.gears.iter().enumerate() {
                    let id = push_body(&mut bodies, format!("{}.{}", st.name, gear.name), Some(si), false);
                    dofs.extend([Dir::X, Dir::Y, Dir::U].map(|dir| Dof { body: id, dir }));
                    parts.place_gear([0, 1, 2].map(|k| off + 3 * g + k), &gear.body);
                }
                parts.place_meshes(pp, off);
                stage_blocks.push((off, None));
                carrier_ratio.push(0.0);
                off += 3 * pp.gears.len();
            }
        }
    }
    for l in &p.inertias {
        let id = push_body(&mut bodies, l.name.clone(), None, false);
        dofs.push(Dof { body: id, dir: Dir::U });
        parts.m[(off, off)] = l.inertia;
        parts.support(off, &l.torsion, l.inertia);
        off += 1;
    }
    let mut train = TrainModel { model: parts.into_model(dofs), bodies, stage_blocks, carrier_ratio };
    for s in &p.shafts {
        let b = shaft_vector(&train, p, s);
        add(&mut train.model.k, s.k, &b);
        add(&mut train.model.kh, s.k * s.loss_factor, &b);
        add(&mut train.model.c, s.c, &b);
    }
    for a in [&mut train.model.k, &mut train.model.kh, &mut train.model.c] {
        let t = a.transpose().to_owned();
        *a = (&*a + &t) * crate::numerics::Scale(0.5);
    }
    // A central bearing of some stage that is anisotropic makes that stage's rotating frame time-periodic.
    train.model.anisotropic_central = p.anisotropic_central();
    // Each stage's cyclic symmetry splits the train too: its translational and planet blocks are its own.
    train.model.cyclic = super::cyclic::Blocks::of_train(&train.model, &train.stage_blocks);
    train
}

/// The deflection vector (θ_a − θ_b in coordinates) of a shaft.
pub fn shaft_vector(t: &TrainModel, p: &TrainParams, s: &Shaft) -> Vec<(usize, f64)> {
    let (ia, ra) = t.rotation(p, s.ends[0]);
    let (ib, rb) = t.rotation(p, s.ends[1]);
    vec![(ia, 1.0 / ra), (ib, -1.0 / rb)]
}

#[cfg(test)]
mod tests;
