//! steinitz-render: pictures of polyhedra and of their dual spherical images, as PNG and SVG.
//!
//! Input is plain floating-point geometry ([`RenderMesh`], [`DualImage`]); pictures are for display only.
//! A solid of any size that `f64` holds is drawn alike: meshes much smaller or larger than unit size (a
//! largest half side outside `2^-16` to `2^32`) are centred and scaled by a power of two first.
//! PNG pictures come from a small software rasterizer (ear-clipped faces, supersampled depth buffer, flat
//! Lambert shading) with depth-tested, anti-aliased edges drawn by tiny-skia and labels in a built-in
//! stroke font, so no system fonts are needed. SVG pictures draw the faces back to front in an order
//! taken from the same depth buffer, and take the visible and hidden edge pieces from it too.
//!
//! The cargo feature `fixtures` (off by default; the crate's own tests, examples and benchmarks turn it on)
//! adds `samples`: small hand-built meshes, a plain OFF reader for pictures and the dual image of a convex mesh.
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
mod panels;
mod raster;
#[cfg(feature = "fixtures")]
pub mod samples;
mod solid;
mod triangulate;
mod view;

pub use error::RenderError;
pub use graph::GraphPicture;
pub use model::{DualImage, RenderFace, RenderMesh};
pub use panels::{graph_panel_grid, GraphPanel};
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

/// A picture format: how its painter starts, draws a solid's scene and ends as the file's content. Every
/// picture is drawn once, generically, for both formats.
trait Backend: painter::Painter + Sized {
    /// A finished picture (PNG bytes, SVG text).
    type Output;
    /// Supersampling per axis of the solid's face raster.
    fn supersampling(view: &View) -> usize;
    /// An empty white picture of the view's size.
    fn open(view: &View) -> Result<Self, RenderError>;
    /// Draws the scene of `mesh`.
    fn draw_scene(&mut self, scene: &solid::SolidScene, view: &View, mesh: &RenderMesh);
    /// The finished picture.
    fn finish(self) -> Result<Self::Output, RenderError>;
}

impl Backend for PngPainter {
    type Output = Vec<u8>;

    fn supersampling(view: &View) -> usize {
        png_supersampling(view)
    }

    fn open(view: &View) -> Result<Self, RenderError> {
        white_pixmap(view)
    }

    fn draw_scene(&mut self, scene: &solid::SolidScene, view: &View, _mesh: &RenderMesh) {
        scene.draw_png(self, view);
    }

    fn finish(self) -> Result<Vec<u8>, RenderError> {
        encode(self)
    }
}

impl Backend for SvgPainter {
    type Output = String;

    fn supersampling(_view: &View) -> usize {
        SVG_SUPERSAMPLING
    }

    fn open(view: &View) -> Result<Self, RenderError> {
        Ok(svg_open(view))
    }

    fn draw_scene(&mut self, scene: &solid::SolidScene, view: &View, mesh: &RenderMesh) {
        scene.draw_svg(self, view, mesh);
    }

    fn finish(self) -> Result<String, RenderError> {
        Ok(svg_close(self))
    }
}

/// Draws `mesh` as seen by `view` alone, in either format.
fn render_solid<B: Backend>(mesh: &RenderMesh, view: &View) -> Result<B::Output, RenderError> {
    view::check_view(view)?;
    let (mesh, _) = model::display_mesh(mesh);
    let mesh = mesh.as_ref();
    let checked = model::check_mesh(mesh)?;
    let layout = Layout::new(view);
    let scene = solid::build(
        &checked,
        view,
        layout.content,
        B::supersampling(view),
        layout.unit,
        layout.label_size,
    );
    let mut p = B::open(view)?;
    p.draw_scene(&scene, view, mesh);
    layout.draw_title(&mut p);
    p.finish()
}

/// Draws `mesh` as seen by `view` and returns PNG bytes (RGBA, `view.width × view.height`).
pub fn render_png(mesh: &RenderMesh, view: &View) -> Result<Vec<u8>, RenderError> {
    render_solid::<PngPainter>(mesh, view)
}

/// Draws `mesh` as seen by `view` and returns an SVG document. Faces are `<path class="face">` elements
/// (only faces with a visible part), edges are grouped in paths of class `visible-edges` and `hidden-edges`.
pub fn render_svg(mesh: &RenderMesh, view: &View) -> Result<String, RenderError> {
    render_solid::<SvgPainter>(mesh, view)
}

/// Where the world point `p` lands (picture pixels, `y` down) in the picture [`render_png`] or
/// [`render_svg`] draws of `mesh` with `view` (for overlays and tests).
pub fn picture_position(
    mesh: &RenderMesh,
    view: &View,
    p: [f64; 3],
) -> Result<[f64; 2], RenderError> {
    view::check_view(view)?;
    let (mesh, moved) = model::display_mesh(mesh);
    model::check_mesh(&mesh)?;
    let p = moved.map_or(p, |n| n.apply(p));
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

/// Draws the dual spherical image (orthographic, with the view's rotation) alone, in either format.
fn render_dual<B: Backend>(dual: &DualImage, view: &View) -> Result<B::Output, RenderError> {
    view::check_view(view)?;
    model::check_dual(dual)?;
    let layout = Layout::new(view);
    let mut p = B::open(view)?;
    dual::draw_dual(
        &mut p,
        dual,
        view,
        layout.content,
        layout.unit,
        layout.label_size,
    );
    layout.draw_title(&mut p);
    p.finish()
}

/// Draws the dual spherical image (orthographic, with the view's rotation) as PNG bytes.
pub fn render_dual_png(dual: &DualImage, view: &View) -> Result<Vec<u8>, RenderError> {
    render_dual::<PngPainter>(dual, view)
}

/// Draws the dual spherical image as an SVG document (dots are `<circle>`, chords paths of class `dual-arc`).
pub fn render_dual_svg(dual: &DualImage, view: &View) -> Result<String, RenderError> {
    render_dual::<SvgPainter>(dual, view)
}

/// Draws the solid (left half) and its dual image (right half) with the same rotation, in either format.
fn render_pair<B: Backend>(
    mesh: &RenderMesh,
    dual: &DualImage,
    view: &View,
) -> Result<B::Output, RenderError> {
    view::check_view(view)?;
    let (mesh, _) = model::display_mesh(mesh);
    let mesh = mesh.as_ref();
    let checked = model::check_mesh(mesh)?;
    model::check_dual(dual)?;
    let layout = Layout::new(view);
    let (left, right) = layout.halves();
    let scene = solid::build(
        &checked,
        view,
        left,
        B::supersampling(view),
        layout.unit,
        layout.label_size,
    );
    let mut p = B::open(view)?;
    p.draw_scene(&scene, view, mesh);
    dual::draw_dual(&mut p, dual, view, right, layout.unit, layout.label_size);
    layout.draw_title(&mut p);
    p.finish()
}

/// Draws the solid (left half) and its dual image (right half) with the same rotation, as PNG bytes.
pub fn render_pair_png(
    mesh: &RenderMesh,
    dual: &DualImage,
    view: &View,
) -> Result<Vec<u8>, RenderError> {
    render_pair::<PngPainter>(mesh, dual, view)
}

/// Draws the solid (left half) and its dual image (right half) with the same rotation, as SVG.
pub fn render_pair_svg(
    mesh: &RenderMesh,
    dual: &DualImage,
    view: &View,
) -> Result<String, RenderError> {
    render_pair::<SvgPainter>(mesh, dual, view)
}

/// Draws a graph at the positions it carries, in either format.
fn render_graph<B: Backend>(g: &GraphPicture, view: &View) -> Result<B::Output, RenderError> {
    view::check_view(view)?;
    graph::check_graph(g)?;
    let layout = Layout::new(view);
    let mut p = B::open(view)?;
    graph::draw_graph(&mut p, g, layout.content, layout.unit, layout.label_size);
    layout.draw_title(&mut p);
    p.finish()
}

/// Draws a graph at the positions it carries as PNG bytes (`view` gives the size and the title; its angles
/// do not apply).
pub fn render_graph_png(g: &GraphPicture, view: &View) -> Result<Vec<u8>, RenderError> {
    render_graph::<PngPainter>(g, view)
}

/// Draws a graph as an SVG document (arcs are one path of class `graph-arcs`, nodes `<circle>`s, labels
/// text of class `graph-label`).
pub fn render_graph_svg(g: &GraphPicture, view: &View) -> Result<String, RenderError> {
    render_graph::<SvgPainter>(g, view)
}

/// Draws several graphs side by side in a grid of panels ([`graph_panel_grid`]), in either format.
fn render_graph_panels<B: Backend>(
    panels: &[GraphPanel],
    view: &View,
) -> Result<B::Output, RenderError> {
    view::check_view(view)?;
    panels::check_panels(panels)?;
    let layout = Layout::new(view);
    let mut p = B::open(view)?;
    panels::draw_panels(&mut p, panels, layout.content);
    layout.draw_title(&mut p);
    p.finish()
}

/// Draws several graphs, each in its panel with its title and its dashed arcs, as PNG bytes (`view` gives the
/// size and the title over all panels; its angles do not apply).
pub fn render_graph_panels_png(panels: &[GraphPanel], view: &View) -> Result<Vec<u8>, RenderError> {
    render_graph_panels::<PngPainter>(panels, view)
}

/// Draws several graphs in panels as an SVG document (panel titles are text of class `panel-title`, solid arcs
/// paths of class `graph-arcs`, dashed arcs of class `virtual-arcs`, labels of class `graph-label`).
pub fn render_graph_panels_svg(panels: &[GraphPanel], view: &View) -> Result<String, RenderError> {
    render_graph_panels::<SvgPainter>(panels, view)
}
