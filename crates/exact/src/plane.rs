//! Exact oriented planes.

use crate::number::{bits, gcd_all, rational_to_f64, to_f64, Int, Rational};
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

impl Plane {
    /// The plane `a x + b y + c z = d`; `None` when the normal is zero.
    pub fn new(a: Int, b: Int, c: Int, d: Int) -> Option<Plane> {
        if a.is_zero() && b.is_zero() && c.is_zero() {
            return None;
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

    /// True when the plane passes through the origin (it then has no dual point).
    pub fn through_origin(&self) -> bool {
        self.c[3].is_zero()
    }

    /// The spherical dual point `(A/D, B/D, C/D)`; `None` for planes through the origin.
    pub fn dual_point(&self) -> Option<Point> {
        if self.through_origin() {
            return None;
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
        let [a, b, c, d] = self.approx;
        d.abs() / (a * a + b * b + c * c).sqrt()
    }

    /// The unit normal, for display and export.
    pub fn unit_normal(&self) -> [f64; 3] {
        let [a, b, c, _] = self.approx;
        let n = (a * a + b * b + c * c).sqrt();
        [a / n, b / n, c / n]
    }

    /// Largest bit size of the coefficients.
    pub fn max_bits(&self) -> usize {
        self.c.iter().map(bits).max().unwrap_or(0)
    }

    /// The plane moved by the rational vector `t` (`n·x = d + n·t`).
    pub fn translated(&self, t: &[Rational; 3]) -> Plane {
        let n: [Rational; 3] = [0, 1, 2].map(|i| Rational::from(self.c[i].clone()));
        let d = Rational::from(self.c[3].clone()) + &n[0] * &t[0] + &n[1] * &t[1] + &n[2] * &t[2];
        Plane::from_rationals(&n, &d).expect("normal is nonzero")
    }

    /// The rational coefficients as display floats `[A, B, C, D]` normalized to a unit normal.
    pub fn to_f64_unit(&self) -> [f64; 4] {
        let [a, b, c, d] = self.approx;
        let n = (a * a + b * b + c * c).sqrt();
        if n.is_finite() && n > 0.0 {
            return [a / n, b / n, c / n, d / n];
        }
        let r: Vec<f64> = self
            .c
            .iter()
            .map(|v| rational_to_f64(&Rational::from(v.clone())))
            .collect();
        [r[0], r[1], r[2], r[3]]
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
}
