//! Convex realization of genus-0 polyhedra (a constructive Steinitz theorem).
//!
//! Given the combinatorics of a genus-0 polyhedron — a triangulated sphere,
//! any polyhedral (planar, 3-connected) graph with its embedding, or the
//! faces of a mesh read from a file — build a **convex** polyhedron with the
//! same vertex graph and the same vertex labels, and certify it exactly.
//!
//! * [`Method::ShapiroTal`]: the Shapiro–Tal algorithm (simplify by removing
//!   vertices of degree 3, 4, 5 down to a tetrahedron, then re-attach in
//!   reverse by beneath–beyond), in exact dyadic rational arithmetic
//!   ([`shapiro_tal`]). Triangulations only.
//! * [`Method::TutteLift`]: Tutte's barycentric embedding solved exactly and
//!   lifted by Maxwell–Cremona ([`tutte`]). Every polyhedral graph.
//!
//! Every result is checked by [`certificate::certify`] before it is
//! returned; a result that fails is returned only inside
//! [`RealizeError::Uncertified`], never as certified. A result becomes an
//! exact solid by [`Realization::to_solid`].
//!
//! The cargo feature `fixtures` (off by default; the crate's own tests,
//! examples and benchmarks turn it on) adds `generators`, the hard test
//! surfaces (tubes, nested triangles, icospheres, the dented cube), and
//! `float_baseline`, a floating-point Tutte lift for comparison.
//!
//! ```
//! use steinitz_realize::{realize_triangulation, triangulation_from_faces, Method};
//! // the octahedron's triangles, counter-clockwise seen from outside
//! let faces = [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]];
//! let faces: Vec<Vec<usize>> = faces.iter().map(|f| f.to_vec()).collect();
//! let t = triangulation_from_faces(6, &faces).unwrap();
//! let r = realize_triangulation(&t, Method::ShapiroTal).unwrap();
//! assert!(r.certificate.certified);
//! assert_eq!(r.positions.len(), 6);
//! ```

pub mod certificate;
pub mod error;
pub mod exact_ray;
#[cfg(feature = "fixtures")]
pub mod float_baseline;
#[cfg(feature = "fixtures")]
pub mod generators;
pub mod geom;
pub mod shapiro_tal;
pub mod simplify;
pub mod triangulation;
pub mod tutte;

pub use certificate::{certify, Certificate, Checked};
pub use error::{ConstructionFailure, InputProblem, ManifoldProblem, NotApplicable, RealizeError};
pub use triangulation::{triangulation_from_faces, Triangulation};

use std::str::FromStr;
use steinitz_exact::{Point, Sign};
use steinitz_graph::embedding::Embedding;
use steinitz_graph::Graph;
use steinitz_io::RawMesh;
use steinitz_solid::{Face, Solid};

/// The realization algorithm.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Method {
    /// Shapiro–Tal simplification and beneath–beyond re-attachment (triangulations).
    ShapiroTal,
    /// Exact Tutte embedding with Maxwell–Cremona lifting (any polyhedral graph).
    TutteLift,
}

impl Method {
    /// The command-line name (`shapiro-tal`, `tutte-lift`).
    pub fn name(self) -> &'static str {
        match self {
            Method::ShapiroTal => "shapiro-tal",
            Method::TutteLift => "tutte-lift",
        }
    }

    /// All methods.
    pub const ALL: [Method; 2] = [Method::ShapiroTal, Method::TutteLift];
}

impl std::fmt::Display for Method {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Method {
    type Err = RealizeError;
    fn from_str(s: &str) -> Result<Method, RealizeError> {
        match s.to_ascii_lowercase().replace('_', "-").as_str() {
            "shapiro-tal" | "shapirotal" | "st" => Ok(Method::ShapiroTal),
            "tutte-lift" | "tutte" | "tuttelift" => Ok(Method::TutteLift),
            other => Err(InputProblem::UnknownMethod(other.to_string()).into()),
        }
    }
}

/// A convex realization with its exact certificate.
#[derive(Clone, Debug)]
pub struct Realization {
    /// Exact vertex positions, indexed like the input's vertices.
    pub positions: Vec<Point>,
    /// The faces, counter-clockwise seen from outside: for triangulated input
    /// the input's triangles, for polyhedral graphs the embedding's faces.
    pub faces: Vec<Vec<usize>>,
    /// The exact certificate.
    pub certificate: Certificate,
    /// The method that produced it.
    pub method: Method,
    /// Smallest vertex-to-adjacent-face-plane distance over the diameter (float).
    pub min_margin: f64,
    /// `log10(min_margin)`, finite even when `min_margin` underflows `f64`.
    pub min_margin_log10: f64,
    /// Largest bit size of the homogeneous integer coordinates.
    pub max_bits: usize,
    /// Method-specific figures (name, value), e.g. simplification rounds.
    pub stats: Vec<(String, String)>,
}

impl Realization {
    /// JSON report: `certified`, `method`, `vertices`, `faces`, `min_margin`,
    /// `max_bits`, the individual checks, details and method statistics.
    pub fn report_json(&self) -> serde_json::Value {
        let stats: serde_json::Map<String, serde_json::Value> = self
            .stats
            .iter()
            .map(|(k, v)| (k.clone(), serde_json::Value::String(v.clone())))
            .collect();
        serde_json::json!({
            "certified": self.certificate.certified,
            "method": self.method.name(),
            "vertices": self.positions.len(),
            "faces": self.faces.len(),
            "min_margin": self.min_margin,
            "min_margin_log10": if self.min_margin_log10.is_finite() { serde_json::json!(self.min_margin_log10) } else { serde_json::Value::Null },
            "max_bits": self.max_bits,
            "strictly_convex_edges": self.certificate.strictly_convex_edges,
            "vertices_beneath": self.certificate.vertices_beneath,
            "same_graph": self.certificate.same_graph,
            "details": self.certificate.details,
            "stats": stats,
        })
    }

    /// Float positions for display and export.
    pub fn positions_f64(&self) -> Vec<[f64; 3]> {
        self.positions.iter().map(Point::to_f64).collect()
    }

    /// The realization as an exact solid with the same vertex and face
    /// numbering. Its faces are convex, so the first three corners of each
    /// give its outward plane; the solid's geometry is checked.
    pub fn to_solid(&self) -> Result<Solid, RealizeError> {
        let faces = self
            .faces
            .iter()
            .enumerate()
            .map(|(i, f)| {
                let plane = steinitz_exact::plane_through(
                    &self.positions[f[0]],
                    &self.positions[f[1]],
                    &self.positions[f[2]],
                )
                .ok_or(RealizeError::DegenerateFace(i))?;
                Ok(Face {
                    plane,
                    loops: vec![f.clone()],
                })
            })
            .collect::<Result<Vec<_>, RealizeError>>()?;
        let solid = Solid::from_faces(self.positions.clone(), faces)?;
        solid.check_geometry()?;
        Ok(solid)
    }
}

impl TryFrom<&Realization> for Solid {
    type Error = RealizeError;

    /// [`Realization::to_solid`].
    fn try_from(r: &Realization) -> Result<Solid, RealizeError> {
        r.to_solid()
    }
}

/// Certifies and packages a result; an uncertified one becomes
/// [`RealizeError::Uncertified`] (which still carries it).
fn finish(
    positions: Vec<Point>,
    faces: Vec<Vec<usize>>,
    expected_edges: &[(usize, usize)],
    method: Method,
    mut stats: Vec<(String, String)>,
) -> Result<Realization, RealizeError> {
    let start = std::time::Instant::now();
    let checked = certify(&positions, &faces, expected_edges);
    stats.push((
        "certify_seconds".into(),
        format!("{:.3}", start.elapsed().as_secs_f64()),
    ));
    let r = Realization {
        positions,
        faces,
        certificate: checked.certificate,
        method,
        min_margin: checked.min_margin,
        min_margin_log10: checked.min_margin_log10,
        max_bits: checked.max_bits,
        stats,
    };
    if r.certificate.certified {
        Ok(r)
    } else {
        Err(RealizeError::Uncertified {
            details: r.certificate.details.join("; "),
            realization: Box::new(r),
        })
    }
}

/// Reverses every face when the first face does not have the rest of the
/// polyhedron beneath it (exact test against one vertex not on it).
fn orient_outward(pos: &[Point], faces: &mut [Vec<usize>]) {
    let Some(f0) = faces.first() else { return };
    let Some(pl) = steinitz_exact::construct::newell_plane(pos, f0) else {
        return;
    };
    if let Some(v) = (0..pos.len()).find(|v| !f0.contains(v)) {
        if steinitz_exact::predicates::side_sign(&pl, &pos[v]) == Sign::Positive {
            for f in faces.iter_mut() {
                f.reverse();
            }
        }
    }
}

/// Realizes a triangulated sphere by `method`; the output faces are the
/// input's triangles. Errors: construction failures, or
/// [`RealizeError::Uncertified`] when the exact certificate fails.
pub fn realize_triangulation(
    t: &Triangulation,
    method: Method,
) -> Result<Realization, RealizeError> {
    let expected = t.edges();
    match method {
        Method::ShapiroTal => {
            let start = std::time::Instant::now();
            let h = simplify::simplify(t)?;
            let (pos, st) = shapiro_tal::reattach(&h, t.vertex_count())?;
            let stats = vec![
                (
                    "construct_seconds".to_string(),
                    format!("{:.3}", start.elapsed().as_secs_f64()),
                ),
                ("rounds".to_string(), st.rounds.to_string()),
                (
                    "degree_3_4_5".to_string(),
                    format!(
                        "{}/{}/{}",
                        st.by_degree[0], st.by_degree[1], st.by_degree[2]
                    ),
                ),
                ("retries".to_string(), st.retries.to_string()),
                (
                    "exact_placements".to_string(),
                    st.exact_placements.to_string(),
                ),
                ("exact_retries".to_string(), st.exact_retries.to_string()),
            ];
            let faces = t.triangles().iter().map(|f| f.to_vec()).collect();
            finish(pos, faces, &expected, method, stats)
        }
        Method::TutteLift => {
            let mut faces: Vec<Vec<usize>> = t.triangles().iter().map(|f| f.to_vec()).collect();
            let pos = tutte::tutte_lift(t.vertex_count(), &faces)?;
            orient_outward(&pos, &mut faces);
            finish(pos, faces, &expected, method, Vec::new())
        }
    }
}

/// Realizes a polyhedral graph (planar and 3-connected) with its embedding
/// (computed when `emb` is `None`). Shapiro–Tal needs every face to be a
/// triangle; Tutte lifting takes any polyhedral graph. Output faces: the
/// faces of the embedding.
pub fn realize_polyhedral_graph(
    g: &Graph,
    emb: Option<&Embedding>,
    method: Method,
) -> Result<Realization, RealizeError> {
    let computed;
    let emb = if let Some(e) = emb {
        steinitz_graph::planarity::polyhedral_check(g)?;
        if !e.matches_graph(g) || !e.is_planar() {
            return Err(InputProblem::NotAnEmbeddingOfTheGraph.into());
        }
        e
    } else {
        computed = steinitz_graph::planarity::polyhedral_embedding(g)?;
        &computed
    };
    let expected = triangulation::graph_edges(g);
    match method {
        Method::ShapiroTal => {
            let t = triangulation::triangulation_from_embedding(emb)?;
            realize_triangulation(&t, method)
        }
        Method::TutteLift => {
            let mut faces = triangulation::embedding_faces(emb);
            let pos = tutte::tutte_lift(g.node_count(), &faces)?;
            orient_outward(&pos, &mut faces);
            finish(pos, faces, &expected, method, Vec::new())
        }
    }
}

/// Realizes the surface of a mesh as read from a file (the caller reads
/// it, e.g. with `steinitz_files::read_mesh`), keeping its vertex
/// numbering; `name` (usually the file name) is how errors about the
/// surface name it ([`RealizeError::InFile`]). Only the faces are used, not
/// the coordinates. Polygon faces are fan-triangulated for Shapiro–Tal (so
/// the output faces are the mesh's triangles, or the triangulated
/// polygons); Tutte lifting realizes the polygon faces as they are.
/// Genus above 0, several shells and non-manifold input are reported as
/// errors naming the problem.
pub fn realize_mesh(
    mesh: &RawMesh,
    name: &str,
    method: Method,
) -> Result<Realization, RealizeError> {
    let faces: Vec<Vec<usize>> = mesh
        .faces
        .iter()
        .map(|f| f.iter().map(|&v| v as usize).collect())
        .collect();
    let n = mesh.positions.len();
    let in_file = |e: RealizeError| match e {
        RealizeError::Uncertified { .. } => e,
        other => RealizeError::InFile {
            path: name.to_string(),
            source: Box::new(other),
        },
    };
    let t = triangulation_from_faces(n, &faces).map_err(in_file)?;
    match method {
        Method::ShapiroTal => realize_triangulation(&t, method),
        Method::TutteLift => {
            let g = Graph::from_arcs(n, triangulation::polygon_edges(&faces));
            if let Err(why) = steinitz_graph::planarity::polyhedral_check(&g) {
                return Err(RealizeError::FaceGraphNotPolyhedral {
                    name: name.to_string(),
                    source: why,
                });
            }
            let mut faces = faces;
            let pos = tutte::tutte_lift(n, &faces)?;
            orient_outward(&pos, &mut faces);
            let expected = triangulation::graph_edges(&g);
            finish(pos, faces, &expected, method, Vec::new())
        }
    }
}
