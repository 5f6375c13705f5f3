//! Every solid of the shared data builds into a valid solid with the
//! properties MANIFEST.md lists (shells, genus, volume).

use std::path::Path;
use steinitz_exact::number::rational_to_f64;
use steinitz_solid::{build_solid, measure, BuildOptions, Solid, Soup};

fn load(path: &Path) -> (Solid, steinitz_solid::BuildReport) {
    let raw = steinitz_io::read_mesh(path).unwrap();
    let (soup, _) = Soup::from_mesh(&raw, None).unwrap();
    build_solid(&soup, &BuildOptions::default())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

struct Row {
    path: String,
    vertices: usize,
    faces: usize,
    shells: usize,
    genus: Vec<usize>,
    volume: f64,
}

/// The mesh table of MANIFEST.md in `data`.
fn manifest(data: &Path) -> Vec<Row> {
    let text = std::fs::read_to_string(data.join("MANIFEST.md")).unwrap();
    let mut rows = Vec::new();
    let mut in_table = false;
    for line in text.lines() {
        if line.starts_with("| path | source | vertices") {
            in_table = true;
            continue;
        }
        if in_table {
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
                    .map(|g| g.trim().parse().unwrap())
                    .collect(),
                volume: cells[8].parse().unwrap(),
            });
        }
    }
    rows
}

#[test]
fn every_manifest_solid_builds_with_its_topology_and_volume() {
    let data =
        steinitz_testkit::require_data!("every_manifest_solid_builds_with_its_topology_and_volume");
    let rows = manifest(&data);
    assert!(rows.len() >= 130, "manifest rows: {}", rows.len());
    let mut failures = Vec::new();
    for row in &rows {
        let (solid, report) = load(&data.join(&row.path));
        solid
            .check_geometry()
            .unwrap_or_else(|e| panic!("{}: {e}", row.path));
        assert!(solid.euler_holds(), "{}", row.path);
        let genus: Vec<usize> = solid.shells().iter().map(|s| s.genus).collect();
        let mut g_sorted = genus.clone();
        g_sorted.sort();
        let mut want = row.genus.clone();
        want.sort();
        if solid.shells().len() != row.shells || g_sorted != want {
            failures.push(format!(
                "{}: shells {} genus {:?}",
                row.path,
                solid.shells().len(),
                genus
            ));
        }
        let v = rational_to_f64(&measure::volume(&solid));
        if !row.path.starts_with("convex/") {
            // the OpenSCAD renders and the bunny have exact short-decimal coordinates:
            // the exact volume must match a plain f64 evaluation of the file to 1e-9
            let raw = steinitz_io::read_mesh(&data.join(&row.path)).unwrap();
            let mut six = 0.0f64;
            for f in &raw.faces {
                let a = raw.positions[f[0] as usize];
                for k in 1..f.len() - 1 {
                    let b = raw.positions[f[k] as usize];
                    let c = raw.positions[f[k + 1] as usize];
                    six += a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                        + a[2] * (b[0] * c[1] - b[1] * c[0]);
                }
            }
            let float_volume = six / 6.0;
            if ((v - float_volume) / v).abs() > 1e-9 {
                failures.push(format!(
                    "{}: exact volume {v} vs float {float_volume}",
                    row.path
                ));
            }
        }
        // MANIFEST prints 6 significant digits
        if ((v - row.volume) / row.volume).abs() > 5e-6 {
            failures.push(format!("{}: volume {v} vs {}", row.path, row.volume));
        }
        if row.path.starts_with("convex/") {
            // polygon faces are kept: same face count and sizes as the file
            if solid.faces().len() != row.faces || !report.triangulated_faces.is_empty() {
                failures.push(format!(
                    "{}: {} faces (file {}), {} triangulated",
                    row.path,
                    solid.faces().len(),
                    row.faces,
                    report.triangulated_faces.len()
                ));
            }
            let raw = steinitz_io::read_mesh(&data.join(&row.path)).unwrap();
            let mut file_sizes: Vec<usize> = raw.faces.iter().map(Vec::len).collect();
            let mut sizes: Vec<usize> = solid.faces().iter().map(|f| f.loops[0].len()).collect();
            file_sizes.sort_unstable();
            sizes.sort_unstable();
            if sizes != file_sizes {
                failures.push(format!("{}: face sizes changed", row.path));
            }
            if solid.vertices().len() != row.vertices {
                failures.push(format!(
                    "{}: {} vertices vs {}",
                    row.path,
                    solid.vertices().len(),
                    row.vertices
                ));
            }
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}
