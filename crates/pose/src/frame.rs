//! The rest frame of a pose: the hull face on `z = 0`, the solid above it,
//! the centroid's projection at the origin.

use serde::{Deserialize, Serialize};
use steinitz_base::vec3;
use steinitz_exact::Plane;

/// A rigid motion `x ↦ R x + t` (floats) taking model coordinates to the
/// rest frame of a pose.
///
/// `R`'s third row is the face's inward unit normal (up), its first row the
/// coordinate axis least aligned with the normal projected into the face
/// plane (the first such axis on ties), its second row the third × the first,
/// so `det R = 1`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct RestFrame {
    /// The rotation `R`, row major.
    pub rotation: [[f64; 3]; 3],
    /// The translation `t = −R P`, `P` the centroid's projection.
    pub translation: [f64; 3],
}

impl RestFrame {
    /// The rest frame for resting on `plane` (outward normal pointing down
    /// after the motion) with the centroid's projection `projection`.
    pub fn new(plane: &Plane, projection: [f64; 3]) -> RestFrame {
        let n = plane.unit_normal();
        let up = vec3::scale(n, -1.0);
        let mut k = 0;
        for i in 1..3 {
            if n[i].abs() < n[k].abs() {
                k = i;
            }
        }
        let mut e = [0.0; 3];
        e[k] = 1.0;
        let x = vec3::unit(vec3::sub(e, vec3::scale(n, n[k])));
        let y = vec3::cross(up, x);
        let rotation = [x, y, up];
        let rp = mat_vec(&rotation, projection);
        RestFrame {
            rotation,
            translation: vec3::scale(rp, -1.0),
        }
    }

    /// The image of a model point given as floats.
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        vec3::add(mat_vec(&self.rotation, p), self.translation)
    }
}

fn mat_vec(m: &[[f64; 3]; 3], v: [f64; 3]) -> [f64; 3] {
    [vec3::dot(m[0], v), vec3::dot(m[1], v), vec3::dot(m[2], v)]
}
