//! Property tests: random planar graphs and multigraphs get genus-0
//! embeddings of exactly their arcs; K5 and K3,3 with extra arcs stay
//! non-planar with valid certificates; random triangulations keep their
//! canonical code under relabelling.

mod planarity_common;

use planarity_common::{random_planar, random_triangulation, Rng};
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

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn random_planar_graphs_embed(seed in any::<u64>(), n in 3usize..80, drop in 0.0f64..0.6) {
        let mut rng = Rng(seed | 1);
        let edges = random_planar(n, drop, &mut rng);
        check_planar(&Graph::from_arcs(n, edges))?;
    }

    #[test]
    fn random_planar_multigraphs_embed(seed in any::<u64>(), n in 3usize..40, extra in 0usize..20) {
        let mut rng = Rng(seed | 1);
        let edges = random_planar(n, 0.3, &mut rng);
        let mut g = Graph::from_arcs(n + 2, edges.iter().copied()); // two isolated nodes
        for _ in 0..extra {
            if rng.below(3) == 0 {
                let v = rng.below(n + 2);
                g.add_arc(v, v);
            } else if !edges.is_empty() {
                let (u, v) = edges[rng.below(edges.len())];
                if rng.below(2) == 0 { g.add_arc(u, v); } else { g.add_arc(v, u); }
            }
        }
        check_planar(&g)?;
    }

    #[test]
    fn kuratowski_graphs_with_extra_arcs_stay_nonplanar(seed in any::<u64>(), k5 in any::<bool>(), extra_nodes in 0usize..8, extra_arcs in 0usize..15, subdivide in 0usize..4) {
        let mut rng = Rng(seed | 1);
        let base: Vec<(usize, usize)> = if k5 {
            (0..5).flat_map(|u| (u + 1..5).map(move |v| (u, v))).collect()
        } else {
            (0..3).flat_map(|u| (3..6).map(move |v| (u, v))).collect()
        };
        let b = if k5 { 5 } else { 6 };
        let mut arcs = base;
        let mut n = b + extra_nodes;
        for _ in 0..subdivide {
            let i = rng.below(arcs.len());
            let (u, v) = arcs[i];
            arcs[i] = (u, n);
            arcs.push((n, v));
            n += 1;
        }
        for _ in 0..extra_arcs {
            let (u, v) = (rng.below(n), rng.below(n));
            arcs.push((u, v)); // loops and parallels allowed
        }
        // shuffle so the certificate is not simply the first arcs
        for i in (1..arcs.len()).rev() {
            arcs.swap(i, rng.below(i + 1));
        }
        let g = Graph::from_arcs(n, arcs);
        prop_assert!(!is_planar(&g));
        match planarity(&g) {
            Planarity::NonPlanar(k) => prop_assert!(verify_kuratowski(&g, &k)),
            Planarity::Planar(_) => prop_assert!(false, "non-planar graph embedded"),
        }
    }

    #[test]
    fn triangulation_codes_ignore_labels(seed in any::<u64>(), n in 4usize..40) {
        let mut rng = Rng(seed | 1);
        let edges = random_triangulation(n, 3 * n, &mut rng);
        let g = Graph::from_arcs(n, edges.iter().copied());
        let mut perm: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            perm.swap(i, rng.below(i + 1));
        }
        let h = Graph::from_arcs(n, edges.iter().rev().map(|&(u, v)| (perm[v], perm[u])));
        let c = canonical_code(&g);
        prop_assert!(c.is_some());
        prop_assert_eq!(c, canonical_code(&h));
    }
}
