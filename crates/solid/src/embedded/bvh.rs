//! A bounding-volume hierarchy over boxes, for finding every pair of
//! overlapping boxes once.
//!
//! The boxes are sorted along a Morton (Z-order) curve of their centres and
//! cut into leaves of `LEAF` consecutive boxes; the tree halves the leaf
//! sequence at every level. The pairs are found by the classic
//! self-traversal: a node's pairs are its children's pairs and the pairs
//! between its two children, where two subtrees are compared only when
//! their boxes overlap. Large subtrees are searched on all threads; the
//! answer — the least of the values the callback gives, or all of them
//! sorted — does not depend on the thread count or the order of the
//! search. Boxes decide nothing: they
//! only skip pairs that cannot meet, so they need only contain their items.

use rayon::prelude::*;
use steinitz_exact::Point;

/// A closed axis-aligned box: `[lo_x, lo_y, lo_z, hi_x, hi_y, hi_z]`.
pub type Aabb = [f32; 6];

/// Unit roundoff of `f64`.
const U: f64 = f64::EPSILON / 2.0;

/// A box around the exact point, from its `f64` coordinates rounded
/// outward to `f32`: it holds the point, whatever the rounding of
/// `to_f64`.
pub fn point_box(p: &Point) -> Aabb {
    let c = p.to_f64();
    let mut b = [0f32; 6];
    for k in 0..3 {
        // `to_f64` divides two rounded integers (or rounds the quotient of
        // huge ones once): within 3u relative, and below the normal range
        // within a tiny absolute amount; 8u and the smallest normal cover it
        // and the rounding of the subtraction and addition here
        let (lo, hi) = if c[k].is_finite() {
            let e = 8.0 * U * c[k].abs() + f64::MIN_POSITIVE;
            (c[k] - e, c[k] + e)
        } else {
            (f64::NEG_INFINITY, f64::INFINITY)
        };
        b[k] = down_f32(lo);
        b[k + 3] = up_f32(hi);
    }
    b
}

/// The largest `f32` not above `x`.
fn down_f32(x: f64) -> f32 {
    let r = x as f32;
    if f64::from(r) > x {
        r.next_down()
    } else {
        r
    }
}

/// The smallest `f32` not below `x`.
fn up_f32(x: f64) -> f32 {
    let r = x as f32;
    if f64::from(r) < x {
        r.next_up()
    } else {
        r
    }
}

/// Boxes per leaf.
const LEAF: usize = 8;

/// Subtrees with at least this many boxes are searched on all threads.
const PAR_ITEMS: u32 = 8192;

/// Whether two closed boxes have a point in common.
pub fn overlap(a: &Aabb, b: &Aabb) -> bool {
    // all six comparisons, without a branch between them: which one fails
    // is unpredictable, and a mispredicted branch costs more than the rest
    (a[0] <= b[3])
        & (b[0] <= a[3])
        & (a[1] <= b[4])
        & (b[1] <= a[4])
        & (a[2] <= b[5])
        & (b[2] <= a[5])
}

/// The smallest box holding both.
pub fn union(a: &Aabb, b: &Aabb) -> Aabb {
    [
        a[0].min(b[0]),
        a[1].min(b[1]),
        a[2].min(b[2]),
        a[3].max(b[3]),
        a[4].max(b[4]),
        a[5].max(b[5]),
    ]
}

/// The box holding nothing (the neutral element of [`union`]).
pub const EMPTY: Aabb = [
    f32::INFINITY,
    f32::INFINITY,
    f32::INFINITY,
    f32::NEG_INFINITY,
    f32::NEG_INFINITY,
    f32::NEG_INFINITY,
];

/// A node: the box of its items, which are `items[start..end]` in tree
/// order; an inner node has two children.
struct Node {
    bbox: Aabb,
    start: u32,
    end: u32,
    children: Option<[u32; 2]>,
}

/// The hierarchy over a list of boxes.
pub struct Bvh {
    /// The items (indices into the boxes given) in tree order.
    items: Vec<u32>,
    /// Their boxes, in the same order.
    boxes: Vec<Aabb>,
    /// The nodes; the root is node 0.
    nodes: Vec<Node>,
}

impl Bvh {
    /// The hierarchy over `boxes` (fewer than `2^32`).
    pub fn new(boxes: &[Aabb]) -> Bvh {
        let (codes, items) = morton_order(boxes);
        let sorted: Vec<Aabb> = items.iter().map(|&i| boxes[i as usize]).collect();
        let mut bvh = Bvh {
            items,
            boxes: sorted,
            nodes: Vec::with_capacity(2 * boxes.len().div_ceil(LEAF)),
        };
        if !boxes.is_empty() {
            bvh.build(&codes, 0, boxes.len() as u32);
        }
        bvh
    }

    /// Adds the node over `items[start..end]` and its subtree; returns its number.
    fn build(&mut self, codes: &[u64], start: u32, end: u32) -> u32 {
        let id = self.nodes.len() as u32;
        self.nodes.push(Node {
            bbox: EMPTY,
            start,
            end,
            children: None,
        });
        let count = (end - start) as usize;
        if count <= LEAF {
            let b = self.boxes[start as usize..end as usize]
                .iter()
                .fold(EMPTY, |acc, b| union(&acc, b));
            self.nodes[id as usize].bbox = b;
            return id;
        }
        let mid = split(codes, start as usize, end as usize) as u32;
        let left = self.build(codes, start, mid);
        let right = self.build(codes, mid, end);
        let b = union(
            &self.nodes[left as usize].bbox,
            &self.nodes[right as usize].bbox,
        );
        let node = &mut self.nodes[id as usize];
        node.bbox = b;
        node.children = Some([left, right]);
        id
    }

    /// The items (indices into the boxes given) in tree order: item
    /// `items()[a]` is at position `a`.
    pub fn items(&self) -> &[u32] {
        &self.items
    }

    /// The least key that `f(a, b)` gives over the pairs of items whose
    /// boxes overlap, each unordered pair once (in either order), named by
    /// their positions `a ≠ b` in [`Bvh::items`]; `None` when `f` gives
    /// none. Keep `K` small: it is passed around for every pair.
    pub(super) fn least_pair<K, F>(&self, f: &F) -> Option<K>
    where
        K: Ord + Send + Copy,
        F: Fn(u32, u32) -> Option<K> + Sync,
    {
        self.fold_pairs::<Least<K>, K, F>(f).0
    }

    /// Every key that `f(a, b)` gives over the pairs of items whose boxes
    /// overlap (each unordered pair once, named as for `Bvh::least_pair`),
    /// sorted: the same list whatever the thread count.
    pub fn all_pairs<K, F>(&self, f: &F) -> Vec<K>
    where
        K: Ord + Send,
        F: Fn(u32, u32) -> Option<K> + Sync,
    {
        let mut all = self.fold_pairs::<Vec<K>, K, F>(f);
        all.par_sort_unstable();
        all
    }

    /// The keys `f` gives over the overlapping pairs, gathered into `A`.
    fn fold_pairs<A, K, F>(&self, f: &F) -> A
    where
        A: Gather<K>,
        F: Fn(u32, u32) -> Option<K> + Sync,
    {
        if self.nodes.is_empty() {
            return A::default();
        }
        self.within(0, f)
    }

    fn count(&self, n: u32) -> u32 {
        let node = &self.nodes[n as usize];
        node.end - node.start
    }

    /// The pairs inside node `n`.
    fn within<A, K, F>(&self, n: u32, f: &F) -> A
    where
        A: Gather<K>,
        F: Fn(u32, u32) -> Option<K> + Sync,
    {
        let node = &self.nodes[n as usize];
        let Some([l, r]) = node.children else {
            let mut acc = A::default();
            for a in node.start..node.end {
                for b in a + 1..node.end {
                    acc.add(self.item_pair(a, b, f));
                }
            }
            return acc;
        };
        if self.count(n) >= PAR_ITEMS {
            let ((x, y), z): ((A, A), A) = rayon::join(
                || rayon::join(|| self.within(l, f), || self.within(r, f)),
                || self.between(l, r, f),
            );
            x.merge(y).merge(z)
        } else {
            let x: A = self.within(l, f);
            let y = self.within(r, f);
            x.merge(y).merge(self.between(l, r, f))
        }
    }

    /// The pairs with one item in node `a` and the other in node `b`.
    fn between<A, K, F>(&self, a: u32, b: u32, f: &F) -> A
    where
        A: Gather<K>,
        F: Fn(u32, u32) -> Option<K> + Sync,
    {
        let (na, nb) = (&self.nodes[a as usize], &self.nodes[b as usize]);
        if !overlap(&na.bbox, &nb.bbox) {
            return A::default();
        }
        // split the larger node (the inner one if only one is inner)
        let split_b = match (na.children, nb.children) {
            (None, None) => {
                let mut acc = A::default();
                for i in na.start..na.end {
                    let bi = &self.boxes[i as usize];
                    if !overlap(bi, &nb.bbox) {
                        continue;
                    }
                    for j in nb.start..nb.end {
                        acc.add(self.item_pair(i, j, f));
                    }
                }
                return acc;
            }
            (None, Some(_)) => true,
            (Some(_), None) => false,
            (Some(_), Some(_)) => self.count(b) > self.count(a),
        };
        let (x, [y, z]) = if split_b {
            (a, nb.children.expect("inner node"))
        } else {
            (b, na.children.expect("inner node"))
        };
        if self.count(a) + self.count(b) >= PAR_ITEMS {
            let (p, q): (A, A) = rayon::join(|| self.between(x, y, f), || self.between(x, z, f));
            p.merge(q)
        } else {
            let p: A = self.between(x, y, f);
            p.merge(self.between(x, z, f))
        }
    }

    /// `f` on the items at tree positions `a` and `b` when their boxes overlap.
    fn item_pair<K, F>(&self, a: u32, b: u32, f: &F) -> Option<K>
    where
        F: Fn(u32, u32) -> Option<K>,
    {
        if overlap(&self.boxes[a as usize], &self.boxes[b as usize]) {
            f(a, b)
        } else {
            None
        }
    }
}

/// What the traversal gathers the callback's keys into: the least of them
/// ([`Least`]) or all of them (`Vec`). The result must not depend on the
/// order in which parts are added and merged (up to the final sort).
trait Gather<K>: Default + Send {
    /// Adds one pair's key, if it gave one.
    fn add(&mut self, key: Option<K>);
    /// Both parts together.
    fn merge(self, other: Self) -> Self;
}

/// The least key seen.
struct Least<K>(Option<K>);

impl<K> Default for Least<K> {
    fn default() -> Self {
        Least(None)
    }
}

impl<K: Ord + Send + Copy> Gather<K> for Least<K> {
    fn add(&mut self, key: Option<K>) {
        self.0 = least(self.0, key);
    }
    fn merge(self, other: Self) -> Self {
        Least(least(self.0, other.0))
    }
}

impl<K: Send> Gather<K> for Vec<K> {
    fn add(&mut self, key: Option<K>) {
        self.extend(key);
    }
    fn merge(mut self, mut other: Self) -> Self {
        if self.len() < other.len() {
            std::mem::swap(&mut self, &mut other);
        }
        self.append(&mut other);
        self
    }
}

/// Where to cut the items `start..end` (sorted by their Morton codes
/// `codes`): where the highest bit in which the range's codes differ turns
/// to 1 — a cut between octree cells, so the two halves' boxes overlap
/// little — or in the middle when all the codes are equal.
fn split(codes: &[u64], start: usize, end: usize) -> usize {
    let (first, last) = (codes[start], codes[end - 1]);
    if first == last {
        return start + (end - start) / 2;
    }
    let bit = 63 - (first ^ last).leading_zeros();
    start + codes[start..end].partition_point(|&c| c >> bit & 1 == 0)
}

/// The smaller of the two (`None` counting as larger than any key).
fn least<K: Ord>(a: Option<K>, b: Option<K>) -> Option<K> {
    match (a, b) {
        (Some(x), Some(y)) => Some(if y < x { y } else { x }),
        (x, None) => x,
        (None, y) => y,
    }
}

/// Cells per axis of the Morton grid: `2^21 − 1`, 63 bits in all.
const CELLS: f32 = ((1u32 << 21) - 1) as f32;

/// The Morton codes of the boxes' centres, sorted, and the item numbers in
/// that order (ties by number).
fn morton_order(boxes: &[Aabb]) -> (Vec<u64>, Vec<u32>) {
    let centre = |b: &Aabb| [0, 1, 2].map(|k| 0.5 * b[k] + 0.5 * b[k + 3]);
    let mut lo = [f32::INFINITY; 3];
    let mut hi = [f32::NEG_INFINITY; 3];
    for b in boxes {
        let c = centre(b);
        for k in 0..3 {
            if c[k].is_finite() {
                lo[k] = lo[k].min(c[k]);
                hi[k] = hi[k].max(c[k]);
            }
        }
    }
    let scale: [f32; 3] = [0, 1, 2].map(|k| {
        let extent = hi[k] - lo[k];
        if extent > 0.0 && extent.is_finite() {
            CELLS / extent
        } else {
            0.0
        }
    });
    let code = |b: &Aabb| -> u64 {
        let c = centre(b);
        let q = [0, 1, 2].map(|k| {
            let v = (c[k] - lo[k]) * scale[k];
            // NaN and out-of-range centres (unbounded boxes) go to an end
            if v >= 0.0 {
                (v.min(CELLS)) as u64
            } else {
                0
            }
        });
        spread(q[0]) | (spread(q[1]) << 1) | (spread(q[2]) << 2)
    };
    let mut keyed: Vec<(u64, u32)> = boxes
        .par_iter()
        .enumerate()
        .map(|(i, b)| (code(b), i as u32))
        .collect();
    keyed.par_sort_unstable();
    keyed.into_iter().unzip()
}

/// The low 21 bits of `v` spread to every third bit.
fn spread(v: u64) -> u64 {
    let mut x = v & 0x1f_ffff;
    x = (x | x << 32) & 0x001f_0000_0000_ffff;
    x = (x | x << 16) & 0x001f_0000_ff00_00ff;
    x = (x | x << 8) & 0x100f_00f0_0f00_f00f;
    x = (x | x << 4) & 0x10c3_0c30_c30c_30c3;
    x = (x | x << 2) & 0x1249_2492_4924_9249;
    x
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pseudo-random box of size up to `size` in the cube `[0, 100]³`.
    fn boxes(n: usize, size: f32) -> Vec<Aabb> {
        let mut s = 0x2545_f491_4f6c_dd1du64;
        let mut next = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 40) as f32 / (1u64 << 24) as f32
        };
        (0..n)
            .map(|_| {
                let lo = [next() * 100.0, next() * 100.0, next() * 100.0];
                let d = [next() * size, next() * size, next() * size];
                [
                    lo[0],
                    lo[1],
                    lo[2],
                    lo[0] + d[0],
                    lo[1] + d[1],
                    lo[2] + d[2],
                ]
            })
            .collect()
    }

    #[test]
    fn finds_every_overlapping_pair_once() {
        for (n, size) in [(0, 1.0), (1, 1.0), (7, 50.0), (300, 8.0), (20_000, 1.5)] {
            let b = boxes(n, size);
            let bvh = Bvh::new(&b);
            let found = std::sync::Mutex::new(Vec::new());
            let none: Option<()> = bvh.least_pair(&|a, b| {
                let (i, j) = (bvh.items()[a as usize], bvh.items()[b as usize]);
                found.lock().unwrap().push((i.min(j), i.max(j)));
                None
            });
            assert!(none.is_none());
            let mut found = found.into_inner().unwrap();
            found.sort_unstable();
            let len = found.len();
            found.dedup();
            assert_eq!(found.len(), len, "a pair twice");
            let want: usize = (0..n)
                .map(|i| (i + 1..n).filter(|&j| overlap(&b[i], &b[j])).count())
                .sum();
            assert_eq!(len, want);
            assert!(found
                .iter()
                .all(|&(i, j)| i != j && overlap(&b[i as usize], &b[j as usize])));
        }
    }

    #[test]
    fn all_pairs_lists_every_pair_once_in_order_on_any_threads() {
        let b = boxes(12_000, 4.0);
        let bvh = Bvh::new(&b);
        let named = |a: u32, c: u32| {
            let (i, j) = (bvh.items()[a as usize], bvh.items()[c as usize]);
            Some((i.min(j), i.max(j)))
        };
        let runs: Vec<Vec<(u32, u32)>> = [1, 2, 4]
            .iter()
            .map(|&t| steinitz_base::parallel::with_threads(t, || bvh.all_pairs(&named)))
            .collect();
        let want: Vec<(u32, u32)> = (0..b.len() as u32)
            .flat_map(|i| (i + 1..b.len() as u32).map(move |j| (i, j)))
            .filter(|&(i, j)| overlap(&b[i as usize], &b[j as usize]))
            .collect();
        assert!(want.len() > 1000);
        assert!(runs.iter().all(|r| *r == want));
        // pairs the callback leaves out are left out
        let odd = bvh.all_pairs(&|a, c| named(a, c).filter(|&(i, _)| i % 2 == 1));
        assert_eq!(
            odd,
            want.iter()
                .copied()
                .filter(|&(i, _)| i % 2 == 1)
                .collect::<Vec<_>>()
        );
    }

    #[test]
    fn the_least_pair_does_not_depend_on_the_threads() {
        let b = boxes(30_000, 2.0);
        let bvh = Bvh::new(&b);
        // a key that is smallest for an arbitrary overlapping pair
        let key = |a: u32, b: u32| {
            let (i, j) = (bvh.items()[a as usize], bvh.items()[b as usize]);
            let (i, j) = (i.min(j), i.max(j));
            Some(((i.wrapping_mul(2_654_435_761) ^ j), i, j))
        };
        let results: Vec<_> = [1, 2, 4]
            .iter()
            .map(|&t| steinitz_base::parallel::with_threads(t, || bvh.least_pair(&key)))
            .collect();
        assert!(results[0].is_some());
        assert!(results.iter().all(|r| *r == results[0]));
    }
}
