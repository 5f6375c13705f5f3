//! The diagnosis of broken meshes on real data: every shared solid is found
//! clean with the topology MANIFEST.md lists, and the bunny broken on
//! purpose (faces removed, doubled, moved into itself) is found broken in
//! the ways it was broken — counts checked by hand, against the builder, and
//! against trimesh where it is installed.

use std::path::Path;
use steinitz_io::RawMesh;
use steinitz_solid::diagnose::{diagnose_mesh, Diagnosis, EXAMPLES};
use steinitz_solid::{build_solid, BuildOptions, SolidError, Soup};

fn read(path: &Path) -> RawMesh {
    steinitz_io::read_mesh(path).unwrap_or_else(|e| panic!("{e}"))
}

fn diagnosed(raw: &RawMesh, examples: usize) -> Diagnosis {
    diagnose_mesh(raw, None, examples).unwrap()
}

/// The error the builder gives for `raw` when it repairs nothing.
fn build_error(raw: &RawMesh) -> SolidError {
    let (soup, _) = Soup::from_mesh(raw, None).unwrap();
    let strict = BuildOptions {
        repair: false,
        ..BuildOptions::default()
    };
    match build_solid(&soup, &strict) {
        Ok(_) => panic!("a valid solid"),
        Err(e) => e,
    }
}

/// `raw` without the faces `gone` (sorted).
fn without(raw: &RawMesh, gone: &[usize]) -> RawMesh {
    let mut out = raw.clone();
    let keep = |f: &usize| gone.binary_search(f).is_err();
    out.faces = (0..raw.faces.len())
        .filter(keep)
        .map(|f| raw.faces[f].clone())
        .collect();
    out.face_lines = (0..raw.faces.len())
        .filter(keep)
        .map(|f| raw.face_lines[f])
        .collect();
    out
}

/// The faces of `raw` at vertex `v`, sorted.
fn star(raw: &RawMesh, v: u32) -> Vec<usize> {
    (0..raw.faces.len())
        .filter(|&f| raw.faces[f].contains(&v))
        .collect()
}

/// One row of the mesh table of MANIFEST.md.
struct Row {
    path: String,
    vertices: usize,
    faces: usize,
    shells: usize,
    genus: usize,
}

/// The mesh table of MANIFEST.md in `data` (genus summed over the shells).
fn manifest(data: &Path) -> Vec<Row> {
    let text = std::fs::read_to_string(data.join("MANIFEST.md")).unwrap();
    let mut rows = Vec::new();
    let mut in_table = false;
    for line in text.lines() {
        if line.starts_with("| path | source | vertices") {
            in_table = true;
            continue;
        }
        if !in_table {
            continue;
        }
        if !line.starts_with('|') {
            break;
        }
        let cells: Vec<&str> = line.split('|').map(str::trim).collect();
        if cells[1].starts_with("---") {
            continue;
        }
        rows.push(Row {
            path: cells[1].to_string(),
            vertices: cells[3].parse().unwrap(),
            faces: cells[4].parse().unwrap(),
            shells: cells[5].parse().unwrap(),
            genus: cells[6]
                .split(',')
                .map(|g| g.trim().parse::<usize>().unwrap())
                .sum(),
        });
    }
    rows
}

#[test]
fn every_shared_solid_is_clean_with_its_manifest_topology() {
    let data =
        steinitz_testkit::require_data!("every_shared_solid_is_clean_with_its_manifest_topology");
    let rows = manifest(&data);
    assert!(rows.len() >= 130, "manifest rows: {}", rows.len());
    for row in &rows {
        let d = diagnosed(&read(&data.join(&row.path)), EXAMPLES);
        let p = &row.path;
        assert!(d.is_clean(), "{p}: {d:?}");
        assert_eq!(
            (d.input_vertices, d.input_faces),
            (row.vertices, row.faces),
            "{p}"
        );
        assert_eq!((d.unused_vertices, d.faces), (0, row.faces), "{p}");
        assert_eq!(d.components.count, row.shells, "{p}");
        let sizes: usize = d.components.examples.iter().map(|c| c.faces).sum();
        assert_eq!(sizes, row.faces, "{p}");
        // v − e + f = 2 (shells − genus) of the whole surface
        let chi = d.vertices as i64 - d.edges as i64 + d.faces as i64;
        assert_eq!(chi, 2 * (row.shells as i64 - row.genus as i64), "{p}");
    }
}

#[test]
fn a_bunny_with_holes_has_one_loop_per_hole() {
    let data = steinitz_testkit::require_data!("a_bunny_with_holes_has_one_loop_per_hole");
    let bunny = read(&data.join("mesh/bunny.off"));
    // one triangle out: a loop of three, the builder names an edge of it
    let one = without(&bunny, &[0]);
    let d = diagnosed(&one, EXAMPLES);
    assert_eq!(
        (d.faces, d.boundary_edges, d.boundary_loops.count),
        (3673, 3, 1)
    );
    let l = &d.boundary_loops.examples[0];
    assert_eq!((l.length, l.closed), (3, true));
    let mut around: Vec<u32> = l.vertices.iter().map(|&v| v as u32).collect();
    around.sort_unstable();
    let mut want = bunny.faces[0].clone();
    want.sort_unstable();
    assert_eq!(around, want);
    match build_error(&one) {
        SolidError::OpenEdge { a, b, .. } => {
            assert!(want.contains(&(a as u32)) && want.contains(&(b as u32)));
        }
        e => panic!("{e}"),
    }
    // the stars of two vertices far apart out: two loops, as long as the
    // vertices' degrees, the vertices themselves left unused
    let (u, v) = (0u32, 1000u32);
    let (su, sv) = (star(&bunny, u), star(&bunny, v));
    assert!(su.iter().all(|f| !bunny.faces[*f]
        .iter()
        .any(|w| sv.iter().any(|g| bunny.faces[*g].contains(w)))));
    let mut gone: Vec<usize> = su.iter().chain(&sv).copied().collect();
    gone.sort_unstable();
    let d = diagnosed(&without(&bunny, &gone), EXAMPLES);
    let mut lengths: Vec<usize> = d.boundary_loops.examples.iter().map(|l| l.length).collect();
    lengths.sort_unstable();
    let mut want = vec![su.len(), sv.len()];
    want.sort_unstable();
    assert_eq!(lengths, want);
    assert!(d.boundary_loops.examples.iter().all(|l| l.closed));
    assert_eq!(d.unused_vertices, 2);
    assert_eq!(d.components.count, 1);
    assert_eq!(
        d.non_manifold_edges.count + d.non_manifold_vertices.count + d.crossing_pairs.count,
        0
    );
}

#[test]
fn a_bunny_with_a_doubled_face_has_a_duplicate_that_lies_on_it() {
    let data = steinitz_testkit::require_data!(
        "a_bunny_with_a_doubled_face_has_a_duplicate_that_lies_on_it"
    );
    let mut bunny = read(&data.join("mesh/bunny.off"));
    let copy = bunny.faces[7].clone();
    bunny.faces.push(copy);
    bunny.face_lines.push(0);
    let d = diagnosed(&bunny, EXAMPLES);
    assert_eq!(d.duplicate_faces.count, 1);
    let dup = &d.duplicate_faces.examples[0];
    assert_eq!((dup.face, dup.same_as), (3674, 7));
    // line 3 + 1839 vertex lines + 7 faces before it
    assert_eq!(dup.same_as_line, 3 + 1839 + 7 + 1);
    assert_eq!(d.non_manifold_edges.count, 3);
    assert!(d.non_manifold_edges.examples.iter().all(|e| e.uses == 3));
    assert_eq!(d.crossing_pairs.count, 1);
    assert_eq!(d.crossing_pairs.examples[0].faces, [7, 3674]);
    assert_eq!(d.boundary_edges, 0);
    assert!(matches!(
        build_error(&bunny),
        SolidError::NonManifoldEdge { .. }
    ));
    // repaired, the copy is dropped
    let (soup, _) = Soup::from_mesh(&bunny, None).unwrap();
    let (_, report) = build_solid(&soup, &BuildOptions::default()).unwrap();
    assert_eq!(report.repairs.removed_duplicates, 1);
}

/// Two bunnies in one mesh, the second moved by `shift` (so that they cross).
fn two_bunnies(bunny: &RawMesh, shift: [f64; 3]) -> RawMesh {
    let mut two = bunny.clone();
    let n = bunny.positions.len() as u32;
    two.positions.extend(
        bunny
            .positions
            .iter()
            .map(|p| [p[0] + shift[0], p[1] + shift[1], p[2] + shift[2]]),
    );
    two.vertex_lines
        .extend(bunny.vertex_lines.iter().map(|_| 0));
    two.faces.extend(
        bunny
            .faces
            .iter()
            .map(|f| f.iter().map(|v| v + n).collect::<Vec<_>>()),
    );
    two.face_lines.extend(bunny.face_lines.iter().map(|_| 0));
    two
}

#[test]
fn two_crossing_bunnies_cross_where_the_builder_says() {
    let data = steinitz_testkit::require_data!("two_crossing_bunnies_cross_where_the_builder_says");
    let bunny = read(&data.join("mesh/bunny.off"));
    let two = two_bunnies(&bunny, [0.5, 0.25, 0.125]);
    let d = diagnosed(&two, usize::MAX);
    assert_eq!(d.components.count, 2);
    assert!(d.components.examples.iter().all(|c| c.faces == 3674));
    assert!(d.crossing_pairs.count > 0);
    // every pair is one face of each bunny
    assert!(d
        .crossing_pairs
        .examples
        .iter()
        .all(|c| c.faces[0] < 3674 && c.faces[1] >= 3674));
    let SolidError::NotEmbedded { faces, input, .. } = build_error(&two) else {
        panic!("not the embeddedness error");
    };
    assert!(input);
    assert!(
        d.crossing_pairs.examples.iter().any(|c| c.faces == faces),
        "the builder's pair {faces:?} is not among the crossing pairs"
    );
    // the same answer on any number of threads
    let serial = steinitz_base::parallel::with_threads(1, || diagnosed(&two, usize::MAX));
    let parallel = steinitz_base::parallel::with_threads(3, || diagnosed(&two, usize::MAX));
    assert_eq!(serial, d);
    assert_eq!(parallel, d);
}

/// What trimesh finds in the OFF file `path`, one `key n…` line each:
/// vertices, faces, unique edges, boundary edges, boundary loop lengths
/// (sorted; the file's loops must not touch), component sizes through
/// two-face edges (sorted), duplicate faces and edges of more than two faces.
const TRIMESH: &str = r#"
import sys
import numpy as np
import networkx as nx
import trimesh
m = trimesh.load(sys.argv[1], process=False)
faces = np.asarray(m.faces)
edges = np.sort(m.edges, axis=1)
uniq, counts = np.unique(edges, axis=0, return_counts=True)
boundary = uniq[counts == 1]
g = nx.Graph()
g.add_edges_from(boundary.tolist())
assert all(d == 2 for _, d in g.degree()), "loops touch"
loops = sorted(len(c) for c in nx.connected_components(g))
comps = trimesh.graph.connected_components(m.face_adjacency, nodes=np.arange(len(faces)), min_len=1)
sizes = sorted(len(c) for c in comps)
dups = len(faces) - len(np.unique(np.sort(faces, axis=1), axis=0))
for key, value in [("vertices", [len(m.vertices)]), ("faces", [len(faces)]), ("edges", [len(uniq)]),
        ("boundary_edges", [len(boundary)]), ("loops", loops), ("components", sizes),
        ("duplicates", [dups]), ("non_manifold_edges", [int((counts > 2).sum())])]:
    print(key, *value)
"#;

#[test]
fn a_broken_bunny_agrees_with_trimesh() {
    let data = steinitz_testkit::require_data!("a_broken_bunny_agrees_with_trimesh");
    if !steinitz_testkit::python_with(
        "a_broken_bunny_agrees_with_trimesh",
        &["trimesh", "networkx"],
    ) {
        return;
    }
    let bunny = read(&data.join("mesh/bunny.off"));
    // holes: the stars of some vertices, and of the neighbours of others
    let mut gone: Vec<usize> = Vec::new();
    for v in [0u32, 400, 900, 1500] {
        gone.extend(star(&bunny, v));
    }
    for v in [1200u32, 300] {
        for f in star(&bunny, v) {
            for &w in &bunny.faces[f] {
                gone.extend(star(&bunny, w));
            }
        }
    }
    gone.sort_unstable();
    gone.dedup();
    let mut broken = without(&bunny, &gone);
    // and two faces doubled
    for f in [100, 3000] {
        let copy = broken.faces[f].clone();
        broken.faces.push(copy);
        broken.face_lines.push(0);
    }
    let dir = steinitz_testkit::scratch("solid-diagnose-trimesh");
    let path = dir.join("broken.off");
    steinitz_io::write_mesh(
        &path,
        &steinitz_io::MeshOut {
            positions: &broken.positions,
            faces: &broken.faces,
            comment: None,
        },
        steinitz_io::Format::Off,
    )
    .unwrap();
    let out = std::process::Command::new("python3")
        .args(["-c", TRIMESH, path.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    let t = |key: &str| -> Vec<usize> {
        text.lines()
            .find_map(|l| l.strip_prefix(key)?.strip_prefix(' '))
            .unwrap_or_else(|| panic!("no {key} in {text}"))
            .split_whitespace()
            .map(|n| n.parse().unwrap())
            .collect()
    };
    let d = diagnosed(&read(&path), usize::MAX);
    assert_eq!(d.input_vertices, t("vertices")[0]);
    assert_eq!(d.faces, t("faces")[0]);
    assert_eq!(d.edges, t("edges")[0]);
    assert_eq!(d.boundary_edges, t("boundary_edges")[0]);
    let mut loops: Vec<usize> = d.boundary_loops.examples.iter().map(|l| l.length).collect();
    loops.sort_unstable();
    assert_eq!(loops, t("loops"));
    assert_eq!(loops, [4, 6, 6, 8, 16, 19]);
    assert!(d.boundary_loops.examples.iter().all(|l| l.closed));
    assert_eq!(d.duplicate_faces.count, t("duplicates")[0]);
    assert_eq!(d.duplicate_faces.count, 2);
    assert_eq!(d.non_manifold_edges.count, t("non_manifold_edges")[0]);
    // trimesh joins faces only along edges of exactly two: each doubled
    // face and its original stand alone there, glued to the rest here
    let mut sizes: Vec<usize> = d.components.examples.iter().map(|c| c.faces).collect();
    sizes.extend([1; 4]);
    sizes.sort_unstable();
    let whole = sizes.pop().unwrap();
    let mut theirs = t("components");
    let their_whole = theirs.pop().unwrap();
    assert_eq!(whole, their_whole + 4);
    assert_eq!(sizes, theirs);
}
