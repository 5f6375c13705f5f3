//! Welding: equal points become one vertex.
//!
//! Points are keyed by exact equality (hashed by their cached `f64`s where
//! those are exact integers, so the hash agrees with equality), numbered in
//! the order of their first occurrence. Afterwards every vertex is a
//! distinct exact point, and every face lists at least three welded
//! vertices, none twice (a face passing through a vertex twice is refused,
//! or split there when repairing).

use crate::error::SolidError;
use crate::soup::Soup;
use std::collections::HashMap;
use steinitz_base::parallel::map_in_order;
use steinitz_exact::construct::newell_plane;
use steinitz_exact::{Int, Point};

/// The welded points of a soup.
pub(crate) struct Welded {
    /// The distinct points, in the order of their first occurrence.
    pub points: Vec<Point>,
    /// Each one's position for the nearby realization (the file's, when known).
    pub approx: Vec<[f64; 3]>,
    /// The soup point each one first occurred as (for error messages).
    pub first_of: Vec<usize>,
    /// For each soup point, its welded vertex.
    pub remap: Vec<usize>,
}

/// Every face's vertices must be points of the soup.
pub(super) fn check_vertex_indices(soup: &Soup) -> Result<(), SolidError> {
    let count = soup.points.len();
    for (f, face) in soup.faces.iter().enumerate() {
        if let Some(&v) = face.iter().find(|&&v| v >= count) {
            return Err(SolidError::VertexOutOfRange {
                face: f,
                line: soup.line(f),
                vertex: v,
                count,
            });
        }
    }
    Ok(())
}

/// Welds equal points.
pub(crate) fn weld(soup: &Soup) -> Welded {
    let count = soup.points.len();
    let mut ids: HashMap<ByApprox<'_>, usize, BuildApproxHasher> =
        HashMap::with_capacity_and_hasher(count, BuildApproxHasher);
    let mut points: Vec<Point> = Vec::with_capacity(count);
    let mut approx: Vec<[f64; 3]> = Vec::with_capacity(count);
    let mut first_of: Vec<usize> = Vec::with_capacity(count);
    let remap: Vec<usize> = soup
        .points
        .iter()
        .enumerate()
        .map(|(i, p)| {
            *ids.entry(ByApprox(p)).or_insert_with(|| {
                points.push(p.clone());
                approx.push(match &soup.source_positions {
                    Some(s) => s[i],
                    None => p.to_f64(),
                });
                first_of.push(i);
                points.len() - 1
            })
        })
        .collect();
    drop(ids);
    Welded {
        points,
        approx,
        first_of,
        remap,
    }
}

/// The faces over welded vertices, the soup face each one is, how many
/// soup faces were dropped for having fewer than three vertices, and how
/// many were split for passing through a vertex twice.
pub(super) type WeldedFaces = (Vec<Vec<usize>>, Vec<usize>, usize, usize);

/// The soup's faces over the welded vertices, repeated consecutive vertices
/// (and a closing repeat of the first) dropped, with the soup face each one
/// is. A face left with fewer than three is an error, or dropped when
/// `repair` (it has no area; the count is the third value). A face passing
/// through one vertex twice as polygons side by side is an error, or split
/// there when `repair` into pieces that do not (the count is the fourth
/// value); one running around a hole that touches it is kept.
pub(super) fn welded_faces(
    soup: &Soup,
    remap: &[usize],
    points: &[Point],
    repair: bool,
) -> Result<WeldedFaces, SolidError> {
    // each soup face's pieces, and whether it was split
    let all = map_in_order(soup.faces.len(), |f| {
        let mut vs: Vec<usize> = soup.faces[f].iter().map(|&v| remap[v]).collect();
        close_up(&mut vs);
        if vs.len() < 3 {
            if repair {
                return Ok((Vec::new(), false));
            }
            return Err(SolidError::ZeroAreaFace {
                face: f,
                line: soup.line(f),
                reason: format!("only {} distinct consecutive vertices", vs.len()),
            });
        }
        let Some((i, _)) = repeated_vertex(&vs) else {
            return Ok((vec![vs], false));
        };
        let pieces = simple_pieces(vs.clone());
        if !all_turn_alike(points, &vs, &pieces) {
            // a loop around a hole that touches it: a valid face boundary
            return Ok((vec![vs], false));
        }
        if repair {
            return Ok((pieces, true));
        }
        Err(SolidError::SelfTouchingFace {
            face: f,
            line: soup.line(f),
            vertex: vs[i],
        })
    })?;
    let split = all.iter().filter(|(_, split)| *split).count();
    let dropped = all
        .iter()
        .filter(|(p, split)| p.is_empty() && !split)
        .count();
    let mut faces = Vec::with_capacity(all.len());
    let mut input_of = Vec::with_capacity(all.len());
    for (f, (pieces, _)) in all.into_iter().enumerate() {
        for p in pieces {
            faces.push(p);
            input_of.push(f);
        }
    }
    Ok((faces, input_of, dropped, split))
}

/// Drops repeated consecutive vertices and closing repeats of the first.
fn close_up(vs: &mut Vec<usize>) {
    vs.dedup();
    while vs.len() > 1 && vs.first() == vs.last() {
        vs.pop();
    }
}

/// The first pair of positions `(i, j)`, `i < j`, holding one vertex.
fn repeated_vertex(vs: &[usize]) -> Option<(usize, usize)> {
    if vs.len() <= 16 {
        for j in 1..vs.len() {
            if let Some(i) = vs[..j].iter().position(|&v| v == vs[j]) {
                return Some((i, j));
            }
        }
        return None;
    }
    let mut first = HashMap::with_capacity(vs.len());
    for (j, &v) in vs.iter().enumerate() {
        if let Some(&i) = first.get(&v) {
            return Some((i, j));
        }
        first.insert(v, j);
    }
    None
}

/// Whether every piece of a pinched polygon turns the way the whole does
/// (exact Newell normals): then the pieces are polygons side by side,
/// touching at corners. A piece turning the other way is a hole the loop
/// runs around, which the polygon keeps.
fn all_turn_alike(points: &[Point], whole: &[usize], pieces: &[Vec<usize>]) -> bool {
    let normal = |vs: &[usize]| newell_plane(points, vs).map(|p| p.normal().map(Clone::clone));
    let Some(n) = normal(whole) else {
        return false;
    };
    pieces.iter().all(|p| {
        normal(p).is_some_and(|m| {
            let dot = &m[0] * &n[0] + &m[1] * &n[1] + &m[2] * &n[2];
            dot > Int::ZERO
        })
    })
}

/// A cycle cut at its repeated vertices into cycles that pass through each
/// vertex once; pieces of fewer than three vertices (spikes) are dropped.
fn simple_pieces(vs: Vec<usize>) -> Vec<Vec<usize>> {
    let mut todo = vec![vs];
    let mut out = Vec::new();
    while let Some(mut vs) = todo.pop() {
        close_up(&mut vs);
        if vs.len() < 3 {
            continue;
        }
        match repeated_vertex(&vs) {
            None => out.push(vs),
            Some((i, j)) => {
                let inner: Vec<usize> = vs[i..j].to_vec();
                vs.drain(i + 1..=j);
                todo.push(vs);
                todo.push(inner);
            }
        }
    }
    out
}

/// A point as a welding key: equal as exact points, hashed by the bits of
/// its cached `f64`s where those are exact integers (equal points then have
/// equal bits, so the hash agrees with equality) with a cheap
/// multiplicative hasher.
#[derive(PartialEq, Eq)]
struct ByApprox<'a>(&'a Point);

impl std::hash::Hash for ByApprox<'_> {
    fn hash<H: std::hash::Hasher>(&self, state: &mut H) {
        // only exactly represented integers (below 2^53) are hashed: every
        // constructor gives those the same f64, whatever it rounds larger ones to
        for v in self.0.homogeneous_approx() {
            let exact = v.abs() < 9_007_199_254_740_992.0;
            state.write_u64(if exact { v.to_bits() } else { u64::MAX });
        }
    }
}

/// Builds [`ApproxHasher`]s.
#[derive(Clone, Copy, Default)]
struct BuildApproxHasher;

impl std::hash::BuildHasher for BuildApproxHasher {
    type Hasher = ApproxHasher;
    fn build_hasher(&self) -> ApproxHasher {
        ApproxHasher(0)
    }
}

/// Multiply-rotate hashing of 64-bit words (not for untrusted keys'
/// denial-of-service resistance; welding only needs a good spread).
struct ApproxHasher(u64);

impl std::hash::Hasher for ApproxHasher {
    fn write(&mut self, bytes: &[u8]) {
        for chunk in bytes.chunks(8) {
            let mut b = [0u8; 8];
            b[..chunk.len()].copy_from_slice(chunk);
            self.write_u64(u64::from_le_bytes(b));
        }
    }
    fn write_u64(&mut self, v: u64) {
        self.0 = (self.0.rotate_left(5) ^ v).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn finish(&self) -> u64 {
        // fold the high bits down: hashbrown takes its bucket from the low bits
        self.0 ^ (self.0 >> 29) ^ (self.0 >> 47)
    }
}
