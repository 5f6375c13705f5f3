//! Counting plane embeddings and Whitney uniqueness, against counting the
//! genus-0 rotation systems one by one on small graphs (multigraphs with
//! loops, disconnected ones) and on the shared data set.

mod choices;

use proptest::prelude::*;
use std::path::Path;
use steinitz_graph::embedding::dart;
use steinitz_graph::formats::read_graphs;
use steinitz_graph::{embedding_count, has_unique_embedding, Embedding, Graph};

/// The graphs of the shared data file `graphs/name`.
fn read(data: &Path, name: &str) -> Vec<steinitz_graph::GraphRecord> {
    read_graphs(&data.join("graphs").join(name)).expect(name)
}

/// The darts leaving every node.
fn darts_at(g: &Graph) -> Vec<Vec<usize>> {
    let mut at = vec![Vec::new(); g.node_count()];
    for (a, arc) in g.arcs().iter().enumerate() {
        at[arc.ends[0]].push(dart(a, 0));
        at[arc.ends[1]].push(dart(a, 1));
    }
    at
}

/// How many rotation systems of `g` there are in all, Π (deg − 1)!
/// (saturating).
fn rotation_systems(g: &Graph) -> u64 {
    darts_at(g)
        .iter()
        .flat_map(|d| 1..d.len().max(1) as u64)
        .fold(1, u64::saturating_mul)
}

/// Every cyclic order of `items` with `items[0]` first.
fn cyclic_orders(items: &[usize]) -> Vec<Vec<usize>> {
    fn permute(rest: &mut Vec<usize>, k: usize, out: &mut Vec<Vec<usize>>, first: usize) {
        if k == rest.len() {
            let mut v = vec![first];
            v.extend_from_slice(rest);
            out.push(v);
            return;
        }
        for i in k..rest.len() {
            rest.swap(k, i);
            permute(rest, k + 1, out, first);
            rest.swap(k, i);
        }
    }
    match items {
        [] => vec![Vec::new()],
        [first, rest @ ..] => {
            let mut out = Vec::new();
            permute(&mut rest.to_vec(), 0, &mut out, *first);
            out
        }
    }
}

/// The number of rotation systems of `g` with Euler genus 0, one by one.
fn plane_rotation_systems(g: &Graph) -> u64 {
    let orders: Vec<Vec<Vec<usize>>> = darts_at(g).iter().map(|d| cyclic_orders(d)).collect();
    let mut pick = vec![0usize; orders.len()];
    let mut count = 0;
    loop {
        let rotation = pick
            .iter()
            .zip(&orders)
            .map(|(&i, o)| o[i].clone())
            .collect();
        let e = Embedding::new(g, rotation).expect("every dart once");
        count += u64::from(e.is_planar());
        // next combination
        let mut v = 0;
        loop {
            if v == pick.len() {
                return count;
            }
            pick[v] += 1;
            if pick[v] < orders[v].len() {
                break;
            }
            pick[v] = 0;
            v += 1;
        }
    }
}

/// The subgraph of each connected component (nodes renumbered).
fn component_graphs(g: &Graph) -> Vec<Graph> {
    let (component, count) = g.components();
    let mut local = vec![0; g.node_count()];
    let mut sizes = vec![0; count];
    for (v, &c) in component.iter().enumerate() {
        local[v] = sizes[c];
        sizes[c] += 1;
    }
    let mut parts: Vec<Graph> = sizes.iter().map(|&s| Graph::new(s)).collect();
    for a in g.arcs() {
        let c = component[a.ends[0]];
        parts[c].add_arc(local[a.ends[0]], local[a.ends[1]]);
    }
    parts
}

fn check_against_enumeration(g: &Graph, what: &str) {
    let plane = plane_rotation_systems(g);
    match embedding_count(g) {
        None => assert_eq!(plane, 0, "{what}: called non-planar"),
        Some(c) => assert_eq!(c.to_string(), plane.to_string(), "{what}: count"),
    }
    let unique = plane > 0
        && component_graphs(g)
            .iter()
            .all(|p| plane_rotation_systems(p) <= 2);
    assert_eq!(
        has_unique_embedding(g),
        (plane > 0).then_some(unique),
        "{what}: uniqueness"
    );
}

/// Multigraphs of 1 to 7 nodes and up to 10 arcs, about one in eight a
/// loop, with at most 40 000 rotation systems to go through.
fn small_multigraphs() -> impl Strategy<Value = Graph> {
    (1usize..8)
        .prop_flat_map(|n| {
            (
                Just(n),
                proptest::collection::vec((0..n, 0..n, 0u8..8), 0..11),
            )
        })
        .prop_map(|(n, arcs)| {
            // mostly simple arcs, some loops
            Graph::from_arcs(
                n,
                arcs.into_iter()
                    .map(|(u, v, l)| (u, if l == 0 { u } else { v })),
            )
        })
        .prop_filter("too many rotation systems to enumerate", |g| {
            rotation_systems(g) <= 40_000
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(600))]

    #[test]
    fn counts_match_enumeration_on_small_multigraphs(g in small_multigraphs()) {
        check_against_enumeration(&g, &format!("{:?}", g.arcs()));
    }
}

/// The graphs above have unique embeddings and several ones alike (small
/// random graphs are rarely non-planar: see `non_planar_multigraphs`).
#[test]
fn small_multigraphs_embed_uniquely_and_not() {
    let (mut non_planar, mut unique, mut many) = (0, 0, 0);
    for g in choices::sample(&small_multigraphs(), 600) {
        match has_unique_embedding(&g) {
            None => non_planar += 1,
            Some(true) => unique += 1,
            Some(false) => many += 1,
        }
    }
    assert!(unique > 50 && many > 50, "{non_planar} {unique} {many}");
}

#[test]
fn non_planar_multigraphs() {
    let k33: Vec<(usize, usize)> = (0..3).flat_map(|u| (3..6).map(move |v| (u, v))).collect();
    let mut with_loop_and_parallel = Graph::from_arcs(6, k33.iter().copied());
    with_loop_and_parallel.add_arc(0, 0);
    with_loop_and_parallel.add_arc(0, 3);
    let k5 = Graph::from_arcs(5, (0..5).flat_map(|u| (u + 1..5).map(move |v| (u, v))));
    for (g, what) in [
        (&with_loop_and_parallel, "K3,3 + loop + parallel arc"),
        (&k5, "K5"),
    ] {
        assert_eq!(plane_rotation_systems(g), 0, "{what}");
        check_against_enumeration(g, what);
    }
}

#[test]
fn known_graphs() {
    let cycle = Graph::from_arcs(5, (0..5).map(|i| (i, (i + 1) % 5)));
    let k4 = Graph::from_arcs(4, [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]);
    let star4 = Graph::from_arcs(5, (1..5).map(|i| (0, i)));
    // two triangles sharing node 0: each can hold the other on either side
    let bowtie = Graph::from_arcs(5, [(0, 1), (1, 2), (2, 0), (0, 3), (3, 4), (4, 0)]);
    // three paths of length 2 between 0 and 1
    let theta = Graph::from_arcs(5, [(0, 2), (2, 1), (0, 3), (3, 1), (0, 4), (4, 1)]);
    let bond5 = Graph::from_arcs(2, [(0, 1); 5]);
    for (g, count, unique) in [
        (&cycle, 1u32, true),
        (&k4, 2, true),
        (&star4, 6, false),
        (&bowtie, 4, false),
        (&theta, 2, true),
        (&bond5, 24, false),
    ] {
        assert_eq!(
            embedding_count(g).map(|c| c.to_string()),
            Some(count.to_string())
        );
        assert_eq!(has_unique_embedding(g), Some(unique));
    }
    let k5 = Graph::from_arcs(5, (0..5).flat_map(|u| (u + 1..5).map(move |v| (u, v))));
    assert_eq!(embedding_count(&k5), None);
    assert_eq!(has_unique_embedding(&k5), None);
    // a bond of 30 arcs: 29!, past 64 bits
    let big = Graph::from_arcs(2, [(0, 1); 30]);
    let want = "8841761993739701954543616000000";
    assert_eq!(
        embedding_count(&big).map(|c| c.to_string()).as_deref(),
        Some(want)
    );
}

#[test]
fn polyhedral_graphs_have_one_embedding_up_to_mirror() {
    let data = steinitz_testkit::require_data!("polyhedral_graphs_have_one_embedding_up_to_mirror");
    for name in ["polyhedral_n07.txt", "triangulations_n09.txt"] {
        let recs = read(&data, name);
        assert!(!recs.is_empty());
        for r in &recs {
            assert_eq!(
                has_unique_embedding(&r.graph),
                Some(true),
                "{name}:{}",
                r.line
            );
            let c = embedding_count(&r.graph).expect("planar");
            assert_eq!(
                c.to_string(),
                "2",
                "{name}:{}: the map and its mirror",
                r.line
            );
        }
    }
}

#[test]
fn shared_planar_graphs_that_are_not_3_connected_match_enumeration() {
    let data = steinitz_testkit::require_data!(
        "shared_planar_graphs_that_are_not_3_connected_match_enumeration"
    );
    let name = "planar_not3conn_random.txt";
    let recs = read(&data, name);
    let mut checked = 0;
    for r in &recs {
        if rotation_systems(&r.graph) <= 200_000 {
            check_against_enumeration(&r.graph, &format!("{name}:{}", r.line));
            checked += 1;
        } else {
            // too many to enumerate: still planar, and a count exists
            assert!(embedding_count(&r.graph).is_some(), "{name}:{}", r.line);
        }
    }
    // 73 of the 200 when written
    assert!(
        checked >= 50,
        "only {checked} graphs small enough to enumerate"
    );
}
