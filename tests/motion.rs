//! The derivatives of P and the forward dynamics against Pinocchio (`computeRNEADerivatives`, `aba`;
//! fixtures by scripts/make_motion_fixtures.py), against central finite differences of P, and the forward
//! dynamics composed with P giving tau back; closed chains against Pinocchio's constrained accelerations.

mod common;
use common::{MotionFixture, MotionState};
use serde::Deserialize;
use std::collections::HashMap;
use symdyn::recursion::forms::{Choice, Output};
use symdyn::{generate, generate_graph, Form, Model, Options, State};

macro_rules! motion {
    ($urdf:literal, $name:literal) => {
        (
            include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/", $urdf)),
            serde_json::from_str::<MotionFixture>(include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/data/fixtures/motion/",
                $name,
                ".json"
            )))
            .expect("fixture parses"),
        )
    };
}

fn fixtures() -> Vec<(&'static str, MotionFixture)> {
    vec![
        motion!("robots/planar2r.urdf", "planar2r"),
        motion!("robots/puma560.urdf", "puma560"),
        motion!("robots/stanford.urdf", "stanford"),
        motion!("tests/data/stress.urdf", "stress"),
        motion!(
            "tests/data/reference/urdf/double_pendulum_continuous.urdf",
            "double_pendulum_continuous"
        ),
        motion!("tests/data/reference/urdf/twodofs.urdf", "twodofs"),
        motion!("tests/data/reference/urdf/ur5.urdf", "ur5"),
        motion!("tests/data/reference/urdf/panda_arm.urdf", "panda_arm"),
        motion!("tests/data/reference/urdf/iiwa.urdf", "iiwa"),
        motion!("tests/data/reference/urdf/solo12.urdf", "solo12"),
        motion!("tests/data/reference/urdf/g1.urdf", "g1"),
    ]
}

fn state(s: &MotionState) -> State {
    State {
        q: s.q.clone(),
        dq: s.dq.clone(),
        ddq: s.ddq.clone(),
    }
}

/// The model as export prepares it, with dP and FD built on its chosen forms.
fn prepared(model: &Model) -> Model {
    symdyn::pipeline::prepare(model, &[Output::DP, Output::FD], false)
        .expect("prepares")
        .model
        .into_owned()
}

fn check_model(ctx: &str, m: &Model, fx: &MotionFixture) {
    assert_eq!(m.dof_names(), fx.dof_names, "{ctx}: DOF order");
    assert!(!fx.states.is_empty(), "{ctx}: states");
    for (k, s) in fx.states.iter().enumerate() {
        let ctx = format!("{ctx} state {k}");
        let d = m.eval_derivatives(&state(s), None).expect("derivatives");
        common::assert_mat(&format!("{ctx} dtau_dq"), &d.dtau_dq, &s.dtau_dq);
        common::assert_mat(&format!("{ctx} dtau_ddq"), &d.dtau_ddq, &s.dtau_dv);
        let ddq = m
            .forward_dynamics(&s.q, &s.dq, &s.tau_fd, None)
            .expect("forward dynamics");
        common::assert_vec(&format!("{ctx} ddq = aba"), &ddq, &s.ddq_fd);
        // FD composed with P: tau back, to the rounding of P's terms (H q'' and h, each larger than tau)
        let at = |ddq: &[f64]| {
            m.eval(
                &State {
                    q: s.q.clone(),
                    dq: s.dq.clone(),
                    ddq: ddq.to_vec(),
                },
                None,
                Form::Graph,
            )
            .expect("evaluates")
            .tau
        };
        let back = at(&ddq);
        let h = at(&vec![0.0; ddq.len()]);
        let scale = 1.0 + common::scale_of(&s.tau_fd) + common::scale_of(&h);
        for (i, (a, b)) in back.iter().zip(&s.tau_fd).enumerate() {
            assert!(
                (a - b).abs() <= 1e-9 * scale,
                "{ctx} P(FD(tau))[{i}] = {a}, tau {b}"
            );
        }
    }
}

#[test]
fn derivatives_and_forward_dynamics_match_pinocchio() {
    for (urdf, fx) in fixtures() {
        // as exported (on the chosen forms), and from the recursions of a graph-only model
        let m = generate(urdf, &Options::default()).expect("generates");
        check_model(&format!("{} exported", fx.name), &prepared(&m), &fx);
        let g = generate_graph(urdf, &Options::default()).expect("graph");
        check_model(&format!("{} graph", fx.name), &g, &fx);
    }
}

#[test]
fn floating_base_derivatives_and_forward_dynamics_match_pinocchio_free_flyer() {
    let opts = Options {
        floating_base: true,
        mimic: false,
        ..Options::default()
    };
    for (urdf, fx) in [
        motion!("tests/data/reference/urdf/solo12.urdf", "solo12_floating"),
        motion!("tests/data/reference/urdf/g1.urdf", "g1_floating"),
    ] {
        let m = generate(urdf, &opts).expect("generates");
        check_model(&format!("{} exported", fx.name), &prepared(&m), &fx);
        let g = generate_graph(urdf, &opts).expect("graph");
        check_model(&format!("{} graph", fx.name), &g, &fx);
    }
}

#[test]
fn derivatives_of_a_developed_model_come_from_its_closed_forms_and_match_pinocchio() {
    let fx = fixtures()
        .into_iter()
        .find(|f| f.1.name == "puma560")
        .expect("puma");
    let mut m = generate(fx.0, &Options::default()).expect("generates");
    m.develop().expect("develops");
    let r = symdyn::reduce(&m, &symdyn::ReduceOptions::default()).expect("reduces");
    let p = prepared(&r);
    let fd = p
        .outputs
        .iter()
        .find(|c| c.output == Output::FD)
        .expect("FD");
    let dp = p
        .outputs
        .iter()
        .find(|c| c.output == Output::DP)
        .expect("dP");
    // built on each form of what it reads (P for dP, H for FD) where that has a closed form; the cheaper kept
    for (c, input) in [(fd, Output::H), (dp, Output::P)] {
        let i = p.outputs.iter().find(|o| o.output == input).expect("input");
        let rec = c.recursive.expect("recursion");
        // the reduced PUMA's H is closed: FD is built on both its forms
        if input == Output::H {
            assert_ne!(
                i.chosen,
                Choice::Recursive,
                "the PUMA's reduced H is closed"
            );
        }
        if i.chosen == Choice::Recursive {
            assert!(
                c.closed.is_none(),
                "{:?}: no closed form to build on",
                c.output
            );
            continue;
        }
        let closed = c.closed.expect("closed form");
        let kept = if c.chosen == Choice::Closed {
            closed
        } else {
            rec
        };
        assert!(kept.mul + kept.add <= closed.mul + closed.add);
        assert!(kept.mul + kept.add <= rec.mul + rec.add);
    }
    check_model("puma560 reduced", &p, &fx.1);
}

/// P at a state, from the graph.
fn tau(m: &Model, q: &[f64], dq: &[f64], ddq: &[f64], params: Option<&[f64]>) -> Vec<f64> {
    m.eval(
        &State {
            q: q.to_vec(),
            dq: dq.to_vec(),
            ddq: ddq.to_vec(),
        },
        params,
        Form::Graph,
    )
    .expect("evaluates")
    .tau
}

#[test]
fn derivatives_are_central_finite_differences_of_p_numeric_and_symbolic() {
    let mut rng = common::Rng(29);
    for (name, symbolic) in [
        ("puma560", false),
        ("puma560", true),
        ("stanford", true),
        ("rx90", false),
    ] {
        let urdf = symdyn::robot::bundled::robot(name).expect("bundled");
        let opts = Options {
            symbolic,
            ..Options::default()
        };
        let m = prepared(&generate(urdf, &opts).expect("generates"));
        let n = m.dof();
        let params: Vec<f64> = m
            .param_values
            .iter()
            .map(|p| p * (1.0 + 0.3 * rng.sym(1.0)))
            .collect();
        for k in 0..3 {
            let s = rng.state(n);
            let d = m.eval_derivatives(&s, Some(&params)).expect("derivatives");
            let h = 1e-6;
            for j in 0..n {
                let shifted = |v: &[f64], e: f64| -> Vec<f64> {
                    let mut v = v.to_vec();
                    v[j] += e;
                    v
                };
                let fq: Vec<f64> = tau(&m, &shifted(&s.q, h), &s.dq, &s.ddq, Some(&params))
                    .iter()
                    .zip(tau(&m, &shifted(&s.q, -h), &s.dq, &s.ddq, Some(&params)))
                    .map(|(a, b)| (a - b) / (2.0 * h))
                    .collect();
                let fv: Vec<f64> = tau(&m, &s.q, &shifted(&s.dq, h), &s.ddq, Some(&params))
                    .iter()
                    .zip(tau(&m, &s.q, &shifted(&s.dq, -h), &s.ddq, Some(&params)))
                    .map(|(a, b)| (a - b) / (2.0 * h))
                    .collect();
                let scale = 1.0 + common::scale_of(&tau(&m, &s.q, &s.dq, &s.ddq, Some(&params)));
                for i in 0..n {
                    for (what, got, want) in [
                        ("q", d.dtau_dq[i][j], fq[i]),
                        ("dq", d.dtau_ddq[i][j], fv[i]),
                    ] {
                        assert!(
                            (got - want).abs() <= 1e-6 * scale,
                            "{name} symbolic={symbolic} state {k}: dP{i}/d{what}{j} = {got}, finite difference {want}"
                        );
                    }
                }
            }
            // FD composed with P at the same parameters
            let t = rng.vec(n, 5.0);
            let ddq = m
                .forward_dynamics(&s.q, &s.dq, &t, Some(&params))
                .expect("fd");
            common::assert_vec(
                &format!("{name} symbolic={symbolic} state {k} P(FD(tau))"),
                &tau(&m, &s.q, &s.dq, &ddq, Some(&params)),
                &t,
            );
        }
    }
}

#[derive(Deserialize, Clone)]
struct LoopFixture {
    states: Vec<LoopState>,
}

#[derive(Deserialize, Clone)]
struct LoopState {
    q: HashMap<String, f64>,
    dq: HashMap<String, f64>,
    ddq: HashMap<String, f64>,
    tau_active: HashMap<String, f64>,
}

macro_rules! mechanism {
    ($name:literal) => {
        (
            $name,
            include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/data/loops/",
                $name,
                ".urdf"
            )),
            serde_json::from_str::<LoopFixture>(include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/tests/data/fixtures/loops/",
                $name,
                ".json"
            )))
            .expect("fixture parses"),
        )
    };
}

#[test]
fn closed_chain_forward_dynamics_gives_pinocchios_constrained_accelerations() {
    for (name, urdf, fx) in [
        mechanism!("fourbar"),
        mechanism!("slider_crank"),
        mechanism!("spatial"),
        mechanism!("delta"),
    ] {
        let m = prepared(&generate(urdf, &Options::default()).expect("generates"));
        let by_dof = |v: &HashMap<String, f64>| -> Vec<f64> {
            m.dof_names()
                .iter()
                .map(|n| v.get(n).copied().unwrap_or(0.0))
                .collect()
        };
        assert!(!fx.states.is_empty());
        for (k, st) in fx.states.iter().enumerate() {
            let ctx = format!("{name} state {k}");
            let (q, dq, want) = (by_dof(&st.q), by_dof(&st.dq), by_dof(&st.ddq));
            // the driven torques Pinocchio found for its accelerations; passive entries must not be read
            let mut tau = by_dof(&st.tau_active);
            let c = m.closure.as_ref().expect("closed");
            for &i in &c.passive {
                tau[i] = 1e3;
            }
            let ddq = m.forward_dynamics(&q, &dq, &tau, None).expect("fd");
            let scale = common::scale_of(&want).max(1.0);
            for i in 0..m.dof() {
                assert!(
                    (ddq[i] - want[i]).abs() <= 1e-8 * scale,
                    "{ctx}: ddq[{i}] = {}, Pinocchio {}",
                    ddq[i],
                    want[i]
                );
            }
        }
    }
}

#[test]
fn bad_input_to_the_forward_dynamics_is_a_clear_error() {
    let m = generate_graph(
        symdyn::robot::bundled::robot("planar2r").expect("bundled"),
        &Options::default(),
    )
    .expect("graph");
    let e = m
        .forward_dynamics(&[0.0, 0.0], &[0.0, 0.0], &[1.0], None)
        .expect_err("short tau");
    assert!(e.to_string().contains("tau has 1 entries"), "{e}");
    let e = m
        .forward_dynamics(&[0.0, 0.0], &[0.0, 0.0], &[1.0, f64::NAN], None)
        .expect_err("NaN");
    assert!(
        e.to_string().contains("tau[1] is not a finite number"),
        "{e}"
    );
    let e = m
        .forward_dynamics(&[0.0], &[0.0, 0.0], &[1.0, 1.0], None)
        .expect_err("short q");
    assert!(e.to_string().contains("q has 1 entries"), "{e}");
}

/// The articulated-body recursion built directly (not through the choice of FD's form), in every framing the
/// model's recursions compete in, numeric and symbolic, with its velocities and on tau - h (h the model's
/// recursion), and numerically in base parameters: Pinocchio's `aba` at the fixtures' states, P(q'') = tau,
/// and the exported FD never dearer than any of those in the model's parameters (the cheaper form is kept).
/// On a free-flyer too (the base's 6 x 6 articulated inertia solved once; its acceleration is in q'').
#[test]
fn articulated_body_recursion_matches_pinocchios_aba_numeric_and_symbolic() {
    use symdyn::recursion::aba;
    let floating = [
        motion!("tests/data/reference/urdf/solo12.urdf", "solo12_floating"),
        motion!("tests/data/reference/urdf/g1.urdf", "g1_floating"),
    ];
    let cases = fixtures()
        .into_iter()
        .map(|c| (c, false))
        .chain(floating.into_iter().map(|c| (c, true)));
    for ((urdf, fx), floating_base) in cases {
        for symbolic in [false, true] {
            let opts = Options {
                symbolic,
                floating_base,
                mimic: !floating_base,
                ..Options::default()
            };
            let m = generate(urdf, &opts).expect("generates");
            let n = m.dof();
            let mut symbols = m.symbols.clone();
            let nle = m
                .outputs
                .iter()
                .find(|c| c.output == Output::Nle)
                .expect("h");
            let (hg, hn) = nle.recursive_form();
            // the base parameters of the model's regressor (numeric: their values stand in the slots)
            // (on the arms: the G1's regressor is long to build unoptimised)
            let sub = (!symbolic && !floating_base && n <= 12).then(|| {
                symdyn::identify::base_substitution(&m)
                    .expect("base parameters")
                    .0
            });
            let mut bases = vec![m.base.as_deref()];
            bases.extend(sub.as_ref().map(Some));
            // (form, whether it competes in the export: the model's own parameters)
            let mut forms = Vec::new();
            for r in m.framings() {
                for h in [None, Some((hg, hn))] {
                    for (b, &base) in bases.iter().enumerate() {
                        let form = aba::build(r, symbolic, base, h, &mut symbols);
                        forms.push((form.expect("an open tree"), b == 0));
                    }
                }
            }
            for (f, ((g, out), _)) in forms.iter().enumerate() {
                for (k, s) in fx.states.iter().enumerate() {
                    let ctx = format!("{} symbolic {symbolic} framing {f} state {k}", fx.name);
                    // a free-flyer's q: the base's position and quaternion (x y z w), then the joints; the
                    // graph reads the joints' angles and the orientation's entries
                    let (q, rot) = if floating_base {
                        let mut q = vec![0.0; n];
                        q[6..].copy_from_slice(&s.q[7..]);
                        let [x, y, z, w] = [s.q[3], s.q[4], s.q[5], s.q[6]];
                        (
                            q,
                            symdyn::robot::mat3::quaternion_matrix(x, y, z, w).to_vec(),
                        )
                    } else {
                        (s.q.clone(), Vec::new())
                    };
                    let v = symbols.values_with_tau(
                        &q,
                        &s.dq,
                        &vec![0.0; n],
                        &s.tau_fd,
                        &m.param_values,
                        &rot,
                    );
                    let ddq = g.eval(out, &v);
                    common::assert_vec(&format!("{ctx} ddq = aba"), &ddq, &s.ddq_fd);
                    let back = tau(&m, &s.q, &s.dq, &ddq, None);
                    let h = tau(&m, &s.q, &s.dq, &vec![0.0; n], None);
                    let scale = 1.0 + common::scale_of(&s.tau_fd) + common::scale_of(&h);
                    for (i, (a, b)) in back.iter().zip(&s.tau_fd).enumerate() {
                        assert!(
                            (a - b).abs() <= 1e-9 * scale,
                            "{ctx} P(aba(tau))[{i}] = {a}, tau {b}"
                        );
                    }
                }
            }
            let fd = prepared(&m);
            let code = fd
                .outputs
                .iter()
                .find(|c| c.output == Output::FD)
                .expect("FD built");
            let chosen = code.graph.counts(&code.nodes, &fd.symbols);
            for (f, ((g, out), _)) in forms.iter().enumerate().filter(|(_, x)| x.1) {
                let (g, out) = g.specialise(out, &symbols, |_| None);
                let (g, out) = symdyn::graph::opt::optimise(g, out, &symbols);
                let own = g.counts(&out, &symbols);
                assert!(
                    chosen.mul + chosen.add <= own.mul + own.add,
                    "{} symbolic {symbolic}: FD {chosen:?} dearer than the ABA of framing {f} {own:?}",
                    fx.name
                );
            }
        }
    }
}

/// With motor inertias (the inertia matrix the LTDL factors has them on its diagonal) the articulated-body
/// recursion adds each to its joint's D: P(q'') = tau with P's own Ia q'' terms, numeric and symbolic; a mimic
/// joint's model has no articulated-body form (its body moves with another DOF), and its FD stays the LTDL's.
#[test]
fn articulated_body_recursion_with_motor_inertia_and_where_it_does_not_apply() {
    use symdyn::recursion::aba;
    let mut rng = common::Rng(7);
    for symbolic in [false, true] {
        let opts = Options {
            symbolic,
            joint_terms: symdyn::robot::JointTerms {
                armature: true,
                ..Default::default()
            },
            ..Options::default()
        };
        let urdf = include_str!("../tests/data/reference/urdf/iiwa.urdf");
        let m = generate(urdf, &opts).expect("generates");
        let n = m.dof();
        let mut symbols = m.symbols.clone();
        let (g, out) =
            aba::build(&m.robot, symbolic, m.base.as_deref(), None, &mut symbols).expect("applies");
        for k in 0..5 {
            let q = rng.vec(n, 2.0);
            let dq = rng.vec(n, 2.0);
            let want = rng.vec(n, 20.0);
            let v = symbols.values_with_tau(&q, &dq, &vec![0.0; n], &want, &m.param_values, &[]);
            let ddq = g.eval(&out, &v);
            let back = tau(&m, &q, &dq, &ddq, None);
            let h = tau(&m, &q, &dq, &vec![0.0; n], None);
            let scale = 1.0 + common::scale_of(&want) + common::scale_of(&h);
            for i in 0..n {
                assert!(
                    (back[i] - want[i]).abs() <= 1e-9 * scale,
                    "symbolic {symbolic} state {k}: P(aba(tau))[{i}] = {}, tau {}",
                    back[i],
                    want[i]
                );
            }
        }
    }
    let mimic = generate(
        include_str!("../tests/data/stress_mimic.urdf"),
        &Options::default(),
    )
    .expect("generates");
    assert!(!aba::applies(&mimic.robot));
    let mut symbols = mimic.symbols.clone();
    assert!(aba::build(&mimic.robot, false, None, None, &mut symbols).is_none());
}

/// A pendulum by hand: mass m at distance l along x of a link turning about y, gravity -z, so that
/// P = (I_yy + m l^2 + Ia) q'' - m g l cos q + Fv q' + Fc sgn q' + Fo, and the forward dynamics is its solution
/// for q''; with the friction terms every form of FD (the LTDL's, the articulated-body recursion's) reads
/// tau - friction.
#[test]
fn forward_dynamics_subtracts_friction_a_pendulum_by_hand() {
    let urdf = r#"<robot name="pendulum">
  <link name="base"/>
  <link name="arm"><inertial><origin xyz="0.5 0 0"/><mass value="2"/>
    <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="swing" type="revolute"><parent link="base"/><child link="arm"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="10" velocity="5"/><dynamics damping="0.3" friction="0.2"/></joint>
</robot>"#;
    let (m, g, l, iyy) = (2.0, 9.81, 0.5, 0.01);
    let (fv, fc) = (0.3, 0.2);
    for symbolic in [false, true] {
        let mut joint_terms = symdyn::robot::JointTerms {
            armature: true,
            ..Default::default()
        };
        joint_terms
            .set_friction(&["viscous", "coulomb", "offset"])
            .expect("words");
        let opts = Options {
            symbolic,
            joint_terms,
            ..Options::default()
        };
        let model = prepared(&generate(urdf, &opts).expect("generates"));
        // symbolic: motor inertia and offset given values of their own (numeric: 0, as the URDF has none)
        let (ia, fo, params) = if symbolic {
            let mut p = model.param_values.clone();
            let at = |name: &str| {
                model
                    .symbols
                    .param_names
                    .iter()
                    .position(|n| n == name)
                    .unwrap_or_else(|| panic!("parameter {name}"))
            };
            p[at("Ia1")] = 0.05;
            p[at("Fo1")] = -0.4;
            (0.05, -0.4, Some(p))
        } else {
            (0.0, 0.0, None)
        };
        let cases: Vec<[Vec<f64>; 3]> = [
            (0.3, 1.5, 2.0),
            (-1.1, -0.7, -3.0),
            (2.0, 0.0, 0.5),
            (0.0, 4.0, 0.0),
        ]
        .iter()
        .map(|&(q, dq, t)| [vec![q], vec![dq], vec![t]])
        .collect();
        let mut hand = Vec::new();
        for [q, dq, tau] in &cases {
            let (q, dq, tau) = (q[0], dq[0], tau[0]);
            let sgn = if dq > 0.0 {
                1.0
            } else if dq < 0.0 {
                -1.0
            } else {
                0.0
            };
            let want =
                (tau + m * g * l * f64::cos(q) - fv * dq - fc * sgn - fo) / (iyy + m * l * l + ia);
            let got = model
                .forward_dynamics(&[q], &[dq], &[tau], params.as_deref())
                .expect("forward dynamics");
            assert!(
                (got[0] - want).abs() <= 1e-12 * (1.0 + want.abs()),
                "symbolic {symbolic} q {q} dq {dq} tau {tau}: ddq {} by hand {want}",
                got[0]
            );
            hand.push(want);
        }
        // the exported C: FD by hand, and P at that q'' gives tau back (Coulomb's sign included)
        #[cfg(not(target_family = "wasm"))]
        if let Some(c) = exported_motion(&model, params.as_deref(), &cases, symbolic) {
            for (k, ((fd, p), want)) in c.iter().zip(&hand).enumerate() {
                common::assert_vec(
                    &format!("symbolic {symbolic} state {k}: C ddq"),
                    fd,
                    &[*want],
                );
                common::assert_vec(
                    &format!("symbolic {symbolic} state {k}: C P"),
                    p,
                    &cases[k][2],
                );
            }
        }
    }
}

/// The iiwa with motor inertias and every friction term (symbolic, their values drawn; in base parameters
/// too, where friction may group with inertial parameters): the forward dynamics composed with P, which has
/// the joint terms, gives tau back, and the exported C's forward dynamics is the model's.
#[test]
#[cfg(not(target_family = "wasm"))]
fn forward_dynamics_with_friction_gives_tau_back_and_exports_it() {
    let urdf = include_str!("../tests/data/reference/urdf/iiwa.urdf");
    let mut rng = common::Rng(31);
    let mut joint_terms = symdyn::robot::JointTerms {
        armature: true,
        ..Default::default()
    };
    joint_terms
        .set_friction(&["viscous", "coulomb", "offset"])
        .expect("words");
    for base_params in [false, true] {
        let opts = Options {
            symbolic: true,
            base_params,
            joint_terms,
            ..Options::default()
        };
        let model = prepared(&generate(urdf, &opts).expect("generates"));
        let n = model.dof();
        let mut params = model.param_values.clone();
        for (k, name) in model.symbols.param_names.iter().enumerate() {
            if ["Ia", "Fv", "Fc", "Fo"].iter().any(|p| name.starts_with(p)) {
                params[k] = 0.1 + rng.vec(1, 0.5)[0].abs();
            }
        }
        let states: Vec<[Vec<f64>; 3]> = (0..4)
            .map(|k| {
                let mut dq = rng.vec(n, 2.0);
                if k == 3 {
                    dq[2] = 0.0;
                }
                [rng.vec(n, 2.0), dq, rng.vec(n, 20.0)]
            })
            .collect();
        let mut fd = Vec::new();
        for (k, [q, dq, want]) in states.iter().enumerate() {
            let ddq = model
                .forward_dynamics(q, dq, want, Some(&params))
                .expect("forward dynamics");
            let back = tau(&model, q, dq, &ddq, Some(&params));
            let h = tau(&model, q, dq, &vec![0.0; n], Some(&params));
            let scale = 1.0 + common::scale_of(want) + common::scale_of(&h);
            for i in 0..n {
                assert!(
                    (back[i] - want[i]).abs() <= 1e-9 * scale,
                    "base {base_params} state {k}: P(FD(tau))[{i}] = {}, tau {}",
                    back[i],
                    want[i]
                );
            }
            fd.push(ddq);
        }
        let Some(c) = exported_motion(&model, Some(&params), &states, base_params) else {
            continue;
        };
        for (k, (c, want)) in c.iter().zip(&fd).enumerate() {
            common::assert_vec(&format!("base {base_params} state {k}: C ddq"), &c.0, want);
            // the exported P at FD's q'' gives tau back
            common::assert_vec(
                &format!("base {base_params} state {k}: C P(ddq)"),
                &c.1,
                &states[k][2],
            );
        }
    }
}

/// The exported C's forward dynamics at each state (q, q', tau) and its inverse dynamics P at (q, q', that
/// q''), compiled by gcc (None without gcc, outside CI); `params` for a symbolic model.
#[cfg(not(target_family = "wasm"))]
fn exported_motion(
    model: &Model,
    params: Option<&[f64]>,
    states: &[[Vec<f64>; 3]],
    label: bool,
) -> Option<Vec<(Vec<f64>, Vec<f64>)>> {
    if !common::have_tool("gcc") {
        return None;
    }
    let n = model.dof();
    let d = common::out_dir(
        "c-friction",
        &format!("{}-{}", model.robot.name, if label { "a" } else { "b" }),
    );
    let export = |t| {
        symdyn::export(
            model,
            t,
            &symdyn::ExportOptions {
                outputs: vec![Output::P, Output::FD],
            },
        )
        .expect("exports")
    };
    let h = symdyn::export::c::header_name(model);
    std::fs::write(d.join("dynamics.c"), export(symdyn::Target::C)).unwrap();
    std::fs::write(d.join(&h), export(symdyn::Target::CHeader)).unwrap();
    let p = symdyn::export::names::prefix(&model.robot.name);
    let list = |v: &[f64]| {
        let items: Vec<String> = v.iter().map(|x| format!("{x:.17e}")).collect();
        format!("{{{}}}", items.join(", "))
    };
    let par = if params.is_some() { "P, " } else { "" };
    let mut drv = format!(
        "#include <stdio.h>\n#include \"{h}\"\nstatic const double P[] = {};\nstatic void pr(const double *v) {{\n    int i;\n    for (i = 0; i < {n}; i++) printf(\" %.17g\", v[i]);\n    printf(\"\\n\");\n}}\nint main(void) {{\n    double dd[{n}], t2[{n}];\n    (void)P;\n",
        list(params.unwrap_or(&[0.0]))
    );
    for [q, dq, t] in states {
        drv += &format!(
            "    {{\n        static const double q[] = {}, dq[] = {}, t[] = {};\n        {p}_forward_dynamics(q, dq, t, {par}dd);\n        pr(dd);\n        {p}_inverse_dynamics(q, dq, dd, {par}t2);\n        pr(t2);\n    }}\n",
            list(q),
            list(dq),
            list(t)
        );
    }
    drv += "    return 0;\n}\n";
    std::fs::write(d.join("main.c"), drv).unwrap();
    common::run(
        std::process::Command::new("gcc")
            .current_dir(&d)
            .args(common::C_FLAGS)
            .args(["main.c", "dynamics.c", "-lm", "-o", "main"]),
        "gcc",
    );
    let out = common::run(&mut std::process::Command::new(d.join("main")), "driver");
    let lines: Vec<Vec<f64>> = out
        .lines()
        .map(|l| {
            l.split_whitespace()
                .map(|x| x.parse().expect("a number"))
                .collect()
        })
        .collect();
    assert_eq!(
        lines.len(),
        2 * states.len(),
        "{}: printed lines",
        model.robot.name
    );
    Some(
        lines
            .chunks(2)
            .map(|c| (c[0].clone(), c[1].clone()))
            .collect(),
    )
}

/// dP's entries as Pinocchio's fixtures write them: dP/dq and dP/dq' as rows.
fn halves(d: &[f64], n: usize) -> [Vec<Vec<f64>>; 2] {
    [0, 1].map(|h| {
        (0..n)
            .map(|i| d[h * n * n + i * n..h * n * n + (i + 1) * n].to_vec())
            .collect()
    })
}

/// The base-parameter substitution of a model's regressor, a symbolic model's computed from its own
/// parameters (as the recursions that compete in base parameters read them).
fn base_substitution(m: &Model) -> symdyn::recursion::base_params::BaseSubstitution {
    let mut sub = symdyn::identify::base_substitution(m)
        .expect("base parameters")
        .0;
    if m.options.symbolic {
        let defs: Vec<&[(usize, f64)]> = sub.base.iter().map(|p| p.terms.as_slice()).collect();
        sub.computed = Some(std::sync::Arc::new(symdyn::expr::base_sums::plan(&defs)));
    }
    sub
}

/// The analytic derivatives of the recursion built directly (not through the choice of dP's form), in every
/// way of building them and every framing the model's recursions compete in, numeric and symbolic, in the
/// model's parameters and through its base parameters: Pinocchio's `computeRNEADerivatives` at the
/// fixtures' states; and the exported dP never dearer than any of them in the model's parameters.
#[test]
fn analytic_derivatives_match_pinocchios_rnea_derivatives() {
    use symdyn::recursion::rnea_derivatives::{self, MEETINGS};
    for (urdf, fx) in fixtures() {
        for symbolic in [false, true] {
            let opts = Options {
                symbolic,
                ..Options::default()
            };
            let m = generate(urdf, &opts).expect("generates");
            let n = m.dof();
            let mut symbols = m.symbols.clone();
            // (on the arms: the G1's regressor is long to build unoptimised)
            let sub = (n <= 12).then(|| base_substitution(&m));
            let mut bases = vec![m.base.as_deref()];
            bases.extend(sub.as_ref().map(Some));
            for (f, r) in m.framings().enumerate() {
                for (b, &base) in bases.iter().enumerate() {
                    for meeting in MEETINGS {
                        for in_plane in [false, true] {
                            let (g, out) = rnea_derivatives::build_with(
                                r,
                                symbolic,
                                in_plane,
                                meeting,
                                base,
                                &mut symbols,
                            )
                            .expect("an open tree on a fixed base");
                            for (k, s) in fx.states.iter().enumerate() {
                                let ctx = format!(
                                    "{} symbolic {symbolic} framing {f} base {b} {meeting:?} \
                                     in plane {in_plane} state {k}",
                                    fx.name
                                );
                                let v = symbols.values(&s.q, &s.dq, &s.ddq, &m.param_values, &[]);
                                let [dq, ddq] = halves(&g.eval(&out, &v), n);
                                common::assert_mat(&format!("{ctx} dtau_dq"), &dq, &s.dtau_dq);
                                common::assert_mat(&format!("{ctx} dtau_ddq"), &ddq, &s.dtau_dv);
                            }
                        }
                    }
                }
            }
            let exported = prepared(&m);
            let code = exported
                .outputs
                .iter()
                .find(|c| c.output == Output::DP)
                .expect("dP built");
            let chosen = code.graph.counts(&code.nodes, &exported.symbols);
            for (f, r) in m.framings().enumerate() {
                let (g, out) =
                    rnea_derivatives::build(r, symbolic, m.base.as_deref(), &mut symbols)
                        .expect("applies");
                let own = g.counts(&out, &symbols);
                assert!(
                    chosen.mul + chosen.add <= own.mul + own.add,
                    "{} symbolic {symbolic}: dP {chosen:?} dearer than the analytic form of framing {f} {own:?}",
                    fx.name
                );
            }
        }
    }
}

/// With motor inertia and viscous, Coulomb and offset friction (dP/dq' has each viscous coefficient on its
/// diagonal; sgn q', the offset and the motor inertia's q'' add nothing), numeric and symbolic, in every
/// framing and way of building it: central finite differences of P (with its joint terms) at random
/// states and parameters; on a mimic joint's model and on a free-flyer there is no analytic form.
#[test]
fn analytic_derivatives_with_joint_terms_are_finite_differences_of_p() {
    use symdyn::recursion::rnea_derivatives::{self, MEETINGS};
    let mut rng = common::Rng(41);
    let terms = symdyn::robot::JointTerms {
        armature: true,
        viscous: true,
        coulomb: true,
        offset: true,
    };
    for (name, urdf) in [
        (
            "stanford",
            symdyn::robot::bundled::robot("stanford").expect("bundled"),
        ),
        (
            "iiwa",
            include_str!("../tests/data/reference/urdf/iiwa.urdf"),
        ),
    ] {
        for symbolic in [false, true] {
            let opts = Options {
                symbolic,
                joint_terms: terms,
                ..Options::default()
            };
            let m = generate(urdf, &opts).expect("generates");
            let n = m.dof();
            let mut symbols = m.symbols.clone();
            let params: Vec<f64> = m
                .param_values
                .iter()
                .map(|p| p * (1.0 + 0.3 * rng.sym(1.0)))
                .collect();
            let states: Vec<State> = (0..2).map(|_| rng.state(n)).collect();
            for (f, r) in m.framings().enumerate() {
                for meeting in MEETINGS {
                    for in_plane in [false, true] {
                        let (g, out) = rnea_derivatives::build_with(
                            r,
                            symbolic,
                            in_plane,
                            meeting,
                            m.base.as_deref(),
                            &mut symbols,
                        )
                        .expect("applies");
                        for (k, s) in states.iter().enumerate() {
                            let v = symbols.values(&s.q, &s.dq, &s.ddq, &params, &[]);
                            let [dq, ddq] = halves(&g.eval(&out, &v), n);
                            let h = 1e-6;
                            let scale = 1.0
                                + common::scale_of(&tau(&m, &s.q, &s.dq, &s.ddq, Some(&params)));
                            for j in 0..n {
                                let shifted = |v: &[f64], e: f64| -> Vec<f64> {
                                    let mut v = v.to_vec();
                                    v[j] += e;
                                    v
                                };
                                let central = |plus: Vec<f64>, minus: Vec<f64>| -> Vec<f64> {
                                    plus.iter()
                                        .zip(minus)
                                        .map(|(a, b)| (a - b) / (2.0 * h))
                                        .collect()
                                };
                                let fq = central(
                                    tau(&m, &shifted(&s.q, h), &s.dq, &s.ddq, Some(&params)),
                                    tau(&m, &shifted(&s.q, -h), &s.dq, &s.ddq, Some(&params)),
                                );
                                let fv = central(
                                    tau(&m, &s.q, &shifted(&s.dq, h), &s.ddq, Some(&params)),
                                    tau(&m, &s.q, &shifted(&s.dq, -h), &s.ddq, Some(&params)),
                                );
                                for i in 0..n {
                                    for (what, got, want) in
                                        [("q", dq[i][j], fq[i]), ("dq", ddq[i][j], fv[i])]
                                    {
                                        assert!(
                                            (got - want).abs() <= 1e-6 * scale,
                                            "{name} symbolic {symbolic} framing {f} {meeting:?} \
                                             {in_plane} state {k}: dP{i}/d{what}{j} = {got}, \
                                             finite difference {want}"
                                        );
                                    }
                                }
                            }
                        }
                    }
                }
            }
            // the exported dP (whichever form won) agrees at the same states
            let exported = prepared(&m);
            let (g, out) =
                rnea_derivatives::build(&m.robot, symbolic, None, &mut symbols).expect("applies");
            for s in &states {
                let d = exported
                    .eval_derivatives(s, Some(&params))
                    .expect("derivatives");
                let v = symbols.values(&s.q, &s.dq, &s.ddq, &params, &[]);
                let [dq, ddq] = halves(&g.eval(&out, &v), n);
                common::assert_mat(&format!("{name} {symbolic} exported dq"), &d.dtau_dq, &dq);
                common::assert_mat(
                    &format!("{name} {symbolic} exported ddq"),
                    &d.dtau_ddq,
                    &ddq,
                );
            }
        }
    }
    let mimic = generate(
        include_str!("../tests/data/stress_mimic.urdf"),
        &Options::default(),
    )
    .expect("generates");
    let mut symbols = mimic.symbols.clone();
    assert!(rnea_derivatives::build(&mimic.robot, false, None, &mut symbols).is_none());
    // nor on a free-flyer, whose dP stays the derivatives of P's graph
    let free = generate(
        include_str!("../tests/data/reference/urdf/solo12.urdf"),
        &Options {
            floating_base: true,
            ..Options::default()
        },
    )
    .expect("generates");
    assert!(!rnea_derivatives::applies(&free.robot));
    let mut symbols = free.symbols.clone();
    assert!(rnea_derivatives::build(&free.robot, false, None, &mut symbols).is_none());
}
