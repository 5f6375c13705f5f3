//! The CSG tree: what a `.csg.json` file or an OpenSCAD program describes.

use steinitz_exact::AffineMap;
use steinitz_io::RawMesh;
use steinitz_solid::Solid;

/// A solid described by combining others.
///
/// The empty set is a valid value (`Union(vec![])`): an intersection of
/// disjoint solids, a difference that removes everything, or an OpenSCAD
/// module with no children.
#[derive(Clone, Debug)]
pub enum Csg {
    /// A solid given exactly.
    Solid(Box<Solid>),
    /// A polyhedron given in doubles: an OpenSCAD primitive or
    /// `polyhedron`, or a mesh file. It becomes exact by the mesh import
    /// rule ([`steinitz_solid::Soup::from_mesh`], then
    /// [`steinitz_solid::build_solid`]).
    Mesh(Box<MeshLeaf>),
    /// The union of the children; no children is the empty set.
    Union(Vec<Csg>),
    /// The intersection of the children; no children is the empty set.
    Intersection(Vec<Csg>),
    /// The first child minus every other child; no children is the empty
    /// set.
    Difference(Vec<Csg>),
    /// The convex hull of all the children's vertices.
    Hull(Vec<Csg>),
    /// The child moved by an exact, invertible affine map.
    Transform(Box<AffineMap>, Box<Csg>),
}

/// A polyhedron in doubles and where it was described, for messages.
#[derive(Clone, Debug)]
pub struct MeshLeaf {
    /// Vertex positions and faces (any orientation; OpenSCAD's `polyhedron`
    /// lists faces clockwise seen from outside, which the import rule
    /// accepts as it accepts either orientation).
    pub mesh: RawMesh,
    /// Where the leaf was described, e.g. `model.scad:12: cube`, or a file
    /// path.
    pub origin: String,
}

impl Csg {
    /// The empty set.
    pub fn empty() -> Csg {
        Csg::Union(Vec::new())
    }

    /// Whether this node is the empty set written as an operation with no
    /// children.
    pub fn is_trivially_empty(&self) -> bool {
        match self {
            Csg::Union(c) | Csg::Intersection(c) | Csg::Difference(c) | Csg::Hull(c) => {
                c.is_empty()
            }
            _ => false,
        }
    }
}
