//! Solids whose surface is not embedded are refused by name: crossing
//! shells, a shell that crosses itself, and shells that touch (except at
//! the copies of a vertex or edge that the builder's repair splits).

use steinitz_base::cube;
use steinitz_exact::Rational;
use steinitz_io::{read_mesh_from, Format};
use steinitz_solid::{build_solid, measure, BuildOptions, Solid, SolidError, Soup};

fn load(text: &str, format: Format) -> Result<Solid, SolidError> {
    let raw = read_mesh_from(text.as_bytes(), format, "test").expect("a readable mesh");
    let (soup, _) = Soup::from_mesh(&raw, None).expect("exact coordinates");
    build_solid(&soup, &BuildOptions::default()).map(|(s, _)| s)
}

/// `load` without the builder's repairs.
fn load_strict(text: &str, format: Format) -> Result<Solid, SolidError> {
    let raw = read_mesh_from(text.as_bytes(), format, "test").expect("a readable mesh");
    let (soup, _) = Soup::from_mesh(&raw, None).expect("exact coordinates");
    let strict = BuildOptions {
        repair: false,
        ..BuildOptions::default()
    };
    build_solid(&soup, &strict).map(|(s, _)| s)
}

/// An OFF file of axis-aligned boxes `(lo, hi)`, each as six quads with
/// outward normals, or inward (a cavity) when `inward`.
fn boxes_off(boxes: &[([f64; 3], [f64; 3], bool)]) -> String {
    let mut v = String::new();
    let mut f = String::new();
    for (b, (lo, hi, inward)) in boxes.iter().enumerate() {
        for i in 0..8 {
            let c = cube::corner(i).map(usize::from);
            let at = |k: usize| if c[k] == 1 { hi[k] } else { lo[k] };
            v += &format!("{} {} {}\n", at(0), at(1), at(2));
        }
        for q in cube::FACES {
            let mut q = q.map(|i| i + 8 * b);
            if *inward {
                q.reverse();
            }
            f += &format!("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
        }
    }
    format!("OFF\n{} {} 0\n{v}{f}", 8 * boxes.len(), 6 * boxes.len())
}

fn volume(s: &Solid) -> Rational {
    measure::volume(s)
}

/// The error's shells, when it is a surface that is not embedded.
fn meeting_shells(e: &SolidError) -> Option<[usize; 2]> {
    match e {
        SolidError::NotEmbedded { shells, .. } => Some(*shells),
        _ => None,
    }
}

#[test]
fn interpenetrating_cubes_are_refused_as_off_and_as_obj() {
    let off = boxes_off(&[([0.0; 3], [2.0; 3], false), ([1.0; 3], [3.0; 3], false)]);
    let e = load(&off, Format::Off).unwrap_err();
    assert_eq!(meeting_shells(&e), Some([0, 1]), "{e}");
    let text = e.to_string();
    assert!(
        text.starts_with("shells 0 and 1 touch or cross: faces "),
        "{text}"
    );
    assert!(text.contains("(line "), "{text}");
    // the same two cubes as OBJ, each square as two triangles
    let mut obj = String::new();
    for (lo, hi) in [(0, 2), (1, 3)] {
        for i in 0..8 {
            let c = |k: usize| if i >> k & 1 == 1 { hi } else { lo };
            obj += &format!("v {} {} {}\n", c(0), c(1), c(2));
        }
    }
    for b in 0..2 {
        for q in [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ] {
            let q = q.map(|i| i + 8 * b + 1);
            obj += &format!(
                "f {} {} {}\nf {} {} {}\n",
                q[0], q[1], q[2], q[0], q[2], q[3]
            );
        }
    }
    let e = load(&obj, Format::Obj).unwrap_err();
    assert_eq!(meeting_shells(&e), Some([0, 1]), "{e}");
    // the squares are merged from two triangles each: faces of the solid are named
    assert!(e.to_string().contains("of the merged solid"), "{e}");
}

/// A triangular prism over the unit circle's points at 0°, 120°, 240°, its
/// top corners at the given points of height 1 (the bottom corners turned),
/// the side quads split into triangles.
fn prism_off(top: [&str; 3]) -> String {
    format!(
        "OFF
6 8 0
1 0 0
-0.5 0.866025 0
-0.5 -0.866025 0
{} 1
{} 1
{} 1
3 0 2 1
3 3 4 5
3 0 1 4
3 0 4 3
3 1 2 5
3 1 5 4
3 2 0 3
3 2 3 5
",
        top[0], top[1], top[2]
    )
}

#[test]
fn a_prism_turned_into_itself_is_refused() {
    // the top turned by 170°: the side triangles pass through each other
    let turned = prism_off([
        "-0.984808 0.173648",
        "0.34202 -0.939693",
        "0.642788 0.766044",
    ]);
    let e = load(&turned, Format::Off).unwrap_err();
    assert_eq!(meeting_shells(&e), Some([0, 0]), "{e}");
    assert!(
        e.to_string()
            .starts_with("the surface intersects itself: faces "),
        "{e}"
    );
    // turned by 10° it is a valid solid
    let slight = prism_off([
        "0.984808 0.173648",
        "-0.642788 0.766044",
        "-0.34202 -0.939693",
    ]);
    let s = load(&slight, Format::Off).unwrap();
    assert_eq!((s.shells().len(), s.faces().len()), (1, 8));
}

#[test]
fn a_cavity_touching_the_outer_boundary_is_refused() {
    // the cavity's top face lies in the plane of the box's top face, inside it
    let off = boxes_off(&[
        ([0.0; 3], [3.0; 3], false),
        ([1.0, 1.0, 1.0], [2.0, 2.0, 3.0], true),
    ]);
    let e = load(&off, Format::Off).unwrap_err();
    assert_eq!(meeting_shells(&e), Some([0, 1]), "{e}");
    // an octahedral cavity whose top corner touches the box's top face from inside
    let mut off = boxes_off(&[([0.0; 3], [4.0; 3], false)]);
    off = off.replacen("8 6 0", "14 14 0", 1);
    let (verts, faces) = off.split_at(off.find("4 0 2 3 1").unwrap());
    let oct = "2 2 4\n2 2 2\n3 2 3\n1 2 3\n2 3 3\n2 1 3\n";
    // top 8, bottom 9, ring 10 (+x), 11 (−x), 12 (+y), 13 (−y); inward: clockwise from outside
    let tris = [
        [8, 12, 10],
        [8, 11, 12],
        [8, 13, 11],
        [8, 10, 13],
        [9, 10, 12],
        [9, 12, 11],
        [9, 11, 13],
        [9, 13, 10],
    ];
    let mut text = format!("{verts}{oct}{faces}");
    for t in tris {
        text += &format!("3 {} {} {}\n", t[0], t[1], t[2]);
    }
    let e = load(&text, Format::Off).unwrap_err();
    assert_eq!(meeting_shells(&e), Some([0, 1]), "{e}");
    assert!(e.to_string().ends_with("meet at (2, 2, 4)"), "{e}");
    // the same cavity one unit lower is a proper cavity
    let lower = text.replacen(
        "2 2 4\n2 2 2\n3 2 3\n1 2 3\n2 3 3\n2 1 3\n",
        "2 2 3\n2 2 1\n3 2 2\n1 2 2\n2 3 2\n2 1 2\n",
        1,
    );
    let s = load(&lower, Format::Off).unwrap();
    assert_eq!(s.shells().len(), 2);
    // 64 minus the octahedron of radius 1: 4/3
    assert_eq!(
        volume(&s),
        Rational::from(64) - Rational::from_parts(4.into(), 3u8.into())
    );
}

#[test]
fn a_cavity_touching_the_outer_boundary_at_a_vertex_is_split_there() {
    // a tetrahedral cavity with a corner at the box's corner: one vertex of
    // two shells, whose faces around it form two fans
    let mut off = boxes_off(&[([0.0; 3], [3.0; 3], false)]);
    off = off.replacen("8 6 0", "11 10 0", 1);
    let at = off.find("4 0 2 3 1").unwrap();
    let (verts, faces) = off.split_at(at);
    let mut text = format!("{verts}1 1 2\n2 1 1\n1 2 1\n{faces}");
    // corners 0 (the box's corner), 8, 9, 10; inward
    for t in [[0, 8, 9], [0, 9, 10], [0, 10, 8], [8, 10, 9]] {
        text += &format!("3 {} {} {}\n", t[0], t[1], t[2]);
    }
    let e = load_strict(&text, Format::Off).unwrap_err();
    assert!(
        matches!(e, SolidError::NonManifoldVertex { vertex: 0, fans: 2 }),
        "{e}"
    );
    // repaired, the vertex becomes one copy per shell
    let s = load(&text, Format::Off).unwrap();
    assert_eq!(s.shells().len(), 2);
    assert_eq!(s.vertices().len(), 12);
}

#[test]
fn cubes_touching_along_a_face() {
    // two closed cubes on one square: its edges have four faces each
    let off = boxes_off(&[
        ([0.0; 3], [1.0; 3], false),
        ([1.0, 0.0, 0.0], [2.0, 1.0, 1.0], false),
    ]);
    let e = load_strict(&off, Format::Off).unwrap_err();
    assert!(matches!(e, SolidError::NonManifoldEdge { .. }), "{e}");
    // repaired, the square between them is an internal wall: one box
    let s = load(&off, Format::Off).unwrap();
    assert_eq!((s.shells().len(), s.faces().len()), (1, 6));
    assert_eq!(volume(&s), Rational::from(2));
    // the second cube shifted within the plane: the squares overlap, no vertex in common
    let off = boxes_off(&[
        ([0.0; 3], [1.0; 3], false),
        ([1.0, 0.5, 0.5], [2.0, 1.5, 1.5], false),
    ]);
    let e = load(&off, Format::Off).unwrap_err();
    assert_eq!(meeting_shells(&e), Some([0, 1]), "{e}");
    // the two cubes without the square between them: one box of volume 2
    let mut text = String::from("OFF\n12 10 0\n");
    for x in 0..3 {
        for (y, z) in [(0, 0), (1, 0), (0, 1), (1, 1)] {
            text += &format!("{x} {y} {z}\n");
        }
    }
    // vertex 4x + 2z + y; the end squares and two squares on each long side
    let faces = [
        [0, 2, 3, 1],
        [8, 9, 11, 10],
        [0, 1, 5, 4],
        [4, 5, 9, 8],
        [2, 6, 7, 3],
        [6, 10, 11, 7],
        [0, 4, 6, 2],
        [4, 8, 10, 6],
        [1, 3, 7, 5],
        [5, 7, 11, 9],
    ];
    for q in faces {
        text += &format!("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
    }
    let s = load(&text, Format::Off).unwrap();
    assert_eq!((s.shells().len(), s.faces().len()), (1, 6));
    assert_eq!(volume(&s), Rational::from(2));
}

#[test]
fn disjoint_cubes_and_a_proper_cavity_are_valid() {
    let two = load(
        &boxes_off(&[([0.0; 3], [1.0; 3], false), ([2.0; 3], [3.0; 3], false)]),
        Format::Off,
    )
    .unwrap();
    assert_eq!(two.shells().len(), 2);
    assert_eq!(volume(&two), Rational::from(2));
    // given outward, the cavity is turned inward by the builder
    for inward in [true, false] {
        let cavity = load(
            &boxes_off(&[([0.0; 3], [3.0; 3], false), ([1.0; 3], [2.0; 3], inward)]),
            Format::Off,
        )
        .unwrap();
        assert_eq!(cavity.shells().len(), 2);
        assert_eq!(volume(&cavity), Rational::from(26));
    }
    // two cubes sharing only a corner point would weld it into a vertex of
    // two fans; repaired, each cube has its own copy of it
    let corner = boxes_off(&[([0.0; 3], [1.0; 3], false), ([1.0; 3], [2.0; 3], false)]);
    assert!(matches!(
        load_strict(&corner, Format::Off),
        Err(SolidError::NonManifoldVertex { .. })
    ));
    let s = load(&corner, Format::Off).unwrap();
    assert_eq!((s.shells().len(), s.vertices().len()), (2, 16));
}

#[test]
fn a_cube_of_triangles_given_inside_out_is_turned_outward() {
    // every triangle reversed: the builder flips them all, then merges the squares
    let mut obj = String::new();
    for i in 0..8 {
        obj += &format!("v {} {} {}\n", i & 1, i >> 1 & 1, i >> 2 & 1);
    }
    for q in [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ] {
        let q = q.map(|i| i + 1);
        obj += &format!(
            "f {} {} {}\nf {} {} {}\n",
            q[2], q[1], q[0], q[3], q[2], q[0]
        );
    }
    let s = load(&obj, Format::Obj).unwrap();
    assert_eq!(s.faces().len(), 6);
    s.check_geometry().unwrap();
    assert_eq!(volume(&s), Rational::from(1));
}
