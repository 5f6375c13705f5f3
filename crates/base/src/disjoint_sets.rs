//! Union–find (disjoint sets) over the integers `0..n`.

/// An index type a [`DisjointSets`] can hold: `usize`, or `u32` where memory per element matters.
pub trait SetIndex: Copy + Ord {
    /// The index as a `usize`.
    fn to_usize(self) -> usize;
    /// The `usize` as an index (the caller keeps it in range).
    fn from_usize(i: usize) -> Self;
}

impl SetIndex for usize {
    fn to_usize(self) -> usize {
        self
    }
    fn from_usize(i: usize) -> Self {
        i
    }
}

impl SetIndex for u32 {
    fn to_usize(self) -> usize {
        self as usize
    }
    fn from_usize(i: usize) -> Self {
        debug_assert!(u32::try_from(i).is_ok(), "index {i} beyond u32");
        i as u32
    }
}

/// A partition of `0..n` into sets, each named by its smallest member, so that the names do not depend on the order
/// in which sets were joined.
#[derive(Clone, Debug)]
pub struct DisjointSets<I: SetIndex = usize> {
    parent: Vec<I>,
}

impl<I: SetIndex> DisjointSets<I> {
    /// `n` singleton sets `{0}, …, {n − 1}`.
    pub fn new(n: usize) -> Self {
        Self {
            parent: (0..n).map(I::from_usize).collect(),
        }
    }

    /// The partition of `0..parent.len()` given by a parent array whose every chain ends at a member that is its own
    /// parent and is the smallest of its set (as [`DisjointSets::new`] makes it: buffers from a pool can be reused).
    pub fn from_parents(parent: Vec<I>) -> Self {
        Self { parent }
    }

    /// How many elements the partition covers.
    pub fn len(&self) -> usize {
        self.parent.len()
    }

    /// Whether it covers no element.
    pub fn is_empty(&self) -> bool {
        self.parent.is_empty()
    }

    /// The name (smallest member) of the set holding `x`.
    pub fn find(&mut self, mut x: I) -> I {
        loop {
            let p = self.parent[x.to_usize()];
            if p == x {
                return x;
            }
            // path halving: every other node on the path points to its grandparent
            let g = self.parent[p.to_usize()];
            self.parent[x.to_usize()] = g;
            x = g;
        }
    }

    /// Joins the sets of `a` and `b`; `true` if they were apart.
    pub fn union(&mut self, a: I, b: I) -> bool {
        let (ra, rb) = (self.find(a), self.find(b));
        if ra == rb {
            return false;
        }
        let (small, large) = if ra < rb { (ra, rb) } else { (rb, ra) };
        self.parent[large.to_usize()] = small;
        true
    }

    /// Whether `a` and `b` are in one set.
    pub fn same(&mut self, a: I, b: I) -> bool {
        self.find(a) == self.find(b)
    }

    /// How many sets there are.
    pub fn count(&mut self) -> usize {
        (0..self.parent.len())
            .filter(|&i| self.find(I::from_usize(i)).to_usize() == i)
            .count()
    }

    /// The parent array, for returning a buffer to a pool.
    pub fn into_parents(self) -> Vec<I> {
        self.parent
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #[test]
        fn sets_are_named_by_their_smallest_member_and_match_a_naive_partition(
            n in 1usize..40,
            joins in proptest::collection::vec((0usize..40, 0usize..40), 0..60),
        ) {
            let mut sets = DisjointSets::<u32>::new(n);
            let mut label: Vec<usize> = (0..n).collect();
            for &(a, b) in &joins {
                let (a, b) = (a % n, b % n);
                let apart = label[a] != label[b];
                prop_assert_eq!(sets.union(a as u32, b as u32), apart);
                let (from, to) = (label[a].max(label[b]), label[a].min(label[b]));
                for l in &mut label {
                    if *l == from {
                        *l = to;
                    }
                }
            }
            for (i, &l) in label.iter().enumerate() {
                prop_assert_eq!(sets.find(i as u32) as usize, l);
            }
            let distinct: std::collections::BTreeSet<_> = label.iter().collect();
            prop_assert_eq!(sets.count(), distinct.len());
        }
    }
}
