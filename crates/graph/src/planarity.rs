//! Planarity testing with plane embeddings and Kuratowski certificates.
//!
//! [`planarity`] runs the linear-time left–right test (Brandes' formulation
//! of de Fraysseix–Rosenstiehl) on the simple graph underlying a multigraph.
//! A planar graph gets a genus-0 [`Embedding`] that uses exactly its arcs:
//! parallel arcs are put back as nested digons next to their representative
//! and self-loops as empty monogons. A non-planar graph gets a [`Kuratowski`]
//! subgraph (a subdivision of K5 or K3,3), found by deletion: a binary search
//! for the shortest non-planar prefix fixes one essential edge per round, so
//! extraction costs O(k · log m) planarity tests, k the certificate size.
//! [`verify_kuratowski`] checks a certificate by brute force.
//!
//! [`is_polyhedral`] is Steinitz' criterion: simple, planar, 3-connected.

mod lr;

use crate::embedding::{dart, Embedding};
use crate::graph::{ArcId, Graph, NodeId};
use lr::Lr;

/// Which Kuratowski graph a certificate subdivides.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum KuratowskiKind {
    /// The complete graph on five nodes.
    K5,
    /// The complete bipartite graph with three nodes per side.
    K33,
}

impl std::fmt::Display for KuratowskiKind {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            KuratowskiKind::K5 => "K5",
            KuratowskiKind::K33 => "K33",
        })
    }
}

/// A certificate of non-planarity: arcs of the graph forming a subdivision
/// of K5 or K3,3.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Kuratowski {
    /// K5 or K3,3.
    pub kind: KuratowskiKind,
    /// The arcs of the subdivision (sorted, no two parallel).
    pub arcs: Vec<ArcId>,
    /// Its branch nodes (degree 4 for K5, 3 for K3,3), sorted.
    pub branch_nodes: Vec<NodeId>,
}

/// Outcome of the planarity test.
#[derive(Clone, Debug)]
pub enum Planarity {
    /// Planar, with a plane embedding of every arc (genus 0).
    Planar(Embedding),
    /// Not planar, with a Kuratowski subgraph.
    NonPlanar(Kuratowski),
}

impl Planarity {
    /// True for [`Planarity::Planar`].
    pub fn is_planar(&self) -> bool {
        matches!(self, Planarity::Planar(_))
    }
}

/// The simple graph under a multigraph: `edges[e] = (u, v)` with `u < v`,
/// `rep[e]` the first arc it stands for (with that arc's first end, so that
/// lifting an embedding need not look the arc up), the further parallel arcs of edge
/// `e` in `multi[multi_start[e]..multi_start[e + 1]]` (both empty when the
/// graph has no parallel arcs), and the self-loops.
pub(crate) struct Simple {
    pub(crate) edges: Vec<(u32, u32)>,
    rep: Vec<(ArcId, NodeId)>,
    multi_start: Vec<u32>,
    multi: Vec<ArcId>,
    loops: Vec<ArcId>,
}

impl Simple {
    /// The parallel arcs of edge `e` other than its representative.
    fn parallels(&self, e: usize) -> &[ArcId] {
        if self.multi_start.is_empty() {
            &[]
        } else {
            &self.multi[self.multi_start[e] as usize..self.multi_start[e + 1] as usize]
        }
    }
}

pub(crate) fn simple_of(g: &Graph) -> Simple {
    let n = g.node_count();
    // stamp[v] == u: the edge u-v was already created (as edge_to[v]) while scanning u
    let mut stamp = vec![usize::MAX; n];
    let mut edge_to = vec![0u32; n];
    let mut edges = Vec::with_capacity(g.arc_count());
    let mut rep = Vec::with_capacity(g.arc_count());
    let mut extra: Vec<(u32, ArcId)> = Vec::new();
    let mut loops = Vec::new();
    // Arcs to higher neighbours, node by node in insertion order, as one
    // flat u32 array filled from the arc list (sequential reads instead of
    // chasing every node's incidence vector and every arc).
    let mut up_start = vec![0u32; n + 1];
    for (id, arc) in g.arcs().iter().enumerate() {
        let [u, v] = arc.ends;
        if u == v {
            loops.push(id); // in id order, so sorted
        } else {
            up_start[u.min(v) + 1] += 1;
        }
    }
    for v in 0..n {
        up_start[v + 1] += up_start[v];
    }
    let mut fill: Vec<u32> = up_start[..n].to_vec();
    // (higher neighbour, arc, whether the arc was given from the higher end)
    let mut up = vec![(0u32, 0u32, false); up_start[n] as usize];
    for (id, arc) in g.arcs().iter().enumerate() {
        let [u, v] = arc.ends;
        if u != v {
            let lo = u.min(v);
            up[fill[lo] as usize] = (u.max(v) as u32, id as u32, u > v);
            fill[lo] += 1;
        }
    }
    drop(fill);
    for u in 0..n {
        let range = up_start[u] as usize..up_start[u + 1] as usize;
        for &(v, a, from_higher) in &up[range] {
            let (v, a) = (v as usize, a as ArcId);
            if stamp[v] == u {
                extra.push((edge_to[v], a));
            } else {
                stamp[v] = u;
                edge_to[v] = edges.len() as u32;
                edges.push((u as u32, v as u32));
                rep.push((a, if from_higher { v } else { u }));
            }
        }
    }
    let (mut multi_start, mut multi) = (Vec::new(), Vec::new());
    if !extra.is_empty() {
        multi_start = vec![0u32; edges.len() + 1];
        for &(e, _) in &extra {
            multi_start[e as usize + 1] += 1;
        }
        for e in 0..edges.len() {
            multi_start[e + 1] += multi_start[e];
        }
        let mut fill = multi_start.clone();
        multi = vec![0; extra.len()];
        for &(e, a) in &extra {
            multi[fill[e as usize] as usize] = a;
            fill[e as usize] += 1;
        }
    }
    Simple {
        edges,
        rep,
        multi_start,
        multi,
        loops,
    }
}

/// True when the simple graph with `n` nodes and these edges is planar.
fn simple_is_planar(n: usize, edges: &[(u32, u32)]) -> bool {
    Lr::new(n, edges).run_test()
}

/// True when `g` is planar (boolean only; cheaper than [`planarity`]).
pub fn is_planar(g: &Graph) -> bool {
    let s = simple_of(g);
    simple_is_planar(g.node_count(), &s.edges)
}

/// A plane embedding of `g`, or `None` when `g` is not planar.
pub fn planar_embedding(g: &Graph) -> Option<Embedding> {
    let s = simple_of(g);
    let mut lr = Lr::new(g.node_count(), &s.edges);
    if !lr.run_test() {
        return None;
    }
    Some(lift_embedding(g, &s, lr))
}

/// The planarity test: a plane embedding or a Kuratowski subgraph.
pub fn planarity(g: &Graph) -> Planarity {
    let s = simple_of(g);
    let mut lr = Lr::new(g.node_count(), &s.edges);
    if lr.run_test() {
        Planarity::Planar(lift_embedding(g, &s, lr))
    } else {
        Planarity::NonPlanar(extract_kuratowski(g, &s))
    }
}

/// Turns the rotation system of the simple graph into one of the multigraph.
fn lift_embedding(g: &Graph, s: &Simple, lr: Lr) -> Embedding {
    let rot = lr.embed();
    let n = g.node_count();
    let mut start = Vec::with_capacity(n + 1);
    start.push(0usize);
    for v in 0..n {
        start.push(start[v] + g.degree(v));
    }
    let mut fill: Vec<usize> = start[..n].to_vec();
    let mut darts = vec![0usize; start[n]];
    for (i, &v) in rot.node.iter().enumerate() {
        let v = v as usize;
        let mut at = fill[v];
        for &sd in &rot.darts[rot.start[i] as usize..rot.start[i + 1] as usize] {
            let e = (sd / 2) as usize;
            let at_tail = sd % 2 == 0;
            let ((rep, rep_first), more) = (s.rep[e], s.parallels(e));
            // at the DFS tail the parallel arcs go in order, at the head
            // reversed, so consecutive copies bound digon faces.
            let mut push = |a: ArcId, first: NodeId| {
                darts[at] = dart(a, usize::from(first != v));
                at += 1;
            };
            if at_tail {
                push(rep, rep_first);
                more.iter().for_each(|&a| push(a, g.arc(a).ends[0]));
            } else {
                more.iter().rev().for_each(|&a| push(a, g.arc(a).ends[0]));
                push(rep, rep_first);
            }
        }
        fill[v] = at;
    }
    rot.recycle();
    for &a in &s.loops {
        let v = g.arc(a).ends[0];
        darts[fill[v]] = dart(a, 0);
        darts[fill[v] + 1] = dart(a, 1);
        fill[v] += 2;
    }
    debug_assert!((0..n).all(|v| fill[v] == start[v + 1]));
    Embedding::from_flat_unchecked(g, start, darts)
}

/// Finds a minimal non-planar subgraph of the simple graph by deletion.
fn extract_kuratowski(g: &Graph, s: &Simple) -> Kuratowski {
    let n = g.node_count();
    let mut essential: Vec<(u32, u32)> = Vec::new();
    let mut essential_ids: Vec<usize> = Vec::new();
    let mut rest: Vec<usize> = (0..s.edges.len()).collect();
    let mut buf: Vec<(u32, u32)> = Vec::new();
    loop {
        if !essential.is_empty() && !simple_is_planar(n, &essential) {
            break;
        }
        // smallest k with essential + rest[..k] non-planar (k = rest.len() is)
        let (mut lo, mut hi) = (1usize, rest.len());
        while lo < hi {
            let mid = (lo + hi) / 2;
            buf.clear();
            buf.extend_from_slice(&essential);
            buf.extend(rest[..mid].iter().map(|&e| s.edges[e]));
            if simple_is_planar(n, &buf) {
                lo = mid + 1;
            } else {
                hi = mid;
            }
        }
        let e = rest[lo - 1];
        essential.push(s.edges[e]);
        essential_ids.push(e);
        rest.truncate(lo - 1);
    }
    let mut deg = vec![0usize; n];
    for &(u, v) in &essential {
        deg[u as usize] += 1;
        deg[v as usize] += 1;
    }
    let branch_nodes: Vec<NodeId> = (0..n).filter(|&v| deg[v] >= 3).collect();
    let kind = if branch_nodes.len() == 5 {
        KuratowskiKind::K5
    } else {
        KuratowskiKind::K33
    };
    let mut arcs: Vec<ArcId> = essential_ids.iter().map(|&e| s.rep[e].0).collect();
    arcs.sort_unstable();
    Kuratowski {
        kind,
        arcs,
        branch_nodes,
    }
}

/// Checks by brute force that `k` is a subdivision of K5 or K3,3 (as its
/// `kind` says) made of arcs of `g`: no loops or parallel arcs, every node
/// of degree 2 or a branch node (degree 4 for K5, 3 for K3,3), the paths
/// between branch nodes internally disjoint and covering every arc, each
/// pair of branch nodes joined at most once, and the joined pairs forming
/// K5 (all 10 pairs) or K3,3 (3-regular bipartite on 3 + 3 nodes).
pub fn verify_kuratowski(g: &Graph, k: &Kuratowski) -> bool {
    let n = g.node_count();
    let (want_branch, want_deg) = match k.kind {
        KuratowskiKind::K5 => (5, 4),
        KuratowskiKind::K33 => (6, 3),
    };
    let mut used = vec![false; g.arc_count()];
    let mut inc: Vec<Vec<ArcId>> = vec![Vec::new(); n];
    for &a in &k.arcs {
        if a >= g.arc_count() || used[a] {
            return false;
        }
        used[a] = true;
        let [u, v] = g.arc(a).ends;
        if u == v {
            return false;
        }
        inc[u].push(a);
        inc[v].push(a);
    }
    let mut branch = Vec::new();
    for (v, list) in inc.iter().enumerate() {
        match list.len() {
            0 | 2 => {}
            d if d == want_deg => branch.push(v),
            _ => return false,
        }
    }
    if branch.len() != want_branch {
        return false;
    }
    let mut sorted_claim = k.branch_nodes.clone();
    sorted_claim.sort_unstable();
    if sorted_claim != branch {
        return false;
    }
    let index_of = |v: NodeId| branch.iter().position(|&b| b == v);
    let mut covered = vec![false; g.arc_count()];
    let mut joined = [[false; 6]; 6];
    let mut path_count = 0;
    for (bi, &b) in branch.iter().enumerate() {
        for &first in &inc[b] {
            if covered[first] {
                continue;
            }
            // walk through degree-2 nodes to the next branch node
            let mut a = first;
            let mut v = g.arc(a).other(b);
            covered[a] = true;
            while index_of(v).is_none() {
                let next = match inc[v].iter().find(|&&x| x != a) {
                    Some(&x) => x,
                    None => return false,
                };
                if covered[next] {
                    return false;
                }
                covered[next] = true;
                a = next;
                v = g.arc(a).other(v);
            }
            let bj = index_of(v).expect("loop ended at a branch node");
            if bj == bi || joined[bi][bj] {
                return false;
            }
            joined[bi][bj] = true;
            joined[bj][bi] = true;
            path_count += 1;
        }
    }
    if k.arcs.iter().any(|&a| !covered[a]) {
        return false; // a cycle of degree-2 nodes hangs apart
    }
    match k.kind {
        KuratowskiKind::K5 => path_count == 10,
        KuratowskiKind::K33 => {
            if path_count != 9 {
                return false;
            }
            // 2-colour the contracted graph
            let mut colour = [u8::MAX; 6];
            colour[0] = 0;
            let mut stack = vec![0usize];
            while let Some(x) = stack.pop() {
                for y in 0..6 {
                    if joined[x][y] {
                        if colour[y] == u8::MAX {
                            colour[y] = 1 - colour[x];
                            stack.push(y);
                        } else if colour[y] == colour[x] {
                            return false;
                        }
                    }
                }
            }
            colour.iter().filter(|&&c| c == 0).count() == 3
        }
    }
}

/// Steinitz' criterion for the graph of a convex polyhedron: simple,
/// planar and 3-connected (at least 4 nodes).
pub fn is_polyhedral(g: &Graph) -> bool {
    g.node_count() >= 4 && g.is_simple() && is_planar(g) && crate::spqr::is_triconnected(g)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn complete(n: usize) -> Graph {
        let mut g = Graph::new(n);
        for u in 0..n {
            for v in u + 1..n {
                g.add_arc(u, v);
            }
        }
        g
    }

    fn k33() -> Graph {
        let mut g = Graph::new(6);
        for u in 0..3 {
            for v in 3..6 {
                g.add_arc(u, v);
            }
        }
        g
    }

    #[test]
    fn small_complete_graphs() {
        for n in 0..=4 {
            let g = complete(n);
            match planarity(&g) {
                Planarity::Planar(e) => assert!(e.is_planar() && e.matches_graph(&g)),
                Planarity::NonPlanar(_) => panic!("K{n} is planar"),
            }
        }
        for (g, kind) in [
            (complete(5), KuratowskiKind::K5),
            (k33(), KuratowskiKind::K33),
        ] {
            match planarity(&g) {
                Planarity::NonPlanar(k) => {
                    assert_eq!(k.kind, kind);
                    assert_eq!(k.arcs.len(), g.arc_count());
                    assert!(verify_kuratowski(&g, &k));
                }
                Planarity::Planar(_) => panic!("not planar"),
            }
        }
    }

    #[test]
    fn multigraph_embedding_keeps_every_arc() {
        let g = Graph::from_arcs(4, [(0, 1), (1, 0), (1, 2), (2, 2), (2, 0), (0, 1), (3, 3)]);
        let e = planar_embedding(&g).unwrap();
        assert!(e.matches_graph(&g));
        assert_eq!(e.euler_genus(), 0);
    }

    #[test]
    fn verify_rejects_broken_certificates() {
        let g = complete(5);
        let Planarity::NonPlanar(k) = planarity(&g) else {
            panic!()
        };
        let mut short = k.clone();
        short.arcs.pop();
        assert!(!verify_kuratowski(&g, &short));
        let mut wrong = k.clone();
        wrong.kind = KuratowskiKind::K33;
        assert!(!verify_kuratowski(&g, &wrong));
    }
}
