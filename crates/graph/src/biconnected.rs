//! Articulation points, bridges and biconnected components (blocks).
//!
//! One iterative depth-first search (Hopcroft–Tarjan with an arc stack), so
//! the running time is `O(n + m)` and deep graphs (long paths with a million
//! arcs) cannot overflow the call stack.
//!
//! Conventions for multigraphs:
//! - parallel arcs belong to the same block (two nodes joined by `k ≥ 2`
//!   parallel arcs form one block of `k` arcs, which is not a bridge);
//! - self-loops never matter for connectivity and belong to **no** block (as
//!   in networkx); [`BlockCutTree::self_loops`] lists them;
//! - isolated nodes belong to no block and are never articulation points.

use crate::graph::{ArcId, Graph, NodeId};

const NONE: usize = usize::MAX;

/// The blocks of a graph together with its articulation points: the
/// bipartite block–cut tree (a forest when the graph is disconnected).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BlockCutTree {
    /// Arcs of each block, sorted by [`ArcId`]. A bridge is a block of one arc.
    pub blocks: Vec<Vec<ArcId>>,
    /// Nodes of each block, sorted.
    pub block_nodes: Vec<Vec<NodeId>>,
    /// The articulation points (cut nodes), sorted.
    pub cut_nodes: Vec<NodeId>,
    /// Tree edges `(block index, cut node)`: the cut node lies in the block.
    pub edges: Vec<(usize, NodeId)>,
    /// Self-loop arcs, which belong to no block.
    pub self_loops: Vec<ArcId>,
}

/// Raw result of the search: blocks in discovery order, plus cut flags.
struct Search {
    blocks: Vec<Vec<ArcId>>,
    is_cut: Vec<bool>,
}

/// One iterative DFS over every connected component.
fn search(g: &Graph) -> Search {
    let n = g.node_count();
    let mut disc = vec![NONE; n];
    let mut low = vec![0usize; n];
    let mut is_cut = vec![false; n];
    let mut blocks = Vec::new();
    let mut arc_stack: Vec<ArcId> = Vec::new();
    // Frame: node, arc to the parent (NONE at a root), next incidence index.
    let mut frames: Vec<(NodeId, ArcId, usize)> = Vec::new();
    let mut time = 0usize;
    for root in 0..n {
        if disc[root] != NONE {
            continue;
        }
        disc[root] = time;
        low[root] = time;
        time += 1;
        let mut root_children = 0usize;
        frames.push((root, NONE, 0));
        while let Some(frame) = frames.last_mut() {
            let (v, parent_arc, idx) = *frame;
            let inc = g.incident(v);
            if idx < inc.len() {
                frame.2 += 1;
                let a = inc[idx];
                if a == parent_arc {
                    continue;
                }
                let w = g.arc(a).other(v);
                if w == v {
                    continue; // self-loop
                }
                if disc[w] == NONE {
                    arc_stack.push(a);
                    disc[w] = time;
                    low[w] = time;
                    time += 1;
                    if v == root {
                        root_children += 1;
                    }
                    frames.push((w, a, 0));
                } else if disc[w] < disc[v] {
                    // Back arc to an ancestor (or a parallel arc to the parent).
                    arc_stack.push(a);
                    low[v] = low[v].min(disc[w]);
                }
                continue;
            }
            frames.pop();
            if parent_arc == NONE {
                continue;
            }
            let p = g.arc(parent_arc).other(v);
            low[p] = low[p].min(low[v]);
            if low[v] >= disc[p] {
                if p != root {
                    is_cut[p] = true;
                }
                let mut block = Vec::new();
                while let Some(a) = arc_stack.pop() {
                    block.push(a);
                    if a == parent_arc {
                        break;
                    }
                }
                block.sort_unstable();
                blocks.push(block);
            }
        }
        if root_children >= 2 {
            is_cut[root] = true;
        }
    }
    Search { blocks, is_cut }
}

/// The articulation points of `g` (nodes whose removal increases the number
/// of connected components), sorted. `O(n + m)`.
pub fn articulation_points(g: &Graph) -> Vec<NodeId> {
    let s = search(g);
    (0..g.node_count()).filter(|&v| s.is_cut[v]).collect()
}

/// The biconnected components (blocks) of `g`, each as its sorted list of
/// arcs. A bridge is a component of one arc; parallel arcs share a block;
/// self-loops and isolated nodes are in no component. Components are sorted
/// by their smallest arc. `O(n + m)` (plus sorting the arc lists).
pub fn biconnected_components(g: &Graph) -> Vec<Vec<ArcId>> {
    let mut blocks = search(g).blocks;
    blocks.sort_unstable_by_key(|b| b[0]);
    blocks
}

/// The bridges of `g`: arcs whose removal disconnects their two ends (a
/// block of exactly one arc), sorted.
pub fn bridges(g: &Graph) -> Vec<ArcId> {
    let mut out: Vec<ArcId> = search(g)
        .blocks
        .into_iter()
        .filter(|b| b.len() == 1)
        .map(|b| b[0])
        .collect();
    out.sort_unstable();
    out
}

/// True when `g` is connected, has at least two nodes and no articulation
/// point (the usual definition, under which a single arc `K2` is
/// biconnected). Self-loops and parallel arcs are allowed and ignored.
pub fn is_biconnected(g: &Graph) -> bool {
    g.node_count() >= 2 && g.is_connected() && articulation_points(g).is_empty()
}

impl BlockCutTree {
    /// Builds the block–cut tree of `g` in `O(n + m)`.
    pub fn new(g: &Graph) -> Self {
        let s = search(g);
        let mut blocks = s.blocks;
        blocks.sort_unstable_by_key(|b| b[0]);
        let n = g.node_count();
        let mut stamp = vec![NONE; n];
        let mut block_nodes = Vec::with_capacity(blocks.len());
        let mut edges = Vec::new();
        for (i, block) in blocks.iter().enumerate() {
            let mut nodes = Vec::new();
            for &a in block {
                for v in g.arc(a).ends {
                    if stamp[v] != i {
                        stamp[v] = i;
                        nodes.push(v);
                    }
                }
            }
            nodes.sort_unstable();
            for &v in &nodes {
                if s.is_cut[v] {
                    edges.push((i, v));
                }
            }
            block_nodes.push(nodes);
        }
        let self_loops = (0..g.arc_count())
            .filter(|&a| {
                let [u, v] = g.arc(a).ends;
                u == v
            })
            .collect();
        BlockCutTree {
            blocks,
            block_nodes,
            cut_nodes: (0..n).filter(|&v| s.is_cut[v]).collect(),
            edges,
            self_loops,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_triangles_sharing_a_node() {
        let g = Graph::from_arcs(5, [(0, 1), (1, 2), (2, 0), (2, 3), (3, 4), (4, 2)]);
        assert_eq!(articulation_points(&g), vec![2]);
        assert_eq!(
            biconnected_components(&g),
            vec![vec![0, 1, 2], vec![3, 4, 5]]
        );
        assert!(bridges(&g).is_empty());
        let t = BlockCutTree::new(&g);
        assert_eq!(t.edges, vec![(0, 2), (1, 2)]);
    }

    #[test]
    fn parallel_arcs_and_loops() {
        let g = Graph::from_arcs(3, [(0, 1), (1, 0), (1, 2), (2, 2)]);
        assert_eq!(articulation_points(&g), vec![1]);
        assert_eq!(biconnected_components(&g), vec![vec![0, 1], vec![2]]);
        assert_eq!(bridges(&g), vec![2]);
        assert_eq!(BlockCutTree::new(&g).self_loops, vec![3]);
        assert!(is_biconnected(&Graph::from_arcs(2, [(0, 1)])));
        assert!(!is_biconnected(&Graph::from_arcs(3, [(0, 1)])));
    }
}
