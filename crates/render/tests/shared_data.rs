//! Pictures of the real solids of the shared data: every convex solid (PNG, SVG with exactly the front faces,
//! dual image), the `OpenSCAD` renders (non-convex, genus 1 and 2, inner cavity) and the bunny.

mod common;

use common::{cosine, decode, eye, lum, read_off, svg_faces, svg_segments};
use steinitz_render::samples::dual_image;
use steinitz_render::*;

/// The solids (`.off`) of one shared data folder, sorted.
fn off_files(dir: &str) -> Vec<std::path::PathBuf> {
    steinitz_testkit::data_files(dir, "off")
}

#[test]
fn every_convex_solid_shows_exactly_its_front_faces() {
    steinitz_testkit::require_data!("every_convex_solid_shows_exactly_its_front_faces");
    let files = off_files("convex");
    assert!(
        files.len() >= 90,
        "only {} convex solids found",
        files.len()
    );
    for path in files {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let mesh = read_off(&path);
        let view = View {
            width: 240,
            height: 180,
            ..auto_view(&mesh)
        };
        let d = eye(view.azimuth_deg, view.elevation_deg);
        let svg = render_svg(&mesh, &view).unwrap_or_else(|e| panic!("{name}: {e}"));
        let shown = svg_faces(&svg);
        for (fi, f) in mesh.faces.iter().enumerate() {
            let c = cosine(f.normal, d);
            if c > 0.05 {
                assert!(
                    shown.contains(&fi),
                    "{name}: front face {fi} (cos {c:.3}) missing"
                );
            }
            if c < -1e-6 {
                assert!(
                    !shown.contains(&fi),
                    "{name}: back face {fi} (cos {c:.3}) drawn"
                );
            }
        }
        // Every edge is drawn: visible pieces plus hidden pieces cover at least all edges once.
        let pieces = svg_segments(&svg, "visible-edges") + svg_segments(&svg, "hidden-edges");
        assert!(
            pieces >= mesh.edges.len(),
            "{name}: {pieces} pieces for {} edges",
            mesh.edges.len()
        );
        let pic = decode(&render_png(&mesh, &view).unwrap_or_else(|e| panic!("{name}: {e}")));
        assert_eq!((pic.width, pic.height), (240, 180));
        // The solid fills a good part of the frame and the corners stay white (margin).
        let inked = pic.non_white_in_columns(0, 240);
        assert!(inked > 240 * 180 / 6, "{name}: only {inked} pixels drawn");
        for corner in [[0.5, 0.5], [239.5, 0.5], [0.5, 179.5], [239.5, 179.5]] {
            assert_eq!(
                pic.at(corner),
                [255, 255, 255],
                "{name}: corner {corner:?} not white"
            );
        }
    }
}

#[test]
fn dual_images_of_convex_solids_are_polar_and_render() {
    steinitz_testkit::require_data!("dual_images_of_convex_solids_are_polar_and_render");
    for path in off_files("convex") {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let mesh = read_off(&path);
        let dual = dual_image(&mesh);
        // polymake has only floating-point coordinates for johnson84..90, whose faces are planar only to
        // within about 1 % (see MANIFEST.md).
        let approximate = ["84", "85", "86", "87", "88", "89", "90"]
            .iter()
            .any(|n| name == format!("johnson{n}.off"));
        let tol = if approximate { 2e-2 } else { 1e-6 };
        // Polarity: a·v <= 1 for every vertex, = 1 on the face's own vertices (solids are centred).
        for (fi, a) in dual.points.iter().enumerate() {
            for (vi, v) in mesh.positions.iter().enumerate() {
                let s = a[0] * v[0] + a[1] * v[1] + a[2] * v[2];
                let on = mesh.faces[fi].loops[0].contains(&vi);
                assert!(s <= 1.0 + tol, "{name}: face {fi} plane cuts vertex {vi}");
                if on {
                    assert!((s - 1.0).abs() < tol, "{name}: vertex {vi} off face {fi}");
                }
            }
        }
        assert_eq!(dual.arcs.len(), mesh.edges.len(), "{name}");
        let view = View {
            width: 200,
            height: 160,
            ..auto_view(&mesh)
        };
        let pic = decode(&render_dual_png(&dual, &view).unwrap_or_else(|e| panic!("{name}: {e}")));
        assert_eq!((pic.width, pic.height), (200, 160));
        let svg = render_dual_svg(&dual, &view).unwrap();
        assert_eq!(svg_segments(&svg, "dual-arc"), dual.arcs.len(), "{name}");
    }
}

#[test]
fn openscad_solids_and_bunny_render() {
    let data = steinitz_testkit::require_data!("openscad_solids_and_bunny_render");
    let mut files = off_files("openscad");
    files.push(data.join("mesh/bunny.off"));
    assert!(files.len() >= 11);
    for path in files {
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        let mesh = read_off(&path);
        let view = View {
            width: 320,
            height: 240,
            ..auto_view(&mesh)
        };
        let pic = decode(&render_png(&mesh, &view).unwrap_or_else(|e| panic!("{name}: {e}")));
        assert!(
            pic.non_white_in_columns(0, 320) > 320 * 240 / 8,
            "{name}: too little drawn"
        );
        let svg = render_svg(&mesh, &view).unwrap();
        assert!(!svg_faces(&svg).is_empty(), "{name}: no faces in SVG");
    }
}

#[test]
fn genus_one_frame_is_open_in_the_middle_from_above() {
    let data = steinitz_testkit::require_data!("genus_one_frame_is_open_in_the_middle_from_above");
    let frame = read_off(&data.join("openscad/genus1_frame.off"));
    let view = View {
        azimuth_deg: -90.0,
        elevation_deg: 90.0,
        width: 300,
        height: 300,
        ..View::default()
    };
    let pic = decode(&render_png(&frame, &view).unwrap());
    let hole = picture_position(&frame, &view, [20.0, 20.0, 10.0]).unwrap();
    assert_eq!(pic.at(hole), [255, 255, 255]);
    let rim = picture_position(&frame, &view, [6.0, 20.0, 10.0]).unwrap();
    assert!(lum(pic.at(rim)) < 245.0);
    // The triangulated top face shows no diagonals: the edge set keeps only creases.
    let pic_no_hidden = decode(
        &render_png(
            &frame,
            &View {
                hidden_edges: HiddenEdges::Removed,
                ..view.clone()
            },
        )
        .unwrap(),
    );
    let mid_rim = picture_position(&frame, &view, [6.0, 6.0, 10.0]).unwrap();
    let c = pic_no_hidden.at(mid_rim);
    for d in [[3.0, 0.0], [0.0, 3.0], [-3.0, 0.0], [0.0, -3.0]] {
        assert_eq!(pic_no_hidden.at([mid_rim[0] + d[0], mid_rim[1] + d[1]]), c);
    }
}
