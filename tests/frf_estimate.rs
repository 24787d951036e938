//! FRF estimation (`frf_estimate`, `numerics::estimate`) against independent implementations and the model:
//! H1, H2 and coherence against scipy.signal (continuous record, Hann segments) and numpy's rfft (impact
//! records with force and exponential windows) on the same signals, stored once by
//! `tests/fixtures/make_frf_estimate.py`; FRFs estimated from simulated hammer tests against the model's
//! receptance within the random error their coherence implies; the shipped hammer-test spec's rejections
//! and bearing stiffnesses (thesis Table 4-4).

use gearlab::numerics::estimate::{self, Estimator, Spectra};
use gearlab::numerics::C64;
use serde_json::Value;
use std::path::Path;

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// The fixture's signals, computed as `make_frf_estimate.py` computes them.
fn signals() -> (Vec<f64>, Vec<f64>) {
    let n = 3000;
    let f: Vec<f64> = (0..n)
        .map(|k| {
            let k = k as f64;
            (0.37 * k).sin()
                + 0.6 * (1.13 * k + 0.4).sin()
                + 0.4 * (2.71 * k + 1.1).sin()
                + 0.3 * (0.0007 * k * k).sin()
        })
        .collect();
    let mut y = vec![0.0; n];
    for i in 0..n {
        let mut v = 0.6 * f[i];
        if i >= 1 {
            v += 0.3 * f[i - 1] + 0.25 * y[i - 1];
        }
        if i >= 3 {
            v -= 0.2 * f[i - 3];
        }
        y[i] = v;
    }
    let e = |k: f64| 0.2 * (0.0011 * k * k + 0.5).sin() + 0.1 * (2.9 * k).sin();
    (f, y.iter().enumerate().map(|(k, v)| v + e(k as f64)).collect())
}

/// Compares estimates bin by bin to 1e-10 relative.
fn compare(s: &Spectra, want: &Value, bins: std::ops::Range<usize>, what: &str) {
    let (h1r, h1i, h2r, h2i, coh) = (
        f64s(&want["h1_re"]),
        f64s(&want["h1_im"]),
        f64s(&want["h2_re"]),
        f64s(&want["h2_im"]),
        f64s(&want["coherence"]),
    );
    for k in bins {
        let h1 = s.frf(k, 0, Estimator::H1).unwrap()[0];
        let h2 = s.frf(k, 0, Estimator::H2).unwrap()[0];
        let (w1, w2) = (C64::new(h1r[k], h1i[k]), C64::new(h2r[k], h2i[k]));
        assert!((h1 - w1).norm() <= 1e-10 * w1.norm(), "{what} H1 bin {k}: {h1} vs {w1}");
        assert!((h2 - w2).norm() <= 1e-10 * w2.norm(), "{what} H2 bin {k}: {h2} vs {w2}");
        let g = s.coherence(k, 0, 0);
        assert!((g - coh[k]).abs() <= 1e-10 * coh[k].max(1e-6), "{what} coherence bin {k}: {g} vs {}", coh[k]);
    }
}

#[test]
fn h1_h2_and_coherence_match_scipy_and_numpy() {
    let fx: Value =
        serde_json::from_str(&std::fs::read_to_string("tests/fixtures/frf_estimate.json").unwrap()).unwrap();
    let (f, y) = signals();
    let fs = fx["fs"].as_f64().unwrap();
    // Continuous: scipy.signal.csd / welch / coherence, Hann 200, overlap 100, no detrending.
    let c = &fx["continuous"];
    let w = estimate::hann(200);
    let s = Spectra::of_records(&[&f], &[&y], &estimate::segments(f.len(), 200, 100), 200, &w, &w, fs);
    assert_eq!(s.records, 29);
    let gff = f64s(&c["gff"]);
    for (k, want) in gff.iter().enumerate() {
        assert!((s.gff(k, 0) - want).abs() <= 1e-10 * want, "Gff bin {k}: {} vs {want}", s.gff(k, 0));
        assert!((s.f[k] - f64s(&c["f"])[k]).abs() < 1e-12);
    }
    compare(&s, c, 0..101, "continuous");
    // Impact records with a force window and an exponential window (numpy.fft.rfft).
    let i = &fx["impact"];
    let n = i["n"].as_u64().unwrap() as usize;
    let starts: Vec<usize> = i["starts"].as_array().unwrap().iter().map(|v| v.as_u64().unwrap() as usize).collect();
    let keep = i["keep"].as_u64().unwrap() as usize;
    let tau = i["tau_samples"].as_f64().unwrap() / fs;
    let wexp = estimate::exponential_window(n, tau, fs);
    let wf: Vec<f64> = estimate::force_window(n, keep).iter().zip(&wexp).map(|(a, b)| a * b).collect();
    let s = Spectra::of_records(&[&f], &[&y], &starts, n, &wf, &wexp, fs);
    compare(&s, i, 0..501, "impact");
}

/// The test rig (two planets, the damping of Table 4-6) held in rotation by a torsional support of the
/// carrier, so that every mode decays and a hammer test can be simulated on it.
const RIG: &str = r#"
title: rig hammer test
gear:
  planets: 2
  pressure_angle_deg: 20
  carrier: {mass: 1.00, inertia_r2: 2.41, bearing: {k: 0.965e6, c: 19.65}, torsion: {k: 1.0e6, c: 300}}
  ring:    {mass: 4.30, inertia_r2: 6.22, bearing: {k: 1.64e7, c: 53.22}, torsion: {k: 2.54e8, c: 661}}
  sun:     {mass: 2.00, inertia_r2: 1.00, bearing: {k: 1.02e6, c: 28.57}}
  planet:  {mass: 0.432, inertia_r2: 0.23, bearing: {k: 3.82e4, c: 2.56}}
  mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}
recordings:
  - id: hammer
    hammer_test:
      excitation: {body: sun, dir: x}
      responses: {sun_x: {body: sun, dir: x}, carrier_x: {body: carrier, dir: x}}
      sample_rate_hz: 8192
      hits: 8
      spacing_s: 4.0
analyses:
  - id: est
    kind: frf_estimate
    recordings: [hammer]
    references: [force]
    responses: [sun_x, carrier_x]
    trigger: {level: 0.05}
    record_s: 3.5
    band_hz: [10, 400]
  - id: model
    kind: frf
    frame: fixed
    frequency_hz: {from: 10.0, to: 400, points: 1366}
    points: [{body: sun, dir: x}]
    transfers: [{response: {body: carrier, dir: x}, excitation: {body: sun, dir: x}}]
"#;

fn run(dir: &Path, text: &str) -> Value {
    let p = dir.join("spec.yaml");
    std::fs::write(&p, text).unwrap();
    let plan = gearlab::plan(&p).expect("valid spec");
    let r = gearlab::execute(&plan);
    for a in &r.analyses {
        assert!(a.result.is_ok(), "{}: {:?}", a.id, a.result.as_ref().err());
    }
    r.results_json()
}

fn analysis<'a>(r: &'a Value, id: &str) -> &'a Value {
    r["analyses"].as_array().unwrap().iter().find(|a| a["id"] == id).unwrap()
}

#[test]
fn a_hammer_test_on_the_rig_gives_its_receptance_within_the_random_error() {
    // Where γ² ≥ 0.9 the H1 estimate differs from the model's receptance by a complex error whose parts
    // each have the normalised random error ε = √(1 − γ²)/(|γ|·√(2·records)) as standard deviation: the
    // RMS of |H1 − H|/(|H|·ε) is then √2 (≈ 1.6 with the coherence itself estimated from 8 records), and
    // over ~1250 bins no bin lies beyond 6ε.
    let dir = tempfile::tempdir().unwrap();
    let r = run(dir.path(), RIG);
    let (e, m) = (analysis(&r, "est"), analysis(&r, "model"));
    assert_eq!(e["averages"], 8);
    let f = f64s(&e["frequencies_hz"]);
    assert_eq!(f.len(), f64s(&m["frequencies_hz"]).len());
    for (ci, name) in ["sun_x", "carrier_x"].iter().enumerate() {
        let est = &e["frfs"][ci];
        assert_eq!(est["response"], *name);
        let c = &m["curves"][ci]["speeds"][0];
        let (mag, ph) = (f64s(&c["magnitude_db"]), f64s(&c["phase_deg"]));
        let (re, im, coh, eps) =
            (f64s(&est["h1_re"]), f64s(&est["h1_im"]), f64s(&est["coherence"]), &est["random_error"]);
        let (mut sum, mut count, mut worst) = (0.0, 0, 0.0f64);
        for k in 0..f.len() {
            assert!((f[k] - f64s(&m["frequencies_hz"])[k]).abs() < 1e-9);
            if coh[k] < 0.9 {
                continue;
            }
            let model = C64::from_polar(10f64.powf(mag[k] / 20.0), ph[k].to_radians());
            let got = C64::new(re[k], im[k]);
            let z = (got - model).norm() / model.norm() / eps[k].as_f64().unwrap();
            sum += z * z;
            count += 1;
            worst = worst.max(z);
        }
        let rms = (sum / count as f64).sqrt();
        assert!(count > 1000, "{name}: only {count} bins with γ² ≥ 0.9");
        assert!(rms < 2.0 && worst < 6.0, "{name}: RMS {rms} and largest {worst} random errors");
    }
}

#[test]
fn the_shipped_hammer_test_rejects_the_bad_hits_and_finds_table_4_4() {
    let r = {
        let plan = gearlab::plan(Path::new("specs/hammer-test.yaml")).unwrap();
        gearlab::execute(&plan).results_json()
    };
    let x = analysis(&r, "frf-x");
    let rec = x["records"].as_array().unwrap();
    assert_eq!(rec.len(), 6);
    // Hit 3 is a double hit 4 ms after the first impact, hit 5 overloads the accelerometer.
    assert!((rec[2]["double_hit_s"].as_f64().unwrap() - 0.004).abs() < 2e-4, "{}", rec[2]);
    assert_eq!(rec[4]["overloaded"][0], "acc_x");
    let used: Vec<bool> = rec.iter().map(|r| r["accepted"].as_bool().unwrap()).collect();
    assert_eq!(used, [true, true, false, true, false, true]);
    for (id, k) in [("carrier-x", 0.50e6), ("carrier-y", 1.43e6)] {
        let b = analysis(&r, id);
        let got = b["stiffness_n_per_m"].as_f64().unwrap();
        assert!((got / k - 1.0).abs() < 0.02, "{id}: {got}");
        // η = 2ζ = 0.02 once the exponential window's 2/(τ·ω_n) (0.028 at 112 Hz with τ = 0.1 s) is out.
        assert!((b["loss_factor"].as_f64().unwrap() - 0.02).abs() < 0.002, "{id}: {}", b["loss_factor"]);
    }
}

#[test]
fn without_noise_the_estimate_is_the_windowed_model_exactly() {
    // A noise-free hammer test of an SDOF: the exponentially windowed record is the response of the
    // system with its pole moved by −1/τ; converted at s = iω + 1/τ the receptance is that system's to
    // the leakage of the record's end (here below 1e-4 from 100 Hz up), and the stiffness and loss factor
    // come back to 0.1 %.
    let dir = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("specs/hammer-test.yaml").unwrap().replace("      seed: 11", "      seed: 11\n      noise: {force: 0, response: 0}").replace(
        "      double_hit: {hit: 3, delay_s: 0.004, ratio: 0.3}\n      overload: {hit: 5, channel: acc_x, level: 0.6}\n",
        "",
    );
    let r = run(dir.path(), &text);
    let x = analysis(&r, "frf-x");
    let tau = x["exponential_window_s"].as_f64().unwrap();
    let f = f64s(&x["frequencies_hz"]);
    let (re, im) = (f64s(&x["frfs"][0]["h1_re"]), f64s(&x["frfs"][0]["h1_im"]));
    for k in 0..f.len() {
        let s = C64::new(1.0 / tau, std::f64::consts::TAU * f[k]);
        let h = C64::new(1.0, 0.0) / (s * s * 1.0 + s * 14.142 + 0.5e6);
        let err = (C64::new(re[k], im[k]) - h).norm() / h.norm();
        if f[k] >= 100.0 {
            assert!(err < 1e-4, "{} Hz: {err}", f[k]);
        }
    }
    let b = analysis(&r, "carrier-x");
    assert!((b["stiffness_n_per_m"].as_f64().unwrap() / 0.5e6 - 1.0).abs() < 1e-3, "{}", b["stiffness_n_per_m"]);
    assert!((b["loss_factor"].as_f64().unwrap() / 0.02 - 1.0).abs() < 2e-3, "{}", b["loss_factor"]);
}

#[test]
fn the_estimated_frfs_file_reads_back_with_the_reported_values() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("report");
    gearlab::run(Path::new("specs/hammer-test.yaml"), Some(&out)).unwrap();
    let json: Value = serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let p = out.join("files/frf-x/estimated-frfs.uff");
    let all = gearlab::recording::uff::read(&p, &std::fs::read_to_string(&p).unwrap()).unwrap();
    assert_eq!(all.len(), 1);
    let x = analysis(&json, "frf-x");
    let (re, im) = (f64s(&x["frfs"][0]["h1_re"]), f64s(&x["frfs"][0]["h1_im"]));
    assert_eq!(all[0].function_type, 4);
    assert_eq!(all[0].axes[1].data_type, 8);
    assert_eq!(all[0].y.len(), re.len());
    for (k, v) in all[0].y.iter().enumerate() {
        let want = C64::new(re[k], im[k]);
        assert!((v - want).norm() <= 1e-9 * want.norm(), "{k}: {v} vs {want}");
    }
}
