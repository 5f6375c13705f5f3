//! Orientation: every polygon turned so that the surface is consistent and
//! faces outward.
//!
//! Consistent: neighbouring polygons traverse their shared edge in opposite
//! directions; a search over the polygons' adjacency picks each polygon's
//! flip relative to the first of its connected component (a contradiction
//! means the surface is not orientable). Outward: each component encloses
//! positive volume unless it lies inside an odd number of other components,
//! as a cavity does; the volume sign is exact
//! ([`steinitz_exact::VolumeFrame`]) and the nesting depth is counted by
//! exact ray parity. Afterwards every polygon's loop is counter-clockwise
//! seen from outside and its plane's normal points out of the material.

use super::pairing::Adjacency;
use super::{fan, BuildReport, Poly};
use crate::error::SolidError;
use crate::inside::ray_parity;
use crate::soup::Soup;
use rayon::prelude::*;
use steinitz_base::parallel::PAR_MIN;
use steinitz_exact::{Point, Sign, VolumeFrame};

/// Orients the polygons consistently and outward; `report.flipped_faces`
/// counts the polygons reversed in the end. `shared` marks the vertices
/// whose point another vertex has too (split copies, which may lie on
/// another shell), never used to probe a shell's nesting depth when
/// another vertex can be.
pub(super) fn orient(
    polys: &mut [Poly],
    adj: &Adjacency,
    points: &[Point],
    shared: Option<&[bool]>,
    soup: &Soup,
    report: &mut BuildReport,
) -> Result<(), SolidError> {
    let nbrs = Neighbours::new(polys, adj, soup)?;
    let parts = consistent_flips(polys, &nbrs, soup)?;
    drop(nbrs);
    let flip_consistent = |(poly, f): (&mut Poly, &Option<bool>)| {
        if *f == Some(true) {
            poly.verts.reverse();
            poly.plane = poly.plane.flipped();
        }
    };
    if polys.len() < PAR_MIN {
        polys.iter_mut().zip(&parts.flip).for_each(flip_consistent);
    } else {
        polys
            .par_iter_mut()
            .zip(&parts.flip)
            .for_each(flip_consistent);
    }
    let reverse = shell_reversals(polys, &parts.components, points, shared)?;
    // each polygon reversed once more if its shell is; counted when
    // reversed an odd number of times in all
    let flip_outward = |((poly, f), &c): ((&mut Poly, &Option<bool>), &usize)| {
        let net = *f == Some(true);
        if reverse[c] {
            poly.verts.reverse();
            poly.plane = poly.plane.flipped();
        }
        usize::from(net != reverse[c])
    };
    report.flipped_faces = if polys.len() < PAR_MIN {
        polys
            .iter_mut()
            .zip(&parts.flip)
            .zip(&parts.component)
            .map(flip_outward)
            .sum()
    } else {
        polys
            .par_iter_mut()
            .zip(&parts.flip)
            .zip(&parts.component)
            .map(flip_outward)
            .sum()
    };
    Ok(())
}

/// The neighbours of each polygon in pair order, as one flat array with
/// offsets: polygon `p`'s are `list[start[p]..start[p + 1]]`, each with
/// whether the two traverse their shared edge in the same direction.
struct Neighbours {
    start: Vec<usize>,
    list: Vec<(usize, bool)>,
}

impl Neighbours {
    /// The neighbour lists; an edge that one polygon traverses twice in the
    /// same direction makes the surface non-orientable.
    fn new(polys: &[Poly], adj: &Adjacency, soup: &Soup) -> Result<Neighbours, SolidError> {
        let n = polys.len();
        let mut start = vec![0usize; n + 1];
        for &(a, b) in &adj.pairs {
            let (ha, hb) = (adj.half[a], adj.half[b]);
            if ha.2 == hb.2 {
                if ha.0 == hb.0 {
                    let f = polys[ha.2].input;
                    return Err(SolidError::NotOrientable {
                        face: f,
                        line: soup.line(f),
                    });
                }
                continue;
            }
            start[ha.2 + 1] += 1;
            start[hb.2 + 1] += 1;
        }
        for p in 0..n {
            start[p + 1] += start[p];
        }
        let mut fill = start.clone();
        let mut list = vec![(0usize, false); start[n]];
        for &(a, b) in &adj.pairs {
            let (ha, hb) = (adj.half[a], adj.half[b]);
            if ha.2 == hb.2 {
                continue;
            }
            let same_direction = ha.0 == hb.0;
            list[fill[ha.2]] = (hb.2, same_direction);
            fill[ha.2] += 1;
            list[fill[hb.2]] = (ha.2, same_direction);
            fill[hb.2] += 1;
        }
        Ok(Neighbours { start, list })
    }

    fn of(&self, p: usize) -> &[(usize, bool)] {
        &self.list[self.start[p]..self.start[p + 1]]
    }
}

/// The connected components of the polygons and each polygon's flip
/// relative to the first polygon of its component.
struct Components {
    /// Whether each polygon must be reversed to agree with its component's first.
    flip: Vec<Option<bool>>,
    /// The component of each polygon.
    component: Vec<usize>,
    /// The polygons of each component, in search order (the first is the
    /// one the others were oriented by).
    components: Vec<Vec<usize>>,
}

/// Searches the polygons' adjacency, component by component, for the
/// flips that make neighbours agree; a contradiction is an error naming the
/// polygon where it showed.
fn consistent_flips(
    polys: &[Poly],
    nbrs: &Neighbours,
    soup: &Soup,
) -> Result<Components, SolidError> {
    let n = polys.len();
    let mut flip: Vec<Option<bool>> = vec![None; n];
    let mut component = vec![usize::MAX; n];
    let mut components: Vec<Vec<usize>> = Vec::new();
    for s in 0..n {
        if flip[s].is_some() {
            continue;
        }
        let c = components.len();
        components.push(vec![s]);
        flip[s] = Some(false);
        component[s] = c;
        let mut stack = vec![s];
        while let Some(p) = stack.pop() {
            let fp = flip[p].expect("visited");
            for &(q, same) in nbrs.of(p) {
                let want = fp ^ same;
                match flip[q] {
                    None => {
                        flip[q] = Some(want);
                        component[q] = c;
                        components[c].push(q);
                        stack.push(q);
                    }
                    Some(fq) if fq != want => {
                        let f = polys[q].input;
                        return Err(SolidError::NotOrientable {
                            face: f,
                            line: soup.line(f),
                        });
                    }
                    Some(_) => {}
                }
            }
        }
    }
    Ok(Components {
        flip,
        component,
        components,
    })
}

/// Whether each (consistently oriented) component must be reversed to face
/// outward: its volume must be positive at an even nesting depth and
/// negative at an odd one. A component of zero volume is an error.
fn shell_reversals(
    polys: &[Poly],
    components: &[Vec<usize>],
    points: &[Point],
    shared: Option<&[bool]>,
) -> Result<Vec<bool>, SolidError> {
    let frame = VolumeFrame::new(points);
    let volumes: Vec<Sign> = components
        .iter()
        .map(|c| frame.sign(c.len(), |i| polys[c[i]].verts.as_slice()))
        .collect();
    drop(frame);
    for (c, v) in volumes.iter().enumerate() {
        if *v == Sign::Zero {
            return Err(SolidError::ZeroVolume { shell: c });
        }
    }
    let depth = |c: usize| {
        if components.len() == 1 {
            return 0;
        }
        let first = polys[components[c][0]].verts[0];
        let own = |v: &usize| shared.is_none_or(|s| !s[*v]);
        let probe = &points[components[c]
            .iter()
            .find_map(|&p| polys[p].verts.iter().copied().find(own))
            .unwrap_or(first)];
        (0..components.len())
            .filter(|&d| d != c)
            .filter(|&d| {
                let tris = components[d].iter().flat_map(|&p| fan(&polys[p].verts));
                ray_parity(probe, tris, points)
            })
            .count()
    };
    Ok((0..components.len())
        .map(|c| (volumes[c] == Sign::Positive) != (depth(c) % 2 == 0))
        .collect())
}
