//! Cutting a face into convex pieces along the planes of the other
//! operands' faces.
//!
//! A piece is a convex polygon in its face's plane; each of its edges lies
//! on a supporting plane (the plane across a loop edge, the cutting plane,
//! or a plane perpendicular to the face through a triangulation diagonal),
//! so that every new vertex is the common point of three planes, made by
//! [`intersect_planes`] and never rounded.

use super::operand::{box_union, point_box, EMPTY};
use steinitz_exact::construct::plane_across;
use steinitz_exact::{intersect_planes, side, Plane, Point, Side};
use steinitz_solid::embedded::bvh::Aabb;

/// A convex polygon of a face, counter-clockwise seen from the face's
/// outside, with the supporting plane of each edge (edge `i` runs from
/// `points[i]` to `points[i + 1]` and lies on `planes[i]`).
#[derive(Clone, Debug)]
pub(crate) struct Piece {
    /// The corners.
    pub points: Vec<Point>,
    /// The supporting plane of each edge.
    pub planes: Vec<Plane>,
    /// A box holding the piece.
    pub bbox: Aabb,
}

/// The box of the points.
fn points_box(points: &[Point]) -> Aabb {
    points
        .iter()
        .fold(EMPTY, |acc, p| box_union(&acc, &point_box(p)))
}

impl Piece {
    /// The triangle `t` of a face with plane `face`; `across(a, b)` gives
    /// the plane across the loop edge `a → b` or `None` for a diagonal.
    pub(crate) fn triangle(
        face: &Plane,
        t: [&Point; 3],
        across: impl Fn(usize) -> Option<Plane>,
    ) -> Piece {
        let planes = (0..3)
            .map(|i| {
                across(i).unwrap_or_else(|| {
                    plane_across(face, t[i], t[(i + 1) % 3])
                        .expect("a triangle has distinct corners")
                })
            })
            .collect();
        let points: Vec<Point> = t.iter().map(|&p| p.clone()).collect();
        Piece {
            bbox: points_box(&points),
            points,
            planes,
        }
    }
}

/// The pieces of `piece` on either side of `cut` (a plane not parallel to
/// `face`): the piece itself when `cut` does not pass through its interior.
pub(crate) fn cut_piece(face: &Plane, piece: Piece, cut: &Plane, out: &mut Vec<Piece>) {
    let sides: Vec<Side> = piece.points.iter().map(|p| side(cut, p)).collect();
    if !sides.contains(&Side::Above) || !sides.contains(&Side::Below) {
        out.push(piece);
        return;
    }
    let n = piece.points.len();
    for keep in [Side::Below, Side::Above] {
        // (point, edge plane when the next corner does not lie on the cut, on the cut)
        let mut pts: Vec<(Point, usize, bool)> = Vec::with_capacity(n + 2);
        for i in 0..n {
            let j = (i + 1) % n;
            if sides[i] != keep.opposite() {
                pts.push((piece.points[i].clone(), i, sides[i] == Side::On));
            }
            let crossing = matches!(
                (sides[i], sides[j]),
                (Side::Above, Side::Below) | (Side::Below, Side::Above)
            );
            if crossing {
                let x = intersect_planes(face, &piece.planes[i], cut)
                    .expect("an edge crossing a plane meets it in one point");
                pts.push((x, i, true));
            }
        }
        let m = pts.len();
        let mut points = Vec::with_capacity(m);
        let mut planes = Vec::with_capacity(m);
        for k in 0..m {
            let on_cut = pts[k].2 && pts[(k + 1) % m].2;
            planes.push(if on_cut {
                if keep == Side::Below {
                    cut.clone()
                } else {
                    cut.flipped()
                }
            } else {
                piece.planes[pts[k].1].clone()
            });
            points.push(pts[k].0.clone());
        }
        out.push(Piece {
            bbox: points_box(&points),
            points,
            planes,
        });
    }
}

/// The other side.
trait Opposite {
    fn opposite(self) -> Self;
}

impl Opposite for Side {
    fn opposite(self) -> Side {
        match self {
            Side::Above => Side::Below,
            Side::Below => Side::Above,
            Side::On => Side::On,
        }
    }
}
