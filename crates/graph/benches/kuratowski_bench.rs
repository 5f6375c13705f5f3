//! Speed of Kuratowski extraction (the certificate of non-planarity) on
//! graphs whose certificates are long, short, or hidden in a big planar
//! graph; every certificate is checked with `verify_kuratowski`.
//!
//! Run: `cargo bench -p steinitz-graph --bench kuratowski_bench`
//! (`KURATOWSKI_BENCH_QUICK=1` skips the 1M-edge graph).

#[path = "../tests/choices/mod.rs"]
mod choices;
#[path = "../tests/planarity_common/mod.rs"]
mod planarity_common;

use planarity_common::{grid_with_corner_chords, random_triangulation, subdivided_kuratowski};
use std::time::Instant;
use steinitz_graph::formats::read_graphs;
use steinitz_graph::planarity::{is_planar, planarity, verify_kuratowski, Planarity};
use steinitz_graph::Graph;
use steinitz_testkit::Rng;

/// A random planar graph with about `m` edges plus `extra` random edges.
fn planar_plus(m: usize, extra: usize, rng: &mut Rng) -> Graph {
    let n = m / 3 + 2;
    let mut arcs = random_triangulation(n, n, rng);
    let mut added = 0;
    while added < extra {
        let (u, v) = (rng.below(n), rng.below(n));
        if u != v {
            arcs.push((u.min(v), u.max(v)));
            added += 1;
        }
    }
    Graph::from_arcs(n, arcs)
}

/// A graph from a `(node count, edges)` pair.
fn graph((n, edges): (usize, Vec<(usize, usize)>)) -> Graph {
    Graph::from_arcs(n, edges)
}

fn run(name: &str, g: &Graph) {
    let t = Instant::now();
    let planar_test = is_planar(g);
    let t_test = t.elapsed();
    assert!(!planar_test, "{name} is non-planar");
    let t = Instant::now();
    let Planarity::NonPlanar(k) = planarity(g) else {
        panic!("{name}: planarity found an embedding")
    };
    let t_cert = t.elapsed();
    assert!(
        verify_kuratowski(g, &k),
        "{name}: certificate fails verification"
    );
    println!(
        "{name:>34} {:>9} {:>9} | {:>9.1} ms {:>10.1} ms | {:>4} {:>6}",
        g.node_count(),
        g.arc_count(),
        t_test.as_secs_f64() * 1e3,
        t_cert.as_secs_f64() * 1e3,
        k.kind.to_string(),
        k.arcs.len()
    );
}

fn main() {
    let quick = std::env::var("KURATOWSKI_BENCH_QUICK").is_ok();
    println!("kuratowski_bench: planarity test alone, then test + certificate (verified)");
    println!(
        "{:>34} {:>9} {:>9} | {:>12} {:>13} | {:>4} {:>6}",
        "graph", "nodes", "arcs", "test", "certificate", "kind", "arcs"
    );
    let path = steinitz_testkit::data_path().join("graphs/nonplanar_random.txt");
    match read_graphs(&path) {
        Ok(recs) => {
            let t = Instant::now();
            let mut arcs = 0;
            for r in &recs {
                let Planarity::NonPlanar(k) = planarity(&r.graph) else {
                    panic!("shared non-planar graph found planar")
                };
                assert!(verify_kuratowski(&r.graph, &k));
                arcs += k.arcs.len();
            }
            println!(
                "{:>34} {:>9} graphs, certificates in {:.1} ms ({arcs} arcs in all)",
                "nonplanar_random.txt",
                recs.len(),
                t.elapsed().as_secs_f64() * 1e3
            );
        }
        Err(e) => println!("shared data not found ({e}); skipped"),
    }
    run(
        "K5, edges subdivided 2000×",
        &graph(subdivided_kuratowski(true, 2000)),
    );
    run(
        "K3,3, edges subdivided 2000×",
        &graph(subdivided_kuratowski(false, 2000)),
    );
    run(
        "grid 100×100 + corner chords",
        &graph(grid_with_corner_chords(100, 100)),
    );
    run(
        "grid 300×300 + corner chords",
        &graph(grid_with_corner_chords(300, 300)),
    );
    let mut rng = Rng(0x6b75_7261_746f_7773);
    run(
        "random planar 100k + 3 edges",
        &planar_plus(100_000, 3, &mut rng),
    );
    run(
        "random planar 100k + 100 edges",
        &planar_plus(100_000, 100, &mut rng),
    );
    if !quick {
        run(
            "random planar 1M + 3 edges",
            &planar_plus(1_000_000, 3, &mut rng),
        );
        run(
            "grid 700×700 + corner chords",
            &graph(grid_with_corner_chords(700, 700)),
        );
    }
}
