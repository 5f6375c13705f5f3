//! Image analysis: segmentation flags, force and centre of pressure, sub-taxel area and the polygon fit.

use steinitz_tactile::{
    analyze, simulate, AnalysisOptions, Contact, NoiseModel, Sensor, SimulationOptions,
};

fn placed(pts: &[[f64; 2]], theta: f64, at: [f64; 2]) -> Vec<[f64; 2]> {
    let (s, c) = theta.sin_cos();
    pts.iter()
        .map(|p| [c * p[0] - s * p[1] + at[0], s * p[0] + c * p[1] + at[1]])
        .collect()
}

fn face(loops: Vec<Vec<[f64; 2]>>, weight_n: f64, cop: [f64; 2]) -> Contact {
    Contact {
        polygons: vec![loops],
        segments: vec![],
        points: vec![],
        weight_n,
        centre_of_pressure: cop,
    }
}

fn options(noise: NoiseModel, seed: u64) -> SimulationOptions {
    SimulationOptions {
        noise,
        seed,
        ..SimulationOptions::default()
    }
}

const BOX: [[f64; 2]; 4] = [[-20.0, -10.0], [20.0, -10.0], [20.0, 10.0], [-20.0, 10.0]];

#[test]
fn a_noise_free_box_gives_its_corners_area_force_and_centre_of_pressure() {
    let s = Sensor::LARGE_FIELD;
    let corners = placed(&BOX, 0.35, [60.3, 64.1]);
    let c = face(vec![corners.clone()], 4.0, [63.0, 65.0]);
    let sim = simulate(&s, &c, &SimulationOptions::default()).unwrap();
    let a = analyze(&sim.image, None, &AnalysisOptions::default()).unwrap();
    assert!(!a.empty && !a.several_objects && a.objects == 1 && a.saturated.is_empty());
    let comp = &a.components[0];
    assert!(
        (comp.area_mm2 - 800.0).abs() < 0.01 * 800.0,
        "area {}",
        comp.area_mm2
    );
    let img = a.image.unwrap();
    assert!(
        (img.force_n - 4.0).abs() < 0.005 * 4.0,
        "force {}",
        img.force_n
    );
    assert!(
        (img.cop_mm[0] - 63.0).abs() < 0.05 && (img.cop_mm[1] - 65.0).abs() < 0.05,
        "{:?}",
        img.cop_mm
    );
    // the polygon fit: four vertices, each within 0.3 mm of a true corner
    assert_eq!(comp.polygons.len(), 1);
    let outer = &comp.polygons[0][0];
    assert_eq!(outer.len(), 4, "{outer:?}");
    for v in outer {
        let d = corners
            .iter()
            .map(|q| (q[0] - v[0]).hypot(q[1] - v[1]))
            .fold(f64::INFINITY, f64::min);
        assert!(d < 0.3, "vertex {v:?} is {d} mm from the nearest corner");
    }
    // the fitted law is the simulated one
    let [alpha, beta, gamma] = comp.law;
    let at = |p: [f64; 2]| alpha + beta * p[0] + gamma * p[1];
    for p in [[60.0, 64.0], [70.0, 66.0]] {
        assert!(
            (at(p) - sim.law.at(p)).abs() < 0.01 * sim.law.at(p),
            "{} vs {}",
            at(p),
            sim.law.at(p)
        );
    }
}

#[test]
fn a_holed_l_is_one_polygon_with_one_hole() {
    let s = Sensor::LARGE_FIELD;
    let outer = [
        [0.0, 0.0],
        [40.0, 0.0],
        [40.0, 12.0],
        [14.0, 12.0],
        [14.0, 30.0],
        [0.0, 30.0],
    ];
    let hole = [[20.0, 3.0], [20.0, 9.0], [31.0, 9.0], [31.0, 3.0]];
    let at = [40.0, 45.0];
    let c = face(
        vec![placed(&outer, 0.2, at), placed(&hole, 0.2, at)],
        3.0,
        placed(&[[12.0, 10.0]], 0.2, at)[0],
    );
    let sim = simulate(&s, &c, &SimulationOptions::default()).unwrap();
    let a = analyze(&sim.image, None, &AnalysisOptions::default()).unwrap();
    let comp = &a.components[0];
    let area = 40.0 * 12.0 + 14.0 * 18.0 - 11.0 * 6.0;
    assert!(
        (comp.area_mm2 - area).abs() < 0.02 * area,
        "area {} vs {area}",
        comp.area_mm2
    );
    assert_eq!(comp.polygons.len(), 1);
    assert_eq!(
        comp.polygons[0].len(),
        2,
        "outer and one hole: {:?}",
        comp.polygons
    );
    assert_eq!(comp.polygons[0][0].len(), 6, "{:?}", comp.polygons[0][0]);
    assert_eq!(comp.polygons[0][1].len(), 4, "{:?}", comp.polygons[0][1]);
}

#[test]
fn an_empty_pad_is_flagged_and_noise_makes_no_objects() {
    let s = Sensor::LARGE_FIELD;
    // an object resting entirely beside the pad leaves it empty
    let off = face(vec![placed(&BOX, 0.0, [500.0, 500.0])], 1.0, [500.0, 500.0]);
    for (noise, seed) in [
        (NoiseModel::NONE, 0),
        (NoiseModel::REALISTIC, 1),
        (NoiseModel::HIGH, 2),
    ] {
        let sim = simulate(&s, &off, &options(noise, seed)).unwrap();
        let a = analyze(&sim.image, None, &AnalysisOptions::default()).unwrap();
        assert!(
            a.empty && a.objects == 0 && !a.several_objects,
            "{} components",
            a.components.len()
        );
        assert!(a.image.is_none());
    }
}

#[test]
fn two_boxes_are_several_objects() {
    let s = Sensor::LARGE_FIELD;
    let c = Contact {
        polygons: vec![
            vec![placed(&BOX, 0.0, [30.0, 30.0])],
            vec![placed(&BOX, 1.0, [90.0, 90.0])],
        ],
        segments: vec![],
        points: vec![],
        weight_n: 6.0,
        centre_of_pressure: [60.0, 60.0],
    };
    let sim = simulate(&s, &c, &options(NoiseModel::REALISTIC, 9)).unwrap();
    let a = analyze(
        &sim.image,
        Some(&sim.calibration),
        &AnalysisOptions::default(),
    )
    .unwrap();
    assert!(a.several_objects && a.objects == 2, "{} objects", a.objects);
    let img = a.image.unwrap();
    assert!((img.force_n - 6.0).abs() < 0.05 * 6.0, "{}", img.force_n);
}

#[test]
fn saturation_is_flagged_and_the_force_plate_then_gives_the_force() {
    let s = Sensor::LORD_LIKE;
    let sq = [[-5.0, -5.0], [5.0, -5.0], [5.0, 5.0], [-5.0, 5.0]];
    let c = face(vec![placed(&sq, 0.0, [14.0, 9.0])], 100.0, [14.0, 9.0]);
    let sim = simulate(&s, &c, &options(NoiseModel::LOW, 4)).unwrap();
    let a = analyze(&sim.image, None, &AnalysisOptions::default()).unwrap();
    assert!(!a.saturated.is_empty());
    assert!(
        a.image.unwrap().force_n < 50.0,
        "the image sees at most the full scale"
    );
    let fused = a.fused.unwrap();
    assert_eq!(fused.force_n, sim.image.force_plate.unwrap().fz_n);
}

#[test]
fn realistic_noise_with_calibration_keeps_force_and_centre_of_pressure_close() {
    let s = Sensor::LARGE_FIELD;
    let c = face(vec![placed(&BOX, -0.6, [70.0, 50.0])], 4.0, [72.0, 48.0]);
    for seed in 0..4 {
        let sim = simulate(&s, &c, &options(NoiseModel::REALISTIC, seed)).unwrap();
        let a = analyze(
            &sim.image,
            Some(&sim.calibration),
            &AnalysisOptions::default(),
        )
        .unwrap();
        assert_eq!(a.objects, 1);
        let img = a.image.unwrap();
        assert!(
            (img.force_n - 4.0).abs() < 0.03 * 4.0,
            "seed {seed}: {}",
            img.force_n
        );
        assert!(
            (img.cop_mm[0] - 72.0).hypot(img.cop_mm[1] - 48.0) < 0.5,
            "seed {seed}: {:?}",
            img.cop_mm
        );
        let fused = a.fused.unwrap();
        assert!(fused.force_sd_n < img.force_sd_n);
        assert!((fused.force_n - 4.0).abs() < 0.03 * 4.0);
        let area = a.components[0].area_mm2;
        assert!(
            (area - 800.0).abs() < 0.05 * 800.0,
            "seed {seed}: area {area}"
        );
    }
}

#[test]
fn a_small_pad_sees_a_small_box() {
    let s = Sensor::LORD_LIKE;
    let sq = [[-6.0, -4.0], [6.0, -4.0], [6.0, 4.0], [-6.0, 4.0]];
    let c = face(vec![placed(&sq, 0.1, [14.0, 9.0])], 2.0, [14.5, 9.0]);
    let sim = simulate(&s, &c, &SimulationOptions::default()).unwrap();
    let a = analyze(&sim.image, None, &AnalysisOptions::default()).unwrap();
    let comp = &a.components[0];
    assert!(
        (comp.area_mm2 - 96.0).abs() < 0.03 * 96.0,
        "{}",
        comp.area_mm2
    );
    assert_eq!(comp.polygons[0][0].len(), 4, "{:?}", comp.polygons);
}

#[test]
fn arbitrary_images_are_analysed_without_panicking() {
    use steinitz_tactile::{match_footprint, MatchOptions, TactileImage};
    let mut rng = steinitz_testkit::Rng(0x9e37_79b9_7f4a_7c15);
    let candidate = face(vec![BOX.to_vec()], 1.0, [0.0, 0.0]);
    for k in 0..40 {
        let sensor = if k % 2 == 0 {
            Sensor::LORD_LIKE
        } else {
            Sensor {
                rows: 1 + rng.below(12),
                cols: 1 + rng.below(12),
                ..Sensor::LARGE_FIELD
            }
        };
        let max = u64::from(sensor.max_count()) + 1;
        let kind = k % 4;
        let counts = (0..sensor.len())
            .map(|_| match kind {
                0 => (rng.next_u64() % max) as u16,
                1 => sensor.max_count(),
                2 => 0,
                _ => {
                    if rng.chance(0.3) {
                        (rng.next_u64() % max) as u16
                    } else {
                        0
                    }
                }
            })
            .collect();
        let image = TactileImage {
            sensor,
            counts,
            force_plate: None,
        };
        let a = analyze(&image, None, &AnalysisOptions::default()).unwrap();
        assert_eq!(a.empty, a.components.is_empty());
        // matching answers something or a named error
        let _ = match_footprint(&a, &candidate, &MatchOptions::default());
    }
    let bad = TactileImage {
        sensor: Sensor {
            bits: 40,
            ..Sensor::LORD_LIKE
        },
        counts: vec![0; 160],
        force_plate: None,
    };
    assert!(analyze(&bad, None, &AnalysisOptions::default()).is_err());
}
