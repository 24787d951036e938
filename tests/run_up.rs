//! `kind: run_up` on the simulated run-up of `specs/test-rig-run-up.yaml` (the rig driven by transmission
//! error at the mesh frequency while the carrier ramps from 300 to 700 rpm): the tacho gives the ramp, the
//! order cut of 1× mesh peaks within 2 % of every speed where the model's Campbell diagram has the mesh line
//! cross a mode the transmission error excites (the translational ones, by planet phasing), and shows no
//! resonance at the crossings it cannot excite; the speed–frequency map is labelled with units.

use std::path::Path;

#[test]
fn order_tracking_finds_every_excited_crossing_within_two_percent() {
    let dir = tempfile::tempdir().unwrap();
    let out = dir.path().join("out");
    let s = gearlab::run(Path::new("specs/test-rig-run-up.yaml"), Some(&out)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.failed, 0);
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let a = r["analyses"].as_array().unwrap().iter().find(|a| a["kind"] == "run_up").unwrap();
    // The tacho's speed is the simulated ramp, 300 + 400·t/20 rpm, to 0.1 %.
    let (t, rpm) = (a["speed"]["time_s"].as_array().unwrap(), a["speed"]["rpm"].as_array().unwrap());
    assert!(t.len() > 100);
    for (t, v) in t.iter().zip(rpm) {
        let want = 300.0 + 400.0 * t.as_f64().unwrap() / 20.0;
        assert!((v.as_f64().unwrap() - want).abs() < 1e-3 * want, "{t} s: {v} rpm against {want}");
    }
    let crossings = a["crossings"].as_array().unwrap();
    let excited: Vec<&serde_json::Value> = crossings.iter().filter(|c| c["excited"] == true).collect();
    assert_eq!(excited.len(), 2, "{crossings:?}");
    for c in &excited {
        assert_eq!(c["type"], "translational");
        let (p, m) = (c["predicted_rpm"].as_f64().unwrap(), c["measured_rpm"].as_f64().unwrap_or(f64::NAN));
        assert!((m - p).abs() <= 0.02 * p, "{c}");
    }
    for c in crossings.iter().filter(|c| c["excited"] == false) {
        assert_eq!(c["type"], "rotational");
        assert!(c["measured_rpm"].is_null(), "a rotational crossing shows a resonance: {c}");
    }
    // The map: its axes and colour scale carry units.
    let svg = std::fs::read_to_string(out.join("figures/orders/figure-1-1.svg")).unwrap();
    for label in ["Frequency (Hz)", "Carrier speed (rpm)", "Acceleration (dB re 1 m/s²)", "data:image/png;base64,"] {
        assert!(svg.contains(label), "the map lacks {label}");
    }
}

/// A given speed profile instead of a tacho (`tacho: {channel, kind: speed}`): a recording of a signal at
/// 185 cycles a revolution (amplitude 2 m/s²) and the carrier speed in rpm ramping from 300 to 700 rpm in
/// 4 s. The speed comes back to 0.1 % and the order cut of 1× mesh is flat at 2 m/s² (1 %).
#[test]
fn a_speed_channel_gives_the_angle_instead_of_a_tacho() {
    let spec = std::fs::read_to_string("specs/test-rig-run-up.yaml").unwrap();
    let gear = &spec[spec.find("gear:").unwrap()..spec.find("recordings:").unwrap()];
    let dir = tempfile::tempdir().unwrap();
    let (fs, dur) = (8192.0, 4.0);
    let rev = |t: f64| (300.0 * t + 0.5 * 400.0 * t * t / dur) / 60.0;
    let mut csv = String::from("t,acc,rpm\n");
    for k in 0..(fs * dur) as usize {
        let t = k as f64 / fs;
        csv.push_str(&format!(
            "{t},{},{}\n",
            2.0 * (std::f64::consts::TAU * 185.0 * rev(t)).sin(),
            300.0 + 400.0 * t / dur
        ));
    }
    std::fs::write(dir.path().join("ramp.csv"), csv).unwrap();
    let p = dir.path().join("s.yaml");
    std::fs::write(
        &p,
        format!("title: speed channel\n{gear}recordings:\n  - id: r\n    file: ramp.csv\n    time_column: t\n    channels: {{acc: acc, rpm: rpm}}\nanalyses:\n  - id: o\n    kind: run_up\n    recording: r\n    tacho: {{channel: rpm, kind: speed}}\n    responses: [acc]\n"),
    )
    .unwrap();
    let out = dir.path().join("out");
    let s = gearlab::run(&p, Some(&out)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.failed, 0);
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    let a = &r["analyses"][0];
    assert_eq!(a["tacho"]["kind"], "speed");
    for (t, v) in a["speed"]["time_s"].as_array().unwrap().iter().zip(a["speed"]["rpm"].as_array().unwrap()) {
        let want = 300.0 + 400.0 * t.as_f64().unwrap() / dur;
        assert!((v.as_f64().unwrap() - want).abs() < 1e-3 * want, "{t}: {v}");
    }
    let cut = a["orders"][0]["channels"][0]["amplitude"].as_array().unwrap();
    assert!(cut.len() > 10);
    for v in cut {
        assert!((v.as_f64().unwrap() - 2.0).abs() < 0.02, "{v}");
    }
}
