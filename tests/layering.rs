//! The module layering that `src/lib.rs` states ("Layers, top to bottom: a → b → …"): every `crate::`
//! path in a module's code (comments left out) must point to a module below it; inside a layer, no two
//! modules (files) use each other in a circle; every analysis kind is a leaf (it uses no other kind); only
//! the input boundary and the report writer name `std::fs`; analyses print nothing and show progress only
//! through their run context; and only `numerics` names the linear-algebra library (faer).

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

/// A source file's module path: `src/analysis/speed/campbell.rs` → `analysis::speed::campbell`,
/// `src/analysis/speed/mod.rs` → `analysis::speed`.
fn module_path(p: &Path) -> String {
    let rel = p.strip_prefix("src").unwrap().with_extension("");
    let mut parts: Vec<String> = rel.components().map(|c| c.as_os_str().to_string_lossy().to_string()).collect();
    if parts.last().is_some_and(|l| l == "mod") {
        parts.pop();
    }
    parts.join("::")
}

/// The `use` trees and paths of a file's code, as full paths of the modules they name: `crate::a::b::X`,
/// `super::x::Y` and `use super::{a, b::C}` resolved against `module` (the file's module path). A path is
/// reported by its longest prefix that is a module of `known`.
fn references(module: &str, code: &str, known: &std::collections::BTreeSet<String>) -> Vec<(usize, String)> {
    let own: Vec<&str> = if module.is_empty() { vec![] } else { module.split("::").collect() };
    let mut out = Vec::new();
    for (n, line) in code.lines().enumerate() {
        let chars: Vec<char> = line.chars().collect();
        let mut i = 0;
        while i < chars.len() {
            let rest: String = chars[i..].iter().collect();
            let starts_word = i == 0 || !(chars[i - 1].is_alphanumeric() || chars[i - 1] == '_' || chars[i - 1] == ':');
            let (base, skip): (Vec<String>, usize) = if starts_word && rest.starts_with("crate::") {
                (vec![], 7)
            } else if starts_word && rest.starts_with("super::") {
                let mut up = 0;
                let mut r = rest.as_str();
                while let Some(x) = r.strip_prefix("super::") {
                    up += 1;
                    r = x;
                }
                if up > own.len() {
                    i += 1;
                    continue;
                }
                (own[..own.len() - up].iter().map(|s| s.to_string()).collect(), rest.len() - r.len())
            } else {
                i += 1;
                continue;
            };
            // The path after the prefix, with one level of `{a, b::c}` groups.
            let tail: String = chars[i + skip..].iter().collect();
            let mut paths = Vec::new();
            let head: String = tail.chars().take_while(|c| c.is_alphanumeric() || *c == '_' || *c == ':').collect();
            let head = head.trim_end_matches(':').to_string();
            let after = &tail[head.len()..];
            let after = after.strip_prefix("::").unwrap_or(after);
            if after.starts_with('{') && (tail[head.len()..].starts_with("::{") || head.is_empty()) {
                let inner: String = after[1..].chars().take_while(|c| *c != '}').collect();
                for item in inner.split(',') {
                    let item = item.trim().split(" as ").next().unwrap_or("").trim().trim_start_matches('{');
                    if !item.is_empty() {
                        paths.push(if head.is_empty() { item.to_string() } else { format!("{head}::{item}") });
                    }
                }
            } else {
                paths.push(head.clone());
            }
            for p in paths {
                let mut full = base.clone();
                full.extend(p.split("::").filter(|s| !s.is_empty() && *s != "self").map(|s| s.to_string()));
                // The longest prefix that is a module.
                while !full.is_empty() && !known.contains(&full.join("::")) {
                    full.pop();
                }
                if !full.is_empty() {
                    out.push((n + 1, full.join("::")));
                }
            }
            i += skip + head.len().max(1);
        }
    }
    out
}

/// Every source file with its module path and code.
fn sources() -> Vec<(PathBuf, String, String)> {
    let mut all = Vec::new();
    files(Path::new("src"), &mut all);
    all.sort();
    all.into_iter()
        .filter(|f| !f.ends_with("tests.rs"))
        .map(|f| (f.clone(), module_path(&f), without_tests(&code(&std::fs::read_to_string(&f).unwrap()))))
        .collect()
}

/// The code before a file's `#[cfg(test)] mod tests` (unit tests may use what the code may not, e.g. a
/// sibling module to build a case).
fn without_tests(code: &str) -> String {
    let lines: Vec<&str> = code.lines().collect();
    let end = (0..lines.len())
        .find(|&i| {
            lines[i].trim() == "#[cfg(test)]"
                && lines.get(i + 1).is_some_and(|l| l.trim_start().starts_with("mod tests"))
        })
        .unwrap_or(lines.len());
    lines[..end].join("\n")
}

/// The analysis kinds by module path, from the chapters' `kinds!(…)` lines.
fn kind_modules(srcs: &[(PathBuf, String, String)]) -> std::collections::BTreeSet<String> {
    let mut kinds = std::collections::BTreeSet::new();
    for (f, m, text) in srcs {
        if !(m.starts_with("analysis::") && f.ends_with("mod.rs")) {
            continue;
        }
        if let Some(i) = text.find("kinds!(") {
            let list: String = text[i + 7..].chars().take_while(|c| *c != ')').collect();
            kinds.extend(list.split(',').map(|k| k.trim()).filter(|k| !k.is_empty()).map(|k| format!("{m}::{k}")));
        }
    }
    kinds
}

/// Kind → kind uses and circles of modules: `(file, line, message)`.
fn structure_violations(srcs: &[(PathBuf, String, String)]) -> Vec<String> {
    let known: std::collections::BTreeSet<String> = srcs.iter().map(|s| s.1.clone()).collect();
    let kinds = kind_modules(srcs);
    let mut bad = Vec::new();
    let mut edges: BTreeMap<String, std::collections::BTreeSet<String>> = BTreeMap::new();
    for (f, m, text) in srcs {
        for (line, target) in references(m, text, &known) {
            if &target == m {
                continue;
            }
            let kind_of = |x: &str| kinds.iter().find(|k| x == k.as_str() || x.starts_with(&format!("{k}::"))).cloned();
            if let (Some(a), Some(b)) = (kind_of(m), kind_of(&target)) {
                if a != b {
                    bad.push(format!(
                        "{}:{line}: kind `{a}` uses kind `{b}` (a kind is a leaf: move what both need below them)",
                        f.display()
                    ));
                }
            }
            // A module using its own sub-modules (a facade's re-exports) is containment, not a circle.
            if !target.starts_with(&format!("{m}::")) && !m.is_empty() {
                edges.entry(m.clone()).or_default().insert(target);
            }
        }
    }
    // Circles: modules that reach themselves (Tarjan's strongly connected components, written plainly).
    let nodes: Vec<String> = known.iter().cloned().collect();
    let reach = |from: &str| {
        let mut seen = std::collections::BTreeSet::new();
        let mut stack = vec![from.to_string()];
        while let Some(x) = stack.pop() {
            for y in edges.get(&x).into_iter().flatten() {
                if seen.insert(y.clone()) {
                    stack.push(y.clone());
                }
            }
        }
        seen
    };
    let reaches: BTreeMap<&String, std::collections::BTreeSet<String>> = nodes.iter().map(|n| (n, reach(n))).collect();
    let mut reported = std::collections::BTreeSet::new();
    for n in &nodes {
        if reaches[n].contains(n) && !reported.contains(n) {
            let circle: Vec<String> =
                nodes.iter().filter(|o| reaches[n].contains(*o) && reaches[*o].contains(n)).cloned().collect();
            reported.extend(circle.iter().cloned());
            bad.push(format!("modules use each other in a circle: {}", circle.join(" ⇄ ")));
        }
    }
    bad
}

#[test]
fn every_kind_is_a_leaf_and_no_modules_form_a_circle() {
    let srcs = sources();
    let kinds = kind_modules(&srcs);
    assert_eq!(
        kinds.len(),
        gearlab::analysis::KIND_NAMES.len(),
        "every kind is found in a chapter's kinds!(…): {kinds:?}"
    );
    let bad = structure_violations(&srcs);
    assert!(bad.is_empty(), "structure violations:\n{}", bad.join("\n"));
}

#[test]
fn the_structure_check_finds_a_planted_kind_import_and_a_planted_circle() {
    let mut srcs = sources();
    // A kind that imports another (both spellings), and two model files that use each other.
    let plant = |srcs: &mut Vec<(PathBuf, String, String)>, module: &str, extra: &str| {
        let s = srcs.iter_mut().find(|s| s.1 == module).unwrap();
        s.2.push_str(extra);
    };
    plant(&mut srcs, "analysis::speed::campbell", "\nuse crate::analysis::modal::modal::Spec;\n");
    plant(&mut srcs, "analysis::speed::pole_map", "\nuse super::{damping_vs_speed::Results, common};\n");
    plant(&mut srcs, "model::cyclic", "\nuse super::modes::Mode;\n");
    plant(&mut srcs, "model::modes", "\nfn f() { crate::model::cyclic::x(); }\n");
    let bad = structure_violations(&srcs);
    let has = |s: &str| bad.iter().any(|b| b.contains(s));
    assert!(has("kind `analysis::speed::campbell` uses kind `analysis::modal::modal`"), "{bad:?}");
    assert!(has("kind `analysis::speed::pole_map` uses kind `analysis::speed::damping_vs_speed`"), "{bad:?}");
    assert!(has("model::cyclic ⇄ model::modes"), "{bad:?}");
    assert_eq!(bad.len(), 3, "{bad:?}");
}

/// Files that may name `std::fs`: the input boundary (the spec loader, the data loader, the format
/// readers) and the report writer.
const FS_ALLOWED: &[&str] = &["src/plan/mod.rs", "src/input/files.rs", "src/recording/", "src/report/out.rs"];

fn fs_violations(srcs: &[(PathBuf, String, String)]) -> Vec<String> {
    let mut bad = Vec::new();
    for (f, m, text) in srcs {
        let name = f.display().to_string();
        let fs_ok = FS_ALLOWED.iter().any(|a| name == *a || (a.ends_with('/') && name.starts_with(a)));
        for (n, line) in text.lines().enumerate() {
            if !fs_ok && (line.contains("std::fs") || line.contains("fs::") && !line.contains("_fs::")) {
                bad.push(format!(
                    "{name}:{}: names the file system outside the input boundary and the report writer",
                    n + 1
                ));
            }
            if m.starts_with("analysis") {
                for (word, why) in [
                    ("println!", "prints"),
                    ("eprintln!", "prints"),
                    ("print!", "prints"),
                    ("eprint!", "prints"),
                    ("Progress::new", "makes its own progress bar (use ctx.bar)"),
                    ("File::open", "opens a file"),
                ] {
                    if line.contains(word) {
                        bad.push(format!("{name}:{}: an analysis {why}", n + 1));
                    }
                }
            }
        }
    }
    bad
}

#[test]
fn only_the_input_boundary_and_the_report_writer_touch_files_and_analyses_stay_quiet() {
    let bad = fs_violations(&sources());
    assert!(bad.is_empty(), "{}", bad.join("\n"));
    // Planted: a kind that reads a file and prints.
    let mut srcs = sources();
    let s = srcs.iter_mut().find(|s| s.1 == "analysis::modal::modal").unwrap();
    s.2.push_str("\nfn f() { let _ = std::fs::read(\"x\"); println!(\"x\"); }\n");
    let bad = fs_violations(&srcs);
    assert_eq!(bad.len(), 2, "{bad:?}");
}

/// The source files still over the 800-line limit (their unit tests not counted), with their length when
/// the limit came: each may only shrink, and leaves this list once it is under the limit (issue #34).
const LONG_FILES: &[(&str, usize)] =
    &[("src/analysis/study/study.rs", 1758), ("src/plot/chart.rs", 884), ("src/plan/recordings.rs", 823)];

/// The longest a source file may be, in lines before its `#[cfg(test)] mod tests`.
const MAX_FILE_LINES: usize = 800;

#[test]
fn no_source_file_is_over_800_lines_and_the_long_ones_only_shrink() {
    let mut all = Vec::new();
    files(Path::new("src"), &mut all);
    let mut bad = Vec::new();
    for f in all.iter().filter(|f| !f.ends_with("tests.rs")) {
        let text = std::fs::read_to_string(f).unwrap();
        let lines: Vec<&str> = text.lines().collect();
        let n = (0..lines.len())
            .find(|&i| {
                lines[i].trim() == "#[cfg(test)]" && lines.get(i + 1).is_some_and(|l| l.starts_with("mod tests"))
            })
            .unwrap_or(lines.len());
        let name = f.display().to_string();
        match LONG_FILES.iter().find(|(p, _)| *p == name) {
            Some((_, was)) if n > *was => bad.push(format!("{name}: {n} lines, more than the {was} it had; split it")),
            Some(_) if n <= MAX_FILE_LINES => {
                bad.push(format!("{name}: {n} lines, under the limit now: take it off LONG_FILES"))
            }
            Some(_) => {}
            None if n > MAX_FILE_LINES => bad.push(format!("{name}: {n} lines, over the {MAX_FILE_LINES}-line limit")),
            None => {}
        }
    }
    assert!(bad.is_empty(), "{}", bad.join("\n"));
}

/// The functions still over clippy's 80-line limit (clippy.toml) carry `#[allow(clippy::too_many_lines)]`;
/// there are no more of them than are left (52 when the limit came, 48 now), so the count only falls.
#[test]
fn the_functions_over_80_lines_only_become_fewer() {
    let mut all = Vec::new();
    files(Path::new("src"), &mut all);
    let allowed: usize = all
        .iter()
        .map(|f| std::fs::read_to_string(f).unwrap().matches("#[allow(clippy::too_many_lines)]").count())
        .sum();
    assert!(
        allowed <= 48,
        "{allowed} functions are allowed over 80 lines, more than the 48 left (52 when the limit came)"
    );
    let lib = std::fs::read_to_string("src/lib.rs").unwrap();
    assert!(lib.contains("#![deny(clippy::too_many_lines)]"), "the library denies long functions");
}
