//! How many plane embeddings a planar graph has, and whether it has only
//! one up to mirror image — as Whitney's theorem says every 3-connected
//! planar graph does.
//!
//! An embedding here is a rotation system of Euler genus 0: for every node
//! the cyclic order of its arc ends (each arc end a dart of its own, so
//! parallel arcs and the two ends of a loop are told apart). An embedding
//! and its mirror image (every rotation reversed) count as two unless they
//! coincide. The count follows from the block–cut tree and the blocks' SPQR
//! trees, each factor exact:
//! - a block has 2 embeddings per R-node (its skeleton or the mirror image)
//!   times `(k − 1)!` per P-node of `k` arcs (their cyclic order); S-nodes
//!   and bridges add nothing;
//! - at a node where `k ≥ 2` blocks meet, with `d_i` arc ends of block `i`
//!   and `D = Σ d_i`, the blocks' ends can be interleaved without crossing
//!   in `d_1 ⋯ d_k · (D − 1)! / (D − k + 1)!` ways (a self-loop counts as a
//!   block with two ends there);
//! - connected components multiply.

use crate::graph::{Graph, NodeId};
use crate::planarity::is_planar;
use crate::spqr::{triconnected_components, BlockSpqr, SpqrKind};
use dashu_int::UBig;

/// The number of plane embeddings of `g` (see the module doc), or `None`
/// when `g` is not planar. Exact; for graphs with huge counts (a bond of a
/// million parallel arcs has `999 999!` embeddings) it costs the big-integer
/// product, see [`has_unique_embedding`] for the yes/no question alone.
pub fn embedding_count(g: &Graph) -> Option<UBig> {
    if !is_planar(g) {
        return None;
    }
    let (component, _) = g.components();
    let factors = embedding_factors(g, &triconnected_components(g), &component);
    Some(product(&factors.iter().map(|f| f.1).collect::<Vec<_>>()))
}

/// True when every connected component of the planar graph `g` has exactly
/// one plane embedding up to mirror image; `None` when `g` is not planar.
/// Every 3-connected planar graph has one (Whitney), and so has every
/// subdivision of one; so have paths and cycles.
pub fn has_unique_embedding(g: &Graph) -> Option<bool> {
    if !is_planar(g) {
        return None;
    }
    let (component, count) = g.components();
    Some(unique_given(
        count,
        &embedding_factors(g, &triconnected_components(g), &component),
    ))
}

/// The factors of the embedding count of the planar graph `g` whose blocks'
/// SPQR trees are `blocks` (as [`triconnected_components`] gives them) and
/// whose nodes lie in the connected components `component` (as
/// [`Graph::components`] numbers them): each factor at least 2, with the
/// component it belongs to.
pub(crate) fn embedding_factors(
    g: &Graph,
    blocks: &[BlockSpqr],
    component: &[usize],
) -> Vec<(usize, u64)> {
    let mut factors: Vec<(usize, u64)> = Vec::new();
    let n = g.node_count();
    // (node, arc ends of one block or loop there), one entry per pair
    let mut ends: Vec<(NodeId, u64)> = Vec::new();
    let mut last_block = vec![usize::MAX; n];
    let mut at = vec![0usize; n];
    for (b, block) in blocks.iter().enumerate() {
        let c = component[g.arc(block.arcs[0]).ends[0]];
        for t in &block.tree.nodes {
            match t.kind {
                SpqrKind::R => factors.push((c, 2)),
                // (k − 1)! for k arcs
                SpqrKind::P => factors.extend((2..t.skeleton.arcs.len() as u64).map(|x| (c, x))),
                SpqrKind::S => {}
            }
        }
        for &a in &block.arcs {
            for v in g.arc(a).ends {
                if last_block[v] != b {
                    last_block[v] = b;
                    at[v] = ends.len();
                    ends.push((v, 0));
                }
                ends[at[v]].1 += 1;
            }
        }
    }
    for a in g.arcs().iter().filter(|a| a.ends[0] == a.ends[1]) {
        ends.push((a.ends[0], 2));
    }
    // per node: k groups with d_i ends, D in all
    let mut groups = vec![(0u64, 0u64); n];
    for &(v, d) in &ends {
        groups[v].0 += 1;
        groups[v].1 += d;
    }
    for &(v, d) in &ends {
        if groups[v].0 >= 2 && d >= 2 {
            factors.push((component[v], d));
        }
    }
    for (v, &(k, total)) in groups.iter().enumerate() {
        // (D − 1)! / (D − k + 1)! = (D − 1)(D − 2) ⋯ (D − k + 2), empty for k ≤ 2
        factors.extend(
            (total + 2 - k.max(2)..total)
                .filter(|&x| x >= 2)
                .map(|x| (component[v], x)),
        );
    }
    factors
}

/// True when the factors leave each of the `count` components at most 2
/// embeddings: an embedding and its mirror image.
pub(crate) fn unique_given(count: usize, factors: &[(usize, u64)]) -> bool {
    let mut twos = vec![0u8; count];
    for &(c, x) in factors {
        if x > 2 || twos[c] == 1 {
            return false;
        }
        twos[c] = 1;
    }
    true
}

/// The product of `xs` (1 when empty), by halves so that big counts
/// multiply numbers of like size.
fn product(xs: &[u64]) -> UBig {
    match xs {
        [] => UBig::ONE,
        [x] => UBig::from(*x),
        _ => {
            let (a, b) = xs.split_at(xs.len() / 2);
            product(a) * product(b)
        }
    }
}
