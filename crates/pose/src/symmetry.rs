//! The rotations about the vertical axis of a pose that map the solid onto
//! itself, found and verified exactly.
//!
//! The axis passes through the centroid along the resting face's normal. A
//! rotation about it that maps the solid onto itself fixes the average of
//! the vertices too, so that average must lie on the axis (exact test), and
//! it maps the vertex `a` farthest from the axis onto some vertex `b` at the
//! same height and the same distance from the axis, and is fixed by that:
//! the rotation taking `a` to `b` ([`rotation_about_axis`], rational
//! whenever the coordinates are). A floating-point screen with a named
//! tolerance drops candidates that plainly fail (see `FloatFilter`); each
//! remaining candidate is kept when it maps every vertex onto a vertex and
//! every face onto a face (same plane, same loops), exactly. With rational coordinates only
//! rotations with rational matrices can be found; a solid whose file
//! coordinates are rounded (a pentagonal prism, most of the polymake solids)
//! has no exact symmetry of order 5, and order 1 is then the exact answer
//! for its coordinates.

use std::collections::{HashMap, HashSet};
use steinitz_base::vec3;
use steinitz_exact::construct::average;
use steinitz_exact::construct::rotation::rotation_about_axis;
use steinitz_exact::number::to_f64;
use steinitz_exact::predicates::collinear;
use steinitz_exact::{AffineMap, Int, Plane, Point, Rational};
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
        // A symmetry also fixes the average of the vertices, so that lies on
        // the axis, and the rotations about the same line can be built about
        // it: its coordinates are far smaller than the centroid's.
        let refs: Vec<&Point> = verts.iter().collect();
        let Some(centre) = average(&refs) else {
            return 1;
        };
        let along = centroid.translated(&axis.clone().map(Rational::from));
        if !collinear(centroid, &centre, &along) {
            return 1;
        }
        let filter = FloatFilter::new(verts, &centre, axis);
        // the reference vertex: the one farthest from the axis
        let Some(a) = (0..verts.len())
            .max_by(|&i, &j| filter.radius[i].total_cmp(&filter.radius[j]))
            .filter(|&i| rotation_about_axis(&centre, axis, &verts[i], &verts[i]).is_some())
        else {
            return 1;
        };
        let mut order = 1;
        for b in 0..verts.len() {
            if b == a || !filter.may_map(a, b) {
                continue;
            }
            if let Some(m) = rotation_about_axis(&centre, axis, &verts[a], &verts[b]) {
                if self.maps_onto_itself(solid, &m) {
                    order += 1;
                }
            }
        }
        order
    }
}

/// A floating-point screen of the candidate rotations: it rejects a
/// rotation only when some vertex's image is farther than [`FloatFilter::TOLERANCE`]
/// times the solid's size from every vertex, far beyond the rounding of the
/// few operations it takes (about `1e-15` of the size), so it never rejects
/// a rotation that maps the solid onto itself; what it keeps is decided
/// exactly.
struct FloatFilter {
    /// Vertex coordinates relative to the centre.
    rel: Vec<[f64; 3]>,
    /// Height of each vertex along the unit axis.
    height: Vec<f64>,
    /// Distance of each vertex from the axis.
    radius: Vec<f64>,
    /// The unit axis.
    unit: [f64; 3],
    /// The tolerance in model units.
    tol: f64,
}

impl FloatFilter {
    /// Relative to the largest distance of a vertex from the centre.
    const TOLERANCE: f64 = 1e-9;

    fn new(verts: &[Point], centre: &Point, axis: &[Int; 3]) -> FloatFilter {
        let c = centre.to_f64();
        let unit = vec3::unit(axis.clone().map(|x| to_f64(&x)));
        let rel: Vec<[f64; 3]> = verts.iter().map(|p| vec3::sub(p.to_f64(), c)).collect();
        let height: Vec<f64> = rel.iter().map(|r| vec3::dot(*r, unit)).collect();
        let radius: Vec<f64> = rel
            .iter()
            .zip(&height)
            .map(|(r, h)| vec3::norm(vec3::sub(*r, vec3::scale(unit, *h))))
            .collect();
        let size = rel.iter().map(|r| vec3::norm(*r)).fold(0.0, f64::max);
        FloatFilter {
            rel,
            height,
            radius,
            unit,
            tol: Self::TOLERANCE * size,
        }
    }

    /// Whether the rotation taking vertex `a` to vertex `b` may map every
    /// vertex onto a vertex.
    fn may_map(&self, a: usize, b: usize) -> bool {
        if (self.height[a] - self.height[b]).abs() > self.tol
            || (self.radius[a] - self.radius[b]).abs() > self.tol
        {
            return false;
        }
        let flat = |i: usize| vec3::sub(self.rel[i], vec3::scale(self.unit, self.height[i]));
        let (wa, wb) = (flat(a), flat(b));
        let r2 = vec3::dot(wa, wa);
        let cos = vec3::dot(wa, wb) / r2;
        let sin = vec3::dot(vec3::cross(wa, wb), self.unit) / r2;
        self.rel.iter().all(|&p| {
            // Rodrigues: p cos + (u × p) sin + u (u·p)(1 − cos)
            let up = vec3::dot(self.unit, p);
            let image = vec3::add(
                vec3::add(
                    vec3::scale(p, cos),
                    vec3::scale(vec3::cross(self.unit, p), sin),
                ),
                vec3::scale(self.unit, up * (1.0 - cos)),
            );
            self.rel
                .iter()
                .any(|&q| vec3::norm(vec3::sub(image, q)) <= self.tol)
        })
    }
}
