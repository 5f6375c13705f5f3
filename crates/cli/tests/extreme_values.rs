//! The `steinitz` command on coordinates at the ends of the `f64` range —
//! ±1e300, ±`f64::MAX`, 1e-300, the smallest normal and subnormal values — and
//! on non-finite tokens: every command ends with a result or an error
//! message, never with a panic (exit status 101). Valid solids stay valid:
//! `info`, `dual`, `rebuild` and the exact formats work on all of them, and
//! an OFF file written from one reads back as the same solid.

mod common;

use common::{arg, run};
use std::path::{Path, PathBuf};

/// The values tried, as they are written in the files.
const VALUES: [&str; 8] = [
    "1e300",
    "-1e300",
    "1e-300",
    "1.7976931348623157e308",
    "-1.7976931348623157e308",
    "2.2250738585072014e-308",
    "5e-324",
    "4.9406564584124654e-322",
];

const CUBE_FACES: &str = "4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n";

/// Runs the command; it must end with a status of 0, 1 or 2 (never a panic
/// or a signal) and, on 2, with an error message as its last line (after
/// any warnings about what reading changed). Returns the status.
fn run_no_panic(args: &[&str]) -> i32 {
    let o = run(args);
    let err = String::from_utf8_lossy(&o.stderr);
    let code = o.status.code();
    assert!(
        matches!(code, Some(0..=2)) && !err.contains("panicked"),
        "{args:?}: status {code:?}\n{err}"
    );
    if code == Some(2) {
        let last = err.lines().last().unwrap_or("");
        assert!(last.starts_with("error: "), "{args:?}: {err}");
    }
    code.unwrap_or(-1)
}

/// Runs the command; it must succeed.
fn run_ok(args: &[&str]) {
    let o = run(args);
    assert!(
        o.status.success(),
        "{args:?}: {}{}",
        String::from_utf8_lossy(&o.stdout),
        String::from_utf8_lossy(&o.stderr)
    );
}

fn off(points: &[[String; 3]], faces: &str) -> String {
    let mut s = format!("OFF\n{} {} 0\n", points.len(), faces.lines().count());
    for p in points {
        s += &format!("{} {} {}\n", p[0], p[1], p[2]);
    }
    s + faces
}

/// The corners of the box `[lo, hi]` per axis, in OFF corner order (the
/// faces of [`CUBE_FACES`]).
fn cuboid(lo: [&str; 3], hi: [&str; 3]) -> Vec<[String; 3]> {
    let bits = [
        [0, 0, 0],
        [1, 0, 0],
        [1, 1, 0],
        [0, 1, 0],
        [0, 0, 1],
        [1, 0, 1],
        [1, 1, 1],
        [0, 1, 1],
    ];
    bits.iter()
        .map(|b| [0, 1, 2].map(|k| if b[k] == 1 { hi[k] } else { lo[k] }.to_string()))
        .collect()
}

/// The cube `[-1, 1]^3`.
fn cube() -> Vec<[String; 3]> {
    cuboid(["-1"; 3], ["1"; 3])
}

/// Valid solids with the value `v` (of magnitude `m`) in their coordinates:
/// the unit cube with one corner moved along y to `v` (outwards, so its
/// faces there are not planar), the cube of half side `m`, the tetrahedron
/// with corners `m` on the axes, and the box `[0, m] × [0, 1]²`.
fn solids(v: &str) -> Vec<(&'static str, String)> {
    let m = v.trim_start_matches('-');
    let neg = format!("-{m}");
    let mut one = cube();
    // corner 2 is (1, 1, -1), corner 0 is (-1, -1, -1)
    one[if v.starts_with('-') { 0 } else { 2 }][1] = v.to_string();
    let tet: Vec<[String; 3]> = [["0", "0", "0"], [m, "0", "0"], ["0", m, "0"], ["0", "0", m]]
        .iter()
        .map(|p| p.map(str::to_string))
        .collect();
    vec![
        ("one", off(&one, CUBE_FACES)),
        (
            "scaled",
            off(&cuboid([neg.as_str(); 3], [m; 3]), CUBE_FACES),
        ),
        ("tet", off(&tet, "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")),
        ("long", off(&cuboid(["0"; 3], [m, "1", "1"]), CUBE_FACES)),
    ]
}

/// Every command on one solid file; `cube` is an ordinary cube for the
/// morph. When `valid`, the exact forms, rebuild and OFF must work.
fn every_command(input: &Path, cube: &Path, dir: &Path, valid: bool) {
    let i = arg(input);
    let out = |name: &str| dir.join(name);
    let must = |args: &[&str]| {
        if valid {
            run_ok(args);
        } else {
            run_no_panic(args);
        }
    };
    must(&["info", "--json", i]);
    must(&["equal", i, i]);
    // the exact forms always work, and rebuild
    let asdr = out("x.asdr.json");
    must(&["dual", "--augmented", i, "-o", arg(&asdr)]);
    must(&["rebuild", arg(&asdr), "-o", arg(&out("rebuilt.json"))]);
    must(&["equal", i, arg(&out("rebuilt.json"))]);
    must(&["dual", i, "-o", arg(&out("x.sdr.json"))]);
    must(&["convert", i, arg(&out("x.json"))]);
    // OFF holds every f64 exactly: the same solid again
    let copy = out("copy.off");
    must(&["convert", i, arg(&copy)]);
    must(&["equal", i, arg(&copy)]);
    must(&["rebuild", arg(&asdr), "-o", arg(&out("rebuilt.off"))]);
    // the other formats: a file or a clear error (STL and GLB hold f32 only)
    for ext in ["obj", "ply", "stl", "glb", "asdr.json", "sdr.json"] {
        run_no_panic(&["convert", i, arg(&out(&format!("x.{ext}")))]);
    }
    for (fmt, name) in [("png", "x.png"), ("svg", "x.svg")] {
        run_no_panic(&["render", i, "-o", arg(&out(name)), "--size", "60x40"]);
        run_no_panic(&[
            "render",
            "--dual",
            i,
            "-o",
            arg(&out(&format!("d.{fmt}"))),
            "--size",
            "60x40",
        ]);
    }
    run_no_panic(&["realize", i, "-o", arg(&out("r.off"))]);
    run_no_panic(&["realize", i, "-o", arg(&out("r.json")), "--json"]);
    let frames = out("frames");
    run_no_panic(&[
        "morph",
        i,
        arg(cube),
        "-o",
        arg(&out("m.glb")),
        "--frames",
        "2",
        "--frames-dir",
        arg(&frames),
    ]);
    run_no_panic(&[
        "morph",
        arg(cube),
        i,
        "-o",
        arg(&out("m2.glb")),
        "--frames",
        "2",
    ]);
    run_no_panic(&[
        "transform",
        "--rotate",
        "1,2,3,30",
        i,
        "-o",
        arg(&out("t.json")),
    ]);
    run_no_panic(&["transform", "--scale", "1e10", i, "-o", arg(&out("t.off"))]);
    run_no_panic(&["congruent", i, arg(cube)]);
}

#[test]
fn no_command_panics_at_the_ends_of_the_f64_range() {
    let dir: PathBuf = steinitz_testkit::scratch("cli-extreme-values");
    let cube_file = dir.join("cube.off");
    std::fs::write(&cube_file, off(&cube(), CUBE_FACES)).unwrap();
    let mut invalid = Vec::new();
    for (k, v) in VALUES.iter().enumerate() {
        for (shape, text) in solids(v) {
            let input = dir.join(format!("{shape}_{k}.off"));
            std::fs::write(&input, text).unwrap();
            let work = dir.join(format!("{shape}_{k}"));
            std::fs::create_dir_all(&work).unwrap();
            let valid = run_no_panic(&["info", arg(&input)]) == 0;
            if !valid {
                invalid.push(format!("{shape} {v}"));
            }
            every_command(&input, &cube_file, &work, valid);
        }
    }
    // a 17-digit value beside ones of size 1 is snapped to the grid of the
    // bounding box (2^-26): the smallest normal f64 becomes 0, and the box
    // [0, v] × [0, 1]² has no volume left (info says so; the subnormal
    // 4.94…e-322 is the short decimal 5e-322 and stays); every other input
    // is a valid solid
    assert_eq!(invalid, ["long 2.2250738585072014e-308"]);
}

/// The extreme values in the other text formats read as in OFF.
#[test]
fn other_formats_read_extreme_values_too() {
    let dir = steinitz_testkit::scratch("cli-extreme-formats");
    let (m, n) = ("1.7976931348623157e308", "-1.7976931348623157e308");
    let corners = cuboid([n; 3], [m; 3]);
    let mut obj = String::new();
    for p in &corners {
        obj += &format!("v {} {} {}\n", p[0], p[1], p[2]);
    }
    for f in CUBE_FACES.lines() {
        let idx: Vec<String> = f
            .split(' ')
            .skip(1)
            .map(|i| (i.parse::<usize>().unwrap() + 1).to_string())
            .collect();
        obj += &format!("f {}\n", idx.join(" "));
    }
    let mut ply = "ply\nformat ascii 1.0\nelement vertex 8\nproperty double x\nproperty double y\n\
                   property double z\nelement face 6\nproperty list uchar int vertex_indices\n\
                   end_header\n"
        .to_string();
    for p in &corners {
        ply += &format!("{} {} {}\n", p[0], p[1], p[2]);
    }
    ply += CUBE_FACES;
    let off_file = dir.join("max.off");
    std::fs::write(&off_file, off(&corners, CUBE_FACES)).unwrap();
    for (name, text) in [("max.obj", obj), ("max.ply", ply)] {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        run_ok(&["info", arg(&p)]);
        run_ok(&["equal", arg(&p), arg(&off_file)]);
    }
}

/// NaN, infinities and values that overflow when parsed are refused with
/// the file, the line and the token; no command panics on them.
#[test]
fn non_finite_coordinates_are_clear_errors() {
    let dir = steinitz_testkit::scratch("cli-non-finite");
    let cube_file = dir.join("cube.off");
    std::fs::write(&cube_file, off(&cube(), CUBE_FACES)).unwrap();
    for (k, bad) in ["nan", "inf", "-inf", "1e400", "-1e309"].iter().enumerate() {
        let mut c = cube();
        c[3][1] = (*bad).to_string();
        let input = dir.join(format!("bad_{k}.off"));
        std::fs::write(&input, off(&c, CUBE_FACES)).unwrap();
        let i = arg(&input);
        let o = run(&["info", i]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{bad}: {err}");
        assert!(err.contains(&format!("bad_{k}.off:6: ")), "{bad}: {err}");
        assert!(err.contains(&format!("\"{bad}\"")), "{bad}: {err}");
        let out = |n: &str| dir.join(format!("{k}_{n}"));
        for args in [
            vec!["convert", i, arg(&out("x.off"))],
            vec!["dual", i, "-o", arg(&out("x.asdr.json"))],
            vec!["render", i, "-o", arg(&out("x.png"))],
            vec!["realize", i, "-o", arg(&out("r.off"))],
            vec!["morph", i, arg(&cube_file), "-o", arg(&out("m.glb"))],
            vec!["morph", arg(&cube_file), i, "-o", arg(&out("m2.glb"))],
        ] {
            assert_eq!(run_no_panic(&args), 2, "{args:?}");
        }
    }
}
