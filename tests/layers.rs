//! The crate's layering: `src/` has at most 14 top-level entries, and each top-level module refers only to
//! the modules before it in `LAYERS`, so there is no cycle among them. A reference is a `crate::` path (in
//! code, docs and tests alike; inside `crate::{...}` groups; through the crate root's re-exports), a `super::`
//! path that leaves a top-level module, or a call of a method that a later layer defines on an earlier
//! layer's type. A new module takes its place in this list and in ARCHITECTURE.md.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

/// Top-level modules in the order data flows; a module may use only the ones before it. The last two are
/// peers (front ends) that use neither each other nor anything after them.
const LAYERS: &[&[&str]] = &[
    &["rules"],
    &["expr"],
    &["robot"],
    &["graph"],
    &["recursion"],
    &["model"],
    &["develop"],
    &["reduce"],
    &["identify"],
    &["pipeline"],
    &["export"],
    &["wasm", "cli"],
];

fn src() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("src")
}

fn rust_files(p: &Path, out: &mut Vec<PathBuf>) {
    if p.is_dir() {
        for e in std::fs::read_dir(p).unwrap() {
            rust_files(&e.unwrap().path(), out);
        }
    } else if p.is_file() && p.extension().is_some_and(|x| x == "rs") {
        out.push(p.to_path_buf());
    }
}

/// The source files of a top-level module.
fn files_of(module: &str) -> Vec<PathBuf> {
    let mut files = Vec::new();
    rust_files(&src().join(module), &mut files);
    rust_files(&src().join(format!("{module}.rs")), &mut files);
    files
}

fn is_ident(c: char) -> bool {
    c.is_alphanumeric() || c == '_'
}

/// The first-level names of a `{...}` group (the text after its `{`).
fn group_names(group: &str) -> Vec<String> {
    let mut names = Vec::new();
    let (mut depth, mut word, mut at_start) = (0usize, String::new(), true);
    for c in group.chars() {
        if is_ident(c) {
            if at_start && depth == 0 {
                word.push(c);
            }
            continue;
        }
        if !word.is_empty() {
            names.push(std::mem::take(&mut word));
            at_start = false;
        }
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => break,
            '}' => depth -= 1,
            ',' if depth == 0 => at_start = true,
            _ => {}
        }
    }
    names
}

/// The names a source text refers to after `prefix` (`crate::`): a path's first segment, or each first-level
/// name of a group.
fn referenced(text: &str, prefix: &str) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = text;
    while let Some(i) = rest.find(prefix) {
        let before = rest[..i].chars().next_back();
        rest = &rest[i + prefix.len()..];
        if before.is_some_and(|c| is_ident(c) && c != '$') {
            continue;
        }
        if let Some(group) = rest.strip_prefix('{') {
            out.extend(group_names(group));
        } else {
            out.insert(rest.chars().take_while(|c| is_ident(*c)).collect());
        }
    }
    out
}

/// The top-level module each name the crate root re-exports comes from (`pub use model::{Model, ...}`).
fn root_reexports(tops: &BTreeSet<String>) -> BTreeMap<String, String> {
    let lib = std::fs::read_to_string(src().join("lib.rs")).unwrap();
    let mut map = BTreeMap::new();
    for stmt in lib.split(';') {
        let Some(path) = stmt.trim().strip_prefix("pub use ") else {
            continue;
        };
        let module: String = path.chars().take_while(|c| is_ident(*c)).collect();
        if !tops.contains(&module) {
            continue;
        }
        let tail = path.rsplit("::").next().unwrap_or("");
        let names = match tail.strip_prefix('{') {
            Some(group) => group_names(group),
            None => vec![tail.trim().to_string()],
        };
        for n in names {
            map.insert(n, module.clone());
        }
    }
    map
}

/// The top-level modules a file refers to.
fn modules_used(
    file: &Path,
    text: &str,
    tops: &BTreeSet<String>,
    reexports: &BTreeMap<String, String>,
) -> BTreeSet<String> {
    let mut names = referenced(text, "crate::");
    // in a top-level file (`pipeline.rs`, `model/mod.rs`), `super::` is the crate root
    let top_file = file.parent() == Some(src().as_path())
        || (file.file_name().is_some_and(|n| n == "mod.rs")
            && file.parent().and_then(Path::parent) == Some(src().as_path()));
    if top_file {
        names.extend(referenced(text, "super::"));
    }
    names
        .into_iter()
        .filter_map(|n| {
            if tops.contains(&n) {
                Some(n)
            } else {
                reexports.get(&n).cloned()
            }
        })
        .collect()
}

fn top_level() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(src())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

fn layer_of(module: &str) -> usize {
    LAYERS
        .iter()
        .position(|l| l.contains(&module))
        .unwrap_or_else(|| panic!("{module} is in no layer"))
}

#[test]
fn src_has_at_most_fourteen_entries() {
    let names = top_level();
    assert!(
        names.len() <= 14,
        "src/ has {} entries: {names:?}",
        names.len()
    );
}

#[test]
fn every_top_level_module_has_a_layer() {
    let layered: BTreeSet<&str> = LAYERS.iter().flat_map(|l| l.iter().copied()).collect();
    for name in top_level() {
        let module = name.trim_end_matches(".rs");
        if module == "lib" {
            continue;
        }
        assert!(
            layered.contains(module),
            "src/{name} is in no layer of tests/layers.rs"
        );
    }
}

#[test]
fn the_reference_parser_sees_groups_reexports_and_super() {
    let tops: BTreeSet<String> = ["model", "reduce", "rules", "graph"]
        .map(String::from)
        .into();
    let got = referenced(
        "use crate::{rules, graph::X, model::{A, B}, reduce};",
        "crate::",
    );
    assert_eq!(
        got.into_iter()
            .filter(|n| tops.contains(n))
            .collect::<Vec<_>>(),
        ["graph", "model", "reduce", "rules"]
    );
    let all: BTreeSet<String> = LAYERS
        .iter()
        .flat_map(|l| l.iter().map(|s| s.to_string()))
        .collect();
    let re = root_reexports(&all);
    assert_eq!(re.get("Model").map(String::as_str), Some("model"));
    assert_eq!(re.get("generate").map(String::as_str), Some("pipeline"));
    let top = src().join("pipeline.rs");
    let used = modules_used(
        &top,
        "use super::export::X; fn f() -> crate::Model {}",
        &all,
        &re,
    );
    assert_eq!(used.into_iter().collect::<Vec<_>>(), ["export", "model"]);
}

#[test]
fn modules_use_only_the_layers_before_them() {
    let tops: BTreeSet<String> = LAYERS
        .iter()
        .flat_map(|l| l.iter().map(|s| s.to_string()))
        .collect();
    let reexports = root_reexports(&tops);
    let mut violations = Vec::new();
    for (depth, layer) in LAYERS.iter().enumerate() {
        let below: BTreeSet<&str> = LAYERS[..depth]
            .iter()
            .flat_map(|l| l.iter().copied())
            .collect();
        for module in *layer {
            let files = files_of(module);
            assert!(!files.is_empty(), "no source for module {module}");
            for f in files {
                let text = std::fs::read_to_string(&f).unwrap();
                for used in modules_used(&f, &text, &tops, &reexports) {
                    if used != *module && !below.contains(used.as_str()) {
                        violations.push(format!("{} uses crate::{used}", f.display()));
                    }
                }
            }
        }
    }
    assert!(
        violations.is_empty(),
        "references against the layer order:\n{}",
        violations.join("\n")
    );
}

/// Where each type is defined: its name -> the top-level module (names defined in two modules are left out).
fn type_homes() -> BTreeMap<String, String> {
    let mut homes: BTreeMap<String, Option<String>> = BTreeMap::new();
    for module in LAYERS.iter().flat_map(|l| l.iter()) {
        for f in files_of(module) {
            let text = std::fs::read_to_string(&f).unwrap();
            for kw in ["struct ", "enum "] {
                for (i, _) in text.match_indices(kw) {
                    let name: String = text[i + kw.len()..]
                        .chars()
                        .take_while(|c| is_ident(*c))
                        .collect();
                    if name.is_empty() {
                        continue;
                    }
                    homes
                        .entry(name)
                        .and_modify(|m| {
                            if m.as_deref() != Some(*module) {
                                *m = None
                            }
                        })
                        .or_insert_with(|| Some(module.to_string()));
                }
            }
        }
    }
    homes
        .into_iter()
        .filter_map(|(k, v)| Some((k, v?)))
        .collect()
}

/// The methods an inherent `impl Type {` block in `text` defines on each type.
fn inherent_methods(text: &str) -> Vec<(String, Vec<String>)> {
    let mut out = Vec::new();
    for (i, _) in text.match_indices("\nimpl ") {
        let head = &text[i + "\nimpl ".len()..];
        let Some(open) = head.find('{') else { continue };
        let sig = head[..open].trim();
        if sig.contains(" for ") || sig.starts_with('<') {
            continue;
        }
        let ty: String = sig.chars().take_while(|c| is_ident(*c)).collect();
        // the block ends at the first closing brace at the start of a line
        let body = &head[open..];
        let end = body.find("\n}").unwrap_or(body.len());
        let methods = body[..end]
            .match_indices("fn ")
            .filter(|(k, _)| {
                body[..*k].ends_with("    ")
                    || body[..*k].ends_with("pub ")
                    || body[..*k].ends_with(") ")
            })
            .map(|(k, _)| {
                body[k + 3..]
                    .chars()
                    .take_while(|c| is_ident(*c))
                    .collect::<String>()
            })
            .filter(|m| !m.is_empty())
            .collect();
        out.push((ty, methods));
    }
    out
}

#[test]
fn no_earlier_layer_calls_a_method_a_later_layer_defines() {
    let homes = type_homes();
    // every `fn name` in src/, to keep only method names defined once (a call then means that method)
    let mut defined: BTreeMap<String, usize> = BTreeMap::new();
    let mut texts = Vec::new();
    for module in LAYERS.iter().flat_map(|l| l.iter()) {
        for f in files_of(module) {
            let text = std::fs::read_to_string(&f).unwrap();
            for (i, _) in text.match_indices("fn ") {
                let name: String = text[i + 3..].chars().take_while(|c| is_ident(*c)).collect();
                *defined.entry(name).or_default() += 1;
            }
            texts.push((module.to_string(), f, text));
        }
    }
    let mut violations = Vec::new();
    for (module, f, text) in &texts {
        for (ty, methods) in inherent_methods(text) {
            let Some(home) = homes.get(&ty) else { continue };
            if home == module {
                continue;
            }
            let here = layer_of(module);
            for m in methods.iter().filter(|m| defined.get(*m) == Some(&1)) {
                for (user, g, t) in &texts {
                    if layer_of(user) < here && t.contains(&format!(".{m}(")) {
                        violations.push(format!(
                            "{} calls {ty}::{m}, which {} defines",
                            g.display(),
                            f.display()
                        ));
                    }
                }
            }
        }
    }
    assert!(violations.is_empty(), "{}", violations.join("\n"));
}

#[test]
fn the_readme_is_for_users_and_short() {
    let readme =
        std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("README.md")).unwrap();
    let lines = readme.lines().count();
    assert!(
        lines < 300,
        "README.md has {lines} lines: figures go to docs/benchmarks.md, design to ARCHITECTURE.md"
    );
    for command in ["scripts/start.sh", "scripts/test.sh"] {
        assert!(readme.contains(command), "README.md names {command}");
    }
}

/// The standard library's slice sorts, one compiled copy per element type and ordering: `src/` calls
/// `rules::sort` instead (the WebAssembly module held over a hundred such copies).
#[test]
fn every_sort_goes_through_rules_sort() {
    const STD_SORTS: &[&str] = &[
        ".sort()",
        ".sort_by(",
        ".sort_by_key(",
        ".sort_by_cached_key(",
        ".sort_unstable(",
        ".sort_unstable_by(",
        ".sort_unstable_by_key(",
    ];
    let mut files = Vec::new();
    rust_files(&src(), &mut files);
    let own = src().join("rules").join("sort.rs");
    let mut calls = Vec::new();
    for f in files.iter().filter(|f| **f != own) {
        let text = std::fs::read_to_string(f).unwrap();
        for (n, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or("");
            if let Some(s) = STD_SORTS.iter().find(|s| code.contains(*s)) {
                calls.push(format!("{}:{}: {s}", f.display(), n + 1));
            }
        }
    }
    assert!(
        calls.is_empty(),
        "sort through crate::rules::sort (sort, sort_by, sort_by_key):\n{}",
        calls.join("\n")
    );
}
