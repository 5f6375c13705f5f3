//! `steinitz decompose`: the tree, the JSON object and the picture of a solid's splicing into convex parts, from a
//! mesh, an SDR and an ASDR; bad inputs refused with exit 2; and the `graph` commands on SDR and ASDR files.

mod common;

use common::{arg, run};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).to_string()
}

fn solid(data: &Path, name: &str) -> PathBuf {
    data.join(format!("openscad/{name}.off"))
}

/// The SDR and ASDR files of a shared solid, written by `steinitz dual` into `dir`.
fn duals(data: &Path, dir: &Path, name: &str) -> (PathBuf, PathBuf) {
    let sdr = dir.join(format!("{name}.sdr.json"));
    let asdr = dir.join(format!("{name}.asdr.json"));
    let src = solid(data, name);
    for out in [&sdr, &asdr] {
        let o = run(&["dual", arg(&src), "-o", arg(out)]);
        assert!(o.status.success(), "{}", text(&o.stderr));
    }
    (sdr, asdr)
}

fn json_of(file: &Path) -> Value {
    let o = run(&["decompose", arg(file), "--json"]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    assert_eq!(text(&o.stdout).lines().count(), 1, "one JSON object");
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn the_tree_names_kinds_faces_pairs_and_articulation_faces() {
    let data =
        steinitz_testkit::require_data!("the_tree_names_kinds_faces_pairs_and_articulation_faces");
    let o = run(&["decompose", arg(&solid(&data, "fig9_notch"))]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let out = text(&o.stdout);
    assert!(out.contains("3 parts (2 R, 1 P)"), "{out}");
    assert!(out.contains("separation pairs: {1, 5}"), "{out}");
    assert!(out.contains("P part 0: faces 1 5; 2 edges"), "{out}");
    // the R parts hang under the P part they are glued to, one level deeper
    let r = out.lines().find(|l| l.contains("R part 1")).unwrap();
    let p = out.lines().find(|l| l.contains("P part 0")).unwrap();
    let indent = |l: &str| l.len() - l.trim_start().len();
    assert_eq!(indent(r), indent(p) + 2, "{out}");

    let o = run(&["decompose", arg(&solid(&data, "hole_in_face"))]);
    let out = text(&o.stdout);
    assert!(out.contains("articulation faces: 1;"), "{out}");
    assert!(
        out.contains("block 1, at articulation face 1 of block 0"),
        "{out}"
    );

    let o = run(&["decompose", arg(&solid(&data, "genus1_frame"))]);
    let out = text(&o.stdout);
    assert!(o.status.success());
    assert_eq!(out.matches("NOT PLANAR").count(), 2, "{out}");
    assert!(out.contains("not planar: part 0, 1"), "{out}");

    let o = run(&["decompose", arg(&solid(&data, "cavity_box"))]);
    let out = text(&o.stdout);
    assert!(
        out.contains("2 shells") && out.contains("shell 1: 6 faces"),
        "{out}"
    );
}

#[test]
fn json_from_mesh_sdr_and_asdr_agree() {
    let data = steinitz_testkit::require_data!("json_from_mesh_sdr_and_asdr_agree");
    let dir = steinitz_testkit::scratch("cli-decompose-json");
    for name in ["fig9_notch", "hole_in_face", "genus2_plate", "cavity_box"] {
        let (sdr, asdr) = duals(&data, &dir, name);
        let mesh = json_of(&solid(&data, name));
        let from_sdr = json_of(&sdr);
        let from_asdr = json_of(&asdr);
        assert_eq!(from_sdr["input"], "SDR JSON");
        assert_eq!(from_asdr["input"], "ASDR JSON");
        let parts = mesh["parts"].as_array().unwrap();
        let edges: usize = parts
            .iter()
            .map(|p| p["real_arcs"].as_array().unwrap().len())
            .sum();
        assert_eq!(edges, mesh["arcs"].as_u64().unwrap() as usize, "{name}");
        for p in parts {
            for key in [
                "kind",
                "faces",
                "virtual_arcs",
                "children",
                "triconnected",
                "planar",
            ] {
                assert!(p.get(key).is_some(), "{name}: {key} in {p}");
            }
            // the mesh's solid numbers its edges; an SDR has none to give
            assert!(p["real_arcs"]
                .as_array()
                .unwrap()
                .iter()
                .all(|a| a["edge"].is_u64()));
        }
        let faces = |v: &Value| -> Vec<Value> {
            v["parts"]
                .as_array()
                .unwrap()
                .iter()
                .map(|p| p["faces"].clone())
                .collect()
        };
        assert_eq!(faces(&mesh), faces(&from_sdr), "{name}");
        assert_eq!(faces(&mesh), faces(&from_asdr), "{name}");
        assert_eq!(mesh["separation_pairs"], from_sdr["separation_pairs"]);
        assert_eq!(mesh["articulation_faces"], from_asdr["articulation_faces"]);
        for p in from_sdr["parts"].as_array().unwrap() {
            assert!(p["real_arcs"]
                .as_array()
                .unwrap()
                .iter()
                .all(|a| a.get("edge").is_none()));
        }
        for p in from_asdr["parts"].as_array().unwrap() {
            assert!(p["real_arcs"]
                .as_array()
                .unwrap()
                .iter()
                .all(|a| a["edge"].is_u64()));
        }
    }
    let notch = json_of(&solid(&data, "fig9_notch"));
    assert_eq!(notch["separation_pairs"], serde_json::json!([[1, 5]]));
    assert_eq!(notch["parts"][0]["kind"], "P");
    assert_eq!(notch["parts"][1]["parent"], 0);
    assert_eq!(notch["parts"][0]["children"], serde_json::json!([1, 2]));
    let plate = json_of(&solid(&data, "genus2_plate"));
    assert_eq!(plate["non_planar_parts"].as_array().unwrap().len(), 3);
    let cube = json_of(&data.join("convex/cube.off"));
    assert_eq!(cube["parts"].as_array().unwrap().len(), 1);
    assert_eq!(cube["parts"][0]["kind"], "R");
    assert_eq!(
        cube["parts"][0]["faces"],
        serde_json::json!([0, 1, 2, 3, 4, 5])
    );
}

/// Width and height of a PNG from its header.
fn png_size(bytes: &[u8]) -> (u32, u32) {
    assert_eq!(&bytes[1..4], b"PNG");
    let be = |i: usize| u32::from_be_bytes([bytes[i], bytes[i + 1], bytes[i + 2], bytes[i + 3]]);
    (be(16), be(20))
}

#[test]
fn pictures_have_one_panel_per_part() {
    let data = steinitz_testkit::require_data!("pictures_have_one_panel_per_part");
    let dir = steinitz_testkit::scratch("cli-decompose-picture");
    let svg = dir.join("notch.svg");
    let o = run(&[
        "decompose",
        arg(&solid(&data, "fig9_notch")),
        "-o",
        arg(&svg),
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let doc = std::fs::read_to_string(&svg).unwrap();
    assert_eq!(doc.matches("class=\"panel-title\"").count(), 3);
    // one dashed path in each panel: every part is glued to another
    assert_eq!(doc.matches("class=\"virtual-arcs\"").count(), 3);
    assert!(doc.contains("stroke-dasharray"));
    let (sdr, _) = duals(&data, &dir, "genus1_frame");
    let png = dir.join("frame.png");
    let o = run(&["decompose", arg(&sdr), "-o", arg(&png)]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let (w, h) = png_size(&std::fs::read(&png).unwrap());
    assert!(w > h && h >= 320, "two panels side by side: {w}x{h}");
    // a picture name the command cannot write is refused before any work
    let bad = dir.join("notch.txt");
    let o = run(&[
        "decompose",
        arg(&solid(&data, "fig9_notch")),
        "-o",
        arg(&bad),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(text(&o.stderr).contains(".png .svg"), "{}", text(&o.stderr));
    assert!(o.stdout.is_empty() && !bad.exists());
}

#[test]
fn bad_inputs_are_refused_with_exit_2() {
    let data = steinitz_testkit::require_data!("bad_inputs_are_refused_with_exit_2");
    let dir = steinitz_testkit::scratch("cli-decompose-bad");
    let missing = dir.join("missing.off");
    let o = run(&["decompose", arg(&missing)]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert_eq!(err.matches("missing.off").count(), 1, "{err}");
    let graph = data.join("graphs/polyhedral_n05.txt");
    let o = run(&["decompose", arg(&graph)]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert!(
        err.contains("holds a graph, not a solid") && err.contains("graph spqr"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    let broken = dir.join("broken.sdr.json");
    std::fs::write(&broken, "{\"format\": \"steinitz-sdr\", \"origin\": 3}").unwrap();
    let o = run(&["decompose", arg(&broken)]);
    assert_eq!(o.status.code(), Some(2));
    let err = text(&o.stderr);
    assert_eq!(err.matches("broken.sdr.json").count(), 1, "{err}");
    assert!(!err.contains("panicked"), "{err}");
}

#[test]
fn graph_commands_read_the_face_graph_of_sdr_and_asdr_files() {
    let data =
        steinitz_testkit::require_data!("graph_commands_read_the_face_graph_of_sdr_and_asdr_files");
    let dir = steinitz_testkit::scratch("cli-decompose-graph");
    let (sdr, asdr) = duals(&data, &dir, "fig9_notch");
    for file in [&sdr, &asdr] {
        let o = run(&["graph", "spqr", arg(file)]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(v["line"], 1);
        assert_eq!(v["separation_pairs"], serde_json::json!([[1, 5]]));
        assert_eq!(v["articulation_points"], serde_json::json!([]));
        let o = run(&["graph", "info", arg(file), "--json"]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        // 10 faces, 24 edges: the face graph keeps one arc per edge
        assert!(
            v.to_string().contains("10") && v.to_string().contains("24"),
            "{v}"
        );
        let o = run(&["graph", "embed", arg(file)]);
        assert!(o.status.success(), "{}", text(&o.stderr));
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(v["planar"], true);
        assert_eq!(v["rotation"].as_array().unwrap().len(), 10);
    }
    // the cavity's face graph comes apart into its two shells
    let (cavity, _) = duals(&data, &dir, "cavity_box");
    let o = run(&["graph", "spqr", arg(&cavity)]);
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["blocks"].as_array().unwrap().len(), 2);
    // a native solid file is not a graph
    let native = dir.join("notch.json");
    let o = run(&["convert", arg(&solid(&data, "fig9_notch")), arg(&native)]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let o = run(&["graph", "info", arg(&native)]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("not a graph"),
        "{}",
        text(&o.stderr)
    );
    // graph files are read as before
    let o = run(&[
        "graph",
        "spqr",
        arg(&data.join("graphs/polyhedral_n05.txt")),
    ]);
    assert!(o.status.success());
    assert_eq!(text(&o.stdout).lines().count(), 2);
}
