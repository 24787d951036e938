//! Instrument data files written by independent writers, read back exactly: MAT-files level 5 by
//! `scipy.io.savemat` (`tests/fixtures/make_mat.py`, uncompressed and compressed); and the located errors
//! of variables that cannot be a recording.

use gearlab::recording::{self, ReadSpec};
use std::collections::BTreeMap;
use std::path::Path;

fn spec<'a>(channels: &'a [(String, String)], time: Option<&'a str>, rate: Option<f64>) -> ReadSpec<'a> {
    ReadSpec {
        time_column: time,
        sample_rate_hz: rate,
        channels,
        resample_hz: None,
        max_rows: 1 << 20,
        max_bytes: 1 << 24,
        dialect: Default::default(),
    }
}

fn chans(list: &[(&str, &str)]) -> Vec<(String, String)> {
    list.iter().map(|(a, b)| (a.to_string(), b.to_string())).collect()
}

fn x(t: f64) -> f64 {
    (-3.0 * t).exp() * (std::f64::consts::TAU * 85.0 * t).sin()
}

fn y(t: f64) -> f64 {
    0.5 * (std::f64::consts::TAU * 40.0 * t).cos()
}

#[test]
fn scipys_mat_files_read_back_exactly() {
    for file in ["tests/fixtures/scipy-v5.mat", "tests/fixtures/scipy-v5-compressed.mat"] {
        let c = chans(&[("x", "acc_x"), ("y", "acc_y"), ("counts", "counts"), ("bx", "both:1"), ("by", "both:2")]);
        let r = recording::load("m", Path::new(file), &spec(&c, Some("t"), None), BTreeMap::new()).unwrap();
        assert!((r.sample_rate_hz - 1000.0).abs() < 1e-9, "{file}: {}", r.sample_rate_hz);
        let n = r.channels[0].1.len();
        assert_eq!(n, 200, "{file}");
        for k in 0..n {
            let t = k as f64 / 1000.0;
            let ch = |i: usize| r.channels[i].1[k];
            assert!((ch(0) - x(t)).abs() <= 1e-15, "{file} x[{k}]");
            // Single precision: within half an ulp of f32.
            assert!((ch(1) - y(t)).abs() <= 3e-8, "{file} y[{k}]");
            assert_eq!(ch(2), (1000.0 * x(t)).round(), "{file} counts[{k}]");
            assert!((ch(3) - x(t)).abs() <= 1e-15 && (ch(4) - y(t)).abs() <= 1e-15, "{file} both[{k}]");
        }
    }
}

#[test]
fn mat_variables_that_are_no_channel_are_named_with_what_the_file_holds() {
    let f = Path::new("tests/fixtures/scipy-v5-compressed.mat");
    let err = |c: &[(&str, &str)]| {
        let c = chans(c);
        recording::load("m", f, &spec(&c, None, Some(1000.0)), BTreeMap::new()).unwrap_err().to_string()
    };
    let e = err(&[("a", "acc_z")]);
    assert!(e.contains("`acc_z`, which is not in the file") && e.contains("acc_x (1×200 double)"), "{e}");
    let e = err(&[("a", "info")]);
    assert!(e.contains("a struct variable, not real numbers"), "{e}");
    let e = err(&[("a", "units")]);
    assert!(e.contains("a char variable"), "{e}");
    let e = err(&[("a", "z")]);
    assert!(e.contains("(complex)"), "{e}");
    let e = err(&[("a", "both")]);
    assert!(e.contains("`both` is 200×2") && e.contains("`both:k`"), "{e}");
    let e = err(&[("a", "both:3")]);
    assert!(e.contains("`both` is 200×2"), "{e}");
}
