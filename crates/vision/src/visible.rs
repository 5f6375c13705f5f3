//! The model edges a camera sees: predicted image lines of a candidate.
//!
//! An edge of the solid lies between two faces of different planes (the
//! solid's canonical form merged coplanar neighbours, so that is every edge;
//! the edges of the face resting on the pad are its contour against the
//! pad). A face is *front* when the camera centre lies strictly on its outer
//! side. That is decided exactly: the camera centre is mapped into model
//! coordinates in `f64`, each coordinate is read as its exact dyadic
//! rational, and [`steinitz_exact::side`] gives the sign against the face's
//! exact plane. The set of front faces is constant on each cell of the
//! arrangement of the face planes, and these cells are the cells of the
//! solid's aspect graph (for a convex solid every cell outside it is one
//! aspect, and neighbouring cells differ by one face plane crossed); the
//! decision therefore names the aspect whose cell holds the camera centre,
//! and a centre on a face plane sees that face edge-on, as not front.
//!
//! For a convex solid the visible edges are exactly the edges with at least
//! one front face, each seen whole (nothing but the solid itself could hide
//! it, and a front face of a convex solid is not hidden by the rest). An
//! edge with one front face and one other face is on the silhouette. For
//! any other solid each edge with a front face is sampled along its image,
//! one sample a pixel by default, against the z-buffer's face buffer: a
//! sample is seen when a sample of the buffer within one pixel shows one of
//! the edge's two faces. Runs of seen samples become the visible parts.

use crate::camera::Camera;
use crate::motion::{Placed, V3};
use crate::render::{face_buffer, FaceIdBuffer};
use steinitz_base::vec3;
use steinitz_exact::number::rational_from_f64;
use steinitz_exact::{edge_convexity, side, Point, Side, Sign};
use steinitz_solid::Solid;

/// The visible part of a model edge, in the image and in the pad frame.
#[derive(Debug, Clone, PartialEq)]
pub struct VisibleEdge {
    /// The edge of the solid.
    pub edge: usize,
    /// Its two faces.
    pub faces: [usize; 2],
    /// The ends of the whole edge, pad frame.
    pub line: [V3; 2],
    /// The ends of the visible part, pad frame.
    pub pad: [V3; 2],
    /// The ends of the visible part in the image `(u, v)`.
    pub image: [[f64; 2]; 2],
    /// Exactly one of the two faces is front: the edge is on the outline.
    pub silhouette: bool,
}

impl VisibleEdge {
    /// Length of the visible part in the image, pixels.
    pub fn image_length(&self) -> f64 {
        let [a, b] = self.image;
        (b[0] - a[0]).hypot(b[1] - a[1])
    }
}

/// How edges of non-convex solids are sampled.
#[derive(Debug, Clone, PartialEq)]
pub struct VisibilityOptions {
    /// Distance between samples along an edge's image, pixels.
    pub sample_px: f64,
    /// Visible parts shorter than this (pixels) are dropped.
    pub min_length_px: f64,
    /// Samples per pixel of the face buffer.
    pub buffer_scale: u32,
    /// How near (pixels) a sample of one of the edge's faces must be.
    pub radius_px: f64,
    /// Sample even a convex solid (to compare both ways).
    pub always_sample: bool,
}

impl Default for VisibilityOptions {
    fn default() -> Self {
        VisibilityOptions {
            sample_px: 1.0,
            min_length_px: 2.0,
            buffer_scale: 2,
            radius_px: 1.0,
            always_sample: false,
        }
    }
}

/// The camera centre in model coordinates as an exact point (each `f64`
/// coordinate read exactly); `None` when it is not finite.
pub fn centre_in_model(camera: &Camera, placed: &Placed) -> Option<Point> {
    let c = placed.motion.apply_inverse(camera.centre());
    let [x, y, z] = c.map(rational_from_f64);
    Some(Point::from_rationals(&[x?, y?, z?]))
}

/// For each face, whether the exact camera centre lies strictly outside its
/// plane (the face is front); all false for a camera centre that is not
/// finite.
pub fn front_faces(camera: &Camera, placed: &Placed) -> Vec<bool> {
    let Some(c) = centre_in_model(camera, placed) else {
        return vec![false; placed.solid.faces().len()];
    };
    placed
        .solid
        .faces()
        .iter()
        .map(|f| side(&f.plane, &c) == Side::Above)
        .collect()
}

/// Whether the solid is convex, exactly: one shell and no edge reflex or
/// flat (a closed connected surface that is locally convex everywhere
/// bounds a convex solid).
pub fn is_convex(solid: &Solid) -> bool {
    if solid.shells().len() != 1 {
        return false;
    }
    solid.edges().iter().all(|e| {
        let [a, b] = e.vertices;
        let [f, g] = e.faces;
        // the face whose boundary runs a → b comes first
        let forward = solid.faces()[f].directed_edges().any(|d| d == (a, b));
        let (first, second) = if forward { (f, g) } else { (g, f) };
        edge_convexity(
            &solid.faces()[first].plane,
            &solid.faces()[second].plane,
            &solid.vertices()[a],
            &solid.vertices()[b],
        ) == Sign::Positive
    })
}

/// The camera-frame part of the segment `a → b` (pad frame) with `z ≥ near`,
/// as parameters `s0 ≤ s1` in `[0, 1]`.
fn clip_depth(camera: &Camera, a: V3, b: V3, near: f64) -> Option<(f64, f64)> {
    let (za, zb) = (camera.to_camera(a)[2], camera.to_camera(b)[2]);
    let (mut s0, mut s1) = (0.0_f64, 1.0_f64);
    if za < near && zb < near {
        return None;
    }
    if za < near {
        s0 = (near - za) / (zb - za);
    } else if zb < near {
        s1 = (near - za) / (zb - za);
    }
    Some((s0, s1))
}

fn lerp(a: V3, b: V3, s: f64) -> V3 {
    vec3::add(a, vec3::scale(vec3::sub(b, a), s))
}

/// Image parameters `[τ0, τ1]` of the part of the image segment `p → q`
/// inside the image (Liang–Barsky).
fn clip_image(camera: &Camera, p: [f64; 2], q: [f64; 2]) -> Option<(f64, f64)> {
    let d = [q[0] - p[0], q[1] - p[1]];
    let lo = [-0.5, -0.5];
    let hi = [
        f64::from(camera.width) - 0.5,
        f64::from(camera.height) - 0.5,
    ];
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for k in 0..2 {
        for (num, den) in [(p[k] - lo[k], -d[k]), (hi[k] - p[k], d[k])] {
            if den == 0.0 {
                if num < 0.0 {
                    return None;
                }
            } else {
                let r = num / den;
                if den < 0.0 {
                    t0 = t0.max(r);
                } else {
                    t1 = t1.min(r);
                }
            }
        }
    }
    (t0 < t1).then_some((t0, t1))
}

/// The 3D parameter of the point at image parameter `tau` between points at
/// camera depths `za` and `zb` (`1/z` is linear in the image).
fn depth_parameter(tau: f64, za: f64, zb: f64) -> f64 {
    tau * za / ((1.0 - tau) * zb + tau * za)
}

/// The edges between faces of different planes with at least one front
/// face, each with its faces and whether it is on the outline.
fn candidate_edges(placed: &Placed, front: &[bool]) -> Vec<(usize, [usize; 2], bool)> {
    let solid = placed.solid;
    solid
        .edges()
        .iter()
        .enumerate()
        .filter_map(|(i, e)| {
            let [f, g] = e.faces;
            let planes_differ = solid.faces()[f].plane != solid.faces()[g].plane;
            (planes_differ && (front[f] || front[g])).then_some((i, e.faces, front[f] != front[g]))
        })
        .collect()
}

/// The model edges the camera sees (see the module documentation): exactly
/// by the front-face test for a convex solid, by sampling against a z-buffer
/// otherwise. Parts outside the image are cut off.
pub fn visible_edges(
    camera: &Camera,
    placed: &Placed,
    opts: &VisibilityOptions,
) -> Vec<VisibleEdge> {
    if !opts.always_sample && is_convex(placed.solid) {
        let front = front_faces(camera, placed);
        return candidate_edges(placed, &front)
            .into_iter()
            .filter_map(|(edge, faces, silhouette)| {
                let [a, b] = edge_ends(placed, edge);
                whole_part(camera, a, b)
                    .map(|(pa, pb)| make(camera, edge, faces, [a, b], pa, pb, silhouette))
            })
            .filter(|e| e.image_length() >= opts.min_length_px)
            .collect();
    }
    let buffer = face_buffer(camera, placed, opts.buffer_scale);
    visible_edges_in(camera, placed, &buffer, opts)
}

fn edge_ends(placed: &Placed, edge: usize) -> [V3; 2] {
    let [a, b] = placed.solid.edges()[edge].vertices;
    [placed.vertices[a], placed.vertices[b]]
}

/// The part of the pad segment `a → b` in front of the camera and inside the
/// image, as its two pad-frame ends.
fn whole_part(camera: &Camera, a: V3, b: V3) -> Option<(V3, V3)> {
    let (s0, s1) = clip_depth(camera, a, b, 1e-3)?;
    let (a, b) = (lerp(a, b, s0), lerp(a, b, s1));
    let (ca, cb) = (camera.to_camera(a), camera.to_camera(b));
    let (p, q) = (camera.project_camera(ca)?, camera.project_camera(cb)?);
    let (t0, t1) = clip_image(camera, p, q)?;
    let s = |t| depth_parameter(t, ca[2], cb[2]);
    Some((lerp(a, b, s(t0)), lerp(a, b, s(t1))))
}

fn make(
    camera: &Camera,
    edge: usize,
    faces: [usize; 2],
    line: [V3; 2],
    pa: V3,
    pb: V3,
    silhouette: bool,
) -> VisibleEdge {
    let project = |p: V3| camera.project(p).unwrap_or([f64::NAN; 2]);
    VisibleEdge {
        edge,
        faces,
        line,
        pad: [pa, pb],
        image: [project(pa), project(pb)],
        silhouette,
    }
}

/// The visible parts of the edges found by sampling against `buffer`, a face
/// buffer of this camera and placed solid.
pub fn visible_edges_in(
    camera: &Camera,
    placed: &Placed,
    buffer: &FaceIdBuffer,
    opts: &VisibilityOptions,
) -> Vec<VisibleEdge> {
    let front = front_faces(camera, placed);
    let mut out = Vec::new();
    for (edge, faces, silhouette) in candidate_edges(placed, &front) {
        let line = edge_ends(placed, edge);
        let Some((a, b)) = whole_part(camera, line[0], line[1]) else {
            continue;
        };
        let (ca, cb) = (camera.to_camera(a), camera.to_camera(b));
        let (Some(p), Some(q)) = (camera.project_camera(ca), camera.project_camera(cb)) else {
            continue;
        };
        let length = (q[0] - p[0]).hypot(q[1] - p[1]);
        let n = ((length / opts.sample_px.max(1e-3)).ceil() as usize).max(1);
        let seen: Vec<bool> = (0..=n)
            .map(|k| {
                let t = k as f64 / n as f64;
                let uv = [p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])];
                buffer.any_near(uv, opts.radius_px, &faces)
            })
            .collect();
        let mut k = 0;
        while k <= n {
            if !seen[k] {
                k += 1;
                continue;
            }
            let start = k;
            while k < n && seen[k + 1] {
                k += 1;
            }
            let (t0, t1) = (start as f64 / n as f64, k as f64 / n as f64);
            if (t1 - t0) * length >= opts.min_length_px {
                let s = |t| depth_parameter(t, ca[2], cb[2]);
                out.push(make(
                    camera,
                    edge,
                    faces,
                    line,
                    lerp(a, b, s(t0)),
                    lerp(a, b, s(t1)),
                    silhouette,
                ));
            }
            k += 1;
        }
    }
    out
}
