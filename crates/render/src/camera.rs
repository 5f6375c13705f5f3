//! The camera: rotation from world to eye coordinates, orthographic or perspective projection, and fitting
//! the projected object into a frame rectangle of the picture.

use crate::view::eye_direction;
use steinitz_base::vec3::{dot, norm, sub};

/// An axis-aligned rectangle in picture pixels (`y` grows downwards).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Rect {
    /// Left side.
    pub x: f64,
    /// Top side.
    pub y: f64,
    /// Width.
    pub w: f64,
    /// Height.
    pub h: f64,
}

/// A point after projection: picture pixel coordinates and a depth that grows away from the eye and is
/// affine in screen space (so it can be interpolated linearly across a projected triangle).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Projected {
    /// Pixel column (continuous).
    pub x: f64,
    /// Pixel row (continuous, downwards).
    pub y: f64,
    /// Depth: smaller is nearer to the eye.
    pub depth: f64,
}

/// Rotation plus projection plus fit-to-frame.
#[derive(Debug, Clone)]
pub(crate) struct Camera {
    right: [f64; 3],
    up: [f64; 3],
    eye: [f64; 3],
    center: [f64; 3],
    /// Distance of the eye from `center` for perspective; `None` for orthographic.
    eye_distance: Option<f64>,
    scale: f64,
    shift: [f64; 2],
}

impl Camera {
    /// A camera looking at `center` from the given angles; call [`Camera::fit`] before projecting.
    pub fn new(azimuth_deg: f64, elevation_deg: f64, center: [f64; 3]) -> Camera {
        let az = azimuth_deg.to_radians();
        let eye = eye_direction(azimuth_deg, elevation_deg);
        let right = [-az.sin(), az.cos(), 0.0];
        let up = steinitz_base::vec3::cross(eye, right);
        Camera {
            right,
            up,
            eye,
            center,
            eye_distance: None,
            scale: 1.0,
            shift: [0.0, 0.0],
        }
    }

    /// A camera aimed at the centre of the bounding box of `points`, fitted into `frame`
    /// (perspective with the eye at three bounding radii when asked).
    pub fn looking_at(
        azimuth_deg: f64,
        elevation_deg: f64,
        perspective: bool,
        points: &[[f64; 3]],
        frame: Rect,
    ) -> Camera {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in points {
            for k in 0..3 {
                lo[k] = lo[k].min(p[k]);
                hi[k] = hi[k].max(p[k]);
            }
        }
        let center = [0, 1, 2].map(|k| 0.5 * (lo[k] + hi[k]));
        let mut cam = Camera::new(azimuth_deg, elevation_deg, center);
        if perspective {
            let radius = points
                .iter()
                .map(|p| norm(sub(*p, center)))
                .fold(0.0, f64::max)
                .max(1e-9);
            cam.eye_distance = Some(3.0 * radius);
        }
        let bounds = cam.unscaled_bounds(points.iter().copied());
        cam.fit(bounds, frame);
        cam
    }

    /// Eye coordinates of a world point: `[right, up, towards the eye]`, relative to the centre.
    pub fn eye_coords(&self, p: [f64; 3]) -> [f64; 3] {
        let d = sub(p, self.center);
        [dot(d, self.right), dot(d, self.up), dot(d, self.eye)]
    }

    /// Turns a world direction into eye coordinates.
    pub fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        [dot(v, self.right), dot(v, self.up), dot(v, self.eye)]
    }

    /// Whether a face with outward unit normal `n` through the world point `p` turns its front to the eye.
    pub fn faces_eye(&self, n: [f64; 3], p: [f64; 3]) -> bool {
        match self.eye_distance {
            None => dot(n, self.eye) > 0.0,
            Some(d) => {
                let eye_at = [0, 1, 2].map(|k| self.center[k] + d * self.eye[k]);
                dot(n, sub(eye_at, p)) > 0.0
            }
        }
    }

    /// Screen-plane coordinates before scaling (`y` up) and the depth of a world point.
    fn unscaled(&self, p: [f64; 3]) -> ([f64; 2], f64) {
        let [x, y, z] = self.eye_coords(p);
        match self.eye_distance {
            None => ([x, y], -z),
            Some(d) => {
                let w = (d - z).max(1e-9 * d);
                ([x * d / w, y * d / w], -d / w)
            }
        }
    }

    /// Bounding box `[min_x, min_y, max_x, max_y]` of points in unscaled screen coordinates.
    pub fn unscaled_bounds(&self, points: impl Iterator<Item = [f64; 3]>) -> [f64; 4] {
        let mut b = [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ];
        for p in points {
            let ([x, y], _) = self.unscaled(p);
            b = [b[0].min(x), b[1].min(y), b[2].max(x), b[3].max(y)];
        }
        b
    }

    /// Scales and shifts so that the unscaled box `bounds` is as large as possible, centred in `frame`.
    pub fn fit(&mut self, bounds: [f64; 4], frame: Rect) {
        let bw = (bounds[2] - bounds[0]).max(1e-12);
        let bh = (bounds[3] - bounds[1]).max(1e-12);
        self.scale = (frame.w / bw).min(frame.h / bh);
        let cx = 0.5 * (bounds[0] + bounds[2]);
        let cy = 0.5 * (bounds[1] + bounds[3]);
        self.shift = [
            frame.x + 0.5 * frame.w - self.scale * cx,
            frame.y + 0.5 * frame.h + self.scale * cy,
        ];
    }

    /// Pixels per world unit at the centre.
    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// Projects a world point to picture pixels and depth.
    pub fn project(&self, p: [f64; 3]) -> Projected {
        let ([x, y], depth) = self.unscaled(p);
        Projected {
            x: self.shift[0] + self.scale * x,
            y: self.shift[1] - self.scale * y,
            depth,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn front_view_maps_x_right_and_z_up() {
        // Looking from -y (azimuth -90°, elevation 0): +x is to the right, +z is up (smaller row).
        let frame = Rect {
            x: 0.0,
            y: 0.0,
            w: 100.0,
            h: 100.0,
        };
        let pts = [[-1.0, 0.0, -1.0], [1.0, 0.0, 1.0]];
        let cam = Camera::looking_at(-90.0, 0.0, false, &pts, frame);
        let a = cam.project(pts[0]);
        let b = cam.project(pts[1]);
        assert!(b.x > a.x + 50.0);
        assert!(b.y < a.y - 50.0);
        // The eye is at -y, so a point at -y is nearer (smaller depth).
        assert!(cam.project([0.0, -1.0, 0.0]).depth < cam.project([0.0, 1.0, 0.0]).depth);
    }
}
