//! `steinitz info` on meshes that are not valid solids: exit status 1, the
//! load's reason first, then what can be known of the mesh — counts and the
//! first examples of every kind of defect, in text and in `--json`.

mod common;

use common::{arg, run};
use serde_json::Value;
use std::path::{Path, PathBuf};

/// `info --json --strict` on `path` (strict: the meshes here that the
/// builder could repair are to be diagnosed as they are): the report,
/// checked to come with exit status 1.
fn broken_json(path: &Path) -> Value {
    let o = run(&["info", arg(path), "--json", "--strict"]);
    let out = String::from_utf8_lossy(&o.stdout);
    assert_eq!(
        o.status.code(),
        Some(1),
        "{out}{}",
        String::from_utf8_lossy(&o.stderr)
    );
    serde_json::from_str(out.trim()).unwrap_or_else(|e| panic!("{e}: {out}"))
}

/// `info --strict` on `path` as text, checked to come with exit status 1.
fn broken_text(path: &Path) -> String {
    let o = run(&["info", arg(path), "--strict"]);
    assert_eq!(o.status.code(), Some(1));
    assert!(
        o.stderr.is_empty(),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    String::from_utf8_lossy(&o.stdout).to_string()
}

/// Integer points and polygons over them.
type Mesh = (Vec<[i64; 3]>, Vec<Vec<usize>>);

/// The corners of the box `[lo, hi]³` and its six quads (outward).
fn box_at(lo: i64, hi: i64) -> Mesh {
    let points = (0..8)
        .map(|i: usize| [0, 1, 2].map(|k| if i >> k & 1 == 1 { hi } else { lo }))
        .collect();
    let faces = [
        [0, 2, 3, 1],
        [4, 5, 7, 6],
        [0, 1, 5, 4],
        [2, 6, 7, 3],
        [0, 4, 6, 2],
        [1, 3, 7, 5],
    ]
    .iter()
    .map(|q| q.to_vec())
    .collect();
    (points, faces)
}

/// Several meshes in one OFF file: `OFF`, counts, vertices from line 3,
/// then faces.
fn off(dir: &Path, name: &str, parts: &[Mesh]) -> PathBuf {
    let mut points = Vec::new();
    let mut faces = Vec::new();
    for (p, f) in parts {
        let base = points.len();
        points.extend(p.iter().copied());
        faces.extend(
            f.iter()
                .map(|q| q.iter().map(|v| v + base).collect::<Vec<_>>()),
        );
    }
    let mut text = format!("OFF\n{} {} 0\n", points.len(), faces.len());
    for p in &points {
        text += &format!("{} {} {}\n", p[0], p[1], p[2]);
    }
    for f in &faces {
        let f: Vec<String> = f.iter().map(ToString::to_string).collect();
        text += &format!("{} {}\n", f.len(), f.join(" "));
    }
    let path = dir.join(name);
    std::fs::write(&path, text).unwrap();
    path
}

fn scratch(name: &str) -> PathBuf {
    steinitz_testkit::scratch(&format!("cli-info-broken-{name}"))
}

fn count(v: &Value, key: &str) -> u64 {
    v[key]["count"]
        .as_u64()
        .unwrap_or_else(|| panic!("no {key}.count in {v}"))
}

#[test]
fn a_cube_missing_a_face_has_one_boundary_loop_of_four() {
    let dir = scratch("open");
    let (p, mut f) = box_at(0, 1);
    let gone = f.remove(3);
    let path = off(&dir, "open.off", &[(p, f)]);
    let v = broken_json(&path);
    assert_eq!(v["valid"], false);
    assert_eq!(v["closed"], false);
    assert_eq!(v["format"], "OFF");
    let e = v["error"].as_str().unwrap();
    assert!(e.starts_with("open surface: edge "), "{e}");
    assert!(!e.contains("open.off"), "the file named twice: {e}");
    assert_eq!(
        [
            &v["file_vertices"],
            &v["file_faces"],
            &v["vertices"],
            &v["faces"],
            &v["edges"]
        ],
        [8, 5, 8, 5, 12]
    );
    assert_eq!(v["boundary_edges"], 4);
    assert_eq!(count(&v, "boundary_loops"), 1);
    let l = &v["boundary_loops"]["examples"][0];
    assert_eq!(
        (&l["length"], &l["closed"]),
        (&Value::from(4), &Value::from(true))
    );
    let mut around: Vec<u64> = l["vertices"]
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_u64().unwrap())
        .collect();
    around.sort_unstable();
    let mut want: Vec<u64> = gone.iter().map(|&x| x as u64).collect();
    want.sort_unstable();
    assert_eq!(around, want);
    // the face along it is one of the five, on its line (faces start on line 11)
    let face = l["face"].as_u64().unwrap();
    assert_eq!(l["line"].as_u64(), Some(11 + face));
    assert_eq!(count(&v, "components"), 1);
    for k in [
        "non_manifold_edges",
        "non_manifold_vertices",
        "non_orientable_components",
        "degenerate_faces",
        "duplicate_faces",
        "crossing_pairs",
    ] {
        assert_eq!(count(&v, k), 0, "{k}");
    }
    let text = broken_text(&path);
    let first = text.lines().next().unwrap();
    assert!(
        first.starts_with(&format!(
            "{}: not a valid solid: open surface",
            path.display()
        )),
        "{first}"
    );
    assert!(
        text.contains("\n  boundary loops: 1\n    4 edges, along face "),
        "{text}"
    );
    assert!(text.contains("\n  crossing face pairs: none\n"), "{text}");
}

#[test]
fn two_cubes_on_one_edge_have_a_non_manifold_edge() {
    let dir = scratch("edge");
    let (p, f) = box_at(0, 1);
    let moved = p.iter().map(|c| [c[0] + 1, c[1] + 1, c[2]]).collect();
    let path = off(&dir, "edge.off", &[(p, f.clone()), (moved, f)]);
    let v = broken_json(&path);
    assert_eq!(v["closed"], true);
    assert_eq!(v["welded_points"], 2);
    assert_eq!(count(&v, "non_manifold_edges"), 1);
    let e = &v["non_manifold_edges"]["examples"][0];
    assert_eq!(e["uses"], 4);
    assert_eq!(e["vertices"], serde_json::json!([3, 7]));
    assert_eq!(e["faces"], serde_json::json!([3, 5, 8, 10]));
    assert_eq!(e["lines"], serde_json::json!([22, 24, 27, 29]));
    assert_eq!(count(&v, "components"), 1);
    assert_eq!(count(&v, "non_manifold_vertices"), 0);
    assert!(broken_text(&path).contains("edge 3-7 on 4 faces: faces 3 5 8 10"));
}

#[test]
fn two_cubes_on_one_vertex_have_a_bow_tie_vertex() {
    let dir = scratch("vertex");
    let path = off(&dir, "vertex.off", &[box_at(0, 1), box_at(1, 2)]);
    let v = broken_json(&path);
    assert!(v["error"].as_str().unwrap().contains("non-manifold vertex"));
    assert_eq!(count(&v, "non_manifold_vertices"), 1);
    let x = &v["non_manifold_vertices"]["examples"][0];
    // vertex 7, (1, 1, 1), on line 3 + 7
    assert_eq!(
        (&x["vertex"], &x["line"], &x["fans"]),
        (&7.into(), &10.into(), &2.into())
    );
    assert_eq!(count(&v, "components"), 2);
    assert_eq!(count(&v, "non_manifold_edges"), 0);
    assert!(broken_text(&path).contains("vertex 7 (line 10): its faces form 2 separate fans"));
}

#[test]
fn a_duplicated_face_names_its_original() {
    let dir = scratch("duplicate");
    let (p, mut f) = box_at(0, 1);
    let copy: Vec<usize> = f[2].iter().rev().copied().collect();
    f.push(copy);
    let path = off(&dir, "duplicate.off", &[(p, f)]);
    let v = broken_json(&path);
    assert_eq!(count(&v, "duplicate_faces"), 1);
    assert_eq!(
        v["duplicate_faces"]["examples"][0],
        serde_json::json!({"face": 6, "line": 17, "same_as": 2, "same_as_line": 13})
    );
    assert_eq!(count(&v, "crossing_pairs"), 1);
    assert_eq!(
        v["crossing_pairs"]["examples"][0]["faces"],
        serde_json::json!([2, 6])
    );
    assert!(broken_text(&path).contains("face 6 (line 17): the vertices of face 2 (line 13)"));
}

#[test]
fn degenerate_faces_are_named_with_the_reason() {
    let dir = scratch("degenerate");
    let (p, mut f) = box_at(0, 2);
    f.push(vec![0, 1, 1, 0]);
    f.push(vec![8, 9, 10]);
    let line = (vec![[5, 5, 5], [6, 7, 8], [8, 11, 14]], vec![]);
    let path = off(&dir, "degenerate.off", &[(p, f), line]);
    let v = broken_json(&path);
    assert_eq!(count(&v, "degenerate_faces"), 2);
    assert_eq!(
        v["degenerate_faces"]["examples"],
        serde_json::json!([
            {"face": 6, "line": 20, "reason": "only 2 distinct vertices"},
            {"face": 7, "line": 21, "reason": "all its vertices lie on one line"}
        ])
    );
    assert_eq!(v["faces"], 7);
    let text = broken_text(&path);
    assert!(
        text.contains("face 7 (line 21): all its vertices lie on one line"),
        "{text}"
    );
}

#[test]
fn two_crossing_cubes_have_six_crossing_pairs() {
    let dir = scratch("crossing");
    let path = off(&dir, "crossing.off", &[box_at(0, 2), box_at(1, 3)]);
    let v = broken_json(&path);
    assert_eq!(v["closed"], true);
    assert!(v["error"].as_str().unwrap().contains("touch or cross"));
    assert_eq!(count(&v, "crossing_pairs"), 6);
    assert_eq!(
        v["crossing_pairs"]["examples"][0],
        serde_json::json!({"faces": [1, 8], "lines": [20, 27], "at": "(1, 1, 2)"})
    );
    assert_eq!(count(&v, "components"), 2);
    let text = broken_text(&path);
    assert!(
        text.contains(
            "\n  crossing face pairs: 6\n    face 1 (line 20) and face 8 (line 27) at (1, 1, 2)\n"
        ),
        "{text}"
    );
}

#[test]
fn counts_go_on_past_the_examples() {
    let dir = scratch("many");
    // a closed cube and fifteen faces collapsed onto an edge of it
    let (p, mut f) = box_at(0, 1);
    f.extend((0..15).map(|_| vec![0, 1, 0]));
    let path = off(&dir, "many.off", &[(p, f)]);
    let v = broken_json(&path);
    assert_eq!(count(&v, "degenerate_faces"), 15);
    assert_eq!(
        v["degenerate_faces"]["examples"].as_array().unwrap().len(),
        10
    );
    assert!(broken_text(&path).contains("\n    … and 5 more\n"));
}

/// A binary STL of the given triangles (normals zero).
fn binary_stl(path: &Path, tris: &[[[f32; 3]; 3]]) {
    let mut bytes = vec![0u8; 80];
    bytes.extend((tris.len() as u32).to_le_bytes());
    for t in tris {
        bytes.extend([0u8; 12]);
        for c in t.iter().flatten() {
            bytes.extend(c.to_le_bytes());
        }
        bytes.extend([0u8; 2]);
    }
    std::fs::write(path, bytes).unwrap();
}

#[test]
fn a_binary_file_has_no_lines() {
    let dir = scratch("stl");
    let (p, f) = box_at(0, 1);
    let c = |i: usize| p[i].map(|x| x as f32);
    // the box without its top, as triangles
    let tris: Vec<[[f32; 3]; 3]> = f
        .iter()
        .enumerate()
        .filter(|&(k, _)| k != 1)
        .flat_map(|(_, q)| [[c(q[0]), c(q[1]), c(q[2])], [c(q[0]), c(q[2]), c(q[3])]])
        .collect();
    let path = dir.join("open.stl");
    binary_stl(&path, &tris);
    let v = broken_json(&path);
    assert_eq!(v["format"], "binary STL");
    assert_eq!(v["faces"], 10);
    assert_eq!(count(&v, "boundary_loops"), 1);
    let l = &v["boundary_loops"]["examples"][0];
    assert_eq!(l["length"], 4);
    assert_eq!(l["line"], Value::Null);
    let text = broken_text(&path);
    assert!(text.contains("4 edges, along face "), "{text}");
    // (the first line is the builder's message)
    let report: Vec<&str> = text.lines().skip(1).collect();
    assert!(report.iter().all(|l| !l.contains("(line")), "{text}");
}

#[test]
fn an_exact_file_that_is_not_embedded_gets_the_reason_only() {
    // two crossing cubes as a native exact solid
    let dir = scratch("native");
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    for (b, (lo, hi)) in [(0i64, 2i64), (1, 3)].into_iter().enumerate() {
        let (p, f) = box_at(lo, hi);
        vertices.extend(p.iter().map(|c| c.map(|x| x.to_string())));
        for (k, q) in f.iter().enumerate() {
            // faces 0..6: z low, z high, y low, y high, x low, x high
            let axis = 2 - k / 2;
            let (sign, d) = if k % 2 == 0 { (-1, -lo) } else { (1, hi) };
            let mut n = [0i64; 3];
            n[axis] = sign;
            faces.push(serde_json::json!({
                "plane": [n[0], n[1], n[2], d],
                "loops": [q.iter().map(|v| v + 8 * b).collect::<Vec<_>>()],
            }));
        }
    }
    let doc = serde_json::json!({"format": "steinitz-solid", "version": 1,
        "vertices": vertices, "faces": faces});
    let path = dir.join("crossing.json");
    std::fs::write(&path, doc.to_string()).unwrap();
    let v = broken_json(&path);
    assert_eq!(v["valid"], false);
    assert!(
        v["error"].as_str().unwrap().contains("touch or cross"),
        "{v}"
    );
    assert!(v.get("components").is_none(), "{v}");
    let text = broken_text(&path);
    assert_eq!(text.lines().count(), 1, "{text}");
}

#[test]
fn the_bunny_with_two_holes_has_two_loops_of_their_lengths() {
    let data =
        steinitz_testkit::require_data!("the_bunny_with_two_holes_has_two_loops_of_their_lengths");
    let text = std::fs::read_to_string(data.join("mesh/bunny.off")).unwrap();
    let lines: Vec<&str> = text.lines().collect();
    // OFF, a comment, the counts, 1839 vertices, 3674 triangles
    let (nv, nf) = (1839, 3674);
    assert_eq!(lines[2], format!("{nv} {nf} 0"));
    let faces: Vec<Vec<usize>> = lines[3 + nv..3 + nv + nf]
        .iter()
        .map(|l| {
            l.split_whitespace()
                .skip(1)
                .map(|x| x.parse().unwrap())
                .collect()
        })
        .collect();
    // the stars of vertices 0 and 1000 out: two holes as long as their degrees
    let star = |v: usize| {
        (0..nf)
            .filter(|&f| faces[f].contains(&v))
            .collect::<Vec<_>>()
    };
    let (a, b) = (star(0), star(1000));
    let gone: Vec<usize> = a.iter().chain(&b).copied().collect();
    let mut out = format!("OFF\n{nv} {} 0\n", nf - gone.len());
    for l in &lines[3..3 + nv] {
        out += l;
        out.push('\n');
    }
    for (f, l) in lines[3 + nv..3 + nv + nf].iter().enumerate() {
        if !gone.contains(&f) {
            out += l;
            out.push('\n');
        }
    }
    let dir = scratch("bunny");
    let path = dir.join("bunny_holes.off");
    std::fs::write(&path, out).unwrap();
    let v = broken_json(&path);
    assert_eq!(v["faces"].as_u64(), Some((nf - gone.len()) as u64));
    assert_eq!(v["unused_vertices"], 2);
    assert_eq!(count(&v, "boundary_loops"), 2);
    let mut lengths: Vec<u64> = v["boundary_loops"]["examples"]
        .as_array()
        .unwrap()
        .iter()
        .map(|l| l["length"].as_u64().unwrap())
        .collect();
    lengths.sort_unstable();
    let mut want = vec![a.len() as u64, b.len() as u64];
    want.sort_unstable();
    assert_eq!(lengths, want);
    assert_eq!(v["boundary_edges"].as_u64(), Some(want.iter().sum()));
    assert_eq!(count(&v, "components"), 1);
    assert_eq!(count(&v, "crossing_pairs"), 0);
}
