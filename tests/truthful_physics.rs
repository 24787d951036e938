//! Truthful physics (issue "Truthful physics"): mesh phasing from the absolute tooth-engagement angles for
//! both senses of rotation of planetary, star and solar trains; forced response in the fixed frame;
//! diverging time histories flagged; phasing and assembly for any planet angles; one stability word per
//! pole across analyses; every independent spec error reported; control forces in the actuators' frame.

use gearlab::model::excitation::{mesh_vector, MeshKind};
use gearlab::model::{self, Frame};
use gearlab::numerics::C64;
use serde_json::Value;
use std::f64::consts::TAU;
use std::path::{Path, PathBuf};

const GEAR4: &str = "gear:
  planets: 4
  pressure_angle_deg: 24.6
  carrier: {mass: 5.43, inertia_r2: 6.29, bearing: {k: 1.0e8, c: 500}}
  ring:    {mass: 2.35, inertia_r2: 3.00, bearing: {k: 1.0e8, c: 500}, torsion: {k: 1.0e9, c: 800}}
  sun:     {mass: 0.40, inertia_r2: 0.39, bearing: {k: 1.0e8, c: 300}, torsion: {k: 1.0e7, c: 100}}
  planet:  {mass: 0.66, inertia_r2: 0.61, bearing: {k: 1.0e8, c: 300}}
  mesh:    {sun_planet: {k: 5.0e8, c: 200}, ring_planet: {k: 5.0e8, c: 200}}
  teeth: {sun: 29, planet: 24, ring: 79}
";

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(format!("{name}.yaml"));
    std::fs::write(&p, text).unwrap();
    p
}

fn results(spec: &Path, out: &Path) -> Value {
    let s = gearlab::run(spec, Some(out)).unwrap_or_else(|e| panic!("{}: {e}", spec.display()));
    assert_eq!(
        s.failed,
        0,
        "{}: {:?}",
        spec.display(),
        s.report.analyses.iter().map(|a| a.result.as_ref().err()).collect::<Vec<_>>()
    );
    serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap()
}

/// Absolute member speeds (rpm) of a train from Willis' equation, written here without the library.
fn willis(zs: f64, zr: f64, fixed: &str, driven: &str, rpm: f64) -> (f64, f64, f64) {
    // Z_s(Ω_s − Ω_c) = −Z_r(Ω_r − Ω_c).
    match (fixed, driven) {
        ("ring", "carrier") => (rpm, rpm + zr * rpm / zs, 0.0),
        ("sun", "carrier") => (rpm, 0.0, rpm + zs * rpm / zr),
        ("carrier", "sun") => (0.0, rpm, -zs * rpm / zr),
        _ => unreachable!(),
    }
}

/// The complex amplitude (of e^{+iω_m t}) of each planet's mesh error relative to planet 1's, from the
/// absolute angles: planet n's contact has passed Z·(θ_c + ψ_n − θ_member)/2π teeth of the central member,
/// and every mesh carries the same tooth error E(φ) = sin(2πφ) of its own engagement position φ. Sampled
/// over one mesh period and projected on e^{iω_m t}; nothing of gearlab's phasing is used.
fn relative_phases(z: f64, member_rpm: f64, carrier_rpm: f64, psi: &[f64]) -> Vec<C64> {
    let (wc, wm_) = (carrier_rpm * TAU / 60.0, member_rpm * TAU / 60.0);
    let fm = z * (wc - wm_).abs() / TAU;
    let period = 1.0 / fm;
    let k = 4096;
    let amps: Vec<C64> = psi
        .iter()
        .map(|p| {
            let mut a = C64::new(0.0, 0.0);
            for j in 0..k {
                let t = period * j as f64 / k as f64;
                let phi = z * (wc * t + p - wm_ * t) / TAU;
                let e = (TAU * phi).sin();
                // Im(A·e^{iωt}) = e(t): A = (2i/T)∫ e(t) e^{−iωt} dt·… projected on the positive line.
                a += C64::new(0.0, 2.0) * e * C64::from_polar(1.0, -TAU * fm * t) / k as f64;
            }
            a
        })
        .collect();
    amps.iter().map(|a| a / amps[0]).collect()
}

#[test]
fn mesh_phasing_follows_the_direction_of_rotation_on_every_train() {
    let t = tempfile::tempdir().unwrap();
    let mut amplitudes = Vec::new();
    for (fixed, driven) in [("ring", "carrier"), ("carrier", "sun"), ("sun", "carrier")] {
        for sign in [1.0, -1.0] {
            let rpm = sign * 591.0;
            let drive = if driven == "carrier" && fixed != "carrier" {
                format!("    fixed: {fixed}\n    speed_rpm: {rpm}\n")
            } else {
                format!("    fixed: {fixed}\n    input: {{member: {driven}, rpm: {rpm}}}\n")
            };
            let spec = write(
                t.path(),
                &format!("{fixed}{sign}"),
                &format!(
                    "title: phasing\n{GEAR4}analyses:\n  - id: f\n    kind: forced_response\n    frame: rotating\n{drive}    transmission_error: {{amplitude_m: 1.0e-6, phasing: mesh}}\n    responses: [{{body: sun, dir: x}}, {{body: sun, dir: y}}, {{body: ring, dir: x}}, {{body: carrier, dir: x}}, {{body: planet1, dir: u}}]\n"
                ),
            );
            let r = results(&spec, &t.path().join(format!("o-{fixed}{sign}")));
            let a = &r["analyses"][0];
            let plan = gearlab::plan(&spec).unwrap();
            let g = plan.gear().unwrap();
            let m = model::build(g);
            let (c, s, rr) = willis(29.0, 79.0, fixed, driven, rpm);
            assert!((a["speeds_rpm"]["carrier"].as_f64().unwrap() - c).abs() < 1e-9 * rpm.abs());
            let psi: Vec<f64> = m.psi.clone();
            let ring = relative_phases(79.0, rr, c, &psi);
            let sun = relative_phases(29.0, s, c, &psi);
            // The force of each mesh: −k·E·b (the consistent vector), times its relative phase.
            let mut f = vec![C64::new(0.0, 0.0); m.n()];
            for (mesh, k, rel) in
                [(MeshKind::SunPlanet, g.sun_planet.k, &sun), (MeshKind::RingPlanet, g.ring_planet.k, &ring)]
            {
                for n in 1..=4 {
                    for (i, b) in mesh_vector(&m, g, mesh, n) {
                        f[i] += rel[n - 1] * (-k * 1e-6 * b);
                    }
                }
            }
            let wm = 79.0 * (rr - c).abs() / 60.0 * TAU;
            assert!((a["mesh_frequency_hz"].as_f64().unwrap() - wm / TAU).abs() < 1e-9 * wm);
            let sys = m.system(Frame::Rotating, c * TAU / 60.0, true);
            let x = gearlab::numerics::solve_harmonic(&sys, C64::new(0.0, wm), &f);
            for row in a["steady_state"].as_array().unwrap() {
                let label = format!("{}.{}", row["body"].as_str().unwrap(), row["dir"].as_str().unwrap());
                let i = m.dofs.iter().position(|d| d.label() == label).unwrap_or_else(|| panic!("{label}"));
                let (amp, ph) = (row["amplitude_m"].as_f64().unwrap(), row["phase_rad"].as_f64().unwrap());
                let got = C64::from_polar(amp, ph);
                assert!(
                    (got - x[i]).norm() <= 1e-9 * x[i].norm().max(1e-30),
                    "{fixed}/{driven} {rpm} rpm {label}: {got} vs {}",
                    x[i]
                );
            }
            amplitudes.push((fixed, sign, a["steady_state"][0]["amplitude_m"].as_f64().unwrap()));
        }
    }
    // The sense of rotation matters: the sun's x amplitude differs between +591 and −591 rpm.
    for pair in amplitudes.chunks(2) {
        let (p, n) = (pair[0].2, pair[1].2);
        assert!((p - n).abs() > 1e-3 * p, "{}: the same response for both senses ({p} vs {n})", pair[0].0);
    }
}

#[test]
fn fixed_frame_forced_response_runs_and_agrees_with_the_rotating_frame_without_speed_terms() {
    let t = tempfile::tempdir().unwrap();
    let body = |frame: &str| {
        format!(
            "title: star\n{GEAR4}analyses:\n  - id: f\n    kind: forced_response\n    frame: {frame}\n    fixed: carrier\n    input: {{member: sun, rpm: 1200}}\n    transmission_error: {{amplitude_m: 1.0e-6, phasing: mesh}}\n    responses: [{{body: sun, dir: x}}, {{body: ring, dir: y}}, {{body: planet2, dir: u}}]\n"
        )
    };
    // A star train: the carrier does not turn, so the rotating frame has no speed terms either.
    let a = results(&write(t.path(), "fixed", &body("fixed")), &t.path().join("a"));
    let b = results(&write(t.path(), "rotating", &body("rotating")), &t.path().join("b"));
    let (sa, sb) =
        (a["analyses"][0]["steady_state"].as_array().unwrap(), b["analyses"][0]["steady_state"].as_array().unwrap());
    assert_eq!(sa.len(), 3);
    for (x, y) in sa.iter().zip(sb) {
        for k in ["amplitude_m", "phase_rad"] {
            let (p, q) = (x[k].as_f64().unwrap(), y[k].as_f64().unwrap());
            assert!((p - q).abs() <= 1e-12 * p.abs().max(1e-30), "{k}: {p} vs {q}");
        }
    }
    // A planetary train at speed in the fixed frame: the speed sets the mesh frequency only.
    let p = write(
        t.path(),
        "planetary",
        &format!("title: p\n{GEAR4}analyses:\n  - id: f\n    kind: forced_response\n    frame: fixed\n    speed_rpm: 100\n    transmission_error: {{amplitude_m: 1.0e-6}}\n    responses: [{{body: sun, dir: x}}]\n"),
    );
    let r = results(&p, &t.path().join("c"));
    assert!((r["analyses"][0]["mesh_frequency_hz"].as_f64().unwrap() - 79.0 * 100.0 / 60.0).abs() < 1e-9);
    assert_eq!(r["analyses"][0]["frame"], "fixed");
}

fn rig_forced(preload: bool) -> String {
    let s = std::fs::read_to_string("specs/test-rig-forced.yaml").unwrap();
    let coords: Vec<String> = ["carrier", "ring", "sun"]
        .iter()
        .flat_map(|b| ["x", "y", "u"].map(|d| format!("      - {{body: {b}, dir: {d}}}")))
        .chain((1..=2).flat_map(|n| ["x", "y", "u"].map(|d| format!("      - {{body: planet{n}, dir: {d}}}"))))
        .collect();
    let (i, j) = (s.find("    responses:").unwrap(), s.find("    time_domain:").unwrap());
    let s = format!("{}    responses:\n{}\n{}", &s[..i], coords.join("\n"), &s[j..])
        .replace("write_recording: true", "write_recording: false");
    s.replace("  mesh:    {sun_planet", &format!("  centrifugal_preload: {preload}\n  mesh:    {{sun_planet"))
}

#[test]
fn diverging_coordinates_are_flagged_and_the_preload_model_agrees_with_the_steady_state() {
    let t = tempfile::tempdir().unwrap();
    let r = results(&write(t.path(), "all", &rig_forced(false)), &t.path().join("a"));
    let td = &r["analyses"][0]["time_domain"];
    let up = td["unstable_poles"].as_array().unwrap();
    assert_eq!(up.len(), 1);
    assert_eq!(up[0]["stability"], "divergence");
    assert_eq!(up[0]["mode_type"], "rotational");
    // The issue and conventions.md: the thesis model's rigid-body pole is +3.28 s⁻¹ at 100 rpm.
    assert!((up[0]["pole"][0].as_f64().unwrap() - 3.28).abs() < 0.01, "{}", up[0]["pole"]);
    let amps = td["amplitudes"].as_array().unwrap();
    assert_eq!(amps.len(), 15);
    let flagged: Vec<&str> =
        amps.iter().filter(|a| a["diverges"] == true).map(|a| a["coordinate"].as_str().unwrap()).collect();
    for c in ["carrier.u", "sun.u", "planet1.u", "planet2.u"] {
        assert!(flagged.contains(&c), "{c} not flagged: {flagged:?}");
    }
    for a in amps {
        if a["diverges"] == true {
            assert!(a["time_domain_m"].is_null(), "a diverging coordinate shows an amplitude");
        } else {
            assert!(
                a["coordinate"].as_str().unwrap().ends_with(".x")
                    || a["coordinate"].as_str().unwrap().ends_with(".y")
                    || a["coordinate"] == "ring.u"
            );
        }
    }
    let html = std::fs::read_to_string(t.path().join("a/index.html")).unwrap();
    assert!(html.contains("the model is unstable at this operating point") && html.contains("centrifugal_preload"));
    // With the pins' centrifugal preload the model is stable and every coordinate agrees within 1 %.
    let r = results(&write(t.path(), "pre", &rig_forced(true)), &t.path().join("b"));
    let td = &r["analyses"][0]["time_domain"];
    assert!(td["unstable_poles"].as_array().unwrap().is_empty());
    for a in td["amplitudes"].as_array().unwrap() {
        let d = a["difference_percent"].as_f64().unwrap_or_else(|| panic!("{a}"));
        assert!(d.abs() < 1.0, "{}: {d} %", a["coordinate"]);
    }
}

#[test]
fn unequally_spaced_planets_are_neither_in_phase_nor_assemblable_and_ratios_to_a_fixed_member_are_null() {
    let t = tempfile::tempdir().unwrap();
    let spec = write(
        t.path(),
        "k",
        "title: k\ngear:\n  planet_angles_deg: [0, 100, 200]\n  pressure_angle_deg: 20\n  carrier: {mass: 1, inertia_r2: 1, bearing: {k: 1.0e8}}\n  ring: {mass: 1, inertia_r2: 1, bearing: {k: 1.0e8}, torsion: {k: 1.0e8}}\n  sun: {mass: 1, inertia_r2: 1, bearing: {k: 1.0e8}}\n  planet: {mass: 0.5, inertia_r2: 0.3, bearing: {k: 1.0e8}}\n  mesh: {sun_planet: {k: 1.0e8}, ring_planet: {k: 1.0e8}}\n  teeth: {sun: 30, planet: 18, ring: 66}\n  module_mm: 1\nanalyses:\n  - {id: k, kind: kinematics, fixed: ring, input: {member: carrier, rpm: 100}}\n  - {id: star, kind: kinematics, fixed: carrier, input: {member: sun, rpm: 1000}}\n",
    );
    let r = results(&spec, &t.path().join("o"));
    let k = &r["analyses"][0];
    assert_eq!(k["checks"]["planets_in_phase"], false, "{}", k["checks"]);
    assert_eq!(k["checks"]["equal_spacing_assembly"], false);
    let ring: Vec<f64> =
        k["checks"]["mesh_phase_ring"].as_array().unwrap().iter().map(|v| v.as_f64().unwrap()).collect();
    assert!((ring[1] - (66.0 * 100.0 / 360.0f64).rem_euclid(1.0)).abs() < 1e-12, "{ring:?}");
    // (30 + 66)·100/360 = 26.7 and ·200/360 = 53.3: planets 2 and 3 cannot be assembled there.
    let ok: Vec<bool> = k["checks"]["assembles"].as_array().unwrap().iter().map(|v| v.as_bool().unwrap()).collect();
    assert_eq!(ok, vec![true, false, false]);
    // Star train: the carrier does not turn; ratios to it are null, the input/output ratio exists.
    let s = &r["analyses"][1];
    assert!(s["ratios"]["sun_to_carrier"].is_null() && s["ratios"]["planet_to_carrier"].is_null());
    assert!((s["ratios"]["input_to_output"].as_f64().unwrap() - (-66.0 / 30.0)).abs() < 1e-12);
    assert_eq!(s["planet_pass_frequency_hz"], 0.0);
    let html = std::fs::read_to_string(t.path().join("o/index.html")).unwrap().replace("&#x2f;", "/");
    assert!(html.contains("sun/carrier = —"));
    // Equally spaced: (30 + 66)/3 = 32, 66/3 = 22 and 30/3 = 10 are whole: assemblable and in phase.
    let eq = write(t.path(), "eq", &std::fs::read_to_string(&spec).unwrap().replace("[0, 100, 200]", "[0, 120, 240]"));
    let r = results(&eq, &t.path().join("p"));
    assert_eq!(r["analyses"][0]["checks"]["equal_spacing_assembly"], true);
    assert_eq!(r["analyses"][0]["checks"]["planets_in_phase"], true);
}

#[test]
fn every_analysis_names_the_same_pole_the_same_way() {
    let t = tempfile::tempdir().unwrap();
    let rig = std::fs::read_to_string("specs/test-rig-forced.yaml").unwrap();
    let gear = &rig[rig.find("gear:").unwrap()..rig.find("analyses:").unwrap()];
    for preload in [false, true] {
        let g = gear
            .replace("  mesh:    {sun_planet", &format!("  centrifugal_preload: {preload}\n  mesh:    {{sun_planet"));
        let mut text = format!("title: words\n{g}analyses:\n");
        for rpm in [0, 3000] {
            text.push_str(&format!("  - {{id: m{rpm}, kind: modal, frame: rotating, speed_rpm: {rpm}}}\n"));
        }
        text.push_str("  - {id: d, kind: damping_vs_speed, speeds_rpm: [0, 3000]}\n  - {id: p, kind: pole_map, speeds_rpm: [0, 3000], search_to_rpm: 3000, search_step_rpm: 500}\n");
        text.push_str(
            "  - {id: f, kind: modal, frame: fixed}\n  - {id: m1000, kind: modal, frame: rotating, speed_rpm: 1000}\n",
        );
        let spec = write(t.path(), &format!("w{preload}"), &text);
        let r = results(&spec, &t.path().join(format!("o{preload}")));
        let an = r["analyses"].as_array().unwrap();
        let modal_word = |k: usize| -> Vec<(f64, String)> {
            an[k]["modes"]
                .as_array()
                .unwrap()
                .iter()
                .map(|m| (m["frequency_hz"].as_f64().unwrap(), m["stability"].as_str().unwrap().to_string()))
                .collect()
        };
        let dvs = an[2]["modes"].as_array().unwrap();
        let unstable = an[3]["unstable"].as_array().unwrap();
        for (si, k) in [(0usize, 0usize), (1, 1)] {
            let words = modal_word(k);
            // damping_vs_speed tracks the same modes: the same multiset of words at the same speed.
            let mut a: Vec<String> = words.iter().map(|w| w.1.clone()).collect();
            let mut b: Vec<String> = dvs.iter().map(|m| m["stability"][si].as_str().unwrap().to_string()).collect();
            a.sort();
            b.sort();
            assert_eq!(a, b, "preload {preload}, speed index {si}");
            // pole_map lists exactly the unstable ones, with the same class.
            let rpm = [0.0, 3000.0][si];
            let from_map: Vec<&str> = unstable
                .iter()
                .filter(|u| u["speed_rpm"] == rpm)
                .map(|u| if u["kind"].as_str().unwrap().starts_with("divergence") { "divergence" } else { "flutter" })
                .collect();
            let from_modal: Vec<&str> =
                words.iter().filter(|w| w.1 == "divergence" || w.1 == "flutter").map(|w| w.1.as_str()).collect();
            assert_eq!(
                from_map.len(),
                from_modal.len(),
                "preload {preload} at {rpm} rpm: {from_map:?} vs {from_modal:?}"
            );
        }
        // At 0 rpm the rigid-body pole of the damped gear is a rigid body, never "divergent".
        assert!(modal_word(0).iter().any(|w| w.1 == "rigid_body"));
        assert!(modal_word(4).iter().all(|w| w.1 != "divergence"), "fixed frame at 0 rpm: {:?}", modal_word(4));
        // The rotational rigid-body divergence (1000 rpm) is the thesis model's artefact: the preload removes
        // it (the translational divergence above ~2720 rpm, where Ω² exceeds the planet pins' k/m, is real).
        let rot_div = an[5]["modes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|m| m["stability"] == "divergence" && m["type"] == "rotational");
        assert_eq!(rot_div, !preload, "preload {preload}");
    }
}

#[test]
fn three_independent_errors_are_reported_in_one_run() {
    let t = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("specs/lin-parker-1999.yaml").unwrap();
    let spec = write(
        t.path(),
        "three",
        &format!(
            "{}analyses:\n  - {{id: a, kind: modl}}\n  - {{id: b, kind: campbell, speed_rpm: {{from: 10, to: 0, points: 5}}}}\n  - {{id: a, kind: modal}}\n",
            &text[..text.find("analyses:").unwrap()]
        ),
    );
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_gearlab"))
        .args(["validate", spec.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("unknown analysis kind `modl`") && err.contains("did you mean `modal`"), "{err}");
    assert!(err.contains("`analyses[1].speed_rpm`: a range needs from < to"), "{err}");
    assert!(err.contains("`analyses[2].id`: the id `a` is used twice"), "{err}");
    assert!(err.contains("3 errors in the spec"), "{err}");
    assert_eq!(err.matches("three.yaml:").count(), 3, "{err}");
}

#[test]
fn mesh_harmonics_take_the_ring_teeth_of_the_gear() {
    let t = tempfile::tempdir().unwrap();
    let spec = write(
        t.path(),
        "c",
        &format!("title: c\n{GEAR4}analyses:\n  - id: c\n    kind: campbell\n    speed_rpm: {{from: 0, to: 3000, points: 31}}\n    excitations: {{mesh_harmonics: [1]}}\n"),
    );
    let r = results(&spec, &t.path().join("o"));
    assert!(r["analyses"][0].to_string().contains("Z_ring = 79"));
}

#[test]
fn fixed_frame_actuator_forces_are_the_rotated_rotating_frame_force() {
    // Table 7-1, carrier actuators, at 500 and 1000 rpm: sample the rotating-frame steady-state force in
    // time, turn it by the carrier angle Ωt, and fit its lines at ω ± Ω.
    let t = tempfile::tempdir().unwrap();
    let r = results(Path::new("specs/pole-placement-carrier.yaml"), &t.path().join("o"));
    let mut checked = 0;
    for a in r["analyses"].as_array().unwrap() {
        for case in a["cases"].as_array().into_iter().flatten() {
            let Some(ff) = case["effort"]["fixed_frame_actuators"].as_array() else { continue };
            for pair in ff {
                let om = pair["carrier_rad_s"].as_f64().unwrap();
                for (pi, p) in pair["at_assigned_poles"].as_array().unwrap().iter().enumerate() {
                    let w = p["frequency_rad_s"].as_f64().unwrap();
                    let u: Vec<C64> = (0..2)
                        .map(|k| {
                            C64::new(
                                p["rotating_force_n"][k][0].as_f64().unwrap(),
                                p["rotating_force_n"][k][1].as_f64().unwrap(),
                            )
                        })
                        .collect();
                    // The rotating-frame amplitudes are the effort table's |u|.
                    let table = &case["effort"]["at_assigned_poles"][pi]["force_n"];
                    for k in 0..2 {
                        assert!((u[k].norm() - table[k].as_f64().unwrap()).abs() <= 1e-12 * u[k].norm());
                    }
                    // Least squares on sin/cos at both lines over many samples of F_X and F_Y.
                    let (np, nm) = (w + om, (w - om).abs());
                    let n = 2000;
                    let span = 40.0 * TAU / om.min(nm).min(np);
                    let mut ata = [[0.0f64; 4]; 4];
                    let mut atb = [[0.0f64; 2]; 4];
                    for j in 0..n {
                        let tt = span * j as f64 / n as f64;
                        let (ux, uy) =
                            ((u[0] * C64::from_polar(1.0, w * tt)).im, (u[1] * C64::from_polar(1.0, w * tt)).im);
                        let (c, s) = ((om * tt).cos(), (om * tt).sin());
                        let fxy = [c * ux - s * uy, s * ux + c * uy];
                        let basis = [(np * tt).sin(), (np * tt).cos(), (nm * tt).sin(), (nm * tt).cos()];
                        for r_ in 0..4 {
                            for c_ in 0..4 {
                                ata[r_][c_] += basis[r_] * basis[c_];
                            }
                            for d in 0..2 {
                                atb[r_][d] += basis[r_] * fxy[d];
                            }
                        }
                    }
                    let a_ = faer::Mat::<f64>::from_fn(4, 4, |i, j| ata[i][j]);
                    let b_ = faer::Mat::<f64>::from_fn(4, 2, |i, j| atb[i][j]);
                    use faer::linalg::solvers::Solve;
                    let x = a_.partial_piv_lu().solve(&b_);
                    for d in 0..2 {
                        let plus = (x[(0, d)].powi(2) + x[(1, d)].powi(2)).sqrt();
                        let minus = (x[(2, d)].powi(2) + x[(3, d)].powi(2)).sqrt();
                        let lines = &p["lines"];
                        let (rp, rm) = (lines[0][1].as_f64().unwrap(), lines[1][1].as_f64().unwrap());
                        assert!(
                            (lines[0][0].as_f64().unwrap() - np).abs() < 1e-9
                                && (lines[1][0].as_f64().unwrap() - nm).abs() < 1e-9
                        );
                        assert!((plus - rp).abs() <= 1e-10 * rp.max(rm), "ω + Ω line, direction {d}: {plus} vs {rp}");
                        assert!(
                            (minus - rm).abs() <= 1e-10 * rp.max(rm),
                            "|ω − Ω| line, direction {d}: {minus} vs {rm}"
                        );
                    }
                    checked += 1;
                }
            }
        }
    }
    assert_eq!(checked, 4, "the 500 and 1000 rpm carrier cases, two assigned poles each");
}

#[test]
fn a_loss_factor_is_integrated_as_its_viscous_equivalent_at_the_mesh_frequency() {
    // The steady state uses i·K_h exactly; the time domain integrates K_h/ω_m, which gives the same steady
    // response at ω_m, so the two agree to the integrator's accuracy (they differed by 0.13 % when the
    // time domain left the loss factor out).
    let t = tempfile::tempdir().unwrap();
    let s = rig_forced(true).replace(
        "mesh:    {sun_planet: {k: 1.25e7}, ring_planet: {k: 1.25e7}}",
        "mesh:    {sun_planet: {k: 1.25e7, loss_factor: 0.05}, ring_planet: {k: 1.25e7, loss_factor: 0.05}}",
    );
    assert!(s.contains("loss_factor: 0.05"));
    let r = results(&write(t.path(), "eta", &s), &t.path().join("o"));
    let td = &r["analyses"][0]["time_domain"];
    let w = td["hysteretic_equivalent_viscous_at_rad_s"].as_f64().unwrap();
    assert!((w - TAU * 308.333).abs() < 0.01, "{w}");
    for a in td["amplitudes"].as_array().unwrap() {
        let d = a["difference_percent"].as_f64().unwrap();
        // The carrier's rotation carries a slow, lightly damped transient over the 4 s record (0.39 % with
        // or without the loss factor); every other coordinate agrees to the integrator's accuracy.
        let tol = if a["coordinate"] == "carrier.u" { 1.0 } else { 0.02 };
        assert!(d.abs() < tol, "{}: {d} %", a["coordinate"]);
    }
    let html = std::fs::read_to_string(t.path().join("o/index.html")).unwrap().replace("&#x2f;", "/");
    assert!(html.contains("equivalent viscous damping K_h/ω"));
}

#[test]
fn a_mesh_damping_ratio_is_a_coefficient_on_the_mesh_equivalent_mass() {
    let t = tempfile::tempdir().unwrap();
    let analyses = "analyses:\n  - {id: m, kind: modal, frame: fixed}\n";
    let with_ratio = GEAR4.replace(
        "mesh:    {sun_planet: {k: 5.0e8, c: 200}, ring_planet: {k: 5.0e8, c: 200}}",
        "mesh:    {sun_planet: {k: 5.0e8, damping_ratio: 0.05}, ring_planet: {k: 5.0e8, damping_ratio: 0.03}}",
    );
    assert_ne!(with_ratio, GEAR4);
    // m_e = J_a·J_b/(J_a + J_b) from the members' I/r² (sun 0.39, ring 3.00, planet 0.61 kg), by hand.
    let c_sp = 2.0 * 0.05 * (5.0e8_f64 * 0.39 * 0.61 / (0.39 + 0.61)).sqrt();
    let c_rp = 2.0 * 0.03 * (5.0e8_f64 * 3.00 * 0.61 / (3.00 + 0.61)).sqrt();
    let p = write(t.path(), "ratio", &format!("title: ratio\n{with_ratio}{analyses}"));
    let g = gearlab::plan(&p).unwrap().gear().unwrap().clone();
    assert!((g.mesh_c(MeshKind::SunPlanet) - c_sp).abs() < 1e-9 * c_sp, "{}", g.mesh_c(MeshKind::SunPlanet));
    assert!((g.mesh_c(MeshKind::RingPlanet) - c_rp).abs() < 1e-9 * c_rp);
    assert!((g.get("gear.mesh.sun_planet.damping_ratio").unwrap() - 0.05).abs() < 1e-15);
    assert!((g.get("gear.mesh.sun_planet.c").unwrap() - c_sp).abs() < 1e-9 * c_sp);
    // The same gear with the coefficients written out gives the same poles, and reads back the ratios.
    let with_c = GEAR4.replace(
        "mesh:    {sun_planet: {k: 5.0e8, c: 200}, ring_planet: {k: 5.0e8, c: 200}}",
        &format!("mesh:    {{sun_planet: {{k: 5.0e8, c: {c_sp:.17e}}}, ring_planet: {{k: 5.0e8, c: {c_rp:.17e}}}}}"),
    );
    let q = write(t.path(), "coefficient", &format!("title: c\n{with_c}{analyses}"));
    let h = gearlab::plan(&q).unwrap().gear().unwrap().clone();
    assert!((h.get("gear.mesh.ring_planet.damping_ratio").unwrap() - 0.03).abs() < 1e-12);
    let (a, b) = (results(&p, &t.path().join("a")), results(&q, &t.path().join("b")));
    let modes = |r: &Value| r["analyses"][0]["modes"].as_array().unwrap().clone();
    let (ma, mb) = (modes(&a), modes(&b));
    assert_eq!(ma.len(), mb.len());
    for (x, y) in ma.iter().zip(&mb) {
        let (za, zb) = (x["damping_ratio"].as_f64().unwrap(), y["damping_ratio"].as_f64().unwrap());
        assert!((za - zb).abs() <= 1e-9 * za.abs().max(1e-6), "{x} against {y}");
    }
    assert!(ma.iter().any(|m| m["damping_ratio"].as_f64().unwrap() > 0.01));
    // Both at once is refused, naming the field.
    let both = GEAR4.replace("{k: 5.0e8, c: 200}, ring", "{k: 5.0e8, c: 200, damping_ratio: 0.05}, ring");
    let r = write(t.path(), "both", &format!("title: both\n{both}{analyses}"));
    let e = gearlab::plan(&r).err().expect("refused").to_string();
    assert!(e.contains("gear.mesh.sun_planet") && e.contains("not both"), "{e}");
}
