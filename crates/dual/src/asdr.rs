//! The augmented SDR and the exact reconstruction of a solid from it.

use crate::fcg::{Fcg, FcgNode};
use crate::frame::DualError;
use steinitz_exact::{intersect_planes, side, Rational, Side};
use steinitz_solid::{assemble_face, Face, Solid};

/// A vertex of the ASDR: a colour with its cycle of faces.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AsdrVertex {
    /// The faces around the vertex, counter-clockwise seen from outside.
    pub cycle: Vec<usize>,
}

/// An arc of the ASDR: two adjacent faces and the edges they share.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AsdrArc {
    /// The two faces, smaller index first.
    pub faces: [usize; 2],
    /// Each shared edge as the colours of its two vertices `[u, v]`, ordered
    /// so that `faces[0]` runs along it from `u` to `v` (and `faces[1]` from
    /// `v` to `u`).
    pub edges: Vec<[usize; 2]>,
}

/// The augmented spherical dual representation.
///
/// Invariant: vertex colours are `0..vertices.len()`, face nodes are
/// `0..fcg.nodes.len()`, and the arcs of `fcg` and of `arcs` are the same
/// pairs in the same order (with `fcg.arcs[i].edges == arcs[i].edges.len()`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Asdr {
    /// The frame's origin in the solid's coordinates.
    pub origin: [Rational; 3],
    /// The FCG with dual points.
    pub fcg: Fcg,
    /// The vertices as colours.
    pub vertices: Vec<AsdrVertex>,
    /// The coloured arcs.
    pub arcs: Vec<AsdrArc>,
}

impl Asdr {
    /// The ASDR of `solid` with the given origin (or [`crate::choose_origin`]'s).
    pub fn of_solid(solid: &Solid, origin: Option<[Rational; 3]>) -> Result<Asdr, DualError> {
        let origin = origin.unwrap_or_else(|| crate::frame::choose_origin(solid));
        let fcg = Fcg::of_solid(solid, &origin)?;
        let vertices = (0..solid.vertices().len())
            .map(|v| AsdrVertex {
                cycle: solid.face_cycle(v).to_vec(),
            })
            .collect();
        // edges grouped by sorted face pair, each group in edge order (a
        // stable sort on the pair, as a sorted map of lists would give)
        let mut oriented: Vec<([usize; 2], [usize; 2])> = solid
            .edges()
            .iter()
            .map(|e| {
                let [f, g] = e.faces;
                let [u, v] = e.vertices;
                if f < g {
                    ([f, g], [u, v])
                } else {
                    ([g, f], [v, u])
                }
            })
            .collect();
        oriented.sort_by_key(|&(pair, _)| pair);
        let mut arcs: Vec<AsdrArc> = Vec::with_capacity(fcg.arcs.len());
        for (faces, edge) in oriented {
            match arcs.last_mut() {
                Some(last) if last.faces == faces => last.edges.push(edge),
                _ => arcs.push(AsdrArc {
                    faces,
                    edges: vec![edge],
                }),
            }
        }
        Ok(Asdr {
            origin,
            fcg,
            vertices,
            arcs,
        })
    }

    /// Checks the invariants that do not need geometry.
    pub fn check(&self) -> Result<(), DualError> {
        let nf = self.fcg.nodes.len();
        let nv = self.vertices.len();
        if self.fcg.arcs.len() != self.arcs.len() {
            return Err(DualError::Inconsistent(format!(
                "{} FCG arcs but {} coloured arcs",
                self.fcg.arcs.len(),
                self.arcs.len()
            )));
        }
        for (i, (a, c)) in self.fcg.arcs.iter().zip(&self.arcs).enumerate() {
            if a.faces != c.faces || a.edges != c.edges.len() {
                return Err(DualError::Inconsistent(format!(
                    "arc {i}: FCG and colours disagree"
                )));
            }
            if c.faces.iter().any(|&f| f >= nf) || c.faces[0] == c.faces[1] {
                return Err(DualError::Inconsistent(format!(
                    "arc {i} names faces {:?}",
                    c.faces
                )));
            }
            if let Some(e) = c
                .edges
                .iter()
                .find(|e| e[0] >= nv || e[1] >= nv || e[0] == e[1])
            {
                return Err(DualError::Inconsistent(format!("arc {i} has edge {e:?}")));
            }
        }
        for (v, vx) in self.vertices.iter().enumerate() {
            if vx.cycle.len() < 3 || vx.cycle.iter().any(|&f| f >= nf) {
                return Err(DualError::Inconsistent(format!(
                    "vertex {v} has face cycle {:?}",
                    vx.cycle
                )));
            }
        }
        Ok(())
    }

    /// The solid this ASDR describes, rebuilt exactly: each vertex is the
    /// common point of three of its faces' planes (and is checked to lie on
    /// all of them), each face's loops are traced from its coloured edges.
    /// Vertex `i` of the result is colour `i`; face `j` is node `j`.
    pub fn rebuild(&self) -> Result<Solid, DualError> {
        self.check()?;
        let planes: Vec<&steinitz_exact::Plane> =
            self.fcg.nodes.iter().map(|n: &FcgNode| &n.plane).collect();
        let mut vertices = Vec::with_capacity(self.vertices.len());
        for (v, vx) in self.vertices.iter().enumerate() {
            let c = &vx.cycle;
            let mut found = None;
            'search: for i in 0..c.len() {
                for j in i + 1..c.len() {
                    for k in j + 1..c.len() {
                        if let Some(p) = intersect_planes(planes[c[i]], planes[c[j]], planes[c[k]])
                        {
                            found = Some((p, [i, j, k]));
                            break 'search;
                        }
                    }
                }
            }
            let (p, used) = found.ok_or_else(|| {
                DualError::Inconsistent(format!(
                    "vertex {v}: the planes of its faces do not meet in one point"
                ))
            })?;
            // the three planes it was constructed from pass through it exactly
            let unchecked = |t: usize| !used.contains(&t);
            if let Some(&f) = c
                .iter()
                .enumerate()
                .filter(|&(t, _)| unchecked(t))
                .map(|(_, f)| f)
                .find(|&&f| side(planes[f], &p) != Side::On)
            {
                return Err(DualError::Inconsistent(format!(
                    "vertex {v}: face {f} of its cycle does not pass through the point where the others meet"
                )));
            }
            vertices.push(p);
        }
        // each face's directed edges, in arc order, as one flat array with
        // offsets (no per-face allocation)
        let nf = planes.len();
        let mut start = vec![0usize; nf + 1];
        for a in &self.arcs {
            start[a.faces[0] + 1] += a.edges.len();
            start[a.faces[1] + 1] += a.edges.len();
        }
        for f in 0..nf {
            start[f + 1] += start[f];
        }
        let mut fill = start.clone();
        let mut flat = vec![(0usize, 0usize); start[nf]];
        for a in &self.arcs {
            for &[u, v] in &a.edges {
                flat[fill[a.faces[0]]] = (u, v);
                fill[a.faces[0]] += 1;
                flat[fill[a.faces[1]]] = (v, u);
                fill[a.faces[1]] += 1;
            }
        }
        drop(fill);
        let mut faces = Vec::with_capacity(nf);
        for (f, plane) in planes.into_iter().enumerate() {
            let edges = &flat[start[f]..start[f + 1]];
            if edges.is_empty() {
                return Err(DualError::Inconsistent(format!("face {f} has no edges")));
            }
            let face = assemble_face(f, plane.clone(), edges, &vertices)?;
            // back from frame coordinates to the solid's
            faces.push(Face {
                plane: face.plane.translated(&self.origin),
                loops: face.loops,
            });
        }
        drop((flat, start));
        for p in &mut vertices {
            *p = p.translated(&self.origin);
        }
        let solid = Solid::from_faces(vertices, faces)?;
        for (v, vx) in self.vertices.iter().enumerate() {
            if !same_cycle(solid.face_cycle(v), &vx.cycle) {
                return Err(DualError::Inconsistent(format!(
                    "vertex {v}: rebuilt face cycle {:?} differs from the recorded {:?}",
                    solid.face_cycle(v),
                    vx.cycle
                )));
            }
        }
        Ok(solid)
    }
}

/// True when two cyclic sequences are equal up to rotation.
pub fn same_cycle(a: &[usize], b: &[usize]) -> bool {
    if a.len() != b.len() {
        return false;
    }
    if a.is_empty() {
        return true;
    }
    (0..b.len()).any(|s| (0..a.len()).all(|i| a[i] == b[(s + i) % b.len()]))
}

/// True when two solids are identical: the same vertices in the same order,
/// the same faces in the same order (planes equal, loops equal up to where
/// they start, holes in any order).
pub fn identical(a: &Solid, b: &Solid) -> bool {
    if a.vertices() != b.vertices() || a.faces().len() != b.faces().len() {
        return false;
    }
    a.faces().iter().zip(b.faces()).all(|(f, g)| {
        f.plane == g.plane
            && f.loops.len() == g.loops.len()
            && same_cycle(&f.loops[0], &g.loops[0])
            && f.loops[1..]
                .iter()
                .all(|h| g.loops[1..].iter().any(|k| same_cycle(h, k)))
    })
}
