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
pub(super) fn remove_two_face_vertices(faces: &mut [Face], nv: usize) -> Result<(), SolidError> {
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
    for (f, face) in faces.iter_mut().enumerate() {
        for l in &mut face.loops {
            l.retain(|&v| third[v] || faces_at[v][1] == usize::MAX);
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
