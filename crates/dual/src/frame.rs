//! The frame of a dual representation: where its origin is.

use rayon::prelude::*;
use steinitz_exact::{side, Plane, Point, Rational, Side};
use steinitz_solid::Solid;

/// Why a dual representation cannot be made or used.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DualError {
    /// The chosen origin lies on the plane of a face, which then has no dual point.
    #[error("the origin {origin} lies on the plane of face {face}; choose another origin")]
    OriginOnFacePlane {
        /// The face.
        face: usize,
        /// The origin, printed exactly.
        origin: String,
    },
    /// A representation is internally inconsistent.
    #[error("{0}")]
    Inconsistent(String),
    /// The representation does not determine the solid by itself (an SDR
    /// whose face graph has several embeddings); the reason says why.
    #[error("{0}; rebuild from the ASDR instead (steinitz dual --augmented)")]
    NotDetermined(String),
    /// The rebuilt solid is invalid.
    #[error("the representation does not describe a valid solid: {0}")]
    Solid(#[from] steinitz_solid::SolidError),
}

/// The face plane `n·x = d` seen from a frame with origin `o`: `n·y = d − n·o`.
pub fn plane_in_frame(plane: &Plane, origin: &[Rational; 3]) -> Plane {
    plane.translated(&origin.clone().map(|c| -c))
}

/// Faces up to which [`choose_origin`] searches for a well-placed origin;
/// larger solids take the vertex centroid when it is on no face plane.
const ORIGIN_SEARCH_FACES: usize = 20_000;

/// The exact sums of the points' coordinates: in machine integers over the
/// lcm of the denominators when that stays small, else in rationals.
fn coordinate_sums(points: &[Point]) -> [Rational; 3] {
    if let Some(s) = coordinate_sums_small(points) {
        return s;
    }
    let mut c = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
    for p in points {
        for (i, x) in p.coords().into_iter().enumerate() {
            c[i] += x;
        }
    }
    c
}

/// [`coordinate_sums`] as `Σ x·(L/w) / L` with `L` the lcm of the
/// denominators `w`, when `L` stays below `2^62` and the sums fit in `i128`.
fn coordinate_sums_small(points: &[Point]) -> Option<[Rational; 3]> {
    let mut l: i64 = 1;
    for p in points {
        let w = p.small_homogeneous()?[3];
        if l % w != 0 {
            let (mut a, mut b) = (l, w);
            while b != 0 {
                (a, b) = (b, a % b);
            }
            l = (l / a).checked_mul(w)?;
            if l >= 1 << 62 {
                return None;
            }
        }
    }
    let mut sum = [0i128; 3];
    for p in points {
        let h = p.small_homogeneous()?;
        let f = (l / h[3]) as i128;
        for i in 0..3 {
            sum[i] = sum[i].checked_add((h[i] as i128).checked_mul(f)?)?;
        }
    }
    let l = Rational::from(l);
    Some(sum.map(|s| Rational::from(steinitz_exact::Int::from(s)) / &l))
}

/// Chooses an origin on no face plane, as far from the face planes as a
/// small search finds (far planes keep dual points near the unit sphere):
/// among the vertex centroid and the points `lo + (hi − lo)·k/6` of the
/// bounding box, the one inside every face plane if any (a convex solid
/// has such points), else the one farthest from its nearest face plane.
/// Whether a candidate lies on a plane is decided exactly; the distances
/// only rank candidates.
pub fn choose_origin(solid: &Solid) -> [Rational; 3] {
    let n = Rational::from(solid.vertices().len() as i64);
    let c = coordinate_sums(solid.vertices()).map(|x| x / &n);
    let faces = solid.faces();
    let on_no_plane = |o: &[Rational; 3]| {
        let p = Point::from_rationals(o);
        let off = |f: &steinitz_solid::Face| side(&f.plane, &p) != Side::On;
        if faces.len() < steinitz_base::parallel::PAR_MIN {
            faces.iter().all(off)
        } else {
            faces.par_iter().all(off)
        }
    };
    let large = faces.len() > ORIGIN_SEARCH_FACES;
    // the centroid alone needs no ranking (nor the bounding box)
    if large && on_no_plane(&c) {
        return c;
    }
    let (lo, hi) = steinitz_solid::measure::bounding_box(solid.vertices());
    if !large {
        let mut candidates = vec![c.clone()];
        for i in 1..6i64 {
            for j in 1..6i64 {
                for k in 1..6i64 {
                    let t = [i, j, k].map(|x| Rational::from(x) / Rational::from(6));
                    candidates.push([0, 1, 2].map(|a| &lo[a] + (&hi[a] - &lo[a]) * &t[a]));
                }
            }
        }
        let planes: Vec<[f64; 4]> = faces.iter().map(|f| f.plane.to_f64_unit()).collect();
        let score = |o: &[Rational; 3]| {
            let p = o
                .clone()
                .map(|x| steinitz_exact::number::rational_to_f64(&x));
            let mut inside = true;
            let mut nearest = f64::INFINITY;
            for q in &planes {
                let d = q[3] - (q[0] * p[0] + q[1] * p[1] + q[2] * p[2]);
                inside &= d > 0.0;
                nearest = nearest.min(d.abs());
            }
            (inside, nearest)
        };
        let mut scored: Vec<(bool, f64, usize)> = candidates
            .iter()
            .enumerate()
            .map(|(i, o)| {
                let (inside, nearest) = score(o);
                (inside, nearest, i)
            })
            .collect();
        // inside first, then farthest from the nearest plane, then the earlier candidate
        scored.sort_by(|a, b| b.0.cmp(&a.0).then(b.1.total_cmp(&a.1)).then(a.2.cmp(&b.2)));
        for &(_, _, i) in &scored {
            if on_no_plane(&candidates[i]) {
                return candidates[i].clone();
            }
        }
    }
    // every candidate lies on some plane: small offsets from the centroid
    let size = (0..3)
        .map(|i| &hi[i] - &lo[i])
        .max()
        .unwrap_or(Rational::ONE);
    for k in 1..1000i64 {
        let step = &size / Rational::from(1000 + 7 * k);
        let o = [
            &c[0] + &step * Rational::from(k),
            &c[1] + &step * Rational::from(k * k % 13 - 6),
            &c[2] + &step * Rational::from(k * 31 % 17 - 8),
        ];
        if on_no_plane(&o) {
            return o;
        }
    }
    c
}
