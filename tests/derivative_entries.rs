//! The derivative entries dP_i/dq_j and dP_i/dq'_j as developed and reduced expressions: against a hand
//! derivation for the planar 2R, Pinocchio's `computeRNEADerivatives` (fixtures by
//! scripts/make_motion_fixtures.py), central finite differences of P; their names, LaTeX and limits.

mod common;
use common::MotionFixture;
use symdyn::expr::analytic::{self, ExprKind};
use symdyn::recursion::forms::Output;
use symdyn::{generate, reduce, Form, Model, Options, ReduceOptions, Selection, State};

macro_rules! motion {
    ($urdf:literal, $name:literal) => {
        (
            $name,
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

const PLANAR: &str = include_str!("../robots/planar2r.urdf");

/// The model reduced with the derivative entries developed (`--develop dP`).
fn with_derivatives(urdf: &str, symbolic: bool) -> Model {
    let o = Options {
        symbolic,
        ..Options::default()
    };
    let m = generate(urdf, &o).expect("generates");
    reduce(
        &m,
        &ReduceOptions {
            develop: Selection::Outputs(vec![Output::DP]),
            ..ReduceOptions::default()
        },
    )
    .expect("reduces")
}

/// Entry (i, j) of dP/dq (or dP/dq') from the developed or the reduced expression at a state; 0 for an entry
/// that is identically zero.
fn entry(m: &Model, values: &[f64], kind: ExprKind, i: usize, j: usize, reduced: bool) -> f64 {
    let name = analytic::expr_name(kind, &[i, j], m.dof());
    let e = m
        .expression(&name)
        .unwrap_or_else(|| panic!("{name} is developed ({:?})", m.not_developed(&name)));
    let p = if reduced {
        e.reduced.as_ref().expect("reduced form")
    } else {
        &e.developed
    };
    p.eval(values)
}

fn matrices(m: &Model, s: &State, reduced: bool) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let v = m.values(s, None).unwrap();
    let n = m.dof();
    let mat = |k| {
        (0..n)
            .map(|i| (0..n).map(|j| entry(m, &v, k, i, j, reduced)).collect())
            .collect()
    };
    (mat(ExprKind::DPDq), mat(ExprKind::DPDdq))
}

/// The planar 2R's inverse dynamics by hand (rods in a vertical plane, gravity g along -y of the DH base):
/// with a = I2 + m2 (lc2^2 + l1 lc2 c2), k = m2 l1 lc2,
///   P1 = (I1 + I2 + m1 lc1^2 + m2 (l1^2 + lc2^2 + 2 l1 lc2 c2)) q1'' + a q2'' - k s2 (2 q1' q2' + q2'^2)
///        + g (m1 lc1 + m2 l1) c1 + g m2 lc2 c12
///   P2 = a q1'' + (I2 + m2 lc2^2) q2'' + k s2 q1'^2 + g m2 lc2 c12,
/// differentiated term by term.
fn planar_by_hand(s: &State) -> ([[f64; 2]; 2], [[f64; 2]; 2]) {
    // robots/planar2r.urdf: masses, centres of mass on the rods, rod lengths, g
    let (m1, m2, l1, lc1, lc2, g) = (1.2, 0.8, 0.5, 0.25, 0.2, 9.81);
    let (q, dq, ddq) = (&s.q, &s.dq, &s.ddq);
    let (s1, s2, c2, s12) = (q[0].sin(), q[1].sin(), q[1].cos(), (q[0] + q[1]).sin());
    let k = m2 * l1 * lc2;
    let dq_ = [
        [
            -g * (m1 * lc1 + m2 * l1) * s1 - g * m2 * lc2 * s12,
            -2.0 * k * s2 * ddq[0]
                - k * s2 * ddq[1]
                - k * c2 * (2.0 * dq[0] * dq[1] + dq[1] * dq[1])
                - g * m2 * lc2 * s12,
        ],
        [
            -g * m2 * lc2 * s12,
            -k * s2 * ddq[0] + k * c2 * dq[0] * dq[0] - g * m2 * lc2 * s12,
        ],
    ];
    let ddq_ = [
        [-2.0 * k * s2 * dq[1], -2.0 * k * s2 * (dq[0] + dq[1])],
        [2.0 * k * s2 * dq[0], 0.0],
    ];
    (dq_, ddq_)
}

#[test]
fn the_planar_2r_entries_equal_the_hand_derivation() {
    for symbolic in [false, true] {
        let m = with_derivatives(PLANAR, symbolic);
        let mut rng = common::Rng(0x2e2d_5eed ^ symbolic as u64);
        for _ in 0..20 {
            let s = rng.state(2);
            let (want_q, want_dq) = planar_by_hand(&s);
            for reduced in [false, true] {
                let (got_q, got_dq) = matrices(&m, &s, reduced);
                let ctx = format!("planar2r symbolic={symbolic} reduced={reduced}");
                common::assert_mat(
                    &format!("{ctx} dP/dq"),
                    &got_q,
                    &want_q.iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
                );
                common::assert_mat(
                    &format!("{ctx} dP/dq'"),
                    &got_dq,
                    &want_dq.iter().map(|r| r.to_vec()).collect::<Vec<_>>(),
                );
            }
        }
        // the hand derivation's shape (numeric: the symbolic model's link 2 has MX2 and MY2): dP2/dq'2
        // vanishes, dP1/dq'1 is one addend (-2 k s2 q2'), dP1/dq2 five after the identities (s2 q1'',
        // s2 q2'', c2 q1' q2', c2 q2'^2, s12)
        let addends = |name: &str| m.expression(name).unwrap().best().len();
        assert_eq!(addends("dP2/ddq2"), 0);
        if !symbolic {
            assert_eq!(addends("dP1/ddq1"), 1);
            assert_eq!(addends("dP2/dq1"), 1);
            assert_eq!(addends("dP1/dq2"), 5);
        }
    }
}

#[test]
fn the_entries_equal_pinocchio_rnea_derivatives() {
    let robots = [
        motion!("robots/planar2r.urdf", "planar2r"),
        motion!("robots/puma560.urdf", "puma560"),
        motion!("robots/stanford.urdf", "stanford"),
        motion!("tests/data/stress.urdf", "stress"),
        motion!("tests/data/reference/urdf/ur5.urdf", "ur5"),
    ];
    for (name, urdf, fx) in robots {
        // the symbolic model at the URDF's values too, for the arms small enough to develop quickly
        let symbolic: &[bool] = if name == "ur5" {
            &[false]
        } else {
            &[false, true]
        };
        for &sym in symbolic {
            let m = with_derivatives(urdf, sym);
            assert_eq!(m.dof_names(), fx.dof_names, "{name}: DOF order");
            assert!(
                m.undeveloped.is_empty(),
                "{name}: every entry developed ({:?})",
                m.undeveloped
            );
            for (k, st) in fx.states.iter().enumerate() {
                let s = State {
                    q: st.q.clone(),
                    dq: st.dq.clone(),
                    ddq: st.ddq.clone(),
                };
                for reduced in [false, true] {
                    let (dq, ddq) = matrices(&m, &s, reduced);
                    let ctx = format!("{name} symbolic={sym} state {k} reduced={reduced}");
                    common::assert_mat(&format!("{ctx} dtau_dq"), &dq, &st.dtau_dq);
                    common::assert_mat(&format!("{ctx} dtau_dv"), &ddq, &st.dtau_dv);
                }
            }
        }
    }
}

/// Central differences of the graph's P, step h: error O(h^2) plus rounding O(eps / h).
fn finite_differences(m: &Model, s: &State) -> (Vec<Vec<f64>>, Vec<Vec<f64>>) {
    let h = 1e-6;
    let n = m.dof();
    let tau = |s: &State| m.eval(s, None, Form::Graph).unwrap().tau;
    let mut dq = vec![vec![0.0; n]; n];
    let mut ddq = vec![vec![0.0; n]; n];
    for j in 0..n {
        for (wrt, out) in [(0, &mut dq), (1, &mut ddq)] {
            let (mut a, mut b) = (s.clone(), s.clone());
            let (xa, xb) = if wrt == 0 {
                (&mut a.q, &mut b.q)
            } else {
                (&mut a.dq, &mut b.dq)
            };
            xa[j] += h;
            xb[j] -= h;
            let (ta, tb) = (tau(&a), tau(&b));
            for (row, (x, y)) in out.iter_mut().zip(ta.iter().zip(&tb)) {
                row[j] = (x - y) / (2.0 * h);
            }
        }
    }
    (dq, ddq)
}

#[test]
fn the_entries_equal_finite_differences_of_p() {
    let robots = [
        ("planar2r", PLANAR, false),
        ("stress", include_str!("data/stress.urdf"), false),
        (
            "stress_mimic",
            include_str!("data/stress_mimic.urdf"),
            false,
        ),
        (
            "stanford symbolic",
            include_str!("../robots/stanford.urdf"),
            true,
        ),
        ("rx90", include_str!("../robots/rx90.urdf"), false),
    ];
    for (name, urdf, symbolic) in robots {
        let m = with_derivatives(urdf, symbolic);
        let n = m.dof();
        let mut rng = common::Rng(0x0fd0_0001 + n as u64);
        for k in 0..5 {
            let s = rng.state(n);
            let (want_q, want_dq) = finite_differences(&m, &s);
            for reduced in [false, true] {
                let (got_q, got_dq) = matrices(&m, &s, reduced);
                for (what, got, want) in [("dP/dq", &got_q, &want_q), ("dP/dq'", &got_dq, &want_dq)]
                {
                    let scale = want.iter().flatten().fold(1.0f64, |a, x| a.max(x.abs()));
                    for (i, (gr, wr)) in got.iter().zip(want.iter()).enumerate() {
                        for (j, (&a, &b)) in gr.iter().zip(wr).enumerate() {
                            assert!(
                                (a - b).abs() <= 1e-6 * scale,
                                "{name} state {k} reduced={reduced} {what}[{i}][{j}]: {a} vs finite \
                                 differences {b}"
                            );
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn names_parse_back_and_bad_names_are_refused() {
    for n in [2, 6, 12] {
        for kind in ExprKind::DERIVATIVES {
            for (i, j) in [(0, 0), (1, n - 1), (n - 1, 0)] {
                let name = analytic::expr_name(kind, &[i, j], n);
                assert_eq!(
                    analytic::parse_name(&name, n),
                    Some((kind, vec![i, j])),
                    "{name}"
                );
            }
        }
    }
    assert_eq!(analytic::expr_name(ExprKind::DPDq, &[0, 1], 2), "dP1/dq2");
    assert_eq!(analytic::expr_name(ExprKind::DPDdq, &[1, 0], 2), "dP2/ddq1");
    assert_eq!(
        analytic::expr_name(ExprKind::DPDq, &[9, 10], 12),
        "dP10/dq11"
    );
    for bad in [
        "dP0/dq1",
        "dP3/dq1",
        "dP1/dq3",
        "dP1/dddq1",
        "dP1dq1",
        "dP1/dq",
        "dP/dq1",
        "dP01/dq1",
        "dP1/dq+1",
        "dP1/dq1 ",
        "dP1/dx1",
    ] {
        assert_eq!(analytic::parse_name(bad, 2), None, "{bad}");
    }
    assert_eq!(
        analytic::latex_name(ExprKind::DPDdq, &[0, 1], 2),
        "\\frac{\\partial P_{1}}{\\partial \\dot{q}_{2}}"
    );
    // a selection by name develops just those (and the P_i they come from)
    let g = generate(PLANAR, &Options::default()).unwrap();
    let r = reduce(
        &g,
        &ReduceOptions {
            develop: Selection::Names(vec!["dP1/dq2".into(), "dP2/ddq1".into()]),
            ..ReduceOptions::default()
        },
    )
    .unwrap();
    assert!(r.expression("dP1/dq2").is_some() && r.expression("dP2/ddq1").is_some());
    assert!(r.expression("dP1/dq1").is_none());
    let e = reduce(
        &g,
        &ReduceOptions {
            develop: Selection::Names(vec!["dP1/dq3".into()]),
            ..ReduceOptions::default()
        },
    );
    assert!(
        matches!(e, Err(symdyn::Error::UnknownExpression(ref s)) if s == "dP1/dq3"),
        "{e:?}"
    );
    // a floating base's entries are refused, with a message that says why
    let f = generate(
        PLANAR,
        &Options {
            floating_base: true,
            ..Options::default()
        },
    )
    .unwrap();
    let e = reduce(
        &f,
        &ReduceOptions {
            develop: Selection::Names(vec!["dP7/dq8".into()]),
            ..ReduceOptions::default()
        },
    );
    let r = e.expect("the refusal is recorded, the reduction goes on");
    assert!(r.expression("dP7/dq8").is_none());
    let u = r
        .not_developed("dP7/dq8")
        .expect("recorded as not developed");
    assert_eq!(
        u.message,
        "dP7/dq8: the derivative entries are developed for a fixed base (a floating base's orientation is \
         no coordinate of the developed expressions); the output dP computes them as code"
    );
}

#[test]
fn the_reduction_report_counts_the_entries() {
    let m = with_derivatives(include_str!("../robots/puma560.urdf"), false);
    let st = symdyn::model::stats::report(&m);
    let names: Vec<&str> = st["expressions"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["name"].as_str().unwrap())
        .collect();
    assert_eq!(names.iter().filter(|n| n.starts_with("dP")).count(), 72);
    // the developed phase's addends are the sum over every developed expression, the entries included
    let developed: usize = m.expressions.iter().map(|e| e.developed.len()).sum();
    let of_entries: usize = m
        .expressions
        .iter()
        .filter(|e| ExprKind::DERIVATIVES.contains(&e.kind))
        .map(|e| e.developed.len())
        .sum();
    assert!(of_entries > 0);
    assert_eq!(
        st["phases"][0]["counts"]["addends"].as_u64(),
        Some(developed as u64)
    );
    // the identities applied to the entries too: fewer addends after than before
    let reduced: usize = m
        .expressions
        .iter()
        .filter(|e| ExprKind::DERIVATIVES.contains(&e.kind))
        .map(|e| e.best().len())
        .sum();
    assert!(reduced < of_entries, "{reduced} < {of_entries}");
    // and the trace replays an entry's reduction (from the same developed polynomial)
    let mut g = generate(include_str!("../robots/puma560.urdf"), &Options::default()).unwrap();
    let t = symdyn::export::trace::trace(&mut g, "dP2/dq3").unwrap();
    let e = m.expression("dP2/dq3").unwrap();
    assert_eq!(t.developed_addends, e.developed.len());
    assert!(t.identities > 0 && t.reduced_addends < t.developed_addends);
}

#[test]
fn limits_leave_entries_not_developed_with_their_reason() {
    let o = Options {
        max_addends: 8,
        ..Options::default()
    };
    let m = generate(include_str!("../robots/puma560.urdf"), &o).unwrap();
    let r = reduce(
        &m,
        &ReduceOptions {
            develop: Selection::Outputs(vec![Output::DP]),
            ..ReduceOptions::default()
        },
    )
    .unwrap();
    let u = r.not_developed("dP1/dq2").expect("dP1/dq2 over the budget");
    assert_eq!(u.reason, "budget", "{u:?}");
    // a floating base's entries are code only, said so
    let fb = Options {
        floating_base: true,
        ..Options::default()
    };
    let mut f = generate(PLANAR, &fb).unwrap();
    let e = f
        .develop_expression("dP7/dq7", &mut |_, _, _| true)
        .map(|_| ())
        .unwrap_err();
    assert!(e.to_string().contains("fixed base"), "{e}");
}

#[cfg(not(target_family = "wasm"))]
#[test]
fn the_latex_document_lists_the_entries_and_compiles() {
    let m = generate(PLANAR, &Options::default()).unwrap();
    let m = reduce(&m, &ReduceOptions::default()).unwrap();
    let eo = symdyn::export::ExportOptions {
        outputs: vec![Output::DP],
    };
    let doc = symdyn::export(&m, symdyn::Target::Latex, &eo).unwrap();
    assert!(
        doc.contains("\\frac{\\partial P_{1}}{\\partial q_{2}} &= "),
        "{doc}"
    );
    assert!(doc.contains("\\frac{\\partial P_{2}}{\\partial \\dot{q}_{1}} &= "));
    // FD stays code only
    let fd = symdyn::export::ExportOptions {
        outputs: vec![Output::FD],
    };
    let e = symdyn::export(&m, symdyn::Target::Latex, &fd).unwrap_err();
    assert!(e.to_string().contains("written as code"), "{e}");
    let sym = generate(
        PLANAR,
        &Options {
            symbolic: true,
            ..Options::default()
        },
    )
    .unwrap();
    let sdoc = symdyn::export(&sym, symdyn::Target::Latex, &eo).unwrap();
    assert!(sdoc.contains("\\partial P_{1}"));
    for (name, d) in [("planar2r_dP", &doc), ("planar2r_symbolic_dP", &sdoc)] {
        if !common::assert_latex_fits_page(name, d) {
            return;
        }
    }
}
