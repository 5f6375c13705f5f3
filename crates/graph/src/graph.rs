//! The undirected multigraph that every algorithm of this crate works on.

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
/// Invariant: `adjacency[n]` lists, in insertion order, every arc incident to
/// `n` (a self-loop is listed twice).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Graph {
    arcs: Vec<Arc>,
    adjacency: Vec<Vec<ArcId>>,
}

impl Graph {
    /// A graph with `n` nodes and no arcs.
    pub fn new(n: usize) -> Self {
        Graph {
            arcs: Vec::new(),
            adjacency: vec![Vec::new(); n],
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
        self.adjacency.push(Vec::new());
        self.adjacency.len() - 1
    }

    /// Adds an arc between `u` and `v` and returns its id.
    ///
    /// # Panics
    /// If `u` or `v` is not a node of the graph.
    pub fn add_arc(&mut self, u: NodeId, v: NodeId) -> ArcId {
        assert!(
            u < self.adjacency.len() && v < self.adjacency.len(),
            "arc ({u}, {v}) names a node outside 0..{}",
            self.adjacency.len()
        );
        let id = self.arcs.len();
        self.arcs.push(Arc { ends: [u, v] });
        self.adjacency[u].push(id);
        self.adjacency[v].push(id);
        id
    }

    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.adjacency.len()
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

    /// The arcs incident to `n`, in insertion order (self-loops twice).
    pub fn incident(&self, n: NodeId) -> &[ArcId] {
        &self.adjacency[n]
    }

    /// Number of arc ends at `n` (a self-loop counts twice).
    pub fn degree(&self, n: NodeId) -> usize {
        self.adjacency[n].len()
    }

    /// The neighbours of `n`, one entry per incident arc end.
    pub fn neighbours(&self, n: NodeId) -> impl Iterator<Item = NodeId> + '_ {
        self.adjacency[n]
            .iter()
            .map(move |&a| self.arcs[a].other(n))
    }

    /// True when the graph has no self-loops and no parallel arcs. `O(n + m)`.
    pub fn is_simple(&self) -> bool {
        // last[w] == u: some arc of u already reached w
        let mut last = vec![usize::MAX; self.node_count()];
        for (u, incident) in self.adjacency.iter().enumerate() {
            for &a in incident {
                let w = self.arcs[a].other(u);
                if w == u || last[w] == u {
                    return false;
                }
                last[w] = u;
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
            match index.get(&key) {
                Some(&id) => mult[id] += 1,
                None => {
                    let id = g.add_arc(u, v);
                    index.insert(key, id);
                    mult.push(1);
                }
            }
        }
        (g, mult)
    }

    /// True when every node can reach every other (the empty graph is connected).
    pub fn is_connected(&self) -> bool {
        let n = self.node_count();
        if n == 0 {
            return true;
        }
        let mut seen = vec![false; n];
        let mut stack = vec![0];
        seen[0] = true;
        let mut count = 1;
        while let Some(u) = stack.pop() {
            for w in self.neighbours(u) {
                if !seen[w] {
                    seen[w] = true;
                    count += 1;
                    stack.push(w);
                }
            }
        }
        count == n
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
}
