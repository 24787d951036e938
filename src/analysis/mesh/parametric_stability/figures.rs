//! The stability maps (growth rate over speed × stiffness variation, shaded where unstable) and the
//! growth-rate curve at the largest variation.

use super::{Phasing, Point, Resonance, Results};
use crate::plot::{Plot, Raster, Series, Style, XyPlot};

/// The stability map(s) — the phased gear, and below it the gear with every planet in phase where that was
/// computed, on one speed axis and one colour scale — and the growth-rate curve.
pub(super) fn charts(r: &Results, sup: &[(f64, f64, Resonance)], x_label: &str, per: Option<f64>) -> (Plot, XyPlot) {
    let pct = |v: f64| 100.0 * v;
    let to_x = |f: f64| per.map_or(f, |p| f * p);
    let top = r.variation.last().copied().unwrap_or(0.0);
    let xs: Vec<f64> = r.mesh_frequency_hz.iter().map(|f| to_x(*f)).collect();
    let fr = (xs[0], *xs.last().unwrap_or(&1.0));
    // Growth rate where unstable, nothing (white) where stable: the tongues.
    let cells = |ch: &[Vec<Point>]| -> Vec<Vec<f64>> {
        ch.iter().map(|row| row.iter().map(|p| if p.unstable { p.growth_rate_per_s } else { f64::NAN }).collect()).collect()
    };
    let highest = |ch: &[Vec<Point>]| ch.iter().flatten().filter(|p| p.unstable).map(|p| p.growth_rate_per_s).fold(0.0, f64::max);
    let hi = highest(&r.chart).max(r.in_phase_chart.as_deref().map_or(0.0, highest)).max(1e-9);
    let ys: Vec<f64> = r.variation.iter().map(|v| pct(*v)).collect();
    // Vertical lines at the primary resonances 2·f_i (k = 1) that a region of either chart lies at: the
    // strongest instabilities; the others are named in the table.
    let mut primary: Vec<(f64, String)> = r
        .regions
        .iter()
        .map(|g| &g.resonance)
        .chain(sup.iter().map(|(_, _, res)| res))
        .filter(|res| res.i == res.j && res.k == 1)
        .map(|res| (to_x(res.mesh_frequency_hz), format!("2·f{}", res.i)))
        .filter(|(x, _)| *x >= fr.0 && *x <= fr.1)
        .collect();
    primary.sort_by(|a, b| a.0.total_cmp(&b.0));
    primary.dedup_by(|a, b| a.1 == b.1);
    let map = |title: &str, ch: &[Vec<Point>]| {
        // An empty series keeps the panel's ranges and kind; the raster carries the data.
        let mut p = XyPlot::new(title, x_label, "Stiffness variation (%)", vec![Series { name: String::new(), colour: 0, points: vec![(fr.0, 0.0)], style: Style::Dots }]);
        p.x_range = Some(fr);
        let dy = if ys.len() > 1 { 0.5 * (ys[1] - ys[0]) } else { 1.0 };
        p.y_range = Some(((ys[0] - dy).max(0.0), pct(top) + dy));
        p.raster = Some(Box::new(Raster { label: "Growth rate where unstable (1/s)".into(), x: xs.clone(), y: ys.clone(), values: cells(ch), range: (hi, 0.0) }));
        p.markers = primary.clone();
        p.legend = false;
        p
    };
    let phased = match r.phasing {
        Phasing::Mesh => "Stability map, mesh phasing",
        Phasing::InPhase => "Stability map",
    };
    let plot = match &r.in_phase_chart {
        Some(ip) => Plot::Stack(vec![map(phased, &r.chart), map("With every planet in phase", ip)]),
        None => Plot::Xy(map(phased, &r.chart)),
    };
    let last = r.variation.len() - 1;
    let mut growth = vec![Series {
        name: match r.phasing {
            Phasing::Mesh => "mesh phasing".into(),
            Phasing::InPhase => "in phase".into(),
        },
        colour: 0,
        points: xs.iter().zip(&r.chart[last]).map(|(x, p)| (*x, p.growth_rate_per_s)).collect(),
        style: Style::Line,
    }];
    if let Some(ip) = &r.in_phase_chart {
        growth.push(Series { name: "planets in phase".into(), colour: 1, points: xs.iter().zip(&ip[last]).map(|(x, p)| (*x, p.growth_rate_per_s)).collect(), style: Style::Line });
    }
    let lo = growth.iter().flat_map(|s| s.points.iter().map(|p| p.1)).fold(0.0, f64::min);
    let hi = growth.iter().flat_map(|s| s.points.iter().map(|p| p.1)).fold(0.0, f64::max);
    let mut rate = XyPlot::new(format!("Floquet growth rate at {:.0} % variation", pct(top)), x_label, "Growth rate ln|μ|max·f_mesh (1/s)", growth);
    rate.x_range = Some(fr);
    rate.y_range = Some((lo * 1.05 - 1e-9, hi * 1.05 + 1e-9));
    (plot, rate)
}

/// What the stability map shows.
pub(super) fn chart_caption(r: &Results) -> String {
    format!(
        "Stability map: the growth rate ln|μ|max·f_mesh of the response where some Floquet multiplier lies outside the unit circle (darker: faster growth; white: stable), over {} × stiffness variation on the computed grid ({} × {} points){}; vertical lines at the primary resonances 2·f_i of the unstable regions (every region's resonance is in the table)",
        if r.carrier_rpm.is_some() { "carrier speed" } else { "mesh frequency" },
        r.mesh_frequency_hz.len(),
        r.variation.len(),
        match (&r.in_phase_chart, r.phasing) {
            (Some(_), _) => "; above with the planets phased by the tooth counts, below with every planet in phase, on one colour scale",
            (None, Phasing::Mesh) => ", planets phased by the tooth counts",
            (None, Phasing::InPhase) => ", planets in phase",
        }
    )
}

/// Where every point of the grid is stable, the margin in words: the largest growth rate (the slowest
/// decay) and where it is; nothing otherwise.
pub(super) fn margin_text(r: &Results, x_label: &str, per: Option<f64>) -> String {
    let points = r.chart.iter().enumerate().flat_map(|(vi, row)| row.iter().enumerate().map(move |(fi, p)| (vi, fi, p)));
    if r.chart.iter().flatten().any(|p| p.unstable) {
        return String::new();
    }
    let Some((vi, fi, p)) = points.max_by(|a, b| a.2.growth_rate_per_s.total_cmp(&b.2.growth_rate_per_s)) else { return String::new() };
    let at = per.map_or(r.mesh_frequency_hz[fi], |q| r.mesh_frequency_hz[fi] * q);
    let unit = if x_label.contains("rpm") { "rpm" } else { "Hz" };
    format!(
        " Every point of the grid is stable: the slowest decay, the margin, is a growth rate of {} 1/s (|μ| = {}) at {} {unit} and {:.1} % variation.",
        crate::num::sig(p.growth_rate_per_s, 3),
        crate::num::fixed(p.max_multiplier, 6),
        crate::num::short(at),
        100.0 * r.variation[vi]
    )
}
