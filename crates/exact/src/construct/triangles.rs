//! The common points of two closed triangles, constructed exactly: a
//! point, a segment or a convex polygon with rational corners. The
//! predicates of [`crate::predicates::triangles`] decide whether and how two
//! triangles meet; this gives the where, for reports.

use crate::construct::plane_through;
use crate::number::{Int, Rational};
use crate::plane::Plane;
use crate::point::Point;
use crate::predicates::triangles::{cmp_coordinate, Flat};
use crate::predicates::{orient3d, Sign};
use std::cmp::Ordering;

/// The common points of two closed triangles.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Intersection {
    /// One point.
    Point(Point),
    /// The closed segment between two different points.
    Segment(Point, Point),
    /// A convex polygon of positive area (the triangles lie in one plane):
    /// different points whose hull it is — its corners, perhaps with some
    /// points of its sides.
    Polygon(Vec<Point>),
}

impl Intersection {
    /// A point of the relative interior: the point itself, the segment's
    /// midpoint, the average of the polygon's points. It lies in the hull of
    /// no proper part of the boundary, so it is away from any corner or edge
    /// the two triangles have in common whenever the intersection is more
    /// than that corner or edge.
    pub fn inner_point(&self) -> Point {
        match self {
            Intersection::Point(p) => p.clone(),
            Intersection::Segment(a, b) => average(&[a.clone(), b.clone()]),
            Intersection::Polygon(ps) => average(ps),
        }
    }
}

/// The exact average of points.
fn average(points: &[Point]) -> Point {
    let n = Rational::from(points.len());
    let mut sum = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
    for p in points {
        for (s, c) in sum.iter_mut().zip(p.coords()) {
            *s += c;
        }
    }
    Point::from_rationals(&sum.map(|s| s / &n))
}

/// The common points of the closed non-degenerate triangles `t` and `u`,
/// or `None` when they have none.
pub fn triangle_intersection(t: [&Point; 3], u: [&Point; 3]) -> Option<Intersection> {
    let su = u.map(|x| orient3d(t[0], t[1], t[2], x));
    if su == [Sign::Zero; 3] {
        return coplanar_intersection(t, u);
    }
    let pt = plane_through(t[0], t[1], t[2]).expect("a non-degenerate triangle");
    let pu = plane_through(u[0], u[1], u[2]).expect("a non-degenerate triangle");
    // each triangle meets the other's plane in a segment (or a point) of
    // the planes' common line; the common points are their overlap
    let a = in_plane(t, &pu)?;
    let b = in_plane(u, &pt)?;
    let dir = pt.normal_cross(&pu);
    let k = (0..3)
        .find(|&k| !dir[k].is_zero())
        .expect("planes that are not parallel");
    let lo = max_along(&a.0, &b.0, k);
    let hi = min_along(&a.1, &b.1, k);
    match cmp_coordinate(lo, hi, k) {
        Ordering::Greater => None,
        Ordering::Equal => Some(Intersection::Point(lo.clone())),
        Ordering::Less => Some(Intersection::Segment(lo.clone(), hi.clone())),
    }
}

fn max_along<'a>(a: &'a Point, b: &'a Point, k: usize) -> &'a Point {
    if cmp_coordinate(a, b, k) == Ordering::Less {
        b
    } else {
        a
    }
}

fn min_along<'a>(a: &'a Point, b: &'a Point, k: usize) -> &'a Point {
    if cmp_coordinate(a, b, k) == Ordering::Greater {
        b
    } else {
        a
    }
}

/// `A x + B y + C z − D w` for the plane's coefficients and the point's
/// homogeneous coordinates: the sign of the point's side, and a weight for
/// cutting segments.
fn plane_value(plane: &Plane, p: &Point) -> Int {
    let c = plane.coefficients();
    let h = p.homogeneous();
    &c[0] * &h[0] + &c[1] * &h[1] + &c[2] * &h[2] - &c[3] * &h[3]
}

/// The points of triangle `t` on `plane` (which does not contain it), as
/// the two ends (perhaps equal) of the segment they form, in no particular
/// order; `None` when there are none.
fn in_plane(t: [&Point; 3], plane: &Plane) -> Option<(Point, Point)> {
    let v = t.map(|p| plane_value(plane, p));
    let mut pts: Vec<Point> = Vec::with_capacity(2);
    for i in 0..3 {
        if v[i].is_zero() {
            pts.push(t[i].clone());
        }
    }
    for i in 0..3 {
        let j = (i + 1) % 3;
        if (v[i] > Int::ZERO && v[j] < Int::ZERO) || (v[i] < Int::ZERO && v[j] > Int::ZERO) {
            // v_j·P_i − v_i·P_j lies on the plane, between P_i and P_j
            let (hi, hj) = (t[i].homogeneous(), t[j].homogeneous());
            let h: [Int; 4] = [0, 1, 2, 3].map(|k| &v[j] * &hi[k] - &v[i] * &hj[k]);
            let [x, y, z, w] = h;
            pts.push(Point::from_homogeneous(x, y, z, w).expect("a point between two points"));
        }
    }
    match pts.len() {
        0 => None,
        1 => Some((pts[0].clone(), pts[0].clone())),
        _ => {
            let (a, b) = (pts[0].clone(), pts[1].clone());
            // the ends in the order of a coordinate along which they differ
            match (0..3).find(|&k| cmp_coordinate(&a, &b, k) != Ordering::Equal) {
                None => Some((a.clone(), a)),
                Some(k) if cmp_coordinate(&a, &b, k) == Ordering::Greater => Some((b, a)),
                Some(_) => Some((a, b)),
            }
        }
    }
}

/// The common points of two triangles in one plane.
fn coplanar_intersection(t: [&Point; 3], u: [&Point; 3]) -> Option<Intersection> {
    let flat = Flat::of(t);
    let mut pts: Vec<Point> = Vec::new();
    let mut add = |p: Point| {
        if !pts.contains(&p) {
            pts.push(p);
        }
    };
    for p in t {
        if flat.in_triangle(p, u) {
            add(p.clone());
        }
    }
    for p in u {
        if flat.in_triangle(p, t) {
            add(p.clone());
        }
    }
    // the corners of the common polygon that are no corner of either
    // triangle: where an edge of one crosses an edge of the other
    for i in 0..3 {
        for j in 0..3 {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            let (c, d) = (u[j], u[(j + 1) % 3]);
            let o = [
                flat.orient(a, b, c),
                flat.orient(a, b, d),
                flat.orient(c, d, a),
                flat.orient(c, d, b),
            ];
            if !o.contains(&Sign::Zero) && o[0] != o[1] && o[2] != o[3] {
                add(crossing_point(flat, a, b, c, d));
            }
        }
    }
    match pts.len() {
        0 => None,
        1 => pts.pop().map(Intersection::Point),
        _ => {
            let flat_line =
                (2..pts.len()).all(|k| flat.orient(&pts[0], &pts[1], &pts[k]) == Sign::Zero);
            if flat_line {
                let k = (0..3)
                    .find(|&k| cmp_coordinate(&pts[0], &pts[1], k) != Ordering::Equal)
                    .expect("different points");
                let lo = pts
                    .iter()
                    .min_by(|p, q| cmp_coordinate(p, q, k))
                    .expect("points");
                let hi = pts
                    .iter()
                    .max_by(|p, q| cmp_coordinate(p, q, k))
                    .expect("points");
                Some(Intersection::Segment(lo.clone(), hi.clone()))
            } else {
                Some(Intersection::Polygon(pts))
            }
        }
    }
}

/// The point where the segments `ab` and `cd` of one plane cross properly.
fn crossing_point(flat: Flat, a: &Point, b: &Point, c: &Point, d: &Point) -> Point {
    let (i, j) = ((flat.axis + 1) % 3, (flat.axis + 2) % 3);
    let [a3, b3, c3, d3] = [a, b, c, d].map(Point::coords);
    let cross = |p: &[Rational; 3], q: &[Rational; 3], r: &[Rational; 3], s: &[Rational; 3]| {
        // (q − p) × (s − r) in the projection
        (&q[i] - &p[i]) * (&s[j] - &r[j]) - (&q[j] - &p[j]) * (&s[i] - &r[i])
    };
    // a + s (b − a) on the line cd: s = ((c − a) × (d − c)) / ((b − a) × (d − c))
    let s = cross(&a3, &c3, &c3, &d3) / cross(&a3, &b3, &c3, &d3);
    Point::from_rationals(&[0, 1, 2].map(|k| &a3[k] + &s * (&b3[k] - &a3[k])))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::predicates::triangles::{
        common_corners, point_in_triangle, triangle_contact, Contact,
    };

    fn p(x: i64, y: i64, z: i64) -> Point {
        Point::from_ints(x, y, z)
    }

    fn r(n: i64, d: i64) -> Rational {
        Rational::from_parts_signed(Int::from(n), Int::from(d))
    }

    #[test]
    fn crossing_triangles_meet_in_a_segment() {
        let t = [p(0, 0, 0), p(4, 0, 0), p(0, 4, 0)];
        let u = [p(1, 1, -1), p(1, 1, 1), p(5, 5, 0)];
        let got = triangle_intersection([&t[0], &t[1], &t[2]], [&u[0], &u[1], &u[2]]);
        // u meets z = 0 along (1, 1)–(3, 3); t ends at (2, 2)
        assert_eq!(got, Some(Intersection::Segment(p(1, 1, 0), p(2, 2, 0))));
        let m = got.unwrap().inner_point();
        assert_eq!(m, Point::from_rationals(&[r(3, 2), r(3, 2), r(0, 1)]));
    }

    #[test]
    fn overlapping_triangles_in_one_plane() {
        let t = [p(0, 0, 0), p(4, 0, 0), p(0, 4, 0)];
        let u = [p(1, -1, 0), p(3, -1, 0), p(1, 5, 0)];
        let Some(Intersection::Polygon(pts)) =
            triangle_intersection([&t[0], &t[1], &t[2]], [&u[0], &u[1], &u[2]])
        else {
            panic!("a polygon")
        };
        // where u's edges cross t's: (1, 0) and (8/3, 0) on y = 0, (2, 2) and (1, 3) on x + y = 4
        let want = [
            p(1, 0, 0),
            Point::from_rationals(&[r(8, 3), r(0, 1), r(0, 1)]),
            p(2, 2, 0),
            p(1, 3, 0),
        ];
        for w in &want {
            assert!(pts.contains(w), "{w} missing from {pts:?}");
        }
        assert_eq!(pts.len(), want.len());
    }

    #[test]
    fn apart_and_touching() {
        let t = [p(0, 0, 0), p(4, 0, 0), p(0, 4, 0)];
        let above = [p(0, 0, 1), p(4, 0, 1), p(0, 4, 1)];
        let tr = [&t[0], &t[1], &t[2]];
        assert_eq!(
            triangle_intersection(tr, [&above[0], &above[1], &above[2]]),
            None
        );
        let corner = [p(2, 2, 0), p(3, 3, 5), p(3, 2, 5)];
        assert_eq!(
            triangle_intersection(tr, [&corner[0], &corner[1], &corner[2]]),
            Some(Intersection::Point(p(2, 2, 0)))
        );
    }

    fn small() -> impl proptest::strategy::Strategy<Value = Vec<Point>> {
        use proptest::prelude::*;
        (
            proptest::collection::vec(proptest::array::uniform3(-2i64..=2), 7),
            proptest::bool::ANY,
            1i64..4,
        )
            .prop_map(|(c, flat, w)| {
                c.iter()
                    .map(|q| {
                        let z = if flat { q[0] - q[1] } else { q[2] };
                        Point::from_homogeneous(q[0].into(), q[1].into(), z.into(), w.into())
                            .unwrap()
                    })
                    .collect()
            })
    }

    proptest::proptest! {
        #![proptest_config(proptest::prelude::ProptestConfig { cases: 600, max_global_rejects: 20_000, ..Default::default() })]

        #[test]
        fn intersections_agree_with_contacts(pool in small(), ti in proptest::array::uniform3(0usize..7), ui in proptest::array::uniform3(0usize..7)) {
            let t = ti.map(|i| &pool[i]);
            let u = ui.map(|i| &pool[i]);
            let proper = |s: [&Point; 3]| !crate::predicates::collinear(s[0], s[1], s[2]);
            proptest::prop_assume!(proper(t) && proper(u));
            let contact = triangle_contact(t, u);
            let got = triangle_intersection(t, u);
            proptest::prop_assert_eq!(got.is_some(), contact != Contact::Disjoint);
            let Some(got) = got else { return Ok(()) };
            let m = got.inner_point();
            proptest::prop_assert!(point_in_triangle(&m, t) && point_in_triangle(&m, u));
            let common = common_corners(t, u);
            let on_common = match common.as_slice() {
                [(i, _)] => m == *t[*i],
                // on the closed common edge: collinear with it and within it
                [(i, _), (j, _)] => crate::predicates::collinear(t[*i], t[*j], &m)
                    && (0..3).all(|k| {
                        let (a, b) = (cmp_coordinate(&m, t[*i], k), cmp_coordinate(&m, t[*j], k));
                        a == Ordering::Equal || b == Ordering::Equal || a != b
                    }),
                _ => false,
            };
            // the inner point is away from the common corners' hull exactly when they cross
            proptest::prop_assert_eq!(on_common, contact == Contact::Shared);
            if contact == Contact::Shared {
                // then the intersection is the common corner or edge itself
                match common.as_slice() {
                    [(i, _)] => proptest::prop_assert_eq!(got, Intersection::Point(t[*i].clone())),
                    [(i, _), (j, _)] => proptest::prop_assert!(
                        got == Intersection::Segment(t[*i].clone(), t[*j].clone())
                            || got == Intersection::Segment(t[*j].clone(), t[*i].clone())
                    ),
                    _ => proptest::prop_assert!(false, "shared without common corners"),
                }
            }
        }
    }
}
