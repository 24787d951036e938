//! Figures as the field draws them, checked on the SVGs of the shipped reports: a lint over every figure
//! (no polyline of fewer than two points, no NaN, infinity or `-0` label, no tick label three times, every
//! chart's axes labelled with units), and the Campbell diagram of `test-rig-speed`: every excitation line that passes through a
//! panel is drawn there with its name, and every critical speed of the crossing table inside a panel is
//! circled.

use serde_json::Value;
use std::path::{Path, PathBuf};

fn svgs() -> Vec<PathBuf> {
    let mut out = Vec::new();
    for r in std::fs::read_dir("reports").unwrap() {
        let figures = r.unwrap().path().join("figures");
        let Ok(dirs) = std::fs::read_dir(&figures) else { continue };
        for d in dirs {
            for f in std::fs::read_dir(d.unwrap().path()).unwrap() {
                let p = f.unwrap().path();
                if p.extension().is_some_and(|e| e == "svg") {
                    out.push(p);
                }
            }
        }
    }
    out.sort();
    out
}

/// The texts of an SVG written by plotters (`<text …>\nTEXT\n</text>`).
fn texts(svg: &str) -> Vec<String> {
    svg.split("<text")
        .skip(1)
        .filter_map(|t| Some(t.split_once('>')?.1.split_once("</text>")?.0.trim().to_string()))
        .collect()
}

fn attr<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    element.split_once(&format!(" {name}=\""))?.1.split_once('"').map(|x| x.0)
}

#[test]
fn every_figure_of_every_shipped_report_passes_the_lint() {
    let files = svgs();
    assert!(files.len() > 100, "only {} figures", files.len());
    let mut bad = Vec::new();
    for f in &files {
        let svg = std::fs::read_to_string(f).unwrap();
        for p in svg.split("<polyline").skip(1) {
            let points = attr(p, "points").unwrap_or("");
            if points.split_whitespace().count() < 2 {
                bad.push(format!("{}: a polyline of fewer than two points ({points:?})", f.display()));
            }
        }
        let t = texts(&svg);
        for s in &t {
            if s.contains("NaN")
                || s == "inf"
                || s.contains("-inf")
                || s == "-0"
                || s.starts_with("-0.") && s.trim_start_matches("-0.").chars().all(|c| c == '0')
            {
                bad.push(format!("{}: label {s:?}", f.display()));
            }
        }
        // A tick value may stand on both axes, not three times: more is a duplicated tick label.
        let mut count = std::collections::BTreeMap::new();
        for s in
            t.iter().filter(|s| !s.is_empty() && s.chars().all(|c| c.is_ascii_digit() || "-.×⁻⁰¹²³⁴⁵⁶⁷⁸⁹".contains(c)))
        {
            *count.entry(s.as_str()).or_insert(0) += 1;
        }
        for (s, n) in count.into_iter().filter(|(_, n)| *n > 2) {
            bad.push(format!("{}: tick label {s:?} {n} times", f.display()));
        }
        // A chart (640 × 420) has a title and two axis labels with units in parentheses.
        if svg.starts_with("<svg width=\"640\"") {
            let with_units = t.iter().filter(|s| s.contains('(') && s.ends_with(')')).count();
            if with_units < 2 {
                bad.push(format!("{}: axes without labels with units ({with_units} found)", f.display()));
            }
        }
    }
    assert!(bad.is_empty(), "{} problems:\n{}", bad.len(), bad[..bad.len().min(20)].join("\n"));
}

/// Whether the line f = order·rpm/60 over [s0, s1] passes through the window.
fn meets(order: f64, (s0, s1): (f64, f64), (x0, x1): (f64, f64), (y0, y1): (f64, f64)) -> bool {
    // On [max(s0, x0), min(s1, x1)] the line runs from order·a/60 to order·b/60 (monotone).
    let (a, b) = (s0.max(x0), s1.min(x1));
    if a > b {
        return false;
    }
    let (fa, fb) = (order * a / 60.0, order * b / 60.0);
    fa.min(fb) <= y1 && fa.max(fb) >= y0
}

#[test]
fn the_campbell_diagram_draws_every_excitation_line_and_circles_every_critical_speed() {
    let dir = Path::new("reports/test-rig-speed");
    let r: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap();
    let a = r["analyses"].as_array().unwrap().iter().find(|a| a["kind"] == "campbell").expect("a Campbell analysis");
    let id = a["id"].as_str().unwrap();
    let speeds: Vec<f64> = a["speeds_rpm"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    let span = (speeds[0], *speeds.last().unwrap());
    let lines: Vec<(String, f64)> = a["excitations"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| (l["name"].as_str().unwrap().to_string(), l["carrier_order"].as_f64().unwrap()))
        .collect();
    let names: Vec<&str> = lines.iter().map(|l| l.0.as_str()).collect();
    for want in ["1× carrier", "2× carrier", "3× carrier"] {
        assert!(names.contains(&want), "{names:?}");
    }
    assert!(names.iter().filter(|n| n.contains("× mesh")).count() >= 3, "1×, 2× and 3× mesh: {names:?}");
    let crossings: Vec<(f64, f64)> = a["crossings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| (c["speed_rpm"].as_f64().unwrap(), c["frequency_hz"].as_f64().unwrap()))
        .collect();
    assert!(crossings.len() > 10, "the mesh lines cross the branches");
    let full = (0.0, a["max_frequency_hz"].as_f64().unwrap());
    let z = &a["zoom"];
    let zoom = (
        (z["speed_rpm"][0].as_f64().unwrap(), z["speed_rpm"][1].as_f64().unwrap()),
        (z["frequency_hz"][0].as_f64().unwrap(), z["frequency_hz"][1].as_f64().unwrap()),
    );
    let mut left_the_frame = 0;
    for (k, (x, y)) in [(span, full), zoom].into_iter().enumerate() {
        let svg = std::fs::read_to_string(dir.join(format!("figures/{id}/figure-1-{}.svg", k + 1))).unwrap();
        let t = texts(&svg);
        for (name, order) in &lines {
            if meets(*order, span, x, y) {
                assert!(t.iter().any(|s| s == name), "panel {}: `{name}` is not drawn", k + 1);
            }
            if order * span.1 / 60.0 > y.1 {
                left_the_frame += 1;
            }
        }
        let inside = crossings.iter().filter(|(s, f)| *s >= x.0 && *s <= x.1 && *f >= y.0 && *f <= y.1).count();
        let circles = svg.split("<circle").skip(1).filter(|c| attr(c, "r") == Some("6")).count();
        assert_eq!(circles, inside, "panel {}: every crossing inside it circled", k + 1);
        assert!(inside > 0, "panel {} shows critical speeds", k + 1);
    }
    assert!(left_the_frame >= 3, "the mesh lines leave the frame and are still drawn");
}
