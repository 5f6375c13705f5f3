//! Errors of the realization crate.

use thiserror::Error;

/// Why a realization could not be produced.
#[derive(Debug, Error)]
pub enum RealizeError {
    /// The input is not a closed, connected, oriented 2-manifold of genus 0
    /// built from simple faces, or not a usable request; the problem names
    /// the face, vertex or option at fault.
    #[error("invalid input: {0}")]
    InvalidInput(#[from] InputProblem),
    /// The input surface has genus > 0 (a sphere is required).
    #[error("the surface has genus {genus} (Euler characteristic {euler}); only genus-0 surfaces can be realized as convex polyhedra")]
    Genus {
        /// Genus computed from the Euler characteristic.
        genus: i64,
        /// V − E + F.
        euler: i64,
    },
    /// The input is not a 2-manifold (an edge with ≠ 2 faces, a pinched vertex, …).
    #[error("non-manifold input: {0}")]
    NonManifold(#[from] ManifoldProblem),
    /// The input has several connected components.
    #[error("the surface has {0} connected shells; one is required")]
    Shells(usize),
    /// The graph is not polyhedral (planar and 3-connected): Steinitz'
    /// criterion with the first reason that fails.
    #[error("graph is not polyhedral: {0}")]
    NotPolyhedral(#[from] steinitz_graph::NotPolyhedral),
    /// The graph of a mesh's polygon faces is not polyhedral (Tutte lifting
    /// realizes the faces as they are, so their graph must be polyhedral).
    #[error("graph is not polyhedral: {name}: the graph of the file's faces: {source}")]
    FaceGraphNotPolyhedral {
        /// The mesh (its file name).
        name: String,
        /// The first reason Steinitz' criterion fails.
        #[source]
        source: steinitz_graph::NotPolyhedral,
    },
    /// The chosen method does not apply to this input.
    #[error("method {method} does not apply: {reason}")]
    MethodNotApplicable {
        /// The method.
        method: crate::Method,
        /// Why it does not apply.
        reason: NotApplicable,
    },
    /// The construction could not go on (a vertex not placed within its
    /// retry budget, a degenerate or singular intermediate result).
    #[error("construction failed: {0}")]
    Construction(#[from] ConstructionFailure),
    /// The construction finished but the exact certificate rejected it; the
    /// uncertified result is kept (for an explicit `--allow-uncertified`).
    #[error("the result failed its exact certificate: {details}")]
    Uncertified {
        /// The certificate's findings.
        details: String,
        /// The uncertified realization.
        realization: Box<crate::Realization>,
    },
    /// An error about the surface of a mesh or graph file (the inner error keeps its kind).
    #[error("{path}: {source}")]
    InFile {
        /// The file (for graph files with the line of the graph, `file:line`).
        path: String,
        /// What is wrong with its surface.
        #[source]
        source: Box<RealizeError>,
    },
    /// A face of a realization has three collinear first corners, so it
    /// gives no plane ([`crate::Realization::to_solid`]).
    #[error("face {0} of the realization is degenerate")]
    DegenerateFace(usize),
    /// The realization does not form a valid exact solid
    /// ([`crate::Realization::to_solid`]).
    #[error(transparent)]
    Solid(#[from] steinitz_solid::SolidError),
}

/// What makes an input or a request unusable, naming the item at fault.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum InputProblem {
    /// Fewer than 4 vertices.
    #[error("{0} vertices; a polyhedron needs at least 4")]
    TooFewVertices(usize),
    /// A triangle names a vertex beyond the vertex count.
    #[error("triangle {triangle} names vertex {vertex}, but there are {count} vertices")]
    VertexOutOfRange {
        /// The triangle's index.
        triangle: usize,
        /// The vertex it names.
        vertex: usize,
        /// How many vertices there are.
        count: usize,
    },
    /// A triangle has a vertex twice.
    #[error("triangle {triangle} {corners:?} repeats a vertex")]
    RepeatedVertex {
        /// The triangle's index.
        triangle: usize,
        /// Its corners.
        corners: [usize; 3],
    },
    /// A vertex is used by no face.
    #[error("vertex {0} is not used by any face")]
    UnusedVertex(usize),
    /// A face has fewer than 3 vertices.
    #[error("face {face} has {len} vertices")]
    ShortFace {
        /// The face's index.
        face: usize,
        /// Its number of vertices.
        len: usize,
    },
    /// A polygon has no corner whose fan diagonals are not edges already.
    #[error("face {0} cannot be fan-triangulated without repeating an existing edge")]
    NoFan(usize),
    /// A vertex lies on no face.
    #[error("vertex {0} is on no face")]
    VertexOnNoFace(usize),
    /// The faces do not form one connected surface.
    #[error("the faces are not connected")]
    FacesNotConnected,
    /// The embedding given with a graph is not a planar embedding of it.
    #[error("the embedding is not a planar embedding of the graph")]
    NotAnEmbeddingOfTheGraph,
    /// A method name that is not known.
    #[error("unknown method '{0}' (expected shapiro-tal or tutte-lift)")]
    UnknownMethod(String),
}

/// Why the input is not a 2-manifold, naming the edge or vertex.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum ManifoldProblem {
    /// A directed edge is used by two faces.
    #[error("edge {a}-{b} is used twice in the same direction (triangle {triangle}): more than two faces at the edge or inconsistent orientation")]
    EdgeUsedTwice {
        /// Its tail.
        a: usize,
        /// Its head.
        b: usize,
        /// The triangle that uses it the second time.
        triangle: usize,
    },
    /// An edge is used by one face only.
    #[error(
        "edge {a}-{b} has only one face (the surface has a boundary or is inconsistently oriented)"
    )]
    BoundaryEdge {
        /// One end.
        a: usize,
        /// The other end.
        b: usize,
    },
    /// The faces around a vertex form more than one fan.
    #[error("vertex {0} is pinched: its faces form more than one fan")]
    PinchedVertex(usize),
}

/// Why a method does not apply to an input.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum NotApplicable {
    /// Shapiro–Tal needs every face to be a triangle.
    #[error("the embedding has a face with {0} sides; Shapiro–Tal needs a triangulation (use tutte-lift)")]
    NotATriangulation(usize),
    /// The exact dense Tutte solve has a size limit.
    #[error("{vertices} vertices; the exact dense Tutte solve is limited to {limit}")]
    TooManyVertices {
        /// The input's vertex count.
        vertices: usize,
        /// The largest vertex count accepted.
        limit: usize,
    },
}

/// Why a construction could not go on.
#[derive(Debug, Clone, PartialEq, Eq, Error)]
#[non_exhaustive]
pub enum ConstructionFailure {
    /// Shapiro–Tal found no exact position for a re-attached vertex.
    #[error("vertex {vertex} (degree {degree}) could not be placed: no exact candidate on the ray passed the test")]
    VertexNotPlaced {
        /// The vertex.
        vertex: usize,
        /// Its degree when re-attached.
        degree: usize,
    },
    /// The hole left by removing a vertex cannot be re-triangulated.
    #[error("no admissible re-triangulation of the hole of vertex {vertex} (degree {degree}); the input is not a simplicial sphere")]
    NoRetriangulation {
        /// The removed vertex.
        vertex: usize,
        /// Its degree.
        degree: usize,
    },
    /// No vertex of degree 3, 4 or 5 is left to remove.
    #[error("simplification stalled: no vertex of degree 3..5 (not a planar triangulation)")]
    SimplificationStalled,
    /// The simplification did not end in a tetrahedron.
    #[error("simplification did not end in a tetrahedron")]
    NotATetrahedron,
    /// The exact Tutte system has no unique solution.
    #[error("singular Tutte system")]
    SingularTutteSystem,
    /// A face of the realized dual is degenerate.
    #[error("dual face of vertex {0} is degenerate")]
    DegenerateDualFace(usize),
    /// The centroid of the realized dual lies on one of its face planes.
    #[error("the centroid lies on a face plane of the dual")]
    CentroidOnDualFacePlane,
}

impl RealizeError {
    /// The realization an `Uncertified` error carries (also when wrapped in
    /// `InFile`), with the certificate's findings; any other error back.
    pub fn into_uncertified(self) -> Result<(String, crate::Realization), RealizeError> {
        match self {
            RealizeError::Uncertified {
                details,
                realization,
            } => Ok((details, *realization)),
            RealizeError::InFile { path, source } => {
                source
                    .into_uncertified()
                    .map_err(|inner| RealizeError::InFile {
                        path,
                        source: Box::new(inner),
                    })
            }
            other => Err(other),
        }
    }
}
