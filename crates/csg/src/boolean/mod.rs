//! Exact regularized Booleans of solids.

use steinitz_solid::{Solid, SolidError};

/// Which regularized Boolean to take.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BooleanOp {
    /// Points in any operand.
    Union,
    /// Points in every operand.
    Intersection,
    /// Points in the first operand and in no other.
    Difference,
}

/// What a Boolean did besides combining the operands.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct BooleanReport {
    /// Edges of the exact result where four faces met, split so that each
    /// part is a 2-manifold.
    pub split_edges: usize,
    /// Vertices of the exact result where several surface sheets touched,
    /// split the same way.
    pub split_vertices: usize,
}

/// The result of a Boolean: a solid, or nothing when the result is empty.
#[derive(Clone, Debug)]
pub struct BooleanResult {
    /// The result; `None` when it has no volume.
    pub solid: Option<Solid>,
    /// What was done to keep it a 2-manifold.
    pub report: BooleanReport,
}

/// Why a Boolean failed.
#[derive(Debug, thiserror::Error)]
pub enum BooleanError {
    /// The result's faces did not form a valid solid.
    #[error("the result is not a valid solid")]
    Invalid(#[source] SolidError),
}

/// The regularized Boolean `op` of `operands`, exactly.
///
/// # Errors
/// [`BooleanError`] when the result cannot be built as a valid solid.
pub fn boolean(op: BooleanOp, operands: &[&Solid]) -> Result<BooleanResult, BooleanError> {
    let _ = (op, operands);
    unimplemented!("exact Booleans are not written yet")
}
