//! The conditions on the faces' cells as clauses, and the enumeration of their models with a SAT solver.

use super::{PieceSide, Problem};
use crate::fcg::Fcg;
use crate::frame::DualError;
use splr::{Certificate, Config, SatSolverIF, SolveIF, Solver, SolverError};
use std::collections::HashMap;

/// The clauses over one variable per face cell (plus definitions of auxiliary variables).
pub(crate) struct Encoding {
    clauses: Vec<Vec<i32>>,
    /// Variable of cell 0 of each face; cell `c` of face `f` is `first_cell[f] + c`.
    first_cell: Vec<i32>,
    cells: Vec<usize>,
    next_var: i32,
}

impl Encoding {
    /// The clauses of `problem` for the SDR's face graph `fcg`.
    pub fn new(problem: &Problem, fcg: &Fcg) -> Result<Encoding, DualError> {
        let cells: Vec<usize> = problem.arrangements.iter().map(|a| a.cells).collect();
        let mut first_cell = Vec::with_capacity(cells.len());
        let mut next_var = 1i32;
        for &c in &cells {
            first_cell.push(next_var);
            next_var = i32::try_from(c)
                .ok()
                .and_then(|c| next_var.checked_add(c))
                .ok_or_else(|| DualError::Inconsistent("too many cells for the solver".into()))?;
        }
        let mut e = Encoding {
            clauses: Vec::new(),
            first_cell,
            cells,
            next_var,
        };
        for f in 0..e.cells.len() {
            let all: Vec<i32> = (0..e.cells[f]).map(|c| e.cell(f, c)).collect();
            e.clauses.push(all);
        }
        let mut shared: HashMap<[usize; 2], Vec<i32>> = HashMap::new();
        for piece in &problem.pieces {
            e.piece(problem, &piece.sides, &mut shared);
        }
        for a in &fcg.arcs {
            match shared.remove(&a.faces) {
                Some(lits) => e.clauses.push(lits),
                None => {
                    return Err(DualError::Inconsistent(format!(
                    "no solid has this SDR: the arc of faces {} and {}: the line where their planes meet bounds no region of both",
                    a.faces[0], a.faces[1]
                )))
                }
            }
        }
        Ok(e)
    }

    fn cell(&self, f: usize, c: usize) -> i32 {
        self.first_cell[f] + i32::try_from(c).expect("cell counts were checked to fit")
    }

    fn fresh(&mut self) -> i32 {
        let v = self.next_var;
        self.next_var += 1;
        v
    }

    /// A literal equal to `a ∧ ¬b` (`None`: constantly false).
    fn and_not(&mut self, a: Option<i32>, b: Option<i32>) -> Option<i32> {
        match (a, b) {
            (None, _) => None,
            (Some(a), None) => Some(a),
            (Some(a), Some(b)) => {
                let v = self.fresh();
                self.clauses
                    .extend([vec![-v, a], vec![-v, -b], vec![v, -a, b]]);
                Some(v)
            }
        }
    }

    /// A literal equal to `a ∧ b`.
    fn and(&mut self, a: i32, b: i32) -> i32 {
        let v = self.fresh();
        self.clauses
            .extend([vec![-v, a], vec![-v, b], vec![v, -a, -b]]);
        v
    }

    /// The conditions on one piece: every face ending on it is matched by exactly one adjacent face ending on it the
    /// other way round, and nothing else ends there. Records, per arc, a literal true when its faces share the piece.
    fn piece(
        &mut self,
        problem: &Problem,
        sides: &[PieceSide],
        shared: &mut HashMap<[usize; 2], Vec<i32>>,
    ) {
        // (side index, runs forward, literal) for each way a face can end here
        let mut ends: Vec<(usize, bool, i32)> = Vec::new();
        for (i, s) in sides.iter().enumerate() {
            let [l, r] = s.cells.map(|c| c.map(|c| self.cell(s.face, c)));
            if let Some(v) = self.and_not(l, r) {
                ends.push((i, true, v));
            }
            if let Some(v) = self.and_not(r, l) {
                ends.push((i, false, v));
            }
        }
        let compatible = |x: &(usize, bool, i32), y: &(usize, bool, i32)| {
            x.1 != y.1 && problem.partners(&sides[x.0]).contains(&sides[y.0].face)
        };
        for (i, x) in ends.iter().enumerate() {
            let mut clause = vec![-x.2];
            clause.extend(ends.iter().filter(|y| compatible(x, y)).map(|y| y.2));
            self.clauses.push(clause);
            for y in &ends[i + 1..] {
                if !compatible(x, y) {
                    self.clauses.push(vec![-x.2, -y.2]);
                }
            }
        }
        let alone = ends.len() == 2;
        for (i, x) in ends.iter().enumerate() {
            for y in &ends[i + 1..] {
                if compatible(x, y) {
                    let (f, g) = (sides[x.0].face, sides[y.0].face);
                    // with two ways to end only, one implies the other
                    let lit = if alone { x.2 } else { self.and(x.2, y.2) };
                    shared.entry([f.min(g), f.max(g)]).or_default().push(lit);
                }
            }
        }
    }

    /// Calls `visit` with each model's cells (per face, per cell: in the face?) until it returns false or no model is
    /// left. Returns true when every model was visited (the solver proved there is no other).
    pub fn for_each_model(
        &self,
        mut visit: impl FnMut(&[Vec<bool>]) -> bool,
    ) -> Result<bool, DualError> {
        let gave_up =
            |e: SolverError| DualError::Inconsistent(format!("the SAT solver stopped: {e:?}"));
        let mut solver = match Solver::try_from((Config::default(), self.clauses.as_slice())) {
            Ok(s) => s,
            Err(Ok(Certificate::UNSAT)) | Err(Err(SolverError::EmptyClause)) => return Ok(true),
            Err(Ok(Certificate::SAT(_))) => unreachable!("building a solver does not solve it"),
            Err(Err(e)) => return Err(gave_up(e)),
        };
        loop {
            let model = match solver.solve() {
                Ok(Certificate::SAT(m)) => m,
                Ok(Certificate::UNSAT) => return Ok(true),
                Err(e) => return Err(gave_up(e)),
            };
            let value = |v: i32| {
                model
                    .get(usize::try_from(v - 1).unwrap_or(usize::MAX))
                    .is_some_and(|&x| x > 0)
            };
            let cells_in: Vec<Vec<bool>> = (0..self.cells.len())
                .map(|f| (0..self.cells[f]).map(|c| value(self.cell(f, c))).collect())
                .collect();
            if !visit(&cells_in) {
                return Ok(false);
            }
            // the auxiliary variables follow from the cells: block this choice of cells only
            let block: Vec<i32> = (0..self.cells.len())
                .flat_map(|f| (0..self.cells[f]).map(move |c| (f, c)))
                .map(|(f, c)| {
                    let v = self.cell(f, c);
                    if cells_in[f][c] {
                        -v
                    } else {
                        v
                    }
                })
                .collect();
            match solver.add_clause(block) {
                Ok(_) => solver.reset(),
                Err(
                    SolverError::EmptyClause
                    | SolverError::RootLevelConflict(_)
                    | SolverError::Inconsistent,
                ) => return Ok(true),
                Err(e) => return Err(gave_up(e)),
            }
        }
    }
}
