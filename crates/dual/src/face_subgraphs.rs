//! The thesis' reconstruction of a genus-0 solid from its SDR alone (ch. 3.5.1): every face from its face subgraph.
//!
//! For a face `f`, the lines where its neighbours' planes cut its plane cross in *candidate* vertices. A candidate
//! `q` is *likely* when the faces through `q` that can be reached from `f` across arcs of the FCG (faces whose plane
//! holds `q`) contain a simple circuit through `f`: around a vertex the faces form one circuit. The faces of those
//! circuits span `FCG_f`, the subgraph of the FCG they induce. After series reduction (a node of degree 2 other than
//! `f` replaced by one arc) `FCG_f` of a genus-0 solid is planar; where each of its blocks containing `f` is
//! 3-connected it has one plane embedding up to mirror image (Whitney), and the order of the arcs around `f` in each
//! block is the order of `f`'s edges along one of its boundary loops (several blocks: a face with holes, `f` an
//! articulation point). Each vertex of the loop is where the planes of `f` and of two consecutive neighbours meet;
//! the outer loop is the one enclosing the largest area and runs counter-clockwise seen from outside, holes
//! clockwise.
//!
//! Where the graph leaves the loop open — a separation pair in a block (two faces sharing several edges, which the
//! thesis leaves open), parallel arcs at `f` after reduction (the order of two neighbours is not fixed) — the loop is
//! read from the geometry instead: on each line of `f`, the likely vertices ordered by their exact parameter along it
//! are the ends of the edges `f` shares with the neighbours on that line (their number is in the SDR), paired first
//! with second, third with fourth; where a line holds more likely vertices than ends, the edges are the one choice
//! among them that ends none or two at every vertex. The edges chain into the loops. What is still open — `FCG_f`
//! not planar (the thesis' "hypercube"), two collinear edges of `f` meeting at a vertex, several choices of edges —
//! leaves the face *not decided*, and the error names it and the condition; [`crate::solve`]'s exact search
//! decides every case. Cost: per face, `O(d²)` candidates for `d` neighbours, each
//! tested by a search over the faces through it, then linear-time planarity and triconnectivity on `FCG_f`.

use crate::fcg::Sdr;
use crate::frame::DualError;
use std::collections::{BTreeSet, HashMap, HashSet};
use steinitz_base::parallel::map_in_order;
use steinitz_base::DisjointSets;
use steinitz_exact::{
    intersect_planes, polygon_orientation, side, Int, Plane, Point, Rational, Side, Sign,
};
use steinitz_graph::biconnected::biconnected_components;
use steinitz_graph::planarity::planar_embedding;
use steinitz_graph::spqr::is_triconnected;
use steinitz_graph::Graph;
use steinitz_solid::{Face, Solid};

impl Sdr {
    /// The solid rebuilt face by face from the face subgraphs, as the thesis does for genus 0 (see the module
    /// documentation); the result is checked to be a valid solid with exactly this SDR.
    ///
    /// # Errors
    /// [`DualError::NotDetermined`] naming the first face the method cannot decide and why, or the rebuilt solid's
    /// error.
    pub fn rebuild_from_face_subgraphs(&self) -> Result<Solid, DualError> {
        let nf = self.fcg.nodes.len();
        let neighbours = self.fcg.neighbours();
        let planes: Vec<&Plane> = self.fcg.nodes.iter().map(|n| &n.plane).collect();
        let shared: HashMap<(usize, usize), usize> = self
            .fcg
            .arcs
            .iter()
            .map(|a| {
                let [u, v] = a.faces;
                ((u.min(v), u.max(v)), a.edges)
            })
            .collect();
        let loops = map_in_order(nf, |f| {
            face_loops(f, &planes, &neighbours, &shared).map_err(|why| {
                DualError::NotDetermined(format!(
                    "the thesis' method cannot decide face {f}: {why}"
                ))
            })
        })?;
        let mut index: HashMap<Point, usize> = HashMap::new();
        let mut vertices = Vec::new();
        let faces = loops
            .into_iter()
            .enumerate()
            .map(|(f, ls)| Face {
                plane: planes[f].translated(&self.origin),
                loops: ls
                    .into_iter()
                    .map(|l| {
                        l.into_iter()
                            .map(|p| {
                                let p = p.translated(&self.origin);
                                *index.entry(p.clone()).or_insert_with(|| {
                                    vertices.push(p);
                                    vertices.len() - 1
                                })
                            })
                            .collect()
                    })
                    .collect(),
            })
            .collect();
        self.checked_solid(vertices, faces)
    }
}

/// The boundary loops of face `f` (outer first) as their corner points, or why the face subgraph does not decide
/// them.
fn face_loops(
    f: usize,
    planes: &[&Plane],
    neighbours: &[Vec<usize>],
    shared: &HashMap<(usize, usize), usize>,
) -> Result<Vec<Vec<Point>>, String> {
    let (span, likely) = face_subgraph(f, planes, neighbours);
    let along_lines = |graph_why: String| {
        loops_along_lines(f, planes, neighbours, shared, &likely)
            .and_then(|loops| orient(f, planes[f], loops))
            .map_err(|why| format!("{graph_why}, and {why}"))
    };
    let local: HashMap<usize, usize> = span.iter().enumerate().map(|(i, &g)| (g, i)).collect();
    let mut adj: Vec<BTreeSet<usize>> = vec![BTreeSet::new(); span.len()];
    for (i, &g) in span.iter().enumerate() {
        for h in &neighbours[g] {
            if let Some(&j) = local.get(h) {
                adj[i].insert(j);
            }
        }
    }
    let me = local[&f];
    let first_hop = match reduce_series(me, &mut adj) {
        Ok(hops) => hops,
        Err((a, b)) => {
            return along_lines(format!(
                "after series reduction its neighbours {} and {} are parallel in its face subgraph, so the graph does not fix their order around it",
                span[a], span[b]
            ))
        }
    };
    let alive: Vec<usize> = (0..adj.len())
        .filter(|&v| v == me || !adj[v].is_empty())
        .collect();
    let compact: HashMap<usize, usize> = alive.iter().enumerate().map(|(i, &v)| (v, i)).collect();
    let arcs: Vec<(usize, usize)> = alive
        .iter()
        .flat_map(|&v| adj[v].iter().filter(move |&&w| v < w).map(move |&w| (v, w)))
        .collect();
    let g = Graph::from_arcs(
        alive.len(),
        arcs.iter().map(|&(v, w)| (compact[&v], compact[&w])),
    );
    let mut out = Vec::new();
    for block in biconnected_components(&g) {
        let mut nodes: Vec<usize> = block.iter().flat_map(|&a| g.arc(a).ends).collect();
        nodes.sort_unstable();
        nodes.dedup();
        let Ok(pos) = nodes.binary_search(&compact[&me]) else {
            continue;
        };
        if nodes.len() < 4 {
            return Err(format!(
                "a block of its face subgraph has only {} faces, too few to bound a loop",
                nodes.len()
            ));
        }
        let sub = Graph::from_arcs(
            nodes.len(),
            block.iter().map(|&a| {
                let [u, v] = g.arc(a).ends;
                (
                    nodes.binary_search(&u).unwrap_or(0),
                    nodes.binary_search(&v).unwrap_or(0),
                )
            }),
        );
        let embedding = planar_embedding(&sub).ok_or("its face subgraph is not planar")?;
        if !is_triconnected(&sub) {
            return along_lines(
                "a block of its face subgraph has a separation pair (faces sharing several edges)"
                    .into(),
            );
        }
        let order: Vec<usize> = embedding
            .neighbour_order(pos)
            .into_iter()
            .map(|n| span[first_hop[&alive[nodes[n]]]])
            .collect();
        match corners(f, planes, &order) {
            Ok(l) => out.push(l),
            Err(why) => return along_lines(why),
        }
    }
    orient(f, planes[f], out)
}

/// `f` and the faces of the circuits at its likely vertices, sorted (the nodes of `FCG_f`), and the likely vertices.
fn face_subgraph(
    f: usize,
    planes: &[&Plane],
    neighbours: &[Vec<usize>],
) -> (Vec<usize>, Vec<Point>) {
    let n = &neighbours[f];
    let mut seen_points: HashSet<Point> = HashSet::new();
    let mut likely = Vec::new();
    let mut span: BTreeSet<usize> = BTreeSet::from([f]);
    for i in 0..n.len() {
        for j in i + 1..n.len() {
            let Some(q) = intersect_planes(planes[f], planes[n[i]], planes[n[j]]) else {
                continue;
            };
            if seen_points.insert(q.clone()) {
                let circuit = circuit_faces(f, &q, planes, neighbours);
                if !circuit.is_empty() {
                    span.extend(circuit);
                    likely.push(q);
                }
            }
        }
    }
    (span.into_iter().collect(), likely)
}

/// The boundary loops of face `f` (unordered, unoriented) from its likely vertices and the geometry alone, where the
/// face subgraph leaves the order of the loop open (a separation pair, parallel arcs after series reduction).
///
/// Every edge of `f` lies on the line where `f` meets a neighbour's plane, and the `k` edges `f` shares with the
/// neighbours on one line (several when their planes hold the same line) are `k` disjoint segments of it. Their ends
/// are the likely vertices on the line: when there are exactly `2k`, ordered by their exact parameter along the line
/// they pair up, first with second, third with fourth, … into the edges. The edges then chain into loops at the
/// vertices, each of which must end exactly two of them. This removes the flips and permutations the graph leaves
/// free: the split components at a separation pair `{f, g}` sit where their faces' lines cross the line of `f` and
/// `g`, and two neighbours parallel after reduction come in the order their lines meet `f`'s other lines.
fn loops_along_lines(
    f: usize,
    planes: &[&Plane],
    neighbours: &[Vec<usize>],
    shared: &HashMap<(usize, usize), usize>,
    likely: &[Point],
) -> Result<Vec<Vec<Point>>, String> {
    // one line per class of neighbours whose planes meet f's plane in the same line: (one of them, shared edges)
    let mut lines: Vec<(usize, usize)> = Vec::new();
    for &g in &neighbours[f] {
        let k = shared.get(&(f.min(g), f.max(g))).copied().unwrap_or(1);
        match lines
            .iter_mut()
            .find(|(r, _)| same_line(planes[f], planes[*r], planes[g]))
        {
            Some(line) => line.1 += k,
            None => lines.push((g, k)),
        }
    }
    // each line: its shared edge count and its likely vertices (indices into `likely`) in order along it
    let mut on_lines: Vec<(usize, usize, Vec<usize>)> = Vec::new();
    for &(g, k) in &lines {
        let d = planes[f].normal_cross(planes[g]).map(Rational::from);
        let mut on: Vec<(Rational, usize)> = (0..likely.len())
            .filter(|&i| side(planes[g], &likely[i]) == Side::On)
            .map(|i| {
                let c = likely[i].coords();
                (&d[0] * &c[0] + &d[1] * &c[1] + &d[2] * &c[2], i)
            })
            .collect();
        if on.len() < 2 * k || on.len() > MAX_ON_LINE {
            return Err(format!(
                "its line with face {g} holds {} likely vertices for {k} shared edges",
                on.len()
            ));
        }
        on.sort_by(|a, b| a.0.cmp(&b.0));
        on_lines.push((g, k, on.into_iter().map(|(_, i)| i).collect()));
    }
    // the lines where the edges are forced first, so that the search below prunes early
    on_lines.sort_by_key(|(_, k, on)| choices(on.len(), 2 * k));
    let mut search = EdgeSearch {
        lines: &on_lines,
        degree: vec![0; likely.len()],
        left: vec![0; likely.len()],
        chosen: Vec::new(),
        found: None,
        count: 0,
        steps: 0,
    };
    for (_, _, on) in &on_lines {
        for &i in on {
            search.left[i] += 1;
        }
    }
    search.run(0);
    if search.steps > MAX_STEPS {
        return Err("too many ways to choose its edges among its likely vertices".into());
    }
    let edges = match (search.count, search.found) {
        (1, Some(edges)) => edges,
        (0, _) => {
            return Err(
                "no choice of edges among its likely vertices ends two at each vertex".into(),
            )
        }
        (n, _) => {
            return Err(format!(
                "{}{n} choices of edges among its likely vertices end two at each vertex",
                if n >= 2 { "at least " } else { "" }
            ))
        }
    };
    let mut ends: HashMap<Point, Vec<Point>> = HashMap::new();
    for (p, q) in edges {
        let (p, q) = (&likely[p], &likely[q]);
        ends.entry(p.clone()).or_default().push(q.clone());
        ends.entry(q.clone()).or_default().push(p.clone());
    }
    if let Some((q, e)) = ends.iter().find(|(_, e)| e.len() != 2) {
        return Err(format!(
            "its likely vertex {q} ends {} of its edges",
            e.len()
        ));
    }
    // walk the loops from their lexicographically least vertices, so that the result does not depend on hashing
    let mut starts: Vec<&Point> = ends.keys().collect();
    starts.sort_by(|a, b| a.cmp_lex(b));
    let mut done: HashSet<Point> = HashSet::new();
    let mut loops = Vec::new();
    for start in starts {
        if done.contains(start) {
            continue;
        }
        let mut l = vec![start.clone()];
        done.insert(start.clone());
        let (mut prev, mut at) = (start, &ends[start][0]);
        while at != start {
            if !done.insert(at.clone()) {
                return Err(format!("its boundary passes twice through {at}"));
            }
            l.push(at.clone());
            let next = ends[at].iter().find(|n| *n != prev).unwrap_or(prev);
            (prev, at) = (at, next);
        }
        loops.push(l);
    }
    Ok(loops)
}

/// The most likely vertices on one line of a face, and the most steps of the search for its edges.
const MAX_ON_LINE: usize = 16;
const MAX_STEPS: usize = 100_000;

/// The number of ways to choose `k` of `n`, saturating.
fn choices(n: usize, k: usize) -> usize {
    (0..k).fold(1usize, |c, i| c.saturating_mul(n - i) / (i + 1))
}

/// The search for the edges of a face among its likely vertices: on each line, `2k` of the likely vertices on it,
/// paired up in their order along it (first with second, …), such that every likely vertex ends no edge (it is no
/// vertex of the face) or two.
struct EdgeSearch<'a> {
    /// Each line: one neighbour on it, its shared edge count, its likely vertices in order along it.
    lines: &'a [(usize, usize, Vec<usize>)],
    /// How many chosen edges end at each likely vertex.
    degree: Vec<usize>,
    /// How many lines not yet chosen hold each likely vertex.
    left: Vec<usize>,
    chosen: Vec<(usize, usize)>,
    /// The first complete choice and how many there are (counting stops at 2).
    found: Option<Vec<(usize, usize)>>,
    count: usize,
    steps: usize,
}

impl EdgeSearch<'_> {
    fn run(&mut self, line: usize) {
        if self.count >= 2 || self.steps > MAX_STEPS {
            return;
        }
        self.steps += 1;
        let Some((_, k, on)) = self.lines.get(line) else {
            self.count += 1;
            if self.found.is_none() {
                self.found = Some(self.chosen.clone());
            }
            return;
        };
        for &i in on {
            self.left[i] -= 1;
        }
        let mut pick = Vec::with_capacity(2 * k);
        self.pick(line, on, 0, 2 * k, &mut pick);
        for &i in on {
            self.left[i] += 1;
        }
    }

    /// Choose `want` more of `on[from..]` into `pick`, then go on to the next line.
    fn pick(&mut self, line: usize, on: &[usize], from: usize, want: usize, pick: &mut Vec<usize>) {
        if self.count >= 2 || self.steps > MAX_STEPS {
            return;
        }
        if want == 0 {
            let pairs: Vec<(usize, usize)> = pick.chunks(2).map(|p| (p[0], p[1])).collect();
            for &(p, q) in &pairs {
                self.degree[p] += 1;
                self.degree[q] += 1;
            }
            // a vertex no later line holds must end no edge or two
            let fits = on
                .iter()
                .all(|&i| self.degree[i] <= 2 && (self.left[i] > 0 || self.degree[i] != 1));
            if fits {
                self.chosen.extend(&pairs);
                self.run(line + 1);
                self.chosen.truncate(self.chosen.len() - pairs.len());
            }
            for &(p, q) in &pairs {
                self.degree[p] -= 1;
                self.degree[q] -= 1;
            }
            return;
        }
        for at in from..=on.len().saturating_sub(want) {
            pick.push(on[at]);
            self.pick(line, on, at + 1, want - 1, pick);
            pick.pop();
        }
    }
}

/// Whether the planes `g` and `h` meet the plane `f` in the same line: the three planes' coefficient vectors span
/// only two dimensions (`g` and `h` not parallel to `f`).
fn same_line(f: &Plane, g: &Plane, h: &Plane) -> bool {
    let rows = [f.coefficients(), g.coefficients(), h.coefficients()];
    let minor = |c: [usize; 3]| {
        let m = |r: usize, k: usize| &rows[r][c[k]];
        m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1))
            - m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0))
            + m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0))
    };
    [[0, 1, 2], [0, 1, 3], [0, 2, 3], [1, 2, 3]]
        .into_iter()
        .all(|c| minor(c) == Int::ZERO)
}

/// The faces through `q` reachable from `f` across arcs of faces through `q`, when they hold a simple circuit
/// through `f`: those in a component, without `f`, that meets two of `f`'s neighbours. Empty when `q` is not a
/// likely vertex.
fn circuit_faces(f: usize, q: &Point, planes: &[&Plane], neighbours: &[Vec<usize>]) -> Vec<usize> {
    let through = |g: usize| side(planes[g], q) == Side::On;
    let mut found = vec![f];
    let mut slot: HashMap<usize, usize> = HashMap::from([(f, 0)]);
    let mut k = 0;
    while k < found.len() {
        let g = found[k];
        for &h in &neighbours[g] {
            if !slot.contains_key(&h) && through(h) {
                slot.insert(h, found.len());
                found.push(h);
            }
        }
        k += 1;
    }
    let mut sets = DisjointSets::new(found.len());
    for (i, &g) in found.iter().enumerate().skip(1) {
        for h in &neighbours[g] {
            if let Some(&j) = slot.get(h) {
                if j != 0 {
                    sets.union(i, j);
                }
            }
        }
    }
    let at_f: Vec<usize> = neighbours[f]
        .iter()
        .filter_map(|h| slot.get(h).copied())
        .collect();
    let mut meets: HashMap<usize, usize> = HashMap::new();
    for &i in &at_f {
        *meets.entry(sets.find(i)).or_default() += 1;
    }
    (1..found.len())
        .filter(|&i| meets.get(&sets.find(i)).is_some_and(|&c| c >= 2))
        .map(|i| found[i])
        .collect()
}

/// Series reduction of `adj` (symmetric neighbour sets) at every node other than `keep`: a node of degree 2 is
/// replaced by an arc between its neighbours, a node of degree 1 or less is removed. Returns, for each node still
/// adjacent to `keep`, the neighbour of `keep` its arc started from; `Err` with two neighbours of `keep` whose arcs
/// became parallel.
fn reduce_series(
    keep: usize,
    adj: &mut [BTreeSet<usize>],
) -> Result<HashMap<usize, usize>, (usize, usize)> {
    let mut first_hop: HashMap<usize, usize> = adj[keep].iter().map(|&g| (g, g)).collect();
    let mut queue: Vec<usize> = (0..adj.len())
        .filter(|&v| v != keep && adj[v].len() <= 2)
        .collect();
    while let Some(v) = queue.pop() {
        if v == keep || adj[v].len() > 2 {
            continue;
        }
        let around: Vec<usize> = adj[v].iter().copied().collect();
        for &w in &around {
            adj[w].remove(&v);
        }
        adj[v].clear();
        let hop = first_hop.remove(&v);
        if let [a, b] = around[..] {
            if adj[a].contains(&b) {
                if a == keep || b == keep {
                    let other = if a == keep { b } else { a };
                    return Err((first_hop[&other], hop.unwrap_or(other)));
                }
            } else {
                adj[a].insert(b);
                adj[b].insert(a);
                if a == keep {
                    first_hop.insert(b, hop.unwrap_or(v));
                } else if b == keep {
                    first_hop.insert(a, hop.unwrap_or(v));
                }
            }
        }
        queue.extend(
            around
                .iter()
                .copied()
                .filter(|&w| w != keep && adj[w].len() <= 2),
        );
    }
    Ok(first_hop)
}

/// The corners of the loop of face `f` along which its neighbours come in the cyclic `order`: where the planes of
/// `f` and of two consecutive neighbours meet.
fn corners(f: usize, planes: &[&Plane], order: &[usize]) -> Result<Vec<Point>, String> {
    (0..order.len())
        .map(|i| {
            let (a, b) = (order[i], order[(i + 1) % order.len()]);
            intersect_planes(planes[f], planes[a], planes[b]).ok_or_else(|| {
                format!("its consecutive neighbours {a} and {b} meet it in parallel lines")
            })
        })
        .collect()
}

/// The loops turned so that the one enclosing the largest area runs counter-clockwise seen from outside and comes
/// first, the others clockwise.
fn orient(f: usize, plane: &Plane, mut loops: Vec<Vec<Point>>) -> Result<Vec<Vec<Point>>, String> {
    if loops.is_empty() {
        return Err("no block of its face subgraph bounds a loop".into());
    }
    let areas: Vec<Rational> = loops.iter().map(|l| projected_area(l, plane)).collect();
    let outer = (0..loops.len())
        .max_by(|&i, &j| areas[i].cmp(&areas[j]))
        .unwrap_or(0);
    loops.swap(0, outer);
    for (i, l) in loops.iter_mut().enumerate() {
        let ids: Vec<usize> = (0..l.len()).collect();
        let want = if i == 0 {
            Sign::Positive
        } else {
            Sign::Negative
        };
        match polygon_orientation(l, &ids, plane) {
            Sign::Zero => return Err(format!("a loop of face {f} has no area")),
            s if s != want => l.reverse(),
            _ => {}
        }
    }
    Ok(loops)
}

/// Twice the absolute area of the polygon `l` projected along its plane's dominant axis (comparable between
/// polygons of one plane).
fn projected_area(l: &[Point], plane: &Plane) -> Rational {
    let axis = plane.dominant_axis();
    let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
    let mut sum = Rational::ZERO;
    for k in 0..l.len() {
        let (p, q) = (l[k].coords(), l[(k + 1) % l.len()].coords());
        sum += &p[i] * &q[j] - &q[i] * &p[j];
    }
    if sum < Rational::ZERO {
        -sum
    } else {
        sum
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::canonical::canonical_form;
    use steinitz_solid::primitives;

    #[test]
    fn convex_and_orthogonal_genus_zero_solids_come_back() {
        let r = |x: i64| Rational::from(x);
        let solids = [
            primitives::cuboid([r(0), r(0), r(0)], [r(2), r(3), r(5)]).unwrap(),
            primitives::tetrahedron(r(1)).unwrap(),
            primitives::prism(7, r(2), r(3)).unwrap(),
            // an L of three cubes and a box with a dent in its top (a face with a hole)
            primitives::union_of_unit_cubes(&[[0, 0, 0], [1, 0, 0], [0, 1, 0]]).unwrap(),
            // a block with a notch cut into the middle of its top front edge: the top and the front share two
            // edges (a separation pair of their face subgraphs)
            primitives::union_of_unit_cubes(
                &(0..20)
                    .map(|i| [i % 5, i / 5 % 2, i / 10])
                    .filter(|c| *c != [2, 0, 1])
                    .collect::<Vec<_>>(),
            )
            .unwrap(),
        ];
        let mut several = 0;
        for s in &solids {
            let sdr = Sdr::of_solid(s, None).unwrap();
            let back = sdr.rebuild_from_face_subgraphs().unwrap();
            several += usize::from(sdr.fcg.arcs.iter().any(|a| a.edges > 1));
            assert_eq!(canonical_form(&back), canonical_form(s));
        }
        assert_eq!(several, 1);
    }
}
