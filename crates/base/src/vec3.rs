//! `[f64; 3]` vector helpers. For display, export and proposing candidates only: nothing exact is decided from them.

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

/// Euclidean length.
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

/// `a / |a|`, or `None` for a (near) zero or non-finite vector.
pub fn normalize(a: V3) -> Option<V3> {
    let n = norm(a);
    if n.is_finite() && n > 1e-300 {
        Some([a[0] / n, a[1] / n, a[2] / n])
    } else {
        None
    }
}

/// Rounds every component of `x` to an integer multiple of the power of two `2^k` nearest below `g` (so the result
/// has few significant bits).
pub fn round_to_grid(x: V3, g: f64) -> V3 {
    let e = g.log2().floor();
    let step = 2f64.powi(e as i32);
    x.map(|c| (c / step).round() * step)
}

/// Newell's normal of a closed polygon (twice the vector area); robust for non-convex loops.
pub fn newell_normal(points: impl Iterator<Item = V3> + Clone) -> V3 {
    let mut n = [0.0; 3];
    let first = points.clone().next();
    let mut iter = points.peekable();
    while let Some(p) = iter.next() {
        let q = match iter.peek() {
            Some(q) => *q,
            None => match first {
                Some(f) => f,
                None => break,
            },
        };
        n[0] += (p[1] - q[1]) * (p[2] + q[2]);
        n[1] += (p[2] - q[2]) * (p[0] + q[0]);
        n[2] += (p[0] - q[0]) * (p[1] + q[1]);
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn newell_of_unit_square_is_twice_area_along_z() {
        let sq = [
            [0.0, 0.0, 0.0],
            [1.0, 0.0, 0.0],
            [1.0, 1.0, 0.0],
            [0.0, 1.0, 0.0],
        ];
        let n = newell_normal(sq.iter().copied());
        assert_eq!(n, [0.0, 0.0, 2.0]);
        assert_eq!(cross([1.0, 0.0, 0.0], [0.0, 1.0, 0.0]), [0.0, 0.0, 1.0]);
        assert!(normalize([0.0; 3]).is_none());
        assert_eq!(unit([0.0; 3]), [0.0; 3]);
        assert_eq!(round_to_grid([0.3, -0.7, 1.0], 0.5), [0.5, -0.5, 1.0]);
    }
}
