//! Ear-clipping triangulation of a planar polygon with holes (for filling faces; display precision).
//!
//! Holes are first joined to the outer boundary by bridge edges (each hole's rightmost vertex is linked
//! to a vertex of the boundary it can see along the `+x` ray), giving one weakly simple polygon that is
//! then cut into triangles ear by ear.

use crate::error::RenderError;
use crate::model::{check_mesh, RenderMesh};
use steinitz_base::vec3::{cross, normalize};

type P2 = [f64; 2];

/// Twice the signed area of triangle `a b c` (positive when counter-clockwise).
fn orient(a: P2, b: P2, c: P2) -> f64 {
    (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])
}

/// Twice the signed area of a ring.
fn ring_area(pts: &[P2], ring: &[usize]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|i| {
            let (a, b) = (pts[ring[i]], pts[ring[(i + 1) % n]]);
            a[0] * b[1] - a[1] * b[0]
        })
        .sum()
}

/// Triangulates a polygon given as loops of 2D points: `loops[0]` the outer boundary, the rest holes
/// (either orientation is accepted). Returns triangles as indices into the concatenation of all loops,
/// counter-clockwise. Degenerate pieces (zero-area loops, holes outside the boundary) are skipped.
pub fn triangulate_polygon(loops: &[Vec<[f64; 2]>]) -> Vec<[usize; 3]> {
    let pts: Vec<P2> = loops.iter().flatten().copied().collect();
    let mut rings = Vec::new();
    let mut offset = 0;
    for l in loops {
        let mut ring: Vec<usize> = Vec::with_capacity(l.len());
        for (i, q) in l.iter().enumerate() {
            if ring.last().is_none_or(|&j| pts[j] != *q) {
                ring.push(offset + i);
            }
        }
        while ring.len() > 1 && pts[ring[0]] == pts[*ring.last().unwrap_or(&0)] {
            ring.pop();
        }
        offset += l.len();
        rings.push(ring);
    }
    let Some(mut outer) = rings.first().cloned() else {
        return Vec::new();
    };
    let outer_area = ring_area(&pts, &outer);
    if outer.len() < 3 || outer_area == 0.0 {
        return Vec::new();
    }
    if outer_area < 0.0 {
        outer.reverse();
    }
    let mut holes: Vec<Vec<usize>> = rings[1..]
        .iter()
        .filter(|r| r.len() >= 3)
        .filter_map(|r| {
            let a = ring_area(&pts, r);
            if a == 0.0 {
                return None;
            }
            let mut r = r.clone();
            if a > 0.0 {
                r.reverse();
            }
            Some(r)
        })
        .collect();
    let max_x = |r: &Vec<usize>| {
        r.iter()
            .map(|&i| pts[i][0])
            .fold(f64::NEG_INFINITY, f64::max)
    };
    holes.sort_by(|a, b| max_x(b).total_cmp(&max_x(a)));
    for hole in holes {
        outer = bridge_hole(&pts, outer, &hole);
    }
    ear_clip(&pts, &outer)
}

/// Whether `q` lies strictly inside the interior angle at `p` (neighbours `prev`, `next`, polygon CCW).
fn in_cone(prev: P2, p: P2, next: P2, q: P2) -> bool {
    if orient(prev, p, next) >= 0.0 {
        orient(prev, p, q) > 0.0 && orient(p, next, q) > 0.0
    } else {
        orient(prev, p, q) > 0.0 || orient(p, next, q) > 0.0
    }
}

/// Joins a (clockwise) hole into the (counter-clockwise) polygon by a two-way bridge edge.
fn bridge_hole(pts: &[P2], poly: Vec<usize>, hole: &[usize]) -> Vec<usize> {
    let n = poly.len();
    let Some((mi, &m)) = hole
        .iter()
        .enumerate()
        .max_by(|a, b| pts[*a.1][0].total_cmp(&pts[*b.1][0]))
    else {
        return poly;
    };
    let mp = pts[m];
    // Nearest boundary crossing of the ray from M towards +x.
    let mut best: Option<(f64, usize)> = None;
    for i in 0..n {
        let (ia, ib) = (i, (i + 1) % n);
        let (a, b) = (pts[poly[ia]], pts[poly[ib]]);
        if (a[1] > mp[1]) == (b[1] > mp[1]) && a[1] != mp[1] && b[1] != mp[1] {
            continue;
        }
        let (x, cand) = if a[1] == b[1] {
            if a[1] != mp[1] {
                continue;
            }
            if a[0] <= b[0] {
                (a[0], ia)
            } else {
                (b[0], ib)
            }
        } else if a[1] == mp[1] {
            (a[0], ia)
        } else if b[1] == mp[1] {
            (b[0], ib)
        } else {
            let x = a[0] + (mp[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
            (x, if a[0] > b[0] { ia } else { ib })
        };
        if x >= mp[0] && best.is_none_or(|(bx, _)| x < bx) {
            best = Some((x, cand));
        }
    }
    let Some((ix, mut pos)) = best else {
        return poly;
    };
    let hit = [ix, mp[1]];
    let p0 = pts[poly[pos]];
    if p0 != hit {
        // A reflex vertex inside triangle (M, hit, P) would block the view: take the one nearest the ray.
        let tri_ccw = orient(mp, hit, p0) > 0.0;
        let inside = |q: P2| {
            let (a, b, c) = if tri_ccw {
                (mp, hit, p0)
            } else {
                (mp, p0, hit)
            };
            orient(a, b, q) >= 0.0 && orient(b, c, q) >= 0.0 && orient(c, a, q) >= 0.0
        };
        let mut best_angle = (f64::INFINITY, f64::INFINITY);
        for j in 0..n {
            let q = pts[poly[j]];
            if q == p0 || q == mp {
                continue;
            }
            let reflex = orient(pts[poly[(j + n - 1) % n]], q, pts[poly[(j + 1) % n]]) < 0.0;
            if reflex && inside(q) {
                let (dx, dy) = (q[0] - mp[0], q[1] - mp[1]);
                let key = (dy.abs().atan2(dx), dx * dx + dy * dy);
                if key < best_angle {
                    best_angle = key;
                    pos = j;
                }
            }
        }
    }
    // The bridge vertex may occur more than once (earlier bridges): take an occurrence whose angle sees M.
    let target = pts[poly[pos]];
    if let Some(j) = (0..n).find(|&j| {
        pts[poly[j]] == target
            && in_cone(
                pts[poly[(j + n - 1) % n]],
                target,
                pts[poly[(j + 1) % n]],
                mp,
            )
    }) {
        pos = j;
    }
    let mut out = Vec::with_capacity(n + hole.len() + 2);
    out.extend_from_slice(&poly[..=pos]);
    out.extend(hole[mi..].iter().chain(&hole[..=mi]));
    out.push(poly[pos]);
    out.extend_from_slice(&poly[pos + 1..]);
    out
}

/// Cuts a counter-clockwise weakly simple polygon into triangles.
fn ear_clip(pts: &[P2], poly: &[usize]) -> Vec<[usize; 3]> {
    let n = poly.len();
    let mut out = Vec::with_capacity(n.saturating_sub(2));
    if n < 3 {
        return out;
    }
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for &i in poly {
        for k in 0..2 {
            lo[k] = lo[k].min(pts[i][k]);
            hi[k] = hi[k].max(pts[i][k]);
        }
    }
    let diag2 = (hi[0] - lo[0]).powi(2) + (hi[1] - lo[1]).powi(2);
    let eps = 1e-14 * diag2;
    let mut prev: Vec<usize> = (0..n).map(|i| (i + n - 1) % n).collect();
    let mut next: Vec<usize> = (0..n).map(|i| (i + 1) % n).collect();
    let mut remaining = n;
    let mut i = 0;
    let mut misses = 0;
    let p = |k: usize| pts[poly[k]];
    while remaining > 3 {
        let (a, b, c) = (prev[i], i, next[i]);
        let area = orient(p(a), p(b), p(c));
        let mut ear = area > eps;
        if ear {
            let mut k = next[c];
            while k != a {
                let q = p(k);
                let reflex = orient(p(prev[k]), q, p(next[k])) <= eps;
                if reflex && q != p(a) && q != p(b) && q != p(c) {
                    let inside = orient(p(a), p(b), q) >= 0.0
                        && orient(p(b), p(c), q) >= 0.0
                        && orient(p(c), p(a), q) >= 0.0;
                    if inside {
                        ear = false;
                        break;
                    }
                }
                k = next[k];
            }
        }
        let clip = ear || (misses > remaining && area.abs() <= eps);
        let forced = misses > 2 * remaining;
        if clip || forced {
            if area > eps {
                out.push([poly[a], poly[b], poly[c]]);
            }
            next[a] = c;
            prev[c] = a;
            remaining -= 1;
            misses = 0;
            i = a;
        } else {
            misses += 1;
            i = next[i];
        }
    }
    let (a, b, c) = (prev[i], i, next[i]);
    if orient(p(a), p(b), p(c)) > eps {
        out.push([poly[a], poly[b], poly[c]]);
    }
    out
}

/// An orthonormal basis `(u, v)` of the plane with unit normal `n`, such that `(u, v, n)` is right-handed
/// (so a loop counter-clockwise seen from the `n` side is counter-clockwise in `(u, v)`).
pub(crate) fn plane_basis(n: [f64; 3]) -> ([f64; 3], [f64; 3]) {
    let helper = if n[0].abs() < 0.6 {
        [1.0, 0.0, 0.0]
    } else {
        [0.0, 1.0, 0.0]
    };
    let u = normalize(cross(helper, n)).unwrap_or([1.0, 0.0, 0.0]);
    let v = cross(n, u);
    (u, v)
}

/// Triangulates face `face` of `mesh` in its own plane; triangles are vertex indices into
/// [`RenderMesh::positions`], counter-clockwise seen from outside. Non-convex faces and holes are handled.
pub fn triangulate_face(mesh: &RenderMesh, face: usize) -> Result<Vec<[usize; 3]>, RenderError> {
    let checked = check_mesh(mesh)?;
    let Some(f) = mesh.faces.get(face) else {
        return Err(RenderError::FaceWithoutLoops { face });
    };
    Ok(triangulate_in_plane(mesh, f, checked.normals[face]))
}

/// Triangulates a checked face with unit normal `n`; returns mesh vertex indices.
pub(crate) fn triangulate_in_plane(
    mesh: &RenderMesh,
    f: &crate::model::RenderFace,
    n: [f64; 3],
) -> Vec<[usize; 3]> {
    let (u, v) = plane_basis(n);
    let loops: Vec<Vec<P2>> = f
        .loops
        .iter()
        .map(|l| {
            l.iter()
                .map(|&i| {
                    let q = mesh.positions[i];
                    [
                        steinitz_base::vec3::dot(q, u),
                        steinitz_base::vec3::dot(q, v),
                    ]
                })
                .collect()
        })
        .collect();
    let flat: Vec<usize> = f.loops.iter().flatten().copied().collect();
    triangulate_polygon(&loops)
        .into_iter()
        .map(|t| t.map(|k| flat[k]))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn area_of(tris: &[[usize; 3]], pts: &[P2]) -> f64 {
        tris.iter()
            .map(|t| orient(pts[t[0]], pts[t[1]], pts[t[2]]) / 2.0)
            .sum()
    }

    #[test]
    fn square_with_square_hole_has_area_of_the_ring() {
        let outer = vec![[0.0, 0.0], [4.0, 0.0], [4.0, 4.0], [0.0, 4.0]];
        let hole = vec![[1.0, 1.0], [1.0, 3.0], [3.0, 3.0], [3.0, 1.0]];
        let pts: Vec<P2> = outer.iter().chain(&hole).copied().collect();
        let tris = triangulate_polygon(&[outer, hole]);
        assert_eq!(tris.len(), 8);
        assert!((area_of(&tris, &pts) - 12.0).abs() < 1e-12);
        // No triangle covers the hole's centre.
        for t in &tris {
            let (a, b, c) = (pts[t[0]], pts[t[1]], pts[t[2]]);
            let q = [2.0, 2.0];
            let inside = orient(a, b, q) > 0.0 && orient(b, c, q) > 0.0 && orient(c, a, q) > 0.0;
            assert!(!inside, "triangle {t:?} covers the hole");
        }
    }

    #[test]
    fn l_shape_and_clockwise_input_and_two_holes() {
        let l = vec![
            [0.0, 0.0],
            [0.0, 2.0],
            [1.0, 2.0],
            [1.0, 1.0],
            [2.0, 1.0],
            [2.0, 0.0],
        ];
        let tris = triangulate_polygon(std::slice::from_ref(&l));
        assert_eq!(tris.len(), 4);
        assert!((area_of(&tris, &l) - 3.0).abs() < 1e-12);

        let outer = vec![[0.0, 0.0], [6.0, 0.0], [6.0, 3.0], [0.0, 3.0]];
        let h1 = vec![[1.0, 1.0], [2.0, 1.0], [2.0, 2.0], [1.0, 2.0]];
        let h2 = vec![[4.0, 1.0], [5.0, 1.0], [5.0, 2.0], [4.0, 2.0]];
        let pts: Vec<P2> = outer.iter().chain(&h1).chain(&h2).copied().collect();
        let tris = triangulate_polygon(&[outer, h1, h2]);
        assert!((area_of(&tris, &pts) - 16.0).abs() < 1e-12);
        assert_eq!(tris.len(), 4 + 4 + 4 + 2);
    }

    #[test]
    fn star_polygon_is_fully_covered() {
        let pts: Vec<P2> = (0..10)
            .map(|i| {
                let r = if i % 2 == 0 { 2.0 } else { 0.8 };
                let t = i as f64 * std::f64::consts::PI / 5.0;
                [r * t.cos(), r * t.sin()]
            })
            .collect();
        let tris = triangulate_polygon(std::slice::from_ref(&pts));
        assert_eq!(tris.len(), 8);
        let idx: Vec<usize> = (0..10).collect();
        assert!((area_of(&tris, &pts) - ring_area(&pts, &idx) / 2.0).abs() < 1e-9);
    }
}
