//! Sums that share their parts (Paar's greedy rule for linear forms): the pair of parts that most sums add
//! (with the same relative sign) is added once and replaces the two in each of them, again and again, until no
//! pair is in two sums or `max_rounds` pairs were taken. Used for the base parameters' definitions
//! (`base_sums`) and the entries of a closed form (`reduce::shared`).

use crate::expr::fxhash::FxHashMap;

/// Takes shared pairs out of `sums` (each a signed list of parts, a part at most once per sum; parts are
/// numbered from 0, the new pair parts from `next`): returns the pairs taken, (a, b, sign) meaning a + sign b,
/// numbered from `next` in order. The work of a round is the sum of the squares of the sums' lengths, so the
/// caller bounds that.
pub fn take_pairs(
    sums: &mut [Vec<(usize, f64)>],
    next: usize,
    max_rounds: usize,
) -> Vec<(usize, usize, f64)> {
    let mut pairs = Vec::new();
    for _ in 0..max_rounds {
        let mut count: FxHashMap<(usize, usize, bool), usize> = FxHashMap::default();
        for sum in sums.iter() {
            for (i, &(a, sa)) in sum.iter().enumerate() {
                for &(b, sb) in &sum[i + 1..] {
                    *count.entry((a.min(b), a.max(b), sa == sb)).or_default() += 1;
                }
            }
        }
        // the most shared pair, ties to the smallest (the map's order does not matter)
        let Some((&(a, b, same), _)) = count
            .iter()
            .filter(|(_, &c)| c >= 2)
            .max_by_key(|(k, &c)| (c, std::cmp::Reverse(**k)))
        else {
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
            let sign = sum[ia].1;
            sum.retain(|x| x.0 != a && x.0 != b);
            sum.push((pair, sign));
        }
    }
    pairs
}
