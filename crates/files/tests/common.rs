//! Shared helpers for the integration tests: where the data is, and every solid file in it.

#![allow(dead_code)]

use std::path::{Path, PathBuf};

/// `../shared/data` beside the repository.
pub fn data_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared/data")
}

/// Every mesh file of the shared data, sorted.
pub fn mesh_files() -> Vec<PathBuf> {
    let mut out = Vec::new();
    for sub in ["convex", "openscad", "mesh"] {
        for e in std::fs::read_dir(data_dir().join(sub)).expect("shared data present") {
            let p = e.unwrap().path();
            if p.extension().and_then(|x| x.to_str()) == Some("off") {
                out.push(p);
            }
        }
    }
    out.sort();
    assert!(
        out.len() >= 134,
        "expected the 134 shared solids, found {}",
        out.len()
    );
    out
}

/// A scratch folder for one test.
pub fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("steinitz-test-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&d).unwrap();
    d
}
