//! Figures as the field draws them, checked on the SVGs of the shipped reports: a lint over every figure
//! (no polyline of fewer than two points, no NaN, infinity or `-0` label, no tick label three times, every
//! chart's axes labelled with units, no two texts overlapping, no legend over plotted points, no empty
//! panel, coordinates with sub-pixel precision in a scalable picture), and the Campbell diagram of `test-rig-speed`: every excitation line that passes through a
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

/// The texts of an SVG (`<text …>TEXT</text>`).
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
        // No axis labels a value twice: the ticks of each axis (x labels are centred, y labels end at the
        // axis; a colour bar has its own group) are distinct.
        for class in ["ticks", "colour-bar"] {
            for g in svg.split(&format!("<g class=\"{class}\">")).skip(1) {
                let body = g.split("</g>").next().unwrap_or("");
                for anchor in ["middle", "end", "start"] {
                    let mut seen = std::collections::BTreeSet::new();
                    for tb in body.split("<text").skip(1).filter(|x| attr(x, "text-anchor") == Some(anchor)) {
                        let label = tb.split_once('>').map_or("", |x| x.1.split("</text>").next().unwrap_or(""));
                        if !seen.insert(label.to_string()) {
                            bad.push(format!("{}: tick label {label:?} twice on one axis", f.display()));
                        }
                    }
                }
            }
        }
        // A chart has a title and two axis labels with units in parentheses.
        let chart = svg.contains("class=\"chart\"");
        if chart {
            // One x label and a y label per panel (and a colour bar's), each with its unit.
            let labels: Vec<String> = svg
                .split("<g class=\"axis-label\">")
                .skip(1)
                .flat_map(|g| texts(g.split("</g>").next().unwrap_or("")))
                .collect();
            let panels = svg.matches("<g class=\"data\">").count();
            if labels.len() < panels + 1 {
                bad.push(format!("{}: {} axis labels for {panels} panels", f.display(), labels.len()));
            }
            for l in labels.iter().filter(|s| !(s.contains('(') && s.ends_with(')'))) {
                bad.push(format!("{}: axis label {l:?} has no unit", f.display()));
            }
        }
        if !svg.contains(" viewBox=\"0 0 ") {
            bad.push(format!("{}: no viewBox (the figure does not scale)", f.display()));
        }
        // Two texts overlap: boxes estimated from font size, anchor and length (0.6 em a character, as
        // the writer assumes; a rotated text stands upright).
        let boxes = text_boxes(&svg);
        for (i, a) in boxes.iter().enumerate() {
            for b in &boxes[i + 1..] {
                if overlap(a.1, b.1) > 0.5 {
                    bad.push(format!("{}: texts {:?} and {:?} overlap", f.display(), a.0, b.0));
                }
            }
        }
        // No text covers a mark or a marker: a text box and a circle's box (r ≥ 3 px) share more than
        // 2 px² (a label touching its circle is allowed, one over it is not).
        for (label, tb) in &boxes {
            for (c, r) in circles(&svg).into_iter().filter(|c| c.1 >= 3.0) {
                let cb = (c.0 - r, c.1 - r, c.0 + r, c.1 + r);
                if overlap(*tb, cb) > 2.0 {
                    bad.push(format!("{}: text {label:?} covers the marker at {c:?}", f.display()));
                }
            }
        }
        if chart {
            // Every panel draws something.
            for g in svg.split("<g class=\"data\">").skip(1) {
                let body = g.split("</g>").next().unwrap_or("");
                if !["<polyline", "<circle", "<path", "<line"].iter().any(|e| body.contains(e)) {
                    bad.push(format!("{}: an empty panel", f.display()));
                }
            }
            // A legend covers no plotted point.
            let points = data_points(&svg);
            for l in svg.split("<rect class=\"legend\"").skip(1) {
                let num = |n: &str| attr(l, n).and_then(|v| v.parse::<f64>().ok()).unwrap_or(f64::NAN);
                let (x, y, w, h) = (num("x"), num("y"), num("width"), num("height"));
                if let Some(p) = points.iter().find(|p| p.0 > x && p.0 < x + w && p.1 > y && p.1 < y + h) {
                    bad.push(format!("{}: the legend covers the plotted point {p:?}", f.display()));
                }
            }
        }
        // Coordinates are written with sub-pixel precision somewhere (curves, circles).
        if chart
            && svg.contains("<polyline")
            && !svg.split("points=\"").skip(1).any(|p| p.split('"').next().unwrap_or("").contains('.'))
        {
            bad.push(format!("{}: whole-pixel coordinates only", f.display()));
        }
    }
    assert!(bad.is_empty(), "{} problems:\n{}", bad.len(), bad[..bad.len().min(20)].join("\n"));
}

/// Each text's content and box (x0, y0, x1, y1), from its x, y (baseline), font size and anchor.
fn text_boxes(svg: &str) -> Vec<(String, (f64, f64, f64, f64))> {
    let mut out = Vec::new();
    for t in svg.split("<text").skip(1) {
        let Some((head, rest)) = t.split_once('>') else { continue };
        let text = rest.split("</text>").next().unwrap_or("").trim();
        let num = |n: &str| attr(head, n).and_then(|v| v.parse::<f64>().ok());
        let (Some(x), Some(y), Some(size)) = (num("x"), num("y"), num("font-size")) else { continue };
        let w =
            0.6 * size * text.replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">").chars().count() as f64;
        let (a, b) = match attr(head, "text-anchor") {
            Some("middle") => (x - w / 2.0, x + w / 2.0),
            Some("end") => (x - w, x),
            _ => (x, x + w),
        };
        let (top, bottom) = (y - 0.8 * size, y + 0.2 * size);
        let bx = if head.contains("rotate(-90") {
            (x - 0.8 * size, y - (b - x), x + 0.2 * size, y - (a - x))
        } else {
            (a, top, b, bottom)
        };
        out.push((text.to_string(), bx));
    }
    out
}

/// The area two boxes share (px²).
fn overlap(a: (f64, f64, f64, f64), b: (f64, f64, f64, f64)) -> f64 {
    let w = a.2.min(b.2) - a.0.max(b.0);
    let h = a.3.min(b.3) - a.1.max(b.1);
    if w > 0.0 && h > 0.0 {
        w * h
    } else {
        0.0
    }
}

/// The circles of a chart's data (marks and markers): centre and radius.
fn circles(svg: &str) -> Vec<((f64, f64), f64)> {
    let mut out = Vec::new();
    for g in svg.split("<g class=\"data\">").skip(1) {
        let body = g.split("</g>").next().unwrap_or("");
        for c in body.split("<circle").skip(1) {
            let num = |n: &str| attr(c, n).and_then(|v| v.parse::<f64>().ok()).unwrap_or(f64::NAN);
            out.push(((num("cx"), num("cy")), num("r")));
        }
    }
    out
}

/// The plotted points of a chart: polyline vertices and circle centres inside its data groups.
fn data_points(svg: &str) -> Vec<(f64, f64)> {
    let mut out = Vec::new();
    for g in svg.split("<g class=\"data\">").skip(1) {
        let body = g.split("</g>").next().unwrap_or("");
        for p in body.split("<polyline").skip(1) {
            for q in attr(p, "points").unwrap_or("").split_whitespace() {
                if let Some((x, y)) = q.split_once(',') {
                    out.push((x.parse().unwrap_or(f64::NAN), y.parse().unwrap_or(f64::NAN)));
                }
            }
        }
        for c in body.split("<circle").skip(1) {
            let num = |n: &str| attr(c, n).and_then(|v| v.parse::<f64>().ok()).unwrap_or(f64::NAN);
            out.push((num("cx"), num("cy")));
        }
    }
    out
}

#[test]
fn the_lint_finds_overlapping_texts_a_legend_over_data_and_an_empty_panel() {
    let two = "<svg class=\"chart\" viewBox=\"0 0 10 10\"><text x=\"10\" y=\"20\" font-size=\"12\" text-anchor=\"start\">1500 rpm</text><text x=\"40\" y=\"24\" font-size=\"12\" text-anchor=\"middle\">f_c</text></svg>";
    let b = text_boxes(two);
    assert_eq!(b.len(), 2);
    assert!(overlap(b[0].1, b[1].1) > 0.5, "{b:?}");
    let apart = two.replace("y=\"24\"", "y=\"44\"");
    let b = text_boxes(&apart);
    assert_eq!(overlap(b[0].1, b[1].1), 0.0);
    let pts =
        data_points("<g class=\"data\">\n<polyline points=\"1,2 3.5,4\"/>\n<circle cx=\"7\" cy=\"8\" r=\"2\"/>\n</g>");
    assert_eq!(pts, vec![(1.0, 2.0), (3.5, 4.0), (7.0, 8.0)]);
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
    // Every crossing is circled except those the planet phasing suppresses (listed in the table only).
    let all = a["crossings"].as_array().unwrap();
    let crossings: Vec<(f64, f64)> = all
        .iter()
        .filter(|c| c["excitable"].as_bool() != Some(false))
        .map(|c| (c["speed_rpm"].as_f64().unwrap(), c["frequency_hz"].as_f64().unwrap()))
        .collect();
    assert!(crossings.len() > 10, "the mesh lines cross the branches");
    assert!(all.len() > crossings.len(), "the test rig's tooth counts suppress some crossings");
    let full = (0.0, a["max_frequency_hz"].as_f64().unwrap());
    let window = |z: &Value| {
        (
            (z["speed_rpm"][0].as_f64().unwrap(), z["speed_rpm"][1].as_f64().unwrap()),
            (z["frequency_hz"][0].as_f64().unwrap(), z["frequency_hz"][1].as_f64().unwrap()),
        )
    };
    // The full map, the automatic zoom over the crowded speeds (the mesh crossings below 60 rpm), the
    // spec's zoom.
    let crowd = window(&a["crossing_zoom"]);
    assert!(crowd.0 .1 - crowd.0 .0 < 0.1 * (span.1 - span.0), "{crowd:?}");
    let mut left_the_frame = 0;
    for (k, (x, y)) in [(span, full), crowd, window(&a["zoom"])].into_iter().enumerate() {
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
        let inside: Vec<usize> = (0..crossings.len())
            .filter(|&i| {
                let (s, f) = crossings[i];
                s >= x.0 && s <= x.1 && f >= y.0 && f <= y.1
            })
            .collect();
        let circles = svg.split("<circle").skip(1).filter(|c| attr(c, "r") == Some("6")).count();
        assert_eq!(circles, inside.len(), "panel {}: every excitable crossing inside it circled", k + 1);
        assert!(!inside.is_empty(), "panel {} shows critical speeds", k + 1);
        // In the zoom over the crowd every circle carries its number (1-based over the marked crossings).
        if k == 1 {
            for i in &inside {
                assert!(t.iter().any(|s| *s == (i + 1).to_string()), "crossing {} has no number in the zoom", i + 1);
            }
        }
    }
    // The table numbers the marked crossings 1, 2, 3, … and the suppressed ones not at all.
    let csv = std::fs::read_dir(dir.join(format!("tables/{id}")))
        .unwrap()
        .map(|e| e.unwrap().path())
        .find(|p| std::fs::read_to_string(p).unwrap().starts_with("crossing,"))
        .expect("the crossing table");
    let text = std::fs::read_to_string(csv).unwrap();
    let numbers: Vec<&str> = text.lines().skip(1).map(|l| l.split(',').next().unwrap()).collect();
    let given: Vec<usize> = numbers.iter().filter_map(|n| n.parse().ok()).collect();
    assert_eq!(given, (1..=crossings.len()).collect::<Vec<_>>());
    assert_eq!(numbers.iter().filter(|n| n.is_empty()).count(), all.len() - crossings.len(), "{numbers:?}");
    assert!(left_the_frame >= 3, "the mesh lines leave the frame and are still drawn");
}

#[test]
fn a_psd_can_be_drawn_over_a_log_frequency_axis() {
    let t = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("specs/spinning-test.yaml").unwrap();
    let text = text.replacen("    max_frequency_hz: 450\n", "    max_frequency_hz: 450\n    log_frequency: true\n", 1);
    assert!(text.contains("log_frequency: true"));
    let spec = t.path().join("log.yaml");
    std::fs::write(&spec, text).unwrap();
    let out = t.path().join("out");
    let s = gearlab::run(&spec, Some(&out)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.failed, 0);
    let dir = std::fs::read_dir(out.join("figures"))
        .unwrap()
        .map(|d| d.unwrap().path())
        .find(|p| p.ends_with("spectra"))
        .expect("spectra figures");
    let svg = std::fs::read_to_string(dir.join("figure-1-1.svg")).unwrap();
    let ticks: Vec<String> = svg.split("<g class=\"ticks\">").nth(1).map(texts).unwrap_or_default();
    // Decades (1, 10, 100) label the log axis; a linear 0–450 Hz axis would read 0, 100, 200, ….
    for want in ["1", "10", "100"] {
        assert!(ticks.iter().any(|s| s == want), "{want} missing from {ticks:?}");
    }
    assert!(!ticks.iter().any(|s| s == "200"), "{ticks:?}");
}

/// Several recordings overlaid: each marks its own rotation and mesh frequencies (from its own speed) as ▽
/// on its curve in its colour, and the grey lines are the natural frequencies, labelled n1, n2, ….
#[test]
fn overlaid_spectra_mark_each_recording_at_its_own_speed() {
    let dir = Path::new("reports/spinning-test");
    let r: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("results.json")).unwrap()).unwrap();
    let a = r["analyses"].as_array().unwrap().iter().find(|a| a["kind"] == "spectra").unwrap();
    let recs = a["recordings"].as_array().unwrap();
    assert!(recs.len() >= 2);
    let fmax = a["max_frequency_hz"].as_f64().unwrap();
    let mut mesh = Vec::new();
    let mut shown = 0;
    for rec in recs {
        let rpm = rec["condition"]["carrier_rpm"].as_f64().unwrap();
        let m = rec["markers"].as_array().unwrap();
        let fm = m.iter().find(|x| x["label"] == "f_m").unwrap()["frequency_hz"].as_f64().unwrap();
        // Z_ring = 185: f_m = 185·f_c.
        assert!((fm - 185.0 * rpm / 60.0).abs() < 1e-9 * fm, "{fm} at {rpm} rpm");
        mesh.push(fm);
        shown += m.iter().filter(|x| x["frequency_hz"].as_f64().unwrap() <= fmax).count();
    }
    mesh.dedup();
    assert_eq!(mesh.len(), recs.len(), "each recording at its own speed: {mesh:?}");
    let svg =
        std::fs::read_to_string(dir.join(format!("figures/{}/figure-1-1.svg", a["id"].as_str().unwrap()))).unwrap();
    let data = first_group(&svg, "<g class=\"data\"");
    assert_eq!(data.matches("<path").count(), shown, "one ▽ per recording's marker in the window");
    let t = texts(&svg);
    assert!(t.iter().any(|s| s == "n1") && !t.iter().any(|s| s == "f_m"), "{t:?}");
}

/// The first group of an SVG that opens with `open`, up to its matching `</g>` (nested groups within).
fn first_group<'a>(svg: &'a str, open: &str) -> &'a str {
    let start = svg.find(open).unwrap();
    let mut depth = 0;
    let mut at = start;
    while let Some(k) = svg[at..].find("<g").into_iter().chain(svg[at..].find("</g>")).min() {
        let here = at + k;
        if svg[here..].starts_with("</g>") {
            depth -= 1;
            at = here + 4;
            if depth == 0 {
                return &svg[start..at];
            }
        } else {
            depth += 1;
            at = here + 2;
        }
    }
    &svg[start..]
}
