//! Several graph pictures in one: a grid of panels, each with its own title, some arcs dashed, parallel arcs
//! fanned out so that each can be seen.

use crate::camera::Rect;
use crate::font::{text_width, Align};
use crate::graph::{check_graph, GraphPicture};
use crate::layout::inset;
use crate::painter::{Painter, Rgb, Stroke};
use crate::RenderError;

/// One panel of [`crate::render_graph_panels_png`] and [`crate::render_graph_panels_svg`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GraphPanel {
    /// The graph and its node positions (each panel fitted on its own).
    pub picture: GraphPicture,
    /// For each arc of `picture.arcs`, whether it is drawn dashed; arcs past the end of the list are solid.
    pub dashed: Vec<bool>,
    /// The panel's title, drawn above its graph.
    pub title: String,
}

const ARC_COLOR: Rgb = [52, 74, 120];
const DASHED_COLOR: Rgb = [196, 84, 40];
const NODE_FILL: Rgb = [255, 255, 255];
const NODE_OUTLINE: Rgb = [30, 34, 44];
const LABEL_COLOR: Rgb = [30, 34, 44];
const FRAME_COLOR: Rgb = [200, 204, 212];

/// Columns and rows of the grid for `count` panels: as square as possible, filled row by row.
pub fn graph_panel_grid(count: usize) -> (usize, usize) {
    let count = count.max(1);
    let mut cols = 1;
    while cols * cols < count {
        cols += 1;
    }
    (cols, count.div_ceil(cols))
}

/// Checks every panel's graph.
pub(crate) fn check_panels(panels: &[GraphPanel]) -> Result<(), RenderError> {
    if panels.is_empty() {
        return Err(RenderError::EmptyGraph);
    }
    panels.iter().try_for_each(|p| check_graph(&p.picture))
}

/// Draws the checked panels in a grid over `content`.
pub(crate) fn draw_panels(painter: &mut dyn Painter, panels: &[GraphPanel], content: Rect) {
    let (cols, rows) = graph_panel_grid(panels.len());
    let (cw, ch) = (content.w / cols as f64, content.h / rows as f64);
    for (i, panel) in panels.iter().enumerate() {
        let cell = Rect {
            x: content.x + (i % cols) as f64 * cw,
            y: content.y + (i / cols) as f64 * ch,
            w: cw,
            h: ch,
        };
        draw_panel(painter, panel, inset(cell, 0.02 * cw.min(ch)));
    }
}

/// Draws the light frame of `cell` and `title` at its top; returns the height of the title band.
fn draw_frame_and_title(painter: &mut dyn Painter, title: &str, cell: Rect, unit: f64) -> f64 {
    let short = cell.w.min(cell.h);
    let corners = [
        [cell.x, cell.y],
        [cell.x + cell.w, cell.y],
        [cell.x + cell.w, cell.y + cell.h],
        [cell.x, cell.y + cell.h],
    ];
    let frame: Vec<([f64; 2], [f64; 2])> =
        (0..4).map(|k| (corners[k], corners[(k + 1) % 4])).collect();
    painter.lines(
        "panel-frame",
        &frame,
        &Stroke {
            color: FRAME_COLOR,
            opacity: 1.0,
            width: unit,
            dash: None,
        },
    );
    let per_pixel = text_width(title, 1.0).max(1e-9);
    let title_size = (short * 0.045)
        .clamp(6.0, 28.0)
        .min(0.92 * cell.w / per_pixel);
    let band = title_size * 2.4;
    painter.text(
        "panel-title",
        title,
        [cell.x + cell.w / 2.0, cell.y + band / 2.0],
        title_size,
        LABEL_COLOR,
        Align::Center,
        false,
    );
    band
}

/// Draws one panel into `cell`: a light frame, the title at the top, the graph below it.
fn draw_panel(painter: &mut dyn Painter, panel: &GraphPanel, cell: Rect) {
    let short = cell.w.min(cell.h);
    let unit = (short / 420.0).clamp(0.5, 4.0);
    let band = draw_frame_and_title(painter, &panel.title, cell, unit);
    let label_size = (short * 0.05).clamp(7.0, 26.0);
    let body = Rect {
        x: cell.x,
        y: cell.y + band,
        w: cell.w,
        h: (cell.h - band).max(2.0),
    };
    let g = &panel.picture;
    let pad = if g.labels.is_empty() {
        10.0 * unit
    } else {
        label_size * 1.8
    };
    let screen = fit(&g.positions, inset(body, pad));
    let n = g.positions.len();
    let radius = unit
        * if n <= 60 {
            5.0
        } else if n <= 600 {
            2.8
        } else {
            1.3
        };
    let (mut solid, mut dashed) = (Vec::new(), Vec::new());
    for (i, path) in arc_paths(g, &screen, 6.0 * radius).into_iter().enumerate() {
        let into = if panel.dashed.get(i).copied().unwrap_or(false) {
            &mut dashed
        } else {
            &mut solid
        };
        into.extend(path.windows(2).map(|w| (w[0], w[1])));
    }
    let width = 1.6 * unit * if n > 2000 { 0.5 } else { 1.0 };
    painter.lines(
        "graph-arcs",
        &solid,
        &Stroke {
            color: ARC_COLOR,
            opacity: 1.0,
            width,
            dash: None,
        },
    );
    painter.lines(
        "virtual-arcs",
        &dashed,
        &Stroke {
            color: DASHED_COLOR,
            opacity: 1.0,
            width: width * 1.2,
            dash: Some([7.0 * unit, 5.0 * unit]),
        },
    );
    if n <= 20_000 {
        let outline = Stroke {
            color: NODE_OUTLINE,
            opacity: 1.0,
            width: 1.1 * unit,
            dash: None,
        };
        for &p in &screen {
            painter.circle(p, radius, Some(NODE_FILL), Some(&outline));
        }
    }
    for (label, &p) in g.labels.iter().zip(&screen) {
        painter.text(
            "graph-label",
            label,
            [
                p[0] + radius + 0.25 * label_size,
                p[1] - radius - 0.35 * label_size,
            ],
            label_size * 0.8,
            LABEL_COLOR,
            Align::Left,
            true,
        );
    }
}

/// The positions fitted into `frame` (same scale on both axes, `y` up in the drawing, down in the picture).
fn fit(positions: &[[f64; 2]], frame: Rect) -> Vec<[f64; 2]> {
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in positions {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // a drawing flat in one direction (two nodes) is fitted as if it were half as high as wide, leaving room
    // for the arcs fanned out across it
    let widest = (hi[0] - lo[0]).max(hi[1] - lo[1]).max(1e-12);
    let span = [
        (hi[0] - lo[0]).max(0.5 * widest),
        (hi[1] - lo[1]).max(0.5 * widest),
    ];
    let scale = (frame.w / span[0]).min(frame.h / span[1]);
    positions
        .iter()
        .map(|p| {
            [
                frame.x + 0.5 * frame.w + scale * (p[0] - 0.5 * (lo[0] + hi[0])),
                frame.y + 0.5 * frame.h - scale * (p[1] - 0.5 * (lo[1] + hi[1])),
            ]
        })
        .collect()
}

/// Each arc as a polyline on the screen: straight when it is the only arc between its two nodes, otherwise bent
/// through a point beside the midpoint, the arcs of one pair spread `spacing` apart (loops are left out).
fn arc_paths(g: &GraphPicture, screen: &[[f64; 2]], spacing: f64) -> Vec<Vec<[f64; 2]>> {
    let key = |[a, b]: [usize; 2]| (a.min(b), a.max(b));
    let mut keys: Vec<(usize, usize)> = g.arcs.iter().map(|&e| key(e)).collect();
    keys.sort_unstable();
    let bundle = |k: (usize, usize)| {
        let first = keys.partition_point(|&x| x < k);
        keys.partition_point(|&x| x <= k) - first
    };
    let mut seen: std::collections::HashMap<(usize, usize), usize> =
        std::collections::HashMap::new();
    g.arcs
        .iter()
        .map(|&e| {
            let k = key(e);
            let (a, b) = (screen[k.0], screen[k.1]);
            let size = bundle(k);
            let slot = seen.entry(k).or_insert(0);
            let i = *slot;
            *slot += 1;
            if k.0 == k.1 {
                return Vec::new();
            }
            if size == 1 {
                return vec![a, b];
            }
            let d = [b[0] - a[0], b[1] - a[1]];
            let len = (d[0] * d[0] + d[1] * d[1]).sqrt().max(1e-9);
            let normal = [-d[1] / len, d[0] / len];
            let step = spacing.min(0.8 * len / size as f64);
            let off = (i as f64 - 0.5 * (size - 1) as f64) * step * 2.0;
            let mid = [
                0.5 * (a[0] + b[0]) + off * normal[0],
                0.5 * (a[1] + b[1]) + off * normal[1],
            ];
            vec![a, mid, b]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{render_graph_panels_png, render_graph_panels_svg, View};

    fn panels() -> Vec<GraphPanel> {
        let triangle = GraphPicture {
            positions: vec![[0.0, 0.0], [1.0, 0.0], [0.5, 0.8]],
            arcs: vec![[0, 1], [1, 2], [2, 0]],
            labels: ["0", "1", "2"].map(String::from).to_vec(),
        };
        let bond = GraphPicture {
            positions: vec![[0.0, 0.0], [1.0, 0.0]],
            arcs: vec![[0, 1], [0, 1], [1, 0]],
            labels: ["1", "5"].map(String::from).to_vec(),
        };
        vec![
            GraphPanel {
                picture: triangle,
                dashed: vec![false, false, true],
                title: "S part".into(),
            },
            GraphPanel {
                picture: bond,
                dashed: vec![false, true],
                title: "P part".into(),
            },
        ]
    }

    #[test]
    fn grids_are_as_square_as_possible() {
        assert_eq!(graph_panel_grid(1), (1, 1));
        assert_eq!(graph_panel_grid(2), (2, 1));
        assert_eq!(graph_panel_grid(3), (2, 2));
        assert_eq!(graph_panel_grid(5), (3, 2));
        assert_eq!(graph_panel_grid(10), (4, 3));
    }

    #[test]
    fn panels_have_titles_dashed_arcs_and_spread_parallel_arcs() {
        let view = View {
            width: 800,
            height: 400,
            ..View::default()
        };
        let svg = render_graph_panels_svg(&panels(), &view).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let class = |c: &str| {
            doc.descendants()
                .filter(|n| n.attribute("class") == Some(c))
                .count()
        };
        assert_eq!(class("panel-title"), 2);
        assert_eq!(class("virtual-arcs"), 2);
        assert_eq!(class("graph-label"), 5);
        let circles: Vec<[f64; 2]> = doc
            .descendants()
            .filter(|n| n.has_tag_name("circle"))
            .map(|n| ["cx", "cy"].map(|k| n.attribute(k).unwrap().parse().unwrap()))
            .collect();
        assert_eq!(circles.len(), 5);
        // the first panel is on the left half, the second on the right half
        assert!(circles[..3].iter().all(|c| c[0] < 400.0));
        assert!(circles[3..].iter().all(|c| c[0] > 400.0 && c[0] < 800.0));
        // three arcs of one pair: three different paths
        let png = render_graph_panels_png(&panels(), &view).unwrap();
        assert_eq!(&png[1..4], b"PNG");
        let paths = arc_paths(&panels()[1].picture, &[[0.0, 0.0], [100.0, 0.0]], 10.0);
        let mids: Vec<f64> = paths.iter().map(|p| p[1][1]).collect();
        assert!(mids[0] < mids[1] && mids[1] < mids[2], "{mids:?}");
        assert!(matches!(
            render_graph_panels_svg(&[], &view),
            Err(RenderError::EmptyGraph)
        ));
    }
}
