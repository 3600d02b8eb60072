//! Identification from a recording, on synthetic recordings made from Pinocchio (scripts/make_ident_fixtures.py:
//! rnea of the UR5 plus known motor inertia and friction and Gaussian noise): the estimates agree with the true
//! base parameters within their standard deviations, the friction is recovered, the prediction on a second
//! trajectory is at the noise level; the joint terms of the model by hand (P - P_rigid) and in exported code;
//! `excite` beats a random trajectory of the same bounds; bad CSVs give errors naming row and column.
#![cfg(not(target_family = "wasm"))]

mod common;

use serde_json::Value;
use std::process::Command;
use symdyn::identify::estimate::{estimate, read_csv, Estimation};
use symdyn::robot::JointTerms;
use symdyn::{generate_graph, Form, Options, State};

const BIN: &str = env!("CARGO_BIN_EXE_symdyn");

fn root(p: &str) -> String {
    format!("{}/{p}", env!("CARGO_MANIFEST_DIR"))
}

fn all_terms() -> JointTerms {
    JointTerms {
        armature: true,
        viscous: true,
        coulomb: true,
        offset: true,
    }
}

fn ur5(terms: JointTerms) -> symdyn::Model {
    let urdf = std::fs::read_to_string(root("tests/data/reference/urdf/ur5.urdf")).unwrap();
    generate_graph(
        &urdf,
        &Options {
            joint_terms: terms,
            ..Options::default()
        },
    )
    .unwrap()
}

fn truth() -> Value {
    serde_json::from_str(
        &std::fs::read_to_string(root("tests/data/identify/ur5_truth.json")).unwrap(),
    )
    .unwrap()
}

/// The UR5 identified from the training recording, validated on the test recording; with the true base
/// parameters (the URDF's inertial parameters and the script's joint terms, grouped by the definitions).
fn identified() -> (Estimation, Vec<f64>) {
    let model = ur5(all_terms());
    let joints = model.dof_names();
    let t = truth();
    let tj: Vec<String> = t["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_str().unwrap().to_string())
        .collect();
    assert_eq!(joints, tj, "DOF order = Pinocchio's");
    let read = |f: &str| {
        let text = std::fs::read_to_string(root(&format!("tests/data/identify/{f}"))).unwrap();
        read_csv(&text, &joints, f, true).unwrap()
    };
    let (train, test) = (read("ur5_train.csv"), read("ur5_test.csv"));
    let id = symdyn::identify::identify(&model).unwrap();
    // the standard parameters with the true joint terms in place of the URDF's (zero) ones
    let mut theta = id.values.clone();
    for (k, name) in id.params.iter().enumerate() {
        for kind in JointTerms::NAMES {
            if let Some(j) = name
                .strip_prefix(kind)
                .and_then(|d| d.parse::<usize>().ok())
            {
                theta[k] = t[kind][j - 1].as_f64().unwrap();
            }
        }
    }
    let e = estimate(&model, &id, &train, Some(&test)).unwrap();
    (e, id.base_values(&theta))
}

#[test]
fn estimates_agree_with_the_true_base_parameters_within_their_standard_deviations() {
    let (e, truth) = identified();
    assert_eq!(e.base_parameters.len(), truth.len());
    let mut within2 = 0;
    for (p, &t) in e.base_parameters.iter().zip(&truth) {
        let z = (p.value - t) / p.std;
        assert!(
            z.abs() < 4.5,
            "{}: {} vs true {t} (std {}, {z:.2} sigma)",
            p.name,
            p.value,
            p.std
        );
        if z.abs() <= 2.0 {
            within2 += 1;
        }
    }
    let share = within2 as f64 / truth.len() as f64;
    // about 95 % of normal errors lie within 2 sigma; 58 parameters allow some spread
    assert!(share >= 0.88, "only {:.1} % within 2 sigma", 100.0 * share);
    assert!(e.condition_number.is_finite() && e.condition_number > 1.0);
}

#[test]
fn friction_is_recovered() {
    let (e, _) = identified();
    let t = truth();
    for kind in ["Fv", "Fc"] {
        for j in 0..6 {
            let name = format!("{kind}{}", j + 1);
            let p = e
                .base_parameters
                .iter()
                .find(|p| p.name == name)
                .unwrap_or_else(|| panic!("{name}"));
            let want = t[kind][j].as_f64().unwrap();
            assert!(
                (p.value - want).abs() <= 0.05 * want.abs()
                    && (p.value - want).abs() <= 3.0 * p.std,
                "{name}: {} vs {want} (std {})",
                p.value,
                p.std
            );
        }
    }
}

#[test]
fn prediction_on_a_second_trajectory_is_at_the_noise_level() {
    let (e, _) = identified();
    let sigma: Vec<f64> = truth()["sigma"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    let v = e.validation.as_ref().unwrap();
    assert_eq!(v.tau_predicted.len(), 400);
    assert!(v.tau_predicted.iter().all(|r| r.len() == 6));
    for (j, &noise) in sigma.iter().enumerate() {
        let r = v.rms_error[j] / noise;
        assert!(
            (0.85..1.2).contains(&r),
            "joint {j}: rms error {} vs noise {}",
            v.rms_error[j],
            noise
        );
        let r = e.residual_rms[j] / noise;
        assert!(
            (0.85..1.15).contains(&r),
            "joint {j}: residual {} vs noise {}",
            e.residual_rms[j],
            noise
        );
    }
}

#[test]
fn the_joint_terms_are_motor_inertia_and_friction_by_hand() {
    // the Panda's URDF has damping 0.003 on every joint (Fv), friction 0 (Fc)
    let urdf = std::fs::read_to_string(root("tests/data/reference/urdf/panda_arm.urdf")).unwrap();
    let with = |terms: JointTerms, symbolic: bool| {
        generate_graph(
            &urdf,
            &Options {
                joint_terms: terms,
                symbolic,
                ..Options::default()
            },
        )
        .unwrap()
    };
    let rigid = with(JointTerms::default(), false);
    let mut rng = common::Rng(7);
    let s: State = rng.state(7);
    let base = rigid.eval(&s, None, Form::Graph).unwrap();
    let num = with(all_terms(), false)
        .eval(&s, None, Form::Graph)
        .unwrap();
    for j in 0..7 {
        let want = 0.003 * s.dq[j];
        assert!(
            (num.tau[j] - base.tau[j] - want).abs() < 1e-12,
            "numeric joint {j}"
        );
    }
    // symbolic: every joint term a parameter after g, valued by the caller
    let m = with(all_terms(), true);
    let names = &m.symbols.param_names;
    let g = names.iter().position(|n| n == "g").unwrap();
    assert_eq!(names[g + 1..g + 5], ["Ia1", "Fv1", "Fc1", "Fo1"]);
    let mut p = m.param_values.clone();
    let (ia, fv, fc, fo) = (0.2, 1.1, 0.7, -0.3);
    for k in g + 1..p.len() {
        p[k] = [ia, fv, fc, fo][(k - g - 1) % 4];
    }
    let sym = m.eval(&s, Some(&p), Form::Graph).unwrap();
    for j in 0..7 {
        let sgn = if s.dq[j] > 0.0 { 1.0 } else { -1.0 };
        let want = ia * s.ddq[j] + fv * s.dq[j] + fc * sgn + fo;
        assert!(
            (sym.tau[j] - base.tau[j] - want).abs() < 1e-9,
            "symbolic joint {j}"
        );
        assert!(
            (sym.m[j][j] - base.m[j][j] - ia).abs() < 1e-9,
            "H_{j}{j} has Ia"
        );
        // gravity and n are the rigid bodies' alone
        assert!(
            (sym.g[j] - base.g[j]).abs() < 1e-9 && (sym.n[j] - base.n[j]).abs() < 1e-9,
            "g and n without the joint terms at joint {j}"
        );
    }
    // and the exported header says which functions have them
    let header = run_ok(&[
        "export",
        &root("tests/data/reference/urdf/panda_arm.urdf"),
        "--lang",
        "c-header",
        "--friction",
        "viscous,coulomb,offset",
        "--armature",
    ]);
    assert!(
        header.contains(
            "Joint terms in each DOF's force: Fv q' (viscous friction) + Fc sign(q') (Coulomb friction) + Fo \
             (offset) + Ia q'' (motor inertia); in inverse_dynamics; the motor inertia also in inertia_matrix; \
             not in gravity, coriolis, christoffel, nonlinear_effects."
        ),
        "{header}"
    );
}

#[test]
fn exported_code_has_the_joint_terms() {
    if !common::have_tool("node") {
        return;
    }
    let d = common::out_dir("js", "ur5_friction");
    let code = run_ok(&[
        "export",
        &root("tests/data/reference/urdf/ur5.urdf"),
        "--lang",
        "js",
        "--symbolic",
        "--friction",
        "viscous,coulomb,offset",
        "--armature",
        "--outputs",
        "P,H,Yb",
    ]);
    assert!(code.contains("Math.sign(dq[0])"), "sgn(q'_1) from dq");
    std::fs::write(d.join("model.mjs"), code).unwrap();
    let m = ur5(all_terms());
    let model = generate_graph(
        &std::fs::read_to_string(root("tests/data/reference/urdf/ur5.urdf")).unwrap(),
        &Options {
            joint_terms: all_terms(),
            symbolic: true,
            ..Options::default()
        },
    )
    .unwrap();
    let mut p = model.param_values.clone();
    let g = model
        .symbols
        .param_names
        .iter()
        .position(|n| n == "g")
        .unwrap();
    for (k, v) in p.iter_mut().enumerate().skip(g + 1) {
        *v = 0.1 + 0.05 * k as f64;
    }
    let mut rng = common::Rng(11);
    let s: State = rng.state(6);
    let want = model.eval(&s, Some(&p), Form::Graph).unwrap();
    let drv = format!(
        "import * as d from './model.mjs';\nconst t = d.inverse_dynamics([{}], [{}], [{}], [{}]);\nconst h = d.inertia_matrix([{}], [{}]);\nif (!(t instanceof Float64Array && h instanceof Float64Array)) throw new Error('not Float64Arrays');\nconsole.log(JSON.stringify([Array.from(t), Array.from(h)]));\n",
        common::nums(&s.q),
        common::nums(&s.dq),
        common::nums(&s.ddq),
        common::nums(&p),
        common::nums(&s.q),
        common::nums(&p)
    );
    std::fs::write(d.join("drv.mjs"), drv).unwrap();
    let out = common::run(Command::new("node").current_dir(&d).arg("drv.mjs"), "node");
    let v: Value = serde_json::from_str(out.trim()).unwrap();
    for j in 0..6 {
        let t = v[0][j].as_f64().unwrap();
        assert!(
            (t - want.tau[j]).abs() < 1e-9 * (1.0 + want.tau[j].abs()),
            "tau {j}: {t} vs {}",
            want.tau[j]
        );
        let h = v[1][j * 6 + j].as_f64().unwrap();
        assert!(
            (h - want.m[j][j]).abs() < 1e-9 * (1.0 + h.abs()),
            "H {j}{j}"
        );
    }
    let _ = m;
}

fn run_ok(args: &[&str]) -> String {
    let o = Command::new(BIN).args(args).output().unwrap();
    assert!(
        o.status.success(),
        "symdyn {args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8(o.stdout).unwrap()
}

fn run_err(args: &[&str]) -> String {
    let o = Command::new(BIN).args(args).output().unwrap();
    assert!(!o.status.success(), "symdyn {args:?} succeeded");
    String::from_utf8(o.stderr).unwrap()
}

#[test]
fn the_command_writes_the_contract_names() {
    let out = run_ok(&[
        "identify",
        &root("tests/data/reference/urdf/ur5.urdf"),
        "--data",
        &root("tests/data/identify/ur5_train.csv"),
        "--validate",
        &root("tests/data/identify/ur5_test.csv"),
        "--friction",
        "viscous,coulomb,offset",
        "--armature",
    ]);
    let v: Value = serde_json::from_str(&out).unwrap();
    let b = v["base_parameters"].as_array().unwrap();
    assert!(b
        .iter()
        .all(|p| p["name"].is_string() && p["value"].is_f64() && p["std"].is_f64()));
    assert!(b.iter().any(|p| p["name"] == "Fc3"));
    assert!(v["condition_number"].as_f64().unwrap() > 1.0);
    assert_eq!(v["residual_rms"].as_array().unwrap().len(), 6);
    assert_eq!(
        v["validation"]["tau_predicted"].as_array().unwrap().len(),
        400
    );
    assert_eq!(v["validation"]["rms_error"].as_array().unwrap().len(), 6);
    let text = run_ok(&[
        "identify",
        &root("tests/data/reference/urdf/ur5.urdf"),
        "--data",
        &root("tests/data/identify/ur5_train.csv"),
        "--format",
        "text",
    ]);
    assert!(
        text.contains("condition number of the observation matrix"),
        "{text}"
    );
}

#[test]
fn bad_csvs_give_errors_naming_row_and_column() {
    let model = ur5(JointTerms::default());
    let joints = model.dof_names();
    let good = std::fs::read_to_string(root("tests/data/identify/ur5_test.csv")).unwrap();
    let lines: Vec<&str> = good.lines().take(6).collect();
    let header = lines[0];
    // a non-numeric cell in the third data row, column tau_elbow_joint
    let cols: Vec<&str> = header.split(',').collect();
    let c = cols.iter().position(|&c| c == "tau_elbow_joint").unwrap();
    let mut rows: Vec<String> = lines.iter().map(|l| l.to_string()).collect();
    let mut cells: Vec<String> = rows[3].split(',').map(String::from).collect();
    cells[c] = "abc".into();
    rows[3] = cells.join(",");
    let e = read_csv(&rows.join("\n"), &joints, "bad.csv", true)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("bad.csv")
            && e.contains("row 3")
            && e.contains("\"tau_elbow_joint\"")
            && e.contains("abc"),
        "{e}"
    );
    // a missing cell
    let mut cells: Vec<String> = lines[2].split(',').map(String::from).collect();
    cells[c] = String::new();
    let text = [header, &cells.join(",")].join("\n");
    let e = read_csv(&text, &joints, "gap.csv", true)
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("row 1") && e.contains("tau_elbow_joint") && e.contains("missing"),
        "{e}"
    );
    // a missing column
    let renamed = good.replacen("ddq_wrist_2_joint", "ddq_wrist2", 1);
    let e = read_csv(&renamed, &joints, "cols.csv", true)
        .unwrap_err()
        .to_string();
    assert!(e.contains("no column \"ddq_wrist_2_joint\""), "{e}");
    // torques past what their squares can hold: said so, not taken for a singular fit
    let mut cells: Vec<String> = lines[2].split(',').map(String::from).collect();
    cells[c] = "1e300".into();
    let mut huge: Vec<String> = good.lines().map(String::from).collect();
    huge[2] = cells.join(",");
    let rec = read_csv(&huge.join("\n"), &joints, "huge.csv", true).expect("finite values read");
    let id = symdyn::identify::identify(&model).unwrap();
    let e = estimate(&model, &id, &rec, None).unwrap_err().to_string();
    assert!(
        e.contains("overflow double precision") && !e.contains("singular"),
        "{e}"
    );
    // a spreadsheet's byte-order mark before the header is no part of the first column's name
    let with_bom = read_csv(&format!("\u{feff}{good}"), &joints, "bom.csv", true).expect("reads");
    let plain = read_csv(&good, &joints, "plain.csv", true).expect("reads");
    assert_eq!(with_bom.len(), plain.len());
    // empty, header only
    assert!(read_csv("", &joints, "e.csv", true)
        .unwrap_err()
        .to_string()
        .contains("empty"));
    assert!(read_csv(header, &joints, "h.csv", true)
        .unwrap_err()
        .to_string()
        .contains("no data rows"));
    // infinity is no measurement
    let mut cells: Vec<String> = lines[2].split(',').map(String::from).collect();
    cells[1] = "inf".into();
    let e = read_csv(
        &[header, &cells.join(",")].join("\n"),
        &joints,
        "i.csv",
        true,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("not a finite number"), "{e}");
    // through the command: exit code 2, the message on stderr
    let d = common::out_dir("identify", "bad");
    let p = d.join("bad.csv");
    std::fs::write(&p, rows.join("\n")).unwrap();
    let err = run_err(&[
        "identify",
        &root("tests/data/reference/urdf/ur5.urdf"),
        "--data",
        p.to_str().unwrap(),
    ]);
    assert!(
        err.contains("row 3") && err.contains("tau_elbow_joint"),
        "{err}"
    );
    let err = run_err(&[
        "identify",
        "puma560",
        "--data",
        p.to_str().unwrap(),
        "--friction",
        "sticky",
    ]);
    assert!(err.contains("sticky"), "{err}");
    // too few samples for the parameters
    let e = estimate(
        &model,
        &symdyn::identify::identify(&model).unwrap(),
        &read_csv(&lines[..3].join("\n"), &joints, "few.csv", true).unwrap(),
        None,
    )
    .unwrap_err()
    .to_string();
    assert!(e.contains("record more samples"), "{e}");
}

#[test]
fn excite_is_better_conditioned_than_a_random_trajectory_within_the_same_bounds() {
    use symdyn::identify::excitation::{condition_number, optimise, random, Bounds, Settings};
    let model = ur5(JointTerms {
        viscous: true,
        coulomb: true,
        ..JointTerms::default()
    });
    let id = symdyn::identify::identify(&model).unwrap();
    let bounds = Bounds::of(&model.robot, true);
    let mut settings = Settings::new(3, 10.0);
    settings.evaluations = 150;
    let best = optimise(&model, &id, &settings, &bounds).unwrap();
    // the same measure on many more samples than the search used, for both
    let fine = 400;
    let ce = condition_number(&model, &id, &best, fine).unwrap();
    for seed in 1..4 {
        let r = random(&model, &settings, &bounds, 1000 + seed);
        let cr = condition_number(&model, &id, &r, fine).unwrap();
        assert!(ce < cr, "excite {ce} vs random {cr}");
    }
    // within the bounds at every sample
    let rec = best.states(fine);
    for k in 0..fine {
        for j in 0..6 {
            assert!((rec.q[k][j] - bounds.centre[j]).abs() <= bounds.position[j] * (1.0 + 1e-12));
            assert!(rec.dq[k][j].abs() <= bounds.velocity[j] * (1.0 + 1e-12));
            assert!(rec.ddq[k][j].abs() <= bounds.acceleration[j] * (1.0 + 1e-12));
        }
    }
    // the CSV reads back as a trajectory
    let csv = best.csv(&model.dof_names(), 50);
    let back = read_csv(&csv, &model.dof_names(), "excite.csv", false).unwrap();
    assert_eq!(back.len(), 50);
    assert!((back.q[7][2] - rec.q[56][2]).abs() < 1e-12);
}

#[test]
fn a_symbolic_model_in_base_parameters_has_the_joint_terms_of_its_standard_model() {
    // theta_b = G theta with nonzero motor inertia and friction: the model in base parameters (Ia1 grouped
    // into ZZ1R, the friction parameters after g) gives the standard model's tau and H at every state
    let urdf = std::fs::read_to_string(root("tests/data/reference/urdf/panda_arm.urdf")).unwrap();
    let with = |base_params: bool| {
        generate_graph(
            &urdf,
            &Options {
                joint_terms: all_terms(),
                symbolic: true,
                base_params,
                ..Options::default()
            },
        )
        .unwrap()
    };
    let (std_model, base_model) = (with(false), with(true));
    let id = symdyn::identify::identify(&std_model).unwrap();
    let names = &std_model.symbols.param_names;
    let mut theta = std_model.param_values.clone();
    let g = names.iter().position(|n| n == "g").unwrap();
    for (k, v) in theta.iter_mut().enumerate().skip(g + 1) {
        *v = 0.05 + 0.01 * k as f64;
    }
    // the identification's standard parameters are the inertial ones then the joint ones (no g)
    let standard: Vec<f64> = id
        .params
        .iter()
        .map(|p| theta[names.iter().position(|n| n == p).unwrap()])
        .collect();
    let tb = id.base_values(&standard);
    let bnames = &base_model.symbols.param_names;
    let p: Vec<f64> = bnames
        .iter()
        .map(|n| match id.base.iter().position(|b| &b.name == n) {
            Some(k) => tb[k],
            None => theta[names.iter().position(|m| m == n).unwrap()],
        })
        .collect();
    assert!(bnames.contains(&"ZZ1R".to_string()) && !bnames.contains(&"Ia1".to_string()));
    let mut rng = common::Rng(5);
    for _ in 0..3 {
        let s: State = rng.state(7);
        let a = std_model.eval(&s, Some(&theta), Form::Graph).unwrap();
        let b = base_model.eval(&s, Some(&p), Form::Graph).unwrap();
        for j in 0..7 {
            assert!(
                (a.tau[j] - b.tau[j]).abs() < 1e-9 * (1.0 + a.tau[j].abs()),
                "tau {j}: {} vs {}",
                a.tau[j],
                b.tau[j]
            );
            for k in 0..7 {
                assert!(
                    (a.m[j][k] - b.m[j][k]).abs() < 1e-9 * (1.0 + a.m[j][k].abs()),
                    "H {j}{k}"
                );
            }
        }
    }
}

/// What a model cannot be identified as is said before the recording is read: a closed chain (open chains
/// only) and a floating base (a fixed base only), whatever the file holds.
#[test]
fn a_closed_chain_or_a_floating_base_is_refused_before_the_recording_is_read() {
    let d = common::out_dir("identify", "refused");
    let p = d.join("not-a-recording.csv");
    std::fs::write(&p, "this is not a recording\n").unwrap();
    let err = run_err(&[
        "identify",
        &root("tests/data/loops/fourbar.urdf"),
        "--data",
        p.to_str().unwrap(),
    ]);
    assert!(
        err.contains("open chains") && err.contains("loop joints"),
        "{err}"
    );
    let err = run_err(&[
        "identify",
        &root("tests/data/reference/urdf/ur5.urdf"),
        "--floating-base",
        "--data",
        p.to_str().unwrap(),
    ]);
    assert!(err.contains("fixed base"), "{err}");
}
