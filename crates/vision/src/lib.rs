//! The camera over the tactile pad: its pinhole model, a renderer of solids
//! placed on the pad, the model edges it sees, line segments found in its
//! images, their interpretation planes and dual points, the score of a
//! candidate (solid, pose) against what it saw, and camera-to-pad
//! calibration. `docs/vision.md` at the workspace root has the formulas.
//!
//! - [`camera`]: the pinhole model and its JSON sidecar.
//! - [`motion`]: `f64` rigid motions and a solid placed by one.
//! - [`mod@render`]: the z-buffer renderer (PNG + sidecar).
//! - [`visible`]: predicted visible edges (exact front faces; z-buffer
//!   sampling for non-convex solids).
//! - [`lines`]: Canny edges and sub-pixel line segments.
//! - [`dual`]: interpretation planes and their dual points.
//! - [`score`]: matching predicted edges to observed segments.
//! - [`calibrate`]: refining the camera from a known solid in a known pose.

pub mod calibrate;
pub mod camera;
pub mod dual;
pub mod lines;
pub mod motion;
pub mod render;
pub mod score;
pub mod visible;

pub use camera::{Camera, CameraError};
pub use lines::{extract_segments, LineOptions, Segment};
pub use motion::{Placed, RigidMotion};
pub use render::{render, RenderOptions, Rendering};
pub use visible::{visible_edges, VisibilityOptions, VisibleEdge};
