//! The thesis' face-subgraph method where a face's subgraph has a separation pair (the face shares several edges
//! with a neighbour) or parallel arcs after series reduction: the loop is ordered by the geometry along the lines,
//! and the method alone rebuilds the solid.

mod common {
    pub mod orthogonal;
}

use common::orthogonal::{moved, random_motion, random_orthogonal_solids};
use std::path::Path;
use steinitz_dual::canonical::canonical_form;
use steinitz_dual::reconstruct::Method;
use steinitz_dual::solve::SolveLimits;
use steinitz_dual::Sdr;
use steinitz_solid::{build_solid, BuildOptions, Solid, Soup};
use steinitz_testkit::Rng;

fn load(path: &Path) -> Option<Solid> {
    let raw = steinitz_io::read_mesh(path).unwrap();
    let (soup, _) = Soup::from_mesh(&raw, None).unwrap();
    build_solid(&soup, &BuildOptions::default())
        .ok()
        .map(|b| b.0)
}

fn shares_several_edges(sdr: &Sdr) -> bool {
    sdr.fcg.arcs.iter().any(|a| a.edges > 1)
}

/// The solid rebuilt by the thesis' methods alone, checked equal to `solid`; `None` when they do not decide it.
fn thesis_alone(solid: &Solid, what: &str) -> Option<String> {
    let sdr = Sdr::of_solid(solid, None).unwrap();
    match sdr.reconstruct(Method::Thesis, SolveLimits::default()) {
        Ok(r) => {
            assert_eq!(r.method, Method::Thesis, "{what}");
            assert_eq!(
                canonical_form(&r.solids[0]),
                canonical_form(solid),
                "{what}: the thesis' method built another solid"
            );
            None
        }
        Err(e) => Some(e.to_string()),
    }
}

#[test]
fn the_notch_and_the_box_on_a_box_are_rebuilt_by_the_thesis_method_alone() {
    let data = steinitz_testkit::require_data!(
        "the_notch_and_the_box_on_a_box_are_rebuilt_by_the_thesis_method_alone"
    );
    for name in ["fig9_notch", "fig1_box_on_box"] {
        let solid = load(&data.join(format!("openscad/{name}.off"))).unwrap();
        if name == "fig9_notch" {
            // faces 1 and 5 share two edges: the separation pair the graph alone leaves open
            assert!(shares_several_edges(&Sdr::of_solid(&solid, None).unwrap()));
        }
        assert_eq!(thesis_alone(&solid, name), None, "{name}");
    }
}

#[test]
fn every_shared_genus_zero_solid_is_rebuilt_by_the_thesis_method_alone() {
    let _ = steinitz_testkit::require_data!(
        "every_shared_genus_zero_solid_is_rebuilt_by_the_thesis_method_alone"
    );
    let (mut rebuilt, mut several) = (0, 0);
    for path in steinitz_testkit::solid_files() {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let Some(solid) = load(&path) else { continue };
        if solid.shells().iter().any(|s| s.genus > 0) {
            continue;
        }
        if let Some(why) = thesis_alone(&solid, &name) {
            panic!("{name}: {why}");
        }
        rebuilt += 1;
        several += usize::from(shares_several_edges(&Sdr::of_solid(&solid, None).unwrap()));
    }
    assert!(
        rebuilt >= 130 && several >= 1,
        "{rebuilt} rebuilt, {several} sharing several edges"
    );
}

#[test]
fn random_genus_zero_orthogonal_solids_sharing_several_edges_are_mostly_decided() {
    // measured: 58 of the 62 such solids in this sample are decided (two collinear edges meeting at a vertex,
    // and two equally valid choices of edges, are left open)
    let mut rng = Rng(23);
    let solids = random_orthogonal_solids(240, 4, &mut rng);
    let (mut tried, mut decided) = (0, 0);
    let mut open = Vec::new();
    for (i, s) in solids.iter().enumerate() {
        let s = if i % 4 == 3 {
            moved(s, &random_motion(&mut rng))
        } else {
            s.clone()
        };
        let sdr = Sdr::of_solid(&s, None).unwrap();
        if s.shells().iter().any(|sh| sh.genus > 0) || !shares_several_edges(&sdr) {
            continue;
        }
        tried += 1;
        match thesis_alone(&s, &format!("solid {i}")) {
            None => decided += 1,
            Some(why) => open.push(format!("solid {i}: {why}")),
        }
    }
    assert!(
        tried >= 60,
        "only {tried} genus-0 solids with faces sharing several edges"
    );
    assert!(
        decided * 100 >= tried * 90,
        "{decided} of {tried} decided; left open: {open:#?}"
    );
}
