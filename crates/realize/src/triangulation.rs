//! Combinatorial triangulated spheres: validation, rotation systems and
//! conversion from polygon meshes and embedded graphs.

use crate::error::{InputProblem, ManifoldProblem, NotApplicable, RealizeError};
use std::collections::{HashMap, HashSet};
use steinitz_base::DisjointSets;
use steinitz_graph::embedding::Embedding;
use steinitz_graph::Graph;

/// A combinatorial triangulated 2-sphere: vertices `0..n`, consistently
/// oriented triangles, every edge in exactly two triangles (once in each
/// direction), every vertex link one cycle, connected, Euler characteristic 2.
/// The graph of such a surface with `n ≥ 4` is simple and 3-connected.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Triangulation {
    n: usize,
    triangles: Vec<[usize; 3]>,
}

/// The key of an undirected edge.
pub(crate) fn edge_key(a: usize, b: usize) -> (usize, usize) {
    if a < b {
        (a, b)
    } else {
        (b, a)
    }
}

impl Triangulation {
    /// Validates `triangles` over vertices `0..n` (see the type docs for the
    /// conditions); the error names the first violation found.
    pub fn new(n: usize, triangles: Vec<[usize; 3]>) -> Result<Triangulation, RealizeError> {
        validate(n, &triangles)?;
        Ok(Triangulation { n, triangles })
    }

    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.n
    }

    /// The oriented triangles, as given.
    pub fn triangles(&self) -> &[[usize; 3]] {
        &self.triangles
    }

    /// The undirected edges `(a, b)` with `a < b`, sorted.
    pub fn edges(&self) -> Vec<(usize, usize)> {
        let mut e: Vec<(usize, usize)> = self
            .triangles
            .iter()
            .flat_map(|t| (0..3).map(move |i| (t[i], t[(i + 1) % 3])))
            .filter(|&(a, b)| a < b)
            .collect();
        e.sort_unstable();
        e
    }

    /// For every vertex its neighbours in cyclic order: for a triangle
    /// `(u, a, b)` the neighbour `b` follows `a` around `u`.
    pub fn rotations(&self) -> Vec<Vec<usize>> {
        let mut succ: Vec<Vec<(usize, usize)>> = vec![Vec::new(); self.n];
        for t in &self.triangles {
            for i in 0..3 {
                succ[t[i]].push((t[(i + 1) % 3], t[(i + 2) % 3]));
            }
        }
        succ.into_iter()
            .map(|pairs| {
                let map: HashMap<usize, usize> = pairs.iter().copied().collect();
                let start = pairs[0].0;
                let mut cyc = vec![start];
                let mut cur = map[&start];
                while cur != start {
                    cyc.push(cur);
                    cur = map[&cur];
                }
                cyc
            })
            .collect()
    }

    /// The same surface with every triangle reversed.
    pub fn reversed(&self) -> Triangulation {
        Triangulation {
            n: self.n,
            triangles: self.triangles.iter().map(|t| [t[0], t[2], t[1]]).collect(),
        }
    }
}

fn validate(n: usize, tris: &[[usize; 3]]) -> Result<(), RealizeError> {
    if n < 4 {
        return Err(InputProblem::TooFewVertices(n).into());
    }
    let mut directed: HashSet<(usize, usize)> = HashSet::with_capacity(3 * tris.len());
    let mut used = vec![false; n];
    for (fi, t) in tris.iter().enumerate() {
        for &v in t {
            if v >= n {
                return Err(InputProblem::VertexOutOfRange {
                    triangle: fi,
                    vertex: v,
                    count: n,
                }
                .into());
            }
            used[v] = true;
        }
        if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
            return Err(InputProblem::RepeatedVertex {
                triangle: fi,
                corners: *t,
            }
            .into());
        }
        for i in 0..3 {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            if !directed.insert((a, b)) {
                return Err(ManifoldProblem::EdgeUsedTwice { a, b, triangle: fi }.into());
            }
        }
    }
    if let Some(v) = used.iter().position(|u| !u) {
        return Err(InputProblem::UnusedVertex(v).into());
    }
    // in triangle order, so that the same input always names the same edge
    for t in tris {
        for i in 0..3 {
            let (a, b) = (t[i], t[(i + 1) % 3]);
            if !directed.contains(&(b, a)) {
                return Err(ManifoldProblem::BoundaryEdge { a, b }.into());
            }
        }
    }
    // vertex links: the successor map around each vertex must be one cycle
    let mut succ: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
    for t in tris {
        for i in 0..3 {
            succ[t[i]].push((t[(i + 1) % 3], t[(i + 2) % 3]));
        }
    }
    for (v, pairs) in succ.iter().enumerate() {
        let map: HashMap<usize, usize> = pairs.iter().copied().collect();
        let start = pairs[0].0;
        let mut len = 1;
        let mut cur = map[&start];
        while cur != start {
            len += 1;
            cur = match map.get(&cur) {
                Some(&c) => c,
                None => break,
            };
            if len > pairs.len() {
                break;
            }
        }
        if len != pairs.len() {
            return Err(ManifoldProblem::PinchedVertex(v).into());
        }
    }
    // connected shells
    let mut sets = DisjointSets::<usize>::new(n);
    for t in tris {
        sets.union(t[0], t[1]);
        sets.union(t[1], t[2]);
    }
    let shells = sets.count();
    if shells != 1 {
        return Err(RealizeError::Shells(shells));
    }
    let e = directed.len() / 2;
    let euler = n as i64 - e as i64 + tris.len() as i64;
    if euler != 2 {
        return Err(RealizeError::Genus {
            genus: (2 - euler) / 2,
            euler,
        });
    }
    Ok(())
}

/// Triangulates polygon faces over vertices `0..n` (triangles are kept as
/// they are; a polygon is split by a fan from a corner whose diagonals are not
/// already edges) and validates the result as a [`Triangulation`].
pub fn triangulation_from_faces(
    n: usize,
    faces: &[Vec<usize>],
) -> Result<Triangulation, RealizeError> {
    let mut edges: HashSet<(usize, usize)> = HashSet::new();
    for (fi, f) in faces.iter().enumerate() {
        if f.len() < 3 {
            return Err(InputProblem::ShortFace {
                face: fi,
                len: f.len(),
            }
            .into());
        }
        for i in 0..f.len() {
            edges.insert(edge_key(f[i], f[(i + 1) % f.len()]));
        }
    }
    let mut tris = Vec::with_capacity(faces.len() * 2);
    for (fi, f) in faces.iter().enumerate() {
        let k = f.len();
        if k == 3 {
            tris.push([f[0], f[1], f[2]]);
            continue;
        }
        let apex = (0..k).find(|&s| {
            (2..k - 1).all(|j| {
                let d = edge_key(f[s], f[(s + j) % k]);
                d.0 != d.1 && !edges.contains(&d)
            })
        });
        let Some(s) = apex else {
            return Err(InputProblem::NoFan(fi).into());
        };
        for j in 2..k - 1 {
            edges.insert(edge_key(f[s], f[(s + j) % k]));
        }
        for j in 1..k - 1 {
            tris.push([f[s], f[(s + j) % k], f[(s + j + 1) % k]]);
        }
    }
    Triangulation::new(n, tris)
}

/// The faces of an embedded graph as vertex cycles (tails of the darts of
/// each traced face).
pub fn embedding_faces(emb: &Embedding) -> Vec<Vec<usize>> {
    emb.faces()
        .into_iter()
        .map(|f| f.into_iter().map(|d| emb.tail(d)).collect())
        .collect()
}

/// The triangulation of an embedded graph whose faces are all triangles.
pub fn triangulation_from_embedding(emb: &Embedding) -> Result<Triangulation, RealizeError> {
    let faces = embedding_faces(emb);
    if let Some(f) = faces.iter().find(|f| f.len() != 3) {
        return Err(RealizeError::MethodNotApplicable {
            method: crate::Method::ShapiroTal,
            reason: NotApplicable::NotATriangulation(f.len()),
        });
    }
    let tris = faces.iter().map(|f| [f[0], f[1], f[2]]).collect();
    Triangulation::new(emb.node_count(), tris)
}

/// The undirected simple edge set of a graph, `(a, b)` with `a < b`, sorted.
pub fn graph_edges(g: &Graph) -> Vec<(usize, usize)> {
    let mut e: Vec<(usize, usize)> = g
        .arcs()
        .iter()
        .map(|a| edge_key(a.ends[0], a.ends[1]))
        .collect();
    e.sort_unstable();
    e.dedup();
    e
}

/// The undirected edges `(a, b)`, `a < b`, of polygon faces (sorted, unique).
pub fn polygon_edges(faces: &[Vec<usize>]) -> Vec<(usize, usize)> {
    let mut e: Vec<(usize, usize)> = faces
        .iter()
        .flat_map(|f| (0..f.len()).map(move |i| edge_key(f[i], f[(i + 1) % f.len()])))
        .collect();
    e.sort_unstable();
    e.dedup();
    e
}
