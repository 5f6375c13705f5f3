//! Canonical labelling of small multigraphs by individualisation–refinement
//! (the scheme of nauty, much simplified): colour refinement to an
//! equitable partition, branching on the first non-singleton cell, every
//! discrete partition (leaf) giving a labelling; the canonical form is the
//! smallest relabelled arc list over all leaves. Automorphisms found from
//! equal leaves prune the search (orbit pruning of the pointwise stabiliser
//! of the current path, and jumps back to where a leaf's path left the first
//! or the best path), so symmetric graphs such as stars and cycles stay cheap.
//! Exponential in the worst case: a node budget stops the search.

use super::CanonicalError;
use crate::graph::Graph;
use steinitz_base::DisjointSets;

/// Default number of search-tree nodes after which [`graph_canonical_form`] gives up.
pub const GRAPH_CANON_BUDGET: usize = 200_000;

struct Search {
    n: usize,
    /// `(neighbour, multiplicity)` per node, loops excluded.
    nbr: Vec<Vec<(u32, u32)>>,
    arcs: Vec<(u32, u32)>,
    first: Option<Leaf>,
    best: Option<Leaf>,
    gens: Vec<Vec<u32>>,
    nodes: usize,
    budget: usize,
}

struct Leaf {
    code: Vec<(u32, u32)>,
    lab: Vec<u32>,
    path: Vec<u32>,
}

/// Ranks keys: equal keys get equal colours, ordered like the keys.
fn rank_by<K: Ord + Clone>(keys: &[K]) -> (Vec<u32>, usize) {
    let mut idx: Vec<usize> = (0..keys.len()).collect();
    idx.sort_by(|&a, &b| keys[a].cmp(&keys[b]));
    let mut colour = vec![0u32; keys.len()];
    let mut c = 0u32;
    for i in 0..idx.len() {
        if i > 0 && keys[idx[i]] != keys[idx[i - 1]] {
            c += 1;
        }
        colour[idx[i]] = c;
    }
    (colour, if keys.is_empty() { 0 } else { c as usize + 1 })
}

impl Search {
    fn refine(&self, colour: &mut Vec<u32>) {
        let mut count = {
            let mut seen = colour.clone();
            seen.sort_unstable();
            seen.dedup();
            seen.len()
        };
        loop {
            let keys: Vec<(u32, Vec<(u32, u32)>)> = (0..self.n)
                .map(|v| {
                    let mut s: Vec<(u32, u32)> = self.nbr[v]
                        .iter()
                        .map(|&(w, m)| (colour[w as usize], m))
                        .collect();
                    s.sort_unstable();
                    (colour[v], s)
                })
                .collect();
            let (c, k) = rank_by(&keys);
            *colour = c;
            if k == count {
                return;
            }
            count = k;
        }
    }

    fn leaf_code(&self, lab: &[u32]) -> Vec<(u32, u32)> {
        let mut code: Vec<(u32, u32)> = self
            .arcs
            .iter()
            .map(|&(u, v)| {
                let (a, b) = (lab[u as usize], lab[v as usize]);
                (a.min(b), a.max(b))
            })
            .collect();
        code.sort_unstable();
        code
    }

    /// Automorphism mapping the leaf `lab2` onto the leaf `lab1`.
    fn automorphism(lab1: &[u32], lab2: &[u32]) -> Vec<u32> {
        let mut inv1 = vec![0u32; lab1.len()];
        for (v, &l) in lab1.iter().enumerate() {
            inv1[l as usize] = v as u32;
        }
        lab2.iter().map(|&l| inv1[l as usize]).collect()
    }

    fn common_prefix(a: &[u32], b: &[u32]) -> usize {
        a.iter().zip(b).take_while(|(x, y)| x == y).count()
    }

    fn same_orbit(&self, path: &[u32], v: u32, explored: &[u32]) -> bool {
        // orbits of the generators that fix the path pointwise
        let mut orbits = DisjointSets::<u32>::new(self.n);
        let mut any = false;
        for g in &self.gens {
            if path.iter().any(|&p| g[p as usize] != p) {
                continue;
            }
            any = true;
            for x in 0..self.n as u32 {
                orbits.union(x, g[x as usize]);
            }
        }
        if !any {
            return false;
        }
        let rv = orbits.find(v);
        explored.iter().any(|&e| orbits.find(e) == rv)
    }

    /// Explores the subtree below a refined colouring; `Some(l)` = jump back to depth `l`.
    fn search(
        &mut self,
        colour: Vec<u32>,
        path: &mut Vec<u32>,
    ) -> Result<Option<usize>, CanonicalError> {
        self.nodes += 1;
        if self.nodes > self.budget {
            return Err(CanonicalError::BudgetExceeded(self.budget));
        }
        let mut size = vec![0u32; self.n];
        for &c in &colour {
            size[c as usize] += 1;
        }
        let target = (0..self.n).find(|&c| size[c] >= 2);
        let Some(target) = target else {
            return Ok(self.leaf(colour, path));
        };
        let cell: Vec<u32> = (0..self.n as u32)
            .filter(|&v| colour[v as usize] == target as u32)
            .collect();
        let depth = path.len();
        let mut explored: Vec<u32> = Vec::new();
        for &v in &cell {
            if !explored.is_empty() && self.same_orbit(path, v, &explored) {
                continue;
            }
            let keys: Vec<u32> = (0..self.n)
                .map(|u| 2 * colour[u] + u32::from(u as u32 != v))
                .collect();
            let (mut c, _) = rank_by(&keys);
            self.refine(&mut c);
            path.push(v);
            let r = self.search(c, path)?;
            path.pop();
            explored.push(v);
            if let Some(l) = r {
                if l < depth {
                    return Ok(Some(l));
                }
            }
        }
        Ok(None)
    }

    fn leaf(&mut self, lab: Vec<u32>, path: &[u32]) -> Option<usize> {
        let code = self.leaf_code(&lab);
        let Some(first) = &self.first else {
            let leaf = Leaf {
                code,
                lab,
                path: path.to_vec(),
            };
            self.best = Some(Leaf {
                code: leaf.code.clone(),
                lab: leaf.lab.clone(),
                path: leaf.path.clone(),
            });
            self.first = Some(leaf);
            return None;
        };
        if code == first.code {
            let g = Self::automorphism(&first.lab, &lab);
            let l = Self::common_prefix(path, &first.path);
            self.gens.push(g);
            return Some(l);
        }
        let best = self.best.as_ref().expect("set with first");
        match code.cmp(&best.code) {
            std::cmp::Ordering::Equal => {
                let g = Self::automorphism(&best.lab, &lab);
                let l = Self::common_prefix(path, &best.path);
                self.gens.push(g);
                Some(l)
            }
            std::cmp::Ordering::Less => {
                self.best = Some(Leaf {
                    code,
                    lab,
                    path: path.to_vec(),
                });
                None
            }
            std::cmp::Ordering::Greater => None,
        }
    }
}

/// A canonical form of any multigraph: `"<n>:"` followed by the arcs of the
/// canonically relabelled graph as `u-v` (`u <= v`, loops as `u-u`, parallel
/// arcs repeated), sorted and comma-separated. Equal exactly for isomorphic
/// graphs. Gives up with [`CanonicalError::BudgetExceeded`] after
/// `budget` search nodes.
pub fn graph_canonical_form(g: &Graph, budget: usize) -> Result<String, CanonicalError> {
    let n = g.node_count();
    let mut nbr: Vec<Vec<(u32, u32)>> = vec![Vec::new(); n];
    let mut loops = vec![0u32; n];
    let mut arcs = Vec::with_capacity(g.arc_count());
    for a in g.arcs() {
        let [u, v] = a.ends;
        arcs.push((u as u32, v as u32));
        if u == v {
            loops[u] += 1;
        } else {
            nbr[u].push((v as u32, 1));
            nbr[v].push((u as u32, 1));
        }
    }
    for list in &mut nbr {
        list.sort_unstable();
        let mut merged: Vec<(u32, u32)> = Vec::with_capacity(list.len());
        for &(w, m) in list.iter() {
            match merged.last_mut() {
                Some(last) if last.0 == w => last.1 += m,
                _ => merged.push((w, m)),
            }
        }
        *list = merged;
    }
    let keys: Vec<(u32, u32)> = (0..n)
        .map(|v| (nbr[v].iter().map(|x| x.1).sum::<u32>(), loops[v]))
        .collect();
    let (mut colour, _) = rank_by(&keys);
    let mut s = Search {
        n,
        nbr,
        arcs,
        first: None,
        best: None,
        gens: Vec::new(),
        nodes: 0,
        budget,
    };
    s.refine(&mut colour);
    let mut path = Vec::new();
    s.search(colour, &mut path)?;
    let code = s.best.map(|b| b.code).unwrap_or_default();
    let body: Vec<String> = code.iter().map(|(a, b)| format!("{a}-{b}")).collect();
    Ok(format!("{n}:{}", body.join(",")))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stars_and_cycles_are_cheap_and_relabelling_invariant() {
        let star = Graph::from_arcs(41, (1..41).map(|i| (0, i)));
        let star2 = Graph::from_arcs(41, (0..40).map(|i| (i, 40)));
        assert_eq!(
            graph_canonical_form(&star, 10_000).unwrap(),
            graph_canonical_form(&star2, 10_000).unwrap()
        );
        let c = Graph::from_arcs(30, (0..30).map(|i| (i, (i + 1) % 30)));
        let c2 = Graph::from_arcs(30, (0..30).map(|i| ((7 * i) % 30, (7 * i + 7) % 30)));
        assert_eq!(
            graph_canonical_form(&c, 10_000).unwrap(),
            graph_canonical_form(&c2, 10_000).unwrap()
        );
        let empty = Graph::new(30);
        assert!(graph_canonical_form(&empty, 10_000).is_ok());
    }

    #[test]
    fn distinguishes_non_isomorphic_cospectral_like_pairs() {
        // C6 vs two triangles: same degrees, not isomorphic
        let c6 = Graph::from_arcs(6, (0..6).map(|i| (i, (i + 1) % 6)));
        let tt = Graph::from_arcs(6, [(0, 1), (1, 2), (2, 0), (3, 4), (4, 5), (5, 3)]);
        assert_ne!(
            graph_canonical_form(&c6, 1000).unwrap(),
            graph_canonical_form(&tt, 1000).unwrap()
        );
        // multigraphs: a double arc differs from a loop
        let a = Graph::from_arcs(2, [(0, 1), (0, 1)]);
        let b = Graph::from_arcs(2, [(0, 1), (1, 1)]);
        assert_ne!(
            graph_canonical_form(&a, 1000).unwrap(),
            graph_canonical_form(&b, 1000).unwrap()
        );
    }
}
