//! From a polygon soup to a valid [`Solid`], in phases, each in its own file:
//!
//! 1. `weld`: equal points become one vertex; faces are renumbered and
//!    lose repeated consecutive vertices.
//! 2. `planes`: every face gets its exact plane (after a nearby exact
//!    realization when faces are planar only to rounding; faces that stay
//!    non-planar are triangulated), giving the polygons.
//! 3. `pairing`: the polygons' half-edges are paired across edges; every
//!    edge must have exactly two. When repairing (`repair`, the default),
//!    zero-area faces are dissolved before, and exact duplicates dropped,
//!    edges with more faces split by the faces' exact angular order and
//!    vertices with several circuits of faces split into copies here.
//! 4. `orient`: polygons are oriented consistently and outward (cavities
//!    inward), decided by exact volume signs and ray parity.
//! 5. `merge`: adjacent coplanar polygons merge into regions, whose
//!    boundary loops (`loops`) make the faces.
//! 6. `collinear`: vertices that lie on only two faces (inside a straight
//!    edge) are dropped and the surviving vertices renumbered.
//!
//! [`Solid::from_faces`] then checks the topology of the result.

mod collinear;
mod loops;
mod merge;
mod orient;
mod pairing;
mod planes;
mod repair;
mod weld;

pub use loops::{assemble_face, trace_loops};
pub(crate) use pairing::order_by_keys;
pub(crate) use planes::polygon_plane;
pub use repair::RepairCounts;
pub(crate) use weld::{weld, Welded};

use crate::error::SolidError;
use crate::planarize::PlanarizeReport;
use crate::solid::{FaceId, Solid, VertexId};
use crate::soup::Soup;
use steinitz_exact::Plane;

/// Choices the builder makes on the way from soup to solid.
#[derive(Clone, Debug)]
pub struct BuildOptions {
    /// Merge adjacent faces that lie exactly in one plane (default true).
    pub merge_coplanar: bool,
    /// Drop vertices that lie on exactly two faces, i.e. inside a straight
    /// edge (default true). Together with merging this makes the solid
    /// depend only on the point set it bounds, not on how it was meshed.
    pub remove_collinear_vertices: bool,
    /// When faces are planar only to rounding, look for a nearby exactly
    /// planar realization before falling back to triangulating them
    /// (default true).
    pub planarize: bool,
    /// Repair what real meshes get wrong while still bounding a solid
    /// (default true): zero-area faces dissolved, exact duplicate faces
    /// dropped (opposite ones cancel), edges used by more than two faces and
    /// vertices whose faces form several circuits split so that each part is
    /// a manifold. With `false` such soups are refused (the same errors as
    /// `diagnose` names). What was done is in [`BuildReport::repairs`].
    pub repair: bool,
}

impl Default for BuildOptions {
    fn default() -> Self {
        BuildOptions {
            merge_coplanar: true,
            remove_collinear_vertices: true,
            planarize: true,
            repair: true,
        }
    }
}

/// What the builder did to the soup.
#[derive(Clone, Debug, Default)]
pub struct BuildReport {
    /// Points in the soup.
    pub input_points: usize,
    /// Faces in the soup.
    pub input_faces: usize,
    /// Points merged into an equal earlier point.
    pub welded_points: usize,
    /// Faces whose orientation was reversed to make the surface consistent and outward.
    pub flipped_faces: usize,
    /// Input faces absorbed into a coplanar neighbour.
    pub merged_faces: usize,
    /// Vertices dropped because they were interior to a merged face or lay
    /// inside a straight edge.
    pub removed_vertices: usize,
    /// The nearby exact realization used for faces planar only to rounding.
    pub planarized: Option<PlanarizeReport>,
    /// Input faces that were not planar and were triangulated instead.
    pub triangulated_faces: Vec<usize>,
    /// The repairs made (see [`BuildOptions::repair`]).
    pub repairs: RepairCounts,
    /// For each soup point, the solid vertex it became (if it survived; for
    /// a split vertex, the copy of its first circuit of faces).
    pub vertex_map: Vec<Option<VertexId>>,
    /// For each soup face, the solid face it became part of (none for a face
    /// dropped by a repair).
    pub face_map: Vec<Vec<FaceId>>,
}

/// A polygon on its way to becoming (part of) a face.
struct Poly {
    verts: Vec<usize>,
    plane: Plane,
    input: usize,
}

/// Builds a valid solid from `soup`, or says exactly why it is not one.
pub fn build_solid(soup: &Soup, opts: &BuildOptions) -> Result<(Solid, BuildReport), SolidError> {
    if soup.faces.is_empty() {
        return Err(SolidError::Empty);
    }
    let mut report = BuildReport {
        input_points: soup.points.len(),
        input_faces: soup.faces.len(),
        ..Default::default()
    };
    weld::check_vertex_indices(soup)?;
    let mut welded = weld::weld(soup);
    report.welded_points = soup.points.len() - welded.points.len();
    let (mut faces, mut input_of, degenerate, pinched) =
        weld::welded_faces(soup, &welded.remap, &welded.points, opts.repair)?;
    report.repairs.dissolved_slivers = degenerate;
    report.repairs.split_faces = pinched;
    if faces.is_empty() {
        return Err(SolidError::Empty);
    }
    let (mut points, planes) = planes::face_planes_or_planarized(
        welded.points,
        &mut faces,
        &mut input_of,
        &welded.approx,
        soup,
        opts,
        &mut report,
    )?;
    let mut polys = planes::polygons(
        faces,
        planes,
        &points,
        soup,
        (&welded.first_of, &input_of),
        &mut report,
    )?;
    drop(input_of);
    let (mut adjacency, mut crowded) =
        pairing::pair_edges(&polys, soup, &welded.first_of, opts.repair)?;
    if !crowded.is_empty() {
        let (duplicates, walls) = repair::remove_duplicates(&mut polys, &adjacency, &crowded);
        report.repairs.removed_duplicates = duplicates;
        report.repairs.removed_walls = walls;
        if duplicates + walls > 0 {
            if polys.is_empty() {
                return Err(SolidError::Empty);
            }
            (adjacency, crowded) = pairing::pair_edges(&polys, soup, &welded.first_of, true)?;
        }
        repair::split_edges(&polys, &mut adjacency, &crowded, &points, &welded.first_of)?;
        report.repairs.split_edges = crowded.len();
    }
    drop(crowded);
    let shared = if opts.repair {
        let (count, shared) = repair::split_vertices(
            &mut polys,
            &mut adjacency,
            &mut points,
            &mut welded.first_of,
        );
        report.repairs.split_vertices = count;
        shared
    } else {
        None
    };
    orient::orient(
        &mut polys,
        &adjacency,
        &points,
        shared.as_deref(),
        soup,
        &mut report,
    )?;
    let regions = merge::coplanar_regions(&polys, &adjacency, opts.merge_coplanar);
    report.merged_faces = polys.len() - regions.count;
    let mut faces = merge::region_faces(&mut polys, &adjacency, &regions, &points)?;
    report.face_map = merge::face_map(&polys, &regions.region_of, soup.faces.len());
    drop((polys, adjacency, regions));
    if opts.remove_collinear_vertices {
        collinear::remove_two_face_vertices(&mut faces, &points)?;
    }
    let nv = points.len();
    let (vertices, new_id) = collinear::compact_vertices(points, &mut faces);
    report.removed_vertices = nv - vertices.len();
    report.vertex_map = welded
        .remap
        .iter()
        .map(|&w| (new_id[w] != usize::MAX).then_some(new_id[w]))
        .collect();
    drop(shared);
    let solid = Solid::from_faces(vertices, faces)?;
    crate::embedded::check_embedded(&solid)
        .map_err(|e| crate::embedded::build_error(e, &solid, &report, soup))?;
    Ok((solid, report))
}

/// The fan triangles of a polygon.
pub(crate) fn fan(vs: &[usize]) -> impl Iterator<Item = [usize; 3]> + '_ {
    (1..vs.len() - 1).map(move |k| [vs[0], vs[k], vs[k + 1]])
}

#[cfg(test)]
mod tests {
    use super::*;
    use steinitz_base::parallel::PAR_MIN;
    use steinitz_exact::{Point, Rational};

    /// A cube of side 1/2 made of 12 triangles, every triangle with its own
    /// copies of its corners, built by different constructors (and, for
    /// some, from unreduced homogeneous integers).
    fn unwelded_cube() -> Soup {
        let corner = |c: [i128; 3], k: usize| -> Point {
            match k % 3 {
                0 => Point::from_i128([c[0], c[1], c[2], 2]).unwrap(),
                1 => Point::from_i128([3 * c[0], 3 * c[1], 3 * c[2], 6]).unwrap(),
                _ => Point::from_rationals(
                    &c.map(|v| Rational::from_parts(steinitz_exact::Int::from(v), 2u8.into())),
                ),
            }
        };
        let v = |i: usize| steinitz_base::cube::corner(i).map(i128::from);
        let mut points = Vec::new();
        let mut faces = Vec::new();
        for q in steinitz_base::cube::FACES {
            for t in [[q[0], q[1], q[2]], [q[0], q[2], q[3]]] {
                let base = points.len();
                for (k, &c) in t.iter().enumerate() {
                    points.push(corner(v(c), base + k));
                }
                faces.push(vec![base, base + 1, base + 2]);
            }
        }
        Soup::new(points, faces)
    }

    #[test]
    fn equal_points_weld_whatever_their_construction() {
        let soup = unwelded_cube();
        let (solid, report) = build_solid(&soup, &BuildOptions::default()).unwrap();
        assert_eq!(report.input_points, 36);
        assert_eq!(report.welded_points, 28);
        assert_eq!(solid.vertices().len(), 8);
        assert_eq!(solid.faces().len(), 6);
        assert_eq!(report.merged_faces, 6);
        assert_eq!(
            crate::measure::volume(&solid),
            Rational::from_parts(1.into(), 8u8.into())
        );
        solid.check_geometry().unwrap();
    }
    /// The octahedral sphere of `8 n²` triangles as a soup read from a file.
    fn octasphere(n: usize) -> Soup {
        let (positions, faces) = crate::primitives::octahedral_sphere(n);
        let lines = vec![0; faces.len()];
        Soup::from_f64(&positions, faces, lines, &[], false, None)
            .unwrap()
            .0
    }

    #[test]
    fn large_builds_do_not_depend_on_the_thread_count() {
        // 8 · 34² = 9248 triangles over 4626 points: above the parallel threshold
        let n = 34;
        let soups: Vec<Soup> = [1, 3]
            .iter()
            .map(|&t| steinitz_base::parallel::with_threads(t, || octasphere(n)))
            .collect();
        assert!(soups[0].points.len() >= PAR_MIN && soups[0].faces.len() >= PAR_MIN);
        assert_eq!(soups[0].points, soups[1].points);
        let built: Vec<(Solid, BuildReport)> = [1, 3]
            .iter()
            .map(|&t| {
                steinitz_base::parallel::with_threads(t, || {
                    build_solid(&soups[0], &BuildOptions::default()).unwrap()
                })
            })
            .collect();
        let ((a, ra), (b, rb)) = (&built[0], &built[1]);
        assert_eq!(a.vertices().len(), 4 * n * n + 2);
        assert_eq!(ra.welded_points, soups[0].points.len() - a.vertices().len());
        assert_eq!(a.vertices(), b.vertices());
        assert_eq!(a.faces(), b.faces());
        assert_eq!(a.edges(), b.edges());
        assert_eq!(a.shells(), b.shells());
        assert_eq!(a.shells().len(), 1);
        assert_eq!(a.shells()[0].genus, 0);
        for v in 0..a.vertices().len() {
            assert_eq!(a.face_cycle(v), b.face_cycle(v));
        }
        assert_eq!(ra.vertex_map, rb.vertex_map);
        assert_eq!(ra.face_map, rb.face_map);
        assert_eq!(ra.flipped_faces, rb.flipped_faces);
        assert_eq!(ra.merged_faces, rb.merged_faces);
        a.check_geometry().unwrap();
    }

    #[test]
    fn large_builds_report_the_first_bad_face() {
        let mut soup = octasphere(34);
        // two faces that collapse to an edge, far apart in input order
        for f in [777, 8000] {
            let v = soup.faces[f][0];
            soup.faces[f][1] = v;
        }
        for threads in [1, 2, 4] {
            let strict = BuildOptions {
                repair: false,
                ..BuildOptions::default()
            };
            match steinitz_base::parallel::with_threads(threads, || build_solid(&soup, &strict)) {
                Err(SolidError::ZeroAreaFace { face, .. }) => assert_eq!(face, 777),
                other => panic!("{threads} threads: {:?}", other.map(|_| ())),
            }
        }
    }
}
