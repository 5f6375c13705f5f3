//! `steinitz transform` of SDR and ASDR files: moved from the dual points in the file's own frame, the result is
//! what `transform` of the solid followed by `dual` in that frame gives; SDRs no method rebuilds move too; a motion
//! that puts a face plane through the frame's origin is refused naming the face; other outputs rebuild.

mod common;

use common::{arg, run};
use serde_json::Value;
use std::path::{Path, PathBuf};
use std::process::Output;

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).to_string()
}

fn ok(args: &[&str]) -> Output {
    let o = run(args);
    assert!(o.status.success(), "{args:?}: {}", text(&o.stderr));
    o
}

fn json(p: &Path) -> Value {
    serde_json::from_slice(&std::fs::read(p).unwrap()).unwrap()
}

/// The `origin` of an SDR or ASDR file, as `x,y,z` for `--origin`.
fn origin_of(p: &Path) -> String {
    json(p)["origin"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap().to_string())
        .collect::<Vec<_>>()
        .join(",")
}

/// The motions tried: a turn by a rational quaternion with a translation, a mirror with a turn, a scaling, and a
/// rotation by degrees (replaced by the nearest rational rotation).
const MOTIONS: [&[&str]; 4] = [
    &["--quaternion", "1,2,-1,3", "--translate", "3/2,-7/3,5"],
    &["--scale", "-3/2", "--quaternion", "2,0,1,0"],
    &["--scale", "5/7", "--translate", "0,1/9,-2"],
    &["--rotate", "1,1,0,30", "--translate", "-1,0,0"],
];

#[test]
fn moved_duals_equal_the_dual_of_the_moved_solid() {
    let data = steinitz_testkit::require_data!("moved_duals_equal_the_dual_of_the_moved_solid");
    let dir = steinitz_testkit::scratch("cli-transform-sdr");
    let (mut refused, mut compared) = (0, 0);
    for name in [
        "convex/cube.off",
        "convex/icosahedron.off",
        "openscad/fig9_notch.off",
        "openscad/genus1_frame.off",
        "openscad/hole_in_face.off",
        "openscad/cavity_box.off",
    ] {
        let solid = data.join(name);
        let stem = Path::new(name).file_stem().unwrap().to_str().unwrap();
        for (k, motion) in MOTIONS.iter().enumerate() {
            for kind in ["sdr", "asdr"] {
                let file =
                    |what: &str| -> PathBuf { dir.join(format!("{stem}-{k}-{what}.{kind}.json")) };
                let (dual, direct, via_solid) = (file("in"), file("moved"), file("via-solid"));
                let moved_solid = dir.join(format!("{stem}-{k}-moved.json"));
                ok(&["dual", arg(&solid), "-o", arg(&dual)]);
                let mut args = vec!["transform", arg(&dual), "-o", arg(&direct)];
                args.extend_from_slice(motion);
                let moved = run(&args);
                let mut args = vec!["transform", arg(&solid), "-o", arg(&moved_solid)];
                args.extend_from_slice(motion);
                ok(&args);
                let origin = origin_of(&dual);
                let o = run(&[
                    "dual",
                    arg(&moved_solid),
                    "--origin",
                    &origin,
                    "-o",
                    arg(&via_solid),
                ]);
                if !moved.status.success() {
                    // a face plane moved through the frame's origin: the moved solid has no dual in that frame
                    let (why, also) = (text(&moved.stderr), text(&o.stderr));
                    assert_eq!(moved.status.code(), Some(2), "{why}");
                    let face = why
                        .split("plane of face ")
                        .nth(1)
                        .unwrap()
                        .split(' ')
                        .next()
                        .unwrap();
                    assert!(
                        also.contains(&format!("plane of face {face};")),
                        "{why} / {also}"
                    );
                    refused += 1;
                    continue;
                }
                assert!(o.status.success(), "{}", text(&o.stderr));
                assert!(
                    text(&moved.stderr).contains("input's frame"),
                    "{}",
                    text(&moved.stderr)
                );
                let (a, b) = (json(&direct), json(&via_solid));
                if kind == "asdr" && motion.contains(&"-3/2") {
                    // a mirror's ASDR may start vertex cycles elsewhere: compare what it holds
                    assert_eq!(a["faces"], b["faces"], "{name} {motion:?}");
                    let rebuilt = dir.join(format!("{stem}-{k}-rebuilt.json"));
                    ok(&["rebuild", arg(&direct), "-o", arg(&rebuilt)]);
                    ok(&["equal", arg(&rebuilt), arg(&moved_solid)]);
                } else {
                    assert_eq!(a, b, "{name} {kind} {motion:?}");
                }
                assert_eq!(origin_of(&direct), origin, "{name}: the frame stays");
                compared += 1;
            }
        }
    }
    // the motions were chosen so that most solids move and a few meet the origin
    assert!(
        compared >= 40 && refused >= 1,
        "{compared} compared, {refused} refused"
    );
}

#[test]
fn an_sdr_no_method_rebuilds_is_moved() {
    let data = steinitz_testkit::require_data!("an_sdr_no_method_rebuilds_is_moved");
    let dir = steinitz_testkit::scratch("cli-transform-unbuildable");
    let full = dir.join("cube.sdr.json");
    ok(&["dual", arg(&data.join("convex/cube.off")), "-o", arg(&full)]);
    // the cube without one of its arcs: valid as a document, the SDR of no solid
    let mut v = json(&full);
    v["arcs"].as_array_mut().unwrap().remove(0);
    let broken = dir.join("broken.sdr.json");
    std::fs::write(&broken, serde_json::to_string_pretty(&v).unwrap()).unwrap();
    let o = run(&["rebuild", arg(&broken), "-o", arg(&dir.join("no.json"))]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o.stderr));
    let motion = ["--quaternion", "3,1,0,2", "--translate", "1/3,1/5,-1/7"];
    let moved_broken = dir.join("moved-broken.sdr.json");
    let mut args = vec!["transform", arg(&broken), "-o", arg(&moved_broken)];
    args.extend_from_slice(&motion);
    ok(&args);
    let moved_full = dir.join("moved-full.sdr.json");
    let mut args = vec!["transform", arg(&full), "-o", arg(&moved_full)];
    args.extend_from_slice(&motion);
    ok(&args);
    // the same dual points as the moved cube, the same (incomplete) arcs as the input
    let (a, b) = (json(&moved_broken), json(&moved_full));
    assert_eq!(a["faces"], b["faces"]);
    assert_eq!(a["arcs"], v["arcs"]);
    assert_ne!(a["faces"], v["faces"], "the motion moved the faces");
}

#[test]
fn a_face_plane_through_the_origin_is_refused_naming_the_face() {
    let data = steinitz_testkit::require_data!(
        "a_face_plane_through_the_origin_is_refused_naming_the_face"
    );
    let dir = steinitz_testkit::scratch("cli-transform-origin");
    for kind in ["sdr", "asdr"] {
        let dual = dir.join(format!("cube.{kind}.json"));
        ok(&["dual", arg(&data.join("convex/cube.off")), "-o", arg(&dual)]);
        let v = json(&dual);
        // the face plane A x + B y + C z = D (frame coordinates) moved by −D / A along x passes through the origin
        let face = 3;
        let plane = v["faces"][face]["plane"].as_array().unwrap().clone();
        let c: Vec<i64> = plane.iter().map(|x| x.as_i64().unwrap()).collect();
        let axis = (0..3).find(|&i| c[i] != 0).unwrap();
        let mut shift = vec!["0".to_string(); 3];
        shift[axis] = format!("{}/{}", -c[3], c[axis]);
        let shift = shift.join(",");
        let out = dir.join(format!("moved.{kind}.json"));
        let o = run(&[
            "transform",
            arg(&dual),
            "-o",
            arg(&out),
            "--translate",
            &shift,
        ]);
        let err = text(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{err}");
        assert!(err.contains(&format!("face {face}")), "{err}");
        assert!(err.contains("origin") && err.contains("--origin"), "{err}");
        assert_eq!(
            err.matches(arg(&dual)).count(),
            1,
            "the file is named once: {err}"
        );
        assert!(!err.contains("panicked"), "{err}");
        assert!(!out.exists(), "nothing written");
    }
}

#[test]
fn dual_inputs_written_as_solids_are_rebuilt_and_moved() {
    let data =
        steinitz_testkit::require_data!("dual_inputs_written_as_solids_are_rebuilt_and_moved");
    let dir = steinitz_testkit::scratch("cli-transform-rebuilt");
    let solid = data.join("openscad/lshape.off");
    let motion = ["--quaternion", "1,2,-1,3", "--translate", "3/2,-7/3,5"];
    let moved = dir.join("moved.json");
    let mut args = vec!["transform", arg(&solid), "-o", arg(&moved)];
    args.extend_from_slice(&motion);
    ok(&args);
    for kind in ["sdr", "asdr"] {
        let dual = dir.join(format!("l.{kind}.json"));
        ok(&["dual", arg(&solid), "-o", arg(&dual)]);
        let out = dir.join(format!("moved-{kind}.off"));
        let mut args = vec!["transform", arg(&dual), "-o", arg(&out)];
        args.extend_from_slice(&motion);
        ok(&args);
        let exact = dir.join(format!("moved-{kind}.json"));
        let mut args = vec!["transform", arg(&dual), "-o", arg(&exact)];
        args.extend_from_slice(&motion);
        ok(&args);
        ok(&["equal", arg(&exact), arg(&moved)]);
    }
}
