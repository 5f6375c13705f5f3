//! Congruence of solids: are two solids the same up to a rigid motion, and
//! which motion?
//!
//! Two solids are congruent when an isometry of space (a rotation, or with
//! `allow_mirror` also a reflection, followed by a translation) maps one onto
//! the other: vertices onto vertices, faces onto faces, loops onto loops.
//! Solids are canonical (coplanar adjacent faces merged, vertices inside
//! straight edges removed), so such a map is a bijection of vertices that
//! keeps the combinatorial structure.
//!
//! # Algorithm
//!
//! 1. **Invariants.** Every edge gets an exact class: its squared length,
//!    the signed squared cosine of the angle between its faces' normals and
//!    whether it is convex or reflex (all exact rationals or signs, all kept
//!    by every isometry, mirror included). Every vertex gets the multiset of
//!    its edges' classes, every face its loop sizes. The class histograms of
//!    the two solids must agree.
//! 2. **Candidates.** An anchor dart (a vertex and one of its edges) of `a`
//!    is chosen whose classes are rarest in `b`; each dart of `b` with the
//!    same classes, in each allowed orientation, is a candidate.
//! 3. **Extension.** A map of oriented surfaces is determined by one dart:
//!    walking the edge rotations around the vertices extends the candidate
//!    over the anchor's *component* (the connected part of the graph of
//!    vertices and edges: a shell, or a part of one, since the loops of a
//!    face with holes are joined only through the face), checking degrees,
//!    edge classes, faces and injectivity on the way; a mismatch rejects the
//!    candidate early.
//! 4. **Motion.** Four affinely independent vertices of that component and their
//!    images give the linear part `R = B·A⁻¹` and the translation exactly (both
//!    solids have rational vertices, so a motion between them is always
//!    rational). `R` must be exactly orthogonal with determinant `+1` (proper)
//!    or `−1` (mirror), and must map every vertex of the component onto its
//!    image (checked in exact integer arithmetic).
//! 5. **Other components.** Each further component of `a` (other shells,
//!    the far loops of faces with holes) is placed by the motion:
//!    the exact images of one vertex and a neighbour name the dart of `b` to
//!    walk from, and the walk is checked against the motion again. Faces
//!    met from several components must map to the same face every time.
//!
//! Every decision is exact. The cost is `O(n)` for the invariants plus
//! `O(n)` per candidate that survives the walk; a wrong candidate usually
//! fails after a few darts, and a solid without symmetry has about one
//! candidate.

use std::collections::HashMap;
use std::hash::Hash;

use steinitz_exact::number::{gcd_all, rational_to_f64};
use steinitz_exact::{orient3d, Int, Point, Rational, Sign};
use steinitz_solid::motion::Motion;
use steinitz_solid::Solid;

/// A rigid motion found between two solids.
#[derive(Clone, Debug)]
pub struct Congruence {
    /// `vertex_map[v]` is the vertex of `b` that vertex `v` of `a` goes to.
    pub vertex_map: Vec<usize>,
    /// True for a rotation (determinant `+1`), false for a mirror motion
    /// (determinant `−1`).
    pub proper: bool,
    /// The linear part, row major, as floats (for display): `b = R·a + t`.
    pub rotation: [[f64; 3]; 3],
    /// The translation `t`, as floats (for display).
    pub translation: [f64; 3],
    /// The exact motion mapping `a` onto `b`, checked exactly orthogonal.
    /// Always `Some` for a found congruence: both solids have rational
    /// vertices spanning space, so the motion between them is rational.
    pub exact: Option<Motion>,
}

impl Congruence {
    /// The rotation as an axis (unit vector) and an angle in degrees in
    /// `[0, 180]`, for display. For a mirror motion (`proper` false) this is
    /// the rotation `−R`: the motion is that rotation followed by the point
    /// reflection `x ↦ −x` (then the translation). The axis is arbitrary
    /// (`[0, 0, 1]`) for the identity.
    pub fn axis_angle(&self) -> ([f64; 3], f64) {
        let sign = if self.proper { 1.0 } else { -1.0 };
        let r = self.rotation.map(|row| row.map(|e| sign * e));
        let trace = r[0][0] + r[1][1] + r[2][2];
        let angle = ((trace - 1.0) / 2.0).clamp(-1.0, 1.0).acos();
        let skew = [r[2][1] - r[1][2], r[0][2] - r[2][0], r[1][0] - r[0][1]];
        let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        let axis = if norm(skew) > 1e-6 {
            skew.map(|c| c / norm(skew))
        } else if trace > 0.0 {
            [0.0, 0.0, 1.0]
        } else {
            // a half turn: R + I = 2 a aᵀ, take its largest column
            let k = (0..3)
                .max_by(|&i, &j| r[i][i].total_cmp(&r[j][j]))
                .unwrap_or(0);
            let col = [0, 1, 2].map(|i| r[i][k] + if i == k { 1.0 } else { 0.0 });
            col.map(|c| c / norm(col))
        };
        (axis, angle.to_degrees())
    }

    /// A few lines for people: the kind of motion, its axis and angle, the
    /// translation, and the exact matrix and translation as `p/q` strings.
    pub fn describe(&self) -> String {
        let (axis, angle) = self.axis_angle();
        let kind = if self.proper {
            "rotation"
        } else {
            "rotation then point reflection (mirror)"
        };
        let t = self.translation;
        let mut out = format!(
            "{kind} by {angle:.6}° about ({:.6}, {:.6}, {:.6}), then translation ({:.6}, {:.6}, {:.6})",
            axis[0], axis[1], axis[2], t[0], t[1], t[2]
        );
        if let Some(m) = &self.exact {
            let s = steinitz_exact::number::rational_to_string;
            for (row, ti) in m.matrix.iter().zip(&m.translation) {
                out.push_str(&format!(
                    "\n  [{} {} {}] + {}",
                    s(&row[0]),
                    s(&row[1]),
                    s(&row[2]),
                    s(ti)
                ));
            }
        }
        out
    }
}

/// Decides whether `a` and `b` are congruent and returns a motion mapping `a`
/// onto `b`, or `None`.
///
/// With `allow_mirror` false only rotations (determinant `+1`) count; with
/// it true a reflection is accepted as well, but a rotation is preferred
/// when both exist (so `proper` is false only for chiral pairs).
pub fn congruence(a: &Solid, b: &Solid, allow_mirror: bool) -> Option<Congruence> {
    if !same_sizes(a, b) {
        return None;
    }
    let mut interner = Interner::default();
    let ia = Invariants::new(a, &mut interner);
    let ib = Invariants::new(b, &mut interner);
    if !ia.same_counts(&ib, a, b) {
        return None;
    }
    let geometry = Geometry::new(a, &ia);
    let (a0, i0) = ia.anchor(&ib, &geometry)?;
    let mut search = Search::new(a, b, &ia, &ib);
    for &mirror in orientations(allow_mirror) {
        for (b0, j0) in candidates(&ia, &ib, a0, i0) {
            if let Some(found) = search.try_candidate(&geometry, mirror, a0, i0, b0, j0) {
                return Some(found);
            }
            search.reset();
        }
    }
    None
}

/// Whether `a` and `b` have the same combinatorial structure (an
/// isomorphism of their oriented surfaces, faces and holes included;
/// orientation reversing ones too when `allow_mirror`), ignoring geometry.
pub fn combinatorially_equivalent(a: &Solid, b: &Solid, allow_mirror: bool) -> bool {
    if !same_sizes(a, b) {
        return false;
    }
    let mut interner = Interner::default();
    let ia = Invariants::combinatorial(a, &mut interner);
    let ib = Invariants::combinatorial(b, &mut interner);
    if !ia.same_counts(&ib, a, b) {
        return false;
    }
    let mut search = Search::new(a, b, &ia, &ib);
    for &mirror in orientations(allow_mirror) {
        if search.match_all_components(mirror) {
            return true;
        }
        search.reset();
    }
    false
}

/// The number of congruences of `a` onto itself: the order of its symmetry
/// group (rotations only, or rotations and reflections with `allow_mirror`).
pub fn symmetry_count(a: &Solid, allow_mirror: bool) -> usize {
    let mut interner = Interner::default();
    let ia = Invariants::new(a, &mut interner);
    let geometry = Geometry::new(a, &ia);
    let Some((a0, i0)) = ia.anchor(&ia, &geometry) else {
        return 0;
    };
    let mut search = Search::new(a, a, &ia, &ia);
    let mut count = 0;
    for &mirror in orientations(allow_mirror) {
        for (b0, j0) in candidates(&ia, &ia, a0, i0) {
            if search
                .try_candidate(&geometry, mirror, a0, i0, b0, j0)
                .is_some()
            {
                count += 1;
            }
            search.reset();
        }
    }
    count
}

/// Same numbers of vertices, edges, faces, inner loops and shells.
fn same_sizes(a: &Solid, b: &Solid) -> bool {
    a.vertices().len() == b.vertices().len()
        && a.edges().len() == b.edges().len()
        && a.faces().len() == b.faces().len()
        && a.inner_loops() == b.inner_loops()
        && a.shells().len() == b.shells().len()
}

fn orientations(allow_mirror: bool) -> &'static [bool] {
    if allow_mirror {
        &[false, true]
    } else {
        &[false]
    }
}

/// The darts of `b` with the classes of the anchor dart `(a0, i0)` of `a`.
fn candidates<'i>(
    ia: &'i Invariants,
    ib: &'i Invariants,
    a0: usize,
    i0: usize,
) -> impl Iterator<Item = (usize, usize)> + 'i {
    let want_vertex = ia.vertex_class[a0];
    let want_edge = ia.edge_class[ia.darts.edge[ia.darts.dart(a0, i0)] as usize];
    (0..ib.vertex_class.len())
        .filter(move |&b0| ib.vertex_class[b0] == want_vertex)
        .flat_map(move |b0| {
            (0..ib.darts.degree(b0))
                .filter(move |&j0| {
                    ib.edge_class[ib.darts.edge[ib.darts.dart(b0, j0)] as usize] == want_edge
                })
                .map(move |j0| (b0, j0))
        })
}

const NONE: u32 = u32::MAX;

/// Gives small integer ids to equal keys, shared by both solids.
#[derive(Default)]
struct Interner {
    edges: HashMap<(Rational, Rational, Sign), u32>,
    lists: HashMap<Vec<u32>, u32>,
}

fn intern<K: Hash + Eq>(map: &mut HashMap<K, u32>, key: K) -> u32 {
    let next = map.len() as u32;
    *map.entry(key).or_insert(next)
}

/// The darts (vertex, position in its edge rotation) of a solid, flattened.
struct Darts {
    /// Darts of vertex `v` are `offset[v]..offset[v + 1]`.
    offset: Vec<u32>,
    /// The edge of each dart.
    edge: Vec<u32>,
    /// The other end of the dart's edge.
    neighbour: Vec<u32>,
    /// Face `i` of the vertex's face cycle (between edges `i − 1` and `i`).
    face: Vec<u32>,
    /// Position of the same edge in the neighbour's rotation.
    back: Vec<u32>,
}

impl Darts {
    fn new(s: &Solid) -> Darts {
        let nv = s.vertices().len();
        let mut offset = Vec::with_capacity(nv + 1);
        let mut total = 0u32;
        offset.push(0);
        for v in 0..nv {
            total += s.edge_cycle(v).len() as u32;
            offset.push(total);
        }
        let n = total as usize;
        let mut edge = Vec::with_capacity(n);
        let mut neighbour = Vec::with_capacity(n);
        let mut face = Vec::with_capacity(n);
        // position of each edge in the rotation of its vertices[0] and vertices[1]
        let mut pos = vec![[0u32; 2]; s.edges().len()];
        for v in 0..nv {
            for (i, (&e, &f)) in s.edge_cycle(v).iter().zip(s.face_cycle(v)).enumerate() {
                let ends = s.edges()[e].vertices;
                let side = usize::from(ends[0] != v);
                pos[e][side] = i as u32;
                edge.push(e as u32);
                neighbour.push(ends[1 - side] as u32);
                face.push(f as u32);
            }
        }
        let mut back = Vec::with_capacity(n);
        for v in 0..nv {
            for &e in s.edge_cycle(v) {
                let side = usize::from(s.edges()[e].vertices[0] != v);
                back.push(pos[e][1 - side]);
            }
        }
        Darts {
            offset,
            edge,
            neighbour,
            face,
            back,
        }
    }

    fn degree(&self, v: usize) -> usize {
        (self.offset[v + 1] - self.offset[v]) as usize
    }

    fn dart(&self, v: usize, i: usize) -> usize {
        self.offset[v] as usize + i
    }
}

/// Class ids of the edges, vertices and faces of one solid.
struct Invariants {
    darts: Darts,
    edge_class: Vec<u32>,
    vertex_class: Vec<u32>,
    face_class: Vec<u32>,
    /// The connected component of each vertex in the graph of vertices and
    /// edges (finer than the shells: the loops of a face with holes may lie
    /// in different components).
    component: Vec<u32>,
    /// Number of components.
    components: usize,
}

impl Invariants {
    /// Exact metric classes.
    fn new(s: &Solid, interner: &mut Interner) -> Invariants {
        let edge_class = s
            .edges()
            .iter()
            .map(|e| {
                let key = edge_key(s, e.vertices, e.faces);
                intern(&mut interner.edges, key)
            })
            .collect();
        Invariants::with_edge_classes(s, edge_class, interner)
    }

    /// Only the combinatorics: every edge in one class.
    fn combinatorial(s: &Solid, interner: &mut Interner) -> Invariants {
        Invariants::with_edge_classes(s, vec![0; s.edges().len()], interner)
    }

    fn with_edge_classes(s: &Solid, edge_class: Vec<u32>, interner: &mut Interner) -> Invariants {
        let darts = Darts::new(s);
        let nv = s.vertices().len();
        let mut key = Vec::new();
        let vertex_class = (0..nv)
            .map(|v| {
                key.clear();
                key.extend(s.edge_cycle(v).iter().map(|&e| edge_class[e]));
                key.sort_unstable();
                intern(&mut interner.lists, key.clone())
            })
            .collect();
        let face_class = s
            .faces()
            .iter()
            .map(|f| {
                // outer size, a marker, then the sorted hole sizes
                let mut holes: Vec<u32> = f.loops[1..].iter().map(|l| l.len() as u32).collect();
                holes.sort_unstable();
                let mut key = vec![f.loops[0].len() as u32, u32::MAX];
                key.extend(holes);
                intern(&mut interner.lists, key)
            })
            .collect();
        let (component, components) = vertex_components(&darts, nv);
        Invariants {
            darts,
            edge_class,
            vertex_class,
            face_class,
            component,
            components,
        }
    }

    /// Same element counts and class histograms.
    fn same_counts(&self, other: &Invariants, a: &Solid, b: &Solid) -> bool {
        if !same_sizes(a, b) || self.components != other.components {
            return false;
        }
        let sorted = |v: &[u32]| {
            let mut v = v.to_vec();
            v.sort_unstable();
            v
        };
        sorted(&self.edge_class) == sorted(&other.edge_class)
            && sorted(&self.vertex_class) == sorted(&other.vertex_class)
            && sorted(&self.face_class) == sorted(&other.face_class)
    }

    /// The anchor dart of `self` (a vertex in a component spanning space and one
    /// of its edges) whose classes are rarest in `other`.
    fn anchor(&self, other: &Invariants, geometry: &Geometry) -> Option<(usize, usize)> {
        let mut vertex_count: HashMap<u32, u32> = HashMap::new();
        for &c in &other.vertex_class {
            *vertex_count.entry(c).or_default() += 1;
        }
        let mut edge_count: HashMap<u32, u32> = HashMap::new();
        for &c in &other.edge_class {
            *edge_count.entry(c).or_default() += 1;
        }
        let v = (0..self.vertex_class.len())
            .filter(|&v| geometry.frames[self.component[v] as usize].is_some())
            .min_by_key(|&v| {
                vertex_count
                    .get(&self.vertex_class[v])
                    .copied()
                    .unwrap_or(0)
            })?;
        let d = &self.darts;
        let i = (0..d.degree(v)).min_by_key(|&i| {
            let c = self.edge_class[d.edge[d.dart(v, i)] as usize];
            edge_count.get(&c).copied().unwrap_or(0)
        })?;
        Some((v, i))
    }
}

/// The exact class of an edge: squared length, signed squared cosine of the
/// angle between the normals of its faces, and the sign telling convex
/// (positive) from reflex (negative) edges.
fn edge_key(s: &Solid, ends: [usize; 2], faces: [usize; 2]) -> (Rational, Rational, Sign) {
    let p = s.vertices()[ends[0]].homogeneous();
    let q = s.vertices()[ends[1]].homogeneous();
    // direction scaled by the positive factor w_p·w_q
    let d: [Int; 3] = [0, 1, 2].map(|i| &q[i] * &p[3] - &p[i] * &q[3]);
    let len_num = &d[0] * &d[0] + &d[1] * &d[1] + &d[2] * &d[2];
    let ww = &p[3] * &q[3];
    let length2 = Rational::from_parts_signed(len_num, &ww * &ww);
    let n0 = s.faces()[faces[0]].plane.normal();
    let n1 = s.faces()[faces[1]].plane.normal();
    let dot = n0[0] * n1[0] + n0[1] * n1[1] + n0[2] * n1[2];
    let norm = |n: [&Int; 3]| n[0] * n[0] + n[1] * n[1] + n[2] * n[2];
    let cos2 = Rational::from_parts_signed(&dot * &dot, norm(n0) * norm(n1));
    let cos2 = if dot < Int::ZERO { -cos2 } else { cos2 };
    // (n0 × n1)·d > 0 for a convex edge (faces[0] runs ends[0] → ends[1])
    let cross = [
        n0[1] * n1[2] - n0[2] * n1[1],
        n0[2] * n1[0] - n0[0] * n1[2],
        n0[0] * n1[1] - n0[1] * n1[0],
    ];
    let turn = &cross[0] * &d[0] + &cross[1] * &d[1] + &cross[2] * &d[2];
    (length2, cos2, Sign::of(&turn))
}

/// The vertices of each component of `a` (see [`Invariants::component`])
/// and four affinely independent ones among them (`None` for a component
/// that does not span space).
struct Geometry {
    frames: Vec<Option<[usize; 4]>>,
    component_vertices: Vec<Vec<usize>>,
}

impl Geometry {
    fn new(a: &Solid, ia: &Invariants) -> Geometry {
        let mut component_vertices = vec![Vec::new(); ia.components];
        for (v, &c) in ia.component.iter().enumerate() {
            component_vertices[c as usize].push(v);
        }
        let frames = component_vertices
            .iter()
            .map(|vs| affine_frame(a.vertices(), vs))
            .collect();
        Geometry {
            frames,
            component_vertices,
        }
    }
}

/// Connected components of the graph of vertices and edges.
fn vertex_components(darts: &Darts, nv: usize) -> (Vec<u32>, usize) {
    let mut component = vec![NONE; nv];
    let mut count = 0;
    let mut stack = Vec::new();
    for start in 0..nv {
        if component[start] != NONE {
            continue;
        }
        component[start] = count as u32;
        stack.push(start);
        while let Some(v) = stack.pop() {
            for d in darts.offset[v] as usize..darts.offset[v + 1] as usize {
                let u = darts.neighbour[d] as usize;
                if component[u] == NONE {
                    component[u] = count as u32;
                    stack.push(u);
                }
            }
        }
        count += 1;
    }
    (component, count)
}

/// Four affinely independent points among `vs`, if any.
fn affine_frame(points: &[Point], vs: &[usize]) -> Option<[usize; 4]> {
    let &p0 = vs.first()?;
    let &p1 = vs.iter().find(|&&v| points[v] != points[p0])?;
    let c = |v: usize| points[v].coords();
    let (o, u) = (c(p0), c(p1));
    let du = [0, 1, 2].map(|i| &u[i] - &o[i]);
    let &p2 = vs.iter().find(|&&v| {
        let w = c(v);
        let dw = [0, 1, 2].map(|i| &w[i] - &o[i]);
        (0..3).any(|i| {
            let (j, k) = ((i + 1) % 3, (i + 2) % 3);
            &du[j] * &dw[k] != &du[k] * &dw[j]
        })
    })?;
    let &p3 = vs
        .iter()
        .find(|&&v| orient3d(&points[p0], &points[p1], &points[p2], &points[v]) != Sign::Zero)?;
    Some([p0, p1, p2, p3])
}

/// The exact motion `x ↦ R x + t` with `R (a_k − a_0) = b_k − b_0`, when `R`
/// is orthogonal with determinant `+1` (`mirror` false) or `−1` (true).
fn motion_from_frames(a: &[Point; 4], b: &[Point; 4], mirror: bool) -> Option<Motion> {
    let ca = a.clone().map(|p| p.coords());
    let cb = b.clone().map(|p| p.coords());
    // column k holds the difference of point k + 1 to point 0
    let col = |c: &[[Rational; 3]; 4], i: usize, k: usize| &c[k + 1][i] - &c[0][i];
    let am: [[Rational; 3]; 3] = [0, 1, 2].map(|i| [0, 1, 2].map(|k| col(&ca, i, k)));
    let bm: [[Rational; 3]; 3] = [0, 1, 2].map(|i| [0, 1, 2].map(|k| col(&cb, i, k)));
    let inv = inverse(&am)?;
    let r: [[Rational; 3]; 3] = [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| &bm[i][0] * &inv[0][j] + &bm[i][1] * &inv[1][j] + &bm[i][2] * &inv[2][j])
    });
    let t: [Rational; 3] = [0, 1, 2]
        .map(|i| &cb[0][i] - (&r[i][0] * &ca[0][0] + &r[i][1] * &ca[0][1] + &r[i][2] * &ca[0][2]));
    let m = Motion {
        matrix: r,
        translation: t,
    };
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

/// The inverse of a rational 3×3 matrix, `None` when it is singular.
fn inverse(m: &[[Rational; 3]; 3]) -> Option<[[Rational; 3]; 3]> {
    let cof = |i: usize, j: usize| {
        let (r0, r1) = ((i + 1) % 3, (i + 2) % 3);
        let (c0, c1) = ((j + 1) % 3, (j + 2) % 3);
        &m[r0][c0] * &m[r1][c1] - &m[r0][c1] * &m[r1][c0]
    };
    let det = &m[0][0] * cof(0, 0) + &m[0][1] * cof(0, 1) + &m[0][2] * cof(0, 2);
    if det == Rational::ZERO {
        return None;
    }
    // inverse = adjugate / det, adjugate[i][j] = cofactor[j][i]
    Some([0, 1, 2].map(|i| [0, 1, 2].map(|j| cof(j, i) / &det)))
}

/// A motion in integer form: `x ↦ (N x + n w) / d` for homogeneous `(x, w)`.
struct IntegerMotion {
    n: [[Int; 3]; 3],
    t: [Int; 3],
    d: Int,
}

impl IntegerMotion {
    fn new(m: &Motion) -> IntegerMotion {
        let mut d = Int::ONE;
        for r in m.matrix.iter().flatten().chain(m.translation.iter()) {
            let q = Int::from(r.denominator().clone());
            let g = Int::from(gcd_all([&d, &q]));
            d = &d / &g * &q;
        }
        let scale = |r: &Rational| r.numerator() * (&d / Int::from(r.denominator().clone()));
        IntegerMotion {
            n: [0, 1, 2].map(|i| [0, 1, 2].map(|j| scale(&m.matrix[i][j]))),
            t: [0, 1, 2].map(|i| scale(&m.translation[i])),
            d: d.clone(),
        }
    }

    /// Whether the motion maps `p` exactly onto `q`.
    fn maps(&self, p: &Point, q: &Point) -> bool {
        let [x, y, z, w] = p.homogeneous();
        let qh = q.homogeneous();
        let dw = &self.d * w;
        (0..3).all(|i| {
            let image = &self.n[i][0] * x + &self.n[i][1] * y + &self.n[i][2] * z + &self.t[i] * w;
            image * &qh[3] == &qh[i] * &dw
        })
    }
}

/// The state of one candidate extension: partial maps of vertices and faces.
struct Search<'s> {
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
    fn new(a: &'s Solid, b: &'s Solid, ia: &'s Invariants, ib: &'s Invariants) -> Search<'s> {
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
    fn reset(&mut self) {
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
    fn walk(&mut self, mirror: bool, a0: usize, i0: usize, b0: usize, j0: usize) -> bool {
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
    fn try_candidate(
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
        let im = IntegerMotion::new(&motion);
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
    fn match_all_components(&mut self, mirror: bool) -> bool {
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

#[cfg(test)]
mod tests {
    use super::*;
    use steinitz_exact::number::parse_rational;
    use steinitz_solid::motion::ApplyToSolid;
    use steinitz_solid::primitives::cuboid;

    fn q(s: &str) -> Rational {
        parse_rational(s).unwrap()
    }

    fn unit_box(hi: [&str; 3]) -> Solid {
        cuboid([q("0"), q("0"), q("0")], hi.map(q)).unwrap()
    }

    #[test]
    fn rotations_step_backwards_when_mirrored() {
        assert_eq!(image_position(2, 1, 5, false), 3);
        assert_eq!(image_position(2, 1, 5, true), 1);
        assert_eq!(image_position(0, 4, 5, true), 1);
        assert_eq!(image_position(4, 3, 5, false), 2);
    }

    #[test]
    fn inverse_of_rational_matrices() {
        let m = [["2", "1", "0"], ["0", "1", "3"], ["1", "0", "1"]].map(|r| r.map(q));
        let inv = inverse(&m).unwrap();
        let product: [[Rational; 3]; 3] = [0, 1, 2].map(|i| {
            [0, 1, 2].map(|j| &m[i][0] * &inv[0][j] + &m[i][1] * &inv[1][j] + &m[i][2] * &inv[2][j])
        });
        assert_eq!(product, Motion::identity().matrix);
        let singular = [["1", "2", "3"], ["2", "4", "6"], ["0", "1", "1"]].map(|r| r.map(q));
        assert!(inverse(&singular).is_none());
    }

    #[test]
    fn box_edges_are_convex_with_right_angles() {
        let b = unit_box(["1", "2", "3"]);
        let mut lengths = Vec::new();
        for e in b.edges() {
            let (len2, cos2, turn) = edge_key(&b, e.vertices, e.faces);
            assert_eq!(cos2, Rational::ZERO);
            assert_eq!(turn, Sign::Positive);
            lengths.push(len2);
        }
        lengths.sort();
        let want: Vec<Rational> = ["1", "1", "1", "1", "4", "4", "4", "4", "9", "9", "9", "9"]
            .map(q)
            .into();
        assert_eq!(lengths, want);
    }

    #[test]
    fn reflex_edges_are_told_from_convex_ones() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/../../../shared/data/openscad/lshape.off"
        );
        let raw = steinitz_io::read_mesh(std::path::Path::new(path)).unwrap();
        let (soup, _) = steinitz_solid::Soup::from_mesh(&raw, None).unwrap();
        let l = steinitz_solid::build_solid(&soup, &Default::default())
            .unwrap()
            .0;
        let turns: Vec<Sign> = l
            .edges()
            .iter()
            .map(|e| edge_key(&l, e.vertices, e.faces).2)
            .collect();
        assert_eq!(turns.iter().filter(|&&t| t == Sign::Negative).count(), 1);
        assert!(turns.iter().all(|&t| t != Sign::Zero));
    }

    #[test]
    fn affine_frames_skip_degenerate_choices() {
        let pts = [
            (0, 0, 0),
            (1, 0, 0),
            (2, 0, 0),
            (0, 1, 0),
            (1, 1, 0),
            (0, 0, 5),
        ]
        .map(|(x, y, z)| Point::from_ints(x, y, z));
        assert_eq!(affine_frame(&pts, &[0, 1, 2, 3, 4, 5]), Some([0, 1, 3, 5]));
        assert_eq!(affine_frame(&pts, &[0, 1, 2, 3, 4]), None);
    }

    /// A tetrahedron with six different edge lengths: no symmetry.
    fn scalene_tetrahedron() -> Solid {
        let pts = [(0, 0, 0), (1, 0, 0), (0, 2, 0), (0, 0, 3)]
            .map(|(x, y, z)| Point::from_ints(x, y, z))
            .to_vec();
        let faces = vec![vec![0, 2, 1], vec![0, 1, 3], vec![0, 3, 2], vec![1, 2, 3]];
        let soup = steinitz_solid::Soup::new(pts, faces);
        steinitz_solid::build_solid(&soup, &Default::default())
            .unwrap()
            .0
    }

    #[test]
    fn quarter_and_half_turns_are_reported_with_axis_and_angle() {
        let a = scalene_tetrahedron();
        assert_eq!(symmetry_count(&a, true), 1);
        let m = Motion::from_quaternion([q("1"), q("0"), q("0"), q("1")]).unwrap();
        let c = congruence(&a, &m.apply_to_solid(&a).unwrap(), false).unwrap();
        assert_eq!(c.exact.as_ref(), Some(&m));
        let (axis, angle) = c.axis_angle();
        assert!((angle - 90.0).abs() < 1e-9, "{angle}");
        assert!((axis[2] - 1.0).abs() < 1e-9, "{axis:?}");
        let h = Motion::from_quaternion([q("0"), q("1"), q("0"), q("0")]).unwrap();
        let c = congruence(&a, &h.apply_to_solid(&a).unwrap(), false).unwrap();
        let (axis, angle) = c.axis_angle();
        assert!((angle - 180.0).abs() < 1e-9, "{angle}");
        assert!((axis[0].abs() - 1.0).abs() < 1e-9, "{axis:?}");
        // mirrored in the plane z = 0: −R is the half turn about z
        let mut flip = Motion::identity();
        flip.matrix[2][2] = q("-1");
        let c = congruence(&a, &flip.apply_to_solid(&a).unwrap(), true).unwrap();
        assert!(!c.proper);
        let (axis, angle) = c.axis_angle();
        assert!((angle - 180.0).abs() < 1e-9, "{angle}");
        assert!((axis[2].abs() - 1.0).abs() < 1e-9, "{axis:?}");
        assert!(congruence(&a, &flip.apply_to_solid(&a).unwrap(), false).is_none());
        let text = c.describe();
        assert!(text.starts_with("rotation then point reflection"), "{text}");
        assert!(text.contains("180.000000°"), "{text}");
        assert!(text.contains("[1 0 0] + 0"), "{text}");
        assert!(text.contains("[0 0 -1] + 0"), "{text}");
    }

    #[test]
    fn different_sizes_are_rejected_before_any_work() {
        let a = unit_box(["1", "1", "1"]);
        let b = unit_box(["1", "1", "2"]);
        assert!(congruence(&a, &b, true).is_none());
        assert!(combinatorially_equivalent(&a, &b, false));
        assert_eq!(symmetry_count(&b, true), 16);
    }
}
