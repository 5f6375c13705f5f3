//! A solid's face graph spliced into combinatorially convex parts (thesis ch. 3, `docs/reconstruction.md`).
//!
//! The face connectivity graph has one node per face (node `i` is face `i`) and one arc per edge of the solid, so
//! two faces that share `k` edges are joined by `k` parallel arcs. The thesis splices a solid where its face graph
//! comes apart:
//!
//! - at an **articulation face**, a face whose node disconnects the graph when cut (a face with a hole, whose hole
//!   is surrounded by faces that meet the rest of the solid only through it); cutting at every articulation face
//!   leaves the **blocks**, and blocks and articulation faces form the block–cut tree;
//! - at a **separation pair** inside a block, two faces whose removal disconnects the block (two faces that share
//!   several edges, or two faces that together cut the block); cutting at every separation pair gives the block's
//!   SPQR tree of triconnected components: **S** parts (a cycle of faces), **P** parts (a bond: two faces joined by
//!   several arcs) and **R** parts (a 3-connected graph). Each cut leaves a *virtual arc* between the two faces of
//!   the pair on both sides, naming the part on the other side.
//!
//! [`Decomposition`] holds all of it: one [`Shell`] per connected component of the face graph (a solid with a
//! cavity has two), the [`Block`]s of each shell as a tree rooted at the shell's first block, and the [`Part`]s of
//! each block as a tree rooted at the block's first part. What [`Decomposition::check`] verifies, and the tests
//! assert on the shared data:
//!
//! - every real arc (every edge of the solid) lies in exactly one part: the parts' real arcs together are the face
//!   graph's arcs, each once (parts name faces by their ids, so gluing them is taking this union);
//! - the virtual arcs come in twins, one in each of two parts of the same block, joining the same two faces and
//!   naming each other's part; the parts of a block and their virtual arcs form a tree, rooted as the `parent`
//!   fields say, and the parts cover the block's faces; the shells hold every face once;
//! - every R part is 3-connected, and each part's `triconnected` and `planar` say what its graph is.
//!
//! An R part of a genus-0 solid is planar, so by Steinitz' theorem it is the graph of a convex polyhedron (a
//! *combinatorially convex* part) with one plane embedding up to mirror image (Whitney). A solid of higher genus
//! can have a non-planar R part (a face graph that does not split into planar pieces); such a part is kept and
//! reported with [`Part::planar`] false ([`Decomposition::non_planar_parts`]) rather than split further or hidden.
//! A convex solid is one shell of one block of one R part holding every face.
//!
//! Everything here is combinatorial (no coordinates), linear in faces plus edges: one block search and one
//! triconnectivity search, then a planarity and a triconnectivity test per part.

use crate::fcg::Fcg;
use serde::Serialize;
use steinitz_graph::planarity::is_planar;
use steinitz_graph::spqr::{block_cut_spqr, is_triconnected, SkeletonArc};
use steinitz_graph::{Graph, SpqrKind};
use steinitz_solid::Solid;

/// A real arc of the face graph: an edge of the solid between two faces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct RealArc {
    /// The two faces, smaller first.
    pub faces: [usize; 2],
    /// The solid's edge, when the decomposition was made from the solid (an SDR alone does not number its edges).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub edge: Option<usize>,
}

/// A virtual arc of a part: the separation pair the part is glued along, and the part on the other side.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct VirtualArc {
    /// The two faces of the separation pair, smaller first.
    pub faces: [usize; 2],
    /// The part holding the twin virtual arc (an index into [`Decomposition::parts`]).
    pub other: usize,
}

/// A triconnected component of a block: one node of the block's SPQR tree.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Part {
    /// S (a cycle of faces), P (two faces joined by several arcs) or R (3-connected).
    pub kind: SpqrKind,
    /// The shell (index into [`Decomposition::shells`]).
    pub shell: usize,
    /// The block (index into [`Decomposition::blocks`]).
    pub block: usize,
    /// The faces of the part, ascending.
    pub faces: Vec<usize>,
    /// Its real arcs (edges of the solid), in the face graph's arc order.
    pub real_arcs: Vec<RealArc>,
    /// Its virtual arcs, one per neighbouring part in the block's tree.
    pub virtual_arcs: Vec<VirtualArc>,
    /// The neighbouring part towards the block's first part (none for that part).
    pub parent: Option<usize>,
    /// The neighbouring parts away from the block's first part, ascending.
    pub children: Vec<usize>,
    /// Whether the part's graph (real and virtual arcs, parallel arcs counted once) is 3-connected: always for an R
    /// part, never for S and P parts.
    pub triconnected: bool,
    /// Whether the part's graph is planar: always for S and P parts; an R part of a solid of genus > 0 may not be.
    pub planar: bool,
}

impl Part {
    /// The part's graph on its own nodes `0..faces.len()` (node `i` is face `faces[i]`): its real arcs first, in
    /// order, then its virtual arcs, in order.
    pub fn graph(&self) -> Graph {
        let local = |f: usize| self.faces.binary_search(&f).unwrap_or(0);
        Graph::from_arcs(
            self.faces.len(),
            self.real_arcs
                .iter()
                .map(|a| a.faces)
                .chain(self.virtual_arcs.iter().map(|a| a.faces))
                .map(|[u, v]| (local(u), local(v))),
        )
    }
}

/// A block of the face graph: a maximal piece without an articulation face.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Block {
    /// The shell (index into [`Decomposition::shells`]).
    pub shell: usize,
    /// The faces of the block, ascending.
    pub faces: Vec<usize>,
    /// Its parts (indices into [`Decomposition::parts`]), ascending; the first is the root of its tree.
    pub parts: Vec<usize>,
    /// The articulation faces of the face graph that lie in this block, ascending.
    pub articulation_faces: Vec<usize>,
    /// The articulation face joining it to its parent block, and that block (none for the shell's first block).
    pub parent: Option<BlockLink>,
    /// The blocks whose parent this one is, ascending.
    pub children: Vec<usize>,
}

/// Where a block hangs in the block–cut tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
pub struct BlockLink {
    /// The articulation face shared with the parent block.
    pub face: usize,
    /// The parent block (index into [`Decomposition::blocks`]).
    pub block: usize,
}

/// A connected component of the face graph: a shell of the solid.
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Shell {
    /// Its faces, ascending.
    pub faces: Vec<usize>,
    /// Its blocks (indices into [`Decomposition::blocks`]), ascending; the first is the root of its tree. Empty
    /// only for a face without any edge, which no solid has.
    pub blocks: Vec<usize>,
    /// Its articulation faces, ascending.
    pub articulation_faces: Vec<usize>,
}

/// The decomposition of a face graph into blocks and triconnected parts (see the module documentation).
#[derive(Clone, Debug, PartialEq, Eq, Serialize)]
pub struct Decomposition {
    /// Number of faces (nodes of the face graph).
    pub faces: usize,
    /// Number of real arcs (edges of the solid).
    pub arcs: usize,
    /// The shells, in the order of their smallest face.
    pub shells: Vec<Shell>,
    /// The blocks, shell by shell, each shell's blocks in the order of their smallest arc.
    pub blocks: Vec<Block>,
    /// The parts, block by block.
    pub parts: Vec<Part>,
    /// Every articulation face, ascending.
    pub articulation_faces: Vec<usize>,
    /// Every separation pair (the faces of the virtual arcs), ascending, each once.
    pub separation_pairs: Vec<[usize; 2]>,
}

impl Decomposition {
    /// The decomposition of a face graph (of an SDR or ASDR: real arcs carry no edge id).
    pub fn of_fcg(fcg: &Fcg) -> Decomposition {
        let arcs: Vec<RealArc> = fcg
            .arcs
            .iter()
            .flat_map(|a| {
                std::iter::repeat_n(
                    RealArc {
                        faces: a.faces,
                        edge: None,
                    },
                    a.edges,
                )
            })
            .collect();
        decompose(fcg.nodes.len(), &arcs)
    }

    /// The decomposition of the face graph of `solid`, every real arc naming its edge. The parts are those
    /// [`Decomposition::of_fcg`] gives for the solid's face graph, apart from the edge ids.
    pub fn of_solid(solid: &Solid) -> Decomposition {
        let mut arcs: Vec<RealArc> = solid
            .edges()
            .iter()
            .enumerate()
            .map(|(e, edge)| {
                let [a, b] = edge.faces;
                RealArc {
                    faces: [a.min(b), a.max(b)],
                    edge: Some(e),
                }
            })
            .collect();
        // the arc order of `Fcg::of_solid` and `Fcg::to_graph`: by face pair, edges of a pair in edge order
        arcs.sort_by_key(|a| (a.faces, a.edge));
        decompose(solid.faces().len(), &arcs)
    }

    /// The R parts that are not planar (possible only for a solid of genus > 0), ascending.
    pub fn non_planar_parts(&self) -> Vec<usize> {
        (0..self.parts.len())
            .filter(|&p| !self.parts[p].planar)
            .collect()
    }

    /// Whether the whole face graph is one 3-connected part: one shell, one block, one R part (a convex solid, or
    /// any solid whose face graph is polyhedral).
    pub fn is_one_r_part(&self) -> bool {
        self.shells.len() == 1 && self.parts.len() == 1 && self.parts[0].kind == SpqrKind::R
    }

    /// Checks the invariants of the module documentation against the face graph with `arcs` real arcs between
    /// `faces` faces given as face pairs (in the order of [`Fcg::to_graph`]); `Err` says the first that fails.
    ///
    /// # Errors
    /// A description of the first broken invariant.
    pub fn check(&self, faces: usize, arcs: &[[usize; 2]]) -> Result<(), String> {
        if self.faces != faces || self.arcs != arcs.len() {
            return Err(format!(
                "made for {} faces and {} arcs, checked against {faces} and {}",
                self.faces,
                self.arcs,
                arcs.len()
            ));
        }
        // every real arc in exactly one part: the parts' real arcs are the graph's arcs, each once
        let mut found: Vec<[usize; 2]> = self
            .parts
            .iter()
            .flat_map(|p| p.real_arcs.iter().map(|a| a.faces))
            .collect();
        let mut want: Vec<[usize; 2]> = arcs.iter().map(|&[a, b]| [a.min(b), a.max(b)]).collect();
        found.sort_unstable();
        want.sort_unstable();
        if found != want {
            return Err(format!(
                "the parts hold {} real arcs, not the graph's {} arcs each once",
                found.len(),
                want.len()
            ));
        }
        let edges: Vec<usize> = self
            .parts
            .iter()
            .flat_map(|p| p.real_arcs.iter().filter_map(|a| a.edge))
            .collect();
        let mut sorted = edges.clone();
        sorted.sort_unstable();
        sorted.dedup();
        if sorted.len() != edges.len() {
            return Err("an edge lies in two parts".into());
        }
        for (i, p) in self.parts.iter().enumerate() {
            self.check_part(i, p)?;
        }
        for (b, block) in self.blocks.iter().enumerate() {
            self.check_block_tree(b, block)?;
        }
        let mut shell_faces: Vec<usize> = self
            .shells
            .iter()
            .flat_map(|s| s.faces.iter().copied())
            .collect();
        shell_faces.sort_unstable();
        if shell_faces != (0..faces).collect::<Vec<_>>() {
            return Err("the shells do not hold every face once".into());
        }
        Ok(())
    }

    /// One part's own invariants: its faces are those of its arcs, its virtual arcs have twins, an R part is
    /// 3-connected, and the connectivity flags are right.
    fn check_part(&self, i: usize, p: &Part) -> Result<(), String> {
        let mut ends: Vec<usize> = p
            .real_arcs
            .iter()
            .map(|a| a.faces)
            .chain(p.virtual_arcs.iter().map(|a| a.faces))
            .flatten()
            .collect();
        ends.sort_unstable();
        ends.dedup();
        if ends != p.faces {
            return Err(format!("part {i}: its faces are not those of its arcs"));
        }
        for v in &p.virtual_arcs {
            let Some(q) = self.parts.get(v.other) else {
                return Err(format!("part {i}: a virtual arc names part {}", v.other));
            };
            let twins = q
                .virtual_arcs
                .iter()
                .filter(|w| w.other == i && w.faces == v.faces)
                .count();
            let mine = p
                .virtual_arcs
                .iter()
                .filter(|w| w.other == v.other && w.faces == v.faces)
                .count();
            if q.block != p.block || twins != mine {
                return Err(format!(
                    "part {i}: the virtual arc {:?} to part {} has no twin there",
                    v.faces, v.other
                ));
            }
        }
        let g = p.graph();
        if p.triconnected != is_triconnected(&g) || p.planar != is_planar(&g) {
            return Err(format!("part {i}: its connectivity flags are wrong"));
        }
        if p.kind == SpqrKind::R && !p.triconnected {
            return Err(format!("part {i}: an R part that is not 3-connected"));
        }
        Ok(())
    }

    /// One block's invariants: its parts and their virtual arcs form a tree (rooted at its first part, matching
    /// the parent and children fields), and gluing the parts gives back the block's faces.
    fn check_block_tree(&self, b: usize, block: &Block) -> Result<(), String> {
        let tree_edges: usize = block
            .parts
            .iter()
            .map(|&p| self.parts[p].virtual_arcs.len())
            .sum();
        if block.parts.is_empty() || tree_edges != 2 * (block.parts.len() - 1) {
            return Err(format!(
                "block {b}: {} parts and {} virtual arcs do not form a tree",
                block.parts.len(),
                tree_edges
            ));
        }
        let mut reached = vec![block.parts[0]];
        let mut k = 0;
        while k < reached.len() {
            let p = &self.parts[reached[k]];
            for v in &p.virtual_arcs {
                if !reached.contains(&v.other) {
                    if self.parts[v.other].parent != Some(reached[k]) {
                        return Err(format!("block {b}: part {} has the wrong parent", v.other));
                    }
                    reached.push(v.other);
                }
            }
            k += 1;
        }
        reached.sort_unstable();
        if reached != block.parts {
            return Err(format!(
                "block {b}: its parts are not connected by virtual arcs"
            ));
        }
        let mut faces: Vec<usize> = block
            .parts
            .iter()
            .flat_map(|&p| self.parts[p].faces.iter().copied())
            .collect();
        faces.sort_unstable();
        faces.dedup();
        if faces != block.faces {
            return Err(format!("block {b}: its parts do not cover its faces"));
        }
        Ok(())
    }
}

/// The decomposition of the graph of `faces` nodes and the real arcs `arcs` (arc `i` of the graph is `arcs[i]`).
fn decompose(faces: usize, arcs: &[RealArc]) -> Decomposition {
    let g = Graph::from_arcs(faces, arcs.iter().map(|a| (a.faces[0], a.faces[1])));
    let (bct, trees) = block_cut_spqr(&g);
    let (component, shell_count) = g.components();
    let mut shells: Vec<Shell> = (0..shell_count)
        .map(|_| Shell {
            faces: Vec::new(),
            blocks: Vec::new(),
            articulation_faces: Vec::new(),
        })
        .collect();
    for (f, &c) in component.iter().enumerate() {
        shells[c].faces.push(f);
    }
    for &f in &bct.cut_nodes {
        shells[component[f]].articulation_faces.push(f);
    }
    // blocks renumbered shell by shell (stable: within a shell, by smallest arc as the block search gives them)
    let mut order: Vec<usize> = (0..bct.blocks.len()).collect();
    order.sort_by_key(|&b| component[bct.block_nodes[b][0]]);
    let mut blocks = Vec::with_capacity(order.len());
    let mut parts: Vec<Part> = Vec::new();
    for &old in &order {
        let b = blocks.len();
        let shell = component[bct.block_nodes[old][0]];
        shells[shell].blocks.push(b);
        let tree = &trees[old].tree;
        let base = parts.len();
        for node in &tree.nodes {
            let sk = &node.skeleton;
            let mut real_arcs = Vec::new();
            let mut virtual_arcs = Vec::new();
            for (la, meaning) in sk.arcs.iter().enumerate() {
                match *meaning {
                    SkeletonArc::Real(a) => real_arcs.push(arcs[a]),
                    SkeletonArc::Virtual { tree_edge } => {
                        let [u, v] = sk.graph.arc(la).ends.map(|x| sk.nodes[x]);
                        let [t0, t1] = tree.edges[tree_edge].nodes;
                        let me = parts.len() - base;
                        virtual_arcs.push(VirtualArc {
                            faces: [u.min(v), u.max(v)],
                            other: base + if t0 == me { t1 } else { t0 },
                        });
                    }
                }
            }
            real_arcs.sort_by_key(|a| (a.faces, a.edge));
            let mut part_faces = sk.nodes.clone();
            part_faces.sort_unstable();
            let mut part = Part {
                kind: node.kind,
                shell,
                block: b,
                faces: part_faces,
                real_arcs,
                virtual_arcs,
                parent: None,
                children: Vec::new(),
                triconnected: false,
                planar: false,
            };
            let pg = part.graph();
            part.triconnected = is_triconnected(&pg);
            part.planar = is_planar(&pg);
            parts.push(part);
        }
        root_parts(&mut parts[base..], base);
        let mut cut: Vec<usize> = bct.block_nodes[old]
            .iter()
            .copied()
            .filter(|f| bct.cut_nodes.binary_search(f).is_ok())
            .collect();
        cut.sort_unstable();
        blocks.push(Block {
            shell,
            faces: bct.block_nodes[old].clone(),
            parts: (base..parts.len()).collect(),
            articulation_faces: cut,
            parent: None,
            children: Vec::new(),
        });
    }
    for shell in &shells {
        root_blocks(&mut blocks, shell);
    }
    let mut separation_pairs: Vec<[usize; 2]> = parts
        .iter()
        .flat_map(|p| p.virtual_arcs.iter().map(|v| v.faces))
        .collect();
    separation_pairs.sort_unstable();
    separation_pairs.dedup();
    Decomposition {
        faces,
        arcs: arcs.len(),
        shells,
        blocks,
        parts,
        articulation_faces: bct.cut_nodes,
        separation_pairs,
    }
}

/// Sets `parent` and `children` of one block's parts (global indices from `base`), the tree rooted at the first.
fn root_parts(parts: &mut [Part], base: usize) {
    let mut seen = vec![false; parts.len()];
    let mut queue = vec![0];
    seen[0] = true;
    let mut k = 0;
    while k < queue.len() {
        let p = queue[k];
        let mut children: Vec<usize> = Vec::new();
        for v in parts[p].virtual_arcs.clone() {
            let q = v.other - base;
            if !seen[q] {
                seen[q] = true;
                parts[q].parent = Some(base + p);
                children.push(v.other);
                queue.push(q);
            }
        }
        children.sort_unstable();
        parts[p].children = children;
        k += 1;
    }
}

/// Sets `parent` and `children` of one shell's blocks: the block–cut tree rooted at the shell's first block.
fn root_blocks(blocks: &mut [Block], shell: &Shell) {
    let Some(&root) = shell.blocks.first() else {
        return;
    };
    let mut seen_block = vec![false; blocks.len()];
    let mut seen_face: Vec<usize> = Vec::new();
    seen_block[root] = true;
    let mut queue = vec![root];
    let mut k = 0;
    while k < queue.len() {
        let b = queue[k];
        let mut children = Vec::new();
        for f in blocks[b].articulation_faces.clone() {
            if seen_face.contains(&f) {
                continue;
            }
            seen_face.push(f);
            for &c in &shell.blocks {
                if !seen_block[c] && blocks[c].articulation_faces.binary_search(&f).is_ok() {
                    seen_block[c] = true;
                    blocks[c].parent = Some(BlockLink { face: f, block: b });
                    children.push(c);
                    queue.push(c);
                }
            }
        }
        children.sort_unstable();
        blocks[b].children = children;
        k += 1;
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use steinitz_exact::Rational;
    use steinitz_solid::primitives;

    fn pairs(solid: &Solid) -> Vec<[usize; 2]> {
        solid.edges().iter().map(|e| e.faces).collect()
    }

    #[test]
    fn a_cube_is_one_r_part() {
        let r = |x: i64| Rational::from(x);
        let cube = primitives::cuboid([r(0), r(0), r(0)], [r(1), r(2), r(3)]).unwrap();
        let d = Decomposition::of_solid(&cube);
        d.check(6, &pairs(&cube)).unwrap();
        assert!(d.is_one_r_part());
        assert_eq!(d.parts[0].faces, (0..6).collect::<Vec<_>>());
        assert_eq!(d.parts[0].real_arcs.len(), 12);
        assert!(d.parts[0].planar && d.parts[0].triconnected);
        assert!(d.articulation_faces.is_empty() && d.separation_pairs.is_empty());
    }

    #[test]
    fn two_faces_sharing_two_edges_are_a_p_part() {
        // a 4-cycle 0-1-2-3 whose opposite nodes 0 and 2 are also joined twice: {0, 2} splits it into two
        // S parts (the paths through 1 and through 3) and a P part (the two arcs 0-2)
        let arcs = [[0, 1], [1, 2], [2, 3], [0, 3], [0, 2], [0, 2]];
        let real: Vec<RealArc> = arcs
            .iter()
            .map(|&faces| RealArc { faces, edge: None })
            .collect();
        let d = decompose(4, &real);
        d.check(4, &arcs).unwrap();
        assert_eq!(d.separation_pairs, vec![[0, 2]]);
        let kinds: Vec<SpqrKind> = d.parts.iter().map(|p| p.kind).collect();
        assert_eq!(kinds.iter().filter(|&&k| k == SpqrKind::P).count(), 1);
        assert_eq!(kinds.iter().filter(|&&k| k == SpqrKind::S).count(), 2);
        let bond = d.parts.iter().find(|p| p.kind == SpqrKind::P).unwrap();
        assert_eq!(bond.real_arcs.len(), 2);
        assert_eq!(bond.virtual_arcs.len(), 2);
    }

    fn of_arcs(faces: usize, arcs: &[[usize; 2]]) -> Decomposition {
        let real: Vec<RealArc> = arcs
            .iter()
            .map(|&faces| RealArc { faces, edge: None })
            .collect();
        let d = decompose(faces, &real);
        d.check(faces, arcs).unwrap();
        d
    }

    fn k4(base: usize) -> Vec<[usize; 2]> {
        let mut out = Vec::new();
        for i in 0..4 {
            for j in i + 1..4 {
                out.push([base + i, base + j]);
            }
        }
        out
    }

    #[test]
    fn shells_and_articulation_faces() {
        // two K4 apart: two shells of one R part each
        let mut apart = k4(0);
        apart.extend(k4(4));
        let d = of_arcs(8, &apart);
        assert_eq!(d.shells.len(), 2);
        assert_eq!(d.shells[1].faces, vec![4, 5, 6, 7]);
        assert!(d.parts.iter().all(|p| p.kind == SpqrKind::R && p.planar));
        // two K4 sharing node 3: one shell, two blocks hanging at the articulation face 3
        let mut glued = k4(0);
        glued.extend(k4(3));
        let d = of_arcs(7, &glued);
        assert_eq!(d.shells.len(), 1);
        assert_eq!(d.articulation_faces, vec![3]);
        assert_eq!(d.blocks.len(), 2);
        assert_eq!(d.blocks[1].parent, Some(BlockLink { face: 3, block: 0 }));
        assert_eq!(d.blocks[0].children, vec![1]);
    }

    #[test]
    fn a_non_planar_r_part_is_reported() {
        let mut k5 = Vec::new();
        for i in 0..5 {
            for j in i + 1..5 {
                k5.push([i, j]);
            }
        }
        let d = of_arcs(5, &k5);
        assert!(d.is_one_r_part());
        assert!(d.parts[0].triconnected);
        assert_eq!(d.non_planar_parts(), vec![0]);
    }

    #[test]
    fn a_broken_decomposition_is_caught() {
        let r = |x: i64| Rational::from(x);
        let cube = primitives::cuboid([r(0), r(0), r(0)], [r(1), r(1), r(1)]).unwrap();
        let mut d = Decomposition::of_solid(&cube);
        d.parts[0].real_arcs.pop();
        assert!(d.check(6, &pairs(&cube)).is_err());
    }
}
