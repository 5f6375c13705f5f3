//! From solids and dual representations to the renderer's plain geometry.

use steinitz_dual::Asdr;
use steinitz_exact::Point;
use steinitz_render::{DualImage, RenderFace, RenderMesh};
use steinitz_solid::Solid;

/// The solid as a picture mesh: its faces with holes and its edges.
pub fn render_mesh(solid: &Solid, labels: bool) -> RenderMesh {
    RenderMesh {
        positions: solid.vertices().iter().map(Point::to_f64).collect(),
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

/// The dual spherical image of an ASDR: dual points, arcs as chords, face
/// labels. For display the solid is taken at the scale where the median face
/// plane is at distance 1 from the origin (its dual points are divided by
/// that median), so the picture reads the same for a solid of size 0.1 or 100;
/// the returned factor is the scale applied to the solid.
pub fn dual_image(asdr: &Asdr) -> (DualImage, f64) {
    let raw: Vec<[f64; 3]> = asdr.fcg.nodes.iter().map(|n| n.dual.to_f64()).collect();
    let mut norms: Vec<f64> = raw
        .iter()
        .map(|p| (p[0] * p[0] + p[1] * p[1] + p[2] * p[2]).sqrt())
        .collect();
    norms.sort_by(f64::total_cmp);
    let median = norms
        .get(norms.len() / 2)
        .copied()
        .filter(|m| m.is_finite() && *m > 0.0)
        .unwrap_or(1.0);
    let image = DualImage {
        points: raw.iter().map(|p| p.map(|c| c / median)).collect(),
        arcs: asdr.fcg.arcs.iter().map(|a| a.faces).collect(),
        labels: (0..asdr.fcg.nodes.len()).map(|i| i.to_string()).collect(),
    };
    (image, median)
}
