//! Realization benchmark: time, coordinate bits and conditioning against the
//! number of vertices for each method, the float-only Tutte baseline, and
//! the largest icosphere certified within 60 s.
//!
//! `cargo bench -p steinitz-realize --bench realize_bench`
//! (`REALIZE_BENCH_QUICK=1` skips the 40k-face icosphere and the 60 s search).

use std::time::Instant;
use steinitz_realize::float_baseline::float_tutte_lift;
use steinitz_realize::generators::{self, GeneratedMesh};
use steinitz_realize::tutte::MAX_TUTTE_VERTICES;
use steinitz_realize::{
    realize_triangulation, triangulation_from_faces, Method, RealizeError, Triangulation,
};

/// Tutte lifting is a dense exact solve: only run it up to this size here.
const TUTTE_BENCH_LIMIT: usize = 700;

fn row(name: &str, t: &Triangulation, method: Method) -> Option<f64> {
    let start = Instant::now();
    let r = realize_triangulation(t, method);
    let secs = start.elapsed().as_secs_f64();
    match r {
        Ok(r) => {
            println!(
                "| {name} | {} | {} | {} | {:.3} | yes | {} | {:.1} |",
                method,
                t.vertex_count(),
                t.triangles().len(),
                secs,
                r.max_bits,
                r.min_margin_log10
            );
            Some(secs)
        }
        Err(RealizeError::Uncertified { realization, .. }) => {
            println!(
                "| {name} | {method} | {} | {} | {secs:.3} | **NO** | {} | – |",
                t.vertex_count(),
                t.triangles().len(),
                realization.max_bits
            );
            None
        }
        Err(e) => {
            println!(
                "| {name} | {method} | {} | {} | {secs:.3} | error: {e} | – | – |",
                t.vertex_count(),
                t.triangles().len()
            );
            None
        }
    }
}

fn tri(g: &GeneratedMesh) -> Triangulation {
    triangulation_from_faces(g.positions.len(), &g.faces()).expect("valid")
}

fn main() {
    let quick = std::env::var_os("REALIZE_BENCH_QUICK").is_some();
    let path = steinitz_testkit::data_path().join("mesh/bunny.off");
    let bunny = steinitz_io::read_mesh(&path).ok().map(|m| {
        let faces: Vec<Vec<usize>> = m
            .faces
            .iter()
            .map(|f| f.iter().map(|&v| v as usize).collect())
            .collect();
        triangulation_from_faces(m.positions.len(), &faces).expect("bunny is a sphere")
    });
    let mut cases: Vec<(String, Triangulation)> = vec![
        ("icosphere 1k (m=7)".into(), tri(&generators::icosphere(7))),
        (
            "icosphere 10k (m=22)".into(),
            tri(&generators::icosphere(22)),
        ),
    ];
    if !quick {
        cases.push((
            "icosphere 40k (m=45)".into(),
            tri(&generators::icosphere(45)),
        ));
    }
    cases.push(("tube 40 rings × 8".into(), tri(&generators::tube(40, 8))));
    cases.push(("tube 80 rings × 8".into(), tri(&generators::tube(80, 8))));
    cases.push((
        "nested triangles 60".into(),
        tri(&generators::nested_triangles(60)),
    ));
    match bunny {
        Some(bunny) => cases.push(("bunny".into(), bunny)),
        None => println!("bunny not measured: {} is missing", path.display()),
    }

    println!(
        "| input | method | vertices | faces | seconds | certified | max_bits | log10 min_margin |"
    );
    println!("|---|---|---|---|---|---|---|---|");
    for (name, t) in &cases {
        row(name, t, Method::ShapiroTal);
        if t.vertex_count() <= TUTTE_BENCH_LIMIT.min(MAX_TUTTE_VERTICES) {
            row(name, t, Method::TutteLift);
        } else {
            println!(
                "| {name} | tutte-lift | {} | {} | – | skipped (dense exact solve, > {TUTTE_BENCH_LIMIT} vertices) | – | – |",
                t.vertex_count(),
                t.triangles().len()
            );
        }
    }

    println!();
    println!("Float-only baseline (f64 Tutte + Maxwell–Cremona lift, convexity decided exactly on the rounded points):");
    println!();
    println!("| input | vertices | non-convex edges | edges |");
    println!("|---|---|---|---|");
    for (name, t) in &cases {
        let b = float_tutte_lift(t.vertex_count(), t.triangles());
        println!(
            "| {name} | {} | {} | {} |",
            t.vertex_count(),
            b.non_convex_edges,
            b.edges
        );
    }

    if !quick {
        println!();
        let mut best = None;
        for m in [16, 22, 32, 45, 55, 64, 72, 80, 90, 100] {
            let g = generators::icosphere(m);
            let t = tri(&g);
            let start = Instant::now();
            let ok = matches!(realize_triangulation(&t, Method::ShapiroTal), Ok(r) if r.certificate.certified);
            let secs = start.elapsed().as_secs_f64();
            println!(
                "icosphere m={m}: {} faces, {secs:.1} s, certified {ok}",
                t.triangles().len()
            );
            if ok && secs <= 60.0 {
                best = Some((m, t.triangles().len(), secs));
            }
            if secs > 60.0 {
                break;
            }
        }
        match best {
            Some((m, f, s)) => {
                println!("largest icosphere certified within 60 s: m={m}, {f} faces ({s:.1} s)");
            }
            None => println!("no icosphere certified within 60 s"),
        }
    }
}
