//! Drawing the solid: raster faces with flat Lambert shading, depth-tested edges, face labels.

use crate::camera::{Camera, Projected, Rect};
use crate::edges::{edge_spans, faces_by_side, EdgeSpans};
use crate::font::Align;
use crate::model::CheckedMesh;
use crate::painter::{mix, Painter, PngPainter, Rgb, Stroke, SvgPainter};
use crate::raster::Raster;
use crate::triangulate::triangulate_in_plane;
use crate::{HiddenEdges, View};
use steinitz_base::vec3::{dot, normalize};

/// The default face colour: a soft blue-grey.
pub const DEFAULT_FACE_COLOR: [u8; 3] = [178, 200, 230];
/// Colour of visible edges.
const VISIBLE_EDGE: Rgb = [28, 32, 44];
/// Colour of hidden (dashed) edges.
const HIDDEN_EDGE: Rgb = [40, 48, 70];
/// Colour of face labels.
const LABEL_COLOR: Rgb = [20, 24, 36];

/// Everything needed to draw a solid, computed once for either back end.
pub(crate) struct SolidScene {
    /// Depth and face-id buffer.
    pub raster: Raster,
    /// Shaded colour per face.
    pub colors: Vec<Rgb>,
    /// Projected vertices.
    pub projected: Vec<Projected>,
    /// Visible and hidden edge pieces.
    pub spans: EdgeSpans,
    /// Labels to draw: text, position, cap height.
    pub labels: Vec<(String, [f64; 2], f64)>,
    /// Samples won by each face in the raster.
    pub seen: Vec<usize>,
    /// Line-width unit.
    pub unit: f64,
    /// Triangles rasterized per face (empty for skipped back faces) and the depth push they got.
    pub triangles: Vec<(Vec<[usize; 3]>, f64)>,
}

/// Flat Lambert shade of a face with unit normal `n` (eye coordinates), key light from upper left front
/// plus a weak fill light from the right and ambient light. Faces seen from their back get the back's shade.
fn shade(base: Rgb, n_eye: [f64; 3]) -> Rgb {
    let n = if n_eye[2] < 0.0 {
        n_eye.map(|c| -c)
    } else {
        n_eye
    };
    let key = normalize([-0.62, 0.58, 0.55]).unwrap_or([0.0, 0.0, 1.0]);
    let fill = normalize([0.8, -0.2, 0.55]).unwrap_or([0.0, 0.0, 1.0]);
    let light = 0.52 + 0.5 * dot(n, key).max(0.0) + 0.16 * dot(n, fill).max(0.0);
    let lit = base.map(|c| (c as f64 * light.min(1.1)).min(255.0).round() as u8);
    // Lift all shades slightly towards white: softer look, still distinct.
    mix(lit, [255, 255, 255], 0.1)
}

/// Builds the scene of a checked mesh fitted into `frame` with `ss × ss` supersampling.
pub(crate) fn build(
    checked: &CheckedMesh<'_>,
    view: &View,
    frame: Rect,
    ss: usize,
    unit: f64,
    label_size: f64,
) -> SolidScene {
    let mesh = checked.mesh;
    let camera = Camera::looking_at(
        view.azimuth_deg,
        view.elevation_deg,
        view.perspective,
        &mesh.positions,
        frame,
    );
    let projected: Vec<Projected> = mesh.positions.iter().map(|&p| camera.project(p)).collect();
    let mut raster = Raster::new(
        Rect {
            x: frame.x - 2.0,
            y: frame.y - 2.0,
            w: frame.w + 4.0,
            h: frame.h + 4.0,
        },
        ss,
    );
    let (lo, hi) = projected
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| {
            (lo.min(p.depth), hi.max(p.depth))
        });
    let range = (hi - lo).max(1e-12);
    let sides = faces_by_side(mesh);
    // On a closed surface (every side shared by exactly two faces) back faces are never seen: skip them.
    let closed = sides.values().all(|f| f.len() == 2);
    let mut colors = Vec::with_capacity(mesh.faces.len());
    let mut triangles = vec![(Vec::new(), 0.0); mesh.faces.len()];
    for (fi, f) in mesh.faces.iter().enumerate() {
        let n = checked.normals[fi];
        let front = camera.faces_eye(n, mesh.positions[f.loops[0][0]]);
        colors.push(shade(
            f.color.unwrap_or(DEFAULT_FACE_COLOR),
            camera.rotate(n),
        ));
        if closed && !front {
            continue;
        }
        let push = if front { 0.0 } else { 1e-5 * range };
        let tris = triangulate_in_plane(mesh, f, n);
        for t in &tris {
            let [a, b, c] = t.map(|i| projected[i]);
            raster.fill_triangle(a, b, c, fi as u32, push);
        }
        triangles[fi] = (tris, push);
    }
    let bias = 0.004 * range;
    let no_faces: Vec<u32> = Vec::new();
    let edges: Vec<(Projected, Projected, &[u32])> = mesh
        .edges
        .iter()
        .map(|&[a, b]| {
            let own = sides.get(&(a.min(b), a.max(b))).unwrap_or(&no_faces);
            (projected[a], projected[b], own.as_slice())
        })
        .collect();
    let spans = edge_spans(&raster, &edges, bias);
    let seen = raster.face_sample_counts(mesh.faces.len());
    let mut labels = Vec::new();
    if view.show_face_labels {
        let anchors = raster.label_anchors(mesh.faces.len());
        for (fi, f) in mesh.faces.iter().enumerate() {
            let (Some(text), Some((at, clearance))) = (&f.label, anchors[fi]) else {
                continue;
            };
            if text.is_empty() {
                continue;
            }
            let width_units = crate::font::text_width(text, 6.0) / 6.0;
            // Fit the label inside the clear disc around the anchor.
            let fit = clearance * 1.6 / (width_units.max(1.0) * 0.6 + 0.6);
            let size = label_size.min(fit);
            if size >= 6.0 {
                labels.push((text.clone(), at, size));
            }
        }
    }
    // Dense meshes (short edges on screen) get thinner lines so the faces still show.
    let lengths: Vec<f64> = mesh
        .edges
        .iter()
        .map(|&[a, b]| (projected[a].x - projected[b].x).hypot(projected[a].y - projected[b].y))
        .collect();
    let mean_length = lengths.iter().sum::<f64>() / lengths.len().max(1) as f64;
    let unit = if lengths.is_empty() {
        unit
    } else {
        unit * (mean_length / (25.0 * unit)).clamp(0.4, 1.0)
    };
    SolidScene {
        raster,
        colors,
        projected,
        spans,
        labels,
        seen,
        unit,
        triangles,
    }
}

impl SolidScene {
    /// Draws edges (hidden ones first, if dashed) and labels.
    fn draw_lines_and_labels(&self, painter: &mut dyn Painter, view: &View) {
        let u = self.unit;
        if view.hidden_edges == HiddenEdges::Dashed {
            let hidden = Stroke {
                color: HIDDEN_EDGE,
                opacity: 0.45,
                width: 1.0 * u,
                dash: Some([5.0 * u, 4.0 * u]),
            };
            painter.lines("hidden-edges", &self.spans.hidden, &hidden);
        }
        let visible = Stroke {
            color: VISIBLE_EDGE,
            opacity: 1.0,
            width: 1.7 * u,
            dash: None,
        };
        painter.lines("visible-edges", &self.spans.visible, &visible);
        for (text, at, size) in &self.labels {
            painter.text(
                "face-label",
                text,
                *at,
                *size,
                LABEL_COLOR,
                Align::Center,
                true,
            );
        }
    }

    /// Draws the scene into a PNG painter: resolved raster, then lines and labels.
    pub fn draw_png(&self, painter: &mut PngPainter, view: &View) {
        let width = painter.pixmap.width() as usize;
        self.raster
            .resolve_into(painter.pixmap.data_mut(), width, &self.colors);
        self.draw_lines_and_labels(painter, view);
    }

    /// Back-to-front drawing order of the faces that won samples: a face partly hidden by another is drawn
    /// before it (from the depth buffer), otherwise farther mean depth first; cycles are broken by depth.
    fn svg_order(&self, mesh: &crate::RenderMesh) -> Vec<usize> {
        let n = mesh.faces.len();
        let depth: Vec<f64> = mesh
            .faces
            .iter()
            .map(|f| {
                f.loops[0]
                    .iter()
                    .map(|&i| self.projected[i].depth)
                    .sum::<f64>()
                    / f.loops[0].len() as f64
            })
            .collect();
        let visible: Vec<usize> = (0..n).filter(|&f| self.seen[f] > 0).collect();
        let mut after: Vec<Vec<usize>> = vec![Vec::new(); n];
        let mut pending = vec![0usize; n];
        for &f in &visible {
            let (tris, push) = &self.triangles[f];
            let mut fronts: Vec<usize> = Vec::new();
            for t in tris {
                let [a, b, c] = t.map(|i| self.projected[i]);
                for w in self.raster.faces_in_front_of(a, b, c, *push) {
                    let w = w as usize;
                    if w != f && !fronts.contains(&w) {
                        fronts.push(w);
                    }
                }
            }
            for w in fronts {
                after[f].push(w);
                pending[w] += 1;
            }
        }
        let mut done = vec![false; n];
        let mut order = Vec::with_capacity(visible.len());
        while order.len() < visible.len() {
            let farthest = |ready: bool| {
                visible
                    .iter()
                    .copied()
                    .filter(|&f| !done[f] && (!ready || pending[f] == 0))
                    .max_by(|&a, &b| depth[a].total_cmp(&depth[b]))
            };
            let Some(f) = farthest(true).or_else(|| farthest(false)) else {
                break;
            };
            done[f] = true;
            order.push(f);
            for &w in &after[f] {
                pending[w] = pending[w].saturating_sub(1);
            }
        }
        order
    }

    /// Draws the scene into an SVG painter: the faces that won samples in the raster, back to front
    /// (see [`SolidScene::svg_order`]), then lines and labels.
    pub fn draw_svg(&self, painter: &mut SvgPainter, view: &View, mesh: &crate::RenderMesh) {
        for fi in self.svg_order(mesh) {
            let loops: Vec<Vec<[f64; 2]>> = mesh.faces[fi]
                .loops
                .iter()
                .map(|l| {
                    l.iter()
                        .map(|&i| [self.projected[i].x, self.projected[i].y])
                        .collect()
                })
                .collect();
            painter.polygon(
                "face",
                &loops,
                self.colors[fi],
                &format!(r#"data-face="{fi}""#),
            );
        }
        self.draw_lines_and_labels(painter, view);
    }
}
