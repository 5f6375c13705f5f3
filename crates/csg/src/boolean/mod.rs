//! Exact regularized Booleans of solids.
//!
//! One pass for any number of operands (see `docs/booleans.md`):
//!
//! 1. **Candidates**: a bounding-volume hierarchy over the faces of all
//!    operands gives the pairs of faces of different operands whose boxes
//!    overlap. A face with no such partner that reaches its plane is
//!    *untouched* and passes through whole.
//! 2. **Split**: every touched face is cut into triangles
//!    ([`steinitz_solid::triangulate`]) and each triangle into convex
//!    pieces by the planes of the other operands' faces that cross it, and
//!    by the edge lines of coplanar faces of other operands. Every new
//!    vertex is the point of three planes (`split`).
//! 3. **Classify**: each piece's interior point is tested against each
//!    other operand — covered by a coplanar face (the side then follows
//!    from the orientation) or inside/outside by exact ray parity; the
//!    untouched faces connected through untouched faces are one region and
//!    share one test. A piece is kept when the operation's indicator
//!    differs in front of and behind it, facing the outside of the result;
//!    a piece covered by a coplanar face of an earlier operand is left to
//!    that operand, so coincident pieces are emitted once.
//! 4. **Assemble**: the kept pieces are welded, their edges split where
//!    neighbouring pieces have vertices (`assemble`), and the solid
//!    builder merges coplanar pieces into canonical faces.

mod assemble;
mod operand;
mod split;

use operand::{box_union, boxes_meet, Operand};
use split::{cut_piece, Piece};
use std::collections::HashMap;
use steinitz_base::parallel::map_in_order;
use steinitz_base::DisjointSets;
use steinitz_exact::construct::{average, weighted_towards};
use steinitz_exact::{side, Plane, Point, Side};
use steinitz_solid::embedded::bvh::{Aabb, Bvh};
use steinitz_solid::{FaceId, Solid, SolidError};

/// Which regularized Boolean to take.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BooleanOp {
    /// Points in any operand.
    Union,
    /// Points in every operand.
    Intersection,
    /// Points in the first operand and in no other.
    Difference,
}

impl BooleanOp {
    /// Whether a point inside exactly the operands marked in `inside` is in
    /// the result.
    pub fn indicator(self, inside: &[bool]) -> bool {
        match self {
            BooleanOp::Union => inside.iter().any(|&x| x),
            BooleanOp::Intersection => !inside.is_empty() && inside.iter().all(|&x| x),
            BooleanOp::Difference => {
                inside.first() == Some(&true) && !inside[1..].iter().any(|&x| x)
            }
        }
    }

    /// The operation's name as the command line spells it.
    pub fn name(self) -> &'static str {
        match self {
            BooleanOp::Union => "union",
            BooleanOp::Intersection => "intersection",
            BooleanOp::Difference => "difference",
        }
    }
}

/// What a Boolean did besides combining the operands.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct BooleanReport {
    /// Edges of the exact result where four faces met, split so that each
    /// part is a 2-manifold.
    pub split_edges: usize,
    /// Vertices of the exact result where several surface sheets touched,
    /// split the same way.
    pub split_vertices: usize,
    /// Faces of the operands cut into pieces.
    pub cut_faces: usize,
    /// Faces of the operands that passed through whole (no other operand
    /// near them).
    pub whole_faces: usize,
    /// Pieces kept for the result, before coplanar merging.
    pub kept_pieces: usize,
}

/// The result of a Boolean: a solid, or nothing when the result is empty.
#[derive(Clone, Debug)]
pub struct BooleanResult {
    /// The result; `None` when it has no volume.
    pub solid: Option<Solid>,
    /// What was done to keep it a 2-manifold.
    pub report: BooleanReport,
}

/// Why a Boolean failed.
#[derive(Debug, thiserror::Error)]
pub enum BooleanError {
    /// The result's faces did not form a valid solid.
    #[error("the result is not a valid solid")]
    Invalid(#[source] SolidError),
    /// The exact result touches itself at a point that is a vertex of one
    /// face and lies on another (a corner touching the inside of a face),
    /// which splitting edges and vertices cannot make a 2-manifold.
    #[error("the result touches itself at {at}, a vertex on the inside of a face, which no split makes a 2-manifold")]
    TouchesItself {
        /// The point, exactly.
        at: String,
    },
    /// The exact result touches itself along an edge or at a vertex where
    /// the split into 2-manifolds did not give a valid solid.
    #[error("the result touches itself and splitting it there did not give a valid solid")]
    NotSplittable(#[source] SolidError),
    /// An operand's faces could not be triangulated (not a valid solid).
    #[error("operand {operand} cannot be triangulated: {reason}")]
    Operand {
        /// The operand's number (from 0).
        operand: usize,
        /// Why.
        reason: String,
    },
}

/// The regularized Boolean `op` of `operands`, exactly.
///
/// No operands give the empty set; the difference is the first operand
/// minus all the others. All operands are combined in one pass.
///
/// # Errors
/// [`BooleanError`] when the result cannot be built as a valid solid.
pub fn boolean(op: BooleanOp, operands: &[&Solid]) -> Result<BooleanResult, BooleanError> {
    let ops: Vec<Operand<'_>> = operands
        .iter()
        .enumerate()
        .map(|(i, s)| {
            Operand::new(s).map_err(|reason| BooleanError::Operand { operand: i, reason })
        })
        .collect::<Result<_, _>>()?;
    let mut report = BooleanReport::default();
    if ops.is_empty() {
        return Ok(BooleanResult {
            solid: None,
            report,
        });
    }
    let partners = partners(&ops);
    let mut polys: Vec<Vec<Point>> = Vec::new();
    let mut touched: Vec<Touched> = Vec::new();
    for (i, o) in ops.iter().enumerate() {
        let mut whole = vec![false; o.solid.faces().len()];
        for f in 0..o.solid.faces().len() {
            let (cuts, coplanar) = cutting_planes(&ops, i, f, &partners[i][f]);
            if cuts.is_empty() && coplanar.is_empty() {
                whole[f] = true;
            } else {
                touched.push((i, f, cuts, coplanar));
            }
        }
        report.whole_faces += whole.iter().filter(|&&w| w).count();
        whole_faces(op, &ops, i, &whole, &mut polys)?;
    }
    report.cut_faces = touched.len();
    let first_cut = polys.len();
    let pieces = map_in_order(touched.len(), |t| {
        let (i, f, cuts, coplanar) = &touched[t];
        cut_face(op, &ops, *i, *f, cuts, coplanar)
    })?;
    polys.extend(pieces.into_iter().flatten());
    report.kept_pieces = polys.len();
    if std::env::var_os("DBG_BOOL").is_some() {
        for p in &polys {
            eprintln!(
                "{}",
                p.iter()
                    .map(ToString::to_string)
                    .collect::<Vec<_>>()
                    .join(" ")
            );
        }
    }
    let mut welded = assemble::weld(polys, first_cut);
    assemble::split_t_junctions(&mut welded);
    let (solid, [split_edges, split_vertices]) = assemble::build(welded)?;
    report.split_edges = split_edges;
    report.split_vertices = split_vertices;
    Ok(BooleanResult { solid, report })
}

/// A face cut by others: its operand, its number, the planes that cut it
/// and the coplanar faces of other operands.
type Touched = (usize, FaceId, Vec<Cut>, Vec<(usize, FaceId)>);

/// A cutting plane and a box holding every face it comes from: pieces
/// outside the box are not cut by it (those faces do not meet them).
type Cut = (Plane, Aabb);

/// For every face of every operand, the faces of other operands whose
/// boxes meet its box, sorted.
fn partners(ops: &[Operand<'_>]) -> Vec<Vec<Vec<(usize, FaceId)>>> {
    let mut ids: Vec<(usize, FaceId)> = Vec::new();
    let mut boxes = Vec::new();
    for (i, o) in ops.iter().enumerate() {
        for (f, b) in o.face_boxes.iter().enumerate() {
            ids.push((i, f));
            boxes.push(*b);
        }
    }
    let mut out: Vec<Vec<Vec<(usize, FaceId)>>> = ops
        .iter()
        .map(|o| vec![Vec::new(); o.solid.faces().len()])
        .collect();
    if ops.len() < 2 {
        return out;
    }
    let bvh = Bvh::new(&boxes);
    let items = bvh.items();
    let pairs: Vec<(u32, u32)> = bvh.all_pairs(&|a: u32, b: u32| {
        let (x, y) = (items[a as usize], items[b as usize]);
        let (p, q) = (ids[x as usize], ids[y as usize]);
        (p.0 != q.0).then_some((x.min(y), x.max(y)))
    });
    for (x, y) in pairs {
        let (p, q) = (ids[x as usize], ids[y as usize]);
        out[p.0][p.1].push(q);
        out[q.0][q.1].push(p);
    }
    for per_op in &mut out {
        for l in per_op {
            l.sort_unstable();
            l.dedup();
        }
    }
    out
}

/// The planes that cut face `f` of operand `i` — planes of other operands'
/// faces crossing it, and the planes across the edges of coplanar faces —
/// and the coplanar faces themselves.
fn cutting_planes(
    ops: &[Operand<'_>],
    i: usize,
    f: FaceId,
    partners: &[(usize, FaceId)],
) -> (Vec<Cut>, Vec<(usize, FaceId)>) {
    let solid = ops[i].solid;
    let face = &solid.faces()[f];
    let pts = solid.vertices();
    let mut seen: HashMap<Plane, usize> = HashMap::new();
    let mut cuts: Vec<Cut> = Vec::new();
    let mut coplanar = Vec::new();
    let mut add = |p: &Plane, b: &Aabb, cuts: &mut Vec<Cut>| {
        let known = seen.get(p).or_else(|| seen.get(&p.flipped())).copied();
        if let Some(c) = known {
            cuts[c].1 = box_union(&cuts[c].1, b);
        } else {
            seen.insert(p.clone(), cuts.len());
            cuts.push((p.clone(), *b));
        }
    };
    for &(k, g) in partners {
        let other = ops[k].solid;
        let gf = &other.faces()[g];
        if gf.plane.same_unoriented(&face.plane) {
            coplanar.push((k, g));
            let gb = ops[k].face_boxes[g];
            for (a, b) in gf.directed_edges() {
                add(ops[k].plane_across_edge(a, b), &gb, &mut cuts);
            }
            continue;
        }
        if gf.plane.is_parallel(&face.plane) {
            continue;
        }
        let strictly_one_side = |plane: &Plane, ps: &mut dyn Iterator<Item = &Point>| {
            let mut seen_side = None;
            for p in ps {
                let s = side(plane, p);
                if s == Side::On {
                    return false;
                }
                match seen_side {
                    None => seen_side = Some(s),
                    Some(t) if t != s => return false,
                    _ => {}
                }
            }
            true
        };
        let ovs = other.vertices();
        if strictly_one_side(&gf.plane, &mut face.loops[0].iter().map(|&v| &pts[v]))
            || strictly_one_side(&face.plane, &mut gf.loops[0].iter().map(|&v| &ovs[v]))
        {
            continue;
        }
        add(&gf.plane, &ops[k].face_boxes[g], &mut cuts);
    }
    (cuts, coplanar)
}

/// Emits the untouched faces of operand `i` that the result keeps; the
/// untouched faces connected through untouched faces share one test.
fn whole_faces(
    op: BooleanOp,
    ops: &[Operand<'_>],
    i: usize,
    whole: &[bool],
    polys: &mut Vec<Vec<Point>>,
) -> Result<(), BooleanError> {
    let o = &ops[i];
    let solid = o.solid;
    let pts = solid.vertices();
    let nf = solid.faces().len();
    let mut sets: DisjointSets<u32> = DisjointSets::new(nf);
    for e in solid.edges() {
        let [a, b] = e.faces;
        if whole[a] && whole[b] {
            sets.union(a as u32, b as u32);
        }
    }
    let mut keep_of: HashMap<u32, Option<bool>> = HashMap::new();
    for (f, _) in whole.iter().enumerate().filter(|(_, &w)| w) {
        let root = sets.find(f as u32);
        let keep = if let Some(&k) = keep_of.get(&root) {
            k
        } else {
            let k = whole_face_keep(op, ops, i, f)?;
            keep_of.insert(root, k);
            k
        };
        // Some(false): kept as it is; Some(true): kept reversed
        let Some(reverse) = keep else { continue };
        let face = &solid.faces()[f];
        let mut emit = |mut poly: Vec<Point>| {
            if reverse {
                poly.reverse();
            }
            polys.push(poly);
        };
        if face.loops.len() == 1 {
            emit(face.loops[0].iter().map(|&v| pts[v].clone()).collect());
        } else {
            for t in &o.tris[o.tri_start[f]..o.tri_start[f + 1]] {
                emit(t.iter().map(|&v| pts[v].clone()).collect());
            }
        }
    }
    Ok(())
}

/// Whether the untouched face `f` of operand `i` is kept: `None` when not,
/// `Some(reversed)` when kept.
fn whole_face_keep(
    op: BooleanOp,
    ops: &[Operand<'_>],
    i: usize,
    f: FaceId,
) -> Result<Option<bool>, BooleanError> {
    let o = &ops[i];
    let pts = o.solid.vertices();
    let tris = &o.tris[o.tri_start[f]..o.tri_start[f + 1]];
    for t in tris {
        let p = average(&t.map(|v| &pts[v])).expect("three points");
        let mut inside = vec![false; ops.len()];
        let mut ok = true;
        for (k, other) in ops.iter().enumerate() {
            if k == i {
                continue;
            }
            if let Some(x) = other.contains(&p) {
                inside[k] = x;
            } else {
                ok = false;
                break;
            }
        }
        if !ok {
            continue;
        }
        inside[i] = true;
        let back = op.indicator(&inside);
        inside[i] = false;
        let front = op.indicator(&inside);
        return Ok(decide(front, back));
    }
    Err(BooleanError::Operand {
        operand: i,
        reason: format!("no interior point of face {f} is off the other operands"),
    })
}

/// `None` when the indicator is the same on both sides; else whether the
/// piece must be reversed (the result is in front of it).
fn decide(front: bool, back: bool) -> Option<bool> {
    (front != back).then_some(front)
}

/// The kept pieces of the touched face `f` of operand `i`, oriented.
fn cut_face(
    op: BooleanOp,
    ops: &[Operand<'_>],
    i: usize,
    f: FaceId,
    cuts: &[Cut],
    coplanar: &[(usize, FaceId)],
) -> Result<Vec<Vec<Point>>, BooleanError> {
    let o = &ops[i];
    let pts = o.solid.vertices();
    let face = &o.solid.faces()[f];
    let mut pieces: Vec<Piece> = o.tris[o.tri_start[f]..o.tri_start[f + 1]]
        .iter()
        .map(|t| {
            Piece::triangle(&face.plane, t.map(|v| &pts[v]), |e| {
                let (a, b) = (t[e], t[(e + 1) % 3]);
                (o.edge_face.get(&(a, b)) == Some(&f)).then(|| o.plane_across_edge(a, b).clone())
            })
        })
        .collect();
    for (c, b) in cuts {
        let mut next = Vec::with_capacity(pieces.len() + 4);
        for p in pieces {
            if boxes_meet(&p.bbox, b) {
                cut_piece(&face.plane, p, c, &mut next);
            } else {
                next.push(p);
            }
        }
        pieces = next;
    }
    // only operands whose boxes meet the face's can hold its pieces
    let fbox = o.face_boxes[f];
    let near: Vec<usize> = (0..ops.len())
        .filter(|&k| k != i && boxes_meet(&ops[k].bbox, &fbox))
        .collect();
    let mut out = Vec::new();
    'piece: for piece in pieces {
        // a convex piece has no three corners on a line, so the centroid
        // of its first three is inside it
        let centre = average(&piece.points.iter().take(3).collect::<Vec<_>>()).expect("corners");
        let probes = std::iter::once(centre.clone()).chain(
            (1..4u64)
                .flat_map(|w| piece.points.iter().map(move |v| (v, w)).collect::<Vec<_>>())
                .map(|(v, w)| weighted_towards(&centre, v, w)),
        );
        'probe: for p in probes {
            let mut front = vec![false; ops.len()];
            let mut back = vec![false; ops.len()];
            back[i] = true;
            let pbox = operand::point_box(&p);
            for &k in &near {
                let other = &ops[k];
                if let Some(&(_, g)) = coplanar
                    .iter()
                    .find(|&&(kk, g)| kk == k && other.face_contains(g, &p))
                {
                    if k < i {
                        // the earlier operand emits the coincident piece
                        continue 'piece;
                    }
                    let same = other.solid.faces()[g].plane == face.plane;
                    front[k] = !same;
                    back[k] = same;
                    continue;
                }
                if !boxes_meet(&pbox, &other.bbox) {
                    continue;
                }
                match other.contains(&p) {
                    Some(x) => {
                        front[k] = x;
                        back[k] = x;
                    }
                    None => continue 'probe,
                }
            }
            if let Some(reverse) = decide(op.indicator(&front), op.indicator(&back)) {
                let mut poly = piece.points;
                if reverse {
                    poly.reverse();
                }
                out.push(poly);
            }
            continue 'piece;
        }
        return Err(BooleanError::Operand {
            operand: i,
            reason: format!("no interior point of a piece of face {f} is off the other operands"),
        });
    }
    Ok(out)
}
