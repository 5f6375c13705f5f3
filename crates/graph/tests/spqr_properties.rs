//! Property tests of the SPQR tree against brute force on random
//! biconnected multigraphs (ear decompositions, glued wheels).

mod choices;
mod spqr_support;

use proptest::prelude::*;
use spqr_support::*;
use steinitz_graph::spqr::{is_triconnected, separation_pairs, spqr_tree, SpqrKind};
use steinitz_graph::Graph;
use steinitz_testkit::Rng;

/// Separation-pair facts of a simple biconnected graph checked by brute force.
fn check_separation_pairs(g: &Graph) {
    let t = spqr_tree(g).expect("biconnected");
    let pairs = separation_pairs(g);
    for &(a, b) in &pairs {
        assert!(
            separates(g, a, b),
            "virtual pair ({a}, {b}) does not separate"
        );
    }
    let long_cycle = t.nodes.len() == 1
        && t.nodes[0].kind == SpqrKind::S
        && t.nodes[0].skeleton.graph.node_count() >= 4;
    assert_eq!(
        has_separation_pair_bf(g),
        !t.edges.is_empty() || long_cycle,
        "separation pair existence"
    );
    assert_eq!(is_triconnected(g), is_triconnected_bf(g), "is_triconnected");
}

/// The simple graph under a graph.
fn simplified(g: Graph) -> Graph {
    g.simplified().0
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    #[test]
    fn ear_multigraphs_rebuild(g in shuffled(ear_graphs(2..7, 0..12, 0..3))) {
        let t = spqr_tree(&g).expect("ear decompositions are biconnected");
        validate_tree(&g, &t, 12);
    }

    #[test]
    fn glued_wheels_rebuild(g in shuffled(glued_graphs(1..7))) {
        let t = spqr_tree(&g).expect("2-sums of wheels are biconnected");
        validate_tree(&g, &t, 12);
    }

    #[test]
    fn simple_graphs_separation_pairs(
        s in shuffled(ear_graphs(3..8, 0..10, 2..3).prop_map(simplified))
    ) {
        let t = spqr_tree(&s).expect("simplification keeps biconnectivity");
        validate_tree(&s, &t, 12);
        check_separation_pairs(&s);
    }

    #[test]
    fn glued_simple_separation_pairs(s in shuffled(glued_graphs(1..4).prop_map(simplified))) {
        check_separation_pairs(&s);
    }

    #[test]
    fn block_trees_of_connected_graphs(g in connected_graphs(1..14, 0..16, true)) {
        let blocks = steinitz_graph::spqr::triconnected_components(&g);
        prop_assert_eq!(blocks.len(), steinitz_graph::biconnected::biconnected_components(&g).len());
        for b in &blocks {
            let sub = Graph::from_arcs(
                g.node_count(),
                b.arcs.iter().map(|&a| (g.arc(a).ends[0], g.arc(a).ends[1])),
            );
            validate_tree(&sub, &b.tree, 12);
        }
        // Pairs inside blocks separate the whole (simple) graph.
        let (s, _) = g.simplified();
        for (x, y) in separation_pairs(&s) {
            prop_assert!(separates(&s, x, y));
        }
    }

    #[test]
    fn is_triconnected_matches_brute_force(g in connected_graphs(1..9, 0..20, true)) {
        let expected = is_triconnected_bf(&g.simplified().0);
        prop_assert_eq!(is_triconnected(&g), expected);
        // the report reads it off the SPQR trees when the graph is simple
        prop_assert_eq!(steinitz_graph::report::report(&g).triconnected, expected);
        let (simple, _) = g.simplified();
        prop_assert_eq!(steinitz_graph::report::report(&simple).triconnected, expected);
    }
}

/// Dense simple graphs of 4 to 11 nodes (a tree and three arcs per node,
/// loops and parallels merged away): mostly one R-node, sometimes with P-
/// and S-pieces.
fn dense_simple_graphs() -> impl Strategy<Value = Graph> {
    (4usize..12, choices::picks(128))
        .prop_map(|(n, mut p)| simplified(random_connected(&mut p, n, 3 * n, false)))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn dense_random_graphs(s in dense_simple_graphs()) {
        prop_assume!(steinitz_graph::biconnected::is_biconnected(&s));
        let t = spqr_tree(&s).unwrap();
        validate_tree(&s, &t, 12);
        check_separation_pairs(&s);
    }
}

#[test]
fn large_graphs_do_not_overflow_the_stack() {
    // A long cycle with nested chords and a long ladder: deep DFS paths.
    let n = 200_000;
    let mut arcs: Vec<(usize, usize)> = (0..n).map(|i| (i, (i + 1) % n)).collect();
    for i in (0..n - 10).step_by(7) {
        arcs.push((i, i + 5));
    }
    let g = Graph::from_arcs(n, arcs);
    let t = spqr_tree(&g).unwrap();
    validate_tree(&g, &t, 0);
    let k = 100_000;
    let mut ladder = Vec::new();
    for i in 0..k {
        ladder.push((2 * i, 2 * i + 1));
        if i + 1 < k {
            ladder.push((2 * i, 2 * i + 2));
            ladder.push((2 * i + 1, 2 * i + 3));
        }
    }
    let g = Graph::from_arcs(2 * k, ladder);
    let t = spqr_tree(&g).unwrap();
    validate_tree(&g, &t, 0);
    let s = t.summary();
    assert_eq!(s.r_nodes, 0);
    assert_eq!(s.s_nodes, k - 1);
    assert_eq!(s.p_nodes, k - 2);
}

#[test]
fn generators_produce_all_node_kinds() {
    // Guards the strategies: the random trees above really mix S, P and R.
    let (mut s, mut p, mut r, mut deep) = (0, 0, 0, 0);
    for g in choices::sample(&glued_graphs(5..6), 200) {
        let sum = spqr_tree(&g).unwrap().summary();
        s += sum.s_nodes;
        p += sum.p_nodes;
        r += sum.r_nodes;
    }
    for g in choices::sample(&ear_graphs(4..5, 10..11, 2..3), 200) {
        let t = spqr_tree(&g).unwrap();
        if t.nodes.len() >= 4 {
            deep += 1;
        }
    }
    assert!(
        s > 50 && p > 50 && r > 200 && deep > 50,
        "{s} {p} {r} {deep}"
    );
}

#[test]
fn validator_rejects_broken_trees() {
    let g = random_glued(&mut Rng(11), 4);
    let t = spqr_tree(&g).unwrap();
    assert!(t.edges.len() >= 3);
    let fails = |t: steinitz_graph::spqr::SpqrTree| {
        let g = g.clone();
        std::panic::catch_unwind(move || validate_tree(&g, &t, 12)).is_err()
    };
    // Wrong kind.
    let mut bad = t.clone();
    let i = bad
        .nodes
        .iter()
        .position(|n| n.kind == SpqrKind::R)
        .unwrap();
    bad.nodes[i].kind = SpqrKind::S;
    assert!(fails(bad));
    // A real arc moved to other ends.
    let mut bad = t.clone();
    let sk = &mut bad.nodes[i].skeleton;
    let arcs: Vec<(usize, usize)> = sk
        .graph
        .arcs()
        .iter()
        .enumerate()
        .map(|(k, a)| {
            if k == 0 {
                (a.ends[1], a.ends[1] ^ 1)
            } else {
                (a.ends[0], a.ends[1])
            }
        })
        .collect();
    sk.graph = Graph::from_arcs(sk.graph.node_count(), arcs);
    assert!(fails(bad));
    // A wrong node label.
    let mut bad = t.clone();
    bad.nodes[i].skeleton.nodes.swap(0, 1);
    assert!(fails(bad));
    assert!(!fails(t));
}

#[test]
fn known_families_have_known_trees() {
    use steinitz_graph::spqr::SpqrSummary;
    let sum = |s, p, r, v| SpqrSummary {
        s_nodes: s,
        p_nodes: p,
        r_nodes: r,
        virtual_edges: v,
    };
    // K_{2,k}: one P-node with k virtual arcs, k triangles (S-nodes).
    let k = 50_000;
    let g = Graph::from_arcs(k + 2, (2..k + 2).flat_map(|x| [(0, x), (x, 1)]));
    let t = spqr_tree(&g).unwrap();
    assert_eq!(t.summary(), sum(k, 1, 0, k));
    validate_tree(&g, &t, 0);
    // K_{2,k} plus the arc (0, 1): the P-node gets one real arc too.
    let mut arcs: Vec<(usize, usize)> = g.arcs().iter().map(|a| (a.ends[0], a.ends[1])).collect();
    arcs.push((0, 1));
    let g = Graph::from_arcs(k + 2, arcs);
    assert_eq!(spqr_tree(&g).unwrap().summary(), sum(k, 1, 0, k));
    // 200 000 parallel arcs on two nodes: one P-node, no virtual arcs.
    let g = Graph::from_arcs(2, (0..200_000).map(|_| (0, 1)));
    assert_eq!(spqr_tree(&g).unwrap().summary(), sum(0, 1, 0, 0));
    // A big wheel and K_40 are rigid.
    let w = 100_000;
    let g = Graph::from_arcs(w + 1, (0..w).flat_map(|i| [(i, (i + 1) % w), (i, w)]));
    let t = spqr_tree(&g).unwrap();
    assert_eq!(t.summary(), sum(0, 0, 1, 0));
    validate_tree(&g, &t, 0);
    let g = Graph::from_arcs(40, (0..40).flat_map(|i| (i + 1..40).map(move |j| (i, j))));
    assert_eq!(spqr_tree(&g).unwrap().summary(), sum(0, 0, 1, 0));
    // A wheel with every spoke doubled: R plus one P-node per spoke.
    let w = 1000;
    let g = Graph::from_arcs(
        w + 1,
        (0..w).flat_map(|i| [(i, (i + 1) % w), (i, w), (w, i)]),
    );
    let t = spqr_tree(&g).unwrap();
    assert_eq!(t.summary(), sum(0, w, 1, w));
    validate_tree(&g, &t, 0);
    // A theta graph with subdivided paths: P-node with three S-nodes.
    let mut arcs = vec![
        (0, 2),
        (2, 3),
        (3, 1),
        (0, 4),
        (4, 1),
        (0, 5),
        (5, 6),
        (6, 7),
        (7, 1),
    ];
    let g = Graph::from_arcs(8, arcs.clone());
    assert_eq!(spqr_tree(&g).unwrap().summary(), sum(3, 1, 0, 3));
    // Plus the arc (0, 1) and a second one: still one P-node.
    arcs.push((0, 1));
    arcs.push((1, 0));
    let g = Graph::from_arcs(8, arcs);
    let t = spqr_tree(&g).unwrap();
    assert_eq!(t.summary(), sum(3, 1, 0, 3));
    validate_tree(&g, &t, 12);
}
