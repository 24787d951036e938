//! UFF dataset 55: modes at nodes (normal or complex), read as test software exports them and written for
//! it to animate.

use super::write::e;
use super::{bad55, datasets, text};
use crate::error::Result;
use crate::numerics::C64;
use crate::recording::uff::numbers;
use crate::recording::uff::write_header;
use std::fmt::Write;
use std::path::Path;

/// One mode for dataset 55 (data at nodes): its number, frequency, damping ratio, pole (for a complex
/// mode) and the six components of each node.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// Mode number.
    pub number: usize,
    /// Undamped natural frequency, Hz: record 8's frequency of a normal mode, |λ|/2π of a complex one.
    pub frequency_hz: f64,
    /// Viscous damping ratio.
    pub damping_ratio: f64,
    /// The pole s (complex modes), 1/s and rad/s.
    pub pole: Option<C64>,
    /// Node number and its x, y, z, rx, ry, rz components.
    pub nodes: Vec<(i64, [C64; 6])>,
}

/// Reads every dataset 55 (data at nodes) of a UFF file that holds modes — normal modes (analysis type 2:
/// record 8 frequency, modal mass, viscous and hysteretic damping ratios) or complex eigenvalue modes (3:
/// record 8 the pole's real and imaginary parts) — with their node values (3 or 6 per node, real or complex);
/// other datasets are skipped. Modes come in file order.
pub fn read_modes(path: &Path, b: &[u8]) -> Result<Vec<Mode>> {
    let text = text(b).ok_or_else(|| bad55(path, 1, "this is not a text (UFF) file: it holds control bytes"))?;
    let lines: Vec<&str> = text.lines().map(|l| l.trim_end_matches('\r')).collect();
    let mut out = Vec::new();
    for (kind, a, end) in datasets(path, &lines, false, |p, l, m| bad55(p, l, m))? {
        if kind == "55" {
            out.push(read55(path, &lines, a, end)?);
        }
    }
    if out.is_empty() {
        return Err(bad55(path, 1, "the file holds no modes (UFF dataset 55, normal or complex eigenvalue modes)"));
    }
    Ok(out)
}

/// One dataset 55 of modes: `lines[a..b]`.
fn read55(path: &Path, lines: &[&str], a: usize, b: usize) -> Result<Mode> {
    if b < a + 8 {
        return Err(bad55(path, b + 1, "a dataset 55 needs 8 header records"));
    }
    let nums = |k: usize| numbers(lines[k]).map_err(|m| bad55(path, k + 1, m));
    let r6 = nums(a + 5)?;
    if r6.len() < 6 {
        return Err(bad55(path, a + 6, "record 6 needs model type, analysis type, data characteristic, specific data type, data type and values per node"));
    }
    let (analysis, data_type, per_node) = (r6[1] as i64, r6[4] as i64, r6[5] as usize);
    if !(analysis == 2 || analysis == 3) {
        return Err(bad55(
            path,
            a + 6,
            format!("analysis type {analysis}; normal modes (2) and complex eigenvalue modes (3) are read"),
        ));
    }
    let complex = match data_type {
        2 | 4 => false,
        5 | 6 => true,
        _ => return Err(bad55(path, a + 6, format!("data type {data_type}; 2, 4 (real) or 5, 6 (complex)"))),
    };
    if !(per_node == 3 || per_node == 6) {
        return Err(bad55(path, a + 6, format!("{per_node} values a node; 3 or 6 are read")));
    }
    let r7 = nums(a + 6)?;
    let number = r7.get(3).copied().unwrap_or(0.0) as usize;
    let r8 = nums(a + 7)?;
    let (frequency_hz, damping_ratio, pole) = if analysis == 2 {
        let f = *r8.first().ok_or_else(|| bad55(path, a + 8, "record 8 has no frequency"))?;
        (f, r8.get(2).copied().unwrap_or(0.0), None)
    } else {
        let (re, im) = (r8.first().copied().unwrap_or(0.0), r8.get(1).copied().unwrap_or(0.0));
        let p = C64::new(re, im);
        // The undamped natural frequency |λ|/2π (what the model's undamped modes are compared with; the
        // damped one is Im λ/2π) and ζ = −Re λ/|λ|.
        let wn = p.norm();
        (wn / std::f64::consts::TAU, if wn > 0.0 { -re / wn } else { 0.0 }, Some(p))
    };
    if !(frequency_hz.is_finite() && frequency_hz >= 0.0) {
        return Err(bad55(path, a + 8, format!("mode {number} has the frequency {frequency_hz}")));
    }
    let mut nodes = Vec::new();
    let mut k = a + 8;
    let want = per_node * if complex { 2 } else { 1 };
    while k < b {
        let node = nums(k)?;
        let Some(&n) = node.first() else {
            k += 1;
            continue;
        };
        let mut vals = Vec::new();
        k += 1;
        while vals.len() < want && k < b {
            vals.extend(nums(k)?);
            k += 1;
        }
        if vals.len() != want {
            return Err(bad55(
                path,
                k,
                format!("node {n} of mode {number} has {} values where {want} are announced", vals.len()),
            ));
        }
        let mut v = [C64::new(0.0, 0.0); 6];
        for (j, c) in v.iter_mut().take(per_node).enumerate() {
            *c = if complex { C64::new(vals[2 * j], vals[2 * j + 1]) } else { C64::new(vals[j], 0.0) };
        }
        nodes.push((n as i64, v));
    }
    Ok(Mode { number, frequency_hz, damping_ratio, pole, nodes })
}

/// Writes modes as datasets 55: normal modes (analysis type 2, real) or, where a mode has a pole and a
/// complex shape, complex eigenvalue modes (analysis type 3), in E13.5 as the format says: 3 translations
/// a node (data characteristic 2, one line a node, what every reader takes) where no node of any mode
/// rotates, else 6 (characteristic 3: translations and rotations). `geometry` (datasets 2420, 2411, 82 of
/// [`super::geometry::write_geometry`]) goes between the header and the modes.
pub fn write55(title: &str, geometry: &str, modes: &[Mode]) -> String {
    let mut s = write_header(title);
    s.push_str(geometry);
    let per =
        if modes.iter().all(|m| m.nodes.iter().all(|(_, v)| v[3..].iter().all(|c| c.norm() == 0.0))) { 3 } else { 6 };
    for m in modes {
        let complex = m.pole.is_some();
        let _ = writeln!(s, "{:>6}\n{:>6}", -1, 55);
        let _ = writeln!(s, "{}", title.chars().take(80).collect::<String>());
        let _ = writeln!(s, "mode {} at {} Hz", m.number, m.frequency_hz);
        for _ in 0..3 {
            let _ = writeln!(s, "NONE");
        }
        // Record 6: model type 1 (structural), analysis type, data characteristic (2: 3 DOF translation,
        // 3: 6 DOF translation and rotation), specific data type 8 (displacement), data type 2 (real) or 5
        // (complex), values a node.
        let _ = writeln!(
            s,
            "{:>10}{:>10}{:>10}{:>10}{:>10}{:>10}",
            1,
            if complex { 3 } else { 2 },
            if per == 3 { 2 } else { 3 },
            8,
            if complex { 5 } else { 2 },
            per
        );
        if let Some(p) = m.pole {
            let _ = writeln!(s, "{:>10}{:>10}{:>10}{:>10}", 2, 6, 1, m.number);
            let _ = writeln!(
                s,
                "{}{}{}{}{}{}",
                e(p.re, 13, 5),
                e(p.im, 13, 5),
                e(1.0, 13, 5),
                e(0.0, 13, 5),
                e(0.0, 13, 5),
                e(0.0, 13, 5)
            );
        } else {
            let _ = writeln!(s, "{:>10}{:>10}{:>10}{:>10}", 2, 4, 1, m.number);
            let _ = writeln!(
                s,
                "{}{}{}{}",
                e(m.frequency_hz, 13, 5),
                e(1.0, 13, 5),
                e(m.damping_ratio, 13, 5),
                e(0.0, 13, 5)
            );
        }
        for (node, v) in &m.nodes {
            let _ = writeln!(s, "{node:>10}");
            if complex {
                for half in v[..per].chunks(3) {
                    let line: String = half.iter().map(|c| format!("{}{}", e(c.re, 13, 5), e(c.im, 13, 5))).collect();
                    let _ = writeln!(s, "{line}");
                }
            } else {
                let line: String = v[..per].iter().map(|c| e(c.re, 13, 5)).collect();
                let _ = writeln!(s, "{line}");
            }
        }
        let _ = writeln!(s, "{:>6}", -1);
    }
    s
}
