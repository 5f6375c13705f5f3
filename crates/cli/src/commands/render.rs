//! `steinitz render`: pictures of a solid and of its dual spherical image.

use crate::pictures::{dual_image, render_mesh};
use crate::InputOptions;
use anyhow::{anyhow, Result};
use std::path::Path;
use std::process::ExitCode;
use steinitz_render::{auto_view, HiddenEdges, View};

/// Picture options as given on the command line.
#[derive(clap::Args)]
pub struct RenderArgs {
    /// Draw the dual spherical image next to the solid.
    #[arg(long)]
    pub dual: bool,
    /// Only the dual spherical image.
    #[arg(long, conflicts_with = "dual")]
    pub dual_only: bool,
    /// View azimuth in degrees (default: automatic).
    #[arg(long)]
    pub azimuth: Option<f64>,
    /// View elevation in degrees (default: automatic).
    #[arg(long)]
    pub elevation: Option<f64>,
    /// Picture size, `WIDTHxHEIGHT`.
    #[arg(long, default_value = "900x700", help = "Picture size WIDTHxHEIGHT")]
    pub size: String,
    /// Hidden edges: dashed or removed.
    #[arg(long, default_value = "dashed")]
    pub hidden: String,
    /// Number the faces.
    #[arg(long)]
    pub labels: bool,
}

/// Renders `solid` to `output` (PNG or SVG by extension).
pub fn picture(
    solid: &steinitz_solid::Solid,
    output: &Path,
    a: &RenderArgs,
    title: Option<String>,
) -> Result<()> {
    let mesh = render_mesh(solid, a.labels);
    let mut view: View = auto_view(&mesh);
    let (w, h) = picture_size(&a.size)?;
    view.width = w;
    view.height = h;
    if let Some(az) = a.azimuth {
        view.azimuth_deg = az;
    }
    if let Some(el) = a.elevation {
        view.elevation_deg = el;
    }
    view.hidden_edges = match a.hidden.as_str() {
        "dashed" => HiddenEdges::Dashed,
        "removed" => HiddenEdges::Removed,
        other => return Err(anyhow!("--hidden takes dashed or removed, not \"{other}\"")),
    };
    view.show_face_labels = a.labels;
    view.title = title;
    let svg = is_svg(output)?;
    let needs_dual = a.dual || a.dual_only;
    let dual = if needs_dual {
        let asdr = steinitz_dual::Asdr::of_solid(solid, None)?;
        let (image, scale) = dual_image(&asdr);
        if (scale - 1.0).abs() > 1e-9 {
            let t = view.title.take().unwrap_or_default();
            view.title = Some(
                format!("{t}  (dual image of the solid scaled by {scale:.4})")
                    .trim()
                    .to_string(),
            );
        }
        Some(image)
    } else {
        None
    };
    if svg {
        let text = match (&dual, a.dual_only) {
            (Some(d), true) => steinitz_render::render_dual_svg(d, &view)?,
            (Some(d), false) => steinitz_render::render_pair_svg(&mesh, d, &view)?,
            (None, _) => steinitz_render::render_svg(&mesh, &view)?,
        };
        steinitz_files::write_text(output, &text)?;
    } else {
        let bytes = match (&dual, a.dual_only) {
            (Some(d), true) => steinitz_render::render_dual_png(d, &view)?,
            (Some(d), false) => steinitz_render::render_pair_png(&mesh, d, &view)?,
            (None, _) => steinitz_render::render_png(&mesh, &view)?,
        };
        steinitz_files::write_bytes(output, &bytes)?;
    }
    Ok(())
}

/// The `--size WIDTHxHEIGHT` of a picture.
pub(crate) fn picture_size(size: &str) -> Result<(u32, u32)> {
    size.split_once('x')
        .and_then(|(w, h)| Some((w.parse().ok()?, h.parse().ok()?)))
        .ok_or_else(|| anyhow!("--size takes WIDTHxHEIGHT, like 900x700"))
}

/// True for a `.svg` picture, false for `.png`; any other name is an error.
pub(crate) fn is_svg(output: &Path) -> Result<bool> {
    match output.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("svg") => Ok(true),
        Some(e) if e.eq_ignore_ascii_case("png") => Ok(false),
        _ => Err(anyhow!("{}: pictures are .png or .svg", output.display())),
    }
}

/// Runs `render`.
pub fn run(input: &Path, output: &Path, a: RenderArgs, opts: &InputOptions) -> Result<ExitCode> {
    let l = super::load(input, opts)?;
    let name = input.file_name().map(|n| n.to_string_lossy().to_string());
    picture(&l.solid, output, &a, name)?;
    eprintln!("wrote {}", output.display());
    Ok(ExitCode::SUCCESS)
}
