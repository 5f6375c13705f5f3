//! From solids and dual representations to the renderer's plain geometry.

use steinitz_dual::Asdr;
use steinitz_render::{DualImage, RenderFace, RenderMesh};
use steinitz_solid::Solid;

/// The solid as a picture mesh: its faces with holes and its edges.
pub fn render_mesh(solid: &Solid, labels: bool) -> RenderMesh {
    RenderMesh {
        positions: solid.vertices().iter().map(|p| p.to_f64()).collect(),
        faces: solid
            .faces()
            .iter()
            .enumerate()
            .map(|(i, f)| RenderFace {
                loops: f.loops.clone(),
                normal: f.plane.unit_normal(),
                label: labels.then(|| i.to_string()),
                color: None,
            })
            .collect(),
        edges: solid.edges().iter().map(|e| e.vertices).collect(),
    }
}

/// The dual spherical image of an ASDR: dual points, arcs as chords, face labels.
pub fn dual_image(asdr: &Asdr) -> DualImage {
    DualImage {
        points: asdr.fcg.nodes.iter().map(|n| n.dual.to_f64()).collect(),
        arcs: asdr.fcg.arcs.iter().map(|a| a.faces).collect(),
        labels: (0..asdr.fcg.nodes.len()).map(|i| i.to_string()).collect(),
    }
}
