//! Motions: exact round trips, volume invariance, and the dual translation
//! formula `P / (1 − P·δ)` against moving the solid.

use proptest::prelude::*;
use steinitz_dual::asdr::identical;
use steinitz_dual::Sdr;
use steinitz_exact::{Int, Rational};
use steinitz_solid::measure::volume;
use steinitz_solid::motion::{ApplyToSolid, Motion};
use steinitz_solid::{primitives, Solid};

fn q(n: i64, d: i64) -> Rational {
    Rational::from_parts_signed(Int::from(n), Int::from(d))
}

fn primitive() -> impl Strategy<Value = Solid> {
    prop_oneof![
        (1i64..20, 1i64..20, 1i64..20).prop_map(|(a, b, c)| primitives::cuboid(
            [q(-a, 3), q(-1, 2), q(0, 1)],
            [q(a, 2), q(b, 1), q(c, 5)]
        )
        .unwrap()),
        (3usize..9, 1i64..9, 1i64..9)
            .prop_map(|(n, r, h)| primitives::prism(n, q(r, 2), q(h, 3)).unwrap()),
        (3usize..9, 1i64..9, 1i64..9).prop_map(|(n, r, h)| primitives::pyramid(
            n,
            q(r, 1),
            q(h, 2)
        )
        .unwrap()),
        (1i64..9).prop_map(|s| primitives::tetrahedron(q(s, 4)).unwrap()),
        (3usize..7, 2i64..9, 1i64..9).prop_map(|(n, r, h)| primitives::frustum(
            n,
            q(r, 1),
            q(1, 1),
            q(h, 1)
        )
        .unwrap()),
    ]
}

fn vector() -> impl Strategy<Value = [Rational; 3]> {
    (-50i64..50, -50i64..50, -50i64..50, 1i64..7)
        .prop_map(|(x, y, z, d)| [q(x, d), q(y, d), q(z, d)])
}

fn rotation() -> impl Strategy<Value = Motion> {
    (-4i64..5, -4i64..5, -4i64..5, -4i64..5)
        .prop_filter("nonzero", |(a, b, c, d)| (a, b, c, d) != (&0, &0, &0, &0))
        .prop_map(|(a, b, c, d)| {
            Motion::from_quaternion([q(a, 1), q(b, 1), q(c, 1), q(d, 1)]).unwrap()
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn translating_the_solid_matches_the_dual_formula(s in primitive(), t in vector()) {
        let sdr = Sdr::of_solid(&s, None).unwrap();
        let moved = Motion::translation(t.clone()).apply_to_solid(&s).unwrap();
        // same frame (same origin), solid moved by +t: P ↦ P / (1 + P·t)
        match Sdr::of_solid(&moved, Some(sdr.origin.clone())) {
            Ok(direct) => prop_assert_eq!(sdr.translated(&t).unwrap(), direct),
            Err(_) => prop_assert!(sdr.translated(&t).is_err()), // a plane now passes through the origin
        }
    }

    #[test]
    fn moving_the_origin_matches_the_thesis_formula(s in primitive(), d in vector()) {
        let sdr = Sdr::of_solid(&s, None).unwrap();
        let new_origin = [0, 1, 2].map(|i| &sdr.origin[i] + &d[i]);
        match Sdr::of_solid(&s, Some(new_origin)) {
            Ok(direct) => prop_assert_eq!(sdr.with_origin_moved(&d).unwrap(), direct),
            Err(_) => prop_assert!(sdr.with_origin_moved(&d).is_err()),
        }
    }

    #[test]
    fn rotating_the_solid_rotates_the_dual_points(s in primitive(), r in rotation()) {
        let sdr = Sdr::of_solid(&s, None).unwrap();
        // rotate about the frame origin: conjugate by translations
        let o = sdr.origin.clone();
        let about = Motion::translation(o.clone()).after(&r.after(&Motion::translation(o.clone().map(|x| -x))));
        let turned = about.apply_to_solid(&s).unwrap();
        let direct = Sdr::of_solid(&turned, Some(o)).unwrap();
        prop_assert_eq!(sdr.rotated(&r).unwrap(), direct);
    }

    #[test]
    fn scaling_the_solid_divides_the_dual_points(s in primitive(), k in 1i64..9, d in 1i64..9) {
        let sdr = Sdr::of_solid(&s, None).unwrap();
        let f = q(k, d);
        let o = sdr.origin.clone();
        let about = Motion::translation(o.clone()).after(&Motion::scaling(f.clone()).after(&Motion::translation(o.clone().map(|x| -x))));
        let direct = Sdr::of_solid(&about.apply_to_solid(&s).unwrap(), Some(o)).unwrap();
        prop_assert_eq!(sdr.scaled(&f).unwrap(), direct);
    }

    #[test]
    fn rational_motions_round_trip_exactly_and_keep_volume(s in primitive(), r in rotation(), t in vector()) {
        let m = Motion::translation(t.clone()).after(&r);
        let moved = m.apply_to_solid(&s).unwrap();
        prop_assert_eq!(volume(&moved), volume(&s));
        moved.check_geometry().unwrap();
        // inverse: rotation transpose, then translate back
        let mut inv = Motion::identity();
        for i in 0..3 { for j in 0..3 { inv.matrix[i][j] = r.matrix[j][i].clone(); } }
        let back = inv.after(&Motion::translation(t.map(|x| -x))).apply_to_solid(&moved).unwrap();
        prop_assert!(identical(&back, &s));
    }

    #[test]
    fn mirror_images_keep_volume_and_outward_faces(s in primitive()) {
        let mut m = Motion::identity();
        m.matrix[0][0] = q(-1, 1);
        let mirrored = m.apply_to_solid(&s).unwrap();
        mirrored.check_geometry().unwrap();
        prop_assert_eq!(volume(&mirrored), volume(&s));
    }
}
