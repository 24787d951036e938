//! Figures as plain data, and their SVG: [`chart`] lays charts and mode shapes out, [`svg`] is the one
//! place that writes SVG markup (fractional coordinates, `viewBox`, system fonts; no font metrics are
//! needed, so the output is byte-identical on every machine).
//!
//! plotters was the first writer; it was replaced because its SVG backend takes whole-pixel coordinates
//! (enlarged curves were staircases), a log axis needs a different chart type, and it has no animation.

mod chart;
pub mod svg;

use crate::num;
pub use chart::{sequential, PALETTE};

/// A figure.
#[derive(Debug, Clone)]
// A report holds tens of plots, each built once and rendered once: the size of the chart variant costs
// nothing worth boxing it for.
#[allow(clippy::large_enum_variant)]
pub enum Plot {
    /// A drawing of the gear displaced by a mode.
    ModeShape(ModeShape),
    /// An x–y chart.
    Xy(XyPlot),
    /// Charts stacked on the first one's x axis (a Bode plot: magnitude above, phase below).
    Stack(Vec<XyPlot>),
    /// A matrix of values in [0, 1] as coloured cells (a MAC matrix).
    Matrix(MatrixPlot),
}

/// A matrix of values in [0, 1] drawn as cells on a sequential colour scale, with a colour bar; the value
/// is written in each cell where it fits.
#[derive(Debug, Clone, PartialEq)]
pub struct MatrixPlot {
    /// Title.
    pub title: String,
    /// What the columns are, e.g. "Model mode".
    pub x_label: String,
    /// What the rows are.
    pub y_label: String,
    /// Column labels (short: a number).
    pub columns: Vec<String>,
    /// Row labels.
    pub rows: Vec<String>,
    /// `values[row][column]`, each in [0, 1] (NaN: no value, drawn blank).
    pub values: Vec<Vec<f64>>,
    /// The colour bar's label, e.g. "MAC".
    pub scale_label: String,
    /// Cells outlined as chosen (row, column): the pairs of a correlation.
    pub marked: Vec<(usize, usize)>,
}

impl Plot {
    /// Whether the plot draws anything: a chart with no finite point inside its ranges is an empty panel
    /// and is not drawn.
    pub fn shows_data(&self) -> bool {
        match self {
            Plot::ModeShape(m) => !m.bodies.is_empty(),
            Plot::Xy(p) => p.shows_data(),
            Plot::Stack(v) => v.iter().any(XyPlot::shows_data),
            Plot::Matrix(m) => m.values.iter().any(|r| r.iter().any(|v| v.is_finite())),
        }
    }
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
    /// A small open triangle above the point (a peak of a curve).
    Peak,
}

/// A sequential colour scale for the series of a chart (one value per series, e.g. the carrier speed of
/// each set of poles), drawn as a colour bar beside the chart instead of a legend.
#[derive(Debug, Clone, PartialEq)]
pub struct Shades {
    /// The scale's label with unit, e.g. "Carrier speed (rpm)".
    pub label: String,
    /// One value per series.
    pub values: Vec<f64>,
}

impl Shades {
    /// The range of the values.
    pub fn range(&self) -> (f64, f64) {
        let lo = self.values.iter().copied().filter(|v| v.is_finite()).fold(f64::INFINITY, f64::min);
        let hi = self.values.iter().copied().filter(|v| v.is_finite()).fold(f64::NEG_INFINITY, f64::max);
        if lo.is_finite() {
            (lo, hi)
        } else {
            (0.0, 1.0)
        }
    }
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

/// The colour of a reference drawn under the data in light grey (the golden curves of a difference
/// report), in place of a [`PALETTE`] index.
pub const GOLDEN: usize = usize::MAX;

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
    /// Logarithmic x axis (positive values only; others break the line).
    pub x_log: bool,
    /// Logarithmic y axis.
    pub y_log: bool,
    /// A colour scale over the series instead of palette colours and a legend.
    pub shades: Option<Shades>,
    /// The s-plane grid of a pole map (lines of constant damping ratio, arcs of constant |s|).
    pub s_plane: bool,
    /// A curve drawn behind the data in light grey on its own axis at the right (the summed FRF behind a
    /// stabilisation diagram).
    pub backdrop: Option<Backdrop>,
    /// A colour map filling the data window under the series (a speed–frequency map), with its colour bar.
    pub raster: Option<Box<Raster>>,
    /// One unit on x as long as one on y (a Nyquist plot, where a circle must stay a circle): the ranges
    /// are widened about the data's centre, never narrowed (single panels on linear axes).
    pub equal_aspect: bool,
    /// Legend entries standing for families of series or lines (a Campbell diagram's mode types and
    /// excitation families), drawn in place of the per-series legend: (label, style, colour index).
    pub key: Vec<(String, Style, usize)>,
    /// Shaded intervals of x under the data (an operating speed range), each named at its top.
    pub bands: Vec<Band>,
    /// A second x axis along the top of the first panel, in a unit proportional to x (the mesh frequency
    /// over the carrier speed of a Campbell diagram).
    pub top_axis: Option<Box<TopAxis>>,
}

/// A shaded interval of x.
#[derive(Debug, Clone, PartialEq)]
pub struct Band {
    /// Where it starts and ends, in x.
    pub from: f64,
    /// Its end.
    pub to: f64,
    /// Its name, written inside at the top, e.g. "operating range".
    pub label: String,
}

/// A second x axis: the value `scale`·x at each tick, with its own label and unit.
#[derive(Debug, Clone, PartialEq)]
pub struct TopAxis {
    /// Its label with unit, e.g. "Mesh frequency (Hz)".
    pub label: String,
    /// Its value per unit of x.
    pub scale: f64,
}

/// A colour map of values on a regular grid: cell centres `x` (columns) and `y` (rows, ascending), drawn
/// on the sequential scale from `range.0` (dark) to `range.1` (light).
#[derive(Debug, Clone, PartialEq)]
pub struct Raster {
    /// The colour bar's label with unit, e.g. "Acceleration (dB re 1 m/s²)".
    pub label: String,
    /// Column centres, ascending.
    pub x: Vec<f64>,
    /// Row centres, ascending.
    pub y: Vec<f64>,
    /// values[row][column].
    pub values: Vec<Vec<f64>>,
    /// The values at the two ends of the scale (below and above are clipped).
    pub range: (f64, f64),
}

/// A curve behind a chart's data, on its own right-hand axis.
#[derive(Debug, Clone, PartialEq)]
pub struct Backdrop {
    /// Its axis label with unit, e.g. "Summed FRF (dB re 1 m/N)".
    pub label: String,
    /// The curve, in the chart's x and its own y.
    pub points: Vec<(f64, f64)>,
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
            x_log: false,
            y_log: false,
            shades: None,
            s_plane: false,
            backdrop: None,
            raster: None,
            equal_aspect: false,
            key: Vec::new(),
            bands: Vec::new(),
            top_axis: None,
        }
    }

    /// Whether a finite point of a series lies inside the chart's ranges (where they are fixed).
    pub fn shows_data(&self) -> bool {
        let inside = |v: f64, r: Option<(f64, f64)>, log: bool| {
            v.is_finite() && (!log || v > 0.0) && r.is_none_or(|(a, b)| v >= a.min(b) && v <= a.max(b))
        };
        self.raster.as_ref().is_some_and(|r| r.values.iter().flatten().any(|v| v.is_finite()))
            || self
                .series
                .iter()
                .flat_map(|s| s.points.iter())
                .any(|&(x, y)| inside(x, self.x_range, self.x_log) && inside(y, self.y_range, self.y_log))
    }

    /// The x values span more than two decades (a log axis reads better).
    pub fn spans_decades(values: impl IntoIterator<Item = f64>) -> bool {
        let (lo, hi) = values
            .into_iter()
            .filter(|v| v.is_finite() && *v > 0.0)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| (a.min(v), b.max(v)));
        lo.is_finite() && hi / lo > 100.0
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
    // An axis of one value (a Campbell at one speed) has no span: the value's own size stands for it.
    let span = if span.is_finite() && span.abs() > 0.0 {
        span
    } else if v != 0.0 {
        v.abs()
    } else {
        1.0
    };
    // Rounded to a hundredth of the finest tick spacing plotters uses (about a fiftieth of the span), so
    // rounding noise (1e-17 for 0) never shows, then trailing zeros dropped; never more than 17 decimals
    // (what an f64 holds).
    let step = (span.abs() / 50.0).max(f64::MIN_POSITIVE);
    let unit = 10f64.powi(step.log10().floor() as i32 - 1);
    let decimals = ((-(unit.log10().round())).max(0.0) as usize).min(17);
    let big = v.abs().max(span.abs());
    if v != 0.0 && !(1e-3..1e5).contains(&big) {
        let e = v.abs().log10().floor() as i32;
        let digits = ((e as f64 - (span.abs() / 10.0).max(f64::MIN_POSITIVE).log10().floor()).max(0.0) as usize).min(6);
        let m = v / 10f64.powi(e);
        let m = format!("{m:.digits$}");
        return format!("{m}×10{}", superscript(e));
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

/// The window of a zoom panel around `points`: their bounding box widened on each side by 15 % of its
/// size on that axis, and at least by `rel` × the largest |point| (so one point gets a neighbourhood); a
/// box that stays above 0 on y keeps 0 as its floor. `None` for no finite point.
pub fn zoom_window(points: &[(f64, f64)], rel: f64) -> Option<((f64, f64), (f64, f64))> {
    let pts: Vec<&(f64, f64)> = points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()).collect();
    let first = pts.first()?;
    let (mut x0, mut x1, mut y0, mut y1) = (first.0, first.0, first.1, first.1);
    let mut size = 0.0f64;
    for p in &pts {
        x0 = x0.min(p.0);
        x1 = x1.max(p.0);
        y0 = y0.min(p.1);
        y1 = y1.max(p.1);
        size = size.max(p.0.hypot(p.1));
    }
    let min = (rel * size).max(f64::MIN_POSITIVE.sqrt());
    let hx = (0.15 * (x1 - x0)).max(min);
    let hy = (0.15 * (y1 - y0)).max(min);
    Some(((x0 - hx, x1 + hx), ((y0 - hy).max(if y0 >= 0.0 { 0.0 } else { f64::NEG_INFINITY }), y1 + hy)))
}

/// An exponent in superscript digits.
pub(crate) fn superscript(e: i32) -> String {
    e.to_string()
        .chars()
        .map(|c| match c {
            '-' => '⁻',
            d => ['⁰', '¹', '²', '³', '⁴', '⁵', '⁶', '⁷', '⁸', '⁹'][d.to_digit(10).unwrap_or(0) as usize],
        })
        .collect()
}

/// Dash and gap lengths (px) of the reference lines' patterns.
const DASHES: [(f64, f64); 6] = [(10.0, 4.0), (4.0, 3.0), (14.0, 5.0), (2.0, 3.0), (7.0, 2.0), (20.0, 6.0)];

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

/// Renders a plot to an SVG string.
pub fn svg(plot: &Plot) -> String {
    chart::render(plot)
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

/// HTML-escapes text (for the few places that write markup outside the templates).
pub fn escape(s: &str) -> String {
    svg::escape(s)
}

/// The numbers a plot shows, as a tidy CSV: one row per point (`series`, x, y) for a chart, one row per
/// body for a mode-shape drawing.
#[allow(clippy::too_many_lines)] // 85 lines: to be split (issue #34, item 7)
pub fn data_csv(p: &Plot) -> String {
    let mut out = String::new();
    match p {
        Plot::Xy(_) | Plot::Stack(_) => {
            let panels: Vec<&XyPlot> = match p {
                Plot::Xy(x) => vec![x],
                Plot::Stack(v) => v.iter().collect(),
                Plot::ModeShape(_) | Plot::Matrix(_) => unreachable!("matched above"),
            };
            // One y column per panel (a Bode plot: magnitude and phase); a row fills its panel's column.
            let xs = panels.first().map_or("x".to_string(), |x| num::snake(&x.x_label));
            let mut ys: Vec<String> = Vec::new();
            for x in &panels {
                let mut y = num::snake(&x.y_label);
                while y == xs || ys.contains(&y) {
                    y.push_str("_y");
                }
                ys.push(y);
            }
            let raster = panels.first().and_then(|x| x.raster.as_ref());
            // A colour map's value gets its own last column.
            let extra = raster.map(|r| format!(",{}", num::snake(&r.label))).unwrap_or_default();
            out.push_str(&format!("series,{xs},{}{extra}\n", ys.join(",")));
            let width = ys.len() + usize::from(raster.is_some());
            let mut row = |k: usize, name: &str, (a, b): (f64, f64)| {
                let cells: Vec<String> =
                    (0..width).map(|j| if j == k { num::data_cell(b) } else { String::new() }).collect();
                out.push_str(&format!("{},{},{}\n", num::csv_cell(name), num::data_cell(a), cells.join(",")))
            };
            for (k, x) in panels.iter().enumerate() {
                for s in &x.series {
                    // A point with neither coordinate is a break in the line, not data.
                    for &p in s.points.iter().filter(|p| p.0.is_finite() || p.1.is_finite()) {
                        row(k, &s.name, p);
                    }
                }
                for l in &x.lines {
                    row(k, &l.name, l.from);
                    row(k, &l.name, l.to);
                }
                for m in &x.marks {
                    row(k, &format!("mark {}", m.label), m.at);
                }
            }
            // A colour map's cells: x, the first panel's y, and the value in the last column.
            if let Some(r) = raster {
                let gap = ",".repeat(ys.len() - 1);
                for (y, vals) in r.y.iter().zip(&r.values) {
                    for (x, v) in r.x.iter().zip(vals) {
                        out.push_str(&format!(
                            "{},{},{}{gap},{}\n",
                            num::csv_cell(&r.label),
                            num::data_cell(*x),
                            num::data_cell(*y),
                            num::data_cell(*v)
                        ));
                    }
                }
            }
        }
        Plot::Matrix(m) => {
            // Row and column headers: the axis names, told apart where they are the same (`…_i`, `…_j`).
            let (mut r, mut c) = (num::snake(&m.y_label), num::snake(&m.x_label));
            if r == c {
                r.push_str("_i");
                c.push_str("_j");
            }
            out.push_str(&format!("{r},{c},{}\n", num::snake(&m.scale_label)));
            for (r, row) in m.rows.iter().zip(&m.values) {
                for (c, v) in m.columns.iter().zip(row) {
                    out.push_str(&format!("{},{},{}\n", num::csv_cell(r), num::csv_cell(c), num::data_cell(*v)));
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
mod clip_tests {
    use super::{clip_polyline, clip_segment, tick_label};

    #[test]
    fn tick_labels_never_read_minus_zero_and_use_engineering_form_for_large_values() {
        assert_eq!(tick_label(-0.0, 1.0), "0");
        // An axis of one value: no span.
        assert_eq!(tick_label(1000.0, 0.0), "1000");
        assert_eq!(tick_label(0.0, 0.0), "0");
        assert_eq!(tick_label(1.5, f64::NAN), "1.5");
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
