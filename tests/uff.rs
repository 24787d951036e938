//! UFF dataset 58 against an independent writer and reader (Python's pyuff): the fixtures in
//! `tests/fixtures/` were written by pyuff (`tests/fixtures/make_uff.py`) and are read here against the
//! formulas they were made from; an FRF file feeds `modal_parameters`, a time file is a recording; and what
//! gearlab writes is read back by pyuff where Python has it (by gearlab's reader otherwise).

use gearlab::numerics::C64;
use gearlab::recording::uff;
use std::collections::BTreeMap;
use std::path::Path;

const M: f64 = 2.0;
const C: f64 = 40.0;
const K: f64 = 8.0e5;

fn oscillator(f: f64) -> C64 {
    let w = std::f64::consts::TAU * f;
    C64::new(1.0, 0.0) / C64::new(K - M * w * w, C * w)
}

mod common;

/// Runs a Python script on a file with pyuff: its output, or `None` where pyuff is missing.
fn pyuff(script: &str, path: &Path) -> Option<std::process::Output> {
    common::with_pyuff(&["-c", script, path.to_str().unwrap()])
}

/// How the tests read a UFF file's time responses as a recording.
fn read_spec(chans: &[(String, String)]) -> gearlab::recording::ReadSpec<'_> {
    gearlab::recording::ReadSpec {
        format: None,
        time_column: None,
        sample_rate_hz: None,
        channels: chans,
        resample_hz: None,
        max_rows: 1 << 20,
        max_bytes: 1 << 24,
        max_flops: 3e12,
        dialect: Default::default(),
    }
}

#[test]
fn pyuffs_frf_reads_back_to_its_formula() {
    let p = Path::new("tests/fixtures/pyuff-frf.uff");
    let all = uff::read(p, &std::fs::read_to_string(p).unwrap()).unwrap();
    assert_eq!(all.len(), 1);
    let f = &all[0];
    assert_eq!((f.function_type, f.complex, f.even, f.x.len()), (4, true, true, 400));
    assert_eq!(f.response, ("sun".to_string(), 3, 1));
    assert_eq!((f.axes[1].data_type, f.axes[1].units.as_str(), f.axes[2].data_type), (8, "m", 13));
    for (x, y) in f.x.iter().zip(&f.y) {
        let want = oscillator(*x);
        // pyuff writes 12 significant digits.
        assert!((y - want).norm() <= 1e-10 * want.norm(), "{x}: {y} against {want}");
    }
    assert_eq!(f.x[0], 5.0);
    assert!((f.x[399] - (5.0 + 0.5 * 399.0)).abs() < 1e-9);
}

#[test]
fn pyuffs_time_response_is_a_recording() {
    let chans = vec![("radial".to_string(), "carrier_radial".to_string())];
    let spec = read_spec(&chans);
    let r = gearlab::recording::load("r", Path::new("tests/fixtures/pyuff-time.uff"), &spec, BTreeMap::new()).unwrap();
    assert!((r.sample_rate_hz - 1000.0).abs() < 1e-6, "{}", r.sample_rate_hz);
    let x = &r.channels[0].1;
    assert_eq!(x.len(), 2000);
    for (k, v) in x.iter().enumerate() {
        let t = k as f64 / 1000.0;
        let want = (-3.0 * t).exp() * (std::f64::consts::TAU * 85.0 * t).sin();
        assert!((v - want).abs() <= 1e-10, "{k}: {v} against {want}");
    }
    // A channel the file lacks names the ones it has.
    let wrong = vec![("a".to_string(), "nope".to_string())];
    let e = gearlab::recording::load(
        "r",
        Path::new("tests/fixtures/pyuff-time.uff"),
        &gearlab::recording::ReadSpec { channels: &wrong, ..spec },
        BTreeMap::new(),
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("the file's time responses: carrier_radial"), "{e}");
}

/// The circle fit of a UFF FRF file's first FRF: its results.json mode.
fn circle_fit(fixture: &str) -> serde_json::Value {
    let t = tempfile::tempdir().unwrap();
    std::fs::copy(fixture, t.path().join("hammer.uff")).unwrap();
    let spec = t.path().join("fit.yaml");
    std::fs::write(
        &spec,
        "title: circle fit of a UFF FRF\nanalyses:\n  - id: fit\n    kind: modal_parameters\n    frf: {file: hammer.uff, function: \"sun.x / sun.x receptance\"}\n    bands: {mode 1: [90, 112]}\n",
    )
    .unwrap();
    let out = t.path().join("out");
    let s = gearlab::run(&spec, Some(&out)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.failed, 0);
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    r["analyses"][0]["modes"][0].clone()
}

/// A file as test software writes it: a header (dataset 151) and units (164, millimetres) before an FRF in
/// mm/N and a time response in mm/s² whose unit labels are blank, so the units are those of dataset 164
/// with the axes' unit exponents.
#[test]
fn dataset_164_units_and_the_151_header_are_applied() {
    let p = Path::new("tests/fixtures/pyuff-header-units.uff");
    let bytes = std::fs::read(p).unwrap();
    let h = uff::header(&bytes).expect("a dataset 151");
    assert_eq!((h.model.as_str(), h.description.as_str()), ("planetary test rig", "hammer test, carrier, run 3"));
    assert_eq!((h.written_by.as_str(), h.written.as_str()), ("Simcenter Testlab", "15-May-24 11:03:55"));
    let all = uff::read_bytes(p, &bytes).unwrap();
    let u = all[0].units.as_ref().expect("dataset 164 applies to the functions after it");
    assert_eq!((u.code, u.description.as_str(), u.length, u.force), (9, "mm user units", 1000.0, 1.0));
    assert_eq!(all[0].ordinate_si(), Ok(1e-3));
    // The FRF: the circle fit gives the same mode as from the SI file, to the 12 digits pyuff writes.
    let (si, mm) = (circle_fit("tests/fixtures/pyuff-frf.uff"), circle_fit("tests/fixtures/pyuff-header-units.uff"));
    let fields = si.as_object().unwrap().iter().filter(|(_, v)| v.is_f64()).collect::<Vec<_>>();
    assert!(fields.len() >= 3, "{si}");
    for (k, v) in fields {
        let (a, b) = (v.as_f64().unwrap(), mm[k].as_f64().unwrap());
        assert!((a - b).abs() <= 1e-9 * a.abs().max(1e-300), "{k}: {a} (SI file) against {b} (mm file)");
    }
    // The time response: in m/s² as the formula gives it; the header in the recording's source.
    let chans = vec![("radial".to_string(), "carrier_radial".to_string())];
    let r = gearlab::recording::load("r", p, &read_spec(&chans), BTreeMap::new()).unwrap();
    assert_eq!(r.source, "pyuff-header-units.uff: hammer test, carrier, run 3, Simcenter Testlab, 15-May-24 11:03:55");
    let x = &r.channels[0].1;
    assert_eq!(x.len(), 500);
    for (k, v) in x.iter().enumerate() {
        let t = k as f64 / 1000.0;
        let want = (-3.0 * t).exp() * (std::f64::consts::TAU * 85.0 * t).sin();
        assert!((v - want).abs() <= 1e-11, "{k}: {v} against {want}");
    }
    // A label gearlab does not know is refused, naming it, rather than taken as SI.
    let text = String::from_utf8(bytes).unwrap().replacen(
        " NONE                \n        13",
        " furlong/N           \n        13",
        1,
    );
    let f = uff::read(p, &text).unwrap();
    assert_eq!(f[0].ordinate_si(), Err("furlong/N".to_string()));
}

#[test]
fn a_uff_frf_feeds_the_circle_fit() {
    let m = &circle_fit("tests/fixtures/pyuff-frf.uff");
    let fn_hz = (K / M).sqrt() / std::f64::consts::TAU;
    let eta = C * (K / M).sqrt() / K;
    let got_f = m["natural_frequency_hz"].as_f64().unwrap();
    let got_eta = m["loss_factor"].as_f64().unwrap();
    assert!((got_f - fn_hz).abs() < 0.002 * fn_hz, "{got_f} against {fn_hz}");
    assert!((got_eta - eta).abs() < 0.02 * eta, "{got_eta} against {eta}");
}

#[test]
fn gearlabs_uff_is_read_by_pyuff_with_the_same_numbers() {
    let x: Vec<f64> = (0..300).map(|k| 1.0 + 1.0 / 3.0 * k as f64).collect();
    let f = uff::Function {
        id: ["model sun.x/sun.x".into(), "gearlab".into(), String::new(), String::new(), String::new()],
        function_type: 4,
        response: ("sun".into(), 3, 1),
        reference: ("sun".into(), 3, 1),
        y: x.iter().map(|f| oscillator(*f)).collect(),
        x,
        complex: true,
        even: true,
        axes: uff::receptance_axes(),
        units: None,
        verbatim: None,
    };
    let text = uff::write(std::slice::from_ref(&f));
    let t = tempfile::tempdir().unwrap();
    let path = t.path().join("gearlab.uff");
    std::fs::write(&path, &text).unwrap();
    // Gearlab's own reader first (always).
    let back = uff::read(&path, &text).unwrap();
    for ((a, b), (xa, xb)) in f.y.iter().zip(&back[0].y).zip(f.x.iter().zip(&back[0].x)) {
        assert!((a - b).norm() <= 1e-11 * a.norm());
        assert!((xa - xb).abs() <= 5e-6 * xa);
    }
    // A step of 1/3 Hz does not survive six digits: the abscissa is written per value.
    assert!(!back[0].even);
    let script = "import sys, json, pyuff\ns = pyuff.UFF(sys.argv[1]).read_sets()\nh = [x for x in s if x['type'] == 151][0]\nu = [x for x in s if x['type'] == 164][0]\nd = [x for x in s if x['type'] == 58][0]\nprint(json.dumps({'program': h['program'].strip(), 'units': [int(u['units_code']), float(u['length']), float(u['force'])], 'x': list(map(float, d['x'])), 're': [float(v.real) for v in d['data']], 'im': [float(v.imag) for v in d['data']], 'func_type': int(d['func_type']), 'rsp_node': int(d['rsp_node'])}))";
    let Some(out) = pyuff(script, &path) else { return };
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["func_type"], 4);
    assert_eq!(v["rsp_node"], 3);
    // The header and units datasets that open the file: written by gearlab, SI.
    assert!(v["program"].as_str().unwrap().starts_with("gearlab "), "{}", v["program"]);
    assert_eq!(v["units"], serde_json::json!([1, 1.0, 1.0]));
    let xs = v["x"].as_array().unwrap();
    assert_eq!(xs.len(), 300);
    for (k, a) in f.y.iter().enumerate() {
        let re = v["re"][k].as_f64().unwrap();
        let im = v["im"][k].as_f64().unwrap();
        assert!((C64::new(re, im) - a).norm() <= 1e-11 * a.norm(), "{k}");
        // The uneven abscissa has the six digits the format gives it.
        assert!((xs[k].as_f64().unwrap() - f.x[k]).abs() <= 5e-6 * f.x[k]);
    }
}

/// The modal report's geometry and modes (UFF 2420, 2411, 82, 55) as pyuff reads them: every mode rebuilt
/// on the model's coordinates from the nodal translations alone (tests/oracles/uff_geometry.py) has a MAC
/// of 1 to 1e-9 with the model's mode and the same frequency to the 6 digits of E13.5; the rim nodes move
/// as rigid bodies (to 1e-5 of the largest translation, the file's rounding); the planets' centres lie on
/// the pin circle at their angles; the trace lines join nodes the file has. Real modes (test-rig) and
/// complex ones (the gyroscopic run-up at speed). The MAT level-5 twin (`modes.mat`), read by
/// scipy.io.loadmat, gives the same to double precision (rigid rims and frequencies to 1e-12).
#[test]
fn the_modal_reports_geometry_and_modes_are_read_by_pyuff_to_the_models_shapes() {
    for (spec, complex) in [("test-rig", false), ("test-rig-run-up", true)] {
        let t = tempfile::tempdir().unwrap();
        let out = t.path().join(spec);
        let s = gearlab::run(Path::new(&format!("specs/{spec}.yaml")), Some(&out)).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(s.failed, 0);
        let r: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
        let a =
            r["analyses"].as_array().unwrap().iter().find(|a| a["kind"] == "modal" && a["modes"].is_array()).unwrap();
        let modes = a["modes"].as_array().unwrap();
        let dofs: Vec<&str> = a["dofs"].as_array().unwrap().iter().map(|d| d.as_str().unwrap()).collect();
        let dir = out.join(format!("files/{}", a["id"].as_str().unwrap()));
        let text = std::fs::read_to_string(dir.join("modes.uff")).unwrap();
        assert_eq!(text.lines().filter(|l| l.trim() == "55").count(), modes.len());
        // The UFF file (six digits a value) by pyuff, the MAT file (double precision) by scipy.io.loadmat.
        for (file, digits) in [("modes.uff", 1e-5), ("modes.mat", 1e-12)] {
            let path = dir.join(file);
            let args = ["tests/oracles/uff_geometry.py", path.to_str().unwrap(), &dofs.join(",")];
            let Some(run) = common::with_python("scipy.io, pyuff", "GEARLAB_REQUIRE_PYUFF", &args) else {
                return;
            };
            let o: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
            assert_shapes(spec, complex, a, &o, digits);
        }
    }
}

/// The geometry and modes the oracle read from one file against the modal results `a`: the planets on
/// the pin circle, the trace lines' nodes, each mode's MAC with the model's, its rigid rim and frequency
/// (`digits`: the file's relative precision).
fn assert_shapes(spec: &str, complex: bool, a: &serde_json::Value, o: &serde_json::Value, digits: f64) {
    let modes = a["modes"].as_array().unwrap();
    let dofs: Vec<&str> = a["dofs"].as_array().unwrap().iter().map(|d| d.as_str().unwrap()).collect();
    if o.get("cs").is_some() {
        // One global Cartesian system, the identity; every node displaced in it.
        assert_eq!(o["cs"], serde_json::json!([[[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [0.0, 0.0, 0.0]]]));
        assert_eq!(o["disp_cs"], serde_json::json!([1]));
    }
    {
        let nodes = o["nodes"].as_object().unwrap();
        let radii = &a["radii"];
        for (n, psi) in a["planet_angles_deg"].as_array().unwrap().iter().enumerate() {
            let p = &nodes[&(4 + n).to_string()];
            let (psi, rc) = (psi.as_f64().unwrap().to_radians(), radii["carrier"].as_f64().unwrap());
            assert!(
                (p[0].as_f64().unwrap() - rc * psi.cos()).abs() < 1e-12
                    && (p[1].as_f64().unwrap() - rc * psi.sin()).abs() < 1e-12,
                "planet {} at {p}",
                n + 1
            );
        }
        for line in o["traces"].as_array().unwrap() {
            for n in line.as_array().unwrap() {
                let n = n.as_i64().unwrap();
                assert!(n == 0 || nodes.contains_key(&n.to_string()), "trace line node {n}");
            }
        }
        let got = o["modes"].as_array().unwrap();
        assert_eq!(got.len(), modes.len());
        let mut complex_seen = false;
        for (m, g) in modes.iter().zip(got) {
            let part = |v: &serde_json::Value, k: usize| v.get(k).and_then(|x| x.as_f64()).unwrap_or(0.0);
            let want: Vec<C64> =
                (0..dofs.len()).map(|k| C64::new(part(&m["shape"], k), part(&m["shape_imag"], k))).collect();
            let have: Vec<C64> = (0..dofs.len()).map(|k| C64::new(part(&g["re"], k), part(&g["im"], k))).collect();
            let dot: C64 = want.iter().zip(&have).map(|(a, b)| a.conj() * b).sum();
            let norm = |v: &[C64]| v.iter().map(|c| c.norm_sqr()).sum::<f64>();
            let mac = dot.norm_sqr() / (norm(&want) * norm(&have));
            assert!((1.0 - mac).abs() < 1e-9, "{spec} mode {}: MAC {mac}", m["index"]);
            assert!(
                g["rigid"].as_f64().unwrap() < digits,
                "{spec} mode {}: rim departs {} from rigid motion",
                m["index"],
                g["rigid"]
            );
            let f = if m["shape_imag"].is_array() {
                complex_seen = true;
                assert!(g["analysis_type"] == 3);
                let (re, im) = (m["pole"][0].as_f64().unwrap(), m["pole"][1].as_f64().unwrap());
                re.hypot(im) / std::f64::consts::TAU
            } else {
                // The MAT file's shapes are complex for all modes where any is.
                assert!(g["analysis_type"] == 2 || o.get("cs").is_none());
                m["frequency_hz"].as_f64().unwrap_or(0.0)
            };
            assert!(
                (g["freq"].as_f64().unwrap() - f).abs() <= digits * f.max(1e-3),
                "{spec} mode {}: {f} Hz against {}",
                m["index"],
                g["freq"]
            );
        }
        assert_eq!(complex_seen, complex, "{spec}: complex modes");
    }
}

#[test]
fn a_simulated_recording_is_written_as_uff_with_the_csvs_samples() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("forced");
    let s = gearlab::run(Path::new("specs/test-rig-forced.yaml"), Some(&out)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.failed, 0);
    let dir = std::fs::read_dir(out.join("files"))
        .unwrap()
        .map(|d| d.unwrap().path().join("recordings"))
        .find(|p| p.join("accelerations.uff").is_file())
        .expect("a UFF recording");
    let chans = vec![("a".to_string(), "carrier_x".to_string()), ("b".to_string(), "sun_y".to_string())];
    let read = |file: &str, time: Option<&str>| {
        let spec = gearlab::recording::ReadSpec {
            format: None,
            time_column: time,
            sample_rate_hz: None,
            channels: &chans,
            resample_hz: None,
            max_rows: 1 << 22,
            max_bytes: 1 << 28,
            max_flops: 3e12,
            dialect: Default::default(),
        };
        gearlab::recording::load("r", &dir.join(file), &spec, BTreeMap::new()).unwrap()
    };
    let (u, c) = (read("accelerations.uff", None), read("accelerations.csv", Some("t")));
    assert!((u.sample_rate_hz - c.sample_rate_hz).abs() <= 1e-9 * c.sample_rate_hz);
    for ((_, a), (_, b)) in u.channels.iter().zip(&c.channels) {
        assert_eq!(a.len(), b.len());
        let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for (x, y) in a.iter().zip(b) {
            assert!((x - y).abs() <= 1e-11 * scale, "{x} against {y}");
        }
    }
}

#[test]
fn pyuffs_binary_58b_reads_back_exactly() {
    // The FRF and the time response of the ASCII fixtures as binary 58b (doubles) in one file, the time
    // response in g: binary keeps every bit, so the FRF is the formula to rounding, and the time response
    // comes back in m/s².
    let p = Path::new("tests/fixtures/pyuff-58b.uff");
    let all = uff::read_bytes(p, &std::fs::read(p).unwrap()).unwrap();
    assert_eq!(all.len(), 2);
    let (f, t) = (&all[0], &all[1]);
    assert_eq!((f.function_type, f.complex, f.x.len()), (4, true, 400));
    for (x, y) in f.x.iter().zip(&f.y) {
        let want = oscillator(*x);
        assert!((y - want).norm() <= 1e-14 * want.norm(), "{x}: {y} against {want}");
    }
    assert_eq!((t.function_type, t.axes[1].units.as_str()), (1, "g"));
    let chans = vec![("radial".to_string(), "carrier_radial".to_string())];
    let spec = read_spec(&chans);
    let r = gearlab::recording::load("r", p, &spec, BTreeMap::new()).unwrap();
    assert!((r.sample_rate_hz - 1000.0).abs() < 1e-6);
    for (k, v) in r.channels[0].1.iter().enumerate() {
        let tk = k as f64 / 1000.0;
        let want = (-3.0 * tk).exp() * (std::f64::consts::TAU * 85.0 * tk).sin();
        assert!((v - want).abs() <= 1e-14, "{k}: {v} against {want}");
    }
    // Cut inside the payload: a located error.
    let b = std::fs::read(p).unwrap();
    let e = uff::read_bytes(p, &b[..2000]).unwrap_err().to_string();
    assert!(e.contains("truncated"), "{e}");
}

#[test]
fn pyuffs_modes_pair_with_the_model_by_frequency_in_validation() {
    // Three normal modes written by pyuff as datasets 55 (test mode numbers 1-3, not in frequency order):
    // read back to their printed digits, then paired with the test rig's predicted modes by nearest
    // frequency (35.3 → 34.7 Hz, 45.2 → 46.1 Hz, 106.9 → 105.7 Hz).
    let p = Path::new("tests/fixtures/pyuff-modes.uff");
    let modes = uff::read_modes(p, &std::fs::read(p).unwrap()).unwrap();
    let f: Vec<(usize, f64, f64)> = modes.iter().map(|m| (m.number, m.frequency_hz, m.damping_ratio)).collect();
    assert_eq!(f, [(1, 106.9, 0.012), (2, 35.3, 0.010), (3, 45.2, 0.011)]);
    for m in &modes {
        assert_eq!(m.nodes.len(), 3);
        for (node, v) in &m.nodes {
            let c = (m.number as f64 * *node as f64).cos();
            // E13.5: six significant digits.
            for (got, want) in [(v[0].re, c), (v[1].re, 0.5 * c), (v[5].re, 0.25 * c)] {
                assert!(
                    (got - want).abs() <= 5e-6 * want.abs().max(1e-6),
                    "mode {} node {node}: {got} vs {want}",
                    m.number
                );
            }
        }
    }
    let dir = tempfile::tempdir().unwrap();
    std::fs::copy(p, dir.path().join("modes.uff")).unwrap();
    let text = std::fs::read_to_string("specs/test-rig.yaml").unwrap();
    let head = &text[..text.find("analyses:").unwrap()];
    let spec = dir.path().join("v.yaml");
    std::fs::write(
        &spec,
        format!("{head}analyses:\n  - id: v\n    kind: validation\n    measured_modes: {{file: modes.uff}}\n"),
    )
    .unwrap();
    let plan = gearlab::plan(&spec).unwrap();
    let r = gearlab::execute(&plan).results_json();
    let rows = r["analyses"][0]["rows"].as_array().unwrap();
    let paired: Vec<(u64, f64)> =
        rows.iter().filter_map(|x| Some((x["mode"].as_u64()?, x["measured_hz"].as_f64()?))).collect();
    assert_eq!(paired, [(2, 35.3), (4, 45.2), (5, 106.9)]);
}

/// The identified modes on the geometry and the synthesised FRFs, as pyuff reads them: each identified
/// mode rebuilt at the channels' coordinates from the nodal translations (tests/oracles/uff_geometry.py)
/// has a MAC of 1 to 1e-9 with its shape in results.json and the pole's frequency; each synthesised FRF
/// has the results' magnitude to 1e-6 dB (the file's 12 digits).
#[test]
fn identified_modes_and_syntheses_are_read_by_pyuff_to_the_results() {
    let t = tempfile::tempdir().unwrap();
    let out = t.path().join("ident");
    let s = gearlab::run(Path::new("specs/test-rig-identification.yaml"), Some(&out)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.failed, 0);
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let a = r["analyses"]
        .as_array()
        .unwrap()
        .iter()
        .find(|a| a["kind"] == "modal_identification" && a["model"].is_object())
        .unwrap();
    let coords: Vec<&str> = a["model"]["coordinates"].as_array().unwrap().iter().map(|c| c.as_str().unwrap()).collect();
    let dir = out.join(format!("files/{}", a["id"].as_str().unwrap()));
    for file in ["identified-modes.uff", "identified-modes.mat"] {
        let path = dir.join(file);
        let args = ["tests/oracles/uff_geometry.py", path.to_str().unwrap(), &coords.join(",")];
        let Some(run) = common::with_python("scipy.io, pyuff", "GEARLAB_REQUIRE_PYUFF", &args) else {
            return;
        };
        assert_identified(a, &coords, &serde_json::from_slice(&run.stdout).unwrap());
    }
    let script = "import sys, json, numpy as np, pyuff\ns = [d for d in pyuff.UFF(sys.argv[1]).read_sets() if d['type'] == 58]\nprint(json.dumps([{'name': d['id1'].strip(), 'db': [float(v) for v in 20 * np.log10(np.abs(d['data']))], 'func_type': int(d['func_type'])} for d in s]))";
    let Some(run) = pyuff(script, &dir.join("synthesised-frfs.uff")) else { return };
    let sets: serde_json::Value = serde_json::from_slice(&run.stdout).unwrap();
    let channels = a["channels"].as_array().unwrap();
    assert_eq!(sets.as_array().unwrap().len(), channels.len());
    for (c, d) in channels.iter().zip(sets.as_array().unwrap()) {
        assert_eq!(d["func_type"], 4);
        assert_eq!(d["name"], format!("{} / {}", c["channel"].as_str().unwrap(), c["reference"].as_str().unwrap()));
        for (w, h) in c["synthesised_db"].as_array().unwrap().iter().zip(d["db"].as_array().unwrap()) {
            assert!((w.as_f64().unwrap() - h.as_f64().unwrap()).abs() < 1e-6, "{}: {w} dB against {h}", d["name"]);
        }
    }
}

/// The identified modes the oracle rebuilt from one file against the results: MAC 1 to 1e-9, the
/// pole's frequency to 1e-5.
fn assert_identified(a: &serde_json::Value, coords: &[&str], o: &serde_json::Value) {
    let modes = a["modes"].as_array().unwrap();
    let got = o["modes"].as_array().unwrap();
    assert_eq!(got.len(), modes.len());
    for (m, g) in modes.iter().zip(got) {
        let want: Vec<C64> = m["shape"]
            .as_array()
            .unwrap()
            .iter()
            .map(|e| C64::new(e["re"].as_f64().unwrap(), e["im"].as_f64().unwrap()))
            .collect();
        let have: Vec<C64> =
            (0..coords.len()).map(|k| C64::new(g["re"][k].as_f64().unwrap(), g["im"][k].as_f64().unwrap())).collect();
        let dot: C64 = want.iter().zip(&have).map(|(a, b)| a.conj() * b).sum();
        let norm = |v: &[C64]| v.iter().map(|c| c.norm_sqr()).sum::<f64>();
        let mac = dot.norm_sqr() / (norm(&want) * norm(&have));
        assert!((1.0 - mac).abs() < 1e-9, "mode {}: MAC {mac}", m["mode"]);
        assert_eq!(g["analysis_type"], 3);
        let f = m["frequency_hz"].as_f64().unwrap();
        assert!(
            (g["freq"].as_f64().unwrap() - f).abs() <= 1e-5 * f,
            "mode {}: {f} Hz against {}",
            m["mode"],
            g["freq"]
        );
    }
}

/// Windows-1252 headers, as Windows acquisition software writes them: pyuff writes two FRFs (ASCII and
/// binary 58b) with `µ`, `²`, `–`, `’` and `€` in their ID lines, entity names and axis labels, the file
/// is re-encoded to Windows-1252 (bytes 0x80–0x9F included), and gearlab reads it (each character as
/// Windows-1252 has it) and writes it back (`uff::write_bytes`): records 1–6 and 8–11 of each dataset come
/// back byte for byte, in Windows-1252, and the values to their 12 digits.
#[test]
fn a_windows_1252_header_round_trips_byte_identical() {
    let t = tempfile::tempdir().unwrap();
    let p = t.path().join("cp1252.uff");
    // pyuff writes UTF-8 text around the binary payload: each text line is re-encoded, the payload kept.
    let script = "import sys, re, numpy as np, pyuff\nu = pyuff.UFF(sys.argv[1])\nfor b in (0, 1):\n    d = pyuff.prepare_58(binary=b, func_type=4, rsp_node=3, rsp_dir=1, ref_node=9, ref_dir=1, ord_data_type=6, abscissa_spacing=1, abscissa_min=0.0, abscissa_inc=0.5, abscissa_spec_data_type=18, ordinate_spec_data_type=12, orddenom_spec_data_type=13, z_axis_spec_data_type=0, data=(1 + 2j) * np.arange(1, 9), x=0.5 * np.arange(8), id1='Sonnenrad ’%d’ – Messung €' % b, id2='Prüfstand', rsp_ent_name='Sonne–1', ref_ent_name='Hammer’')\n    d.update(abscissa_axis_units_lab='Hz', ordinate_axis_lab='Beschl. µ–Kanal', ordinate_axis_units_lab='m/s²', orddenom_axis_units_lab='N')\n    u.write_sets(d, mode='add')\nraw = open(sys.argv[1], 'rb').read()\nfor s in ('Sonnenrad ’0’ – Messung €', 'Sonnenrad ’1’ – Messung €', 'Prüfstand', 'Sonne–1', 'Hammer’', 'Beschl. µ–Kanal', 'm/s²'):\n    raw = raw.replace(s.encode('utf-8'), s.encode('cp1252'))\nopen(sys.argv[1], 'wb').write(raw)\n";
    if common::with_pyuff(&["-c", script, p.to_str().unwrap()]).is_none() {
        return;
    }
    let original = std::fs::read(&p).unwrap();
    assert!(std::str::from_utf8(&original).is_err() && original.contains(&0x96) && original.contains(&0x80));
    let read = gearlab::recording::read_uff(&p, 1 << 20).unwrap();
    assert_eq!(read.len(), 2);
    assert_eq!(read[0].id[0], "Sonnenrad ’0’ – Messung €");
    assert_eq!(read[1].response.0, "Sonne–1");
    assert_eq!(read[1].axes[1].units, "m/s²");
    let written = uff::write_bytes(&read);
    // Each dataset's records 1–11 in the original (after its `58` or `58b` line) and in the copy.
    let records = |b: &[u8]| -> Vec<Vec<Vec<u8>>> {
        let lines: Vec<&[u8]> = b.split(|&c| c == b'\n').collect();
        (0..lines.len())
            .filter(|&k| k > 0 && lines[k - 1].trim_ascii() == b"-1" && lines[k].trim_ascii().starts_with(b"58"))
            .filter(|&k| lines[k].trim_ascii() == b"58" || lines[k].trim_ascii().starts_with(b"58b"))
            .map(|k| lines[k + 1..k + 12].iter().map(|l| l.strip_suffix(b"\r").unwrap_or(l).to_vec()).collect())
            .collect()
    };
    let (was, now) = (records(&original), records(&written));
    assert_eq!((was.len(), now.len()), (2, 2));
    for (w, n) in was.iter().zip(&now) {
        for k in (0..6).chain(7..11) {
            assert_eq!(
                w[k],
                n[k],
                "record {}: {:?} against {:?}",
                k + 1,
                String::from_utf8_lossy(&w[k]),
                String::from_utf8_lossy(&n[k])
            );
        }
    }
    let q = t.path().join("again.uff");
    std::fs::write(&q, &written).unwrap();
    let back = gearlab::recording::read_uff(&q, 1 << 20).unwrap();
    for (a, b) in read.iter().zip(&back) {
        assert_eq!(a.header58(), b.header58());
        for (x, y) in a.y.iter().zip(&b.y) {
            assert!((x - y).norm() <= 1e-12 * x.norm());
        }
    }
}
