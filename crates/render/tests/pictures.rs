//! Pictures of hand-built solids: sizes, edge visibility, holes, SVG structure, labels, dual images.

mod common;

use common::{cosine, decode, eye, lum, svg_faces, svg_segments};
use steinitz_render::samples;
use steinitz_render::*;

fn small_view() -> View {
    View {
        width: 400,
        height: 300,
        ..View::default()
    }
}

/// Points along the middle part (`t` in 0.3..0.7) of the projected segment, one per pixel.
fn along(view: &View, mesh: &RenderMesh, a: [f64; 3], b: [f64; 3]) -> Vec<[f64; 2]> {
    let pa = picture_position(mesh, view, a).unwrap();
    let pb = picture_position(mesh, view, b).unwrap();
    let len = ((pb[0] - pa[0]).powi(2) + (pb[1] - pa[1]).powi(2)).sqrt();
    let n = (len * 0.4).ceil() as usize;
    (0..=n)
        .map(|k| {
            let t = 0.3 + 0.4 * k as f64 / n as f64;
            [pa[0] + t * (pb[0] - pa[0]), pa[1] + t * (pb[1] - pa[1])]
        })
        .collect()
}

#[test]
fn png_has_the_requested_size() {
    for (w, h) in [(400, 300), (123, 457), (16, 16)] {
        let view = View {
            width: w,
            height: h,
            title: Some("Size".into()),
            ..View::default()
        };
        let pic = decode(&render_png(&samples::cube(), &view).unwrap());
        assert_eq!((pic.width, pic.height), (w, h));
        let dual = samples::dual_image(&samples::icosahedron());
        let pic = decode(&render_dual_png(&dual, &view).unwrap());
        assert_eq!((pic.width, pic.height), (w, h));
    }
    let view = View {
        width: 1000,
        height: 500,
        ..View::default()
    };
    let ico = samples::icosahedron();
    let pic = decode(&render_pair_png(&ico, &samples::dual_image(&ico), &view).unwrap());
    assert_eq!((pic.width, pic.height), (1000, 500));
    // Both halves are drawn on.
    assert!(pic.non_white_in_columns(0, 480) > 20_000);
    assert!(pic.non_white_in_columns(520, 1000) > 20_000);
}

#[test]
fn hidden_cube_edge_is_dashed_or_absent_and_visible_edge_is_solid() {
    let cube = samples::cube();
    let view = small_view();
    // Default view: the eye is towards (+x, -y, +z), so the vertex (-1, 1, -1) is the hidden one.
    let d = eye(view.azimuth_deg, view.elevation_deg);
    assert!(cosine([-1.0, 1.0, -1.0], d) < -0.9);
    let hidden = along(&view, &cube, [-1.0, 1.0, -1.0], [1.0, 1.0, -1.0]);
    let visible = along(&view, &cube, [1.0, -1.0, 1.0], [1.0, 1.0, 1.0]);

    let dashed = decode(&render_png(&cube, &view).unwrap());
    let removed_view = View {
        hidden_edges: HiddenEdges::Removed,
        ..view.clone()
    };
    let removed = decode(&render_png(&cube, &removed_view).unwrap());
    let hidden_ends = [[0, 1], [3, 0], [0, 7]];
    let visible_only = RenderMesh {
        edges: cube
            .edges
            .iter()
            .copied()
            .filter(|e| !hidden_ends.contains(e))
            .collect(),
        ..cube.clone()
    };
    assert_eq!(visible_only.edges.len(), 9);
    let reference = decode(&render_png(&visible_only, &view).unwrap());
    let faces_only = decode(
        &render_png(
            &RenderMesh {
                edges: Vec::new(),
                ..cube.clone()
            },
            &view,
        )
        .unwrap(),
    );

    // Removed: the three hidden edges leave no trace at all, anywhere.
    assert!(
        removed.rgba == reference.rgba,
        "hidden edges drawn although removed"
    );
    // Dashed: some pixels darker (dashes), some untouched (gaps), none as dark as a visible edge.
    let darker = hidden
        .iter()
        .filter(|p| lum(dashed.at(**p)) < lum(reference.at(**p)) - 12.0)
        .count();
    let untouched = hidden
        .iter()
        .filter(|p| dashed.at(**p) == reference.at(**p))
        .count();
    assert!(
        darker >= hidden.len() / 4,
        "{darker} dash pixels of {}",
        hidden.len()
    );
    assert!(
        untouched >= hidden.len() / 8,
        "{untouched} gap pixels of {}",
        hidden.len()
    );
    assert!(hidden
        .iter()
        .filter(|p| reference.at(**p) == faces_only.at(**p))
        .all(|p| lum(dashed.at(*p)) > 90.0));
    // Visible: dark all along, on a light face.
    let darkest = |pic: &common::Picture, p: [f64; 2]| {
        (-1..=1)
            .flat_map(|dy| (-1..=1).map(move |dx| [p[0] + dx as f64, p[1] + dy as f64]))
            .map(|q| lum(pic.at(q)))
            .fold(f64::INFINITY, f64::min)
    };
    for p in &visible {
        assert!(
            darkest(&dashed, *p) < 70.0,
            "visible edge light at {p:?}: {:?}",
            dashed.at(*p)
        );
        assert!(lum(faces_only.at(*p)) > 110.0);
    }
}

#[test]
fn svg_of_cube_has_three_faces_three_hidden_and_nine_visible_edges() {
    let cube = samples::cube();
    let svg = render_svg(&cube, &small_view()).unwrap();
    // Faces 1 (top), 2 (normal -y), 3 (normal +x) face the default eye.
    assert_eq!(svg_faces(&svg), vec![1, 2, 3]);
    assert_eq!(svg_segments(&svg, "hidden-edges"), 3);
    assert_eq!(svg_segments(&svg, "visible-edges"), 9);
    let removed = View {
        hidden_edges: HiddenEdges::Removed,
        ..small_view()
    };
    let svg = render_svg(&cube, &removed).unwrap();
    assert_eq!(svg_segments(&svg, "hidden-edges"), 0);
    assert_eq!(svg_segments(&svg, "visible-edges"), 9);
}

#[test]
fn perspective_changes_the_picture_but_not_what_is_seen() {
    let cube = samples::cube();
    let ortho = small_view();
    let persp = View {
        perspective: true,
        ..small_view()
    };
    let a = render_png(&cube, &ortho).unwrap();
    let b = render_png(&cube, &persp).unwrap();
    assert_ne!(a, b);
    let svg = render_svg(&cube, &persp).unwrap();
    assert_eq!(svg_faces(&svg), vec![1, 2, 3]);
    assert_eq!(svg_segments(&svg, "visible-edges"), 9);
}

#[test]
fn through_hole_shows_background_from_above_and_walls_from_the_side() {
    let slab = samples::box_with_hole();
    let top_view = View {
        azimuth_deg: -90.0,
        elevation_deg: 90.0,
        ..small_view()
    };
    let pic = decode(&render_png(&slab, &top_view).unwrap());
    let centre = picture_position(&slab, &top_view, [0.0, 0.0, 0.5]).unwrap();
    assert_eq!(pic.at(centre), [255, 255, 255], "the hole is filled");
    let on_top = picture_position(&slab, &top_view, [1.05, 0.0, 0.5]).unwrap();
    assert!(lum(pic.at(on_top)) < 245.0, "the top face is missing");
    // Oblique: through the hole one sees a wall (another shade) or background, not the top face.
    let view = small_view();
    let pic = decode(&render_png(&slab, &view).unwrap());
    let top = pic.at(picture_position(&slab, &view, [1.05, 0.0, 0.5]).unwrap());
    let hole = pic.at(picture_position(&slab, &view, [0.0, 0.0, 0.5]).unwrap());
    let diff = (0..3)
        .map(|k| (top[k] as i32 - hole[k] as i32).abs())
        .max()
        .unwrap();
    assert!(
        diff > 8,
        "hole centre {hole:?} looks like the top face {top:?}"
    );
    // The SVG shows the top face with its hole as one path with two sub-paths.
    let svg = render_svg(&slab, &view).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let top_path = doc
        .descendants()
        .find(|n| n.attribute("data-face") == Some("1"))
        .expect("top face drawn");
    assert_eq!(top_path.attribute("d").unwrap().matches('M').count(), 2);
    assert_eq!(top_path.attribute("fill-rule"), Some("evenodd"));
}

#[test]
fn pocket_floor_is_seen_through_the_inner_loop() {
    let mut pocket = samples::box_with_pocket();
    let floor = pocket.faces.len() - 1;
    pocket.faces[floor].color = Some([220, 40, 40]);
    let top_view = View {
        azimuth_deg: -90.0,
        elevation_deg: 90.0,
        ..small_view()
    };
    let pic = decode(&render_png(&pocket, &top_view).unwrap());
    let c = pic.at(picture_position(&pocket, &top_view, [0.0, 0.0, 0.6]).unwrap());
    assert!(
        c[0] as i32 > c[1] as i32 + 60,
        "pocket centre {c:?} is not the red floor"
    );
    let rim = pic.at(picture_position(&pocket, &top_view, [1.1, 0.0, 0.6]).unwrap());
    assert!(
        (rim[0] as i32 - rim[1] as i32).abs() < 40,
        "top face {rim:?} should be blue-grey"
    );
}

#[test]
fn l_solid_concave_corner_is_drawn_correctly() {
    let l = samples::l_solid();
    let view = View {
        azimuth_deg: 45.0,
        elevation_deg: 30.0,
        ..small_view()
    };
    // From (+x, +y) the two walls of the notch face the eye; the top is one face.
    let faces = svg_faces(&render_svg(&l, &view).unwrap());
    let d = eye(45.0, 30.0);
    for (fi, f) in l.faces.iter().enumerate() {
        if cosine(f.normal, d) < -0.05 {
            assert!(!faces.contains(&fi), "back face {fi} drawn");
        }
    }
    assert!(faces.contains(&1));
    assert!(faces.len() >= 4);
    // The notch itself is empty: above the inner corner column there is background.
    let pic = decode(
        &render_png(
            &l,
            &View {
                azimuth_deg: -90.0,
                elevation_deg: 90.0,
                ..small_view()
            },
        )
        .unwrap(),
    );
    let notch = picture_position(
        &l,
        &View {
            azimuth_deg: -90.0,
            elevation_deg: 90.0,
            ..small_view()
        },
        [0.5, 0.5, 0.6],
    )
    .unwrap();
    assert_eq!(pic.at(notch), [255, 255, 255]);
}

#[test]
fn labels_are_drawn_only_when_asked() {
    let cube = samples::cube();
    let plain = decode(&render_png(&cube, &small_view()).unwrap());
    let labelled_view = View {
        show_face_labels: true,
        ..small_view()
    };
    let labelled = decode(&render_png(&cube, &labelled_view).unwrap());
    let top = picture_position(&cube, &small_view(), [0.0, 0.0, 1.0]).unwrap();
    let darkened_near = |pic: &common::Picture| {
        let mut n = 0;
        for dy in -15..=15 {
            for dx in -15..=15 {
                let p = [top[0] + dx as f64, top[1] + dy as f64];
                if lum(pic.at(p)) < lum(plain.at(p)) - 40.0 {
                    n += 1;
                }
            }
        }
        n
    };
    assert!(darkened_near(&labelled) > 10, "no label on the top face");
    // The label sits on the top face: it does not change the picture far from the face centre.
    let far = picture_position(&cube, &small_view(), [1.0, -1.0, -1.0]).unwrap();
    assert_eq!(labelled.at(far), plain.at(far));
    let svg = render_svg(&cube, &labelled_view).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let mut texts: Vec<&str> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("face-label"))
        .filter_map(|n| n.text())
        .collect();
    texts.sort_unstable();
    assert_eq!(texts, vec!["1", "2", "3"]);
}

#[test]
fn title_is_escaped_in_svg_and_drawn_in_png() {
    let view = View {
        title: Some("A<B & \"C\"".into()),
        ..small_view()
    };
    let svg = render_svg(&samples::cube(), &view).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let title = doc
        .descendants()
        .find(|n| n.attribute("class") == Some("title"))
        .unwrap();
    assert_eq!(title.text(), Some("A<B & \"C\""));
    assert_eq!(title.attribute("font-family"), Some("sans-serif"));
    let with = decode(&render_png(&samples::cube(), &view).unwrap());
    let without = decode(&render_png(&samples::cube(), &small_view()).unwrap());
    // Above the margin (5 % of 300 = 15 rows) there is ink only when there is a title.
    assert_eq!(without.non_white_rows(0, 14), 0);
    assert!(with.non_white_rows(0, 14) > 30);
}

#[test]
fn auto_view_sees_three_cube_faces_and_no_face_edge_on() {
    let v = auto_view(&samples::cube());
    let d = eye(v.azimuth_deg, v.elevation_deg);
    let cos: Vec<f64> = samples::cube()
        .faces
        .iter()
        .map(|f| cosine(f.normal, d))
        .collect();
    assert_eq!(cos.iter().filter(|&&c| c > 0.25).count(), 3, "{cos:?}");
    assert!(cos.iter().all(|c| c.abs() > 0.12), "{cos:?}");
    for mesh in [
        samples::icosahedron(),
        samples::l_solid(),
        samples::box_with_hole(),
    ] {
        let v = auto_view(&mesh);
        let d = eye(v.azimuth_deg, v.elevation_deg);
        assert!(mesh.faces.iter().all(|f| cosine(f.normal, d).abs() > 0.05));
    }
}

#[test]
fn dual_image_svg_has_a_dot_per_point_and_a_chord_per_arc() {
    let dual = samples::dual_image(&samples::icosahedron());
    let view = View {
        title: Some("dual".into()),
        ..View::default()
    };
    let svg = render_dual_svg(&dual, &view).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let circles = doc
        .descendants()
        .filter(|n| n.has_tag_name("circle"))
        .count();
    assert_eq!(circles, 20 + 1, "20 dots and the sphere");
    assert_eq!(svg_segments(&svg, "dual-arc"), 30);
    let labels = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("dual-label"))
        .count();
    assert_eq!(labels, 20, "at 800x600 every label finds room");
    // Small pictures drop labels that would collide, but keep most.
    let small = render_dual_svg(&dual, &small_view()).unwrap();
    let doc_small = roxmltree::Document::parse(&small).unwrap();
    let kept = doc_small
        .descendants()
        .filter(|n| n.attribute("class") == Some("dual-label"))
        .count();
    assert!((10..=20).contains(&kept), "{kept} labels kept");
    // A point far outside the sphere is still fitted into the picture.
    let far = DualImage {
        points: vec![[0.2, 0.0, 0.0], [40.0, 0.0, 0.0], [0.0, 0.0, 0.5]],
        arcs: vec![[0, 1], [1, 2]],
        labels: Vec::new(),
    };
    let svg = render_dual_svg(&far, &view).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    for c in doc.descendants().filter(|n| n.has_tag_name("circle")) {
        let x: f64 = c.attribute("cx").unwrap().parse().unwrap();
        let r: f64 = c.attribute("r").unwrap().parse().unwrap();
        assert!(
            x - r >= -0.5 && x + r <= 800.5,
            "circle at {x} radius {r} leaves the picture"
        );
    }
    let pair = render_pair_svg(&samples::icosahedron(), &dual, &view).unwrap();
    assert!(roxmltree::Document::parse(&pair).is_ok());
    assert_eq!(svg_faces(&pair).len(), {
        let v = &view;
        let d = eye(v.azimuth_deg, v.elevation_deg);
        samples::icosahedron()
            .faces
            .iter()
            .filter(|f| cosine(f.normal, d) > 0.0)
            .count()
    });
}

#[test]
fn triangulated_hole_face_has_the_right_area() {
    let slab = samples::box_with_hole();
    let tris = triangulate_face(&slab, 1).unwrap();
    assert_eq!(tris.len(), 8);
    let p = &slab.positions;
    let area: f64 = tris
        .iter()
        .map(|t| {
            let (a, b, c) = (p[t[0]], p[t[1]], p[t[2]]);
            ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / 2.0
        })
        .sum();
    assert!((area - (9.0 - 1.44)).abs() < 1e-9, "area {area}");
}

#[test]
fn bad_meshes_give_errors_naming_the_culprit() {
    let view = small_view();
    let empty = RenderMesh::default();
    assert!(matches!(
        render_png(&empty, &view),
        Err(RenderError::EmptyMesh { .. })
    ));

    assert!(samples::cube().validate().is_ok());
    let mut nan = samples::cube();
    nan.positions[3][1] = f64::NAN;
    assert!(matches!(
        nan.validate(),
        Err(RenderError::BadVertex { vertex: 3, .. })
    ));
    let e = render_png(&nan, &view).unwrap_err();
    assert!(matches!(e, RenderError::BadVertex { vertex: 3, .. }), "{e}");
    assert!(e.to_string().contains("vertex 3"));

    let mut bad_face = samples::cube();
    bad_face.faces[4].loops[0][2] = 99;
    let e = render_svg(&bad_face, &view).unwrap_err();
    assert!(
        e.to_string().contains("face 4") && e.to_string().contains("99"),
        "{e}"
    );

    let mut short = samples::cube();
    short.faces[2].loops[0].truncate(2);
    let e = render_png(&short, &view).unwrap_err();
    assert!(
        matches!(
            e,
            RenderError::ShortLoop {
                face: 2,
                loop_index: 0,
                len: 2
            }
        ),
        "{e}"
    );

    let mut bad_edge = samples::cube();
    bad_edge.edges[5] = [0, 8];
    let e = render_png(&bad_edge, &view).unwrap_err();
    assert!(
        matches!(
            e,
            RenderError::EdgeIndexOutOfRange {
                edge: 5,
                index: 8,
                ..
            }
        ),
        "{e}"
    );

    let mut bad_normal = samples::cube();
    bad_normal.faces[1].normal = [f64::INFINITY, 0.0, 0.0];
    assert!(matches!(
        render_png(&bad_normal, &view),
        Err(RenderError::BadNormal { face: 1, .. })
    ));

    let mut flat = samples::cube();
    flat.faces[0].normal = [0.0; 3];
    flat.faces[0].loops[0] = vec![0, 1, 0];
    assert!(matches!(
        render_png(&flat, &view),
        Err(RenderError::DegenerateFace { face: 0 })
    ));
}

#[test]
fn bad_views_give_errors() {
    let tiny = View {
        width: 3,
        ..small_view()
    };
    assert!(matches!(
        render_png(&samples::cube(), &tiny),
        Err(RenderError::BadSize { .. })
    ));
    let nan_view = View {
        azimuth_deg: f64::NAN,
        ..small_view()
    };
    assert!(matches!(
        render_svg(&samples::cube(), &nan_view),
        Err(RenderError::BadAngles { .. })
    ));
}

#[test]
fn bad_dual_images_give_errors_naming_the_culprit() {
    let view = small_view();
    let dual = samples::dual_image(&samples::icosahedron());
    let mut d = dual.clone();
    d.arcs.push([0, 20]);
    let e = render_dual_png(&d, &view).unwrap_err();
    assert!(
        matches!(
            e,
            RenderError::DualArcOutOfRange {
                arc: 30,
                index: 20,
                ..
            }
        ),
        "{e}"
    );
    let mut d = dual.clone();
    d.points[7][2] = f64::NEG_INFINITY;
    assert!(matches!(
        render_dual_svg(&d, &view),
        Err(RenderError::BadDualPoint { point: 7, .. })
    ));
    let mut d = dual.clone();
    d.labels.pop();
    assert!(matches!(
        render_dual_png(&d, &view),
        Err(RenderError::DualLabelCount {
            labels: 19,
            points: 20
        })
    ));
    assert!(matches!(
        render_dual_png(&DualImage::default(), &view),
        Err(RenderError::EmptyDual)
    ));
    assert!(matches!(
        render_pair_png(&samples::cube(), &DualImage::default(), &view),
        Err(RenderError::EmptyDual)
    ));
    assert!(matches!(
        DualImage::default().validate(),
        Err(RenderError::EmptyDual)
    ));
    assert!(dual.validate().is_ok());
}

#[test]
fn awkward_but_valid_faces_still_render() {
    // A face with a repeated vertex and collinear points, and a zero normal to be recomputed.
    let mut cube = samples::cube();
    let top = cube.faces[1].loops[0].clone();
    cube.positions.push([0.0, -1.0, 1.0]);
    let mid = cube.positions.len() - 1;
    cube.faces[1].loops[0] = vec![top[0], mid, mid, top[1], top[2], top[3]];
    cube.faces[1].normal = [0.0; 3];
    let pic = decode(&render_png(&cube, &small_view()).unwrap());
    let c = pic.at(picture_position(&cube, &small_view(), [0.0, 0.0, 1.0]).unwrap());
    assert!(lum(c) < 250.0, "top face not filled");
}

#[test]
fn svg_draws_an_occluding_face_after_the_face_it_hides_even_against_mean_depth() {
    // A long floor reaching towards the eye and a small upright wall standing on its far part:
    // the floor's mean depth is nearer, yet the wall hides part of it, so the wall must come later.
    let positions = vec![
        [-2.0, -10.0, 0.0],
        [2.0, -10.0, 0.0],
        [2.0, 2.0, 0.0],
        [-2.0, 2.0, 0.0],
        [-1.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 0.0, 1.5],
        [-1.0, 0.0, 1.5],
    ];
    let face = |l: Vec<usize>, normal: [f64; 3]| RenderFace {
        loops: vec![l],
        normal,
        label: None,
        color: None,
    };
    let mesh = RenderMesh {
        positions,
        faces: vec![
            face(vec![4, 5, 6, 7], [0.0, -1.0, 0.0]),
            face(vec![0, 1, 2, 3], [0.0, 0.0, 1.0]),
        ],
        edges: vec![
            [0, 1],
            [1, 2],
            [2, 3],
            [3, 0],
            [4, 5],
            [5, 6],
            [6, 7],
            [7, 4],
        ],
    };
    let view = View {
        azimuth_deg: -90.0,
        elevation_deg: 20.0,
        ..small_view()
    };
    let svg = render_svg(&mesh, &view).unwrap();
    let doc = roxmltree::Document::parse(&svg).unwrap();
    let order: Vec<&str> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("face"))
        .filter_map(|n| n.attribute("data-face"))
        .collect();
    assert_eq!(
        order,
        vec!["1", "0"],
        "floor first, then the wall standing on it"
    );
    // The PNG agrees: the wall's middle shows the wall's shade, not the floor's.
    let pic = decode(&render_png(&mesh, &view).unwrap());
    let wall = pic.at(picture_position(&mesh, &view, [0.0, 0.0, 0.75]).unwrap());
    let floor = pic.at(picture_position(&mesh, &view, [0.0, -5.0, 0.0]).unwrap());
    assert_ne!(wall, floor);
}

#[test]
fn odd_but_finite_input_never_panics() {
    let view = View {
        show_face_labels: true,
        title: Some("   ".into()),
        ..small_view()
    };
    let quad = |l: Vec<usize>| RenderFace {
        loops: vec![l],
        normal: [0.0, 0.0, 1.0],
        label: Some("ü∑😀".into()),
        color: Some([0, 0, 0]),
    };
    let square = vec![
        [0.0, 0.0, 0.0],
        [1.0, 0.0, 0.0],
        [1.0, 1.0, 0.0],
        [0.0, 1.0, 0.0],
    ];
    let mut cases: Vec<RenderMesh> = Vec::new();
    // All vertices in one point (given normal, no area).
    cases.push(RenderMesh {
        positions: vec![[1.0, 2.0, 3.0]; 4],
        faces: vec![quad(vec![0, 1, 2, 3])],
        edges: vec![[0, 1]],
    });
    // Huge and tiny coordinates.
    for s in [1e150, 1e-150] {
        cases.push(RenderMesh {
            positions: square.iter().map(|p| p.map(|c| c * s)).collect(),
            faces: vec![quad(vec![0, 1, 2, 3])],
            edges: vec![[0, 1], [1, 2]],
        });
    }
    // A bow-tie loop, a hole outside its face, a hole touching the boundary, a face drawn twice.
    let mut pts = square.clone();
    pts.extend([
        [2.0, 2.0, 0.0],
        [3.0, 2.0, 0.0],
        [3.0, 3.0, 0.0],
        [0.5, 0.0, 0.0],
        [0.7, 0.5, 0.0],
        [0.3, 0.5, 0.0],
    ]);
    cases.push(RenderMesh {
        positions: pts.clone(),
        faces: vec![
            quad(vec![0, 2, 1, 3]),
            RenderFace {
                loops: vec![vec![0, 1, 2, 3], vec![4, 5, 6]],
                ..quad(vec![])
            },
            RenderFace {
                loops: vec![vec![0, 1, 2, 3], vec![7, 8, 9]],
                ..quad(vec![])
            },
            quad(vec![0, 1, 2, 3]),
        ],
        edges: vec![[0, 0], [0, 1], [7, 8]],
    });
    for (k, mesh) in cases.iter().enumerate() {
        for v in [
            view.clone(),
            View {
                perspective: true,
                ..view.clone()
            },
            auto_view(mesh),
        ] {
            let v = View {
                width: 200,
                height: 150,
                ..v
            };
            if let Ok(png) = render_png(mesh, &v) {
                assert_eq!(decode(&png).width, 200, "case {k}");
            }
            if let Ok(svg) = render_svg(mesh, &v) {
                assert!(roxmltree::Document::parse(&svg).is_ok(), "case {k}");
            }
        }
    }
    // Extreme but valid angles.
    for (az, el) in [(0.0, 90.0), (720.0, -90.0), (-1e6, 45.0), (33.3, -30.0)] {
        let v = View {
            azimuth_deg: az,
            elevation_deg: el,
            ..small_view()
        };
        assert!(render_png(&samples::l_solid(), &v).is_ok());
    }
}
