//! The undirected multigraph that every algorithm of this crate works on.
//!
//! A [`Graph`] is a node count and an arc list: node and arc ids are stable
//! `usize`s (nodes and arc ends below 2³²), and parallel arcs and self-loops
//! are kept apart, each with its own id. Beside the arc list it keeps one
//! flat `u32` adjacency, built on the first query and dropped by any change:
//! node by node in insertion order, per arc end the arc, the neighbour and
//! the neighbour's own range of entries (a self-loop is listed twice).
//! [`Graph::incident`], [`Graph::neighbours`] and [`Graph::degree`], the
//! block search and the planarity test (on a simple graph) read it. The
//! neighbour's range lets a depth-first step go on to the neighbour's
//! entries without reading the neighbour's record first: one dependent
//! cache miss per step instead of two, which is what a search over a graph
//! bigger than the cache waits for. Equality compares the node count and
//! the arcs only, never the adjacency.

use std::sync::OnceLock;

/// Index of a node; nodes are numbered `0..graph.node_count()` and never renumbered.
pub type NodeId = usize;
/// Index of an arc; arcs are numbered `0..graph.arc_count()` in insertion order and never renumbered.
pub type ArcId = usize;

/// An undirected arc between two nodes (`ends[0] == ends[1]` is a self-loop).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Arc {
    /// The two end nodes, in the order the arc was added.
    pub ends: [NodeId; 2],
}

impl Arc {
    /// The end of the arc that is not `n` (for a self-loop, `n` itself).
    pub fn other(&self, n: NodeId) -> NodeId {
        if self.ends[0] == n {
            self.ends[1]
        } else {
            self.ends[0]
        }
    }
}

/// An undirected multigraph: parallel arcs and self-loops are allowed and kept
/// apart, each with its own stable [`ArcId`].
///
/// Invariants: every arc names nodes `< node_count`, and the node count and
/// the number of arc ends (twice the arcs) fit in `u32` (the searches index
/// with `u32`; a graph with 2³² arc ends would not fit in memory anyway).
/// The adjacency, once built, lists for each node in insertion order every
/// incident arc (a self-loop twice) with the node at its other end; it is
/// built on the first query and dropped by any change.
#[derive(Clone, Default)]
pub struct Graph {
    node_count: usize,
    arcs: Vec<Arc>,
    adjacency: OnceLock<Adjacency>,
}

/// The incidences of all nodes as one flat array (compressed sparse rows):
/// what the linear-time searches read, in `u32` so that they touch less
/// memory.
#[derive(Clone, Debug)]
pub(crate) struct Adjacency {
    /// `start[v]..start[v + 1]` is node `v`'s range in `entries`.
    pub(crate) start: Vec<u32>,
    /// One entry for every arc end.
    pub(crate) entries: Vec<Entry>,
}

/// One arc end in the [`Adjacency`]: the arc, the node at its other end and
/// that node's own range of entries. The range is there so that a search
/// going from a node to a neighbour knows where the neighbour's entries are
/// without first reading the neighbour's record: on graphs bigger than the
/// cache a depth-first step then waits for one memory load instead of two
/// (the block search runs about 1.6 times as fast at 1M arcs).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Entry {
    /// The node at the other end (the node itself for a self-loop).
    pub(crate) neighbour: u32,
    /// The arc.
    pub(crate) arc: u32,
    /// `neighbour`'s range in [`Adjacency::entries`].
    pub(crate) neighbour_start: u32,
    pub(crate) neighbour_end: u32,
}

impl Adjacency {
    /// Two sequential passes over the arc list (count, then place) and one
    /// over the entries for the neighbours' ranges.
    fn of(node_count: usize, arcs: &[Arc]) -> Adjacency {
        let mut start = vec![0u32; node_count + 1];
        for a in arcs {
            start[a.ends[0] + 1] += 1;
            start[a.ends[1] + 1] += 1;
        }
        for v in 0..node_count {
            start[v + 1] += start[v];
        }
        let mut fill: Vec<u32> = start[..node_count].to_vec();
        let blank = Entry {
            neighbour: 0,
            arc: 0,
            neighbour_start: 0,
            neighbour_end: 0,
        };
        let mut entries = vec![blank; start[node_count] as usize];
        for (id, a) in arcs.iter().enumerate() {
            let [u, v] = a.ends;
            for (at, other) in [(u, v), (v, u)] {
                let e = &mut entries[fill[at] as usize];
                e.neighbour = other as u32;
                e.arc = id as u32;
                fill[at] += 1;
            }
        }
        for e in &mut entries {
            let w = e.neighbour as usize;
            e.neighbour_start = start[w];
            e.neighbour_end = start[w + 1];
        }
        Adjacency { start, entries }
    }

    /// Node `v`'s entries.
    pub(crate) fn of_node(&self, v: NodeId) -> &[Entry] {
        &self.entries[self.start[v] as usize..self.start[v + 1] as usize]
    }
}

impl PartialEq for Graph {
    /// Same node count and the same arcs with the same ids.
    fn eq(&self, other: &Self) -> bool {
        self.node_count == other.node_count && self.arcs == other.arcs
    }
}

impl Eq for Graph {}

impl std::fmt::Debug for Graph {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Graph")
            .field("node_count", &self.node_count)
            .field("arcs", &self.arcs)
            .finish()
    }
}

impl Graph {
    /// A graph with `n` nodes and no arcs.
    ///
    /// # Panics
    /// If `n` does not fit in `u32`.
    pub fn new(n: usize) -> Self {
        assert!(
            u32::try_from(n).is_ok(),
            "{n} nodes: at most 2^32 - 1 are supported"
        );
        Graph {
            node_count: n,
            arcs: Vec::new(),
            adjacency: OnceLock::new(),
        }
    }

    /// A graph with `n` nodes and the given arcs, in order.
    ///
    /// # Panics
    /// If an arc names a node `>= n`.
    pub fn from_arcs(n: usize, arcs: impl IntoIterator<Item = (NodeId, NodeId)>) -> Self {
        let mut g = Graph::new(n);
        for (u, v) in arcs {
            g.add_arc(u, v);
        }
        g
    }

    /// Adds a node and returns its id.
    pub fn add_node(&mut self) -> NodeId {
        assert!(
            u32::try_from(self.node_count + 1).is_ok(),
            "at most 2^32 - 1 nodes are supported"
        );
        self.adjacency.take();
        self.node_count += 1;
        self.node_count - 1
    }

    /// Adds an arc between `u` and `v` and returns its id.
    ///
    /// # Panics
    /// If `u` or `v` is not a node of the graph.
    pub fn add_arc(&mut self, u: NodeId, v: NodeId) -> ArcId {
        assert!(
            u < self.node_count && v < self.node_count,
            "arc ({u}, {v}) names a node outside 0..{}",
            self.node_count
        );
        assert!(
            u32::try_from(2 * (self.arcs.len() + 1)).is_ok(),
            "at most 2^31 - 1 arcs are supported"
        );
        self.adjacency.take();
        self.arcs.push(Arc { ends: [u, v] });
        self.arcs.len() - 1
    }

    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.node_count
    }

    /// Number of arcs, parallel arcs counted separately.
    pub fn arc_count(&self) -> usize {
        self.arcs.len()
    }

    /// The arc with id `a`.
    pub fn arc(&self, a: ArcId) -> Arc {
        self.arcs[a]
    }

    /// All arcs, indexed by [`ArcId`].
    pub fn arcs(&self) -> &[Arc] {
        &self.arcs
    }

    /// The flat adjacency, built on first use (`O(n + m)`).
    pub(crate) fn adjacency(&self) -> &Adjacency {
        self.adjacency
            .get_or_init(|| Adjacency::of(self.node_count, &self.arcs))
    }

    /// The arcs incident to `n`, in insertion order (self-loops twice).
    pub fn incident(
        &self,
        n: NodeId,
    ) -> impl ExactSizeIterator<Item = ArcId> + DoubleEndedIterator + Clone + '_ {
        self.adjacency().of_node(n).iter().map(|e| e.arc as ArcId)
    }

    /// Number of arc ends at `n` (a self-loop counts twice).
    pub fn degree(&self, n: NodeId) -> usize {
        self.adjacency().of_node(n).len()
    }

    /// The neighbours of `n`, one entry per incident arc end (in the order
    /// of [`Graph::incident`]).
    pub fn neighbours(
        &self,
        n: NodeId,
    ) -> impl ExactSizeIterator<Item = NodeId> + DoubleEndedIterator + Clone + '_ {
        self.adjacency()
            .of_node(n)
            .iter()
            .map(|e| e.neighbour as NodeId)
    }

    /// True when the graph has no self-loops and no parallel arcs. `O(n + m)`.
    pub fn is_simple(&self) -> bool {
        // last[w] == u: some arc of u already reached w
        let mut last = vec![u32::MAX; self.node_count()];
        let adjacency = self.adjacency();
        for u in 0..self.node_count() {
            for e in adjacency.of_node(u) {
                let w = e.neighbour;
                if w as usize == u || last[w as usize] == u as u32 {
                    return false;
                }
                last[w as usize] = u as u32;
            }
        }
        true
    }

    /// The simple graph underlying this one (self-loops dropped, parallel
    /// arcs merged), together with the multiplicity of each kept arc.
    pub fn simplified(&self) -> (Graph, Vec<usize>) {
        let mut index = std::collections::HashMap::new();
        let mut g = Graph::new(self.node_count());
        let mut mult = Vec::new();
        for a in &self.arcs {
            let [u, v] = a.ends;
            if u == v {
                continue;
            }
            let key = (u.min(v), u.max(v));
            if let Some(&id) = index.get(&key) {
                mult[id] += 1;
            } else {
                let id = g.add_arc(u, v);
                index.insert(key, id);
                mult.push(1);
            }
        }
        (g, mult)
    }

    /// True when every node can reach every other (the empty graph is connected).
    pub fn is_connected(&self) -> bool {
        self.components().1 <= 1
    }

    /// The connected components: for every node the index of its component
    /// (numbered in the order of their smallest nodes), and how many there are.
    pub fn components(&self) -> (Vec<usize>, usize) {
        let n = self.node_count();
        let mut component = vec![usize::MAX; n];
        let mut count = 0;
        let mut stack = Vec::new();
        for s in 0..n {
            if component[s] != usize::MAX {
                continue;
            }
            component[s] = count;
            stack.push(s);
            while let Some(u) = stack.pop() {
                for w in self.neighbours(u) {
                    if component[w] == usize::MAX {
                        component[w] = count;
                        stack.push(w);
                    }
                }
            }
            count += 1;
        }
        (component, count)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multigraph_keeps_parallel_arcs_apart() {
        let g = Graph::from_arcs(3, [(0, 1), (1, 0), (1, 2), (2, 2)]);
        assert_eq!(g.arc_count(), 4);
        assert_eq!(g.degree(1), 3);
        assert_eq!(g.degree(2), 3);
        assert!(!g.is_simple());
        let (s, mult) = g.simplified();
        assert_eq!(s.arc_count(), 2);
        assert_eq!(mult, vec![2, 1]);
        assert!(s.is_simple());
        assert!(g.is_connected());
        assert!(!Graph::new(2).is_connected());
    }

    #[test]
    fn adjacency_follows_changes_and_is_not_part_of_equality() {
        let mut g = Graph::from_arcs(3, [(0, 1), (2, 2), (1, 2)]);
        let fresh = g.clone();
        assert_eq!(g.incident(2).collect::<Vec<_>>(), vec![1, 1, 2]);
        assert_eq!(g.neighbours(2).collect::<Vec<_>>(), vec![2, 2, 1]);
        assert_eq!(g, fresh, "building the adjacency does not change the graph");
        let a = g.add_arc(2, 0);
        assert_eq!(g.incident(2).collect::<Vec<_>>(), vec![1, 1, 2, a]);
        assert_eq!(g.degree(0), 2);
        let v = g.add_node();
        assert_eq!((v, g.degree(v), g.node_count()), (3, 0, 4));
        assert_ne!(g, fresh);
    }
}
