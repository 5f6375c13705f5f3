//! Constructive solid geometry: solids combined by exact regularized
//! Booleans and convex hulls.
//!
//! A [`Csg`] tree holds solids (exact, or meshes in doubles made exact by
//! the import rule of [`steinitz_solid::Soup::from_mesh`]), exact affine
//! motions, and the operations union, intersection, difference and hull.
//! Every vertex of a Boolean result is an intersection of three input
//! planes, so the operations never round.

pub mod boolean;
pub mod eval;
pub mod json;
pub mod tree;

pub use boolean::{boolean, BooleanError, BooleanOp, BooleanReport, BooleanResult};
pub use eval::{evaluate, CsgError, EvalCounts, Evaluated};
pub use json::{csg_from_str, CsgDocument, CsgJsonError};
pub use tree::{Csg, MeshLeaf};
