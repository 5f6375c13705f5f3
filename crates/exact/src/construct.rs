//! Exact constructions: new points and planes from old ones.

pub mod moments;
pub mod rotation;
pub mod triangles;

use crate::number::{Int, Rational};
use crate::plane::Plane;
use crate::point::Point;
use crate::predicates::{det3_exact, det3_i128, exact_ints, small_ints, SMALL_DIFF_LIMIT};
use std::ops::{Add, AddAssign, Mul, Sub};

/// The plane through `a`, `b`, `c`, oriented by the right-hand rule (normal
/// `(b − a) × (c − a)`); `None` when the points are collinear.
pub fn plane_through(a: &Point, b: &Point, c: &Point) -> Option<Plane> {
    if let Some(p) = plane_through_small(a, b, c) {
        return p;
    }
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

/// [`plane_through`] in `i128` when every homogeneous integer is below
/// `2^39` (integral points: differences below `2^40`, normal entries below
/// `2^81`, offset below `2^123`; otherwise 3×3 minors below `2^123`).
/// `None` when the inputs are too large for it.
fn plane_through_small(a: &Point, b: &Point, c: &Point) -> Option<Option<Plane>> {
    let lim = SMALL_DIFF_LIMIT;
    let [ha, hb, hc] = [a, b, c].map(|p| small_ints(p.homogeneous_approx(), lim));
    let (ha, hb, hc) = (ha?, hb?, hc?);
    let [ha, hb, hc] = [ha, hb, hc].map(|h| h.map(i128::from));
    if ha[3] == hb[3] && hb[3] == hc[3] {
        // one denominator w (1 for integer points): with X = w·p the plane
        // is (w n)·x = n·X_a for n = (X_b − X_a) × (X_c − X_a), a positive
        // multiple of the minors' plane (w below 2^39)
        let w = ha[3];
        let u = [hb[0] - ha[0], hb[1] - ha[1], hb[2] - ha[2]];
        let v = [hc[0] - ha[0], hc[1] - ha[1], hc[2] - ha[2]];
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        let d = n[0] * ha[0] + n[1] * ha[1] + n[2] * ha[2];
        return Some(Plane::from_i128(w * n[0], w * n[1], w * n[2], d));
    }
    let minor = |cols: [usize; 3]| det3_i128(&[ha, hb, hc].map(|h| cols.map(|j| h[j])));
    let a_ = minor([1, 2, 3]);
    let b_ = -minor([0, 2, 3]);
    let c_ = minor([0, 1, 3]);
    let e = -minor([0, 1, 2]);
    Some(Plane::from_i128(a_, b_, c_, -e))
}

/// The common point of three planes; `None` when their normals are linearly
/// dependent (no single common point).
pub fn intersect_planes(p: &Plane, q: &Plane, r: &Plane) -> Option<Point> {
    if let Some(found) = intersect_planes_guessed(p, q, r) {
        return found;
    }
    // Cramer's rule, each 3×3 determinant expanded along p's row over the
    // 2×2 minors of q's and r's rows (in i128 when every coefficient is
    // below 2^53: the minors stay below 2^107).
    let pc = p.coefficients();
    let minors: [[Int; 4]; 4] =
        if let (Some(qs), Some(rs)) = (exact_ints(q.approx()), exact_ints(r.approx())) {
            let m = |i: usize, j: usize| {
                Int::from(qs[i] as i128 * rs[j] as i128 - qs[j] as i128 * rs[i] as i128)
            };
            [0, 1, 2, 3].map(|i| [0, 1, 2, 3].map(|j| if i < j { m(i, j) } else { Int::ZERO }))
        } else {
            let (qc, rc) = (q.coefficients(), r.coefficients());
            let m = |i: usize, j: usize| &qc[i] * &rc[j] - &qc[j] * &rc[i];
            [0, 1, 2, 3].map(|i| [0, 1, 2, 3].map(|j| if i < j { m(i, j) } else { Int::ZERO }))
        };
    let minor = |i: usize, j: usize| -> Int {
        if i < j {
            minors[i][j].clone()
        } else {
            -minors[j][i].clone()
        }
    };
    // the determinant of the 3×3 matrix of the three planes' columns `cols`
    let det = |cols: [usize; 3]| -> Int {
        let [a, b, c] = cols;
        &pc[a] * minor(b, c) - &pc[b] * minor(a, c) + &pc[c] * minor(a, b)
    };
    let d = det([0, 1, 2]);
    if d.is_zero() {
        return None;
    }
    Point::from_homogeneous(det([3, 1, 2]), det([0, 3, 2]), det([0, 1, 3]), d)
}

/// [`intersect_planes`] for planes whose coefficients are below `2^53`:
/// the determinants exactly as `H·2^64 + L` in `i128` parts, a guess of
/// the point with small denominators from their `f64` ratios (continued
/// fractions), and an exact check that the guess lies on all three planes.
/// Independent planes meet in one point only, so a checked guess is the
/// intersection. `None` when the inputs are too large or the guess fails
/// (the caller then computes it in big integers).
fn intersect_planes_guessed(p: &Plane, q: &Plane, r: &Plane) -> Option<Option<Point>> {
    /// The guessed homogeneous coordinates stay below this (`2^60`).
    const LIMIT: i128 = 1 << 60;
    let [ps, qs, rs] = [p, q, r].map(|pl| exact_ints(pl.approx()));
    let (ps, qs, rs) = (ps?, qs?, rs?);
    // minors below 2^107, split as m = hi·2^64 + lo with 0 ≤ lo < 2^64
    let minor = |i: usize, j: usize| qs[i] as i128 * rs[j] as i128 - qs[j] as i128 * rs[i] as i128;
    let det = |cols: [usize; 3]| -> (i128, i128) {
        let [a, b, c] = cols;
        let mut hi = 0i128;
        let mut lo = 0i128;
        for (k, m, sign) in [
            (a, minor(b, c), 1),
            (b, minor(a, c), -1),
            (c, minor(a, b), 1),
        ] {
            let pk = sign * ps[k] as i128;
            hi += pk * (m >> 64);
            lo += pk * (m & 0xFFFF_FFFF_FFFF_FFFF);
        }
        // |hi| < 2^98, |lo| < 2^119: carry lo's high part into hi
        (hi + (lo >> 64), lo & 0xFFFF_FFFF_FFFF_FFFF)
    };
    let d = det([0, 1, 2]);
    if d == (0, 0) {
        return Some(None);
    }
    let to_f64 = |(hi, lo): (i128, i128)| hi as f64 * 18_446_744_073_709_551_616.0 + lo as f64;
    let df = to_f64(d);
    let xs = [det([3, 1, 2]), det([0, 3, 2]), det([0, 1, 3])].map(|x| to_f64(x) / df);
    // a common denominator: from the first coordinate's fraction, widened
    // (lcm) by any coordinate that it does not make near-integral
    let mut w: i128 = 1;
    for &x in &xs {
        let t = x * w as f64;
        if (t - t.round()).abs() <= 1e-13 * t.abs().max(1.0) {
            continue;
        }
        let (_, k) = small_fraction(x)?;
        w = w / crate::plane::gcd_u128(w as u128, k as u128) as i128 * k as i128;
        if w > 1 << 52 {
            return None;
        }
    }
    let mut h = [0i128; 3];
    for (hi, &x) in h.iter_mut().zip(&xs) {
        let t = (x * w as f64).round();
        if t.abs() >= LIMIT as f64 {
            return None;
        }
        *hi = t as i128;
    }
    // products below 2^113, sums below 2^115
    let on = |c: &[i64; 4]| {
        c[0] as i128 * h[0] + c[1] as i128 * h[1] + c[2] as i128 * h[2] == c[3] as i128 * w
    };
    if on(&ps) && on(&qs) && on(&rs) {
        Some(Point::from_i128([h[0], h[1], h[2], w]))
    } else {
        None
    }
}

/// The fraction `h/k` (`0 < k ≤ 2^40`) that the continued fraction of `x`
/// reaches first within `10^-13` relative of `x`; `None` when there is none
/// or the numbers grow too large. Only a guess: callers check it exactly.
fn small_fraction(x: f64) -> Option<(i64, i64)> {
    const BIG: f64 = 4_503_599_627_370_496.0; // 2^52
    if !x.is_finite() || x.abs() > BIG {
        return None;
    }
    let tol = 1e-13 * x.abs().max(1.0);
    let (mut h0, mut h1, mut k0, mut k1) = (0i64, 1i64, 1i64, 0i64);
    let mut rest = x;
    for _ in 0..64 {
        let a = rest.floor();
        if a.abs() > BIG {
            return None;
        }
        let a = a as i64;
        let h2 = a.checked_mul(h1)?.checked_add(h0)?;
        let k2 = a.checked_mul(k1)?.checked_add(k0)?;
        if k2 > 1 << 40 {
            return None;
        }
        if (x * k2 as f64 - h2 as f64).abs() <= tol * k2 as f64 {
            return Some((h2, k2));
        }
        let f = rest - a as f64;
        if f <= 0.0 {
            return None;
        }
        rest = 1.0 / f;
        (h0, h1, k0, k1) = (h1, h2, k1, k2);
    }
    None
}

/// The plane with normal `n` through `p` (`n · x = n · p`); `None` when `n`
/// is zero.
pub fn plane_with_normal_through(n: &[Int; 3], p: &Point) -> Option<Plane> {
    let nr = n.clone().map(Rational::from);
    let c = p.coords();
    let d = &nr[0] * &c[0] + &nr[1] * &c[1] + &nr[2] * &c[2];
    Plane::from_rationals(&nr, &d)
}

/// The plane through the first vertex of the polygon `vs` over `points`
/// with the polygon's exact Newell normal `Σ p_i × p_(i+1)` (twice its
/// vector area): the polygon's plane when it is planar, oriented so that its
/// vertex order is counter-clockwise seen from the normal's side; `None`
/// when the normal is zero. A triangle's Newell normal is
/// `(b − a) × (c − a)`, so triangles are [`plane_through`].
pub fn newell_plane(points: &[Point], vs: &[usize]) -> Option<Plane> {
    if vs.len() == 3 {
        return plane_through(&points[vs[0]], &points[vs[1]], &points[vs[2]]);
    }
    let c: Vec<[Rational; 3]> = vs.iter().map(|&v| points[v].coords()).collect();
    let mut n = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
    for i in 0..c.len() {
        let (a, b) = (&c[i], &c[(i + 1) % c.len()]);
        n[0] += &a[1] * &b[2] - &a[2] * &b[1];
        n[1] += &a[2] * &b[0] - &a[0] * &b[2];
        n[2] += &a[0] * &b[1] - &a[1] * &b[0];
    }
    let d = &n[0] * &c[0][0] + &n[1] * &c[0][1] + &n[2] * &c[0][2];
    Plane::from_rationals(&n, &d)
}

/// The point of `plane` that keeps `near`'s coordinates other than `axis`
/// and solves the plane's equation for coordinate `axis`; `None` when the
/// normal has no component along `axis`.
pub fn point_on_plane_along_axis(plane: &Plane, near: &Point, axis: usize) -> Option<Point> {
    let n = plane.normal().map(|x| Rational::from(x.clone()));
    if n[axis] == Rational::ZERO {
        return None;
    }
    let c = near.coords();
    let mut rest = Rational::from(plane.offset().clone());
    for i in 0..3 {
        if i != axis {
            rest -= &n[i] * &c[i];
        }
    }
    let mut out = c.clone();
    out[axis] = rest / &n[axis];
    Some(Point::from_rationals(&out))
}

/// Six times the signed volume and 24 times the first moments (about the
/// origin) of the region bounded by the closed polygon set `loops` over
/// `points`, exactly: the sums over a fan of every loop of the tetrahedra on
/// the origin. The volume is `s / 6`, the centroid `t / (4 s)`.
pub fn polygon_moments<'a>(
    points: &[Point],
    loops: impl Iterator<Item = &'a [usize]>,
) -> (Rational, [Rational; 3]) {
    if points.iter().all(Point::is_integral) {
        let coord = |v: usize| {
            let h = points[v].homogeneous();
            [h[0].clone(), h[1].clone(), h[2].clone()]
        };
        let (s, t) = fan_moments(loops, coord, || Int::ZERO);
        return (Rational::from(s), t.map(Rational::from));
    }
    fan_moments(loops, |v| points[v].coords(), || Rational::ZERO)
}

/// The triple product `a · (b × c)`, in any ring.
pub(crate) fn triple<N>(a: &[N; 3], b: &[N; 3], c: &[N; 3]) -> N
where
    N: Add<Output = N> + Sub<Output = N>,
    for<'x> &'x N: Mul<&'x N, Output = N> + Mul<N, Output = N>,
{
    &a[0] * (&b[1] * &c[2] - &b[2] * &c[1]) - &a[1] * (&b[0] * &c[2] - &b[2] * &c[0])
        + &a[2] * (&b[0] * &c[1] - &b[1] * &c[0])
}

/// [`polygon_moments`] in the number type of `coord` (integers when every
/// point is integral, rationals otherwise).
fn fan_moments<'a, N>(
    loops: impl Iterator<Item = &'a [usize]>,
    coord: impl Fn(usize) -> [N; 3],
    zero: impl Fn() -> N,
) -> (N, [N; 3])
where
    N: Add<Output = N> + Sub<Output = N> + AddAssign,
    for<'x> &'x N: Mul<&'x N, Output = N> + Mul<N, Output = N> + Add<&'x N, Output = N>,
{
    let mut s = zero();
    let mut t = [zero(), zero(), zero()];
    for l in loops {
        let a = coord(l[0]);
        for k in 1..l.len() - 1 {
            let (b, c) = (coord(l[k]), coord(l[k + 1]));
            let det = triple(&a, &b, &c);
            for i in 0..3 {
                t[i] += &det * (&(&a[i] + &b[i]) + &c[i]);
            }
            s += det;
        }
    }
    (s, t)
}

/// The definition of [`intersect_planes`] (Cramer's rule on full 3×3
/// determinants), to test the expansion against.
#[cfg(test)]
fn intersect_planes_by_cramer(p: &Plane, q: &Plane, r: &Plane) -> Option<Point> {
    let rows = [p, q, r].map(Plane::coefficients);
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

/// The plane through the distinct points `a` and `b` of `plane` that is
/// perpendicular to `plane` (it contains `plane`'s normal direction), so
/// that it meets `plane` exactly in the line `ab`; oriented so that the
/// points of `plane` to the left of `a → b`, seen from `plane`'s normal
/// side, are below it. `None` when `a == b`.
pub fn plane_across(plane: &Plane, a: &Point, b: &Point) -> Option<Plane> {
    let n = plane.normal().map(|x| Rational::from(x.clone()));
    let c = a.translated(&n);
    // (b − a) × n points to the right of a → b seen from the normal side
    plane_through(a, b, &c)
}

/// The average of the points (their centroid as a point set); `None` for
/// no points. Computed on the homogeneous integers (one normalization).
pub fn average(points: &[&Point]) -> Option<Point> {
    let first = points.first()?;
    // running sum as homogeneous (X, Y, Z, W): x/w + X/W = (x W + X w) / (w W)
    let mut acc: [Int; 4] = first.homogeneous().clone();
    for p in &points[1..] {
        let h = p.homogeneous();
        if h[3] == acc[3] {
            for k in 0..3 {
                acc[k] += &h[k];
            }
        } else {
            let (w, big_w) = (h[3].clone(), acc[3].clone());
            for k in 0..3 {
                acc[k] = &acc[k] * &w + &h[k] * &big_w;
            }
            acc[3] = &w * &big_w;
        }
    }
    acc[3] *= Int::from(points.len() as u64);
    let [x, y, z, w] = acc;
    Point::from_homogeneous(x, y, z, w)
}

/// `(w·p + q) / (w + 1)`: the point of the segment `pq` at parameter
/// `1 / (w + 1)` from `p`.
pub fn weighted_towards(p: &Point, q: &Point, w: u64) -> Point {
    let (cp, cq) = (p.coords(), q.coords());
    let wr = Rational::from(w);
    let d = Rational::from(w + 1);
    let c = [0, 1, 2].map(|k| (&cp[k] * &wr + &cq[k]) / &d);
    Point::from_rationals(&c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::predicates::{side, Side};
    use proptest::prelude::*;
    use steinitz_base::cube;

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
    fn moments_of_a_unit_cube_and_points_on_planes() {
        // the unit cube [0, 1]³ in two number types: volume 1, centroid 1/2
        let ints: Vec<Point> = (0..8)
            .map(|i| {
                let c = cube::corner(i).map(i64::from);
                Point::from_ints(c[0], c[1], c[2])
            })
            .collect();
        let mut halves = ints.clone();
        halves.push(Point::from_homogeneous(1.into(), 1.into(), 1.into(), 2.into()).unwrap());
        for pts in [&ints, &halves] {
            let (s, t) = polygon_moments(pts, cube::FACES.iter().map(<[usize; 4]>::as_slice));
            assert_eq!(s, Rational::from(6));
            let half = Rational::from_parts(1.into(), 2u8.into());
            assert_eq!(
                t.map(|m| m / (&s * Rational::from(4))),
                [0, 1, 2].map(|_| half.clone())
            );
        }
        let pl = Plane::new(1.into(), 2.into(), 4.into(), 8.into()).unwrap();
        let p = point_on_plane_along_axis(&pl, &Point::from_ints(1, 1, 100), 2).unwrap();
        assert_eq!(p.to_string(), "(1, 1, 5/4)");
        assert_eq!(side(&pl, &p), Side::On);
        let through = plane_with_normal_through(&[2, 4, 8].map(Int::from), &p).unwrap();
        assert_eq!(through, pl);
        assert!(plane_with_normal_through(&[0, 0, 0].map(Int::from), &p).is_none());
        let vertical = Plane::new(1.into(), 0.into(), 0.into(), 3.into()).unwrap();
        assert!(point_on_plane_along_axis(&vertical, &p, 2).is_none());
    }

    #[test]
    fn newell_planes_of_polygons() {
        // an L-shaped hexagon in z = 2 (reflex at its fourth corner),
        // counter-clockwise seen from +z
        let pts: Vec<Point> = [[0, 0], [2, 0], [2, 1], [1, 1], [1, 2], [0, 2]]
            .iter()
            .map(|&[x, y]| Point::from_ints(x, y, 2))
            .collect();
        let l: Vec<usize> = (0..6).collect();
        let pl = newell_plane(&pts, &l).unwrap();
        assert_eq!(pl.to_string(), "0x + 0y + 1z = 2");
        assert_eq!(pl.normal_norm2(), Int::ONE);
        // (1/2, 0, 5/2): w = 2, so the value is 2 · (5/2 − 2)
        let above = Point::from_i128([1, 0, 5, 2]).unwrap();
        assert_eq!(crate::predicates::side_value(&pl, &above), Int::ONE);
        let reversed: Vec<usize> = l.iter().rev().copied().collect();
        assert_eq!(newell_plane(&pts, &reversed).unwrap(), pl.flipped());
        // a triangle: the plane through its corners
        assert_eq!(
            newell_plane(&pts, &[0, 2, 4]),
            plane_through(&pts[0], &pts[2], &pts[4])
        );
        // collinear corners: no plane
        let line: Vec<Point> = (0..4).map(|i| Point::from_ints(i, 2 * i, 0)).collect();
        assert!(newell_plane(&line, &[0, 1, 2, 3]).is_none());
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

    /// Homogeneous integers `(x, y, z, w)` of a plane with small
    /// coefficients of mixed sizes (the guess may fail or not apply).
    fn small_plane() -> impl Strategy<Value = (i128, i128, i128, i128)> {
        (
            -(1i128 << 40)..=1 << 40,
            -9i128..=9,
            -(1i128 << 20)..=1 << 20,
            -(1i128 << 45)..=1 << 45,
        )
    }

    proptest! {
        /// Planes through a vertex of a fine mesh (6-decimal coordinates)
        /// and four of its neighbours, and two arbitrary small planes: the
        /// guess, where it answers, and the whole construction agree with
        /// Cramer's rule on every triple, and the guess finds the vertex
        /// wherever three of the mesh planes are independent.
        #[test]
        fn guessed_intersections_agree_with_cramer(
            base in proptest::array::uniform3(-1_000_000i128..=1_000_000),
            offsets in proptest::array::uniform4(proptest::array::uniform3(-3000i128..=3000)),
            extra in proptest::array::uniform2(small_plane()),
        ) {
            let corner = |d: [i128; 3]| {
                Point::from_i128([base[0] + d[0], base[1] + d[1], base[2] + d[2], 1_000_000]).unwrap()
            };
            let vertex = corner([0; 3]);
            let pts: Vec<Point> = offsets.iter().map(|&d| corner(d)).collect();
            let mesh: Vec<Plane> = [(0, 1), (1, 2), (2, 3), (0, 3)]
                .iter()
                .filter_map(|&(a, b)| plane_through(&vertex, &pts[a], &pts[b]))
                .collect();
            let planes: Vec<(Plane, bool)> = mesh
                .into_iter()
                .map(|p| (p, true))
                .chain(extra.iter().filter_map(|&(a, b, c, d)| Plane::from_i128(a, b, c, d)).map(|p| (p, false)))
                .collect();
            for (a, on_a) in &planes {
                for (b, on_b) in &planes {
                    for (c, on_c) in &planes {
                        let exact = intersect_planes_by_cramer(a, b, c);
                        let g = intersect_planes_guessed(a, b, c);
                        if *on_a && *on_b && *on_c && exact.is_some() {
                            prop_assert_eq!(&g, &Some(Some(vertex.clone())));
                        }
                        if let Some(g) = g {
                            prop_assert_eq!(&g, &exact);
                        }
                        prop_assert_eq!(intersect_planes(a, b, c), exact);
                    }
                }
            }
        }
    }

    #[test]
    fn expansion_agrees_with_cramer_small_and_big() {
        let i = |v: i128| Int::from(v);
        let big = Int::from(3u8).pow(60); // beyond 2^53: the big-integer minors
        let planes = [
            Plane::new(i(1), i(2), i(3), i(4)).unwrap(),
            Plane::new(i(-5), i(7), i(1), i(-2)).unwrap(),
            Plane::new(i(2), i(0), i(-9), i(11)).unwrap(),
            Plane::new(big.clone(), i(1), i(-1), i(5)).unwrap(),
            Plane::new(i(3), &big + i(1), i(2), -big.clone()).unwrap(),
            Plane::new(i(1 << 50), i(3 << 49), i(-(1 << 51)), i(7)).unwrap(),
        ];
        for a in &planes {
            for b in &planes {
                for c in &planes {
                    assert_eq!(
                        intersect_planes(a, b, c),
                        intersect_planes_by_cramer(a, b, c)
                    );
                }
            }
        }
    }

    #[test]
    fn small_and_big_plane_through_agree() {
        // 2^45 is beyond the i128 path's 2^39 limit: both paths, same planes
        let h = |x: i128, y: i128, z: i128, w: i128| Point::from_i128([x, y, z, w]).unwrap();
        let s = 1i128 << 45;
        let pts = [
            h(1, 2, 3, 1),
            h(-4, 5, 1, 1),
            h(7, -1, 2, 3),
            h(s + 1, 3, -s, 1),
            h(5, s, 2, 7),
            h(s, s + 3, 1, s - 1),
            h(3, 8, -2, 7),
            h(-9, 1, 5, 7),
            h(1, -1, 11, 7),
        ];
        for a in &pts {
            for b in &pts {
                for c in &pts {
                    let p = plane_through(a, b, c);
                    if let Some(p) = &p {
                        for q in [a, b, c] {
                            assert_eq!(side(p, q), Side::On);
                        }
                    }
                    // same as the plane through the points scaled by 1 (big path untouched):
                    // compare with the homogeneous minors computed in big integers
                    let [ha, hb, hc] = [a, b, c].map(|p| p.homogeneous().clone());
                    let minor = |cols: [usize; 3]| {
                        det3_exact(&[&ha, &hb, &hc].map(|h| cols.map(|j| h[j].clone())))
                    };
                    let want = Plane::new(
                        minor([1, 2, 3]),
                        -minor([0, 2, 3]),
                        minor([0, 1, 3]),
                        minor([0, 1, 2]),
                    );
                    assert_eq!(p, want);
                }
            }
        }
    }
}
