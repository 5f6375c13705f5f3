//! Rigid motions in `f64` and a solid placed on the pad by one.
//!
//! A candidate pose is a rigid motion `x_pad = R · x_model + t`; the solid
//! keeps its exact model coordinates, and the placed copy's float vertices,
//! triangles and face normals are what the renderer and the predictions use.
//! The one exact decision, which faces the camera sees, maps the camera
//! centre into model coordinates instead (see [`crate::visible`]).

use steinitz_base::vec3;
use steinitz_solid::Solid;

/// A 3-vector of `f64`.
pub type V3 = [f64; 3];
/// A 3×3 matrix of `f64`, rows first.
pub type Mat3 = [[f64; 3]; 3];

/// The identity matrix.
pub const IDENTITY: Mat3 = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// `m · v`.
pub fn mat_mul_vec(m: &Mat3, v: V3) -> V3 {
    [vec3::dot(m[0], v), vec3::dot(m[1], v), vec3::dot(m[2], v)]
}

/// `mᵀ · v`.
pub fn mat_t_mul_vec(m: &Mat3, v: V3) -> V3 {
    let mut out = [0.0; 3];
    for (i, row) in m.iter().enumerate() {
        for (o, r) in out.iter_mut().zip(row) {
            *o += r * v[i];
        }
    }
    out
}

/// `a · b`.
pub fn mat_mul(a: &Mat3, b: &Mat3) -> Mat3 {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in out.iter_mut().enumerate() {
        for (j, o) in row.iter_mut().enumerate() {
            *o = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    out
}

/// `mᵀ`.
pub fn transpose(m: &Mat3) -> Mat3 {
    let mut out = [[0.0; 3]; 3];
    for (i, row) in m.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            out[j][i] = *v;
        }
    }
    out
}

/// The rotation by `angle` radians about `axis` (right-handed; the axis
/// need not be unit, a zero axis gives the identity).
pub fn axis_angle(axis: V3, angle: f64) -> Mat3 {
    let Some(k) = vec3::normalize(axis) else {
        return IDENTITY;
    };
    let (s, c) = angle.sin_cos();
    let t = 1.0 - c;
    let [x, y, z] = k;
    [
        [c + x * x * t, x * y * t - z * s, x * z * t + y * s],
        [y * x * t + z * s, c + y * y * t, y * z * t - x * s],
        [z * x * t - y * s, z * y * t + x * s, c + z * z * t],
    ]
}

/// The rotation `exp([ω]×)` of the rotation vector `ω` (axis times angle).
pub fn rotation_vector(omega: V3) -> Mat3 {
    axis_angle(omega, vec3::norm(omega))
}

/// The angle in radians of the rotation `a · bᵀ` (how far apart two
/// rotations are).
pub fn rotation_angle_between(a: &Mat3, b: &Mat3) -> f64 {
    let m = mat_mul(a, &transpose(b));
    let trace = m[0][0] + m[1][1] + m[2][2];
    ((trace - 1.0) / 2.0).clamp(-1.0, 1.0).acos()
}

/// A rigid motion `x ↦ R · x + t` (model to pad).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigidMotion {
    /// `R`, a rotation, rows first.
    pub rotation: Mat3,
    /// `t`, millimetres.
    pub translation: V3,
}

impl Default for RigidMotion {
    fn default() -> Self {
        RigidMotion::IDENTITY
    }
}

impl RigidMotion {
    /// The identity.
    pub const IDENTITY: RigidMotion = RigidMotion {
        rotation: IDENTITY,
        translation: [0.0; 3],
    };

    /// The translation by `t`.
    pub fn translation(t: V3) -> RigidMotion {
        RigidMotion {
            rotation: IDENTITY,
            translation: t,
        }
    }

    /// The rotation by `angle` radians about the vertical axis through the
    /// model origin, then the translation by `t`: the poses of a solid
    /// resting on its model `z = 0` face.
    pub fn on_pad(angle: f64, t: V3) -> RigidMotion {
        RigidMotion {
            rotation: axis_angle([0.0, 0.0, 1.0], angle),
            translation: t,
        }
    }

    /// The image of a model point.
    pub fn apply(&self, p: V3) -> V3 {
        vec3::add(mat_mul_vec(&self.rotation, p), self.translation)
    }

    /// The model point of a pad point (the inverse motion).
    pub fn apply_inverse(&self, q: V3) -> V3 {
        mat_t_mul_vec(&self.rotation, vec3::sub(q, self.translation))
    }

    /// The image of a direction (rotation only).
    pub fn apply_direction(&self, d: V3) -> V3 {
        mat_mul_vec(&self.rotation, d)
    }

    /// `self ∘ other`: first `other`, then `self`.
    pub fn compose(&self, other: &RigidMotion) -> RigidMotion {
        RigidMotion {
            rotation: mat_mul(&self.rotation, &other.rotation),
            translation: self.apply(other.translation),
        }
    }
}

/// A solid in model coordinates placed on the pad by a rigid motion, with
/// its float geometry in the pad frame.
#[derive(Debug, Clone)]
pub struct Placed<'a> {
    /// The solid, exact, in model coordinates.
    pub solid: &'a Solid,
    /// Model to pad.
    pub motion: RigidMotion,
    /// The vertices in the pad frame (floats, indexed like the solid's).
    pub vertices: Vec<V3>,
    /// Every face as triangles (vertex indices, CCW from outside) with the
    /// face each came from.
    pub triangles: Vec<([usize; 3], usize)>,
    /// Each face's outward unit normal in the pad frame.
    pub normals: Vec<V3>,
}

impl<'a> Placed<'a> {
    /// Places `solid` by `motion`; an error when a face cannot be
    /// triangulated (which a valid solid never gives).
    pub fn new(solid: &'a Solid, motion: RigidMotion) -> Result<Placed<'a>, String> {
        let vertices = solid
            .vertices()
            .iter()
            .map(|p| motion.apply(p.to_f64()))
            .collect();
        let triangles = steinitz_solid::triangulate::triangulate(solid)?;
        let normals = solid
            .faces()
            .iter()
            .map(|f| motion.apply_direction(f.plane.unit_normal()))
            .collect();
        Ok(Placed {
            solid,
            motion,
            vertices,
            triangles,
            normals,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn motions_compose_and_invert() {
        let a = RigidMotion {
            rotation: axis_angle([1.0, 2.0, 3.0], 0.7),
            translation: [1.0, -2.0, 5.0],
        };
        let b = RigidMotion::on_pad(1.1, [10.0, 20.0, 0.0]);
        let p = [0.3, -4.0, 2.5];
        let ab = a.compose(&b);
        let direct = a.apply(b.apply(p));
        let composed = ab.apply(p);
        for i in 0..3 {
            assert!((direct[i] - composed[i]).abs() < 1e-12);
        }
        let back = a.apply_inverse(a.apply(p));
        for i in 0..3 {
            assert!((back[i] - p[i]).abs() < 1e-12);
        }
        assert!((rotation_angle_between(&a.rotation, &IDENTITY) - 0.7).abs() < 1e-12);
        let r = rotation_vector([0.0, 0.0, 0.5]);
        assert!((rotation_angle_between(&r, &IDENTITY) - 0.5).abs() < 1e-12);
    }
}
