//! The footprint of a pose: where the solid touches the plane it rests on,
//! in the rest frame, and its 2-D dual about the centre of pressure.

use crate::frame::RestFrame;
use serde::{Deserialize, Serialize};
use std::collections::HashSet;
use steinitz_exact::construct::plane_across;
use steinitz_exact::predicates::{side, side_sign, Side, Sign};
use steinitz_exact::{Plane, Point};
use steinitz_solid::Solid;

/// How the solid touches the plane.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Contact {
    /// Some face of the solid lies in the plane.
    Face,
    /// No face, but some edge lies in the plane.
    Edge,
    /// Only vertices lie in the plane.
    Point,
}

/// One boundary loop of a footprint polygon, in the rest frame's `(x, y)`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Loop {
    /// The corners: an outer loop counter-clockwise, a hole clockwise, seen
    /// from above (from `+z` of the rest frame).
    pub points: Vec<[f64; 2]>,
    /// For each side from `points[k]` to `points[k + 1]` (cyclically), its
    /// line `a x + b y = 1` as the point `(a, b)`; `None` when the line
    /// passes exactly through the centre of pressure (the origin).
    pub dual: Vec<Option<[f64; 2]>>,
}

/// A footprint polygon: a face of the solid lying in the plane.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Polygon {
    /// The outer loop first, then the holes.
    pub loops: Vec<Loop>,
}

/// An edge of the solid lying in the plane, not on a footprint polygon.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    /// Its two ends in the rest frame's `(x, y)`.
    pub ends: [[f64; 2]; 2],
    /// Its line as a dual point, as for [`Loop::dual`].
    pub dual: Option<[f64; 2]>,
}

/// Where the solid touches its resting plane.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Footprint {
    /// Face, edge or point contact (the highest kind present).
    pub contact: Contact,
    /// The faces of the solid in the plane.
    pub polygons: Vec<Polygon>,
    /// The edges of the solid in the plane that bound none of `polygons`.
    pub segments: Vec<Segment>,
    /// The vertices of the solid in the plane on none of the above.
    pub points: Vec<[f64; 2]>,
    /// The total area of `polygons` (mm², floats).
    pub area: f64,
}

/// The dual point of the line through the exact points `a`, `b` of
/// `plane`, from their rest-frame images `p`, `q`; `None` when the line
/// passes through the centroid's projection, decided exactly: the centroid
/// lies on the plane through `a b` perpendicular to `plane`.
fn dual_of(
    plane: &Plane,
    (a, b): (&Point, &Point),
    (p, q): ([f64; 2], [f64; 2]),
    centroid: &Point,
) -> Option<[f64; 2]> {
    let across = plane_across(plane, a, b)?;
    if side_sign(&across, centroid) == Sign::Zero {
        return None;
    }
    // (q_y − p_y) x − (q_x − p_x) y = p_x q_y − p_y q_x
    let c = p[0] * q[1] - p[1] * q[0];
    Some([(q[1] - p[1]) / c, (p[0] - q[0]) / c])
}

/// The footprint of `solid` resting on `plane` (a face plane of its convex
/// hull, outward normal down), with its exact centroid and the pose's rest
/// frame.
pub fn footprint(solid: &Solid, plane: &Plane, centroid: &Point, frame: &RestFrame) -> Footprint {
    let verts = solid.vertices();
    let flat = |v: usize| {
        let p = frame.apply(verts[v].to_f64());
        [p[0], p[1]]
    };
    let mut used: HashSet<usize> = HashSet::new();
    let mut edges: HashSet<(usize, usize)> = HashSet::new();
    let mut polygons = Vec::new();
    let mut area = 0.0;
    for face in solid.faces().iter().filter(|f| &f.plane == plane) {
        let mut loops = Vec::new();
        for l in &face.loops {
            // counter-clockwise from outside (below) is clockwise from above
            let ids: Vec<usize> = l.iter().rev().copied().collect();
            let points: Vec<[f64; 2]> = ids.iter().map(|&v| flat(v)).collect();
            let n = ids.len();
            let dual = (0..n)
                .map(|k| {
                    let (a, b) = (ids[k], ids[(k + 1) % n]);
                    edges.insert((a.min(b), a.max(b)));
                    dual_of(
                        plane,
                        (&verts[a], &verts[b]),
                        (points[k], points[(k + 1) % n]),
                        centroid,
                    )
                })
                .collect();
            area += shoelace(&points);
            used.extend(ids.iter().copied());
            loops.push(Loop { points, dual });
        }
        polygons.push(Polygon { loops });
    }
    let on: Vec<bool> = verts.iter().map(|p| side(plane, p) == Side::On).collect();
    let mut segments = Vec::new();
    for e in solid.edges() {
        let [a, b] = e.vertices;
        if on[a] && on[b] && !edges.contains(&(a.min(b), a.max(b))) {
            let (p, q) = (flat(a), flat(b));
            segments.push(Segment {
                ends: [p, q],
                dual: dual_of(plane, (&verts[a], &verts[b]), (p, q), centroid),
            });
            used.insert(a);
            used.insert(b);
        }
    }
    let points: Vec<[f64; 2]> = (0..verts.len())
        .filter(|&v| on[v] && !used.contains(&v))
        .map(flat)
        .collect();
    let contact = if !polygons.is_empty() {
        Contact::Face
    } else if !segments.is_empty() {
        Contact::Edge
    } else {
        Contact::Point
    };
    Footprint {
        contact,
        polygons,
        segments,
        points,
        area,
    }
}

/// The signed area of a closed polygon (positive counter-clockwise).
fn shoelace(p: &[[f64; 2]]) -> f64 {
    let n = p.len();
    (0..n)
        .map(|k| {
            let (a, b) = (p[k], p[(k + 1) % n]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum::<f64>()
        / 2.0
}
