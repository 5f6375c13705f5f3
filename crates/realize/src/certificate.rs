//! Exact certificate of a convex realization.
//!
//! Given positions and faces (oriented counter-clockwise seen from outside),
//! the certificate checks exactly:
//! 1. every face is planar (all its vertices on the plane of its exact
//!    Newell normal; automatic for triangles) and non-degenerate;
//! 2. every edge is strictly convex: the vertices of each of its two faces
//!    that are not on the other face lie strictly beneath the other face's plane;
//! 3. every vertex lies strictly beneath every face plane it is not on
//!    (all pairs, with a floating-point filter and exact fallback);
//! 4. the edge graph of the faces equals the expected graph (same labels).
//!
//! Why 1–4 prove that the faces are exactly the facets of the convex hull
//! and its edge graph is the expected one: by 3 every face lies in a
//! supporting plane of `conv(V)` meeting `V` exactly in the face's vertices,
//! so it is (the boundary cycle of) a facet; distinct faces have distinct
//! planes (a vertex of one not on the other is strictly beneath it), so the
//! faces, which form a closed surface, are pairwise distinct facets, and a
//! closed surface made of facets is the whole boundary (a closed 2-manifold
//! inside the boundary sphere is all of it) — so there are no other facets.
//! Every face edge is the intersection of its two facets (2.), hence a
//! polytope edge; a facet with `k` vertices has at most `k` edges, so the
//! polytope edges are exactly the face edges, which by 4 form the expected graph.

use crate::triangulation::edge_key;
use std::collections::HashMap;
use steinitz_base::DisjointSets;
use steinitz_exact::construct::newell_plane;
use steinitz_exact::number::log2_abs;
use steinitz_exact::predicates::{side_sign, side_value};
use steinitz_exact::{Plane, Point, Sign};

/// The outcome of the exact checks.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Certificate {
    /// All checks passed: the result is a convex polyhedron with the input's graph.
    pub certified: bool,
    /// Every edge strictly convex (and every face planar and non-degenerate).
    pub strictly_convex_edges: bool,
    /// Every vertex strictly beneath every face plane it is not on.
    pub vertices_beneath: bool,
    /// The edge graph of the faces equals the input graph with the same labels.
    pub same_graph: bool,
    /// Human-readable details: counts, and the first violations found.
    pub details: Vec<String>,
}

/// Certificate plus the conditioning figures computed with it.
#[derive(Clone, Debug)]
pub struct Checked {
    /// The exact certificate.
    pub certificate: Certificate,
    /// Smallest distance of a vertex to the plane of a face adjacent to it
    /// across an edge, divided by the diameter (bounding-box diagonal); floating point.
    pub min_margin: f64,
    /// `log10` of the margin (finite even when `min_margin` underflows `f64`;
    /// −∞ when some vertex is not strictly beneath).
    pub min_margin_log10: f64,
    /// Largest bit size of the homogeneous integer coordinates.
    pub max_bits: usize,
}

/// `log2 |distance of p from plane|` and the sign of the side (from the exact
/// value; wide range, no overflow or underflow).
fn log2_distance(plane: &Plane, p: &Point) -> (f64, Sign) {
    let s = side_value(plane, p);
    // |s| / (w · sqrt(|n|²))
    let l = log2_abs(&s) - log2_abs(&p.homogeneous()[3]) - 0.5 * log2_abs(&plane.normal_norm2());
    (l, Sign::of(&s))
}

/// Runs all checks. `expected_edges` are `(a, b)` with `a < b`, sorted.
pub fn certify(pos: &[Point], faces: &[Vec<usize>], expected_edges: &[(usize, usize)]) -> Checked {
    let mut details = Vec::new();
    let max_bits = pos.iter().map(Point::max_bits).max().unwrap_or(0);
    // 4. graph
    let edge_faces = edge_faces(faces);
    let same_graph = same_graph(pos.len(), faces, &edge_faces, expected_edges, &mut details);
    // 1. planes and planarity
    let (planes, mut convex_edges) = face_planes(pos, faces, &mut details);
    // 2. edges, and the margin
    let mut min_log2 = f64::INFINITY;
    if same_graph {
        let bad_edges;
        (bad_edges, min_log2) = edge_sides(pos, faces, &edge_faces, &planes, &mut details);
        if bad_edges > 0 {
            convex_edges = false;
            details.push(format!("{bad_edges} non-convex edge sides"));
        }
    }
    // 3. all vertices beneath all face planes
    let beneath = if convex_edges && same_graph {
        vertices_beneath(pos, faces, &planes, &mut details)
    } else {
        details.push("vertex-beneath check skipped (edges or graph already fail)".into());
        false
    };
    let certified = same_graph && convex_edges && beneath;
    details.push(format!(
        "{} vertices, {} faces, {} edges checked exactly",
        pos.len(),
        faces.len(),
        edge_faces.len()
    ));
    Checked {
        certificate: Certificate {
            certified,
            strictly_convex_edges: convex_edges,
            vertices_beneath: beneath,
            same_graph,
            details,
        },
        min_margin: if min_log2.is_finite() {
            min_log2.exp2()
        } else {
            0.0
        },
        min_margin_log10: min_log2 * std::f64::consts::LOG10_2,
        max_bits,
    }
}

/// The faces on each edge (`(a, b)` with `a < b`), in face order.
fn edge_faces(faces: &[Vec<usize>]) -> HashMap<(usize, usize), Vec<usize>> {
    let mut edge_faces: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for (fi, f) in faces.iter().enumerate() {
        for i in 0..f.len() {
            edge_faces
                .entry(edge_key(f[i], f[(i + 1) % f.len()]))
                .or_default()
                .push(fi);
        }
    }
    edge_faces
}

/// Check 4: the faces' edges are the expected ones, each on two faces, and
/// the faces form a sphere ([`sphere_check`]); what fails goes to `details`.
fn same_graph(
    n: usize,
    faces: &[Vec<usize>],
    edge_faces: &HashMap<(usize, usize), Vec<usize>>,
    expected_edges: &[(usize, usize)],
    details: &mut Vec<String>,
) -> bool {
    let mut got: Vec<(usize, usize)> = edge_faces.keys().copied().collect();
    got.sort_unstable();
    let mut same_graph = got == expected_edges;
    if !same_graph {
        details.push(format!(
            "graph differs: faces have {} edges, input has {}",
            got.len(),
            expected_edges.len()
        ));
    }
    // the first such edge in sorted order, so that the finding does not depend on hashing
    if let Some(e) = got.iter().find(|e| edge_faces[*e].len() != 2) {
        same_graph = false;
        let n = edge_faces[e].len();
        details.push(format!("edge {}-{} lies on {n} faces", e.0, e.1));
    }
    if same_graph {
        if let Err(why) = sphere_check(n, faces, edge_faces.len()) {
            same_graph = false;
            details.push(why);
        }
    }
    same_graph
}

/// Check 1: the exact plane of every face ([`newell_plane`]; `None` for a
/// degenerate face), and whether every face is planar and non-degenerate.
fn face_planes(
    pos: &[Point],
    faces: &[Vec<usize>],
    details: &mut Vec<String>,
) -> (Vec<Option<Plane>>, bool) {
    let mut planes = Vec::with_capacity(faces.len());
    let mut ok = true;
    for (fi, f) in faces.iter().enumerate() {
        let plane = newell_plane(pos, f);
        if let Some(p) = &plane {
            if f.len() > 3 && f.iter().any(|&v| side_sign(p, &pos[v]) != Sign::Zero) {
                ok = false;
                details.push(format!("face {fi} is not planar"));
            }
        } else {
            ok = false;
            details.push(format!("face {fi} is degenerate (collinear or zero area)"));
        }
        planes.push(plane);
    }
    (planes, ok)
}

/// Check 2: for every edge and each of its faces, the vertices of the other
/// face not on it strictly beneath its plane. Returns the number of
/// violations and `log2` of the smallest margin (distance over diameter;
/// `−∞` when some vertex is not strictly beneath).
fn edge_sides(
    pos: &[Point],
    faces: &[Vec<usize>],
    edge_faces: &HashMap<(usize, usize), Vec<usize>>,
    planes: &[Option<Plane>],
    details: &mut Vec<String>,
) -> (usize, f64) {
    let (lo, hi) = bbox(pos);
    let diam = steinitz_base::vec3::norm(steinitz_base::vec3::sub(hi, lo));
    let mut min_log2 = f64::INFINITY;
    let mut bad_edges = 0usize;
    for (e, fs) in edge_faces {
        for (x, y) in [(fs[0], fs[1]), (fs[1], fs[0])] {
            let Some(px) = &planes[x] else { continue };
            for &q in &faces[y] {
                if faces[x].contains(&q) {
                    continue;
                }
                if side_sign(px, &pos[q]) != Sign::Negative {
                    if bad_edges < 5 {
                        details.push(format!(
                            "edge {}-{} is not strictly convex: vertex {q} is not beneath face {x}",
                            e.0, e.1
                        ));
                    }
                    bad_edges += 1;
                }
                let (l, sg) = log2_distance(px, &pos[q]);
                let m = if sg == Sign::Negative {
                    l - diam.log2()
                } else {
                    f64::NEG_INFINITY
                };
                min_log2 = min_log2.min(m);
            }
        }
    }
    (bad_edges, min_log2)
}

/// Check 3, once 1, 2 and 4 hold: all vertices beneath all face planes, by
/// local strict convexity at every vertex star ([`star_violations`]), plus
/// (small inputs) the direct all-pairs check.
fn vertices_beneath(
    pos: &[Point],
    faces: &[Vec<usize>],
    planes: &[Option<Plane>],
    details: &mut Vec<String>,
) -> bool {
    let bad = star_violations(pos, faces, planes, details);
    if bad > 0 {
        details.push(format!("{bad} vertex-star violations"));
        return false;
    }
    details.push(
        "every vertex star strictly convex: all vertices beneath all face planes by the local-to-global theorem".into(),
    );
    if (pos.len() as u64) * (faces.len() as u64) <= FULL_CHECK_LIMIT {
        let bad = all_pairs_violations(pos, faces, planes, details);
        if bad > 0 {
            details.push(format!("{bad} vertex-face pairs not strictly beneath"));
            return false;
        }
        details.push("all vertex-face pairs checked directly".into());
    }
    true
}

/// The faces must form one closed oriented surface of genus 0 with disk-like
/// vertex neighbourhoods (so the local-to-global theorem applies).
fn sphere_check(n: usize, faces: &[Vec<usize>], edges: usize) -> Result<(), String> {
    let mut corners: Vec<Vec<(usize, usize)>> = vec![Vec::new(); n];
    for f in faces {
        let k = f.len();
        for i in 0..k {
            corners[f[i]].push((f[(i + k - 1) % k], f[(i + 1) % k]));
        }
    }
    for (v, cs) in corners.iter().enumerate() {
        if cs.is_empty() {
            return Err(format!("vertex {v} is on no face"));
        }
        let next: HashMap<usize, usize> = cs.iter().map(|&(a, b)| (a, b)).collect();
        if next.len() != cs.len() {
            return Err(format!("vertex {v}: inconsistent orientation around it"));
        }
        let start = cs[0].0;
        let mut cur = start;
        let mut len = 0;
        loop {
            cur = match next.get(&cur) {
                Some(&c) => c,
                None => return Err(format!("vertex {v}: its faces do not close up")),
            };
            len += 1;
            if cur == start || len > cs.len() {
                break;
            }
        }
        if len != cs.len() {
            return Err(format!("vertex {v} is pinched (several fans of faces)"));
        }
    }
    let mut sets = DisjointSets::<usize>::new(n);
    for f in faces {
        for w in f.windows(2) {
            sets.union(w[0], w[1]);
        }
    }
    let comps = sets.count();
    if comps != 1 {
        return Err(format!("the faces form {comps} separate surfaces"));
    }
    let euler = n as i64 - edges as i64 + faces.len() as i64;
    if euler != 2 {
        return Err(format!("Euler characteristic {euler}, not a sphere"));
    }
    Ok(())
}

/// Inputs with at most this many vertex–face pairs also get the direct
/// all-pairs check (the local check alone is already a proof).
pub const FULL_CHECK_LIMIT: u64 = 4_000_000;

/// Local strict convexity at every vertex `v`: every vertex of the faces
/// around `v` that is not on a face `F` around `v` lies strictly beneath `F`.
/// Then each face at `v` is a facet of `Q_v = conv(v ∪ star vertices)` and
/// the faces at `v` are *all* the facets of `Q_v` at `v` (a cycle of facets
/// around a vertex of a polytope is the whole cycle), so the surface near
/// `v` is the boundary of `Q_v` near `v`: the surface is a locally strictly
/// convex immersed closed surface. By van Heijenoort's theorem (J. van
/// Heijenoort, *On locally convex manifolds*, Comm. Pure Appl. Math. 5
/// (1952) 223–242: a complete connected locally convex hypersurface immersed
/// in ℝⁿ, n ≥ 3, strictly convex at some point, bounds a convex body) it is
/// the boundary of a convex body, whose facets are exactly the faces, each
/// supporting with every other vertex strictly beneath (strictness at the
/// stars excludes coplanar neighbours). Returns the number of violations.
fn star_violations(
    pos: &[Point],
    faces: &[Vec<usize>],
    planes: &[Option<Plane>],
    details: &mut Vec<String>,
) -> usize {
    let mut around: Vec<Vec<usize>> = vec![Vec::new(); pos.len()];
    for (fi, f) in faces.iter().enumerate() {
        for &v in f {
            around[v].push(fi);
        }
    }
    let mut bad = 0;
    let mut star: Vec<usize> = Vec::new();
    for (v, fs) in around.iter().enumerate() {
        star.clear();
        for &f in fs {
            star.extend(faces[f].iter().copied());
        }
        star.sort_unstable();
        star.dedup();
        for &f in fs {
            let p = planes[f].as_ref().expect("checked");
            for &q in &star {
                if faces[f].contains(&q) {
                    continue;
                }
                if side_sign(p, &pos[q]) != Sign::Negative {
                    if bad < 5 {
                        details.push(format!(
                            "vertex {q} is not strictly beneath face {f} (star of vertex {v})"
                        ));
                    }
                    bad += 1;
                }
            }
        }
    }
    bad
}

/// The direct check: every vertex not on a face strictly beneath its plane.
fn all_pairs_violations(
    pos: &[Point],
    faces: &[Vec<usize>],
    planes: &[Option<Plane>],
    details: &mut Vec<String>,
) -> usize {
    let mut bad = 0;
    for (fi, f) in faces.iter().enumerate() {
        let p = planes[fi].as_ref().expect("checked");
        for (v, q) in pos.iter().enumerate() {
            if side_sign(p, q) == Sign::Negative || f.contains(&v) {
                continue;
            }
            if bad < 5 {
                details.push(format!("vertex {v} is not strictly beneath face {fi}"));
            }
            bad += 1;
        }
    }
    bad
}

fn bbox(pos: &[Point]) -> ([f64; 3], [f64; 3]) {
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for p in pos {
        let c = p.to_f64();
        for i in 0..3 {
            lo[i] = lo[i].min(c[i]);
            hi[i] = hi[i].max(c[i]);
        }
    }
    (lo, hi)
}
