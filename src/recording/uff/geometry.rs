//! UFF geometry of planar rigid bodies, for test software to animate modes on: dataset 2420 (the global
//! Cartesian coordinate system, label 1), 2411 (nodes in double precision, defined and displaced in it)
//! and 82 (trace lines), then the bodies' motions as nodal translations for dataset 55.
//!
//! Each body is a node at its centre and nodes on a circle of its radius (its rim). A body moving by x, y
//! and u (a displacement along its rim circle, u = r·θ) moves its rim node at angle φ by
//! (x − u·sin φ, y + u·cos φ): the file carries translations only (3 a node, what accelerometers measure and
//! what every reader takes, real or complex), and the rotation is seen in the rim's motion.

use super::write::e;
use crate::numerics::C64;
use std::fmt::Write;

/// The most rim nodes of one body (node numbers 1000·centre + 1 … 1000·centre + 999).
pub const MAX_RIM: usize = 999;

/// One rigid body in the plane z = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// Its centre node's number (1 … 999 999).
    pub node: i64,
    /// Its name (trace line's id).
    pub name: String,
    /// Its centre, metres.
    pub centre: [f64; 2],
    /// The radius of its rim circle, metres (u is the displacement along it).
    pub radius: f64,
    /// The angles of its rim nodes, radians from the global x axis.
    pub rim: Vec<f64>,
    /// Whether the trace line closes the rim (a gear's circle) or only joins the centre to each rim node
    /// (a carrier's arms to its pins).
    pub circle: bool,
}

impl Body {
    /// The number of rim node `k` (0-based).
    pub fn rim_node(&self, k: usize) -> i64 {
        self.node * 1000 + k as i64 + 1
    }

    fn rim_point(&self, k: usize) -> [f64; 2] {
        let (s, c) = self.rim[k].sin_cos();
        [self.centre[0] + self.radius * c, self.centre[1] + self.radius * s]
    }
}

/// A body's motion in the global axes: x, y and u (along its rim circle), each complex.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Motion {
    /// Global x displacement.
    pub x: C64,
    /// Global y displacement.
    pub y: C64,
    /// Displacement along the rim circle (counter-clockwise positive), u = r·θ.
    pub u: C64,
}

/// Datasets 2420, 2411 and 82 of the bodies.
pub fn write_geometry(s: &mut String, part: &str, bodies: &[Body]) {
    let d = |v: f64| e(v, 25, 16).replace('E', "D");
    let _ = writeln!(s, "{:>6}\n{:>6}", -1, 2420);
    let _ = writeln!(s, "{:>10}", 1);
    let _ = writeln!(s, "{}", part.chars().take(80).collect::<String>());
    let _ = writeln!(s, "{:>10}{:>10}{:>10}", 1, 0, 8);
    let _ = writeln!(s, "global Cartesian (x, y in the gear plane, z along the axis)");
    for row in [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]] {
        let _ = writeln!(s, "{}{}{}", d(row[0]), d(row[1]), d(row[2]));
    }
    let _ = writeln!(s, "{:>6}", -1);
    let _ = writeln!(s, "{:>6}\n{:>6}", -1, 2411);
    for (node, p) in nodes(bodies) {
        let _ = writeln!(s, "{node:>10}{:>10}{:>10}{:>10}", 1, 1, 8);
        let _ = writeln!(s, "{}{}{}", d(p[0]), d(p[1]), d(0.0));
    }
    let _ = writeln!(s, "{:>6}", -1);
    for (t, (b, path)) in bodies.iter().zip(trace_paths(bodies)).enumerate() {
        if path.is_empty() {
            continue;
        }
        let _ = writeln!(s, "{:>6}\n{:>6}", -1, 82);
        let _ = writeln!(s, "{:>10}{:>10}{:>10}", t + 1, path.len(), 8 + t % 8);
        let _ = writeln!(s, "{}", b.name.chars().take(80).collect::<String>());
        for chunk in path.chunks(8) {
            let line: String = chunk.iter().map(|n| format!("{n:>10}")).collect();
            let _ = writeln!(s, "{line}");
        }
        let _ = writeln!(s, "{:>6}", -1);
    }
}

/// Each body's trace line as dataset 82 gives it: node numbers, 0 lifting the pen. A gear: its rim circle
/// closed, then a spoke from the centre to its first rim node; a carrier: an arm from the centre to each pin.
pub fn trace_paths(bodies: &[Body]) -> Vec<Vec<i64>> {
    bodies
        .iter()
        .map(|b| {
            let mut path: Vec<i64> = Vec::new();
            if b.circle && !b.rim.is_empty() {
                path.extend((0..b.rim.len()).map(|k| b.rim_node(k)));
                path.push(b.rim_node(0));
                path.extend([0, b.node, b.rim_node(0)]);
            } else {
                for k in 0..b.rim.len() {
                    if k > 0 {
                        path.push(0);
                    }
                    path.extend([b.node, b.rim_node(k)]);
                }
            }
            path
        })
        .collect()
}

/// The trace lines as segments (pairs of node numbers), for formats without pen-up entries.
pub fn trace_segments(bodies: &[Body]) -> Vec<[i64; 2]> {
    trace_paths(bodies)
        .iter()
        .flat_map(|p| p.windows(2).filter(|w| w[0] != 0 && w[1] != 0).map(|w| [w[0], w[1]]).collect::<Vec<_>>())
        .collect()
}

/// Every node with its position: each body's centre, then its rim.
pub fn nodes(bodies: &[Body]) -> Vec<(i64, [f64; 2])> {
    let mut out = Vec::new();
    for b in bodies {
        out.push((b.node, b.centre));
        out.extend((0..b.rim.len()).map(|k| (b.rim_node(k), b.rim_point(k))));
    }
    out
}

/// The nodal translations (x, y, z) of the bodies moving by `motions` (one per body), in the order of
/// [`nodes`].
pub fn translations(bodies: &[Body], motions: &[Motion]) -> Vec<(i64, [C64; 3])> {
    let zero = C64::new(0.0, 0.0);
    let mut out = Vec::new();
    for (b, m) in bodies.iter().zip(motions) {
        out.push((b.node, [m.x, m.y, zero]));
        for (k, phi) in b.rim.iter().enumerate() {
            let (s, c) = phi.sin_cos();
            out.push((b.rim_node(k), [m.x - m.u * s, m.y + m.u * c, zero]));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wheel() -> Body {
        Body {
            node: 3,
            name: "sun".into(),
            centre: [0.0, 0.0],
            radius: 0.5,
            rim: vec![0.0, std::f64::consts::FRAC_PI_2],
            circle: true,
        }
    }

    #[test]
    fn a_turn_moves_the_rim_along_its_tangent() {
        let m = Motion { x: C64::new(1.0, 0.0), y: C64::new(0.0, 0.0), u: C64::new(0.25, 0.5) };
        let t = translations(&[wheel()], &[m]);
        assert_eq!(t[0].0, 3);
        assert_eq!(t[1].0, 3001);
        // Rim node at 0 rad moves along +y by u; the one at 90° along −x by u.
        assert_eq!(t[1].1[0], C64::new(1.0, 0.0));
        assert_eq!(t[1].1[1], C64::new(0.25, 0.5));
        assert!((t[2].1[0] - C64::new(0.75, -0.5)).norm() < 1e-15);
        assert!((t[2].1[1]).norm() < 1e-15);
    }

    #[test]
    fn the_trace_line_closes_the_circle_and_draws_a_spoke() {
        let mut s = String::new();
        write_geometry(&mut s, "gear", &[wheel()]);
        assert!(s.contains("  2411\n"), "{s}");
        // Rim 1, rim 2, back to rim 1, pen up, centre to rim 1: six entries.
        assert!(s.contains("    -1\n    82\n         1         6         8\nsun\n      3001      3002      3001         0         3      3001\n"), "{s}");
        assert!(s.contains("      3001         1         1         8\n   5.0000000000000000D-01   0.0000000000000000D+00   0.0000000000000000D+00\n"), "{s}");
    }
}
