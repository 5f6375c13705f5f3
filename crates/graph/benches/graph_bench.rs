//! Speed of the planar toolkit on random planar graphs (10k, 100k, 1M
//! edges) and on the plantri sets, next to networkx (same graphs, timed
//! inside Python) and nauty's `planarg`.
//!
//! Run: `cargo bench -p steinitz-graph --bench graph_bench`
//! (`GRAPH_BENCH_SCALING=1` prints only our time per edge — planarity test,
//! embedding, blocks, SPQR — from 5k to 1.3M edges, next to the time per
//! edge of a bare depth-first traversal of the same graph, the floor any
//! DFS-based linear algorithm pays for memory access;
//! `GRAPH_BENCH_SCALING=1 GRAPH_BENCH_LOCAL=1` times the same graphs with
//! nodes renumbered in DFS preorder, to show how much of the growth per
//! edge is cache misses of the generator's random node numbering;
//! `GRAPH_BENCH_QUICK=1` skips the 1M-edge graph; networkx runs on it only
//! with `GRAPH_BENCH_NX_1M=1`, as it takes minutes there).

#[path = "../tests/choices/mod.rs"]
mod choices;
#[path = "../tests/planarity_common/mod.rs"]
mod planarity_common;

use planarity_common::{edge_line, random_triangulation};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};
use steinitz_graph::biconnected::biconnected_components;
use steinitz_graph::canonical::canonical_code;
use steinitz_graph::formats::{read_graphs, to_graph6, to_sparse6};
use steinitz_graph::planarity::{is_planar, planar_embedding};
use steinitz_graph::spqr::triconnected_components;
use steinitz_graph::Graph;
use steinitz_testkit::Rng;

/// Best wall time of `reps` runs of `f`.
fn best_of<T>(reps: usize, mut f: impl FnMut() -> T) -> (Duration, T) {
    let mut best = Duration::MAX;
    let mut out = None;
    for _ in 0..reps {
        let t = Instant::now();
        let r = f();
        best = best.min(t.elapsed());
        out = Some(r);
    }
    (best, out.expect("reps >= 1"))
}

fn tmp(name: &str) -> PathBuf {
    std::env::temp_dir().join(format!("steinitz_bench_{}_{name}", std::process::id()))
}

/// A random planar graph with about `m` edges: random triangulation (point
/// insertion into faces plus random flips) with 10 % of its edges dropped.
fn planar_with_edges(m: usize, rng: &mut Rng) -> (usize, Vec<(usize, usize)>) {
    let n = (m as f64 / 0.9 / 3.0) as usize + 2;
    let tri = random_triangulation(n, n, rng);
    let edges: Vec<(usize, usize)> = tri.into_iter().filter(|_| !rng.chance(0.1)).collect();
    (n, edges)
}

/// The same graph with nodes numbered in DFS preorder (neighbours in
/// input order) and the edges sorted: a control showing how much of the time
/// at large sizes is the cache misses of the generator's random numbering.
fn dfs_relabelled(n: usize, edges: &[(usize, usize)]) -> Vec<(usize, usize)> {
    let g = Graph::from_arcs(n, edges.iter().copied());
    let mut new = vec![usize::MAX; n];
    let mut next = 0;
    let mut stack = Vec::new();
    for s in 0..n {
        if new[s] != usize::MAX {
            continue;
        }
        new[s] = next;
        next += 1;
        stack.push((s, 0));
        while let Some((u, i)) = stack.last_mut() {
            let Some(a) = g.incident(*u).nth(*i) else {
                stack.pop();
                continue;
            };
            *i += 1;
            let w = g.arc(a).other(*u);
            if new[w] == usize::MAX {
                new[w] = next;
                next += 1;
                stack.push((w, 0));
            }
        }
    }
    let mut out: Vec<(usize, usize)> = edges
        .iter()
        .map(|&(u, v)| (new[u].min(new[v]), new[u].max(new[v])))
        .collect();
    out.sort_unstable();
    out
}

/// A bare depth-first traversal of `g`: flat adjacency built from the arc
/// list, then one iterative DFS marking nodes, nothing else. Every
/// DFS-based linear algorithm does at least this much memory traffic, so its
/// time per edge is the floor against which the growth of ours is read:
/// on randomly numbered graphs beyond the cache it grows as ours do.
fn bare_traversal(g: &Graph) -> usize {
    let n = g.node_count();
    let mut start = vec![0u32; n + 1];
    for a in g.arcs() {
        start[a.ends[0] + 1] += 1;
        start[a.ends[1] + 1] += 1;
    }
    for v in 0..n {
        start[v + 1] += start[v];
    }
    let mut fill: Vec<u32> = start[..n].to_vec();
    let mut adj = vec![0u32; start[n] as usize];
    for a in g.arcs() {
        let [u, v] = a.ends;
        adj[fill[u] as usize] = v as u32;
        fill[u] += 1;
        adj[fill[v] as usize] = u as u32;
        fill[v] += 1;
    }
    let mut seen = vec![false; n];
    let mut stack: Vec<(u32, u32)> = Vec::new();
    let mut reached = 0;
    for root in 0..n {
        if seen[root] {
            continue;
        }
        seen[root] = true;
        reached += 1;
        stack.push((root as u32, start[root]));
        while let Some(frame) = stack.last_mut() {
            let v = frame.0 as usize;
            if frame.1 == start[v + 1] {
                stack.pop();
                continue;
            }
            let w = adj[frame.1 as usize] as usize;
            frame.1 += 1;
            if !seen[w] {
                seen[w] = true;
                reached += 1;
                stack.push((w as u32, start[w]));
            }
        }
    }
    reached
}

const NX_SCRIPT: &str = r#"
import sys, time
try:
    import networkx as nx
except ImportError:
    print("MISSING"); sys.exit(0)
reps_planarity, reps_blocks = int(sys.argv[2]), int(sys.argv[3])
tp = tb = tg = 0.0
for line in open(sys.argv[1]):
    t = list(map(int, line.split()))
    bp = bb = bg = float("inf")
    for r in range(max(reps_planarity, reps_blocks)):
        tc = time.perf_counter()
        g = nx.Graph(); g.add_nodes_from(range(t[0])); g.add_edges_from(zip(t[2::2], t[3::2]))
        t0 = time.perf_counter()
        bg = min(bg, t0 - tc)
        if r < reps_planarity:
            nx.check_planarity(g); t1 = time.perf_counter()
            bp = min(bp, t1 - t0)
        if r < reps_blocks:
            t1 = time.perf_counter(); list(nx.biconnected_components(g)); t2 = time.perf_counter()
            bb = min(bb, t2 - t1)
    tp += bp; tb += bb; tg += bg
print(tp, tb, tg)
"#;

/// networkx seconds summed over the file's graphs: `check_planarity`,
/// `biconnected_components`, and building the graph from its edge list, each
/// the best of its repetitions per graph (planarity `reps.0` times, blocks
/// `reps.1` times), as ours are the best of several runs.
fn networkx_times(path: &Path, reps: (usize, usize)) -> Option<(f64, f64, f64)> {
    let out = Command::new("python3")
        .arg("-c")
        .arg(NX_SCRIPT)
        .arg(path)
        .arg(reps.0.to_string())
        .arg(reps.1.to_string())
        .output()
        .ok()?;
    let s = String::from_utf8_lossy(&out.stdout);
    let t: Vec<f64> = s
        .split_whitespace()
        .filter_map(|x| x.parse().ok())
        .collect();
    (t.len() == 3).then(|| (t[0], t[1], t[2]))
}

fn planarg_bin() -> Option<&'static str> {
    ["nauty-planarg", "planarg"]
        .into_iter()
        .find(|b| Command::new(b).arg("--help").output().is_ok())
}

/// Best wall seconds of `planarg -u -q -n FILE` (count only, no result
/// check) over `reps` runs: process start, parsing and the test. (nauty's
/// `countg` is no parse baseline here: it goes dense and needs n²/8 bytes.)
fn planarg_time(bin: &str, path: &Path, reps: usize) -> Option<f64> {
    (0..reps)
        .filter_map(|_| {
            let t = Instant::now();
            let st = Command::new(bin)
                .args(["-u", "-q", "-n"])
                .arg(path)
                .output()
                .ok()?;
            st.status.success().then(|| t.elapsed().as_secs_f64())
        })
        .reduce(f64::min)
}

/// How much the time per edge grew from the smallest random graph to each
/// larger one, for every column measured at both sizes.
fn print_growth(per_edge: &[(usize, [Option<f64>; 7])]) {
    let Some((m0, first)) = per_edge.first() else {
        return;
    };
    println!();
    println!(
        "time per edge relative to {m0} edges (1.00 = flat; the bare DFS is the memory floor):"
    );
    println!(
        "{:>9} | {:>8} {:>8} {:>8} {:>8} | {:>8} | {:>9} {:>8}",
        "edges", "test", "embed", "blocks", "spqr", "bare dfs", "nx planar", "planarg"
    );
    for (m, row) in per_edge {
        let cells: Vec<String> = row
            .iter()
            .zip(first)
            .map(|(x, x0)| match (x, x0) {
                (Some(x), Some(x0)) => format!("{:.2}", x / x0),
                _ => "n/a".into(),
            })
            .collect();
        println!(
            "{:>9} | {:>8} {:>8} {:>8} {:>8} | {:>8} | {:>9} {:>8}",
            m, cells[0], cells[1], cells[2], cells[3], cells[4], cells[5], cells[6]
        );
    }
}

fn ms(d: f64) -> String {
    format!("{:9.2} ms", d * 1e3)
}

fn main() {
    if std::env::var("GRAPH_BENCH_SCALING").is_ok() {
        scaling(std::env::var("GRAPH_BENCH_LOCAL").is_ok());
        return;
    }
    let peers = Peers::find();
    peers.say();
    let quick = std::env::var("GRAPH_BENCH_QUICK").is_ok();
    let per_edge = random_graphs(&peers, quick);
    print_growth(&per_edge);
    println!();
    plantri_sets(&peers);
}

/// Ours only: time per edge of the test, the embedding, the blocks and the
/// SPQR trees over a range of sizes, in ns and in units of a bare DFS;
/// `local` renumbers the graphs in DFS preorder first.
fn scaling(local: bool) {
    if local {
        println!("nodes renumbered in DFS preorder and arcs sorted (locality control)");
    }
    println!("ns per edge, and in units of a bare DFS of the same graph (`dfs`):");
    let mut rng = Rng(7);
    println!(
        "{:>9} | {:>8} {:>8} {:>8} {:>8} {:>8} | {:>8} {:>8} {:>8} {:>8}",
        "edges", "test", "embed", "blocks", "spqr", "dfs", "test", "embed", "blocks", "spqr"
    );
    let mut m = 5_000;
    while m <= 1_280_000 {
        let (n, mut edges) = planar_with_edges(m, &mut rng);
        if local {
            edges = dfs_relabelled(n, &edges);
        }
        let g = Graph::from_arcs(n, edges.iter().copied());
        // at least 3: the best of a single run on a shared machine is noise
        let reps = (2_000_000 / m).clamp(3, 20);
        let (t1, _) = best_of(reps, || is_planar(&g));
        let (t2, _) = best_of(reps, || planar_embedding(&g).is_some());
        let (t3, _) = best_of(reps, || biconnected_components(&g).len());
        let (t4, _) = best_of(reps, || triconnected_components(&g).len());
        let (t0, reached) = best_of(reps, || bare_traversal(&g));
        assert_eq!(reached, n);
        let e = g.arc_count() as f64;
        let per = |t: Duration| t.as_secs_f64() * 1e9 / e;
        let dfs = per(t0);
        println!(
            "{:>9} | {:8.1} {:8.1} {:8.1} {:8.1} {:8.1} | {:8.2} {:8.2} {:8.2} {:8.2}",
            g.arc_count(),
            per(t1),
            per(t2),
            per(t3),
            per(t4),
            dfs,
            per(t1) / dfs,
            per(t2) / dfs,
            per(t3) / dfs,
            per(t4) / dfs
        );
        m *= 4;
    }
}

/// The other tools timed on the same graphs, where installed.
struct Peers {
    /// Whether python3 imports networkx.
    networkx: bool,
    /// nauty's planarg under one of its names.
    planarg: Option<&'static str>,
}

impl Peers {
    fn find() -> Self {
        let networkx = Command::new("python3")
            .args(["-c", "import networkx"])
            .output()
            .map(|o| o.status.success())
            .unwrap_or(false);
        Peers {
            networkx,
            planarg: planarg_bin(),
        }
    }

    /// The heading: what is timed and which peers are missing.
    fn say(&self) {
        println!(
            "graph_bench: planar toolkit speed (best of several runs; peers timed on the same graphs, networkx best of 3 per graph, its planarity once at 1M)"
        );
        if !self.networkx {
            println!("networkx: NOT INSTALLED (pip install networkx) — networkx columns skipped");
        }
        match self.planarg {
            Some(b) => println!(
                "planarg: {b} (nauty), `{b} -u -q -n` on a sparse6 file, wall time incl. process start and parsing;\n\
                 `ours e2e` = our edge-list reader on the same graph's text file + planarity with embedding"
            ),
            None => println!("planarg: NOT INSTALLED (apt-get install nauty) — planarg columns skipped"),
        }
        println!(
            "`ns/e dfs`: a bare depth-first traversal of the same graph, the memory-access floor of any DFS-based algorithm"
        );
        println!();
    }
}

/// The table of random planar graphs of 10k, 100k and (unless `quick`) 1M
/// edges; per size its edges and ns per edge of the test, the embedding,
/// the blocks, the SPQR trees, a bare DFS, networkx's planarity and planarg
/// (for the growth summary).
fn random_graphs(peers: &Peers, quick: bool) -> Vec<(usize, [Option<f64>; 7])> {
    println!(
        "{:>9} {:>8} | {:>12} {:>12} {:>12} {:>12} | {:>8} {:>8} {:>8} | {:>12} {:>8} | {:>12} {:>12} {:>8}",
        "edges", "nodes", "planar?", "embed", "bicon", "spqr", "ns/e emb", "ns/e spq", "ns/e dfs", "nx planar", "nx/ours", "planarg", "ours e2e", "e2e/pg"
    );
    let mut rng = Rng(0xb0b5_eed5_1234_5678);
    let mut sizes = vec![10_000usize, 100_000];
    if !quick {
        sizes.push(1_000_000);
    }
    sizes
        .into_iter()
        .map(|m_target| {
            let (n, edges) = planar_with_edges(m_target, &mut rng);
            random_graph_row(peers, n, &edges)
        })
        .collect()
}

/// Times one random planar graph of `n` nodes, ours and the peers', and
/// prints its rows of the table.
fn random_graph_row(
    peers: &Peers,
    n: usize,
    edges: &[(usize, usize)],
) -> (usize, [Option<f64>; 7]) {
    // Building the graph from the arc list, with the flat adjacency the
    // searches read (kept by the graph, as networkx keeps its adjacency
    // dicts): timed apart, like networkx's graph construction.
    let (t_build, g) = best_of(3, || {
        let g = Graph::from_arcs(n, edges.iter().copied());
        g.degree(0);
        g
    });
    let m = g.arc_count();
    // Small graphs get many runs: at 10k a call takes 0.1-2 ms, and the
    // best of 10 still varied by 1.8x between runs on this machine,
    // which made the time-per-edge ratios below mostly noise.
    let reps = if m <= 20_000 {
        200
    } else if m <= 200_000 {
        20
    } else {
        // best of 5, not 1: on a shared machine single runs at this size
        // vary by half (memory bound: other tenants' traffic slows it)
        5
    };
    let (t_test, planar) = best_of(reps, || is_planar(&g));
    assert!(planar);
    let (t_emb, emb) = best_of(reps, || planar_embedding(&g));
    assert_eq!(emb.expect("planar").euler_genus(), 0);
    let (t_bic, blocks) = best_of(reps, || biconnected_components(&g));
    let (t_spqr, _) = best_of(reps, || triconnected_components(&g));
    let (t_dfs, reached) = best_of(reps, || bare_traversal(&g));
    assert_eq!(reached, n);
    let per = |t: Duration| t.as_secs_f64() * 1e9 / m as f64;
    let (nx, pg, e2e) = peer_times(peers, &g, edges, reps);
    let (nx_s, nx_ratio) = match nx {
        Some((p, ..)) => (ms(p), format!("{:7.0}x", p / t_emb.as_secs_f64())),
        None => ("n/a".into(), "n/a".into()),
    };
    let (pg_s, pg_ratio) = match pg {
        Some(p) => (ms(p), format!("{:7.2}", e2e / p)),
        None => ("n/a".into(), "n/a".into()),
    };
    let pgp_s = ms(e2e);
    println!(
        "{:>9} {:>8} | {} {} {} {} | {:8.1} {:8.1} {:8.1} | {:>12} {:>8} | {:>12} {:>12} {:>8}",
        m,
        n,
        ms(t_test.as_secs_f64()),
        ms(t_emb.as_secs_f64()),
        ms(t_bic.as_secs_f64()),
        ms(t_spqr.as_secs_f64()),
        per(t_emb),
        per(t_spqr),
        per(t_dfs),
        nx_s,
        nx_ratio,
        pg_s,
        pgp_s,
        pg_ratio
    );
    if let Some((_, b, build)) = nx {
        println!(
            "{:>9}   networkx biconnected_components {} vs ours {} ({:.0}x); {} blocks; \
             graph construction from the edge list: networkx {}, ours {}",
            "",
            ms(b),
            ms(t_bic.as_secs_f64()),
            b / t_bic.as_secs_f64(),
            blocks.len(),
            ms(build),
            ms(t_build.as_secs_f64())
        );
    } else {
        println!(
            "{:>9}   ours: graph construction from the arc list {}",
            "",
            ms(t_build.as_secs_f64())
        );
    }
    // everything `steinitz graph info` computes, once the file is read
    let (t_report, rep) = best_of(reps.min(3), || steinitz_graph::report::report(&g));
    assert!(rep.planar);
    println!(
        "{:>9}   the whole report (`steinitz graph info` once the file is read): {}",
        "",
        ms(t_report.as_secs_f64())
    );
    let ns = |secs: f64| secs * 1e9 / m as f64;
    (
        m,
        [
            Some(per(t_test)),
            Some(per(t_emb)),
            Some(per(t_bic)),
            Some(per(t_spqr)),
            Some(per(t_dfs)),
            nx.map(|x| ns(x.0)),
            pg.map(ns),
        ],
    )
}

/// The peers' times on `g` (built from `edges`): networkx's planarity,
/// blocks and construction (`None` when not run), planarg's (`None` when
/// not installed), and ours end to end from an edge-list file (read,
/// build, embed: what planarg's time covers), each the best of up to
/// `reps` runs.
fn peer_times(
    peers: &Peers,
    g: &Graph,
    edges: &[(usize, usize)],
    reps: usize,
) -> (Option<(f64, f64, f64)>, Option<f64>, f64) {
    let (n, m) = (g.node_count(), g.arc_count());
    let nx_here = peers.networkx && (m <= 200_000 || std::env::var("GRAPH_BENCH_NX_1M").is_ok());
    if peers.networkx && !nx_here {
        println!("{:>9}   networkx skipped at this size (takes minutes; set GRAPH_BENCH_NX_1M=1 to run it)", "");
    }
    let nx = if nx_here {
        let path = tmp("nx.txt");
        std::fs::write(&path, edge_line(n, edges) + "\n").expect("temp file");
        // planarity once at 1M, where it takes a minute
        let r = networkx_times(&path, (if m > 200_000 { 1 } else { 3 }, 3));
        let _ = std::fs::remove_file(&path);
        r
    } else {
        None
    };
    let pg = peers.planarg.and_then(|bin| {
        let path = tmp("pg.s6");
        std::fs::write(&path, to_sparse6(g) + "\n").expect("temp file");
        let r = planarg_time(bin, &path, reps.min(3));
        let _ = std::fs::remove_file(&path);
        r
    });
    let e2e = {
        let path = tmp("e2e.txt");
        std::fs::write(&path, edge_line(n, edges) + "\n").expect("temp file");
        let (t, ok) = best_of(reps.min(3), || {
            let recs = read_graphs(&path).expect("own edge list");
            planar_embedding(&recs[0].graph).is_some()
        });
        assert!(ok);
        let _ = std::fs::remove_file(&path);
        t.as_secs_f64()
    };
    (nx, pg, e2e)
}

/// The table of the two largest plantri sets of the shared data (all graphs
/// of a file, times summed).
fn plantri_sets(peers: &Peers) {
    println!("plantri sets (all graphs of the file; times summed):");
    println!(
        "{:>24} {:>6} | {:>12} {:>12} {:>12} | {:>12} {:>8} | {:>12}",
        "file", "graphs", "embed", "spqr", "canonical", "nx planar", "nx/ours", "planarg"
    );
    for name in ["polyhedral_n09.txt", "triangulations_n11.txt"] {
        let path = steinitz_testkit::data_path().join("graphs").join(name);
        let recs = match read_graphs(&path) {
            Ok(r) => r,
            Err(e) => {
                println!("{name}: cannot read: {e}");
                continue;
            }
        };
        let graphs: Vec<&Graph> = recs.iter().map(|r| &r.graph).collect();
        let (t_emb, ok) = best_of(5, || graphs.iter().all(|g| planar_embedding(g).is_some()));
        assert!(ok);
        let (t_spqr, _) = best_of(5, || {
            graphs
                .iter()
                .map(|g| triconnected_components(g).len())
                .sum::<usize>()
        });
        let (t_can, _) = best_of(3, || {
            graphs
                .iter()
                .filter(|g| canonical_code(g).is_some())
                .count()
        });
        let nx = if peers.networkx {
            let p = tmp("set.txt");
            let mut f = std::fs::File::create(&p).expect("temp file");
            for g in &graphs {
                let e: Vec<(usize, usize)> =
                    g.arcs().iter().map(|a| (a.ends[0], a.ends[1])).collect();
                writeln!(f, "{}", edge_line(g.node_count(), &e)).expect("write");
            }
            drop(f);
            let r = networkx_times(&p, (3, 3));
            let _ = std::fs::remove_file(&p);
            r
        } else {
            None
        };
        let pg = peers.planarg.and_then(|bin| {
            let p = tmp("set.g6");
            let text: String = graphs.iter().map(|g| to_graph6(g) + "\n").collect();
            std::fs::write(&p, text).expect("temp file");
            let r = planarg_time(bin, &p, 3);
            let _ = std::fs::remove_file(&p);
            r
        });
        println!(
            "{:>24} {:>6} | {} {} {} | {:>12} {:>8} | {:>12}",
            name,
            graphs.len(),
            ms(t_emb.as_secs_f64()),
            ms(t_spqr.as_secs_f64()),
            ms(t_can.as_secs_f64()),
            nx.map(|x| ms(x.0)).unwrap_or("n/a".into()),
            nx.map(|x| format!("{:7.0}x", x.0 / t_emb.as_secs_f64()))
                .unwrap_or("n/a".into()),
            pg.map(ms).unwrap_or("n/a".into()),
        );
    }
}
