//! Camera-to-pad calibration from images of a known solid in known poses.
//!
//! The intrinsics (`fx`, `fy`, `cx`, `cy`) are kept; the extrinsics are
//! refined from a rough start. Parameters: a rotation vector `ω` and a
//! translation change `δ`, the camera becoming `R = exp([ω]×) R₀`,
//! `t = t₀ + δ`. Each round predicts the visible edges of every view with the
//! current camera, matches each observed segment to the predicted edge whose
//! image line is nearest (the larger distance of the segment's two ends),
//! among those it overlaps, if that is within the round's threshold (from
//! [`CalibrationOptions::start_match_px`] down to
//! [`CalibrationOptions::final_match_px`], geometrically), and then runs
//! Levenberg–Marquardt on the residuals: the signed distance of each matched
//! segment end from the image line of its whole model edge. Residuals are
//! weighted by `1 / (1 + (r/τ)²)` (Cauchy, τ the round's threshold), so a
//! wrong match pulls little; the Jacobian is by central differences.

use crate::camera::Camera;
use crate::lines::Segment;
use crate::motion::{mat_mul, rotation_vector, Placed, V3};
use crate::visible::{visible_edges, VisibilityOptions};

/// One image of the calibration solid: the solid where it is, and the
/// segments found in the image.
#[derive(Debug, Clone)]
pub struct CalibrationView<'a> {
    /// The solid in its known pose.
    pub placed: Placed<'a>,
    /// The segments observed in the image.
    pub segments: Vec<Segment>,
}

/// Settings of the calibration.
#[derive(Debug, Clone, PartialEq)]
pub struct CalibrationOptions {
    /// Matching rounds.
    pub rounds: usize,
    /// Levenberg–Marquardt steps per round.
    pub steps: usize,
    /// The first round's matching threshold, pixels.
    pub start_match_px: f64,
    /// The last round's matching threshold, pixels.
    pub final_match_px: f64,
    /// Observed segments shorter than this (pixels) are not used.
    pub min_segment_px: f64,
    /// How visible edges are predicted.
    pub visibility: VisibilityOptions,
}

impl Default for CalibrationOptions {
    fn default() -> Self {
        CalibrationOptions {
            rounds: 8,
            steps: 8,
            start_match_px: 40.0,
            final_match_px: 2.0,
            min_segment_px: 10.0,
            visibility: VisibilityOptions::default(),
        }
    }
}

/// The refined camera and how well it fits.
#[derive(Debug, Clone, PartialEq)]
pub struct Calibration {
    /// The camera with refined rotation and translation.
    pub camera: Camera,
    /// RMS of the residuals of the last round's matches, pixels.
    pub rms_px: f64,
    /// Segment ends matched in the last round.
    pub residuals: usize,
}

/// Why the calibration could not be done.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CalibrationError {
    /// Too few observed segments matched predicted edges to fix the 6
    /// parameters.
    #[error("only {found} segment ends match predicted edges; at least {needed} are needed")]
    TooFewMatches {
        /// Segment ends matched.
        found: usize,
        /// The least number that fixes the camera.
        needed: usize,
    },
}

/// A matched segment end and the model line (pad frame) it lies on.
struct Residual {
    point: [f64; 2],
    line: [V3; 2],
}

fn moved(camera: &Camera, p: &[f64; 6]) -> Camera {
    let mut c = camera.clone();
    c.rotation = mat_mul(&rotation_vector([p[0], p[1], p[2]]), &camera.rotation);
    for k in 0..3 {
        c.translation_mm[k] += p[3 + k];
    }
    c
}

/// Signed distance of `r.point` from the image line of `r.line`; `None`
/// when an end is behind the camera.
fn residual(camera: &Camera, r: &Residual) -> Option<f64> {
    let a = camera.project(r.line[0])?;
    let b = camera.project(r.line[1])?;
    let s = Segment { a, b };
    (s.length() > 0.0).then(|| s.line_distance(r.point))
}

fn matches(
    camera: &Camera,
    views: &[CalibrationView],
    opts: &CalibrationOptions,
    threshold: f64,
) -> Vec<Residual> {
    let mut out = Vec::new();
    for view in views {
        let predicted = visible_edges(camera, &view.placed, &opts.visibility);
        for s in view
            .segments
            .iter()
            .filter(|s| s.length() >= opts.min_segment_px)
        {
            let mut best: Option<(f64, [V3; 2])> = None;
            for e in &predicted {
                let p = Segment {
                    a: e.image[0],
                    b: e.image[1],
                };
                if p.length() < 1.0 {
                    continue;
                }
                let (ta, tb) = (p.along(s.a), p.along(s.b));
                if ta.max(tb) < -threshold || ta.min(tb) > p.length() + threshold {
                    continue;
                }
                let d = p.line_distance(s.a).abs().max(p.line_distance(s.b).abs());
                if d <= threshold && best.as_ref().is_none_or(|b| d < b.0) {
                    best = Some((d, e.line));
                }
            }
            if let Some((_, line)) = best {
                out.push(Residual { point: s.a, line });
                out.push(Residual { point: s.b, line });
            }
        }
    }
    out
}

/// Solves the 6×6 system `a x = b` by Gaussian elimination with partial
/// pivoting; `None` when singular.
fn solve6(mut a: [[f64; 6]; 6], mut b: [f64; 6]) -> Option<[f64; 6]> {
    for col in 0..6 {
        let piv = (col..6).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        let pivot_row = a[col];
        for row in col + 1..6 {
            let f = a[row][col] / pivot_row[col];
            for (v, p) in a[row][col..].iter_mut().zip(&pivot_row[col..]) {
                *v -= f * p;
            }
            b[row] -= f * b[col];
        }
    }
    let mut x = [0.0; 6];
    for row in (0..6).rev() {
        let s: f64 = (row + 1..6).map(|k| a[row][k] * x[k]).sum();
        x[row] = (b[row] - s) / a[row][row];
    }
    Some(x)
}

/// Weighted squared error of the residuals at `camera`.
fn cost(camera: &Camera, res: &[Residual], tau: f64) -> f64 {
    res.iter()
        .map(|r| {
            let e = residual(camera, r).unwrap_or(1e6);
            // the Cauchy loss: its derivative gives the weights above
            tau * tau * (1.0 + (e / tau).powi(2)).ln()
        })
        .sum()
}

/// Levenberg–Marquardt on fixed matches.
fn refine(camera: &Camera, res: &[Residual], tau: f64, steps: usize) -> Camera {
    const H: [f64; 6] = [1e-6, 1e-6, 1e-6, 1e-4, 1e-4, 1e-4];
    let mut cam = camera.clone();
    let mut lambda = 1e-3;
    let mut current = cost(&cam, res, tau);
    for _ in 0..steps {
        let mut jtj = [[0.0; 6]; 6];
        let mut jtr = [0.0; 6];
        for r in res {
            let Some(e) = residual(&cam, r) else { continue };
            let w = 1.0 / (1.0 + (e / tau).powi(2));
            let mut j = [0.0; 6];
            for (k, jk) in j.iter_mut().enumerate() {
                let mut p = [0.0; 6];
                p[k] = H[k];
                let plus = residual(&moved(&cam, &p), r).unwrap_or(e);
                p[k] = -H[k];
                let minus = residual(&moved(&cam, &p), r).unwrap_or(e);
                *jk = (plus - minus) / (2.0 * H[k]);
            }
            for a in 0..6 {
                jtr[a] += w * j[a] * e;
                for b in 0..6 {
                    jtj[a][b] += w * j[a] * j[b];
                }
            }
        }
        let mut improved = false;
        for _ in 0..10 {
            let mut m = jtj;
            for (k, row) in m.iter_mut().enumerate() {
                row[k] += lambda * jtj[k][k].max(1e-12);
            }
            let Some(step) = solve6(m, jtr.map(|v| -v)) else {
                lambda *= 10.0;
                continue;
            };
            let trial = moved(&cam, &step);
            let c = cost(&trial, res, tau);
            if c < current {
                cam = trial;
                current = c;
                lambda = (lambda * 0.3).max(1e-9);
                improved = true;
                break;
            }
            lambda *= 10.0;
        }
        if !improved {
            break;
        }
    }
    cam
}

/// Refines the camera's rotation and translation from a rough start (see
/// the module documentation).
pub fn calibrate(
    initial: &Camera,
    views: &[CalibrationView],
    opts: &CalibrationOptions,
) -> Result<Calibration, CalibrationError> {
    const NEEDED: usize = 8;
    let rounds = opts.rounds.max(1);
    let ratio = (opts.final_match_px / opts.start_match_px).max(1e-6);
    let mut camera = initial.clone();
    for round in 0..rounds {
        let f = if rounds == 1 {
            1.0
        } else {
            round as f64 / (rounds - 1) as f64
        };
        let threshold = opts.start_match_px * ratio.powf(f);
        let res = matches(&camera, views, opts, threshold);
        if res.len() < NEEDED {
            return Err(CalibrationError::TooFewMatches {
                found: res.len(),
                needed: NEEDED,
            });
        }
        camera = refine(
            &camera,
            &res,
            threshold.max(opts.final_match_px),
            opts.steps,
        );
    }
    let res = matches(&camera, views, opts, opts.final_match_px);
    if res.len() < NEEDED {
        return Err(CalibrationError::TooFewMatches {
            found: res.len(),
            needed: NEEDED,
        });
    }
    let sq: f64 = res
        .iter()
        .filter_map(|r| residual(&camera, r))
        .map(|e| e * e)
        .sum();
    Ok(Calibration {
        rms_px: (sq / res.len() as f64).sqrt(),
        residuals: res.len(),
        camera,
    })
}
