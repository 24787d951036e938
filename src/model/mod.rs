//! Stage 2: the planetary model. From validated [`GearParams`] it builds the Lin & Parker lumped-parameter
//! matrices (thesis ch. 3, app. A) in the fixed or the rotating (carrier) frame, for any number of planets
//! at any angles, with isotropic or anisotropic bearings and viscous or hysteretic damping.
//!
//! Every stiffness and damping matrix is assembled as Σ k·b·bᵀ over the deflection vectors of the meshes and
//! pins (eqs. 3.3, 3.8, 3.42, 3.43, in the form of `shared/notes/conventions.md`), so it is symmetric by
//! construction; the appendix matrices, which carry sign and index typos, are not used.

pub mod control;
pub mod cyclic;
pub mod excitation;
pub mod faults;
pub mod geometry;
pub mod kinematics;
pub mod mesh_variation;
pub mod simulate;
pub mod train;

use excitation::MeshKind;
pub mod modes;
mod params;

pub use params::{param_axis_label, unit_of, Axis, Body, Damping, GearParams, Mesh, PlanetDamping, Planets, Teeth};

use crate::numerics::{Mat, Scale};

/// Which body a degree of freedom belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum BodyId {
    /// The carrier.
    Carrier,
    /// The ring gear.
    Ring,
    /// The sun gear.
    Sun,
    /// Planet `n` (1-based).
    Planet(usize),
    /// Body `n` of a gear train ([`train::TrainModel::bodies`] names it).
    Member(u16),
}

impl BodyId {
    /// The name used in specs and reports: carrier, ring, sun, planet1, ...
    pub fn name(&self) -> String {
        match self {
            BodyId::Carrier => "carrier".into(),
            BodyId::Ring => "ring".into(),
            BodyId::Sun => "sun".into(),
            BodyId::Planet(n) => format!("planet{n}"),
            BodyId::Member(n) => format!("member{n}"),
        }
    }
    /// True for carrier, ring and sun.
    pub fn is_central(&self) -> bool {
        !matches!(self, BodyId::Planet(_))
    }
}

/// The direction of a degree of freedom: x, y, u for the central members; for planets x is radial (ζ),
/// y tangential (η), u the rotation times the base radius.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Dir {
    /// x (planets: radial ζ).
    X,
    /// y (planets: tangential η).
    Y,
    /// u = r·θ, rotation as a displacement along the base circle.
    U,
}

impl Dir {
    /// The name used in specs and reports.
    pub fn name(&self, planet: bool) -> &'static str {
        match (self, planet) {
            (Dir::X, false) => "x",
            (Dir::Y, false) => "y",
            (Dir::X, true) => "radial",
            (Dir::Y, true) => "tangential",
            (Dir::U, _) => "u",
        }
    }
}

/// One degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Dof {
    /// Its body.
    pub body: BodyId,
    /// Its direction.
    pub dir: Dir,
}

impl Dof {
    /// `sun.x`, `planet1.tangential`, ...
    pub fn label(&self) -> String {
        format!("{}.{}", self.body.name(), self.dir.name(!self.body.is_central()))
    }
}

/// Reference frame of the equations of motion.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, schemars::JsonSchema)]
#[serde(rename_all = "lowercase")]
pub enum Frame {
    /// Ground-fixed frame, eq. 3.23 (no speed terms).
    Fixed,
    /// Frame rotating with the carrier, eq. 3.50 (Coriolis Ω·G, damping cross term Ω·K_d, centripetal −Ω²·K_Ω).
    Rotating,
}

impl Frame {
    /// The spec word.
    pub fn name(&self) -> &'static str {
        match self {
            Frame::Fixed => "fixed",
            Frame::Rotating => "rotating",
        }
    }
}

pub use crate::numerics::SecondOrder;

/// The largest number of planets a gear may have.
pub const MAX_PLANETS: usize = 64;

/// The speed-independent matrices of a gear, from which any frame and speed is formed.
#[derive(Debug, Clone)]
pub struct GearModel {
    /// The degrees of freedom, in matrix order.
    pub dofs: Vec<Dof>,
    /// Planet angles ψ_n in radians.
    pub psi: Vec<f64>,
    /// M (diagonal).
    pub m: Mat<f64>,
    /// K_b + K_m.
    pub k: Mat<f64>,
    /// Hysteretic stiffness Σ η·k·b·bᵀ (zero when no loss factor is given).
    pub kh: Mat<f64>,
    /// Viscous damping C (diagonal per body for the bearings, plus any mesh damping).
    pub c: Mat<f64>,
    /// Gyroscopic matrix G: [[0, −2m], [2m, 0]] on every translational pair.
    pub g: Mat<f64>,
    /// Damping cross term K_d: [[0, −c_x], [c_y, 0]] on every translational pair.
    pub kd: Mat<f64>,
    /// Centripetal matrix K_Ω: diag(m, m, 0) on every body.
    pub k_omega: Mat<f64>,
    /// Geometric stiffness of the centrifugal pin preload per Ω²: m_p·(b b̃ᵀ) terms that turn the planets'
    /// tangential centripetal term −Ω²m_p·η_n² into −Ω²m_p·(η_n − u_c)²; zero unless enabled.
    pub k_preload: Mat<f64>,
    /// True when some central bearing is anisotropic (the rotating frame is then time-periodic).
    pub anisotropic_central: bool,
    /// The cyclic-symmetry blocks of equally spaced planets, used to solve state-space eigenproblems
    /// block by block.
    pub cyclic: Option<cyclic::Blocks>,
}

impl GearModel {
    /// Number of degrees of freedom.
    pub fn n(&self) -> usize {
        self.dofs.len()
    }

    /// Index of a degree of freedom, if the body exists.
    pub fn index(&self, body: BodyId, dir: Dir) -> Option<usize> {
        self.dofs.iter().position(|d| d.body == body && d.dir == dir)
    }

    /// Whether some loss factor gives the model hysteretic stiffness K_h.
    pub fn has_hysteresis(&self) -> bool {
        (0..self.n()).any(|i| self.kh[(i, i)] != 0.0)
    }

    /// The equations of motion in `frame` at carrier speed `omega` (rad/s); `coriolis = false` drops the
    /// velocity-proportional speed term Ω·G (the thesis's eq. 3.72 reading).
    pub fn system(&self, frame: Frame, omega: f64, coriolis: bool) -> SecondOrder {
        let has_kh = self.has_hysteresis();
        SpeedTerms {
            m: &self.m,
            c: &self.c,
            g: &self.g,
            k: &self.k,
            kd: &self.kd,
            k_omega: &self.k_omega,
            k_preload: &self.k_preload,
            kh: has_kh.then_some(&self.kh),
        }
        .at(frame, omega, coriolis)
    }
}

/// The matrices from which the equations of motion at any speed are formed (the whole model's, or one
/// cyclic block's in the Fourier basis).
pub(crate) struct SpeedTerms<'a> {
    pub m: &'a Mat<f64>,
    pub c: &'a Mat<f64>,
    pub g: &'a Mat<f64>,
    pub k: &'a Mat<f64>,
    pub kd: &'a Mat<f64>,
    pub k_omega: &'a Mat<f64>,
    pub k_preload: &'a Mat<f64>,
    pub kh: Option<&'a Mat<f64>>,
}

impl SpeedTerms<'_> {
    /// M q'' + (C + Ω·G) q' + (K + Ω·K_d − Ω²·K_Ω + Ω²·K_pre) q = 0 in the rotating frame (eq. 3.50), the
    /// speed-free M, C, K in the fixed frame (eq. 3.23).
    pub fn at(&self, frame: Frame, omega: f64, coriolis: bool) -> SecondOrder {
        let kh = self.kh.cloned();
        match frame {
            Frame::Fixed => SecondOrder { m: self.m.clone(), c: self.c.clone(), k: self.k.clone(), kh },
            Frame::Rotating => {
                let g = if coriolis { omega } else { 0.0 };
                let c = self.c + self.g * Scale(g);
                let k = self.k + self.kd * Scale(omega) - self.k_omega * Scale(omega * omega)
                    + self.k_preload * Scale(omega * omega);
                SecondOrder { m: self.m.clone(), c, k, kh }
            }
        }
    }
}

/// The deflection vector b of planet n's mesh (δ = b·q; eqs. 3.3, 3.8 in the form of conventions.md) as
/// (DOF index, coefficient) pairs, from a DOF lookup; empty for the ring mesh when the ring is removed.
pub fn mesh_deflection(
    at: &dyn Fn(BodyId, Dir) -> Option<usize>,
    mesh: MeshKind,
    psi: f64,
    alpha: f64,
    n: usize,
    step: f64,
) -> Vec<(usize, f64)> {
    let pl = BodyId::Planet(n);
    let (central, coeffs) = match mesh {
        // δ_sn = −x_s sin(ψ − α_s) + y_s cos(ψ − α_s) + u_s − ζ sin α_s − η cos α_s + u_n
        MeshKind::SunPlanet => {
            (BodyId::Sun, [-(psi - alpha).sin(), (psi - alpha).cos(), 1.0, -alpha.sin(), -alpha.cos(), 1.0])
        }
        // δ_rn = −x_r sin(ψ + α_r) + y_r cos(ψ + α_r) + u_r + ζ sin α_r − η cos α_r − ρ·u_n, where a
        // stepped planet (u_n = r_bp1·θ_n on its sun-side step) rolls on the ring with its ring-side step's
        // base radius r_bp2 = ρ·r_bp1 (ρ = 1 for a simple planet). Its translations enter as a simple
        // planet's: the contact moves with the planet's centre along the same line of action.
        MeshKind::RingPlanet => {
            (BodyId::Ring, [-(psi + alpha).sin(), (psi + alpha).cos(), 1.0, alpha.sin(), -alpha.cos(), -step])
        }
    };
    if at(central, Dir::X).is_none() {
        return Vec::new();
    }
    [(central, Dir::X), (central, Dir::Y), (central, Dir::U), (pl, Dir::X), (pl, Dir::Y), (pl, Dir::U)]
        .iter()
        .zip(coeffs)
        .filter_map(|(&(b, d), c)| at(b, d).map(|i| (i, c)))
        .collect()
}

/// k·b·bᵀ added to `mat` for a sparse deflection vector b given as (index, coefficient) pairs: every
/// stiffness and damping matrix of the stage and of a train is a sum of these.
pub(crate) fn add(mat: &mut Mat<f64>, value: f64, b: &[(usize, f64)]) {
    if value == 0.0 {
        return;
    }
    for &(i, bi) in b {
        for &(j, bj) in b {
            mat[(i, j)] += value * bi * bj;
        }
    }
}

/// Builds the model of `p`.
#[allow(clippy::too_many_lines)] // 111 lines: to be split (issue #34, item 7)
pub fn build(p: &GearParams) -> GearModel {
    let psi: Vec<f64> = p.planet_angles_deg().iter().map(|a| a.to_radians()).collect();
    let mut bodies = vec![BodyId::Carrier];
    if !p.remove_ring {
        bodies.push(BodyId::Ring);
    }
    bodies.push(BodyId::Sun);
    bodies.extend((1..=psi.len()).map(BodyId::Planet));
    let dofs: Vec<Dof> =
        bodies.iter().flat_map(|&body| [Dir::X, Dir::Y, Dir::U].map(|dir| Dof { body, dir })).collect();
    let n = dofs.len();
    let at = |body: BodyId, dir: Dir| dofs.iter().position(|d| d.body == body && d.dir == dir);
    let mut m = Mat::<f64>::zeros(n, n);
    let mut k = Mat::<f64>::zeros(n, n);
    let mut kh = Mat::<f64>::zeros(n, n);
    let mut c = Mat::<f64>::zeros(n, n);
    let mut g = Mat::<f64>::zeros(n, n);
    let mut kd = Mat::<f64>::zeros(n, n);
    let mut k_omega = Mat::<f64>::zeros(n, n);
    let mut k_preload = Mat::<f64>::zeros(n, n);

    for &body in &bodies {
        let par = p.body(body);
        let (ix, iy, iu) = (at(body, Dir::X).unwrap(), at(body, Dir::Y).unwrap(), at(body, Dir::U).unwrap());
        m[(ix, ix)] = par.mass;
        m[(iy, iy)] = par.mass;
        m[(iu, iu)] = par.inertia_r2;
        // Coriolis and centripetal terms act on every translational pair, planets included (eq. 3.54).
        g[(ix, iy)] = -2.0 * par.mass;
        g[(iy, ix)] = 2.0 * par.mass;
        k_omega[(ix, ix)] = par.mass;
        k_omega[(iy, iy)] = par.mass;
        let (cx, cy, cu) = (par.x.c(par.mass), par.y.c(par.mass), par.u.c(par.mass));
        c[(iu, iu)] += cu;
        // Relative planet damping acts on the pin deflections (added with the pins below), without Ω·K_d.
        if body.is_central() || p.planet_damping == PlanetDamping::Ground {
            kd[(ix, iy)] = -cx;
            kd[(iy, ix)] = cy;
            c[(ix, ix)] += cx;
            c[(iy, iy)] += cy;
        }
        if body.is_central() {
            // Central bearings act on the body's own coordinates.
            for (i, axis) in [(ix, &par.x), (iy, &par.y), (iu, &par.u)] {
                add(&mut k, axis.k, &[(i, 1.0)]);
                add(&mut kh, axis.k * axis.loss_factor, &[(i, 1.0)]);
            }
        } else {
            // Planet torsional support (normally zero) acts on u_n directly.
            add(&mut k, par.u.k, &[(iu, 1.0)]);
            add(&mut kh, par.u.k * par.u.loss_factor, &[(iu, 1.0)]);
        }
    }

    let (as_, ar) = (p.alpha_sun_deg.to_radians(), p.alpha_ring_deg.to_radians());
    let (cx, cy, cu) = (
        at(BodyId::Carrier, Dir::X).unwrap(),
        at(BodyId::Carrier, Dir::Y).unwrap(),
        at(BodyId::Carrier, Dir::U).unwrap(),
    );
    let pl = &p.planet;
    for (i, &ps) in psi.iter().enumerate() {
        let body = BodyId::Planet(i + 1);
        let (z, h) = (at(body, Dir::X).unwrap(), at(body, Dir::Y).unwrap());
        for (mesh, par, alpha) in
            [(MeshKind::SunPlanet, &p.sun_planet, as_), (MeshKind::RingPlanet, &p.ring_planet, ar)]
        {
            let b = mesh_deflection(&at, mesh, ps, alpha, i + 1, p.step());
            add(&mut k, par.k, &b);
            add(&mut kh, par.k * par.loss_factor, &b);
            add(&mut c, p.mesh_c(mesh), &b);
        }
        // Planet pin deflections: radial δ_nr and tangential δ_nt, relative to the carrier.
        let b_r = [(cx, ps.cos()), (cy, ps.sin()), (z, -1.0)];
        let b_t = [(cx, -ps.sin()), (cy, ps.cos()), (h, -1.0), (cu, 1.0)];
        add(&mut k, pl.x.k, &b_r);
        add(&mut kh, pl.x.k * pl.x.loss_factor, &b_r);
        add(&mut k, pl.y.k, &b_t);
        add(&mut kh, pl.y.k * pl.y.loss_factor, &b_t);
        if p.planet_damping == PlanetDamping::Relative {
            add(&mut c, pl.x.c(pl.mass), &b_r);
            add(&mut c, pl.y.c(pl.mass), &b_t);
        }
        if p.centrifugal_preload {
            // The pin preload F = m_p·Ω²·r_c is an internal force pair between pin and planet along the
            // carrier's radial line, which turns with the carrier (θ_c = u_c/r_c). Its potential
            // F·e(ψ + θ_c)·(d_planet − d_pin) to second order, with the pin moved by the carrier's
            // translation t and rotation, is m_p·Ω²·(η·u_c − t_t·u_c − u_c²/2), t_t = −x_c sin ψ + y_c cos ψ
            // the carrier translation along the pin's tangent: the centripetal −Ω²m_p·η² of the planet's
            // tangential motion then acts as −Ω²m_p·(η − u_c)², and a carrier translation/rotation coupling
            // −m_p·Ω²·t_t·u_c remains (it cancels over equally spaced planets, not for custom angles).
            k_preload[(cu, cu)] -= pl.mass;
            k_preload[(h, cu)] += pl.mass;
            k_preload[(cu, h)] += pl.mass;
            for (idx, coef) in [(cx, ps.sin()), (cy, -ps.cos())] {
                k_preload[(idx, cu)] += pl.mass * coef;
                k_preload[(cu, idx)] += pl.mass * coef;
            }
        }
    }

    // The carrier coupling of the preload sums to zero over equally spaced planets: make it exactly zero
    // (rounding of Σ sin ψ_n), so the cyclic structure is exact.
    for i in 0..n {
        for j in 0..n {
            if k_preload[(i, j)].abs() < 1e-12 * pl.mass {
                k_preload[(i, j)] = 0.0;
            }
        }
    }
    // Σ k·b·bᵀ is symmetric in exact arithmetic; make it so in floating point too (k·bᵢ·bⱼ and k·bⱼ·bᵢ
    // can differ in the last bit), so the symmetric solver is chosen and results are reproducible.
    for a in [&mut k, &mut kh, &mut c] {
        let t = a.transpose().to_owned();
        *a = (&*a + &t) * Scale(0.5);
    }
    let anisotropic_central = p.anisotropic_central();
    let mut model = GearModel { dofs, psi, m, k, kh, c, g, kd, k_omega, k_preload, anisotropic_central, cyclic: None };
    model.cyclic = cyclic::Blocks::of(&model);
    model
}

#[cfg(test)]
mod tests;
