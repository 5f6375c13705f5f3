//! Writes sample pictures (PNG and SVG) of hand-built solids into the folder given on the command line.
//!
//! `cargo run -p steinitz-render --example gallery -- OUT_DIR`

use std::path::PathBuf;

use steinitz_render::samples;
use steinitz_render::{
    auto_view, render_dual_png, render_pair_png, render_pair_svg, render_png, render_svg,
    HiddenEdges, View,
};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out: PathBuf = std::env::args()
        .nth(1)
        .ok_or("usage: gallery OUT_DIR")?
        .into();
    std::fs::create_dir_all(&out)?;
    let shapes = [
        ("cube", samples::cube()),
        ("l_solid", samples::l_solid()),
        ("box_with_hole", samples::box_with_hole()),
        ("box_with_pocket", samples::box_with_pocket()),
        ("icosahedron", samples::icosahedron()),
    ];
    for (name, mesh) in &shapes {
        let mut view = auto_view(mesh);
        view.show_face_labels = true;
        view.title = Some(format!(
            "{name} (auto view {:.0}/{:.0})",
            view.azimuth_deg, view.elevation_deg
        ));
        std::fs::write(out.join(format!("{name}.png")), render_png(mesh, &view)?)?;
        std::fs::write(out.join(format!("{name}.svg")), render_svg(mesh, &view)?)?;
        let plain = View {
            hidden_edges: HiddenEdges::Removed,
            perspective: true,
            ..View::default()
        };
        std::fs::write(
            out.join(format!("{name}_perspective_no_hidden.png")),
            render_png(mesh, &plain)?,
        )?;
    }
    let ico = samples::icosahedron();
    let dual = samples::dual_image(&ico);
    let view = View {
        title: Some("Icosahedron: dual spherical image".into()),
        ..auto_view(&ico)
    };
    std::fs::write(
        out.join("icosahedron_dual.png"),
        render_dual_png(&dual, &view)?,
    )?;
    let pair_view = View {
        width: 1200,
        height: 600,
        show_face_labels: true,
        title: Some("Icosahedron and its dual image".into()),
        ..auto_view(&ico)
    };
    std::fs::write(
        out.join("icosahedron_pair.png"),
        render_pair_png(&ico, &dual, &pair_view)?,
    )?;
    std::fs::write(
        out.join("icosahedron_pair.svg"),
        render_pair_svg(&ico, &dual, &pair_view)?,
    )?;
    println!("wrote pictures to {}", out.display());
    Ok(())
}
