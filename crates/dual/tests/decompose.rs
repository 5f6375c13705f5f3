//! The decomposition of face graphs into combinatorially convex parts on the shared data: every convex solid is
//! one R part; the `openscad/` solids split at separation pairs and articulation faces; the invariants hold on
//! every solid and on its SDR and ASDR forms.

use std::path::Path;
use steinitz_dual::decompose::Decomposition;
use steinitz_dual::format::{asdr_from_str, asdr_to_string, sdr_from_str, sdr_to_string};
use steinitz_dual::{Asdr, Sdr};
use steinitz_graph::SpqrKind;
use steinitz_solid::{build_solid, BuildOptions, Solid, Soup};

fn load(path: &Path) -> Solid {
    let raw = steinitz_io::read_mesh(path).unwrap();
    let (soup, _) = Soup::from_mesh(&raw, None).unwrap();
    build_solid(&soup, &BuildOptions::default())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .0
}

/// The face pairs of the solid's edges, in the face graph's arc order.
fn arcs(solid: &Solid) -> Vec<[usize; 2]> {
    let mut out: Vec<[usize; 2]> = solid
        .edges()
        .iter()
        .map(|e| [e.faces[0].min(e.faces[1]), e.faces[0].max(e.faces[1])])
        .collect();
    out.sort_unstable();
    out
}

/// The decomposition with its edge ids dropped (what the SDR alone gives).
fn without_edges(mut d: Decomposition) -> Decomposition {
    for p in &mut d.parts {
        for a in &mut p.real_arcs {
            a.edge = None;
        }
    }
    d
}

/// The decomposition of `solid`, checked, and checked to be the same from its SDR and ASDR (also after a round
/// trip through their JSON forms).
fn decomposed(name: &str, solid: &Solid) -> Decomposition {
    let d = Decomposition::of_solid(solid);
    d.check(solid.faces().len(), &arcs(solid))
        .unwrap_or_else(|e| panic!("{name}: {e}"));
    // every edge named once, by its own faces
    let mut edges: Vec<usize> = d
        .parts
        .iter()
        .flat_map(|p| p.real_arcs.iter())
        .map(|a| {
            let e = a.edge.expect("from a solid every real arc names its edge");
            let [f, g] = solid.edges()[e].faces;
            assert_eq!(a.faces, [f.min(g), f.max(g)], "{name}: edge {e}");
            e
        })
        .collect();
    edges.sort_unstable();
    assert_eq!(
        edges,
        (0..solid.edges().len()).collect::<Vec<_>>(),
        "{name}"
    );
    // one shell of the decomposition per shell of the solid, with the same faces
    let shells: Vec<Vec<usize>> = solid.shells().iter().map(|s| s.faces.clone()).collect();
    let mut got: Vec<Vec<usize>> = d.shells.iter().map(|s| s.faces.clone()).collect();
    got.sort();
    let mut want = shells.clone();
    want.sort();
    assert_eq!(got, want, "{name}: shells");
    let sdr = Sdr::of_solid(solid, None).unwrap();
    let asdr = Asdr::of_solid(solid, None).unwrap();
    let plain = without_edges(d.clone());
    let from_sdr = Decomposition::of_fcg(&sdr_from_str(&sdr_to_string(&sdr)).unwrap().fcg);
    let from_asdr = Decomposition::of_fcg(&asdr_from_str(&asdr_to_string(&asdr)).unwrap().fcg);
    for (form, other) in [("SDR", &from_sdr), ("ASDR", &from_asdr)] {
        other
            .check(solid.faces().len(), &arcs(solid))
            .unwrap_or_else(|e| panic!("{name} ({form}): {e}"));
        assert_eq!(
            &plain, other,
            "{name}: the {form} gives another decomposition"
        );
    }
    // a genus-0 solid has planar parts only
    if solid.shells().iter().all(|s| s.genus == 0) {
        assert!(d.non_planar_parts().is_empty(), "{name}: a non-planar part");
    }
    d
}

fn kinds(d: &Decomposition) -> [usize; 3] {
    let count = |k| d.parts.iter().filter(|p| p.kind == k).count();
    [count(SpqrKind::S), count(SpqrKind::P), count(SpqrKind::R)]
}

#[test]
fn every_convex_solid_is_one_r_part_with_all_faces() {
    steinitz_testkit::require_data!("every_convex_solid_is_one_r_part_with_all_faces");
    let files = steinitz_testkit::data_files("convex", "off");
    assert!(files.len() > 100, "the convex solids are there");
    for path in &files {
        let name = path.display().to_string();
        let solid = load(path);
        let d = decomposed(&name, &solid);
        assert!(d.is_one_r_part(), "{name}: {:?}", kinds(&d));
        let p = &d.parts[0];
        assert_eq!(p.faces, (0..solid.faces().len()).collect::<Vec<_>>());
        assert_eq!(p.real_arcs.len(), solid.edges().len());
        assert!(p.virtual_arcs.is_empty() && p.triconnected && p.planar);
        assert!(d.articulation_faces.is_empty() && d.separation_pairs.is_empty());
    }
}

fn openscad(name: &str) -> (Solid, Decomposition) {
    let dir = steinitz_testkit::data_path();
    let solid = load(&dir.join(format!("openscad/{name}.off")));
    let d = decomposed(name, &solid);
    (solid, d)
}

/// Whether the part's real arcs alone (its virtual arcs dropped) form a planar graph.
fn real_arcs_planar(p: &steinitz_dual::decompose::Part) -> bool {
    let local = |f: usize| p.faces.binary_search(&f).unwrap();
    let g = steinitz_graph::Graph::from_arcs(
        p.faces.len(),
        p.real_arcs
            .iter()
            .map(|a| (local(a.faces[0]), local(a.faces[1]))),
    );
    steinitz_graph::is_planar(&g)
}

#[test]
fn a_notch_splits_at_two_faces_sharing_two_edges() {
    steinitz_testkit::require_data!("a_notch_splits_at_two_faces_sharing_two_edges");
    let (solid, d) = openscad("fig9_notch");
    assert_eq!((d.shells.len(), d.blocks.len()), (1, 1));
    assert!(d.articulation_faces.is_empty());
    assert_eq!(d.separation_pairs, vec![[1, 5]]);
    assert_eq!(kinds(&d), [0, 1, 2]);
    // the bond holds the edges faces 1 and 5 share, and is glued to both R parts
    let bond = d.parts.iter().position(|p| p.kind == SpqrKind::P).unwrap();
    let shared = solid
        .edges()
        .iter()
        .filter(|e| e.faces == [1, 5] || e.faces == [5, 1])
        .count();
    assert!(shared >= 2);
    assert_eq!(d.parts[bond].faces, vec![1, 5]);
    assert_eq!(
        d.parts[bond].real_arcs.len() + d.parts[bond].virtual_arcs.len(),
        shared + 2
    );
    for p in d.parts.iter().filter(|p| p.kind == SpqrKind::R) {
        assert!(p.planar && p.triconnected);
        assert!(p.virtual_arcs.iter().all(|v| v.faces == [1, 5]));
    }
}

#[test]
fn faces_with_holes_are_articulation_faces() {
    steinitz_testkit::require_data!("faces_with_holes_are_articulation_faces");
    for name in ["hole_in_face", "fig1_box_on_box", "cone_on_box"] {
        let (solid, d) = openscad(name);
        assert_eq!(d.shells.len(), 1, "{name}");
        assert_eq!(d.articulation_faces, vec![1], "{name}");
        assert!(
            solid.faces()[1].loops.len() > 1,
            "{name}: face 1 has a hole"
        );
        assert_eq!(d.blocks.len(), 2, "{name}");
        assert_eq!(kinds(&d), [0, 0, 2], "{name}");
        assert!(d.separation_pairs.is_empty(), "{name}");
        assert_eq!(d.blocks[1].parent.map(|l| l.face), Some(1), "{name}");
        assert!(d.parts.iter().all(|p| p.planar && p.triconnected), "{name}");
    }
}

#[test]
fn a_cavity_gives_one_tree_per_shell() {
    steinitz_testkit::require_data!("a_cavity_gives_one_tree_per_shell");
    let (_, d) = openscad("cavity_box");
    assert_eq!(d.shells.len(), 2);
    for s in &d.shells {
        assert_eq!(s.faces.len(), 6);
        assert_eq!(s.blocks.len(), 1);
        let part = &d.parts[d.blocks[s.blocks[0]].parts[0]];
        assert_eq!(d.blocks[s.blocks[0]].parts.len(), 1);
        assert_eq!((part.kind, &part.faces), (SpqrKind::R, &s.faces));
    }
}

#[test]
fn higher_genus_gives_non_planar_r_parts() {
    steinitz_testkit::require_data!("higher_genus_gives_non_planar_r_parts");
    for (name, pair, want) in [
        ("genus1_frame", [1, 2], [0, 0, 2]),
        ("prism_cylinder", [13, 14], [0, 0, 2]),
        ("genus2_plate", [1, 2], [0, 1, 3]),
    ] {
        let (_, d) = openscad(name);
        assert_eq!((d.shells.len(), d.blocks.len()), (1, 1), "{name}");
        assert_eq!(d.separation_pairs, vec![pair], "{name}");
        assert_eq!(kinds(&d), want, "{name}");
        // the top and bottom faces (the pair) cut the outer sides from the sides of each hole; an R part with its
        // virtual arc is not planar, without it it is
        for p in d.parts.iter().filter(|p| p.kind == SpqrKind::R) {
            assert!(p.triconnected, "{name}");
            assert!(!p.planar, "{name}: {:?}", p.faces);
            assert!(real_arcs_planar(p), "{name}: {:?}", p.faces);
        }
        assert_eq!(
            d.non_planar_parts().len(),
            want[2],
            "{name}: every R part reported"
        );
    }
}

#[test]
fn the_invariants_hold_on_every_shared_solid() {
    steinitz_testkit::require_data!("the_invariants_hold_on_every_shared_solid");
    for path in steinitz_testkit::data_files("openscad", "off") {
        let name = path.display().to_string();
        decomposed(&name, &load(&path));
    }
}
