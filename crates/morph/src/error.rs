//! Errors of the morph pipeline.

use std::path::PathBuf;

/// Why a morph could not be computed or written.
#[derive(Debug, thiserror::Error)]
pub enum MorphError {
    /// A mesh file could not be written.
    #[error(transparent)]
    Write(#[from] steinitz_io::WriteError),
    /// A picture could not be drawn.
    #[error(transparent)]
    Render(#[from] steinitz_render::RenderError),
    /// The convex realization of an input failed.
    #[error("{name}: convex realization failed: {source}")]
    Realize {
        /// Which input (file name).
        name: String,
        /// Why the realizer failed.
        #[source]
        source: Box<steinitz_realize::RealizeError>,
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
    #[error("{path}: cannot write picture: {source}")]
    Picture {
        /// The output file.
        path: PathBuf,
        /// Why.
        #[source]
        source: PictureError,
    },
    /// A frame rendered as PNG could not be decoded again for the GIF or
    /// the contact sheet.
    #[error("rendered PNG does not decode: {0}")]
    Decode(#[source] image::ImageError),
    /// A file or directory could not be created.
    #[error("{path}: {source}")]
    Io {
        /// The path.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// Fewer than two frames were asked for (the first frame is A, the last B).
    #[error("bad option: {0} frames: need at least 2")]
    TooFewFrames(usize),
}

/// Why a picture could not be written.
#[derive(Debug, thiserror::Error)]
pub enum PictureError {
    /// Encoding the PNG or GIF failed.
    #[error(transparent)]
    Encode(#[from] image::ImageError),
    /// Writing the file failed.
    #[error(transparent)]
    Io(#[from] std::io::Error),
}
