//! Rebuilding a solid from its SDR alone — face planes and face graph,
//! without vertex colours — where the face graph determines the solid.
//!
//! When no two faces share more than one edge and the face graph is
//! polyhedral (planar and 3-connected), its plane embedding is unique up to
//! mirror image (Whitney), and the faces of that embedding are the solid's
//! vertices: the faces around a vertex are the nodes around one face of the
//! embedding. Each vertex is then the common point of its faces' planes, and
//! of the two mirror images exactly one gives every face boundary
//! counter-clockwise seen from outside, which is checked exactly. This covers
//! every convex polyhedron and the non-convex solids whose face graph is
//! polyhedral. Face graphs with parallel arcs or separation pairs need the
//! decomposition of thesis ch. 3 (not implemented here); they are refused
//! with the reason.

use crate::asdr::{Asdr, AsdrArc, AsdrVertex};
use crate::fcg::Sdr;
use crate::frame::DualError;
use steinitz_graph::embedding::{dart, Embedding};
use steinitz_graph::planarity::planar_embedding;
use steinitz_graph::spqr::is_triconnected;
use steinitz_solid::Solid;

impl Sdr {
    /// The solid this SDR describes, rebuilt exactly from the face planes and
    /// the face graph, when the face graph determines it (see the module
    /// documentation). Vertices are numbered like the faces of the face
    /// graph's embedding, so the result equals the original solid up to
    /// vertex numbering (compare with [`crate::canonical::canonical_form`]).
    pub fn rebuild(&self) -> Result<Solid, DualError> {
        let embedding = self.face_graph_embedding()?;
        let mut asdr = Asdr {
            origin: self.origin.clone(),
            fcg: self.fcg.clone(),
            vertices: Vec::new(),
            arcs: Vec::new(),
        };
        let mut try_colours = |e: &Embedding| {
            (asdr.vertices, asdr.arcs) = self.colours_of(e);
            asdr.rebuild().and_then(|solid| {
                solid.check_geometry()?;
                Ok(solid)
            })
        };
        try_colours(&embedding).or_else(|first| try_colours(&embedding.mirror()).map_err(|_| first))
    }

    /// The plane embedding of the face graph, when it is unique up to mirror
    /// image: no two faces share two edges and the graph is polyhedral.
    fn face_graph_embedding(&self) -> Result<Embedding, DualError> {
        if let Some(a) = self.fcg.arcs.iter().find(|a| a.edges != 1) {
            return Err(DualError::NotDetermined(format!(
                "faces {} and {} share {} edges, so the face graph alone does not fix the vertices",
                a.faces[0], a.faces[1], a.edges
            )));
        }
        // simple now: FCG arcs are distinct pairs of distinct faces
        let graph = self.fcg.to_graph();
        let not_unique = || {
            DualError::NotDetermined(
                "the face graph is not planar and 3-connected, so its embedding — the vertices — is not unique"
                    .into(),
            )
        };
        let embedding = planar_embedding(&graph).ok_or_else(not_unique)?;
        if !is_triconnected(&graph) {
            return Err(not_unique());
        }
        Ok(embedding)
    }

    /// The vertex colours of the ASDR whose vertices are the faces of
    /// `embedding` (an embedding of [`crate::Fcg::to_graph`], one arc per FCG
    /// arc), taken as the face cycles counter-clockwise from outside, and the
    /// coloured arcs that go with them.
    fn colours_of(&self, embedding: &Embedding) -> (Vec<AsdrVertex>, Vec<AsdrArc>) {
        let cycles = embedding.faces();
        // the vertex (embedding face) each dart runs along
        let mut vertex_of = vec![0; embedding.dart_count()];
        for (v, darts) in cycles.iter().enumerate() {
            for &d in darts {
                vertex_of[d] = v;
            }
        }
        let vertices = cycles
            .iter()
            .map(|darts| AsdrVertex {
                cycle: darts.iter().map(|&d| embedding.tail(d)).collect(),
            })
            .collect();
        // Faces a < b meet at the edge from vertex x (where b is followed by
        // a in the cycle) to vertex y (where a is followed by b): around a
        // vertex counter-clockwise from outside, a face runs into the vertex
        // along the edge it shares with the next face.
        let arcs = self
            .fcg
            .arcs
            .iter()
            .enumerate()
            .map(|(i, arc)| {
                let forward = dart(i, 0); // leaves faces[0], the smaller
                AsdrArc {
                    faces: arc.faces,
                    edges: vec![[vertex_of[forward ^ 1], vertex_of[forward]]],
                }
            })
            .collect();
        (vertices, arcs)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::canonical::canonical_form;
    use steinitz_exact::Rational;
    use steinitz_solid::primitives;

    #[test]
    fn cube_and_tetrahedron_come_back_from_their_sdr() {
        let r = |x: i64| Rational::from(x);
        for solid in [
            primitives::cuboid([r(0), r(0), r(0)], [r(2), r(3), r(5)]),
            primitives::tetrahedron(r(1)),
        ] {
            let solid = solid.expect("primitive");
            let sdr = Sdr::of_solid(&solid, None).expect("sdr");
            let back = sdr.rebuild().expect("rebuilt");
            assert_eq!(canonical_form(&back), canonical_form(&solid));
        }
    }
}
