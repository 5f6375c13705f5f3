//! Meshes that need repair: `info` reports each repair with its count (text
//! and JSON), `--strict` refuses them as before; the output of `openscad` for
//! touching solids loads with the volume its mesh has.

mod common;

use common::{arg, run};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn text(o: &Output) -> String {
    format!(
        "{}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    )
}

/// The unit cube's faces over corners `i` at `(i & 1, i >> 1 & 1, i >> 2 & 1)`,
/// counter-clockwise from outside.
const CUBE_FACES: [[usize; 4]; 6] = [
    [0, 2, 3, 1],
    [4, 5, 7, 6],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 4, 6, 2],
    [1, 3, 7, 5],
];

/// An OFF file of unit cubes at the given corners, each as six outward quads.
fn cubes_off(at: &[[i64; 3]]) -> String {
    let mut v = String::new();
    let mut f = String::new();
    for (b, c) in at.iter().enumerate() {
        for i in 0..8 {
            let k = [i & 1, i >> 1 & 1, i >> 2 & 1].map(|b| b as i64);
            v += &format!("{} {} {}\n", c[0] + k[0], c[1] + k[1], c[2] + k[2]);
        }
        for q in CUBE_FACES {
            let q = q.map(|i| i + 8 * b);
            f += &format!("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
        }
    }
    format!("OFF\n{} {} 0\n{v}{f}", 8 * at.len(), 6 * at.len())
}

fn write(dir: &Path, name: &str, content: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, content).unwrap();
    p
}

fn json_of(o: &Output) -> Value {
    serde_json::from_slice(&o.stdout).unwrap_or_else(|e| panic!("{e}: {}", text(o)))
}

#[test]
fn info_reports_the_repairs_and_strict_refuses() {
    let dir = steinitz_testkit::scratch("cli-repair-info");
    let edge = write(&dir, "edge.off", &cubes_off(&[[0, 0, 0], [1, 1, 0]]));
    let o = run(&["info", "--json", arg(&edge)]);
    assert!(o.status.success(), "{}", text(&o));
    let v = json_of(&o);
    assert_eq!(v["valid"], true);
    assert_eq!(v["shells"], 2);
    assert_eq!(v["volume"], "2");
    assert_eq!(v["repairs"]["split_edges"], 1);
    assert_eq!(v["repairs"]["split_vertices"], 2);
    assert_eq!(v["repairs"]["removed_walls"], 0);
    let o = run(&["info", arg(&edge)]);
    assert!(o.status.success(), "{}", text(&o));
    let t = text(&o);
    assert!(
        t.contains("repaired: 1 edge of more than two faces split, 2 vertices where shells or sheets touch split"),
        "{t}"
    );
    // --strict: the old refusal, as an invalid solid (exit 1)
    let o = run(&["info", "--strict", arg(&edge)]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    assert!(text(&o).contains("non-manifold edge"), "{}", text(&o));
    let o = run(&["info", "--strict", "--json", arg(&edge)]);
    assert_eq!(o.status.code(), Some(1), "{}", text(&o));
    let v = json_of(&o);
    assert_eq!(v["valid"], false);
    assert!(
        v["error"].as_str().unwrap().contains("non-manifold edge"),
        "{v}"
    );
    // every command that loads solids has --strict: an error, exit 2
    let out = dir.join("out.json");
    let o = run(&["convert", "--strict", arg(&edge), arg(&out)]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("non-manifold edge"), "{}", text(&o));
    assert!(!out.exists());
    let o = run(&["convert", arg(&edge), arg(&out)]);
    assert!(o.status.success(), "{}", text(&o));
    // and says on stderr that it repaired the file, naming it
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(
        err.contains(&format!(
            "warning: {}: repaired: 1 edge of more than two faces split",
            edge.display()
        )),
        "{err}"
    );
    // two stacked cubes: the square between them is an internal wall
    let wall = write(&dir, "wall.off", &cubes_off(&[[0, 0, 0], [0, 0, 1]]));
    let v = json_of(&run(&["info", "--json", arg(&wall)]));
    assert_eq!(
        (v["shells"].clone(), v["faces"].clone()),
        (1.into(), 6.into())
    );
    assert_eq!(v["repairs"]["removed_walls"], 1);
    assert!(
        text(&run(&["info", arg(&wall)])).contains("1 internal wall (opposite face pair) removed")
    );
    // a clean cube: no repairs, and no word of them
    let cube = write(&dir, "cube.off", &cubes_off(&[[0, 0, 0]]));
    let o = run(&["info", "--json", arg(&cube)]);
    assert!(json_of(&o).get("repairs").is_none());
    assert!(!text(&run(&["info", arg(&cube)])).contains("repaired"));
    let o = run(&["convert", arg(&cube), arg(&out)]);
    assert!(
        o.status.success() && !String::from_utf8_lossy(&o.stderr).contains("warning"),
        "{}",
        text(&o)
    );
    let _ = std::fs::remove_dir_all(&dir);
}

/// The signed volume of an OFF mesh's polygons (fans), in `f64`.
fn off_volume(path: &Path) -> f64 {
    let t = std::fs::read_to_string(path).unwrap();
    let mut words = t
        .lines()
        .map(|l| l.split('#').next().unwrap_or(""))
        .flat_map(str::split_whitespace)
        .skip(1);
    let mut next = || words.next().unwrap();
    let nv: usize = next().parse().unwrap();
    let nf: usize = next().parse().unwrap();
    let _: usize = next().parse().unwrap();
    let mut p = Vec::with_capacity(nv);
    for _ in 0..nv {
        let c: [f64; 3] = [0, 1, 2].map(|_| next().parse().unwrap());
        p.push(c);
    }
    let mut vol = 0.0;
    for _ in 0..nf {
        let k: usize = next().parse().unwrap();
        let f: Vec<usize> = (0..k).map(|_| next().parse().unwrap()).collect();
        for j in 1..k - 1 {
            let [a, b, c] = [p[f[0]], p[f[j]], p[f[j + 1]]];
            vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                + a[2] * (b[0] * c[1] - b[1] * c[0]))
                / 6.0;
        }
    }
    vol
}

#[test]
fn openscad_meshes_of_touching_solids_load_with_their_volume() {
    let test = "openscad_meshes_of_touching_solids_load_with_their_volume";
    if !steinitz_testkit::program(test, "openscad", &["--version"]) {
        return;
    }
    let dir = steinitz_testkit::scratch("cli-repair-openscad");
    // (name, model, whether the mesh needs repair)
    let models = [
        ("corner", "union(){cube(1); translate([1,1,1]) cube(1);}", true),
        ("edge", "union(){cube(1); translate([1,1,0]) cube(1);}", true),
        (
            "edges",
            "union(){cube(1); translate([1,1,0]) cube(1); translate([2,0,0]) cube(1);}",
            true,
        ),
        (
            "hole",
            "difference(){cube([4,4,2]); translate([2,2,0]) cylinder(h=2, r=1, $fn=12);}",
            false,
        ),
        (
            "steps",
            "union(){cube([3,3,1]); translate([1,1,1]) cube([1,1,1]); translate([2,2,2]) cube(1);}",
            true,
        ),
        (
            "slab",
            "difference(){cube([3,3,3]); translate([1,-1,1]) cube([1,5,1]); translate([-1,1,1]) cube([5,1,1]);}",
            false,
        ),
    ];
    for (name, model, needs_repair) in models {
        let scad = write(&dir, &format!("{name}.scad"), model);
        let off = dir.join(format!("{name}.off"));
        let o = Command::new("openscad")
            .args(["-o", arg(&off), arg(&scad)])
            .output()
            .unwrap();
        assert!(o.status.success() && off.is_file(), "{name}: {}", text(&o));
        let o = run(&["info", "--json", arg(&off)]);
        assert!(o.status.success(), "{name}: {}", text(&o));
        let v = json_of(&o);
        let want = off_volume(&off);
        let got = v["volume_approx"].as_f64().unwrap();
        assert!(
            (got - want).abs() <= 1e-9 * want.abs().max(1.0),
            "{name}: {got} against {want}"
        );
        assert_eq!(v.get("repairs").is_some(), needs_repair, "{name}: {v}");
        let strict = run(&["info", "--strict", "--json", arg(&off)]);
        let code = if needs_repair { 1 } else { 0 };
        assert_eq!(
            strict.status.code(),
            Some(code),
            "{name}: {}",
            text(&strict)
        );
    }
    let _ = std::fs::remove_dir_all(&dir);
}
