//! Rotations about an axis fixed by two points, exactly.

use crate::affine::AffineMap;
use crate::number::{Int, Rational};
use crate::point::Point;

type RVec = [Rational; 3];

fn dot(a: &RVec, b: &RVec) -> Rational {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

fn cross(a: &RVec, b: &RVec) -> RVec {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

/// The part of `p − centre` perpendicular to `n`, and its component along `n`
/// (`(p − centre) · n`).
fn split(p: &Point, centre: &Point, n: &RVec, n2: &Rational) -> (RVec, Rational) {
    let (pc, cc) = (p.coords(), centre.coords());
    let d: RVec = [0, 1, 2].map(|i| &pc[i] - &cc[i]);
    let along = dot(&d, n);
    let f = &along / n2;
    ([0, 1, 2].map(|i| &d[i] - &f * &n[i]), along)
}

/// The rotation about the line through `centre` with direction `axis` that
/// takes `from` to `to`, exactly; `None` when there is none: `axis` is zero,
/// `from` lies on the axis, or the two points are at different heights along
/// the axis or at different distances from it.
///
/// With `u = axis / |axis|` and `w`, `w'` the parts of `from − centre` and
/// `to − centre` perpendicular to it, the angle has `cos θ = w · w' / |w|²`
/// and `sin θ / |axis| = (w × w') · axis / (|axis|² |w|²)`, both rational, so
/// the matrix `cos θ I + sin θ [u]× + (1 − cos θ) u uᵀ` is rational although
/// `|axis|` need not be.
pub fn rotation_about_axis(
    centre: &Point,
    axis: &[Int; 3],
    from: &Point,
    to: &Point,
) -> Option<AffineMap> {
    let n: RVec = axis.clone().map(Rational::from);
    let n2 = dot(&n, &n);
    if n2 == Rational::ZERO {
        return None;
    }
    let (w, ha) = split(from, centre, &n, &n2);
    let (w2, hb) = split(to, centre, &n, &n2);
    let r2 = dot(&w, &w);
    if ha != hb || r2 == Rational::ZERO || r2 != dot(&w2, &w2) {
        return None;
    }
    let cos = dot(&w, &w2) / &r2;
    let s = dot(&cross(&w, &w2), &n) / (&n2 * &r2);
    let one_minus = (Rational::ONE - &cos) / &n2;
    // [n]× v = n × v
    let skew = [
        [Rational::ZERO, -n[2].clone(), n[1].clone()],
        [n[2].clone(), Rational::ZERO, -n[0].clone()],
        [-n[1].clone(), n[0].clone(), Rational::ZERO],
    ];
    let m: [[Rational; 3]; 3] = [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| {
            let diag = if i == j { cos.clone() } else { Rational::ZERO };
            diag + &s * &skew[i][j] + &one_minus * (&n[i] * &n[j])
        })
    });
    let c = centre.coords();
    let mc = crate::affine::mat_vec(&m, &c);
    let t = [0, 1, 2].map(|i| &c[i] - &mc[i]);
    Some(AffineMap {
        matrix: m,
        translation: t,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quarter_turn_about_a_vertical_axis_and_refusals() {
        let c = Point::from_ints(1, 1, 0);
        let up = [0, 0, 5].map(Int::from);
        let m = rotation_about_axis(
            &c,
            &up,
            &Point::from_ints(2, 1, 3),
            &Point::from_ints(1, 2, 3),
        )
        .unwrap();
        assert!(m.is_orthogonal());
        assert_eq!(m.determinant(), Rational::ONE);
        assert_eq!(
            m.apply(&Point::from_ints(1, 0, 7)),
            Point::from_ints(2, 1, 7)
        );
        assert_eq!(m.apply(&c), c);
        // a tilted axis: the 120° turn about (1, 1, 1) permutes the axes
        let o = Point::from_ints(0, 0, 0);
        let diag = [1, 1, 1].map(Int::from);
        let m = rotation_about_axis(
            &o,
            &diag,
            &Point::from_ints(1, 0, 0),
            &Point::from_ints(0, 1, 0),
        )
        .unwrap();
        assert_eq!(
            m.apply(&Point::from_ints(0, 0, 1)),
            Point::from_ints(1, 0, 0)
        );
        // different heights, different radii, a point on the axis
        let p = Point::from_ints(1, 0, 0);
        assert!(rotation_about_axis(&o, &up, &p, &Point::from_ints(0, 1, 1)).is_none());
        assert!(rotation_about_axis(&o, &up, &p, &Point::from_ints(0, 2, 0)).is_none());
        assert!(rotation_about_axis(&o, &up, &o, &o).is_none());
    }
}
