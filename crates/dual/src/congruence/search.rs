//! The search for a congruence: a candidate correspondence of one dart
//! extended over a component by walking the edge rotations, the exact
//! motion fixed by four affinely independent vertices and their images,
//! checked on every vertex, then the other components placed by that
//! motion.
//!
//! A walk maps vertices and faces injectively and checks classes, degrees
//! and rotations on the way; everything it mapped is undone when a
//! candidate fails, so one [`Search`] serves every candidate.

use std::collections::HashMap;

use super::invariants::{Geometry, Invariants, NONE};
use super::Congruence;
use steinitz_exact::number::rational_to_f64;
use steinitz_exact::{AffineMap, Point, Rational};
use steinitz_solid::motion::Motion;
use steinitz_solid::Solid;

/// The state of one candidate extension: partial maps of vertices and faces.
pub(super) struct Search<'s> {
    a: &'s Solid,
    b: &'s Solid,
    ia: &'s Invariants,
    ib: &'s Invariants,
    vmap: Vec<u32>,
    vinv: Vec<u32>,
    /// For a mapped vertex of `a`: (position in its rotation, image position).
    base: Vec<(u32, u32)>,
    fmap: Vec<u32>,
    finv: Vec<u32>,
    touched_v: Vec<u32>,
    touched_f: Vec<u32>,
    queue: Vec<u32>,
    positions: Option<HashMap<Point, u32>>,
}

impl<'s> Search<'s> {
    pub(super) fn new(
        a: &'s Solid,
        b: &'s Solid,
        ia: &'s Invariants,
        ib: &'s Invariants,
    ) -> Search<'s> {
        let (nv, nf) = (a.vertices().len(), a.faces().len());
        Search {
            a,
            b,
            ia,
            ib,
            vmap: vec![NONE; nv],
            vinv: vec![NONE; b.vertices().len()],
            base: vec![(0, 0); nv],
            fmap: vec![NONE; nf],
            finv: vec![NONE; b.faces().len()],
            touched_v: Vec::new(),
            touched_f: Vec::new(),
            queue: Vec::new(),
            positions: None,
        }
    }

    /// Undoes every mapping made since the last reset.
    pub(super) fn reset(&mut self) {
        self.undo_to(0, 0);
    }

    /// Undoes the mappings made after `tv` vertices and `tf` faces were mapped.
    fn undo_to(&mut self, tv: usize, tf: usize) {
        for v in self.touched_v.drain(tv..) {
            let w = self.vmap[v as usize];
            self.vinv[w as usize] = NONE;
            self.vmap[v as usize] = NONE;
        }
        for f in self.touched_f.drain(tf..) {
            let g = self.fmap[f as usize];
            self.finv[g as usize] = NONE;
            self.fmap[f as usize] = NONE;
        }
        self.queue.clear();
    }

    fn map_vertex(&mut self, v: usize, w: usize, base: (u32, u32)) -> bool {
        if self.vinv[w] != NONE || self.ia.vertex_class[v] != self.ib.vertex_class[w] {
            return false;
        }
        self.vmap[v] = w as u32;
        self.vinv[w] = v as u32;
        self.base[v] = base;
        self.touched_v.push(v as u32);
        self.queue.push(v as u32);
        true
    }

    fn map_face(&mut self, f: usize, g: usize) -> bool {
        match self.fmap[f] {
            NONE => {
                if self.finv[g] != NONE || self.ia.face_class[f] != self.ib.face_class[g] {
                    return false;
                }
                self.fmap[f] = g as u32;
                self.finv[g] = f as u32;
                self.touched_f.push(f as u32);
                true
            }
            h => h as usize == g,
        }
    }

    /// Extends `dart (a0, i0) ↦ dart (b0, j0)` over the component of `a0`;
    /// `mirror` reverses the rotations. False on any mismatch.
    pub(super) fn walk(
        &mut self,
        mirror: bool,
        a0: usize,
        i0: usize,
        b0: usize,
        j0: usize,
    ) -> bool {
        if self.vmap[a0] != NONE || !self.map_vertex(a0, b0, (i0 as u32, j0 as u32)) {
            return false;
        }
        let (ia, ib) = (self.ia, self.ib);
        let (da, db) = (&ia.darts, &ib.darts);
        while let Some(v) = self.queue.pop() {
            let v = v as usize;
            let w = self.vmap[v] as usize;
            let deg = da.degree(v);
            let (iv, jv) = (self.base[v].0 as usize, self.base[v].1 as usize);
            for k in 0..deg {
                let i = (iv + k) % deg;
                let j = image_position(jv, k, deg, mirror);
                let (dart_a, dart_b) = (da.dart(v, i), db.dart(w, j));
                if ia.edge_class[da.edge[dart_a] as usize]
                    != ib.edge_class[db.edge[dart_b] as usize]
                {
                    return false;
                }
                // face i lies between edges i − 1 and i; mirrored, between j + 1 and j
                let g = if mirror {
                    db.face[db.dart(w, (j + 1) % deg)]
                } else {
                    db.face[dart_b]
                };
                if !self.map_face(da.face[dart_a] as usize, g as usize) {
                    return false;
                }
                let (u, u2) = (da.neighbour[dart_a] as usize, db.neighbour[dart_b] as usize);
                let (p, q) = (da.back[dart_a], db.back[dart_b]);
                if self.vmap[u] == NONE {
                    if !self.map_vertex(u, u2, (p, q)) {
                        return false;
                    }
                } else {
                    if self.vmap[u] as usize != u2 {
                        return false;
                    }
                    // the edge must also agree with u's own dart correspondence
                    let du = da.degree(u);
                    let (pu, qu) = (self.base[u].0 as usize, self.base[u].1 as usize);
                    let k_u = (p as usize + du - pu) % du;
                    if image_position(qu, k_u, du, mirror) != q as usize {
                        return false;
                    }
                }
            }
        }
        true
    }

    /// Tries one anchor candidate: walk, motion, remaining components.
    pub(super) fn try_candidate(
        &mut self,
        geometry: &Geometry,
        mirror: bool,
        a0: usize,
        i0: usize,
        b0: usize,
        j0: usize,
    ) -> Option<Congruence> {
        if !self.walk(mirror, a0, i0, b0, j0) {
            return None;
        }
        let first = self.ia.component[a0] as usize;
        let frame = geometry.frames[first]?;
        let pa = self.a.vertices();
        let pb = self.b.vertices();
        let fa = frame.map(|v| pa[v].clone());
        let fb = frame.map(|v| pb[self.vmap[v] as usize].clone());
        let motion = motion_from_frames(&fa, &fb, mirror)?;
        let im = motion.integer_form();
        if !geometry.component_vertices[first]
            .iter()
            .all(|&v| im.maps(&pa[v], &pb[self.vmap[v] as usize]))
        {
            return None;
        }
        let ia = self.ia;
        let ib = self.ib;
        for (c, vs) in geometry.component_vertices.iter().enumerate() {
            if c == first {
                continue;
            }
            let v = vs[0];
            let u = ia.darts.neighbour[ia.darts.dart(v, 0)] as usize;
            let w = self.locate(&motion, &pa[v])?;
            let u2 = self.locate(&motion, &pa[u])?;
            let db = &ib.darts;
            let j = (0..db.degree(w)).find(|&j| db.neighbour[db.dart(w, j)] as usize == u2)?;
            if !self.walk(mirror, v, 0, w, j) {
                return None;
            }
            if !vs
                .iter()
                .all(|&x| im.maps(&pa[x], &pb[self.vmap[x] as usize]))
            {
                return None;
            }
        }
        Some(Congruence {
            vertex_map: self.vmap.iter().map(|&w| w as usize).collect(),
            proper: !mirror,
            rotation: motion
                .matrix
                .clone()
                .map(|r| r.map(|e| rational_to_f64(&e))),
            translation: motion.translation.clone().map(|e| rational_to_f64(&e)),
            exact: Some(motion),
        })
    }

    /// The vertex of `b` at the exact image of `p`.
    fn locate(&mut self, motion: &Motion, p: &Point) -> Option<usize> {
        let b = self.b;
        let positions = self.positions.get_or_insert_with(|| {
            b.vertices()
                .iter()
                .enumerate()
                .map(|(i, p)| (p.clone(), i as u32))
                .collect()
        });
        positions.get(&motion.apply(p)).map(|&i| i as usize)
    }

    /// Combinatorial matching of every component of `a` to an unused one of
    /// `b`, with backtracking over the choices for earlier components.
    pub(super) fn match_all_components(&mut self, mirror: bool) -> bool {
        let mut first = vec![usize::MAX; self.ia.components];
        for v in 0..self.a.vertices().len() {
            let c = self.ia.component[v] as usize;
            if first[c] == usize::MAX {
                first[c] = v;
            }
        }
        self.match_from(mirror, &first, 0)
    }

    fn match_from(&mut self, mirror: bool, anchors: &[usize], k: usize) -> bool {
        let Some(&a0) = anchors.get(k) else {
            return true;
        };
        let ib = self.ib;
        for b0 in 0..self.b.vertices().len() {
            if self.vinv[b0] != NONE || self.ia.vertex_class[a0] != ib.vertex_class[b0] {
                continue;
            }
            for j0 in 0..ib.darts.degree(b0) {
                let (tv, tf) = (self.touched_v.len(), self.touched_f.len());
                if self.walk(mirror, a0, 0, b0, j0) && self.match_from(mirror, anchors, k + 1) {
                    return true;
                }
                self.undo_to(tv, tf);
            }
        }
        false
    }
}

/// Position in the image rotation of the `k`-th edge after the base.
fn image_position(base: usize, k: usize, deg: usize, mirror: bool) -> usize {
    if mirror {
        (base + deg - k % deg) % deg
    } else {
        (base + k) % deg
    }
}

/// The exact motion `x ↦ R x + t` with `R (a_k − a_0) = b_k − b_0`, when `R`
/// is orthogonal with determinant `+1` (`mirror` false) or `−1` (true).
fn motion_from_frames(a: &[Point; 4], b: &[Point; 4], mirror: bool) -> Option<Motion> {
    let m = AffineMap::from_frames(a, b)?;
    if !m.is_orthogonal() {
        return None;
    }
    let want = if mirror {
        -Rational::ONE
    } else {
        Rational::ONE
    };
    (m.determinant() == want).then_some(m)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotations_step_backwards_when_mirrored() {
        assert_eq!(image_position(2, 1, 5, false), 3);
        assert_eq!(image_position(2, 1, 5, true), 1);
        assert_eq!(image_position(0, 4, 5, true), 1);
        assert_eq!(image_position(4, 3, 5, false), 2);
    }
}
