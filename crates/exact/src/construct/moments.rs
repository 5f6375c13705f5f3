//! Second moments of a region bounded by closed polygons, exactly.

use super::triple;
use crate::number::{Int, Rational};
use crate::point::Point;
use std::ops::{Add, AddAssign, Mul, Sub};

/// 120 times the second moments `∫ x_i x_j dV` (about the origin) of the
/// region bounded by the closed polygon set `loops` over `points`, exactly,
/// as a symmetric matrix.
///
/// Each loop is fanned from its first vertex, and each fan triangle
/// `(a, b, c)` with the origin spans a tetrahedron of signed volume
/// `D / 6`, `D = a · (b × c)`, whose second moments are
/// `D / 120 · (a_i a_j + b_i b_j + c_i c_j + s_i s_j)` with `s = a + b + c`;
/// the signed sum over a closed surface is the region's (the same
/// decomposition as [`polygon_moments`](super::polygon_moments)).
pub fn polygon_second_moments<'a>(
    points: &[Point],
    loops: impl Iterator<Item = &'a [usize]>,
) -> [[Rational; 3]; 3] {
    if points.iter().all(Point::is_integral) {
        let coord = |v: usize| {
            let h = points[v].homogeneous();
            [h[0].clone(), h[1].clone(), h[2].clone()]
        };
        return fan_second_moments(loops, coord, || Int::ZERO).map(|r| r.map(Rational::from));
    }
    fan_second_moments(loops, |v| points[v].coords(), || Rational::ZERO)
}

/// [`polygon_second_moments`] in the number type of `coord`.
fn fan_second_moments<'a, N>(
    loops: impl Iterator<Item = &'a [usize]>,
    coord: impl Fn(usize) -> [N; 3],
    zero: impl Fn() -> N,
) -> [[N; 3]; 3]
where
    N: Add<Output = N> + Sub<Output = N> + AddAssign,
    for<'x> &'x N: Mul<&'x N, Output = N> + Mul<N, Output = N> + Add<&'x N, Output = N>,
{
    let mut m = [0, 1, 2].map(|_| [0, 1, 2].map(|_| zero()));
    for l in loops {
        let a = coord(l[0]);
        for k in 1..l.len() - 1 {
            let (b, c) = (coord(l[k]), coord(l[k + 1]));
            let det = triple(&a, &b, &c);
            let s = [0, 1, 2].map(|i| &(&a[i] + &b[i]) + &c[i]);
            for i in 0..3 {
                for j in i..3 {
                    let sum = &a[i] * &a[j] + &b[i] * &b[j] + &c[i] * &c[j] + &s[i] * &s[j];
                    m[i][j] += &det * sum;
                }
            }
        }
    }
    // the lower triangle mirrors the upper one
    let [m0, m1, m2] = m;
    let copy = |x: &N| x + &zero();
    [
        [copy(&m0[0]), copy(&m0[1]), copy(&m0[2])],
        [copy(&m0[1]), copy(&m1[1]), copy(&m1[2])],
        [copy(&m0[2]), copy(&m1[2]), copy(&m2[2])],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use steinitz_base::cube;

    #[test]
    fn second_moments_of_unit_cube_and_corner_tetrahedron() {
        // [0, 1]³: ∫x² = 1/3, ∫xy = 1/4
        let pts: Vec<Point> = (0..8)
            .map(|i| {
                let c = cube::corner(i).map(i64::from);
                Point::from_ints(c[0], c[1], c[2])
            })
            .collect();
        let m = polygon_second_moments(&pts, cube::FACES.iter().map(<[usize; 4]>::as_slice));
        for (i, row) in m.iter().enumerate() {
            for (j, x) in row.iter().enumerate() {
                let want = if i == j { 40 } else { 30 };
                assert_eq!(x, &Rational::from(want), "{i} {j}");
            }
        }
        // the tetrahedron (0, e1, e2, e3) with halves as coordinates (the
        // rational path): ∫x² = 1/60 · (1/2)^5, ∫xy = 1/120 · (1/2)^5
        let h = |x: i64, y: i64, z: i64| {
            Point::from_homogeneous(x.into(), y.into(), z.into(), 2.into()).unwrap()
        };
        let tet = [h(0, 0, 0), h(1, 0, 0), h(0, 1, 0), h(0, 0, 1)];
        let faces: [&[usize]; 4] = [&[0, 2, 1], &[0, 1, 3], &[0, 3, 2], &[1, 2, 3]];
        let m = polygon_second_moments(&tet, faces.into_iter());
        let r = |p: i64, q: i64| Rational::from_parts_signed(p.into(), q.into());
        assert_eq!(m[0][0], r(2, 32));
        assert_eq!(m[1][2], r(1, 32));
        assert_eq!(m[2][1], r(1, 32));
    }
}
