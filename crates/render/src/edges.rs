//! Which parts of each edge are visible: the edge is walked in sub-sample steps and its depth compared with
//! the depth buffer; the result is a list of visible and hidden spans in picture pixels.

use std::collections::HashMap;

use crate::camera::Projected;
use crate::raster::{Raster, BACKGROUND};

/// A straight piece of an edge in picture pixels.
pub(crate) type Segment = ([f64; 2], [f64; 2]);

/// Visible and hidden pieces of all edges.
#[derive(Debug, Default)]
pub(crate) struct EdgeSpans {
    /// Pieces not covered by any face.
    pub visible: Vec<Segment>,
    /// Pieces behind some face.
    pub hidden: Vec<Segment>,
}

/// For every undirected vertex pair that is a side of some face loop, the faces having it as a side.
pub(crate) fn faces_by_side(mesh: &crate::RenderMesh) -> HashMap<(usize, usize), Vec<u32>> {
    let mut map: HashMap<(usize, usize), Vec<u32>> = HashMap::new();
    for (fi, f) in mesh.faces.iter().enumerate() {
        for l in &f.loops {
            for k in 0..l.len() {
                let (a, b) = (l[k], l[(k + 1) % l.len()]);
                let key = (a.min(b), a.max(b));
                let faces = map.entry(key).or_default();
                if !faces.contains(&(fi as u32)) {
                    faces.push(fi as u32);
                }
            }
        }
    }
    map
}

/// Splits each edge (given by its projected end points and the faces it bounds) into visible and hidden
/// spans. A point of the edge counts as visible when, somewhere in the 3×3 samples around it, the
/// buffer shows background, one of the edge's own faces, or a depth not nearer than the edge's by more
/// than `bias`.
pub(crate) fn edge_spans(
    raster: &Raster,
    edges: &[(Projected, Projected, &[u32])],
    bias: f64,
) -> EdgeSpans {
    let mut out = EdgeSpans::default();
    for &(a, b, own) in edges {
        let sa = raster.to_samples(a.x, a.y);
        let sb = raster.to_samples(b.x, b.y);
        let len = ((sb[0] - sa[0]).powi(2) + (sb[1] - sa[1]).powi(2)).sqrt();
        if !len.is_finite() || len < 1e-6 {
            continue;
        }
        let steps = len.ceil().max(1.0) as usize;
        let mut vis: Vec<bool> = (0..=steps)
            .map(|k| {
                let t = k as f64 / steps as f64;
                let x = sa[0] + t * (sb[0] - sa[0]);
                let y = sa[1] + t * (sb[1] - sa[1]);
                let d = a.depth + t * (b.depth - a.depth);
                let (cx, cy) = (x.floor() as i64, y.floor() as i64);
                (-1..=1).any(|dy| {
                    (-1..=1).any(|dx| match raster.sample(cx + dx, cy + dy) {
                        None => true,
                        Some((_, f)) if f == BACKGROUND || own.contains(&f) => true,
                        Some((bd, _)) => d <= bd as f64 + bias,
                    })
                })
            })
            .collect();
        remove_short_runs(&mut vis, 2 * raster.ss + 1);
        let point = |t: f64| [a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)];
        let mut start = 0;
        for k in 1..=vis.len() {
            if k == vis.len() || vis[k] != vis[start] {
                let t0 = if start == 0 {
                    0.0
                } else {
                    (start as f64 - 0.5) / steps as f64
                };
                let t1 = if k == vis.len() {
                    1.0
                } else {
                    (k as f64 - 0.5) / steps as f64
                };
                let seg = (point(t0), point(t1));
                if vis[start] {
                    out.visible.push(seg);
                } else {
                    out.hidden.push(seg);
                }
                start = k;
            }
        }
    }
    out
}

/// Flips runs shorter than `min_len` samples to the value of their neighbours (speckle from sampling,
/// stubs where an edge dives under a silhouette), unless the whole edge is one run.
fn remove_short_runs(vis: &mut [bool], min_len: usize) {
    if vis.len() <= min_len {
        return;
    }
    let mut runs: Vec<(usize, usize)> = Vec::new();
    let mut start = 0;
    for k in 1..=vis.len() {
        if k == vis.len() || vis[k] != vis[start] {
            runs.push((start, k));
            start = k;
        }
    }
    if runs.len() < 2 {
        return;
    }
    for &(s, e) in &runs {
        if e - s < min_len {
            let v = !vis[s];
            vis[s..e].iter_mut().for_each(|x| *x = v);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn short_runs_are_flipped_but_a_single_run_is_kept() {
        let mut v = vec![true, true, true, false, true, true, true, false];
        remove_short_runs(&mut v, 3);
        assert_eq!(v, vec![true; 8]);
        let mut w = vec![false, false, true, true, true, true];
        remove_short_runs(&mut w, 3);
        assert_eq!(w, vec![true; 6]);
        let mut one = vec![false; 2];
        remove_short_runs(&mut one, 3);
        assert_eq!(one, vec![false; 2]);
    }
}
