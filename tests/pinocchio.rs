//! Agreement with Pinocchio (pin 4.1.0) on real robots from example-robot-data, for the graph (phase 1) and the
//! fully developed expressions (phase 2): tau, M, g, C and n within 1e-9 relative (1e-10 absolute near zero);
//! and the PUMA 560 against the Robotics Toolbox's published gravity load and inertia matrix.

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

/// The PUMA 560 against the values Corke's Robotics Toolbox for MATLAB publishes for `mdl_puma560`, the model
/// robots/puma560.urdf was made from: `unit_test/SerialLinkTest.m`, Test_gravload and Test_inertia, printed to
/// 4 decimals. The toolbox's inertia matrix includes each motor's armature Jm G^2 on its diagonal (Jm and G of
/// `models/mdl_puma560.m`), which symdyn does not model, so it is added here.
#[test]
fn puma560_matches_the_robotics_toolbox_published_values() {
    use std::f64::consts::PI;
    let m = generate_developed(include_str!("../robots/puma560.urdf"), &Options::default())
        .expect("generates");
    let jm = [200e-6, 200e-6, 200e-6, 33e-6, 33e-6, 33e-6];
    let gear: [f64; 6] = [-62.6111, 107.815, -53.7063, 76.0364, 71.923, 76.686];
    // (q, gravity load, inertia matrix)
    type Published = ([f64; 6], [f64; 6], [[f64; 6]; 6]);
    let published: [Published; 2] = [
        (
            [0.0, PI / 4.0, -PI, 1.0, PI / 4.0, 0.0],
            [-0.0000, 31.6334, 6.0286, -0.0119, 0.0218, 0.0],
            [
                [3.6591, -0.4042, 0.1013, -0.0021, -0.0015, -0.0000],
                [-0.4042, 4.4128, 0.3504, -0.0008, 0.0017, 0.0000],
                [0.1013, 0.3504, 0.9377, -0.0008, 0.0008, 0.0000],
                [-0.0021, -0.0008, -0.0008, 0.1925, 0.0000, 0.0000],
                [-0.0015, 0.0017, 0.0008, 0.0000, 0.1713, 0.0000],
                [-0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.1941],
            ],
        ),
        (
            [0.0, PI / 2.0, -PI, 1.0, PI / 2.0, 0.0],
            [0.0000, 7.7198, 8.7439, -0.0238, -0.0000, 0.0],
            [
                [2.6621, -0.6880, 0.0035, -0.0007, -0.0010, 0.0000],
                [-0.6880, 4.4114, 0.3487, -0.0010, 0.0015, 0.0000],
                [0.0035, 0.3487, 0.9359, -0.0010, 0.0003, 0.0000],
                [-0.0007, -0.0010, -0.0010, 0.1926, 0.0000, 0.0000],
                [-0.0010, 0.0015, 0.0003, 0.0000, 0.1713, 0.0000],
                [0.0000, 0.0000, 0.0000, 0.0000, 0.0000, 0.1941],
            ],
        ),
    ];
    // half a unit of the last printed digit, and rounding
    let tol = 0.5e-4 + 1e-9;
    for (q, g, h) in published {
        let s = symdyn::State {
            q: q.to_vec(),
            dq: vec![0.0; 6],
            ddq: vec![0.0; 6],
        };
        for form in [Form::Graph, Form::Developed] {
            let d = m.eval(&s, None, form).expect("evaluates");
            for i in 0..6 {
                assert!(
                    (d.g[i] - g[i]).abs() <= tol,
                    "q {q:?} {form:?}: gravload[{i}] {} vs published {}",
                    d.g[i],
                    g[i]
                );
                for (j, want) in h[i].iter().enumerate() {
                    let armature = if i == j {
                        jm[i] * gear[i] * gear[i]
                    } else {
                        0.0
                    };
                    assert!(
                        (d.m[i][j] + armature - want).abs() <= tol,
                        "q {q:?} {form:?}: inertia[{i}][{j}] {} + armature {armature} vs published {want}",
                        d.m[i][j]
                    );
                }
            }
        }
    }
}
