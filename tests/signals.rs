//! Recordings and signal analyses (thesis chapter 6): readers, resampling, the PCA oracle, and the shipped
//! specs `spinning-test` and `pca-carrier-planet`.

use gearlab::analysis::signals::pca::pca;
use gearlab::model::simulate::signals::{mix, sources, Source};
use gearlab::numerics::spectral::Welch;
use gearlab::recording::{load, resample, ReadSpec};
use serde_json::Value;
use std::collections::BTreeMap;
use std::path::Path;

fn results(spec: &str) -> Value {
    let plan = gearlab::plan(Path::new(&format!("specs/{spec}.yaml"))).unwrap();
    let r = gearlab::execute(&plan);
    for a in &r.analyses {
        assert!(a.result.is_ok(), "{}: {:?}", a.id, a.result.as_ref().err());
    }
    r.results_json()
}

/// A random orthonormal m×m matrix (Gram–Schmidt of seeded numbers).
fn orthonormal(m: usize, seed: u64) -> Vec<Vec<f64>> {
    let mut s = seed;
    let mut next = || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (s >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut cols: Vec<Vec<f64>> = Vec::new();
    while cols.len() < m {
        let mut v: Vec<f64> = (0..m).map(|_| next()).collect();
        for c in &cols {
            let d: f64 = v.iter().zip(c).map(|(a, b)| a * b).sum();
            for (x, y) in v.iter_mut().zip(c) {
                *x -= d * y;
            }
        }
        let n = v.iter().map(|x| x * x).sum::<f64>().sqrt();
        if n > 1e-6 {
            cols.push(v.into_iter().map(|x| x / n).collect());
        }
    }
    // mixing[channel][source] = column `source`.
    (0..m).map(|i| (0..m).map(|k| cols[k][i]).collect()).collect()
}

#[test]
fn pca_recovers_uncorrelated_sources_and_orthonormal_mixing() {
    for seed in [1u64, 2, 3, 4] {
        let m = 3;
        let a = orthonormal(m, seed);
        // Broadband sources of variances 9, 4, 1: eigenvalues must be 2σ²/fs (one-sided white density),
        // eigenvectors the mixing columns.
        let fs = 1000.0;
        let n = 400_000;
        let src = sources(
            &[Source::Noise { amplitude: 3.0 }, Source::Noise { amplitude: 2.0 }, Source::Noise { amplitude: 1.0 }],
            fs,
            n,
            seed,
        );
        let x = mix(&src, &a);
        let refs: Vec<&[f64]> = x.iter().map(|c| c.as_slice()).collect();
        let w = Welch::for_resolution(fs, 15.625);
        let p = pca(&w, &refs).unwrap();
        let inner: Vec<usize> = (1..p.frequencies.len() - 1).collect();
        for (j, var) in [9.0, 4.0, 1.0].iter().enumerate() {
            let mean = inner.iter().map(|&k| p.eigenvalues[k][j]).sum::<f64>() / inner.len() as f64;
            let want = 2.0 * var / fs;
            assert!((mean - want).abs() < 0.05 * want, "seed {seed}, PC{}: {mean} vs {want}", j + 1);
            // |⟨v_j, a_j⟩|² averaged over frequency ≈ 1 (phase is free).
            let mac = inner
                .iter()
                .map(|&k| {
                    let v = &p.vectors[k][j];
                    let dot: num_complex::Complex<f64> = (0..m).map(|i| v[i].conj() * a[i][j]).sum();
                    dot.norm_sqr()
                })
                .sum::<f64>()
                / inner.len() as f64;
            assert!(mac > 0.97, "seed {seed}, PC{}: MAC {mac}", j + 1);
        }
        // Virtual coherences sum to 1 over the components, for every channel and frequency.
        for i in 0..m {
            for k in 0..p.frequencies.len() {
                let s: f64 = (0..m).map(|j| p.virtual_coherence[i][j][k]).sum();
                assert!((s - 1.0).abs() < 1e-9, "channel {i}, bin {k}: {s}");
            }
        }
    }
}

#[test]
fn pca_of_a_sinusoid_is_rank_one_with_the_mixing_column() {
    let a = orthonormal(4, 9);
    let fs = 1024.0;
    let n = 65_536;
    let src = sources(
        &[
            Source::Sine { frequency_hz: 64.0, amplitude: 1.0, phase_rad: 0.3, am: None },
            Source::Sine { frequency_hz: 200.0, amplitude: 0.5, phase_rad: 1.0, am: None },
            Source::Noise { amplitude: 1e-4 },
            Source::Noise { amplitude: 1e-4 },
        ],
        fs,
        n,
        5,
    );
    let x = mix(&src, &a);
    let refs: Vec<&[f64]> = x.iter().map(|c| c.as_slice()).collect();
    let w = Welch::for_resolution(fs, 4.0);
    let p = pca(&w, &refs).unwrap();
    for (f0, col) in [(64.0, 0usize), (200.0, 1)] {
        let k = p.frequencies.iter().position(|f| (*f - f0).abs() < 1e-9).unwrap();
        let v = &p.vectors[k][0];
        let dot: num_complex::Complex<f64> = (0..4).map(|i| v[i].conj() * a[i][col]).sum();
        assert!((dot.norm() - 1.0).abs() < 1e-6, "{f0} Hz: |⟨v, a⟩| = {}", dot.norm());
        assert!(p.eigenvalues[k][1] < 1e-6 * p.eigenvalues[k][0]);
    }
}

#[test]
fn resampling_is_linear_interpolation() {
    // Jittered time stamps of a linear signal: linear interpolation is exact.
    let t: Vec<f64> = (0..1000).map(|k| k as f64 / 1000.0 + 0.0003 * ((k * 7919) % 13) as f64 / 13.0).collect();
    let x: Vec<f64> = t.iter().map(|t| 3.0 * t - 1.0).collect();
    let y = resample(&t, &x, 800.0);
    for (k, v) in y.iter().enumerate() {
        let tk = t[0] + k as f64 / 800.0;
        assert!((v - (3.0 * tk - 1.0)).abs() < 1e-12);
    }
}

#[test]
fn csv_dialects_and_wav_load_alike() {
    let dir = tempfile::tempdir().unwrap();
    let rows: Vec<(f64, f64, f64)> = (0..50).map(|k| (k as f64 / 100.0, (k as f64).sin(), (k as f64).cos())).collect();
    let write = |name: &str, sep: &str, header: bool| {
        let mut s = String::new();
        if header {
            s.push_str(&format!("time{sep}ax{sep}ay\n"));
        }
        for r in &rows {
            s.push_str(&format!("{}{sep}{}{sep}{}\n", r.0, r.1, r.2));
        }
        let p = dir.path().join(name);
        std::fs::write(&p, s).unwrap();
        p
    };
    let named = vec![("a".to_string(), "ax".to_string()), ("b".to_string(), "ay".to_string())];
    let numbered = vec![("a".to_string(), "2".to_string()), ("b".to_string(), "3".to_string())];
    let mut loaded = Vec::new();
    for (file, cols, tc) in [
        (write("comma.csv", ",", true), &named, "time"),
        (write("semi.csv", ";", true), &named, "time"),
        (write("space.txt", "  ", false), &numbered, "1"),
    ] {
        let spec = ReadSpec {
            format: None,
            time_column: Some(tc),
            sample_rate_hz: None,
            channels: cols,
            resample_hz: None,
            max_rows: 1000,
            max_bytes: 1 << 30,
            max_flops: 3e12,
            dialect: Default::default(),
        };
        loaded.push(load("r", &file, &spec, BTreeMap::new()).unwrap());
    }
    for r in &loaded {
        assert!((r.sample_rate_hz - 100.0).abs() < 1e-9);
        assert_eq!(r.channels[0].1.len(), 50);
        for (k, v) in r.channels[1].1.iter().enumerate() {
            assert!((v - (k as f64).cos()).abs() < 1e-12);
        }
    }
    // WAV (float), channels by number.
    let wav = dir.path().join("r.wav");
    let mut w = hound::WavWriter::create(
        &wav,
        hound::WavSpec {
            channels: 2,
            sample_rate: 100,
            bits_per_sample: 32,
            sample_format: hound::SampleFormat::Float,
        },
    )
    .unwrap();
    for r in &rows {
        w.write_sample(r.1 as f32).unwrap();
        w.write_sample(r.2 as f32).unwrap();
    }
    w.finalize().unwrap();
    let chans = vec![("b".to_string(), "2".to_string())];
    let r = load(
        "w",
        &wav,
        &ReadSpec {
            format: None,
            time_column: None,
            sample_rate_hz: None,
            channels: &chans,
            resample_hz: None,
            max_rows: 1000,
            max_bytes: 1 << 30,
            max_flops: 3e12,
            dialect: Default::default(),
        },
        BTreeMap::new(),
    )
    .unwrap();
    assert_eq!(r.sample_rate_hz, 100.0);
    assert!((r.channels[0].1[7] - 7f64.cos()).abs() < 1e-6);
}

#[test]
fn spinning_test_mesh_peaks_follow_eq_6_1() {
    let r = results("spinning-test");
    let a = &r["analyses"][0];
    let recs = a["recordings"].as_array().unwrap();
    assert_eq!(recs.len(), 6);
    for rec in recs {
        let rpm = rec["condition"]["carrier_rpm"].as_f64().unwrap();
        for (ch, peak) in rec["mesh_peak"].as_object().unwrap() {
            let f = peak["frequency_hz"].as_f64().unwrap();
            assert!((f - 185.0 * rpm / 60.0).abs() <= 1.0, "{} {ch}: {f}", rec["id"]);
        }
    }
    // The mesh level grows with load in the simulation (as the thesis's carrier radial response does).
    let lvl: Vec<f64> = recs.iter().map(|r| r["mesh_peak"]["carrier_radial"]["level_db"].as_f64().unwrap()).collect();
    assert!(lvl.windows(2).all(|w| w[1] > w[0]), "{lvl:?}");
}

#[test]
fn pca_names_the_carrier_at_rotation_and_the_planet_at_the_mesh() {
    let r = results("pca-carrier-planet");
    let p = r["analyses"].as_array().unwrap().iter().find(|a| a["id"] == "sources").unwrap();
    let bands = p["bands"].as_array().unwrap();
    let band = |n: &str| bands.iter().find(|b| b["band"] == n).unwrap();
    assert_eq!(band("rotation")["dominant_component"], 1);
    assert_eq!(band("rotation")["channel"], "carrier_radial");
    assert_eq!(band("mesh")["channel"], "planet_x");
    assert!((band("mesh")["peak_hz"].as_f64().unwrap() - 317.65).abs() <= 1.0);
    assert_eq!(p["channels"].as_array().unwrap().len(), 4);
    // Eigenvalues descending at every frequency.
    for ev in p["eigenvalues"].as_array().unwrap() {
        let v: Vec<f64> = ev.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect();
        assert!(v.windows(2).all(|w| w[0] >= w[1]));
    }
}

fn read(
    path: &std::path::Path,
    time: Option<&str>,
    chans: &[(String, String)],
    resample_hz: Option<f64>,
) -> gearlab::error::Result<gearlab::recording::Recording> {
    let spec = ReadSpec {
        format: None,
        time_column: time,
        sample_rate_hz: None,
        channels: chans,
        resample_hz,
        max_rows: 1 << 20,
        max_bytes: 1 << 30,
        max_flops: 3e12,
        dialect: Default::default(),
    };
    load("r", path, &spec, BTreeMap::new())
}

#[test]
fn european_and_quoted_csv_exports_read_as_written() {
    let dir = tempfile::tempdir().unwrap();
    let chans = vec![("a".to_string(), "acc, m/s2".to_string())];
    // `;` with decimal commas (a European spreadsheet export).
    let eu = dir.path().join("eu.csv");
    std::fs::write(&eu, "\"time, s\";\"acc, m/s2\"\n0,000;1,5\n0,010;-2,25\n0,020;3e-1\n").unwrap();
    let r = read(&eu, Some("time, s"), &chans, None).unwrap();
    // (The time column is resampled onto its own mean rate by interpolation: equal to rounding.)
    let close = |a: &[f64], b: &[f64]| a.len() == b.len() && a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12);
    assert!(close(&r.channels[0].1, &[1.5, -2.25, 0.3]), "{:?}", r.channels[0].1);
    assert!((r.sample_rate_hz - 100.0).abs() < 1e-9);
    // Quoted headers that hold the separator, with `,` separating; a quoted number; "" inside quotes.
    let q = dir.path().join("q.csv");
    std::fs::write(&q, "\"time, s\",\"acc, m/s2\",\"note \"\"x\"\"\"\n0,1,7\n0.01,\"2\",8\n0.02,3,9\n").unwrap();
    let r = read(&q, Some("time, s"), &chans, None).unwrap();
    assert!(close(&r.channels[0].1, &[1.0, 2.0, 3.0]), "{:?}", r.channels[0].1);
    let named = vec![("n".to_string(), "note \"x\"".to_string())];
    assert!(close(&read(&q, Some("1"), &named, None).unwrap().channels[0].1, &[7.0, 8.0, 9.0]));
    // Tabs.
    let tab = dir.path().join("t.tsv");
    std::fs::write(&tab, "t\tacc, m/s2\n0\t1\n0.5\t2\n1\t3\n").unwrap();
    assert!(close(&read(&tab, Some("t"), &chans, None).unwrap().channels[0].1, &[1.0, 2.0, 3.0]));
    // A row with a field too many names the separator it was split by; an open quote is located.
    let bad = dir.path().join("bad.csv");
    std::fs::write(&bad, "t;acc, m/s2\n0;1\n1;2;3\n").unwrap();
    let e = read(&bad, Some("t"), &chans, None).unwrap_err().to_string();
    assert!(
        e.contains("bad.csv:3:1") && e.contains("has 3 fields where the first row has 2 (fields separated by `;`)"),
        "{e}"
    );
    std::fs::write(&bad, "t,\"acc, m/s2\n0,1\n").unwrap();
    let e = read(&bad, Some("t"), &chans, None).unwrap_err().to_string();
    assert!(e.contains("bad.csv:1:1") && e.contains("quoted field opened on this line is not closed"), "{e}");
    // RFC 4180: a quoted header may hold a line break (exports that put the unit on a second line), and a
    // byte-order mark before it is not part of the first name.
    let multi = dir.path().join("multi.csv");
    std::fs::write(&multi, "\u{feff}t,\"acc\n(m/s2)\"\n0,1\n0.5,2\n1,3\n").unwrap();
    let named = vec![("a".to_string(), "acc\n(m/s2)".to_string())];
    let r = read(&multi, Some("t"), &named, None).unwrap();
    assert!(close(&r.channels[0].1, &[1.0, 2.0, 3.0]) && (r.sample_rate_hz - 2.0).abs() < 1e-12);
    // Columns aligned with runs of spaces (instrument text exports): found on the first row.
    let ws = dir.path().join("ws.txt");
    std::fs::write(&ws, "# exported\n  t     acc\n  0     1\n  0.5   2\n  1     3   \n").unwrap();
    let named = vec![("a".to_string(), "acc".to_string())];
    let r = read(&ws, Some("t"), &named, None).unwrap();
    assert!(close(&r.channels[0].1, &[1.0, 2.0, 3.0]) && (r.sample_rate_hz - 2.0).abs() < 1e-12);
    let named = vec![("a".to_string(), "acc\n(m/s2)".to_string())];
    // A row past a wrapped header is located on its own line.
    std::fs::write(&multi, "t,\"acc\n(m/s2)\"\n0,1\n0.5,x\n").unwrap();
    let e = read(&multi, Some("t"), &named, None).unwrap_err().to_string();
    assert!(e.contains("multi.csv:4:1") && e.contains("column 2 holds `x`"), "{e}");
}

/// The amplitude of the tone at `f` in x sampled at `fs` (least-squares fit of a sine and a cosine).
fn amplitude(x: &[f64], fs: f64, f: f64) -> f64 {
    let (mut c, mut s) = (0.0, 0.0);
    for (k, v) in x.iter().enumerate() {
        let p = std::f64::consts::TAU * f * k as f64 / fs;
        c += v * p.cos();
        s += v * p.sin();
    }
    2.0 * c.hypot(s) / x.len() as f64
}

#[test]
fn resampling_to_a_lower_rate_does_not_alias() {
    // A 3 kHz tone and a 1 kHz tone recorded at 10 kHz (time column), resampled to 4 kHz: the 3 kHz tone is
    // above the new Nyquist frequency (2 kHz) and must not fold onto 1 kHz; the 1 kHz tone stays.
    let dir = tempfile::tempdir().unwrap();
    let fs = 10_000.0;
    let mut text = String::from("t,a,b\n");
    for k in 0..20_000 {
        let t = k as f64 / fs;
        text.push_str(&format!(
            "{t},{},{}\n",
            (std::f64::consts::TAU * 3000.0 * t).sin(),
            (std::f64::consts::TAU * 1000.0 * t).sin()
        ));
    }
    let p = dir.path().join("tone.csv");
    std::fs::write(&p, text).unwrap();
    let chans = vec![("a".to_string(), "a".to_string()), ("b".to_string(), "b".to_string())];
    let r = read(&p, Some("t"), &chans, Some(4000.0)).unwrap();
    assert_eq!(r.sample_rate_hz, 4000.0);
    let (a, b) = (&r.channels[0].1, &r.channels[1].1);
    // Away from the ends (the filter's half-length).
    let (a, b) = (&a[100..a.len() - 100], &b[100..b.len() - 100]);
    // Below −80 dB of the tone.
    assert!(amplitude(a, 4000.0, 1000.0) < 1e-4, "3 kHz folded onto 1 kHz: {}", amplitude(a, 4000.0, 1000.0));
    assert!((amplitude(b, 4000.0, 1000.0) - 1.0).abs() < 1e-3, "1 kHz kept: {}", amplitude(b, 4000.0, 1000.0));
    // The removed tone is reported; the 1 kHz channel lost nothing and is not.
    assert_eq!(r.warnings.len(), 1, "{:?}", r.warnings);
    assert!(r.warnings[0].starts_with("channel `a`: 100.0 % of its power lies above 2000 Hz"), "{}", r.warnings[0]);
    // Linear interpolation, as before, would have folded it (the reason for the band-limited path).
    let t: Vec<f64> = (0..20_000).map(|k| k as f64 / fs).collect();
    let raw: Vec<f64> = t.iter().map(|t| (std::f64::consts::TAU * 3000.0 * t).sin()).collect();
    let lin = resample(&t, &raw, 4000.0);
    assert!(amplitude(&lin[100..lin.len() - 100], 4000.0, 1000.0) > 0.1);
    // A constant stays exact to the ends.
    let c = gearlab::recording::resample_band_limited(&t, &vec![2.5; t.len()], 4000.0);
    assert!(c.iter().all(|v| (v - 2.5).abs() < 1e-12));
}

#[test]
fn a_stated_dialect_overrides_the_guess() {
    let dir = tempfile::tempdir().unwrap();
    let chans = vec![("a".to_string(), "a".to_string())];
    let p = dir.path().join("s.txt");
    // `;` and decimal commas stated rather than guessed.
    std::fs::write(&p, "t;a\n0;1,5\n0,5;2,5\n1;3,5\n").unwrap();
    let with = |delimiter: Option<char>, decimal_comma: Option<bool>| {
        let spec = ReadSpec {
            format: None,
            time_column: Some("t"),
            sample_rate_hz: None,
            channels: &chans,
            resample_hz: None,
            max_rows: 100,
            max_bytes: 1 << 20,
            max_flops: 3e12,
            dialect: gearlab::recording::Dialect { delimiter, decimal_comma },
        };
        load("r", &p, &spec, BTreeMap::new())
    };
    let r = with(Some(';'), Some(true)).unwrap();
    assert!((r.channels[0].1[1] - 2.5).abs() < 1e-12 && (r.sample_rate_hz - 2.0).abs() < 1e-12);
    // `decimal: point` refuses `1,5`, naming the row and column.
    let e = with(Some(';'), Some(false)).unwrap_err().to_string();
    assert!(e.contains("s.txt:2:1") && e.contains("column 2 holds `1,5`"), "{e}");
    // `decimal: comma` refuses `1.5`.
    std::fs::write(&p, "t;a\n0;1.5\n1;2\n").unwrap();
    let e = with(Some(';'), Some(true)).unwrap_err().to_string();
    assert!(e.contains("holds `1.5`"), "{e}");
}

/// `units:` shows a PSD in the unit asked for with the dB reference asked for: PSD in g²/Hz is the SI PSD
/// over 9.80665² (to 1e-12, relative), a level in dB re (1 µm/s²)²/Hz is 10·log10(P_SI/1e-12) (to 1e-9 dB),
/// and the axis and table say so; a unit of another quantity is a located error.
#[test]
fn spectra_are_shown_in_the_units_and_db_reference_asked_for() {
    let t = tempfile::tempdir().unwrap();
    let spec = |units: &str| {
        format!(
            "title: t\nrecordings:\n  - id: r\n    simulate: {{sample_rate_hz: 200, duration_s: 4, seed: 3, sources: [{{name: s, kind: sine, frequency_hz: 20, amplitude: 3}}, {{name: n, kind: noise, amplitude: 0.1}}], mixing: {{s: [1, 1]}}}}\nanalyses:\n  - {{id: p, kind: spectra, recordings: [r], resolution_hz: 1{units}}}\n"
        )
    };
    let run = |name: &str, units: &str| {
        let path = t.path().join(format!("{name}.yaml"));
        std::fs::write(&path, spec(units)).unwrap();
        let plan = gearlab::plan(&path).map_err(|e| e.to_string())?;
        let r = gearlab::execute(&plan);
        r.analyses[0].result.as_ref().map(|_| r.results_json()).map_err(|e| e.message.clone())
    };
    let si = run("si", "").unwrap();
    let g = run("g", ", units: {acceleration: g, db_reference: 1 µm/s^2}").unwrap();
    let (a, b) = (&si["analyses"][0], &g["analyses"][0]);
    let (p_si, p_g) = (f64s(&a["recordings"][0]["channels"]["s"]), f64s(&b["recordings"][0]["channels"]["s"]));
    assert!(p_si.len() > 50 && p_si.len() == p_g.len());
    for (x, y) in p_si.iter().zip(&p_g) {
        assert!((y - x / (9.80665f64 * 9.80665)).abs() <= 1e-12 * x.abs(), "{y} g²/Hz from {x} (m/s²)²/Hz");
    }
    assert_eq!(b["units"]["psd_unit"], "g²/Hz");
    assert_eq!(b["units"]["db_reference"], "1 (µm/s²)²/Hz");
    // The 20 Hz line's level against the reference, from the SI PSD.
    let f = f64s(&b["frequencies_hz"]);
    let k = f.iter().position(|v| (*v - 20.0).abs() < 1e-9).unwrap();
    let rendered =
        gearlab::report::render(&gearlab::execute(&gearlab::plan(&t.path().join("g.yaml")).unwrap())).unwrap();
    let svg = rendered
        .files
        .iter()
        .find(|(n, _)| n.ends_with(".svg"))
        .map(|(_, b)| String::from_utf8_lossy(b).to_string())
        .unwrap();
    assert!(svg.contains("PSD (dB re 1 (µm/s²)²/Hz)"), "the axis names its reference");
    let csv = rendered
        .files
        .iter()
        .find(|(n, _)| n.ends_with("figure-1-1.csv"))
        .map(|(_, b)| String::from_utf8_lossy(b).to_string())
        .unwrap();
    let at20: f64 = csv
        .lines()
        .find(|l| l.split(',').nth(1).is_some_and(|x| x.parse::<f64>().is_ok_and(|x| (x - 20.0).abs() < 1e-9)))
        .unwrap()
        .split(',')
        .nth(2)
        .unwrap()
        .parse()
        .unwrap();
    assert!((at20 - 10.0 * (p_si[k] / 1e-12).log10()).abs() < 1e-9, "{at20} dB");
    let e = run("bad", ", units: {acceleration: mm/s}").unwrap_err();
    assert!(e.contains("units.acceleration") && e.contains("not a unit of acceleration"), "{e}");
}

fn f64s(v: &Value) -> Vec<f64> {
    v.as_array().unwrap().iter().map(|x| x.as_f64().unwrap()).collect()
}

/// PCA's coherence and eigenvector plots are drawn only where the component is above the noise floor: the
/// floor is the median of the smallest eigenvalue (recomputed here from results.json), and a point of the
/// virtual-coherence data is empty exactly where its component's eigenvalue is under floor + 10 dB.
#[test]
fn pca_plots_leave_out_components_at_the_noise_floor() {
    let plan = gearlab::plan(Path::new("specs/pca-carrier-planet.yaml")).unwrap();
    let report = gearlab::execute(&plan);
    let r = report.results_json();
    let a = r["analyses"].as_array().unwrap().iter().find(|a| a["kind"] == "pca").unwrap();
    let ev: Vec<Vec<f64>> = a["eigenvalues"].as_array().unwrap().iter().map(f64s).collect();
    let mut smallest: Vec<f64> = ev.iter().skip(1).map(|e| *e.last().unwrap()).collect();
    smallest.sort_by(f64::total_cmp);
    let floor = smallest[smallest.len() / 2];
    assert!((a["noise_floor"].as_f64().unwrap() - floor).abs() <= 1e-12 * floor);
    let threshold = floor * 10f64.powf(a["noise_floor_db"].as_f64().unwrap() / 10.0);
    let id = a["id"].as_str().unwrap();
    let rendered = gearlab::report::render(&report).unwrap();
    let csv = rendered
        .files
        .iter()
        .find(|(n, _)| n == &format!("figures/{id}/figure-2-1.csv"))
        .map(|(_, b)| String::from_utf8_lossy(b).to_string())
        .unwrap();
    let f = f64s(&a["frequencies_hz"]);
    let (mut shown, mut hidden) = (0, 0);
    for line in csv.lines().skip(1) {
        let cells: Vec<&str> = line.split(',').collect();
        let j: usize = cells[0].trim_start_matches("PC").parse::<usize>().unwrap() - 1;
        let k = f.iter().position(|x| (x - cells[1].parse::<f64>().unwrap()).abs() < 1e-9).unwrap();
        let above = ev[k][j] >= threshold;
        assert_eq!(!cells[2].is_empty(), above, "PC{} at {} Hz: λ = {} against {threshold}", j + 1, f[k], ev[k][j]);
        if above {
            shown += 1
        } else {
            hidden += 1
        }
    }
    assert!(shown > 100 && hidden > 100, "{shown} shown, {hidden} left out");
}
