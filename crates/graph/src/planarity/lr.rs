//! The left–right planarity test (de Fraysseix–Rosenstiehl, in the
//! formulation of U. Brandes, "The Left-Right Planarity Test", 2009) on a
//! simple graph given as an edge list. Every phase is an iterative DFS over
//! flat arrays, so the whole test runs in O(n + m) time and memory.
//!
//! The orientation DFS walks the graph's own adjacency when the graph is
//! simple, else one built from the edge list with the same neighbour ranges.
//! It writes every edge into a slot of its DFS tail's range, so that the
//! renumbering that follows (nodes in DFS preorder, edges grouped by tail)
//! is one pass in order and the testing and embedding DFS walk memory
//! mostly sequentially. The nesting-depth orders are `sort_ranges`'s, the
//! index arrays come from the scratch pool and go back to it on drop.

use crate::cache::prefetch;
use crate::graph::{Adjacency, Entry};
use crate::scratch::{give, take, take_empty, take_from};
use crate::sorting::sort_ranges;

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

/// State of one run of the test on a simple graph with `n` nodes and `m` edges.
///
/// The orientation DFS walks the nodes in the caller's numbering. Everything
/// after it works in a new numbering chosen for locality: nodes in DFS
/// preorder, edges grouped by DFS tail in that order and sorted by nesting
/// depth within each node, so that the testing and embedding DFS walk
/// memory mostly sequentially (a large win on big graphs).
pub(crate) struct Lr<'g> {
    n: usize,
    m: usize,
    /// Undirected adjacency in the caller's numbering, for the orientation:
    /// an entry's `arc` is the edge, its `neighbour` the node at the other end.
    adj: Adj<'g>,
    /// Per edge of the new numbering: DFS tail and head, lowpoint (a
    /// height), nesting depth.
    src: Vec<u32>,
    dst: Vec<u32>,
    lowpt: Vec<u32>,
    nesting: Vec<i32>,
    /// Per node of the new numbering: height in the DFS forest, tree edge
    /// from the parent (`NONE` at a root).
    height: Vec<u32>,
    parent_edge: Vec<u32>,
    /// The outgoing edges of node `v` are `out_start[v]..out_start[v + 1]`;
    /// `out` lists them in the embedding's order (phase 3).
    out_start: Vec<u32>,
    out: Vec<u32>,
    roots: Vec<u32>,
    /// The caller's id of each node and edge of the new numbering.
    old_vertex: Vec<u32>,
    old_edge: Vec<u32>,
    // testing phase
    stack: Vec<ConflictPair>,
    stack_bottom: Vec<u32>,
    lowpt_edge: Vec<u32>,
    refs: Vec<u32>,
    side: Vec<i8>,
}

/// What the orientation leaves for the renumbering. Every node (in
/// preorder) owns as many slots as it has adjacency entries, and each edge
/// is written into a slot of its DFS tail: the writes of one node stay
/// together instead of scattering over arrays indexed by the caller's edge
/// ids.
struct Oriented {
    /// Per slot: `[edge, preorder number of the DFS head, lowpoint, nesting depth]`.
    slots: Vec<u32>,
    /// Per node in preorder: its first slot and the slots it used.
    slot_start: Vec<u32>,
    slot_count: Vec<u32>,
}

/// Adjacency ranges up to this long are ordered by insertion (see
/// [`sort_ranges`]).
const SHORT_RANGE: usize = 32;

/// A node on the orientation DFS path. Its height is its index in the path.
struct Frame {
    /// Next and end index into the node's adjacency entries.
    next: u32,
    end: u32,
    /// The node's preorder number.
    pre: u32,
    /// The node's first and next free slot.
    first_slot: u32,
    next_slot: u32,
    /// The tree edge from the parent (`NONE` at a root), its slot, and its
    /// lowpoint and second lowpoint so far.
    parent_edge: u32,
    parent_slot: u32,
    low: u32,
    low2: u32,
}

impl Frame {
    /// Folds the lowpoints of an edge leaving this node into those of the
    /// node's parent edge.
    fn absorb(&mut self, low: u32, low2: u32) {
        if low < self.low {
            self.low2 = self.low.min(low2);
            self.low = low;
        } else if low > self.low {
            self.low2 = self.low2.min(low);
        } else {
            self.low2 = self.low2.min(low2);
        }
    }
}

/// Nesting depth of an edge with lowpoints `low`, `low2` leaving a node at
/// height `h`: twice the lowpoint, plus one when the edge is chordal.
fn nesting_depth(low: u32, low2: u32, h: u32) -> u32 {
    2 * low + u32::from(low2 < h)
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
        Lr::with_adjacency(n, edges.len(), Adj::Built { start, entries })
    }

    /// Prepares the test for a simple graph with `n` nodes and `m` arcs,
    /// given by its own adjacency (whose arcs are then the edges).
    pub(crate) fn on_graph(n: usize, m: usize, adjacency: &'g Adjacency) -> Lr<'g> {
        Lr::with_adjacency(n, m, Adj::Graph(adjacency))
    }

    fn with_adjacency(n: usize, m: usize, adj: Adj<'g>) -> Lr<'g> {
        Lr {
            n,
            m,
            adj,
            src: Vec::new(),
            dst: Vec::new(),
            lowpt: Vec::new(),
            nesting: Vec::new(),
            height: Vec::new(),
            parent_edge: Vec::new(),
            out_start: Vec::new(),
            out: Vec::new(),
            roots: Vec::new(),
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
        if self.n >= 3 && self.m > 3 * self.n - 6 {
            return false;
        }
        let oriented = self.orient();
        self.renumber(oriented);
        self.test()
    }

    /// Phase 1: the DFS orientation with heights, lowpoints and nesting
    /// depths. Fills `roots`, `height` and `old_vertex` in preorder; the
    /// edges go into slots (see [`Oriented`]).
    ///
    /// The nodes come in the caller's (often random) order, so every node
    /// reached is a cache miss. Each adjacency entry names the range of the
    /// node it leads to, so going down costs one miss (its entries); the
    /// heights read for every neighbour are a 4-byte array, fetched ahead;
    /// the lowpoints of the tree edges on the path live in its frames.
    fn orient(&mut self) -> Oriented {
        let n = self.n;
        let entries = self.adj.entries();
        let start = self.adj.start();
        // height by the caller's node id, NONE until reached
        let mut reached = take(n, NONE);
        let mut slots = take(4 * entries.len(), 0);
        let mut slot_start = take_empty(n);
        let mut slot_count = take(n, 0);
        let mut height = take_empty(n);
        let mut preorder = take_empty(n);
        let mut free_slot = 0u32;
        let mut frames: Vec<Frame> = Vec::new();
        for s in 0..n {
            if reached[s] != NONE {
                continue;
            }
            reached[s] = 0;
            // the node to enter next: (node, its entry range, the tree
            // edge down to it and that edge's slot)
            let mut enter = Some((s as u32, start[s], start[s + 1], NONE, NONE));
            loop {
                if let Some((v, first, end, edge, slot)) = enter.take() {
                    let h = frames.len() as u32;
                    let pre = preorder.len() as u32;
                    if h == 0 {
                        self.roots.push(pre);
                    }
                    preorder.push(v);
                    height.push(h);
                    slot_start.push(free_slot);
                    frames.push(Frame {
                        next: first,
                        end,
                        pre,
                        first_slot: free_slot,
                        next_slot: free_slot,
                        parent_edge: edge,
                        parent_slot: slot,
                        // a tree edge starts with the parent's height as
                        // both lowpoints (unused at a root)
                        low: h.wrapping_sub(1),
                        low2: h.wrapping_sub(1),
                    });
                    free_slot += end - first;
                }
                let hv = match frames.len() {
                    0 => break,
                    len => (len - 1) as u32,
                };
                let top = &mut frames[hv as usize];
                if top.next < top.end {
                    let entry = entries[top.next as usize];
                    top.next += 1;
                    let (e, w) = (entry.arc, entry.neighbour);
                    if e == top.parent_edge {
                        continue;
                    }
                    let hw = reached[w as usize];
                    if hw == NONE {
                        // tree edge; its slot is written when w is finished
                        reached[w as usize] = hv + 1;
                        let slot = top.next_slot;
                        top.next_slot += 1;
                        // w's entries are read next, and where they lead:
                        // start fetching the neighbours' entries and heights
                        let (ws, we) = (entry.neighbour_start, entry.neighbour_end);
                        for x in &entries[ws as usize..we as usize] {
                            prefetch(&entries[x.neighbour_start as usize]);
                            prefetch(&reached[x.neighbour as usize]);
                        }
                        enter = Some((w, ws, we, e, slot));
                    } else if hw < hv {
                        // back edge to an ancestor (in a DFS of a simple
                        // graph every non-tree edge joins ancestor and
                        // descendant; hw > hv means the descendant w
                        // already oriented it towards v); its second
                        // lowpoint is hv, so it is not chordal
                        let slot = 4 * top.next_slot as usize;
                        top.next_slot += 1;
                        top.absorb(hw, hv);
                        let head = frames[hw as usize].pre;
                        slots[slot..slot + 4].copy_from_slice(&[e, head, hw, 2 * hw]);
                    }
                } else {
                    let done = frames.pop().expect("non-empty");
                    slot_count[done.pre as usize] = done.next_slot - done.first_slot;
                    if let Some(parent) = frames.last_mut() {
                        parent.absorb(done.low, done.low2);
                        let nd = nesting_depth(done.low, done.low2, hv - 1);
                        let slot = 4 * done.parent_slot as usize;
                        slots[slot..slot + 4].copy_from_slice(&[
                            done.parent_edge,
                            done.pre,
                            done.low,
                            nd,
                        ]);
                    }
                }
            }
        }
        give(reached);
        self.height = height;
        self.old_vertex = preorder;
        Oriented {
            slots,
            slot_start,
            slot_count,
        }
    }

    /// Moves the oriented edges from their slots into the arrays of the new
    /// numbering: each node's edges sorted by (nesting depth, caller's edge
    /// id), nodes in preorder. Hands the adjacency back.
    fn renumber(&mut self, oriented: Oriented) {
        let (n, m) = (self.n, self.m);
        let Oriented {
            mut slots,
            slot_start,
            slot_count,
        } = oriented;
        let (cells, _) = slots.as_chunks_mut::<4>();
        let ranges = (0..n).map(|v| {
            let first = slot_start[v] as usize;
            first..first + slot_count[v] as usize
        });
        sort_ranges(
            cells,
            ranges,
            |c| (c[3] as usize, c[0] as usize),
            (2 * n + 2, m),
            SHORT_RANGE,
        );
        let mut src = take(m, 0);
        let mut dst = take(m, 0);
        let mut lowpt = take(m, 0);
        let mut nesting = vec![0i32; m];
        let mut old_edge = take(m, 0);
        let mut out_start = take(n + 1, 0);
        let mut parent_edge = take(n, NONE);
        let mut k = 0;
        for v in 0..n {
            out_start[v] = k as u32;
            let first = slot_start[v] as usize;
            for &[e, head, low, nd] in &cells[first..first + slot_count[v] as usize] {
                src[k] = v as u32;
                dst[k] = head;
                lowpt[k] = low;
                nesting[k] = nd as i32;
                old_edge[k] = e;
                // back edges lead to ancestors, earlier in preorder
                if head as usize > v {
                    parent_edge[head as usize] = k as u32;
                }
                k += 1;
            }
        }
        debug_assert_eq!(k, m, "every edge oriented once");
        out_start[n] = k as u32;
        for buffer in [slots, slot_start, slot_count] {
            give(buffer);
        }
        self.src = src;
        self.dst = dst;
        self.lowpt = lowpt;
        self.nesting = nesting;
        self.old_edge = old_edge;
        self.out_start = out_start;
        self.parent_edge = parent_edge;
        self.adj.recycle();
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
                    // after the renumbering, v's i-th edge is edge i
                    let ei = i as usize;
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
            self.trim_interval(&mut p.left, p.right.low, u);
            self.trim_interval(&mut p.right, p.left.low, u);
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

    /// Drops the return edges to `u` from the top of `iv`; once none is
    /// left, its lowest edge is referred to `other_low`, the low end of the
    /// other interval of its pair, on the opposite side.
    #[inline(always)]
    fn trim_interval(&mut self, iv: &mut Interval, other_low: u32, u: u32) {
        while iv.high != NONE && self.dst[iv.high as usize] == u {
            iv.high = self.refs[iv.high as usize];
        }
        if iv.high == NONE && iv.low != NONE {
            self.refs[iv.low as usize] = other_low;
            self.side[iv.low as usize] = -1;
            iv.low = NONE;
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
        let m = self.m;
        self.order_by_nesting();
        // doubly linked cyclic lists of darts: dart 2e at src, 2e+1 at dst
        let mut cw = take(2 * m, NONE);
        let mut ccw = take(2 * m, NONE);
        let mut first = take(self.n, NONE);
        self.link_out_darts(&mut cw, &mut ccw, &mut first);
        self.link_in_darts(&mut cw, &mut ccw, &mut first);
        let (start, darts) = self.read_rotation(&ccw, &first);
        give(cw);
        give(ccw);
        give(first);
        SimpleRotation {
            node: std::mem::take(&mut self.old_vertex),
            start,
            darts,
        }
    }

    /// Gives every edge its side (the sign of its nesting depth) and lists
    /// each node's outgoing edges in `out` by signed nesting depth, ties by
    /// edge id.
    fn order_by_nesting(&mut self) {
        let m = self.m;
        let mut chain = Vec::new();
        for e in 0..m {
            let s = self.sign(e, &mut chain) as i32;
            self.nesting[e] *= s;
        }
        let offset = 2 * self.n as i32 + 2;
        let mut out = take_from(0..m as u32);
        let (nesting, out_start) = (&self.nesting, &self.out_start);
        sort_ranges(
            &mut out,
            (0..self.n).map(|v| out_start[v] as usize..out_start[v + 1] as usize),
            |&e| ((nesting[e as usize] + offset) as usize, e as usize),
            (2 * offset as usize, m),
            SHORT_RANGE,
        );
        self.out = out;
    }

    /// Links the outgoing darts of every node in the order of `out`, the
    /// first of them as the node's `first` dart.
    fn link_out_darts(&self, cw: &mut [u32], ccw: &mut [u32], first: &mut [u32]) {
        for (v, first_v) in first.iter_mut().enumerate() {
            let mut prev = NONE;
            for k in self.out_start[v]..self.out_start[v + 1] {
                let d = 2 * self.out[k as usize];
                if prev == NONE {
                    cw[d as usize] = d;
                    ccw[d as usize] = d;
                    *first_v = d;
                } else {
                    insert_cw_after(cw, ccw, prev, d);
                }
                prev = d;
            }
        }
    }

    /// Inserts the incoming dart of every edge at its DFS head, walking the
    /// DFS forest again: a tree edge's dart first at the child, a back
    /// edge's beside the reference dart of its side.
    fn link_in_darts(&mut self, cw: &mut [u32], ccw: &mut [u32], first: &mut [u32]) {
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
                        insert_cw_after(cw, ccw, before, d);
                    }
                    first[w] = d;
                    left_ref[vu] = 2 * ei;
                    right_ref[vu] = 2 * ei;
                    frames.push((w as u32, self.out_start[w]));
                } else if self.side[ei as usize] == 1 {
                    insert_cw_after(cw, ccw, right_ref[w], d);
                } else {
                    let reference = left_ref[w];
                    let before = ccw[reference as usize];
                    insert_cw_after(cw, ccw, before, d);
                    if first[w] == reference {
                        first[w] = d;
                    }
                    left_ref[w] = d;
                }
            }
        }
        give(left_ref);
        give(right_ref);
        self.roots = roots;
    }

    /// The darts of every node read counter-clockwise from its `first` (the
    /// order in which faces are traced by "next after the twin"), in the
    /// caller's edge ids: the `start` and `darts` of a [`SimpleRotation`].
    fn read_rotation(&self, ccw: &[u32], first: &[u32]) -> (Vec<u32>, Vec<u32>) {
        let mut start = take(0, 0);
        start.reserve(self.n + 1);
        let mut darts = take(2 * self.m, 0);
        darts.clear();
        start.push(0u32);
        for &f in first {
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
        (start, darts)
    }
}

/// Links dart `d` into a cyclic list of darts (`cw`/`ccw`: the next
/// clockwise and counter-clockwise) just clockwise after `reference`.
fn insert_cw_after(cw: &mut [u32], ccw: &mut [u32], reference: u32, d: u32) {
    let after = cw[reference as usize];
    cw[reference as usize] = d;
    cw[d as usize] = after;
    ccw[after as usize] = d;
    ccw[d as usize] = reference;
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
            &mut self.out_start,
            &mut self.out,
            &mut self.roots,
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
