//! Small graphs the unit tests of several modules share.

use crate::Graph;

/// The cube's graph: the square `0 1 2 3` over the square `4 5 6 7`, node
/// `i` joined to node `i + 4`.
pub(crate) fn cube() -> Graph {
    Graph::from_arcs(
        8,
        [
            (0, 1),
            (1, 2),
            (2, 3),
            (3, 0),
            (4, 5),
            (5, 6),
            (6, 7),
            (7, 4),
            (0, 4),
            (1, 5),
            (2, 6),
            (3, 7),
        ],
    )
}
