//! Evaluating a CSG tree into one exact solid.

use crate::boolean::{boolean, BooleanError, BooleanOp, BooleanReport};
use crate::tree::{Csg, MeshLeaf};
use steinitz_solid::hull::{convex_hull, HullError};
use steinitz_solid::motion::ApplyToSolid;
use steinitz_solid::{build_solid, BuildOptions, Solid, SolidError, Soup};

/// Why a tree could not be evaluated.
#[derive(Debug, thiserror::Error)]
pub enum CsgError {
    /// A mesh leaf is not a valid solid.
    #[error("{origin}: the polyhedron is not a valid solid")]
    Leaf {
        /// Where the leaf was described.
        origin: String,
        /// Why its faces do not bound a solid.
        #[source]
        source: SolidError,
    },
    /// A motion could not be applied (a singular matrix).
    #[error("a transformation could not be applied")]
    Motion(#[source] SolidError),
    /// A Boolean failed.
    #[error("a {op} failed")]
    Boolean {
        /// The operation, in words.
        op: &'static str,
        /// Why.
        #[source]
        source: BooleanError,
    },
    /// A hull's solid could not be built.
    #[error("a hull failed")]
    Hull(#[source] HullError),
}

/// The solid a tree describes, with what was noticed on the way.
#[derive(Debug)]
pub struct Evaluated {
    /// The result; `None` when it is empty.
    pub solid: Option<Solid>,
    /// Harmless findings, in evaluation order (an empty operand, a hull
    /// without volume, a repaired non-manifold edge).
    pub warnings: Vec<String>,
    /// Counts of the work done.
    pub counts: EvalCounts,
}

/// How much work an evaluation did.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct EvalCounts {
    /// Mesh leaves made exact and built.
    pub leaves: usize,
    /// Boolean operations run (an n-ary one counts once).
    pub booleans: usize,
    /// Convex hulls taken.
    pub hulls: usize,
    /// Edges and vertices the Booleans split to keep results 2-manifolds.
    pub splits: BooleanReport,
}

/// The exact solid `tree` describes. `progress` is called with the number
/// of nodes done and the total after each node.
///
/// # Errors
/// [`CsgError`] naming the leaf or operation that failed.
pub fn evaluate(tree: &Csg, progress: &dyn Fn(usize, usize)) -> Result<Evaluated, CsgError> {
    let tree = flattened(tree);
    let mut e = Evaluator {
        warnings: Vec::new(),
        counts: EvalCounts::default(),
        done: 0,
        total: node_count(&tree),
        progress,
    };
    let solid = e.eval(&tree)?;
    Ok(Evaluated {
        solid,
        warnings: e.warnings,
        counts: e.counts,
    })
}

/// The number of nodes of a tree.
pub fn node_count(tree: &Csg) -> usize {
    1 + match tree {
        Csg::Solid(_) | Csg::Mesh(_) => 0,
        Csg::Union(c) | Csg::Intersection(c) | Csg::Difference(c) | Csg::Hull(c) => {
            c.iter().map(node_count).sum()
        }
        Csg::Transform(_, c) => node_count(c),
    }
}

/// The tree with nested unions (and intersections) merged into one n-ary
/// node and a difference's first operand merged when it is a difference
/// itself, so each runs as one batched Boolean.
fn flattened(tree: &Csg) -> Csg {
    fn gather(op: fn(&Csg) -> Option<&Vec<Csg>>, children: &[Csg], out: &mut Vec<Csg>) {
        for c in children {
            match op(c) {
                Some(inner) => gather(op, inner, out),
                None => out.push(flattened(c)),
            }
        }
    }
    match tree {
        Csg::Union(c) => {
            let mut out = Vec::new();
            gather(
                |n| match n {
                    Csg::Union(c) => Some(c),
                    _ => None,
                },
                c,
                &mut out,
            );
            Csg::Union(out)
        }
        Csg::Intersection(c) => {
            let mut out = Vec::new();
            gather(
                |n| match n {
                    Csg::Intersection(c) => Some(c),
                    _ => None,
                },
                c,
                &mut out,
            );
            Csg::Intersection(out)
        }
        Csg::Difference(c) => {
            let mut parts: Vec<Csg> = c.iter().map(flattened).collect();
            if let Some(Csg::Difference(inner)) = parts.first() {
                if !inner.is_empty() {
                    let mut merged = inner.clone();
                    merged.extend(parts.drain(1..));
                    parts = merged;
                }
            }
            Csg::Difference(parts)
        }
        Csg::Hull(c) => Csg::Hull(c.iter().map(flattened).collect()),
        Csg::Transform(m, c) => Csg::Transform(m.clone(), Box::new(flattened(c))),
        Csg::Solid(_) | Csg::Mesh(_) => tree.clone(),
    }
}

struct Evaluator<'a> {
    warnings: Vec<String>,
    counts: EvalCounts,
    done: usize,
    total: usize,
    progress: &'a dyn Fn(usize, usize),
}

impl Evaluator<'_> {
    fn eval(&mut self, node: &Csg) -> Result<Option<Solid>, CsgError> {
        let result = match node {
            Csg::Solid(s) => Some((**s).clone()),
            Csg::Mesh(leaf) => self.leaf(leaf)?,
            Csg::Transform(m, child) => match self.eval(child)? {
                Some(s) => Some(m.apply_to_solid(&s).map_err(CsgError::Motion)?),
                None => None,
            },
            Csg::Union(children) => {
                let parts = self.all(children)?;
                let parts: Vec<Solid> = parts.into_iter().flatten().collect();
                self.combine(BooleanOp::Union, parts)?
            }
            Csg::Intersection(children) => {
                let parts = self.all(children)?;
                if parts.iter().any(Option::is_none) {
                    None
                } else {
                    self.combine(
                        BooleanOp::Intersection,
                        parts.into_iter().flatten().collect(),
                    )?
                }
            }
            Csg::Difference(children) => {
                let mut parts = self.all(children)?.into_iter();
                match parts.next().flatten() {
                    None => None,
                    Some(first) => {
                        let mut operands = vec![first];
                        operands.extend(parts.flatten());
                        self.combine(BooleanOp::Difference, operands)?
                    }
                }
            }
            Csg::Hull(children) => {
                let parts: Vec<Solid> = self.all(children)?.into_iter().flatten().collect();
                self.hull(&parts)?
            }
        };
        self.done += 1;
        (self.progress)(self.done, self.total);
        Ok(result)
    }

    fn all(&mut self, children: &[Csg]) -> Result<Vec<Option<Solid>>, CsgError> {
        children.iter().map(|c| self.eval(c)).collect()
    }

    fn leaf(&mut self, leaf: &MeshLeaf) -> Result<Option<Solid>, CsgError> {
        if leaf.mesh.faces.is_empty() {
            self.warnings
                .push(format!("{}: the polyhedron has no faces", leaf.origin));
            return Ok(None);
        }
        let (soup, _) = Soup::from_mesh(&leaf.mesh, None).map_err(|source| CsgError::Leaf {
            origin: leaf.origin.clone(),
            source,
        })?;
        let (solid, _) =
            build_solid(&soup, &BuildOptions::default()).map_err(|source| CsgError::Leaf {
                origin: leaf.origin.clone(),
                source,
            })?;
        self.counts.leaves += 1;
        Ok(Some(solid))
    }

    fn combine(&mut self, op: BooleanOp, parts: Vec<Solid>) -> Result<Option<Solid>, CsgError> {
        if parts.len() <= 1 {
            return Ok(parts.into_iter().next());
        }
        let refs: Vec<&Solid> = parts.iter().collect();
        let r = boolean(op, &refs).map_err(|source| CsgError::Boolean {
            op: match op {
                BooleanOp::Union => "union",
                BooleanOp::Intersection => "intersection",
                BooleanOp::Difference => "difference",
            },
            source,
        })?;
        self.counts.booleans += 1;
        self.counts.splits.split_edges += r.report.split_edges;
        self.counts.splits.split_vertices += r.report.split_vertices;
        Ok(r.solid)
    }

    fn hull(&mut self, parts: &[Solid]) -> Result<Option<Solid>, CsgError> {
        let points: Vec<_> = parts
            .iter()
            .flat_map(|s| s.vertices().iter().cloned())
            .collect();
        if points.is_empty() {
            return Ok(None);
        }
        self.counts.hulls += 1;
        match convex_hull(&points) {
            Ok(s) => Ok(Some(s)),
            Err(e @ HullError::Flat { .. }) => {
                self.warnings.push(format!("hull: {e}; it is left out"));
                Ok(None)
            }
            Err(e) => Err(CsgError::Hull(e)),
        }
    }
}
