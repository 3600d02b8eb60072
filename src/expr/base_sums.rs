//! The base parameters' definitions as sums that share their parts, for a symbolic model that computes its base
//! parameters from the user's (`identification::BaseSubstitution::computed`). A definition's terms of one
//! coefficient are summed once and multiplied once, each such sum from the last parameter up (so the masses of
//! the bodies below, M4 + M5 + M6, are one sum wherever they appear); then the pair of parts that most
//! definitions add is added once, again and again (`pair_sums`), at most `BASE_SUM_ROUNDS` times.

use crate::rules::limits::BASE_SUM_ROUNDS;

/// One part of the definitions' sums.
#[derive(Clone, Debug, PartialEq)]
pub enum Part {
    /// A standard parameter (its index).
    Param(usize),
    /// k times the signed sum of these parameters (in the order to add them).
    Scaled(f64, Vec<(usize, f64)>),
    /// Part a plus (or minus, by the sign) part b.
    Pair(usize, usize, f64),
}

/// The parts, and each definition as a signed sum of parts.
#[derive(Clone, Debug)]
pub struct Plan {
    pub parts: Vec<Part>,
    pub sums: Vec<Vec<(usize, f64)>>,
}

/// The plan for definitions given as (standard parameter, coefficient) terms.
pub fn plan(defs: &[&[(usize, f64)]]) -> Plan {
    let mut parts: Vec<Part> = Vec::new();
    let index = |p: Part, parts: &mut Vec<Part>| match parts.iter().position(|q| *q == p) {
        Some(i) => i,
        None => {
            parts.push(p);
            parts.len() - 1
        }
    };
    let mut sums: Vec<Vec<(usize, f64)>> = Vec::with_capacity(defs.len());
    for terms in defs {
        // (coefficient magnitude, [(parameter, sign)])
        let mut groups: Vec<(f64, Vec<(usize, f64)>)> = Vec::new();
        // a parameter once (the pairs below assume it), its coefficients added
        let mut merged: Vec<(usize, f64)> = Vec::with_capacity(terms.len());
        for &(t, c) in terms.iter() {
            match merged.iter_mut().find(|m| m.0 == t) {
                Some(m) => m.1 += c,
                None => merged.push((t, c)),
            }
        }
        merged.retain(|m| m.1 != 0.0);
        for &(t, c) in &merged {
            match groups.iter_mut().find(|g| g.0 == c.abs()) {
                Some(g) => g.1.push((t, c.signum())),
                None => groups.push((c.abs(), vec![(t, c.signum())])),
            }
        }
        let mut sum = Vec::new();
        for (k, mut ts) in groups {
            if k == 1.0 {
                for (t, sign) in ts {
                    sum.push((index(Part::Param(t), &mut parts), sign));
                }
                continue;
            }
            crate::rules::sort::sort_by_key(&mut ts, |t| std::cmp::Reverse(t.0));
            // the sum's own sign out, so that k (a + b) and -k (a + b) are one part
            let sign = ts[0].1;
            let ts = ts.into_iter().map(|(t, s)| (t, s * sign)).collect();
            sum.push((index(Part::Scaled(k, ts), &mut parts), sign));
        }
        sums.push(sum);
    }
    let first = parts.len();
    for (a, b, sign) in crate::expr::pair_sums::take_pairs(&mut sums, first, BASE_SUM_ROUNDS) {
        parts.push(Part::Pair(a, b, sign));
    }
    Plan { parts, sums }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Values of each definition from the plan, at parameters x.
    fn eval(plan: &Plan, x: &[f64]) -> Vec<f64> {
        fn part(plan: &Plan, i: usize, x: &[f64]) -> f64 {
            match &plan.parts[i] {
                Part::Param(t) => x[*t],
                Part::Scaled(k, ts) => k * ts.iter().map(|&(t, s)| s * x[t]).sum::<f64>(),
                Part::Pair(a, b, s) => part(plan, *a, x) + s * part(plan, *b, x),
            }
        }
        plan.sums
            .iter()
            .map(|s| s.iter().map(|&(p, sg)| sg * part(plan, p, x)).sum())
            .collect()
    }

    /// Random definitions with mixed signs, repeated magnitudes and repeated parameters: every plan computes
    /// each definition's direct sum.
    #[test]
    fn random_definitions_with_mixed_signs_are_computed_exactly() {
        let mut rng = crate::rules::rng::XorShift(0x9e37_79b9_7f4a_7c15);
        let mut next = |m: u64| rng.next_u64() % m;
        let coefs = [1.0, -1.0, 0.5, -0.5, 0.25, 2.0, -2.0];
        for _ in 0..200 {
            let defs: Vec<Vec<(usize, f64)>> = (0..1 + next(8))
                .map(|_| {
                    (0..1 + next(7))
                        .map(|_| (next(9) as usize, coefs[next(coefs.len() as u64) as usize]))
                        .collect()
                })
                .collect();
            let refs: Vec<&[(usize, f64)]> = defs.iter().map(|d| d.as_slice()).collect();
            let p = plan(&refs);
            let x: Vec<f64> = (0..9)
                .map(|i| 0.37 + 1.13 * i as f64 - 0.071 * (i * i) as f64)
                .collect();
            for (d, (a, def)) in eval(&p, &x).iter().zip(&defs).enumerate() {
                let want: f64 = def.iter().map(|&(t, c)| c * x[t]).sum();
                assert!(
                    (a - want).abs() < 1e-12,
                    "definition {d} {def:?}: {a} against {want}; {:?}",
                    p.parts
                );
            }
        }
    }

    #[test]
    fn shared_parts_compute_every_definition() {
        // XX3R = XX3 - YY3 + YY4 + 0.8636 MZ4 + 0.186 (M4 + M5), ZZ3R = ZZ3 + YY4 + 0.8636 MZ4 + 0.187 (M4 + M5),
        // XX2R = XX2 - 0.5 (M4 + M5): parameters 0..8 = XX3 YY3 ZZ3 YY4 MZ4 M4 M5 XX2
        let defs: Vec<Vec<(usize, f64)>> = vec![
            vec![
                (0, 1.0),
                (1, -1.0),
                (3, 1.0),
                (4, 0.8636),
                (5, 0.186),
                (6, 0.186),
            ],
            vec![(2, 1.0), (3, 1.0), (4, 0.8636), (5, 0.187), (6, 0.187)],
            vec![(7, 1.0), (5, -0.5), (6, -0.5)],
        ];
        let refs: Vec<&[(usize, f64)]> = defs.iter().map(|d| d.as_slice()).collect();
        let p = plan(&refs);
        let x = [1.5, -0.25, 2.0, 0.75, -1.25, 3.0, 0.5, 4.0];
        let want: Vec<f64> = defs
            .iter()
            .map(|d| d.iter().map(|&(t, c)| c * x[t]).sum())
            .collect();
        for (a, b) in eval(&p, &x).iter().zip(&want) {
            assert!((a - b).abs() < 1e-12, "{a} against {b}");
        }
        // YY4 + 0.8636 MZ4 is added once, for both definitions that have it
        let shared = p
            .parts
            .iter()
            .filter(|q| matches!(q, Part::Pair(..)))
            .count();
        assert_eq!(shared, 1, "{:?}", p.parts);
        assert_eq!(
            p.sums[1].len(),
            3,
            "ZZ3 + (YY4 + 0.8636 MZ4) + 0.187 (M4 + M5): {:?}",
            p.sums[1]
        );
    }
}
