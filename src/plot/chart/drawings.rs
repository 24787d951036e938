//! The figures that are not x–y charts: mode-shape drawings of the gear and matrices of values (MAC).

use super::super::svg::{text_width, Anchor, Rgb, Stroke, Svg};
use super::super::{ModeShape, Shape};
use super::{sequential, INK, MUTED, PALETTE, TICK, W};

/// A mode-shape drawing: the undeformed gear in grey and the displaced one in colour, animated (SMIL, no
/// script) through one cycle of the mode; where animation does not run (print, static viewers) the
/// displaced shape is what shows.
pub(super) fn mode_shape(m: &ModeShape) -> String {
    let (w, h) = (320.0, 350.0);
    let mut svg = Svg::new(w, h, "mode-shape", &format!("{} {}", m.title, m.subtitle));
    svg.text((10.0, 21.0), &m.title, 15.0, Anchor::Start, INK, false);
    svg.text((10.0, 39.0), &m.subtitle, 12.0, Anchor::Start, MUTED, false);
    let side = (w - 12.0).min(h - 52.0);
    let (cx, cy) = (w / 2.0, 48.0 + side / 2.0);
    let s = side / 2.4;
    let at = |p: (f64, f64)| (cx + p.0 * s, cy - p.1 * s);
    let grey = Stroke::solid(Rgb(190, 190, 190), 1.0);
    svg.group("undeformed");
    for b in &m.bodies {
        match b.shape {
            Shape::Circle => svg.circle(at(b.centre), b.radius * s, Some(grey), None),
            Shape::Carrier => svg.polygon(&m.pins.iter().map(|&q| at(q)).collect::<Vec<_>>(), grey),
        }
    }
    svg.close();
    // One cycle in 12 steps: the displacement scaled by cos φ.
    let phases: Vec<f64> = (0..=12).map(|k| (std::f64::consts::TAU * k as f64 / 12.0).cos()).collect();
    for b in &m.bodies {
        let col = PALETTE[b.colour % PALETTE.len()];
        let c = at(b.centre);
        let (dx, dy) = (b.shift.0 * s, -b.shift.1 * s);
        let deg = -b.turn.to_degrees();
        let rot = |f: f64| {
            format!("{} {} {}", super::super::svg::n(deg * f), super::super::svg::n(c.0), super::super::svg::n(c.1))
        };
        svg.group_transform(
            "body",
            &format!("translate({} {}) rotate({})", super::super::svg::n(dx), super::super::svg::n(dy), rot(1.0)),
        );
        svg.animate(
            "translate",
            &phases
                .iter()
                .map(|f| format!("{} {}", super::super::svg::n(dx * f), super::super::svg::n(dy * f)))
                .collect::<Vec<_>>(),
            2.4,
            false,
        );
        svg.animate("rotate", &phases.iter().map(|f| rot(*f)).collect::<Vec<_>>(), 2.4, true);
        match b.shape {
            Shape::Circle => {
                svg.circle(c, b.radius * s, Some(Stroke::solid(col, 2.0)), None);
                // A radial tick shows the rotation.
                svg.line(c, (c.0 + b.radius * s, c.1), Stroke::solid(col, 2.0));
            }
            Shape::Carrier => {
                let pins: Vec<(f64, f64)> = m.pins.iter().map(|&q| at(q)).collect();
                for &q in &pins {
                    svg.line(c, q, Stroke::solid(col, 1.0));
                }
                svg.polygon(&pins, Stroke::solid(col, 2.0));
                svg.circle(c, 3.0, None, Some(col));
            }
        }
        svg.close();
    }
    svg.finish()
}

/// A matrix of values in [0, 1]: square cells on the sequential scale (1 darkest, 0 lightest),
/// row and column labels, the value in each cell where it fits, and a colour bar.
pub(super) fn matrix(m: &super::super::MatrixPlot) -> String {
    let (nr, nc) = (m.rows.len().max(1), m.columns.len().max(1));
    let label_w = m.rows.iter().map(|r| text_width(r, TICK)).fold(0.0, f64::max) + 10.0;
    let left = 28.0 + label_w;
    let bar_w = 70.0;
    let cell = ((W - left - bar_w - 16.0) / nc as f64).min(440.0 / nr as f64).clamp(6.0, 48.0);
    let (gw, gh) = (cell * nc as f64, cell * nr as f64);
    // A small grid moves down so that its (vertical) y label stays below the title.
    let top = 34.0 + ((text_width(&m.y_label, 13.0) - gh) / 2.0 + 6.0).max(0.0);
    let h = top + gh + 44.0;
    let w = (left + gw + bar_w + 16.0).max(text_width(&m.title, 15.0) + 40.0);
    let mut svg = Svg::new(w, h, "matrix", &m.title);
    let centre =
        (left + gw / 2.0).max(text_width(&m.title, 15.0) / 2.0 + 20.0).min(w - text_width(&m.title, 15.0) / 2.0 - 4.0);
    svg.text((centre, 20.0), &m.title, 15.0, Anchor::Middle, INK, false);
    svg.group("cells");
    for (i, row) in m.values.iter().enumerate() {
        for (j, &v) in row.iter().enumerate() {
            let at = (left + j as f64 * cell, top + i as f64 * cell);
            let fill = v.is_finite().then(|| sequential(1.0 - v));
            // Each cell names its row, column and value for the report's datatips.
            let (r, c) = (m.rows.get(i).map_or("", String::as_str), m.columns.get(j).map_or("", String::as_str));
            let value = if v.is_finite() { format!("{v:.4}") } else { "–".into() };
            svg.group_data("cell", &[("tip", &format!("{r} × {c}: {value}"))]);
            svg.rect(
                "cell",
                at,
                (cell, cell),
                Some(Stroke::solid(Rgb(255, 255, 255), 0.5)),
                fill.or(Some(Rgb(255, 255, 255))),
            );
            let t = format!("{:.2}", v);
            if v.is_finite() && cell >= text_width(&t, 10.0) + 4.0 {
                let ink = if v > 0.55 { Rgb(255, 255, 255) } else { INK };
                svg.text((at.0 + cell / 2.0, at.1 + cell / 2.0 + 3.5), &t, 10.0, Anchor::Middle, ink, false);
            }
            svg.close();
        }
    }
    svg.close();
    // The chosen cells (a correlation's pairs), outlined in vermilion over the grid (seen on dark and light
    // cells alike).
    if !m.marked.is_empty() {
        svg.group("marked");
        for &(i, j) in m.marked.iter().filter(|(i, j)| *i < nr && *j < nc) {
            let at = (left + j as f64 * cell + 1.0, top + i as f64 * cell + 1.0);
            svg.rect("pair", at, (cell - 2.0, cell - 2.0), Some(Stroke::solid(Rgb(213, 94, 0), 2.5)), None);
        }
        svg.close();
    }
    // Labels every k-th row and column so they never overlap.
    let every = |n: usize, room: f64| ((room / cell).ceil() as usize).max(1).min(n.max(1));
    let kc = every(nc, m.columns.iter().map(|c| text_width(c, TICK)).fold(0.0, f64::max) + 4.0);
    for (j, c) in m.columns.iter().enumerate().filter(|(j, _)| j % kc == 0) {
        svg.text((left + (j as f64 + 0.5) * cell, top + gh + 14.0), c, TICK, Anchor::Middle, MUTED, false);
    }
    let kr = every(nr, TICK + 2.0);
    for (i, r) in m.rows.iter().enumerate().filter(|(i, _)| i % kr == 0) {
        svg.text((left - 5.0, top + (i as f64 + 0.5) * cell + 4.0), r, TICK, Anchor::End, MUTED, false);
    }
    svg.axis_label((left + gw / 2.0, top + gh + 34.0), &m.x_label, 13.0, false);
    svg.axis_label((14.0, top + gh / 2.0), &m.y_label, 13.0, true);
    // The colour bar: 0 at the bottom, 1 at the top.
    let (bx, bh) = (left + gw + 18.0, gh.clamp(60.0, 220.0));
    let steps = 24;
    for k in 0..steps {
        let v = 1.0 - (k as f64 + 0.5) / steps as f64;
        svg.rect(
            "bar",
            (bx, top + k as f64 * bh / steps as f64),
            (12.0, bh / steps as f64 + 0.5),
            None,
            Some(sequential(1.0 - v)),
        );
    }
    svg.text((bx + 16.0, top + 9.0), "1", TICK, Anchor::Start, MUTED, false);
    svg.text((bx + 16.0, top + bh), "0", TICK, Anchor::Start, MUTED, false);
    svg.text((bx + 16.0, top + bh / 2.0 + 4.0), &m.scale_label, TICK, Anchor::Start, INK, false);
    svg.finish()
}
