//! `steinitz` on solids whose surface is not embedded: `info` reports them
//! invalid (exit status 1) with the two faces and a common point; the
//! commands that need a solid refuse them (exit status 2).

mod common;

use common::run;
use serde_json::Value;
use std::path::PathBuf;

/// Two cubes `[0, 2]³` and `[1, 3]³` in one OFF file.
fn crossing_cubes() -> PathBuf {
    let dir = steinitz_testkit::scratch("cli-embedded");
    let mut text = String::from("OFF\n16 12 0\n");
    for (lo, hi) in [(0, 2), (1, 3)] {
        for i in 0..8 {
            let c = |k: usize| if i >> k & 1 == 1 { hi } else { lo };
            text += &format!("{} {} {}\n", c(0), c(1), c(2));
        }
    }
    for b in 0..2 {
        for q in [
            [0, 2, 3, 1],
            [4, 5, 7, 6],
            [0, 1, 5, 4],
            [2, 6, 7, 3],
            [0, 4, 6, 2],
            [1, 3, 7, 5],
        ] {
            let q = q.map(|i| i + 8 * b);
            text += &format!("4 {} {} {} {}\n", q[0], q[1], q[2], q[3]);
        }
    }
    let path = dir.join("crossing.off");
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn crossing_shells_are_reported_and_refused() {
    let path = crossing_cubes();
    let p = path.to_str().unwrap();
    let o = run(&["info", p, "--json"]);
    assert_eq!(o.status.code(), Some(1));
    let v: Value = serde_json::from_str(String::from_utf8_lossy(&o.stdout).trim()).unwrap();
    assert_eq!(v["valid"], Value::Bool(false));
    assert_eq!(v["closed"], Value::Bool(true));
    let e = v["error"].as_str().unwrap();
    assert!(
        e.contains(
            "shells 0 and 1 touch or cross: faces 1 (line 20) and 8 (line 27) meet at (1, 1, 2)"
        ),
        "{e}"
    );
    let o = run(&["info", p]);
    assert_eq!(o.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&o.stdout).contains("not a valid solid"));
    let out = path.with_extension("obj");
    let o = run(&["convert", p, out.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!out.exists());
    assert!(String::from_utf8_lossy(&o.stderr).contains("touch or cross"));
}
