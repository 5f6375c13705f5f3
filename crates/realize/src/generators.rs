//! Generators of test and benchmark surfaces: icospheres, closed tubes,
//! nested triangles and the dented cube. Each returns float positions (for
//! display and for using the surface as a mesh) and outward-oriented triangles.
//! Only with the cargo feature `fixtures` (the crate's tests, examples and benchmarks).

use std::collections::HashMap;

/// A generated triangulated sphere: positions and counter-clockwise (seen
/// from outside) triangles.
#[derive(Clone, Debug)]
pub struct GeneratedMesh {
    /// Vertex positions.
    pub positions: Vec<[f64; 3]>,
    /// Oriented triangles.
    pub triangles: Vec<[usize; 3]>,
}

impl GeneratedMesh {
    /// The triangles as polygon lists (for the `*_from_faces` entry points).
    pub fn faces(&self) -> Vec<Vec<usize>> {
        self.triangles.iter().map(|t| t.to_vec()).collect()
    }
}

/// Geodesic icosphere of frequency `m ≥ 1`: every icosahedron edge cut into
/// `m` parts, projected to the unit sphere; `10 m² + 2` vertices and
/// `20 m²` triangles (m = 7: 980 faces, 22: 9 680, 45: 40 500).
pub fn icosphere(m: usize) -> GeneratedMesh {
    let m = m.max(1);
    let t = (1.0 + 5f64.sqrt()) / 2.0;
    let base = [
        [-1.0, t, 0.0],
        [1.0, t, 0.0],
        [-1.0, -t, 0.0],
        [1.0, -t, 0.0],
        [0.0, -1.0, t],
        [0.0, 1.0, t],
        [0.0, -1.0, -t],
        [0.0, 1.0, -t],
        [t, 0.0, -1.0],
        [t, 0.0, 1.0],
        [-t, 0.0, -1.0],
        [-t, 0.0, 1.0],
    ];
    let faces = [
        [0, 11, 5],
        [0, 5, 1],
        [0, 1, 7],
        [0, 7, 10],
        [0, 10, 11],
        [1, 5, 9],
        [5, 11, 4],
        [11, 10, 2],
        [10, 7, 6],
        [7, 1, 8],
        [3, 9, 4],
        [3, 4, 2],
        [3, 2, 6],
        [3, 6, 8],
        [3, 8, 9],
        [4, 9, 5],
        [2, 4, 11],
        [6, 2, 10],
        [8, 6, 7],
        [9, 8, 1],
    ];
    let mut index: HashMap<Vec<(usize, usize)>, usize> = HashMap::new();
    let mut positions = Vec::new();
    let mut triangles = Vec::new();
    for f in faces {
        let mut id = |i: usize, j: usize| -> usize {
            let k = m - i - j;
            let mut key: Vec<(usize, usize)> = [(f[0], k), (f[1], i), (f[2], j)]
                .into_iter()
                .filter(|&(_, w)| w > 0)
                .collect();
            key.sort_unstable();
            *index.entry(key).or_insert_with(|| {
                let mut p = [0.0; 3];
                for (v, w) in [(f[0], k), (f[1], i), (f[2], j)] {
                    for c in 0..3 {
                        p[c] += base[v][c] * w as f64;
                    }
                }
                let l = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
                positions.push([p[0] / l, p[1] / l, p[2] / l]);
                positions.len() - 1
            })
        };
        for i in 0..m {
            for j in 0..m - i {
                let (a, b, c) = (id(i, j), id(i + 1, j), id(i, j + 1));
                triangles.push([a, b, c]);
                if i + j + 1 < m {
                    let d = id(i + 1, j + 1);
                    triangles.push([b, d, c]);
                }
            }
        }
    }
    GeneratedMesh {
        positions,
        triangles,
    }
}

/// A closed tube: `rings` rings of `per_ring` vertices on a cylinder
/// (consecutive rings twisted by half a step, joined by a band of
/// triangles), closed at each end by a pole vertex; `rings·per_ring + 2` vertices.
pub fn tube(rings: usize, per_ring: usize) -> GeneratedMesh {
    let (r, k) = (rings.max(1), per_ring.max(3));
    let mut positions = Vec::new();
    for i in 0..r {
        for j in 0..k {
            let a = std::f64::consts::TAU * (j as f64 + 0.5 * (i % 2) as f64) / k as f64;
            positions.push([a.cos(), a.sin(), i as f64 * 0.5]);
        }
    }
    let bottom = positions.len();
    positions.push([0.0, 0.0, -0.5]);
    let top = positions.len();
    positions.push([0.0, 0.0, (r - 1) as f64 * 0.5 + 0.5]);
    let v = |i: usize, j: usize| i * k + (j % k);
    let mut triangles = Vec::new();
    for i in 0..r - 1 {
        for j in 0..k {
            if i % 2 == 0 {
                // ring i+1 is shifted forward by half a step
                triangles.push([v(i, j), v(i, j + 1), v(i + 1, j)]);
                triangles.push([v(i, j + 1), v(i + 1, j + 1), v(i + 1, j)]);
            } else {
                triangles.push([v(i, j), v(i + 1, j + 1), v(i + 1, j)]);
                triangles.push([v(i, j), v(i, j + 1), v(i + 1, j + 1)]);
            }
        }
    }
    for j in 0..k {
        triangles.push([bottom, v(0, j + 1), v(0, j)]);
        triangles.push([top, v(r - 1, j), v(r - 1, j + 1)]);
    }
    GeneratedMesh {
        positions,
        triangles,
    }
}

/// Nested triangles: `levels` triangles, each joined to the next by a band
/// of six triangles (an antiprism band); the first and last triangles are
/// faces. `3·levels` vertices. Positions: a stack of alternately rotated
/// triangles (a triangular tube with flat ends).
pub fn nested_triangles(levels: usize) -> GeneratedMesh {
    let l = levels.max(2);
    let mut g = tube(l, 3);
    // replace the two poles by the end triangles themselves
    g.positions.truncate(3 * l);
    g.triangles.retain(|t| t.iter().all(|&v| v < 3 * l));
    g.triangles.push([0, 2, 1]);
    let o = 3 * (l - 1);
    g.triangles.push([o, o + 1, o + 2]);
    g
}

/// The unit cube with its top face pushed in: the top rim stays, an inner
/// square `[¼, ¾]²` sits at height `depth` (0.1 in the tests: a thick-walled
/// funnel, not star-shaped). 12 vertices, 20 triangles.
pub fn dented_cube(depth: f64) -> GeneratedMesh {
    let positions = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
        [0.0, 0.0, 1.0],
        [1.0, 0.0, 1.0],
        [1.0, 1.0, 1.0],
        [0.0, 1.0, 1.0],
        [0.25, 0.25, depth],
        [0.75, 0.25, depth],
        [0.75, 0.75, depth],
        [0.25, 0.75, depth],
    ];
    let quads = [
        [0, 3, 2, 1],   // bottom (outward −z)
        [0, 1, 5, 4],   // front
        [1, 2, 6, 5],   // right
        [2, 3, 7, 6],   // back
        [3, 0, 4, 7],   // left
        [4, 5, 9, 8],   // funnel
        [5, 6, 10, 9],  // funnel
        [6, 7, 11, 10], // funnel
        [7, 4, 8, 11],  // funnel
        [8, 9, 10, 11], // dent floor (outward +z, facing up into the funnel)
    ];
    let triangles = quads
        .iter()
        .flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]])
        .collect();
    GeneratedMesh {
        positions,
        triangles,
    }
}
