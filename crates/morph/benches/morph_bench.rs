//! Morph time for the Stanford bunny ↔ a geodesic sphere of 9 680 triangles
//! (frequency 22, the class-I icosphere nearest to 10k faces), by phase:
//! realize, overlay, induce, output.
//!
//! `cargo bench -p steinitz-morph --bench morph_bench`

use std::path::Path;
use std::time::Instant;

use steinitz_morph::{
    icosphere, morph_meshes, morph_shapes, Format, Morph, MorphOptions, NamedMesh, Shape, View,
};
use steinitz_realize::{realize_triangulation, triangulation_from_faces, Method};

fn report(label: &str, m: &Morph, total: f64) {
    let s = &m.stats;
    println!(
        "{label}: A {} vertices / {} triangles, B {} vertices / {} triangles -> merged {} vertices ({} crossings), {} triangles; rotations tried {}",
        s.vertices_a, s.triangles_a, s.vertices_b, s.triangles_b, s.merged_vertices, s.crossings, s.merged_triangles, s.rotation_tries
    );
    println!(
        "  realize {:.3} s, overlay {:.3} s, induce {:.3} s, total {:.3} s",
        s.times.realize.as_secs_f64(),
        s.times.overlay.as_secs_f64(),
        s.times.induce.as_secs_f64(),
        total
    );
}

/// The mesh file at `path` (the morph takes meshes; the CLI reads them the same way).
fn mesh(path: &Path) -> steinitz_io::RawMesh {
    steinitz_io::read_mesh(path).unwrap()
}

/// `mesh` named by the path, leaked for the bench's lifetime.
fn named<'a>(path: &Path, mesh: &'a steinitz_io::RawMesh) -> NamedMesh<'a> {
    NamedMesh {
        name: Box::leak(path.display().to_string().into_boxed_str()),
        mesh,
    }
}

fn main() {
    let bunny = steinitz_testkit::data_path().join("mesh/bunny.off");
    if !bunny.is_file() {
        println!("not measured: {} is missing", bunny.display());
        return;
    }
    let dir = steinitz_testkit::scratch("morph-bench");
    let (p, t) = icosphere(22, 3.0);
    let faces: Vec<Vec<u32>> = t
        .iter()
        .map(|f| f.iter().map(|&i| i as u32).collect())
        .collect();
    let sphere = dir.join("icosphere22.off");
    steinitz_io::write_mesh(
        &sphere,
        &steinitz_io::MeshOut {
            positions: &p,
            faces: &faces,
            comment: Some("icosphere frequency 22"),
        },
        Format::Off,
    )
    .unwrap();

    // 1. The pipeline as the CLI runs it: the bunny through Shapiro–Tal, the
    //    icosphere (star-shaped about its centroid) as its own realization.
    let start = Instant::now();
    let (bunny_mesh, sphere_mesh) = (mesh(&bunny), mesh(&sphere));
    let m = morph_meshes(
        named(&bunny, &bunny_mesh),
        named(&sphere, &sphere_mesh),
        &MorphOptions::default(),
    )
    .unwrap();
    report(
        "bunny -> icosphere (own realization)",
        &m,
        start.elapsed().as_secs_f64(),
    );
    let t0 = Instant::now();
    m.write_glb(&dir.join("morph.glb")).unwrap();
    let glb = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    m.write_frames(&dir.join("frames"), 9, Format::Off).unwrap();
    let frames = t0.elapsed().as_secs_f64();
    let view = View {
        width: 320,
        height: 320,
        ..View::default()
    };
    let t0 = Instant::now();
    m.write_contact_sheet(&dir.join("sheet.png"), 9, &view)
        .unwrap();
    let sheet = t0.elapsed().as_secs_f64();
    let t0 = Instant::now();
    m.write_gif(&dir.join("morph.gif"), 9, &view).unwrap();
    let gif = t0.elapsed().as_secs_f64();
    println!(
        "  output: glb {glb:.3} s, 9 OFF frames {frames:.3} s, contact sheet (9 × 320²) {sheet:.3} s, gif (16 frames) {gif:.3} s"
    );

    // 2. Both through Shapiro–Tal.
    let start = Instant::now();
    let (sa, ta) = Shape::realized(named(&bunny, &mesh(&bunny)), Method::ShapiroTal).unwrap();
    let t0 = Instant::now();
    let tri = triangulation_from_faces(p.len(), &t.iter().map(|f| f.to_vec()).collect::<Vec<_>>())
        .unwrap();
    let r = realize_triangulation(&tri, Method::ShapiroTal).unwrap();
    assert!(r.certificate.certified);
    let sb = Shape {
        name: "icosphere22".into(),
        original: p.clone(),
        convex: r.positions,
        triangles: t.clone(),
    };
    let tb = t0.elapsed();
    let mut m = morph_shapes(&sa, &sb).unwrap();
    m.stats.times.realize = ta + tb;
    report(
        "bunny -> icosphere (both Shapiro-Tal)",
        &m,
        start.elapsed().as_secs_f64(),
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
