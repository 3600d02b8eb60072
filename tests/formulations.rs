//! Every formulation of the Newton-Euler recursion (direct or U matrix; the moment classic, linear in J's
//! entries, or chosen per body), in every framing that competes, gives Pinocchio's tau, g = P(q, 0, 0) and
//! n = P(q, q', 0) - g, numerically and with symbolic parameters at their URDF values.

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

mod common;
use symdyn::expr::{Symbols, Var};
use symdyn::newton_euler::{build_variant, Formulation};
use symdyn::Options;

fn check(urdf: &str, fx: &common::Fixture, options: &Options) {
    let robot = symdyn::robot::urdf::robot_from_urdf_snapped(
        urdf,
        options.gravity,
        options.mimic,
        options.snap_angles,
    )
    .expect("parses");
    let (main, alternatives) = symdyn::recursive::framed(robot, options);
    assert!(!alternatives.is_empty(), "{}: framings compete", fx.name);
    for (fi, r) in std::iter::once(&main).chain(&alternatives).enumerate() {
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
                    let ne = build_variant(r, symbolic, gravity, form, zero, &mut s);
                    for (k, st) in fx.states.iter().enumerate() {
                        let values = s.values(&st.q, &st.dq, &st.ddq, &ne.param_values);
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
