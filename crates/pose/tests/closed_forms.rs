//! Mass properties, stable poses, probabilities, margins and symmetry of
//! solids with closed forms.

use std::f64::consts::PI;
use steinitz_exact::{Int, Point, Rational};
use steinitz_pose::{index_solid, Contact, Model, Options, Pose};
use steinitz_solid::primitives::{cuboid, prism, tetrahedron};
use steinitz_solid::{build_solid, BuildOptions, Soup};

fn r(p: i64, q: i64) -> Rational {
    Rational::from_parts_signed(Int::from(p), Int::from(q))
}

fn model(solid: &steinitz_solid::Solid) -> Model {
    index_solid("test", "test", solid, &Options::default()).unwrap()
}

fn sum_of_probabilities(m: &Model) -> f64 {
    m.poses.iter().map(|p| p.probability).sum()
}

/// The pose whose resting plane has outward normal along `n` (a positive multiple).
fn pose_with_normal(m: &Model, n: [i64; 3]) -> &Pose {
    m.poses
        .iter()
        .find(|p| {
            let c = p.plane.normal();
            let k = [0, 1, 2].map(|i| Int::from(n[i]));
            // parallel and in the same direction
            (0..3).all(|i| (0..3).all(|j| c[i] * &k[j] == c[j] * &k[i]))
                && (0..3).all(|i| (c[i] * &k[i]) >= Int::ZERO)
        })
        .unwrap_or_else(|| panic!("no pose with normal {n:?}"))
}

/// The solid angle of an a × b rectangle seen from distance h above its centre.
fn rectangle_solid_angle(a: f64, b: f64, h: f64) -> f64 {
    4.0 * (a * b / ((a * a + 4.0 * h * h) * (b * b + 4.0 * h * h)).sqrt()).asin()
}

fn boxed(a: i64, b: i64, c: i64) -> steinitz_solid::Solid {
    cuboid(
        [Rational::ZERO, Rational::ZERO, Rational::ZERO],
        [a, b, c].map(Rational::from),
    )
    .unwrap()
}

#[test]
fn box_mass_and_inertia_are_exact_closed_forms() {
    let (a, b, c) = (3, 5, 7);
    let density = r(785, 100);
    let m = index_solid(
        "box",
        "box",
        &boxed(a, b, c),
        &Options {
            density: density.clone(),
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(m.volume, Rational::from(a * b * c));
    let mass = Rational::from(a * b * c) * &density / Rational::from(1000);
    assert_eq!(m.mass, mass);
    assert_eq!(m.centroid, [r(a, 2), r(b, 2), r(c, 2)]);
    let sq = |x: i64| Rational::from(x * x);
    let twelfth = &mass / Rational::from(12);
    let diag = [
        &twelfth * (sq(b) + sq(c)),
        &twelfth * (sq(a) + sq(c)),
        &twelfth * (sq(a) + sq(b)),
    ];
    for (i, d) in diag.iter().enumerate() {
        for j in 0..3 {
            let want = if i == j { d.clone() } else { Rational::ZERO };
            assert_eq!(m.inertia[i][j], want, "inertia[{i}][{j}]");
        }
    }
    // off the origin and off the axes the central tensor is the same
    let moved = cuboid(
        [r(-1, 3), r(2, 1), r(5, 7)],
        [r(-1, 3) + r(a, 1), r(2 + b, 1), r(5, 7) + r(c, 1)],
    )
    .unwrap();
    let m2 = index_solid(
        "box",
        "box",
        &moved,
        &Options {
            density,
            ..Options::default()
        },
    )
    .unwrap();
    assert_eq!(m2.inertia, m.inertia);
}

#[test]
fn box_probabilities_follow_the_rectangle_solid_angle() {
    let (a, b, c) = (2.0, 3.0, 5.0);
    let m = model(&boxed(2, 3, 5));
    assert_eq!(m.hull_faces, 6);
    assert_eq!(m.poses.len(), 6, "every face of a box is stable");
    assert!((sum_of_probabilities(&m) - 1.0).abs() < 1e-12);
    let on_ab = 2.0 * rectangle_solid_angle(a, b, c / 2.0) / (4.0 * PI);
    let on_bc = 2.0 * rectangle_solid_angle(b, c, a / 2.0) / (4.0 * PI);
    let on_ac = 2.0 * rectangle_solid_angle(a, c, b / 2.0) / (4.0 * PI);
    assert!((on_ab + on_bc + on_ac - 1.0).abs() < 1e-12);
    for (n, want, half_min, height) in [
        ([0, 0, -1], on_ab, 1.0, 2.5),
        ([0, 0, 1], on_ab, 1.0, 2.5),
        ([1, 0, 0], on_bc, 1.5, 1.0),
        ([0, -1, 0], on_ac, 1.0, 1.5),
    ] {
        // `want` is for the pair of opposite faces
        let p = pose_with_normal(&m, n);
        let want = want / 2.0;
        assert!(
            (p.probability - want).abs() < 1e-12,
            "{n:?}: {} vs {want}",
            p.probability
        );
        assert!((p.margin - half_min).abs() < 1e-12);
        assert!((p.height - height).abs() < 1e-12);
        assert_eq!(p.footprint.contact, Contact::Face);
        assert_eq!(
            p.symmetry, 2,
            "a box with three different sides turns by a half on each face"
        );
    }
    // the a × b face: area 6, the rest frame puts it on z = 0 with the solid above
    let p = pose_with_normal(&m, [0, 0, -1]);
    assert!((p.footprint.area - 6.0).abs() < 1e-12);
    for corner in [
        [0.0, 0.0, 0.0],
        [2.0, 3.0, 0.0],
        [2.0, 3.0, 5.0],
        [0.0, 3.0, 5.0],
    ] {
        let x = p.rest.apply(corner);
        assert!(x[2] > -1e-12);
    }
    let centre = p.rest.apply([1.0, 1.5, 2.5]);
    assert!(centre[0].abs() < 1e-12 && centre[1].abs() < 1e-12 && (centre[2] - 2.5).abs() < 1e-12);
}

#[test]
fn cube_has_six_poses_of_one_sixth_and_fourfold_symmetry() {
    let m = model(&boxed(2, 2, 2));
    assert_eq!(m.poses.len(), 6);
    for p in &m.poses {
        assert!((p.probability - 1.0 / 6.0).abs() < 1e-12);
        assert_eq!(p.symmetry, 4);
        assert!((p.relative_margin - 1.0).abs() < 1e-12);
        assert!(!p.marginal);
        assert_eq!(p.footprint.polygons.len(), 1);
        // the square's sides x = ±1, y = ±1 about the centre are the dual points (±1, 0), (0, ±1)
        let dual = &p.footprint.polygons[0].loops[0].dual;
        assert_eq!(dual.len(), 4);
        for d in dual {
            let [x, y] = d.unwrap();
            assert!(
                ((x.abs() - 1.0).abs() < 1e-12 && y.abs() < 1e-12)
                    || ((y.abs() - 1.0).abs() < 1e-12 && x.abs() < 1e-12)
            );
        }
    }
}

#[test]
fn regular_tetrahedron_has_four_poses_of_one_quarter_and_threefold_symmetry() {
    let m = model(&tetrahedron(Rational::ONE).unwrap());
    assert_eq!(m.poses.len(), 4);
    for p in &m.poses {
        assert!((p.probability - 0.25).abs() < 1e-12);
        assert_eq!(p.symmetry, 3);
        // inradius of the face over the solid's inradius: √2
        assert!((p.relative_margin - 2f64.sqrt()).abs() < 1e-12);
        let outer = &p.footprint.polygons[0].loops[0];
        assert_eq!(outer.points.len(), 3);
    }
}

#[test]
fn long_thin_box_has_marginal_ends() {
    // 1 × 1 × 20: the ends are stable (the centroid projects to their centre) with
    // relative margin 0.5 / 10 = 0.05, below the default 0.1: flagged marginal
    let m = model(&boxed(1, 1, 20));
    assert_eq!(m.poses.len(), 6);
    for p in &m.poses {
        let end = p.plane.normal()[2] != &Int::ZERO;
        if end {
            assert!((p.relative_margin - 0.05).abs() < 1e-12);
            assert!(p.marginal);
            assert_eq!(p.symmetry, 4);
        } else {
            assert!((p.relative_margin - 1.0).abs() < 1e-12);
            assert!(!p.marginal);
            assert_eq!(p.symmetry, 2);
        }
    }
    let ends: f64 = m
        .poses
        .iter()
        .filter(|p| p.marginal)
        .map(|p| p.probability)
        .sum();
    let want = 2.0 * rectangle_solid_angle(1.0, 1.0, 10.0) / (4.0 * PI);
    assert!((ends - want).abs() < 1e-12);
    // a smaller minimum margin flags nothing
    let m = index_solid(
        "b",
        "b",
        &boxed(1, 1, 20),
        &Options {
            min_margin: 0.04,
            ..Options::default()
        },
    )
    .unwrap();
    assert!(m.poses.iter().all(|p| !p.marginal));
}

#[test]
fn regular_prism_rests_on_bases_and_sides_by_its_solid_angles() {
    let (n, radius, h) = (6usize, 1.0, 3.0);
    let m = model(&prism(n, Rational::ONE, Rational::from(3)).unwrap());
    assert_eq!(m.poses.len(), n + 2);
    assert!((sum_of_probabilities(&m) - 1.0).abs() < 1e-12);
    // the n-gon of circumradius R seen from distance d: 2π − 2n atan(d tan(π/n) / √(d² + R²))
    let d = h / 2.0;
    let base = 2.0 * PI
        - 2.0 * n as f64 * (d * (PI / n as f64).tan() / (d * d + radius * radius).sqrt()).atan();
    let bases: f64 = m
        .poses
        .iter()
        .filter(|p| p.plane.normal()[2] != &Int::ZERO)
        .map(|p| p.probability)
        .sum();
    // the primitive's polygon is regular to about 2^-20
    assert!((bases - 2.0 * base / (4.0 * PI)).abs() < 1e-5, "{bases}");
    let sides: Vec<f64> = m
        .poses
        .iter()
        .filter(|p| p.plane.normal()[2] == &Int::ZERO)
        .map(|p| p.probability)
        .collect();
    assert_eq!(sides.len(), n);
    for s in &sides {
        assert!((s - (1.0 - bases) / n as f64).abs() < 1e-5);
    }
}

/// The pyramid over the square [−1, 1]² with apex `apex`.
fn square_pyramid(apex: [i64; 3]) -> steinitz_solid::Solid {
    let p = vec![
        Point::from_ints(-1, -1, 0),
        Point::from_ints(1, -1, 0),
        Point::from_ints(1, 1, 0),
        Point::from_ints(-1, 1, 0),
        Point::from_ints(apex[0], apex[1], apex[2]),
    ];
    let faces = vec![
        vec![3, 2, 1, 0],
        vec![0, 1, 4],
        vec![1, 2, 4],
        vec![2, 3, 4],
        vec![3, 0, 4],
    ];
    build_solid(&Soup::new(p, faces), &BuildOptions::default())
        .unwrap()
        .0
}

#[test]
fn right_square_pyramid_rests_on_every_face_whatever_its_height() {
    // with the centroid at h/4 the foot on a side face is at t = (1 + h²/4)/(1 + h²) ∈ (0, 1)
    // along its median from the base edge: always inside, so all five faces are stable
    for h in [1, 2, 5, 40] {
        let m = model(&square_pyramid([0, 0, h]));
        assert_eq!(m.poses.len(), 5, "height {h}");
        assert!((sum_of_probabilities(&m) - 1.0).abs() < 1e-12);
        let base = pose_with_normal(&m, [0, 0, -1]);
        let hf = h as f64;
        assert!((base.height - hf / 4.0).abs() < 1e-12);
        assert!((base.margin - 1.0).abs() < 1e-12);
        assert_eq!(base.symmetry, 4);
        let want = rectangle_solid_angle(2.0, 2.0, hf / 4.0) / (4.0 * PI);
        assert!((base.probability - want).abs() < 1e-12);
        let side = pose_with_normal(&m, [h, 0, 1]);
        let t = (1.0 + hf * hf / 4.0) / (1.0 + hf * hf);
        // the distance to the base edge along the median of slant length √(1 + h²)
        let to_base = t * (1.0 + hf * hf).sqrt();
        assert!(side.margin <= to_base + 1e-12);
        assert_eq!(side.symmetry, 1);
    }
}

#[test]
fn oblique_pyramid_rolls_off_its_overhanging_side() {
    // apex far beyond the base: the side face under the overhang is unstable
    let m = model(&square_pyramid([6, 0, 1]));
    assert!((sum_of_probabilities(&m) - 1.0).abs() < 1e-12);
    assert!(m.poses.len() < m.hull_faces, "some face must be unstable");
    let g = Point::from_rationals(&m.centroid);
    let rest = steinitz_pose::rest(&square_pyramid([6, 0, 1]), &g).unwrap();
    let unstable: Vec<_> = rest.faces.iter().filter(|f| f.tip.is_some()).collect();
    assert!(!unstable.is_empty());
    for f in unstable {
        assert!(rest.faces[f.rests_on].tip.is_none());
        assert!(f.margin <= 0.0);
    }
    assert!((rest.total_solid_angle - 4.0 * PI).abs() < 1e-12);
}

#[test]
fn the_index_round_trips_through_json() {
    let mut index = steinitz_pose::Index::new(0.1);
    index.models.push(model(&boxed(1, 1, 20)));
    index.models.push(model(&square_pyramid([6, 0, 1])));
    let text = index.to_json();
    let back = steinitz_pose::Index::from_json(&text, "lib.index").unwrap();
    assert_eq!(back, index);
}

#[test]
fn non_convex_solids_touch_with_several_polygons_or_along_edges() {
    use steinitz_solid::primitives::union_of_unit_cubes;
    // a bridge: the bottom face of the hull touches the two feet, two squares
    let bridge =
        union_of_unit_cubes(&[[0, 0, 0], [2, 0, 0], [0, 0, 1], [1, 0, 1], [2, 0, 1]]).unwrap();
    let m = model(&bridge);
    assert!((sum_of_probabilities(&m) - 1.0).abs() < 1e-12);
    let bottom = pose_with_normal(&m, [0, 0, -1]);
    assert_eq!(bottom.footprint.contact, Contact::Face);
    assert_eq!(bottom.footprint.polygons.len(), 2);
    assert!((bottom.footprint.area - 2.0).abs() < 1e-12);
    assert_eq!(bottom.symmetry, 2);
    // an L seen from the side: the slanted hull face z − x = 1 touches only two
    // edges; the centroid (7/6, 1/2, 5/6) projects to (1/2, 1/2, 3/2), inside it
    let l = union_of_unit_cubes(&[[0, 0, 0], [1, 0, 0], [1, 0, 1]]).unwrap();
    let m = model(&l);
    assert!((sum_of_probabilities(&m) - 1.0).abs() < 1e-12);
    let slant = pose_with_normal(&m, [-1, 0, 1]);
    let f = &slant.footprint;
    assert_eq!(f.contact, Contact::Edge);
    assert!(f.polygons.is_empty() && f.points.is_empty());
    assert_eq!(f.segments.len(), 2);
    assert!((slant.margin - 0.5).abs() < 1e-12);
    assert!((slant.height - 2.0 * 2f64.sqrt() / 3.0).abs() < 1e-12);
    for s in &f.segments {
        // each edge is 1 long and √2/2 from the centre of pressure: its dual point is at distance √2
        let [p, q] = s.ends;
        assert!(((p[0] - q[0]).hypot(p[1] - q[1]) - 1.0).abs() < 1e-12);
        let [a, b] = s.dual.unwrap();
        assert!((a.hypot(b) - 2f64.sqrt()).abs() < 1e-12);
    }
}
