//! Cross-check of the planarity verdict with networkx' `check_planarity` on
//! 200 random graphs, half planar by construction and half with random arcs
//! added (some of which stay planar). Needs `python3` with networkx (skipped
//! without, a failure without under `STEINITZ_TEST_ALL=1`).

mod choices;
mod planarity_common;

use planarity_common::{edge_line, random_planar};
use std::io::Write;
use std::process::Command;
use steinitz_graph::planarity::{planarity, verify_kuratowski, Planarity};
use steinitz_graph::Graph;
use steinitz_testkit::Rng;

#[test]
fn verdicts_agree_with_networkx() {
    if !steinitz_testkit::python_with("verdicts_agree_with_networkx", &["networkx"]) {
        return;
    }
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    let mut graphs = Vec::new();
    for i in 0..200 {
        let n = 5 + rng.below(60);
        let mut edges = random_planar(n, 0.2 + 0.4 * (rng.below(100) as f64 / 100.0), &mut rng);
        if i % 2 == 1 {
            for _ in 0..1 + rng.below(3) {
                let (u, v) = (rng.below(n), rng.below(n));
                if u != v && !edges.contains(&(u.min(v), u.max(v))) {
                    edges.push((u.min(v), u.max(v)));
                }
            }
        }
        graphs.push((n, edges));
    }
    let dir = steinitz_testkit::scratch("planarity_networkx");
    let path = dir.join("graphs.txt");
    {
        let mut f = std::fs::File::create(&path).unwrap();
        for (n, e) in &graphs {
            writeln!(f, "{}", edge_line(*n, e)).unwrap();
        }
    }
    let script = r#"
import sys, networkx as nx
for line in open(sys.argv[1]):
    t = list(map(int, line.split()))
    n, m = t[0], t[1]
    g = nx.Graph(); g.add_nodes_from(range(n))
    g.add_edges_from((t[2 + 2*i], t[3 + 2*i]) for i in range(m))
    print(1 if nx.check_planarity(g)[0] else 0)
"#;
    let out = Command::new("python3")
        .arg("-c")
        .arg(script)
        .arg(&path)
        .output()
        .expect("python3 must be installed for this test");
    let _ = std::fs::remove_dir_all(&dir);
    assert!(
        out.status.success(),
        "networkx run failed (pip install networkx): {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let verdicts: Vec<bool> = String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .map(|l| l.trim() == "1")
        .collect();
    assert_eq!(verdicts.len(), graphs.len());
    let mut nonplanar = 0;
    for ((n, e), nx_planar) in graphs.iter().zip(&verdicts) {
        let g = Graph::from_arcs(*n, e.iter().copied());
        match planarity(&g) {
            Planarity::Planar(emb) => {
                assert!(
                    *nx_planar,
                    "we say planar, networkx not: {}",
                    edge_line(*n, e)
                );
                assert_eq!(emb.euler_genus(), 0);
            }
            Planarity::NonPlanar(k) => {
                assert!(
                    !*nx_planar,
                    "we say non-planar, networkx planar: {}",
                    edge_line(*n, e)
                );
                assert!(verify_kuratowski(&g, &k));
                nonplanar += 1;
            }
        }
    }
    // the mix must really exercise both verdicts
    assert!(
        (30..=170).contains(&nonplanar),
        "only {nonplanar} non-planar graphs"
    );
}
