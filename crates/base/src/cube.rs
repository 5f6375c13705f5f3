//! The combinatorial cube that primitives and tests build boxes from.
//!
//! Corner `i` (`0..8`) sits at the coordinate bits `(i & 1, i >> 1 & 1, i >> 2 & 1)`: bit `k` says whether the
//! corner is at the far end of axis `k`.

/// The six faces of the cube as corner numbers, each counter-clockwise seen from outside (when the three axes
/// form a right-handed frame): `z = 0`, `z = 1`, `y = 0`, `y = 1`, `x = 0`, `x = 1`.
pub const FACES: [[usize; 4]; 6] = [
    [0, 2, 3, 1],
    [4, 5, 7, 6],
    [0, 1, 5, 4],
    [2, 6, 7, 3],
    [0, 4, 6, 2],
    [1, 3, 7, 5],
];

/// The coordinate bits of corner `i`: `[i & 1, i >> 1 & 1, i >> 2 & 1]`.
pub fn corner(i: usize) -> [u8; 3] {
    [0, 1, 2].map(|k| u8::from(i >> k & 1 == 1))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_face_is_one_side_of_the_cube_and_every_edge_is_used_both_ways() {
        for (f, face) in FACES.iter().enumerate() {
            // the four corners share one coordinate: axis 2 - f / 2 at value f % 2
            let axis = 2 - f / 2;
            let value = (f % 2) as u8;
            assert!(face.iter().all(|&c| corner(c)[axis] == value), "face {f}");
        }
        let mut darts: Vec<(usize, usize)> = FACES
            .iter()
            .flat_map(|f| (0..4).map(move |k| (f[k], f[(k + 1) % 4])))
            .collect();
        darts.sort_unstable();
        for &(a, b) in &darts {
            assert!(
                darts.binary_search(&(b, a)).is_ok(),
                "edge {a}-{b} used once"
            );
        }
        assert_eq!(darts.len(), 24);
        assert_eq!(corner(6), [0, 1, 1]);
    }
}
