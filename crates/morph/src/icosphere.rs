//! Geodesic spheres (subdivided icosahedra) for tests and benchmarks.

/// A geodesic sphere of radius `radius`: every face of a regular icosahedron
/// is cut into `frequency²` triangles and the points are pushed onto the
/// sphere. It has `10 f² + 2` vertices and `20 f²` triangles (counter-clockwise
/// seen from outside). Coordinates are rounded to `f64`; the solid is convex
/// up to that rounding and every triangle faces away from the centre.
pub fn icosphere(frequency: usize, radius: f64) -> (Vec<[f64; 3]>, Vec<[usize; 3]>) {
    let f = frequency.max(1);
    let phi = (1.0 + 5f64.sqrt()) / 2.0;
    let ico: [[f64; 3]; 12] = [
        [-1.0, phi, 0.0],
        [1.0, phi, 0.0],
        [-1.0, -phi, 0.0],
        [1.0, -phi, 0.0],
        [0.0, -1.0, phi],
        [0.0, 1.0, phi],
        [0.0, -1.0, -phi],
        [0.0, 1.0, -phi],
        [phi, 0.0, -1.0],
        [phi, 0.0, 1.0],
        [-phi, 0.0, -1.0],
        [-phi, 0.0, 1.0],
    ];
    let faces: [[usize; 3]; 20] = [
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
    let mut points: Vec<[f64; 3]> = Vec::new();
    let mut index: std::collections::HashMap<[i64; 3], usize> = Default::default();
    // Lattice points of a face are identified by integer barycentric weights
    // over the 12 corners, so shared edges get shared vertices.
    let mut vertex = |w: [(usize, usize); 3]| -> usize {
        let mut key = [0i64; 3];
        let mut p = [0.0; 3];
        let mut parts: Vec<(usize, usize)> = w.iter().copied().filter(|&(_, k)| k > 0).collect();
        parts.sort_unstable();
        for (slot, &(c, k)) in parts.iter().enumerate() {
            key[slot] = (c * (f + 1) + k) as i64 + 1;
        }
        for &(c, k) in &parts {
            for (pk, ck) in p.iter_mut().zip(ico[c]) {
                *pk += ck * k as f64 / f as f64;
            }
        }
        *index.entry(key).or_insert_with(|| {
            let n = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            points.push(p.map(|x| radius * x / n));
            points.len() - 1
        })
    };
    let mut triangles = Vec::with_capacity(20 * f * f);
    for [a, b, c] in faces {
        // Point (i, j): weight i on b, j on c, f − i − j on a.
        let mut at = |i: usize, j: usize| vertex([(a, f - i - j), (b, i), (c, j)]);
        for i in 0..f {
            for j in 0..f - i {
                let p = at(i, j);
                let q = at(i + 1, j);
                let r = at(i, j + 1);
                triangles.push([p, q, r]);
                if i + j + 1 < f {
                    let s = at(i + 1, j + 1);
                    triangles.push([q, s, r]);
                }
            }
        }
    }
    (points, triangles)
}
