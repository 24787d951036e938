//! `kind: modal_identification` on synthetic FRFs of the test rig (the model's receptances with 1 % complex
//! noise, `specs/test-rig-identification.yaml`), against the model's own poles and against an independent
//! implementation of the same method (Python's sdypy-EMA, where Python has it):
//! - the close pair 162.49/162.93 Hz (0.44 Hz apart, half-power bandwidths 1.6 Hz) is separated by the
//!   two-reference carrier test, each frequency within 0.05 Hz and each damping ratio within 10 % of the
//!   model's;
//! - all 14 elastic modes below 2000 Hz are identified by the four tests of the spec (three of the modes
//!   move one central member alone, so no single set of four FRFs sees every mode), each within 0.05 Hz
//!   and 10 %, `validation` pairs each with the right model mode by MAC, and `fit` recovers the planet
//!   bearing stiffness from the MAC-paired frequencies;
//! - on the single-reference FRFs over 20–2000 Hz, sdypy-EMA's LSCF finds the same frequencies within 0.1 %.

mod common;

use std::path::Path;

fn results(spec: &Path, out: &Path) -> serde_json::Value {
    let s = gearlab::run(spec, Some(out)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.failed, 0);
    serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap()
}

fn analysis<'a>(r: &'a serde_json::Value, id: &str) -> &'a serde_json::Value {
    r["analyses"].as_array().unwrap().iter().find(|a| a["id"] == id).unwrap_or_else(|| panic!("no analysis {id}"))
}

fn modes(a: &serde_json::Value) -> Vec<(f64, f64)> {
    a["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| (m["frequency_hz"].as_f64().unwrap(), m["damping_ratio"].as_f64().unwrap()))
        .collect()
}

#[test]
fn all_fourteen_modes_are_identified_and_paired_by_mac_with_their_model_modes() {
    let dir = tempfile::tempdir().unwrap();
    let r = results(Path::new("specs/test-rig-identification.yaml"), &dir.path().join("out"));
    // The model's damped poles (loss factor 0.01 on every spring): frequency and damping ratio.
    let model = modes(analysis(&r, "modes"));
    let elastic: Vec<(f64, f64)> = model.into_iter().filter(|m| m.0 > 1.0).collect();
    assert_eq!(elastic.len(), 14);
    let mut found = Vec::new();
    for id in ["identify-low", "identify-high", "identify-carrier", "identify-central"] {
        for (f, z) in modes(analysis(&r, id)) {
            let (mf, mz) = *elastic.iter().min_by(|a, b| (a.0 - f).abs().total_cmp(&(b.0 - f).abs())).unwrap();
            assert!((f - mf).abs() <= 0.05, "{id}: {f} Hz against the model's {mf} Hz");
            assert!((z - mz).abs() <= 0.1 * mz, "{id}: ζ = {z} at {f} Hz against the model's {mz}");
            found.push(mf);
        }
    }
    // The close pair, separated by the two-reference test.
    let pair = modes(analysis(&r, "identify-carrier"));
    assert_eq!(pair.len(), 2, "{pair:?}");
    assert!(pair[1].0 - pair[0].0 > 0.3, "{pair:?}");
    found.sort_by(f64::total_cmp);
    found.dedup();
    assert_eq!(found.len(), 14, "{found:?}");
    // validation: each identified frequency beside the model mode it was paired with by MAC, the right one.
    let v = analysis(&r, "against-model");
    let mut paired = 0;
    for row in v["rows"].as_array().unwrap() {
        if let Some(m) = row["measured_hz"].as_f64() {
            let p = row["predicted_hz"].as_f64().unwrap();
            assert!((m - p).abs() < 0.06, "{row}");
            assert!(row["mac"].as_f64().unwrap() >= 0.8, "{row}");
            paired += 1;
        }
    }
    assert_eq!(paired, 14);
    // Model updating: the planet bearing stiffness fitted to the MAC-paired frequencies is the one the
    // FRFs were made with (3.82e4 N/m) within 0.1 %.
    let k = analysis(&r, "update")["parameters"][0]["value"].as_f64().unwrap();
    assert!((k - 3.82e4).abs() < 1e-3 * 3.82e4, "{k}");
    assert_eq!(analysis(&r, "update")["residuals"].as_array().unwrap().len(), 14);
    // The fits: the channels of the fits inside one band are within the noise (1 %) and a few percent.
    for c in analysis(&r, "identify-carrier")["channels"].as_array().unwrap() {
        assert!(c["fit_error_percent"].as_f64().unwrap() < 2.0, "{c}");
    }
}

/// The single-reference test over 20–2000 Hz, identified by gearlab and by sdypy-EMA from the UFF file
/// gearlab wrote: the same frequencies within 0.1 %.
#[test]
fn lscf_agrees_with_sdypy_ema_on_the_same_frfs() {
    let spec = std::fs::read_to_string("specs/test-rig-identification.yaml").unwrap();
    let head = &spec[..spec.find("  - id: carrier-test").unwrap()];
    let ident = spec[spec.find("  - id: identify-low").unwrap()..spec.find("  - id: identify-high").unwrap()]
        .replace("identify-low", "wide")
        .replace("band_hz: [20, 130]", "band_hz: [20, 2000]")
        .replace("max_order: 40", "max_order: 60");
    let ident = &ident[..ident.find("    expect:").unwrap()];
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("wide.yaml");
    std::fs::write(&p, format!("{head}{ident}")).unwrap();
    let out = dir.path().join("out");
    let r = results(&p, &out);
    let ours = modes(analysis(&r, "wide"));
    assert!(ours.len() >= 8, "{ours:?}");
    let list: Vec<String> = ours.iter().map(|m| m.0.to_string()).collect();
    let uff = out.join("files/planet-test/receptances.uff");
    let args = ["tests/oracles/sdypy_lscf.py", uff.to_str().unwrap(), "20", "2000", "60", &list.join(",")];
    let Some(o) = common::with_python("sdypy.EMA", "GEARLAB_REQUIRE_SDYPY", &args) else {
        return;
    };
    let theirs: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let tf: Vec<f64> = theirs["frequency_hz"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert_eq!(tf.len(), ours.len());
    for ((f, _), g) in ours.iter().zip(&tf) {
        assert!((f - g).abs() <= 1e-3 * g, "gearlab {f} Hz, sdypy-EMA {g} Hz");
    }
}

/// A band without a mode (500–900 Hz of the rig, where the FRFs hold only the tails of the modes outside
/// and the noise) has no stable pole: the analysis still succeeds, with no mode, every pole of every order
/// in its diagram and a warning that names the band and what to change; the report says so beside the
/// diagram, and the others run.
#[test]
fn a_band_with_no_stable_pole_gives_the_diagram_and_a_warning() {
    let spec = std::fs::read_to_string("specs/test-rig-identification.yaml").unwrap();
    let head = &spec[..spec.find("  - id: carrier-test").unwrap()];
    let ident = spec[spec.find("  - id: identify-low").unwrap()..spec.find("  - id: identify-high").unwrap()]
        .replace("identify-low", "empty")
        .replace("band_hz: [20, 130]", "band_hz: [500, 900]");
    let ident = &ident[..ident.find("    expect:").unwrap()];
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("empty.yaml");
    std::fs::write(&p, format!("{head}{ident}")).unwrap();
    let out = dir.path().join("out");
    let s = gearlab::run(&p, Some(&out)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.failed, 0);
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let a = analysis(&r, "empty");
    assert!(a["error"].is_null(), "{}", a["error"]);
    let w = a["warning"].as_str().unwrap_or_else(|| panic!("no warning: {a}"));
    assert!(
        w.contains("`band_hz` [500, 900]: no cluster of frequency-stable poles spans 16 orders up to order 40"),
        "{w}"
    );
    assert_eq!(a["modes"].as_array().unwrap().len(), 0);
    assert!(a["diagram"].as_array().unwrap().len() > 40, "the diagram keeps every order's poles");
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(html.contains("Warning — no mode was identified"));
    assert!(html.contains("Stabilisation diagram") || html.contains("stabilisation diagram"));
    assert!(analysis(&r, "planet-test")["error"].is_null());
}

/// A single-reference hammer test with three responses, 1 % complex noise, modes at 95 Hz, a close pair at
/// 161.8 and 162.2 Hz (0.25 % apart, ζ = 0.5 %) and 231 Hz: the default selection (clusters) separates the
/// pair to 0.05 Hz from a narrow band (150–175 Hz, where the damping estimates jitter by 10–20 % from order
/// to order and no pole stays damping-stable over 5 successive orders) and from a wide band (50–300 Hz),
/// with every other mode of the band and nothing else. sdypy-EMA's LSCF on the same FRFs (written as UFF)
/// finds the modes outside the pair at gearlab's frequencies to 0.05 Hz and poles of the pair within its
/// 0.4 Hz span; its selection (the stable pole nearest each frequency asked for) gives the one pole at
/// 161.9 Hz for both of the pair, as this run shows on stderr.
#[test]
fn clusters_separate_a_close_pair_from_a_narrow_and_a_wide_band() {
    let dir = tempfile::tempdir().unwrap();
    let truth = [(95.0, 0.01), (161.8, 0.005), (162.2, 0.005), (231.0, 0.01)];
    let shapes = [[1.0, 0.6, -0.8], [0.7, -1.0, 0.5], [0.9, 0.8, 1.0], [-0.5, 1.0, 0.7]];
    let reference = [1.0, 0.8, -0.6, 0.9];
    // A seeded standard normal stream (xorshift64*, Box–Muller).
    let mut state = 0x9E37_79B9_7F4A_7C15u64;
    let mut uniform = move || {
        state ^= state >> 12;
        state ^= state << 25;
        state ^= state >> 27;
        ((state.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    };
    let mut normal = move || (-2.0 * uniform().ln()).sqrt() * (std::f64::consts::TAU * uniform()).cos();
    let x: Vec<f64> = (0..=1600).map(|k| 0.25 * k as f64).collect();
    let mut uff = Vec::new();
    #[allow(clippy::needless_range_loop)] // o is the response, the second index of each mode's shape
    for o in 0..3 {
        let mut csv = String::from("frequency_hz,real,imag\n");
        let mut y = Vec::new();
        for k in 0..=1600 {
            let f = 0.25 * k as f64;
            let w = std::f64::consts::TAU * f;
            let mut h = (0.0f64, 0.0f64);
            for (m, &(fn_, z)) in truth.iter().enumerate() {
                let wn = std::f64::consts::TAU * fn_;
                let (re, im) = (wn * wn - w * w, 2.0 * z * wn * w);
                let a = shapes[m][o] * reference[m] / (re * re + im * im);
                h = (h.0 + a * re, h.1 - a * im);
            }
            let (n1, n2) = (0.01 * normal() / 2f64.sqrt(), 0.01 * normal() / 2f64.sqrt());
            let h = (h.0 * (1.0 + n1) - h.1 * n2, h.1 * (1.0 + n1) + h.0 * n2);
            csv.push_str(&format!("{f},{:e},{:e}\n", h.0, h.1));
            y.push(gearlab::numerics::C64::new(h.0, h.1));
        }
        std::fs::write(dir.path().join(format!("h{o}.csv")), csv).unwrap();
        uff.push(gearlab::recording::uff::Function::frf(
            format!("r{o}"),
            "close pair",
            (format!("r{o}"), o as i64 + 1, 1),
            ("hammer".into(), 9, 1),
            x.clone(),
            y,
            8,
        ));
    }
    std::fs::write(dir.path().join("pair.uff"), gearlab::recording::uff::write(&uff)).unwrap();
    let frfs = (0..3)
        .map(|o| {
            format!(
                "      - {{channel: r{o}, frf: {{file: h{o}.csv, frequency: frequency_hz, real: real, imag: imag}}}}\n"
            )
        })
        .collect::<String>();
    let spec = format!(
        "title: close pair\nanalyses:\n  - id: narrow\n    kind: modal_identification\n    band_hz: [150, 175]\n    frfs:\n{frfs}  - id: wide\n    kind: modal_identification\n    band_hz: [50, 300]\n    frfs:\n{frfs}"
    );
    let p = dir.path().join("pair.yaml");
    std::fs::write(&p, spec).unwrap();
    let out = dir.path().join("out");
    gearlab::run(&p, Some(&out)).unwrap_or_else(|e| panic!("{e}"));
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    for (id, want) in [("narrow", &[161.8, 162.2][..]), ("wide", &[95.0, 161.8, 162.2, 231.0][..])] {
        let a = analysis(&r, id);
        assert!(a["error"].is_null(), "{id}: {}", a["error"]);
        let got = modes(a);
        assert_eq!(got.len(), want.len(), "{id}: {got:?}");
        for ((f, z), w) in got.iter().zip(want) {
            assert!((f - w).abs() <= 0.05, "{id}: {f} Hz against {w} Hz ({got:?})");
            let zeta = if *w == 95.0 || *w == 231.0 { 0.01 } else { 0.005 };
            assert!((z - zeta).abs() <= 0.2 * zeta, "{id}: ζ {z} at {f} Hz against {zeta}");
        }
        // sdypy-EMA's LSCF on the same FRFs and band, to the same order (40 poles), asked for gearlab's modes.
        let uff = dir.path().join("pair.uff");
        let (lo, hi) = if id == "narrow" { ("150", "175") } else { ("50", "300") };
        let list: Vec<String> = got.iter().map(|m| m.0.to_string()).collect();
        let args = ["tests/oracles/sdypy_lscf.py", uff.to_str().unwrap(), lo, hi, "40", &list.join(",")];
        let Some(o) = common::with_python("sdypy.EMA", "GEARLAB_REQUIRE_SDYPY", &args) else {
            return;
        };
        let theirs: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
        let tf: Vec<f64> = theirs["frequency_hz"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
        eprintln!("{id}: gearlab {:?} Hz, sdypy-EMA {tf:?} Hz", got.iter().map(|m| m.0).collect::<Vec<_>>());
        assert_eq!(tf.len(), got.len());
        for ((f, _), g) in got.iter().zip(&tf) {
            let tol = if (161.0..163.0).contains(f) { 0.4 } else { 0.05 };
            assert!((f - g).abs() <= tol, "{id}: gearlab {f} Hz, sdypy-EMA {g} Hz");
        }
    }
}
