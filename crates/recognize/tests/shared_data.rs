//! Every pose of the shared convex and OpenSCAD solids, simulated noise-free on the 64 × 64 pad at a few
//! placements, is recognized: the right model first (or a congruent look-alike), the pose within 0.5 mm and 0.5°
//! modulo its symmetry. A plain `cargo test` takes a representative subset (every fourth convex solid, every
//! OpenSCAD solid, up to three poses each, two placements); `STEINITZ_TEST_ALL=1` takes every pose of every solid
//! at three placements. The library always holds every solid.

mod common;

use std::f64::consts::TAU;
use steinitz_pose::{Index, Model};
use steinitz_recognize::{
    placed_motion, prefilter, recognize_touch, tactile_candidate, RecognizeOptions,
};
use steinitz_tactile::{Foundation, Placement};
use steinitz_testkit::{all_required, data_files, require_data};

/// The largest distance from a vertex placed by `a` to the nearest vertex placed by `b`, both ways: zero exactly
/// when the two motions put the solid in the same place up to a symmetry of its vertices.
fn vertex_distance(
    verts: &[[f64; 3]],
    a: &steinitz_recognize::PadMotion,
    b: &steinitz_recognize::PadMotion,
) -> f64 {
    let pa: Vec<[f64; 3]> = verts.iter().map(|&v| a.apply(v)).collect();
    let pb: Vec<[f64; 3]> = verts.iter().map(|&v| b.apply(v)).collect();
    let one_way = |p: &[[f64; 3]], q: &[[f64; 3]]| {
        p.iter()
            .map(|x| {
                q.iter()
                    .map(|y| {
                        ((x[0] - y[0]).powi(2) + (x[1] - y[1]).powi(2) + (x[2] - y[2]).powi(2))
                            .sqrt()
                    })
                    .fold(f64::INFINITY, f64::min)
            })
            .fold(0.0, f64::max)
    };
    one_way(&pa, &pb).max(one_way(&pb, &pa))
}

/// Two poses look alike to touch: same weight and the same footprint invariants.
fn look_alike(a: &Model, pa: usize, b: &Model, pb: usize) -> bool {
    let f = Foundation::default();
    let (ca, cb) = (
        tactile_candidate(a, &a.poses[pa]),
        tactile_candidate(b, &b.poses[pb]),
    );
    let (ia, ib) = (
        prefilter::of_contact(&ca, &f),
        prefilter::of_contact(&cb, &f),
    );
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-6 * x.abs().max(y.abs()).max(1.0);
    close(ca.weight_n, cb.weight_n)
        && close(ia.area_mm2, ib.area_mm2)
        && close(ia.gyration_mm2, ib.gyration_mm2)
        && close(ia.anisotropy, ib.anisotropy)
}

#[test]
fn every_pose_of_the_shared_solids_is_recognized_from_a_noise_free_image() {
    let _data =
        require_data!("every_pose_of_the_shared_solids_is_recognized_from_a_noise_free_image");
    let all = all_required();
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
    let (mut queries, mut right, mut alike) = (0, 0, 0);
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
                if top.model != m {
                    if look_alike(model, p, &index.models[top.model], top.pose) {
                        alike += 1;
                    } else {
                        failures.push(format!(
                            "{} pose {p} at {x},{y},{deg}°: recognized as {} pose {} (score {:.4}, {} short-listed)",
                            model.name, top.name, top.pose, top.score, got.short_listed
                        ));
                    }
                    continue;
                }
                let truth = placed_motion(
                    &model.poses[p],
                    Placement {
                        x_mm: x,
                        y_mm: y,
                        theta_rad: theta,
                    },
                );
                let d = vertex_distance(&vertices[m], &truth, &top.motion);
                let mut angle_ok = true;
                if top.pose == p {
                    let period = TAU / f64::from(model.poses[p].symmetry.max(1));
                    let e = (top.placement.theta_rad - theta).rem_euclid(period);
                    angle_ok = e.min(period - e) <= 0.5f64.to_radians();
                }
                if d <= 0.5 && angle_ok {
                    right += 1;
                } else {
                    failures.push(format!(
                        "{} pose {p} at {x},{y},{deg}°: answer pose {} at {:?}, vertices off by {d:.3} mm",
                        model.name, top.pose, top.placement
                    ));
                }
            }
        }
    }
    let secs = started.elapsed().as_secs_f64();
    eprintln!(
        "recognized {right} of {queries} queries ({alike} congruent look-alikes) over {} poses of {} models, {:.1} ms per query",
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
    assert_eq!(right + alike, queries);
    assert!(
        queries >= 60,
        "a representative number of queries: {queries}"
    );
}
