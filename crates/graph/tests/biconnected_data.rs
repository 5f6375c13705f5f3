//! Blocks, articulation points and bridges of the 200 planar graphs of
//! `graphs/planar_not3conn_random.txt` against the networkx values stored in
//! the companion JSON, and against brute force.

mod choices;
mod spqr_support;

use spqr_support::*;
use std::path::Path;
use steinitz_graph::biconnected::{
    articulation_points, biconnected_components, bridges, is_biconnected, BlockCutTree,
};

/// The graphs of `graphs/planar_not3conn_random.txt` in the shared data
/// folder `data`, each with its entry of the companion JSON.
fn load(data: &Path) -> Vec<(steinitz_graph::Graph, serde_json::Value)> {
    let graphs = data.join("graphs");
    let txt = std::fs::read_to_string(graphs.join("planar_not3conn_random.txt"))
        .expect("planar_not3conn_random.txt");
    let json: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(graphs.join("planar_not3conn_random.json"))
            .expect("planar_not3conn_random.json"),
    )
    .expect("valid JSON");
    let entries = json["graphs"].as_array().expect("graphs array").clone();
    let graphs: Vec<_> = txt.lines().map(parse_edge_list).collect();
    assert_eq!(graphs.len(), 200);
    assert_eq!(entries.len(), 200);
    graphs
        .into_iter()
        .enumerate()
        .map(|(i, g)| {
            let e = entries
                .iter()
                .find(|e| e["line"].as_u64() == Some(i as u64 + 1))
                .expect("entry for line")
                .clone();
            assert_eq!(e["n"].as_u64(), Some(g.node_count() as u64));
            assert_eq!(e["m"].as_u64(), Some(g.arc_count() as u64));
            (g, e)
        })
        .collect()
}

#[test]
fn counts_match_networkx() {
    let data = steinitz_testkit::require_data!("counts_match_networkx");
    for (line, (g, e)) in load(&data).into_iter().enumerate() {
        let line = line + 1;
        let blocks = biconnected_components(&g);
        assert_eq!(
            Some(blocks.len() as u64),
            e["biconnected_components"].as_u64(),
            "line {line}: block count"
        );
        let mut sizes: Vec<u64> = BlockCutTree::new(&g)
            .block_nodes
            .iter()
            .map(|b| b.len() as u64)
            .collect();
        sizes.sort_unstable_by(|a, b| b.cmp(a));
        let mut expected: Vec<u64> = e["biconnected_component_sizes"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap())
            .collect();
        expected.sort_unstable_by(|a, b| b.cmp(a));
        assert_eq!(sizes, expected, "line {line}: block sizes");
        let cuts = articulation_points(&g);
        let expected: Vec<usize> = e["articulation_point_list"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_u64().unwrap() as usize)
            .collect();
        assert_eq!(cuts, expected, "line {line}: articulation points");
        assert_eq!(Some(cuts.len() as u64), e["articulation_points"].as_u64());
        assert_eq!(
            Some(bridges(&g).len() as u64),
            e["bridges"].as_u64(),
            "line {line}: bridges"
        );
        let conn = e["node_connectivity"].as_u64().unwrap();
        assert_eq!(is_biconnected(&g), conn >= 2, "line {line}: biconnected");
        // Every arc is in exactly one block.
        let mut count = vec![0; g.arc_count()];
        for b in &blocks {
            for &a in b {
                count[a] += 1;
            }
        }
        assert!(count.iter().all(|&c| c == 1), "line {line}: arc cover");
    }
}

#[test]
fn counts_match_brute_force() {
    let data = steinitz_testkit::require_data!("counts_match_brute_force");
    for (line, (g, _)) in load(&data).into_iter().enumerate() {
        assert_eq!(
            articulation_points(&g),
            articulation_points_bf(&g),
            "line {}",
            line + 1
        );
        assert_eq!(
            biconnected_components(&g).len(),
            block_count_bf(&g),
            "line {}",
            line + 1
        );
    }
}
