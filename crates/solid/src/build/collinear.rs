//! Vertices inside straight edges, and the final vertex numbering.
//!
//! A vertex that only two faces meet at lies inside the straight edge
//! between them (the faces are merged, so they are not coplanar); dropping
//! it makes the solid depend only on the point set it bounds. Afterwards
//! the vertices still used by some loop are renumbered in their old order.

use crate::error::SolidError;
use crate::solid::Face;
use steinitz_exact::Point;

/// Removes from the loops every vertex that only two faces meet at: such a
/// vertex lies inside the straight edge between them.
///
/// On a surface that is not embedded such a vertex can be the tip of a
/// fold (the boundary runs out along a line and back); that is refused,
/// naming the face, rather than dropped, which would turn the loop around.
pub(super) fn remove_two_face_vertices(
    faces: &mut [Face],
    points: &[Point],
) -> Result<(), SolidError> {
    let nv = points.len();
    // the first two distinct faces at each vertex, and whether there is a third
    let mut faces_at: Vec<[usize; 2]> = vec![[usize::MAX; 2]; nv];
    let mut third = vec![false; nv];
    for (f, face) in faces.iter().enumerate() {
        for l in &face.loops {
            for &v in l {
                let slot = &mut faces_at[v];
                if slot[0] == f || slot[1] == f {
                    continue;
                }
                if slot[0] == usize::MAX {
                    slot[0] = f;
                } else if slot[1] == usize::MAX {
                    slot[1] = f;
                } else {
                    third[v] = true;
                }
            }
        }
    }
    let removed = |v: usize| !third[v] && faces_at[v][1] != usize::MAX;
    for (f, face) in faces.iter_mut().enumerate() {
        for l in &mut face.loops {
            check_runs_inside_edges(l, points, &removed, f)?;
            l.retain(|&v| !removed(v));
            if l.len() < 3 {
                return Err(SolidError::BadFaceBoundary {
                    face: f,
                    reason: "a loop collapses when vertices inside straight edges are removed"
                        .into(),
                });
            }
        }
    }
    Ok(())
}

/// Checks that every run of vertices to be removed from loop `l` lies
/// strictly inside the segment between the kept vertices on either side,
/// in order along it.
fn check_runs_inside_edges(
    l: &[usize],
    points: &[Point],
    removed: &dyn Fn(usize) -> bool,
    face: usize,
) -> Result<(), SolidError> {
    let n = l.len();
    let Some(start) = (0..n).find(|&i| !removed(l[i])) else {
        return Ok(()); // the whole loop goes: reported by the caller
    };
    let mut i = start;
    loop {
        let a = l[i];
        let mut j = (i + 1) % n;
        let mut run = Vec::new();
        while removed(l[j]) {
            run.push(l[j]);
            j = (j + 1) % n;
        }
        let b = l[j];
        if !run.is_empty() && !strictly_along(&points[a], &run, &points[b], points) {
            return Err(SolidError::BadFaceBoundary {
                face,
                reason:
                    "its boundary folds back along a straight edge (the surface is not embedded)"
                        .into(),
            });
        }
        if j == start {
            return Ok(());
        }
        i = j;
    }
}

/// Whether the points of `run` lie on the segment from `a` to `b`, strictly
/// inside it and in order from `a`.
fn strictly_along(a: &Point, run: &[usize], b: &Point, points: &[Point]) -> bool {
    let Some(axis) = (0..3).find(|&k| a.coord(k) != b.coord(k)) else {
        return false;
    };
    let increasing = a.coord(axis) < b.coord(axis);
    let mut last = a.coord(axis);
    for &v in run {
        let p = &points[v];
        if !steinitz_exact::predicates::collinear(a, p, b) {
            return false;
        }
        let c = p.coord(axis);
        if (c > last) != increasing || c == last {
            return false;
        }
        last = c;
    }
    (b.coord(axis) > last) == increasing && b.coord(axis) != last
}

/// Keeps the points some loop uses, renumbered in their old order; the
/// loops are rewritten to the new numbers. Returns the kept points and each
/// old point's new number (`usize::MAX` for dropped ones).
pub(super) fn compact_vertices(points: Vec<Point>, faces: &mut [Face]) -> (Vec<Point>, Vec<usize>) {
    let mut new_id = vec![usize::MAX; points.len()];
    let mut kept = Vec::new();
    for face in faces.iter() {
        for l in &face.loops {
            for &v in l {
                if new_id[v] == usize::MAX {
                    new_id[v] = 0;
                }
            }
        }
    }
    for (v, id) in new_id.iter_mut().enumerate() {
        if *id == 0 {
            *id = kept.len();
            kept.push(v);
        }
    }
    for face in faces.iter_mut() {
        for l in &mut face.loops {
            for v in l.iter_mut() {
                *v = new_id[*v];
            }
        }
    }
    let mut slots: Vec<Option<Point>> = points.into_iter().map(Some).collect();
    let vertices: Vec<Point> = kept
        .iter()
        .map(|&v| slots[v].take().expect("kept once"))
        .collect();
    (vertices, new_id)
}
