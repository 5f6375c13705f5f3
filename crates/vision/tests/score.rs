//! The true pose explains the image; nearby wrong poses and a taller box
//! of the same footprint do not.

mod common;

use common::box_solid;
use steinitz_solid::Solid;
use steinitz_vision::score::{score, ScoreOptions};
use steinitz_vision::*;

struct Scene {
    camera: Camera,
    observed: Vec<Segment>,
}

fn observe(solid: &Solid, motion: RigidMotion, camera: Camera) -> Scene {
    let placed = Placed::new(solid, motion).unwrap();
    let opts = RenderOptions {
        noise_sigma: 2.0,
        seed: 11,
        ..RenderOptions::default()
    };
    let image = render(&camera, &placed, &opts).image;
    Scene {
        observed: extract_segments(&image, &LineOptions::default()),
        camera,
    }
}

fn value(scene: &Scene, solid: &Solid, motion: RigidMotion) -> score::Score {
    let placed = Placed::new(solid, motion).unwrap();
    score(
        &scene.camera,
        &scene.observed,
        &placed,
        &ScoreOptions::default(),
    )
}

#[test]
fn the_true_pose_scores_clearly_higher() {
    let truth = box_solid(20, 10);
    let centre = [150.0, 100.0, 0.0];
    let pose = RigidMotion::on_pad(0.35, centre);
    for (el, az) in [(35.0, 40.0), (50.0, 200.0), (30.0, 300.0)] {
        let camera = Camera::look_at([150.0, 100.0, 5.0], 260.0, el, az, (640, 480), 850.0);
        let scene = observe(&truth, pose, camera);
        let right = value(&scene, &truth, pose);
        assert!(
            right.score > 0.75,
            "view ({el}, {az}): the truth scores {right:?}"
        );
        assert!(right.recall > 0.8 && right.precision > 0.8, "{right:?}");
        assert!(!right.matches.is_empty());
        for m in &right.matches {
            let len = scene.observed[m.observed].length();
            assert!(m.dual_angle <= (2.0 / scene.camera.focal()).atan() + 4.0 / len);
        }

        let rotated = RigidMotion::on_pad(0.35 + 10f64.to_radians(), centre);
        let shifted = RigidMotion::on_pad(0.35, [centre[0] + 3.0, centre[1], 0.0]);
        let sideways = RigidMotion::on_pad(0.35, [centre[0], centre[1] - 3.0, 0.0]);
        let taller = box_solid(20, 14);
        for (what, s) in [
            ("rotated by 10°", value(&scene, &truth, rotated)),
            ("shifted 3 mm along x", value(&scene, &truth, shifted)),
            ("shifted 3 mm along y", value(&scene, &truth, sideways)),
            ("20×20×14", value(&scene, &taller, pose)),
        ] {
            eprintln!(
                "view ({el}, {az}): truth {:.3}, {what} {:.3}",
                right.score, s.score
            );
            assert!(
                s.score < 0.6 * right.score,
                "view ({el}, {az}): {what} scores {:.3} against the truth's {:.3}",
                s.score,
                right.score
            );
        }
    }
}

#[test]
fn unrelated_segments_lower_only_the_candidates_near_them() {
    let truth = box_solid(20, 10);
    let pose = RigidMotion::on_pad(0.35, [150.0, 100.0, 0.0]);
    let camera = Camera::look_at([150.0, 100.0, 5.0], 260.0, 40.0, 40.0, (640, 480), 850.0);
    let mut scene = observe(&truth, pose, camera);
    let clean = value(&scene, &truth, pose).score;
    // a line far from the box does not count against it
    scene.observed.push(Segment {
        a: [20.0, 20.0],
        b: [120.0, 30.0],
    });
    assert_eq!(value(&scene, &truth, pose).score, clean);
    // a line across the box does
    let mid = scene.camera.project([150.0, 100.0, 10.0]).unwrap();
    scene.observed.push(Segment {
        a: [mid[0] - 30.0, mid[1] + 3.0],
        b: [mid[0] + 30.0, mid[1] - 3.0],
    });
    let cluttered = value(&scene, &truth, pose);
    assert!(cluttered.score < clean && cluttered.precision < 1.0);
    // nothing observed: nothing explained
    let empty = Scene {
        camera: scene.camera.clone(),
        observed: Vec::new(),
    };
    let none = value(&empty, &truth, pose);
    assert_eq!((none.score, none.recall), (0.0, 0.0));
}

#[test]
fn a_non_convex_candidate_is_scored_through_the_z_buffer() {
    let Some(dir) =
        steinitz_testkit::data_dir("a_non_convex_candidate_is_scored_through_the_z_buffer")
    else {
        return;
    };
    let path = dir.join("openscad").join("fig1_box_on_box.off");
    let solid = steinitz_files::load(&path, &steinitz_files::LoadOptions::default())
        .unwrap()
        .solid;
    assert!(!steinitz_vision::visible::is_convex(&solid));
    let pose = RigidMotion::on_pad(0.3, [100.0, 80.0, 0.0]);
    let camera = Camera::look_at([110.0, 100.0, 8.0], 300.0, 35.0, 230.0, (640, 480), 800.0);
    let scene = observe(&solid, pose, camera);
    let right = value(&scene, &solid, pose);
    assert!(right.score > 0.7, "the truth scores {:.3}", right.score);
    let turned = value(
        &scene,
        &solid,
        RigidMotion::on_pad(0.3 + 10f64.to_radians(), [100.0, 80.0, 0.0]),
    );
    let moved = value(&scene, &solid, RigidMotion::on_pad(0.3, [103.0, 80.0, 0.0]));
    eprintln!(
        "box on box: truth {:.3}, turned {:.3}, moved {:.3}",
        right.score, turned.score, moved.score
    );
    assert!(turned.score < 0.6 * right.score && moved.score < 0.6 * right.score);
}
