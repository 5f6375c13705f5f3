//! Exact motions of solids: rational rotations, translations, scalings.
//!
//! A motion is a [`steinitz_exact::AffineMap`] (the exact crate composes,
//! inverts and applies them, and makes rotations from rational quaternions);
//! this module moves whole solids with them. A rotation is exact when its
//! matrix is rational. Rotations by other angles are replaced by the nearest
//! rational rotation ([`AffineMap::rotation`]: a rational quaternion whose
//! components are rounded to `2^-16`), so the result stays exact; the angle
//! actually used is reported.

use crate::build::polygon_plane;
use crate::error::SolidError;
use crate::solid::{Face, Solid};
use steinitz_exact::{AffineMap, Point, Rational};

/// An exact affine map `x ↦ m·x + t` with rational entries, as applied to solids.
pub type Motion = AffineMap;

/// Moving a solid by an exact map.
pub trait ApplyToSolid {
    /// The image of a solid (faces keep their order; loops are reversed by
    /// mirror images so that they stay counter-clockwise seen from outside).
    fn apply_to_solid(&self, solid: &Solid) -> Result<Solid, SolidError>;
}

impl ApplyToSolid for AffineMap {
    fn apply_to_solid(&self, solid: &Solid) -> Result<Solid, SolidError> {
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
