//! Robustness: deterministic output, escaping of user strings, nothing half-written after a kill, the spec
//! never written to, and a bounded mutation fuzz of the spec parser and the CSV reader (no panic).

use std::path::Path;

#[test]
fn every_shipped_spec_gives_byte_identical_results_twice() {
    let tmp = tempfile::tempdir().unwrap();
    for spec in gearlab::specs_in(Path::new("specs")).unwrap() {
        let name = spec.file_stem().unwrap().to_string_lossy().to_string();
        let (a, b) = (tmp.path().join(format!("{name}-a")), tmp.path().join(format!("{name}-b")));
        gearlab::run(&spec, Some(&a)).unwrap();
        gearlab::run(&spec, Some(&b)).unwrap();
        let (ra, rb) = (std::fs::read(a.join("results.json")).unwrap(), std::fs::read(b.join("results.json")).unwrap());
        assert!(ra == rb, "{name}: results.json differs between two runs");
    }
}

#[test]
fn user_strings_are_escaped_in_html_and_svg() {
    let tmp = tempfile::tempdir().unwrap();
    let evil = r#"<script>alert("x")</script> & ]]> 'q'"#;
    let text = std::fs::read_to_string("specs/pca-carrier-planet.yaml").unwrap();
    let text = text
        .replacen(
            "title: PCA of carrier and planet accelerations at 103 rpm (simulated, section 6.5)",
            &format!("title: '{}'", evil.replace('\'', "''")),
            1,
        )
        .replace("carrier_radial", "c<script>r</script>");
    let spec = tmp.path().join("evil.yaml");
    std::fs::write(&spec, text).unwrap();
    let out = tmp.path().join("out");
    gearlab::run(&spec, Some(&out)).unwrap();
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    // The report's own datatip script, byte for byte, is the one script allowed.
    let own = format!("<script>\n{}\n</script>", include_str!("../templates/datatip.js"));
    assert!(html.contains(&own), "the datatip script is missing or altered");
    assert!(!html.replacen(&own, "", 1).contains("<script"), "an unescaped <script> reached the report");
    assert!(html.contains("&lt;script&gt;alert("), "the title is not shown as text");
    for d in std::fs::read_dir(out.join("figures")).unwrap() {
        for e in std::fs::read_dir(d.unwrap().path()).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "svg") {
                let svg = std::fs::read_to_string(p).unwrap();
                assert!(!svg.contains("<script"), "an unescaped <script> reached an SVG");
            }
        }
    }
}

#[test]
fn a_killed_run_leaves_the_previous_report_intact_and_the_spec_untouched() {
    let tmp = tempfile::tempdir().unwrap();
    // A long run: a fine Campbell sweep of six planets.
    let text = std::fs::read_to_string("specs/campbell-four-planet.yaml")
        .unwrap()
        .replace("planets: 4", "planets: 6")
        .replace("points: 201}", "points: 20001}")
        .replace("    max_step_rpm: 50\n", "");
    let spec = tmp.path().join("long.yaml");
    std::fs::write(&spec, &text).unwrap();
    let out = tmp.path().join("report");
    // A previous good report.
    std::fs::create_dir_all(&out).unwrap();
    std::fs::write(out.join("index.html"), "previous good report").unwrap();
    std::fs::write(out.join(gearlab::report::MARKER), "").unwrap();
    let before = std::fs::read(&spec).unwrap();
    let mut child = std::process::Command::new(env!("CARGO_BIN_EXE_gearlab"))
        .args(["run", spec.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"])
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(300));
    let finished = child.try_wait().unwrap().is_some();
    child.kill().ok();
    child.wait().unwrap();
    let now = std::fs::read_to_string(out.join("index.html")).unwrap();
    if !finished {
        assert_eq!(now, "previous good report", "a killed run touched the previous report");
    }
    assert!(now == "previous good report" || now.contains("<!DOCTYPE html>"), "half-written report");
    assert_eq!(std::fs::read(&spec).unwrap(), before, "the spec was written to");
}

/// A deterministic pseudo-random generator for the mutation fuzz.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        self.0 >> 33
    }
}

#[test]
fn mutated_specs_never_panic() {
    // Bounded fuzz (run longer by raising GEARLAB_FUZZ_CASES): byte deletions, duplications and
    // replacements of the shipped specs; parsing and checking must return Ok or an error, never panic.
    let cases: usize = std::env::var("GEARLAB_FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(300);
    let tmp = tempfile::tempdir().unwrap();
    let specs = gearlab::specs_in(Path::new("specs")).unwrap();
    let alphabet = b" :-[]{},.0123456789e\n#'\"xyzk\t\\";
    let mut rng = Rng(42);
    for case in 0..cases {
        let src = std::fs::read(&specs[case % specs.len()]).unwrap();
        let mut b = src.clone();
        for _ in 0..1 + rng.next() % 4 {
            if b.is_empty() {
                break;
            }
            let at = (rng.next() as usize) % b.len();
            match rng.next() % 3 {
                0 => {
                    b.remove(at);
                }
                1 => {
                    let len = (1 + rng.next() as usize % 20).min(b.len() - at);
                    let chunk: Vec<u8> = b[at..at + len].to_vec();
                    b.splice(at..at, chunk);
                }
                _ => b[at] = alphabet[rng.next() as usize % alphabet.len()],
            }
        }
        let p = tmp.path().join("f.yaml");
        std::fs::write(&p, &b).unwrap();
        // Data files are resolved relative to the spec: keep the fuzzed spec beside copies of them.
        let result = std::panic::catch_unwind(|| gearlab::plan(&p).map(|_| ()));
        assert!(result.is_ok(), "case {case}: the parser panicked on:\n{}", String::from_utf8_lossy(&b));
    }
}

#[test]
fn random_bytes_as_csv_never_panic() {
    let tmp = tempfile::tempdir().unwrap();
    let mut rng = Rng(7);
    let chans = vec![("a".to_string(), "2".to_string())];
    for case in 0..200 {
        let len = (rng.next() % 400) as usize;
        let mut b: Vec<u8> = (0..len).map(|_| b"0123456789.,;- e\nt,a\r"[rng.next() as usize % 21]).collect();
        if case % 5 == 0 {
            b.extend((0..20).map(|_| rng.next() as u8));
        }
        let p = tmp.path().join("r.csv");
        std::fs::write(&p, &b).unwrap();
        let spec = gearlab::recording::ReadSpec {
            format: None,
            time_column: Some("1"),
            sample_rate_hz: None,
            channels: &chans,
            resample_hz: Some(100.0),
            max_rows: 1000,
            max_bytes: 1 << 20,
            max_flops: 3e12,
            dialect: Default::default(),
        };
        let r = std::panic::catch_unwind(|| gearlab::recording::load("r", &p, &spec, Default::default()).map(|_| ()));
        assert!(r.is_ok(), "case {case}: the CSV reader panicked on {:?}", String::from_utf8_lossy(&b));
    }
}

#[test]
fn a_numerical_failure_is_reported_and_the_other_analyses_still_run() {
    // The undamped gear's dynamic stiffness is singular at 0 Hz (the rigid-body mode): the receptance fails,
    // the report says why, the modal analysis still runs, and the exit code is 1.
    let tmp = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("specs/lin-parker-two-planet.yaml").unwrap();
    let text = text.split("analyses:").next().unwrap().to_string()
        + "analyses:\n  - {id: h, kind: frf, frame: fixed, frequency_hz: [0, 100], points: [{body: sun, dir: u}]}\n  - {id: modes, kind: modal}\n";
    let spec = tmp.path().join("fail.yaml");
    std::fs::write(&spec, text).unwrap();
    let out = tmp.path().join("out");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_gearlab"))
        .args(["run", spec.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert!(
        stderr.lines().any(|l| l.starts_with("  FAILED  h ") && l.contains(" frf ") && l.contains("singular at 0")),
        "{stderr}"
    );
    let results: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("results.json")).unwrap()).unwrap();
    assert!(results["analyses"][0]["error"].as_str().unwrap().contains("rigid-body"));
    // The kind of failure, for callers that tell them apart (the Python package's SingularError).
    assert_eq!(results["analyses"][0]["failure"], "singular");
    assert_eq!(results["analyses"][1]["modes"].as_array().unwrap().len(), 15);
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(html.contains("This analysis failed"));
}

#[test]
fn damaged_instrument_files_never_panic_abort_or_hang_under_2_gib() {
    // The fuzz below, in a process of its own under a 2 GiB address-space limit and a time limit, so an
    // allocation before a size check (an abort) or a hang fails the test instead of passing unseen.
    let exe = std::env::current_exe().unwrap();
    let o = std::process::Command::new("sh")
        .arg("-c")
        .arg(format!(
            "ulimit -v 2097152; exec timeout 900 '{}' --ignored --exact damaged_instrument_files_never_panic --nocapture",
            exe.display()
        ))
        .output()
        .unwrap();
    let out = format!("{}{}", String::from_utf8_lossy(&o.stdout), String::from_utf8_lossy(&o.stderr));
    assert!(o.status.success(), "exit {:?} (124: a hang, 134: an abort):\n{out}", o.status.code());
    assert!(out.contains("1 passed"), "the fuzz did not run:\n{out}");
}

#[test]
#[ignore = "run by damaged_instrument_files_never_panic_abort_or_hang_under_2_gib, under an address-space limit"]
fn damaged_instrument_files_never_panic() {
    // Bounded fuzz over every reader of a binary or fixed-width format (MAT v5 and v7.3/HDF5, TDMS, CWA,
    // UFF 58b and 58/55 ASCII): random byte replacements, deletions, duplicated runs, truncations and huge
    // declared sizes (a 4- or 8-byte field set to 2^31 − 1, 2^32 − 1, 2^63 or 2^64 − 1, in either byte
    // order) of the independent writers' fixtures, read with a small and with the default budget; reading
    // must return a recording or an error, never panic. Run longer with GEARLAB_FUZZ_CASES.
    let cases: usize = std::env::var("GEARLAB_FUZZ_CASES").ok().and_then(|v| v.parse().ok()).unwrap_or(600);
    let tmp = tempfile::tempdir().unwrap();
    let files: [(&str, Option<&str>, &str); 7] = [
        ("scipy-v5-compressed.mat", Some("t"), "acc_x"),
        ("scipy-v5.mat", Some("t"), "both:2"),
        ("hdf5storage-v73.mat", Some("t"), "acc_x"),
        ("nptdms.tdms", None, "rig/acc_x"),
        ("ax3-packed.cwa", None, "x"),
        ("pyuff-58b.uff", None, "carrier_radial"),
        ("pyuff-time.uff", None, "carrier_radial"),
    ];
    let budgets = std::cell::Cell::new((1usize << 16, 1u64 << 22));
    let load = |p: &Path, time: Option<&str>, chan: &str| {
        let chans = vec![("a".to_string(), chan.to_string())];
        let (max_rows, max_bytes) = budgets.get();
        let spec = gearlab::recording::ReadSpec {
            format: None,
            time_column: time,
            sample_rate_hz: None,
            channels: &chans,
            resample_hz: None,
            max_rows,
            max_bytes,
            max_flops: 3e12,
            dialect: Default::default(),
        };
        gearlab::recording::load("r", p, &spec, Default::default()).map(|_| ())
    };
    // Undamaged, each selection reads (so the fuzz reaches the readers' insides).
    for (name, time, chan) in files {
        let p = Path::new("tests/fixtures").join(name);
        assert!(load(&p, time, chan).is_ok(), "{name}: {:?}", load(&p, time, chan));
    }
    let mut rng = Rng(2026);
    for case in 0..cases {
        let (name, time, chan) = files[case % files.len()];
        // Every other case with the default budget of a spec (1 GiB of memory for one channel: 20 M
        // samples), the rest with a small one.
        budgets.set(if case.is_multiple_of(2) { (1 << 16, 1 << 22) } else { (20_000_000, 2 << 30) });
        let mut b = std::fs::read(Path::new("tests/fixtures").join(name)).unwrap();
        match rng.next() % 5 {
            4 => {
                // A declared size made huge: a 4- or 8-byte field, either byte order.
                let huge: [u64; 4] = [0x7FFF_FFFF, 0xFFFF_FFFF, 1 << 63, u64::MAX];
                let v = huge[rng.next() as usize % 4];
                let wide = rng.next().is_multiple_of(2);
                let bytes: Vec<u8> = match (wide, rng.next().is_multiple_of(2)) {
                    (true, true) => v.to_le_bytes().to_vec(),
                    (true, false) => v.to_be_bytes().to_vec(),
                    (false, true) => (v as u32).to_le_bytes().to_vec(),
                    (false, false) => (v as u32).to_be_bytes().to_vec(),
                };
                let at = rng.next() as usize % b.len().saturating_sub(bytes.len()).max(1);
                let end = (at + bytes.len()).min(b.len());
                b[at..end].copy_from_slice(&bytes[..end - at]);
            }
            0 => b.truncate(rng.next() as usize % b.len()),
            1 => {
                for _ in 0..1 + rng.next() % 8 {
                    let at = rng.next() as usize % b.len();
                    b[at] = rng.next() as u8;
                }
            }
            2 => {
                let at = rng.next() as usize % b.len();
                let len = (1 + rng.next() as usize % 64).min(b.len() - at);
                b.drain(at..at + len);
            }
            _ => {
                let at = rng.next() as usize % b.len();
                let len = (1 + rng.next() as usize % 64).min(b.len() - at);
                let run: Vec<u8> = b[at..at + len].to_vec();
                b.splice(at..at, run);
            }
        }
        let p = tmp.path().join(name);
        std::fs::write(&p, &b).unwrap();
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| load(&p, time, chan)));
        assert!(r.is_ok(), "case {case}: the reader of {name} panicked on a damaged copy");
    }
}
