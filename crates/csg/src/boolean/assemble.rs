//! From the kept pieces to a solid: equal points welded, every edge split
//! at the vertices lying inside it (pieces of neighbouring faces are cut
//! at different points of their common edges), then the solid builder.

use super::operand::{box_union, point_box};
use super::BooleanError;
use std::cmp::Ordering;
use std::collections::{HashMap, HashSet};
use steinitz_exact::predicates::triangles::cmp_coordinate;
use steinitz_exact::{collinear, Point};
use steinitz_solid::embedded::bvh::Bvh;
use steinitz_solid::{build_solid, BuildOptions, Solid, SolidError, Soup};

/// Polygons over welded points.
pub(crate) struct Polygons {
    /// Distinct points.
    pub points: Vec<Point>,
    /// Polygons as indices into `points`.
    pub faces: Vec<Vec<usize>>,
    /// Whether each polygon is a piece of a cut face (else a whole face).
    pub cut: Vec<bool>,
}

/// Welds the polygons' points (equal points become one); the polygons from
/// `first_cut` on are pieces of cut faces.
pub(crate) fn weld(polys: Vec<Vec<Point>>, first_cut: usize) -> Polygons {
    let mut ids: HashMap<Point, usize> = HashMap::new();
    let mut points = Vec::new();
    let mut faces = Vec::with_capacity(polys.len());
    let mut cut = Vec::with_capacity(polys.len());
    for (i, poly) in polys.into_iter().enumerate() {
        let mut f: Vec<usize> = Vec::with_capacity(poly.len());
        for p in poly {
            let id = *ids.entry(p).or_insert_with_key(|p| {
                points.push(p.clone());
                points.len() - 1
            });
            if f.last() != Some(&id) {
                f.push(id);
            }
        }
        while f.len() > 1 && f.first() == f.last() {
            f.pop();
        }
        if f.len() >= 3 {
            faces.push(f);
            cut.push(i >= first_cut);
        }
    }
    Polygons { points, faces, cut }
}

/// Splits every edge at the vertices that lie inside it, so that edges
/// overlapping along a line meet at the same vertices and each edge of a
/// watertight surface is used once in each direction.
///
/// Pieces of neighbouring faces are cut at different points of their common
/// edges. Mostly that leaves edges used in one direction only around such
/// points, but where four or more faces meet along a line the extra points
/// can pair up between some of the faces and leave the others' edges whole
/// — no edge open, the sheets wrongly joined across the line — so every
/// edge of a cut face's pieces and every open edge is checked against the
/// vertices near it (exactly, after a bounding box hierarchy and a float
/// filter).
pub(crate) fn split_t_junctions(polys: &mut Polygons) {
    let mut directed: HashSet<(usize, usize)> = HashSet::new();
    for f in &polys.faces {
        for i in 0..f.len() {
            directed.insert((f[i], f[(i + 1) % f.len()]));
        }
    }
    // whole faces meet other faces only along edges of their own operand, so
    // a vertex inside one of their edges leaves that edge open
    let mut edges: Vec<(usize, usize)> = directed
        .iter()
        .filter(|&&(a, b)| !directed.contains(&(b, a)))
        .map(|&(a, b)| key(a, b))
        .collect();
    let mut near_cut = vec![false; polys.points.len()];
    for (f, _) in polys.faces.iter().zip(&polys.cut).filter(|(_, &c)| c) {
        for i in 0..f.len() {
            edges.push(key(f[i], f[(i + 1) % f.len()]));
            near_cut[f[i]] = true;
        }
    }
    edges.sort_unstable();
    edges.dedup();
    for &(a, b) in &edges {
        near_cut[a] = true;
        near_cut[b] = true;
    }
    let vertices: Vec<usize> = (0..polys.points.len()).filter(|&v| near_cut[v]).collect();
    let ne = edges.len();
    let point_box_of = |v: usize| point_box(&polys.points[v]);
    let boxes: Vec<[f32; 6]> = edges
        .iter()
        .map(|&(a, b)| box_union(&point_box_of(a), &point_box_of(b)))
        .chain(vertices.iter().map(|&v| point_box_of(v)))
        .collect();
    let approx: Vec<[f64; 3]> = polys.points.iter().map(Point::to_f64).collect();
    if edges.is_empty() {
        return;
    }
    let bvh = Bvh::new(&boxes);
    let items = bvh.items();
    let points = &polys.points;
    // (edge, vertex inside it)
    let inside: Vec<(u32, u32)> = bvh.all_pairs(&|x: u32, y: u32| {
        let (x, y) = (items[x as usize] as usize, items[y as usize] as usize);
        let (e, v) = match (x < ne, y < ne) {
            (true, false) => (x, vertices[y - ne]),
            (false, true) => (y, vertices[x - ne]),
            _ => return None,
        };
        let (a, b) = edges[e];
        (v != a
            && v != b
            && maybe_collinear(&approx[a], &approx[b], &approx[v])
            && strictly_between(&points[a], &points[v], &points[b]))
        .then_some((e as u32, v as u32))
    });
    if inside.is_empty() {
        return;
    }
    let mut inserts: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for run in inside.chunk_by(|x, y| x.0 == y.0) {
        let (a, b) = edges[run[0].0 as usize];
        let (pa, pb) = (&points[a], &points[b]);
        let axis = (0..3)
            .find(|&k| cmp_coordinate(pa, pb, k) != Ordering::Equal)
            .expect("an edge has two different ends");
        let forward = cmp_coordinate(pa, pb, axis);
        let mut vs: Vec<usize> = run.iter().map(|&(_, v)| v as usize).collect();
        vs.sort_by(|&x, &y| {
            let o = cmp_coordinate(&points[x], &points[y], axis);
            if forward == Ordering::Less {
                o
            } else {
                o.reverse()
            }
        });
        let mut back = vs.clone();
        back.reverse();
        inserts.insert((a, b), vs);
        inserts.insert((b, a), back);
    }
    for f in &mut polys.faces {
        let mut g = Vec::with_capacity(f.len());
        for i in 0..f.len() {
            let (a, b) = (f[i], f[(i + 1) % f.len()]);
            g.push(a);
            if let Some(ins) = inserts.get(&(a, b)) {
                g.extend_from_slice(ins);
            }
        }
        *f = g;
    }
}

/// An undirected edge as a key.
fn key(a: usize, b: usize) -> (usize, usize) {
    (a.min(b), a.max(b))
}

/// Whether `v` lies on the open segment from `a` to `b`, exactly.
fn strictly_between(a: &Point, v: &Point, b: &Point) -> bool {
    if !collinear(a, b, v) {
        return false;
    }
    let axis = (0..3)
        .find(|&k| cmp_coordinate(a, b, k) != Ordering::Equal)
        .expect("an edge has two different ends");
    let forward = cmp_coordinate(a, b, axis);
    cmp_coordinate(a, v, axis) == forward && cmp_coordinate(v, b, axis) == forward
}

/// `false` only when the three points are certainly not on one line: the
/// cross product of their `f64` differences is far above its rounding error.
fn maybe_collinear(a: &[f64; 3], b: &[f64; 3], c: &[f64; 3]) -> bool {
    let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
    let v = [c[0] - a[0], c[1] - a[1], c[2] - a[2]];
    let w = [
        u[1] * v[2] - u[2] * v[1],
        u[2] * v[0] - u[0] * v[2],
        u[0] * v[1] - u[1] * v[0],
    ];
    let norm = |x: &[f64; 3]| x[0].abs() + x[1].abs() + x[2].abs();
    let scale = (norm(&u) + norm(a) + norm(b)) * (norm(&v) + norm(a) + norm(c));
    // the approximations are within a few ulps of the exact points
    // (NaN from overflow compares false: maybe)
    norm(&w) <= 1e-12 * scale || norm(&w).is_nan() || !scale.is_finite()
}

/// Builds the solid bounded by the polygons (`None` for no polygons), with
/// the build's repair splitting edges and vertices where parts of the exact
/// result touch, so each part is a 2-manifold; returns how many were split.
pub(crate) fn build(polys: Polygons) -> Result<(Option<Solid>, [usize; 2]), BooleanError> {
    if polys.faces.is_empty() {
        return Ok((None, [0, 0]));
    }
    let soup = Soup::new(polys.points, polys.faces);
    // the split runs only where the exact result needs it
    let strict = BuildOptions {
        repair: false,
        ..BuildOptions::default()
    };
    match build_solid(&soup, &strict) {
        Ok((solid, _)) => Ok((Some(solid), [0, 0])),
        Err(SolidError::NonManifoldEdge { .. } | SolidError::NonManifoldVertex { .. }) => {
            match build_solid(&soup, &BuildOptions::default()) {
                Ok((solid, report)) => Ok((
                    Some(solid),
                    [report.repairs.split_edges, report.repairs.split_vertices],
                )),
                Err(e) => Err(BooleanError::NotSplittable(e)),
            }
        }
        // two faces of the result meeting at one of its vertices that is not a
        // corner of both: the exact result touches itself there (a vertex on
        // the inside of a face), which no split mends
        Err(SolidError::NotEmbedded { at, .. })
            if soup.points.iter().any(|p| p.to_string() == at) =>
        {
            Err(BooleanError::TouchesItself { at })
        }
        Err(e) => Err(BooleanError::Invalid(e)),
    }
}
