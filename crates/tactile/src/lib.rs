//! The tactile pad: which known object lies on it and how, as far as touch can tell.
//!
//! - [`sensor`]: the pad ([`Sensor`], presets) and its imperfections ([`NoiseModel`], presets).
//! - [`contact`]: what touches ([`Contact`]: faces, edges, vertices, weight, centre of pressure) and the pressure
//!   it makes on an elastic foundation ([`PressureLaw`]).
//! - [`mod@simulate`]: the exact area-weighted pressure image of a contact and a noisy reading of it.
//! - [`files`]: tactile images as a 16-bit PNG of raw counts with a JSON sidecar, and calibration files.
//! - [`analysis`]: pressure, segmentation, force and centre of pressure, sub-taxel outline, polygon fit.
//! - [`matching`]: placing a candidate footprint on the pad to explain an observed image, with a score.
//!
//! Units: mm, N, kPa (kPa · mm² = 10⁻³ N). The pad frame is described at [`Sensor`]. Nothing here is an exact
//! geometric decision: the pad's readings are measurements, so everything is in doubles.

pub mod analysis;
pub mod contact;
pub mod files;
pub mod geometry;
pub mod image;
pub mod matching;
pub mod rng;
pub mod sensor;
pub mod simulate;

pub use analysis::{analyze, Analysis, AnalysisOptions};
pub use contact::{Contact, ContactError, Foundation, PressureLaw};
pub use files::{
    read_calibration, read_image, sidecar_path, write_calibration, write_image, FileError,
};
pub use image::{Calibration, ForcePlate, PressureMap, TactileImage};
pub use matching::{
    match_footprint, rank_candidates, FootprintMatch, MatchOptions, Placement, Ranked,
};
pub use sensor::{ForcePlateNoise, NoiseModel, Sensor};
pub use simulate::{integrate, simulate, SimulateError, Simulation, SimulationOptions};
