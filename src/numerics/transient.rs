//! Time response of a linear model by modal superposition, exact for a force that is linear between
//! samples (first-order hold): with the state-space modes of [`super::ModalReceptance`], each modal
//! coordinate obeys η̇_r = λ_r·η_r + u_r(t), u = V⁻¹B·f, and over a step h with u linear from u_k to u_{k+1}
//! η_{k+1} = e^{λh}·η_k + u_k·(e^{λh} − 1)/λ + (u_{k+1} − u_k)·(e^{λh} − 1 − λh)/(λ²h).
//! The displacements are q = V_q·η and the velocities q̇ = V_q·Λ·η (V_q·V⁻¹B = 0: the force acts on the
//! accelerations only).

use super::{ModalReceptance, C64};

/// Receives the displacements and velocities of every coordinate at a sample.
pub type Output<'a> = dyn FnMut(usize, &[f64], &[f64]) + 'a;

/// The factors (e^{λh}, (e^{λh} − 1)/λ, (e^{λh} − 1 − λh)/(λ²h)) of one step, by series where λh is small.
fn step_factors(l: C64, h: f64) -> (C64, C64, C64) {
    let z = l * h;
    let d = z.exp();
    if z.norm() < 1e-3 {
        let a1 = h * (1.0 + z / 2.0 + z * z / 6.0 + z * z * z / 24.0);
        let a2 = h * (0.5 + z / 6.0 + z * z / 24.0 + z * z * z / 120.0);
        (d, a1, a2)
    } else {
        (d, (d - 1.0) / l, (d - 1.0 - z) / (l * z))
    }
}

impl ModalReceptance {
    /// Steps the response from rest over `steps` samples `h` apart: `force(k, f)` writes the force at
    /// sample k on the decomposition's inputs into `f`; `out(k, q, q̇)` receives the displacements and
    /// velocities of every coordinate at sample k.
    pub fn respond(&self, h: f64, steps: usize, force: &mut dyn FnMut(usize, &mut [f64]), out: &mut Output) {
        let (n, nm, ni) = (self.right.nrows(), self.poles.len(), self.left.ncols());
        let factors: Vec<(C64, C64, C64)> = self.poles.iter().map(|&l| step_factors(l, h)).collect();
        let mut eta = vec![C64::new(0.0, 0.0); nm];
        let mut f = vec![0.0; ni];
        let modal = |f: &[f64], u: &mut [C64]| {
            for (r, ur) in u.iter_mut().enumerate() {
                *ur = (0..ni).fold(C64::new(0.0, 0.0), |a, j| a + self.left[(r, j)] * f[j]);
            }
        };
        let mut u = vec![C64::new(0.0, 0.0); nm];
        let mut u_next = vec![C64::new(0.0, 0.0); nm];
        force(0, &mut f);
        modal(&f, &mut u);
        let (mut q, mut qd) = (vec![0.0; n], vec![0.0; n]);
        for k in 0..steps {
            for i in 0..n {
                let (mut a, mut b) = (C64::new(0.0, 0.0), C64::new(0.0, 0.0));
                for (r, (e, p)) in eta.iter().zip(&self.poles).enumerate() {
                    let v = self.right[(i, r)] * e;
                    a += v;
                    b += v * p;
                }
                q[i] = a.re;
                qd[i] = b.re;
            }
            out(k, &q, &qd);
            if k + 1 == steps {
                break;
            }
            force(k + 1, &mut f);
            modal(&f, &mut u_next);
            for (r, e) in eta.iter_mut().enumerate() {
                let (d, a1, a2) = factors[r];
                *e = d * *e + u[r] * a1 + (u_next[r] - u[r]) * a2;
            }
            std::mem::swap(&mut u, &mut u_next);
        }
    }

    /// The slowest decay rate min |Re λ| of the modes, 1/s (0 when some mode does not decay).
    pub fn slowest_decay(&self) -> f64 {
        self.poles.iter().map(|p| (-p.re).max(0.0)).fold(f64::INFINITY, f64::min)
    }
}

#[cfg(test)]
mod tests {
    use super::super::{Mat, SecondOrder};
    use super::*;

    /// A damped oscillator under a ramp force f = a·t against its closed-form response from rest.
    #[test]
    fn a_ramp_force_gives_the_closed_form_response() {
        let (m, c, k) = (2.0, 3.0, 800.0);
        let sys = SecondOrder {
            m: Mat::from_fn(1, 1, |_, _| m),
            c: Mat::from_fn(1, 1, |_, _| c),
            k: Mat::from_fn(1, 1, |_, _| k),
            kh: None,
        };
        let modal = ModalReceptance::new(&sys, &[0]).unwrap().unwrap();
        let (a, h) = (5.0, 1e-3);
        let mut got = Vec::new();
        modal.respond(h, 2001, &mut |i, f| f[0] = a * i as f64 * h, &mut |_, q, _| got.push(q[0]));
        // x(t) = (a/k)·(t − c/k) + transient, from the particular solution and rest initial conditions.
        let (wn, z) = ((k / m).sqrt(), c / (2.0 * (k * m).sqrt()));
        let wd = wn * (1.0 - z * z).sqrt();
        let (x0, v0) = (a * c / (k * k), -a / k);
        for (i, x) in got.iter().enumerate() {
            let t = i as f64 * h;
            let e = (-z * wn * t).exp();
            let tr = e * (x0 * (wd * t).cos() + (v0 + z * wn * x0) / wd * (wd * t).sin());
            let want = a / k * (t - c / k) + tr;
            assert!((x - want).abs() < 1e-12, "{t}: {x} against {want}");
        }
        assert!((modal.slowest_decay() - z * wn).abs() < 1e-9);
    }
}
