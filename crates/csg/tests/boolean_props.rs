//! Random pairs of solids: boxes, polycubes and prisms under exact rational
//! motions, and results of earlier Booleans. Exactly,
//! `vol(A ∪ B) + vol(A ∩ B) = vol(A) + vol(B)` and
//! `vol(A ∖ B) = vol(A) − vol(A ∩ B)`; every result is a valid solid and
//! `A ∪ B` equals `B ∪ A` in canonical form.
//!
//! A few hundred cases by default; `STEINITZ_BOOLEAN_CASES=10000` runs that
//! many.

use proptest::prelude::*;
use steinitz_csg::{boolean, BooleanError, BooleanOp};

use steinitz_dual::canonical::canonical_form;
use steinitz_exact::{AffineMap, Int, Rational};
use steinitz_solid::measure::volume;
use steinitz_solid::motion::ApplyToSolid;
use steinitz_solid::primitives::{cuboid, prism, union_of_unit_cubes};
use steinitz_solid::Solid;

fn q(n: i64, d: i64) -> Rational {
    Rational::from_parts_signed(Int::from(n), Int::from(d))
}

fn cases() -> u32 {
    std::env::var("STEINITZ_BOOLEAN_CASES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(300)
}

/// A primitive, described by small integers.
#[derive(Clone, Debug)]
enum Shape {
    Box([i64; 3], [i64; 3]),
    Cubes(Vec<[i64; 3]>),
    Prism(usize, i64, i64),
}

/// An exact motion: a rational quaternion (or none) and a translation in
/// sixths.
#[derive(Clone, Debug)]
struct Motion {
    rotation: Option<[i64; 4]>,
    shift: [i64; 3],
}

fn shape() -> impl Strategy<Value = Shape> {
    prop_oneof![
        (
            prop::array::uniform3(-2i64..2),
            prop::array::uniform3(1i64..4)
        )
            .prop_map(|(lo, d)| { Shape::Box(lo, [lo[0] + d[0], lo[1] + d[1], lo[2] + d[2]]) }),
        prop::collection::vec(prop::array::uniform3(0i64..3), 1..6).prop_map(Shape::Cubes),
        (3usize..9, 1i64..4, 1i64..4).prop_map(|(n, r, h)| Shape::Prism(n, r, h)),
    ]
}

fn motion() -> impl Strategy<Value = Motion> {
    (
        prop::option::weighted(0.5, prop::array::uniform4(-3i64..4)),
        prop::array::uniform3(-9i64..10),
    )
        .prop_map(|(rotation, shift)| Motion { rotation, shift })
}

fn make(s: &Shape) -> Option<Solid> {
    match s {
        Shape::Box(lo, hi) => cuboid(lo.map(|x| q(x, 1)), hi.map(|x| q(x, 1))).ok(),
        // cells meeting only along an edge or a corner are not a solid
        Shape::Cubes(c) => union_of_unit_cubes(c).ok(),
        Shape::Prism(n, r, h) => prism(*n, q(*r, 1), q(*h, 1)).ok(),
    }
}

fn apply(s: &Solid, m: &Motion) -> Solid {
    let mut s = s.clone();
    if let Some(r) = m.rotation {
        if let Some(map) = AffineMap::from_quaternion(r.map(|x| q(x, 1))) {
            s = map.apply_to_solid(&s).expect("a rotation");
        }
    }
    AffineMap::translation(m.shift.map(|x| q(x, 6)))
        .apply_to_solid(&s)
        .expect("a translation")
}

/// The result of a Boolean (where parts of the exact result touch along an
/// edge or at a vertex, it is split there); `Err(())` where a vertex of the
/// result touches the inside of a face, or where splitting a touching
/// result fails, both refused by name; any other failure fails the test.
fn run(op: BooleanOp, a: &Solid, b: &Solid) -> Result<Option<Solid>, ()> {
    match boolean(op, &[a, b]) {
        Ok(r) => {
            if let Some(s) = &r.solid {
                s.check_geometry().expect("exact geometry");
                assert!(s.euler_holds());
            }
            Ok(r.solid)
        }
        // the one refusal of the rule: a vertex touching the inside of a face, named
        Err(BooleanError::TouchesItself { .. } | BooleanError::NotSplittable(_)) => Err(()),
        Err(e) => panic!("{op:?} failed: {e}: {e:?}"),
    }
}

fn vol(s: &Option<Solid>) -> Rational {
    s.as_ref().map_or(Rational::ZERO, volume)
}

/// Checks the identities for `a` and `b`; `false` when some result was
/// not a 2-manifold.
fn check(a: &Solid, b: &Solid) -> bool {
    let (Ok(u), Ok(i), Ok(d), Ok(u2)) = (
        run(BooleanOp::Union, a, b),
        run(BooleanOp::Intersection, a, b),
        run(BooleanOp::Difference, a, b),
        run(BooleanOp::Union, b, a),
    ) else {
        return false;
    };
    let (va, vb) = (volume(a), volume(b));
    assert_eq!(vol(&u) + vol(&i), &va + &vb, "vol(A ∪ B) + vol(A ∩ B)");
    assert_eq!(vol(&d), &va - vol(&i), "vol(A ∖ B)");
    match (&u, &u2) {
        (Some(x), Some(y)) => assert_eq!(canonical_form(x), canonical_form(y), "A ∪ B = B ∪ A"),
        _ => panic!("a union of two solids is never empty"),
    }
    true
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases()))]

    #[test]
    fn pairs_of_moved_primitives(sa in shape(), ma in motion(), sb in shape(), mb in motion()) {
        let (Some(a), Some(b)) = (make(&sa), make(&sb)) else { return Ok(()); };
        let (a, b) = (apply(&a, &ma), apply(&b, &mb));
        check(&a, &b);
    }

    #[test]
    fn results_of_earlier_operations(
        sa in shape(), ma in motion(), sb in shape(), mb in motion(), sc in shape(), mc in motion(),
        which in 0usize..3,
    ) {
        let (Some(a), Some(b), Some(c)) = (make(&sa), make(&sb), make(&sc)) else { return Ok(()); };
        let (a, b, c) = (apply(&a, &ma), apply(&b, &mb), apply(&c, &mc));
        let op = [BooleanOp::Union, BooleanOp::Intersection, BooleanOp::Difference][which];
        if let Ok(Some(ab)) = run(op, &a, &b) {
            check(&ab, &c);
        }
    }
}
