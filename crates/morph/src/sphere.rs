//! A convex shape seen from its vertex centroid: one exact direction per
//! vertex, and the exact orientation test of three directions.
//!
//! Every vertex `P` of the convex shape becomes `P − C` (C the exact vertex
//! centroid), stored as an integer vector `d` and a positive integer scale
//! `w` with `P − C = d / w`. Central projection only needs the directions
//! `d`; barycentric coordinates need the scales too.

use steinitz_exact::{orient3d, Int, Point, Rational, Sign};

/// The exact sign of `det(p, q, r) = p · (q × r)` for integer directions
/// stored as integral points (float filter with exact fallback).
pub fn det_sign(p: &Point, q: &Point, r: &Point) -> Sign {
    orient3d(&origin(), p, q, r)
}

/// The origin as an exact point.
fn origin() -> Point {
    thread_local! {
        static O: Point = Point::from_ints(0, 0, 0);
    }
    O.with(|o| o.clone())
}

/// The exact value of `det(p, q, r)` for integer vectors.
pub fn det_exact(p: &[Int; 3], q: &[Int; 3], r: &[Int; 3]) -> Int {
    dot(p, &cross(q, r))
}

/// Cross product of integer vectors.
pub fn cross(a: &[Int; 3], b: &[Int; 3]) -> [Int; 3] {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

/// Dot product of integer vectors.
pub fn dot(a: &[Int; 3], b: &[Int; 3]) -> Int {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

/// The vertices of a convex shape centred at its vertex centroid.
#[derive(Debug, Clone)]
pub struct Centred {
    /// Integer direction of each vertex, as an integral point (for predicates).
    pub dir: Vec<Point>,
    /// The same directions as integer vectors.
    pub vec: Vec<[Int; 3]>,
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

    fn from_parts(vec: Vec<[Int; 3]>, scale: Vec<Int>) -> Centred {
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
        let [a, b, c, d] = q.map(Int::from);
        let n2 = &a * &a + &b * &b + &c * &c + &d * &d;
        let two = Int::from(2);
        let m = [
            [
                &a * &a + &b * &b - &c * &c - &d * &d,
                &two * (&b * &c - &a * &d),
                &two * (&b * &d + &a * &c),
            ],
            [
                &two * (&b * &c + &a * &d),
                &a * &a - &b * &b + &c * &c - &d * &d,
                &two * (&c * &d - &a * &b),
            ],
            [
                &two * (&b * &d - &a * &c),
                &two * (&c * &d + &a * &b),
                &a * &a - &b * &b - &c * &c + &d * &d,
            ],
        ];
        let vec = self
            .vec
            .iter()
            .map(|v| [0, 1, 2].map(|r| dot(&m[r], v)))
            .collect();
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

/// `num / den` rounded to `f64` (den ≠ 0), also when both are huge.
pub fn ratio_f64(num: &Int, den: &Int) -> f64 {
    steinitz_exact::number::rational_to_f64(
        &(Rational::from(num.clone()) / Rational::from(den.clone())),
    )
}
