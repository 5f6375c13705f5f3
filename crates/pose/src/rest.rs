//! The faces of the convex hull a solid can rest on, and where the others
//! roll to.
//!
//! A solid dropped onto a plane comes to rest on a face of its convex hull.
//! A hull face `F` is *stable* when the vertical projection `P` of the
//! centroid `G` onto `F`'s plane lies strictly inside `F`. This is decided
//! exactly: for each edge `a → b` of `F` (counter-clockwise seen from
//! outside), the plane through `a b` perpendicular to `F`
//! ([`plane_across`]) has `F` below it, and `P` is strictly inside `F` when
//! `G` lies strictly below every such plane (`G` and `P` differ by a
//! multiple of `F`'s normal, which lies in each of these planes).
//!
//! An unstable face tips over one of its edges onto the hull face across
//! it: the edge whose line `P` lies farthest beyond, that is the largest
//! `d_e = side_value(e, G) / |n_e|` among the edges with `d_e ≥ 0`
//! (compared exactly as `d_e²` with signs; ties go to the first such edge in
//! the loop order). Tipping over an edge strictly lowers the centroid (its
//! height above the plane of the next face is smaller), so rolling ends, on
//! a stable face. See `docs/recognition.md`.

use crate::PoseError;
use std::collections::HashMap;
use steinitz_base::vec3;
use steinitz_exact::construct::plane_across;
use steinitz_exact::predicates::{side_sign, side_value, Sign};
use steinitz_exact::{Int, Plane, Point};
use steinitz_solid::hull::convex_hull;
use steinitz_solid::Solid;

/// How an unstable hull face tips.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Tip {
    /// The edge tipped over: from corner `edge` to corner `edge + 1` (cyclically).
    pub edge: usize,
    /// The hull face across that edge.
    pub onto: usize,
}

/// One face of the convex hull, as the resting model sees it.
#[derive(Clone, Debug)]
pub struct HullFace {
    /// The face's exact plane, normal pointing out of the hull.
    pub plane: Plane,
    /// Its corners, counter-clockwise seen from outside.
    pub corners: Vec<Point>,
    /// The solid angle of the face seen from the centroid, in steradians (floats).
    pub solid_angle: f64,
    /// `None` for a stable face; otherwise how it tips.
    pub tip: Option<Tip>,
    /// The stable face that rolling from this face ends on (itself when stable).
    pub rests_on: usize,
    /// The projection of the centroid onto the face's plane (floats).
    pub projection: [f64; 3],
    /// The height of the centroid above the face's plane (floats, > 0).
    pub height: f64,
    /// For a stable face, the distance from the projection to the nearest
    /// edge line of the face (floats, > 0); for an unstable one the negative
    /// of the largest distance beyond an edge line (≤ 0).
    pub margin: f64,
}

/// The resting analysis of a solid: its convex hull's faces.
#[derive(Clone, Debug)]
pub struct Rest {
    /// The convex hull of the solid's vertices.
    pub hull: Solid,
    /// One entry per hull face, in the hull's face order.
    pub faces: Vec<HullFace>,
    /// The sum of the faces' solid angles (4π up to rounding).
    pub total_solid_angle: f64,
}

impl Rest {
    /// The probability of coming to rest on each hull face: the solid angle
    /// of every face whose rolling ends there, over the total (0 for
    /// unstable faces).
    pub fn probabilities(&self) -> Vec<f64> {
        let mut p = vec![0.0; self.faces.len()];
        for f in &self.faces {
            p[f.rests_on] += f.solid_angle;
        }
        p.iter().map(|x| x / self.total_solid_angle).collect()
    }
}

/// The signed distance `d_e` of the centroid beyond an edge plane, kept
/// exactly as the value of [`side_value`] and the squared norm of the
/// plane's normal (`d_e = value / (w |n|)`, `w` the centroid's weight).
struct EdgeValue {
    value: Int,
    norm2: Int,
}

impl EdgeValue {
    /// `d_self > d_other` exactly, for two values with `value ≥ 0`.
    fn beyond(&self, other: &EdgeValue) -> bool {
        // both non-negative: compare value² / norm2
        &self.value * &self.value * &other.norm2 > &other.value * &other.value * &self.norm2
    }
}

/// The signed distance of the point `g` above `plane`, in floats (for
/// coefficients of any size).
pub(crate) fn distance_f64(plane: &Plane, g: [f64; 3]) -> f64 {
    let n = plane.unit_normal();
    let d = plane.distance_from_origin();
    let d = if plane.offset() < &Int::ZERO { -d } else { d };
    vec3::dot(n, g) - d
}

/// The resting analysis of `solid` with centre of mass `centroid`.
///
/// # Errors
/// [`PoseError::Hull`] when the vertices have no convex hull with volume;
/// [`PoseError::Rolling`] if rolling does not end (a defect: it cannot happen).
pub fn rest(solid: &Solid, centroid: &Point) -> Result<Rest, PoseError> {
    let hull = convex_hull(solid.vertices()).map_err(PoseError::Hull)?;
    let verts = hull.vertices();
    // directed edge → the face traversing it
    let mut by_edge: HashMap<(usize, usize), usize> = HashMap::new();
    for (f, face) in hull.faces().iter().enumerate() {
        for e in face.directed_edges() {
            by_edge.insert(e, f);
        }
    }
    let g = centroid.to_f64();
    let mut faces = Vec::with_capacity(hull.faces().len());
    for (f, face) in hull.faces().iter().enumerate() {
        let l = &face.loops[0];
        let corners: Vec<Point> = l.iter().map(|&v| verts[v].clone()).collect();
        let across: Vec<Plane> = (0..l.len())
            .map(|k| plane_across(&face.plane, &corners[k], &corners[(k + 1) % l.len()]))
            .collect::<Option<_>>()
            .ok_or(PoseError::Degenerate)?;
        // exact signs first (filtered); exact values only where the centroid
        // is on or beyond an edge plane, to choose the tipping edge
        let mut tip: Option<(usize, EdgeValue)> = None;
        for (k, e) in across.iter().enumerate() {
            if side_sign(e, centroid) == Sign::Negative {
                continue;
            }
            let v = EdgeValue {
                value: side_value(e, centroid),
                norm2: e.normal_norm2(),
            };
            if tip.as_ref().is_none_or(|(_, t)| v.beyond(t)) {
                tip = Some((k, v));
            }
        }
        let distances: Vec<f64> = across.iter().map(|e| distance_f64(e, g)).collect();
        let margin = match &tip {
            Some((k, _)) => -distances[*k].max(0.0),
            None => distances.iter().map(|d| -d).fold(f64::INFINITY, f64::min),
        };
        let tip = tip.map(|(k, _)| {
            let (a, b) = (l[k], l[(k + 1) % l.len()]);
            Tip {
                edge: k,
                onto: by_edge[&(b, a)],
            }
        });
        let height = -distance_f64(&face.plane, g);
        let unit = face.plane.unit_normal();
        let projection = [0, 1, 2].map(|i| g[i] + height * unit[i]);
        faces.push(HullFace {
            solid_angle: solid_angle(g, &corners),
            plane: face.plane.clone(),
            corners,
            tip,
            rests_on: f,
            projection,
            height,
            margin,
        });
    }
    for f in 0..faces.len() {
        let mut at = f;
        let mut steps = 0;
        while let Some(t) = faces[at].tip {
            at = t.onto;
            steps += 1;
            if steps > faces.len() {
                return Err(PoseError::Rolling { face: f });
            }
        }
        faces[f].rests_on = at;
    }
    let total_solid_angle = faces.iter().map(|f| f.solid_angle).sum();
    Ok(Rest {
        hull,
        faces,
        total_solid_angle,
    })
}

/// The solid angle of the convex polygon `corners` seen from `g`, as the
/// sum over a fan of Van Oosterom and Strackee's triangle formula
/// `tan(Ω/2) = a·(b×c) / (|a||b||c| + (a·b)|c| + (a·c)|b| + (b·c)|a|)`.
fn solid_angle(g: [f64; 3], corners: &[Point]) -> f64 {
    let v: Vec<[f64; 3]> = corners.iter().map(|c| vec3::sub(c.to_f64(), g)).collect();
    let mut total = 0.0;
    for k in 1..v.len() - 1 {
        let (a, b, c) = (v[0], v[k], v[k + 1]);
        let (la, lb, lc) = (vec3::norm(a), vec3::norm(b), vec3::norm(c));
        let num = vec3::dot(a, vec3::cross(b, c));
        let den = la * lb * lc + vec3::dot(a, b) * lc + vec3::dot(a, c) * lb + vec3::dot(b, c) * la;
        // seen from inside the hull `num > 0`, so the angle is in (0, 2π)
        total += 2.0 * num.atan2(den);
    }
    total
}
