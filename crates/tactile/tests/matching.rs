//! Footprint matching: a simulated placement is recovered to 0.5 mm and 0.5°, a wrong footprint scores low.

use std::f64::consts::TAU;
use steinitz_tactile::matching::MatchError;
use steinitz_tactile::{
    analyze, match_footprint, simulate, AnalysisOptions, Contact, MatchOptions, NoiseModel,
    Placement, Sensor, SimulationOptions,
};

/// A footprint in its rest frame: the centre of pressure (projected centre of mass) at the origin.
fn rest(loops: Vec<Vec<[f64; 2]>>, weight_n: f64) -> Contact {
    Contact {
        polygons: vec![loops],
        segments: vec![],
        points: vec![],
        weight_n,
        centre_of_pressure: [0.0, 0.0],
    }
}

fn shift(pts: &[[f64; 2]], d: [f64; 2]) -> Vec<[f64; 2]> {
    pts.iter().map(|p| [p[0] - d[0], p[1] - d[1]]).collect()
}

fn boxed(w: f64, h: f64, com: [f64; 2]) -> Contact {
    rest(
        vec![shift(&[[0.0, 0.0], [w, 0.0], [w, h], [0.0, h]], com)],
        3.0,
    )
}

fn triangle() -> Contact {
    rest(
        vec![shift(&[[0.0, 0.0], [36.0, 0.0], [10.0, 28.0]], [15.0, 9.0])],
        2.0,
    )
}

fn l_shape() -> Contact {
    let l = [
        [0.0, 0.0],
        [40.0, 0.0],
        [40.0, 12.0],
        [14.0, 12.0],
        [14.0, 30.0],
        [0.0, 30.0],
    ];
    rest(vec![shift(&l, [13.0, 10.0])], 2.5)
}

fn ring() -> Contact {
    let outer = [[0.0, 0.0], [34.0, 0.0], [34.0, 24.0], [0.0, 24.0]];
    let hole = [[8.0, 6.0], [8.0, 18.0], [22.0, 18.0], [22.0, 6.0]];
    rest(
        vec![shift(&outer, [19.0, 11.0]), shift(&hole, [19.0, 11.0])],
        3.5,
    )
}

fn observe(
    candidate: &Contact,
    truth: Placement,
    noise: NoiseModel,
    seed: u64,
) -> steinitz_tactile::Analysis {
    let placed = candidate.placed(truth.x_mm, truth.y_mm, truth.theta_rad);
    let opts = SimulationOptions {
        noise,
        seed,
        ..SimulationOptions::default()
    };
    let sim = simulate(&Sensor::LARGE_FIELD, &placed, &opts).unwrap();
    analyze(
        &sim.image,
        Some(&sim.calibration),
        &AnalysisOptions::default(),
    )
    .unwrap()
}

fn angle_gap(a: f64, b: f64) -> f64 {
    let d = (a - b).rem_euclid(TAU);
    d.min(TAU - d)
}

/// Recovers `truth` (up to the footprint's `symmetry`-fold rotations about the centre of pressure).
fn recovers(candidate: &Contact, truth: Placement, symmetry: usize) -> f64 {
    let a = observe(candidate, truth, NoiseModel::NONE, 0);
    let m = match_footprint(&a, candidate, &MatchOptions::default()).unwrap();
    let p = m.placement;
    let dtheta = (0..symmetry)
        .map(|k| {
            angle_gap(
                p.theta_rad,
                truth.theta_rad + k as f64 * TAU / symmetry as f64,
            )
        })
        .fold(f64::INFINITY, f64::min);
    let dxy = (p.x_mm - truth.x_mm).hypot(p.y_mm - truth.y_mm);
    assert!(dxy < 0.5, "placement {p:?} vs {truth:?}: {dxy} mm");
    assert!(
        dtheta < 0.5f64.to_radians(),
        "placement {p:?} vs {truth:?}: {}°",
        dtheta.to_degrees()
    );
    assert!(m.score > 0.97, "score {}", m.score);
    assert!(
        (m.weight_ratio - 1.0).abs() < 0.01,
        "weight ratio {}",
        m.weight_ratio
    );
    m.score
}

fn at(x: f64, y: f64, deg: f64) -> Placement {
    Placement {
        x_mm: x,
        y_mm: y,
        theta_rad: deg.to_radians(),
    }
}

#[test]
fn boxes_are_placed_to_half_a_millimetre_and_half_a_degree() {
    // centre of mass off the centre: no symmetry left
    recovers(&boxed(40.0, 20.0, [16.0, 11.0]), at(63.2, 58.7, 27.0), 1);
    recovers(&boxed(30.0, 14.0, [12.0, 6.0]), at(50.9, 70.3, 143.0), 1);
    // centred: the half-turn gives the same image
    recovers(&boxed(40.0, 20.0, [20.0, 10.0]), at(64.4, 61.1, 71.5), 2);
}

#[test]
fn triangles_l_shapes_and_holed_footprints_are_placed() {
    recovers(&triangle(), at(60.5, 66.6, 200.0), 1);
    recovers(&triangle(), at(48.1, 52.3, -33.0), 1);
    recovers(&l_shape(), at(66.0, 63.0, 95.0), 1);
    recovers(&l_shape(), at(55.3, 70.8, 312.4), 1);
    recovers(&ring(), at(61.0, 59.0, 12.0), 1);
}

#[test]
fn a_wrong_footprint_scores_low() {
    let truth = at(63.2, 58.7, 27.0);
    let right = boxed(40.0, 20.0, [16.0, 11.0]);
    let a = observe(&right, truth, NoiseModel::NONE, 0);
    let good = match_footprint(&a, &right, &MatchOptions::default()).unwrap();
    for wrong in [
        triangle(),
        l_shape(),
        ring(),
        boxed(30.0, 26.0, [15.0, 13.0]),
    ] {
        let bad = match_footprint(&a, &wrong, &MatchOptions::default()).unwrap();
        assert!(
            bad.score < good.score - 0.1,
            "wrong {} vs right {}",
            bad.score,
            good.score
        );
        assert!(bad.residual > 0.15, "residual {}", bad.residual);
    }
    // the right shape with the wrong weight passes the shape but not the weight check
    let heavy = right.with_weight(6.0);
    let m = match_footprint(&a, &heavy, &MatchOptions::default()).unwrap();
    assert!(
        m.score > 0.97 && (m.weight_ratio - 2.0).abs() < 0.02,
        "{m:?}"
    );
}

#[test]
fn noisy_images_are_still_placed_closely() {
    let candidate = l_shape();
    let truth = at(60.0, 64.0, 50.0);
    for seed in 0..3 {
        let a = observe(&candidate, truth, NoiseModel::REALISTIC, seed);
        let opts = MatchOptions {
            blur_taxels: NoiseModel::REALISTIC.blur_taxels,
            ..MatchOptions::default()
        };
        let m = match_footprint(&a, &candidate, &opts).unwrap();
        let p = m.placement;
        assert!(
            (p.x_mm - truth.x_mm).hypot(p.y_mm - truth.y_mm) < 1.0,
            "seed {seed}: {p:?}"
        );
        assert!(
            angle_gap(p.theta_rad, truth.theta_rad) < 2f64.to_radians(),
            "seed {seed}: {p:?}"
        );
        assert!(m.score > 0.9, "seed {seed}: score {}", m.score);
    }
}

#[test]
fn an_empty_image_and_a_tipping_candidate_are_errors() {
    let off = boxed(40.0, 20.0, [20.0, 10.0]).placed(500.0, 500.0, 0.0);
    let sim = simulate(&Sensor::LARGE_FIELD, &off, &SimulationOptions::default()).unwrap();
    let a = analyze(&sim.image, None, &AnalysisOptions::default()).unwrap();
    let e = match_footprint(
        &a,
        &boxed(40.0, 20.0, [20.0, 10.0]),
        &MatchOptions::default(),
    );
    assert_eq!(e, Err(MatchError::EmptyObservation));
    let seen = observe(&triangle(), at(60.0, 60.0, 0.0), NoiseModel::NONE, 0);
    let tipping = boxed(10.0, 10.0, [20.0, 20.0]);
    assert!(matches!(
        match_footprint(&seen, &tipping, &MatchOptions::default()),
        Err(MatchError::Candidate(_))
    ));
}

#[test]
fn a_small_pad_places_a_small_box() {
    let candidate = boxed(12.0, 8.0, [5.0, 3.5]);
    let truth = at(14.2, 8.7, 21.0);
    let placed = candidate.placed(truth.x_mm, truth.y_mm, truth.theta_rad);
    let sim = simulate(&Sensor::LORD_LIKE, &placed, &SimulationOptions::default()).unwrap();
    let a = analyze(&sim.image, None, &AnalysisOptions::default()).unwrap();
    let m = match_footprint(&a, &candidate, &MatchOptions::default()).unwrap();
    let p = m.placement;
    assert!(
        (p.x_mm - truth.x_mm).hypot(p.y_mm - truth.y_mm) < 0.5,
        "{p:?}"
    );
    assert!(
        angle_gap(p.theta_rad, truth.theta_rad) < 0.5f64.to_radians(),
        "{p:?}"
    );
}

#[test]
fn an_object_on_edges_and_a_vertex_is_placed() {
    // a footprint without faces: two edges and a vertex around the centre of pressure
    let candidate = Contact {
        polygons: vec![],
        segments: vec![
            [[-15.0, -10.0], [15.0, -10.0]],
            [[-15.0, -10.0], [-5.0, 14.0]],
        ],
        points: vec![[12.0, 9.0]],
        weight_n: 2.0,
        centre_of_pressure: [0.0, 0.0],
    };
    let truth = at(62.0, 58.0, 117.0);
    let placed = candidate.placed(truth.x_mm, truth.y_mm, truth.theta_rad);
    let sim = simulate(&Sensor::LARGE_FIELD, &placed, &SimulationOptions::default()).unwrap();
    let a = analyze(&sim.image, None, &AnalysisOptions::default()).unwrap();
    let m = match_footprint(&a, &candidate, &MatchOptions::default()).unwrap();
    let p = m.placement;
    assert!(
        (p.x_mm - truth.x_mm).hypot(p.y_mm - truth.y_mm) < 0.5,
        "{p:?}"
    );
    assert!(
        angle_gap(p.theta_rad, truth.theta_rad) < 0.5f64.to_radians(),
        "{p:?}"
    );
}

#[test]
fn candidates_are_ranked_by_shape_and_weight() {
    let truth = at(61.0, 63.0, 40.0);
    let right = l_shape();
    let a = observe(&right, truth, NoiseModel::LOW, 3);
    let candidates = vec![
        triangle(),
        right.with_weight(5.0),          // the right shape, twice too heavy
        boxed(10.0, 10.0, [30.0, 30.0]), // tips: left out
        right.clone(),
        ring(),
    ];
    let ranked = steinitz_tactile::matching::rank_candidates(
        &a,
        &candidates,
        &MatchOptions::default(),
        0.05,
    )
    .unwrap();
    let order: Vec<usize> = ranked.iter().map(|r| r.candidate).collect();
    assert_eq!(order.len(), 4);
    assert_eq!(order[0], 3, "{ranked:?}");
    assert!(
        ranked[0].combined > 0.9 && ranked[1].combined < 0.6,
        "{ranked:?}"
    );
}
