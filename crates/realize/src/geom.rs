//! Small floating-point vector helpers (used only to *propose* candidates;
//! every decision is re-checked exactly) and exact conversions.

use steinitz_exact::{Point, Rational};

/// A 3-vector of `f64`.
pub type V3 = [f64; 3];

/// `a − b`.
pub fn sub(a: V3, b: V3) -> V3 {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// `a + b`.
pub fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// `s · a`.
pub fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// Dot product.
pub fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Cross product.
pub fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Euclidean norm.
pub fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}

/// `a / |a|` (the zero vector stays zero).
pub fn unit(a: V3) -> V3 {
    let l = norm(a);
    if l > 0.0 {
        scale(a, 1.0 / l)
    } else {
        a
    }
}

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

/// Rounds every component of `x` to an integer multiple of the power of two
/// `2^k` nearest below `g` (so the result has few significant bits).
pub fn round_to_grid(x: V3, g: f64) -> V3 {
    let e = g.log2().floor();
    let step = 2f64.powi(e as i32);
    x.map(|c| (c / step).round() * step)
}
