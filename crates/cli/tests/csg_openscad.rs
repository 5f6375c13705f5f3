//! Every shared OpenSCAD model through `steinitz csg` matches OpenSCAD's own
//! render of it (the `.off` beside each `.scad`, written by OpenSCAD
//! 2021.01): shells, genus per shell, and the volume — exactly where the render's
//! coordinates are integers, else to what its 6 printed digits allow.

mod common;

use common::{arg, run_ok, stdout};
use serde_json::Value;

fn json(o: &std::process::Output) -> Value {
    serde_json::from_str(&stdout(o)).unwrap_or_else(|e| panic!("{e}: {}", stdout(o)))
}

fn sorted(v: &Value) -> Vec<i64> {
    let mut g: Vec<i64> = v
        .as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_i64().unwrap())
        .collect();
    g.sort_unstable();
    g
}

#[test]
fn shared_models_match_openscad_renders() {
    let _data = steinitz_testkit::require_data!("shared_models_match_openscad_renders");
    let dir = steinitz_testkit::scratch("cli-csg-openscad");
    let models = steinitz_testkit::data_files("openscad", "scad");
    assert!(models.len() >= 10);
    for scad in &models {
        let render = scad.with_extension("off");
        let out = dir.join(scad.with_extension("json").file_name().unwrap());
        let ours = json(&run_ok(&["csg", arg(scad), "-o", arg(&out), "--json"]));
        let theirs = json(&run_ok(&["info", arg(&render), "--json"]));
        let name = scad.display();
        assert_eq!(ours["shells"], theirs["shells"], "{name}");
        assert_eq!(sorted(&ours["genus"]), sorted(&theirs["genus"]), "{name}");
        let info = json(&run_ok(&["info", arg(&out), "--json"]));
        let text = std::fs::read_to_string(&render).unwrap();
        if text.lines().skip(1).all(|l| !l.contains('.')) {
            // integer coordinates: OpenSCAD's render is exact, and so must the volume be
            assert_eq!(info["volume"], theirs["volume"], "{name}");
        } else {
            // the render prints 6 significant digits (%g), which moves each coordinate by up
            // to 5e-6 of itself: the volume agrees to that, not to 1e-6
            let (ours_v, theirs_v) = (
                info["volume_approx"].as_f64().unwrap(),
                theirs["volume_approx"].as_f64().unwrap(),
            );
            assert!(
                (ours_v - theirs_v).abs() <= 2e-5 * theirs_v.abs(),
                "{name}: volume {ours_v} vs OpenSCAD's {theirs_v}"
            );
        }
    }
}
