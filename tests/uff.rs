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
    let spec = gearlab::recording::ReadSpec {
        time_column: None,
        sample_rate_hz: None,
        channels: &chans,
        resample_hz: None,
        max_rows: 1 << 20,
        max_bytes: 1 << 24,
        dialect: Default::default(),
    };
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

#[test]
fn a_uff_frf_feeds_the_circle_fit() {
    let t = tempfile::tempdir().unwrap();
    std::fs::copy("tests/fixtures/pyuff-frf.uff", t.path().join("hammer.uff")).unwrap();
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
    let m = &r["analyses"][0]["modes"][0];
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
    };
    let text = uff::write(std::slice::from_ref(&f));
    let t = tempfile::tempdir().unwrap();
    let path = t.path().join("gearlab.uff");
    std::fs::write(&path, &text).unwrap();
    // Gearlab's own reader first (always).
    let back = uff::read(&path, &text).unwrap();
    for (a, b) in f.y.iter().zip(&back[0].y) {
        assert!((a - b).norm() <= 1e-11 * a.norm());
    }
    // A step of 1/3 Hz does not survive six digits: the abscissa is written per value.
    assert!(!back[0].even);
    let script = "import sys, json, pyuff\nd = pyuff.UFF(sys.argv[1]).read_sets(0)\nprint(json.dumps({'x': list(map(float, d['x'])), 're': [float(v.real) for v in d['data']], 'im': [float(v.imag) for v in d['data']], 'func_type': int(d['func_type']), 'rsp_node': int(d['rsp_node'])}))";
    let out = std::process::Command::new("python3").args(["-c", script, path.to_str().unwrap()]).output();
    let Some(out) = out.ok().filter(|o| o.status.success()) else {
        eprintln!("pyuff not available: gearlab's UFF was checked by its own reader only");
        assert!(std::env::var("GEARLAB_REQUIRE_PYUFF").is_err(), "GEARLAB_REQUIRE_PYUFF is set but pyuff did not run");
        return;
    };
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["func_type"], 4);
    assert_eq!(v["rsp_node"], 3);
    let xs = v["x"].as_array().unwrap();
    assert_eq!(xs.len(), 300);
    for (k, a) in f.y.iter().enumerate() {
        let re = v["re"][k].as_f64().unwrap();
        let im = v["im"][k].as_f64().unwrap();
        assert!((C64::new(re, im) - a).norm() <= 1e-11 * a.norm(), "{k}");
        assert!((xs[k].as_f64().unwrap() - f.x[k]).abs() <= 1e-11 * f.x[k]);
    }
}
