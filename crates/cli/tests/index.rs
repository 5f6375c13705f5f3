//! `steinitz index`: folders, skipped files, atomic output, the JSON summary.

mod common;

use common::{arg, code, run, stderr, stdout};
use steinitz_pose::Index;
use steinitz_testkit::{require_data, scratch};

#[test]
fn index_reads_a_folder_skips_bad_files_by_name_and_writes_a_readable_index() {
    let data =
        require_data!("index_reads_a_folder_skips_bad_files_by_name_and_writes_a_readable_index");
    let dir = scratch("cli-index-folder");
    let bad = dir.join("broken.off");
    std::fs::write(&bad, "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n").unwrap();
    let out = dir.join("lib.index");
    let openscad = data.join("openscad");
    let o = run(&[
        "index",
        arg(&openscad),
        arg(&bad),
        "-o",
        arg(&out),
        "--json",
    ]);
    assert_eq!(
        code(&o),
        1,
        "a skipped file shows in the exit status: {}",
        stderr(&o)
    );
    let err = stderr(&o);
    assert!(
        err.contains("warning: skipped ")
            && err.contains("broken.off")
            && err.contains("not a valid solid"),
        "{err}"
    );
    let report: serde_json::Value = serde_json::from_str(stdout(&o).trim()).unwrap();
    let index = Index::read(&out).unwrap();
    let n = std::fs::read_dir(&openscad)
        .unwrap()
        .filter(|e| {
            e.as_ref()
                .unwrap()
                .path()
                .extension()
                .is_some_and(|x| x == "off")
        })
        .count();
    assert_eq!(
        index.models.len(),
        n,
        "every .off of the folder, and no .scad"
    );
    assert_eq!(report["models"], n);
    assert_eq!(report["skipped"][0]["file"], arg(&bad));
    let poses: usize = index.models.iter().map(|m| m.poses.len()).sum();
    assert_eq!(report["poses"], poses);
    let lshape = index.models.iter().find(|m| m.name == "lshape").unwrap();
    assert!(lshape.source.ends_with("lshape.off"));
    for m in &index.models {
        let total: f64 = m.poses.iter().map(|p| p.probability).sum();
        assert!((total - 1.0).abs() < 1e-9, "{}", m.name);
    }
}

#[test]
fn index_text_summary_density_and_min_margin() {
    let dir = scratch("cli-index-options");
    let cube = dir.join("long.off");
    // a 1 × 1 × 20 box: its two ends are marginal at the default minimum margin
    let mut text = String::from("OFF\n8 6 0\n");
    for i in 0..8 {
        text += &format!("{} {} {}\n", i & 1, (i >> 1) & 1, 20 * ((i >> 2) & 1));
    }
    text += "4 0 2 3 1\n4 4 5 7 6\n4 0 1 5 4\n4 2 6 7 3\n4 0 4 6 2\n4 1 3 7 5\n";
    std::fs::write(&cube, text).unwrap();
    let out = dir.join("lib.index");
    let o = run(&["index", arg(&cube), "-o", arg(&out), "--density", "2.5"]);
    assert_eq!(code(&o), 0, "{}", stderr(&o));
    assert_eq!(
        stdout(&o).trim(),
        format!("{}: 1 models, 6 poses (2 marginal)", out.display())
    );
    let index = Index::read(&out).unwrap();
    assert_eq!(
        index.models[0].mass.to_string(),
        steinitz_exact::Rational::from_parts(1.into(), 20u8.into()).to_string()
    );
    let o = run(&["index", arg(&cube), "-o", arg(&out), "--min-margin", "0.01"]);
    assert!(stdout(&o).contains("(0 marginal)"), "{}", stdout(&o));
    let o = run(&["index", arg(&cube), "-o", arg(&out), "--min-margin", "-1"]);
    assert_eq!(code(&o), 2);
}

#[test]
fn index_output_is_atomic_and_checked_first() {
    let dir = scratch("cli-index-atomic");
    let out = dir.join("lib.index");
    std::fs::write(&out, "old").unwrap();
    let bad = dir.join("bad.stl");
    std::fs::write(&bad, "garbage").unwrap();
    // nothing indexable: an error, the old file untouched, no temporary left
    let o = run(&["index", arg(&bad), "-o", arg(&out)]);
    assert_eq!(code(&o), 2);
    assert!(stderr(&o).contains("bad.stl"), "{}", stderr(&o));
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "old");
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
    // an output folder that does not exist is refused before any work
    let o = run(&[
        "index",
        arg(&bad),
        "-o",
        arg(&dir.join("no/such/lib.index")),
    ]);
    assert_eq!(code(&o), 2);
    assert!(!stderr(&o).contains("warning"), "{}", stderr(&o));
}
