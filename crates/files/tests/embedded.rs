//! Exact solid files are held to the rule meshes are: a surface that is not
//! embedded is refused, naming two faces of the file and a common point.

use std::path::PathBuf;
use steinitz_files::{load, FileError, LoadOptions};
use steinitz_solid::SolidError;

fn scratch(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "steinitz-files-embedded-{}-{name}",
        std::process::id()
    ));
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A native solid file of axis-aligned cubes `[lo, hi]³`, faces outward.
fn cubes_json(cubes: &[(i64, i64)]) -> String {
    let mut vertices = Vec::new();
    let mut faces = Vec::new();
    for (b, &(lo, hi)) in cubes.iter().enumerate() {
        for i in 0..8 {
            let c = |k: usize| if i >> k & 1 == 1 { hi } else { lo };
            vertices.push(format!("[\"{}\", \"{}\", \"{}\"]", c(0), c(1), c(2)));
        }
        let sides: [([i64; 4], [usize; 4]); 6] = [
            ([0, 0, -1, -lo], [0, 2, 3, 1]),
            ([0, 0, 1, hi], [4, 5, 7, 6]),
            ([0, -1, 0, -lo], [0, 1, 5, 4]),
            ([0, 1, 0, hi], [2, 6, 7, 3]),
            ([-1, 0, 0, -lo], [0, 4, 6, 2]),
            ([1, 0, 0, hi], [1, 3, 7, 5]),
        ];
        for (plane, quad) in sides {
            let l = quad.map(|v| (v + 8 * b).to_string()).join(", ");
            let p = plane.map(|c| c.to_string()).join(", ");
            faces.push(format!("{{ \"plane\": [{p}], \"loops\": [[{l}]] }}"));
        }
    }
    format!(
        "{{ \"format\": \"steinitz-solid\", \"version\": 1, \"vertices\": [{}], \"faces\": [{}] }}",
        vertices.join(", "),
        faces.join(", ")
    )
}

#[test]
fn interpenetrating_cubes_in_a_native_file_are_refused() {
    let dir = scratch("cubes");
    let path = dir.join("two.json");
    std::fs::write(&path, cubes_json(&[(0, 2), (1, 3)])).unwrap();
    match load(&path, &LoadOptions::default()) {
        Err(FileError::Solid {
            source:
                SolidError::NotEmbedded {
                    input: true,
                    shells,
                    ..
                },
            ..
        }) => assert_ne!(shells[0], shells[1]),
        Err(e) => panic!("{e}"),
        Ok(_) => panic!("loaded"),
    }
    let apart = dir.join("apart.json");
    std::fs::write(&apart, cubes_json(&[(0, 1), (2, 3)])).unwrap();
    let loaded = load(&apart, &LoadOptions::default()).unwrap();
    assert_eq!(loaded.solid.shells().len(), 2);
    std::fs::remove_dir_all(&dir).ok();
}
