//! The Khronos glTF validator, run through `validate_glb.mjs` with Node, for
//! the GLB tests of the io and morph crates (included by path from both).

use std::path::Path;
use std::process::Command;

/// Runs the validator script on the files; returns one JSON report per file.
pub fn validate(files: &[&Path]) -> Vec<serde_json::Value> {
    // valid from the io and the morph crate alike
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/../io/tests/validate_glb.mjs");
    let install =
        "install it with `npm install --prefix tools/node gltf-validator` from the repository root";
    let out = Command::new("node")
        .arg(script)
        .args(files)
        .output()
        .unwrap_or_else(|e| panic!("cannot run node ({e}): install Node.js, then {install}"));
    assert!(
        out.status.success(),
        "validator script failed ({}): {}\n{install}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect()
}
