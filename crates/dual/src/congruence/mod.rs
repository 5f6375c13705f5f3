//! Congruence of solids: are two solids the same up to a rigid motion, and
//! which motion?
//!
//! Two solids are congruent when an isometry of space (a rotation, or with
//! `allow_mirror` also a reflection, followed by a translation) maps one onto
//! the other: vertices onto vertices, faces onto faces, loops onto loops.
//! Solids are canonical (coplanar adjacent faces merged, vertices inside
//! straight edges removed), so such a map is a bijection of vertices that
//! keeps the combinatorial structure.
//!
//! # Algorithm
//!
//! 1. **Invariants.** Every edge gets an exact class: its squared length,
//!    the signed squared cosine of the angle between its faces' normals and
//!    whether it is convex or reflex (all exact rationals or signs, all kept
//!    by every isometry, mirror included). Every vertex gets the multiset of
//!    its edges' classes, every face its loop sizes. The class histograms of
//!    the two solids must agree.
//! 2. **Candidates.** An anchor dart (a vertex and one of its edges) of `a`
//!    is chosen whose classes are rarest in `b`; each dart of `b` with the
//!    same classes, in each allowed orientation, is a candidate.
//! 3. **Extension.** A map of oriented surfaces is determined by one dart:
//!    walking the edge rotations around the vertices extends the candidate
//!    over the anchor's *component* (the connected part of the graph of
//!    vertices and edges: a shell, or a part of one, since the loops of a
//!    face with holes are joined only through the face), checking degrees,
//!    edge classes, faces and injectivity on the way; a mismatch rejects the
//!    candidate early.
//! 4. **Motion.** Four affinely independent vertices of that component and their
//!    images give the linear part `R = B·A⁻¹` and the translation exactly (both
//!    solids have rational vertices, so a motion between them is always
//!    rational). `R` must be exactly orthogonal with determinant `+1` (proper)
//!    or `−1` (mirror), and must map every vertex of the component onto its
//!    image (checked in exact integer arithmetic).
//! 5. **Other components.** Each further component of `a` (other shells,
//!    the far loops of faces with holes) is placed by the motion:
//!    the exact images of one vertex and a neighbour name the dart of `b` to
//!    walk from, and the walk is checked against the motion again. Faces
//!    met from several components must map to the same face every time.
//!
//! Every decision is exact. The cost is `O(n)` for the invariants plus
//! `O(n)` per candidate that survives the walk; a wrong candidate usually
//! fails after a few darts, and a solid without symmetry has about one
//! candidate.
//!
//! The classes, darts and components are in `invariants`, the walk and the
//! motion check in `search`; the exact algebra (the affine map fixed by four
//! points and its integer form, edge lengths, angles and convexity) comes
//! from `steinitz_exact`.

mod invariants;
mod search;

use invariants::{candidates, Geometry, Interner, Invariants};
use search::Search;
use steinitz_solid::motion::Motion;
use steinitz_solid::Solid;

/// A rigid motion found between two solids.
#[derive(Clone, Debug)]
pub struct Congruence {
    /// `vertex_map[v]` is the vertex of `b` that vertex `v` of `a` goes to.
    pub vertex_map: Vec<usize>,
    /// True for a rotation (determinant `+1`), false for a mirror motion
    /// (determinant `−1`).
    pub proper: bool,
    /// The linear part, row major, as floats (for display): `b = R·a + t`.
    pub rotation: [[f64; 3]; 3],
    /// The translation `t`, as floats (for display).
    pub translation: [f64; 3],
    /// The exact motion mapping `a` onto `b`, checked exactly orthogonal.
    /// Always `Some` for a found congruence: both solids have rational
    /// vertices spanning space, so the motion between them is rational.
    pub exact: Option<Motion>,
}

impl Congruence {
    /// The rotation as an axis (unit vector) and an angle in degrees in
    /// `[0, 180]`, for display. For a mirror motion (`proper` false) this is
    /// the rotation `−R`: the motion is that rotation followed by the point
    /// reflection `x ↦ −x` (then the translation). The axis is arbitrary
    /// (`[0, 0, 1]`) for the identity.
    pub fn axis_angle(&self) -> ([f64; 3], f64) {
        let sign = if self.proper { 1.0 } else { -1.0 };
        let r = self.rotation.map(|row| row.map(|e| sign * e));
        let trace = r[0][0] + r[1][1] + r[2][2];
        let angle = ((trace - 1.0) / 2.0).clamp(-1.0, 1.0).acos();
        let skew = [r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]];
        let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let axis = if norm(skew) > 1e-6 {
            skew.map(|c| c / norm(skew))
        } else if trace > 0.0 {
            [0.0, 0.0, 1.0]
        } else {
            // a half turn: R + I = 2 a aᵀ, take its largest column
            let k = (0..3)
                .max_by(|&i, &j| r[i][i].total_cmp(&r[j][j]))
                .unwrap_or(0);
            let col = [0, 1, 2].map(|i| r[i][k] + if i == k { 1.0 } else { 0.0 });
            col.map(|c| c / norm(col))
        };
        (axis, angle.to_degrees())
    }

    /// A few lines for people: the kind of motion, its axis and angle, the
    /// translation, and the exact matrix and translation as `p/q` strings.
    pub fn describe(&self) -> String {
        let (axis, angle) = self.axis_angle();
        let kind = if self.proper {
            "rotation"
        } else {
            "rotation then point reflection (mirror)"
        };
        let t = self.translation;
        let mut out = format!(
            "{kind} by {angle:.6}° about ({:.6}, {:.6}, {:.6}), then translation ({:.6}, {:.6}, {:.6})",
            axis[0], axis[1], axis[2], t[0], t[1], t[2]
        );
        if let Some(m) = &self.exact {
            let s = steinitz_exact::number::rational_to_string;
            for (row, ti) in m.matrix.iter().zip(&m.translation) {
                out.push_str(&format!(
                    "\n  [{} {} {}] + {}",
                    s(&row[0]),
                    s(&row[1]),
                    s(&row[2]),
                    s(ti)
                ));
            }
        }
        out
    }
}

/// Decides whether `a` and `b` are congruent and returns a motion mapping `a`
/// onto `b`, or `None`.
///
/// With `allow_mirror` false only rotations (determinant `+1`) count; with
/// it true a reflection is accepted as well, but a rotation is preferred
/// when both exist (so `proper` is false only for chiral pairs).
pub fn congruence(a: &Solid, b: &Solid, allow_mirror: bool) -> Option<Congruence> {
    if !same_sizes(a, b) {
        return None;
    }
    let mut interner = Interner::default();
    let ia = Invariants::new(a, &mut interner);
    let ib = Invariants::new(b, &mut interner);
    if !ia.same_counts(&ib, a, b) {
        return None;
    }
    let geometry = Geometry::new(a, &ia);
    let (a0, i0) = ia.anchor(&ib, &geometry)?;
    let mut search = Search::new(a, b, &ia, &ib);
    for &mirror in orientations(allow_mirror) {
        for (b0, j0) in candidates(&ia, &ib, a0, i0) {
            if let Some(found) = search.try_candidate(&geometry, mirror, a0, i0, b0, j0) {
                return Some(found);
            }
            search.reset();
        }
    }
    None
}

/// Whether `a` and `b` have the same combinatorial structure (an
/// isomorphism of their oriented surfaces, faces and holes included;
/// orientation reversing ones too when `allow_mirror`), ignoring geometry.
pub fn combinatorially_equivalent(a: &Solid, b: &Solid, allow_mirror: bool) -> bool {
    if !same_sizes(a, b) {
        return false;
    }
    let mut interner = Interner::default();
    let ia = Invariants::combinatorial(a, &mut interner);
    let ib = Invariants::combinatorial(b, &mut interner);
    if !ia.same_counts(&ib, a, b) {
        return false;
    }
    let mut search = Search::new(a, b, &ia, &ib);
    for &mirror in orientations(allow_mirror) {
        if search.match_all_components(mirror) {
            return true;
        }
        search.reset();
    }
    false
}

/// The number of congruences of `a` onto itself: the order of its symmetry
/// group (rotations only, or rotations and reflections with `allow_mirror`).
pub fn symmetry_count(a: &Solid, allow_mirror: bool) -> usize {
    let mut interner = Interner::default();
    let ia = Invariants::new(a, &mut interner);
    let geometry = Geometry::new(a, &ia);
    let Some((a0, i0)) = ia.anchor(&ia, &geometry) else {
        return 0;
    };
    let mut search = Search::new(a, a, &ia, &ia);
    let mut count = 0;
    for &mirror in orientations(allow_mirror) {
        for (b0, j0) in candidates(&ia, &ia, a0, i0) {
            if search
                .try_candidate(&geometry, mirror, a0, i0, b0, j0)
                .is_some()
            {
                count += 1;
            }
            search.reset();
        }
    }
    count
}

/// Same numbers of vertices, edges, faces, inner loops and shells.
pub(super) fn same_sizes(a: &Solid, b: &Solid) -> bool {
    a.vertices().len() == b.vertices().len()
        && a.edges().len() == b.edges().len()
        && a.faces().len() == b.faces().len()
        && a.inner_loops() == b.inner_loops()
        && a.shells().len() == b.shells().len()
}

fn orientations(allow_mirror: bool) -> &'static [bool] {
    if allow_mirror {
        &[false, true]
    } else {
        &[false]
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use steinitz_exact::number::parse_rational;
    use steinitz_exact::{Point, Rational};
    use steinitz_solid::motion::ApplyToSolid;
    use steinitz_solid::primitives::cuboid;

    fn q(s: &str) -> Rational {
        parse_rational(s).unwrap()
    }

    fn unit_box(hi: [&str; 3]) -> Solid {
        cuboid([q("0"), q("0"), q("0")], hi.map(q)).unwrap()
    }

    /// A tetrahedron with six different edge lengths: no symmetry.
    fn scalene_tetrahedron() -> Solid {
        let pts = [(0, 0, 0), (1, 0, 0), (0, 2, 0), (0, 0, 3)]
            .map(|(x, y, z)| Point::from_ints(x, y, z))
            .to_vec();
        let faces = vec![vec![0, 2, 1], vec![0, 1, 3], vec![0, 3, 2], vec![1, 2, 3]];
        let soup = steinitz_solid::Soup::new(pts, faces);
        steinitz_solid::build_solid(&soup, &Default::default())
            .unwrap()
            .0
    }

    #[test]
    fn quarter_and_half_turns_are_reported_with_axis_and_angle() {
        let a = scalene_tetrahedron();
        assert_eq!(symmetry_count(&a, true), 1);
        let m = Motion::from_quaternion([q("1"), q("0"), q("0"), q("1")]).unwrap();
        let c = congruence(&a, &m.apply_to_solid(&a).unwrap(), false).unwrap();
        assert_eq!(c.exact.as_ref(), Some(&m));
        let (axis, angle) = c.axis_angle();
        assert!((angle - 90.0).abs() < 1e-9, "{angle}");
        assert!((axis[2] - 1.0).abs() < 1e-9, "{axis:?}");
        let h = Motion::from_quaternion([q("0"), q("1"), q("0"), q("0")]).unwrap();
        let c = congruence(&a, &h.apply_to_solid(&a).unwrap(), false).unwrap();
        let (axis, angle) = c.axis_angle();
        assert!((angle - 180.0).abs() < 1e-9, "{angle}");
        assert!((axis[0].abs() - 1.0).abs() < 1e-9, "{axis:?}");
        // mirrored in the plane z = 0: −R is the half turn about z
        let mut flip = Motion::identity();
        flip.matrix[2][2] = q("-1");
        let c = congruence(&a, &flip.apply_to_solid(&a).unwrap(), true).unwrap();
        assert!(!c.proper);
        let (axis, angle) = c.axis_angle();
        assert!((angle - 180.0).abs() < 1e-9, "{angle}");
        assert!((axis[2].abs() - 1.0).abs() < 1e-9, "{axis:?}");
        assert!(congruence(&a, &flip.apply_to_solid(&a).unwrap(), false).is_none());
        let text = c.describe();
        assert!(text.starts_with("rotation then point reflection"), "{text}");
        assert!(text.contains("180.000000°"), "{text}");
        assert!(text.contains("[1 0 0] + 0"), "{text}");
        assert!(text.contains("[0 0 -1] + 0"), "{text}");
    }

    #[test]
    fn different_sizes_are_rejected_before_any_work() {
        let a = unit_box(["1", "1", "1"]);
        let b = unit_box(["1", "1", "2"]);
        assert!(congruence(&a, &b, true).is_none());
        assert!(combinatorially_equivalent(&a, &b, false));
        assert_eq!(symmetry_count(&b, true), 16);
    }
}
