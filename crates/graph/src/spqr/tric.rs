//! The split-component search of Hopcroft and Tarjan (1973) with the
//! corrections of Gutwenger and Mutzel (2001), written with explicit stacks.
//!
//! Input: a biconnected loop-free multigraph on nodes `0..n` (`n ≥ 3`) given as
//! an arc list. Output: its triconnected components (bonds, polygons and
//! triconnected simple graphs) over the input arcs and new virtual edges,
//! every virtual edge lying in exactly two components.
//!
//! Phases, each `O(n + m)`:
//! 1. bundles of parallel arcs are split off as bonds (bucket sort);
//! 2. first DFS: numbering, `LOWPT1`, `LOWPT2`, `ND`, tree arcs and fronds;
//! 3. adjacency lists sorted by the Hopcroft–Tarjan key `φ` (bucket sort);
//! 4. second DFS (path finder): the final numbering, path starts, `HIGHPT`;
//! 5. path search: type-1 and type-2 separation pairs split off components;
//! 6. adjacent bonds are merged with bonds and polygons with polygons.

const NIL: usize = usize::MAX;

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

/// One entry of the triple stack: `(h, a, b)`; `a == 0` marks end-of-segment.
#[derive(Clone, Copy)]
struct Triple {
    h: usize,
    a: usize,
    b: usize,
}
const EOS: Triple = Triple { h: 0, a: 0, b: 0 };

/// Saved state of one `PathSearch(v)` activation.
#[derive(Clone, Copy)]
struct Frame {
    v: usize,
    vnum: usize,
    outv: usize,
    it: usize,
    it_next: usize,
    e: usize,
    w: usize,
    wnum: usize,
    after_child: bool,
}

struct Tric {
    n: usize,
    start_node: usize,
    // per working edge
    src: Vec<usize>,
    tgt: Vec<usize>,
    etype: Vec<EdgeType>,
    start: Vec<bool>,
    in_adj: Vec<usize>,
    in_high: Vec<usize>,
    // per node
    number: Vec<usize>,
    lowpt1: Vec<usize>,
    lowpt2: Vec<usize>,
    father: Vec<usize>,
    nd: Vec<usize>,
    degree: Vec<usize>,
    tree_arc: Vec<usize>,
    newnum: Vec<usize>,
    nodeat: Vec<usize>,
    // ordered adjacency lists: doubly linked slots
    adj_head: Vec<usize>,
    adj_tail: Vec<usize>,
    adj_len: Vec<usize>,
    slot_edge: Vec<usize>,
    slot_next: Vec<usize>,
    slot_prev: Vec<usize>,
    slot_owner: Vec<usize>,
    // HIGHPT lists: doubly linked entries holding source numbers
    hp_head: Vec<usize>,
    hp_tail: Vec<usize>,
    hp_val: Vec<usize>,
    hp_next: Vec<usize>,
    hp_prev: Vec<usize>,
    hp_owner: Vec<usize>,
    // stacks and output
    estack: Vec<usize>,
    tstack: Vec<Triple>,
    comps: Vec<(CompKind, Vec<usize>)>,
    mark: Vec<usize>,
}

/// Computes the triconnected components of a biconnected loop-free
/// multigraph with `n ≥ 3` nodes. The caller guarantees the preconditions.
pub(crate) fn triconnected_components(n: usize, arcs: &[[usize; 2]]) -> Components {
    let m = arcs.len();
    let mut t = Tric {
        n,
        start_node: 0,
        src: Vec::with_capacity(2 * m),
        tgt: Vec::with_capacity(2 * m),
        etype: Vec::with_capacity(2 * m),
        start: Vec::with_capacity(2 * m),
        in_adj: Vec::with_capacity(2 * m),
        in_high: Vec::with_capacity(2 * m),
        number: vec![0; n],
        lowpt1: vec![0; n],
        lowpt2: vec![0; n],
        father: vec![NIL; n],
        nd: vec![0; n],
        degree: vec![0; n],
        tree_arc: vec![NIL; n],
        newnum: vec![0; n],
        nodeat: vec![NIL; n + 1],
        adj_head: vec![NIL; n],
        adj_tail: vec![NIL; n],
        adj_len: vec![0; n],
        slot_edge: Vec::new(),
        slot_next: Vec::new(),
        slot_prev: Vec::new(),
        slot_owner: Vec::new(),
        hp_head: vec![NIL; n],
        hp_tail: vec![NIL; n],
        hp_val: Vec::new(),
        hp_next: Vec::new(),
        hp_prev: Vec::new(),
        hp_owner: Vec::new(),
        estack: Vec::new(),
        tstack: Vec::new(),
        comps: Vec::new(),
        mark: vec![NIL; n],
    };
    for &[u, v] in arcs {
        t.new_edge(u, v);
    }
    t.split_multi_edges(m);
    t.dfs1();
    t.build_acceptable_adjacency();
    t.path_finder();
    t.tstack.push(EOS);
    t.path_search();
    let rest: Vec<usize> = std::mem::take(&mut t.estack);
    if !rest.is_empty() {
        t.finish_tric_or_poly(rest);
    }
    // Input arcs keep their input orientation; virtual edges keep theirs.
    let ends = (0..t.src.len())
        .map(|e| if e < m { arcs[e] } else { [t.src[e], t.tgt[e]] })
        .collect();
    let comps = merge_bonds_and_polygons(t.src.len(), m, t.comps);
    Components { ends, comps }
}

/// Joins bonds with bonds and polygons with polygons across shared virtual
/// edges (which disappear), giving the unique triconnected components.
fn merge_bonds_and_polygons(
    edge_count: usize,
    real: usize,
    comps: Vec<(CompKind, Vec<usize>)>,
) -> Vec<(CompKind, Vec<usize>)> {
    let k = comps.len();
    let mut first = vec![NIL; edge_count];
    let mut second = vec![NIL; edge_count];
    for (i, (_, edges)) in comps.iter().enumerate() {
        for &e in edges {
            if first[e] == NIL {
                first[e] = i;
            } else {
                second[e] = i;
            }
        }
    }
    let mut parent: Vec<usize> = (0..k).collect();
    fn find(parent: &mut [usize], mut x: usize) -> usize {
        while parent[x] != x {
            parent[x] = parent[parent[x]];
            x = parent[x];
        }
        x
    }
    let mut dropped = vec![false; edge_count];
    for e in real..edge_count {
        let (i, j) = (first[e], second[e]);
        if i == NIL || j == NIL {
            continue;
        }
        let (ki, kj) = (comps[i].0, comps[j].0);
        if ki == kj && ki != CompKind::Triconnected {
            let (ri, rj) = (find(&mut parent, i), find(&mut parent, j));
            if ri != rj {
                parent[ri] = rj;
            }
            dropped[e] = true;
        }
    }
    let mut root_index = vec![NIL; k];
    let mut out: Vec<(CompKind, Vec<usize>)> = Vec::new();
    for (i, (kind, _)) in comps.iter().enumerate() {
        let r = find(&mut parent, i);
        if root_index[r] == NIL {
            root_index[r] = out.len();
            out.push((*kind, Vec::new()));
        }
    }
    for (i, (_, edges)) in comps.into_iter().enumerate() {
        let r = find(&mut parent, i);
        let target = &mut out[root_index[r]].1;
        target.extend(edges.into_iter().filter(|&e| !dropped[e]));
    }
    out
}

impl Tric {
    fn new_edge(&mut self, u: usize, v: usize) -> usize {
        self.src.push(u);
        self.tgt.push(v);
        self.etype.push(EdgeType::Unseen);
        self.start.push(false);
        self.in_adj.push(NIL);
        self.in_high.push(NIL);
        self.src.len() - 1
    }

    /// Every bundle of `k ≥ 2` parallel input arcs becomes a bond with a new
    /// virtual edge, which replaces the bundle in the working graph.
    fn split_multi_edges(&mut self, m: usize) {
        let n = self.n;
        let key = |t: &Tric, e: usize| {
            let (u, v) = (t.src[e], t.tgt[e]);
            (u.min(v), u.max(v))
        };
        // Two-pass counting sort by (min, max).
        let mut order: Vec<usize> = (0..m).collect();
        for pass in 0..2 {
            let mut count = vec![0usize; n + 1];
            for &e in &order {
                let k = key(self, e);
                let d = if pass == 0 { k.1 } else { k.0 };
                count[d + 1] += 1;
            }
            for i in 0..n {
                count[i + 1] += count[i];
            }
            let mut next = vec![0usize; m];
            for &e in &order {
                let k = key(self, e);
                let d = if pass == 0 { k.1 } else { k.0 };
                next[count[d]] = e;
                count[d] += 1;
            }
            order = next;
        }
        let mut i = 0;
        while i < m {
            let k = key(self, order[i]);
            let mut j = i + 1;
            while j < m && key(self, order[j]) == k {
                j += 1;
            }
            if j - i >= 2 {
                let e0 = order[i];
                let virt = self.new_edge(self.src[e0], self.tgt[e0]);
                let mut edges = Vec::with_capacity(j - i + 1);
                edges.push(virt);
                for &e in &order[i..j] {
                    self.etype[e] = EdgeType::Removed;
                    edges.push(e);
                }
                self.comps.push((CompKind::Bond, edges));
            }
            i = j;
        }
    }

    /// First DFS (iterative): NUMBER, FATHER, LOWPT1/2, ND, DEGREE, edge types;
    /// tree arcs are oriented father → son, fronds descendant → ancestor.
    fn dfs1(&mut self) {
        let n = self.n;
        let e_count = self.src.len();
        // CSR incidence of the non-removed edges.
        let mut off = vec![0usize; n + 1];
        for e in 0..e_count {
            if self.etype[e] != EdgeType::Removed {
                off[self.src[e] + 1] += 1;
                off[self.tgt[e] + 1] += 1;
            }
        }
        for i in 0..n {
            off[i + 1] += off[i];
        }
        let mut fill = off.clone();
        let mut inc = vec![0usize; off[n]];
        for e in 0..e_count {
            if self.etype[e] != EdgeType::Removed {
                for x in [self.src[e], self.tgt[e]] {
                    inc[fill[x]] = e;
                    fill[x] += 1;
                }
            }
        }
        for v in 0..n {
            self.degree[v] = off[v + 1] - off[v];
        }
        let s = self.start_node;
        let mut count = 0usize;
        let mut stack: Vec<(usize, usize)> = Vec::new();
        count += 1;
        self.enter_dfs1(s, NIL, count);
        stack.push((s, off[s]));
        while let Some(top) = stack.last_mut() {
            let v = top.0;
            if top.1 < off[v + 1] {
                let e = inc[top.1];
                top.1 += 1;
                if self.etype[e] != EdgeType::Unseen {
                    continue;
                }
                let w = if self.src[e] == v {
                    self.tgt[e]
                } else {
                    self.src[e]
                };
                if self.number[w] == 0 {
                    self.etype[e] = EdgeType::Tree;
                    self.src[e] = v;
                    self.tgt[e] = w;
                    self.tree_arc[w] = e;
                    count += 1;
                    self.enter_dfs1(w, v, count);
                    stack.push((w, off[w]));
                } else {
                    self.etype[e] = EdgeType::Frond;
                    self.src[e] = v;
                    self.tgt[e] = w;
                    let nw = self.number[w];
                    if nw < self.lowpt1[v] {
                        self.lowpt2[v] = self.lowpt1[v];
                        self.lowpt1[v] = nw;
                    } else if nw > self.lowpt1[v] {
                        self.lowpt2[v] = self.lowpt2[v].min(nw);
                    }
                }
                continue;
            }
            stack.pop();
            let w = v;
            let v = self.father[w];
            if v == NIL {
                continue;
            }
            let (l1w, l2w) = (self.lowpt1[w], self.lowpt2[w]);
            if l1w < self.lowpt1[v] {
                self.lowpt2[v] = self.lowpt1[v].min(l2w);
                self.lowpt1[v] = l1w;
            } else if l1w == self.lowpt1[v] {
                self.lowpt2[v] = self.lowpt2[v].min(l2w);
            } else {
                self.lowpt2[v] = self.lowpt2[v].min(l1w);
            }
            self.nd[v] += self.nd[w];
        }
    }

    fn enter_dfs1(&mut self, v: usize, father: usize, num: usize) {
        self.number[v] = num;
        self.father[v] = father;
        self.lowpt1[v] = num;
        self.lowpt2[v] = num;
        self.nd[v] = 1;
    }

    /// Orders every node's outgoing arcs by `φ` (bucket sort).
    fn build_acceptable_adjacency(&mut self) {
        let n = self.n;
        let max = 3 * n + 2;
        let e_count = self.src.len();
        let mut phi = vec![0usize; e_count];
        let mut count = vec![0usize; max + 2];
        for (e, slot) in phi.iter_mut().enumerate() {
            let p = match self.etype[e] {
                EdgeType::Frond => 3 * self.number[self.tgt[e]] + 1,
                EdgeType::Tree => {
                    let w = self.tgt[e];
                    if self.lowpt2[w] < self.number[self.src[e]] {
                        3 * self.lowpt1[w]
                    } else {
                        3 * self.lowpt1[w] + 2
                    }
                }
                _ => continue,
            };
            *slot = p;
            count[p + 1] += 1;
        }
        for i in 0..=max {
            count[i + 1] += count[i];
        }
        let total = count[max + 1];
        let mut sorted = vec![0usize; total];
        for e in 0..e_count {
            if matches!(self.etype[e], EdgeType::Tree | EdgeType::Frond) {
                sorted[count[phi[e]]] = e;
                count[phi[e]] += 1;
            }
        }
        self.slot_edge = Vec::with_capacity(total);
        for &e in &sorted {
            let v = self.src[e];
            let s = self.slot_edge.len();
            self.slot_edge.push(e);
            self.slot_next.push(NIL);
            self.slot_prev.push(self.adj_tail[v]);
            self.slot_owner.push(v);
            if self.adj_tail[v] == NIL {
                self.adj_head[v] = s;
            } else {
                self.slot_next[self.adj_tail[v]] = s;
            }
            self.adj_tail[v] = s;
            self.adj_len[v] += 1;
            self.in_adj[e] = s;
        }
    }

    /// Unlinks slot `s` from its node's adjacency list.
    fn adj_del_slot(&mut self, s: usize) {
        if s == NIL || self.slot_edge[s] == NIL {
            return;
        }
        let v = self.slot_owner[s];
        let (p, q) = (self.slot_prev[s], self.slot_next[s]);
        if p == NIL {
            self.adj_head[v] = q;
        } else {
            self.slot_next[p] = q;
        }
        if q == NIL {
            self.adj_tail[v] = p;
        } else {
            self.slot_prev[q] = p;
        }
        self.slot_edge[s] = NIL;
        self.adj_len[v] -= 1;
    }

    /// Removes edge `e` from the adjacency list it sits in (if it still does).
    fn adj_del_edge(&mut self, e: usize) {
        let s = self.in_adj[e];
        if s != NIL && self.slot_edge[s] == e {
            self.adj_del_slot(s);
        }
    }

    fn hp_push(&mut self, w: usize, val: usize, front: bool) -> usize {
        let id = self.hp_val.len();
        self.hp_val.push(val);
        self.hp_owner.push(w);
        if front {
            self.hp_prev.push(NIL);
            self.hp_next.push(self.hp_head[w]);
            if self.hp_head[w] == NIL {
                self.hp_tail[w] = id;
            } else {
                self.hp_prev[self.hp_head[w]] = id;
            }
            self.hp_head[w] = id;
        } else {
            self.hp_next.push(NIL);
            self.hp_prev.push(self.hp_tail[w]);
            if self.hp_tail[w] == NIL {
                self.hp_head[w] = id;
            } else {
                self.hp_next[self.hp_tail[w]] = id;
            }
            self.hp_tail[w] = id;
        }
        id
    }

    /// Removes edge `e` from the HIGHPT list of its target, if it is there.
    fn del_high(&mut self, e: usize) {
        let id = self.in_high[e];
        if id == NIL {
            return;
        }
        self.in_high[e] = NIL;
        let w = self.hp_owner[id];
        if w == NIL {
            return;
        }
        let (p, q) = (self.hp_prev[id], self.hp_next[id]);
        if p == NIL {
            self.hp_head[w] = q;
        } else {
            self.hp_next[p] = q;
        }
        if q == NIL {
            self.hp_tail[w] = p;
        } else {
            self.hp_prev[q] = p;
        }
        self.hp_owner[id] = NIL;
    }

    fn high(&self, v: usize) -> usize {
        let h = self.hp_head[v];
        if h == NIL {
            0
        } else {
            self.hp_val[h]
        }
    }

    /// Second DFS (iterative) along the ordered lists: final numbers
    /// `NEWNUM`, path starts, `HIGHPT`; LOWPT values are renumbered.
    fn path_finder(&mut self) {
        let n = self.n;
        let mut num_count = n;
        let mut new_path = true;
        let s = self.start_node;
        self.newnum[s] = num_count + 1 - self.nd[s];
        let mut stack: Vec<(usize, usize)> = vec![(s, self.adj_head[s])];
        while let Some(&(v, slot)) = stack.last() {
            if slot == NIL {
                stack.pop();
                if let Some(top) = stack.last_mut() {
                    num_count -= 1;
                    top.1 = self.slot_next[top.1];
                }
                continue;
            }
            let e = self.slot_edge[slot];
            let w = self.tgt[e];
            if new_path {
                new_path = false;
                self.start[e] = true;
            }
            if self.etype[e] == EdgeType::Tree {
                self.newnum[w] = num_count + 1 - self.nd[w];
                stack.push((w, self.adj_head[w]));
            } else {
                let val = self.newnum[v];
                self.in_high[e] = self.hp_push(w, val, false);
                new_path = true;
                stack.last_mut().expect("frame").1 = self.slot_next[slot];
            }
        }
        let mut old2new = vec![0usize; n + 1];
        for v in 0..n {
            old2new[self.number[v]] = self.newnum[v];
        }
        for v in 0..n {
            self.nodeat[self.newnum[v]] = v;
            self.lowpt1[v] = old2new[self.lowpt1[v]];
            self.lowpt2[v] = old2new[self.lowpt2[v]];
        }
    }

    fn top(&self) -> Triple {
        *self.tstack.last().unwrap_or(&EOS)
    }

    fn tpop(&mut self) -> Triple {
        self.tstack.pop().unwrap_or(EOS)
    }

    fn first_out_target(&self, w: usize) -> usize {
        let h = self.adj_head[w];
        if h == NIL {
            0
        } else {
            self.newnum[self.tgt[self.slot_edge[h]]]
        }
    }

    /// Degree-2 test of Gutwenger–Mutzel: `w` has degree 2 and its first
    /// outgoing arc leads down the tree.
    fn deg2_down(&self, w: usize, wnum: usize) -> bool {
        self.degree[w] == 2 && self.first_out_target(w) > wnum
    }

    /// Records a split component whose kind (polygon or triconnected) is
    /// decided by its shape: a cycle has as many nodes as edges.
    fn finish_tric_or_poly(&mut self, edges: Vec<usize>) {
        let id = self.comps.len();
        let mut nodes = 0usize;
        for &e in &edges {
            for x in [self.src[e], self.tgt[e]] {
                if self.mark[x] != id {
                    self.mark[x] = id;
                    nodes += 1;
                }
            }
        }
        let kind = if nodes == edges.len() {
            CompKind::Polygon
        } else {
            CompKind::Triconnected
        };
        self.comps.push((kind, edges));
    }

    fn new_frame(&self, v: usize) -> Frame {
        Frame {
            v,
            vnum: self.newnum[v],
            outv: self.adj_len[v],
            it: self.adj_head[v],
            it_next: NIL,
            e: NIL,
            w: NIL,
            wnum: 0,
            after_child: false,
        }
    }

    /// The path search (iterative form of the recursive `PathSearch(v)`).
    fn path_search(&mut self) {
        let mut stack = vec![self.new_frame(self.start_node)];
        while let Some(&fr) = stack.last() {
            if fr.after_child {
                let mut f = fr;
                self.after_tree_arc(&mut f);
                f.after_child = false;
                f.it = f.it_next;
                *stack.last_mut().expect("frame") = f;
                continue;
            }
            if fr.it == NIL {
                stack.pop();
                if let Some(p) = stack.last_mut() {
                    p.after_child = true;
                }
                continue;
            }
            let mut f = fr;
            let it = f.it;
            f.it_next = self.slot_next[it];
            let e = self.slot_edge[it];
            let w = self.tgt[e];
            let wnum = self.newnum[w];
            f.e = e;
            f.w = w;
            f.wnum = wnum;
            let vnum = f.vnum;
            if self.etype[e] == EdgeType::Tree {
                if self.start[e] {
                    let l1 = self.lowpt1[w];
                    if self.top().a > l1 {
                        let mut y = 0;
                        let mut b;
                        loop {
                            let t = self.tpop();
                            y = y.max(t.h);
                            b = t.b;
                            if self.top().a <= l1 {
                                break;
                            }
                        }
                        self.tstack.push(Triple { h: y, a: l1, b });
                    } else {
                        self.tstack.push(Triple {
                            h: wnum + self.nd[w] - 1,
                            a: l1,
                            b: vnum,
                        });
                    }
                    self.tstack.push(EOS);
                }
                *stack.last_mut().expect("frame") = f;
                let child = self.new_frame(w);
                stack.push(child);
            } else {
                if self.start[e] {
                    if self.top().a > wnum {
                        let mut y = 0;
                        let mut b;
                        loop {
                            let t = self.tpop();
                            y = y.max(t.h);
                            b = t.b;
                            if self.top().a <= wnum {
                                break;
                            }
                        }
                        self.tstack.push(Triple { h: y, a: wnum, b });
                    } else {
                        self.tstack.push(Triple {
                            h: vnum,
                            a: wnum,
                            b: vnum,
                        });
                    }
                }
                self.estack.push(e);
                f.it = f.it_next;
                *stack.last_mut().expect("frame") = f;
            }
        }
    }

    /// What `PathSearch(v)` does after returning from the tree arc at `f.it`:
    /// type-2 pairs, then a type-1 pair, then triple-stack maintenance.
    fn after_tree_arc(&mut self, f: &mut Frame) {
        let v = f.v;
        let vnum = f.vnum;
        let it = f.it;
        let mut w = f.w;
        let mut wnum = f.wnum;
        self.estack.push(self.tree_arc[w]);

        // Type-2 separation pairs.
        while vnum != 1 && (self.top().a == vnum || self.deg2_down(w, wnum)) {
            let Triple { a, b, .. } = self.top();
            if a == vnum && self.father[self.nodeat[b]] == self.nodeat[a] {
                self.tpop();
                continue;
            }
            let mut e_ab = NIL;
            let mut evirt;
            let x;
            if self.deg2_down(w, wnum) {
                let e1 = self.estack.pop().expect("estack");
                let e2 = self.estack.pop().expect("estack");
                self.adj_del_edge(e2);
                x = self.tgt[e2];
                evirt = self.new_edge(v, x);
                self.degree[x] -= 1;
                self.degree[v] -= 1;
                self.comps.push((CompKind::Polygon, vec![e1, e2, evirt]));
                if let Some(&top) = self.estack.last() {
                    if self.src[top] == x && self.tgt[top] == v {
                        e_ab = top;
                        self.estack.pop();
                        self.adj_del_edge(e_ab);
                        self.del_high(e_ab);
                    }
                }
            } else {
                let h = self.tpop().h;
                let mut comp = Vec::new();
                while let Some(&xy) = self.estack.last() {
                    let (xs, xt) = (self.src[xy], self.tgt[xy]);
                    let (ns, nt) = (self.newnum[xs], self.newnum[xt]);
                    if !(a <= ns && ns <= h && a <= nt && nt <= h) {
                        break;
                    }
                    self.estack.pop();
                    if (ns == a && nt == b) || (nt == a && ns == b) {
                        e_ab = xy;
                        self.adj_del_edge(xy);
                        self.del_high(xy);
                    } else {
                        if self.in_adj[xy] != it {
                            self.adj_del_edge(xy);
                            self.del_high(xy);
                        }
                        comp.push(xy);
                        self.degree[xs] -= 1;
                        self.degree[xt] -= 1;
                    }
                }
                evirt = self.new_edge(self.nodeat[a], self.nodeat[b]);
                comp.push(evirt);
                self.finish_tric_or_poly(comp);
                x = self.nodeat[b];
            }
            if e_ab != NIL {
                let ev2 = self.new_edge(v, x);
                self.comps.push((CompKind::Bond, vec![e_ab, evirt, ev2]));
                evirt = ev2;
                self.degree[x] -= 1;
                self.degree[v] -= 1;
            }
            self.estack.push(evirt);
            self.slot_edge[it] = evirt;
            self.in_adj[evirt] = it;
            self.degree[x] += 1;
            self.degree[v] += 1;
            self.father[x] = v;
            self.tree_arc[x] = evirt;
            self.etype[evirt] = EdgeType::Tree;
            w = x;
            wnum = self.newnum[w];
        }

        // Type-1 separation pair (lowpt1(w), v).
        let l1num = self.lowpt1[w];
        if self.lowpt2[w] >= vnum
            && l1num < vnum
            && (self.father[v] != self.start_node || f.outv >= 2)
        {
            let mut comp = Vec::new();
            let (mut xx, mut y) = (0usize, 0usize);
            let hi = wnum + self.nd[w];
            while let Some(&xy) = self.estack.last() {
                xx = self.newnum[self.src[xy]];
                y = self.newnum[self.tgt[xy]];
                if !((wnum <= xx && xx < hi) || (wnum <= y && y < hi)) {
                    break;
                }
                self.estack.pop();
                comp.push(xy);
                self.del_high(xy);
                self.degree[self.nodeat[xx]] -= 1;
                self.degree[self.nodeat[y]] -= 1;
            }
            let l1 = self.nodeat[l1num];
            let mut evirt = self.new_edge(v, l1);
            comp.push(evirt);
            self.finish_tric_or_poly(comp);
            if (xx == vnum && y == l1num) || (y == vnum && xx == l1num) {
                if let Some(eh) = self.estack.pop() {
                    if self.in_adj[eh] != it {
                        self.adj_del_edge(eh);
                    }
                    let ev2 = self.new_edge(v, l1);
                    self.comps.push((CompKind::Bond, vec![eh, evirt, ev2]));
                    self.in_high[ev2] = self.in_high[eh];
                    self.in_high[eh] = NIL;
                    evirt = ev2;
                    self.degree[v] -= 1;
                    self.degree[l1] -= 1;
                }
            }
            if l1 != self.father[v] {
                self.estack.push(evirt);
                self.slot_edge[it] = evirt;
                self.in_adj[evirt] = it;
                if self.in_high[evirt] == NIL && self.high(l1) < vnum {
                    self.in_high[evirt] = self.hp_push(l1, vnum, true);
                }
                self.degree[v] += 1;
                self.degree[l1] += 1;
            } else {
                self.adj_del_slot(it);
                let ev2 = self.new_edge(l1, v);
                let eh = self.tree_arc[v];
                self.comps.push((CompKind::Bond, vec![evirt, ev2, eh]));
                self.tree_arc[v] = ev2;
                self.etype[ev2] = EdgeType::Tree;
                let s = self.in_adj[eh];
                self.in_adj[ev2] = s;
                self.slot_edge[s] = ev2;
            }
        }

        if self.start[f.e] {
            while self.top().a != 0 {
                self.tpop();
            }
            self.tpop();
        }
        while self.top().a != 0 && self.top().b != vnum && self.high(v) > self.top().h {
            self.tpop();
        }
        f.outv -= 1;
    }
}
