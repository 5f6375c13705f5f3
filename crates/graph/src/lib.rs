//! Planar graph toolkit for steinitz.
//!
//! Undirected multigraphs with stable node and arc ids ([`Graph`]), and the
//! algorithms the rest of the workspace needs on them: biconnected and
//! triconnected components (SPQR trees), planarity with combinatorial
//! embeddings and Kuratowski certificates, the polyhedral-graph test
//! (Steinitz: planar and 3-connected), canonical forms of planar maps, and
//! Tutte's straight-line drawing for pictures.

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
