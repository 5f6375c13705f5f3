//! The merged graph of two overlaid spheres of directions: every vertex of
//! A, every vertex of B, every crossing of an A arc with a B arc; its edges
//! are the pieces of A's and B's edges; its faces are traced from the exact
//! cyclic order of edges around every vertex.

use std::collections::HashMap;

use crate::sphere::{det_sign, Centred};
use crate::topology::Topology;
use crate::walk::Trace;
use steinitz_exact::Sign;

/// What a merged vertex is.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Origin {
    /// Vertex `i` of A.
    VertexA(usize),
    /// Vertex `j` of B.
    VertexB(usize),
    /// The crossing of A's edge `edge_a` with B's edge `edge_b` (each `[u, v]`, `u < v`).
    Crossing {
        /// The A edge.
        edge_a: [usize; 2],
        /// The B edge.
        edge_b: [usize; 2],
    },
}

/// Which input edge a merged edge is a piece of.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Along {
    /// A piece of A's edge `[u, v]` (`u < v`).
    A([usize; 2]),
    /// A piece of B's edge `[u, v]` (`u < v`).
    B([usize; 2]),
}

/// One edge of the merged graph.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MergedEdge {
    /// The two merged vertices, in order along the input edge from its lower to its higher end.
    pub ends: [usize; 2],
    /// The input edge it is a piece of.
    pub along: Along,
}

/// The merged planar map.
#[derive(Debug, Clone)]
pub struct Overlay {
    /// Per merged vertex: what it is.
    pub origins: Vec<Origin>,
    /// Per merged vertex: the A triangle holding it when it is a B vertex, the
    /// B triangle holding it when it is an A vertex.
    pub located_in: Vec<Option<usize>>,
    /// The merged edges.
    pub edges: Vec<MergedEdge>,
    /// Faces, counter-clockwise seen from outside (convex on the sphere).
    pub polygons: Vec<Vec<usize>>,
    /// Number of crossings.
    pub crossings: usize,
}

/// Builds the merged map from both traces; `Err` when the two traces disagree
/// or the map is not a sphere (internal checks).
pub fn build(
    a: (&Centred, &Topology),
    b: (&Centred, &Topology),
    b_in_a: &Trace,
    a_in_b: &Trace,
) -> Result<Overlay, String> {
    let (ca, ta) = a;
    let (cb, tb) = b;
    let (na, nb) = (ca.dir.len(), cb.dir.len());
    let (id, origins) = number_crossings(na, nb, ta, tb, a_in_b)?;
    let crossings = id.len();
    let from_b: usize = b_in_a.crossings.iter().map(Vec::len).sum();
    if from_b != crossings {
        return Err(format!(
            "tracing A through B finds {crossings} crossings, tracing B through A finds {from_b}"
        ));
    }
    let n = origins.len();
    // Chains of merged vertices along every input edge.
    let chain_a: Vec<Vec<usize>> = ta
        .edges
        .iter()
        .enumerate()
        .map(|(ea, e)| {
            let mut c = vec![e[0]];
            c.extend(a_in_b.crossings[ea].iter().map(|&eb| id[&(ea, eb)]));
            c.push(e[1]);
            c
        })
        .collect();
    let mut chain_b: Vec<Vec<usize>> = Vec::with_capacity(tb.edges.len());
    for (eb, e) in tb.edges.iter().enumerate() {
        let mut c = vec![na + e[0]];
        for &ea in &b_in_a.crossings[eb] {
            let x = *id.get(&(ea, eb)).ok_or_else(|| {
                format!("B edge {eb} crosses A edge {ea} but not the other way round")
            })?;
            c.push(x);
        }
        c.push(na + e[1]);
        chain_b.push(c);
    }
    let mut edges = pieces(&chain_a, &ta.edges, Along::A);
    edges.extend(pieces(&chain_b, &tb.edges, Along::B));
    // Counter-clockwise neighbours of every merged vertex.
    let mut rotation: Vec<Vec<usize>> = Vec::with_capacity(n);
    rotation.extend(vertex_rotations(na, ta, &chain_a));
    rotation.extend(vertex_rotations(nb, tb, &chain_b));
    rotation.extend(crossing_rotations(
        &origins[na + nb..],
        na + nb,
        (ca, ta, &chain_a),
        (cb, tb, &chain_b),
    )?);
    let polygons = trace_faces(&rotation)?;
    let chi = n as i64 - edges.len() as i64 + polygons.len() as i64;
    if chi != 2 {
        return Err(format!("merged map has V − E + F = {chi}, not 2"));
    }
    let mut located_in: Vec<Option<usize>> = a_in_b
        .location
        .iter()
        .chain(&b_in_a.location)
        .map(|&f| Some(f))
        .collect();
    located_in.resize(n, None);
    Ok(Overlay {
        origins,
        located_in,
        edges,
        polygons,
        crossings,
    })
}

/// The merged vertex number of each crossing of (A edge, B edge).
type CrossingIds = HashMap<(usize, usize), usize>;

/// Numbers the merged vertices: A's `na` vertices, B's `nb`, then the
/// crossings in their order along A's edges. Returns the number of each
/// crossing (A edge, B edge) and every merged vertex's origin.
fn number_crossings(
    na: usize,
    nb: usize,
    ta: &Topology,
    tb: &Topology,
    a_in_b: &Trace,
) -> Result<(CrossingIds, Vec<Origin>), String> {
    let mut id = CrossingIds::new();
    let mut origins: Vec<Origin> = (0..na)
        .map(Origin::VertexA)
        .chain((0..nb).map(Origin::VertexB))
        .collect();
    for (ea, list) in a_in_b.crossings.iter().enumerate() {
        for &eb in list {
            let next = origins.len();
            if id.insert((ea, eb), next).is_some() {
                return Err(format!("A edge {ea} crosses B edge {eb} twice"));
            }
            origins.push(Origin::Crossing {
                edge_a: ta.edges[ea],
                edge_b: tb.edges[eb],
            });
        }
    }
    Ok((id, origins))
}

/// The merged edges along one solid's edges: the steps of each edge's chain.
fn pieces(
    chains: &[Vec<usize>],
    edges: &[[usize; 2]],
    along: fn([usize; 2]) -> Along,
) -> Vec<MergedEdge> {
    chains
        .iter()
        .zip(edges)
        .flat_map(|(c, e)| {
            c.windows(2).map(|w| MergedEdge {
                ends: [w[0], w[1]],
                along: along(*e),
            })
        })
        .collect()
}

/// The first merged vertex after the end of `chain` a walk starts from.
fn first_step(chain: &[usize], from_low: bool) -> usize {
    if from_low {
        chain[1]
    } else {
        chain[chain.len() - 2]
    }
}

/// The counter-clockwise merged neighbours of a solid's `count` vertices:
/// its own rotation, each edge replaced by the first step along its chain.
fn vertex_rotations<'a>(
    count: usize,
    topo: &'a Topology,
    chains: &'a [Vec<usize>],
) -> impl Iterator<Item = Vec<usize>> + 'a {
    (0..count).map(move |v| {
        topo.rotation[v]
            .iter()
            .map(|&w| {
                let e = topo.edge_id(v, w).expect("rotation lists edges");
                first_step(&chains[e], v < w)
            })
            .collect()
    })
}

/// Where each merged vertex sits inside the chains (crossings only; 0 for the rest).
fn chain_positions(chains: &[Vec<usize>], n: usize) -> Vec<usize> {
    let mut pos = vec![0usize; n];
    for c in chains {
        for (i, &x) in c.iter().enumerate().take(c.len() - 1).skip(1) {
            pos[x] = i;
        }
    }
    pos
}

/// The counter-clockwise neighbours of the crossings `crossings`, merged
/// vertices `first..`: the two neighbours along the A edge and the two along
/// the B edge, interleaved by the exact side of the B edge's start.
fn crossing_rotations(
    crossings: &[Origin],
    first: usize,
    (ca, ta, chain_a): (&Centred, &Topology, &[Vec<usize>]),
    (cb, tb, chain_b): (&Centred, &Topology, &[Vec<usize>]),
) -> Result<Vec<Vec<usize>>, String> {
    let n = first + crossings.len();
    let (pos_a, pos_b) = (chain_positions(chain_a, n), chain_positions(chain_b, n));
    let mut rotation = Vec::with_capacity(crossings.len());
    for (x, origin) in crossings.iter().enumerate() {
        let x = first + x;
        let Origin::Crossing { edge_a, edge_b } = *origin else {
            unreachable!("crossings come after the vertices")
        };
        let ca_chain = &chain_a[ta.edge_id(edge_a[0], edge_a[1]).expect("edge")];
        let cb_chain = &chain_b[tb.edge_id(edge_b[0], edge_b[1]).expect("edge")];
        let (i, j) = (pos_a[x], pos_b[x]);
        let (to_p, to_q) = (ca_chain[i - 1], ca_chain[i + 1]);
        let (to_r, to_s) = (cb_chain[j - 1], cb_chain[j + 1]);
        let r_left = match det_sign(&ca.dir[edge_a[0]], &ca.dir[edge_a[1]], &cb.dir[edge_b[0]]) {
            Sign::Positive => true,
            Sign::Negative => false,
            Sign::Zero => {
                return Err(format!(
                    "crossing {x}: B vertex on the great circle of its A edge"
                ))
            }
        };
        rotation.push(if r_left {
            vec![to_q, to_r, to_p, to_s]
        } else {
            vec![to_q, to_s, to_p, to_r]
        });
    }
    Ok(rotation)
}

/// Traces the faces of a rotation system (counter-clockwise neighbour lists):
/// after the dart `u → v` comes `v → w`, `w` the neighbour of `v` just before `u`.
fn trace_faces(rotation: &[Vec<usize>]) -> Result<Vec<Vec<usize>>, String> {
    let offsets: Vec<usize> = std::iter::once(0)
        .chain(rotation.iter().scan(0, |s, r| {
            *s += r.len();
            Some(*s)
        }))
        .collect();
    let mut seen = vec![false; offsets[rotation.len()]];
    let mut faces = Vec::new();
    for u0 in 0..rotation.len() {
        for i0 in 0..rotation[u0].len() {
            if seen[offsets[u0] + i0] {
                continue;
            }
            let mut face = Vec::new();
            let (mut u, mut i) = (u0, i0);
            loop {
                if seen[offsets[u] + i] {
                    if (u, i) == (u0, i0) {
                        break;
                    }
                    return Err(format!("dart {u}→{} is on two faces", rotation[u][i]));
                }
                seen[offsets[u] + i] = true;
                face.push(u);
                let v = rotation[u][i];
                let j = rotation[v]
                    .iter()
                    .position(|&x| x == u)
                    .ok_or_else(|| format!("edge {u}–{v} is missing at {v}"))?;
                let d = rotation[v].len();
                (u, i) = (v, (j + d - 1) % d);
            }
            faces.push(face);
        }
    }
    Ok(faces)
}
