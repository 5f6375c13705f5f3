//! The graphs of a solid as multigraphs of the planar toolkit.

use steinitz_graph::embedding::Embedding;
use steinitz_graph::Graph;
use steinitz_solid::Solid;

/// The vertex graph: node `i` is vertex `i`, arc `e` is edge `e`.
pub fn vertex_graph(solid: &Solid) -> Graph {
    Graph::from_arcs(
        solid.vertices().len(),
        solid.edges().iter().map(|e| (e.vertices[0], e.vertices[1])),
    )
}

/// The face graph as a multigraph: node `i` is face `i`, arc `e` joins the
/// two faces of edge `e` (faces sharing several edges get parallel arcs).
pub fn face_graph(solid: &Solid) -> Graph {
    Graph::from_arcs(
        solid.faces().len(),
        solid.edges().iter().map(|e| (e.faces[0], e.faces[1])),
    )
}

/// The vertex graph with the rotation system the surface gives it: around
/// each vertex, its edges in the order of its face cycle. For a genus-0
/// solid this is a planar embedding (its faces are the solid's face loops).
pub fn vertex_graph_embedding(solid: &Solid) -> (Graph, Embedding) {
    let g = vertex_graph(solid);
    let rotation: Vec<Vec<usize>> = (0..solid.vertices().len())
        .map(|v| {
            solid
                .edge_cycle(v)
                .iter()
                .map(|&e| {
                    let [a, _] = solid.edges()[e].vertices;
                    // dart 2e leaves ends[0] = vertices[0], dart 2e + 1 leaves vertices[1]
                    if a == v {
                        2 * e
                    } else {
                        2 * e + 1
                    }
                })
                .collect()
        })
        .collect();
    let emb = Embedding::new(&g, rotation).expect("a solid's edge cycles are a rotation system");
    (g, emb)
}

#[cfg(test)]
mod tests {
    use super::*;
    use steinitz_exact::Rational;

    #[test]
    fn a_prism_gives_polyhedral_graphs_and_a_planar_rotation() {
        let s = steinitz_solid::primitives::prism(5, Rational::from(2), Rational::from(1)).unwrap();
        let g = vertex_graph(&s);
        assert_eq!((g.node_count(), g.arc_count()), (10, 15));
        assert!(steinitz_graph::planarity::is_polyhedral(&g));
        assert!(steinitz_graph::planarity::is_polyhedral(&face_graph(&s)));
        let (_, emb) = vertex_graph_embedding(&s);
        assert_eq!(emb.euler_genus(), 0);
        assert_eq!(emb.faces().len(), s.faces().len());
    }
}
