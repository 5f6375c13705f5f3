//! Planarity, embeddings and Kuratowski certificates on the shared data set.

use std::path::Path;
use steinitz_graph::formats::read_graphs;
use steinitz_graph::planarity::{
    is_planar, is_polyhedral, planarity, polyhedral_check, verify_kuratowski, KuratowskiKind,
    NotPolyhedral, Planarity,
};
use steinitz_graph::Graph;

mod choices;
mod spqr_support;

/// The graphs of the file `graphs/name` of the shared data folder `data`.
fn read(data: &Path, name: &str) -> Vec<steinitz_graph::formats::GraphRecord> {
    read_graphs(&data.join("graphs").join(name)).expect(name)
}

/// The `graphs` array of the JSON file `graphs/name` of the shared data folder `data`.
fn json_graphs(data: &Path, name: &str) -> Vec<serde_json::Value> {
    let text = std::fs::read_to_string(data.join("graphs").join(name)).expect(name);
    let json: serde_json::Value = serde_json::from_str(&text).expect(name);
    json["graphs"].as_array().expect("a graphs array").clone()
}

fn assert_planar_embedding(g: &Graph, what: &str) {
    match planarity(g) {
        Planarity::Planar(e) => {
            assert!(e.matches_graph(g), "{what}: embedding uses other arcs");
            assert_eq!(e.euler_genus(), 0, "{what}: embedding not genus 0");
        }
        Planarity::NonPlanar(k) => panic!("{what}: reported non-planar ({:?})", k.kind),
    }
}

#[test]
fn plantri_sets_are_polyhedral_with_genus_zero_embeddings() {
    let data =
        steinitz_testkit::require_data!("plantri_sets_are_polyhedral_with_genus_zero_embeddings");
    let mut files = Vec::new();
    for n in 4..=9 {
        files.push(format!("polyhedral_n{n:02}.txt"));
    }
    for n in 4..=11 {
        files.push(format!("triangulations_n{n:02}.txt"));
    }
    for f in files {
        let recs = read(&data, &f);
        assert!(!recs.is_empty());
        for r in &recs {
            let what = format!("{f}:{}", r.line);
            let e = r.embedding.as_ref().expect("plantri carries a rotation");
            assert_eq!(e.euler_genus(), 0, "{what}: plantri rotation not genus 0");
            assert_planar_embedding(&r.graph, &what);
            assert!(is_polyhedral(&r.graph), "{what}: not polyhedral");
            if f.starts_with("triangulations") {
                let n = r.graph.node_count();
                assert_eq!(r.graph.arc_count(), 3 * n - 6, "{what}");
            }
        }
    }
}

#[test]
fn nonplanar_random_graphs_get_verified_certificates() {
    let data = steinitz_testkit::require_data!("nonplanar_random_graphs_get_verified_certificates");
    let recs = read(&data, "nonplanar_random.txt");
    assert_eq!(recs.len(), 200);
    let entries = json_graphs(&data, "nonplanar_random.json");
    assert_eq!(entries.len(), 200);
    let mut same_kind = 0;
    for (r, entry) in recs.iter().zip(&entries) {
        assert_eq!(entry["line"].as_u64(), Some(r.line as u64));
        assert_eq!(entry["n"].as_u64(), Some(r.graph.node_count() as u64));
        assert!(!is_planar(&r.graph), "line {}", r.line);
        let Planarity::NonPlanar(k) = planarity(&r.graph) else {
            panic!("line {} reported planar", r.line)
        };
        assert!(
            verify_kuratowski(&r.graph, &k),
            "line {}: bad certificate",
            r.line
        );
        let kind = match k.kind {
            KuratowskiKind::K5 => "K5",
            KuratowskiKind::K33 => "K33",
        };
        if Some(kind) == entry["kuratowski_subgraph"].as_str() {
            same_kind += 1;
        }
    }
    // a different valid certificate is fine; report how often the type agrees
    eprintln!("Kuratowski type agrees with networkx on {same_kind}/200");
}

#[test]
fn planar_not3conn_random_graphs_are_planar_not_polyhedral() {
    let data =
        steinitz_testkit::require_data!("planar_not3conn_random_graphs_are_planar_not_polyhedral");
    let recs = read(&data, "planar_not3conn_random.txt");
    assert_eq!(recs.len(), 200);
    for r in &recs {
        let what = format!("planar_not3conn_random.txt:{}", r.line);
        assert_planar_embedding(&r.graph, &what);
        assert!(
            !is_polyhedral(&r.graph),
            "{what}: not 3-connected yet polyhedral"
        );
        // the reason names nodes whose removal really disconnects the graph
        let cut: Vec<usize> = match polyhedral_check(&r.graph) {
            Err(NotPolyhedral::ArticulationPoint(v)) => vec![v],
            Err(NotPolyhedral::SeparationPair(u, v)) => vec![u, v],
            other => panic!("{what}: {other:?}"),
        };
        assert!(
            spqr_support::components_without(&r.graph, &cut) > 1,
            "{what}: still connected without {cut:?}"
        );
    }
}

#[test]
fn polyhedral_check_names_what_is_in_the_way() {
    use NotPolyhedral::*;
    let k = |n: usize, arcs: &[(usize, usize)]| {
        polyhedral_check(&Graph::from_arcs(n, arcs.iter().copied()))
    };
    let k4 = [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)];
    assert_eq!(k(4, &k4), Ok(()));
    assert_eq!(k(3, &[(0, 1), (1, 2), (2, 0)]), Err(TooFewNodes(3)));
    assert_eq!(k(4, &[k4.as_slice(), &[(2, 2)]].concat()), Err(Loop(2)));
    assert_eq!(
        k(4, &[k4.as_slice(), &[(3, 1)]].concat()),
        Err(ParallelArcs(1, 3))
    );
    // K4 and a separate triangle
    let apart = [k4.as_slice(), &[(4, 5), (5, 6), (6, 4)]].concat();
    assert_eq!(k(7, &apart), Err(Disconnected(4)));
    // two K4 sharing node 3
    let shared = [
        k4.as_slice(),
        &[(3, 4), (3, 5), (3, 6), (4, 5), (4, 6), (5, 6)],
    ]
    .concat();
    assert_eq!(k(7, &shared), Err(ArticulationPoint(3)));
    // a 5-cycle: split by node 0 and a node not next to it
    let Err(SeparationPair(0, w)) = k(5, &[(0, 1), (1, 2), (2, 3), (3, 4), (4, 0)]) else {
        panic!("a cycle has separation pairs")
    };
    assert!(w == 2 || w == 3);
    // two K4 glued along the edge 2-3
    let glued = [k4.as_slice(), &[(2, 4), (3, 4), (2, 5), (3, 5), (4, 5)]].concat();
    assert_eq!(k(6, &glued), Err(SeparationPair(2, 3)));
    // K3,3 and K5 are 3-connected, not planar
    let k33: Vec<(usize, usize)> = (0..3).flat_map(|u| (3..6).map(move |v| (u, v))).collect();
    assert_eq!(k(6, &k33), Err(NotPlanar));
    let k5: Vec<(usize, usize)> = (0..5)
        .flat_map(|u| (u + 1..5).map(move |v| (u, v)))
        .collect();
    assert_eq!(k(5, &k5), Err(NotPlanar));
}

#[test]
fn reports_match_networkx_facts_for_not_3_connected_graphs() {
    use steinitz_graph::report::report;
    let data =
        steinitz_testkit::require_data!("reports_match_networkx_facts_for_not_3_connected_graphs");
    let recs = read(&data, "planar_not3conn_random.txt");
    for (r, entry) in recs
        .iter()
        .zip(&json_graphs(&data, "planar_not3conn_random.json"))
    {
        let rep = report(&r.graph);
        let what = format!("planar_not3conn_random.txt:{}", r.line);
        assert!(rep.planar && !rep.polyhedral && !rep.triconnected, "{what}");
        assert_eq!(
            rep.articulation_points as u64,
            entry["articulation_points"].as_u64().unwrap(),
            "{what}"
        );
        assert_eq!(
            rep.biconnected_components as u64,
            entry["biconnected_components"].as_u64().unwrap(),
            "{what}"
        );
        let conn = entry["node_connectivity"].as_u64().unwrap();
        assert_eq!(rep.biconnected, conn == 2, "{what}");
        if conn == 2 {
            assert!(rep.separation_pairs >= 1 || rep.spqr.s_nodes >= 1, "{what}");
        }
        assert!(rep.canonical.is_some(), "{what}: {:?}", rep.notes);
        assert_eq!(
            rep.faces,
            Some(r.graph.arc_count() + 2 - r.graph.node_count())
        );
    }
}
