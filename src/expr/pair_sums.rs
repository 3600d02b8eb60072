//! Sums that share their parts (Paar's greedy rule for linear forms): the pair of parts that most sums add
//! (with the same relative sign) is added once and replaces the two in each of them, again and again, until no
//! pair is in two sums or `max_rounds` pairs were taken. Used for the base parameters' definitions
//! (`base_sums`) and the entries of a closed form (`reduce::shared`).

use crate::expr::fxhash::FxHashMap;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// A pair of parts (smaller first) and whether the sums add them with the same sign.
type Key = (usize, usize, bool);

/// How many sums hold each pair, kept up to date as pairs are taken; the heap holds (count, pair) entries,
/// stale ones (whose count has changed since) skipped when they come up.
struct Counts {
    count: FxHashMap<Key, usize>,
    heap: BinaryHeap<(usize, Reverse<Key>)>,
}

fn key((a, sa): (usize, f64), (b, sb): (usize, f64)) -> Key {
    (a.min(b), a.max(b), sa == sb)
}

impl Counts {
    fn add(&mut self, k: Key) {
        let c = self.count.entry(k).or_default();
        *c += 1;
        if *c >= 2 {
            self.heap.push((*c, Reverse(k)));
        }
    }

    fn remove(&mut self, k: Key) {
        if let Some(c) = self.count.get_mut(&k) {
            *c -= 1;
        }
    }

    /// The most shared pair, ties to the smallest (as a full count each round would choose).
    fn best(&mut self) -> Option<Key> {
        while let Some((c, Reverse(k))) = self.heap.pop() {
            if self.count.get(&k) == Some(&c) {
                return Some(k);
            }
        }
        None
    }
}

/// Takes shared pairs out of `sums` (each a signed list of parts, a part at most once per sum; parts are
/// numbered from 0, the new pair parts from `next`): returns the pairs taken, (a, b, sign) meaning a + sign b,
/// numbered from `next` in order. Counting the pairs once costs the sum of the squares of the sums' lengths,
/// so the caller bounds that; each round then costs the total length of the sums plus the updates.
/// At most `max_rounds` pairs are taken: when it returns that many, the bound is what stopped it.
pub fn take_pairs(
    sums: &mut [Vec<(usize, f64)>],
    next: usize,
    max_rounds: usize,
) -> Vec<(usize, usize, f64)> {
    let mut counts = Counts {
        count: FxHashMap::default(),
        heap: BinaryHeap::new(),
    };
    for sum in sums.iter() {
        for (i, &x) in sum.iter().enumerate() {
            for &y in &sum[i + 1..] {
                counts.add(key(x, y));
            }
        }
    }
    let mut pairs = Vec::new();
    while pairs.len() < max_rounds {
        let Some((a, b, same)) = counts.best() else {
            break;
        };
        let pair = next + pairs.len();
        pairs.push((a, b, if same { 1.0 } else { -1.0 }));
        for sum in sums.iter_mut() {
            let (Some(ia), Some(ib)) = (
                sum.iter().position(|x| x.0 == a),
                sum.iter().position(|x| x.0 == b),
            ) else {
                continue;
            };
            if (sum[ia].1 == sum[ib].1) != same {
                continue;
            }
            // sa a + sb b = sa (a + (sb/sa) b)
            let (xa, xb) = (sum[ia], sum[ib]);
            counts.remove(key(xa, xb));
            sum.retain(|x| x.0 != a && x.0 != b);
            let xp = (pair, xa.1);
            for &x in sum.iter() {
                counts.remove(key(xa, x));
                counts.remove(key(xb, x));
                counts.add(key(xp, x));
            }
            sum.push(xp);
        }
    }
    pairs
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The rule by its definition: every pair counted afresh each round.
    fn by_recount(sums: &mut [Vec<(usize, f64)>], next: usize) -> Vec<(usize, usize, f64)> {
        let mut pairs = Vec::new();
        loop {
            let mut count: FxHashMap<Key, usize> = FxHashMap::default();
            for sum in sums.iter() {
                for (i, &x) in sum.iter().enumerate() {
                    for &y in &sum[i + 1..] {
                        *count.entry(key(x, y)).or_default() += 1;
                    }
                }
            }
            let Some((&(a, b, same), _)) = count
                .iter()
                .filter(|(_, &c)| c >= 2)
                .max_by_key(|(k, &c)| (c, Reverse(**k)))
            else {
                return pairs;
            };
            let pair = next + pairs.len();
            pairs.push((a, b, if same { 1.0 } else { -1.0 }));
            for sum in sums.iter_mut() {
                let (Some(ia), Some(ib)) = (
                    sum.iter().position(|x| x.0 == a),
                    sum.iter().position(|x| x.0 == b),
                ) else {
                    continue;
                };
                if (sum[ia].1 == sum[ib].1) == same {
                    let sign = sum[ia].1;
                    sum.retain(|x| x.0 != a && x.0 != b);
                    sum.push((pair, sign));
                }
            }
        }
    }

    /// The kept counts take the pairs a full count each round takes, on random signed sums.
    #[test]
    fn kept_counts_take_the_pairs_a_full_recount_takes() {
        let mut rng = crate::rules::rng::XorShift(0x5041_4952);
        let mut next = move || rng.next_u64();
        let mut taken = 0;
        for _ in 0..50 {
            let parts = 4 + (next() % 12) as usize;
            let mut sums: Vec<Vec<(usize, f64)>> = Vec::new();
            for _ in 0..2 + next() % 8 {
                let mut sum = Vec::new();
                for p in 0..parts {
                    if next() % 3 != 0 {
                        sum.push((p, if next() % 2 == 0 { 1.0 } else { -1.0 }));
                    }
                }
                sums.push(sum);
            }
            let mut want_sums = sums.clone();
            let want = by_recount(&mut want_sums, parts);
            let got = take_pairs(&mut sums, parts, usize::MAX);
            assert_eq!(got, want);
            assert_eq!(sums, want_sums);
            taken += got.len();
        }
        assert!(taken > 100, "the random sums share pairs ({taken} taken)");
    }
}
