//! `steinitz`: polyhedra by their face planes, from the command line.
//!
//! A thin layer over the library crates: it parses arguments, calls them,
//! prints reports and sets the exit code (0 success; 1 a negative answer of
//! `equal`/`congruent` or a failed check; 2 an error).

mod args;
mod commands;
mod outputs;
mod pictures;

use clap::{Parser, Subcommand};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "steinitz",
    version,
    about = "Exact polyhedra: solids, spherical dual representations, pictures"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

/// Options shared by every command that reads a mesh.
#[derive(clap::Args, Clone, Debug, Default)]
pub struct InputOptions {
    /// Grid step for coordinates that are not short decimals: an exact
    /// number greater than 0, like 0.001 or 1/1024 (default: chosen from
    /// the bounding box, 26 bits).
    #[arg(long, value_name = "STEP", value_parser = args::positive_number, allow_hyphen_values = true)]
    grid: Option<String>,
    /// Keep adjacent coplanar faces apart instead of merging them.
    #[arg(long)]
    no_merge: bool,
    /// Refuse meshes that need repair (edges of more than two faces, vertices
    /// where shells touch, zero-area or duplicate faces) instead of repairing them.
    #[arg(long)]
    strict: bool,
}

#[derive(Subcommand)]
enum Command {
    /// Runs the demo on built-in example data: report, SDR/ASDR, rebuild, pictures.
    Demo {
        /// Output folder (created if missing); its seven files are written all or none.
        #[arg(long, default_value = "out/demo")]
        out: PathBuf,
    },
    /// Reports a solid: counts, genus per shell, exact volume and centroid, what was snapped or merged.
    Info {
        /// Mesh (.off .obj .stl .ply), native .json or .asdr.json file.
        file: PathBuf,
        /// Print one JSON object instead of text.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        input: InputOptions,
    },
    /// Converts between formats (.off .obj .stl .ply .glb .json .asdr.json .sdr.json).
    Convert {
        /// Input file.
        input: PathBuf,
        /// Output file; its extension chooses the format (.off .obj .stl .ply
        /// .glb .json .asdr.json .sdr.json).
        output: PathBuf,
        #[command(flatten)]
        opts: InputOptions,
    },
    /// Writes the spherical dual representation (SDR), or with --augmented the ASDR.
    Dual {
        /// Input solid.
        input: PathBuf,
        /// Output: .sdr.json (the SDR), .asdr.json (the ASDR) or .json (the
        /// SDR, or the ASDR with --augmented).
        #[arg(short, long)]
        output: PathBuf,
        /// Write the augmented SDR (vertex colours), from which the solid can be rebuilt.
        #[arg(long)]
        augmented: bool,
        /// Frame origin x,y,z (exact numbers; default: the vertex centroid, moved off any face plane).
        #[arg(long, value_name = "X,Y,Z", value_parser = args::exact_vector, allow_hyphen_values = true)]
        origin: Option<String>,
        #[command(flatten)]
        opts: InputOptions,
    },
    /// Rebuilds the solid from an ASDR file, or from an SDR file alone (face planes and face graph), exactly. From an
    /// SDR, says how many solids have it; with several, writes the first in canonical order (docs/reconstruction.md).
    Rebuild {
        /// The .asdr.json or .sdr.json file.
        input: PathBuf,
        /// Output solid file (.off .obj .stl .ply .glb .json .asdr.json .sdr.json).
        #[arg(short, long)]
        output: PathBuf,
        /// For an SDR: `thesis` (the face graph's embedding, else each face from its face subgraph; does not count),
        /// `solver` (the exact search, which proves the number of solids) or `auto` (the thesis' methods, then the
        /// search for the count; the search alone where the thesis cannot decide).
        #[arg(long, default_value = "auto", value_parser = ["thesis", "solver", "auto"])]
        method: String,
        /// Also write every solution into this folder, as `solution_001` … with the output's extension.
        #[arg(long, value_name = "DIR")]
        all: Option<PathBuf>,
        /// Print one JSON object: `method`, `solutions`, `solutions_capped`, `seconds`.
        #[arg(long)]
        json: bool,
    },
    /// Exact union, intersection or difference (the first minus all the others) of solids, in one pass. An empty
    /// result is reported, writes nothing and exits with 1.
    Boolean {
        /// union, intersection or difference.
        #[arg(value_enum)]
        op: commands::boolean::OpName,
        /// The input solids (two or more).
        #[arg(required = true, num_args = 2..)]
        inputs: Vec<PathBuf>,
        /// Output file (.off .obj .stl .ply .glb .json .asdr.json .sdr.json).
        #[arg(short, long)]
        output: PathBuf,
        /// Print one JSON object: `vertices`, `faces`, `shells`, `genus`, `volume` (exact), `valid`, `seconds`,
        /// `warnings`, ….
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        opts: InputOptions,
    },
    /// Decides whether two files describe the same solid in the same frame.
    Equal {
        /// First file.
        a: PathBuf,
        /// Second file.
        b: PathBuf,
        #[command(flatten)]
        opts: InputOptions,
    },
    /// Decides whether two solids are the same up to a rigid motion, and reports it.
    Congruent {
        /// First file.
        a: PathBuf,
        /// Second file.
        b: PathBuf,
        /// Also accept mirror images (improper motions).
        #[arg(long)]
        mirror: bool,
        #[command(flatten)]
        opts: InputOptions,
    },
    /// Moves, turns or scales a solid exactly.
    ///
    /// The solid moves in a fixed frame: its coordinates are mapped (scale
    /// about the origin, then rotate about the origin, then translate), the
    /// coordinate system stays. An SDR or ASDR input written as an SDR, or an
    /// ASDR written as an ASDR, is moved from its dual points in its own
    /// frame (the origin keeps its coordinates), with no rebuild, so any SDR
    /// the format holds can be moved; a motion that puts a face plane
    /// through that origin is refused, naming the face. Other outputs
    /// rebuild the solid first and choose their frame as `dual` does.
    Transform {
        /// Input solid (a mesh, .json, .asdr.json or .sdr.json).
        input: PathBuf,
        /// Output file (.off .obj .stl .ply .glb .json .asdr.json .sdr.json).
        #[arg(short, long)]
        output: PathBuf,
        #[command(flatten)]
        steps: commands::transform::Steps,
        #[command(flatten)]
        opts: InputOptions,
    },
    /// Writes an exact primitive solid.
    Primitive {
        #[command(subcommand)]
        kind: commands::primitive::PrimitiveKind,
    },
    /// Draws a solid (PNG or SVG), optionally beside its dual spherical image.
    Render {
        /// Input solid.
        input: PathBuf,
        /// Output .png or .svg.
        #[arg(short, long)]
        output: PathBuf,
        #[command(flatten)]
        args: commands::render::RenderArgs,
        #[command(flatten)]
        opts: InputOptions,
    },
    /// Realizes a genus-0 solid's vertex graph as a convex polyhedron, with an exact certificate.
    Realize {
        /// Input: a mesh (.off .obj .stl .ply), or a graph file (edge list,
        /// plantri ASCII, graph6) holding a polyhedral graph. A mesh is
        /// loaded as a solid and the graph of its merged faces is realized
        /// (vertex numbers are then the solid's); the file's own faces are
        /// realized, with its vertex numbers, when nothing was merged, with
        /// --no-merge, or when the merged faces cannot be realized (the
        /// report says which). Vertex numbers of graph files are kept.
        input: PathBuf,
        /// Output: a mesh file (.off .obj .stl .ply .glb), or .json
        /// (.asdr.json, .sdr.json) for the exact solid.
        #[arg(short, long)]
        output: PathBuf,
        /// shapiro-tal (triangulations, polygons fan-triangulated; the
        /// default for meshes and for graphs whose faces are all triangles)
        /// or tutte-lift (any polyhedral graph, faces kept; the default for
        /// other graphs).
        #[arg(long, value_parser = args::method)]
        method: Option<steinitz_realize::Method>,
        /// For a graph file with several graphs: which one (1 = the first, up to the number of graphs).
        #[arg(long, value_parser = args::position, allow_negative_numbers = true)]
        graph: Option<usize>,
        /// Print the report as one JSON object.
        #[arg(long)]
        json: bool,
        /// Write the result even when it is not certified.
        #[arg(long)]
        allow_uncertified: bool,
        #[command(flatten)]
        opts: InputOptions,
    },
    /// Morphs one genus-0 solid into another through their convex realizations.
    Morph {
        /// Start solid.
        a: PathBuf,
        /// End solid.
        b: PathBuf,
        /// Output .glb: the merged mesh at A with B as a morph target. All
        /// outputs of a morph are written together or none is.
        #[arg(short, long)]
        output: PathBuf,
        #[command(flatten)]
        args: commands::realize::MorphArgs,
    },
    /// Evaluates a CSG tree (an OpenSCAD .scad program or a .csg.json tree) exactly and writes the solid.
    Csg {
        /// The tree: a .scad file (docs/openscad.md) or a .csg.json file (docs/formats.md).
        input: PathBuf,
        /// Output solid; its extension chooses the format.
        #[arg(short, long)]
        output: PathBuf,
        /// Print the report as one JSON object.
        #[arg(long)]
        json: bool,
        /// For a .scad file: set a top-level variable, as OpenSCAD's -D does (VALUE is an OpenSCAD expression).
        #[arg(short = 'D', value_name = "NAME=VALUE")]
        define: Vec<String>,
        #[command(flatten)]
        opts: InputOptions,
    },
    /// Writes the exact convex hull of the vertices of one or more solids.
    Hull {
        /// Input solids.
        #[arg(required = true)]
        inputs: Vec<PathBuf>,
        /// Output solid; its extension chooses the format.
        #[arg(short, long)]
        output: PathBuf,
        /// Print the report as one JSON object.
        #[arg(long)]
        json: bool,
        #[command(flatten)]
        opts: InputOptions,
    },
    /// Splices a solid's face graph into combinatorially convex parts: blocks at the articulation faces, and in
    /// each block its SPQR tree (S: a cycle of faces, P: two faces sharing several edges, R: 3-connected).
    Decompose {
        /// Mesh (.off .obj .stl .ply), native .json, .asdr.json or .sdr.json file (an SDR's face graph is the
        /// file's own; nothing is rebuilt).
        input: PathBuf,
        /// Print one JSON object instead of the tree.
        #[arg(long)]
        json: bool,
        /// Also draw the parts, one panel each (virtual arcs dashed), into this .png or .svg.
        #[arg(short, long, value_name = "PICTURE")]
        output: Option<PathBuf>,
        #[command(flatten)]
        opts: InputOptions,
    },
    /// Indexes solids for recognition: exact mass properties and every stable resting pose with its probability,
    /// margin, footprint, rest frame and symmetry, written as one index file (docs/recognition.md).
    Index(commands::index::IndexArgs),
    /// Simulates sensors: the tactile image of an indexed model in one of its poses (docs/recognition.md).
    Simulate {
        #[command(subcommand)]
        command: commands::simulate::SimulateCommand,
    },
    /// Recognizes by touch which indexed model lies on the tactile pad, in which pose and where
    /// (docs/recognition.md).
    Recognize(commands::recognize::RecognizeArgs),
    /// Planar graph tools.
    Graph {
        #[command(subcommand)]
        command: commands::graph::GraphCommand,
    },
}

/// Lets `steinitz ... | head` end quietly, as command-line tools do, instead
/// of failing on the closed pipe.
fn restore_default_sigpipe() {
    #[cfg(unix)]
    // SAFETY: setting a signal disposition to its default at start-up, before any threads exist.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}

fn main() -> ExitCode {
    restore_default_sigpipe();
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Demo { out } => commands::demo::run(&out),
        Command::Info { file, json, input } => commands::info::run(&file, json, &input),
        Command::Convert {
            input,
            output,
            opts,
        } => commands::convert::run(&input, &output, &opts),
        Command::Dual {
            input,
            output,
            augmented,
            origin,
            opts,
        } => commands::dual::run(&input, &output, augmented, origin.as_deref(), &opts),
        Command::Rebuild {
            input,
            output,
            method,
            all,
            json,
        } => commands::dual::rebuild(&input, &output, &method, all.as_deref(), json),
        Command::Boolean {
            op,
            inputs,
            output,
            json,
            opts,
        } => commands::boolean::run(op, &inputs, &output, json, &opts),
        Command::Equal { a, b, opts } => commands::compare::equal(&a, &b, &opts),
        Command::Congruent { a, b, mirror, opts } => {
            commands::compare::congruent(&a, &b, mirror, &opts)
        }
        Command::Transform {
            input,
            output,
            steps,
            opts,
        } => commands::transform::run(&input, &output, steps, &opts),
        Command::Primitive { kind } => commands::primitive::run(kind),
        Command::Render {
            input,
            output,
            args,
            opts,
        } => commands::render::run(&input, &output, args, &opts),
        Command::Graph { command } => commands::graph::run(command),
        Command::Index(args) => commands::index::run(&args),
        Command::Simulate { command } => commands::simulate::run(&command),
        Command::Recognize(args) => commands::recognize::run(&args),
        Command::Csg {
            input,
            output,
            json,
            define,
            opts,
        } => commands::csg::run_csg(&input, &output, json, &define, &opts),
        Command::Hull {
            inputs,
            output,
            json,
            opts,
        } => commands::csg::run_hull(&inputs, &output, json, &opts),
        Command::Decompose {
            input,
            json,
            output,
            opts,
        } => commands::decompose::run(&input, json, output.as_deref(), &opts),
        Command::Realize {
            input,
            output,
            method,
            graph,
            json,
            allow_uncertified,
            opts,
        } => commands::realize::run(
            &input,
            &output,
            &commands::realize::RealizeChoices {
                method,
                graph,
                json,
                allow_uncertified,
            },
            &opts,
        ),
        Command::Morph { a, b, output, args } => commands::realize::morph(&a, &b, &output, args),
    };
    match result {
        Ok(code) => code,
        Err(e) => {
            eprintln!("error: {}", describe(&e));
            ExitCode::from(2)
        }
    }
}

/// The error and its causes, joined by `: `, leaving out every cause whose
/// text the message already carries: most errors of the workspace name
/// their source in their own message, so the plain chain would repeat it.
fn describe(e: &anyhow::Error) -> String {
    let mut message = e.to_string();
    for cause in e.chain().skip(1) {
        let text = cause.to_string();
        if !message.contains(&text) {
            message.push_str(": ");
            message.push_str(&text);
        }
    }
    message
}
