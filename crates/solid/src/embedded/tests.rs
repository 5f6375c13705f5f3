use super::*;
use crate::primitives;
use crate::solid::Face;
use steinitz_exact::plane_through;
use steinitz_exact::predicates::triangles::point_in_triangle;

fn q(n: i64) -> Rational {
    Rational::from(n)
}

/// The solid with one triangular face per triple, each face's plane through
/// its corners (oriented by their order); topology checked, geometry not.
fn triangle_solid(points: Vec<Point>, tris: &[[usize; 3]]) -> Solid {
    let faces = tris
        .iter()
        .map(|t| Face {
            plane: plane_through(&points[t[0]], &points[t[1]], &points[t[2]]).expect("a triangle"),
            loops: vec![t.to_vec()],
        })
        .collect();
    Solid::from_faces(points, faces).expect("a closed surface")
}

/// Whether `p` lies on face `f` of `solid`.
fn on_face(solid: &Solid, f: FaceId, p: &Point) -> bool {
    let pts = solid.vertices();
    triangulate_face(pts, &solid.faces()[f])
        .unwrap()
        .iter()
        .any(|t| point_in_triangle(p, [&pts[t[0]], &pts[t[1]], &pts[t[2]]]))
}

/// The triangular prism over `(0,0,0), (10⁶,0,0), (0,10⁶,0)` at height
/// `10⁶`, its top turned by `degrees` about the base's centroid (rounded to
/// integers), each side quad split into two triangles.
fn twisted_prism(degrees: f64) -> Solid {
    let base = [[0.0, 0.0], [1e6, 0.0], [0.0, 1e6]];
    let c = [1e6 / 3.0, 1e6 / 3.0];
    let (s, co) = degrees.to_radians().sin_cos();
    let mut points: Vec<Point> = base
        .iter()
        .map(|b| Point::from_ints(b[0] as i64, b[1] as i64, 0))
        .collect();
    for b in &base {
        let (x, y) = (b[0] - c[0], b[1] - c[1]);
        let (rx, ry) = (co * x - s * y + c[0], s * x + co * y + c[1]);
        points.push(Point::from_ints(
            rx.round() as i64,
            ry.round() as i64,
            1_000_000,
        ));
    }
    let mut tris = vec![[0, 2, 1], [3, 4, 5]];
    for k in 0..3 {
        let j = (k + 1) % 3;
        tris.push([k, j, 3 + j]);
        tris.push([k, 3 + j, 3 + k]);
    }
    triangle_solid(points, &tris)
}

#[test]
fn primitives_are_embedded() {
    let solids = [
        primitives::cuboid([q(0), q(0), q(0)], [q(2), q(3), q(4)]).unwrap(),
        primitives::tetrahedron(q(1)).unwrap(),
        primitives::prism(9, q(5), q(2)).unwrap(),
        primitives::pyramid(7, q(3), q(4)).unwrap(),
        primitives::frustum(6, q(4), q(2), q(3)).unwrap(),
    ];
    for s in &solids {
        assert_eq!(check_embedded(s), Ok(()));
    }
}

#[test]
fn a_slightly_twisted_prism_is_embedded_and_a_turned_one_is_not() {
    assert_eq!(check_embedded(&twisted_prism(10.0)), Ok(()));
    let turned = twisted_prism(170.0);
    match check_embedded(&turned) {
        Err(NotEmbedded::Meet { faces, at }) => {
            assert!(faces[0] < faces[1]);
            assert!(on_face(&turned, faces[0], &at) && on_face(&turned, faces[1], &at));
            // not on any edge or vertex the two faces share
            let shared = SharedBoundary::of(&turned, faces[0], faces[1]);
            assert!(!shared.contains(turned.vertices(), &at));
        }
        other => panic!("{other:?}"),
    }
}

/// The octahedral sphere of frequency `n` as exact triangles.
fn sphere(n: usize) -> (Vec<Point>, Vec<[usize; 3]>) {
    let (positions, faces) = primitives::octahedral_sphere(n);
    let lines = vec![0; faces.len()];
    let soup = Soup::from_f64(&positions, faces, lines, &[], false, None)
        .unwrap()
        .0;
    let tris = soup.faces.iter().map(|f| [f[0], f[1], f[2]]).collect();
    (soup.points, tris)
}

#[test]
fn a_sphere_with_a_vertex_pushed_through_is_refused_alike_on_any_threads() {
    // 8 · 34² = 9248 triangles: above the parallel threshold
    let (mut points, tris) = sphere(34);
    let whole = triangle_solid(points.clone(), &tris);
    assert_eq!(check_embedded(&whole), Ok(()));
    // vertex 100 moved to minus twice its position, beyond the far side:
    // its triangles now cross the sphere there
    let h = points[100].homogeneous().clone();
    let two = steinitz_exact::Int::from(-2);
    points[100] =
        Point::from_homogeneous(&h[0] * &two, &h[1] * &two, &h[2] * &two, h[3].clone()).unwrap();
    let pushed = triangle_solid(points, &tris);
    let results: Vec<_> = [1, 2, 4]
        .iter()
        .map(|&t| steinitz_base::parallel::with_threads(t, || check_embedded(&pushed)))
        .collect();
    let Err(NotEmbedded::Meet { faces, at }) = &results[0] else {
        panic!("{:?}", results[0])
    };
    assert!(results.iter().all(|r| r == &results[0]));
    assert!(on_face(&pushed, faces[0], at) && on_face(&pushed, faces[1], at));
    let touched = |f: FaceId| pushed.faces()[f].loops[0].contains(&100);
    assert!(touched(faces[0]) || touched(faces[1]));
}

#[test]
fn a_star_prism_is_refused() {
    // a pentagram as the outline of a prism: its loops and its sides cross
    let star: Vec<(i64, i64)> = (0..5)
        .map(|k| {
            let a = std::f64::consts::TAU * (2 * k) as f64 / 5.0;
            (
                (1000.0 * a.cos()).round() as i64,
                (1000.0 * a.sin()).round() as i64,
            )
        })
        .collect();
    let mut points: Vec<Point> = star
        .iter()
        .map(|&(x, y)| Point::from_ints(x, y, 0))
        .collect();
    points.extend(star.iter().map(|&(x, y)| Point::from_ints(x, y, 100)));
    let bottom: Vec<usize> = (0..5).rev().collect();
    let top: Vec<usize> = (5..10).collect();
    let mut faces = vec![
        Face {
            plane: steinitz_exact::Plane::from_i128(0, 0, -1, 0).unwrap(),
            loops: vec![bottom],
        },
        Face {
            plane: steinitz_exact::Plane::from_i128(0, 0, 1, 100).unwrap(),
            loops: vec![top],
        },
    ];
    for k in 0..5 {
        let j = (k + 1) % 5;
        faces.push(Face {
            plane: plane_through(&points[k], &points[j], &points[5 + j]).unwrap(),
            loops: vec![vec![k, j, 5 + j, 5 + k]],
        });
    }
    let solid = Solid::from_faces(points, faces).unwrap();
    assert!(check_embedded(&solid).is_err());
}

#[test]
fn triangles_of_one_face_may_meet_only_in_common_corners() {
    let cube = primitives::cuboid([q(0), q(0), q(0)], [q(1), q(1), q(1)]).unwrap();
    let points = [(0, 0), (4, 0), (0, 4), (1, 1), (5, 1), (1, 5), (4, 4)]
        .map(|(x, y)| Point::from_ints(x, y, 0));
    let tri = |v: [u32; 3], face: u32| Tri {
        v,
        face,
        boundary: 0,
    };
    let tris = [
        tri([0, 1, 2], 0),
        tri([3, 4, 5], 0),
        tri([1, 6, 2], 0),
        tri([0, 1, 2], 1),
    ];
    let faces = SolidFaces {
        solid: &cube,
        tris: &tris,
        classes: None,
    };
    let check = Checker {
        faces: &faces,
        points: &points,
        tris: &tris,
        near: Near {
            tris: Vec::new(),
            approx: Vec::new(),
        },
    };
    // overlapping triangles of one face
    let at = check.violation(0, 1).expect("an overlap");
    assert!(point_in_triangle(&at, [&points[0], &points[1], &points[2]]));
    assert!(point_in_triangle(&at, [&points[3], &points[4], &points[5]]));
    // a diagonal between two triangles of one face
    assert_eq!(check.violation(0, 2), None);
}

#[test]
fn the_shared_boundary_of_two_faces() {
    let cube = primitives::cuboid([q(0), q(0), q(0)], [q(2), q(2), q(2)]).unwrap();
    let pts = cube.vertices();
    // two adjacent faces and the edge between them
    let e = cube.edges()[0];
    let [f, g] = e.faces;
    let shared = SharedBoundary::of(&cube, f, g);
    assert_eq!(shared.edges.len(), 1);
    assert_eq!(shared.vertices.len(), 2);
    let (a, b) = (&pts[e.vertices[0]], &pts[e.vertices[1]]);
    let mid =
        Point::from_rationals(&[0, 1, 2].map(|k| (a.coord(k) + b.coord(k)) / Rational::from(2)));
    assert!(shared.contains(pts, &mid));
    assert!(shared.contains(pts, a));
    assert_eq!(shared.uncovered(pts, a, b), None);
    assert_eq!(shared.uncovered(pts, b, &mid), None);
    // the edge run on past its end: the part beyond is not shared
    let beyond =
        Point::from_rationals(&[0, 1, 2].map(|k| b.coord(k) * Rational::from(2) - a.coord(k)));
    assert!(!shared.contains(pts, &beyond));
    let gap = shared
        .uncovered(pts, a, &beyond)
        .expect("a part beyond the edge");
    assert!(on_segment(&gap, b, &beyond) && gap != *b);
    // faces sharing no edge: a vertex at most
    let opposite = (0..cube.faces().len())
        .find(|&h| h != f && cube.faces()[h].plane.is_parallel(&cube.faces()[f].plane))
        .unwrap();
    let none = SharedBoundary::of(&cube, f, opposite);
    assert!(none.edges.is_empty() && none.vertices.is_empty());
    assert!(!none.contains(pts, a));
}

#[test]
fn vertex_boxes_contain_their_points() {
    use steinitz_exact::Int;
    let big = Int::from(10u8).pow(400);
    let cases = [
        Point::from_ints(0, 0, 0),
        Point::from_homogeneous(1.into(), (-2).into(), 7.into(), 3.into()).unwrap(),
        Point::from_homogeneous(big.clone(), 1.into(), (-1).into(), 1.into()).unwrap(),
        Point::from_homogeneous(1.into(), 1.into(), 1.into(), big).unwrap(),
    ];
    for p in &cases {
        let b = bvh::point_box(p);
        for k in 0..3 {
            let c = p.coord(k);
            let lo = b[k];
            let hi = b[k + 3];
            assert!(
                lo.is_infinite()
                    || steinitz_exact::number::rational_from_f64(f64::from(lo)).unwrap() <= c,
                "{p}"
            );
            assert!(
                hi.is_infinite()
                    || steinitz_exact::number::rational_from_f64(f64::from(hi)).unwrap() >= c,
                "{p}"
            );
            assert!(lo <= hi);
        }
    }
}
