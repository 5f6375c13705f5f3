//! Face planes: every face gets its exact plane.
//!
//! A face is planar when all its vertices lie exactly on the plane through
//! three of them, oriented so that the vertex order is counter-clockwise
//! seen from the normal's side. When some faces are planar only to
//! rounding, a nearby exact realization of all points is tried
//! ([`crate::planarize`]); faces that stay non-planar are split into fan
//! triangles. Afterwards every polygon lies exactly in its plane.

use super::{BuildOptions, BuildReport, Poly};
use crate::error::SolidError;
use crate::planarize::planarize;
use crate::soup::Soup;
use rayon::prelude::*;
use steinitz_base::parallel::{map_in_order, PAR_MIN};
use steinitz_exact::{plane_through, polygon_orientation, side, Plane, Point, Side, Sign};

/// For each face its plane, or the first vertex off it.
pub(super) type FacePlanes = Vec<Result<Plane, usize>>;

/// The plane of each face, or the first vertex off it; when some face is
/// not planar (and `opts.planarize`), the points of a nearby exact
/// realization in which every face is planar, if one is found.
///
/// With `opts.repair`, faces whose vertices all lie on one line are first
/// dissolved into their neighbours ([`super::repair::dissolve_slivers`]);
/// `faces` and `input_of` (the soup face of each) change with them.
pub(super) fn face_planes_or_planarized(
    points: Vec<Point>,
    faces: &mut Vec<Vec<usize>>,
    input_of: &mut Vec<usize>,
    approx: &[[f64; 3]],
    soup: &Soup,
    opts: &BuildOptions,
    report: &mut BuildReport,
) -> Result<(Vec<Point>, FacePlanes), SolidError> {
    let mut planes = face_planes(&points, faces, input_of, soup, opts.repair)?;
    if opts.repair {
        let slivers: Vec<usize> = (0..faces.len())
            .filter(|&f| planes[f] == Err(COLLINEAR))
            .collect();
        if !slivers.is_empty() {
            report.repairs.dissolved_slivers +=
                super::repair::dissolve_slivers(faces, input_of, &slivers, &points);
            planes = face_planes(&points, faces, input_of, soup, false)?;
        }
    }
    let faces: &[Vec<usize>] = faces;
    if planes.iter().all(Result::is_ok) || !opts.planarize {
        return Ok((points, planes));
    }
    if let Ok((new_points, pr)) = planarize(&points, faces, approx) {
        let candidate = face_planes(&new_points, faces, input_of, soup, false)?;
        if candidate.iter().all(Result::is_ok) && distinct(&new_points) {
            report.planarized = Some(pr);
            return Ok((new_points, candidate));
        }
    }
    Ok((points, planes))
}

/// The polygons: each planar face with its plane, each other face as its
/// fan triangles (recorded in `report.triangulated_faces`).
pub(super) fn polygons(
    mut faces: Vec<Vec<usize>>,
    mut planes: FacePlanes,
    points: &[Point],
    soup: &Soup,
    (first_of, input_of): (&[usize], &[usize]),
    report: &mut BuildReport,
) -> Result<Vec<Poly>, SolidError> {
    let all_planar = planes.iter().all(Result::is_ok);
    let mut polys: Vec<Poly> = if faces.len() >= PAR_MIN && all_planar {
        // one polygon per face, moved on all threads
        let all: Vec<Option<Poly>> = std::mem::take(&mut faces)
            .into_par_iter()
            .zip(std::mem::take(&mut planes))
            .enumerate()
            .map(|(f, (verts, pl))| {
                pl.ok().map(|plane| Poly {
                    verts,
                    plane,
                    input: input_of[f],
                })
            })
            .collect();
        // in place (the same allocation); every element is `Some`
        all.into_iter().map_while(|x| x).collect()
    } else {
        Vec::with_capacity(faces.len())
    };
    for (i, (vs, pl)) in faces.into_iter().zip(planes).enumerate() {
        let f = input_of[i];
        if let Ok(plane) = pl {
            polys.push(Poly {
                verts: vs,
                plane,
                input: f,
            });
            continue;
        }
        // not planar: a fan of triangles
        report.triangulated_faces.push(f);
        for k in 1..vs.len() - 1 {
            let t = vec![vs[0], vs[k], vs[k + 1]];
            let plane =
                plane_through(&points[t[0]], &points[t[1]], &points[t[2]]).ok_or_else(|| {
                    SolidError::NonPlanarFace {
                        face: f,
                        line: soup.line(f),
                        vertex: first_of[vs[k + 1]],
                    }
                })?;
            polys.push(Poly {
                verts: t,
                plane,
                input: f,
            });
        }
    }
    Ok(polys)
}

fn distinct(points: &[Point]) -> bool {
    let mut seen = std::collections::HashSet::with_capacity(points.len());
    points.iter().all(|p| seen.insert(p))
}

/// Marks a face whose vertices all lie on one line in [`FacePlanes`] (when
/// such faces are to be repaired).
const COLLINEAR: usize = usize::MAX;

/// The exact plane of each face (oriented by the face's vertex order), or
/// the first vertex off it. Faces whose vertices are all collinear are
/// errors (naming soup face `input_of[f]`), or marked [`COLLINEAR`] when
/// `repair`.
fn face_planes(
    points: &[Point],
    faces: &[Vec<usize>],
    input_of: &[usize],
    soup: &Soup,
    repair: bool,
) -> Result<FacePlanes, SolidError> {
    map_in_order(faces.len(), |f| {
        let vs = &faces[f];
        let Some(plane) = polygon_plane(points, vs) else {
            if repair {
                return Ok(Err(COLLINEAR));
            }
            return Err(SolidError::ZeroAreaFace {
                face: input_of[f],
                line: soup.line(input_of[f]),
                reason: "all its vertices lie on one line".into(),
            });
        };
        if vs.len() == 3 {
            // the plane was constructed exactly through these three points
            return Ok(Ok(plane));
        }
        Ok(
            match vs.iter().find(|&&v| side(&plane, &points[v]) != Side::On) {
                None => Ok(plane),
                Some(&v) => Err(v),
            },
        )
    })
}

/// The plane of a planar polygon, oriented so that its vertex order is
/// counter-clockwise seen from the normal's side; `None` when collinear.
pub(crate) fn polygon_plane(points: &[Point], vs: &[usize]) -> Option<Plane> {
    if vs.len() == 3 {
        return plane_through(&points[vs[0]], &points[vs[1]], &points[vs[2]]);
    }
    // A plane through three of the vertices, then orient it by the polygon's
    // exact signed area (the first three vertices may form a reflex corner).
    let a = &points[vs[0]];
    let mut plane = None;
    'outer: for i in 1..vs.len() {
        for j in i + 1..vs.len() {
            if let Some(p) = plane_through(a, &points[vs[i]], &points[vs[j]]) {
                plane = Some(p);
                break 'outer;
            }
        }
    }
    let plane = plane?;
    // Zero: non-planar or self-overlapping, caught later
    if polygon_orientation(points, vs, &plane) == Sign::Negative {
        Some(plane.flipped())
    } else {
        Some(plane)
    }
}
