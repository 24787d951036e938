//! Instrument data files written by independent writers, read back exactly: MAT-files level 5 by
//! `scipy.io.savemat` and v7.3 (HDF5) by `hdf5storage` and h5py (`tests/fixtures/make_mat.py`, uncompressed
//! and compressed); Axivity `.cwa` files by
//! a writer that follows Open Movement's layout (`tests/fixtures/make_cwa.py`), read the same by gearlab as
//! by Open Movement's own loader (its readings stored in `tests/fixtures/cwa.json`); and the located errors
//! of files and variables that cannot be a recording; NI TDMS files by nptdms (`tests/fixtures/make_tdms.py`:
//! waveform timing, units, two segments, several storage types).

use gearlab::recording::{self, ReadSpec};
use std::collections::BTreeMap;
use std::path::Path;

fn spec<'a>(channels: &'a [(String, String)], time: Option<&'a str>, rate: Option<f64>) -> ReadSpec<'a> {
    ReadSpec {
        format: None,
        time_column: time,
        sample_rate_hz: rate,
        channels,
        resample_hz: None,
        max_rows: 1 << 20,
        max_bytes: 1 << 24,
        max_flops: 3e12,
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
    for file in
        ["tests/fixtures/scipy-v5.mat", "tests/fixtures/scipy-v5-compressed.mat", "tests/fixtures/hdf5storage-v73.mat"]
    {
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

/// MATLAB's default v7.3 storage: a chunked, shuffled, gzip-compressed, Fletcher-32 checked dataset.
#[test]
fn a_compressed_chunked_v73_variable_reads_back_exactly() {
    let c = chans(&[("s", "long")]);
    let f = Path::new("tests/fixtures/hdf5storage-v73.mat");
    let r = recording::load("m", f, &spec(&c, None, Some(1000.0)), BTreeMap::new()).unwrap();
    let s = &r.channels[0].1;
    assert_eq!(s.len(), 2000);
    for (k, v) in s.iter().enumerate() {
        let want = (std::f64::consts::TAU * 85.0 * k as f64 / 1000.0).sin();
        assert!((v - want).abs() <= 1e-15, "long[{k}] = {v}, want {want}");
    }
    // A damaged compressed chunk is a located error, not a panic or wrong numbers.
    let mut bytes = std::fs::read(f).unwrap();
    let dir = tempfile::tempdir().unwrap();
    let n = bytes.len();
    for b in &mut bytes[n - 600..n - 400] {
        *b ^= 0x5a;
    }
    let bad = dir.path().join("bad.mat");
    std::fs::write(&bad, &bytes).unwrap();
    let e = recording::load("m", &bad, &spec(&c, None, Some(1000.0)), BTreeMap::new()).unwrap_err().to_string();
    assert!(e.contains("bad.mat") && e.contains("v7.3"), "{e}");
}

#[test]
fn mat_variables_that_are_no_channel_are_named_with_what_the_file_holds() {
    for (file, shape) in [("scipy-v5-compressed.mat", "1×200"), ("hdf5storage-v73.mat", "1×200")] {
        let f = format!("tests/fixtures/{file}");
        let err = |c: &[(&str, &str)]| {
            let c = chans(c);
            recording::load("m", Path::new(&f), &spec(&c, None, Some(1000.0)), BTreeMap::new()).unwrap_err().to_string()
        };
        let e = err(&[("a", "acc_z")]);
        assert!(
            e.contains("`acc_z`, which is not in the file") && e.contains(&format!("acc_x ({shape} double)")),
            "{e}"
        );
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
}

#[test]
fn cwa_files_read_as_open_movements_loader_reads_them() {
    let fx: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string("tests/fixtures/cwa.json").unwrap()).unwrap();
    let true_rate = fx["true_rate_hz"].as_f64().unwrap();
    for (name, per) in [("ax3-packed.cwa", 120usize), ("ax3-unpacked.cwa", 80)] {
        let p = format!("tests/fixtures/{name}");
        let c = gearlab::recording::cwa::read_file(Path::new(&p), 1 << 20, 1 << 20).unwrap();
        assert_eq!((c.device, c.configured_rate_hz), ("AX3", 1600.0));
        let n = fx[name]["samples"].as_u64().unwrap() as usize;
        assert_eq!(c.time.len(), n);
        let om = &fx[name]["openmovement"];
        let last_anchor = n - per;
        for (j, i) in om["index"].as_array().unwrap().iter().enumerate() {
            let i = i.as_u64().unwrap() as usize;
            for axis in 0..3 {
                let want = om["accel_g"][j][axis].as_f64().unwrap();
                assert!(
                    (c.channels[axis].1[i] / gearlab::recording::cwa::G - want).abs() < 1e-12,
                    "{name} sample {i} axis {axis}"
                );
            }
            // openmovement holds the last block's samples at its time stamp (np.interp does not
            // extrapolate); gearlab continues at the last blocks' rate. Between the anchors they agree, to the
            // 2.4e-7 s that openmovement's f64 Unix times (~1.7e9 s) resolve.
            if i <= last_anchor {
                let want = om["time"][j].as_f64().unwrap();
                assert!((c.time[i] - want).abs() < 1e-6, "{name} time of sample {i}: {} vs {want}", c.time[i]);
            }
        }
        // The achieved rate is the logger's, not the configured 1600 Hz: to the 1/32768 s the time stamps
        // keep over the file's span (0.9 s: 0.05 Hz), twice over for the writer's floor.
        let achieved = (n - 1) as f64 / c.time[n - 1];
        let tol = 2.0 * true_rate / 32768.0 / c.time[n - 1];
        assert!((achieved - true_rate).abs() < tol, "{name}: {achieved} Hz");
        // As a recording: the achieved rate reported, resampled to the configured rate as in the thesis.
        let ch = chans(&[("x", "x"), ("z", "3")]);
        let mut s = spec(&ch, None, None);
        s.resample_hz = Some(1600.0);
        let r = recording::load("a", Path::new(&p), &s, BTreeMap::new()).unwrap();
        assert!((r.achieved_rate_hz.unwrap() - true_rate).abs() < tol);
        assert_eq!(r.sample_rate_hz, 1600.0);
        // z: 1 g of gravity plus 0.1 g at 3.1 Hz, in m/s².
        let mean = r.channels[1].1.iter().sum::<f64>() / r.channels[1].1.len() as f64;
        assert!((mean / gearlab::recording::cwa::G - 1.0).abs() < 0.05, "{mean}");
        let e = {
            let ch = chans(&[("a", "gx")]);
            recording::load("a", Path::new(&p), &spec(&ch, None, None), BTreeMap::new()).unwrap_err().to_string()
        };
        assert!(e.contains("its axes: x, y, z"), "{e}");
    }
}

#[test]
fn a_corrupt_cwa_block_is_located() {
    let mut b = std::fs::read("tests/fixtures/ax3-packed.cwa").unwrap();
    b[1024 + 512 * 3 + 100] ^= 0x10;
    let e = gearlab::recording::cwa::read(Path::new("x.cwa"), &b, 1 << 20).unwrap_err().to_string();
    assert!(e.contains("block 4 (byte 2560): fails its checksum"), "{e}");
    let e = gearlab::recording::cwa::read(Path::new("x.cwa"), &b[..3000], 1 << 20).unwrap_err().to_string();
    assert!(e.contains("not whole 512-byte blocks"), "{e}");
}

#[test]
fn nptdms_files_read_back_with_their_timing_and_units() {
    let p = Path::new("tests/fixtures/nptdms.tdms");
    let all = gearlab::recording::tdms::read_file(p, 1 << 20, 1 << 20, 1 << 24).unwrap();
    let names: Vec<String> = all.iter().map(|c| format!("{}/{}", c.group, c.name)).collect();
    assert_eq!(names, ["rig/acc_x", "rig/acc_y", "rig/acc_g", "rig/counts", "rig/untimed", "other/acc_x"]);
    assert!(all.iter().all(|c| c.data.len() == 300), "both segments are read");
    let c = chans(&[("x", "rig/acc_x"), ("y", "acc_y"), ("g", "acc_g"), ("counts", "counts")]);
    let r = recording::load("t", p, &spec(&c, None, None), BTreeMap::new()).unwrap();
    assert_eq!(r.sample_rate_hz, 2000.0);
    for k in 0..300 {
        let t = k as f64 / 2000.0;
        let ch = |i: usize| r.channels[i].1[k];
        assert!((ch(0) - x(t)).abs() <= 1e-15, "x[{k}]");
        assert!((ch(1) - y(t)).abs() <= 3e-8, "y[{k}]");
        // Stored in g, read in m/s².
        assert!((ch(2) - x(t)).abs() <= 1e-15, "g[{k}]");
        assert_eq!(ch(3), (1000.0 * x(t)).round(), "counts[{k}]");
    }
    let err = |c: &[(&str, &str)]| {
        let c = chans(c);
        recording::load("t", p, &spec(&c, None, None), BTreeMap::new()).unwrap_err().to_string()
    };
    let e = err(&[("a", "acc_x")]);
    assert!(e.contains("a name several groups use") && e.contains("rig/acc_x, other/acc_x"), "{e}");
    let e = err(&[("a", "untimed")]);
    assert!(e.contains("has no timing"), "{e}");
    let e = err(&[("a", "other/acc_x")]);
    assert!(e.contains("`furlong`, a unit gearlab does not convert"), "{e}");
    let e = err(&[("a", "acc_z")]);
    assert!(e.contains("not a numeric channel") && e.contains("(or 1 to 6)"), "{e}");
    // Truncated: a located error, never a panic.
    let b = std::fs::read(p).unwrap();
    for cut in [10, 27, 100, b.len() / 2, b.len() - 3] {
        let r = gearlab::recording::tdms::read(p, &b[..cut], 1 << 20);
        assert!(r.is_err(), "cut at {cut}");
    }
}
