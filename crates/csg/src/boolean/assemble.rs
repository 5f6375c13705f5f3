//! From the kept pieces to a solid: equal points welded, every edge split
//! at the vertices lying inside it (pieces of neighbouring faces are cut
//! at different points of their common edges), then the solid builder.

use super::operand::point_box;
use super::BooleanError;
use std::cmp::Ordering;
use std::collections::{HashMap, HashSet};
use steinitz_exact::predicates::triangles::cmp_coordinate;
use steinitz_exact::{collinear, Point};
use steinitz_solid::{build_solid, BuildOptions, Solid, SolidError, Soup};

/// Polygons over welded points.
pub(crate) struct Polygons {
    /// Distinct points.
    pub points: Vec<Point>,
    /// Polygons as indices into `points`.
    pub faces: Vec<Vec<usize>>,
}

/// Welds the polygons' points (equal points become one).
pub(crate) fn weld(polys: Vec<Vec<Point>>) -> Polygons {
    let mut ids: HashMap<Point, usize> = HashMap::new();
    let mut points = Vec::new();
    let mut faces = Vec::with_capacity(polys.len());
    for poly in polys {
        let mut f: Vec<usize> = Vec::with_capacity(poly.len());
        for p in poly {
            let id = *ids.entry(p).or_insert_with_key(|p| {
                points.push(p.clone());
                points.len() - 1
            });
            if f.last() != Some(&id) {
                f.push(id);
            }
        }
        while f.len() > 1 && f.first() == f.last() {
            f.pop();
        }
        if f.len() >= 3 {
            faces.push(f);
        }
    }
    Polygons { points, faces }
}

/// Splits every edge used in one direction only at the vertices of such
/// edges that lie inside it, so that each edge of a watertight surface is
/// used once in each direction.
pub(crate) fn split_t_junctions(polys: &mut Polygons) {
    let mut directed: HashSet<(usize, usize)> = HashSet::new();
    for f in &polys.faces {
        for i in 0..f.len() {
            directed.insert((f[i], f[(i + 1) % f.len()]));
        }
    }
    let open: Vec<(usize, usize)> = {
        let mut v: Vec<(usize, usize)> = directed
            .iter()
            .filter(|&&(a, b)| !directed.contains(&(b, a)))
            .copied()
            .collect();
        v.sort_unstable();
        v
    };
    if open.is_empty() {
        return;
    }
    let mut cand: Vec<usize> = open.iter().flat_map(|&(a, b)| [a, b]).collect();
    cand.sort_unstable();
    cand.dedup();
    let boxes: HashMap<usize, [f32; 6]> = cand
        .iter()
        .map(|&v| (v, point_box(&polys.points[v])))
        .collect();
    // candidates sorted by the low x of their boxes
    cand.sort_by(|a, b| boxes[a][0].total_cmp(&boxes[b][0]).then(a.cmp(b)));
    let lows: Vec<f32> = cand.iter().map(|v| boxes[v][0]).collect();
    let mut inserts: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for &(a, b) in &open {
        let (ba, bb) = (boxes[&a], boxes[&b]);
        let eb: [f32; 6] = std::array::from_fn(|k| {
            if k < 3 {
                ba[k].min(bb[k])
            } else {
                ba[k].max(bb[k])
            }
        });
        let (pa, pb) = (&polys.points[a], &polys.points[b]);
        let axis = (0..3)
            .find(|&k| cmp_coordinate(pa, pb, k) != Ordering::Equal)
            .expect("an edge has two different ends");
        let forward = cmp_coordinate(pa, pb, axis);
        let end = lows.partition_point(|&x| x <= eb[3]);
        let mut inside: Vec<usize> = Vec::new();
        for &v in &cand[..end] {
            if v == a || v == b {
                continue;
            }
            let vb = boxes[&v];
            if !(0..3).all(|k| vb[k] <= eb[k + 3] && eb[k] <= vb[k + 3]) {
                continue;
            }
            let pv = &polys.points[v];
            if collinear(pa, pb, pv)
                && cmp_coordinate(pa, pv, axis) == forward
                && cmp_coordinate(pv, pb, axis) == forward
            {
                inside.push(v);
            }
        }
        if !inside.is_empty() {
            inside.sort_by(|&x, &y| {
                let o = cmp_coordinate(&polys.points[x], &polys.points[y], axis);
                if forward == Ordering::Less {
                    o
                } else {
                    o.reverse()
                }
            });
            inserts.insert((a, b), inside);
        }
    }
    if inserts.is_empty() {
        return;
    }
    for f in &mut polys.faces {
        let mut g = Vec::with_capacity(f.len());
        for i in 0..f.len() {
            let (a, b) = (f[i], f[(i + 1) % f.len()]);
            g.push(a);
            if let Some(ins) = inserts.get(&(a, b)) {
                g.extend_from_slice(ins);
            }
        }
        *f = g;
    }
}

/// Builds the solid bounded by the polygons (`None` for no polygons), with
/// the build's repair splitting edges and vertices where parts of the exact
/// result touch, so each part is a 2-manifold; returns how many were split.
pub(crate) fn build(polys: Polygons) -> Result<(Option<Solid>, [usize; 2]), BooleanError> {
    if polys.faces.is_empty() {
        return Ok((None, [0, 0]));
    }
    let soup = Soup::new(polys.points, polys.faces);
    // the split runs only where the exact result needs it
    let strict = BuildOptions {
        repair: false,
        ..BuildOptions::default()
    };
    match build_solid(&soup, &strict) {
        Ok((solid, _)) => Ok((Some(solid), [0, 0])),
        Err(SolidError::NonManifoldEdge { .. } | SolidError::NonManifoldVertex { .. }) => {
            match build_solid(&soup, &BuildOptions::default()) {
                Ok((solid, report)) => Ok((
                    Some(solid),
                    [report.repairs.split_edges, report.repairs.split_vertices],
                )),
                Err(e) => Err(BooleanError::NotSplittable(e)),
            }
        }
        // two faces of the result meeting at one of its vertices that is not a
        // corner of both: the exact result touches itself there (a vertex on
        // the inside of a face), which no split mends
        Err(SolidError::NotEmbedded { at, .. })
            if soup.points.iter().any(|p| p.to_string() == at) =>
        {
            Err(BooleanError::TouchesItself { at })
        }
        Err(e) => Err(BooleanError::Invalid(e)),
    }
}
