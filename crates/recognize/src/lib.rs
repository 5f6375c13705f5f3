//! Recognition by touch: which solid of a model index lies on a tactile pad, in which resting pose, and where
//! (`docs/recognition.md`, "Recognition by touch").
//!
//! The model index (`steinitz-pose`) gives every stable pose of every model with its footprint in the rest
//! frame; the tactile crate (`steinitz-tactile`) analyses a pad image and places a candidate footprint on it. This
//! crate joins them: [`tactile_candidate`] turns a pose into a tactile [`Contact`], [`placed_motion`] turns a
//! placement `(x, y, θ)` of that candidate into the rigid motion of the model onto the pad, and
//! [`recognize_touch`] ranks the (model, pose) pairs that explain an image.
//!
//! Everything here is floats: these are measurements and scores, and no yes/no decision about a solid is taken.

pub mod candidate;
pub mod prefilter;

pub use candidate::{placed_motion, tactile_candidate, weight_n, PadMotion, GRAVITY};
pub use prefilter::Invariants;

use std::f64::consts::TAU;
use steinitz_pose::Index;
use steinitz_tactile::analysis::AnalysisError;
use steinitz_tactile::matching::weight_plausibility;
use steinitz_tactile::{
    analyze, match_footprint, AnalysisOptions, Calibration, Contact, FootprintMatch, MatchOptions,
    Placement, TactileImage,
};

/// The longest short list the prefilter passes to the matcher (classes of congruent poses).
pub const SHORT_LIST: usize = 12;
/// How many nearest candidates are still matched when none passes the prefilter's tolerances.
pub const FALLBACK: usize = 4;
/// The temperature of the confidence's softmax over combined scores: candidates whose combined scores differ by
/// this much differ by a factor e in confidence.
pub const TEMPERATURE: f64 = 0.02;
/// The smallest relative force uncertainty assumed (count quantization and the threshold's cut).
pub const MIN_FORCE_SIGMA: f64 = 0.01;

/// The choices of [`recognize_touch`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RecognizeOptions {
    /// How the image is analysed.
    pub analysis: AnalysisOptions,
    /// How candidates are placed.
    pub matching: MatchOptions,
    /// The longest short list (at most this many candidates are matched after the prefilter).
    pub short_list: usize,
}

impl Default for RecognizeOptions {
    /// The tactile crate's default analysis and matching, a short list of [`SHORT_LIST`].
    fn default() -> RecognizeOptions {
        RecognizeOptions {
            analysis: AnalysisOptions::default(),
            matching: MatchOptions::default(),
            short_list: SHORT_LIST,
        }
    }
}

/// Why nothing could be recognized.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum RecognizeError {
    /// The index holds no pose.
    #[error("the index holds no model with a stable pose")]
    EmptyIndex,
    /// The image could not be analysed (bad sensor, image of the wrong size).
    #[error("the tactile image cannot be analysed: {0}")]
    Analysis(#[from] AnalysisError),
    /// Nothing presses on the pad.
    #[error("the pad is empty: no taxel reads above the noise threshold")]
    EmptyPad,
}

/// Something about the image or the answer that lowers trust in it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Flag {
    /// The image shows several separate loaded regions: several objects, or one touching in several places.
    SeveralComponents,
    /// Some taxels read their largest count, so the pressure there is only a lower bound; confidences are halved.
    Saturated,
    /// No model's weight agrees with the observed force; the nearest were matched anyway.
    WeightMismatch,
    /// No pose's footprint invariants agree with the observed ones; the nearest were matched anyway.
    NoInvariantMatch,
}

/// One answer: a (model, pose) placed on the pad.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Candidate {
    /// The model's position in the index.
    pub model: usize,
    /// The model's name.
    pub name: String,
    /// The pose's position in the model's `poses`.
    pub pose: usize,
    /// The placement of the pose's footprint on the pad, θ reduced modulo `2π / symmetry`.
    pub placement: Placement,
    /// The model's motion onto the pad: `x_pad = rotation · x_model + translation`.
    pub motion: PadMotion,
    /// The combined score: the footprint match's score times the plausibility of the weight, in [0, 1].
    pub score: f64,
    /// The confidence, in [0, 1] (see [`recognize_touch`]).
    pub confidence: f64,
    /// The footprint match behind it.
    pub found: FootprintMatch,
    /// The (model, pose) pairs that feel the same as this one (the same weight and a congruent pressing
    /// footprint, told by the prefilter's invariants and [`prefilter::chirality`]) and so were not matched
    /// apart: touch cannot tell them from this one.
    pub congruent: Vec<(usize, usize)>,
}

/// A short-listed pose standing for its class of congruent ones.
struct Kept {
    /// The pose.
    entry: Scored,
    /// Its [`prefilter::chirality`].
    chirality: [f64; 2],
    /// The congruent (model, pose) pairs it stands for.
    twins: Vec<(usize, usize)>,
}

/// The prefilter (see [`recognize_touch`]): the short list, and the flag when nothing passed.
fn short_list(
    index: &Index,
    pairs: &[(usize, usize)],
    observed: &Invariants,
    force: f64,
    sigma: f64,
    pitch: f64,
    options: &RecognizeOptions,
) -> (Vec<Kept>, Option<Flag>) {
    let foundation = options.matching.foundation;
    let mut scored: Vec<Scored> = pairs
        .iter()
        .map(|&(m, p)| {
            let model = &index.models[m];
            let pose = &model.poses[p];
            let contact = tactile_candidate(model, pose);
            let weight = (contact.weight_n / force).ln().abs() / (4.0 * sigma + 0.02);
            let invariants = prefilter::of_contact(&contact, &foundation);
            let distance =
                prefilter::distance(observed, &invariants, pose.footprint.contact, pitch);
            Scored {
                weight,
                distance,
                pair: (m, p),
                contact,
                invariants,
            }
        })
        .collect();
    let weighed = scored.iter().filter(|c| c.weight <= 1.0).count();
    let passing = scored
        .iter()
        .filter(|c| c.weight <= 1.0 && c.distance <= 1.0)
        .count();
    scored.sort_by(|a, b| {
        (a.weight + a.distance)
            .total_cmp(&(b.weight + b.distance))
            .then(a.pair.cmp(&b.pair))
    });
    let mut flag = None;
    let mut kept: Vec<Kept> = Vec::new();
    if passing > 0 {
        for c in scored
            .into_iter()
            .filter(|c| c.weight <= 1.0 && c.distance <= 1.0)
        {
            if kept.len() >= options.short_list.max(1) {
                break;
            }
            let chi = prefilter::chirality(&c.contact, &foundation);
            if let Some(k) = kept
                .iter_mut()
                .find(|k| congruent(&k.entry, k.chirality, &c, chi))
            {
                k.twins.push(c.pair);
            } else {
                kept.push(Kept {
                    entry: c,
                    chirality: chi,
                    twins: Vec::new(),
                });
            }
        }
    } else {
        flag = Some(if weighed == 0 {
            Flag::WeightMismatch
        } else {
            Flag::NoInvariantMatch
        });
        kept.extend(scored.into_iter().take(FALLBACK).map(|c| Kept {
            entry: c,
            chirality: [0.0; 2],
            twins: Vec::new(),
        }));
    }
    (kept, flag)
}

/// A (model, pose) as the prefilter sees it.
struct Scored {
    /// `|ln(weight / force)|` in units of its tolerance.
    weight: f64,
    /// [`prefilter::distance`] of its invariants from the observed ones.
    distance: f64,
    /// (model, pose).
    pair: (usize, usize),
    /// Its tactile candidate.
    contact: Contact,
    /// Its invariants.
    invariants: Invariants,
}

/// The same weight, invariants and chirality to rounding: congruent pressing footprints for touch.
fn congruent(a: &Scored, chi_a: [f64; 2], b: &Scored, chi_b: [f64; 2]) -> bool {
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-7 * x.abs().max(y.abs()) + 1e-9;
    let (i, j) = (&a.invariants, &b.invariants);
    close(a.contact.weight_n, b.contact.weight_n)
        && close(i.area_mm2, j.area_mm2)
        && close(i.gyration_mm2, j.gyration_mm2)
        && (i.anisotropy - j.anisotropy).abs() <= 1e-6
        && close(i.offset_mm, j.offset_mm)
        && (chi_a[0] - chi_b[0]).abs() <= 1e-6
        && (chi_a[1] - chi_b[1]).abs() <= 1e-6
}

/// The ranked answers and what was considered.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Recognition {
    /// The matched candidates, best first.
    pub candidates: Vec<Candidate>,
    /// What lowers trust in them.
    pub flags: Vec<Flag>,
    /// How many (model, pose) pairs the index holds.
    pub poses: usize,
    /// How many reached the matcher.
    pub short_listed: usize,
    /// The observed invariants.
    pub observed: Invariants,
    /// The observed force, N.
    pub force_n: f64,
}

/// Recognizes what lies on the pad in `image` (with the pad's `calibration` when known), among the poses of
/// `index`, best first.
///
/// 1. **Analysis** of the image ([`steinitz_tactile::analyze`]); an empty pad is [`RecognizeError::EmptyPad`].
/// 2. **Prefilter** over every (model, pose): the weight must agree with the observed force,
///    `|ln(weight / force)| ≤ 4σ + 0.02` with σ the fused force's relative standard deviation (at least
///    [`MIN_FORCE_SIGMA`]); then the contact area, the mean squared distance from the centre of pressure and the
///    anisotropy of the second moments and the centroid's offset, over the part of the footprint that presses,
///    must agree within [`prefilter::distance`]'s tolerances. Those passing are sorted by the sum of the two
///    distances; poses congruent to an earlier one (same weight, invariants and [`prefilter::chirality`]) join
///    its [`Candidate::congruent`] instead of being matched again, and at most `short_list` classes are kept.
///    On noise-free input the force is the weight to within the count quantization, and the invariants'
///    tolerances are wider than the pad's discretization errors, so the right pose passes; it could only be cut
///    by the length limit when more than `short_list` classes of poses have nearly the same weight and
///    invariants. When nothing passes (noise, a model not in the index), the [`FALLBACK`] nearest are matched
///    and flagged.
/// 3. **Matching** of each short-listed footprint ([`steinitz_tactile::match_footprint`]); the combined score is
///    the match's score times `weight_plausibility(weight / force, σ)`.
/// 4. **Confidence**: `score · softmax(score / T)` over the matched candidates, `T =` [`TEMPERATURE`], so a
///    unique good match gets nearly its score and two equally good look-alikes share it; halved when taxels
///    saturate.
///
/// A pose with symmetry order n has n equivalent placements; θ is reported in `[0, 2π/n)`.
///
/// # Errors
/// [`RecognizeError`] for an empty index, an image that cannot be analysed, or an empty pad.
pub fn recognize_touch(
    index: &Index,
    image: &TactileImage,
    calibration: Option<&Calibration>,
    options: &RecognizeOptions,
) -> Result<Recognition, RecognizeError> {
    let pairs: Vec<(usize, usize)> = index
        .models
        .iter()
        .enumerate()
        .flat_map(|(m, model)| (0..model.poses.len()).map(move |p| (m, p)))
        .collect();
    if pairs.is_empty() {
        return Err(RecognizeError::EmptyIndex);
    }
    let analysis = analyze(image, calibration, &options.analysis)?;
    let fused = match analysis.fused {
        Some(f) if !analysis.empty && analysis.objects > 0 && f.force_n > 0.0 => f,
        _ => return Err(RecognizeError::EmptyPad),
    };
    let mut flags = Vec::new();
    if analysis.several_objects {
        flags.push(Flag::SeveralComponents);
    }
    if !analysis.saturated.is_empty() {
        flags.push(Flag::Saturated);
    }
    let force = fused.force_n;
    let sigma = (fused.force_sd_n / force).max(MIN_FORCE_SIGMA);
    let observed = prefilter::of_analysis(&analysis, fused.cop_mm);
    let (kept, flag) = short_list(
        index,
        &pairs,
        &observed,
        force,
        sigma,
        image.sensor.pitch_mm,
        options,
    );
    flags.extend(flag);
    let keep = kept.len();
    let mut candidates = Vec::new();
    for Kept {
        entry: c, twins, ..
    } in kept
    {
        let (m, p) = c.pair;
        let Ok(found) = match_footprint(&analysis, &c.contact, &options.matching) else {
            continue;
        };
        let model = &index.models[m];
        let pose = &model.poses[p];
        let period = TAU / f64::from(pose.symmetry.max(1));
        let placement = Placement {
            theta_rad: found.placement.theta_rad.rem_euclid(period),
            ..found.placement
        };
        let score = (found.score * weight_plausibility(found.weight_ratio, sigma)).clamp(0.0, 1.0);
        candidates.push(Candidate {
            model: m,
            name: model.name.clone(),
            pose: p,
            placement,
            motion: placed_motion(pose, placement),
            score,
            confidence: 0.0,
            found,
            congruent: twins,
        });
    }
    candidates.sort_by(|a, b| {
        b.score
            .total_cmp(&a.score)
            .then((a.model, a.pose).cmp(&(b.model, b.pose)))
    });
    let best = candidates.first().map_or(0.0, |c| c.score);
    let total: f64 = candidates
        .iter()
        .map(|c| ((c.score - best) / TEMPERATURE).exp())
        .sum();
    let damp = if flags.contains(&Flag::Saturated) {
        0.5
    } else {
        1.0
    };
    for c in &mut candidates {
        c.confidence = damp * c.score * ((c.score - best) / TEMPERATURE).exp() / total;
    }
    Ok(Recognition {
        candidates,
        flags,
        poses: pairs.len(),
        short_listed: keep,
        observed,
        force_n: force,
    })
}
