//! Real files of the field, written by software no one here wrote, read as their own software reads them
//! (`tests/fixtures/corpus/`, its sources and licences in `SOURCES.md`): every WAV and MAT-file of scipy's
//! test suite against `scipy.io.wavfile` and `scipy.io.loadmat` (v7.3 against h5py), pyuff's exports of
//! Testlab, m+p, Simcenter and other software against pyuff, LabVIEW and DAQmx TDMS files of npTDMS's test
//! data against npTDMS, and Open Movement's own AX3 example recording
//! against Open Movement's loader. What the reference readers give is in `oracle.json`
//! (`make_oracle.py`; CI recomputes it with `--check`).
//!
//! Tolerances: samples within 1e-9 of each channel's peak (most are exact), rates exact (an AX3's to
//! 1e-12 relative: its loader's Unix times resolve 2.4e-7 s), dimensions and names equal. A file the
//! reference refuses is refused here with a message naming what is wrong; a file read here that the
//! reference refuses, or the other way round, is listed below with the reason.

use gearlab::recording::{self, ReadSpec};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

const DIR: &str = "tests/fixtures/corpus";

fn oracle() -> BTreeMap<String, Value> {
    serde_json::from_str(&std::fs::read_to_string(format!("{DIR}/oracle.json")).unwrap()).unwrap()
}

fn spec(channels: &[(String, String)]) -> ReadSpec<'_> {
    ReadSpec {
        format: None,
        time_column: None,
        sample_rate_hz: None,
        channels,
        resample_hz: None,
        max_rows: 1 << 22,
        max_bytes: 1 << 26,
        max_flops: 1e12,
        dialect: Default::default(),
    }
}

/// `got` against the reference's values (all of them, or every `step`-th), within 1e-9 of the peak.
fn same(what: &str, got: &[f64], want: &Value) {
    let n = want["n"].as_u64().unwrap() as usize;
    assert_eq!(got.len(), n, "{what}: {} values, the reference has {n}", got.len());
    let step = want["step"].as_u64().unwrap_or(1) as usize;
    let peak = want["peak"].as_f64().unwrap();
    let tol = 1e-9 * peak.max(f64::MIN_POSITIVE);
    for (j, w) in want["values"].as_array().unwrap().iter().enumerate() {
        let (g, w) = (got[j * step], w.as_f64().unwrap());
        assert!((g - w).abs() <= tol, "{what}[{}]: {g} vs {w} (peak {peak})", j * step);
    }
    if let Some(sum) = want["sum"].as_f64() {
        let s: f64 = got.iter().sum();
        assert!((s - sum).abs() <= 1e-9 * peak * n as f64, "{what}: sum {s} vs {sum}");
    }
}

fn files(o: &BTreeMap<String, Value>, folder: &str) -> Vec<(String, PathBuf)> {
    let v: Vec<(String, PathBuf)> = o
        .keys()
        .filter(|k| k.starts_with(&format!("{folder}/")))
        .map(|k| (k.clone(), Path::new(DIR).join(k)))
        .collect();
    assert!(!v.is_empty(), "no {folder} files in the oracle");
    v
}

/// What gearlab says of the files the reference refuses: a fragment of its message.
fn refusal(key: &str) -> &'static str {
    match key {
        "scipy-wav/test-44100Hz-le-1ch-4bytes-early-eof-no-data.wav" => "holds no `data` chunk",
        "scipy-wav/test-44100Hz-le-1ch-4bytes-incomplete-chunk.wav" => "ends inside a chunk header",
        "scipy-wav/test-8000Hz-le-1ch-1byte-ulaw.wav" => "μ-law (format 7), which gearlab does not read",
        // Three channels in 4-byte frames (and a byte rate that disagrees): not a whole sample per channel.
        "scipy-wav/test-8000Hz-le-3ch-5S-24bit-inconsistent.wav" => "3 channels in frames of 4 bytes",
        "scipy-mat/bad_miuint32.mat" => "is 2147483649×10 but holds 10 values",
        "scipy-mat/corrupted_zlib_checksum.mat" => "does not inflate",
        "scipy-mat/corrupted_zlib_data.mat" => "does not inflate",
        "scipy-mat/debigged_m4.mat" => "the file ends before its values: the file is truncated",
        "scipy-mat/malformed1.mat" => "the file is truncated",
        _ => "",
    }
}

#[test]
fn wav_files_read_as_scipy_reads_them() {
    let o = oracle();
    for (key, path) in files(&o, "scipy-wav") {
        let want = &o[&key];
        let nch = want["channels"].as_array().map_or(8, |c| c.len());
        let ch: Vec<(String, String)> = (1..=nch).map(|k| (format!("c{k}"), k.to_string())).collect();
        let got = recording::read_wav_file(&path, &spec(&ch));
        if let Some(r) = want["refused"].as_str() {
            let e = got.err().unwrap_or_else(|| panic!("{key}: scipy refuses it ({r}), gearlab read it")).to_string();
            assert!(!refusal(&key).is_empty() && e.contains(refusal(&key)), "{key}: {e}");
            continue;
        }
        let (f, cols, short) = got.unwrap_or_else(|e| panic!("{key}: {e}"));
        assert_eq!(f.sample_rate as u64, want["rate_hz"].as_u64().unwrap(), "{key}");
        for (c, w) in cols.iter().zip(want["channels"].as_array().unwrap()) {
            same(&key, c, w);
        }
        // scipy warns of a file that ends early; so does gearlab.
        let warned = want["warned"].as_array().unwrap().iter().any(|w| w.as_str().unwrap().contains("prematurely"));
        assert_eq!(short.is_some(), warned, "{key}: {short:?}");
    }
}

#[test]
fn a_wav_recording_that_ends_early_says_so() {
    let ch = vec![("a".to_string(), "1".to_string())];
    let r = recording::load(
        "w",
        Path::new(&format!("{DIR}/scipy-wav/test-44100Hz-le-1ch-4bytes-early-eof.wav")),
        &spec(&ch),
        BTreeMap::new(),
    )
    .unwrap();
    assert_eq!(r.channels[0].1.len(), 236);
    assert!(r.warnings.iter().any(|w| w.contains("announces 4410 samples per channel but the file ends after 236")));
}

#[test]
fn mat_files_read_as_scipy_and_h5py_read_them() {
    let o = oracle();
    for (key, path) in files(&o, "scipy-mat") {
        let want = &o[&key];
        let got = recording::mat::read_file(&path, 1 << 26, 1 << 24);
        if let Some(r) = want["refused"].as_str() {
            // A name in non-ASCII UTF-8 (`äray_name`): scipy refuses it, MATLAB writes and reads it; read.
            if key.ends_with("bad_miutf8_array_name.mat") {
                assert_eq!(got.unwrap()[0].name, "äray_name");
                continue;
            }
            let e = got.err().unwrap_or_else(|| panic!("{key}: scipy refuses it ({r}), gearlab read it")).to_string();
            assert!(!refusal(&key).is_empty() && e.contains(refusal(&key)), "{key}: {e}");
            continue;
        }
        let vars = got.unwrap_or_else(|e| panic!("{key}: {e}"));
        for (name, w) in want["variables"].as_object().unwrap() {
            let v = vars.iter().find(|v| &v.name == name).unwrap_or_else(|| panic!("{key}: no `{name}`"));
            let shape: Vec<usize> =
                w["shape"].as_array().unwrap().iter().map(|s| s.as_u64().unwrap() as usize).collect();
            let dims = shape.first().map(|r| (*r, shape[1..].iter().product::<usize>()));
            match w["kind"].as_str().unwrap() {
                "numeric" => {
                    assert!(v.is_numeric(), "{key}: `{name}` is {}", v.class);
                    assert_eq!(Some(v.dims), dims, "{key}: `{name}`");
                    same(&format!("{key}: {name}"), &v.data, w);
                }
                "complex" => assert!(v.complex && Some(v.dims) == dims, "{key}: `{name}` {v:?}"),
                "char" => assert_eq!((v.class, Some(v.dims)), ("char", dims), "{key}: `{name}`"),
                "sparse" => assert_eq!((v.class, Some(v.dims)), ("sparse", dims), "{key}: `{name}`"),
                // Cells, structs, objects and function handles: named with their class, not read.
                _ => assert!(!v.is_numeric(), "{key}: `{name}` is {}", v.class),
            }
        }
    }
}

/// UFF datasets 58 as pyuff reads them, and datasets 55 (modes) likewise.
#[test]
fn uff_files_read_as_pyuff_reads_them() {
    let o = oracle();
    for (key, path) in files(&o, "pyuff") {
        let sets = o[&key]["sets"].as_array().unwrap();
        let f58: Vec<&Value> = sets.iter().filter(|s| s["type"] == 58).collect();
        let f55: Vec<&Value> = sets.iter().filter(|s| s["type"] == 55).collect();
        let got = recording::read_uff(&path, 1 << 26);
        if key.ends_with("dataset_milestone_in_header.uff") {
            // Its header announces 2,508,876 values and the file holds 42 (a cut excerpt): pyuff returns the
            // 42 without a word, gearlab refuses the truncated dataset.
            assert!(got.unwrap_err().to_string().contains("announces 2508876 values (2508876 numbers) but holds 42"));
            continue;
        }
        if f58.is_empty() {
            let e = got.unwrap_err().to_string();
            let mut kinds: Vec<String> = sets.iter().map(|s| s["type"].to_string()).collect();
            kinds.dedup();
            assert!(
                e.contains("holds no dataset 58") && e.contains(&kinds[..kinds.len().min(2)].join(", ")),
                "{key}: {e}"
            );
        } else {
            let fs = got.unwrap_or_else(|e| panic!("{key}: {e}"));
            assert_eq!(fs.len(), f58.len(), "{key}");
            for (f, w) in fs.iter().zip(&f58) {
                assert_eq!(f.function_type as u64, w["func_type"].as_u64().unwrap(), "{key}");
                assert_eq!(f.complex, w["complex"].as_bool().unwrap(), "{key}");
                same(&key, &f.y.iter().map(|c| c.re).collect::<Vec<_>>(), &w["re"]);
                if f.complex {
                    same(&key, &f.y.iter().map(|c| c.im).collect::<Vec<_>>(), &w["im"]);
                }
                let (x0, x1) = (w["x0"].as_f64().unwrap(), w["x1"].as_f64().unwrap());
                assert!((f.x[0] - x0).abs() <= 1e-12 * x1.abs().max(1.0), "{key}: x0 {}", f.x[0]);
                assert!((f.x[f.x.len() - 1] - x1).abs() <= 1e-9 * x1.abs().max(1.0), "{key}: x1");
                // Latin-1 `²` (a byte pyuff shows as U+FFFD) reads as `²`, and the unit converts.
                assert!(f.axes[1].units.contains('²') || !w["ordinate_units"].as_str().unwrap().contains('\u{fffd}'));
            }
        }
        if !f55.is_empty() {
            let bytes = std::fs::read(&path).unwrap();
            let modes = recording::uff::read_modes(&path, &bytes).unwrap_or_else(|e| panic!("{key}: {e}"));
            assert_eq!(modes.len(), f55.len(), "{key}");
            for (m, w) in modes.iter().zip(&f55) {
                match w["analysis_type"].as_u64().unwrap() {
                    3 => {
                        let (re, im) = (w["eig"][0].as_f64().unwrap(), w["eig"][1].as_f64().unwrap());
                        assert_eq!(m.pole.map(|p| (p.re, p.im)), Some((re, im)), "{key}");
                        // One definition on both sides of a validation: the undamped |λ|/2π.
                        let wn = re.hypot(im);
                        assert!((m.frequency_hz - wn / std::f64::consts::TAU).abs() < 1e-12 * wn, "{key}");
                        assert!((m.damping_ratio + re / wn).abs() < 1e-12, "{key}");
                    }
                    _ => assert_eq!(m.frequency_hz, w["freq"].as_f64().unwrap(), "{key}"),
                }
                let nodes: Vec<u64> = w["nodes"].as_array().unwrap().iter().map(|n| n.as_u64().unwrap()).collect();
                assert_eq!(m.nodes.iter().map(|n| n.0 as u64).collect::<Vec<_>>(), nodes, "{key}");
                for (node, comps) in m.nodes.iter().zip(w["components"].as_array().unwrap()) {
                    for (c, v) in comps.as_array().unwrap().iter().enumerate() {
                        let (re, im) = (v[0].as_f64().unwrap(), v[1].as_f64().unwrap());
                        assert!((node.1[c].re - re).abs() <= 1e-12 && (node.1[c].im - im).abs() <= 1e-12, "{key}");
                    }
                }
            }
        }
    }
}

/// Testlab's accelerance label `(1/N)*(m/s²)` (Latin-1 `²`, numerator data type "general") converts, and
/// says by its dimension that the FRF is an accelerance; a PSD offered as an FRF is refused with what the
/// file holds.
#[test]
fn a_compound_frf_unit_converts_and_names_its_quantity() {
    use gearlab::input::files::{Files, FrfRead};
    let read = |f: &str| FrfRead {
        path: Path::new(DIR).join("pyuff").join(f),
        frequency: None,
        function: None,
        real: None,
        imag: None,
        magnitude: None,
        quantity: None,
    };
    let m = Files::default().load_frf(&read("non_ascii_header.uff"), 1 << 20).unwrap();
    let fs = recording::read_uff(&Path::new(DIR).join("pyuff/non_ascii_header.uff"), 1 << 20).unwrap();
    assert_eq!(fs[0].axes[1].units, "(1/N)*(m/s²)");
    for (k, (f, h)) in m.f.iter().zip(&m.h).enumerate().skip(1) {
        // Accelerance to receptance: over (iω)² = −ω².
        let w = std::f64::consts::TAU * f;
        let want = fs[0].y[k] / -(w * w);
        assert!((h - want).norm() <= 1e-15 * want.norm(), "{f} Hz: {h} vs {want}");
    }
    let e = Files::default().load_frf(&read("sample_dataset58_psd.uff"), 1 << 20).unwrap_err().to_string();
    assert!(e.contains("holds no FRF") && e.contains("1 × power spectral density (type 9)"), "{e}");
}

/// LabVIEW's and DAQmx's TDMS files as npTDMS reads them, scaled: a DAQmx log of raw ADC codes with its
/// linear scale to volts, big-endian waveforms, digital lines, time stamps.
#[test]
fn tdms_files_read_as_nptdms_reads_them() {
    let o = oracle();
    for (key, path) in files(&o, "nptdms") {
        let got = recording::tdms::read_file(&path, 1 << 26, 1 << 24, 1 << 24).unwrap_or_else(|e| panic!("{key}: {e}"));
        for w in o[&key]["channels"].as_array().unwrap() {
            let (g, n) = (w["group"].as_str().unwrap(), w["channel"].as_str().unwrap());
            let c = got.iter().find(|c| c.group == g && c.name == n).unwrap_or_else(|| panic!("{key}: no {g}/{n}"));
            if w.get("values").is_some() {
                assert!(c.numeric && c.unread.is_none(), "{key}: {g}/{n}");
                same(&format!("{key}: {g}/{n}"), &c.data, w);
            }
        }
    }
}

/// Open Movement's own AX3 example (firmware that stamps whole seconds): the samples exactly as its loader
/// reads them, the rate of its time stamps from the first to the last block anchor, and as a recording the
/// samples untouched at that rate (not interpolated through the anchors' one-sample jitter).
#[test]
fn an_ax3_recording_reads_as_open_movements_loader_reads_it() {
    let o = oracle();
    let key = "openmovement/example-610-steps.cwa";
    let w = &o[key];
    let path = Path::new(DIR).join(key);
    let c = recording::cwa::read_file(&path, 1 << 22, 1 << 22).unwrap();
    assert_eq!(c.time.len() as u64, w["samples"].as_u64().unwrap());
    assert_eq!(c.configured_rate_hz, w["configured_rate_hz"].as_f64().unwrap());
    let rate = w["anchor_rate_hz"].as_f64().unwrap();
    assert!((c.rate_hz - rate).abs() <= 1e-12 * rate, "{} vs the loader's {rate}", c.rate_hz);
    for (i, t) in w["times_at"].as_object().unwrap() {
        let i: usize = i.parse().unwrap();
        assert!((c.time[i] - t.as_f64().unwrap()).abs() < 1e-6, "time of sample {i}");
    }
    for (axis, want) in w["accel_g"].as_array().unwrap().iter().enumerate() {
        let g: Vec<f64> = c.channels[axis].1.iter().map(|v| v / recording::cwa::G).collect();
        same(&format!("{key} axis {axis}"), &g, want);
    }
    // The logger's clock drifts 61 ms from one steady rate over the 12 minutes: evenly spaced samples.
    assert!(c.clock_departure_s > 0.05 && c.clock_departure_s < 0.07, "{}", c.clock_departure_s);
    let ch = vec![("z".to_string(), "z".to_string())];
    let r = recording::load("ax3", &path, &spec(&ch), BTreeMap::new()).unwrap();
    assert_eq!(r.sample_rate_hz, c.rate_hz);
    assert_eq!(r.channels[0].1, c.channels[2].1);
    assert!(r.source.contains("its clock ran at 98.518"), "{}", r.source);
}
