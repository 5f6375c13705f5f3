use super::*;
use crate::number::{Int, Rational};
use proptest::prelude::*;

fn p(x: i64, y: i64, z: i64) -> Point {
    Point::from_ints(x, y, z)
}

fn tri(a: &[i64; 3], b: &[i64; 3], c: &[i64; 3]) -> [Point; 3] {
    [a, b, c].map(|q| p(q[0], q[1], q[2]))
}

fn refs(t: &[Point; 3]) -> [&Point; 3] {
    [&t[0], &t[1], &t[2]]
}

fn contact(t: &[Point; 3], u: &[Point; 3]) -> Contact {
    triangle_contact(refs(t), refs(u))
}

#[test]
fn triangles_in_two_planes() {
    let t = tri(&[0, 0, 0], &[4, 0, 0], &[0, 4, 0]);
    // pierces t's interior
    let u = tri(&[1, 1, -1], &[1, 1, 1], &[5, 5, 0]);
    assert_eq!(contact(&t, &u), Contact::Crossing);
    // above t
    let u = tri(&[1, 1, 1], &[1, 2, 1], &[2, 1, 3]);
    assert_eq!(contact(&t, &u), Contact::Disjoint);
    // touches t's edge with a corner, from above
    let u = tri(&[2, 0, 0], &[2, -1, 3], &[3, -1, 3]);
    assert_eq!(contact(&t, &u), Contact::Crossing);
    // crosses the plane beside t
    let u = tri(&[5, 5, -1], &[5, 5, 1], &[9, 9, 0]);
    assert_eq!(contact(&t, &u), Contact::Disjoint);
    // a common edge, in another plane
    let u = tri(&[4, 0, 0], &[0, 0, 0], &[1, 0, 3]);
    assert_eq!(contact(&t, &u), Contact::Shared);
    // a common corner only; the other triangle above
    let u = tri(&[0, 0, 0], &[1, 0, 3], &[0, 1, 3]);
    assert_eq!(contact(&t, &u), Contact::Shared);
    // a common corner, and an edge through t's interior
    let u = tri(&[0, 0, 0], &[1, 1, 1], &[1, 1, -1]);
    assert_eq!(contact(&t, &u), Contact::Crossing);
    // a common corner, the planes meeting along a line outside t's angle
    let u = tri(&[0, 0, 0], &[-1, -1, 1], &[-1, -1, -1]);
    assert_eq!(contact(&t, &u), Contact::Shared);
    // a common corner, the other triangle's far edge lying in t
    let u = tri(&[0, 0, 0], &[1, 1, 0], &[1, 1, 2]);
    assert_eq!(contact(&t, &u), Contact::Crossing);
    // a common corner, one of t's edges running through the other triangle
    let u = tri(&[0, 0, 0], &[8, 1, 1], &[8, -1, -1]);
    assert_eq!(contact(&t, &u), Contact::Crossing);
}

#[test]
fn triangles_in_one_plane() {
    let t = tri(&[0, 0, 0], &[4, 0, 0], &[0, 4, 0]);
    let far = tri(&[5, 5, 0], &[6, 5, 0], &[5, 6, 0]);
    assert_eq!(contact(&t, &far), Contact::Disjoint);
    let inside = tri(&[1, 1, 0], &[2, 1, 0], &[1, 2, 0]);
    assert_eq!(contact(&t, &inside), Contact::Crossing);
    assert_eq!(contact(&inside, &t), Contact::Crossing);
    // corner on the hypotenuse, otherwise outside
    let touching = tri(&[2, 2, 0], &[5, 3, 0], &[3, 5, 0]);
    assert_eq!(contact(&t, &touching), Contact::Crossing);
    // a common edge, the other triangle on the other side: a flat pair
    let beyond = tri(&[4, 0, 0], &[0, 0, 0], &[2, -3, 0]);
    assert_eq!(contact(&t, &beyond), Contact::Shared);
    // a common edge, both on the same side: folded flat onto each other
    let folded = tri(&[4, 0, 0], &[0, 0, 0], &[1, 1, 0]);
    assert_eq!(contact(&t, &folded), Contact::Crossing);
    // a common corner, the angles apart / sharing a side / overlapping
    let apart = tri(&[0, 0, 0], &[-1, -1, 0], &[-3, 1, 0]);
    assert_eq!(contact(&t, &apart), Contact::Shared);
    let along = tri(&[0, 0, 0], &[0, -1, 0], &[2, 0, 0]);
    assert_eq!(contact(&t, &along), Contact::Crossing);
    let over = tri(&[0, 0, 0], &[3, 3, 0], &[5, -1, 0]);
    assert_eq!(contact(&t, &over), Contact::Crossing);
    let opposite = tri(&[0, 0, 0], &[-4, 0, 0], &[0, -4, 0]);
    assert_eq!(contact(&t, &opposite), Contact::Shared);
    // the same triangle
    let again = tri(&[0, 4, 0], &[0, 0, 0], &[4, 0, 0]);
    assert_eq!(contact(&t, &again), Contact::Crossing);
}

#[test]
fn segments() {
    let t = tri(&[0, 0, 0], &[4, 0, 0], &[0, 4, 0]);
    let t = refs(&t);
    assert!(segment_meets_triangle(&p(1, 1, -1), &p(1, 1, 1), t));
    assert!(segment_meets_triangle(&p(1, 1, 0), &p(1, 1, 1), t));
    assert!(!segment_meets_triangle(&p(1, 1, 1), &p(1, 1, 2), t));
    assert!(segment_meets_triangle(&p(2, 2, -1), &p(2, 2, 1), t));
    assert!(!segment_meets_triangle(&p(3, 3, -1), &p(3, 3, 1), t));
    // in the plane
    assert!(segment_meets_triangle(&p(-1, 1, 0), &p(5, 1, 0), t));
    assert!(segment_meets_triangle(&p(4, 0, 0), &p(5, 0, 0), t));
    assert!(!segment_meets_triangle(&p(5, 0, 0), &p(6, 0, 0), t));
    assert!(!segment_meets_triangle(&p(3, 3, 0), &p(4, 2, 0), t));
    let (a, b) = (p(0, 0, 0), p(2, 2, 2));
    assert!(segments_meet(&a, &b, &p(0, 2, 0), &p(2, 0, 2)));
    assert!(!segments_meet(&a, &b, &p(0, 2, 0), &p(2, 0, 3)));
    assert!(segments_meet(&a, &b, &p(1, 1, 1), &p(5, 5, 5)));
    assert!(segments_meet(&a, &b, &p(2, 2, 2), &p(5, 5, 5)));
    assert!(!segments_meet(&a, &b, &p(3, 3, 3), &p(5, 5, 5)));
    assert!(segments_meet(&a, &b, &p(-1, -1, -1), &p(5, 5, 5)));
    assert!(!segments_meet(&a, &b, &p(3, 3, 3), &p(3, 3, 4)));
}

#[test]
fn coordinates_compare_exactly() {
    let third = Point::from_homogeneous(1.into(), 1.into(), 1.into(), 3.into()).unwrap();
    let big = Int::from(3u8).pow(60);
    let near = Point::from_homogeneous(
        big.clone(),
        big.clone(),
        big.clone() + Int::ONE,
        big * Int::from(3),
    )
    .unwrap();
    assert_eq!(cmp_coordinate(&third, &near, 0), Ordering::Equal);
    assert_eq!(cmp_coordinate(&third, &near, 2), Ordering::Less);
    assert_eq!(cmp_coordinate(&near, &third, 2), Ordering::Greater);
}

/// The brute-force oracle: the smallest value of `objective` over the
/// pairs of barycentric coordinates `(λ, μ)` (each non-negative, summing
/// to 1) with `Σ λ_i a_i = Σ μ_j b_j`, or `None` when there are none. The
/// set of such pairs is a polytope; a linear function takes its least value
/// on it at a vertex, i.e. at a basic feasible solution, and all of those
/// are found by solving the system on every subset of the variables.
fn least_over_common_points(a: &[&Point], b: &[&Point], objective: &[i64]) -> Option<Rational> {
    let (na, nb) = (a.len(), b.len());
    let n = na + nb;
    // rows: x, y, z of Σλa − Σμb = 0, Σλ = 1, Σμ = 1
    let column = |v: usize| -> [Rational; 5] {
        let (c, s) = if v < na {
            (a[v].coords(), 1)
        } else {
            (b[v - na].coords(), -1)
        };
        let s = Rational::from(s);
        [
            &c[0] * &s,
            &c[1] * &s,
            &c[2] * &s,
            Rational::from(i64::from(v < na)),
            Rational::from(i64::from(v >= na)),
        ]
    };
    let rhs = [0, 0, 0, 1, 1].map(Rational::from);
    let mut best: Option<Rational> = None;
    for subset in 1u32..(1 << n) {
        let vars: Vec<usize> = (0..n).filter(|&v| subset >> v & 1 == 1).collect();
        let Some(x) = solve_unique(&vars.iter().map(|&v| column(v)).collect::<Vec<_>>(), &rhs)
        else {
            continue;
        };
        if x.iter().any(|v| *v < Rational::ZERO) {
            continue;
        }
        let mut value = Rational::ZERO;
        for (&v, xv) in vars.iter().zip(&x) {
            value += xv * Rational::from(objective[v]);
        }
        if best.as_ref().is_none_or(|b| value < *b) {
            best = Some(value);
        }
    }
    best
}

/// The unique solution of `Σ x_k columns[k] = rhs`, if there is exactly one.
fn solve_unique(columns: &[[Rational; 5]], rhs: &[Rational; 5]) -> Option<Vec<Rational>> {
    let m = columns.len();
    let mut rows: Vec<Vec<Rational>> = (0..5)
        .map(|r| {
            columns
                .iter()
                .map(|c| c[r].clone())
                .chain([rhs[r].clone()])
                .collect()
        })
        .collect();
    let mut pivot_row = 0;
    for col in 0..m {
        let r = (pivot_row..5).find(|&r| rows[r][col] != Rational::ZERO)?; // dependent columns
        rows.swap(pivot_row, r);
        let inv = Rational::ONE / rows[pivot_row][col].clone();
        for v in &mut rows[pivot_row] {
            *v = &*v * &inv;
        }
        for r in 0..5 {
            if r != pivot_row && rows[r][col] != Rational::ZERO {
                let f = rows[r][col].clone();
                let pr = rows[pivot_row].clone();
                for (v, q) in rows[r].iter_mut().zip(&pr) {
                    *v = &*v - &f * q;
                }
            }
        }
        pivot_row += 1;
    }
    // consistent: the remaining rows read 0 = 0
    if rows[pivot_row..].iter().any(|row| row[m] != Rational::ZERO) {
        return None;
    }
    Some((0..m).map(|k| rows[k][m].clone()).collect())
}

/// The contact by the oracle: the least share of the common corners in a
/// common point is 1 exactly when every common point is in their hull.
fn brute_contact(t: [&Point; 3], u: [&Point; 3]) -> Contact {
    let common = common_corners(t, u);
    let mut objective = [0i64; 6];
    for &(i, _) in &common {
        objective[i] = 1;
    }
    match least_over_common_points(&t, &u, &objective) {
        None => Contact::Disjoint,
        Some(_) if common.len() == 3 => Contact::Crossing,
        Some(v) if common.is_empty() || v < Rational::ONE => Contact::Crossing,
        Some(_) => Contact::Shared,
    }
}

/// Points in a pool: [`POOL`] small integer points (many coplanar and
/// collinear quadruples), in half of the cases all in one plane `z = a x + b y`,
/// mapped by `x ↦ (s x + o) / w` with `s` possibly beyond `2^53`: an
/// orientation-keeping affine map, which changes no answer but takes every
/// path of the predicates.
fn pool() -> impl Strategy<Value = Vec<Point>> {
    (
        proptest::collection::vec(proptest::array::uniform3(-2i64..=2), POOL),
        proptest::option::of(proptest::array::uniform2(-1i64..=1)),
        0u32..2,
        1i64..5,
        proptest::array::uniform3(-3i64..=3),
    )
        .prop_map(|(coords, flat, big, w, o)| {
            let s = Int::from(3u8).pow(40 * big as usize);
            coords
                .iter()
                .map(|c| {
                    let mut c = *c;
                    if let Some([a, b]) = flat {
                        c[2] = a * c[0] + b * c[1];
                    }
                    let h = [0, 1, 2].map(|k| Int::from(c[k]) * &s + Int::from(o[k]));
                    Point::from_homogeneous(h[0].clone(), h[1].clone(), h[2].clone(), w.into())
                        .unwrap()
                })
                .collect()
        })
}

/// Points in a [`pool`].
const POOL: usize = 8;

fn pick<'a>(pool: &'a [Point], i: &[usize; 3]) -> [&'a Point; 3] {
    [&pool[i[0]], &pool[i[1]], &pool[i[2]]]
}

/// The corners of `s` in the `r`-th of the six orders.
fn permuted(s: [&Point; 3], r: usize) -> [&Point; 3] {
    let k = [
        [0, 1, 2],
        [1, 2, 0],
        [2, 0, 1],
        [0, 2, 1],
        [2, 1, 0],
        [1, 0, 2],
    ][r];
    [s[k[0]], s[k[1]], s[k[2]]]
}

/// Three different corner numbers of the pool, in random order.
fn corners() -> impl Strategy<Value = [usize; 3]> {
    proptest::sample::subsequence((0..POOL).collect::<Vec<_>>(), 3)
        .prop_shuffle()
        .prop_map(|v| [v[0], v[1], v[2]])
}

fn proper(t: [&Point; 3]) -> bool {
    !crate::predicates::collinear(t[0], t[1], t[2])
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 1000,
        // collinear corners are drawn now and then and skipped
        max_global_rejects: 20_000,
        ..ProptestConfig::default()
    })]

    #[test]
    fn contact_agrees_with_the_oracle(pool in pool(), ti in corners(), ui in corners()) {
        let (t, u) = (pick(&pool, &ti), pick(&pool, &ui));
        prop_assume!(proper(t) && proper(u));
        let c = triangle_contact(t, u);
        prop_assert_eq!(c, brute_contact(t, u));
        prop_assert_eq!(triangles_meet(t, u), c != Contact::Disjoint);
        // the same from the triangles' planes, either way round
        let tp = crate::construct::plane_through(t[0], t[1], t[2]).unwrap();
        let up = crate::construct::plane_through(u[2], u[1], u[0]).unwrap();
        prop_assert_eq!(triangle_contact_in_planes(t, &tp, u, &up, &common_corners(t, u)), c);
        let quick = quick_contact(
            t.map(Point::homogeneous_approx),
            tp.approx(),
            u.map(Point::homogeneous_approx),
            up.approx(),
            &common_corners(t, u),
        );
        prop_assert!(quick.is_none_or(|q| q == c), "{:?} for {:?}", quick, c);
    }

    #[test]
    fn contact_is_symmetric_and_ignores_corner_order(pool in pool(), ti in corners(), ui in corners(), rt in 0usize..6, ru in 0usize..6) {
        let (t, u) = (pick(&pool, &ti), pick(&pool, &ui));
        prop_assume!(proper(t) && proper(u));
        let c = triangle_contact(t, u);
        prop_assert_eq!(triangle_contact(u, t), c);
        prop_assert_eq!(triangle_contact(permuted(t, rt), permuted(u, ru)), c);
    }

    #[test]
    fn segment_tests_agree_with_the_oracle(pool in pool(), ti in corners(), s in proptest::array::uniform2(0usize..POOL), r in proptest::array::uniform2(0usize..POOL)) {
        let t = pick(&pool, &ti);
        prop_assume!(proper(t) && pool[s[0]] != pool[s[1]] && pool[r[0]] != pool[r[1]]);
        let seg = [&pool[s[0]], &pool[s[1]]];
        let other = [&pool[r[0]], &pool[r[1]]];
        let meets = least_over_common_points(&seg, &t, &[0; 5]).is_some();
        prop_assert_eq!(segment_meets_triangle(seg[0], seg[1], t), meets);
        let meets = least_over_common_points(&seg, &other, &[0; 4]).is_some();
        prop_assert_eq!(segments_meet(seg[0], seg[1], other[0], other[1]), meets);
        prop_assert_eq!(segments_meet(other[1], other[0], seg[0], seg[1]), meets);
    }
}

#[test]
fn quick_answers_the_plain_cases_and_leaves_the_rest() {
    let quick = |t: &[Point; 3], u: &[Point; 3]| {
        let plane = |s: &[Point; 3]| crate::construct::plane_through(&s[0], &s[1], &s[2]).unwrap();
        let (tp, up) = (plane(t), plane(u));
        quick_contact(
            refs(t).map(Point::homogeneous_approx),
            tp.approx(),
            refs(u).map(Point::homogeneous_approx),
            up.approx(),
            &common_corners(refs(t), refs(u)),
        )
    };
    let t = tri(&[0, 0, 0], &[4, 0, 0], &[0, 4, 0]);
    let above = tri(&[1, 1, 1], &[1, 2, 1], &[2, 1, 3]);
    assert_eq!(quick(&t, &above), Some(Contact::Disjoint));
    let hinge = tri(&[4, 0, 0], &[0, 0, 0], &[1, 0, 3]);
    assert_eq!(quick(&t, &hinge), Some(Contact::Shared));
    let corner = tri(&[0, 0, 0], &[1, 0, 3], &[0, 1, 3]);
    assert_eq!(quick(&t, &corner), Some(Contact::Shared));
    // crossing, or in one plane: not for the quick test
    let through = tri(&[0, 0, 0], &[1, 1, 1], &[1, 1, -1]);
    assert_eq!(quick(&t, &through), None);
    let flat = tri(&[4, 0, 0], &[0, 0, 0], &[2, -3, 0]);
    assert_eq!(quick(&t, &flat), None);
}
