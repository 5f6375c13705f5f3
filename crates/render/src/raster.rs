//! A supersampled depth buffer with a face-id buffer: the software rasterizer for filled faces.

use crate::camera::{Projected, Rect};

/// Face id of samples that no face covers.
pub(crate) const BACKGROUND: u32 = u32::MAX;

/// Depth and face id per sample over a rectangle of the picture, `ss × ss` samples per pixel.
pub(crate) struct Raster {
    /// Samples per pixel along each axis.
    pub ss: usize,
    /// Picture pixel of the raster's top-left corner.
    pub origin: [usize; 2],
    /// Width in samples.
    pub w: usize,
    /// Height in samples.
    pub h: usize,
    depth: Vec<f32>,
    face: Vec<u32>,
}

impl Raster {
    /// An empty raster covering the whole pixels of `frame` (rounded outwards, clipped at 0).
    pub fn new(frame: Rect, ss: usize) -> Raster {
        let x0 = frame.x.floor().max(0.0) as usize;
        let y0 = frame.y.floor().max(0.0) as usize;
        let x1 = (frame.x + frame.w).ceil().max(0.0) as usize;
        let y1 = (frame.y + frame.h).ceil().max(0.0) as usize;
        let (w, h) = ((x1.saturating_sub(x0)) * ss, (y1.saturating_sub(y0)) * ss);
        Raster {
            ss,
            origin: [x0, y0],
            w,
            h,
            depth: vec![f32::INFINITY; w * h],
            face: vec![BACKGROUND; w * h],
        }
    }

    /// Sample-space coordinates of a picture point.
    pub fn to_samples(&self, x: f64, y: f64) -> [f64; 2] {
        [
            (x - self.origin[0] as f64) * self.ss as f64,
            (y - self.origin[1] as f64) * self.ss as f64,
        ]
    }

    /// Depth and face id of sample `(sx, sy)`, or `None` outside the raster.
    pub fn sample(&self, sx: i64, sy: i64) -> Option<(f32, u32)> {
        if sx < 0 || sy < 0 || sx as usize >= self.w || sy as usize >= self.h {
            return None;
        }
        let i = sy as usize * self.w + sx as usize;
        Some((self.depth[i], self.face[i]))
    }

    /// Fills a projected triangle with face id `face`, keeping the nearest depth per sample; `push` is added
    /// to the depth (a small positive push for back faces lets front faces win ties along silhouettes).
    pub fn fill_triangle(
        &mut self,
        a: Projected,
        b: Projected,
        c: Projected,
        face: u32,
        push: f64,
    ) {
        let corners = [a, b, c].map(|p| (self.to_samples(p.x, p.y), p.depth + push));
        let (depth, ids) = (&mut self.depth, &mut self.face);
        scan_triangle(self.w, self.h, corners, |i, d| {
            if d < depth[i] {
                depth[i] = d;
                ids[i] = face;
            }
        });
    }

    /// The faces that hide part of the projected triangle (depth pushed by `push`) somewhere: winners of
    /// samples it covers at a greater depth. Used to order SVG faces back to front.
    pub fn faces_in_front_of(
        &self,
        a: Projected,
        b: Projected,
        c: Projected,
        push: f64,
    ) -> Vec<u32> {
        let corners = [a, b, c].map(|p| (self.to_samples(p.x, p.y), p.depth + push));
        let mut out: Vec<u32> = Vec::new();
        scan_triangle(self.w, self.h, corners, |i, d| {
            let f = self.face[i];
            if f != BACKGROUND && d > self.depth[i] && !out.contains(&f) {
                out.push(f);
            }
        });
        out
    }

    /// How many samples each face won (index = face id), for `faces` faces.
    pub fn face_sample_counts(&self, faces: usize) -> Vec<usize> {
        let mut counts = vec![0; faces];
        for &f in &self.face {
            if let Some(c) = counts.get_mut(f as usize) {
                *c += 1;
            }
        }
        counts
    }

    /// For each face, the visible sample farthest from any other face or the background (a good place for
    /// its label), in picture pixels, with that clearance in pixels; `None` for faces not seen at all.
    /// Uses a two-pass chamfer distance transform over the whole raster.
    pub fn label_anchors(&self, faces: usize) -> Vec<Option<([f64; 2], f64)>> {
        // Work at pixel resolution (the centre sample of each pixel): plenty for placing labels.
        let ss = self.ss;
        let (w, h) = (self.w / ss, self.h / ss);
        let ids: Vec<u32> = (0..h)
            .flat_map(|y| (0..w).map(move |x| (x, y)))
            .map(|(x, y)| self.face[(y * ss + ss / 2) * self.w + x * ss + ss / 2])
            .collect();
        let id = |x: usize, y: usize| ids[y * w + x];
        let mut dist = vec![0u32; w * h];
        for y in 0..h {
            for x in 0..w {
                let f = id(x, y);
                let border = x == 0
                    || y == 0
                    || x + 1 == w
                    || y + 1 == h
                    || id(x - 1, y) != f
                    || id(x + 1, y) != f
                    || id(x, y - 1) != f
                    || id(x, y + 1) != f;
                dist[y * w + x] = if border { 3 } else { u32::MAX / 2 };
            }
        }
        for y in 1..h {
            for x in 1..w {
                let mut d = dist[y * w + x];
                d = d
                    .min(dist[y * w + x - 1] + 3)
                    .min(dist[(y - 1) * w + x] + 3);
                d = d.min(dist[(y - 1) * w + x - 1] + 4);
                if x + 1 < w {
                    d = d.min(dist[(y - 1) * w + x + 1] + 4);
                }
                dist[y * w + x] = d;
            }
        }
        for y in (0..h.saturating_sub(1)).rev() {
            for x in (0..w.saturating_sub(1)).rev() {
                let mut d = dist[y * w + x];
                d = d
                    .min(dist[y * w + x + 1] + 3)
                    .min(dist[(y + 1) * w + x] + 3);
                d = d.min(dist[(y + 1) * w + x + 1] + 4);
                if x > 0 {
                    d = d.min(dist[(y + 1) * w + x - 1] + 4);
                }
                dist[y * w + x] = d;
            }
        }
        // The deepest clearance per face and the centroid of its visible samples.
        let mut deepest = vec![0u32; faces];
        let mut sums = vec![(0.0f64, 0.0f64, 0usize); faces];
        for y in 0..h {
            for x in 0..w {
                let f = id(x, y) as usize;
                if f < faces {
                    deepest[f] = deepest[f].max(dist[y * w + x]);
                    sums[f].0 += x as f64;
                    sums[f].1 += y as f64;
                    sums[f].2 += 1;
                }
            }
        }
        // Among samples with nearly the deepest clearance, the one nearest the centroid: a label in the
        // middle of a parallelogram rather than at one end of its medial segment.
        let mut best: Vec<Option<(f64, u32, usize, usize)>> = vec![None; faces];
        for y in 0..h {
            for x in 0..w {
                let f = id(x, y) as usize;
                if f >= faces {
                    continue;
                }
                let d = dist[y * w + x];
                if (d as f64) < 0.85 * deepest[f] as f64 {
                    continue;
                }
                let (sx, sy, n) = sums[f];
                let off = (x as f64 - sx / n as f64).powi(2) + (y as f64 - sy / n as f64).powi(2);
                if best[f].is_none_or(|(bo, _, _, _)| off < bo) {
                    best[f] = Some((off, d, x, y));
                }
            }
        }
        best.into_iter()
            .map(|b| {
                b.map(|(_, d, x, y)| {
                    let clearance = d as f64 / 3.0;
                    let at = [
                        self.origin[0] as f64 + x as f64 + 0.5,
                        self.origin[1] as f64 + y as f64 + 0.5,
                    ];
                    (at, clearance)
                })
            })
            .collect()
    }

    /// Averages the samples of each pixel into RGBA bytes (`width` pixels per row), face colours
    /// taken from `colors` by face id, white background.
    pub fn resolve_into(&self, rgba: &mut [u8], width: usize, colors: &[[u8; 3]]) {
        let ss = self.ss;
        let (pw, ph) = (self.w / ss, self.h / ss);
        let n = (ss * ss) as u32;
        for py in 0..ph {
            let row = self.origin[1] + py;
            if (row + 1) * width * 4 > rgba.len() {
                break;
            }
            for px in 0..pw {
                let col = self.origin[0] + px;
                if col >= width {
                    break;
                }
                let mut acc = [0u32; 3];
                for sy in py * ss..(py + 1) * ss {
                    for sx in px * ss..(px + 1) * ss {
                        let c = colors
                            .get(self.face[sy * self.w + sx] as usize)
                            .copied()
                            .unwrap_or([255, 255, 255]);
                        for k in 0..3 {
                            acc[k] += c[k] as u32;
                        }
                    }
                }
                let o = (row * width + col) * 4;
                for k in 0..3 {
                    rgba[o + k] = ((acc[k] + n / 2) / n) as u8;
                }
                rgba[o + 3] = 255;
            }
        }
    }
}

/// Calls `visit(index, depth)` for every sample (of a `w × h` grid) whose centre lies in the triangle with
/// the given sample-space corners and depths (depth interpolated affinely).
fn scan_triangle(
    w: usize,
    h: usize,
    corners: [([f64; 2], f64); 3],
    mut visit: impl FnMut(usize, f32),
) {
    let [(pa, da), (mut pb, mut db), (mut pc, mut dc)] = corners;
    let orient = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    };
    let mut area = orient(pa, pb, pc);
    if !area.is_finite() || area.abs() < 1e-9 {
        return;
    }
    if area < 0.0 {
        std::mem::swap(&mut pb, &mut pc);
        std::mem::swap(&mut db, &mut dc);
        area = -area;
    }
    let min_y = pa[1].min(pb[1]).min(pc[1]).floor().max(0.0) as usize;
    let max_y = (pa[1].max(pb[1]).max(pc[1]).ceil().max(0.0) as usize).min(h);
    let min_x = pa[0].min(pb[0]).min(pc[0]).floor().max(0.0);
    let max_x = pa[0].max(pb[0]).max(pc[0]).ceil().max(0.0).min(w as f64);
    // Edge function of side (p, q) at sample point (x, y): A x + B y + C, non-negative inside.
    let side = |p: [f64; 2], q: [f64; 2]| {
        let a = -(q[1] - p[1]);
        let b = q[0] - p[0];
        (a, b, -(a * p[0] + b * p[1]))
    };
    let sides = [side(pb, pc), side(pc, pa), side(pa, pb)];
    // Depth is affine in screen space: d = ddx * x + ddy * y + d0.
    let ddx = (sides[0].0 * da + sides[1].0 * db + sides[2].0 * dc) / area;
    let ddy = (sides[0].1 * da + sides[1].1 * db + sides[2].1 * dc) / area;
    let d0 = (sides[0].2 * da + sides[1].2 * db + sides[2].2 * dc) / area;
    for sy in min_y..max_y {
        let py = sy as f64 + 0.5;
        // The span of sample centres where all three edge functions are non-negative.
        let (mut lo, mut hi) = (min_x, max_x);
        for &(a, b, c) in &sides {
            let rest = b * py + c;
            if a > 0.0 {
                lo = lo.max(-rest / a);
            } else if a < 0.0 {
                hi = hi.min(-rest / a);
            } else if rest < 0.0 {
                hi = lo - 1.0;
            }
        }
        if hi < lo {
            continue;
        }
        let x0 = (lo - 0.5).ceil().max(0.0) as usize;
        let x1 = ((hi - 0.5).floor() + 1.0).clamp(0.0, w as f64) as usize;
        let row = sy * w;
        for sx in x0..x1 {
            let px = sx as f64 + 0.5;
            // Rounding can only misplace the span's ends: check those exactly.
            let end = sx == x0 || sx + 1 == x1;
            if end && sides.iter().any(|&(a, b, c)| a * px + b * py + c < 0.0) {
                continue;
            }
            visit(row + sx, (ddx * px + ddy * py + d0) as f32);
        }
    }
}
