//! Cyclic symmetry of equally spaced, identical planets (Lin & Parker 1999): in a basis of discrete
//! Fourier components over the planets, the equations of motion split into independent blocks — the
//! rotational (k = 0, with the central members' u), translational (k = ±1, with their x ± iy) and planet
//! (other k) subspaces — in the fixed and the rotating frame alike, gyroscopic terms included.
//!
//! The basis is the *complex* Fourier basis: planet components e^{ikψ}/√N and central x ± iy over √2, so
//! that a component k and its mirror N − k fall into different blocks that are complex conjugates of each
//! other. Only one of each such pair is solved; the other's poles and shapes are the conjugates (without
//! hysteretic damping, which breaks that symmetry: then both are solved). A block that is its own
//! conjugate (k = 0, k = N/2, or any block that a broken symmetry merges) is written in the real cos/sin
//! basis instead and solved in real arithmetic. The blocks are found numerically from the model's
//! matrices (which entries of VᴴAV are non-zero), so whatever breaks the symmetry merges blocks instead of
//! being dropped; a system that is not block-diagonal is solved densely by the caller. For six planets the
//! 54-state eigenproblem becomes a complex 12-state problem (k = 1, whose mirror k = 5 follows by
//! conjugation), a real 12-state one (k = 0), a 6-state one for k = 2 (k = 4 by conjugation) and a 6-state
//! one for k = 3.
//!
//! Over a speed sweep each block is continued from one speed to the next by Newton's method
//! ([`crate::numerics::quadratic`]) and solved densely again wherever the continuation cannot be trusted.

use super::{BodyId, Dir, Frame, GearModel, SecondOrder};
use crate::error::{Error, Result};
use crate::numerics::quadratic::{self, Matrices, Quadratic, Workspace};
use crate::numerics::Mat;
use crate::numerics::{self, Pole, C64};

/// Relative size below which an entry of VᴴAV counts as zero (rounding of an exact zero is ~1e-16).
const ZERO: f64 = 1e-12;

/// The Fourier basis and the blocks it splits the model into.
#[derive(Debug, Clone)]
pub struct Blocks {
    /// Unitary basis: column j is the j-th new coordinate in the model's coordinates.
    v: Mat<C64>,
    blocks: Vec<Block>,
}

/// One block: its columns of the basis, its conjugate partner, and the model's matrices in it.
#[derive(Debug, Clone)]
struct Block {
    idx: Vec<usize>,
    /// The block whose matrices are this one's conjugates (None for a block that is its own conjugate).
    partner: Option<usize>,
    /// The non-zero entries of the block's basis columns: (model row, column within the block, value).
    map: Vec<(usize, usize, C64)>,
    parts: Parts,
    /// Whether its problem is real at every speed (every part real, no hysteresis).
    real: bool,
}

/// One block of the model's speed-independent matrices, column-major; the speed terms are linear:
/// C(Ω) = C + Ω·G, K(Ω) = K + Ω·K_d + Ω²·(K_pre − K_Ω), and K_h is added as i·K_h.
#[derive(Debug, Clone)]
struct Parts {
    m: Vec<C64>,
    c: Vec<C64>,
    g: Vec<C64>,
    k: Vec<C64>,
    kd: Vec<C64>,
    k2: Vec<C64>,
    kh: Option<Vec<C64>>,
}

fn equally_spaced(psi: &[f64]) -> bool {
    let n = psi.len() as f64;
    psi.iter().enumerate().all(|(i, &p)| {
        let d = (p - psi[0] - std::f64::consts::TAU * i as f64 / n).rem_euclid(std::f64::consts::TAU);
        d.min(std::f64::consts::TAU - d) < 1e-12
    })
}

/// VᴴAV for a real A.
fn transform(v: &Mat<C64>, a: &Mat<f64>) -> Mat<C64> {
    let ac = Mat::<C64>::from_fn(a.nrows(), a.ncols(), |i, j| C64::new(a[(i, j)], 0.0));
    v.adjoint() * ac * v
}

fn max_abs(a: &Mat<C64>) -> f64 {
    let mut m = 0.0f64;
    for j in 0..a.ncols() {
        for i in 0..a.nrows() {
            m = m.max(a[(i, j)].norm());
        }
    }
    m
}

/// The sub-matrix of `a` on `idx`, column-major, with rounding noise below `ZERO·max|a|` set to zero.
fn sub(a: &Mat<C64>, idx: &[usize]) -> Vec<C64> {
    let tol = ZERO * max_abs(a);
    let clean = |x: f64| if x.abs() <= tol { 0.0 } else { x };
    let b = idx.len();
    (0..b * b)
        .map(|e| {
            let z = a[(idx[e % b], idx[e / b])];
            C64::new(clean(z.re), clean(z.im))
        })
        .collect()
}

fn is_real(a: &[C64]) -> bool {
    a.iter().all(|z| z.im == 0.0)
}

/// The real orthonormal basis of a gear's discrete Fourier components over its planets (two or more,
/// equally spaced): the central members' x, y, u and the planets' components k = 0…N − 1 of each direction;
/// and the pairs of columns the complex basis combines.
#[allow(clippy::type_complexity)]
fn basis(model: &GearModel) -> Option<(Vec<Vec<f64>>, Vec<(usize, usize)>)> {
    let np = model.psi.len();
    if np < 2 || !equally_spaced(&model.psi) {
        return None;
    }
    let n = model.n();
    // The real basis T (columns), and the pairs (cos, sin) or (x, y) that the complex basis combines.
    let mut cols: Vec<Vec<f64>> = Vec::new();
    let mut pairs: Vec<(usize, usize)> = Vec::new();
    let unit = |i: usize| {
        let mut c = vec![0.0; n];
        c[i] = 1.0;
        c
    };
    for (i, dof) in model.dofs.iter().enumerate() {
        if dof.body.is_central() && dof.dir != Dir::Y {
            cols.push(unit(i));
            if dof.dir == Dir::X {
                let iy = model.index(dof.body, Dir::Y)?;
                pairs.push((cols.len() - 1, cols.len()));
                cols.push(unit(iy));
            }
        }
    }
    let planet_dof = |p: usize, d: Dir| model.index(BodyId::Planet(p + 1), d);
    let nf = np as f64;
    for d in [Dir::X, Dir::Y, Dir::U] {
        let idx: Vec<usize> = (0..np).filter_map(|p| planet_dof(p, d)).collect();
        if idx.len() != np {
            return None;
        }
        let column = |f: &dyn Fn(usize) -> f64| {
            let mut c = vec![0.0; n];
            for (p, &i) in idx.iter().enumerate() {
                c[i] = f(p);
            }
            c
        };
        cols.push(column(&|_| 1.0 / nf.sqrt()));
        for k in 1..np.div_ceil(2) {
            let w = std::f64::consts::TAU * k as f64 / nf;
            pairs.push((cols.len(), cols.len() + 1));
            cols.push(column(&|p| (2.0 / nf).sqrt() * (w * p as f64).cos()));
            cols.push(column(&|p| (2.0 / nf).sqrt() * (w * p as f64).sin()));
        }
        if np.is_multiple_of(2) {
            cols.push(column(&|p| if p % 2 == 0 { 1.0 } else { -1.0 } / nf.sqrt()));
        }
    }
    (cols.len() == n).then_some((cols, pairs))
}

impl Blocks {
    /// The blocks of a model with two or more equally spaced planets, if there is more than one.
    pub fn of(model: &GearModel) -> Option<Blocks> {
        let (cols, pairs) = basis(model)?;
        Blocks::from_basis(model, &cols, &pairs)
    }

    /// The blocks of a gear train: each planetary stage's Fourier basis (from its own model, `stages`
    /// giving each stage's first coordinate and model, as [`crate::model::train::TrainModel`] holds them)
    /// on its coordinates, every other coordinate (a parallel stage's, a lumped inertia's, a stage without
    /// the symmetry) as itself. The blocks are then found from the train's matrices as for a gear: the
    /// shafts couple the stages' rotational (k = 0) blocks with the parallel stages and inertias into one,
    /// while each stage's translational and planet blocks stay its own.
    pub fn of_train(model: &GearModel, stages: &[(usize, Option<GearModel>)]) -> Option<Blocks> {
        let n = model.n();
        let mut cols: Vec<Vec<f64>> = Vec::new();
        let mut pairs: Vec<(usize, usize)> = Vec::new();
        let mut covered = vec![false; n];
        for (off, gm) in stages {
            let Some(gm) = gm else { continue };
            let Some((c, p)) = basis(gm) else { continue };
            let base = cols.len();
            pairs.extend(p.iter().map(|&(a, b)| (base + a, base + b)));
            for col in c {
                let mut full = vec![0.0; n];
                full[*off..*off + gm.n()].copy_from_slice(&col);
                cols.push(full);
            }
            covered[*off..*off + gm.n()].iter_mut().for_each(|x| *x = true);
        }
        for (i, _) in covered.iter().enumerate().filter(|(_, c)| !**c) {
            let mut c = vec![0.0; n];
            c[i] = 1.0;
            cols.push(c);
        }
        Blocks::from_basis(model, &cols, &pairs)
    }

    /// The blocks in the real orthonormal basis `cols` (columns in the model's coordinates), whose `pairs`
    /// (cos, sin) or (x, y) the complex basis combines, if there is more than one.
    #[allow(clippy::too_many_lines)] // 106 lines: to be split (issue #34, item 7)
    fn from_basis(model: &GearModel, cols: &[Vec<f64>], pairs: &[(usize, usize)]) -> Option<Blocks> {
        let n = model.n();
        if cols.len() != n {
            return None;
        }
        // The complex basis U: (a ± i·b)/√2 on each pair; conj maps each column to its mirror.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        let mut ucols: Vec<Vec<C64>> = cols.iter().map(|c| c.iter().map(|&x| C64::new(x, 0.0)).collect()).collect();
        let mut mirror: Vec<usize> = (0..n).collect();
        for &(a, b) in pairs {
            ucols[a] = (0..n).map(|i| C64::new(cols[a][i], cols[b][i]) * h).collect();
            ucols[b] = (0..n).map(|i| C64::new(cols[a][i], -cols[b][i]) * h).collect();
            mirror[a] = b;
            mirror[b] = a;
        }
        let u = Mat::<C64>::from_fn(n, n, |i, j| ucols[j][i]);
        let model_mats =
            [&model.m, &model.k, &model.kh, &model.c, &model.g, &model.kd, &model.k_omega, &model.k_preload];
        // Connected components of the union of the transformed matrices' patterns.
        let mut parent: Vec<usize> = (0..n).collect();
        fn find(p: &mut [usize], i: usize) -> usize {
            let mut r = i;
            while p[r] != r {
                r = p[r];
            }
            p[i] = r;
            r
        }
        for a in model_mats {
            let ta = transform(&u, a);
            let tol = ZERO * max_abs(&ta);
            for i in 0..n {
                for j in 0..n {
                    if ta[(i, j)].norm() > tol {
                        let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
                        parent[ri] = rj;
                    }
                }
            }
        }
        let mut groups: Vec<Vec<usize>> = Vec::new();
        let mut root_of: Vec<Option<usize>> = vec![None; n];
        for i in 0..n {
            let r = find(&mut parent, i);
            match root_of[r] {
                Some(b) => groups[b].push(i),
                None => {
                    root_of[r] = Some(groups.len());
                    groups.push(vec![i]);
                }
            }
        }
        if groups.len() < 2 {
            return None;
        }
        // A group that is its own mirror goes back to the real columns (the same span, real matrices).
        let group_of: Vec<usize> = {
            let mut g = vec![0; n];
            for (b, idx) in groups.iter().enumerate() {
                for &i in idx {
                    g[i] = b;
                }
            }
            g
        };
        let self_mirror: Vec<bool> =
            groups.iter().map(|idx| idx.iter().all(|&i| group_of[mirror[i]] == group_of[i])).collect();
        let v = Mat::<C64>::from_fn(
            n,
            n,
            |i, j| if self_mirror[group_of[j]] { C64::new(cols[j][i], 0.0) } else { u[(i, j)] },
        );
        let t: Vec<Mat<C64>> = model_mats.iter().map(|a| transform(&v, a)).collect();
        let has_kh = model.has_hysteresis();
        let blocks = groups
            .iter()
            .enumerate()
            .map(|(b, idx)| {
                let mut map = Vec::new();
                for (jl, &j) in idx.iter().enumerate() {
                    for i in 0..n {
                        if v[(i, j)] != C64::new(0.0, 0.0) {
                            map.push((i, jl, v[(i, j)]));
                        }
                    }
                }
                let k2: Vec<C64> = sub(&t[7], idx).iter().zip(sub(&t[6], idx)).map(|(p, o)| p - o).collect();
                let parts = Parts {
                    m: sub(&t[0], idx),
                    k: sub(&t[1], idx),
                    kh: has_kh.then(|| sub(&t[2], idx)),
                    c: sub(&t[3], idx),
                    g: sub(&t[4], idx),
                    kd: sub(&t[5], idx),
                    k2,
                };
                let real = parts.kh.is_none()
                    && [&parts.m, &parts.c, &parts.g, &parts.k, &parts.kd, &parts.k2].iter().all(|a| is_real(a));
                Block {
                    real,
                    idx: idx.clone(),
                    partner: (!self_mirror[b]).then(|| group_of[mirror[idx[0]]]),
                    map,
                    parts,
                }
            })
            .collect();
        Some(Blocks { v, blocks })
    }

    /// The sizes of the blocks (DOFs).
    pub fn sizes(&self) -> Vec<usize> {
        self.blocks.iter().map(|b| b.idx.len()).collect()
    }

    /// Whether block `b` is solved, or follows from its partner by conjugation (`conjugate`: no
    /// hysteresis, so the partner's problem is the conjugate one).
    fn solved(&self, b: usize, conjugate: bool) -> bool {
        !conjugate || self.blocks[b].partner.is_none_or(|p| p > b)
    }

    /// Block `b`'s problem at a speed, formed exactly as [`GearModel::system`] forms the full system.
    fn quadratic(&self, b: usize, frame: Frame, omega: f64, coriolis: bool) -> Quadratic {
        let blk = &self.blocks[b];
        let (n, m) = (blk.idx.len(), &blk.parts.m);
        let mats = if blk.real {
            let z = vec![0.0; n * n];
            Matrices::Real { m: m.iter().map(|x| x.re).collect(), c: z.clone(), k: z }
        } else {
            let z = vec![C64::new(0.0, 0.0); n * n];
            Matrices::Complex { m: m.clone(), c: z.clone(), k: z }
        };
        let mut q = Quadratic { n, mats };
        self.quadratic_into(b, frame, omega, coriolis, &mut q);
        q
    }

    /// [`Blocks::quadratic`] into `q`, reusing its storage.
    fn quadratic_into(&self, b: usize, frame: Frame, omega: f64, coriolis: bool, q: &mut Quadratic) {
        let p = &self.blocks[b].parts;
        let (gs, w1, w2) = match frame {
            Frame::Fixed => (0.0, 0.0, 0.0),
            Frame::Rotating => (if coriolis { omega } else { 0.0 }, omega, omega * omega),
        };
        let kh = |e: usize| p.kh.as_ref().map_or(C64::new(0.0, 0.0), |h| C64::new(-h[e].im, h[e].re));
        match &mut q.mats {
            Matrices::Real { c, k, .. } => {
                for e in 0..p.k.len() {
                    c[e] = (p.c[e] + p.g[e] * gs).re;
                    k[e] = (p.k[e] + p.kd[e] * w1 + p.k2[e] * w2 + kh(e)).re;
                }
            }
            Matrices::Complex { c, k, .. } => {
                for e in 0..p.k.len() {
                    c[e] = p.c[e] + p.g[e] * gs;
                    k[e] = p.k[e] + p.kd[e] * w1 + p.k2[e] * w2 + kh(e);
                }
            }
        }
    }

    /// The systems' blocks in the basis, or `None` when `sys` is not block-diagonal there (e.g. a closed
    /// loop that breaks the symmetry).
    fn split(&self, sys: &SecondOrder) -> Option<Vec<Quadratic>> {
        let n = sys.n();
        if n != self.v.nrows() {
            return None;
        }
        let mut owner = vec![0usize; n];
        for (b, blk) in self.blocks.iter().enumerate() {
            for &i in &blk.idx {
                owner[i] = b;
            }
        }
        let mats: Vec<Mat<C64>> = [Some(&sys.m), Some(&sys.c), Some(&sys.k), sys.kh.as_ref()]
            .into_iter()
            .flatten()
            .map(|a| transform(&self.v, a))
            .collect();
        for ta in &mats {
            let tol = ZERO * max_abs(ta);
            for i in 0..n {
                for j in 0..n {
                    if owner[i] != owner[j] && ta[(i, j)].norm() > tol {
                        return None;
                    }
                }
            }
        }
        Some(
            self.blocks
                .iter()
                .map(|blk| {
                    let mut k = sub(&mats[2], &blk.idx);
                    if sys.kh.is_some() {
                        for (k, h) in k.iter_mut().zip(sub(&mats[3], &blk.idx)) {
                            *k += C64::new(-h.im, h.re);
                        }
                    }
                    quadratic_of(blk.idx.len(), sub(&mats[0], &blk.idx), sub(&mats[1], &blk.idx), k)
                })
                .collect(),
        )
    }

    /// Block `b`'s carried poles (see [`quadratic::carried`]) and the ones they imply (conjugates, and
    /// the partner's), mapped to the model's coordinates when `shapes`; in the order: carried, then
    /// implied.
    fn expand(&self, b: usize, q: &Quadratic, carried: &[Pole], conjugate: bool, shapes: Shapes, out: &mut Vec<Pole>) {
        let wanted = |s: C64| match shapes {
            Shapes::None => false,
            Shapes::All => true,
            Shapes::Upper(tol) => s.im >= -tol,
        };
        let map = |p: &Pole, conj: bool| -> Vec<C64> {
            let s = if conj { p.s.conj() } else { p.s };
            if !wanted(s) {
                return Vec::new();
            }
            let mut x = vec![C64::new(0.0, 0.0); self.v.nrows()];
            for &(i, j, v) in &self.blocks[b].map {
                x[i] += v * p.shape[j];
            }
            if conj {
                x.iter_mut().for_each(|z| *z = z.conj());
            }
            x
        };
        // A real problem's other half: the conjugates of its complex poles.
        let real = q.is_real();
        // The unsolved partner's poles: the conjugates of all of this block's.
        let partner = conjugate && self.blocks[b].partner.is_some();
        for conj in [false, true] {
            for p in carried {
                if !conj || real {
                    if conj && p.s.im == 0.0 {
                        continue;
                    }
                    out.push(Pole { s: if conj { p.s.conj() } else { p.s }, shape: map(p, conj) });
                }
            }
        }
        if partner {
            for conj in [true, false] {
                for p in carried {
                    if conj || real {
                        if !conj && p.s.im == 0.0 {
                            continue;
                        }
                        out.push(Pole { s: if conj { p.s.conj() } else { p.s }, shape: map(p, conj) });
                    }
                }
            }
        }
    }

    /// All 2n poles from the blocks' problems (`qs[b]` for every block; those of unsolved partners are
    /// ignored), densely.
    fn poles_of(&self, qs: &[Quadratic], conjugate: bool, shapes: bool) -> Result<Vec<Pole>> {
        let mut out = Vec::with_capacity(2 * self.v.nrows());
        for (b, q) in qs.iter().enumerate() {
            if self.solved(b, conjugate) {
                let carried = quadratic::carried(q, q.dense(shapes)?);
                let shapes = if shapes { Shapes::All } else { Shapes::None };
                self.expand(b, q, &carried, conjugate, shapes, &mut out);
            }
        }
        check_count(out, 2 * self.v.nrows())
    }

    /// All 2n eigenpairs of `sys` block by block (shapes in the model's coordinates), or `None` when `sys`
    /// is not block-diagonal in the Fourier basis.
    pub fn state_space(&self, sys: &SecondOrder) -> Option<Result<Vec<Pole>>> {
        let qs = self.split(sys)?;
        Some(self.poles_of(&qs, sys.kh.is_none(), true))
    }

    /// The 2n eigenvalues of `sys` block by block, or `None` when it is not block-diagonal.
    pub fn eigenvalues(&self, sys: &SecondOrder) -> Option<Result<Vec<C64>>> {
        let qs = self.split(sys)?;
        Some(self.poles_of(&qs, sys.kh.is_none(), false).map(|p| p.into_iter().map(|p| p.s).collect()))
    }

    fn has_kh(&self) -> bool {
        self.blocks.iter().any(|b| b.parts.kh.is_some())
    }

    fn at(&self, frame: Frame, omega: f64, coriolis: bool) -> Vec<Quadratic> {
        (0..self.blocks.len()).map(|b| self.quadratic(b, frame, omega, coriolis)).collect()
    }
}

fn quadratic_of(n: usize, m: Vec<C64>, c: Vec<C64>, k: Vec<C64>) -> Quadratic {
    let mats = if is_real(&m) && is_real(&c) && is_real(&k) {
        let re = |a: Vec<C64>| a.into_iter().map(|z| z.re).collect();
        Matrices::Real { m: re(m), c: re(c), k: re(k) }
    } else {
        Matrices::Complex { m, c, k }
    };
    Quadratic { n, mats }
}

fn check_count(poles: Vec<Pole>, n: usize) -> Result<Vec<Pole>> {
    if poles.len() == n {
        Ok(poles)
    } else {
        Err(Error::Internal(format!("the cyclic blocks gave {} poles instead of {n}", poles.len())))
    }
}

/// The poles of `model.system(frame, omega, coriolis)`: block by block from the stored blocks when the
/// planets make the model cyclic (no transform per speed), densely otherwise.
pub fn state_space_at(model: &GearModel, frame: Frame, omega: f64, coriolis: bool) -> Result<Vec<Pole>> {
    match &model.cyclic {
        Some(b) => b.poles_of(&b.at(frame, omega, coriolis), !b.has_kh(), true),
        None => numerics::state_space(&model.system(frame, omega, coriolis)),
    }
}

/// The eigenvalues of `model.system(frame, omega, coriolis)`, block by block when possible.
pub fn eigenvalues_at(model: &GearModel, frame: Frame, omega: f64, coriolis: bool) -> Result<Vec<C64>> {
    match &model.cyclic {
        Some(b) => {
            Ok(b.poles_of(&b.at(frame, omega, coriolis), !b.has_kh(), false)?.into_iter().map(|p| p.s).collect())
        }
        None => numerics::state_space_eigenvalues(&model.system(frame, omega, coriolis)),
    }
}

/// The poles of a system of `model`: block by block when the planets make it cyclic, densely otherwise.
pub fn state_space(model: &GearModel, sys: &SecondOrder) -> Result<Vec<Pole>> {
    match model.cyclic.as_ref().and_then(|b| b.state_space(sys)) {
        Some(r) => r,
        None => numerics::state_space(sys),
    }
}

/// The eigenvalues of a system of `model`: block by block when possible, densely otherwise.
pub fn eigenvalues(model: &GearModel, sys: &SecondOrder) -> Result<Vec<C64>> {
    match model.cyclic.as_ref().and_then(|b| b.eigenvalues(sys)) {
        Some(r) => r,
        None => numerics::state_space_eigenvalues(sys),
    }
}

/// Which poles of a [`Continuation::step`] get their shapes (in the model's coordinates).
#[derive(Debug, Clone, Copy)]
pub enum Shapes {
    None,
    All,
    /// Those with Im s ≥ −tol (what [`crate::model::modes::from_poles`] reads: the upper half-plane and
    /// the real axis).
    Upper(f64),
}

/// Continuation of a cyclic model's poles along a sequence of speeds: each block is continued from the
/// last speed by Newton's method from a linear prediction, and solved densely at the first speed and
/// wherever its continuation is refused. One per thread; nothing is allocated per speed but the output.
pub struct Continuation<'a> {
    blocks: &'a Blocks,
    frame: Frame,
    coriolis: bool,
    conjugate: bool,
    /// Per solved block: the carried poles at the last speed, and the eigenvalues and speed before.
    state: Vec<Option<Carried>>,
    ws: Workspace,
    predicted: Vec<C64>,
    /// Per block: its problem at the current speed (rewritten in place), and whether it was continued.
    qs: Vec<Quadratic>,
    kept: Vec<bool>,
}

struct Carried {
    poles: Vec<Pole>,
    omega: f64,
    /// The poles at the speed before (for a linear prediction of eigenvalues and shapes), and a buffer
    /// of the same size, so that a step copies instead of allocating.
    before: Vec<Pole>,
    before_omega: Option<f64>,
    /// The poles two speeds back (for a quadratic prediction).
    earlier: Vec<Pole>,
    earlier_omega: Option<f64>,
    spare: Vec<Pole>,
}

impl<'a> Continuation<'a> {
    pub fn new(blocks: &'a Blocks, frame: Frame, coriolis: bool) -> Continuation<'a> {
        Continuation {
            blocks,
            frame,
            coriolis,
            conjugate: !blocks.has_kh(),
            state: (0..blocks.blocks.len()).map(|_| None).collect(),
            ws: Workspace::default(),
            predicted: Vec::new(),
            qs: Vec::new(),
            kept: Vec::new(),
        }
    }

    /// Forgets the last speed: the next is solved densely.
    pub fn reset(&mut self) {
        self.state.iter_mut().for_each(|s| *s = None);
    }

    /// All 2n poles at `omega`, with the shapes `wanted` (in the model's coordinates), and for each
    /// whether its block was continued from the last speed: such a pole is at the same place in the list
    /// as the pole of the same branch was at the last speed (each block always fills the same places).
    #[allow(clippy::too_many_lines)] // 104 lines: to be split (issue #34, item 7)
    pub fn step(&mut self, omega: f64, wanted: Wanted) -> Result<(Vec<Pole>, Vec<bool>)> {
        let blocks = self.blocks;
        let nb = blocks.blocks.len();
        if self.qs.len() != nb {
            self.qs = (0..nb).map(|b| blocks.quadratic(b, self.frame, omega, self.coriolis)).collect();
            self.kept = vec![false; nb];
        }
        let mut top = 0.0f64;
        for b in 0..nb {
            if !blocks.solved(b, self.conjugate) {
                continue;
            }
            blocks.quadratic_into(b, self.frame, omega, self.coriolis, &mut self.qs[b]);
            let q = &self.qs[b];
            // Newton costs O(b³) per pole, O(b⁴) for a block of b DOFs, against ≈ 200·b³ for its dense
            // solve: a large block (a train's coupled rotational block) is solved densely at every speed.
            let large = q.n > NEWTON_MAX_DOFS;
            let ok = match &mut self.state[b] {
                _ if large => false,
                Some(st) => {
                    self.predicted.clear();
                    for (d, p) in st.spare.iter_mut().zip(&st.poles) {
                        d.s = p.s;
                        d.shape.clone_from(&p.shape);
                    }
                    if st.spare.len() != st.poles.len() {
                        st.spare.clone_from(&st.poles);
                    }
                    match (st.before_omega, st.earlier_omega) {
                        // Quadratic through the last three speeds (Lagrange), eigenvalues and shapes (the
                        // shapes' scaling wᴴx = 1 to the last one keeps them smooth from speed to speed).
                        (Some(w1), Some(w2)) if st.omega != w1 && w1 != w2 && st.omega != w2 => {
                            let w0 = st.omega;
                            let l0 = (omega - w1) * (omega - w2) / ((w0 - w1) * (w0 - w2));
                            let l1 = (omega - w0) * (omega - w2) / ((w1 - w0) * (w1 - w2));
                            let l2 = (omega - w0) * (omega - w1) / ((w2 - w0) * (w2 - w1));
                            for ((p, p1), p2) in st.poles.iter_mut().zip(&st.before).zip(&st.earlier) {
                                self.predicted.push(p.s * l0 + p1.s * l1 + p2.s * l2);
                                for ((x, x1), x2) in p.shape.iter_mut().zip(&p1.shape).zip(&p2.shape) {
                                    *x = *x * l0 + x1 * l1 + x2 * l2;
                                }
                            }
                        }
                        (Some(w1), _) if st.omega != w1 => {
                            let r = (omega - st.omega) / (st.omega - w1);
                            for (p, p1) in st.poles.iter_mut().zip(&st.before) {
                                self.predicted.push(p.s + (p.s - p1.s) * r);
                                for (x, x1) in p.shape.iter_mut().zip(&p1.shape) {
                                    *x += (*x - x1) * r;
                                }
                            }
                        }
                        _ => self.predicted.extend(st.poles.iter().map(|p| p.s)),
                    }
                    // Continued, and each shape still the one before (MAC ≥ 0.95): where shapes turn fast
                    // (near a veering) the block is solved densely and its branches paired by the tracker
                    // (MAC and predicted frequency).
                    let ok = q.continue_poles(&mut st.poles, &self.predicted, &mut self.ws)
                        && st
                            .poles
                            .iter()
                            .zip(&st.spare)
                            .all(|(p, p0)| crate::numerics::mac::mac(&p.shape, &p0.shape) >= SAME_SHAPE);
                    if ok {
                        std::mem::swap(&mut st.earlier, &mut st.before);
                        st.earlier_omega = st.before_omega;
                        std::mem::swap(&mut st.before, &mut st.spare);
                        st.before_omega = Some(st.omega);
                        st.omega = omega;
                    }
                    ok
                }
                None => false,
            };
            if !ok {
                let poles = quadratic::carried(q, q.dense(!large || wanted != Wanted::Eigenvalues)?);
                match &mut self.state[b] {
                    Some(st) => {
                        st.poles = poles;
                        st.omega = omega;
                        st.before_omega = None;
                        st.earlier_omega = None;
                    }
                    None => {
                        self.state[b] = Some(Carried {
                            poles,
                            omega,
                            before: Vec::new(),
                            before_omega: None,
                            earlier: Vec::new(),
                            earlier_omega: None,
                            spare: Vec::new(),
                        })
                    }
                }
            }
            self.kept[b] = ok;
            let st = self.state[b].as_ref().expect("set above");
            top = st.poles.iter().fold(top, |a, p| a.max(p.s.norm()));
        }
        let shapes = match wanted {
            Wanted::Eigenvalues => Shapes::None,
            Wanted::All => Shapes::All,
            // `from_poles` counts |Im s| ≤ 1e-7·max(|s|max, 1) as real; twice that, to be safe.
            Wanted::Modes => Shapes::Upper(2e-7 * top.max(1.0)),
        };
        let mut out = Vec::with_capacity(2 * blocks.v.nrows());
        let mut flags = Vec::with_capacity(2 * blocks.v.nrows());
        for b in 0..nb {
            if let (true, Some(st)) = (blocks.solved(b, self.conjugate), &self.state[b]) {
                blocks.expand(b, &self.qs[b], &st.poles, self.conjugate, shapes, &mut out);
                flags.resize(out.len(), self.kept[b]);
            }
        }
        Ok((check_count(out, 2 * blocks.v.nrows())?, flags))
    }
}

/// What a [`Continuation::step`] gives beside the eigenvalues.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Wanted {
    /// No shapes.
    Eigenvalues,
    /// The shapes that [`crate::model::modes::from_poles`] reads (upper half-plane and real axis).
    Modes,
    /// Every pole's shape.
    All,
}

/// The largest block (DOFs) continued by Newton's method from speed to speed; larger ones are solved
/// densely, which is then cheaper (measured on the NREL train's 20-DOF block: Newton 2.4 ms per speed).
const NEWTON_MAX_DOFS: usize = 12;

/// The smallest MAC between a continued shape and the shape at the last speed for the continuation to
/// keep the branch (see [`Continuation::step`]).
const SAME_SHAPE: f64 = 0.95;

/// Speeds per segment of a sweep: each segment is continued on one thread from a dense solve at its
/// first speed, and the segments are solved in parallel. A fixed length, so results do not depend on the
/// number of threads.
pub const SEGMENT: usize = 128;

/// An upper estimate of the floating-point work per speed of a sweep with vectors (for budgets): for a
/// cyclic model, each solved block continued (three Newton steps per carried pole, each an LU of size
/// b + 1 and the forming of T(λ)) at three quarters of the speeds and solved densely (≈ 60·(2b)³, four
/// times that in complex arithmetic) at the rest; for any other model the dense solve of all 2n states.
pub fn sweep_flops_per_speed(model: &GearModel) -> f64 {
    let dense = |states: f64| 60.0 * states.powi(3);
    let Some(blocks) = &model.cyclic else { return dense(2.0 * model.n() as f64) };
    let conjugate = !blocks.has_kh();
    (0..blocks.blocks.len())
        .filter(|&b| blocks.solved(b, conjugate))
        .map(|b| {
            let blk = &blocks.blocks[b];
            let n = blk.idx.len() as f64;
            let (carried, scale) = if blk.real { (n, 1.0) } else { (2.0 * n, 4.0) };
            let newton = 3.0 * carried * (8.0 / 3.0 * (n + 1.0).powi(3) + 30.0 * n * n);
            0.75 * newton + 0.25 * scale * dense(2.0 * n)
        })
        .sum()
}

/// The eigenvalues of `model.system(frame, ω, coriolis)` at every ω of `omegas`, by continuation in
/// segments solved in parallel (densely, speed by speed, when the model is not cyclic).
pub fn eigenvalue_sweep(model: &GearModel, frame: Frame, omegas: &[f64], coriolis: bool) -> Result<Vec<Vec<C64>>> {
    use rayon::prelude::*;
    let Some(blocks) = &model.cyclic else {
        return omegas.par_iter().map(|&w| eigenvalues_at(model, frame, w, coriolis)).collect();
    };
    let parts: Vec<Vec<Vec<C64>>> = omegas
        .par_chunks(SEGMENT)
        .map(|seg| {
            let mut c = Continuation::new(blocks, frame, coriolis);
            seg.iter()
                .map(|&w| Ok(c.step(w, Wanted::Eigenvalues)?.0.into_iter().map(|p| p.s).collect()))
                .collect::<Result<_>>()
        })
        .collect::<Result<_>>()?;
    Ok(parts.into_iter().flatten().collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{build, GearParams};

    /// Lin & Parker's gear; damped: viscous bearings (c = 500 N·s/m on carrier, sun and planets) and a
    /// sun–planet loss factor 0.02.
    fn gear(planets: usize, damped: bool) -> GearParams {
        let mut g = crate::model::tests::lin_parker(planets);
        if damped {
            for b in [&mut g.carrier, &mut g.sun, &mut g.planet] {
                for a in [&mut b.x, &mut b.y] {
                    a.damping = crate::model::Damping::Coefficient(500.0);
                }
            }
            g.sun_planet.loss_factor = 0.02;
        }
        g
    }

    fn sorted(mut v: Vec<C64>) -> Vec<C64> {
        v.sort_by(|a, b| a.im.total_cmp(&b.im).then(a.re.total_cmp(&b.re)));
        v
    }

    /// The pole's shape is an eigenvector of the full quadratic problem: |D(s)x| ≤ 1e-9·|D(s)|·|x|.
    fn assert_eigenvector(sys: &SecondOrder, p: &Pole, what: &str) {
        let n = sys.n();
        let d = numerics::dynamic_stiffness(sys, p.s);
        let x = Mat::<C64>::from_fn(n, 1, |i, _| p.shape[i]);
        let r = &d * &x;
        let rn = (0..n).map(|i| r[(i, 0)].norm()).fold(0.0f64, f64::max);
        let dn = (0..n).flat_map(|i| (0..n).map(move |j| (i, j))).map(|(i, j)| d[(i, j)].norm()).fold(0.0f64, f64::max);
        let xn = p.shape.iter().map(|c| c.norm()).fold(0.0f64, f64::max);
        assert!(rn <= 1e-9 * dn * xn, "{what}, pole {}: residual {rn}", p.s);
    }

    #[test]
    fn blocks_give_the_dense_poles_to_1e_9_and_the_same_shapes() {
        for (planets, damped) in [(6, false), (3, true), (4, false), (5, true), (2, false)] {
            let m = build(&gear(planets, damped));
            let blocks = m.cyclic.as_ref().expect("equally spaced planets are cyclic");
            assert_eq!(blocks.sizes().iter().sum::<usize>(), m.n());
            assert!(blocks.sizes().iter().all(|&s| s < m.n()), "{planets}: {:?}", blocks.sizes());
            for rpm in [0.0, 1000.0, 6000.0] {
                let sys = m.system(Frame::Rotating, crate::num::rad_s(rpm), true);
                let dense = sorted(numerics::state_space(&sys).unwrap().into_iter().map(|p| p.s).collect());
                let scale = dense.iter().fold(1.0f64, |a, s| a.max(s.norm()));
                let fast = sorted(eigenvalues(&m, &sys).unwrap());
                let at = sorted(eigenvalues_at(&m, Frame::Rotating, crate::num::rad_s(rpm), true).unwrap());
                assert_eq!(fast.len(), at.len());
                for (a, b) in fast.iter().zip(&at) {
                    assert!((a - b).norm() <= 1e-9 * a.norm().max(1e-6 * scale) || a.norm() < 1e-6 * scale);
                }
                let scale = dense.iter().fold(1.0f64, |a, s| a.max(s.norm()));
                for (a, b) in dense.iter().zip(&fast) {
                    // The rigid-body double zero is a Jordan block: rounding splits it by ~√ε·|A| in
                    // either method, so poles that small are only checked to be that small.
                    if a.norm() < 1e-6 * scale && b.norm() < 1e-6 * scale {
                        continue;
                    }
                    assert!((a - b).norm() <= 1e-9 * a.norm(), "N={planets} {rpm} rpm: {a} vs {b}");
                }
                // Each block pole's shape is an eigenvector of the full quadratic problem.
                let at = state_space_at(&m, Frame::Rotating, crate::num::rad_s(rpm), true).unwrap();
                for p in state_space(&m, &sys).unwrap().into_iter().chain(at) {
                    assert_eigenvector(&sys, &p, &format!("N={planets} {rpm} rpm"));
                }
            }
        }
    }

    /// Each of `a` within `tol` (relative) of some `b` and back, both of the same length; poles below
    /// 1e-6 of the largest (the rigid-body double zero, split by rounding) only checked to be that small.
    /// A real pole close to another (the two halves of a split Jordan block: the rigid-body rotation's
    /// ±σ at low speed) is sensitive to rounding as ε·|A|²/gap in any solver (two dense solvers differ by
    /// that much), so it is held to 100 times that instead when it is larger.
    fn same_set(a: &[C64], b: &[C64], tol: f64, what: &str) {
        assert_eq!(a.len(), b.len(), "{what}");
        let scale = a.iter().fold(1.0f64, |x, s| x.max(s.norm()));
        for (x, y) in [(a, b), (b, a)] {
            for (i, p) in x.iter().enumerate() {
                let d = y.iter().map(|q| (p - q).norm()).fold(f64::INFINITY, f64::min);
                let gap = x
                    .iter()
                    .enumerate()
                    .filter(|&(j, _)| j != i)
                    .map(|(_, q)| (p - q).norm())
                    .fold(f64::INFINITY, f64::min);
                let sensitive =
                    if p.im.abs() <= 1e-7 * scale { 100.0 * f64::EPSILON * scale * scale / gap } else { 0.0 };
                if p.norm() < 1e-6 * scale {
                    assert!(d < 1e-5 * scale, "{what}: {p}");
                } else {
                    assert!(
                        d <= (tol * p.norm()).max(sensitive),
                        "{what}: {p} is {:.2e} from the nearest",
                        d / p.norm()
                    );
                }
            }
        }
    }

    #[test]
    fn continuation_gives_the_dense_poles_and_shapes_at_every_speed_of_a_sweep() {
        for (planets, damped) in [(6, false), (3, true), (4, false), (5, true), (2, false), (6, true)] {
            let m = build(&gear(planets, damped));
            let blocks = m.cyclic.as_ref().unwrap();
            // 300 speeds over 0–6000 rpm: three segments, so the joins are crossed too.
            let omegas: Vec<f64> = (0..300).map(|i| crate::num::rad_s(20.0 * i as f64)).collect();
            let values = eigenvalue_sweep(&m, Frame::Rotating, &omegas, true).unwrap();
            let mut c = Continuation::new(blocks, Frame::Rotating, true);
            for (k, &w) in omegas.iter().enumerate() {
                if k % SEGMENT == 0 {
                    c.reset();
                }
                let sys = m.system(Frame::Rotating, w, true);
                let dense: Vec<C64> = numerics::state_space(&sys).unwrap().into_iter().map(|p| p.s).collect();
                let what = format!("N={planets} damped={damped} speed {k}");
                same_set(&dense, &values[k], 1e-9, &what);
                let (poles, _) = c.step(w, Wanted::All).unwrap();
                same_set(&dense, &poles.iter().map(|p| p.s).collect::<Vec<_>>(), 1e-9, &what);
                for p in poles.iter().step_by(3) {
                    assert_eigenvector(&sys, p, &what);
                }
            }
        }
    }

    #[test]
    fn a_sweep_over_several_segments_is_the_same_on_one_thread_and_on_two() {
        let m = build(&gear(5, true));
        let speeds: Vec<f64> = (0..3 * SEGMENT + 7).map(|i| 10.0 * i as f64).collect();
        let on = |threads: usize| {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().unwrap();
            pool.install(|| crate::model::modes::sweep(&m, Frame::Rotating, &speeds, true, 10.0, &|| {}).unwrap())
        };
        let (a, b) = (on(1), on(2));
        for (x, y) in a.iter().zip(&b) {
            for (p, q) in x.iter().zip(y) {
                assert_eq!(p.pole, q.pole);
                assert_eq!(p.kind, q.kind);
            }
        }
    }

    #[test]
    fn the_complex_basis_halves_the_translational_block_and_solves_each_mirror_pair_once() {
        let m = build(&gear(6, false));
        let b = m.cyclic.as_ref().unwrap();
        let mut sizes = b.sizes();
        sizes.sort();
        // k = 0 (central u + planets' k = 0), k = ±1 (central x ± iy + planets' ±1), k = ±2, k = 3.
        assert_eq!(sizes, vec![3, 3, 3, 6, 6, 6]);
        let solved = (0..b.blocks.len()).filter(|&i| b.solved(i, true)).count();
        assert_eq!(solved, 4);
        // With hysteretic damping the mirror blocks are not conjugates: all are solved.
        let h = build(&gear(6, true));
        let hb = h.cyclic.as_ref().unwrap();
        assert!(hb.has_kh());
        assert_eq!((0..hb.blocks.len()).filter(|&i| hb.solved(i, false)).count(), hb.blocks.len());
    }

    #[test]
    fn a_campbell_sweep_labels_its_branches_the_same_with_and_without_the_blocks() {
        let fast = build(&gear(4, false));
        let mut dense = fast.clone();
        dense.cyclic = None;
        let speeds: Vec<f64> = (0..=20).map(|i| 500.0 * i as f64).collect();
        let a = crate::model::modes::sweep(&fast, Frame::Rotating, &speeds, true, 100.0, &|| {}).unwrap();
        let b = crate::model::modes::sweep(&dense, Frame::Rotating, &speeds, true, 100.0, &|| {}).unwrap();
        for (k, (x, y)) in a.iter().zip(&b).enumerate() {
            for (j, (p, q)) in x.iter().zip(y).enumerate() {
                let tol = 1e-8 * p.frequency_hz.max(1.0);
                assert!(
                    (p.frequency_hz - q.frequency_hz).abs() <= tol,
                    "{} rpm branch {j}: {} vs {}",
                    speeds[k],
                    p.frequency_hz,
                    q.frequency_hz
                );
            }
        }
    }

    #[test]
    fn unequal_spacing_is_not_cyclic_and_a_broken_symmetry_falls_back() {
        let mut g = gear(3, false);
        g.planets = crate::model::Planets::Angles(vec![0.0, 100.0, 240.0]);
        assert!(build(&g).cyclic.is_none());
        let m = build(&gear(3, false));
        let mut sys = m.system(Frame::Fixed, 0.0, true);
        let p1 = m.index(BodyId::Planet(1), Dir::X).unwrap();
        sys.k[(p1, p1)] *= 1.5; // one planet stiffer than the others: not cyclic any more
        let b = m.cyclic.as_ref().unwrap();
        assert!(b.eigenvalues(&sys).is_none());
        let dense = sorted(numerics::state_space_eigenvalues(&sys).unwrap());
        let via = sorted(eigenvalues(&m, &sys).unwrap());
        assert_eq!(dense, via);
    }
}
