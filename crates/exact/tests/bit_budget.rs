//! The predicates at the edges of the documented bit budget (docs/exact.md):
//! 26-bit grid coordinates, points one grid unit off a plane (where the float
//! filter cannot decide and the exact fallback must), and coordinates far
//! beyond `f64` range.

use proptest::prelude::*;
use steinitz_exact::predicates::det3_exact;
use steinitz_exact::{
    intersect_planes, orient3d, plane_through, side, Int, Plane, Point, Side, Sign,
};

const MAX26: i64 = (1 << 26) - 1;

fn exact_orient(a: &Point, b: &Point, c: &Point, d: &Point) -> Sign {
    let ha = a.homogeneous();
    let rows = [b, c, d].map(|p| {
        let h = p.homogeneous();
        [&h[0] - &ha[0], &h[1] - &ha[1], &h[2] - &ha[2]]
    });
    Sign::of(&det3_exact(&rows))
}

#[test]
fn one_unit_off_a_plane_of_extreme_26_bit_points() {
    // A nearly flat triangle spanning the full 26-bit range; the query point
    // sits one unit above/on/below it, so |det| is tiny compared with the
    // permanent (~2^80) and the float filter must defer to the exact path.
    let a = Point::from_ints(-MAX26, -MAX26, 0);
    let b = Point::from_ints(MAX26, -MAX26 + 1, 1);
    let c = Point::from_ints(-MAX26 + 3, MAX26, 2);
    let pl = plane_through(&a, &b, &c).unwrap();
    assert!(pl
        .normal()
        .iter()
        .all(|v| steinitz_exact::number::bits(v) <= 55));
    assert!(steinitz_exact::number::bits(pl.offset()) <= 83);
    // a point exactly on the plane: solve for z with integer x, y where possible
    let [na, nb, nc] = pl.normal();
    let d = pl.offset();
    let mut found = 0;
    for x in [MAX26 - 7, 12345, -999_999] {
        for y in [MAX26 - 11, -MAX26 + 5, 777] {
            let rest = d - na * Int::from(x) - nb * Int::from(y);
            if (&rest % nc).is_zero() {
                let z = &rest / nc;
                let on = Point::from_homogeneous(x.into(), y.into(), z.clone(), Int::ONE).unwrap();
                assert_eq!(side(&pl, &on), Side::On);
                assert_eq!(orient3d(&a, &b, &c, &on), Sign::Zero);
                found += 1;
            }
        }
    }
    // rational points exactly on the plane always exist: z = rest / nc
    let rest = d - na * Int::from(MAX26 - 1) - nb * Int::from(-MAX26 + 2);
    let on = Point::from_homogeneous(
        Int::from(MAX26 - 1) * nc,
        Int::from(-MAX26 + 2) * nc,
        rest.clone(),
        nc.clone(),
    )
    .unwrap();
    assert_eq!(side(&pl, &on), Side::On);
    assert_eq!(orient3d(&a, &b, &c, &on), Sign::Zero);
    let above = Point::from_homogeneous(
        Int::from(MAX26 - 1) * nc,
        Int::from(-MAX26 + 2) * nc,
        &rest + Int::ONE,
        nc.clone(),
    )
    .unwrap();
    let below = Point::from_homogeneous(
        Int::from(MAX26 - 1) * nc,
        Int::from(-MAX26 + 2) * nc,
        &rest - Int::ONE,
        nc.clone(),
    )
    .unwrap();
    let up = if *nc > Int::ZERO {
        Side::Above
    } else {
        Side::Below
    };
    assert_eq!(side(&pl, &above), up);
    assert_ne!(side(&pl, &below), up);
    assert_ne!(side(&pl, &below), Side::On);
    let _ = found;
}

#[test]
fn plane_intersection_stays_within_256_bits_for_26_bit_input() {
    let a = Point::from_ints(MAX26, -MAX26, 17);
    let b = Point::from_ints(-MAX26, MAX26 - 3, -MAX26);
    let c = Point::from_ints(5, MAX26, MAX26);
    let d = Point::from_ints(-MAX26, -MAX26 + 9, MAX26 - 1);
    let p = plane_through(&a, &b, &c).unwrap();
    let q = plane_through(&a, &b, &d).unwrap();
    let r = plane_through(&a, &c, &d).unwrap();
    let x = intersect_planes(&p, &q, &r).unwrap();
    assert_eq!(x, a);
    // unnormalized Cramer numerators: 3·55 + 83 + 2 bits ≤ 250 < 256
    let s = plane_through(&Point::from_ints(1, 2, MAX26), &b, &d).unwrap();
    let y = intersect_planes(&p, &q, &s).unwrap();
    assert!(y.max_bits() <= 250, "{} bits", y.max_bits());
    for pl in [&p, &q, &s] {
        assert_eq!(side(pl, &y), Side::On);
    }
}

#[test]
fn beyond_f64_range_uses_the_exact_path() {
    let big = Int::from(2).pow(1100);
    let p = |x: Int, y: Int, z: Int| Point::from_homogeneous(x, y, z, Int::ONE).unwrap();
    let a = p(big.clone(), Int::ZERO, Int::ZERO);
    let b = p(Int::ZERO, big.clone(), Int::ZERO);
    let c = p(Int::ZERO, Int::ZERO, big.clone());
    let pl = plane_through(&a, &b, &c).unwrap();
    assert_eq!(side(&pl, &p(Int::ZERO, Int::ZERO, Int::ZERO)), Side::Below);
    let just_out = p(big.clone(), Int::ZERO, Int::ONE);
    assert_eq!(side(&pl, &just_out), Side::Above);
    assert_eq!(orient3d(&a, &b, &c, &just_out), Sign::Positive);
    let tiny = Plane::new(Int::ONE, Int::ZERO, Int::ZERO, big.clone()).unwrap();
    assert_eq!(side(&tiny, &a), Side::On);
}

fn coord() -> impl Strategy<Value = i64> {
    prop_oneof![-MAX26..=MAX26, -4i64..=4, Just(MAX26), Just(-MAX26)]
}

fn point() -> impl Strategy<Value = Point> {
    (coord(), coord(), coord()).prop_map(|(x, y, z)| Point::from_ints(x, y, z))
}

proptest! {
    #[test]
    fn orient3d_agrees_with_exact_arithmetic(a in point(), b in point(), c in point(), d in point()) {
        prop_assert_eq!(orient3d(&a, &b, &c, &d), exact_orient(&a, &b, &c, &d));
    }

    #[test]
    fn orient3d_on_nearly_coplanar_points(a in point(), b in point(), c in point(), s in -3i64..=3, t in -3i64..=3, off in -1i64..=1) {
        // d = a + s(b−a) + t(c−a) is coplanar; then nudge one unit in z
        let h = |p: &Point, i: usize| p.homogeneous()[i].clone();
        let d = Point::from_homogeneous(
            h(&a, 0) + Int::from(s) * (h(&b, 0) - h(&a, 0)) + Int::from(t) * (h(&c, 0) - h(&a, 0)),
            h(&a, 1) + Int::from(s) * (h(&b, 1) - h(&a, 1)) + Int::from(t) * (h(&c, 1) - h(&a, 1)),
            h(&a, 2) + Int::from(s) * (h(&b, 2) - h(&a, 2)) + Int::from(t) * (h(&c, 2) - h(&a, 2)) + Int::from(off),
            Int::ONE,
        ).unwrap();
        prop_assert_eq!(orient3d(&a, &b, &c, &d), exact_orient(&a, &b, &c, &d));
        if let Some(pl) = plane_through(&a, &b, &c) {
            let expect = match exact_orient(&a, &b, &c, &d) {
                Sign::Positive => Side::Above,
                Sign::Zero => Side::On,
                Sign::Negative => Side::Below,
            };
            prop_assert_eq!(side(&pl, &d), expect);
        }
    }

    #[test]
    fn homogeneous_points_agree(a in point(), b in point(), c in point(), d in point(), w in 1i64..1000) {
        let scale = |p: &Point| {
            let h = p.homogeneous();
            Point::from_homogeneous(&h[0] * Int::from(w) + Int::ONE, h[1].clone() * Int::from(w), h[2].clone() * Int::from(w), Int::from(w)).unwrap()
        };
        let (a2, b2) = (scale(&a), scale(&b));
        // exact reference via rationals scaled to a common denominator
        let lift = |p: &Point| p.homogeneous().clone();
        let m = [lift(&a2), lift(&b2), lift(&c), lift(&d)];
        let det = steinitz_exact::predicates::det4_exact(&m);
        prop_assert_eq!(orient3d(&a2, &b2, &c, &d), Sign::of(&-det));
    }
}
