//! Inducing the merged map back onto both solids: every merged vertex gets
//! the point of A (and of B) it stands for, as a vertex, a point on an edge
//! or barycentric coordinates in a triangle. The coordinates are exact
//! rationals (from the central projection onto the convex shape) rounded to
//! `f64` once.

use crate::overlay::{Origin, Overlay};
use crate::sphere::{cross, det_exact, dot, ratio_f64, Centred};
use crate::topology::Topology;
use steinitz_exact::Int;

/// A point on a triangulated surface, in terms of its vertices.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SurfacePoint {
    /// Exactly vertex `i`.
    Vertex(usize),
    /// `(1 − t) · ends[0] + t · ends[1]` on the edge `ends`, `0 < t < 1`.
    Edge {
        /// The edge `[u, v]`, `u < v`.
        ends: [usize; 2],
        /// The parameter along it.
        t: f64,
    },
    /// `Σ bary[k] · corner k` in triangle `triangle` (all `bary[k] > 0`, sum 1).
    Face {
        /// The triangle index.
        triangle: usize,
        /// Barycentric coordinates of its corners, in the triangle's order.
        bary: [f64; 3],
    },
}

impl SurfacePoint {
    /// The position of the point on a surface with these vertex positions
    /// (`triangles` gives the corners of `Face` points).
    pub fn evaluate(&self, positions: &[[f64; 3]], triangles: &[[usize; 3]]) -> [f64; 3] {
        match *self {
            SurfacePoint::Vertex(i) => positions[i],
            SurfacePoint::Edge { ends, t } => {
                let (p, q) = (positions[ends[0]], positions[ends[1]]);
                [0, 1, 2].map(|k| (1.0 - t) * p[k] + t * q[k])
            }
            SurfacePoint::Face { triangle, bary } => {
                let c = triangles[triangle].map(|i| positions[i]);
                [0, 1, 2].map(|k| bary[0] * c[0][k] + bary[1] * c[1][k] + bary[2] * c[2][k])
            }
        }
    }
}

/// Barycentric coordinates of the point where the ray along `x` meets the
/// plane of triangle `t` of the centred shape `c` (`x` inside the cone).
fn barycentric(c: &Centred, t: [usize; 3], x: &[Int; 3]) -> [f64; 3] {
    let [p, q, r] = t.map(|i| &c.vec[i]);
    let raw = [det_exact(x, q, r), det_exact(p, x, r), det_exact(p, q, x)];
    // Cramer gives x = Σ raw_k · dir_k / det; dir_k = scale_k · position_k.
    let weights: Vec<Int> = raw.iter().zip(t).map(|(v, i)| v * &c.scale[i]).collect();
    let sum = &weights[0] + &weights[1] + &weights[2];
    [0, 1, 2].map(|k| ratio_f64(&weights[k], &sum))
}

/// The parameter `t` of the point of edge `[p, q]` of the centred shape `c`
/// that lies on the plane through the origin with normal `m`.
fn edge_parameter(c: &Centred, e: [usize; 2], m: &[Int; 3]) -> f64 {
    let mp = dot(m, &c.vec[e[0]]) * &c.scale[e[1]];
    let mq = dot(m, &c.vec[e[1]]) * &c.scale[e[0]];
    let den = &mp - &mq;
    ratio_f64(&mp, &den)
}

/// The points of A and of B each merged vertex stands for.
pub fn induce(
    overlay: &Overlay,
    a: (&Centred, &Topology),
    b: (&Centred, &Topology),
) -> (Vec<SurfacePoint>, Vec<SurfacePoint>) {
    let (ca, ta) = a;
    let (cb, tb) = b;
    let mut on_a = Vec::with_capacity(overlay.origins.len());
    let mut on_b = Vec::with_capacity(overlay.origins.len());
    for (v, origin) in overlay.origins.iter().enumerate() {
        match *origin {
            Origin::VertexA(i) => {
                let g = overlay.located_in[v].expect("A vertices are located in B");
                on_a.push(SurfacePoint::Vertex(i));
                on_b.push(SurfacePoint::Face {
                    triangle: g,
                    bary: barycentric(cb, tb.triangles[g], &ca.vec[i]),
                });
            }
            Origin::VertexB(j) => {
                let f = overlay.located_in[v].expect("B vertices are located in A");
                on_a.push(SurfacePoint::Face {
                    triangle: f,
                    bary: barycentric(ca, ta.triangles[f], &cb.vec[j]),
                });
                on_b.push(SurfacePoint::Vertex(j));
            }
            Origin::Crossing { edge_a, edge_b } => {
                let m = cross(&cb.vec[edge_b[0]], &cb.vec[edge_b[1]]);
                let n = cross(&ca.vec[edge_a[0]], &ca.vec[edge_a[1]]);
                on_a.push(SurfacePoint::Edge {
                    ends: edge_a,
                    t: edge_parameter(ca, edge_a, &m),
                });
                on_b.push(SurfacePoint::Edge {
                    ends: edge_b,
                    t: edge_parameter(cb, edge_b, &n),
                });
            }
        }
    }
    (on_a, on_b)
}
