//! Every `.scad` model of the shared data evaluates to the expected tree, with `OpenSCAD`'s primitive vertices, and
//! the bounding box of `OpenSCAD`'s render beside it.

use std::path::Path;

use steinitz_csg::Csg;

/// The tree's shape: `U`, `I`, `D`, `H` for the operations, `NvMf` for a mesh leaf with N vertices and M faces.
fn shape(c: &Csg) -> String {
    let list = |k: &[Csg]| k.iter().map(shape).collect::<Vec<_>>().join(",");
    match c {
        Csg::Mesh(m) => format!("{}v{}f", m.mesh.positions.len(), m.mesh.faces.len()),
        Csg::Union(k) => format!("U({})", list(k)),
        Csg::Intersection(k) => format!("I({})", list(k)),
        Csg::Difference(k) => format!("D({})", list(k)),
        Csg::Hull(k) => format!("H({})", list(k)),
        Csg::Solid(_) | Csg::Transform(..) => "?".into(),
    }
}

/// The bounding box the tree's result has when differences do not reach the first operand's extremes (true of
/// every model here).
fn bbox(c: &Csg) -> [[f64; 3]; 2] {
    let mut b = [[f64::INFINITY; 3], [f64::NEG_INFINITY; 3]];
    let mut add = |o: [[f64; 3]; 2]| {
        for i in 0..3 {
            b[0][i] = b[0][i].min(o[0][i]);
            b[1][i] = b[1][i].max(o[1][i]);
        }
    };
    match c {
        Csg::Mesh(m) => {
            for p in &m.mesh.positions {
                add([*p, *p]);
            }
        }
        Csg::Difference(k) => add(bbox(&k[0])),
        Csg::Union(k) | Csg::Intersection(k) | Csg::Hull(k) => {
            for x in k {
                add(bbox(x));
            }
        }
        Csg::Solid(_) | Csg::Transform(..) => panic!("unexpected node"),
    }
    b
}

fn off_bbox(path: &Path) -> [[f64; 3]; 2] {
    let text = std::fs::read_to_string(path).expect("the render");
    let mut w = text.split_whitespace();
    assert_eq!(w.next(), Some("OFF"));
    let nv: usize = w.next().and_then(|x| x.parse().ok()).expect("vertex count");
    w.next();
    w.next();
    let mut b = [[f64::INFINITY; 3], [f64::NEG_INFINITY; 3]];
    for _ in 0..nv {
        let p: [f64; 3] =
            [0, 1, 2].map(|_| w.next().and_then(|x| x.parse().ok()).expect("a coordinate"));
        b[0] = [0, 1, 2].map(|i| b[0][i].min(p[i]));
        b[1] = [0, 1, 2].map(|i| b[1][i].max(p[i]));
    }
    b
}

const EXPECTED: &[(&str, &str)] = &[
    ("cavity_box", "D(8v6f,8v6f)"),
    ("cone_on_box", "U(8v6f,17v17f)"),
    ("fig1_box_on_box", "U(8v6f,8v6f)"),
    ("fig5_steps", "U(8v6f,8v6f,8v6f)"),
    ("fig9_notch", "D(8v6f,8v6f)"),
    ("genus1_frame", "D(8v6f,8v6f)"),
    ("genus2_plate", "D(8v6f,8v6f,8v6f)"),
    ("hole_in_face", "D(8v6f,8v6f)"),
    ("lshape", "U(8v6f,8v6f)"),
    // OpenSCAD's cylinders with $fn = 24 and 12: 2n vertices, n side quads and two caps
    ("prism_cylinder", "D(48v26f,24v14f)"),
];

#[test]
fn shared_openscad_models() {
    let data = steinitz_testkit::require_data!("shared_openscad_models");
    let files = steinitz_testkit::data_files("openscad", "scad");
    assert_eq!(
        files.len(),
        EXPECTED.len(),
        "a model without an expected tree"
    );
    for f in &files {
        let stem = f.file_stem().and_then(|s| s.to_str()).unwrap_or_default();
        let want = EXPECTED
            .iter()
            .find(|(n, _)| *n == stem)
            .unwrap_or_else(|| panic!("no expected tree for {stem}"))
            .1;
        let p = steinitz_scad::evaluate_file(f, &[]).unwrap_or_else(|e| panic!("{stem}: {e}"));
        assert!(p.warnings.is_empty(), "{stem}: {:?}", p.warnings);
        assert_eq!(shape(&p.tree), want, "{stem}");
        let ours = bbox(&p.tree);
        let theirs = off_bbox(&data.join("openscad").join(format!("{stem}.off")));
        for k in 0..2 {
            for i in 0..3 {
                assert!(
                    (ours[k][i] - theirs[k][i]).abs() <= 1e-5 * theirs[k][i].abs().max(1.0),
                    "{stem}: bounding box {ours:?} against OpenSCAD's {theirs:?}"
                );
            }
        }
    }
}

#[test]
fn prism_cylinder_vertices_are_openscads() {
    let data = steinitz_testkit::require_data!("prism_cylinder_vertices_are_openscads");
    let p = steinitz_scad::evaluate_file(&data.join("openscad/prism_cylinder.scad"), &[])
        .expect("evaluates");
    let Csg::Difference(k) = &p.tree else {
        panic!("a difference")
    };
    let Csg::Mesh(outer) = &k[0] else {
        panic!("a mesh")
    };
    // the outer cylinder's 48 vertices are vertices of the render, which keeps them
    let text =
        std::fs::read_to_string(data.join("openscad/prism_cylinder.off")).expect("the render");
    let render: Vec<[f64; 3]> = text
        .lines()
        .skip(1)
        .take(72)
        .map(|l| {
            let v: Vec<f64> = l
                .split_whitespace()
                .map(|x| x.parse().expect("number"))
                .collect();
            [v[0], v[1], v[2]]
        })
        .collect();
    for p in &outer.mesh.positions {
        assert!(
            render
                .iter()
                .any(|r| (0..3).all(|i| (r[i] - p[i]).abs() <= 5e-5 * p[i].abs().max(1.0))),
            "{p:?} is not a vertex of OpenSCAD's render"
        );
    }
}
