//! Repair: the defects of real meshes that still describe a solid, made
//! into a 2-manifold (only with [`super::BuildOptions::repair`]).
//!
//! - Zero-area faces: faces left with fewer than three distinct vertices
//!   after welding are dropped (`weld`); a face whose vertices all lie on one
//!   line (a sliver) is dropped and its vertices are inserted, in order, into
//!   the sides of the other faces that run between two of them (the
//!   neighbour across its long edge), so those neighbours close up with the
//!   faces across its short edges ([`dissolve_slivers`]).
//! - Exact duplicates among the faces at an edge used more than twice: the
//!   same vertex cycle twice keeps one copy; a cycle and its reverse (an
//!   internal wall between two pieces of material, or a sheet of none)
//!   cancel ([`remove_duplicates`]).
//! - Non-manifold edges (`2k` half-edges, `k ≥ 2`): the faces are sorted
//!   around the edge by the exact [`order_around_edge`] and each face is
//!   paired with its neighbour on its material side, so each pair bounds one
//!   wedge of material ([`split_edges`]). The faces' own orientation says
//!   where the material is; an odd count, or two neighbours of the same sense
//!   (no consistent wedges), stays an error naming the edge.
//! - Non-manifold vertices: once every half-edge has its twin, a vertex
//!   whose faces form several circuits gets a copy for each circuit after
//!   the first ([`split_vertices`]); this also splits the ends of every
//!   non-manifold edge, so each part of it becomes an edge of its own.
//!
//! Copies are distinct vertices at one point; the embedded check accepts
//! contact between faces exactly at copies of one point and along sides
//! between copies ([`crate::embedded`]).

use super::pairing::{non_manifold_edge, Adjacency};
use super::Poly;
use crate::error::SolidError;
use std::cmp::Ordering;
use std::collections::HashMap;
use steinitz_exact::predicates::triangles::cmp_coordinate;
use steinitz_exact::{order_around_edge, Plane, Point};

/// What the repairs did; all zero for a soup that needed none.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct RepairCounts {
    /// Edges used by more than two faces, split into one edge per pair of faces.
    pub split_edges: usize,
    /// Vertices whose faces formed several circuits, each given a copy per
    /// extra circuit.
    pub split_vertices: usize,
    /// Zero-area faces dropped: fewer than three distinct vertices, or all
    /// on one line (dissolved into the neighbour across the long edge).
    pub dissolved_slivers: usize,
    /// Faces whose boundary passed through a vertex twice, split there into
    /// polygons that do not (pieces without area dropped).
    pub split_faces: usize,
    /// Faces dropped as exact copies of another face with the same orientation.
    pub removed_duplicates: usize,
    /// Pairs of faces with one vertex cycle in opposite orientations, both dropped.
    pub removed_walls: usize,
}

impl RepairCounts {
    /// Whether any repair was made.
    pub fn any(&self) -> bool {
        *self != RepairCounts::default()
    }
}

/// An undirected edge as a map key.
fn key(a: usize, b: usize) -> (usize, usize) {
    (a.min(b), a.max(b))
}

/// Drops the faces `slivers` (increasing; each with all its vertices on one
/// line) from `faces` and `input_of`, inserting each one's vertices into the
/// sides of the other faces that run between two of its vertices with
/// others in between. Returns the number dropped.
pub(super) fn dissolve_slivers(
    faces: &mut Vec<Vec<usize>>,
    input_of: &mut Vec<usize>,
    slivers: &[usize],
    points: &[Point],
) -> usize {
    let mut is_sliver = vec![false; faces.len()];
    for &f in slivers {
        is_sliver[f] = true;
    }
    let lines: Vec<Vec<usize>> = slivers
        .iter()
        .map(|&f| along_line(&faces[f], points))
        .collect();
    let mut by_edge: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for (f, vs) in faces.iter().enumerate() {
        if is_sliver[f] {
            continue;
        }
        for k in 0..vs.len() {
            by_edge
                .entry(key(vs[k], vs[(k + 1) % vs.len()]))
                .or_default()
                .push(f);
        }
    }
    // a side made by one sliver's insertion may be another's long edge:
    // repeat until nothing changes (each pass only lengthens faces)
    loop {
        let mut changed = false;
        for line in &lines {
            for i in 0..line.len() {
                for j in i + 2..line.len() {
                    let Some(list) = by_edge.remove(&key(line[i], line[j])) else {
                        continue;
                    };
                    for f in list {
                        let vs = &mut faces[f];
                        let n = vs.len();
                        let Some(k) =
                            (0..n).find(|&k| key(vs[k], vs[(k + 1) % n]) == key(line[i], line[j]))
                        else {
                            continue;
                        };
                        let mut mid: Vec<usize> = line[i + 1..j].to_vec();
                        if vs[k] != line[i] {
                            mid.reverse();
                        }
                        let next = vs[(k + 1) % n];
                        let mut chain = vec![vs[k]];
                        chain.extend(&mid);
                        chain.push(next);
                        vs.splice(k + 1..k + 1, mid);
                        for w in chain.windows(2) {
                            by_edge.entry(key(w[0], w[1])).or_default().push(f);
                        }
                        changed = true;
                    }
                }
            }
        }
        if !changed {
            break;
        }
    }
    let mut f = 0;
    faces.retain(|_| {
        f += 1;
        !is_sliver[f - 1]
    });
    let mut f = 0;
    input_of.retain(|_| {
        f += 1;
        !is_sliver[f - 1]
    });
    slivers.len()
}

/// The distinct vertices of a face whose vertices all lie on one line, in
/// their order along it (exactly, by a coordinate that varies along it).
fn along_line(vs: &[usize], points: &[Point]) -> Vec<usize> {
    let mut line: Vec<usize> = vs.to_vec();
    line.sort_unstable();
    line.dedup();
    let first = &points[line[0]];
    let axis = (0..3)
        .find(|&k| {
            line.iter()
                .any(|&v| cmp_coordinate(&points[v], first, k) != Ordering::Equal)
        })
        .unwrap_or(0);
    line.sort_by(|&a, &b| cmp_coordinate(&points[a], &points[b], axis));
    line
}

/// A vertex cycle up to rotation: rotated to start at its smallest vertex,
/// read in the direction that makes it smaller; `true` when that is backwards.
fn cycle_key(vs: &[usize]) -> (Vec<usize>, bool) {
    let n = vs.len();
    let s = (0..n).min_by_key(|&k| vs[k]).unwrap_or(0);
    let fwd: Vec<usize> = (0..n).map(|k| vs[(s + k) % n]).collect();
    let rev: Vec<usize> = (0..n).map(|k| vs[(s + n - k) % n]).collect();
    if fwd <= rev {
        (fwd, false)
    } else {
        (rev, true)
    }
}

/// Drops exact duplicates among the polygons at the edges `crowded` (every
/// duplicate uses its edges more than twice, so no other polygon needs a
/// look): of the copies of one vertex cycle, those of opposite orientations
/// cancel in pairs and of the rest one is kept. Returns (duplicates removed,
/// wall pairs removed).
pub(super) fn remove_duplicates(
    polys: &mut Vec<Poly>,
    adj: &Adjacency,
    crowded: &[Vec<usize>],
) -> (usize, usize) {
    let mut candidates: Vec<usize> = crowded.iter().flatten().map(|&h| adj.half[h].2).collect();
    candidates.sort_unstable();
    candidates.dedup();
    let mut group_of: HashMap<Vec<usize>, usize> = HashMap::new();
    // for each cycle: the polygons running it forwards and backwards
    let mut groups: Vec<[Vec<usize>; 2]> = Vec::new();
    for &p in &candidates {
        let (k, backwards) = cycle_key(&polys[p].verts);
        let g = *group_of.entry(k).or_insert_with(|| {
            groups.push([Vec::new(), Vec::new()]);
            groups.len() - 1
        });
        groups[g][usize::from(backwards)].push(p);
    }
    let mut drop = vec![false; polys.len()];
    let (mut duplicates, mut walls) = (0, 0);
    for [fwd, back] in &groups {
        if fwd.len() + back.len() < 2 {
            continue;
        }
        let pairs = fwd.len().min(back.len());
        walls += pairs;
        let keep = match fwd.len().cmp(&back.len()) {
            Ordering::Greater => Some(fwd[0]),
            Ordering::Less => Some(back[0]),
            Ordering::Equal => None,
        };
        duplicates += fwd.len().max(back.len()) - pairs - usize::from(keep.is_some());
        for &p in fwd.iter().chain(back) {
            if Some(p) != keep {
                drop[p] = true;
            }
        }
    }
    if duplicates + walls > 0 {
        let mut p = 0;
        polys.retain(|_| {
            p += 1;
            !drop[p - 1]
        });
    }
    (duplicates, walls)
}

/// Pairs the half-edges of each edge in `crowded` (more than two half-edges)
/// by the faces' exact order around the edge: a face running the edge
/// against its direction (from the larger vertex number to the smaller)
/// has its material on the counter-clockwise side and pairs with the next
/// face in counter-clockwise order, which must run the edge the other way.
pub(super) fn split_edges(
    polys: &[Poly],
    adj: &mut Adjacency,
    crowded: &[Vec<usize>],
    points: &[Point],
    first_of: &[usize],
) -> Result<(), SolidError> {
    for group in crowded {
        let h0 = adj.half[group[0]];
        let (a, b) = (h0.0.min(h0.1), h0.0.max(h0.1));
        let error = || non_manifold_edge(group, &adj.half, polys, first_of);
        if group.len() % 2 == 1 {
            return Err(error());
        }
        let faces: Vec<(&Plane, bool)> = group
            .iter()
            .map(|&h| (&polys[adj.half[h].2].plane, adj.half[h].0 == a))
            .collect();
        let order = order_around_edge(&points[a], &points[b], &faces);
        let m = order.len();
        if (0..m).any(|k| faces[order[k]].1 == faces[order[(k + 1) % m]].1) {
            return Err(error());
        }
        for k in 0..m {
            let i = order[k];
            if !faces[i].1 {
                let j = order[(k + 1) % m];
                let (x, y) = (group[i], group[j]);
                adj.twin[x] = y;
                adj.twin[y] = x;
                adj.pairs.push((x.min(y), x.max(y)));
            }
        }
    }
    Ok(())
}

/// Gives each circuit of faces around a vertex after its first a new copy
/// of the vertex (appended to `points` and `first_of`), rewriting the
/// polygons and half-edges. Every half-edge must have its twin. Returns the
/// number of vertices split and, when there are any, which vertices share
/// their point with another (the split ones and their copies).
pub(super) fn split_vertices(
    polys: &mut [Poly],
    adj: &mut Adjacency,
    points: &mut Vec<Point>,
    first_of: &mut Vec<usize>,
) -> (usize, Option<Vec<bool>>) {
    let mut base = Vec::with_capacity(polys.len());
    let mut b = 0;
    for p in polys.iter() {
        base.push(b);
        b += p.verts.len();
    }
    let h_count = adj.half.len();
    let prev = |h: usize| {
        let p = adj.half[h].2;
        let (s, n) = (base[p], polys[p].verts.len());
        s + (h - s + n - 1) % n
    };
    let mut vertex_of = vec![usize::MAX; h_count];
    let mut seen = vec![false; points.len()];
    let mut split = vec![false; points.len()];
    let n0 = points.len();
    for h in 0..h_count {
        if vertex_of[h] != usize::MAX {
            continue;
        }
        let v = adj.half[h].0;
        let id = if seen[v] {
            split[v] = true;
            points.push(points[v].clone());
            first_of.push(first_of[v]);
            points.len() - 1
        } else {
            seen[v] = true;
            v
        };
        // the outgoing half-edges of one circuit around v
        let mut g = h;
        loop {
            vertex_of[g] = id;
            g = adj.twin[prev(g)];
            if g == h || g == usize::MAX || vertex_of[g] != usize::MAX {
                break;
            }
        }
    }
    if points.len() == n0 {
        return (0, None);
    }
    for (p, poly) in polys.iter_mut().enumerate() {
        for (i, v) in poly.verts.iter_mut().enumerate() {
            *v = vertex_of[base[p] + i];
        }
    }
    for h in 0..h_count {
        let p = adj.half[h].2;
        let (s, n) = (base[p], polys[p].verts.len());
        let next = s + (h - s + 1) % n;
        adj.half[h].0 = vertex_of[h];
        adj.half[h].1 = vertex_of[next];
    }
    let count = split.iter().filter(|&&s| s).count();
    let mut shared = split;
    shared.resize(points.len(), true);
    (count, Some(shared))
}
