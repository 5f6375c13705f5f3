//! Errors of the realization crate.

use thiserror::Error;

/// Why a realization could not be produced.
#[derive(Debug, Error)]
pub enum RealizeError {
    /// The input is not a closed, connected, oriented 2-manifold of genus 0
    /// built from simple faces; the message names the problem (edge, vertex, genus, …).
    #[error("invalid input: {0}")]
    InvalidInput(String),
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
    NonManifold(String),
    /// The input has several connected components.
    #[error("the surface has {0} connected shells; one is required")]
    Shells(usize),
    /// The graph is not polyhedral (planar and 3-connected).
    #[error("graph is not polyhedral: {0}")]
    NotPolyhedral(String),
    /// The chosen method does not apply to this input.
    #[error("method {method} does not apply: {reason}")]
    MethodNotApplicable {
        /// The method name.
        method: String,
        /// Why it does not apply.
        reason: String,
    },
    /// The construction could not place a vertex within its retry budget.
    #[error("construction failed: {0}")]
    Construction(String),
    /// The construction finished but the exact certificate rejected it; the
    /// uncertified result is kept (for an explicit `--allow-uncertified`).
    #[error("the result failed its exact certificate: {details}")]
    Uncertified {
        /// The certificate's findings.
        details: String,
        /// The uncertified realization.
        realization: Box<crate::Realization>,
    },
    /// An error about the surface of a mesh file (the inner error keeps its kind).
    #[error("{path}: {source}")]
    InFile {
        /// The file.
        path: String,
        /// What is wrong with its surface.
        #[source]
        source: Box<RealizeError>,
    },
    /// Reading the mesh file failed.
    #[error("{0}")]
    Read(String),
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
