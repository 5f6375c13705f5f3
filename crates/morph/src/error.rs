//! Errors of the morph pipeline.

use std::path::PathBuf;

/// Why a morph could not be computed or written.
#[derive(Debug, thiserror::Error)]
pub enum MorphError {
    /// A mesh file could not be read (the error names file, line and reason).
    #[error(transparent)]
    Read(#[from] steinitz_io::ReadError),
    /// A mesh file could not be written.
    #[error(transparent)]
    Write(#[from] steinitz_io::WriteError),
    /// A picture could not be drawn.
    #[error(transparent)]
    Render(#[from] steinitz_render::RenderError),
    /// The convex realization of an input failed.
    #[error("{name}: convex realization failed: {reason}")]
    Realize {
        /// Which input (file name).
        name: String,
        /// The realizer's message.
        reason: String,
    },
    /// The input is not a closed, consistently oriented genus-0 triangulated surface.
    #[error("{name}: {reason}")]
    BadSurface {
        /// Which input.
        name: String,
        /// What is wrong (names the face, edge or vertex).
        reason: String,
    },
    /// The convex shape given for an input does not see every face from its
    /// vertex centroid (it is not convex, or not star-shaped about the centroid).
    #[error("{name}: face {face} (vertices {vertices:?}) of the convex shape is not seen from the vertex centroid (orientation ≤ 0): not a convex realization")]
    NotStarShaped {
        /// Which input.
        name: String,
        /// The offending triangle.
        face: usize,
        /// Its vertices.
        vertices: [usize; 3],
    },
    /// Every tried rotation of B left the overlay in special position
    /// (a vertex on an edge, an edge through a vertex, coinciding vertices).
    #[error("the two convex shapes stay in special position after {tries} exact rotations")]
    Degenerate {
        /// Rotations tried.
        tries: usize,
    },
    /// An internal consistency check of the overlay failed (a bug; please report).
    #[error("overlay consistency check failed: {0}")]
    Internal(String),
    /// A picture could not be encoded or written.
    #[error("{path}: cannot write picture: {reason}")]
    Picture {
        /// The output file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// A file or directory could not be created.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// Bad options (for example fewer than two frames).
    #[error("bad option: {0}")]
    Option(String),
}
