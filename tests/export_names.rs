//! Hostile names: a robot whose robot, link and joint names hold quotes, `*/`, newlines, `<script>`, C keywords
//! exports to every target; the C compiles with -Wall -Wextra -Werror, Rust compiles, Python and JS parse, Octave
//! loads the file; URDF text appears only inside comments, escaped.
#![cfg(not(target_family = "wasm"))]

mod common;

use std::path::Path;
use std::process::Command;
use symdyn::export::{self, names, ExportOptions, Target};
use symdyn::{generate, reduce, Model, Options, ReduceOptions};

fn model(urdf: &str) -> Model {
    reduce(
        &generate(urdf, &Options::default()).unwrap(),
        &ReduceOptions::default(),
    )
    .unwrap()
}

fn ok(cmd: &mut Command, what: &str) {
    let o = cmd.output().unwrap_or_else(|e| panic!("{what}: {e}"));
    assert!(
        o.status.success(),
        "{what} failed:\n{}\n{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

/// Comment-free text of a C file: nothing of the URDF names may survive outside comments.
fn strip_c_comments(s: &str) -> String {
    let mut out = String::new();
    let mut rest = s;
    while let Some(i) = rest.find("/*") {
        out.push_str(&rest[..i]);
        let j = rest[i + 2..].find("*/").expect("comment closed") + i + 4;
        rest = &rest[j..];
    }
    out.push_str(rest);
    out
}

fn check_all(label: &str, urdf: &str) {
    let m = model(urdf);
    let d = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("target/export-tests/names")
        .join(label);
    std::fs::create_dir_all(&d).unwrap();
    let e = |t| export::export(&m, t, &ExportOptions::default()).unwrap();
    let prefix = names::prefix(&m.robot.name);
    assert!(prefix
        .chars()
        .all(|c| c.is_ascii_alphanumeric() || c == '_'));
    assert!(!prefix.starts_with(|c: char| c.is_ascii_digit()) && !names::is_reserved(&prefix));

    let (c, h) = (e(Target::C), e(Target::CHeader));
    for (name, text) in [("c", &c), ("h", &h)] {
        let code = strip_c_comments(text);
        for bad in ["<script", "return 0", "\"quoted", "onerror"] {
            assert!(
                !code.contains(bad),
                "{label} {name}: `{bad}` outside a comment"
            );
        }
        // exactly the header comment: one opener, one closer
        assert_eq!(text.matches("/*").count(), text.matches("*/").count());
    }
    std::fs::write(d.join(export::c::header_name(&m)), &h).unwrap();
    std::fs::write(d.join("dynamics.c"), &c).unwrap();
    if common::have_tool("gcc") {
        ok(
            Command::new("gcc").current_dir(&d).args([
                "-std=c99",
                "-Wall",
                "-Wextra",
                "-Werror",
                "-pedantic",
                "-c",
                "dynamics.c",
            ]),
            &format!("gcc {label}"),
        );
    }
    std::fs::write(d.join("dynamics.rs"), e(Target::Rust)).unwrap();
    if common::have_tool("rustc") {
        ok(
            Command::new("rustc").current_dir(&d).args([
                "--edition",
                "2021",
                "--crate-type",
                "lib",
                "-D",
                "warnings",
                "dynamics.rs",
            ]),
            &format!("rustc {label}"),
        );
    }
    std::fs::write(d.join("dynamics.mjs"), e(Target::Js)).unwrap();
    if common::have_tool("node") {
        ok(
            Command::new("node")
                .current_dir(&d)
                .args(["--check", "dynamics.mjs"]),
            &format!("node --check {label}"),
        );
    }
    assert!(e(Target::Ts).contains("export function inverse_dynamics("));
    for (t, f) in [(Target::Python, "plain.py"), (Target::Numpy, "np_mod.py")] {
        std::fs::write(d.join(f), e(t)).unwrap();
        if common::have_tool("python3") {
            ok(
                Command::new("python3")
                    .current_dir(&d)
                    .args(["-c", &format!("import ast; ast.parse(open('{f}').read())")]),
                &format!("python parse {label} {f}"),
            );
        }
    }
    let mname = export::matlab::function_name(&m);
    std::fs::write(d.join(format!("{mname}.m")), e(Target::Matlab)).unwrap();
    if common::have_tool("octave-cli") {
        let n = m.dof();
        ok(
            Command::new("octave-cli").current_dir(&d).args([
                "--no-gui",
                "--norc",
                "--quiet",
                "--eval",
                &format!("d = {mname}(); g = d.gravity(zeros({n}, 1)); assert(numel(g) == {n});"),
            ]),
            &format!("octave {label}"),
        );
    }
    let tex = e(Target::Latex);
    let body = tex.split_once('\n').map_or("", |x| x.1);
    assert!(
        !body.contains("<script") && !body.contains("<img"),
        "{label}: LaTeX text escaped"
    );
    assert!(
        tex.lines().next().unwrap().starts_with("% "),
        "one comment line"
    );
}

#[test]
fn hostile_names_export_everywhere() {
    check_all("hostile", include_str!("data/hostile_names.urdf"));
}

#[test]
fn robot_and_joint_names_can_be_anything() {
    let base = include_str!("../robots/planar2r.urdf");
    let start = base.find("<robot name=\"").unwrap() + 13;
    let end = start + base[start..].find('"').unwrap();
    for (i, name) in [
        "int",
        "42",
        "_",
        "r\u{e9}bot \u{2028} line",
        "a*/b/*c??/",
        "%{ #{ \\",
        "end function",
    ]
    .iter()
    .enumerate()
    {
        let esc = name
            .replace('&', "&amp;")
            .replace('"', "&quot;")
            .replace('<', "&lt;");
        let urdf = format!("{}{esc}{}", &base[..start], &base[end..]);
        // the joint names too
        let urdf = urdf
            .replace("name=\"joint1\"", "name=\"*/ joint&#10;1 \\\"")
            .replace("name=\"joint2\"", "name=\"return\"");
        check_all(&format!("name{i}"), &urdf);
    }
}
