//! Figures as plain data, and the one SVG writer (plotters, SVG backend only: no font metrics, so the
//! output is byte-identical on every machine).

use crate::num;
use plotters::prelude::*;

/// Colours, one per mode type (rotational, translational, planet, mixed; reused for series), consistent
/// across every figure of every report. The first five are Okabe & Ito's colour-blind-safe set (blue,
/// vermillion, bluish green, reddish purple, orange), so the three mode types stay apart for deuteranopes.
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(23, 190, 207),
];

/// A figure.
#[derive(Debug, Clone)]
pub enum Plot {
    /// A drawing of the gear displaced by a mode.
    ModeShape(ModeShape),
    /// An x–y chart.
    Xy(XyPlot),
}

/// What a body looks like in a mode-shape drawing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Shape {
    /// A circle (ring, sun, planet).
    Circle,
    /// The carrier: drawn as the polygon through the planet pins.
    Carrier,
}

/// One body in a mode-shape drawing, in drawing units (ring radius 1).
#[derive(Debug, Clone)]
pub struct BodyDraw {
    /// Name (for the legend).
    pub name: String,
    /// How it is drawn.
    pub shape: Shape,
    /// Nominal centre.
    pub centre: (f64, f64),
    /// Drawn radius.
    pub radius: f64,
    /// Displacement of the centre (already scaled).
    pub shift: (f64, f64),
    /// Rotation in radians (already scaled).
    pub turn: f64,
    /// Colour index into [`PALETTE`].
    pub colour: usize,
}

/// A gear displaced by a mode; `pins` are the carrier's pin points (nominal).
#[derive(Debug, Clone)]
pub struct ModeShape {
    /// Title (mode number and frequency).
    pub title: String,
    /// Second title line (type, multiplicity).
    pub subtitle: String,
    /// The bodies.
    pub bodies: Vec<BodyDraw>,
    /// Nominal pin points of the carrier.
    pub pins: Vec<(f64, f64)>,
}

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Style {
    /// Connected line.
    Line,
    /// Markers only.
    Points,
    /// Line with markers.
    LinePoints,
    /// Small markers only (scatter plots of many points).
    Dots,
    /// Open circles ○ (e.g. open-loop poles).
    Hollow,
    /// Crosses × (e.g. closed-loop poles).
    Cross,
    /// Open diamonds ◇ (e.g. assigned poles).
    Diamond,
}

/// A straight reference line (an excitation order on a Campbell diagram): drawn dashed, clipped to the
/// frame (never dropped when it leaves it), and labelled where it leaves the frame or ends.
#[derive(Debug, Clone, PartialEq)]
pub struct RefLine {
    /// Its label, e.g. "2× mesh".
    pub name: String,
    /// Its two ends in data coordinates.
    pub from: (f64, f64),
    /// The other end.
    pub to: (f64, f64),
    /// Colour index into [`PALETTE`].
    pub colour: usize,
    /// Dash pattern index (each line of a figure its own).
    pub dash: usize,
}

/// A numbered mark on a chart (a critical speed): an open circle with its number beside it.
#[derive(Debug, Clone, PartialEq)]
pub struct Mark {
    /// Where, in data coordinates.
    pub at: (f64, f64),
    /// The label, e.g. "3" (the row of the crossing table).
    pub label: String,
}

/// One series of an x–y chart.
#[derive(Debug, Clone)]
pub struct Series {
    /// Legend label.
    pub name: String,
    /// Colour index into [`PALETTE`].
    pub colour: usize,
    /// Points.
    pub points: Vec<(f64, f64)>,
    /// Style.
    pub style: Style,
}

/// An x–y chart with units on both axes.
#[derive(Debug, Clone)]
pub struct XyPlot {
    /// Title.
    pub title: String,
    /// x-axis label with unit.
    pub x_label: String,
    /// y-axis label with unit.
    pub y_label: String,
    /// The series.
    pub series: Vec<Series>,
    /// Fixed x range (default: the data's).
    pub x_range: Option<(f64, f64)>,
    /// Fixed y range (default: the data's, from 0).
    pub y_range: Option<(f64, f64)>,
    /// Vertical marker lines (x, label), drawn thin and grey.
    pub markers: Vec<(f64, String)>,
    /// Reference lines (excitation orders), clipped to the frame and labelled at their ends.
    pub lines: Vec<RefLine>,
    /// Numbered marks (critical speeds).
    pub marks: Vec<Mark>,
    /// Whether the x values are whole numbers (a planet count): only whole ticks are labelled.
    pub x_integer: bool,
    /// Whether to draw a legend of the named series (default true; a Campbell diagram says its colours
    /// in the caption instead).
    pub legend: bool,
}

impl XyPlot {
    /// A chart with ranges taken from the data.
    pub fn new(
        title: impl Into<String>,
        x_label: impl Into<String>,
        y_label: impl Into<String>,
        series: Vec<Series>,
    ) -> XyPlot {
        XyPlot {
            title: title.into(),
            x_label: x_label.into(),
            y_label: y_label.into(),
            series,
            x_range: None,
            y_range: None,
            markers: Vec::new(),
            lines: Vec::new(),
            marks: Vec::new(),
            legend: true,
            x_integer: false,
        }
    }
}

/// The part of the segment a–b inside the window (Liang–Barsky), or `None` when it misses it.
pub fn clip_segment(a: (f64, f64), b: (f64, f64), x: (f64, f64), y: (f64, f64)) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0f64, 1.0f64);
    for (p, q) in [(-dx, a.0 - x.0), (dx, x.1 - a.0), (-dy, a.1 - y.0), (dy, y.1 - a.1)] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let t = q / p;
            if p < 0.0 {
                t0 = t0.max(t);
            } else {
                t1 = t1.min(t);
            }
        }
    }
    if t0 > t1 || t0.is_nan() || t1.is_nan() || ![a.0, a.1, b.0, b.1].iter().all(|v| v.is_finite()) {
        return None;
    }
    Some(((a.0 + t0 * dx, a.1 + t0 * dy), (a.0 + t1 * dx, a.1 + t1 * dy)))
}

/// A tick label for `v` on an axis spanning `span`: as many decimals as the tick spacing (about a tenth of
/// the span) needs, never `-0`; beyond 10⁵ (or below 10⁻³) in engineering form, `2.5×10⁷`.
pub fn tick_label(v: f64, span: f64) -> String {
    if !v.is_finite() {
        return String::new();
    }
    // Rounded to a hundredth of the finest tick spacing plotters uses (about a fiftieth of the span), so
    // rounding noise (1e-17 for 0) never shows, then trailing zeros dropped.
    let step = (span.abs() / 50.0).max(f64::MIN_POSITIVE);
    let unit = 10f64.powi(step.log10().floor() as i32 - 1);
    let decimals = (-(unit.log10().round())).max(0.0) as usize;
    let big = v.abs().max(span.abs());
    if v != 0.0 && !(1e-3..1e5).contains(&big) {
        let e = v.abs().log10().floor() as i32;
        let digits = ((e as f64 - (span.abs() / 10.0).max(f64::MIN_POSITIVE).log10().floor()).max(0.0) as usize).min(6);
        let m = v / 10f64.powi(e);
        let m = format!("{m:.digits$}");
        let sup: String = e
            .to_string()
            .chars()
            .map(|c| match c {
                '-' => '⁻',
                d => ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'][d.to_digit(10).unwrap_or(0) as usize],
            })
            .collect();
        return format!("{m}×10{sup}");
    }
    let mut t = format!("{:.decimals$}", (v / unit).round() * unit);
    if t.contains('.') {
        t = t.trim_end_matches('0').trim_end_matches('.').to_string();
    }
    if t.trim_start_matches('-').chars().all(|c| c == '0' || c == '.') {
        "0".into()
    } else {
        t
    }
}

/// The width (px) of a label in the sans-serif font at `size` px, estimated (no font metrics: SVG text is
/// laid out by the viewer): 0.6·size per character.
fn text_width(s: &str, size: i32) -> i32 {
    (0.6 * size as f64 * s.chars().count() as f64).ceil() as i32
}

/// Places label boxes so that none overlaps one placed before it.
struct Placer {
    boxes: Vec<(i32, i32, i32, i32)>,
    /// The vertical extent labels stay in (the plotting area, px).
    y_range: (i32, i32),
}

impl Placer {
    /// The top-left corner nearest `want` (moving in steps of the box height, down first) at which a
    /// `w`×`h` box overlaps no earlier one; it is remembered.
    fn place(&mut self, want: (i32, i32), w: i32, h: i32) -> (i32, i32) {
        let free = |x: i32, y: i32, boxes: &[(i32, i32, i32, i32)]| {
            boxes.iter().all(|&(bx, by, bw, bh)| x + w <= bx || bx + bw <= x || y + h <= by || by + bh <= y)
        };
        let mut at = want;
        for k in 0..40 {
            let dy = if k % 2 == 0 { (k / 2) * h } else { -((k + 1) / 2) * h };
            let y = (want.1 + dy).clamp(self.y_range.0, (self.y_range.1 - h).max(self.y_range.0));
            if free(want.0, y, &self.boxes) {
                at = (want.0, y);
                break;
            }
        }
        self.boxes.push((at.0, at.1, w, h));
        at
    }
}

/// Dash and gap lengths (px) of the reference lines' patterns.
const DASHES: [(u32, u32); 6] = [(10, 4), (4, 3), (14, 5), (2, 3), (7, 2), (20, 6)];

/// Splits a polyline into runs clipped to the window: a segment that leaves the frame ends on its edge
/// (the curve reaches the frame instead of stopping at its last point inside), one that misses it is
/// dropped, a non-finite point breaks the line.
fn clip_polyline(points: &[(f64, f64)], x: (f64, f64), y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let mut out: Vec<Vec<(f64, f64)>> = Vec::new();
    // Whether the last run ended inside the window, at the point the next segment starts from.
    let mut open = false;
    for w in points.windows(2) {
        match clip_segment(w[0], w[1], x, y) {
            Some((a, b)) => {
                if !open {
                    out.push(vec![a]);
                }
                out.last_mut().expect("a run").push(b);
                open = b == w[1];
            }
            None => open = false,
        }
    }
    out.retain(|r| r.len() >= 2);
    out
}

/// Splits a polyline into the runs of points inside the window (so lines never leave the plot area).
fn runs_inside(points: &[(f64, f64)], x: (f64, f64), y: (f64, f64)) -> Vec<Vec<(f64, f64)>> {
    let mut out = vec![Vec::new()];
    for &(px, py) in points {
        if px.is_finite() && py.is_finite() && px >= x.0 && px <= x.1 && py >= y.0 && py <= y.1 {
            out.last_mut().expect("never empty").push((px, py));
        } else if !out.last().expect("never empty").is_empty() {
            out.push(Vec::new());
        }
    }
    out.retain(|r| !r.is_empty());
    out
}

const FONT: &str = "sans-serif";

/// Renders a plot to an SVG string.
pub fn svg(plot: &Plot) -> String {
    let mut out = String::new();
    let r = match plot {
        Plot::ModeShape(m) => mode_shape(m, &mut out),
        Plot::Xy(p) => xy(p, &mut out),
    };
    match r {
        Ok(()) => out,
        Err(e) => format!("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"300\" height=\"40\"><text x=\"4\" y=\"20\">plot failed: {}</text></svg>", escape(&e)),
    }
}

fn circle_points(c: (f64, f64), r: f64) -> Vec<(f64, f64)> {
    (0..=72)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / 72.0;
            (c.0 + r * t.cos(), c.1 + r * t.sin())
        })
        .collect()
}

type DrawResult = Result<(), String>;

fn mode_shape(m: &ModeShape, out: &mut String) -> DrawResult {
    let size = (320u32, 350u32);
    {
        let root = SVGBackend::with_string(out, size).into_drawing_area();
        let (top, body) = root.split_vertically(46);
        top.draw(&Text::new(m.title.clone(), (10, 6), (FONT, 16).into_font().color(&BLACK)))
            .map_err(|e| e.to_string())?;
        top.draw(&Text::new(m.subtitle.clone(), (10, 26), (FONT, 13).into_font().color(&RGBColor(90, 90, 90))))
            .map_err(|e| e.to_string())?;
        let mut chart = ChartBuilder::on(&body)
            .margin(6)
            .build_cartesian_2d(-1.2f64..1.2f64, -1.2f64..1.2f64)
            .map_err(|e| e.to_string())?;
        let grey = RGBColor(190, 190, 190);
        // Undeformed gear, light grey.
        for b in &m.bodies {
            if b.shape == Shape::Circle {
                chart
                    .draw_series(LineSeries::new(circle_points(b.centre, b.radius), grey.stroke_width(1)))
                    .map_err(|e| e.to_string())?;
            }
        }
        for b in &m.bodies {
            let col = PALETTE[b.colour % PALETTE.len()];
            let c = (b.centre.0 + b.shift.0, b.centre.1 + b.shift.1);
            match b.shape {
                Shape::Circle => {
                    chart
                        .draw_series(LineSeries::new(circle_points(c, b.radius), col.stroke_width(2)))
                        .map_err(|e| e.to_string())?;
                    // A radial tick shows the rotation.
                    let tick = vec![c, (c.0 + b.radius * b.turn.cos(), c.1 + b.radius * b.turn.sin())];
                    chart.draw_series(LineSeries::new(tick, col.stroke_width(2))).map_err(|e| e.to_string())?;
                }
                Shape::Carrier => {
                    let (s, co) = b.turn.sin_cos();
                    let mut pts: Vec<(f64, f64)> =
                        m.pins.iter().map(|&(x, y)| (c.0 + co * x - s * y, c.1 + s * x + co * y)).collect();
                    let nominal: Vec<(f64, f64)> = m.pins.iter().copied().chain(m.pins.first().copied()).collect();
                    chart.draw_series(LineSeries::new(nominal, grey.stroke_width(1))).map_err(|e| e.to_string())?;
                    if let Some(&p) = pts.first() {
                        pts.push(p);
                    }
                    for &p in &pts {
                        chart
                            .draw_series(LineSeries::new(vec![c, p], col.stroke_width(1)))
                            .map_err(|e| e.to_string())?;
                    }
                    chart.draw_series(LineSeries::new(pts, col.stroke_width(2))).map_err(|e| e.to_string())?;
                    chart.draw_series(std::iter::once(Circle::new(c, 3, col.filled()))).map_err(|e| e.to_string())?;
                }
            }
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(())
}

fn nice_range(lo: f64, hi: f64) -> (f64, f64) {
    if !(lo.is_finite() && hi.is_finite()) {
        return (0.0, 1.0);
    }
    if hi - lo <= 0.0 {
        let d = if lo == 0.0 { 1.0 } else { lo.abs() * 0.1 };
        return (lo - d, hi + d);
    }
    let pad = 0.05 * (hi - lo);
    (lo - pad, hi + pad)
}

/// Columns a long line is reduced to before drawing (about twice the plot area's width in pixels).
const DECIMATE_COLUMNS: usize = 1200;

/// A long line reduced to what a figure can show, keeping its shape: per column of the x range the first,
/// lowest, highest and last point, in order. Lines of at most 4 points per column are drawn whole; the
/// data CSV beside the figure keeps every point.
pub fn decimate(run: Vec<(f64, f64)>, (x0, x1): (f64, f64), columns: usize) -> Vec<(f64, f64)> {
    if run.len() <= 4 * columns || x1.partial_cmp(&x0) != Some(std::cmp::Ordering::Greater) {
        return run;
    }
    let col = |x: f64| (((x - x0) / (x1 - x0) * columns as f64).floor().max(0.0) as usize).min(columns - 1);
    let mut out = Vec::with_capacity(4 * columns);
    let mut i = 0;
    while i < run.len() {
        let c = col(run[i].0);
        let mut j = i;
        while j + 1 < run.len() && col(run[j + 1].0) == c {
            j += 1;
        }
        let bucket = &run[i..=j];
        let lo = (0..bucket.len()).min_by(|&a, &b| bucket[a].1.total_cmp(&bucket[b].1)).unwrap_or(0);
        let hi = (0..bucket.len()).max_by(|&a, &b| bucket[a].1.total_cmp(&bucket[b].1)).unwrap_or(0);
        let mut keep = vec![0, lo, hi, bucket.len() - 1];
        keep.sort_unstable();
        keep.dedup();
        out.extend(keep.into_iter().map(|k| bucket[k]));
        i = j + 1;
    }
    out
}

fn xy(p: &XyPlot, out: &mut String) -> DrawResult {
    let pts = p.series.iter().flat_map(|s| s.points.iter()).filter(|(x, y)| x.is_finite() && y.is_finite());
    let (mut x0, mut x1, mut y0, mut y1) = (f64::INFINITY, f64::NEG_INFINITY, f64::INFINITY, f64::NEG_INFINITY);
    for &(x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    let (x0, x1) = p.x_range.unwrap_or_else(|| nice_range(x0, x1));
    let (y0, y1) = p.y_range.unwrap_or_else(|| nice_range(y0.min(0.0), y1));
    {
        let root = SVGBackend::with_string(out, (640, 420)).into_drawing_area();
        let mut chart = ChartBuilder::on(&root)
            .caption(&p.title, (FONT, 17))
            .margin(12)
            .x_label_area_size(44)
            .y_label_area_size(64)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(|e| e.to_string())?;
        let (xs, ys) = (x1 - x0, y1 - y0);
        let whole = p.x_integer;
        let fx = move |v: &f64| if whole && (v - v.round()).abs() > 1e-9 { String::new() } else { tick_label(*v, xs) };
        let fy = move |v: &f64| tick_label(*v, ys);
        chart
            .configure_mesh()
            .x_label_formatter(&fx)
            .y_label_formatter(&fy)
            .x_desc(&p.x_label)
            .y_desc(&p.y_label)
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 14))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|e| e.to_string())?;
        // Labels of markers, reference lines and marks are placed in pixels, each moved down (then up)
        // until its box overlaps no label placed before it (markers' labels at f_c and f_s no longer
        // overprint each other).
        let area = chart.plotting_area().get_pixel_range();
        let mut placed = Placer { boxes: Vec::new(), y_range: (area.1.start, area.1.end) };
        let mut labels: Vec<(String, (i32, i32), RGBColor)> = Vec::new();
        let grey = RGBColor(150, 150, 150);
        for (x, label) in &p.markers {
            if *x < x0 || *x > x1 {
                continue;
            }
            chart
                .draw_series(LineSeries::new(vec![(*x, y0), (*x, y1)], grey.stroke_width(1)))
                .map_err(|e| e.to_string())?;
            if !label.is_empty() {
                let (px, py) = chart.backend_coord(&(*x, y1));
                let w = text_width(label, 10);
                labels.push((label.clone(), placed.place((px + 2, py + 2), w, 12), grey));
            }
        }
        for l in &p.lines {
            let Some((a, b)) = clip_segment(l.from, l.to, (x0, x1), (y0, y1)) else { continue };
            let col = PALETTE[l.colour % PALETTE.len()];
            let (dash, gap) = DASHES[l.dash % DASHES.len()];
            chart
                .draw_series(DashedLineSeries::new(vec![a, b], dash, gap, col.stroke_width(2)))
                .map_err(|e| e.to_string())?;
            // The label where the line leaves the frame (or ends), pulled inside: left of the right edge,
            // below the top edge.
            let (px, py) = chart.backend_coord(&b);
            let w = text_width(&l.name, 11);
            let at_right = (b.0 - x1).abs() <= 1e-9 * (x1 - x0).abs().max(1e-300);
            let want = if at_right { (px - w - 4, py - 14) } else { (px + 3, py + 3) };
            labels.push((l.name.clone(), placed.place(want, w, 13), col));
        }
        for s in &p.series {
            let col = PALETTE[s.colour % PALETTE.len()];
            let data: Vec<(f64, f64)> = runs_inside(&s.points, (x0, x1), (y0, y1)).into_iter().flatten().collect();
            if matches!(s.style, Style::Line | Style::LinePoints) {
                for (k, run) in clip_polyline(&s.points, (x0, x1), (y0, y1)).into_iter().enumerate() {
                    let run = if s.style == Style::Line { decimate(run, (x0, x1), DECIMATE_COLUMNS) } else { run };
                    let a = chart.draw_series(LineSeries::new(run, col.stroke_width(2))).map_err(|e| e.to_string())?;
                    if k == 0 && !s.name.is_empty() {
                        a.label(s.name.clone())
                            .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 16, y)], col.stroke_width(2)));
                    }
                }
            }
            if matches!(s.style, Style::Points | Style::LinePoints | Style::Dots) {
                let r = if s.style == Style::Dots { 2 } else { 4 };
                let ann = chart
                    .draw_series(data.iter().map(|&q| Circle::new(q, r, col.filled())))
                    .map_err(|e| e.to_string())?;
                if matches!(s.style, Style::Points | Style::Dots) && !s.name.is_empty() {
                    ann.label(s.name.clone()).legend(move |(x, y)| Circle::new((x + 8, y), 4, col.filled()));
                }
            }
            let stroke = col.stroke_width(2);
            let ann = match s.style {
                Style::Hollow => Some(
                    chart.draw_series(data.iter().map(|&q| Circle::new(q, 5, stroke))).map_err(|e| e.to_string())?,
                ),
                Style::Cross => {
                    Some(chart.draw_series(data.iter().map(|&q| Cross::new(q, 4, stroke))).map_err(|e| e.to_string())?)
                }
                Style::Diamond => Some(
                    chart
                        .draw_series(data.iter().map(|&q| {
                            EmptyElement::at(q)
                                + PathElement::new(vec![(0, -7), (7, 0), (0, 7), (-7, 0), (0, -7)], stroke)
                        }))
                        .map_err(|e| e.to_string())?,
                ),
                _ => None,
            };
            if let (Some(ann), false) = (ann, s.name.is_empty()) {
                let style = s.style;
                ann.label(s.name.clone()).legend(move |(x, y)| -> DynElement<'static, SVGBackend, (i32, i32)> {
                    let c = (x + 8, y);
                    match style {
                        Style::Hollow => Circle::new(c, 5, stroke).into_dyn(),
                        Style::Cross => Cross::new(c, 4, stroke).into_dyn(),
                        _ => PathElement::new(
                            vec![(c.0, c.1 - 7), (c.0 + 7, c.1), (c.0, c.1 + 7), (c.0 - 7, c.1), (c.0, c.1 - 7)],
                            stroke,
                        )
                        .into_dyn(),
                    }
                });
            }
        }
        let ink = RGBColor(20, 20, 20);
        for m in &p.marks {
            if !(m.at.0 >= x0 && m.at.0 <= x1 && m.at.1 >= y0 && m.at.1 <= y1) {
                continue;
            }
            chart.draw_series(std::iter::once(Circle::new(m.at, 6, ink.stroke_width(2)))).map_err(|e| e.to_string())?;
            let (px, py) = chart.backend_coord(&m.at);
            let w = text_width(&m.label, 11);
            labels.push((m.label.clone(), placed.place((px + 7, py - 16), w, 13), ink));
        }
        for (text, at, col) in labels {
            let size = if col == grey { 10 } else { 11 };
            root.draw(&Text::new(text, at, (FONT, size).into_font().color(&col))).map_err(|e| e.to_string())?;
        }
        let named = p.series.iter().filter(|s| !s.name.is_empty()).count();
        if p.legend && named > 1 && named <= 16 {
            chart
                .configure_series_labels()
                .position(SeriesLabelPosition::UpperLeft)
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(200, 200, 200))
                .label_font((FONT, 13))
                .draw()
                .map_err(|e| e.to_string())?;
        }
        root.present().map_err(|e| e.to_string())?;
    }
    Ok(())
}

/// HTML-escapes text (for the few places that write markup outside the templates).
pub fn escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&#39;"),
            c => out.push(c),
        }
    }
    out
}

/// The numbers a plot shows, as a tidy CSV: one row per point (`series`, x, y) for a chart, one row per
/// body for a mode-shape drawing.
pub fn data_csv(p: &Plot) -> String {
    let mut out = String::new();
    match p {
        Plot::Xy(x) => {
            let (xs, ys) = (num::snake(&x.x_label), num::snake(&x.y_label));
            let ys = if ys == xs { format!("{ys}_y") } else { ys };
            out.push_str(&format!("series,{xs},{ys}\n"));
            let mut row = |name: &str, (a, b): (f64, f64)| {
                out.push_str(&format!("{},{},{}\n", num::csv_cell(name), num::data_cell(a), num::data_cell(b)))
            };
            for s in &x.series {
                // A point with neither coordinate is a break in the line, not data.
                for &p in s.points.iter().filter(|p| p.0.is_finite() || p.1.is_finite()) {
                    row(&s.name, p);
                }
            }
            for l in &x.lines {
                row(&l.name, l.from);
                row(&l.name, l.to);
            }
            for m in &x.marks {
                row(&format!("mark {}", m.label), m.at);
            }
        }
        Plot::ModeShape(m) => {
            out.push_str("body,centre_x,centre_y,radius,shift_x,shift_y,turn_rad\n");
            for b in &m.bodies {
                out.push_str(&format!(
                    "{},{},{},{},{},{},{}\n",
                    num::csv_cell(&b.name),
                    num::data_cell(b.centre.0),
                    num::data_cell(b.centre.1),
                    num::data_cell(b.radius),
                    num::data_cell(b.shift.0),
                    num::data_cell(b.shift.1),
                    num::data_cell(b.turn)
                ));
            }
        }
    }
    out
}

#[cfg(test)]
mod clip_tests {
    use super::{clip_polyline, clip_segment, tick_label};

    #[test]
    fn tick_labels_never_read_minus_zero_and_use_engineering_form_for_large_values() {
        assert_eq!(tick_label(-0.0, 1.0), "0");
        assert_eq!(tick_label(-1e-17, 0.4), "0");
        assert_eq!(tick_label(0.25, 1.0), "0.25");
        assert_eq!(tick_label(400.0, 400.0), "400");
        assert_eq!(tick_label(1500.0, 2000.0), "1500");
        assert_eq!(tick_label(1.05e7, 1e6), "1.05×10⁷");
        assert_eq!(tick_label(2e-4, 5e-4), "2.0×10⁻⁴");
        assert_eq!(tick_label(142.5, 45.0), "142.5");
    }

    #[test]
    fn a_line_that_leaves_the_frame_is_cut_at_its_edge_never_dropped() {
        let w = ((0.0, 10.0), (0.0, 10.0));
        // 1× line from (0, 0) to (100, 50): leaves through the right edge at y = 5.
        assert_eq!(clip_segment((0.0, 0.0), (100.0, 50.0), w.0, w.1), Some(((0.0, 0.0), (10.0, 5.0))));
        // Steep line: leaves through the top at x = 1.
        assert_eq!(clip_segment((0.0, 0.0), (100.0, 1000.0), w.0, w.1), Some(((0.0, 0.0), (1.0, 10.0))));
        // Both ends outside, crossing the frame.
        assert_eq!(clip_segment((-5.0, 5.0), (15.0, 5.0), w.0, w.1), Some(((0.0, 5.0), (10.0, 5.0))));
        assert_eq!(clip_segment((20.0, 0.0), (30.0, 5.0), w.0, w.1), None);
        // A curve that goes out and comes back is two runs, each reaching the edge.
        let runs = clip_polyline(&[(0.0, 5.0), (5.0, 15.0), (10.0, 5.0)], w.0, w.1);
        assert_eq!(runs, vec![vec![(0.0, 5.0), (2.5, 10.0)], vec![(7.5, 10.0), (10.0, 5.0)]]);
        // A curve inside stays one run with every point.
        assert_eq!(clip_polyline(&[(1.0, 1.0), (2.0, 2.0), (3.0, 1.0)], w.0, w.1).len(), 1);
        assert!(clip_polyline(&[(1.0, f64::NAN), (2.0, 2.0)], w.0, w.1).is_empty());
    }
}

#[cfg(test)]
mod decimate_tests {
    use super::decimate;

    #[test]
    fn a_long_line_keeps_its_extremes_and_ends() {
        let run: Vec<(f64, f64)> = (0..100_000)
            .map(|i| (i as f64, ((i * 7919) % 1000) as f64 - if i == 51_234 { 5000.0 } else { 0.0 }))
            .collect();
        let d = decimate(run.clone(), (0.0, 100_000.0), 500);
        assert!(d.len() <= 2000 && d.len() >= 500, "{}", d.len());
        assert_eq!(d.first(), run.first());
        assert_eq!(d.last(), run.last());
        assert!(d.contains(&(51_234.0, run[51_234].1)), "the spike is lost");
        let max = run.iter().map(|p| p.1).fold(f64::MIN, f64::max);
        assert!(d.iter().any(|p| p.1 == max));
        assert!(d.windows(2).all(|w| w[0].0 < w[1].0), "order kept");
        let short: Vec<(f64, f64)> = (0..100).map(|i| (i as f64, 0.0)).collect();
        assert_eq!(decimate(short.clone(), (0.0, 100.0), 500), short);
    }
}
