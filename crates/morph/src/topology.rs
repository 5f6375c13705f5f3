//! Combinatorics of a closed oriented triangulated surface: edges, the face
//! across each triangle side, and the counter-clockwise order of neighbours
//! around each vertex.

use std::collections::HashMap;

/// Adjacency of a closed, consistently oriented genus-0 triangulation.
#[derive(Debug, Clone)]
pub struct Topology {
    /// Triangles, counter-clockwise seen from outside.
    pub triangles: Vec<[usize; 3]>,
    /// Undirected edges `[u, v]` with `u < v`, sorted.
    pub edges: Vec<[usize; 2]>,
    /// Per triangle and side `k` (from corner `k` to corner `k+1`): the edge id.
    pub side_edge: Vec<[usize; 3]>,
    /// Per triangle and side `k`: the triangle on the other side.
    pub across: Vec<[usize; 3]>,
    /// Per vertex: its neighbours in counter-clockwise order seen from outside.
    pub rotation: Vec<Vec<usize>>,
}

impl Topology {
    /// Builds the adjacency of `triangles` over `n` vertices; the error says
    /// which edge, vertex or count shows the surface is not a closed oriented
    /// genus-0 manifold.
    pub fn new(n: usize, triangles: &[[usize; 3]]) -> Result<Topology, String> {
        let mut directed: HashMap<(usize, usize), (usize, usize)> = HashMap::new();
        for (f, t) in triangles.iter().enumerate() {
            if t.iter().any(|&v| v >= n) {
                return Err(format!("triangle {f} has a vertex index out of range"));
            }
            if t[0] == t[1] || t[1] == t[2] || t[0] == t[2] {
                return Err(format!("triangle {f} repeats a vertex: {t:?}"));
            }
            for k in 0..3 {
                let key = (t[k], t[(k + 1) % 3]);
                if directed.insert(key, (f, k)).is_some() {
                    return Err(format!(
                        "directed edge {}→{} is used twice (non-manifold or inconsistently oriented)",
                        key.0, key.1
                    ));
                }
            }
        }
        let mut edges: Vec<[usize; 2]> = Vec::with_capacity(directed.len() / 2);
        for &(u, v) in directed.keys() {
            if !directed.contains_key(&(v, u)) {
                return Err(format!(
                    "edge {u}–{v} has a face on one side only (the surface is not closed)"
                ));
            }
            if u < v {
                edges.push([u, v]);
            }
        }
        edges.sort_unstable();
        let edge_id: HashMap<[usize; 2], usize> =
            edges.iter().enumerate().map(|(i, &e)| (e, i)).collect();
        let mut side_edge = vec![[0usize; 3]; triangles.len()];
        let mut across = vec![[0usize; 3]; triangles.len()];
        for (f, t) in triangles.iter().enumerate() {
            for k in 0..3 {
                let (u, v) = (t[k], t[(k + 1) % 3]);
                side_edge[f][k] = edge_id[&[u.min(v), u.max(v)]];
                across[f][k] = directed[&(v, u)].0;
            }
        }
        // Rotation: in triangle (v, a, b) the neighbour after a around v is b.
        let mut next: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
        for t in triangles {
            for k in 0..3 {
                next[t[k]].push((t[(k + 1) % 3], t[(k + 2) % 3]));
            }
        }
        let mut rotation = Vec::with_capacity(n);
        for (v, pairs) in next.iter().enumerate() {
            if pairs.is_empty() {
                return Err(format!("vertex {v} is on no triangle"));
            }
            let map: HashMap<usize, usize> = pairs.iter().copied().collect();
            let mut cycle = vec![pairs[0].0];
            let mut cur = map[&pairs[0].0];
            while cur != pairs[0].0 {
                cycle.push(cur);
                cur = *map
                    .get(&cur)
                    .ok_or_else(|| format!("vertex {v}: open fan"))?;
                if cycle.len() > pairs.len() {
                    return Err(format!("vertex {v}: its triangles do not form one fan"));
                }
            }
            if cycle.len() != pairs.len() {
                return Err(format!(
                    "vertex {v} is non-manifold (its triangles form more than one fan)"
                ));
            }
            rotation.push(cycle);
        }
        let chi = n as i64 - edges.len() as i64 + triangles.len() as i64;
        if chi != 2 {
            return Err(format!(
                "Euler characteristic V − E + F = {n} − {} + {} = {chi}, not 2 (genus {} or several shells)",
                edges.len(),
                triangles.len(),
                (2 - chi) / 2
            ));
        }
        Ok(Topology {
            triangles: triangles.to_vec(),
            edges,
            side_edge,
            across,
            rotation,
        })
    }

    /// The id of edge `{u, v}`, if it is an edge.
    pub fn edge_id(&self, u: usize, v: usize) -> Option<usize> {
        self.edges.binary_search(&[u.min(v), u.max(v)]).ok()
    }
}
