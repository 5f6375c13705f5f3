//! Read and write throughput of every format on a synthetic grid mesh
//! (n × n vertices, quads or their triangles) and on the Stanford bunny.
//!
//! Run: `cargo bench -p steinitz-io --bench io_speed` (optional argument: n, default 700).

use std::hint::black_box;
use std::time::Instant;

use steinitz_io::{mesh_bytes, read_mesh, read_mesh_from, Format, MeshOut};

/// Vertices, quads, and the same quads split into triangles.
struct Grid {
    positions: Vec<[f64; 3]>,
    quads: Vec<Vec<u32>>,
    tris: Vec<Vec<u32>>,
}

fn grid(n: usize) -> Grid {
    let mut positions = Vec::with_capacity(n * n);
    for i in 0..n {
        for j in 0..n {
            let (x, y) = (i as f64 * 0.1, j as f64 * 0.1);
            positions.push([x, y, (x * 0.37).sin() * (y * 0.23).cos()]);
        }
    }
    let mut quads = Vec::new();
    let mut tris = Vec::new();
    for i in 0..n - 1 {
        for j in 0..n - 1 {
            let v = |a: usize, b: usize| (a * n + b) as u32;
            let q = [v(i, j), v(i + 1, j), v(i + 1, j + 1), v(i, j + 1)];
            quads.push(q.to_vec());
            tris.push(vec![q[0], q[1], q[2]]);
            tris.push(vec![q[0], q[2], q[3]]);
        }
    }
    Grid {
        positions,
        quads,
        tris,
    }
}

fn best_of<T>(runs: usize, mut f: impl FnMut() -> T) -> f64 {
    (0..runs)
        .map(|_| {
            let t = Instant::now();
            black_box(f());
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min)
}

fn main() {
    let n: usize = std::env::args()
        .skip(1)
        .find_map(|a| a.parse().ok())
        .unwrap_or(700);
    let Grid {
        positions,
        quads,
        tris,
    } = grid(n);
    println!(
        "grid {n}x{n}: {} vertices, {} quads / {} triangles (best of 3)",
        positions.len(),
        quads.len(),
        tris.len()
    );
    println!(
        "{:<11} {:>9} {:>10} {:>10} {:>10}",
        "format", "MB", "write ms", "read ms", "read MB/s"
    );
    for format in Format::ALL {
        let faces = if format.triangles_only() {
            &tris
        } else {
            &quads
        };
        let mesh = MeshOut {
            positions: &positions,
            faces,
            comment: None,
        };
        let write = best_of(3, || mesh_bytes(&mesh, format).unwrap());
        let bytes = mesh_bytes(&mesh, format).unwrap();
        let mb = bytes.len() as f64 / 1e6;
        if format == Format::Glb {
            println!(
                "{:<11} {:>9.1} {:>10.1} {:>10} {:>10}",
                format.to_string(),
                mb,
                write * 1e3,
                "-",
                "-"
            );
            continue;
        }
        let read = best_of(3, || read_mesh_from(&bytes, format, "bench").unwrap());
        println!(
            "{:<11} {:>9.1} {:>10.1} {:>10.1} {:>10.0}",
            format.to_string(),
            mb,
            write * 1e3,
            read * 1e3,
            mb / read
        );
    }
    let bunny = steinitz_testkit::data_path().join("mesh/bunny.off");
    if !bunny.is_file() {
        println!("bunny.off not measured: {} is missing", bunny.display());
        return;
    }
    let t = best_of(20, || read_mesh(&bunny).unwrap());
    println!(
        "bunny.off read_mesh (file, 1839 vertices): {:.3} ms",
        t * 1e3
    );
}
