//! The exact convex hull of a point set in space.
//!
//! Incremental with conflict lists (each point outside the current hull is
//! listed with one face it sees): a point is added by removing the faces
//! that see it strictly — a disk bounded by the horizon — and coning the
//! horizon to it. "Sees strictly" is the exact sign of the face plane at the
//! point, so points on a face plane (coplanar or collinear subsets, points
//! on edges) are never added and no zero-area triangle arises. The
//! triangles then go through [`build_solid`], which merges the coplanar ones
//! into the hull's faces.
//!
//! A point left without a conflict face when its face is removed is inside
//! the new hull: the segment from just above the removed face to the point
//! stays above that face's plane, so it never enters the old hull and can
//! leave the new one only through a new face.

use crate::build::{build_solid, BuildOptions};
use crate::error::SolidError;
use crate::solid::Solid;
use crate::soup::Soup;
use std::collections::HashMap;
use steinitz_exact::construct::plane_through;
use steinitz_exact::predicates::{collinear, orient3d, side_sign, Sign};
use steinitz_exact::{Plane, Point};

/// Why a point set has no convex hull solid.
#[derive(Debug, thiserror::Error)]
pub enum HullError {
    /// No points were given.
    #[error("the convex hull of no points is empty")]
    Empty,
    /// The points span less than space: `dimension` 0 (one point), 1 (a
    /// segment) or 2 (a polygon), so the hull has no volume.
    #[error("the points span only {} dimension{}, so their convex hull has no volume", dimension, if *dimension == 1 { "" } else { "s" })]
    Flat {
        /// The dimension of the affine hull of the points.
        dimension: usize,
    },
    /// The hull's triangles did not build a valid solid (a defect here).
    #[error("the convex hull did not build a valid solid")]
    Build(#[source] SolidError),
}

/// The convex hull of `points`, exactly: a convex solid whose vertices are
/// the extreme points among `points` and whose faces are its maximal planar
/// facets (coplanar triangles merged).
///
/// # Errors
/// [`HullError::Empty`] or [`HullError::Flat`] when the hull has no volume.
pub fn convex_hull(points: &[Point]) -> Result<Solid, HullError> {
    let points = distinct(points);
    if points.is_empty() {
        return Err(HullError::Empty);
    }
    let start = initial_simplex(&points)?;
    let mut hull = Incremental::new(&points, start);
    hull.run();
    let triangles = hull.triangles();
    // only the points some face uses, numbered in first-use order
    let mut used: HashMap<u32, usize> = HashMap::new();
    let mut kept = Vec::new();
    let faces = triangles
        .iter()
        .map(|t| {
            t.iter()
                .map(|&v| {
                    *used.entry(v).or_insert_with(|| {
                        kept.push(points[v as usize].clone());
                        kept.len() - 1
                    })
                })
                .collect()
        })
        .collect();
    let (solid, _) =
        build_solid(&Soup::new(kept, faces), &BuildOptions::default()).map_err(HullError::Build)?;
    Ok(solid)
}

/// The distinct points, in first-occurrence order.
fn distinct(points: &[Point]) -> Vec<Point> {
    let mut seen = std::collections::HashSet::with_capacity(points.len());
    points.iter().filter(|p| seen.insert(*p)).cloned().collect()
}

/// Four affinely independent points, as indices, the first four found in
/// order; or the dimension the points span.
fn initial_simplex(points: &[Point]) -> Result<[u32; 4], HullError> {
    let a = 0usize;
    let Some(b) = (1..points.len()).next() else {
        return Err(HullError::Flat { dimension: 0 });
    };
    let Some(c) = (b + 1..points.len()).find(|&c| !collinear(&points[a], &points[b], &points[c]))
    else {
        return Err(HullError::Flat { dimension: 1 });
    };
    let Some(d) = (c + 1..points.len())
        .find(|&d| orient3d(&points[a], &points[b], &points[c], &points[d]) != Sign::Zero)
    else {
        return Err(HullError::Flat { dimension: 2 });
    };
    Ok([a, b, c, d].map(|i| i as u32))
}

const NONE: u32 = u32::MAX;

/// A triangle of the current hull, counter-clockwise from outside.
struct Tri {
    v: [u32; 3],
    /// The triangle across edge `v[i] → v[i + 1]`.
    across: [u32; 3],
    plane: Plane,
    /// Points outside the hull that see this triangle first.
    conflicts: Vec<u32>,
    alive: bool,
}

struct Incremental<'a> {
    points: &'a [Point],
    tris: Vec<Tri>,
}

impl<'a> Incremental<'a> {
    /// The tetrahedron on `s`, every other point listed with a face it
    /// sees.
    fn new(points: &'a [Point], s: [u32; 4]) -> Incremental<'a> {
        let p = |i: u32| &points[i as usize];
        // orient the base (s0, s1, s2) so that s3 lies below it
        let [a, mut b, mut c, d] = s;
        if orient3d(p(a), p(b), p(c), p(d)) == Sign::Positive {
            std::mem::swap(&mut b, &mut c);
        }
        // faces: base (a b c), and the three sides, all outward
        let faces = [[a, b, c], [b, a, d], [c, b, d], [a, c, d]];
        let mut h = Incremental {
            points,
            tris: Vec::new(),
        };
        for f in faces {
            h.push(f);
        }
        h.link_all();
        let simplex: std::collections::HashSet<u32> = s.into_iter().collect();
        for q in 0..points.len() as u32 {
            if !simplex.contains(&q) {
                if let Some(t) = (0..4).find(|&t| h.sees(t, q)) {
                    h.tris[t].conflicts.push(q);
                }
            }
        }
        h
    }

    fn push(&mut self, v: [u32; 3]) -> usize {
        let p = |i: u32| &self.points[i as usize];
        // never collinear: a new triangle's apex lies strictly above a plane
        // through its base edge
        let plane = plane_through(p(v[0]), p(v[1]), p(v[2])).expect("hull triangle spans a plane");
        self.tris.push(Tri {
            v,
            across: [NONE; 3],
            plane,
            conflicts: Vec::new(),
            alive: true,
        });
        self.tris.len() - 1
    }

    /// Links the initial tetrahedron's triangles across their edges.
    fn link_all(&mut self) {
        let mut by_edge = HashMap::new();
        for (t, tri) in self.tris.iter().enumerate() {
            for i in 0..3 {
                by_edge.insert((tri.v[i], tri.v[(i + 1) % 3]), t as u32);
            }
        }
        for t in 0..self.tris.len() {
            for i in 0..3 {
                let (a, b) = (self.tris[t].v[i], self.tris[t].v[(i + 1) % 3]);
                self.tris[t].across[i] = by_edge[&(b, a)];
            }
        }
    }

    fn sees(&self, t: usize, q: u32) -> bool {
        side_sign(&self.tris[t].plane, &self.points[q as usize]) == Sign::Positive
    }

    fn run(&mut self) {
        let mut pending: Vec<usize> = (0..self.tris.len()).collect();
        while let Some(t) = pending.pop() {
            if !self.tris[t].alive || self.tris[t].conflicts.is_empty() {
                continue;
            }
            let apex = self.farthest_conflict(t);
            pending.extend(self.add(t, apex));
        }
    }

    /// The conflict point of `t` farthest from its plane in floating point
    /// (only a choice of order: any conflict point gives the same hull).
    fn farthest_conflict(&self, t: usize) -> u32 {
        let plane = self.tris[t].plane.approx();
        let height = |q: u32| {
            let h = self.points[q as usize].homogeneous_approx();
            (plane[0] * h[0] + plane[1] * h[1] + plane[2] * h[2]) / h[3]
        };
        let mut best = self.tris[t].conflicts[0];
        let mut best_h = height(best);
        for &q in &self.tris[t].conflicts[1..] {
            let hq = height(q);
            if hq > best_h {
                best = q;
                best_h = hq;
            }
        }
        best
    }

    /// Adds `apex`, which sees triangle `seen`; returns the new triangles.
    fn add(&mut self, seen: usize, apex: u32) -> Vec<usize> {
        // the visible disk, by search from `seen`, and its horizon: edges of
        // visible triangles whose neighbour does not see the apex
        let mut visible = vec![seen];
        self.tris[seen].alive = false;
        let mut horizon = Vec::new();
        let mut i = 0;
        while i < visible.len() {
            let t = visible[i];
            i += 1;
            for e in 0..3 {
                let n = self.tris[t].across[e] as usize;
                if !self.tris[n].alive {
                    continue;
                }
                if self.sees(n, apex) {
                    self.tris[n].alive = false;
                    visible.push(n);
                } else {
                    horizon.push((t, e));
                }
            }
        }
        let mut new = Vec::with_capacity(horizon.len());
        let mut starting_at = HashMap::with_capacity(horizon.len());
        for &(t, e) in &horizon {
            let a = self.tris[t].v[e];
            let b = self.tris[t].v[(e + 1) % 3];
            let outer = self.tris[t].across[e] as usize;
            let n = self.push([a, b, apex]);
            self.tris[n].across[0] = outer as u32;
            let back = (0..3)
                .find(|&k| self.tris[outer].v[k] == b && self.tris[outer].v[(k + 1) % 3] == a)
                .expect("the neighbour across a horizon edge has the edge reversed");
            self.tris[outer].across[back] = n as u32;
            starting_at.insert(a, n);
            new.push(n);
        }
        // around the apex: new triangle (a b apex) meets (b c apex) along b → apex
        for &n in &new {
            let b = self.tris[n].v[1];
            let next = starting_at[&b];
            self.tris[n].across[1] = next as u32;
            self.tris[next].across[2] = n as u32;
        }
        // hand the removed triangles' points to the new ones
        for &t in &visible {
            for q in std::mem::take(&mut self.tris[t].conflicts) {
                if q == apex {
                    continue;
                }
                if let Some(&n) = new.iter().find(|&&n| self.sees(n, q)) {
                    self.tris[n].conflicts.push(q);
                }
            }
        }
        new
    }

    fn triangles(&self) -> Vec<[u32; 3]> {
        self.tris.iter().filter(|t| t.alive).map(|t| t.v).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::volume;
    use steinitz_exact::Rational;

    fn lattice(n: i64) -> Vec<Point> {
        let mut v = Vec::new();
        for x in 0..n {
            for y in 0..n {
                for z in 0..n {
                    v.push(Point::from_ints(x, y, z));
                }
            }
        }
        v
    }

    #[test]
    fn lattice_cube_has_eight_vertices_and_six_faces() {
        let s = convex_hull(&lattice(4)).unwrap();
        assert_eq!(s.vertices().len(), 8);
        assert_eq!(s.faces().len(), 6);
        assert_eq!(volume(&s), Rational::from(27));
    }

    #[test]
    fn flat_sets_name_their_dimension() {
        let p = |x, y, z| Point::from_ints(x, y, z);
        assert!(matches!(convex_hull(&[]), Err(HullError::Empty)));
        assert!(matches!(
            convex_hull(&[p(1, 1, 1), p(1, 1, 1)]),
            Err(HullError::Flat { dimension: 0 })
        ));
        assert!(matches!(
            convex_hull(&[p(0, 0, 0), p(1, 1, 1), p(3, 3, 3)]),
            Err(HullError::Flat { dimension: 1 })
        ));
        assert!(matches!(
            convex_hull(&[p(0, 0, 0), p(1, 0, 0), p(0, 1, 0), p(5, 7, 0)]),
            Err(HullError::Flat { dimension: 2 })
        ));
    }

    #[test]
    fn octahedron_from_axis_points_and_centre() {
        let p = |x, y, z| Point::from_ints(x, y, z);
        let pts = [
            p(0, 0, 0),
            p(1, 0, 0),
            p(-1, 0, 0),
            p(0, 1, 0),
            p(0, -1, 0),
            p(0, 0, 1),
            p(0, 0, -1),
        ];
        let s = convex_hull(&pts).unwrap();
        assert_eq!(s.vertices().len(), 6);
        assert_eq!(s.faces().len(), 8);
        assert_eq!(volume(&s), Rational::from(4) / Rational::from(3));
    }
}
