//! The morph itself: overlay, induced positions, interpolation.

use std::time::{Duration, Instant};

use crate::error::MorphError;
use crate::induce::{induce, SurfacePoint};
use crate::overlay::{self, Along, MergedEdge, Origin};
use crate::shape::Shape;
use crate::sphere::{det_sign, Centred};
use crate::topology::Topology;
use crate::walk::{trace, Special};
use steinitz_exact::Sign;

/// How vertices travel from A (t = 0) to B (t = 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Schedule {
    /// `p(t) = (1 − t) a + t b`: constant speed.
    #[default]
    Linear,
    /// The same path with smoothstep timing `s = 3t² − 2t³`: every vertex
    /// starts and stops with zero speed (ease in, ease out).
    Smooth,
}

impl Schedule {
    /// The interpolation weight of B at time `t` (clamped to `0..=1`);
    /// exactly 0 at `t = 0` and exactly 1 at `t = 1`.
    pub fn weight(self, t: f64) -> f64 {
        let t = if t.is_nan() { 0.0 } else { t.clamp(0.0, 1.0) };
        match self {
            Schedule::Linear => t,
            Schedule::Smooth => t * t * (3.0 - 2.0 * t),
        }
    }
}

/// How long each phase took.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PhaseTimes {
    /// Convex realization of both inputs (zero when they came realized).
    pub realize: Duration,
    /// Centring, exact overlay and merged map.
    pub overlay: Duration,
    /// Barycentric induction onto both solids.
    pub induce: Duration,
}

/// Sizes of the inputs and of the merged mesh.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct MorphStats {
    /// Vertices of A.
    pub vertices_a: usize,
    /// Vertices of B.
    pub vertices_b: usize,
    /// Triangles of A.
    pub triangles_a: usize,
    /// Triangles of B.
    pub triangles_b: usize,
    /// Vertices of the merged mesh (`vertices_a + vertices_b + crossings`).
    pub merged_vertices: usize,
    /// Edges of the merged graph (pieces of A's and B's edges).
    pub merged_edges: usize,
    /// Faces of the merged map (convex polygons with at most six sides).
    pub merged_polygons: usize,
    /// Triangles of the merged mesh.
    pub merged_triangles: usize,
    /// Crossings of an A edge with a B edge.
    pub crossings: usize,
    /// Exact rotations of B tried until the overlay was in general position (≥ 1).
    pub rotation_tries: usize,
    /// Phase timings.
    pub times: PhaseTimes,
}

impl std::fmt::Display for MorphStats {
    /// One line: the inputs' sizes against the merged mesh's.
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "A: {} vertices, {} triangles; B: {} vertices, {} triangles; merged: {} vertices ({} + {} + {} crossings), {} edges, {} faces, {} triangles",
            self.vertices_a,
            self.triangles_a,
            self.vertices_b,
            self.triangles_b,
            self.merged_vertices,
            self.vertices_a,
            self.vertices_b,
            self.crossings,
            self.merged_edges,
            self.merged_polygons,
            self.merged_triangles
        )
    }
}

/// A morph between two genus-0 solids over one merged mesh.
#[derive(Debug, Clone)]
pub struct Morph {
    /// Triangles of the merged mesh, counter-clockwise seen from outside.
    pub merged_faces: Vec<[usize; 3]>,
    /// The merged map's faces before triangulation.
    pub merged_polygons: Vec<Vec<usize>>,
    /// Per merged polygon: the triangle of A and the triangle of B it lies in.
    pub polygon_triangles: Vec<[usize; 2]>,
    /// Per merged triangle: the merged polygon it comes from.
    pub triangle_polygon: Vec<usize>,
    /// The merged graph's edges, each a piece of an edge of A or of B.
    pub merged_edges: Vec<MergedEdge>,
    /// Per merged edge: whether the input edge it is a piece of is a crease
    /// of its solid (its two triangles are not coplanar; decided in floating
    /// point, for pictures only).
    pub creases: Vec<bool>,
    /// What each merged vertex is (a vertex of A, of B, or a crossing).
    pub origins: Vec<Origin>,
    /// The point of A each merged vertex stands for.
    pub on_a: Vec<SurfacePoint>,
    /// The point of B each merged vertex stands for.
    pub on_b: Vec<SurfacePoint>,
    /// Merged vertex positions at shape A (`on_a` evaluated on A).
    pub positions_a: Vec<[f64; 3]>,
    /// Merged vertex positions at shape B (`on_b` evaluated on B).
    pub positions_b: Vec<[f64; 3]>,
    /// Merged vertex positions on A's convex shape, centred (for checks).
    pub convex_a: Vec<[f64; 3]>,
    /// Merged vertex positions on B's convex shape, centred and rotated like the overlay (for checks).
    pub convex_b: Vec<[f64; 3]>,
    /// A's triangles (the corners of `on_a` face points).
    pub triangles_a: Vec<[usize; 3]>,
    /// B's triangles (the corners of `on_b` face points).
    pub triangles_b: Vec<[usize; 3]>,
    /// The schedule the file and picture writers use.
    pub schedule: Schedule,
    /// Sizes and timings.
    pub stats: MorphStats,
}

/// Exact rotations of B tried in turn until the overlay is in general position.
const ROTATIONS: [[i64; 4]; 8] = [
    [1, 0, 0, 0],
    [7, 2, 3, 1],
    [11, -3, 5, 2],
    [13, 4, -1, 6],
    [17, 5, 7, -3],
    [19, -6, 2, 9],
    [23, 8, -7, 4],
    [29, 3, 11, -10],
];

/// One overlay attempt: clearance, tries so far, rotated B, merged map, induced points.
type Candidate = (
    f64,
    usize,
    Centred,
    overlay::Overlay,
    Vec<SurfacePoint>,
    Vec<SurfacePoint>,
);

/// Wanted smallest edge parameter / barycentric weight of a merged vertex:
/// below it, merged vertices nearly coincide with input vertices (thin
/// triangles in the frames), and the next rotation is tried.
const CLEARANCE: f64 = 1e-6;

/// The smallest distance of a merged vertex from the input vertices, in
/// edge parameter or barycentric weight (1 when there is none).
fn clearance(points: &[SurfacePoint]) -> f64 {
    points
        .iter()
        .map(|p| match *p {
            SurfacePoint::Vertex(_) => 1.0,
            SurfacePoint::Edge { t, .. } => t.min(1.0 - t),
            SurfacePoint::Face { bary, .. } => bary.iter().copied().fold(1.0, f64::min),
        })
        .fold(1.0, f64::min)
}

/// Which triangles hold a vertex, an edge point or a face point.
struct Holders<'a> {
    topo: &'a Topology,
    around: Vec<Vec<usize>>,
}

impl<'a> Holders<'a> {
    fn new(topo: &'a Topology) -> Holders<'a> {
        let mut around = vec![Vec::new(); topo.rotation.len()];
        for (f, t) in topo.triangles.iter().enumerate() {
            for &v in t {
                around[v].push(f);
            }
        }
        Holders { topo, around }
    }

    fn of(&self, p: SurfacePoint) -> Vec<usize> {
        match p {
            SurfacePoint::Vertex(i) => self.around[i].clone(),
            SurfacePoint::Edge { ends, .. } => self.around[ends[0]]
                .iter()
                .copied()
                .filter(|f| self.topo.triangles[*f].contains(&ends[1]))
                .collect(),
            SurfacePoint::Face { triangle, .. } => vec![triangle],
        }
    }

    /// The one triangle holding all the points, if there is exactly one.
    fn common(&self, mut points: impl Iterator<Item = SurfacePoint>) -> Option<usize> {
        let mut set = self.of(points.next()?);
        for p in points {
            let other = self.of(p);
            set.retain(|f| other.contains(f));
        }
        (set.len() == 1).then(|| set[0])
    }
}

/// Per edge of a solid: whether its two triangles are not coplanar (the
/// angle between their normals exceeds about 0.06°).
fn creases(pos: &[[f64; 3]], topo: &Topology) -> Vec<bool> {
    let normal = |t: [usize; 3]| {
        let [a, b, c] = t.map(|i| pos[i]);
        let (u, v) = (
            [0, 1, 2].map(|k| b[k] - a[k]),
            [0, 1, 2].map(|k| c[k] - a[k]),
        );
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        let l = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
        n.map(|x| x / l)
    };
    let normals: Vec<[f64; 3]> = topo.triangles.iter().map(|&t| normal(t)).collect();
    let mut crease = vec![true; topo.edges.len()];
    for (f, t) in topo.triangles.iter().enumerate() {
        for k in 0..3 {
            let g = topo.across[f][k];
            let (n, m) = (normals[f], normals[g]);
            let c = n[0] * m[0] + n[1] * m[1] + n[2] * m[2];
            if c > 1.0 - 5e-7 {
                crease[topo.side_edge[f][k]] = false;
            }
        }
        let _ = t;
    }
    crease
}

fn bad(shape: &Shape, reason: String) -> MorphError {
    MorphError::BadSurface {
        name: shape.name.clone(),
        reason,
    }
}

/// Checks a shape and centres its convex realization.
fn prepare(shape: &Shape) -> Result<(Topology, Centred), MorphError> {
    if shape.original.len() != shape.convex.len() {
        return Err(bad(
            shape,
            format!(
                "{} original vertices but {} convex ones",
                shape.original.len(),
                shape.convex.len()
            ),
        ));
    }
    if let Some(v) = shape
        .original
        .iter()
        .position(|p| p.iter().any(|x| !x.is_finite()))
    {
        return Err(bad(shape, format!("vertex {v} is not finite")));
    }
    let topo = Topology::new(shape.original.len(), &shape.triangles).map_err(|r| bad(shape, r))?;
    let mut centred = Centred::new(&shape.convex);
    let sign = |c: &Centred, t: &[usize; 3]| det_sign(&c.dir[t[0]], &c.dir[t[1]], &c.dir[t[2]]);
    // A realization that is a mirror image of the solid (every triangle seen
    // clockwise) is mirrored back, so both ends of the morph keep their orientation.
    if topo
        .triangles
        .iter()
        .all(|t| sign(&centred, t) == Sign::Negative)
    {
        centred = centred.mirrored();
    }
    for (f, t) in topo.triangles.iter().enumerate() {
        if sign(&centred, t) != Sign::Positive {
            return Err(MorphError::NotStarShaped {
                name: shape.name.clone(),
                face: f,
                vertices: *t,
            });
        }
    }
    Ok((topo, centred))
}

/// Tries the rotations of B in turn: the first in general position whose
/// merged vertices keep a clearance of [`CLEARANCE`] from the vertices they
/// are nearest to (in edge parameter or barycentric weight) wins; if none
/// does, the clearest one. Also returns the time spent inducing.
fn best_overlay(
    (ca, ta): (&Centred, &Topology),
    (cb0, tb): (&Centred, &Topology),
) -> Result<(Candidate, Duration), MorphError> {
    let mut best: Option<Candidate> = None;
    let mut induce_time = Duration::ZERO;
    for (tries, q) in ROTATIONS.iter().enumerate() {
        let cb = if tries == 0 {
            cb0.clone()
        } else {
            cb0.rotated(*q)
        };
        let b_in_a = match trace(&cb, tb, ca, ta) {
            Err(Special) => continue,
            Ok(r) => r.map_err(MorphError::Internal)?,
        };
        let a_in_b = match trace(ca, ta, &cb, tb) {
            Err(Special) => continue,
            Ok(r) => r.map_err(MorphError::Internal)?,
        };
        let map =
            overlay::build((ca, ta), (&cb, tb), &b_in_a, &a_in_b).map_err(MorphError::Internal)?;
        let t0 = Instant::now();
        let (on_a, on_b) = induce(&map, (ca, ta), (&cb, tb));
        induce_time += t0.elapsed();
        let c = clearance(&on_a).min(clearance(&on_b));
        if best.as_ref().is_none_or(|b| c > b.0) {
            best = Some((c, tries + 1, cb, map, on_a, on_b));
        }
        if c >= CLEARANCE {
            break;
        }
    }
    let best = best.ok_or(MorphError::Degenerate {
        tries: ROTATIONS.len(),
    })?;
    Ok((best, induce_time))
}

/// The merged polygons fanned into triangles, and per triangle its polygon.
fn fan_triangles(polygons: &[Vec<usize>]) -> (Vec<[usize; 3]>, Vec<usize>) {
    let mut triangles = Vec::new();
    let mut triangle_polygon = Vec::new();
    for (k, p) in polygons.iter().enumerate() {
        for i in 1..p.len() - 1 {
            triangles.push([p[0], p[i], p[i + 1]]);
            triangle_polygon.push(k);
        }
    }
    (triangles, triangle_polygon)
}

/// Per merged polygon: the triangle of A and the triangle of B that hold
/// all its vertices.
fn polygon_triangles(
    polygons: &[Vec<usize>],
    (on_a, ta): (&[SurfacePoint], &Topology),
    (on_b, tb): (&[SurfacePoint], &Topology),
) -> Result<Vec<[usize; 2]>, MorphError> {
    let holder_a = Holders::new(ta);
    let holder_b = Holders::new(tb);
    polygons
        .iter()
        .map(|p| {
            let a = holder_a.common(p.iter().map(|&v| on_a[v]));
            let b = holder_b.common(p.iter().map(|&v| on_b[v]));
            a.zip(b).map(|(a, b)| [a, b]).ok_or_else(|| {
                MorphError::Internal(format!(
                    "merged polygon {p:?} lies in no single input triangle"
                ))
            })
        })
        .collect()
}

/// Morphs `a` into `b`, both given with their convex realizations.
pub fn morph_shapes(a: &Shape, b: &Shape) -> Result<Morph, MorphError> {
    let start = Instant::now();
    let (ta, ca) = prepare(a)?;
    let (tb, cb0) = prepare(b)?;
    let ((_, tries, cb, map, on_a, on_b), induce_time) = best_overlay((&ca, &ta), (&cb0, &tb))?;
    let overlay_time = start.elapsed().saturating_sub(induce_time);
    let start = Instant::now();
    let eval = |pts: &[SurfacePoint], pos: &[[f64; 3]], tris: &[[usize; 3]]| -> Vec<[f64; 3]> {
        pts.iter().map(|p| p.evaluate(pos, tris)).collect()
    };
    let centred_a: Vec<[f64; 3]> = (0..ca.vec.len()).map(|i| ca.position_f64(i)).collect();
    let centred_b: Vec<[f64; 3]> = (0..cb.vec.len()).map(|i| cb.position_f64(i)).collect();
    let positions_a = eval(&on_a, &a.original, &ta.triangles);
    let positions_b = eval(&on_b, &b.original, &tb.triangles);
    let convex_a = eval(&on_a, &centred_a, &ta.triangles);
    let convex_b = eval(&on_b, &centred_b, &tb.triangles);
    let (merged_faces, triangle_polygon) = fan_triangles(&map.polygons);
    let polygon_triangles = polygon_triangles(&map.polygons, (&on_a, &ta), (&on_b, &tb))?;
    let induce_time = induce_time + start.elapsed();
    let stats = MorphStats {
        vertices_a: a.original.len(),
        vertices_b: b.original.len(),
        triangles_a: ta.triangles.len(),
        triangles_b: tb.triangles.len(),
        merged_vertices: map.origins.len(),
        merged_edges: map.edges.len(),
        merged_polygons: map.polygons.len(),
        merged_triangles: merged_faces.len(),
        crossings: map.crossings,
        rotation_tries: tries,
        times: PhaseTimes {
            realize: Duration::ZERO,
            overlay: overlay_time,
            induce: induce_time,
        },
    };
    let crease_a = creases(&a.original, &ta);
    let crease_b = creases(&b.original, &tb);
    let creases = map
        .edges
        .iter()
        .map(|e| match e.along {
            Along::A(k) => crease_a[ta.edge_id(k[0], k[1]).expect("A edge")],
            Along::B(k) => crease_b[tb.edge_id(k[0], k[1]).expect("B edge")],
        })
        .collect();
    Ok(Morph {
        creases,
        polygon_triangles,
        triangle_polygon,
        merged_faces,
        merged_polygons: map.polygons,
        merged_edges: map.edges,
        origins: map.origins,
        on_a,
        on_b,
        positions_a,
        positions_b,
        convex_a,
        convex_b,
        triangles_a: ta.triangles,
        triangles_b: tb.triangles,
        schedule: Schedule::Linear,
        stats,
    })
}

impl Morph {
    /// Merged vertex positions at time `t` (0 = A, 1 = B, clamped): each
    /// vertex at `(1 − s) a + s b` with `s = schedule.weight(t)`, so frame 0
    /// is exactly `positions_a` and frame 1 exactly `positions_b`.
    pub fn frame(&self, t: f64, schedule: Schedule) -> Vec<[f64; 3]> {
        let s = schedule.weight(t);
        self.positions_a
            .iter()
            .zip(&self.positions_b)
            .map(|(a, b)| [0, 1, 2].map(|k| (1.0 - s) * a[k] + s * b[k]))
            .collect()
    }

    /// The times of `n` evenly spaced frames from 0 to 1 (`n ≥ 2`).
    pub fn frame_times(n: usize) -> Vec<f64> {
        let n = n.max(2);
        (0..n).map(|k| k as f64 / (n - 1) as f64).collect()
    }
}
