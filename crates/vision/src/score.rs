//! How well a candidate (solid, pose) explains the segments the camera saw.
//!
//! The candidate's visible edges are predicted ([`crate::visible`]). A
//! predicted edge and an observed segment match when their interpretation
//! planes are nearly one plane — their spherical duals about the camera
//! centre are within `atan(δ/f) + 2δ/L` of each other (`acos |n₁·n₂|`), with
//! `δ` = [`ScoreOptions::pixel_tolerance`], `f` the focal length and `L` the
//! observed segment's length: moving a segment's ends by `δ` pixels shifts
//! its plane by about `δ/f` and turns it, about the ray through the
//! segment's middle, by up to about `2δ/L` — both ends of the observed
//! segment lie within `δ` pixels of the predicted line, and the two overlap
//! along the line. Each predicted
//! edge is explained along the union of its overlaps with the segments that
//! match it, and each observed segment along the union of its overlaps with
//! the edges it matches. With `P` the predicted visible length, `E` its
//! explained part, `O` the observed length near the candidate (segments with
//! their midpoint within [`ScoreOptions::margin_px`] of the box around the
//! predicted edges) and `F` its explained part, the score is
//! `(E / P) · (F / O)`: the fraction of the prediction that was seen,
//! penalised by what was seen there and not predicted. It lies in `[0, 1]`.

use crate::camera::Camera;
use crate::dual::InterpretationPlane;
use crate::lines::Segment;
use crate::motion::Placed;
use crate::visible::{visible_edges, VisibilityOptions, VisibleEdge};

/// Settings of the scoring.
#[derive(Debug, Clone, PartialEq)]
pub struct ScoreOptions {
    /// How far (pixels) an observed line may be from a predicted one and
    /// still match.
    pub pixel_tolerance: f64,
    /// Predicted visible parts shorter than this (pixels) are left out.
    pub min_edge_px: f64,
    /// Observed segments with their midpoint this far (pixels) outside the
    /// box around the predicted edges do not count against the candidate.
    pub margin_px: f64,
    /// How the visible edges are found.
    pub visibility: VisibilityOptions,
}

impl Default for ScoreOptions {
    fn default() -> Self {
        ScoreOptions {
            pixel_tolerance: 2.0,
            min_edge_px: 5.0,
            margin_px: 15.0,
            visibility: VisibilityOptions::default(),
        }
    }
}

/// One predicted edge matched to one observed segment.
#[derive(Debug, Clone, PartialEq)]
pub struct EdgeMatch {
    /// Index into [`Score::predicted`].
    pub predicted: usize,
    /// Index into the observed segments.
    pub observed: usize,
    /// The angle between their interpretation planes, radians.
    pub dual_angle: f64,
    /// Their overlap along the predicted edge, pixels.
    pub overlap_px: f64,
}

/// The score of a candidate and how it came about.
#[derive(Debug, Clone, PartialEq)]
pub struct Score {
    /// `recall · precision`, in `[0, 1]`.
    pub score: f64,
    /// Explained part of the predicted visible length.
    pub recall: f64,
    /// Explained part of the observed length near the candidate.
    pub precision: f64,
    /// The predicted visible edges.
    pub predicted: Vec<VisibleEdge>,
    /// Every match.
    pub matches: Vec<EdgeMatch>,
    /// Total predicted visible length, pixels.
    pub predicted_px: f64,
    /// Total observed length near the candidate, pixels.
    pub observed_px: f64,
}

/// The length of the union of intervals clamped to `[0, len]`.
fn union_length(mut iv: Vec<(f64, f64)>, len: f64) -> f64 {
    iv.iter_mut().for_each(|(a, b)| {
        *a = a.clamp(0.0, len);
        *b = b.clamp(0.0, len);
    });
    iv.sort_by(|x, y| x.0.total_cmp(&y.0));
    let mut total = 0.0;
    let mut cur: Option<(f64, f64)> = None;
    for (a, b) in iv {
        match cur {
            Some((ca, cb)) if a <= cb => cur = Some((ca, cb.max(b))),
            Some((ca, cb)) => {
                total += cb - ca;
                cur = Some((a, b));
            }
            None => cur = Some((a, b)),
        }
    }
    if let Some((a, b)) = cur {
        total += b - a;
    }
    total
}

fn interval(line: &Segment, other: &Segment) -> (f64, f64) {
    let (ta, tb) = (line.along(other.a), line.along(other.b));
    (ta.min(tb), ta.max(tb))
}

/// Scores the placed candidate against the observed segments of the
/// camera's image (see the module documentation).
pub fn score(camera: &Camera, observed: &[Segment], placed: &Placed, opts: &ScoreOptions) -> Score {
    let predicted: Vec<VisibleEdge> = visible_edges(camera, placed, &opts.visibility)
        .into_iter()
        .filter(|e| e.image_length() >= opts.min_edge_px)
        .collect();
    score_predicted(camera, observed, predicted, opts)
}

/// Scores already predicted visible edges against the observed segments.
pub fn score_predicted(
    camera: &Camera,
    observed: &[Segment],
    predicted: Vec<VisibleEdge>,
    opts: &ScoreOptions,
) -> Score {
    let shift = (opts.pixel_tolerance / camera.focal()).atan();
    let pred_segs: Vec<Segment> = predicted
        .iter()
        .map(|e| Segment {
            a: e.image[0],
            b: e.image[1],
        })
        .collect();
    let pred_planes: Vec<Option<InterpretationPlane>> = predicted
        .iter()
        .map(|e| InterpretationPlane::of_space_segment(camera, e.pad[0], e.pad[1]))
        .collect();
    let obs_planes: Vec<Option<InterpretationPlane>> = observed
        .iter()
        .map(|s| InterpretationPlane::of_segment(camera, s))
        .collect();

    let (mut lo, mut hi) = ([f64::MAX; 2], [f64::MIN; 2]);
    for s in &pred_segs {
        for p in [s.a, s.b] {
            for k in 0..2 {
                lo[k] = lo[k].min(p[k] - opts.margin_px);
                hi[k] = hi[k].max(p[k] + opts.margin_px);
            }
        }
    }
    let near = |s: &Segment| {
        let m = [0.5 * (s.a[0] + s.b[0]), 0.5 * (s.a[1] + s.b[1])];
        (0..2).all(|k| m[k] >= lo[k] && m[k] <= hi[k])
    };

    let mut matches = Vec::new();
    let mut pred_iv: Vec<Vec<(f64, f64)>> = vec![Vec::new(); predicted.len()];
    let mut obs_iv: Vec<Vec<(f64, f64)>> = vec![Vec::new(); observed.len()];
    for (i, (ps, pp)) in pred_segs.iter().zip(&pred_planes).enumerate() {
        let Some(pp) = pp else { continue };
        for (j, (os, op)) in observed.iter().zip(&obs_planes).enumerate() {
            let Some(op) = op else { continue };
            let angle = pp.angle_to(op);
            if angle > shift + 2.0 * opts.pixel_tolerance / os.length().max(1.0) {
                continue;
            }
            let off = opts.pixel_tolerance;
            if ps.line_distance(os.a).abs() > off || ps.line_distance(os.b).abs() > off {
                continue;
            }
            let (a, b) = interval(ps, os);
            let overlap = b.min(ps.length()) - a.max(0.0);
            if overlap <= 0.0 {
                continue;
            }
            pred_iv[i].push((a, b));
            obs_iv[j].push(interval(os, ps));
            matches.push(EdgeMatch {
                predicted: i,
                observed: j,
                dual_angle: angle,
                overlap_px: overlap,
            });
        }
    }
    let predicted_px: f64 = pred_segs.iter().map(Segment::length).sum();
    let explained_pred: f64 = pred_segs
        .iter()
        .zip(pred_iv)
        .map(|(s, iv)| union_length(iv, s.length()))
        .sum();
    let (mut observed_px, mut explained_obs) = (0.0, 0.0);
    for (s, iv) in observed.iter().zip(obs_iv) {
        if near(s) {
            observed_px += s.length();
            explained_obs += union_length(iv, s.length());
        }
    }
    let recall = if predicted_px > 0.0 {
        explained_pred / predicted_px
    } else {
        0.0
    };
    let precision = if observed_px > 0.0 {
        explained_obs / observed_px
    } else {
        0.0
    };
    Score {
        score: (recall * precision).clamp(0.0, 1.0),
        recall,
        precision,
        predicted,
        matches,
        predicted_px,
        observed_px,
    }
}

#[cfg(test)]
mod tests {
    use super::union_length;

    #[test]
    fn unions_count_overlaps_once() {
        assert_eq!(
            union_length(vec![(0.0, 2.0), (1.0, 3.0), (5.0, 6.0)], 10.0),
            4.0
        );
        assert_eq!(union_length(vec![(-5.0, 2.0), (8.0, 20.0)], 10.0), 4.0);
        assert_eq!(union_length(vec![], 10.0), 0.0);
    }
}
