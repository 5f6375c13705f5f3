//! Exact numbers and geometric predicates for steinitz.
//!
//! Everything that decides topology or answers a yes/no geometric question in
//! the workspace goes through this crate: points are exact rationals in
//! homogeneous integer form ([`Point`]), planes are normalized integer
//! homogeneous tuples `(A, B, C, D)` meaning `A x + B y + C z = D` with outward
//! normal `(A, B, C)` ([`Plane`]), and every predicate ([`side`],
//! [`orient3d`], [`Plane::same_unoriented`], ...) first tries a floating-point
//! filter with a proven error bound and falls back to exact big-integer
//! arithmetic when the filter cannot decide.
//!
//! Constructions (the plane through three points, the point of three planes,
//! rational motions) are exact too; they live beside the predicates but are
//! kept apart from them, as in CGAL.
//!
//! This crate is the one home of exact geometry: the algorithms of the other
//! crates call it and compute no determinant, cross product or inverse
//! themselves.
//!
//! - [`predicates`]: signs, each a float filter with an exact fallback;
//!   [`predicates::volume`]: the sign of the volume of a closed polygon set;
//!   [`predicates::triangles`]: whether closed triangles and segments meet.
//! - [`construct`]: new points and planes, volume and centroid sums.
//! - [`vector`]: exact integer 3-vectors.
//! - [`affine`]: exact affine maps ([`AffineMap`]) and their integer form.
//! - [`number`], [`point`], [`plane`], [`decimal`]: the numbers, the two
//!   kinds of objects, and file coordinates made exact.
//!
//! See `docs/exact.md` at the workspace root for the bit budget.

pub mod affine;
pub mod construct;
pub mod decimal;
pub mod number;
pub mod plane;
pub mod point;
pub mod predicates;
pub mod vector;

pub use affine::{AffineMap, IntegerAffine};
pub use construct::{intersect_planes, plane_through};
pub use decimal::{CoordinateReader, Grid, SnapReport};
pub use number::{Int, Rational};
pub use plane::Plane;
pub use point::Point;
pub use predicates::volume::VolumeFrame;
pub use predicates::{
    collinear, det3_sign, edge_convexity, order_around_edge, orient2d_in_plane, orient3d,
    polygon_orientation, side, Side, Sign,
};
