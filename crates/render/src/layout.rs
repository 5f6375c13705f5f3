//! Where things go in the picture: margins, title band, the frames for solid and dual image, and the
//! size units (line width, label size) derived from the picture size.

use crate::camera::Rect;
use crate::font::Align;
use crate::painter::{Painter, Rgb};
use crate::View;

/// Colour of titles.
const TITLE_COLOR: Rgb = [30, 34, 44];

/// The parts of a picture.
pub(crate) struct Layout {
    /// Title text, its centre point and cap height.
    pub title: Option<(String, [f64; 2], f64)>,
    /// The rectangle the drawing is fitted into.
    pub content: Rect,
    /// The unit for line widths and dot sizes (1.0 at about 500 pixels).
    pub unit: f64,
    /// Cap height of labels in pixels.
    pub label_size: f64,
}

impl Layout {
    /// Lays out a picture of the view's size.
    pub fn new(view: &View) -> Layout {
        let (w, h) = (view.width as f64, view.height as f64);
        let short = w.min(h);
        let margin = (short * 0.05).max(4.0);
        let unit = (short / 500.0).clamp(0.8, 4.0);
        let label_size = (short * 0.028).clamp(8.0, 40.0);
        let mut content = Rect {
            x: margin,
            y: margin,
            w: w - 2.0 * margin,
            h: h - 2.0 * margin,
        };
        let title = view
            .title
            .as_ref()
            .filter(|t| !t.trim().is_empty())
            .map(|t| {
                // Shrink long titles to fit the width (down to 6 pixels, then they may overflow).
                let room = w - 2.0 * margin;
                let per_pixel = crate::font::text_width(t, 1.0).max(1e-9);
                let size = (short * 0.038)
                    .clamp(9.0, 48.0)
                    .min(room / per_pixel)
                    .max(6.0);
                let center = [w / 2.0, margin * 0.6 + size / 2.0];
                let band = margin * 0.6 + size * 1.9;
                content.y = band;
                content.h = (h - margin - band).max(8.0);
                (t.clone(), center, size)
            });
        Layout {
            title,
            content,
            unit,
            label_size,
        }
    }

    /// The content rectangle cut into a left and a right half with a gap between.
    pub fn halves(&self) -> (Rect, Rect) {
        let c = self.content;
        let gap = c.w * 0.04;
        let half = (c.w - gap) / 2.0;
        (
            Rect { w: half, ..c },
            Rect {
                x: c.x + half + gap,
                w: half,
                ..c
            },
        )
    }

    /// Draws the title, if any.
    pub fn draw_title(&self, painter: &mut dyn Painter) {
        if let Some((text, at, size)) = &self.title {
            painter.text("title", text, *at, *size, TITLE_COLOR, Align::Center, false);
        }
    }
}

/// `r` shrunk by `d` on every side (never below a 1-pixel size).
pub(crate) fn inset(r: Rect, d: f64) -> Rect {
    let dx = d.min((r.w - 1.0) / 2.0).max(0.0);
    let dy = d.min((r.h - 1.0) / 2.0).max(0.0);
    Rect {
        x: r.x + dx,
        y: r.y + dy,
        w: r.w - 2.0 * dx,
        h: r.h - 2.0 * dy,
    }
}
