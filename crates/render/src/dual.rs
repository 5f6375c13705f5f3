//! Drawing the dual spherical image: unit sphere outline, chords between dual points (depth-cued),
//! dots with labels.

use crate::camera::{Camera, Rect};
use crate::font::{text_width, Align};
use crate::layout::inset;
use crate::model::DualImage;
use crate::painter::{mix, Painter, Rgb, Stroke};
use crate::View;

/// Fill of the sphere's disc.
const SPHERE_FILL: Rgb = [244, 247, 251];
/// Outline of the sphere's disc.
const SPHERE_OUTLINE: Rgb = [170, 182, 200];
/// Chord colour far from the eye.
const ARC_FAR: Rgb = [206, 211, 222];
/// Chord colour near the eye.
const ARC_NEAR: Rgb = [36, 48, 84];
/// Dot colour far from the eye.
const DOT_FAR: Rgb = [236, 186, 176];
/// Dot colour near the eye.
const DOT_NEAR: Rgb = [196, 48, 36];
/// Label colour far from the eye.
const LABEL_FAR: Rgb = [150, 156, 168];
/// Label colour near the eye.
const LABEL_NEAR: Rgb = [20, 24, 36];

/// Radius of a dot at nearness `t` (0 farthest, 1 nearest).
fn dot_radius(t: f64, unit: f64) -> f64 {
    (2.6 + 2.4 * t) * unit
}

/// Draws a checked dual image fitted into `frame`, orthographic, with the view's rotation.
pub(crate) fn draw_dual(
    painter: &mut dyn Painter,
    dual: &DualImage,
    view: &View,
    frame: Rect,
    unit: f64,
    label_size: f64,
) {
    let mut camera = Camera::new(view.azimuth_deg, view.elevation_deg, [0.0; 3]);
    let eye: Vec<[f64; 3]> = dual.points.iter().map(|&p| camera.eye_coords(p)).collect();
    let mx = eye.iter().map(|p| p[0].abs()).fold(1.0, f64::max);
    let my = eye.iter().map(|p| p[1].abs()).fold(1.0, f64::max);
    let has_labels = !dual.labels.is_empty();
    let pad = if has_labels {
        label_size * 1.6
    } else {
        6.0 * unit
    };
    camera.fit([-mx, -my, mx, my], inset(frame, pad));
    draw_sphere(painter, &camera, unit);
    // Depth cue: 0 at the farthest possible point, 1 at the nearest.
    let reach = eye.iter().map(|p| p[2].abs()).fold(1.0, f64::max);
    let nearness = |z: f64| 0.5 + 0.5 * z / reach;
    let screen: Vec<[f64; 2]> = dual
        .points
        .iter()
        .map(|&p| {
            let q = camera.project(p);
            [q.x, q.y]
        })
        .collect();
    let mut arcs: Vec<(f64, [usize; 2])> = dual
        .arcs
        .iter()
        .map(|&[a, b]| (nearness(0.5 * (eye[a][2] + eye[b][2])), [a, b]))
        .collect();
    arcs.sort_by(|x, y| x.0.total_cmp(&y.0));
    for (t, [a, b]) in arcs {
        let stroke = Stroke {
            color: mix(ARC_FAR, ARC_NEAR, t),
            opacity: 1.0,
            width: (0.7 + 1.1 * t) * unit,
            dash: None,
        };
        painter.lines("dual-arc", &[(screen[a], screen[b])], &stroke);
    }
    let mut order: Vec<(f64, usize)> = eye
        .iter()
        .enumerate()
        .map(|(i, p)| (nearness(p[2]), i))
        .collect();
    order.sort_by(|x, y| x.0.total_cmp(&y.0));
    for &(t, i) in &order {
        let outline = Stroke {
            color: [255, 255, 255],
            opacity: 1.0,
            width: 0.9 * unit,
            dash: None,
        };
        painter.circle(
            screen[i],
            dot_radius(t, unit),
            Some(mix(DOT_FAR, DOT_NEAR, t)),
            Some(&outline),
        );
    }
    let bounds = Rect {
        x: frame.x - pad,
        y: frame.y - pad,
        w: frame.w + 2.0 * pad,
        h: frame.h + 2.0 * pad,
    };
    // Drawn far to near like the dots.
    for label in place_labels(dual, &order, &screen, bounds, unit, label_size)
        .into_iter()
        .rev()
    {
        painter.text(
            "dual-label",
            label.text,
            label.at,
            label.size,
            mix(LABEL_FAR, LABEL_NEAR, label.t),
            Align::Left,
            true,
        );
    }
}

/// Draws the unit sphere's disc around the projected origin.
fn draw_sphere(painter: &mut dyn Painter, camera: &Camera, unit: f64) {
    let origin = camera.project([0.0; 3]);
    painter.circle(
        [origin.x, origin.y],
        camera.scale(),
        Some(SPHERE_FILL),
        Some(&Stroke {
            color: SPHERE_OUTLINE,
            opacity: 1.0,
            width: 1.2 * unit,
            dash: None,
        }),
    );
}

/// A label given its place.
struct Label<'a> {
    /// Nearness of its dot (0 farthest, 1 nearest).
    t: f64,
    text: &'a str,
    /// Where its text starts (left end, vertical centre).
    at: [f64; 2],
    /// Cap height.
    size: f64,
}

/// Places the labels: nearest points first claim their place, at one of the four corners around the dot; a
/// label that would overlap one already placed everywhere is left out (crowded clusters stay readable).
/// `order` lists (nearness, point) far to near; the labels come near to far.
fn place_labels<'a>(
    dual: &'a DualImage,
    order: &[(f64, usize)],
    screen: &[[f64; 2]],
    bounds: Rect,
    unit: f64,
    label_size: f64,
) -> Vec<Label<'a>> {
    let mut placed: Vec<[f64; 4]> = Vec::new();
    let mut chosen = Vec::new();
    for &(t, i) in order.iter().rev() {
        let Some(text) = dual.labels.get(i).filter(|s| !s.is_empty()) else {
            continue;
        };
        let r = dot_radius(t, unit);
        let size = label_size * (0.75 + 0.2 * t);
        let w = text_width(text, size);
        let (x, y) = (screen[i][0], screen[i][1]);
        let (dx, dy) = (r + 1.5 * unit, r + size * 0.4);
        // Upper right first, then the other three corners around the dot.
        let candidates = [
            [x + dx, y - dy],
            [x + dx, y + dy],
            [x - dx - w, y - dy],
            [x - dx - w, y + dy],
        ];
        let free = |at: &[f64; 2], inside_only: bool| {
            let rect = [
                at[0] - 1.0,
                at[1] - size * 0.6,
                at[0] + w + 1.0,
                at[1] + size * 0.6,
            ];
            let clear = placed
                .iter()
                .all(|q| rect[0] >= q[2] || q[0] >= rect[2] || rect[1] >= q[3] || q[1] >= rect[3]);
            let inside = rect[0] >= bounds.x
                && rect[2] <= bounds.x + bounds.w
                && rect[1] >= bounds.y
                && rect[3] <= bounds.y + bounds.h;
            (clear && (inside || !inside_only)).then_some(rect)
        };
        // Prefer a corner that keeps the label inside the frame (with its padding).
        let spot = [true, false].into_iter().find_map(|inside_only| {
            candidates
                .iter()
                .find_map(|at| free(at, inside_only).map(|r| (*at, r)))
        });
        if let Some((at, rect)) = spot {
            placed.push(rect);
            chosen.push(Label { t, text, at, size });
        }
    }
    chosen
}
