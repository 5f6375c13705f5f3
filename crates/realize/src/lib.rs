//! Convex realization of genus-0 polyhedra (a constructive Steinitz theorem).
//!
//! Given the combinatorics of a genus-0 polyhedron — a triangulated sphere,
//! any polyhedral (planar, 3-connected) graph with its embedding, or a mesh
//! file — build a **convex** polyhedron with the same vertex graph and the
//! same vertex labels, and certify it exactly.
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
//! [`RealizeError::Uncertified`], never as certified.
//!
//! ```
//! use steinitz_realize::{generators, realize_triangulation, triangulation_from_faces, Method};
//! let g = generators::icosphere(2);
//! let t = triangulation_from_faces(g.positions.len(), &g.faces()).unwrap();
//! let r = realize_triangulation(&t, Method::ShapiroTal).unwrap();
//! assert!(r.certificate.certified);
//! ```

pub mod certificate;
pub mod error;
pub mod exact_ray;
pub mod float_baseline;
pub mod generators;
pub mod geom;
pub mod shapiro_tal;
pub mod simplify;
pub mod triangulation;
pub mod tutte;

pub use certificate::{certify, Certificate, Checked};
pub use error::RealizeError;
pub use triangulation::{triangulation_from_faces, Triangulation};

use std::path::Path;
use std::str::FromStr;
use steinitz_exact::{Point, Sign};
use steinitz_graph::embedding::Embedding;
use steinitz_graph::Graph;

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
            other => Err(RealizeError::InvalidInput(format!(
                "unknown method '{other}' (expected shapiro-tal or tutte-lift)"
            ))),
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
    let Some(pl) = certificate::face_plane(pos, f0) else {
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
    let not_polyhedral =
        |why: steinitz_graph::NotPolyhedral| RealizeError::NotPolyhedral(why.to_string());
    let computed;
    let emb = match emb {
        Some(e) => {
            steinitz_graph::planarity::polyhedral_check(g).map_err(not_polyhedral)?;
            if !e.matches_graph(g) || !e.is_planar() {
                return Err(RealizeError::InvalidInput(
                    "the embedding is not a planar embedding of the graph".into(),
                ));
            }
            e
        }
        None => {
            computed =
                steinitz_graph::planarity::polyhedral_embedding(g).map_err(not_polyhedral)?;
            &computed
        }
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

/// Realizes the surface of a mesh file (OFF, OBJ, PLY, STL via
/// `steinitz_io::read_mesh`), keeping the file's vertex numbering. Polygon
/// faces are fan-triangulated for Shapiro–Tal (so the output faces are the
/// file's triangles, or the triangulated polygons); Tutte lifting realizes
/// the file's polygon faces as they are. Genus > 0, several shells and
/// non-manifold input are reported as errors naming the problem.
pub fn realize_mesh_file(path: &Path, method: Method) -> Result<Realization, RealizeError> {
    let mesh = steinitz_io::read_mesh(path)
        .map_err(|e| RealizeError::Read(format!("{}: {e}", path.display())))?;
    let faces: Vec<Vec<usize>> = mesh
        .faces
        .iter()
        .map(|f| f.iter().map(|&v| v as usize).collect())
        .collect();
    let n = mesh.positions.len();
    let in_file = |e: RealizeError| match e {
        RealizeError::Uncertified { .. } => e,
        other => RealizeError::InFile {
            path: path.display().to_string(),
            source: Box::new(other),
        },
    };
    let t = triangulation_from_faces(n, &faces).map_err(in_file)?;
    match method {
        Method::ShapiroTal => realize_triangulation(&t, method),
        Method::TutteLift => {
            let g = Graph::from_arcs(n, triangulation::polygon_edges(&faces));
            if let Err(why) = steinitz_graph::planarity::polyhedral_check(&g) {
                return Err(RealizeError::NotPolyhedral(format!(
                    "{}: the graph of the file's faces: {why}",
                    path.display()
                )));
            }
            let mut faces = faces;
            let pos = tutte::tutte_lift(n, &faces)?;
            orient_outward(&pos, &mut faces);
            let expected = triangulation::graph_edges(&g);
            finish(pos, faces, &expected, method, Vec::new())
        }
    }
}
