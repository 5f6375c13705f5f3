//! Realizes a generated surface and prints its certificate:
//! `cargo run --release -p steinitz-realize --example realize_demo -- icosphere 7`
//! (kinds: icosphere M, tube RINGS, nested LEVELS, dented, file PATH).
use std::time::Instant;
use steinitz_realize::{
    generators, realize_mesh, realize_triangulation, triangulation_from_faces, Method,
};

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let kind = args.get(1).map(String::as_str).unwrap_or("icosphere");
    let k: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(4);
    let method: Method = args
        .get(3)
        .map(|s| s.parse().expect("method"))
        .unwrap_or(Method::ShapiroTal);
    let start = Instant::now();
    let r = if kind == "file" {
        match steinitz_io::read_mesh(std::path::Path::new(&args[2])) {
            Ok(mesh) => realize_mesh(&mesh, &args[2], method),
            Err(e) => return println!("error: {e}"),
        }
    } else {
        let g = match kind {
            "icosphere" => generators::icosphere(k),
            "tube" => generators::tube(k, 8),
            "nested" => generators::nested_triangles(k),
            _ => generators::dented_cube(0.1),
        };
        let t = triangulation_from_faces(g.positions.len(), &g.faces()).expect("valid");
        realize_triangulation(&t, method)
    };
    let secs = start.elapsed().as_secs_f64();
    match r {
        Ok(r) => println!("{:.3}s {}", secs, r.report_json()),
        Err(e) => println!("{:.3}s error: {e}", secs),
    }
}
