//! `equal`: the same solid whatever the vertex order, face order, face
//! triangulation or file format; not equal when moved.

use steinitz_dual::canonical::canonical_form;
use steinitz_files::{load, save, LoadOptions};
use steinitz_io::{write_mesh, Format, MeshOut};

fn form(path: &std::path::Path) -> String {
    canonical_form(
        &load(path, &LoadOptions::default())
            .unwrap_or_else(|e| panic!("{e}"))
            .solid,
    )
}

#[test]
fn same_solid_in_every_format_and_any_order() {
    let data = steinitz_testkit::require_data!("same_solid_in_every_format_and_any_order");
    let dir = steinitz_testkit::scratch("equality");
    for name in [
        "openscad/hole_in_face.off",
        "openscad/cavity_box.off",
        "convex/johnson20.off",
        "mesh/bunny.off",
    ] {
        let src = data.join(name);
        let want = form(&src);
        let l = load(&src, &LoadOptions::default()).unwrap();
        for ext in ["obj", "ply", "stl", "json", "asdr.json"] {
            let out = dir.join(format!("x.{ext}"));
            save(&out, &l.solid, None).unwrap();
            // Mesh formats carry f64 (STL: f32) coordinates: exact for solids with
            // short-decimal coordinates, approximate for the Johnson solid's
            // realization (a different, nearby solid) — only the exact formats keep that.
            if name.starts_with("convex/johnson") && !ext.ends_with("json") {
                continue;
            }
            assert!(form(&out) == want, "{name} as {ext}");
        }
        // the raw file with vertices reversed, faces reversed and rotated, polygons fan-triangulated
        let raw = steinitz_io::read_mesh(&src).unwrap();
        let exact_coordinates = l.snap.as_ref().unwrap().snapped == 0;
        let n = raw.positions.len() as u32;
        let positions: Vec<[f64; 3]> = raw.positions.iter().rev().copied().collect();
        let mut faces: Vec<Vec<u32>> = Vec::new();
        for f in raw.faces.iter().rev() {
            let f: Vec<u32> = f.iter().map(|&i| n - 1 - i).collect();
            let k = f.len();
            let rot: Vec<u32> = (0..k).map(|i| f[(i + 1) % k]).collect();
            if exact_coordinates {
                for j in 1..k - 1 {
                    faces.push(vec![rot[0], rot[j], rot[j + 1]]);
                }
            } else {
                // Triangles of an irrational solid's faces are exactly planar one by
                // one but not coplanar with each other once snapped, so they would
                // stay separate faces: keep polygons there (rotated, reordered).
                faces.push(rot);
            }
        }
        let shuffled = dir.join("shuffled.off");
        write_mesh(
            &shuffled,
            &MeshOut {
                positions: &positions,
                faces: &faces,
                comment: None,
            },
            Format::Off,
        )
        .unwrap();
        assert!(form(&shuffled) == want, "{name} shuffled and triangulated");
        // moved by one grid unit: different
        let moved: Vec<[f64; 3]> = raw
            .positions
            .iter()
            .map(|p| [p[0] + 1.0, p[1], p[2]])
            .collect();
        let mv = dir.join("moved.off");
        write_mesh(
            &mv,
            &MeshOut {
                positions: &moved,
                faces: &raw.faces,
                comment: None,
            },
            Format::Off,
        )
        .unwrap();
        assert!(form(&mv) != want, "{name} moved");
    }
}
