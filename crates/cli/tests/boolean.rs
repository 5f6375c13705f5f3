//! `steinitz boolean` end to end: results, the JSON report, empty results,
//! non-manifold results and bad arguments.

mod common;

use common::{arg, run};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Output;

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).to_string()
}

fn scratch(name: &str) -> PathBuf {
    steinitz_testkit::scratch(&format!("cli-boolean-{name}"))
}

/// Writes the box between `min` and `max` as an exact JSON solid.
fn make_box(dir: &Path, name: &str, min: &str, max: &str) -> PathBuf {
    let p = dir.join(format!("{name}.json"));
    let o = run(&[
        "primitive",
        "box",
        "--min",
        min,
        "--max",
        max,
        "-o",
        arg(&p),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    p
}

fn json_of(o: &Output) -> Value {
    serde_json::from_str(text(&o.stdout).trim())
        .unwrap_or_else(|e| panic!("not JSON ({e}): {}{}", text(&o.stdout), text(&o.stderr)))
}

#[test]
fn union_intersection_difference_with_json_reports() {
    let dir = scratch("ops");
    let a = make_box(&dir, "a", "0,0,0", "2,2,2");
    let b = make_box(&dir, "b", "1,1,1", "3,3,3");
    let c = make_box(&dir, "c", "1/2,1/2,-1", "3/2,3/2,1/2");
    for (op, volume, out) in [
        ("union", "15", "u.off"),
        ("intersection", "1", "i.json"),
        ("difference", "7", "d.obj"),
    ] {
        let path = dir.join(out);
        let o = run(&["boolean", op, arg(&a), arg(&b), "-o", arg(&path), "--json"]);
        assert!(o.status.success(), "{op}: {}", text(&o.stderr));
        let v = json_of(&o);
        assert_eq!(v["volume"], volume, "{op}");
        assert_eq!(v["valid"], true);
        assert_eq!(v["shells"], 1);
        assert_eq!(v["genus"], serde_json::json!([0]));
        assert!(v["seconds"].as_f64().unwrap() >= 0.0);
        assert!(v["warnings"].as_array().unwrap().is_empty());
        assert!(v["vertices"].as_u64().unwrap() >= 8);
        assert!(v["faces"].as_u64().unwrap() >= 6);
        assert!(path.is_file(), "{op} wrote {out}");
        // the file reads back as the same volume
        let info = run(&["info", arg(&path), "--json"]);
        assert_eq!(json_of(&info)["volume"], volume);
    }
    // three operands in one pass: the first minus the others
    let path = dir.join("d3.json");
    let o = run(&[
        "boolean",
        "difference",
        arg(&a),
        arg(&b),
        arg(&c),
        "-o",
        arg(&path),
        "--json",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(json_of(&o)["volume"], "13/2");
    // the text report
    let o = run(&[
        "boolean",
        "union",
        arg(&a),
        arg(&b),
        "-o",
        arg(&dir.join("t.off")),
    ]);
    assert!(o.status.success());
    assert!(text(&o.stdout).contains("volume 15"), "{}", text(&o.stdout));
}

#[test]
fn an_empty_result_writes_nothing_and_exits_1() {
    let dir = scratch("empty");
    let a = make_box(&dir, "a", "0,0,0", "1,1,1");
    let b = make_box(&dir, "b", "2,0,0", "3,1,1");
    let out = dir.join("none.off");
    let o = run(&[
        "boolean",
        "intersection",
        arg(&a),
        arg(&b),
        "-o",
        arg(&out),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(1));
    let v = json_of(&o);
    assert_eq!(v["empty"], true);
    assert_eq!(v["volume"], "0");
    assert!(!v["warnings"].as_array().unwrap().is_empty());
    assert!(!out.exists());
    let o = run(&["boolean", "difference", arg(&a), arg(&a), "-o", arg(&out)]);
    assert_eq!(o.status.code(), Some(1));
    assert!(text(&o.stderr).contains("empty"), "{}", text(&o.stderr));
    assert!(!out.exists());
}

#[test]
fn touching_results_are_split_and_bad_arguments_are_clear_errors() {
    let dir = scratch("errors");
    let a = make_box(&dir, "a", "0,0,0", "1,1,1");
    let e = make_box(&dir, "e", "1,1,0", "2,2,1");
    let out = dir.join("x.off");
    // two boxes sharing only an edge: the edge is split, each box its own shell
    let o = run(&[
        "boolean",
        "union",
        arg(&a),
        arg(&e),
        "-o",
        arg(&out),
        "--json",
    ]);
    assert_eq!(o.status.code(), Some(0), "{}", text(&o.stderr));
    let v = json_of(&o);
    assert_eq!(v["split_edges"], 1);
    assert_eq!(v["shells"], 2);
    assert_eq!(v["volume"], "2");
    assert!(out.exists());
    std::fs::remove_file(&out).unwrap();
    // one operand, an unknown operation, an output it cannot write, a missing file
    let o = run(&["boolean", "union", arg(&a), "-o", arg(&out)]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["boolean", "xor", arg(&a), arg(&e), "-o", arg(&out)]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&[
        "boolean",
        "union",
        arg(&a),
        arg(&e),
        "-o",
        arg(&dir.join("x.txt")),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains(".txt"), "{}", text(&o.stderr));
    let missing = dir.join("missing.off");
    let o = run(&["boolean", "union", arg(&a), arg(&missing), "-o", arg(&out)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("missing.off"),
        "{}",
        text(&o.stderr)
    );
}

#[test]
fn shared_solids() {
    let d = steinitz_testkit::data_path().join("openscad");
    if !d.is_dir() {
        steinitz_testkit::skip("shared_solids", "../shared/data");
        return;
    }
    let dir = scratch("shared");
    let out = dir.join("frame_minus_steps.off");
    let o = run(&[
        "boolean",
        "difference",
        arg(&d.join("genus1_frame.off")),
        arg(&d.join("fig5_steps.off")),
        "-o",
        arg(&out),
        "--json",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v = json_of(&o);
    assert_eq!(v["volume"], "8720");
    assert_eq!(v["valid"], true);
}
