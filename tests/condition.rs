//! Gear faults and condition monitoring: the indicators and the spectral kurtosis against an independent
//! numpy implementation, TSA against a jittered-speed synthetic signal, the fixed-sensor sideband rule of
//! equally spaced planets on the simulated gear test, a fault of zero size, and the shipped spec
//! `seeded-sun-tooth`.

mod common;

use gearlab::numerics::condition::{self as cm, MemberAngle, Meshing};
use gearlab::numerics::tracking::{rising_edges, Angle};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, StandardNormal};
use std::path::Path;

fn noise(n: usize, seed: u64, sd: f64) -> Vec<f64> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    (0..n)
        .map(|_| {
            let z: f64 = StandardNormal.sample(&mut rng);
            sd * z
        })
        .collect()
}

/// A gear-like revolution: mesh harmonics with sidebands, a local impulse at tooth 7, noise.
fn revolution(n: usize, z: usize, impulse: f64, seed: u64) -> Vec<f64> {
    let e = noise(n, seed, 0.05);
    (0..n)
        .map(|i| {
            let th = std::f64::consts::TAU * i as f64 / n as f64;
            let local = impulse * (-((th - 7.0 * std::f64::consts::TAU / z as f64) * 40.0).powi(2)).exp();
            (z as f64 * th).cos()
                + 0.3 * (2.0 * z as f64 * th + 0.4).cos()
                + 0.1 * ((z as f64 + 1.0) * th).cos()
                + 0.05 * th.cos()
                + local
                + e[i]
        })
        .collect()
}

/// Every indicator and the spectral kurtosis against numpy (tests/oracles/condition.py) to 1e-9, relative.
#[test]
fn indicators_and_spectral_kurtosis_agree_with_numpy() {
    let (n, z) = (1024, 37);
    let g = Meshing { mesh: z, shaft: 2 };
    let revs: Vec<Vec<f64>> = (0..3).map(|k| revolution(n, z, [0.0, 0.8, 3.0][k], k as u64 + 1)).collect();
    let base = cm::baseline_of(&revs[0], g);
    let ours: Vec<[f64; 12]> = revs
        .iter()
        .map(|x| {
            let i = cm::indicators(x, g, base);
            [i.rms, i.peak, i.crest_factor, i.kurtosis, i.fm0, i.fm4, i.m6a, i.m8a, i.na4, i.nb4, i.er, i.slf]
        })
        .collect();
    let sig: Vec<f64> =
        noise(8192, 11, 1.0).iter().enumerate().map(|(i, v)| v + if i % 300 < 5 { 4.0 } else { 0.0 }).collect();
    let frames = [16usize, 64, 256];
    let ours_sk: Vec<Vec<f64>> = frames.iter().map(|&f| cm::spectral_kurtosis(&sig, f)).collect();
    let input = serde_json::json!({
        "revolutions": revs, "mesh": z, "shaft": 2,
        "baseline": [base.residual_variance, base.envelope_variance],
        "sk_signal": sig, "sk_frames": frames,
    });
    let Some(theirs) = common::numpy_oracle("tests/oracles/condition.py", &input) else { return };
    for (k, row) in ours.iter().enumerate() {
        for (i, v) in row.iter().enumerate() {
            let t = theirs["indicators"][k][i].as_f64().unwrap();
            assert!((v - t).abs() <= 1e-9 * t.abs().max(1e-12), "revolution {k}, indicator {i}: {v} against numpy {t}");
        }
    }
    for (k, row) in ours_sk.iter().enumerate() {
        for (i, v) in row.iter().enumerate() {
            let t = theirs["sk"][k][i].as_f64().unwrap();
            assert!((v - t).abs() <= 1e-9 * t.abs().max(1.0), "frame {}, bin {i}: {v} against numpy {t}", frames[k]);
        }
    }
    // The impulse raises the kurtosis-type indicators of the difference signal.
    assert!(ours[2][5] > 2.0 * ours[0][5] && ours[2][8] > 2.0 * ours[0][8]);
}

/// TSA of a mesh waveform under a jittering speed recovers the waveform, and the noise left in it is the
/// noise over √M (M revolutions).
#[test]
fn tsa_of_a_jittered_signal_recovers_the_waveform() {
    let fs = 8192.0;
    let secs = 40.0;
    let n = (fs * secs) as usize;
    let z = 23.0;
    // Revolutions θ(t) = f·t + a·sin(2π·0.37·t)/(2π·0.37): the speed varies by ±15 %.
    let (f, a) = (2.5, 0.375);
    let rev = |t: f64| f * t + a * (std::f64::consts::TAU * 0.37 * t).sin() / (std::f64::consts::TAU * 0.37);
    let wave = |r: f64| (std::f64::consts::TAU * z * r).sin() + 0.4 * (std::f64::consts::TAU * 2.0 * z * r + 1.0).cos();
    let sd = 0.5;
    let e = noise(n, 3, sd);
    let x: Vec<f64> = (0..n).map(|i| wave(rev(i as f64 / fs)) + e[i]).collect();
    // A 32-pulse tacho, so that the angle between pulses follows the jitter.
    let tacho: Vec<f64> = (0..n).map(|i| (std::f64::consts::TAU * 32.0 * rev(i as f64 / fs)).sin()).collect();
    let pulses = rising_edges(&tacho, fs, 0.0);
    let angle = Angle::new(&pulses, 32).unwrap();
    let per_rev = 512;
    let t = cm::tsa(&x, fs, &MemberAngle { tacho: &angle, ratio: 1.0 }, per_rev, &|_| 1.0, 0..usize::MAX).unwrap();
    let m = t.revolutions as f64;
    assert!(m >= 95.0, "{m}");
    // The average's origin is the tacho's first pulse.
    let r0 = rev(pulses[0]);
    let err: Vec<f64> = (0..per_rev).map(|j| t.average[j] - wave(r0 + j as f64 / per_rev as f64)).collect();
    let left = cm::rms(&err);
    // The noise of one revolution over √M, within the estimator's spread (and the interpolation's error).
    let want = sd / m.sqrt();
    assert!((left - want).abs() < 0.2 * want, "left {left}, σ/√M = {want}");
    // The interpolation passes white noise with its Lanczos kernel's response, which falls near the
    // Nyquist frequency: a little less than σ.
    assert!(t.asynchronous_rms < sd && t.asynchronous_rms > 0.95 * sd, "{}", t.asynchronous_rms);
    assert!((t.effective_averages - m).abs() < 1e-9);
}

fn gear_spec(faults: &str, sensors: &str) -> String {
    r#"title: sidebands
gear:
  planets: 3
  pressure_angle_deg: 20
  teeth: {sun: 18, planet: 21, ring: 60}
  module_mm: 2
  carrier: {mass: 3, inertia_r2: 2, bearing: {k: 1e7, damping_ratio: 0.05}, torsion: {k: 1e7, damping_ratio: 0.05}}
  ring: {mass: 5, inertia_r2: 4, bearing: {k: 1e8, damping_ratio: 0.05}, torsion: {k: 1e9, damping_ratio: 0.05}}
  sun: {mass: 1, inertia_r2: 0.5, bearing: {k: 1e7, damping_ratio: 0.05}, torsion: {k: 1e6, damping_ratio: 0.05}}
  planet: {mass: 0.5, inertia_r2: 0.3, bearing: {k: 1e8, damping_ratio: 0.05}}
  mesh: {sun_planet: {k: 2e8, c: 400}, ring_planet: {k: 2e8, c: 400}}
recordings:
  - id: test
    gear_test:
      carrier_rpm: 60
      torque_nm: 50
      duration_s: 3
      sample_rate_hz: 1024
      noise: 0
      FAULTS
      sensors: SENSORS
analyses: [{id: modes, kind: modal}]
"#
    .replace("FAULTS", faults)
    .replace("SENSORS", sensors)
}

fn recording(dir: &Path, text: &str) -> gearlab::recording::Recording {
    let p = dir.join("spec.yaml");
    std::fs::write(&p, text).unwrap();
    let plan = gearlab::plan(&p).unwrap_or_else(|e| panic!("{e}"));
    plan.recordings.into_iter().next().unwrap()
}

/// |DFT| of x at bin k (the record holds whole periods of every line: 3 carrier revolutions, 10 of the
/// sun relative to the carrier).
fn line(x: &[f64], k: usize) -> f64 {
    let n = x.len() as f64;
    let (re, im) = x.iter().enumerate().fold((0.0, 0.0), |(a, b), (i, v)| {
        let w = std::f64::consts::TAU * k as f64 * i as f64 / n;
        (a + v * w.cos(), b - v * w.sin())
    });
    2.0 * (re * re + im * im).sqrt() / n
}

/// McFadden & Smith: a fixed ring sensor of a healthy gear with three equally spaced planets sees only
/// multiples of 3·f_c (carrier orders), to a millionth of the largest line (the start from rest leaves
/// e⁻²⁵ of the transient); a sun tooth fault adds the other orders,
/// its local-fault frequency N·f_sr = 10·f_c among them.
#[test]
fn a_fixed_sensor_sees_only_the_lines_the_planets_allow() {
    let dir = tempfile::tempdir().unwrap();
    let sensors = "{ring: {ring_angle_deg: 30, window_deg: 100}, sun x: {body: sun, dir: x}}";
    let healthy = recording(dir.path(), &gear_spec("faults: []", sensors));
    let faulty =
        recording(dir.path(), &gear_spec("faults: [{member: sun, tooth: 4, crack: {stiffness_loss: 0.5}}]", sensors));
    // Z_s/N = 6 is whole: every mesh harmonic excites rotational modes only (Parker's phasing rule), so the
    // healthy sun does not translate, and the fault makes it.
    let peak = |x: &[f64]| x.iter().fold(0.0f64, |a, v| a.max(v.abs()));
    assert!(peak(healthy.channel("sun x").unwrap()) < 1e-9 * peak(faulty.channel("sun x").unwrap()));
    for ch in ["ring"] {
        let h = healthy.channel(ch).unwrap();
        let f = faulty.channel(ch).unwrap();
        assert_eq!(h.len(), 3072);
        // Carrier order k sits at bin 3k; orders up to twice the mesh (60).
        let top = (1..=120).map(|k| line(h, 3 * k)).fold(0.0f64, f64::max);
        assert!(top > 0.0);
        for k in 1..=120usize {
            let (lh, lf) = (line(h, 3 * k), line(f, 3 * k));
            if gearlab::model::kinematics::healthy_sensor_line(k as i64, 3) {
                continue;
            }
            assert!(lh < 1e-6 * top, "{ch}: healthy order {k} has {lh:e} of {top:e}");
            if k == 10 {
                assert!(lf > 1e-4 * top, "{ch}: the sun fault's order 10 has only {lf:e} of {top:e}");
            }
        }
        // Lines between carrier orders (bins not a multiple of 3) are the sun's relative rotation's: none
        // in the healthy gear, which repeats every carrier revolution.
        for b in (1..360).filter(|b| b % 3 != 0) {
            assert!(line(h, b) < 1e-6 * top, "{ch}: healthy bin {b}");
        }
    }
}

/// A fault of zero size (an eccentricity of 0 µm) reproduces the healthy recording exactly.
#[test]
fn a_fault_of_zero_size_is_the_healthy_gear() {
    let dir = tempfile::tempdir().unwrap();
    let sensors = "{ring: {ring_angle_deg: 0}}";
    let healthy = recording(dir.path(), &gear_spec("faults: []", sensors));
    let zero = recording(dir.path(), &gear_spec("faults: [{member: planet2, eccentricity: {um: 0}}]", sensors));
    assert_eq!(healthy.channels, zero.channels);
}

/// The shipped spec: the healthy gear passes, the cracked and the broken tooth raise alarms (the spec's
/// own `expect:` holds the verdicts), and the broken tooth shows at the sun's local-fault frequency.
#[test]
fn seeded_sun_tooth_finds_the_faults() {
    let plan = gearlab::plan(Path::new("specs/seeded-sun-tooth.yaml")).unwrap();
    let r = gearlab::execute(&plan);
    for a in &r.analyses {
        assert!(a.result.is_ok(), "{}: {:?}", a.id, a.result.as_ref().err());
    }
    let j = r.results_json();
    let m = j["analyses"].as_array().unwrap().iter().find(|a| a["id"] == "monitor").unwrap();
    let recs = m["recordings"].as_array().unwrap();
    let verdicts: Vec<&str> = recs.iter().map(|x| x["verdict"].as_str().unwrap()).collect();
    assert_eq!(verdicts, ["healthy", "alarm", "alarm"]);
    let fsun = m["fault_frequencies"].as_array().unwrap().iter().find(|f| f["name"] == "sun local fault").unwrap()
        ["frequency_hz"]
        .as_f64()
        .unwrap();
    let broken = &recs[2];
    let f: Vec<f64> =
        broken["envelope_frequencies_hz"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    let a: Vec<f64> = broken["envelope_amplitude"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    let top = (1..a.len()).max_by(|&i, &k| a[i].total_cmp(&a[k])).unwrap();
    // The envelope's highest line is N·f_sr or a harmonic of it, to the spectrum's resolution.
    let h = (f[top] / fsun).round();
    assert!(h >= 1.0 && (f[top] - h * fsun).abs() <= 2.0 * (f[1] - f[0]), "peak at {} Hz, N·f_sr = {fsun} Hz", f[top]);
}

/// McFadden's windowed average points to the faulty planet: with a spall on planet 2, planet 2's average
/// (taken while it passes the sensor) carries the fault far above the other planets' averages.
#[test]
fn a_planet_average_through_its_window_finds_the_faulty_planet() {
    let dir = tempfile::tempdir().unwrap();
    let sensors = "{ring: {ring_angle_deg: 0}}";
    let mut text =
        gear_spec("faults: []", sensors).replace("duration_s: 3", "duration_s: 14").replace("noise: 0", "noise: 0.02");
    let head = text.split("analyses:").next().unwrap().to_string();
    let faulty = head.split("recordings:").nth(1).unwrap().replace("id: test", "id: faulty").replace(
        "faults: []",
        "faults: [{member: planet2, tooth: 5, spall: {depth_um: 20, width: 0.6}}]\n      seed: 2",
    );
    text = format!(
        "{head}{faulty}analyses:\n{}",
        ["planet1", "planet2", "planet3"]
            .iter()
            .map(|p| format!("  - id: {p}\n    kind: condition_monitoring\n    recordings: [faulty]\n    baseline: [test]\n    channel: ring\n    tacho: {{channel: tacho}}\n    average: {p}\n    sensor_angle_deg: 0\n"))
            .collect::<String>()
    );
    let p = dir.path().join("planets.yaml");
    std::fs::write(&p, &text).unwrap();
    let plan = gearlab::plan(&p).unwrap_or_else(|e| panic!("{e}\n{text}"));
    let r = gearlab::execute(&plan);
    for a in &r.analyses {
        assert!(a.result.is_ok(), "{}: {:?}", a.id, a.result.as_ref().err());
    }
    let j = r.results_json();
    let value = |id: &str, name: &str| {
        let a = j["analyses"].as_array().unwrap().iter().find(|a| a["id"] == id).unwrap();
        let cov = &a["coverage"];
        assert_eq!(cov["teeth_at_window_centre"], 7, "Z_p/gcd(Z_r, Z_p) = 21/3");
        assert_eq!(cov["every_tooth"], true);
        let x = &a["recordings"][0]["indicators"];
        x.as_array().unwrap().iter().find(|i| i["indicator"] == name).unwrap()["value"].as_f64().unwrap()
    };
    // Every planet turns at the same rate, so the others' averages are synchronous with planet 2's fault
    // too and see it through the central members' motion; the window lets the faulty planet's own mesh
    // dominate its average: its RMS is over twice, its NA4 (against the healthy variance) over ten times
    // the other planets'.
    for (name, factor) in [("RMS", 2.0), ("NA4", 10.0)] {
        let two = value("planet2", name);
        for other in ["planet1", "planet3"] {
            let v = value(other, name);
            assert!(two > factor * v, "{name}: planet 2 {two}, {other} {v}");
        }
    }
}
