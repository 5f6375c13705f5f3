//! What the vision tests share: solids, scenes and the check that extracted
//! segments lie on predicted edges.

#![allow(dead_code)]

use steinitz_exact::{AffineMap, Rational};
use steinitz_solid::motion::ApplyToSolid;
use steinitz_solid::{primitives, Solid};
use steinitz_vision::visible::VisibleEdge;
use steinitz_vision::Segment;

/// The box `[−w/2, w/2]² × [0, h]` in mm, resting on its model `z = 0`.
pub fn box_solid(w: i64, h: i64) -> Solid {
    let q = Rational::from;
    primitives::cuboid(
        [q(-w) / q(2), q(-w) / q(2), q(0)],
        [q(w) / q(2), q(w) / q(2), q(h)],
    )
    .unwrap()
}

/// A solid scaled by `s` about the model origin.
pub fn scaled(solid: &Solid, s: i64) -> Solid {
    AffineMap::scaling(Rational::from(s))
        .apply_to_solid(solid)
        .unwrap()
}

/// How an extracted segment lies against a predicted edge: the larger
/// perpendicular distance of its ends from the edge's image line, and how
/// far its ends reach beyond the edge's ends along it.
pub fn fit(s: &Segment, e: &VisibleEdge) -> (f64, f64) {
    let p = Segment {
        a: e.image[0],
        b: e.image[1],
    };
    let d = p.line_distance(s.a).abs().max(p.line_distance(s.b).abs());
    let (ta, tb) = (p.along(s.a), p.along(s.b));
    let beyond = (-ta.min(tb)).max(ta.max(tb) - p.length()).max(0.0);
    (d, beyond)
}

/// The predicted edge an extracted segment lies on best.
pub fn best_edge<'a>(s: &Segment, edges: &'a [VisibleEdge]) -> Option<(&'a VisibleEdge, f64, f64)> {
    edges
        .iter()
        .map(|e| {
            let (d, beyond) = fit(s, e);
            (e, d, beyond)
        })
        .min_by(|a, b| (a.1 + a.2).total_cmp(&(b.1 + b.2)))
}

/// The fraction of a predicted edge covered by the segments lying on it to
/// within `tol` pixels.
pub fn coverage(e: &VisibleEdge, segs: &[Segment], tol: f64) -> f64 {
    let p = Segment {
        a: e.image[0],
        b: e.image[1],
    };
    let mut iv: Vec<(f64, f64)> = segs
        .iter()
        .filter(|s| fit(s, e).0 <= tol)
        .map(|s| {
            let (a, b) = (p.along(s.a), p.along(s.b));
            (a.min(b).max(0.0), a.max(b).min(p.length()))
        })
        .filter(|(a, b)| b > a)
        .collect();
    iv.sort_by(|a, b| a.0.total_cmp(&b.0));
    let (mut total, mut end) = (0.0, f64::MIN);
    for (a, b) in iv {
        let a = a.max(end);
        if b > a {
            total += b - a;
            end = b;
        }
    }
    total / p.length()
}

/// The distance of an image point from an image segment.
pub fn point_segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let d = [b[0] - a[0], b[1] - a[1]];
    let l2 = d[0] * d[0] + d[1] * d[1];
    let t = if l2 == 0.0 {
        0.0
    } else {
        (((p[0] - a[0]) * d[0] + (p[1] - a[1]) * d[1]) / l2).clamp(0.0, 1.0)
    };
    (p[0] - a[0] - t * d[0]).hypot(p[1] - a[1] - t * d[1])
}

/// How far an extracted segment strays from the drawing of the predicted
/// edges: the largest distance of a point of it (sampled every half pixel)
/// from the nearest predicted edge.
pub fn stray(s: &Segment, edges: &[VisibleEdge]) -> f64 {
    let n = (s.length() * 2.0).ceil().max(1.0) as usize;
    (0..=n)
        .map(|k| {
            let t = k as f64 / n as f64;
            let p = [
                s.a[0] + t * (s.b[0] - s.a[0]),
                s.a[1] + t * (s.b[1] - s.a[1]),
            ];
            edges
                .iter()
                .map(|e| point_segment_distance(p, e.image[0], e.image[1]))
                .fold(f64::MAX, f64::min)
        })
        .fold(0.0, f64::max)
}
