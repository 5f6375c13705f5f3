//! Drawing primitives with two back ends: a tiny-skia pixmap (PNG) and an SVG document string.

use std::fmt::Write as _;

use tiny_skia::{LineCap, LineJoin, Paint, PathBuilder, Pixmap, StrokeDash, Transform};

use crate::edges::Segment;
use crate::font::{layout, Align};

/// An sRGB colour.
pub(crate) type Rgb = [u8; 3];

/// How a line is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Stroke {
    /// Colour.
    pub color: Rgb,
    /// Opacity in `[0, 1]` (1 = opaque).
    pub opacity: f64,
    /// Width in pixels.
    pub width: f64,
    /// Dash on/off lengths in pixels, or `None` for a solid line.
    pub dash: Option<[f64; 2]>,
}

/// Linear blend `a + t (b - a)` of two colours.
pub(crate) fn mix(a: Rgb, b: Rgb, t: f64) -> Rgb {
    let t = t.clamp(0.0, 1.0);
    [0, 1, 2].map(|k| (a[k] as f64 + t * (b[k] as f64 - a[k] as f64)).round() as u8)
}

/// Something lines, dots and text can be drawn on.
pub(crate) trait Painter {
    /// Draws line segments with one style; `class` names the group in SVG.
    fn lines(&mut self, class: &str, segments: &[Segment], stroke: &Stroke);
    /// Draws a circle, filled and/or outlined.
    fn circle(
        &mut self,
        center: [f64; 2],
        radius: f64,
        fill: Option<Rgb>,
        outline: Option<&Stroke>,
    );
    /// Draws one line of text of cap height `size`, vertically centred on `at`, with an optional white halo.
    #[allow(clippy::too_many_arguments)]
    fn text(
        &mut self,
        class: &str,
        text: &str,
        at: [f64; 2],
        size: f64,
        color: Rgb,
        align: Align,
        halo: bool,
    );
}

/// The PNG back end: draws anti-aliased strokes with tiny-skia.
pub(crate) struct PngPainter {
    /// The picture being drawn.
    pub pixmap: Pixmap,
}

fn paint(color: Rgb, opacity: f64) -> Paint<'static> {
    let mut p = Paint::default();
    let alpha = (opacity.clamp(0.0, 1.0) * 255.0).round() as u8;
    p.set_color_rgba8(color[0], color[1], color[2], alpha);
    p.anti_alias = true;
    p
}

impl PngPainter {
    fn stroke_polylines(&mut self, lines: &[Vec<[f64; 2]>], stroke: &Stroke, cap: LineCap) {
        let mut pb = PathBuilder::new();
        for l in lines {
            let Some(first) = l.first() else { continue };
            pb.move_to(first[0] as f32, first[1] as f32);
            for p in &l[1..] {
                pb.line_to(p[0] as f32, p[1] as f32);
            }
        }
        let Some(path) = pb.finish() else { return };
        let mut s = tiny_skia::Stroke {
            width: stroke.width as f32,
            line_cap: cap,
            line_join: LineJoin::Round,
            ..Default::default()
        };
        if let Some([on, off]) = stroke.dash {
            s.dash = StrokeDash::new(vec![on as f32, off as f32], 0.0);
        }
        self.pixmap.stroke_path(
            &path,
            &paint(stroke.color, stroke.opacity),
            &s,
            Transform::identity(),
            None,
        );
    }
}

impl Painter for PngPainter {
    fn lines(&mut self, _class: &str, segments: &[Segment], stroke: &Stroke) {
        let lines: Vec<Vec<[f64; 2]>> = segments.iter().map(|(a, b)| vec![*a, *b]).collect();
        let cap = if stroke.dash.is_some() {
            LineCap::Butt
        } else {
            LineCap::Round
        };
        self.stroke_polylines(&lines, stroke, cap);
    }

    fn circle(
        &mut self,
        center: [f64; 2],
        radius: f64,
        fill: Option<Rgb>,
        outline: Option<&Stroke>,
    ) {
        let Some(path) =
            PathBuilder::from_circle(center[0] as f32, center[1] as f32, radius as f32)
        else {
            return;
        };
        if let Some(c) = fill {
            self.pixmap.fill_path(
                &path,
                &paint(c, 1.0),
                tiny_skia::FillRule::Winding,
                Transform::identity(),
                None,
            );
        }
        if let Some(s) = outline {
            let st = tiny_skia::Stroke {
                width: s.width as f32,
                ..Default::default()
            };
            self.pixmap.stroke_path(
                &path,
                &paint(s.color, s.opacity),
                &st,
                Transform::identity(),
                None,
            );
        }
    }

    fn text(
        &mut self,
        _class: &str,
        text: &str,
        at: [f64; 2],
        size: f64,
        color: Rgb,
        align: Align,
        halo: bool,
    ) {
        let strokes = layout(text, at[0], at[1], size, align);
        let width = (size * 0.13).max(1.0);
        if halo {
            let h = Stroke {
                color: [255, 255, 255],
                opacity: 1.0,
                width: width + (size * 0.3).max(2.0),
                dash: None,
            };
            self.stroke_polylines(&strokes, &h, LineCap::Round);
        }
        let s = Stroke {
            color,
            opacity: 1.0,
            width,
            dash: None,
        };
        self.stroke_polylines(&strokes, &s, LineCap::Round);
    }
}

/// The SVG back end: accumulates elements into a string.
pub(crate) struct SvgPainter {
    /// The elements written so far (without the `<svg>` wrapper).
    pub body: String,
}

/// Escapes text for use in XML content and attribute values.
pub(crate) fn xml_escape(s: &str) -> String {
    let mut out = String::with_capacity(s.len());
    for c in s.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if (c as u32) < 0x20 && c != '\t' && c != '\n' => {}
            c => out.push(c),
        }
    }
    out
}

/// `rgb(r,g,b)` for SVG attributes.
pub(crate) fn css(c: Rgb) -> String {
    format!("rgb({},{},{})", c[0], c[1], c[2])
}

impl SvgPainter {
    /// Appends a filled polygon with holes (even-odd) as a `<path>` with the given class and extra attributes.
    pub fn polygon(&mut self, class: &str, loops: &[Vec<[f64; 2]>], fill: Rgb, attrs: &str) {
        let mut d = String::new();
        for l in loops {
            for (k, p) in l.iter().enumerate() {
                let _ = write!(
                    d,
                    "{}{:.2} {:.2} ",
                    if k == 0 { "M" } else { "L" },
                    p[0],
                    p[1]
                );
            }
            d.push_str("Z ");
        }
        let _ = writeln!(
            self.body,
            r#"<path class="{class}" {attrs} d="{}" fill="{}" fill-rule="evenodd" stroke="{}" stroke-width="0.6" stroke-linejoin="round"/>"#,
            d.trim_end(),
            css(fill),
            css(fill)
        );
    }
}

impl Painter for SvgPainter {
    fn lines(&mut self, class: &str, segments: &[Segment], stroke: &Stroke) {
        if segments.is_empty() {
            return;
        }
        let mut d = String::new();
        for (a, b) in segments {
            let _ = write!(d, "M{:.2} {:.2} L{:.2} {:.2} ", a[0], a[1], b[0], b[1]);
        }
        let dash = match stroke.dash {
            Some([on, off]) => format!(r#" stroke-dasharray="{on:.2} {off:.2}""#),
            None => String::new(),
        };
        let cap = if stroke.dash.is_some() {
            "butt"
        } else {
            "round"
        };
        let opacity = if stroke.opacity < 1.0 {
            format!(r#" stroke-opacity="{:.2}""#, stroke.opacity)
        } else {
            String::new()
        };
        let _ = writeln!(
            self.body,
            r#"<path class="{class}" d="{}" fill="none" stroke="{}" stroke-width="{:.2}" stroke-linecap="{cap}"{dash}{opacity}/>"#,
            d.trim_end(),
            css(stroke.color),
            stroke.width
        );
    }

    fn circle(
        &mut self,
        center: [f64; 2],
        radius: f64,
        fill: Option<Rgb>,
        outline: Option<&Stroke>,
    ) {
        let fill = fill.map_or("none".to_string(), css);
        let stroke = outline.map_or(String::from(r#"stroke="none""#), |s| {
            format!(r#"stroke="{}" stroke-width="{:.2}""#, css(s.color), s.width)
        });
        let _ = writeln!(
            self.body,
            r#"<circle cx="{:.2}" cy="{:.2}" r="{:.2}" fill="{fill}" {stroke}/>"#,
            center[0], center[1], radius
        );
    }

    fn text(
        &mut self,
        class: &str,
        text: &str,
        at: [f64; 2],
        size: f64,
        color: Rgb,
        align: Align,
        halo: bool,
    ) {
        let anchor = match align {
            Align::Left => "start",
            Align::Center => "middle",
        };
        let halo = if halo {
            format!(
                r#" stroke="white" stroke-width="{:.2}" paint-order="stroke" stroke-linejoin="round""#,
                (size * 0.35).max(2.0)
            )
        } else {
            String::new()
        };
        // Cap height is about 0.72 of the font size for common sans-serif faces.
        let _ = writeln!(
            self.body,
            r#"<text class="{class}" x="{:.2}" y="{:.2}" font-family="sans-serif" font-size="{:.2}" text-anchor="{anchor}" fill="{}"{halo}>{}</text>"#,
            at[0],
            at[1] + size / 2.0,
            size / 0.72,
            css(color),
            xml_escape(text)
        );
    }
}
