//! What the Boolean reads of each operand: face boxes, the face across
//! every edge, the triangles of every face, and an exact point-in-solid
//! test accelerated by a grid of the triangles' shadows along `x`.

use std::collections::HashMap;
use steinitz_exact::predicates::triangles::point_in_triangle;
use steinitz_exact::{orient2d_in_plane, side, Plane, Point, Side, Sign};
use steinitz_solid::embedded::bvh::Aabb;
use steinitz_solid::inside::ray_parity;
use steinitz_solid::triangulate::triangulate;
use steinitz_solid::{FaceId, Solid, VertexId};

pub(crate) use steinitz_solid::embedded::bvh::{
    overlap as boxes_meet, point_box, union as box_union, EMPTY,
};

/// One operand of a Boolean, prepared.
pub(crate) struct Operand<'a> {
    /// The solid.
    pub solid: &'a Solid,
    /// The box of each face.
    pub face_boxes: Vec<Aabb>,
    /// The box of the whole solid.
    pub bbox: Aabb,
    /// The face traversing each directed edge `(from, to)`.
    pub edge_face: HashMap<(VertexId, VertexId), FaceId>,
    /// All triangles of all faces, face by face.
    pub tris: Vec<[VertexId; 3]>,
    /// Face `f`'s triangles are `tris[tri_start[f]..tri_start[f + 1]]`.
    pub tri_start: Vec<usize>,
    /// The shadow grid for point-in-solid tests.
    grid: ShadowGrid,
}

/// Why an operand cannot be used.
pub(crate) type PrepareError = String;

impl<'a> Operand<'a> {
    /// Prepares `solid`.
    pub(crate) fn new(solid: &'a Solid) -> Result<Operand<'a>, PrepareError> {
        let pts = solid.vertices();
        let vboxes: Vec<Aabb> = pts.iter().map(point_box).collect();
        let face_boxes: Vec<Aabb> = solid
            .faces()
            .iter()
            .map(|f| {
                f.loops
                    .iter()
                    .flatten()
                    .fold(EMPTY, |acc, &v| box_union(&acc, &vboxes[v]))
            })
            .collect();
        let bbox = face_boxes.iter().fold(EMPTY, |acc, b| box_union(&acc, b));
        let mut edge_face = HashMap::with_capacity(2 * solid.edges().len());
        for e in solid.edges() {
            let [a, b] = e.vertices;
            edge_face.insert((a, b), e.faces[0]);
            edge_face.insert((b, a), e.faces[1]);
        }
        let all = triangulate(solid)?;
        let mut tri_start = vec![0usize; solid.faces().len() + 1];
        for &(_, f) in &all {
            tri_start[f + 1] += 1;
        }
        for f in 0..solid.faces().len() {
            tri_start[f + 1] += tri_start[f];
        }
        let tris: Vec<[VertexId; 3]> = all.iter().map(|&(t, _)| t).collect();
        let tri_face: Vec<FaceId> = all.iter().map(|&(_, f)| f).collect();
        let grid = ShadowGrid::new(solid, &tris, &tri_face, &vboxes, &bbox);
        Ok(Operand {
            solid,
            face_boxes,
            bbox,
            edge_face,
            tris,
            tri_start,
            grid,
        })
    }

    /// The plane of the face across the directed loop edge `(a, b)` of a
    /// face (the face traversing `(b, a)`).
    pub(crate) fn plane_across_edge(&self, a: VertexId, b: VertexId) -> &Plane {
        let g = self.edge_face[&(b, a)];
        &self.solid.faces()[g].plane
    }

    /// Whether `p` lies in the closed face `f`.
    pub(crate) fn face_contains(&self, f: FaceId, p: &Point) -> bool {
        let pts = self.solid.vertices();
        self.tris[self.tri_start[f]..self.tri_start[f + 1]]
            .iter()
            .any(|t| point_in_triangle(p, t.map(|i| &pts[i])))
    }

    /// Whether `p` is inside the solid: `Some(true)` inside, `Some(false)`
    /// outside, `None` when `p` lies on its surface. Exact.
    pub(crate) fn contains(&self, p: &Point) -> Option<bool> {
        if !boxes_meet(&point_box(p), &self.bbox) {
            return Some(false);
        }
        self.grid.contains(self, p)
    }
}

/// Triangles bucketed by their shadow on the `yz` plane, for rays along
/// `±x`.
struct ShadowGrid {
    /// Lower corner (`y`, `z`) of the grid.
    lo: [f64; 2],
    /// Cell size along `y` and `z`.
    cell: [f64; 2],
    /// Cells per axis.
    n: usize,
    /// Cell `c`'s triangles are `items[start[c]..start[c + 1]]`.
    start: Vec<u32>,
    /// Triangle numbers.
    items: Vec<u32>,
    /// Each triangle's plane (its face's).
    planes: Vec<Plane>,
    /// Each triangle's box.
    boxes: Vec<Aabb>,
    /// Each triangle's orientation seen along `+x`.
    turns: Vec<Sign>,
}

impl ShadowGrid {
    fn new(
        solid: &Solid,
        tris: &[[VertexId; 3]],
        tri_face: &[FaceId],
        vboxes: &[Aabb],
        bbox: &Aabb,
    ) -> ShadowGrid {
        let n = ((tris.len() as f64).sqrt() / 2.0).ceil().clamp(1.0, 1024.0) as usize;
        let lo = [f64::from(bbox[1]), f64::from(bbox[2])];
        let span = [
            (f64::from(bbox[4]) - lo[0]).max(f64::MIN_POSITIVE),
            (f64::from(bbox[5]) - lo[1]).max(f64::MIN_POSITIVE),
        ];
        let cell = [span[0] / n as f64, span[1] / n as f64];
        let range = |t: &[VertexId; 3]| {
            let b = t.iter().fold(EMPTY, |acc, &v| box_union(&acc, &vboxes[v]));
            let c = |x: f32, k: usize| -> usize {
                let i = ((f64::from(x) - lo[k]) / cell[k]).floor();
                (i.max(0.0) as usize).min(n - 1)
            };
            // one cell of slack each way: the cell of a query point is
            // found by the same rounded arithmetic
            let (y0, y1) = (c(b[1], 0).saturating_sub(1), (c(b[4], 0) + 1).min(n - 1));
            let (z0, z1) = (c(b[2], 1).saturating_sub(1), (c(b[5], 1) + 1).min(n - 1));
            (y0, y1, z0, z1)
        };
        let mut count = vec![0u32; n * n + 1];
        for t in tris {
            let (y0, y1, z0, z1) = range(t);
            for y in y0..=y1 {
                for z in z0..=z1 {
                    count[y * n + z + 1] += 1;
                }
            }
        }
        for c in 0..n * n {
            count[c + 1] += count[c];
        }
        let mut fill = count.clone();
        let mut items = vec![0u32; count[n * n] as usize];
        for (i, t) in tris.iter().enumerate() {
            let (y0, y1, z0, z1) = range(t);
            for y in y0..=y1 {
                for z in z0..=z1 {
                    let c = y * n + z;
                    items[fill[c] as usize] = i as u32;
                    fill[c] += 1;
                }
            }
        }
        let planes = tri_face
            .iter()
            .map(|&f| solid.faces()[f].plane.clone())
            .collect();
        let pts = solid.vertices();
        let boxes = tris
            .iter()
            .map(|t| t.iter().fold(EMPTY, |acc, &v| box_union(&acc, &vboxes[v])))
            .collect();
        let turns = tris
            .iter()
            .map(|t| orient2d_in_plane(&pts[t[0]], &pts[t[1]], &pts[t[2]], 0))
            .collect();
        ShadowGrid {
            lo,
            cell,
            n,
            start: count,
            items,
            planes,
            boxes,
            turns,
        }
    }

    /// Point in solid by the parity of crossings of the ray from `p` along
    /// `+x` (or `−x` when that one passes an edge or a vertex); `None`
    /// when `p` lies on the surface.
    fn contains(&self, op: &Operand<'_>, p: &Point) -> Option<bool> {
        let pts = op.solid.vertices();
        let c = p.to_f64();
        let cell = |v: f64, k: usize| -> usize {
            let i = ((v - self.lo[k]) / self.cell[k]).floor();
            if i.is_nan() {
                0
            } else {
                (i.max(0.0) as usize).min(self.n - 1)
            }
        };
        let cid = cell(c[1], 0) * self.n + cell(c[2], 1);
        let pb = point_box(p);
        let (mut ahead, mut behind) = (0usize, 0usize);
        let (mut ahead_bad, mut behind_bad) = (false, false);
        for &t in &self.items[self.start[cid] as usize..self.start[cid + 1] as usize] {
            let tb = &self.boxes[t as usize];
            if pb[1] > tb[4] || pb[4] < tb[1] || pb[2] > tb[5] || pb[5] < tb[2] {
                continue; // the shadows cannot meet
            }
            let [a, b, d] = op.tris[t as usize].map(|i| &pts[i]);
            let o = self.turns[t as usize];
            if o == Sign::Zero {
                // parallel to the ray: its edges are other triangles' too,
                // so only a point on it matters
                if side(&self.planes[t as usize], p) == Side::On && point_in_triangle(p, [a, b, d])
                {
                    return None;
                }
                continue;
            }
            let s = [
                orient2d_in_plane(a, b, p, 0),
                orient2d_in_plane(b, d, p, 0),
                orient2d_in_plane(d, a, p, 0),
            ];
            if s.contains(&o.flip()) {
                continue;
            }
            let on_boundary = s.contains(&Sign::Zero);
            let plane = &self.planes[t as usize];
            let sp = side(plane, p);
            if sp == Side::On {
                return None;
            }
            let nx = Sign::of(plane.normal()[0]);
            let forward = (sp == Side::Below) == (nx == Sign::Positive);
            match (forward, on_boundary) {
                (true, false) => ahead += 1,
                (false, false) => behind += 1,
                (true, true) => ahead_bad = true,
                (false, true) => behind_bad = true,
            }
        }
        if !ahead_bad {
            return Some(ahead % 2 == 1);
        }
        if !behind_bad {
            return Some(behind % 2 == 1);
        }
        Some(ray_parity(p, op.tris.iter().copied(), pts))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use steinitz_exact::{Int, Rational};

    #[test]
    fn point_in_box() {
        let q = |x: i64| Rational::from(Int::from(x));
        let s = steinitz_solid::primitives::cuboid([q(1), q(1), q(1)], [q(3), q(3), q(3)]).unwrap();
        let o = Operand::new(&s).unwrap();
        let h = |x: i64, y: i64, z: i64| {
            Point::from_i128([x as i128, y as i128, z as i128, 2]).unwrap()
        };
        assert_eq!(o.contains(&h(4, 3, 3)), Some(true));
        assert_eq!(o.contains(&h(4, 5, 5)), Some(true));
        assert_eq!(o.contains(&h(1, 3, 3)), Some(false));
        assert_eq!(o.contains(&h(2, 3, 3)), None);
        assert_eq!(o.contains(&h(4, 7, 3)), Some(false));
        assert_eq!(o.contains(&h(3, 3, 4)), Some(true));
        assert_eq!(o.contains(&h(3, 4, 3)), Some(true));
    }
}
