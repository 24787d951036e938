//! Shipped reports in a real browser (headless Chromium, Debian's `chromium`): the page loads without
//! console messages, every figure is a non-empty SVG with visible text, the table of contents resolves, and
//! at 1280 px and 390 px the page does not overflow horizontally (tables scroll inside their own box).
//! Screenshots at both widths are kept in `target/browser/`.
//!
//! `.ci/run` installs Chromium when missing and sets GEARLAB_REQUIRE_BROWSER=1, so there a missing browser
//! fails; elsewhere the test says that it was skipped. GEARLAB_CHROMIUM names another binary.

use serde_json::Value;
use std::path::Path;
use std::process::Command;

mod common;

fn chromium(bin: &Path, profile: &Path, args: &[&str]) -> std::process::Output {
    Command::new(bin)
        .args(["--headless", "--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-quic"])
        .args(["--disable-background-networking", "--disable-component-update", "--disable-sync", "--hide-scrollbars"])
        .arg(format!("--user-data-dir={}", profile.display()))
        .args(args)
        .output()
        .expect("chromium runs")
}

const HARNESS: &str = r##"<!DOCTYPE html><html><body><pre id="result">pending</pre>
<script>
const url = "__URL__";
const widths = [1280, 390];
const out = {};
let left = widths.length;
for (const w of widths) {
  const f = document.createElement('iframe');
  f.style.width = w + 'px'; f.style.height = '900px'; f.style.border = '0';
  f.onload = () => {
    try {
      const d = f.contentDocument;
      const svgs = [...d.querySelectorAll('figure svg')];
      const links = [...d.querySelectorAll('nav.toc a[href^="#"]')];
      out[w] = {
        figures: svgs.length,
        empty: svgs.filter(s => { const b = s.getBoundingClientRect(); return !(b.width > 0 && b.height > 0 && s.childElementCount > 0); }).length,
        without_text: svgs.filter(s => ![...s.querySelectorAll('text')].some(t => t.textContent.trim() && t.getBBox().width > 0)).length,
        toc: links.length,
        broken: links.filter(a => !d.getElementById(decodeURIComponent(a.getAttribute('href').slice(1)))).map(a => a.getAttribute('href')),
        local_links: [...d.querySelectorAll('a[href]')].map(a => a.getAttribute('href')).filter(h => !h.startsWith('#')),
        scroll_width: d.documentElement.scrollWidth,
        client_width: d.documentElement.clientWidth,
        title: d.title,
      };
    } catch (e) { out[w] = {error: String(e)}; }
    if (--left === 0) document.getElementById('result').textContent = JSON.stringify(out);
  };
  f.src = url;
  document.body.appendChild(f);
}
</script></body></html>"##;

fn check(bin: &Path, dir: &Path, report: &Path, name: &str, has_toc: bool) -> Vec<String> {
    let mut problems = Vec::new();
    let report = std::fs::canonicalize(report).unwrap();
    let url = format!("file://{}", report.display());
    let harness = dir.join(format!("harness-{name}.html"));
    std::fs::write(&harness, HARNESS.replace("__URL__", &url)).unwrap();
    let profile = tempfile::tempdir().unwrap();
    let o = chromium(
        bin,
        profile.path(),
        &[
            "--allow-file-access-from-files",
            "--enable-logging=stderr",
            "--v=0",
            "--virtual-time-budget=30000",
            "--dump-dom",
            &format!("file://{}", harness.display()),
        ],
    );
    let dom = String::from_utf8_lossy(&o.stdout);
    let json = dom
        .split("<pre id=\"result\">")
        .nth(1)
        .and_then(|s| s.split("</pre>").next())
        .unwrap_or("")
        .replace("&amp;", "&")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&quot;", "\"");
    let r: Value = match serde_json::from_str(&json) {
        Ok(v) => v,
        Err(_) => {
            return vec![format!(
                "{name}: the harness produced no result ({json:?}); stderr: {}",
                String::from_utf8_lossy(&o.stderr)
            )]
        }
    };
    // The reports have no scripts: any console message from the report page is an error.
    for l in String::from_utf8_lossy(&o.stderr).lines() {
        if l.contains(":CONSOLE") && l.contains(report.to_str().unwrap()) {
            problems.push(format!("{name}: console: {l}"));
        }
    }
    for w in ["1280", "390"] {
        let v = &r[w];
        if let Some(e) = v.get("error") {
            problems.push(format!("{name} at {w} px: {e}"));
            continue;
        }
        let n = |k: &str| v[k].as_u64().unwrap_or(u64::MAX);
        if has_toc && n("figures") == 0 {
            problems.push(format!("{name} at {w} px: no figures"));
        }
        if n("empty") != 0 || n("without_text") != 0 {
            problems.push(format!(
                "{name} at {w} px: {} empty SVGs, {} without visible text",
                n("empty"),
                n("without_text")
            ));
        }
        if has_toc && n("toc") < 2 {
            problems.push(format!("{name} at {w} px: the table of contents has {} links", n("toc")));
        }
        if !v["broken"].as_array().is_some_and(|b| b.is_empty()) {
            problems.push(format!("{name} at {w} px: table-of-contents links that do not resolve: {}", v["broken"]));
        }
        if n("scroll_width") > n("client_width") {
            problems.push(format!(
                "{name} at {w} px: horizontal overflow, {} px of content in {} px",
                n("scroll_width"),
                n("client_width")
            ));
        }
        for h in v["local_links"].as_array().into_iter().flatten().filter_map(|h| h.as_str()) {
            let target = report.parent().unwrap().join(h.replace("&#x2f;", "/"));
            if !h.contains("://") && !target.exists() {
                problems.push(format!("{name}: link {h} does not resolve to a file"));
            }
        }
    }
    for w in [1280, 390] {
        let png = dir.join(format!("{name}-{w}.png"));
        let profile = tempfile::tempdir().unwrap();
        chromium(
            bin,
            profile.path(),
            &[&format!("--window-size={w},2400"), &format!("--screenshot={}", png.display()), &url],
        );
        if std::fs::metadata(&png).map(|m| m.len()).unwrap_or(0) < 10_000 {
            problems.push(format!("{name}: no screenshot at {w} px"));
        }
    }
    problems
}

#[test]
fn shipped_reports_render_in_a_real_browser() {
    let Some(bin) = common::browser_or_skip() else { return };
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).parent().unwrap().join("browser");
    std::fs::create_dir_all(&dir).unwrap();
    let mut problems = Vec::new();
    // Every shipped report, at 1280 and 390 px; the screenshots stay in target/browser/ (CI artefacts).
    let mut names: Vec<String> = std::fs::read_dir("reports")
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("index.html").is_file())
        .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().to_string()))
        .collect();
    names.sort();
    assert!(names.len() >= 18, "only {} shipped reports", names.len());
    for name in &names {
        problems.extend(check(&bin, &dir, &Path::new("reports").join(name).join("index.html"), name, true));
    }
    problems.extend(check(&bin, &dir, Path::new("reports/index.html"), "gallery", false));
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

#[test]
fn the_browser_checks_catch_a_broken_page() {
    let Some(bin) = common::browser_or_skip() else { return };
    let t = tempfile::tempdir().unwrap();
    let page = t.path().join("index.html");
    std::fs::write(
        &page,
        r##"<!DOCTYPE html><html><head><title>bad</title></head><body>
<nav class="toc"><a href="#here">here</a><a href="#missing">missing</a></nav><section id="here"></section>
<figure class="plots"><svg xmlns="http://www.w3.org/2000/svg" width="300" height="100"><rect width="10" height="10"/></svg></figure>
<div style="width: 2000px">wide</div><a href="tables/none.csv">CSV</a>
<script>console.error("boom")</script></body></html>"##,
    )
    .unwrap();
    let problems = check(&bin, t.path(), &page, "broken", true).join("\n");
    for want in [
        "console: ",
        "1 without visible text",
        "do not resolve: [\"#missing\"]",
        "horizontal overflow",
        "tables/none.csv does not resolve",
    ] {
        assert!(problems.contains(want), "`{want}` not caught:\n{problems}");
    }
}

#[test]
fn the_difference_report_of_gearlab_test_renders_in_a_real_browser() {
    let Some(bin) = common::browser_or_skip() else { return };
    // A spec with a Campbell diagram, FRFs and a pole map, its golden published, then a stiffness changed.
    let t = tempfile::tempdir().unwrap();
    let d = t.path();
    std::fs::create_dir(d.join("specs")).unwrap();
    let text = std::fs::read_to_string("specs/test-rig-speed.yaml").unwrap();
    std::fs::write(d.join("specs/rig.yaml"), &text).unwrap();
    let gearlab =
        |args: &[&str]| Command::new(env!("CARGO_BIN_EXE_gearlab")).current_dir(d).args(args).output().unwrap();
    assert!(gearlab(&["publish", "-q", "specs"]).status.success());
    let at = text.find("sun_planet: {k: ").expect("a sun-planet stiffness") + "sun_planet: {k: ".len();
    let end = at + text[at..].find('}').unwrap();
    let k: f64 = text[at..end].trim().parse().unwrap();
    std::fs::write(d.join("specs/rig.yaml"), format!("{}{:e}{}", &text[..at], k * 1.01, &text[end..])).unwrap();
    let o = gearlab(&["test", "specs", "--report", "diff"]);
    assert_eq!(o.status.code(), Some(1), "{}", String::from_utf8_lossy(&o.stderr));
    let page = d.join("diff/1-rig.html");
    let html = std::fs::read_to_string(&page).unwrap();
    for quantity in ["branches[*].frequencies_hz", "poles[*]", "new − golden"] {
        assert!(html.contains(quantity), "the difference page draws {quantity}");
    }
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).parent().unwrap().join("browser");
    std::fs::create_dir_all(&dir).unwrap();
    let mut problems = check(&bin, &dir, &page, "difference-page", false);
    problems.extend(check(&bin, &dir, &d.join("diff/index.html"), "difference-index", false));
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

const DATATIP: &str = r##"<!DOCTYPE html><html><body><pre id="result">pending</pre>
<script>
const f = document.createElement('iframe');
f.style.width = '1280px'; f.style.height = '900px'; f.style.border = '0';
f.onload = () => {
  const out = [];
  try {
    const d = f.contentDocument, w = f.contentWindow;
    for (const svg of d.querySelectorAll('figure svg.chart')) {
      const poly = [...svg.querySelectorAll('g.data g.series polyline')].find(p => p.parentNode.getAttribute('data-name'));
      if (!poly) continue;
      const g = poly.closest('g.data');
      const pts = poly.getAttribute('points').trim().split(/\s+/);
      const [px, py] = pts[Math.floor(pts.length / 2)].split(',').map(Number);
      const client = (x, y) => { const p = svg.createSVGPoint(); p.x = x; p.y = y; return p.matrixTransform(svg.getScreenCTM()); };
      const ev = (type, x, y, extra) => { const c = client(x, y); svg.dispatchEvent(new w.PointerEvent(type, Object.assign({clientX: c.x, clientY: c.y, bubbles: true, pointerType: 'mouse', button: 0, pointerId: 1}, extra || {}))); };
      ev('pointermove', px, py);
      const tip = d.querySelector('.gl-tip');
      const r = {name: poly.parentNode.getAttribute('data-name'), x: g.getAttribute('data-x'), y: g.getAttribute('data-y'), px, py,
                 tip: tip && !tip.hidden ? [...tip.children].map(c => c.textContent) : null, viewbox: svg.getAttribute('viewBox')};
      const [x0, , , p0] = g.getAttribute('data-x').split(' ').map(Number);
      const [, , , q0, q1] = g.getAttribute('data-y').split(' ').map(Number);
      const xs = g.getAttribute('data-x').split(' ').map(Number);
      ev('pointerdown', xs[3] + 10, q1 + 10);
      ev('pointermove', xs[3] + 200, q1 + 120);
      ev('pointerup', xs[3] + 200, q1 + 120);
      r.zoomed = svg.getAttribute('viewBox');
      r.reset_button = !!svg.parentNode.querySelector('.gl-reset');
      svg.dispatchEvent(new w.MouseEvent('dblclick', {bubbles: true}));
      r.after_reset = svg.getAttribute('viewBox');
      out.push(r);
    }
    for (const cell of [...d.querySelectorAll('figure svg.matrix g.cell rect')].slice(0, 3)) {
      cell.dispatchEvent(new w.PointerEvent('pointermove', {bubbles: true}));
      const tip = d.querySelector('.gl-tip');
      out.push({matrix: tip && !tip.hidden ? tip.textContent : null, want: cell.parentNode.getAttribute('data-tip')});
    }
  } catch (e) { out.push({error: String(e)}); }
  document.getElementById('result').textContent = JSON.stringify(out);
};
f.src = "__URL__";
document.body.appendChild(f);
</script></body></html>"##;

/// The value of pixel `p` on a chart axis written as "lo hi log px0 px1" (the SVG's data attributes).
fn axis_value(axis: &str, p: f64) -> (f64, f64) {
    let a: Vec<f64> = axis.split(' ').map(|s| s.parse().unwrap()).collect();
    let (u0, u1) = if a[2] == 1.0 { (a[0].log10(), a[1].log10()) } else { (a[0], a[1]) };
    let u = u0 + (p - a[3]) / (a[4] - a[3]) * (u1 - u0);
    if a[2] == 1.0 {
        (10f64.powf(u), 10f64.powf(u) * 1e-9)
    } else {
        (u, (a[1] - a[0]).abs() * 1e-6)
    }
}

#[test]
fn datatips_show_the_values_under_the_pointer_and_a_dragged_rectangle_zooms() {
    let Some(bin) = common::browser_or_skip() else { return };
    let t = tempfile::tempdir().unwrap();
    let (mut checked, mut matrices) = (0, 0);
    // A linear Campbell diagram, a log-frequency FRF and a MAC matrix.
    for spec in ["specs/test-rig-speed.yaml", "specs/test-rig-forced.yaml", "specs/test-rig.yaml"] {
        let out = t.path().join(Path::new(spec).file_stem().unwrap());
        let o = Command::new(env!("CARGO_BIN_EXE_gearlab"))
            .args(["run", spec, "--out", out.to_str().unwrap()])
            .output()
            .unwrap();
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let report = std::fs::canonicalize(out.join("index.html")).unwrap();
        let harness = t.path().join("datatip.html");
        std::fs::write(&harness, DATATIP.replace("__URL__", &format!("file://{}", report.display()))).unwrap();
        let profile = tempfile::tempdir().unwrap();
        let args = ["--allow-file-access-from-files", "--virtual-time-budget=20000", "--dump-dom"];
        let o = chromium(&bin, profile.path(), &[&args[..], &[&format!("file://{}", harness.display())]].concat());
        let dom = String::from_utf8_lossy(&o.stdout);
        let json = dom.split("<pre id=\"result\">").nth(1).and_then(|s| s.split("</pre>").next()).unwrap_or("");
        let json = json.replace("&amp;", "&").replace("&lt;", "<").replace("&gt;", ">").replace("&quot;", "\"");
        let charts: Vec<Value> = serde_json::from_str(&json).unwrap_or_else(|e| panic!("{spec}: {e}: {json}"));
        assert!(!charts.is_empty(), "{spec}: no chart with a named curve");
        for c in &charts {
            assert!(c.get("error").is_none(), "{spec}: {c}");
            if let Some(m) = c.get("matrix") {
                // A MAC cell names its row, column and value.
                assert_eq!(m, &c["want"], "{spec}: {c}");
                assert!(
                    m.as_str().is_some_and(|m| m.contains(" × ") && (m.contains(": 0.") || m.contains(": 1."))),
                    "{c}"
                );
                matrices += 1;
                continue;
            }
            let tip = c["tip"].as_array().unwrap_or_else(|| panic!("{spec}: no tip: {c}"));
            let tip: Vec<&str> = tip.iter().filter_map(|v| v.as_str()).collect();
            assert_eq!(tip[0], c["name"].as_str().unwrap(), "{spec}: the tip names its curve: {c}");
            for (line, axis, p) in [(tip[1], "x", "px"), (tip[2], "y", "py")] {
                let (want, tol) = axis_value(c[axis].as_str().unwrap(), c[p].as_f64().unwrap());
                let got: f64 = line.rsplit(": ").next().unwrap().replace('−', "-").parse().unwrap();
                assert!((got - want).abs() <= 1e-4 * want.abs() + tol, "{spec}: {line} is not {want}: {c}");
            }
            let (before, zoomed) = (c["viewbox"].as_str().unwrap(), c["zoomed"].as_str().unwrap());
            let z: Vec<f64> = zoomed.split(' ').map(|s| s.parse().unwrap()).collect();
            assert!(
                (z[2] - 190.0).abs() < 0.1 && (z[3] - 110.0).abs() < 0.1,
                "{spec}: the zoom is the dragged box: {c}"
            );
            assert!(c["reset_button"].as_bool().unwrap(), "{spec}: a zoomed chart offers a reset: {c}");
            assert_eq!(c["after_reset"].as_str().unwrap(), before, "{spec}: double-click resets the zoom");
            checked += 1;
        }
    }
    assert!(checked >= 6 && matrices >= 3, "only {checked} charts and {matrices} matrix cells checked");
}
