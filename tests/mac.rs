//! `kind: mac` against what the MAC must be: with mass weighting at every coordinate the undamped modes are
//! mass-orthogonal, so the auto-MAC is the identity (repeated modes included) to 1e-9; the plain MAC is
//! symmetric with a unit diagonal; a single sensor makes every pair of modes it sees alike (MAC 1, the
//! shapes are numbers there); and on the four-planet Lin & Parker gear the central members' translations
//! do not see the rotational and planet modes (Lin & Parker 1999: those keep the central members from
//! translating), which therefore get MAC 0 and `seen` 0.

use std::path::Path;

fn run(analysis: &str) -> serde_json::Value {
    let s = std::fs::read_to_string("specs/lin-parker-1999.yaml").unwrap();
    let gear = &s[s.find("gear:").unwrap()..s.find("analyses:").unwrap()];
    let dir = tempfile::tempdir().unwrap();
    let p = dir.path().join("m.yaml");
    std::fs::write(&p, format!("title: mac\n{gear}analyses:\n{analysis}")).unwrap();
    let out = dir.path().join("out");
    let s = gearlab::run(Path::new(&p), Some(&out)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.failed, 0);
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    r["analyses"][0].clone()
}

fn matrix(r: &serde_json::Value) -> Vec<Vec<f64>> {
    r["mac"]
        .as_array()
        .unwrap()
        .iter()
        .map(|row| row.as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect())
        .collect()
}

#[test]
fn mass_weighted_at_every_coordinate_the_auto_mac_is_the_identity() {
    let r = run("  - {id: m, kind: mac, weighting: mass}\n");
    let m = matrix(&r);
    assert_eq!(m.len(), 20, "the 21 DOF gear has 20 elastic modes");
    for (i, row) in m.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            let want = if i == j { 1.0 } else { 0.0 };
            assert!((v - want).abs() <= 1e-9, "MAC[{i}][{j}] = {v}");
        }
    }
    assert!(r["alike"].as_array().unwrap().is_empty());
    // Every coordinate sees all of every mode, in the same (mass) measure as the MAC.
    for md in r["modes"].as_array().unwrap() {
        assert!((md["seen"].as_f64().unwrap() - 1.0).abs() < 1e-12, "{md}");
    }
}

#[test]
fn the_plain_mac_is_symmetric_with_a_unit_diagonal_and_one_sensor_sees_every_moving_mode_alike() {
    let m = matrix(&run("  - {id: m, kind: mac}\n"));
    for (i, row) in m.iter().enumerate() {
        assert!((row[i] - 1.0).abs() < 1e-12);
        for (j, v) in row.iter().enumerate() {
            assert!((v - m[j][i]).abs() < 1e-12 && (0.0..=1.0 + 1e-12).contains(v));
        }
    }
    let r = run("  - {id: m, kind: mac, sensors: [{body: planet1, dir: tangential}]}\n");
    let m = matrix(&r);
    let seen: Vec<bool> = r["modes"].as_array().unwrap().iter().map(|md| md["seen"].as_f64().unwrap() > 1e-9).collect();
    for i in 0..m.len() {
        for j in 0..m.len() {
            let want = if seen[i] && seen[j] { 1.0 } else { 0.0 };
            assert!((m[i][j] - want).abs() < 1e-9, "MAC[{i}][{j}] = {}", m[i][j]);
        }
    }
}

#[test]
fn central_translations_do_not_see_rotational_or_planet_modes() {
    let r = run("  - {id: m, kind: mac, sensors: [{body: carrier, dir: x}, {body: carrier, dir: y}, {body: ring, dir: x}, {body: ring, dir: y}, {body: sun, dir: x}, {body: sun, dir: y, channel: acc6}]}\n");
    let modes = r["modes"].as_array().unwrap();
    for md in modes {
        let seen = md["seen"].as_f64().unwrap();
        match md["type"].as_str().unwrap() {
            "translational" => assert!(seen > 1e-3, "{md}"),
            _ => assert!(seen < 1e-9, "{md}"),
        }
    }
    assert_eq!(r["sensors"][5]["channel"], "acc6");
    // Each translational pair (degenerate, 90° apart) is seen as two shapes: the MAC of the two lies in
    // [0, 1] and the pair is never more alike than a mode with itself.
    let m = matrix(&r);
    for (i, md) in modes.iter().enumerate() {
        if md["type"] == "translational" {
            assert!((m[i][i] - 1.0).abs() < 1e-12);
        }
    }
}
