//! Straight line segments in a grayscale image, with sub-pixel ends.
//!
//! 1. Edges: Canny (`imageproc::edges::canny`, its own Gaussian of σ = 1.4,
//!    Sobel gradients, non-maximum suppression, hysteresis).
//! 2. Gradients for the fit: the image blurred by a Gaussian of σ =
//!    [`LineOptions::blur_sigma`] in `f32`, central differences.
//! 3. Regions: from the strongest unused edge pixel, grow over 8-connected
//!    edge pixels whose gradient direction is within
//!    [`LineOptions::angle_tolerance_deg`] of the region's mean direction (a
//!    line between two faces keeps one side brighter all along, so the
//!    direction, not just the orientation, is kept).
//!    A region is cut where it bends: its pixels in order along it, split
//!    recursively where one lies more than 1.5 px from the chord of its
//!    part (Douglas–Peucker).
//! 4. Fit: the total least squares line of the region's pixels, weighted by
//!    gradient magnitude. Then, every pixel along it, the gradient component
//!    across the line is sampled (bilinear) at offsets across it and its
//!    peak placed by a parabola through the three samples around the
//!    largest: sub-pixel edge points. The line is refitted to them twice,
//!    dropping points more than 0.75 px off; the ends are the extreme
//!    accepted points, then walked outwards (up to 12 px) while the cross
//!    gradient still peaks within 0.3 px of the line, above half its median
//!    and within 14° of the line's normal.
//! 5. Merge: segments on one line (angle under 0.75°, each end within 1 px of
//!    the other's line) with a gap under 4 px become one.
//!
//! Image coordinates are those of [`crate::camera`]: pixel `(i, j)` has its
//! centre at `(i, j)`.

use image::GrayImage;

/// A segment in the image, `(u, v)` ends in pixels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Segment {
    /// One end.
    pub a: [f64; 2],
    /// The other end.
    pub b: [f64; 2],
}

impl Segment {
    /// Its length in pixels.
    pub fn length(&self) -> f64 {
        (self.b[0] - self.a[0]).hypot(self.b[1] - self.a[1])
    }

    /// Unit direction from `a` to `b` (`[1, 0]` for a point).
    pub fn direction(&self) -> [f64; 2] {
        let l = self.length();
        if l == 0.0 {
            return [1.0, 0.0];
        }
        [(self.b[0] - self.a[0]) / l, (self.b[1] - self.a[1]) / l]
    }

    /// The signed distance of `p` from the segment's line (positive to the
    /// left of `a → b` in `(u, v)`).
    pub fn line_distance(&self, p: [f64; 2]) -> f64 {
        let d = self.direction();
        (p[0] - self.a[0]) * -d[1] + (p[1] - self.a[1]) * d[0]
    }

    /// The parameter of `p`'s projection on the line, in pixels from `a`.
    pub fn along(&self, p: [f64; 2]) -> f64 {
        let d = self.direction();
        (p[0] - self.a[0]) * d[0] + (p[1] - self.a[1]) * d[1]
    }
}

/// Settings of the extraction.
#[derive(Debug, Clone, PartialEq)]
pub struct LineOptions {
    /// Canny's low hysteresis threshold (Sobel magnitude).
    pub canny_low: f32,
    /// Canny's high hysteresis threshold.
    pub canny_high: f32,
    /// σ of the Gaussian before the gradients of the fit, pixels.
    pub blur_sigma: f32,
    /// How far a pixel's gradient direction may turn from its region's.
    pub angle_tolerance_deg: f64,
    /// Regions with fewer pixels are dropped.
    pub min_pixels: usize,
    /// Segments shorter than this (pixels) are dropped.
    pub min_length_px: f64,
}

impl Default for LineOptions {
    fn default() -> Self {
        LineOptions {
            canny_low: 15.0,
            canny_high: 35.0,
            blur_sigma: 1.0,
            angle_tolerance_deg: 15.0,
            min_pixels: 8,
            min_length_px: 8.0,
        }
    }
}

/// A float image with clamped, bilinear reads.
struct Field {
    w: usize,
    h: usize,
    data: Vec<f32>,
}

impl Field {
    fn at(&self, x: usize, y: usize) -> f32 {
        self.data[y * self.w + x]
    }

    fn bilinear(&self, x: f64, y: f64) -> f64 {
        let x = x.clamp(0.0, (self.w - 1) as f64);
        let y = y.clamp(0.0, (self.h - 1) as f64);
        let (x0, y0) = (x.floor() as usize, y.floor() as usize);
        let (x1, y1) = ((x0 + 1).min(self.w - 1), (y0 + 1).min(self.h - 1));
        let (fx, fy) = (x - x0 as f64, y - y0 as f64);
        let v = |x, y| f64::from(self.at(x, y));
        (1.0 - fy) * ((1.0 - fx) * v(x0, y0) + fx * v(x1, y0))
            + fy * ((1.0 - fx) * v(x0, y1) + fx * v(x1, y1))
    }
}

/// The image blurred by a separable Gaussian of σ (clamped borders).
fn blur(image: &GrayImage, sigma: f32) -> Field {
    let (w, h) = (image.width() as usize, image.height() as usize);
    let src: Vec<f32> = image.as_raw().iter().map(|&v| f32::from(v)).collect();
    if sigma <= 0.0 {
        return Field { w, h, data: src };
    }
    let r = (3.0 * sigma).ceil() as i64;
    let mut k: Vec<f32> = (-r..=r)
        .map(|i| (-((i * i) as f32) / (2.0 * sigma * sigma)).exp())
        .collect();
    let total: f32 = k.iter().sum();
    k.iter_mut().for_each(|v| *v /= total);
    let mut tmp = vec![0.0f32; w * h];
    for y in 0..h {
        for x in 0..w {
            let mut s = 0.0;
            for (j, kv) in k.iter().enumerate() {
                let xx = (x as i64 + j as i64 - r).clamp(0, w as i64 - 1) as usize;
                s += kv * src[y * w + xx];
            }
            tmp[y * w + x] = s;
        }
    }
    let mut out = vec![0.0f32; w * h];
    for y in 0..h {
        for x in 0..w {
            let mut s = 0.0;
            for (j, kv) in k.iter().enumerate() {
                let yy = (y as i64 + j as i64 - r).clamp(0, h as i64 - 1) as usize;
                s += kv * tmp[yy * w + x];
            }
            out[y * w + x] = s;
        }
    }
    Field { w, h, data: out }
}

/// Central-difference gradients of a field.
fn gradients(f: &Field) -> (Field, Field) {
    let (w, h) = (f.w, f.h);
    let mut gx = vec![0.0f32; w * h];
    let mut gy = vec![0.0f32; w * h];
    for y in 0..h {
        for x in 0..w {
            let (xl, xr) = (x.saturating_sub(1), (x + 1).min(w - 1));
            let (yu, yd) = (y.saturating_sub(1), (y + 1).min(h - 1));
            gx[y * w + x] = (f.at(xr, y) - f.at(xl, y)) / (xr - xl).max(1) as f32;
            gy[y * w + x] = (f.at(x, yd) - f.at(x, yu)) / (yd - yu).max(1) as f32;
        }
    }
    (Field { w, h, data: gx }, Field { w, h, data: gy })
}

/// The weighted total least squares line of points: centroid and unit
/// direction, and the RMS distance from it.
fn fit_line(points: &[([f64; 2], f64)]) -> Option<([f64; 2], [f64; 2], f64)> {
    let wsum: f64 = points.iter().map(|p| p.1).sum();
    if points.len() < 2 || wsum <= 0.0 {
        return None;
    }
    let mx = points.iter().map(|(p, w)| p[0] * w).sum::<f64>() / wsum;
    let my = points.iter().map(|(p, w)| p[1] * w).sum::<f64>() / wsum;
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for (p, w) in points {
        let (dx, dy) = (p[0] - mx, p[1] - my);
        sxx += w * dx * dx;
        sxy += w * dx * dy;
        syy += w * dy * dy;
    }
    // the direction of the larger eigenvalue of the scatter matrix
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    let d = [angle.cos(), angle.sin()];
    let n = [-d[1], d[0]];
    let var = points
        .iter()
        .map(|(p, w)| {
            let r = (p[0] - mx) * n[0] + (p[1] - my) * n[1];
            w * r * r
        })
        .sum::<f64>()
        / wsum;
    Some(([mx, my], d, var.sqrt()))
}

/// The gradient component across a line with unit normal `n` at `p`.
fn cross_gradient(gx: &Field, gy: &Field, p: [f64; 2], n: [f64; 2]) -> f64 {
    gx.bilinear(p[0], p[1]) * n[0] + gy.bilinear(p[0], p[1]) * n[1]
}

/// The sub-pixel edge point near `p` across the line (normal `n`, the sign
/// of the region's gradient): the offset of the peak of the cross gradient
/// within ±2.5 px, and the peak value.
fn edge_peak(gx: &Field, gy: &Field, p: [f64; 2], n: [f64; 2]) -> Option<(f64, f64)> {
    const STEP: f64 = 0.5;
    let vals: Vec<f64> = (-5..=5)
        .map(|k| {
            let o = f64::from(k) * STEP;
            cross_gradient(gx, gy, [p[0] + o * n[0], p[1] + o * n[1]], n)
        })
        .collect();
    let (best, &peak) = vals.iter().enumerate().max_by(|a, b| a.1.total_cmp(b.1))?;
    if best == 0 || best == vals.len() - 1 || peak <= 0.0 {
        return None;
    }
    let (l, r) = (vals[best - 1], vals[best + 1]);
    let den = l - 2.0 * peak + r;
    let shift = if den < 0.0 { 0.5 * (l - r) / den } else { 0.0 };
    Some(((best as f64 - 5.0 + shift) * STEP, peak))
}

/// Grows the regions of edge pixels with one gradient direction.
fn regions(
    edges: &GrayImage,
    gx: &Field,
    gy: &Field,
    opts: &LineOptions,
) -> Vec<Vec<(usize, usize)>> {
    let (w, h) = (gx.w, gx.h);
    let is_edge = |x: usize, y: usize| edges.get_pixel(x as u32, y as u32)[0] > 0;
    let mut seeds: Vec<(usize, usize, f32)> = Vec::new();
    for y in 0..h {
        for x in 0..w {
            if is_edge(x, y) {
                seeds.push((x, y, gx.at(x, y).hypot(gy.at(x, y))));
            }
        }
    }
    seeds.sort_by(|a, b| b.2.total_cmp(&a.2).then((a.1, a.0).cmp(&(b.1, b.0))));
    let cos_tol = opts.angle_tolerance_deg.to_radians().cos();
    let mut used = vec![false; w * h];
    let mut out = Vec::new();
    for &(sx, sy, mag) in &seeds {
        if used[sy * w + sx] || mag <= 0.0 {
            continue;
        }
        used[sy * w + sx] = true;
        let mut region = vec![(sx, sy)];
        let mut sum = [
            f64::from(gx.at(sx, sy) / mag),
            f64::from(gy.at(sx, sy) / mag),
        ];
        let mut k = 0;
        while k < region.len() {
            let (x, y) = region[k];
            k += 1;
            for dy in -1i64..=1 {
                for dx in -1i64..=1 {
                    let (nx, ny) = (x as i64 + dx, y as i64 + dy);
                    if nx < 0 || ny < 0 || nx >= w as i64 || ny >= h as i64 {
                        continue;
                    }
                    let (nx, ny) = (nx as usize, ny as usize);
                    if used[ny * w + nx] || !is_edge(nx, ny) {
                        continue;
                    }
                    let (ex, ey) = (f64::from(gx.at(nx, ny)), f64::from(gy.at(nx, ny)));
                    let m = ex.hypot(ey);
                    let sn = sum[0].hypot(sum[1]);
                    if m == 0.0 || sn == 0.0 || (ex * sum[0] + ey * sum[1]) / (m * sn) < cos_tol {
                        continue;
                    }
                    used[ny * w + nx] = true;
                    sum = [sum[0] + ex / m, sum[1] + ey / m];
                    region.push((nx, ny));
                }
            }
        }
        if region.len() >= opts.min_pixels {
            out.push(region);
        }
    }
    out
}

/// Splits a region where it bends: its pixels in order along its line,
/// cut recursively (Douglas–Peucker) where a pixel lies more than
/// `tolerance` from the chord of its part.
fn split_bends(
    region: &[(usize, usize)],
    tolerance: f64,
    min_pixels: usize,
) -> Vec<Vec<(usize, usize)>> {
    let pts: Vec<([f64; 2], f64)> = region
        .iter()
        .map(|&(x, y)| ([x as f64, y as f64], 1.0))
        .collect();
    let Some((c, d, _)) = fit_line(&pts) else {
        return Vec::new();
    };
    let mut ordered = region.to_vec();
    let t = |p: &(usize, usize)| (p.0 as f64 - c[0]) * d[0] + (p.1 as f64 - c[1]) * d[1];
    ordered.sort_by(|a, b| t(a).total_cmp(&t(b)));
    let mut out = Vec::new();
    let mut stack = vec![ordered];
    while let Some(part) = stack.pop() {
        if part.len() < min_pixels {
            continue;
        }
        let (a, b) = (part[0], part[part.len() - 1]);
        let (ax, ay, bx, by) = (a.0 as f64, a.1 as f64, b.0 as f64, b.1 as f64);
        let len = (bx - ax).hypot(by - ay);
        let far = part
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let dist = if len == 0.0 {
                    0.0
                } else {
                    ((p.0 as f64 - ax) * (by - ay) - (p.1 as f64 - ay) * (bx - ax)).abs() / len
                };
                (i, dist)
            })
            .max_by(|x, y| x.1.total_cmp(&y.1));
        match far {
            Some((i, dist)) if dist > tolerance && i > 0 && i + 1 < part.len() => {
                stack.push(part[..=i].to_vec());
                stack.push(part[i..].to_vec());
            }
            _ => out.push(part),
        }
    }
    out
}

/// Fits and refines one region into a segment.
fn refine(region: &[(usize, usize)], gx: &Field, gy: &Field) -> Option<Segment> {
    let pts: Vec<([f64; 2], f64)> = region
        .iter()
        .map(|&(x, y)| {
            (
                [x as f64, y as f64],
                f64::from(gx.at(x, y).hypot(gy.at(x, y))),
            )
        })
        .collect();
    let (mut c, mut d, _) = fit_line(&pts)?;
    // the normal along the region's gradient
    let (sx, sy) = region.iter().fold((0.0, 0.0), |s, &(x, y)| {
        (s.0 + f64::from(gx.at(x, y)), s.1 + f64::from(gy.at(x, y)))
    });
    let mut n = [-d[1], d[0]];
    if n[0] * sx + n[1] * sy < 0.0 {
        n = [-n[0], -n[1]];
    }
    let along = |p: [f64; 2], c: [f64; 2], d: [f64; 2]| (p[0] - c[0]) * d[0] + (p[1] - c[1]) * d[1];
    let (mut t0, mut t1) = pts.iter().fold((f64::MAX, f64::MIN), |(lo, hi), (p, _)| {
        let t = along(*p, c, d);
        (lo.min(t), hi.max(t))
    });
    let mut accepted: Vec<([f64; 2], f64)> = Vec::new();
    for round in 0..3 {
        let steps = ((t1 - t0).ceil() as i64).max(1);
        let mut found = Vec::new();
        for k in 0..=steps {
            let t = t0 + (t1 - t0) * k as f64 / steps as f64;
            let p = [c[0] + t * d[0], c[1] + t * d[1]];
            if let Some((off, peak)) = edge_peak(gx, gy, p, n) {
                found.push(([p[0] + off * n[0], p[1] + off * n[1]], peak, off));
            }
        }
        let limit = if round == 0 { 1.5 } else { 0.75 };
        accepted = found
            .iter()
            .filter(|f| f.2.abs() <= limit)
            .map(|f| (f.0, f.1))
            .collect();
        if accepted.len() < 3 {
            return None;
        }
        let (c2, mut d2, _) = fit_line(&accepted)?;
        if d2[0] * d[0] + d2[1] * d[1] < 0.0 {
            d2 = [-d2[0], -d2[1]];
        }
        c = c2;
        d = d2;
        n = if n[0] * -d[1] + n[1] * d[0] >= 0.0 {
            [-d[1], d[0]]
        } else {
            [d[1], -d[0]]
        };
        let (lo, hi) = accepted
            .iter()
            .fold((f64::MAX, f64::MIN), |(lo, hi), (p, _)| {
                let t = along(*p, c, d);
                (lo.min(t), hi.max(t))
            });
        t0 = lo;
        t1 = hi;
    }
    // walk the ends out while the edge goes on
    let mut peaks: Vec<f64> = accepted.iter().map(|a| a.1).collect();
    peaks.sort_by(f64::total_cmp);
    let half = 0.5 * peaks[peaks.len() / 2];
    let on_edge = |t: f64| {
        let p = [c[0] + t * d[0], c[1] + t * d[1]];
        // the edge goes on where the cross gradient still peaks on this
        // line, pointing across it, not where it bends to the next edge
        edge_peak(gx, gy, p, n).is_some_and(|(off, peak)| {
            let q = [p[0] + off * n[0], p[1] + off * n[1]];
            off.abs() <= 0.3 && peak >= half && cross_gradient(gx, gy, q, d).abs() <= 0.25 * peak
        })
    };
    for _ in 0..24 {
        if !on_edge(t0 - 0.5) {
            break;
        }
        t0 -= 0.5;
    }
    for _ in 0..24 {
        if !on_edge(t1 + 0.5) {
            break;
        }
        t1 += 0.5;
    }
    Some(Segment {
        a: [c[0] + t0 * d[0], c[1] + t0 * d[1]],
        b: [c[0] + t1 * d[0], c[1] + t1 * d[1]],
    })
}

/// Whether `s` and `t` lie on one line with a gap under `gap` pixels.
fn mergeable(s: &Segment, t: &Segment, gap: f64) -> bool {
    let (ds, dt) = (s.direction(), t.direction());
    let cos = (ds[0] * dt[0] + ds[1] * dt[1]).abs();
    if cos < 0.75_f64.to_radians().cos() {
        return false;
    }
    let (long, short) = if s.length() >= t.length() {
        (s, t)
    } else {
        (t, s)
    };
    if long.line_distance(short.a).abs() > 1.0 || long.line_distance(short.b).abs() > 1.0 {
        return false;
    }
    let (ta, tb) = (long.along(short.a), long.along(short.b));
    let (lo, hi) = (ta.min(tb), ta.max(tb));
    lo <= long.length() + gap && hi >= -gap
}

fn merge(s: &Segment, t: &Segment) -> Segment {
    let (long, short) = if s.length() >= t.length() {
        (s, t)
    } else {
        (t, s)
    };
    let d = long.direction();
    let ts = [0.0, long.length(), long.along(short.a), long.along(short.b)];
    let lo = ts.iter().copied().fold(f64::MAX, f64::min);
    let hi = ts.iter().copied().fold(f64::MIN, f64::max);
    Segment {
        a: [long.a[0] + lo * d[0], long.a[1] + lo * d[1]],
        b: [long.a[0] + hi * d[0], long.a[1] + hi * d[1]],
    }
}

/// The straight segments of the image (see the module documentation),
/// longest first.
pub fn extract_segments(image: &GrayImage, opts: &LineOptions) -> Vec<Segment> {
    if image.width() < 3 || image.height() < 3 {
        return Vec::new();
    }
    let edges = imageproc::edges::canny(image, opts.canny_low, opts.canny_high.max(opts.canny_low));
    let blurred = blur(image, opts.blur_sigma);
    let (gx, gy) = gradients(&blurred);
    let mut segs: Vec<Segment> = regions(&edges, &gx, &gy, opts)
        .iter()
        .flat_map(|r| split_bends(r, 1.5, opts.min_pixels))
        .filter_map(|r| refine(&r, &gx, &gy))
        .collect();
    // merge until nothing changes
    loop {
        let mut merged = false;
        'outer: for i in 0..segs.len() {
            for j in i + 1..segs.len() {
                if mergeable(&segs[i], &segs[j], 4.0) {
                    segs[i] = merge(&segs[i], &segs[j]);
                    segs.swap_remove(j);
                    merged = true;
                    break 'outer;
                }
            }
        }
        if !merged {
            break;
        }
    }
    segs.retain(|s| s.length() >= opts.min_length_px);
    segs.sort_by(|a, b| b.length().total_cmp(&a.length()));
    segs
}
