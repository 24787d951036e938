//! Welch PSD and CSD against scipy.signal.welch / csd, values computed once with
//! `tests/fixtures/make_welch.py` and stored in `tests/fixtures/welch.json`.

use gearlab::numerics::spectral::Welch;
use serde_json::Value;

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

#[test]
fn welch_and_csd_match_scipy_to_1e9() {
    let fx: Value = serde_json::from_str(&std::fs::read_to_string("tests/fixtures/welch.json").unwrap()).unwrap();
    let (x, y) = (f64s(&fx["x"]), f64s(&fx["y"]));
    let fs = fx["fs"].as_f64().unwrap();
    for case in fx["cases"].as_array().unwrap() {
        let n = case["nperseg"].as_u64().unwrap() as usize;
        let w = Welch { fs, nperseg: n, noverlap: n / 2, symmetric: false, detrend: true };
        let f = w.frequencies();
        for (a, b) in f.iter().zip(f64s(&case["f"])) {
            assert!((a - b).abs() <= 1e-12 * b.max(1.0));
        }
        let pxx = w.psd(&x);
        let want = f64s(&case["pxx"]);
        assert_eq!(pxx.len(), want.len());
        let top = want.iter().fold(0.0f64, |a, b| a.max(*b));
        for (a, b) in pxx.iter().zip(&want) {
            assert!((a - b).abs() <= 1e-9 * b.abs().max(1e-6 * top), "nperseg {n}: {a} vs {b}");
        }
        let s = w.csd_matrix(&[&x, &y]);
        for (k, (re, im)) in f64s(&case["pxy_re"]).iter().zip(f64s(&case["pxy_im"])).enumerate() {
            let got = s[0][1][k];
            let mag = (re * re + im * im).sqrt().max(1e-6 * top);
            assert!(
                (got.re - re).abs() <= 1e-9 * mag && (got.im - im).abs() <= 1e-9 * mag,
                "csd bin {k}: {got} vs {re}+{im}i"
            );
        }
    }
}
