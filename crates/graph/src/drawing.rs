//! Straight-line pictures of polyhedral graphs: Tutte's barycentric
//! drawing, in floating point, for display only (nothing is decided from
//! these coordinates).
//!
//! Tutte (1963): put the nodes of one face on a convex polygon and every
//! other node at the average of its neighbours. For a 3-connected planar
//! graph this is a plane drawing in which every face is convex.

use crate::embedding::Embedding;
use crate::graph::{Graph, NodeId};
use crate::planarity::{polyhedral_embedding, NotPolyhedral};

/// A straight-line drawing of a graph.
#[derive(Clone, Debug, PartialEq)]
pub struct Drawing {
    /// Position of every node.
    pub positions: Vec<[f64; 2]>,
    /// The nodes of the outer face in order around it, placed on the unit
    /// circle.
    pub outer_face: Vec<NodeId>,
    /// The plane embedding the drawing follows.
    pub embedding: Embedding,
}

/// Tutte's drawing of the polyhedral graph `g`, with a largest face as the
/// outer face (the first such in the embedding's face order). The linear
/// system is solved by conjugate gradients to a relative residual of
/// `1e-12`, so on big graphs nodes deep inside may sit closer together than
/// the picture shows apart. Graphs that are not polyhedral are refused
/// with the reason.
pub fn tutte_drawing(g: &Graph) -> Result<Drawing, NotPolyhedral> {
    let embedding = polyhedral_embedding(g)?;
    let faces = embedding.faces();
    let mut outer = &faces[0];
    for f in &faces {
        if f.len() > outer.len() {
            outer = f;
        }
    }
    let outer_face: Vec<NodeId> = outer.iter().map(|&d| embedding.tail(d)).collect();
    let n = g.node_count();
    let mut positions = vec![[0.0; 2]; n];
    // index of each inner node among the unknowns, or None on the boundary
    let mut unknown: Vec<Option<usize>> = vec![Some(0); n];
    let k = outer_face.len() as f64;
    for (i, &v) in outer_face.iter().enumerate() {
        let angle = std::f64::consts::TAU * i as f64 / k;
        positions[v] = [angle.cos(), angle.sin()];
        unknown[v] = None;
    }
    let mut inner = Vec::new();
    for (v, slot) in unknown.iter_mut().enumerate() {
        if slot.is_some() {
            *slot = Some(inner.len());
            inner.push(v);
        }
    }
    for axis in [0, 1] {
        // deg(v) x_v - sum of inner neighbours = sum of boundary neighbours
        let rhs: Vec<f64> = inner
            .iter()
            .map(|&v| {
                g.neighbours(v)
                    .filter(|&w| unknown[w].is_none())
                    .map(|w| positions[w][axis])
                    .sum()
            })
            .collect();
        let apply = |x: &[f64], out: &mut [f64]| {
            for (i, &v) in inner.iter().enumerate() {
                let mut s = g.degree(v) as f64 * x[i];
                for w in g.neighbours(v) {
                    if let Some(j) = unknown[w] {
                        s -= x[j];
                    }
                }
                out[i] = s;
            }
        };
        let x = conjugate_gradients(&rhs, apply);
        for (i, &v) in inner.iter().enumerate() {
            positions[v][axis] = x[i];
        }
    }
    Ok(Drawing {
        positions,
        outer_face,
        embedding,
    })
}

/// Solves `A x = b` for a symmetric positive definite `A` given by its
/// product, starting from 0, to a relative residual of `1e-12` (or after
/// `4 · len + 100` steps, which exact arithmetic would not need).
fn conjugate_gradients(b: &[f64], apply: impl Fn(&[f64], &mut [f64])) -> Vec<f64> {
    let len = b.len();
    let dot = |u: &[f64], v: &[f64]| u.iter().zip(v).map(|(a, c)| a * c).sum::<f64>();
    let mut x = vec![0.0; len];
    let mut r = b.to_vec();
    let mut p = r.clone();
    let mut ap = vec![0.0; len];
    let mut rr = dot(&r, &r);
    let goal = 1e-24 * rr.max(f64::MIN_POSITIVE);
    for _ in 0..4 * len + 100 {
        if rr <= goal {
            break;
        }
        apply(&p, &mut ap);
        let alpha = rr / dot(&p, &ap);
        for i in 0..len {
            x[i] += alpha * p[i];
            r[i] -= alpha * ap[i];
        }
        let next = dot(&r, &r);
        let beta = next / rr;
        rr = next;
        for i in 0..len {
            p[i] = r[i] + beta * p[i];
        }
    }
    x
}
