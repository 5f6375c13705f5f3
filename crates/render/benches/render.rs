//! Rendering speed: wall time of PNG and SVG pictures of sample solids and the shared-data bunny.
//!
//! `cargo bench -p steinitz-render --bench render`

use std::time::Instant;

use steinitz_render::samples;
use steinitz_render::{
    auto_view, render_pair_png, render_png, render_svg, RenderFace, RenderMesh, View,
};

/// Reads an OFF file (polygons, Newell normals, all sides as edges).
fn read_off(path: &std::path::Path) -> Option<RenderMesh> {
    let text = std::fs::read_to_string(path).ok()?;
    let mut t = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or(""))
        .flat_map(str::split_whitespace)
        .skip(1);
    let mut num = || t.next().and_then(|s| s.parse::<f64>().ok());
    let (nv, nf) = (num()? as usize, num()? as usize);
    num()?;
    let positions: Vec<[f64; 3]> = (0..nv)
        .map(|_| Some([num()?, num()?, num()?]))
        .collect::<Option<_>>()?;
    let mut faces = Vec::new();
    let mut edges = std::collections::BTreeSet::new();
    for _ in 0..nf {
        let k = num()? as usize;
        let l: Vec<usize> = (0..k)
            .map(|_| num().map(|x| x as usize))
            .collect::<Option<_>>()?;
        for i in 0..k {
            let (a, b) = (l[i], l[(i + 1) % k]);
            edges.insert([a.min(b), a.max(b)]);
        }
        faces.push(RenderFace {
            loops: vec![l],
            normal: [0.0; 3],
            label: None,
            color: None,
        });
    }
    Some(RenderMesh {
        positions,
        faces,
        edges: edges.into_iter().collect(),
    })
}

fn time<T>(label: &str, reps: u32, mut f: impl FnMut() -> T) {
    let _ = f();
    let start = Instant::now();
    for _ in 0..reps {
        std::hint::black_box(f());
    }
    let ms = start.elapsed().as_secs_f64() * 1000.0 / reps as f64;
    println!("{label:<48} {ms:8.2} ms");
}

fn main() {
    let data = steinitz_testkit::data_path().join("mesh/bunny.off");
    let mut meshes = vec![
        ("cube", samples::cube()),
        ("box_with_hole", samples::box_with_hole()),
        ("icosahedron", samples::icosahedron()),
    ];
    match read_off(&data) {
        Some(b) => meshes.push(("bunny (3674 triangles)", b)),
        None => println!("bunny not measured: {} is missing", data.display()),
    }
    for (name, mesh) in &meshes {
        let view = View {
            show_face_labels: true,
            ..auto_view(mesh)
        };
        time(&format!("auto_view {name}"), 10, || auto_view(mesh));
        time(&format!("render_png 800x600 {name}"), 5, || {
            render_png(mesh, &view).unwrap()
        });
        time(&format!("render_svg 800x600 {name}"), 5, || {
            render_svg(mesh, &view).unwrap()
        });
    }
    let ico = samples::icosahedron();
    let dual = samples::dual_image(&ico);
    let view = View {
        width: 1200,
        height: 600,
        show_face_labels: true,
        ..auto_view(&ico)
    };
    time("render_pair_png 1200x600 icosahedron", 5, || {
        render_pair_png(&ico, &dual, &view).unwrap()
    });
}
