//! Leaves compared with `OpenSCAD` 2021.01's own output (`openscad -o x.off`) for single-object programs, when
//! `openscad` is installed.

use std::path::Path;
use std::process::Command;

use steinitz_csg::Csg;

fn leaf_vertices(c: &Csg, out: &mut Vec<[f64; 3]>) {
    match c {
        Csg::Mesh(m) => out.extend_from_slice(&m.mesh.positions),
        Csg::Union(k) | Csg::Intersection(k) | Csg::Difference(k) | Csg::Hull(k) => {
            for x in k {
                leaf_vertices(x, out);
            }
        }
        Csg::Solid(_) | Csg::Transform(..) => panic!("unexpected node {c:?}"),
    }
}

fn read_off(path: &Path) -> Vec<[f64; 3]> {
    let text = std::fs::read_to_string(path).expect("openscad wrote the OFF file");
    let mut words = text.split_whitespace();
    assert_eq!(words.next(), Some("OFF"));
    let nv: usize = words
        .next()
        .and_then(|w| w.parse().ok())
        .expect("vertex count");
    let _nf = words.next();
    let _ne = words.next();
    (0..nv)
        .map(|_| {
            [0, 1, 2].map(|_| {
                words
                    .next()
                    .and_then(|w| w.parse().ok())
                    .expect("a coordinate")
            })
        })
        .collect()
}

/// Whether `ours` prints as `theirs` at `OpenSCAD`'s `%g` precision: within half a unit of the sixth significant
/// digit (with a little slack for values that round either way).
fn same_printed(ours: f64, theirs: f64) -> bool {
    if theirs == 0.0 {
        return ours.abs() < 1e-12;
    }
    let unit = 10f64.powf(theirs.abs().log10().floor() - 5.0);
    (ours - theirs).abs() <= 0.51 * unit
}

fn compare(name: &str, src: &str, dir: &Path) {
    let scad = dir.join(format!("{name}.scad"));
    let off = dir.join(format!("{name}.off"));
    std::fs::write(&scad, src).expect("scratch file");
    let status = Command::new("openscad")
        .arg("-o")
        .arg(&off)
        .arg(&scad)
        .output()
        .expect("openscad runs");
    assert!(
        status.status.success(),
        "{name}: openscad failed: {}",
        String::from_utf8_lossy(&status.stderr)
    );
    let theirs = read_off(&off);
    let p = steinitz_scad::evaluate_str(src, name, &[]).expect("evaluates");
    let mut ours = Vec::new();
    leaf_vertices(&p.tree, &mut ours);
    assert_eq!(
        ours.len(),
        theirs.len(),
        "{name}: {} vertices here, {} from OpenSCAD",
        ours.len(),
        theirs.len()
    );
    for t in &theirs {
        assert!(
            ours.iter()
                .any(|o| (0..3).all(|i| same_printed(o[i], t[i]))),
            "{name}: OpenSCAD's vertex {t:?} is not among ours"
        );
    }
}

const CASES: &[(&str, &str)] = &[
    ("sphere_fn7", "sphere(r=5, $fn=7);"),
    ("sphere_default", "sphere(r=10);"),
    ("sphere_small", "sphere(0.5);"),
    ("sphere_fs_fa", "sphere(1, $fs=0.1, $fa=5);"),
    ("sphere_d", "sphere(d=3, $fn=12);"),
    ("cylinder_default", "cylinder(h=10, r=3);"),
    ("cone", "cylinder(h=5, r1=2, r2=0, $fn=10);"),
    ("frustum_center", "cylinder(h=3, r1=1, r2=3, center=true, $fa=6, $fs=0.5);"),
    ("cylinder_d", "cylinder(d=4, h=2, $fn=5);"),
    ("cube_center", "cube([1, 2, 3], center=true);"),
    ("extrude_circle", "linear_extrude(height=5) circle(r=3, $fn=9);"),
    ("extrude_circle_default", "linear_extrude(2) circle(r=7);"),
    ("extrude_scale", "linear_extrude(10, center=true, scale=0.5) square(4, center=true);"),
    ("extrude_twist_slices", "linear_extrude(height=10, twist=90, slices=5) square([4, 2]);"),
    ("extrude_twist_auto", "linear_extrude(height=10, twist=180) circle(2, $fn=6);"),
    ("extrude_scale_xy", "linear_extrude(5, scale=[1, 2]) square(3);"),
    ("extrude_polygon", "linear_extrude(1) polygon([[0,0],[4,0],[4,3],[2,1],[0,3]]);"),
    ("rotate_extrude_torus", "rotate_extrude($fn=12) translate([5, 0]) circle(1, $fn=8);"),
    ("rotate_extrude_angle", "rotate_extrude(angle=90, $fn=16) translate([3, 0]) square(1);"),
    ("rotate_extrude_axis", "rotate_extrude($fn=10) polygon([[0,0],[2,0],[0,3]]);"),
    ("rotate_euler", "rotate([30, 45, 60]) cube([1, 2, 3]);"),
    ("rotate_90", "rotate(90) cube([1, 2, 3]);"),
    (
        "chain",
        "translate([1, 2, 3]) scale([2, 1, 0.5]) rotate(a=33, v=[1, 1, 0]) cube(2, center=true);",
    ),
    ("mirror", "mirror([1, 1, 0]) cube([1, 2, 3]);"),
    ("multmatrix", "multmatrix([[1, 0.5, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0]]) cube(1);"),
    ("resize_auto", "resize([3, 0, 0], auto=true) sphere(1, $fn=8);"),
    (
        "polyhedron",
        "polyhedron(points=[[0,0,0],[10,0,0],[10,10,0],[0,10,0],[5,5,8]], faces=[[0,1,4],[1,2,4],[2,3,4],[3,0,4],[1,0,3],[2,1,3]]);",
    ),
    (
        "module_for",
        "module ring(n, r) { for (i = [0 : n - 1]) rotate(i * 360 / n) translate([r, 0, 0]) cube(1); } ring(1, 3);",
    ),
];

#[test]
fn primitives_match_openscad() {
    if !steinitz_testkit::program("primitives_match_openscad", "openscad", &["--version"]) {
        return;
    }
    let dir = steinitz_testkit::scratch("scad-openscad");
    for (name, src) in CASES {
        compare(name, src, &dir);
    }
    let _ = std::fs::remove_dir_all(&dir);
}
