//! A convex shape seen from its vertex centroid: one exact direction per
//! vertex, and the exact orientation test of three directions.
//!
//! Every vertex `P` of the convex shape becomes `P − C` (C the exact vertex
//! centroid), stored as an integer vector `d` and a positive integer scale
//! `w` with `P − C = d / w`. Central projection only needs the directions
//! `d`; barycentric coordinates need the scales too.

use steinitz_exact::affine::quaternion_matrix;
use steinitz_exact::vector::{mat_vec, IVec3};
use steinitz_exact::{Int, Point, Rational};

/// The exact sign of `det(p, q, r) = p · (q × r)` for directions stored as
/// points (`steinitz_exact::det3_sign`: float filter, exact fallback).
pub use steinitz_exact::det3_sign as det_sign;
/// `num / den` rounded to `f64` (from the exact crate).
pub use steinitz_exact::number::ratio_to_f64 as ratio_f64;
/// The integer vector algebra of directions (from the exact crate); `det_exact`
/// is the exact value `det(p, q, r)`.
pub use steinitz_exact::vector::{cross, det as det_exact, dot};

/// The vertices of a convex shape centred at its vertex centroid.
#[derive(Debug, Clone)]
pub struct Centred {
    /// Integer direction of each vertex, as an integral point (for predicates).
    pub dir: Vec<Point>,
    /// The same directions as integer vectors.
    pub vec: Vec<IVec3>,
    /// Positive scale per vertex: centred position = `vec / scale`.
    pub scale: Vec<Int>,
}

impl Centred {
    /// Centres `points` at their exact vertex centroid.
    pub fn new(points: &[Point]) -> Centred {
        let n = points.len().max(1);
        let mut sum = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
        for p in points {
            for (k, s) in sum.iter_mut().enumerate() {
                *s += p.coord(k);
            }
        }
        let count = Rational::from(Int::from(n));
        let centroid = sum.map(|s| s / &count);
        let mut vec = Vec::with_capacity(points.len());
        let mut scale = Vec::with_capacity(points.len());
        for p in points {
            let c = p.coords();
            let d = [0, 1, 2].map(|k| &c[k] - &centroid[k]);
            let h = Point::from_rationals(&d);
            let [x, y, z, w] = h.homogeneous().clone();
            vec.push([x, y, z]);
            scale.push(w);
        }
        Centred::from_parts(vec, scale)
    }

    fn from_parts(vec: Vec<IVec3>, scale: Vec<Int>) -> Centred {
        let dir = vec
            .iter()
            .map(|[x, y, z]| {
                Point::from_homogeneous(x.clone(), y.clone(), z.clone(), Int::ONE).expect("w = 1")
            })
            .collect();
        Centred { dir, vec, scale }
    }

    /// The image under the exact rotation given by the integer quaternion
    /// `q = (a, b, c, d)` (not zero): `R = M / |q|²` with `M` integral.
    pub fn rotated(&self, q: [i64; 4]) -> Centred {
        let (m, n2) = quaternion_matrix(&q.map(Int::from));
        let vec = self.vec.iter().map(|v| mat_vec(&m, v)).collect();
        let scale = self.scale.iter().map(|w| w * &n2).collect();
        Centred::from_parts(vec, scale)
    }

    /// The mirror image in the plane `x = 0` (exact).
    pub fn mirrored(&self) -> Centred {
        let vec = self
            .vec
            .iter()
            .map(|[x, y, z]| [-x.clone(), y.clone(), z.clone()])
            .collect();
        Centred::from_parts(vec, self.scale.clone())
    }

    /// The centred position of vertex `i` in floating point (display only).
    pub fn position_f64(&self, i: usize) -> [f64; 3] {
        let w = &self.scale[i];
        self.vec[i].clone().map(|x| ratio_f64(&x, w))
    }
}
