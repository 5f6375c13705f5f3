//! Exact triangulation of faces (with holes) for formats that need triangles.

use crate::solid::{Face, Solid};
use steinitz_exact::{orient2d_in_plane, Point, Sign};

/// 2D orientation of three points of a face, counter-clockwise seen from outside positive.
struct FaceFrame<'a> {
    points: &'a [Point],
    axis: usize,
    up: Sign,
}

impl FaceFrame<'_> {
    fn orient(&self, a: usize, b: usize, c: usize) -> Sign {
        let s = orient2d_in_plane(&self.points[a], &self.points[b], &self.points[c], self.axis);
        if self.up == Sign::Negative {
            s.flip()
        } else {
            s
        }
    }

    fn same(&self, a: usize, b: usize) -> bool {
        a == b || self.points[a] == self.points[b]
    }

    /// True when segments ab and cd share a point (touching counts), for
    /// segments that share no endpoint.
    fn segments_meet(&self, a: usize, b: usize, c: usize, d: usize) -> bool {
        let (o1, o2) = (self.orient(a, b, c), self.orient(a, b, d));
        let (o3, o4) = (self.orient(c, d, a), self.orient(c, d, b));
        if o1 != o2
            && o3 != o4
            && o1 != Sign::Zero
            && o2 != Sign::Zero
            && o3 != Sign::Zero
            && o4 != Sign::Zero
        {
            return true;
        }
        let on =
            |p: usize, q: usize, r: usize, o: Sign| o == Sign::Zero && self.within_box(p, q, r);
        on(a, b, c, o1) || on(a, b, d, o2) || on(c, d, a, o3) || on(c, d, b, o4)
    }

    /// For r collinear with pq: r lies on the closed segment pq.
    fn within_box(&self, p: usize, q: usize, r: usize) -> bool {
        let (i, j) = ((self.axis + 1) % 3, (self.axis + 2) % 3);
        [i, j].iter().all(|&k| {
            let (a, b, c) = (
                self.points[p].coord(k),
                self.points[q].coord(k),
                self.points[r].coord(k),
            );
            (a.clone().min(b.clone()) <= c) && (c <= a.max(b))
        })
    }

    /// r inside or on triangle abc (abc counter-clockwise).
    fn in_triangle(&self, a: usize, b: usize, c: usize, r: usize) -> bool {
        self.orient(a, b, r) != Sign::Negative
            && self.orient(b, c, r) != Sign::Negative
            && self.orient(c, a, r) != Sign::Negative
    }
}

/// Triangles (counter-clockwise seen from outside) covering `face` exactly,
/// using only its own vertices.
pub fn triangulate_face(points: &[Point], face: &Face) -> Result<Vec<[usize; 3]>, String> {
    if face.loops.len() == 1 && face.loops[0].len() == 3 {
        let l = &face.loops[0];
        return Ok(vec![[l[0], l[1], l[2]]]);
    }
    let frame = FaceFrame {
        points,
        axis: face.plane.dominant_axis(),
        up: Sign::of(face.plane.normal()[face.plane.dominant_axis()]),
    };
    let mut poly: Vec<usize> = face.loops[0].clone();
    // the holes in order, each joined by a bridge that also misses the
    // holes not joined yet; a hole with no such bridge waits for the others
    let mut waiting: Vec<&[usize]> = face.loops[1..].iter().map(Vec::as_slice).collect();
    while !waiting.is_empty() {
        let joined = (0..waiting.len()).find_map(|k| {
            let others: Vec<&[usize]> = (0..waiting.len())
                .filter(|&j| j != k)
                .map(|j| waiting[j])
                .collect();
            bridge(&frame, &poly, waiting[k], &others).map(|p| (k, p))
        });
        let Some((k, joined)) = joined else {
            return Err("no bridge from a hole to the outer boundary".into());
        };
        poly = joined;
        waiting.remove(k);
    }
    ear_clip(&frame, poly)
}

/// Joins a hole to the polygon with a pair of coincident bridge edges that
/// meet no edge of the polygon, of the hole, or of the `others` holes;
/// `None` when there is no such bridge.
fn bridge(
    frame: &FaceFrame,
    poly: &[usize],
    hole: &[usize],
    others: &[&[usize]],
) -> Option<Vec<usize>> {
    let edges: Vec<(usize, usize)> = [poly, hole]
        .into_iter()
        .chain(others.iter().copied())
        .flat_map(|l| (0..l.len()).map(move |i| (l[i], l[(i + 1) % l.len()])))
        .collect();
    for (hi, &h) in hole.iter().enumerate() {
        for (pi, &p) in poly.iter().enumerate() {
            let blocked = edges.iter().any(|&(a, b)| {
                !(frame.same(a, h) || frame.same(b, h) || frame.same(a, p) || frame.same(b, p))
                    && frame.segments_meet(h, p, a, b)
            });
            // the bridge must leave p into the polygon's interior wedge
            let prev = poly[(pi + poly.len() - 1) % poly.len()];
            let next = poly[(pi + 1) % poly.len()];
            let convex = frame.orient(prev, p, next) != Sign::Negative;
            let in_wedge = if convex {
                frame.orient(p, next, h) == Sign::Positive
                    && frame.orient(prev, p, h) == Sign::Positive
            } else {
                !(frame.orient(p, next, h) != Sign::Positive
                    && frame.orient(prev, p, h) != Sign::Positive)
            };
            if !blocked && in_wedge {
                let mut out = Vec::with_capacity(poly.len() + hole.len() + 2);
                out.extend_from_slice(&poly[..=pi]);
                for k in 0..=hole.len() {
                    out.push(hole[(hi + k) % hole.len()]);
                }
                out.extend_from_slice(&poly[pi..]);
                return Some(out);
            }
        }
    }
    None
}

fn ear_clip(frame: &FaceFrame, mut poly: Vec<usize>) -> Result<Vec<[usize; 3]>, String> {
    let mut tris = Vec::with_capacity(poly.len().saturating_sub(2));
    let mut guard = 0;
    while poly.len() > 3 {
        let n = poly.len();
        let mut clipped = false;
        for i in 0..n {
            let (a, b, c) = (poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]);
            if frame.orient(a, b, c) != Sign::Positive {
                continue;
            }
            let blocked = poly.iter().any(|&r| {
                !(frame.same(r, a) || frame.same(r, b) || frame.same(r, c))
                    && frame.in_triangle(a, b, c, r)
            });
            if !blocked {
                tris.push([a, b, c]);
                poly.remove(i);
                clipped = true;
                break;
            }
        }
        if !clipped {
            // drop a degenerate (collinear) corner if any, else give up
            let n = poly.len();
            if let Some(i) = (0..n).find(|&i| {
                frame.orient(poly[(i + n - 1) % n], poly[i], poly[(i + 1) % n]) == Sign::Zero
            }) {
                poly.remove(i);
            } else {
                return Err("ear clipping found no ear".into());
            }
        }
        guard += 1;
        if guard > 1_000_000 {
            return Err("ear clipping did not finish".into());
        }
    }
    if poly.len() == 3 && frame.orient(poly[0], poly[1], poly[2]) == Sign::Positive {
        tris.push([poly[0], poly[1], poly[2]]);
    }
    Ok(tris)
}

/// Every face of the solid as triangles, with the face each came from.
pub fn triangulate(solid: &Solid) -> Result<Vec<([usize; 3], usize)>, String> {
    let mut out = Vec::new();
    for (f, face) in solid.faces().iter().enumerate() {
        let tris =
            triangulate_face(solid.vertices(), face).map_err(|e| format!("face {f}: {e}"))?;
        out.extend(tris.into_iter().map(|t| (t, f)));
    }
    Ok(out)
}
