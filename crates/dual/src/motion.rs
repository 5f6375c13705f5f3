//! Motions of dual representations.
//!
//! Convention (MISSION.md §1): moving the frame's origin by `δ` — the same
//! as moving the solid by `−δ` relative to the frame — sends each dual point
//! `P` to `P / (1 − P·δ)` (thesis section 2.5). Moving the solid by `+t`
//! therefore sends `P` to `P / (1 + P·t)`. Rotating the solid by an
//! orthogonal matrix `R` about the origin rotates the dual points by `R`.
//!
//! [`Sdr::moved`] and [`Asdr::moved`] apply any invertible exact affine map
//! of the solid's coordinates, `x ↦ M x + t`, with the frame held fixed
//! (its origin keeps its coordinates): the solid moves, the frame does not,
//! as `steinitz transform` moves a mesh. In frame coordinates `y = x − O`
//! the map is `y ↦ M y + t'` with `t' = M O + t − O`, so a dual point goes
//! to `Q = M⁻ᵀ P` (the plane `P·y = 1` seen through the linear part) and then
//! to `Q / (1 + Q·t')`. The outward side is kept by the linear part, mirror
//! images included; the origin changes side exactly when `1 + Q·t' < 0`.
//! When `1 + Q·t' = 0` the moved face plane passes through the frame's
//! origin and has no dual point: the moved solid has no SDR in this frame
//! ([`MotionError::FacePlaneThroughOrigin`]).

use crate::asdr::Asdr;
use crate::fcg::{Fcg, FcgNode, Sdr};
use crate::frame::DualError;
use steinitz_base::parallel::map_in_order;
use steinitz_exact::affine::{inverse, Matrix3};
use steinitz_exact::number::rational_to_string;
use steinitz_exact::{side, Point, Rational, Side};
use steinitz_solid::motion::Motion;

/// Why a motion cannot be applied to a dual representation.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum MotionError {
    /// The map's linear part is singular: it flattens the solid.
    #[error("the motion is singular (its matrix has determinant 0)")]
    Singular,
    /// After the motion the plane of `face` passes through the frame's
    /// origin, which a frame does not allow (its origin lies on no face
    /// plane), so the moved solid has no SDR in this frame.
    #[error(
        "the motion puts the plane of face {face} through the frame's origin {origin}, and the \
         origin of a frame must lie on no face plane: move the frame first (`steinitz dual \
         --origin`) or choose another motion"
    )]
    FacePlaneThroughOrigin {
        /// The face (FCG node) whose plane would pass through the origin.
        face: usize,
        /// The frame's origin, printed exactly.
        origin: String,
    },
}

/// The dual point `P` of a face after the solid is moved by the map whose
/// inverse linear part is `inv` and whose translation in frame coordinates
/// is `t` (module docs), with whether the origin is then on the inner side;
/// `None` when the moved plane passes through the origin.
fn dual_after_motion(
    p: &Point,
    origin_inside: bool,
    inv: &Matrix3,
    t: &[Rational; 3],
) -> Option<(Point, bool)> {
    let c = p.coords();
    // Q = M⁻ᵀ P: Q_j = Σ_i P_i (M⁻¹)_ij
    let q: [Rational; 3] =
        [0, 1, 2].map(|j| &c[0] * &inv[0][j] + &c[1] * &inv[1][j] + &c[2] * &inv[2][j]);
    let den = Rational::ONE + &q[0] * &t[0] + &q[1] * &t[1] + &q[2] * &t[2];
    if den == Rational::ZERO {
        return None;
    }
    let inside = origin_inside == (den > Rational::ZERO);
    Some((Point::from_rationals(&q.map(|x| x / &den)), inside))
}

/// The FCG nodes of `fcg` (in the frame with origin `origin`) after the
/// solid is moved by `m` in the fixed frame.
fn nodes_moved(fcg: &Fcg, origin: &[Rational; 3], m: &Motion) -> Result<Vec<FcgNode>, MotionError> {
    let inv = inverse(&m.matrix).ok_or(MotionError::Singular)?;
    let o = Point::from_rationals(origin);
    let image = m.apply(&o).coords();
    let t = [0, 1, 2].map(|i| &image[i] - &origin[i]);
    map_in_order(fcg.nodes.len(), |f| {
        let n = &fcg.nodes[f];
        let (dual, inside) =
            dual_after_motion(&n.dual, n.origin_inside, &inv, &t).ok_or_else(|| {
                MotionError::FacePlaneThroughOrigin {
                    face: f,
                    origin: vector_to_string(origin),
                }
            })?;
        Ok(FcgNode::from_dual(dual, inside).expect("a moved dual point is not zero"))
    })
}

impl Sdr {
    /// The SDR of the solid moved by `m` (`x ↦ M x + t` in the solid's
    /// coordinates) in the same frame: computed from the dual points alone,
    /// so it works for every SDR, also those no method rebuilds. Arcs and
    /// edge counts are kept.
    ///
    /// # Errors
    /// [`MotionError::Singular`] for a singular map,
    /// [`MotionError::FacePlaneThroughOrigin`] (the first such face) when a
    /// moved face plane passes through the frame's origin.
    pub fn moved(&self, m: &Motion) -> Result<Sdr, MotionError> {
        let nodes = nodes_moved(&self.fcg, &self.origin, m)?;
        Ok(self.with_nodes(self.origin.clone(), nodes))
    }
}

impl Asdr {
    /// The ASDR of the solid moved by `m` in the same frame, as
    /// [`Sdr::moved`]: the dual points move; vertex colours, face numbers
    /// and arcs are kept. A mirror image (`det M < 0`) reverses every
    /// vertex's face cycle (keeping its first face first) and every arc
    /// edge's direction, so that cycles stay counter-clockwise seen from
    /// outside and each arc's first face still runs along its edges from `u`
    /// to `v`.
    ///
    /// # Errors
    /// As [`Sdr::moved`].
    pub fn moved(&self, m: &Motion) -> Result<Asdr, MotionError> {
        let nodes = nodes_moved(&self.fcg, &self.origin, m)?;
        let mut out = Asdr {
            origin: self.origin.clone(),
            fcg: Fcg {
                nodes,
                arcs: self.fcg.arcs.clone(),
            },
            vertices: self.vertices.clone(),
            arcs: self.arcs.clone(),
        };
        if m.determinant() < Rational::ZERO {
            for v in &mut out.vertices {
                if let Some((_, rest)) = v.cycle.split_first_mut() {
                    rest.reverse();
                }
            }
            for a in &mut out.arcs {
                for e in &mut a.edges {
                    e.swap(0, 1);
                }
            }
        }
        Ok(out)
    }
}

/// The dual point `P` after the origin moves by `delta`: `P / (1 − P·δ)`;
/// `None` when the face plane passes through the new origin (`P·δ = 1`).
pub fn dual_after_origin_move(p: &Point, delta: &[Rational; 3]) -> Option<Point> {
    let c = p.coords();
    let dot = &c[0] * &delta[0] + &c[1] * &delta[1] + &c[2] * &delta[2];
    let den = Rational::ONE - dot;
    if den == Rational::ZERO {
        return None;
    }
    Some(Point::from_rationals(&c.map(|x| x / &den)))
}

/// The node after the origin moves by `delta` (`new_origin` is `delta` as a point).
fn node_moved(
    n: &FcgNode,
    delta: &[Rational; 3],
    new_origin: &Point,
    face: usize,
) -> Result<FcgNode, DualError> {
    let dual =
        dual_after_origin_move(&n.dual, delta).ok_or_else(|| DualError::OriginOnFacePlane {
            face,
            origin: "(moved)".into(),
        })?;
    // the new origin is inside iff it lies below the (unmoved) face plane
    let inside = side(&n.plane, new_origin) == Side::Below;
    FcgNode::from_dual(dual, inside).ok_or_else(|| DualError::Inconsistent(format!("face {face}")))
}

impl Sdr {
    /// This SDR's arcs with other nodes and origin (the old nodes are not copied).
    fn with_nodes(&self, origin: [Rational; 3], nodes: Vec<FcgNode>) -> Sdr {
        Sdr {
            origin,
            fcg: Fcg {
                nodes,
                arcs: self.fcg.arcs.clone(),
            },
        }
    }

    /// The SDR of the same solid seen from a frame whose origin is moved by `delta`.
    pub fn with_origin_moved(&self, delta: &[Rational; 3]) -> Result<Sdr, DualError> {
        let new_origin = Point::from_rationals(delta);
        let nodes = self
            .fcg
            .nodes
            .iter()
            .enumerate()
            .map(|(f, n)| node_moved(n, delta, &new_origin, f))
            .collect::<Result<Vec<_>, _>>()?;
        let origin = [0, 1, 2].map(|i| &self.origin[i] + &delta[i]);
        Ok(self.with_nodes(origin, nodes))
    }

    /// The SDR of the solid moved by `t`, in the same frame: `P / (1 + P·t)`.
    pub fn translated(&self, t: &[Rational; 3]) -> Result<Sdr, DualError> {
        let minus = t.clone().map(|x| -x);
        let new_origin = Point::from_rationals(&minus);
        let nodes = self
            .fcg
            .nodes
            .iter()
            .enumerate()
            .map(|(f, n)| node_moved(n, &minus, &new_origin, f))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(self.with_nodes(self.origin.clone(), nodes))
    }

    /// The SDR of the solid scaled by `s > 0` about the frame's origin: `P ↦ P / s`.
    pub fn scaled(&self, s: &Rational) -> Result<Sdr, DualError> {
        if *s <= Rational::ZERO {
            return Err(DualError::Inconsistent(
                "the scale factor must be positive".into(),
            ));
        }
        let nodes = self
            .fcg
            .nodes
            .iter()
            .map(|n| {
                let c = n.dual.coords().map(|x| x / s);
                FcgNode::from_dual(Point::from_rationals(&c), n.origin_inside)
                    .expect("nonzero dual")
            })
            .collect();
        Ok(self.with_nodes(self.origin.clone(), nodes))
    }

    /// The SDR of the solid rotated about the frame's origin by the exactly
    /// orthogonal linear part of `m` (its translation is ignored).
    pub fn rotated(&self, m: &Motion) -> Result<Sdr, DualError> {
        if !m.is_orthogonal() {
            return Err(DualError::Inconsistent(
                "the rotation matrix is not exactly orthogonal".into(),
            ));
        }
        let nodes = self
            .fcg
            .nodes
            .iter()
            .map(|n| {
                let dual = m.apply_linear(&n.dual);
                FcgNode::from_dual(dual, n.origin_inside).expect("rotation keeps the dual nonzero")
            })
            .collect();
        Ok(self.with_nodes(self.origin.clone(), nodes))
    }
}

/// A rational vector printed exactly.
pub fn vector_to_string(v: &[Rational; 3]) -> String {
    format!(
        "({}, {}, {})",
        rational_to_string(&v[0]),
        rational_to_string(&v[1]),
        rational_to_string(&v[2])
    )
}
