//! The outputs and options of every command: paths checked before any
//! work and several outputs written all or none, long file names, one
//! extension rule, range-checked (and negative) numeric options, errors that
//! name their file once, solids at extreme scales, and `realize` of a mesh
//! whose triangles merge into a few faces.

mod common;

use common::{arg, run, run_ok, stderr, stdout};
#[path = "../../io/tests/glb_check/mod.rs"]
mod glb_check;

use serde_json::Value;
use std::path::{Path, PathBuf};

/// Runs the command and checks that it fails with exit code 2 and a
/// message containing every one of `needles`; returns the message.
fn run_err(args: &[&str], needles: &[&str]) -> String {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    for n in needles {
        assert!(err.contains(n), "{args:?}: expected \"{n}\" in {err}");
    }
    err
}

/// The names in `dir`, sorted (hidden temporaries included).
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().to_string())
        .collect();
    v.sort();
    v
}

/// The cube `[0, s]³` as an OFF file (six quadrilaterals), `s` as written.
fn cube(dir: &Path, name: &str, s: &str) -> PathBuf {
    let mut text = String::from("OFF\n8 6 0\n");
    for i in 0..8 {
        let c = |k: usize| if i >> k & 1 == 1 { s } else { "0" };
        text += &format!("{} {} {}\n", c(0), c(1), c(2));
    }
    for q in [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ] {
        text += &format!("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
    }
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// The octahedron with vertices `±s` on the axes as an OFF file.
fn octahedron(dir: &Path, name: &str, s: &str) -> PathBuf {
    let m = format!("-{s}");
    let mut text = String::from("OFF\n6 8 0\n");
    for v in [
        [s, "0", "0"],
        [&m, "0", "0"],
        ["0", s, "0"],
        ["0", &m, "0"],
        ["0", "0", s],
        ["0", "0", &m],
    ] {
        text += &format!("{} {} {}\n", v[0], v[1], v[2]);
    }
    for t in [
        [0, 2, 4],
        [2, 1, 4],
        [1, 3, 4],
        [3, 0, 4],
        [2, 0, 5],
        [1, 2, 5],
        [3, 1, 5],
        [0, 3, 5],
    ] {
        text += &format!("3 {} {} {}\n", t[0], t[1], t[2]);
    }
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

/// A scratch folder with a cube and an octahedron of unit size.
fn inputs(name: &str) -> (PathBuf, PathBuf, PathBuf) {
    let dir = steinitz_testkit::scratch(&format!("cli-outputs-{name}"));
    let a = cube(&dir, "cube.off", "1");
    let b = octahedron(&dir, "octahedron.off", "1");
    (dir, a, b)
}

#[test]
fn several_outputs_are_checked_first_and_written_all_or_none() {
    let (dir, a, b) = inputs("all-or-none");
    let out = dir.join("out");
    std::fs::create_dir(&out).unwrap();
    let glb = out.join("m.glb");
    let a_file = dir.join("cube.off");
    let under_file = a_file.join("x.png");
    let frames_under_file = a_file.join("frames");
    let a_folder = out.join("folder.gif");
    std::fs::create_dir(&a_folder).unwrap();
    for (extra, needle) in [
        (
            ["--gif", "/steinitz-no-such-folder/x.gif"],
            "/steinitz-no-such-folder/x.gif: the folder /steinitz-no-such-folder does not exist",
        ),
        (["--sheet", arg(&under_file)], "is a file, not a folder"),
        (
            ["--frames-dir", arg(&frames_under_file)],
            "is a file, not a folder",
        ),
        (["--gif", arg(&a_folder)], "is a folder, not a file"),
    ] {
        let mut args = vec!["morph", arg(&a), arg(&b), "-o", arg(&glb)];
        args.extend(extra);
        run_err(&args, &[needle]);
        assert_eq!(names(&out), ["folder.gif"], "{extra:?}");
    }
    // the same file twice
    let sheet = out.join("s.png");
    run_err(
        &[
            "morph",
            arg(&a),
            arg(&b),
            "-o",
            arg(&glb),
            "--sheet",
            arg(&sheet),
            "--frames-dir",
            arg(&sheet),
        ],
        &["given as two outputs"],
    );
    std::fs::remove_dir(&a_folder).unwrap();
    // all of them: every file in place, no temporary left
    let gif = out.join("m.gif");
    let frames = out.join("frames");
    run_ok(&[
        "morph",
        arg(&a),
        arg(&b),
        "-o",
        arg(&glb),
        "--gif",
        arg(&gif),
        "--sheet",
        arg(&sheet),
        "--frames-dir",
        arg(&frames),
        "--frames",
        "3",
    ]);
    assert_eq!(names(&out), ["frames", "m.gif", "m.glb", "s.png"]);
    assert_eq!(
        names(&frames),
        ["frame_000.off", "frame_001.off", "frame_002.off"]
    );
}

#[test]
fn single_outputs_and_output_folders_are_checked_before_any_work() {
    let (dir, a, _) = inputs("checked-first");
    let out = dir.join("out");
    std::fs::create_dir(&out).unwrap();
    let a_file = dir.join("cube.off");
    // commands with one output check it before reading their input
    let missing = dir.join("missing.off");
    let off_under_file = a_file.join("x.off");
    for (args, needle) in [
        (
            vec![
                "render",
                arg(&missing),
                "-o",
                "/steinitz-no-such-folder/x.png",
            ],
            "does not exist",
        ),
        (
            vec!["convert", arg(&missing), "/steinitz-no-such-folder/x.off"],
            "does not exist",
        ),
        (
            vec!["realize", arg(&missing), "-o", arg(&off_under_file)],
            "is a file, not a folder",
        ),
        (
            vec!["dual", arg(&missing), "-o", arg(&out)],
            "cannot write a file without an extension",
        ),
    ] {
        let err = run_err(&args, &[needle]);
        assert!(
            !err.contains("missing.off"),
            "{args:?}: the output is checked first: {err}"
        );
    }
    let folder_json = out.join("folder.json");
    std::fs::create_dir(&folder_json).unwrap();
    run_err(
        &["convert", arg(&a), arg(&folder_json)],
        &["is a folder, not a file"],
    );
    std::fs::remove_dir(&folder_json).unwrap();
    // the demo's folder under a file: refused, nothing created
    run_err(
        &["demo", "--out", arg(&a_file.join("demo"))],
        &["is a file, not a folder"],
    );
    let demo = out.join("demo");
    run_ok(&["demo", "--out", arg(&demo)]);
    assert_eq!(
        names(&demo),
        [
            "pocket_block.asdr.json",
            "pocket_block.off",
            "pocket_block.png",
            "pocket_block.rebuilt.off",
            "pocket_block.sdr.json",
            "pocket_block.svg",
            "pocket_block_dual.png"
        ]
    );
}

#[test]
fn outputs_with_names_of_255_bytes_are_written() {
    let (dir, a, b) = inputs("long-names");
    let out = dir.join("out");
    std::fs::create_dir(&out).unwrap();
    let long = |ext: &str| out.join(format!("{}.{ext}", "n".repeat(254 - ext.len())));
    assert_eq!(long("off").file_name().unwrap().len(), 255);
    run_ok(&["convert", arg(&a), arg(&long("off"))]);
    run_ok(&[
        "morph",
        arg(&a),
        arg(&b),
        "-o",
        arg(&long("glb")),
        "--gif",
        arg(&long("gif")),
    ]);
    run_ok(&["render", arg(&a), "-o", arg(&long("svg"))]);
    let mut expected: Vec<String> = ["gif", "glb", "off", "svg"]
        .iter()
        .map(|e| long(e).file_name().unwrap().to_string_lossy().to_string())
        .collect();
    expected.sort();
    assert_eq!(names(&out), expected);
}

#[test]
fn every_output_extension_is_checked_before_any_work() {
    let (dir, a, b) = inputs("extensions");
    // a missing input shows that the output is refused before it is read
    let missing = dir.join("missing.off");
    let m = arg(&missing);
    let solids = ".off .obj .stl .ply .glb .json .asdr.json .sdr.json";
    for (args, lists) in [
        (vec!["convert", m, "x.txt"], solids),
        (vec!["transform", m, "-o", "x.txt"], solids),
        (vec!["rebuild", m, "-o", "x.wrl"], solids),
        (vec!["realize", m, "-o", "x.txt"], solids),
        (vec!["primitive", "box", "-o", "x.txt"], solids),
        (vec!["render", m, "-o", "x.jpg"], ".png .svg"),
        (
            vec!["dual", m, "-o", "x.txt"],
            ".sdr.json (SDR), .asdr.json (ASDR)",
        ),
        (vec!["morph", m, m, "-o", "x.txt"], ".glb (the merged mesh"),
        (vec!["morph", m, m, "-o", "x.glb", "--gif", "x.png"], ".gif"),
        (
            vec!["morph", m, m, "-o", "x.glb", "--sheet", "x.gif"],
            ".png",
        ),
        (
            vec!["convert", m, "noextension"],
            "a file without an extension",
        ),
    ] {
        let err = run_err(&args, &[lists, "cannot write"]);
        assert!(!err.contains("missing.off"), "{args:?}: {err}");
    }
    // the extension chooses: .asdr.json is the ASDR, .sdr.json the SDR
    let asdr = dir.join("c.asdr.json");
    run_ok(&["dual", arg(&a), "-o", arg(&asdr)]);
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&asdr).unwrap()).unwrap();
    assert_eq!(v["format"], "steinitz-asdr");
    let sdr = dir.join("c.sdr.json");
    run_err(
        &["dual", arg(&a), "--augmented", "-o", arg(&sdr)],
        &["names an SDR, but --augmented asks for the ASDR"],
    );
    assert!(!sdr.exists());
    let plain = dir.join("c.json");
    run_ok(&["dual", arg(&a), "--augmented", "-o", arg(&plain)]);
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&plain).unwrap()).unwrap();
    assert_eq!(v["format"], "steinitz-asdr");
    // upper case is the same extension
    let glb = dir.join("M.GLB");
    run_ok(&["morph", arg(&a), arg(&b), "-o", arg(&glb)]);
    assert_eq!(&std::fs::read(&glb).unwrap()[..4], b"glTF");
}

#[test]
fn numeric_options_are_range_checked_and_may_be_negative() {
    let (dir, a, b) = inputs("ranges");
    let png = dir.join("x.png");
    let (a, b, p) = (arg(&a), arg(&b), arg(&png));
    for (args, needle) in [
        (
            vec!["morph", a, b, "-o", "m.glb", "--frames", "1000000"],
            "must be a whole number from 2 to 500",
        ),
        (
            vec!["morph", a, b, "-o", "m.glb", "--frames", "1"],
            "from 2 to 500",
        ),
        (
            vec!["morph", a, b, "-o", "m.glb", "--frames", "-4"],
            "from 2 to 500",
        ),
        (
            vec!["render", a, "-o", p, "--elevation", "-91"],
            "must be a number of degrees from -90 to 90",
        ),
        (
            vec!["render", a, "-o", p, "--azimuth", "400"],
            "from -360 to 360",
        ),
        (
            vec!["render", a, "-o", p, "--size", "10x10"],
            "each side from 16 to 8192 pixels",
        ),
        (
            vec!["render", a, "-o", p, "--size", "-5x100"],
            "each side from 16 to 8192 pixels",
        ),
        (vec!["info", a, "--grid", "-1"], "must be greater than 0"),
        (
            vec!["primitive", "prism", "--sides", "2", "-o", "x.off"],
            "from 3 to 10000",
        ),
        (
            vec!["primitive", "prism", "--sides", "-8", "-o", "x.off"],
            "from 3 to 10000",
        ),
        (
            vec!["primitive", "prism", "--radius", "-1", "-o", "x.off"],
            "must be greater than 0",
        ),
        (
            vec!["realize", a, "--method", "simplex", "-o", "x.off"],
            "must be shapiro-tal or tutte-lift",
        ),
        (
            vec!["realize", "g.txt", "--graph", "-1", "-o", "x.off"],
            "must be a whole number from 1",
        ),
        (
            vec!["transform", a, "--rotate", "0,0,0,90", "-o", "x.off"],
            "the axis must not be 0,0,0",
        ),
        (
            vec!["transform", a, "--scale", "0", "-o", "x.off"],
            "must not be 0",
        ),
    ] {
        let err = run_err(&args, &[needle]);
        // clap's message: the option and the value it refused
        assert!(err.contains("invalid value"), "{args:?}: {err}");
    }
    assert!(!png.exists());
}

#[test]
fn negative_option_values_are_values_and_the_ranges_are_in_the_help() {
    let (dir, a, _) = inputs("negative");
    let png = dir.join("x.png");
    let (a, p) = (arg(&a), arg(&png));
    // negative values are values, not options
    run_ok(&[
        "render",
        a,
        "-o",
        p,
        "--elevation",
        "-90",
        "--azimuth",
        "-30",
    ]);
    assert!(png.exists());
    let boxed = dir.join("box.off");
    run_ok(&[
        "primitive",
        "box",
        "--min",
        "-1,-1,-1",
        "--max",
        "1,1,1",
        "-o",
        arg(&boxed),
    ]);
    let moved = dir.join("moved.json");
    run_ok(&[
        "transform",
        arg(&boxed),
        "--translate",
        "-1,0,0",
        "--scale",
        "-1/2",
        "-o",
        arg(&moved),
    ]);
    let o = run_ok(&["info", arg(&moved), "--json"]);
    let v: Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(v["volume"], "1");
    run_ok(&["info", a, "--grid", "1/1024"]);
    // a quarter turn either way is exact: no note about the angle
    for angle in ["-90", "90", "-270"] {
        let o = run_ok(&[
            "transform",
            arg(&boxed),
            "--rotate",
            &format!("0,0,1,{angle}"),
            "-o",
            arg(&moved),
        ]);
        assert!(!stderr(&o).contains("note"), "{angle}: {}", stderr(&o));
    }
    let o = run_ok(&[
        "transform",
        arg(&boxed),
        "--rotate",
        "0,0,1,-30",
        "-o",
        arg(&moved),
    ]);
    assert!(
        stderr(&o).contains("which turns by -30.0000"),
        "{}",
        stderr(&o)
    );
    // the ranges are in the help
    for (command, needle) in [
        ("morph", "2 to 500"),
        ("render", "-90 to 90"),
        ("render", "16 to 8192"),
        ("realize", "1 = the first"),
    ] {
        let o = run_ok(&[command, "--help"]);
        assert!(stdout(&o).contains(needle), "{command}: {}", stdout(&o));
    }
}

/// How often `needle` occurs in `text`.
fn count(text: &str, needle: &str) -> usize {
    text.matches(needle).count()
}

#[test]
fn errors_name_their_file_once() {
    let (dir, a, b) = inputs("messages");
    // three vertices: no polyhedron
    let flat = dir.join("flat.off");
    std::fs::write(&flat, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").unwrap();
    let err = run_err(
        &["realize", arg(&flat), "-o", arg(&dir.join("x.off"))],
        &["3 vertices"],
    );
    assert_eq!(count(&err, "flat.off"), 1, "{err}");
    let err = run_err(
        &["morph", arg(&flat), arg(&b), "-o", arg(&dir.join("x.glb"))],
        &["convex realization failed", "3 vertices"],
    );
    assert_eq!(count(&err, "flat.off"), 1, "{err}");
    // an error after a successful load names the input
    let err = run_err(
        &[
            "dual",
            arg(&a),
            "--origin",
            "1,0,0",
            "-o",
            arg(&dir.join("x.sdr.json")),
        ],
        &["lies on the plane of face"],
    );
    assert_eq!(count(&err, "cube.off"), 1, "{err}");
    assert!(
        err.starts_with(&format!("error: {}: ", a.display())),
        "{err}"
    );
}

/// The GLB's JSON chunk.
fn glb_json(bytes: &[u8]) -> Value {
    assert_eq!(&bytes[..4], b"glTF");
    let n = u32::from_le_bytes(bytes[12..16].try_into().unwrap()) as usize;
    assert_eq!(
        u32::from_le_bytes(bytes[8..12].try_into().unwrap()) as usize,
        bytes.len()
    );
    serde_json::from_slice(&bytes[20..20 + n]).unwrap()
}

#[test]
fn solids_at_extreme_scales_are_drawn_and_morphed() {
    let dir = steinitz_testkit::scratch("cli-outputs-scales");
    for s in ["1e-300", "1e300"] {
        let c = cube(&dir, &format!("cube_{s}.off"), s);
        for extra in [None, Some("--dual")] {
            let svg = dir.join(format!("cube_{s}_{}.svg", extra.is_some()));
            let mut args = vec!["render", arg(&c), "-o", arg(&svg)];
            args.extend(extra);
            run_ok(&args);
            let text = std::fs::read_to_string(&svg).unwrap();
            // three faces seen, the other three behind them
            assert_eq!(count(&text, "class=\"face\""), 3, "{s} {extra:?}");
            assert!(text.contains("hidden-edges"), "{s}");
        }
    }
    // the morph at 1e300: positions stored scaled into the f32 range, the factor recorded
    let a = cube(&dir, "big_cube.off", "1e300");
    let b = octahedron(&dir, "big_octahedron.off", "1e300");
    let glb = dir.join("big.glb");
    let gif = dir.join("big.gif");
    let o = run_ok(&[
        "morph",
        arg(&a),
        arg(&b),
        "-o",
        arg(&glb),
        "--gif",
        arg(&gif),
        "--frames",
        "3",
    ]);
    assert!(
        stdout(&o).contains("GLB positions are stored divided by 2^997"),
        "{}",
        stdout(&o)
    );
    let json = glb_json(&std::fs::read(&glb).unwrap());
    // (serde_json reads large exponents to within an ulp)
    let scale = json["nodes"][0]["extras"]["positionScale"]
        .as_f64()
        .unwrap();
    assert!((scale / 2f64.powi(997) - 1.0).abs() < 1e-15, "{scale:e}");
    let position = json["meshes"][0]["primitives"][0]["attributes"]["POSITION"]
        .as_u64()
        .unwrap() as usize;
    let max = json["accessors"][position]["max"].as_array().unwrap();
    let top = max.iter().map(|x| x.as_f64().unwrap()).fold(0.0, f64::max);
    // the cube's corner 1e300 stored as 1e300 / 2^997
    assert!((top * scale / 1e300 - 1.0).abs() < 1e-6, "{top}");
    assert_eq!(&std::fs::read(&gif).unwrap()[..3], b"GIF");
    let test = "solids_at_extreme_scales_are_drawn_and_morphed (its GLB check)";
    if let Some(reports) = glb_check::validate(test, &[&glb]) {
        let r = &reports[0];
        assert_eq!(r["errors"], 0, "{r:#}");
        assert_eq!(r["info"]["hasMorphTargets"], true, "{r:#}");
    }
    // at unit size nothing is scaled or recorded
    let (_, a, b) = inputs("scales-unit");
    let glb = dir.join("unit.glb");
    let o = run_ok(&["morph", arg(&a), arg(&b), "-o", arg(&glb)]);
    assert!(!stdout(&o).contains("divided by"));
    let json = glb_json(&std::fs::read(&glb).unwrap());
    assert!(json["nodes"][0].get("extras").is_none());
}

/// The cube `[0, n]³` with every face cut into `n × n` squares of two
/// triangles each, as an OFF file.
fn fine_box(dir: &Path, n: usize) -> PathBuf {
    let mut index = std::collections::HashMap::new();
    let mut points: Vec<[usize; 3]> = Vec::new();
    let mut vertex = |p: [usize; 3]| {
        *index.entry(p).or_insert_with(|| {
            points.push(p);
            points.len() - 1
        })
    };
    let mut triangles = Vec::new();
    for k in 0..3 {
        let (u, w) = ((k + 1) % 3, (k + 2) % 3);
        for side in [0, n] {
            for i in 0..n {
                for j in 0..n {
                    let at = |a: usize, b: usize| {
                        let mut p = [0; 3];
                        p[k] = side;
                        p[u] = a;
                        p[w] = b;
                        p
                    };
                    let mut q = [
                        vertex(at(i, j)),
                        vertex(at(i + 1, j)),
                        vertex(at(i + 1, j + 1)),
                        vertex(at(i, j + 1)),
                    ];
                    if side == 0 {
                        q.reverse();
                    }
                    triangles.push([q[0], q[1], q[2]]);
                    triangles.push([q[0], q[2], q[3]]);
                }
            }
        }
    }
    let mut text = format!("OFF\n{} {} 0\n", points.len(), triangles.len());
    for p in &points {
        text += &format!("{} {} {}\n", p[0], p[1], p[2]);
    }
    for t in &triangles {
        text += &format!("3 {} {} {}\n", t[0], t[1], t[2]);
    }
    let path = dir.join("fine_box.off");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn realize_takes_the_merged_faces_of_a_finely_triangulated_box() {
    let dir = steinitz_testkit::scratch("cli-outputs-fine-box");
    let input = fine_box(&dir, 42);
    let out = dir.join("box.json");
    let start = std::time::Instant::now();
    let o = run_ok(&["realize", arg(&input), "-o", arg(&out), "--json"]);
    assert!(start.elapsed().as_secs() < 60, "{:?}", start.elapsed());
    let v: Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(v["certified"], true);
    assert_eq!(v["vertices"], 8);
    assert_eq!(
        v["graph"],
        serde_json::json!({
            "source": "merged solid",
            "vertices": 8,
            "faces": 6,
            "file_vertices": 10586,
            "file_faces": 21168
        })
    );
    // Tutte lifting keeps the six faces: the cube's own graph, 8 vertices and 12 edges
    let cube = dir.join("cube.off");
    let o = run_ok(&[
        "realize",
        arg(&input),
        "--method",
        "tutte-lift",
        "-o",
        arg(&cube),
    ]);
    assert!(
        stdout(&o).contains("graph: the merged solid's 6 faces over 8 vertices"),
        "{}",
        stdout(&o)
    );
    let o = run_ok(&["info", arg(&cube), "--json"]);
    let info: Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(
        (&info["vertices"], &info["edges"], &info["faces"]),
        (
            &serde_json::json!(8),
            &serde_json::json!(12),
            &serde_json::json!(6)
        )
    );
    // a file whose faces are already the solid's is realized as it is
    let (_, plain, _) = inputs("fine-box-plain");
    let o = run_ok(&[
        "realize",
        arg(&plain),
        "-o",
        arg(&dir.join("p.off")),
        "--json",
    ]);
    let v: Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    assert_eq!(v["graph"]["source"], "file faces");
}
