//! Cross-check of the exact realizations against polymake.
//!
//! For a sample of small polyhedral graphs and triangulations, and every
//! method that applies, one polymake process (`tests/polymake_check.pl`):
//!
//! 1. recomputes the convex hull of our exact rational points and reports
//!    its dimension, vertices, f-vector, graph and facets, which must be
//!    exactly ours: every point a vertex, the input graph's edges with the
//!    same labels, our faces as the facets' vertex sets;
//! 2. runs polymake's own `tutte_lifting` on the input graph and recomputes
//!    the hull of the points it returns, whose f-vector must equal ours and
//!    whose graph must be the input graph (same labels, same canonical code,
//!    and isomorphic by polymake's own test). polymake's lifting needs a
//!    triangular face; for graphs without one its refusal is checked.
//!
//! Without polymake (`apt-get install polymake`, as `tools/test.sh` does) or
//! the shared data the test is skipped and says so; under
//! `STEINITZ_TEST_ALL=1` it fails instead.

use std::collections::BTreeSet;
use std::path::Path;
use std::process::Command;
use steinitz_exact::number::rational_to_string;
use steinitz_graph::canonical::canonical_code;
use steinitz_graph::formats::{read_graphs, GraphRecord};
use steinitz_graph::Graph;
use steinitz_realize::triangulation::{embedding_faces, graph_edges};
use steinitz_realize::{realize_polyhedral_graph, Method, Realization};

/// One realization to cross-check.
struct Case {
    /// Where it comes from: file, line, method.
    name: String,
    /// The input graph.
    graph: Graph,
    /// Our certified realization.
    ours: Realization,
    /// Whether polymake's `tutte_lifting` is run on this graph (once per graph).
    tutte: bool,
}

/// Realizes every `step`-th graph of the shared data file `file` (in the
/// folder `data`), and every graph without a triangular face (which
/// polymake's `tutte_lifting` refuses), by each of `methods`.
fn sample(data: &Path, file: &str, step: usize, methods: &[Method], cases: &mut Vec<Case>) {
    let recs = read_graphs(&data.join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
    assert!(!recs.is_empty(), "{file} is empty");
    let no_triangle = |rec: &GraphRecord| {
        let emb = rec
            .embedding
            .as_ref()
            .expect("plantri files carry embeddings");
        embedding_faces(emb).iter().all(|f| f.len() > 3)
    };
    for (i, rec) in recs.iter().enumerate() {
        if i % step != 0 && !no_triangle(rec) {
            continue;
        }
        for (k, &m) in methods.iter().enumerate() {
            let ours = realize_polyhedral_graph(&rec.graph, rec.embedding.as_ref(), m)
                .unwrap_or_else(|e| panic!("{file} line {} by {m}: {e}", rec.line));
            assert!(ours.certificate.certified);
            cases.push(Case {
                name: format!("{file}:{} by {m}", rec.line),
                graph: rec.graph.clone(),
                ours,
                tutte: k == 0,
            });
        }
    }
}

/// The cases file read by `polymake_check.pl` (format described there).
fn cases_file(cases: &[Case]) -> String {
    let mut out = String::new();
    for (id, c) in cases.iter().enumerate() {
        let edges = graph_edges(&c.graph);
        let mut line = format!(
            "case {id} {} {} {}",
            u8::from(c.tutte),
            c.ours.positions.len(),
            edges.len()
        );
        for p in &c.ours.positions {
            for x in p.coords() {
                line.push(' ');
                line.push_str(&rational_to_string(&x));
            }
        }
        for (a, b) in edges {
            line.push_str(&format!(" {a} {b}"));
        }
        out.push_str(&line);
        out.push('\n');
    }
    out
}

/// Runs polymake on the script and cases file; its standard output.
fn run_polymake(script: &Path, cases: &Path) -> String {
    let out = Command::new("polymake")
        .arg("--script")
        .arg(script)
        .arg(cases)
        .output()
        .unwrap_or_else(|e| panic!("cannot run polymake: {e}"));
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "polymake failed ({}):\nstdout:\n{stdout}\nstderr:\n{}",
        out.status,
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

/// One output line of the script as (key, value) fields after `kind id`.
struct Reply<'a> {
    fields: Vec<(&'a str, &'a str)>,
    line: &'a str,
}

impl<'a> Reply<'a> {
    /// Splits `key value key value ...` into fields, a value being every
    /// word up to the next key (edge lists and f-vectors contain spaces).
    fn parse(line: &'a str, rest: &'a str, keys: &[&str]) -> Reply<'a> {
        let mut fields: Vec<(&'a str, &'a str)> = Vec::new();
        let mut key: Option<(&'a str, usize)> = None;
        let mut at = 0;
        for w in rest.split(' ') {
            if keys.contains(&w) {
                if let Some((k, from)) = key {
                    fields.push((k, rest[from..at].trim()));
                }
                key = Some((w, (at + w.len()).min(rest.len())));
            }
            at += w.len() + 1;
        }
        if let Some((k, from)) = key {
            fields.push((k, rest[from..].trim()));
        }
        Reply { fields, line }
    }

    fn get(&self, key: &str) -> &'a str {
        self.fields
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, v)| *v)
            .unwrap_or_else(|| panic!("no '{key}' in polymake line: {}", self.line))
    }

    fn number(&self, key: &str) -> usize {
        self.get(key)
            .parse()
            .unwrap_or_else(|_| panic!("'{key}' is not a number in: {}", self.line))
    }

    fn numbers(&self, key: &str, sep: char) -> Vec<usize> {
        let v = self.get(key);
        if v.is_empty() {
            return Vec::new();
        }
        v.split(sep)
            .map(|s| {
                s.trim()
                    .parse()
                    .unwrap_or_else(|_| panic!("bad '{key}' in: {}", self.line))
            })
            .collect()
    }

    /// Edges `a-b` relabelled by `map`, as sorted `(min, max)` pairs.
    fn edges(&self, map: &[usize]) -> Vec<(usize, usize)> {
        let mut e: Vec<(usize, usize)> = self
            .get("edges")
            .split_whitespace()
            .map(|ab| {
                let (a, b) = ab
                    .split_once('-')
                    .unwrap_or_else(|| panic!("bad edge '{ab}' in: {}", self.line));
                let a = map[a.parse::<usize>().expect("edge end")];
                let b = map[b.parse::<usize>().expect("edge end")];
                (a.min(b), a.max(b))
            })
            .collect();
        e.sort_unstable();
        e
    }
}

const HULL_KEYS: [&str; 7] = ["dim", "nv", "fv", "map", "labels", "edges", "facets"];
const TUTTE_KEYS: [&str; 8] = [
    "ok", "fv", "hull_dim", "hull_nv", "hull_fv", "map", "edges", "iso",
];

/// Our f-vector: vertices, edges, faces.
fn f_vector(c: &Case) -> Vec<usize> {
    vec![
        c.ours.positions.len(),
        graph_edges(&c.graph).len(),
        c.ours.faces.len(),
    ]
}

/// Checks that `map` sends hull vertices one-to-one onto all `n` points.
fn assert_permutation(map: &[usize], n: usize, what: &str) {
    let mut sorted = map.to_vec();
    sorted.sort_unstable();
    assert_eq!(
        sorted,
        (0..n).collect::<Vec<_>>(),
        "{what}: hull vertices are not exactly the points (map {map:?})"
    );
}

fn check_hull(c: &Case, r: &Reply) {
    let n = c.ours.positions.len();
    let what = format!("{}: polymake hull of our points", c.name);
    assert_eq!(r.number("dim"), 3, "{what}: {}", r.line);
    assert_eq!(r.number("nv"), n, "{what}: not every point is a vertex");
    assert_eq!(r.numbers("fv", ' '), f_vector(c), "{what}: f-vector");
    let map = r.numbers("map", ',');
    assert_permutation(&map, n, &what);
    assert_eq!(r.numbers("labels", ','), map, "{what}: VERTEX_LABELS");
    assert_eq!(r.edges(&map), graph_edges(&c.graph), "{what}: edges");
    let facets: BTreeSet<BTreeSet<usize>> = r
        .get("facets")
        .split('|')
        .map(|f| {
            f.split(',')
                .map(|v| map[v.parse::<usize>().expect("facet vertex")])
                .collect()
        })
        .collect();
    let faces: BTreeSet<BTreeSet<usize>> = c
        .ours
        .faces
        .iter()
        .map(|f| f.iter().copied().collect())
        .collect();
    assert_eq!(facets, faces, "{what}: facets");
}

/// Whether some face of our realization is a triangle.
fn has_triangle(c: &Case) -> bool {
    c.ours.faces.iter().any(|f| f.len() == 3)
}

/// Checks polymake's refusal `message` to lift a graph: only graphs without
/// a triangular face may be refused.
fn check_tutte_refusal(c: &Case, message: &str) {
    assert!(
        !has_triangle(c) && message.contains("must contain a triangle"),
        "{}: polymake tutte_lifting failed: {message}",
        c.name
    );
}

fn check_tutte(c: &Case, r: &Reply) {
    let n = c.ours.positions.len();
    let what = format!("{}: polymake tutte_lifting", c.name);
    assert_eq!(r.numbers("fv", ' '), f_vector(c), "{what}: f-vector");
    assert_eq!(r.number("hull_dim"), 3, "{what}: {}", r.line);
    assert_eq!(
        r.number("hull_nv"),
        n,
        "{what}: not every lifted point is a vertex"
    );
    assert_eq!(
        r.numbers("hull_fv", ' '),
        f_vector(c),
        "{what}: recomputed f-vector"
    );
    let map = r.numbers("map", ',');
    assert_permutation(&map, n, &what);
    let edges = r.edges(&map);
    assert_eq!(edges, graph_edges(&c.graph), "{what}: recomputed edges");
    let theirs = Graph::from_arcs(n, edges);
    assert_eq!(
        canonical_code(&theirs),
        canonical_code(&c.graph),
        "{what}: canonical code"
    );
    assert!(canonical_code(&theirs).is_some(), "{what}: not polyhedral");
    assert_eq!(r.get("iso"), "1", "{what}: polymake's isomorphic()");
}

#[test]
fn polymake_agrees_with_our_realizations_and_with_its_tutte_lifting() {
    let test = "polymake_agrees_with_our_realizations_and_with_its_tutte_lifting";
    let data = steinitz_testkit::require_data!(test);
    if !steinitz_testkit::program(test, "polymake", &["--version"]) {
        return;
    }
    let mut cases = Vec::new();
    for n in 4..=7 {
        sample(
            &data,
            &format!("graphs/polyhedral_n{n:02}.txt"),
            1,
            &[Method::TutteLift],
            &mut cases,
        );
    }
    sample(
        &data,
        "graphs/polyhedral_n08.txt",
        5,
        &[Method::TutteLift],
        &mut cases,
    );
    sample(
        &data,
        "graphs/polyhedral_n09.txt",
        50,
        &[Method::TutteLift],
        &mut cases,
    );
    for n in 4..=8 {
        sample(
            &data,
            &format!("graphs/triangulations_n{n:02}.txt"),
            1,
            &[Method::ShapiroTal, Method::TutteLift],
            &mut cases,
        );
    }

    let dir = Path::new(env!("CARGO_TARGET_TMPDIR"));
    let cases_path = dir.join("polymake_crosscheck_cases.txt");
    std::fs::write(&cases_path, cases_file(&cases)).expect("write the cases file");
    let script = Path::new(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/tests/polymake_check.pl"
    ));
    let stdout = run_polymake(script, &cases_path);

    let mut hulls = vec![false; cases.len()];
    let mut tuttes = vec![false; cases.len()];
    let mut lifted = 0;
    let mut done = None;
    for line in stdout.lines() {
        let (kind, rest) = line.split_once(' ').unwrap_or((line, ""));
        if kind == "done" {
            done = Some(rest.trim().parse::<usize>().expect("done count"));
            continue;
        }
        if kind != "hull" && kind != "tutte" {
            continue;
        }
        let (id, rest) = rest.split_once(' ').unwrap_or((rest, ""));
        let id: usize = id.parse().unwrap_or_else(|_| panic!("bad id: {line}"));
        let c = &cases[id];
        if kind == "hull" {
            check_hull(c, &Reply::parse(line, rest, &HULL_KEYS));
            hulls[id] = true;
        } else {
            assert!(c.tutte, "unexpected tutte line: {line}");
            if let Some(message) = rest.strip_prefix("err ") {
                check_tutte_refusal(c, message);
            } else {
                check_tutte(c, &Reply::parse(line, rest, &TUTTE_KEYS));
                lifted += 1;
            }
            tuttes[id] = true;
        }
    }
    assert_eq!(done, Some(cases.len()), "polymake output:\n{stdout}");
    for (id, c) in cases.iter().enumerate() {
        assert!(hulls[id], "no hull line for {}", c.name);
        assert_eq!(tuttes[id], c.tutte, "tutte line for {}", c.name);
    }
    let graphs = cases.iter().filter(|c| c.tutte).count();
    // all 44 with n <= 7; every 5th n = 8 and the cube (the only one without
    // a triangular face); every 50th n = 9; both methods on the 23
    // triangulations n <= 8
    assert_eq!(graphs, 44 + (52 + 1) + 53 + 23);
    assert_eq!(cases.len(), graphs + 23);
    // polymake lifts every graph with a triangular face (refusals of the
    // others are checked above)
    let with_triangle = cases.iter().filter(|c| c.tutte && has_triangle(c)).count();
    assert_eq!(lifted, with_triangle, "{lifted} of {graphs} lifted");
    assert_eq!(graphs - with_triangle, 1, "the cube is refused");
    eprintln!(
        "polymake cross-check: {} realizations of {graphs} graphs, {lifted} lifted by polymake",
        cases.len()
    );
}
