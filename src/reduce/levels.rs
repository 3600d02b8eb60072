//! A closed form built level by level, sharing what the recursion shares. The recursion computes a few vectors
//! per body (gravity in the body's frame, a composite inertia) and each output entry as a short combination of
//! them; the Horner rule, splitting one variable at a time, finds only the sub-sums equal up to a factor. Here
//! the variables are split into levels (a joint's sine, cosine and displacement; each rate; the parameters),
//! outermost first in the chain's order or with the positions reversed (gravity nests from the base out, a
//! composite inertia from the tip in). At each level every entry is a sum of that level's monomials times
//! coefficients over the inner levels; the coefficients of all entries (equal ones, up to sign, once) are put
//! in a basis, the shortest first, by Gaussian elimination; a coefficient in the span of the basis is that
//! combination when it has fewer parts than terms, and only the basis is carried to the next level. A vector
//! turned joint by joint costs what the turning costs (the test below); the panda_arm's closed h_G went from
//! 98/41 to 56/33 mul/add (its recursion 57/36), the iiwa's from 55/21 to 37/19 (36/20), the PUMA's C from
//! 336/184 to 244/189. Each build is checked against the polynomials at random values before it competes.

use crate::expr::fxhash::FxHashMap;
use crate::expr::{Mono, Poly, Symbols, VarId};
use crate::graph::{Graph, NodeId};
use crate::reduce::factor::Factorer;
use crate::rules::limits::Limits;
use crate::rules::limits::{LEVELS_KEPT, LEVELS_MAX_BASIS, LEVELS_MAX_TERMS};
use crate::rules::numeric::{
    LEVELS_CHECK_TOL, LEVELS_COMBINATION_GROWTH, LEVELS_COMBINATION_TOL, LINEAR_COMBINATION_TOL,
};

/// The output's entries (`polys`) built level by level in both orders of the positions (`chain`:
/// `factor::chain_priority`, proximal joints outer; and distal joints outer), as written and over single angles:
/// the `LEVELS_KEPT` cheapest of these builds that compute them.
pub fn forms(
    polys: &[Poly],
    symbols: &Symbols,
    limits: &Limits,
    chain: &[usize],
    dof: usize,
) -> Vec<(Graph, Vec<NodeId>)> {
    let total: usize = polys.iter().map(|p| p.terms.len()).sum();
    if total > LEVELS_MAX_TERMS || total == 0 || limits.past_deadline() {
        return Vec::new();
    }
    let distal: Vec<usize> = chain
        .iter()
        .map(|&p| {
            if (1..=dof + 1).contains(&p) {
                dof + 2 - p
            } else {
                p
            }
        })
        .collect();
    let mut out = Vec::new();
    let singles = super::single_angles::rewrite(polys, symbols, LEVELS_MAX_TERMS, false);
    let chains = super::single_angles::rewrite(polys, symbols, LEVELS_MAX_TERMS, true);
    let written: Vec<&[Poly]> = std::iter::once(polys)
        .chain(singles.as_deref())
        .chain(chains.as_deref().filter(|c| Some(*c) != singles.as_deref()))
        .collect();
    for (written, level) in written
        .iter()
        .flat_map(|w| [(*w, chain), (*w, &distal[..])])
    {
        let mut b = Builder {
            f: Factorer::new(symbols, limits),
            level,
        };
        b.f.priority = Some(chain);
        let mut present: Vec<usize> = written
            .iter()
            .flat_map(|p| &p.terms)
            .flat_map(|(m, _)| m.factors().map(|(v, _)| level[v as usize]))
            .collect();
        crate::rules::sort::sort_by(&mut present, |a, b| b.cmp(a));
        present.dedup();
        let nodes = b.solve(written.to_vec(), &present);
        let (graph, nodes) = crate::graph::opt::optimise_candidate(b.f.graph, nodes, symbols);
        let c = graph.counts(&nodes, symbols);
        out.push(((c.mul + c.add, c.mul), graph, nodes));
    }
    // the cheapest that compute the entries (each build costs the output's choice a refactoring)
    crate::rules::sort::sort_by_key(&mut out, |b| b.0);
    out.into_iter()
        .filter(|(_, g, nodes)| computes(g, nodes, polys, symbols, dof))
        .take(LEVELS_KEPT)
        .map(|(_, g, nodes)| (g, nodes))
        .collect()
}

/// A monomial's factors, (variable, degree).
type Factors = Vec<(VarId, u32)>;

struct Builder<'a> {
    f: Factorer<'a>,
    level: &'a [usize],
}

/// How a coefficient is computed from the next level's targets.
enum Repr {
    Target(usize),
    Combination(Vec<(usize, f64)>),
}

/// A row of the echelon form: its pivot column and value, its entries, and the combination of targets it is.
struct Row {
    pivot: usize,
    value: f64,
    entries: Vec<(usize, f64)>,
    of: Vec<(usize, f64)>,
}

impl Builder<'_> {
    /// Nodes computing `targets`, whose variables are all of the `levels` (outermost first).
    fn solve(&mut self, targets: Vec<Poly>, levels: &[usize]) -> Vec<NodeId> {
        let Some((&l, inner)) = levels.split_first().filter(|(&l, _)| l > 0) else {
            // parameters (or nothing) left: the Horner rule in the chain's order
            return targets.iter().map(|t| self.f.build(t)).collect();
        };
        // each target: (this level's monomial, coefficient over the inner levels)
        let mut coefs: Vec<Poly> = Vec::new();
        let mut index: FxHashMap<Vec<(Mono, u64)>, usize> = FxHashMap::default();
        let split: Vec<Vec<(Mono, usize, f64)>> = targets
            .iter()
            .map(|t| {
                let mut by: std::collections::BTreeMap<Mono, Vec<(Mono, f64)>> = Default::default();
                for (m, k) in &t.terms {
                    let (outer, rest): (Factors, Factors) =
                        m.factors().partition(|(v, _)| self.level[*v as usize] == l);
                    by.entry(Mono::from_factors(outer))
                        .or_default()
                        .push((Mono::from_factors(rest), *k));
                }
                by.into_iter()
                    .map(|(outer, mut terms)| {
                        crate::rules::sort::sort_by(&mut terms, |a, b| a.0.cmp(&b.0));
                        let k0 = terms[0].1.signum();
                        let key: Vec<(Mono, u64)> = terms
                            .iter()
                            .map(|(m, k)| (m.clone(), (k / k0).to_bits()))
                            .collect();
                        let c = *index.entry(key).or_insert_with(|| {
                            coefs.push(Poly {
                                terms: terms.iter().map(|(m, k)| (m.clone(), k / k0)).collect(),
                            });
                            coefs.len() - 1
                        });
                        (outer, c, k0)
                    })
                    .collect()
            })
            .collect();
        let (reprs, next) = basis(&coefs);
        let built = self.solve(next, inner);
        let coef_nodes: Vec<NodeId> = reprs
            .iter()
            .map(|r| match r {
                Repr::Target(i) => built[*i],
                Repr::Combination(ws) => {
                    let parts: Vec<(NodeId, f64)> =
                        ws.iter().map(|&(i, w)| self.scaled(built[i], w)).collect();
                    self.f.graph.signed_sum(&parts)
                }
            })
            .collect();
        split
            .iter()
            .map(|parts| {
                let terms: Vec<(NodeId, f64)> = parts
                    .iter()
                    .map(|(outer, c, k)| {
                        let (n, s) = self.scaled(coef_nodes[*c], *k);
                        let m = self.f.monomial(outer);
                        (self.f.graph.mul(m, n), s)
                    })
                    .collect();
                self.f.graph.signed_sum(&terms)
            })
            .collect()
    }

    /// `node` times `w` as a node and a sign (a factor of magnitude 1 costs nothing).
    fn scaled(&mut self, node: NodeId, w: f64) -> (NodeId, f64) {
        if w.abs() == 1.0 {
            return (node, w);
        }
        let c = self.f.graph.constant(w.abs());
        (self.f.graph.mul(c, node), w.signum())
    }
}

/// Each coefficient as one of the next level's targets or a combination of them, and those targets: the
/// coefficients taken shortest first, each reduced against the echelon form of the targets so far.
fn basis(coefs: &[Poly]) -> (Vec<Repr>, Vec<Poly>) {
    let mut column: FxHashMap<&Mono, usize> = FxHashMap::default();
    let mut order: Vec<usize> = (0..coefs.len()).collect();
    crate::rules::sort::sort_by_key(&mut order, |&i| coefs[i].terms.len());
    let mut rows: Vec<Row> = Vec::new();
    let mut reprs: Vec<Option<Repr>> = (0..coefs.len()).map(|_| None).collect();
    let mut next: Vec<Poly> = Vec::new();
    for i in order {
        let c = &coefs[i];
        let scale = c.terms.iter().fold(0.0f64, |a, t| a.max(t.1.abs()));
        let mut v: FxHashMap<usize, f64> = FxHashMap::default();
        for (m, k) in &c.terms {
            let n = column.len();
            v.insert(*column.entry(m).or_insert(n), *k);
        }
        // reduce: rows in their order (each row is zero in the pivots before it)
        let mut of: FxHashMap<usize, f64> = FxHashMap::default();
        for row in &rows {
            let Some(&x) = v.get(&row.pivot) else {
                continue;
            };
            let f = x / row.value;
            for &(col, val) in &row.entries {
                *v.entry(col).or_insert(0.0) -= f * val;
            }
            v.remove(&row.pivot);
            for &(t, w) in &row.of {
                *of.entry(t).or_insert(0.0) += f * w;
            }
        }
        v.retain(|_, x| x.abs() > LINEAR_COMBINATION_TOL * scale);
        let weights: Vec<(usize, f64)> = {
            let mut w: Vec<(usize, f64)> = of
                .into_iter()
                .filter(|(_, w)| w.abs() > LINEAR_COMBINATION_TOL)
                .map(|(t, w)| (t, exact_unit(w)))
                .collect();
            crate::rules::sort::sort_by_key(&mut w, |a| a.0);
            w
        };
        // a combination only where it is one to rounding and evaluates without cancelling: a pivot barely
        // above the tolerance gives weights so large that their sum loses the digits of the coefficient
        // (summed by hand: the polynomials' own arithmetic tallies what cancels as dropped addends)
        let exact = || {
            let size = |p: &Poly| p.terms.iter().fold(0.0f64, |a, t| a.max(t.1.abs()));
            let mut miss: FxHashMap<&Mono, f64> = FxHashMap::default();
            for &(t, w) in &weights {
                for (m, k) in &next[t].terms {
                    *miss.entry(m).or_insert(0.0) += w * k;
                }
            }
            for (m, k) in &c.terms {
                *miss.entry(m).or_insert(0.0) -= k;
            }
            let spread: f64 = weights.iter().map(|&(t, w)| w.abs() * size(&next[t])).sum();
            miss.values()
                .all(|d| d.abs() <= LEVELS_COMBINATION_TOL * scale)
                && spread <= LEVELS_COMBINATION_GROWTH * scale
        };
        if v.is_empty() && !weights.is_empty() && weights.len() < c.terms.len() && exact() {
            reprs[i] = Some(Repr::Combination(weights));
            continue;
        }
        let t = next.len();
        next.push(c.clone());
        reprs[i] = Some(Repr::Target(t));
        if v.is_empty() || rows.len() >= LEVELS_MAX_BASIS {
            continue;
        }
        // the residual is the new target minus the combination: a row of the echelon form
        let (&pivot, &value) = v
            .iter()
            .max_by(|a, b| a.1.abs().total_cmp(&b.1.abs()).then(b.0.cmp(a.0)))
            .expect("a residual is not empty");
        let mut entries: Vec<(usize, f64)> = v.into_iter().collect();
        crate::rules::sort::sort_by_key(&mut entries, |e| e.0);
        let mut row_of = vec![(t, 1.0)];
        row_of.extend(weights.iter().map(|&(j, w)| (j, -w)));
        rows.push(Row {
            pivot,
            value,
            entries,
            of: row_of,
        });
    }
    (
        reprs
            .into_iter()
            .map(|r| r.expect("every coefficient is placed"))
            .collect(),
        next,
    )
}

/// A weight within rounding of +-1 is +-1 (no multiplication).
fn exact_unit(w: f64) -> f64 {
    if (w.abs() - 1.0).abs() <= LINEAR_COMBINATION_TOL {
        w.signum()
    } else {
        w
    }
}

/// Whether the graph's `nodes` compute `polys` at a few random states (sines and cosines of the angles at
/// random joint positions: the single angles' form equals the polynomials only there).
fn computes(
    graph: &Graph,
    nodes: &[NodeId],
    polys: &[Poly],
    symbols: &Symbols,
    dof: usize,
) -> bool {
    let params = (0..symbols.len() as VarId)
        .filter_map(|v| match *symbols.var(v) {
            crate::expr::Var::Param(p) => Some(p as usize + 1),
            _ => None,
        })
        .max()
        .unwrap_or(0);
    let mut rng = crate::rules::rng::SplitMix(0x5eed_1e7e);
    let mut random = |n: usize| -> Vec<f64> { (0..n).map(|_| rng.range(-2.0, 2.0)).collect() };
    (0..3).all(|_| {
        let (q, dq, ddq, p) = (random(dof), random(dof), random(dof), random(params));
        let x = symbols.values(&q, &dq, &ddq, &p, &random(9));
        let got = graph.eval(nodes, &x);
        polys.iter().zip(&got).all(|(p, g)| {
            let size: f64 = p.terms.iter().map(|(m, k)| (k * m.eval(&x)).abs()).sum();
            (p.eval(&x) - g).abs() <= LEVELS_CHECK_TOL * size.max(f64::MIN_POSITIVE)
        })
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::expr::symbols::Trig;
    use crate::expr::Angle;

    /// A coefficient that is a combination of the targets only through a pivot just above the tolerance
    /// (u = x + z, u + 1e-11 y, then 2u + y = (2 - 1e11) u + 1e11 (u + 1e-11 y)) is a target of its own: the
    /// combination's weights would cancel eleven digits when evaluated. An exact one (x + y + z from x + y
    /// and z) stays a combination.
    #[test]
    fn a_combination_through_a_tiny_pivot_is_a_target() {
        let (x, y, z) = (Mono::var(0, 1), Mono::var(1, 1), Mono::var(2, 1));
        let p = |t: &[(&Mono, f64)]| Poly::from_terms(t.iter().map(|(m, k)| ((*m).clone(), *k)));
        let coefs = [
            p(&[(&x, 1.0), (&z, 1.0)]),
            p(&[(&x, 1.0), (&z, 1.0), (&y, 1e-11)]),
            p(&[(&x, 2.0), (&z, 2.0), (&y, 1.0)]),
        ];
        let (reprs, next) = basis(&coefs);
        assert!(
            matches!(reprs[2], Repr::Target(_)),
            "2x + y from a tiny pivot"
        );
        assert_eq!(next.len(), 3);
        let (reprs, next) = basis(&[
            p(&[(&x, 1.0), (&y, 1.0)]),
            p(&[(&z, 1.0)]),
            p(&[(&x, 1.0), (&y, 1.0), (&z, 1.0)]),
        ]);
        match &reprs[2] {
            Repr::Combination(w) => assert_eq!(w, &vec![(0, 1.0), (1, 1.0)]),
            Repr::Target(_) => panic!("x + y + z is (x + y) plus z"),
        }
        assert_eq!(next.len(), 2);
    }

    /// A unit vector turned by joints 1..=n in turn (x_k = c_k x_{k-1} - s_k y_{k-1}, y_k = s_k x_{k-1} +
    /// c_k y_{k-1}, from (1, 0)): developed, x_n and y_n have 2^(n-1) terms each; turned joint by joint they
    /// cost 4 mul and 2 add per joint after the first (whose vector is (c1, s1)). Built distal joint outermost,
    /// the basis at each level is the previous vector, so the build costs what the recursion costs and computes
    /// every entry (the polynomials, evaluated at random values, are the truth).
    #[test]
    fn a_turned_vector_costs_what_turning_it_joint_by_joint_costs() {
        let n = 5;
        let mut symbols = Symbols::default();
        let trig = |symbols: &mut Symbols, j: usize| {
            let a = Angle::joint(j as u16, 1.0, 0.0);
            match (symbols.sin(a.clone()), symbols.cos(a)) {
                (Trig::Var(1.0, s), Trig::Var(1.0, c)) => (Poly::var(s), Poly::var(c)),
                other => panic!("a joint's sine and cosine are variables: {other:?}"),
            }
        };
        let (mut x, mut y) = (Poly::constant(1.0), Poly::zero());
        for j in 0..n {
            let (s, c) = trig(&mut symbols, j);
            (x, y) = (c.mul(&x).sub(&s.mul(&y)), s.mul(&x).add(&c.mul(&y)));
        }
        assert_eq!(x.terms.len(), 1 << (n - 1));
        let chain = crate::reduce::factor::chain_priority(&symbols, n);
        let polys = vec![x, y];
        let builds = forms(&polys, &symbols, &Limits::default(), &chain, n);
        assert_eq!(
            builds.len(),
            LEVELS_KEPT,
            "the cheapest builds compute the entries"
        );
        let cheapest = builds
            .iter()
            .map(|(g, nodes)| g.counts(nodes, &symbols))
            .min_by_key(|c| (c.mul + c.add, c.mul))
            .unwrap();
        assert!(
            cheapest.mul <= 4 * (n - 1) && cheapest.add <= 2 * (n - 1),
            "{cheapest:?} against the rotations' {}/{}",
            4 * (n - 1),
            2 * (n - 1)
        );
        let mut rng = crate::rules::rng::SplitMix(7);
        for (g, nodes) in &builds {
            for _ in 0..4 {
                let v: Vec<f64> = (0..symbols.len()).map(|_| rng.range(-2.0, 2.0)).collect();
                for (p, got) in polys.iter().zip(g.eval(nodes, &v)) {
                    assert!(
                        (p.eval(&v) - got).abs() < 1e-12,
                        "{} against {got}",
                        p.eval(&v)
                    );
                }
            }
        }
    }
}
