//! Every mesh file of shared/data is read with the counts MANIFEST.md lists,
//! and survives a write → read round trip in every format.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use steinitz_io::{
    mesh_bytes, read_mesh, read_mesh_from, write_mesh, Format, MeshOut, Precision, RawMesh,
};

/// The `## Mesh files` table of MANIFEST.md in `data`: path → (vertices, faces).
fn manifest(data: &Path) -> BTreeMap<String, (usize, usize)> {
    let text = std::fs::read_to_string(data.join("MANIFEST.md")).expect("MANIFEST.md");
    let section = text
        .split("## Mesh files")
        .nth(1)
        .expect("mesh table section");
    let section = section.split("\n## ").next().unwrap();
    let mut rows = BTreeMap::new();
    let mut header: Option<Vec<String>> = None;
    for line in section.lines().filter(|l| l.starts_with('|')) {
        let cells: Vec<String> = line
            .trim_matches('|')
            .split('|')
            .map(|c| c.trim().to_string())
            .collect();
        if cells.iter().all(|c| c.chars().all(|ch| ch == '-')) {
            continue;
        }
        match &header {
            None => header = Some(cells),
            Some(h) => {
                let col = |name: &str| h.iter().position(|c| c == name).expect(name);
                let v = cells[col("vertices")].parse().unwrap();
                let f = cells[col("faces")].parse().unwrap();
                rows.insert(cells[col("path")].clone(), (v, f));
            }
        }
    }
    rows
}

/// Every mesh file of the shared data `data` as (path relative to `data`, path).
fn data_files(data: &Path) -> Vec<(String, PathBuf)> {
    steinitz_testkit::solid_files()
        .into_iter()
        .map(|path| {
            let rel = path.strip_prefix(data).expect("inside the data folder");
            (rel.to_string_lossy().into_owned(), path)
        })
        .collect()
}

#[test]
fn every_file_matches_the_manifest() {
    let data = steinitz_testkit::require_data!("every_file_matches_the_manifest");
    let table = manifest(&data);
    let files = data_files(&data);
    assert!(files.len() >= 130, "found only {} files", files.len());
    for (rel, path) in &files {
        let mesh = read_mesh(path).unwrap_or_else(|e| panic!("{e}"));
        let &(v, f) = table
            .get(rel)
            .unwrap_or_else(|| panic!("{rel} not in MANIFEST.md"));
        assert_eq!((mesh.positions.len(), mesh.faces.len()), (v, f), "{rel}");
        assert_eq!(mesh.format, Format::Off);
        assert_eq!(mesh.precision, Precision::F64);
        assert_eq!(mesh.vertex_lines.len(), v);
        assert_eq!(mesh.face_lines.len(), f);
        // Lines increase strictly and faces follow vertices.
        let lines: Vec<usize> = mesh
            .vertex_lines
            .iter()
            .chain(&mesh.face_lines)
            .copied()
            .collect();
        assert!(lines.windows(2).all(|w| w[0] < w[1]), "{rel}");
    }
    let listed = table
        .keys()
        .filter(|k| Path::new(k).extension().is_some_and(|e| e == "off"))
        .count();
    assert_eq!(
        listed,
        files.len(),
        "MANIFEST lists {listed} mesh files, found {}",
        files.len()
    );
}

#[test]
fn polymake_coordinates_are_parsed_correctly_rounded() {
    let data = steinitz_testkit::require_data!("polymake_coordinates_are_parsed_correctly_rounded");
    // The first vertex of the dodecahedron, compared with the text itself.
    let path = data.join("convex/dodecahedron.off");
    let text = std::fs::read_to_string(&path).unwrap();
    let mesh = read_mesh(&path).unwrap();
    let first = text.lines().nth(mesh.vertex_lines[0] - 1).unwrap();
    let expect: Vec<f64> = first
        .split_whitespace()
        .map(|t| t.parse().unwrap())
        .collect();
    assert_eq!(mesh.positions[0].to_vec(), expect);
    // `-0` survives as negative zero.
    let p = read_mesh(&data.join("convex/pentagonal_icositetrahedron.off")).unwrap();
    assert!(p
        .positions
        .iter()
        .flatten()
        .any(|x| *x == 0.0 && x.is_sign_negative()));
}

fn bits(p: &[f64; 3]) -> [u64; 3] {
    p.map(f64::to_bits)
}

fn fan(faces: &[Vec<u32>]) -> Vec<Vec<u32>> {
    faces
        .iter()
        .flat_map(|f| (1..f.len() - 1).map(move |k| vec![f[0], f[k], f[k + 1]]))
        .collect()
}

fn check_exact(orig: &RawMesh, back: &RawMesh, what: &str) {
    assert_eq!(back.positions.len(), orig.positions.len(), "{what}");
    for (a, b) in orig.positions.iter().zip(&back.positions) {
        assert_eq!(bits(a), bits(b), "{what}");
    }
    assert_eq!(back.faces, orig.faces, "{what}");
}

/// STL loses the shared-vertex numbering: compare corner coordinates.
fn check_stl(orig: &RawMesh, tris: &[Vec<u32>], back: &RawMesh, f32_only: bool, what: &str) {
    assert_eq!(back.faces.len(), tris.len(), "{what}");
    // Every vertex of these closed solids is used and distinct, so welding restores them all.
    assert_eq!(back.positions.len(), orig.positions.len(), "{what}");
    for (t, b) in tris.iter().zip(&back.faces) {
        for k in 0..3 {
            let p = orig.positions[t[k] as usize];
            let q = back.positions[b[k] as usize];
            if f32_only {
                assert_eq!(
                    p.map(|x| (x as f32).to_bits()),
                    q.map(|x| (x as f32).to_bits()),
                    "{what}"
                );
                assert_eq!(
                    q.map(|x| x as f32 as f64),
                    q,
                    "{what}: F32 values are exact f32"
                );
            } else {
                assert_eq!(bits(&p), bits(&q), "{what}");
            }
        }
    }
}

#[test]
fn round_trip_through_every_format() {
    let data = steinitz_testkit::require_data!("round_trip_through_every_format");
    let files = data_files(&data);
    assert!(files.len() >= 130, "found only {} files", files.len());
    for (rel, path) in files {
        let orig = read_mesh(&path).unwrap();
        let tris = fan(&orig.faces);
        for format in Format::ALL {
            if format == Format::Glb {
                continue; // write-only, checked by the validator test
            }
            let faces = if format.triangles_only() {
                &tris
            } else {
                &orig.faces
            };
            let out = MeshOut {
                positions: &orig.positions,
                faces,
                comment: Some("round trip\nsecond line"),
            };
            let bytes = mesh_bytes(&out, format).unwrap();
            let what = format!("{rel} as {format}");
            let back =
                read_mesh_from(&bytes, format, "mem").unwrap_or_else(|e| panic!("{what}: {e}"));
            match format {
                Format::StlAscii => check_stl(&orig, &tris, &back, false, &what),
                Format::StlBinary => check_stl(&orig, &tris, &back, true, &what),
                _ => check_exact(&orig, &back, &what),
            }
            let expected_precision = if format == Format::StlBinary {
                Precision::F32
            } else {
                Precision::F64
            };
            assert_eq!(back.precision, expected_precision, "{what}");
            assert_eq!(back.format, format, "{what}");
        }
    }
}

#[test]
fn write_mesh_files_are_detected_on_reading() {
    let data = steinitz_testkit::require_data!("write_mesh_files_are_detected_on_reading");
    let dir = steinitz_testkit::scratch("io-detect");
    let orig = read_mesh(&data.join("convex/icosahedron.off")).unwrap();
    for format in Format::ALL {
        if format == Format::Glb {
            continue;
        }
        let path = dir.join(format!(
            "ico_{format:?}.{}",
            format.extension().to_uppercase()
        ));
        let out = MeshOut {
            positions: &orig.positions,
            faces: &orig.faces,
            comment: None,
        };
        write_mesh(&path, &out, format).unwrap();
        let back = read_mesh(&path).unwrap();
        assert_eq!(back.format, format, "{}", path.display());
        assert_eq!(back.faces.len(), 20);
        // Without an extension, the content alone decides.
        let bare = dir.join(format!("ico_{format:?}"));
        std::fs::copy(&path, &bare).unwrap();
        assert_eq!(
            read_mesh(&bare).unwrap().format,
            format,
            "{}",
            bare.display()
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}
