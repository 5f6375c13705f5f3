//! Welding: equal points become one vertex.
//!
//! Points are keyed by exact equality (hashed by their cached `f64`s where
//! those are exact integers, so the hash agrees with equality), numbered in
//! the order of their first occurrence. Afterwards every vertex is a
//! distinct exact point, and every face lists welded vertices with no
//! vertex repeated consecutively and at least three of them.

use crate::error::SolidError;
use crate::soup::Soup;
use std::collections::HashMap;
use steinitz_base::parallel::map_in_order;
use steinitz_exact::Point;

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

/// The faces over welded vertices, the soup face each one is, and how many
/// soup faces were dropped for having fewer than three vertices.
pub(super) type WeldedFaces = (Vec<Vec<usize>>, Vec<usize>, usize);

/// The soup's faces over the welded vertices, repeated consecutive vertices
/// (and a closing repeat of the first) dropped, with the soup face each one
/// is. A face left with fewer than three is an error, or dropped when
/// `repair` (it has no area; the count is the third value).
pub(super) fn welded_faces(
    soup: &Soup,
    remap: &[usize],
    repair: bool,
) -> Result<WeldedFaces, SolidError> {
    let all = map_in_order(soup.faces.len(), |f| {
        let mut vs: Vec<usize> = soup.faces[f].iter().map(|&v| remap[v]).collect();
        vs.dedup();
        while vs.len() > 1 && vs.first() == vs.last() {
            vs.pop();
        }
        if vs.len() < 3 {
            if repair {
                return Ok(Vec::new());
            }
            return Err(SolidError::ZeroAreaFace {
                face: f,
                line: soup.line(f),
                reason: format!("only {} distinct consecutive vertices", vs.len()),
            });
        }
        Ok(vs)
    })?;
    let dropped = all.iter().filter(|vs| vs.is_empty()).count();
    if dropped == 0 {
        let n = all.len();
        return Ok((all, (0..n).collect(), 0));
    }
    let (input_of, faces): (Vec<usize>, Vec<Vec<usize>>) = all
        .into_iter()
        .enumerate()
        .filter(|(_, vs)| !vs.is_empty())
        .unzip();
    Ok((faces, input_of, dropped))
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
