//! Morphs of non-convex solids through their convex realizations
//! (steinitz-realize): bunny ↔ icosahedron, house ↔ icosahedron.

mod common;
use common::*;
use steinitz_morph::{is_own_realization, Method, MorphOptions, Shape};

fn realized(path: &std::path::Path) -> Shape {
    realized_file(path, Method::ShapiroTal)
}

#[test]
fn bunny_to_icosahedron() {
    steinitz_testkit::require_data!("bunny_to_icosahedron");
    let (a, b) = (data("mesh/bunny.off"), data("convex/icosahedron.off"));
    let m = morph_files(&a, &b, &MorphOptions::default()).unwrap();
    let (sa, sb) = (realized(&a), realized(&b));
    // The bunny is not star-shaped about its centroid: it went through the realizer.
    assert!(!is_own_realization(&convex_file(&a)));
    assert_ne!(sa.convex[0].to_f64(), sa.original[0]);
    check_morph(&m, &sa, &sb);
    assert_eq!(m.stats.vertices_a, 1839);
    assert_eq!(m.stats.vertices_b, 12);
    assert!(m.stats.merged_vertices > 1839 + 12);
    // The morph's GLB is valid glTF with B as a morph target.
    let dir = scratch("bunny");
    let glb = dir.join("bunny_ico.glb");
    m.write_glb(&glb).unwrap();
    if let Some(reports) = validate_glb("bunny_to_icosahedron (its GLB check)", &[&glb]) {
        let r = &reports[0];
        assert_eq!(r["errors"], 0, "{r:#}");
        assert_eq!(r["info"]["hasMorphTargets"], true, "{r:#}");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn house_to_icosahedron_and_back() {
    steinitz_testkit::require_data!("house_to_icosahedron_and_back");
    let dir = scratch("house");
    let house = house_file(&dir);
    let ico = data("convex/icosahedron.off");
    let (sh, si) = (realized(&house), realized(&ico));
    assert!(!is_own_realization(&convex_file(&house)));
    for (a, b, sa, sb) in [(&house, &ico, &sh, &si), (&ico, &house, &si, &sh)] {
        let m = morph_files(a, b, &MorphOptions::default()).unwrap();
        check_morph(&m, sa, sb);
        let glb = dir.join("house.glb");
        m.write_glb(&glb).unwrap();
        if let Some(reports) =
            validate_glb("house_to_icosahedron_and_back (its GLB checks)", &[&glb])
        {
            let r = &reports[0];
            assert_eq!(r["errors"], 0, "{r:#}");
            assert_eq!(r["warnings"], 0, "{r:#}");
        }
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn house_through_tutte_lifting() {
    steinitz_testkit::require_data!("house_through_tutte_lifting");
    let dir = scratch("house-tutte");
    let house = house_file(&dir);
    let ico = data("convex/icosahedron.off");
    let opts = MorphOptions {
        method: Method::TutteLift,
        ..MorphOptions::default()
    };
    let m = morph_files(&house, &ico, &opts).unwrap();
    let sh = realized_file(&house, Method::TutteLift);
    check_morph(&m, &sh, &realized(&ico));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn bad_files_give_errors() {
    steinitz_testkit::require_data!("bad_files_give_errors");
    let dir = scratch("badfiles");
    let missing = dir.join("missing.off");
    let e = morph_files(&missing, &data("convex/cube.off"), &MorphOptions::default()).unwrap_err();
    assert!(e.contains("missing.off"), "{e}");
    let e = morph_files(
        &data("convex/cube.off"),
        &data("convex/cube.off"),
        &MorphOptions {
            frames: 1,
            ..MorphOptions::default()
        },
    )
    .unwrap_err();
    assert!(e.contains("frames"), "{e}");
    // Genus 1 (a cube with a square tunnel) is refused by the realizer with a reason.
    let torus = dir.join("torus.off");
    std::fs::write(&torus, torus_off()).unwrap();
    let e = morph_files(&torus, &data("convex/cube.off"), &MorphOptions::default()).unwrap_err();
    assert!(e.contains("torus.off"), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A triangulated square torus (4 × 4 grid of quads on a torus, outward).
fn torus_off() -> String {
    let (n, m) = (4usize, 4usize);
    let mut s = format!("OFF\n{} {} 0\n", n * m, 2 * n * m);
    for i in 0..n {
        for j in 0..m {
            let (u, v) = (
                i as f64 * std::f64::consts::TAU / n as f64,
                j as f64 * std::f64::consts::TAU / m as f64,
            );
            let r = 3.0 + v.cos();
            s += &format!("{} {} {}\n", r * u.cos(), r * u.sin(), v.sin());
        }
    }
    for i in 0..n {
        for j in 0..m {
            let a = i * m + j;
            let b = ((i + 1) % n) * m + j;
            let c = ((i + 1) % n) * m + (j + 1) % m;
            let d = i * m + (j + 1) % m;
            s += &format!("3 {a} {b} {c}\n3 {a} {c} {d}\n");
        }
    }
    s
}
