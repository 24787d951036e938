//! The modal assurance criterion, the modal phase collinearity and the pairing of modes: one MAC (of two
//! shapes, or a matrix of them, optionally weighted), the MPC of a shape, the greedy pairing of mode
//! tracking, and the optimal (Hungarian) pairing of identified with model modes by MAC.

use super::C64;

/// The inner product Σ conj(xᵢ)·yᵢ·wᵢ (wᵢ = 1 without weights).
fn dot(x: &[C64], y: &[C64], w: Option<&[f64]>) -> C64 {
    match w {
        None => x.iter().zip(y).map(|(p, q)| p.conj() * q).sum(),
        Some(w) => x.iter().zip(y).zip(w).map(|((p, q), w)| p.conj() * q * *w).sum(),
    }
}

/// |aᴴb|² / (‖a‖²‖b‖²) from its parts; 0 where a norm is at or below `floor` (a shape with no component).
fn from_parts(ab: C64, na: f64, nb: f64, floor: f64) -> f64 {
    if na <= floor || nb <= floor {
        0.0
    } else {
        ab.norm_sqr() / (na * nb)
    }
}

/// Modal assurance criterion of two (complex) shapes: |aᴴb|² / (|a|²|b|²), 1 for the same shape, 0 where
/// either is zero.
pub fn mac(a: &[C64], b: &[C64]) -> f64 {
    // One pass (mode tracking calls this for every pair at every speed); the norms are the real parts
    // [`dot`] gives, bit for bit.
    let (mut ab, mut aa, mut bb) = (C64::new(0.0, 0.0), 0.0, 0.0);
    for (x, y) in a.iter().zip(b) {
        ab += x.conj() * y;
        aa += x.norm_sqr();
        bb += y.norm_sqr();
    }
    from_parts(ab, aa, bb, 0.0)
}

/// MAC_ij of the shapes `a[i]` and `b[j]` (each at the same coordinates) with weights `w` (`None`: all 1);
/// 0 where a shape's norm is below 1e-24 of the largest norm of the set (no component at the coordinates).
pub fn mac_matrix<A: AsRef<[C64]>, B: AsRef<[C64]>>(a: &[A], b: &[B], w: Option<&[f64]>) -> Vec<Vec<f64>> {
    let norms = |v: &[&[C64]]| v.iter().map(|x| dot(x, x, w).re).collect::<Vec<f64>>();
    let a: Vec<&[C64]> = a.iter().map(|x| x.as_ref()).collect();
    let b: Vec<&[C64]> = b.iter().map(|x| x.as_ref()).collect();
    let (na, nb) = (norms(&a), norms(&b));
    let floor = 1e-24 * na.iter().chain(&nb).copied().fold(0.0, f64::max);
    a.iter()
        .zip(&na)
        .map(|(x, &nx)| b.iter().zip(&nb).map(|(y, &ny)| from_parts(dot(x, y, w), nx, ny, floor)).collect())
        .collect()
}

/// Pairs each of `a` items with one of `b` items greedily by descending `score(i, j)` (ties by i, then j):
/// the pairing rule of mode tracking from one speed to the next and of open/closed-loop pole matching,
/// where each step is small and the best local match is the right one. Returns (i, j) in the order taken,
/// at most min(a, b) pairs.
pub fn greedy_pairs(a: usize, b: usize, score: impl Fn(usize, usize) -> f64) -> Vec<(usize, usize)> {
    let mut pairs = Vec::with_capacity(a * b);
    for i in 0..a {
        for j in 0..b {
            pairs.push((score(i, j), i, j));
        }
    }
    pairs.sort_by(|x, y| y.0.total_cmp(&x.0).then(x.1.cmp(&y.1)).then(x.2.cmp(&y.2)));
    let (mut taken_i, mut taken_j) = (vec![false; a], vec![false; b]);
    let mut out = Vec::with_capacity(a.min(b));
    for (_, i, j) in pairs {
        if out.len() == a.min(b) {
            break;
        }
        if !taken_i[i] && !taken_j[j] {
            taken_i[i] = true;
            taken_j[j] = true;
            out.push((i, j));
        }
    }
    out
}

/// The assignment of rows to columns that maximises the total of `weight` (a rectangular matrix, rows ×
/// columns), each row and each column used at most once: the Hungarian algorithm (Kuhn–Munkres, in the
/// shortest-augmenting-path form of Jonker & Volgenant), O(n²m). Returns, per row, its column (`None` where
/// there are more rows than columns and the row is left out).
pub fn max_weight_assignment(weight: &[Vec<f64>]) -> Vec<Option<usize>> {
    let rows = weight.len();
    let cols = weight.first().map_or(0, |r| r.len());
    if rows == 0 || cols == 0 {
        return vec![None; rows];
    }
    // Square it with zero-weight dummies, and minimise the cost −weight.
    let n = rows.max(cols);
    let cost = |i: usize, j: usize| if i < rows && j < cols { -weight[i][j] } else { 0.0 };
    // 1-based potentials u (rows), v (columns); p[j]: the row assigned to column j (0: none).
    let (mut u, mut v) = (vec![0.0; n + 1], vec![0.0; n + 1]);
    let mut p = vec![0usize; n + 1];
    let mut way = vec![0usize; n + 1];
    for i in 1..=n {
        p[0] = i;
        let mut j0 = 0;
        let mut minv = vec![f64::INFINITY; n + 1];
        let mut used = vec![false; n + 1];
        loop {
            used[j0] = true;
            let i0 = p[j0];
            let (mut delta, mut j1) = (f64::INFINITY, 0);
            for j in 1..=n {
                if !used[j] {
                    let cur = cost(i0 - 1, j - 1) - u[i0] - v[j];
                    if cur < minv[j] {
                        minv[j] = cur;
                        way[j] = j0;
                    }
                    if minv[j] < delta {
                        delta = minv[j];
                        j1 = j;
                    }
                }
            }
            for j in 0..=n {
                if used[j] {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
            if p[j0] == 0 {
                break;
            }
        }
        loop {
            let j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
            if j0 == 0 {
                break;
            }
        }
    }
    let mut out = vec![None; rows];
    for j in 1..=n {
        if p[j] != 0 && p[j] <= rows && j <= cols {
            out[p[j] - 1] = Some(j - 1);
        }
    }
    out
}

/// Pairs rows with columns of a MAC matrix, each once, where the MAC is at or above `threshold` and
/// `allowed(row, column)`: the pairing with the largest total MAC over such pairs (the global optimum,
/// [`max_weight_assignment`]; a greedy pairing can take a pair that forces two poor ones). Returns (row,
/// column, MAC) by row.
pub fn pair_by_mac(
    mac: &[Vec<f64>],
    threshold: f64,
    allowed: impl Fn(usize, usize) -> bool,
) -> Vec<(usize, usize, f64)> {
    let eligible = |i: usize, j: usize, v: f64| v.is_finite() && v >= threshold && allowed(i, j);
    // A pair that may not be taken weighs nothing, so it never displaces one that may.
    let weight: Vec<Vec<f64>> = mac
        .iter()
        .enumerate()
        .map(|(i, row)| row.iter().enumerate().map(|(j, &v)| if eligible(i, j, v) { v } else { 0.0 }).collect())
        .collect();
    max_weight_assignment(&weight)
        .into_iter()
        .enumerate()
        .filter_map(|(i, j)| j.map(|j| (i, j, mac[i][j])))
        .filter(|&(i, j, v)| eligible(i, j, v) && v > 0.0)
        .collect()
}

/// Modal phase collinearity of a complex shape (Pappa et al.): 1 for a real (normal) mode.
pub fn mpc(v: &[C64]) -> f64 {
    let (sxx, syy, sxy) =
        v.iter().fold((0.0, 0.0, 0.0), |a, z| (a.0 + z.re * z.re, a.1 + z.im * z.im, a.2 + z.re * z.im));
    // The eigenvalues of the 2×2 covariance [[sxx, sxy], [sxy, syy]] give the collinearity directly.
    let tr = sxx + syy;
    let det = sxx * syy - sxy * sxy;
    let disc = (tr * tr / 4.0 - det).max(0.0).sqrt();
    let (a, b) = (tr / 2.0 + disc, tr / 2.0 - disc);
    if a <= 0.0 {
        1.0
    } else {
        ((a - b) / (a + b)).powi(2)
    }
}

/// Mean phase deviation of a complex shape, degrees (Reynders, Houbrechts & De Roeck 2012): the mean
/// angle, weighted by each component's magnitude, between the components and the straight line through
/// the origin that fits them best (the principal direction of their real and imaginary parts); 0 for a
/// real (normal) mode, up to 90° for a fully complex one.
pub fn mpd_deg(v: &[C64]) -> f64 {
    let (sxx, syy, sxy) =
        v.iter().fold((0.0, 0.0, 0.0), |a, z| (a.0 + z.re * z.re, a.1 + z.im * z.im, a.2 + z.re * z.im));
    // The principal direction: the eigenvector of the largest eigenvalue of [[sxx, sxy], [sxy, syy]].
    let theta = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let (d1, d0) = theta.sin_cos();
    let (mut num, mut den) = (0.0, 0.0);
    for z in v {
        let r = z.norm();
        if r > 0.0 {
            num += r * ((z.re * d0 + z.im * d1).abs() / r).min(1.0).acos();
            den += r;
        }
    }
    if den > 0.0 {
        (num / den).to_degrees()
    } else {
        0.0
    }
}

/// Coordinate modal assurance criterion (Lieven & Ewins 1988) of paired shapes (`a[r]` with `b[r]`, each
/// at the same coordinates): at coordinate i, (Σ_r |a_ir·conj(b_ir)|)² / (Σ_r |a_ir|² · Σ_r |b_ir|²), every
/// shape first scaled to unit norm so that each pair counts alike. 1 where the pairs agree at the
/// coordinate, towards 0 where they disagree; 0 where a side has no component there.
pub fn comac(a: &[Vec<C64>], b: &[Vec<C64>]) -> Vec<f64> {
    let n = a.iter().chain(b).map(Vec::len).min().unwrap_or(0);
    let unit = |v: &[C64]| {
        let s = v.iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt();
        v.iter().map(|z| if s > 0.0 { z / s } else { *z }).collect::<Vec<C64>>()
    };
    let (a, b): (Vec<Vec<C64>>, Vec<Vec<C64>>) =
        (a.iter().map(|v| unit(v)).collect(), b.iter().map(|v| unit(v)).collect());
    (0..n)
        .map(|i| {
            let cross: f64 = a.iter().zip(&b).map(|(x, y)| (x[i] * y[i].conj()).norm()).sum();
            let (sa, sb): (f64, f64) =
                (a.iter().map(|x| x[i].norm_sqr()).sum(), b.iter().map(|y| y[i].norm_sqr()).sum());
            if sa > 0.0 && sb > 0.0 {
                cross * cross / (sa * sb)
            } else {
                0.0
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mpd_is_zero_for_real_shapes_and_the_spread_of_the_phases_otherwise() {
        let real = [C64::new(1.0, 0.0), C64::new(-0.5, 0.0)];
        assert!(mpd_deg(&real).abs() < 1e-12);
        // Turned as a whole: still a straight line.
        let turned: Vec<C64> = real.iter().map(|z| z * C64::from_polar(1.0, 0.7)).collect();
        assert!(mpd_deg(&turned).abs() < 1e-6);
        // Two equal components at ±10°: the line is the real axis, each 10° off it.
        let spread = [C64::from_polar(1.0, 10f64.to_radians()), C64::from_polar(1.0, -10f64.to_radians())];
        assert!((mpd_deg(&spread) - 10.0).abs() < 1e-9);
        // Weighted by magnitude: 0° with weight 3 and 90° with weight 1 around the real axis: 22.5°.
        let weighted = [C64::new(3.0, 0.0), C64::new(0.0, 1.0)];
        assert!((mpd_deg(&weighted) - 22.5).abs() < 1e-9);
    }

    #[test]
    fn comac_is_one_where_pairs_agree_and_falls_where_one_side_differs() {
        let a = vec![vec![C64::new(1.0, 0.0), C64::new(1.0, 0.0)], vec![C64::new(1.0, 0.0), C64::new(-1.0, 0.0)]];
        assert!(comac(&a, &a).iter().all(|v| (v - 1.0).abs() < 1e-12));
        // The second shape's second component is missing in b: by hand, with unit norms 1/√2 and b's
        // second shape (1, 0): cross = 1/2 + 0 at coordinate 2, Σ|a|² = 1, Σ|b|² = 1/2 → 0.5; coordinate 1:
        // cross = 1/2 + 1/√2, Σ|a|² = 1, Σ|b|² = 1/2 + 1 → (1/2 + 1/√2)² / 1.5.
        let b = vec![a[0].clone(), vec![C64::new(1.0, 0.0), C64::new(0.0, 0.0)]];
        let c = comac(&a, &b);
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!((c[0] - (0.5 + h).powi(2) / 1.5).abs() < 1e-12, "{c:?}");
        assert!((c[1] - 0.5).abs() < 1e-12, "{c:?}");
    }

    /// The best total by trying every assignment (rows ≤ columns here).
    fn brute_force(w: &[Vec<f64>]) -> f64 {
        fn go(w: &[Vec<f64>], i: usize, used: &mut Vec<bool>) -> f64 {
            if i == w.len() {
                return 0.0;
            }
            // Row i may also stay unassigned.
            let mut best = go(w, i + 1, used);
            for j in 0..w[i].len() {
                if !used[j] {
                    used[j] = true;
                    best = best.max(w[i][j] + go(w, i + 1, used));
                    used[j] = false;
                }
            }
            best
        }
        go(w, 0, &mut vec![false; w.first().map_or(0, |r| r.len())])
    }

    #[test]
    fn the_assignment_is_the_optimum_of_every_assignment() {
        // Random non-negative matrices from 1×1 to 6×7 and 7×5, against trying every assignment.
        let mut state = 0x9e37_79b9_7f4a_7c15u64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        for (rows, cols) in [(1, 1), (2, 3), (3, 3), (4, 6), (6, 7), (5, 5), (7, 5), (3, 1)] {
            for _ in 0..40 {
                let w: Vec<Vec<f64>> = (0..rows).map(|_| (0..cols).map(|_| next()).collect()).collect();
                let a = max_weight_assignment(&w);
                let mut used = std::collections::BTreeSet::new();
                let total: f64 = a.iter().enumerate().filter_map(|(i, j)| j.map(|j| w[i][j])).sum();
                assert!(a.iter().flatten().all(|j| used.insert(*j)), "a column used twice: {a:?}");
                let best = if rows <= cols {
                    brute_force(&w)
                } else {
                    let t: Vec<Vec<f64>> = (0..cols).map(|j| (0..rows).map(|i| w[i][j]).collect()).collect();
                    brute_force(&t)
                };
                assert!((total - best).abs() < 1e-12, "{rows}×{cols}: {total} against the optimum {best}");
            }
        }
    }

    #[test]
    fn mac_pairing_is_global_where_greedy_is_not() {
        // Greedy takes (0, 0) at 0.95 and is left with (1, 1) at 0.1 (below the threshold): one pair. The
        // optimum pairs (0, 1) and (1, 0) for 0.9 + 0.9.
        let mac = vec![vec![0.95, 0.9], vec![0.9, 0.1]];
        assert_eq!(pair_by_mac(&mac, 0.5, |_, _| true), vec![(0, 1, 0.9), (1, 0, 0.9)]);
        // The threshold and the allowed pairs are kept.
        let mac = vec![vec![0.9, 0.2], vec![0.95, 0.97]];
        assert_eq!(pair_by_mac(&mac, 0.8, |_, _| true), vec![(0, 0, 0.9), (1, 1, 0.97)]);
        assert_eq!(pair_by_mac(&mac, 0.8, |i, j| i != 1 || j != 1), vec![(1, 0, 0.95)]);
        assert!(pair_by_mac(&mac, 0.99, |_, _| true).is_empty());
        assert!(pair_by_mac(&[], 0.5, |_, _| true).is_empty());
    }

    #[test]
    fn mac_of_shapes_and_the_matrix_agree() {
        let a = vec![C64::new(1.0, 0.5), C64::new(-0.3, 0.0), C64::new(0.2, -0.1)];
        let b = vec![C64::new(0.9, 0.4), C64::new(-0.2, 0.1), C64::new(0.0, 0.3)];
        let m = mac_matrix(&[a.clone(), b.clone()], &[a.clone(), b.clone()], None);
        assert_eq!(m[0][1], mac(&a, &b));
        assert!((m[0][0] - 1.0).abs() < 1e-15 && (m[1][1] - 1.0).abs() < 1e-15);
        // Scaling a shape by a complex number does not change its MAC.
        let s: Vec<C64> = a.iter().map(|x| x * C64::new(-2.0, 3.0)).collect();
        assert!((mac(&s, &b) - mac(&a, &b)).abs() < 1e-14);
        assert_eq!(mac(&a, &[C64::new(0.0, 0.0); 3]), 0.0);
        // Weights: a weight of 0 on a coordinate leaves it out.
        let w = [1.0, 0.0, 1.0];
        let cut = |v: &[C64]| vec![v[0], v[2]];
        let mw = mac_matrix(std::slice::from_ref(&a), std::slice::from_ref(&b), Some(&w));
        assert!((mw[0][0] - mac(&cut(&a), &cut(&b))).abs() < 1e-15);
    }
}
