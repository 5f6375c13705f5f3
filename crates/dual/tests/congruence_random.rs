//! Property tests: random primitives under random rational motions are
//! congruent to themselves, with the motion recovered exactly; changing one
//! dimension breaks congruence.

use proptest::prelude::*;
use steinitz_dual::canonical::canonical_form;
use steinitz_dual::congruence::{combinatorially_equivalent, congruence, symmetry_count};
use steinitz_exact::{Int, Rational};
use steinitz_solid::motion::{ApplyToSolid, Motion};
use steinitz_solid::primitives::{cuboid, frustum, prism, pyramid, tetrahedron};
use steinitz_solid::Solid;

fn rat(p: i64, q: i64) -> Rational {
    Rational::from_parts_signed(Int::from(p), Int::from(q))
}

/// A primitive from `kind`, with size parameters `p` (positive) and `n` sides.
fn primitive(kind: u8, n: usize, p: [i64; 3]) -> Solid {
    let [x, y, z] = p.map(|v| rat(v, 7));
    match kind % 5 {
        0 => cuboid([rat(0, 1), rat(0, 1), rat(0, 1)], [x, y, z]).unwrap(),
        1 => tetrahedron(x).unwrap(),
        2 => prism(n, x, y).unwrap(),
        3 => pyramid(n, x, y).unwrap(),
        _ => frustum(n, &x + &z, x, y).unwrap(),
    }
}

fn motion(qt: [i64; 4], t: [i64; 3], mirror: bool) -> Motion {
    let rot = Motion::from_quaternion(qt.map(|v| rat(v, 1))).unwrap();
    let mut m = Motion::translation(t.map(|v| rat(v, 3))).after(&rot);
    if mirror {
        let mut flip = Motion::identity();
        flip.matrix[2][2] = rat(-1, 1);
        m = m.after(&flip);
    }
    m
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn moved_primitives_are_congruent(
        kind in 0u8..5,
        n in 3usize..9,
        p in prop::array::uniform3(1i64..40),
        qt in prop::array::uniform4(-4i64..5),
        t in prop::array::uniform3(-30i64..30),
        mirror in any::<bool>(),
    ) {
        prop_assume!(qt.iter().any(|&v| v != 0));
        let a = primitive(kind, n, p);
        let m = motion(qt, t, mirror);
        let b = m.apply_to_solid(&a).unwrap();
        let c = congruence(&a, &b, true).expect("a moved copy is congruent");
        let exact = c.exact.clone().unwrap();
        prop_assert!(exact.is_orthogonal());
        prop_assert_eq!(canonical_form(&exact.apply_to_solid(&a).unwrap()), canonical_form(&b));
        for (v, pt) in a.vertices().iter().enumerate() {
            prop_assert_eq!(&exact.apply(pt), &b.vertices()[c.vertex_map[v]]);
        }
        // a mirror copy is properly congruent exactly when the solid is achiral
        let achiral = symmetry_count(&a, true) > symmetry_count(&a, false);
        prop_assert_eq!(c.proper, !mirror || achiral);
        prop_assert_eq!(congruence(&a, &b, false).is_some(), !mirror || achiral);
        // with no symmetry but the identity, the motion found is the one used
        if symmetry_count(&a, true) == 1 {
            prop_assert_eq!(exact, m);
        }
    }

    #[test]
    fn changed_dimensions_break_congruence(
        kind in 0u8..5,
        n in 3usize..9,
        p in prop::array::uniform3(1i64..40),
        which in 0usize..3,
    ) {
        let a = primitive(kind, n, p);
        let mut p2 = p;
        p2[which] += 1;
        let b = primitive(kind, n, p2);
        // the tetrahedron and the cuboid and prism heights use only some parameters
        let same_shape = canonical_form(&a) == canonical_form(&b);
        prop_assert_eq!(congruence(&a, &b, true).is_some(), same_shape);
        prop_assert!(combinatorially_equivalent(&a, &b, false));
    }
}
