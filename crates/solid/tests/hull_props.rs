//! The exact convex hull on random point sets with coplanar, collinear and
//! repeated points: every point lies on or inside every face, every vertex
//! is an input point, and the hull is a valid convex solid.

use proptest::prelude::*;
use steinitz_exact::predicates::{edge_convexity, side_sign, Sign};
use steinitz_exact::{Point, Rational};
use steinitz_solid::hull::{convex_hull, HullError};
use steinitz_solid::measure::volume;

fn check_hull(points: &[Point]) -> Result<(), TestCaseError> {
    let s = match convex_hull(points) {
        Ok(s) => s,
        Err(HullError::Flat { .. } | HullError::Empty) => return Ok(()),
        Err(e) => return Err(TestCaseError::fail(format!("hull failed: {e}"))),
    };
    prop_assert_eq!(s.shells().len(), 1);
    prop_assert!(volume(&s) > Rational::ZERO);
    for v in s.vertices() {
        prop_assert!(
            points.contains(v),
            "vertex {:?} is not an input point",
            v.to_f64()
        );
    }
    for f in s.faces() {
        prop_assert_eq!(f.hole_count(), 0);
        for p in points {
            prop_assert!(
                side_sign(&f.plane, p) != Sign::Positive,
                "a point lies outside a face"
            );
        }
    }
    for e in s.edges() {
        let (a, b) = (&s.faces()[e.faces[0]].plane, &s.faces()[e.faces[1]].plane);
        let sign = edge_convexity(
            a,
            b,
            &s.vertices()[e.vertices[0]],
            &s.vertices()[e.vertices[1]],
        );
        prop_assert!(sign == Sign::Positive, "an edge is flat or reflex");
    }
    Ok(())
}

/// Points on a small integer grid, so that many are coplanar or collinear.
fn grid_point() -> impl Strategy<Value = Point> {
    (0i64..4, 0i64..4, 0i64..4).prop_map(|(x, y, z)| Point::from_ints(x, y, z))
}

/// Points with small rational coordinates.
fn rational_point() -> impl Strategy<Value = Point> {
    let c = (-40i64..40, 1i64..7).prop_map(|(n, d)| Rational::from(n) / Rational::from(d));
    (c.clone(), c.clone(), c).prop_map(|(x, y, z)| Point::from_rationals(&[x, y, z]))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn grid_points(points in prop::collection::vec(grid_point(), 1..60)) {
        check_hull(&points)?;
    }

    #[test]
    fn rational_points(points in prop::collection::vec(rational_point(), 1..80)) {
        check_hull(&points)?;
    }

    #[test]
    fn points_on_a_sphere_like_shell(n in 4usize..200) {
        // integer points near a sphere: many cocircular and coplanar quadruples
        let mut points = Vec::new();
        for i in 0..n as i64 {
            let t = i as f64 * 2.399_963;
            let z = 1.0 - 2.0 * (i as f64 + 0.5) / n as f64;
            let r = (1.0 - z * z).sqrt();
            let q = |v: f64| (v * 20.0).round() as i64;
            points.push(Point::from_ints(q(r * t.cos()), q(r * t.sin()), q(z)));
        }
        check_hull(&points)?;
    }
}
