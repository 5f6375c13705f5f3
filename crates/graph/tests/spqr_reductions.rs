//! Series and parallel reductions: the arc sets partition the input, the
//! fixed point has no series node and no parallel arcs, every reduced arc
//! stands for a connected piece between its ends, and a biconnected graph
//! reduces to one arc exactly when its SPQR tree has no R-node.

mod choices;
mod spqr_support;

use proptest::prelude::*;
use spqr_support::*;
use steinitz_graph::reduce::{parallel_reduce, series_parallel_reduce, series_reduce, Reduction};
use steinitz_graph::spqr::spqr_tree;
use steinitz_graph::Graph;

/// Invariants every reduction result satisfies.
fn check_common(g: &Graph, r: &Reduction) {
    assert_eq!(r.graph.node_count(), g.node_count());
    assert_eq!(r.graph.arc_count(), r.arc_sets.len());
    let mut owner = vec![usize::MAX; g.arc_count()];
    for (i, set) in r.arc_sets.iter().enumerate() {
        assert!(!set.is_empty());
        assert!(set.windows(2).all(|w| w[0] < w[1]), "sets sorted");
        for &a in set {
            assert_eq!(owner[a], usize::MAX, "arc {a} in two sets");
            owner[a] = i;
        }
    }
    assert!(owner.iter().all(|&o| o != usize::MAX), "every arc in a set");
    let mut removed = vec![false; g.node_count()];
    for &x in &r.removed_nodes {
        removed[x] = true;
        assert_eq!(r.graph.degree(x), 0, "removed node {x} still has arcs");
    }
    // Each reduced arc: its original arcs connect its two ends, and every
    // other node they touch was removed (and is touched by no other set).
    for (i, set) in r.arc_sets.iter().enumerate() {
        let [u, v] = r.graph.arc(i).ends;
        let sub = Graph::from_arcs(
            g.node_count(),
            set.iter().map(|&a| (g.arc(a).ends[0], g.arc(a).ends[1])),
        );
        let mut seen = vec![false; g.node_count()];
        seen[u] = true;
        let mut stack = vec![u];
        while let Some(x) = stack.pop() {
            for y in sub.neighbours(x) {
                if !seen[y] {
                    seen[y] = true;
                    stack.push(y);
                }
            }
        }
        assert!(seen[v], "set {i} does not join its ends");
        for &a in set {
            for x in g.arc(a).ends {
                assert!(x == u || x == v || removed[x], "inner node {x} not removed");
            }
        }
    }
    // Arcs in increasing order of their smallest original arc.
    assert!(r.arc_sets.windows(2).all(|w| w[0][0] < w[1][0]));
}

/// A series node: degree 2, its two arcs lead to two distinct other nodes.
fn has_series_node(g: &Graph) -> bool {
    (0..g.node_count()).any(|x| {
        g.degree(x) == 2 && {
            let ns: Vec<usize> = g.neighbours(x).collect();
            ns[0] != x && ns[1] != x && ns[0] != ns[1]
        }
    })
}

fn has_parallel(g: &Graph) -> bool {
    let mut pairs: Vec<(usize, usize)> = g
        .arcs()
        .iter()
        .map(|a| (a.ends[0].min(a.ends[1]), a.ends[0].max(a.ends[1])))
        .collect();
    pairs.sort_unstable();
    pairs.windows(2).any(|w| w[0] == w[1])
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    #[test]
    fn reductions_on_random_graphs(g in connected_graphs(1..12, 0..14, true)) {
        let s = series_reduce(&g);
        check_common(&g, &s);
        prop_assert!(!has_series_node(&s.graph));
        // Series sets are paths: arcs = inner nodes + 1.
        for set in &s.arc_sets {
            let inner = set.len() - 1;
            prop_assert!(inner <= s.removed_nodes.len());
        }
        let p = parallel_reduce(&g);
        check_common(&g, &p);
        prop_assert!(!has_parallel(&p.graph));
        prop_assert!(p.removed_nodes.is_empty());
        let sp = series_parallel_reduce(&g);
        check_common(&g, &sp);
        prop_assert!(!has_series_node(&sp.graph));
        prop_assert!(!has_parallel(&sp.graph));
    }

    #[test]
    fn series_parallel_iff_no_r_node(
        g in shuffled(prop_oneof![glued_graphs(1..5), ear_graphs(2..7, 0..10, 2..3)])
    ) {
        let t = spqr_tree(&g).unwrap();
        let r = series_parallel_reduce(&g);
        check_common(&g, &r);
        let no_r = t.summary().r_nodes == 0;
        prop_assert_eq!(r.graph.arc_count() == 1, no_r);
    }
}
