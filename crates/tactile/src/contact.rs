//! What touches the pad ([`Contact`]) and the pressure it makes there ([`PressureLaw`]): a rigid object on an
//! elastic (Winkler) foundation.

use crate::geometry::{
    add_loop_moments, add_point_moments, add_segment_moments, clip_loop, clip_segment, signed_area,
    HalfPlane, Moments,
};
use serde::{Deserialize, Serialize};

/// What an object touches the pad with, in the pad frame (mm), and how hard it presses.
///
/// A footprint may mix the three kinds of contact a resting polyhedron makes: faces (`polygons`, each an outer loop
/// followed by its holes, any orientation, non-convex allowed), edges (`segments`) and vertices (`points`). The
/// centre of pressure is the vertical projection of the centre of mass; it must lie inside the convex hull of the
/// contact, or the object would tip.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Contact {
    /// Face contacts: each polygon is its outer loop, then its holes.
    pub polygons: Vec<Vec<Vec<[f64; 2]>>>,
    /// Edge contacts.
    pub segments: Vec<[[f64; 2]; 2]>,
    /// Vertex contacts.
    pub points: Vec<[f64; 2]>,
    /// The object's weight, N.
    pub weight_n: f64,
    /// The centre of pressure (the projected centre of mass), mm.
    pub centre_of_pressure: [f64; 2],
}

/// How the pad's elastic cover takes edge and vertex contacts: an edge presses a strip `line_width_mm` wide and a
/// vertex a patch of `point_area_mm2`, under the same law as a face.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Foundation {
    /// Effective width of an edge contact, mm.
    pub line_width_mm: f64,
    /// Effective area of a vertex contact, mm².
    pub point_area_mm2: f64,
}

impl Default for Foundation {
    /// An edge presses a 1 mm strip, a vertex 1 mm².
    fn default() -> Foundation {
        Foundation {
            line_width_mm: 1.0,
            point_area_mm2: 1.0,
        }
    }
}

/// Why a contact has no pressure law.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ContactError {
    /// A coordinate, the weight or the centre of pressure is not finite.
    #[error("the contact has a coordinate that is not a finite number ({0})")]
    NotFinite(&'static str),
    /// The weight is not positive.
    #[error("the weight must be positive, not {0} N")]
    Weight(f64),
    /// A loop of fewer than three vertices.
    #[error(
        "loop {loop_index} of polygon {polygon} has {vertices} vertices; a loop needs at least 3"
    )]
    ShortLoop {
        /// The polygon.
        polygon: usize,
        /// The loop within it (0 = outer).
        loop_index: usize,
        /// Its vertex count.
        vertices: usize,
    },
    /// Nothing of positive measure touches.
    #[error("the contact touches nowhere (no polygon area, segment length or point)")]
    Empty,
    /// The foundation's line width or point area is not positive.
    #[error("the foundation's line width and point area must be positive")]
    Foundation,
    /// No non-negative affine pressure has this weight and centre of pressure: it lies outside the contact's
    /// convex hull, or on its boundary.
    #[error("the centre of pressure ({x}, {y}) mm is not inside the contact's convex hull: the object would tip")]
    Tipping {
        /// x of the centre of pressure.
        x: f64,
        /// y of the centre of pressure.
        y: f64,
    },
}

/// The pressure `p(x, y) = max(0, α + β·x + γ·y)` in kPa at pad point (x, y) mm, over a contact.
///
/// Found by [`PressureLaw::solve`]: its integral over the contact is the weight and its centre of pressure the
/// given one.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PressureLaw {
    /// α, kPa.
    pub alpha: f64,
    /// β, kPa/mm.
    pub beta: f64,
    /// γ, kPa/mm.
    pub gamma: f64,
    /// Newton steps taken (1 when no part of the contact is in tension).
    pub iterations: usize,
    /// Whether the affine fit over the whole contact went negative somewhere, so the region was clipped.
    pub clipped: bool,
}

impl PressureLaw {
    /// The affine part `α + β·x + γ·y` (negative where the contact lifts off).
    pub fn affine(&self, p: [f64; 2]) -> f64 {
        self.alpha + self.beta * p[0] + self.gamma * p[1]
    }

    /// The pressure at `p`, kPa (zero where the affine part is negative).
    pub fn at(&self, p: [f64; 2]) -> f64 {
        self.affine(p).max(0.0)
    }

    /// The half-plane where the pressure is positive.
    pub fn support(&self) -> HalfPlane {
        HalfPlane {
            a: self.alpha,
            b: self.beta,
            c: self.gamma,
        }
    }

    /// The law for `contact` on `foundation`.
    ///
    /// The equations are `∫ max(0, θ·φ) φ dμ = b` with `φ = (1, x, y)`, `μ` the contact's measure (area, strip
    /// width × length, point area) and `b = 1000·W·(1, cx, cy)` (kPa·mm² per N). Their left side is the gradient of
    /// the convex function `Φ(θ) = ½ θᵀ M(θ) θ − θ·b`, where `M(θ) = ∫_{θ·φ > 0} φ φᵀ dμ` are the second moments of the
    /// part in compression; Newton's method on it is "fit the affine law over the region in compression, clip the
    /// region where the fit is negative, refit", with backtracking on Φ so that it always converges. It stops when
    /// a full step no longer moves θ; then the weight and centre of pressure are checked, and a centre of pressure
    /// they cannot reach is [`ContactError::Tipping`].
    pub fn solve(contact: &Contact, foundation: &Foundation) -> Result<PressureLaw, ContactError> {
        let prepared = Prepared::new(contact, foundation)?;
        prepared.solve()
    }
}

/// A contact in coordinates centred on its centre of pressure and scaled to unit size, which keeps the 3 × 3
/// systems well conditioned.
struct Prepared {
    loops: Vec<Vec<[f64; 2]>>,
    segments: Vec<[[f64; 2]; 2]>,
    points: Vec<[f64; 2]>,
    line_width: f64,
    point_area: f64,
    centre: [f64; 2],
    scale: f64,
    weight: f64,
}

fn finite(p: [f64; 2]) -> bool {
    p[0].is_finite() && p[1].is_finite()
}

impl Prepared {
    fn new(contact: &Contact, foundation: &Foundation) -> Result<Prepared, ContactError> {
        if !contact.weight_n.is_finite() {
            return Err(ContactError::NotFinite("weight"));
        }
        if contact.weight_n <= 0.0 {
            return Err(ContactError::Weight(contact.weight_n));
        }
        if !finite(contact.centre_of_pressure) {
            return Err(ContactError::NotFinite("centre of pressure"));
        }
        if !(foundation.line_width_mm > 0.0
            && foundation.point_area_mm2 > 0.0
            && foundation.line_width_mm.is_finite()
            && foundation.point_area_mm2.is_finite())
        {
            return Err(ContactError::Foundation);
        }
        let mut all: Vec<[f64; 2]> = Vec::new();
        for (pi, poly) in contact.polygons.iter().enumerate() {
            for (li, lp) in poly.iter().enumerate() {
                if lp.len() < 3 {
                    return Err(ContactError::ShortLoop {
                        polygon: pi,
                        loop_index: li,
                        vertices: lp.len(),
                    });
                }
                if !lp.iter().all(|&p| finite(p)) {
                    return Err(ContactError::NotFinite("polygon"));
                }
                all.extend(lp);
            }
        }
        if !contact
            .segments
            .iter()
            .all(|s| finite(s[0]) && finite(s[1]))
        {
            return Err(ContactError::NotFinite("segment"));
        }
        if !contact.points.iter().all(|&p| finite(p)) {
            return Err(ContactError::NotFinite("point"));
        }
        all.extend(contact.segments.iter().flatten());
        all.extend(&contact.points);
        let c = contact.centre_of_pressure;
        let scale = all
            .iter()
            .map(|p| (p[0] - c[0]).abs().max((p[1] - c[1]).abs()))
            .fold(0.0, f64::max);
        if scale == 0.0 || all.is_empty() {
            return Err(ContactError::Empty);
        }
        let local = |p: [f64; 2]| [(p[0] - c[0]) / scale, (p[1] - c[1]) / scale];
        let mut loops = Vec::new();
        for poly in &contact.polygons {
            for (li, lp) in poly.iter().enumerate() {
                let mut l: Vec<[f64; 2]> = lp.iter().map(|&p| local(p)).collect();
                // outer loops count positively, holes negatively, whatever their given orientation
                let a = signed_area(&l);
                if (li == 0) != (a > 0.0) {
                    l.reverse();
                }
                loops.push(l);
            }
        }
        Ok(Prepared {
            loops,
            segments: contact
                .segments
                .iter()
                .map(|s| [local(s[0]), local(s[1])])
                .collect(),
            points: contact.points.iter().map(|&p| local(p)).collect(),
            line_width: foundation.line_width_mm / scale,
            point_area: foundation.point_area_mm2 / (scale * scale),
            centre: c,
            scale,
            weight: contact.weight_n,
        })
    }

    /// The moments of the part of the contact where `h > 0` (all of it for `None`).
    fn moments(&self, h: Option<HalfPlane>) -> Moments {
        let mut m = [0.0; 6];
        let mut clipped = Vec::new();
        for lp in &self.loops {
            match h {
                Some(h) => {
                    clip_loop(lp, h, &mut clipped);
                    add_loop_moments(&clipped, &mut m);
                }
                None => add_loop_moments(lp, &mut m),
            }
        }
        for &s in &self.segments {
            let s = match h {
                Some(h) => clip_segment(s, h),
                None => Some(s),
            };
            if let Some(s) = s {
                add_segment_moments(s, self.line_width, &mut m);
            }
        }
        for &p in &self.points {
            if h.is_none_or(|h| h.value(p) > 0.0) {
                add_point_moments(p, self.point_area, &mut m);
            }
        }
        m
    }

    fn solve(&self) -> Result<PressureLaw, ContactError> {
        // in local units the right side is (1, 0, 0): unit weight, centre of pressure at the origin
        let b = [1.0, 0.0, 0.0];
        let full = self.moments(None);
        if full[0] <= 0.0 {
            return Err(ContactError::Empty);
        }
        let mut theta = solve_moments(&full, b);
        let mut iterations = 1;
        let mut clipped = false;
        let phi = |theta: [f64; 3], m: &Moments| {
            let q = quad(m, theta);
            0.5 * q - theta[0]
        };
        loop {
            let h = HalfPlane {
                a: theta[0],
                b: theta[1],
                c: theta[2],
            };
            if self.min_affine(h) >= 0.0 && iterations == 1 {
                break; // nothing in tension: the plain affine fit is the law
            }
            clipped = true;
            let m = self.moments(Some(h));
            let target = solve_moments(&m, b);
            let d = [
                target[0] - theta[0],
                target[1] - theta[1],
                target[2] - theta[2],
            ];
            let size = theta.iter().map(|v| v.abs()).fold(0.0, f64::max);
            let grad = sub(mat_vec(&m, theta), b);
            let converged = d.iter().map(|v| v.abs()).fold(0.0, f64::max) <= 1e-14 * size
                || grad.iter().all(|r| r.abs() <= 1e-15);
            if converged || iterations > 200 {
                break;
            }
            // backtracking on Φ: the full step is Newton's; halve it while Φ does not decrease enough. Near the
            // solution Φ changes by less than its rounding, so a step that shrinks the residual ‖F‖ is taken too.
            let slope = dot(grad, d);
            let phi0 = phi(theta, &m);
            let res0 = dot(grad, grad);
            let mut t = 1.0;
            let mut next = target;
            for _ in 0..40 {
                next = [
                    theta[0] + t * d[0],
                    theta[1] + t * d[1],
                    theta[2] + t * d[2],
                ];
                let hn = HalfPlane {
                    a: next[0],
                    b: next[1],
                    c: next[2],
                };
                let mn = self.moments(Some(hn));
                let gn = sub(mat_vec(&mn, next), b);
                if phi(next, &mn) <= phi0 + 1e-4 * t * slope || dot(gn, gn) < res0 {
                    break;
                }
                t *= 0.5;
            }
            theta = next;
            iterations += 1;
        }
        // check the law delivers the weight and the centre of pressure
        let h = HalfPlane {
            a: theta[0],
            b: theta[1],
            c: theta[2],
        };
        let m = self.moments(clipped.then_some(h));
        let got = mat_vec(&m, theta);
        let ok = (got[0] - 1.0).abs() <= 1e-9
            && got[1].abs() <= 1e-9
            && got[2].abs() <= 1e-9
            && got[0] > 0.0;
        if !ok || !theta.iter().all(|v| v.is_finite()) {
            return Err(ContactError::Tipping {
                x: self.centre[0],
                y: self.centre[1],
            });
        }
        // back to pad units: p = 1000 W / s² · (t0 + t1 (x − cx)/s + t2 (y − cy)/s)
        let k = 1000.0 * self.weight / (self.scale * self.scale);
        let beta = k * theta[1] / self.scale;
        let gamma = k * theta[2] / self.scale;
        Ok(PressureLaw {
            alpha: k * theta[0] - beta * self.centre[0] - gamma * self.centre[1],
            beta,
            gamma,
            iterations,
            clipped,
        })
    }

    /// The least value of the affine function `h` over the contact (at a vertex, an affine function's minimum).
    fn min_affine(&self, h: HalfPlane) -> f64 {
        let mut m = f64::INFINITY;
        for p in self
            .loops
            .iter()
            .flatten()
            .chain(self.segments.iter().flatten())
            .chain(&self.points)
        {
            m = m.min(h.value(*p));
        }
        m
    }
}

fn mat(m: &Moments) -> [[f64; 3]; 3] {
    [[m[0], m[1], m[2]], [m[1], m[3], m[4]], [m[2], m[4], m[5]]]
}

fn mat_vec(m: &Moments, v: [f64; 3]) -> [f64; 3] {
    let a = mat(m);
    [dot(a[0], v), dot(a[1], v), dot(a[2], v)]
}

fn quad(m: &Moments, v: [f64; 3]) -> f64 {
    dot(mat_vec(m, v), v)
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// Solves `M θ = b` for the symmetric positive semi-definite moment matrix `M` by its eigen-decomposition,
/// dropping directions of (relatively) zero eigenvalue: a contact along one line (edges on a line) or at one point
/// leaves the slope across it free, and the least-norm solution sets it to zero.
fn solve_moments(m: &Moments, b: [f64; 3]) -> [f64; 3] {
    let (vals, vecs) = jacobi_eigen(mat(m));
    let top = vals.iter().copied().fold(0.0, f64::max);
    let mut x = [0.0; 3];
    for k in 0..3 {
        if vals[k] > 1e-12 * top {
            let v = [vecs[0][k], vecs[1][k], vecs[2][k]];
            let c = dot(v, b) / vals[k];
            for i in 0..3 {
                x[i] += c * v[i];
            }
        }
    }
    x
}

/// Eigenvalues and eigenvectors (columns) of a symmetric 3 × 3 matrix by cyclic Jacobi rotations.
#[allow(clippy::needless_range_loop)] // rotations read clearest with indices
fn jacobi_eigen(mut a: [[f64; 3]; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
    let mut v = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
    for _ in 0..50 {
        let off = a[0][1].abs() + a[0][2].abs() + a[1][2].abs();
        let diag = a[0][0].abs() + a[1][1].abs() + a[2][2].abs();
        if off <= 1e-300 || off <= f64::EPSILON * 1e-3 * diag {
            break;
        }
        for (p, q) in [(0, 1), (0, 2), (1, 2)] {
            if a[p][q] == 0.0 {
                continue;
            }
            let theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
            let t = theta.signum() / (theta.abs() + (theta * theta + 1.0).sqrt());
            let t = if theta == 0.0 { 1.0 } else { t };
            let c = 1.0 / (t * t + 1.0).sqrt();
            let s = t * c;
            for k in 0..3 {
                let (akp, akq) = (a[k][p], a[k][q]);
                a[k][p] = c * akp - s * akq;
                a[k][q] = s * akp + c * akq;
            }
            for k in 0..3 {
                let (apk, aqk) = (a[p][k], a[q][k]);
                a[p][k] = c * apk - s * aqk;
                a[q][k] = s * apk + c * aqk;
            }
            for row in &mut v {
                let (vp, vq) = (row[p], row[q]);
                row[p] = c * vp - s * vq;
                row[q] = s * vp + c * vq;
            }
        }
    }
    ([a[0][0], a[1][1], a[2][2]], v)
}

impl Contact {
    /// The contact moved rigidly: each point `q` to `R(θ)·q + (x, y)` (θ counter-clockwise, radians), the centre
    /// of pressure with it.
    pub fn placed(&self, x: f64, y: f64, theta: f64) -> Contact {
        let (s, c) = theta.sin_cos();
        let f = |p: [f64; 2]| [c * p[0] - s * p[1] + x, s * p[0] + c * p[1] + y];
        Contact {
            polygons: self
                .polygons
                .iter()
                .map(|poly| {
                    poly.iter()
                        .map(|lp| lp.iter().map(|&p| f(p)).collect())
                        .collect()
                })
                .collect(),
            segments: self.segments.iter().map(|s| [f(s[0]), f(s[1])]).collect(),
            points: self.points.iter().map(|&p| f(p)).collect(),
            weight_n: self.weight_n,
            centre_of_pressure: f(self.centre_of_pressure),
        }
    }

    /// The same footprint pressing with another weight.
    pub fn with_weight(&self, weight_n: f64) -> Contact {
        Contact {
            weight_n,
            ..self.clone()
        }
    }

    /// The area of the face contacts, mm² (holes subtracted).
    pub fn area_mm2(&self) -> f64 {
        self.polygons
            .iter()
            .map(|poly| {
                poly.iter()
                    .enumerate()
                    .map(|(i, lp)| {
                        if i == 0 {
                            signed_area(lp).abs()
                        } else {
                            -signed_area(lp).abs()
                        }
                    })
                    .sum::<f64>()
            })
            .sum()
    }

    /// The directions of the boundary edges of the face contacts and of the edge contacts, radians in [0, π).
    pub fn edge_directions(&self) -> Vec<f64> {
        let mut d = Vec::new();
        let mut push = |p: [f64; 2], q: [f64; 2]| {
            let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
            if dx != 0.0 || dy != 0.0 {
                d.push(dy.atan2(dx).rem_euclid(std::f64::consts::PI));
            }
        };
        for lp in self.polygons.iter().flatten() {
            for i in 0..lp.len() {
                push(lp[i], lp[(i + 1) % lp.len()]);
            }
        }
        for s in &self.segments {
            push(s[0], s[1]);
        }
        d
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<[f64; 2]> {
        vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
    }

    fn contact(polys: Vec<Vec<Vec<[f64; 2]>>>, w: f64, cop: [f64; 2]) -> Contact {
        Contact {
            polygons: polys,
            segments: vec![],
            points: vec![],
            weight_n: w,
            centre_of_pressure: cop,
        }
    }

    #[test]
    fn uniform_pressure_at_the_centroid() {
        let c = contact(vec![vec![rect(0.0, 0.0, 10.0, 20.0)]], 2.0, [5.0, 10.0]);
        let law = PressureLaw::solve(&c, &Foundation::default()).unwrap();
        // 2 N over 200 mm² = 10 kPa
        assert!(
            (law.alpha - 10.0).abs() < 1e-9 && law.beta.abs() < 1e-12 && law.gamma.abs() < 1e-12
        );
        assert!(!law.clipped);
    }

    #[test]
    fn cop_near_an_edge_clips_to_the_triangle_law() {
        // on [0, 1] a law max(0, a + b x) with centre of pressure c < 1/3 is a triangle on [0, 3c]
        let c = contact(vec![vec![rect(0.0, 0.0, 30.0, 1.0)]], 1.0, [4.0, 0.5]);
        let law = PressureLaw::solve(&c, &Foundation::default()).unwrap();
        assert!(law.clipped);
        assert!((-law.alpha / law.beta - 12.0).abs() < 1e-9, "{law:?}");
        let cop_outside = contact(vec![vec![rect(0.0, 0.0, 30.0, 1.0)]], 1.0, [31.0, 0.5]);
        assert!(matches!(
            PressureLaw::solve(&cop_outside, &Foundation::default()),
            Err(ContactError::Tipping { .. })
        ));
    }

    #[test]
    fn two_points_share_the_weight_by_the_lever_rule() {
        let c = Contact {
            polygons: vec![],
            segments: vec![],
            points: vec![[0.0, 0.0], [10.0, 0.0]],
            weight_n: 1.0,
            centre_of_pressure: [2.5, 0.0],
        };
        let law = PressureLaw::solve(&c, &Foundation::default()).unwrap();
        // 0.75 N and 0.25 N on 1 mm² each
        assert!(
            (law.at([0.0, 0.0]) - 750.0).abs() < 1e-9 && (law.at([10.0, 0.0]) - 250.0).abs() < 1e-9
        );
    }

    #[test]
    fn bad_contacts_are_named_errors() {
        let f = Foundation::default();
        let short = contact(vec![vec![vec![[0.0, 0.0], [1.0, 0.0]]]], 1.0, [0.0, 0.0]);
        assert!(matches!(
            PressureLaw::solve(&short, &f),
            Err(ContactError::ShortLoop { .. })
        ));
        let nan = contact(vec![vec![rect(0.0, 0.0, f64::NAN, 1.0)]], 1.0, [0.5, 0.5]);
        assert!(matches!(
            PressureLaw::solve(&nan, &f),
            Err(ContactError::NotFinite(_))
        ));
        let light = contact(vec![vec![rect(0.0, 0.0, 1.0, 1.0)]], 0.0, [0.5, 0.5]);
        assert!(matches!(
            PressureLaw::solve(&light, &f),
            Err(ContactError::Weight(_))
        ));
        assert!(matches!(
            PressureLaw::solve(&contact(vec![], 1.0, [0.0, 0.0]), &f),
            Err(ContactError::Empty)
        ));
    }
}
