//! The crate's layering: `src/` has at most 14 top-level entries, and each top-level module refers (by
//! `crate::` paths, in code, docs and tests alike) only to the modules before it in `LAYERS`, so there is no
//! cycle among them. A new module takes its place in this list and in ARCHITECTURE.md.

use std::collections::BTreeSet;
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

/// The top-level module names a source text refers to by `crate::name` or inside `crate::{...}`.
fn referenced(text: &str, tops: &BTreeSet<String>) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    let mut rest = text;
    while let Some(i) = rest.find("crate::") {
        rest = &rest[i + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            // names at the group's first level
            let mut depth = 0;
            let mut word = String::new();
            let mut at_start = true;
            for c in group.chars() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => at_start = true,
                    c if c.is_alphanumeric() || c == '_' => {
                        if at_start && depth == 0 {
                            word.push(c);
                        }
                        continue;
                    }
                    _ => {}
                }
                if !word.is_empty() {
                    if tops.contains(&word) {
                        out.insert(std::mem::take(&mut word));
                    }
                    word.clear();
                    at_start = false;
                }
            }
        } else {
            let name: String = rest
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            if tops.contains(&name) {
                out.insert(name);
            }
        }
    }
    out
}

fn top_level() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(src())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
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
fn modules_use_only_the_layers_before_them() {
    let tops: BTreeSet<String> = LAYERS
        .iter()
        .flat_map(|l| l.iter().map(|s| s.to_string()))
        .collect();
    let mut violations = Vec::new();
    for (depth, layer) in LAYERS.iter().enumerate() {
        let below: BTreeSet<&str> = LAYERS[..depth]
            .iter()
            .flat_map(|l| l.iter().copied())
            .collect();
        for module in *layer {
            let mut files = Vec::new();
            rust_files(&src().join(module), &mut files);
            rust_files(&src().join(format!("{module}.rs")), &mut files);
            assert!(!files.is_empty(), "no source for module {module}");
            for f in files {
                let text = std::fs::read_to_string(&f).unwrap();
                for used in referenced(&text, &tops) {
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
