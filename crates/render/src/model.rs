//! The input data of the pictures: a polyhedral surface ([`RenderMesh`]) and a dual image ([`DualImage`]),
//! plus their validation into checked, ready-to-draw forms.

use crate::error::RenderError;
use steinitz_base::vec3::{newell_normal, normalize};

/// A polyhedral surface to draw: polygons with holes plus the edges to draw.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RenderMesh {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// The faces, each a planar polygon possibly with holes.
    pub faces: Vec<RenderFace>,
    /// The solid's edges as vertex index pairs (NOT triangulation diagonals); these are the lines drawn.
    pub edges: Vec<[usize; 2]>,
}

/// One planar face of a [`RenderMesh`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct RenderFace {
    /// `loops[0]` is the outer boundary, counter-clockwise seen from outside; the rest are holes (clockwise).
    /// Entries are indices into [`RenderMesh::positions`]. For filling, either orientation is accepted
    /// (the triangulation fixes it); the normal alone decides shading and front/back.
    pub loops: Vec<Vec<usize>>,
    /// Outward normal (need not be unit length). A zero normal is replaced by the loop's own normal.
    pub normal: [f64; 3],
    /// Text drawn on the face when [`crate::View::show_face_labels`] is set (e.g. the face number).
    pub label: Option<String>,
    /// Base colour override (sRGB); `None` uses the default colour.
    pub color: Option<[u8; 3]>,
}

/// The dual spherical image (thesis Figure 1): each face plane `a·x = 1` is the point `a`;
/// faces sharing an edge are joined by an arc, drawn as a chord.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct DualImage {
    /// One point per face plane.
    pub points: Vec<[f64; 3]>,
    /// Pairs of point indices joined by an arc.
    pub arcs: Vec<[usize; 2]>,
    /// One label per point (e.g. face numbers), or empty for no labels.
    pub labels: Vec<String>,
}

impl RenderMesh {
    /// Checks the mesh as the render functions do: at least one face and vertex, finite coordinates and
    /// normals, every loop with at least three vertices in range, every edge in range, every face with a
    /// usable plane. The error names the first offending face, loop, vertex or edge.
    pub fn validate(&self) -> Result<(), RenderError> {
        check_mesh(self).map(|_| ())
    }
}

impl DualImage {
    /// Checks the dual image as the render functions do: at least one point, finite coordinates, arcs in
    /// range, labels one per point or none.
    pub fn validate(&self) -> Result<(), RenderError> {
        check_dual(self)
    }
}

/// A validated mesh: every index in range, every coordinate finite, every face with a unit normal.
pub(crate) struct CheckedMesh<'a> {
    /// The mesh as given.
    pub mesh: &'a RenderMesh,
    /// Unit outward normal per face.
    pub normals: Vec<[f64; 3]>,
}

/// Checks a mesh and computes unit normals; the first problem found is returned as an error.
pub(crate) fn check_mesh(mesh: &RenderMesh) -> Result<CheckedMesh<'_>, RenderError> {
    let count = mesh.positions.len();
    if mesh.faces.is_empty() || count == 0 {
        return Err(RenderError::EmptyMesh {
            faces: mesh.faces.len(),
            vertices: count,
        });
    }
    for (vertex, p) in mesh.positions.iter().enumerate() {
        if p.iter().any(|c| !c.is_finite()) {
            return Err(RenderError::BadVertex { vertex, coords: *p });
        }
    }
    let mut normals = Vec::with_capacity(mesh.faces.len());
    for (face, f) in mesh.faces.iter().enumerate() {
        if f.loops.is_empty() {
            return Err(RenderError::FaceWithoutLoops { face });
        }
        for (loop_index, l) in f.loops.iter().enumerate() {
            if l.len() < 3 {
                return Err(RenderError::ShortLoop {
                    face,
                    loop_index,
                    len: l.len(),
                });
            }
            if let Some(&index) = l.iter().find(|&&i| i >= count) {
                return Err(RenderError::FaceIndexOutOfRange {
                    face,
                    loop_index,
                    index,
                    count,
                });
            }
        }
        if f.normal.iter().any(|c| !c.is_finite()) {
            return Err(RenderError::BadNormal {
                face,
                normal: f.normal,
            });
        }
        let loop_normal = newell_normal(f.loops[0].iter().map(|&i| mesh.positions[i]));
        let n = match normalize(f.normal) {
            Some(n) => n,
            None => normalize(loop_normal).ok_or(RenderError::DegenerateFace { face })?,
        };
        normals.push(n);
    }
    for (edge, e) in mesh.edges.iter().enumerate() {
        if let Some(&index) = e.iter().find(|&&i| i >= count) {
            return Err(RenderError::EdgeIndexOutOfRange { edge, index, count });
        }
    }
    Ok(CheckedMesh { mesh, normals })
}

/// Checks a dual image: at least one point, finite coordinates, arcs in range, labels one per point or none.
pub(crate) fn check_dual(dual: &DualImage) -> Result<(), RenderError> {
    let count = dual.points.len();
    if count == 0 {
        return Err(RenderError::EmptyDual);
    }
    for (point, p) in dual.points.iter().enumerate() {
        if p.iter().any(|c| !c.is_finite()) {
            return Err(RenderError::BadDualPoint { point, coords: *p });
        }
    }
    for (arc, a) in dual.arcs.iter().enumerate() {
        if let Some(&index) = a.iter().find(|&&i| i >= count) {
            return Err(RenderError::DualArcOutOfRange { arc, index, count });
        }
    }
    if !dual.labels.is_empty() && dual.labels.len() != count {
        return Err(RenderError::DualLabelCount {
            labels: dual.labels.len(),
            points: count,
        });
    }
    Ok(())
}
