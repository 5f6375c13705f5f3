//! The sign of the volume enclosed by a closed set of polygons.
//!
//! Six times the signed volume is the sum, over a fan of every polygon, of
//! the 3×3 determinants of the triangles' corners (the tetrahedra on the
//! origin). The sign is decided exactly in one of two ways:
//!
//! - **small integers**: when all points, scaled by the lcm `L` of their
//!   denominators, are integers below `2^40` ([`VolumeFrame::new`] scales
//!   them once for all polygon sets over the same points), each determinant
//!   is below `2^123` and the sum `L³ · 6 V` is added up in `i128` with
//!   overflow checks; large polygon sets are split into chunks of
//!   [`PAR_MIN`] polygons summed on all threads (a chunk's overflow, like a
//!   serial one, hands the decision on);
//! - **exact rationals** otherwise: integral triangles in big integers, the
//!   others in rationals.
//!
//! Both are exact, so the answer does not depend on the path, the split or
//! the thread count.

use crate::construct::triple;
use crate::number::{Int, Rational};
use crate::plane::gcd_u64;
use crate::point::Point;
use crate::predicates::{det3_exact, det3_i128, sign_i128, Sign};
use rayon::prelude::*;
use steinitz_base::parallel::PAR_MIN;

/// Scaled coordinates below this (`2^40`) keep every fan determinant below `2^123`.
const LIMIT: i64 = 1 << 40;

/// The points a family of polygon sets is made of, with their small-integer
/// scaling when there is one.
///
/// Invariant: `scaled`, when present, holds `L · p` for every point `p`,
/// where `L` is the lcm of the points' denominators, each coordinate an
/// integer below `2^40` in magnitude (and `L < 2^40`).
pub struct VolumeFrame<'p> {
    points: &'p [Point],
    scaled: Option<Vec<[i64; 3]>>,
}

impl<'p> VolumeFrame<'p> {
    /// The frame of `points` (scaled once here, `O(n)`).
    pub fn new(points: &'p [Point]) -> VolumeFrame<'p> {
        VolumeFrame {
            points,
            scaled: scaled_points(points),
        }
    }

    /// Whether the small-integer path is available.
    pub fn is_small(&self) -> bool {
        self.scaled.is_some()
    }

    /// The sign of the volume enclosed by the `count` polygons
    /// `polygon(0), …, polygon(count − 1)` (vertex indices into the points,
    /// each polygon at least three vertices, the set closed and
    /// consistently oriented): `Positive` when their orientation encloses
    /// positive volume (counter-clockwise seen from outside).
    pub fn sign<'a, F>(&self, count: usize, polygon: F) -> Sign
    where
        F: Fn(usize) -> &'a [usize] + Sync,
    {
        if let Some(scaled) = &self.scaled {
            if let Some(s) = sign_small_par(count, &polygon, scaled) {
                return s;
            }
            if let Some(sum) = six_volume_small((0..count).map(&polygon), scaled) {
                return sign_i128(sum);
            }
        }
        Sign::of_rational(&six_volume((0..count).map(&polygon), self.points))
    }
}

/// The sign of the volume of the polygons over `points` (see [`VolumeFrame::sign`]).
pub fn volume_sign(points: &[Point], polygons: &[&[usize]]) -> Sign {
    VolumeFrame::new(points).sign(polygons.len(), |i| polygons[i])
}

/// [`six_volume_small`] of large polygon sets on all threads, in chunks of
/// [`PAR_MIN`] polygons; `None` for small sets or when a partial sum
/// overflows.
fn sign_small_par<'a, F>(count: usize, polygon: &F, scaled: &[[i64; 3]]) -> Option<Sign>
where
    F: Fn(usize) -> &'a [usize] + Sync,
{
    if count < PAR_MIN {
        return None;
    }
    let sums: Vec<Option<i128>> = (0..count.div_ceil(PAR_MIN))
        .into_par_iter()
        .map(|k| {
            let chunk = k * PAR_MIN..((k + 1) * PAR_MIN).min(count);
            six_volume_small(chunk.map(polygon), scaled)
        })
        .collect();
    let mut sum: i128 = 0;
    for s in sums {
        sum = sum.checked_add(s?)?;
    }
    Some(sign_i128(sum))
}

/// The points times the lcm `L` of all their denominators, as integers below
/// `2^40` in magnitude; `None` when `L` or a scaled coordinate reaches `2^40`.
fn scaled_points(points: &[Point]) -> Option<Vec<[i64; 3]>> {
    let mut l: i64 = 1;
    for p in points {
        let w = p.small_homogeneous()?[3];
        if l % w != 0 {
            // l and w are positive
            let g = gcd_u64(l.unsigned_abs(), w.unsigned_abs()) as i64;
            l = (l / g).checked_mul(w)?;
            if l >= LIMIT {
                return None;
            }
        }
    }
    let mut scaled: Vec<[i64; 3]> = Vec::with_capacity(points.len());
    for p in points {
        let h = p.small_homogeneous()?;
        let f = l / h[3];
        let mut x = [0i64; 3];
        for i in 0..3 {
            let c = h[i].checked_mul(f)?;
            if c.abs() >= LIMIT {
                return None;
            }
            x[i] = c;
        }
        scaled.push(x);
    }
    Some(scaled)
}

/// `L³` times six times the volume of the polygons, from the scaled points:
/// the sum of the fan triangles' determinants in `i128`; `None` on overflow.
fn six_volume_small<'a>(
    polys: impl Iterator<Item = &'a [usize]>,
    scaled: &[[i64; 3]],
) -> Option<i128> {
    let scale = |v: usize| scaled[v].map(i128::from);
    let mut sum: i128 = 0;
    for vs in polys {
        let a = scale(vs[0]);
        for k in 1..vs.len() - 1 {
            let m = [a, scale(vs[k]), scale(vs[k + 1])];
            sum = sum.checked_add(det3_i128(&m))?;
        }
    }
    Some(sum)
}

/// Six times the signed volume enclosed by the polygons, exactly.
fn six_volume<'a>(polys: impl Iterator<Item = &'a [usize]>, points: &[Point]) -> Rational {
    let mut s = Rational::ZERO;
    let mut si = Int::ZERO;
    for vs in polys {
        for k in 1..vs.len() - 1 {
            let (a, b, c) = (&points[vs[0]], &points[vs[k]], &points[vs[k + 1]]);
            if a.is_integral() && b.is_integral() && c.is_integral() {
                let m = [a, b, c].map(|p| {
                    let h = p.homogeneous();
                    [h[0].clone(), h[1].clone(), h[2].clone()]
                });
                si += det3_exact(&m);
            } else {
                s += triple(&a.coords(), &b.coords(), &c.coords());
            }
        }
    }
    s + Rational::from(si)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// The six faces of the box `[0, a] × [0, b] × [0, c]`, counter-clockwise
    /// seen from outside (the cube's, over [`box_points`]).
    const BOX: [[usize; 4]; 6] = steinitz_base::cube::FACES;

    /// The corners of the box `[0, a] × [0, b] × [0, c]` for `hi = [a, b, c]`,
    /// moved by `shift`, in the cube's corner numbering.
    fn box_points(hi: [Rational; 3], shift: [Rational; 3]) -> Vec<Point> {
        (0..8)
            .map(|i| {
                let bits = steinitz_base::cube::corner(i);
                let bit = |k: usize| {
                    if bits[k] == 1 {
                        hi[k].clone()
                    } else {
                        Rational::ZERO
                    }
                };
                Point::from_rationals(&[0, 1, 2].map(|k| bit(k) + &shift[k]))
            })
            .collect()
    }

    fn r(p: i64, q: u64) -> Rational {
        Rational::from_parts(Int::from(p), q.into())
    }

    #[test]
    fn boxes_and_their_mirror_images() {
        let faces: Vec<&[usize]> = BOX.iter().map(<[usize; 4]>::as_slice).collect();
        let reversed: Vec<Vec<usize>> = BOX
            .iter()
            .map(|f| f.iter().rev().copied().collect())
            .collect();
        let reversed: Vec<&[usize]> = reversed.iter().map(Vec::as_slice).collect();
        for (hi, shift) in [
            ([r(1, 1), r(2, 1), r(3, 1)], [r(0, 1), r(0, 1), r(0, 1)]),
            ([r(1, 3), r(2, 7), r(5, 1)], [r(-4, 9), r(1, 2), r(7, 5)]),
            // beyond the small-integer path: 2^45 and a denominator of 3^30
            (
                [r(1 << 45, 1), r(1, 1), r(1, 1)],
                [r(1, 3u64.pow(30)), r(0, 1), r(0, 1)],
            ),
        ] {
            let pts = box_points(hi, shift);
            assert_eq!(volume_sign(&pts, &faces), Sign::Positive);
            assert_eq!(volume_sign(&pts, &reversed), Sign::Negative);
        }
        let flat = box_points([r(1, 1), r(1, 1), r(0, 1)], [r(0, 1), r(0, 1), r(0, 1)]);
        assert_eq!(volume_sign(&flat, &faces), Sign::Zero);
    }

    #[test]
    fn large_sets_split_across_threads_agree_with_the_exact_sum() {
        // many copies of one box's faces plus one reversed copy fewer: the
        // parallel chunks, the serial sum and the rational sum must agree
        let pts = box_points([r(3, 1), r(5, 1), r(7, 1)], [r(-1, 1), r(2, 1), r(0, 1)]);
        let copies = PAR_MIN / 6 + 10;
        let mut polys: Vec<Vec<usize>> = Vec::new();
        for _ in 0..copies {
            polys.extend(BOX.iter().map(|f| f.to_vec()));
        }
        for _ in 0..copies - 1 {
            polys.extend(
                BOX.iter()
                    .map(|f| f.iter().rev().copied().collect::<Vec<_>>()),
            );
        }
        let frame = VolumeFrame::new(&pts);
        assert!(frame.is_small());
        for threads in [1, 3] {
            let s = steinitz_base::parallel::with_threads(threads, || {
                frame.sign(polys.len(), |i| polys[i].as_slice())
            });
            assert_eq!(s, Sign::Positive);
        }
        let exact = six_volume(polys.iter().map(Vec::as_slice), &pts);
        assert_eq!(exact, Rational::from(Int::from(6 * 3 * 5 * 7)));
    }

    proptest! {
        /// The fast path and the rational sum agree in sign on random
        /// (not necessarily closed) polygon sets over small rational points.
        #[test]
        fn small_and_exact_sums_agree(
            coords in proptest::collection::vec(([-50i64..50, -50i64..50, -50i64..50], 1u64..6), 4..12),
            polys in proptest::collection::vec(proptest::collection::vec(0usize..12, 3..6), 1..12),
        ) {
            let pts: Vec<Point> = coords
                .iter()
                .map(|(c, w)| Point::from_rationals(&c.map(|x| r(x, *w))))
                .collect();
            let polys: Vec<Vec<usize>> = polys
                .into_iter()
                .map(|p| p.into_iter().map(|v| v % pts.len()).collect())
                .collect();
            let slices: Vec<&[usize]> = polys.iter().map(Vec::as_slice).collect();
            let frame = VolumeFrame::new(&pts);
            prop_assert!(frame.is_small());
            let exact = Sign::of_rational(&six_volume(slices.iter().copied(), &pts));
            prop_assert_eq!(frame.sign(slices.len(), |i| slices[i]), exact);
        }
    }
}
