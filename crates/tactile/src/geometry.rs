//! Plane geometry in doubles: clipping closed loops and segments by half-planes, and the closed-form moments of
//! polygons, segments and points that the pressure law and the area-weighted sampling integrate with.
//!
//! A loop is a closed polygon given by its vertices (the last joins the first). Clipping a loop by a half-plane
//! (Sutherland–Hodgman against one line) keeps its winding number on the kept side and sets it to zero on the other;
//! a non-convex loop may come out with zero-width bridges along the clip line, which carry no area, so every signed
//! integral of the result is the integral of the winding number times the integrand over the half-plane. Clipping
//! by several half-planes (a taxel square, an active region) is clipping by each in turn.

/// The half-plane `a + b·x + c·y ≥ 0`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HalfPlane {
    /// Constant term.
    pub a: f64,
    /// Coefficient of x.
    pub b: f64,
    /// Coefficient of y.
    pub c: f64,
}

impl HalfPlane {
    /// The value of `a + b·x + c·y` at `p`.
    pub fn value(&self, p: [f64; 2]) -> f64 {
        self.a + self.b * p[0] + self.c * p[1]
    }
}

/// Appends to `out` the part of `lp` where `h ≥ 0` (see the module docs); `out` is cleared first.
pub fn clip_loop(lp: &[[f64; 2]], h: HalfPlane, out: &mut Vec<[f64; 2]>) {
    out.clear();
    let n = lp.len();
    if n == 0 {
        return;
    }
    let mut prev = lp[n - 1];
    let mut vp = h.value(prev);
    for &cur in lp {
        let vc = h.value(cur);
        if vc >= 0.0 {
            if vp < 0.0 {
                out.push(crossing(prev, vp, cur, vc));
            }
            out.push(cur);
        } else if vp >= 0.0 {
            out.push(crossing(prev, vp, cur, vc));
        }
        prev = cur;
        vp = vc;
    }
}

/// Where the segment from `p` (value `vp`) to `q` (value `vq`) crosses zero; `vp` and `vq` differ in sign.
fn crossing(p: [f64; 2], vp: f64, q: [f64; 2], vq: f64) -> [f64; 2] {
    let t = vp / (vp - vq);
    [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]
}

/// Clips `loop` to the axis-aligned box `[x0, x1] × [y0, y1]`, using `tmp` as scratch; the result is in `out`.
pub fn clip_loop_to_box(
    lp: &[[f64; 2]],
    bx: [f64; 4],
    out: &mut Vec<[f64; 2]>,
    tmp: &mut Vec<[f64; 2]>,
) {
    let [x0, x1, y0, y1] = bx;
    clip_loop(
        lp,
        HalfPlane {
            a: -x0,
            b: 1.0,
            c: 0.0,
        },
        tmp,
    );
    clip_loop(
        tmp,
        HalfPlane {
            a: x1,
            b: -1.0,
            c: 0.0,
        },
        out,
    );
    clip_loop(
        out,
        HalfPlane {
            a: -y0,
            b: 0.0,
            c: 1.0,
        },
        tmp,
    );
    clip_loop(
        tmp,
        HalfPlane {
            a: y1,
            b: 0.0,
            c: -1.0,
        },
        out,
    );
}

/// The part of the segment `s` where `h ≥ 0`, if any of positive length.
pub fn clip_segment(s: [[f64; 2]; 2], h: HalfPlane) -> Option<[[f64; 2]; 2]> {
    let (v0, v1) = (h.value(s[0]), h.value(s[1]));
    match (v0 >= 0.0, v1 >= 0.0) {
        (true, true) => Some(s),
        (false, false) => None,
        (true, false) => Some([s[0], crossing(s[0], v0, s[1], v1)]),
        (false, true) => Some([crossing(s[0], v0, s[1], v1), s[1]]),
    }
}

/// The moments of a measure up to order two: `[∫1, ∫x, ∫y, ∫x², ∫xy, ∫y²]`.
pub type Moments = [f64; 6];

/// Adds the signed moments of the region a loop winds around (positive for counter-clockwise) to `m`, by Green's
/// theorem, exact for polygons up to rounding.
pub fn add_loop_moments(lp: &[[f64; 2]], m: &mut Moments) {
    let n = lp.len();
    if n < 3 {
        return;
    }
    let mut acc = [0.0; 6];
    let mut p = lp[n - 1];
    for &q in lp {
        let cr = p[0] * q[1] - q[0] * p[1];
        acc[0] += cr;
        acc[1] += (p[0] + q[0]) * cr;
        acc[2] += (p[1] + q[1]) * cr;
        acc[3] += (p[0] * p[0] + p[0] * q[0] + q[0] * q[0]) * cr;
        acc[4] += (p[0] * q[1] + 2.0 * p[0] * p[1] + 2.0 * q[0] * q[1] + q[0] * p[1]) * cr;
        acc[5] += (p[1] * p[1] + p[1] * q[1] + q[1] * q[1]) * cr;
        p = q;
    }
    m[0] += acc[0] / 2.0;
    m[1] += acc[1] / 6.0;
    m[2] += acc[2] / 6.0;
    m[3] += acc[3] / 12.0;
    m[4] += acc[4] / 24.0;
    m[5] += acc[5] / 12.0;
}

/// Only the moments of order zero and one, `[∫1, ∫x, ∫y]`, of the region a loop winds around (the per-taxel
/// integral of an affine pressure needs no more).
pub fn loop_moments01(lp: &[[f64; 2]]) -> [f64; 3] {
    let n = lp.len();
    if n < 3 {
        return [0.0; 3];
    }
    let mut acc = [0.0; 3];
    let mut p = lp[n - 1];
    for &q in lp {
        let cr = p[0] * q[1] - q[0] * p[1];
        acc[0] += cr;
        acc[1] += (p[0] + q[0]) * cr;
        acc[2] += (p[1] + q[1]) * cr;
        p = q;
    }
    [acc[0] / 2.0, acc[1] / 6.0, acc[2] / 6.0]
}

/// Adds the moments of a uniform line density `width` (mm) along the segment `s` to `m`.
pub fn add_segment_moments(s: [[f64; 2]; 2], width: f64, m: &mut Moments) {
    let [p, q] = s;
    let len = ((q[0] - p[0]).powi(2) + (q[1] - p[1]).powi(2)).sqrt();
    let w = width * len;
    m[0] += w;
    m[1] += w * (p[0] + q[0]) / 2.0;
    m[2] += w * (p[1] + q[1]) / 2.0;
    m[3] += w * (p[0] * p[0] + p[0] * q[0] + q[0] * q[0]) / 3.0;
    m[4] += w * (2.0 * p[0] * p[1] + p[0] * q[1] + q[0] * p[1] + 2.0 * q[0] * q[1]) / 6.0;
    m[5] += w * (p[1] * p[1] + p[1] * q[1] + q[1] * q[1]) / 3.0;
}

/// Adds the moments of a point mass `area` (mm²) at `p` to `m`.
pub fn add_point_moments(p: [f64; 2], area: f64, m: &mut Moments) {
    m[0] += area;
    m[1] += area * p[0];
    m[2] += area * p[1];
    m[3] += area * p[0] * p[0];
    m[4] += area * p[0] * p[1];
    m[5] += area * p[1] * p[1];
}

/// The signed area of a loop (positive counter-clockwise).
pub fn signed_area(lp: &[[f64; 2]]) -> f64 {
    loop_moments01(lp)[0]
}

/// Whether `p` lies inside the loop by the even–odd rule (points on the boundary may go either way).
pub fn inside_loop(lp: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut inside = false;
    let n = lp.len();
    let mut j = n.wrapping_sub(1);
    for i in 0..n {
        let (a, b) = (lp[i], lp[j]);
        if (a[1] > p[1]) != (b[1] > p[1]) {
            let x = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
            if p[0] < x {
                inside = !inside;
            }
        }
        j = i;
    }
    inside
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(x0: f64, y0: f64, s: f64) -> Vec<[f64; 2]> {
        vec![[x0, y0], [x0 + s, y0], [x0 + s, y0 + s], [x0, y0 + s]]
    }

    #[test]
    fn moments_of_a_unit_square_and_a_segment() {
        let mut m = [0.0; 6];
        add_loop_moments(&square(1.0, 2.0, 1.0), &mut m);
        let want = [1.0, 1.5, 2.5, 7.0 / 3.0, 3.75, 19.0 / 3.0];
        for (g, w) in m.iter().zip(want) {
            assert!((g - w).abs() < 1e-12, "{m:?}");
        }
        let mut s = [0.0; 6];
        add_segment_moments([[0.0, 0.0], [2.0, 0.0]], 0.5, &mut s);
        // ∫ x² over [0, 2] × width 0.5 = 0.5 · 8/3
        assert!(
            (s[0] - 1.0).abs() < 1e-15
                && (s[1] - 1.0).abs() < 1e-15
                && (s[3] - 4.0 / 3.0).abs() < 1e-15
        );
    }

    #[test]
    fn clipping_a_non_convex_loop_splits_its_area_exactly() {
        // a U shape whose two arms cross the clip line
        let u = vec![
            [0.0, 0.0],
            [3.0, 0.0],
            [3.0, 3.0],
            [2.0, 3.0],
            [2.0, 1.0],
            [1.0, 1.0],
            [1.0, 3.0],
            [0.0, 3.0],
        ];
        let total = signed_area(&u);
        let mut above = Vec::new();
        let mut below = Vec::new();
        clip_loop(
            &u,
            HalfPlane {
                a: -2.0,
                b: 0.0,
                c: 1.0,
            },
            &mut above,
        );
        clip_loop(
            &u,
            HalfPlane {
                a: 2.0,
                b: 0.0,
                c: -1.0,
            },
            &mut below,
        );
        assert!((total - 7.0).abs() < 1e-12);
        assert!((signed_area(&above) - 2.0).abs() < 1e-12);
        assert!((signed_area(&below) - 5.0).abs() < 1e-12);
        let mut out = Vec::new();
        let mut tmp = Vec::new();
        clip_loop_to_box(&u, [0.5, 2.5, 0.5, 2.5], &mut out, &mut tmp);
        // the box [0.5, 2.5]² minus the notch [1, 2] × [1, 2.5]
        assert!((signed_area(&out) - (4.0 - 1.5)).abs() < 1e-12);
        assert!(inside_loop(&u, [0.5, 2.0]) && !inside_loop(&u, [1.5, 2.0]));
    }
}
