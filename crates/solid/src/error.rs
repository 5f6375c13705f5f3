//! Why a polygon soup is not a valid solid.

/// A reason a soup or a face list is not a closed oriented 2-manifold with
/// planar faces. Every variant names the offending element; `line` is the
/// 1-based source line of a face when the soup came from a text file (0 if
/// unknown, and then not shown).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolidError {
    /// The soup has no faces.
    #[error("the input has no faces")]
    Empty,
    /// A face names a vertex that does not exist.
    #[error("face {face}{} uses vertex {vertex}, but there are only {count} vertices", on_line(*.line))]
    VertexOutOfRange {
        /// Face index in the input.
        face: usize,
        /// Source line.
        line: usize,
        /// The index named.
        vertex: usize,
        /// Number of vertices.
        count: usize,
    },
    /// A face has fewer than three distinct vertices or all its vertices on one line.
    #[error("face {face}{} has zero area: {reason}", on_line(*.line))]
    ZeroAreaFace {
        /// Face index in the input.
        face: usize,
        /// Source line.
        line: usize,
        /// What is degenerate.
        reason: String,
    },
    /// A face's vertices do not lie in one plane and could not be made to.
    #[error("face {face}{} is not planar: vertex {vertex} is off the plane of its first corners", on_line(*.line))]
    NonPlanarFace {
        /// Face index.
        face: usize,
        /// Source line.
        line: usize,
        /// The vertex off the plane.
        vertex: usize,
    },
    /// An edge is used by only one face: the surface is open there.
    #[error(
        "open surface: edge {a}-{b} of face {face}{} has no face on its other side",
        on_line(*.line)
    )]
    OpenEdge {
        /// Edge start vertex.
        a: usize,
        /// Edge end vertex.
        b: usize,
        /// The one face using it.
        face: usize,
        /// Its source line.
        line: usize,
    },
    /// An edge is used by more than two faces, or twice in the same direction.
    #[error("non-manifold edge {a}-{b}: used by faces {faces:?}")]
    NonManifoldEdge {
        /// One end.
        a: usize,
        /// Other end.
        b: usize,
        /// The faces using it (input indices).
        faces: Vec<usize>,
    },
    /// The faces around a vertex form more than one circuit.
    #[error("non-manifold vertex {vertex}: its faces form {fans} separate fans")]
    NonManifoldVertex {
        /// The vertex.
        vertex: usize,
        /// Number of separate circuits of faces.
        fans: usize,
    },
    /// The faces cannot be oriented consistently (a one-sided surface).
    #[error("the surface is not orientable: face {face}{} cannot be oriented consistently with its neighbours", on_line(*.line))]
    NotOrientable {
        /// A face where orientation fails.
        face: usize,
        /// Its line.
        line: usize,
    },
    /// An input polygon passes through one vertex twice (after equal points
    /// are welded) as polygons side by side: two polygons touching at a
    /// point given as one.
    #[error("face {face}{} touches itself at vertex {vertex}: its boundary passes through it twice", on_line(*.line))]
    SelfTouchingFace {
        /// Face index.
        face: usize,
        /// Its source line.
        line: usize,
        /// The vertex visited twice.
        vertex: usize,
    },
    /// A face's loops do not form one outer boundary with holes inside.
    #[error("face {face} has a boundary that is not one outer loop with holes: {reason}")]
    BadFaceBoundary {
        /// Face index in the built solid.
        face: usize,
        /// Details.
        reason: String,
    },
    /// A shell whose Euler characteristic does not give a whole genus.
    #[error("shell {shell}: v - e + f - r = {chi} gives no whole genus")]
    BadEuler {
        /// Shell index.
        shell: usize,
        /// The Euler characteristic found.
        chi: i64,
    },
    /// A coordinate is NaN or infinite.
    #[error("vertex {vertex}{} has a coordinate that is not a finite number", on_line(*.line))]
    NotFinite {
        /// The vertex.
        vertex: usize,
        /// Its source line.
        line: usize,
    },
    /// A shell encloses no volume or is turned inside out in a way that cannot be fixed.
    #[error("shell {shell} has zero volume")]
    ZeroVolume {
        /// Shell index.
        shell: usize,
    },
    /// A face loop uses an edge in both directions or is otherwise inconsistent.
    #[error("invalid face list: {0}")]
    Invalid(String),
    /// Two faces have a common point on no edge or vertex they share: the
    /// surface intersects itself, or two shells touch or cross.
    #[error("{}", crate::embedded::describe(.faces, .input, .lines, .shells, .at))]
    NotEmbedded {
        /// The two faces: input faces when `input`, else faces of the built solid.
        faces: [usize; 2],
        /// Whether `faces` number the input's faces (each of the two faces
        /// of the solid came from one input face).
        input: bool,
        /// Their source lines (0 when unknown).
        lines: [usize; 2],
        /// The shells of the solid the two faces belong to.
        shells: [usize; 2],
        /// An exact common point, as `(x, y, z)`.
        at: String,
    },
}

/// ` (line N)` for a known source line, nothing for 0 (binary files, exact
/// forms).
fn on_line(line: usize) -> String {
    if line > 0 {
        format!(" (line {line})")
    } else {
        String::new()
    }
}
