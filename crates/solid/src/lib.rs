//! The exact boundary representation of polyhedra.
//!
//! A [`Solid`] is a closed, oriented 2-manifold made of planar faces, each
//! with one exact [`Plane`](steinitz_exact::Plane), an outer loop and any
//! number of inner loops (holes). It is built from a polygon soup
//! ([`Soup`]) by welding equal points, orienting faces consistently outward
//! and merging adjacent faces that lie exactly in one plane; its measures
//! (volume, centroid) are exact rationals. Primitives and rigid motions are
//! here too.

pub mod build;
pub mod diagnose;
pub mod embedded;
pub mod error;
pub mod hull;
pub mod inside;
pub mod measure;
pub mod motion;
pub mod planarize;
pub mod primitives;
pub mod solid;
pub mod soup;
pub mod triangulate;

pub use build::{assemble_face, build_solid, trace_loops, BuildOptions, BuildReport, RepairCounts};
pub use error::SolidError;
pub use measure::Measures;
pub use solid::{Edge, EdgeId, Face, FaceId, Shell, Solid, VertexId};
pub use soup::Soup;
