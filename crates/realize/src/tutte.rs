//! Second realizer for every polyhedral graph: Tutte's barycentric embedding
//! with a triangular outer face, solved exactly over the rationals, lifted
//! to a convex polyhedron by the Maxwell–Cremona correspondence.
//!
//! * With unit stresses on the interior edges, Tutte's embedding is in
//!   equilibrium at every interior vertex; the three outer edges get the
//!   (negative) stresses that balance the outer vertices. An equilibrium
//!   stress that is positive on all interior edges and negative on the
//!   outer ones lifts to a convex polyhedral cap over the outer triangle
//!   (Maxwell–Cremona; Hopcroft–Kahn 1992, Richter-Gebert, *Realization
//!   spaces of polytopes*, §13), and the cap plus the outer triangle is a
//!   convex polyhedron with the graph's faces.
//! * A graph with no triangular face has a vertex of degree 3 (Euler), so
//!   its dual has a triangular face: realize the dual and take the polar
//!   about the dual's vertex centroid (exact: the polar vertex of a face
//!   plane `n·x = d` is `n / d`).
//!
//! The Laplacian system is solved by exact Gaussian elimination over the
//! rationals (dense, cubic in the number of interior vertices), so this
//! method is meant for small and medium graphs; [`MAX_TUTTE_VERTICES`]
//! bounds it.

use crate::error::{
    ConstructionFailure, InputProblem, ManifoldProblem, NotApplicable, RealizeError,
};
use crate::triangulation::edge_key;
use std::collections::{HashMap, VecDeque};
use steinitz_exact::{plane_through, Point, Rational};

/// Largest number of vertices the exact Tutte solve accepts.
pub const MAX_TUTTE_VERTICES: usize = 1500;

/// Positions realizing the polyhedral map given by its oriented faces (vertex
/// cycles over `0..n`, each directed edge in exactly one face). The result is
/// not yet certified, and its faces may need reversing.
pub fn tutte_lift(n: usize, faces: &[Vec<usize>]) -> Result<Vec<Point>, RealizeError> {
    if n > MAX_TUTTE_VERTICES {
        return Err(RealizeError::MethodNotApplicable {
            method: crate::Method::TutteLift,
            reason: NotApplicable::TooManyVertices {
                vertices: n,
                limit: MAX_TUTTE_VERTICES,
            },
        });
    }
    if let Some(outer) = faces.iter().position(|f| f.len() == 3) {
        return lift_with_outer(n, faces, outer);
    }
    // polar of the dual's realization
    let dual = dual_faces(n, faces)?;
    let q = tutte_lift(faces.len(), &dual)?;
    let mut c = [Rational::ZERO, Rational::ZERO, Rational::ZERO];
    for p in &q {
        let pc = p.coords();
        for i in 0..3 {
            c[i] += &pc[i];
        }
    }
    let m = Rational::from(q.len() as i64);
    let c = c.map(|x| x / &m);
    let neg = c.clone().map(|x| -x);
    let q: Vec<Point> = q.iter().map(|p| p.translated(&neg)).collect();
    let mut out = Vec::with_capacity(n);
    for (v, f) in dual.iter().enumerate() {
        let pl = plane_through(&q[f[0]], &q[f[1]], &q[f[2]])
            .ok_or(ConstructionFailure::DegenerateDualFace(v))?;
        let co = pl.coefficients();
        let d = Rational::from(co[3].clone());
        if d == Rational::ZERO {
            return Err(ConstructionFailure::CentroidOnDualFacePlane.into());
        }
        let p = [0, 1, 2].map(|i| Rational::from(co[i].clone()) / &d);
        out.push(Point::from_rationals(&p));
    }
    Ok(out)
}

/// For every vertex, the cycle of faces around it (the dual map's faces).
fn dual_faces(n: usize, faces: &[Vec<usize>]) -> Result<Vec<Vec<usize>>, RealizeError> {
    let dart_face = dart_faces(faces);
    let mut some_face = vec![usize::MAX; n];
    for (fi, f) in faces.iter().enumerate() {
        for &v in f {
            some_face[v] = fi;
        }
    }
    let next_in = |f: usize, v: usize| -> usize {
        let fc = &faces[f];
        let i = fc.iter().position(|&x| x == v).expect("vertex on face");
        fc[(i + 1) % fc.len()]
    };
    let mut out = Vec::with_capacity(n);
    for (v, &start) in some_face.iter().enumerate() {
        if start == usize::MAX {
            return Err(InputProblem::VertexOnNoFace(v).into());
        }
        let mut cyc = vec![start];
        let mut f = start;
        loop {
            let b = next_in(f, v);
            let g = *dart_face
                .get(&(b, v))
                .ok_or(ManifoldProblem::BoundaryEdge { a: v, b })?;
            if g == start {
                break;
            }
            if cyc.len() > faces.len() {
                return Err(ManifoldProblem::PinchedVertex(v).into());
            }
            cyc.push(g);
            f = g;
        }
        out.push(cyc);
    }
    Ok(out)
}

/// Every dart `(a, b)` of the faces and the face it runs in.
fn dart_faces(faces: &[Vec<usize>]) -> HashMap<(usize, usize), usize> {
    let mut dart_face: HashMap<(usize, usize), usize> = HashMap::new();
    for (fi, f) in faces.iter().enumerate() {
        for i in 0..f.len() {
            dart_face.insert((f[i], f[(i + 1) % f.len()]), fi);
        }
    }
    dart_face
}

/// [`tutte_lift`] with the triangle `faces[outer]` as the outer face: the
/// Tutte embedding, the stresses, and the Maxwell–Cremona heights.
fn lift_with_outer(
    n: usize,
    faces: &[Vec<usize>],
    outer: usize,
) -> Result<Vec<Point>, RealizeError> {
    let o = &faces[outer];
    let mut adj: Vec<Vec<usize>> = vec![Vec::new(); n];
    for f in faces {
        for i in 0..f.len() {
            let (a, b) = (f[i], f[(i + 1) % f.len()]);
            adj[a].push(b);
        }
    }
    let xy = tutte_positions(&adj, o)?;
    let omega = outer_stresses(&adj, o, &xy);
    let mut z = heights(faces, outer, &xy, &omega)?;
    // make the cap hang below the outer triangle
    if (0..n).any(|v| !o.contains(&v) && z[v] > Rational::ZERO) {
        for v in &mut z {
            *v = -std::mem::take(v);
        }
    }
    Ok((0..n)
        .map(|v| Point::from_rationals(&[xy[v][0].clone(), xy[v][1].clone(), z[v].clone()]))
        .collect())
}

/// Tutte's barycentric positions over the adjacency lists `adj`, the
/// outer triangle `o` fixed at `(0, 0)`, `(1, 0)`, `(0, 1)`: every other
/// vertex the average of its neighbours, solved exactly.
fn tutte_positions(adj: &[Vec<usize>], o: &[usize]) -> Result<Vec<[Rational; 2]>, RealizeError> {
    let n = adj.len();
    let fixed: HashMap<usize, [i64; 2]> = [(o[0], [0, 0]), (o[1], [1, 0]), (o[2], [0, 1])].into();
    let interior: Vec<usize> = (0..n).filter(|v| !o.contains(v)).collect();
    let mut idx = vec![usize::MAX; n];
    for (i, &v) in interior.iter().enumerate() {
        idx[v] = i;
    }
    let m = interior.len();
    // dense augmented system [L | bx by]
    let mut a: Vec<Vec<Rational>> = vec![vec![Rational::ZERO; m + 2]; m];
    for (i, &v) in interior.iter().enumerate() {
        a[i][i] = Rational::from(adj[v].len() as i64);
        for &u in &adj[v] {
            if let Some(p) = fixed.get(&u) {
                a[i][m] += Rational::from(p[0]);
                a[i][m + 1] += Rational::from(p[1]);
            } else {
                a[i][idx[u]] -= Rational::ONE;
            }
        }
    }
    let sol = solve(a, m)?;
    let mut xy: Vec<[Rational; 2]> = vec![[Rational::ZERO, Rational::ZERO]; n];
    for (&v, p) in &fixed {
        xy[v] = [Rational::from(p[0]), Rational::from(p[1])];
    }
    for (i, &v) in interior.iter().enumerate() {
        xy[v] = sol[i].clone();
    }
    Ok(xy)
}

/// The stresses of the outer triangle's edges (keyed `(a, b)` with
/// `a < b`) that balance the outer vertices when every interior edge has
/// stress 1.
fn outer_stresses(
    adj: &[Vec<usize>],
    o: &[usize],
    xy: &[[Rational; 2]],
) -> HashMap<(usize, usize), Rational> {
    let force = |v: usize| -> [Rational; 2] {
        let mut f = [Rational::ZERO, Rational::ZERO];
        for &u in &adj[v] {
            if !o.contains(&u) {
                f[0] += &xy[u][0] - &xy[v][0];
                f[1] += &xy[u][1] - &xy[v][1];
            }
        }
        f
    };
    let f0 = force(o[0]);
    let f1 = force(o[1]);
    let mut omega: HashMap<(usize, usize), Rational> = HashMap::new();
    // at o0 = (0,0): ω01·(1,0) + ω02·(0,1) = −F0
    omega.insert(edge_key(o[0], o[1]), -f0[0].clone());
    omega.insert(edge_key(o[0], o[2]), -f0[1].clone());
    // at o1 = (1,0): ω01·(−1,0) + ω12·(−1,1) = −F1 → ω12 = −F1.y
    omega.insert(edge_key(o[1], o[2]), -f1[1].clone());
    omega
}

/// The Maxwell–Cremona heights of the vertices: a lifting function per
/// face by breadth-first search from the outer face (height 0), across each
/// edge by its stress (`omega`, 1 where absent).
fn heights(
    faces: &[Vec<usize>],
    outer: usize,
    xy: &[[Rational; 2]],
    omega: &HashMap<(usize, usize), Rational>,
) -> Result<Vec<Rational>, RealizeError> {
    let w = |a: usize, b: usize| -> Rational {
        omega.get(&edge_key(a, b)).cloned().unwrap_or(Rational::ONE)
    };
    let dart_face = dart_faces(faces);
    let mut lift: Vec<Option<[Rational; 3]>> = vec![None; faces.len()];
    lift[outer] = Some([Rational::ZERO, Rational::ZERO, Rational::ZERO]);
    let mut queue = VecDeque::from([outer]);
    while let Some(f) = queue.pop_front() {
        let hf = lift[f].clone().expect("set");
        let fc = &faces[f];
        for i in 0..fc.len() {
            let (u, v) = (fc[i], fc[(i + 1) % fc.len()]);
            let Some(&g) = dart_face.get(&(v, u)) else {
                return Err(ManifoldProblem::BoundaryEdge { a: u, b: v }.into());
            };
            if lift[g].is_some() {
                continue;
            }
            let om = w(u, v);
            let ex = &xy[v][0] - &xy[u][0];
            let ey = &xy[v][1] - &xy[u][1];
            // h_g − h_f = ω · (e × (x − p_u))
            let a_ = &hf[0] - &om * &ey;
            let b_ = &hf[1] + &om * &ex;
            let c_ = &hf[2] + &om * (&ey * &xy[u][0] - &ex * &xy[u][1]);
            lift[g] = Some([a_, b_, c_]);
            queue.push_back(g);
        }
    }
    let mut z: Vec<Rational> = vec![Rational::ZERO; xy.len()];
    for (fi, f) in faces.iter().enumerate() {
        let h = lift[fi].as_ref().ok_or(InputProblem::FacesNotConnected)?;
        for &v in f {
            z[v] = &h[0] * &xy[v][0] + &h[1] * &xy[v][1] + &h[2];
        }
    }
    Ok(z)
}

/// Exact Gaussian elimination of the `m × (m + 2)` augmented system; returns
/// the two solution columns per unknown.
fn solve(mut a: Vec<Vec<Rational>>, m: usize) -> Result<Vec<[Rational; 2]>, RealizeError> {
    for col in 0..m {
        let piv = (col..m)
            .find(|&r| a[r][col] != Rational::ZERO)
            .ok_or(ConstructionFailure::SingularTutteSystem)?;
        a.swap(col, piv);
        let inv = Rational::ONE / &a[col][col];
        let prow: Vec<(usize, Rational)> = (col..m + 2)
            .filter(|&j| a[col][j] != Rational::ZERO)
            .map(|j| (j, &a[col][j] * &inv))
            .collect();
        for row in a.iter_mut().take(m).skip(col + 1) {
            if row[col] == Rational::ZERO {
                continue;
            }
            let f = row[col].clone();
            for (j, v) in &prow {
                let t = &f * v;
                row[*j] -= t;
            }
        }
    }
    let mut x: Vec<[Rational; 2]> = vec![[Rational::ZERO, Rational::ZERO]; m];
    for r in (0..m).rev() {
        for k in 0..2 {
            let mut s = a[r][m + k].clone();
            for j in r + 1..m {
                if a[r][j] != Rational::ZERO {
                    s -= &a[r][j] * &x[j][k];
                }
            }
            x[r][k] = s / &a[r][r];
        }
    }
    Ok(x)
}
