//! Agreement with Pinocchio (pin 4.1.0) on real robots from example-robot-data, for the graph (phase 1) and the
//! fully developed expressions (phase 2): tau, M, g, C and n within 1e-9 relative (1e-10 absolute near zero).

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod common;
use symdyn::{generate_developed, Form, Options};

fn check(urdf: &str, fx: &common::Fixture) {
    check_with(urdf, fx, &Options::default())
}

fn check_with(urdf: &str, fx: &common::Fixture, options: &Options) {
    let model = generate_developed(urdf, options).expect("generates");
    assert_eq!(model.dof_names(), fx.dof_names, "{}: DOF order", fx.name);
    for (k, s) in fx.states.iter().enumerate() {
        for form in [Form::Graph, Form::Developed] {
            let d = model.eval(&s.state(), None, form).expect("evaluates");
            common::assert_dynamics(&format!("{} state {k} {form:?}", fx.name), &d, s);
        }
    }
}

#[test]
fn double_pendulum_matches_pinocchio() {
    let (u, f) = reference!("double_pendulum");
    check(u, &f);
}

#[test]
fn double_pendulum_continuous_matches_pinocchio() {
    let (u, f) = reference!("double_pendulum_continuous");
    check(u, &f);
}

#[test]
fn twodofs_matches_pinocchio() {
    let (u, f) = reference!("twodofs");
    check(u, &f);
}

#[test]
fn ur5_matches_pinocchio() {
    let (u, f) = reference!("ur5");
    check(u, &f);
}

#[test]
fn panda_arm_matches_pinocchio() {
    let (u, f) = reference!("panda_arm");
    check(u, &f);
}

#[test]
fn panda_with_prismatic_fingers_matches_pinocchio() {
    // this fixture was made without Pinocchio's mimic option: the second finger is its own DOF
    let (u, f) = reference!("panda");
    check_with(
        u,
        &f,
        &Options {
            mimic: false,
            ..Options::default()
        },
    );
}

#[test]
fn iiwa_matches_pinocchio() {
    let (u, f) = reference!("iiwa");
    check(u, &f);
}

#[test]
fn solo12_tree_matches_pinocchio() {
    let (u, f) = reference!("solo12");
    check(u, &f);
}

#[test]
fn stress_tree_with_skew_axes_and_rpy_matches_pinocchio() {
    let (u, f) = project_fixture!("tests/data/stress.urdf", "stress");
    check(u, &f);
}

#[test]
fn mimic_joint_matches_pinocchio_projection() {
    let (u, f) = project_fixture!("tests/data/stress_mimic.urdf", "stress_mimic");
    check(u, &f);
}

#[test]
fn classic_robots_match_pinocchio() {
    for (u, f) in [
        project_fixture!("robots/puma560.urdf", "puma560"),
        project_fixture!("robots/stanford.urdf", "stanford"),
        project_fixture!("robots/rx90.urdf", "rx90"),
        project_fixture!("robots/planar2r.urdf", "planar2r"),
    ] {
        check(u, &f);
    }
}
