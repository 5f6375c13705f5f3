//! The Khronos glTF validator, run through `validate_glb.mjs` with Node, for
//! the GLB tests of the io and morph crates (included by path from both).

use std::path::Path;
use std::process::Command;

/// Runs the validator script on the files; returns one JSON report per file,
/// or `None` (the skip said for `test`) when Node or the npm package
/// `gltf-validator` under `tools/node` is missing.
pub fn validate(test: &str, files: &[&Path]) -> Option<Vec<serde_json::Value>> {
    if !steinitz_testkit::node_with(test, &["gltf-validator"]) {
        return None;
    }
    // valid from the io and the morph crate alike
    let script = concat!(env!("CARGO_MANIFEST_DIR"), "/../io/tests/validate_glb.mjs");
    let out = Command::new("node")
        .arg(script)
        .args(files)
        .output()
        .unwrap_or_else(|e| panic!("cannot run node: {e}"));
    assert!(
        out.status.success(),
        "validator script failed ({}): {}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    Some(
        String::from_utf8(out.stdout)
            .unwrap()
            .lines()
            .map(|l| serde_json::from_str(l).unwrap())
            .collect(),
    )
}
