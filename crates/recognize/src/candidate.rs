//! A (model, pose) of the index as the tactile crate sees it, and where a placement puts the model.

use steinitz_pose::{Model, Pose};
use steinitz_tactile::{Contact, Placement};

/// Standard gravity, m/s².
pub const GRAVITY: f64 = 9.806_65;

/// The weight of a model, N: its mass (g) · [`GRAVITY`] / 1000.
pub fn weight_n(model: &Model) -> f64 {
    steinitz_exact::number::rational_to_f64(&model.mass) * GRAVITY / 1000.0
}

/// The tactile candidate of a pose: its footprint as a [`Contact`] in the rest frame (the centroid projects to
/// the origin, which is therefore the centre of pressure), pressing with the model's weight.
pub fn tactile_candidate(model: &Model, pose: &Pose) -> Contact {
    let f = &pose.footprint;
    Contact {
        polygons: f
            .polygons
            .iter()
            .map(|p| p.loops.iter().map(|l| l.points.clone()).collect())
            .collect(),
        segments: f.segments.iter().map(|s| s.ends).collect(),
        points: f.points.clone(),
        weight_n: weight_n(model),
        centre_of_pressure: [0.0, 0.0],
    }
}

/// A rigid motion `x_pad = rotation · x_model + translation` (floats, mm), rotation row major.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct PadMotion {
    /// The rotation, row major.
    pub rotation: [[f64; 3]; 3],
    /// The translation, mm.
    pub translation: [f64; 3],
}

impl PadMotion {
    /// The image of a model point.
    pub fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let r = &self.rotation;
        let t = self.translation;
        [
            r[0][0] * p[0] + r[0][1] * p[1] + r[0][2] * p[2] + t[0],
            r[1][0] * p[0] + r[1][1] * p[1] + r[1][2] * p[2] + t[1],
            r[2][0] * p[0] + r[2][1] * p[1] + r[2][2] * p[2] + t[2],
        ]
    }
}

/// Where a pose placed at `placement` puts the model: `x_pad = Rz(θ)·(R_rest·x_model + t_rest) + (x, y, 0)`.
pub fn placed_motion(pose: &Pose, placement: Placement) -> PadMotion {
    let (s, c) = placement.theta_rad.sin_cos();
    let rz = [[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]];
    let r = &pose.rest.rotation;
    let t = pose.rest.translation;
    let mut rotation = [[0.0; 3]; 3];
    let mut translation = [placement.x_mm, placement.y_mm, 0.0];
    for i in 0..3 {
        for j in 0..3 {
            rotation[i][j] = (0..3).map(|k| rz[i][k] * r[k][j]).sum();
        }
        translation[i] += (0..3).map(|k| rz[i][k] * t[k]).sum::<f64>();
    }
    PadMotion {
        rotation,
        translation,
    }
}
