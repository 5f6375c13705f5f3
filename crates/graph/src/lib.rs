//! Planar graph toolkit for steinitz.
//!
//! Undirected multigraphs with stable node and arc ids ([`Graph`]), and the
//! algorithms the rest of the workspace needs on them: biconnected and
//! triconnected components (SPQR trees), planarity with combinatorial
//! embeddings and Kuratowski certificates, the polyhedral-graph test
//! (Steinitz: planar and 3-connected), canonical forms of planar maps, and
//! Tutte's straight-line drawing for pictures.
//!
//! # Linear searches
//!
//! The block search ([`biconnected`]), the left–right planarity test
//! ([`planarity`](mod@planarity)) and the split-component search under [`spqr`] run in
//! `O(n + m)` literally, and are written for graphs of millions of arcs:
//!
//! - **Iterative, over flat `u32` arrays.** Every depth-first search keeps
//!   its own stack of frames, so deep graphs cannot overflow the call
//!   stack. The block search, and the planarity test on a simple graph,
//!   read the graph's own adjacency (see [`graph`]); otherwise the
//!   planarity test and the split-component search build theirs from the
//!   arc list, the planarity test's with the same neighbour ranges.
//! - **No per-node allocation, no comparison sorts.** Adjacency orders
//!   (nesting depths in the planarity test, the Hopcroft–Tarjan key `φ` in
//!   the split-component search) come from one routine, `sort_ranges`, that
//!   sorts short lists in place by insertion and the long lists of hubs all
//!   together by counting sorts; blocks list their nodes without sorting.
//! - **Reused buffers.** Buffers of 16K elements and more come from a
//!   per-thread pool of `u32` vectors (the split-component search keeps its
//!   typed records per thread the same way), so repeated calls on big graphs
//!   do not page-fault on fresh memory.
//! - **Renumbering for locality.** After their first depth-first search the
//!   searches renumber nodes in the order that search visited them, so the
//!   later passes walk memory in order: the planarity test after its
//!   orientation, which writes every edge into a slot range of its DFS tail
//!   so that the renumbering is one pass in order; the split-component
//!   search's first DFS gathers the outgoing arcs the same way, and it then
//!   renames nodes to their final Hopcroft–Tarjan numbers; the SPQR forest
//!   numbers each block's nodes in the block search's discovery order.
//!
//! The first depth-first search over a big, randomly numbered graph is then
//! bound by memory latency; the graph benchmark prints a bare DFS of the
//! same graph as that floor (see `docs/performance.md`).

pub mod biconnected;
mod cache;
pub mod canonical;
pub mod drawing;
pub mod embedding;
pub mod embedding_count;
#[cfg(test)]
mod fixtures;
pub mod formats;
pub mod graph;
pub mod planarity;
pub mod reduce;
pub mod report;
mod scratch;
mod sorting;
pub mod spqr;

pub use graph::{Arc, ArcId, Graph, NodeId};

// Planarity, embeddings, canonical forms, file formats and the report.
pub use canonical::{canonical_code, map_canonical_code, MapCanon};
pub use embedding::{DartId, Embedding};
pub use embedding_count::{embedding_count, has_unique_embedding};
pub use formats::{read_graphs, GraphFileError, GraphRecord};
pub use planarity::{
    is_planar, is_polyhedral, planarity, polyhedral_check, polyhedral_embedding, verify_kuratowski,
    Kuratowski, KuratowskiKind, NotPolyhedral, Planarity,
};
pub use report::{report, GraphReport};

// Blocks, triconnected components (SPQR trees) and series-parallel reduction.
pub use biconnected::{articulation_points, biconnected_components, bridges, BlockCutTree};
pub use reduce::{parallel_reduce, series_parallel_reduce, series_reduce, Reduction};
pub use spqr::{
    is_triconnected, separation_pairs, spqr_tree, triconnected_components, SpqrError, SpqrKind,
    SpqrSummary, SpqrTree,
};
