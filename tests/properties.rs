//! Physical and structural properties of the model at many random states (deterministic xorshift, so the same
//! states natively and in wasm): the planar 2R arm against its textbook closed form; M symmetric positive
//! definite; dM/dt - 2C skew-symmetric and C + C^T = dM/dt (Christoffel form); symbolic parameters evaluated at
//! their URDF values equal the numeric model; the Newton-Euler graph equals the developed expressions.

// matrix code reads best with indices
#![allow(clippy::needless_range_loop)]

#[cfg(target_family = "wasm")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use symdyn::{generate_developed, Dynamics, Form, Model, Options, State};

mod common;
use common::Rng;

macro_rules! urdf {
    ($path:literal) => {
        include_str!(concat!(env!("CARGO_MANIFEST_DIR"), "/", $path))
    };
}

const PLANAR: &str = urdf!("robots/planar2r.urdf");
const PUMA: &str = urdf!("robots/puma560.urdf");
const STANFORD: &str = urdf!("robots/stanford.urdf");
const UR5: &str = urdf!("tests/data/reference/urdf/ur5.urdf");
const PANDA: &str = urdf!("tests/data/reference/urdf/panda_arm.urdf");
const SOLO: &str = urdf!("tests/data/reference/urdf/solo12.urdf");
const STRESS: &str = urdf!("tests/data/stress.urdf");

fn numeric(urdf: &str) -> Model {
    generate_developed(urdf, &Options::default()).expect("generates")
}

fn scale(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |s: f64, x| s.max(x.abs()))
}

fn mscale(m: &[Vec<f64>]) -> f64 {
    m.iter().map(|r| scale(r)).fold(0.0, f64::max)
}

/// |got - want| <= rel * scale + 1e-12, entrywise, scale = the largest |want| of the whole vector.
fn assert_vec(what: &str, got: &[f64], want: &[f64], rel: f64) {
    assert_eq!(got.len(), want.len(), "{what}: length");
    let tol = rel * scale(want) + 1e-12;
    for (i, (a, b)) in got.iter().zip(want).enumerate() {
        assert!(
            (a - b).abs() <= tol,
            "{what}[{i}]: got {a}, want {b} (diff {:e}, tol {tol:e})",
            a - b
        );
    }
}

fn assert_mat(what: &str, got: &[Vec<f64>], want: &[Vec<f64>], rel: f64) {
    assert_eq!(got.len(), want.len(), "{what}: rows");
    let tol = rel * mscale(want) + 1e-12;
    for (i, (ra, rb)) in got.iter().zip(want).enumerate() {
        assert_eq!(ra.len(), rb.len(), "{what}: columns of row {i}");
        for (j, (a, b)) in ra.iter().zip(rb).enumerate() {
            assert!(
                (a - b).abs() <= tol,
                "{what}[{i}][{j}]: got {a}, want {b} (diff {:e}, tol {tol:e})",
                a - b
            );
        }
    }
}

fn assert_dynamics(what: &str, got: &Dynamics, want: &Dynamics, rel: f64) {
    assert_vec(&format!("{what} tau"), &got.tau, &want.tau, rel);
    assert_vec(&format!("{what} g"), &got.g, &want.g, rel);
    assert_vec(&format!("{what} n"), &got.n, &want.n, rel);
    assert_mat(&format!("{what} M"), &got.m, &want.m, rel);
    assert_mat(&format!("{what} C"), &got.c, &want.c, rel);
}

// ---------------------------------------------------------------------------------------------------------
// Planar 2R arm: the textbook model (Spong, Hutchinson & Vidyasagar, ch. 7; Siciliano et al., sec. 7.3.2)
// with the numbers of robots/planar2r.urdf: rods of length l1 = 0.5, l2 = 0.4, masses m1 = 1.2, m2 = 0.8,
// centres of mass at lc1 = 0.25, lc2 = 0.2 along the rods, inertias about the COM and the joint axes
// I1 = 0.025, I2 = 0.0107; joint axes parallel, gravity 9.81 along -y of the base (the plane is vertical).

const L1: f64 = 0.5;
const LC1: f64 = 0.25;
const LC2: f64 = 0.2;
const M1: f64 = 1.2;
const M2: f64 = 0.8;
const I1: f64 = 0.025;
const I2: f64 = 0.0107;
const G: f64 = 9.81;

/// (H, C (Christoffel), g) of the 2R arm by hand.
fn planar_closed_form(q: &[f64], dq: &[f64]) -> (Vec<Vec<f64>>, Vec<Vec<f64>>, Vec<f64>) {
    let (c2, s2) = (q[1].cos(), q[1].sin());
    let h11 = I1 + I2 + M1 * LC1 * LC1 + M2 * (L1 * L1 + LC2 * LC2 + 2.0 * L1 * LC2 * c2);
    let h12 = I2 + M2 * (LC2 * LC2 + L1 * LC2 * c2);
    let h22 = I2 + M2 * LC2 * LC2;
    // h = -m2 l1 lc2 sin q2; C = [[h dq2, h (dq1 + dq2)], [-h dq1, 0]]
    let h = -M2 * L1 * LC2 * s2;
    let c = vec![vec![h * dq[1], h * (dq[0] + dq[1])], vec![-h * dq[0], 0.0]];
    // potential V = g (m1 lc1 sin q1 + m2 (l1 sin q1 + lc2 sin(q1 + q2))), g_i = dV/dq_i
    let c1 = q[0].cos();
    let c12 = (q[0] + q[1]).cos();
    let g = vec![
        G * ((M1 * LC1 + M2 * L1) * c1 + M2 * LC2 * c12),
        G * M2 * LC2 * c12,
    ];
    (vec![vec![h11, h12], vec![h12, h22]], c, g)
}

#[test]
fn planar_2r_matches_the_textbook_closed_form() {
    let numeric = numeric(PLANAR);
    let symbolic = generate_developed(
        PLANAR,
        &Options {
            symbolic: true,
            ..Options::default()
        },
    )
    .expect("symbolic generates");
    let reduced = symdyn::reduce(&numeric, &Default::default()).expect("reduces");
    assert_eq!(numeric.dof_names(), ["joint1", "joint2"]);
    let mut rng = Rng(17);
    for k in 0..200 {
        let s = rng.state(2);
        let (h, c, g) = planar_closed_form(&s.q, &s.dq);
        let mv = |m: &Vec<Vec<f64>>, v: &[f64]| -> Vec<f64> {
            m.iter()
                .map(|r| r.iter().zip(v).map(|(a, b)| a * b).sum())
                .collect()
        };
        let n = mv(&c, &s.dq);
        let hdd = mv(&h, &s.ddq);
        let tau: Vec<f64> = (0..2).map(|i| hdd[i] + n[i] + g[i]).collect();
        let want = Dynamics { tau, m: h, c, g, n };
        for (name, m) in [
            ("numeric", &numeric),
            ("symbolic", &symbolic),
            ("reduced", &reduced),
        ] {
            for form in [Form::Graph, Form::Developed, Form::Reduced] {
                let d = m.eval(&s, None, form).expect("evaluates");
                assert_dynamics(
                    &format!("planar 2R {name} {form:?} state {k}"),
                    &d,
                    &want,
                    1e-12,
                );
            }
        }
    }
}

// ---------------------------------------------------------------------------------------------------------
// M symmetric positive definite.

/// Cholesky factorisation; Err(pivot index, pivot) when M is not positive definite.
fn cholesky(m: &[Vec<f64>]) -> Result<Vec<Vec<f64>>, (usize, f64)> {
    let n = m.len();
    let mut l = vec![vec![0.0; n]; n];
    for j in 0..n {
        let d = m[j][j] - (0..j).map(|k| l[j][k] * l[j][k]).sum::<f64>();
        if d <= 0.0 || !d.is_finite() {
            return Err((j, d));
        }
        l[j][j] = d.sqrt();
        for i in j + 1..n {
            l[i][j] = (m[i][j] - (0..j).map(|k| l[i][k] * l[j][k]).sum::<f64>()) / l[j][j];
        }
    }
    Ok(l)
}

fn check_spd(name: &str, urdf: &str, states: usize) {
    let model = numeric(urdf);
    let n = model.dof();
    let mut rng = Rng(0xdead_beef ^ n as u64);
    for k in 0..states {
        let s = rng.state(n);
        for form in [Form::Developed, Form::Graph] {
            let d = model.eval(&s, None, form).expect("evaluates");
            let sc = mscale(&d.m);
            for i in 0..n {
                for j in 0..i {
                    assert!(
                        (d.m[i][j] - d.m[j][i]).abs() <= 1e-12 * sc,
                        "{name} {form:?} state {k}: M[{i}][{j}] = {} but M[{j}][{i}] = {}",
                        d.m[i][j],
                        d.m[j][i]
                    );
                }
            }
            if let Err((j, p)) = cholesky(&d.m) {
                panic!("{name} {form:?} state {k}: M not positive definite (pivot {j} = {p})");
            }
        }
    }
}

#[test]
fn inertia_matrix_is_spd_ur5() {
    check_spd("ur5", UR5, 60);
}

#[test]
fn inertia_matrix_is_spd_panda_arm() {
    check_spd("panda_arm", PANDA, 20);
}

#[test]
fn inertia_matrix_is_spd_solo12() {
    check_spd("solo12", SOLO, 60);
}

#[test]
fn inertia_matrix_is_spd_puma560() {
    check_spd("puma560", PUMA, 60);
}

// ---------------------------------------------------------------------------------------------------------
// dM/dt - 2C is skew-symmetric, and C + C^T = dM/dt (C in Christoffel form). dM/dt = sum_k dM/dq_k dq_k by a
// central difference of M along dq: (M(q + h dq) - M(q - h dq)) / 2h.

fn check_christoffel(name: &str, urdf: &str, states: usize, forms: &[Form]) {
    let model = numeric(urdf);
    let n = model.dof();
    let mut rng = Rng(0x5eed ^ n as u64);
    let h = 1e-5;
    for k in 0..states {
        let s = rng.state(n);
        for &form in forms {
            let d = model.eval(&s, None, form).expect("evaluates");
            let at = |t: f64| {
                let q: Vec<f64> = s.q.iter().zip(&s.dq).map(|(q, v)| q + t * v).collect();
                let st = State {
                    q,
                    dq: s.dq.clone(),
                    ddq: s.ddq.clone(),
                };
                model.eval(&st, None, form).expect("evaluates").m
            };
            let (mp, mm) = (at(h), at(-h));
            let mdot: Vec<Vec<f64>> = (0..n)
                .map(|i| (0..n).map(|j| (mp[i][j] - mm[i][j]) / (2.0 * h)).collect())
                .collect();
            // scale: |M| |dq| bounds the size of dM/dt and of 2C
            let sc = mscale(&d.m) * scale(&s.dq) + mscale(&d.c);
            let tol = 1e-6 * sc;
            for i in 0..n {
                for j in 0..n {
                    let nij = mdot[i][j] - 2.0 * d.c[i][j];
                    let nji = mdot[j][i] - 2.0 * d.c[j][i];
                    assert!(
                        (nij + nji).abs() <= tol,
                        "{name} {form:?} state {k}: (dM/dt - 2C) not skew at [{i}][{j}]: {nij} vs {nji} (tol {tol:e})"
                    );
                    let sum = d.c[i][j] + d.c[j][i];
                    assert!(
                        (sum - mdot[i][j]).abs() <= tol,
                        "{name} {form:?} state {k}: C + C^T = {sum} but dM/dt = {} at [{i}][{j}] (tol {tol:e})",
                        mdot[i][j]
                    );
                }
            }
            // x^T (dM/dt - 2C) x = 0 for any x
            let x = rng.vec(n, 1.0);
            let quad: f64 = (0..n)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .map(|(i, j)| x[i] * (mdot[i][j] - 2.0 * d.c[i][j]) * x[j])
                .sum();
            assert!(
                quad.abs() <= tol * n as f64,
                "{name} {form:?} state {k}: x^T (dM/dt - 2C) x = {quad}"
            );
            // n = C q'
            for i in 0..n {
                let cq: f64 = (0..n).map(|j| d.c[i][j] * s.dq[j]).sum();
                assert!(
                    (cq - d.n[i]).abs() <= 1e-10 * (scale(&d.n) + sc),
                    "{name} {form:?} state {k}: (C q')[{i}] = {cq}, n[{i}] = {}",
                    d.n[i]
                );
            }
        }
    }
}

const BOTH: &[Form] = &[Form::Developed, Form::Graph];

#[test]
fn christoffel_properties_planar2r() {
    check_christoffel("planar2r", PLANAR, 50, BOTH);
}

#[test]
fn christoffel_properties_puma560() {
    check_christoffel("puma560", PUMA, 30, BOTH);
}

#[test]
fn christoffel_properties_stanford() {
    check_christoffel("stanford", STANFORD, 30, BOTH);
}

#[test]
fn christoffel_properties_ur5() {
    check_christoffel("ur5", UR5, 20, BOTH);
}

#[test]
fn christoffel_properties_solo12() {
    check_christoffel("solo12", SOLO, 20, BOTH);
}

#[test]
fn christoffel_properties_panda_arm() {
    check_christoffel("panda_arm", PANDA, 5, &[Form::Graph, Form::Developed]);
}

// ---------------------------------------------------------------------------------------------------------
// Symbolic parameters at their URDF values = the numeric model.

fn check_symbolic(name: &str, urdf: &str, states: usize) {
    let num = numeric(urdf);
    let sym = generate_developed(
        urdf,
        &Options {
            symbolic: true,
            ..Options::default()
        },
    )
    .expect("symbolic generates");
    assert!(
        !sym.param_values.is_empty(),
        "{name}: symbolic model without parameters"
    );
    assert_eq!(sym.param_values.len(), sym.symbols.param_names.len());
    assert!(num.param_values.is_empty());
    let n = num.dof();
    let mut rng = Rng(0xabcd ^ n as u64);
    for k in 0..states {
        let s = rng.state(n);
        let want = num
            .eval(&s, None, Form::Developed)
            .expect("numeric evaluates");
        for form in [Form::Developed, Form::Graph] {
            let a = sym
                .eval(&s, Some(&sym.param_values), form)
                .expect("symbolic evaluates");
            assert_dynamics(
                &format!("{name} symbolic {form:?} state {k}"),
                &a,
                &want,
                1e-9,
            );
            // parameters default to the URDF values: the symbolic model without parameters is the numeric one
            let b = sym.eval(&s, None, form).expect("symbolic evaluates");
            assert_dynamics(
                &format!("{name} symbolic {form:?} state {k}, default parameters"),
                &b,
                &want,
                1e-9,
            );
        }
    }
    // and the parameters really are parameters: P is linear in the inertial parameters (for a fixed g), so
    // doubling every parameter except g doubles tau, M and h_G
    let gi = sym.symbols.param_names.iter().position(|p| p == "g");
    let mut p2 = sym.param_values.clone();
    for (i, x) in p2.iter_mut().enumerate() {
        if Some(i) != gi {
            *x *= 2.0;
        }
    }
    let s = rng.state(n);
    let a = sym.eval(&s, None, Form::Developed).expect("evaluates");
    let b = sym.eval(&s, Some(&p2), Form::Developed).expect("evaluates");
    let twice = |v: &[f64]| v.iter().map(|x| 2.0 * x).collect::<Vec<f64>>();
    assert_vec(
        &format!("{name} doubled parameters tau"),
        &b.tau,
        &twice(&a.tau),
        1e-9,
    );
    assert_vec(
        &format!("{name} doubled parameters h_G"),
        &b.g,
        &twice(&a.g),
        1e-9,
    );
    let m2: Vec<Vec<f64>> = a.m.iter().map(|r| twice(r)).collect();
    assert_mat(&format!("{name} doubled parameters M"), &b.m, &m2, 1e-9);
}

#[test]
fn symbolic_equals_numeric_puma560() {
    check_symbolic("puma560", PUMA, 30);
}

#[test]
fn symbolic_equals_numeric_stanford() {
    check_symbolic("stanford", STANFORD, 30);
}

#[test]
fn symbolic_equals_numeric_ur5() {
    check_symbolic("ur5", UR5, 10);
}

#[test]
fn symbolic_equals_numeric_stress() {
    check_symbolic("stress", STRESS, 10);
}

// ---------------------------------------------------------------------------------------------------------
// The Newton-Euler graph (phase 1) equals the developed expressions (phase 2).

fn check_graph_vs_developed(name: &str, urdf: &str, symbolic: bool, states: usize) {
    let model = generate_developed(
        urdf,
        &Options {
            symbolic,
            ..Options::default()
        },
    )
    .expect("generates");
    let n = model.dof();
    let mut rng = Rng(0x1234 ^ n as u64 ^ symbolic as u64);
    for k in 0..states {
        let s = rng.state(n);
        let a = model.eval(&s, None, Form::Graph).expect("graph evaluates");
        let b = model
            .eval(&s, None, Form::Developed)
            .expect("developed evaluates");
        assert_dynamics(
            &format!("{name} state {k} graph vs developed"),
            &a,
            &b,
            1e-9,
        );
    }
}

#[test]
fn graph_equals_developed_for_every_bundled_robot() {
    for (id, _, urdf) in symdyn::robot::bundled::ROBOTS {
        check_graph_vs_developed(id, urdf, false, 40);
        check_graph_vs_developed(id, urdf, true, 10);
    }
}

#[test]
fn graph_equals_developed_reference_robots() {
    check_graph_vs_developed("ur5", UR5, false, 20);
    check_graph_vs_developed("solo12", SOLO, false, 20);
    check_graph_vs_developed("stress", STRESS, false, 20);
}

/// `Model::magnitudes` bounds every value (|P_i| and |h_G,i| at most their scale) and is the scale a pose's
/// cancellation is measured against: the planar 2R straight up (q1 = pi/2, the arm along gravity) has
/// h_G = 0 exactly, and what the f64 evaluation leaves is below 1e-11 of a scale at least the horizontal
/// arm's torque (by hand: g (m1 l1/2 + m2 (l1 + l2/2)) = 9.81 (1.2 * 0.25 + 0.8 * 0.7) = 8.4366 N m).
#[test]
fn magnitudes_bound_the_values_and_measure_cancellation() {
    let mut rng = Rng(31);
    for (name, urdf) in [("planar2r", PLANAR), ("puma560", PUMA), ("panda", PANDA)] {
        let m = symdyn::generate(urdf, &Options::default()).expect("model");
        let n = m.dof();
        for _ in 0..20 {
            let s = rng.state(n);
            let d = m.eval(&s, None, Form::Graph).expect("eval");
            let (ts, gs) = m.magnitudes(&s, None).expect("magnitudes");
            for i in 0..n {
                assert!(
                    d.tau[i].abs() <= ts[i] * (1.0 + 1e-12),
                    "{name} tau{i}: {} > {}",
                    d.tau[i],
                    ts[i]
                );
                assert!(
                    d.g[i].abs() <= gs[i] * (1.0 + 1e-12),
                    "{name} g{i}: {} > {}",
                    d.g[i],
                    gs[i]
                );
            }
        }
    }
    let m = symdyn::generate(PLANAR, &Options::default()).expect("model");
    let up = State {
        q: vec![std::f64::consts::FRAC_PI_2, 0.0],
        dq: vec![0.0; 2],
        ddq: vec![0.0; 2],
    };
    let d = m.eval(&up, None, Form::Graph).expect("eval");
    let (_, gs) = m.magnitudes(&up, None).expect("magnitudes");
    assert!(
        gs[0] >= 8.4366 * (1.0 - 1e-9),
        "scale of hG1 {} below the horizontal arm's torque",
        gs[0]
    );
    for i in 0..2 {
        assert!(
            d.g[i].abs() <= 1e-11 * gs[i],
            "straight up: hG{} = {} against {}",
            i + 1,
            d.g[i],
            gs[i]
        );
    }
}
