//! Calibration recovers a camera perturbed by a few degrees and millimetres
//! from rendered images of a known solid in known poses.

mod common;

use common::box_solid;
use steinitz_exact::Rational;
use steinitz_solid::{primitives, Solid};
use steinitz_vision::calibrate::{
    calibrate, CalibrationError, CalibrationOptions, CalibrationView,
};
use steinitz_vision::motion::{mat_mul, rotation_angle_between, rotation_vector};
use steinitz_vision::*;

fn views<'a>(solid: &'a Solid, poses: &[RigidMotion], camera: &Camera) -> Vec<CalibrationView<'a>> {
    poses
        .iter()
        .enumerate()
        .map(|(k, &motion)| {
            let placed = Placed::new(solid, motion).unwrap();
            let opts = RenderOptions {
                noise_sigma: 1.5,
                seed: 3 + k as u64,
                ..RenderOptions::default()
            };
            let image = render(camera, &placed, &opts).image;
            CalibrationView {
                segments: extract_segments(&image, &LineOptions::default()),
                placed,
            }
        })
        .collect()
}

fn perturbed(camera: &Camera, omega: [f64; 3], centre_shift: [f64; 3]) -> Camera {
    let mut c = camera.clone();
    let centre = camera.centre();
    c.rotation = mat_mul(&rotation_vector(omega), &camera.rotation);
    let moved = [
        centre[0] + centre_shift[0],
        centre[1] + centre_shift[1],
        centre[2] + centre_shift[2],
    ];
    let rc = steinitz_vision::motion::mat_mul_vec(&c.rotation, moved);
    c.translation_mm = [-rc[0], -rc[1], -rc[2]];
    c
}

fn distance(a: [f64; 3], b: [f64; 3]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
}

#[test]
fn a_perturbed_camera_is_recovered() {
    let q = Rational::from;
    let target = primitives::frustum(6, q(30), q(18), q(25)).unwrap();
    let truth = Camera::look_at([150.0, 100.0, 10.0], 300.0, 45.0, 35.0, (640, 480), 800.0);
    let poses = [
        RigidMotion::on_pad(0.1, [130.0, 90.0, 0.0]),
        RigidMotion::on_pad(0.6, [175.0, 115.0, 0.0]),
    ];
    let observed = views(&target, &poses, &truth);
    for (omega_deg, shift) in [
        ([1.5, -2.0, 1.0], [3.0, -2.0, 4.0]),
        ([-2.5, 1.0, 0.5], [-4.0, 3.0, -2.0]),
        ([0.5, 0.5, -3.0], [2.0, 2.0, 2.0]),
    ] {
        let start = perturbed(&truth, omega_deg.map(f64::to_radians), shift);
        let before = rotation_angle_between(&start.rotation, &truth.rotation).to_degrees();
        let got = calibrate(&start, &observed, &CalibrationOptions::default()).unwrap();
        let angle = rotation_angle_between(&got.camera.rotation, &truth.rotation).to_degrees();
        let moved = distance(got.camera.centre(), truth.centre());
        eprintln!(
            "start {before:.2}° {:.2} mm off; recovered to {angle:.3}° and {moved:.3} mm, rms {:.3} px over {} ends",
            distance(start.centre(), truth.centre()),
            got.rms_px,
            got.residuals
        );
        assert!(angle < 0.1, "rotation off by {angle}°");
        assert!(moved < 1.0, "centre off by {moved} mm");
        assert!(got.rms_px < 0.5, "rms {}", got.rms_px);
        assert_eq!((got.camera.fx, got.camera.cx), (truth.fx, truth.cx));
    }
}

#[test]
fn a_box_in_two_poses_calibrates_and_nothing_seen_is_an_error() {
    let target = box_solid(40, 25);
    let truth = Camera::look_at([150.0, 100.0, 10.0], 320.0, 50.0, 210.0, (640, 480), 800.0);
    let poses = [
        RigidMotion::on_pad(0.3, [130.0, 100.0, 0.0]),
        RigidMotion::on_pad(1.1, [180.0, 90.0, 0.0]),
    ];
    let observed = views(&target, &poses, &truth);
    let start = perturbed(&truth, [0.02, -0.02, 0.03], [3.0, 3.0, -3.0]);
    let got = calibrate(&start, &observed, &CalibrationOptions::default()).unwrap();
    assert!(rotation_angle_between(&got.camera.rotation, &truth.rotation).to_degrees() < 0.1);
    assert!(distance(got.camera.centre(), truth.centre()) < 1.0);

    let blind: Vec<CalibrationView> = observed
        .into_iter()
        .map(|v| CalibrationView {
            segments: Vec::new(),
            ..v
        })
        .collect();
    assert_eq!(
        calibrate(&start, &blind, &CalibrationOptions::default()),
        Err(CalibrationError::TooFewMatches {
            found: 0,
            needed: 8
        })
    );
}
