//! The frame of a dual representation: where its origin is.

use steinitz_exact::{side, Plane, Point, Rational, Side};
use steinitz_solid::Solid;

/// Why a dual representation cannot be made or used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DualError {
    /// The chosen origin lies on the plane of a face, which then has no dual point.
    #[error("the origin {origin} lies on the plane of face {face}; choose another origin")]
    OriginOnFacePlane {
        /// The face.
        face: usize,
        /// The origin, printed exactly.
        origin: String,
    },
    /// A representation is internally inconsistent.
    #[error("{0}")]
    Inconsistent(String),
    /// The rebuilt solid is invalid.
    #[error("the representation does not describe a valid solid: {0}")]
    Solid(#[from] steinitz_solid::SolidError),
}

/// The face plane `n·x = d` seen from a frame with origin `o`: `n·y = d − n·o`.
pub fn plane_in_frame(plane: &Plane, origin: &[Rational; 3]) -> Plane {
    plane.translated(&origin.clone().map(|c| -c))
}

/// Chooses an origin on no face plane: the vertex centroid when it is
/// (inside every convex solid it is), otherwise the first of a fixed
/// sequence of small rational offsets from it that is.
pub fn choose_origin(solid: &Solid) -> [Rational; 3] {
    let n = Rational::from(solid.vertices().len() as i64);
    let mut c = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
    for p in solid.vertices() {
        for (i, x) in p.coords().into_iter().enumerate() {
            c[i] += x;
        }
    }
    let c = c.map(|x| x / &n);
    let ok = |o: &[Rational; 3]| {
        let p = Point::from_rationals(o);
        solid.faces().iter().all(|f| side(&f.plane, &p) != Side::On)
    };
    if ok(&c) {
        return c;
    }
    // scale of the solid for the offsets
    let (lo, hi) = steinitz_solid::measure::bounding_box(solid.vertices());
    let size = (0..3)
        .map(|i| &hi[i] - &lo[i])
        .max()
        .unwrap_or(Rational::ONE);
    for k in 1..1000i64 {
        let step = &size / Rational::from(1000 + 7 * k);
        let o = [
            &c[0] + &step * Rational::from(k),
            &c[1] + &step * Rational::from(k * k % 13 - 6),
            &c[2] + &step * Rational::from(k * 31 % 17 - 8),
        ];
        if ok(&o) {
            return o;
        }
    }
    c
}
