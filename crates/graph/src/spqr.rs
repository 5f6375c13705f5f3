//! Triconnected components and SPQR trees of biconnected multigraphs.
//!
//! The decomposition is computed in linear time by the algorithm of Hopcroft
//! and Tarjan (1973) as corrected by Gutwenger and Mutzel (2001), with every
//! depth-first search written iteratively (see the private `tric` module).
//!
//! An [`SpqrTree`] has one node per triconnected component:
//! - **S** (series): the skeleton is a cycle (≥ 3 arcs);
//! - **P** (parallel): the skeleton is a bond, two nodes and ≥ 3 parallel arcs;
//! - **R** (rigid): the skeleton is a simple triconnected graph.
//!
//! Every skeleton arc is either *real* (an arc of the input graph) or
//! *virtual*; the two virtual arcs of a tree edge join the same two poles and
//! gluing all skeletons along them (then dropping them) gives back the input
//! graph ([`SpqrTree::rebuild`]). No two S-nodes and no two P-nodes are
//! adjacent, so the tree is the unique one of the graph.
//!
//! Degenerate cases: a graph with exactly two nodes joined by `k ≥ 1`
//! parallel arcs gives one P-node with `k` real arcs (so `k < 3` occurs only
//! there); this is also how a bridge appears in
//! [`triconnected_components`].

mod tric;

use crate::biconnected::BlockCutTree;
use crate::graph::{ArcId, Graph, NodeId};
use serde::Serialize;
use steinitz_base::DisjointSets;
use tric::CompKind;

/// Why an SPQR tree could not be built.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SpqrError {
    /// SPQR trees need at least two nodes.
    #[error("the graph has {0} node(s); an SPQR tree needs at least 2")]
    TooFewNodes(usize),
    /// Self-loops are not allowed (remove them first).
    #[error("arc {arc} is a self-loop at node {node}; SPQR trees need a loop-free multigraph")]
    SelfLoop {
        /// The offending arc.
        arc: ArcId,
        /// Its node.
        node: NodeId,
    },
    /// Some node cannot be reached from node 0.
    #[error("the graph is not connected: node {0} cannot be reached from node 0")]
    NotConnected(NodeId),
    /// The graph has an articulation point.
    #[error("the graph is not biconnected: node {0} is an articulation point")]
    NotBiconnected(NodeId),
}

/// The kind of an SPQR-tree node.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize)]
pub enum SpqrKind {
    /// Series: the skeleton is a cycle.
    S,
    /// Parallel: the skeleton is a bond (two nodes, parallel arcs).
    P,
    /// Rigid: the skeleton is a simple triconnected graph.
    R,
}

/// What a skeleton arc stands for.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SkeletonArc {
    /// An arc of the original graph.
    Real(ArcId),
    /// A virtual arc, one half of the tree edge with this index in
    /// [`SpqrTree::edges`].
    Virtual {
        /// Index of the tree edge.
        tree_edge: usize,
    },
}

/// The skeleton of an SPQR-tree node: a small multigraph over local node ids
/// `0..nodes.len()`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Skeleton {
    /// The skeleton graph (local ids). For S-nodes the arcs are listed in
    /// cyclic order around the cycle.
    pub graph: Graph,
    /// Original [`NodeId`] of each local node.
    pub nodes: Vec<NodeId>,
    /// Meaning of each local arc (same index as in `graph`).
    pub arcs: Vec<SkeletonArc>,
}

/// One node of an SPQR tree.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpqrNode {
    /// S, P or R.
    pub kind: SpqrKind,
    /// Its skeleton.
    pub skeleton: Skeleton,
}

/// An edge of an SPQR tree: a pair of twin virtual arcs in two skeletons.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SpqrTreeEdge {
    /// The two tree nodes (indices into [`SpqrTree::nodes`]).
    pub nodes: [usize; 2],
    /// The local arc id of the virtual arc in each of the two skeletons.
    /// Both arcs have the same orientation: local end `k` of one is glued
    /// to local end `k` of the other.
    pub arcs: [ArcId; 2],
    /// The separation pair (original node ids), in arc orientation.
    pub poles: [NodeId; 2],
}

/// Counts describing an SPQR tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct SpqrSummary {
    /// Number of S-nodes.
    pub s_nodes: usize,
    /// Number of P-nodes.
    pub p_nodes: usize,
    /// Number of R-nodes.
    pub r_nodes: usize,
    /// Number of tree edges, i.e. of twin pairs of virtual arcs.
    pub virtual_edges: usize,
}

/// The SPQR tree of a biconnected multigraph (or of one block of a graph).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct SpqrTree {
    /// The tree nodes.
    pub nodes: Vec<SpqrNode>,
    /// The tree edges.
    pub edges: Vec<SpqrTreeEdge>,
    /// Node count of the graph the tree was computed from.
    original_node_count: usize,
}

/// The SPQR tree of one block of a general graph (see
/// [`triconnected_components`]).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct BlockSpqr {
    /// The arcs of the block, sorted.
    pub arcs: Vec<ArcId>,
    /// The SPQR tree of the block (original node and arc ids).
    pub tree: SpqrTree,
}

/// Checks the preconditions of [`spqr_tree`].
fn check_biconnected(g: &Graph) -> Result<(), SpqrError> {
    let n = g.node_count();
    if n < 2 {
        return Err(SpqrError::TooFewNodes(n));
    }
    for (a, arc) in g.arcs().iter().enumerate() {
        if arc.ends[0] == arc.ends[1] {
            return Err(SpqrError::SelfLoop {
                arc: a,
                node: arc.ends[0],
            });
        }
    }
    let mut seen = vec![false; n];
    let mut stack = vec![0];
    seen[0] = true;
    while let Some(u) = stack.pop() {
        for w in g.neighbours(u) {
            if !seen[w] {
                seen[w] = true;
                stack.push(w);
            }
        }
    }
    if let Some(v) = seen.iter().position(|&s| !s) {
        return Err(SpqrError::NotConnected(v));
    }
    if let Some(&v) = crate::biconnected::articulation_points(g).first() {
        return Err(SpqrError::NotBiconnected(v));
    }
    Ok(())
}

/// The SPQR tree of a biconnected loop-free multigraph with at least two
/// nodes, in `O(n + m)` time. Errors name the violated precondition.
pub fn spqr_tree(g: &Graph) -> Result<SpqrTree, SpqrError> {
    check_biconnected(g)?;
    let n = g.node_count();
    let arcs: Vec<[usize; 2]> = g.arcs().iter().map(|a| a.ends).collect();
    let node_map: Vec<NodeId> = (0..n).collect();
    let arc_map: Vec<ArcId> = (0..arcs.len()).collect();
    Ok(tree_of_block(n, &arcs, &node_map, &arc_map))
}

/// SPQR tree of a biconnected loop-free block given in local ids, mapped
/// back to original ids through `node_map` and `arc_map`.
fn tree_of_block(
    original_node_count: usize,
    arcs: &[[usize; 2]],
    node_map: &[NodeId],
    arc_map: &[ArcId],
) -> SpqrTree {
    let n = node_map.len();
    let m = arcs.len();
    let (ends, comps) = if n <= 2 {
        (
            arcs.to_vec(),
            vec![(CompKind::Bond, (0..m).collect::<Vec<_>>())],
        )
    } else {
        let c = tric::triconnected_components(n, arcs);
        (c.ends, c.comps)
    };
    assemble(original_node_count, &ends, comps, m, node_map, arc_map)
}

/// Turns components over working edges (the first `m` real) into a tree.
fn assemble(
    original_node_count: usize,
    ends: &[[usize; 2]],
    comps: Vec<(CompKind, Vec<usize>)>,
    m: usize,
    node_map: &[NodeId],
    arc_map: &[ArcId],
) -> SpqrTree {
    const NIL: usize = usize::MAX;
    let n = node_map.len();
    let mut local = vec![NIL; n];
    let mut stamp = vec![NIL; n];
    let (mut cyc_local, mut cyc_stamp) = (vec![NIL; n], vec![NIL; n]);
    // For each virtual edge: first (tree node, local arc) seen, and tree edge.
    let mut half: Vec<(usize, usize)> = vec![(NIL, NIL); ends.len().saturating_sub(m)];
    let mut tree_edge_of = vec![NIL; ends.len().saturating_sub(m)];
    let mut nodes = Vec::with_capacity(comps.len());
    let mut edges: Vec<SpqrTreeEdge> = Vec::new();
    for (ti, (kind, mut list)) in comps.into_iter().enumerate() {
        if kind == CompKind::Polygon {
            list = cyclic_order(ends, &list, &mut cyc_local, &mut cyc_stamp, ti);
        }
        let mut sk_nodes = Vec::new();
        let mut sk_arcs = Vec::with_capacity(list.len());
        let mut sk_ends = Vec::with_capacity(list.len());
        let tag = ti;
        for &e in &list {
            let mut le = [0usize; 2];
            for (k, &x) in ends[e].iter().enumerate() {
                if stamp[x] != tag {
                    stamp[x] = tag;
                    local[x] = sk_nodes.len();
                    sk_nodes.push(node_map[x]);
                }
                le[k] = local[x];
            }
            sk_ends.push((le[0], le[1]));
            let la = sk_arcs.len();
            if e < m {
                sk_arcs.push(SkeletonArc::Real(arc_map[e]));
            } else {
                let vi = e - m;
                if half[vi].0 == NIL {
                    half[vi] = (ti, la);
                    let id = edges.len();
                    tree_edge_of[vi] = id;
                    edges.push(SpqrTreeEdge {
                        nodes: [ti, NIL],
                        arcs: [la, NIL],
                        poles: [node_map[ends[e][0]], node_map[ends[e][1]]],
                    });
                } else {
                    let id = tree_edge_of[vi];
                    edges[id].nodes[1] = ti;
                    edges[id].arcs[1] = la;
                }
                sk_arcs.push(SkeletonArc::Virtual {
                    tree_edge: tree_edge_of[vi],
                });
            }
        }
        let kind = match kind {
            CompKind::Bond => SpqrKind::P,
            CompKind::Polygon => SpqrKind::S,
            CompKind::Triconnected => SpqrKind::R,
        };
        nodes.push(SpqrNode {
            kind,
            skeleton: Skeleton {
                graph: Graph::from_arcs(sk_nodes.len(), sk_ends),
                nodes: sk_nodes,
                arcs: sk_arcs,
            },
        });
    }
    SpqrTree {
        nodes,
        edges,
        original_node_count,
    }
}

/// Reorders the edges of a polygon so that consecutive edges share a node.
fn cyclic_order(
    ends: &[[usize; 2]],
    list: &[usize],
    local: &mut [usize],
    stamp: &mut [usize],
    tag: usize,
) -> Vec<usize> {
    const NIL: usize = usize::MAX;
    // For each node of the polygon: its (up to) two edges.
    let mut slots: Vec<[usize; 2]> = Vec::with_capacity(list.len());
    for &e in list {
        for &x in &ends[e] {
            if stamp[x] != tag {
                stamp[x] = tag;
                local[x] = slots.len();
                slots.push([NIL, NIL]);
            }
            let s = &mut slots[local[x]];
            if s[0] == NIL {
                s[0] = e;
            } else {
                s[1] = e;
            }
        }
    }
    let mut out = Vec::with_capacity(list.len());
    let mut e = list[0];
    let mut at = ends[e][1];
    for _ in 0..list.len() {
        out.push(e);
        let s = slots[local[at]];
        let next = if s[0] == e { s[1] } else { s[0] };
        if next == NIL {
            return list.to_vec(); // not a cycle: keep the order as found
        }
        at = if ends[next][0] == at {
            ends[next][1]
        } else {
            ends[next][0]
        };
        e = next;
    }
    if out[0] != e {
        return list.to_vec();
    }
    out
}

impl SpqrTree {
    /// Node count of the graph the tree was computed from (node ids in the
    /// skeletons are below this).
    pub fn original_node_count(&self) -> usize {
        self.original_node_count
    }

    /// Numbers of S-, P- and R-nodes and of tree edges.
    pub fn summary(&self) -> SpqrSummary {
        let count = |k| self.nodes.iter().filter(|n| n.kind == k).count();
        SpqrSummary {
            s_nodes: count(SpqrKind::S),
            p_nodes: count(SpqrKind::P),
            r_nodes: count(SpqrKind::R),
            virtual_edges: self.edges.len(),
        }
    }

    /// The tree neighbours of tree node `t`, with the connecting tree edge.
    pub fn neighbours(&self, t: usize) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.nodes[t]
            .skeleton
            .arcs
            .iter()
            .filter_map(move |a| match *a {
                SkeletonArc::Virtual { tree_edge } => {
                    let [x, y] = self.edges[tree_edge].nodes;
                    Some((if x == t { y } else { x }, tree_edge))
                }
                SkeletonArc::Real(_) => None,
            })
    }

    /// Glues the skeletons along twin virtual arcs, without looking at the
    /// stored original node ids: returns the glued graph (one node per class
    /// of identified skeleton nodes, real arcs in increasing [`ArcId`] order,
    /// virtual arcs dropped) and, for each of its nodes, the original ids
    /// recorded for the skeleton nodes of that class (sorted, deduplicated;
    /// exactly one id per class when the tree is correct).
    pub fn rebuild_unlabelled(&self) -> (Graph, Vec<Vec<NodeId>>) {
        let mut base = Vec::with_capacity(self.nodes.len());
        let mut total = 0;
        for node in &self.nodes {
            base.push(total);
            total += node.skeleton.nodes.len();
        }
        // classes of skeleton nodes; numbered below by first appearance, so
        // which member names a class does not matter
        let mut sets = DisjointSets::new(total);
        for te in &self.edges {
            let [t0, t1] = te.nodes;
            let e0 = self.nodes[t0].skeleton.graph.arc(te.arcs[0]).ends;
            let e1 = self.nodes[t1].skeleton.graph.arc(te.arcs[1]).ends;
            for k in 0..2 {
                sets.union(base[t0] + e0[k], base[t1] + e1[k]);
            }
        }
        let mut class = vec![usize::MAX; total];
        let mut labels: Vec<Vec<NodeId>> = Vec::new();
        for (t, node) in self.nodes.iter().enumerate() {
            for (l, &orig) in node.skeleton.nodes.iter().enumerate() {
                let r = sets.find(base[t] + l);
                if class[r] == usize::MAX {
                    class[r] = labels.len();
                    labels.push(Vec::new());
                }
                labels[class[r]].push(orig);
            }
        }
        for l in &mut labels {
            l.sort_unstable();
            l.dedup();
        }
        let mut real: Vec<(ArcId, usize, usize)> = Vec::new();
        for (t, node) in self.nodes.iter().enumerate() {
            for (la, a) in node.skeleton.arcs.iter().enumerate() {
                if let SkeletonArc::Real(id) = *a {
                    let [u, v] = node.skeleton.graph.arc(la).ends;
                    let cu = class[sets.find(base[t] + u)];
                    let cv = class[sets.find(base[t] + v)];
                    real.push((id, cu, cv));
                }
            }
        }
        real.sort_unstable();
        let g = Graph::from_arcs(labels.len(), real.iter().map(|&(_, u, v)| (u, v)));
        (g, labels)
    }

    /// The graph obtained by gluing all skeletons along their twin virtual
    /// arcs and dropping the virtual arcs, on the original node ids
    /// `0..original_node_count()`; its arcs are the real arcs in increasing
    /// [`ArcId`] order (so for a tree from [`spqr_tree`] arc `i` is the
    /// original arc `i`). Nodes are named by the id recorded in the
    /// skeletons (the smallest one, should a class carry several).
    pub fn rebuild(&self) -> Graph {
        let (g, labels) = self.rebuild_unlabelled();
        let mut out = Graph::new(self.original_node_count);
        for arc in g.arcs() {
            let [u, v] = arc.ends;
            out.add_arc(labels[u][0], labels[v][0]);
        }
        out
    }

    /// The poles of every tree edge as `(min, max)` pairs, sorted and
    /// deduplicated (see [`separation_pairs`]).
    pub fn virtual_pairs(&self) -> Vec<(NodeId, NodeId)> {
        let mut out: Vec<(NodeId, NodeId)> = self
            .edges
            .iter()
            .map(|e| {
                let [a, b] = e.poles;
                (a.min(b), a.max(b))
            })
            .collect();
        out.sort_unstable();
        out.dedup();
        out
    }
}

/// The separation pairs found by the decomposition: the poles of the
/// virtual edges of the SPQR trees of all blocks of `g` (for a biconnected
/// graph: of its one SPQR tree, i.e. [`SpqrTree::virtual_pairs`]), as
/// `(min, max)`, sorted and deduplicated. Self-loops are ignored. `O(n + m)`
/// plus sorting.
///
/// For a simple biconnected graph every returned pair is a vertex separator
/// (removing both nodes disconnects the graph), and the graph has a
/// separation pair iff this list is non-empty or its tree is a single
/// S-node with ≥ 4 nodes. Not listed: pairs of non-adjacent nodes of one
/// S-node skeleton (a cycle of length `k` has `k(k-3)/2` of them). For a
/// multigraph a returned pair may be two nodes joined by parallel arcs
/// (a separation pair in the Hopcroft–Tarjan multigraph sense only). For a
/// graph that is not biconnected the pairs are those inside its blocks
/// (articulation points are not pairs and are not reported here).
pub fn separation_pairs(g: &Graph) -> Vec<(NodeId, NodeId)> {
    separation_pairs_of(&triconnected_components(g))
}

/// [`separation_pairs`] read off SPQR trees already at hand (as
/// [`triconnected_components`] or [`block_cut_spqr`] give them).
pub fn separation_pairs_of(blocks: &[BlockSpqr]) -> Vec<(NodeId, NodeId)> {
    let mut out: Vec<(NodeId, NodeId)> =
        blocks.iter().flat_map(|b| b.tree.virtual_pairs()).collect();
    out.sort_unstable();
    out.dedup();
    out
}

/// True when `g` is 3-vertex-connected: at least 4 nodes, connected, and
/// still connected after removing any one or two nodes. Parallel arcs and
/// self-loops are ignored (only the underlying simple graph counts), so
/// `K4` is the smallest triconnected graph and graphs with ≤ 3 nodes never
/// are. `O(n + m)`.
pub fn is_triconnected(g: &Graph) -> bool {
    let n = g.node_count();
    if n < 4 {
        return false;
    }
    // the underlying simple graph, in linear time (the graph itself when simple)
    let simple;
    let s = if g.is_simple() {
        g
    } else {
        let pairs = crate::planarity::simple_of(g).edges;
        simple = Graph::from_arcs(n, pairs.iter().map(|&(u, v)| (u as usize, v as usize)));
        &simple
    };
    if check_biconnected(s).is_err() {
        return false;
    }
    let arcs: Vec<[usize; 2]> = s.arcs().iter().map(|a| a.ends).collect();
    let c = tric::triconnected_components(n, &arcs);
    c.comps.len() == 1 && c.comps[0].0 == CompKind::Triconnected
}

/// The triconnected components of an arbitrary graph: one SPQR tree per
/// biconnected component (block), in the order of
/// [`biconnected_components`](crate::biconnected::biconnected_components). Self-loops are ignored (they belong to no
/// block); a bridge gives a tree of one P-node with a single real arc, a
/// block of two nodes and `k` parallel arcs one P-node with `k` arcs.
pub fn triconnected_components(g: &Graph) -> Vec<BlockSpqr> {
    let s = crate::biconnected::block_search(g);
    triconnected_components_of_blocks(g, s.blocks, &s.disc)
}

/// [`triconnected_components`] given the block search's blocks and
/// discovery times (see [`crate::biconnected::block_search`]).
pub(crate) fn triconnected_components_of_blocks(
    g: &Graph,
    blocks: Vec<Vec<ArcId>>,
    disc: &[u32],
) -> Vec<BlockSpqr> {
    let n = g.node_count();
    // local number of each node in the block at hand (only its nodes are read)
    let mut local = vec![0; n];
    let mut out = Vec::new();
    // every block's nodes numbered in the order the block search found
    // them: the searches of the split-component algorithm then follow the
    // same order and walk their arrays mostly sequentially
    let mut by_discovery = vec![0; n];
    for (v, &d) in disc.iter().enumerate() {
        by_discovery[d as usize] = v;
    }
    let block_nodes =
        crate::biconnected::block_nodes_in_order(g, &blocks, by_discovery.into_iter());
    for (block, node_map) in blocks.into_iter().zip(block_nodes) {
        for (i, &x) in node_map.iter().enumerate() {
            local[x] = i;
        }
        let arcs: Vec<[usize; 2]> = block
            .iter()
            .map(|&a| g.arc(a).ends.map(|x| local[x]))
            .collect();
        let tree = tree_of_block(n, &arcs, &node_map, &block);
        out.push(BlockSpqr { arcs: block, tree });
    }
    out
}

/// The block–cut tree of `g` with the SPQR tree of each block (same block
/// order as [`BlockCutTree::blocks`]).
pub fn block_cut_spqr(g: &Graph) -> (BlockCutTree, Vec<BlockSpqr>) {
    // one block search for both
    let s = crate::biconnected::block_search(g);
    let trees = triconnected_components_of_blocks(g, s.blocks.clone(), &s.disc);
    (BlockCutTree::of_blocks(g, s.blocks, &s.is_cut), trees)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn k4_is_one_r_node() {
        let g = Graph::from_arcs(4, [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]);
        let t = spqr_tree(&g).unwrap();
        assert_eq!(
            t.summary(),
            SpqrSummary {
                s_nodes: 0,
                p_nodes: 0,
                r_nodes: 1,
                virtual_edges: 0
            }
        );
        assert!(is_triconnected(&g));
        assert_eq!(t.rebuild(), g);
    }

    #[test]
    fn cycle_is_one_s_node() {
        let g = Graph::from_arcs(5, [(0, 1), (1, 2), (2, 3), (3, 4), (4, 0)]);
        let t = spqr_tree(&g).unwrap();
        assert_eq!(t.nodes.len(), 1);
        assert_eq!(t.nodes[0].kind, SpqrKind::S);
        assert_eq!(t.rebuild(), g);
        assert!(!is_triconnected(&g));
    }

    #[test]
    fn errors_name_the_reason() {
        assert_eq!(spqr_tree(&Graph::new(1)), Err(SpqrError::TooFewNodes(1)));
        assert_eq!(
            spqr_tree(&Graph::from_arcs(3, [(0, 1), (1, 2), (2, 0), (1, 1)])),
            Err(SpqrError::SelfLoop { arc: 3, node: 1 })
        );
        assert_eq!(
            spqr_tree(&Graph::from_arcs(3, [(0, 1), (1, 0)])),
            Err(SpqrError::NotConnected(2))
        );
        assert_eq!(
            spqr_tree(&Graph::from_arcs(3, [(0, 1), (1, 2)])),
            Err(SpqrError::NotBiconnected(1))
        );
    }
}
