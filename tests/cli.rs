//! The `symdyn` binary (native only): generate, eval --state (array and object forms, every --from) against
//! Pinocchio's UR5 values, stats --json, errors (non-zero exit, message on stderr), and the parser's help,
//! version, suggestions and shell completions.
#![cfg(not(target_family = "wasm"))]

mod common;

use serde_json::{json, Value};
use std::path::PathBuf;
use std::process::{Command, Output};

const BIN: &str = env!("CARGO_BIN_EXE_symdyn");

fn root(p: &str) -> String {
    format!("{}/{p}", env!("CARGO_MANIFEST_DIR"))
}

fn run(args: &[&str]) -> Output {
    Command::new(BIN)
        .args(args)
        .output()
        .expect("the symdyn binary runs")
}

fn ok(args: &[&str]) -> String {
    let o = run(args);
    assert!(
        o.status.success(),
        "symdyn {args:?} failed ({:?}): {}",
        o.status,
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).expect("UTF-8 output")
}

fn fails(args: &[&str]) -> String {
    let o = run(args);
    assert!(!o.status.success(), "symdyn {args:?} succeeded");
    assert!(
        o.stdout.is_empty(),
        "symdyn {args:?}: output on stdout on failure"
    );
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(
        err.starts_with("symdyn: "),
        "symdyn {args:?}: stderr {err:?}"
    );
    assert!(!err.contains("panicked"), "symdyn {args:?} panicked: {err}");
    err
}

/// A state file under the test tmp dir.
fn state_file(name: &str, v: &Value) -> PathBuf {
    let p = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-{name}.json"));
    std::fs::write(&p, serde_json::to_string(v).expect("serialises")).expect("writes the state");
    p
}

fn floats(v: &Value) -> Vec<f64> {
    v.as_array()
        .expect("array")
        .iter()
        .map(|x| x.as_f64().expect("number"))
        .collect()
}

fn matrix(v: &Value) -> Vec<Vec<f64>> {
    v.as_array().expect("rows").iter().map(floats).collect()
}

const UR5: &str = "tests/data/reference/urdf/ur5.urdf";

#[test]
fn generate_summarises_the_model() {
    let out = ok(&["generate", &root(UR5)]);
    assert!(out.contains("robot ur5: 6 DOF"), "{out}");
    for j in [
        "shoulder_pan_joint",
        "shoulder_lift_joint",
        "elbow_joint",
        "wrist_1_joint",
        "wrist_2_joint",
        "wrist_3_joint",
    ] {
        assert!(out.contains(j), "{j} missing: {out}");
    }
    assert!(out.contains("P1") && out.contains("H11"), "{out}");
    // bundled robots by name, symbolic
    let out = ok(&["generate", "puma560", "--symbolic"]);
    assert!(out.contains("6 DOF") && out.contains("symbolic"), "{out}");
}

#[test]
fn eval_matches_pinocchio_on_ur5() {
    let fx: common::Fixture = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/reference/fixtures/ur5.json"
    )))
    .expect("fixture parses");
    for (k, s) in fx.states.iter().enumerate() {
        let by_name = |v: &[f64]| -> Value {
            let mut m = serde_json::Map::new();
            for (n, x) in fx.dof_names.iter().zip(v) {
                m.insert(n.clone(), json!(x));
            }
            Value::Object(m)
        };
        let forms = [
            ("array", json!({"q": s.q, "dq": s.dq, "ddq": s.ddq})),
            (
                "object",
                json!({"q": by_name(&s.q), "dq": by_name(&s.dq), "ddq": by_name(&s.ddq)}),
            ),
        ];
        for (kind, v) in forms {
            let path = state_file(&format!("ur5-{k}-{kind}"), &v);
            let path = path.to_str().expect("UTF-8 path");
            for from in [None, Some("graph"), Some("analytic"), Some("reduced")] {
                let urdf = root(UR5);
                let mut args = vec!["eval", urdf.as_str(), "--state", path];
                if let Some(f) = from {
                    args.extend(["--from", f]);
                }
                let out: Value = serde_json::from_str(&ok(&args)).expect("eval prints JSON");
                let ctx = format!("ur5 state {k} {kind} --from {from:?}");
                let names: Vec<String> = out["dof_names"]
                    .as_array()
                    .expect("dof_names")
                    .iter()
                    .map(|x| x.as_str().expect("name").to_string())
                    .collect();
                assert_eq!(names, fx.dof_names, "{ctx}");
                let want_form = match from {
                    Some("graph") => "graph",
                    Some("reduced") => "reduced",
                    _ => "developed",
                };
                assert_eq!(out["form"], want_form, "{ctx}");
                common::assert_vec(&format!("{ctx} tau"), &floats(&out["tau"]), &s.tau);
                common::assert_vec(&format!("{ctx} g"), &floats(&out["g"]), &s.g);
                common::assert_vec(&format!("{ctx} n"), &floats(&out["n"]), &s.n);
                common::assert_mat(&format!("{ctx} M"), &matrix(&out["M"]), &s.m);
                common::assert_mat(&format!("{ctx} C"), &matrix(&out["C"]), &s.c);
            }
        }
    }
}

#[test]
fn eval_object_state_may_omit_joints() {
    // joints left out of an object (and fields left out) are zero: at rest tau = h_G and n = 0
    let v = json!({"q": {"shoulder_lift_joint": 0.5}});
    let p = state_file("ur5-partial", &v);
    let out: Value = serde_json::from_str(&ok(&[
        "eval",
        &root(UR5),
        "--state",
        p.to_str().expect("path"),
    ]))
    .expect("JSON");
    let tau = floats(&out["tau"]);
    let g = floats(&out["g"]);
    common::assert_vec("partial state: tau = g at rest", &tau, &g);
    assert!(
        floats(&out["n"]).iter().all(|x| *x == 0.0),
        "n at rest: {:?}",
        out["n"]
    );
}

#[test]
fn stats_json_parses() {
    for args in [
        vec!["stats", "puma560", "--json"],
        vec!["stats", "puma560", "--symbolic", "--json"],
    ] {
        let v: Value = serde_json::from_str(&ok(&args)).expect("stats --json is JSON");
        assert_eq!(v["dof_names"].as_array().map(Vec::len), Some(6), "{args:?}");
        let phases: Vec<&str> = v["phases"]
            .as_array()
            .expect("phases")
            .iter()
            .map(|p| p["phase"].as_str().expect("phase name"))
            .collect();
        assert_eq!(
            phases,
            ["developed", "trig", "identical", "graph"],
            "{args:?}"
        );
        for p in v["phases"].as_array().expect("phases") {
            for k in ["addends", "mul", "add", "trig"] {
                assert!(p["counts"][k].is_u64(), "{args:?}: {k} in {p}");
            }
        }
        let dev = v["phases"][0]["counts"]["addends"].as_u64().expect("count");
        let trig = v["phases"][1]["counts"]["addends"].as_u64().expect("count");
        assert!(trig < dev, "{args:?}: trig {trig} developed {dev}");
        let outs: Vec<&str> = v["outputs"]
            .as_array()
            .expect("outputs")
            .iter()
            .map(|o| o["output"].as_str().expect("output name"))
            .collect();
        assert_eq!(outs, ["P", "H", "hG", "n", "C", "h"], "{args:?}");
        for o in v["outputs"].as_array().expect("outputs") {
            let c = o["chosen"].as_str().expect("chosen");
            assert!(["closed", "recursive", "mixed"].contains(&c), "{o}");
            assert!(o[c]["mul"].is_u64(), "{o}: the chosen form has counts");
        }
        assert!(v["newton_euler"]["mul"].as_u64().expect("NE mul") > 0);
        // every tolerance's count (tests/approximations.rs checks the values)
        for k in ["cancelled", "equated", "gridded", "rounded", "snapped"] {
            assert!(
                v["approximations"][k].is_u64(),
                "{args:?}: approximations.{k}"
            );
        }
        let exprs = v["expressions"].as_array().expect("expressions");
        assert!(exprs.iter().any(|e| e["name"] == "H11"));
        // without --json: a table
        let text = ok(&args[..args.len() - 1]);
        assert!(
            text.contains("trigonometric identities eliminated"),
            "{text}"
        );
        let cancelled = v["approximations"]["cancelled"].as_u64().expect("count");
        assert!(
            text.contains(&format!("{cancelled} cancelled addends, ")),
            "{text}"
        );
    }
}

#[test]
fn errors_exit_non_zero_with_the_message_on_stderr() {
    let err = fails(&["generate", &root("tests/data/bad/dup_joint.urdf")]);
    assert!(err.contains("\"elbow\""), "{err}");
    let err = fails(&["generate", &root("tests/data/bad/cycle.urdf")]);
    assert!(err.contains("cycle"), "{err}");
    let err = fails(&["generate", "no-such-robot.urdf"]);
    assert!(err.contains("no-such-robot.urdf"), "{err}");
    let err = fails(&["frobnicate"]);
    assert!(err.contains("unknown command"), "{err}");
    let err = fails(&["generate", "puma560", "--bogus"]);
    assert!(err.contains("--bogus"), "{err}");
    let err = fails(&["generate", "puma560", "--max-addends", "x"]);
    assert!(err.contains("max-addends"), "{err}");
    let err = fails(&["eval", "puma560"]);
    assert!(err.contains("--state"), "{err}");
    let bad = state_file("bad-length", &json!({"q": [1, 2]}));
    let err = fails(&["eval", "puma560", "--state", bad.to_str().expect("path")]);
    assert!(err.contains("\"q\"") && err.contains("6 DOF"), "{err}");
    let bad = state_file("bad-name", &json!({"dq": {"joint9": 1.0}}));
    let err = fails(&["eval", "puma560", "--state", bad.to_str().expect("path")]);
    assert!(err.contains("joint9"), "{err}");
    // a 1 MB key is quoted shortly, with its length (the error's line; the model's warnings come before it)
    let key = "k".repeat(1 << 20);
    let error_line = |err: &str| {
        let line = err
            .lines()
            .find(|l| l.contains("state \""))
            .unwrap_or(err)
            .to_string();
        assert!(line.len() < 300, "{}", &line[..line.len().min(400)]);
        line
    };
    let bad = state_file("long-name", &json!({ "dq": { key.as_str(): 1.0 } }));
    let line = error_line(&fails(&[
        "eval",
        "puma560",
        "--state",
        bad.to_str().expect("path"),
    ]));
    assert!(
        line.contains(&format!("({} characters)", 1 << 20)),
        "{line}"
    );
    // a long key with a quote of its own (which shifts what the message takes for quoted) is cut too
    let quote_key = format!("x\"{}", "A".repeat(100_000));
    let bad = state_file("quote-name", &json!({ "dq": { quote_key.as_str(): 1.0 } }));
    let err = fails(&["eval", "puma560", "--state", bad.to_str().expect("path")]);
    let line = err.lines().find(|l| l.contains("AAAA")).unwrap_or(&err);
    assert!(
        line.len() < 1000 && line.contains("characters)"),
        "{}",
        &line[..line.len().min(1200)]
    );
    // a floating base's state with a 1 MB field name under "base"
    let bad = state_file(
        "long-base-field",
        &json!({ "base": { key.as_str(): [0.0] } }),
    );
    let solo = root("tests/data/reference/urdf/solo12.urdf");
    let line = error_line(&fails(&[
        "eval",
        &solo,
        "--floating-base",
        "--state",
        bad.to_str().expect("path"),
    ]));
    assert!(
        line.contains("unknown field") && line.contains(&format!("({} characters)", 1 << 20)),
        "{line}"
    );
    let bad = state_file("bad-value", &json!({"ddq": [1, 2, "x", 4, 5, 6]}));
    let err = fails(&["eval", "puma560", "--state", bad.to_str().expect("path")]);
    assert!(err.contains("ddq"), "{err}");
    let ok_state = state_file("ok", &json!({"q": [0, 0, 0, 0, 0, 0]}));
    let err = fails(&[
        "eval",
        "puma560",
        "--state",
        ok_state.to_str().expect("path"),
        "--from",
        "nowhere",
    ]);
    assert!(err.contains("--from"), "{err}");
    let o = run(&["generate", &root("tests/data/bad/cycle.urdf")]);
    assert_eq!(o.status.code(), Some(2));
}

const G1: &str = "tests/data/reference/urdf/g1.urdf";

#[test]
fn eval_of_the_g1_uses_the_graph_and_matches_pinocchio() {
    let fx: common::Fixture = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/reference/fixtures/g1.json"
    )))
    .expect("fixture parses");
    let s = &fx.states[1];
    // by joint name, so the DOF order does not matter
    let by_name = |v: &[f64]| -> Value {
        let m: serde_json::Map<String, Value> = fx
            .dof_names
            .iter()
            .zip(v)
            .map(|(n, x)| (n.clone(), json!(x)))
            .collect();
        Value::Object(m)
    };
    let path = state_file(
        "g1",
        &json!({"q": by_name(&s.q), "dq": by_name(&s.dq), "ddq": by_name(&s.ddq)}),
    );
    let o = run(&["eval", &root(G1), "--state", path.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(err.contains("evaluating the graph"), "{err}");
    let out: Value = serde_json::from_slice(&o.stdout).expect("JSON");
    assert_eq!(out["form"], "graph");
    let names: Vec<String> = out["dof_names"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap().to_string())
        .collect();
    let fx = fx.reordered(&names);
    let s = &fx.states[1];
    common::assert_vec("g1 eval tau", &floats(&out["tau"]), &s.tau);
    common::assert_vec("g1 eval g", &floats(&out["g"]), &s.g);
    common::assert_mat("g1 eval M", &matrix(&out["M"]), &s.m);
    common::assert_mat("g1 eval C", &matrix(&out["C"]), &s.c);
}

#[test]
fn stats_json_of_the_g1_says_per_expression_whether_developed() {
    let out: Value = serde_json::from_str(&ok(&[
        "stats",
        &root(G1),
        "--json",
        "--max-addends",
        "20000",
    ]))
    .expect("JSON");
    assert_eq!(out["dof"], 29);
    let exprs = out["expressions"].as_array().expect("expressions");
    // H (435) and h_G (29) are attempted, each developed or not with a reason
    assert_eq!(exprs.len(), 435 + 29, "H and hG attempted");
    let find = |n: &str| exprs.iter().find(|e| e["name"] == n).cloned();
    let wrist = find("hG29").expect("hG29 listed");
    assert_eq!(wrist["status"], "developed");
    let waist = find("hG13").expect("hG13 listed");
    assert_eq!(waist["status"], "not developed", "{waist}");
    assert!(
        ["budget", "work"].contains(&waist["reason"].as_str().unwrap()),
        "{waist}"
    );
    assert!(waist["message"].as_str().unwrap().contains("--max-addends"));
    // the C tensor (29^2 * 30 / 2 = 12615 expressions) and P are not materialised
    let nr = out["not_requested"].as_array().expect("not_requested");
    let count = |k: &str| {
        nr.iter()
            .find(|x| x["kind"] == k)
            .map(|x| x["count"].as_u64().unwrap())
    };
    assert_eq!(count("C"), Some(12615));
    assert_eq!(count("P"), Some(29));
    // every output still has its recursion, and it is chosen where no closed form exists
    for o in out["outputs"].as_array().unwrap() {
        assert!(o["recursive"]["mul"].as_u64().unwrap() > 0, "{o}");
        if o["closed"].is_null() {
            assert_eq!(o["chosen"], "recursive", "{o}");
        }
    }
}

#[test]
fn export_works_for_a_101_dof_robot() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let c = dir.join("tiago_dual_cli.c");
    let msg = ok(&[
        "export",
        &root("tests/data/reference/urdf/tiago_dual.urdf"),
        "--lang",
        "c",
        "-o",
        c.to_str().unwrap(),
    ]);
    assert!(msg.contains("wrote"), "{msg}");
    let text = std::fs::read_to_string(&c).expect("C written");
    assert!(text.contains("tiago_dual_inverse_dynamics(const double q[101]"));
    assert!(c.with_extension("h").exists());
}

/// `--base-params`: eval of the UR5 in base parameters (symbolic, and numeric) gives Pinocchio's values; export
/// writes code whose parameters are the base ones; stats lists their definitions.
#[test]
fn base_params_flag_on_eval_export_and_stats() {
    let fx: common::Fixture = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/reference/fixtures/ur5.json"
    )))
    .expect("fixture parses");
    let s = &fx.states[0];
    let path = state_file("ur5-base", &json!({"q": s.q, "dq": s.dq, "ddq": s.ddq}));
    let (urdf, path) = (root(UR5), path.to_str().unwrap().to_string());
    for extra in [&["--symbolic"][..], &[]] {
        let mut args = vec!["eval", &urdf, "--state", &path, "--base-params"];
        args.extend(extra);
        let out: Value = serde_json::from_str(&ok(&args)).unwrap();
        let ctx = format!("ur5 --base-params {extra:?}");
        common::assert_vec(&format!("{ctx} tau"), &floats(&out["tau"]), &s.tau);
        common::assert_mat(&format!("{ctx} M"), &matrix(&out["M"]), &s.m);
    }
    let c = ok(&[
        "export",
        "planar2r",
        "--symbolic",
        "--base-params",
        "--lang",
        "c",
    ]);
    assert!(c.contains("2 DOF, symbolic base parameters."), "{c}");
    // planar 2R, gravity in its plane: 6 base parameters (and g)
    assert!(c.contains("const double params[7]"), "{c}");
    assert!(c.contains("ZZ1R = ZZ1 + 0.25 M2"), "{c}");
    let st = ok(&["stats", "planar2r", "--symbolic", "--base-params"]);
    assert!(st.contains("base parameters: 6 of 20 standard"), "{st}");
    assert!(st.contains("MX1R = MX1 + 0.5 M2"), "{st}");
    assert!(st.contains("Gautier-Khalil's grouping rules"), "{st}");
    // --grouping: the closed-form rules (default) or the rank alone, said per base parameter in --json
    for how in ["rules", "rank"] {
        let j: serde_json::Value = serde_json::from_str(&ok(&[
            "stats",
            "planar2r",
            "--base-params",
            "--json",
            "--grouping",
            how,
        ]))
        .unwrap();
        let b = &j["base_parameters"];
        assert_eq!(b["grouping"], how, "{b}");
        assert_eq!(b["rank"], 6, "{b}");
        for p in b["base"].as_array().unwrap() {
            assert_eq!(p["source"], how, "{p}");
        }
    }
    let o = run(&["stats", "planar2r", "--base-params", "--grouping", "khalil"]);
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert!(err.contains("rules") && err.contains("rank"), "{err}");
}

/// Each command's flags, as README's command table documents them (the CLI's contract).
const FLAGS: &[(&str, &[&str])] = &[
    (
        "generate",
        &[
            "--symbolic",
            "--max-addends",
            "--no-mimic",
            "--develop",
            "--active",
            "--snap-angles",
        ],
    ),
    (
        "stats",
        &[
            "--symbolic",
            "--json",
            "--max-addends",
            "--develop",
            "--base-params",
            "--grouping",
            "--snap-angles",
            "--active",
            "--no-mimic",
        ],
    ),
    ("eval", &["--state", "--from", "--symbolic", "--active"]),
    (
        "export",
        &[
            "--lang",
            "--symbolic",
            "--outputs",
            "--develop",
            "-o",
            "--max-addends",
            "--base-params",
        ],
    ),
    ("trace", &["--symbolic", "--json", "<EXPRESSION>"]),
];

#[test]
fn help_per_subcommand_lists_its_flags() {
    let top = ok(&["--help"]);
    for (cmd, flags) in FLAGS {
        assert!(
            top.contains(cmd),
            "symdyn --help does not list {cmd}: {top}"
        );
        // `symdyn CMD --help`, `symdyn CMD ROBOT --help` (the issue's example) and `symdyn help CMD` agree
        let help = ok(&[cmd, "--help"]);
        assert_eq!(ok(&[cmd, "puma560", "--help"]), help, "{cmd}");
        assert_eq!(ok(&["help", cmd]), help, "{cmd}");
        assert!(help.contains("Usage: symdyn"), "{cmd}: {help}");
        for f in *flags {
            // each flag on a line of its own, described on it or on the lines below before the next flag
            let lines: Vec<&str> = help.lines().map(str::trim).collect();
            let at = lines
                .iter()
                .position(|l| l.starts_with(f))
                .unwrap_or_else(|| panic!("symdyn {cmd} --help: no line for {f}:\n{help}"));
            let described: String = lines[at..]
                .iter()
                .enumerate()
                .take_while(|(k, l)| *k == 0 || !(l.starts_with('-') || l.starts_with('<')))
                .map(|(_, l)| *l)
                .collect::<Vec<_>>()
                .join(" ");
            let words = described.split_whitespace().count();
            assert!(
                words >= 4,
                "symdyn {cmd} --help: {f} undocumented: {described:?}"
            );
        }
    }
    // no command: the help, successfully
    assert_eq!(ok(&[]), top);
    assert!(
        ok(&["export", "--help"]).contains("latex"),
        "--lang's values"
    );
}

#[test]
fn version_prints_the_cargo_version() {
    let want = format!("symdyn {}\n", env!("CARGO_PKG_VERSION"));
    assert_eq!(ok(&["--version"]), want);
    assert_eq!(ok(&["-V"]), want);
}

#[test]
fn mistyped_flags_commands_and_values_get_a_suggestion() {
    let err = fails(&["stats", "puma560", "--jsn"]);
    assert!(
        err.contains("'--jsn'") && err.contains("similar argument exists: '--json'"),
        "{err}"
    );
    let err = fails(&["genrate", "puma560"]);
    assert!(
        err.contains("unknown command") && err.contains("'generate'"),
        "{err}"
    );
    let err = fails(&["export", "puma560", "--lang", "pyhton"]);
    assert!(err.contains("--lang") && err.contains("'python'"), "{err}");
    // a flag of another command is not silently taken
    let err = fails(&["generate", "puma560", "--state", "x.json"]);
    assert!(err.contains("--state"), "{err}");
    assert_eq!(run(&["stats", "puma560", "--jsn"]).status.code(), Some(2));
}

#[test]
fn completions_are_scripts_naming_the_subcommands() {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    for shell in ["bash", "zsh", "fish", "elvish", "powershell"] {
        let script = ok(&["completions", shell]);
        for cmd in ["generate", "stats", "eval", "export", "trace"] {
            assert!(script.contains(cmd), "{shell} completions lack {cmd}");
        }
        assert!(script.contains("snap-angles"), "{shell}: flags");
    }
    // the bash script is valid bash, and completes `symdyn exp` to export (`ex` to excite and export)
    let script = ok(&["completions", "bash"]);
    let file = dir.join("symdyn.bash");
    std::fs::write(&file, &script).expect("writes the script");
    for (word, want) in [
        ("exp", "export"),
        ("ex", "excite export"),
        ("id", "identify"),
    ] {
        let probe = format!(
            "source {}; COMP_WORDS=(symdyn {word}); COMP_CWORD=1; _symdyn symdyn {word} symdyn; echo \"${{COMPREPLY[@]}}\"",
            file.display()
        );
        let o = Command::new("bash")
            .args(["-c", &probe])
            .output()
            .expect("bash runs (the completion script is for it)");
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let mut got: Vec<String> = String::from_utf8_lossy(&o.stdout)
            .split_whitespace()
            .map(String::from)
            .collect();
        got.sort();
        assert_eq!(got.join(" "), want, "completing {word}");
    }
    let err = fails(&["completions", "tcsh"]);
    assert!(err.contains("tcsh") && err.contains("bash"), "{err}");
}

#[test]
fn an_unknown_robot_is_neither_a_file_nor_bundled() {
    let err = fails(&["stats", "nosuchrobot"]);
    let names: Vec<&str> = symdyn::robot::bundled::ROBOTS.iter().map(|r| r.0).collect();
    assert_eq!(
        names,
        ["puma560", "stanford", "rx90", "planar2r"],
        "the bundled robots"
    );
    assert_eq!(
        err.trim_end(),
        "symdyn: nosuchrobot is neither a file nor a bundled robot (puma560, stanford, rx90, planar2r)"
    );
    // a file that exists but cannot be read says why
    let err = fails(&["stats", env!("CARGO_TARGET_TMPDIR")]);
    assert!(err.contains("cannot read"), "{err}");
}

/// `stats` says which of a model's recursions are computed through its base parameters (a symbolic model
/// computes them from its own parameters), and its JSON marks them.
#[test]
fn stats_names_the_recursions_in_base_parameters() {
    for symbolic in [false, true] {
        let mut args = vec!["stats", "puma560"];
        if symbolic {
            args.push("--symbolic");
        }
        let text = ok(&args);
        let line = text
            .lines()
            .find(|l| l.starts_with("recursions computed through the base parameters"))
            .unwrap_or_else(|| panic!("no base-parameter line in:\n{text}"));
        assert!(line.contains(": P"), "symbolic {symbolic}: {line}");
    }
    let v: Value = serde_json::from_str(&ok(&["stats", "puma560", "--json"])).unwrap();
    let p = v["outputs"]
        .as_array()
        .unwrap()
        .iter()
        .find(|o| o["output"] == "P")
        .unwrap();
    assert_eq!(p["in_base_parameters"], true, "{p}");
}

/// `--internal-parameters` where it changes nothing (a numeric model, the URDF's frames) says so on stderr; the
/// parameter map it brings is exported as `internal_parameters` (`--outputs theta`), and asking for that map
/// where there is none is an error naming the output.
#[test]
fn internal_parameters_warn_where_they_change_nothing_and_export_their_map() {
    let robot = root("tests/data/reframed/ur5.urdf");
    for extra in [&[][..], &["--symbolic", "--frames", "urdf"][..]] {
        let mut args = vec!["export", &robot, "--outputs", "hG", "--internal-parameters"];
        args.extend_from_slice(extra);
        let o = run(&args);
        assert!(o.status.success(), "{args:?}");
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.contains("warning: --internal-parameters has no effect"),
            "{args:?}: {err}"
        );
    }
    let code = ok(&[
        "export",
        &robot,
        "--symbolic",
        "--internal-parameters",
        "--outputs",
        "theta",
    ]);
    assert!(
        code.contains("void ur5_internal_parameters(const double params[61], double theta[61])"),
        "{code}"
    );
    let err = fails(&["export", &robot, "--symbolic", "--outputs", "theta"]);
    assert!(err.contains("output theta"), "{err}");
}

/// Base parameters with internal parameters: the model takes the base parameters (no per-body map to write),
/// so the default export has no `internal_parameters` and asking for it is an error, not a crash.
#[test]
fn base_parameters_with_internal_parameters_export_without_a_map() {
    let robot = root("tests/data/reframed/ur5.urdf");
    let flags = ["--symbolic", "--internal-parameters", "--base-params"];
    for lang in ["c", "c-header", "latex", "python"] {
        let mut args = vec!["export", &robot, "--lang", lang];
        args.extend_from_slice(&flags);
        let code = ok(&args);
        assert!(!code.contains("internal_parameters("), "{lang}");
    }
    let mut args = vec!["export", &robot, "--outputs", "theta"];
    args.extend_from_slice(&flags);
    assert!(fails(&args).contains("base parameters"));
    // and the LaTeX document does not take the map, which is code
    let err = fails(&[
        "export",
        &robot,
        "--symbolic",
        "--internal-parameters",
        "--lang",
        "latex",
        "--outputs",
        "theta",
    ]);
    assert!(err.contains("written as code"), "{err}");
}

/// `text` written as `name` under the test tmp dir; its path.
fn urdf_file(name: &str, text: &str) -> String {
    let p = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-{name}.urdf"));
    std::fs::write(&p, text).expect("writes the URDF");
    p.to_str().expect("path").to_string()
}

/// `fails`, with exit code 2 (an error of the input, not a crash: an overflowed stack aborts).
fn refused(args: &[&str]) -> String {
    assert_eq!(run(args).status.code(), Some(2), "symdyn {args:?}");
    fails(args)
}

#[test]
fn deep_or_large_xml_and_long_values_are_short_errors() {
    for depth in [20_000, 200_000] {
        let text = format!(
            "<robot name=\"r\">{}{}</robot>\n",
            "<a>".repeat(depth),
            "</a>".repeat(depth)
        );
        let p = urdf_file(&format!("nested-{depth}"), &text);
        let err = refused(&["generate", &p]);
        assert!(
            err.contains("nesting limit") && err.contains("64") && err.contains("line 1"),
            "{err}"
        );
        let err = refused(&["stats", &p]);
        assert!(err.contains("nesting limit"), "{err}");
    }
    let p = urdf_file(
        "elements",
        &format!("<robot name=\"r\">{}</robot>\n", "<a/>".repeat(300_000)),
    );
    let err = refused(&["generate", &p]);
    assert!(err.contains("element-count limit"), "{err}");
    // a 1 MB attribute value is quoted by its start and length
    let planar = std::fs::read_to_string(root("robots/planar2r.urdf")).expect("planar2r");
    let numbers = vec!["0.1"; 1 << 18].join(" ");
    let text = planar.replacen(
        "<origin xyz=\"0.5 0 0\"",
        &format!("<origin xyz=\"{numbers}\""),
        1,
    );
    assert_ne!(text, planar);
    let err = refused(&["generate", &urdf_file("long-xyz", &text)]);
    assert!(err.chars().count() < 300, "{} characters", err.len());
    assert!(
        err.contains("xyz") && err.contains(&format!("…\" ({} characters)", numbers.len())),
        "{err}"
    );
}

/// Warnings (here an rpy angle written 1.5708) go to stderr in every command that reads a robot; stdout holds only
/// the output.
#[test]
fn warnings_are_on_stderr_not_stdout() {
    let planar = std::fs::read_to_string(root("robots/planar2r.urdf")).expect("planar2r");
    let text = planar.replacen("rpy=\"1.5707963267948966 0 0\"", "rpy=\"1.5708 0 0\"", 1);
    assert_ne!(text, planar);
    let p = urdf_file("near-right-angle", &text);
    let state = state_file(
        "near-right-angle",
        &json!({"q": [0.1, 0.2], "dq": [0.3, 0.4], "ddq": [0.5, 0.6]}),
    );
    let state = state.to_str().expect("UTF-8 path");
    // identification reads a recording of the UR5: its URDF with one rpy angle written 1.5708
    let ur5 = std::fs::read_to_string(root(UR5)).expect("ur5");
    let ur5_near = ur5.replacen("rpy=\"0.0 1.57079632679 0.0\"", "rpy=\"0.0 1.5708 0.0\"", 1);
    assert_ne!(ur5_near, ur5);
    let ur5_near = urdf_file("ur5-near-right-angle", &ur5_near);
    let data = root("tests/data/identify/ur5_train.csv");
    let cases: [(&str, Vec<&str>, &str); 7] = [
        ("generate", vec![&p], "base_joint"),
        ("stats", vec![&p], "base_joint"),
        ("export", vec![&p], "base_joint"),
        ("eval", vec![&p, "--state", state], "base_joint"),
        ("trace", vec![&p, "H11"], "base_joint"),
        ("excite", vec![&p], "base_joint"),
        (
            "identify",
            vec![&ur5_near, "--data", &data],
            "shoulder_lift_joint",
        ),
    ];
    for (cmd, rest, joint) in cases {
        let mut args = vec![cmd];
        args.extend(rest);
        let o = run(&args);
        assert!(
            o.status.success(),
            "{cmd}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let out = String::from_utf8_lossy(&o.stdout);
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(
            err.starts_with("symdyn: warning: 1 rpy angles are near a multiple of pi/2")
                && err.contains(&format!("joint \"{joint}\" <origin> rpy[")),
            "{cmd}: stderr {err}"
        );
        // (identify's JSON has a "warnings" field of its own: the poorly identified parameters)
        assert!(
            (cmd == "identify" || !out.contains("warning")) && !out.contains("near a multiple"),
            "{cmd}: stdout {out}"
        );
    }
    // generate's summary is the same as without the warning, up to the counts the unsnapped angle changes
    let o = run(&["generate", &p]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert!(out.starts_with("robot planar2r: 2 DOF, 2 moving bodies, numeric mode\n  q1 = joint1 (Revolute)\n  q2 = joint2 (Revolute)\nphase 1, Newton-Euler graph: "), "{out}");
    let exact = ok(&["generate", "planar2r"]);
    assert_eq!(out.lines().count(), exact.lines().count(), "{out}\n{exact}");
}

/// `symdyn eval` of a closed chain against Pinocchio's constrained dynamics (tests/data/fixtures/loops): from
/// guesses a few degrees off, the completed state, the driven torques that made Pinocchio's accelerations
/// (zero at the passive joints) and sigma = Pinocchio's multipliers in world components, row by row (symdyn's
/// rows are p1 - p2 with P = tau_tree - J^T sigma; Pinocchio's M q'' + h = tau + Jc^T lambda_c, lambda_c the
/// force on link1: sigma = R1 lambda_c).
#[test]
fn eval_of_a_closed_chain_matches_pinocchio() {
    for name in ["fourbar", "slider_crank", "spatial", "delta"] {
        let fx: Value = serde_json::from_str(
            &std::fs::read_to_string(root(&format!("tests/data/fixtures/loops/{name}.json")))
                .expect("fixture"),
        )
        .expect("fixture parses");
        let urdf = root(&format!("tests/data/loops/{name}.urdf"));
        let states = fx["states"].as_array().expect("states");
        assert!(!states.is_empty(), "{name}: fixture states");
        for (k, st) in states.iter().enumerate() {
            let ctx = format!("{name} state {k}");
            let state = json!({ "q": st["q_guess"], "dq": st["dq"], "ddq": st["ddq"] });
            let path = state_file(&format!("loops-{name}-{k}"), &state);
            let out: Value =
                serde_json::from_str(&ok(&["eval", &urdf, "--state", path.to_str().unwrap()]))
                    .expect("eval prints JSON");
            let names: Vec<String> = out["dof_names"]
                .as_array()
                .expect("dof_names")
                .iter()
                .map(|v| v.as_str().unwrap().to_owned())
                .collect();
            let want = |key: &str, j: &str| {
                st[key][j]
                    .as_f64()
                    .unwrap_or_else(|| panic!("{ctx}: {key}[{j}]"))
            };
            let near = |what: String, got: f64, want: f64, scale: f64, tol: f64| {
                assert!(
                    (got - want).abs() <= tol * scale.max(1.0),
                    "{ctx} {what}: got {got}, want {want}"
                );
            };
            let scale = |key: &str| {
                st[key]
                    .as_object()
                    .unwrap()
                    .values()
                    .map(|v| v.as_f64().unwrap().abs())
                    .fold(0.0, f64::max)
            };
            for (i, j) in names.iter().enumerate() {
                near(
                    format!("q[{j}]"),
                    out["q"][i].as_f64().unwrap(),
                    want("q", j),
                    1.0,
                    1e-10,
                );
                near(
                    format!("dq[{j}]"),
                    out["dq"][i].as_f64().unwrap(),
                    want("dq", j),
                    scale("dq"),
                    1e-9,
                );
                near(
                    format!("ddq[{j}]"),
                    out["ddq"][i].as_f64().unwrap(),
                    want("ddq", j),
                    scale("ddq"),
                    1e-9,
                );
                let tau = out["tau"][i].as_f64().unwrap();
                match st["tau_active"].get(j) {
                    Some(t) => near(
                        format!("P[{j}]"),
                        tau,
                        t.as_f64().unwrap(),
                        scale("tau_active"),
                        1e-9,
                    ),
                    None => assert_eq!(tau, 0.0, "{ctx}: P at the passive joint {j}"),
                }
            }
            let rows = out["constraint_rows"].as_array().expect("rows");
            assert_eq!(
                rows,
                fx["constraint_rows"].as_array().unwrap(),
                "{ctx}: rows"
            );
            for (r, row) in rows.iter().enumerate() {
                let row = row.as_str().unwrap();
                near(
                    format!("sigma[{row}]"),
                    out["sigma"][r].as_f64().unwrap(),
                    want("lambda_pinocchio_world", row),
                    scale("lambda_pinocchio_world"),
                    1e-9,
                );
            }
        }
    }
}

/// The chosen form's mul + add of P, H, h_G, n, h and C for the bundled robots is at most the figure
/// docs/benchmarks.md states ("Closed form against recursion, per output": closed · recursive, the chosen one in
/// bold). mul + add is the counting rule's comparison, so a trade between the two is not a regression.
#[test]
fn stats_counts_are_at_most_the_documented_figures() {
    let doc = std::fs::read_to_string(root("docs/benchmarks.md")).expect("docs/benchmarks.md");
    let table = doc
        .split("### Closed form against recursion, per output")
        .nth(1)
        .expect("the table's section")
        .split("\n### ")
        .next()
        .unwrap();
    let outputs = ["P", "H", "hG", "n", "h", "C"];
    let mut checked = 0;
    for (row, args) in [
        ("PUMA 560 numeric", vec!["puma560"]),
        ("PUMA 560 symbolic", vec!["puma560", "--symbolic"]),
        ("Stanford arm", vec!["stanford"]),
        ("RX-90", vec!["rx90"]),
    ] {
        let line = table
            .lines()
            .find(|l| l.starts_with(&format!("| {row} |")))
            .unwrap_or_else(|| panic!("docs/benchmarks.md: no row {row}"));
        let mut a = vec!["stats"];
        a.extend(&args);
        a.push("--json");
        let stats: Value = serde_json::from_str(&ok(&a)).expect("stats prints JSON");
        let cells: Vec<&str> = line.split('|').map(str::trim).skip(2).collect();
        for (out, cell) in outputs.iter().zip(&cells) {
            // an empty cell is an output the table leaves out; a figure is the chosen one, in bold
            if cell.is_empty() {
                continue;
            }
            let bold = cell
                .split("**")
                .nth(1)
                .unwrap_or_else(|| panic!("{row} {out}: no figure in bold in {cell:?}"));
            let (mul, add) = bold.split_once('/').expect("mul/add");
            let doc_cost: u64 =
                mul.trim().parse::<u64>().unwrap() + add.trim().parse::<u64>().unwrap();
            let o = stats["outputs"]
                .as_array()
                .unwrap()
                .iter()
                .find(|o| o["output"] == *out)
                .unwrap_or_else(|| panic!("{row}: no output {out} in stats"));
            let chosen = o["chosen"].as_str().unwrap();
            let c = &o[chosen];
            let cost = c["mul"].as_u64().unwrap() + c["add"].as_u64().unwrap();
            assert!(
                cost <= doc_cost,
                "{row} {out}: {chosen} {}/{} (mul + add {cost}) is more than the documented {bold} ({doc_cost})",
                c["mul"],
                c["add"]
            );
            checked += 1;
        }
    }
    assert!(checked >= 16, "only {checked} documented figures found");
}

#[derive(serde::Deserialize)]
struct MotionState {
    q: Vec<f64>,
    dq: Vec<f64>,
    ddq: Vec<f64>,
    tau: Vec<f64>,
    dtau_dq: Vec<Vec<f64>>,
    dtau_dv: Vec<Vec<f64>>,
    tau_fd: Vec<f64>,
    ddq_fd: Vec<f64>,
}

#[derive(serde::Deserialize)]
struct MotionFixture {
    states: Vec<MotionState>,
}

/// eval's tau, dtau_dq and dtau_ddq against a motion fixture's (Pinocchio's rnea and computeRNEADerivatives).
fn assert_tau_and_derivatives(ctx: &str, out: &Value, s: &MotionState) {
    common::assert_vec(&format!("{ctx} tau"), &floats(&out["tau"]), &s.tau);
    common::assert_mat(
        &format!("{ctx} dtau_dq"),
        &matrix(&out["dtau_dq"]),
        &s.dtau_dq,
    );
    common::assert_mat(
        &format!("{ctx} dtau_ddq"),
        &matrix(&out["dtau_ddq"]),
        &s.dtau_dv,
    );
}

/// The same on a floating base (Solo-12 with Pinocchio's free-flyer, tests/data/fixtures/motion): `--derivatives`
/// gives computeRNEADerivatives' dtau/dq and dtau/dv, a state with "tau" gives aba's accelerations.
#[test]
fn eval_derivatives_and_forward_dynamics_match_pinocchio_on_a_floating_base() {
    let fx: MotionFixture = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/fixtures/motion/solo12_floating.json"
    )))
    .expect("fixture parses");
    let urdf = root("tests/data/reference/urdf/solo12.urdf");
    assert!(!fx.states.is_empty());
    for (k, s) in fx.states.iter().enumerate() {
        let ctx = format!("solo12 floating state {k}");
        // the base's pose, twist and acceleration under "base", the joints' after them
        let base = json!({
            "position": s.q[..3], "quaternion": s.q[3..7],
            "velocity": s.dq[..6], "acceleration": s.ddq[..6],
        });
        let path = state_file(
            &format!("solo12-motion-{k}"),
            &json!({"base": base, "q": s.q[7..], "dq": s.dq[6..], "ddq": s.ddq[6..]}),
        );
        let out: Value = serde_json::from_str(&ok(&[
            "eval",
            &urdf,
            "--floating-base",
            "--no-mimic",
            "--state",
            path.to_str().expect("path"),
            "--derivatives",
        ]))
        .expect("JSON");
        assert_tau_and_derivatives(&ctx, &out, s);
        // the forward dynamics takes the joints' forces (the base is not driven: Pinocchio's are 0 there)
        assert!(
            s.tau_fd[..6].iter().all(|&x| x == 0.0),
            "{ctx}: an undriven base"
        );
        let base = json!({"position": s.q[..3], "quaternion": s.q[3..7], "velocity": s.dq[..6]});
        let path = state_file(
            &format!("solo12-fd-{k}"),
            &json!({"base": base, "q": s.q[7..], "dq": s.dq[6..], "tau": s.tau_fd[6..]}),
        );
        let out: Value = serde_json::from_str(&ok(&[
            "eval",
            &urdf,
            "--floating-base",
            "--no-mimic",
            "--state",
            path.to_str().expect("path"),
        ]))
        .expect("JSON");
        common::assert_vec(&format!("{ctx} ddq"), &floats(&out["ddq"]), &s.ddq_fd);
    }
}

/// A closed chain's `eval` with "tau" (tests/data/fixtures/loops): from guesses a few degrees off and the driven
/// joints' torques (the passive joints' entries 1000, which are not read), the closed state and Pinocchio's
/// constrained accelerations.
#[test]
fn eval_of_a_closed_chain_with_tau_gives_pinocchios_accelerations() {
    for name in ["fourbar", "slider_crank", "spatial", "delta"] {
        let fx: Value = serde_json::from_str(
            &std::fs::read_to_string(root(&format!("tests/data/fixtures/loops/{name}.json")))
                .expect("fixture"),
        )
        .expect("JSON");
        let urdf = root(&format!("tests/data/loops/{name}.urdf"));
        let passive: Vec<String> = fx["passive"]
            .as_array()
            .expect("passive")
            .iter()
            .map(|v| v.as_str().unwrap().to_owned())
            .collect();
        let states = fx["states"].as_array().expect("states");
        assert!(!states.is_empty(), "{name}: fixture states");
        for (k, st) in states.iter().enumerate() {
            let ctx = format!("{name} state {k}");
            let mut tau = st["tau_active"].as_object().expect("tau_active").clone();
            for p in &passive {
                tau.insert(p.clone(), json!(1000.0));
            }
            let state = json!({ "q": st["q_guess"], "dq": st["dq"], "tau": tau });
            let path = state_file(&format!("loops-fd-{name}-{k}"), &state);
            let out: Value =
                serde_json::from_str(&ok(&["eval", &urdf, "--state", path.to_str().unwrap()]))
                    .expect("eval prints JSON");
            let names: Vec<String> = out["dof_names"]
                .as_array()
                .expect("dof_names")
                .iter()
                .map(|v| v.as_str().unwrap().to_owned())
                .collect();
            let want: Vec<f64> = names
                .iter()
                .map(|j| st["ddq"][j].as_f64().unwrap())
                .collect();
            common::assert_vec(&format!("{ctx} ddq"), &floats(&out["ddq"]), &want);
            let q_closed: Vec<f64> = names.iter().map(|j| st["q"][j].as_f64().unwrap()).collect();
            common::assert_vec(&format!("{ctx} q"), &floats(&out["q"]), &q_closed);
        }
    }
}

#[test]
fn eval_derivatives_and_forward_dynamics_match_pinocchio_on_ur5() {
    let fx: MotionFixture = serde_json::from_str(include_str!(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/data/fixtures/motion/ur5.json"
    )))
    .expect("fixture parses");
    let urdf = root(UR5);
    assert!(!fx.states.is_empty());
    for (k, s) in fx.states.iter().enumerate() {
        let path = state_file(
            &format!("ur5-motion-{k}"),
            &json!({"q": s.q, "dq": s.dq, "ddq": s.ddq}),
        );
        for from in ["graph", "analytic"] {
            let out: Value = serde_json::from_str(&ok(&[
                "eval",
                &urdf,
                "--state",
                path.to_str().expect("path"),
                "--from",
                from,
                "--derivatives",
            ]))
            .expect("JSON");
            let ctx = format!("ur5 state {k} --from {from}");
            assert_tau_and_derivatives(&ctx, &out, s);
            assert!(
                out.get("ddq").is_none(),
                "{ctx}: ddq only for a state with tau"
            );
        }
        // tau instead of ddq: the forward dynamics' ddq, and tau back
        let path = state_file(
            &format!("ur5-fd-{k}"),
            &json!({"q": s.q, "dq": s.dq, "tau": s.tau_fd}),
        );
        let out: Value = serde_json::from_str(&ok(&[
            "eval",
            &urdf,
            "--state",
            path.to_str().expect("path"),
        ]))
        .expect("JSON");
        common::assert_vec(
            &format!("ur5 state {k} ddq"),
            &floats(&out["ddq"]),
            &s.ddq_fd,
        );
        common::assert_vec(
            &format!("ur5 state {k} tau back"),
            &floats(&out["tau"]),
            &s.tau_fd,
        );
    }
    // both ddq and tau: which is meant is not guessed
    let both = state_file(
        "ur5-both",
        &json!({"q": vec![0.0; 6], "ddq": vec![0.0; 6], "tau": vec![0.0; 6]}),
    );
    let err = fails(&["eval", &urdf, "--state", both.to_str().expect("path")]);
    assert!(
        err.contains("either \"ddq\"") && err.contains("\"tau\""),
        "{err}"
    );
    let short = state_file("ur5-short-tau", &json!({"q": vec![0.0; 6], "tau": [1.0]}));
    let err = fails(&["eval", &urdf, "--state", short.to_str().expect("path")]);
    assert!(
        err.contains("\"tau\"") && err.contains("1 entries"),
        "{err}"
    );
    // the outputs by name, and an unknown one listed with them
    let c = ok(&["export", &urdf, "--lang", "c", "--outputs", "dP,FD"]);
    assert!(c.contains("_inverse_dynamics_derivatives(const double q[6], const double dq[6], const double ddq[6], double dtau_dq[36], double dtau_ddq[36])"));
    assert!(c.contains("_forward_dynamics(const double q[6], const double dq[6], const double tau[6], double ddq[6])"));
    let err = fails(&["export", &urdf, "--outputs", "dp"]);
    assert!(err.contains("dP, FD"), "{err}");
    // FD's entries are quotients, code only; dP's are expressions the LaTeX document lists (checked against
    // Pinocchio in tests/derivative_entries.rs)
    let err = fails(&["export", &urdf, "--lang", "latex", "--outputs", "FD"]);
    assert!(err.contains("output FD is written as code"), "{err}");
    let tex = ok(&["export", "planar2r", "--lang", "latex", "--outputs", "dP"]);
    assert!(
        tex.contains("\\frac{\\partial P_{2}}{\\partial \\dot{q}_{1}} &= "),
        "{tex}"
    );
    let st = ok(&["stats", "planar2r", "--develop", "dP1/dq2", "--json"]);
    assert!(st.contains("\"name\": \"dP1/dq2\""), "{st}");
}

/// A state file with the text given (not re-serialised, so that a duplicate key stays in it).
fn state_text(name: &str, text: &str) -> String {
    let p = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("cli-{name}.json"));
    std::fs::write(&p, text).expect("writes the state");
    p.to_str().expect("path").to_owned()
}

/// States, lists and paths a user can get wrong are refused with a message saying what: a state that is no
/// object, has an unknown or a repeated key; a result past double precision (JSON would print null); a
/// friction list with "none" in it or an empty entry, an output list with an empty entry; a C file's path
/// that is its header's.
#[test]
fn malformed_states_lists_and_paths_are_refused_with_what_is_wrong() {
    for (name, text, said) in [
        ("array", "[]", "expected an object"),
        ("typo", r#"{"qq": [1, 0]}"#, "unknown key \"qq\""),
        (
            "twice",
            r#"{"q": [1, 0], "q": [0, 0]}"#,
            "key \"q\" given twice",
        ),
    ] {
        let err = fails(&["eval", "planar2r", "--state", &state_text(name, text)]);
        assert!(err.contains(said), "{name}: {err}");
    }
    let huge = state_text("overflow", r#"{"dq": [1e200, 1e200]}"#);
    let err = fails(&["eval", "planar2r", "--state", &huge]);
    assert!(
        err.contains("tau[0]") && err.contains("not finite"),
        "{err}"
    );
    let big_tau = state_text("big-tau", r#"{"tau": [1e308, -1e308]}"#);
    let err = fails(&["eval", "planar2r", "--state", &big_tau]);
    assert!(
        err.contains("overflows double precision") && !err.contains("singular"),
        "{err}"
    );
    let err = fails(&["generate", "planar2r", "--friction", "none,viscous"]);
    assert!(err.contains("\"none\" stands alone"), "{err}");
    let err = fails(&["generate", "planar2r", "--friction", ","]);
    assert!(err.contains("empty friction term"), "{err}");
    let err = fails(&["export", "planar2r", "--outputs", "P,,H"]);
    assert!(err.contains("empty output name"), "{err}");
    let d = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli-header-path");
    std::fs::create_dir_all(&d).expect("dir");
    let h = d.join("foo.h");
    let err = fails(&[
        "export",
        "planar2r",
        "--lang",
        "c",
        "-o",
        h.to_str().expect("path"),
    ]);
    assert!(
        err.contains("would be the same file") && !h.exists(),
        "{err}"
    );
}

/// A `<mimic>` on a fixed joint has nothing to copy the motion to: it is ignored with a warning, so TALOS (whose
/// gripper joints are fixed and mimic their gripper's) reads with the mimic joints honoured, as without them.
#[test]
fn a_mimic_on_a_fixed_joint_is_ignored_with_a_warning() {
    let talos = root("tests/data/reference/urdf/talos_reduced.urdf");
    let o = run(&["generate", &talos]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(
        err.matches("<mimic> on a fixed joint, which does not move (ignored)")
            .count(),
        12,
        "{err}"
    );
    assert!(err.contains("\"gripper_left_inner_double_joint\""), "{err}");
    let without = ok(&["generate", &talos, "--no-mimic"]);
    assert_eq!(String::from_utf8_lossy(&o.stdout), without);
}
