//! Malformed SDR and ASDR files: each class of defect is refused with exit status 2, the file named once, and the
//! JSON path, face or arc that is wrong named in the message.

mod common;

use common::{arg, run};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).to_string()
}

/// The SDR and ASDR of the unit cube (written by `steinitz dual`, so the test follows the writer's numbering).
fn cube(dir: &Path) -> (Value, Value) {
    let off = dir.join("cube.off");
    std::fs::write(
        &off,
        "OFF\n8 6 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n\
         4 0 3 2 1\n4 4 5 6 7\n4 0 1 5 4\n4 1 2 6 5\n4 2 3 7 6\n4 3 0 4 7\n",
    )
    .unwrap();
    let mut out = Vec::new();
    for kind in ["sdr", "asdr"] {
        let p = dir.join(format!("cube.{kind}.json"));
        let o = run(&["dual", arg(&off), "-o", arg(&p), "--origin", "1/2,1/3,1/4"]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        out.push(serde_json::from_slice(&std::fs::read(&p).unwrap()).unwrap());
    }
    let asdr = out.pop().unwrap();
    (out.pop().unwrap(), asdr)
}

/// Writes `doc` to `name` in `dir`, runs `rebuild` on it and checks the refusal: exit 2, the file named once, no
/// panic, and every one of `named` in the message, which is returned.
fn refused(dir: &Path, name: &str, doc: &Value, named: &[&str]) -> String {
    let path: PathBuf = dir.join(name);
    std::fs::write(&path, serde_json::to_string_pretty(doc).unwrap()).unwrap();
    let o = run(&["rebuild", arg(&path), "-o", arg(&dir.join("out.json"))]);
    let err = text(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{name}: {err}");
    assert_eq!(
        err.matches(name).count(),
        1,
        "{name}: the file is named once: {err}"
    );
    assert!(!err.contains("panicked"), "{name}: {err}");
    for n in named {
        assert!(err.contains(n), "{name}: {n:?} is not named in {err}");
    }
    assert!(!dir.join("out.json").exists());
    err
}

fn arc_index(doc: &Value, faces: [u64; 2]) -> usize {
    doc["arcs"]
        .as_array()
        .unwrap()
        .iter()
        .position(|a| a["faces"] == json!(faces))
        .unwrap()
}

#[test]
fn wrong_counts_are_named() {
    let dir = steinitz_testkit::scratch("cli-sdr-errors-counts");
    let (sdr, asdr) = cube(&dir);
    // an ASDR arc listing an edge its vertex cycles do not have
    let mut a = asdr.clone();
    let e = a["arcs"][3]["edges"][0].clone();
    a["arcs"][3]["edges"].as_array_mut().unwrap().push(e);
    refused(
        &dir,
        "extra-edge.asdr.json",
        &a,
        &["arcs[3].edges", "2 edges"],
    );
    // an arc listing no edges, or counting none
    let mut a = asdr.clone();
    a["arcs"][2]["edges"] = json!([]);
    refused(&dir, "no-edges.asdr.json", &a, &["arcs[2].edges"]);
    let mut s = sdr.clone();
    s["arcs"][2]["edges"] = json!(0);
    refused(&dir, "zero-count.sdr.json", &s, &["arcs[2].edges"]);
    // an SDR counting two edges where the faces share one: the search names the pair
    let mut s = sdr.clone();
    s["arcs"][0]["edges"] = json!(2);
    let faces = s["arcs"][0]["faces"].clone();
    let (f, g) = (&faces[0], &faces[1]);
    refused(
        &dir,
        "two-edges.sdr.json",
        &s,
        &[
            "no solid has this SDR",
            &format!("faces {f} and {g} share 2 edges in the SDR"),
        ],
    );
    // the same pair of faces given two arcs
    let mut s = sdr.clone();
    let first = s["arcs"][1].clone();
    s["arcs"].as_array_mut().unwrap().push(first);
    refused(
        &dir,
        "two-arcs.sdr.json",
        &s,
        &["arcs[12].faces", "arcs[1]"],
    );
    let mut a = asdr;
    let first = a["arcs"][1].clone();
    a["arcs"].as_array_mut().unwrap().push(first);
    refused(
        &dir,
        "two-arcs.asdr.json",
        &a,
        &["arcs[12].faces", "arcs[1]"],
    );
}

#[test]
fn an_arc_to_a_missing_face_is_named() {
    let dir = steinitz_testkit::scratch("cli-sdr-errors-missing");
    let (mut sdr, mut asdr) = cube(&dir);
    sdr["arcs"][4]["faces"][1] = json!(6);
    refused(
        &dir,
        "missing.sdr.json",
        &sdr,
        &["arcs[4].faces[1]", "index 6"],
    );
    asdr["arcs"][4]["faces"][0] = json!(17);
    refused(
        &dir,
        "missing.asdr.json",
        &asdr,
        &["arcs[4].faces[0]", "index 17"],
    );
}

#[test]
fn an_arc_from_a_face_to_itself_is_named() {
    let dir = steinitz_testkit::scratch("cli-sdr-errors-self");
    let (mut sdr, mut asdr) = cube(&dir);
    sdr["arcs"][5]["faces"] = json!([2, 2]);
    refused(
        &dir,
        "self.sdr.json",
        &sdr,
        &["arcs[5].faces", "face 2 with itself"],
    );
    asdr["arcs"][5]["faces"] = json!([3, 3]);
    refused(
        &dir,
        "self.asdr.json",
        &asdr,
        &["arcs[5].faces", "face 3 with itself"],
    );
}

#[test]
fn a_dual_point_for_a_plane_through_the_origin_is_named() {
    let dir = steinitz_testkit::scratch("cli-sdr-errors-zero");
    let (sdr, asdr) = cube(&dir);
    for (kind, doc) in [("sdr", &sdr), ("asdr", &asdr)] {
        let mut d = doc.clone();
        d["faces"][1]["dual"] = json!(["0", "0", "0"]);
        d["faces"][1].as_object_mut().unwrap().remove("plane");
        refused(
            &dir,
            &format!("zero.{kind}.json"),
            &d,
            &["faces[1].dual", "no plane"],
        );
        // a plane through the origin, with a dual point it cannot have
        let mut d = doc.clone();
        d["faces"][2]["plane"] = json!([0, 1, 0, 0]);
        refused(
            &dir,
            &format!("through.{kind}.json"),
            &d,
            &["faces[2].plane", "through the frame's origin"],
        );
    }
}

#[test]
fn adjacent_faces_in_one_plane_are_named() {
    let dir = steinitz_testkit::scratch("cli-sdr-errors-duplicate");
    let (mut sdr, _) = cube(&dir);
    // face 3 given face 2's plane: they are adjacent, and equal dual points leave no edge between them
    let (f, g) = (2u64, 3u64);
    let i = arc_index(&sdr, [f, g]);
    sdr["faces"][g as usize] = sdr["faces"][f as usize].clone();
    refused(
        &dir,
        "duplicate.sdr.json",
        &sdr,
        &[&format!("arcs[{i}]"), "faces 2 and 3", "one plane"],
    );
}

#[test]
fn planes_that_meet_in_no_solid_are_named() {
    let dir = steinitz_testkit::scratch("cli-sdr-errors-no-solid");
    let (mut sdr, _) = cube(&dir);
    // one face tilted: planes in general position, consistent as a document, the SDR of no solid
    sdr["faces"][0]["dual"] = json!(["1/3", "1/7", "1/5"]);
    sdr["faces"][0].as_object_mut().unwrap().remove("plane");
    let err = refused(&dir, "no-solid.sdr.json", &sdr, &["no solid has this SDR"]);
    // the message names where the search fails: a face or the faces of an arc
    assert!(err.contains("face"), "{err}");
    for method in ["solver", "auto"] {
        let path = dir.join("no-solid.sdr.json");
        let o = run(&[
            "rebuild",
            arg(&path),
            "-o",
            arg(&dir.join("o.json")),
            "--method",
            method,
        ]);
        assert_eq!(o.status.code(), Some(2));
        assert!(
            text(&o.stderr).contains("no solid has this SDR"),
            "{}",
            text(&o.stderr)
        );
    }
}

#[test]
fn a_face_on_fewer_than_three_edges_is_named() {
    let dir = steinitz_testkit::scratch("cli-sdr-errors-degree");
    let (mut sdr, _) = cube(&dir);
    // face 0 keeps two of its four arcs
    let mut kept = 0;
    sdr["arcs"].as_array_mut().unwrap().retain(|a| {
        let on_0 = a["faces"][0] == json!(0) || a["faces"][1] == json!(0);
        kept += usize::from(on_0);
        !on_0 || kept <= 2
    });
    refused(
        &dir,
        "degree.sdr.json",
        &sdr,
        &["faces[0]", "2 edges", "at least 3"],
    );
}
