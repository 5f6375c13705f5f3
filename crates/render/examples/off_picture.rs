//! Draws an OFF file (polygons; sides between coplanar faces are not drawn) as PNG and SVG.
//!
//! `cargo run -p steinitz-render --example off_picture -- INPUT.off OUT_PREFIX`
//! writes `OUT_PREFIX.png`, `OUT_PREFIX.svg` and, for solids around the origin, `OUT_PREFIX_pair.png`.

use steinitz_render::samples::read_off;
use steinitz_render::{auto_view, render_pair_png, render_png, render_svg, samples, View};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let (Some(input), Some(prefix)) = (args.next(), args.next()) else {
        return Err("usage: off_picture INPUT.off OUT_PREFIX".into());
    };
    let mesh = read_off(&std::fs::read_to_string(&input)?).map_err(|e| format!("{input}: {e}"))?;
    let name = std::path::Path::new(&input)
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_default();
    let view = View {
        title: Some(name.clone()),
        show_face_labels: mesh.faces.len() <= 64,
        ..auto_view(&mesh)
    };
    std::fs::write(format!("{prefix}.png"), render_png(&mesh, &view)?)?;
    std::fs::write(format!("{prefix}.svg"), render_svg(&mesh, &view)?)?;
    let dual = samples::dual_image(&mesh);
    if dual.points.iter().all(|p| p.iter().all(|c| c.abs() < 1e3)) {
        let pair = View {
            width: 1200,
            height: 600,
            ..view
        };
        std::fs::write(
            format!("{prefix}_pair.png"),
            render_pair_png(&mesh, &dual, &pair)?,
        )?;
    }
    Ok(())
}
