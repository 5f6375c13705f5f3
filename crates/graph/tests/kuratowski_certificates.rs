//! Kuratowski certificates where the deletion has to work for them: long
//! subdivided paths, a shorter alternative path the result must take, grids
//! whose certificates run along the border, and random planar graphs with a
//! few crossing edges added.

mod planarity_common;

use planarity_common::{grid_with_corner_chords, random_triangulation, subdivided_kuratowski, Rng};
use steinitz_graph::planarity::{
    planarity, verify_kuratowski, Kuratowski, KuratowskiKind, Planarity,
};
use steinitz_graph::Graph;

fn certificate(g: &Graph) -> Kuratowski {
    match planarity(g) {
        Planarity::NonPlanar(k) => {
            assert!(
                verify_kuratowski(g, &k),
                "the certificate is not a Kuratowski subdivision"
            );
            k
        }
        Planarity::Planar(_) => panic!("a non-planar graph was embedded"),
    }
}

#[test]
fn long_subdivisions_are_their_own_certificates() {
    for (k5, kind) in [(true, KuratowskiKind::K5), (false, KuratowskiKind::K33)] {
        let (n, edges) = subdivided_kuratowski(k5, 500);
        let g = Graph::from_arcs(n, edges);
        let k = certificate(&g);
        assert_eq!(k.kind, kind);
        assert_eq!(
            k.arcs.len(),
            g.arc_count(),
            "every arc of a subdivision is needed"
        );
    }
}

#[test]
fn certificates_take_the_shortest_paths_the_others_allow() {
    // K5 with 30-arc paths, plus a second, two-arc path between nodes 0 and 1
    let (n, mut edges) = subdivided_kuratowski(true, 30);
    edges.push((0, n));
    edges.push((n, 1));
    let g = Graph::from_arcs(n + 1, edges);
    let k = certificate(&g);
    assert_eq!(k.kind, KuratowskiKind::K5);
    assert_eq!(k.branch_nodes, vec![0, 1, 2, 3, 4]);
    // nine paths of 30 arcs and the shortcut instead of the tenth
    assert_eq!(k.arcs.len(), 9 * 30 + 2);
}

#[test]
fn grids_with_crossing_corner_chords() {
    for (w, h) in [(3, 3), (4, 4), (5, 3), (12, 9), (40, 40)] {
        let (n, edges) = grid_with_corner_chords(w, h);
        let g = Graph::from_arcs(n, edges);
        let k = certificate(&g);
        let chords = [g.arc_count() - 2, g.arc_count() - 1];
        assert!(
            chords.iter().all(|c| k.arcs.contains(c)),
            "{w}×{h}: both chords are needed"
        );
    }
}

#[test]
fn random_planar_graphs_with_crossing_edges() {
    let mut rng = Rng(0x6b75_7261);
    for round in 0..20 {
        let n = 50 + rng.below(2000);
        let mut edges = random_triangulation(n, n, &mut rng);
        // a triangulation takes no further edge without a crossing
        let mut present: std::collections::HashSet<(usize, usize)> =
            edges.iter().copied().collect();
        let mut added = 0;
        while added < 1 + round % 4 {
            let (u, v) = (rng.below(n), rng.below(n));
            if u != v && present.insert((u.min(v), u.max(v))) {
                edges.push((u.min(v), u.max(v)));
                added += 1;
            }
        }
        certificate(&Graph::from_arcs(n, edges));
    }
}
