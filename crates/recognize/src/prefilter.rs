//! The cheap invariants a footprint shows whatever its placement: its force, its contact area and the
//! rotation-invariant second moments of that area about the centre of pressure.

use steinitz_pose::footprint::Contact as ContactKind;
use steinitz_tactile::analysis::Component;
use steinitz_tactile::geometry::{clip_loop, clip_segment};
use steinitz_tactile::{Analysis, Contact, Foundation, PressureLaw};

/// What the prefilter compares.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Invariants {
    /// Contact area, mm² (edges count as strips and vertices as patches of the foundation).
    pub area_mm2: f64,
    /// The mean squared distance of the area from the centre of pressure, mm² (`(λ₁ + λ₂) / area`).
    pub gyration_mm2: f64,
    /// `(λ₁ − λ₂) / (λ₁ + λ₂)` of the area's second-moment tensor about the centre of pressure, in [0, 1].
    pub anisotropy: f64,
    /// The distance from the centre of pressure to the centroid of the area, mm (where the centre of mass sits
    /// over the footprint).
    pub offset_mm: f64,
}

/// The second-moment tensor `[∫x², ∫xy, ∫y²]` and area, accumulated.
#[derive(Clone, Copy, Default)]
struct Moments {
    area: f64,
    x: f64,
    y: f64,
    xx: f64,
    xy: f64,
    yy: f64,
}

impl Moments {
    fn add(&mut self, o: Moments, sign: f64) {
        self.area += sign * o.area;
        self.x += sign * o.x;
        self.y += sign * o.y;
        self.xx += sign * o.xx;
        self.xy += sign * o.xy;
        self.yy += sign * o.yy;
    }

    /// A polygon loop's moments about the origin, made positive whatever its orientation.
    fn of_loop(p: &[[f64; 2]]) -> Moments {
        let mut m = Moments::default();
        for k in 0..p.len() {
            let (a, b) = (p[k], p[(k + 1) % p.len()]);
            let cr = a[0] * b[1] - b[0] * a[1];
            m.area += cr / 2.0;
            m.x += cr * (a[0] + b[0]) / 6.0;
            m.y += cr * (a[1] + b[1]) / 6.0;
            m.xx += cr * (a[0] * a[0] + a[0] * b[0] + b[0] * b[0]) / 12.0;
            m.yy += cr * (a[1] * a[1] + a[1] * b[1] + b[1] * b[1]) / 12.0;
            m.xy += cr * (a[0] * b[1] + 2.0 * a[0] * a[1] + 2.0 * b[0] * b[1] + b[0] * a[1]) / 24.0;
        }
        if m.area < 0.0 {
            let mut n = Moments::default();
            n.add(m, -1.0);
            return n;
        }
        m
    }

    /// A point mass `w` at `p`.
    fn point(p: [f64; 2], w: f64) -> Moments {
        Moments {
            area: w,
            x: w * p[0],
            y: w * p[1],
            xx: w * p[0] * p[0],
            xy: w * p[0] * p[1],
            yy: w * p[1] * p[1],
        }
    }

    fn invariants(&self) -> Invariants {
        let trace = self.xx + self.yy;
        let diff = ((self.xx - self.yy).powi(2) + 4.0 * self.xy * self.xy).sqrt();
        let area = self.area.max(f64::MIN_POSITIVE);
        Invariants {
            area_mm2: self.area.max(0.0),
            gyration_mm2: (trace / area).max(0.0),
            anisotropy: if trace > 0.0 {
                (diff / trace).clamp(0.0, 1.0)
            } else {
                0.0
            },
            offset_mm: if self.area > 0.0 {
                self.x.hypot(self.y) / self.area
            } else {
                0.0
            },
        }
    }
}

/// The part of a candidate contact that presses: where the centre of pressure lies near the edge of the
/// contact, its pressure law lifts part of it off the pad ([`PressureLaw`]), and only the rest shows in an image.
pub fn loaded(contact: &Contact, foundation: &Foundation) -> Contact {
    let lift = PressureLaw::solve(contact, foundation)
        .ok()
        .filter(|l| l.clipped)
        .map(|l| l.support());
    let Some(h) = lift else {
        return contact.clone();
    };
    let mut clipped = Vec::new();
    Contact {
        polygons: contact
            .polygons
            .iter()
            .map(|poly| {
                poly.iter()
                    .map(|lp| {
                        clip_loop(lp, h, &mut clipped);
                        clipped.clone()
                    })
                    .filter(|lp| lp.len() >= 3)
                    .collect()
            })
            .collect(),
        segments: contact
            .segments
            .iter()
            .filter_map(|&s| clip_segment(s, h))
            .collect(),
        points: contact
            .points
            .iter()
            .copied()
            .filter(|&p| h.value(p) > 0.0)
            .collect(),
        ..contact.clone()
    }
}

/// The invariants of a candidate contact about its centre of pressure, over the part that presses
/// ([`loaded`]).
pub fn of_contact(contact: &Contact, foundation: &Foundation) -> Invariants {
    let contact = &loaded(contact, foundation);
    let o = contact.centre_of_pressure;
    let rel = |p: [f64; 2]| [p[0] - o[0], p[1] - o[1]];
    let mut m = Moments::default();
    for poly in &contact.polygons {
        for (i, lp) in poly.iter().enumerate() {
            let pts: Vec<[f64; 2]> = lp.iter().map(|&p| rel(p)).collect();
            m.add(Moments::of_loop(&pts), if i == 0 { 1.0 } else { -1.0 });
        }
    }
    for s in &contact.segments {
        let (a, b) = (rel(s[0]), rel(s[1]));
        let w = (b[0] - a[0]).hypot(b[1] - a[1]) * foundation.line_width_mm;
        // ∫ p pᵀ along the segment: (a aᵀ + (a bᵀ + b aᵀ)/2 + b bᵀ) / 3 per unit length
        m.add(
            Moments {
                area: w,
                x: w * (a[0] + b[0]) / 2.0,
                y: w * (a[1] + b[1]) / 2.0,
                xx: w * (a[0] * a[0] + a[0] * b[0] + b[0] * b[0]) / 3.0,
                xy: w * (2.0 * a[0] * a[1] + a[0] * b[1] + b[0] * a[1] + 2.0 * b[0] * b[1]) / 6.0,
                yy: w * (a[1] * a[1] + a[1] * b[1] + b[1] * b[1]) / 3.0,
            },
            1.0,
        );
    }
    for &p in &contact.points {
        m.add(Moments::point(rel(p), foundation.point_area_mm2), 1.0);
    }
    m.invariants()
}

/// `z^a · z̄^b` for `z = x + i y`, as (real, imaginary).
fn zz(p: [f64; 2], a: u32, b: u32) -> [f64; 2] {
    let mul = |u: [f64; 2], v: [f64; 2]| [u[0] * v[0] - u[1] * v[1], u[0] * v[1] + u[1] * v[0]];
    let mut r = [1.0, 0.0];
    for _ in 0..a {
        r = mul(r, p);
    }
    for _ in 0..b {
        r = mul(r, [p[0], -p[1]]);
    }
    r
}

/// Two rotation-invariant numbers in [−1, 1] that change sign under a reflection, from the complex moments
/// `c_pq = ∫ z^p z̄^q dA` of the pressing part of a contact about its centre of pressure:
/// `Im(c₂₁ · c̄₁₀) / |c₂₁||c₁₀|` and `Im(c₂₀ · c̄₂₁²) / |c₂₀||c₂₁|²` (0 where a moment vanishes). With the
/// [`Invariants`] and the weight they tell apart the poses that are not congruent, mirror images included, so
/// that [`crate::recognize_touch`] matches one pose of each class of congruent ones.
pub fn chirality(contact: &Contact, foundation: &Foundation) -> [f64; 2] {
    let contact = &loaded(contact, foundation);
    let o = contact.centre_of_pressure;
    let rel = |p: [f64; 2]| [p[0] - o[0], p[1] - o[1]];
    // three-point Gauss–Legendre on [0, 1]: exact for the degree-3 moments along a side
    let gauss = [
        (0.5 - 0.5 * 0.6f64.sqrt(), 5.0 / 18.0),
        (0.5, 8.0 / 18.0),
        (0.5 + 0.5 * 0.6f64.sqrt(), 5.0 / 18.0),
    ];
    let orders = [(1, 0), (2, 0), (2, 1)];
    let mut c = [[0.0; 2]; 3];
    let along = |a: [f64; 2], b: [f64; 2], k: usize| {
        let (p, q) = orders[k];
        let mut v = [0.0; 2];
        for &(t, w) in &gauss {
            let z = zz([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])], p, q);
            v[0] += w * z[0];
            v[1] += w * z[1];
        }
        v
    };
    for poly in &contact.polygons {
        for (i, lp) in poly.iter().enumerate() {
            let pts: Vec<[f64; 2]> = lp.iter().map(|&p| rel(p)).collect();
            let n = pts.len();
            let area: f64 = (0..n)
                .map(|j| pts[j][0] * pts[(j + 1) % n][1] - pts[(j + 1) % n][0] * pts[j][1])
                .sum();
            let sign = area.signum() * if i == 0 { 1.0 } else { -1.0 };
            for j in 0..n {
                let (a, b) = (pts[j], pts[(j + 1) % n]);
                let cross = a[0] * b[1] - b[0] * a[1];
                for (k, ck) in c.iter_mut().enumerate() {
                    // a homogeneous f of degree d: ∫∫ f dA = Σ (a × b) ∫₀¹ f(a + t(b − a)) dt / (d + 2)
                    let (p, q) = orders[k];
                    let v = along(a, b, k);
                    let s = sign * cross / f64::from(p + q + 2);
                    ck[0] += s * v[0];
                    ck[1] += s * v[1];
                }
            }
        }
    }
    for seg in &contact.segments {
        let (a, b) = (rel(seg[0]), rel(seg[1]));
        let w = (b[0] - a[0]).hypot(b[1] - a[1]) * foundation.line_width_mm;
        for (k, ck) in c.iter_mut().enumerate() {
            let v = along(a, b, k);
            ck[0] += w * v[0];
            ck[1] += w * v[1];
        }
    }
    for &p in &contact.points {
        for (k, ck) in c.iter_mut().enumerate() {
            let (a, b) = orders[k];
            let z = zz(rel(p), a, b);
            ck[0] += foundation.point_area_mm2 * z[0];
            ck[1] += foundation.point_area_mm2 * z[1];
        }
    }
    let [c10, c20, c21] = c;
    let abs = |z: [f64; 2]| z[0].hypot(z[1]);
    let im_conj = |u: [f64; 2], v: [f64; 2]| u[1] * v[0] - u[0] * v[1];
    let sq = |z: [f64; 2]| [z[0] * z[0] - z[1] * z[1], 2.0 * z[0] * z[1]];
    let ratio = |num: f64, den: f64| {
        if den > 1e-9 * (1.0 + num.abs()) && den > f64::MIN_POSITIVE {
            (num / den).clamp(-1.0, 1.0)
        } else {
            0.0
        }
    };
    [
        ratio(im_conj(c21, c10), abs(c21) * abs(c10)),
        ratio(im_conj(c20, sq(c21)), abs(c20) * abs(c21).powi(2)),
    ]
}

/// The invariants of the observed objects about the fused centre of pressure: each covered taxel a square of its
/// covered area at its centre (with the square's own moment).
pub fn of_analysis(analysis: &Analysis, cop: [f64; 2]) -> Invariants {
    let s = analysis.pressure.sensor;
    let a = s.taxel_area_mm2();
    let own = s.pitch_mm * s.pitch_mm / 12.0;
    let mut m = Moments::default();
    let objects: &[Component] = &analysis.components[..analysis.objects];
    for c in objects {
        for &(i, f) in &c.coverage {
            let [x, y] = s.taxel_centre(i / s.cols, i % s.cols);
            let w = f * a;
            let mut t = Moments::point([x - cop[0], y - cop[1]], w);
            t.xx += w * own;
            t.yy += w * own;
            m.add(t, 1.0);
        }
    }
    m.invariants()
}

/// The invariants of the observed objects' fitted outline polygons about the fused centre of pressure.
pub fn of_outline(analysis: &Analysis, cop: [f64; 2]) -> Invariants {
    let mut m = Moments::default();
    for c in &analysis.components[..analysis.objects] {
        for poly in &c.polygons {
            for (i, lp) in poly.iter().enumerate() {
                let pts: Vec<[f64; 2]> =
                    lp.iter().map(|p| [p[0] - cop[0], p[1] - cop[1]]).collect();
                m.add(Moments::of_loop(&pts), if i == 0 { 1.0 } else { -1.0 });
            }
        }
    }
    m.invariants()
}

/// How far the observed invariants are from a candidate's, in units of the tolerance (≤ 1 passes).
///
/// The tolerances are the discretization errors of the pad on noise-free input, with a margin: the sub-taxel
/// area is off by at most about a quarter taxel along the outline and a taxel at each corner, hence the
/// tolerance `0.3 · area + 4 · pitch²`; the gyration, taken from taxel centres, by at most about a pitch
/// squared plus a relative part, `0.3 · g + pitch²`; the anisotropy by `0.2` plus the relative error of the
/// moments, which grows as the footprint shrinks towards a taxel (`pitch² / g`); the offset of the area's
/// centroid from the centre of pressure by `0.3 · offset + pitch`. An edge or vertex contact
/// presses an area the foundation only models, so its area and shape count four times less.
pub fn distance(
    observed: &Invariants,
    candidate: &Invariants,
    kind: ContactKind,
    pitch: f64,
) -> f64 {
    let p2 = pitch * pitch;
    let da = (observed.area_mm2 - candidate.area_mm2).abs()
        / (0.3 * candidate.area_mm2.max(observed.area_mm2) + 4.0 * p2);
    let dg = (observed.gyration_mm2 - candidate.gyration_mm2).abs()
        / (0.3 * candidate.gyration_mm2.max(observed.gyration_mm2) + p2);
    let de = (observed.anisotropy - candidate.anisotropy).abs()
        / (0.2 + p2 / candidate.gyration_mm2.max(p2 / 4.0));
    let doff = (observed.offset_mm - candidate.offset_mm).abs()
        / (0.3 * candidate.offset_mm.max(observed.offset_mm) + pitch);
    let d = da.max(dg).max(de).max(doff);
    match kind {
        ContactKind::Face => d,
        ContactKind::Edge | ContactKind::Point => d / 4.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rectangle_has_its_closed_form_moments_in_either_orientation() {
        let r = vec![[-2.0, -1.0], [2.0, -1.0], [2.0, 1.0], [-2.0, 1.0]];
        let mut cw = r.clone();
        cw.reverse();
        for lp in [r, cw] {
            let c = Contact {
                polygons: vec![vec![lp]],
                segments: vec![],
                points: vec![],
                weight_n: 1.0,
                centre_of_pressure: [0.0, 0.0],
            };
            let i = of_contact(&c, &Foundation::default());
            // 4 × 2: ∫x² = 4·2·16/12·... = b h³/12 forms: Iyy = h b³ / 12 = 2·64/12, Ixx = b h³ / 12 = 4·8/12
            assert!((i.area_mm2 - 8.0).abs() < 1e-12);
            let (xx, yy) = (2.0 * 64.0 / 12.0, 4.0 * 8.0 / 12.0);
            assert!((i.gyration_mm2 - (xx + yy) / 8.0).abs() < 1e-12);
            assert!((i.anisotropy - (xx - yy) / (xx + yy)).abs() < 1e-12);
        }
    }

    #[test]
    fn chirality_is_kept_by_turns_and_flipped_by_mirrors() {
        let c = Contact {
            polygons: vec![vec![vec![[0.0, 0.0], [6.0, 0.0], [1.0, 2.0]]]],
            segments: vec![],
            points: vec![],
            weight_n: 1.0,
            centre_of_pressure: [2.0, 0.6],
        };
        let mirror = Contact {
            polygons: vec![vec![c.polygons[0][0]
                .iter()
                .map(|p| [p[0], -p[1]])
                .collect()]],
            centre_of_pressure: [2.0, -0.6],
            ..c.clone()
        };
        let f = Foundation::default();
        let a = chirality(&c, &f);
        let b = chirality(&c.placed(3.0, -2.0, 1.1), &f);
        let m = chirality(&mirror, &f);
        for k in 0..2 {
            assert!((a[k] - b[k]).abs() < 1e-9, "{a:?} {b:?}");
            assert!((a[k] + m[k]).abs() < 1e-9, "{a:?} {m:?}");
        }
        assert!(
            a[0].abs() > 1e-3 || a[1].abs() > 1e-3,
            "the triangle is chiral about its point: {a:?}"
        );
    }

    #[test]
    fn moments_do_not_change_when_the_contact_turns_about_its_centre_of_pressure() {
        let c = Contact {
            polygons: vec![vec![vec![[0.0, 0.0], [5.0, 0.0], [1.0, 3.0]]]],
            segments: vec![[[6.0, 1.0], [7.0, 4.0]]],
            points: vec![[-2.0, 2.0]],
            weight_n: 1.0,
            centre_of_pressure: [1.0, 1.0],
        };
        let f = Foundation::default();
        let a = of_contact(&c, &f);
        let b = of_contact(&c.placed(3.0, -2.0, 0.7), &f);
        assert!((a.area_mm2 - b.area_mm2).abs() < 1e-9);
        assert!((a.gyration_mm2 - b.gyration_mm2).abs() < 1e-9);
        assert!((a.anisotropy - b.anisotropy).abs() < 1e-9);
        assert!(a.anisotropy > 0.05, "the test shape is not round");
    }
}
