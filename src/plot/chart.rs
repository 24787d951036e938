//! Charts (one panel, or panels stacked on one x axis as in a Bode plot) and mode-shape drawings, written
//! with [`super::svg`]. Layout is computed here, in pixels of the picture's natural size: margins from the
//! widest tick label, the legend below the data (never over it), a colour bar beside it, labels inside the
//! data area moved until they overlap no other.

use super::svg::{text_width, Anchor, Rgb, Stroke, Svg};
use super::{clip_polyline, clip_segment, decimate, tick_label, Plot, Style, XyPlot, DECIMATE_COLUMNS};

/// Width of every chart, px.
const W: f64 = 640.0;
const INK: Rgb = Rgb(20, 20, 20);
const MUTED: Rgb = Rgb(90, 90, 90);
const GRID: Rgb = Rgb(232, 232, 232);
const MINOR: Rgb = Rgb(244, 244, 244);
const MARKER: Rgb = Rgb(150, 150, 150);
/// The fill of a shaded interval (an operating range): a pale amber that every series reads on.
const BAND: Rgb = Rgb(253, 240, 208);
const TICK: f64 = 12.0;

mod drawings;
mod ranges;
use drawings::{matrix, mode_shape};
use ranges::{auto_range, extent, spread, square_x, widen_y_to_square};

/// Colours, one per mode type (rotational, translational, planet, mixed; reused for series), consistent
/// across every figure of every report. The first five are Okabe & Ito's colour-blind-safe set (blue,
/// vermillion, bluish green, reddish purple, orange), so the three mode types stay apart for deuteranopes.
pub const PALETTE: [Rgb; 8] = [
    Rgb(0, 114, 178),
    Rgb(213, 94, 0),
    Rgb(0, 158, 115),
    Rgb(204, 121, 167),
    Rgb(230, 159, 0),
    Rgb(140, 86, 75),
    Rgb(86, 180, 233),
    Rgb(60, 60, 60),
];

/// A sequential colour scale (viridis, without its palest yellow so every colour reads on white) at
/// `t` ∈ [0, 1].
pub fn sequential(t: f64) -> Rgb {
    const STOPS: [(u8, u8, u8); 8] = [
        (68, 1, 84),
        (71, 45, 123),
        (59, 82, 139),
        (44, 114, 142),
        (33, 145, 140),
        (40, 174, 128),
        (94, 201, 98),
        (160, 210, 50),
    ];
    let t = if t.is_finite() { t.clamp(0.0, 1.0) } else { 0.0 } * (STOPS.len() - 1) as f64;
    let k = (t.floor() as usize).min(STOPS.len() - 2);
    let f = t - k as f64;
    let mix = |a: u8, b: u8| (a as f64 + f * (b as f64 - a as f64)).round() as u8;
    let (a, b) = (STOPS[k], STOPS[k + 1]);
    Rgb(mix(a.0, b.0), mix(a.1, b.1), mix(a.2, b.2))
}

/// One axis: its data range, whether it is logarithmic, and the pixels its ends map to.
#[derive(Debug, Clone, Copy)]
struct Axis {
    lo: f64,
    hi: f64,
    log: bool,
    p0: f64,
    p1: f64,
}

impl Axis {
    /// The value in axis space (log10 on a log axis; not finite where a log axis has no place for it).
    fn u(&self, v: f64) -> f64 {
        if !self.log {
            v
        } else if v > 0.0 {
            v.log10()
        } else {
            f64::NAN
        }
    }
    fn window(&self) -> (f64, f64) {
        (self.u(self.lo), self.u(self.hi))
    }
    fn px_u(&self, u: f64) -> f64 {
        let (a, b) = self.window();
        self.p0 + (u - a) / (b - a) * (self.p1 - self.p0)
    }
    fn px(&self, v: f64) -> f64 {
        self.px_u(self.u(v))
    }
    fn contains(&self, v: f64) -> bool {
        let (a, b) = self.window();
        let u = self.u(v);
        u >= a.min(b) && u <= a.max(b)
    }
}

/// The smallest of 1, 2, 2.5, 5 (× a power of ten) at least `raw` (1, 2, 5 for whole-number axes).
fn nice_step(raw: f64, integer: bool) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    let e = 10f64.powf(raw.log10().floor());
    let steps: &[f64] = if integer { &[1.0, 2.0, 5.0, 10.0] } else { &[1.0, 2.0, 2.5, 5.0, 10.0] };
    let s = steps.iter().map(|m| m * e).find(|s| *s >= raw * (1.0 - 1e-9)).unwrap_or(10.0 * e);
    if integer {
        s.max(1.0).round()
    } else {
        s
    }
}

/// Linear ticks: about `target` of them at a nice step, on the axis (an angle in degrees steps by 15°,
/// 30°, 45°, 90° or 180°).
fn linear_ticks(lo: f64, hi: f64, target: usize, integer: bool) -> Vec<f64> {
    linear_ticks_in(lo, hi, target, integer, false)
}

fn linear_ticks_in(lo: f64, hi: f64, target: usize, integer: bool, degrees: bool) -> Vec<f64> {
    let raw = (hi - lo) / target.max(1) as f64;
    let step = match [15.0, 30.0, 45.0, 90.0, 180.0].into_iter().find(|s| *s >= raw) {
        Some(s) if degrees && raw > 5.0 => s,
        _ => nice_step(raw, integer),
    };
    let (k0, k1) = ((lo / step - 1e-9).ceil(), (hi / step + 1e-9).floor());
    if !(k0.is_finite() && k1.is_finite()) || k1 - k0 > 200.0 {
        return vec![];
    }
    (k0 as i64..=k1 as i64).map(|k| k as f64 * step).collect()
}

/// A label on a log axis: plain between 10⁻³ and 10⁵, else `10ⁿ` or `2×10ⁿ`.
fn log_label(v: f64) -> String {
    if (1e-3..1e5).contains(&v) {
        return tick_label(v, v);
    }
    let e = v.log10().floor();
    let m = (v / 10f64.powf(e)).round();
    let sup = super::superscript(e as i32);
    if m == 1.0 {
        format!("10{sup}")
    } else {
        format!("{m}×10{sup}")
    }
}

/// Labelled ticks (value, label) and unlabelled minor ones.
type Ticks = (Vec<(f64, String)>, Vec<f64>);

/// Ticks of an axis: labelled ones (value, label) and unlabelled minor ones (log axes).
fn ticks(a: &Axis, target: usize, integer: bool, min_gap: impl Fn(&str) -> f64) -> Ticks {
    ticks_in(a, target, integer, false, min_gap)
}

fn ticks_in(a: &Axis, target: usize, integer: bool, degrees: bool, min_gap: impl Fn(&str) -> f64) -> Ticks {
    let (lo, hi) = (a.lo.min(a.hi), a.lo.max(a.hi));
    let spaced = |t: &[(f64, String)]| {
        t.windows(2).all(|w| (a.px(w[1].0) - a.px(w[0].0)).abs() >= (min_gap(&w[0].1) + min_gap(&w[1].1)) / 2.0)
    };
    if a.log {
        let (d0, d1) = (lo.log10().floor() as i32, hi.log10().ceil() as i32);
        let mut all = Vec::new();
        for d in d0..=d1 {
            for m in 1..=9 {
                let v = m as f64 * 10f64.powi(d);
                if v >= lo * (1.0 - 1e-12) && v <= hi * (1.0 + 1e-12) {
                    all.push((m, v));
                }
            }
        }
        for keep in [&[1][..], &[1, 2, 5], &[1, 2, 3, 4, 5, 6, 7, 8, 9]] {
            let major: Vec<(f64, String)> =
                all.iter().filter(|(m, _)| keep.contains(m)).map(|&(_, v)| (v, log_label(v))).collect();
            if major.len() >= 3 || keep.len() == 9 {
                let mut major = major;
                // Too many decades: every second one labelled.
                while !spaced(&major) && major.len() > 2 {
                    major = major.into_iter().step_by(2).collect();
                }
                let minor = all.iter().map(|x| x.1).filter(|v| !major.iter().any(|m| m.0 == *v)).collect();
                return (major, minor);
            }
        }
        return (vec![], vec![]);
    }
    let mut target = target;
    loop {
        let t: Vec<(f64, String)> = linear_ticks_in(lo, hi, target, integer, degrees)
            .into_iter()
            .map(|v| (v, tick_label(v, hi - lo)))
            .collect();
        if target <= 2 || spaced(&t) {
            return (t, vec![]);
        }
        target -= 1;
    }
}

/// Places label boxes (top-left, size) inside a region so that none overlaps another.
struct Placer {
    boxes: Vec<(f64, f64, f64, f64)>,
    region: (f64, f64, f64, f64),
}

impl Placer {
    fn free(&self, b: (f64, f64, f64, f64)) -> bool {
        self.boxes.iter().all(|&(x, y, w, h)| b.0 + b.2 <= x || x + w <= b.0 || b.1 + b.3 <= y || y + h <= b.1)
    }
    /// Takes the box at exactly (x, y) when it is free and inside the region.
    fn take(&mut self, (x, y): (f64, f64), w: f64, h: f64) -> bool {
        let (rx, ry, rw, rh) = self.region;
        let inside = x >= rx && y >= ry && x + w <= rx + rw && y + h <= ry + rh;
        if inside && self.free((x, y, w, h)) {
            self.boxes.push((x, y, w, h));
            true
        } else {
            false
        }
    }
    /// Where a `w`×`h` box goes: the free spot nearest `want` (moving down, then up, then sideways), kept
    /// inside the region; `None` when there is none.
    fn place(&mut self, want: (f64, f64), w: f64, h: f64) -> Option<(f64, f64)> {
        let (rx, ry, rw, rh) = self.region;
        // Near the point only (three box heights up or down, one box width aside): a label further away
        // would name the wrong thing.
        for dx in [0.0, -(w + 6.0), w + 6.0] {
            for k in 0..7 {
                let dy = if k % 2 == 0 { (k / 2) as f64 * h } else { -(((k + 1) / 2) as f64) * h };
                let x = (want.0 + dx).clamp(rx, (rx + rw - w).max(rx));
                let y = (want.1 + dy).clamp(ry, (ry + rh - h).max(ry));
                if self.free((x, y, w, h)) {
                    self.boxes.push((x, y, w, h));
                    return Some((x, y));
                }
            }
        }
        None
    }
}

/// A text inside the data area, placed by `placer` near `want` (the top-left of its box); dropped when no
/// free place is left (the table beside the figure lists every one).
fn place_text(svg: &mut Svg, placer: &mut Placer, want: (f64, f64), s: &str, size: f64, colour: Rgb) {
    // Boxes a little larger than the text, so neighbouring labels ("21" and "15") never read as one.
    let (w, h) = (text_width(s, size) + 4.0, size * 1.2);
    if let Some((x, y)) = placer.place(want, w, h) {
        svg.text((x, y + 0.9 * size), s, size, Anchor::Start, colour, false);
    }
}

fn series_colour(p: &XyPlot, i: usize) -> Rgb {
    match &p.shades {
        Some(sh) => {
            let ((lo, hi), v) = (sh.range(), sh.values.get(i).copied());
            sequential(if hi > lo { (v.unwrap_or(lo) - lo) / (hi - lo) } else { 0.5 })
        }
        None if p.series[i].colour == super::GOLDEN => Rgb(185, 185, 185),
        None => PALETTE[p.series[i].colour % PALETTE.len()],
    }
}

/// Draws one marker of a style at a pixel point.
fn marker(svg: &mut Svg, style: Style, c: (f64, f64), col: Rgb) {
    let s = Stroke::solid(col, 1.6);
    match style {
        Style::Points | Style::LinePoints => svg.circle(c, 3.5, None, Some(col)),
        Style::Dots => svg.circle(c, 1.8, None, Some(col)),
        Style::Hollow => svg.circle(c, 5.0, Some(s), None),
        Style::Cross => {
            svg.marker_path(c, &[(-4.2, -4.2), (4.2, 4.2)], s);
            svg.marker_path(c, &[(-4.2, 4.2), (4.2, -4.2)], s);
        }
        Style::Diamond => svg.marker_path(c, &[(0.0, -6.5), (6.5, 0.0), (0.0, 6.5), (-6.5, 0.0)], s),
        Style::Peak => svg.marker_path(c, &[(0.0, -3.0), (-4.0, -10.0), (4.0, -10.0)], s),
        Style::Line => {}
    }
}

/// The legend's swatch of a series at `at` (its left middle).
fn swatch(svg: &mut Svg, style: Style, at: (f64, f64), col: Rgb) {
    if matches!(style, Style::Line | Style::LinePoints) {
        svg.line(at, (at.0 + 22.0, at.1), Stroke::solid(col, 2.0));
    }
    if style != Style::Line {
        marker(svg, style, (at.0 + 11.0, at.1 + if style == Style::Peak { 6.0 } else { 0.0 }), col);
    }
}

/// The series of a chart as the legend lists them (named ones; a colour scale replaces the legend).
fn legend_items(p: &XyPlot) -> Vec<(String, Style, Rgb)> {
    if !p.key.is_empty() {
        return p.key.iter().map(|(name, style, c)| (name.clone(), *style, PALETTE[c % PALETTE.len()])).collect();
    }
    if !p.legend || p.shades.is_some() {
        return vec![];
    }
    let items: Vec<(String, Style, Rgb)> = p
        .series
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.name.is_empty() && s.style != Style::Peak)
        .map(|(i, s)| (s.name.clone(), s.style, series_colour(p, i)))
        .collect();
    if items.len() > 1 {
        items
    } else {
        vec![]
    }
}

/// Lays legend items out in rows within `width`: each item's offset from the legend's top-left.
fn legend_layout(items: &[(String, Style, Rgb)], width: f64) -> (Vec<(f64, f64)>, f64) {
    let (mut x, mut y, mut at) = (0.0, 0.0, Vec::new());
    for (name, _, _) in items {
        let w = 30.0 + text_width(name, 12.0) + 14.0;
        if x > 0.0 && x + w > width {
            x = 0.0;
            y += 18.0;
        }
        at.push((x, y));
        x += w;
    }
    (at, if items.is_empty() { 0.0 } else { y + 18.0 })
}

/// Splits a title that does not fit into two lines at the space nearest its middle.
fn title_lines(t: &str, size: f64) -> Vec<String> {
    if text_width(t, size) <= W - 24.0 {
        return vec![t.to_string()];
    }
    let mid = t.chars().count() / 2;
    let cut = t
        .char_indices()
        .filter(|(_, c)| *c == ' ')
        .map(|(i, _)| i)
        .min_by_key(|i| (t[..*i].chars().count() as i64 - mid as i64).abs());
    match cut {
        Some(i) => vec![t[..i].to_string(), t[i + 1..].to_string()],
        None => vec![t.to_string()],
    }
}

/// A chart of one or more panels sharing the first panel's x axis (labels on the bottom one).
#[allow(clippy::too_many_lines)] // 129 lines: to be split (issue #34, item 7)
pub(super) fn chart(panels: &[&XyPlot]) -> String {
    let first = panels[0];
    let x_log = first.x_log;
    let (x0, x1) = match first.x_range {
        Some(r) => r,
        None => {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for p in panels {
                let (a, b) = extent(p, true, x_log);
                lo = lo.min(a);
                hi = hi.max(b);
            }
            auto_range(lo, hi, x_log, false)
        }
    };
    let (x0, x1) = if x_log && x0 <= 0.0 { (extent(first, true, true).0.min(x1 / 10.0), x1) } else { (x0, x1) };
    // A range of one value (a sweep at one speed, a stated range with equal ends) is widened around it.
    let (x0, x1) = spread(x0, x1, x_log);
    let heights: Vec<f64> = if panels.len() == 1 {
        vec![300.0]
    } else {
        (0..panels.len()).map(|k| if k == 0 { 220.0 } else { 130.0 }).collect()
    };
    // y axes (pixels set below, once the margins are known).
    let mut y_axes: Vec<Axis> = panels
        .iter()
        .map(|p| {
            let (lo, hi) = p.y_range.unwrap_or_else(|| {
                let (a, b) = extent(p, false, p.y_log);
                let (lo, hi) = auto_range(a, b, p.y_log, true);
                // Room above the highest point for a peak's marker.
                let room =
                    if p.series.iter().any(|s| s.style == Style::Peak) && !p.y_log { 0.06 * (hi - lo) } else { 0.0 };
                (lo, hi + room)
            });
            let (lo, hi) = spread(lo, hi, p.y_log);
            Axis { lo, hi, log: p.y_log, p0: 0.0, p1: 0.0 }
        })
        .collect();
    let square = panels.len() == 1 && first.equal_aspect && !first.x_log && !first.y_log;
    if square {
        widen_y_to_square(&mut y_axes[0], (x0, x1), heights[0]);
    }
    let title_size = 15.0;
    let title = title_lines(&first.title, title_size);
    let top = 14.0 + 19.0 * title.len() as f64 + if first.top_axis.is_some() { 40.0 } else { 0.0 };
    let mut y = top;
    for (a, h) in y_axes.iter_mut().zip(&heights) {
        a.p0 = y + h;
        a.p1 = y;
        y += h + 14.0;
    }
    let y_ticks: Vec<Ticks> = y_axes
        .iter()
        .zip(&heights)
        .zip(panels)
        .map(|((a, h), p)| {
            ticks_in(a, ((h / 50.0).round() as usize).max(4), false, p.y_label.ends_with("(°)"), |_| TICK * 1.6)
        })
        .collect();
    let widest = y_ticks.iter().flat_map(|t| t.0.iter()).map(|t| text_width(&t.1, TICK)).fold(0.0, f64::max);
    let left = (widest + 34.0).max(58.0);
    // A colour scale beside the data.
    let scale = first
        .shades
        .as_ref()
        .map(|sh| (sh.range(), sh.label.clone()))
        .or_else(|| first.raster.as_ref().map(|r| (r.range, r.label.clone())));
    // A scale whose dark end is its larger value (range.0 > range.1) is drawn with the larger value on top.
    let bar = scale.as_ref().map(|((lo, hi), _)| {
        let (lo, hi) = (lo.min(*hi), lo.max(*hi));
        let a = Axis { lo, hi, log: false, p0: y_axes[0].p0, p1: y_axes[0].p1 };
        let (t, _) = if hi > lo {
            ticks(&a, 5, false, |_| TICK * 1.6)
        } else {
            (vec![(lo, tick_label(lo, lo.abs().max(1.0)))], vec![])
        };
        let w = t.iter().map(|x| text_width(&x.1, 11.0)).fold(0.0, f64::max);
        (a, t, w)
    });
    // A backdrop's own axis at the right of the first panel.
    let back =
        first.backdrop.as_ref().filter(|b| b.points.iter().any(|q| q.0.is_finite() && q.1.is_finite())).map(|b| {
            let (lo, hi) = b
                .points
                .iter()
                .filter(|q| q.1.is_finite())
                .fold((f64::INFINITY, f64::NEG_INFINITY), |a, q| (a.0.min(q.1), a.1.max(q.1)));
            let (lo, hi) = auto_range(lo, hi, false, false);
            let a = Axis { lo, hi, log: false, p0: y_axes[0].p0, p1: y_axes[0].p1 };
            let t = ticks_in(&a, ((heights[0] / 50.0).round() as usize).max(4), false, false, |_| TICK * 1.6);
            let w = t.0.iter().map(|x| text_width(&x.1, TICK)).fold(0.0, f64::max);
            (a, t, w)
        });
    let right =
        18.0 + bar.as_ref().map_or(0.0, |b| 12.0 + 6.0 + b.2 + 24.0) + back.as_ref().map_or(0.0, |b| 7.0 + b.2 + 20.0);
    let (x0, x1) = if square { square_x(&y_axes[0], (x0, x1), W - right - left) } else { (x0, x1) };
    let x_axis = Axis { lo: x0, hi: x1, log: x_log, p0: left, p1: W - right };
    let (x_major, x_minor) = ticks(&x_axis, 7, first.x_integer, |s| text_width(s, TICK) + 10.0);
    let bottom_of_data = y - 14.0;
    let items = legend_items(first);
    let (item_at, legend_h) = legend_layout(&items, W - left - 8.0);
    let legend_top = bottom_of_data + 48.0;
    let height = legend_top + if legend_h > 0.0 { legend_h + 10.0 } else { -4.0 };
    let mut svg = Svg::new(W, height, "chart", &first.title);
    for (k, line) in title.iter().enumerate() {
        svg.text((W / 2.0, 14.0 + 15.0 + 19.0 * k as f64 - 4.0), line, title_size, Anchor::Middle, INK, false);
    }
    for (k, p) in panels.iter().enumerate() {
        let ya = y_axes[k];
        if k == 0 {
            if let (Some((a, t, w)), Some(b)) = (&back, &first.backdrop) {
                backdrop(&mut svg, b, &x_axis, a, &t.0, *w);
            }
        }
        panel(&mut svg, p, &x_axis, &ya, (&x_major, &x_minor), &y_ticks[k], k + 1 == panels.len());
        if k > 0 && !p.title.is_empty() && p.title != first.title && p.raster.is_some() {
            // A lower map panel names itself above its frame's left end (its data fill the frame).
            svg.text((x_axis.p0, ya.p1 - 3.0), &p.title, 11.0, Anchor::Start, MUTED, false);
        }
        if let (0, Some(ta)) = (k, &first.top_axis) {
            top_axis(&mut svg, ta, &x_axis, ya.p1);
        }
        if k == 0 {
            if let (Some((a, t, w)), Some(((l, h), label))) = (&bar, &scale) {
                colour_bar(&mut svg, a, t, *w, label, W - right + 12.0, l > h);
            }
        }
    }
    svg.axis_label(((x_axis.p0 + x_axis.p1) / 2.0, bottom_of_data + 40.0), &first.x_label, 13.0, false);
    if !items.is_empty() {
        let lw = item_at.iter().zip(&items).map(|(a, i)| a.0 + 30.0 + text_width(&i.0, 12.0)).fold(0.0, f64::max);
        svg.group("legend");
        svg.rect(
            "legend",
            (left - 4.0, legend_top - 4.0),
            (lw + 12.0, legend_h + 6.0),
            Some(Stroke::solid(Rgb(210, 210, 210), 1.0)),
            None,
        );
        for ((name, style, col), at) in items.iter().zip(&item_at) {
            let c = (left + 2.0 + at.0, legend_top + at.1 + 6.0);
            swatch(&mut svg, *style, c, *col);
            svg.text((c.0 + 28.0, c.1 + 4.2), name, 12.0, Anchor::Start, INK, false);
        }
        svg.close();
    }
    svg.finish()
}

/// A backdrop curve in light grey (decimated like a line series) with its axis, ticks and label at the
/// right of the panel; drawn before the panel's grid-free data so the data lies on top.
fn backdrop(svg: &mut Svg, b: &super::Backdrop, xa: &Axis, a: &Axis, t: &[(f64, String)], widest: f64) {
    svg.group("backdrop");
    let grey = Rgb(175, 175, 175);
    let (wx, wy) = (xa.window(), a.window());
    let pts: Vec<(f64, f64)> = b.points.iter().map(|q| (xa.u(q.0), a.u(q.1))).collect();
    for run in clip_polyline(&pts, wx, wy) {
        let px: Vec<(f64, f64)> =
            decimate(run, wx, DECIMATE_COLUMNS).into_iter().map(|q| (xa.px_u(q.0), a.px_u(q.1))).collect();
        svg.polyline(&px, Stroke::solid(grey, 1.3));
    }
    let x = xa.p1;
    for (v, s) in t {
        let py = a.px(*v);
        svg.line((x, py), (x + 4.0, py), Stroke::solid(INK, 1.0));
        svg.text((x + 7.0, py + 4.0), s, TICK, Anchor::Start, Rgb(110, 110, 110), false);
    }
    svg.axis_label((x + 7.0 + widest + 12.0, (a.p0 + a.p1) / 2.0), &b.label, 12.0, true);
    svg.close();
}

/// A colour map as a PNG over its cells' extent (clipped to the data window): each cell on the sequential
/// scale of its range, rows top first.
fn raster(svg: &mut Svg, r: &super::Raster, xa: &Axis, ya: &Axis) {
    let (nr, nc) = (r.y.len(), r.x.len());
    if nr < 2 || nc < 2 || r.values.len() != nr || r.values.iter().any(|v| v.len() != nc) || xa.log || ya.log {
        return;
    }
    // range.0 is the dark end (it may be the larger value); a NaN cell (no value: a stable point of a
    // stability map) is white, an infinite one takes the scale's end.
    let (lo, hi) = r.range;
    let span = if hi != lo { hi - lo } else { 1.0 };
    let mut px = Vec::with_capacity(nr * nc);
    for row in r.values.iter().rev() {
        for v in row {
            let c = if v.is_nan() { Rgb(255, 255, 255) } else { sequential(((v - lo) / span).clamp(0.0, 1.0)) };
            px.push([c.0, c.1, c.2]);
        }
    }
    // The cells' outer edges: half a step beyond the first and last centres.
    let half = |v: &[f64], first: bool| {
        if first {
            v[0] - 0.5 * (v[1] - v[0])
        } else {
            v[v.len() - 1] + 0.5 * (v[v.len() - 1] - v[v.len() - 2])
        }
    };
    let (x0, x1) = (xa.px(half(&r.x, true)), xa.px(half(&r.x, false)));
    let (y0, y1) = (ya.px(half(&r.y, false)), ya.px(half(&r.y, true)));
    svg.group("raster");
    svg.image_png((x0, y0), (x1 - x0, y1 - y0), &super::svg::png(nc, nr, &px));
    svg.close();
}

/// The colour bar of a sequential scale at `x`, beside the first panel.
fn colour_bar(svg: &mut Svg, a: &Axis, t: &[(f64, String)], widest: f64, label: &str, x: f64, reversed: bool) {
    svg.group("colour-bar");
    let n = 40;
    let (top, bottom) = (a.p1, a.p0);
    for k in 0..n {
        let (y0, y1) =
            (bottom - (bottom - top) * k as f64 / n as f64, bottom - (bottom - top) * (k + 1) as f64 / n as f64);
        let f = (k as f64 + 0.5) / n as f64;
        svg.rect("scale", (x, y1), (12.0, y0 - y1 + 0.3), None, Some(sequential(if reversed { 1.0 - f } else { f })));
    }
    svg.rect("scale-frame", (x, top), (12.0, bottom - top), Some(Stroke::solid(MARKER, 0.8)), None);
    for (v, s) in t {
        let py = if a.hi > a.lo { a.px(*v) } else { (top + bottom) / 2.0 };
        svg.line((x + 12.0, py), (x + 15.0, py), Stroke::solid(INK, 1.0));
        svg.text((x + 18.0, py + 4.0), s, 11.0, Anchor::Start, INK, false);
    }
    svg.axis_label((x + 18.0 + widest + 14.0, (top + bottom) / 2.0), label, 12.0, true);
    svg.close();
}

/// One panel: frame, grid, ticks, axis label, data and the labels inside it.
#[allow(clippy::too_many_arguments)]
#[allow(clippy::too_many_lines)] // 102 lines: to be split (issue #34, item 7)
fn panel(svg: &mut Svg, p: &XyPlot, xa: &Axis, ya: &Axis, xt: (&[(f64, String)], &[f64]), yt: &Ticks, x_labels: bool) {
    let (l, r, t, b) = (xa.p0, xa.p1, ya.p1, ya.p0);
    // Shaded intervals under the grid.
    let bands: Vec<(f64, f64, &super::Band)> = p
        .bands
        .iter()
        .map(|band| (xa.px(band.from.max(xa.lo.min(xa.hi))), xa.px(band.to.min(xa.lo.max(xa.hi))), band))
        .collect();
    for (a, e, _) in &bands {
        if e > a {
            svg.rect("band", (*a, t), (e - a, b - t), None, Some(BAND));
        }
    }
    svg.group("grid");
    for v in xt.1 {
        svg.line((xa.px(*v), t), (xa.px(*v), b), Stroke::solid(MINOR, 1.0));
    }
    for v in &yt.1 {
        svg.line((l, ya.px(*v)), (r, ya.px(*v)), Stroke::solid(MINOR, 1.0));
    }
    for (v, _) in xt.0 {
        svg.line((xa.px(*v), t), (xa.px(*v), b), Stroke::solid(GRID, 1.0));
    }
    for (v, _) in &yt.0 {
        svg.line((l, ya.px(*v)), (r, ya.px(*v)), Stroke::solid(GRID, 1.0));
    }
    svg.close();
    let mut placer = Placer { boxes: Vec::new(), region: (l + 2.0, t + 2.0, r - l - 4.0, b - t - 4.0) };
    // Every mark's circle, and every marker of a series (up to a few thousand), is kept clear of every
    // label.
    for (_, c) in mark_centres(p, xa, ya) {
        placer.boxes.push((c.0 - MARK_R - 1.0, c.1 - MARK_R - 1.0, 2.0 * MARK_R + 2.0, 2.0 * MARK_R + 2.0));
    }
    let markers = p.series.iter().filter(|s| !matches!(s.style, Style::Line | Style::Dots | Style::Peak));
    for q in markers.flat_map(|s| s.points.iter()).filter(|q| xa.contains(q.0) && ya.contains(q.1)).take(4000) {
        let c = (xa.px(q.0), ya.px(q.1));
        placer.boxes.push((c.0 - 5.0, c.1 - 5.0, 10.0, 10.0));
    }
    for (a, e, band) in &bands {
        if e > a {
            place_text(svg, &mut placer, (a + 3.0, t + 2.0), &band.label, 10.0, MUTED);
        }
    }
    if let Some(ras) = &p.raster {
        raster(svg, ras, xa, ya);
    }
    if p.s_plane {
        s_plane_grid(svg, xa, ya, &mut placer);
    }
    svg.rect("frame", (l, t), (r - l, b - t), Some(Stroke::solid(Rgb(120, 120, 120), 1.0)), None);
    svg.group("ticks");
    for (v, s) in &yt.0 {
        let y = ya.px(*v);
        svg.line((l - 4.0, y), (l, y), Stroke::solid(INK, 1.0));
        svg.text((l - 7.0, y + 4.0), s, TICK, Anchor::End, INK, false);
    }
    for (v, s) in xt.0 {
        let x = xa.px(*v);
        svg.line((x, b), (x, b + 4.0), Stroke::solid(INK, 1.0));
        if x_labels {
            // The end labels are kept inside the picture.
            let w = text_width(s, TICK);
            let anchor_x = x.clamp(w / 2.0 + 2.0, W - w / 2.0 - 2.0);
            svg.text((anchor_x, b + 18.0), s, TICK, Anchor::Middle, INK, false);
        }
    }
    svg.close();
    let widest = yt.0.iter().map(|t| text_width(&t.1, TICK)).fold(0.0, f64::max);
    svg.axis_label((l - 7.0 - widest - 10.0, (t + b) / 2.0), &p.y_label, 13.0, true);
    let wx = xa.window();
    let wy = ya.window();
    let to_px = |q: (f64, f64)| (xa.px_u(q.0), ya.px_u(q.1));
    let axis_space = |q: &(f64, f64)| (xa.u(q.0), ya.u(q.1));
    // The data group names its axes (range, log, pixel ends) and each series its name, for the report's
    // datatips: the script maps a point's pixels back to values with these.
    let ax = |a: &Axis| format!("{} {} {} {} {}", a.lo, a.hi, a.log as u8, a.p0, a.p1);
    svg.group_data("data", &[("x", &ax(xa)), ("y", &ax(ya)), ("xl", &p.x_label), ("yl", &p.y_label)]);
    for (x, label) in &p.markers {
        if !xa.contains(*x) {
            continue;
        }
        let px = xa.px(*x);
        svg.group_data("series", &[("name", label)]);
        svg.line((px, t), (px, b), Stroke::solid(MARKER, 1.0));
        svg.close();
        if !label.is_empty() {
            place_text(svg, &mut placer, (px + 2.0, t + 2.0), label, 10.0, MARKER);
        }
    }
    for line in &p.lines {
        let Some((a, e)) = clip_segment(axis_space(&line.from), axis_space(&line.to), wx, wy) else { continue };
        let col = PALETTE[line.colour % PALETTE.len()];
        let (dash, gap) = super::DASHES[line.dash % super::DASHES.len()];
        svg.group_data("series", &[("name", &line.name)]);
        svg.line(to_px(a), to_px(e), Stroke { colour: col, width: 1.8, dash: Some((dash, gap)) });
        svg.close();
        let (px, py) = to_px(e);
        let w = text_width(&line.name, 11.0);
        let at_right = (e.0 - wx.1).abs() <= 1e-9 * (wx.1 - wx.0).abs().max(1e-300);
        let want = if at_right { (px - w - 4.0, py - 15.0) } else { (px + 3.0, py + 3.0) };
        place_text(svg, &mut placer, want, &line.name, 11.0, col);
    }
    for (i, s) in p.series.iter().enumerate() {
        let col = series_colour(p, i);
        let pts: Vec<(f64, f64)> = s.points.iter().map(axis_space).collect();
        let inside = |q: &(f64, f64)| {
            q.0 >= wx.0.min(wx.1) && q.0 <= wx.0.max(wx.1) && q.1 >= wy.0.min(wy.1) && q.1 <= wy.0.max(wy.1)
        };
        svg.group_data("series", &[("name", &s.name)]);
        if s.style == Style::Line && !pts.is_empty() && pts.iter().all(|q| *q == pts[0]) {
            // A curve of one point (a sweep at one speed, or at copies of one speed) has no segment to
            // draw: it is drawn as a dot, where a polyline would show nothing.
            if inside(&pts[0]) {
                svg.circle(to_px(pts[0]), 2.5, None, Some(col));
            }
        } else if matches!(s.style, Style::Line | Style::LinePoints) {
            for run in clip_polyline(&pts, wx, wy) {
                let run = if s.style == Style::Line { decimate(run, wx, DECIMATE_COLUMNS) } else { run };
                let px: Vec<(f64, f64)> = run.into_iter().map(to_px).collect();
                svg.polyline(&px, Stroke::solid(col, 1.8));
            }
        }
        if s.style != Style::Line {
            for q in pts.iter().filter(|q| inside(q)) {
                marker(svg, s.style, to_px(*q), col);
            }
        }
        svg.close();
    }
    marks(svg, p, xa, ya, &mut placer);
    svg.close();
}

/// A second x axis along the top edge `y` of the first panel: ticks at round values of scale·x, labelled
/// above, and its label above them.
fn top_axis(svg: &mut Svg, ta: &super::TopAxis, xa: &Axis, y: f64) {
    if !(ta.scale.is_finite() && ta.scale > 0.0) || xa.log {
        return;
    }
    let a = Axis { lo: xa.lo * ta.scale, hi: xa.hi * ta.scale, log: false, p0: xa.p0, p1: xa.p1 };
    let (major, _) = ticks(&a, 7, false, |s| text_width(s, TICK) + 10.0);
    svg.group("top-axis");
    for (v, label) in &major {
        let x = a.px(*v);
        svg.line((x, y - 4.0), (x, y), Stroke::solid(INK, 1.0));
        let w = text_width(label, TICK);
        svg.text((x.clamp(w / 2.0 + 2.0, W - w / 2.0 - 2.0), y - 8.0), label, TICK, Anchor::Middle, INK, false);
    }
    svg.close();
    svg.axis_label(((xa.p0 + xa.p1) / 2.0, y - 26.0), &ta.label, 13.0, false);
}

/// The radius of a mark's circle, px.
const MARK_R: f64 = 6.0;

/// The marks inside the window and their centres in pixels.
fn mark_centres<'a>(p: &'a XyPlot, xa: &Axis, ya: &Axis) -> Vec<(&'a super::Mark, (f64, f64))> {
    p.marks
        .iter()
        .filter(|m| xa.contains(m.at.0) && ya.contains(m.at.1))
        .map(|m| (m, (xa.px(m.at.0), ya.px(m.at.1))))
        .collect()
}

/// The numbered marks: every circle first, then each number beside its circle on the first free spot of
/// rings of growing radius around it (overlapping no other number, circle or label), joined to its circle
/// by a thin leader where it had to move away; a number with no free spot near its circle is left out
/// (the table beside the figure lists every one).
fn marks(svg: &mut Svg, p: &XyPlot, xa: &Axis, ya: &Axis, placer: &mut Placer) {
    // White over a colour map's dark cells, ink elsewhere.
    let ink = if p.raster.is_some() { Rgb(255, 255, 255) } else { INK };
    let shown = mark_centres(p, xa, ya);
    const R: f64 = MARK_R;
    for (m, c) in &shown {
        svg.group_data("series", &[("name", &format!("#{}", m.label))]);
        svg.circle(*c, R, Some(Stroke::solid(ink, 1.6)), None);
        svg.close();
    }
    let size = 11.0;
    for (m, c) in &shown {
        let (w, h) = (text_width(&m.label, size) + 3.0, size * 1.15);
        let spot = [R + 2.0, R + 10.0, R + 20.0, R + 34.0, R + 50.0].iter().find_map(|&d| {
            // Up-right first (where a number reads as belonging to its circle), then round the circle.
            [-45.0f64, 0.0, -90.0, 45.0, -135.0, 90.0, 180.0, 135.0].iter().find_map(|a| {
                let (dx, dy) = (a.to_radians().cos(), a.to_radians().sin());
                // The box's nearest corner or edge touches the ring.
                let side = |u: f64, size: f64| {
                    if u < -0.3 {
                        -size
                    } else if u > 0.3 {
                        0.0
                    } else {
                        -size / 2.0
                    }
                };
                let (x, y) = (c.0 + d * dx + side(dx, w), c.1 + d * dy + side(dy, h));
                placer.take((x, y), w, h).then_some(((x, y), d))
            })
        });
        let Some(((x, y), d)) = spot else { continue };
        if d > R + 9.0 {
            let (bx, by) = ((c.0).clamp(x, x + w), (c.1).clamp(y, y + h));
            let len = (bx - c.0).hypot(by - c.1).max(1e-9);
            let from = (c.0 + (bx - c.0) * R / len, c.1 + (by - c.1) * R / len);
            svg.line(from, (bx, by), Stroke::solid(MARKER, 0.8));
        }
        svg.text((x + 1.5, y + 0.88 * size), &m.label, size, Anchor::Start, ink, false);
    }
}

/// The s-plane grid of a pole map: rays of constant damping ratio ζ from the origin and arcs of constant
/// |s|, light grey, each ray labelled where it leaves the frame.
fn s_plane_grid(svg: &mut Svg, xa: &Axis, ya: &Axis, placer: &mut Placer) {
    let (wx, wy) = (xa.window(), ya.window());
    if xa.log || ya.log {
        return;
    }
    let grey = Rgb(200, 200, 200);
    let dash = Stroke { colour: grey, width: 1.0, dash: Some((3.0, 3.0)) };
    svg.group("s-plane");
    let reach = wx.0.abs().max(wx.1.abs()).hypot(wy.0.abs().max(wy.1.abs())) * 2.0;
    let mut last_exit: Option<(f64, f64)> = None;
    for zeta in [0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 0.7] {
        let dir = (-zeta, (1.0f64 - zeta * zeta).sqrt());
        let Some((a, e)) = clip_segment((0.0, 0.0), (dir.0 * reach, dir.1 * reach), wx, wy) else { continue };
        let (pa, pe) = ((xa.px_u(a.0), ya.px_u(a.1)), (xa.px_u(e.0), ya.px_u(e.1)));
        // Rays that leave the frame within 40 px of the last one are not drawn (they would read as one).
        if last_exit.is_some_and(|l| (l.0 - pe.0).hypot(l.1 - pe.1) < 40.0) || (pa.0 - pe.0).hypot(pa.1 - pe.1) < 30.0 {
            continue;
        }
        last_exit = Some(pe);
        svg.line(pa, pe, dash);
        let s = format!("ζ = {}", tick_label(zeta, zeta));
        place_text(svg, placer, (pe.0 + 2.0, pe.1 + 2.0), &s, 10.0, MARKER);
    }
    // Arcs of constant |s| at the y axis's nice values.
    for r in linear_ticks(0.0, wy.1.max(-wy.0), 5, false).into_iter().filter(|r| *r > 0.0) {
        let arc: Vec<(f64, f64)> = (0..=180)
            .map(|k| {
                let th = std::f64::consts::PI * k as f64 / 180.0;
                (r * th.cos(), r * th.sin())
            })
            .collect();
        for run in clip_polyline(&arc, wx, wy) {
            let px: Vec<(f64, f64)> = run.into_iter().map(|q| (xa.px_u(q.0), ya.px_u(q.1))).collect();
            svg.polyline(&px, Stroke::solid(Rgb(225, 225, 225), 1.0));
        }
    }
    svg.close();
}

/// Renders a plot.
pub(super) fn render(p: &Plot) -> String {
    match p {
        Plot::Matrix(m) => matrix(m),
        Plot::ModeShape(m) => mode_shape(m),
        Plot::Xy(x) => chart(&[x]),
        Plot::Stack(v) if !v.is_empty() => chart(&v.iter().collect::<Vec<_>>()),
        Plot::Stack(_) => Svg::new(W, 40.0, "chart", "empty").finish(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_are_nice_distinct_and_whole_on_integer_axes() {
        let a = Axis { lo: 9.5e6, hi: 1.25e7, log: false, p0: 60.0, p1: 620.0 };
        let (t, _) = ticks(&a, 7, false, |s| text_width(s, TICK) + 10.0);
        let labels: Vec<&str> = t.iter().map(|x| x.1.as_str()).collect();
        let mut d = labels.clone();
        d.dedup();
        assert_eq!(d.len(), labels.len(), "{labels:?}");
        assert!(labels.iter().all(|l| l.contains("×10")), "{labels:?}");
        let a = Axis { lo: 2.7, hi: 6.3, log: false, p0: 60.0, p1: 620.0 };
        let (t, _) = ticks(&a, 7, true, |_| 20.0);
        assert_eq!(t.iter().map(|x| x.0).collect::<Vec<_>>(), vec![3.0, 4.0, 5.0, 6.0]);
        let a = Axis { lo: 1.0, hi: 2000.0, log: true, p0: 60.0, p1: 620.0 };
        let (t, minor) = ticks(&a, 7, false, |_| 20.0);
        assert_eq!(t.iter().map(|x| x.1.as_str()).collect::<Vec<_>>(), vec!["1", "10", "100", "1000"]);
        assert!(minor.contains(&2.0) && minor.contains(&2000.0));
        assert_eq!(log_label(1e6), "10⁶");
        assert_eq!(log_label(2e-5), "2×10⁻⁵");
    }

    #[test]
    fn an_equal_aspect_chart_has_one_scale_and_keeps_its_data() {
        // A tall, narrow circle's extent and a wide one: both end with equal units per pixel on x and y,
        // and ranges that still hold the data.
        for (xs, ys) in [((-1.0, 1.0), (-5.0, 5.0)), ((-50.0, 50.0), (-1.0, 1.0))] {
            let mut y = Axis { lo: ys.0, hi: ys.1, log: false, p0: 314.0, p1: 14.0 };
            widen_y_to_square(&mut y, xs, 300.0);
            for width in [ranges::MIN_DATA_WIDTH, W - 58.0 - 18.0] {
                let (a, b) = square_x(&y, xs, width);
                assert!(((b - a) / width - (y.hi - y.lo) / 300.0).abs() < 1e-12);
                assert!(a <= xs.0 && b >= xs.1 && y.lo <= ys.0 && y.hi >= ys.1);
            }
        }
    }

    #[test]
    fn ranges_start_from_zero_only_when_it_is_near() {
        assert_eq!(auto_range(100.0, 1000.0, false, true).0, -50.0);
        let (lo, hi) = auto_range(310.8, 310.8, false, true);
        assert!(lo < 310.8 && hi > 310.8 && lo > 250.0);
        let (lo, hi) = auto_range(-150.0, -80.0, false, true);
        assert!(lo < -150.0 && hi > -80.0 && hi < -70.0);
    }

    #[test]
    fn labels_never_overlap_and_are_dropped_when_there_is_no_room() {
        let mut p = Placer { boxes: vec![], region: (0.0, 0.0, 100.0, 30.0) };
        let a = p.place((10.0, 10.0), 20.0, 10.0).unwrap();
        let b = p.place((10.0, 10.0), 20.0, 10.0).unwrap();
        assert_ne!(a, b);
        for _ in 0..20 {
            let _ = p.place((10.0, 10.0), 20.0, 10.0);
        }
        for (i, x) in p.boxes.iter().enumerate() {
            for y in &p.boxes[i + 1..] {
                assert!(x.0 + x.2 <= y.0 || y.0 + y.2 <= x.0 || x.1 + x.3 <= y.1 || y.1 + y.3 <= x.1, "{x:?} {y:?}");
            }
        }
        assert!(p.place((10.0, 10.0), 20.0, 10.0).is_none());
    }

    #[test]
    fn a_panel_names_its_axes_so_that_its_pixels_map_back_to_the_data() {
        // What the report's datatip script does with a chart's data attributes, on a log-x, linear-y chart
        // of known points: each polyline vertex maps back to its point (to the SVG's 0.01 px rounding).
        let pts: Vec<(f64, f64)> =
            (0..40).map(|k| (10f64.powf(0.5 + k as f64 * 0.06), (k as f64 * 0.3).sin() * 7.0)).collect();
        let series =
            vec![super::super::Series { name: "curve <1>".into(), colour: 0, points: pts.clone(), style: Style::Line }];
        let plot = XyPlot { x_log: true, ..XyPlot::new("t", "Frequency (Hz)", "y (m)", series) };
        let svg = chart(&[&plot]);
        let attr = |name: &str| {
            let at = svg.find(&format!("{name}=\"")).unwrap() + name.len() + 2;
            svg[at..at + svg[at..].find('"').unwrap()].to_string()
        };
        assert_eq!(attr("data-name"), "curve &lt;1&gt;");
        let axis = |s: String| s.split(' ').map(|v| v.parse::<f64>().unwrap()).collect::<Vec<_>>();
        let (ax, ay) = (axis(attr("data-x")), axis(attr("data-y")));
        assert_eq!(ax[2], 1.0, "the x axis says it is logarithmic");
        let back = |a: &[f64], p: f64| {
            let (u0, u1) = if a[2] == 1.0 { (a[0].log10(), a[1].log10()) } else { (a[0], a[1]) };
            let u = u0 + (p - a[3]) / (a[4] - a[3]) * (u1 - u0);
            (if a[2] == 1.0 { 10f64.powf(u) } else { u }, (u1 - u0) / (a[4] - a[3]).abs())
        };
        let verts: Vec<(f64, f64)> = attr("points")
            .split(' ')
            .map(|v| {
                let (x, y) = v.split_once(',').unwrap();
                (x.parse().unwrap(), y.parse().unwrap())
            })
            .collect();
        // (A line may be thinned to the points that change its drawing; each vertex is one of the data.)
        assert!(verts.len() >= 8);
        for v in &verts {
            let ((x, ux), (y, uy)) = (back(&ax, v.0), back(&ay, v.1));
            let q = pts
                .iter()
                .min_by(|a, b| (a.0.log10() - x.log10()).abs().total_cmp(&(b.0.log10() - x.log10()).abs()))
                .unwrap();
            assert!((x.log10() - q.0.log10()).abs() <= 0.006 * ux, "{x} vs {}", q.0);
            assert!((y - q.1).abs() <= 0.006 * uy, "{y} vs {}", q.1);
        }
    }
}
