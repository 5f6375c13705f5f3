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
use steinitz_exact::predicates::side_sign;
use steinitz_exact::{plane_through, Plane, Point, Rational, Sign};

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

/// The exact oriented plane of a face (Newell normal for polygons).
pub(crate) fn face_plane(pos: &[Point], f: &[usize]) -> Option<Plane> {
    if f.len() == 3 {
        return plane_through(&pos[f[0]], &pos[f[1]], &pos[f[2]]);
    }
    let c: Vec<[Rational; 3]> = f.iter().map(|&v| pos[v].coords()).collect();
    let mut n = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
    for i in 0..c.len() {
        let (a, b) = (&c[i], &c[(i + 1) % c.len()]);
        n[0] += &a[1] * &b[2] - &a[2] * &b[1];
        n[1] += &a[2] * &b[0] - &a[0] * &b[2];
        n[2] += &a[0] * &b[1] - &a[1] * &b[0];
    }
    let d = &n[0] * &c[0][0] + &n[1] * &c[0][1] + &n[2] * &c[0][2];
    Plane::from_rationals(&n, &d)
}

/// `log2 |distance of p from plane|` and the sign of the side (from the exact
/// value; wide range, no overflow or underflow).
fn log2_distance(plane: &Plane, p: &Point) -> (f64, Sign) {
    let c = plane.coefficients();
    let h = p.homogeneous();
    let s = &c[0] * &h[0] + &c[1] * &h[1] + &c[2] * &h[2] - &c[3] * &h[3];
    let sign = Sign::of(&s);
    let n2 = &c[0] * &c[0] + &c[1] * &c[1] + &c[2] * &c[2];
    // |s| / (w · sqrt(n2))
    let l = log2_int(&s) - log2_int(&h[3]) - 0.5 * log2_int(&n2);
    (l, sign)
}

/// `log2 |v|` of a nonzero integer (−∞ for zero), accurate to ~1e-15 relative.
fn log2_int(v: &steinitz_exact::Int) -> f64 {
    let b = steinitz_exact::number::bits(v);
    if b == 0 {
        return f64::NEG_INFINITY;
    }
    let shift = b.saturating_sub(60);
    let top = steinitz_exact::number::abs(v) >> shift;
    steinitz_exact::number::to_f64(&top).log2() + shift as f64
}

/// Runs all checks. `expected_edges` are `(a, b)` with `a < b`, sorted.
pub fn certify(pos: &[Point], faces: &[Vec<usize>], expected_edges: &[(usize, usize)]) -> Checked {
    let mut details = Vec::new();
    let max_bits = pos.iter().map(Point::max_bits).max().unwrap_or(0);
    // 4. graph
    let mut edge_faces: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for (fi, f) in faces.iter().enumerate() {
        for i in 0..f.len() {
            edge_faces
                .entry(edge_key(f[i], f[(i + 1) % f.len()]))
                .or_default()
                .push(fi);
        }
    }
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
        if let Err(why) = sphere_check(pos.len(), faces, edge_faces.len()) {
            same_graph = false;
            details.push(why);
        }
    }
    // 1. planes and planarity
    let mut planes = Vec::with_capacity(faces.len());
    let mut convex_edges = true;
    for (fi, f) in faces.iter().enumerate() {
        match face_plane(pos, f) {
            Some(p) => {
                if f.len() > 3 && f.iter().any(|&v| side_sign(&p, &pos[v]) != Sign::Zero) {
                    convex_edges = false;
                    details.push(format!("face {fi} is not planar"));
                }
                planes.push(Some(p));
            }
            None => {
                convex_edges = false;
                details.push(format!("face {fi} is degenerate (collinear or zero area)"));
                planes.push(None);
            }
        }
    }
    // 2. edges, and the margin
    let (lo, hi) = bbox(pos);
    let diam = steinitz_base::vec3::norm(steinitz_base::vec3::sub(hi, lo));
    let mut min_log2 = f64::INFINITY;
    let mut bad_edges = 0usize;
    if same_graph {
        for (e, fs) in &edge_faces {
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
    }
    if bad_edges > 0 {
        convex_edges = false;
        details.push(format!("{bad_edges} non-convex edge sides"));
    }
    // 3. all vertices beneath all face planes: local strict convexity at
    // every vertex star, plus (small inputs) the direct all-pairs check
    let mut beneath = convex_edges && same_graph;
    if beneath {
        let bad = star_violations(pos, faces, &planes, &mut details);
        if bad > 0 {
            beneath = false;
            details.push(format!("{bad} vertex-star violations"));
        } else {
            details.push(
                "every vertex star strictly convex: all vertices beneath all face planes by the local-to-global theorem".into(),
            );
        }
        if beneath && (pos.len() as u64) * (faces.len() as u64) <= FULL_CHECK_LIMIT {
            let bad = all_pairs_violations(pos, faces, &planes, &mut details);
            if bad > 0 {
                beneath = false;
                details.push(format!("{bad} vertex-face pairs not strictly beneath"));
            } else {
                details.push("all vertex-face pairs checked directly".into());
            }
        }
    } else {
        details.push("vertex-beneath check skipped (edges or graph already fail)".into());
    }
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
