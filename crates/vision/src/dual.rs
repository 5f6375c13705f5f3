//! Interpretation planes and their dual points.
//!
//! An image segment and the camera centre `C` span its *interpretation
//! plane*: the plane through `C` and the back-projected rays of the segment's
//! ends, which holds every space line the segment could be the image of. A
//! model edge `AB` seen by the camera spans the plane through `C`, `A` and
//! `B`. An observed segment is the image of a model edge exactly when the two
//! planes coincide.
//!
//! Planes through `C` have no dual point about `C` itself (polarity sends a
//! plane `n·(x − o) = d` to `n/d`, and `d = 0` there), and no other reference
//! point `o` avoids them all: the planes through both `C` and `o` are the
//! image lines through the image of `o`. So the matching uses the spherical
//! dual about `C`: the plane's unit normal, a point of the sphere determined
//! up to sign, and two planes through `C` are as far apart as the angle
//! between their normals, `acos |n₁·n₂|`. The affine dual about a chosen
//! reference point is there too ([`InterpretationPlane::dual_point`]); it
//! ties the plane to the faces' dual points: the plane through `C` and the
//! edge of faces with dual points `P₁`, `P₂` (about `o`) has the dual point
//! where the dual line `P₁P₂` meets the dual plane of `C`,
//! `{x : (C − o)·x = 1}` ([`edge_plane_dual_from_faces`], and
//! [`edge_plane_dual`] for a visible edge of a placed solid).

use crate::camera::Camera;
use crate::lines::Segment;
use crate::motion::{Placed, V3};
use crate::visible::VisibleEdge;
use steinitz_base::vec3;

/// A plane `normal · x = offset` in the pad frame through the camera centre,
/// `normal` a unit vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InterpretationPlane {
    /// Unit normal, pad frame.
    pub normal: V3,
    /// `normal · C`.
    pub offset: f64,
}

impl InterpretationPlane {
    /// The interpretation plane of the image segment `a → b`; `None` when
    /// its ends coincide.
    pub fn of_image_segment(camera: &Camera, a: [f64; 2], b: [f64; 2]) -> Option<Self> {
        let c = camera.centre();
        let (ra, rb) = (camera.ray(a).direction, camera.ray(b).direction);
        Self::through_centre(c, vec3::cross(ra, rb))
    }

    /// The interpretation plane of an observed segment.
    pub fn of_segment(camera: &Camera, s: &Segment) -> Option<Self> {
        Self::of_image_segment(camera, s.a, s.b)
    }

    /// The plane through the camera centre and the space segment `a → b`
    /// (pad frame); `None` when the three are collinear.
    pub fn of_space_segment(camera: &Camera, a: V3, b: V3) -> Option<Self> {
        let c = camera.centre();
        Self::through_centre(c, vec3::cross(vec3::sub(a, c), vec3::sub(b, c)))
    }

    fn through_centre(c: V3, n: V3) -> Option<Self> {
        let normal = vec3::normalize(n)?;
        Some(InterpretationPlane {
            normal,
            offset: vec3::dot(normal, c),
        })
    }

    /// The spherical dual: the unit normal (`−normal` is the same plane).
    pub fn spherical_dual(&self) -> V3 {
        self.normal
    }

    /// The angle between two planes through the camera centre, radians in
    /// `[0, π/2]`: the distance of their spherical duals, sign ignored.
    pub fn angle_to(&self, other: &InterpretationPlane) -> f64 {
        let c = vec3::dot(self.normal, other.normal).abs();
        // acos loses precision near 1: use the cross product's length too
        let s = vec3::norm(vec3::cross(self.normal, other.normal));
        s.atan2(c)
    }

    /// The dual point about the reference point `o`: the plane is
    /// `n·(x − o) = d` with `d = offset − n·o`, and its dual `n / d`; `None`
    /// when the plane passes through `o` (to rounding).
    pub fn dual_point(&self, o: V3) -> Option<V3> {
        let d = self.offset - vec3::dot(self.normal, o);
        (d.abs() > 1e-12 * (1.0 + self.offset.abs())).then(|| vec3::scale(self.normal, 1.0 / d))
    }
}

/// The dual point about `o` of a plane `normal · x = offset` (any normal
/// length), `None` when it passes through `o`.
pub fn plane_dual_point(normal: V3, offset: f64, o: V3) -> Option<V3> {
    let d = offset - vec3::dot(normal, o);
    (d != 0.0).then(|| vec3::scale(normal, 1.0 / d))
}

/// The dual point of the plane through the camera centre `c` and the edge of
/// the faces whose dual points about `o` are `p1` and `p2`: the point of the
/// dual line `p1 p2` on the dual plane of `c`, `(c − o)·x = 1`. `None` when
/// the line lies parallel to that plane (the plane then passes through `o`).
pub fn edge_plane_dual_from_faces(p1: V3, p2: V3, c: V3, o: V3) -> Option<V3> {
    let c = vec3::sub(c, o);
    let d = vec3::sub(p2, p1);
    let den = vec3::dot(c, d);
    if den == 0.0 {
        return None;
    }
    let s = (1.0 - vec3::dot(c, p1)) / den;
    Some(vec3::add(p1, vec3::scale(d, s)))
}

/// A face's plane in the pad frame, `normal · x = offset` with `normal` a
/// unit vector: the exact model plane, placed by the candidate's motion.
pub fn placed_face_plane(placed: &Placed, face: usize) -> (V3, f64) {
    let [a, b, c, d] = placed.solid.faces()[face].plane.to_f64_unit();
    let normal = placed.motion.apply_direction([a, b, c]);
    (normal, d + vec3::dot(normal, placed.motion.translation))
}

/// The dual point about `o` of the interpretation plane of a visible edge,
/// from the dual points of its two faces (see the module documentation);
/// `None` when a face plane or the interpretation plane passes through `o`.
pub fn edge_plane_dual(camera: &Camera, placed: &Placed, edge: &VisibleEdge, o: V3) -> Option<V3> {
    let [p1, p2] = edge.faces.map(|f| {
        let (n, d) = placed_face_plane(placed, f);
        plane_dual_point(n, d, o)
    });
    edge_plane_dual_from_faces(p1?, p2?, camera.centre(), o)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn image_and_space_planes_agree() {
        let cam = Camera::look_at([100.0, 80.0, 0.0], 300.0, 50.0, 30.0, (640, 480), 700.0);
        let (a, b) = ([90.0, 70.0, 0.0], [110.0, 75.0, 12.0]);
        let pa = cam.project(a).unwrap();
        let pb = cam.project(b).unwrap();
        let img = InterpretationPlane::of_image_segment(&cam, pa, pb).unwrap();
        let space = InterpretationPlane::of_space_segment(&cam, a, b).unwrap();
        assert!(img.angle_to(&space) < 1e-9);
        // both hold the edge and the centre
        for p in [a, b, cam.centre()] {
            assert!((vec3::dot(img.normal, p) - img.offset).abs() < 1e-9);
        }
        // reversed ends: the same plane, the opposite normal
        let rev = InterpretationPlane::of_image_segment(&cam, pb, pa).unwrap();
        assert!(rev.angle_to(&img) < 1e-9);
        // a segment one pixel off is about 1/f away
        let off =
            InterpretationPlane::of_image_segment(&cam, [pa[0], pa[1] + 1.0], [pb[0], pb[1] + 1.0])
                .unwrap();
        let angle = off.angle_to(&img);
        assert!(angle > 0.3 / 700.0 && angle < 1.5 / 700.0, "{angle}");
    }

    #[test]
    fn the_edge_plane_dual_lies_on_the_faces_dual_line() {
        // the edge of the planes x = 10 (face 1) and y = 20 (face 2)
        let cam = Camera::look_at([0.0, 0.0, 0.0], 300.0, 50.0, 30.0, (640, 480), 700.0);
        let o = [1.0, 2.0, -5.0];
        let p1 = plane_dual_point([1.0, 0.0, 0.0], 10.0, o).unwrap();
        let p2 = plane_dual_point([0.0, 1.0, 0.0], 20.0, o).unwrap();
        let (a, b) = ([10.0, 20.0, 0.0], [10.0, 20.0, 15.0]);
        let direct = InterpretationPlane::of_space_segment(&cam, a, b)
            .unwrap()
            .dual_point(o)
            .unwrap();
        let via = edge_plane_dual_from_faces(p1, p2, cam.centre(), o).unwrap();
        for i in 0..3 {
            assert!(
                (direct[i] - via[i]).abs() < 1e-12 * (1.0 + direct[i].abs()),
                "{direct:?} {via:?}"
            );
        }
    }
}
