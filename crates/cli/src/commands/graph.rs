//! `steinitz graph info`: connectivity, planarity, SPQR tree, canonical
//! form; `steinitz graph embed`: the plane embedding or the Kuratowski
//! subgraph itself; `steinitz graph spqr`: the decomposition itself;
//! `steinitz graph draw`: a picture of a polyhedral graph. `info`, `embed`
//! and `spqr` also read the face graph of an SDR or ASDR file.

use anyhow::{bail, Result};
use clap::Subcommand;
use serde::Serialize;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use steinitz_graph::embedding::Embedding;
use steinitz_graph::formats::{read_graphs, to_plantri_line, GraphRecord};
use steinitz_graph::planarity::{planarity, Planarity};
use steinitz_graph::spqr::{block_cut_spqr, separation_pairs_of, SkeletonArc, SpqrKind};
use steinitz_render::{GraphPicture, View};

/// Graph commands.
#[derive(Subcommand)]
pub enum GraphCommand {
    /// Reports each graph of a file (edge list, plantri ASCII or graph6), or the face graph of an SDR or ASDR.
    Info {
        /// The graph file, or a .sdr.json / .asdr.json file (its face graph: one node per face, one arc per edge).
        file: PathBuf,
        /// One JSON object per graph per line.
        #[arg(long)]
        json: bool,
    },
    /// Prints each graph's plane embedding (rotations, faces, dual arcs) or,
    /// when it is not planar, its Kuratowski subgraph: one JSON object per
    /// graph per line.
    Embed {
        /// The graph file, or a .sdr.json / .asdr.json file (its face graph).
        file: PathBuf,
        /// Plantri ASCII lines instead (planar simple graphs of at most 52
        /// nodes; any other graph is an error and nothing is printed).
        #[arg(long)]
        plantri: bool,
    },
    /// Prints each graph's decomposition: articulation points, separation
    /// pairs, and every block's SPQR tree with the skeletons of its nodes;
    /// one JSON object per graph per line.
    Spqr {
        /// The graph file, or a .sdr.json / .asdr.json file (its face graph).
        file: PathBuf,
    },
    /// Draws a polyhedral graph as Tutte's straight-line drawing (a largest
    /// face outside, every face convex) into a .png or .svg picture.
    Draw {
        /// The graph file.
        file: PathBuf,
        /// Output .png or .svg.
        #[arg(short, long)]
        output: PathBuf,
        /// Which graph of the file (1 = the first); needed when it holds several.
        #[arg(long)]
        graph: Option<usize>,
        /// Picture size, `WIDTHxHEIGHT`.
        #[arg(long, default_value = "800x800", help = "Picture size WIDTHxHEIGHT")]
        size: String,
        /// Number the nodes (the default up to 60 nodes).
        #[arg(long)]
        labels: bool,
        /// Never number the nodes.
        #[arg(long, conflicts_with = "labels")]
        no_labels: bool,
    },
}

/// Runs a graph command.
pub fn run(cmd: GraphCommand) -> Result<ExitCode> {
    match cmd {
        GraphCommand::Info { file, json } => {
            let records = read_input(&file)?;
            for (i, r) in records.iter().enumerate() {
                let rep = steinitz_graph::report::report(&r.graph);
                if json {
                    let mut v = serde_json::to_value(&rep)?;
                    v["line"] = serde_json::json!(r.line);
                    println!("{}", serde_json::to_string(&v)?);
                } else {
                    if records.len() > 1 {
                        println!("graph {} (line {}):", i + 1, r.line);
                    }
                    println!("{rep}");
                }
            }
            Ok(ExitCode::SUCCESS)
        }
        GraphCommand::Embed { file, plantri } => {
            let records = read_input(&file)?;
            let mut out = std::io::BufWriter::new(std::io::stdout().lock());
            if plantri {
                // every line is made before any is printed: all or nothing
                let mut lines = Vec::with_capacity(records.len());
                for r in &records {
                    lines.push(plantri_line(&file, r, &planarity(&r.graph))?);
                }
                for line in lines {
                    writeln!(out, "{line}")?;
                }
            } else {
                for r in &records {
                    write_embedding_json(&mut out, r, &planarity(&r.graph))?;
                }
            }
            out.flush()?;
            Ok(ExitCode::SUCCESS)
        }
        GraphCommand::Draw {
            file,
            output,
            graph,
            size,
            labels,
            no_labels,
        } => {
            let record = chosen_graph(&file, graph)?;
            let g = &record.graph;
            let place = format!("{}:{}", file.display(), record.line);
            let drawing = steinitz_graph::drawing::tutte_drawing(g).map_err(|why| {
                anyhow::anyhow!("{place}: cannot draw it as a polyhedral graph: {why}")
            })?;
            let numbered = labels || (!no_labels && g.node_count() <= 60);
            let picture = GraphPicture {
                positions: drawing.positions,
                arcs: g.arcs().iter().map(|a| a.ends).collect(),
                labels: if numbered {
                    (0..g.node_count()).map(|v| v.to_string()).collect()
                } else {
                    Vec::new()
                },
            };
            let (width, height) = super::render::picture_size(&size)?;
            let view = View {
                width,
                height,
                title: Some(format!(
                    "{}:{}: {} nodes, {} arcs, {} faces (Tutte drawing)",
                    file.file_name().unwrap_or_default().to_string_lossy(),
                    record.line,
                    g.node_count(),
                    g.arc_count(),
                    drawing.embedding.faces().len()
                )),
                ..View::default()
            };
            if super::render::is_svg(&output)? {
                let text = steinitz_render::render_graph_svg(&picture, &view)?;
                steinitz_files::write_text(&output, &text)?;
            } else {
                let bytes = steinitz_render::render_graph_png(&picture, &view)?;
                steinitz_files::write_bytes(&output, &bytes)?;
            }
            eprintln!("wrote {}", output.display());
            Ok(ExitCode::SUCCESS)
        }
        GraphCommand::Spqr { file } => {
            let mut out = std::io::BufWriter::new(std::io::stdout().lock());
            for r in &read_input(&file)? {
                write_decomposition_json(&mut out, r)?;
            }
            out.flush()?;
            Ok(ExitCode::SUCCESS)
        }
    }
}

/// The graphs of a graph file, or the face graph of an SDR or ASDR file (a name ending in `.json`) as one graph
/// at line 1.
fn read_input(file: &Path) -> Result<Vec<GraphRecord>> {
    if let Some(r) = super::decompose::face_graph_record(file)? {
        return Ok(vec![r]);
    }
    Ok(read_graphs(file)?)
}

/// One graph's decomposition as `graph spqr` prints it (see `docs/formats.md`).
#[derive(Serialize)]
struct DecompositionOut {
    line: usize,
    articulation_points: Vec<usize>,
    separation_pairs: Vec<(usize, usize)>,
    blocks: Vec<BlockOut>,
}

#[derive(Serialize)]
struct BlockOut {
    arcs: Vec<usize>,
    tree: TreeOut,
}

#[derive(Serialize)]
struct TreeOut {
    nodes: Vec<TreeNodeOut>,
    edges: Vec<TreeEdgeOut>,
}

#[derive(Serialize)]
struct TreeNodeOut {
    kind: SpqrKind,
    nodes: Vec<usize>,
    arcs: Vec<SkeletonArcOut>,
}

/// A skeleton arc: its ends and either the graph's arc or the tree edge.
#[derive(Serialize)]
struct SkeletonArcOut {
    ends: [usize; 2],
    #[serde(skip_serializing_if = "Option::is_none")]
    real: Option<usize>,
    #[serde(rename = "virtual", skip_serializing_if = "Option::is_none")]
    tree_edge: Option<usize>,
}

#[derive(Serialize)]
struct TreeEdgeOut {
    nodes: [usize; 2],
    poles: [usize; 2],
}

/// Writes the JSON line of one graph's decomposition.
fn write_decomposition_json(out: &mut impl Write, r: &GraphRecord) -> Result<()> {
    let g = &r.graph;
    let (block_cut, trees) = block_cut_spqr(g);
    let separation_pairs = separation_pairs_of(&trees);
    let blocks = trees
        .into_iter()
        .map(|b| {
            let nodes = b
                .tree
                .nodes
                .into_iter()
                .map(|t| {
                    let sk = t.skeleton;
                    let arcs = sk
                        .arcs
                        .iter()
                        .enumerate()
                        .map(|(i, meaning)| {
                            let ends = sk.graph.arc(i).ends.map(|x| sk.nodes[x]);
                            let (real, tree_edge) = match *meaning {
                                SkeletonArc::Real(a) => (Some(a), None),
                                SkeletonArc::Virtual { tree_edge } => (None, Some(tree_edge)),
                            };
                            SkeletonArcOut {
                                ends,
                                real,
                                tree_edge,
                            }
                        })
                        .collect();
                    TreeNodeOut {
                        kind: t.kind,
                        nodes: sk.nodes,
                        arcs,
                    }
                })
                .collect();
            let edges = b
                .tree
                .edges
                .iter()
                .map(|e| TreeEdgeOut {
                    nodes: e.nodes,
                    poles: e.poles,
                })
                .collect();
            BlockOut {
                arcs: b.arcs,
                tree: TreeOut { nodes, edges },
            }
        })
        .collect();
    let decomposition = DecompositionOut {
        line: r.line,
        articulation_points: block_cut.cut_nodes,
        separation_pairs,
        blocks,
    };
    serde_json::to_writer(&mut *out, &decomposition)?;
    writeln!(out)?;
    Ok(())
}

/// The graph `graph` (1-based) of a graph file, which may be left out when
/// the file holds only one.
pub(crate) fn chosen_graph(file: &Path, graph: Option<usize>) -> Result<GraphRecord> {
    let mut records = read_graphs(file)?;
    let count = records.len();
    let index = match graph {
        Some(k) if (1..=count).contains(&k) => k - 1,
        Some(k) => bail!(
            "{}: --graph {k}, but the file holds {count} graph(s)",
            file.display()
        ),
        None if count == 1 => 0,
        None => bail!(
            "{}: holds {count} graphs; choose one with --graph N (1 to {count})",
            file.display()
        ),
    };
    Ok(records.swap_remove(index))
}

/// The plantri line of a planar graph, or why there is none.
fn plantri_line(file: &Path, r: &GraphRecord, outcome: &Planarity) -> Result<String> {
    let place = format!("{}:{}", file.display(), r.line);
    match outcome {
        Planarity::Planar(e) => match to_plantri_line(e) {
            Ok(line) => Ok(line),
            Err(why) => bail!("{place}: cannot be written in plantri ASCII: {why}"),
        },
        Planarity::NonPlanar(k) => bail!(
            "{place}: not planar (a {} subgraph of {} arcs); `steinitz graph embed` without --plantri prints it",
            k.kind,
            k.arcs.len()
        ),
    }
}

/// One graph's plane embedding as `graph embed` prints it.
#[derive(Serialize)]
struct PlanarOut {
    line: usize,
    planar: bool,
    rotation: Vec<Vec<usize>>,
    rotation_arcs: Vec<Vec<usize>>,
    faces: Vec<Vec<usize>>,
    dual_arcs: Vec<[usize; 2]>,
}

/// One graph's Kuratowski subgraph as `graph embed` prints it.
#[derive(Serialize)]
struct NonPlanarOut<'a> {
    line: usize,
    planar: bool,
    kuratowski: String,
    branch_nodes: &'a [usize],
    arcs: &'a [usize],
    edges: Vec<[usize; 2]>,
}

/// Writes the JSON line of one graph: rotations and faces, or the
/// certificate (serialised straight from slices: a million-arc graph
/// would take gigabytes as a `serde_json::Value` tree).
fn write_embedding_json(out: &mut impl Write, r: &GraphRecord, outcome: &Planarity) -> Result<()> {
    match outcome {
        Planarity::Planar(e) => {
            let faces = e.faces();
            let mut face_of_dart = vec![0; e.dart_count()];
            for (i, f) in faces.iter().enumerate() {
                f.iter().for_each(|&d| face_of_dart[d] = i);
            }
            serde_json::to_writer(
                &mut *out,
                &PlanarOut {
                    line: r.line,
                    planar: true,
                    rotation: (0..e.node_count()).map(|v| e.neighbour_order(v)).collect(),
                    rotation_arcs: rotation_arcs(e),
                    faces: faces
                        .iter()
                        .map(|f| f.iter().map(|&d| e.tail(d)).collect())
                        .collect(),
                    dual_arcs: (0..e.arc_count())
                        .map(|a| [face_of_dart[2 * a], face_of_dart[2 * a + 1]])
                        .collect(),
                },
            )?;
        }
        Planarity::NonPlanar(k) => serde_json::to_writer(
            &mut *out,
            &NonPlanarOut {
                line: r.line,
                planar: false,
                kuratowski: k.kind.to_string(),
                branch_nodes: &k.branch_nodes,
                arcs: &k.arcs,
                edges: k.arcs.iter().map(|&a| r.graph.arc(a).ends).collect(),
            },
        )?,
    }
    writeln!(out)?;
    Ok(())
}

/// Each node's arcs in rotation order (arc ids in the file's order), which
/// tells parallel arcs apart where the neighbour lists cannot.
fn rotation_arcs(e: &Embedding) -> Vec<Vec<usize>> {
    (0..e.node_count())
        .map(|v| {
            e.rotation(v)
                .iter()
                .map(|&d| steinitz_graph::embedding::dart_arc(d))
                .collect()
        })
        .collect()
}
