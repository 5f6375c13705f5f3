//! Exact point-in-solid tests by ray parity.

use steinitz_exact::predicates::normal_dot_sign;
use steinitz_exact::{orient3d, plane_through, side, Int, Point, Side, Sign};

/// Deterministic ray directions; the next one is tried whenever a ray meets
/// an edge or a vertex exactly.
fn direction(k: usize) -> [i64; 3] {
    let mut s = 0x9E37_79B9_7F4A_7C15u64.wrapping_mul(k as u64 + 1);
    let mut next = || {
        s ^= s >> 33;
        s = s.wrapping_mul(0xff51_afd7_ed55_8ccd);
        s ^= s >> 29;
        (s % 2001) as i64 - 1000
    };
    let d = [next(), next(), next()];
    if d == [0, 0, 0] {
        [1, 2, 3]
    } else {
        d
    }
}

/// True when `probe` is enclosed an odd number of times by the closed
/// surface made of `triangles` (a point on the surface gives an unspecified
/// answer). Exact: rays that graze an edge or a vertex are discarded.
pub fn ray_parity(
    probe: &Point,
    triangles: impl Iterator<Item = [usize; 3]>,
    points: &[Point],
) -> bool {
    let tris: Vec<[usize; 3]> = triangles.collect();
    'attempt: for k in 0..64 {
        let d = direction(k);
        let q = probe.translated(&d.map(|c| steinitz_exact::Rational::from(Int::from(c))));
        let mut crossings = 0usize;
        for t in &tris {
            let [a, b, c] = t.map(|i| &points[i]);
            let s = [
                orient3d(probe, &q, a, b),
                orient3d(probe, &q, b, c),
                orient3d(probe, &q, c, a),
            ];
            let pos = s.iter().filter(|&&x| x == Sign::Positive).count();
            let neg = s.iter().filter(|&&x| x == Sign::Negative).count();
            if pos > 0 && neg > 0 {
                continue; // the line misses the triangle
            }
            if pos + neg < 3 {
                if pos + neg == 0 {
                    continue; // the line lies in the triangle's plane: cannot cross it
                }
                continue 'attempt; // through an edge or a vertex: try another ray
            }
            let Some(plane) = plane_through(a, b, c) else {
                continue;
            };
            let sp = side(&plane, probe);
            let sd = normal_dot_sign(&plane, &d.map(Int::from));
            if sp == Side::On || sd == Sign::Zero {
                continue 'attempt;
            }
            let forward = (sp == Side::Below) == (sd == Sign::Positive);
            if forward {
                crossings += 1;
            }
        }
        return crossings % 2 == 1;
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inside_a_tetrahedron() {
        let pts = vec![
            Point::from_ints(0, 0, 0),
            Point::from_ints(10, 0, 0),
            Point::from_ints(0, 10, 0),
            Point::from_ints(0, 0, 10),
        ];
        let tris = [[0, 2, 1], [0, 1, 3], [0, 3, 2], [1, 2, 3]];
        assert!(ray_parity(
            &Point::from_ints(1, 1, 1),
            tris.into_iter(),
            &pts
        ));
        assert!(!ray_parity(
            &Point::from_ints(5, 5, 5),
            tris.into_iter(),
            &pts
        ));
        assert!(!ray_parity(
            &Point::from_ints(-1, 1, 1),
            tris.into_iter(),
            &pts
        ));
    }
}
