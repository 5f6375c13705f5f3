//! Reading graph files: edge lists, plantri ASCII and graph6, auto-detected
//! per file.
//!
//! Formats (blank lines are skipped everywhere; `#` starts a comment line in
//! the edge-list formats):
//! - [`Format::EdgeListLines`]: one graph per line, `n m u1 v1 ... um vm`, nodes `0..n`.
//! - [`Format::EdgePairs`]: one graph per file, one arc `u v` per line; the
//!   node count is one more than the largest node named.
//! - [`Format::Plantri`]: plantri's ASCII output, one graph per line,
//!   `n` then `n` comma-separated neighbour lists; nodes are letters `a`..`z`
//!   then `A`..`Z`. The cyclic order is kept as an [`Embedding`].
//! - [`Format::Graph6`]: graph6 strings, one per line, optionally after a
//!   `>>graph6<<` header (also allowed at the start of the first line).

use crate::embedding::{Embedding, EmbeddingError};
use crate::graph::{Graph, NodeId};
use std::path::Path;
use thiserror::Error;

/// A graph format this module reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// `n m u1 v1 ...`, one graph per line.
    EdgeListLines,
    /// `u v` per line, one graph per file.
    EdgePairs,
    /// plantri ASCII: `n adjlist,adjlist,...` with letters.
    Plantri,
    /// graph6, one graph per line.
    Graph6,
}

/// One graph read from a file.
#[derive(Clone, Debug)]
pub struct GraphRecord {
    /// The graph.
    pub graph: Graph,
    /// The rotation system when the format carries one (plantri).
    pub embedding: Option<Embedding>,
    /// 1-based line of the file the graph was read from (first line for [`Format::EdgePairs`]).
    pub line: usize,
}

/// Why a graph file could not be read.
#[derive(Debug, Error)]
pub enum GraphFileError {
    /// The file could not be read.
    #[error("{file}: cannot read: {source}")]
    Io {
        /// File name as given.
        file: String,
        /// The I/O error.
        #[source]
        source: std::io::Error,
    },
    /// A line does not parse.
    #[error("{file}:{line}: {reason}")]
    Parse {
        /// File name as given.
        file: String,
        /// 1-based line number.
        line: usize,
        /// What is wrong with the line.
        #[source]
        reason: LineError,
    },
    /// No graph format could be recognised.
    #[error("{file}: cannot tell the graph format: {reason}")]
    Unknown {
        /// File name as given.
        file: String,
        /// Why.
        #[source]
        reason: DetectError,
    },
}

/// Why [`detect_format`] cannot tell a file's format.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum DetectError {
    /// The file has no content line.
    #[error("no graph in the file")]
    NoGraph,
    /// The first line holds only this many integers, too few for an edge
    /// list (`n m ...`) and not the two of a pair `u v`.
    #[error("first line has {0} integer(s), which fits neither `n m u1 v1 ...` nor `u v`")]
    IntegerCount(usize),
    /// The first line fits no format; `start` is its first 40 characters.
    #[error("first line `{start}` is not an edge list, plantri ASCII or graph6")]
    Unrecognised {
        /// The beginning of the first content line, trimmed.
        start: String,
    },
}

/// What is wrong with one line of a graph file.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum LineError {
    /// The line holds nothing to parse.
    #[error("empty line")]
    Empty,
    /// A line of a `u v` pair file does not hold two tokens.
    #[error("expected `u v`, found {0} tokens")]
    PairTokens(usize),
    /// A token where a node number belongs is not one.
    #[error("`{0}` is not a node number")]
    NotANode(String),
    /// A node number at or past [`MAX_NODES`].
    #[error("node number {0} exceeds the limit of {MAX_NODES} nodes")]
    NodeBeyondLimit(usize),
    /// An `n m ...` line ends after `n`.
    #[error("missing the arc count m")]
    MissingArcCount,
    /// The second token of an `n m ...` line is not a number.
    #[error("arc count m is not a number")]
    ArcCountNotANumber,
    /// An `n m ...` line holds `found` node numbers after `n m`, not `2 m`.
    #[error("m = {m} needs {needed} node numbers after `n m`, found {found}", needed = 2 * .m)]
    NodeNumberCount {
        /// The arc count `m` the line gives.
        m: usize,
        /// How many node numbers follow it.
        found: usize,
    },
    /// An arc names a node outside `0..n`.
    #[error("arc ({u}, {v}) names a node outside 0..{n}")]
    NodeOutOfRange {
        /// The arc's first node.
        u: usize,
        /// The arc's second node.
        v: usize,
        /// The node count the line gives.
        n: usize,
    },
    /// The first token of a plantri line is not a number.
    #[error("first token is not the node count")]
    NodeCountNotANumber,
    /// A plantri line of more than one node ends after the node count.
    #[error("missing the neighbour lists")]
    MissingLists,
    /// A plantri line goes on after its neighbour lists.
    #[error("more than two tokens")]
    ExtraTokens,
    /// A character of a plantri neighbour list is no node letter.
    #[error("`{0}` is not a node letter")]
    NotALetter(char),
    /// A plantri line holds `lists` neighbour lists for `n` nodes.
    #[error("n = {n} but {lists} neighbour lists")]
    ListCount {
        /// The node count the line gives.
        n: usize,
        /// How many lists follow it.
        lists: usize,
    },
    /// The plantri neighbour lists are no rotation system.
    #[error(transparent)]
    Embedding(#[from] EmbeddingError),
    /// A sparse6 string (`:` first), which this module does not read.
    #[error("sparse6 is not supported")]
    Sparse6,
    /// A digraph6 string (`&` first), which this module does not read.
    #[error("digraph6 is not supported")]
    Digraph6,
    /// A byte outside graph6's range `63..=126`.
    #[error("byte {byte} at offset {offset} is not graph6")]
    NotGraph6 {
        /// The byte.
        byte: u8,
        /// Its offset in the string.
        offset: usize,
    },
    /// A graph6 line with nothing after its header.
    #[error("empty graph6 string")]
    EmptyGraph6,
    /// A graph6 node count in 18 or 36 bits (`bits`) cut short.
    #[error("truncated {bits}-bit node count")]
    TruncatedNodeCount {
        /// 18 or 36.
        bits: u8,
    },
    /// A graph6 node count past [`MAX_NODES`].
    #[error("{0} nodes exceed the limit of {MAX_NODES}")]
    TooManyNodes(usize),
    /// A graph6 string whose adjacency bytes do not fit its node count.
    #[error("{n} nodes need {need} bytes of adjacency, found {found}")]
    AdjacencyLength {
        /// The node count.
        n: usize,
        /// The bytes `n` nodes take.
        need: usize,
        /// The bytes there are.
        found: usize,
    },
}

/// Why [`to_plantri_line`] cannot write an embedding.
#[derive(Clone, Debug, PartialEq, Eq, Error)]
pub enum PlantriWriteError {
    /// The graph has no node.
    #[error("no nodes; plantri lists at least one")]
    NoNodes,
    /// More nodes than plantri's 52 letters.
    #[error("{0} nodes; plantri's letters name at most 52")]
    TooManyNodes(usize),
    /// A self-loop at this node.
    #[error("node {0} has a loop; plantri lists only simple graphs")]
    Loop(NodeId),
    /// Two nodes joined by more than one arc.
    #[error("nodes {0} and {1} are joined twice; plantri lists only simple graphs")]
    Parallel(NodeId, NodeId),
}

/// Reads every graph of a file, detecting its format.
pub fn read_graphs(path: &Path) -> Result<Vec<GraphRecord>, GraphFileError> {
    let file = path.display().to_string();
    let text = std::fs::read_to_string(path).map_err(|source| GraphFileError::Io {
        file: file.clone(),
        source,
    })?;
    parse_graphs(&text, &file)
}

/// Parses every graph in `text`, detecting its format; `file` names it in errors.
pub fn parse_graphs(text: &str, file: &str) -> Result<Vec<GraphRecord>, GraphFileError> {
    let format = detect_format(text).map_err(|reason| GraphFileError::Unknown {
        file: file.to_string(),
        reason,
    })?;
    parse_graphs_as(text, file, format)
}

fn is_content(line: &str) -> bool {
    let t = line.trim();
    !t.is_empty() && !t.starts_with('#')
}

/// Guesses the format from the first content line (and, for integer-only
/// files, from the token counts of the lines).
pub fn detect_format(text: &str) -> Result<Format, DetectError> {
    let Some(first) = text.lines().find(|l| is_content(l)) else {
        return Err(DetectError::NoGraph);
    };
    let first = first.trim();
    if first.starts_with(">>graph6<<") {
        return Ok(Format::Graph6);
    }
    let tokens: Vec<&str> = first.split_whitespace().collect();
    if tokens.len() == 2
        && tokens[0].parse::<usize>().is_ok()
        && tokens[1].chars().any(|c| c.is_ascii_alphabetic())
    {
        return Ok(Format::Plantri);
    }
    if tokens.len() == 1 && first.bytes().all(|b| (63..=126).contains(&b)) {
        return Ok(Format::Graph6);
    }
    if tokens.iter().all(|t| t.parse::<usize>().is_ok()) {
        if tokens.len() == 2 {
            let pairs = text
                .lines()
                .filter(|l| is_content(l))
                .all(|l| l.split_whitespace().count() == 2);
            // `n 0` (an edgeless graph) starting an edge-list file is the
            // only other reading of a two-integer first line
            if pairs || tokens[1] != "0" {
                return Ok(Format::EdgePairs);
            }
            return Ok(Format::EdgeListLines);
        }
        if tokens.len() >= 3 {
            // `n m u1 v1 ...`; a wrong count is reported with its line by the parser
            return Ok(Format::EdgeListLines);
        }
        return Err(DetectError::IntegerCount(tokens.len()));
    }
    Err(DetectError::Unrecognised {
        start: first.chars().take(40).collect(),
    })
}

/// Parses `text` in the given format.
pub fn parse_graphs_as(
    text: &str,
    file: &str,
    format: Format,
) -> Result<Vec<GraphRecord>, GraphFileError> {
    let records = match format {
        Format::EdgePairs => edge_pairs(text).map(|r| vec![r]),
        Format::EdgeListLines => one_per_line(
            text,
            |_, l| is_content(l).then_some(l),
            |l| Ok((parse_edge_list_line(l)?, None)),
        ),
        Format::Plantri => one_per_line(
            text,
            |_, l| (!l.trim().is_empty()).then_some(l),
            |l| parse_plantri_line(l).map(|(g, e)| (g, Some(e))),
        ),
        Format::Graph6 => one_per_line(
            text,
            |i, l| {
                let mut t = l.trim();
                if i == 0 {
                    t = t.strip_prefix(">>graph6<<").unwrap_or(t);
                }
                (!t.is_empty()).then_some(t)
            },
            |t| Ok((parse_graph6(t)?, None)),
        ),
    };
    records.map_err(|(line, reason)| GraphFileError::Parse {
        file: file.to_string(),
        line,
        reason,
    })
}

/// The one graph of a `u v` pair file; an error comes with its 1-based line.
fn edge_pairs(text: &str) -> Result<GraphRecord, (usize, LineError)> {
    let mut arcs = Vec::new();
    let mut first_line = 0;
    let mut n = 0usize;
    for (i, l) in text.lines().enumerate() {
        if !is_content(l) {
            continue;
        }
        if first_line == 0 {
            first_line = i + 1;
        }
        let at_line = |reason| (i + 1, reason);
        let t: Vec<&str> = l.split_whitespace().collect();
        if t.len() != 2 {
            return Err(at_line(LineError::PairTokens(t.len())));
        }
        let u = parse_node(t[0]).map_err(at_line)?;
        let v = parse_node(t[1]).map_err(at_line)?;
        n = n.max(u + 1).max(v + 1);
        arcs.push((u, v));
    }
    Ok(GraphRecord {
        graph: Graph::from_arcs(n, arcs),
        embedding: None,
        line: first_line.max(1),
    })
}

/// One graph for each line of `text` that `content` finds one in (given
/// the 0-based line number and the line, it returns the text to `parse`);
/// an error comes with its 1-based line.
fn one_per_line<'t>(
    text: &'t str,
    content: impl Fn(usize, &'t str) -> Option<&'t str>,
    parse: impl Fn(&str) -> Result<(Graph, Option<Embedding>), LineError>,
) -> Result<Vec<GraphRecord>, (usize, LineError)> {
    let mut out = Vec::new();
    for (i, l) in text.lines().enumerate() {
        let Some(t) = content(i, l) else {
            continue;
        };
        let (graph, embedding) = parse(t).map_err(|reason| (i + 1, reason))?;
        out.push(GraphRecord {
            graph,
            embedding,
            line: i + 1,
        });
    }
    Ok(out)
}

/// Largest node count the readers accept (guards against absurd headers).
pub const MAX_NODES: usize = 1 << 28;

fn parse_node(t: &str) -> Result<usize, LineError> {
    let v = t
        .parse::<usize>()
        .map_err(|_| LineError::NotANode(t.to_string()))?;
    if v >= MAX_NODES {
        return Err(LineError::NodeBeyondLimit(v));
    }
    Ok(v)
}

/// Parses one `n m u1 v1 ... um vm` line.
pub fn parse_edge_list_line(line: &str) -> Result<Graph, LineError> {
    let mut it = line.split_whitespace();
    let n = parse_node(it.next().ok_or(LineError::Empty)?)?;
    let m: usize = it
        .next()
        .ok_or(LineError::MissingArcCount)?
        .parse()
        .map_err(|_| LineError::ArcCountNotANumber)?;
    let rest: Vec<&str> = it.collect();
    if rest.len() != 2 * m {
        return Err(LineError::NodeNumberCount {
            m,
            found: rest.len(),
        });
    }
    let mut g = Graph::new(n);
    for pair in rest.chunks(2) {
        let u = parse_node(pair[0])?;
        let v = parse_node(pair[1])?;
        if u >= n || v >= n {
            return Err(LineError::NodeOutOfRange { u, v, n });
        }
        g.add_arc(u, v);
    }
    Ok(g)
}

fn plantri_letter(c: char) -> Option<usize> {
    match c {
        'a'..='z' => Some(c as usize - 'a' as usize),
        'A'..='Z' => Some(c as usize - 'A' as usize + 26),
        _ => None,
    }
}

/// Parses one plantri ASCII line into a simple graph and its rotation system.
pub fn parse_plantri_line(line: &str) -> Result<(Graph, Embedding), LineError> {
    let mut parts = line.split_whitespace();
    let n: usize = parts
        .next()
        .ok_or(LineError::Empty)?
        .parse()
        .map_err(|_| LineError::NodeCountNotANumber)?;
    // a single node has one empty list, which leaves no second token
    let body = match parts.next() {
        Some(body) => body,
        None if n == 1 => "",
        None => return Err(LineError::MissingLists),
    };
    if parts.next().is_some() {
        return Err(LineError::ExtraTokens);
    }
    let lists: Vec<Vec<usize>> = body
        .split(',')
        .map(|s| {
            s.chars()
                .map(|c| plantri_letter(c).ok_or(LineError::NotALetter(c)))
                .collect()
        })
        .collect::<Result<_, _>>()?;
    if lists.len() != n {
        return Err(LineError::ListCount {
            n,
            lists: lists.len(),
        });
    }
    Ok(Embedding::from_neighbour_lists(&lists)?)
}

/// Parses one graph6 string (no header).
pub fn parse_graph6(s: &str) -> Result<Graph, LineError> {
    let b = s.as_bytes();
    if b.first() == Some(&b':') {
        return Err(LineError::Sparse6);
    }
    if b.first() == Some(&b'&') {
        return Err(LineError::Digraph6);
    }
    if let Some(p) = b.iter().position(|c| !(63..=126).contains(c)) {
        return Err(LineError::NotGraph6 {
            byte: b[p],
            offset: p,
        });
    }
    let val = |x: u8| (x - 63) as usize;
    let (n, mut i) = match b {
        [] => return Err(LineError::EmptyGraph6),
        [126, 126, rest @ ..] => {
            if rest.len() < 6 {
                return Err(LineError::TruncatedNodeCount { bits: 36 });
            }
            (rest[..6].iter().fold(0, |acc, &x| (acc << 6) | val(x)), 8)
        }
        [126, rest @ ..] => {
            if rest.len() < 3 {
                return Err(LineError::TruncatedNodeCount { bits: 18 });
            }
            (rest[..3].iter().fold(0, |acc, &x| (acc << 6) | val(x)), 4)
        }
        [x, ..] => (val(*x), 1),
    };
    let bits = n.saturating_mul(n.saturating_sub(1)) / 2;
    if n > MAX_NODES {
        return Err(LineError::TooManyNodes(n));
    }
    let need = bits.div_ceil(6);
    if b.len() - i != need {
        return Err(LineError::AdjacencyLength {
            n,
            need,
            found: b.len() - i,
        });
    }
    let mut g = Graph::new(n);
    let mut k = 0usize;
    for j in 1..n {
        for u in 0..j {
            let byte = val(b[i + k / 6]);
            if (byte >> (5 - k % 6)) & 1 == 1 {
                g.add_arc(u, j);
            }
            k += 1;
        }
    }
    i += need;
    debug_assert_eq!(i, b.len());
    Ok(g)
}

/// Appends the graph6 / sparse6 encoding of a node count `n`.
fn push_size(out: &mut Vec<u8>, n: usize) {
    if n < 63 {
        out.push(n as u8 + 63);
    } else if n < 258_048 {
        out.push(126);
        for s in [12, 6, 0] {
            out.push(((n >> s) & 63) as u8 + 63);
        }
    } else {
        out.extend([126, 126]);
        for s in [30, 24, 18, 12, 6, 0] {
            out.push(((n >> s) & 63) as u8 + 63);
        }
    }
}

/// The graph6 string of the simple graph underlying `g` (loops dropped,
/// parallel arcs merged).
pub fn to_graph6(g: &Graph) -> String {
    let n = g.node_count();
    let mut out = Vec::new();
    push_size(&mut out, n);
    let bits = n * n.saturating_sub(1) / 2;
    let mut data = vec![0u8; bits.div_ceil(6)];
    for a in g.arcs() {
        let (u, v) = (a.ends[0].min(a.ends[1]), a.ends[0].max(a.ends[1]));
        if u == v {
            continue;
        }
        let k = v * (v - 1) / 2 + u;
        data[k / 6] |= 1 << (5 - k % 6);
    }
    out.extend(data.iter().map(|x| x + 63));
    String::from_utf8(out).expect("graph6 is ASCII")
}

/// The sparse6 string of `g` (every arc, loops and parallel arcs included,
/// as sparse6 allows), e.g. for nauty's tools on graphs too big for graph6.
pub fn to_sparse6(g: &Graph) -> String {
    let n = g.node_count();
    let mut out = vec![b':'];
    push_size(&mut out, n);
    // bits per node number
    let k = (usize::BITS - n.saturating_sub(1).leading_zeros()).max(1) as usize;
    let mut arcs: Vec<(usize, usize)> = g
        .arcs()
        .iter()
        .map(|a| (a.ends[0].max(a.ends[1]), a.ends[0].min(a.ends[1])))
        .collect();
    arcs.sort_unstable();
    let mut bits: Vec<bool> = Vec::with_capacity(arcs.len() * (k + 1) * 2);
    let push = |bits: &mut Vec<bool>, b: bool, x: usize| {
        bits.push(b);
        bits.extend((0..k).rev().map(|i| (x >> i) & 1 == 1));
    };
    let mut cur = 0;
    for &(v, u) in &arcs {
        if v == cur {
            push(&mut bits, false, u);
        } else if v == cur + 1 {
            push(&mut bits, true, u);
            cur = v;
        } else {
            push(&mut bits, true, v);
            push(&mut bits, false, u);
            cur = v;
        }
    }
    // padding: 1-bits, except where they would read as one more arc
    let pad = (6 - bits.len() % 6) % 6;
    if k < 6 && n == 1 << k && pad > k && cur == n - 2 {
        bits.push(false);
    }
    while !bits.len().is_multiple_of(6) {
        bits.push(true);
    }
    out.extend(
        bits.chunks(6)
            .map(|c| c.iter().fold(0u8, |x, &b| (x << 1) | u8::from(b)) + 63),
    );
    String::from_utf8(out).expect("sparse6 is ASCII")
}

/// The plantri ASCII line of a plane embedding: the node count, then each
/// node's neighbours in rotation order as letters (`a`..`z`, `A`..`Z`),
/// the lists separated by commas. [`parse_plantri_line`] reads it back to
/// the same rotations. Plantri's letters name at most 52 nodes, and its
/// lists no parallel arcs or loops: other embeddings are refused, saying
/// why.
pub fn to_plantri_line(e: &Embedding) -> Result<String, PlantriWriteError> {
    let n = e.node_count();
    if n == 0 {
        return Err(PlantriWriteError::NoNodes);
    }
    if n > 52 {
        return Err(PlantriWriteError::TooManyNodes(n));
    }
    let letter = |v: NodeId| {
        let v = v as u8;
        char::from(if v < 26 { b'a' + v } else { b'A' + v - 26 })
    };
    let mut lists = Vec::with_capacity(n);
    for v in 0..n {
        let order = e.neighbour_order(v);
        for (i, &w) in order.iter().enumerate() {
            if w == v {
                return Err(PlantriWriteError::Loop(v));
            }
            if order[..i].contains(&w) {
                return Err(PlantriWriteError::Parallel(v, w));
            }
        }
        lists.push(order.into_iter().map(letter).collect::<String>());
    }
    Ok(format!("{n} {}", lists.join(",")))
}

/// The `n m u1 v1 ...` line of `g` (arcs in id order).
pub fn to_edge_list_line(g: &Graph) -> String {
    let mut s = format!("{} {}", g.node_count(), g.arc_count());
    for a in g.arcs() {
        s.push_str(&format!(" {} {}", a.ends[0], a.ends[1]));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::embedding::NeighbourListProblem;

    #[test]
    fn sparse6_as_nauty_writes_it() {
        // the example of nauty's format description: n = 7, edges 0-1 0-2 1-2 5-6
        let g = Graph::from_arcs(7, [(0, 1), (0, 2), (1, 2), (5, 6)]);
        assert_eq!(to_sparse6(&g), ":Fa@x^");
        // every graph on 2 and 4 nodes, as `nauty-geng -q N | nauty-copyg -s`
        // wrote them (graph6, sparse6); n = 2 and 4 take the padding rule
        for (g6, s6) in [
            ("A?", ":A"),
            ("A_", ":An"),
            ("C?", ":C"),
            ("CC", ":Cw"),
            ("CE", ":CwN"),
            ("CF", ":CwI"),
            ("CQ", ":Con"),
            ("CU", ":Co`"),
            ("CT", ":Coa"),
            ("CV", ":Co`V"),
            ("C]", ":CoKN"),
            ("C^", ":CoKI"),
            ("C~", ":CcKI"),
        ] {
            assert_eq!(to_sparse6(&parse_graph6(g6).unwrap()), s6, "{g6}");
        }
    }

    #[test]
    fn graph6_round_trip() {
        let g = Graph::from_arcs(5, [(0, 1), (1, 2), (2, 3), (3, 4), (4, 0), (0, 2)]);
        let s = to_graph6(&g);
        let h = parse_graph6(&s).unwrap();
        assert_eq!(h.arc_count(), 6);
        assert_eq!(to_graph6(&h), s);
        // K4 is "C~" in graph6
        let k4 = Graph::from_arcs(4, [(0, 1), (0, 2), (0, 3), (1, 2), (1, 3), (2, 3)]);
        assert_eq!(to_graph6(&k4), "C~");
    }

    #[test]
    fn plantri_lines_only_for_what_plantri_can_say() {
        use crate::planarity::planar_embedding;
        // a 4-cycle with a chord, back and forth
        let (g, e) = parse_plantri_line("4 bcd,ac,bda,ac").unwrap();
        assert_eq!(g.arc_count(), 5);
        assert_eq!(to_plantri_line(&e).unwrap(), "4 bcd,ac,bda,ac");
        // one node: an empty list and no second token
        let (g, e) = parse_plantri_line("1").unwrap();
        assert_eq!((g.node_count(), g.arc_count()), (1, 0));
        assert_eq!(to_plantri_line(&e).unwrap(), "1 ");
        assert!(parse_plantri_line("2").is_err());
        // 53 nodes on a path: planar, but past plantri's letters
        let path = Graph::from_arcs(53, (0..52).map(|v| (v, v + 1)));
        let why = to_plantri_line(&planar_embedding(&path).unwrap()).unwrap_err();
        assert_eq!(why, PlantriWriteError::TooManyNodes(53));
        assert_eq!(
            why.to_string(),
            "53 nodes; plantri's letters name at most 52"
        );
        // parallel arcs and loops
        let double = Graph::from_arcs(2, [(0, 1), (0, 1)]);
        let why = to_plantri_line(&planar_embedding(&double).unwrap()).unwrap_err();
        assert_eq!(why, PlantriWriteError::Parallel(0, 1));
        assert_eq!(
            why.to_string(),
            "nodes 0 and 1 are joined twice; plantri lists only simple graphs"
        );
        let looped = Graph::from_arcs(2, [(0, 1), (1, 1)]);
        let why = to_plantri_line(&planar_embedding(&looped).unwrap()).unwrap_err();
        assert_eq!(why, PlantriWriteError::Loop(1));
        assert_eq!(
            why.to_string(),
            "node 1 has a loop; plantri lists only simple graphs"
        );
        let why = to_plantri_line(&planar_embedding(&Graph::new(0)).unwrap()).unwrap_err();
        assert_eq!(why.to_string(), "no nodes; plantri lists at least one");
    }

    /// Each case's error as a value and as the text users read.
    fn check_line_errors(cases: &[(Result<Graph, LineError>, LineError, &str)]) {
        for (got, want, text) in cases {
            let e = got.clone().unwrap_err();
            assert_eq!(&e, want);
            assert_eq!(e.to_string(), *text);
        }
    }

    #[test]
    fn edge_list_errors_say_what_is_wrong() {
        use LineError as E;
        check_line_errors(&[
            (parse_edge_list_line(""), E::Empty, "empty line"),
            (
                parse_edge_list_line("x"),
                E::NotANode("x".into()),
                "`x` is not a node number",
            ),
            (
                parse_edge_list_line("300000000"),
                E::NodeBeyondLimit(300_000_000),
                "node number 300000000 exceeds the limit of 268435456 nodes",
            ),
            (
                parse_edge_list_line("3"),
                E::MissingArcCount,
                "missing the arc count m",
            ),
            (
                parse_edge_list_line("3 y"),
                E::ArcCountNotANumber,
                "arc count m is not a number",
            ),
            (
                parse_edge_list_line("3 2 0 1"),
                E::NodeNumberCount { m: 2, found: 2 },
                "m = 2 needs 4 node numbers after `n m`, found 2",
            ),
            (
                parse_edge_list_line("3 1 1 7"),
                E::NodeOutOfRange { u: 1, v: 7, n: 3 },
                "arc (1, 7) names a node outside 0..3",
            ),
        ]);
    }

    #[test]
    fn plantri_errors_say_what_is_wrong() {
        use LineError as E;
        check_line_errors(&[
            (
                parse_plantri_line("x bc").map(|p| p.0),
                E::NodeCountNotANumber,
                "first token is not the node count",
            ),
            (
                parse_plantri_line("3").map(|p| p.0),
                E::MissingLists,
                "missing the neighbour lists",
            ),
            (
                parse_plantri_line("3 bc,ac,ab x").map(|p| p.0),
                E::ExtraTokens,
                "more than two tokens",
            ),
            (
                parse_plantri_line("3 b1,ac,ab").map(|p| p.0),
                E::NotALetter('1'),
                "`1` is not a node letter",
            ),
            (
                parse_plantri_line("3 bc,ac").map(|p| p.0),
                E::ListCount { n: 3, lists: 2 },
                "n = 3 but 2 neighbour lists",
            ),
            (
                parse_plantri_line("2 a,a").map(|p| p.0),
                E::Embedding(EmbeddingError::Inconsistent(
                    NeighbourListProblem::OwnNeighbour(0),
                )),
                "neighbour lists are inconsistent: node 0 is its own neighbour",
            ),
        ]);
    }

    #[test]
    fn graph6_errors_say_what_is_wrong() {
        use LineError as E;
        check_line_errors(&[
            (
                parse_graph6(":Fa@x^"),
                E::Sparse6,
                "sparse6 is not supported",
            ),
            (
                parse_graph6("&Cx"),
                E::Digraph6,
                "digraph6 is not supported",
            ),
            (
                parse_graph6("C\u{7f}"),
                E::NotGraph6 {
                    byte: 127,
                    offset: 1,
                },
                "byte 127 at offset 1 is not graph6",
            ),
            (parse_graph6(""), E::EmptyGraph6, "empty graph6 string"),
            (
                parse_graph6("~?"),
                E::TruncatedNodeCount { bits: 18 },
                "truncated 18-bit node count",
            ),
            (
                parse_graph6("~~~~~~~~"),
                E::TooManyNodes(68_719_476_735),
                "68719476735 nodes exceed the limit of 268435456",
            ),
            (
                parse_graph6("C~~"),
                E::AdjacencyLength {
                    n: 4,
                    need: 1,
                    found: 2,
                },
                "4 nodes need 1 bytes of adjacency, found 2",
            ),
        ]);
    }

    /// The errors of whole files and of format detection, as values and as text.
    #[test]
    fn file_errors_say_what_is_wrong() {
        let e = parse_graphs("0 1\n1 2 3\n", "x.txt").unwrap_err();
        assert!(matches!(
            e,
            GraphFileError::Parse {
                line: 2,
                reason: LineError::PairTokens(3),
                ..
            }
        ));
        assert_eq!(e.to_string(), "x.txt:2: expected `u v`, found 3 tokens");
        for (text, want, message) in [
            (
                "\n# a comment\n",
                DetectError::NoGraph,
                "no graph in the file",
            ),
            (
                "7\n",
                DetectError::IntegerCount(1),
                "first line has 1 integer(s), which fits neither `n m u1 v1 ...` nor `u v`",
            ),
            (
                "x y z\n",
                DetectError::Unrecognised {
                    start: "x y z".into(),
                },
                "first line `x y z` is not an edge list, plantri ASCII or graph6",
            ),
        ] {
            let e = detect_format(text).unwrap_err();
            assert_eq!(e, want);
            assert_eq!(e.to_string(), message);
        }
    }

    #[test]
    fn detection_and_errors() {
        assert_eq!(detect_format("4 bcd,adc,abd,acb\n"), Ok(Format::Plantri));
        assert_eq!(detect_format(">>graph6<<C~\n"), Ok(Format::Graph6));
        assert_eq!(detect_format("C~\n"), Ok(Format::Graph6));
        assert_eq!(detect_format("3 2 0 1 1 2\n"), Ok(Format::EdgeListLines));
        assert_eq!(detect_format("0 1\n1 2\n"), Ok(Format::EdgePairs));
        let e = parse_graphs("3 2 0 1 1 2\n3 2 0 1 1 7\n", "x.txt").unwrap_err();
        assert_eq!(
            e.to_string(),
            "x.txt:2: arc (1, 7) names a node outside 0..3"
        );
        let e = parse_graphs("4 bcd,adc,abd,ac\n", "p.txt").unwrap_err();
        assert!(e.to_string().starts_with("p.txt:1: "), "{e}");
    }
}
