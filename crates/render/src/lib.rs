//! steinitz-render: pictures of polyhedra and of their dual spherical images, as PNG and SVG.
//!
//! Input is plain floating-point geometry ([`RenderMesh`], [`DualImage`]); pictures are for display only.
//! PNG pictures come from a small software rasterizer (ear-clipped faces, supersampled depth buffer, flat
//! Lambert shading) with depth-tested, anti-aliased edges drawn by tiny-skia and labels in a built-in
//! stroke font, so no system fonts are needed. SVG pictures draw the faces back to front in an order
//! taken from the same depth buffer, and take the visible and hidden edge pieces from it too.
//!
//! The cargo feature `fixtures` (off by default; the crate's own tests, examples and benchmarks turn it on)
//! adds `samples`, small hand-built meshes and the dual image of a convex mesh.
//!
//! ```
//! use steinitz_render::{auto_view, render_png, render_svg, RenderFace, RenderMesh, View};
//!
//! // A tetrahedron: four vertices, four triangles (counter-clockwise seen from outside), six edges.
//! let positions = vec![[1.0, 1.0, 1.0], [1.0, -1.0, -1.0], [-1.0, 1.0, -1.0], [-1.0, -1.0, 1.0]];
//! let tri = |l: [usize; 3], normal: [f64; 3]| RenderFace {
//!     loops: vec![l.to_vec()],
//!     normal,
//!     label: None,
//!     color: None,
//! };
//! let mesh = RenderMesh {
//!     positions,
//!     faces: vec![
//!         tri([0, 1, 2], [1.0, 1.0, -1.0]),
//!         tri([0, 3, 1], [1.0, -1.0, 1.0]),
//!         tri([0, 2, 3], [-1.0, 1.0, 1.0]),
//!         tri([1, 3, 2], [-1.0, -1.0, -1.0]),
//!     ],
//!     edges: vec![[0, 1], [0, 2], [0, 3], [1, 2], [1, 3], [2, 3]],
//! };
//! let view = View { title: Some("Tetrahedron".into()), ..auto_view(&mesh) };
//! let png: Vec<u8> = render_png(&mesh, &view)?;
//! assert_eq!(&png[1..4], b"PNG");
//! let svg: String = render_svg(&mesh, &view)?;
//! assert!(svg.contains("class=\"face\""));
//! # Ok::<(), steinitz_render::RenderError>(())
//! ```

mod camera;
mod dual;
mod edges;
mod error;
mod font;
mod graph;
mod layout;
mod model;
mod painter;
mod raster;
#[cfg(feature = "fixtures")]
pub mod samples;
mod solid;
mod triangulate;
mod view;

pub use error::RenderError;
pub use graph::GraphPicture;
pub use model::{DualImage, RenderFace, RenderMesh};
pub use solid::DEFAULT_FACE_COLOR;
pub use triangulate::{triangulate_face, triangulate_polygon};
pub use view::{auto_view, HiddenEdges, View};

use layout::Layout;
use painter::{PngPainter, SvgPainter};
use tiny_skia::Pixmap;

/// Supersampling factor per axis for PNG faces: 3 up to ~2 megapixels, then less.
fn png_supersampling(view: &View) -> usize {
    let pixels = view.width as u64 * view.height as u64;
    if pixels <= 2_000_000 {
        3
    } else if pixels <= 8_000_000 {
        2
    } else {
        1
    }
}

/// Supersampling used for the SVG visibility raster (only edges depend on it).
const SVG_SUPERSAMPLING: usize = 2;

/// A white pixmap of the view's size.
fn white_pixmap(view: &View) -> Result<PngPainter, RenderError> {
    let mut pixmap = Pixmap::new(view.width, view.height).ok_or(RenderError::BadSize {
        width: view.width,
        height: view.height,
    })?;
    pixmap.fill(tiny_skia::Color::WHITE);
    Ok(PngPainter { pixmap })
}

/// Encodes the painter's (opaque) pixmap as 8-bit RGB PNG bytes with fast compression.
fn encode(p: PngPainter) -> Result<Vec<u8>, RenderError> {
    let (w, h) = (p.pixmap.width(), p.pixmap.height());
    let rgb: Vec<u8> = p
        .pixmap
        .data()
        .chunks_exact(4)
        .flat_map(|c| [c[0], c[1], c[2]])
        .collect();
    let mut out = Vec::new();
    let mut enc = png::Encoder::new(&mut out, w, h);
    enc.set_color(png::ColorType::Rgb);
    enc.set_depth(png::BitDepth::Eight);
    enc.set_compression(png::Compression::Fast);
    let err = RenderError::Encode;
    let mut writer = enc.write_header().map_err(err)?;
    writer.write_image_data(&rgb).map_err(err)?;
    writer.finish().map_err(err)?;
    Ok(out)
}

/// Opens an SVG document of the view's size on a white background.
fn svg_open(view: &View) -> SvgPainter {
    let mut body = String::new();
    body.push_str(&format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
        w = view.width,
        h = view.height
    ));
    SvgPainter { body }
}

/// Closes an SVG document.
fn svg_close(mut p: SvgPainter) -> String {
    p.body.push_str("</svg>\n");
    p.body
}

/// Draws `mesh` as seen by `view` and returns PNG bytes (RGBA, `view.width × view.height`).
pub fn render_png(mesh: &RenderMesh, view: &View) -> Result<Vec<u8>, RenderError> {
    view::check_view(view)?;
    let checked = model::check_mesh(mesh)?;
    let layout = Layout::new(view);
    let scene = solid::build(
        &checked,
        view,
        layout.content,
        png_supersampling(view),
        layout.unit,
        layout.label_size,
    );
    let mut p = white_pixmap(view)?;
    scene.draw_png(&mut p, view);
    layout.draw_title(&mut p);
    encode(p)
}

/// Draws `mesh` as seen by `view` and returns an SVG document. Faces are `<path class="face">` elements
/// (only faces with a visible part), edges are grouped in paths of class `visible-edges` and `hidden-edges`.
pub fn render_svg(mesh: &RenderMesh, view: &View) -> Result<String, RenderError> {
    view::check_view(view)?;
    let checked = model::check_mesh(mesh)?;
    let layout = Layout::new(view);
    let scene = solid::build(
        &checked,
        view,
        layout.content,
        SVG_SUPERSAMPLING,
        layout.unit,
        layout.label_size,
    );
    let mut p = svg_open(view);
    scene.draw_svg(&mut p, view, mesh);
    layout.draw_title(&mut p);
    Ok(svg_close(p))
}

/// Where the world point `p` lands (picture pixels, `y` down) in the picture [`render_png`] or
/// [`render_svg`] draws of `mesh` with `view` (for overlays and tests).
pub fn picture_position(
    mesh: &RenderMesh,
    view: &View,
    p: [f64; 3],
) -> Result<[f64; 2], RenderError> {
    view::check_view(view)?;
    model::check_mesh(mesh)?;
    let layout = Layout::new(view);
    let cam = camera::Camera::looking_at(
        view.azimuth_deg,
        view.elevation_deg,
        view.perspective,
        &mesh.positions,
        layout.content,
    );
    let q = cam.project(p);
    Ok([q.x, q.y])
}

/// Draws the dual spherical image (orthographic, with the view's rotation) as PNG bytes.
pub fn render_dual_png(dual: &DualImage, view: &View) -> Result<Vec<u8>, RenderError> {
    view::check_view(view)?;
    model::check_dual(dual)?;
    let layout = Layout::new(view);
    let mut p = white_pixmap(view)?;
    dual::draw_dual(
        &mut p,
        dual,
        view,
        layout.content,
        layout.unit,
        layout.label_size,
    );
    layout.draw_title(&mut p);
    encode(p)
}

/// Draws the dual spherical image as an SVG document (dots are `<circle>`, chords paths of class `dual-arc`).
pub fn render_dual_svg(dual: &DualImage, view: &View) -> Result<String, RenderError> {
    view::check_view(view)?;
    model::check_dual(dual)?;
    let layout = Layout::new(view);
    let mut p = svg_open(view);
    dual::draw_dual(
        &mut p,
        dual,
        view,
        layout.content,
        layout.unit,
        layout.label_size,
    );
    layout.draw_title(&mut p);
    Ok(svg_close(p))
}

/// Draws the solid (left half) and its dual image (right half) with the same rotation, as PNG bytes.
pub fn render_pair_png(
    mesh: &RenderMesh,
    dual: &DualImage,
    view: &View,
) -> Result<Vec<u8>, RenderError> {
    view::check_view(view)?;
    let checked = model::check_mesh(mesh)?;
    model::check_dual(dual)?;
    let layout = Layout::new(view);
    let (left, right) = layout.halves();
    let scene = solid::build(
        &checked,
        view,
        left,
        png_supersampling(view),
        layout.unit,
        layout.label_size,
    );
    let mut p = white_pixmap(view)?;
    scene.draw_png(&mut p, view);
    dual::draw_dual(&mut p, dual, view, right, layout.unit, layout.label_size);
    layout.draw_title(&mut p);
    encode(p)
}

/// Draws the solid (left half) and its dual image (right half) with the same rotation, as SVG.
pub fn render_pair_svg(
    mesh: &RenderMesh,
    dual: &DualImage,
    view: &View,
) -> Result<String, RenderError> {
    view::check_view(view)?;
    let checked = model::check_mesh(mesh)?;
    model::check_dual(dual)?;
    let layout = Layout::new(view);
    let (left, right) = layout.halves();
    let scene = solid::build(
        &checked,
        view,
        left,
        SVG_SUPERSAMPLING,
        layout.unit,
        layout.label_size,
    );
    let mut p = svg_open(view);
    scene.draw_svg(&mut p, view, mesh);
    dual::draw_dual(&mut p, dual, view, right, layout.unit, layout.label_size);
    layout.draw_title(&mut p);
    Ok(svg_close(p))
}

/// Draws a graph at the positions it carries as PNG bytes (`view` gives the size and the title; its angles
/// do not apply).
pub fn render_graph_png(g: &GraphPicture, view: &View) -> Result<Vec<u8>, RenderError> {
    view::check_view(view)?;
    graph::check_graph(g)?;
    let layout = Layout::new(view);
    let mut p = white_pixmap(view)?;
    graph::draw_graph(&mut p, g, layout.content, layout.unit, layout.label_size);
    layout.draw_title(&mut p);
    encode(p)
}

/// Draws a graph as an SVG document (arcs are one path of class `graph-arcs`, nodes `<circle>`s, labels
/// text of class `graph-label`).
pub fn render_graph_svg(g: &GraphPicture, view: &View) -> Result<String, RenderError> {
    view::check_view(view)?;
    graph::check_graph(g)?;
    let layout = Layout::new(view);
    let mut p = svg_open(view);
    graph::draw_graph(&mut p, g, layout.content, layout.unit, layout.label_size);
    layout.draw_title(&mut p);
    Ok(svg_close(p))
}
