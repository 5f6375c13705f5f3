//! The exact convex hull of every shared solid's vertices: every vertex on
//! or inside every hull face; a convex solid is its own hull; the volumes
//! agree with trimesh's (qhull) where it is installed.

use std::path::Path;
use steinitz_exact::number::rational_to_f64;
use steinitz_exact::predicates::{side_sign, Sign};
use steinitz_files::{load, LoadOptions};
use steinitz_solid::hull::convex_hull;
use steinitz_solid::measure::volume;

fn hull_of(path: &Path) -> (steinitz_solid::Solid, steinitz_solid::Solid) {
    let solid = load(path, &LoadOptions::default())
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
        .solid;
    let hull = convex_hull(solid.vertices()).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    (solid, hull)
}

#[test]
fn every_shared_solid_lies_in_its_hull() {
    let _data = steinitz_testkit::require_data!("every_shared_solid_lies_in_its_hull");
    let files = steinitz_testkit::solid_files();
    assert!(files.len() > 100);
    for path in &files {
        let (solid, hull) = hull_of(path);
        for f in hull.faces() {
            for v in solid.vertices() {
                assert_ne!(side_sign(&f.plane, v), Sign::Positive, "{}", path.display());
            }
        }
        for v in hull.vertices() {
            assert!(solid.vertices().contains(v), "{}", path.display());
        }
        if path.parent().and_then(|p| p.file_name()) == Some("convex".as_ref()) {
            let name = path.display();
            assert_eq!(hull.vertices().len(), solid.vertices().len(), "{name}");
            assert_eq!(hull.faces().len(), solid.faces().len(), "{name}");
            assert_eq!(volume(&hull), volume(&solid), "{name}");
        } else {
            assert!(volume(&hull) >= volume(&solid), "{}", path.display());
        }
    }
}

#[test]
fn hull_volumes_agree_with_trimesh() {
    let data = steinitz_testkit::require_data!("hull_volumes_agree_with_trimesh");
    if !steinitz_testkit::python_with("hull_volumes_agree_with_trimesh", &["trimesh", "scipy"]) {
        return;
    }
    let files: Vec<_> = steinitz_testkit::solid_files()
        .into_iter()
        .filter(|p| !p.starts_with(data.join("convex")))
        .collect();
    let script = "import sys, trimesh\nfor p in sys.argv[1:]:\n    m = trimesh.load(p, process=False)\n    print(repr(float(m.convex_hull.volume)))\n";
    let out = std::process::Command::new("python3")
        .arg("-c")
        .arg(script)
        .args(&files)
        .output()
        .expect("python3 runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let volumes: Vec<f64> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| l.parse().unwrap())
        .collect();
    assert_eq!(volumes.len(), files.len());
    for (path, theirs) in files.iter().zip(volumes) {
        let ours = rational_to_f64(&volume(&hull_of(path).1));
        assert!(
            (ours - theirs).abs() <= 1e-9 * theirs.abs(),
            "{}: {ours} vs trimesh {theirs}",
            path.display()
        );
    }
}
