//! Motions of dual representations.
//!
//! Convention (MISSION.md §1): moving the frame's origin by `δ` — the same
//! as moving the solid by `−δ` relative to the frame — sends each dual point
//! `P` to `P / (1 − P·δ)` (thesis section 2.5). Moving the solid by `+t`
//! therefore sends `P` to `P / (1 + P·t)`. Rotating the solid by an
//! orthogonal matrix `R` about the origin rotates the dual points by `R`.

use crate::fcg::{Fcg, FcgNode, Sdr};
use crate::frame::DualError;
use steinitz_exact::number::rational_to_string;
use steinitz_exact::{side, Point, Rational, Side};
use steinitz_solid::motion::Motion;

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
