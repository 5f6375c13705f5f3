//! Whether closed segments and triangles meet, and how two triangles meet
//! relative to the corners they have in common — exactly, from
//! [`orient3d`], [`orient2d_in_plane`] and exact coordinate comparisons
//! alone (no constructions, no tolerance).
//!
//! Triangles and segments are closed (their boundary belongs to them).
//! Triangles must be non-degenerate (three corners not on one line) and
//! segments must have two different ends. Two triangles of one surface may
//! have corners in common (equal points); [`triangle_contact`] tells whether
//! they meet exactly in the hull of those common corners — the common vertex,
//! the common edge — or anywhere else as well.
//!
//! In-plane questions (all points in one plane) are answered in the
//! projection along a coordinate axis that keeps a triangle of the plane
//! non-degenerate: such a projection is an affine bijection of the plane, so
//! it keeps every incidence and every orientation sign up to one common
//! factor.

use super::{orient2d_in_plane, orient3d, side_sign, side_sign_from_approx, Sign};
use crate::plane::Plane;
use crate::point::Point;
use std::cmp::Ordering;

/// How two closed triangles meet, judged against their common corners.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Contact {
    /// No point in common (so no corner in common either).
    Disjoint,
    /// Their common points are exactly the hull of their common corners:
    /// the one common corner, or the common edge.
    Shared,
    /// They have a common point outside the hull of their common corners:
    /// they cross, overlap, or touch away from the corners they share. Two
    /// triangles with the same three corners are `Crossing` too.
    Crossing,
}

/// Exact comparison of coordinate `k` (0, 1, 2 for x, y, z) of two points.
pub fn cmp_coordinate(p: &Point, q: &Point, k: usize) -> Ordering {
    // x_p / w_p against x_q / w_q, both w > 0: compare x_p w_q with x_q w_p
    if let (Some(a), Some(b)) = (p.small_homogeneous(), q.small_homogeneous()) {
        return (i128::from(a[k]) * i128::from(b[3])).cmp(&(i128::from(b[k]) * i128::from(a[3])));
    }
    let (a, b) = (p.homogeneous(), q.homogeneous());
    (&a[k] * &b[3]).cmp(&(&b[k] * &a[3]))
}

/// A projection of one plane along a coordinate axis that keeps the plane's
/// triangles non-degenerate.
#[derive(Clone, Copy)]
pub(crate) struct Flat {
    /// The axis projected along.
    pub(crate) axis: usize,
}

impl Flat {
    /// The projection for the plane of the non-degenerate triangle `t`.
    pub(crate) fn of(t: [&Point; 3]) -> Flat {
        let axis = (0..3)
            .rev()
            .find(|&k| orient2d_in_plane(t[0], t[1], t[2], k) != Sign::Zero)
            .expect("a non-degenerate triangle projects to a triangle along some axis");
        Flat { axis }
    }

    pub(crate) fn orient(self, a: &Point, b: &Point, c: &Point) -> Sign {
        orient2d_in_plane(a, b, c, self.axis)
    }

    /// For `p` on the line through `a ≠ b`: whether `p` lies on the closed
    /// segment `ab` (the segment's projection is not a point, so comparing
    /// the two projected coordinates decides).
    fn between(self, p: &Point, a: &Point, b: &Point) -> bool {
        [(self.axis + 1) % 3, (self.axis + 2) % 3]
            .into_iter()
            .all(|k| within(p, a, b, k))
    }

    /// Whether the closed segments `ab` and `cd` of the plane meet.
    fn segments_meet(self, a: &Point, b: &Point, c: &Point, d: &Point) -> bool {
        let (o1, o2) = (self.orient(a, b, c), self.orient(a, b, d));
        let (o3, o4) = (self.orient(c, d, a), self.orient(c, d, b));
        if o1 != Sign::Zero && o2 != Sign::Zero && o3 != Sign::Zero && o4 != Sign::Zero {
            return o1 != o2 && o3 != o4;
        }
        // they can meet only where an end of one lies on the other
        (o1 == Sign::Zero && self.between(c, a, b))
            || (o2 == Sign::Zero && self.between(d, a, b))
            || (o3 == Sign::Zero && self.between(a, c, d))
            || (o4 == Sign::Zero && self.between(b, c, d))
    }

    /// Whether `p` lies in the closed triangle `t` of the plane.
    pub(crate) fn in_triangle(self, p: &Point, t: [&Point; 3]) -> bool {
        let s = [
            self.orient(t[0], t[1], p),
            self.orient(t[1], t[2], p),
            self.orient(t[2], t[0], p),
        ];
        !(s.contains(&Sign::Positive) && s.contains(&Sign::Negative))
    }

    /// Whether the closed segment `pq` meets the closed triangle `t`, all in the plane.
    fn segment_meets_triangle(self, p: &Point, q: &Point, t: [&Point; 3]) -> bool {
        self.in_triangle(p, t)
            || self.in_triangle(q, t)
            || (0..3).any(|i| self.segments_meet(p, q, t[i], t[(i + 1) % 3]))
    }

    /// Whether the closed triangles `t` and `u` of the plane meet.
    fn triangles_meet(self, t: [&Point; 3], u: [&Point; 3]) -> bool {
        // either an edge of one meets an edge of the other, or one contains the other
        (0..3)
            .any(|i| (0..3).any(|j| self.segments_meet(t[i], t[(i + 1) % 3], u[j], u[(j + 1) % 3])))
            || self.in_triangle(u[0], t)
            || self.in_triangle(t[0], u)
    }

    /// Whether the two triangles `v a b` and `v c d` of the plane, which
    /// have only the corner `v` in common, meet anywhere else: whether their
    /// angles at `v` overlap in more than `v`.
    fn wedges_overlap<'a>(self, v: &Point, ab: [&'a Point; 2], cd: [&'a Point; 2]) -> bool {
        // each angle counter-clockwise from its first side, smaller than π
        let ccw = |s: [&'a Point; 2]| -> [&'a Point; 2] {
            if self.orient(v, s[0], s[1]) == Sign::Negative {
                [s[1], s[0]]
            } else {
                s
            }
        };
        let (ab, cd) = (ccw(ab), ccw(cd));
        // x − v in the closed angle from s[0] − v to s[1] − v
        let inside = |x: &Point, s: [&Point; 2]| {
            self.orient(v, s[0], x) != Sign::Negative && self.orient(v, x, s[1]) != Sign::Negative
        };
        // two angles below π overlap exactly when a side of one lies in the other
        inside(cd[0], ab) || inside(cd[1], ab) || inside(ab[0], cd) || inside(ab[1], cd)
    }
}

/// For `p` collinear with `a` and `b`: whether coordinate `k` of `p` lies
/// between those of `a` and `b` (inclusive).
fn within(p: &Point, a: &Point, b: &Point, k: usize) -> bool {
    let (pa, pb) = (cmp_coordinate(p, a, k), cmp_coordinate(p, b, k));
    pa == Ordering::Equal || pb == Ordering::Equal || pa != pb
}

/// Whether the point `p` lies in the closed non-degenerate triangle `t`.
pub fn point_in_triangle(p: &Point, t: [&Point; 3]) -> bool {
    orient3d(t[0], t[1], t[2], p) == Sign::Zero && Flat::of(t).in_triangle(p, t)
}

/// Whether the closed segment `pq` (`p ≠ q`) meets the closed
/// non-degenerate triangle `t`.
pub fn segment_meets_triangle(p: &Point, q: &Point, t: [&Point; 3]) -> bool {
    let sp = orient3d(t[0], t[1], t[2], p);
    let sq = orient3d(t[0], t[1], t[2], q);
    segment_meets_triangle_signed(p, q, [sp, sq], t)
}

/// [`segment_meets_triangle`] with the sides of `p` and `q` relative to
/// `t`'s plane (`orient3d(t, p)`, `orient3d(t, q)`) already known.
fn segment_meets_triangle_signed(p: &Point, q: &Point, s: [Sign; 2], t: [&Point; 3]) -> bool {
    match s {
        [Sign::Zero, Sign::Zero] => Flat::of(t).segment_meets_triangle(p, q, t),
        [a, b] if a == b => false,
        _ => {
            // the segment meets the plane in one point; it lies in the
            // triangle when the line passes no edge on the outer side
            let o = [
                orient3d(p, q, t[0], t[1]),
                orient3d(p, q, t[1], t[2]),
                orient3d(p, q, t[2], t[0]),
            ];
            !(o.contains(&Sign::Positive) && o.contains(&Sign::Negative))
        }
    }
}

/// Whether the closed segments `ab` and `cd` (each with two different ends) meet.
pub fn segments_meet(a: &Point, b: &Point, c: &Point, d: &Point) -> bool {
    if orient3d(a, b, c, d) != Sign::Zero {
        return false;
    }
    // coplanar: project along an axis that keeps a triangle of them non-degenerate
    for t in [[a, b, c], [a, b, d], [c, d, a], [c, d, b]] {
        if !crate::predicates::collinear(t[0], t[1], t[2]) {
            return Flat::of(t).segments_meet(a, b, c, d);
        }
    }
    // all four on one line: the segments overlap when an end of one lies on the other
    let k = (0..3)
        .find(|&k| cmp_coordinate(a, b, k) != Ordering::Equal)
        .expect("a segment has two different ends");
    within(c, a, b, k) || within(d, a, b, k) || within(a, c, d, k)
}

/// Whether the closed non-degenerate triangles `t` and `u` have a point in common.
pub fn triangles_meet(t: [&Point; 3], u: [&Point; 3]) -> bool {
    triangles_meet_in(t, None, u, None)
}

/// The side of `x` relative to the plane of triangle `t`: from `plane`
/// when given (a plane through `t`, either way round), else from `t`'s
/// corners. Only whether two such signs are equal, or zero, is ever used,
/// so the plane's orientation does not matter.
fn side_of(t: [&Point; 3], plane: Option<&Plane>, x: &Point) -> Sign {
    match plane {
        Some(p) => side_sign(p, x),
        None => orient3d(t[0], t[1], t[2], x),
    }
}

/// [`triangles_meet`], with the triangles' planes when known.
fn triangles_meet_in(
    t: [&Point; 3],
    tp: Option<&Plane>,
    u: [&Point; 3],
    up: Option<&Plane>,
) -> bool {
    let su = u.map(|x| side_of(t, tp, x));
    if one_side(su) {
        return false;
    }
    if su == [Sign::Zero; 3] {
        return Flat::of(t).triangles_meet(t, u);
    }
    let st = t.map(|x| side_of(u, up, x));
    if one_side(st) {
        return false;
    }
    // not coplanar: the common points form a segment on the line where the
    // planes meet, whose ends lie on edges, so some edge meets the other
    // triangle when they meet at all
    (0..3).any(|i| {
        let j = (i + 1) % 3;
        segment_meets_triangle_signed(t[i], t[j], [st[i], st[j]], u)
            || segment_meets_triangle_signed(u[i], u[j], [su[i], su[j]], t)
    })
}

/// All three strictly on one side.
fn one_side(s: [Sign; 3]) -> bool {
    s[0] != Sign::Zero && s[0] == s[1] && s[1] == s[2]
}

/// The pairs `(i, j)` with `t[i] == u[j]`: the corners the two triangles
/// have in common (at most three).
pub fn common_corners(t: [&Point; 3], u: [&Point; 3]) -> Vec<(usize, usize)> {
    let mut c = Vec::new();
    for (i, p) in t.iter().enumerate() {
        if let Some(j) = u.iter().position(|q| p == q) {
            c.push((i, j));
        }
    }
    c
}

/// How the closed non-degenerate triangles `t` and `u` meet (see [`Contact`]).
pub fn triangle_contact(t: [&Point; 3], u: [&Point; 3]) -> Contact {
    triangle_contact_sharing(t, u, &common_corners(t, u))
}

/// [`triangle_contact`] when the common corners are known: `common` lists
/// the pairs `(i, j)` with `t[i] == u[j]`, all of them (as
/// [`common_corners`] gives them; a surface whose equal points are one
/// vertex can read them off the vertex numbers).
pub fn triangle_contact_sharing(
    t: [&Point; 3],
    u: [&Point; 3],
    common: &[(usize, usize)],
) -> Contact {
    contact_in(t, None, u, None, common)
}

/// [`triangle_contact_sharing`] for triangles whose planes are known: `tp`
/// is a plane through `t`'s corners, `up` one through `u`'s, each either
/// way round (a face's plane, say). The plane tests then take the cheap
/// [`side_sign`] instead of [`orient3d`] of four points; the answer is the same.
pub fn triangle_contact_in_planes(
    t: [&Point; 3],
    tp: &Plane,
    u: [&Point; 3],
    up: &Plane,
    common: &[(usize, usize)],
) -> Contact {
    debug_assert!(t.iter().all(|x| side_sign(tp, x) == Sign::Zero));
    debug_assert!(u.iter().all(|x| side_sign(up, x) == Sign::Zero));
    contact_in(t, Some(tp), u, Some(up), common)
}

/// What [`triangle_contact_in_planes`] answers, when the nearest `f64`s
/// alone tell it — of the corners' homogeneous coordinates
/// ([`Point::homogeneous_approx`]) and of the planes' coefficients
/// ([`Plane::approx`]), through [`side_sign_from_approx`]: `Disjoint` when
/// one triangle lies strictly on one side of the other's plane, `Shared`
/// when the corners besides the common ones lie strictly on one side of the
/// other triangle's plane (or, for a common edge, off it). `None` when that
/// does not decide; then ask [`triangle_contact_in_planes`]. It never
/// answers `Crossing`.
pub fn quick_contact(
    t: [&[f64; 4]; 3],
    tp: &[f64; 4],
    u: [&[f64; 4]; 3],
    up: &[f64; 4],
    common: &[(usize, usize)],
) -> Option<Contact> {
    // all of `pts` strictly on one side of `plane`
    let strictly = |plane: &[f64; 4], pts: &[&[f64; 4]]| {
        let first = side_sign_from_approx(plane, pts[0]);
        first.is_some_and(|s| s != Sign::Zero)
            && pts[1..]
                .iter()
                .all(|x| side_sign_from_approx(plane, x) == first)
    };
    match *common {
        [] => (strictly(tp, &u) || strictly(up, &t)).then_some(Contact::Disjoint),
        [(i, j)] => {
            let ab = [t[(i + 1) % 3], t[(i + 2) % 3]];
            let cd = [u[(j + 1) % 3], u[(j + 2) % 3]];
            (strictly(tp, &cd) || strictly(up, &ab)).then_some(Contact::Shared)
        }
        [(_, j0), (_, j1)] => {
            let b = u[3 - j0 - j1];
            matches!(side_sign_from_approx(tp, b), Some(s) if s != Sign::Zero)
                .then_some(Contact::Shared)
        }
        _ => None,
    }
}

/// [`triangle_contact_sharing`], with the triangles' planes when known.
fn contact_in(
    t: [&Point; 3],
    tp: Option<&Plane>,
    u: [&Point; 3],
    up: Option<&Plane>,
    common: &[(usize, usize)],
) -> Contact {
    debug_assert_eq!(common, common_corners(t, u).as_slice());
    match *common {
        [] => {
            if triangles_meet_in(t, tp, u, up) {
                Contact::Crossing
            } else {
                Contact::Disjoint
            }
        }
        [(i, j)] => {
            let (t, u) = (rotated(t, i), rotated(u, j));
            shared_corner_contact([t, u], [tp, up])
        }
        [(i0, j0), (i1, j1)] => {
            let (x, y) = (t[i0], t[i1]);
            let (a, b) = (t[3 - i0 - i1], u[3 - j0 - j1]);
            // in two planes they meet only on the planes' common line,
            // which each meets in the common edge
            if side_of(t, tp, b) != Sign::Zero {
                return Contact::Shared;
            }
            // in one plane: they overlap unless on opposite sides of the edge
            let flat = Flat::of([x, y, a]);
            if flat.orient(x, y, a) == flat.orient(x, y, b) {
                Contact::Crossing
            } else {
                Contact::Shared
            }
        }
        _ => Contact::Crossing,
    }
}

/// The corners of `s` starting from corner `k`, in the same cyclic order.
fn rotated(s: [&Point; 3], k: usize) -> [&Point; 3] {
    [s[k], s[(k + 1) % 3], s[(k + 2) % 3]]
}

/// The contact of the triangles `v a b` and `v c d`, which have only the
/// corner `v` in common, with their planes when known.
fn shared_corner_contact(tri: [[&Point; 3]; 2], planes: [Option<&Plane>; 2]) -> Contact {
    let [[v, a, b], [_, c, d]] = tri;
    let (ab, cd) = ([a, b], [c, d]);
    let sc = side_of(tri[0], planes[0], c);
    let sd = side_of(tri[0], planes[0], d);
    if sc == sd && sc != Sign::Zero {
        // the second triangle meets the first one's plane in `v` alone
        return Contact::Shared;
    }
    if sc == Sign::Zero && sd == Sign::Zero {
        return if Flat::of([v, a, b]).wedges_overlap(v, ab, cd) {
            Contact::Crossing
        } else {
            Contact::Shared
        };
    }
    let ta = side_of(tri[1], planes[1], a);
    let tb = side_of(tri[1], planes[1], b);
    if ta == tb && ta != Sign::Zero {
        return Contact::Shared;
    }
    // two planes through `v`: each triangle meets their common line in a
    // segment from `v`; the segments overlap beyond `v` exactly when the
    // nearer far end — on `cd` or on `ab` — lies in the other triangle
    if segment_meets_triangle_signed(c, d, [sc, sd], [v, a, b])
        || segment_meets_triangle_signed(a, b, [ta, tb], [v, c, d])
    {
        Contact::Crossing
    } else {
        Contact::Shared
    }
}

#[cfg(test)]
mod tests;
