//! Kuratowski certificates: a minimal non-planar subgraph found by deletion
//! ([`extract_kuratowski`]), its branch paths made as short as the others
//! allow, and the brute-force check of a certificate ([`verify_kuratowski`]).

use super::lr::Lr;
use super::Simple;
use crate::graph::{ArcId, Graph, NodeId};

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

/// True when the simple graph with `n` nodes and these edges is planar.
fn simple_is_planar(n: usize, edges: &[(u32, u32)]) -> bool {
    Lr::new(n, edges).run_test()
}

/// A Kuratowski subgraph of the non-planar graph: a minimal non-planar
/// subgraph of its simple graph, found by deletion, with each of its paths
/// between branch nodes then made as short as the other paths allow.
pub(super) fn extract_kuratowski(g: &Graph, s: &Simple) -> Kuratowski {
    let n = g.node_count();
    let minimal = minimal_nonplanar(n, &s.edges);
    let arcs: Vec<ArcId> = minimal.iter().map(|&e| s.rep(g, e as usize).0).collect();
    let (branch_nodes, mut paths) = branch_paths(g, &arcs);
    shorten_paths(g, &mut paths);
    let mut arcs: Vec<ArcId> = paths.into_iter().flat_map(|p| p.arcs).collect();
    arcs.sort_unstable();
    let kind = if branch_nodes.len() == 5 {
        KuratowskiKind::K5
    } else {
        KuratowskiKind::K33
    };
    Kuratowski {
        kind,
        arcs,
        branch_nodes,
    }
}

/// A path of a subdivision between two of its branch nodes.
struct BranchPath {
    /// Its nodes in order, from one branch node to the other.
    nodes: Vec<NodeId>,
    /// Its arcs in order.
    arcs: Vec<ArcId>,
}

/// The branch nodes (degree ≥ 3, sorted) of the subgraph made of `arcs`, in
/// which every other node has degree 2, and its paths between them.
fn branch_paths(g: &Graph, arcs: &[ArcId]) -> (Vec<NodeId>, Vec<BranchPath>) {
    let mut at: std::collections::HashMap<NodeId, Vec<ArcId>> = std::collections::HashMap::new();
    for &a in arcs {
        for v in g.arc(a).ends {
            at.entry(v).or_default().push(a);
        }
    }
    let mut branch: Vec<NodeId> = at
        .iter()
        .filter(|(_, l)| l.len() >= 3)
        .map(|(&v, _)| v)
        .collect();
    branch.sort_unstable();
    let mut taken = std::collections::HashSet::new();
    let mut paths = Vec::new();
    for &b in &branch {
        for &first in &at[&b] {
            if !taken.insert(first) {
                continue;
            }
            let (mut nodes, mut path_arcs) = (vec![b], vec![first]);
            let mut v = g.arc(first).other(b);
            let mut came = first;
            while at[&v].len() == 2 {
                nodes.push(v);
                let next = at[&v][usize::from(at[&v][0] == came)];
                taken.insert(next);
                path_arcs.push(next);
                v = g.arc(next).other(v);
                came = next;
            }
            taken.insert(came);
            nodes.push(v);
            paths.push(BranchPath {
                nodes,
                arcs: path_arcs,
            });
        }
    }
    (branch, paths)
}

/// Replaces each path, in turn, by a shortest path of `g` between its ends
/// that avoids the nodes of the other paths (one breadth-first search per
/// path, stopped at the far end). The paths stay internally disjoint and
/// join the same branch nodes, so they still form a subdivision of the same
/// graph.
fn shorten_paths(g: &Graph, paths: &mut [BranchPath]) {
    let n = g.node_count();
    let mut used = vec![false; n];
    for p in paths.iter() {
        p.nodes.iter().for_each(|&v| used[v] = true);
    }
    let adjacency = g.adjacency();
    // parent[v]: (node, arc) it was reached from; reset after each search
    let mut parent = vec![(u32::MAX, 0u32); n];
    let mut reached: Vec<u32> = Vec::new();
    for p in paths.iter_mut() {
        let (a, b) = (p.nodes[0], p.nodes[p.nodes.len() - 1]);
        p.nodes[1..p.nodes.len() - 1]
            .iter()
            .for_each(|&v| used[v] = false);
        used[b] = false;
        parent[a] = (a as u32, 0);
        reached.push(a as u32);
        let mut head = 0;
        'search: while head < reached.len() {
            let v = reached[head] as usize;
            head += 1;
            for e in adjacency.of_node(v) {
                let (w, arc) = (e.neighbour as usize, e.arc);
                if used[w] || parent[w].0 != u32::MAX {
                    continue;
                }
                parent[w] = (v as u32, arc);
                reached.push(w as u32);
                if w == b {
                    break 'search;
                }
            }
        }
        if parent[b].0 != u32::MAX {
            let (mut nodes, mut arcs) = (vec![b], Vec::new());
            let mut v = b;
            while v != a {
                let (u, arc) = parent[v];
                arcs.push(arc as ArcId);
                v = u as usize;
                nodes.push(v);
            }
            if arcs.len() < p.arcs.len() {
                nodes.reverse();
                arcs.reverse();
                *p = BranchPath { nodes, arcs };
            }
        }
        for &v in &reached {
            parent[v as usize] = (u32::MAX, 0);
        }
        reached.clear();
        p.nodes.iter().for_each(|&v| used[v] = true);
    }
}

/// An edge-minimal non-planar subgraph of the non-planar simple graph with
/// `n` nodes and `edges` (indices into `edges`): by Kuratowski's theorem, a
/// subdivision of K5 or K3,3 once isolated nodes are dropped.
///
/// Deletion in rounds. Before each round the candidate is reduced without
/// changing whether it is planar: nodes of degree 1 go with their edge, paths
/// through nodes of degree 2 become single *chains*, and of parallel chains
/// only the shortest stays (loops go too). A round then goes over the chains
/// in a fixed pseudo-random order and deletes runs of consecutive chains
/// whose removal leaves the rest non-planar, doubling the run after a
/// deletion and halving it after a refusal, so that long stretches of
/// removable chains go in few tests. Early rounds keep a refused run whole
/// once it is down to a set length (1/64 of the chains left), which shrinks
/// the candidate fast while it is big; the last round goes down to single
/// chains. A chain that cannot go alone is essential (without it the rest is
/// planar), and stays essential in every smaller non-planar subgraph, so the
/// edges of the chains the last round keeps form a minimal subgraph.
fn minimal_nonplanar(n: usize, edges: &[(u32, u32)]) -> Vec<u32> {
    // fixed seed: the same graph always gets the same certificate
    let mut state = 0x9e37_79b9_7f4a_7c15u64;
    let mut shuffle = |chains: &mut Vec<Chain>| {
        for i in (1..chains.len()).rev() {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            chains.swap(i, (state % (i as u64 + 1)) as usize);
        }
    };
    let mut chains: Vec<Chain> = edges
        .iter()
        .enumerate()
        .map(|(e, &ends)| Chain {
            ends,
            edges: vec![e as u32],
        })
        .collect();
    let mut buf: Vec<(u32, u32)> = Vec::new();
    let mut label = vec![u32::MAX; n];
    let mut chain_by_chain = false;
    loop {
        chains = reduce_chains(chains, &mut label);
        shuffle(&mut chains);
        let (nodes, local) = compact(&chains, &mut label);
        let min_run = if chain_by_chain {
            1
        } else {
            (chains.len() / 64).max(1)
        };
        let kept = delete_runs(nodes, &local, min_run, &mut buf);
        // no run of the set length could go: finish chain by chain
        chain_by_chain = kept.len() == chains.len();
        // `kept` is increasing: keep exactly those positions, in order
        let mut keep = vec![false; chains.len()];
        kept.iter().for_each(|&i| keep[i as usize] = true);
        let mut keep = keep.into_iter();
        chains.retain(|_| keep.next() == Some(true));
        if min_run == 1 {
            return chains.into_iter().flat_map(|c| c.edges).collect();
        }
    }
}

/// A path of the candidate whose inner nodes have degree 2, standing for all
/// its edges in [`minimal_nonplanar`].
struct Chain {
    /// Its end nodes.
    ends: (u32, u32),
    /// The edges of the path (indices into the simple graph's edges).
    edges: Vec<u32>,
}

/// The chains with loops and degree-1 nodes removed, parallel chains cut to
/// the shortest and degree-2 nodes suppressed (chains through them joined),
/// repeated until nothing changes. The result is planar exactly when the
/// input is. `label` must be all `u32::MAX` and is left so.
fn reduce_chains(mut chains: Vec<Chain>, label: &mut [u32]) -> Vec<Chain> {
    loop {
        let before = chains.len();
        chains.retain(|c| c.ends.0 != c.ends.1);
        let key = |c: &Chain| (c.ends.0.min(c.ends.1), c.ends.0.max(c.ends.1));
        chains.sort_unstable_by_key(|c| (key(c), c.edges.len()));
        chains.dedup_by(|later, first| key(later) == key(first));
        let (nodes, local) = compact(&chains, label);
        let mut at = ChainsAt::new(nodes, &local);
        let mut alive = vec![true; local.len()];
        at.prune_leaves(&local, &mut alive);
        let (joined, merged_any) = join_through_degree_two(chains, &local, &at, &mut alive);
        chains = joined;
        if chains.len() == before && !merged_any {
            return chains;
        }
    }
}

/// The chains at each node of a candidate (as [`compact`] numbers them):
/// incidence lists in one flat array, and the number of live chains there.
struct ChainsAt {
    /// The chains at node `x` are `incident[start[x]..start[x + 1]]`.
    start: Vec<u32>,
    incident: Vec<u32>,
    degree: Vec<u32>,
}

impl ChainsAt {
    /// The incidences of the chains with ends `local` on `nodes` nodes.
    fn new(nodes: usize, local: &[(u32, u32)]) -> Self {
        let mut start = vec![0u32; nodes + 1];
        for &(u, v) in local {
            start[u as usize + 1] += 1;
            start[v as usize + 1] += 1;
        }
        for x in 0..nodes {
            start[x + 1] += start[x];
        }
        let mut fill = start.clone();
        let mut incident = vec![0u32; 2 * local.len()];
        for (c, &(u, v)) in local.iter().enumerate() {
            for x in [u, v] {
                incident[fill[x as usize] as usize] = c as u32;
                fill[x as usize] += 1;
            }
        }
        let degree = (0..nodes).map(|x| start[x + 1] - start[x]).collect();
        ChainsAt {
            start,
            incident,
            degree,
        }
    }

    /// The chains at node `x`, live or not.
    fn of(&self, x: usize) -> &[u32] {
        &self.incident[self.start[x] as usize..self.start[x + 1] as usize]
    }

    /// Takes every node of degree 1 away with its chain (`alive` false),
    /// which may leave more such nodes, and lowers the degrees to match.
    fn prune_leaves(&mut self, local: &[(u32, u32)], alive: &mut [bool]) {
        let mut leaves: Vec<u32> = (0..self.degree.len() as u32)
            .filter(|&x| self.degree[x as usize] == 1)
            .collect();
        while let Some(x) = leaves.pop() {
            let x = x as usize;
            let Some(&c) = self.of(x).iter().find(|&&c| alive[c as usize]) else {
                continue; // its last chain went from the other side
            };
            alive[c as usize] = false;
            let (u, v) = local[c as usize];
            for y in [u as usize, v as usize] {
                self.degree[y] -= 1;
                if y != x && self.degree[y] == 1 {
                    leaves.push(y as u32);
                }
            }
        }
    }
}

/// The live chains joined through the nodes of degree 2, each run of them
/// walked from a node of another degree; and whether any two were joined.
/// What is left untaken lies on cycles of degree-2 nodes: planar components.
fn join_through_degree_two(
    chains: Vec<Chain>,
    local: &[(u32, u32)],
    at: &ChainsAt,
    alive: &mut [bool],
) -> (Vec<Chain>, bool) {
    let degree = &at.degree;
    let mut old: Vec<Option<Chain>> = chains.into_iter().map(Some).collect();
    let mut joined: Vec<Chain> = Vec::new();
    let mut merged_any = false;
    for b in 0..degree.len() {
        if degree[b] == 2 || degree[b] == 0 {
            continue;
        }
        for &c in at.of(b) {
            let c = c as usize;
            if !alive[c] {
                continue;
            }
            alive[c] = false;
            let mut path = old[c].take().expect("each chain taken once");
            let (u, v) = local[c];
            let mut x = if u as usize == b { v } else { u } as usize;
            let mut came = c;
            let mut far = if u as usize == b {
                path.ends.1
            } else {
                path.ends.0
            };
            while degree[x] == 2 {
                let next = at
                    .of(x)
                    .iter()
                    .map(|&d| d as usize)
                    .find(|&d| d != came && alive[d])
                    .expect("a degree-2 node has a second live chain");
                alive[next] = false;
                let step = old[next].take().expect("each chain taken once");
                let (p, q) = local[next];
                let from_p = p as usize == x;
                x = if from_p { q } else { p } as usize;
                far = if from_p { step.ends.1 } else { step.ends.0 };
                path.edges.extend_from_slice(&step.edges);
                came = next;
                merged_any = true;
            }
            let near = if u as usize == b {
                path.ends.0
            } else {
                path.ends.1
            };
            path.ends = (near, far);
            joined.push(path);
        }
    }
    (joined, merged_any)
}

/// The chains' end nodes renumbered `0..k` in order of appearance (`k`
/// returned too), so that a test on a small part of a big graph costs the
/// part's size, not the graph's. `label` must be all `u32::MAX` and is left so.
fn compact(chains: &[Chain], label: &mut [u32]) -> (usize, Vec<(u32, u32)>) {
    let mut nodes = 0u32;
    let mut name = |x: u32, label: &mut [u32]| {
        let l = &mut label[x as usize];
        if *l == u32::MAX {
            *l = nodes;
            nodes += 1;
        }
        *l
    };
    let local = chains
        .iter()
        .map(|c| (name(c.ends.0, label), name(c.ends.1, label)))
        .collect();
    for c in chains {
        label[c.ends.0 as usize] = u32::MAX;
        label[c.ends.1 as usize] = u32::MAX;
    }
    (nodes as usize, local)
}

/// One round of [`minimal_nonplanar`]: the positions of the edges of the
/// non-planar simple graph `edges` (on nodes `0..n`) that it keeps, in
/// order, trying runs of at least `min_run` edges.
fn delete_runs(
    n: usize,
    edges: &[(u32, u32)],
    min_run: usize,
    buf: &mut Vec<(u32, u32)>,
) -> Vec<u32> {
    let mut kept: Vec<u32> = Vec::new();
    let (mut i, mut run) = (0, min_run);
    while i < edges.len() {
        let end = (i + run).min(edges.len());
        buf.clear();
        buf.extend(kept.iter().map(|&e| edges[e as usize]));
        buf.extend_from_slice(&edges[end..]);
        if !simple_is_planar(n, buf) {
            // edges[i..end] can go
            i = end;
            run *= 2;
        } else if run <= min_run {
            kept.extend(i as u32..end as u32);
            i = end;
        } else {
            run = (run / 2).max(min_run);
        }
    }
    kept
}

/// Checks by brute force that `k` is a subdivision of K5 or K3,3 (as its
/// `kind` says) made of arcs of `g`: no loops or parallel arcs, every node
/// of degree 2 or a branch node (degree 4 for K5, 3 for K3,3), the paths
/// between branch nodes internally disjoint and covering every arc, each
/// pair of branch nodes joined at most once, and the joined pairs forming
/// K5 (all 10 pairs) or K3,3 (3-regular bipartite on 3 + 3 nodes).
pub fn verify_kuratowski(g: &Graph, k: &Kuratowski) -> bool {
    let (want_branch, want_deg) = match k.kind {
        KuratowskiKind::K5 => (5, 4),
        KuratowskiKind::K33 => (6, 3),
    };
    let Some(inc) = certificate_incidence(g, &k.arcs) else {
        return false;
    };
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
    let Some((joined, path_count)) = contracted(g, &k.arcs, &inc, &branch) else {
        return false;
    };
    match k.kind {
        KuratowskiKind::K5 => path_count == 10,
        KuratowskiKind::K33 => path_count == 9 && is_k33(&joined),
    }
}

/// The arcs of `arcs` at each node of `g`, or `None` when one is no arc of
/// `g`, is listed twice or is a loop.
fn certificate_incidence(g: &Graph, arcs: &[ArcId]) -> Option<Vec<Vec<ArcId>>> {
    let mut used = vec![false; g.arc_count()];
    let mut inc: Vec<Vec<ArcId>> = vec![Vec::new(); g.node_count()];
    for &a in arcs {
        if a >= g.arc_count() || used[a] {
            return None;
        }
        used[a] = true;
        let [u, v] = g.arc(a).ends;
        if u == v {
            return None;
        }
        inc[u].push(a);
        inc[v].push(a);
    }
    Some(inc)
}

/// The subdivision made of `arcs` (incidences `inc`) with its paths through
/// degree-2 nodes contracted: which of the `branch` nodes (at most 6) are
/// joined, and by how many paths. `None` when the paths are not internally
/// disjoint, join a branch node to itself or a pair twice, or miss an arc
/// (a cycle of degree-2 nodes hanging apart).
fn contracted(
    g: &Graph,
    arcs: &[ArcId],
    inc: &[Vec<ArcId>],
    branch: &[NodeId],
) -> Option<([[bool; 6]; 6], usize)> {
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
                let next = *inc[v].iter().find(|&&x| x != a)?;
                if covered[next] {
                    return None;
                }
                covered[next] = true;
                a = next;
                v = g.arc(a).other(v);
            }
            let bj = index_of(v).expect("loop ended at a branch node");
            if bj == bi || joined[bi][bj] {
                return None;
            }
            joined[bi][bj] = true;
            joined[bj][bi] = true;
            path_count += 1;
        }
    }
    if arcs.iter().any(|&a| !covered[a]) {
        return None;
    }
    Some((joined, path_count))
}

/// Whether the graph on 6 nodes with adjacency `joined` is bipartite with 3
/// nodes on each side (given 9 edges, that makes it K3,3).
fn is_k33(joined: &[[bool; 6]; 6]) -> bool {
    // 2-colour from node 0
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::planarity::{planarity, Planarity};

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
