//! Exact geometric predicates, each a floating-point filter with an exact
//! big-integer fallback.
//!
//! Every filter evaluates the predicate's polynomial on the `f64`
//! approximations of the exact integers and compares the result with an
//! a-priori bound on its rounding error (a multiple of the machine epsilon
//! times the permanent, the same polynomial on absolute values). When the
//! value is farther from zero than the bound the sign is certain; otherwise
//! the polynomial is evaluated again in exact integer arithmetic. No answer
//! depends on a tolerance.

use crate::number::{Int, Rational};
use crate::plane::Plane;
use crate::point::Point;

pub mod triangles;
pub mod volume;

/// The sign of an exact quantity.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Sign {
    /// Less than zero.
    Negative,
    /// Exactly zero.
    Zero,
    /// Greater than zero.
    Positive,
}

impl Sign {
    /// The sign of an exact integer.
    pub fn of(v: &Int) -> Sign {
        if v.is_zero() {
            Sign::Zero
        } else if *v > Int::ZERO {
            Sign::Positive
        } else {
            Sign::Negative
        }
    }

    /// The sign of an exact rational.
    pub fn of_rational(v: &Rational) -> Sign {
        Sign::of(v.numerator())
    }

    /// The opposite sign.
    pub fn flip(self) -> Sign {
        match self {
            Sign::Negative => Sign::Positive,
            Sign::Zero => Sign::Zero,
            Sign::Positive => Sign::Negative,
        }
    }
}

/// Where a point lies relative to an oriented plane.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Side {
    /// Strictly inside: `n·x < d`.
    Below,
    /// On the plane.
    On,
    /// Strictly outside, on the side the normal points to: `n·x > d`.
    Above,
}

/// Unit roundoff of `f64`.
const U: f64 = f64::EPSILON / 2.0;

/// `2^53`: every `f64` of smaller magnitude that approximates an integer to
/// nearest *is* that integer (integers up to `2^53` are representable, and
/// rounding is monotone, so a larger integer never rounds below `2^53`).
const EXACT_F64_LIMIT: f64 = 9_007_199_254_740_992.0;

/// The integers whose nearest `f64`s are `approx`, when all of them are
/// smaller than `limit ≤ 2^53` in magnitude (then the `f64`s are exact).
pub(crate) fn small_ints<const N: usize>(approx: &[f64; N], limit: f64) -> Option<[i64; N]> {
    debug_assert!(limit <= EXACT_F64_LIMIT);
    if approx.iter().all(|v| v.abs() < limit) {
        Some(approx.map(|v| v as i64))
    } else {
        None
    }
}

/// The integers of [`small_ints`] below `2^53`.
pub(crate) fn exact_ints<const N: usize>(approx: &[f64; N]) -> Option<[i64; N]> {
    small_ints(approx, EXACT_F64_LIMIT)
}

/// The sign of a machine integer.
pub(crate) fn sign_i128(v: i128) -> Sign {
    match v.cmp(&0) {
        std::cmp::Ordering::Less => Sign::Negative,
        std::cmp::Ordering::Equal => Sign::Zero,
        std::cmp::Ordering::Greater => Sign::Positive,
    }
}

/// Decides the sign of `value` when its rounding error is at most `bound`.
fn filtered(value: f64, bound: f64) -> Option<Sign> {
    if !value.is_finite() || !bound.is_finite() {
        return None;
    }
    if value > bound {
        Some(Sign::Positive)
    } else if value < -bound {
        Some(Sign::Negative)
    } else if bound == 0.0 {
        // every term was an exact zero (a nonzero integer never rounds to 0)
        Some(Sign::Zero)
    } else {
        None
    }
}

/// The side of `p` relative to `plane`, exactly.
pub fn side(plane: &Plane, p: &Point) -> Side {
    let s = side_sign(plane, p);
    match s {
        Sign::Negative => Side::Below,
        Sign::Zero => Side::On,
        Sign::Positive => Side::Above,
    }
}

/// The sign of `A x + B y + C z − D w` for the plane's coefficients and the
/// point's homogeneous coordinates (`w > 0`, so this is the sign of
/// `n·p − d`).
pub fn side_sign(plane: &Plane, p: &Point) -> Sign {
    if let Some(s) = side_sign_from_approx(plane.approx(), p.homogeneous_approx()) {
        return s;
    }
    Sign::of(&side_value(plane, p))
}

/// [`side_sign`] from the nearest `f64`s alone — of the plane's
/// coefficients ([`Plane::approx`]) and of the point's homogeneous
/// coordinates ([`Point::homogeneous_approx`]) — when they decide it: by the
/// float filter, or exactly in `i128` when every integer is below `2^53`
/// (then the `f64`s are the integers). `None` when only the exact integers
/// can tell.
pub fn side_sign_from_approx(a: &[f64; 4], x: &[f64; 4]) -> Option<Sign> {
    let t = [a[0] * x[0], a[1] * x[1], a[2] * x[2], -(a[3] * x[3])];
    let value = (t[0] + t[1]) + (t[2] + t[3]);
    let perm = t[0].abs() + t[1].abs() + t[2].abs() + t[3].abs();
    // inputs ≤ 2u each (two factors), product u, three sums 3u: 8u; 12u leaves room
    if let Some(s) = filtered(value, 12.0 * U * perm) {
        return Some(s);
    }
    // exact in i128 when every integer is below 2^53: four products below
    // 2^106 and their sum below 2^108
    if let (Some(c), Some(h)) = (exact_ints(a), exact_ints(x)) {
        let m = |i: usize| c[i] as i128 * h[i] as i128;
        return Some(sign_i128(m(0) + m(1) + m(2) - m(3)));
    }
    None
}

/// `A x + B y + C z − D w` for the plane's coefficients and the point's
/// homogeneous coordinates, exactly: `w` times `n·p − d`, so its sign is
/// [`side_sign`] and `|value| / (w |n|)` is the distance of `p` from the plane.
pub fn side_value(plane: &Plane, p: &Point) -> Int {
    let c = plane.coefficients();
    let h = p.homogeneous();
    &c[0] * &h[0] + &c[1] * &h[1] + &c[2] * &h[2] - &c[3] * &h[3]
}

/// Orientation of four points: `Positive` when `d` lies above the plane
/// through `a, b, c` oriented by the right-hand rule (normal
/// `(b − a) × (c − a)`), `Zero` when the four are coplanar.
pub fn orient3d(a: &Point, b: &Point, c: &Point, d: &Point) -> Sign {
    if a.is_integral() && b.is_integral() && c.is_integral() && d.is_integral() {
        return orient3d_integral(a, b, c, d);
    }
    orient3d_homogeneous(a, b, c, d)
}

fn orient3d_integral(a: &Point, b: &Point, c: &Point, d: &Point) -> Sign {
    let pa = a.homogeneous_approx();
    let rows = [b, c, d].map(|p| {
        let q = p.homogeneous_approx();
        [q[0] - pa[0], q[1] - pa[1], q[2] - pa[2]]
    });
    let mags = [b, c, d].map(|p| {
        let q = p.homogeneous_approx();
        [
            q[0].abs() + pa[0].abs(),
            q[1].abs() + pa[1].abs(),
            q[2].abs() + pa[2].abs(),
        ]
    });
    let value = det3(&rows);
    let perm = perm3(&mags);
    // entries: input rounding + subtraction ≤ 3u relative to the magnitudes;
    // three factors, a product and the sums of six terms: well under 24u
    if let Some(s) = filtered(value, 24.0 * U * perm) {
        return s;
    }
    // exact in i128 when every coordinate is below 2^39 (differences below
    // 2^40, |det| ≤ 6·2^120)
    let small = [a, b, c, d].map(|p| small_ints(p.homogeneous_approx(), SMALL_DIFF_LIMIT));
    if let [Some(pa), Some(pb), Some(pc), Some(pd)] = small {
        let r = [pb, pc, pd].map(|q| [0, 1, 2].map(|k| q[k] as i128 - pa[k] as i128));
        return sign_i128(det3_i128(&r));
    }
    let ha = a.homogeneous();
    let r = [b, c, d].map(|p| {
        let h = p.homogeneous();
        [&h[0] - &ha[0], &h[1] - &ha[1], &h[2] - &ha[2]]
    });
    Sign::of(&det3_exact(&r))
}

fn orient3d_homogeneous(a: &Point, b: &Point, c: &Point, d: &Point) -> Sign {
    let rows = [a, b, c, d].map(|p| *p.homogeneous_approx());
    let value = det4(&rows);
    let abs_rows = rows.map(|r| r.map(f64::abs));
    let perm = det4_perm(&abs_rows);
    if let Some(s) = filtered(-value, 48.0 * U * perm) {
        return s;
    }
    let rows = [a, b, c, d].map(|p| p.homogeneous().clone());
    Sign::of(&-det4_exact(&rows))
}

/// The side of the plane through `a, b, c` a direction points to: the sign
/// of `n · ((b − a) × (c − a))`, `Positive` when `n` points where
/// [`orient3d`] says a point is above (as `orient3d(a, b, c, a + n)`),
/// `Zero` when `n` is parallel to the plane or the points are on a line.
/// `n` is taken exactly (every finite `f64` is a dyadic rational); non-finite
/// components give `Zero`.
pub fn orient3d_direction(a: &Point, b: &Point, c: &Point, n: [f64; 3]) -> Sign {
    if n.iter().any(|x| !x.is_finite()) {
        return Sign::Zero;
    }
    // the direction is the point at infinity (n, 0): the homogeneous
    // determinant of orient3d with an exact last row
    let rows = [
        *a.homogeneous_approx(),
        *b.homogeneous_approx(),
        *c.homogeneous_approx(),
        [n[0], n[1], n[2], 0.0],
    ];
    let value = det4(&rows);
    let perm = det4_perm(&rows.map(|r| r.map(f64::abs)));
    if let Some(s) = filtered(-value, 48.0 * U * perm) {
        return s;
    }
    // n times a power of two that makes its components integers (finite, checked above)
    let n = n.map(|x| crate::number::rational_from_f64(x).unwrap_or(Rational::ZERO));
    let scale = n
        .iter()
        .map(|r| r.denominator().clone())
        .fold(dashu_int::UBig::ONE, Ord::max);
    let scale = Rational::from(Int::from(scale));
    let d = n.map(|r| (r * &scale).numerator().clone());
    let [d0, d1, d2] = d;
    let rows = [
        a.homogeneous().clone(),
        b.homogeneous().clone(),
        c.homogeneous().clone(),
        [d0, d1, d2, Int::ZERO],
    ];
    Sign::of(&-det4_exact(&rows))
}

/// Orientation of three points projected along coordinate axis `axis`
/// (0, 1 or 2): the sign of the 2D orientation in the remaining coordinates
/// taken in cyclic order (`(y, z)`, `(z, x)` or `(x, y)`). `Positive` means
/// counter-clockwise seen from the positive end of `axis`.
pub fn orient2d_in_plane(a: &Point, b: &Point, c: &Point, axis: usize) -> Sign {
    let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
    let rows = [a, b, c].map(|p| {
        let q = p.homogeneous_approx();
        [q[i], q[j], q[3]]
    });
    let value = det3(&rows);
    let perm = perm3(&rows.map(|r| r.map(f64::abs)));
    if let Some(s) = filtered(value, 16.0 * U * perm) {
        return s;
    }
    // exact in i128 when every entry is below 2^40 (|det| ≤ 6·2^120)
    let small = [a, b, c].map(|p| small_ints(p.homogeneous_approx(), SMALL_DET3_LIMIT));
    if let [Some(x), Some(y), Some(z)] = small {
        let r = [x, y, z].map(|q| [q[i] as i128, q[j] as i128, q[3] as i128]);
        return sign_i128(det3_i128(&r));
    }
    let rows = [a, b, c].map(|p| {
        let h = p.homogeneous();
        [h[i].clone(), h[j].clone(), h[3].clone()]
    });
    Sign::of(&det3_exact(&rows))
}

/// The sign of `det(p, q, r) = p · (q × r)` for the points taken as vectors
/// from the origin: `Positive` when `r` lies above the plane through the
/// origin, `p` and `q` (right-hand rule), as [`orient3d`] with the origin as
/// its first point.
pub fn det3_sign(p: &Point, q: &Point, r: &Point) -> Sign {
    // the homogeneous xyz are the coordinates times w > 0: same sign
    let rows = [p, q, r].map(|a| {
        let h = a.homogeneous_approx();
        [h[0], h[1], h[2]]
    });
    let value = det3(&rows);
    let perm = perm3(&rows.map(|r| r.map(f64::abs)));
    if let Some(s) = filtered(value, 16.0 * U * perm) {
        return s;
    }
    // exact in i128 when every entry is below 2^40 (|det| ≤ 6·2^120)
    let small = [p, q, r].map(|a| small_ints(a.homogeneous_approx(), SMALL_DET3_LIMIT));
    if let [Some(x), Some(y), Some(z)] = small {
        let m = [x, y, z].map(|h| [h[0] as i128, h[1] as i128, h[2] as i128]);
        return sign_i128(det3_i128(&m));
    }
    let m = [p, q, r].map(|a| {
        let h = a.homogeneous();
        [h[0].clone(), h[1].clone(), h[2].clone()]
    });
    Sign::of(&det3_exact(&m))
}

/// True when the three points lie on one line (two or three of them equal included).
pub fn collinear(a: &Point, b: &Point, c: &Point) -> bool {
    let (ha, hb, hc) = (a.homogeneous(), b.homogeneous(), c.homogeneous());
    // the differences scaled by the positive factors w_a·w_b and w_a·w_c
    let u: [Int; 3] = [0, 1, 2].map(|i| &hb[i] * &ha[3] - &ha[i] * &hb[3]);
    let v: [Int; 3] = [0, 1, 2].map(|i| &hc[i] * &ha[3] - &ha[i] * &hc[3]);
    crate::vector::is_zero(&crate::vector::cross(&u, &v))
}

/// The sign of `n · d` for the plane's normal `n` and a direction `d`:
/// `Positive` when `d` points out of the plane's material side (towards
/// where [`side`] answers `Above`).
pub fn normal_dot_sign(plane: &Plane, d: &[Int; 3]) -> Sign {
    let n = plane.normal();
    Sign::of(&(n[0] * &d[0] + n[1] * &d[1] + n[2] * &d[2]))
}

/// Whether the edge `from → to` between the faces with planes `first` and
/// `second` is convex (`Positive`), reflex (`Negative`) or flat (`Zero`),
/// where `first` is the face whose boundary runs `from → to` (outer loops
/// counter-clockwise seen from outside): the sign of
/// `(n_first × n_second) · (to − from)`.
pub fn edge_convexity(first: &Plane, second: &Plane, from: &Point, to: &Point) -> Sign {
    let (n0, n1) = (first.normal(), second.normal());
    let p = from.homogeneous();
    let q = to.homogeneous();
    // the direction scaled by the positive factor w_p·w_q
    let d: [Int; 3] = [0, 1, 2].map(|i| &q[i] * &p[3] - &p[i] * &q[3]);
    let cross = [
        n0[1] * n1[2] - n0[2] * n1[1],
        n0[2] * n1[0] - n0[0] * n1[2],
        n0[0] * n1[1] - n0[1] * n1[0],
    ];
    Sign::of(&(&cross[0] * &d[0] + &cross[1] * &d[1] + &cross[2] * &d[2]))
}

/// The counter-clockwise order around the directed line `from → to` (by the
/// right-hand rule about `to − from`) of the half-planes of faces that
/// contain the segment `from`–`to` on their boundary. Face `i` is given by
/// its oriented plane `faces[i].0` (normal out of its material, boundary
/// counter-clockwise seen from outside) and whether its boundary runs
/// `from → to` (`faces[i].1`); its half-plane leaves the line in the
/// direction `±(n × (to − from))`, `+` when it runs `from → to`.
///
/// The answer is a permutation of `0..faces.len()`, read cyclically,
/// counted from face 0's half-plane. Faces in one half-plane (coplanar, on the same side of the line) are
/// consecutive: those running `from → to` first, then by index, so that two
/// coincident faces of opposite sense have no material between them. Every
/// comparison is an exact sign (`from ≠ to`, and each plane contains both
/// points).
pub fn order_around_edge(from: &Point, to: &Point, faces: &[(&Plane, bool)]) -> Vec<usize> {
    let (p, q) = (from.homogeneous(), to.homogeneous());
    // the direction scaled by the positive factor w_p·w_q
    let u: [Int; 3] = [0, 1, 2].map(|i| &q[i] * &p[3] - &p[i] * &q[3]);
    let normal = |i: usize| -> [Int; 3] { faces[i].0.normal().map(Int::clone) };
    let sense = |i: usize| {
        if faces[i].1 {
            Sign::Positive
        } else {
            Sign::Negative
        }
    };
    let times = |a: Sign, b: Sign| {
        if a == b {
            Sign::Positive
        } else {
            Sign::Negative
        }
    };
    // sign of u · (d_i × d_j) = s_i s_j |u|² det(u, n_i, n_j)
    let turn = |i: usize, j: usize| -> Sign {
        let m = [u.clone(), normal(i), normal(j)];
        let s = Sign::of(&det3_exact(&m));
        if s == Sign::Zero {
            s
        } else {
            times(times(sense(i), sense(j)), s)
        }
    };
    // sign of d_i · d_j = s_i s_j |u|² (n_i · n_j), for parallel d_i, d_j
    let along = |i: usize, j: usize| -> Sign {
        let (a, b) = (normal(i), normal(j));
        let dot = &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2];
        times(times(sense(i), sense(j)), Sign::of(&dot))
    };
    // 0: along face 0's half-plane, 1: the open half turn after it,
    // 2: opposite to it, 3: the open half turn before it
    let half: Vec<u8> = (0..faces.len())
        .map(|i| match turn(0, i) {
            Sign::Positive => 1,
            Sign::Negative => 3,
            Sign::Zero if i == 0 || along(0, i) == Sign::Positive => 0,
            Sign::Zero => 2,
        })
        .collect();
    let mut order: Vec<usize> = (0..faces.len()).collect();
    order.sort_by(|&i, &j| {
        half[i]
            .cmp(&half[j])
            .then_with(|| {
                if half[i] % 2 == 1 && i != j {
                    match turn(i, j) {
                        Sign::Positive => std::cmp::Ordering::Less,
                        Sign::Negative => std::cmp::Ordering::Greater,
                        Sign::Zero => std::cmp::Ordering::Equal,
                    }
                } else {
                    std::cmp::Ordering::Equal
                }
            })
            .then_with(|| faces[j].1.cmp(&faces[i].1))
            .then_with(|| i.cmp(&j))
    });
    order
}

/// Orientation of the planar polygon `points[l[0]], points[l[1]], …` seen
/// from the side `plane`'s normal points to: `Positive` for
/// counter-clockwise, `Negative` for clockwise, `Zero` for zero signed area
/// (the polygon is projected along the plane's [`Plane::dominant_axis`],
/// which keeps the sign of its area).
pub fn polygon_orientation(points: &[Point], l: &[usize], plane: &Plane) -> Sign {
    let axis = plane.dominant_axis();
    let along = Sign::of(plane.normal()[axis]);
    let s = if l.len() == 3 {
        orient2d_in_plane(&points[l[0]], &points[l[1]], &points[l[2]], axis)
    } else {
        let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
        if l.iter().all(|&v| points[v].is_integral()) {
            let mut sum = Int::ZERO;
            for k in 0..l.len() {
                let p = points[l[k]].homogeneous();
                let q = points[l[(k + 1) % l.len()]].homogeneous();
                sum += &p[i] * &q[j] - &q[i] * &p[j];
            }
            Sign::of(&sum)
        } else {
            let mut sum = Rational::ZERO;
            for k in 0..l.len() {
                let p = points[l[k]].coords();
                let q = points[l[(k + 1) % l.len()]].coords();
                sum += &p[i] * &q[j] - &q[i] * &p[j];
            }
            Sign::of_rational(&sum)
        }
    };
    match along {
        Sign::Positive => s,
        Sign::Negative => s.flip(),
        Sign::Zero => Sign::Zero,
    }
}

/// Entries below this (`2^40`) keep a 3×3 determinant within `i128`.
pub(crate) const SMALL_DET3_LIMIT: f64 = 1_099_511_627_776.0;

/// Coordinates below this (`2^39`) keep differences below [`SMALL_DET3_LIMIT`].
pub(crate) const SMALL_DIFF_LIMIT: f64 = 549_755_813_888.0;

/// 3×3 determinant in `i128`; the caller keeps entries below `2^40` in
/// magnitude (then each product is below `2^120` and the sum below `2^123`).
pub fn det3_i128(m: &[[i128; 3]; 3]) -> i128 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

fn det3(m: &[[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
        - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
}

fn perm3(m: &[[f64; 3]; 3]) -> f64 {
    m[0][0] * (m[1][1] * m[2][2] + m[1][2] * m[2][1])
        + m[0][1] * (m[1][0] * m[2][2] + m[1][2] * m[2][0])
        + m[0][2] * (m[1][0] * m[2][1] + m[1][1] * m[2][0])
}

/// Exact 3×3 determinant.
pub fn det3_exact(m: &[[Int; 3]; 3]) -> Int {
    &m[0][0] * (&m[1][1] * &m[2][2] - &m[1][2] * &m[2][1])
        - &m[0][1] * (&m[1][0] * &m[2][2] - &m[1][2] * &m[2][0])
        + &m[0][2] * (&m[1][0] * &m[2][1] - &m[1][1] * &m[2][0])
}

fn det4(m: &[[f64; 4]; 4]) -> f64 {
    // Laplace expansion by the 2×2 minors of the first two rows.
    let s = |i: usize, j: usize| m[0][i] * m[1][j] - m[0][j] * m[1][i];
    let c = |i: usize, j: usize| m[2][i] * m[3][j] - m[2][j] * m[3][i];
    s(0, 1) * c(2, 3) - s(0, 2) * c(1, 3) + s(0, 3) * c(1, 2) + s(1, 2) * c(0, 3)
        - s(1, 3) * c(0, 2)
        + s(2, 3) * c(0, 1)
}

fn det4_perm(m: &[[f64; 4]; 4]) -> f64 {
    let s = |i: usize, j: usize| m[0][i] * m[1][j] + m[0][j] * m[1][i];
    let c = |i: usize, j: usize| m[2][i] * m[3][j] + m[2][j] * m[3][i];
    s(0, 1) * c(2, 3)
        + s(0, 2) * c(1, 3)
        + s(0, 3) * c(1, 2)
        + s(1, 2) * c(0, 3)
        + s(1, 3) * c(0, 2)
        + s(2, 3) * c(0, 1)
}

/// Exact 4×4 determinant.
pub fn det4_exact(m: &[[Int; 4]; 4]) -> Int {
    let s = |i: usize, j: usize| &m[0][i] * &m[1][j] - &m[0][j] * &m[1][i];
    let c = |i: usize, j: usize| &m[2][i] * &m[3][j] - &m[2][j] * &m[3][i];
    s(0, 1) * c(2, 3) - s(0, 2) * c(1, 3) + s(0, 3) * c(1, 2) + s(1, 2) * c(0, 3)
        - s(1, 3) * c(0, 2)
        + s(2, 3) * c(0, 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(x: i64, y: i64, z: i64) -> Point {
        Point::from_ints(x, y, z)
    }

    #[test]
    fn orientation_convention() {
        let o = p(0, 0, 0);
        assert_eq!(
            orient3d(&o, &p(1, 0, 0), &p(0, 1, 0), &p(0, 0, 1)),
            Sign::Positive
        );
        assert_eq!(
            orient3d(&o, &p(0, 1, 0), &p(1, 0, 0), &p(0, 0, 1)),
            Sign::Negative
        );
        assert_eq!(
            orient3d(&o, &p(1, 0, 0), &p(0, 1, 0), &p(5, 7, 0)),
            Sign::Zero
        );
        let half = Point::from_homogeneous(1.into(), 1.into(), 1.into(), 2.into()).unwrap();
        assert_eq!(
            orient3d(&o, &p(1, 0, 0), &p(0, 1, 0), &half),
            Sign::Positive
        );
        assert_eq!(
            orient2d_in_plane(&o, &p(1, 0, 0), &p(0, 1, 0), 2),
            Sign::Positive
        );
        assert_eq!(
            orient2d_in_plane(&o, &p(0, 1, 0), &p(0, 0, 1), 0),
            Sign::Positive
        );
        assert_eq!(
            orient2d_in_plane(&o, &p(0, 0, 1), &p(1, 0, 0), 1),
            Sign::Positive
        );
    }

    #[test]
    fn polygon_and_edge_signs() {
        let pts = [p(0, 0, 0), p(4, 0, 0), p(4, 4, 0), p(2, 1, 0), p(0, 4, 0)];
        let up = Plane::new(0.into(), 0.into(), 1.into(), 0.into()).unwrap();
        // a non-convex pentagon, counter-clockwise seen from +z
        let l = [0, 1, 2, 3, 4];
        assert_eq!(polygon_orientation(&pts, &l, &up), Sign::Positive);
        assert_eq!(polygon_orientation(&pts, &l, &up.flipped()), Sign::Negative);
        let rev = [4, 3, 2, 1, 0];
        assert_eq!(polygon_orientation(&pts, &rev, &up), Sign::Negative);
        assert_eq!(polygon_orientation(&pts, &[0, 1, 2], &up), Sign::Positive);
        let halves: Vec<Point> = pts
            .iter()
            .map(|q| {
                let h = q.homogeneous();
                Point::from_homogeneous(h[0].clone(), h[1].clone(), h[2].clone(), 2.into()).unwrap()
            })
            .collect();
        assert_eq!(polygon_orientation(&halves, &l, &up), Sign::Positive);
        // the edge x = y = 0 of the unit cube's faces y = 0 (normal −y) and
        // x = 0 (normal −x): convex; the face y = 0 runs it downwards (−z)
        let y0 = Plane::new(0.into(), (-1).into(), 0.into(), 0.into()).unwrap();
        let x0 = Plane::new((-1).into(), 0.into(), 0.into(), 0.into()).unwrap();
        let (a, b) = (p(0, 0, 0), p(0, 0, 1));
        assert_eq!(edge_convexity(&y0, &x0, &b, &a), Sign::Positive);
        // the same two planes meeting with y = 0 running upwards: the inner
        // corner of an L, reflex
        assert_eq!(edge_convexity(&y0, &x0, &a, &b), Sign::Negative);
        assert_eq!(edge_convexity(&y0, &y0, &a, &b), Sign::Zero);
        let d = [1, -2, 0].map(Int::from);
        assert_eq!(normal_dot_sign(&y0, &d), Sign::Positive);
        assert_eq!(normal_dot_sign(&x0, &d), Sign::Negative);
        assert_eq!(normal_dot_sign(&up, &d), Sign::Zero);
    }

    fn point() -> impl proptest::strategy::Strategy<Value = Point> {
        use proptest::prelude::*;
        // small, rational, and beyond 2^53 (the three paths of the predicates)
        (proptest::array::uniform3(-1000i64..1000), 1i64..7, 0u32..3).prop_map(|(c, w, big)| {
            let s = Int::from(3u8).pow(40 * big as usize);
            let h = c.map(|x| Int::from(x) * &s);
            Point::from_homogeneous(h[0].clone(), h[1].clone(), h[2].clone(), w.into()).unwrap()
        })
    }

    proptest::proptest! {
        #[test]
        fn collinear_points_are_those_on_a_line(a in point(), b in point(), t in -3i64..4, u in 1i64..4) {
            // a + (t/u)(b − a) lies on the line through a and b
            let (ca, cb) = (a.coords(), b.coords());
            let s = Rational::from_parts_signed(Int::from(t), Int::from(u));
            let on = Point::from_rationals(&[0, 1, 2].map(|i| &ca[i] + &s * (&cb[i] - &ca[i])));
            proptest::prop_assert!(collinear(&a, &b, &on));
            proptest::prop_assert!(collinear(&a, &a, &b));
            let off = on.translated(&[Rational::ZERO, Rational::ZERO, Rational::ONE]);
            // off the line unless the line is vertical (or a single point)
            let vertical = cb[0] == ca[0] && cb[1] == ca[1];
            proptest::prop_assert_eq!(collinear(&a, &b, &off), vertical);
        }

        #[test]
        fn a_direction_is_on_the_side_of_the_point_it_leads_to(
            a in point(), b in point(), c in point(),
            n in proptest::array::uniform3(-8i32..8), e in -60i32..60
        ) {
            // n scaled by 2^e: exact f64s, small and large, parallel to the plane when n is 0 there
            let n = n.map(|x| f64::from(x) * 2f64.powi(e));
            let tip = a.offset_by_f64(n).expect("finite offsets");
            proptest::prop_assert_eq!(orient3d_direction(&a, &b, &c, n), orient3d(&a, &b, &c, &tip));
            let along = b.difference_f64(&a);
            if along.iter().all(|x| x.is_finite()) && a.offset_by_f64(along) == Some(b.clone()) {
                proptest::prop_assert_eq!(orient3d_direction(&a, &b, &c, along), Sign::Zero);
            }
        }

        #[test]
        fn direction_orientation_is_orient3d_from_the_origin(a in point(), b in point(), c in point()) {
            let o = p(0, 0, 0);
            proptest::prop_assert_eq!(det3_sign(&a, &b, &c), orient3d(&o, &a, &b, &c));
            proptest::prop_assert_eq!(det3_sign(&a, &a, &c), Sign::Zero);
        }
    }

    #[test]
    fn side_convention() {
        let z1 = Plane::new(0.into(), 0.into(), 1.into(), 1.into()).unwrap();
        assert_eq!(side(&z1, &p(3, 4, 2)), Side::Above);
        assert_eq!(side(&z1, &p(3, 4, 1)), Side::On);
        assert_eq!(side(&z1, &p(3, 4, 0)), Side::Below);
    }

    #[test]
    fn faces_around_an_edge_in_counter_clockwise_order() {
        // the edge along +z through the origin; each face a half-plane
        // leaving the axis in direction d, given by a plane and a sense
        let (o, t) = (Point::from_ints(0, 0, 0), Point::from_ints(0, 0, 1));
        // planes through the z axis: normal (a, b, 0)
        let pl = |a: i128, b: i128| Plane::from_i128(a, b, 0, 0).unwrap();
        // d = ±(n × z): (0, -1, 0) × (0, 0, 1) = (-1, 0, 0)
        let west = (pl(0, -1), true);
        // (0,1,0) × z = (1, 0, 0)
        let east = (pl(0, 1), true);
        // (1,0,0) × z = (0, -1, 0)
        let south = (pl(1, 0), true);
        // (-1,0,0) × z = (0, 1, 0); running to → from flips it to south
        let north = (pl(1, 0), false);
        let faces = [
            (&east.0, east.1),
            (&south.0, south.1),
            (&west.0, west.1),
            (&north.0, north.1),
        ];
        // counter-clockwise about +z: east, north, west, south
        assert_eq!(order_around_edge(&o, &t, &faces), vec![0, 3, 2, 1]);
        // about -z the turn reverses
        assert_eq!(order_around_edge(&t, &o, &faces), vec![0, 1, 2, 3]);
        // a coincident face of the other sense comes after one running from → to
        let east_back = (pl(0, -1), false);
        let faces = [
            (&east_back.0, east_back.1),
            (&west.0, west.1),
            (&east.0, east.1),
        ];
        assert_eq!(order_around_edge(&o, &t, &faces), vec![2, 0, 1]);
    }
}
