//! Nodes equal by value made one (`value_numbering`), against hand derivations: a rotation keeps the length
//! of the vector it turns, s^2 + c^2 = 1, and nodes that are not equal stay apart.

use symdyn::expr::{Angle, Symbols, Var};
use symdyn::graph::value_numbering::unite;
use symdyn::graph::{Graph, NodeId};
use symdyn::model::stats::OpCounts;

/// q1's sine and cosine and two velocities, in a fresh graph.
fn leaves(s: &mut Symbols, g: &mut Graph) -> [NodeId; 4] {
    let q1 = s.intern_angle(Angle::joint(0, 1.0, 0.0));
    let sin = s.intern(Var::Sin(q1));
    let cos = s.intern(Var::Cos(q1));
    let a = s.intern(Var::Dq(0));
    let b = s.intern(Var::Dq(1));
    [sin, cos, a, b].map(|v| g.var(v, s))
}

fn cost(g: &Graph, outs: &[NodeId], s: &Symbols) -> (usize, usize) {
    let OpCounts { mul, add, .. } = g.counts(outs, s);
    (mul, add)
}

#[test]
fn a_rotated_vector_keeps_its_length() {
    let (mut s, mut g) = (Symbols::default(), Graph::new());
    let [sn, cs, a, b] = leaves(&mut s, &mut g);
    // (u, v) = the vector (a, b) turned by q1; u^2 + v^2 = a^2 + b^2 by hand
    let (ac, bs, as_, bc) = (g.mul(a, cs), g.mul(b, sn), g.mul(a, sn), g.mul(b, cs));
    let u = g.sub(ac, bs);
    let v = g.add(as_, bc);
    let (uu, vv, aa, bb) = (g.mul(u, u), g.mul(v, v), g.mul(a, a), g.mul(b, b));
    let turned = g.add(uu, vv);
    let plain = g.add(aa, bb);
    let outs = [turned, plain, u, v];
    assert_eq!(cost(&g, &outs, &s), (8, 4));
    let (h, o) = unite(&g, &outs, &s);
    assert_eq!(o[0], o[1], "u^2 + v^2 is a^2 + b^2");
    // u and v stay (they are outputs); u^2, v^2 and their sum go
    assert_eq!(cost(&h, &o, &s), (6, 3));
}

#[test]
fn sine_squared_plus_cosine_squared_is_one() {
    let (mut s, mut g) = (Symbols::default(), Graph::new());
    let [sn, cs, a, _] = leaves(&mut s, &mut g);
    let (ss, cc) = (g.mul(sn, sn), g.mul(cs, cs));
    let one = g.add(ss, cc);
    let scaled = g.mul(a, one);
    let minus = g.neg(ss);
    let cos2 = g.sub(one, ss); // c^2 = 1 - s^2, the same node as cc by value
    let outs = [scaled, cos2, minus];
    let (h, o) = unite(&g, &outs, &s);
    assert_eq!(
        o[0],
        h.nodes
            .iter()
            .position(|n| *n == symdyn::graph::Node::Var(s.intern_lookup(Var::Dq(0)).unwrap()))
            .unwrap() as NodeId,
        "a (s^2 + c^2) = a"
    );
    assert_eq!(cost(&h, &o, &s), (2, 0), "s^2 and c^2 are all that is left");
    let v = h.eval(&o, &s.values(&[0.3], &[1.7, 0.0], &[0.0, 0.0], &[], &[]));
    assert!((v[0] - 1.7).abs() < 1e-15 && (v[1] - 0.3f64.cos().powi(2)).abs() < 1e-15);
    assert!((v[2] + 0.3f64.sin().powi(2)).abs() < 1e-15);
}

#[test]
fn different_nodes_stay_apart() {
    let (mut s, mut g) = (Symbols::default(), Graph::new());
    let [sn, cs, a, b] = leaves(&mut s, &mut g);
    // a s + b c and a c + b s differ (they agree where s = c only); a (1 + 1e-9) is not a
    let x = g.mul(a, sn);
    let y = g.mul(b, cs);
    let p = g.add(x, y);
    let x2 = g.mul(a, cs);
    let y2 = g.mul(b, sn);
    let q = g.add(x2, y2);
    let k = g.constant(1.0 + 1e-9);
    let near = g.mul(k, a);
    let outs = [p, q, near, a];
    let (h, o) = unite(&g, &outs, &s);
    assert_eq!(cost(&h, &o, &s), cost(&g, &outs, &s));
    assert_ne!(o[0], o[1]);
    assert_ne!(o[2], o[3]);
}
