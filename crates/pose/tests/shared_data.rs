//! Every convex and OpenSCAD solid of the shared data indexes, and the
//! index reads back.

use steinitz_files::{load, LoadOptions};
use steinitz_pose::{index_solid, Contact, Index, Options};
use steinitz_testkit::{data_files, require_data};

#[test]
fn every_convex_and_openscad_solid_indexes_and_round_trips() {
    let _data = require_data!("every_convex_and_openscad_solid_indexes_and_round_trips");
    let mut index = Index::new(steinitz_pose::DEFAULT_MIN_MARGIN);
    let files: Vec<_> = ["convex", "openscad"]
        .iter()
        .flat_map(|d| data_files(d, "off"))
        .collect();
    assert!(
        files.len() > 100,
        "the shared data holds the convex and OpenSCAD solids"
    );
    for path in &files {
        let solid = load(path, &LoadOptions::default()).unwrap().solid;
        let name = path.file_stem().unwrap().to_string_lossy();
        let m = index_solid(
            &name,
            &path.display().to_string(),
            &solid,
            &Options::default(),
        )
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        assert!(!m.poses.is_empty(), "{name}: no stable pose");
        let total: f64 = m.poses.iter().map(|p| p.probability).sum();
        assert!(
            (total - 1.0).abs() < 1e-9,
            "{name}: probabilities sum to {total}"
        );
        for p in &m.poses {
            let f = &p.footprint;
            assert!(
                !f.polygons.is_empty() || !f.segments.is_empty() || !f.points.is_empty(),
                "{name}: empty footprint on hull face {}",
                p.hull_face
            );
            assert!(
                p.height > 0.0 && p.margin > 0.0 && p.probability > 0.0,
                "{name}"
            );
            assert!(p.symmetry >= 1);
            if f.contact == Contact::Face {
                assert!(f.area > 0.0, "{name}");
            }
            // the rest frame puts the plane at z = 0 with every vertex above it
            for v in solid.vertices() {
                let z = p.rest.apply(v.to_f64())[2];
                let scale = m
                    .bbox_max
                    .iter()
                    .zip(&m.bbox_min)
                    .map(|(a, b)| steinitz_exact::number::rational_to_f64(&(a - b)));
                let size = scale.fold(0.0, f64::max);
                assert!(
                    z > -1e-9 * size,
                    "{name}: a vertex below the rest plane ({z})"
                );
            }
        }
        if path.parent().unwrap().ends_with("convex") {
            // a convex solid touches with a whole face wherever it rests
            assert!(
                m.poses.iter().all(|p| p.footprint.contact == Contact::Face),
                "{name}"
            );
        }
        index.models.push(m);
    }
    let cube = index.models.iter().find(|m| m.name == "cube").unwrap();
    assert_eq!(cube.poses.len(), 6);
    assert!(cube.poses.iter().all(|p| p.symmetry == 4));
    let scratch = steinitz_testkit::scratch("pose-shared-data");
    let file = scratch.join("lib.index");
    std::fs::write(&file, index.to_json()).unwrap();
    assert_eq!(Index::read(&file).unwrap(), index);
}
