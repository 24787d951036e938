//! Nothing lost, nothing wrong, round 3 (issue 33): hostile and unlucky inputs to the readers, the writers
//! and the numerics. Each test names the cause it closes; every run of the binary is under a 2 GiB
//! address-space limit and a 60 s time limit, so an abort or a hang fails the test instead of the machine.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

/// The binary on `args` in `dir`, bounded in memory (2 GiB of address space) and time (60 s).
fn gearlab_in(dir: &Path, args: &[&str]) -> Output {
    let bin = env!("CARGO_BIN_EXE_gearlab");
    let quoted: Vec<String> = args.iter().map(|a| format!("'{}'", a.replace('\'', "'\\''"))).collect();
    Command::new("sh")
        .current_dir(dir)
        .arg("-c")
        .arg(format!("ulimit -v 2097152; exec timeout 60 '{bin}' {}", quoted.join(" ")))
        .output()
        .unwrap()
}

fn err(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).to_string()
}

/// Asserts a located refusal (exit 2) without a panic, an abort or a hang, whose message holds `want`.
fn refused(o: &Output, want: &str) {
    let e = err(o);
    assert_eq!(o.status.code(), Some(2), "exit {:?}: {e}", o.status.code());
    assert!(!e.contains("panicked") && !e.contains("memory allocation"), "{e}");
    assert!(e.contains(want), "the message does not say `{want}`:\n{e}");
}

/// The gear of the shipped test rig (its `gear:` block), for specs written here.
fn rig_gear() -> String {
    let rig = std::fs::read_to_string("specs/test-rig-forced.yaml").unwrap();
    rig[rig.find("gear:").unwrap()..rig.find("analyses:").unwrap()].to_string()
}

/// A spec in a fresh folder: (folder, spec path).
fn spec(body: &str) -> (tempfile::TempDir, PathBuf) {
    let t = tempfile::tempdir().unwrap();
    let p = t.path().join("s.yaml");
    std::fs::write(&p, body).unwrap();
    (t, p)
}

/// A spec reading `file` (in the spec's folder) as recording `r` with `channels`, and a PSD of it.
fn reading(file: &str, extra: &str, channels: &str) -> String {
    format!(
        "title: t\nrecordings:\n  - {{id: r, file: {file}, {extra}channels: {{{channels}}}}}\nanalyses:\n  - {{id: p, kind: spectra, recordings: [r], resolution_hz: 1}}\n"
    )
}

#[test]
fn a_written_recording_never_lands_outside_the_report_folder() {
    // Cause 1: ids name files only through one rule, checked at validate time with a located error.
    let gear = rig_gear();
    for (id, want) in [
        ("../../victim/keep", "`/` cannot be part of a file name"),
        ("..", "cannot start with `.`"),
        ("\"a\\0b\"", "invisible character U+0000"),
        ("\"a\\u202Eb\"", "invisible character U+202E"),
        ("CON", "device name"),
    ] {
        let (t, p) = spec(&format!(
            "title: t\n{gear}recordings:\n  - id: {id}\n    write: true\n    simulate: {{sample_rate_hz: 100, duration_s: 1, sources: [{{name: s, kind: sine, frequency_hz: 5, amplitude: 1}}], mixing: {{a: [1]}}}}\nanalyses:\n  - {{id: p, kind: spectra, recordings: [r], resolution_hz: 1}}\n"
        ));
        let o = gearlab_in(t.path(), &["validate", p.to_str().unwrap()]);
        refused(&o, want);
        assert!(err(&o).contains("`recordings[0].id`"), "not located: {}", err(&o));
        let victim = t.path().parent().unwrap().join("victim");
        assert!(!victim.exists(), "{} was created", victim.display());
        let o = gearlab_in(t.path(), &["run", p.to_str().unwrap(), "--out", "out"]);
        assert_eq!(o.status.code(), Some(2), "{}", err(&o));
        assert!(!t.path().join("out").exists(), "the run wrote a report despite the refused id");
    }
}

#[test]
fn the_report_folder_refuses_any_path_that_is_not_a_plain_name_inside_it() {
    // Cause 1, by construction: whatever reaches the writer, a path with `..`, a root or a hidden name
    // is refused before anything is written.
    let t = tempfile::tempdir().unwrap();
    for bad in ["../x.csv", "recordings/../../x.csv", "/tmp/x.csv", "recordings/.x"] {
        let r =
            gearlab::report::Rendered::files(vec![("index.html".into(), b"x".to_vec()), (bad.into(), b"y".to_vec())]);
        let out = t.path().join("o");
        let e = gearlab::report::write(&r, &out).unwrap_err().to_string();
        assert!(e.contains("not a plain name inside it"), "{bad}: {e}");
        assert!(!out.exists() && !t.path().join("x.csv").exists(), "{bad}: something was written");
    }
}

#[test]
fn section_anchors_are_unique_and_hidden_characters_never_reach_the_page() {
    // Cause 7: ids that slug alike get distinct anchors and links; NUL and bidi controls are refused in ids
    // and shown as code points in every other text of the page; CSV headers of simulated channels quoted.
    let gear = rig_gear();
    let ids = ["a b", "a-b", "a/b", "a.b", "é", "è", "ü"];
    let analyses: String = ids.iter().map(|id| format!("  - {{id: \"{id}\", kind: modal}}\n")).collect();
    let (t, p) = spec(&format!(
        "title: \"bidi \\u202E title\"\ndescription: \"nul \\0 here\"\n{gear}recordings:\n  - id: sim\n    write: true\n    simulate: {{sample_rate_hz: 100, duration_s: 1, sources: [{{name: s, kind: sine, frequency_hz: 5, amplitude: 1}}], mixing: {{\"=cmd|' /C calc'!A0,x\": [1]}}}}\nanalyses:\n{analyses}"
    ));
    let o = gearlab_in(t.path(), &["run", p.to_str().unwrap(), "--out", "out", "-q"]);
    assert!(o.status.success(), "{}", err(&o));
    let html = std::fs::read_to_string(t.path().join("out/index.html")).unwrap();
    assert!(!html.contains('\u{202E}') && !html.contains('\0'), "a hidden character reached index.html");
    assert!(html.contains("⟨U+202E⟩") && html.contains("⟨U+0000⟩"), "hidden characters are not shown");
    let anchors: Vec<&str> =
        html.match_indices("<section id=\"a-").map(|(i, _)| html[i + 13..].split('"').next().unwrap()).collect();
    assert_eq!(anchors.len(), ids.len());
    let unique: std::collections::BTreeSet<&&str> = anchors.iter().collect();
    assert_eq!(unique.len(), ids.len(), "duplicate section ids: {anchors:?}");
    for a in &anchors {
        assert!(html.contains(&format!("href=\"#{a}\"")), "no table-of-contents link to {a}");
    }
    let csv = std::fs::read_to_string(t.path().join("out/recordings/sim.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert_eq!(header, "t,\"'=cmd|' /C calc'!A0,x\"", "the channel name is not a safe CSV cell");
}

/// A UFF 58 time response (ASCII) of `n` samples of a 5 Hz sine at 100 Hz, with `unit` on the ordinate
/// and `extra` appended to the first data line.
fn uff(unit: &str, extra: &str) -> Vec<u8> {
    let mut b = Vec::new();
    let line = |b: &mut Vec<u8>, s: &str| {
        b.extend_from_slice(s.as_bytes());
        b.push(b'\n');
    };
    line(&mut b, "    -1");
    line(&mut b, "    58");
    for s in ["acc", "sine", "NONE", "NONE", "NONE"] {
        line(&mut b, s);
    }
    line(&mut b, "    1         0    1         0    carrier         1   1        sun         0   0");
    line(&mut b, "         4       200         1  0.00000e+00  1.00000e-02  0.00000e+00");
    line(&mut b, "        17    0    0    0 NONE                 s                   ");
    b.extend_from_slice(b"        12    1    0    0 NONE                 ");
    b.extend_from_slice(unit.as_bytes());
    b.push(b'\n');
    line(&mut b, "         0    0    1    0 NONE                 NONE                ");
    line(&mut b, "         0    0    0    0 NONE                 NONE                ");
    for k in 0..200 {
        let v = (std::f64::consts::TAU * 5.0 * k as f64 / 100.0).sin();
        b.extend_from_slice(format!("{v:20.11e}").as_bytes());
        if k == 0 {
            b.extend_from_slice(extra.as_bytes());
        }
        if k % 4 == 3 {
            b.push(b'\n');
        }
    }
    line(&mut b, "    -1");
    b
}

#[test]
fn uff_text_with_non_ascii_characters_is_read_or_refused_never_sliced() {
    // Cause 2: a `µ` or `é` in a data line is a located error; a Latin-1 `²` in a unit label reads
    // (what Windows test software writes), as UTF-8 `²` does.
    for extra in [" µ", "é", "ü3"] {
        let (t, p) = spec(&reading("x.uff", "", "a: acc"));
        std::fs::write(t.path().join("x.uff"), uff("m/s^2", extra)).unwrap();
        refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), "is not a number");
    }
    for unit in [&b"m/s\xb2"[..], "m/s²".as_bytes()] {
        let (t, p) = spec(&reading("x.uff", "", "a: acc"));
        let text = uff("UNIT", "");
        let at = text.windows(4).position(|w| w == b"UNIT").unwrap();
        let mut b = text[..at].to_vec();
        b.extend_from_slice(unit);
        b.extend_from_slice(&text[at + 4..]);
        std::fs::write(t.path().join("x.uff"), b).unwrap();
        let o = gearlab_in(t.path(), &["validate", p.to_str().unwrap()]);
        assert!(o.status.success(), "{unit:?}: {}", err(&o));
    }
}

#[test]
fn two_time_responses_of_one_name_are_refused_with_the_candidates() {
    // Cause 6: an ambiguous channel name never resolves silently to the first match.
    let (t, p) = spec(&reading("x.uff", "", "a: acc"));
    let mut b = uff("m/s^2", "");
    b.extend(uff("m/s^2", ""));
    std::fs::write(t.path().join("x.uff"), b).unwrap();
    refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), "a name 2 time responses of the file have");
}

/// A MAT level-5 header (128 bytes, little-endian).
fn mat_header() -> Vec<u8> {
    let mut h = b"MATLAB 5.0 MAT-file, written by a test".to_vec();
    h.resize(116, b' ');
    h.extend([0u8; 8]);
    h.extend([0x00, 0x01]);
    h.extend(b"IM");
    h
}

#[test]
fn mat_files_that_end_in_a_small_element_or_inflate_past_the_budget_are_refused() {
    // Cause 2: a small-element tag at the very end; cause 3: a 1 MB zlib stream that inflates to 1 GB
    // (refused at the budget while inflating, before it is held; the run stays under 2 GiB).
    let (t, p) = spec(&reading("x.mat", "time_column: t, ", "a: x"));
    let mut b = mat_header();
    b.extend(0x0004_0005u32.to_le_bytes());
    std::fs::write(t.path().join("x.mat"), &b).unwrap();
    refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), "the file ends inside");

    let mut z = flate2::write::ZlibEncoder::new(Vec::new(), flate2::Compression::best());
    // A matrix tag announcing 1 GB of doubles, then zeros.
    z.write_all(&14u32.to_le_bytes()).unwrap();
    z.write_all(&(1u32 << 30).to_le_bytes()).unwrap();
    let zeros = vec![0u8; 1 << 20];
    for _ in 0..1024 {
        z.write_all(&zeros).unwrap();
    }
    let stream = z.finish().unwrap();
    let mut b = mat_header();
    b.extend(15u32.to_le_bytes());
    b.extend((stream.len() as u32).to_le_bytes());
    b.extend(&stream);
    std::fs::write(t.path().join("x.mat"), &b).unwrap();
    for limits in ["", "limits: {memory_mib: 64}\n"] {
        std::fs::write(&p, format!("{limits}{}", reading("x.mat", "time_column: t, ", "a: x"))).unwrap();
        refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), "past the memory budget");
    }
}

/// One TDMS segment: lead-in with `toc`, `next` and `raw` offsets as given, then `meta` and `data`.
fn tdms_segment(toc: u32, next: Option<u64>, raw: Option<u64>, meta: &[u8], data: &[u8]) -> Vec<u8> {
    let mut b = b"TDSm".to_vec();
    b.extend(toc.to_le_bytes());
    b.extend(4713u32.to_le_bytes());
    b.extend(next.unwrap_or((meta.len() + data.len()) as u64).to_le_bytes());
    b.extend(raw.unwrap_or(meta.len() as u64).to_le_bytes());
    b.extend(meta);
    b.extend(data);
    b
}

/// TDMS metadata of `channels` double channels `/'g'/'cK'` with `values` values each in this segment.
fn tdms_meta(channels: usize, values: u64) -> Vec<u8> {
    let s = |m: &mut Vec<u8>, t: &str| {
        m.extend((t.len() as u32).to_le_bytes());
        m.extend(t.as_bytes());
    };
    let mut m = Vec::new();
    m.extend((channels as u32 + 1).to_le_bytes());
    s(&mut m, "/'g'");
    m.extend(0xFFFF_FFFFu32.to_le_bytes());
    m.extend(0u32.to_le_bytes());
    for k in 0..channels {
        s(&mut m, &format!("/'g'/'c{k}'"));
        m.extend(20u32.to_le_bytes());
        m.extend(10u32.to_le_bytes());
        m.extend(1u32.to_le_bytes());
        m.extend(values.to_le_bytes());
        m.extend(1u32.to_le_bytes());
        s(&mut m, "wf_increment");
        m.extend(10u32.to_le_bytes());
        m.extend(0.001f64.to_le_bytes());
    }
    m
}

const TOC: u32 = (1 << 1) | (1 << 2) | (1 << 3);

#[test]
fn tdms_offsets_that_wrap_and_files_of_many_channels_are_read_in_bounded_time() {
    // Cause 4: a raw-data offset of 2^63 in a segment that runs to the end (next = 2^64 − 1) is refused;
    // 150,000 channels are indexed in linear time (the run is bounded at 60 s by `gearlab_in`).
    let (t, p) = spec(&reading("x.tdms", "", "a: g/c0"));
    let b = tdms_segment(TOC, Some(u64::MAX), Some(1 << 63), &tdms_meta(1, 4), &[0u8; 32]);
    std::fs::write(t.path().join("x.tdms"), b).unwrap();
    refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), "the file is truncated");

    let n = 150_000;
    let data: Vec<u8> =
        (0..n).flat_map(|k| [(k as f64).to_le_bytes(), (k as f64 + 0.5).to_le_bytes()].concat()).collect();
    std::fs::write(t.path().join("x.tdms"), tdms_segment(TOC, None, None, &tdms_meta(n, 2), &data)).unwrap();
    let start = std::time::Instant::now();
    let o = gearlab_in(t.path(), &["validate", p.to_str().unwrap()]);
    // Two samples are too few for a spectrum: refused, but only after the whole file was read.
    assert_ne!(o.status.code(), Some(124), "hung");
    assert!(!err(&o).contains("panicked"), "{}", err(&o));
    assert!(start.elapsed().as_secs() < 30, "{} s for 150,000 channels", start.elapsed().as_secs());
}

#[test]
fn tdms_channel_paths_that_read_alike_are_refused_with_the_object_paths() {
    // Cause 6: group `a` with channel `b/c` and group `a/b` with channel `c` both read `a/b/c`.
    let s = |m: &mut Vec<u8>, t: &str| {
        m.extend((t.len() as u32).to_le_bytes());
        m.extend(t.as_bytes());
    };
    let mut m = Vec::new();
    m.extend(2u32.to_le_bytes());
    for path in ["/'a'/'b/c'", "/'a/b'/'c'"] {
        s(&mut m, path);
        m.extend(20u32.to_le_bytes());
        m.extend(10u32.to_le_bytes());
        m.extend(1u32.to_le_bytes());
        m.extend(4u64.to_le_bytes());
        m.extend(1u32.to_le_bytes());
        s(&mut m, "wf_increment");
        m.extend(10u32.to_le_bytes());
        m.extend(0.001f64.to_le_bytes());
    }
    let data: Vec<u8> = (0..8).flat_map(|k| (k as f64).to_le_bytes()).collect();
    let (t, p) = spec(&reading("x.tdms", "", "a: a/b/c"));
    std::fs::write(t.path().join("x.tdms"), tdms_segment(TOC, None, None, &m, &data)).unwrap();
    refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), "/'a'/'b/c'");
}

#[test]
fn absurd_time_bases_are_blamed_on_the_file_in_short_numbers() {
    // Cause 6: a glitched CSV stamp (one of 1e9 s in a 1 kHz recording), a span of 1e100 s, a TDMS increment
    // of 1e300 s: refused naming the file, with numbers of a few digits.
    let mut csv = String::from("t,a\n");
    for k in 0..2000 {
        let t = if k == 1000 { 1e9 } else { k as f64 / 1000.0 };
        csv.push_str(&format!("{t},{}\n", (k as f64).sin()));
    }
    let (t, p) = spec(&reading("x.csv", "time_column: t, ", "a: a"));
    std::fs::write(t.path().join("x.csv"), &csv).unwrap();
    let o = gearlab_in(t.path(), &["validate", p.to_str().unwrap()]);
    // The glitch is not increasing after it: named at the sample after the stamp.
    refused(&o, "x.csv");
    let mut csv = String::from("t,a\n");
    for k in 0..2000 {
        csv.push_str(&format!("{},{}\n", k as f64 / 1000.0 + if k >= 1000 { 1e9 } else { 0.0 }, (k as f64).sin()));
    }
    std::fs::write(t.path().join("x.csv"), &csv).unwrap();
    refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), "a glitched stamp or a gap");
    std::fs::write(t.path().join("x.csv"), "t,a\n0,1\n1e50,2\n2e50,3\n").unwrap();
    let o = gearlab_in(t.path(), &["validate", p.to_str().unwrap()]);
    refused(&o, "which no instrument records");
    assert!(!err(&o).contains("0000000000"), "a number of many digits: {}", err(&o));

    let mut m = tdms_meta(1, 4);
    let at = m.windows(8).position(|w| w == 0.001f64.to_le_bytes()).unwrap();
    m[at..at + 8].copy_from_slice(&1e300f64.to_le_bytes());
    let (t, p) = spec(&reading("x.tdms", "", "a: g/c0"));
    std::fs::write(t.path().join("x.tdms"), tdms_segment(TOC, None, None, &m, &[0u8; 32])).unwrap();
    refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), "which no instrument records");
}

#[test]
fn samples_beyond_any_measurement_are_refused_for_every_reader() {
    // Cause 6: UFF samples of 1e300 (and CSV, by the same check after conversion to SI).
    let (t, p) = spec(&reading("x.uff", "", "a: acc"));
    let text = String::from_utf8(uff("m/s^2", "")).unwrap().replacen("0.00000000000e0", "1.00000000000e300", 1);
    std::fs::write(t.path().join("x.uff"), text).unwrap();
    refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), "not a measured value");
}

#[test]
fn the_file_size_limit_is_counted_while_reading() {
    // Cause 5: a file whose metadata says 0 bytes (as /proc files do) is read only up to the limit.
    // A file of size 0 in its metadata whose reads give more: refused by the count, not the metadata.
    assert_eq!(std::fs::metadata("/proc/self/maps").unwrap().len(), 0, "the premise: /proc reports size 0");
    let e =
        gearlab::recording::read_data_file(Path::new("/proc/self/maps"), 16, "cannot read").unwrap_err().to_string();
    assert!(e.contains("counted while reading"), "{e}");
    // A file of exactly the limit reads whole.
    let t = tempfile::tempdir().unwrap();
    let p = t.path().join("exact.uff");
    std::fs::write(&p, vec![b' '; 4096]).unwrap();
    assert_eq!(gearlab::recording::read_data_file(&p, 4096, "cannot read").unwrap().len(), 4096);
}

#[test]
fn charts_of_one_speed_are_drawn_without_nan() {
    // Cause 2: a Campbell at one speed, or at 10,000 copies of one speed.
    let gear = rig_gear();
    let many = vec!["1000"; 10_000].join(", ");
    for speeds in ["[1000]", &format!("[{many}]")] {
        let (t, p) = spec(&format!("title: t\n{gear}analyses:\n  - {{id: c, kind: campbell, speeds_rpm: {speeds}}}\n"));
        let o = gearlab_in(t.path(), &["run", p.to_str().unwrap(), "--out", "out", "-q"]);
        assert!(o.status.success(), "{}", err(&o));
        let figures: Vec<PathBuf> = std::fs::read_dir(t.path().join("out/figures/c"))
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|x| x == "svg"))
            .collect();
        assert!(!figures.is_empty());
        for f in figures {
            let svg = std::fs::read_to_string(f).unwrap();
            assert!(!svg.contains("NaN") && !svg.contains("inf"), "NaN in a figure");
            // Each branch's one point is drawn (as a dot), not an empty chart.
            assert!(svg.matches("<circle").count() >= 10, "the branches are not drawn");
        }
    }
}

#[test]
fn mesh_forces_at_a_crawl_are_refused_by_the_work_budget() {
    // Cause 4: the work estimate takes the actual speed (0.01 rpm has mesh cycles 100 times as long as
    // 1 rpm), so validate refuses at once instead of integrating for hours.
    let rig = std::fs::read_to_string("specs/test-rig-mesh-forces.yaml").unwrap();
    let speeds = rig.lines().find(|l| l.trim_start().starts_with("carrier_rpm:")).unwrap().to_string();
    for slow in ["0.01", "0.0001"] {
        let indent = &speeds[..speeds.len() - speeds.trim_start().len()];
        let (t, p) = spec(&rig.replace(&speeds, &format!("{indent}carrier_rpm: [{slow}]")));
        let o = gearlab_in(t.path(), &["validate", p.to_str().unwrap()]);
        refused(&o, "over the budget");
    }
}

#[test]
fn a_dead_force_channel_is_refused_by_name() {
    // Cause 6: an all-zero or constant force channel would give 0/0 for every FRF.
    for force in ["0", "2.5"] {
        let mut csv = String::from("t,f,a\n");
        for k in 0..4096 {
            csv.push_str(&format!("{},{force},{}\n", k as f64 / 1000.0, (k as f64 * 0.3).sin()));
        }
        let (t, p) = spec(
            "title: t\nrecordings:\n  - {id: r, file: x.csv, time_column: t, channels: {f: f, a: a}}\nanalyses:\n  - {id: h, kind: frf_estimate, recordings: [r], references: [f], responses: [a], record_s: 1}\n"
        );
        std::fs::write(t.path().join("x.csv"), csv).unwrap();
        refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), "the force channel `f` of recording `r`");
    }
}

#[test]
fn a_spec_with_several_mistakes_gets_them_all_with_fitting_hints() {
    // Every spec error in one run: a type error in the gear, a misspelt field (did-you-mean, not an
    // indentation hint) and a missing kind, each at its place in the user's text.
    let gear = rig_gear().replacen("mass: ", "mass: \"abc\", m: ", 1);
    let (t, p) = spec(&format!(
        "title: t\n{gear}analyses:\n  - {{id: m, kind: modal}}\n  - id: c\n    kind: campbell\n    speeds_rmp: [0, 1000]\n  - id: d\n"
    ));
    let o = gearlab_in(t.path(), &["validate", p.to_str().unwrap()]);
    let e = err(&o);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("3 errors in the spec"), "{e}");
    assert!(e.contains("`analyses[1]`: unknown field `speeds_rmp`") && e.contains("did you mean `speeds_rpm`?"), "{e}");
    assert!(!e.contains("tabs"), "{e}");
    assert!(e.contains("`analyses[2]`: missing field `kind`"), "{e}");
}

#[test]
fn resampling_is_budgeted_and_its_path_does_not_flip_on_a_few_ppm() {
    // Cause 8: the work of a rate reduction is counted against the work budget at validate time. (c): a
    // logger's achieved rate a few ppm either side of the asked-for rate takes one path (interpolation
    // within 2 % of the raw rate), so the two recordings agree.
    let mut csv = String::from("a\n");
    for k in 0..200_000 {
        csv.push_str(&format!("{}\n", (k as f64 * 0.01).sin()));
    }
    let (t, p) = spec(&format!(
        "limits: {{work_gflop: 0.001}}\n{}",
        reading("x.csv", "sample_rate_hz: 100000, resample_hz: 1000, ", "a: a")
    ));
    std::fs::write(t.path().join("x.csv"), &csv).unwrap();
    refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), "over the work budget");

    let load = |rate: f64| {
        let dir = tempfile::tempdir().unwrap();
        let mut text = String::from("t,a\n");
        for k in 0..5000 {
            let t = k as f64 / rate;
            text.push_str(&format!("{t},{}\n", (std::f64::consts::TAU * 50.0 * t).sin()));
        }
        let p = dir.path().join("r.csv");
        std::fs::write(&p, text).unwrap();
        let chans = vec![("a".to_string(), "a".to_string())];
        let spec = gearlab::recording::ReadSpec {
            format: None,
            time_column: Some("t"),
            sample_rate_hz: None,
            channels: &chans,
            resample_hz: Some(1000.0),
            max_rows: 1 << 20,
            max_bytes: 1 << 26,
            max_flops: 3e12,
            dialect: Default::default(),
        };
        gearlab::recording::load("r", &p, &spec, Default::default()).unwrap()
    };
    let (below, above) = (load(1000.0 * (1.0 - 3e-6)), load(1000.0 * (1.0 + 3e-6)));
    let n = below.channels[0].1.len().min(above.channels[0].1.len());
    let d = (0..n).map(|k| (below.channels[0].1[k] - above.channels[0].1[k]).abs()).fold(0.0, f64::max);
    assert!(d < 1e-3, "the two sides of 1000 Hz differ by {d}");
    assert!(below.warnings.is_empty() && above.warnings.is_empty());
}

#[test]
fn a_mat_v73_file_declaring_more_than_the_budget_in_unwritten_chunks_is_refused_before_allocation() {
    // Cause 3: a 2.6 kB v7.3 file (h5py, tests/fixtures/make_sparse_v73.py) declares 250 M doubles in chunks
    // that were never written; the count is checked against the memory budget before any is read.
    let (t, p) = spec(&reading("x.mat", "time_column: t, ", "a: x"));
    std::fs::copy("tests/fixtures/v73-never-written.mat", t.path().join("x.mat")).unwrap();
    refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), "the memory budget leaves for it");
}

#[test]
fn a_run_up_speed_channel_turning_backwards_or_at_1e9_rpm_is_refused_before_pulses_are_made() {
    // Causes 3 and 9: a speed channel of 1e9 rpm would make 1e9 virtual pulses a second; one that turns
    // backwards was refused as "turns the carrier by 0.000 revolutions".
    let rig = std::fs::read_to_string("specs/test-rig-run-up.yaml").unwrap();
    let gear = &rig[rig.find("gear:").unwrap()..rig.find("recordings:").unwrap()];
    for (rpm, want) in [(-600.0, "the carrier turns backwards there"), (1e9, "speeds are 0 to 100000 rpm")] {
        let mut csv = String::from("t,rpm,acc\n");
        for k in 0..20_000 {
            let t = k as f64 / 10_000.0;
            csv.push_str(&format!("{t},{},{}\n", rpm * (0.5 + t), (std::f64::consts::TAU * 300.0 * t).sin()));
        }
        let (t, p) = spec(&format!(
            "title: t\n{gear}recordings:\n  - {{id: r, file: x.csv, time_column: t, channels: {{rpm: rpm, acc: acc}}}}\nanalyses:\n  - {{id: u, kind: run_up, recording: r, tacho: {{channel: rpm, kind: speed}}, responses: [acc]}}\n"
        ));
        std::fs::write(t.path().join("x.csv"), csv).unwrap();
        refused(&gearlab_in(t.path(), &["validate", p.to_str().unwrap()]), want);
    }
}
