//! The report folder: files named by the analysis id (two analyses never write the same path; adding one
//! renames no other file), a tidy data CSV beside every figure, non-finite values as `null`.

use std::path::Path;

fn run(spec: &Path, out: &Path) {
    let s = gearlab::run(spec, Some(out)).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.failed, 0);
}

#[test]
fn two_forced_responses_keep_both_recordings_and_links() {
    let t = tempfile::tempdir().unwrap();
    let text = std::fs::read_to_string("specs/test-rig-forced.yaml").unwrap();
    let (head, analysis) = text.split_at(text.find("  - id: te-response").unwrap());
    let second = analysis
        .replace("id: te-response", "id: te-response-200")
        .replace("speed_rpm: 100", "speed_rpm: 200")
        .replace("value: 308.3", "value: 616.7");
    let spec = t.path().join("two.yaml");
    std::fs::write(&spec, format!("{head}{analysis}{second}")).unwrap();
    let out = t.path().join("o");
    run(&spec, &out);
    let a = out.join("files/te-response/recordings/accelerations.csv");
    let b = out.join("files/te-response-200/recordings/accelerations.csv");
    assert!(a.is_file() && b.is_file(), "both recordings are kept");
    assert_ne!(std::fs::read(&a).unwrap(), std::fs::read(&b).unwrap());
    let html = std::fs::read_to_string(out.join("index.html")).unwrap().replace("&#x2f;", "/");
    assert!(html.contains("href=\"files/te-response/recordings/accelerations.csv\""));
    assert!(html.contains("href=\"files/te-response-200/recordings/accelerations.csv\""));
    // Adding an analysis renames no file of the first one.
    let alone = t.path().join("one.yaml");
    std::fs::write(&alone, &text).unwrap();
    let o1 = t.path().join("o1");
    run(&alone, &o1);
    for rel in ["figures/te-response/figure-1-1.svg", "tables/te-response/table-1.csv", "tables/gear/table-1.csv"] {
        assert_eq!(std::fs::read(o1.join(rel)).unwrap(), std::fs::read(out.join(rel)).unwrap(), "{rel}");
    }
}

#[test]
fn every_figure_has_a_numeric_data_csv_with_snake_case_headers() {
    let t = tempfile::tempdir().unwrap();
    for spec in ["specs/lin-parker-1999.yaml", "specs/test-rig-forced.yaml", "specs/campbell-four-planet.yaml"] {
        let out = t.path().join(Path::new(spec).file_stem().unwrap());
        run(Path::new(spec), &out);
        let mut n = 0;
        for dir in std::fs::read_dir(out.join("figures")).unwrap() {
            for f in std::fs::read_dir(dir.unwrap().path()).unwrap() {
                let p = f.unwrap().path();
                if p.extension().is_some_and(|e| e == "svg") {
                    assert!(p.with_extension("csv").is_file(), "{} has no data CSV", p.display());
                    continue;
                }
                let text = std::fs::read_to_string(&p).unwrap();
                let mut lines = text.lines();
                let header: Vec<&str> = lines.next().unwrap().split(',').collect();
                for h in &header {
                    assert!(
                        h.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_') && !h.is_empty(),
                        "{}: header {h:?}",
                        p.display()
                    );
                }
                for line in lines {
                    // The first column names the series or body; the rest are numbers or empty.
                    for cell in line.rsplitn(header.len(), ',').take(header.len() - 1) {
                        assert!(
                            cell.is_empty() || cell.parse::<f64>().is_ok_and(f64::is_finite),
                            "{}: {cell:?} in {line:?}",
                            p.display()
                        );
                    }
                }
                n += 1;
            }
        }
        assert!(n > 0, "{spec}: no figure data");
    }
    assert_eq!(gearlab::num::snake("Frequency (Hz)"), "frequency_hz");
    assert_eq!(gearlab::num::snake("Acceleration (m/s²)"), "acceleration_m_s2");
    assert_eq!(gearlab::num::snake("ζ at 0 rpm (–)"), "zeta_at_0_rpm");
}

#[test]
fn a_non_finite_value_is_null_never_zero() {
    assert_eq!(gearlab::num::json(f64::NAN), None);
    assert_eq!(
        serde_json::json!([gearlab::num::json(f64::INFINITY), gearlab::num::json(2.5)]).to_string(),
        "[null,2.5]"
    );
    // serde_json writes a non-finite f64 as null too (the diverging time-domain amplitudes of
    // truthful_physics.rs reach results.json that way).
    let v: serde_json::Value = serde_json::json!({"x": f64::NAN});
    assert_eq!(v.to_string(), "{\"x\":null}");
}

/// Every data CSV of every published report (`tables/` and the figure data): RFC 4180 with ASCII snake_case
/// headers, unique within the file, every row as wide as the header, and each column either numeric (every
/// non-empty cell an f64) or text (none is) — never a number with a unit, a "—" or a pasted "a ± bi".
#[test]
fn every_table_and_figure_csv_of_the_shipped_reports_parses_into_numeric_columns() {
    let mut files = Vec::new();
    for report in std::fs::read_dir("reports").unwrap() {
        let report = report.unwrap().path();
        for top in ["tables", "figures"] {
            let Ok(dirs) = std::fs::read_dir(report.join(top)) else { continue };
            for d in dirs {
                for f in std::fs::read_dir(d.unwrap().path()).unwrap() {
                    let p = f.unwrap().path();
                    if p.extension().is_some_and(|e| e == "csv") {
                        files.push(p);
                    }
                }
            }
        }
    }
    assert!(files.len() > 200, "only {} CSVs", files.len());
    let mut numeric_columns = 0;
    for p in &files {
        let mut r = csv::ReaderBuilder::new().has_headers(true).from_path(p).unwrap();
        let header: Vec<String> = r.headers().unwrap().iter().map(String::from).collect();
        let mut seen = std::collections::BTreeSet::new();
        for h in &header {
            let ok = h.starts_with(|c: char| c.is_ascii_lowercase())
                && h.chars().all(|c| c.is_ascii_lowercase() || c.is_ascii_digit() || c == '_');
            assert!(ok, "{}: header {h:?} is not ASCII snake_case", p.display());
            assert!(seen.insert(h), "{}: header {h:?} twice", p.display());
        }
        let rows: Vec<csv::StringRecord> = r.records().map(|x| x.unwrap()).collect();
        for (j, h) in header.iter().enumerate() {
            let cells: Vec<&str> = rows.iter().map(|row| row.get(j).unwrap_or("")).filter(|c| !c.is_empty()).collect();
            let nums = cells.iter().filter(|c| c.parse::<f64>().is_ok_and(f64::is_finite)).count();
            assert!(
                nums == 0 || nums == cells.len(),
                "{}: column {h} mixes numbers and text: {:?}",
                p.display(),
                cells.iter().filter(|c| c.parse::<f64>().is_err()).take(3).collect::<Vec<_>>()
            );
            numeric_columns += usize::from(nums > 0);
            for c in &cells {
                assert!(
                    !c.starts_with('\'') && !c.contains('±') && !c.contains('—'),
                    "{}: {h} holds {c:?}",
                    p.display()
                );
            }
        }
    }
    assert!(numeric_columns > 500, "only {numeric_columns} numeric columns");
}

/// A table's data CSV holds the numbers of results.json at full precision (the page rounds them).
#[test]
fn table_csvs_hold_full_precision_numbers() {
    let results: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string("reports/test-rig/results.json").unwrap()).unwrap();
    let modal = results["analyses"].as_array().unwrap().iter().find(|a| a["id"] == "modes").unwrap();
    let want: Vec<f64> =
        modal["modes"].as_array().unwrap().iter().map(|m| m["frequency_hz"].as_f64().unwrap()).collect();
    let mut r = csv::Reader::from_path("reports/test-rig/tables/modes/table-1.csv").unwrap();
    let col = r.headers().unwrap().iter().position(|h| h == "frequency_hz").unwrap();
    let got: Vec<f64> = r.records().map(|x| x.unwrap()[col].parse().unwrap()).collect();
    assert_eq!(got, want, "bit-identical to results.json");
    assert!(want.iter().any(|f| (f * 100.0).fract() != 0.0), "the test needs frequencies the page rounds");
}

#[test]
fn simulated_recordings_are_written_as_csv_and_uff_that_read_back_the_same() {
    // `write: true` on a simulated recording and on a simulated hammer test: recordings/<id>.csv and .uff
    // beside the report, linked from it, and the UFF file read back as a recording gives the CSV's samples.
    let t = tempfile::tempdir().unwrap();
    let spec = t.path().join("w.yaml");
    std::fs::write(
        &spec,
        r#"title: written recordings
system:
  mass: [[1.0]]
  stiffness: [[5.0e5]]
  damping: [[14.1]]
recordings:
  - id: tones
    write: true
    simulate:
      sample_rate_hz: 1000
      duration_s: 0.5
      sources: [{name: a, kind: sine, frequency_hz: 50, amplitude: 1.0}, {name: n, kind: noise, amplitude: 0.1}]
      mixing: {ch1: [1.0, 1.0], ch2: [0.5, 0.0]}
  - id: hammer
    write: true
    hammer_test:
      excitation: {dof: 1}
      responses: {acc: {dof: 1}}
      sample_rate_hz: 5000
      hits: 2
      spacing_s: 0.5
      pulse_width_s: 0.001
analyses:
  - {id: psd, kind: spectra, recordings: [tones], resolution_hz: 10}
"#,
    )
    .unwrap();
    let out = t.path().join("o");
    run(&spec, &out);
    let html = std::fs::read_to_string(out.join("index.html")).unwrap().replace("&#x2f;", "/");
    for (id, chans) in [("tones", vec!["ch1", "ch2"]), ("hammer", vec!["force", "acc"])] {
        let csv = out.join(format!("recordings/{id}.csv"));
        let uff = out.join(format!("recordings/{id}.uff"));
        assert!(csv.is_file() && uff.is_file(), "{id}");
        assert!(html.contains(&format!("href=\"recordings/{id}.uff\"")), "{id} linked");
        let pairs: Vec<(String, String)> = chans.iter().map(|c| (c.to_string(), c.to_string())).collect();
        let read = |p: &Path, time: Option<&str>| {
            let s = gearlab::recording::ReadSpec {
                format: None,
                time_column: time,
                sample_rate_hz: None,
                channels: &pairs,
                resample_hz: None,
                max_rows: 1 << 20,
                max_bytes: 1 << 26,
                max_flops: 3e12,
                dialect: Default::default(),
            };
            gearlab::recording::load(id, p, &s, Default::default()).unwrap()
        };
        let (a, b) = (read(&csv, Some("t")), read(&uff, None));
        assert!((a.sample_rate_hz - b.sample_rate_hz).abs() < 1e-6 * a.sample_rate_hz, "{id}");
        for (ca, cb) in a.channels.iter().zip(&b.channels) {
            assert_eq!(ca.1.len(), cb.1.len(), "{id}");
            let top = ca.1.iter().fold(0.0f64, |m, v| m.max(v.abs()));
            for (x, y) in ca.1.iter().zip(&cb.1) {
                // UFF 58 ASCII keeps 12 significant digits.
                assert!((x - y).abs() <= 1e-11 * top, "{id} {}: {x} vs {y}", ca.0);
            }
        }
    }
}
