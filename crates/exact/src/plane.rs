//! Exact oriented planes.

use crate::number::{bits, gcd_all, to_f64, Int, Rational};
use crate::point::Point;
use dashu_int::UBig;
use std::hash::{Hash, Hasher};

/// An oriented plane `A x + B y + C z = D` with integer coefficients.
///
/// Invariant: `gcd(A, B, C, D) = 1` and `(A, B, C) ≠ 0`, so an oriented plane
/// has exactly one representation and `==` decides "same plane, same side"
/// exactly. `(A, B, C)` is the outward normal: points with
/// `A x + B y + C z > D` are outside (above) the plane.
#[derive(Clone, Debug)]
pub struct Plane {
    c: [Int; 4],
    approx: [f64; 4],
}

/// An unsigned machine word the binary gcd runs in.
trait Word:
    Copy
    + Ord
    + Default
    + std::ops::BitOr<Output = Self>
    + std::ops::Shr<u32, Output = Self>
    + std::ops::Shl<u32, Output = Self>
    + std::ops::Sub<Output = Self>
{
    fn trailing_zeros(self) -> u32;
}

impl Word for u64 {
    fn trailing_zeros(self) -> u32 {
        u64::trailing_zeros(self)
    }
}

impl Word for u128 {
    fn trailing_zeros(self) -> u32 {
        u128::trailing_zeros(self)
    }
}

/// Greatest common divisor of `a` and `b` by the binary algorithm; after
/// each subtraction `narrow(a, b)` may finish the job in a narrower type
/// (returning the gcd of its odd `a` and nonzero `b`).
#[inline(always)]
fn binary_gcd<T: Word>(mut a: T, mut b: T, narrow: impl Fn(T, T) -> Option<T>) -> T {
    let zero = T::default();
    if a == zero {
        return b;
    }
    if b == zero {
        return a;
    }
    let shift = (a | b).trailing_zeros();
    a = a >> a.trailing_zeros();
    loop {
        b = b >> b.trailing_zeros();
        if a > b {
            std::mem::swap(&mut a, &mut b);
        }
        b = b - a;
        if b == zero {
            return a << shift;
        }
        if let Some(g) = narrow(a, b) {
            return g << shift;
        }
    }
}

/// Greatest common divisor of two machine integers (binary algorithm, in
/// `u64` once both fit).
pub(crate) fn gcd_u128(a: u128, b: u128) -> u128 {
    let narrow = |a: u128, b: u128| {
        (a <= u64::MAX as u128 && b <= u64::MAX as u128)
            .then(|| gcd_u64(a as u64, b as u64) as u128)
    };
    if let Some(g) = narrow(a, b) {
        return g;
    }
    binary_gcd(a, b, narrow)
}

/// Greatest common divisor of two `u64` (binary algorithm).
pub(crate) fn gcd_u64(a: u64, b: u64) -> u64 {
    binary_gcd(a, b, |_, _| None)
}

/// `values` divided by the gcd of their magnitudes (unchanged when all are 0).
pub(crate) fn reduce_i128<const N: usize>(values: [i128; N]) -> [i128; N] {
    let mut g = 0u128;
    for v in values {
        g = gcd_u128(g, v.unsigned_abs());
        if g == 1 {
            return values;
        }
    }
    if g <= 1 {
        return values;
    }
    // g divides every value, so the quotients are exact and no larger
    values.map(|v| {
        if v < 0 {
            -((v.unsigned_abs() / g) as i128)
        } else {
            (v as u128 / g) as i128
        }
    })
}

/// Nearest `f64` of an `i128`.
pub(crate) fn i128_to_f64(v: i128) -> f64 {
    v as f64
}

impl Plane {
    /// The plane `a x + b y + c z = d` with machine-integer coefficients
    /// (normalized here); `None` when the normal is zero.
    pub fn from_i128(a: i128, b: i128, c: i128, d: i128) -> Option<Plane> {
        if a == 0 && b == 0 && c == 0 {
            return None;
        }
        let k = reduce_i128([a, b, c, d]);
        Some(Plane {
            c: k.map(Int::from),
            approx: k.map(i128_to_f64),
        })
    }

    /// The plane `a x + b y + c z = d`; `None` when the normal is zero.
    pub fn new(a: Int, b: Int, c: Int, d: Int) -> Option<Plane> {
        if a.is_zero() && b.is_zero() && c.is_zero() {
            return None;
        }
        let approx = [to_f64(&a), to_f64(&b), to_f64(&c), to_f64(&d)];
        if let Some(k) = crate::predicates::exact_ints(&approx) {
            return Plane::from_i128(k[0] as i128, k[1] as i128, k[2] as i128, k[3] as i128);
        }
        let mut k = [a, b, c, d];
        let g = gcd_all(&k);
        if g > UBig::ONE {
            let g = Int::from(g);
            for v in &mut k {
                *v = &*v / &g;
            }
        }
        let approx = [to_f64(&k[0]), to_f64(&k[1]), to_f64(&k[2]), to_f64(&k[3])];
        Some(Plane { c: k, approx })
    }

    /// The plane with rational coefficients `n · x = d`, scaled to integers.
    pub fn from_rationals(n: &[Rational; 3], d: &Rational) -> Option<Plane> {
        let mut l = UBig::ONE;
        for r in n.iter().chain(std::iter::once(d)) {
            let q = r.denominator();
            l = &l / dashu_int::ops::Gcd::gcd(&l, q) * q;
        }
        let l = Rational::from(Int::from(l));
        let int = |r: &Rational| (r * &l).numerator().clone();
        Plane::new(int(&n[0]), int(&n[1]), int(&n[2]), int(d))
    }

    /// The coefficients `[A, B, C, D]`.
    pub fn coefficients(&self) -> &[Int; 4] {
        &self.c
    }

    /// The outward normal `(A, B, C)`.
    pub fn normal(&self) -> [&Int; 3] {
        [&self.c[0], &self.c[1], &self.c[2]]
    }

    /// The squared length of the normal, `A² + B² + C²`.
    pub fn normal_norm2(&self) -> Int {
        let [a, b, c, _] = &self.c;
        a * a + b * b + c * c
    }

    /// The offset `D`.
    pub fn offset(&self) -> &Int {
        &self.c[3]
    }

    /// Nearest `f64` of each coefficient.
    pub fn approx(&self) -> &[f64; 4] {
        &self.approx
    }

    /// The same plane facing the other way.
    pub fn flipped(&self) -> Plane {
        let c = self.c.clone().map(|v| -v);
        let approx = self.approx.map(|v| -v);
        Plane { c, approx }
    }

    /// True when `self` and `other` are the same set of points (either orientation).
    pub fn same_unoriented(&self, other: &Plane) -> bool {
        self == other || *self == other.flipped()
    }

    /// True when the two planes have parallel (or opposite) normals.
    pub fn is_parallel(&self, other: &Plane) -> bool {
        let [a, b, c, _] = &self.c;
        let [x, y, z, _] = &other.c;
        (b * z - c * y).is_zero() && (c * x - a * z).is_zero() && (a * y - b * x).is_zero()
    }

    /// The coordinate axis along which the normal is largest in magnitude
    /// (the first such): projecting along it keeps polygons in the plane
    /// non-degenerate.
    pub fn dominant_axis(&self) -> usize {
        let [a, b, c] = self.normal().map(crate::number::abs);
        if a >= b && a >= c {
            0
        } else if b >= c {
            1
        } else {
            2
        }
    }

    /// The cross product of the two planes' normals: the direction of their
    /// common line (zero when they are parallel).
    pub fn normal_cross(&self, other: &Plane) -> [Int; 3] {
        let [a, b, c, _] = &self.c;
        let [x, y, z, _] = &other.c;
        [b * z - c * y, c * x - a * z, a * y - b * x]
    }

    /// The signed squared cosine of the angle between the two normals,
    /// `(n·m) |n·m| / (|n|² |m|²)`: exact, and kept by every isometry.
    pub fn signed_cos2(&self, other: &Plane) -> Rational {
        let (n0, n1) = (self.normal(), other.normal());
        let dot = n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2];
        let cos2 =
            Rational::from_parts_signed(&dot * &dot, self.normal_norm2() * other.normal_norm2());
        if dot < Int::ZERO {
            -cos2
        } else {
            cos2
        }
    }

    /// True when the plane passes through the origin (it then has no dual point).
    pub fn through_origin(&self) -> bool {
        self.c[3].is_zero()
    }

    /// The spherical dual point `(A/D, B/D, C/D)`; `None` for planes through the origin.
    pub fn dual_point(&self) -> Option<Point> {
        if self.through_origin() {
            return None;
        }
        // gcd(A, B, C, D) = 1 already: only the sign of w may need fixing
        if let Some(k) = crate::predicates::exact_ints(&self.approx) {
            let s = if k[3] < 0 { -1 } else { 1 };
            return Some(Point::from_normalized_i64(k.map(|v| v * s)));
        }
        Point::from_homogeneous(
            self.c[0].clone(),
            self.c[1].clone(),
            self.c[2].clone(),
            self.c[3].clone(),
        )
    }

    /// The plane whose spherical dual is `p` (`a·x = 1` for `p = a`), oriented
    /// so that the origin is inside (below); `None` for the origin itself.
    pub fn from_dual_point(p: &Point) -> Option<Plane> {
        let [x, y, z, w] = p.homogeneous().clone();
        if x.is_zero() && y.is_zero() && z.is_zero() {
            return None;
        }
        Plane::new(x, y, z, w)
    }

    /// Distance of the plane from the origin, for display (Theorem 1: `1/|dual|`).
    pub fn distance_from_origin(&self) -> f64 {
        self.unit_floats()[3].abs()
    }

    /// The unit normal, for display and export; finite for coefficients of
    /// any size.
    pub fn unit_normal(&self) -> [f64; 3] {
        let [a, b, c, _] = self.unit_floats();
        [a, b, c]
    }

    /// `[A, B, C, D]` divided by `|(A, B, C)|` in floating point, for
    /// coefficients of any size: up to 511 bits the `f64`s of the
    /// coefficients are used as they are (their squares add up below
    /// `2^1024`); beyond, all four are first divided by a common power of
    /// two that leaves the largest normal coefficient 511 bits. The unit
    /// normal is then finite; `D` is infinite only when the plane's distance
    /// from the origin is beyond the `f64` range.
    fn unit_floats(&self) -> [f64; 4] {
        let normal_bits = self.c[..3].iter().map(bits).max().unwrap_or(0);
        let [a, b, c, d] = match normal_bits.checked_sub(511) {
            None | Some(0) => self.approx,
            Some(shift) => self.c.clone().map(|v| to_f64(&(v >> shift))),
        };
        let n = (a * a + b * b + c * c).sqrt();
        [a / n, b / n, c / n, d / n]
    }

    /// Largest bit size of the coefficients.
    pub fn max_bits(&self) -> usize {
        self.c.iter().map(bits).max().unwrap_or(0)
    }

    /// The plane moved by the rational vector `t` (`n·x = d + n·t`).
    pub fn translated(&self, t: &[Rational; 3]) -> Plane {
        if t.iter().all(|r| r == &Rational::ZERO) {
            return self.clone();
        }
        // with t = p / q (q the lcm of the denominators):
        // q n·x = q d + n·p, then normalized
        let mut q = UBig::ONE;
        for r in t {
            let den = r.denominator();
            if den != &UBig::ONE {
                q = &q / dashu_int::ops::Gcd::gcd(&q, den) * den;
            }
        }
        if q == UBig::ONE {
            let [a, b, c, d] = &self.c;
            let d = d + a * t[0].numerator() + b * t[1].numerator() + c * t[2].numerator();
            return Plane::new(a.clone(), b.clone(), c.clone(), d).expect("normal is nonzero");
        }
        let q = Int::from(q);
        let p = t.clone().map(|r| {
            let (num, den) = r.into_parts();
            num * (&q / Int::from(den))
        });
        let [a, b, c, d] = &self.c;
        let d = d * &q + a * &p[0] + b * &p[1] + c * &p[2];
        Plane::new(a * &q, b * &q, c * &q, d).expect("normal is nonzero")
    }

    /// [`Plane::translated`] by the definition (rational arithmetic); kept
    /// to test the integer version against.
    #[cfg(test)]
    fn translated_by_rationals(&self, t: &[Rational; 3]) -> Plane {
        let n: [Rational; 3] = [0, 1, 2].map(|i| Rational::from(self.c[i].clone()));
        let d = Rational::from(self.c[3].clone()) + &n[0] * &t[0] + &n[1] * &t[1] + &n[2] * &t[2];
        Plane::from_rationals(&n, &d).expect("normal is nonzero")
    }

    /// The rational coefficients as display floats `[A, B, C, D]` normalized to a unit normal, for coefficients
    /// of any size (see `unit_floats`): the normal is a finite unit vector.
    pub fn to_f64_unit(&self) -> [f64; 4] {
        self.unit_floats()
    }
}

impl PartialEq for Plane {
    fn eq(&self, other: &Plane) -> bool {
        self.c == other.c
    }
}

impl Eq for Plane {}

impl Hash for Plane {
    fn hash<H: Hasher>(&self, state: &mut H) {
        self.c.hash(state);
    }
}

impl std::fmt::Display for Plane {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let [a, b, c, d] = &self.c;
        write!(f, "{a}x + {b}y + {c}z = {d}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unit_floats_of_huge_coefficients_are_a_unit_normal() {
        // coefficients of about 1200 bits: their f64s overflow
        let big = Int::from(3u8).pow(760);
        let p = Plane::new(
            big.clone(),
            big.clone() + Int::ONE,
            Int::ZERO,
            big * Int::from(5u8),
        )
        .expect("a plane");
        let [a, b, c, d] = p.to_f64_unit();
        assert!((a * a + b * b + c * c - 1.0).abs() < 1e-12, "{a} {b} {c}");
        assert!((b / a - 1.0).abs() < 1e-12 && c == 0.0);
        assert!((d - 5.0 / 2f64.sqrt()).abs() < 1e-12, "{d}");
    }

    #[test]
    fn planes_normalize_and_compare() {
        let p = Plane::new(2.into(), 0.into(), 0.into(), 4.into()).unwrap();
        let q = Plane::new(1.into(), 0.into(), 0.into(), 2.into()).unwrap();
        assert_eq!(p, q);
        assert!(p.same_unoriented(&q.flipped()));
        assert_ne!(p, q.flipped());
        assert!(p.is_parallel(&Plane::new((-3).into(), 0.into(), 0.into(), 1.into()).unwrap()));
        assert!(Plane::new(0.into(), 0.into(), 0.into(), 1.into()).is_none());
        assert_eq!(p.dual_point().unwrap().to_string(), "(1/2, 0, 0)");
        assert_eq!(Plane::from_dual_point(&p.dual_point().unwrap()).unwrap(), p);
        assert!((p.distance_from_origin() - 2.0).abs() < 1e-15);
    }

    #[test]
    fn unit_normals_of_planes_with_huge_coefficients_are_finite() {
        // coefficients of 2000 bits: beyond f64, their squares far beyond
        let big = Int::ONE << 2000;
        let p = Plane::new(
            &big + Int::ONE,
            -big.clone(),
            Int::ZERO,
            &big * Int::from(3),
        )
        .unwrap();
        let [a, b, c] = p.unit_normal();
        let h = std::f64::consts::FRAC_1_SQRT_2;
        assert!(
            (a - h).abs() < 1e-15 && (b + h).abs() < 1e-15 && c == 0.0,
            "{a} {b} {c}"
        );
        assert!((p.distance_from_origin() - 3.0 * h).abs() < 1e-14);
        // up to 511 bits the coefficients' own floats are used
        let q = Plane::new(Int::ONE << 510, Int::ONE, Int::ZERO, Int::ZERO).unwrap();
        assert_eq!(q.unit_normal(), [1.0, 2f64.powi(-510), 0.0]);
        // a far plane: its distance is beyond f64, its normal is not
        let far = Plane::new(Int::ONE, Int::ZERO, Int::ZERO, Int::ONE << 1100).unwrap();
        assert_eq!(far.unit_normal(), [1.0, 0.0, 0.0]);
        assert_eq!(far.distance_from_origin(), f64::INFINITY);
    }

    #[test]
    fn axes_lines_and_angles() {
        let i = |v: i64| Int::from(v);
        let p = Plane::new(i(1), i(-5), i(2), i(3)).unwrap();
        let q = Plane::new(i(0), i(0), i(1), i(0)).unwrap();
        assert_eq!(p.dominant_axis(), 1);
        assert_eq!(q.dominant_axis(), 2);
        assert_eq!(
            Plane::new(i(2), i(-2), i(1), i(0)).unwrap().dominant_axis(),
            0
        );
        let dir = p.normal_cross(&q);
        assert_eq!(dir, [i(-5), i(-1), i(0)]);
        assert!(p.normal_cross(&p.flipped()).iter().all(Int::is_zero));
        // cos² = (n·m)² / (|n|² |m|²) = 4 / 30, negative for the flipped plane
        let c = p.signed_cos2(&q);
        assert_eq!(c, Rational::from_parts(2.into(), 15u8.into()));
        assert_eq!(p.signed_cos2(&q.flipped()), -c);
    }

    #[test]
    fn machine_gcd_agrees_with_big_gcd() {
        let cases: [[i128; 4]; 5] = [
            [6, -9, 15, 0],
            [1 << 100, 3 << 99, 0, -(5 << 98)],
            [i64::MAX as i128 * 6, i64::MAX as i128 * 4, 2, 0],
            [0, 0, 7, 14],
            [(1 << 126) - 1, 3, 5, 7],
        ];
        for k in cases {
            let fast = Plane::from_i128(k[0], k[1], k[2], k[3]).unwrap();
            let big = k.map(Int::from);
            let g = Int::from(gcd_all(&big));
            let want = big.map(|v| v / &g);
            assert_eq!(fast.coefficients(), &want, "{k:?}");
            assert_eq!(fast.approx(), &want.each_ref().map(to_f64));
        }
    }

    #[test]
    fn translation_by_integers_and_rationals() {
        use crate::number::parse_rational;
        let p = Plane::new(3.into(), (-6).into(), 9.into(), 4.into()).unwrap();
        let r = |s: &str| parse_rational(s).unwrap();
        for t in [
            [r("0"), r("0"), r("0")],
            [r("1"), r("-2"), r("5")],
            [r("1/3"), r("-2/7"), r("5")],
            [r("123456789123456789/2"), r("1/3"), r("-1/6")],
        ] {
            assert_eq!(p.translated(&t), p.translated_by_rationals(&t));
            assert_eq!(
                p.flipped().translated(&t),
                p.flipped().translated_by_rationals(&t)
            );
        }
    }
}
