//! Exact measures of solids: volume, centroid, bounding box; area for display.

use crate::solid::Solid;
use steinitz_exact::construct::polygon_moments;
use steinitz_exact::{Point, Rational};

/// The measures of a solid.
#[derive(Clone, Debug, PartialEq)]
pub struct Measures {
    /// Exact enclosed volume (cavities subtract).
    pub volume: Rational,
    /// Exact centroid of the enclosed material; `None` when the volume is zero.
    pub centroid: Option<[Rational; 3]>,
    /// Surface area (a sum of square roots: floating point, for display).
    pub area: f64,
    /// Exact axis-aligned bounding box: minimum corner.
    pub bbox_min: [Rational; 3],
    /// Exact axis-aligned bounding box: maximum corner.
    pub bbox_max: [Rational; 3],
}

/// Six times the volume and 24 times the first moments of the given faces
/// ([`polygon_moments`]), exactly.
fn moments<'a>(
    solid: &'a Solid,
    faces: impl Iterator<Item = &'a crate::solid::Face>,
) -> (Rational, [Rational; 3]) {
    let loops = faces.flat_map(|f| f.loops.iter().map(Vec::as_slice));
    polygon_moments(solid.vertices(), loops)
}

/// The exact signed volume of each shell (negative for cavities).
pub fn shell_volumes(solid: &Solid) -> Vec<Rational> {
    solid
        .shells()
        .iter()
        .map(|sh| moments(solid, sh.faces.iter().map(|&f| &solid.faces()[f])).0 / Rational::from(6))
        .collect()
}

/// The exact volume of a solid.
pub fn volume(solid: &Solid) -> Rational {
    moments(solid, solid.faces().iter()).0 / Rational::from(6)
}

/// Surface area in floating point.
pub fn area(solid: &Solid) -> f64 {
    let vs: Vec<[f64; 3]> = solid.vertices().iter().map(Point::to_f64).collect();
    let mut total = 0.0;
    for face in solid.faces() {
        let mut n = [0.0f64; 3];
        for l in &face.loops {
            for k in 0..l.len() {
                let p = vs[l[k]];
                let q = vs[l[(k + 1) % l.len()]];
                n[0] += (p[1] - q[1]) * (p[2] + q[2]);
                n[1] += (p[2] - q[2]) * (p[0] + q[0]);
                n[2] += (p[0] - q[0]) * (p[1] + q[1]);
            }
        }
        total += 0.5 * (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    }
    total
}

/// Exact bounding box corners.
pub fn bounding_box(vertices: &[Point]) -> ([Rational; 3], [Rational; 3]) {
    bounding_box_small(vertices).unwrap_or_else(|| bounding_box_rational(vertices))
}

/// [`bounding_box`] by comparing the rational coordinates.
fn bounding_box_rational(vertices: &[Point]) -> ([Rational; 3], [Rational; 3]) {
    let mut lo = vertices[0].coords();
    let mut hi = lo.clone();
    for p in &vertices[1..] {
        let c = p.coords();
        for i in 0..3 {
            if c[i] < lo[i] {
                lo[i] = c[i].clone();
            }
            if c[i] > hi[i] {
                hi[i] = c[i].clone();
            }
        }
    }
    (lo, hi)
}

/// [`bounding_box`] when every homogeneous integer is below `2^53`: the
/// extreme points per axis are found by exact cross-multiplied comparisons
/// in `i128` (`x/w < x'/w'` iff `x w' < x' w`, as `w, w' > 0`), and only
/// their coordinates become rationals.
fn bounding_box_small(vertices: &[Point]) -> Option<([Rational; 3], [Rational; 3])> {
    let h: Vec<[i64; 4]> = vertices
        .iter()
        .map(Point::small_homogeneous)
        .collect::<Option<_>>()?;
    let less = |a: &[i64; 4], b: &[i64; 4], i: usize| {
        (a[i] as i128) * (b[3] as i128) < (b[i] as i128) * (a[3] as i128)
    };
    let mut lo = [0usize; 3];
    let mut hi = [0usize; 3];
    for (v, p) in h.iter().enumerate() {
        for i in 0..3 {
            if less(p, &h[lo[i]], i) {
                lo[i] = v;
            }
            if less(&h[hi[i]], p, i) {
                hi[i] = v;
            }
        }
    }
    Some((
        [0, 1, 2].map(|i| vertices[lo[i]].coord(i)),
        [0, 1, 2].map(|i| vertices[hi[i]].coord(i)),
    ))
}

/// All measures of `solid`.
pub fn measures(solid: &Solid) -> Measures {
    let (s, t) = moments(solid, solid.faces().iter());
    let volume = &s / Rational::from(6);
    let centroid = if s == Rational::ZERO {
        None
    } else {
        let four_s = &s * Rational::from(4);
        Some(t.map(|m| m / &four_s))
    };
    let (bbox_min, bbox_max) = bounding_box(solid.vertices());
    Measures {
        volume,
        centroid,
        area: area(solid),
        bbox_min,
        bbox_max,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn small_bounding_box_agrees_with_rationals() {
        let h = |x: i128, y: i128, z: i128, w: i128| Point::from_i128([x, y, z, w]).unwrap();
        let pts = vec![
            h(1, 2, 3, 7),
            h(-5, 9, 0, 3),
            h(4, -4, 11, 5),
            h(2, 2, 2, 1),
            h(-1, 3, -8, 2),
        ];
        let fast = bounding_box_small(&pts).unwrap();
        assert_eq!(fast, bounding_box_rational(&pts));
        assert_eq!(fast.0.map(|r| r.to_string()), ["-5/3", "-4/5", "-4"]);
        assert_eq!(fast.1.map(|r| r.to_string()), ["2", "3", "11/5"]);
    }
}
