//! The shipped specs against the thesis's printed tables (values typed from
//! `shared/seed` "Vibration measurement and control of planetary gears").

use serde_json::Value;
use std::path::Path;

fn results(spec: &str) -> Value {
    let plan = gearlab::plan(Path::new(&format!("specs/{spec}.yaml"))).expect("shipped spec is valid");
    let report = gearlab::execute(&plan);
    report.results_json()
}

fn analysis<'a>(r: &'a Value, id: &str) -> &'a Value {
    r["analyses"].as_array().unwrap().iter().find(|a| a["id"] == id).unwrap_or_else(|| panic!("no analysis {id}"))
}

/// (frequency, type, multiplicity) of each mode.
fn modes(v: &Value) -> Vec<(f64, String, u64)> {
    v["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            (
                m["frequency_hz"].as_f64().unwrap(),
                m["type"].as_str().unwrap().to_string(),
                m["multiplicity"].as_u64().unwrap(),
            )
        })
        .collect()
}

/// Distinct frequencies of one type, in order (one per multiplicity group).
fn distinct(ms: &[(f64, String, u64)], kind: &str) -> Vec<(f64, u64)> {
    let mut out: Vec<(f64, u64)> = Vec::new();
    for (f, t, m) in ms {
        if t == kind && out.last().is_none_or(|(g, _)| (g - f).abs() > 1e-6 * f.max(1.0)) {
            out.push((*f, *m));
        }
    }
    out
}

/// "Equal after rounding to the printed digits".
fn rounds_to(value: f64, printed: f64, decimals: i32) -> bool {
    let s = 10f64.powi(decimals);
    (value * s).round() / s == printed
}

#[test]
fn table_3_2_lin_parker_three_to_six_planets() {
    // Thesis Table 3-2, printed to whole Hz; columns N = 3, 4, 5, 6.
    let rot = [
        [0.0, 1476.0, 1930.0, 2658.0, 7463.0, 11775.0],
        [0.0, 1537.0, 1971.0, 2626.0, 7774.0, 13071.0],
        [0.0, 1567.0, 2006.0, 2615.0, 8065.0, 14253.0],
        [0.0, 1581.0, 2033.0, 2624.0, 8343.0, 15346.0],
    ];
    let trans = [
        [743.0, 1102.0, 1896.0, 2276.0, 6986.0, 9648.0],
        [727.0, 1091.0, 1893.0, 2343.0, 7190.0, 10438.0],
        [710.0, 1072.0, 1888.0, 2425.0, 7382.0, 11172.0],
        [693.0, 1049.0, 1885.0, 2514.0, 7567.0, 11862.0],
    ];
    let planet = [1808.0, 5964.0, 6982.0];
    let r = results("lin-parker-1999");
    for id in ["modes", "modes-fixed"] {
        let cases = analysis(&r, id)["cases"].as_array().unwrap();
        assert_eq!(cases.len(), 4);
        for (c, case) in cases.iter().enumerate() {
            let n = case["value"].as_f64().unwrap() as usize;
            assert_eq!(n, c + 3);
            let ms = modes(case);
            assert_eq!(ms.len(), 3 * (n + 3));
            for (kind, printed, mult) in [("rotational", &rot[c][..], 1), ("translational", &trans[c][..], 2)] {
                let got = distinct(&ms, kind);
                assert_eq!(got.len(), printed.len(), "{id} N={n} {kind}");
                for ((f, m), p) in got.iter().zip(printed) {
                    assert!(rounds_to(*f, *p, 0), "{id} N={n} {kind}: {f} does not round to {p}");
                    assert_eq!(*m, mult);
                }
            }
            let got = distinct(&ms, "planet");
            if n == 3 {
                assert!(got.is_empty());
            } else {
                assert_eq!(got.len(), 3);
                for ((f, m), p) in got.iter().zip(planet) {
                    assert!(rounds_to(*f, p, 0), "{id} N={n} planet: {f} vs {p}");
                    assert_eq!(*m as usize, n - 3, "planet multiplicity N − 3");
                }
            }
        }
    }
}

#[test]
fn table_3_2_six_planets_to_a_tenth_of_a_hertz() {
    // shared/notes/conventions.md: N = 6 to 0.1 Hz (not printed in the thesis), from an independent computation.
    let rot = [0.0, 1580.5, 2032.7, 2624.3, 8342.7, 15346.1];
    let trans = [692.9, 1049.2, 1884.7, 2513.8, 7567.2, 11861.7];
    let planet = [1808.2, 5963.8, 6981.7];
    let r = results("lin-parker-1999");
    let ms = modes(&analysis(&r, "modes")["cases"][3]);
    for (kind, printed) in [("rotational", &rot[..]), ("translational", &trans[..]), ("planet", &planet[..])] {
        for ((f, _), p) in distinct(&ms, kind).iter().zip(printed) {
            assert!(rounds_to(*f, *p, 1), "{kind}: {f} vs {p}");
        }
    }
}

#[test]
fn table_3_3_two_planets() {
    // Thesis Table 3-3: 15 modes, every multiplicity 1.
    let printed = [
        (0.0, "rotational"),
        (594.0, "translational"),
        (805.0, "translational"),
        (1038.0, "translational"),
        (1129.0, "translational"),
        (1362.0, "rotational"),
        (1890.0, "rotational"),
        (1975.0, "translational"),
        (2254.0, "translational"),
        (2516.0, "translational"),
        (2714.0, "rotational"),
        (7124.0, "rotational"),
        (7190.0, "translational"),
        (10329.0, "rotational"),
        (10438.0, "translational"),
    ];
    let r = results("lin-parker-two-planet");
    let ms = modes(analysis(&r, "modes"));
    assert_eq!(ms.len(), 15);
    for ((f, t, m), (p, pt)) in ms.iter().zip(printed) {
        assert!(rounds_to(*f, p, 0), "{f} vs {p}");
        assert_eq!(t, pt, "{p} Hz");
        assert_eq!(*m, 1);
    }
}

#[test]
fn table_4_7_test_rig_isotropic() {
    // Thesis Table 4-7, printed to 0.1 Hz ("44" is 44.05, i.e. printed to whole Hz).
    let printed = [
        (0.0, 1, "rotational"),
        (34.7, 1, "rotational"),
        (44.0, 0, "translational"),
        (46.1, 1, "rotational"),
        (105.7, 1, "translational"),
        (113.7, 1, "translational"),
        (162.5, 1, "translational"),
        (162.9, 1, "translational"),
        (298.7, 1, "translational"),
        (310.8, 1, "translational"),
        (959.7, 1, "rotational"),
        (1237.2, 1, "translational"),
        (1311.1, 1, "rotational"),
        (1778.8, 1, "translational"),
        (1830.5, 1, "rotational"),
    ];
    let r = results("test-rig");
    for id in ["modes", "modes-fixed"] {
        let ms = modes(analysis(&r, id));
        assert_eq!(ms.len(), 15);
        for (i, ((f, t, m), (p, d, pt))) in ms.iter().zip(printed).enumerate() {
            if i == 11 {
                // Mode 12 is 1237.146 Hz with the readings that reproduce every other digit of Tables 4-7 and
                // 7-1 (planet 0.432 kg, I/r² 0.23); the printed 1237.2 is 0.004 % away and cannot be matched
                // together with the rest. Checked to 0.01 %.
                assert!((f - p).abs() / p < 1e-4, "{id}: {f} vs {p}");
            } else {
                assert!(rounds_to(*f, p, d), "{id}: {f} does not round to {p}");
            }
            assert_eq!(t, pt, "{id}: {p} Hz");
            assert_eq!(*m, 1);
        }
    }
}

#[test]
fn table_5_9_predicted_column_anisotropic_fixed_frame() {
    // Thesis Table 5-9, predicted natural frequencies (Hz) and mode types, within 0.25 %.
    let printed = [
        (0.00, "rotational"),
        (34.60, "rotational"),
        (42.30, "translational"),
        (46.10, "rotational"),
        (92.00, "translational"),
        (121.90, "translational"),
        (122.90, "translational"),
        (195.40, "translational"),
        (298.80, "translational"),
        (310.90, "translational"),
        (959.70, "rotational"),
        (1237.30, "translational"),
        (1311.10, "rotational"),
        (1778.80, "translational"),
        (1830.50, "rotational"),
    ];
    let r = results("test-rig-anisotropic");
    let a = analysis(&r, "modes");
    assert_eq!(a["frame"], "fixed");
    let ms = modes(a);
    assert_eq!(ms.len(), 15);
    for ((f, t, m), (p, pt)) in ms.iter().zip(printed) {
        if p == 0.0 {
            assert_eq!(*f, 0.0);
        } else {
            assert!((f - p).abs() / p <= 0.0025, "{f} vs {p}");
        }
        assert_eq!(t, pt, "{p} Hz");
        assert_eq!(*m, 1);
    }
}

#[test]
fn rotating_frame_at_zero_speed_equals_fixed_frame_in_the_shipped_specs() {
    for (spec, fixed_id) in [("lin-parker-1999", "modes-fixed"), ("test-rig", "modes-fixed")] {
        let r = results(spec);
        let a = analysis(&r, "modes");
        let b = analysis(&r, fixed_id);
        let (ca, cb) = (
            a.get("cases").map(|c| c.as_array().unwrap().clone()).unwrap_or_else(|| vec![a.clone()]),
            b.get("cases").map(|c| c.as_array().unwrap().clone()).unwrap_or_else(|| vec![b.clone()]),
        );
        for (x, y) in ca.iter().zip(&cb) {
            for ((f, t, m), (g, u, n)) in modes(x).iter().zip(modes(y)) {
                assert!((f - g).abs() <= 1e-9 * f.max(1.0), "{spec}: {f} vs {g}");
                assert_eq!((t, *m), (&u, n));
            }
        }
    }
}
