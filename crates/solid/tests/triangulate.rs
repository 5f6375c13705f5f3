//! The exact triangulation of faces with holes covers the face once, whatever
//! the order of the holes: a bridge from one hole to the boundary never runs
//! through another hole.

use steinitz_exact::predicates::triangles::{triangle_contact, Contact};
use steinitz_exact::{Plane, Point, Rational};
use steinitz_solid::triangulate::triangulate_face;
use steinitz_solid::Face;

/// Twice the signed area of a triangle in the plane z = const.
fn area2(p: &[Point], t: [usize; 3]) -> Rational {
    let [a, b, c] = t.map(|i| p[i].coords());
    (&b[0] - &a[0]) * (&c[1] - &a[1]) - (&b[1] - &a[1]) * (&c[0] - &a[0])
}

#[test]
fn holes_in_any_order_are_covered_once() {
    // a 60 × 30 plate with two square holes; the shortest bridges from the
    // left hole's corners run through the right hole's corner (40, 10)
    let corners = [
        (60, 0),
        (60, 30),
        (0, 30),
        (0, 0),
        (20, 20),
        (20, 10),
        (10, 10),
        (10, 20),
        (50, 20),
        (50, 10),
        (40, 10),
        (40, 20),
    ];
    let points: Vec<Point> = corners
        .iter()
        .map(|&(x, y)| Point::from_ints(x, y, 8))
        .collect();
    let outer = vec![0, 1, 2, 3];
    let (left, right) = (vec![4, 5, 6, 7], vec![8, 9, 10, 11]);
    for holes in [[&left, &right], [&right, &left]] {
        let face = Face {
            plane: Plane::from_i128(0, 0, 1, 8).unwrap(),
            loops: vec![outer.clone(), holes[0].clone(), holes[1].clone()],
        };
        let tris = triangulate_face(&points, &face).unwrap();
        // 12 corners, 2 holes: 12 + 2·2 − 2 triangles
        assert_eq!(tris.len(), 14);
        let total = tris
            .iter()
            .fold(Rational::ZERO, |s, &t| s + area2(&points, t));
        assert_eq!(total, Rational::from(2 * (60 * 30 - 2 * 100)));
        for (i, t) in tris.iter().enumerate() {
            assert!(area2(&points, *t) > Rational::ZERO);
            for u in &tris[i + 1..] {
                let c = triangle_contact(t.map(|v| &points[v]), u.map(|v| &points[v]));
                assert_ne!(c, Contact::Crossing, "{t:?} and {u:?}");
            }
        }
    }
}
