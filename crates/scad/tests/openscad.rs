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
/// digit (with a little slack for values that round either way), plus `grid` for programs whose objects
/// `OpenSCAD` unions: its CGAL union moves vertices by a few 1e-6 (snapping to a grid of 2^-20 among others).
fn same_printed(ours: f64, theirs: f64, grid: f64) -> bool {
    if theirs == 0.0 {
        return ours.abs() <= 1e-12 + grid;
    }
    let unit = 10f64.powf(theirs.abs().log10().floor() - 5.0);
    (ours - theirs).abs() <= 0.51 * unit + grid
}

fn compare(name: &str, src: &str, dir: &Path, grid: f64) {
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
                .any(|o| (0..3).all(|i| same_printed(o[i], t[i], grid))),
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
    (
        "extrude_polygon_hole",
        "linear_extrude(2) polygon([[0,0],[10,0],[10,10],[0,10],[2,2],[6,2],[4,5]], paths=[[0,1,2,3],[4,5,6]]);",
    ),
    (
        "rotate_extrude_difference",
        "rotate_extrude($fn=12) difference() { translate([2, 0]) square(4); translate([3, 1]) square(1); }",
    ),
    ("extrude_to_apex", "linear_extrude(5, scale=0) square(2, center=true);"),
    ("sphere_fn3", "sphere(2, $fn=3);"),
    ("cylinder_fn2", "cylinder(h=1, r=1, $fn=2);"),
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

/// A model with modules, loops, functions and most primitives and transforms, its parts placed apart so that
/// `OpenSCAD`'s union keeps every vertex of every part.
const MODEL: &str = r#"// a bracket-like model: parts placed apart so the render keeps every primitive's vertices
$fn = 24;
wall = 2;
holes = [[5, 5], [25, 5], [15, 20]];
module plate(size = [30, 25, wall]) cube(size);
module post(h = 10, r = 3) cylinder(h = h, r = r);
module ring(n = 6, radius = 20) {
    for (i = [0 : n - 1]) rotate([0, 0, i * 360 / n]) translate([radius, 0, 0]) children();
}
function offsets(v, d) = [for (p = v) p + [d, d]];
translate([0, 0, 0]) plate();
for (p = offsets(holes, 100)) translate([p[0], p[1], 0]) post(h = 5 + p[0] / 50);
translate([0, 100, 0]) ring(5, 30) sphere(r = 4, $fn = 10);
translate([100, 100, 0]) mirror([1, 0, 0]) rotate([10, 20, 30]) cube([4, 5, 6], center = true);
translate([-100, 0, 0]) linear_extrude(height = 8, twist = 45, scale = 0.8) square([6, 4], center = true);
translate([-100, 100, 0]) rotate_extrude(angle = 270, $fn = 20) translate([8, 0]) circle(r = 2, $fn = 8);
translate([0, -100, 0]) scale([1, 2, 0.5]) polyhedron(
    points = [[0, 0, 0], [10, 0, 0], [10, 10, 0], [0, 10, 0], [5, 5, 8]],
    faces = [[0, 1, 4], [1, 2, 4], [2, 3, 4], [3, 0, 4], [1, 0, 3], [2, 1, 3]]);
translate([-100, -100, 0]) multmatrix([[1, 0.2, 0, 0], [0, 1, 0.3, 0], [0, 0, 1, 0]]) cylinder(h = 6, r1 = 3, r2 = 1, center = true);
translate([100, -100, 0]) resize([10, 0, 7], auto = [false, true, false]) sphere(3, $fn = 12);
if (len(holes) == 3) translate([200, 0, 0]) cube(1); else translate([200, 0, 0]) cube(2);
"#;

#[test]
fn primitives_match_openscad() {
    if !steinitz_testkit::program("primitives_match_openscad", "openscad", &["--version"]) {
        return;
    }
    let dir = steinitz_testkit::scratch("scad-openscad");
    for (name, src) in CASES {
        compare(name, src, &dir, 0.0);
    }
    compare("model", MODEL, &dir, 1e-5);
    let _ = std::fs::remove_dir_all(&dir);
}
