//! The exact classes that congruences keep: of edges (squared length,
//! signed squared cosine of the dihedral angle, convex or reflex), of
//! vertices (the multiset of their edges' classes) and of faces (their loop
//! sizes); the darts a search walks; the components of the graph of
//! vertices and edges, with four affinely independent vertices of each.
//!
//! Class ids are interned in one table for both solids, so equal ids mean
//! equal classes.

use std::collections::HashMap;
use std::hash::Hash;

use super::same_sizes;
use steinitz_exact::{collinear, edge_convexity, orient3d, Point, Rational, Sign};
use steinitz_solid::Solid;

/// No vertex or face (in the partial maps and component lists).
pub(super) const NONE: u32 = u32::MAX;

/// Gives small integer ids to equal keys, shared by both solids.
#[derive(Default)]
pub(super) struct Interner {
    edges: HashMap<(Rational, Rational, Sign), u32>,
    lists: HashMap<Vec<u32>, u32>,
}

fn intern<K: Hash + Eq>(map: &mut HashMap<K, u32>, key: K) -> u32 {
    let next = map.len() as u32;
    *map.entry(key).or_insert(next)
}

/// The darts (vertex, position in its edge rotation) of a solid, flattened.
pub(super) struct Darts {
    /// Darts of vertex `v` are `offset[v]..offset[v + 1]`.
    pub(super) offset: Vec<u32>,
    /// The edge of each dart.
    pub(super) edge: Vec<u32>,
    /// The other end of the dart's edge.
    pub(super) neighbour: Vec<u32>,
    /// Face `i` of the vertex's face cycle (between edges `i − 1` and `i`).
    pub(super) face: Vec<u32>,
    /// Position of the same edge in the neighbour's rotation.
    pub(super) back: Vec<u32>,
}

impl Darts {
    fn new(s: &Solid) -> Darts {
        let nv = s.vertices().len();
        let mut offset = Vec::with_capacity(nv + 1);
        let mut total = 0u32;
        offset.push(0);
        for v in 0..nv {
            total += s.edge_cycle(v).len() as u32;
            offset.push(total);
        }
        let n = total as usize;
        let mut edge = Vec::with_capacity(n);
        let mut neighbour = Vec::with_capacity(n);
        let mut face = Vec::with_capacity(n);
        // position of each edge in the rotation of its vertices[0] and vertices[1]
        let mut pos = vec![[0u32; 2]; s.edges().len()];
        for v in 0..nv {
            for (i, (&e, &f)) in s.edge_cycle(v).iter().zip(s.face_cycle(v)).enumerate() {
                let ends = s.edges()[e].vertices;
                let side = usize::from(ends[0] != v);
                pos[e][side] = i as u32;
                edge.push(e as u32);
                neighbour.push(ends[1 - side] as u32);
                face.push(f as u32);
            }
        }
        let mut back = Vec::with_capacity(n);
        for v in 0..nv {
            for &e in s.edge_cycle(v) {
                let side = usize::from(s.edges()[e].vertices[0] != v);
                back.push(pos[e][1 - side]);
            }
        }
        Darts {
            offset,
            edge,
            neighbour,
            face,
            back,
        }
    }

    pub(super) fn degree(&self, v: usize) -> usize {
        (self.offset[v + 1] - self.offset[v]) as usize
    }

    pub(super) fn dart(&self, v: usize, i: usize) -> usize {
        self.offset[v] as usize + i
    }
}

/// Class ids of the edges, vertices and faces of one solid.
pub(super) struct Invariants {
    pub(super) darts: Darts,
    pub(super) edge_class: Vec<u32>,
    pub(super) vertex_class: Vec<u32>,
    pub(super) face_class: Vec<u32>,
    /// The connected component of each vertex in the graph of vertices and
    /// edges (finer than the shells: the loops of a face with holes may lie
    /// in different components).
    pub(super) component: Vec<u32>,
    /// Number of components.
    pub(super) components: usize,
}

impl Invariants {
    /// Exact metric classes.
    pub(super) fn new(s: &Solid, interner: &mut Interner) -> Invariants {
        let edge_class = s
            .edges()
            .iter()
            .map(|e| {
                let key = edge_key(s, e.vertices, e.faces);
                intern(&mut interner.edges, key)
            })
            .collect();
        Invariants::with_edge_classes(s, edge_class, interner)
    }

    /// Only the combinatorics: every edge in one class.
    pub(super) fn combinatorial(s: &Solid, interner: &mut Interner) -> Invariants {
        Invariants::with_edge_classes(s, vec![0; s.edges().len()], interner)
    }

    fn with_edge_classes(s: &Solid, edge_class: Vec<u32>, interner: &mut Interner) -> Invariants {
        let darts = Darts::new(s);
        let nv = s.vertices().len();
        let mut key = Vec::new();
        let vertex_class = (0..nv)
            .map(|v| {
                key.clear();
                key.extend(s.edge_cycle(v).iter().map(|&e| edge_class[e]));
                key.sort_unstable();
                intern(&mut interner.lists, key.clone())
            })
            .collect();
        let face_class = s
            .faces()
            .iter()
            .map(|f| {
                // outer size, a marker, then the sorted hole sizes
                let mut holes: Vec<u32> = f.loops[1..].iter().map(|l| l.len() as u32).collect();
                holes.sort_unstable();
                let mut key = vec![f.loops[0].len() as u32, u32::MAX];
                key.extend(holes);
                intern(&mut interner.lists, key)
            })
            .collect();
        let (component, components) = vertex_components(&darts, nv);
        Invariants {
            darts,
            edge_class,
            vertex_class,
            face_class,
            component,
            components,
        }
    }

    /// Same element counts and class histograms.
    pub(super) fn same_counts(&self, other: &Invariants, a: &Solid, b: &Solid) -> bool {
        if !same_sizes(a, b) || self.components != other.components {
            return false;
        }
        let sorted = |v: &[u32]| {
            let mut v = v.to_vec();
            v.sort_unstable();
            v
        };
        sorted(&self.edge_class) == sorted(&other.edge_class)
            && sorted(&self.vertex_class) == sorted(&other.vertex_class)
            && sorted(&self.face_class) == sorted(&other.face_class)
    }

    /// The anchor dart of `self` (a vertex in a component spanning space and one
    /// of its edges) whose classes are rarest in `other`.
    pub(super) fn anchor(&self, other: &Invariants, geometry: &Geometry) -> Option<(usize, usize)> {
        let mut vertex_count: HashMap<u32, u32> = HashMap::new();
        for &c in &other.vertex_class {
            *vertex_count.entry(c).or_default() += 1;
        }
        let mut edge_count: HashMap<u32, u32> = HashMap::new();
        for &c in &other.edge_class {
            *edge_count.entry(c).or_default() += 1;
        }
        let v = (0..self.vertex_class.len())
            .filter(|&v| geometry.frames[self.component[v] as usize].is_some())
            .min_by_key(|&v| {
                vertex_count
                    .get(&self.vertex_class[v])
                    .copied()
                    .unwrap_or(0)
            })?;
        let d = &self.darts;
        let i = (0..d.degree(v)).min_by_key(|&i| {
            let c = self.edge_class[d.edge[d.dart(v, i)] as usize];
            edge_count.get(&c).copied().unwrap_or(0)
        })?;
        Some((v, i))
    }
}

/// The exact class of an edge: squared length, signed squared cosine of the
/// angle between the normals of its faces, and the sign telling convex
/// (positive) from reflex (negative) edges.
fn edge_key(s: &Solid, ends: [usize; 2], faces: [usize; 2]) -> (Rational, Rational, Sign) {
    let (p, q) = (&s.vertices()[ends[0]], &s.vertices()[ends[1]]);
    let (f0, f1) = (&s.faces()[faces[0]].plane, &s.faces()[faces[1]].plane);
    // faces[0] runs ends[0] → ends[1]
    (
        p.squared_distance(q),
        f0.signed_cos2(f1),
        edge_convexity(f0, f1, p, q),
    )
}

/// The vertices of each component of `a` (see [`Invariants::component`])
/// and four affinely independent ones among them (`None` for a component
/// that does not span space).
pub(super) struct Geometry {
    pub(super) frames: Vec<Option<[usize; 4]>>,
    pub(super) component_vertices: Vec<Vec<usize>>,
}

impl Geometry {
    pub(super) fn new(a: &Solid, ia: &Invariants) -> Geometry {
        let mut component_vertices = vec![Vec::new(); ia.components];
        for (v, &c) in ia.component.iter().enumerate() {
            component_vertices[c as usize].push(v);
        }
        let frames = component_vertices
            .iter()
            .map(|vs| affine_frame(a.vertices(), vs))
            .collect();
        Geometry {
            frames,
            component_vertices,
        }
    }
}

/// Connected components of the graph of vertices and edges.
fn vertex_components(darts: &Darts, nv: usize) -> (Vec<u32>, usize) {
    let mut component = vec![NONE; nv];
    let mut count = 0;
    let mut stack = Vec::new();
    for start in 0..nv {
        if component[start] != NONE {
            continue;
        }
        component[start] = count as u32;
        stack.push(start);
        while let Some(v) = stack.pop() {
            for d in darts.offset[v] as usize..darts.offset[v + 1] as usize {
                let u = darts.neighbour[d] as usize;
                if component[u] == NONE {
                    component[u] = count as u32;
                    stack.push(u);
                }
            }
        }
        count += 1;
    }
    (component, count)
}

/// Four affinely independent points among `vs`, if any.
fn affine_frame(points: &[Point], vs: &[usize]) -> Option<[usize; 4]> {
    let &p0 = vs.first()?;
    let &p1 = vs.iter().find(|&&v| points[v] != points[p0])?;
    let &p2 = vs
        .iter()
        .find(|&&v| !collinear(&points[p0], &points[p1], &points[v]))?;
    let &p3 = vs
        .iter()
        .find(|&&v| orient3d(&points[p0], &points[p1], &points[p2], &points[v]) != Sign::Zero)?;
    Some([p0, p1, p2, p3])
}

/// The darts of `b` with the classes of the anchor dart `(a0, i0)` of `a`.
pub(super) fn candidates<'i>(
    ia: &'i Invariants,
    ib: &'i Invariants,
    a0: usize,
    i0: usize,
) -> impl Iterator<Item = (usize, usize)> + 'i {
    let want_vertex = ia.vertex_class[a0];
    let want_edge = ia.edge_class[ia.darts.edge[ia.darts.dart(a0, i0)] as usize];
    (0..ib.vertex_class.len())
        .filter(move |&b0| ib.vertex_class[b0] == want_vertex)
        .flat_map(move |b0| {
            (0..ib.darts.degree(b0))
                .filter(move |&j0| {
                    ib.edge_class[ib.darts.edge[ib.darts.dart(b0, j0)] as usize] == want_edge
                })
                .map(move |j0| (b0, j0))
        })
}

#[cfg(test)]
mod tests {
    use super::*;
    use steinitz_exact::number::parse_rational;
    use steinitz_solid::primitives::cuboid;

    fn q(s: &str) -> Rational {
        parse_rational(s).unwrap()
    }

    #[test]
    fn box_edges_are_convex_with_right_angles() {
        let b = cuboid([q("0"), q("0"), q("0")], ["1", "2", "3"].map(q)).unwrap();
        let mut lengths = Vec::new();
        for e in b.edges() {
            let (len2, cos2, turn) = edge_key(&b, e.vertices, e.faces);
            assert_eq!(cos2, Rational::ZERO);
            assert_eq!(turn, Sign::Positive);
            lengths.push(len2);
        }
        lengths.sort();
        let want: Vec<Rational> = ["1", "1", "1", "1", "4", "4", "4", "4", "9", "9", "9", "9"]
            .map(q)
            .into();
        assert_eq!(lengths, want);
    }

    #[test]
    fn reflex_edges_are_told_from_convex_ones() {
        let data = steinitz_testkit::require_data!("reflex_edges_are_told_from_convex_ones");
        let raw = steinitz_io::read_mesh(&data.join("openscad/lshape.off")).unwrap();
        let (soup, _) = steinitz_solid::Soup::from_mesh(&raw, None).unwrap();
        let l = steinitz_solid::build_solid(&soup, &Default::default())
            .unwrap()
            .0;
        let turns: Vec<Sign> = l
            .edges()
            .iter()
            .map(|e| edge_key(&l, e.vertices, e.faces).2)
            .collect();
        assert_eq!(turns.iter().filter(|&&t| t == Sign::Negative).count(), 1);
        assert!(turns.iter().all(|&t| t != Sign::Zero));
    }

    #[test]
    fn affine_frames_skip_degenerate_choices() {
        let pts = [
            (0, 0, 0),
            (1, 0, 0),
            (2, 0, 0),
            (0, 1, 0),
            (1, 1, 0),
            (0, 0, 5),
        ]
        .map(|(x, y, z)| Point::from_ints(x, y, z));
        assert_eq!(affine_frame(&pts, &[0, 1, 2, 3, 4, 5]), Some([0, 1, 3, 5]));
        assert_eq!(affine_frame(&pts, &[0, 1, 2, 3, 4]), None);
    }
}
