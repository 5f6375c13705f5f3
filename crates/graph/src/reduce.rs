//! Series and parallel reductions.
//!
//! - *Series reduction*: a node of degree 2 whose two arcs lead to two
//!   different other nodes `u ≠ w` is suppressed, its two arcs merged into
//!   one arc `u–w`. (A degree-2 node whose two arcs go to the same
//!   neighbour is left alone, since merging would create a self-loop.)
//! - *Parallel reduction*: arcs with the same two ends are merged into one
//!   (self-loops at the same node count as parallel too).
//!
//! Every function keeps the node ids (a suppressed node stays, isolated, and
//! is listed in [`Reduction::removed_nodes`]) and returns, for each arc of
//! the reduced graph, the sorted set of original arcs it stands for. The
//! reduced arcs are numbered in increasing order of their smallest original
//! arc. A biconnected series–parallel graph reduces to a single arc under
//! [`series_parallel_reduce`]; a 3-connected graph is left unchanged.

use crate::graph::{ArcId, Graph, NodeId};
use std::collections::HashMap;

const NIL: usize = usize::MAX;

/// Result of a reduction.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Reduction {
    /// The reduced graph (same node ids as the input).
    pub graph: Graph,
    /// For each arc of `graph`: the original arcs merged into it, sorted.
    pub arc_sets: Vec<Vec<ArcId>>,
    /// Nodes suppressed by series reductions (isolated in `graph`), sorted.
    pub removed_nodes: Vec<NodeId>,
}

/// Working state shared by the reductions.
struct Work {
    ends: Vec<[NodeId; 2]>,
    /// Original arcs of each working arc as a linked list `(first, last)`
    /// over `next_orig`, so that merging is `O(1)`.
    sets: Vec<(ArcId, ArcId)>,
    next_orig: Vec<ArcId>,
    alive: Vec<bool>,
    /// Incident arc ids per node (lazily cleaned of dead arcs).
    inc: Vec<Vec<usize>>,
    degree: Vec<usize>,
    /// Live arc for each unordered end pair, for parallel detection.
    by_pair: HashMap<(NodeId, NodeId), usize>,
    removed: Vec<NodeId>,
}

fn key(e: [NodeId; 2]) -> (NodeId, NodeId) {
    (e[0].min(e[1]), e[0].max(e[1]))
}

impl Work {
    fn new(g: &Graph) -> Self {
        let n = g.node_count();
        let mut w = Work {
            ends: Vec::with_capacity(g.arc_count()),
            sets: Vec::with_capacity(g.arc_count()),
            next_orig: vec![NIL; g.arc_count()],
            alive: Vec::with_capacity(g.arc_count()),
            inc: vec![Vec::new(); n],
            degree: vec![0; n],
            by_pair: HashMap::new(),
            removed: Vec::new(),
        };
        for (a, arc) in g.arcs().iter().enumerate() {
            w.push_arc(arc.ends, (a, a));
        }
        w
    }

    fn push_arc(&mut self, ends: [NodeId; 2], set: (ArcId, ArcId)) -> usize {
        let id = self.ends.len();
        self.ends.push(ends);
        self.sets.push(set);
        self.alive.push(true);
        self.inc[ends[0]].push(id);
        self.inc[ends[1]].push(id);
        self.degree[ends[0]] += 1;
        self.degree[ends[1]] += 1;
        id
    }

    fn kill(&mut self, a: usize) {
        self.alive[a] = false;
        let [u, v] = self.ends[a];
        self.degree[u] -= 1;
        self.degree[v] -= 1;
        if self.by_pair.get(&key(self.ends[a])) == Some(&a) {
            self.by_pair.remove(&key(self.ends[a]));
        }
    }

    /// Merges arc `a` into an existing live parallel arc, if any; returns the
    /// arc that survives. Pushes touched nodes on `queue`.
    fn absorb_parallel(&mut self, a: usize, queue: &mut Vec<NodeId>) -> usize {
        let k = key(self.ends[a]);
        match self.by_pair.get(&k) {
            Some(&b) if b != a && self.alive[b] => {
                self.kill(a);
                self.sets[b] = self.concat(self.sets[b], self.sets[a]);
                queue.extend([k.0, k.1]);
                b
            }
            _ => {
                self.by_pair.insert(k, a);
                a
            }
        }
    }

    /// The two live arcs at `x`, if `x` has degree 2 and they lead to two
    /// distinct nodes other than `x`.
    fn series_pair(&mut self, x: NodeId) -> Option<(usize, usize, NodeId, NodeId)> {
        if self.degree[x] != 2 {
            return None;
        }
        let alive = &self.alive;
        self.inc[x].retain(|&a| alive[a]);
        let (a, b) = (self.inc[x][0], self.inc[x][1]);
        if a == b {
            return None; // one self-loop
        }
        let other = |e: [NodeId; 2]| if e[0] == x { e[1] } else { e[0] };
        let (u, w) = (other(self.ends[a]), other(self.ends[b]));
        if u == x || w == x || u == w {
            return None;
        }
        Some((a, b, u, w))
    }

    /// Suppresses `x` if it is a series node; returns the new arc.
    fn series_at(&mut self, x: NodeId) -> Option<usize> {
        let (a, b, u, w) = self.series_pair(x)?;
        let set = self.concat(self.sets[a], self.sets[b]);
        self.kill(a);
        self.kill(b);
        self.removed.push(x);
        Some(self.push_arc([u, w], set))
    }

    /// Appends list `second` to list `first`.
    fn concat(&mut self, first: (ArcId, ArcId), second: (ArcId, ArcId)) -> (ArcId, ArcId) {
        self.next_orig[first.1] = second.0;
        (first.0, second.1)
    }

    fn finish(mut self, n: usize) -> Reduction {
        let live: Vec<usize> = (0..self.ends.len()).filter(|&a| self.alive[a]).collect();
        let mut sets: Vec<(Vec<ArcId>, [NodeId; 2])> = live
            .iter()
            .map(|&a| {
                let mut set = Vec::new();
                let mut x = self.sets[a].0;
                while x != NIL {
                    set.push(x);
                    x = self.next_orig[x];
                }
                set.sort_unstable();
                (set, self.ends[a])
            })
            .collect();
        sets.sort_unstable_by_key(|s| s.0[0]);
        let mut graph = Graph::new(n);
        let mut arc_sets = Vec::with_capacity(sets.len());
        for (set, [u, v]) in sets {
            graph.add_arc(u, v);
            arc_sets.push(set);
        }
        self.removed.sort_unstable();
        Reduction {
            graph,
            arc_sets,
            removed_nodes: self.removed,
        }
    }
}

/// Repeated series reductions until no series node is left (parallel arcs
/// created on the way are kept). `O(n + m)`.
pub fn series_reduce(g: &Graph) -> Reduction {
    let mut w = Work::new(g);
    let mut queue: Vec<NodeId> = (0..g.node_count()).collect();
    while let Some(x) = queue.pop() {
        if let Some(a) = w.series_at(x) {
            queue.extend(w.ends[a]);
        }
    }
    w.finish(g.node_count())
}

/// Merges every bundle of parallel arcs into one arc (one pass is a fixed
/// point). Expected `O(n + m)` (hashing).
pub fn parallel_reduce(g: &Graph) -> Reduction {
    let mut w = Work::new(g);
    let mut scratch = Vec::new();
    for a in 0..w.ends.len() {
        w.absorb_parallel(a, &mut scratch);
    }
    w.finish(g.node_count())
}

/// Series and parallel reductions alternated to a fixed point: afterwards
/// there are no parallel arcs and no series nodes. Expected `O(n + m)`.
pub fn series_parallel_reduce(g: &Graph) -> Reduction {
    let mut w = Work::new(g);
    let mut queue: Vec<NodeId> = Vec::new();
    for a in 0..w.ends.len() {
        w.absorb_parallel(a, &mut queue);
    }
    queue.clear();
    queue.extend(0..g.node_count());
    while let Some(x) = queue.pop() {
        if let Some(a) = w.series_at(x) {
            queue.extend(w.ends[a]);
            w.absorb_parallel(a, &mut queue);
        }
    }
    w.finish(g.node_count())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cycle_reduces_to_one_arc() {
        let g = Graph::from_arcs(5, [(0, 1), (1, 2), (2, 3), (3, 4), (4, 0)]);
        let r = series_parallel_reduce(&g);
        assert_eq!(r.graph.arc_count(), 1);
        assert_eq!(r.arc_sets, vec![vec![0, 1, 2, 3, 4]]);
        assert_eq!(r.removed_nodes.len(), 3);
        let s = series_reduce(&g);
        assert_eq!(s.graph.arc_count(), 2);
    }

    #[test]
    fn parallel_bundles_merge() {
        let g = Graph::from_arcs(3, [(0, 1), (1, 0), (1, 2), (0, 1), (2, 2), (2, 2)]);
        let r = parallel_reduce(&g);
        assert_eq!(r.arc_sets, vec![vec![0, 1, 3], vec![2], vec![4, 5]]);
        assert!(r.removed_nodes.is_empty());
    }

    #[test]
    fn k4_is_irreducible() {
        let g = Graph::from_arcs(4, [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]);
        let r = series_parallel_reduce(&g);
        assert_eq!(r.graph.arc_count(), 6);
        assert_eq!(r.graph, g);
    }
}
