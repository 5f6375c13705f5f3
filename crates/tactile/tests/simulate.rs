//! The simulator: the area-weighted sampling conserves the weight and the centre of pressure exactly, on convex
//! and non-convex footprints, with holes, with tension clipped; the noise is seeded.

use steinitz_tactile::simulate::integrate;
use steinitz_tactile::{simulate, Contact, Foundation, NoiseModel, Sensor, SimulationOptions};

fn rect(x0: f64, y0: f64, x1: f64, y1: f64) -> Vec<[f64; 2]> {
    vec![[x0, y0], [x1, y0], [x1, y1], [x0, y1]]
}

fn contact(polygons: Vec<Vec<Vec<[f64; 2]>>>, weight_n: f64, cop: [f64; 2]) -> Contact {
    Contact {
        polygons,
        segments: vec![],
        points: vec![],
        weight_n,
        centre_of_pressure: cop,
    }
}

/// An L-shaped plate with a square hole in its long arm, at an angle to the taxels.
fn holed_l(offset: [f64; 2], theta: f64) -> Vec<Vec<[f64; 2]>> {
    let outer = [
        [0.0, 0.0],
        [40.0, 0.0],
        [40.0, 12.0],
        [14.0, 12.0],
        [14.0, 30.0],
        [0.0, 30.0],
    ];
    let hole = [[22.0, 3.0], [22.0, 8.0], [30.0, 8.0], [30.0, 3.0]];
    let (s, c) = theta.sin_cos();
    let f = |p: &[f64; 2]| {
        [
            c * p[0] - s * p[1] + offset[0],
            s * p[0] + c * p[1] + offset[1],
        ]
    };
    vec![outer.iter().map(f).collect(), hole.iter().map(f).collect()]
}

/// Checks that the taxel integrals sum to 1000 · weight and that their first moments give the centre of pressure,
/// both to 1e-9 (relative).
fn check_conserved(sensor: &Sensor, c: &Contact) -> bool {
    let t = integrate(sensor, c, &Foundation::default()).unwrap();
    let (mut f, mut fx, mut fy) = (0.0, 0.0, 0.0);
    for m in &t.integrals {
        f += m[0];
        fx += m[1];
        fy += m[2];
    }
    let want = 1000.0 * c.weight_n;
    assert!((f - want).abs() <= 1e-9 * want, "force {f} vs {want}");
    let [cx, cy] = c.centre_of_pressure;
    assert!(
        (fx / f - cx).abs() <= 1e-9 * cx.abs().max(1.0),
        "x {} vs {cx}",
        fx / f
    );
    assert!(
        (fy / f - cy).abs() <= 1e-9 * cy.abs().max(1.0),
        "y {} vs {cy}",
        fy / f
    );
    // the pressure map's total is the weight as well
    let pm = t.pressure();
    assert!((pm.total_force_n() - c.weight_n).abs() <= 1e-9 * c.weight_n);
    t.law.clipped
}

#[test]
fn weight_and_centre_of_pressure_are_conserved_on_boxes_triangles_and_a_holed_l() {
    let s = Sensor::LARGE_FIELD;
    // a box at an angle, CoP at its centre: no tension
    let (sn, cs) = 0.3f64.sin_cos();
    let boxed: Vec<[f64; 2]> = rect(-15.0, -8.0, 15.0, 8.0)
        .iter()
        .map(|p| [cs * p[0] - sn * p[1] + 61.3, sn * p[0] + cs * p[1] + 57.9])
        .collect();
    assert!(!check_conserved(
        &s,
        &contact(vec![vec![boxed.clone()]], 3.0, [61.3, 57.9])
    ));
    // the same box pressed near one corner: the affine fit goes negative, so it is clipped
    let corner = [cs * 12.0 - sn * 6.0 + 61.3, sn * 12.0 + cs * 6.0 + 57.9];
    assert!(check_conserved(
        &s,
        &contact(vec![vec![boxed]], 3.0, corner)
    ));
    // a triangle (clockwise on purpose), CoP at its centroid and off it
    let tri = vec![[20.5, 30.25], [50.0, 22.0], [31.0, 70.0]];
    let centroid = [(20.5 + 50.0 + 31.0) / 3.0, (30.25 + 22.0 + 70.0) / 3.0];
    assert!(!check_conserved(
        &s,
        &contact(vec![vec![tri.clone()]], 1.5, centroid)
    ));
    assert!(check_conserved(
        &s,
        &contact(vec![vec![tri]], 1.5, [32.0, 60.0])
    ));
    // the non-convex L with a hole, at an angle; CoP in the short arm forces clipping
    let l = holed_l([70.0, 40.0], 0.7);
    let (sn, cs) = 0.7f64.sin_cos();
    let at = |p: [f64; 2]| [cs * p[0] - sn * p[1] + 70.0, sn * p[0] + cs * p[1] + 40.0];
    // at the centroid (10 324 / 692, 7 952 / 692) the pressure is uniform
    assert!(!check_conserved(
        &s,
        &contact(
            vec![l.clone()],
            4.0,
            at([10_324.0 / 692.0, 7_952.0 / 692.0])
        )
    ));
    assert!(check_conserved(&s, &contact(vec![l], 4.0, at([5.0, 25.0]))));
}

#[test]
fn edges_and_vertices_press_as_line_and_point_loads() {
    let s = Sensor::LARGE_FIELD;
    // an edge contact lying exactly on a taxel boundary counts once
    let c = Contact {
        polygons: vec![],
        segments: vec![[[10.0, 20.0], [50.0, 20.0]]],
        points: vec![[30.0, 40.0]],
        weight_n: 2.0,
        centre_of_pressure: [30.0, 24.0],
    };
    check_conserved(&s, &c);
    // a face and a separate vertex (a tetrahedron resting on an edge and a far vertex is similar)
    let c = Contact {
        polygons: vec![vec![rect(10.0, 10.0, 30.0, 20.0)]],
        segments: vec![[[40.0, 5.0], [40.0, 30.0]]],
        points: vec![[60.0, 60.0]],
        weight_n: 2.0,
        centre_of_pressure: [35.0, 25.0],
    };
    check_conserved(&s, &c);
}

#[test]
fn the_same_seed_gives_the_same_image_and_noise_free_counts_round_the_ideal() {
    let s = Sensor::LARGE_FIELD;
    let c = contact(vec![vec![rect(30.3, 40.1, 70.7, 61.9)]], 5.0, [48.0, 50.0]);
    let opts = SimulationOptions {
        noise: NoiseModel::REALISTIC,
        seed: 42,
        ..SimulationOptions::default()
    };
    let a = simulate(&s, &c, &opts).unwrap();
    let b = simulate(&s, &c, &opts).unwrap();
    assert_eq!(a.image, b.image);
    let other = simulate(&s, &c, &SimulationOptions { seed: 43, ..opts }).unwrap();
    assert_ne!(a.image.counts, other.image.counts);
    assert!(a.calibration.dead.iter().any(|&d| d));

    let clean = simulate(&s, &c, &SimulationOptions::default()).unwrap();
    let k = s.kpa_per_count();
    for (count, ideal) in clean.image.counts.iter().zip(&clean.ideal.kpa) {
        assert!((f64::from(*count) * k - ideal).abs() <= 0.5 * k + 1e-12);
    }
    let fp = clean.image.force_plate.unwrap();
    assert_eq!((fp.fz_n, fp.cop_mm), (5.0, [48.0, 50.0]));
}

#[test]
fn readings_saturate_at_full_scale() {
    let s = Sensor::LORD_LIKE;
    // 100 N on 10 × 10 mm is 1 MPa, five times the full scale
    let c = contact(vec![vec![rect(5.0, 4.0, 15.0, 14.0)]], 100.0, [10.0, 9.0]);
    let sim = simulate(&s, &c, &SimulationOptions::default()).unwrap();
    assert!(sim.image.counts.iter().any(|&v| v == s.max_count()));
    assert!(sim.image.counts.iter().all(|&v| v <= s.max_count()));
}

#[test]
fn bad_noise_parameters_are_named_errors() {
    use steinitz_tactile::{ForcePlateNoise, SimulateError};
    let s = Sensor::LORD_LIKE;
    let c = contact(vec![vec![rect(5.0, 4.0, 15.0, 14.0)]], 1.0, [10.0, 9.0]);
    let bad = |noise: NoiseModel| {
        simulate(
            &s,
            &c,
            &SimulationOptions {
                noise,
                ..SimulationOptions::default()
            },
        )
    };
    assert!(matches!(
        bad(NoiseModel {
            read: -0.1,
            ..NoiseModel::LOW
        }),
        Err(SimulateError::Noise(_))
    ));
    assert!(matches!(
        bad(NoiseModel {
            blur_taxels: f64::NAN,
            ..NoiseModel::LOW
        }),
        Err(SimulateError::Noise(_))
    ));
    let plate = ForcePlateNoise {
        fz_relative: 0.0,
        fz_n: f64::INFINITY,
        cop_mm: 0.0,
    };
    assert!(matches!(
        bad(NoiseModel {
            force_plate: Some(plate),
            ..NoiseModel::LOW
        }),
        Err(SimulateError::Noise(_))
    ));
    assert!(bad(NoiseModel::HIGH.without_force_plate())
        .unwrap()
        .image
        .force_plate
        .is_none());
}

#[test]
fn every_centre_of_pressure_inside_the_hull_has_a_law() {
    // a grid of centres of pressure over an L (whose hull includes the notch) and a thin triangle, down to
    // 0.2 mm from the hull's boundary: each must solve and conserve weight and centre of pressure
    let s = Sensor::LARGE_FIELD;
    let l = vec![vec![
        [10.0, 10.0],
        [50.0, 10.0],
        [50.0, 22.0],
        [24.0, 22.0],
        [24.0, 40.0],
        [10.0, 40.0],
    ]];
    let tri = vec![vec![[60.0, 60.0], [120.0, 62.0], [70.0, 75.0]]];
    // the hulls as half-planes a·x + b·y ≤ c (counter-clockwise edges)
    let hull_l = [
        [10.0, 10.0],
        [50.0, 10.0],
        [50.0, 22.0],
        [24.0, 40.0],
        [10.0, 40.0],
    ];
    let hull_t = [[60.0, 60.0], [120.0, 62.0], [70.0, 75.0]];
    let mut solved = 0;
    for (poly, hull) in [(l, &hull_l[..]), (tri, &hull_t[..])] {
        for i in 0..=60 {
            for j in 0..=60 {
                let p = [i as f64 * 2.0, j as f64 * 1.5];
                let margin = (0..hull.len())
                    .map(|k| {
                        let (a, b) = (hull[k], hull[(k + 1) % hull.len()]);
                        let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
                        (dx * (p[1] - a[1]) - dy * (p[0] - a[0])) / dx.hypot(dy)
                    })
                    .fold(f64::INFINITY, f64::min);
                if margin < 0.2 {
                    continue;
                }
                check_conserved(&s, &contact(vec![poly.clone()], 2.0, p));
                solved += 1;
            }
        }
    }
    assert!(solved > 400, "{solved}");
}

#[test]
fn random_star_polygons_with_star_holes_conserve_weight_and_centre_of_pressure() {
    let s = Sensor::LARGE_FIELD;
    let mut rng = steinitz_testkit::Rng(0x5eed_7ac7_11e5_0001);
    let mut clipped = 0;
    for _ in 0..60 {
        let centre = [30.0 + 68.0 * rng.unit(), 30.0 + 68.0 * rng.unit()];
        let star = |rng: &mut steinitz_testkit::Rng, n: usize, r0: f64, r1: f64| -> Vec<[f64; 2]> {
            let phase = rng.unit();
            (0..n)
                .map(|k| {
                    let a = (k as f64 + phase) / n as f64 * std::f64::consts::TAU;
                    let r = r0 + (r1 - r0) * rng.unit();
                    [centre[0] + r * a.cos(), centre[1] + r * a.sin()]
                })
                .collect()
        };
        let n = 5 + rng.below(12);
        let outer = star(&mut rng, n, 12.0, 28.0);
        let m = 3 + rng.below(6);
        let hole = star(&mut rng, m, 2.0, 9.0);
        // a centre of pressure somewhere in the footprint's outer loop
        let cop = loop {
            let p = [
                centre[0] + 56.0 * (rng.unit() - 0.5),
                centre[1] + 56.0 * (rng.unit() - 0.5),
            ];
            if inside(&outer, p) && !inside(&hole, p) {
                break p;
            }
        };
        let c = contact(vec![vec![outer, hole]], 0.5 + 5.0 * rng.unit(), cop);
        if check_conserved(&s, &c) {
            clipped += 1;
        }
    }
    assert!(clipped > 10, "only {clipped} cases needed clipping");
}

/// Even–odd point-in-polygon.
fn inside(lp: &[[f64; 2]], p: [f64; 2]) -> bool {
    let mut inn = false;
    for i in 0..lp.len() {
        let (a, b) = (lp[i], lp[(i + 1) % lp.len()]);
        if (a[1] > p[1]) != (b[1] > p[1])
            && p[0] < a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0])
        {
            inn = !inn;
        }
    }
    inn
}
