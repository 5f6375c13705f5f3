//! `steinitz decompose`: a solid's face graph spliced into combinatorially convex parts at its articulation faces
//! and separation pairs (`steinitz_dual::decompose`), printed as a tree, as JSON, or drawn one panel per part. Also
//! the face graph of an SDR or ASDR file for the `graph` commands.

use crate::outputs::{check_file, Writes};
use crate::InputOptions;
use anyhow::{bail, Result};
use std::fmt::Write as _;
use std::path::Path;
use std::process::ExitCode;
use steinitz_dual::decompose::{Decomposition, Part};
use steinitz_dual::Sdr;
use steinitz_files::{FileError, Kind, Loaded};
use steinitz_graph::formats::GraphRecord;
use steinitz_graph::{Graph, SpqrKind};
use steinitz_render::{GraphPanel, GraphPicture, View};
use steinitz_solid::Solid;

/// Parts with more faces than this are drawn without face numbers.
const MAX_LABELLED_FACES: usize = 80;
/// Side of one panel in pixels, and the smallest side it may shrink to when there are many parts.
const PANEL_SIDE: usize = 440;
const MIN_PANEL_SIDE: usize = 120;

/// What a solid file gives for its face graph.
pub(crate) enum FaceGraphInput {
    /// The SDR of an SDR file, read as it is (its face graph is the file's; nothing is rebuilt).
    Sdr(Sdr),
    /// A solid: a mesh, the native JSON, or the solid of an ASDR (rebuilt exactly, so its edges are numbered).
    Solid(Box<Loaded>),
}

/// Whether the file name ends with `.json` (any case): the JSON forms, told apart by their content.
fn is_json(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"))
}

/// The face graph input of a solid file: an SDR as it is, any other solid loaded. A graph file is refused with a
/// pointer to the graph commands.
pub(crate) fn read_face_graph_input(path: &Path, opts: &InputOptions) -> Result<FaceGraphInput> {
    if is_json(path) {
        match steinitz_files::read_sdr(path) {
            Ok(sdr) => return Ok(FaceGraphInput::Sdr(sdr)),
            // another JSON form: loaded as a solid below
            Err(FileError::Unsupported { .. }) => {}
            Err(e) => return Err(e.into()),
        }
    }
    match super::load(path, opts) {
        Ok(l) => Ok(FaceGraphInput::Solid(Box::new(l))),
        Err(e) => {
            let maybe_graph = !is_json(path)
                && steinitz_io::Format::from_path(path).is_none()
                && path.is_file()
                && steinitz_graph::read_graphs(path).is_ok();
            if maybe_graph {
                bail!(
                    "{}: holds a graph, not a solid; `steinitz decompose` reads solid files (mesh .off .obj .stl .ply, .json, .asdr.json, .sdr.json); `steinitz graph spqr` decomposes graph files",
                    path.display()
                );
            }
            Err(e)
        }
    }
}

/// The face graph of the solid as [`steinitz_dual::Fcg::to_graph`] gives it: one arc per edge, by face pair.
fn face_graph_of_solid(solid: &Solid) -> Graph {
    let mut pairs: Vec<(usize, usize)> = solid
        .edges()
        .iter()
        .map(|e| {
            let [a, b] = e.faces;
            (a.min(b), a.max(b))
        })
        .collect();
    pairs.sort_unstable();
    Graph::from_arcs(solid.faces().len(), pairs)
}

/// The face graph of an SDR or ASDR file (a name ending in `.json` whose content is an SDR or ASDR document) as a
/// one-graph record (line 1), for the `graph` commands; `None` for any other name, which the graph readers take.
pub(crate) fn face_graph_record(path: &Path) -> Result<Option<GraphRecord>> {
    if !is_json(path) {
        return Ok(None);
    }
    let graph = match read_face_graph_input(path, &InputOptions::default())? {
        FaceGraphInput::Sdr(sdr) => sdr.fcg.to_graph(),
        FaceGraphInput::Solid(l) if l.kind == Kind::Asdr => face_graph_of_solid(&l.solid),
        FaceGraphInput::Solid(l) => bail!(
            "{}: holds a {}, not a graph; graph commands read graph files and the face graph of an SDR or ASDR (.sdr.json, .asdr.json)",
            path.display(),
            l.kind
        ),
    };
    Ok(Some(GraphRecord {
        graph,
        embedding: None,
        line: 1,
    }))
}

/// Runs `decompose`.
pub fn run(
    input: &Path,
    json: bool,
    picture: Option<&Path>,
    opts: &InputOptions,
) -> Result<ExitCode> {
    if let Some(p) = picture {
        check_file(p, "-o", Writes::Picture)?;
    }
    let (d, kind) = match read_face_graph_input(input, opts)? {
        FaceGraphInput::Sdr(sdr) => (Decomposition::of_fcg(&sdr.fcg), Kind::Sdr),
        FaceGraphInput::Solid(l) => (Decomposition::of_solid(&l.solid), l.kind),
    };
    let name = input.file_name().map_or_else(
        || input.display().to_string(),
        |n| n.to_string_lossy().to_string(),
    );
    if json {
        let mut v = serde_json::to_value(&d)?;
        v["file"] = serde_json::json!(input.display().to_string());
        v["input"] = serde_json::json!(kind.to_string());
        v["non_planar_parts"] = serde_json::json!(d.non_planar_parts());
        println!("{}", serde_json::to_string(&v)?);
    } else {
        print!("{}", text(&d, &name, kind));
    }
    if let Some(p) = picture {
        let panels = panels(&d);
        let view = picture_view(&d, &name, panels.len())?;
        if super::render::is_svg(p)? {
            let svg = steinitz_render::render_graph_panels_svg(&panels, &view)?;
            steinitz_files::write_text(p, &svg)?;
        } else {
            let png = steinitz_render::render_graph_panels_png(&panels, &view)?;
            steinitz_files::write_bytes(p, &png)?;
        }
        eprintln!("wrote {}", p.display());
    }
    Ok(ExitCode::SUCCESS)
}

/// Faces as a short list: runs of three or more written `a-b`.
fn face_list(faces: &[usize]) -> String {
    let mut out = String::new();
    let mut i = 0;
    while i < faces.len() {
        let mut j = i;
        while j + 1 < faces.len() && faces[j + 1] == faces[j] + 1 {
            j += 1;
        }
        if !out.is_empty() {
            out.push(' ');
        }
        if j >= i + 2 {
            let _ = write!(out, "{}-{}", faces[i], faces[j]);
        } else {
            let run: Vec<String> = faces[i..=j].iter().map(usize::to_string).collect();
            out.push_str(&run.join(" "));
        }
        i = j + 1;
    }
    out
}

fn plural(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// How many parts of each kind, like `2 R, 1 P`.
fn kind_counts(d: &Decomposition) -> String {
    let mut out = Vec::new();
    for (k, name) in [(SpqrKind::R, "R"), (SpqrKind::S, "S"), (SpqrKind::P, "P")] {
        let c = d.parts.iter().filter(|p| p.kind == k).count();
        if c > 0 {
            out.push(format!("{c} {name}"));
        }
    }
    out.join(", ")
}

/// The decomposition as an indented tree: shells, blocks hanging at their articulation faces, and inside each
/// block its parts, each under the part it is glued to.
fn text(d: &Decomposition, name: &str, kind: Kind) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{name} ({kind}): {} and {} in the face graph; {}, {}, {} ({})",
        plural(d.faces, "face", "faces"),
        plural(d.arcs, "edge", "edges"),
        plural(d.shells.len(), "shell", "shells"),
        plural(d.blocks.len(), "block", "blocks"),
        plural(d.parts.len(), "part", "parts"),
        kind_counts(d)
    );
    let pairs: Vec<String> = d
        .separation_pairs
        .iter()
        .map(|[a, b]| format!("{{{a}, {b}}}"))
        .collect();
    let _ = writeln!(
        out,
        "articulation faces: {}; separation pairs: {}",
        if d.articulation_faces.is_empty() {
            "none".to_string()
        } else {
            face_list(&d.articulation_faces)
        },
        if pairs.is_empty() {
            "none".to_string()
        } else {
            pairs.join(" ")
        }
    );
    for (s, shell) in d.shells.iter().enumerate() {
        let _ = writeln!(
            out,
            "shell {s}: {} ({})",
            plural(shell.faces.len(), "face", "faces"),
            face_list(&shell.faces)
        );
        if let Some(&root) = shell.blocks.first() {
            block_text(&mut out, d, root, 1);
        }
    }
    let bad = d.non_planar_parts();
    if !bad.is_empty() {
        let list: Vec<String> = bad.iter().map(usize::to_string).collect();
        let _ = writeln!(
            out,
            "not planar: part {} (an R part with its virtual arcs is not planar; the solid is not of genus 0)",
            list.join(", ")
        );
    }
    out
}

fn block_text(out: &mut String, d: &Decomposition, b: usize, depth: usize) {
    let block = &d.blocks[b];
    let pad = "  ".repeat(depth);
    let at = block
        .parent
        .map(|l| format!(", at articulation face {} of block {}", l.face, l.block))
        .unwrap_or_default();
    let _ = writeln!(
        out,
        "{pad}block {b}{at}: {} ({})",
        plural(block.faces.len(), "face", "faces"),
        face_list(&block.faces)
    );
    if let Some(&root) = block.parts.first() {
        part_text(out, d, root, depth + 1);
    }
    for &c in &block.children {
        block_text(out, d, c, depth + 1);
    }
}

fn part_text(out: &mut String, d: &Decomposition, i: usize, depth: usize) {
    let p = &d.parts[i];
    let pad = "  ".repeat(depth);
    let glued: Vec<String> = p
        .virtual_arcs
        .iter()
        .map(|v| format!("{{{}, {}}} to part {}", v.faces[0], v.faces[1], v.other))
        .collect();
    let mut flags = String::new();
    if !p.planar {
        flags.push_str("; NOT PLANAR");
    }
    if p.kind == SpqrKind::R && !p.triconnected {
        flags.push_str("; NOT 3-CONNECTED");
    }
    let _ = writeln!(
        out,
        "{pad}{:?} part {i}: faces {}; {}{}{flags}",
        p.kind,
        face_list(&p.faces),
        plural(p.real_arcs.len(), "edge", "edges"),
        if glued.is_empty() {
            String::new()
        } else {
            format!("; glued along {}", glued.join(", "))
        }
    );
    for &c in &p.children {
        part_text(out, d, c, depth + 1);
    }
}

/// One panel per part, in part order.
fn panels(d: &Decomposition) -> Vec<GraphPanel> {
    d.parts
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let g = p.graph();
            let labels = if p.faces.len() <= MAX_LABELLED_FACES {
                p.faces.iter().map(usize::to_string).collect()
            } else {
                Vec::new()
            };
            let mut dashed = vec![false; p.real_arcs.len()];
            dashed.resize(g.arc_count(), true);
            let mut title = format!(
                "part {i}: {:?}, {}",
                p.kind,
                plural(p.faces.len(), "face", "faces")
            );
            if d.shells.len() > 1 {
                let _ = write!(title, ", shell {}", p.shell);
            }
            if d.blocks.len() > 1 {
                let _ = write!(title, ", block {}", p.block);
            }
            if !p.virtual_arcs.is_empty() {
                let others: Vec<String> =
                    p.virtual_arcs.iter().map(|v| v.other.to_string()).collect();
                let _ = write!(title, ", glued to {}", others.join(" "));
            }
            if !p.planar {
                title.push_str(", not planar");
            }
            GraphPanel {
                picture: GraphPicture {
                    positions: positions(p, &g),
                    arcs: g.arcs().iter().map(|a| a.ends).collect(),
                    labels,
                },
                dashed,
                title,
            }
        })
        .collect()
}

/// Where the nodes of a part's graph go: Tutte's drawing for a 3-connected planar part (of its real arcs alone
/// when the virtual arcs make it non-planar, if that is polyhedral), a regular polygon for a cycle, the two faces
/// of a bond side by side, and a circle otherwise.
fn positions(p: &Part, g: &Graph) -> Vec<[f64; 2]> {
    let n = p.faces.len();
    match p.kind {
        SpqrKind::P if n == 2 => return vec![[-1.0, 0.0], [1.0, 0.0]],
        SpqrKind::S => return on_circle(&cycle_order(g)),
        _ => {}
    }
    if let Ok(drawing) = steinitz_graph::drawing::tutte_drawing(g) {
        return drawing.positions;
    }
    let real = Graph::from_arcs(
        n,
        g.arcs()[..p.real_arcs.len()]
            .iter()
            .map(|a| (a.ends[0], a.ends[1])),
    );
    if let Ok(drawing) = steinitz_graph::drawing::tutte_drawing(&real) {
        return drawing.positions;
    }
    on_circle(&(0..n).collect::<Vec<_>>())
}

/// The nodes of a cycle in their order around it (every node of degree 2); other graphs in node order.
fn cycle_order(g: &Graph) -> Vec<usize> {
    let n = g.node_count();
    if n < 3 || (0..n).any(|v| g.degree(v) != 2) {
        return (0..n).collect();
    }
    let mut order = vec![0];
    let mut prev = usize::MAX;
    while order.len() < n {
        let at = *order.last().unwrap_or(&0);
        let Some(next) = g.neighbours(at).find(|&w| w != prev && !order.contains(&w)) else {
            return (0..n).collect();
        };
        prev = at;
        order.push(next);
    }
    order
}

/// Positions putting the nodes `order` evenly around the unit circle, counter-clockwise from the top.
fn on_circle(order: &[usize]) -> Vec<[f64; 2]> {
    let n = order.len();
    let mut out = vec![[0.0, 0.0]; n];
    for (k, &v) in order.iter().enumerate() {
        let t = std::f64::consts::FRAC_PI_2 + std::f64::consts::TAU * k as f64 / n as f64;
        out[v] = [t.cos(), t.sin()];
    }
    out
}

/// The picture's size (square panels in the grid) and title.
fn picture_view(d: &Decomposition, name: &str, count: usize) -> Result<View> {
    let (cols, rows) = steinitz_render::graph_panel_grid(count);
    let limit = *crate::args::PICTURE_SIDES.end() as usize;
    // about a tenth of the picture goes to margins and the title band
    let side = PANEL_SIDE.min(limit * 9 / 10 / cols.max(rows));
    if side < MIN_PANEL_SIDE {
        bail!(
            "{name}: {count} parts are too many to draw in one picture of at most {limit}x{limit} pixels"
        );
    }
    let width = (cols * side * 10 / 9).clamp(480, limit);
    let height = (rows * side * 10 / 9 + 60).clamp(320, limit);
    let mut title = format!(
        "{name}: {} ({})",
        plural(d.parts.len(), "part", "parts"),
        kind_counts(d)
    );
    if !d.articulation_faces.is_empty() {
        let _ = write!(
            title,
            ", articulation {} {}",
            if d.articulation_faces.len() == 1 {
                "face"
            } else {
                "faces"
            },
            face_list(&d.articulation_faces)
        );
    }
    if !d.separation_pairs.is_empty() {
        let pairs: Vec<String> = d
            .separation_pairs
            .iter()
            .map(|[a, b]| format!("{{{a}, {b}}}"))
            .collect();
        let _ = write!(
            title,
            ", separation {} {}",
            if pairs.len() == 1 { "pair" } else { "pairs" },
            pairs.join(" ")
        );
    }
    Ok(View {
        width: width as u32,
        height: height as u32,
        title: Some(title),
        ..View::default()
    })
}
