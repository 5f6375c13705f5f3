//! The spherical dual representations of a solid (thesis ch. 2–3).
//!
//! A plane `a·x = 1` is the point `a`, its *spherical dual* (polarity about
//! the unit sphere). In a frame whose origin lies on no face plane:
//!
//! - the **face connectivity graph** ([`Fcg`]) has one node per face, with
//!   its exact plane, dual point and outward side, and one arc per pair of
//!   faces that share at least one edge (with the number of edges shared);
//! - the **SDR** ([`Sdr`]) is the FCG with its frame;
//! - the **ASDR** ([`Asdr`]) adds the vertices as colours: each vertex lists
//!   its cycle of faces and each arc lists its edges as pairs of vertex
//!   colours. The ASDR determines the solid, which [`Asdr::rebuild`]
//!   reconstructs exactly (vertices are intersections of face planes).
//!
//! The SDR alone determines the solid when its face graph is polyhedral
//! and no two faces share two edges (every convex polyhedron):
//! [`Sdr::rebuild`] finds the vertices as the faces of the face graph's
//! unique plane embedding.
//!
//! Equality of solids in one frame is decided by [`canonical::canonical_form`].
//! [`Decomposition`] splices the face graph into combinatorially convex parts at its articulation faces and
//! separation pairs (block–cut tree, SPQR trees).

pub mod asdr;
pub mod canonical;
pub mod congruence;
pub mod decompose;
mod face_graph_rebuild;
mod face_subgraphs;
pub mod fcg;
pub mod format;
pub mod frame;
pub mod graphs;
pub mod motion;
pub mod reconstruct;
pub mod solve;

pub use asdr::{Asdr, AsdrArc, AsdrVertex};
pub use decompose::Decomposition;
pub use fcg::{Fcg, FcgArc, FcgNode, Sdr};
pub use frame::{choose_origin, DualError};
