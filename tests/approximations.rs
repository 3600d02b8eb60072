//! The statistics count every number a tolerance took for exact (`numeric::Approximations`): each counter is
//! non-zero where its tolerance decides (known by construction: a hand-made polynomial, angle or URDF), zero
//! where nothing is approximated, and the dropped addends equal an independent recount over the graph.

use std::collections::BTreeMap;
use symdyn::expr::{Angle, Poly, Symbols, Var};
use symdyn::graph::Node;
use symdyn::rules::numeric::{tallied, Approximations, CANCEL_TOL};
use symdyn::{generate, reduce, Model, Options};

const PUMA: &str = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/puma560.urdf"));
const PLANAR: &str = include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/robots/planar2r.urdf"));
const MIMIC_GRID: &str = include_str!(concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/approximations/mimic_grid.urdf"
));

fn reduced(urdf: &str, o: &Options) -> Model {
    let m = generate(urdf, o).expect("generates");
    reduce(&m, &Default::default()).expect("reduces")
}

fn symbolic() -> Options {
    Options {
        symbolic: true,
        ..Options::default()
    }
}

#[test]
fn cancellation_counts_residue_not_exact_zeros() {
    // 0.1 + 0.2 - 0.3 is 5.55e-17 in f64: residue of an exact zero, dropped and counted as approximated
    let (p, t) = tallied(|| {
        Poly::constant(0.1)
            .add(&Poly::constant(0.2))
            .sub(&Poly::constant(0.3))
    });
    assert!(p.is_zero());
    assert_eq!((t.dropped, t.approximations.cancelled), (1, 1));
    // 1 - 1 is exactly 0: dropped, not an approximation
    let (p, t) = tallied(|| Poly::constant(1.0).sub(&Poly::constant(1.0)));
    assert!(p.is_zero());
    assert_eq!((t.dropped, t.approximations.cancelled), (1, 0));
    // a product: (x + 0.1)(x - 0.1) + 0.01 ... the constant 0.01 - 0.1*0.1 is residue again
    let mut s = Symbols::default();
    let x = Poly::var(s.intern(Var::Q(0)));
    let (p, t) = tallied(|| {
        x.add(&Poly::constant(0.1))
            .mul(&x.sub(&Poly::constant(0.1)))
            .add(&Poly::constant(0.01))
    });
    assert_eq!(p.len(), 1, "x^2 left: {p:?}");
    assert_eq!(
        (t.dropped, t.approximations.cancelled),
        (2, 1),
        "0.1x - 0.1x exactly, 0.01 - 0.1*0.1 residue"
    );
}

#[test]
fn angles_off_the_grid_are_counted() {
    let (a, b) = (Angle::joint(0, 0.1, 0.0), Angle::joint(0, 0.2, 0.0));
    let (sum, gridded) = a.combine(&b, 1.0);
    assert_eq!(
        0.1 + 0.2,
        0.30000000000000004,
        "the f64 sum is off the grid"
    );
    assert_eq!(sum.terms, vec![(0, 0.3)]);
    assert_eq!(gridded, 1);
    let (sum, gridded) = Angle::joint(0, 0.5, 0.25).combine(&Angle::joint(0, 0.25, 0.5), 1.0);
    assert_eq!((sum.terms, sum.offset, gridded), (vec![(0, 0.75)], 0.75, 0));
}

/// Test-side development of the graph's outputs with polynomials as ordered maps, counting every addend that
/// cancels when like addends meet (the rule of `numeric::CANCEL_TOL`, relative to the larger contribution).
fn recount_dropped(m: &Model) -> usize {
    type P = BTreeMap<Vec<u32>, f64>;
    let g = &m.graph;
    let seen = g.reachable(&m.tau);
    let mut polys: Vec<Option<P>> = vec![None; g.nodes.len()];
    let mut dropped = 0;
    let get = |polys: &Vec<Option<P>>, a: u32| polys[a as usize].clone().expect("operand first");
    for (i, n) in g.nodes.iter().enumerate() {
        if !seen[i] {
            continue;
        }
        let mut acc: BTreeMap<Vec<u32>, (f64, f64)> = BTreeMap::new();
        let mut put = |m: Vec<u32>, k: f64| {
            let e = acc.entry(m).or_insert((0.0, 0.0));
            e.0 += k;
            e.1 = e.1.max(k.abs());
        };
        match *n {
            Node::Const(c) if c != 0.0 => put(vec![], c),
            Node::Const(_) => {}
            Node::Var(v) => put(vec![v], 1.0),
            Node::Add(a, b) | Node::Sub(a, b) => {
                let s = if matches!(n, Node::Sub(..)) {
                    -1.0
                } else {
                    1.0
                };
                for (m, k) in get(&polys, a) {
                    put(m, k);
                }
                for (m, k) in get(&polys, b) {
                    put(m, s * k);
                }
            }
            Node::Mul(a, b) => {
                let (x, y) = (get(&polys, a), get(&polys, b));
                for (ma, ka) in &x {
                    for (mb, kb) in &y {
                        let mut m: Vec<u32> = ma.iter().chain(mb).copied().collect();
                        m.sort_unstable();
                        put(m, ka * kb);
                    }
                }
            }
            Node::Neg(a) => {
                for (m, k) in get(&polys, a) {
                    put(m, -k);
                }
            }
            Node::Div(..) => {
                panic!("the model's graph has no quotient (only the forward dynamics does)")
            }
        }
        let mut p = P::new();
        for (m, (k, big)) in acc {
            if k.abs() <= CANCEL_TOL * big {
                dropped += 1;
            } else {
                p.insert(m, k);
            }
        }
        polys[i] = Some(p);
    }
    dropped
}

#[test]
fn dropped_addends_equal_an_independent_recount() {
    for (name, urdf, o) in [
        ("puma560", PUMA, Options::default()),
        ("puma560 symbolic", PUMA, symbolic()),
        ("planar2r", PLANAR, Options::default()),
    ] {
        let r = reduced(urdf, &o);
        let want = recount_dropped(&r);
        assert!(want > 0, "{name}: nothing cancels, the check is empty");
        assert_eq!(r.dropped_addends(), want, "{name}");
        let json = symdyn::model::stats::report(&r);
        assert_eq!(json["dropped_addends"], want, "{name}: stats");
    }
}

/// Each counter of a model that approximates nothing by that tolerance is 0.
fn zero_except(name: &str, a: Approximations, nonzero: &[&str]) {
    let all = [
        ("cancelled", a.cancelled),
        ("equated", a.equated),
        ("gridded", a.gridded),
        ("rounded", a.rounded),
        ("snapped", a.snapped),
        ("frames_snapped", a.frames_snapped),
        ("frames_rounded", a.frames_rounded),
    ];
    for (k, v) in all {
        if nonzero.contains(&k) {
            assert!(v > 0, "{name}: {k} is 0: {a:?}");
        } else {
            assert_eq!(v, 0, "{name}: {k}: {a:?}");
        }
    }
}

#[test]
fn the_planar_2r_approximates_nothing() {
    // link lengths 0.5 and 0.4 and masses that multiply without residue meeting: every cancellation exact
    for o in [Options::default(), symbolic()] {
        let r = reduced(PLANAR, &o);
        zero_except("planar2r", r.tally.approximations, &[]);
        assert!(r.dropped_addends() > 0, "it does cancel, exactly");
    }
}

#[test]
fn the_numeric_puma_cancels_residue_and_equates_coefficients() {
    // Corke's parameters multiply into coefficients that cancel to rounding residue and identity pairs whose
    // coefficients agree to 1e-16 relative but not bit for bit; its right angles are the f64 of pi/2 exactly
    let r = reduced(PUMA, &Options::default());
    // (its internal frames, placed from its axes, round a few numbers of their algebra)
    zero_except(
        "puma560",
        r.tally.approximations,
        &["cancelled", "equated", "frames_snapped", "frames_rounded"],
    );
    // the same counts in stats --json
    let json = symdyn::model::stats::report(&r);
    let a = &json["approximations"];
    for k in [
        "cancelled",
        "equated",
        "gridded",
        "rounded",
        "snapped",
        "frames_snapped",
        "frames_rounded",
    ] {
        assert!(a[k].is_u64(), "approximations.{k}: {a}");
    }
    assert_eq!(a["equated"], r.tally.approximations.equated);
}

#[test]
fn right_angles_written_1_5708_are_counted_when_snapped() {
    let text = PUMA.replace("1.5707963267948966", "1.5708");
    // the rpy angles of <joint> origins written 1.5708 (visuals are not part of the model)
    let in_joints: usize = text
        .split("<joint ")
        .skip(1)
        .map(|j| {
            j.split("</joint>")
                .next()
                .unwrap_or("")
                .matches("1.5708")
                .count()
        })
        .sum();
    assert_eq!(in_joints, 4, "joints 2, 4, 5, 6");
    let snap = Options {
        snap_angles: 1e-3,
        ..Options::default()
    };
    let r = reduced(&text, &snap);
    assert_eq!(r.tally.approximations.snapped, in_joints);
    // snapped, it is the exact PUMA: the same developed model, the same other counts
    let exact = reduced(PUMA, &Options::default());
    assert_eq!(r.dropped_addends(), exact.dropped_addends());
    assert_eq!(
        Approximations {
            snapped: 0,
            ..r.tally.approximations
        },
        exact.tally.approximations
    );
    // not snapped (the default tolerance): nothing taken as a right angle
    let m = generate(&text, &Options::default()).expect("generates");
    assert_eq!(m.tally.approximations.snapped, 0);
}

#[test]
fn off_grid_mimic_angles_and_residue_constants_are_counted() {
    // 0.1 q1 and 0.2 q1 meet in sin/cos identities: (0.1 + 0.2) q1 moved onto the grid; the origin's
    // y = -1.2246e-17 taken as 0 wherever the graph uses it
    let r = reduced(MIMIC_GRID, &Options::default());
    let a = r.tally.approximations;
    assert!(a.gridded > 0, "{a:?}");
    assert!(a.rounded > 0, "{a:?}");
    assert_eq!(a.snapped, 0, "{a:?}");
    // with exact binary multipliers (0.5 + 0.25) nothing is moved; with 0 written, nothing is rounded
    let exact = MIMIC_GRID
        .replace("multiplier=\"0.1\"", "multiplier=\"0.5\"")
        .replace("multiplier=\"0.2\"", "multiplier=\"0.25\"")
        .replace("-1.2246e-17", "0");
    let e = reduced(&exact, &Options::default()).tally.approximations;
    assert_eq!((e.gridded, e.rounded), (0, 0), "{e:?}");
    // rounding the residue away changes nothing: the same model as writing 0
    let zero = MIMIC_GRID.replace("-1.2246e-17", "0");
    let z = reduced(&zero, &Options::default());
    assert_eq!(z.tally.approximations.rounded, 0);
    for (x, y) in r.expressions.iter().zip(&z.expressions) {
        assert_eq!(x.developed, y.developed, "{}", x.name);
    }
}

#[test]
fn identities_on_near_equal_coefficients_are_counted() {
    use symdyn::expr::trig::eliminate;
    use symdyn::expr::Mono;
    let mut s = Symbols::default();
    let q = Angle::joint(0, 1.0, 0.0);
    let (sin, cos) = match (s.sin(q.clone()), s.cos(q)) {
        (symdyn::expr::symbols::Trig::Var(_, a), symdyn::expr::symbols::Trig::Var(_, b)) => (a, b),
        _ => unreachable!("q1 is a variable angle"),
    };
    let k = 0.3;
    for (kc, want) in [(0.3, 0), (0.3 * (1.0 + 1e-13), 1)] {
        // k sin^2 q + kc cos^2 q: kc within COEF_EQ_TOL of k is taken as k (counted), k exactly is not
        let p = Poly::from_terms([(Mono::var(sin, 2), k), (Mono::var(cos, 2), kc)]);
        let ((r, st), t) = tallied(|| eliminate(&p, &mut s, &symdyn::Limits::default()));
        assert_eq!(st.identities, 1);
        assert_eq!(r.len(), 1, "{r:?}");
        assert_eq!(t.approximations.equated, want, "kc = {kc}");
    }
}

/// The PUMA 560 with joint 3's axis (parallel to joint 2's) written off by `tilt` rad.
fn puma_tilted(tilt: &str) -> String {
    let axis = "<axis xyz=\"0 0 1\"/>";
    let third = PUMA.match_indices(axis).nth(2).expect("joint 3's axis").0;
    format!(
        "{}<axis xyz=\"0 {tilt} 1\"/>{}",
        &PUMA[..third],
        &PUMA[third + axis.len()..]
    )
}

#[test]
fn internal_frames_of_axes_off_by_a_tiny_amount_are_counted() {
    let exact = reduced(PUMA, &Options::default());
    let tilted = reduced(&puma_tilted("1e-13"), &Options::default());
    let (a, e) = (tilted.tally.approximations, exact.tally.approximations);
    // joints 2 and 3 taken as parallel, and the rotation residue of the tilt taken as 0 and 1
    assert!(a.frames_snapped > e.frames_snapped, "{a:?} against {e:?}");
    // which makes it the customised model of the exact PUMA: the same developed expressions
    for (x, y) in tilted.expressions.iter().zip(&exact.expressions) {
        assert_eq!(x.developed.len(), y.developed.len(), "{}", x.name);
    }
    let json = symdyn::model::stats::report(&tilted);
    assert_eq!(json["approximations"]["frames_snapped"], a.frames_snapped);
    // a tilt the tolerances do not take (1e-6 rad) is counted by neither, and the model is larger
    let real = reduced(&puma_tilted("1e-6"), &Options::default());
    let r = real.tally.approximations;
    assert!(r.frames_snapped <= e.frames_snapped, "{r:?} against {e:?}");
    let size = |m: &Model| {
        m.expressions
            .iter()
            .map(|x| x.developed.len())
            .sum::<usize>()
    };
    assert!(
        size(&real) > size(&exact),
        "{} against {}",
        size(&real),
        size(&exact)
    );
    // in the URDF's frames there is no frame algebra to count
    let urdf = Options {
        frames: symdyn::model::Frames::Urdf,
        ..Options::default()
    };
    let u = reduced(&puma_tilted("1e-13"), &urdf).tally.approximations;
    assert_eq!((u.frames_snapped, u.frames_rounded), (0, 0), "{u:?}");
}
