//! Booleans in the degenerate cases: coplanar faces, shared edges and
//! vertices, identical operands, nesting, cavities, holes, genus.

use steinitz_csg::{boolean, BooleanError, BooleanOp};
use steinitz_exact::{Int, Rational};
use steinitz_solid::measure::volume;
use steinitz_solid::primitives::{cuboid, union_of_unit_cubes};
use steinitz_solid::Solid;

fn q(n: i64, d: i64) -> Rational {
    Rational::from_parts_signed(Int::from(n), Int::from(d))
}

fn cube(lo: [i64; 3], hi: [i64; 3]) -> Solid {
    cuboid(lo.map(|x| q(x, 1)), hi.map(|x| q(x, 1))).expect("a box")
}

fn vol(op: BooleanOp, s: &[&Solid]) -> Rational {
    match boolean(op, s).expect("boolean").solid {
        Some(r) => {
            r.check_geometry().expect("geometry");
            volume(&r)
        }
        None => Rational::ZERO,
    }
}

#[test]
fn overlapping_boxes() {
    let a = cube([0, 0, 0], [2, 2, 2]);
    let b = cube([1, 1, 1], [3, 3, 3]);
    assert_eq!(vol(BooleanOp::Union, &[&a, &b]), q(15, 1));
    assert_eq!(vol(BooleanOp::Intersection, &[&a, &b]), q(1, 1));
    assert_eq!(vol(BooleanOp::Difference, &[&a, &b]), q(7, 1));
}
