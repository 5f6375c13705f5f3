//! Canonical forms: of planar maps (rotation systems), of 3-connected planar
//! graphs, and — by a small individualisation–refinement search — of
//! arbitrary small multigraphs.
//!
//! **Map codes** (Weinberg style). From a starting dart `d` and an
//! orientation (forward = the rotation order, backward = its mirror), the
//! nodes are numbered in breadth-first order: the tail of `d` is 1, and each
//! node's darts are read around it starting at its *reference dart* (for the
//! start node `d`, for any other node the twin of the dart that discovered
//! it); a head seen for the first time gets the next number. The code lists,
//! node by node, the numbers of the heads, each node's list closed by a 0.
//! For maps with loops or parallel arcs every entry is followed by the
//! position of the twin dart around the head, counted from the head's
//! reference dart, so that the code determines the rooted map. The
//! canonical code is the lexicographically smallest code over all starting
//! darts (and both orientations when mirror images count as equal); the
//! number of starts achieving it is the number of map automorphisms.
//!
//! By Whitney's theorem a 3-connected planar graph has one embedding up to
//! mirror image, so the map code of its embedding with mirrors allowed is a
//! canonical form of the graph ([`canonical_code`]), equal exactly for
//! isomorphic graphs, as in plantri's classes.

use crate::embedding::{twin, DartId, Embedding};
use crate::graph::{Graph, NodeId};
use crate::planarity::{is_polyhedral, planar_embedding};
use thiserror::Error;

/// Why a canonical form could not be computed.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
pub enum CanonicalError {
    /// The search tree exceeded its node budget (highly symmetric large graph).
    #[error("canonical labelling gave up after {0} search nodes")]
    BudgetExceeded(usize),
}

/// The canonical code of a connected or disconnected map, and its automorphism count.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MapCanon {
    /// The canonical code as a string (see [`map_canonical_code`]).
    pub code: String,
    /// Number of (starting dart, orientation) pairs achieving the canonical
    /// code: the order of the map's automorphism group (orientation-reversing
    /// ones included when mirrors are allowed). For a disconnected map the
    /// product over components times the permutations of equal components.
    pub automorphisms: u128,
}

/// Scratch space for code generation, reused across starting darts.
struct Coder<'a> {
    emb: &'a Embedding,
    simple: bool,
    number: Vec<u32>,
    refd: Vec<DartId>,
    order: Vec<NodeId>,
    code: Vec<u32>,
}

/// Result of comparing a code under construction with the best so far.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Cmp {
    Less,
    Equal,
}

impl<'a> Coder<'a> {
    fn new(emb: &'a Embedding, simple: bool) -> Self {
        Coder {
            emb,
            simple,
            number: vec![u32::MAX; emb.node_count()],
            refd: vec![0; emb.node_count()],
            order: Vec::new(),
            code: Vec::new(),
        }
    }

    /// Dart `k` steps from `d` around its tail in the given orientation.
    fn step(&self, d: DartId, k: usize, forward: bool) -> DartId {
        let r = self.emb.rotation(self.emb.tail(d));
        let p = self.emb.position(d);
        let deg = r.len();
        if forward {
            r[(p + k) % deg]
        } else {
            r[(p + deg - k % deg) % deg]
        }
    }

    /// Offset of `d` from `base` around their common tail in the orientation.
    fn offset(&self, base: DartId, d: DartId, forward: bool) -> u32 {
        let deg = self.emb.rotation(self.emb.tail(d)).len();
        let (pb, pd) = (self.emb.position(base), self.emb.position(d));
        (if forward {
            (pd + deg - pb) % deg
        } else {
            (pb + deg - pd) % deg
        }) as u32
    }

    /// Builds the code from `d0`; returns `None` as soon as it exceeds `best`.
    fn run(&mut self, d0: DartId, forward: bool, best: Option<&[u32]>) -> Option<Cmp> {
        for &v in &self.order {
            self.number[v] = u32::MAX;
        }
        self.order.clear();
        self.code.clear();
        let mut cmp = if best.is_some() {
            Cmp::Equal
        } else {
            Cmp::Less
        };
        let start = self.emb.tail(d0);
        self.number[start] = 0;
        self.refd[start] = d0;
        self.order.push(start);
        let mut i = 0;
        macro_rules! emit {
            ($x:expr) => {{
                let x: u32 = $x;
                if cmp == Cmp::Equal {
                    let b = best.expect("Equal only with a best code");
                    let pos = self.code.len();
                    match b.get(pos) {
                        Some(&y) if x > y => return None,
                        Some(&y) if x < y => cmp = Cmp::Less,
                        Some(_) => {}
                        None => return None,
                    }
                }
                self.code.push(x);
            }};
        }
        while i < self.order.len() {
            let v = self.order[i];
            i += 1;
            let deg = self.emb.rotation(v).len();
            let r = self.refd[v];
            for k in 0..deg {
                let d = self.step(r, k, forward);
                let w = self.emb.head(d);
                if self.number[w] == u32::MAX {
                    self.number[w] = self.order.len() as u32;
                    self.refd[w] = twin(d);
                    self.order.push(w);
                }
                emit!(self.number[w] + 1);
                if !self.simple {
                    let off = self.offset(self.refd[w], twin(d), forward);
                    emit!(off);
                }
            }
            emit!(0);
        }
        if cmp == Cmp::Equal && best.is_some_and(|b| b.len() != self.code.len()) {
            cmp = Cmp::Less; // a shorter code (cannot happen within one component)
        }
        Some(cmp)
    }
}

/// Isomorphism-invariant key of a dart used to restrict the starting darts:
/// degrees of tail and head and lengths of the faces on either side.
fn dart_key(
    emb: &Embedding,
    face: &[usize],
    face_len: &[usize],
    d: DartId,
    forward: bool,
) -> [usize; 4] {
    let (l, r) = (face_len[face[d]], face_len[face[twin(d)]]);
    let (a, b) = if forward { (l, r) } else { (r, l) };
    [
        emb.rotation(emb.tail(d)).len(),
        emb.rotation(emb.head(d)).len(),
        a,
        b,
    ]
}

/// Canonical code (as numbers) of the connected component given by its darts.
fn component_code(
    emb: &Embedding,
    darts: &[DartId],
    allow_mirror: bool,
    simple: bool,
    face: &[usize],
    face_len: &[usize],
) -> (Vec<u32>, u128) {
    let orientations: &[bool] = if allow_mirror {
        &[true, false]
    } else {
        &[true]
    };
    let mut min_key = [usize::MAX; 4];
    for &d in darts {
        for &o in orientations {
            min_key = min_key.min(dart_key(emb, face, face_len, d, o));
        }
    }
    let mut coder = Coder::new(emb, simple);
    let mut best: Option<Vec<u32>> = None;
    let mut count = 0u128;
    for &d in darts {
        for &o in orientations {
            if dart_key(emb, face, face_len, d, o) != min_key {
                continue;
            }
            match coder.run(d, o, best.as_deref()) {
                None => {}
                Some(Cmp::Less) => {
                    best = Some(coder.code.clone());
                    count = 1;
                }
                Some(Cmp::Equal) => count += 1,
            }
        }
    }
    (best.unwrap_or_default(), count)
}

fn format_code(code: &[u32]) -> String {
    let mut s = String::with_capacity(code.len() * 3);
    let mut first = true;
    for &x in code {
        if x == 0 {
            s.push(';');
            first = true;
        } else {
            if !first {
                s.push('.');
            }
            s.push_str(&x.to_string());
            first = false;
        }
    }
    s
}

/// Canonical code and automorphism count of a map. The string is
/// `"<n> <m> <kind>|"` followed by the components' codes in sorted order,
/// `|`-separated (an isolated node is `()`); `kind` is `s` for simple maps
/// (head numbers only) and `t` for maps with loops or parallel arcs (head
/// number and twin offset, interleaved; offsets shifted by one). Within a
/// component, node lists are `.`-separated numbers closed by `;`. Two maps
/// get equal codes exactly when they are isomorphic as maps (each component
/// mirrored independently when `allow_mirror`).
pub fn map_canonical(emb: &Embedding, allow_mirror: bool) -> MapCanon {
    let n = emb.node_count();
    let g = emb.graph();
    let simple = g.is_simple();
    let (face, fcount) = emb.face_index();
    let mut face_len = vec![0usize; fcount];
    for &f in &face {
        face_len[f] += 1;
    }
    // components by darts
    let mut comp = vec![usize::MAX; n];
    let mut comps: Vec<Vec<DartId>> = Vec::new();
    let mut isolated = 0usize;
    for s in 0..n {
        if comp[s] != usize::MAX {
            continue;
        }
        if emb.rotation(s).is_empty() {
            isolated += 1;
            comp[s] = usize::MAX - 1;
            continue;
        }
        let id = comps.len();
        let mut darts = Vec::new();
        let mut stack = vec![s];
        comp[s] = id;
        while let Some(v) = stack.pop() {
            for &d in emb.rotation(v) {
                darts.push(d);
                let w = emb.head(d);
                if comp[w] == usize::MAX {
                    comp[w] = id;
                    stack.push(w);
                }
            }
        }
        comps.push(darts);
    }
    let mut codes: Vec<(String, u128)> = comps
        .iter()
        .map(|darts| {
            let (mut code, count) =
                component_code(emb, darts, allow_mirror, simple, &face, &face_len);
            if !simple {
                // shift offsets (odd positions within an entry pair) so 0 stays the separator
                let mut i = 0;
                while i < code.len() {
                    if code[i] == 0 {
                        i += 1;
                    } else {
                        code[i + 1] += 1;
                        i += 2;
                    }
                }
            }
            (format_code(&code), count)
        })
        .collect();
    for _ in 0..isolated {
        codes.push(("()".to_string(), 1));
    }
    codes.sort();
    let mut automorphisms: u128 = 1;
    let mut i = 0;
    while i < codes.len() {
        let mut j = i;
        while j < codes.len() && codes[j].0 == codes[i].0 {
            automorphisms = automorphisms.saturating_mul(codes[j].1);
            automorphisms = automorphisms.saturating_mul((j - i + 1) as u128);
            j += 1;
        }
        i = j;
    }
    let kind = if simple { 's' } else { 't' };
    let body: Vec<&str> = codes.iter().map(|c| c.0.as_str()).collect();
    MapCanon {
        code: format!("{} {} {}|{}", n, emb.arc_count(), kind, body.join("|")),
        automorphisms,
    }
}

/// The canonical code of a map (see [`map_canonical`]).
pub fn map_canonical_code(emb: &Embedding, allow_mirror: bool) -> String {
    map_canonical(emb, allow_mirror).code
}

/// Canonical code of a polyhedral (simple, planar, 3-connected) graph: the
/// map code of its unique embedding, mirrors allowed. `None` for any other graph.
pub fn canonical_code(g: &Graph) -> Option<String> {
    polyhedral_canon(g).map(|c| c.code)
}

/// Map canon of the embedding of a polyhedral graph, `None` otherwise.
pub fn polyhedral_canon(g: &Graph) -> Option<MapCanon> {
    if !is_polyhedral(g) {
        return None;
    }
    let emb = planar_embedding(g)?;
    Some(map_canonical(&emb, true))
}

/// Number of automorphisms of a polyhedral graph (orientation-reversing ones
/// included; by Whitney these are all graph automorphisms). `None` otherwise.
pub fn automorphism_count(g: &Graph) -> Option<u128> {
    polyhedral_canon(g).map(|c| c.automorphisms)
}

/// Whether two polyhedral graphs are isomorphic; `None` when either is not polyhedral.
pub fn polyhedral_isomorphic(g: &Graph, h: &Graph) -> Option<bool> {
    if g.node_count() != h.node_count() || g.arc_count() != h.arc_count() {
        return match (is_polyhedral(g), is_polyhedral(h)) {
            (true, true) => Some(false),
            _ => None,
        };
    }
    Some(canonical_code(g)? == canonical_code(h)?)
}

mod graph_form;
pub use graph_form::{graph_canonical_form, GRAPH_CANON_BUDGET};

#[cfg(test)]
mod tests {
    use super::*;
    use crate::embedding::Embedding;

    fn plantri(lists: &[&str]) -> (Graph, Embedding) {
        let l: Vec<Vec<usize>> = lists
            .iter()
            .map(|s| s.bytes().map(|b| (b - b'a') as usize).collect())
            .collect();
        Embedding::from_neighbour_lists(&l).unwrap()
    }

    #[test]
    fn tetrahedron_and_cube_automorphisms() {
        let (g, _) = plantri(&["bcd", "adc", "abd", "acb"]);
        assert_eq!(automorphism_count(&g), Some(24));
        let cube = crate::fixtures::cube();
        assert_eq!(automorphism_count(&cube), Some(48));
        assert!(canonical_code(&Graph::from_arcs(3, [(0, 1), (1, 2), (2, 0)])).is_none());
    }

    #[test]
    fn chiral_map_differs_from_its_mirror_only_without_mirrors() {
        // a map and its mirror are equal with mirrors allowed
        let (_, e) = plantri(&["bcd", "adc", "abd", "acb"]);
        let m = e.mirror();
        assert_eq!(map_canonical_code(&e, true), map_canonical_code(&m, true));
        // tetrahedron is achiral: also equal without mirrors
        assert_eq!(map_canonical_code(&e, false), map_canonical_code(&m, false));
        assert_eq!(map_canonical(&e, false).automorphisms, 12);
    }

    #[test]
    fn multigraph_maps_distinguish_dart_pairings() {
        // two parallel arcs and a loop placed inside or outside the digon
        let g = Graph::from_arcs(2, [(0, 1), (0, 1), (0, 0)]);
        let inside = Embedding::new(&g, vec![vec![0, 4, 5, 2], vec![3, 1]]).unwrap();
        let outside = Embedding::new(&g, vec![vec![0, 2, 4, 5], vec![3, 1]]).unwrap();
        assert!(inside.is_planar() && outside.is_planar());
        // both are the same map up to homeomorphism of the sphere
        assert_eq!(
            map_canonical_code(&inside, true),
            map_canonical_code(&outside, true)
        );
        let torus = Embedding::new(&g, vec![vec![0, 4, 2, 5], vec![3, 1]]).unwrap();
        assert!(!torus.is_planar());
        assert_ne!(
            map_canonical_code(&inside, true),
            map_canonical_code(&torus, true)
        );
    }
}
