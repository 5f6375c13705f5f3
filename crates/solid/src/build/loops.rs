//! Boundary loops: the directed boundary edges of a planar face chained
//! into closed loops, the outer one first.
//!
//! Where a boundary touches itself at a vertex, a loop turns into the first
//! edge met clockwise from the edge it arrived by, which keeps every loop
//! simple. Afterwards a face has exactly one outer loop (counter-clockwise
//! seen from outside) followed by its holes (clockwise).

use super::merge::Regions;
use super::pairing::Adjacency;
use super::Poly;
use crate::error::SolidError;
use crate::solid::Face;
use std::collections::HashMap;
use steinitz_exact::{orient2d_in_plane, polygon_orientation, Plane, Point, Rational, Sign};

/// Traces the boundary loops of a region of coplanar polygons.
pub(super) fn trace_region_loops(
    ri: usize,
    members: &[usize],
    polys: &[Poly],
    base: &[usize],
    adj: &Adjacency,
    regions: &Regions,
    points: &[Point],
) -> Result<Vec<Vec<usize>>, SolidError> {
    let region_of = &regions.region_of;
    let mut boundary: Vec<(usize, usize)> = Vec::new();
    for &p in members {
        // the half-edges were recorded before orientation, which may have
        // reversed the polygon since: then its boundary runs the other way
        let v = &polys[p].verts;
        let n = v.len();
        let (a, b) = (adj.half[base[p]].0, adj.half[base[p]].1);
        let reversed = !(0..n).any(|k| v[k] == a && v[(k + 1) % n] == b);
        for k in 0..n {
            let h = base[p] + k;
            let t = adj.twin[h];
            if region_of[adj.half[t].2] != ri {
                let (from, to) = (adj.half[h].0, adj.half[h].1);
                boundary.push(if reversed { (to, from) } else { (from, to) });
            }
        }
    }
    trace_loops(ri, &polys[members[0]].plane, &boundary, points)
}

/// Chains the directed boundary edges of one planar face (interior on the
/// left of each edge, seen from outside) into closed loops. Where the
/// boundary touches itself at a vertex, the loop turns into the first edge
/// met clockwise from the edge it arrived by, which keeps loops simple.
pub fn trace_loops(
    face: usize,
    plane: &Plane,
    edges: &[(usize, usize)],
    points: &[Point],
) -> Result<Vec<Vec<usize>>, SolidError> {
    // the edges leaving each vertex, in edge order: a linear scan for small
    // faces, a map for large ones
    const SCAN: usize = 16;
    let axis = plane.dominant_axis();
    let up = Sign::of(plane.normal()[axis]);
    let mut out_of: HashMap<usize, Vec<usize>> = HashMap::new();
    if edges.len() > SCAN {
        for (i, &(u, _)) in edges.iter().enumerate() {
            out_of.entry(u).or_default().push(i);
        }
    }
    let mut scanned: Vec<usize> = Vec::new();
    let mut used = vec![false; edges.len()];
    let mut loops = Vec::new();
    for h0 in 0..edges.len() {
        if used[h0] {
            continue;
        }
        let mut lp = Vec::new();
        let mut h = h0;
        loop {
            used[h] = true;
            let (u, v) = edges[h];
            lp.push(u);
            let cands: &[usize] = if edges.len() > SCAN {
                out_of.get(&v).map(Vec::as_slice).unwrap_or(&[])
            } else {
                scanned.clear();
                scanned.extend((0..edges.len()).filter(|&i| edges[i].0 == v));
                &scanned
            };
            if cands.is_empty() {
                return Err(SolidError::BadFaceBoundary {
                    face,
                    reason: format!("the boundary stops at vertex {v}"),
                });
            }
            let next = if cands.len() == 1 {
                cands[0]
            } else {
                first_clockwise(&points[v], &points[u], cands, edges, points, axis, up)
            };
            if next == h0 {
                break;
            }
            if used[next] {
                return Err(SolidError::BadFaceBoundary {
                    face,
                    reason: format!("the boundary revisits vertex {v}"),
                });
            }
            h = next;
        }
        loops.push(lp);
    }
    Ok(loops)
}

/// The face with boundary `edges` in `plane`: loops traced and the outer one put first.
pub fn assemble_face(
    face: usize,
    plane: Plane,
    edges: &[(usize, usize)],
    points: &[Point],
) -> Result<Face, SolidError> {
    let loops = trace_loops(face, &plane, edges, points)?;
    order_loops(face, plane, loops, points)
}

/// Among the half-edges leaving `v`, the first one met turning clockwise
/// (seen from outside) from the direction back to `u`.
fn first_clockwise(
    v: &Point,
    u: &Point,
    cands: &[usize],
    edges: &[(usize, usize)],
    points: &[Point],
    axis: usize,
    up: Sign,
) -> usize {
    let o = |a: &Point, b: &Point, c: &Point| {
        let s = orient2d_in_plane(a, b, c, axis);
        if up == Sign::Negative {
            s.flip()
        } else {
            s
        }
    };
    // class: 1 right of the reference ray (clockwise angle in (0,180)),
    // 2 opposite, 3 left, 4 along the reference ray itself (angle 360)
    let class = |w: &Point| match o(v, u, w) {
        Sign::Negative => 1,
        Sign::Positive => 3,
        Sign::Zero => {
            // collinear with v→u: same ray or opposite ray
            let same = (0..3).all(|i| {
                let (a, b, c) = (v.coord(i), u.coord(i), w.coord(i));
                (&b - &a) * (&c - &a) >= Rational::ZERO
            });
            if same {
                4
            } else {
                2
            }
        }
    };
    let mut best = cands[0];
    let mut best_w = &points[edges[best].1];
    let mut best_c = class(best_w);
    for &c in &cands[1..] {
        let w = &points[edges[c].1];
        let cl = class(w);
        // w comes first when its class is smaller, or same class and w lies
        // counter-clockwise... i.e. at a smaller clockwise angle: o(v, w, best) < 0
        let better = cl < best_c
            || (cl == best_c && (cl == 1 || cl == 3) && o(v, w, best_w) == Sign::Negative);
        if better {
            best = c;
            best_w = w;
            best_c = cl;
        }
    }
    best
}

/// Puts the outer loop first; checks there is exactly one.
pub(super) fn order_loops(
    face: usize,
    plane: Plane,
    loops: Vec<Vec<usize>>,
    points: &[Point],
) -> Result<Face, SolidError> {
    if loops.len() == 1 {
        return Ok(Face { plane, loops });
    }
    let mut outer = Vec::new();
    let mut holes = Vec::new();
    for l in loops {
        match polygon_orientation(points, &l, &plane) {
            Sign::Positive => outer.push(l),
            Sign::Negative => holes.push(l),
            Sign::Zero => {
                return Err(SolidError::BadFaceBoundary {
                    face,
                    reason: "a boundary loop encloses zero area".into(),
                })
            }
        }
    }
    if outer.len() != 1 {
        return Err(SolidError::BadFaceBoundary {
            face,
            reason: format!("{} outer loops", outer.len()),
        });
    }
    let mut loops = outer;
    loops.extend(holes);
    Ok(Face { plane, loops })
}
