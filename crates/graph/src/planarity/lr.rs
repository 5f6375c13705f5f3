//! The left–right planarity test (de Fraysseix–Rosenstiehl, in the
//! formulation of U. Brandes, "The Left-Right Planarity Test", 2009) on a
//! simple graph given as an edge list. Every phase is an iterative DFS over
//! flat arrays, so the whole test runs in O(n + m) time and memory.

use crate::cache::prefetch;
use crate::graph::{Adjacency, Entry};
use crate::scratch::{give, take, take_from};

/// "No edge / no value" marker for the `u32` arrays.
const NONE: u32 = u32::MAX;

/// An interval of return edges `[low, high]` on one side of a conflict pair.
#[derive(Clone, Copy, Debug)]
struct Interval {
    low: u32,
    high: u32,
}

impl Interval {
    const EMPTY: Interval = Interval {
        low: NONE,
        high: NONE,
    };
    fn is_empty(&self) -> bool {
        self.low == NONE && self.high == NONE
    }
}

/// Two intervals of return edges that must lie on different sides.
#[derive(Clone, Copy, Debug)]
struct ConflictPair {
    left: Interval,
    right: Interval,
}

impl ConflictPair {
    fn swap(&mut self) {
        std::mem::swap(&mut self.left, &mut self.right);
    }
}

/// A rotation system of the simple graph, node by node in DFS preorder:
/// the `i`-th node is `node[i]` (input id) and its darts are
/// `darts[start[i]..start[i + 1]]` in cyclic order, dart `2e` leaving the
/// DFS tail of input edge `e` and `2e + 1` its DFS head.
pub(crate) struct SimpleRotation {
    pub(crate) node: Vec<u32>,
    pub(crate) start: Vec<u32>,
    pub(crate) darts: Vec<u32>,
}

/// The adjacency the orientation DFS walks: the graph's own when the graph
/// is simple (its arcs are then the edges, in the same order), else one
/// built for the edge list. Either way every entry names the range of the
/// node it leads to, so that going down to a node costs one cache miss (its
/// entries) rather than two (a record saying where they are, then them).
enum Adj<'g> {
    Graph(&'g Adjacency),
    Built {
        start: Vec<u32>,
        entries: Vec<Entry>,
    },
}

impl Adj<'_> {
    fn start(&self) -> &[u32] {
        match self {
            Adj::Graph(a) => &a.start,
            Adj::Built { start, .. } => start,
        }
    }

    fn entries(&self) -> &[Entry] {
        match self {
            Adj::Graph(a) => &a.entries,
            Adj::Built { entries, .. } => entries,
        }
    }

    /// Hands a built adjacency's index array back to the scratch pool.
    fn recycle(&mut self) {
        let done = Adj::Built {
            start: Vec::new(),
            entries: Vec::new(),
        };
        if let Adj::Built { start, .. } = std::mem::replace(self, done) {
            give(start);
        }
    }
}

/// State of one run of the test on a simple graph with `n` nodes.
pub(crate) struct Lr<'g> {
    n: usize,
    /// Both ends of every edge; after orientation `src -> dst` is the DFS direction.
    src: Vec<u32>,
    dst: Vec<u32>,
    /// Undirected adjacency, until the renumbering: an entry's `arc` is the
    /// edge, its `neighbour` the node at the other end.
    adj: Adj<'g>,
    height: Vec<u32>,
    parent_edge: Vec<u32>,
    lowpt: Vec<u32>,
    lowpt2: Vec<u32>,
    nesting: Vec<i32>,
    /// Outgoing (oriented) edges of every node sorted by nesting depth, CSR.
    out_start: Vec<u32>,
    out: Vec<u32>,
    roots: Vec<u32>,
    /// Nodes in DFS preorder (filled by the orientation).
    preorder: Vec<u32>,
    /// After [`Lr::renumber`]: original id of each node and edge.
    old_vertex: Vec<u32>,
    old_edge: Vec<u32>,
    // testing phase
    stack: Vec<ConflictPair>,
    stack_bottom: Vec<u32>,
    lowpt_edge: Vec<u32>,
    refs: Vec<u32>,
    side: Vec<i8>,
}

impl<'g> Lr<'g> {
    /// Prepares the test for the simple graph with `n` nodes and `edges`
    /// (no loops, no duplicates — the caller guarantees it).
    pub(crate) fn new(n: usize, edges: &[(u32, u32)]) -> Lr<'static> {
        let mut deg = take(n + 1, 0);
        for &(u, v) in edges {
            deg[u as usize] += 1;
            deg[v as usize] += 1;
        }
        let mut start = take(n + 1, 0);
        for v in 0..n {
            start[v + 1] = start[v] + deg[v];
        }
        give(deg);
        let mut fill = take_from(start[..n].iter().copied());
        let blank = Entry {
            neighbour: 0,
            arc: 0,
            neighbour_start: 0,
            neighbour_end: 0,
        };
        let mut entries = vec![blank; 2 * edges.len()];
        for (e, &(u, v)) in edges.iter().enumerate() {
            for (at, other) in [(u, v), (v, u)] {
                let entry = &mut entries[fill[at as usize] as usize];
                entry.arc = e as u32;
                entry.neighbour = other;
                fill[at as usize] += 1;
            }
        }
        give(fill);
        for entry in &mut entries {
            entry.neighbour_start = start[entry.neighbour as usize];
            entry.neighbour_end = start[entry.neighbour as usize + 1];
        }
        Lr::with_adjacency(n, edges, Adj::Built { start, entries })
    }

    /// Prepares the test for a simple graph given with its own adjacency:
    /// `edges[a]` must be the ends of the graph's arc `a`.
    pub(crate) fn on_graph(n: usize, edges: &[(u32, u32)], adjacency: &'g Adjacency) -> Lr<'g> {
        Lr::with_adjacency(n, edges, Adj::Graph(adjacency))
    }

    fn with_adjacency(n: usize, edges: &[(u32, u32)], adj: Adj<'g>) -> Lr<'g> {
        let m = edges.len();
        Lr {
            n,
            src: take_from(edges.iter().map(|e| e.0)),
            dst: take_from(edges.iter().map(|e| e.1)),
            adj,
            height: take(n, NONE),
            parent_edge: take(n, NONE),
            lowpt: take(m, 0),
            lowpt2: take(m, 0),
            nesting: vec![0; m],
            out_start: Vec::new(),
            out: Vec::new(),
            roots: Vec::new(),
            preorder: take(0, 0),
            old_vertex: Vec::new(),
            old_edge: Vec::new(),
            stack: Vec::new(),
            stack_bottom: take(m, 0),
            lowpt_edge: take(m, NONE),
            refs: take(m, NONE),
            side: vec![1; m],
        }
    }

    /// Runs orientation and testing; true when the graph is planar.
    pub(crate) fn run_test(&mut self) -> bool {
        let m = self.src.len();
        if self.n >= 3 && m > 3 * self.n - 6 {
            return false;
        }
        self.orient();
        self.renumber();
        self.test()
    }

    /// Phase 1: DFS orientation, heights, lowpoints and nesting depths.
    ///
    /// The nodes come in the caller's (often random) order, so every node
    /// reached is a cache miss. Each adjacency entry names the range of the
    /// node it leads to, so going down costs one miss (its entries); the
    /// heights read for every neighbour are a 4-byte array, fetched ahead.
    fn orient(&mut self) {
        // frame: node, next adjacency index, end of its adjacency, its height, its parent edge
        let mut frames: Vec<(u32, u32, u32, u32, u32)> = Vec::with_capacity(self.n);
        for s in 0..self.n {
            if self.height[s] != NONE {
                continue;
            }
            self.height[s] = 0;
            self.roots.push(s as u32);
            self.preorder.push(s as u32);
            let (ss, se) = (self.adj.start()[s], self.adj.start()[s + 1]);
            frames.push((s as u32, ss, se, 0, NONE));
            while let Some(&(v, i, end, hv, pe)) = frames.last() {
                if i < end {
                    let top = frames.len() - 1;
                    frames[top].1 = i + 1;
                    let entry = self.adj.entries()[i as usize];
                    let (e, w) = (entry.arc, entry.neighbour);
                    if e == pe {
                        continue;
                    }
                    let hw = self.height[w as usize];
                    let eu = e as usize;
                    if hw == NONE {
                        // tree edge; finished when w is
                        self.height[w as usize] = hv + 1;
                        self.parent_edge[w as usize] = e;
                        let (ws, we) = (entry.neighbour_start, entry.neighbour_end);
                        self.src[eu] = v;
                        self.dst[eu] = w;
                        self.lowpt[eu] = hv;
                        self.lowpt2[eu] = hv;
                        self.preorder.push(w);
                        // w's entries are read next, and where they lead:
                        // start fetching the neighbours' entries and heights
                        let entries = self.adj.entries();
                        for x in &entries[ws as usize..we as usize] {
                            prefetch(&entries[x.neighbour_start as usize]);
                            prefetch(&self.height[x.neighbour as usize]);
                        }
                        frames.push((w, ws, we, hv + 1, e));
                    } else if hw < hv {
                        // back edge to an ancestor (in a DFS of a simple
                        // graph every non-tree edge joins ancestor and
                        // descendant; hw > hv means the descendant w
                        // already oriented it towards v)
                        self.src[eu] = v;
                        self.dst[eu] = w;
                        self.lowpt[eu] = hw;
                        self.lowpt2[eu] = hv;
                        self.finish_orient_edge(eu, hv, pe);
                    }
                } else {
                    frames.pop();
                    if let Some(&(_, _, _, hp, pp)) = frames.last() {
                        self.finish_orient_edge(pe as usize, hp, pp);
                    }
                }
            }
        }
    }

    /// Nesting depth of `e = (v, w)` and the lowpoint update of v's parent
    /// edge `pe` (`hv` the height of v).
    fn finish_orient_edge(&mut self, e: usize, hv: u32, pe: u32) {
        let mut nd = 2 * self.lowpt[e] as i32;
        if self.lowpt2[e] < hv {
            nd += 1; // chordal
        }
        self.nesting[e] = nd;
        if pe == NONE {
            return;
        }
        let pe = pe as usize;
        let (le, l2e) = (self.lowpt[e], self.lowpt2[e]);
        if le < self.lowpt[pe] {
            self.lowpt2[pe] = self.lowpt[pe].min(l2e);
            self.lowpt[pe] = le;
        } else if le > self.lowpt[pe] {
            self.lowpt2[pe] = self.lowpt2[pe].min(le);
        } else {
            self.lowpt2[pe] = self.lowpt2[pe].min(l2e);
        }
    }

    /// Renumbers nodes in DFS preorder and edges in the order of the sorted
    /// outgoing lists, so that the testing and embedding DFS walk memory
    /// mostly sequentially (a large win on big graphs). Keeps the maps back.
    fn renumber(&mut self) {
        self.sort_out_edges(false);
        let n = self.n;
        let m = self.src.len();
        let mut new_v = take(n, 0);
        for (i, &v) in self.preorder.iter().enumerate() {
            new_v[v as usize] = i as u32;
        }
        // edges sorted by (new src, nesting): the nesting order of every
        // node's outgoing edges (self.out, grouped by old src), node by
        // node in preorder
        let mut out_start = take(n + 1, 0);
        let mut old_edge = take(m, 0);
        let mut new_e = take(m, 0);
        let mut base = 0;
        for (i, &old) in self.preorder.iter().enumerate() {
            let (a, b) = (
                self.out_start[old as usize] as usize,
                self.out_start[old as usize + 1] as usize,
            );
            for (k, &e) in self.out[a..b].iter().enumerate() {
                old_edge[base + k] = e;
                new_e[e as usize] = (base + k) as u32;
            }
            base += b - a;
            out_start[i + 1] = base as u32;
        }
        let permute = |a: &[u32]| take_from(old_edge.iter().map(|&e| a[e as usize]));
        let src = take_from(
            old_edge
                .iter()
                .map(|&e| new_v[self.src[e as usize] as usize]),
        );
        let dst = take_from(
            old_edge
                .iter()
                .map(|&e| new_v[self.dst[e as usize] as usize]),
        );
        let lowpt = permute(&self.lowpt);
        give(std::mem::replace(&mut self.lowpt, lowpt));
        let lowpt2 = permute(&self.lowpt2);
        give(std::mem::replace(&mut self.lowpt2, lowpt2));
        self.nesting = old_edge.iter().map(|&e| self.nesting[e as usize]).collect();
        give(std::mem::replace(&mut self.src, src));
        give(std::mem::replace(&mut self.dst, dst));
        let mut height = take(n, 0);
        let mut parent_edge = take(n, NONE);
        for (i, &old) in self.preorder.iter().enumerate() {
            height[i] = self.height[old as usize];
            let pe = self.parent_edge[old as usize];
            if pe != NONE {
                parent_edge[i] = new_e[pe as usize];
            }
        }
        give(std::mem::replace(&mut self.height, height));
        give(std::mem::replace(&mut self.parent_edge, parent_edge));
        for r in &mut self.roots {
            *r = new_v[*r as usize];
        }
        give(new_v);
        give(new_e);
        give(std::mem::replace(&mut self.out_start, out_start));
        give(std::mem::replace(&mut self.out, take_from(0..m as u32)));
        give(std::mem::replace(
            &mut self.old_vertex,
            std::mem::take(&mut self.preorder),
        ));
        give(std::mem::replace(&mut self.old_edge, old_edge));
        self.adj.recycle();
    }

    /// Bucket-sorts the outgoing edges of every node by (signed) nesting depth.
    fn sort_out_edges(&mut self, signed: bool) {
        let m = self.src.len();
        let offset = if signed { 2 * self.n as i32 + 2 } else { 0 };
        let buckets = (2 * offset + 2 * self.n as i32 + 4) as usize;
        let mut count = take(buckets + 1, 0);
        for e in 0..m {
            count[(self.nesting[e] + offset) as usize + 1] += 1;
        }
        for b in 0..buckets {
            count[b + 1] += count[b];
        }
        let mut sorted = take(m, 0);
        for e in 0..m {
            let b = (self.nesting[e] + offset) as usize;
            sorted[count[b] as usize] = e as u32;
            count[b] += 1;
        }
        give(count);
        let mut out_start = take(self.n + 1, 0);
        for e in 0..m {
            out_start[self.src[e] as usize + 1] += 1;
        }
        for v in 0..self.n {
            out_start[v + 1] += out_start[v];
        }
        let mut fill = take_from(out_start[..self.n].iter().copied());
        let mut out = take(m, 0);
        for &e in &sorted {
            let s = self.src[e as usize] as usize;
            out[fill[s] as usize] = e;
            fill[s] += 1;
        }
        give(sorted);
        give(fill);
        give(std::mem::replace(&mut self.out_start, out_start));
        give(std::mem::replace(&mut self.out, out));
    }

    fn lowest(&self, p: &ConflictPair) -> u32 {
        if p.left.is_empty() {
            return self.lowpt[p.right.low as usize];
        }
        if p.right.is_empty() {
            return self.lowpt[p.left.low as usize];
        }
        self.lowpt[p.left.low as usize].min(self.lowpt[p.right.low as usize])
    }

    fn conflicting(&self, i: &Interval, b: usize) -> bool {
        !i.is_empty() && self.lowpt[i.high as usize] > self.lowpt[b]
    }

    /// Phase 2: the testing DFS with the stack of conflict pairs.
    fn test(&mut self) -> bool {
        let mut frames: Vec<(u32, u32)> = Vec::new();
        let roots = std::mem::take(&mut self.roots);
        for &r in &roots {
            frames.push((r, self.out_start[r as usize]));
            while let Some(&(v, i)) = frames.last() {
                let vu = v as usize;
                if i < self.out_start[vu + 1] {
                    let ei = self.out[i as usize] as usize;
                    self.stack_bottom[ei] = self.stack.len() as u32;
                    let w = self.dst[ei] as usize;
                    if self.parent_edge[w] == ei as u32 {
                        frames.push((w as u32, self.out_start[w]));
                        continue;
                    }
                    self.lowpt_edge[ei] = ei as u32;
                    self.stack.push(ConflictPair {
                        left: Interval::EMPTY,
                        right: Interval {
                            low: ei as u32,
                            high: ei as u32,
                        },
                    });
                    if !self.integrate(vu, ei, i) {
                        self.roots = roots;
                        return false;
                    }
                    let top = frames.len() - 1;
                    frames[top].1 = i + 1;
                } else {
                    frames.pop();
                    let e = self.parent_edge[vu];
                    if e != NONE {
                        self.remove_back_edges(e as usize);
                        let top = frames.len() - 1;
                        let (u, j) = frames[top];
                        if !self.integrate(u as usize, e as usize, j) {
                            self.roots = roots;
                            return false;
                        }
                        frames[top].1 = j + 1;
                    }
                }
            }
        }
        self.roots = roots;
        true
    }

    /// After edge `ei` (the `i`-th outgoing edge of `v`) is done: integrate its return edges.
    fn integrate(&mut self, v: usize, ei: usize, i: u32) -> bool {
        if self.lowpt[ei] < self.height[v] {
            let e = self.parent_edge[v] as usize;
            if i == self.out_start[v] {
                self.lowpt_edge[e] = self.lowpt_edge[ei];
            } else if !self.add_constraints(ei, e) {
                return false;
            }
        }
        true
    }

    fn add_constraints(&mut self, ei: usize, e: usize) -> bool {
        let mut p = ConflictPair {
            left: Interval::EMPTY,
            right: Interval::EMPTY,
        };
        // merge return edges of ei into p.right
        loop {
            let mut q = self.stack.pop().expect("conflict pair of ei");
            if !q.left.is_empty() {
                q.swap();
            }
            if !q.left.is_empty() {
                return false;
            }
            if self.lowpt[q.right.low as usize] > self.lowpt[e] {
                if p.right.is_empty() {
                    p.right = q.right;
                } else {
                    self.refs[p.right.low as usize] = q.right.high;
                }
                p.right.low = q.right.low;
            } else {
                self.refs[q.right.low as usize] = self.lowpt_edge[e];
            }
            if self.stack.len() as u32 == self.stack_bottom[ei] {
                break;
            }
        }
        // merge conflicting return edges of earlier siblings into p.left
        while let Some(top) = self.stack.last() {
            if !(self.conflicting(&top.left, ei) || self.conflicting(&top.right, ei)) {
                break;
            }
            let mut q = self.stack.pop().expect("non-empty");
            if self.conflicting(&q.right, ei) {
                q.swap();
            }
            if self.conflicting(&q.right, ei) {
                return false;
            }
            self.refs[p.right.low as usize] = q.right.high;
            if q.right.low != NONE {
                p.right.low = q.right.low;
            }
            if p.left.is_empty() {
                p.left = q.left;
            } else {
                self.refs[p.left.low as usize] = q.left.high;
            }
            p.left.low = q.left.low;
        }
        if !(p.left.is_empty() && p.right.is_empty()) {
            self.stack.push(p);
        }
        true
    }

    fn remove_back_edges(&mut self, e: usize) {
        let u = self.src[e];
        let hu = self.height[u as usize];
        while let Some(top) = self.stack.last() {
            if self.lowest(top) != hu {
                break;
            }
            let p = self.stack.pop().expect("non-empty");
            if p.left.low != NONE {
                self.side[p.left.low as usize] = -1;
            }
        }
        if let Some(mut p) = self.stack.pop() {
            while p.left.high != NONE && self.dst[p.left.high as usize] == u {
                p.left.high = self.refs[p.left.high as usize];
            }
            if p.left.high == NONE && p.left.low != NONE {
                self.refs[p.left.low as usize] = p.right.low;
                self.side[p.left.low as usize] = -1;
                p.left.low = NONE;
            }
            while p.right.high != NONE && self.dst[p.right.high as usize] == u {
                p.right.high = self.refs[p.right.high as usize];
            }
            if p.right.high == NONE && p.right.low != NONE {
                self.refs[p.right.low as usize] = p.left.low;
                self.side[p.right.low as usize] = -1;
                p.right.low = NONE;
            }
            self.stack.push(p);
        }
        if self.lowpt[e] < hu {
            if let Some(top) = self.stack.last() {
                let (hl, hr) = (top.left.high, top.right.high);
                self.refs[e] = if hl != NONE
                    && (hr == NONE || self.lowpt[hl as usize] > self.lowpt[hr as usize])
                {
                    hl
                } else {
                    hr
                };
            }
        }
    }

    /// Resolves the side of `e` relative to its reference edges (iteratively).
    fn sign(&mut self, e: usize, chain: &mut Vec<u32>) -> i8 {
        chain.clear();
        let mut x = e as u32;
        while self.refs[x as usize] != NONE {
            chain.push(x);
            x = self.refs[x as usize];
        }
        for &y in chain.iter().rev() {
            let y = y as usize;
            let r = self.refs[y] as usize;
            self.side[y] *= self.side[r];
            self.refs[y] = NONE;
        }
        self.side[e]
    }

    /// Phase 3, after a successful [`Lr::run_test`]: the rotation system.
    pub(crate) fn embed(mut self) -> SimpleRotation {
        let m = self.src.len();
        let mut chain = Vec::new();
        for e in 0..m {
            let s = self.sign(e, &mut chain) as i32;
            self.nesting[e] *= s;
        }
        self.sort_out_edges(true);
        // doubly linked cyclic lists of darts: dart 2e at src, 2e+1 at dst
        let mut cw = take(2 * m, NONE);
        let mut ccw = take(2 * m, NONE);
        let mut first = take(self.n, NONE);
        fn insert_cw_after(cw: &mut [u32], ccw: &mut [u32], reference: u32, d: u32) {
            let after = cw[reference as usize];
            cw[reference as usize] = d;
            cw[d as usize] = after;
            ccw[after as usize] = d;
            ccw[d as usize] = reference;
        }
        for (v, first_v) in first.iter_mut().enumerate() {
            let mut prev = NONE;
            for k in self.out_start[v]..self.out_start[v + 1] {
                let d = 2 * self.out[k as usize];
                if prev == NONE {
                    cw[d as usize] = d;
                    ccw[d as usize] = d;
                    *first_v = d;
                } else {
                    insert_cw_after(&mut cw, &mut ccw, prev, d);
                }
                prev = d;
            }
        }
        let mut left_ref = take(self.n, NONE);
        let mut right_ref = take(self.n, NONE);
        let mut frames: Vec<(u32, u32)> = Vec::new();
        let roots = std::mem::take(&mut self.roots);
        for &r in &roots {
            frames.push((r, self.out_start[r as usize]));
            while let Some(&(v, i)) = frames.last() {
                let vu = v as usize;
                if i >= self.out_start[vu + 1] {
                    frames.pop();
                    continue;
                }
                let top = frames.len() - 1;
                frames[top].1 = i + 1;
                let ei = self.out[i as usize];
                let w = self.dst[ei as usize] as usize;
                let d = 2 * ei + 1; // the dart at w
                if self.parent_edge[w] == ei {
                    // add d as first at w
                    if first[w] == NONE {
                        cw[d as usize] = d;
                        ccw[d as usize] = d;
                    } else {
                        let before = ccw[first[w] as usize];
                        insert_cw_after(&mut cw, &mut ccw, before, d);
                    }
                    first[w] = d;
                    left_ref[vu] = 2 * ei;
                    right_ref[vu] = 2 * ei;
                    frames.push((w as u32, self.out_start[w]));
                } else if self.side[ei as usize] == 1 {
                    insert_cw_after(&mut cw, &mut ccw, right_ref[w], d);
                } else {
                    let reference = left_ref[w];
                    let before = ccw[reference as usize];
                    insert_cw_after(&mut cw, &mut ccw, before, d);
                    if first[w] == reference {
                        first[w] = d;
                    }
                    left_ref[w] = d;
                }
            }
        }
        // read the lists counter-clockwise (the order in which faces are traced
        // by "next after the twin")
        give(left_ref);
        give(right_ref);
        self.roots = roots;
        let mut start = take(0, 0);
        start.reserve(self.n + 1);
        let mut darts = take(2 * m, 0);
        darts.clear();
        start.push(0u32);
        for &f in &first {
            if f != NONE {
                let mut d = f;
                loop {
                    darts.push(2 * self.old_edge[(d / 2) as usize] + (d & 1));
                    d = ccw[d as usize];
                    if d == f {
                        break;
                    }
                }
            }
            start.push(darts.len() as u32);
        }
        give(cw);
        give(ccw);
        give(first);
        SimpleRotation {
            node: std::mem::take(&mut self.old_vertex),
            start,
            darts,
        }
    }
}

impl Drop for Lr<'_> {
    /// Hands the index arrays back to the thread's scratch pool.
    fn drop(&mut self) {
        self.adj.recycle();
        for v in [
            &mut self.src,
            &mut self.dst,
            &mut self.height,
            &mut self.parent_edge,
            &mut self.lowpt,
            &mut self.lowpt2,
            &mut self.out_start,
            &mut self.out,
            &mut self.roots,
            &mut self.preorder,
            &mut self.old_vertex,
            &mut self.old_edge,
            &mut self.stack_bottom,
            &mut self.lowpt_edge,
            &mut self.refs,
        ] {
            give(std::mem::take(v));
        }
    }
}

impl SimpleRotation {
    /// Hands the arrays back to the thread's scratch pool once read.
    pub(crate) fn recycle(self) {
        give(self.node);
        give(self.start);
        give(self.darts);
    }
}
