//! Exact-rational version of the Shapiro–Tal placement ray, used when the
//! floating-point proposal fails (deep, nearly flat configurations whose
//! angles are below `f64` resolution). Every quantity is an exact rational;
//! only normalizing factors (inverse norms) are approximated, which changes
//! the chosen ray but not the correctness of the exact final test.

use dashu_int::ops::{BitTest, UnsignedAbs};
use dashu_int::{IBig, UBig};
use steinitz_exact::{Point, Rational as Q};

/// An exact 3-vector.
pub type QV = [Q; 3];

fn sub(a: &QV, b: &QV) -> QV {
    [&a[0] - &b[0], &a[1] - &b[1], &a[2] - &b[2]]
}

fn add(a: &QV, b: &QV) -> QV {
    [&a[0] + &b[0], &a[1] + &b[1], &a[2] + &b[2]]
}

fn scale(a: &QV, s: &Q) -> QV {
    [&a[0] * s, &a[1] * s, &a[2] * s]
}

fn dot(a: &QV, b: &QV) -> Q {
    &a[0] * &b[0] + &a[1] * &b[1] + &a[2] * &b[2]
}

fn cross(a: &QV, b: &QV) -> QV {
    [
        &a[1] * &b[2] - &a[2] * &b[1],
        &a[2] * &b[0] - &a[0] * &b[2],
        &a[0] * &b[1] - &a[1] * &b[0],
    ]
}

/// `2^e` as a rational.
fn pow2(e: i64) -> Q {
    if e >= 0 {
        Q::from(IBig::ONE << e as usize)
    } else {
        Q::from_parts(IBig::ONE, UBig::ONE << (-e) as usize)
    }
}

/// `⌊log2 |q|⌋` within one (from the bit lengths), `None` for zero.
fn log2(q: &Q) -> Option<i64> {
    if *q == Q::ZERO {
        return None;
    }
    let nb = q.numerator().unsigned_abs().bit_len() as i64;
    let db = q.denominator().bit_len() as i64;
    Some(nb - db)
}

/// An approximation of `1/|v|` (a dyadic rational), `None` for the zero vector.
fn inv_norm(v: &QV) -> Option<Q> {
    let q = dot(v, v);
    let e = log2(&q)?.div_euclid(2);
    let scaled = steinitz_exact::number::rational_to_f64(&(&q * &pow2(-2 * e)));
    let r = 1.0 / scaled.sqrt();
    Some(Q::try_from(r).ok()? * pow2(-e))
}

/// `x` rounded to the nearest multiple of `2^k`.
fn round_to(x: &Q, k: i64) -> Q {
    let y = x * &pow2(-k) + Q::from_parts(IBig::ONE, UBig::from(2u8));
    Q::from(y.floor()) * pow2(k)
}

/// An oriented plane through `p` with normal `n`; `above`: the vertex must be strictly above.
pub struct QPlane {
    /// Normal `(b − a) × (c − a)`.
    pub n: QV,
    /// A point of the plane.
    pub p: QV,
    /// Side the new vertex must be on.
    pub above: bool,
}

/// The exact coordinates of a point.
pub fn relaxed(p: &Point) -> QV {
    p.coords()
}

/// The plane of an oriented triangle of exact points.
pub fn qplane(a: &Point, b: &Point, c: &Point, above: bool) -> QPlane {
    let (a, b, c) = (relaxed(a), relaxed(b), relaxed(c));
    QPlane {
        n: cross(&sub(&b, &a), &sub(&c, &a)),
        p: a,
        above,
    }
}

/// Proposes exact candidate points for a vertex whose hole (fan order,
/// `hole[0]` = fan corner) has the given patch planes (first) and ring
/// planes; `ring_w` are the indices into `planes` of the ring planes through
/// the fan corner (degree 5). Returns candidates from the highest to lower
/// heights along the ray; the caller tests them exactly.
pub fn candidates(hole: &[QV], planes: &[QPlane], ring_w: &[usize], tries: usize) -> Vec<Point> {
    let k = hole.len();
    let base: QV;
    let dir: QV;
    match k {
        3 => {
            let third = Q::from_parts(IBig::ONE, UBig::from(3u8));
            base = scale(&add(&add(&hole[0], &hole[1]), &hole[2]), &third);
            dir = planes[0].n.clone();
        }
        4 => {
            base = scale(
                &add(&hole[0], &hole[2]),
                &Q::from_parts(IBig::ONE, UBig::from(2u8)),
            );
            let (Some(s1), Some(s2)) = (inv_norm(&planes[0].n), inv_norm(&planes[1].n)) else {
                return Vec::new();
            };
            dir = add(&scale(&planes[0].n, &s1), &scale(&planes[1].n, &s2));
        }
        _ => {
            base = hole[0].clone();
            let Some(d) = cone_direction(planes, ring_w) else {
                return Vec::new();
            };
            dir = d;
        }
    }
    let Some(inv_dir) = inv_norm(&dir) else {
        return Vec::new();
    };
    // first crossing of a violated plane along base + t·dir
    let mut t_max: Option<Q> = None;
    for pl in planes {
        let v0 = dot(&pl.n, &sub(&base, &pl.p));
        let slope = dot(&pl.n, &dir);
        let bad = if pl.above {
            slope < Q::ZERO
        } else {
            slope > Q::ZERO
        };
        if bad {
            let t = -v0 / slope;
            if t > Q::ZERO && t_max.as_ref().is_none_or(|m| t < *m) {
                t_max = Some(t);
            }
        }
    }
    let t_max = match t_max {
        Some(t) => t,
        None => {
            let edge = sub(&hole[1], &hole[0]);
            match inv_norm(&edge) {
                Some(ie) => &inv_dir / &ie,
                None => return Vec::new(),
            }
        }
    };
    let mut out = Vec::new();
    let mut t = t_max * Q::from_parts(IBig::ONE, UBig::from(2u8));
    let inv_normals: Vec<Option<Q>> = planes.iter().map(|pl| inv_norm(&pl.n)).collect();
    for _ in 0..tries {
        // grid: below the smallest distance of the exact ray point to any
        // constraint plane, so rounding keeps every strict inequality
        let x = add(&base, &scale(&dir, &t));
        let mut slack: Option<Q> = None;
        for (pl, inv) in planes.iter().zip(&inv_normals) {
            let Some(inv) = inv else { continue };
            let mut d = dot(&pl.n, &sub(&x, &pl.p)) * inv;
            if d < Q::ZERO {
                d = -d;
            }
            if slack.as_ref().is_none_or(|s| d < *s) {
                slack = Some(d);
            }
        }
        let Some(ls) = slack.as_ref().and_then(log2) else {
            break;
        };
        let g = ls - 4;
        let r = [round_to(&x[0], g), round_to(&x[1], g), round_to(&x[2], g)];
        out.push(Point::from_rationals(&r));
        t *= Q::from_parts(IBig::ONE, UBig::from(4u8));
    }
    out
}

/// Degree 5: a direction strictly inside the cone at the fan corner `w`
/// (above the three patch planes, below the two ring planes through `w`),
/// from the separating great circle through the two ring normals, tilted.
fn cone_direction(planes: &[QPlane], ring_w: &[usize]) -> Option<QV> {
    let (ma, md) = (&planes[ring_w[0]].n, &planes[ring_w[1]].n);
    let ns = [&planes[0].n, &planes[1].n, &planes[2].n];
    let (sa, sd) = (inv_norm(ma)?, inv_norm(md)?);
    let mhat = add(&scale(ma, &sa), &scale(md, &sd));
    let mut d0 = cross(ma, md);
    if d0.iter().all(|c| *c == Q::ZERO) {
        // both ring faces are one face: a supporting great circle at its normal,
        // along the external bisector of the polygon corner (patch normals 1 and 3)
        let m = ma;
        let e1 = sub(ns[0], &scale(m, &(dot(ns[0], m) / dot(m, m))));
        let e3 = sub(ns[2], &scale(m, &(dot(ns[2], m) / dot(m, m))));
        let (i1, i3) = (inv_norm(&e1)?, inv_norm(&e3)?);
        let u = sub(&scale(&e1, &i1), &scale(&e3, &i3));
        d0 = cross(m, &u);
    }
    if dot(&d0, ns[1]) < Q::ZERO {
        d0 = d0.map(|c| -c);
    }
    if ns.iter().any(|n| dot(&d0, n) <= Q::ZERO) {
        return None;
    }
    // tilt: d = d0 − ε·mhat with ε below every patch limit
    let mut eps: Option<Q> = None;
    for n in ns {
        let den = dot(&mhat, n);
        if den > Q::ZERO {
            let e = dot(&d0, n) / den;
            if eps.as_ref().is_none_or(|x| e < *x) {
                eps = Some(e);
            }
        }
    }
    let eps = match eps {
        Some(e) => e * Q::from_parts(IBig::ONE, UBig::from(2u8)),
        None => {
            // any ε > 0 works for the patch planes; scale it to d0
            let (i0, im) = (inv_norm(&d0)?, inv_norm(&mhat)?);
            &im / &i0
        }
    };
    Some(sub(&d0, &scale(&mhat, &eps)))
}
