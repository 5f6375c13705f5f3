//! The split-component search of Hopcroft and Tarjan (1973) with the
//! corrections of Gutwenger and Mutzel (2001), written with explicit stacks.
//!
//! Input: a biconnected loop-free multigraph on nodes `0..n` (`n ≥ 3`) given as
//! an arc list. Output: its triconnected components (bonds, polygons and
//! triconnected simple graphs) over the input arcs and new virtual edges,
//! every virtual edge lying in exactly two components (virtual edges
//! dropped when bonds or polygons merge lie in none).
//!
//! Phases, each `O(n + m)`:
//! 1. bundles of parallel arcs are split off as bonds (bucket sort, run only
//!    when the incidence lists show two arcs on the same pair of nodes);
//! 2. first DFS: numbering, `LOWPT1`, `LOWPT2`, `ND`, tree arcs and fronds;
//! 3. adjacency lists, gathered by the first DFS (each node's outgoing
//!    arcs at the front of its incidence range, which becomes its slot
//!    range, so the later passes read each node's arcs together), sorted by
//!    the Hopcroft–Tarjan key `φ` (insertion sort for short lists, one
//!    bucket sort for all the long ones);
//! 4. second DFS (path finder): the final numbering and `HIGHPT` (where
//!    paths start follows from the slot order, see `Frame::starts_path`);
//!    every node is then renamed to its final number, so the path search
//!    compares node names directly;
//! 5. path search: type-1 and type-2 separation pairs split off components;
//! 6. adjacent bonds are merged with bonds and polygons with polygons.
//!
//! Representation: `u32` ids, one record per working edge and one per node.
//! The ordered adjacency lists are one array of slots grouped by node: slots
//! are only ever deleted or overwritten, never inserted, so a list is its
//! node's range minus the deleted slots and its head only moves forward.
//! `HIGHPT` lists are singly linked with lazy deletion. Components are one
//! flat edge array with start offsets, turned into [`Components`] at the end.
//! The large index arrays come from [`crate::scratch`]; the record vectors
//! are kept per thread between calls as well.

use crate::scratch::{give, take, take_from};
use crate::sorting::sort_ranges;
use std::cell::RefCell;
use steinitz_base::DisjointSets;

const NIL: u32 = u32::MAX;
/// Longest adjacency list ordered by insertion rather than bucket sort.
const SHORT_LIST: usize = 24;
/// The start node's final number.
const ROOT: u32 = 1;

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
enum EdgeType {
    Unseen,
    Tree,
    Frond,
    Removed,
}

/// Kind of a split or triconnected component.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) enum CompKind {
    Bond,
    Polygon,
    Triconnected,
}

/// The triconnected components over the edges `0..edge_count` of the
/// working graph: edges `0..m` are the input arcs, the rest virtual.
pub(crate) struct Components {
    /// End nodes of every working edge (input arcs keep the input's nodes).
    pub ends: Vec<[usize; 2]>,
    /// Each component: kind and its edges.
    pub comps: Vec<(CompKind, Vec<usize>)>,
}

/// One working edge.
#[derive(Clone, Copy)]
struct Edge {
    /// Source and target. Input order until the first DFS orients tree arcs
    /// father → son and fronds descendant → ancestor; final numbers after
    /// the path finder.
    ends: [u32; 2],
    /// The adjacency slot last given to the edge (`NIL` if none).
    slot: u32,
    /// The edge's entry in its target's `HIGHPT` list (`NIL` if none).
    high: u32,
    kind: EdgeType,
}

/// One node (indexed by input name up to the path finder, then by final
/// number).
#[derive(Clone, Copy)]
struct Node {
    /// Number of the first DFS (0: not reached yet).
    number: u32,
    father: u32,
    low1: u32,
    low2: u32,
    nd: u32,
    degree: u32,
    /// The tree arc entering the node.
    tree_arc: u32,
    /// Slot range `begin..end` of the ordered adjacency list; `first` is
    /// at or before the first slot that is not deleted (during the first
    /// DFS: the slot of the tree arc entering the node).
    begin: u32,
    first: u32,
    end: u32,
    /// Slots of the range not deleted (during the first DFS: outgoing
    /// arcs found so far).
    live: u32,
    /// Head of the `HIGHPT` list.
    high: u32,
}

const NEW_NODE: Node = Node {
    number: 0,
    father: NIL,
    low1: 0,
    low2: 0,
    nd: 0,
    degree: 0,
    tree_arc: NIL,
    begin: 0,
    first: 0,
    end: 0,
    live: 0,
    high: NIL,
};

/// One entry of the triple stack: `(h, a, b)`; `a == 0` marks end-of-segment.
#[derive(Clone, Copy)]
struct Triple {
    h: u32,
    a: u32,
    b: u32,
}
const EOS: Triple = Triple { h: 0, a: 0, b: 0 };

/// Saved state of one `PathSearch(v)` activation.
#[derive(Clone, Copy)]
struct Frame {
    v: u32,
    /// Current slot and `v`'s slot range.
    it: u32,
    begin: u32,
    end: u32,
    /// Outgoing arcs of `v` not yet finished.
    outv: u32,
    /// Target of the edge at slot `it` when it was visited.
    w: u32,
}

impl Frame {
    /// Whether the edge visited at `it` starts a path: the path finder
    /// starts one at its first edge and after every frond, and the last
    /// edge it walks in a subtree is a frond (every leaf has one), so
    /// exactly the edges of a node's later slots and the root's first.
    fn starts_path(&self) -> bool {
        self.it != self.begin || self.v == ROOT
    }
}

/// A `HIGHPT` list entry: the value (0 once deleted) and the next entry.
#[derive(Clone, Copy)]
struct HighEntry {
    val: u32,
    next: u32,
}

struct Tric {
    n: usize,
    /// Longest adjacency list ordered by insertion (see `order_by_phi`).
    short_list: usize,
    edges: Vec<Edge>,
    nodes: Vec<Node>,
    /// The edge in each adjacency slot (`NIL` once deleted) and its target.
    slots: Pairs,
    highs: Vec<HighEntry>,
    estack: Vec<u32>,
    tstack: Vec<Triple>,
    /// Edges of all split components, one after the other.
    comp_edges: Vec<u32>,
    /// Kind and start in `comp_edges` of each split component.
    comps: Vec<(CompKind, u32)>,
}

/// `[u32; 2]` pairs kept in one scratch buffer.
struct Pairs(Vec<u32>);

impl Pairs {
    fn len(&self) -> usize {
        self.0.len() / 2
    }
}

impl std::ops::Index<usize> for Pairs {
    type Output = [u32; 2];
    fn index(&self, i: usize) -> &[u32; 2] {
        self.0[2 * i..2 * i + 2].try_into().expect("a pair")
    }
}

impl std::ops::IndexMut<usize> for Pairs {
    fn index_mut(&mut self, i: usize) -> &mut [u32; 2] {
        (&mut self.0[2 * i..2 * i + 2]).try_into().expect("a pair")
    }
}

/// Record vectors kept on this thread between calls, for the reason
/// [`crate::scratch`] keeps `u32` buffers (no page faults on reuse).
#[derive(Default)]
struct Kept {
    edges: Vec<Edge>,
    nodes: Vec<Node>,
    renamed: Vec<Node>,
    highs: Vec<HighEntry>,
    frames: Vec<Frame>,
    triples: Vec<Triple>,
}

thread_local! {
    static KEPT: RefCell<Kept> = RefCell::new(Kept::default());
}

/// Largest record vector kept, in bytes (the six stay below 768 MiB).
const KEEP_BYTES: usize = 1 << 27;

/// The kept vector `which` (empty).
fn kept<T>(which: impl FnOnce(&mut Kept) -> &mut Vec<T>) -> Vec<T> {
    KEPT.with(|k| {
        let mut v = std::mem::take(which(&mut k.borrow_mut()));
        v.clear();
        v
    })
}

/// Keeps `v` as the vector `which` unless it is too large.
fn keep<T>(v: Vec<T>, which: impl FnOnce(&mut Kept) -> &mut Vec<T>) {
    if v.capacity() * std::mem::size_of::<T>() <= KEEP_BYTES {
        KEPT.with(|k| *which(&mut k.borrow_mut()) = v);
    }
}

/// An empty scratch vector with room for `cap` elements.
fn take_empty(cap: usize) -> Vec<u32> {
    let mut v = take(cap, 0);
    v.clear();
    v
}

/// Computes the triconnected components of a biconnected loop-free
/// multigraph with `n ≥ 3` nodes. The caller guarantees the preconditions;
/// ids are `u32`, so the graph must have fewer than 2^29 arcs.
pub(crate) fn triconnected_components(n: usize, arcs: &[[usize; 2]]) -> Components {
    components_with(n, arcs, SHORT_LIST)
}

/// [`triconnected_components`] with adjacency lists of more than
/// `short_list` arcs bucket sorted (tests try other limits).
fn components_with(n: usize, arcs: &[[usize; 2]], short_list: usize) -> Components {
    let m = arcs.len();
    assert!(m < 1 << 29 && n < 1 << 29, "graph too large for 32-bit ids");
    let mut edges = kept(|k| &mut k.edges);
    edges.reserve(m + m / 2 + 8);
    let mut nodes = kept(|k| &mut k.nodes);
    nodes.resize(n, NEW_NODE);
    edges.extend(arcs.iter().map(|&[u, v]| Edge {
        ends: [u as u32, v as u32],
        slot: NIL,
        high: NIL,
        kind: EdgeType::Unseen,
    }));
    let mut t = Tric {
        n,
        short_list,
        edges,
        nodes,
        slots: Pairs(Vec::new()),
        highs: Vec::new(),
        estack: take_empty(m),
        tstack: kept(|k| &mut k.triples),
        comp_edges: take_empty(2 * m),
        comps: Vec::new(),
    };
    let (mut off, mut inc) = t.incidence();
    if t.has_parallel(&off, &inc) {
        give(off);
        give(inc.0);
        t.split_multi_edges(m);
        (off, inc) = t.incidence();
    }
    t.dfs1(off, inc);
    let nodeat = t.path_finder_and_rename();
    t.tstack.push(EOS);
    t.path_search();
    if !t.estack.is_empty() {
        let begin = t.comp_edges.len();
        t.comp_edges.extend_from_slice(&t.estack);
        t.finish_tric_or_poly(begin);
    }
    // Input arcs keep their input orientation; virtual edges keep theirs.
    let ends = arcs
        .iter()
        .copied()
        .chain(
            t.edges[m..]
                .iter()
                .map(|e| e.ends.map(|x| nodeat[x as usize] as usize)),
        )
        .collect();
    let comps = t.merge_bonds_and_polygons(m);
    for v in [nodeat, t.slots.0, t.estack, t.comp_edges] {
        give(v);
    }
    keep(t.edges, |k| &mut k.edges);
    keep(t.nodes, |k| &mut k.renamed);
    keep(t.highs, |k| &mut k.highs);
    keep(t.tstack, |k| &mut k.triples);
    Components { ends, comps }
}

impl Tric {
    fn new_edge(&mut self, u: u32, v: u32) -> u32 {
        self.edges.push(Edge {
            ends: [u, v],
            slot: NIL,
            high: NIL,
            kind: EdgeType::Unseen,
        });
        (self.edges.len() - 1) as u32
    }

    /// Every bundle of `k ≥ 2` parallel input arcs becomes a bond with a new
    /// virtual edge, which replaces the bundle in the working graph.
    fn split_multi_edges(&mut self, m: usize) {
        let n = self.n;
        let key = |t: &Tric, e: u32| {
            let [u, v] = t.edges[e as usize].ends;
            (u.min(v), u.max(v))
        };
        // Two-pass counting sort by (min, max).
        let mut order = take_from(0..m as u32);
        let mut next = take(m, 0);
        let mut count = take(n + 1, 0);
        for pass in 0..2 {
            count.fill(0);
            for &e in &order {
                let k = key(self, e);
                let d = if pass == 0 { k.1 } else { k.0 };
                count[d as usize + 1] += 1;
            }
            for i in 0..n {
                count[i + 1] += count[i];
            }
            for &e in &order {
                let k = key(self, e);
                let d = (if pass == 0 { k.1 } else { k.0 }) as usize;
                next[count[d] as usize] = e;
                count[d] += 1;
            }
            std::mem::swap(&mut order, &mut next);
        }
        let mut i = 0;
        while i < m {
            let k = key(self, order[i]);
            let mut j = i + 1;
            while j < m && key(self, order[j]) == k {
                j += 1;
            }
            if j - i >= 2 {
                let [u, v] = self.edges[order[i] as usize].ends;
                let virt = self.new_edge(u, v);
                let begin = self.comp_edges.len() as u32;
                self.comp_edges.push(virt);
                for &e in &order[i..j] {
                    self.edges[e as usize].kind = EdgeType::Removed;
                    self.comp_edges.push(e);
                }
                self.comps.push((CompKind::Bond, begin));
            }
            i = j;
        }
        for v in [order, next, count] {
            give(v);
        }
    }

    /// The incidence lists of the edges not removed: start of each node's
    /// range (and the end of the last), and per incidence the edge and its
    /// other end, in edge order.
    fn incidence(&self) -> (Vec<u32>, Pairs) {
        let n = self.n;
        let mut off = take(n + 1, 0);
        for e in &self.edges {
            if e.kind != EdgeType::Removed {
                off[e.ends[0] as usize + 1] += 1;
                off[e.ends[1] as usize + 1] += 1;
            }
        }
        for i in 0..n {
            off[i + 1] += off[i];
        }
        let mut cur = take_from(off[..n].iter().copied());
        let mut inc = Pairs(take(2 * off[n] as usize, 0));
        for (i, e) in self.edges.iter().enumerate() {
            if e.kind != EdgeType::Removed {
                let [x, y] = e.ends;
                inc[cur[x as usize] as usize] = [i as u32, y];
                cur[x as usize] += 1;
                inc[cur[y as usize] as usize] = [i as u32, x];
                cur[y as usize] += 1;
            }
        }
        give(cur);
        (off, inc)
    }

    /// Whether some node has two incidences with the same other end.
    fn has_parallel(&self, off: &[u32], inc: &Pairs) -> bool {
        let mut seen = take(self.n, NIL);
        let found = (0..self.n).any(|v| {
            (off[v]..off[v + 1]).any(|k| {
                let w = inc[k as usize][1] as usize;
                let again = seen[w] == v as u32;
                seen[w] = v as u32;
                again
            })
        });
        give(seen);
        found
    }

    /// First DFS (iterative): NUMBER, FATHER, LOWPT1/2, ND, DEGREE, edge types;
    /// tree arcs are oriented father → son, fronds descendant → ancestor.
    /// Each node's outgoing arcs are gathered, with their key `φ`, at the
    /// front of its incidence range, which becomes its slot range; then
    /// they are ordered by `φ` ([`Tric::order_by_phi`]).
    fn dfs1(&mut self, off: Vec<u32>, mut inc: Pairs) {
        let n = self.n;
        let mut cur = take_from(off[..n].iter().copied());
        for (v, node) in self.nodes.iter_mut().enumerate() {
            node.degree = off[v + 1] - off[v];
        }
        let mut phi = take(off[n] as usize, 0);
        // The DFS stack is the father chain; `cur` is each node's position.
        // The numbers are also kept apart, where the frond tests read them
        // from fewer cache lines.
        let mut number = take(n, 0);
        let mut count = 1;
        let mut v = 0u32;
        number[0] = count;
        self.enter_dfs1(v, NIL, count);
        loop {
            let vi = v as usize;
            let k = cur[vi];
            if k < off[vi + 1] {
                cur[vi] = k + 1;
                let [e, w] = inc[k as usize];
                let nw = number[w as usize];
                let x = self.nodes[vi];
                // Outgoing arcs found so far never outnumber the incidences
                // read, so they overwrite only incidences already read.
                let s = off[vi] + x.live;
                // The working graph is simple and every non-tree edge joins
                // a node to an ancestor, so an edge is new unless it is the
                // tree arc from the father or was a frond from below.
                if nw == 0 {
                    let edge = &mut self.edges[e as usize];
                    edge.ends = [v, w];
                    edge.kind = EdgeType::Tree;
                    inc[s as usize] = [e, w];
                    self.nodes[vi].live += 1;
                    count += 1;
                    number[w as usize] = count;
                    self.enter_dfs1(w, v, count);
                    let y = &mut self.nodes[w as usize];
                    y.tree_arc = e;
                    // The slot of the tree arc entering w, for its φ below.
                    y.first = s;
                    v = w;
                } else if nw < number[vi] && e != x.tree_arc {
                    let edge = &mut self.edges[e as usize];
                    edge.ends = [v, w];
                    edge.kind = EdgeType::Frond;
                    inc[s as usize] = [e, w];
                    phi[s as usize] = 3 * nw + 1;
                    let x = &mut self.nodes[vi];
                    x.live += 1;
                    if nw < x.low1 {
                        x.low2 = x.low1;
                        x.low1 = nw;
                    } else if nw > x.low1 {
                        x.low2 = x.low2.min(nw);
                    }
                }
                continue;
            }
            let w = self.nodes[vi];
            if w.father == NIL {
                break;
            }
            v = w.father;
            let x = &mut self.nodes[v as usize];
            phi[w.first as usize] = if w.low2 < x.number {
                3 * w.low1
            } else {
                3 * w.low1 + 2
            };
            if w.low1 < x.low1 {
                x.low2 = x.low1.min(w.low2);
                x.low1 = w.low1;
            } else if w.low1 == x.low1 {
                x.low2 = x.low2.min(w.low2);
            } else {
                x.low2 = x.low2.min(w.low1);
            }
            x.nd += w.nd;
        }
        for (v, node) in self.nodes.iter_mut().enumerate() {
            node.begin = off[v];
            node.first = off[v];
            node.end = off[v] + node.live;
        }
        self.slots = inc;
        self.order_by_phi(&mut phi);
        for v in [off, cur, number, phi] {
            give(v);
        }
    }

    fn enter_dfs1(&mut self, v: u32, father: u32, num: u32) {
        let x = &mut self.nodes[v as usize];
        x.number = num;
        x.father = father;
        x.low1 = num;
        x.low2 = num;
        x.nd = 1;
    }

    /// Orders every node's slots by `φ` (`phi`, per slot), ties by edge id
    /// (the slots come in edge order), in linear time
    /// ([`sort_ranges`]: lists of at most `short_list` slots by
    /// insertion). Then packs the slot ranges together and records
    /// every edge's slot and every frond's `HIGHPT` entry (the one numbered
    /// like its slot).
    fn order_by_phi(&mut self, phi: &mut [u32]) {
        // Sorted as slot indices: ties keep the slot order.
        let mut order = take_from(0..self.slots.len() as u32);
        let nodes = &self.nodes;
        sort_ranges(
            &mut order,
            nodes.iter().map(|x| x.begin as usize..x.end as usize),
            |&s| (phi[s as usize] as usize, s as usize),
            (3 * self.n + 3, self.slots.len()),
            self.short_list,
        );
        // The ranges are packed to the front in the new order, through a
        // copy of the slots (a slot may move down over one not read yet).
        let unpacked = Pairs(take_from(self.slots.0.iter().copied()));
        let mut packed = 0;
        for x in &mut self.nodes {
            let begin = packed;
            for &s in &order[x.begin as usize..x.end as usize] {
                let slot = unpacked[s as usize];
                self.slots[packed as usize] = slot;
                let edge = &mut self.edges[slot[0] as usize];
                edge.slot = packed;
                // Fronds have φ ≡ 1 (mod 3), tree arcs not.
                if phi[s as usize] % 3 == 1 {
                    edge.high = packed;
                }
                packed += 1;
            }
            x.begin = begin;
            x.first = begin;
            x.end = packed;
        }
        give(order);
        give(unpacked.0);
        self.slots.0.truncate(2 * packed as usize);
        let unused = HighEntry { val: 0, next: NIL };
        let total = self.slots.len();
        self.highs = kept(|k| &mut k.highs);
        self.highs.reserve(total + total / 4);
        self.highs.resize(total, unused);
    }

    /// Second DFS (iterative) along the ordered lists: final numbers and
    /// `HIGHPT` (path starts are told by slot position, see
    /// [`Frame::starts_path`]). Then every node and edge end is renamed to
    /// its final number (LOWPT values too); returns the input name of each
    /// final number.
    fn path_finder_and_rename(&mut self) -> Vec<u32> {
        let n = self.n;
        let mut newnum = take(n, 0);
        let mut cur = take_from(self.nodes.iter().map(|x| x.begin));
        let mut tail = take(n, NIL);
        let mut num_count = n as u32;
        let mut v = 0usize;
        newnum[v] = num_count + 1 - self.nodes[v].nd;
        loop {
            let s = cur[v] as usize;
            if s == self.nodes[v].end as usize {
                let p = self.nodes[v].father;
                if p == NIL {
                    break;
                }
                v = p as usize;
                num_count -= 1;
                cur[v] += 1;
                continue;
            }
            let w = self.slots[s][1] as usize;
            // A tree arc leads to a node not numbered yet, a frond up.
            if newnum[w] == 0 {
                newnum[w] = num_count + 1 - self.nodes[w].nd;
                self.slots[s][1] = newnum[w];
                v = w;
            } else {
                self.slots[s][1] = newnum[w];
                self.highs[s].val = newnum[v];
                if tail[w] == NIL {
                    self.nodes[w].high = s as u32;
                } else {
                    self.highs[tail[w] as usize].next = s as u32;
                }
                tail[w] = s as u32;
                cur[v] += 1;
            }
        }
        let mut old2new = take(n + 1, 0);
        for (x, &nv) in self.nodes.iter().zip(newnum.iter()) {
            old2new[x.number as usize] = nv;
        }
        let mut nodes = kept(|k| &mut k.renamed);
        nodes.resize(n + 1, NEW_NODE);
        let mut nodeat = take(n + 1, NIL);
        for (v, x) in self.nodes.iter().enumerate() {
            let nv = newnum[v] as usize;
            nodes[nv] = Node {
                father: if x.father == NIL {
                    NIL
                } else {
                    newnum[x.father as usize]
                },
                low1: old2new[x.low1 as usize],
                low2: old2new[x.low2 as usize],
                ..*x
            };
            nodeat[nv] = v as u32;
        }
        keep(std::mem::replace(&mut self.nodes, nodes), |k| &mut k.nodes);
        for e in &mut self.edges {
            e.ends = e.ends.map(|x| newnum[x as usize]);
        }
        for v in [newnum, cur, tail, old2new] {
            give(v);
        }
        nodeat
    }

    /// Deletes adjacency slot `s` (if not deleted yet).
    fn adj_del_slot(&mut self, s: u32) {
        let e = self.slots[s as usize][0];
        if e == NIL {
            return;
        }
        // Every edge put into a slot leaves the slot's node.
        let owner = self.edges[e as usize].ends[0];
        debug_assert!(
            (self.nodes[owner as usize].first..self.nodes[owner as usize].end).contains(&s)
        );
        self.slots[s as usize][0] = NIL;
        self.nodes[owner as usize].live -= 1;
    }

    /// Puts edge `e` into slot `s` (of `e`'s source).
    fn set_slot(&mut self, s: u32, e: u32) {
        let edge = &mut self.edges[e as usize];
        edge.slot = s;
        self.slots[s as usize] = [e, edge.ends[1]];
    }

    /// Removes edge `e` from the adjacency list it sits in (if it still does).
    fn adj_del_edge(&mut self, e: u32) {
        let s = self.edges[e as usize].slot;
        if s != NIL && self.slots[s as usize][0] == e {
            self.adj_del_slot(s);
        }
    }

    /// Puts `val` at the front of `w`'s `HIGHPT` list.
    fn high_push_front(&mut self, w: u32, val: u32) -> u32 {
        let id = self.highs.len() as u32;
        let node = &mut self.nodes[w as usize];
        self.highs.push(HighEntry {
            val,
            next: node.high,
        });
        node.high = id;
        id
    }

    /// Removes edge `e` from the HIGHPT list of its target, if it is there.
    fn del_high(&mut self, e: u32) {
        let id = self.edges[e as usize].high;
        if id != NIL {
            self.edges[e as usize].high = NIL;
            self.highs[id as usize].val = 0;
        }
    }

    /// First value of `v`'s `HIGHPT` list (0 if empty).
    fn high(&mut self, v: u32) -> u32 {
        let node = &mut self.nodes[v as usize];
        while node.high != NIL {
            let h = self.highs[node.high as usize];
            if h.val != 0 {
                return h.val;
            }
            node.high = h.next;
        }
        0
    }

    fn top(&self) -> Triple {
        *self.tstack.last().unwrap_or(&EOS)
    }

    fn tpop(&mut self) -> Triple {
        self.tstack.pop().unwrap_or(EOS)
    }

    /// Target of `w`'s first outgoing arc (0 if none).
    fn first_out_target(&mut self, w: u32) -> u32 {
        let node = &mut self.nodes[w as usize];
        while node.first < node.end {
            let [e, w] = self.slots[node.first as usize];
            if e != NIL {
                return w;
            }
            node.first += 1;
        }
        0
    }

    /// Degree-2 test of Gutwenger–Mutzel: `w` has degree 2 and its first
    /// outgoing arc leads down the tree.
    fn deg2_down(&mut self, w: u32) -> bool {
        self.nodes[w as usize].degree == 2 && self.first_out_target(w) > w
    }

    /// Records the split component `comp_edges[begin..]`, whose kind
    /// (polygon or triconnected) is decided by its shape: every node of a
    /// cycle has degree 2, every node of a triconnected simple graph at
    /// least 3, so the degree of one end of the first edge (whose other
    /// edges the search stacked soon after it) tells them apart.
    fn finish_tric_or_poly(&mut self, begin: usize) {
        let edges = &self.comp_edges[begin..];
        let x = self.edges[edges[0] as usize].ends[0];
        let mut degree = 0;
        for &e in edges {
            let [a, b] = self.edges[e as usize].ends;
            degree += u32::from(a == x) + u32::from(b == x);
            if degree > 2 {
                break;
            }
        }
        let kind = if degree == 2 {
            CompKind::Polygon
        } else {
            CompKind::Triconnected
        };
        self.comps.push((kind, begin as u32));
    }

    /// Records a split component with the given edges.
    fn push_comp(&mut self, kind: CompKind, edges: [u32; 3]) {
        self.comps.push((kind, self.comp_edges.len() as u32));
        self.comp_edges.extend_from_slice(&edges);
    }

    fn new_frame(&self, v: u32) -> Frame {
        let x = &self.nodes[v as usize];
        Frame {
            v,
            it: x.first,
            begin: x.begin,
            end: x.end,
            outv: x.live,
            w: NIL,
        }
    }

    /// Pops the triples with `a` above `a_new` and pushes one `(h, a_new, b)`
    /// with their largest `h` and the last `b`; pushes `(h, a_new, b)` with
    /// the given `h` and `b` when there is none.
    fn join_triples(&mut self, a_new: u32, h: u32, b: u32) {
        if self.top().a > a_new {
            let mut y = 0;
            let mut b;
            loop {
                let t = self.tpop();
                y = y.max(t.h);
                b = t.b;
                if self.top().a <= a_new {
                    break;
                }
            }
            self.tstack.push(Triple { h: y, a: a_new, b });
        } else {
            self.tstack.push(Triple { h, a: a_new, b });
        }
    }

    /// The path search (iterative form of the recursive `PathSearch(v)`).
    fn path_search(&mut self) {
        let mut stack = kept(|k| &mut k.frames);
        let mut f = self.new_frame(ROOT);
        loop {
            while f.it < f.end && self.slots[f.it as usize][0] == NIL {
                f.it += 1;
            }
            if f.it == f.end {
                let Some(parent) = stack.pop() else {
                    break;
                };
                f = parent;
                self.after_tree_arc(&mut f);
                f.it += 1;
                continue;
            }
            let [e, w] = self.slots[f.it as usize];
            let v = f.v;
            f.w = w;
            // Unvisited slots hold their original arcs: tree arcs go down
            // to higher numbers, fronds up.
            if w > v {
                if f.starts_path() {
                    let x = self.nodes[w as usize];
                    self.join_triples(x.low1, w + x.nd - 1, v);
                    self.tstack.push(EOS);
                }
                stack.push(f);
                f = self.new_frame(w);
            } else {
                if f.starts_path() {
                    self.join_triples(w, v, v);
                }
                self.estack.push(e);
                f.it += 1;
            }
        }
        keep(stack, |k| &mut k.frames);
    }

    /// What `PathSearch(v)` does after returning from the tree arc at `f.it`:
    /// type-2 pairs, then a type-1 pair, then triple-stack maintenance.
    fn after_tree_arc(&mut self, f: &mut Frame) {
        let v = f.v;
        self.estack.push(self.nodes[f.w as usize].tree_arc);
        let w = self.split_type2_pairs(f);
        self.split_type1_pair(f, w);

        if f.starts_path() {
            while self.top().a != 0 {
                self.tpop();
            }
            self.tpop();
        }
        loop {
            let t = self.top();
            if t.a == 0 || t.b == v || self.high(v) <= t.h {
                break;
            }
            self.tpop();
        }
        f.outv -= 1;
    }

    /// Splits off the components of the type-2 separation pairs `(a, b)`
    /// with `a = v` found on the triple stack or at a child `w` of degree 2
    /// (`f.v = v`, returning from the tree arc at `f.it` to `f.w`). Returns
    /// the node that tree arc leads to afterwards (the last pair's `b`, or
    /// `f.w` when there is none).
    #[inline(always)]
    fn split_type2_pairs(&mut self, f: &Frame) -> u32 {
        let v = f.v;
        let it = f.it;
        let mut w = f.w;
        while v != ROOT && (self.top().a == v || self.deg2_down(w)) {
            let Triple { a, b, .. } = self.top();
            if a == v && self.nodes[b as usize].father == a {
                self.tpop();
                continue;
            }
            let mut e_ab = NIL;
            let mut evirt;
            let x;
            if self.deg2_down(w) {
                let e1 = self.estack.pop().expect("estack");
                let e2 = self.estack.pop().expect("estack");
                self.adj_del_edge(e2);
                x = self.edges[e2 as usize].ends[1];
                evirt = self.new_edge(v, x);
                self.nodes[x as usize].degree -= 1;
                self.nodes[v as usize].degree -= 1;
                self.push_comp(CompKind::Polygon, [e1, e2, evirt]);
                if let Some(&top) = self.estack.last() {
                    if self.edges[top as usize].ends == [x, v] {
                        e_ab = top;
                        self.estack.pop();
                        self.adj_del_edge(e_ab);
                        self.del_high(e_ab);
                    }
                }
            } else {
                let h = self.tpop().h;
                let begin = self.comp_edges.len();
                while let Some(&xy) = self.estack.last() {
                    let [xs, xt] = self.edges[xy as usize].ends;
                    if !(a <= xs && xs <= h && a <= xt && xt <= h) {
                        break;
                    }
                    self.estack.pop();
                    if (xs == a && xt == b) || (xt == a && xs == b) {
                        e_ab = xy;
                        self.adj_del_edge(xy);
                        self.del_high(xy);
                    } else {
                        if self.edges[xy as usize].slot != it {
                            self.adj_del_edge(xy);
                            self.del_high(xy);
                        }
                        self.comp_edges.push(xy);
                        self.nodes[xs as usize].degree -= 1;
                        self.nodes[xt as usize].degree -= 1;
                    }
                }
                evirt = self.new_edge(a, b);
                self.comp_edges.push(evirt);
                self.finish_tric_or_poly(begin);
                x = b;
            }
            if e_ab != NIL {
                let ev2 = self.new_edge(v, x);
                self.push_comp(CompKind::Bond, [e_ab, evirt, ev2]);
                evirt = ev2;
                self.nodes[x as usize].degree -= 1;
                self.nodes[v as usize].degree -= 1;
            }
            self.estack.push(evirt);
            self.set_slot(it, evirt);
            self.edges[evirt as usize].kind = EdgeType::Tree;
            self.nodes[x as usize].degree += 1;
            self.nodes[v as usize].degree += 1;
            self.nodes[x as usize].father = v;
            self.nodes[x as usize].tree_arc = evirt;
            w = x;
        }
        w
    }

    /// Splits off the component of the type-1 separation pair
    /// `(lowpt1(w), v)` when there is one (`f.v = v`, `w` the child the
    /// tree arc at `f.it` leads to).
    #[inline(always)]
    fn split_type1_pair(&mut self, f: &Frame, w: u32) {
        let v = f.v;
        let it = f.it;
        let wn = self.nodes[w as usize];
        let l1 = wn.low1;
        if wn.low2 >= v && l1 < v && (self.nodes[v as usize].father != ROOT || f.outv >= 2) {
            let begin = self.comp_edges.len();
            let (mut xx, mut y) = (0u32, 0u32);
            let hi = w + wn.nd;
            while let Some(&xy) = self.estack.last() {
                [xx, y] = self.edges[xy as usize].ends;
                if !((w <= xx && xx < hi) || (w <= y && y < hi)) {
                    break;
                }
                self.estack.pop();
                self.comp_edges.push(xy);
                self.del_high(xy);
                self.nodes[xx as usize].degree -= 1;
                self.nodes[y as usize].degree -= 1;
            }
            let mut evirt = self.new_edge(v, l1);
            self.comp_edges.push(evirt);
            self.finish_tric_or_poly(begin);
            if (xx == v && y == l1) || (y == v && xx == l1) {
                if let Some(eh) = self.estack.pop() {
                    if self.edges[eh as usize].slot != it {
                        self.adj_del_edge(eh);
                    }
                    let ev2 = self.new_edge(v, l1);
                    self.push_comp(CompKind::Bond, [eh, evirt, ev2]);
                    self.edges[ev2 as usize].high = self.edges[eh as usize].high;
                    self.edges[eh as usize].high = NIL;
                    evirt = ev2;
                    self.nodes[v as usize].degree -= 1;
                    self.nodes[l1 as usize].degree -= 1;
                }
            }
            if l1 != self.nodes[v as usize].father {
                self.estack.push(evirt);
                self.set_slot(it, evirt);
                if self.edges[evirt as usize].high == NIL && self.high(l1) < v {
                    self.edges[evirt as usize].high = self.high_push_front(l1, v);
                }
                self.nodes[v as usize].degree += 1;
                self.nodes[l1 as usize].degree += 1;
            } else {
                self.adj_del_slot(it);
                let ev2 = self.new_edge(l1, v);
                let eh = self.nodes[v as usize].tree_arc;
                self.push_comp(CompKind::Bond, [evirt, ev2, eh]);
                self.nodes[v as usize].tree_arc = ev2;
                let s = self.edges[eh as usize].slot;
                self.edges[ev2 as usize].kind = EdgeType::Tree;
                self.set_slot(s, ev2);
            }
        }
    }

    /// Joins bonds with bonds and polygons with polygons across shared
    /// virtual edges (which disappear), giving the unique triconnected
    /// components; `real` is the number of input arcs.
    fn merge_bonds_and_polygons(&self, real: usize) -> Vec<(CompKind, Vec<usize>)> {
        /// Marks a virtual edge that disappears in a merge.
        const DROPPED: u32 = NIL - 1;
        let k = self.comps.len();
        let edge_count = self.edges.len();
        let range = |i: usize| {
            let end = self
                .comps
                .get(i + 1)
                .map_or(self.comp_edges.len(), |c| c.1 as usize);
            self.comps[i].1 as usize..end
        };
        // The two components of each virtual edge `real + i` at index `i`.
        let mut first = take(edge_count - real, NIL);
        let mut second = take(edge_count - real, NIL);
        for i in 0..k {
            for &e in &self.comp_edges[range(i)] {
                if let Some(v) = (e as usize).checked_sub(real) {
                    if first[v] == NIL {
                        first[v] = i as u32;
                    } else {
                        second[v] = i as u32;
                    }
                }
            }
        }
        // merged components; numbered below by their first split component,
        // so which member names a set does not matter
        let mut merged = DisjointSets::from_parents(take_from(0..k as u32));
        for v in 0..edge_count - real {
            let (i, j) = (first[v], second[v]);
            if i == NIL || j == NIL {
                continue;
            }
            let (ki, kj) = (self.comps[i as usize].0, self.comps[j as usize].0);
            if ki == kj && ki != CompKind::Triconnected {
                merged.union(i, j);
                first[v] = DROPPED;
            }
        }
        let kept = |e: &&u32| (**e as usize) < real || first[**e as usize - real] != DROPPED;
        // Merged components in order of their first split component.
        let mut root_index = take(k, NIL);
        let mut target = take(k, 0);
        let mut sizes: Vec<(CompKind, usize)> = Vec::new();
        for (i, t) in target.iter_mut().enumerate() {
            let r = merged.find(i as u32) as usize;
            if root_index[r] == NIL {
                root_index[r] = sizes.len() as u32;
                sizes.push((self.comps[i].0, 0));
            }
            *t = root_index[r];
            sizes[root_index[r] as usize].1 +=
                self.comp_edges[range(i)].iter().filter(kept).count();
        }
        let mut out: Vec<(CompKind, Vec<usize>)> = sizes
            .iter()
            .map(|&(kind, size)| (kind, Vec::with_capacity(size)))
            .collect();
        for (i, &t) in target.iter().enumerate() {
            out[t as usize].1.extend(
                self.comp_edges[range(i)]
                    .iter()
                    .filter(kept)
                    .map(|&e| e as usize),
            );
        }
        for v in [first, second, merged.into_parents(), root_index, target] {
            give(v);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;
    use proptest::sample::Index;
    use proptest::strategy::ValueTree;

    /// A random biconnected loop-free multigraph: a cycle with ears
    /// (paths between two distinct nodes), sometimes a hub joined to many
    /// nodes (long adjacency lists), some parallel arcs, nodes and arcs
    /// shuffled. `big` gives longer cycles and more ears. Its choices come
    /// from `r`: `r.below(k)` picks one of `0..k`.
    fn random_block(r: &mut Picks, big: bool) -> (usize, Vec<[usize; 2]>) {
        let c = 2 + r.below(if big { 60 } else { 6 });
        let mut n = c;
        let mut arcs: Vec<[usize; 2]> = (0..c).map(|i| [i, (i + 1) % c]).collect();
        if c == 2 {
            arcs.push([0, 1]);
        }
        for _ in 0..r.below(if big { 200 } else { 12 }) {
            let (a, b) = (r.below(n), r.below(n));
            if a == b {
                continue;
            }
            let mut prev = a;
            for _ in 0..r.below(3) {
                arcs.push([prev, n]);
                prev = n;
                n += 1;
            }
            arcs.push([prev, b]);
        }
        if r.below(4) == 0 {
            let hub = r.below(n);
            for x in 0..n {
                if x != hub && r.below(3) != 0 {
                    arcs.push([hub, x]);
                }
            }
        }
        for _ in 0..r.below(4) {
            let e = arcs[r.below(arcs.len())];
            arcs.push(if r.below(2) == 0 { e } else { [e[1], e[0]] });
        }
        let mut perm: Vec<usize> = (0..n).collect();
        for i in (1..n).rev() {
            perm.swap(i, r.below(i + 1));
        }
        for i in (1..arcs.len()).rev() {
            arcs.swap(i, r.below(i + 1));
        }
        let arcs = arcs.iter().map(|e| [perm[e[0]], perm[e[1]]]).collect();
        (n, arcs)
    }

    /// Every input arc lies in exactly one component and every virtual
    /// edge in two (or none, when a merge dropped it); input arcs keep
    /// their ends.
    fn check_edge_counts(arcs: &[[usize; 2]], c: &Components) {
        let mut times = vec![0; c.ends.len()];
        for (_, edges) in &c.comps {
            for &e in edges {
                times[e] += 1;
            }
        }
        for (e, &k) in times.iter().enumerate() {
            if e < arcs.len() {
                assert_eq!(k, 1, "arc {e}");
            } else {
                assert!(k == 0 || k == 2, "virtual edge {e} in {k} components");
            }
        }
        assert_eq!(&c.ends[..arcs.len()], arcs);
    }

    /// Choices made by proptest for [`random_block`]: each takes the next
    /// index, the first option (0) once they run out.
    struct Picks {
        picks: Vec<Index>,
        next: usize,
    }

    impl Picks {
        fn below(&mut self, k: usize) -> usize {
            let choice = self.picks.get(self.next).map_or(0, |i| i.index(k));
            self.next += 1;
            choice
        }
    }

    /// Graphs of [`random_block`], one in three big.
    fn random_blocks() -> impl Strategy<Value = (usize, Vec<[usize; 2]>)> {
        prop::bool::weighted(1.0 / 3.0)
            .prop_flat_map(|big| {
                // enough choices for the biggest block of each kind
                let len = if big { 3000 } else { 200 };
                (Just(big), proptest::collection::vec(any::<Index>(), len))
            })
            .prop_map(|(big, picks)| random_block(&mut Picks { picks, next: 0 }, big))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(3000))]

        #[test]
        fn bucket_sorted_lists_give_the_same_components((n, arcs) in random_blocks()) {
            prop_assume!(n >= 3);
            let usual = triconnected_components(n, &arcs);
            check_edge_counts(&arcs, &usual);
            for short_list in [0, 1, 2] {
                let c = components_with(n, &arcs, short_list);
                prop_assert_eq!(&c.ends, &usual.ends);
                prop_assert_eq!(&c.comps, &usual.comps);
            }
        }
    }

    /// The blocks above often have a hub with a long adjacency list.
    #[test]
    fn random_blocks_have_long_lists() {
        let mut runner = proptest::test_runner::TestRunner::deterministic();
        let long_lists = (0..3000)
            .filter(|_| {
                let (n, arcs) = random_blocks().new_tree(&mut runner).unwrap().current();
                arcs.len() > 2 * SHORT_LIST + n
            })
            .count();
        assert!(long_lists > 100, "only {long_lists} graphs with a hub");
    }

    #[test]
    fn wheel_is_one_triconnected_component() {
        // hub 0 with rim 1..=k: a list longer than SHORT_LIST at the hub
        let k = 3 * SHORT_LIST;
        let mut arcs: Vec<[usize; 2]> = (1..=k).map(|i| [0, i]).collect();
        arcs.extend((1..=k).map(|i| [i, i % k + 1]));
        let c = triconnected_components(k + 1, &arcs);
        assert_eq!(c.comps.len(), 1);
        assert_eq!(c.comps[0].0, CompKind::Triconnected);
        assert_eq!(c.comps[0].1.len(), 2 * k);
    }
}
