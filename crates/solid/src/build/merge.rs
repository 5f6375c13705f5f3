//! Merging: adjacent polygons in one exact plane become one face.
//!
//! Polygons that share an edge and have equal oriented planes join a region
//! (union–find, each region named by its smallest polygon); regions are
//! numbered in the order of their first polygon. A region of one polygon
//! keeps its loop; a larger one gets the loops traced from its boundary
//! edges (the edges whose twin lies in another region). Afterwards every
//! face is a region with one plane and loops ordered outer first.

use super::loops::{order_loops, trace_region_loops};
use super::pairing::Adjacency;
use super::Poly;
use crate::error::SolidError;
use crate::solid::{Face, FaceId};
use rayon::prelude::*;
use steinitz_base::parallel::PAR_MIN;
use steinitz_base::DisjointSets;
use steinitz_exact::Point;

/// The partition of the polygons into coplanar regions.
pub(super) struct Regions {
    /// The region of each polygon.
    pub region_of: Vec<usize>,
    /// The number of regions.
    pub count: usize,
}

/// The coplanar regions of the polygons (every polygon alone unless `merge`).
pub(super) fn coplanar_regions(polys: &[Poly], adjacency: &Adjacency, merge: bool) -> Regions {
    let n = polys.len();
    let mut sets = DisjointSets::<usize>::new(n);
    if merge {
        for &(he, tw) in &adjacency.pairs {
            let (p, q) = (adjacency.half[he].2, adjacency.half[tw].2);
            if p != q && polys[p].plane == polys[q].plane {
                sets.union(p, q);
            }
        }
    }
    // regions numbered in the order of their first polygon
    let mut region_of_root = vec![usize::MAX; n];
    let mut region_of: Vec<usize> = vec![0; n];
    let mut count = 0;
    for (p, region) in region_of.iter_mut().enumerate() {
        let r = sets.find(p);
        if region_of_root[r] == usize::MAX {
            region_of_root[r] = count;
            count += 1;
        }
        *region = region_of_root[r];
    }
    Regions { region_of, count }
}

/// One face per region, in region order. The polygons' loops are moved
/// out where they become a face's loop unchanged.
pub(super) fn region_faces(
    polys: &mut [Poly],
    adjacency: &Adjacency,
    regions: &Regions,
    points: &[Point],
) -> Result<Vec<Face>, SolidError> {
    let n = polys.len();
    if regions.count == n && n >= PAR_MIN {
        // no merges: region p is polygon p alone, whose loop is needed
        // nowhere else (and a single loop is the outer one)
        return Ok(polys
            .par_iter_mut()
            .map(|poly| Face {
                plane: poly.plane.clone(),
                loops: vec![std::mem::take(&mut poly.verts)],
            })
            .collect());
    }
    let mut members_of: Vec<Vec<usize>> = vec![Vec::new(); regions.count];
    for (p, &r) in regions.region_of.iter().enumerate() {
        members_of[r].push(p);
    }
    // where each polygon's half-edges start in `adjacency.half`
    let mut base = Vec::with_capacity(polys.len());
    let mut b = 0;
    for p in polys.iter() {
        base.push(b);
        b += p.verts.len();
    }
    let mut faces = Vec::with_capacity(members_of.len());
    for (ri, members) in members_of.iter().enumerate() {
        let plane = polys[members[0]].plane.clone();
        let loops = if members.len() == 1 {
            // a lone polygon's loop is needed nowhere else
            vec![std::mem::take(&mut polys[members[0]].verts)]
        } else {
            trace_region_loops(ri, members, polys, &base, adjacency, regions, points)?
        };
        faces.push(order_loops(ri, plane, loops, points)?);
    }
    Ok(faces)
}

/// For each soup face, the faces its polygons became part of (in polygon order).
pub(super) fn face_map(
    polys: &[Poly],
    region_of: &[usize],
    input_faces: usize,
) -> Vec<Vec<FaceId>> {
    if polys.len() == input_faces && polys.len() >= PAR_MIN {
        // one polygon per input face: polygon p is face p
        return region_of.par_iter().map(|&r| vec![r]).collect();
    }
    let mut map = vec![Vec::new(); input_faces];
    for (p, poly) in polys.iter().enumerate() {
        let r = region_of[p];
        let m = &mut map[poly.input];
        if !m.contains(&r) {
            m.push(r);
        }
    }
    map
}
