//! Sorting many short ranges of one array in linear time: the adjacency
//! orders of the linear searches (nesting depths in the LR test, `φ` in the
//! SPQR search).
//!
//! Insertion sort is fastest for the few entries of a typical node but
//! quadratic for a hub; a bucket sort is linear but touches an array as long
//! as the key range for every call. So short ranges are sorted in place by
//! insertion and the long ones all together by counting sorts, which keeps
//! the whole `O(items + key range)` and the common case cache-local.

use std::ops::Range;

/// Sorts each of `ranges` of `items` by `key`, a pair `(primary, secondary)`
/// with `primary < bounds.0` and `secondary < bounds.1`, compared
/// lexicographically; equal keys keep their order. Ranges longer than
/// `short` are sorted together by counting sorts, which costs
/// `O(bounds.0 + bounds.1)` once when there are any.
pub(crate) fn sort_ranges<T: Copy>(
    items: &mut [T],
    ranges: impl Iterator<Item = Range<usize>>,
    key: impl Fn(&T) -> (usize, usize),
    bounds: (usize, usize),
    short: usize,
) {
    let mut long: Vec<Range<usize>> = Vec::new();
    for r in ranges {
        if r.len() > short {
            long.push(r);
            continue;
        }
        let part = &mut items[r];
        for i in 1..part.len() {
            let x = part[i];
            let kx = key(&x);
            let mut j = i;
            while j > 0 && key(&part[j - 1]) > kx {
                part[j] = part[j - 1];
                j -= 1;
            }
            part[j] = x;
        }
    }
    if long.is_empty() {
        return;
    }
    // least significant first: secondary key, primary key, range
    let mut all: Vec<(usize, T)> = Vec::new();
    for (g, r) in long.iter().enumerate() {
        all.extend(items[r.clone()].iter().map(|&x| (g, x)));
    }
    let all = counting_sort(all, bounds.1, |x| key(&x.1).1);
    let all = counting_sort(all, bounds.0, |x| key(&x.1).0);
    let all = counting_sort(all, long.len(), |x| x.0);
    let mut sorted = all.into_iter().map(|x| x.1);
    for r in long {
        for (item, x) in items[r].iter_mut().zip(&mut sorted) {
            *item = x;
        }
    }
}

/// `items` sorted stably by `bucket`, every bucket below `buckets`.
fn counting_sort<T: Copy>(items: Vec<T>, buckets: usize, bucket: impl Fn(&T) -> usize) -> Vec<T> {
    let mut next = vec![0usize; buckets + 1];
    for x in &items {
        next[bucket(x) + 1] += 1;
    }
    for b in 0..buckets {
        next[b + 1] += next[b];
    }
    let mut out = items.clone();
    for x in items {
        let b = bucket(&x);
        out[next[b]] = x;
        next[b] += 1;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Ranges of random lengths (some long) with gaps between them, random
    /// keys with many ties: every range comes out as a stable sort would
    /// leave it, whatever the limit between short and long, and the gaps
    /// stay untouched.
    #[test]
    fn ranges_come_out_stably_sorted() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = |k: usize| {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state % k as u64) as usize
        };
        for round in 0..200 {
            let mut ranges = Vec::new();
            let mut at = 0;
            for _ in 0..1 + next(12) {
                at += next(3);
                let len = if next(4) == 0 { next(80) } else { next(6) };
                ranges.push(at..at + len);
                at += len;
            }
            let (p, s) = (1 + next(10), 1 + next(5));
            // item: (primary, secondary, original position)
            let items: Vec<(usize, usize, usize)> =
                (0..at).map(|i| (next(p), next(s), i)).collect();
            for short in [0, 3, 32] {
                let mut got = items.clone();
                sort_ranges(
                    &mut got,
                    ranges.iter().cloned(),
                    |x| (x.0, x.1),
                    (p, s),
                    short,
                );
                let mut want = items.clone();
                for r in &ranges {
                    want[r.clone()].sort_by_key(|x| (x.0, x.1));
                }
                assert_eq!(got, want, "round {round}, short {short}");
            }
        }
    }
}
