//! Exact motions of solids: rational rotations, translations, scalings.
//!
//! A rotation is exact when its matrix is rational. Rotations by other
//! angles are replaced by the nearest rational rotation (Euler–Rodrigues
//! with a rational quaternion whose components are rounded to `2^-16`), so
//! the result stays exact; the angle actually used is reported.

use crate::build::polygon_plane;
use crate::error::SolidError;
use crate::solid::{Face, Solid};
use steinitz_exact::{Int, Point, Rational};

/// An affine map `x ↦ m·x + t` with rational entries.
#[derive(Clone, Debug, PartialEq)]
pub struct Motion {
    /// The linear part, row major.
    pub matrix: [[Rational; 3]; 3],
    /// The translation.
    pub translation: [Rational; 3],
}

impl Motion {
    /// The identity.
    pub fn identity() -> Motion {
        let o = Rational::ZERO;
        let l = Rational::ONE;
        Motion {
            matrix: [
                [l.clone(), o.clone(), o.clone()],
                [o.clone(), l.clone(), o.clone()],
                [o.clone(), o.clone(), l],
            ],
            translation: [o.clone(), o.clone(), o],
        }
    }

    /// Translation by `t`.
    pub fn translation(t: [Rational; 3]) -> Motion {
        Motion {
            translation: t,
            ..Motion::identity()
        }
    }

    /// Uniform scaling by `s` about the origin.
    pub fn scaling(s: Rational) -> Motion {
        let mut m = Motion::identity();
        for i in 0..3 {
            m.matrix[i][i] = s.clone();
        }
        m
    }

    /// The rotation given by a rational quaternion `(w, x, y, z)` (not
    /// necessarily unit: the matrix is divided by its squared norm).
    pub fn from_quaternion(q: [Rational; 4]) -> Option<Motion> {
        let [w, x, y, z] = q;
        let n = &w * &w + &x * &x + &y * &y + &z * &z;
        if n == Rational::ZERO {
            return None;
        }
        let two = Rational::from(2);
        let m = [
            [
                &w * &w + &x * &x - &y * &y - &z * &z,
                &two * (&x * &y - &w * &z),
                &two * (&x * &z + &w * &y),
            ],
            [
                &two * (&x * &y + &w * &z),
                &w * &w - &x * &x + &y * &y - &z * &z,
                &two * (&y * &z - &w * &x),
            ],
            [
                &two * (&x * &z - &w * &y),
                &two * (&y * &z + &w * &x),
                &w * &w - &x * &x - &y * &y + &z * &z,
            ],
        ];
        Some(Motion {
            matrix: m.map(|r| r.map(|e| e / &n)),
            translation: [Rational::ZERO, Rational::ZERO, Rational::ZERO],
        })
    }

    /// The exact rational rotation nearest to `angle_deg` degrees about
    /// `axis`, and the angle (in degrees) it actually turns by.
    pub fn rotation(axis: [f64; 3], angle_deg: f64) -> Option<(Motion, f64)> {
        let len = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
        if !(len.is_finite() && len > 0.0 && angle_deg.is_finite()) {
            return None;
        }
        let half = angle_deg.to_radians() / 2.0;
        let (s, c) = half.sin_cos();
        let scale = (1u64 << 16) as f64;
        let den = Int::from(1i64 << 16);
        let r = |v: f64| {
            Rational::from_parts_signed(Int::from((v * scale).round() as i64), den.clone())
        };
        let q = [
            r(c),
            r(s * axis[0] / len),
            r(s * axis[1] / len),
            r(s * axis[2] / len),
        ];
        let qf: Vec<f64> = q
            .iter()
            .map(steinitz_exact::number::rational_to_f64)
            .collect();
        let vec_len = (qf[1] * qf[1] + qf[2] * qf[2] + qf[3] * qf[3]).sqrt();
        let actual = 2.0 * vec_len.atan2(qf[0]).to_degrees();
        Motion::from_quaternion(q).map(|m| (m, actual))
    }

    /// The determinant of the linear part.
    pub fn determinant(&self) -> Rational {
        let m = &self.matrix;
        &m[0][0] * (&m[1][1] * &m[2][2] - &m[1][2] * &m[2][1])
            - &m[0][1] * (&m[1][0] * &m[2][2] - &m[1][2] * &m[2][0])
            + &m[0][2] * (&m[1][0] * &m[2][1] - &m[1][1] * &m[2][0])
    }

    /// True when the linear part is exactly orthogonal (`mᵀm = I`).
    pub fn is_orthogonal(&self) -> bool {
        let m = &self.matrix;
        (0..3).all(|i| {
            (0..3).all(|j| {
                let dot = &m[0][i] * &m[0][j] + &m[1][i] * &m[1][j] + &m[2][i] * &m[2][j];
                dot == if i == j {
                    Rational::ONE
                } else {
                    Rational::ZERO
                }
            })
        })
    }

    /// `self` after `first` (apply `first`, then `self`).
    pub fn after(&self, first: &Motion) -> Motion {
        let a = &self.matrix;
        let b = &first.matrix;
        let matrix = [0, 1, 2].map(|i| {
            [0, 1, 2].map(|j| &a[i][0] * &b[0][j] + &a[i][1] * &b[1][j] + &a[i][2] * &b[2][j])
        });
        let t = &first.translation;
        let translation = [0, 1, 2]
            .map(|i| &a[i][0] * &t[0] + &a[i][1] * &t[1] + &a[i][2] * &t[2] + &self.translation[i]);
        Motion {
            matrix,
            translation,
        }
    }

    /// The image of a point.
    pub fn apply(&self, p: &Point) -> Point {
        p.transformed(&self.matrix, &self.translation)
    }

    /// The image of a solid (faces keep their order; loops are reversed by
    /// mirror images so that they stay counter-clockwise seen from outside).
    pub fn apply_to_solid(&self, solid: &Solid) -> Result<Solid, SolidError> {
        let det = self.determinant();
        if det == Rational::ZERO {
            return Err(SolidError::Invalid("the map is singular".into()));
        }
        let mirror = det < Rational::ZERO;
        let vertices: Vec<Point> = solid.vertices().iter().map(|p| self.apply(p)).collect();
        let faces = solid
            .faces()
            .iter()
            .enumerate()
            .map(|(f, face)| {
                let loops: Vec<Vec<usize>> = face
                    .loops
                    .iter()
                    .map(|l| {
                        let mut l = l.clone();
                        if mirror {
                            l.reverse();
                        }
                        l
                    })
                    .collect();
                let plane =
                    polygon_plane(&vertices, &loops[0]).ok_or(SolidError::ZeroAreaFace {
                        face: f,
                        line: 0,
                        reason: "collapsed by the map".into(),
                    })?;
                Ok(Face { plane, loops })
            })
            .collect::<Result<Vec<_>, SolidError>>()?;
        Solid::from_faces(vertices, faces)
    }
}
