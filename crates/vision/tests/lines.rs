//! Segments extracted from rendered images lie on the predicted visible
//! edges to 1.5 px, and cover them.

mod common;

use common::{box_solid, coverage, scaled, stray};
use steinitz_exact::Rational;
use steinitz_solid::{primitives, Solid};
use steinitz_vision::render::{read_view, write_view};
use steinitz_vision::visible::VisibleEdge;
use steinitz_vision::*;

/// Renders the scene, extracts segments and checks them against the
/// predicted visible edges; returns how many segments were found.
fn check_scene(
    name: &str,
    solid: &Solid,
    motion: RigidMotion,
    camera: &Camera,
    opts: &RenderOptions,
) -> usize {
    let placed = Placed::new(solid, motion).unwrap();
    let rendering = render(camera, &placed, opts);
    let predicted = visible_edges(camera, &placed, &VisibilityOptions::default());
    let segments = extract_segments(&rendering.image, &LineOptions::default());
    assert!(!segments.is_empty(), "{name}: no segments");
    for s in &segments {
        let off = stray(s, &predicted);
        assert!(
            off <= 1.5,
            "{name}: segment {s:?} strays {off:.2} px from the predicted edges"
        );
    }
    let front_faces = steinitz_vision::visible::front_faces(camera, &placed);
    // an edge between two faces of (nearly) one gray is no line in the image
    let contrast = |e: &VisibleEdge| {
        let [f, g] = e.faces.map(|f| render::face_gray(placed.normals[f], opts));
        let pad = f64::from(opts.pad_gray);
        if e.silhouette {
            let front = if front_faces[e.faces[0]] { f } else { g };
            (front - pad).abs()
        } else {
            (f - g).abs()
        }
    };
    // every line with contrast is mostly found; parts of edges in narrow
    // wedges, a few pixels from a neighbour, may be lost to the blur
    let (mut total, mut covered) = (0.0, 0.0);
    for e in predicted
        .iter()
        .filter(|e| e.image_length() >= 15.0 && contrast(e) >= 20.0)
    {
        let c = coverage(e, &segments, 1.5);
        assert!(
            c >= 0.4,
            "{name}: edge {} ({:.0} px) covered {c:.2}",
            e.edge,
            e.image_length()
        );
        total += e.image_length();
        covered += c * e.image_length();
    }
    assert!(
        covered >= 0.85 * total,
        "{name}: {covered:.0} of {total:.0} px covered"
    );
    segments.len()
}

#[test]
fn box_edges_are_found_from_many_views() {
    let solid = box_solid(20, 10);
    let target = [150.0, 100.0, 5.0];
    for (k, (el, az)) in [
        (50.0, 200.0),
        (35.0, 30.0),
        (65.0, 120.0),
        (80.0, 300.0),
        (25.0, 250.0),
    ]
    .into_iter()
    .enumerate()
    {
        let camera = Camera::look_at(target, 250.0, el, az, (640, 480), 900.0);
        let motion = RigidMotion::on_pad(0.3 + 0.5 * k as f64, [150.0, 100.0, 0.0]);
        let found = check_scene(
            &format!("box view {k}"),
            &solid,
            motion,
            &camera,
            &RenderOptions::default(),
        );
        assert!(found >= 4, "box view {k}: {found} segments");
    }
}

#[test]
fn noise_and_a_textured_pad_do_not_move_the_lines() {
    let solid = box_solid(30, 15);
    let camera = Camera::look_at([120.0, 90.0, 5.0], 300.0, 45.0, 60.0, (640, 480), 800.0);
    let motion = RigidMotion::on_pad(0.4, [120.0, 90.0, 0.0]);
    let noisy = RenderOptions {
        noise_sigma: 3.0,
        seed: 7,
        ..RenderOptions::default()
    };
    check_scene("noisy box", &solid, motion, &camera, &noisy);
    let textured = RenderOptions {
        pad_texture_mm: Some(25.0),
        texture_contrast: 3,
        ..RenderOptions::default()
    };
    let placed = Placed::new(&solid, motion).unwrap();
    let image = render(&camera, &placed, &textured).image;
    let predicted = visible_edges(&camera, &placed, &VisibilityOptions::default());
    // the faint checkerboard is below Canny's thresholds: only the box's lines
    for s in extract_segments(&image, &LineOptions::default()) {
        let off = stray(&s, &predicted);
        assert!(off <= 1.5, "textured: {s:?} strays {off:.2} px");
    }
}

#[test]
fn frustum_and_prism_edges_are_found() {
    let q = Rational::from;
    let frustum = primitives::frustum(6, q(25), q(14), q(20)).unwrap();
    let camera = Camera::look_at([100.0, 100.0, 8.0], 320.0, 40.0, 15.0, (640, 480), 800.0);
    check_scene(
        "frustum",
        &frustum,
        RigidMotion::on_pad(0.2, [100.0, 100.0, 0.0]),
        &camera,
        &RenderOptions::default(),
    );
    let prism = primitives::prism(5, q(20), q(12)).unwrap();
    check_scene(
        "prism",
        &prism,
        RigidMotion::on_pad(1.0, [100.0, 100.0, 0.0]),
        &camera,
        &RenderOptions::default(),
    );
}

#[test]
fn polymake_solids_edges_are_found() {
    let Some(dir) = steinitz_testkit::data_dir("polymake_solids_edges_are_found") else {
        return;
    };
    for (name, scale) in [("cube", 10), ("dodecahedron", 12), ("johnson01", 10)] {
        let path = dir.join("convex").join(format!("{name}.off"));
        let loaded = steinitz_files::load(&path, &steinitz_files::LoadOptions::default()).unwrap();
        let solid = scaled(&loaded.solid, scale);
        // floating above the pad, centred over (100, 100)
        let motion = RigidMotion {
            rotation: steinitz_vision::motion::axis_angle([1.0, 2.0, 0.5], 0.4),
            translation: [100.0, 100.0, 30.0],
        };
        let camera = Camera::look_at([100.0, 100.0, 30.0], 300.0, 50.0, 40.0, (640, 480), 800.0);
        check_scene(name, &solid, motion, &camera, &RenderOptions::default());
    }
}

#[test]
fn views_written_to_files_read_back_the_same() {
    let solid = box_solid(20, 10);
    let camera = Camera::look_at([150.0, 100.0, 5.0], 250.0, 50.0, 20.0, (320, 240), 450.0);
    let placed = Placed::new(&solid, RigidMotion::on_pad(0.5, [150.0, 100.0, 0.0])).unwrap();
    let image = render(&camera, &placed, &RenderOptions::default()).image;
    let dir = steinitz_testkit::scratch("vision-views");
    let path = dir.join("box.png");
    write_view(&path, &image, &camera).unwrap();
    assert!(dir.join("box.json").exists());
    let (back, cam) = read_view(&path).unwrap();
    // serde_json reads decimals to within one unit in the last place
    assert_eq!((cam.width, cam.height), (camera.width, camera.height));
    assert!((cam.centre()[2] - camera.centre()[2]).abs() < 1e-9);
    assert_eq!(back, image);
    assert_eq!(
        extract_segments(&back, &LineOptions::default()),
        extract_segments(&image, &LineOptions::default())
    );

    // a sidecar of another size is refused, naming the image
    let mut other = camera.clone();
    other.width = 640;
    steinitz_vision::camera::write_camera(&dir.join("box.json"), &other).unwrap();
    let e = read_view(&path).unwrap_err().to_string();
    assert!(
        e.contains("box.png") && e.contains("320×240") && e.contains("640×240"),
        "{e}"
    );
    // not a PNG
    std::fs::write(&path, b"not an image").unwrap();
    let e = read_view(&path).unwrap_err().to_string();
    assert!(
        e.starts_with(&format!("{}: cannot read image", path.display())),
        "{e}"
    );
}

#[test]
fn rendering_a_hundred_faces_is_fast() {
    let q = Rational::from;
    let prism = primitives::prism(100, q(40), q(25)).unwrap();
    assert_eq!(prism.faces().len(), 102);
    let camera = Camera::look_at([100.0, 100.0, 10.0], 250.0, 45.0, 30.0, (640, 480), 700.0);
    let placed = Placed::new(&prism, RigidMotion::on_pad(0.1, [100.0, 100.0, 0.0])).unwrap();
    let opts = RenderOptions::default();
    let _ = render(&camera, &placed, &opts);
    let start = std::time::Instant::now();
    let rendering = render(&camera, &placed, &opts);
    let took = start.elapsed();
    let covered = rendering
        .faces
        .ids
        .iter()
        .filter(|&&id| id != steinitz_vision::render::NO_FACE)
        .count();
    assert!(
        covered > rendering.faces.ids.len() / 20,
        "the prism fills part of the image"
    );
    eprintln!("640×480, 102 faces, 3×3 samples: {took:?}");
    if !cfg!(debug_assertions) {
        assert!(took.as_millis() < 100, "{took:?}");
    }
}
