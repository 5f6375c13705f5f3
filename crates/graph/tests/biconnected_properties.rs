//! Property tests: blocks and articulation points of random multigraphs
//! (with parallel arcs, self-loops, isolated nodes) equal brute force.

mod choices;
mod spqr_support;

use proptest::prelude::*;
use spqr_support::*;
use steinitz_graph::biconnected::{
    articulation_points, biconnected_components, bridges, BlockCutTree,
};
use steinitz_graph::Graph;

/// Connected multigraphs of 1 to 11 nodes (loops and parallels among their
/// arcs), with up to 2 isolated nodes and a path of 3 nodes as a second
/// component, shuffled.
fn multigraphs_in_pieces() -> impl Strategy<Value = Graph> {
    shuffled(
        (connected_graphs(1..12, 0..14, true), 0usize..3).prop_map(|(g, isolated)| {
            let n = g.node_count();
            let mut arcs: Vec<(usize, usize)> =
                g.arcs().iter().map(|a| (a.ends[0], a.ends[1])).collect();
            arcs.push((n + isolated, n + isolated + 1));
            arcs.push((n + isolated + 1, n + isolated + 2));
            Graph::from_arcs(n + isolated + 3, arcs)
        }),
    )
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(1000))]

    #[test]
    fn random_multigraphs(g in multigraphs_in_pieces()) {
        prop_assert_eq!(articulation_points(&g), articulation_points_bf(&g));
        let blocks = biconnected_components(&g);
        prop_assert_eq!(blocks.len(), block_count_bf(&g));
        // Each non-loop arc in exactly one block; loops in none.
        let mut count = vec![0; g.arc_count()];
        for b in &blocks {
            for &a in b {
                count[a] += 1;
            }
        }
        for (a, &c) in count.iter().enumerate() {
            let [u, v] = g.arc(a).ends;
            prop_assert_eq!(c, usize::from(u != v));
        }
        // Bridges by definition: removing the arc disconnects its ends.
        let bf: Vec<usize> = (0..g.arc_count())
            .filter(|&a| {
                let [u, v] = g.arc(a).ends;
                u != v && {
                    let rest = Graph::from_arcs(
                        g.node_count(),
                        g.arcs().iter().enumerate().filter(|&(b, _)| b != a).map(|(_, x)| (x.ends[0], x.ends[1])),
                    );
                    components_without(&rest, &[]) > components_without(&g, &[])
                }
            })
            .collect();
        prop_assert_eq!(bridges(&g), bf);
        let t = BlockCutTree::new(&g);
        prop_assert_eq!(t.cut_nodes, articulation_points(&g));
        // Block-cut forest: each cut node lies in >= 2 blocks, others in <= 1.
        for v in 0..g.node_count() {
            let k = t.block_nodes.iter().filter(|b| b.contains(&v)).count();
            let is_cut = t.edges.iter().any(|&(_, c)| c == v);
            prop_assert_eq!(k >= 2, is_cut);
        }
    }
}

#[test]
fn long_path_is_iterative() {
    let n = 500_000;
    let g = Graph::from_arcs(n, (1..n).map(|i| (i - 1, i)));
    assert_eq!(articulation_points(&g).len(), n - 2);
    assert_eq!(biconnected_components(&g).len(), n - 1);
}
