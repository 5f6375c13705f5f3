//! `steinitz rebuild` from an SDR alone: the shared solids with holes, cavities, notches and tunnels come back equal,
//! the JSON report gives the method and the proven number of solutions, `--all` writes every solution, and SDRs the
//! chosen method cannot rebuild are refused with the reason.

mod common;

use common::{arg, run};
use serde_json::Value;

fn text(b: &[u8]) -> String {
    String::from_utf8_lossy(b).to_string()
}

#[test]
fn shared_solids_come_back_from_their_sdr() {
    let data = steinitz_testkit::require_data!("shared_solids_come_back_from_their_sdr");
    let dir = steinitz_testkit::scratch("cli-rebuild-sdr");
    for name in [
        "cavity_box",
        "cone_on_box",
        "fig1_box_on_box",
        "fig5_steps",
        "fig9_notch",
        "genus1_frame",
        "genus2_plate",
        "hole_in_face",
        "lshape",
        "prism_cylinder",
    ] {
        let original = data.join(format!("openscad/{name}.off"));
        let sdr = dir.join(format!("{name}.sdr.json"));
        let back = dir.join(format!("{name}.off"));
        let o = run(&["dual", arg(&original), "-o", arg(&sdr)]);
        assert!(o.status.success(), "{name}: {}", text(&o.stderr));
        let o = run(&["rebuild", arg(&sdr), "-o", arg(&back), "--json"]);
        assert!(o.status.success(), "{name}: {}", text(&o.stderr));
        let v: Value = serde_json::from_slice(&o.stdout).unwrap();
        assert_eq!(v["solutions"], 1, "{name}: {v}");
        assert_eq!(v["solutions_capped"], false, "{name}");
        assert!(v["seconds"].as_f64().unwrap() >= 0.0);
        assert_eq!(v["method"], "thesis", "{name}: {v}");
        let o = run(&["equal", arg(&original), arg(&back)]);
        assert!(o.status.success(), "{name}: {}", text(&o.stdout));
    }
}

#[test]
fn all_writes_every_solution_and_methods_are_named() {
    let root = steinitz_testkit::workspace_root();
    let sdr = root.join("examples/hypercube.sdr.json");
    let dir = steinitz_testkit::scratch("cli-rebuild-all");
    let out = dir.join("h.obj");
    let all = dir.join("solutions");
    let o = run(&[
        "rebuild",
        arg(&sdr),
        "-o",
        arg(&out),
        "--method",
        "solver",
        "--all",
        arg(&all),
        "--json",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    let v: Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(
        (v["method"].as_str(), v["solutions"].as_u64()),
        (Some("solver"), Some(1))
    );
    assert!(all.join("solution_001.obj").is_file() && out.is_file());
    assert!(!all.join("solution_002.obj").exists());
    let o = run(&["rebuild", arg(&sdr), "-o", arg(&out), "--method", "guess"]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn sdrs_without_a_solid_or_beyond_the_method_are_refused() {
    let data =
        steinitz_testkit::require_data!("sdrs_without_a_solid_or_beyond_the_method_are_refused");
    let dir = steinitz_testkit::scratch("cli-rebuild-refused");
    let sdr = dir.join("notch.sdr.json");
    assert!(run(&[
        "dual",
        arg(&data.join("openscad/fig9_notch.off")),
        "-o",
        arg(&sdr)
    ])
    .status
    .success());
    // two faces sharing two edges: the thesis' method orders them along their line
    let o = run(&[
        "rebuild",
        arg(&sdr),
        "-o",
        arg(&dir.join("n.off")),
        "--method",
        "thesis",
    ]);
    assert!(o.status.success(), "{}", text(&o.stderr));
    // claim a second edge between two faces that share one: no solid has that SDR
    let mut v: Value = serde_json::from_str(&std::fs::read_to_string(&sdr).unwrap()).unwrap();
    let arcs = v["arcs"].as_array_mut().unwrap();
    let single = arcs.iter_mut().find(|a| a["edges"] == 1).unwrap();
    single["edges"] = Value::from(2);
    let bad = dir.join("bad.sdr.json");
    std::fs::write(&bad, serde_json::to_string(&v).unwrap()).unwrap();
    let o = run(&[
        "rebuild",
        arg(&bad),
        "-o",
        arg(&dir.join("b.off")),
        "--method",
        "thesis",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("likely vertices for 2 shared edges"),
        "{}",
        text(&o.stderr)
    );
    let o = run(&["rebuild", arg(&bad), "-o", arg(&dir.join("b.off"))]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        text(&o.stderr).contains("no solid has this SDR"),
        "{}",
        text(&o.stderr)
    );
    assert!(!dir.join("b.off").exists());
}
