//! Congruence on the shared data: every solid against moved, shuffled and
//! mirrored copies of itself, and against solids that are not congruent.

use std::path::{Path, PathBuf};

use steinitz_dual::canonical::canonical_form;
use steinitz_dual::congruence::{
    combinatorially_equivalent, congruence, symmetry_count, Congruence,
};
use steinitz_exact::number::parse_rational;
use steinitz_exact::{Point, Rational};
use steinitz_graph::canonical::polyhedral_isomorphic;
use steinitz_graph::Graph;
use steinitz_solid::motion::{ApplyToSolid, Motion};
use steinitz_solid::{build_solid, BuildOptions, Face, Solid, Soup};

fn build(raw: &steinitz_io::RawMesh, path: &Path) -> Solid {
    let (soup, _) = Soup::from_mesh(raw, None).unwrap();
    build_solid(&soup, &BuildOptions::default())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .0
}

fn load(path: &Path) -> Solid {
    let raw = steinitz_io::read_mesh(path).unwrap();
    build(&raw, path)
}

/// The solids (`.off`) of one shared data folder, sorted.
fn files(folder: &str) -> Vec<PathBuf> {
    steinitz_testkit::data_files(folder, "off")
}

fn name_of(path: &Path) -> String {
    path.file_name().unwrap().to_string_lossy().to_string()
}

fn q(s: &str) -> Rational {
    parse_rational(s).unwrap()
}

/// The same solid with vertices and faces renumbered, loops started
/// elsewhere and holes reordered (a fixed shuffle for each nonzero `seed`).
fn shuffled(s: &Solid, seed: u64) -> Solid {
    let mut rng = steinitz_testkit::Rng(seed);
    let n = s.vertices().len();
    let mut perm: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        perm.swap(i, rng.below(i + 1));
    }
    // perm[old] = new
    let mut vertices = vec![Point::from_ints(0, 0, 0); n];
    for (old, p) in s.vertices().iter().enumerate() {
        vertices[perm[old]] = p.clone();
    }
    let mut faces: Vec<Face> = s
        .faces()
        .iter()
        .map(|f| {
            let mut loops: Vec<Vec<usize>> = f
                .loops
                .iter()
                .map(|l| {
                    let r = rng.below(l.len());
                    (0..l.len()).map(|i| perm[l[(i + r) % l.len()]]).collect()
                })
                .collect();
            loops[1..].reverse();
            Face {
                plane: f.plane.clone(),
                loops,
            }
        })
        .collect();
    for i in (1..faces.len()).rev() {
        faces.swap(i, rng.below(i + 1));
    }
    Solid::from_faces(vertices, faces).unwrap()
}

/// The `k`-th test motion (a rational rotation from a Pythagorean-style
/// quaternion, then a translation) and the image of `s`.
fn moved(s: &Solid, k: usize) -> (Motion, Solid) {
    let quats = [
        ["1", "2", "3", "4"],
        ["2", "-1", "1", "3"],
        ["5", "1", "-2", "1"],
        ["1", "0", "0", "1"],
        ["3", "1", "4", "-1"],
    ];
    let rot = Motion::from_quaternion(quats[k % quats.len()].map(q)).unwrap();
    let m = Motion::translation([q("7/3"), q("-5/2"), q("11")]).after(&rot);
    let out = m.apply_to_solid(s).unwrap();
    (m, out)
}

fn mirror() -> Motion {
    let mut m = Motion::identity();
    m.matrix[0][0] = q("-1");
    m
}

/// Checks everything a reported congruence claims, exactly and in floats.
fn check(a: &Solid, b: &Solid, c: &Congruence, name: &str) {
    let exact = c.exact.as_ref().expect("exact motion");
    assert!(exact.is_orthogonal(), "{name}");
    assert_eq!(exact.determinant() == Rational::ONE, c.proper, "{name}");
    let mut hit = vec![false; b.vertices().len()];
    let scale = b
        .vertices()
        .iter()
        .flat_map(steinitz_exact::Point::to_f64)
        .fold(1.0f64, |m, x| m.max(x.abs()));
    for (v, p) in a.vertices().iter().enumerate() {
        let w = c.vertex_map[v];
        assert!(!hit[w], "{name}: not injective");
        hit[w] = true;
        assert_eq!(exact.apply(p), b.vertices()[w], "{name}: vertex {v}");
        let x = p.to_f64();
        let y = b.vertices()[w].to_f64();
        for ((row, t), yi) in c.rotation.iter().zip(c.translation).zip(y) {
            let img: f64 = row.iter().zip(x).map(|(r, xj)| r * xj).sum::<f64>() + t;
            assert!((img - yi).abs() <= 1e-9 * scale, "{name}: float motion");
        }
    }
    let image = exact.apply_to_solid(a).unwrap();
    assert_eq!(canonical_form(&image), canonical_form(b), "{name}");
}

#[test]
fn convex_solids_are_congruent_to_moved_shuffled_copies() {
    steinitz_testkit::require_data!("convex_solids_are_congruent_to_moved_shuffled_copies");
    let mut exact_same = 0;
    let paths = files("convex");
    assert!(paths.len() >= 120);
    for (k, path) in paths.iter().enumerate() {
        let name = name_of(path);
        let a = load(path);
        let (m, b) = moved(&a, k);
        let b = shuffled(&b, k as u64 + 1);
        let c = congruence(&a, &b, false).unwrap_or_else(|| panic!("{name}: not found"));
        assert!(c.proper, "{name}");
        check(&a, &b, &c, &name);
        let symmetries = symmetry_count(&a, false);
        assert!(symmetries >= 1, "{name}");
        if c.exact.as_ref() == Some(&m) {
            exact_same += 1;
        } else {
            // another motion onto b: the used one composed with a symmetry of a
            assert!(symmetries > 1, "{name}: other motion without symmetry");
        }
    }
    assert!(exact_same > 0);
}

#[test]
fn mirror_images_need_allow_mirror_unless_the_solid_is_achiral() {
    steinitz_testkit::require_data!("mirror_images_need_allow_mirror_unless_the_solid_is_achiral");
    for (k, path) in files("convex").iter().enumerate() {
        let name = name_of(path);
        let a = load(path);
        let (_, b) = moved(&mirror().apply_to_solid(&a).unwrap(), k);
        let b = shuffled(&b, 100 + k as u64);
        let with = congruence(&a, &b, true).unwrap_or_else(|| panic!("{name}"));
        check(&a, &b, &with, &name);
        let without = congruence(&a, &b, false);
        // achiral exactly when some symmetry of a is a reflection
        let achiral = symmetry_count(&a, true) > symmetry_count(&a, false);
        assert_eq!(without.is_some(), achiral, "{name}");
        assert_eq!(with.proper, achiral, "{name}: rotations are preferred");
        if let Some(c) = without {
            assert!(c.proper);
            check(&a, &b, &c, &name);
        }
        if name.starts_with("snub_") {
            assert!(!achiral, "{name} is chiral");
            assert!(!with.proper, "{name}");
        }
        if name == "cube.off" {
            assert!(achiral, "{name}");
        }
    }
}

#[test]
fn symmetry_groups_of_exact_solids() {
    let data = steinitz_testkit::require_data!("symmetry_groups_of_exact_solids");
    let cube = load(&data.join("convex/cube.off"));
    assert_eq!(symmetry_count(&cube, false), 24);
    assert_eq!(symmetry_count(&cube, true), 48);
    let box_ =
        steinitz_solid::primitives::cuboid([q("0"), q("0"), q("0")], [q("1"), q("2"), q("3")])
            .unwrap();
    assert_eq!(symmetry_count(&box_, false), 4);
    assert_eq!(symmetry_count(&box_, true), 8);
    // never more symmetries than the graph has automorphisms
    for path in files("convex") {
        let a = load(&path);
        let g = vertex_graph(&a);
        let auts = steinitz_graph::canonical::automorphism_count(&g).unwrap();
        assert!(
            symmetry_count(&a, true) as u128 <= auts,
            "{}",
            path.display()
        );
    }
}

#[test]
fn openscad_renders_are_congruent_to_moved_copies() {
    steinitz_testkit::require_data!("openscad_renders_are_congruent_to_moved_copies");
    let paths = files("openscad");
    assert!(paths.len() >= 10);
    for (k, path) in paths.iter().enumerate() {
        let name = name_of(path);
        let a = load(path);
        let (m, b) = moved(&a, k + 2);
        let b = shuffled(&b, 7 * k as u64 + 3);
        let c = congruence(&a, &b, false).unwrap_or_else(|| panic!("{name}"));
        check(&a, &b, &c, &name);
        let mb = shuffled(&mirror().after(&m).apply_to_solid(&a).unwrap(), 5);
        let cm = congruence(&a, &mb, true).unwrap_or_else(|| panic!("{name} mirror"));
        check(&a, &mb, &cm, &name);
        if !cm.proper {
            assert!(congruence(&a, &mb, false).is_none(), "{name}");
        }
    }
}

#[test]
fn stretched_and_scaled_boxes_are_not_congruent() {
    let data = steinitz_testkit::require_data!("stretched_and_scaled_boxes_are_not_congruent");
    let cube = load(&data.join("convex/cube.off"));
    let mut stretch = Motion::identity();
    stretch.matrix[0][0] = q("1001/1000");
    let long = stretch.apply_to_solid(&cube).unwrap();
    assert!(combinatorially_equivalent(&cube, &long, false));
    assert!(congruence(&cube, &long, true).is_none());
    let big = Motion::scaling(q("2")).apply_to_solid(&cube).unwrap();
    assert!(congruence(&cube, &big, true).is_none());
    assert!(congruence(&cube, &cube, false).is_some());
}

fn vertex_graph(s: &Solid) -> Graph {
    Graph::from_arcs(
        s.vertices().len(),
        s.edges().iter().map(|e| (e.vertices[0], e.vertices[1])),
    )
}

#[test]
fn combinatorially_equal_convex_solids_are_not_congruent() {
    steinitz_testkit::require_data!("combinatorially_equal_convex_solids_are_not_congruent");
    let solids: Vec<(String, Solid)> = files("convex")
        .iter()
        .map(|p| (name_of(p), load(p)))
        .collect();
    let mut isomorphic = Vec::new();
    for i in 0..solids.len() {
        for j in i + 1..solids.len() {
            let (na, a) = &solids[i];
            let (nb, b) = &solids[j];
            let same = combinatorially_equivalent(a, b, true);
            if a.vertices().len() == b.vertices().len() && a.edges().len() == b.edges().len() {
                // cross-check with the graph crate (Whitney: one embedding up to mirror)
                let graphs = polyhedral_isomorphic(&vertex_graph(a), &vertex_graph(b)).unwrap();
                assert_eq!(same, graphs, "{na} {nb}");
            } else {
                assert!(!same);
            }
            let congruent = congruence(a, b, true);
            if (na.as_str(), nb.as_str()) == ("icosidodecahedron.off", "johnson34.off") {
                // a defect of the data: polymake's johnson34 (pentagonal
                // orthobirotunda) has the icosidodecahedron's vertices (the
                // gyrobirotunda; every edge between a triangle and a pentagon)
                let c = congruent.expect("johnson34.off is an icosidodecahedron");
                check(a, b, &c, "johnson34");
                continue;
            }
            assert!(congruent.is_none(), "{na} {nb}");
            if same {
                isomorphic.push(format!("{na}~{nb}"));
            }
        }
    }
    eprintln!("combinatorially equal, not congruent: {isomorphic:?}");
    // Another defect of the data: johnson30.off (meant as the pentagonal
    // orthobicupola) holds a pentagonal gyrobicupola like johnson31.off, in
    // another orientation. In floats the two are congruent (pairwise
    // distances agree to 5e-16), but each file's irrational coordinates
    // were rounded in its own orientation, so the exact solids imported
    // from them are not congruent, and `congruence` says so.
    assert!(
        isomorphic.contains(&"johnson30.off~johnson31.off".to_string()),
        "{isomorphic:?}"
    );
}

#[test]
fn bunny_is_congruent_to_its_moved_copy_and_not_to_a_nudged_one() {
    let data = steinitz_testkit::require_data!(
        "bunny_is_congruent_to_its_moved_copy_and_not_to_a_nudged_one"
    );
    let path = data.join("mesh/bunny.off");
    let raw = steinitz_io::read_mesh(&path).unwrap();
    let a = build(&raw, &path);
    assert_eq!(a.vertices().len(), 1839);
    let (_, b) = moved(&a, 0);
    let b = shuffled(&b, 42);
    let c = congruence(&a, &b, false).expect("bunny");
    check(&a, &b, &c, "bunny");
    let mb = shuffled(&mirror().apply_to_solid(&a).unwrap(), 9);
    assert!(congruence(&a, &mb, false).is_none());
    assert!(!congruence(&a, &mb, true).unwrap().proper);
    // one vertex moved by a tiny amount: same combinatorics, not congruent
    let mut nudged = raw.clone();
    nudged.positions[100][2] += 1e-4;
    let n = build(&nudged, &path);
    assert!(combinatorially_equivalent(&a, &n, false));
    assert!(congruence(&a, &n, true).is_none());
}

/// A 2-cube at the origin and a separate unit cube at `offset`: one solid, two shells.
fn two_cubes(offset: [&str; 3]) -> Solid {
    let big =
        steinitz_solid::primitives::cuboid([q("0"), q("0"), q("0")], [q("2"), q("2"), q("2")])
            .unwrap();
    let o = offset.map(q);
    let hi = [0, 1, 2].map(|i| &o[i] + q("1"));
    let small = steinitz_solid::primitives::cuboid(o, hi).unwrap();
    let (mut vs, mut fs) = big.into_parts();
    let base = vs.len();
    let (svs, sfs) = small.into_parts();
    vs.extend(svs);
    fs.extend(sfs.into_iter().map(|f| {
        Face {
            plane: f.plane,
            loops: f
                .loops
                .into_iter()
                .map(|l| l.into_iter().map(|v| v + base).collect())
                .collect(),
        }
    }));
    Solid::from_faces(vs, fs).unwrap()
}

#[test]
fn several_shells_must_move_together() {
    let a = two_cubes(["5", "0", "0"]);
    // a quarter turn about the big cube's vertical axis, (x, y) ↦ (2 − y, x)
    let b = shuffled(&two_cubes(["1", "5", "0"]), 3);
    let c = congruence(&a, &b, false).expect("quarter turn");
    check(&a, &b, &c, "two cubes");
    // same shells, another relative placement (at another distance)
    let far = two_cubes(["5", "0", "1/2"]);
    assert!(combinatorially_equivalent(&a, &far, false));
    assert!(congruence(&a, &far, true).is_none());
    let (_, moved_a) = moved(&a, 1);
    let c = congruence(&a, &moved_a, false).expect("moved");
    check(&a, &moved_a, &c, "two cubes moved");
    // only the reflection swapping y and z keeps the small cube in place
    assert_eq!(symmetry_count(&a, false), 1);
    assert_eq!(symmetry_count(&a, true), 2);
}
