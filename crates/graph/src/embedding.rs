//! Combinatorial embeddings (rotation systems) of multigraphs: faces, Euler
//! genus, the dual map and the mirror image.
//!
//! A *dart* is an arc with a direction. Arc `a` has the two darts `2a`
//! (leaving `ends[0]`) and `2a + 1` (leaving `ends[1]`); a self-loop has both
//! darts at the same node. A rotation system lists, for every node, the darts
//! leaving it in cyclic order. Faces are traced with the plantri convention:
//! after the dart `(u, v)` comes `(v, w)`, where `w` is the neighbour that
//! follows `u` in the rotation of `v` (i.e. the successor of the twin dart).

use crate::graph::{ArcId, Graph, NodeId};
use thiserror::Error;

/// Index of a dart: `2 * arc + side`, where side 0 leaves `ends[0]` of the arc.
pub type DartId = usize;

/// The dart of `arc` that leaves `ends[side]`.
pub fn dart(arc: ArcId, side: usize) -> DartId {
    2 * arc + side
}

/// The arc a dart belongs to.
pub fn dart_arc(d: DartId) -> ArcId {
    d / 2
}

/// The same arc traversed the other way.
pub fn twin(d: DartId) -> DartId {
    d ^ 1
}

/// Why a proposed rotation system is not one of the given graph.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
pub enum EmbeddingError {
    /// The rotation has a different number of node lists than the graph has nodes.
    #[error("rotation system has {got} node lists, the graph has {expected} nodes")]
    NodeCount {
        /// Nodes of the graph.
        expected: usize,
        /// Lists given.
        got: usize,
    },
    /// A dart is listed at a node it does not leave, twice, or not at all.
    #[error("dart {dart} is listed at node {node}, which it does not leave, or more than once")]
    MisplacedDart {
        /// The offending dart.
        dart: DartId,
        /// The node whose list holds it.
        node: NodeId,
    },
    /// Some dart of the graph is missing from the rotation system.
    #[error("dart {0} is not listed at its tail")]
    MissingDart(DartId),
    /// Neighbour lists (as in plantri's format) that describe no simple graph.
    #[error("neighbour lists are inconsistent: {0}")]
    Inconsistent(NeighbourListProblem),
}

/// What is wrong with neighbour lists given for a simple graph
/// ([`Embedding::from_neighbour_lists`]): the first problem found.
#[derive(Debug, Error, Clone, PartialEq, Eq)]
pub enum NeighbourListProblem {
    /// A list names a node beyond the last list.
    #[error("node {node} names neighbour {neighbour}, outside 0..{nodes}")]
    OutsideGraph {
        /// The node whose list it is.
        node: NodeId,
        /// The neighbour it names.
        neighbour: NodeId,
        /// The number of lists (nodes).
        nodes: usize,
    },
    /// A node is in its own list.
    #[error("node {0} is its own neighbour")]
    OwnNeighbour(NodeId),
    /// A node is in a list twice.
    #[error("node {node} lists neighbour {neighbour} twice")]
    Repeated {
        /// The node whose list it is.
        node: NodeId,
        /// The neighbour listed twice.
        neighbour: NodeId,
    },
    /// A node lists a neighbour that does not list it back.
    #[error("node {node} lists {neighbour}, but {neighbour} does not list {node}")]
    OneSided {
        /// The node whose list names `neighbour`.
        node: NodeId,
        /// The neighbour whose list lacks `node`.
        neighbour: NodeId,
    },
}

/// A rotation system of a multigraph: for every node the cyclic order of the
/// darts leaving it. Self-contained (it keeps the arc ends), so it can be used
/// without the graph it came from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Embedding {
    ends: Vec<[NodeId; 2]>,
    /// The rotation of node `v` is `darts[start[v]..start[v + 1]]`.
    start: Vec<usize>,
    darts: Vec<DartId>,
    /// `pos[d]` = index of dart `d` in `darts`.
    pos: Vec<usize>,
}

impl Embedding {
    /// Checks that `rotation[v]` lists exactly the darts leaving `v` (each
    /// dart once, self-loops contributing both darts) and builds the embedding.
    pub fn new(graph: &Graph, rotation: Vec<Vec<DartId>>) -> Result<Self, EmbeddingError> {
        if rotation.len() != graph.node_count() {
            return Err(EmbeddingError::NodeCount {
                expected: graph.node_count(),
                got: rotation.len(),
            });
        }
        let ends: Vec<[NodeId; 2]> = graph.arcs().iter().map(|a| a.ends).collect();
        let mut pos = vec![usize::MAX; 2 * ends.len()];
        let mut start = Vec::with_capacity(rotation.len() + 1);
        let mut darts = Vec::with_capacity(2 * ends.len());
        start.push(0);
        for (v, list) in rotation.iter().enumerate() {
            for &d in list {
                if d >= pos.len() || ends[d / 2][d & 1] != v || pos[d] != usize::MAX {
                    return Err(EmbeddingError::MisplacedDart { dart: d, node: v });
                }
                pos[d] = darts.len();
                darts.push(d);
            }
            start.push(darts.len());
        }
        if let Some(d) = pos.iter().position(|&p| p == usize::MAX) {
            return Err(EmbeddingError::MissingDart(d));
        }
        Ok(Embedding {
            ends,
            start,
            darts,
            pos,
        })
    }

    /// Builds an embedding from flat rotation lists without checking them:
    /// the caller guarantees that `darts[start[v]..start[v + 1]]` lists every
    /// dart leaving `v` exactly once.
    pub(crate) fn from_flat_unchecked(
        graph: &Graph,
        start: Vec<usize>,
        darts: Vec<DartId>,
    ) -> Self {
        let ends: Vec<[NodeId; 2]> = graph.arcs().iter().map(|a| a.ends).collect();
        let mut pos = vec![0; darts.len()];
        for (i, &d) in darts.iter().enumerate() {
            pos[d] = i;
        }
        debug_assert!(
            (0..graph.node_count()).all(|v| darts[start[v]..start[v + 1]]
                .iter()
                .all(|&d| ends[d / 2][d & 1] == v))
        );
        Embedding {
            ends,
            start,
            darts,
            pos,
        }
    }

    /// Builds a simple graph and its embedding from neighbour lists in cyclic
    /// order (as in plantri's ASCII format). One arc is created per unordered
    /// pair `{u, v}`, in order of first appearance (`u < v` scanned by `u`).
    /// Every `v` in the list of `u` must have `u` in its own list exactly once.
    pub fn from_neighbour_lists(lists: &[Vec<NodeId>]) -> Result<(Graph, Self), EmbeddingError> {
        let n = lists.len();
        let mut g = Graph::new(n);
        // arc id of the pair (u, v) with u < v, found by scanning u's list.
        let mut arc_at: Vec<Vec<usize>> = lists.iter().map(|l| vec![usize::MAX; l.len()]).collect();
        for (u, list) in lists.iter().enumerate() {
            for (i, &v) in list.iter().enumerate() {
                use NeighbourListProblem as P;
                if v >= n {
                    return Err(EmbeddingError::Inconsistent(P::OutsideGraph {
                        node: u,
                        neighbour: v,
                        nodes: n,
                    }));
                }
                if v == u {
                    return Err(EmbeddingError::Inconsistent(P::OwnNeighbour(u)));
                }
                if list[..i].contains(&v) {
                    return Err(EmbeddingError::Inconsistent(P::Repeated {
                        node: u,
                        neighbour: v,
                    }));
                }
                if u < v {
                    arc_at[u][i] = g.add_arc(u, v);
                }
            }
        }
        for (u, list) in lists.iter().enumerate() {
            for (i, &v) in list.iter().enumerate() {
                if u > v {
                    let j = lists[v].iter().position(|&x| x == u).ok_or(
                        EmbeddingError::Inconsistent(NeighbourListProblem::OneSided {
                            node: u,
                            neighbour: v,
                        }),
                    )?;
                    arc_at[u][i] = arc_at[v][j];
                }
            }
        }
        let rotation: Vec<Vec<DartId>> = arc_at
            .iter()
            .enumerate()
            .map(|(u, arcs)| {
                arcs.iter()
                    .map(|&a| dart(a, usize::from(g.arc(a).ends[0] != u)))
                    .collect()
            })
            .collect();
        let emb = Embedding::new(&g, rotation)?;
        Ok((g, emb))
    }

    /// Number of nodes.
    pub fn node_count(&self) -> usize {
        self.start.len() - 1
    }

    /// Number of arcs.
    pub fn arc_count(&self) -> usize {
        self.ends.len()
    }

    /// Number of darts (twice the number of arcs).
    pub fn dart_count(&self) -> usize {
        2 * self.ends.len()
    }

    /// The node a dart leaves.
    pub fn tail(&self, d: DartId) -> NodeId {
        self.ends[d / 2][d & 1]
    }

    /// The node a dart enters.
    pub fn head(&self, d: DartId) -> NodeId {
        self.ends[d / 2][(d & 1) ^ 1]
    }

    /// The darts leaving `v`, in cyclic order.
    pub fn rotation(&self, v: NodeId) -> &[DartId] {
        &self.darts[self.start[v]..self.start[v + 1]]
    }

    /// All rotations, indexed by node (a copy).
    pub fn rotation_lists(&self) -> Vec<Vec<DartId>> {
        (0..self.node_count())
            .map(|v| self.rotation(v).to_vec())
            .collect()
    }

    /// The neighbours of `v` in cyclic order (one per dart).
    pub fn neighbour_order(&self, v: NodeId) -> Vec<NodeId> {
        self.rotation(v).iter().map(|&d| self.head(d)).collect()
    }

    /// The dart after `d` in the rotation of its tail.
    pub fn next_around(&self, d: DartId) -> DartId {
        let t = self.tail(d);
        let i = self.pos[d] + 1;
        self.darts[if i == self.start[t + 1] {
            self.start[t]
        } else {
            i
        }]
    }

    /// The dart before `d` in the rotation of its tail.
    pub fn prev_around(&self, d: DartId) -> DartId {
        let t = self.tail(d);
        let i = self.pos[d];
        self.darts[if i == self.start[t] {
            self.start[t + 1] - 1
        } else {
            i - 1
        }]
    }

    /// Index of `d` in the rotation of its tail.
    pub fn position(&self, d: DartId) -> usize {
        self.pos[d] - self.start[self.tail(d)]
    }

    /// The dart following `d` along its face: `(u,v)` is followed by `(v,w)`
    /// with `w` after `u` in the rotation of `v`.
    pub fn face_successor(&self, d: DartId) -> DartId {
        self.next_around(twin(d))
    }

    /// Every dart's successor around its tail, written in one pass over the
    /// rotations, so that tracing faces costs one lookup per dart instead of
    /// the four dependent ones of [`Embedding::next_around`].
    fn successors(&self) -> Vec<u32> {
        let mut next = vec![0u32; self.dart_count()];
        for v in 0..self.node_count() {
            let r = self.rotation(v);
            for (i, &d) in r.iter().enumerate() {
                next[d] = r[(i + 1) % r.len()] as u32;
            }
        }
        next
    }

    /// For every dart the index of its face, and the number of faces. Faces
    /// are numbered by their smallest dart, as [`Embedding::faces`] lists
    /// them.
    pub fn face_index(&self) -> (Vec<usize>, usize) {
        let next = self.successors();
        let mut face = vec![usize::MAX; self.dart_count()];
        let mut count = 0;
        for start in 0..self.dart_count() {
            if face[start] != usize::MAX {
                continue;
            }
            let mut d = start;
            while face[d] == usize::MAX {
                face[d] = count;
                d = next[twin(d)] as usize;
            }
            count += 1;
        }
        (face, count)
    }

    /// The faces, each as the cyclic sequence of its darts starting at its
    /// smallest, in the order of those darts (the numbering of
    /// [`Embedding::face_index`]). Isolated nodes have no darts and hence no
    /// traced face.
    pub fn faces(&self) -> Vec<Vec<DartId>> {
        let next = self.successors();
        let mut seen = vec![false; self.dart_count()];
        let mut faces = Vec::new();
        for start in 0..self.dart_count() {
            if seen[start] {
                continue;
            }
            let mut f = Vec::new();
            let mut d = start;
            while !seen[d] {
                seen[d] = true;
                f.push(d);
                d = next[twin(d)] as usize;
            }
            faces.push(f);
        }
        faces
    }

    /// Number of connected components of the underlying graph (isolated nodes count).
    pub fn component_count(&self) -> usize {
        let n = self.node_count();
        let mut seen = vec![false; n];
        let mut count = 0;
        let mut stack = Vec::new();
        for s in 0..n {
            if seen[s] {
                continue;
            }
            count += 1;
            seen[s] = true;
            stack.push(s);
            while let Some(v) = stack.pop() {
                for &d in self.rotation(v) {
                    let w = self.head(d);
                    if !seen[w] {
                        seen[w] = true;
                        stack.push(w);
                    }
                }
            }
        }
        count
    }

    /// The Euler genus summed over components: `2c - (V - E + F)`, where every
    /// isolated node counts as a sphere with one face. It is 0 exactly for
    /// planar embeddings; for an orientable surface it is twice the genus.
    pub fn euler_genus(&self) -> usize {
        let (_, traced) = self.face_index();
        let isolated = (0..self.node_count())
            .filter(|&v| self.start[v] == self.start[v + 1])
            .count();
        let chi = self.node_count() as i64 - self.arc_count() as i64 + (traced + isolated) as i64;
        let c = self.component_count() as i64;
        (2 * c - chi) as usize
    }

    /// True when the rotation system is a plane embedding (Euler genus 0).
    pub fn is_planar(&self) -> bool {
        self.euler_genus() == 0
    }

    /// True when the embedding uses exactly the arcs of `graph` with the same ends.
    pub fn matches_graph(&self, graph: &Graph) -> bool {
        graph.node_count() == self.node_count()
            && graph.arc_count() == self.arc_count()
            && graph
                .arcs()
                .iter()
                .zip(&self.ends)
                .all(|(a, e)| a.ends == *e)
    }

    /// The mirror image: every rotation reversed (faces are reversed too).
    pub fn mirror(&self) -> Embedding {
        let mut darts = self.darts.clone();
        for v in 0..self.node_count() {
            darts[self.start[v]..self.start[v + 1]].reverse();
        }
        let mut pos = vec![0; darts.len()];
        for (i, &d) in darts.iter().enumerate() {
            pos[d] = i;
        }
        Embedding {
            ends: self.ends.clone(),
            start: self.start.clone(),
            darts,
            pos,
        }
    }

    /// The graph the embedding is of (same node and arc ids).
    pub fn graph(&self) -> Graph {
        Graph::from_arcs(self.node_count(), self.ends.iter().map(|e| (e[0], e[1])))
    }

    /// The dual map. Its nodes are the faces (numbered as in
    /// [`Embedding::face_index`]); primal arc `a` crosses dual arc `a`, and
    /// dual dart `d` crosses primal dart `d` from the face of `d` to the face
    /// of its twin. The rotation at a dual node is its face's dart cycle, so
    /// the faces of the dual correspond to the nodes of the primal map.
    /// Meaningful for connected embeddings (isolated nodes are dropped).
    pub fn dual(&self) -> Dual {
        let (face, count) = self.face_index();
        let mut g = Graph::new(count);
        for a in 0..self.arc_count() {
            g.add_arc(face[2 * a], face[2 * a + 1]);
        }
        let mut rotation = vec![Vec::new(); count];
        for f in self.faces() {
            let id = face[f[0]];
            rotation[id] = f;
        }
        let embedding =
            Embedding::new(&g, rotation).expect("the faces of an embedding partition its darts");
        Dual {
            arc_of_primal: (0..self.arc_count()).collect(),
            face_of_dart: face,
            graph: g,
            embedding,
        }
    }
}

/// The dual of an embedding, see [`Embedding::dual`].
#[derive(Clone, Debug)]
pub struct Dual {
    /// The dual graph: one node per face, one arc per primal arc.
    pub graph: Graph,
    /// Its embedding.
    pub embedding: Embedding,
    /// `arc_of_primal[a]` is the dual arc crossing primal arc `a` (the identity).
    pub arc_of_primal: Vec<ArcId>,
    /// For every primal dart the face (dual node) on its left when traced.
    pub face_of_dart: Vec<usize>,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn k4() -> (Graph, Embedding) {
        // plantri line "4 bcd,adc,abd,acb"
        let lists = vec![vec![1, 2, 3], vec![0, 3, 2], vec![0, 1, 3], vec![0, 2, 1]];
        Embedding::from_neighbour_lists(&lists).unwrap()
    }

    #[test]
    fn inconsistent_neighbour_lists_say_which_nodes() {
        use NeighbourListProblem as P;
        let cases: [(Vec<Vec<NodeId>>, P, &str); 4] = [
            (
                vec![vec![1], vec![0, 5]],
                P::OutsideGraph {
                    node: 1,
                    neighbour: 5,
                    nodes: 2,
                },
                "node 1 names neighbour 5, outside 0..2",
            ),
            (
                vec![vec![1], vec![1]],
                P::OwnNeighbour(1),
                "node 1 is its own neighbour",
            ),
            (
                vec![vec![1, 2, 1], vec![0], vec![0]],
                P::Repeated {
                    node: 0,
                    neighbour: 1,
                },
                "node 0 lists neighbour 1 twice",
            ),
            (
                vec![vec![1, 2], vec![0], vec![1]],
                P::OneSided {
                    node: 2,
                    neighbour: 1,
                },
                "node 2 lists 1, but 1 does not list 2",
            ),
        ];
        for (lists, problem, text) in cases {
            let e = Embedding::from_neighbour_lists(&lists).unwrap_err();
            assert_eq!(e, EmbeddingError::Inconsistent(problem));
            assert_eq!(
                e.to_string(),
                format!("neighbour lists are inconsistent: {text}")
            );
        }
    }

    #[test]
    fn tetrahedron_has_four_triangles() {
        let (g, e) = k4();
        assert_eq!(g.arc_count(), 6);
        let faces = e.faces();
        assert_eq!(faces.len(), 4);
        assert!(faces.iter().all(|f| f.len() == 3));
        assert_eq!(e.euler_genus(), 0);
        assert!(e.mirror().is_planar());
        let d = e.dual();
        assert_eq!(d.graph.node_count(), 4);
        assert!(d.embedding.is_planar());
        assert_eq!(d.embedding.faces().len(), 4);
    }

    #[test]
    fn k4_with_a_crossing_rotation_is_a_torus() {
        let (g, _) = k4();
        // swap two neighbours at one node: genus becomes 1 (Euler genus 2)
        let (_, e) = k4();
        let mut rot = e.rotation_lists();
        rot[0].swap(0, 1);
        let bad = Embedding::new(&g, rot).unwrap();
        assert_eq!(bad.euler_genus(), 2);
        assert!(!bad.is_planar());
    }

    #[test]
    fn rejects_misplaced_darts() {
        let g = Graph::from_arcs(2, [(0, 1)]);
        assert!(Embedding::new(&g, vec![vec![1], vec![0]]).is_err());
        assert!(Embedding::new(&g, vec![vec![0], vec![]]).is_err());
        assert!(Embedding::new(&g, vec![vec![0], vec![1]]).is_ok());
    }

    #[test]
    fn loops_and_digons() {
        // node 0 with a loop, and a double arc 0-1
        let g = Graph::from_arcs(2, [(0, 0), (0, 1), (0, 1)]);
        let e = Embedding::new(&g, vec![vec![0, 1, 2, 4], vec![5, 3]]).unwrap();
        assert_eq!(e.euler_genus(), 0);
        assert_eq!(e.faces().len(), 3);
    }
}
