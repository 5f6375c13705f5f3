//! `steinitz simulate tactile` and `steinitz recognize`: the round trip from an index to the right object, and
//! bad tactile files refused with exit code 2 and the file named.

mod common;

use common::{arg, code, run, run_ok, stderr, stdout};
use std::path::{Path, PathBuf};
use steinitz_pose::Index;
use steinitz_tactile::{read_image, write_image};
use steinitz_testkit::{require_data, scratch};

/// A 2 × 2 8-bit grayscale PNG (not a tactile image, which is 16-bit).
const EIGHT_BIT_PNG: &[u8] = &[
    0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a, 0x00, 0x00, 0x00, 0x0d, 0x49, 0x48, 0x44, 0x52,
    0x00, 0x00, 0x00, 0x02, 0x00, 0x00, 0x00, 0x02, 0x08, 0x00, 0x00, 0x00, 0x00, 0x57, 0xdd, 0x52,
    0xf8, 0x00, 0x00, 0x00, 0x0b, 0x49, 0x44, 0x41, 0x54, 0x78, 0x9c, 0x63, 0x60, 0x00, 0x01, 0x00,
    0x00, 0x06, 0x00, 0x01, 0xfe, 0x8c, 0x67, 0xc8, 0x00, 0x00, 0x00, 0x00, 0x49, 0x45, 0x4e, 0x44,
    0xae, 0x42, 0x60, 0x82,
];

/// Indexes the OpenSCAD solids into `dir/lib.index`.
fn library(data: &Path, dir: &Path) -> PathBuf {
    let lib = dir.join("lib.index");
    run_ok(&["index", arg(&data.join("openscad")), "-o", arg(&lib)]);
    lib
}

/// Simulates `object` pose `pose` at (x, y, θ) into `dir/NAME.png`.
fn simulated(
    lib: &Path,
    dir: &Path,
    name: &str,
    object: &str,
    pose: &str,
    at: [&str; 3],
) -> PathBuf {
    let png = dir.join(format!("{name}.png"));
    let o = run_ok(&[
        "simulate",
        "tactile",
        "--index",
        arg(lib),
        "--object",
        object,
        "--pose",
        pose,
        "--x",
        at[0],
        "--y",
        at[1],
        "--theta",
        at[2],
        "-o",
        arg(&png),
    ]);
    assert!(stdout(&o).contains(object), "{}", stdout(&o));
    png
}

/// `recognize --json` on `png` and its sidecar.
fn recognized(lib: &Path, png: &Path) -> serde_json::Value {
    let o = run_ok(&[
        "recognize",
        "--index",
        arg(lib),
        "--tactile",
        arg(png),
        "--sensor",
        arg(&png.with_extension("json")),
        "--top",
        "10",
        "--json",
    ]);
    serde_json::from_str(stdout(&o).trim()).unwrap()
}

#[test]
fn index_simulate_recognize_gives_the_right_object_first_where_it_lies() {
    let data = require_data!("index_simulate_recognize_gives_the_right_object_first_where_it_lies");
    let dir = scratch("cli-recognize-round-trip");
    let lib = library(&data, &dir);
    let index = Index::read(&lib).unwrap();
    for (object, pose) in [
        ("genus2_plate", 0usize),
        ("fig5_steps", 1),
        ("cavity_box", 0),
    ] {
        let png = simulated(
            &lib,
            &dir,
            object,
            object,
            &pose.to_string(),
            ["61.5", "66", "-40"],
        );
        assert!(
            png.with_extension("json").is_file(),
            "the sidecar is written beside the image"
        );
        let report = recognized(&lib, &png);
        let first = &report["candidates"][0];
        assert_eq!(first["object"], object, "{report}");
        // congruent poses (a plate standing on either end) share the confidence
        let own: f64 = report["candidates"]
            .as_array()
            .unwrap()
            .iter()
            .filter(|c| c["object"] == object)
            .map(|c| c["confidence"].as_f64().unwrap())
            .sum();
        assert!(own > 0.9 && own <= 1.0 + 1e-9, "{report}");
        // x_pad = rotation · x_model + translation_mm puts the centroid over (61.5, 66) at its height
        let model = index.models.iter().find(|m| m.name == object).unwrap();
        let g = model
            .centroid
            .each_ref()
            .map(steinitz_exact::number::rational_to_f64);
        let r: Vec<Vec<f64>> = serde_json::from_value(first["rotation"].clone()).unwrap();
        let t: Vec<f64> = serde_json::from_value(first["translation_mm"].clone()).unwrap();
        let p: Vec<f64> = (0..3)
            .map(|i| (0..3).map(|j| r[i][j] * g[j]).sum::<f64>() + t[i])
            .collect();
        let height = model.poses[first["pose"].as_u64().unwrap() as usize].height;
        assert!(
            (p[0] - 61.5).abs() < 0.5 && (p[1] - 66.0).abs() < 0.5 && (p[2] - height).abs() < 0.5,
            "{object}: the centroid goes to {p:?}"
        );
    }
}

#[test]
fn bad_tactile_files_and_pads_are_refused_naming_the_file_or_flagged() {
    let data = require_data!("bad_tactile_files_and_pads_are_refused_naming_the_file_or_flagged");
    let dir = scratch("cli-recognize-bad");
    let lib = library(&data, &dir);
    let png = simulated(&lib, &dir, "good", "lshape", "0", ["64", "64", "0"]);
    let sidecar = png.with_extension("json");
    let refuse = |png: &Path, sidecar: &Path, names: &Path, why: &str| {
        let o = run(&[
            "recognize",
            "--index",
            arg(&lib),
            "--tactile",
            arg(png),
            "--sensor",
            arg(sidecar),
        ]);
        let err = stderr(&o);
        assert_eq!(code(&o), 2, "{why}: {err}");
        assert!(
            err.contains(arg(names)) && err.contains(why),
            "{why}: {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
    };
    // a sidecar whose grid disagrees with the PNG
    let wrong = dir.join("wrong.json");
    let text = std::fs::read_to_string(&sidecar).unwrap();
    std::fs::write(
        &wrong,
        text.replace("\"rows\":64", "\"rows\":32")
            .replace("\"rows\": 64", "\"rows\": 32"),
    )
    .unwrap();
    assert_ne!(
        std::fs::read_to_string(&wrong).unwrap(),
        text,
        "the sidecar names its rows"
    );
    refuse(
        &png,
        &wrong,
        &png,
        "sidecar's sensor has 64 columns × 32 rows",
    );
    // an 8-bit PNG
    let eight = dir.join("eight.png");
    std::fs::write(&eight, EIGHT_BIT_PNG).unwrap();
    refuse(&eight, &sidecar, &eight, "16-bit grayscale");
    // an empty pad
    let image = read_image(&png).unwrap();
    let mut empty = image.clone();
    empty.counts.iter_mut().for_each(|c| *c = 0);
    empty.force_plate = None;
    let empty_png = dir.join("empty.png");
    write_image(&empty_png, &empty).unwrap();
    refuse(
        &empty_png,
        &empty_png.with_extension("json"),
        &empty_png,
        "the pad is empty",
    );
    // saturated taxels: flagged, confidence at most a half
    let mut saturated = image.clone();
    let max = saturated.sensor.max_count();
    let hot = saturated.counts.iter().position(|&c| c > 0).unwrap();
    saturated.counts[hot] = max;
    let sat_png = dir.join("saturated.png");
    write_image(&sat_png, &saturated).unwrap();
    let report = recognized(&lib, &sat_png);
    assert!(
        report["flags"]
            .as_array()
            .unwrap()
            .contains(&"saturated".into()),
        "{report}"
    );
    assert!(
        report["candidates"][0]["confidence"].as_f64().unwrap() <= 0.5,
        "{report}"
    );
    // two objects: flagged, and no candidate explains both with confidence
    let other = simulated(&lib, &dir, "other", "genus2_plate", "0", ["90", "90", "15"]);
    let mut two = image.clone();
    let second = read_image(&other).unwrap();
    for (c, d) in two.counts.iter_mut().zip(&second.counts) {
        *c = c.saturating_add(*d).min(max);
    }
    two.force_plate = None;
    let two_png = dir.join("two.png");
    write_image(&two_png, &two).unwrap();
    let report = recognized(&lib, &two_png);
    assert!(
        report["flags"]
            .as_array()
            .unwrap()
            .contains(&"several_components".into()),
        "{report}"
    );
    assert!(
        report["candidates"][0]["confidence"].as_f64().unwrap() < 0.9,
        "{report}"
    );
}
