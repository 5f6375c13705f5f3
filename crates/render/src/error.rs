//! The one error type of this crate: what is wrong with the input, naming the offending item.

/// Why a picture could not be drawn. Every variant names the face, loop, vertex, edge or point at fault.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// The mesh has no faces (or no vertices), so there is nothing to draw.
    #[error("the mesh has nothing to draw: {faces} faces, {vertices} vertices")]
    EmptyMesh {
        /// Number of faces in the mesh.
        faces: usize,
        /// Number of vertices in the mesh.
        vertices: usize,
    },
    /// A vertex position has a NaN or infinite coordinate.
    #[error("vertex {vertex} has a non-finite coordinate {coords:?}")]
    BadVertex {
        /// Index of the vertex in `positions`.
        vertex: usize,
        /// Its coordinates as given.
        coords: [f64; 3],
    },
    /// A face has no loops at all.
    #[error("face {face} has no loops (it needs an outer loop)")]
    FaceWithoutLoops {
        /// Index of the face.
        face: usize,
    },
    /// A loop of a face has fewer than three vertices.
    #[error("face {face}, loop {loop_index} has {len} vertices; a loop needs at least 3")]
    ShortLoop {
        /// Index of the face.
        face: usize,
        /// Index of the loop inside the face (0 = outer).
        loop_index: usize,
        /// Number of vertices in the loop.
        len: usize,
    },
    /// A loop of a face refers to a vertex that does not exist.
    #[error("face {face}, loop {loop_index}: vertex index {index} is out of range (the mesh has {count} vertices)")]
    FaceIndexOutOfRange {
        /// Index of the face.
        face: usize,
        /// Index of the loop inside the face.
        loop_index: usize,
        /// The bad vertex index.
        index: usize,
        /// Number of vertices in the mesh.
        count: usize,
    },
    /// The normal of a face has a NaN or infinite component.
    #[error("face {face} has a non-finite normal {normal:?}")]
    BadNormal {
        /// Index of the face.
        face: usize,
        /// The normal as given.
        normal: [f64; 3],
    },
    /// The face has a zero normal and its outer loop has no area, so its plane is unknown.
    #[error("face {face} is degenerate: zero normal and its outer loop encloses no area")]
    DegenerateFace {
        /// Index of the face.
        face: usize,
    },
    /// An edge refers to a vertex that does not exist.
    #[error("edge {edge}: vertex index {index} is out of range (the mesh has {count} vertices)")]
    EdgeIndexOutOfRange {
        /// Index of the edge in `edges`.
        edge: usize,
        /// The bad vertex index.
        index: usize,
        /// Number of vertices in the mesh.
        count: usize,
    },
    /// The requested picture size is unusable.
    #[error(
        "picture size {width}x{height} is not usable: each side must be between 16 and 8192 pixels"
    )]
    BadSize {
        /// Requested width in pixels.
        width: u32,
        /// Requested height in pixels.
        height: u32,
    },
    /// The view angles are NaN or infinite.
    #[error("view angles must be finite, got azimuth {azimuth_deg} and elevation {elevation_deg} degrees")]
    BadAngles {
        /// Azimuth in degrees as given.
        azimuth_deg: f64,
        /// Elevation in degrees as given.
        elevation_deg: f64,
    },
    /// The dual image has no points.
    #[error("the dual image has no points")]
    EmptyDual,
    /// A dual point has a NaN or infinite coordinate.
    #[error("dual point {point} has a non-finite coordinate {coords:?}")]
    BadDualPoint {
        /// Index of the point.
        point: usize,
        /// Its coordinates as given.
        coords: [f64; 3],
    },
    /// A dual arc refers to a point that does not exist.
    #[error(
        "dual arc {arc}: point index {index} is out of range (the dual image has {count} points)"
    )]
    DualArcOutOfRange {
        /// Index of the arc.
        arc: usize,
        /// The bad point index.
        index: usize,
        /// Number of points.
        count: usize,
    },
    /// The dual image has labels, but not one per point.
    #[error(
        "the dual image has {labels} labels for {points} points (give one per point, or none)"
    )]
    DualLabelCount {
        /// Number of labels.
        labels: usize,
        /// Number of points.
        points: usize,
    },
    /// The graph picture has no nodes.
    #[error("the graph has no nodes to draw")]
    EmptyGraph,
    /// A node position has a NaN or infinite coordinate.
    #[error("node {node} has a non-finite position {coords:?}")]
    BadNode {
        /// Index of the node.
        node: usize,
        /// Its position as given.
        coords: [f64; 2],
    },
    /// A graph arc refers to a node that does not exist.
    #[error("arc {arc}: node index {index} is out of range (the graph has {count} nodes)")]
    ArcIndexOutOfRange {
        /// Index of the arc.
        arc: usize,
        /// The bad node index.
        index: usize,
        /// Number of nodes.
        count: usize,
    },
    /// The graph picture has labels, but not one per node.
    #[error("the graph has {labels} labels for {nodes} nodes (give one per node, or none)")]
    NodeLabelCount {
        /// Number of labels.
        labels: usize,
        /// Number of nodes.
        nodes: usize,
    },
    /// Encoding the PNG failed (should not happen for valid sizes).
    #[error("PNG encoding failed: {0}")]
    Encode(#[source] png::EncodingError),
}
