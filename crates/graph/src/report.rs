//! The graph report: connectivity, planarity, polyhedrality, decomposition
//! counts and a canonical form of one graph, as a serialisable struct with
//! a readable multi-line `Display`.

use crate::canonical::{graph_canonical_form, polyhedral_canon, GRAPH_CANON_BUDGET};
use crate::embedding_count::{embedding_factors, unique_given};
use crate::graph::{Graph, NodeId};
use crate::planarity::{connectivity_obstacle, first_obstacle, planarity, Planarity};
use crate::spqr::{
    is_triconnected, separation_pairs_of, triconnected_components, BlockSpqr, SpqrKind,
};
use serde::Serialize;
use std::fmt;

/// Largest arc count for which the report computes a polyhedral map code
/// (the search is O(m²) in the worst case).
pub const MAP_CANON_ARC_LIMIT: usize = 100_000;
/// Largest node count for which the report tries the general canonical form.
pub const GRAPH_CANON_NODE_LIMIT: usize = 2_000;
/// Largest arc count for which a Kuratowski subgraph is extracted (by
/// deletion, a few dozen planarity tests on the whole graph and more on
/// shrinking parts: about 2 s for a random planar graph of 1M arcs plus 3
/// crossing arcs, 12 s for a 700 × 700 grid whose certificate must run
/// along its border; `cargo bench -p steinitz-graph --bench kuratowski_bench`).
pub const KURATOWSKI_ARC_LIMIT: usize = 1 << 20;

/// Counts of the SPQR trees of all blocks together.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize)]
pub struct SpqrCounts {
    /// Blocks (biconnected components; a bridge is one).
    pub blocks: usize,
    /// S-nodes (cycles) over all blocks.
    pub s_nodes: usize,
    /// P-nodes (bonds) over all blocks; a bridge or a 2-node block is one.
    pub p_nodes: usize,
    /// R-nodes (triconnected skeletons) over all blocks.
    pub r_nodes: usize,
    /// Tree edges (pairs of twin virtual arcs) over all blocks.
    pub virtual_edges: usize,
}

/// Everything the report says about one graph.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct GraphReport {
    /// Number of nodes.
    pub vertices: usize,
    /// Number of arcs (parallel arcs and loops counted).
    pub edges: usize,
    /// No loops, no parallel arcs.
    pub simple: bool,
    /// One connected component (the empty graph counts as connected).
    pub connected: bool,
    /// Has a plane embedding.
    pub planar: bool,
    /// Connected, ≥ 2 nodes, no articulation point.
    pub biconnected: bool,
    /// 3-vertex-connected (≥ 4 nodes; underlying simple graph).
    pub triconnected: bool,
    /// Simple, planar and 3-connected: the graph of a convex polyhedron (Steinitz).
    pub polyhedral: bool,
    /// When not polyhedral: the first reason, naming the node(s) in the way
    /// (see [`crate::planarity::NotPolyhedral`]).
    pub why_not_polyhedral: Option<String>,
    /// Number of articulation points.
    pub articulation_points: usize,
    /// Number of biconnected components (a bridge counts as one).
    pub biconnected_components: usize,
    /// Number of distinct separation pairs that are poles of virtual arcs of
    /// the blocks' SPQR trees (non-adjacent pairs of one cycle not counted).
    pub separation_pairs: usize,
    /// SPQR tree counts summed over the blocks.
    pub spqr: SpqrCounts,
    /// Node counts of the R-node skeletons — the 3-connected parts — largest first.
    pub rigid_part_sizes: Vec<usize>,
    /// Faces of the plane embedding (connected planar graphs only).
    pub faces: Option<usize>,
    /// Planar graphs only: every connected component has one plane
    /// embedding up to mirror image (Whitney: every 3-connected one does).
    pub embedding_unique: Option<bool>,
    /// Planar graphs only: the number of plane embeddings (rotation systems,
    /// an embedding and its mirror image counted apart), in decimal; absent
    /// above 2¹²⁸ (see the notes; [`crate::embedding_count()`] gives any size).
    pub embeddings: Option<String>,
    /// `"K5"` or `"K33"` for non-planar graphs (when extracted).
    pub kuratowski: Option<String>,
    /// Number of arcs of that Kuratowski subgraph.
    pub kuratowski_arcs: Option<usize>,
    /// Order of the automorphism group (polyhedral graphs only).
    pub automorphisms: Option<u64>,
    /// What `canonical` is: `"polyhedral-map"` (map code of the unique
    /// embedding, mirrors allowed) or `"graph"` (individualisation–refinement
    /// canonical arc list).
    pub canonical_kind: Option<String>,
    /// A canonical form, equal exactly for isomorphic graphs.
    pub canonical: Option<String>,
    /// Why `canonical` or `kuratowski` is missing, when it is.
    pub notes: Vec<String>,
}

/// The original nodes of each R-node skeleton (3-connected part) over all
/// blocks, each sorted; largest parts first.
pub fn rigid_parts(g: &Graph) -> Vec<Vec<NodeId>> {
    let mut parts: Vec<Vec<NodeId>> = triconnected_components(g)
        .iter()
        .flat_map(|b| b.tree.nodes.iter())
        .filter(|t| t.kind == SpqrKind::R)
        .map(|t| {
            let mut v = t.skeleton.nodes.clone();
            v.sort_unstable();
            v
        })
        .collect();
    parts.sort_by(|a, b| b.len().cmp(&a.len()).then(a.cmp(b)));
    parts
}

/// Builds the report of `g`.
pub fn report(g: &Graph) -> GraphReport {
    let mut notes = Vec::new();
    let n = g.node_count();
    let m = g.arc_count();
    let simple = g.is_simple();
    let (component, component_count) = g.components();
    let connected = component_count <= 1;
    // one block search for the cut nodes, the blocks and their SPQR trees
    let search = crate::biconnected::block_search(g);
    let articulation_points = search.is_cut.iter().filter(|&&c| c).count();
    let block_count = search.blocks.len();
    let biconnected = n >= 2 && connected && articulation_points == 0;
    let trees = crate::spqr::triconnected_components_of_blocks(g, search.blocks, &search.disc);
    let (spqr, rigid_part_sizes) = spqr_counts(&trees);
    let pairs = separation_pairs_of(&trees);
    // a simple graph is 3-connected exactly when it is one block whose SPQR
    // tree is a single R-node; a multigraph's parallel arcs add P-nodes, so
    // it is asked about its simple graph
    let triconnected = if simple {
        n >= 4
            && biconnected
            && trees.len() == 1
            && trees[0].tree.nodes.len() == 1
            && trees[0].tree.nodes[0].kind == SpqrKind::R
    } else {
        is_triconnected(g)
    };
    let plane = plane_facts(g, connected, &mut notes);
    // the reason from the facts above, in polyhedral_check's order
    let obstacle = first_obstacle(
        g,
        || triconnected,
        || connectivity_obstacle(g, &component, &search.is_cut, &pairs),
        || plane.planar,
    );
    let polyhedral = obstacle.is_ok();
    let why_not_polyhedral = obstacle.err().map(|why| why.to_string());
    let (mut embedding_unique, mut embeddings) = (None, None);
    if plane.planar {
        let factors = embedding_factors(g, &trees, &component);
        embedding_unique = Some(unique_given(component_count, &factors));
        let count = factors
            .iter()
            .try_fold(1u128, |p, &(_, x)| p.checked_mul(u128::from(x)));
        match count {
            Some(c) => embeddings = Some(c.to_string()),
            None => notes.push("more than 2^128 plane embeddings: count not printed".to_string()),
        }
    }
    let canon = canonical_facts(g, polyhedral, &mut notes);
    GraphReport {
        vertices: n,
        edges: m,
        simple,
        connected,
        planar: plane.planar,
        biconnected,
        triconnected,
        polyhedral,
        why_not_polyhedral,
        articulation_points,
        biconnected_components: block_count,
        separation_pairs: pairs.len(),
        spqr,
        rigid_part_sizes,
        faces: plane.faces,
        embedding_unique,
        embeddings,
        kuratowski: plane.kuratowski,
        kuratowski_arcs: plane.kuratowski_arcs,
        automorphisms: canon.automorphisms,
        canonical_kind: canon.kind,
        canonical: canon.code,
        notes,
    }
}

/// The SPQR node counts over all blocks' trees, and the node counts of the
/// R-nodes' skeletons, largest first.
fn spqr_counts(trees: &[BlockSpqr]) -> (SpqrCounts, Vec<usize>) {
    let mut spqr = SpqrCounts::default();
    let mut rigid_part_sizes = Vec::new();
    for b in trees {
        let s = b.tree.summary();
        spqr.blocks += 1;
        spqr.s_nodes += s.s_nodes;
        spqr.p_nodes += s.p_nodes;
        spqr.r_nodes += s.r_nodes;
        spqr.virtual_edges += s.virtual_edges;
        for t in &b.tree.nodes {
            if t.kind == SpqrKind::R {
                rigid_part_sizes.push(t.skeleton.nodes.len());
            }
        }
    }
    rigid_part_sizes.sort_unstable_by(|a, b| b.cmp(a));
    (spqr, rigid_part_sizes)
}

/// What the planarity test tells the report.
struct PlaneFacts {
    planar: bool,
    /// Faces of the embedding, for a connected planar graph.
    faces: Option<usize>,
    /// The Kuratowski graph a non-planar graph contains, when extracted.
    kuratowski: Option<String>,
    /// The arcs of that subdivision.
    kuratowski_arcs: Option<usize>,
}

/// Planarity, faces and (up to [`KURATOWSKI_ARC_LIMIT`] arcs) the
/// Kuratowski subgraph of `g`; a skipped extraction is noted.
fn plane_facts(g: &Graph, connected: bool, notes: &mut Vec<String>) -> PlaneFacts {
    let mut facts = PlaneFacts {
        planar: false,
        faces: None,
        kuratowski: None,
        kuratowski_arcs: None,
    };
    let embedding = if g.arc_count() <= KURATOWSKI_ARC_LIMIT {
        match planarity(g) {
            Planarity::Planar(e) => Some(e),
            Planarity::NonPlanar(k) => {
                facts.kuratowski = Some(k.kind.to_string());
                facts.kuratowski_arcs = Some(k.arcs.len());
                None
            }
        }
    } else {
        let e = crate::planarity::planar_embedding(g);
        if e.is_none() {
            notes.push(format!(
                "Kuratowski subgraph not extracted: more than {KURATOWSKI_ARC_LIMIT} arcs"
            ));
        }
        e
    };
    if let Some(e) = embedding {
        facts.planar = true;
        if connected {
            facts.faces = Some(e.face_index().1.max(1));
        }
    }
    facts
}

/// The canonical form the report prints and its kind, with the
/// automorphism count of a polyhedral graph.
struct CanonicalFacts {
    automorphisms: Option<u64>,
    code: Option<String>,
    kind: Option<String>,
}

/// The polyhedral map's canonical code (up to [`MAP_CANON_ARC_LIMIT`] arcs)
/// or, for any other graph up to [`GRAPH_CANON_NODE_LIMIT`] nodes, the
/// general canonical form; what is skipped is noted.
fn canonical_facts(g: &Graph, polyhedral: bool, notes: &mut Vec<String>) -> CanonicalFacts {
    let mut facts = CanonicalFacts {
        automorphisms: None,
        code: None,
        kind: None,
    };
    if polyhedral {
        if g.arc_count() <= MAP_CANON_ARC_LIMIT {
            if let Some(c) = polyhedral_canon(g) {
                facts.automorphisms = Some(u64::try_from(c.automorphisms).unwrap_or(u64::MAX));
                facts.code = Some(c.code);
                facts.kind = Some("polyhedral-map".to_string());
            }
        } else {
            notes.push(format!(
                "canonical form skipped: more than {MAP_CANON_ARC_LIMIT} arcs"
            ));
        }
    } else if g.node_count() <= GRAPH_CANON_NODE_LIMIT {
        match graph_canonical_form(g, GRAPH_CANON_BUDGET) {
            Ok(c) => {
                facts.code = Some(c);
                facts.kind = Some("graph".to_string());
            }
            Err(e) => notes.push(format!("canonical form not computed: {e}")),
        }
    } else {
        notes.push(format!(
            "canonical form skipped: more than {GRAPH_CANON_NODE_LIMIT} nodes and not polyhedral"
        ));
    }
    facts
}

fn yes(b: bool) -> &'static str {
    if b {
        "yes"
    } else {
        "no"
    }
}

impl fmt::Display for GraphReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(f, "vertices                {}", self.vertices)?;
        writeln!(f, "edges                   {}", self.edges)?;
        writeln!(f, "simple                  {}", yes(self.simple))?;
        writeln!(f, "connected               {}", yes(self.connected))?;
        write!(f, "planar                  {}", yes(self.planar))?;
        match (&self.kuratowski, self.kuratowski_arcs) {
            (Some(k), Some(a)) => writeln!(f, " (Kuratowski subgraph: subdivided {k}, {a} arcs)")?,
            _ => match self.faces {
                Some(1) => writeln!(f, " (1 face)")?,
                Some(fc) => writeln!(f, " ({fc} faces)")?,
                None => writeln!(f)?,
            },
        }
        if let Some(unique) = self.embedding_unique {
            let count = self.embeddings.as_deref().unwrap_or("more than 2^128");
            let what = if unique {
                "unique up to mirror image"
            } else {
                "not unique"
            };
            writeln!(f, "plane embeddings        {count} ({what})")?;
        }
        writeln!(f, "biconnected             {}", yes(self.biconnected))?;
        writeln!(f, "triconnected            {}", yes(self.triconnected))?;
        match &self.why_not_polyhedral {
            Some(why) => writeln!(f, "polyhedral              no: {why}")?,
            None => writeln!(f, "polyhedral              {}", yes(self.polyhedral))?,
        }
        writeln!(f, "articulation points     {}", self.articulation_points)?;
        writeln!(f, "biconnected components  {}", self.biconnected_components)?;
        writeln!(f, "separation pairs        {}", self.separation_pairs)?;
        writeln!(
            f,
            "SPQR trees              {} block(s): {} S, {} P, {} R, {} virtual edge pair(s)",
            self.spqr.blocks,
            self.spqr.s_nodes,
            self.spqr.p_nodes,
            self.spqr.r_nodes,
            self.spqr.virtual_edges
        )?;
        if !self.rigid_part_sizes.is_empty() {
            let s: Vec<String> = self
                .rigid_part_sizes
                .iter()
                .map(ToString::to_string)
                .collect();
            writeln!(f, "3-connected parts       sizes {}", s.join(", "))?;
        }
        if let Some(a) = self.automorphisms {
            writeln!(f, "automorphisms           {a}")?;
        }
        match (&self.canonical_kind, &self.canonical) {
            (Some(k), Some(c)) => {
                let shown: String = c.chars().take(120).collect();
                let more = if c.len() > shown.len() { " …" } else { "" };
                writeln!(f, "canonical ({k}) {shown}{more}")?;
            }
            _ => writeln!(f, "canonical               (none)")?,
        }
        for note in &self.notes {
            writeln!(f, "note: {note}")?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn cube_report() {
        let cube = crate::fixtures::cube();
        let r = report(&cube);
        assert!(r.planar && r.polyhedral && r.triconnected && r.biconnected);
        assert_eq!(r.faces, Some(6));
        assert_eq!(r.automorphisms, Some(48));
        assert_eq!(r.canonical_kind.as_deref(), Some("polyhedral-map"));
        assert_eq!(r.spqr.r_nodes, 1);
        assert_eq!(r.embedding_unique, Some(true));
        assert_eq!(r.embeddings.as_deref(), Some("2"));
        let text = r.to_string();
        assert!(text.contains("polyhedral              yes"), "{text}");
        assert!(
            text.contains("plane embeddings        2 (unique up to mirror image)"),
            "{text}"
        );
    }

    #[test]
    fn embedding_counts_beyond_128_bits_are_left_to_the_library() {
        // a bond of 40 parallel arcs has 39! > 2^128 embeddings
        let bond = Graph::from_arcs(2, [(0, 1); 40]);
        let r = report(&bond);
        assert_eq!(r.embedding_unique, Some(false));
        assert_eq!(r.embeddings, None);
        assert!(r.notes.iter().any(|n| n.contains("2^128")), "{:?}", r.notes);
        let exact = crate::embedding_count(&bond).expect("planar");
        assert_eq!(
            exact.to_string(),
            "20397882081197443358640281739902897356800000000"
        );
    }

    #[test]
    fn k33_and_a_path() {
        let k33 = Graph::from_arcs(6, (0..3).flat_map(|u| (3..6).map(move |v| (u, v))));
        let r = report(&k33);
        assert!(!r.planar && !r.polyhedral && r.triconnected);
        assert_eq!((r.embedding_unique, r.embeddings.as_deref()), (None, None));
        assert_eq!(r.kuratowski.as_deref(), Some("K33"));
        assert_eq!(r.canonical_kind.as_deref(), Some("graph"));
        let path = Graph::from_arcs(4, [(0, 1), (1, 2), (2, 3)]);
        let r = report(&path);
        assert!(r.planar && !r.biconnected);
        assert_eq!(r.articulation_points, 2);
        assert_eq!(r.biconnected_components, 3);
        assert_eq!(r.faces, Some(1));
        assert_eq!(r.embedding_unique, Some(true));
        assert_eq!(r.embeddings.as_deref(), Some("1"));
    }
}
