//! Brute-force oracles, a tree validator, graph generators (and proptest
//! strategies made of them) and small data parsers shared by the
//! `biconnected_*`, `spqr_*` and `planarity_data` tests, each of which
//! includes `tests/choices/mod.rs` too.
#![allow(dead_code)]

use crate::choices::{picks, Choices};
use proptest::prelude::*;
use std::collections::BTreeSet;
use std::ops::Range;
use steinitz_base::DisjointSets;
use steinitz_graph::spqr::{SkeletonArc, SpqrKind, SpqrTree};
use steinitz_graph::{Graph, NodeId};

/// Number of connected components among the nodes not in `removed`.
pub fn components_without(g: &Graph, removed: &[NodeId]) -> usize {
    let n = g.node_count();
    let mut seen = vec![false; n];
    for &r in removed {
        seen[r] = true;
    }
    let mut count = 0;
    for s in 0..n {
        if seen[s] {
            continue;
        }
        count += 1;
        seen[s] = true;
        let mut stack = vec![s];
        while let Some(u) = stack.pop() {
            for w in g.neighbours(u) {
                if !seen[w] {
                    seen[w] = true;
                    stack.push(w);
                }
            }
        }
    }
    count
}

/// Articulation points by definition: removal increases the component count.
pub fn articulation_points_bf(g: &Graph) -> Vec<NodeId> {
    let base = components_without(g, &[]);
    (0..g.node_count())
        .filter(|&v| {
            let isolated = g.neighbours(v).all(|w| w == v);
            // Removing an isolated node lowers the count; never a cut node.
            !isolated && components_without(g, &[v]) > base
        })
        .collect()
}

/// Blocks by brute force: two non-loop arcs are in the same block iff they
/// lie on a common cycle; computed as the classes of "arc e and f share a
/// node and the union is not separated by that node", via the classic
/// characterisation: arcs e, f are equivalent iff e == f or some cycle
/// contains both. Here: for each pair of arcs sharing a node x, they are in
/// one block iff their far ends stay connected in g - x (or coincide).
pub fn block_count_bf(g: &Graph) -> usize {
    let m = g.arc_count();
    let mut blocks = DisjointSets::new(m);
    let arcs: Vec<usize> = (0..m)
        .filter(|&a| g.arc(a).ends[0] != g.arc(a).ends[1])
        .collect();
    for x in 0..g.node_count() {
        let inc: Vec<usize> = g
            .incident(x)
            .filter(|&a| g.arc(a).ends[0] != g.arc(a).ends[1])
            .collect();
        for i in 0..inc.len() {
            for j in i + 1..inc.len() {
                let (e, f) = (inc[i], inc[j]);
                let (u, w) = (g.arc(e).other(x), g.arc(f).other(x));
                if u == w || connected_in_minus(g, x, u, w) {
                    blocks.union(e, f);
                }
            }
        }
    }
    let roots: BTreeSet<usize> = arcs.iter().map(|&a| blocks.find(a)).collect();
    roots.len()
}

fn connected_in_minus(g: &Graph, x: NodeId, u: NodeId, w: NodeId) -> bool {
    let mut seen = vec![false; g.node_count()];
    seen[x] = true;
    seen[u] = true;
    let mut stack = vec![u];
    while let Some(a) = stack.pop() {
        if a == w {
            return true;
        }
        for b in g.neighbours(a) {
            if !seen[b] {
                seen[b] = true;
                stack.push(b);
            }
        }
    }
    false
}

/// 3-connectivity by definition (underlying simple graph): ≥ 4 nodes,
/// connected, and connected after removing any one or two nodes.
pub fn is_triconnected_bf(g: &Graph) -> bool {
    let n = g.node_count();
    if n < 4 || components_without(g, &[]) != 1 {
        return false;
    }
    for a in 0..n {
        if components_without(g, &[a]) != 1 {
            return false;
        }
        for b in a + 1..n {
            if components_without(g, &[a, b]) != 1 {
                return false;
            }
        }
    }
    true
}

/// True when removing `a` and `b` disconnects the rest.
pub fn separates(g: &Graph, a: NodeId, b: NodeId) -> bool {
    components_without(g, &[a, b]) > 1
}

/// Some pair of nodes separates the graph.
pub fn has_separation_pair_bf(g: &Graph) -> bool {
    let n = g.node_count();
    (0..n).any(|a| (a + 1..n).any(|b| separates(g, a, b)))
}

/// Checks everything an SPQR tree of the biconnected graph `g` (which may
/// also have isolated nodes, as a block of a bigger graph does) must
/// satisfy; `brute` enables the brute-force 3-connectivity check of R-node
/// skeletons with at most that many nodes. Panics with a message on failure.
pub fn validate_tree(g: &Graph, t: &SpqrTree, brute: usize) {
    let k = t.nodes.len();
    assert!(k >= 1, "empty tree");
    assert_eq!(t.edges.len(), k - 1, "a tree has nodes - 1 edges");
    check_twins(t);
    check_connected(t);
    check_gluing(g, t);
    check_node_kinds(t, brute);
    for te in &t.edges {
        let (a, b) = (t.nodes[te.nodes[0]].kind, t.nodes[te.nodes[1]].kind);
        assert!(
            !(a == b && a != SpqrKind::R),
            "two adjacent {a:?}-nodes: tree not reduced"
        );
    }
}

/// Every tree edge points at a virtual arc on each side, with its poles as
/// ends, and every virtual arc is registered in its tree edge.
fn check_twins(t: &SpqrTree) {
    for (i, te) in t.edges.iter().enumerate() {
        for side in 0..2 {
            let node = &t.nodes[te.nodes[side]];
            assert_eq!(
                node.skeleton.arcs[te.arcs[side]],
                SkeletonArc::Virtual { tree_edge: i },
                "tree edge {i} side {side} does not point at its virtual arc"
            );
            let [u, v] = node.skeleton.graph.arc(te.arcs[side]).ends;
            assert_eq!(
                [node.skeleton.nodes[u], node.skeleton.nodes[v]],
                te.poles,
                "poles of tree edge {i}"
            );
        }
        assert_ne!(te.nodes[0], te.nodes[1], "tree edge {i} is a loop");
    }
    let mut virtual_count = 0;
    for (ti, node) in t.nodes.iter().enumerate() {
        for (la, a) in node.skeleton.arcs.iter().enumerate() {
            if let SkeletonArc::Virtual { tree_edge } = *a {
                virtual_count += 1;
                let te = t.edges[tree_edge];
                assert!(
                    (te.nodes[0] == ti && te.arcs[0] == la)
                        || (te.nodes[1] == ti && te.arcs[1] == la),
                    "virtual arc not registered in its tree edge"
                );
            }
        }
    }
    assert_eq!(virtual_count, 2 * t.edges.len());
}

/// The tree is connected.
fn check_connected(t: &SpqrTree) {
    let k = t.nodes.len();
    let mut seen = vec![false; k];
    seen[0] = true;
    let mut stack = vec![0];
    while let Some(x) = stack.pop() {
        for (y, _) in t.neighbours(x) {
            if !seen[y] {
                seen[y] = true;
                stack.push(y);
            }
        }
    }
    assert!(seen.iter().all(|&s| s), "tree is not connected");
}

/// Gluing the skeletons gives back the graph, node for node and arc for arc.
fn check_gluing(g: &Graph, t: &SpqrTree) {
    let (glued, labels) = t.rebuild_unlabelled();
    // Every non-isolated node of `g` (all of them for a biconnected graph).
    let touched = (0..g.node_count()).filter(|&v| g.degree(v) > 0).count();
    assert_eq!(glued.node_count(), touched, "glued node count");
    let mut used = vec![false; g.node_count()];
    for l in &labels {
        assert_eq!(l.len(), 1, "a glued node carries several labels: {l:?}");
        assert!(!used[l[0]], "two glued nodes carry label {}", l[0]);
        used[l[0]] = true;
    }
    assert_eq!(&t.rebuild(), g, "rebuild differs from the input graph");
}

/// S-nodes are cycles with their arcs in cyclic order, P-nodes bonds, and
/// R-nodes simple and 3-connected (by brute force up to `brute` nodes).
fn check_node_kinds(t: &SpqrTree, brute: usize) {
    let single = t.nodes.len() == 1;
    for (ti, node) in t.nodes.iter().enumerate() {
        let sk = &node.skeleton.graph;
        match node.kind {
            SpqrKind::S => {
                assert!(sk.arc_count() >= 3, "S-node {ti} too small");
                assert_eq!(sk.node_count(), sk.arc_count(), "S-node {ti}");
                assert!((0..sk.node_count()).all(|v| sk.degree(v) == 2));
                assert!(sk.is_connected(), "S-node {ti} not a cycle");
                // Arcs are in cyclic order.
                let m = sk.arc_count();
                for i in 0..m {
                    let (a, b) = (sk.arc(i).ends, sk.arc((i + 1) % m).ends);
                    assert!(
                        a.iter().any(|x| b.contains(x)),
                        "S-node {ti} arcs not in cyclic order"
                    );
                }
            }
            SpqrKind::P => {
                assert_eq!(sk.node_count(), 2, "P-node {ti}");
                assert!(single || sk.arc_count() >= 3, "P-node {ti} too small");
                assert!(sk.arcs().iter().all(|a| a.ends[0] != a.ends[1]));
            }
            SpqrKind::R => {
                assert!(sk.node_count() >= 4, "R-node {ti} too small");
                assert!(sk.is_simple(), "R-node {ti} not simple");
                if sk.node_count() <= brute {
                    assert!(is_triconnected_bf(sk), "R-node {ti} not triconnected");
                } else {
                    let degs_ok = (0..sk.node_count()).all(|v| sk.degree(v) >= 3);
                    assert!(degs_ok, "R-node {ti} has a node of degree < 3");
                }
            }
        }
    }
}

/// Relabels nodes and reorders/reorients arcs at random.
pub fn shuffle(g: &Graph, rng: &mut impl Choices) -> Graph {
    let n = g.node_count();
    let mut perm: Vec<usize> = (0..n).collect();
    for i in (1..n).rev() {
        perm.swap(i, rng.below(i + 1));
    }
    let mut arcs: Vec<(usize, usize)> = g
        .arcs()
        .iter()
        .map(|a| {
            let (u, v) = (perm[a.ends[0]], perm[a.ends[1]]);
            if rng.below(2) == 0 {
                (u, v)
            } else {
                (v, u)
            }
        })
        .collect();
    for i in (1..arcs.len()).rev() {
        arcs.swap(i, rng.below(i + 1));
    }
    Graph::from_arcs(n, arcs)
}

/// A random biconnected loop-free multigraph by open ear decomposition:
/// a cycle, then `ears` paths between two distinct existing nodes with
/// 0..=`max_inner` new inner nodes (0 inner nodes: a chord or parallel arc).
pub fn random_ears(rng: &mut impl Choices, cycle: usize, ears: usize, max_inner: usize) -> Graph {
    let cycle = cycle.max(2);
    let mut arcs = Vec::new();
    let mut n = cycle;
    for i in 0..cycle {
        arcs.push((i, (i + 1) % cycle));
    }
    for _ in 0..ears {
        let a = rng.below(n);
        let mut b = rng.below(n - 1);
        if b >= a {
            b += 1;
        }
        let inner = rng.below(max_inner + 1);
        let mut prev = a;
        for _ in 0..inner {
            arcs.push((prev, n));
            prev = n;
            n += 1;
        }
        arcs.push((prev, b));
    }
    Graph::from_arcs(n, arcs)
}

/// Wheels and K4s glued along arcs (2-sums, keeping the shared arc or not,
/// sometimes doubling it), with optional subdivisions: many R-, S- and
/// P-nodes next to each other.
pub fn random_glued(rng: &mut impl Choices, pieces: usize) -> Graph {
    let mut arcs: Vec<(usize, usize)> = Vec::new();
    let mut n = 0usize;
    for p in 0..pieces {
        // A wheel with rim k (k = 3 is K4), nodes n..n+k (hub n+k).
        let k = 3 + rng.below(4);
        let base = n;
        let mut piece: Vec<(usize, usize)> = Vec::new();
        for i in 0..k {
            piece.push((base + i, base + (i + 1) % k));
            piece.push((base + i, base + k));
        }
        n += k + 1;
        if p > 0 {
            // Glue piece arc 0 (base, base+1) onto a random existing arc.
            let target = rng.below(arcs.len());
            let (x, y) = arcs[target];
            let map = |v: usize| {
                if v == base {
                    x
                } else if v == base + 1 {
                    y
                } else {
                    v
                }
            };
            let piece: Vec<(usize, usize)> = piece.iter().map(|&(u, v)| (map(u), map(v))).collect();
            match rng.below(3) {
                0 => {
                    arcs.swap_remove(target);
                    arcs.extend(piece.into_iter().skip(1));
                }
                1 => arcs.extend(piece.into_iter().skip(1)),
                _ => arcs.extend(piece),
            }
        } else {
            arcs.extend(piece);
        }
        // Occasionally subdivide a random arc.
        if rng.below(3) == 0 {
            let t = rng.below(arcs.len());
            let (u, v) = arcs[t];
            arcs[t] = (u, n);
            arcs.push((n, v));
            n += 1;
        }
    }
    // Compact node ids (glued nodes left holes).
    let mut id = vec![usize::MAX; n];
    let mut next = 0;
    for &(u, v) in &arcs {
        for x in [u, v] {
            if id[x] == usize::MAX {
                id[x] = next;
                next += 1;
            }
        }
    }
    Graph::from_arcs(next, arcs.iter().map(|&(u, v)| (id[u], id[v])))
}

/// A random connected graph (tree plus extra arcs, maybe parallel, maybe
/// loops when `loops`), for block tests.
pub fn random_connected(rng: &mut impl Choices, n: usize, extra: usize, loops: bool) -> Graph {
    let mut arcs = Vec::new();
    for v in 1..n {
        arcs.push((rng.below(v), v));
    }
    for _ in 0..extra {
        let a = rng.below(n);
        let b = rng.below(n);
        if a != b || loops {
            arcs.push((a, b));
        }
    }
    Graph::from_arcs(n, arcs)
}

/// The most choices one graph of the strategies below takes.
const PICKS: usize = 128;
/// The most choices [`shuffled`] takes for one graph (past them it leaves the
/// rest of the order as it is).
const SHUFFLE_PICKS: usize = 512;

/// Graphs of [`random_ears`] with `cycle`, `ears` and `max_inner` drawn
/// from these ranges.
pub fn ear_graphs(
    cycle: Range<usize>,
    ears: Range<usize>,
    max_inner: Range<usize>,
) -> impl Strategy<Value = Graph> {
    (cycle, ears, max_inner, picks(PICKS))
        .prop_map(|(cycle, ears, inner, mut p)| random_ears(&mut p, cycle, ears, inner))
}

/// Graphs of [`random_glued`] of `pieces` pieces.
pub fn glued_graphs(pieces: Range<usize>) -> impl Strategy<Value = Graph> {
    (pieces, picks(PICKS)).prop_map(|(pieces, mut p)| random_glued(&mut p, pieces))
}

/// Graphs of [`random_connected`] with `n` nodes and `extra` arcs drawn from
/// these ranges.
pub fn connected_graphs(
    n: Range<usize>,
    extra: Range<usize>,
    loops: bool,
) -> impl Strategy<Value = Graph> {
    (n, extra, picks(PICKS))
        .prop_map(move |(n, extra, mut p)| random_connected(&mut p, n, extra, loops))
}

/// The graphs of `graphs` relabelled and with their arcs reordered and
/// reoriented by [`shuffle`].
pub fn shuffled(graphs: impl Strategy<Value = Graph>) -> impl Strategy<Value = Graph> {
    (graphs, picks(SHUFFLE_PICKS)).prop_map(|(g, mut p)| shuffle(&g, &mut p))
}

/// Parses one plantri ASCII line (`n` then comma-separated letter lists).
pub fn parse_plantri(line: &str) -> Graph {
    let (n, lists) = line.trim().split_once(' ').expect("plantri line");
    let n: usize = n.parse().expect("node count");
    let mut arcs = Vec::new();
    for (u, list) in lists.split(',').enumerate() {
        for c in list.bytes() {
            let v = (c - b'a') as usize;
            if u < v {
                arcs.push((u, v));
            }
        }
    }
    Graph::from_arcs(n, arcs)
}

/// Parses one edge-list line `n m u1 v1 ...`.
pub fn parse_edge_list(line: &str) -> Graph {
    let nums: Vec<usize> = line
        .split_whitespace()
        .map(|t| t.parse().expect("integer"))
        .collect();
    let (n, m) = (nums[0], nums[1]);
    assert_eq!(nums.len(), 2 + 2 * m, "edge list length");
    Graph::from_arcs(n, (0..m).map(|i| (nums[2 + 2 * i], nums[3 + 2 * i])))
}
