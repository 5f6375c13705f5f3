//! Timing of blocks, SPQR trees and series–parallel reduction on graphs
//! with about one million arcs. Run with
//! `cargo bench -p steinitz-graph --bench spqr_bench`.

use std::time::{Duration, Instant};
use steinitz_graph::biconnected::{articulation_points, biconnected_components};
use steinitz_graph::reduce::series_parallel_reduce;
use steinitz_graph::spqr::{is_triconnected, spqr_tree};
use steinitz_graph::Graph;

/// A `k × k` grid with one diagonal per square: triconnected inside, ~3k² arcs.
fn triangulated_grid(k: usize) -> Graph {
    let id = |i: usize, j: usize| i * k + j;
    let mut arcs = Vec::new();
    for i in 0..k {
        for j in 0..k {
            if j + 1 < k {
                arcs.push((id(i, j), id(i, j + 1)));
            }
            if i + 1 < k {
                arcs.push((id(i, j), id(i + 1, j)));
            }
            if i + 1 < k && j + 1 < k {
                arcs.push((id(i, j), id(i + 1, j + 1)));
            }
        }
    }
    Graph::from_arcs(k * k, arcs)
}

/// A ladder with `k` rungs: `k-1` S-nodes and `k-2` P-nodes, a deep DFS.
fn ladder(k: usize) -> Graph {
    let mut arcs = Vec::new();
    for i in 0..k {
        arcs.push((2 * i, 2 * i + 1));
        if i + 1 < k {
            arcs.push((2 * i, 2 * i + 2));
            arcs.push((2 * i + 1, 2 * i + 3));
        }
    }
    Graph::from_arcs(2 * k, arcs)
}

/// A cycle of `n` nodes with nested chords `(i, i+5)` every 3 nodes.
fn cycle_with_chords(n: usize) -> Graph {
    let mut arcs: Vec<(usize, usize)> = (0..n).map(|i| (i, (i + 1) % n)).collect();
    for i in (0..n - 6).step_by(3) {
        arcs.push((i, i + 5));
    }
    Graph::from_arcs(n, arcs)
}

/// A chain of `k` wheels with rim 6, consecutive wheels 2-summed along a
/// rim arc that is kept (so P-nodes appear too), plus one parallel arc per
/// wheel.
fn wheel_chain(k: usize) -> Graph {
    let mut arcs = Vec::new();
    let mut n = 2; // the first shared pair is (0, 1)
    let (mut a, mut b) = (0, 1);
    for _ in 0..k {
        let rim: Vec<usize> = [a, b].into_iter().chain(n..n + 4).collect();
        let hub = n + 4;
        n += 5;
        for i in 0..6 {
            arcs.push((rim[i], rim[(i + 1) % 6]));
            arcs.push((rim[i], hub));
        }
        arcs.push((rim[2], hub));
        (a, b) = (rim[3], rim[4]);
    }
    Graph::from_arcs(n, arcs)
}

/// A wheel with `k` rim nodes: triconnected, one R-node, `2k` arcs.
fn wheel(k: usize) -> Graph {
    Graph::from_arcs(k + 1, (0..k).flat_map(|i| [(i, (i + 1) % k), (i, k)]))
}

fn time<T>(f: impl Fn() -> T) -> (Duration, T) {
    let mut best = Duration::MAX;
    let mut out = None;
    for _ in 0..3 {
        let t = Instant::now();
        let r = f();
        best = best.min(t.elapsed());
        out = Some(r);
    }
    (best, out.expect("ran"))
}

fn main() {
    let graphs = [
        ("triangulated grid 578x578", triangulated_grid(578)),
        ("ladder 333k rungs", ladder(333_334)),
        ("cycle 750k + chords", cycle_with_chords(750_000)),
        ("wheel chain 76k", wheel_chain(76_923)),
        ("wheel 500k", wheel(500_000)),
    ];
    for (name, g) in &graphs {
        println!("{name}: n = {}, m = {}", g.node_count(), g.arc_count());
        let (d, b) = time(|| biconnected_components(g));
        println!(
            "  biconnected_components  {:>8.1} ms  ({} blocks)",
            ms(d),
            b.len()
        );
        let (d, a) = time(|| articulation_points(g));
        println!(
            "  articulation_points     {:>8.1} ms  ({} cut nodes)",
            ms(d),
            a.len()
        );
        let (d, t) = time(|| spqr_tree(g).expect("biconnected"));
        let s = t.summary();
        println!(
            "  spqr_tree               {:>8.1} ms  (S {} P {} R {}, {} tree edges)",
            ms(d),
            s.s_nodes,
            s.p_nodes,
            s.r_nodes,
            s.virtual_edges
        );
        let (d, tri) = time(|| is_triconnected(g));
        println!("  is_triconnected         {:>8.1} ms  ({tri})", ms(d));
        let (d, r) = time(|| series_parallel_reduce(g));
        println!(
            "  series_parallel_reduce  {:>8.1} ms  ({} arcs left)",
            ms(d),
            r.graph.arc_count()
        );
    }
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}
