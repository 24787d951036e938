//! `parametric_stability` against an independent computation: the monodromy matrix of the full gear model
//! (all coordinates, no modal reduction) integrated column by column with the Dormand–Prince integrator,
//! piece by piece between the mesh-stiffness waves' switching times, gives the same largest Floquet
//! multiplier as the analysis's modal, exact-exponential product; and constant mesh stiffness is stable.

use gearlab::model::excitation::MeshSense;
use gearlab::model::mesh_variation::{Variation, Waveform};
use gearlab::numerics::{floquet, ode, Mat};
use std::path::Path;

/// The shipped spec's gear with one analysis over `freqs` and `variations`.
fn spec(dir: &Path, freqs: &[f64], variations: &[f64], extra: &str) -> std::path::PathBuf {
    let s = std::fs::read_to_string("specs/test-rig-parametric.yaml").unwrap();
    let gear = &s[s.find("gear:").unwrap()..s.find("analyses:").unwrap()];
    let list = |v: &[f64]| v.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(", ");
    let text = format!(
        "title: parametric check\n{gear}analyses:\n  - id: s\n    kind: parametric_stability\n    mesh_frequency_hz: [{}]\n    variation: [{}]\n{extra}",
        list(freqs),
        list(variations)
    );
    let p = dir.join("p.yaml");
    std::fs::write(&p, text).unwrap();
    p
}

fn run(p: &Path) -> serde_json::Value {
    let out = p.parent().unwrap().join("out");
    let s = gearlab::run(p, Some(&out)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.failed, 0);
    let r: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    r["analyses"][0].clone()
}

/// The largest multiplier of the full model by direct integration of M q'' + C q' + K(t) q = 0.
fn direct(p: &Path, f: f64, v: f64, damped: bool, phased: bool) -> f64 {
    let plan = gearlab::plan(p).unwrap();
    let gearlab::input::Plant::Gear(g) = &plan.plant else { panic!("a gear") };
    let m = gearlab::model::build(g);
    let n = m.n();
    let t = g.teeth.unwrap();
    let (cr_s, cr_r) =
        gearlab::model::kinematics::contact_ratios(t, g.module_mm.unwrap(), g.alpha_sun_deg, g.alpha_ring_deg);
    // Ring fixed, sun driven: the carrier turns the sun's way, slower.
    let sp = gearlab::model::kinematics::speeds(
        t,
        gearlab::model::kinematics::Member::Ring,
        gearlab::model::kinematics::Member::Sun,
        1.0,
    )
    .unwrap();
    let sense = phased.then(|| MeshSense::from_speeds(sp.carrier, sp.sun, sp.ring));
    let var = Variation::new(&m, g, Variation::shape(Waveform::Rectangular, (cr_s, cr_r), v, &[]), sense, 0.0);
    let period = 1.0 / f;
    let breaks: Vec<f64> = var.breakpoints().iter().map(|x| x * period).collect();
    let mut phi = Mat::<f64>::zeros(2 * n, 2 * n);
    for col in 0..2 * n {
        let mut y: Vec<f64> = (0..2 * n).map(|i| f64::from(i == col)).collect();
        for w in breaks.windows(2) {
            if w[1] <= w[0] {
                continue;
            }
            let k = var.stiffness(&m.k, 0.5 * (w[0] + w[1]) / period);
            let mut rhs = |_t: f64, y: &[f64], dy: &mut [f64]| {
                for i in 0..n {
                    dy[i] = y[n + i];
                    let mut acc = 0.0;
                    for j in 0..n {
                        acc -= k[(i, j)] * y[j] + if damped { m.c[(i, j)] * y[n + j] } else { 0.0 };
                    }
                    dy[n + i] = acc / m.m[(i, i)];
                }
            };
            let tol = ode::Tolerances { rtol: 1e-11, atol: 1e-14, max_steps: 2_000_000 };
            y = ode::integrate(&mut rhs, w[0], &y, &[w[1]], tol).unwrap().pop().unwrap();
        }
        for i in 0..2 * n {
            phi[(i, col)] = y[i];
        }
    }
    // The train's rigid-body rotation (carrier and sun have no torsional support; one zero frequency, checked below) is a
    // solution at rest, x = φ: a multiplier exactly 1 whatever the damping, drift rather than growth,
    // which the analysis leaves out. Leave it out here too: the one multiplier nearest 1, within 1e-6.
    let mut mu = floquet::multipliers(&phi).unwrap();
    if let Some(i) = (0..mu.len()).min_by(|&a, &b| (mu[a] - 1.0).norm().total_cmp(&(mu[b] - 1.0).norm())) {
        if (mu[i] - 1.0).norm() < 1e-6 {
            mu.swap_remove(i);
        }
    }
    mu.iter().map(|z| z.norm()).fold(0.0, f64::max)
}

/// The number of rigid-body modes of the shipped gear: zero natural frequencies of the mean system.
#[test]
fn the_shipped_gear_has_one_rigid_body_mode() {
    let dir = tempfile::tempdir().unwrap();
    let p = spec(dir.path(), &[400.0], &[0.1], "");
    let plan = gearlab::plan(&p).unwrap();
    let gearlab::input::Plant::Gear(g) = &plan.plant else { panic!("a gear") };
    let m = gearlab::model::build(g);
    let sm = gearlab::numerics::sym_definite(&m.k, &m.m).unwrap();
    let top = sm.omega2.iter().copied().fold(0.0, f64::max);
    assert_eq!(sm.omega2.iter().filter(|w| w.abs() <= 1e-10 * top).count(), 1);
}

#[test]
fn the_largest_multiplier_matches_a_direct_integration_of_the_full_model() {
    let dir = tempfile::tempdir().unwrap();
    // Mesh frequencies inside unstable regions of the undamped chart (2·f9 near 310 Hz, f4 + f8 near
    // 400 Hz, 2·f11 near 1,220 Hz) and one between them.
    let freqs = [310.0, 400.0, 1220.0, 1600.0];
    let p = spec(dir.path(), &freqs, &[0.4], "    damping: false\n    compare_in_phase: false\n");
    let r = run(&p);
    let mut unstable = 0;
    for (k, f) in freqs.iter().enumerate() {
        let got = r["chart"][0][k]["max_multiplier"].as_f64().unwrap();
        let want = direct(&p, *f, 0.4, false, true);
        // Undamped, the rigid-body mode's double multiplier 1 leaves a 1 in both after its drift is
        // removed: it does not change the largest multiplier where that is above 1 + 1e-6.
        assert!((got - want).abs() <= 2e-7 * want.max(1.0), "{f} Hz: analysis {got}, direct {want}");
        unstable += usize::from(got > 1.0 + 1e-6);
    }
    assert!(unstable >= 3, "{r}");
    // Damped, with the planets in phase: the same agreement, below 1 (the margin: the slowest decay).
    let p = spec(dir.path(), &[400.0, 1220.0], &[0.4], "    phasing: in_phase\n");
    let r = run(&p);
    for (k, f) in [400.0, 1220.0].iter().enumerate() {
        let got = r["chart"][0][k]["max_multiplier"].as_f64().unwrap();
        let want = direct(&p, *f, 0.4, true, false);
        assert!((got - want).abs() <= 2e-7 * want.max(1.0), "{f} Hz in phase, damped: analysis {got}, direct {want}");
        assert!(got < 1.0 - 1e-5, "{f} Hz: the damped gear's margin shows ({got})");
    }
}

#[test]
fn constant_mesh_stiffness_is_never_parametrically_unstable() {
    let dir = tempfile::tempdir().unwrap();
    let freqs: Vec<f64> = (1..=40).map(|k| 50.0 * k as f64).collect();
    for (extra, damped) in [("    damping: false\n", false), ("", true)] {
        let r = run(&spec(dir.path(), &freqs, &[0.0], extra));
        for (k, p) in r["chart"][0].as_array().unwrap().iter().enumerate() {
            let mu = p["max_multiplier"].as_f64().unwrap();
            if damped {
                // Mesh dampers leave undamped the modes no mesh deflects (|μ| = 1): none is outside.
                assert!(mu <= 1.0 + 1e-9, "{} Hz damped: {mu}", freqs[k]);
            } else {
                assert!((mu - 1.0).abs() < 1e-9, "{} Hz undamped: {mu}", freqs[k]);
            }
        }
        assert!(r["regions"].as_array().unwrap().is_empty());
    }
}

#[test]
fn a_primary_instability_lies_at_twice_a_natural_frequency_and_widens_with_the_variation() {
    // Around 2·f11 (f11 = 1237.1 Hz, translational): the unstable band grows with the variation and
    // contains 2·f11/2 = f11 (the k = 2 primary of the rectangular wave's second harmonic) at every level.
    let dir = tempfile::tempdir().unwrap();
    let freqs: Vec<f64> = (0..=60).map(|k| 1150.0 + 3.0 * k as f64).collect();
    let r = run(&spec(dir.path(), &freqs, &[0.1, 0.2, 0.4], "    damping: false\n    compare_in_phase: false\n"));
    let widths: Vec<usize> = (0..3)
        .map(|v| r["chart"][v].as_array().unwrap().iter().filter(|p| p["unstable"].as_bool().unwrap()).count())
        .collect();
    assert!(widths[0] >= 1 && widths[0] < widths[1] && widths[1] < widths[2], "{widths:?}");
    let region = r["regions"]
        .as_array()
        .unwrap()
        .iter()
        .find(|g| g["resonance"]["label"].as_str().unwrap().starts_with("2·f11"))
        .expect("the 2·f11 region");
    let (a, b) = (region["from_hz"].as_f64().unwrap(), region["to_hz"].as_f64().unwrap());
    assert!(a <= 1237.2 && 1237.2 <= b, "{a}–{b} Hz");
}

/// Parker's phasing rule against the forced response: the modal forces of the l-th harmonic of the
/// mesh-phased transmission-error forces vanish (to rounding) on every mode family the rule excludes, for
/// the Lin & Parker gear with 3, 4 and 5 equally spaced planets and tooth counts that give all three cases.
#[test]
fn the_phasing_rule_says_which_mode_families_the_mesh_harmonics_excite() {
    use gearlab::model::excitation::{te_force, ForceConvention, MeshKind};
    use gearlab::model::modes::{self, ModeType};
    // (N, Z_s, Z_p, Z_r): (Z_s + Z_r)/N whole (the planets assemble equally spaced), Z_r = Z_s + 2·Z_p.
    for (n, zs, zp, zr) in [(3u32, 31u32, 20u32, 71u32), (4, 31, 19, 69), (5, 31, 19, 69)] {
        let dir = tempfile::tempdir().unwrap();
        let s = std::fs::read_to_string("specs/lin-parker-1999.yaml").unwrap();
        let gear = &s[s.find("gear:").unwrap()..s.find("analyses:").unwrap()];
        let gear =
            gear.replacen("planets: 4", &format!("planets: {n}\n  teeth: {{sun: {zs}, planet: {zp}, ring: {zr}}}"), 1);
        let p = dir.path().join("g.yaml");
        std::fs::write(&p, format!("title: phasing\n{gear}analyses:\n  - {{id: k, kind: kinematics, fixed: ring, input: {{member: sun, rpm: 1000}}, mesh_harmonics: 8}}\n")).unwrap();
        let plan = gearlab::plan(&p).unwrap();
        let gearlab::input::Plant::Gear(g) = &plan.plant else { panic!("a gear") };
        let m = gearlab::model::build(g);
        let mut sys = m.system(gearlab::model::Frame::Fixed, 0.0, true);
        sys.c = Mat::zeros(m.n(), m.n());
        sys.kh = None;
        let (all, _) = modes::solve(&m, &sys, modes::MULTIPLICITY_REL_TOL).unwrap();
        let t = g.teeth.unwrap();
        let sp = gearlab::model::kinematics::speeds(
            t,
            gearlab::model::kinematics::Member::Ring,
            gearlab::model::kinematics::Member::Sun,
            1000.0,
        )
        .unwrap();
        let sense = MeshSense::from_speeds(sp.carrier, sp.sun, sp.ring);
        let planets: Vec<usize> = (1..=n as usize).collect();
        // The kinematics report's table says the same.
        let out = dir.path().join("out");
        assert_eq!(gearlab::run(&p, Some(&out)).unwrap().failed, 0);
        let r: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
        let table = r["analyses"][0]["phasing_rules"].as_array().unwrap().clone();
        for l in 1..=8u32 {
            let rule = gearlab::model::kinematics::phasing_rule(l, zs, n as usize);
            assert_eq!(serde_json::to_value(rule).unwrap(), table[l as usize - 1]);
            let f = te_force(
                &m,
                g,
                &[MeshKind::SunPlanet, MeshKind::RingPlanet],
                &planets,
                1e-6,
                l,
                Some(sense),
                ForceConvention::Consistent,
                false,
            );
            let modal = |md: &modes::Mode| {
                let dot: gearlab::numerics::C64 = md.shape.iter().zip(&f).map(|(a, b)| a.conj() * b).sum();
                dot.norm() / md.shape.iter().map(|a| a.norm_sqr()).sum::<f64>().sqrt()
            };
            let top = all.iter().map(modal).fold(0.0, f64::max);
            assert!(top > 0.0);
            for (family, allowed) in [
                (ModeType::Rotational, rule.rotational),
                (ModeType::Translational, rule.translational),
                (ModeType::Planet, rule.planet),
            ] {
                let most =
                    all.iter().filter(|md| md.kind == family && md.frequency_hz > 1.0).map(modal).fold(0.0, f64::max);
                if allowed {
                    assert!(
                        most > 1e-3 * top,
                        "N {n}, l {l}: {family:?} modes should be excited ({most:e} of {top:e})"
                    );
                } else {
                    assert!(
                        most <= 1e-9 * top,
                        "N {n}, l {l}: {family:?} modes should get no force ({most:e} of {top:e})"
                    );
                }
            }
        }
    }
}

/// The Campbell diagram's crossings carry the phasing rule: a mesh harmonic's crossing with a branch is
/// excitable exactly when the rule lets that harmonic excite the branch's family (test rig, N = 2,
/// Z_s = 95: odd harmonics translational modes only, even ones rotational only); carrier orders have none.
#[test]
fn campbell_crossings_say_which_the_planet_phasing_suppresses() {
    let dir = tempfile::tempdir().unwrap();
    let s = std::fs::read_to_string("specs/test-rig-speed.yaml").unwrap();
    let gear = &s[s.find("gear:").unwrap()..s.find("analyses:").unwrap()];
    let p = dir.path().join("c.yaml");
    std::fs::write(&p, format!("title: campbell phasing\n{gear}analyses:\n  - id: c\n    kind: campbell\n    speeds_rpm: {{from: 0, to: 500, points: 101}}\n    excitations: {{carrier_orders: [1, 2], mesh_harmonics: [1, 2, 3]}}\n")).unwrap();
    let r = run(&p);
    let (mut suppressed, mut excitable) = (0, 0);
    for c in r["crossings"].as_array().unwrap() {
        let name = c["excitation"].as_str().unwrap();
        let kind = r["branches"][c["branch"].as_u64().unwrap() as usize]["type"].as_str().unwrap();
        if name.contains("carrier") {
            assert!(c["excitable"].is_null(), "{c}");
            continue;
        }
        let h: u32 = name.split('×').next().unwrap().trim().parse().unwrap();
        let rule = gearlab::model::kinematics::phasing_rule(h, 95, 2);
        let want = match kind {
            "rotational" => rule.rotational,
            "translational" => rule.translational,
            _ => rule.planet,
        };
        assert_eq!(c["excitable"].as_bool(), Some(want), "{c} ({kind})");
        if want {
            excitable += 1
        } else {
            suppressed += 1
        }
    }
    assert!(suppressed > 0 && excitable > 0, "{suppressed} suppressed, {excitable} excitable");
}

/// The forced-response report carries the same check: with mesh phasing on the Lin & Parker gear with four
/// planets, every harmonic's excluded families get no modal force and its allowed ones do.
#[test]
fn the_forced_response_reports_the_phasing_rule_with_its_modal_forces() {
    let dir = tempfile::tempdir().unwrap();
    let s = std::fs::read_to_string("specs/lin-parker-1999.yaml").unwrap();
    let gear = &s[s.find("gear:").unwrap()..s.find("analyses:").unwrap()];
    let gear = gear.replacen("planets: 4", "planets: 4\n  teeth: {sun: 31, planet: 19, ring: 69}", 1);
    let p = dir.path().join("f.yaml");
    std::fs::write(&p, format!("title: forced phasing\n{gear}analyses:\n  - id: f\n    kind: forced_response\n    frame: fixed\n    speed_rpm: 1000\n    transmission_error: {{amplitude_m: 1.0e-6, phasing: mesh}}\n    harmonics: [1, 2, 3, 4]\n    responses: [{{body: sun, dir: x}}]\n")).unwrap();
    let r = run(&p);
    let checks = r["phasing_check"].as_array().expect("a phasing check");
    assert_eq!(checks.len(), 4);
    for c in checks {
        let rule = &c["rule"];
        for (k, family) in ["rotational", "translational", "planet"].iter().enumerate() {
            let v = c["relative_modal_force"][k].as_f64().unwrap();
            if rule[family].as_bool().unwrap() {
                assert!(v > 1e-3, "{c}");
            } else {
                assert!(v <= 1e-9, "{c}");
            }
        }
    }
}

#[test]
fn a_chart_over_carrier_speed_is_the_chart_at_its_mesh_frequencies() {
    // Ring fixed: f_mesh = Z_r·Ω_c/60 = 185·rpm/60. The two charts agree point for point, and the region
    // bounds carry their speeds.
    let dir = tempfile::tempdir().unwrap();
    let rpm = [60.0, 150.0, 480.0];
    let hz: Vec<f64> = rpm.iter().map(|r| 185.0 * r / 60.0).collect();
    let by_hz = run(&spec(dir.path(), &hz, &[0.4], "    damping: false\n"));
    let dir2 = tempfile::tempdir().unwrap();
    let p = spec(dir2.path(), &[1.0], &[0.4], "    damping: false\n");
    let text = std::fs::read_to_string(&p).unwrap().replace("mesh_frequency_hz: [1]", "carrier_rpm: [60, 150, 480]");
    std::fs::write(&p, text).unwrap();
    let by_rpm = run(&p);
    for k in 0..3 {
        let (a, b) = (&by_hz["chart"][0][k], &by_rpm["chart"][0][k]);
        assert!((by_rpm["mesh_frequency_hz"][k].as_f64().unwrap() - hz[k]).abs() < 1e-9 * hz[k]);
        assert_eq!(by_rpm["carrier_rpm"][k].as_f64().unwrap(), rpm[k]);
        let (ma, mb) = (a["max_multiplier"].as_f64().unwrap(), b["max_multiplier"].as_f64().unwrap());
        assert!((ma - mb).abs() <= 1e-12 * ma, "{ma} against {mb}");
    }
    for g in by_rpm["regions"].as_array().unwrap() {
        let [lo, hi] = [0, 1].map(|i| g["rpm"][i].as_f64().unwrap());
        assert!((lo * 185.0 / 60.0 - g["from_hz"].as_f64().unwrap()).abs() < 1e-9 && hi >= lo);
    }
}

#[test]
fn a_one_harmonic_fourier_wave_is_the_sine_wave() {
    let dir = tempfile::tempdir().unwrap();
    let f = [300.0, 323.0, 640.0];
    let sine = run(&spec(dir.path(), &f, &[0.3], "    waveform: sine\n    damping: false\n"));
    let dir2 = tempfile::tempdir().unwrap();
    let fourier =
        run(&spec(dir2.path(), &f, &[0.3], "    fourier: [{order: 1, amplitude: 2.5}]\n    damping: false\n"));
    assert_eq!(fourier["waveform"], "fourier");
    for k in 0..3 {
        let (a, b) = (
            sine["chart"][0][k]["max_multiplier"].as_f64().unwrap(),
            fourier["chart"][0][k]["max_multiplier"].as_f64().unwrap(),
        );
        assert!((a - b).abs() <= 1e-12 * a, "{a} against {b}");
    }
}

#[test]
fn the_forced_response_of_an_excluded_family_is_zero_on_the_central_members() {
    // Parker's rule in the response itself: under mesh phasing, harmonic l gives the central members no
    // translation unless (l·Z_s ± 1)/N is whole and no rotation unless l·Z_s/N is whole, to 1e-10 of the
    // largest response of any coordinate (planets included); and where the rule allows them, they move.
    for (n, zs, zp, zr) in
        [(3u32, 31u32, 20u32, 71u32), (4, 31, 19, 69), (5, 31, 19, 69), (4, 39, 51, 141), (6, 33, 21, 75)]
    {
        let dir = tempfile::tempdir().unwrap();
        let s = std::fs::read_to_string("specs/lin-parker-1999.yaml").unwrap();
        let gear = &s[s.find("gear:").unwrap()..s.find("analyses:").unwrap()];
        let gear =
            gear.replacen("planets: 4", &format!("planets: {n}\n  teeth: {{sun: {zs}, planet: {zp}, ring: {zr}}}"), 1);
        let mut responses = Vec::new();
        for b in ["carrier", "ring", "sun"] {
            for d in ["x", "y", "u"] {
                responses.push(format!("{{body: {b}, dir: {d}}}"));
            }
        }
        for p in 1..=n {
            for d in ["radial", "tangential", "u"] {
                responses.push(format!("{{body: planet{p}, dir: {d}}}"));
            }
        }
        let p = dir.path().join("f.yaml");
        std::fs::write(&p, format!("title: forced phasing\n{gear}analyses:\n  - id: f\n    kind: forced_response\n    frame: fixed\n    speed_rpm: 700\n    transmission_error: {{amplitude_m: 1.0e-6, phasing: mesh}}\n    harmonics: [1, 2, 3, 4, 5, 6]\n    responses: [{}]\n", responses.join(", "))).unwrap();
        let r = run(&p);
        let ss = r["steady_state"].as_array().unwrap();
        for l in 1..=6u32 {
            let rule = gearlab::model::kinematics::phasing_rule(l, zs, n as usize);
            let at: Vec<&serde_json::Value> = ss.iter().filter(|x| x["harmonic"] == l).collect();
            let top = at.iter().map(|x| x["amplitude_m"].as_f64().unwrap()).fold(0.0, f64::max);
            assert!(top > 0.0);
            let central = |dirs: &[&str]| {
                at.iter()
                    .filter(|x| {
                        ["carrier", "ring", "sun"].contains(&x["body"].as_str().unwrap())
                            && dirs.contains(&x["dir"].as_str().unwrap())
                    })
                    .map(|x| x["amplitude_m"].as_f64().unwrap())
                    .fold(0.0, f64::max)
            };
            let (trans, rot) = (central(&["x", "y"]), central(&["u"]));
            if rule.translational {
                assert!(trans > 1e-4 * top, "N {n}, Z_s {zs}, l {l}: central translation {trans:e} of {top:e}");
            } else {
                assert!(trans <= 1e-10 * top, "N {n}, Z_s {zs}, l {l}: central translation {trans:e} of {top:e}");
            }
            if rule.rotational {
                assert!(rot > 1e-4 * top, "N {n}, Z_s {zs}, l {l}: central rotation {rot:e} of {top:e}");
            } else {
                assert!(rot <= 1e-10 * top, "N {n}, Z_s {zs}, l {l}: central rotation {rot:e} of {top:e}");
            }
        }
    }
}
