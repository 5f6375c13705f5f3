//! The model library for recognizing resting solids: exact mass
//! properties, the stable resting poses with their probabilities, margins,
//! footprints, rest frames, vertical symmetry and 2-D duals, and the index
//! file that holds them (`docs/recognition.md` gives the model and the
//! formulas, `docs/formats.md` the file).
//!
//! Every yes/no answer is exact: which hull faces are stable, which edge an
//! unstable face tips over, which solid faces and edges lie in the resting
//! plane, which rotations map the solid onto itself, which footprint lines
//! pass through the centre of pressure. Solid angles, probabilities,
//! margins, rest frames and footprint coordinates are floats, for
//! matching and display.

pub mod footprint;
pub mod frame;
pub mod index;
pub mod mass;
pub mod rest;
mod serial;
pub mod symmetry;

pub use footprint::{Contact, Footprint, Loop, Polygon, Segment};
pub use frame::RestFrame;
pub use index::{Index, IndexError, Model, Pose, FORMAT, VERSION};
pub use mass::{mass_properties, MassProperties};
pub use rest::{rest, HullFace, Rest, Tip};

use steinitz_exact::{Point, Rational};
use steinitz_solid::hull::HullError;
use steinitz_solid::Solid;

/// The default minimum relative margin: a pose that a tilt of
/// `atan(0.1) ≈ 5.7°` tips over is flagged marginal.
pub const DEFAULT_MIN_MARGIN: f64 = 0.1;

/// The choices of an index.
#[derive(Clone, Debug, PartialEq)]
pub struct Options {
    /// Density in g/cm³ (model units are millimetres).
    pub density: Rational,
    /// Poses whose relative margin is below this are flagged `marginal`.
    pub min_margin: f64,
}

impl Default for Options {
    fn default() -> Options {
        Options {
            density: Rational::ONE,
            min_margin: DEFAULT_MIN_MARGIN,
        }
    }
}

/// Why a solid could not be indexed.
#[derive(Debug, thiserror::Error)]
pub enum PoseError {
    /// The solid encloses no volume, so it has no centre of mass.
    #[error("the solid encloses no volume, so it has no centre of mass")]
    NoVolume,
    /// Its vertices have no convex hull with volume.
    #[error("no convex hull")]
    Hull(#[source] HullError),
    /// A hull face has two equal consecutive corners (a defect of the hull).
    #[error("a face of the convex hull has two equal consecutive corners")]
    Degenerate,
    /// Rolling from a hull face did not end (a defect: the centroid's height
    /// falls at every tip).
    #[error("rolling from hull face {face} did not end")]
    Rolling {
        /// The face rolling started from.
        face: usize,
    },
}

/// Indexes one solid: its mass properties and every stable pose.
///
/// # Errors
/// [`PoseError`] when the solid has no volume or no convex hull.
pub fn index_solid(
    name: &str,
    source: &str,
    solid: &Solid,
    options: &Options,
) -> Result<Model, PoseError> {
    let mass = mass_properties(solid, &options.density).ok_or(PoseError::NoVolume)?;
    let g = Point::from_rationals(&mass.centroid);
    let rest = rest(solid, &g)?;
    let probabilities = rest.probabilities();
    let symmetry = symmetry::SymmetryIndex::new(solid);
    let mut poses = Vec::new();
    for (f, face) in rest.faces.iter().enumerate() {
        if face.tip.is_some() {
            continue;
        }
        let frame = RestFrame::new(&face.plane, face.projection);
        let footprint = footprint::footprint(solid, &face.plane, &g, &frame);
        let axis = face.plane.normal().map(Clone::clone);
        let relative_margin = face.margin / face.height;
        poses.push(Pose {
            hull_face: f,
            plane: face.plane.clone(),
            rest: frame,
            footprint,
            height: face.height,
            margin: face.margin,
            relative_margin,
            marginal: relative_margin < options.min_margin,
            probability: probabilities[f],
            symmetry: symmetry.order(solid, &g, &axis),
        });
    }
    Ok(Model {
        name: name.into(),
        source: source.into(),
        density: options.density.clone(),
        mass: mass.mass,
        volume: mass.volume,
        centroid: mass.centroid,
        inertia: mass.inertia,
        bbox_min: mass.bbox_min,
        bbox_max: mass.bbox_max,
        hull_faces: rest.faces.len(),
        poses,
    })
}
