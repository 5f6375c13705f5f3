//! Steinitz' criterion: whether a graph is the graph of a convex polyhedron
//! (at least 4 nodes, simple, 3-connected, planar), and if not the first
//! reason in that order, naming the nodes in the way.

use super::{is_planar, planar_embedding, simple_of};
use crate::embedding::Embedding;
use crate::graph::{Graph, NodeId};

/// Steinitz' criterion for the graph of a convex polyhedron: simple,
/// planar and 3-connected (at least 4 nodes).
pub fn is_polyhedral(g: &Graph) -> bool {
    polyhedral_check(g).is_ok()
}

/// Why a graph is not the graph of a convex polyhedron, naming the part of
/// it that is in the way.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum NotPolyhedral {
    /// Fewer than 4 nodes.
    #[error("it has {0} node(s); a polyhedron has at least 4")]
    TooFewNodes(usize),
    /// A self-loop at this node.
    #[error("node {0} has a loop")]
    Loop(NodeId),
    /// Two nodes joined by more than one arc.
    #[error("nodes {0} and {1} are joined by more than one arc")]
    ParallelArcs(NodeId, NodeId),
    /// Not connected: this node cannot be reached from node 0.
    #[error("it is not connected: node {0} cannot be reached from node 0")]
    Disconnected(NodeId),
    /// Removing this node disconnects the graph.
    #[error("node {0} is an articulation point")]
    ArticulationPoint(NodeId),
    /// Removing these two nodes disconnects the graph.
    #[error("nodes {0} and {1} are a separation pair")]
    SeparationPair(NodeId, NodeId),
    /// 3-connected but not planar.
    #[error("it is not planar")]
    NotPlanar,
}

/// Steinitz' criterion, with the reason when it fails: at least 4 nodes,
/// simple, 3-connected, planar — checked in that order, so the reason is
/// the first that applies. `O(n + m)`.
pub fn polyhedral_check(g: &Graph) -> Result<(), NotPolyhedral> {
    first_obstacle(
        g,
        || crate::spqr::is_triconnected(g),
        || connectivity_obstacle_of(g),
        || is_planar(g),
    )
}

/// The plane embedding of a polyhedral graph (unique up to mirror image,
/// by Whitney), or why the graph is not polyhedral; the planarity test
/// runs once for both.
pub fn polyhedral_embedding(g: &Graph) -> Result<Embedding, NotPolyhedral> {
    let mut embedding = None;
    first_obstacle(
        g,
        || crate::spqr::is_triconnected(g),
        || connectivity_obstacle_of(g),
        || {
            embedding = planar_embedding(g);
            embedding.is_some()
        },
    )?;
    Ok(embedding.expect("planar, so embedded"))
}

/// Steinitz' criterion in its fixed order, each fact asked for only once
/// the earlier ones hold, from whoever has it at hand: `triconnected` (of
/// a simple graph), the reason it is not (`connectivity`, see
/// [`connectivity_obstacle`]), and `planar`.
pub(crate) fn first_obstacle(
    g: &Graph,
    triconnected: impl FnOnce() -> bool,
    connectivity: impl FnOnce() -> NotPolyhedral,
    planar: impl FnOnce() -> bool,
) -> Result<(), NotPolyhedral> {
    let n = g.node_count();
    if n < 4 {
        return Err(NotPolyhedral::TooFewNodes(n));
    }
    if !g.is_simple() {
        let s = simple_of(g);
        return Err(match (s.loops.first(), s.multi.first()) {
            (Some(&a), _) => NotPolyhedral::Loop(g.arc(a).ends[0]),
            (None, Some(&a)) => {
                let [u, v] = g.arc(a).ends;
                NotPolyhedral::ParallelArcs(u.min(v), u.max(v))
            }
            (None, None) => unreachable!("a graph that is not simple has a loop or parallel arcs"),
        });
    }
    if !triconnected() {
        return Err(connectivity());
    }
    if !planar() {
        return Err(NotPolyhedral::NotPlanar);
    }
    Ok(())
}

/// Why the simple graph `g` with at least 4 nodes, known not to be
/// 3-connected, is not, computed from scratch.
fn connectivity_obstacle_of(g: &Graph) -> NotPolyhedral {
    let (component, _) = g.components();
    let search = crate::biconnected::block_search(g);
    let trees = crate::spqr::triconnected_components_of_blocks(g, search.blocks, &search.disc);
    connectivity_obstacle(
        g,
        &component,
        &search.is_cut,
        &crate::spqr::separation_pairs_of(&trees),
    )
}

/// Why the simple graph `g` with at least 4 nodes, known not to be
/// 3-connected, is not, read off its connected components (numbered as
/// [`Graph::components`] does), cut flags and separation pairs (sorted, as
/// [`crate::spqr::separation_pairs`] gives them): the first node not in
/// node 0's component, else the first articulation point, else the first
/// separation pair. A biconnected simple graph with none of those pairs is
/// a cycle, which node 0 and any node not next to it split.
pub(crate) fn connectivity_obstacle(
    g: &Graph,
    component: &[usize],
    is_cut: &[bool],
    pairs: &[(NodeId, NodeId)],
) -> NotPolyhedral {
    if let Some(v) = component.iter().position(|&c| c != component[0]) {
        return NotPolyhedral::Disconnected(v);
    }
    if let Some(v) = is_cut.iter().position(|&c| c) {
        return NotPolyhedral::ArticulationPoint(v);
    }
    if let Some(&(u, v)) = pairs.first() {
        return NotPolyhedral::SeparationPair(u, v);
    }
    let far = (1..g.node_count())
        .find(|&w| !g.neighbours(0).any(|x| x == w))
        .expect("a cycle of 4 or more nodes");
    NotPolyhedral::SeparationPair(0, far)
}
