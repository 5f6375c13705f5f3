//! Exact version of the Shapiro–Tal placement ray, used when the
//! floating-point proposal fails (deep, nearly flat configurations whose
//! angles are below `f64` resolution).
//!
//! All points involved are dyadic (`w` a power of two), so the computation
//! runs in a local integer frame: coordinates relative to the fan corner,
//! scaled by a common power of two. Normals, the ray, the crossing
//! parameters and the slacks are exact integers or integer fractions; only
//! normalizing factors (vector lengths) are approximated (53-bit
//! mantissas), which changes the chosen ray but not the exactness of the
//! final test. The candidate is rounded to a binary grid finer than its
//! smallest distance to any constraint plane, so every strict inequality
//! survives the rounding (the caller still re-checks them exactly).

use dashu_int::IBig;
use steinitz_exact::number::{log2_abs, round_div_pow2};
use steinitz_exact::vector::{add, cross, dot, is_zero, norm_approx, scale, shl, sub, zero};
use steinitz_exact::Point;

/// An integer 3-vector.
pub type IV = steinitz_exact::vector::IVec3;

/// `a/|a| + b/|b|` up to a positive factor, as an integer vector.
fn unit_sum(a: &IV, b: &IV) -> Option<IV> {
    let (ma, ea) = norm_approx(a)?;
    let (mb, eb) = norm_approx(b)?;
    // a·|b| + b·|a| = a·mb·2^eb + b·ma·2^ea
    let e0 = ea.min(eb);
    Some(add(
        &shl(&scale(a, &mb), (eb - e0) as usize),
        &shl(&scale(b, &ma), (ea - e0) as usize),
    ))
}

/// A constraint plane in the local frame: normal and a point.
struct IPlane {
    n: IV,
    p: IV,
    above: bool,
}

/// Proposes exact candidates for a vertex: `hole` in fan order (`hole[0]`
/// is the fan corner), `patch` and `ring` triangles (as points), with the
/// indices into `ring` of the two ring triangles through the fan corner
/// (degree 5). Candidates come from 2/3 of the way to the first violated plane on,
/// each next one four times closer to the base; the first one `accept`ed
/// is returned with the number rejected before it.
pub fn first_accepted(
    hole: &[&Point],
    patch: &[[&Point; 3]],
    ring: &[[&Point; 3]],
    ring_w: &[usize],
    tries: usize,
    accept: &dyn Fn(&Point) -> bool,
) -> Option<(Point, usize)> {
    let all = hole
        .iter()
        .copied()
        .chain(patch.iter().flatten().copied())
        .chain(ring.iter().flatten().copied());
    let mut m = 0;
    for p in all {
        match p.dyadic_exponent() {
            Some(e) => m = m.max(e),
            None => return None,
        }
    }
    let k = hole.len();
    let s = match k {
        3 => 2,
        4 => 1,
        _ => 0,
    };
    let frame = LocalFrame::new(hole[0], m + s);
    let hl: Vec<IV> = hole.iter().map(|p| frame.of(p)).collect();
    let mk = |t: &[&Point; 3], above: bool| {
        let (a, b, c) = (frame.of(t[0]), frame.of(t[1]), frame.of(t[2]));
        IPlane {
            n: cross(&sub(&b, &a), &sub(&c, &a)),
            p: a,
            above,
        }
    };
    let mut planes: Vec<IPlane> = patch.iter().map(|t| mk(t, true)).collect();
    planes.extend(ring.iter().map(|t| mk(t, false)));
    let (base, dir) = base_and_direction(&hl, &planes, ring_w)?;
    let (num, den) = match first_crossing(&planes, &base, &dir) {
        Some(t) => t,
        None => unbounded_parameter(&hl, &dir)?,
    };
    let norms: Vec<f64> = planes
        .iter()
        .map(|pl| 0.5 * log2_abs(&dot(&pl.n, &pl.n)))
        .collect();
    // start at 2/3 of the way to the first violated plane (measured: slightly
    // better conditioned results than 1/2, 1/3, 1/4 or 3/4)
    let num = num << 1;
    let mut den = den * IBig::from(3u8);
    for attempt in 0..tries {
        // x = base + (num/den)·dir  →  X = base·den + num·dir (over den, in frame units)
        let x = add(&scale(&base, &den), &scale(&dir, &num));
        let ls = min_log2_distance(&planes, &norms, &x, &den);
        if !ls.is_finite() {
            break;
        }
        // grid 2^g in frame units
        let g = ls.floor() as i64 - 4;
        let r = [0, 1, 2].map(|i| round_div_pow2(&x[i], &den, g));
        if let Some(p) = frame.grid_point(&r, g) {
            if accept(&p) {
                return Some((p, attempt));
            }
        }
        den <<= 2;
    }
    None
}

/// The local integer frame of a fan corner `w`: a dyadic point `p` becomes
/// `(p − w) · 2^shift`, an integer vector when `2^shift` clears every
/// denominator.
struct LocalFrame<'w> {
    /// `m + s`: the largest exponent of the points' denominators plus the
    /// extra bits the base point needs.
    shift: usize,
    /// The exponent of `w`'s denominator.
    ew: usize,
    /// `w`'s homogeneous integers.
    hw: &'w [IBig; 4],
}

impl<'w> LocalFrame<'w> {
    fn new(w: &'w Point, shift: usize) -> LocalFrame<'w> {
        LocalFrame {
            shift,
            ew: w.dyadic_exponent().expect("dyadic"),
            hw: w.homogeneous(),
        }
    }

    /// `(p − w) · 2^shift` for a dyadic `p` whose exponent is at most `shift`.
    fn of(&self, p: &Point) -> IV {
        let e = p.dyadic_exponent().expect("dyadic");
        let h = p.homogeneous();
        let hw = self.hw;
        [0, 1, 2].map(|i| (&h[i] << (self.shift - e)) - (&hw[i] << (self.shift - self.ew)))
    }

    /// The point `w + r · 2^(g − shift)` (`r` in grid units of `2^g` frame units).
    fn grid_point(&self, r: &IV, g: i64) -> Option<Point> {
        let ge = g - self.shift as i64;
        let e_out = (self.ew as i64).max(-ge).max(0) as usize;
        let hx: [IBig; 3] = [0, 1, 2].map(|i| {
            let wpart = &self.hw[i] << (e_out - self.ew);
            let sh = ge + e_out as i64;
            let rpart = if sh >= 0 {
                &r[i] << sh as usize
            } else {
                // cannot happen: e_out ≥ −ge
                r[i].clone()
            };
            wpart + rpart
        });
        let [x, y, z] = hx;
        Point::from_homogeneous(x, y, z, IBig::ONE << e_out)
    }
}

/// The base point (in frame units) and the direction of the ray, by the
/// hole's size: from inside the triangle along the patch normal (3), from
/// the middle of the quadrilateral's diagonal along the sum of the two unit
/// patch normals (4), from the fan corner into the cone of valid
/// directions (5).
fn base_and_direction(hl: &[IV], planes: &[IPlane], ring_w: &[usize]) -> Option<(IV, IV)> {
    let k = hl.len();
    Some(match k {
        3 => {
            // (h0 + h1 + 2 h2) / 4: inside the triangle; frame already ×4
            let b = add(&add(&hl[0], &hl[1]), &shl(&hl[2], 1));
            let b = [0, 1, 2].map(|i| &b[i] >> 2);
            (b, planes[0].n.clone())
        }
        4 => {
            let b = add(&hl[0], &hl[2]);
            let b = [0, 1, 2].map(|i| &b[i] >> 1);
            let d = unit_sum(&planes[0].n, &planes[1].n)?;
            (b, d)
        }
        _ => {
            let d = cone_direction(planes, k - 2, ring_w)?;
            (zero(), d)
        }
    })
}

/// The smallest parameter `t = num/den` (`den > 0`) at which the ray
/// `base + t·dir` crosses a plane it runs to the wrong side of; `None` when
/// it crosses none.
fn first_crossing(planes: &[IPlane], base: &IV, dir: &IV) -> Option<(IBig, IBig)> {
    let mut t_max: Option<(IBig, IBig)> = None;
    for pl in planes {
        let v0 = dot(&pl.n, &sub(base, &pl.p));
        let slope = dot(&pl.n, dir);
        let bad = if pl.above {
            slope < IBig::ZERO
        } else {
            slope > IBig::ZERO
        };
        if bad {
            let (num, den) = if slope > IBig::ZERO {
                (-v0, slope)
            } else {
                (v0, -slope)
            };
            if num > IBig::ZERO && t_max.as_ref().is_none_or(|(n0, d0)| &num * d0 < n0 * &den) {
                t_max = Some((num, den));
            }
        }
    }
    t_max
}

/// For an unbounded ray: the parameter of a height of about the hole's
/// first edge, `|edge| / |dir|`, as `num/den`.
fn unbounded_parameter(hl: &[IV], dir: &IV) -> Option<(IBig, IBig)> {
    let (me, ee) = norm_approx(&sub(&hl[1], &hl[0]))?;
    let (md, ed) = norm_approx(dir)?;
    // t = |edge| / |dir| = me·2^ee / (md·2^ed)
    Some(if ee >= ed {
        (me << (ee - ed) as usize, md)
    } else {
        (me, md << (ed - ee) as usize)
    })
}

/// `log2` of the smallest distance (in frame units) from `x / den` to the
/// planes, given `log2 |n|` of each plane's normal in `norms`.
fn min_log2_distance(planes: &[IPlane], norms: &[f64], x: &IV, den: &IBig) -> f64 {
    let mut ls = f64::INFINITY;
    for (pl, ln) in planes.iter().zip(norms) {
        let v = dot(&pl.n, &sub(x, &scale(&pl.p, den)));
        ls = ls.min(log2_abs(&v) - ln);
    }
    ls - log2_abs(den)
}

/// A float scalar `s` as `(mantissa, exponent)` with `s ≈ mantissa · 2^exponent`,
/// given `log2 |s|` and the sign.
fn scalar(log2_magnitude: f64, negative: bool) -> Option<(IBig, i64)> {
    if !log2_magnitude.is_finite() {
        return None;
    }
    let x = log2_magnitude.floor() as i64 - 52;
    let m = (log2_magnitude - x as f64).exp2().round() as i64;
    Some((IBig::from(if negative { -m } else { m }), x))
}

/// `Σ s_k · v_k` for scalars `(mantissa, exponent)`, up to a positive power of two.
fn combine(terms: &[((IBig, i64), &IV)]) -> IV {
    let e0 = terms.iter().map(|((_, x), _)| *x).min().unwrap_or(0);
    let mut out = zero();
    for ((m, x), v) in terms {
        out = add(&out, &shl(&scale(v, m), (x - e0) as usize));
    }
    out
}

/// Degree 5, well-centred: in the gnomonic projection of the Gauss image
/// of the fan corner onto the tangent plane at the middle patch normal `N`
/// (computed in floating point on a logarithmic scale, so that however
/// small the Gauss image is it is resolved), take the line through the two
/// ring normals' images, shifted half-way towards the patch normals' images;
/// lift it back to a 3D direction `δ = u₁ ê₁ + u₂ ê₂ + β N̂`. `None` when the
/// float picture is not consistent (the caller falls back).
fn central_cone_direction(ns: [&IV; 3], ma: &IV, md: &IV) -> Option<IV> {
    let nn = ns[1];
    let ax = (0..3)
        .min_by(|&i, &j| log2_abs(&nn[i]).total_cmp(&log2_abs(&nn[j])))
        .unwrap_or(0);
    let mut x = zero();
    x[ax] = IBig::ONE;
    let e1 = cross(nn, &x);
    let e2 = cross(nn, &e1);
    let l_n = 0.5 * log2_abs(&dot(nn, nn));
    let l_e = [
        0.5 * log2_abs(&dot(&e1, &e1)),
        0.5 * log2_abs(&dot(&e2, &e2)),
    ];
    let es = [&e1, &e2];
    // log-scale 2D coordinates c_k(g) = (g·e_k)/(g·N) · |N|² / |e_k|
    let pts: Vec<[(f64, bool); 2]> = [ns[0], ns[1], ns[2], ma, md]
        .iter()
        .map(|g| {
            let gn = dot(g, nn);
            [0, 1].map(|k| {
                let ge = dot(g, es[k]);
                let neg = (ge < IBig::ZERO) != (gn < IBig::ZERO);
                (log2_abs(&ge) - log2_abs(&gn) + 2.0 * l_n - l_e[k], neg)
            })
        })
        .collect();
    if [ns[0], ns[1], ns[2], ma, md]
        .iter()
        .any(|g| dot(g, nn) <= IBig::ZERO)
    {
        return None;
    }
    let lmax = pts
        .iter()
        .flatten()
        .map(|p| p.0)
        .filter(|l| l.is_finite())
        .fold(f64::NEG_INFINITY, f64::max);
    if !lmax.is_finite() {
        return None;
    }
    let c: Vec<[f64; 2]> = pts
        .iter()
        .map(|p| {
            p.map(|(l, neg)| {
                if neg {
                    -(l - lmax).exp2()
                } else {
                    (l - lmax).exp2()
                }
            })
        })
        .collect();
    let (p, qa, qd) = (&c[0..3], c[3], c[4]);
    let t = [qd[0] - qa[0], qd[1] - qa[1]];
    let tl = (t[0] * t[0] + t[1] * t[1]).sqrt();
    let mut nu = if tl > 1e-9 {
        [-t[1] / tl, t[0] / tl]
    } else {
        // one ring face: bisector at its corner towards patch normals 1 and 3
        let d = |a: [f64; 2]| {
            let v = [a[0] - qa[0], a[1] - qa[1]];
            let l = (v[0] * v[0] + v[1] * v[1]).sqrt();
            [v[0] / l, v[1] / l]
        };
        let (a, b) = (d(p[0]), d(p[2]));
        let v = [a[0] + b[0], a[1] + b[1]];
        let l = (v[0] * v[0] + v[1] * v[1]).sqrt();
        [v[0] / l, v[1] / l]
    };
    let side = |q: [f64; 2], nu: [f64; 2]| nu[0] * (q[0] - qa[0]) + nu[1] * (q[1] - qa[1]);
    if side(p[1], nu) < 0.0 {
        nu = [-nu[0], -nu[1]];
    }
    let h = p.iter().map(|&q| side(q, nu)).fold(f64::INFINITY, f64::min);
    if !(h > 0.0 && h.is_finite()) {
        return None;
    }
    let alpha = -(nu[0] * qa[0] + nu[1] * qa[1] + 0.5 * h);
    // δ = u1 e1/|e1| + u2 e2/|e2| + α·2^lmax · N/|N|²
    let s1 = scalar(nu[0].abs().log2() - l_e[0], nu[0] < 0.0);
    let s2 = scalar(nu[1].abs().log2() - l_e[1], nu[1] < 0.0);
    let s3 = scalar(alpha.abs().log2() + lmax - 2.0 * l_n, alpha < 0.0)?;
    let mut terms = vec![(s3, nn)];
    if let Some(s) = s1 {
        terms.push((s, &e1));
    }
    if let Some(s) = s2 {
        terms.push((s, &e2));
    }
    Some(combine(&terms))
}

/// Degree 5: a direction strictly inside the cone at the fan corner
/// (origin): above the three patch planes, below the two ring planes
/// through it. First the well-centred direction of
/// [`central_cone_direction`]; if that fails the exact test, the great
/// circle through the two ring normals, tilted.
fn cone_direction(planes: &[IPlane], first_ring: usize, ring_w: &[usize]) -> Option<IV> {
    let ma = &planes[first_ring + ring_w[0]].n;
    let md = &planes[first_ring + ring_w[1]].n;
    let ns = [&planes[0].n, &planes[1].n, &planes[2].n];
    if let Some(d) = central_cone_direction(ns, ma, md) {
        let ok = ns.iter().all(|n| dot(&d, n) > IBig::ZERO)
            && dot(&d, ma) < IBig::ZERO
            && dot(&d, md) < IBig::ZERO;
        if ok {
            return Some(d);
        }
    }
    let mhat = unit_sum(ma, md)?;
    let mut d0 = cross(ma, md);
    if is_zero(&d0) {
        // one ring face: supporting great circle at its normal, along the
        // external bisector of the Gauss-polygon corner (patch normals 1, 3)
        let mm = dot(ma, ma);
        let e1 = sub(&scale(ns[0], &mm), &scale(ma, &dot(ns[0], ma)));
        let e3 = sub(&scale(ns[2], &mm), &scale(ma, &dot(ns[2], ma)));
        let (m1, x1) = norm_approx(&e1)?;
        let (m3, x3) = norm_approx(&e3)?;
        let e0 = x1.min(x3);
        // e1/|e1| − e3/|e3|  ∝  e1·|e3| − e3·|e1|
        let u = sub(
            &shl(&scale(&e1, &m3), (x3 - e0) as usize),
            &shl(&scale(&e3, &m1), (x1 - e0) as usize),
        );
        d0 = cross(ma, &u);
    }
    if dot(&d0, ns[1]) < IBig::ZERO {
        d0 = d0.map(|c| -c);
    }
    if ns.iter().any(|n| dot(&d0, n) <= IBig::ZERO) {
        return None;
    }
    // d = d0 − ε·mhat, ε = ½ min (d0·n)/(mhat·n) over n with mhat·n > 0
    let mut best: Option<(IBig, IBig)> = None;
    for n in ns {
        let den = dot(&mhat, n);
        if den > IBig::ZERO {
            let num = dot(&d0, n);
            if best.as_ref().is_none_or(|(bn, bd)| &num * bd < bn * &den) {
                best = Some((num, den));
            }
        }
    }
    if let Some((num, den)) = best {
        return Some(sub(&scale(&d0, &(den << 1)), &scale(&mhat, &num)));
    }
    let (m0, x0) = norm_approx(&d0)?;
    let (mh, xh) = norm_approx(&mhat)?;
    let e0 = x0.min(xh);
    Some(sub(
        &shl(&scale(&d0, &mh), (xh - e0) as usize),
        &shl(&scale(&mhat, &m0), (x0 - e0) as usize),
    ))
}
