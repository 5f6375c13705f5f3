//! Random planar graph generators shared by the planarity tests and the benchmarks (which include this file and
//! `tests/choices/mod.rs`, as every test that uses it does).
#![allow(dead_code)]

use crate::choices::Choices;
use std::collections::HashMap;

/// A random triangulation of the sphere with `n >= 3` nodes: points inserted
/// into random faces, then `flips` random edge flips. Edges as `(u, v)`, `u < v`.
pub fn random_triangulation(n: usize, flips: usize, rng: &mut impl Choices) -> Vec<(usize, usize)> {
    assert!(n >= 3);
    let mut faces: Vec<[usize; 3]> = vec![[0, 1, 2], [0, 2, 1]];
    let mut dir: HashMap<(usize, usize), usize> = HashMap::new();
    let set = |dir: &mut HashMap<(usize, usize), usize>, f: [usize; 3], id: usize| {
        dir.insert((f[0], f[1]), id);
        dir.insert((f[1], f[2]), id);
        dir.insert((f[2], f[0]), id);
    };
    set(&mut dir, faces[0], 0);
    set(&mut dir, faces[1], 1);
    for x in 3..n {
        let fi = rng.below(faces.len());
        let [a, b, c] = faces[fi];
        let f1 = [a, b, x];
        let f2 = [b, c, x];
        let f3 = [c, a, x];
        faces[fi] = f1;
        set(&mut dir, f1, fi);
        faces.push(f2);
        set(&mut dir, f2, faces.len() - 1);
        faces.push(f3);
        set(&mut dir, f3, faces.len() - 1);
    }
    for _ in 0..flips {
        let fi = rng.below(faces.len());
        let k = rng.below(3);
        let f = faces[fi];
        let (a, b, c) = (f[k], f[(k + 1) % 3], f[(k + 2) % 3]);
        let gi = dir[&(b, a)];
        let g = faces[gi];
        let j = (0..3).find(|&j| g[j] == b).unwrap();
        assert_eq!(g[(j + 1) % 3], a);
        let d = g[(j + 2) % 3];
        if c == d || dir.contains_key(&(c, d)) {
            continue;
        }
        dir.remove(&(a, b));
        dir.remove(&(b, a));
        let nf = [a, d, c];
        let ng = [d, b, c];
        faces[fi] = nf;
        faces[gi] = ng;
        set(&mut dir, nf, fi);
        set(&mut dir, ng, gi);
    }
    let mut edges: Vec<(usize, usize)> = dir.keys().filter(|(u, v)| u < v).copied().collect();
    edges.sort_unstable();
    edges
}

/// A random planar graph: a random triangulation with each edge dropped with probability `drop`.
pub fn random_planar(n: usize, drop: f64, rng: &mut impl Choices) -> Vec<(usize, usize)> {
    let flips = 2 * n;
    random_triangulation(n, flips, rng)
        .into_iter()
        .filter(|_| !rng.chance(drop))
        .collect()
}

/// The `n m u1 v1 ...` line of an edge list.
pub fn edge_line(n: usize, edges: &[(usize, usize)]) -> String {
    let mut s = format!("{} {}", n, edges.len());
    for (u, v) in edges {
        s.push_str(&format!(" {u} {v}"));
    }
    s
}

/// A `w × h` grid with both diagonals of its outer square added as chords,
/// which cross outside: non-planar from 3 × 3 on (2 × 2 gives K4), and every
/// Kuratowski subgraph uses both chords and runs along the grid.
/// `(node count, edges)`.
pub fn grid_with_corner_chords(w: usize, h: usize) -> (usize, Vec<(usize, usize)>) {
    let id = |x: usize, y: usize| y * w + x;
    let mut edges = Vec::new();
    for y in 0..h {
        for x in 0..w {
            if x + 1 < w {
                edges.push((id(x, y), id(x + 1, y)));
            }
            if y + 1 < h {
                edges.push((id(x, y), id(x, y + 1)));
            }
        }
    }
    edges.push((id(0, 0), id(w - 1, h - 1)));
    edges.push((id(w - 1, 0), id(0, h - 1)));
    (w * h, edges)
}

/// K5 (nodes 0..5) or K3,3 (parts 0..3 and 3..6) with every edge subdivided
/// into a path of `len >= 1` edges. `(node count, edges)`.
pub fn subdivided_kuratowski(k5: bool, len: usize) -> (usize, Vec<(usize, usize)>) {
    let pairs: Vec<(usize, usize)> = if k5 {
        (0..5)
            .flat_map(|u| (u + 1..5).map(move |v| (u, v)))
            .collect()
    } else {
        (0..3).flat_map(|u| (3..6).map(move |v| (u, v))).collect()
    };
    let mut next = if k5 { 5 } else { 6 };
    let mut edges = Vec::new();
    for (u, v) in pairs {
        let mut prev = u;
        for _ in 1..len {
            edges.push((prev, next));
            prev = next;
            next += 1;
        }
        edges.push((prev, v));
    }
    (next, edges)
}
