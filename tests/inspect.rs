//! `gearlab inspect`: what a file holds from its headers alone. Its lengths, rates and names against what
//! the full readers read from the same files (the real-file corpus: pyuff's exports, npTDMS's LabVIEW and
//! DAQmx files, scipy's MAT and WAV files, Open Movement's AX3 file); every UFF 58 function type as pyuff
//! writes it named by its type; and a 2 GiB TDMS file (sparse: its raw data never written) inspected from
//! its metadata.

mod common;

use gearlab::recording::inspect::{inspect, Inspection};
use std::path::Path;

fn files(dir: &str) -> Vec<std::path::PathBuf> {
    let mut v: Vec<_> = std::fs::read_dir(dir).unwrap().map(|e| e.unwrap().path()).collect();
    v.sort();
    v
}

fn of(p: &Path) -> Inspection {
    inspect(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn uff_datasets_have_the_lengths_and_types_the_reader_reads() {
    let mut seen = 0;
    for p in files("tests/fixtures/corpus/pyuff")
        .into_iter()
        .chain([Path::new("tests/fixtures/pyuff-58b.uff").into(), Path::new("tests/fixtures/pyuff-time.uff").into()])
    {
        let Ok(all) = gearlab::recording::read_uff(&p, 1 << 30) else { continue };
        let i = of(&p);
        let fs: Vec<_> = i.entries.iter().filter(|e| e.kind.contains("(type ")).collect();
        assert_eq!(fs.len(), all.len(), "{}", p.display());
        for (e, f) in fs.iter().zip(&all) {
            assert_eq!(e.length as usize, f.x.len(), "{}: {}", p.display(), e.name);
            assert!(
                e.kind.starts_with(gearlab::recording::uff::function_type_name(f.function_type)),
                "{}: {}",
                p.display(),
                e.kind
            );
            assert_eq!(e.name, f.id[0].trim());
            if f.function_type == 1 && f.even && f.x.len() > 1 {
                let rate = 1.0 / (f.x[1] - f.x[0]);
                assert!(
                    (e.rate_hz.unwrap() - rate).abs() < 1e-6 * rate,
                    "{}: {:?} against {rate}",
                    p.display(),
                    e.rate_hz
                );
            }
        }
        seen += 1;
    }
    assert!(seen >= 5, "{seen} UFF files");
}

#[test]
fn tdms_channels_have_the_lengths_the_reader_reads() {
    let mut seen = 0;
    for p in files("tests/fixtures/corpus/nptdms") {
        let Ok(all) = gearlab::recording::tdms::read_file(&p, 1 << 30, 1 << 26, 1 << 28) else { continue };
        let i = of(&p);
        for c in all.iter().filter(|c| c.numeric && c.unread.is_none()) {
            let e = i
                .entries
                .iter()
                .find(|e| e.name == format!("{}/{}", c.group, c.name))
                .unwrap_or_else(|| panic!("{}: {}/{}", p.display(), c.group, c.name));
            assert_eq!(e.length as usize, c.data.len(), "{}: {}", p.display(), e.name);
            if let Some(d) = c.num("wf_increment").filter(|d| *d > 0.0) {
                assert_eq!(e.rate_hz, Some(1.0 / d));
            }
        }
        seen += 1;
    }
    assert!(seen >= 3, "{seen} TDMS files");
}

#[test]
fn mat_wav_and_cwa_entries_have_the_readers_sizes() {
    for p in files("tests/fixtures/corpus/scipy-mat") {
        let Ok(vars) = gearlab::recording::mat::read_file(&p, 1 << 30, 1 << 26) else { continue };
        let i = of(&p);
        if i.format.contains("7.3") {
            continue;
        }
        for v in vars.iter().filter(|v| v.is_numeric()) {
            let e =
                i.entries.iter().find(|e| e.name == v.name).unwrap_or_else(|| panic!("{}: {}", p.display(), v.name));
            assert_eq!(e.length as usize, v.dims.0 * v.dims.1, "{}: {}", p.display(), v.name);
        }
    }
    for p in files("tests/fixtures/corpus/scipy-wav") {
        let chans: Vec<(String, String)> = vec![("a".into(), "1".into())];
        let spec = gearlab::recording::ReadSpec {
            format: None,
            time_column: None,
            sample_rate_hz: None,
            channels: &chans,
            resample_hz: None,
            max_rows: 1 << 26,
            max_bytes: 1 << 30,
            max_flops: 3e12,
            dialect: Default::default(),
        };
        let Ok((fmt, data, _)) = gearlab::recording::read_wav_file(&p, &spec) else { continue };
        let i = of(&p);
        assert_eq!(i.entries.len(), fmt.channels, "{}", p.display());
        assert_eq!(i.entries[0].length as usize, data[0].len(), "{}", p.display());
        assert_eq!(i.entries[0].rate_hz, Some(f64::from(fmt.sample_rate)));
    }
    let p = Path::new("tests/fixtures/corpus/openmovement/example-610-steps.cwa");
    let c = gearlab::recording::cwa::read_file(p, 1 << 30, 1 << 26).unwrap();
    let i = of(p);
    assert_eq!(i.entries.len(), c.channels.len());
    assert_eq!(i.entries[0].length as usize, c.channels[0].1.len());
    assert_eq!(i.entries[0].rate_hz, Some(c.configured_rate_hz));
}

/// A TDMS file of 3 GiB: one segment's lead-in and metadata (two double channels of 2²⁶ values a chunk),
/// then two chunks of raw data as a hole, then a second segment of raw data only (the list carries over)
/// with one chunk more. Inspected from the metadata: 3·2²⁶ values a channel, without reading the data (a
/// sparse file: there is nothing to read).
#[test]
fn a_two_gib_tdms_file_is_inspected_from_its_metadata() {
    let t = tempfile::tempdir().unwrap();
    let p = t.path().join("big.tdms");
    let per1: u64 = 1 << 26; // values of each channel in a chunk: 1 GiB a chunk
    let raw1: u64 = 2 << 30; // two chunks
    let mut meta = Vec::new();
    let s = |m: &mut Vec<u8>, x: &str| {
        m.extend((x.len() as u32).to_le_bytes());
        m.extend(x.as_bytes());
    };
    meta.extend(2u32.to_le_bytes());
    for ch in ["/'g'/'a'", "/'g'/'b'"] {
        s(&mut meta, ch);
        meta.extend(20u32.to_le_bytes());
        meta.extend(10u32.to_le_bytes()); // double
        meta.extend(1u32.to_le_bytes());
        meta.extend(per1.to_le_bytes());
        meta.extend(1u32.to_le_bytes()); // one property
        s(&mut meta, "wf_increment");
        meta.extend(10u32.to_le_bytes());
        meta.extend(1e-4f64.to_le_bytes());
    }
    let lead = |toc: u32, next: u64, raw: u64| {
        let mut l = b"TDSm".to_vec();
        l.extend(toc.to_le_bytes());
        l.extend(4713u32.to_le_bytes());
        l.extend(next.to_le_bytes());
        l.extend(raw.to_le_bytes());
        l
    };
    use std::io::{Seek, SeekFrom, Write};
    let mut f = std::fs::File::create(&p).unwrap();
    f.write_all(&lead(0b1110, meta.len() as u64 + raw1, meta.len() as u64)).unwrap();
    f.write_all(&meta).unwrap();
    f.seek(SeekFrom::Current(raw1 as i64)).unwrap();
    // Segment 2: raw data only, the same list: one chunk.
    f.write_all(&lead(0b1000, 1 << 30, 0)).unwrap();
    f.seek(SeekFrom::Current((1 << 30) - 1)).unwrap();
    f.write_all(&[0]).unwrap();
    drop(f);
    let i = of(&p);
    assert!(i.bytes > raw1);
    assert_eq!(i.entries.len(), 2);
    for e in &i.entries {
        assert_eq!(e.length, 3 * per1, "{}", e.name);
        assert_eq!(e.rate_hz, Some(1e4));
        assert_eq!(e.kind, "double samples");
    }
}

/// Every function type of dataset 58 as pyuff writes it (ASCII), named by its type with its length.
#[test]
fn every_uff_58_function_type_written_by_pyuff_is_named_by_its_type() {
    let t = tempfile::tempdir().unwrap();
    let p = t.path().join("types.uff");
    let types = [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27];
    // pyuff writes types 0, 1, 2, 3, 4, 6 and 9 itself; the others are its type-0 dataset with record 6's
    // first field (I5, the format's fixed columns) set to the type, as acquisition software writes them.
    let script = format!(
        "import sys, numpy as np, pyuff\nu = pyuff.UFF(sys.argv[1])\nfor t in {types:?}:\n    r = t in (1, 2, 6, 9)\n    n = 10 + t\n    d = pyuff.prepare_58(func_type=t if t in (0, 1, 2, 3, 4, 6, 9) else 0, rsp_node=3, rsp_dir=1, ref_node=2, ref_dir=2, ord_data_type=4 if r else 6, abscissa_spacing=1, abscissa_min=0.0, abscissa_inc=0.5, abscissa_spec_data_type=18, ordinate_spec_data_type=12, orddenom_spec_data_type=13, z_axis_spec_data_type=0, data=np.arange(1, n + 1, dtype=float) * (1.0 if r else (1 + 1j)), x=0.5 * np.arange(n), id1='fn%d' % t, rsp_ent_name='sun', ref_ent_name='ring')\n    u.write_sets(d, mode='add')\nlines = open(sys.argv[1]).read().split('\\n')\nfor k, l in enumerate(lines):\n    if l.startswith('fn'):\n        lines[k + 5] = '%5i' % int(l.split()[0][2:]) + lines[k + 5][5:]\nopen(sys.argv[1], 'w').write('\\n'.join(lines))\n"
    );
    if common::with_pyuff(&["-c", &script, p.to_str().unwrap()]).is_none() {
        return;
    }
    let i = of(&p);
    assert_eq!(i.entries.len(), types.len(), "{i:?}");
    for (e, t) in i.entries.iter().zip(types) {
        assert_eq!(e.name, format!("fn{t}"));
        assert_eq!(e.kind, format!("{} (type {t})", gearlab::recording::uff::function_type_name(t)));
        assert_eq!(e.length, 10 + t as u64);
        assert_eq!(e.response.as_deref(), Some("sun node 3 direction 1"));
        assert_eq!(e.reference.is_some(), !matches!(t, 1 | 2), "type {t}: {:?}", e.reference);
    }
    // And the full reader keeps each type.
    let all = gearlab::recording::read_uff(&p, 1 << 30).unwrap();
    assert_eq!(all.iter().map(|f| f.function_type).collect::<Vec<_>>(), types.to_vec());
}
