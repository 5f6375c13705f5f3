//! Planarity testing with plane embeddings and Kuratowski certificates.
//!
//! [`planarity`] runs the linear-time left–right test (Brandes' formulation
//! of de Fraysseix–Rosenstiehl, in `lr`) on the simple graph underlying a
//! multigraph. A planar graph gets a genus-0 [`Embedding`] that uses exactly
//! its arcs: parallel arcs are put back as nested digons next to their
//! representative and self-loops as empty monogons. A non-planar graph gets
//! a [`Kuratowski`] subgraph (a subdivision of K5 or K3,3), found by deletion
//! and checked by [`verify_kuratowski`] (both in `kuratowski`).
//!
//! [`is_polyhedral`] and [`polyhedral_check`] are Steinitz' criterion:
//! simple, planar, 3-connected, with the first reason that fails (in
//! `polyhedral`).

mod kuratowski;
mod lr;
mod polyhedral;

use crate::embedding::{dart, Embedding};
use crate::graph::{ArcId, Graph, NodeId};
use kuratowski::extract_kuratowski;
use lr::Lr;

pub use kuratowski::{verify_kuratowski, Kuratowski, KuratowskiKind};
pub(crate) use polyhedral::{connectivity_obstacle, first_obstacle};
pub use polyhedral::{is_polyhedral, polyhedral_check, polyhedral_embedding, NotPolyhedral};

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
/// the first arc it stands for with that arc's first end
/// ([`Simple::rep`]), the further parallel arcs of edge `e` in
/// `multi[multi_start[e]..multi_start[e + 1]]` (both empty when the graph
/// has no parallel arcs), and the self-loops.
pub(crate) struct Simple {
    pub(crate) edges: Vec<(u32, u32)>,
    /// True when the graph itself is simple: then edge `e` is arc `e`.
    arcs_are_edges: bool,
    /// Empty when the graph is simple: arc `e` then stands for itself.
    rep: Vec<(ArcId, NodeId)>,
    multi_start: Vec<u32>,
    multi: Vec<ArcId>,
    loops: Vec<ArcId>,
}

impl Simple {
    /// The first arc edge `e` stands for, and that arc's first end.
    fn rep(&self, g: &Graph, e: usize) -> (ArcId, NodeId) {
        if self.arcs_are_edges {
            (e, g.arc(e).ends[0])
        } else {
            self.rep[e]
        }
    }

    /// The parallel arcs of edge `e` other than its representative.
    fn parallels(&self, e: usize) -> &[ArcId] {
        if self.multi_start.is_empty() {
            &[]
        } else {
            &self.multi[self.multi_start[e] as usize..self.multi_start[e + 1] as usize]
        }
    }
}

/// The simple graph under `g`. When `g` is simple already its edges are its
/// arcs, in order; otherwise parallel arcs are merged and loops set apart.
pub(crate) fn simple_of(g: &Graph) -> Simple {
    if g.is_simple() {
        let arcs = g.arcs();
        return Simple {
            edges: arcs
                .iter()
                .map(|a| {
                    let [u, v] = a.ends;
                    (u.min(v) as u32, u.max(v) as u32)
                })
                .collect(),
            arcs_are_edges: true,
            rep: Vec::new(),
            multi_start: Vec::new(),
            multi: Vec::new(),
            loops: Vec::new(),
        };
    }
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
        arcs_are_edges: false,
        rep,
        multi_start,
        multi,
        loops,
    }
}

/// The left–right test for `g`'s simple graph `s`, on `g`'s own adjacency
/// when `g` is simple.
fn lr_for<'g>(g: &'g Graph, s: &Simple) -> Lr<'g> {
    if s.arcs_are_edges {
        Lr::on_graph(g.node_count(), s.edges.len(), g.adjacency())
    } else {
        Lr::new(g.node_count(), &s.edges)
    }
}

/// True when `g` is planar (boolean only; cheaper than [`planarity`]).
pub fn is_planar(g: &Graph) -> bool {
    if g.is_simple() {
        // the test reads only the graph's adjacency
        return Lr::on_graph(g.node_count(), g.arc_count(), g.adjacency()).run_test();
    }
    lr_for(g, &simple_of(g)).run_test()
}

/// A plane embedding of `g`, or `None` when `g` is not planar.
pub fn planar_embedding(g: &Graph) -> Option<Embedding> {
    let s = simple_of(g);
    let mut lr = lr_for(g, &s);
    if !lr.run_test() {
        return None;
    }
    Some(lift_embedding(g, &s, lr))
}

/// The planarity test: a plane embedding or a Kuratowski subgraph.
pub fn planarity(g: &Graph) -> Planarity {
    let s = simple_of(g);
    let mut lr = lr_for(g, &s);
    if lr.run_test() {
        Planarity::Planar(lift_embedding(g, &s, lr))
    } else {
        Planarity::NonPlanar(extract_kuratowski(g, &s))
    }
}

/// Turns the rotation system of the simple graph into one of the multigraph.
fn lift_embedding(g: &Graph, s: &Simple, lr: Lr<'_>) -> Embedding {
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
            let ((rep, rep_first), more) = (s.rep(g, e), s.parallels(e));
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

#[cfg(test)]
mod tests {
    use super::*;

    /// K2,k and K3,k up to k = 257: in a DFS one apex gets all but one or
    /// two of the other side as children, more outgoing edges than the LR
    /// test sorts by insertion, so both of its orders take the counting-sort
    /// path there.
    #[test]
    fn apexes_with_more_children_than_the_insertion_sort_takes() {
        // side 0..k and `apexes` apexes joined to all of it, numbers scrambled
        let bipartite = |k: usize, apexes: usize| {
            let n = k + apexes;
            let id = |v: usize| (v * 7919) % n;
            let mut g = Graph::new(n);
            for i in 0..k {
                for a in k..n {
                    g.add_arc(id(a), id(i));
                }
            }
            g
        };
        for k in [3, 31, 32, 33, 34, 35, 100, 257] {
            let g = bipartite(k, 2);
            let e = planar_embedding(&g).expect("K2,k is planar");
            assert!(e.matches_graph(&g), "k = {k}");
            assert_eq!(e.euler_genus(), 0, "k = {k}");
            assert_eq!(
                e.faces().len(),
                k,
                "k = {k}: one 4-cycle face between consecutive paths"
            );
            let g = bipartite(k, 3);
            match planarity(&g) {
                Planarity::NonPlanar(c) => assert!(verify_kuratowski(&g, &c), "k = {k}"),
                Planarity::Planar(_) => panic!("K3,{k} is not planar"),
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
}
