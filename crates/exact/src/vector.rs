//! Exact integer 3-vectors: `[Int; 3]` and the algebra on them.
//!
//! Directions, normals and scaled offsets that algorithms carry as integers
//! (the realizer's local frames, the morph's centred directions) are built
//! with these functions only, so every product and determinant of such
//! vectors is computed in one place. All operations are exact.

use crate::number::{log2_abs, Int};

/// An exact integer 3-vector.
pub type IVec3 = [Int; 3];

/// The zero vector.
pub fn zero() -> IVec3 {
    [Int::ZERO, Int::ZERO, Int::ZERO]
}

/// `a + b`.
pub fn add(a: &IVec3, b: &IVec3) -> IVec3 {
    [&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]]
}

/// `a − b`.
pub fn sub(a: &IVec3, b: &IVec3) -> IVec3 {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}

/// `s · a`.
pub fn scale(a: &IVec3, s: &Int) -> IVec3 {
    [&a[0] * s, &a[1] * s, &a[2] * s]
}

/// `2^k · a`.
pub fn shl(a: &IVec3, k: usize) -> IVec3 {
    [&a[0] << k, &a[1] << k, &a[2] << k]
}

/// `−a`.
pub fn neg(a: &IVec3) -> IVec3 {
    [-&a[0], -&a[1], -&a[2]]
}

/// The dot product `a · b`.
pub fn dot(a: &IVec3, b: &IVec3) -> Int {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

/// The cross product `a × b`.
pub fn cross(a: &IVec3, b: &IVec3) -> IVec3 {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

/// The determinant `det(a, b, c) = a · (b × c)` (six times the signed
/// volume of the tetrahedron on the origin and the three vectors).
pub fn det(a: &IVec3, b: &IVec3, c: &IVec3) -> Int {
    dot(a, &cross(b, c))
}

/// The squared length `a · a`.
pub fn norm2(a: &IVec3) -> Int {
    dot(a, a)
}

/// True for the zero vector.
pub fn is_zero(a: &IVec3) -> bool {
    a.iter().all(Int::is_zero)
}

/// The integer matrix `m` (row major) applied to `v`.
pub fn mat_vec(m: &[IVec3; 3], v: &IVec3) -> IVec3 {
    [dot(&m[0], v), dot(&m[1], v), dot(&m[2], v)]
}

/// The length `|a|` as `(mantissa, exponent)` with a 53-bit integer
/// mantissa, `|a| ≈ mantissa · 2^exponent` (relative error below `1e-14`);
/// `None` for the zero vector. An approximation, for choosing directions
/// that exact tests then check.
pub fn norm_approx(a: &IVec3) -> Option<(Int, i64)> {
    let l = log2_abs(&norm2(a));
    if !l.is_finite() {
        return None;
    }
    // |a| = 2^(l/2); mantissa = 2^(frac + 52)
    let half = l / 2.0;
    let e = half.floor() as i64 - 52;
    let m = (half - (e as f64)).exp2();
    Some((Int::from(m.round() as u64), e))
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn v(x: i64, y: i64, z: i64) -> IVec3 {
        [Int::from(x), Int::from(y), Int::from(z)]
    }

    #[test]
    fn small_cases() {
        let (x, y, z) = (v(1, 0, 0), v(0, 1, 0), v(0, 0, 1));
        assert_eq!(cross(&x, &y), z);
        assert_eq!(det(&x, &y, &z), Int::ONE);
        assert_eq!(det(&y, &x, &z), -Int::ONE);
        assert_eq!(
            mat_vec(&[x.clone(), y.clone(), z.clone()], &v(4, 5, 6)),
            v(4, 5, 6)
        );
        assert_eq!(shl(&v(1, -2, 3), 2), v(4, -8, 12));
        assert!(is_zero(&sub(&v(3, 4, 5), &v(3, 4, 5))));
        let (m, e) = norm_approx(&v(3, 4, 0)).unwrap();
        assert_eq!(e, -50);
        assert!((crate::number::to_f64(&m) / (1u64 << 50) as f64 - 5.0).abs() < 5e-14);
        assert!(norm_approx(&zero()).is_none());
    }

    fn vec3() -> impl Strategy<Value = IVec3> {
        [any::<i64>(), any::<i64>(), any::<i64>()].prop_map(|c| c.map(Int::from))
    }

    proptest! {
        #[test]
        fn algebra_identities(a in vec3(), b in vec3(), c in vec3(), s in any::<i64>()) {
            let s = Int::from(s);
            let ab = cross(&a, &b);
            prop_assert!(dot(&ab, &a).is_zero() && dot(&ab, &b).is_zero());
            prop_assert_eq!(cross(&b, &a), neg(&ab));
            prop_assert_eq!(det(&a, &b, &c), det(&b, &c, &a));
            prop_assert_eq!(det(&a, &b, &c), -det(&b, &a, &c));
            prop_assert_eq!(sub(&add(&a, &b), &b), a.clone());
            prop_assert_eq!(dot(&scale(&a, &s), &b), &s * dot(&a, &b));
            // Lagrange: |a × b|² = |a|²|b|² − (a·b)²
            prop_assert_eq!(norm2(&ab), norm2(&a) * norm2(&b) - dot(&a, &b) * dot(&a, &b));
        }

        #[test]
        fn approximate_norms_are_close(a in vec3()) {
            prop_assume!(!is_zero(&a));
            let (m, e) = norm_approx(&a).unwrap();
            let exact = crate::number::to_f64(&norm2(&a)).sqrt();
            let approx = crate::number::to_f64(&m) * (e as f64).exp2();
            prop_assert!((approx - exact).abs() <= 1e-14 * exact);
        }
    }
}
