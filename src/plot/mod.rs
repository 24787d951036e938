//! Figures as plain data, and the one SVG writer (plotters, SVG backend only: no font metrics, so the
//! output is byte-identical on every machine).

use crate::num;
use plotters::prelude::*;

/// Colours, one per mode type (and reused for series), consistent across every figure of a report.
pub const PALETTE: [RGBColor; 8] = [
    RGBColor(31, 119, 180),
    RGBColor(214, 39, 40),
    RGBColor(44, 160, 44),
    RGBColor(148, 103, 189),
    RGBColor(255, 127, 14),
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
        }
    }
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
        chart
            .configure_mesh()
            .x_desc(&p.x_label)
            .y_desc(&p.y_label)
            .label_style((FONT, 13))
            .axis_desc_style((FONT, 14))
            .light_line_style(RGBColor(235, 235, 235))
            .draw()
            .map_err(|e| e.to_string())?;
        for (x, label) in &p.markers {
            if *x < x0 || *x > x1 {
                continue;
            }
            let grey = RGBColor(150, 150, 150);
            chart
                .draw_series(LineSeries::new(vec![(*x, y0), (*x, y1)], grey.stroke_width(1)))
                .map_err(|e| e.to_string())?;
            if !label.is_empty() {
                chart
                    .draw_series(std::iter::once(Text::new(
                        label.clone(),
                        (*x, y1),
                        (FONT, 10).into_font().color(&grey),
                    )))
                    .map_err(|e| e.to_string())?;
            }
        }
        for s in &p.series {
            let col = PALETTE[s.colour % PALETTE.len()];
            let runs = runs_inside(&s.points, (x0, x1), (y0, y1));
            let data: Vec<(f64, f64)> = runs.iter().flatten().copied().collect();
            if matches!(s.style, Style::Line | Style::LinePoints) {
                for (k, run) in runs.into_iter().enumerate() {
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
        }
        let named = p.series.iter().filter(|s| !s.name.is_empty()).count();
        if named > 1 && named <= 16 {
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
            for s in &x.series {
                for (a, b) in &s.points {
                    out.push_str(&format!(
                        "{},{},{}\n",
                        num::csv_cell(&s.name),
                        num::data_cell(*a),
                        num::data_cell(*b)
                    ));
                }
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
