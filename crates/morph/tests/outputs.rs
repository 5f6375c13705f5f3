//! The files a morph writes: GLB (Khronos validator), frames, pictures.

mod common;
use common::*;
use image::AnimationDecoder;
use steinitz_morph::{morph_shapes, Format, Morph, Schedule, Shape, View};

fn snub_morph() -> (Morph, Shape, Shape) {
    let a = convex_file(&data("convex/icosahedron.off"));
    let b = convex_file(&data("convex/snub_cube.off"));
    (morph_shapes(&a, &b).unwrap(), a, b)
}

#[test]
fn glb_with_morph_target_passes_the_khronos_validator() {
    let test = "glb_with_morph_target_passes_the_khronos_validator";
    steinitz_testkit::require_data!(test);
    let (m, _, _) = snub_morph();
    let dir = scratch("glb");
    let path = dir.join("morph.glb");
    m.write_glb(&path).unwrap();
    let Some(reports) = validate_glb(test, &[&path]) else {
        return;
    };
    let r = &reports[0];
    assert_eq!(r["errors"], 0, "{r:#}");
    assert_eq!(r["warnings"], 0, "{r:#}");
    assert_eq!(r["info"]["hasMorphTargets"], true, "{r:#}");
    assert_eq!(
        r["info"]["totalVertexCount"], m.stats.merged_vertices,
        "{r:#}"
    );
    assert_eq!(
        r["info"]["totalTriangleCount"],
        m.merged_faces.len(),
        "{r:#}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn frames_read_back_as_the_interpolated_shapes() {
    steinitz_testkit::require_data!("frames_read_back_as_the_interpolated_shapes");
    let (mut m, a, b) = snub_morph();
    m.schedule = Schedule::Smooth;
    let dir = scratch("frames");
    for format in [Format::Off, Format::Obj] {
        let paths = m.write_frames(&dir, 5, format).unwrap();
        assert_eq!(paths.len(), 5);
        for (k, p) in paths.iter().enumerate() {
            let raw = steinitz_io::read_mesh(p).unwrap();
            assert_eq!(raw.positions, m.frame(k as f64 / 4.0, Schedule::Smooth));
            assert_eq!(raw.faces.len(), m.merged_faces.len());
        }
        // First and last frames are A and B (volumes agree).
        let first = steinitz_io::read_mesh(&paths[0]).unwrap();
        let last = steinitz_io::read_mesh(&paths[4]).unwrap();
        let tri = |r: &steinitz_io::RawMesh| -> Vec<[usize; 3]> {
            r.faces
                .iter()
                .map(|f| [f[0] as usize, f[1] as usize, f[2] as usize])
                .collect()
        };
        let va = volume_area(&a.original, &a.triangles).0;
        let vb = volume_area(&b.original, &b.triangles).0;
        assert!((volume_area(&first.positions, &tri(&first)).0 - va).abs() < 1e-9 * va);
        assert!((volume_area(&last.positions, &tri(&last)).0 - vb).abs() < 1e-9 * vb);
    }
    assert!(m.write_frames(&dir, 1, Format::Off).is_err());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn smooth_schedule_eases_in_and_out() {
    steinitz_testkit::require_data!("smooth_schedule_eases_in_and_out");
    let (m, _, _) = snub_morph();
    assert_eq!(Schedule::Smooth.weight(0.5), 0.5);
    assert!(Schedule::Smooth.weight(0.1) < 0.1 && Schedule::Smooth.weight(0.9) > 0.9);
    let mid_l = m.frame(0.25, Schedule::Linear);
    let mid_s = m.frame(0.25, Schedule::Smooth);
    assert_ne!(mid_l, mid_s);
    assert_eq!(m.frame(-3.0, Schedule::Linear), m.positions_a);
    assert_eq!(m.frame(7.0, Schedule::Smooth), m.positions_b);
}

#[test]
fn contact_sheet_and_gif_are_written() {
    steinitz_testkit::require_data!("contact_sheet_and_gif_are_written");
    let (m, _, _) = snub_morph();
    let dir = scratch("pictures");
    let view = View {
        width: 200,
        height: 200,
        ..View::default()
    };
    let sheet = dir.join("sheet.png");
    m.write_contact_sheet(&sheet, 6, &view).unwrap();
    let img = image::open(&sheet).unwrap();
    // Six cells in a 3 × 2 grid.
    assert_eq!((img.width(), img.height()), (600, 400));
    // The first and last cells differ (the shape changed).
    let rgba = img.to_rgba8();
    let cell = |c: u32, r: u32| -> Vec<u8> {
        image::imageops::crop_imm(&rgba, c * 200, r * 200, 200, 200)
            .to_image()
            .into_raw()
    };
    assert_ne!(cell(0, 0), cell(2, 1));
    let gif = dir.join("morph.gif");
    m.write_gif(&gif, 6, &view).unwrap();
    let bytes = std::fs::read(&gif).unwrap();
    assert_eq!(&bytes[..6], b"GIF89a");
    let decoder = image::codecs::gif::GifDecoder::new(std::io::Cursor::new(bytes)).unwrap();
    let frames = decoder.into_frames().collect_frames().unwrap();
    // Forward and back: 6 + 4 frames.
    assert_eq!(frames.len(), 10);
    std::fs::remove_dir_all(&dir).unwrap();
}
