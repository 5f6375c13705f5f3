//! Kuratowski certificates where the deletion has to work for them: long
//! subdivided paths, a shorter alternative path the result must take, grids
//! whose certificates run along the border, and random planar graphs with a
//! few crossing edges added.

mod choices;
mod planarity_common;

use choices::picks;
use planarity_common::{grid_with_corner_chords, random_triangulation, subdivided_kuratowski};
use proptest::prelude::*;
use proptest::sample::Index;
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

/// The most nodes of the triangulations below.
const MAX_NODES: usize = 2050;

/// A random triangulation of 50 to 2049 nodes with 1 to 4 edges added: a
/// triangulation takes no further edge without a crossing. Each added edge
/// joins the first node from the chosen one on that is not joined to all
/// others to one of the nodes it is not joined to.
fn triangulations_with_crossing_edges() -> impl Strategy<Value = Graph> {
    (
        50usize..MAX_NODES,
        picks(3 * MAX_NODES),
        proptest::collection::vec(any::<(Index, Index)>(), 1..=4),
    )
        .prop_map(|(n, mut p, added)| {
            let mut edges = random_triangulation(n, n, &mut p);
            let mut present: std::collections::HashSet<(usize, usize)> =
                edges.iter().copied().collect();
            for (from, to) in added {
                let (u, others) = (0..n)
                    .map(|k| (from.index(n) + k) % n)
                    .find_map(|u| {
                        let others: Vec<usize> = (0..n)
                            .filter(|&v| v != u && !present.contains(&(u.min(v), u.max(v))))
                            .collect();
                        (!others.is_empty()).then_some((u, others))
                    })
                    .expect("a planar graph of 5 or more nodes has two nodes not joined");
                let v = others[to.index(others.len())];
                present.insert((u.min(v), u.max(v)));
                edges.push((u.min(v), u.max(v)));
            }
            Graph::from_arcs(n, edges)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20))]

    #[test]
    fn random_planar_graphs_with_crossing_edges(g in triangulations_with_crossing_edges()) {
        certificate(&g);
    }
}
