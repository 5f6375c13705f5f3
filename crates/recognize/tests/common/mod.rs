//! Indexing shared solids at a pad-friendly size, and simulating them on the pad.

#![allow(dead_code)]

use std::path::Path;
use steinitz_exact::{affine::AffineMap, Rational};
use steinitz_files::{load, LoadOptions};
use steinitz_pose::{index_solid, Model, Options};
use steinitz_recognize::tactile_candidate;
use steinitz_solid::motion::ApplyToSolid;
use steinitz_tactile::{simulate, Sensor, SimulationOptions, TactileImage};

/// The diameter (mm) small solids are scaled up to, so that their footprints cover many taxels.
pub const DIAMETER_MM: f64 = 40.0;

/// A solid file indexed at a size the 64 × 64 pad can see: scaled by the integer nearest to
/// `DIAMETER_MM / diameter` when that is at least 2, density 2 g/cm³; with the model's vertices (floats).
pub fn indexed(path: &Path) -> (Model, Vec<[f64; 3]>) {
    let solid = load(path, &LoadOptions::default())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .solid;
    let pts: Vec<[f64; 3]> = solid
        .vertices()
        .iter()
        .map(steinitz_exact::Point::to_f64)
        .collect();
    let mut diameter: f64 = 0.0;
    for a in &pts {
        for b in &pts {
            diameter = diameter.max(
                ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt(),
            );
        }
    }
    let k = (DIAMETER_MM / diameter).round();
    let solid = if k >= 2.0 {
        AffineMap::scaling(Rational::from(k as u64))
            .apply_to_solid(&solid)
            .unwrap()
    } else {
        solid
    };
    let name = path.file_stem().unwrap().to_string_lossy().to_string();
    let options = Options {
        density: Rational::from(2u8),
        ..Options::default()
    };
    let model = index_solid(&name, &path.display().to_string(), &solid, &options)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let verts = solid
        .vertices()
        .iter()
        .map(steinitz_exact::Point::to_f64)
        .collect();
    (model, verts)
}

/// The noise-free image of pose `pose` of `model` placed at `(x, y, θ)` on the large pad.
pub fn image_of(model: &Model, pose: usize, x: f64, y: f64, theta: f64) -> TactileImage {
    let c = tactile_candidate(model, &model.poses[pose]).placed(x, y, theta);
    simulate(&Sensor::LARGE_FIELD, &c, &SimulationOptions::default())
        .unwrap()
        .image
}
