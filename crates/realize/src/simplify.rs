//! Shapiro–Tal simplification: remove a vertex of degree 3, 4 or 5 and
//! re-triangulate its hole, until a tetrahedron is left.
//!
//! Removals are done in *rounds*: within a round no removed vertex is a
//! neighbour of another one removed in the same round (like the
//! Dobkin–Kirkpatrick hierarchy), which keeps the dependency depth of the
//! re-attachment small where the graph allows it.

use crate::error::{ConstructionFailure, RealizeError};
use crate::triangulation::Triangulation;

/// One simplification step, recorded for re-attachment.
#[derive(Clone, Debug)]
pub struct Removal {
    /// The removed vertex.
    pub v: usize,
    /// Its neighbours in cyclic order (the hole polygon, oriented like the surface).
    pub hole: Vec<usize>,
    /// Index into `hole` of the corner the re-triangulation fans from.
    pub fan: usize,
    /// For every hole edge `(hole[i], hole[i+1])` the third vertex of the face
    /// on the other side of it (the "ring" face, which stays when `v` returns).
    pub ring_apex: Vec<usize>,
    /// The round of the removal (0-based).
    pub round: usize,
}

impl Removal {
    /// The triangles that filled the hole (oriented like the surface).
    pub fn patch(&self) -> Vec<[usize; 3]> {
        let k = self.hole.len();
        let h = |i: usize| self.hole[(self.fan + i) % k];
        (1..k - 1).map(|j| [h(0), h(j), h(j + 1)]).collect()
    }

    /// The ring faces `(hole[i+1], hole[i], apex_i)`, oriented like the surface.
    pub fn ring(&self) -> Vec<[usize; 3]> {
        let k = self.hole.len();
        (0..k)
            .map(|i| [self.hole[(i + 1) % k], self.hole[i], self.ring_apex[i]])
            .collect()
    }
}

/// The simplification hierarchy: removals in order, and the final tetrahedron.
#[derive(Clone, Debug)]
pub struct Hierarchy {
    /// The removals, first to last.
    pub removals: Vec<Removal>,
    /// The four vertices left and their four triangles (oriented).
    pub tetrahedron: Vec<[usize; 3]>,
    /// Number of rounds.
    pub rounds: usize,
}

struct Rotations {
    rot: Vec<Vec<usize>>,
}

impl Rotations {
    fn adjacent(&self, a: usize, b: usize) -> bool {
        let (x, y) = if self.rot[a].len() <= self.rot[b].len() {
            (a, b)
        } else {
            (b, a)
        };
        self.rot[x].contains(&y)
    }

    fn pred(&self, u: usize, x: usize) -> usize {
        let r = &self.rot[u];
        let i = r.iter().position(|&y| y == x).expect("neighbour");
        r[(i + r.len() - 1) % r.len()]
    }

    /// Replaces `v` in the rotation of `u` by `with` (in order).
    fn replace(&mut self, u: usize, v: usize, with: &[usize]) {
        let r = &mut self.rot[u];
        let i = r.iter().position(|&y| y == v).expect("neighbour");
        r.splice(i..i + 1, with.iter().copied());
    }
}

/// Runs the simplification on a triangulated sphere.
pub fn simplify(t: &Triangulation) -> Result<Hierarchy, RealizeError> {
    let n = t.vertex_count();
    let mut r = Rotations { rot: t.rotations() };
    let mut alive = vec![true; n];
    let mut blocked = vec![usize::MAX; n];
    let mut m = n;
    let mut removals = Vec::with_capacity(n.saturating_sub(4));
    let mut round = 0;
    while m > 4 {
        let before = removals.len();
        for v in 0..n {
            if m == 4 {
                break;
            }
            if !alive[v] || blocked[v] == round || r.rot[v].len() > 5 {
                continue;
            }
            let hole = r.rot[v].clone();
            let k = hole.len();
            let fan = match k {
                3 => Some(0),
                4 => (0..2).find(|&s| !r.adjacent(hole[s], hole[s + 2])),
                5 => (0..5).find(|&s| {
                    !r.adjacent(hole[s], hole[(s + 2) % 5])
                        && !r.adjacent(hole[s], hole[(s + 3) % 5])
                }),
                _ => None,
            };
            let Some(fan) = fan else {
                return Err(ConstructionFailure::NoRetriangulation {
                    vertex: v,
                    degree: k,
                }
                .into());
            };
            let ring_apex: Vec<usize> =
                (0..k).map(|i| r.pred(hole[i], hole[(i + 1) % k])).collect();
            // rotations: each hole vertex replaces v by its diagonal partners
            for i in 0..k {
                let mut partners = Vec::new();
                for j in 2..k - 1 {
                    let a = (i + j) % k;
                    let is_diag = |x: usize, y: usize| {
                        let d = (y + k - x) % k;
                        x == fan && d >= 2 && d <= k - 2
                    };
                    if is_diag(i, a) || is_diag(a, i) {
                        partners.push(hole[a]);
                    }
                }
                r.replace(hole[i], v, &partners);
            }
            r.rot[v].clear();
            alive[v] = false;
            m -= 1;
            for &u in &hole {
                blocked[u] = round;
            }
            removals.push(Removal {
                v,
                hole,
                fan,
                ring_apex,
                round,
            });
        }
        if removals.len() == before {
            return Err(ConstructionFailure::SimplificationStalled.into());
        }
        round += 1;
    }
    let left: Vec<usize> = (0..n).filter(|&v| alive[v]).collect();
    let mut tetrahedron = Vec::new();
    for &u in &left {
        let ro = &r.rot[u];
        if ro.len() != 3 {
            return Err(ConstructionFailure::NotATetrahedron.into());
        }
        for i in 0..3 {
            let (a, b) = (ro[i], ro[(i + 1) % 3]);
            if u < a && u < b {
                tetrahedron.push([u, a, b]);
            }
        }
    }
    if tetrahedron.len() != 4 {
        return Err(ConstructionFailure::NotATetrahedron.into());
    }
    Ok(Hierarchy {
        removals,
        tetrahedron,
        rounds: round,
    })
}
