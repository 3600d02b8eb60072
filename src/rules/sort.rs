//! The one sort: every slice the library orders goes through here. In WebAssembly the comparison runs on
//! positions through a single compiled routine, so the module carries one copy of the sorting algorithm instead
//! of one per element type and ordering; natively the standard sort, for speed. The sort is stable.

use std::cmp::Ordering;

/// Up to this length a slice is sorted by insertion, in place.
const SHORT: usize = 16;

/// Sort `v` by `compare`, keeping equal elements in their order. Natively, where the program's size does not
/// matter, the standard stable sort compiled for each use; in WebAssembly `compact_sort_by`.
pub fn sort_by<T>(v: &mut [T], compare: impl FnMut(&T, &T) -> Ordering) {
    #[cfg(not(target_family = "wasm"))]
    v.sort_by(compare);
    #[cfg(target_family = "wasm")]
    compact_sort_by(v, compare);
}

/// `sort_by` with one compiled instance of the sorting algorithm for every element type and ordering.
#[cfg_attr(not(target_family = "wasm"), allow(dead_code))]
fn compact_sort_by<T>(v: &mut [T], mut compare: impl FnMut(&T, &T) -> Ordering) {
    if v.len() <= SHORT {
        // short slices (most of them) in place, without the positions' allocation
        for i in 1..v.len() {
            let mut j = i;
            while j > 0 && compare(&v[j - 1], &v[j]) == Ordering::Greater {
                v.swap(j - 1, j);
                j -= 1;
            }
        }
        return;
    }
    let mut order = {
        let items: &[T] = v;
        sorted_positions(items.len(), &mut |i, j| compare(&items[i], &items[j]))
    };
    permute(v, &mut order);
}

/// Sort `v` by the key `key` gives each element (computed at each comparison), keeping equal keys in order.
pub fn sort_by_key<T, K: Ord>(v: &mut [T], mut key: impl FnMut(&T) -> K) {
    sort_by(v, |a, b| key(a).cmp(&key(b)));
}

/// Sort `v` in ascending order.
pub fn sort<T: Ord>(v: &mut [T]) {
    sort_by(v, T::cmp);
}

/// The positions `0..n` ordered by `compare` (stable): the only instance of the sorting algorithm.
#[inline(never)]
fn sorted_positions(n: usize, compare: &mut dyn FnMut(usize, usize) -> Ordering) -> Vec<usize> {
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| compare(i, j));
    order
}

/// Rearrange `v` so that its element `k` is the old element `order[k]`, following each cycle of the
/// permutation once (`order` is used up: each visited entry becomes a fixed point).
#[inline]
fn permute<T>(v: &mut [T], order: &mut [usize]) {
    for start in 0..v.len() {
        let mut at = start;
        loop {
            let from = order[at];
            order[at] = at;
            if from == start {
                break;
            }
            v.swap(at, from);
            at = from;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sorts_like_the_standard_stable_sort() {
        let mut rng = crate::rules::rng::SplitMix(7);
        for n in [0usize, 1, 2, 3, 5, 16, 17, 100, 1000] {
            let v: Vec<(u64, usize)> = (0..n).map(|i| (rng.next_u64() % 13, i)).collect();
            let mut expected = v.clone();
            expected.sort_by_key(|x| x.0);
            let mut got = v.clone();
            compact_sort_by(&mut got, |a, b| a.0.cmp(&b.0));
            assert_eq!(got, expected, "n = {n}");
            let mut got = v.clone();
            sort_by_key(&mut got, |x| x.0);
            assert_eq!(got, expected, "n = {n}");
            let mut desc = v.clone();
            compact_sort_by(&mut desc, |a, b| b.cmp(a));
            let mut expected_desc = v;
            expected_desc.sort_by(|a, b| b.cmp(a));
            assert_eq!(desc, expected_desc, "n = {n}");
        }
    }

    #[test]
    fn sorts_owned_elements() {
        let mut v: Vec<String> = ["pear", "apple", "fig", "apple", "kiwi"]
            .iter()
            .map(|s| s.to_string())
            .collect();
        sort(&mut v);
        assert_eq!(v, ["apple", "apple", "fig", "kiwi", "pear"]);
    }
}
