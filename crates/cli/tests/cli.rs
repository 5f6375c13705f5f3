//! The `steinitz` command end to end: reports, round trips, and clear errors on bad input.

mod common;

use common::{arg, run, run_ok, stderr, stdout};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Output;

/// The file `rel` of the shared data (a test using it starts with `require_data!`).
fn data(rel: &str) -> PathBuf {
    steinitz_testkit::data_path().join(rel)
}

/// A fresh scratch folder for one test.
fn scratch(name: &str) -> PathBuf {
    steinitz_testkit::scratch(&format!("cli-{name}"))
}

/// Runs the command and checks that it fails as an error (exit code 2)
/// whose message contains `needle`.
fn run_err(args: &[&str], needle: &str) -> Output {
    let o = run(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert!(
        err.contains(needle),
        "{args:?}: expected \"{needle}\" in {err}"
    );
    o
}

fn info_json(path: &Path) -> (Value, i32) {
    let o = run(&["info", arg(path), "--json"]);
    let v: Value = serde_json::from_str(stdout(&o).trim())
        .unwrap_or_else(|e| panic!("{e}: {}{}", stdout(&o), stderr(&o)));
    (v, o.status.code().unwrap())
}

#[test]
fn info_json_has_the_documented_keys() {
    steinitz_testkit::require_data!("info_json_has_the_documented_keys");
    let (v, code) = info_json(&data("convex/cube.off"));
    assert_eq!(code, 0);
    for k in [
        "vertices",
        "edges",
        "faces",
        "inner_loops",
        "shells",
        "genus",
        "volume",
        "closed",
        "valid",
    ] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert_eq!(
        (
            v["vertices"].as_u64(),
            v["edges"].as_u64(),
            v["faces"].as_u64()
        ),
        (Some(8), Some(12), Some(6))
    );
    assert_eq!(v["volume"], "8");
    assert_eq!(v["genus"], serde_json::json!([0]));
    assert_eq!(v["valid"], true);
    let (v, _) = info_json(&data("openscad/cavity_box.off"));
    assert_eq!(v["shells"], 2);
    assert_eq!(v["volume"], "26000");
    let (v, _) = info_json(&data("openscad/genus2_plate.off"));
    assert_eq!(v["genus"], serde_json::json!([2]));
    let (v, _) = info_json(&data("openscad/hole_in_face.off"));
    assert_eq!(v["inner_loops"], 1);
    // irrational coordinates: snapped and planarized, and info says so
    let (v, _) = info_json(&data("convex/dodecahedron.off"));
    assert!(v["coordinates"]["snapped"].as_u64().unwrap() > 0);
    assert!(
        v["build"]["planarized"]["relative_displacement"]
            .as_f64()
            .unwrap()
            < 1e-7
    );
    assert_eq!(v["faces"], 12);
}

fn write(dir: &Path, name: &str, text: &str) -> PathBuf {
    let p = dir.join(name);
    std::fs::write(&p, text).unwrap();
    p
}

#[test]
fn bad_input_gets_a_clear_error_and_no_panic() {
    let dir = scratch("bad");
    let tetra_v = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
    let cases: Vec<(&str, String, &str)> = vec![
        ("truncated.off", format!("OFF\n4 4 0\n{tetra_v}3 0 2 1\n3 0 1 3\n"), "ends after"),
        ("counts.off", format!("OFF\n5 4 0\n{tetra_v}3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"), "truncated.off"),
        ("nan.off", "OFF\n4 4 0\n0 0 0\nnan 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n".into(), "not a finite number"),
        ("inf.obj", "v 0 0 0\nv inf 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n".into(), "not a finite number"),
        ("range.off", format!("OFF\n4 4 0\n{tetra_v}3 0 2 1\n3 0 1 7\n3 0 3 2\n3 1 2 3\n"), "out of range"),
        ("zero_area.off", "OFF\n5 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n2 0 0\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 1 4\n".into(), "zero area"),
        ("open.off", format!("OFF\n4 3 0\n{tetra_v}3 0 2 1\n3 0 1 3\n3 0 3 2\n"), "open surface"),
        (
            "nonmanifold.off",
            format!("OFF\n5 7 0\n{tetra_v}1 1 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 1 4\n3 1 2 4\n3 2 0 4\n"),
            "non-manifold edge",
        ),
        ("garbage.stl", "solid x\nfacet normal 0 0 1\n outer loop\n vertex 0 0\n".into(), "garbage.stl"),
        ("empty.ply", "".into(), "empty.ply"),
    ];
    for (name, text, needle) in &cases {
        let p = write(&dir, name, text);
        let needle = if *needle == "truncated.off" {
            name
        } else {
            needle
        };
        // a zero-area face is dissolved unless the load is strict
        let out = dir.join("out.off");
        let mut args = vec!["convert", arg(&p), arg(&out)];
        if *name == "zero_area.off" {
            args.push("--strict");
        }
        let o = run_err(&args, needle);
        let err = stderr(&o);
        assert!(err.starts_with("error: "), "{name}: {err}");
        assert!(err.contains(name), "{name}: {err}");
        assert!(!err.contains("panicked"), "{name}: {err}");
        assert!(
            !dir.join("out.off").exists(),
            "{name}: an output was written"
        );
    }
    // info reports an invalid solid as such
    let (v, code) = info_json(&dir.join("open.off"));
    assert_eq!(code, 1);
    assert_eq!(
        (v["valid"].as_bool(), v["closed"].as_bool()),
        (Some(false), Some(false))
    );
    let (v, _) = info_json(&dir.join("nonmanifold.off"));
    assert_eq!(
        (v["valid"].as_bool(), v["closed"].as_bool()),
        (Some(false), Some(true))
    );
}

#[test]
fn a_missing_file_is_named_with_the_reason_once_by_every_reader() {
    let dir = scratch("missing");
    let missing = dir.join("missing.off");
    let out = dir.join("out.obj");
    for args in [
        vec!["info", arg(&missing)],
        vec!["convert", arg(&missing), arg(&out)],
        vec!["graph", "info", arg(&missing)],
    ] {
        let err = stderr(&run_err(&args, "missing.off"));
        assert_eq!(err.matches("os error").count(), 1, "{args:?}: {err}");
        assert_eq!(err.matches("missing.off").count(), 1, "{args:?}: {err}");
    }
}

#[test]
fn bad_json_files_name_the_place_of_the_problem() {
    let dir = scratch("bad-json");
    let rebuilt = dir.join("r.off");
    // a bad ASDR names the JSON path
    let p = write(
        &dir,
        "bad.asdr.json",
        r#"{"format":"steinitz-asdr","version":1,"origin":["0","0","0"],"faces":[{"dual":["1","0"],"origin_inside":true}],"vertices":[],"arcs":[]}"#,
    );
    run_err(
        &["rebuild", arg(&p), "-o", arg(&rebuilt)],
        "faces[0].dual: expected 3 numbers",
    );
    // broken JSON: the line and column, said once
    let p = write(
        &dir,
        "broken.asdr.json",
        "{\"format\": \"steinitz-asdr\",\n  \"version\" 1}\n",
    );
    let o = run_err(
        &["rebuild", arg(&p), "-o", arg(&rebuilt)],
        "broken.asdr.json: line 2, column 13: expected `:`",
    );
    let err = stderr(&o);
    assert_eq!(err.matches("line").count(), 1, "{err}");
}

#[test]
fn rebuild_from_the_sdr_alone() {
    steinitz_testkit::require_data!("rebuild_from_the_sdr_alone");
    let dir = scratch("sdr-rebuild");
    let cube = data("convex/truncated_cube.off");
    let sdr = dir.join("t.sdr.json");
    let back = dir.join("t.off");
    run_ok(&["dual", arg(&cube), "-o", arg(&sdr)]);
    run_ok(&["rebuild", arg(&sdr), "-o", arg(&back)]);
    run_ok(&["equal", arg(&cube), arg(&back)]);
    // a face with a hole: its face graph is not polyhedral, the face subgraphs decide it
    let holed = data("openscad/hole_in_face.off");
    let holed_back = dir.join("h.off");
    run_ok(&["dual", arg(&holed), "-o", arg(&sdr)]);
    run_ok(&["rebuild", arg(&sdr), "-o", arg(&holed_back)]);
    run_ok(&["equal", arg(&holed), arg(&holed_back)]);
    // two faces sharing two edges: the thesis' method orders them along their line
    let notch = data("openscad/fig9_notch.off");
    let notch_back = dir.join("n.off");
    run_ok(&["dual", arg(&notch), "-o", arg(&sdr)]);
    run_ok(&[
        "rebuild",
        arg(&sdr),
        "-o",
        arg(&notch_back),
        "--method",
        "thesis",
    ]);
    run_ok(&["equal", arg(&notch), arg(&notch_back)]);
    // a second edge claimed between two faces that share one: beyond the thesis' method, refused with the reason
    // and nothing written
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&sdr).unwrap()).unwrap();
    let single = v["arcs"]
        .as_array_mut()
        .unwrap()
        .iter_mut()
        .find(|a| a["edges"] == 1)
        .unwrap();
    single["edges"] = Value::from(2);
    std::fs::write(&sdr, serde_json::to_string(&v).unwrap()).unwrap();
    let refused = dir.join("r.off");
    let o = run_err(
        &[
            "rebuild",
            arg(&sdr),
            "-o",
            arg(&refused),
            "--method",
            "thesis",
        ],
        "cannot decide",
    );
    assert!(stderr(&o).contains("--augmented"), "{}", stderr(&o));
    assert!(!refused.exists());
}

#[test]
fn dual_rebuild_equal_round_trip() {
    steinitz_testkit::require_data!("dual_rebuild_equal_round_trip");
    let dir = scratch("round");
    let src = data("openscad/hole_in_face.off");
    let asdr = dir.join("h.asdr.json");
    let sdr = dir.join("h.sdr.json");
    let back = dir.join("h.obj");
    run_ok(&["dual", arg(&src), "-o", arg(&asdr), "--augmented"]);
    run_ok(&["dual", arg(&src), "-o", arg(&sdr), "--origin", "20,20,10"]);
    let s: Value = serde_json::from_str(&std::fs::read_to_string(&sdr).unwrap()).unwrap();
    assert_eq!(s["origin"], serde_json::json!(["20", "20", "10"]));
    run_ok(&["rebuild", arg(&asdr), "-o", arg(&back)]);
    run_ok(&["equal", arg(&src), arg(&back)]);
    run_ok(&["equal", arg(&src), arg(&asdr)]);
    // an origin on a face plane is refused with the face named
    run_err(
        &["dual", arg(&src), "-o", arg(&sdr), "--origin", "0,5,5"],
        "lies on the plane of face",
    );
    // moved: not equal
    let moved = dir.join("moved.off");
    run_ok(&[
        "transform",
        arg(&src),
        "-o",
        arg(&moved),
        "--translate",
        "1/3,0,0",
    ]);
    let o = run(&["equal", arg(&src), arg(&moved)]);
    assert_eq!(o.status.code(), Some(1), "{}", stdout(&o));
}

#[test]
fn primitives_transform_and_pictures() {
    let dir = scratch("prim");
    let p = dir.join("prism.json");
    let prism = |height: &str, out: &Path| {
        run_ok(&[
            "primitive",
            "prism",
            "--sides",
            "6",
            "--radius",
            "2",
            "--height",
            height,
            "-o",
            arg(out),
        ]);
    };
    prism("3", &p);
    let (v, _) = info_json(&p);
    assert_eq!(
        (v["vertices"].as_u64(), v["faces"].as_u64()),
        (Some(12), Some(8))
    );
    let turned = dir.join("turned.json");
    run_ok(&[
        "transform",
        arg(&p),
        "-o",
        arg(&turned),
        "--quaternion",
        "1,2,3,4",
        "--translate",
        "1,2,3",
    ]);
    let (w, _) = info_json(&turned);
    assert_eq!(w["volume"], v["volume"]);
    let o = run_ok(&["congruent", arg(&p), arg(&turned)]);
    assert!(
        stdout(&o).contains("proper") && stdout(&o).contains("exactly rational"),
        "{}",
        stdout(&o)
    );
    let stretched = dir.join("stretched.json");
    prism("4", &stretched);
    assert_eq!(
        run(&["congruent", arg(&p), arg(&stretched)]).status.code(),
        Some(1)
    );
    let png = dir.join("p.png");
    run_ok(&[
        "render",
        arg(&turned),
        "-o",
        arg(&png),
        "--dual",
        "--labels",
    ]);
    assert_eq!(&std::fs::read(&png).unwrap()[..8], b"\x89PNG\r\n\x1a\n");
    let svg = dir.join("p.svg");
    run_ok(&["render", arg(&p), "-o", arg(&svg)]);
    assert!(
        std::fs::read_to_string(&svg).unwrap().starts_with("<svg")
            || std::fs::read_to_string(&svg).unwrap().contains("<svg")
    );
    let o = run(&["render", arg(&p), "-o", arg(&dir.join("p.bmp"))]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn graph_info_json_per_graph() {
    steinitz_testkit::require_data!("graph_info_json_per_graph");
    let o = run_ok(&[
        "graph",
        "info",
        arg(&data("graphs/polyhedral_n06.txt")),
        "--json",
    ]);
    let lines: Vec<Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 7);
    let mut codes = std::collections::HashSet::new();
    for v in &lines {
        for k in [
            "vertices",
            "edges",
            "planar",
            "biconnected",
            "triconnected",
            "polyhedral",
            "articulation_points",
            "biconnected_components",
            "separation_pairs",
            "canonical",
        ] {
            assert!(v.get(k).is_some(), "missing {k}");
        }
        assert_eq!(v["polyhedral"], true);
        // Whitney: one embedding and its mirror image
        assert_eq!(
            (&v["embedding_unique"], &v["embeddings"]),
            (&Value::Bool(true), &Value::from("2"))
        );
        codes.insert(v["canonical"].as_str().unwrap().to_string());
    }
    assert_eq!(codes.len(), 7);
    let o = run(&[
        "graph",
        "info",
        arg(&data("graphs/nonplanar_random.txt")),
        "--json",
    ]);
    let first: Value = serde_json::from_str(stdout(&o).lines().next().unwrap()).unwrap();
    assert_eq!(first["planar"], false);
    assert!(first["why_not_polyhedral"].is_string());
    // polyhedral graphs have no reason, others name what is in the way
    assert!(lines.iter().all(|v| v["why_not_polyhedral"].is_null()));
    let o = run(&[
        "graph",
        "info",
        arg(&data("graphs/planar_not3conn_random.txt")),
    ]);
    assert!(
        stdout(&o).contains("polyhedral              no: node"),
        "{}",
        stdout(&o)
    );
}

/// The graphs of a data file and what `steinitz graph COMMAND` prints for each.
fn graph_json(command: &str, rel: &str) -> (Vec<steinitz_graph::formats::GraphRecord>, Vec<Value>) {
    let file = data(rel);
    let graphs = steinitz_graph::formats::read_graphs(&file).unwrap();
    let o = run_ok(&["graph", command, arg(&file)]);
    let out: Vec<Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(out.len(), graphs.len(), "{rel}");
    (graphs, out)
}

/// A JSON array of node or arc ids.
fn ids(v: &Value) -> Vec<usize> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap() as usize)
        .collect()
}

#[test]
fn graph_embed_prints_embeddings_and_verified_certificates() {
    use steinitz_graph::canonical::map_canonical_code;
    use steinitz_graph::embedding::{dart, Embedding};
    use steinitz_graph::formats::parse_plantri_line;
    use steinitz_graph::planarity::{verify_kuratowski, Kuratowski, KuratowskiKind};
    steinitz_testkit::require_data!("graph_embed_prints_embeddings_and_verified_certificates");
    // polyhedral graphs: Whitney says the embedding is the file's up to mirror image
    let file = data("graphs/polyhedral_n07.txt");
    let o = run_ok(&["graph", "embed", "--plantri", arg(&file)]);
    let text = std::fs::read_to_string(&file).unwrap();
    let ours: Vec<String> = stdout(&o).lines().map(str::to_string).collect();
    assert_eq!(ours.len(), text.lines().count());
    for (given, line) in text.lines().zip(&ours) {
        let (_, a) = parse_plantri_line(given).unwrap();
        let (_, b) = parse_plantri_line(line).unwrap();
        assert_eq!(
            map_canonical_code(&a, true),
            map_canonical_code(&b, true),
            "{given} vs {line}"
        );
    }
    // planar graphs that are not 3-connected: the rotations form a plane embedding
    let (graphs, out) = graph_json("embed", "graphs/planar_not3conn_random.txt");
    for (r, v) in graphs.iter().zip(&out) {
        let g = &r.graph;
        assert_eq!(
            (v["line"].as_u64(), &v["planar"]),
            (Some(r.line as u64), &Value::Bool(true))
        );
        let rotation: Vec<Vec<usize>> = v["rotation_arcs"]
            .as_array()
            .unwrap()
            .iter()
            .enumerate()
            .map(|(node, arcs)| {
                ids(arcs)
                    .into_iter()
                    .map(|a| dart(a, usize::from(g.arc(a).ends[0] != node)))
                    .collect()
            })
            .collect();
        let e = Embedding::new(g, rotation).unwrap();
        assert!(e.is_planar(), "line {}", r.line);
        let faces = v["faces"].as_array().unwrap();
        assert_eq!(faces.len(), e.faces().len(), "line {}", r.line);
        let sides: usize = faces.iter().map(|f| f.as_array().unwrap().len()).sum();
        assert_eq!(sides, 2 * g.arc_count(), "line {}", r.line);
        // dual arc a joins the two faces along arc a, which both pass its ends
        let dual = v["dual_arcs"].as_array().unwrap();
        assert_eq!(dual.len(), g.arc_count(), "line {}", r.line);
        for (a, pair) in dual.iter().enumerate() {
            for f in ids(pair) {
                let cycle = ids(&faces[f]);
                assert!(
                    g.arc(a).ends.iter().all(|x| cycle.contains(x)),
                    "line {}: arc {a}",
                    r.line
                );
            }
        }
    }
    // the dual of a polyhedral graph is polyhedral again
    let (graphs, out) = graph_json("embed", "graphs/polyhedral_n07.txt");
    for (r, v) in graphs.iter().zip(&out) {
        let faces = v["faces"].as_array().unwrap().len();
        let dual = steinitz_graph::Graph::from_arcs(
            faces,
            v["dual_arcs"].as_array().unwrap().iter().map(|p| {
                let p = ids(p);
                (p[0], p[1])
            }),
        );
        assert_eq!(dual.arc_count(), r.graph.arc_count());
        assert!(steinitz_graph::is_polyhedral(&dual), "line {}", r.line);
    }
    // non-planar graphs: every certificate checks out against the graph
    let (graphs, out) = graph_json("embed", "graphs/nonplanar_random.txt");
    for (r, v) in graphs.iter().zip(&out) {
        assert_eq!(v["planar"], false);
        let k = Kuratowski {
            kind: match v["kuratowski"].as_str().unwrap() {
                "K5" => KuratowskiKind::K5,
                "K33" => KuratowskiKind::K33,
                other => panic!("{other}"),
            },
            arcs: ids(&v["arcs"]),
            branch_nodes: ids(&v["branch_nodes"]),
        };
        assert!(verify_kuratowski(&r.graph, &k), "line {}", r.line);
        let ends: Vec<[usize; 2]> = k.arcs.iter().map(|&a| r.graph.arc(a).ends).collect();
        assert_eq!(v["edges"], serde_json::json!(ends));
    }
    // plantri lines only for what plantri can say, and then nothing is printed
    let file = data("graphs/nonplanar_random.txt");
    let o = run_err(
        &["graph", "embed", "--plantri", arg(&file)],
        "nonplanar_random.txt:1: not planar (a K",
    );
    assert!(stdout(&o).is_empty());
}

#[test]
fn demo_runs_and_rebuilds_identically() {
    let dir = scratch("demo");
    let o = run_ok(&["demo", "--out", arg(&dir)]);
    assert!(stdout(&o).contains("identical to the original, exactly"));
    for f in [
        "pocket_block.off",
        "pocket_block.sdr.json",
        "pocket_block.asdr.json",
        "pocket_block.png",
        "pocket_block.svg",
        "pocket_block_dual.png",
    ] {
        assert!(dir.join(f).exists(), "{f}");
    }
}

#[test]
fn graph_spqr_prints_a_decomposition_that_rebuilds_the_graph() {
    use steinitz_graph::spqr::{is_triconnected, separation_pairs};
    steinitz_testkit::require_data!("graph_spqr_prints_a_decomposition_that_rebuilds_the_graph");
    let nx: Value = serde_json::from_str(
        &std::fs::read_to_string(data("graphs/planar_not3conn_random.json")).unwrap(),
    )
    .unwrap();
    for rel in [
        "graphs/planar_not3conn_random.txt",
        "graphs/polyhedral_n06.txt",
    ] {
        let (graphs, out) = graph_json("spqr", rel);
        for (r, v) in graphs.iter().zip(&out) {
            let g = &r.graph;
            let what = format!("{rel}:{}", r.line);
            let pairs: Vec<[usize; 2]> = separation_pairs(g).iter().map(|&(u, v)| [u, v]).collect();
            assert_eq!(v["separation_pairs"], serde_json::json!(pairs), "{what}");
            if rel.contains("not3conn") {
                let mut expected = nx["graphs"][r.line - 1]["articulation_point_list"].clone();
                expected.as_array_mut().unwrap().sort_by_key(Value::as_u64);
                assert_eq!(v["articulation_points"], expected, "{what}");
            }
            // every arc (no loops in these files) is real in exactly one skeleton
            let mut real_count = vec![0; g.arc_count()];
            for b in v["blocks"].as_array().unwrap() {
                let nodes = b["tree"]["nodes"].as_array().unwrap();
                let edges = b["tree"]["edges"].as_array().unwrap();
                assert_eq!(edges.len() + 1, nodes.len(), "{what}: a tree");
                let mut block_real = Vec::new();
                let mut halves = vec![Vec::new(); edges.len()];
                for (t, node) in nodes.iter().enumerate() {
                    let names: Vec<usize> = ids(&node["nodes"]);
                    let local = |x: &Value| {
                        let x = x.as_u64().unwrap() as usize;
                        names.iter().position(|&y| y == x).unwrap()
                    };
                    let mut skeleton = steinitz_graph::Graph::new(names.len());
                    for arc in node["arcs"].as_array().unwrap() {
                        let ends = arc["ends"].as_array().unwrap();
                        let (a, z) = (local(&ends[0]), local(&ends[1]));
                        skeleton.add_arc(a, z);
                        let poles = [names[a], names[z]];
                        if let Some(real) = arc["real"].as_u64() {
                            let real = real as usize;
                            let [x, y] = g.arc(real).ends;
                            assert!(poles == [x, y] || poles == [y, x], "{what}: arc {real}");
                            real_count[real] += 1;
                            block_real.push(real);
                        } else {
                            halves[arc["virtual"].as_u64().unwrap() as usize].push((t, poles));
                        }
                    }
                    let degrees: Vec<usize> =
                        (0..names.len()).map(|x| skeleton.degree(x)).collect();
                    match node["kind"].as_str().unwrap() {
                        "S" => assert!(
                            names.len() >= 3 && degrees.iter().all(|&d| d == 2),
                            "{what}"
                        ),
                        // a bond of 3 or more arcs, or a block that is a bridge or a bond
                        "P" => assert!(
                            names.len() == 2 && (skeleton.arc_count() >= 3 || nodes.len() == 1),
                            "{what}"
                        ),
                        "R" => assert!(is_triconnected(&skeleton), "{what}"),
                        other => panic!("{what}: kind {other}"),
                    }
                }
                // each tree edge: two virtual arcs on its poles, one in each of its nodes
                for (k, e) in edges.iter().enumerate() {
                    let tn: Vec<usize> = ids(&e["nodes"]);
                    let p: Vec<usize> = ids(&e["poles"]);
                    let mut seen: Vec<usize> = halves[k].iter().map(|h| h.0).collect();
                    seen.sort_unstable();
                    let mut want = tn.clone();
                    want.sort_unstable();
                    assert_eq!(seen, want, "{what}: tree edge {k}");
                    for (_, poles) in &halves[k] {
                        assert!(
                            poles[..] == p[..] || [poles[1], poles[0]][..] == p[..],
                            "{what}"
                        );
                    }
                }
                block_real.sort_unstable();
                let arcs: Vec<usize> = ids(&b["arcs"]);
                assert_eq!(block_real, arcs, "{what}: the block's arcs");
            }
            assert!(real_count.iter().all(|&c| c == 1), "{what}: {real_count:?}");
        }
    }
}

#[test]
fn graph_draw_writes_pictures_of_polyhedral_graphs_only() {
    steinitz_testkit::require_data!("graph_draw_writes_pictures_of_polyhedral_graphs_only");
    let dir = scratch("graph-draw");
    let file = data("graphs/polyhedral_n09.txt");
    let svg = dir.join("g.svg");
    run_ok(&[
        "graph",
        "draw",
        arg(&file),
        "--graph",
        "1580",
        "-o",
        arg(&svg),
    ]);
    let text = std::fs::read_to_string(&svg).unwrap();
    assert!(text.starts_with("<svg") && text.trim_end().ends_with("</svg>"));
    assert_eq!(text.matches("<circle").count(), 9, "one dot per node");
    assert!(
        text.contains("polyhedral_n09.txt:1580: 9 nodes, 20 arcs, 13 faces"),
        "{text}"
    );
    let png = dir.join("g.png");
    run_ok(&[
        "graph",
        "draw",
        arg(&file),
        "--graph",
        "7",
        "--size",
        "320x240",
        "-o",
        arg(&png),
    ]);
    let bytes = std::fs::read(&png).unwrap();
    assert_eq!(&bytes[..8], b"\x89PNG\r\n\x1a\n");
    let size = |at: usize| u32::from_be_bytes(bytes[at..at + 4].try_into().unwrap());
    assert_eq!((size(16), size(20)), (320, 240));
    // not polyhedral: the reason, and no picture
    let bad = dir.join("bad.png");
    let not3conn = data("graphs/planar_not3conn_random.txt");
    run_err(
        &[
            "graph",
            "draw",
            arg(&not3conn),
            "--graph",
            "2",
            "-o",
            arg(&bad),
        ],
        "planar_not3conn_random.txt:2: cannot draw it as a polyhedral graph: node",
    );
    assert!(!bad.exists());
}

#[test]
fn realize_turns_graph_files_into_certified_convex_polyhedra() {
    use std::collections::BTreeSet;
    steinitz_testkit::require_data!("realize_turns_graph_files_into_certified_convex_polyhedra");
    let dir = scratch("realize-graph");
    let edges_of_mesh = |path: &Path| -> BTreeSet<(usize, usize)> {
        let mesh = steinitz_io::read_mesh(path).unwrap();
        let mut set = BTreeSet::new();
        for f in &mesh.faces {
            for k in 0..f.len() {
                let (u, v) = (f[k] as usize, f[(k + 1) % f.len()] as usize);
                set.insert((u.min(v), u.max(v)));
            }
        }
        set
    };
    // a triangulation (Shapiro–Tal) and a polyhedral graph with larger faces
    // (Tutte lifting): certified, and the solid's edges are the graph's arcs
    for (file, index, method) in [
        ("graphs/triangulations_n11.txt", 5, "shapiro-tal"),
        ("graphs/polyhedral_n08.txt", 100, "tutte-lift"),
    ] {
        let input = data(file);
        let out = dir.join(format!("g{index}.off"));
        let o = run(&[
            "realize",
            arg(&input),
            "--graph",
            &index.to_string(),
            "-o",
            arg(&out),
            "--json",
        ]);
        assert!(o.status.success(), "{file}: {}", stderr(&o));
        let v: Value = serde_json::from_str(stdout(&o).trim()).unwrap();
        assert_eq!(
            (&v["certified"], v["method"].as_str()),
            (&Value::Bool(true), Some(method))
        );
        let g = &steinitz_graph::formats::read_graphs(&input).unwrap()[index - 1].graph;
        let arcs: BTreeSet<(usize, usize)> = g
            .arcs()
            .iter()
            .map(|a| (a.ends[0].min(a.ends[1]), a.ends[0].max(a.ends[1])))
            .collect();
        assert_eq!(edges_of_mesh(&out), arcs, "{file}");
    }
    // several graphs and no choice, a choice out of range, a graph that is not polyhedral
    let out = dir.join("never.off");
    for (file, extra, needle) in [
        (
            "graphs/polyhedral_n08.txt",
            None,
            "choose one with --graph N (1 to 257)",
        ),
        (
            "graphs/polyhedral_n08.txt",
            Some("258"),
            "holds 257 graph(s)",
        ),
        (
            "graphs/planar_not3conn_random.txt",
            Some("1"),
            "planar_not3conn_random.txt:1: graph is not polyhedral: node",
        ),
    ] {
        let input = data(file);
        let mut args = vec!["realize", arg(&input)];
        if let Some(k) = extra {
            args.extend(["--graph", k]);
        }
        args.extend(["-o", arg(&out)]);
        run_err(&args, needle);
        assert!(!out.exists());
    }
}

#[test]
fn realize_certifies_and_morph_writes_its_outputs() {
    steinitz_testkit::require_data!("realize_certifies_and_morph_writes_its_outputs");
    let dir = scratch("realize");
    let out = dir.join("ico.json");
    let ico = data("convex/icosahedron.off");
    let o = run_ok(&["realize", arg(&ico), "-o", arg(&out), "--json"]);
    let v: Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    for k in ["certified", "method", "vertices", "min_margin", "max_bits"] {
        assert!(v.get(k).is_some(), "missing {k}");
    }
    assert_eq!(v["certified"], true);
    assert_eq!(v["vertices"], 12);
    let (info, _) = info_json(&out);
    assert_eq!(
        (info["vertices"].as_u64(), info["faces"].as_u64()),
        (Some(12), Some(20))
    );
    // genus 1 cannot be realized: a clear error, nothing written
    let bad = dir.join("frame.off");
    let frame = data("openscad/genus1_frame.off");
    run_err(&["realize", arg(&frame), "-o", arg(&bad)], "genus 1");
    assert!(!bad.exists());
    let glb = dir.join("m.glb");
    let gif = dir.join("m.gif");
    let frames = dir.join("frames");
    let cube = data("convex/cube.off");
    let o = run_ok(&[
        "morph",
        arg(&cube),
        arg(&ico),
        "-o",
        arg(&glb),
        "--frames",
        "5",
        "--gif",
        arg(&gif),
        "--frames-dir",
        arg(&frames),
    ]);
    assert!(stdout(&o).contains("merged"), "{}", stdout(&o));
    assert_eq!(&std::fs::read(&glb).unwrap()[..4], b"glTF");
    assert_eq!(&std::fs::read(&gif).unwrap()[..3], b"GIF");
    assert_eq!(std::fs::read_dir(&frames).unwrap().count(), 5);
}
