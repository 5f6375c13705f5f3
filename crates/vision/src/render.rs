//! The camera's picture of a solid on the pad: an 8-bit grayscale image.
//!
//! Floats only; nothing here decides anything exact. The solid's faces are
//! triangulated exactly (`steinitz_solid::triangulate`), placed by the
//! candidate motion, clipped against a near plane in front of the camera,
//! projected, and rasterized into a supersampled z-buffer that keeps `1/z`
//! (interpolated linearly in the image, which is perspective-correct) and the
//! face of each sample. Faces turned away from the camera are skipped (a
//! closed surface hides them anyway). A sample the solid does not cover shows
//! the pad — a uniform gray, or a faint checkerboard when asked — where its
//! ray meets `z = 0` inside the pad, else the background. Faces are shaded by
//! their normal with a fixed light (half-Lambert: `0.5 + 0.5 n·l`, so faces
//! turned from the light still differ). The samples of each pixel are
//! averaged (anti-aliasing), then optional Gaussian noise is added.

use crate::camera::{Camera, CameraError};
use crate::motion::{Placed, V3};
use image::GrayImage;
use std::path::Path;
use steinitz_base::vec3;

/// No face: the pad or the background.
pub const NO_FACE: u32 = u32::MAX;

/// How to render.
#[derive(Debug, Clone, PartialEq)]
pub struct RenderOptions {
    /// Samples per pixel along each axis (1 = no anti-aliasing).
    pub supersample: u32,
    /// Gray level of the pad.
    pub pad_gray: u8,
    /// The pad's size along `x` and `y` from its corner at the origin; `None`
    /// for a pad without end.
    pub pad_size_mm: Option<[f64; 2]>,
    /// A checkerboard on the pad with squares of this size (mm), its two
    /// grays `pad_gray ± texture_contrast`; `None` for a uniform pad.
    pub pad_texture_mm: Option<f64>,
    /// Half the difference between the checkerboard's two grays.
    pub texture_contrast: u8,
    /// Gray level where no pad is (beyond its edge or above the horizon).
    pub background_gray: u8,
    /// The direction towards the light, pad frame (need not be unit).
    pub light: V3,
    /// Gray of a face turned fully away from the light.
    pub dark_gray: f64,
    /// Gray of a face facing the light.
    pub bright_gray: f64,
    /// Standard deviation of the Gaussian noise added to each pixel, gray
    /// levels; 0 for none.
    pub noise_sigma: f64,
    /// Seed of the noise.
    pub seed: u64,
}

impl Default for RenderOptions {
    fn default() -> Self {
        RenderOptions {
            supersample: 3,
            pad_gray: 140,
            pad_size_mm: None,
            pad_texture_mm: None,
            texture_contrast: 6,
            background_gray: 30,
            // chosen so a box's five visible normals get well-separated grays
            light: [0.3, 0.55, 0.78],
            dark_gray: 30.0,
            bright_gray: 240.0,
            noise_sigma: 0.0,
            seed: 1,
        }
    }
}

/// Which face each sample of a supersampled image shows.
#[derive(Debug, Clone)]
pub struct FaceIdBuffer {
    /// Width in samples.
    pub width: usize,
    /// Height in samples.
    pub height: usize,
    /// Samples per pixel along each axis.
    pub scale: u32,
    /// Face index per sample, row by row; [`NO_FACE`] where none.
    pub ids: Vec<u32>,
    /// `1/z` (camera depth) per sample, 0 where no face.
    pub inverse_depth: Vec<f32>,
}

impl FaceIdBuffer {
    /// The sample nearest to the image point `(u, v)`, if inside.
    fn sample_index(&self, uv: [f64; 2]) -> Option<(usize, usize)> {
        let s = f64::from(self.scale);
        let x = ((uv[0] + 0.5) * s).floor();
        let y = ((uv[1] + 0.5) * s).floor();
        (x >= 0.0 && y >= 0.0 && (x as usize) < self.width && (y as usize) < self.height)
            .then_some((x as usize, y as usize))
    }

    /// The face seen at the image point `(u, v)`, if any.
    pub fn face_at(&self, uv: [f64; 2]) -> Option<usize> {
        let (x, y) = self.sample_index(uv)?;
        let id = self.ids[y * self.width + x];
        (id != NO_FACE).then_some(id as usize)
    }

    /// Whether any sample within `radius` pixels (a square) of `(u, v)`
    /// shows one of `faces`.
    pub fn any_near(&self, uv: [f64; 2], radius: f64, faces: &[usize]) -> bool {
        let s = f64::from(self.scale);
        let r = (radius * s).ceil() as i64;
        let cx = ((uv[0] + 0.5) * s).floor() as i64;
        let cy = ((uv[1] + 0.5) * s).floor() as i64;
        for y in (cy - r).max(0)..=(cy + r).min(self.height as i64 - 1) {
            for x in (cx - r).max(0)..=(cx + r).min(self.width as i64 - 1) {
                let id = self.ids[y as usize * self.width + x as usize];
                if id != NO_FACE && faces.contains(&(id as usize)) {
                    return true;
                }
            }
        }
        false
    }
}

/// A rendered image with the face buffer it came from.
#[derive(Debug, Clone)]
pub struct Rendering {
    /// The 8-bit grayscale picture, `camera.width × camera.height`.
    pub image: GrayImage,
    /// Which face each sample shows.
    pub faces: FaceIdBuffer,
}

/// Camera-frame triangles of the placed solid facing the camera, clipped to
/// `z ≥ near`, projected to sample coordinates (`x = (u + ½)·s − ½`, so
/// samples sit at integer positions) with their `1/z`.
fn projected_triangles(camera: &Camera, placed: &Placed, scale: f64) -> Vec<([[f64; 3]; 3], u32)> {
    const NEAR: f64 = 1e-3;
    let centre = camera.centre();
    let cam: Vec<V3> = placed
        .vertices
        .iter()
        .map(|&p| camera.to_camera(p))
        .collect();
    let mut out = Vec::with_capacity(placed.triangles.len());
    for &(t, face) in &placed.triangles {
        let on_plane = placed.vertices[t[0]];
        if vec3::dot(placed.normals[face], vec3::sub(centre, on_plane)) <= 0.0 {
            continue;
        }
        let poly = clip_near([cam[t[0]], cam[t[1]], cam[t[2]]], NEAR);
        let to_sample = |q: V3| {
            let iz = 1.0 / q[2];
            let u = camera.fx * q[0] * iz + camera.cx;
            let v = camera.fy * q[1] * iz + camera.cy;
            [(u + 0.5) * scale - 0.5, (v + 0.5) * scale - 0.5, iz]
        };
        let pts: Vec<[f64; 3]> = poly.into_iter().map(to_sample).collect();
        for k in 1..pts.len().saturating_sub(1) {
            out.push(([pts[0], pts[k], pts[k + 1]], face as u32));
        }
    }
    out
}

/// Sutherland–Hodgman against `z ≥ near`.
fn clip_near(tri: [V3; 3], near: f64) -> Vec<V3> {
    let mut out = Vec::with_capacity(4);
    for i in 0..3 {
        let (a, b) = (tri[i], tri[(i + 1) % 3]);
        let (ina, inb) = (a[2] >= near, b[2] >= near);
        if ina {
            out.push(a);
        }
        if ina != inb {
            let s = (near - a[2]) / (b[2] - a[2]);
            out.push(vec3::add(a, vec3::scale(vec3::sub(b, a), s)));
        }
    }
    out
}

/// The z-buffer pass: which face each sample shows, and its `1/z`.
pub fn face_buffer(camera: &Camera, placed: &Placed, scale: u32) -> FaceIdBuffer {
    let scale = scale.max(1);
    let (w, h) = (
        camera.width as usize * scale as usize,
        camera.height as usize * scale as usize,
    );
    let mut buf = FaceIdBuffer {
        width: w,
        height: h,
        scale,
        ids: vec![NO_FACE; w * h],
        inverse_depth: vec![0.0; w * h],
    };
    for (tri, face) in projected_triangles(camera, placed, f64::from(scale)) {
        rasterize(&mut buf, tri, face);
    }
    buf
}

fn rasterize(buf: &mut FaceIdBuffer, t: [[f64; 3]; 3], face: u32) {
    let [a, b, c] = t;
    let area = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if area == 0.0 || !area.is_finite() {
        return;
    }
    let lo_x = a[0].min(b[0]).min(c[0]).ceil().max(0.0);
    let hi_x = a[0].max(b[0]).max(c[0]).floor().min(buf.width as f64 - 1.0);
    let lo_y = a[1].min(b[1]).min(c[1]).ceil().max(0.0);
    let hi_y = a[1]
        .max(b[1])
        .max(c[1])
        .floor()
        .min(buf.height as f64 - 1.0);
    if lo_x > hi_x || lo_y > hi_y {
        return;
    }
    let inv = 1.0 / area;
    // barycentric weight of each corner as an affine function of (x, y)
    let edge = |p: [f64; 3], q: [f64; 3]| {
        let ex = (q[1] - p[1]) * -inv;
        let ey = (q[0] - p[0]) * inv;
        let e0 = ((q[0] - p[0]) * (-p[1]) - (q[1] - p[1]) * (-p[0])) * inv;
        (ex, ey, e0)
    };
    let (w0x, w0y, w00) = edge(b, c);
    let (w1x, w1y, w10) = edge(c, a);
    let (w2x, w2y, w20) = edge(a, b);
    for y in lo_y as usize..=hi_y as usize {
        let yf = y as f64;
        // the span of x where all three weights are ≥ 0, so thin triangles
        // cost their area, not their bounding box
        let (mut x0, mut x1) = (lo_x, hi_x);
        for (ex, ey, e0) in [(w0x, w0y, w00), (w1x, w1y, w10), (w2x, w2y, w20)] {
            let c = e0 + ey * yf;
            if ex > 0.0 {
                x0 = x0.max((-c / ex).ceil() - 1.0);
            } else if ex < 0.0 {
                x1 = x1.min((-c / ex).floor() + 1.0);
            } else if c < 0.0 {
                x1 = x0 - 1.0;
            }
        }
        if x0 > x1 {
            continue;
        }
        let row = y * buf.width;
        for x in x0.max(lo_x) as usize..=x1.min(hi_x) as usize {
            let xf = x as f64;
            let l0 = w00 + w0x * xf + w0y * yf;
            let l1 = w10 + w1x * xf + w1y * yf;
            let l2 = w20 + w2x * xf + w2y * yf;
            if l0 < 0.0 || l1 < 0.0 || l2 < 0.0 {
                continue;
            }
            let iz = (l0 * a[2] + l1 * b[2] + l2 * c[2]) as f32;
            let k = row + x;
            if iz > buf.inverse_depth[k] {
                buf.inverse_depth[k] = iz;
                buf.ids[k] = face;
            }
        }
    }
}

/// A small fixed generator (splitmix64) for the noise.
struct Noise(u64);

impl Noise {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    fn unit(&mut self) -> f64 {
        ((self.next() >> 11) as f64 + 0.5) / (1u64 << 53) as f64
    }

    /// A standard normal deviate (Box–Muller).
    fn gaussian(&mut self) -> f64 {
        let (a, b) = (self.unit(), self.unit());
        (-2.0 * a.ln()).sqrt() * (std::f64::consts::TAU * b).cos()
    }
}

/// The gray of a face with outward unit normal `n` (pad frame) under the
/// options' light.
pub fn face_gray(n: V3, opts: &RenderOptions) -> f64 {
    let light = vec3::normalize(opts.light).unwrap_or([0.0, 0.0, 1.0]);
    let s = 0.5 + 0.5 * vec3::dot(n, light);
    opts.dark_gray + (opts.bright_gray - opts.dark_gray) * s
}

/// The gray of each face under the options' light.
fn face_grays(placed: &Placed, opts: &RenderOptions) -> Vec<f64> {
    placed.normals.iter().map(|&n| face_gray(n, opts)).collect()
}

/// The gray of the pad or background along the ray through sample `(x, y)`.
fn pad_gray(camera: &Camera, opts: &RenderOptions, scale: f64, x: usize, y: usize) -> f64 {
    let needs_ray = opts.pad_size_mm.is_some() || opts.pad_texture_mm.is_some();
    if !needs_ray {
        // the uniform endless pad: only the horizon matters
        let uv = [
            (x as f64 + 0.5) / scale - 0.5,
            (y as f64 + 0.5) / scale - 0.5,
        ];
        return if camera.ray(uv).hit_height(0.0).is_some() {
            f64::from(opts.pad_gray)
        } else {
            f64::from(opts.background_gray)
        };
    }
    let uv = [
        (x as f64 + 0.5) / scale - 0.5,
        (y as f64 + 0.5) / scale - 0.5,
    ];
    let Some(hit) = camera.ray(uv).hit_height(0.0) else {
        return f64::from(opts.background_gray);
    };
    if let Some([sx, sy]) = opts.pad_size_mm {
        if hit[0] < 0.0 || hit[1] < 0.0 || hit[0] > sx || hit[1] > sy {
            return f64::from(opts.background_gray);
        }
    }
    let base = f64::from(opts.pad_gray);
    match opts.pad_texture_mm {
        Some(size) if size > 0.0 => {
            let parity = ((hit[0] / size).floor() + (hit[1] / size).floor()) as i64 & 1;
            let c = f64::from(opts.texture_contrast);
            if parity == 0 {
                base + c
            } else {
                base - c
            }
        }
        _ => base,
    }
}

/// Renders the placed solid as the camera sees it.
pub fn render(camera: &Camera, placed: &Placed, opts: &RenderOptions) -> Rendering {
    let scale = opts.supersample.max(1);
    let faces = face_buffer(camera, placed, scale);
    let grays = face_grays(placed, opts);
    let (w, h) = (camera.width as usize, camera.height as usize);
    let s = scale as usize;
    let sf = f64::from(scale);
    let mut noise = Noise(opts.seed);
    // an endless uniform pad below a camera whose image holds no horizon is
    // the pad gray everywhere: no ray needed per sample
    let all_pad = opts.pad_size_mm.is_none()
        && opts.pad_texture_mm.is_none()
        && camera_sees_pad_everywhere(camera);
    let mut image = GrayImage::new(camera.width, camera.height);
    for py in 0..h {
        for px in 0..w {
            let mut sum = 0.0;
            for sy in 0..s {
                let y = py * s + sy;
                for sx in 0..s {
                    let x = px * s + sx;
                    let id = faces.ids[y * faces.width + x];
                    sum += if id == NO_FACE {
                        if all_pad {
                            f64::from(opts.pad_gray)
                        } else {
                            pad_gray(camera, opts, sf, x, y)
                        }
                    } else {
                        grays[id as usize]
                    };
                }
            }
            let mut g = sum / (s * s) as f64;
            if opts.noise_sigma > 0.0 {
                g += opts.noise_sigma * noise.gaussian();
            }
            image.put_pixel(
                px as u32,
                py as u32,
                image::Luma([g.round().clamp(0.0, 255.0) as u8]),
            );
        }
    }
    Rendering { image, faces }
}

/// Whether every image ray meets the pad plane in front of the camera (the
/// horizon is outside the image): true when the four image corners' rays all
/// go down.
fn camera_sees_pad_everywhere(camera: &Camera) -> bool {
    let (w, h) = (f64::from(camera.width), f64::from(camera.height));
    let c = camera.centre();
    c[2] > 0.0
        && [
            [-0.5, -0.5],
            [w - 0.5, -0.5],
            [-0.5, h - 0.5],
            [w - 0.5, h - 0.5],
        ]
        .iter()
        .all(|&uv| camera.ray(uv).direction[2] < 0.0)
}

/// Why an image could not be written.
#[derive(Debug, thiserror::Error)]
pub enum ImageError {
    /// The PNG could not be encoded or written.
    #[error("{}: cannot write: {reason}", path.display())]
    Write {
        /// The file that was not written.
        path: std::path::PathBuf,
        /// What went wrong.
        reason: String,
    },
    /// The sidecar could not be written.
    #[error(transparent)]
    Camera(#[from] CameraError),
    /// The PNG could not be read.
    #[error("{}: cannot read image: {reason}", path.display())]
    Read {
        /// The image file.
        path: std::path::PathBuf,
        /// What went wrong.
        reason: String,
    },
}

/// The PNG bytes of a grayscale image.
pub fn png_bytes(image: &GrayImage) -> Result<Vec<u8>, String> {
    let mut out = Vec::new();
    image
        .write_to(&mut std::io::Cursor::new(&mut out), image::ImageFormat::Png)
        .map_err(|e| e.to_string())?;
    Ok(out)
}

/// Writes the image as an 8-bit PNG and the camera as its sidecar
/// ([`crate::camera::sidecar_path`]), both atomically; the sidecar only
/// after the image.
pub fn write_view(image_path: &Path, image: &GrayImage, camera: &Camera) -> Result<(), ImageError> {
    let write = |reason: String| ImageError::Write {
        path: image_path.to_path_buf(),
        reason,
    };
    let bytes = png_bytes(image).map_err(write)?;
    steinitz_io::write_atomically(image_path, &bytes).map_err(|e| write(e.to_string()))?;
    crate::camera::write_camera(&crate::camera::sidecar_path(image_path), camera)?;
    Ok(())
}

/// Reads an 8-bit grayscale PNG (colour images are converted to gray) and
/// its camera sidecar; the image must have the sidecar's size.
pub fn read_view(image_path: &Path) -> Result<(GrayImage, Camera), ImageError> {
    let read = |reason: String| ImageError::Read {
        path: image_path.to_path_buf(),
        reason,
    };
    let bytes = steinitz_base::input::read_bounded(image_path).map_err(|e| read(e.to_string()))?;
    let image = image::load_from_memory_with_format(&bytes, image::ImageFormat::Png)
        .map_err(|e| read(e.to_string()))?
        .into_luma8();
    let camera = crate::camera::read_camera(&crate::camera::sidecar_path(image_path))?;
    if image.width() != camera.width || image.height() != camera.height {
        return Err(read(format!(
            "the image is {}×{} but its camera says {}×{}",
            image.width(),
            image.height(),
            camera.width,
            camera.height
        )));
    }
    Ok((image, camera))
}
