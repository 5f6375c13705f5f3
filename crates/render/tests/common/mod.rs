//! Helpers shared by the integration tests: PNG decoding, pixel access, a small OFF reader.

#![allow(dead_code)]

use steinitz_render::{samples, RenderMesh};

/// A decoded picture: width, height, RGBA bytes.
pub struct Picture {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Picture {
    /// The RGB colour of the pixel containing the point `p` (picture pixels).
    pub fn at(&self, p: [f64; 2]) -> [u8; 3] {
        let x = (p[0].floor() as i64).clamp(0, self.width as i64 - 1) as usize;
        let y = (p[1].floor() as i64).clamp(0, self.height as i64 - 1) as usize;
        let o = (y * self.width as usize + x) * 4;
        [self.rgba[o], self.rgba[o + 1], self.rgba[o + 2]]
    }

    /// Number of pixels whose luminance is below `threshold`.
    pub fn count_darker_than(&self, threshold: f64) -> usize {
        self.rgba
            .chunks_exact(4)
            .filter(|c| lum([c[0], c[1], c[2]]) < threshold)
            .count()
    }

    /// Number of non-white pixels in rows `y0..y1`.
    pub fn non_white_rows(&self, y0: u32, y1: u32) -> usize {
        let (a, b) = (
            (y0 * self.width * 4) as usize,
            (y1.min(self.height) * self.width * 4) as usize,
        );
        self.rgba[a..b]
            .chunks_exact(4)
            .filter(|c| c[..3].iter().any(|&v| v < 250))
            .count()
    }

    /// Number of non-white pixels in columns `x0..x1`.
    pub fn non_white_in_columns(&self, x0: u32, x1: u32) -> usize {
        let mut n = 0;
        for y in 0..self.height {
            for x in x0..x1.min(self.width) {
                let o = ((y * self.width + x) * 4) as usize;
                if self.rgba[o..o + 3].iter().any(|&c| c < 250) {
                    n += 1;
                }
            }
        }
        n
    }
}

/// Luminance of an sRGB colour (0–255 scale).
pub fn lum(c: [u8; 3]) -> f64 {
    0.299 * c[0] as f64 + 0.587 * c[1] as f64 + 0.114 * c[2] as f64
}

/// Decodes PNG bytes with the `png` crate into RGBA.
pub fn decode(bytes: &[u8]) -> Picture {
    let decoder = png::Decoder::new(std::io::Cursor::new(bytes));
    let mut reader = decoder.read_info().expect("PNG header");
    let mut buf = vec![0; reader.output_buffer_size().expect("buffer size")];
    let info = reader.next_frame(&mut buf).expect("PNG frame");
    buf.truncate(info.buffer_size());
    let rgba = match info.color_type {
        png::ColorType::Rgba => buf,
        png::ColorType::Rgb => buf
            .chunks_exact(3)
            .flat_map(|c| [c[0], c[1], c[2], 255])
            .collect(),
        other => panic!("unexpected colour type {other:?}"),
    };
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    Picture {
        width: info.width,
        height: info.height,
        rgba,
    }
}

/// Reads an OFF file into a mesh ([`samples::read_off`]: Newell normals, edges only between faces that
/// are not coplanar).
pub fn read_off(path: &std::path::Path) -> RenderMesh {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    samples::read_off(&text).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The unit vector towards the eye for the view's angles (as documented on `View`).
pub fn eye(az: f64, el: f64) -> [f64; 3] {
    let (a, e) = (az.to_radians(), el.to_radians());
    [e.cos() * a.cos(), e.cos() * a.sin(), e.sin()]
}

/// Cosine between a face's normal and a direction.
pub fn cosine(n: [f64; 3], d: [f64; 3]) -> f64 {
    let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
    (n[0] * d[0] + n[1] * d[1] + n[2] * d[2]) / len
}

/// Parses SVG text and returns the `data-face` numbers of the face paths.
pub fn svg_faces(svg: &str) -> Vec<usize> {
    let doc = roxmltree::Document::parse(svg).expect("SVG is XML");
    let mut v: Vec<usize> = doc
        .descendants()
        .filter(|n| n.attribute("class") == Some("face"))
        .map(|n| {
            n.attribute("data-face")
                .expect("data-face")
                .parse()
                .unwrap()
        })
        .collect();
    v.sort_unstable();
    v
}

/// Number of separate line segments (`M` commands) in the path of the given class (0 if absent).
pub fn svg_segments(svg: &str, class: &str) -> usize {
    let doc = roxmltree::Document::parse(svg).expect("SVG is XML");
    doc.descendants()
        .filter(|n| n.attribute("class") == Some(class))
        .map(|n| n.attribute("d").unwrap_or("").matches('M').count())
        .sum()
}
