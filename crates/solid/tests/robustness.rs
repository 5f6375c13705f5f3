//! Random and degenerate soups: the builder answers Ok or a named error, never panics.

use proptest::prelude::*;
use steinitz_exact::Point;
use steinitz_solid::{build_solid, BuildOptions, Soup};

fn soup() -> impl Strategy<Value = Soup> {
    let points = prop::collection::vec((-2i64..3, -2i64..3, -2i64..3), 1..10);
    points.prop_flat_map(|pts| {
        let n = pts.len();
        let face = prop::collection::vec(0..n + 1, 1..6);
        prop::collection::vec(face, 0..10).prop_map(move |faces| {
            Soup::new(
                pts.iter()
                    .map(|&(x, y, z)| Point::from_ints(x, y, z))
                    .collect(),
                faces,
            )
        })
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn builder_never_panics(s in soup()) {
        if let Ok((solid, _)) = build_solid(&s, &BuildOptions::default()) {
            prop_assert!(solid.euler_holds());
            solid.check_geometry().unwrap();
        }
    }

    #[test]
    fn builder_never_panics_on_float_soups(
        pts in prop::collection::vec(prop::array::uniform3(-1e3f64..1e3), 4..9),
        faces in prop::collection::vec(prop::collection::vec(0usize..9, 3..6), 1..9),
    ) {
        if let Ok((soup, _)) = Soup::from_f64(&pts, faces, vec![], &[], false, None) {
            let _ = build_solid(&soup, &BuildOptions::default());
        }
    }
}

#[test]
fn a_cube_with_one_face_split_in_two_merges_back() {
    let p = |x, y, z| Point::from_ints(x, y, z);
    let pts = vec![
        p(0, 0, 0),
        p(2, 0, 0),
        p(2, 2, 0),
        p(0, 2, 0),
        p(0, 0, 2),
        p(2, 0, 2),
        p(2, 2, 2),
        p(0, 2, 2),
        p(1, 0, 2),
        p(1, 2, 2), // split line on the top face, on the cube's edges
    ];
    let faces = vec![
        vec![0, 3, 2, 1],
        vec![0, 1, 5, 8, 4],
        vec![1, 2, 6, 5],
        vec![2, 3, 7, 9, 6],
        vec![3, 0, 4, 7],
        vec![4, 8, 9, 7],
        vec![8, 5, 6, 9],
    ];
    let (s, r) = build_solid(&Soup::new(pts, faces), &BuildOptions::default()).unwrap();
    assert_eq!(
        (s.vertices().len(), s.edges().len(), s.faces().len()),
        (8, 12, 6)
    );
    assert_eq!(r.merged_faces, 1);
    assert_eq!(r.removed_vertices, 2);
    // and inside-out input is turned outward
    let pts2: Vec<Point> = s.vertices().to_vec();
    let faces2: Vec<Vec<usize>> = s
        .faces()
        .iter()
        .map(|f| f.loops[0].iter().rev().copied().collect())
        .collect();
    let (t, r2) = build_solid(&Soup::new(pts2, faces2), &BuildOptions::default()).unwrap();
    assert_eq!(r2.flipped_faces, 6);
    assert_eq!(
        steinitz_solid::measure::volume(&t),
        steinitz_exact::Rational::from(8)
    );
}
