//! Repair on import: soups that bound a solid but are not 2-manifolds as
//! given (shells or sheets touching at an edge or a vertex, zero-area
//! slivers, duplicate faces and internal walls) build valid solids, and are
//! refused with `repair: false`.

use steinitz_base::cube;
use steinitz_exact::{Point, Rational};
use steinitz_solid::{
    build_solid, measure, primitives::union_of_unit_cubes, BuildOptions, BuildReport, RepairCounts,
    Solid, SolidError, Soup,
};

/// A soup being put together from pieces, points welded by the builder.
#[derive(Default)]
struct Pieces {
    points: Vec<Point>,
    faces: Vec<Vec<usize>>,
}

impl Pieces {
    fn point(&mut self, p: [i64; 3]) -> usize {
        self.points.push(Point::from_ints(p[0], p[1], p[2]));
        self.points.len() - 1
    }

    /// A face through the given corners, in order.
    fn face(&mut self, corners: &[[i64; 3]]) {
        let f = corners.iter().map(|&c| self.point(c)).collect();
        self.faces.push(f);
    }

    /// The axis-aligned box from `lo` to `hi` as six outward quads.
    fn cuboid(&mut self, lo: [i64; 3], hi: [i64; 3]) {
        for q in cube::FACES {
            let corners: Vec<[i64; 3]> = q
                .iter()
                .map(|&i| {
                    let b = cube::corner(i);
                    [0, 1, 2].map(|k| if b[k] == 1 { hi[k] } else { lo[k] })
                })
                .collect();
            self.face(&corners);
        }
    }

    /// The unit cube at `at`.
    fn cube(&mut self, at: [i64; 3]) {
        self.cuboid(at, at.map(|c| c + 1));
    }

    /// A prism over the triangle `(0,0) a b` in the xy plane (counter-
    /// clockwise), from z = 0 to z = 1: its edge on the z axis is shared by
    /// every such prism.
    fn wedge(&mut self, a: [i64; 2], b: [i64; 2]) {
        let o = [0, 0];
        let at = |p: [i64; 2], z: i64| [p[0], p[1], z];
        self.face(&[at(o, 0), at(b, 0), at(a, 0)]);
        self.face(&[at(o, 1), at(a, 1), at(b, 1)]);
        for (p, q) in [(o, a), (a, b), (b, o)] {
            self.face(&[at(p, 0), at(q, 0), at(q, 1), at(p, 1)]);
        }
    }

    fn soup(&self) -> Soup {
        Soup::new(self.points.clone(), self.faces.clone())
    }
}

fn strict() -> BuildOptions {
    BuildOptions {
        repair: false,
        ..BuildOptions::default()
    }
}

/// Builds with repair, checks the solid's invariants and returns it with
/// its report; the same soup without repair must be refused.
fn repaired(soup: &Soup) -> (Solid, BuildReport) {
    let (s, r) = build_solid(soup, &BuildOptions::default()).expect("repaired");
    s.check_geometry()
        .expect("planar faces, outer loops counter-clockwise");
    assert!(s.euler_holds());
    steinitz_solid::embedded::check_embedded(&s).expect("embedded");
    assert!(r.repairs.any(), "{:?}", r.repairs);
    assert!(
        build_solid(soup, &strict()).is_err(),
        "refused without repair"
    );
    (s, r)
}

fn genera(s: &Solid) -> Vec<usize> {
    s.shells().iter().map(|sh| sh.genus).collect()
}

#[test]
fn two_cubes_sharing_an_edge_become_two_shells() {
    let mut p = Pieces::default();
    p.cube([0, 0, 0]);
    p.cube([1, 1, 0]);
    let soup = p.soup();
    match build_solid(&soup, &strict()) {
        Err(SolidError::NonManifoldEdge { faces, .. }) => assert_eq!(faces.len(), 4),
        other => panic!("{:?}", other.map(|_| ())),
    }
    let (s, r) = repaired(&soup);
    assert_eq!(
        r.repairs,
        RepairCounts {
            split_edges: 1,
            split_vertices: 2,
            ..RepairCounts::default()
        }
    );
    assert_eq!(measure::volume(&s), Rational::from(2));
    assert_eq!(genera(&s), vec![0, 0]);
    assert_eq!((s.vertices().len(), s.faces().len()), (16, 12));
    // the copies are distinct vertices at one point
    // soup point 1 is the first cube's corner 2
    assert_eq!(
        s.vertices()[r.vertex_map[1].unwrap()],
        Point::from_ints(0, 1, 0)
    );
    let at = Point::from_ints(1, 1, 0);
    assert_eq!(s.vertices().iter().filter(|&v| *v == at).count(), 2);
}

#[test]
fn two_cubes_sharing_a_corner_become_two_shells() {
    let mut p = Pieces::default();
    p.cube([0, 0, 0]);
    p.cube([1, 1, 1]);
    let soup = p.soup();
    assert!(matches!(
        build_solid(&soup, &strict()),
        Err(SolidError::NonManifoldVertex { fans: 2, .. })
    ));
    let (s, r) = repaired(&soup);
    assert_eq!(
        r.repairs,
        RepairCounts {
            split_vertices: 1,
            ..RepairCounts::default()
        }
    );
    assert_eq!(measure::volume(&s), Rational::from(2));
    assert_eq!(genera(&s), vec![0, 0]);
    assert_eq!(s.vertices().len(), 16);
}

#[test]
fn a_cavity_touching_its_outer_shell_at_a_corner() {
    let mut p = Pieces::default();
    p.cuboid([0, 0, 0], [3, 3, 3]);
    // a tetrahedral cavity with one corner at the box's corner, inward
    let o = [0, 0, 0];
    let (a, b, c) = ([1, 1, 2], [2, 1, 1], [1, 2, 1]);
    for t in [[o, a, b], [o, b, c], [o, c, a], [a, c, b]] {
        p.face(&t);
    }
    let (s, r) = repaired(&p.soup());
    assert_eq!(r.repairs.split_vertices, 1);
    assert_eq!(s.shells().len(), 2);
    // 27 minus the tetrahedron's volume
    let (s2, _) = build_solid(
        &Soup::new(
            [o, a, b, c]
                .iter()
                .map(|q| Point::from_ints(q[0], q[1], q[2]))
                .collect(),
            vec![vec![0, 1, 2], vec![0, 2, 3], vec![0, 3, 1], vec![1, 3, 2]],
        ),
        &BuildOptions::default(),
    )
    .unwrap();
    assert_eq!(
        measure::volume(&s),
        Rational::from(27) - measure::volume(&s2)
    );
}

#[test]
fn three_wedges_around_one_edge_split_it_three_ways() {
    // three prisms meeting only along the z axis: six faces at that edge
    let mut p = Pieces::default();
    p.wedge([2, 0], [1, 2]);
    p.wedge([-1, 2], [-2, -1]);
    p.wedge([-1, -2], [2, -1]);
    let soup = p.soup();
    assert!(matches!(
        build_solid(&soup, &strict()),
        Err(SolidError::NonManifoldEdge { .. })
    ));
    let (s, r) = repaired(&soup);
    assert_eq!(r.repairs.split_edges, 1);
    assert_eq!(r.repairs.split_vertices, 2);
    assert_eq!(genera(&s), vec![0, 0, 0]);
    // triangle areas 2, 2.5, 2.5 (height 1)
    assert_eq!(measure::volume(&s), Rational::from(7));
}

#[test]
fn three_cubes_around_an_edge_lose_their_walls() {
    // an L of three cubes, each square between two of them given twice
    let mut p = Pieces::default();
    p.cube([0, 0, 0]);
    p.cube([1, 0, 0]);
    p.cube([0, 1, 0]);
    let (s, r) = repaired(&p.soup());
    assert_eq!(r.repairs.removed_walls, 2);
    assert_eq!((r.repairs.split_edges, r.repairs.split_vertices), (0, 0));
    assert_eq!(measure::volume(&s), Rational::from(3));
    assert_eq!(genera(&s), vec![0]);
    // the L prism: 8 faces after merging
    assert_eq!(s.faces().len(), 8);
    let u = union_of_unit_cubes(&[[0, 0, 0], [1, 0, 0], [0, 1, 0]]).unwrap();
    assert_eq!(
        (u.vertices().len(), u.faces().len(), measure::volume(&u)),
        (12, 8, Rational::from(3))
    );
}

#[test]
fn a_sliver_on_an_edge_is_dissolved_into_its_neighbour() {
    // a cube of triangles whose bottom square has a vertex m in the middle
    // of its edge (0,0,0)-(2,0,0), and a sliver (0,0,0) (2,0,0) m closing
    // the gap to the front square, which does not have m
    let mut p = Pieces::default();
    let c = |i: usize| {
        let b = cube::corner(i);
        b.map(|x| 2 * i64::from(x))
    };
    let m = [1, 0, 0];
    for (f, q) in cube::FACES.iter().enumerate() {
        let q = q.map(c);
        if f == 0 {
            // z = 0: [0, 2, 3, 1] as 0 2 3 1 with m between 1 and 0
            p.face(&[q[0], q[1], q[2], q[3], m]);
        } else {
            p.face(&[q[0], q[1], q[2]]);
            p.face(&[q[0], q[2], q[3]]);
        }
    }
    p.face(&[c(1), c(0), m]);
    let soup = p.soup();
    assert!(matches!(
        build_solid(&soup, &strict()),
        Err(SolidError::ZeroAreaFace { face, .. }) if face == soup.faces.len() - 1
    ));
    let (s, r) = repaired(&soup);
    assert_eq!(
        r.repairs,
        RepairCounts {
            dissolved_slivers: 1,
            ..RepairCounts::default()
        }
    );
    assert_eq!(measure::volume(&s), Rational::from(8));
    // m lies on only two faces once the front square has it: removed
    assert_eq!((s.vertices().len(), s.faces().len()), (8, 6));
    assert!(r.face_map.last().unwrap().is_empty());
}

#[test]
fn faces_with_fewer_than_three_distinct_vertices_are_dropped() {
    let mut p = Pieces::default();
    p.cube([0, 0, 0]);
    p.face(&[[0, 0, 0], [1, 0, 0], [0, 0, 0]]);
    p.face(&[[0, 0, 0], [0, 0, 0], [0, 0, 0]]);
    let (s, r) = repaired(&p.soup());
    assert_eq!(r.repairs.dissolved_slivers, 2);
    assert_eq!(measure::volume(&s), Rational::from(1));
}

#[test]
fn duplicate_faces_are_dropped_and_opposite_ones_cancel() {
    // a cube with its top square given three times
    let mut p = Pieces::default();
    p.cube([0, 0, 0]);
    let top = p.faces[1].clone();
    p.faces.push(top.clone());
    p.faces.push(top.iter().rev().copied().collect());
    p.faces.push(top);
    let soup = p.soup();
    let (s, r) = repaired(&soup);
    // three forward copies and one backward: one wall pair, one duplicate
    assert_eq!(
        (r.repairs.removed_walls, r.repairs.removed_duplicates),
        (1, 1)
    );
    assert_eq!(measure::volume(&s), Rational::from(1));
    assert_eq!(s.faces().len(), 6);
    // two cubes stacked, the square between them in both (an internal wall)
    let mut p = Pieces::default();
    p.cube([0, 0, 0]);
    p.cube([0, 0, 1]);
    let (s, r) = repaired(&p.soup());
    assert_eq!(r.repairs.removed_walls, 1);
    assert_eq!(measure::volume(&s), Rational::from(2));
    assert_eq!((s.shells().len(), s.faces().len()), (1, 6));
}

#[test]
fn an_odd_non_manifold_edge_stays_an_error() {
    // a box of two unit cubes with one square between them: the square's
    // edges have three faces each
    let mut p = Pieces::default();
    // vertex 4x + 2z + y
    let v = |i: i64| [i / 4, i % 2, i / 2 % 2];
    for q in [
        [0, 2, 3, 1],
        [8, 9, 11, 10],
        [0, 1, 5, 4],
        [4, 5, 9, 8],
        [2, 6, 7, 3],
        [6, 10, 11, 7],
        [0, 4, 6, 2],
        [4, 8, 10, 6],
        [1, 3, 7, 5],
        [5, 7, 11, 9],
        [4, 5, 7, 6],
    ] {
        p.face(&q.map(v));
    }
    match build_solid(&p.soup(), &BuildOptions::default()) {
        Err(SolidError::NonManifoldEdge { faces, .. }) => assert_eq!(faces.len(), 3),
        other => panic!("{:?}", other.map(|_| ())),
    }
}

#[test]
fn inconsistent_orientation_around_an_edge_stays_an_error() {
    // the second cube inside out: around the shared edge two neighbours
    // run it the same way
    let mut p = Pieces::default();
    p.cube([0, 0, 0]);
    p.cube([1, 1, 0]);
    for f in &mut p.faces[6..] {
        f.reverse();
    }
    assert!(matches!(
        build_solid(&p.soup(), &BuildOptions::default()),
        Err(SolidError::NonManifoldEdge { .. })
    ));
}

/// The cells as separate unit cubes (the squares between neighbours given
/// twice, as walls), built with repair; `union_of_unit_cubes` refuses the
/// cells when the repair splits something.
fn polycube(cells: &[[i64; 3]]) -> Solid {
    let mut p = Pieces::default();
    for &c in cells {
        p.cube(c);
    }
    let (s, r) = build_solid(&p.soup(), &BuildOptions::default()).expect("repaired");
    s.check_geometry().unwrap();
    assert!(s.euler_holds());
    steinitz_solid::embedded::check_embedded(&s).unwrap();
    let split = r.repairs.split_edges + r.repairs.split_vertices > 0;
    assert_eq!(union_of_unit_cubes(cells).is_err(), split, "{cells:?}");
    s
}

#[test]
fn polycubes_with_diagonal_contacts() {
    // a 3 × 3 × 3 checkerboard of cubes: every two touch along an edge or at a corner
    let cells: Vec<[i64; 3]> = (0..27)
        .map(|i| [i % 3, i / 3 % 3, i / 9])
        .filter(|c| (c[0] + c[1] + c[2]) % 2 == 0)
        .collect();
    let s = polycube(&cells);
    assert_eq!(measure::volume(&s), Rational::from(cells.len() as i64));
    assert_eq!(s.shells().len(), cells.len());
    assert!(genera(&s).iter().all(|&g| g == 0));
    // a ring of four cubes, consecutive ones sharing an edge: four shells
    let ring = [[0, 0, 0], [1, 1, 0], [2, 0, 0], [1, -1, 0]];
    let s = polycube(&ring);
    assert_eq!(
        (s.shells().len(), measure::volume(&s)),
        (4, Rational::from(4))
    );
    // an L of three face-connected cubes and one on two of its edges: two shells
    let s = polycube(&[[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 1]]);
    assert_eq!(
        (s.shells().len(), measure::volume(&s)),
        (2, Rational::from(4))
    );
    // seven face-connected cells bent round, and an eighth on both its ends' edges
    let mut cells = vec![[0, 0, 0], [1, 0, 0], [2, 0, 0], [2, 1, 0]];
    cells.extend([[2, 2, 0], [1, 2, 0], [0, 2, 0], [-1, 1, 0]]);
    let s = polycube(&cells);
    assert_eq!(genera(&s), vec![0, 0]);
    assert_eq!(measure::volume(&s), Rational::from(8));
    // a ring of eight cells (a torus) and a cube on one of its outer corners
    let mut cells: Vec<[i64; 3]> = (0..9)
        .filter(|&i| i != 4)
        .map(|i| [i % 3, i / 3, 0])
        .collect();
    let torus = polycube(&cells);
    assert_eq!(genera(&torus), vec![1]);
    cells.push([3, 3, 1]);
    let s = polycube(&cells);
    let mut g = genera(&s);
    g.sort_unstable();
    assert_eq!(g, vec![0, 1]);
    assert_eq!(measure::volume(&s), Rational::from(9));
}

/// Two unit cubes touching along the vertical edge x = y = 1, with their
/// two bottom squares given as one polygon that passes through the corner
/// (1, 1, 0) twice.
fn cubes_with_pinched_bottom() -> (Pieces, usize) {
    let mut p = Pieces::default();
    p.cube([0, 0, 0]);
    p.cube([1, 1, 0]);
    let on_bottom =
        |p: &Pieces, f: &Vec<usize>| f.iter().all(|&v| p.points[v].coords()[2] == Rational::ZERO);
    let bottoms: Vec<usize> = (0..p.faces.len())
        .filter(|&f| on_bottom(&p, &p.faces[f]))
        .collect();
    let corner = Point::from_ints(1, 1, 0);
    let mut merged = Vec::new();
    for &f in &bottoms {
        let face = &p.faces[f];
        let at = face.iter().position(|&v| p.points[v] == corner).unwrap();
        merged.extend(face[at..].iter().chain(&face[..at]));
    }
    p.faces.remove(bottoms[1]);
    p.faces.remove(bottoms[0]);
    p.faces.push(merged);
    let pinched = p.faces.len() - 1;
    (p, pinched)
}

#[test]
fn a_face_through_one_vertex_twice_is_split_there() {
    let (p, pinched) = cubes_with_pinched_bottom();
    let soup = p.soup();
    match build_solid(&soup, &strict()) {
        Err(e @ SolidError::SelfTouchingFace { face, .. }) => {
            assert_eq!(face, pinched);
            assert!(e.to_string().contains("touches itself at vertex"), "{e}");
        }
        other => panic!("{:?}", other.map(|_| ())),
    }
    let (s, r) = repaired(&soup);
    assert_eq!(r.repairs.split_faces, 1);
    assert_eq!(r.repairs.split_edges, 1);
    assert_eq!(measure::volume(&s), Rational::from(2));
    assert_eq!(r.face_map[pinched].len(), 2);
    // as two bottom squares the soup needs only the edge split
    let mut q = Pieces::default();
    q.cube([0, 0, 0]);
    q.cube([1, 1, 0]);
    let (plain, _) = repaired(&q.soup());
    assert_eq!(
        (s.vertices().len(), s.faces().len()),
        (plain.vertices().len(), plain.faces().len())
    );
}
