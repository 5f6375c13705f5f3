//! The arrangement, in one face's plane, of the lines where its neighbours' planes cut it.
//!
//! Every edge of a face lies on such a line, so the face — a bounded region of its plane whose boundary is made of
//! edges — is a union of bounded cells of this arrangement. The cells are convex polygons; each segment of a line
//! between two consecutive crossings separates two cells (or a cell and the unbounded outside).

use std::cmp::Ordering;
use std::collections::HashMap;
use steinitz_exact::number::{gcd_all, to_f64};
use steinitz_exact::vector::{self, IVec3};
use steinitz_exact::{intersect_planes, Int, Plane, Point};

/// A line of space in a canonical form, equal for equal lines whatever planes it was cut from: its direction and
/// moment (Plücker coordinates) divided by their gcd, with the first non-zero direction coordinate positive.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub(crate) struct LineKey {
    /// The direction, the same for every face that sees the line.
    pub dir: IVec3,
    moment: IVec3,
}

impl LineKey {
    /// The line where the planes `p` and `q` meet; `None` when they are parallel.
    pub fn of_planes(p: &Plane, q: &Plane) -> Option<LineKey> {
        let (np, nq) = (p.normal().map(Int::clone), q.normal().map(Int::clone));
        let dir = vector::cross(&np, &nq);
        if vector::is_zero(&dir) {
            return None;
        }
        // x0 × (np × nq) = np (x0·nq) − nq (x0·np) for any point x0 of the line
        let moment = vector::sub(
            &vector::scale(&np, q.offset()),
            &vector::scale(&nq, p.offset()),
        );
        let g = Int::from(gcd_all(dir.iter().chain(&moment)));
        let first_negative = dir
            .iter()
            .find(|x| !x.is_zero())
            .is_some_and(|x| *x < Int::ZERO);
        let g = if first_negative { -g } else { g };
        Some(LineKey {
            dir: dir.map(|x| x / &g),
            moment: moment.map(|x| x / &g),
        })
    }

    /// The position of `p` along the line: `dir · p`, increasing in the direction `dir`.
    pub fn param(&self, p: &Point) -> Param {
        let h = p.homogeneous();
        let num = &self.dir[0] * &h[0] + &self.dir[1] * &h[1] + &self.dir[2] * &h[2];
        Param {
            approx: [to_f64(&num), p.homogeneous_approx()[3]],
            num,
            den: h[3].clone(),
        }
    }
}

/// A position along a line, `num / den` with `den > 0`, kept unreduced: positions are only compared, and reducing
/// would cost a gcd of numbers that can have thousands of bits.
#[derive(Clone, Debug)]
pub(crate) struct Param {
    num: Int,
    den: Int,
    /// The `f64` nearest `num` and `den`, for a filter that decides most comparisons without big products.
    approx: [f64; 2],
}

impl PartialEq for Param {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Param {}

impl PartialOrd for Param {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Param {
    fn cmp(&self, other: &Self) -> Ordering {
        if let Some(o) = filtered_cmp_products(self.approx, other.approx) {
            return o;
        }
        if self.num == other.num && self.den == other.den {
            return Ordering::Equal;
        }
        (&self.num * &other.den).cmp(&(&other.num * &self.den))
    }
}

/// The order of `a₀·b₁` and `b₀·a₁` from the `f64` values nearest the integers `a₀, a₁, b₀, b₁`, when the rounding
/// cannot change it; `None` otherwise (the caller decides exactly).
///
/// Each value is within a relative `2⁻⁵²` of its integer (any rounding of the conversion), and each product adds one
/// rounding of `2⁻⁵³`, so each computed product is within a relative `2⁻⁵⁰` of the exact one. Non-zero integers are
/// at least 1 in magnitude, so products neither underflow nor lose relative precision; zero is exact. When the
/// computed products differ by more than `2⁻⁴⁸` times the sum of their magnitudes, the exact products differ in the
/// same direction. Infinite or NaN values (integers beyond the `f64` range) give `None`.
pub(crate) fn filtered_cmp_products(a: [f64; 2], b: [f64; 2]) -> Option<Ordering> {
    let x = a[0] * b[1];
    let y = b[0] * a[1];
    if !(x.is_finite() && y.is_finite()) {
        return None;
    }
    let bound = (x.abs() + y.abs()) * f64::from_bits(0x3CF0_0000_0000_0000); // 2^-48
    let d = x - y;
    if d > bound {
        Some(Ordering::Greater)
    } else if -d > bound {
        Some(Ordering::Less)
    } else {
        None
    }
}

/// One line of a face's arrangement.
#[derive(Clone, Debug)]
pub(crate) struct LocalLine {
    /// The line.
    pub key: LineKey,
    /// The neighbouring faces whose planes cut the face's plane in this line.
    pub partners: Vec<usize>,
    /// The crossings on the line (indices into [`Arrangement::points`]), in the order of `key.dir`.
    pub points: Vec<usize>,
    /// `key.param` of each crossing.
    pub params: Vec<Param>,
    /// For each segment `k` from `points[k]` to `points[k + 1]`: the bounded cells on its left and on its right, seen
    /// from outside the face (the side its plane's normal points to) looking along `key.dir`.
    pub sides: Vec<[Option<usize>; 2]>,
}

/// Up to this many lines (or neighbours), equal lines and crossings are found by comparing with every earlier one
/// rather than by hashing: cheaper for the few lines most faces have.
const SMALL: usize = 8;

/// The arrangement of a face's neighbour lines in its plane.
#[derive(Clone, Debug)]
pub(crate) struct Arrangement {
    /// The crossings of the lines.
    pub points: Vec<Point>,
    /// The lines, one per distinct line (several neighbours may cut the plane in the same line).
    pub lines: Vec<LocalLine>,
    /// The number of bounded cells.
    pub cells: usize,
}

/// Why a face's arrangement cannot be built.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum ArrangementError {
    /// A neighbour's plane is parallel to the face's plane (or the same plane).
    ParallelNeighbour(usize),
}

impl Arrangement {
    /// The arrangement in `plane` of the lines it shares with the planes of `neighbours` (face index, plane).
    pub fn build(
        plane: &Plane,
        neighbours: &[(usize, &Plane)],
    ) -> Result<Arrangement, ArrangementError> {
        let keys: Vec<LineKey> = neighbours
            .iter()
            .map(|&(g, q)| {
                LineKey::of_planes(plane, q).ok_or(ArrangementError::ParallelNeighbour(g))
            })
            .collect::<Result<_, _>>()?;
        // the line of each neighbour: the index of the first neighbour with an equal key
        let first: Vec<usize> = if keys.len() <= SMALL {
            (0..keys.len())
                .map(|i| (0..i).find(|&j| keys[j] == keys[i]).unwrap_or(i))
                .collect()
        } else {
            let mut index: HashMap<&LineKey, usize> = HashMap::with_capacity(keys.len());
            (0..keys.len())
                .map(|i| *index.entry(&keys[i]).or_insert(i))
                .collect()
        };
        let mut line_of = vec![usize::MAX; keys.len()];
        let mut lines: Vec<LocalLine> = Vec::new();
        let mut cutting: Vec<&Plane> = Vec::new();
        for (i, key) in keys.into_iter().enumerate() {
            if first[i] == i {
                line_of[i] = lines.len();
                lines.push(LocalLine {
                    key,
                    partners: Vec::new(),
                    points: Vec::new(),
                    params: Vec::new(),
                    sides: Vec::new(),
                });
                cutting.push(neighbours[i].1);
            } else {
                line_of[i] = line_of[first[i]];
            }
            lines[line_of[i]].partners.push(neighbours[i].0);
        }
        let mut points: Vec<Point> = Vec::new();
        let mut point_index: HashMap<Point, usize> = HashMap::new();
        for i in 0..lines.len() {
            for j in i + 1..lines.len() {
                if let Some(p) = intersect_planes(plane, cutting[i], cutting[j]) {
                    let id = if lines.len() <= SMALL {
                        points.iter().position(|q| *q == p).unwrap_or_else(|| {
                            points.push(p);
                            points.len() - 1
                        })
                    } else {
                        *point_index.entry(p.clone()).or_insert_with(|| {
                            points.push(p);
                            points.len() - 1
                        })
                    };
                    lines[i].points.push(id);
                    lines[j].points.push(id);
                }
            }
        }
        for line in &mut lines {
            let mut on: Vec<(Param, usize)> = line
                .points
                .iter()
                .map(|&p| (line.key.param(&points[p]), p))
                .collect();
            on.sort_by(|a, b| a.0.cmp(&b.0));
            on.dedup_by(|a, b| a.1 == b.1);
            (line.params, line.points) = on.into_iter().unzip();
        }
        let cells = trace_cells(plane, points.len(), &mut lines);
        Ok(Arrangement {
            points,
            lines,
            cells,
        })
    }
}

/// Traces the bounded cells of the segment graph and fills every line's `sides`; returns the number of cells.
///
/// Half-edge `2s` runs along segment `s` in its line's direction, `2s + 1` back. Each cell is traced with itself on
/// the left: after arriving at a point along `h`, the next half-edge is the one just before `h`'s twin in
/// counter-clockwise order around the point (seen from outside).
fn trace_cells(plane: &Plane, points: usize, lines: &mut [LocalLine]) -> usize {
    // segments: (line, k) with endpoints
    let mut segments: Vec<(usize, usize)> = Vec::new();
    for (l, line) in lines.iter().enumerate() {
        for k in 0..line.points.len().saturating_sub(1) {
            segments.push((l, k));
        }
    }
    let tail = |h: usize| {
        let (l, k) = segments[h / 2];
        lines[l].points[k + (h & 1)]
    };
    let head = |h: usize| tail(h ^ 1);
    let normal = plane.normal().map(Int::clone);
    // half-edge `h` runs along its line's direction when even, against it when odd
    let dir = |h: usize| &lines[segments[h / 2].0].key.dir;
    let flip = |h: usize, o: Ordering| if h & 1 == 0 { o } else { o.reverse() };
    // how `b` turns from `a`, seen from outside: `Greater` when counter-clockwise
    let turn = |a: usize, b: usize| {
        let t = vector::det(&normal, dir(a), dir(b)).cmp(&Int::ZERO);
        flip(b, flip(a, t))
    };
    // whether `b` points the same way along `a`'s direction (`Greater`) or against it
    let along = |a: usize, b: usize| flip(b, flip(a, vector::dot(dir(a), dir(b)).cmp(&Int::ZERO)));
    let mut around: Vec<Vec<usize>> = vec![Vec::new(); points];
    for h in 0..2 * segments.len() {
        around[tail(h)].push(h);
    }
    // position of each half-edge in the counter-clockwise order at its tail
    let mut position = vec![0usize; 2 * segments.len()];
    for out in &mut around {
        if out.is_empty() {
            continue;
        }
        let reference = out[0];
        let half = |a: usize| {
            let t = turn(reference, a);
            u8::from(!(t.is_gt() || (t.is_eq() && along(reference, a).is_gt())))
        };
        out.sort_by(|&x, &y| half(x).cmp(&half(y)).then_with(|| turn(x, y).reverse()));
        for (i, &h) in out.iter().enumerate() {
            position[h] = i;
        }
    }
    let next = |h: usize| {
        let twin = h ^ 1;
        let out = &around[tail(twin)];
        out[(position[twin] + out.len() - 1) % out.len()]
    };
    let mut left: Vec<Option<usize>> = vec![None; 2 * segments.len()];
    let mut seen = vec![false; 2 * segments.len()];
    let mut cells = 0;
    for start in 0..2 * segments.len() {
        if seen[start] {
            continue;
        }
        let mut cycle = Vec::new();
        let mut h = start;
        while !seen[h] {
            seen[h] = true;
            cycle.push(h);
            h = next(h);
        }
        // cells are convex and turn left at every corner; the outer boundary turns right somewhere
        let is_cell = cycle.iter().all(|&h| turn(h, next(h)).is_gt());
        if is_cell {
            for &h in &cycle {
                left[h] = Some(cells);
            }
            cells += 1;
        }
    }
    debug_assert!((0..2 * segments.len()).all(|h| head(h) == tail(h ^ 1)));
    for (s, &(l, _)) in segments.iter().enumerate() {
        lines[l].sides.push([left[2 * s], left[2 * s + 1]]);
    }
    cells
}

#[cfg(test)]
mod tests {
    use super::*;

    fn plane(a: i128, b: i128, c: i128, d: i128) -> Plane {
        Plane::from_i128(a, b, c, d).unwrap()
    }

    #[test]
    fn a_cube_face_has_one_cell() {
        // top face z = 1 of the cube [-1, 1]^3, cut by the four side planes
        let top = plane(0, 0, 1, 1);
        let sides = [
            plane(1, 0, 0, 1),
            plane(-1, 0, 0, 1),
            plane(0, 1, 0, 1),
            plane(0, -1, 0, 1),
        ];
        let n: Vec<(usize, &Plane)> = sides.iter().enumerate().collect();
        let a = Arrangement::build(&top, &n).unwrap();
        assert_eq!(a.points.len(), 4);
        assert_eq!(a.cells, 1);
        for line in &a.lines {
            assert_eq!(line.sides.len(), 1);
            // the square is on exactly one side of each of its edges
            assert_eq!(line.sides[0].iter().filter(|s| s.is_some()).count(), 1);
        }
    }

    #[test]
    fn a_grid_of_lines_has_its_cells_and_shared_lines_merge() {
        // z = 0 cut by x = 0, 1, 2 and y = 0, 1, 2, the line x = 1 given twice
        let floor = plane(0, 0, 1, 0);
        let cuts = [
            plane(1, 0, 0, 0),
            plane(1, 0, 0, 1),
            plane(-1, 0, 0, -1),
            plane(1, 0, 0, 2),
            plane(0, 1, 0, 0),
            plane(0, 1, 0, 1),
            plane(0, 1, 0, 2),
        ];
        let n: Vec<(usize, &Plane)> = cuts.iter().enumerate().collect();
        let a = Arrangement::build(&floor, &n).unwrap();
        assert_eq!(a.lines.len(), 6);
        assert_eq!(a.points.len(), 9);
        assert_eq!(a.cells, 4);
        let merged = a.lines.iter().find(|l| l.partners.len() == 2).unwrap();
        assert_eq!(merged.partners, vec![1, 2]);
        // middle lines separate two cells on both segments
        assert!(merged
            .sides
            .iter()
            .all(|s| s[0].is_some() && s[1].is_some() && s[0] != s[1]));
    }

    #[test]
    fn a_parallel_neighbour_is_named() {
        let floor = plane(0, 0, 1, 0);
        let up = plane(0, 0, 1, 5);
        assert_eq!(
            Arrangement::build(&floor, &[(7, &up)]).unwrap_err(),
            ArrangementError::ParallelNeighbour(7)
        );
    }

    #[test]
    fn the_line_key_ignores_which_planes_cut_it() {
        let a = LineKey::of_planes(&plane(1, 0, 0, 1), &plane(0, 1, 0, 2)).unwrap();
        let b = LineKey::of_planes(&plane(0, -1, 0, -2), &plane(1, 1, 0, 3)).unwrap();
        assert_eq!(a, b);
    }

    #[test]
    fn the_float_filter_never_contradicts_the_exact_order() {
        let mut rng = steinitz_testkit::Rng(7);
        let big = |rng: &mut steinitz_testkit::Rng, bits: u32| {
            let mut v = Int::from(rng.below(1 << 30) as i64 - (1 << 29));
            for _ in 0..bits / 30 {
                v = v * Int::from(1i64 << 30) + Int::from(rng.below(1 << 30) as i64);
            }
            v
        };
        let mut decided = 0;
        for round in 0..4000 {
            let bits = [20, 60, 200, 1100][round % 4];
            let (a0, a1, b0) = (
                big(&mut rng, bits),
                big(&mut rng, bits),
                big(&mut rng, bits),
            );
            // every fourth case a near tie: b₁ chosen so that a₀·b₁ is within a few units of b₀·a₁
            let b1 = if round % 8 < 2 && !a0.is_zero() {
                &b0 * &a1 / &a0 + Int::from(rng.below(3) as i64 - 1)
            } else {
                big(&mut rng, bits)
            };
            let exact = (&a0 * &b1).cmp(&(&b0 * &a1));
            let f = |v: &Int| to_f64(v);
            if let Some(o) = filtered_cmp_products([f(&a0), f(&a1)], [f(&b0), f(&b1)]) {
                assert_eq!(o, exact, "{a0} {a1} {b0} {b1}");
                decided += 1;
            }
        }
        // the filter decides the clear cases (it is not vacuous)
        assert!(decided > 2000, "{decided}");
    }

    #[test]
    fn positions_along_a_line_compare_exactly_when_floats_tie() {
        // two crossings 2^-70 apart on the x axis: their f64 positions are equal, the exact order is not
        let key = LineKey::of_planes(&plane(0, 1, 0, 0), &plane(0, 0, 1, 0)).unwrap();
        let s = Int::from(1i64 << 35) * Int::from(1i64 << 35);
        let p =
            Point::from_homogeneous(&s + Int::from(1), Int::ZERO, Int::ZERO, s.clone()).unwrap();
        let q =
            Point::from_homogeneous(&s + Int::from(2), Int::ZERO, Int::ZERO, s.clone()).unwrap();
        let (tp, tq) = (key.param(&p), key.param(&q));
        // p comes first when the line runs towards +x
        assert_eq!(tp.cmp(&tq), Int::ZERO.cmp(&key.dir[0]));
        assert_ne!(tp, tq);
        assert_eq!(tp, key.param(&p.clone()));
    }
}
