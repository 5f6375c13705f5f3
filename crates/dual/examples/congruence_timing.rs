//! Times `congruence` on a mesh against a moved, renumbered copy of itself,
//! against its mirror image, and against itself with one vertex nudged.
//!
//! Run: `cargo run --release -p steinitz-dual --example congruence_timing [FILE]`
//! (default: the bunny of ../shared/data, 1839 vertices).

use std::path::PathBuf;
use std::time::Instant;

use steinitz_dual::congruence::{congruence, symmetry_count};
use steinitz_exact::number::parse_rational;
use steinitz_exact::Point;
use steinitz_solid::motion::{ApplyToSolid, Motion};
use steinitz_solid::{build_solid, BuildOptions, Face, Solid, Soup};

fn build(raw: &steinitz_io::RawMesh) -> Result<Solid, String> {
    let (soup, _) = Soup::from_mesh(raw, None).map_err(|e| e.to_string())?;
    build_solid(&soup, &BuildOptions::default())
        .map(|r| r.0)
        .map_err(|e| e.to_string())
}

/// The solid with its vertices renumbered in reverse and its faces rotated.
fn renumbered(s: &Solid) -> Solid {
    let n = s.vertices().len();
    let vertices: Vec<Point> = s.vertices().iter().rev().cloned().collect();
    let mut faces: Vec<Face> = s
        .faces()
        .iter()
        .map(|f| Face {
            plane: f.plane.clone(),
            loops: f
                .loops
                .iter()
                .map(|l| {
                    let mut l: Vec<usize> = l.iter().map(|&v| n - 1 - v).collect();
                    l.rotate_left(1);
                    l
                })
                .collect(),
        })
        .collect();
    let third = faces.len() / 3;
    faces.rotate_left(third);
    Solid::from_faces(vertices, faces).expect("renumbering keeps validity")
}

fn time<T>(label: &str, f: impl FnOnce() -> T) -> T {
    let t = Instant::now();
    let out = f();
    println!("{label:<44} {:>9.2} ms", t.elapsed().as_secs_f64() * 1e3);
    out
}

fn main() {
    let path = std::env::args()
        .nth(1)
        .map(PathBuf::from)
        .unwrap_or_else(|| steinitz_testkit::data_path().join("mesh/bunny.off"));
    let raw = match steinitz_io::read_mesh(&path) {
        Ok(r) => r,
        Err(e) => {
            eprintln!("{e}");
            std::process::exit(1);
        }
    };
    let a = match build(&raw) {
        Ok(s) => s,
        Err(e) => {
            eprintln!("{}: {e}", path.display());
            std::process::exit(1);
        }
    };
    println!(
        "{}: {} vertices, {} edges, {} faces",
        path.display(),
        a.vertices().len(),
        a.edges().len(),
        a.faces().len()
    );
    let r = |s: &str| parse_rational(s).expect("literal");
    let rot = Motion::from_quaternion(["1", "2", "3", "4"].map(r)).expect("nonzero");
    let m = Motion::translation([r("7/3"), r("-5/2"), r("11")]).after(&rot);
    let b = renumbered(&m.apply_to_solid(&a).expect("rotation"));
    let found = time("congruence(a, moved copy, proper)", || {
        congruence(&a, &b, false)
    });
    let found = found.expect("a moved copy is congruent");
    println!(
        "  proper {}, exact motion is the one used: {}",
        found.proper,
        found.exact.as_ref() == Some(&m)
    );
    let mut flip = Motion::identity();
    flip.matrix[0][0] = r("-1");
    let mb = renumbered(&flip.apply_to_solid(&a).expect("mirror"));
    let none = time("congruence(a, mirror, proper only)", || {
        congruence(&a, &mb, false)
    });
    println!("  found: {}", none.is_some());
    let mirrored = time("congruence(a, mirror, mirror allowed)", || {
        congruence(&a, &mb, true)
    });
    println!(
        "  found: {}, proper: {:?}",
        mirrored.is_some(),
        mirrored.map(|c| c.proper)
    );
    let mut nudged = raw.clone();
    let k = nudged.positions.len() / 2;
    nudged.positions[k][2] += 1e-4;
    if let Ok(n) = build(&nudged) {
        let c = time("congruence(a, one vertex nudged)", || {
            congruence(&a, &n, true)
        });
        println!("  found: {}", c.is_some());
    }
    let s = time("symmetry_count(a, mirror allowed)", || {
        symmetry_count(&a, true)
    });
    println!("  symmetries: {s}");
}
