//! The augmented SDR and the exact reconstruction of a solid from it.

use crate::fcg::{sorted_by_face_pair, Fcg, FcgArc, FcgNode};
use crate::frame::DualError;
use rayon::prelude::*;
use steinitz_base::parallel::{map_in_order, PAR_MIN};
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
        let nodes = Fcg::nodes_of(solid, &origin)?;
        let cycle = |v: usize| AsdrVertex {
            cycle: solid.face_cycle(v).to_vec(),
        };
        let nv = solid.vertices().len();
        let vertices = if nv < PAR_MIN {
            (0..nv).map(cycle).collect()
        } else {
            (0..nv).into_par_iter().map(cycle).collect()
        };
        // edges grouped by sorted face pair, each group in edge order (a
        // stable sort on the pair, as a sorted map of lists would give);
        // the FCG's arcs are the same groups, counted
        let oriented = sorted_by_face_pair(
            solid.faces().len(),
            solid.edges().iter().map(|e| {
                let [f, g] = e.faces;
                let [u, v] = e.vertices;
                if f < g {
                    ([f, g], [u, v])
                } else {
                    ([g, f], [v, u])
                }
            }),
        );
        let mut arcs: Vec<AsdrArc> = Vec::with_capacity(solid.edges().len());
        for (faces, edge) in oriented {
            match arcs.last_mut() {
                Some(last) if last.faces == faces => last.edges.push(edge),
                _ => arcs.push(AsdrArc {
                    faces,
                    edges: vec![edge],
                }),
            }
        }
        let fcg = Fcg {
            nodes,
            arcs: arcs
                .iter()
                .map(|a| FcgArc {
                    faces: a.faces,
                    edges: a.edges.len(),
                })
                .collect(),
        };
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
        let mut vertices = map_in_order(self.vertices.len(), |v| {
            let c = &self.vertices[v].cycle;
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
            Ok(p)
        })?;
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
        let faces = map_in_order(nf, |f| {
            let edges = &flat[start[f]..start[f + 1]];
            if edges.is_empty() {
                return Err(DualError::Inconsistent(format!("face {f} has no edges")));
            }
            // back from frame coordinates to the solid's
            if let Some(lp) = single_loop(edges) {
                return Ok(Face {
                    plane: planes[f].translated(&self.origin),
                    loops: vec![lp],
                });
            }
            let face = assemble_face(f, planes[f].clone(), edges, &vertices)?;
            Ok(Face {
                plane: face.plane.translated(&self.origin),
                loops: face.loops,
            })
        })?;
        drop((flat, start));
        let translate = |p: &mut steinitz_exact::Point| *p = p.translated(&self.origin);
        // (a translation by zero changes nothing)
        let moved = self.origin.iter().any(|r| r != &Rational::ZERO);
        if moved && vertices.len() < PAR_MIN {
            vertices.iter_mut().for_each(translate);
        } else if moved {
            vertices.par_iter_mut().for_each(translate);
        }
        let solid = Solid::from_faces(vertices, faces)?;
        let differs = |v: usize| !same_cycle(solid.face_cycle(v), &self.vertices[v].cycle);
        let nv = self.vertices.len();
        let first_different = if nv < PAR_MIN {
            (0..nv).find(|&v| differs(v))
        } else {
            (0..nv).into_par_iter().find_first(|&v| differs(v))
        };
        if let Some(v) = first_different {
            return Err(DualError::Inconsistent(format!(
                "vertex {v}: rebuilt face cycle {:?} differs from the recorded {:?}",
                solid.face_cycle(v),
                self.vertices[v].cycle
            )));
        }
        Ok(solid)
    }
}

/// The boundary of a small face whose directed edges form one closed loop
/// with no choice on the way (each edge's end starts exactly one edge), as
/// [`assemble_face`] would trace it: from the start of the first edge.
/// `None` for large faces, several loops, or where the boundary touches
/// itself or stops: those are left to [`assemble_face`].
fn single_loop(edges: &[(usize, usize)]) -> Option<Vec<usize>> {
    const SMALL: usize = 16;
    if edges.len() > SMALL {
        return None;
    }
    let mut lp = Vec::with_capacity(edges.len());
    let mut h = 0;
    loop {
        let (u, v) = edges[h];
        lp.push(u);
        let mut next = None;
        for (i, e) in edges.iter().enumerate() {
            if e.0 == v {
                if next.is_some() {
                    return None;
                }
                next = Some(i);
            }
        }
        match next? {
            0 => break,
            // a walk that has not come back after every edge never will
            _ if lp.len() >= edges.len() => return None,
            n => h = n,
        }
    }
    // back at the first edge after distinct edges: all used once?
    (lp.len() == edges.len()).then_some(lp)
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

#[cfg(test)]
mod tests {
    use super::*;
    #[test]
    fn large_asdrs_do_not_depend_on_the_thread_count() {
        let solid = steinitz_solid::primitives::octahedral_sphere_solid(34);
        assert!(solid.vertices().len() >= PAR_MIN && solid.faces().len() >= PAR_MIN);
        let asdrs: Vec<Asdr> = [1, 3]
            .iter()
            .map(|&t| {
                steinitz_base::parallel::with_threads(t, || Asdr::of_solid(&solid, None).unwrap())
            })
            .collect();
        assert_eq!(asdrs[0], asdrs[1]);
        // the ASDR's FCG arcs come from its own grouping of the edges
        assert_eq!(
            asdrs[0].fcg,
            Fcg::of_solid(&solid, &asdrs[0].origin).unwrap()
        );
        asdrs[0].check().unwrap();
        let rebuilt: Vec<Solid> = [1, 3]
            .iter()
            .map(|&t| steinitz_base::parallel::with_threads(t, || asdrs[0].rebuild().unwrap()))
            .collect();
        for r in &rebuilt {
            assert!(identical(r, &solid));
            assert_eq!(r.edges(), solid.edges());
        }
    }

    #[test]
    fn large_rebuilds_report_the_first_bad_vertex() {
        let solid = steinitz_solid::primitives::octahedral_sphere_solid(34);
        let mut asdr = Asdr::of_solid(&solid, None).unwrap();
        // face 5000 gets the plane of a face far away: its vertices no
        // longer lie on all their faces
        let f = 5000;
        asdr.fcg.nodes[f] = asdr.fcg.nodes[20].clone();
        let first = (0..asdr.vertices.len())
            .find(|&v| asdr.vertices[v].cycle.contains(&f))
            .unwrap();
        for threads in [1, 2, 4] {
            let e = steinitz_base::parallel::with_threads(threads, || asdr.rebuild())
                .unwrap_err()
                .to_string();
            assert!(
                e.contains(&format!("vertex {first}:")),
                "{threads} threads: {e}"
            );
        }
    }
}
