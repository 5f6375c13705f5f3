//! Exact constructions: new points and planes from old ones.

use crate::number::Int;
use crate::plane::Plane;
use crate::point::Point;
use crate::predicates::det3_exact;

/// The plane through `a`, `b`, `c`, oriented by the right-hand rule (normal
/// `(b − a) × (c − a)`); `None` when the points are collinear.
pub fn plane_through(a: &Point, b: &Point, c: &Point) -> Option<Plane> {
    let [ha, hb, hc] = [a.homogeneous(), b.homogeneous(), c.homogeneous()];
    if a.is_integral() && b.is_integral() && c.is_integral() {
        let u = [&hb[0] - &ha[0], &hb[1] - &ha[1], &hb[2] - &ha[2]];
        let v = [&hc[0] - &ha[0], &hc[1] - &ha[1], &hc[2] - &ha[2]];
        let n = [
            &u[1] * &v[2] - &u[2] * &v[1],
            &u[2] * &v[0] - &u[0] * &v[2],
            &u[0] * &v[1] - &u[1] * &v[0],
        ];
        let d = &n[0] * &ha[0] + &n[1] * &ha[1] + &n[2] * &ha[2];
        let [x, y, z] = n;
        return Plane::new(x, y, z, d);
    }
    // Homogeneous form: the coefficients are the signed 3×3 minors of the
    // 3×4 matrix of the points (w > 0 keeps the right-hand orientation).
    let minor = |cols: [usize; 3]| det3_exact(&[ha, hb, hc].map(|h| cols.map(|j| h[j].clone())));
    let a_ = minor([1, 2, 3]);
    let b_ = -minor([0, 2, 3]);
    let c_ = minor([0, 1, 3]);
    let e = -minor([0, 1, 2]);
    Plane::new(a_, b_, c_, -e)
}

/// The common point of three planes; `None` when their normals are linearly
/// dependent (no single common point).
pub fn intersect_planes(p: &Plane, q: &Plane, r: &Plane) -> Option<Point> {
    let rows = [p, q, r].map(|pl| pl.coefficients());
    let col = |j: usize| -> [[Int; 3]; 3] {
        rows.map(|c| [0, 1, 2].map(|k| if k == j { c[3].clone() } else { c[k].clone() }))
    };
    let det = det3_exact(&rows.map(|c| [c[0].clone(), c[1].clone(), c[2].clone()]));
    if det.is_zero() {
        return None;
    }
    Point::from_homogeneous(
        det3_exact(&col(0)),
        det3_exact(&col(1)),
        det3_exact(&col(2)),
        det,
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::predicates::{side, Side};

    #[test]
    fn plane_through_and_back() {
        let a = Point::from_ints(1, 0, 0);
        let b = Point::from_ints(0, 1, 0);
        let c = Point::from_ints(0, 0, 1);
        let pl = plane_through(&a, &b, &c).unwrap();
        assert_eq!(pl.to_string(), "1x + 1y + 1z = 1");
        assert!(plane_through(&a, &a, &c).is_none());
        let h = |x: i64, y: i64, z: i64, w: i64| {
            Point::from_homogeneous(x.into(), y.into(), z.into(), w.into()).unwrap()
        };
        // same points given with denominators: same plane
        let pl2 = plane_through(&h(2, 0, 0, 2), &h(0, 3, 0, 3), &h(0, 0, 5, 5)).unwrap();
        assert_eq!(pl, pl2);
        let pl3 = plane_through(&h(1, 0, 0, 2), &h(0, 1, 0, 2), &h(0, 0, 1, 2)).unwrap();
        assert_eq!(pl3.to_string(), "2x + 2y + 2z = 1");
        for p in [&a, &b, &c] {
            assert_eq!(side(&pl, p), Side::On);
        }
    }

    #[test]
    fn three_planes_meet() {
        let x = Plane::new(1.into(), 0.into(), 0.into(), 1.into()).unwrap();
        let y = Plane::new(0.into(), 2.into(), 0.into(), 1.into()).unwrap();
        let z = Plane::new(1.into(), 1.into(), 3.into(), 0.into()).unwrap();
        let p = intersect_planes(&x, &y, &z).unwrap();
        assert_eq!(p.to_string(), "(1, 1/2, -1/2)");
        assert!(intersect_planes(&x, &x.flipped(), &y).is_none());
    }
}
