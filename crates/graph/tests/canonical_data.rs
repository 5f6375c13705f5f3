//! Canonical codes of the plantri sets: distinct within a file, as many as
//! plantri's counts, invariant under relabelling, automorphism counts
//! confirmed by brute force for small n.

mod choices;
mod spqr_support;

use spqr_support::shuffle;
use std::collections::HashSet;
use std::path::Path;
use steinitz_graph::canonical::{
    automorphism_count, canonical_code, graph_canonical_form, map_canonical, map_canonical_code,
    polyhedral_isomorphic, GRAPH_CANON_BUDGET,
};
use steinitz_graph::formats::{read_graphs, GraphRecord};
use steinitz_graph::Graph;
use steinitz_testkit::{require_data, Rng};

/// The graphs of the file `graphs/name` of the shared data folder `data`.
fn read(data: &Path, name: &str) -> Vec<GraphRecord> {
    read_graphs(&data.join("graphs").join(name)).expect(name)
}

fn counts(data: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(data.join("graphs/counts.json")).unwrap())
        .unwrap()
}

fn files() -> Vec<(String, &'static str, usize)> {
    let mut f = Vec::new();
    for n in 4..=9 {
        f.push((format!("polyhedral_n{n:02}.txt"), "polyhedral", n));
    }
    for n in 4..=11 {
        f.push((format!("triangulations_n{n:02}.txt"), "triangulations", n));
    }
    f
}

#[test]
fn codes_are_distinct_and_match_plantri_counts() {
    let data = require_data!("codes_are_distinct_and_match_plantri_counts");
    let counts = counts(&data);
    for (file, kind, n) in files() {
        let recs = read(&data, &file);
        let mut seen = HashSet::new();
        for r in &recs {
            let code = canonical_code(&r.graph).unwrap_or_else(|| panic!("{file}:{}", r.line));
            // the embedding found by the planarity test equals plantri's up to mirror
            let plantri_code = map_canonical_code(r.embedding.as_ref().unwrap(), true);
            assert_eq!(code, plantri_code, "{file}:{}", r.line);
            assert!(seen.insert(code), "{file}:{}: duplicate code", r.line);
        }
        let expected = counts[kind][n.to_string()]["count"].as_u64().unwrap();
        assert_eq!(seen.len() as u64, expected, "{file}");
    }
}

#[test]
fn relabelled_copies_get_the_same_code_and_automorphism_count() {
    let data = require_data!("relabelled_copies_get_the_same_code_and_automorphism_count");
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for (file, _, _) in files() {
        let recs = read(&data, &file);
        // every graph of the small files, a sample of the big ones
        let step = (recs.len() / 300).max(1);
        for r in recs.iter().step_by(step) {
            let h = shuffle(&r.graph, &mut rng);
            assert_eq!(
                canonical_code(&r.graph),
                canonical_code(&h),
                "{file}:{}",
                r.line
            );
            assert_eq!(automorphism_count(&r.graph), automorphism_count(&h));
            assert_eq!(polyhedral_isomorphic(&r.graph, &h), Some(true));
        }
    }
}

#[test]
fn different_graphs_are_not_isomorphic() {
    let data = require_data!("different_graphs_are_not_isomorphic");
    let recs = read(&data, "polyhedral_n07.txt");
    for (i, a) in recs.iter().enumerate() {
        for b in &recs[i + 1..] {
            assert_eq!(polyhedral_isomorphic(&a.graph, &b.graph), Some(false));
        }
    }
}

/// The number of node permutations of `g` that keep its adjacency.
fn brute_force_automorphisms(g: &Graph) -> u128 {
    let n = g.node_count();
    let mut adj = vec![vec![false; n]; n];
    for a in g.arcs() {
        adj[a.ends[0]][a.ends[1]] = true;
        adj[a.ends[1]][a.ends[0]] = true;
    }
    let mut perm: Vec<usize> = (0..n).collect();
    let mut count = 0;
    count_adjacency_keeping(n, &mut perm, &adj, &mut count);
    count
}

/// Heap's algorithm over all permutations of `perm[..k]`: adds to `count`
/// those under which the adjacency matrix `adj` stays the same.
fn count_adjacency_keeping(k: usize, perm: &mut [usize], adj: &[Vec<bool>], count: &mut u128) {
    if k == 1 {
        let n = perm.len();
        if (0..n).all(|u| (0..n).all(|v| adj[u][v] == adj[perm[u]][perm[v]])) {
            *count += 1;
        }
        return;
    }
    for i in 0..k {
        count_adjacency_keeping(k - 1, perm, adj, count);
        if k.is_multiple_of(2) {
            perm.swap(i, k - 1);
        } else {
            perm.swap(0, k - 1);
        }
    }
}

#[test]
fn automorphism_counts_agree_with_brute_force() {
    let data = require_data!("automorphism_counts_agree_with_brute_force");
    for file in [
        "polyhedral_n04.txt",
        "polyhedral_n05.txt",
        "polyhedral_n06.txt",
        "polyhedral_n07.txt",
        "triangulations_n07.txt",
        "triangulations_n08.txt",
    ] {
        for r in read(&data, file) {
            assert_eq!(
                automorphism_count(&r.graph),
                Some(brute_force_automorphisms(&r.graph)),
                "{file}:{}",
                r.line
            );
            // orientation-preserving ones alone: half, or all for chiral maps
            let rot = map_canonical(r.embedding.as_ref().unwrap(), false).automorphisms;
            let all = automorphism_count(&r.graph).unwrap();
            assert!(rot == all || 2 * rot == all, "{file}:{}", r.line);
        }
    }
}

#[test]
fn general_canonical_form_separates_plantri_classes_and_ignores_labels() {
    let data = require_data!("general_canonical_form_separates_plantri_classes_and_ignores_labels");
    let mut rng = Rng(12345);
    for file in ["polyhedral_n08.txt", "triangulations_n10.txt"] {
        let recs = read(&data, file);
        let mut seen = HashSet::new();
        for r in &recs {
            let c = graph_canonical_form(&r.graph, GRAPH_CANON_BUDGET).unwrap();
            let h = shuffle(&r.graph, &mut rng);
            assert_eq!(c, graph_canonical_form(&h, GRAPH_CANON_BUDGET).unwrap());
            assert!(seen.insert(c), "{file}:{}", r.line);
        }
    }
}

#[test]
fn general_canonical_form_on_not_3_connected_graphs() {
    let data = require_data!("general_canonical_form_on_not_3_connected_graphs");
    let mut rng = Rng(777);
    let recs = read(&data, "planar_not3conn_random.txt");
    for r in &recs {
        assert!(canonical_code(&r.graph).is_none());
        let c = graph_canonical_form(&r.graph, GRAPH_CANON_BUDGET).unwrap();
        for _ in 0..2 {
            let h = shuffle(&r.graph, &mut rng);
            assert_eq!(
                c,
                graph_canonical_form(&h, GRAPH_CANON_BUDGET).unwrap(),
                "line {}",
                r.line
            );
        }
    }
}

#[test]
fn dual_of_dual_is_the_same_map() {
    let data = require_data!("dual_of_dual_is_the_same_map");
    for file in ["polyhedral_n08.txt", "triangulations_n10.txt"] {
        for r in read(&data, file) {
            let e = r.embedding.as_ref().unwrap();
            let d = e.dual();
            let faces = e.faces().len();
            assert_eq!(d.graph.node_count(), faces);
            assert_eq!(d.graph.arc_count(), r.graph.arc_count());
            assert_eq!(d.embedding.euler_genus(), 0);
            assert_eq!(d.embedding.faces().len(), r.graph.node_count());
            // primal arc a crosses dual arc a, between the faces of its two darts
            for a in 0..r.graph.arc_count() {
                let da = d.arc_of_primal[a];
                let ends = d.graph.arc(da).ends;
                assert_eq!(ends, [d.face_of_dart[2 * a], d.face_of_dart[2 * a + 1]]);
            }
            // the dual of a polyhedral graph is polyhedral; a triangulation's is cubic
            assert!(canonical_code(&d.graph).is_some(), "{file}:{}", r.line);
            if file.starts_with("triangulations") {
                assert!((0..faces).all(|f| d.graph.degree(f) == 3));
            }
            let dd = d.embedding.dual();
            assert_eq!(
                map_canonical_code(&dd.embedding, false),
                map_canonical_code(e, false),
                "{file}:{}",
                r.line
            );
        }
    }
}
