//! The validated boundary representation.

use crate::build::order_by_keys;
use crate::error::SolidError;
use rayon::prelude::*;
use steinitz_base::parallel::PAR_MIN;
use steinitz_base::DisjointSets;
use steinitz_exact::{Plane, Point};

/// Index of a vertex in [`Solid::vertices`].
pub type VertexId = usize;
/// Index of a face in [`Solid::faces`].
pub type FaceId = usize;
/// Index of an edge in [`Solid::edges`].
pub type EdgeId = usize;

/// A planar face: its exact plane and its boundary loops.
///
/// Invariant: every vertex of every loop lies exactly on `plane`; `loops[0]`
/// is the outer boundary, counter-clockwise seen from outside (from the side
/// the plane's normal points to); `loops[1..]` are holes, clockwise seen from
/// outside. Consecutive vertices of a loop are distinct.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Face {
    /// The oriented plane, normal pointing out of the material.
    pub plane: Plane,
    /// Outer loop first, then inner loops.
    pub loops: Vec<Vec<VertexId>>,
}

impl Face {
    /// Number of inner loops (holes).
    pub fn hole_count(&self) -> usize {
        self.loops.len() - 1
    }

    /// Every directed boundary edge `(from, to)` of the face, loop by loop.
    pub fn directed_edges(&self) -> impl Iterator<Item = (VertexId, VertexId)> + '_ {
        self.loops
            .iter()
            .flat_map(|l| (0..l.len()).map(move |i| (l[i], l[(i + 1) % l.len()])))
    }
}

/// An edge: two vertices and the two faces that meet there.
///
/// Invariant: `faces[0]` traverses the edge `vertices[0] → vertices[1]`,
/// `faces[1]` traverses it `vertices[1] → vertices[0]`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Edge {
    /// The end vertices.
    pub vertices: [VertexId; 2],
    /// The face on each side (see the invariant).
    pub faces: [FaceId; 2],
}

/// A connected component of the surface.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Shell {
    /// Faces of the shell, sorted.
    pub faces: Vec<FaceId>,
    /// Number of vertices.
    pub vertices: usize,
    /// Number of edges.
    pub edges: usize,
    /// Number of inner loops of its faces.
    pub inner_loops: usize,
    /// Genus: `(2 − (v − e + f − r)) / 2`.
    pub genus: usize,
}

/// A closed, oriented 2-manifold polyhedral surface with exact planar faces.
///
/// Invariants (checked by [`Solid::from_faces`]): each undirected edge is
/// used by exactly two face loops, once in each direction; the faces around
/// every vertex form one circuit; each face satisfies the [`Face`]
/// invariant; every vertex is used by some face.
#[derive(Clone, Debug)]
pub struct Solid {
    vertices: Vec<Point>,
    faces: Vec<Face>,
    edges: Vec<Edge>,
    /// Vertex `v`'s cycles occupy `cycle_start[v]..cycle_start[v + 1]` of
    /// `face_cycles` and `edge_cycles` (one flat array each, no per-vertex
    /// allocation).
    cycle_start: Vec<usize>,
    /// The faces around each vertex in counter-clockwise order seen from outside.
    face_cycles: Vec<FaceId>,
    /// The edges around each vertex in the same order (edge `i` lies between
    /// faces `i` and `i + 1` of the vertex's face cycle).
    edge_cycles: Vec<EdgeId>,
    shells: Vec<Shell>,
}

impl Solid {
    /// Validates the topology of `faces` over `vertices` and builds the
    /// derived structure (edges, face cycles around vertices, shells).
    ///
    /// Face planes and loop orientation are trusted here (the builder
    /// establishes them); use [`Solid::check_geometry`] to verify them.
    pub fn from_faces(vertices: Vec<Point>, faces: Vec<Face>) -> Result<Solid, SolidError> {
        if faces.is_empty() {
            return Err(SolidError::Empty);
        }
        let nv = vertices.len();
        let (half, prev) = all_half_edges(&faces, nv)?;
        let pairing = pair_half_edges(&half)?;
        let (cycle_start, face_cycles, edge_cycles) = vertex_cycles(&half, &prev, &pairing, nv)?;
        drop((pairing.twin, pairing.edge_of, prev, half));
        let edges = pairing.edges;
        let shells = compute_shells(nv, &faces, &edges)?;
        Ok(Solid {
            vertices,
            faces,
            edges,
            cycle_start,
            face_cycles,
            edge_cycles,
            shells,
        })
    }

    /// The exact vertex positions.
    pub fn vertices(&self) -> &[Point] {
        &self.vertices
    }

    /// The faces.
    pub fn faces(&self) -> &[Face] {
        &self.faces
    }

    /// The edges.
    pub fn edges(&self) -> &[Edge] {
        &self.edges
    }

    /// The faces around vertex `v`, counter-clockwise seen from outside.
    pub fn face_cycle(&self, v: VertexId) -> &[FaceId] {
        &self.face_cycles[self.cycle_start[v]..self.cycle_start[v + 1]]
    }

    /// The edges around vertex `v`; edge `i` lies between faces `i` and `i+1` of [`Solid::face_cycle`].
    pub fn edge_cycle(&self, v: VertexId) -> &[EdgeId] {
        &self.edge_cycles[self.cycle_start[v]..self.cycle_start[v + 1]]
    }

    /// The connected components of the surface.
    pub fn shells(&self) -> &[Shell] {
        &self.shells
    }

    /// Total number of inner loops (holes in faces).
    pub fn inner_loops(&self) -> usize {
        self.faces.iter().map(Face::hole_count).sum()
    }

    /// `v − e + f − r`, which equals `2(s − h)` summed over shells.
    pub fn euler_characteristic(&self) -> i64 {
        self.vertices.len() as i64 - self.edges.len() as i64 + self.faces.len() as i64
            - self.inner_loops() as i64
    }

    /// Checks the generalized Euler formula `v − e + f = 2(s − h) + r`.
    pub fn euler_holds(&self) -> bool {
        let s = self.shells.len() as i64;
        let h: i64 = self.shells.iter().map(|s| s.genus as i64).sum();
        self.vertices.len() as i64 - self.edges.len() as i64 + self.faces.len() as i64
            == 2 * (s - h) + self.inner_loops() as i64
    }

    /// Verifies the geometric invariants exactly: every loop vertex on its
    /// face plane and every outer loop counter-clockwise, every hole
    /// clockwise, seen from outside. Returns the first violation.
    pub fn check_geometry(&self) -> Result<(), SolidError> {
        for (f, face) in self.faces.iter().enumerate() {
            for l in &face.loops {
                for &v in l {
                    if steinitz_exact::side(&face.plane, &self.vertices[v])
                        != steinitz_exact::Side::On
                    {
                        return Err(SolidError::NonPlanarFace {
                            face: f,
                            line: 0,
                            vertex: v,
                        });
                    }
                }
            }
            for (i, l) in face.loops.iter().enumerate() {
                let s = steinitz_exact::polygon_orientation(&self.vertices, l, &face.plane);
                let want = if i == 0 {
                    steinitz_exact::Sign::Positive
                } else {
                    steinitz_exact::Sign::Negative
                };
                if s != want {
                    return Err(SolidError::BadFaceBoundary {
                        face: f,
                        reason: format!(
                            "loop {i} runs {} seen from outside",
                            if s == steinitz_exact::Sign::Positive {
                                "counter-clockwise"
                            } else {
                                "clockwise or degenerately"
                            }
                        ),
                    });
                }
            }
        }
        Ok(())
    }

    /// Consumes the solid, returning its vertices and faces.
    pub fn into_parts(self) -> (Vec<Point>, Vec<Face>) {
        (self.vertices, self.faces)
    }
}

/// Every face's half-edges `(from, to, face)`, each face's loops in order,
/// with each one's predecessor within its loop (on all threads for many
/// faces); the first bad face in face order is the error (see [`half_edges`]).
fn all_half_edges(faces: &[Face], nv: usize) -> Result<(Vec<HalfEdge>, Vec<u32>), SolidError> {
    let mut face_start = Vec::with_capacity(faces.len() + 1);
    face_start.push(0usize);
    for f in faces {
        let n: usize = f.loops.iter().map(Vec::len).sum();
        face_start.push(face_start[face_start.len() - 1] + n);
    }
    let total = face_start[faces.len()];
    let mut half: Vec<HalfEdge> = vec![(0, 0, 0); total];
    let mut prev = vec![0u32; total];
    if faces.len() < PAR_MIN {
        half_edges(faces, 0..faces.len(), &face_start, nv, &mut half, &mut prev)?;
    } else {
        // face blocks with their own parts of the arrays; the first
        // error of the first failing block is the serial one
        const BLOCK: usize = 4096;
        let mut jobs = Vec::with_capacity(faces.len().div_ceil(BLOCK));
        let (mut hs, mut ps) = (half.as_mut_slice(), prev.as_mut_slice());
        for b in (0..faces.len()).step_by(BLOCK) {
            let fs = b..(b + BLOCK).min(faces.len());
            let len = face_start[fs.end] - face_start[fs.start];
            let (h_here, h_rest) = hs.split_at_mut(len);
            let (p_here, p_rest) = ps.split_at_mut(len);
            (hs, ps) = (h_rest, p_rest);
            jobs.push((fs, h_here, p_here));
        }
        let errors: Vec<Option<SolidError>> = jobs
            .into_par_iter()
            .map(|(fs, h, p)| half_edges(faces, fs, &face_start, nv, h, p).err())
            .collect();
        if let Some(e) = errors.into_iter().flatten().next() {
            return Err(e);
        }
    }
    Ok((half, prev))
}

/// The edges of a surface and how its half-edges make them.
struct Pairing {
    /// The other half-edge of each half-edge's edge.
    twin: Vec<u32>,
    /// The edge of each half-edge.
    edge_of: Vec<u32>,
    /// The edges, in the order of their sorted undirected keys.
    edges: Vec<Edge>,
}

/// Pairs the half-edges by sorting on the undirected key; every edge must
/// be used by exactly two half-edges running in opposite directions.
fn pair_half_edges(half: &[HalfEdge]) -> Result<Pairing, SolidError> {
    let key = |h: &HalfEdge| {
        let (a, b) = (h.0.min(h.1) as u64, h.0.max(h.1) as u64);
        (a << 32) | b
    };
    let keys: Vec<u64> = if half.len() < PAR_MIN {
        half.iter().map(key).collect()
    } else {
        half.par_iter().map(key).collect()
    };
    let order = order_by_keys(&keys);
    let mut twin = vec![u32::MAX; half.len()];
    let mut edge_of = vec![u32::MAX; half.len()];
    let mut edges = Vec::with_capacity(half.len() / 2);
    let mut i = 0;
    while i < order.len() {
        let k = keys[order[i] as usize];
        let mut j = i;
        while j < order.len() && keys[order[j] as usize] == k {
            j += 1;
        }
        let group = &order[i..j];
        let h0 = half[group[0] as usize];
        if group.len() == 1 {
            return Err(SolidError::OpenEdge {
                a: h0.0,
                b: h0.1,
                face: h0.2,
                line: 0,
            });
        }
        let h1 = half[group[1] as usize];
        if group.len() > 2 || h0.0 == h1.0 {
            return Err(SolidError::NonManifoldEdge {
                a: h0.0.min(h0.1),
                b: h0.0.max(h0.1),
                faces: group.iter().map(|&g| half[g as usize].2).collect(),
            });
        }
        twin[group[0] as usize] = group[1];
        twin[group[1] as usize] = group[0];
        let e = edges.len() as u32;
        edge_of[group[0] as usize] = e;
        edge_of[group[1] as usize] = e;
        edges.push(Edge {
            vertices: [h0.0, h0.1],
            faces: [h0.2, h1.2],
        });
        i = j;
    }
    Ok(Pairing {
        twin,
        edge_of,
        edges,
    })
}

/// Walks around every vertex: the faces and edges around each one, counter-
/// clockwise seen from outside, as flat arrays with offsets
/// `(cycle_start, face_cycles, edge_cycles)` (on all threads for many
/// vertices); an unused vertex or one where the faces form more than one
/// fan is an error (the first in vertex order).
fn vertex_cycles(
    half: &[HalfEdge],
    prev: &[u32],
    pairing: &Pairing,
    nv: usize,
) -> Result<VertexCycles, SolidError> {
    let mut outgoing_count = vec![0u32; nv];
    let mut first_out = vec![u32::MAX; nv];
    for (h, &(a, _, _)) in half.iter().enumerate() {
        outgoing_count[a] += 1;
        if first_out[a] == u32::MAX {
            first_out[a] = h as u32;
        }
    }
    // walk around each vertex: h -> twin(prev(h)) turns counter-clockwise
    // seen from outside; a valid vertex's cycle has one face per
    // outgoing half-edge, so the cycles' places are known beforehand
    let mut cycle_start = Vec::with_capacity(nv + 1);
    cycle_start.push(0);
    for &c in &outgoing_count {
        cycle_start.push(cycle_start.last().copied().unwrap_or(0) + c as usize);
    }
    let mut face_cycles = vec![0; half.len()];
    let mut edge_cycles = vec![0; half.len()];
    let walk = VertexWalk {
        half,
        prev,
        twin: &pairing.twin,
        edge_of: &pairing.edge_of,
        first_out: &first_out,
    };
    if nv < PAR_MIN {
        walk.vertices(0..nv, &cycle_start, &mut face_cycles, &mut edge_cycles)?;
    } else {
        // vertex blocks with their own parts of the cycle arrays; the
        // first error of the first failing block is the serial one
        const BLOCK: usize = 4096;
        let mut jobs = Vec::with_capacity(nv.div_ceil(BLOCK));
        let (mut fc, mut ec) = (face_cycles.as_mut_slice(), edge_cycles.as_mut_slice());
        for b in (0..nv).step_by(BLOCK) {
            let vs = b..(b + BLOCK).min(nv);
            let len = cycle_start[vs.end] - cycle_start[vs.start];
            let (f_here, f_rest) = fc.split_at_mut(len);
            let (e_here, e_rest) = ec.split_at_mut(len);
            (fc, ec) = (f_rest, e_rest);
            jobs.push((vs, f_here, e_here));
        }
        let errors: Vec<Option<SolidError>> = jobs
            .into_par_iter()
            .map(|(vs, f, e)| walk.vertices(vs, &cycle_start, f, e).err())
            .collect();
        if let Some(e) = errors.into_iter().flatten().next() {
            return Err(e);
        }
    }
    Ok((cycle_start, face_cycles, edge_cycles))
}

/// A half-edge `(from, to, face)`.
type HalfEdge = (VertexId, VertexId, FaceId);

/// `(cycle_start, face_cycles, edge_cycles)` of [`Solid`].
type VertexCycles = (Vec<usize>, Vec<FaceId>, Vec<EdgeId>);

/// What the walks around the vertices need of the half-edge structure.
struct VertexWalk<'a> {
    /// (from, to, face) of each half-edge.
    half: &'a [(VertexId, VertexId, FaceId)],
    /// The previous half-edge in its loop.
    prev: &'a [u32],
    /// The other half-edge of the same edge.
    twin: &'a [u32],
    /// The edge of each half-edge.
    edge_of: &'a [u32],
    /// The first half-edge leaving each vertex (`u32::MAX` for none).
    first_out: &'a [u32],
}

impl VertexWalk<'_> {
    /// Walks around the vertices `vs`, writing their face and edge cycles to
    /// `faces` and `edges` (which hold exactly their places
    /// `cycle_start[vs.start]..cycle_start[vs.end]`); the first vertex that
    /// is unused or where the faces form more than one fan is an error.
    fn vertices(
        &self,
        vs: std::ops::Range<usize>,
        cycle_start: &[usize],
        faces: &mut [FaceId],
        edges: &mut [EdgeId],
    ) -> Result<(), SolidError> {
        let offset = cycle_start[vs.start];
        for v in vs {
            if self.first_out[v] == u32::MAX {
                return Err(SolidError::Invalid(format!(
                    "vertex {v} is used by no face"
                )));
            }
            let (a, b) = (cycle_start[v] - offset, cycle_start[v + 1] - offset);
            let count = b - a;
            let start = self.first_out[v];
            let mut h = start;
            // the number of faces met before coming back to the start
            // (one more than `count` when the walk does not come back)
            let mut len = count + 1;
            for t in 0..count {
                faces[a + t] = self.half[h as usize].2;
                let p = self.prev[h as usize];
                edges[a + t] = self.edge_of[p as usize] as usize;
                h = self.twin[p as usize];
                if h == start {
                    len = t + 1;
                    break;
                }
            }
            if len != count {
                let fans = count / len.max(1);
                return Err(SolidError::NonManifoldVertex {
                    vertex: v,
                    fans: fans.max(2),
                });
            }
        }
        Ok(())
    }
}

fn compute_shells(nv: usize, faces: &[Face], edges: &[Edge]) -> Result<Vec<Shell>, SolidError> {
    let mut sets = DisjointSets::<usize>::new(faces.len());
    for e in edges {
        sets.union(e.faces[0], e.faces[1]);
    }
    let mut shell_of_root = vec![usize::MAX; faces.len()];
    let mut shells: Vec<Shell> = Vec::new();
    let mut face_shell = vec![0; faces.len()];
    for f in 0..faces.len() {
        let r = sets.find(f);
        if shell_of_root[r] == usize::MAX {
            shell_of_root[r] = shells.len();
            shells.push(Shell {
                faces: Vec::new(),
                vertices: 0,
                edges: 0,
                inner_loops: 0,
                genus: 0,
            });
        }
        let s = shell_of_root[r];
        face_shell[f] = s;
        shells[s].faces.push(f);
        shells[s].inner_loops += faces[f].hole_count();
    }
    for e in edges {
        shells[face_shell[e.faces[0]]].edges += 1;
    }
    let mut vertex_shell = vec![usize::MAX; nv];
    for (f, face) in faces.iter().enumerate() {
        for l in &face.loops {
            for &v in l {
                vertex_shell[v] = face_shell[f];
            }
        }
    }
    for &s in &vertex_shell {
        if s != usize::MAX {
            shells[s].vertices += 1;
        }
    }
    for (i, s) in shells.iter_mut().enumerate() {
        let chi = s.vertices as i64 - s.edges as i64 + s.faces.len() as i64 - s.inner_loops as i64;
        if chi > 2 || (2 - chi) % 2 != 0 {
            return Err(SolidError::BadEuler { shell: i, chi });
        }
        s.genus = ((2 - chi) / 2) as usize;
    }
    Ok(shells)
}

/// The half-edges `(from, to, face)` of the faces `fs` into `half`, and
/// each one's predecessor in its loop (a global half-edge index) into
/// `prev`; both slices start at half-edge `face_start[fs.start]`. The first
/// problem in face order is the error: a face without loops, a loop of
/// fewer than three vertices, a vertex out of range, a repeated vertex.
fn half_edges(
    faces: &[Face],
    fs: std::ops::Range<usize>,
    face_start: &[usize],
    nv: usize,
    half: &mut [(VertexId, VertexId, FaceId)],
    prev: &mut [u32],
) -> Result<(), SolidError> {
    let offset = face_start[fs.start];
    let mut at = 0;
    for f in fs {
        let face = &faces[f];
        if face.loops.is_empty() {
            return Err(SolidError::Invalid(format!("face {f} has no loops")));
        }
        for l in &face.loops {
            if l.len() < 3 {
                return Err(SolidError::ZeroAreaFace {
                    face: f,
                    line: 0,
                    reason: format!("a loop has only {} vertices", l.len()),
                });
            }
            let n = l.len();
            for i in 0..n {
                let (a, b) = (l[i], l[(i + 1) % n]);
                if a >= nv || b >= nv {
                    return Err(SolidError::VertexOutOfRange {
                        face: f,
                        line: 0,
                        vertex: a.max(b),
                        count: nv,
                    });
                }
                if a == b {
                    return Err(SolidError::ZeroAreaFace {
                        face: f,
                        line: 0,
                        reason: format!("vertex {a} repeats consecutively"),
                    });
                }
                half[at + i] = (a, b, f);
                prev[at + i] = (offset + at + (i + n - 1) % n) as u32;
            }
            at += n;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn from_faces_rebuilds_and_reports_the_first_bad_face() {
        // 8 · 34² = 9248 triangles: above the parallel threshold
        let solid = crate::primitives::octahedral_sphere_solid(34);
        assert!(solid.faces().len() >= PAR_MIN);
        let again = Solid::from_faces(solid.vertices().to_vec(), solid.faces().to_vec()).unwrap();
        assert_eq!(again.edges(), solid.edges());
        for v in 0..solid.vertices().len() {
            assert_eq!(again.face_cycle(v), solid.face_cycle(v));
        }
        let nv = solid.vertices().len();
        for threads in [1, 2, 4] {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(threads)
                .build()
                .unwrap();
            // two bad faces far apart (different blocks): the earlier is named
            let mut faces = solid.faces().to_vec();
            faces[7000].loops[0][1] = nv + 5;
            faces[3000].loops[0][2] = faces[3000].loops[0][1];
            let e = pool.install(|| Solid::from_faces(solid.vertices().to_vec(), faces.clone()));
            assert!(
                matches!(e, Err(SolidError::ZeroAreaFace { face: 3000, .. })),
                "{threads} threads: {e:?}"
            );
            faces[3000] = solid.faces()[3000].clone();
            let e = pool.install(|| Solid::from_faces(solid.vertices().to_vec(), faces.clone()));
            assert!(
                matches!(e, Err(SolidError::VertexOutOfRange { face: 7000, .. })),
                "{threads} threads: {e:?}"
            );
            faces[100].loops.clear();
            let e = pool.install(|| Solid::from_faces(solid.vertices().to_vec(), faces.clone()));
            assert!(
                matches!(e, Err(SolidError::Invalid(ref m)) if m.contains("face 100")),
                "{threads} threads: {e:?}"
            );
        }
    }
}
