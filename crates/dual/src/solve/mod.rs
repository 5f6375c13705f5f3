//! Rebuilding a solid from its SDR alone, for any genus, by an exact search that proves how many solids there are.
//!
//! Each face is a union of bounded cells of the arrangement that its neighbours' lines cut in its plane
//! (`arrangement`). One boolean per cell says whether the cell belongs to the face. Along every line, split at the
//! crossings seen by every face containing it, each piece is an edge of at most one pair of faces: where a face's
//! region ends on a piece, exactly one adjacent face ends there too, running the other way (outward normals
//! consistent). Every face is non-empty and every pair of adjacent faces shares a piece. These conditions hold for
//! every solid with the SDR, so they lose no solution; a SAT solver lists their models one by one, each model is
//! built into a solid, and the kernel keeps the ones that are valid, embedded and have exactly the SDR (edge counts
//! included). When the solver proves that no further model exists, the number kept is the number of solids.

mod arrangement;
mod encode;

use crate::fcg::{Fcg, Sdr};
use crate::frame::DualError;
use arrangement::{Arrangement, ArrangementError};
use encode::Encoding;
use std::collections::HashMap;
use steinitz_base::parallel::map_in_order;
use steinitz_exact::{polygon_orientation, Point, Sign};
use steinitz_solid::{Face, Solid};

/// How far [`Sdr::solve`] searches.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SolveLimits {
    /// Stop after this many solids.
    pub max_solutions: usize,
    /// Stop after this many candidate models, valid or not.
    pub max_models: usize,
}

/// [`SolveLimits::max_solutions`] by default.
pub const DEFAULT_MAX_SOLUTIONS: usize = 64;
/// [`SolveLimits::max_models`] by default.
pub const DEFAULT_MAX_MODELS: usize = 4096;

impl Default for SolveLimits {
    fn default() -> Self {
        SolveLimits {
            max_solutions: DEFAULT_MAX_SOLUTIONS,
            max_models: DEFAULT_MAX_MODELS,
        }
    }
}

/// The solids with a given SDR.
#[derive(Debug)]
pub struct Solutions {
    /// The solids found, in canonical order: by their vertex lists sorted lexicographically on exact `(x, y, z)`,
    /// compared lexicographically.
    pub solids: Vec<Solid>,
    /// True when the search stopped at a limit: there may be more solids than `solids` holds. When false, `solids`
    /// is every solid with the SDR.
    pub capped: bool,
    /// Candidate models that were not a valid solid with exactly this SDR.
    pub rejected: usize,
    /// Why the first rejected candidate was rejected.
    pub first_rejection: Option<String>,
    /// Where the time went.
    pub seconds: SolveSeconds,
}

/// The wall-clock seconds of the phases of [`Sdr::solve`].
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SolveSeconds {
    /// Building every face's line arrangement and cutting the lines into pieces.
    pub arrangements: f64,
    /// Writing the clauses.
    pub clauses: f64,
    /// The SAT solver finding models and proving there are no more.
    pub search: f64,
    /// Building each model into a solid and checking it.
    pub checks: f64,
}

impl Sdr {
    /// Every solid with this SDR, up to `limits`, found by the exact search described in the module documentation.
    ///
    /// # Errors
    /// A face whose neighbours' lines enclose no region, an arc whose line is shared by no region of both faces,
    /// or adjacent faces with parallel planes — each named — and inconsistent files in general.
    pub fn solve(&self, limits: SolveLimits) -> Result<Solutions, DualError> {
        let clock = std::time::Instant::now();
        let problem = Problem::new(&self.fcg)?;
        let arrangements = clock.elapsed().as_secs_f64();
        let encoding = Encoding::new(&problem, &self.fcg)?;
        let clauses = clock.elapsed().as_secs_f64() - arrangements;
        let mut checks = 0.0;
        let mut solids: Vec<Solid> = Vec::new();
        let mut rejected = 0;
        let mut first_rejection = None;
        let mut models = 0;
        let exhausted = encoding.for_each_model(|cells_in| {
            models += 1;
            let started = std::time::Instant::now();
            match problem.solid_of(cells_in, self) {
                Ok(s) => solids.push(s),
                Err(reason) => {
                    rejected += 1;
                    first_rejection.get_or_insert(reason);
                }
            }
            checks += started.elapsed().as_secs_f64();
            solids.len() < limits.max_solutions && models < limits.max_models
        })?;
        solids.sort_by_cached_key(|s| {
            let mut v = s.vertices().to_vec();
            v.sort_by(Point::cmp_lex);
            LexPoints(v)
        });
        let total = clock.elapsed().as_secs_f64();
        Ok(Solutions {
            solids,
            capped: !exhausted,
            rejected,
            first_rejection,
            seconds: SolveSeconds {
                arrangements,
                clauses,
                search: total - arrangements - clauses - checks,
                checks,
            },
        })
    }
}

/// Points compared one after the other with [`Point::cmp_lex`].
#[derive(PartialEq, Eq)]
struct LexPoints(Vec<Point>);

impl PartialOrd for LexPoints {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for LexPoints {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        for (a, b) in self.0.iter().zip(&other.0) {
            let o = a.cmp_lex(b);
            if o.is_ne() {
                return o;
            }
        }
        self.0.len().cmp(&other.0.len())
    }
}

/// A piece of a line between two consecutive crossings that any face containing the line sees.
#[derive(Clone, Debug)]
pub(crate) struct Piece {
    /// The global ids of its end points, in the line's direction.
    pub ends: [usize; 2],
    /// The line.
    pub line: usize,
    /// Each face containing the line with a bounded cell beside the piece: the face, its cells on the left and the
    /// right (seen from outside that face, looking along the line's direction), and the faces it may share the piece
    /// with (its neighbours cutting it in this line).
    pub sides: Vec<PieceSide>,
}

/// One face beside a [`Piece`].
#[derive(Clone, Debug)]
pub(crate) struct PieceSide {
    /// The face.
    pub face: usize,
    /// Its cells left and right of the piece (`None`: outside every bounded cell).
    pub cells: [Option<usize>; 2],
    /// Index of the face's local line in its arrangement (its partners are the faces it may pair with).
    pub local_line: usize,
}

/// The faces' arrangements and the pieces of every line.
pub(crate) struct Problem {
    /// One arrangement per face.
    pub arrangements: Vec<Arrangement>,
    /// Every crossing, interned.
    pub points: Vec<Point>,
    /// Every piece of every line.
    pub pieces: Vec<Piece>,
}

impl Problem {
    fn new(fcg: &Fcg) -> Result<Problem, DualError> {
        let nf = fcg.nodes.len();
        let neighbours = fcg.neighbours();
        let arrangements = map_in_order(nf, |f| {
            let n: Vec<(usize, &steinitz_exact::Plane)> = neighbours[f]
                .iter()
                .map(|&g| (g, &fcg.nodes[g].plane))
                .collect();
            Arrangement::build(&fcg.nodes[f].plane, &n).map_err(|e| match e {
                ArrangementError::ParallelNeighbour(g) => DualError::Inconsistent(format!(
                    "no solid has this SDR: faces {} and {} are adjacent but their planes are parallel",
                    f.min(g),
                    f.max(g)
                )),
            })
        })?;
        if let Some(f) = (0..nf).find(|&f| arrangements[f].cells == 0) {
            return Err(DualError::Inconsistent(format!(
                "no solid has this SDR: face {f}: the lines where its neighbours' planes cut its plane enclose no region"
            )));
        }
        let mut problem = Problem {
            arrangements,
            points: Vec::new(),
            pieces: Vec::new(),
        };
        problem.cut_lines();
        Ok(problem)
    }

    /// Groups the faces' lines by line of space and splits each at every crossing any of its faces sees.
    fn cut_lines(&mut self) {
        let Problem {
            arrangements,
            points,
            pieces,
        } = self;
        // the faces' lines grouped by line of space, in the order of first appearance
        let mut group_of: HashMap<&arrangement::LineKey, usize> = HashMap::new();
        let mut groups: Vec<Vec<(usize, usize)>> = Vec::new();
        for (f, a) in arrangements.iter().enumerate() {
            for (l, line) in a.lines.iter().enumerate() {
                let next = groups.len();
                let g = *group_of.entry(&line.key).or_insert(next);
                if g == next {
                    groups.push(Vec::new());
                }
                groups[g].push((f, l));
            }
        }
        drop(group_of);
        // the global id of each face's crossings, interned once per face and crossing
        let mut global: Vec<Vec<usize>> = arrangements
            .iter()
            .map(|a| vec![usize::MAX; a.points.len()])
            .collect();
        let mut interned: HashMap<&Point, usize> = HashMap::new();
        for (gid, members) in groups.iter().enumerate() {
            let mut cuts: Vec<(&arrangement::Param, usize)> = Vec::new();
            for &(f, l) in members {
                let a = &arrangements[f];
                for (t, &p) in a.lines[l].params.iter().zip(&a.lines[l].points) {
                    if global[f][p] == usize::MAX {
                        global[f][p] = *interned.entry(&a.points[p]).or_insert_with(|| {
                            points.push(a.points[p].clone());
                            points.len() - 1
                        });
                    }
                    cuts.push((t, global[f][p]));
                }
            }
            cuts.sort_by(|a, b| a.0.cmp(b.0));
            cuts.dedup_by(|a, b| a.1 == b.1 || a.0 == b.0);
            let mut cursor = vec![0usize; members.len()];
            for w in cuts.windows(2) {
                let (t0, t1) = (w[0].0, w[1].0);
                let mut sides = Vec::new();
                for (m, &(f, l)) in members.iter().enumerate() {
                    let line = &arrangements[f].lines[l];
                    let k = &mut cursor[m];
                    while *k + 1 < line.params.len() && line.params[*k + 1] <= *t0 {
                        *k += 1;
                    }
                    let inside = *k + 1 < line.params.len()
                        && line.params[*k] <= *t0
                        && line.params[*k + 1] >= *t1;
                    if !inside {
                        continue;
                    }
                    let cells = line.sides[*k];
                    if cells.iter().any(Option::is_some) {
                        sides.push(PieceSide {
                            face: f,
                            cells,
                            local_line: l,
                        });
                    }
                }
                if !sides.is_empty() {
                    pieces.push(Piece {
                        ends: [w[0].1, w[1].1],
                        line: gid,
                        sides,
                    });
                }
            }
        }
    }

    /// The partners a face may share a piece with: its neighbours cutting it in the piece's line.
    pub fn partners(&self, side: &PieceSide) -> &[usize] {
        &self.arrangements[side.face].lines[side.local_line].partners
    }

    /// The solid whose faces are the cells marked in `cells_in` (per face, per cell), or why there is none: not a
    /// valid embedded solid, or not one with exactly the SDR `sdr`.
    fn solid_of(&self, cells_in: &[Vec<bool>], sdr: &Sdr) -> Result<Solid, String> {
        let nf = self.arrangements.len();
        // directed boundary pieces of each face: (from, to, partner, line)
        let mut boundary: Vec<Vec<(usize, usize, usize, usize)>> = vec![Vec::new(); nf];
        for piece in &self.pieces {
            let ends: Vec<(usize, bool)> = piece
                .sides
                .iter()
                .filter_map(|s| {
                    let inside = |c: Option<usize>| c.is_some_and(|c| cells_in[s.face][c]);
                    let (l, r) = (inside(s.cells[0]), inside(s.cells[1]));
                    (l != r).then_some((s.face, l))
                })
                .collect();
            match ends.as_slice() {
                [] => {}
                [(f, forward), (g, _)] => {
                    let [a, b] = piece.ends;
                    let (fa, fb) = if *forward { (a, b) } else { (b, a) };
                    boundary[*f].push((fa, fb, *g, piece.line));
                    boundary[*g].push((fb, fa, *f, piece.line));
                }
                _ => return Err(format!("{} faces end on one piece", ends.len())),
            }
        }
        let mut used: HashMap<usize, usize> = HashMap::new();
        let mut vertices: Vec<Point> = Vec::new();
        let mut faces = Vec::with_capacity(nf);
        for (f, pieces) in boundary.iter().enumerate() {
            let plane = &sdr.fcg.nodes[f].plane;
            let mut loops = face_loops(f, pieces)?;
            let signs: Vec<Sign> = loops
                .iter()
                .map(|l| polygon_orientation(&self.points, l, plane))
                .collect();
            let outer: Vec<usize> = (0..loops.len())
                .filter(|&i| signs[i] == Sign::Positive)
                .collect();
            if outer.len() != 1 || signs.contains(&Sign::Zero) {
                return Err(format!(
                    "face {f} is not one region ({} outer boundaries)",
                    outer.len()
                ));
            }
            loops.swap(0, outer[0]);
            let loops = loops
                .into_iter()
                .map(|l| {
                    l.into_iter()
                        .map(|p| {
                            *used.entry(p).or_insert_with(|| {
                                vertices.push(self.points[p].translated(&sdr.origin));
                                vertices.len() - 1
                            })
                        })
                        .collect()
                })
                .collect();
            faces.push(Face {
                plane: plane.translated(&sdr.origin),
                loops,
            });
        }
        sdr.checked_solid(vertices, faces)
            .map_err(|e| e.to_string())
    }
}

/// The boundary loops of face `f` from its directed pieces `(from, to, partner, line)`, each loop as the points
/// where the partner face changes (its vertices).
fn face_loops(
    f: usize,
    pieces: &[(usize, usize, usize, usize)],
) -> Result<Vec<Vec<usize>>, String> {
    let mut by_start: HashMap<usize, usize> = HashMap::with_capacity(pieces.len());
    for (i, p) in pieces.iter().enumerate() {
        if by_start.insert(p.0, i).is_some() {
            return Err(format!("face {f} touches itself at a point"));
        }
    }
    let mut seen = vec![false; pieces.len()];
    let mut loops = Vec::new();
    for start in 0..pieces.len() {
        if seen[start] {
            continue;
        }
        let mut run = Vec::new();
        let mut i = start;
        while !seen[i] {
            seen[i] = true;
            run.push(i);
            i = *by_start
                .get(&pieces[i].1)
                .ok_or_else(|| format!("face {f}: a boundary stops"))?;
        }
        if i != start {
            return Err(format!("face {f}: boundary pieces do not close"));
        }
        let lp: Vec<usize> = (0..run.len())
            .filter(|&k| {
                let prev = &pieces[run[(k + run.len() - 1) % run.len()]];
                let cur = &pieces[run[k]];
                (prev.2, prev.3) != (cur.2, cur.3)
            })
            .map(|k| pieces[run[k]].0)
            .collect();
        if lp.len() < 3 {
            return Err(format!(
                "face {f}: a boundary loop with {} corners",
                lp.len()
            ));
        }
        loops.push(lp);
    }
    Ok(loops)
}

#[cfg(test)]
mod tests;
