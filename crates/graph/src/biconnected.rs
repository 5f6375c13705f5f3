//! Articulation points, bridges and biconnected components (blocks).
//!
//! One iterative depth-first search (Hopcroft–Tarjan with an arc stack), so
//! the running time is `O(n + m)` and deep graphs (long paths with a million
//! arcs) cannot overflow the call stack. It reads the graph's own flat
//! adjacency, whose entries carry the neighbour's range, keeps the nodes of
//! its path in its frames and asks the processor early for the entries it
//! goes to next; its `u32` arrays come from the crate's scratch pool. Blocks
//! come out sorted, and list their nodes in a given order, without sorting
//! (one pass over the labelled arcs).
//!
//! Conventions for multigraphs:
//! - parallel arcs belong to the same block (two nodes joined by `k ≥ 2`
//!   parallel arcs form one block of `k` arcs, which is not a bridge);
//! - self-loops never matter for connectivity and belong to **no** block (as
//!   in networkx); [`BlockCutTree::self_loops`] lists them;
//! - isolated nodes belong to no block and are never articulation points.

use crate::cache::prefetch;
use crate::graph::{ArcId, Graph, NodeId};
use crate::scratch;

const NONE: usize = usize::MAX;
/// "No node / arc / block" in the `u32` arrays of the search.
const NIL: u32 = u32::MAX;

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

/// Raw result of the search: blocks sorted by their smallest arc (each
/// sorted), plus cut flags.
pub(crate) struct Search {
    pub(crate) blocks: Vec<Vec<ArcId>>,
    pub(crate) is_cut: Vec<bool>,
    /// DFS discovery time of every node (all nodes are discovered).
    pub(crate) disc: Vec<u32>,
}

/// A node on the search's path from the root: what the search reads and
/// updates of it while it is there, kept in the frame so that it stays in
/// the cache (only the discovery times are looked up at random).
struct Frame {
    node: u32,
    /// The tree arc from its parent (`NIL` at a root).
    parent_arc: u32,
    /// Next and end of its range of adjacency entries.
    next: u32,
    end: u32,
    /// Its discovery time and lowpoint.
    disc: u32,
    low: u32,
}

/// One iterative DFS over every connected component. With `want_blocks`
/// false only the cut flags are computed.
///
/// Node and arc ids are kept as `u32` (as in the planarity test): graphs
/// with 2³² arc ends would not fit in memory anyway.
fn search(g: &Graph, want_blocks: bool) -> Search {
    let n = g.node_count();
    let m = g.arc_count();
    let flat = g.adjacency();
    let (start, adj) = (&flat.start, &flat.entries);
    // discovery time of every node, NIL until discovered
    let mut disc = vec![NIL; n];
    let mut is_cut = vec![false; n];
    // block_of[a]: index (in discovery order) of the block of arc a
    let mut block_of = scratch::take(if want_blocks { m } else { 0 }, NIL);
    let mut block_count = 0u32;
    let mut arc_stack = scratch::take(m, 0);
    arc_stack.clear();
    let mut frames: Vec<Frame> = Vec::with_capacity(n);
    let mut time = 0u32;
    for root in 0..n {
        if disc[root] != NIL {
            continue;
        }
        disc[root] = time;
        let mut root_children = 0usize;
        frames.push(Frame {
            node: root as u32,
            parent_arc: NIL,
            next: start[root],
            end: start[root + 1],
            disc: time,
            low: time,
        });
        time += 1;
        while let Some(frame) = frames.last_mut() {
            if frame.next < frame.end {
                let e = adj[frame.next as usize];
                frame.next += 1;
                if e.arc == frame.parent_arc || e.neighbour == frame.node {
                    // the tree arc just come down, or a self-loop (in no block)
                    continue;
                }
                let w = e.neighbour as usize;
                let dw = disc[w];
                if dw == NIL {
                    disc[w] = time;
                    arc_stack.push(e.arc);
                    if frame.node as usize == root {
                        root_children += 1;
                    }
                    // w's entries are read next, and where they lead: start
                    // fetching the neighbours' entries and discovery times
                    for x in &adj[e.neighbour_start as usize..e.neighbour_end as usize] {
                        prefetch(&adj[x.neighbour_start as usize]);
                        prefetch(&disc[x.neighbour as usize]);
                    }
                    frames.push(Frame {
                        node: e.neighbour,
                        parent_arc: e.arc,
                        next: e.neighbour_start,
                        end: e.neighbour_end,
                        disc: time,
                        low: time,
                    });
                    time += 1;
                } else if dw < frame.disc {
                    // Back arc to an ancestor (or a parallel arc to the parent).
                    arc_stack.push(e.arc);
                    frame.low = frame.low.min(dw);
                }
                continue;
            }
            let Frame {
                parent_arc, low, ..
            } = frames.pop().expect("the loop saw a frame");
            let Some(parent) = frames.last_mut() else {
                continue;
            };
            parent.low = parent.low.min(low);
            if low >= parent.disc {
                if parent.node as usize != root {
                    is_cut[parent.node as usize] = true;
                }
                while let Some(a) = arc_stack.pop() {
                    if want_blocks {
                        block_of[a as usize] = block_count;
                    }
                    if a == parent_arc {
                        break;
                    }
                }
                block_count += 1;
            }
        }
        if root_children >= 2 {
            is_cut[root] = true;
        }
    }
    let blocks = if want_blocks {
        blocks_by_smallest_arc(&block_of, block_count as usize)
    } else {
        Vec::new()
    };
    scratch::give(block_of);
    scratch::give(arc_stack);
    Search {
        blocks,
        is_cut,
        disc,
    }
}

/// Groups arcs by block label in one pass over the arcs: every block comes
/// out sorted and the blocks in the order of their smallest arc, without
/// sorting (arcs labelled [`NIL`] belong to no block).
fn blocks_by_smallest_arc(block_of: &[u32], count: usize) -> Vec<Vec<ArcId>> {
    let mut size = vec![0u32; count];
    for &b in block_of {
        if b != NIL {
            size[b as usize] += 1;
        }
    }
    // rank[b]: position of block b in the output
    let mut rank = vec![NIL; count];
    let mut blocks: Vec<Vec<ArcId>> = Vec::with_capacity(count);
    for (a, &b) in block_of.iter().enumerate() {
        if b == NIL {
            continue;
        }
        let r = &mut rank[b as usize];
        if *r == NIL {
            *r = blocks.len() as u32;
            blocks.push(Vec::with_capacity(size[b as usize] as usize));
        }
        blocks[*r as usize].push(a);
    }
    blocks
}

/// The articulation points of `g` (nodes whose removal increases the number
/// of connected components), sorted. `O(n + m)`.
pub fn articulation_points(g: &Graph) -> Vec<NodeId> {
    let s = search(g, false);
    (0..g.node_count()).filter(|&v| s.is_cut[v]).collect()
}

/// The biconnected components (blocks) of `g`, each as its sorted list of
/// arcs. A bridge is a component of one arc; parallel arcs share a block;
/// self-loops and isolated nodes are in no component. Components are sorted
/// by their smallest arc. `O(n + m)`.
pub fn biconnected_components(g: &Graph) -> Vec<Vec<ArcId>> {
    search(g, true).blocks
}

/// One block search with everything it finds: the blocks as
/// [`biconnected_components`] gives them, the cut flags, and the discovery
/// time of every node (numbering a block's nodes by it makes later searches
/// of the block walk memory in order). For callers that need more than one
/// of these, so that the graph is searched once.
pub(crate) fn block_search(g: &Graph) -> Search {
    search(g, true)
}

/// The nodes of every block, each list in the order in which the nodes come
/// in `order` (which must list every node of `g` once). `O(n + m)`: no
/// sorting, one pass over the blocks' arcs and one over `order`.
pub(crate) fn block_nodes_in_order(
    g: &Graph,
    blocks: &[Vec<ArcId>],
    order: impl Iterator<Item = NodeId>,
) -> Vec<Vec<NodeId>> {
    let n = g.node_count();
    // (node, block) memberships, each once, then grouped by node (CSR)
    let mut stamp = vec![NONE; n];
    let mut count = vec![0u32; n + 1];
    let mut members: Vec<(u32, u32)> = Vec::new();
    for (b, block) in blocks.iter().enumerate() {
        for &a in block {
            for v in g.arc(a).ends {
                if stamp[v] != b {
                    stamp[v] = b;
                    count[v + 1] += 1;
                    members.push((v as u32, b as u32));
                }
            }
        }
    }
    for v in 0..n {
        count[v + 1] += count[v];
    }
    let mut sizes = vec![0usize; blocks.len()];
    let mut blocks_of = vec![0u32; members.len()];
    for &(v, b) in &members {
        let slot = &mut count[v as usize];
        blocks_of[*slot as usize] = b;
        *slot += 1;
        sizes[b as usize] += 1;
    }
    // count[v] is now the end of v's range, count[v - 1] its start
    let mut out: Vec<Vec<NodeId>> = sizes.into_iter().map(Vec::with_capacity).collect();
    for v in order {
        let begin = if v == 0 { 0 } else { count[v - 1] as usize };
        for &b in &blocks_of[begin..count[v] as usize] {
            out[b as usize].push(v);
        }
    }
    out
}

/// The bridges of `g`: arcs whose removal disconnects their two ends (a
/// block of exactly one arc), sorted.
pub fn bridges(g: &Graph) -> Vec<ArcId> {
    // blocks come in the order of their smallest arc, so bridges come sorted
    search(g, true)
        .blocks
        .into_iter()
        .filter(|b| b.len() == 1)
        .map(|b| b[0])
        .collect()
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
        let s = search(g, true);
        Self::of_blocks(g, s.blocks, &s.is_cut)
    }

    /// The tree from a block search's blocks and cut flags.
    pub(crate) fn of_blocks(g: &Graph, blocks: Vec<Vec<ArcId>>, is_cut: &[bool]) -> Self {
        let n = g.node_count();
        let block_nodes = block_nodes_in_order(g, &blocks, 0..n);
        let mut edges = Vec::new();
        for (i, nodes) in block_nodes.iter().enumerate() {
            for &v in nodes {
                if is_cut[v] {
                    edges.push((i, v));
                }
            }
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
            cut_nodes: (0..n).filter(|&v| is_cut[v]).collect(),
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
        assert_eq!(t.block_nodes, vec![vec![0, 1, 2], vec![2, 3, 4]]);
        let reversed = block_nodes_in_order(&g, &t.blocks, (0..5).rev());
        assert_eq!(reversed, vec![vec![2, 1, 0], vec![4, 3, 2]]);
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
