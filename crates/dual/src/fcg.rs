//! The face connectivity graph and the SDR.

use crate::frame::{plane_in_frame, DualError};
use steinitz_base::parallel::map_in_order;
use steinitz_exact::number::rational_to_string;
use steinitz_exact::{Plane, Point, Rational};
use steinitz_solid::Solid;

/// A face as a node of the FCG.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FcgNode {
    /// The face plane in frame coordinates, oriented outward.
    pub plane: Plane,
    /// Its spherical dual point `(A/D, B/D, C/D)` in frame coordinates.
    pub dual: Point,
    /// True when the frame's origin is on the inner side of the face plane
    /// (`D > 0`); the dual point alone does not tell the outward side.
    pub origin_inside: bool,
}

impl FcgNode {
    /// The node of a frame-coordinate plane; `None` for planes through the origin.
    pub fn from_plane(plane: Plane) -> Option<FcgNode> {
        let dual = plane.dual_point()?;
        let origin_inside = *plane.offset() > steinitz_exact::Int::ZERO;
        Some(FcgNode {
            plane,
            dual,
            origin_inside,
        })
    }

    /// The node of a dual point and outward side.
    pub fn from_dual(dual: Point, origin_inside: bool) -> Option<FcgNode> {
        let p = Plane::from_dual_point(&dual)?;
        let plane = if origin_inside { p } else { p.flipped() };
        Some(FcgNode {
            plane,
            dual,
            origin_inside,
        })
    }
}

/// An arc of the FCG: two faces that share at least one edge.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FcgArc {
    /// The two faces, smaller index first.
    pub faces: [usize; 2],
    /// How many edges they share.
    pub edges: usize,
}

/// The face connectivity graph.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Fcg {
    /// One node per face, indexed like the solid's faces.
    pub nodes: Vec<FcgNode>,
    /// One arc per adjacent pair of faces, sorted by `faces`.
    pub arcs: Vec<FcgArc>,
}

/// The spherical dual representation: the FCG in a frame.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Sdr {
    /// The frame's origin in the solid's coordinates.
    pub origin: [Rational; 3],
    /// The face connectivity graph with dual points.
    pub fcg: Fcg,
}

impl Fcg {
    /// The FCG of `solid` in the frame with the given origin.
    pub fn of_solid(solid: &Solid, origin: &[Rational; 3]) -> Result<Fcg, DualError> {
        let nodes = Fcg::nodes_of(solid, origin)?;
        // sorted face pairs, counted in runs (as a sorted map would)
        let pairs = sorted_by_face_pair(
            solid.faces().len(),
            solid.edges().iter().map(|e| {
                let [a, b] = e.faces;
                ([a.min(b), a.max(b)], ())
            }),
        );
        let mut arcs: Vec<FcgArc> = Vec::new();
        for (faces, ()) in pairs {
            match arcs.last_mut() {
                Some(last) if last.faces == faces => last.edges += 1,
                _ => arcs.push(FcgArc { faces, edges: 1 }),
            }
        }
        Ok(Fcg { nodes, arcs })
    }

    /// The FCG's nodes of `solid` in the frame with the given origin, one per face.
    pub(crate) fn nodes_of(
        solid: &Solid,
        origin: &[Rational; 3],
    ) -> Result<Vec<FcgNode>, DualError> {
        let faces = solid.faces();
        map_in_order(faces.len(), |f| {
            FcgNode::from_plane(plane_in_frame(&faces[f].plane, origin)).ok_or_else(|| {
                DualError::OriginOnFacePlane {
                    face: f,
                    origin: format!(
                        "({}, {}, {})",
                        rational_to_string(&origin[0]),
                        rational_to_string(&origin[1]),
                        rational_to_string(&origin[2])
                    ),
                }
            })
        })
    }

    /// Each face's adjacent faces, ascending.
    pub fn neighbours(&self) -> Vec<Vec<usize>> {
        let mut out: Vec<Vec<usize>> = vec![Vec::new(); self.nodes.len()];
        for a in &self.arcs {
            out[a.faces[0]].push(a.faces[1]);
            out[a.faces[1]].push(a.faces[0]);
        }
        for n in &mut out {
            n.sort_unstable();
        }
        out
    }

    /// The FCG as a multigraph of the planar toolkit (one arc per shared edge).
    pub fn to_graph(&self) -> steinitz_graph::Graph {
        let mut g = steinitz_graph::Graph::new(self.nodes.len());
        for a in &self.arcs {
            for _ in 0..a.edges {
                g.add_arc(a.faces[0], a.faces[1]);
            }
        }
        g
    }
}

impl Sdr {
    /// The solid of `vertices` and `faces` (in the solid's coordinates, face `i` for node `i`) when it is valid,
    /// embedded and has exactly this SDR, arcs and edge counts included: the last step of every rebuild from the SDR
    /// alone.
    pub(crate) fn checked_solid(
        &self,
        vertices: Vec<Point>,
        faces: Vec<steinitz_solid::Face>,
    ) -> Result<Solid, DualError> {
        let solid = Solid::from_faces(vertices, faces)?;
        solid.check_geometry()?;
        steinitz_solid::embedded::check_embedded(&solid).map_err(|e| e.into_solid_error(&solid))?;
        let rebuilt = Fcg::of_solid(&solid, &self.origin)?;
        if rebuilt != self.fcg {
            return Err(DualError::Inconsistent(format!(
                "the rebuilt faces have another face graph than the SDR ({})",
                first_difference(&self.fcg, &rebuilt)
            )));
        }
        Ok(solid)
    }

    /// The SDR of `solid` with the given origin (or [`crate::choose_origin`]'s).
    pub fn of_solid(solid: &Solid, origin: Option<[Rational; 3]>) -> Result<Sdr, DualError> {
        let origin = origin.unwrap_or_else(|| crate::frame::choose_origin(solid));
        Ok(Sdr {
            fcg: Fcg::of_solid(solid, &origin)?,
            origin,
        })
    }
}

/// Where the face graph `rebuilt` first differs from `sdr`'s: the first arc
/// (by faces) that one has and the other has not, or has with another
/// edge count; else the first face whose node differs.
fn first_difference(sdr: &Fcg, rebuilt: &Fcg) -> String {
    let (mut i, mut j) = (0, 0);
    loop {
        match (sdr.arcs.get(i), rebuilt.arcs.get(j)) {
            (Some(a), Some(b)) if a == b => (i, j) = (i + 1, j + 1),
            (Some(a), Some(b)) if a.faces == b.faces => {
                return format!(
                    "faces {} and {} share {} edges in the SDR, {} in the rebuilt faces",
                    a.faces[0], a.faces[1], a.edges, b.edges
                )
            }
            (Some(a), b) if b.is_none_or(|b| a.faces < b.faces) => {
                return format!(
                    "faces {} and {} share {} edges in the SDR, none in the rebuilt faces",
                    a.faces[0], a.faces[1], a.edges
                )
            }
            (_, Some(b)) => {
                return format!(
                    "faces {} and {} share {} edges in the rebuilt faces, none in the SDR",
                    b.faces[0], b.faces[1], b.edges
                )
            }
            _ => break,
        }
    }
    match (0..sdr.nodes.len()).find(|&f| sdr.nodes.get(f) != rebuilt.nodes.get(f)) {
        Some(f) => format!("face {f} has another plane"),
        None => "arcs or edge counts".into(),
    }
}

/// The items sorted by their face pair `[a, b]` (`a < b < faces`), items
/// with equal pairs in their input order — what a stable sort on the pair
/// gives — by a counting sort on `a` and then a stable insertion sort of
/// each (short) run of equal `a` on `b`.
pub(crate) fn sorted_by_face_pair<T: Copy>(
    faces: usize,
    items: impl ExactSizeIterator<Item = ([usize; 2], T)> + Clone,
) -> Vec<([usize; 2], T)> {
    let mut start = vec![0usize; faces + 1];
    for (pair, _) in items.clone() {
        start[pair[0] + 1] += 1;
    }
    for f in 0..faces {
        start[f + 1] += start[f];
    }
    let Some(first) = items.clone().next() else {
        return Vec::new();
    };
    let mut fill = start.clone();
    // every slot is written once below; `first` only fills the allocation
    let mut out = vec![first; items.len()];
    for item in items {
        let slot = &mut fill[item.0[0]];
        out[*slot] = item;
        *slot += 1;
    }
    drop(fill);
    for f in 0..faces {
        let run = &mut out[start[f]..start[f + 1]];
        for i in 1..run.len() {
            let mut j = i;
            while j > 0 && run[j - 1].0[1] > run[j].0[1] {
                run.swap(j - 1, j);
                j -= 1;
            }
        }
    }
    out
}
