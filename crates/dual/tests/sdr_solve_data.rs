//! Rebuilding from the SDR alone on the shared data: every solid, written as its SDR (no vertex colours), is the
//! only solution of the exact solver, and the thesis' face-subgraph method rebuilds every genus-0 one.

use std::path::Path;
use steinitz_dual::canonical::canonical_form;
use steinitz_dual::reconstruct::Method;
use steinitz_dual::solve::SolveLimits;
use steinitz_dual::Sdr;
use steinitz_solid::{build_solid, BuildOptions, Solid, Soup};

fn load(path: &Path) -> Option<Solid> {
    let raw = steinitz_io::read_mesh(path).unwrap();
    let (soup, _) = Soup::from_mesh(&raw, None).unwrap();
    build_solid(&soup, &BuildOptions::default())
        .ok()
        .map(|b| b.0)
}

#[test]
fn every_shared_solid_is_the_only_solution_of_its_sdr() {
    let _ = steinitz_testkit::require_data!("every_shared_solid_is_the_only_solution_of_its_sdr");
    let mut checked = 0;
    for path in steinitz_testkit::solid_files() {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let Some(solid) = load(&path) else {
            // the bunny scan is an open surface, not a solid
            assert!(name.starts_with("bunny"), "{name} does not load");
            continue;
        };
        let sdr = Sdr::of_solid(&solid, None).unwrap();
        let found = sdr
            .solve(SolveLimits::default())
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(!found.capped, "{name}: search capped");
        assert_eq!(
            found.solids.len(),
            1,
            "{name}: {} solutions, first rejection {:?}",
            found.solids.len(),
            found.first_rejection
        );
        assert_eq!(
            canonical_form(&found.solids[0]),
            canonical_form(&solid),
            "{name}"
        );
        checked += 1;
    }
    assert!(checked >= 100, "only {checked} solids checked");
}

#[test]
fn the_thesis_method_rebuilds_the_shared_genus_zero_solids() {
    let _ =
        steinitz_testkit::require_data!("the_thesis_method_rebuilds_the_shared_genus_zero_solids");
    let mut rebuilt = 0;
    for path in steinitz_testkit::solid_files() {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let Some(solid) = load(&path) else { continue };
        if solid.shells().iter().any(|s| s.genus > 0) {
            continue;
        }
        let sdr = Sdr::of_solid(&solid, None).unwrap();
        let back = sdr
            .rebuild_from_face_subgraphs()
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(canonical_form(&back), canonical_form(&solid), "{name}");
        rebuilt += 1;
    }
    assert!(rebuilt >= 130, "{rebuilt} rebuilt");
}

#[test]
fn the_shipped_hypercube_sdr_has_one_solution() {
    let path = steinitz_testkit::workspace_root().join("examples/hypercube.sdr.json");
    let text = std::fs::read_to_string(&path).unwrap();
    let sdr = steinitz_dual::format::sdr_from_str(&text).unwrap();
    // the face graph is Q4: 16 faces, each meeting 4 others along one edge, and not planar
    assert_eq!((sdr.fcg.nodes.len(), sdr.fcg.arcs.len()), (16, 32));
    assert!(sdr.rebuild().is_err());
    let found = sdr.solve(SolveLimits::default()).unwrap();
    assert!(!found.capped);
    assert_eq!(found.solids.len(), 1);
    let solid = &found.solids[0];
    assert_eq!((solid.vertices().len(), solid.edges().len()), (16, 32));
    assert_eq!(solid.shells()[0].genus, 1);
}

#[test]
fn a_notch_is_rebuilt_by_the_thesis_method_and_counted_by_the_search() {
    let data = steinitz_testkit::require_data!(
        "a_notch_is_rebuilt_by_the_thesis_method_and_counted_by_the_search"
    );
    let solid = load(&data.join("openscad/fig9_notch.off")).unwrap();
    let sdr = Sdr::of_solid(&solid, None).unwrap();
    let auto = sdr
        .reconstruct(Method::Auto, SolveLimits::default())
        .unwrap();
    assert_eq!(
        (auto.method, auto.solutions, auto.capped),
        (Method::Thesis, Some(1), false)
    );
    assert_eq!(auto.thesis_failure, None);
    assert_eq!(canonical_form(&auto.solids[0]), canonical_form(&solid));
}
