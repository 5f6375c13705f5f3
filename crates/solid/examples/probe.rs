//! Builds each file given on the command line and prints what happened.
use std::time::Instant;
use steinitz_solid::{build_solid, BuildOptions, Soup};

fn main() {
    for path in std::env::args().skip(1) {
        let t = Instant::now();
        let raw = match steinitz_io::read_mesh(std::path::Path::new(&path)) {
            Ok(r) => r,
            Err(e) => {
                println!("{path}: {e}");
                continue;
            }
        };
        let (soup, snap) = Soup::from_mesh(&raw, None).unwrap();
        match build_solid(&soup, &BuildOptions::default()) {
            Ok((s, r)) => println!(
                "{path}: V{} E{} F{} shells {} snapped {} planarized {:?} tri {} in {:?}",
                s.vertices().len(),
                s.edges().len(),
                s.faces().len(),
                s.shells().len(),
                snap.snapped,
                r.planarized.map(|p| (
                    p.relative_displacement,
                    p.max_vertex_bits,
                    p.max_plane_bits
                )),
                r.triangulated_faces.len(),
                t.elapsed()
            ),
            Err(e) => println!("{path}: ERROR {e} in {:?}", t.elapsed()),
        }
    }
}
