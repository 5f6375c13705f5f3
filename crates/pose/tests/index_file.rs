//! Malformed index files give named errors.

use steinitz_pose::{index_solid, Index, IndexError, Options};
use steinitz_solid::primitives::cuboid;

fn small_index() -> String {
    let one = steinitz_exact::Rational::ONE;
    let zero = steinitz_exact::Rational::ZERO;
    let solid = cuboid(
        [zero.clone(), zero.clone(), zero],
        [one.clone(), one.clone(), one],
    )
    .unwrap();
    let mut index = Index::new(0.1);
    index
        .models
        .push(index_solid("cube", "cube.off", &solid, &Options::default()).unwrap());
    index.to_json()
}

#[test]
fn not_json_names_file_line_and_column() {
    let e =
        Index::from_json("{\n  \"format\": \"steinitz-index\",\n  oops", "lib.index").unwrap_err();
    let IndexError::Json { line, .. } = &e else {
        panic!("{e}")
    };
    assert_eq!(*line, 3);
    assert!(
        e.to_string().starts_with("lib.index: line 3, column"),
        "{e}"
    );
}

#[test]
fn other_json_is_not_an_index_and_other_versions_are_refused() {
    let e = Index::from_json("{\"vertices\": []}", "x.json").unwrap_err();
    assert!(matches!(e, IndexError::NotAnIndex { .. }), "{e}");
    assert!(e.to_string().contains("not a steinitz index"), "{e}");
    let text = small_index().replacen("\"version\": 1", "\"version\": 7", 1);
    let e = Index::from_json(&text, "lib.index").unwrap_err();
    assert!(
        matches!(&e, IndexError::Version { found, .. } if found == "7"),
        "{e}"
    );
}

#[test]
fn a_bad_exact_number_names_its_json_path() {
    let text = small_index();
    let bad = text.replacen("\"mass\": \"1/1000\"", "\"mass\": \"1/0\"", 1);
    assert_ne!(bad, text, "the fixture has the mass 1/1000");
    let e = Index::from_json(&bad, "lib.index").unwrap_err();
    let IndexError::Json { path, reason, .. } = &e else {
        panic!("{e}")
    };
    assert_eq!(path, "models[0].mass");
    assert!(
        reason.contains("\"1/0\" is not an exact number"),
        "{reason}"
    );
    let bad = text.replacen("\"plane\": [\n", "\"plane\": [\n  \"x\",\n", 1);
    let e = Index::from_json(&bad, "lib.index").unwrap_err();
    assert!(
        matches!(&e, IndexError::Json { path, .. } if path == "models[0].poses[0].plane"),
        "{e}"
    );
    let bad = text.replacen("\"symmetry\": 4", "\"symmetry\": 4, \"extra\": 1", 1);
    let e = Index::from_json(&bad, "lib.index").unwrap_err();
    assert!(e.to_string().contains("unknown field `extra`"), "{e}");
}

#[test]
fn a_missing_file_is_named() {
    let e = Index::read(std::path::Path::new("/nonexistent/lib.index")).unwrap_err();
    assert!(matches!(e, IndexError::Read { .. }));
    assert!(e.to_string().starts_with("/nonexistent/lib.index: "), "{e}");
}
