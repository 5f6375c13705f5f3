//! Writing a morph: GLB with a morph target, OFF/OBJ frame sequences,
//! a contact sheet PNG and an animated GIF.

use std::path::{Path, PathBuf};

use image::codecs::gif::{GifEncoder, Repeat};
use image::{Delay, Frame, RgbaImage};
use steinitz_io::{write_glb, Format, GlbMesh, MeshOut};
use steinitz_render::{render_png, RenderFace, RenderMesh, View};

use crate::error::MorphError;
use crate::morph::Morph;
use crate::overlay::Along;

/// Milliseconds each GIF frame is shown.
const GIF_FRAME_MS: u32 = 90;

fn picture_error(path: &Path, reason: impl ToString) -> MorphError {
    MorphError::Picture {
        path: path.to_path_buf(),
        reason: reason.to_string(),
    }
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

impl Morph {
    /// Writes a glTF 2.0 binary: the merged mesh at shape A with one morph
    /// target (named `B`, default weight 0) that moves every vertex to shape B.
    pub fn write_glb(&self, path: &Path) -> Result<(), MorphError> {
        let positions: Vec<[f32; 3]> = self
            .positions_a
            .iter()
            .map(|p| p.map(|x| x as f32))
            .collect();
        let target = self
            .positions_b
            .iter()
            .zip(&positions)
            .map(|(b, a)| [0, 1, 2].map(|k| b[k] as f32 - a[k]))
            .collect();
        let mesh = GlbMesh {
            positions,
            normals: None,
            indices: self
                .merged_faces
                .iter()
                .flatten()
                .map(|&i| i as u32)
                .collect(),
            morph_targets: vec![target],
            target_names: vec!["B".into()],
            weights: vec![0.0],
            color: [0.55, 0.7, 0.9, 1.0],
        };
        write_glb(path, &mesh)?;
        Ok(())
    }

    /// Writes `n` frames (`n ≥ 2`, times `k / (n − 1)` with the morph's
    /// schedule) as `frame_000.off` … into `dir` (created if missing) in
    /// `format` (OFF, OBJ, PLY or STL; the merged triangles). Returns the paths.
    pub fn write_frames(
        &self,
        dir: &Path,
        n: usize,
        format: Format,
    ) -> Result<Vec<PathBuf>, MorphError> {
        if n < 2 {
            return Err(MorphError::Option(format!("{n} frames: need at least 2")));
        }
        std::fs::create_dir_all(dir).map_err(|source| MorphError::Io {
            path: dir.to_path_buf(),
            source,
        })?;
        let faces: Vec<Vec<u32>> = self
            .merged_faces
            .iter()
            .map(|f| f.iter().map(|&i| i as u32).collect())
            .collect();
        let mut paths = Vec::with_capacity(n);
        for (k, t) in Morph::frame_times(n).into_iter().enumerate() {
            let positions = self.frame(t, self.schedule);
            let path = dir.join(format!("frame_{k:03}.{}", format.extension()));
            let comment = format!("steinitz morph frame {k} of {n}, t = {t}");
            steinitz_io::write_mesh(
                &path,
                &MeshOut {
                    positions: &positions,
                    faces: &faces,
                    comment: Some(&comment),
                },
                format,
            )?;
            paths.push(path);
        }
        Ok(paths)
    }

    /// The picture mesh of the frame at time `t`: the merged triangles with
    /// normals from the frame's positions, and as drawn lines the pieces of
    /// the edges of whichever solid the frame is nearer to (A before the
    /// midpoint, B from it on). Eight corners of the box holding every frame
    /// are added as unused points, so a fixed view frames all pictures alike.
    pub fn render_mesh(&self, t: f64) -> RenderMesh {
        let mut positions = self.frame(t, self.schedule);
        let faces = self
            .merged_faces
            .iter()
            .map(|f| {
                let [a, b, c] = f.map(|i| positions[i]);
                let n = cross(sub(b, a), sub(c, a));
                let len = (n[0] * n[0] + n[1] * n[1] + n[2] * n[2]).sqrt();
                // A triangle squashed flat in passing borrows the normal it has on A.
                let normal = if len > 0.0 && len.is_finite() {
                    n
                } else {
                    let [a, b, c] = f.map(|i| self.positions_a[i]);
                    cross(sub(b, a), sub(c, a))
                };
                RenderFace {
                    loops: vec![f.to_vec()],
                    normal,
                    label: None,
                    color: None,
                }
            })
            .collect();
        let near_a = self.schedule.weight(t) < 0.5;
        let edges = self
            .merged_edges
            .iter()
            .filter(|e| matches!(e.along, Along::A(_)) == near_a)
            .map(|e| e.ends)
            .collect();
        let (lo, hi) = self.bounds();
        for corner in 0..8 {
            positions.push([0, 1, 2].map(|k| if corner >> k & 1 == 0 { lo[k] } else { hi[k] }));
        }
        RenderMesh {
            positions,
            faces,
            edges,
        }
    }

    /// The box holding both end shapes (and so every frame).
    pub fn bounds(&self) -> ([f64; 3], [f64; 3]) {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in self.positions_a.iter().chain(&self.positions_b) {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        (lo, hi)
    }

    /// Renders the `n` frames (`n ≥ 2`) with `view` (titled with their time when
    /// the view has no title).
    pub fn render_frames(&self, n: usize, view: &View) -> Result<Vec<RgbaImage>, MorphError> {
        if n < 2 {
            return Err(MorphError::Option(format!("{n} frames: need at least 2")));
        }
        let mut out = Vec::with_capacity(n);
        for t in Morph::frame_times(n) {
            let mut v = view.clone();
            if v.title.is_none() {
                v.title = Some(format!("t = {t:.2}"));
            }
            let png = render_png(&self.render_mesh(t), &v)?;
            let img = image::load_from_memory_with_format(&png, image::ImageFormat::Png)
                .map_err(|e| MorphError::Internal(format!("rendered PNG does not decode: {e}")))?;
            out.push(img.to_rgba8());
        }
        Ok(out)
    }

    /// Writes a contact sheet PNG: `n` frames in a grid (about square),
    /// each drawn with `view` (its size is the size of one cell).
    pub fn write_contact_sheet(
        &self,
        path: &Path,
        n: usize,
        view: &View,
    ) -> Result<(), MorphError> {
        let frames = self.render_frames(n, view)?;
        let cols = (n as f64).sqrt().ceil() as u32;
        let rows = (n as u32).div_ceil(cols);
        let (w, h) = (view.width, view.height);
        let mut sheet =
            RgbaImage::from_pixel(cols * w, rows * h, image::Rgba([255, 255, 255, 255]));
        for (k, f) in frames.iter().enumerate() {
            let (c, r) = (k as u32 % cols, k as u32 / cols);
            image::imageops::replace(&mut sheet, f, (c * w) as i64, (r * h) as i64);
        }
        // Thin grey lines between the cells.
        for r in 1..rows {
            for x in 0..cols * w {
                sheet.put_pixel(x, r * h, image::Rgba([200, 200, 200, 255]));
            }
        }
        for c in 1..cols {
            for y in 0..rows * h {
                sheet.put_pixel(c * w, y, image::Rgba([200, 200, 200, 255]));
            }
        }
        let mut bytes = Vec::new();
        image::DynamicImage::ImageRgba8(sheet)
            .write_to(
                &mut std::io::Cursor::new(&mut bytes),
                image::ImageFormat::Png,
            )
            .map_err(|e| picture_error(path, e))?;
        steinitz_io::write_atomically(path, &bytes).map_err(|e| picture_error(path, e))
    }

    /// Writes an animated GIF that plays the `n` frames forward and back in a
    /// loop, each drawn with `view`.
    pub fn write_gif(&self, path: &Path, n: usize, view: &View) -> Result<(), MorphError> {
        let frames = self.render_frames(n, view)?;
        let order: Vec<usize> = (0..n).chain((1..n - 1).rev()).collect();
        let mut bytes = Vec::new();
        {
            let mut enc = GifEncoder::new_with_speed(&mut bytes, 10);
            enc.set_repeat(Repeat::Infinite)
                .map_err(|e| picture_error(path, e))?;
            for (i, &k) in order.iter().enumerate() {
                // Hold the two end shapes a little longer.
                let ms = if i == 0 || k == n - 1 {
                    4 * GIF_FRAME_MS
                } else {
                    GIF_FRAME_MS
                };
                let frame =
                    Frame::from_parts(frames[k].clone(), 0, 0, Delay::from_numer_denom_ms(ms, 1));
                enc.encode_frame(frame)
                    .map_err(|e| picture_error(path, e))?;
            }
        }
        steinitz_io::write_atomically(path, &bytes).map_err(|e| picture_error(path, e))
    }
}
