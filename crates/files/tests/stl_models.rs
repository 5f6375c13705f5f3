//! The npm corpus `stl-models` (0.12.0: polytopes, miscellaneous files,
//! broken files and two larger objects, in ASCII and binary STL), installed
//! by `tools/test.sh` with `npm install --prefix tools/node stl-models`.
//! Every file is loaded through `steinitz_files::load` and gives exactly
//! what is written here: a solid (its counts and exact volume), a mesh that
//! is read but is not a closed solid (and the reason it is not), or a clear
//! error; with the warnings expected for harmless damage.
//!
//! Skipped with a message when the corpus is not installed; under
//! `STEINITZ_TEST_ALL=1` its absence fails the test.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use steinitz_exact::number::rational_to_string;
use steinitz_files::{load, read_mesh, FileError, LoadOptions};
use steinitz_io::ReadWarningKind;

/// What a file of the corpus must give.
enum Expect {
    /// A valid solid: vertices, faces (coplanar triangles merged) and the
    /// exact volume.
    Solid(usize, usize, &'static str),
    /// Read as a mesh of so many vertices and faces, but not a closed
    /// solid: `load` refuses it with this reason.
    Mesh(usize, usize, &'static str),
    /// Not read: the error ends with this text.
    Refused(&'static str),
}

use Expect::{Mesh, Refused, Solid};

/// One file of the corpus (path under the package), what it gives, and the
/// warnings it is read with.
type Row = (&'static str, Expect, Vec<ReadWarningKind>);

/// A tetrahedron of volume 1/6.
fn tet() -> Expect {
    Solid(4, 4, "1/6")
}

const OPEN: &str = "open surface";

/// Polytopes: all solids but the single triangle.
fn polytopes() -> Vec<Row> {
    let none = Vec::new;
    vec![
        ("polytopes/cube.ascii.stl", Solid(8, 6, "8"), none()),
        ("polytopes/cube.bin.stl", Solid(8, 6, "8"), none()),
        (
            "polytopes/cubeLarge.ascii.stl",
            Solid(8, 6, "1000000"),
            none(),
        ),
        ("polytopes/tetrahedron.ascii.stl", tet(), none()),
        ("polytopes/tetrahedron.bin.stl", tet(), none()),
        ("polytopes/tetrahedron.min.ascii.stl", tet(), none()),
        (
            "polytopes/tetrahedronIrregular.ascii.stl",
            Solid(4, 4, "1"),
            vec![ReadWarningKind::StlEndsolidName {
                solid: "tetrahedron irregular".into(),
                endsolid: "tetrahedron".into(),
            }],
        ),
        (
            "polytopes/tetrahedronIrregular.bin.stl",
            Solid(4, 4, "1"),
            none(),
        ),
        ("polytopes/tetrahedronMinusZero.bin.stl", tet(), none()),
        ("polytopes/triangle.ascii.stl", Mesh(3, 1, OPEN), none()),
        ("polytopes/triangle.bin.stl", Mesh(3, 1, OPEN), none()),
        ("polytopes/unitCube.ascii.stl", Solid(8, 6, "1"), none()),
        ("polytopes/unitCube.binary.stl", Solid(8, 6, "1"), none()),
    ]
}

/// Miscellaneous files: a solid without facets, names of several words, no
/// name; and the binary file damaged by a conversion to text.
fn misc() -> Vec<Row> {
    let none = Vec::new;
    vec![
        ("misc/faceless.ascii.stl", Mesh(0, 0, "the input has no faces"), none()),
        ("misc/multiWordName.ascii.stl", tet(), none()),
        // This copy went through a conversion to UTF-8 text: every byte
        // 0x80..0xff of its floats became EF BF BD (24 times, hence its
        // 49 bytes too many with the newline at its end). Read as if the
        // extra bytes trailed the records, its coordinates would be
        // garbage (1e28 and subnormals); it is refused instead.
        (
            "misc/multiWordName.bin.stl",
            Refused("byte 85: the binary data was damaged by a conversion to text: the UTF-8 replacement character (bytes EF BF BD) stands where bytes were lost, so its numbers cannot be recovered"),
            none(),
        ),
        ("misc/namelessSolid.ascii.stl", tet(), none()),
    ]
}

/// Broken files: clear errors where geometry is missing, warnings where
/// nothing is lost.
fn broken() -> Vec<Row> {
    let none = Vec::new;
    vec![
        ("broken/empty.stl", Refused("file is empty"), none()),
        // its 4-corner facet, read as one polygon, is not planar; its fan repeats the face y = 0, which the
        // repair drops as a duplicate, leaving the tetrahedron (`--strict` refuses it)
        (
            "broken/fourVertices.ascii.stl",
            tet(),
            vec![ReadWarningKind::StlPolygonFacet { corners: 4 }],
        ),
        (
            "broken/incorrectFaceCounter.bin.stl",
            Refused("triangle 5 (byte 284): binary STL declares 66 triangles but holds 4"),
            none(),
        ),
        (
            "broken/missingEndsolid.ascii.stl",
            tet(),
            vec![ReadWarningKind::StlMissingEndsolid],
        ),
        ("broken/missingFace.ascii.stl", Mesh(4, 3, OPEN), none()),
        (
            "broken/missingNormal.ascii.stl",
            tet(),
            vec![ReadWarningKind::StlMissingNormal],
        ),
        (
            "broken/notANumberNormal.ascii.stl",
            tet(),
            vec![ReadWarningKind::StlNormalNotANumber {
                written: "NaN NaN NaN".into(),
            }],
        ),
        // a quadrilateral facet with a vertex on the edge of its neighbour
        (
            "broken/quad.ascii.stl",
            Mesh(5, 4, OPEN),
            vec![ReadWarningKind::StlPolygonFacet { corners: 4 }],
        ),
        ("broken/singleFace.ascii.stl", Mesh(3, 1, OPEN), none()),
        (
            "broken/solidNameMismatch.ascii.stl",
            tet(),
            vec![ReadWarningKind::StlEndsolidName {
                solid: "tetrahedron".into(),
                endsolid: "anything but tetrahedron".into(),
            }],
        ),
        (
            "broken/twoVertices.ascii.stl",
            Refused(":6: face has 2 vertices, at least 3 are needed"),
            none(),
        ),
        (
            "broken/wrongHeader.bin.stl",
            Solid(8, 6, "1000000"),
            vec![ReadWarningKind::StlBinaryWithSolidHeader],
        ),
        (
            "broken/wrongNormal.ascii.stl",
            tet(),
            vec![ReadWarningKind::StlNormalAgainstVertexOrder],
        ),
        // zero normals mean "not given" (common practice): nothing to say
        ("broken/wrongNormals.ascii.stl", tet(), none()),
    ]
}

/// Objects: the gear wheel is a solid; the Stanford bunny has holes.
fn objects() -> Vec<Row> {
    let none = Vec::new;
    vec![
        (
            "objects/gearwheel.ascii.stl",
            Solid(1222, 1120, "11153296279548409512279577235936213781265745783616150709/1250000000000000000000000000000000000000000000000000"),
            none(),
        ),
        (
            "objects/gearwheel.bin.stl",
            Solid(1222, 1120, "3569054644687171735129462324276253479920449805022255663/400000000000000000000000000000000000000000000000000"),
            none(),
        ),
        ("objects/bunny.ascii.stl", Mesh(34834, 69451, OPEN), none()),
        ("objects/bunny.bin.stl", Mesh(34834, 69451, OPEN), none()),
    ]
}

/// The corpus folder, or `None` after the skip was said.
fn corpus(test: &str) -> Option<PathBuf> {
    let root = steinitz_testkit::workspace_root().join("tools/node/node_modules/stl-models");
    if root.join("package.json").is_file() {
        Some(root)
    } else {
        steinitz_testkit::skip(
            test,
            "the npm package stl-models under tools/node (npm install --prefix tools/node stl-models)",
        );
        None
    }
}

/// Every `.stl` file under `root`, as paths relative to it.
fn stl_files(root: &Path) -> BTreeSet<String> {
    let mut out = BTreeSet::new();
    for sub in std::fs::read_dir(root).unwrap() {
        let sub = sub.unwrap().path();
        if !sub.is_dir() {
            continue;
        }
        for f in std::fs::read_dir(&sub).unwrap() {
            let f = f.unwrap().path();
            if f.extension().is_some_and(|x| x == "stl") {
                let rel = f.strip_prefix(root).unwrap();
                out.insert(rel.to_string_lossy().replace('\\', "/"));
            }
        }
    }
    out
}

#[test]
fn every_file_of_the_stl_models_corpus_gives_what_is_expected() {
    let Some(root) = corpus("every_file_of_the_stl_models_corpus_gives_what_is_expected") else {
        return;
    };
    let table: Vec<Row> = [polytopes(), misc(), broken(), objects()]
        .into_iter()
        .flatten()
        .collect();
    let listed: BTreeSet<String> = table.iter().map(|(p, _, _)| p.to_string()).collect();
    assert_eq!(stl_files(&root), listed, "the corpus holds other files");
    let opts = LoadOptions::default();
    for (rel, expect, warnings) in &table {
        let path = root.join(rel);
        let file = path.display().to_string();
        let kinds = |w: &[steinitz_io::ReadWarning]| -> Vec<ReadWarningKind> {
            for x in w {
                let s = x.to_string();
                assert!(s.starts_with(&file), "{s}");
                assert_eq!(s.matches(&file).count(), 1, "{s}");
            }
            w.iter().map(|x| x.kind.clone()).collect()
        };
        match expect {
            Solid(v, f, volume) => {
                let l = load(&path, &opts).unwrap_or_else(|e| panic!("{rel}: {e}"));
                let got = (l.solid.vertices().len(), l.solid.faces().len());
                assert_eq!(got, (*v, *f), "{rel}");
                let m = steinitz_solid::measure::measures(&l.solid);
                assert_eq!(rational_to_string(&m.volume), *volume, "{rel}");
                assert_eq!(&kinds(&l.warnings), warnings, "{rel}");
            }
            Mesh(v, f, reason) => {
                let raw = read_mesh(&path).unwrap_or_else(|e| panic!("{rel}: {e}"));
                assert_eq!((raw.positions.len(), raw.faces.len()), (*v, *f), "{rel}");
                assert_eq!(&kinds(&raw.warnings), warnings, "{rel}");
                match load(&path, &opts) {
                    Err(e @ FileError::Solid { .. }) => {
                        let s = e.to_string();
                        assert!(
                            s.starts_with(&format!("{file}: not a valid solid: ")),
                            "{rel}: {s}"
                        );
                        assert!(s.contains(reason), "{rel}: {s}");
                        assert!(!s.contains("line 0"), "{rel}: {s}");
                    }
                    Err(e) => panic!("{rel}: not a solid error: {e}"),
                    Ok(_) => panic!("{rel}: loaded as a solid"),
                }
            }
            Refused(reason) => {
                let Err(e) = load(&path, &opts) else {
                    panic!("{rel}: loaded")
                };
                assert!(matches!(e, FileError::Read(_)), "{rel}: {e}");
                let s = e.to_string();
                assert!(s.starts_with(&file) && s.ends_with(reason), "{rel}: {s}");
                assert_eq!(s.matches(&file).count(), 1, "{rel}: {s}");
            }
        }
    }
}
