//! The pinhole camera over the pad, and its JSON sidecar.
//!
//! Pad frame: origin at a pad corner, `x` along the pad's columns, `y` along
//! its rows, `z` up, the pad surface `z = 0`, millimetres. A camera maps a pad
//! point to camera coordinates by `x_cam = R · x_pad + t` and to the image by
//! `u = fx · x/z + cx` (columns), `v = fy · y/z + cy` (rows, row 0 at the top).
//! Integer image coordinates are pixel centres: pixel `(i, j)` covers
//! `[i − ½, i + ½] × [j − ½, j + ½]`.

use crate::motion::{mat_mul_vec, mat_t_mul_vec, Mat3, V3};
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use steinitz_base::vec3;

/// How far `R` may be from a rotation (`|RᵀR − I|` entrywise, `|det R − 1|`)
/// and still be read: a sidecar written with 6 or more significant digits
/// passes.
pub const ROTATION_TOLERANCE: f64 = 1e-5;

/// The largest image width or height a sidecar may give: the renderer
/// allocates per sample, so a size from a file is bounded.
pub const MAX_IMAGE_SIDE: u32 = 16_384;

/// A calibrated pinhole camera looking at the pad.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Camera {
    /// Image width in pixels (columns).
    pub width: u32,
    /// Image height in pixels (rows).
    pub height: u32,
    /// Focal length along the columns, in pixels.
    pub fx: f64,
    /// Focal length along the rows, in pixels.
    pub fy: f64,
    /// Principal point, column.
    pub cx: f64,
    /// Principal point, row.
    pub cy: f64,
    /// `R` of `x_cam = R · x_pad + t`, rows first.
    pub rotation: Mat3,
    /// `t` of `x_cam = R · x_pad + t`, millimetres.
    pub translation_mm: V3,
}

/// A ray in the pad frame: the points `origin + s · direction`, `s ≥ 0`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Ray {
    /// Where the ray starts (the camera centre).
    pub origin: V3,
    /// Unit direction.
    pub direction: V3,
}

impl Ray {
    /// The point at parameter `s`.
    pub fn at(&self, s: f64) -> V3 {
        vec3::add(self.origin, vec3::scale(self.direction, s))
    }

    /// Where the ray meets the plane `z = height`, if it does so in front of
    /// its origin.
    pub fn hit_height(&self, height: f64) -> Option<V3> {
        let dz = self.direction[2];
        if dz == 0.0 {
            return None;
        }
        let s = (height - self.origin[2]) / dz;
        (s > 0.0).then(|| self.at(s))
    }
}

impl Camera {
    /// A camera looking at `target` (pad frame) from `distance` mm, its
    /// centre at `elevation_deg` above the pad plane and `azimuth_deg`
    /// counter-clockwise from the pad's `x` axis seen from above; image rows
    /// point down the pad's `z` as far as possible (the horizon is level),
    /// the principal point is the image centre and both focal lengths are
    /// `focal_px`. At elevation 90° the image columns run along the direction
    /// of azimuth + 90°.
    pub fn look_at(
        target: V3,
        distance: f64,
        elevation_deg: f64,
        azimuth_deg: f64,
        (width, height): (u32, u32),
        focal_px: f64,
    ) -> Camera {
        let (el, az) = (elevation_deg.to_radians(), azimuth_deg.to_radians());
        let back = [el.cos() * az.cos(), el.cos() * az.sin(), el.sin()];
        let centre = vec3::add(target, vec3::scale(back, distance));
        let forward = vec3::scale(back, -1.0);
        // the limit of forward × z_up at any elevation, so 90° is not special
        let right = [-az.sin(), az.cos(), 0.0];
        let down = vec3::cross(forward, right);
        let rotation = [right, down, forward];
        let translation_mm = vec3::scale(mat_mul_vec(&rotation, centre), -1.0);
        Camera {
            width,
            height,
            fx: focal_px,
            fy: focal_px,
            cx: (f64::from(width) - 1.0) / 2.0,
            cy: (f64::from(height) - 1.0) / 2.0,
            rotation,
            translation_mm,
        }
    }

    /// A pad point in camera coordinates.
    pub fn to_camera(&self, p: V3) -> V3 {
        vec3::add(mat_mul_vec(&self.rotation, p), self.translation_mm)
    }

    /// A camera-frame point in the pad frame.
    pub fn to_pad(&self, q: V3) -> V3 {
        mat_t_mul_vec(&self.rotation, vec3::sub(q, self.translation_mm))
    }

    /// The camera centre in the pad frame, `−Rᵀ t`.
    pub fn centre(&self) -> V3 {
        self.to_pad([0.0; 3])
    }

    /// The image point `(u, v)` of a camera-frame point, `None` unless it is
    /// in front of the camera (`z > 0`).
    pub fn project_camera(&self, q: V3) -> Option<[f64; 2]> {
        (q[2] > 0.0).then(|| {
            [
                self.fx * q[0] / q[2] + self.cx,
                self.fy * q[1] / q[2] + self.cy,
            ]
        })
    }

    /// The image point `(u, v)` of a pad point, `None` unless it is in front
    /// of the camera.
    pub fn project(&self, p: V3) -> Option<[f64; 2]> {
        self.project_camera(self.to_camera(p))
    }

    /// The direction (camera frame, not normalized, `z = 1`) of the ray
    /// through the image point `(u, v)`.
    pub fn camera_direction(&self, uv: [f64; 2]) -> V3 {
        [
            (uv[0] - self.cx) / self.fx,
            (uv[1] - self.cy) / self.fy,
            1.0,
        ]
    }

    /// The ray through the image point `(u, v)`, in the pad frame.
    pub fn ray(&self, uv: [f64; 2]) -> Ray {
        let d = mat_t_mul_vec(&self.rotation, self.camera_direction(uv));
        Ray {
            origin: self.centre(),
            direction: vec3::unit(d),
        }
    }

    /// The mean of the two focal lengths: pixels per unit of `tan(angle)`
    /// near the principal point.
    pub fn focal(&self) -> f64 {
        0.5 * (self.fx + self.fy)
    }

    /// Whether the image point lies inside the image (pixel centres
    /// `0..width`, `0..height`, half a pixel of border included).
    pub fn in_image(&self, uv: [f64; 2]) -> bool {
        uv[0] >= -0.5
            && uv[1] >= -0.5
            && uv[0] <= f64::from(self.width) - 0.5
            && uv[1] <= f64::from(self.height) - 0.5
    }

    /// Checks what the type alone does not: sizes from 1 to [`MAX_IMAGE_SIDE`], numbers finite,
    /// focal lengths positive, `R` a rotation; the error names the JSON path
    /// (below `camera`) and the reason.
    pub fn validate(&self) -> Result<(), (String, String)> {
        let bad = |path: &str, reason: &str| Err((format!("camera.{path}"), reason.to_string()));
        for (name, v) in [("width", self.width), ("height", self.height)] {
            if v == 0 || v > MAX_IMAGE_SIDE {
                return bad(name, &format!("must be 1 to {MAX_IMAGE_SIDE} pixels"));
            }
        }
        for (name, v) in [("fx", self.fx), ("fy", self.fy)] {
            if !(v.is_finite() && v > 0.0) {
                return bad(name, "must be a positive finite number");
            }
        }
        for (name, v) in [("cx", self.cx), ("cy", self.cy)] {
            if !v.is_finite() {
                return bad(name, "must be finite");
            }
        }
        for (i, row) in self.rotation.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                if !v.is_finite() {
                    return bad(&format!("rotation[{i}][{j}]"), "must be finite");
                }
            }
        }
        for (i, v) in self.translation_mm.iter().enumerate() {
            if !v.is_finite() {
                return bad(&format!("translation_mm[{i}]"), "must be finite");
            }
        }
        let r = &self.rotation;
        for i in 0..3 {
            for j in 0..3 {
                let dot = vec3::dot(r[i], r[j]);
                let want = if i == j { 1.0 } else { 0.0 };
                if (dot - want).abs() > ROTATION_TOLERANCE {
                    return bad(
                        "rotation",
                        &format!("is not a rotation: rows {i} and {j} have dot product {dot}"),
                    );
                }
            }
        }
        let det = vec3::dot(r[0], vec3::cross(r[1], r[2]));
        if (det - 1.0).abs() > ROTATION_TOLERANCE {
            return bad(
                "rotation",
                &format!("is not a rotation: determinant {det} (a reflection when −1)"),
            );
        }
        Ok(())
    }
}

/// Why a camera sidecar could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum CameraError {
    /// The file could not be read.
    #[error("{}: cannot read: {source}", path.display())]
    Read {
        /// The sidecar file.
        path: PathBuf,
        /// What went wrong.
        #[source]
        source: steinitz_base::input::InputError,
    },
    /// The file is not the sidecar JSON, or a field has the wrong type.
    #[error("{}: {}{reason}", path.display(), place(*line, *column, json_path))]
    Json {
        /// The sidecar file.
        path: PathBuf,
        /// 1-based line of the problem, 0 when unknown.
        line: usize,
        /// 1-based column of the problem, 0 when unknown.
        column: usize,
        /// The JSON path of the field (`camera.fx`), empty when the text
        /// is no JSON at all.
        json_path: String,
        /// What is wrong there.
        reason: String,
    },
    /// The JSON has the right shape but a value that is no camera.
    #[error("{}: at {json_path}: {reason}", path.display())]
    Invalid {
        /// The sidecar file.
        path: PathBuf,
        /// The JSON path of the value.
        json_path: String,
        /// What is wrong with it.
        reason: String,
    },
    /// The file could not be written.
    #[error("{}: cannot write: {source}", path.display())]
    Write {
        /// The file that was not written.
        path: PathBuf,
        /// What went wrong.
        #[source]
        source: std::io::Error,
    },
}

fn place(line: usize, column: usize, json_path: &str) -> String {
    let mut s = String::new();
    if line > 0 {
        s += &format!("line {line} column {column}: ");
    }
    if !json_path.is_empty() {
        s += &format!("at {json_path}: ");
    }
    s
}

/// The sidecar document: `{"camera": {...}}`; other top-level keys are
/// allowed and ignored.
#[derive(Debug, Serialize, Deserialize)]
struct Sidecar {
    camera: Camera,
}

/// The sidecar path of an image: the same path with the extension `.json`
/// (`view.png` → `view.json`).
pub fn sidecar_path(image: &Path) -> PathBuf {
    image.with_extension("json")
}

/// Reads a camera from the JSON text of a sidecar; `path` only names the
/// file in errors.
pub fn camera_from_json(text: &str, path: &Path) -> Result<Camera, CameraError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let parsed: Result<Sidecar, _> = serde_path_to_error::deserialize(&mut de);
    let json_error = |json_path: String, e: serde_json::Error| {
        let message = e.to_string();
        let at = format!(" at line {} column {}", e.line(), e.column());
        let reason = message.strip_suffix(&at).unwrap_or(&message).to_string();
        let json_path = match e.classify() {
            serde_json::error::Category::Data if json_path == "." => "$".to_string(),
            serde_json::error::Category::Data => json_path,
            _ => String::new(),
        };
        CameraError::Json {
            path: path.to_path_buf(),
            line: e.line(),
            column: e.column(),
            json_path,
            reason,
        }
    };
    let sidecar = match parsed {
        Ok(s) => s,
        Err(e) => {
            let json_path = e.path().to_string();
            return Err(json_error(json_path, e.into_inner()));
        }
    };
    de.end().map_err(|e| json_error(String::new(), e))?;
    sidecar
        .camera
        .validate()
        .map_err(|(json_path, reason)| CameraError::Invalid {
            path: path.to_path_buf(),
            json_path,
            reason,
        })?;
    Ok(sidecar.camera)
}

/// Reads a camera sidecar file. Numbers written by [`write_camera`] (the
/// shortest decimals that name their doubles) read back to within one unit
/// in the last place.
pub fn read_camera(path: &Path) -> Result<Camera, CameraError> {
    let read = |source| CameraError::Read {
        path: path.to_path_buf(),
        source,
    };
    let bytes = steinitz_base::input::read_bounded(path).map_err(read)?;
    let text = steinitz_base::input::utf8_text(bytes).map_err(|e| CameraError::Json {
        path: path.to_path_buf(),
        line: 0,
        column: 0,
        json_path: String::new(),
        reason: e.to_string(),
    })?;
    camera_from_json(&text, path)
}

/// The sidecar JSON text of a camera.
pub fn camera_to_json(camera: &Camera) -> String {
    let doc = Sidecar {
        camera: camera.clone(),
    };
    let mut s = serde_json::to_string_pretty(&doc).expect("a camera serializes");
    s.push('\n');
    s
}

/// Writes a camera sidecar atomically.
pub fn write_camera(path: &Path, camera: &Camera) -> Result<(), CameraError> {
    steinitz_io::write_atomically(path, camera_to_json(camera).as_bytes()).map_err(|source| {
        CameraError::Write {
            path: path.to_path_buf(),
            source,
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: V3, b: V3, tol: f64) -> bool {
        (0..3).all(|i| (a[i] - b[i]).abs() <= tol)
    }

    /// `serde_json` reads decimals to within one unit in the last place, not
    /// always to the nearest double.
    fn same_camera(a: &Camera, b: &Camera) -> bool {
        let near = |x: f64, y: f64| (x - y).abs() <= 4.0 * f64::EPSILON * x.abs().max(y.abs());
        a.width == b.width
            && a.height == b.height
            && [(a.fx, b.fx), (a.fy, b.fy), (a.cx, b.cx), (a.cy, b.cy)]
                .iter()
                .all(|&(x, y)| near(x, y))
            && (0..3).all(|i| {
                near(a.translation_mm[i], b.translation_mm[i])
                    && (0..3).all(|j| near(a.rotation[i][j], b.rotation[i][j]))
            })
    }

    #[test]
    fn look_at_puts_the_target_at_the_principal_point() {
        let target = [100.0, 80.0, 5.0];
        for (el, az) in [(45.0, 0.0), (60.0, 130.0), (90.0, 10.0), (20.0, -75.0)] {
            let cam = Camera::look_at(target, 300.0, el, az, (640, 480), 800.0);
            assert!(cam.validate().is_ok());
            let uv = cam.project(target).unwrap();
            assert!((uv[0] - cam.cx).abs() < 1e-9 && (uv[1] - cam.cy).abs() < 1e-9);
            let c = cam.centre();
            assert!((vec3::norm(vec3::sub(c, target)) - 300.0).abs() < 1e-9);
            assert!((c[2] - target[2] - 300.0 * el.to_radians().sin()).abs() < 1e-9);
        }
    }

    #[test]
    fn the_horizon_is_level_and_up_is_up_in_the_image() {
        let cam = Camera::look_at([0.0, 0.0, 0.0], 300.0, 40.0, 25.0, (640, 480), 800.0);
        let low = cam.project([0.0, 0.0, 0.0]).unwrap();
        let high = cam.project([0.0, 0.0, 10.0]).unwrap();
        assert!(high[1] < low[1], "a higher point is further up the image");
        assert!(
            (high[0] - low[0]).abs() < 1e-9,
            "verticals through the centre stay vertical"
        );
    }

    #[test]
    fn rays_pass_through_what_projects_to_their_pixel() {
        let cam = Camera::look_at([50.0, 40.0, 0.0], 250.0, 55.0, 200.0, (320, 240), 400.0);
        for p in [[50.0, 40.0, 0.0], [60.0, 30.0, 12.0], [20.0, 70.0, 3.0]] {
            let uv = cam.project(p).unwrap();
            let ray = cam.ray(uv);
            let s = vec3::norm(vec3::sub(p, ray.origin));
            assert!(close(ray.at(s), p, 1e-9));
        }
        let ray = cam.ray([10.0, 200.0]);
        let hit = ray.hit_height(0.0).unwrap();
        let back = cam.project(hit).unwrap();
        assert!((back[0] - 10.0).abs() < 1e-9 && (back[1] - 200.0).abs() < 1e-9);
    }

    #[test]
    fn sidecar_round_trips_and_names_bad_fields() {
        let cam = Camera::look_at([50.0, 40.0, 0.0], 250.0, 55.0, 200.0, (320, 240), 400.0);
        let text = camera_to_json(&cam);
        let back = camera_from_json(&text, Path::new("v.json")).unwrap();
        assert!(same_camera(&back, &cam));

        let bad = text.replace("\"fx\": 400.0", "\"fx\": \"wide\"");
        let e = camera_from_json(&bad, Path::new("v.json"))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("v.json: line "), "{e}");
        assert!(e.contains("at camera.fx:"), "{e}");

        let huge = text.replace("\"width\": 320", "\"width\": 4000000000");
        let e = camera_from_json(&huge, Path::new("v.json"))
            .unwrap_err()
            .to_string();
        assert_eq!(e, "v.json: at camera.width: must be 1 to 16384 pixels");

        let neg = text.replace("\"fx\": 400.0", "\"fx\": -4.0");
        let e = camera_from_json(&neg, Path::new("v.json"))
            .unwrap_err()
            .to_string();
        assert_eq!(e, "v.json: at camera.fx: must be a positive finite number");

        let mut skew = cam.clone();
        skew.rotation[0] = [2.0, 0.0, 0.0];
        let e = camera_from_json(&camera_to_json(&skew), Path::new("v.json"))
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("v.json: at camera.rotation: is not a rotation"),
            "{e}"
        );

        let e = camera_from_json("{\"camera\": ", Path::new("v.json"))
            .unwrap_err()
            .to_string();
        assert!(e.starts_with("v.json: line 1 column 11: "), "{e}");
        let e = camera_from_json("{}", Path::new("v.json"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("missing field `camera`"), "{e}");
    }

    #[test]
    fn sidecar_files_are_written_and_read() {
        let dir = steinitz_testkit::scratch("vision-sidecar");
        let path = dir.join("view.json");
        let cam = Camera::look_at([10.0, 10.0, 0.0], 200.0, 70.0, 0.0, (64, 48), 100.0);
        write_camera(&path, &cam).unwrap();
        assert!(same_camera(&read_camera(&path).unwrap(), &cam));
        let e = read_camera(&dir.join("missing.json"))
            .unwrap_err()
            .to_string();
        assert!(e.contains("missing.json: cannot read"), "{e}");
        assert_eq!(
            sidecar_path(Path::new("a/view.png")),
            Path::new("a/view.json")
        );
    }
}
