//! Exact parameterized primitive solids (the thesis' box, tetrahedron,
//! cylinder as an n-sided prism, cone as an n-sided pyramid, and frustum).
//!
//! Regular polygons use rational points lying exactly on the circle of the
//! given radius: the angle `θ` is represented through a rational
//! approximation `t ≈ tan(θ/2)` (denominator `2^20`), giving the point
//! `r((1 − t²)/(1 + t²), 2t/(1 + t²))`. The polygon is therefore exactly
//! convex and cyclic, and its angles are within about `2^-19` rad of regular.

use crate::build::{build_solid, BuildOptions};
use crate::error::SolidError;
use crate::solid::Solid;
use crate::soup::Soup;
use steinitz_base::cube;
use steinitz_exact::{Int, Point, Rational};

/// Why a primitive's parameters are not acceptable.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PrimitiveError {
    /// A size is zero or negative, or a polygon has fewer than 3 sides.
    #[error("invalid parameter: {0}")]
    Parameter(String),
    /// The solid could not be built (should not happen for valid parameters).
    #[error(transparent)]
    Solid(#[from] SolidError),
}

fn positive(name: &str, v: &Rational) -> Result<(), PrimitiveError> {
    if *v > Rational::ZERO {
        Ok(())
    } else {
        Err(PrimitiveError::Parameter(format!(
            "{name} must be positive"
        )))
    }
}

fn from_soup(points: Vec<Point>, faces: Vec<Vec<usize>>) -> Result<Solid, PrimitiveError> {
    let (s, _) = build_solid(&Soup::new(points, faces), &BuildOptions::default())?;
    Ok(s)
}

fn r3(x: &Rational, y: &Rational, z: &Rational) -> Point {
    Point::from_rationals(&[x.clone(), y.clone(), z.clone()])
}

/// The axis-aligned box with opposite corners `lo` and `hi`.
pub fn cuboid(lo: [Rational; 3], hi: [Rational; 3]) -> Result<Solid, PrimitiveError> {
    let mut edges: [[Rational; 3]; 3] = Default::default();
    for i in 0..3 {
        let size = &hi[i] - &lo[i];
        positive("box size", &size)?;
        edges[i][i] = size;
    }
    parallelepiped(lo, edges)
}

/// The parallelepiped spanned by three edge vectors from `origin`.
pub fn parallelepiped(
    origin: [Rational; 3],
    edges: [[Rational; 3]; 3],
) -> Result<Solid, PrimitiveError> {
    let c = |m: usize| {
        let mut p = origin.clone();
        for (k, e) in edges.iter().enumerate() {
            if cube::corner(m)[k] == 1 {
                for i in 0..3 {
                    p[i] += &e[i];
                }
            }
        }
        Point::from_rationals(&p)
    };
    let points = (0..8).map(c).collect();
    let faces = cube::FACES.iter().map(|f| f.to_vec()).collect();
    from_soup(points, faces).map_err(|e| match e {
        PrimitiveError::Solid(SolidError::ZeroVolume { .. }) => {
            PrimitiveError::Parameter("the edge vectors are coplanar".into())
        }
        e => e,
    })
}

/// The regular tetrahedron with vertices `(±s, ±s, ±s)` (an even number of minus signs).
pub fn tetrahedron(s: Rational) -> Result<Solid, PrimitiveError> {
    positive("size", &s)?;
    let m = -s.clone();
    let points = vec![
        r3(&s, &s, &s),
        r3(&s, &m, &m),
        r3(&m, &s, &m),
        r3(&m, &m, &s),
    ];
    from_soup(
        points,
        vec![vec![0, 1, 2], vec![0, 3, 1], vec![0, 2, 3], vec![1, 3, 2]],
    )
}

/// The points of an exactly cyclic, nearly regular `n`-gon of radius `r` in the plane `z`.
pub fn regular_polygon(n: usize, r: &Rational, z: &Rational) -> Vec<Point> {
    let den = Int::from(1i64 << 20);
    (0..n)
        .map(|k| {
            let theta = std::f64::consts::TAU * k as f64 / n as f64;
            // reduce to (-π/2, π/2] for a bounded tan(θ/2); the other half is the antipode
            let (t_angle, flip) = if theta > std::f64::consts::FRAC_PI_2
                && theta <= 3.0 * std::f64::consts::FRAC_PI_2
            {
                (theta - std::f64::consts::PI, true)
            } else if theta > 3.0 * std::f64::consts::FRAC_PI_2 {
                (theta - std::f64::consts::TAU, false)
            } else {
                (theta, false)
            };
            let t = Rational::from_parts_signed(
                Int::from(((t_angle / 2.0).tan() * (1u64 << 20) as f64).round() as i64),
                den.clone(),
            );
            let one = Rational::ONE;
            let t2 = &t * &t;
            let q = &one + &t2;
            let mut x = r * (&one - &t2) / &q;
            let mut y = r * Rational::from(2) * &t / &q;
            if flip {
                x = -x;
                y = -y;
            }
            r3(&x, &y, z)
        })
        .collect()
}

fn check_sides(n: usize) -> Result<(), PrimitiveError> {
    if n < 3 {
        return Err(PrimitiveError::Parameter(
            "a polygon needs at least 3 sides".into(),
        ));
    }
    Ok(())
}

/// The frustum of an `n`-sided pyramid: bottom radius `r1` at z = 0, top radius `r2` at z = h.
pub fn frustum(n: usize, r1: Rational, r2: Rational, h: Rational) -> Result<Solid, PrimitiveError> {
    check_sides(n)?;
    positive("bottom radius", &r1)?;
    positive("top radius", &r2)?;
    positive("height", &h)?;
    let bottom = regular_polygon(n, &r1, &Rational::ZERO);
    let s = &r2 / &r1;
    let top: Vec<Point> = bottom
        .iter()
        .map(|p| {
            let c = p.coords();
            r3(&(&c[0] * &s), &(&c[1] * &s), &h)
        })
        .collect();
    let mut points = bottom;
    points.extend(top);
    let mut faces = vec![(0..n).rev().collect::<Vec<_>>(), (n..2 * n).collect()];
    for k in 0..n {
        let k1 = (k + 1) % n;
        faces.push(vec![k, k1, n + k1, n + k]);
    }
    from_soup(points, faces)
}

/// The `n`-sided prism of radius `r` and height `h` (the thesis' cylinder).
pub fn prism(n: usize, r: Rational, h: Rational) -> Result<Solid, PrimitiveError> {
    frustum(n, r.clone(), r, h)
}

/// The `n`-sided pyramid of base radius `r` and height `h` (the thesis' cone).
pub fn pyramid(n: usize, r: Rational, h: Rational) -> Result<Solid, PrimitiveError> {
    check_sides(n)?;
    positive("radius", &r)?;
    positive("height", &h)?;
    let mut points = regular_polygon(n, &r, &Rational::ZERO);
    points.push(r3(&Rational::ZERO, &Rational::ZERO, &h));
    let mut faces = vec![(0..n).rev().collect::<Vec<_>>()];
    for k in 0..n {
        faces.push(vec![k, (k + 1) % n, n]);
    }
    from_soup(points, faces)
}

/// The union of the unit cubes `[x, x + 1] × [y, y + 1] × [z, z + 1]` for the integer corners in `cells`: an
/// orthogonal solid, with faces that have holes, pairs of faces sharing several edges and tunnels as the cells
/// make them. Cells that meet only along an edge or at a corner do not make a valid solid and give the kernel's
/// error (the union is built without the builder's repair, which would split it there).
///
/// # Errors
/// [`PrimitiveError::Parameter`] for no cells; [`PrimitiveError::Solid`] when the union is not a valid solid.
pub fn union_of_unit_cubes(cells: &[[i64; 3]]) -> Result<Solid, PrimitiveError> {
    if cells.is_empty() {
        return Err(PrimitiveError::Parameter("no cells".into()));
    }
    let set: std::collections::HashSet<[i64; 3]> = cells.iter().copied().collect();
    let mut index: std::collections::HashMap<[i64; 3], usize> = std::collections::HashMap::new();
    let mut points = Vec::new();
    let mut faces = Vec::new();
    let mut sorted: Vec<[i64; 3]> = set.iter().copied().collect();
    sorted.sort_unstable();
    for c in sorted {
        for (f, face) in cube::FACES.iter().enumerate() {
            // face f lies at the far or near end of axis 2 - f / 2
            let axis = 2 - f / 2;
            let mut across = c;
            across[axis] += if f % 2 == 1 { 1 } else { -1 };
            if set.contains(&across) {
                continue;
            }
            let quad = face
                .iter()
                .map(|&k| {
                    let b = cube::corner(k);
                    let p = [0, 1, 2].map(|i| c[i] + i64::from(b[i]));
                    *index.entry(p).or_insert_with(|| {
                        points.push(Point::from_ints(p[0], p[1], p[2]));
                        points.len() - 1
                    })
                })
                .collect();
            faces.push(quad);
        }
    }
    let strict = BuildOptions {
        repair: false,
        ..BuildOptions::default()
    };
    Ok(build_solid(&Soup::new(points, faces), &strict)?.0)
}

/// The [`octahedral_sphere`] of frequency `n` read as a file would be
/// (its decimals exactly) and built into a solid.
pub fn octahedral_sphere_solid(n: usize) -> Solid {
    let (positions, faces) = octahedral_sphere(n);
    let lines = vec![0; faces.len()];
    let (soup, _) = Soup::from_f64(&positions, faces, lines, &[], false, None)
        .expect("6-decimal coordinates are exact");
    build_solid(&soup, &BuildOptions::default())
        .expect("the octahedral sphere is a closed surface")
        .0
}

/// The octahedral sphere of frequency `n`: the points `(i, j, k)/|(i, j, k)|`
/// for integers with `|i| + |j| + |k| = n`, rounded to 6 decimals, and the
/// `8 n²` triangles of the octahedron's subdivided faces, oriented outward:
/// `4 n² + 2` points, no two adjacent triangles coplanar (for n ≥ 2). A
/// floating-point mesh, as a file would hold it, for tests and benchmarks of
/// large closed surfaces.
pub fn octahedral_sphere(n: usize) -> (Vec<[f64; 3]>, Vec<Vec<usize>>) {
    let n = n as i64;
    let mut index: std::collections::HashMap<[i64; 3], usize> = Default::default();
    let mut positions: Vec<[f64; 3]> = Vec::new();
    let mut vertex = |g: [i64; 3]| -> usize {
        *index.entry(g).or_insert_with(|| {
            let p = g.map(|c| c as f64);
            let r = (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt();
            positions.push(p.map(|c| (c / r * 1e6).round() / 1e6));
            positions.len() - 1
        })
    };
    let mut faces = Vec::with_capacity(8 * (n * n) as usize);
    for signs in 0..8 {
        let s = [0, 1, 2].map(|b| if signs >> b & 1 == 1 { -1 } else { 1 });
        let at = |a: i64, b: i64| [s[0] * a, s[1] * b, s[2] * (n - a - b)];
        // outward when the octant's sign product is positive, reversed otherwise
        let flip = s[0] * s[1] * s[2] < 0;
        let mut push = |t: [[i64; 3]; 3], vertex: &mut dyn FnMut([i64; 3]) -> usize| {
            let mut f = vec![vertex(t[0]), vertex(t[1]), vertex(t[2])];
            if flip {
                f.swap(1, 2);
            }
            faces.push(f);
        };
        for a in 0..n {
            for b in 0..n - a {
                // (a, b), (a+1, b), (a, b+1) is counter-clockwise seen from outside in the + octant
                push([at(a, b), at(a + 1, b), at(a, b + 1)], &mut vertex);
                if a + b + 2 <= n {
                    push([at(a + 1, b), at(a + 1, b + 1), at(a, b + 1)], &mut vertex);
                }
            }
        }
    }
    (positions, faces)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::measure::volume;

    fn q(n: i64) -> Rational {
        Rational::from(n)
    }

    #[test]
    fn primitive_counts_and_volumes() {
        let b = cuboid([q(0), q(0), q(0)], [q(2), q(3), q(4)]).unwrap();
        assert_eq!(
            (b.vertices().len(), b.edges().len(), b.faces().len()),
            (8, 12, 6)
        );
        assert_eq!(volume(&b), q(24));
        let t = tetrahedron(q(1)).unwrap();
        assert_eq!(volume(&t), Rational::from_parts(Int::from(8), 3u8.into()));
        let p = prism(7, q(5), q(2)).unwrap();
        assert_eq!((p.vertices().len(), p.faces().len()), (14, 9));
        let c = pyramid(5, q(3), q(4)).unwrap();
        assert_eq!((c.vertices().len(), c.faces().len()), (6, 6));
        let f = frustum(6, q(4), q(2), q(3)).unwrap();
        assert_eq!(
            (f.vertices().len(), f.edges().len(), f.faces().len()),
            (12, 18, 8)
        );
        for s in [&b, &t, &p, &c, &f] {
            s.check_geometry().unwrap();
            assert!(s.euler_holds());
        }
        assert!(prism(2, q(1), q(1)).is_err());
        assert!(cuboid([q(0), q(0), q(0)], [q(0), q(1), q(1)]).is_err());
    }

    #[test]
    fn polygon_points_lie_on_the_circle() {
        for p in regular_polygon(11, &q(3), &q(0)) {
            let c = p.coords();
            assert_eq!(&c[0] * &c[0] + &c[1] * &c[1], q(9));
        }
    }
}
