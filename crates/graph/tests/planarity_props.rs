//! Property tests: random planar graphs and multigraphs get genus-0
//! embeddings of exactly their arcs; K5 and K3,3 with extra arcs stay
//! non-planar with valid certificates; random triangulations keep their
//! canonical code under relabelling.

mod choices;
mod planarity_common;

use choices::{picks, Choices};
use planarity_common::{random_planar, random_triangulation};
use proptest::prelude::*;
use steinitz_graph::canonical::canonical_code;
use steinitz_graph::planarity::{is_planar, planarity, verify_kuratowski, Planarity};
use steinitz_graph::Graph;

fn check_planar(g: &Graph) -> Result<(), TestCaseError> {
    prop_assert!(is_planar(g));
    match planarity(g) {
        Planarity::Planar(e) => {
            prop_assert!(e.matches_graph(g));
            prop_assert_eq!(e.euler_genus(), 0);
        }
        Planarity::NonPlanar(k) => prop_assert!(false, "planar graph rejected: {:?}", k.kind),
    }
    Ok(())
}

/// Random planar graphs of 3 to 79 nodes: triangulations with up to 60 % of
/// their edges dropped.
fn planar_graphs() -> impl Strategy<Value = Graph> {
    (3usize..80, 0.0f64..0.6, picks(8 * 80))
        .prop_map(|(n, drop, mut p)| Graph::from_arcs(n, random_planar(n, drop, &mut p)))
}

/// Random planar multigraphs: a planar graph of 3 to 39 nodes, two isolated
/// nodes, and up to 19 loops and parallel arcs (both orientations).
fn planar_multigraphs() -> impl Strategy<Value = Graph> {
    (3usize..40, 0usize..20, picks(8 * 40 + 3 * 20)).prop_map(|(n, extra, mut p)| {
        let edges = random_planar(n, 0.3, &mut p);
        let mut g = Graph::from_arcs(n + 2, edges.iter().copied()); // two isolated nodes
        for _ in 0..extra {
            if p.below(3) == 0 {
                let v = p.below(n + 2);
                g.add_arc(v, v);
            } else if !edges.is_empty() {
                let (u, v) = edges[p.below(edges.len())];
                if p.below(2) == 0 {
                    g.add_arc(u, v);
                } else {
                    g.add_arc(v, u);
                }
            }
        }
        g
    })
}

/// K5 or K3,3 with up to 7 extra nodes, up to 3 of its arcs subdivided and up
/// to 14 arbitrary arcs added (loops and parallels among them), the arcs
/// shuffled so that the certificate is not simply the first ones.
fn kuratowski_graphs_with_extra_arcs() -> impl Strategy<Value = Graph> {
    (any::<bool>(), 0usize..8, 0usize..15, 0usize..4, picks(128)).prop_map(
        |(k5, extra_nodes, extra_arcs, subdivide, mut p)| {
            let base: Vec<(usize, usize)> = if k5 {
                (0..5)
                    .flat_map(|u| (u + 1..5).map(move |v| (u, v)))
                    .collect()
            } else {
                (0..3).flat_map(|u| (3..6).map(move |v| (u, v))).collect()
            };
            let b = if k5 { 5 } else { 6 };
            let mut arcs = base;
            let mut n = b + extra_nodes;
            for _ in 0..subdivide {
                let i = p.below(arcs.len());
                let (u, v) = arcs[i];
                arcs[i] = (u, n);
                arcs.push((n, v));
                n += 1;
            }
            for _ in 0..extra_arcs {
                let (u, v) = (p.below(n), p.below(n));
                arcs.push((u, v)); // loops and parallels allowed
            }
            for i in (1..arcs.len()).rev() {
                arcs.swap(i, p.below(i + 1));
            }
            Graph::from_arcs(n, arcs)
        },
    )
}

/// A random triangulation of 4 to 39 nodes and a copy with its nodes
/// permuted and its arcs reversed in order and orientation.
fn relabelled_triangulations() -> impl Strategy<Value = (Graph, Graph)> {
    (4usize..40, picks(8 * 40)).prop_map(|(n, mut p)| {
        let edges = random_triangulation(n, 3 * n, &mut p);
        let g = Graph::from_arcs(n, edges.iter().copied());
        let mut perm: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            perm.swap(i, p.below(i + 1));
        }
        let h = Graph::from_arcs(n, edges.iter().rev().map(|&(u, v)| (perm[v], perm[u])));
        (g, h)
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn random_planar_graphs_embed(g in planar_graphs()) {
        check_planar(&g)?;
    }

    #[test]
    fn random_planar_multigraphs_embed(g in planar_multigraphs()) {
        check_planar(&g)?;
    }

    #[test]
    fn kuratowski_graphs_with_extra_arcs_stay_nonplanar(g in kuratowski_graphs_with_extra_arcs()) {
        prop_assert!(!is_planar(&g));
        match planarity(&g) {
            Planarity::NonPlanar(k) => prop_assert!(verify_kuratowski(&g, &k)),
            Planarity::Planar(_) => prop_assert!(false, "non-planar graph embedded"),
        }
    }

    #[test]
    fn triangulation_codes_ignore_labels((g, h) in relabelled_triangulations()) {
        let c = canonical_code(&g);
        prop_assert!(c.is_some());
        prop_assert_eq!(c, canonical_code(&h));
    }
}
