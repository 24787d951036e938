//! Dormand–Prince 5(4) with error control (the method of MATLAB's ode45, which the thesis used), first
//! same as last, landing exactly on the requested output times.

use crate::error::{Error, Result};

/// The right-hand side f(t, y, dy) of y' = f(t, y), writing the derivative into `dy`.
pub type Rhs<'a> = dyn FnMut(f64, &[f64], &mut [f64]) + 'a;

/// Tolerances and limits of [`integrate`].
#[derive(Debug, Clone, Copy)]
pub struct Tolerances {
    /// Relative tolerance.
    pub rtol: f64,
    /// Absolute tolerance (per component).
    pub atol: f64,
    /// Largest number of steps, attempted ones included.
    pub max_steps: usize,
}

const C: [f64; 7] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [19372.0 / 6561.0, -25360.0 / 2187.0, 64448.0 / 6561.0, -212.0 / 729.0, 0.0, 0.0],
    [9017.0 / 3168.0, -355.0 / 33.0, 46732.0 / 5247.0, 49.0 / 176.0, -5103.0 / 18656.0, 0.0],
    [35.0 / 384.0, 0.0, 500.0 / 1113.0, 125.0 / 192.0, -2187.0 / 6784.0, 11.0 / 84.0],
];
/// 5th-order weights minus 4th-order weights: the embedded error estimate.
const E: [f64; 7] =
    [71.0 / 57600.0, 0.0, -71.0 / 16695.0, 71.0 / 1920.0, -17253.0 / 339200.0, 22.0 / 525.0, -1.0 / 40.0];

/// Integrates y' = f(t, y) from `t0`, `y0` and returns y at each of `times` (ascending, ≥ t0).
/// `f(t, y, dy)` writes the derivative into `dy`.
pub fn integrate(f: &mut Rhs, t0: f64, y0: &[f64], times: &[f64], tol: Tolerances) -> Result<Vec<Vec<f64>>> {
    integrate_with(f, t0, y0, times, tol, &|| {})
}

/// [`integrate`], calling `tick` after each output time (for a progress bar).
pub fn integrate_with(
    f: &mut Rhs,
    t0: f64,
    y0: &[f64],
    times: &[f64],
    tol: Tolerances,
    tick: &dyn Fn(),
) -> Result<Vec<Vec<f64>>> {
    let n = y0.len();
    let mut y = y0.to_vec();
    let mut t = t0;
    let mut k: Vec<Vec<f64>> = vec![vec![0.0; n]; 7];
    let mut tmp = vec![0.0; n];
    let mut ynew = vec![0.0; n];
    f(t, &y, &mut k[0]);
    let span = times.last().map_or(0.0, |&e| e - t0).max(1e-300);
    // Initial step from the derivative's scale (Hairer's simple guess).
    let d0 = rms(&y, &y, tol);
    let d1 = rms(&k[0], &y, tol);
    let mut h = if d0 < 1e-5 || d1 < 1e-5 { 1e-6 * span } else { 0.01 * d0 / d1 };
    h = h.min(span);
    let mut out = Vec::with_capacity(times.len());
    let mut steps = 0usize;
    for &target in times {
        if target < t {
            return Err(Error::Internal("output times must be ascending".into()));
        }
        while t < target {
            steps += 1;
            // A run may be stopped between steps (Ctrl-C from Python); every 256 steps is often enough.
            if steps.is_multiple_of(256) {
                crate::progress::check();
            }
            if steps > tol.max_steps {
                return Err(Error::not_converged("integrator", None, format!("the integrator needed more than {} steps (stopped at t = {t:.6} s); the problem may be too stiff for an explicit method", tol.max_steps)));
            }
            let last = target - t <= h * (1.0 + 1e-12);
            let hh = if last { target - t } else { h };
            for s in 1..7 {
                for i in 0..n {
                    let mut acc = 0.0;
                    for (j, kj) in k.iter().enumerate().take(s) {
                        acc += A[s][j] * kj[i];
                    }
                    tmp[i] = y[i] + hh * acc;
                }
                let (head, tail) = k.split_at_mut(s);
                let _ = head;
                f(t + C[s] * hh, &tmp, &mut tail[0]);
            }
            // The 7th stage is at y_new (FSAL): tmp holds y + h·Σ a7j kj = the 5th-order solution.
            ynew.copy_from_slice(&tmp);
            let mut err = 0.0;
            for i in 0..n {
                let mut e = 0.0;
                for (j, kj) in k.iter().enumerate() {
                    e += E[j] * kj[i];
                }
                let sc = tol.atol + tol.rtol * y[i].abs().max(ynew[i].abs());
                err += (hh * e / sc).powi(2);
            }
            let err = (err / n as f64).sqrt();
            if !err.is_finite() {
                return Err(Error::Diverged("the solution became non-finite".into()));
            }
            if err <= 1.0 {
                t = if last { target } else { t + hh };
                y.copy_from_slice(&ynew);
                let k7 = k[6].clone();
                k[0].copy_from_slice(&k7);
                let grow = if err == 0.0 { 5.0 } else { (0.9 * err.powf(-0.2)).clamp(0.2, 5.0) };
                if !last || grow < 1.0 {
                    h = hh * grow;
                }
            } else {
                h = hh * (0.9 * err.powf(-0.2)).clamp(0.1, 1.0);
            }
        }
        out.push(y.clone());
        tick();
    }
    Ok(out)
}

fn rms(v: &[f64], y: &[f64], tol: Tolerances) -> f64 {
    let s: f64 = v.iter().zip(y).map(|(a, b)| (a / (tol.atol + tol.rtol * b.abs())).powi(2)).sum();
    (s / v.len().max(1) as f64).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn damped_oscillator_under_harmonic_force_matches_the_closed_form() {
        // m x'' + c x' + k x = F sin(w t), x(0) = x'(0) = 0: exact solution = steady state + free decay.
        let (m, c, k, f0, w): (f64, f64, f64, f64, f64) = (2.0, 3.0, 8.0e4, 50.0, 150.0);
        let wn = (k / m).sqrt();
        let zeta = c / (2.0 * (k * m).sqrt());
        let wd = wn * (1.0 - zeta * zeta).sqrt();
        // Steady state x_p = A sin(wt) + B cos(wt).
        let det = (k - m * w * w).powi(2) + (c * w).powi(2);
        let (a, b) = (f0 * (k - m * w * w) / det, -f0 * c * w / det);
        // Homogeneous part cancels x_p(0) = B and x_p'(0) = A w.
        let c1 = -b;
        let c2 = (-a * w + zeta * wn * c1) / wd;
        let exact = |t: f64| {
            a * (w * t).sin() + b * (w * t).cos() + (-zeta * wn * t).exp() * (c1 * (wd * t).cos() + c2 * (wd * t).sin())
        };
        let times: Vec<f64> = (1..=400).map(|i| i as f64 * 0.0025).collect();
        let tol = Tolerances { rtol: 1e-9, atol: 1e-12, max_steps: 1_000_000 };
        let mut rhs = |t: f64, y: &[f64], dy: &mut [f64]| {
            dy[0] = y[1];
            dy[1] = (f0 * (w * t).sin() - c * y[1] - k * y[0]) / m;
        };
        let ys = integrate(&mut rhs, 0.0, &[0.0, 0.0], &times, tol).unwrap();
        let scale = (a * a + b * b).sqrt();
        for (t, y) in times.iter().zip(&ys) {
            assert!((y[0] - exact(*t)).abs() < 1e-7 * scale, "t = {t}: {} vs {}", y[0], exact(*t));
        }
    }

    #[test]
    fn exponential_decay_to_tolerance() {
        let tol = Tolerances { rtol: 1e-10, atol: 1e-14, max_steps: 100_000 };
        let ys = integrate(&mut |_, y, dy| dy[0] = -3.0 * y[0], 0.0, &[1.0], &[0.5, 2.0], tol).unwrap();
        assert!((ys[0][0] - (-1.5f64).exp()).abs() < 1e-9);
        assert!((ys[1][0] - (-6.0f64).exp()).abs() < 1e-11);
    }
}
