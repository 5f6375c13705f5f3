//! Booleans in the degenerate cases: coplanar faces, shared edges and
//! vertices, identical operands, nesting, cavities, holes, genus, slivers,
//! large coordinates, and the shared `OpenSCAD` solids.

use steinitz_csg::{boolean, BooleanError, BooleanOp};
use steinitz_dual::canonical::canonical_form;
use steinitz_exact::{AffineMap, Int, Rational};
use steinitz_solid::measure::volume;
use steinitz_solid::motion::ApplyToSolid;
use steinitz_solid::primitives::{cuboid, prism, tetrahedron, union_of_unit_cubes};
use steinitz_solid::Solid;

use BooleanOp::{Difference as Diff, Intersection as Inter, Union};

fn q(n: i64, d: i64) -> Rational {
    Rational::from_parts_signed(Int::from(n), Int::from(d))
}

fn cube(lo: [i64; 3], hi: [i64; 3]) -> Solid {
    cuboid(lo.map(|x| q(x, 1)), hi.map(|x| q(x, 1))).expect("a box")
}

fn moved(s: &Solid, t: [Rational; 3]) -> Solid {
    AffineMap::translation(t).apply_to_solid(s).expect("moved")
}

/// The result, checked: a valid solid with exact geometry, or `None`.
fn run(op: BooleanOp, s: &[&Solid]) -> Option<Solid> {
    let r = boolean(op, s).expect("boolean").solid;
    if let Some(r) = &r {
        r.check_geometry().expect("geometry");
        assert!(r.euler_holds());
    }
    r
}

fn vol(op: BooleanOp, s: &[&Solid]) -> Rational {
    run(op, s).map_or(Rational::ZERO, |r| volume(&r))
}

fn same(a: &Solid, b: &Solid) -> bool {
    canonical_form(a) == canonical_form(b)
}

/// The inclusion–exclusion identities for a pair, and `A ∪ B = B ∪ A`.
fn identities(a: &Solid, b: &Solid) {
    let (va, vb) = (volume(a), volume(b));
    let u = vol(Union, &[a, b]);
    let i = vol(Inter, &[a, b]);
    let d = vol(Diff, &[a, b]);
    assert_eq!(&u + &i, &va + &vb, "union + intersection");
    assert_eq!(d, &va - &i, "difference");
    match (run(Union, &[a, b]), run(Union, &[b, a])) {
        (Some(x), Some(y)) => assert!(same(&x, &y), "A ∪ B = B ∪ A"),
        (x, y) => assert_eq!(x.is_none(), y.is_none()),
    }
}

#[test]
fn overlapping_boxes() {
    let a = cube([0, 0, 0], [2, 2, 2]);
    let b = cube([1, 1, 1], [3, 3, 3]);
    assert_eq!(vol(Union, &[&a, &b]), q(15, 1));
    assert_eq!(vol(Inter, &[&a, &b]), q(1, 1));
    assert_eq!(vol(Diff, &[&a, &b]), q(7, 1));
    identities(&a, &b);
}

#[test]
fn boxes_sharing_a_face() {
    let a = cube([0, 0, 0], [1, 1, 1]);
    let b = cube([1, 0, 0], [2, 1, 1]);
    let u = run(Union, &[&a, &b]).expect("union");
    assert!(same(&u, &cube([0, 0, 0], [2, 1, 1])));
    assert_eq!(u.faces().len(), 6);
    assert!(run(Inter, &[&a, &b]).is_none());
    assert!(same(&run(Diff, &[&a, &b]).expect("difference"), &a));
    identities(&a, &b);
}

#[test]
fn boxes_overlapping_in_a_plane() {
    // stacked with the top face of one partly covering the bottom of the other
    let a = cube([0, 0, 0], [2, 2, 1]);
    let b = cube([1, 1, 1], [3, 3, 2]);
    assert_eq!(vol(Union, &[&a, &b]), q(8, 1));
    let u = run(Union, &[&a, &b]).expect("union");
    assert_eq!(u.shells().len(), 1);
    identities(&a, &b);
    // coplanar faces facing the same way: flush bottoms
    let c = cube([1, 1, 0], [3, 3, 1]);
    assert_eq!(vol(Union, &[&a, &c]), q(7, 1));
    assert_eq!(vol(Inter, &[&a, &c]), q(1, 1));
    identities(&a, &c);
}

#[test]
fn identical_operands() {
    for s in [
        cube([0, 0, 0], [1, 2, 3]),
        union_of_unit_cubes(&[[0, 0, 0], [1, 0, 0], [1, 1, 0], [1, 1, 1]]).unwrap(),
        prism(7, q(3, 1), q(2, 1)).unwrap(),
    ] {
        assert!(same(&run(Union, &[&s, &s]).unwrap(), &s));
        assert!(same(&run(Inter, &[&s, &s]).unwrap(), &s));
        assert!(run(Diff, &[&s, &s]).is_none());
        assert!(same(&run(Union, &[&s, &s, &s]).unwrap(), &s));
    }
}

#[test]
fn one_inside_the_other_and_cavities() {
    let big = cube([0, 0, 0], [4, 4, 4]);
    let small = cube([1, 1, 1], [2, 2, 2]);
    assert!(same(&run(Union, &[&big, &small]).unwrap(), &big));
    assert!(same(&run(Inter, &[&big, &small]).unwrap(), &small));
    let hollow = run(Diff, &[&big, &small]).unwrap();
    assert_eq!(hollow.shells().len(), 2);
    assert_eq!(volume(&hollow), q(63, 1));
    // filling the cavity again gives the box back
    assert!(same(&run(Union, &[&hollow, &small]).unwrap(), &big));
    // something in the cavity, not touching it
    let speck = cuboid([(); 3].map(|()| q(5, 4)), [(); 3].map(|()| q(7, 4))).unwrap();
    let nested = run(Union, &[&hollow, &speck]).unwrap();
    assert_eq!(nested.shells().len(), 3);
    identities(&hollow, &speck);
    // and one that fills a corner of the cavity, sharing three walls
    let corner = cuboid([(); 3].map(|()| q(3, 2)), [(); 3].map(|()| q(2, 1))).unwrap();
    let filled = run(Union, &[&hollow, &corner]).unwrap();
    assert_eq!(filled.shells().len(), 2);
    identities(&hollow, &corner);
    // touching from inside: a box against the inner wall of the cavity
    let wall = cube([1, 1, 1], [2, 2, 3]);
    identities(&hollow, &wall);
    identities(&big, &wall);
}

#[test]
fn shared_edges_and_vertices_are_split() {
    let a = cube([0, 0, 0], [1, 1, 1]);
    let e = cube([1, 1, 0], [2, 2, 1]);
    // two cubes along an edge: the edge is split, one copy per cube
    let r = boolean(Union, &[&a, &e]).unwrap();
    // (the edge's two end vertices are split with it)
    assert_eq!(r.report.split_edges, 1);
    let u = r.solid.unwrap();
    assert_eq!(u.shells().len(), 2);
    assert_eq!(u.vertices().len(), 16);
    assert_eq!(volume(&u), Rational::from(2));
    identities(&a, &e);
    // two cubes at a corner: the vertex is split
    let v = cube([1, 1, 1], [2, 2, 2]);
    let r = boolean(Union, &[&a, &v]).unwrap();
    assert_eq!((r.report.split_edges, r.report.split_vertices), (0, 1));
    assert_eq!(r.solid.unwrap().vertices().len(), 16);
    identities(&a, &v);
    // the intersection of cubes sharing an edge is empty, the difference the first
    assert!(run(Inter, &[&a, &e]).is_none());
    assert!(same(&run(Diff, &[&a, &e]).unwrap(), &a));
    // a difference that leaves two parts touching along an edge
    let l = union_of_unit_cubes(&[[0, 0, 0], [1, 0, 0], [1, 1, 0]]).unwrap();
    let cut = cube([1, 0, 0], [2, 1, 1]);
    let r = boolean(Diff, &[&l, &cut]).unwrap();
    assert_eq!(r.report.split_edges, 1);
    let d = r.solid.unwrap();
    assert_eq!(d.shells().len(), 2);
    assert_eq!(volume(&d), Rational::from(2));
    identities(&l, &cut);
}

#[test]
fn polycubes_with_holes_and_genus() {
    // a ring of eight cubes (genus 1, faces with holes) and a bar through it
    let ring: Vec<[i64; 3]> = (0..3)
        .flat_map(|x| (0..3).map(move |y| [x, y, 0]))
        .filter(|c| *c != [1, 1, 0])
        .collect();
    let ring = union_of_unit_cubes(&ring).unwrap();
    assert_eq!(ring.shells()[0].genus, 1);
    let bar = cube([1, 1, -1], [2, 2, 2]);
    let u = run(Union, &[&ring, &bar]).unwrap();
    assert_eq!(u.shells()[0].genus, 0);
    assert_eq!(volume(&u), q(11, 1));
    identities(&ring, &bar);
    let plate = cube([-1, -1, 0], [5, 4, 1]);
    let h = run(Diff, &[&plate, &bar]).unwrap();
    assert_eq!(h.shells()[0].genus, 1);
    identities(&plate, &bar);
    // two holes
    let bar2 = moved(&bar, [q(2, 1), q(0, 1), q(0, 1)]);
    let g2 = run(Diff, &[&plate, &bar, &bar2]).unwrap();
    assert_eq!(g2.shells()[0].genus, 2);
    assert_eq!(volume(&g2), q(28, 1));
    identities(&g2, &ring);
}

#[test]
fn slivers_and_tilted_operands() {
    let a = cube([0, 0, 0], [1, 1, 1]);
    // a box thinner than 2^-30 overlapping a face
    let eps = q(1, 1 << 30);
    let thin = cuboid(
        [q(1, 2), q(-1, 1), q(1, 1) - &eps],
        [q(2, 1), q(2, 1), q(1, 1) + &eps],
    )
    .unwrap();
    identities(&a, &thin);
    // a tetrahedron poking through a corner
    let t = moved(&tetrahedron(q(1, 2)).unwrap(), [q(1, 1), q(1, 1), q(1, 1)]);
    identities(&a, &t);
    // rotated by a rational quaternion
    let r = AffineMap::from_quaternion([q(1, 1), q(1, 3), q(1, 5), q(1, 7)]).unwrap();
    let b = r.apply_to_solid(&cube([0, 0, 0], [1, 1, 1])).unwrap();
    let b = moved(&b, [q(1, 3), q(1, 4), q(1, 5)]);
    identities(&a, &b);
    identities(&b, &t);
}

#[test]
fn coordinates_of_26_bits() {
    let big = 1i64 << 26;
    let a = cube([0, 0, 0], [big, big, big]);
    let b = cube([big / 3, big / 5, -7], [big + 3, big - 1, big / 2]);
    identities(&a, &b);
    let r = AffineMap::from_quaternion([q(3, 1), q(1, 1), q(-2, 1), q(1, 2)]).unwrap();
    let c = moved(
        &r.apply_to_solid(&b).unwrap(),
        [q(big / 7, 1), q(1, 3), q(-(big / 11), 1)],
    );
    identities(&a, &c);
}

#[test]
fn n_ary_in_one_pass() {
    let cells: Vec<Solid> = (0..3)
        .flat_map(|x| (0..3).map(move |y| [x, y]))
        .map(|[x, y]| cube([2 * x, 2 * y, 0], [2 * x + 3, 2 * y + 3, 3]))
        .collect();
    let refs: Vec<&Solid> = cells.iter().collect();
    let u = run(Union, &refs).unwrap();
    assert!(same(&u, &cube([0, 0, 0], [7, 7, 3])));
    assert!(run(Inter, &refs).is_none());
    let i = run(Inter, &[&cells[0], &cells[1], &cells[3], &cells[4]]).unwrap();
    assert!(same(&i, &cube([2, 2, 0], [3, 3, 3])));
    // the same union one operand at a time
    let mut acc = cells[0].clone();
    for c in &cells[1..] {
        acc = run(Union, &[&acc, c]).unwrap();
    }
    assert!(same(&acc, &u));
    // the first minus all the rest
    let d = run(
        Diff,
        &[&cells[4], &cells[0], &cells[2], &cells[6], &cells[8]],
    );
    assert_eq!(volume(&d.unwrap()), q(27 - 4 * 3, 1));
    assert!(run(Union, &[]).is_none());
}

/// The shared `OpenSCAD` renders, combined with moved copies of themselves.
#[test]
fn shared_solids_with_moved_copies() {
    let Some(dir) = steinitz_testkit::data_dir("shared_solids_with_moved_copies") else {
        return;
    };
    let opts = steinitz_files::LoadOptions::default();
    let names = [
        "genus1_frame.off",
        "genus2_plate.off",
        "cavity_box.off",
        "hole_in_face.off",
        "fig5_steps.off",
        "lshape.off",
        "cone_on_box.off",
    ];
    for name in names {
        let s = steinitz_files::load(&dir.join("openscad").join(name), &opts)
            .unwrap_or_else(|e| panic!("{name}: {e}"))
            .solid;
        for t in [
            [q(3, 1), q(2, 1), q(1, 1)],
            [q(5, 2), q(0, 1), q(0, 1)],
            [q(1, 3), q(-1, 7), q(2, 5)],
        ] {
            let m = moved(&s, t);
            identities(&s, &m);
        }
        let r = AffineMap::from_quaternion([q(7, 1), q(1, 1), q(2, 1), q(-1, 1)]).unwrap();
        // rotated about the origin and moved off the grid (the rotation
        // alone puts a vertex of the copy exactly on a face of the original)
        identities(
            &s,
            &moved(&r.apply_to_solid(&s).unwrap(), [q(1, 3), q(1, 7), q(1, 5)]),
        );
        if name == "cavity_box.off" {
            // the rotation alone puts the copy's corner (30, 0, 30) at
            // (24, 18, 30), inside the original's top face: the difference
            // touches itself there
            let turned = r.apply_to_solid(&s).unwrap();
            // there: a vertex of one part touches the inside of a face of
            // the other, which no split makes a 2-manifold; refused, named
            match boolean(Diff, &[&s, &turned]) {
                Err(BooleanError::TouchesItself { at }) => assert_eq!(at, "(24, 18, 30)", "{name}"),
                other => panic!("{name}: expected the touching point named, got {other:?}"),
            }
        }
        assert!(same(&run(Union, &[&s, &s]).unwrap(), &s), "{name}: A ∪ A");
        assert!(run(Diff, &[&s, &s]).is_none(), "{name}: A ∖ A");
    }
}

/// A pentagonal prism turned about the x axis, cut by a square prism, then
/// a box taken away: found by the random tests, where a crossing came out.
#[test]
fn chained_operations_on_turned_prisms() {
    let turn = AffineMap::from_quaternion([-3, -3, 0, 0].map(|x| q(x, 1))).expect("a rotation");
    let a = turn
        .apply_to_solid(&prism(5, q(2, 1), q(1, 1)).unwrap())
        .unwrap();
    let a = moved(&a, [q(0, 6), q(8, 6), q(0, 6)]);
    let b = moved(
        &prism(4, q(3, 1), q(1, 1)).unwrap(),
        [q(-3, 6), q(-8, 6), q(0, 6)],
    );
    let c = moved(&cube([0, -1, -1], [1, 2, 1]), [q(-6, 6), q(-5, 6), q(0, 6)]);
    let ab = run(Inter, &[&a, &b]).expect("they overlap");
    identities(&ab, &c);
}
