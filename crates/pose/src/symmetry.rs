//! The rotations about the vertical axis of a pose that map the solid onto
//! itself, found and verified exactly.
//!
//! The axis passes through the centroid along the resting face's normal. A
//! rotation about it that maps the solid onto itself maps a chosen vertex
//! `a` off the axis onto some vertex `b` at the same height and the same
//! distance from the axis, and is fixed by that: the rotation taking `a` to
//! `b` ([`rotation_about_axis`], rational whenever the coordinates are). Each
//! candidate is kept when it maps every vertex onto a vertex and every face
//! onto a face (same plane, same loops). With rational coordinates only
//! rotations with rational matrices can be found; a solid whose file
//! coordinates are rounded (a pentagonal prism, most of the polymake solids)
//! has no exact symmetry of order 5, and order 1 is then the exact answer
//! for its coordinates.

use std::collections::{HashMap, HashSet};
use steinitz_exact::construct::rotation::rotation_about_axis;
use steinitz_exact::{AffineMap, Int, Plane, Point};
use steinitz_solid::{Face, Solid};

/// A face as a set-comparable key: its plane and its loops over vertex ids,
/// each loop started at its smallest id, the holes sorted.
type FaceKey = (Plane, Vec<Vec<usize>>);

fn key(plane: Plane, loops: Vec<Vec<usize>>) -> FaceKey {
    let mut loops: Vec<Vec<usize>> = loops
        .into_iter()
        .map(|mut l| {
            let start = (0..l.len()).min_by_key(|&i| l[i]).unwrap_or(0);
            l.rotate_left(start);
            l
        })
        .collect();
    if loops.len() > 2 {
        loops[1..].sort();
    }
    (plane, loops)
}

/// The solid's faces as keys, and its vertices by position.
pub struct SymmetryIndex {
    faces: HashSet<FaceKey>,
    vertices: HashMap<Point, usize>,
}

impl SymmetryIndex {
    /// Indexes `solid` for [`SymmetryIndex::order`].
    pub fn new(solid: &Solid) -> SymmetryIndex {
        let faces = solid
            .faces()
            .iter()
            .map(|f| key(f.plane.clone(), f.loops.clone()))
            .collect();
        let vertices = solid
            .vertices()
            .iter()
            .enumerate()
            .map(|(i, p)| (p.clone(), i))
            .collect();
        SymmetryIndex { faces, vertices }
    }

    /// Whether `m` maps `solid` onto itself.
    fn maps_onto_itself(&self, solid: &Solid, m: &AffineMap) -> bool {
        let mut image = Vec::with_capacity(solid.vertices().len());
        for p in solid.vertices() {
            match self.vertices.get(&m.apply(p)) {
                Some(&i) => image.push(i),
                None => return false,
            }
        }
        solid.faces().iter().all(|f: &Face| {
            let Some(plane) = m.apply_plane(&f.plane) else {
                return false;
            };
            let loops = f
                .loops
                .iter()
                .map(|l| l.iter().map(|&v| image[v]).collect())
                .collect();
            self.faces.contains(&key(plane, loops))
        })
    }

    /// The order of the group of rotations about the line through
    /// `centroid` with direction `axis` that map `solid` onto itself (1 when
    /// only the identity does).
    pub fn order(&self, solid: &Solid, centroid: &Point, axis: &[Int; 3]) -> u32 {
        let verts = solid.vertices();
        let Some(a) = verts
            .iter()
            .find(|p| rotation_about_axis(centroid, axis, p, p).is_some())
        else {
            return 1;
        };
        let mut order = 0;
        for b in verts {
            if let Some(m) = rotation_about_axis(centroid, axis, a, b) {
                if b == a || self.maps_onto_itself(solid, &m) {
                    order += 1;
                }
            }
        }
        order.max(1)
    }
}
