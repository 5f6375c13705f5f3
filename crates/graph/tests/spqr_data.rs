//! SPQR trees on the shared data: the 2-connected graphs of
//! `planar_not3conn_random` (expected separation pair really separates, the
//! tree finds one) and every plantri 3-connected planar graph and
//! triangulation (a single R-node).

mod choices;
mod spqr_support;

use spqr_support::*;
use std::path::Path;
use steinitz_graph::spqr::{
    is_triconnected, separation_pairs, spqr_tree, triconnected_components, SpqrError, SpqrKind,
};

#[test]
fn planar_not_3connected() {
    let data = steinitz_testkit::require_data!("planar_not_3connected");
    let graphs = data.join("graphs");
    let txt = std::fs::read_to_string(graphs.join("planar_not3conn_random.txt"))
        .expect("planar_not3conn_random.txt");
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(graphs.join("planar_not3conn_random.json")).expect("json"),
    )
    .expect("valid JSON");
    let entries = json["graphs"].as_array().expect("graphs");
    let mut two_connected = 0;
    for (i, line) in txt.lines().enumerate() {
        let g = parse_edge_list(line);
        let e = entries
            .iter()
            .find(|e| e["line"].as_u64() == Some(i as u64 + 1))
            .expect("entry");
        let line = i + 1;
        assert!(!is_triconnected(&g), "line {line}: not 3-connected");
        match e["node_connectivity"].as_u64().unwrap() {
            1 => {
                assert!(
                    matches!(spqr_tree(&g), Err(SpqrError::NotBiconnected(_))),
                    "line {line}: 1-connected graph must be rejected"
                );
                // Per block, every tree is valid.
                let blocks = triconnected_components(&g);
                assert_eq!(
                    Some(blocks.len() as u64),
                    e["biconnected_components"].as_u64()
                );
                for b in &blocks {
                    let sub = steinitz_graph::Graph::from_arcs(
                        g.node_count(),
                        b.arcs.iter().map(|&a| (g.arc(a).ends[0], g.arc(a).ends[1])),
                    );
                    validate_tree(&sub, &b.tree, 12);
                }
                for (x, y) in separation_pairs(&g) {
                    assert!(separates(&g, x, y), "line {line}: ({x}, {y}) separates");
                }
            }
            2 => {
                two_connected += 1;
                let ex = e["separation_pair_example"].as_array().expect("example");
                let (a, b) = (
                    ex[0].as_u64().unwrap() as usize,
                    ex[1].as_u64().unwrap() as usize,
                );
                assert!(separates(&g, a, b), "line {line}: example pair separates");
                let t = spqr_tree(&g).expect("2-connected");
                validate_tree(&g, &t, 12);
                let pairs = separation_pairs(&g);
                let long_cycle =
                    t.nodes.len() == 1 && t.nodes[0].kind == SpqrKind::S && g.node_count() >= 4;
                assert!(
                    !pairs.is_empty() || long_cycle,
                    "line {line}: the tree finds a separation pair"
                );
                for &(x, y) in &pairs {
                    assert!(separates(&g, x, y), "line {line}: ({x}, {y}) separates");
                }
                // The example pair is a virtual pair or two nodes of one S-node.
                let (lo, hi) = (a.min(b), a.max(b));
                let in_s = t.nodes.iter().any(|nd| {
                    nd.kind == SpqrKind::S
                        && nd.skeleton.nodes.contains(&a)
                        && nd.skeleton.nodes.contains(&b)
                });
                assert!(
                    pairs.contains(&(lo, hi)) || in_s,
                    "line {line}: example pair ({a}, {b}) explained by the tree"
                );
            }
            c => panic!("line {line}: unexpected connectivity {c}"),
        }
    }
    assert_eq!(two_connected, 101);
}

/// Checks every graph of the plantri file `graphs/file` of the shared data
/// folder `data` (`expected` of them) is one R-node.
fn check_plantri(data: &Path, file: &str, expected: usize) {
    let txt = std::fs::read_to_string(data.join("graphs").join(file)).expect(file);
    let mut count = 0;
    for (i, line) in txt.lines().enumerate() {
        let g = parse_plantri(line);
        assert!(is_triconnected(&g), "{file}:{}: triconnected", i + 1);
        let t = spqr_tree(&g).expect("3-connected graphs are biconnected");
        assert_eq!(t.nodes.len(), 1, "{file}:{}: one tree node", i + 1);
        assert_eq!(t.nodes[0].kind, SpqrKind::R, "{file}:{}: R-node", i + 1);
        validate_tree(&g, &t, 0);
        assert!(separation_pairs(&g).is_empty());
        count += 1;
    }
    assert_eq!(count, expected, "{file}: graph count");
}

#[test]
fn plantri_polyhedral_graphs_are_one_r_node() {
    let data = steinitz_testkit::require_data!("plantri_polyhedral_graphs_are_one_r_node");
    for (n, k) in [(4, 1), (5, 2), (6, 7), (7, 34), (8, 257), (9, 2606)] {
        check_plantri(&data, &format!("polyhedral_n{n:02}.txt"), k);
    }
}

#[test]
fn plantri_triangulations_are_one_r_node() {
    let data = steinitz_testkit::require_data!("plantri_triangulations_are_one_r_node");
    for (n, k) in [
        (4, 1),
        (5, 1),
        (6, 2),
        (7, 5),
        (8, 14),
        (9, 50),
        (10, 233),
        (11, 1249),
    ] {
        check_plantri(&data, &format!("triangulations_n{n:02}.txt"), k);
    }
}

#[test]
fn small_plantri_graphs_brute_force() {
    let data = steinitz_testkit::require_data!("small_plantri_graphs_brute_force");
    // Brute-force 3-connectivity of the R skeleton for every graph ≤ 9 nodes
    // of the smaller files (the skeleton is the graph itself).
    for file in ["polyhedral_n07.txt", "triangulations_n09.txt"] {
        let txt = std::fs::read_to_string(data.join("graphs").join(file)).expect(file);
        for line in txt.lines() {
            let g = parse_plantri(line);
            let t = spqr_tree(&g).unwrap();
            validate_tree(&g, &t, 12);
            assert!(is_triconnected_bf(&g));
        }
    }
}
