//! Every pose of the shared convex and OpenSCAD solids, simulated noise-free on the 64 × 64 pad at a few
//! placements, is recognized: the right model first (or a congruent look-alike), the pose within 0.5 mm and 0.5°
//! modulo its symmetry. A plain `cargo test` takes a representative subset (every fourth convex solid, every
//! OpenSCAD solid, up to three poses each, two placements); `STEINITZ_RECOGNIZE_ALL=1` takes every pose of every
//! solid at three placements (about 9 000 queries, half an hour on 2 cores, so not part of the CI run). The library always holds every solid. Answers that touch cannot tell from the truth are
//! counted apart: another model or another pose with the same weight and the same placed footprint, and a
//! placement the pad does not resolve from the true one (the same noise-free image).

mod common;

use steinitz_pose::{Index, Model};
use steinitz_recognize::{
    placed_motion, recognize_touch, tactile_candidate, weight_n, PadMotion, RecognizeOptions,
};
use steinitz_tactile::matching::predict;
use steinitz_tactile::{Foundation, Placement, Sensor};
use steinitz_testkit::{data_files, require_data};

/// The corners of a pose's footprint placed on the pad.
fn placed_footprint(model: &Model, pose: usize, at: Placement) -> Vec<[f64; 2]> {
    let c = tactile_candidate(model, &model.poses[pose]).placed(at.x_mm, at.y_mm, at.theta_rad);
    let mut pts: Vec<[f64; 2]> = c.polygons.iter().flatten().flatten().copied().collect();
    pts.extend(c.segments.iter().flatten());
    pts.extend(&c.points);
    pts
}

/// The largest distance from a point of `p` to the nearest of `q`, both ways.
fn hausdorff<const N: usize>(p: &[[f64; N]], q: &[[f64; N]]) -> f64 {
    let d = |x: &[f64; N], y: &[f64; N]| (0..N).map(|i| (x[i] - y[i]).powi(2)).sum::<f64>().sqrt();
    let one_way = |p: &[[f64; N]], q: &[[f64; N]]| {
        p.iter()
            .map(|x| q.iter().map(|y| d(x, y)).fold(f64::INFINITY, f64::min))
            .fold(0.0, f64::max)
    };
    one_way(p, q).max(one_way(q, p))
}

/// Two placed poses feel the same: the same weight and the same placed footprint (corners within 0.5 mm both
/// ways), so no tactile image can tell them apart — another model, or another pose of the same model whose
/// footprint has more symmetry than the solid.
fn feels_the_same(
    a: &Model,
    pa: usize,
    at_a: Placement,
    b: &Model,
    pb: usize,
    at_b: Placement,
) -> bool {
    let (wa, wb) = (weight_n(a), weight_n(b));
    (wa - wb).abs() <= 1e-6 * wa.max(wb)
        && hausdorff(
            &placed_footprint(a, pa, at_a),
            &placed_footprint(b, pb, at_b),
        ) <= 0.5
}

/// The two placed poses give the same noise-free image on the large pad to 0.1 % (relative root mean square):
/// the pad does not resolve the difference (a 1 mm edge strip that stays inside one row of 2 mm taxels).
fn same_image(
    a: &Model,
    pa: usize,
    at_a: Placement,
    b: &Model,
    pb: usize,
    at_b: Placement,
) -> bool {
    let f = Foundation::default();
    let image = |m: &Model, p: usize, at: Placement| {
        let c = tactile_candidate(m, &m.poses[p]);
        predict(&Sensor::LARGE_FIELD, &c, at, c.weight_n, &f, 0.0).map(|map| map.kpa)
    };
    let (Ok(x), Ok(y)) = (image(a, pa, at_a), image(b, pb, at_b)) else {
        return false;
    };
    let diff: f64 = x.iter().zip(&y).map(|(u, v)| (u - v).powi(2)).sum();
    let norm: f64 = x.iter().map(|u| u * u).sum();
    diff <= 1e-6 * norm
}

/// The turn about the vertical between two placements of a solid, modulo its symmetries: the largest angle, seen
/// from the placed centroid, between a vertex placed by `a` and the nearest vertex placed by `b`, over the
/// vertices at least a quarter of the largest such distance from the vertical through the centroid.
fn turn_deg(verts: &[[f64; 3]], centroid: [f64; 3], a: &PadMotion, b: &PadMotion) -> f64 {
    let c = a.apply(centroid);
    let pa: Vec<[f64; 3]> = verts.iter().map(|&v| a.apply(v)).collect();
    let pb: Vec<[f64; 3]> = verts.iter().map(|&v| b.apply(v)).collect();
    let radius = |p: &[f64; 3]| (p[0] - c[0]).hypot(p[1] - c[1]);
    let far = pa.iter().map(radius).fold(0.0, f64::max) / 4.0;
    let mut worst: f64 = 0.0;
    for x in pa.iter().filter(|x| radius(x) >= far) {
        let y = pb
            .iter()
            .min_by(|p, q| hausdorff(&[**p], &[*x]).total_cmp(&hausdorff(&[**q], &[*x])))
            .unwrap();
        let (u, v) = ([x[0] - c[0], x[1] - c[1]], [y[0] - c[0], y[1] - c[1]]);
        let angle = (u[0] * v[1] - u[1] * v[0]).atan2(u[0] * v[0] + u[1] * v[1]);
        worst = worst.max(angle.abs().to_degrees());
    }
    worst
}

/// How an answer relates to the truth.
enum Verdict {
    /// The right model, its vertices within 0.5 mm and turned by at most 0.5° (modulo its symmetries).
    Right,
    /// Another pose of the right model that feels the same.
    SameModelAlike,
    /// Another model that feels the same.
    Alike,
    /// A placement the pad does not resolve from the truth.
    Unresolved,
}

/// Judges the top answer for model `m` in pose `p` placed at `at`; the reason when it is wrong.
fn judge(
    index: &Index,
    vertices: &[[f64; 3]],
    (m, p, at): (usize, usize, Placement),
    top: &steinitz_recognize::Candidate,
) -> Result<Verdict, String> {
    let model = &index.models[m];
    let (other, pose, placement) = (&index.models[top.model], top.pose, top.placement);
    let truth = placed_motion(&model.poses[p], at);
    let mut off = f64::INFINITY;
    let mut turn = f64::INFINITY;
    if top.model == m {
        let pa: Vec<[f64; 3]> = vertices.iter().map(|&v| truth.apply(v)).collect();
        let pb: Vec<[f64; 3]> = vertices.iter().map(|&v| top.motion.apply(v)).collect();
        off = hausdorff(&pa, &pb);
        let g = model
            .centroid
            .each_ref()
            .map(steinitz_exact::number::rational_to_f64);
        turn = turn_deg(vertices, g, &truth, &top.motion);
    }
    if off <= 0.5 && turn <= 0.5 {
        Ok(Verdict::Right)
    } else if feels_the_same(model, p, at, other, pose, placement) {
        Ok(if top.model == m {
            Verdict::SameModelAlike
        } else {
            Verdict::Alike
        })
    } else if same_image(model, p, at, other, pose, placement) {
        Ok(Verdict::Unresolved)
    } else {
        Err(format!("vertices off by {off:.3} mm, turned {turn:.3}°"))
    }
}

#[test]
fn every_pose_of_the_shared_solids_is_recognized_from_a_noise_free_image() {
    let _data =
        require_data!("every_pose_of_the_shared_solids_is_recognized_from_a_noise_free_image");
    let all = std::env::var_os("STEINITZ_RECOGNIZE_ALL").is_some();
    let convex = data_files("convex", "off");
    let openscad = data_files("openscad", "off");
    assert!(
        convex.len() > 100 && openscad.len() >= 10,
        "the shared solids"
    );
    let mut index = Index::new(steinitz_pose::DEFAULT_MIN_MARGIN);
    let mut vertices = Vec::new();
    let mut tested_models = Vec::new();
    for (k, path) in convex.iter().chain(&openscad).enumerate() {
        let (model, verts) = common::indexed(path);
        if all || k >= convex.len() || k % 4 == 0 {
            tested_models.push(index.models.len());
        }
        index.models.push(model);
        vertices.push(verts);
    }
    let placements: &[(f64, f64, f64)] = if all {
        &[(64.0, 64.0, 0.0), (58.3, 69.1, 37.0), (69.7, 60.2, 203.0)]
    } else {
        &[(64.0, 64.0, 0.0), (58.3, 69.1, 37.0)]
    };
    let options = RecognizeOptions::default();
    let (mut queries, mut right, mut alike, mut same_model_alike, mut unresolved) = (0, 0, 0, 0, 0);
    let mut failures = Vec::new();
    let started = std::time::Instant::now();
    for &m in &tested_models {
        let model = &index.models[m];
        let n = model.poses.len();
        let poses: Vec<usize> = if all || n <= 3 {
            (0..n).collect()
        } else {
            vec![0, n / 2, n - 1]
        };
        for &p in &poses {
            for &(x, y, deg) in placements {
                queries += 1;
                let theta = deg.to_radians();
                let image = common::image_of(model, p, x, y, theta);
                let got = recognize_touch(&index, &image, None, &options)
                    .unwrap_or_else(|e| panic!("{} pose {p}: {e}", model.name));
                let Some(top) = got.candidates.first() else {
                    failures.push(format!(
                        "{} pose {p} at {x},{y},{deg}°: no candidate",
                        model.name
                    ));
                    continue;
                };
                let at = Placement {
                    x_mm: x,
                    y_mm: y,
                    theta_rad: theta,
                };
                match judge(&index, &vertices[m], (m, p, at), top) {
                    Ok(Verdict::Right) => right += 1,
                    Ok(Verdict::SameModelAlike) => same_model_alike += 1,
                    Ok(Verdict::Alike) => alike += 1,
                    Ok(Verdict::Unresolved) => unresolved += 1,
                    Err(why) => failures.push(format!(
                        "{} pose {p} at {x},{y},{deg}°: answer {} pose {} at {:?} (score {:.4}, {} short-listed), {why}",
                        model.name, top.name, top.pose, top.placement, top.score, got.short_listed
                    )),
                }
            }
        }
    }
    let secs = started.elapsed().as_secs_f64();
    eprintln!(
        "recognized {right} of {queries} queries exactly, {alike} as a congruent look-alike of another model, \
         {same_model_alike} as another pose of the same model with the same footprint, \
         {unresolved} at a placement giving the same image, over {} poses of {} models, {:.1} ms per query",
        index.models.iter().map(|m| m.poses.len()).sum::<usize>(),
        index.models.len(),
        1e3 * secs / f64::from(queries.max(1)),
    );
    assert!(
        failures.is_empty(),
        "{} of {queries} queries failed:\n{}",
        failures.len(),
        failures.join("\n")
    );
    assert_eq!(right + alike + same_model_alike + unresolved, queries);
    assert!(
        queries >= 60,
        "a representative number of queries: {queries}"
    );
}
