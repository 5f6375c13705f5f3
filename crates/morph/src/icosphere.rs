//! Geodesic spheres (subdivided icosahedra) for tests and benchmarks; only
//! with the cargo feature `fixtures`.

/// A geodesic sphere of radius `radius`: every face of a regular icosahedron
/// is cut into `frequency²` triangles and the points are pushed onto the
/// sphere (`steinitz_realize::generators::icosphere`, scaled). It has
/// `10 f² + 2` vertices and `20 f²` triangles, counter-clockwise seen from
/// outside. Coordinates are rounded to `f64`; the solid is convex up to that
/// rounding and every triangle faces away from the centre.
pub fn icosphere(frequency: usize, radius: f64) -> (Vec<[f64; 3]>, Vec<[usize; 3]>) {
    let g = steinitz_realize::generators::icosphere(frequency);
    let positions = g.positions.iter().map(|p| p.map(|c| c * radius)).collect();
    (positions, g.triangles)
}
