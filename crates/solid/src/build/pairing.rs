//! Edge pairing: the polygons' half-edges, matched across edges.
//!
//! Half-edges are sorted by their undirected edge (a stable order, the same
//! on any number of threads); every edge must be used by exactly two
//! half-edges, else the soup is open or non-manifold there. When repairing,
//! edges with more than two are handed back unpaired, for
//! [`super::repair`] to pair by their angular order. Afterwards each
//! half-edge of a two-face edge knows its twin, and [`Adjacency::pairs`]
//! lists each such edge once.

use super::Poly;
use crate::error::SolidError;
use crate::soup::Soup;
use rayon::prelude::*;
use steinitz_base::parallel::PAR_MIN;

/// The indices of `keys` in increasing key order, equal keys in index order
/// (what a stable sort gives, on any number of threads). The keys are
/// `a << 32 | b` of an edge's end vertices `a ≤ b`: a counting sort on `a`,
/// then a sort of each (small) run of equal `a` on the whole key.
pub(crate) fn order_by_keys(keys: &[u64]) -> Vec<u32> {
    let high = |k: u64| (k >> 32) as usize;
    let buckets = keys.iter().map(|&k| high(k) + 1).max().unwrap_or(0);
    let mut start = vec![0usize; buckets + 1];
    for &k in keys {
        start[high(k) + 1] += 1;
    }
    for b in 0..buckets {
        start[b + 1] += start[b];
    }
    let mut order = vec![0u32; keys.len()];
    for (i, &k) in keys.iter().enumerate() {
        let slot = &mut start[high(k)];
        order[*slot] = i as u32;
        *slot += 1;
    }
    drop(start);
    let same_run = |a: &u32, b: &u32| high(keys[*a as usize]) == high(keys[*b as usize]);
    let sort_run = |run: &mut [u32]| {
        if run.len() > 1 {
            run.sort_by_key(|&i| keys[i as usize]);
        }
    };
    if order.len() < PAR_MIN {
        order.chunk_by_mut(same_run).for_each(sort_run);
    } else {
        order.par_chunk_by_mut(same_run).for_each(sort_run);
    }
    order
}

/// Half-edges of all polygons and their pairing across edges.
pub(super) struct Adjacency {
    /// (from, to, poly)
    pub half: Vec<(usize, usize, usize)>,
    /// Each undirected edge as a pair of half-edge indices.
    pub pairs: Vec<(usize, usize)>,
    /// twin[h]: the other half-edge of h's edge.
    pub twin: Vec<usize>,
}

/// Pairs the half-edges of `polys`; the first open or non-manifold edge in
/// edge order is the error. With `repair`, an edge used by more than two
/// half-edges is not an error: its half-edges (in edge order) are the
/// second value, left without twins.
pub(super) fn pair_edges(
    polys: &[Poly],
    soup: &Soup,
    first_of: &[usize],
    repair: bool,
) -> Result<(Adjacency, Vec<Vec<usize>>), SolidError> {
    let mut half = Vec::with_capacity(polys.iter().map(|p| p.verts.len()).sum());
    for (p, poly) in polys.iter().enumerate() {
        let l = &poly.verts;
        for i in 0..l.len() {
            half.push((l[i], l[(i + 1) % l.len()], p));
        }
    }
    let key = |h: &(usize, usize, usize)| ((h.0.min(h.1) as u64) << 32) | h.0.max(h.1) as u64;
    let keys: Vec<u64> = if half.len() < PAR_MIN {
        half.iter().map(key).collect()
    } else {
        half.par_iter().map(key).collect()
    };
    let order = order_by_keys(&keys);
    let mut twin = vec![usize::MAX; half.len()];
    let mut pairs = Vec::with_capacity(half.len() / 2);
    let mut crowded = Vec::new();
    let mut i = 0;
    while i < order.len() {
        let k = keys[order[i] as usize];
        let mut j = i + 1;
        while j < order.len() && keys[order[j] as usize] == k {
            j += 1;
        }
        let h0 = half[order[i] as usize];
        match j - i {
            1 => {
                let f = polys[h0.2].input;
                return Err(SolidError::OpenEdge {
                    a: first_of[h0.0],
                    b: first_of[h0.1],
                    face: f,
                    line: soup.line(f),
                });
            }
            2 => {
                let (a, b) = (order[i] as usize, order[i + 1] as usize);
                twin[a] = b;
                twin[b] = a;
                pairs.push((a, b));
            }
            _ if repair => crowded.push(order[i..j].iter().map(|&h| h as usize).collect()),
            _ => {
                let group: Vec<usize> = order[i..j].iter().map(|&h| h as usize).collect();
                return Err(non_manifold_edge(&group, &half, polys, first_of));
            }
        }
        i = j;
    }
    Ok((Adjacency { half, pairs, twin }, crowded))
}

/// The error for an edge used by the half-edges `group` (more than two):
/// its ends and the input faces using it.
pub(super) fn non_manifold_edge(
    group: &[usize],
    half: &[(usize, usize, usize)],
    polys: &[Poly],
    first_of: &[usize],
) -> SolidError {
    let h0 = half[group[0]];
    let mut faces: Vec<usize> = group.iter().map(|&h| polys[half[h].2].input).collect();
    faces.dedup();
    SolidError::NonManifoldEdge {
        a: first_of[h0.0.min(h0.1)],
        b: first_of[h0.0.max(h0.1)],
        faces,
    }
}
