//! Whether a solid's surface is embedded: no two faces have a common point
//! except on the edges and vertices they share, and no face meets itself.
//!
//! Then the shells are pairwise disjoint except at copies of one vertex —
//! shells that touch anywhere else, even in one point, are refused like
//! faces that cross — and therefore nested: the
//! builder's orientation by exact ray parity makes every shell at an odd
//! depth a cavity, so every cavity lies inside exactly one outer shell (the
//! shell around it) and every shell inside a cavity is an outer shell again.
//!
//! The decision is exact. Every face is cut into triangles by the exact
//! triangulation ([`crate::triangulate`]); two triangles are compared with
//! [`triangle_contact_in_planes`] (their faces' planes are theirs), their
//! common corners read off the vertex numbers (equal points are one
//! vertex, or copies of one point: distinct vertices at one point, which
//! the builder's repair makes where shells or sheets touch, count as one
//! corner, and a side between copies of two points as a shared edge — so
//! surfaces may touch exactly there and nowhere else). Most pairs are settled first by [`quick_contact`] from `f64`
//! approximations kept side by side in the hierarchy's order — certified
//! answers of the same float filter as [`steinitz_exact::predicates::side_sign`]. Two triangles of different faces
//! may meet only in the hull of their common corners, and a common edge
//! only where it is an edge of both faces; two triangles of one face only in
//! the hull of their common corners. When a pair does not pass that test
//! (which happens on valid solids only where a triangle's side runs past a
//! vertex the triangulation skipped), the common points are constructed
//! exactly and compared with the edges and vertices the two faces share.
//!
//! The broad phase is a bounding-volume hierarchy over the triangles'
//! boxes; each box is rounded outward from the `f64` approximations of the
//! exact coordinates, so it contains its triangle, and the boxes only skip
//! pairs that cannot meet. The first failing pair — smallest face numbers,
//! then triangle numbers — is reported, whatever the thread count. The same
//! test runs over faces that are not a solid's (`FaceSet`): the diagnosis
//! of a soup ([`crate::diagnose`]) lists every failing pair of its faces.

pub mod bvh;

use crate::build::BuildReport;
use crate::error::SolidError;
use crate::solid::{Face, FaceId, Solid, VertexId};
use crate::soup::Soup;
use crate::triangulate::triangulate_face;
use bvh::{Aabb, Bvh};
use rayon::prelude::*;
use std::cmp::Ordering;
use steinitz_base::parallel::{map_in_order, PAR_MIN};
use steinitz_exact::construct::triangles::{triangle_intersection, Intersection};
use steinitz_exact::predicates::triangles::{
    cmp_coordinate, quick_contact, triangle_contact_in_planes, Contact,
};
use steinitz_exact::{collinear, orient2d_in_plane, Plane, Point, Rational, Sign};

/// Why a surface is not embedded.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum NotEmbedded {
    /// Faces `faces[0] ≤ faces[1]` (equal when a face meets itself) have the
    /// common point `at`, which lies on no edge or vertex they share.
    Meet {
        /// The two faces of the solid.
        faces: [FaceId; 2],
        /// An exact common point.
        at: Box<Point>,
    },
    /// A face could not be cut into triangles: its loops do not bound a
    /// polygon with holes.
    Face {
        /// The face of the solid.
        face: FaceId,
        /// What the triangulation met.
        reason: String,
    },
}

/// Decides exactly whether the surface of `solid` is embedded (see the
/// module documentation); the error names two faces and a point where they
/// meet. The faces' planes are taken as given: each must contain its
/// face's loops, as the builder makes them and [`Solid::check_geometry`]
/// verifies.
pub fn check_embedded(solid: &Solid) -> Result<(), NotEmbedded> {
    let classes = point_classes(solid.vertices());
    let tris = triangles(solid, classes.as_deref())?;
    let faces = SolidFaces {
        solid,
        tris: &tris,
        classes: classes.as_deref(),
    };
    let (bvh, check) = Checker::new(solid.vertices(), &tris, &faces);
    let items = bvh.items();
    let found = bvh.least_pair(&|a, b| {
        if check.plainly_fine(a, b) {
            return None;
        }
        let (i, j) = (items[a as usize], items[b as usize]);
        check.violation(i, j)?;
        let (s, t) = (&tris[i as usize], &tris[j as usize]);
        Some(if (s.face, i) <= (t.face, j) {
            (s.face, t.face, i, j)
        } else {
            (t.face, s.face, j, i)
        })
    });
    match found {
        None => Ok(()),
        Some((f, g, i, j)) => Err(NotEmbedded::Meet {
            faces: [f as usize, g as usize],
            at: Box::new(check.violation(i, j).expect("the pair found")),
        }),
    }
}

/// Every pair of triangles of `tris` (corners in `points`, cut from the
/// faces `faces` describes) that meet where their faces may not, as
/// `(face, face, triangle, triangle)` with the smaller face (then triangle)
/// first, sorted: the same list whatever the thread count. Two triangles of
/// different faces may meet only on the vertices and edges the faces share
/// (as [`FaceSet::shared`] lists them), two of one face only in the hull of
/// their common corners. A point where each pair meets is
/// [`Checker::violation`]'s.
pub(crate) fn violating_pairs<'a, F: FaceSet>(
    points: &'a [Point],
    tris: &'a [Tri],
    faces: &'a F,
) -> (Vec<TrianglePair>, Checker<'a, F>) {
    let (bvh, check) = Checker::new(points, tris, faces);
    let items = bvh.items();
    let all = bvh.all_pairs(&|a, b| {
        if check.plainly_fine(a, b) {
            return None;
        }
        let (i, j) = (items[a as usize], items[b as usize]);
        if !check.violates(i, j) {
            return None;
        }
        let (s, t) = (&tris[i as usize], &tris[j as usize]);
        Some(if (s.face, i) <= (t.face, j) {
            (s.face, t.face, i, j)
        } else {
            (t.face, s.face, j, i)
        })
    });
    (all, check)
}

/// Two triangles that meet where their faces may not: `(face, face,
/// triangle, triangle)`, the smaller face (then triangle) first.
pub(crate) type TrianglePair = (u32, u32, u32, u32);

/// What the pair test reads of the faces that triangles were cut from.
pub(crate) trait FaceSet: Sync {
    /// A plane through the corners of triangle `t` (either way round).
    fn plane(&self, t: u32) -> &Plane;
    /// The edges and vertices faces `f ≠ g` share.
    fn shared(&self, f: u32, g: u32) -> SharedBoundary;
}

/// The faces of a solid, for the triangles cut from them.
struct SolidFaces<'a> {
    solid: &'a Solid,
    tris: &'a [Tri],
    /// Each vertex's first vertex at the same point, when two share one.
    classes: Option<&'a [u32]>,
}

/// For each vertex the smallest vertex at the same point, or `None` when
/// all points are distinct (sorted by their `f64` approximations, which
/// equal points share, then compared exactly within runs of equal ones).
fn point_classes(points: &[Point]) -> Option<Vec<u32>> {
    let approx = |v: u32| points[v as usize].homogeneous_approx();
    let same_approx = |a: &u32, b: &u32| {
        let (x, y) = (approx(*a), approx(*b));
        (0..4)
            .map(|k| x[k].total_cmp(&y[k]))
            .find(|o| o.is_ne())
            .unwrap_or(Ordering::Equal)
    };
    // by approximation, then by number: the first of equal points is the smallest
    let cmp = |a: &u32, b: &u32| same_approx(a, b).then(a.cmp(b));
    let n = u32::try_from(points.len()).expect("fewer than 2^32 vertices");
    let mut order: Vec<u32> = (0..n).collect();
    if order.len() < PAR_MIN {
        order.sort_unstable_by(cmp);
    } else {
        order.par_sort_unstable_by(cmp);
    }
    let mut classes: Option<Vec<u32>> = None;
    for run in order.chunk_by(|a, b| same_approx(a, b) == Ordering::Equal) {
        for (k, &v) in run.iter().enumerate().skip(1) {
            let earlier = run[..k]
                .iter()
                .find(|&&u| points[u as usize] == points[v as usize]);
            if let Some(&u) = earlier {
                let c = classes.get_or_insert_with(|| (0..n).collect());
                c[v as usize] = c[u as usize];
            }
        }
    }
    classes
}

impl FaceSet for SolidFaces<'_> {
    fn plane(&self, t: u32) -> &Plane {
        &self.solid.faces()[self.tris[t as usize].face as usize].plane
    }
    fn shared(&self, f: u32, g: u32) -> SharedBoundary {
        match self.classes {
            None => SharedBoundary::of(self.solid, f as usize, g as usize),
            Some(c) => {
                let faces = self.solid.faces();
                let cycles = |f: u32| -> Vec<Vec<u32>> {
                    faces[f as usize]
                        .loops
                        .iter()
                        .map(|l| l.iter().map(|&v| c[v]).collect())
                        .collect()
                };
                SharedBoundary::of_loops(&cycles(f), &cycles(g))
            }
        }
    }
}

/// The boxes around the triangles (from `f64` boxes of their corners, rounded outward).
fn triangle_boxes(points: &[Point], tris: &[Tri]) -> Vec<Aabb> {
    let vertex_boxes: Vec<Aabb> = if points.len() < PAR_MIN {
        points.iter().map(bvh::point_box).collect()
    } else {
        points.par_iter().map(bvh::point_box).collect()
    };
    let triangle_box = |t: &Tri| {
        let [a, b, c] = t.v.map(|v| &vertex_boxes[v as usize]);
        [0, 1, 2, 3, 4, 5].map(|k| {
            if k < 3 {
                a[k].min(b[k]).min(c[k])
            } else {
                a[k].max(b[k]).max(c[k])
            }
        })
    };
    if tris.len() < PAR_MIN {
        tris.iter().map(triangle_box).collect()
    } else {
        tris.par_iter().map(triangle_box).collect()
    }
}

/// A triangle of a face: its corners, its face, and which of its sides
/// (bit `k` for the side from corner `k` to corner `k + 1`) are edges of the
/// face's loops rather than diagonals.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tri {
    /// The corners.
    pub(crate) v: [u32; 3],
    /// The face it was cut from.
    pub(crate) face: u32,
    /// Bit `k`: the side from corner `k` to corner `k + 1` is an edge of the face.
    pub(crate) boundary: u8,
}

impl Tri {
    /// Whether the side between corners `a` and `b` is an edge of the face.
    fn boundary_side(&self, a: usize, b: usize) -> bool {
        // the side between a and b starts at the corner after the third one
        let side = (3 - a - b + 1) % 3;
        self.boundary >> side & 1 == 1
    }
}

/// Every face cut into triangles, face by face; corners named by their
/// class (`classes`) when vertices share points.
fn triangles(solid: &Solid, classes: Option<&[u32]>) -> Result<Vec<Tri>, NotEmbedded> {
    let points = solid.vertices();
    let faces = solid.faces();
    let small = |v: VertexId| match classes {
        Some(c) => c[v],
        None => u32::try_from(v).expect("fewer than 2^32 vertices"),
    };
    let face_no = |f: FaceId| u32::try_from(f).expect("fewer than 2^32 faces");
    // a face that is one triangle needs no triangulation (and no allocation)
    let cut: Vec<Option<Vec<Tri>>> = map_in_order(faces.len(), |f| {
        let face = &faces[f];
        if face.loops.len() == 1 && face.loops[0].len() == 3 {
            let l = &face.loops[0];
            let [a, b, c] = [&points[l[0]], &points[l[1]], &points[l[2]]];
            if (0..3).all(|k| orient2d_in_plane(a, b, c, k) == Sign::Zero) {
                return Err(NotEmbedded::Face {
                    face: f,
                    reason: "its corners lie on one line".into(),
                });
            }
            return Ok(None);
        }
        let tris = triangulate_face(points, face)
            .map_err(|reason| NotEmbedded::Face { face: f, reason })?;
        let on_loop = LoopEdges::new(face);
        Ok(Some(
            tris.iter()
                .map(|t| Tri {
                    v: t.map(small),
                    face: face_no(f),
                    boundary: (0..3)
                        .map(|k| u8::from(on_loop.contains(t[k], t[(k + 1) % 3])) << k)
                        .sum(),
                })
                .collect(),
        ))
    })?;
    let mut out = Vec::with_capacity(faces.len());
    for (f, c) in cut.into_iter().enumerate() {
        match c {
            None => {
                let l = &faces[f].loops[0];
                out.push(Tri {
                    v: [small(l[0]), small(l[1]), small(l[2])],
                    face: face_no(f),
                    boundary: 0b111,
                });
            }
            Some(t) => out.extend(t),
        }
    }
    Ok(out)
}

/// The undirected edges of a face's loops, for membership questions.
enum LoopEdges {
    /// Few: scanned.
    Few(Vec<(VertexId, VertexId)>),
    /// Many: hashed.
    Many(std::collections::HashSet<(VertexId, VertexId)>),
}

impl LoopEdges {
    fn new(face: &Face) -> LoopEdges {
        let edges = face.directed_edges().map(|(a, b)| (a.min(b), a.max(b)));
        if face.loops.iter().map(Vec::len).sum::<usize>() <= 32 {
            LoopEdges::Few(edges.collect())
        } else {
            LoopEdges::Many(edges.collect())
        }
    }

    fn contains(&self, a: VertexId, b: VertexId) -> bool {
        let e = (a.min(b), a.max(b));
        match self {
            LoopEdges::Few(v) => v.contains(&e),
            LoopEdges::Many(s) => s.contains(&e),
        }
    }
}

/// The triangles in the hierarchy's order, with what the quick test reads:
/// their corners' and their planes' `f64` approximations, side by side in
/// memory (the solid's points and planes are large and scattered).
struct Near {
    tris: Vec<NearTri>,
    /// The nearest `f64`s of each vertex's homogeneous coordinates.
    approx: Vec<[f64; 4]>,
}

/// A triangle for the quick test.
struct NearTri {
    tri: Tri,
    /// The nearest `f64`s of the face plane's coefficients.
    plane: [f64; 4],
}

impl Near {
    fn new<F: FaceSet>(points: &[Point], tris: &[Tri], faces: &F, order: &[u32]) -> Near {
        let planes = |&i: &u32| NearTri {
            tri: tris[i as usize],
            plane: *faces.plane(i).approx(),
        };
        let approx = |p: &Point| *p.homogeneous_approx();
        if order.len() < PAR_MIN {
            Near {
                tris: order.iter().map(planes).collect(),
                approx: points.iter().map(approx).collect(),
            }
        } else {
            Near {
                tris: order.par_iter().map(planes).collect(),
                approx: points.par_iter().map(approx).collect(),
            }
        }
    }
}

/// The pairs `(a, b)` of corners that the two triangles have in common
/// (`s.v[a] == t.v[b]`), and how many.
fn common_corners(s: &Tri, t: &Tri) -> ([(usize, usize); 3], usize) {
    let mut common = [(0usize, 0usize); 3];
    let mut n = 0;
    for a in 0..3 {
        for b in 0..3 {
            if s.v[a] == t.v[b] {
                common[n] = (a, b);
                n += 1;
            }
        }
    }
    (common, n)
}

/// Whether two triangles that meet in the hull of their `n` common corners
/// (`common`) meet as they may: within one face, at one corner, or along a
/// side that is an edge of both faces.
fn shared_as_allowed(s: &Tri, t: &Tri, common: &[(usize, usize)]) -> bool {
    s.face == t.face
        || common.len() == 1
        || (s.boundary_side(common[0].0, common[1].0) && t.boundary_side(common[0].1, common[1].1))
}

/// The pair test over the triangles cut from a set of faces.
pub(crate) struct Checker<'a, F> {
    faces: &'a F,
    points: &'a [Point],
    tris: &'a [Tri],
    near: Near,
}

impl<'a, F: FaceSet> Checker<'a, F> {
    /// The hierarchy over the triangles' boxes and the test of its pairs.
    fn new(points: &'a [Point], tris: &'a [Tri], faces: &'a F) -> (Bvh, Checker<'a, F>) {
        let bvh = Bvh::new(&triangle_boxes(points, tris));
        let near = Near::new(points, tris, faces, bvh.items());
        let check = Checker {
            faces,
            points,
            tris,
            near,
        };
        (bvh, check)
    }

    /// Whether the triangles at positions `a` and `b` of the hierarchy
    /// plainly meet as they may, by [`quick_contact`] on the `f64`
    /// approximations; `false` when that does not tell.
    fn plainly_fine(&self, a: u32, b: u32) -> bool {
        let (s, t) = (&self.near.tris[a as usize], &self.near.tris[b as usize]);
        let (common, n) = common_corners(&s.tri, &t.tri);
        let corners = |x: &NearTri| x.tri.v.map(|v| &self.near.approx[v as usize]);
        match quick_contact(corners(s), &s.plane, corners(t), &t.plane, &common[..n]) {
            Some(Contact::Disjoint) => true,
            Some(Contact::Shared) => shared_as_allowed(&s.tri, &t.tri, &common[..n]),
            _ => false,
        }
    }

    /// Whether triangles `i` and `j` meet as their faces may, by the exact
    /// contact of the two triangles alone (`false`: look closer).
    fn contact_fine(&self, i: u32, j: u32) -> bool {
        let (s, t) = (&self.tris[i as usize], &self.tris[j as usize]);
        let (common, n) = common_corners(s, t);
        let ps = s.v.map(|v| &self.points[v as usize]);
        let pt = t.v.map(|v| &self.points[v as usize]);
        let (fp, gp) = (self.faces.plane(i), self.faces.plane(j));
        match triangle_contact_in_planes(ps, fp, pt, gp, &common[..n]) {
            Contact::Disjoint => true,
            Contact::Shared => shared_as_allowed(s, t, &common[..n]),
            Contact::Crossing => false,
        }
    }

    /// Whether triangles `i` and `j` have a common point that their faces
    /// may not share: [`Checker::violation`] is `Some`, told without
    /// constructing the point where the faces share nothing.
    pub(crate) fn violates(&self, i: u32, j: u32) -> bool {
        if self.contact_fine(i, j) {
            return false;
        }
        let (f, g) = (self.tris[i as usize].face, self.tris[j as usize].face);
        if f != g {
            let shared = self.faces.shared(f, g);
            if shared.vertices.is_empty() && shared.edges.is_empty() {
                // every common point is one the faces may not share
                return true;
            }
        }
        self.violation(i, j).is_some()
    }

    /// A common point of triangles `i` and `j` that their faces may not
    /// share, if there is one.
    pub(crate) fn violation(&self, i: u32, j: u32) -> Option<Point> {
        if self.contact_fine(i, j) {
            return None;
        }
        let (s, t) = (&self.tris[i as usize], &self.tris[j as usize]);
        let ps = s.v.map(|v| &self.points[v as usize]);
        let pt = t.v.map(|v| &self.points[v as usize]);
        let same_face = s.face == t.face;
        // (`None` only if a face's plane missed its corners: nothing then)
        let meet = triangle_intersection(ps, pt)?;
        if same_face {
            // a face's triangles meet in their common corners only; any
            // other common point is inner to their intersection
            return Some(meet.inner_point());
        }
        self.outside_shared(s.face as usize, t.face as usize, &meet)
    }

    /// A point of `meet` (common to faces `f ≠ g`) on no edge or vertex
    /// both faces have, if there is one.
    fn outside_shared(&self, f: FaceId, g: FaceId, meet: &Intersection) -> Option<Point> {
        let shared = self.faces.shared(f as u32, g as u32);
        match meet {
            // the shared boundary has no area
            Intersection::Polygon(_) => Some(meet.inner_point()),
            Intersection::Point(x) => (!shared.contains(self.points, x)).then(|| x.clone()),
            Intersection::Segment(a, b) => shared.uncovered(self.points, a, b),
        }
    }
}

/// The edges and vertices two faces share.
pub(crate) struct SharedBoundary {
    vertices: Vec<VertexId>,
    edges: Vec<[VertexId; 2]>,
}

impl SharedBoundary {
    /// What two faces share, given as their loops: the vertices of both,
    /// and each side of `f` that is a side of `g` too.
    fn of_loops(f: &[Vec<u32>], g: &[Vec<u32>]) -> SharedBoundary {
        let mut out = SharedBoundary {
            vertices: Vec::new(),
            edges: Vec::new(),
        };
        for a in f {
            for b in g {
                let s = SharedBoundary::of_polygons(a, b);
                out.vertices.extend(s.vertices);
                out.edges.extend(s.edges);
            }
        }
        out.vertices.sort_unstable();
        out.vertices.dedup();
        out
    }

    /// What two polygons share: the vertices of both, and each side of
    /// `f` that is a side of `g` too (the polygons as vertex cycles).
    pub(crate) fn of_polygons(f: &[u32], g: &[u32]) -> SharedBoundary {
        fn sides(p: &[u32]) -> impl Iterator<Item = [VertexId; 2]> + '_ {
            (0..p.len()).map(move |k| [p[k] as VertexId, p[(k + 1) % p.len()] as VertexId])
        }
        let in_g: std::collections::HashSet<VertexId> = g.iter().map(|&v| v as VertexId).collect();
        let mut vertices: Vec<VertexId> = f
            .iter()
            .map(|&v| v as VertexId)
            .filter(|v| in_g.contains(v))
            .collect();
        vertices.sort_unstable();
        vertices.dedup();
        let g_sides: std::collections::HashSet<[VertexId; 2]> =
            sides(g).map(|[a, b]| [a.min(b), a.max(b)]).collect();
        let edges = sides(f)
            .filter(|&[a, b]| g_sides.contains(&[a.min(b), a.max(b)]))
            .collect();
        SharedBoundary { vertices, edges }
    }

    fn of(solid: &Solid, f: FaceId, g: FaceId) -> SharedBoundary {
        let in_g: std::collections::HashSet<VertexId> =
            solid.faces()[g].loops.iter().flatten().copied().collect();
        let mut vertices: Vec<VertexId> = solid.faces()[f]
            .loops
            .iter()
            .flatten()
            .copied()
            .filter(|v| in_g.contains(v))
            .collect();
        vertices.sort_unstable();
        vertices.dedup();
        let edges = solid.faces()[f]
            .directed_edges()
            .filter(|&(a, b)| {
                solid.edge_cycle(a).iter().any(|&e| {
                    let e = &solid.edges()[e];
                    let ends = e.vertices;
                    (ends == [a, b] || ends == [b, a]) && (e.faces == [f, g] || e.faces == [g, f])
                })
            })
            .map(|(a, b)| [a, b])
            .collect();
        SharedBoundary { vertices, edges }
    }

    /// Whether `x` is a shared vertex or lies on a shared edge.
    fn contains(&self, points: &[Point], x: &Point) -> bool {
        self.vertices.iter().any(|&v| points[v] == *x)
            || self
                .edges
                .iter()
                .any(|&[a, b]| on_segment(x, &points[a], &points[b]))
    }

    /// A point of the segment `ab` (`a ≠ b`) that no shared edge covers, if
    /// there is one.
    fn uncovered(&self, points: &[Point], a: &Point, b: &Point) -> Option<Point> {
        let k = (0..3)
            .find(|&k| cmp_coordinate(a, b, k) != Ordering::Equal)
            .expect("a segment with two different ends");
        let (a, b) = if cmp_coordinate(a, b, k) == Ordering::Less {
            (a, b)
        } else {
            (b, a)
        };
        let (start, end) = (a.coord(k), b.coord(k));
        // the shared edges on the segment's line, as intervals of coordinate k
        let mut cover: Vec<(Rational, Rational)> = self
            .edges
            .iter()
            .filter(|&&[u, v]| collinear(a, b, &points[u]) && collinear(a, b, &points[v]))
            .map(|&[u, v]| {
                let (x, y) = (points[u].coord(k), points[v].coord(k));
                if x <= y {
                    (x, y)
                } else {
                    (y, x)
                }
            })
            .collect();
        cover.sort();
        let mut reached = start.clone();
        let mut gap = None;
        for (lo, hi) in cover {
            if lo > reached {
                gap = Some((reached.clone(), lo.min(end.clone())));
                break;
            }
            if hi > reached {
                reached = hi;
            }
            if reached >= end {
                break;
            }
        }
        let (lo, hi) = match gap {
            Some(g) => g,
            None if reached < end => (reached, end.clone()),
            None => return None,
        };
        if lo >= hi {
            return None;
        }
        // the middle of the gap, on the segment
        let s = ((&lo + &hi) / Rational::from(2) - &start) / (&end - &start);
        let (ca, cb) = (a.coords(), b.coords());
        Some(Point::from_rationals(
            &[0, 1, 2].map(|i| &ca[i] + &s * (&cb[i] - &ca[i])),
        ))
    }
}

/// Whether `x` lies on the closed segment `ab`.
fn on_segment(x: &Point, a: &Point, b: &Point) -> bool {
    collinear(a, b, x)
        && (0..3).all(|k| {
            let (p, q) = (cmp_coordinate(x, a, k), cmp_coordinate(x, b, k));
            p == Ordering::Equal || q == Ordering::Equal || p != q
        })
}

impl NotEmbedded {
    /// The error for a solid that was not built from a soup (read from an
    /// exact file, or rebuilt from a dual representation): its faces are
    /// named by their numbers in the solid, which are the file's.
    pub fn into_solid_error(self, solid: &Solid) -> SolidError {
        solid_error(self, solid, None)
    }
}

/// The builder's error for a solid whose surface is not embedded: faces
/// named by the input face they came from when each came from one (with
/// its source line), else by their number in the solid.
pub(crate) fn build_error(
    e: NotEmbedded,
    solid: &Solid,
    report: &BuildReport,
    soup: &Soup,
) -> SolidError {
    solid_error(e, solid, Some((report, soup)))
}

/// The error, faces named through the build's face map when there is one.
fn solid_error(e: NotEmbedded, solid: &Solid, built: Option<(&BuildReport, &Soup)>) -> SolidError {
    let (faces, at) = match e {
        NotEmbedded::Face { face, reason } => {
            return SolidError::BadFaceBoundary {
                face,
                reason: format!("its loops cannot be cut into triangles ({reason})"),
            }
        }
        NotEmbedded::Meet { faces, at } => (faces, at),
    };
    let shell_of = |f: FaceId| {
        solid
            .shells()
            .iter()
            .position(|s| s.faces.binary_search(&f).is_ok())
            .unwrap_or(0)
    };
    let (input, mut named, mut lines) = match built {
        None => (true, faces, [0, 0]),
        Some((report, soup)) => {
            let sources = |f: FaceId| -> Vec<usize> {
                (0..report.face_map.len())
                    .filter(|&i| report.face_map[i].contains(&f))
                    .collect()
            };
            let (s0, s1) = (sources(faces[0]), sources(faces[1]));
            if s0.len() == 1 && s1.len() == 1 {
                (true, [s0[0], s1[0]], [soup.line(s0[0]), soup.line(s1[0])])
            } else {
                (false, faces, [0, 0])
            }
        }
    };
    let mut shells = faces.map(shell_of);
    if named[0] > named[1] {
        named.swap(0, 1);
        lines.swap(0, 1);
        shells.swap(0, 1);
    }
    SolidError::NotEmbedded {
        faces: named,
        input,
        lines,
        shells,
        at: point_text(&at),
    }
}

/// The exact point, followed by its approximation when the exact form is long.
pub(crate) fn point_text(p: &Point) -> String {
    let exact = p.to_string();
    if exact.len() <= 40 {
        return exact;
    }
    let c = p.to_f64();
    format!("{exact} ≈ ({:.6}, {:.6}, {:.6})", c[0], c[1], c[2])
}

/// The message of [`SolidError::NotEmbedded`].
pub(crate) fn describe(
    faces: &[usize; 2],
    input: &bool,
    lines: &[usize; 2],
    shells: &[usize; 2],
    at: &str,
) -> String {
    let name = |k: usize| {
        if lines[k] > 0 {
            format!("{} (line {})", faces[k], lines[k])
        } else {
            faces[k].to_string()
        }
    };
    let of = if *input { "" } else { " of the merged solid" };
    if faces[0] == faces[1] {
        format!(
            "the surface intersects itself: face {}{of} meets itself at {at}",
            name(0)
        )
    } else if shells[0] == shells[1] {
        format!(
            "the surface intersects itself: faces {} and {}{of} cross at {at}",
            name(0),
            name(1)
        )
    } else {
        format!(
            "shells {} and {} touch or cross: faces {} and {}{of} meet at {at}",
            shells[0].min(shells[1]),
            shells[0].max(shells[1]),
            name(0),
            name(1)
        )
    }
}

#[cfg(test)]
mod tests;
