//! Exact conversions between points and the `f64` offsets the realizer proposes (every proposal is re-checked
//! exactly).

use steinitz_base::vec3::V3;
use steinitz_exact::{Point, Rational};

/// The exact difference `q − base`, rounded to `f64` once (accurate to the
/// last bit however small the difference is relative to the coordinates).
pub fn rel(q: &Point, base: &Point) -> V3 {
    let (a, b) = (q.coords(), base.coords());
    [0, 1, 2].map(|i| steinitz_exact::number::rational_to_f64(&(&a[i] - &b[i])))
}

/// `base + off` exactly (`off` is read as the exact dyadic rationals of its doubles).
pub fn offset_point(base: &Point, off: V3) -> Point {
    let b = base.coords();
    let c: [Rational; 3] =
        [0, 1, 2].map(|i| &b[i] + steinitz_exact::number::rational_from_f64(off[i]));
    Point::from_rationals(&c)
}
