//! Hand-built sample meshes (cube, L-shaped solid, box with a through-hole, box with a pocket,
//! icosahedron), meshes read from OFF text, and the dual image of a convex mesh: for demos, galleries
//! and tests. Every face is labelled with its index. Only with the cargo feature `fixtures`.

use std::collections::HashMap;

use crate::model::{DualImage, RenderFace, RenderMesh};
use steinitz_base::vec3::{cross, dot, normalize, sub};

/// Collects faces given by 3D loops, merging equal vertex positions.
#[derive(Default)]
struct Builder {
    mesh: RenderMesh,
    index: HashMap<[u64; 3], usize>,
}

impl Builder {
    fn vertex(&mut self, p: [f64; 3]) -> usize {
        let key = p.map(|c| (c + 0.0).to_bits());
        *self.index.entry(key).or_insert_with(|| {
            self.mesh.positions.push(p);
            self.mesh.positions.len() - 1
        })
    }

    fn face(&mut self, loops: &[Vec<[f64; 3]>], normal: [f64; 3]) {
        let loops = loops
            .iter()
            .map(|l| l.iter().map(|&p| self.vertex(p)).collect())
            .collect();
        let label = Some(self.mesh.faces.len().to_string());
        self.mesh.faces.push(RenderFace {
            loops,
            normal,
            label,
            color: None,
        });
    }

    /// The finished mesh; its edges are all distinct loop sides.
    fn finish(mut self) -> RenderMesh {
        let mut seen = std::collections::HashSet::new();
        for f in &self.mesh.faces {
            for l in &f.loops {
                for k in 0..l.len() {
                    let (a, b) = (l[k], l[(k + 1) % l.len()]);
                    if seen.insert((a.min(b), a.max(b))) {
                        self.mesh.edges.push([a, b]);
                    }
                }
            }
        }
        self.mesh
    }

    /// Side walls of a loop (any orientation: the wall faces the right-hand side of the walk) from z0 to z1.
    fn walls(&mut self, ring: &[[f64; 2]], z0: f64, z1: f64) {
        for i in 0..ring.len() {
            let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
            let quad = vec![
                [a[0], a[1], z0],
                [b[0], b[1], z0],
                [b[0], b[1], z1],
                [a[0], a[1], z1],
            ];
            self.face(&[quad], [b[1] - a[1], a[0] - b[0], 0.0]);
        }
    }
}

fn at_z(ring: &[[f64; 2]], z: f64, reverse: bool) -> Vec<[f64; 3]> {
    let mut v: Vec<[f64; 3]> = ring.iter().map(|p| [p[0], p[1], z]).collect();
    if reverse {
        v.reverse();
    }
    v
}

/// A prism over a polygon with holes: `outline` counter-clockwise, `holes` clockwise (seen from `+z`),
/// from height `z0` to `z1`.
pub fn prism(outline: &[[f64; 2]], holes: &[Vec<[f64; 2]>], z0: f64, z1: f64) -> RenderMesh {
    let mut b = Builder::default();
    let mut bottom = vec![at_z(outline, z0, true)];
    bottom.extend(holes.iter().map(|h| at_z(h, z0, true)));
    b.face(&bottom, [0.0, 0.0, -1.0]);
    let mut top = vec![at_z(outline, z1, false)];
    top.extend(holes.iter().map(|h| at_z(h, z1, false)));
    b.face(&top, [0.0, 0.0, 1.0]);
    b.walls(outline, z0, z1);
    for h in holes {
        b.walls(h, z0, z1);
    }
    b.finish()
}

fn square(c: f64, ccw: bool) -> Vec<[f64; 2]> {
    let mut s = vec![[-c, -c], [c, -c], [c, c], [-c, c]];
    if !ccw {
        s.reverse();
    }
    s
}

/// The cube `[-1, 1]³` (6 faces, 12 edges).
pub fn cube() -> RenderMesh {
    prism(&square(1.0, true), &[], -1.0, 1.0)
}

/// An L-shaped (non-convex) prism: 8 faces.
pub fn l_solid() -> RenderMesh {
    let outline = [
        [-1.5, -1.5],
        [1.5, -1.5],
        [1.5, -0.5],
        [-0.5, -0.5],
        [-0.5, 1.5],
        [-1.5, 1.5],
    ];
    prism(&outline, &[], -0.6, 0.6)
}

/// A square slab with a square hole through it (genus 1): top and bottom faces have a hole; 10 faces.
pub fn box_with_hole() -> RenderMesh {
    prism(&square(1.5, true), &[square(0.6, false)], -0.5, 0.5)
}

/// A box with a square pocket in its top: the top face has an inner loop; 11 faces.
pub fn box_with_pocket() -> RenderMesh {
    let (z0, z1, zp) = (-0.6, 0.6, -0.1);
    let outer = square(1.5, true);
    let rim = square(0.7, false);
    let mut b = Builder::default();
    b.face(&[at_z(&outer, z0, true)], [0.0, 0.0, -1.0]);
    b.face(
        &[at_z(&outer, z1, false), at_z(&rim, z1, false)],
        [0.0, 0.0, 1.0],
    );
    b.walls(&outer, z0, z1);
    b.walls(&rim, zp, z1);
    b.face(&[at_z(&square(0.7, true), zp, false)], [0.0, 0.0, 1.0]);
    b.finish()
}

/// The regular icosahedron with vertices `(0, ±1, ±φ)` and cyclic shifts: 20 faces, 30 edges.
pub fn icosahedron() -> RenderMesh {
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let mut pts = Vec::new();
    for s in [-1.0, 1.0] {
        for t in [-1.0, 1.0] {
            pts.push([0.0, s, t * phi]);
            pts.push([s, t * phi, 0.0]);
            pts.push([t * phi, 0.0, s]);
        }
    }
    let mut b = Builder::default();
    let close = |p: [f64; 3], q: [f64; 3]| (dot(sub(p, q), sub(p, q)) - 4.0).abs() < 1e-9;
    for i in 0..12 {
        for j in i + 1..12 {
            for k in j + 1..12 {
                let (p, q, r) = (pts[i], pts[j], pts[k]);
                if close(p, q) && close(q, r) && close(p, r) {
                    let n = cross(sub(q, p), sub(r, p));
                    let tri = if dot(n, p) > 0.0 {
                        vec![p, q, r]
                    } else {
                        vec![p, r, q]
                    };
                    let c = [0, 1, 2].map(|a| (p[a] + q[a] + r[a]) / 3.0);
                    b.face(&[tri], c);
                }
            }
        }
    }
    b.finish()
}

/// Reads OFF text into a mesh: one single-loop face per polygon, normal by Newell's formula, edges the
/// sides whose two faces are not coplanar (so triangulated flat faces show no diagonals). A plain reader
/// for pictures: header keyword `OFF…`, `#` comments, counts and indices read as numbers.
pub fn read_off(text: &str) -> Result<RenderMesh, String> {
    let mut t = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or(""))
        .flat_map(str::split_whitespace);
    if !t.next().is_some_and(|h| h.starts_with("OFF")) {
        return Err("not an OFF file".into());
    }
    let mut num = || -> Result<f64, String> {
        t.next()
            .ok_or("file ends early")?
            .parse::<f64>()
            .map_err(|e| e.to_string())
    };
    let (nv, nf) = (num()? as usize, num()? as usize);
    num()?;
    let positions: Vec<[f64; 3]> = (0..nv)
        .map(|_| Ok([num()?, num()?, num()?]))
        .collect::<Result<_, String>>()?;
    let mut faces = Vec::with_capacity(nf);
    for fi in 0..nf {
        let k = num()? as usize;
        let l: Vec<usize> = (0..k)
            .map(|_| num().map(|x| x as usize))
            .collect::<Result<_, _>>()?;
        let mut n = [0.0; 3];
        for i in 0..k {
            let (p, q) = (
                positions.get(l[i]).ok_or("bad index")?,
                positions.get(l[(i + 1) % k]).ok_or("bad index")?,
            );
            n[0] += (p[1] - q[1]) * (p[2] + q[2]);
            n[1] += (p[2] - q[2]) * (p[0] + q[0]);
            n[2] += (p[0] - q[0]) * (p[1] + q[1]);
        }
        faces.push(RenderFace {
            loops: vec![l],
            normal: n,
            label: Some(fi.to_string()),
            color: None,
        });
    }
    let edges = bent_sides(&faces);
    Ok(RenderMesh {
        positions,
        faces,
        edges,
    })
}

/// The sides of single-loop faces that are not shared by exactly two coplanar faces, sorted.
fn bent_sides(faces: &[RenderFace]) -> Vec<[usize; 2]> {
    let unit = |v: [f64; 3]| {
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|c| c / n)
    };
    let mut sides: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for (fi, f) in faces.iter().enumerate() {
        let l = &f.loops[0];
        for i in 0..l.len() {
            let (a, b) = (l[i], l[(i + 1) % l.len()]);
            sides.entry((a.min(b), a.max(b))).or_default().push(fi);
        }
    }
    let mut edges: Vec<[usize; 2]> = sides
        .iter()
        .filter(|(_, fs)| {
            fs.len() != 2 || {
                let (a, b) = (unit(faces[fs[0]].normal), unit(faces[fs[1]].normal));
                a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < 1.0 - 1e-9
            }
        })
        .map(|(&(a, b), _)| [a, b])
        .collect();
    edges.sort_unstable();
    edges
}

/// The dual image of a mesh whose faces' planes miss the origin (e.g. a convex solid around the origin):
/// each face plane `a·x = 1` gives the point `a`; faces sharing a side give an arc; labels are face
/// labels (or indices). Faces whose plane passes through the origin are placed far out along their normal.
pub fn dual_image(mesh: &RenderMesh) -> DualImage {
    let mut points = Vec::with_capacity(mesh.faces.len());
    let mut labels = Vec::with_capacity(mesh.faces.len());
    for (fi, f) in mesh.faces.iter().enumerate() {
        let n = normalize(f.normal).unwrap_or([0.0, 0.0, 1.0]);
        let p = f
            .loops
            .first()
            .and_then(|l| l.first())
            .and_then(|&i| mesh.positions.get(i))
            .copied()
            .unwrap_or([0.0; 3]);
        let d = dot(n, p);
        let d = if d.abs() < 1e-9 { 1e-3 } else { d };
        points.push(n.map(|c| c / d));
        labels.push(f.label.clone().unwrap_or_else(|| fi.to_string()));
    }
    let mut arcs = Vec::new();
    for faces in crate::edges::faces_by_side(mesh).values() {
        if let [a, b] = faces.as_slice() {
            let arc = [(*a).min(*b) as usize, (*a).max(*b) as usize];
            if !arcs.contains(&arc) {
                arcs.push(arc);
            }
        }
    }
    arcs.sort_unstable();
    DualImage {
        points,
        arcs,
        labels,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sample_meshes_have_the_expected_counts() {
        let counts = |m: &RenderMesh| (m.positions.len(), m.edges.len(), m.faces.len());
        assert_eq!(counts(&cube()), (8, 12, 6));
        assert_eq!(counts(&l_solid()), (12, 18, 8));
        assert_eq!(counts(&box_with_hole()), (16, 24, 10));
        assert_eq!(counts(&box_with_pocket()), (16, 24, 11));
        assert_eq!(counts(&icosahedron()), (12, 30, 20));
        let d = dual_image(&icosahedron());
        assert_eq!((d.points.len(), d.arcs.len()), (20, 30));
    }
}
