//! `steinitz csg` on `.csg.json` trees and `steinitz hull`: the report, an
//! empty result, and named errors.

mod common;

use common::{arg, code, run, run_ok, stderr, stdout};
use serde_json::Value;

fn json(o: &std::process::Output) -> Value {
    serde_json::from_str(&stdout(o)).unwrap_or_else(|e| panic!("{e}: {}", stdout(o)))
}

#[test]
fn a_hull_tree_reports_its_exact_volume() {
    let dir = steinitz_testkit::scratch("cli-csg-hull-tree");
    let tree = dir.join("t.csg.json");
    std::fs::write(
        &tree,
        r#"{"op": "hull", "children": [
            {"op": "cuboid", "size": [2, 2, 2], "center": true},
            {"op": "translate", "by": [0, 0, 3], "children": [{"op": "tetrahedron", "size": "1/2"}]}
        ]}"#,
    )
    .unwrap();
    let out = dir.join("t.off");
    let o = run_ok(&["csg", arg(&tree), "-o", arg(&out), "--json"]);
    let v = json(&o);
    // the box [-1, 1]³ and the apexes (±1/2, ±1/2, 3 ± 1/2): a box under a frustum-like cap
    assert_eq!(v["shells"], 1);
    assert_eq!(v["genus"], serde_json::json!([0]));
    assert_eq!(v["valid"], true);
    assert!(v["warnings"].as_array().unwrap().is_empty());
    let info = json(&run_ok(&["info", arg(&out), "--json"]));
    assert_eq!(info["volume"], v["volume"]);
    assert_eq!(info["vertices"], v["vertices"]);
}

#[test]
fn hull_of_files_and_flat_input() {
    let data = steinitz_testkit::require_data!("hull_of_files_and_flat_input");
    let dir = steinitz_testkit::scratch("cli-hull-files");
    let out = dir.join("h.json");
    let lshape = data.join("openscad/lshape.off");
    let o = run_ok(&["hull", arg(&lshape), "-o", arg(&out), "--json"]);
    let v = json(&o);
    // the hull of the L-shaped prism cuts off its inner corner: 10 vertices, 7 faces
    assert_eq!(v["vertices"], 10, "{v}");
    assert_eq!(v["faces"], 7, "{v}");
    let two = run_ok(&[
        "hull",
        arg(&lshape),
        arg(&data.join("convex/cube.off")),
        "-o",
        arg(&out),
    ]);
    assert!(stdout(&two).contains("shells 1"));
}

#[test]
fn an_empty_result_writes_nothing_and_exits_1() {
    let dir = steinitz_testkit::scratch("cli-csg-empty");
    let tree = dir.join("e.csg.json");
    std::fs::write(&tree, r#"{"op": "union", "children": []}"#).unwrap();
    let out = dir.join("e.off");
    let o = run(&["csg", arg(&tree), "-o", arg(&out), "--json"]);
    assert_eq!(code(&o), 1, "{}", stderr(&o));
    assert_eq!(json(&o)["empty"], true);
    assert!(!out.exists());
}

#[test]
fn bad_trees_are_named() {
    let dir = steinitz_testkit::scratch("cli-csg-bad");
    let out = dir.join("x.off");
    for (text, says) in [
        (r#"{"op": "cube", "size": 1}"#, "unknown variant `cube`"),
        (
            r#"{"op": "union", "children": [{"op": "prism", "sides": 2, "r": 1, "h": 1}]}"#,
            "union > 1: prism: ",
        ),
        (
            r#"{"op": "union", "children": [{"op": "file", "path": "missing.off"}]}"#,
            "missing.off",
        ),
        (
            r#"{"op": "scale", "by": 0, "children": [{"op": "cuboid", "size": [1, 1, 1]}]}"#,
            "scale: the map is singular",
        ),
        (
            r#"{"op": "cuboid", "size": [1, 1, 0.5]}"#,
            "$: expected an exact number",
        ),
        (
            r#"{"op": "union", "children": [{"op": "cuboid", "size": [1, 1]}]}"#,
            "$.children[0]: ",
        ),
        (r#"{"op": "union", "children": [}"#, "line 1, column 30"),
    ] {
        let tree = dir.join("bad.csg.json");
        std::fs::write(&tree, text).unwrap();
        let o = run(&["csg", arg(&tree), "-o", arg(&out)]);
        assert_eq!(code(&o), 2, "{text}: {}", stderr(&o));
        let e = stderr(&o);
        assert!(
            e.contains("bad.csg.json") && e.contains(says),
            "{text}: {e}"
        );
        assert!(!out.exists());
    }
}

/// A `.scad` source and its includes are read under the input size limit
/// like every other input, and must be UTF-8.
#[test]
fn scad_sources_are_bounded_and_utf8() {
    let dir = steinitz_testkit::scratch("cli-csg-scad-bounded");
    let big = dir.join("big.scad");
    std::fs::write(&big, format!("cube(1);\n{}", "// padding\n".repeat(2000))).unwrap();
    let out = dir.join("big.off");
    let o = std::process::Command::new(env!("CARGO_BIN_EXE_steinitz"))
        .args(["csg", arg(&big), "-o", arg(&out)])
        .env("STEINITZ_MAX_INPUT_BYTES", "4096")
        .output()
        .unwrap();
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(
        stderr(&o).contains("larger than the input limit of 4096 bytes"),
        "{}",
        stderr(&o)
    );
    assert!(!out.exists());
    let main = dir.join("main.scad");
    std::fs::write(&main, "include <latin1.scad>\ncube(1);\n").unwrap();
    std::fs::write(dir.join("latin1.scad"), b"// caf\xe9\ncube(2);\n").unwrap();
    let o = run(&["csg", arg(&main), "-o", arg(&out)]);
    assert_eq!(code(&o), 2, "{}", stderr(&o));
    assert!(stderr(&o).contains("not UTF-8 text"), "{}", stderr(&o));
    let _ = std::fs::remove_dir_all(&dir);
}
