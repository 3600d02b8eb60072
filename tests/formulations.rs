//! Every formulation of the Newton-Euler recursion (direct or U matrix; the moment classic, linear in J's
//! entries, or chosen per body), in every framing that competes, gives Pinocchio's tau, g = P(q, 0, 0) and
//! n = P(q, q', 0) - g, numerically and with symbolic parameters at their URDF values; the CRBA in both ways of
//! turning a composite inertia gives Pinocchio's M likewise.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod common;
use symdyn::expr::{Symbols, Var};
use symdyn::recursion::newton_euler::{build_variant, Formulation};
use symdyn::Options;

/// The robot in every framing that competes (`recursive::framed`: the model's first).
fn framings(urdf: &str, options: &Options) -> Vec<symdyn::robot::Robot> {
    let robot = symdyn::robot::urdf::robot_from_urdf_snapped(
        urdf,
        options.gravity,
        options.mimic,
        options.snap_angles,
        options.floating_base,
    )
    .expect("parses");
    let (main, alternatives) = symdyn::recursion::recursive::framed(
        robot,
        options.frames,
        options.symbolic,
        options.internal_parameters,
    );
    std::iter::once(main).chain(alternatives).collect()
}

fn check(urdf: &str, fx: &common::Fixture, options: &Options) {
    let all = framings(urdf, options);
    assert!(all.len() > 1, "{}: framings compete", fx.name);
    for (fi, r) in all.iter().enumerate() {
        for form in Formulation::every() {
            for symbolic in [false, true] {
                let ctx = format!("{} framing {fi} {form:?} symbolic {symbolic}", fx.name);
                // (gravity, rates set to zero, what Pinocchio computed)
                type Case<'a> = (bool, &'a dyn Fn(&Var) -> bool);
                let cases: [Case; 3] = [
                    (true, &|_| false),
                    (true, &|v| matches!(v, Var::Dq(_) | Var::Ddq(_))),
                    (false, &|v| matches!(v, Var::Ddq(_))),
                ];
                for (c, (gravity, zero)) in cases.into_iter().enumerate() {
                    let mut s = Symbols::default();
                    let ne = build_variant(r, symbolic, gravity, form, zero, None, &mut s);
                    for (k, st) in fx.states.iter().enumerate() {
                        let values = s.values(&st.q, &st.dq, &st.ddq, &ne.param_values, &[]);
                        let got = ne.graph.eval(&ne.tau, &values);
                        let want: Vec<f64> = match c {
                            0 => st.tau.clone(),
                            1 => st.g.clone(),
                            _ => st.n.clone(),
                        };
                        let what = ["tau", "g", "n"][c];
                        common::assert_vec(&format!("{ctx} state {k} {what}"), &got, &want);
                    }
                }
            }
        }
    }
}

#[test]
fn ur5_every_formulation_matches_pinocchio() {
    let (u, f) = reference!("ur5");
    check(u, &f, &Options::default());
}

#[test]
fn panda_arm_every_formulation_matches_pinocchio() {
    let (u, f) = reference!("panda_arm");
    check(u, &f, &Options::default());
}

#[test]
fn iiwa_every_formulation_matches_pinocchio() {
    let (u, f) = reference!("iiwa");
    check(u, &f, &Options::default());
}

#[test]
fn panda_with_prismatic_fingers_every_formulation_matches_pinocchio() {
    // prismatic joints: their own forces are used (`forces_used`); the fixture has no mimic
    let (u, f) = reference!("panda");
    check(
        u,
        &f,
        &Options {
            mimic: false,
            ..Options::default()
        },
    );
}

/// The CRBA with each composite inertia turned as R J R^T and in the plane of its joint's turn (where the axis
/// is a coordinate axis, either sign), in every framing that competes, numeric and symbolic: Pinocchio's M.
fn check_crba(urdf: &str, fx: &common::Fixture, options: &Options) {
    let n = fx.dof_names.len();
    for (fi, r) in framings(urdf, options).iter().enumerate() {
        for in_plane in [false, true] {
            for symbolic in [false, true] {
                let ctx = format!(
                    "{} framing {fi} in_plane {in_plane} symbolic {symbolic}",
                    fx.name
                );
                let mut s = Symbols::default();
                // the recursion registers the parameters (and their URDF values) in the order the CRBA uses
                let ne = symdyn::recursion::newton_euler::build(r, symbolic, true, None, &mut s);
                let (g, h) =
                    symdyn::recursion::crba::build_with(r, symbolic, in_plane, None, &mut s);
                for (k, st) in fx.states.iter().enumerate() {
                    let values = s.values(&st.q, &st.dq, &st.ddq, &ne.param_values, &[]);
                    let got = g.eval(&h, &values);
                    let want: Vec<f64> = st.m.iter().flatten().copied().collect();
                    assert_eq!(got.len(), n * n, "{ctx}");
                    common::assert_vec(&format!("{ctx} state {k} M"), &got, &want);
                }
            }
        }
    }
}

#[test]
fn crba_both_turns_match_pinocchio_in_every_framing() {
    // internal frames (+z) and the URDF's (+y, +z) turn in the plane; the stress tree's skew axes and prismatic
    // joints are R J R^T
    let (u, f) = reference!("panda_arm");
    check_crba(u, &f, &Options::default());
    let (u, f) = reference!("ur5");
    check_crba(u, &f, &Options::default());
    let (u, f) = reference!("iiwa");
    check_crba(u, &f, &Options::default());
    let (u, f) = project_fixture!("tests/data/stress.urdf", "stress");
    check_crba(u, &f, &Options::default());
}

/// A chain whose joints turn about every coordinate axis of their URDF frames, either sign, each below another
/// body (the first body's inertia is never turned), below rotated frames, with full inertias: the CRBA turned
/// in the plane of each joint gives the same H as R J R^T (which the fixtures above check against Pinocchio),
/// numeric and symbolic, in the URDF's frames.
#[test]
fn crba_in_the_plane_of_every_axis_sign_is_r_j_rt() {
    let axes = [
        "0 0 1", "-1 0 0", "0 -1 0", "0 0 -1", "1 0 0", "0 1 0", "0 0 1",
    ];
    let rpys = [
        "0.2 0.4 -0.1",
        "0.3 -0.2 0.5",
        "0 0 0",
        "1.5707963267948966 0 0",
        "0.1 0.7 -0.4",
        "0 0 3.141592653589793",
        "-0.6 0.2 0.9",
    ];
    let mut urdf = String::from("<robot name=\"axes\"><link name=\"l0\"/>");
    for (k, (axis, rpy)) in axes.iter().zip(rpys).enumerate() {
        let m = 1.0 + k as f64 * 0.3;
        urdf += &format!(
            "<link name=\"l{c}\"><inertial><origin xyz=\"0.05 -0.02 0.1\" rpy=\"0.2 0.1 -0.3\"/><mass value=\"{m}\"/>\
             <inertia ixx=\"0.03\" ixy=\"0.002\" ixz=\"-0.001\" iyy=\"0.025\" iyz=\"0.003\" izz=\"0.02\"/></inertial></link>\
             <joint name=\"j{c}\" type=\"revolute\"><parent link=\"l{k}\"/><child link=\"l{c}\"/>\
             <origin xyz=\"0.1 0.2 -0.3\" rpy=\"{rpy}\"/><axis xyz=\"{axis}\"/>\
             <limit lower=\"-3\" upper=\"3\" effort=\"1\" velocity=\"1\"/></joint>",
            c = k + 1
        );
    }
    urdf += "</robot>";
    let o = Options {
        frames: symdyn::model::Frames::Urdf,
        ..Options::default()
    };
    let main = framings(&urdf, &o).swap_remove(0);
    let axes_kept: Vec<[f64; 3]> = main.bodies.iter().map(|b| b.axis).collect();
    let want: Vec<[f64; 3]> = axes
        .iter()
        .map(|a| {
            let v: Vec<f64> = a.split(' ').map(|x| x.parse().unwrap()).collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    assert_eq!(axes_kept, want, "the URDF's axes are kept, exactly");
    let mut rng = 0x9e37_79b9_7f4a_7c15u64;
    let mut next = move || {
        rng ^= rng << 13;
        rng ^= rng >> 7;
        rng ^= rng << 17;
        (rng >> 11) as f64 / (1u64 << 53) as f64 * 6.0 - 3.0
    };
    for symbolic in [false, true] {
        let mut s = Symbols::default();
        let ne = symdyn::recursion::newton_euler::build(&main, symbolic, true, None, &mut s);
        let (gp, hp) = symdyn::recursion::crba::build_with(&main, symbolic, false, None, &mut s);
        let (gq, hq) = symdyn::recursion::crba::build_with(&main, symbolic, true, None, &mut s);
        assert_ne!(
            gp.counts(&hp, &s),
            gq.counts(&hq, &s),
            "symbolic {symbolic}: the plane turn was used"
        );
        for k in 0..5 {
            let q: Vec<f64> = (0..axes.len()).map(|_| next()).collect();
            let zero = vec![0.0; axes.len()];
            let values = s.values(&q, &zero, &zero, &ne.param_values, &[]);
            let want = gp.eval(&hp, &values);
            let got = gq.eval(&hq, &values);
            common::assert_vec(&format!("symbolic {symbolic} state {k}"), &got, &want);
        }
    }
}
