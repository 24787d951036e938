//! Nothing lost, nothing runs away (issue "Nothing lost"): `--out` never deletes or replaces what gearlab did
//! not write; killed runs are cleaned up or restored; pipes, FIFOs and devices never hang or panic; CSV cells
//! never carry a formula; gallery links never carry a scheme; no catalogue spec aborts under a 2 GiB
//! address-space limit.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn gearlab(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_gearlab")).args(args).output().unwrap()
}

fn err(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

/// A user's project: a spec, data and notes.
fn project(dir: &Path) -> PathBuf {
    let p = dir.join("project");
    std::fs::create_dir_all(p.join("data")).unwrap();
    std::fs::copy("specs/lin-parker-1999.yaml", p.join("spec.yaml")).unwrap();
    std::fs::write(p.join("data/a.csv"), "t,a\n0,1\n1,2\n").unwrap();
    std::fs::write(p.join("notes.md"), "my notes").unwrap();
    p
}

fn intact(p: &Path) {
    assert!(p.join("spec.yaml").is_file(), "the spec was lost");
    assert_eq!(std::fs::read_to_string(p.join("data/a.csv")).unwrap(), "t,a\n0,1\n1,2\n", "data lost");
    assert_eq!(std::fs::read_to_string(p.join("notes.md")).unwrap(), "my notes", "notes lost");
}

#[test]
fn out_never_replaces_a_folder_or_file_gearlab_did_not_write() {
    let t = tempfile::tempdir().unwrap();
    let p = project(t.path());
    let spec = p.join("spec.yaml");
    let s = spec.to_str().unwrap();
    // The project folder itself, the folder the command runs in, an ancestor of the spec.
    for out in [p.clone(), t.path().to_path_buf(), p.join("data")] {
        let o = gearlab(&["run", s, "--out", out.to_str().unwrap(), "-q"]);
        assert_eq!(o.status.code(), Some(2), "{}: {}", out.display(), err(&o));
        assert!(err(&o).contains("nothing was written"), "{}", err(&o));
        intact(&p);
    }
    let o = Command::new(env!("CARGO_BIN_EXE_gearlab"))
        .current_dir(&p)
        .args(["run", "spec.yaml", "--out", "."])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", err(&o));
    intact(&p);
    // A regular file.
    let file = t.path().join("existing.txt");
    std::fs::write(&file, "keep me").unwrap();
    let o = gearlab(&["run", s, "--out", file.to_str().unwrap(), "-q"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(err(&o).contains("is a file"), "{}", err(&o));
    assert_eq!(std::fs::read_to_string(&file).unwrap(), "keep me");
    assert!(std::fs::read_dir(t.path()).unwrap().all(|e| !e.unwrap().file_name().to_string_lossy().contains(".old-")));
    // A link to the project.
    let link = t.path().join("link");
    std::os::unix::fs::symlink(&p, &link).unwrap();
    let o = gearlab(&["run", s, "--out", link.to_str().unwrap(), "-q"]);
    assert_eq!(o.status.code(), Some(2), "{}", err(&o));
    intact(&p);
    // A report folder gearlab wrote, which now holds the spec: replacing it would lose the spec.
    let r = t.path().join("r");
    assert!(gearlab(&["run", s, "--out", r.to_str().unwrap(), "-q"]).status.success());
    std::fs::copy(&spec, r.join("spec.yaml")).unwrap();
    let o = gearlab(&["run", r.join("spec.yaml").to_str().unwrap(), "--out", r.to_str().unwrap(), "-q"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(err(&o).contains("an input of this command"), "{}", err(&o));
    assert!(r.join("spec.yaml").is_file());
    // A data file of the spec inside the output folder: the recording's folder is refused as well.
    let d = t.path().join("sig");
    std::fs::create_dir_all(d.join("data")).unwrap();
    std::fs::write(d.join("data/.gearlab-report"), "").unwrap();
    let mut csv = String::from("t,a\n");
    for i in 0..2000 {
        csv.push_str(&format!("{},{}\n", i as f64 / 100.0, (i as f64 * 0.3).sin()));
    }
    std::fs::write(d.join("data/r.csv"), &csv).unwrap();
    std::fs::write(
        d.join("s.yaml"),
        "title: s\nrecordings:\n  - {id: r, file: data/r.csv, time_column: t, channels: {a: a}}\nanalyses:\n  - {id: p, kind: spectra, recordings: [r], resolution_hz: 1}\n",
    )
    .unwrap();
    let o = gearlab(&["run", d.join("s.yaml").to_str().unwrap(), "--out", d.join("data").to_str().unwrap(), "-q"]);
    assert_eq!(o.status.code(), Some(2), "{}", err(&o));
    assert_eq!(std::fs::read_to_string(d.join("data/r.csv")).unwrap(), csv);
}

#[test]
fn a_report_folder_is_replaced_and_killed_runs_are_cleaned_or_restored() {
    let t = tempfile::tempdir().unwrap();
    let p = project(t.path());
    let s = p.join("spec.yaml");
    let out = t.path().join("rep");
    // An empty folder may receive a report; the report carries the marker; a rerun replaces it.
    std::fs::create_dir(&out).unwrap();
    assert!(gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]).status.success());
    assert!(out.join(gearlab::report::MARKER).is_file());
    std::fs::write(out.join("stale.txt"), "from an older report").unwrap();
    assert!(gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]).status.success());
    assert!(!out.join("stale.txt").exists(), "the previous report was not replaced");
    // What a SIGKILLed run leaves (a process id that no longer runs): an unfinished `.tmp-PID` and a report
    // moved aside (`.old-PID`) are cleaned; a user's folder of the same pattern without the marker stays.
    let dead = 4_000_000_000u32; // above any pid_max
    let tmp = t.path().join(format!(".rep.tmp-{dead}"));
    std::fs::create_dir(&tmp).unwrap();
    std::fs::write(tmp.join(gearlab::report::MARKER), "").unwrap();
    let old = t.path().join(format!(".rep.old-{}", dead - 1));
    std::fs::create_dir(&old).unwrap();
    std::fs::write(old.join(gearlab::report::MARKER), "").unwrap();
    let mine = t.path().join(format!(".rep.tmp-{}", dead - 2));
    std::fs::create_dir(&mine).unwrap();
    std::fs::write(mine.join("keep.txt"), "user data").unwrap();
    assert!(gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]).status.success());
    assert!(!tmp.exists() && !old.exists(), "leftovers of killed runs were not cleaned");
    assert!(mine.join("keep.txt").exists(), "a folder gearlab did not write was removed");
    // A kill between the two renames (no report at --out, the old one aside): the next run restores it
    // before it starts, so a report is there at every instant.
    let aside = t.path().join(format!(".rep.old-{}", dead - 3));
    std::fs::rename(&out, &aside).unwrap();
    let bad = t.path().join("bad.yaml");
    std::fs::write(&bad, "title: x\n").unwrap();
    let _ = gearlab(&["run", bad.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    let o = gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "{}", err(&o));
    assert!(out.join("index.html").is_file() && !aside.exists());
}

#[test]
fn fifos_devices_and_folders_are_refused_at_once() {
    let t = tempfile::tempdir().unwrap();
    let fifo = t.path().join("pipe.csv");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    let spec = t.path().join("s.yaml");
    std::fs::write(
        &spec,
        "title: s\nrecordings:\n  - {id: r, file: pipe.csv, time_column: t, channels: {a: a}}\nanalyses:\n  - {id: p, kind: spectra, recordings: [r], resolution_hz: 1}\n",
    )
    .unwrap();
    let start = std::time::Instant::now();
    let o = gearlab(&["validate", spec.to_str().unwrap()]);
    assert!(start.elapsed() < std::time::Duration::from_secs(1), "a FIFO took {:?}", start.elapsed());
    assert_eq!(o.status.code(), Some(2));
    assert!(err(&o).contains("not a regular file") && err(&o).contains("recordings[0].file"), "{}", err(&o));
    // The spec itself as a FIFO, a device or a folder.
    for s in [fifo.to_str().unwrap(), "/dev/zero", t.path().to_str().unwrap()] {
        let start = std::time::Instant::now();
        let o = gearlab(&["validate", s]);
        assert!(start.elapsed() < std::time::Duration::from_secs(1), "{s} took {:?}", start.elapsed());
        assert_eq!(o.status.code(), Some(2), "{s}: {}", err(&o));
        assert!(err(&o).contains("not a regular file"), "{s}: {}", err(&o));
    }
    // An FRF file that is a link out of the spec's folder is refused like a recording's, and its
    // content is never shown.
    let d = t.path().join("p");
    std::fs::create_dir_all(d.join("data")).unwrap();
    std::os::unix::fs::symlink("/etc/passwd", d.join("data/link.csv")).unwrap();
    std::fs::write(
        d.join("b.yaml"),
        "title: b\nanalyses:\n  - id: b\n    kind: bearing_stiffness\n    frf: {file: data/link.csv, frequency: f, real: re, imag: im}\n    stiffness_band_hz: [1, 10]\n    mass_band_hz: [100, 200]\n",
    )
    .unwrap();
    let o = gearlab(&["validate", d.join("b.yaml").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", err(&o));
    assert!(err(&o).contains("lies outside the spec's folder"), "{}", err(&o));
    assert!(!err(&o).contains("root:"), "the linked file's content was printed");
}

#[test]
fn a_bom_is_stripped_and_a_zero_rate_wav_is_refused() {
    let t = tempfile::tempdir().unwrap();
    let mut csv = String::from("\u{feff}t,a\n");
    for i in 0..4000 {
        csv.push_str(&format!("{},{}\n", i as f64 / 1000.0, (i as f64 * 0.7).sin()));
    }
    std::fs::write(t.path().join("bom.csv"), csv).unwrap();
    let spec = t.path().join("s.yaml");
    std::fs::write(
        &spec,
        "title: s\nrecordings:\n  - {id: r, file: bom.csv, time_column: t, channels: {a: a}}\nanalyses:\n  - {id: p, kind: spectra, recordings: [r], resolution_hz: 1}\n",
    )
    .unwrap();
    let o = gearlab(&["validate", spec.to_str().unwrap()]);
    assert!(o.status.success(), "a BOM broke the header: {}", err(&o));
    // A WAV header declaring 0 Hz (bytes 24..28 of a canonical header hold the rate).
    let wav = t.path().join("zero.wav");
    let mut w = hound::WavWriter::create(
        &wav,
        hound::WavSpec { channels: 1, sample_rate: 1600, bits_per_sample: 16, sample_format: hound::SampleFormat::Int },
    )
    .unwrap();
    for i in 0..100 {
        w.write_sample(i as i16).unwrap();
    }
    w.finalize().unwrap();
    let mut b = std::fs::read(&wav).unwrap();
    b[24..28].copy_from_slice(&0u32.to_le_bytes());
    std::fs::write(&wav, b).unwrap();
    std::fs::write(
        &spec,
        "title: s\nrecordings:\n  - {id: r, file: zero.wav, channels: {a: 1}}\nanalyses:\n  - {id: p, kind: spectra, recordings: [r], resolution_hz: 1}\n",
    )
    .unwrap();
    let o = gearlab(&["validate", spec.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", err(&o));
    assert!(err(&o).contains("sample rate of 0 Hz") || err(&o).contains("cannot read the WAV"), "{}", err(&o));
    // A float WAV holding NaN.
    let nan = t.path().join("nan.wav");
    let mut w = hound::WavWriter::create(
        &nan,
        hound::WavSpec {
            channels: 1,
            sample_rate: 1600,
            bits_per_sample: 32,
            sample_format: hound::SampleFormat::Float,
        },
    )
    .unwrap();
    for i in 0..100 {
        w.write_sample(if i == 50 { f32::NAN } else { i as f32 }).unwrap();
    }
    w.finalize().unwrap();
    std::fs::write(
        &spec,
        "title: s\nrecordings:\n  - {id: r, file: nan.wav, channels: {a: 1}}\nanalyses:\n  - {id: p, kind: spectra, recordings: [r], resolution_hz: 100}\n",
    )
    .unwrap();
    let o = gearlab(&["validate", spec.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", err(&o));
    assert!(err(&o).contains("not a finite number"), "{}", err(&o));
}

#[test]
fn closed_pipes_end_quietly_and_a_full_stdout_is_exit_3() {
    for args in [&["schema"][..], &["run", "specs/lin-parker-1999.yaml", "--json", "--out"][..]] {
        let t = tempfile::tempdir().unwrap();
        let mut a: Vec<String> = args.iter().map(|s| s.to_string()).collect();
        if a.last().is_some_and(|s| s == "--out") {
            a.push(t.path().join("o").to_string_lossy().to_string());
        }
        // `| head -c 10`: the reader goes away after a few bytes.
        let mut child = Command::new(env!("CARGO_BIN_EXE_gearlab"))
            .args(&a)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap();
        {
            use std::io::Read;
            let mut out = child.stdout.take().unwrap();
            let mut ten = [0u8; 10];
            out.read_exact(&mut ten).unwrap();
        }
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(0), "{a:?}: {}", err(&o));
        assert!(!err(&o).contains("panicked"), "{a:?}: {}", err(&o));
    }
    let full = std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_gearlab")).arg("schema").stdout(full).output().unwrap();
    assert_eq!(o.status.code(), Some(3), "{}", err(&o));
    assert!(err(&o).contains("cannot write to standard output") && !err(&o).contains("panicked"), "{}", err(&o));
}

#[test]
fn csv_cells_never_carry_a_formula_and_gallery_links_never_carry_a_scheme() {
    assert_eq!(gearlab::num::csv_cell("=cmd|' /C calc'!A0"), "'=cmd|' /C calc'!A0");
    assert_eq!(gearlab::num::csv_cell("@SUM(A1)"), "'@SUM(A1)");
    assert_eq!(gearlab::num::csv_cell("=HYPERLINK(\"x\")"), "\"'=HYPERLINK(\"\"x\"\")\"");
    assert_eq!(gearlab::num::csv_cell("+1"), "+1");
    assert_eq!(gearlab::num::csv_cell("-2.5e-3"), "-2.5e-3");
    assert_eq!(gearlab::num::csv_cell("-x"), "'-x");
    assert_eq!(gearlab::num::csv_cell("\tx"), "'\tx");
    // Through a whole report: an analysis id and a channel name that are formulas.
    let t = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("specs/pca-carrier-planet.yaml")
        .unwrap()
        .replace("carrier_radial", "'=HYPERLINK(\"http://x\")'")
        .replace("id: psd", "id: '=cmd|'' /C calc''!A0'");
    let spec = t.path().join("inj.yaml");
    std::fs::write(&spec, text).unwrap();
    let out = t.path().join("out");
    let o = gearlab(&["run", spec.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q", "--no-fail"]);
    assert!(o.status.code() == Some(0) || o.status.code() == Some(1), "{}", err(&o));
    let mut seen = 0;
    let tables: Vec<PathBuf> = std::fs::read_dir(out.join("tables"))
        .unwrap()
        .flat_map(|d| std::fs::read_dir(d.unwrap().path()).unwrap().map(|e| e.unwrap().path()))
        .collect();
    for path in tables {
        let text = std::fs::read_to_string(path).unwrap();
        for line in text.lines() {
            for cell in line.split(',') {
                let c = cell.trim_start_matches('"');
                assert!(
                    !(c.starts_with(['=', '@']) || c.starts_with('+') && c.parse::<f64>().is_err()),
                    "formula cell {cell:?}"
                );
                seen += usize::from(c.starts_with("'="));
            }
        }
    }
    assert!(seen > 0, "the injected names did not reach a table");
    // The gallery: a spec named like a URL scheme gets a relative, percent-encoded link.
    let specs = t.path().join("specs");
    std::fs::create_dir(&specs).unwrap();
    std::fs::copy("specs/lin-parker-1999.yaml", specs.join("javascript:alert(document.domain).yaml")).unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_gearlab"))
        .current_dir(t.path())
        .args(["publish", "specs", "-q"])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", err(&o));
    // minijinja escapes `/` as `&#x2f;` in attributes; browsers decode it.
    let gallery = std::fs::read_to_string(t.path().join("reports/index.html")).unwrap().replace("&#x2f;", "/");
    for href in gallery.split("href=\"").skip(1).map(|h| h.split('"').next().unwrap()) {
        assert!(!href.contains(':'), "a link with a scheme in the gallery: {href}");
    }
    assert!(gallery.contains("href=\"./javascript%3Aalert%28document.domain%29/index.html\""), "{gallery}");
    // A user's own reports/index.html is never overwritten by the gallery.
    std::fs::write(t.path().join("reports/index.html"), "<html>mine</html>").unwrap();
    let o = Command::new(env!("CARGO_BIN_EXE_gearlab"))
        .current_dir(t.path())
        .args(["publish", "specs", "-q"])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2), "{}", err(&o));
    assert_eq!(std::fs::read_to_string(t.path().join("reports/index.html")).unwrap(), "<html>mine</html>");
}

#[test]
fn a_starter_spec_name_with_a_line_break_is_refused() {
    let t = tempfile::tempdir().unwrap();
    let name = t.path().join("x\ntitle: y");
    let o = gearlab(&["new", name.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2), "{}", err(&o));
    assert!(std::fs::read_dir(t.path()).unwrap().next().is_none(), "a file was written");
}

#[test]
fn no_catalogue_spec_aborts_under_a_2_gib_address_space() {
    let mut specs: Vec<PathBuf> = std::fs::read_dir("tests/bad_inputs")
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "yaml"))
        .collect();
    specs.sort();
    let bin = env!("CARGO_BIN_EXE_gearlab");
    for s in specs {
        let o = Command::new("sh")
            .arg("-c")
            .arg(format!("ulimit -v 2097152; exec '{bin}' validate '{}'", s.display()))
            .output()
            .unwrap();
        assert_eq!(o.status.code(), Some(2), "{}: {}", s.display(), err(&o));
        assert!(
            !err(&o).contains("panicked") && !err(&o).contains("memory allocation"),
            "{}: {}",
            s.display(),
            err(&o)
        );
    }
}

#[test]
fn huge_sparse_files_and_endless_lines_are_refused_without_reading_them() {
    let t = tempfile::tempdir().unwrap();
    // A 5 GB sparse file: refused by its size at once (nothing is read).
    let big = t.path().join("big.csv");
    std::fs::File::create(&big).unwrap().set_len(5_000_000_000).unwrap();
    // One 2 MiB line: refused at the line limit, not buffered whole.
    let long = t.path().join("long.csv");
    std::fs::write(&long, format!("t,a\n0,{}\n", "1".repeat(2 << 20))).unwrap();
    for (file, want) in
        [("big.csv", "larger than the 2048 MiB allowed"), ("long.csv", "the line is longer than 1024 kiB")]
    {
        let spec = t.path().join("s.yaml");
        std::fs::write(
            &spec,
            format!("title: s\nrecordings:\n  - {{id: r, file: {file}, time_column: t, channels: {{a: a}}}}\nanalyses:\n  - {{id: p, kind: spectra, recordings: [r], resolution_hz: 1}}\n"),
        )
        .unwrap();
        let start = std::time::Instant::now();
        let o = Command::new("sh")
            .arg("-c")
            .arg(format!("ulimit -v 2097152; exec '{}' validate '{}'", env!("CARGO_BIN_EXE_gearlab"), spec.display()))
            .output()
            .unwrap();
        assert!(start.elapsed() < std::time::Duration::from_secs(5), "{file} took {:?}", start.elapsed());
        assert_eq!(o.status.code(), Some(2), "{file}: {}", err(&o));
        assert!(err(&o).contains(want), "{file}: {}", err(&o));
    }
}

#[test]
fn a_silent_channel_has_no_mesh_peak_rather_than_one_at_minus_3000_db() {
    let t = tempfile::tempdir().unwrap();
    let mut csv = String::from("t,a\n");
    for i in 0..8000 {
        csv.push_str(&format!("{},0\n", i as f64 / 1600.0));
    }
    std::fs::write(t.path().join("zero.csv"), csv).unwrap();
    let rig = std::fs::read_to_string("specs/test-rig-forced.yaml").unwrap();
    let gear = &rig[rig.find("gear:").unwrap()..rig.find("analyses:").unwrap()];
    let spec = t.path().join("s.yaml");
    std::fs::write(
        &spec,
        format!("title: s\n{gear}recordings:\n  - {{id: r, file: zero.csv, time_column: t, channels: {{a: a}}, condition: {{carrier_rpm: 100}}}}\nanalyses:\n  - {{id: p, kind: spectra, recordings: [r], resolution_hz: 1}}\n"),
    )
    .unwrap();
    let out = t.path().join("o");
    let o = gearlab(&["run", spec.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert!(o.status.success(), "{}", err(&o));
    let r = std::fs::read_to_string(out.join("results.json")).unwrap();
    assert!(!r.contains("-3000") && !r.contains("-2999"), "a −3000 dB level reached results.json");
    let html = std::fs::read_to_string(out.join("index.html")).unwrap();
    assert!(!html.contains("-3000") && !html.contains("−3000"));
    assert!(r.contains("the PSD is zero near the mesh frequency"), "the silent channel is not explained");
}

#[test]
fn a_report_written_before_the_marker_is_replaced_but_not_with_user_files_in_it() {
    let t = tempfile::tempdir().unwrap();
    let p = project(t.path());
    let s = p.join("spec.yaml");
    let out = t.path().join("old");
    assert!(gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]).status.success());
    // What gearlab wrote before the marker existed: its index.html and results.json, and flat
    // `tables/table-N.csv`, `figures/figure-N-M.svg`, `recordings/accelerations.csv`, `study/samples.csv`.
    let legacy = |out: &Path| {
        let keep = ["index.html", "results.json"];
        for e in std::fs::read_dir(out).unwrap() {
            let e = e.unwrap();
            if !keep.contains(&e.file_name().to_str().unwrap()) {
                let p = e.path();
                if p.is_dir() {
                    std::fs::remove_dir_all(p).unwrap()
                } else {
                    std::fs::remove_file(p).unwrap()
                }
            }
        }
        for (f, text) in [
            ("tables/table-1.csv", "a\n1\n"),
            ("figures/figure-1-1.svg", "<svg/>"),
            ("recordings/accelerations.csv", "t,a\n"),
            ("study/samples.csv", "a\n"),
        ] {
            std::fs::create_dir_all(out.join(f).parent().unwrap()).unwrap();
            std::fs::write(out.join(f), text).unwrap();
        }
    };
    legacy(&out);
    assert!(gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]).status.success());
    assert!(out.join(gearlab::report::MARKER).is_file() && !out.join("tables/table-1.csv").exists());
    // The same with a file of the user's in it, at the top or deep inside gearlab's own folders: refused,
    // nothing touched (the whole tree is checked, not its top-level names).
    for mine in ["notes.md", "figures/my-annotated-plot.png", "tables/measurements-2019.csv", "tables/x/table-1.csv"] {
        legacy(&out);
        std::fs::create_dir_all(out.join(mine).parent().unwrap()).unwrap();
        std::fs::write(out.join(mine), "mine").unwrap();
        let o = gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
        assert_eq!(o.status.code(), Some(2), "{mine}: {}", err(&o));
        assert_eq!(std::fs::read_to_string(out.join(mine)).unwrap(), "mine", "{mine} was lost");
        assert!(out.join("tables/table-1.csv").is_file(), "{mine}: the old report was touched");
        std::fs::remove_file(out.join(mine)).unwrap();
    }
    // A folder in the current layout whose marker was removed is not an old report either.
    legacy(&out);
    assert!(gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]).status.success());
    std::fs::remove_file(out.join(gearlab::report::MARKER)).unwrap();
    let o = gearlab(&["run", s.to_str().unwrap(), "--out", out.to_str().unwrap(), "-q"]);
    assert_eq!(o.status.code(), Some(2), "{}", err(&o));
}

#[test]
fn the_budget_counts_the_coordinates_the_model_has() {
    // The budget sizes its estimates by Plant::dofs without building the model: it must be the model's n.
    let plan = gearlab::plan(Path::new("specs/lin-parker-1999.yaml")).unwrap();
    for planets in [2.0, 3.0, 6.0, 64.0] {
        for remove in [false, true] {
            let mut g = plan.gear().unwrap().clone();
            g.set("gear.planets", planets).unwrap();
            g.remove_ring = remove;
            let n = gearlab::model::build(&g).n();
            assert_eq!(gearlab::spec::Plant::Gear(g).dofs(), n, "{planets} planets, ring removed: {remove}");
        }
    }
}
