//! Predicted visible edges: exact front faces for convex solids, z-buffer
//! sampling for the others, checked against ray casting and against the
//! segments found in rendered images.

mod common;

use common::{box_solid, coverage, stray};
use steinitz_base::vec3;
use steinitz_solid::Solid;
use steinitz_vision::motion::V3;
use steinitz_vision::visible::{front_faces, is_convex, visible_edges, VisibilityOptions};
use steinitz_vision::*;

/// Whether the segment from the camera centre to `p` passes through a
/// triangle of the placed solid before reaching `p` (Möller–Trumbore; hits
/// within `eps` of `p` do not count).
fn hidden(placed: &Placed, c: V3, p: V3, eps: f64) -> bool {
    let d = vec3::sub(p, c);
    let len = vec3::norm(d);
    placed.triangles.iter().any(|&(t, _)| {
        let [a, b, q] = t.map(|i| placed.vertices[i]);
        let (e1, e2) = (vec3::sub(b, a), vec3::sub(q, a));
        let h = vec3::cross(d, e2);
        let det = vec3::dot(e1, h);
        if det.abs() < 1e-12 {
            return false;
        }
        let s = vec3::sub(c, a);
        let u = vec3::dot(s, h) / det;
        let qv = vec3::cross(s, e1);
        let v = vec3::dot(d, qv) / det;
        let t = vec3::dot(e2, qv) / det;
        u > 1e-9 && v > 1e-9 && u + v < 1.0 - 1e-9 && t > 1e-6 && t * len < len - eps
    })
}

fn load(name: &str) -> Option<Solid> {
    let dir = steinitz_testkit::data_dir(name)?;
    let path = dir.join("openscad").join(format!("{name}.off"));
    Some(
        steinitz_files::load(&path, &steinitz_files::LoadOptions::default())
            .unwrap()
            .solid,
    )
}

#[test]
fn convex_edges_sampled_agree_with_the_exact_test() {
    let solid = box_solid(30, 12);
    assert!(is_convex(&solid));
    for (el, az) in [(40.0, 20.0), (70.0, 150.0), (25.0, 260.0)] {
        let camera = Camera::look_at([120.0, 80.0, 6.0], 280.0, el, az, (640, 480), 800.0);
        let placed = Placed::new(&solid, RigidMotion::on_pad(0.7, [120.0, 80.0, 0.0])).unwrap();
        let exact = visible_edges(&camera, &placed, &VisibilityOptions::default());
        let sampled = visible_edges(
            &camera,
            &placed,
            &VisibilityOptions {
                always_sample: true,
                ..VisibilityOptions::default()
            },
        );
        let ids = |v: &[VisibleEdge]| {
            let mut e: Vec<usize> = v.iter().map(|e| e.edge).collect();
            e.sort_unstable();
            e
        };
        assert_eq!(ids(&exact), ids(&sampled), "view ({el}, {az})");
        for (a, b) in exact.iter().zip(&sampled) {
            assert!((a.image_length() - b.image_length()).abs() < 2.0);
        }
        // a camera above the pad never sees the face on the pad, but sees the
        // contour along it where a side faces it
        let front = front_faces(&camera, &placed);
        let bottom = solid
            .faces()
            .iter()
            .position(|f| f.plane.normal()[2].to_string() == "-1")
            .unwrap();
        assert!(!front[bottom]);
        assert!(exact.iter().any(|e| e.faces.contains(&bottom)));
    }
}

#[test]
fn the_exact_test_decides_a_camera_on_a_face_plane() {
    // a camera looking along −x from (x, 0, 6), its rotation a signed
    // permutation so the centre is exact in floats
    let solid = box_solid(30, 12);
    let placed = Placed::new(&solid, RigidMotion::IDENTITY).unwrap();
    let at = |x: f64| Camera {
        width: 320,
        height: 240,
        fx: 400.0,
        fy: 400.0,
        cx: 159.5,
        cy: 119.5,
        rotation: [[0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [-1.0, 0.0, 0.0]],
        translation_mm: [0.0, 6.0, x],
    };
    let side = solid
        .faces()
        .iter()
        .position(|f| f.plane.normal()[0].to_string() == "1")
        .unwrap();
    let tiny = 2f64.powi(-40);
    // the centre on the plane x = 15 sees that face edge-on: not front
    assert_eq!(at(15.0).centre(), [15.0, 0.0, 6.0]);
    assert!(!front_faces(&at(15.0), &placed)[side]);
    assert!(front_faces(&at(15.0 + tiny), &placed)[side]);
    assert!(!front_faces(&at(15.0 - tiny), &placed)[side]);
    // exactly one face is front from just outside it
    let count = front_faces(&at(15.0 + tiny), &placed)
        .iter()
        .filter(|&&f| f)
        .count();
    assert_eq!(count, 1);
}

/// Sampled visibility agrees with ray casting away from the ends of the
/// visible parts.
fn check_against_rays(name: &str, solid: &Solid, camera: &Camera) {
    assert!(!is_convex(solid), "{name} is not convex");
    let placed = Placed::new(solid, RigidMotion::on_pad(0.4, [100.0, 100.0, 0.0])).unwrap();
    let visible = visible_edges(camera, &placed, &VisibilityOptions::default());
    let front = front_faces(camera, &placed);
    let c = camera.centre();
    let (mut checked, mut wrong, mut hidden_parts) = (0, 0, 0);
    for (i, e) in solid.edges().iter().enumerate() {
        if !(front[e.faces[0]] || front[e.faces[1]]) {
            continue;
        }
        let [a, b] = e.vertices.map(|v| placed.vertices[v]);
        let n = 200;
        for k in 1..n {
            let p = vec3::add(a, vec3::scale(vec3::sub(b, a), k as f64 / n as f64));
            let Some(uv) = camera.project(p) else {
                continue;
            };
            // the predicted parts of this edge, as image intervals
            let parts: Vec<&VisibleEdge> = visible.iter().filter(|v| v.edge == i).collect();
            let dist = |v: &VisibleEdge| common::point_segment_distance(uv, v.image[0], v.image[1]);
            let near_end = parts.iter().any(|v| {
                let ends = [v.image[0], v.image[1]];
                ends.iter()
                    .any(|q| (q[0] - uv[0]).hypot(q[1] - uv[1]) < 3.0)
            });
            if near_end {
                continue;
            }
            let predicted = parts.iter().any(|v| dist(v) < 0.5);
            let truth = !hidden(&placed, c, p, 0.05);
            checked += 1;
            if predicted != truth {
                wrong += 1;
            }
            if !truth {
                hidden_parts += 1;
            }
        }
    }
    eprintln!(
        "{name}: {wrong} of {checked} samples disagree with ray casting, {hidden_parts} hidden"
    );
    assert!(
        hidden_parts > 0,
        "{name}: the view hides part of a front edge"
    );
    assert!(
        wrong * 100 <= checked,
        "{name}: {wrong} of {checked} samples disagree with ray casting"
    );

    // and the segments found in the image lie on the predicted parts
    let image = render(camera, &placed, &RenderOptions::default()).image;
    let segments = extract_segments(&image, &LineOptions::default());
    for s in &segments {
        let off = stray(s, &visible);
        assert!(off <= 1.5, "{name}: segment {s:?} strays {off:.2} px");
    }
    let long: Vec<&VisibleEdge> = visible.iter().filter(|e| e.image_length() > 20.0).collect();
    let total: f64 = long.iter().map(|e| e.image_length()).sum();
    let covered: f64 = long
        .iter()
        .map(|e| coverage(e, &segments, 1.5) * e.image_length())
        .sum();
    assert!(
        covered > 0.6 * total,
        "{name}: {covered:.0} of {total:.0} px found"
    );
}

#[test]
fn non_convex_visibility_matches_ray_casting() {
    let (Some(steps), Some(box_on_box)) = (load("fig5_steps"), load("fig1_box_on_box")) else {
        return;
    };
    let camera = Camera::look_at([100.0, 100.0, 10.0], 260.0, 30.0, 200.0, (640, 480), 700.0);
    check_against_rays("fig5_steps", &steps, &camera);
    let camera = Camera::look_at([100.0, 100.0, 10.0], 260.0, 25.0, 80.0, (640, 480), 700.0);
    check_against_rays("fig1_box_on_box", &box_on_box, &camera);
}

#[test]
fn edge_plane_duals_follow_from_the_face_duals() {
    use steinitz_vision::dual::{edge_plane_dual, InterpretationPlane};
    let solid = box_solid(20, 10);
    let placed = Placed::new(&solid, RigidMotion::on_pad(0.6, [120.0, 90.0, 0.0])).unwrap();
    let camera = Camera::look_at([120.0, 90.0, 5.0], 250.0, 40.0, 70.0, (640, 480), 800.0);
    // a reference point below the pad, on no face plane
    let o = [117.0, 93.0, -40.0];
    let edges = visible_edges(&camera, &placed, &VisibilityOptions::default());
    assert!(edges.len() >= 6);
    for e in &edges {
        let direct = InterpretationPlane::of_space_segment(&camera, e.pad[0], e.pad[1])
            .unwrap()
            .dual_point(o)
            .unwrap();
        let via = edge_plane_dual(&camera, &placed, e, o).unwrap();
        let scale = vec3::norm(direct);
        assert!(
            vec3::norm(vec3::sub(direct, via)) < 1e-9 * scale,
            "edge {}: {direct:?} {via:?}",
            e.edge
        );
    }
}
