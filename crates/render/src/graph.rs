//! Pictures of graphs drawn in the plane: arcs as straight segments, nodes
//! as dots, optional labels.

use crate::camera::Rect;
use crate::font::Align;
use crate::layout::inset;
use crate::painter::{Painter, Rgb, Stroke};
use crate::RenderError;

/// A graph with a position for every node, ready to be drawn.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct GraphPicture {
    /// Node positions (any units; the picture is fitted to them, `y` up).
    pub positions: Vec<[f64; 2]>,
    /// Arcs as pairs of node indices.
    pub arcs: Vec<[usize; 2]>,
    /// One label per node drawn beside it, or none at all.
    pub labels: Vec<String>,
}

const ARC_COLOR: Rgb = [52, 74, 120];
const NODE_FILL: Rgb = [255, 255, 255];
const NODE_OUTLINE: Rgb = [30, 34, 44];
const LABEL_COLOR: Rgb = [30, 34, 44];

/// Checks that every position is finite, every arc names nodes and the
/// labels are one per node (or absent).
pub(crate) fn check_graph(g: &GraphPicture) -> Result<(), RenderError> {
    if g.positions.is_empty() {
        return Err(RenderError::EmptyGraph);
    }
    if let Some((node, &coords)) = g
        .positions
        .iter()
        .enumerate()
        .find(|(_, p)| !p.iter().all(|c| c.is_finite()))
    {
        return Err(RenderError::BadNode { node, coords });
    }
    let count = g.positions.len();
    for (arc, ends) in g.arcs.iter().enumerate() {
        if let Some(&index) = ends.iter().find(|&&i| i >= count) {
            return Err(RenderError::ArcIndexOutOfRange { arc, index, count });
        }
    }
    if !g.labels.is_empty() && g.labels.len() != count {
        return Err(RenderError::NodeLabelCount {
            labels: g.labels.len(),
            nodes: count,
        });
    }
    Ok(())
}

/// Draws the checked graph fitted into `frame`. Dots shrink as the graph
/// grows so that big graphs stay readable as a web of arcs.
pub(crate) fn draw_graph(
    painter: &mut dyn Painter,
    g: &GraphPicture,
    frame: Rect,
    unit: f64,
    label_size: f64,
) {
    let pad = if g.labels.is_empty() {
        8.0 * unit
    } else {
        label_size * 2.0
    };
    let frame = inset(frame, pad);
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for p in &g.positions {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let span = [(hi[0] - lo[0]).max(1e-12), (hi[1] - lo[1]).max(1e-12)];
    let scale = (frame.w / span[0]).min(frame.h / span[1]);
    let screen: Vec<[f64; 2]> = g
        .positions
        .iter()
        .map(|p| {
            [
                frame.x + 0.5 * frame.w + scale * (p[0] - 0.5 * (lo[0] + hi[0])),
                frame.y + 0.5 * frame.h - scale * (p[1] - 0.5 * (lo[1] + hi[1])),
            ]
        })
        .collect();
    let n = g.positions.len();
    let thin = if n > 2000 { 0.5 } else { 1.0 };
    let segments: Vec<([f64; 2], [f64; 2])> = g
        .arcs
        .iter()
        .map(|&[a, b]| (screen[a], screen[b]))
        .collect();
    painter.lines(
        "graph-arcs",
        &segments,
        &Stroke {
            color: ARC_COLOR,
            opacity: 1.0,
            width: 1.4 * unit * thin,
            dash: None,
        },
    );
    let radius = unit
        * if n <= 60 {
            4.5
        } else if n <= 600 {
            2.5
        } else {
            1.2
        };
    if n <= 20_000 {
        let outline = Stroke {
            color: NODE_OUTLINE,
            opacity: 1.0,
            width: 1.1 * unit * thin,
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
                p[0] + radius + 0.3 * label_size,
                p[1] - radius - 0.4 * label_size,
            ],
            label_size * 0.8,
            LABEL_COLOR,
            Align::Left,
            true,
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{render_graph_png, render_graph_svg, View};

    fn square() -> GraphPicture {
        GraphPicture {
            positions: vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]],
            arcs: vec![[0, 1], [1, 2], [2, 3], [3, 0]],
            labels: ["a", "b", "c", "d"].map(String::from).to_vec(),
        }
    }

    #[test]
    fn bad_graphs_name_the_offending_item() {
        let view = View::default();
        let mut g = square();
        g.positions[2][1] = f64::NAN;
        assert!(matches!(
            render_graph_svg(&g, &view),
            Err(RenderError::BadNode { node: 2, .. })
        ));
        let mut g = square();
        g.arcs.push([1, 9]);
        assert!(matches!(
            render_graph_png(&g, &view),
            Err(RenderError::ArcIndexOutOfRange {
                arc: 4,
                index: 9,
                count: 4
            })
        ));
        let mut g = square();
        g.labels.pop();
        assert!(matches!(
            render_graph_svg(&g, &view),
            Err(RenderError::NodeLabelCount {
                labels: 3,
                nodes: 4
            })
        ));
        assert!(matches!(
            render_graph_svg(&GraphPicture::default(), &view),
            Err(RenderError::EmptyGraph)
        ));
    }

    #[test]
    fn the_picture_keeps_the_drawing_upright_and_inside() {
        let svg = render_graph_svg(&square(), &View::default()).unwrap();
        let doc = roxmltree::Document::parse(&svg).unwrap();
        let dots: Vec<[f64; 2]> = doc
            .descendants()
            .filter(|n| n.has_tag_name("circle"))
            .map(|n| ["cx", "cy"].map(|k| n.attribute(k).unwrap().parse().unwrap()))
            .collect();
        assert_eq!(dots.len(), 4);
        for d in &dots {
            assert!(
                d[0] > 0.0 && d[0] < 800.0 && d[1] > 0.0 && d[1] < 600.0,
                "{d:?}"
            );
        }
        // y points up in the drawing, down in the picture; the square stays square
        assert!(dots[3][1] < dots[0][1] && dots[1][0] > dots[0][0]);
        let (w, h) = (dots[1][0] - dots[0][0], dots[0][1] - dots[3][1]);
        assert!((w - h).abs() < 1e-6, "{w} {h}");
        assert_eq!(
            doc.descendants()
                .filter(|n| n.attribute("class") == Some("graph-label"))
                .count(),
            4
        );
    }
}
