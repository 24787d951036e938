//! Pole assignment by the receptance method against thesis chapter 7 and `shared/notes/conventions.md`
//! (exact gains from an independent re-computation; the thesis's fsolve stopped short at ~4 digits).

use gearlab::model::control::{self, ControlLoop, Gains};
use gearlab::model::{self, Frame};
use gearlab::numerics::C64;
use serde_json::Value;
use std::path::Path;

fn results(spec: &str) -> Value {
    let plan = gearlab::plan(Path::new(&format!("specs/{spec}.yaml"))).unwrap();
    let r = gearlab::execute(&plan);
    for a in &r.analyses {
        assert!(a.result.is_ok(), "{}: {:?}", a.id, a.result.as_ref().err());
    }
    r.results_json()
}

fn case(r: &Value, id: &str, k: usize) -> Value {
    r["analyses"].as_array().unwrap().iter().find(|a| a["id"] == id).unwrap()["cases"][k].clone()
}

fn v(x: &Value) -> Vec<f64> {
    x.as_array().unwrap().iter().map(|y| y.as_f64().unwrap()).collect()
}

fn poles(x: &Value) -> Vec<(f64, f64)> {
    x.as_array().unwrap().iter().map(|p| (p[0].as_f64().unwrap(), p[1].as_f64().unwrap())).collect()
}

/// Equal to `want` at its printed significant figures.
fn sig(got: f64, want: f64, figures: i32) -> bool {
    let mag = want.abs().log10().floor() as i32;
    let s = 10f64.powi(figures - 1 - mag);
    (got * s).round() == (want * s).round()
}

/// A pole printed as `re` ± `im` i (strings, so their printed digits are known) is in the list, within
/// `slack` units of the last printed digit (1 = to the printed digits up to rounding of the last one).
fn has_pole(list: &[(f64, f64)], re: &str, im: &str, slack: f64) -> bool {
    let unit = |s: &str| 10f64.powi(-(s.split('.').nth(1).map_or(0, |d| d.len()) as i32));
    let (r, i): (f64, f64) = (re.parse().unwrap(), im.parse().unwrap());
    list.iter().any(|&(a, b)| (a - r).abs() <= slack * unit(re) && (b - i).abs() <= slack * unit(im))
}

#[test]
fn three_dof_example_sections_7_1_1_and_7_2_1() {
    let r = results("three-dof-feedback");
    let fb = case(&r, "feedback", 0);
    let open = poles(&fb["open_loop_poles"]);
    for (re, im) in [(-0.0171, 0.4350), (-0.2750, 1.8949), (-0.6579, 2.8643)] {
        assert!(open.iter().any(|&(a, b)| (a - re).abs() < 5e-5 && (b - im).abs() < 5e-5), "open {re} {im}: {open:?}");
    }
    let closed = poles(&fb["closed_loop_poles"]);
    for (re, im) in [(-0.0707, 0.5777), (-0.4248, 1.9600), (-0.8545, 2.8143)] {
        assert!(
            closed.iter().any(|&(a, b)| (a - re).abs() < 5e-5 && (b - im).abs() < 5e-5),
            "closed {re} {im}: {closed:?}"
        );
    }
    // 7.2.1: assigning two of those pairs recovers G_d = diag(0.5, 0.6997), G_v = diag(0.6999, 0.4000).
    let rm = case(&r, "receptance-method", 0);
    let g = v(&rm["gains"]["stiffness"]);
    let f = v(&rm["gains"]["damping"]);
    for (got, want) in [(g[0], 0.5), (g[1], 0.6997), (f[0], 0.6999), (f[1], 0.4000)] {
        assert!((got - want).abs() < 5e-5, "{got} vs {want}");
    }
}

#[test]
fn sun_and_carrier_fixed_frame_gains_and_forces() {
    // conventions.md exact gains; thesis 7.5.1 and 7.5.3 print them to ~4 significant figures.
    let sun = results("pole-placement-sun");
    let c = case(&sun, "sun-fixed", 0);
    let (g, f) = (v(&c["gains"]["stiffness"]), v(&c["gains"]["damping"]));
    for (got, want) in [(g[0], 281616.9), (g[1], -870762.8), (f[0], 34.9932), (f[1], 9.4773)] {
        assert!((got - want).abs() <= 1e-6 * want.abs() + 1e-4, "{got} vs {want}");
    }
    for (got, printed) in [(g[0], 0.28162e6), (g[1], -0.87076e6), (f[1], 9.4773)] {
        assert!(sig(got, printed, 5), "{got} vs printed {printed}");
    }
    for (a, p) in poles(&c["achieved_poles"]).iter().zip(poles(&c["assigned_poles"])) {
        assert!(((a.0 - p.0).powi(2) + (a.1 - p.1).powi(2)).sqrt() <= 1e-6 * (p.0.hypot(p.1)), "{a:?} vs {p:?}");
    }
    // Forces per unit mesh force with the printed excitation vector: sun y 115.25 N at 265 rad/s,
    // sun x 2.283 N at 800 rad/s and 0.130 N at 265 rad/s.
    let at = c["effort"]["at_assigned_poles"].as_array().unwrap().clone();
    assert!(sig(at[0]["force_n"][1].as_f64().unwrap(), 115.25, 5));
    assert!(sig(at[1]["force_n"][0].as_f64().unwrap(), 2.283, 4));
    assert!(sig(at[0]["force_n"][0].as_f64().unwrap(), 0.130, 3));
    // The open-loop poles of the chapter (rad/s).
    let open = poles(&c["open_loop_poles"]);
    for (re, im) in [
        ("-2.8336", "276.75"),
        ("-6.3894", "664.34"),
        ("-7.1425", "714.11"),
        ("-9.7772", "1023.7"),
        ("-3.5370", "7773.2"),
    ] {
        assert!(has_pole(&open, re, im, 0.5), "{re} ± {im}i");
    }

    let car = results("pole-placement-carrier");
    let c = case(&car, "carrier-fixed", 0);
    let (g, f) = (v(&c["gains"]["stiffness"]), v(&c["gains"]["damping"]));
    for (got, want) in [(g[0], -493260.6), (g[1], -404534.0), (f[0], 303.527), (f[1], 12.0084)] {
        assert!(sig(got, want, 6), "{got} vs {want}");
    }
    let at = c["effort"]["at_assigned_poles"].as_array().unwrap().clone();
    assert!(sig(at[0]["force_n"][0].as_f64().unwrap(), 15.588, 5));
    assert!(sig(at[1]["force_n"][1].as_f64().unwrap(), 1.0407, 5));
}

#[test]
fn table_7_1_rotating_frame() {
    // Fixed-frame gains applied in the rotating frame give Table 7-1's poles (sun: "249.18" read 249.81).
    let sun = results("pole-placement-sun");
    let want_sun = [
        (100.0, [("-6.9108", "264.18"), ("-15.659", "800.2")]),
        (500.0, [("-6.3618", "249.81"), ("-15.579", "804.89")]),
        (1000.0, [("-6.2341", "219"), ("-15.35", "819")]),
    ];
    for (k, (rpm, ps)) in want_sun.iter().enumerate() {
        let c = case(&sun, "sun-rotating-forward", k);
        assert_eq!(c["speed_rpm"].as_f64().unwrap(), *rpm);
        let cl = poles(&c["closed_loop_poles"]);
        for &(re, im) in ps {
            // Within 5 units of the last printed digit: the thesis's own gains stopped ~1e-5 short.
            assert!(has_pole(&cl, re, im, 5.0), "sun {rpm} rpm: {re} ± {im}i");
        }
    }
    let car = results("pole-placement-carrier");
    let want_car = [
        (100.0, [("-7.0025", "264.78"), ("-16.271", "800.31")]),
        (500.0, [("-7.0617", "259.58"), ("-30.819", "809.75")]),
        (1000.0, [("-7.2383", "242.82"), ("-58.474", "853.38")]),
    ];
    for (k, (rpm, ps)) in want_car.iter().enumerate() {
        let cl = poles(&case(&car, "carrier-rotating-forward", k)["closed_loop_poles"]);
        for &(re, im) in ps {
            assert!(has_pole(&cl, re, im, 5.0), "carrier {rpm} rpm: {re} ± {im}i");
        }
    }
    // Assigning those poles in the rotating frame recovers Table 7-1's gains to 0.2 %: the printed poles carry
    // five figures, which fix the velocity gains only to ~0.1–0.2 % (carrier F_y at 1000 rpm: 12.047 from
    // the printed poles, 12.0327 printed, 12.0084 in the fixed frame).
    for (spec, id, g, f) in [
        ("pole-placement-sun", "sun-rotating-500", [2.8163e5, -8.7077e5], [35.0022, 9.4758]),
        ("pole-placement-sun", "sun-rotating-1000", [2.8163e5, -8.7075e5], [34.9992, 9.4797]),
        ("pole-placement-carrier", "carrier-rotating-500", [-4.9322e5, -4.0468e5], [303.51, 12.0025]),
        ("pole-placement-carrier", "carrier-rotating-1000", [-4.9332e5, -4.0455e5], [303.46, 12.0327]),
    ] {
        let c = case(&results(spec), id, 0);
        for (got, want) in v(&c["gains"]["stiffness"]).iter().zip(g).chain(v(&c["gains"]["damping"]).iter().zip(f)) {
            assert!((got - want).abs() <= 2e-3 * want.abs(), "{id}: {got} vs {want}");
        }
        for (a, p) in poles(&c["achieved_poles"]).iter().zip(poles(&c["assigned_poles"])) {
            assert!(((a.0 - p.0).powi(2) + (a.1 - p.1).powi(2)).sqrt() <= 1e-6 * p.0.hypot(p.1));
        }
    }
}

#[test]
fn four_actuators_section_7_6_1() {
    let r = results("pole-placement-carrier-sun");
    let c = case(&r, "carrier-sun-fixed", 0);
    // The thesis's branch (conventions.md): G ≈ diag(123664, 128828, 11541, 285335), F ≈ diag(49.90, 49.73, 68.02, 93.63).
    let (g, f) = (v(&c["gains"]["stiffness"]), v(&c["gains"]["damping"]));
    for (got, want) in
        g.iter().zip([123664.0, 128828.0, 11541.0, 285335.0]).chain(f.iter().zip([49.90, 49.73, 68.02, 93.63]))
    {
        assert!(sig(*got, want, 4), "{got} vs {want}");
    }
    // The other all-positive solution is found and listed.
    let others = c["other_solutions"].as_array().unwrap();
    assert!(others.len() >= 10, "only {} other solutions", others.len());
    let positive: Vec<&Value> =
        others.iter().filter(|o| v(&o["stiffness"]).iter().chain(v(&o["damping"]).iter()).all(|x| *x > 0.0)).collect();
    assert_eq!(positive.len(), 1);
    assert!(sig(v(&positive[0]["stiffness"])[2], 144409.0, 4));
    // The printed gains (G33 corrected to 0.011549e6) reproduce the printed validation poles…
    let cl = poles(&case(&r, "printed-gains", 0)["closed_loop_poles"]);
    for (re, im) in [("-2.9588", "278.11"), ("-23.326", "705.97"), ("-27.171", "762.17")] {
        assert!(has_pole(&cl, re, im, 0.5), "{re} ± {im}i");
    }
    // …and as printed (0.01549e6) they move two pairs to 707.17 and 762.33 rad/s.
    let cl = poles(&case(&r, "printed-gains-as-printed", 0)["closed_loop_poles"]);
    assert!(cl.iter().any(|p| sig(p.1, 707.17, 5)) && cl.iter().any(|p| sig(p.1, 762.33, 5)));
}

#[test]
fn the_carrier_is_recommended() {
    let r = results("pole-placement-carrier");
    let a = r["analyses"].as_array().unwrap().iter().find(|a| a["id"] == "where-to-actuate").unwrap().clone();
    assert_eq!(a["recommended"], "carrier.x + carrier.y");
}

#[test]
fn fixed_frame_power_identity() {
    // conventions.md: in the fixed frame P_active = −½ω²f|y|² and P_reactive = ½ωg|y|² per actuator.
    let c = case(&results("pole-placement-sun"), "sun-fixed", 0);
    let (g, f) = (v(&c["gains"]["stiffness"]), v(&c["gains"]["damping"]));
    let e = &c["effort"];
    let w = v(&e["frequencies_rad_s"]);
    for a in 0..2 {
        let y = v(&e["closed_loop_displacement_m"][a]);
        let (pa, pr) = (v(&e["active_power"][a]), v(&e["reactive_power"][a]));
        for i in (0..w.len()).step_by(97) {
            let (ea, er) = (-0.5 * w[i] * w[i] * f[a] * y[i] * y[i], 0.5 * w[i] * g[a] * y[i] * y[i]);
            assert!((pa[i] - ea).abs() <= 1e-9 * ea.abs().max(1e-300), "{} vs {ea}", pa[i]);
            assert!((pr[i] - er).abs() <= 1e-9 * er.abs().max(1e-300));
        }
    }
}

#[test]
fn random_well_posed_cases_solve_back() {
    // Choose gains, compute the closed-loop poles, assign two of those pairs, and solve from other starts:
    // the assigned poles must be achieved, and the chosen gains must be among the solutions found.
    let plan = gearlab::plan(Path::new("specs/pole-placement-sun.yaml")).unwrap();
    let m = model::build(plan.gear().unwrap());
    let sys = m.system(Frame::Fixed, 0.0, true);
    let mut seed = 12345u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64
    };
    for (body_x, body_y) in [(6usize, 7usize), (0, 1), (0, 7)] {
        for _ in 0..3 {
            let truth = Gains {
                stiffness: vec![2e5 * (rnd() - 0.3), 2e5 * (rnd() - 0.3)],
                damping: vec![5.0 + 60.0 * rnd(), 5.0 + 60.0 * rnd()],
            };
            let lp = ControlLoop {
                inputs: vec![body_x, body_y],
                j: vec![vec![0.0; 2]; 2],
                omega: 0.0,
                displacement: true,
                velocity: true,
            };
            let cl = control::closed_loop_poles(&sys, &lp, &truth).unwrap();
            // The two oscillatory poles the control moved most: well-posed equations (poles that barely
            // depend on a gain cannot determine it).
            let open = control::closed_loop_poles(&sys, &lp, &Gains { stiffness: vec![0.0; 2], damping: vec![0.0; 2] })
                .unwrap();
            let shift = |p: &C64| open.iter().map(|o| (o - p).norm() / p.norm()).fold(f64::INFINITY, f64::min);
            let mut moved: Vec<C64> = cl.iter().copied().filter(|p| p.im > 10.0).collect();
            moved.sort_by(|a, b| shift(b).total_cmp(&shift(a)));
            let assign = &moved[..2];
            let starts = control::random_starts(&lp, (1e5, 100.0), 40, 99);
            let (sols, _) = control::solve(&sys, &lp, assign, &starts, 1e-9).unwrap();
            assert!(!sols.is_empty());
            for s in &sols {
                let p = control::closed_loop_poles(&sys, &lp, &s.gains).unwrap();
                for a in assign {
                    assert!(p.iter().any(|q| (q - a).norm() <= 1e-6 * a.norm()), "pole {a} not achieved");
                }
            }
            let found = sols.iter().any(|s| {
                s.gains.stiffness.iter().zip(&truth.stiffness).all(|(a, b)| (a - b).abs() <= 1e-6 * b.abs().max(1.0))
                    && s.gains.damping.iter().zip(&truth.damping).all(|(a, b)| (a - b).abs() <= 1e-6 * b.abs())
            });
            assert!(
                found,
                "the chosen gains {truth:?} were not recovered: {:?}",
                sols.iter().map(|s| &s.gains).collect::<Vec<_>>()
            );
        }
    }
}
