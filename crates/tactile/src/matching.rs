//! Placing a candidate footprint on the pad so that it explains an observed image.
//!
//! A candidate is a [`Contact`] in its rest frame: the contact plane is z = 0 and its centre of pressure (the
//! projected centre of mass, normally the origin) is given; `weight_n` is the candidate's weight. A placement
//! `(x, y, θ)` moves a rest point q to `R(θ)·q + (x, y)` on the pad. The score of a placement compares the
//! candidate's predicted image there (the simulator's noise-free area-weighted pressure, blurred as the pad blurs)
//! with the observed pressure around the object, the predicted image scaled by the best factor: the residual is
//! `‖o − s·p‖ / ‖o‖` at the best `s ≥ 0`, the sine of the angle between the two images, so the shape is judged
//! apart from the weight; the weight is checked separately ([`FootprintMatch::weight_ratio`]).
//!
//! The search: the centre of pressure fixes the translation for each angle (the predicted centre of pressure is
//! the placed rest centre of pressure); angles are tried on a grid and wherever a boundary edge of the candidate
//! lines up with an edge of the observed outline polygon; the best few, at least 5° apart, are refined over
//! `(x, y, θ)` by Nelder–Mead on the residual. A footprint with symmetries has several equally good placements;
//! the best one found is returned.

use crate::analysis::Analysis;
use crate::contact::{Contact, ContactError, Foundation, PressureLaw};
use crate::image::PressureMap;
use crate::sensor::Sensor;
use crate::simulate::{blur, integrate_law};
use std::f64::consts::{PI, TAU};

/// Where a footprint lies on the pad: rest point q goes to `R(θ)·q + (x, y)`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Placement {
    /// x translation, mm.
    pub x_mm: f64,
    /// y translation, mm.
    pub y_mm: f64,
    /// Rotation, radians counter-clockwise, in [0, 2π).
    pub theta_rad: f64,
}

/// Choices of the search.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MatchOptions {
    /// How edges and vertices press (as in the simulation).
    pub foundation: Foundation,
    /// The pad's blur, σ in taxels, applied to the predicted images.
    pub blur_taxels: f64,
    /// The angle grid of the coarse search, degrees.
    pub angle_step_deg: f64,
    /// How many coarse angles are refined.
    pub starts: usize,
}

impl Default for MatchOptions {
    /// Default foundation, no blur, a 5° grid, four refinements.
    fn default() -> MatchOptions {
        MatchOptions {
            foundation: Foundation::default(),
            blur_taxels: 0.0,
            angle_step_deg: 5.0,
            starts: 4,
        }
    }
}

/// The best placement of a candidate and how well it explains the image.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct FootprintMatch {
    /// The placement.
    pub placement: Placement,
    /// `‖o − s·p‖ / ‖o‖` at the best scale (0: a perfect match, 1: nothing in common).
    pub residual: f64,
    /// `1 − residual`: high for a good match.
    pub score: f64,
    /// The force the best scale gives the prediction, N.
    pub fitted_force_n: f64,
    /// The observed force (fused with the force plate when there is one), N.
    pub observed_force_n: f64,
    /// The candidate's weight over the observed force (1 for the right weight).
    pub weight_ratio: f64,
    /// How many placements were evaluated.
    pub evaluations: usize,
}

/// Why no placement could be scored.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MatchError {
    /// The image shows no object.
    #[error("the image shows no object to match")]
    EmptyObservation,
    /// The candidate has no pressure law.
    #[error("bad candidate footprint: {0}")]
    Candidate(#[from] ContactError),
}

/// The noise-free predicted pressure of `candidate` at `placement` pressing with `weight_n`, blurred by
/// `blur_taxels`.
pub fn predict(
    sensor: &Sensor,
    candidate: &Contact,
    placement: Placement,
    weight_n: f64,
    foundation: &Foundation,
    blur_taxels: f64,
) -> Result<PressureMap, ContactError> {
    let placed = candidate
        .placed(placement.x_mm, placement.y_mm, placement.theta_rad)
        .with_weight(weight_n);
    let law = PressureLaw::solve(&placed, foundation)?;
    Ok(blur(
        &integrate_law(sensor, &placed, foundation, law).pressure(),
        blur_taxels,
    ))
}

/// The observation the candidate is scored against.
struct Target<'a> {
    sensor: Sensor,
    observed: Vec<f64>,
    norm2: f64,
    candidate: &'a Contact,
    options: &'a MatchOptions,
    evaluations: usize,
}

impl Target<'_> {
    /// The residual and best scale at a placement (residual 1 where the candidate cannot be placed).
    fn score(&mut self, p: Placement) -> (f64, f64) {
        self.evaluations += 1;
        let Ok(pred) = predict(
            &self.sensor,
            self.candidate,
            p,
            1.0,
            &self.options.foundation,
            self.options.blur_taxels,
        ) else {
            return (1.0, 0.0);
        };
        let (mut op, mut pp) = (0.0, 0.0);
        for (o, q) in self.observed.iter().zip(&pred.kpa) {
            op += o * q;
            pp += q * q;
        }
        if pp <= 0.0 || op <= 0.0 {
            return (1.0, 0.0);
        }
        let cos2 = (op * op / (pp * self.norm2)).min(1.0);
        ((1.0 - cos2).sqrt(), op / pp)
    }
}

/// Finds the placement of `candidate` that best explains the objects of `analysis` — every component carrying at
/// least 2 % of the largest one's force, since one object may touch in separate places — with the fused force and
/// centre of pressure (see the module docs).
pub fn match_footprint(
    analysis: &Analysis,
    candidate: &Contact,
    options: &MatchOptions,
) -> Result<FootprintMatch, MatchError> {
    if analysis.objects == 0 {
        return Err(MatchError::EmptyObservation);
    }
    let objects = &analysis.components[..analysis.objects];
    // the candidate must have a law in its rest frame
    PressureLaw::solve(candidate, &options.foundation)?;
    let s = analysis.pressure.sensor;
    // the objects' pressure: their components and two rings of taxels around them (blur tails)
    let mut keep = vec![false; s.len()];
    for &i in objects.iter().flat_map(|c| &c.taxels) {
        let (r, c) = ((i / s.cols) as isize, (i % s.cols) as isize);
        for dr in -2..=2 {
            for dc in -2..=2 {
                let (rr, cc) = (r + dr, c + dc);
                if rr >= 0 && cc >= 0 && (rr as usize) < s.rows && (cc as usize) < s.cols {
                    keep[rr as usize * s.cols + cc as usize] = true;
                }
            }
        }
    }
    let observed: Vec<f64> = (0..s.len())
        .map(|i| {
            if keep[i] {
                analysis.pressure.kpa[i].max(0.0)
            } else {
                0.0
            }
        })
        .collect();
    let norm2: f64 = observed.iter().map(|o| o * o).sum();
    let Some(estimate) = analysis.fused.filter(|_| norm2 > 0.0) else {
        return Err(MatchError::EmptyObservation);
    };
    let (cop, force) = (estimate.cop_mm, estimate.force_n);
    let mut target = Target {
        sensor: s,
        observed,
        norm2,
        candidate,
        options,
        evaluations: 0,
    };
    let rest = candidate.centre_of_pressure;
    let at_angle = |theta: f64| {
        let (sn, cs) = theta.sin_cos();
        Placement {
            x_mm: cop[0] - (cs * rest[0] - sn * rest[1]),
            y_mm: cop[1] - (sn * rest[0] + cs * rest[1]),
            theta_rad: theta.rem_euclid(TAU),
        }
    };
    let mut coarse: Vec<(f64, Placement)> =
        coarse_angles(analysis, candidate, options.angle_step_deg)
            .into_iter()
            .map(|theta| {
                let p = at_angle(theta);
                (target.score(p).0, p)
            })
            .collect();
    coarse.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut starts: Vec<Placement> = Vec::new();
    for &(_, p) in &coarse {
        if starts.len() >= options.starts.max(1) {
            break;
        }
        if starts
            .iter()
            .all(|q| angle_gap(q.theta_rad, p.theta_rad) >= 5f64.to_radians())
        {
            starts.push(p);
        }
    }
    let radius = footprint_radius(candidate).max(s.pitch_mm);
    let mut best: Option<(f64, Placement)> = None;
    for start in starts {
        let (res, p) = refine(&mut target, start, radius, s.pitch_mm);
        if best.is_none_or(|(b, _)| res < b) {
            best = Some((res, p));
        }
    }
    let (_, placement) = best.expect("at least one start");
    let (residual, scale) = target.score(placement);
    Ok(FootprintMatch {
        placement: Placement {
            theta_rad: placement.theta_rad.rem_euclid(TAU),
            ..placement
        },
        residual,
        score: 1.0 - residual,
        fitted_force_n: scale,
        observed_force_n: force,
        weight_ratio: candidate.weight_n / force,
        evaluations: target.evaluations,
    })
}

/// The angles of the coarse search: a grid, and every angle that lines a candidate edge up with an edge of the
/// observed outline (both ways round), without near duplicates.
fn coarse_angles(analysis: &Analysis, candidate: &Contact, step_deg: f64) -> Vec<f64> {
    let step = step_deg.clamp(0.5, 90.0).to_radians();
    let mut angles: Vec<f64> = (0..(TAU / step).ceil() as usize)
        .map(|k| k as f64 * step)
        .collect();
    let observed: Vec<f64> = analysis.components[..analysis.objects]
        .iter()
        .flat_map(|c| &c.polygons)
        .flatten()
        .flat_map(|lp| {
            (0..lp.len()).map(move |i| {
                let (p, q) = (lp[i], lp[(i + 1) % lp.len()]);
                (q[1] - p[1]).atan2(q[0] - p[0])
            })
        })
        .collect();
    for o in &observed {
        for c in candidate.edge_directions() {
            angles.push((o - c).rem_euclid(TAU));
            angles.push((o - c + PI).rem_euclid(TAU));
        }
    }
    angles.sort_by(f64::total_cmp);
    angles.dedup_by(|a, b| (*a - *b).abs() < 0.25f64.to_radians());
    angles
}

/// The distance between two angles, radians in [0, π].
fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(TAU);
    d.min(TAU - d)
}

/// The largest distance of a contact point from the rest centre of pressure, mm.
fn footprint_radius(c: &Contact) -> f64 {
    let o = c.centre_of_pressure;
    c.polygons
        .iter()
        .flatten()
        .flatten()
        .chain(c.segments.iter().flatten())
        .chain(&c.points)
        .map(|p| (p[0] - o[0]).hypot(p[1] - o[1]))
        .fold(0.0, f64::max)
}

/// Nelder–Mead over (x, y, radius·θ), so that all three move the footprint by millimetres.
fn refine(target: &mut Target, start: Placement, radius: f64, pitch: f64) -> (f64, Placement) {
    let to = |v: [f64; 3]| Placement {
        x_mm: v[0],
        y_mm: v[1],
        theta_rad: v[2] / radius,
    };
    let h = 0.5 * pitch;
    let v0 = [start.x_mm, start.y_mm, start.theta_rad * radius];
    let mut simplex: Vec<([f64; 3], f64)> = Vec::with_capacity(4);
    for k in 0..4 {
        let mut v = v0;
        if k > 0 {
            v[k - 1] += h;
        }
        let f = target.score(to(v)).0;
        simplex.push((v, f));
    }
    let lerp = |a: [f64; 3], b: [f64; 3], t: f64| {
        [
            a[0] + t * (b[0] - a[0]),
            a[1] + t * (b[1] - a[1]),
            a[2] + t * (b[2] - a[2]),
        ]
    };
    for _ in 0..400 {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let size = simplex[1..]
            .iter()
            .map(|(v, _)| {
                (0..3)
                    .map(|i| (v[i] - simplex[0].0[i]).abs())
                    .fold(0.0, f64::max)
            })
            .fold(0.0, f64::max);
        if size < 1e-4 {
            break;
        }
        let mut centroid = [0.0; 3];
        for (v, _) in &simplex[..3] {
            for i in 0..3 {
                centroid[i] += v[i] / 3.0;
            }
        }
        let worst = simplex[3];
        let reflected = lerp(centroid, worst.0, -1.0);
        let fr = target.score(to(reflected)).0;
        if fr < simplex[0].1 {
            let expanded = lerp(centroid, worst.0, -2.0);
            let fe = target.score(to(expanded)).0;
            simplex[3] = if fe < fr {
                (expanded, fe)
            } else {
                (reflected, fr)
            };
        } else if fr < simplex[2].1 {
            simplex[3] = (reflected, fr);
        } else {
            let contracted = if fr < worst.1 {
                lerp(centroid, reflected, 0.5)
            } else {
                lerp(centroid, worst.0, 0.5)
            };
            let fc = target.score(to(contracted)).0;
            if fc < worst.1.min(fr) {
                simplex[3] = (contracted, fc);
            } else {
                let best = simplex[0].0;
                for entry in simplex.iter_mut().skip(1) {
                    let v = lerp(best, entry.0, 0.5);
                    *entry = (v, target.score(to(v)).0);
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    (simplex[0].1, to(simplex[0].0))
}

/// How plausible a weight ratio (candidate weight over observed force) is when the observed force has relative
/// standard deviation `sigma_rel`: `exp(−ln²(ratio) / (2·σ²))`, 1 for the right weight.
pub fn weight_plausibility(ratio: f64, sigma_rel: f64) -> f64 {
    if !(ratio.is_finite() && ratio > 0.0) {
        return 0.0;
    }
    let l = ratio.ln() / sigma_rel.max(1e-6);
    (-0.5 * l * l).exp()
}

/// One candidate's place in a ranking.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Ranked {
    /// The candidate's index in the list given.
    pub candidate: usize,
    /// Its best placement.
    pub found: FootprintMatch,
    /// `score × weight_plausibility(weight_ratio, σ)`.
    pub combined: f64,
}

/// Matches every candidate and ranks them by `combined` (best first; ties keep the given order). Candidates that
/// cannot be matched (no pressure law) are left out; an image without objects is
/// [`MatchError::EmptyObservation`]. `weight_sigma_rel` is the relative uncertainty of the observed force (for
/// example the fused estimate's `force_sd_n / force_n`, or more to allow for unknown weights).
pub fn rank_candidates(
    analysis: &Analysis,
    candidates: &[Contact],
    options: &MatchOptions,
    weight_sigma_rel: f64,
) -> Result<Vec<Ranked>, MatchError> {
    let mut ranked = Vec::new();
    for (candidate, c) in candidates.iter().enumerate() {
        match match_footprint(analysis, c, options) {
            Ok(found) => ranked.push(Ranked {
                candidate,
                found,
                combined: found.score * weight_plausibility(found.weight_ratio, weight_sigma_rel),
            }),
            Err(MatchError::EmptyObservation) => return Err(MatchError::EmptyObservation),
            Err(MatchError::Candidate(_)) => {}
        }
    }
    ranked.sort_by(|a, b| b.combined.total_cmp(&a.combined));
    Ok(ranked)
}
