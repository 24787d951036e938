//! The module layering that `src/lib.rs` states ("Layers, top to bottom: a → b → …"): every `crate::`
//! path in a module's code (comments left out) must point to a module below it, so there are no cycles;
//! and only `numerics` names the linear-algebra library (faer), everything else goes through it.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn files(dir: &Path, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            files(&p, out);
        } else if p.extension().is_some_and(|x| x == "rs") {
            out.push(p);
        }
    }
}

/// The layers from lib.rs's doc comment, top first.
fn layers() -> Vec<String> {
    let lib = std::fs::read_to_string("src/lib.rs").unwrap();
    let line = lib
        .lines()
        .skip_while(|l| !l.contains("Layers, top to bottom"))
        .find(|l| l.contains('→'))
        .expect("src/lib.rs states the layers as `//! a → b → …`");
    line.trim_start_matches("//!").split('→').map(|s| s.trim().to_string()).collect()
}

/// The code of a file without comments (line, doc and block comments) and without the contents of string
/// literals (messages may mention paths), lines kept in place.
fn code(text: &str) -> String {
    let c: Vec<char> = text.chars().collect();
    let mut out = String::new();
    let mut i = 0;
    while i < c.len() {
        let next = c.get(i + 1).copied();
        if c[i] == '/' && next == Some('/') {
            while i < c.len() && c[i] != '\n' {
                i += 1;
            }
        } else if c[i] == '/' && next == Some('*') {
            i += 2;
            while i + 1 < c.len() && !(c[i] == '*' && c[i + 1] == '/') {
                if c[i] == '\n' {
                    out.push('\n');
                }
                i += 1;
            }
            i += 2;
        } else if c[i] == '"' {
            out.push('"');
            i += 1;
            while i < c.len() && c[i] != '"' {
                if c[i] == '\\' {
                    i += 1;
                }
                if i < c.len() && c[i] == '\n' {
                    out.push('\n');
                }
                i += 1;
            }
            out.push('"');
            i += 1;
        } else if c[i] == '\'' && c.get(i + 2) == Some(&'\'') {
            // A char literal such as '"'.
            out.push_str("' '");
            i += 3;
        } else {
            out.push(c[i]);
            i += 1;
        }
    }
    out
}

fn module_of(p: &Path) -> String {
    let rel = p.strip_prefix("src").unwrap();
    let first = rel.components().next().unwrap().as_os_str().to_string_lossy().to_string();
    first.trim_end_matches(".rs").to_string()
}

#[test]
fn every_module_uses_only_modules_below_it() {
    let layers = layers();
    let rank: BTreeMap<&str, usize> = layers.iter().enumerate().map(|(i, m)| (m.as_str(), layers.len() - i)).collect();
    let mut all = Vec::new();
    files(Path::new("src"), &mut all);
    let mut modules = std::collections::BTreeSet::new();
    let mut bad = Vec::new();
    for f in &all {
        let m = module_of(f);
        if m == "lib" || m == "main" {
            continue;
        }
        modules.insert(m.clone());
        let Some(&own) = rank.get(m.as_str()) else {
            bad.push(format!("{}: module `{m}` is not in lib.rs's layers", f.display()));
            continue;
        };
        let text = code(&std::fs::read_to_string(f).unwrap());
        for (n, line) in text.lines().enumerate() {
            let mut rest = line;
            while let Some(i) = rest.find("crate::") {
                let after = &rest[i + 7..];
                let target: String = after.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
                rest = &after[target.len()..];
                if target == m || target.is_empty() {
                    continue;
                }
                match rank.get(target.as_str()) {
                    Some(&r) if r < own => {}
                    Some(_) => {
                        bad.push(format!("{}:{}: `{m}` uses `{target}`, which is not below it", f.display(), n + 1))
                    }
                    None => bad.push(format!(
                        "{}:{}: `crate::{target}` is not a module in lib.rs's layers",
                        f.display(),
                        n + 1
                    )),
                }
            }
        }
    }
    let listed: std::collections::BTreeSet<String> = layers.iter().cloned().collect();
    assert_eq!(modules, listed, "lib.rs's layers name exactly the crate's modules");
    assert!(bad.is_empty(), "layering violations:\n{}", bad.join("\n"));
}

#[test]
fn only_numerics_names_the_linear_algebra_library() {
    let mut all = Vec::new();
    files(Path::new("src"), &mut all);
    let mut bad = Vec::new();
    for f in &all {
        if f.starts_with("src/numerics") {
            continue;
        }
        let text = code(&std::fs::read_to_string(f).unwrap());
        for (n, line) in text.lines().enumerate() {
            if line.contains("faer::") || line.contains("use faer") {
                bad.push(format!("{}:{}: {}", f.display(), n + 1, line.trim()));
            }
        }
    }
    assert!(bad.is_empty(), "faer outside numerics (use crate::numerics):\n{}", bad.join("\n"));
}

#[test]
fn the_checker_sees_a_violation() {
    // The comment stripper keeps code and drops comments, so a path in a comment is no violation and one
    // in code is found.
    assert_eq!(
        code("use crate::report; // crate::spec\n/* crate::x */ let a = \"crate::y\";"),
        "use crate::report; \n let a = \"\";"
    );
    assert!(layers().len() > 8);
}
