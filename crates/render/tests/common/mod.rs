//! Helpers shared by the integration tests: PNG decoding, pixel access, a small OFF reader.

#![allow(dead_code)]

use steinitz_render::{RenderFace, RenderMesh};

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

/// Reads an OFF file into a mesh: one single-loop face per polygon, normal by Newell's formula,
/// edges = sides whose two faces are not coplanar (so triangulated flat faces show no diagonals).
pub fn read_off(path: &std::path::Path) -> RenderMesh {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut tokens = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or(""))
        .flat_map(|l| l.split_whitespace())
        .map(str::to_owned);
    let head = tokens.next().expect("OFF header");
    assert!(head.starts_with("OFF"), "{}: not OFF", path.display());
    let mut num = || tokens.next().expect("number");
    let nv: usize = num().parse().unwrap();
    let nf: usize = num().parse().unwrap();
    let _ne: usize = num().parse().unwrap();
    let positions: Vec<[f64; 3]> = (0..nv)
        .map(|_| [0; 3].map(|_| num().parse::<f64>().unwrap()))
        .collect();
    let mut faces = Vec::with_capacity(nf);
    for fi in 0..nf {
        let k: usize = num().parse().unwrap();
        let l: Vec<usize> = (0..k).map(|_| num().parse().unwrap()).collect();
        let mut n = [0.0; 3];
        for i in 0..k {
            let (p, q) = (positions[l[i]], positions[l[(i + 1) % k]]);
            n[0] += (p[1] - q[1]) * (p[2] + q[2]);
            n[1] += (p[2] - q[2]) * (p[0] + q[0]);
            n[2] += (p[0] - q[0]) * (p[1] + q[1]);
        }
        faces.push(RenderFace {
            loops: vec![l],
            normal: n,
            label: Some(fi.to_string()),
            color: None,
        });
    }
    let mut sides: std::collections::HashMap<(usize, usize), Vec<usize>> = Default::default();
    for (fi, f) in faces.iter().enumerate() {
        let l = &f.loops[0];
        for i in 0..l.len() {
            let (a, b) = (l[i], l[(i + 1) % l.len()]);
            sides.entry((a.min(b), a.max(b))).or_default().push(fi);
        }
    }
    let unit = |v: [f64; 3]| {
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|c| c / n)
    };
    let mut edges: Vec<[usize; 2]> = sides
        .iter()
        .filter(|(_, fs)| {
            fs.len() != 2 || {
                let (a, b) = (unit(faces[fs[0]].normal), unit(faces[fs[1]].normal));
                a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < 1.0 - 1e-9
            }
        })
        .map(|(&(a, b), _)| [a, b])
        .collect();
    edges.sort_unstable();
    RenderMesh {
        positions,
        faces,
        edges,
    }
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
