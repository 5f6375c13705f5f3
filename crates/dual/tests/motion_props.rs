//! Motions applied to dual representations directly, against moving the solid: for the shared solids and random
//! exact motions (rotations from rational quaternions, scalings and mirrors, translations), in the frame of the
//! solid's own SDR, `dual(move(S)) == move(dual(S))` exactly, for the SDR and the ASDR; a motion that puts a face
//! plane through the frame's origin is refused by both, naming the same face.

use proptest::prelude::*;
use proptest::test_runner::{Config, TestCaseError, TestRunner};
use std::sync::OnceLock;
use steinitz_dual::asdr::identical;
use steinitz_dual::motion::MotionError;
use steinitz_dual::{Asdr, DualError, Sdr};
use steinitz_exact::{Int, Rational};
use steinitz_solid::motion::{ApplyToSolid, Motion};
use steinitz_solid::{build_solid, BuildOptions, Solid, Soup};

fn q(n: i64, d: i64) -> Rational {
    Rational::from_parts_signed(Int::from(n), Int::from(d))
}

/// The shared solids (the open bunny scan left out), with their names.
fn shared_solids() -> &'static [(String, Solid)] {
    static SOLIDS: OnceLock<Vec<(String, Solid)>> = OnceLock::new();
    SOLIDS.get_or_init(|| {
        steinitz_testkit::solid_files()
            .into_iter()
            .filter_map(|path| {
                let raw = steinitz_io::read_mesh(&path).unwrap();
                let (soup, _) = Soup::from_mesh(&raw, None).unwrap();
                let solid = build_solid(&soup, &BuildOptions::default()).ok()?.0;
                Some((path.file_name()?.to_string_lossy().to_string(), solid))
            })
            .collect()
    })
}

/// A random exact motion: an optional scaling (negative ones mirror), an optional rotation by a rational
/// quaternion, then a translation, in the order `steinitz transform` composes them.
fn motion() -> impl Strategy<Value = Motion> {
    let scale = prop_oneof![
        Just(None),
        (1i64..9, 1i64..5, any::<bool>())
            .prop_map(|(n, d, neg)| Some(q(if neg { -n } else { n }, d)))
    ];
    let quaternion = prop_oneof![
        Just(None),
        (-4i64..5, -4i64..5, -4i64..5, -4i64..5)
            .prop_filter("nonzero", |c| *c != (0, 0, 0, 0))
            .prop_map(Some)
    ];
    let translation = (-40i64..40, -40i64..40, -40i64..40, 1i64..9);
    (scale, quaternion, translation).prop_map(|(s, r, (x, y, z, d))| {
        let mut m = Motion::identity();
        if let Some(s) = s {
            m = Motion::scaling(s).after(&m);
        }
        if let Some((a, b, c, e)) = r {
            m = Motion::from_quaternion([q(a, 1), q(b, 1), q(c, 1), q(e, 1)])
                .unwrap()
                .after(&m);
        }
        Motion::translation([q(x, d), q(y, d), q(z, d)]).after(&m)
    })
}

/// `m` followed by the translation that brings the image of vertex `v` of `solid` to `origin`, so that the
/// planes of the faces around `v` pass through the frame's origin.
fn onto_origin(m: &Motion, solid: &Solid, v: usize, origin: &[Rational; 3]) -> Motion {
    let p = m.apply(&solid.vertices()[v]).coords();
    Motion::translation([0, 1, 2].map(|i| &origin[i] - &p[i])).after(m)
}

/// The ASDR with each vertex cycle started at its smallest face and each arc's edges sorted: what stays when the
/// places cycles start and the order of an arc's edges (choices of the writer, not of the solid) are left out.
fn normalized(a: &Asdr) -> Asdr {
    let mut a = a.clone();
    for v in &mut a.vertices {
        let k = (0..v.cycle.len())
            .min_by_key(|&k| {
                let mut c = v.cycle.clone();
                c.rotate_left(k);
                c
            })
            .unwrap();
        v.cycle.rotate_left(k);
    }
    for arc in &mut a.arcs {
        arc.edges.sort_unstable();
    }
    a
}

/// Checks one solid and one motion.
fn check(name: &str, solid: &Solid, m: &Motion) -> Result<(), TestCaseError> {
    let asdr = Asdr::of_solid(solid, None).unwrap();
    let origin = asdr.origin.clone();
    let sdr = Sdr::of_solid(solid, Some(origin.clone())).unwrap();
    let moved = m.apply_to_solid(solid).unwrap();
    let mirror = m.determinant() < Rational::ZERO;
    match (
        Sdr::of_solid(&moved, Some(origin.clone())),
        Asdr::of_solid(&moved, Some(origin.clone())),
    ) {
        (Ok(direct), Ok(direct_asdr)) => {
            prop_assert_eq!(&sdr.moved(m).unwrap(), &direct, "{}", name);
            let moved_asdr = asdr.moved(m).unwrap();
            if mirror {
                // the mirror's writer may start cycles elsewhere and list an arc's edges in another order; the
                // ASDR moved directly still rebuilds the moved solid, numbering included
                prop_assert_eq!(
                    normalized(&moved_asdr),
                    normalized(&direct_asdr),
                    "{}",
                    name
                );
                prop_assert!(
                    identical(&moved_asdr.rebuild().unwrap(), &moved),
                    "{}",
                    name
                );
            } else {
                prop_assert_eq!(&moved_asdr, &direct_asdr, "{}", name);
            }
        }
        (Err(DualError::OriginOnFacePlane { face, .. }), Err(_)) => {
            let refused = sdr.moved(m).unwrap_err();
            prop_assert!(
                matches!(refused, MotionError::FacePlaneThroughOrigin { face: f, .. } if f == face),
                "{}: the solid has face {} through the origin, the SDR motion says {}",
                name,
                face,
                refused
            );
            prop_assert_eq!(asdr.moved(m).unwrap_err(), refused);
        }
        (a, b) => {
            return Err(TestCaseError::fail(format!(
                "{name}: unexpected {:?} / {:?}",
                a.err(),
                b.err()
            )))
        }
    }
    Ok(())
}

#[test]
fn moving_the_dual_points_is_moving_the_shared_solids() {
    let _ = steinitz_testkit::require_data!("moving_the_dual_points_is_moving_the_shared_solids");
    let solids = shared_solids();
    assert!(solids.len() >= 100, "only {} shared solids", solids.len());
    let mut runner = TestRunner::new(Config::with_cases(64));
    runner
        .run(&(0..solids.len(), motion()), |(i, m)| {
            let (name, solid) = &solids[i];
            check(name, solid, &m)
        })
        .unwrap();
}

#[test]
fn a_face_plane_moved_through_the_origin_is_named() {
    let _ = steinitz_testkit::require_data!("a_face_plane_moved_through_the_origin_is_named");
    let solids = shared_solids();
    let mut runner = TestRunner::new(Config::with_cases(24));
    runner
        .run(
            &(0..solids.len(), motion(), any::<prop::sample::Index>()),
            |(i, m, v)| {
                let (name, solid) = &solids[i];
                let origin = steinitz_dual::choose_origin(solid);
                let m = onto_origin(&m, solid, v.index(solid.vertices().len()), &origin);
                let moved = m.apply_to_solid(solid).unwrap();
                // the origin is a vertex of the moved solid: some face plane passes through it
                prop_assert!(Sdr::of_solid(&moved, Some(origin)).is_err(), "{}", name);
                check(name, solid, &m)
            },
        )
        .unwrap();
}

#[test]
fn every_shared_solid_moves_with_its_dual_points() {
    let _ = steinitz_testkit::require_data!("every_shared_solid_moves_with_its_dual_points");
    // one fixed motion of each kind on every solid: a turn, a mirror with a turn, a plain translation
    let turn = Motion::translation([q(3, 2), q(-7, 3), q(5, 1)])
        .after(&Motion::from_quaternion([q(1, 1), q(2, 1), q(-1, 1), q(3, 1)]).unwrap());
    let mirror = turn.after(&Motion::scaling(q(-3, 2)));
    let shift = Motion::translation([q(1, 7), q(0, 1), q(-2, 1)]);
    for (name, solid) in shared_solids() {
        for m in [&turn, &mirror, &shift] {
            check(name, solid, m).unwrap();
        }
    }
}
