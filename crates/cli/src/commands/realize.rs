//! `steinitz realize` and `steinitz morph`.

use anyhow::{anyhow, bail, Result};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use steinitz_realize::{Method, Realization};

/// Realizes what `input` holds: the surface of a mesh file, or the graph
/// `graph` (1-based; needed when there are several) of a graph file (edge
/// list, plantri ASCII — whose rotation system is kept — or graph6). The
/// outer error is about choosing; the inner one is the realization's own.
fn realize_input(
    input: &Path,
    method: Option<&str>,
    graph: Option<usize>,
) -> Result<Result<Realization, steinitz_realize::RealizeError>> {
    let method: Option<Method> = method.map(str::parse).transpose()?;
    if steinitz_io::Format::from_path(input).is_some() {
        if graph.is_some() {
            bail!(
                "{}: --graph applies to graph files, not meshes",
                input.display()
            );
        }
        let method = method.unwrap_or(Method::ShapiroTal);
        let mesh = steinitz_files::read_mesh(input)?;
        return Ok(steinitz_realize::realize_mesh(
            &mesh,
            &input.display().to_string(),
            method,
        ));
    }
    let record = super::graph::chosen_graph(input, graph)?;
    let g = &record.graph;
    // a polyhedral graph is a triangulation exactly when m = 3n - 6
    let triangulation = g.node_count() >= 4 && g.arc_count() == 3 * g.node_count() - 6;
    let method = method.unwrap_or(if triangulation {
        Method::ShapiroTal
    } else {
        Method::TutteLift
    });
    Ok(
        steinitz_realize::realize_polyhedral_graph(g, record.embedding.as_ref(), method).map_err(
            |e| steinitz_realize::RealizeError::InFile {
                path: format!("{}:{}", input.display(), record.line),
                source: Box::new(e),
            },
        ),
    )
}

/// Prints the text report of a realization of `input` that took `elapsed`.
fn print_report(input: &Path, r: &Realization, elapsed: std::time::Duration) {
    println!(
        "{}: {} vertices, {} faces realized by {} in {:.3} s",
        input.display(),
        r.positions.len(),
        r.faces.len(),
        r.method,
        elapsed.as_secs_f64()
    );
    println!(
        "  certificate: {} (strictly convex edges: {}, every vertex beneath every other face plane: {}, same graph and labels: {})",
        if r.certificate.certified { "CERTIFIED" } else { "NOT certified" },
        r.certificate.strictly_convex_edges,
        r.certificate.vertices_beneath,
        r.certificate.same_graph
    );
    println!(
        "  conditioning: min margin {:.3e} of the diameter; coordinates up to {} bits",
        r.min_margin, r.max_bits
    );
    for d in &r.certificate.details {
        println!("  {d}");
    }
}

/// Writes the realization of `input` to `output`: exact coordinates for
/// `.json`, else a mesh in the format the extension names (fan-triangulated
/// for triangle-only formats).
fn write_realization(output: &Path, input: &Path, r: &Realization) -> Result<()> {
    let certified = r.certificate.certified;
    let is_json = output
        .extension()
        .and_then(|e| e.to_str())
        .map(|e| e.eq_ignore_ascii_case("json"))
        == Some(true);
    if is_json {
        steinitz_files::save(output, &r.to_solid()?, None)?;
        return Ok(());
    }
    let format = steinitz_io::Format::from_path(output)
        .ok_or_else(|| anyhow!("{}: unknown output format", output.display()))?;
    let positions = r.positions_f64();
    let faces: Vec<Vec<u32>> = if format.triangles_only() {
        r.faces
            .iter()
            .flat_map(|f| {
                (1..f.len() - 1).map(move |k| vec![f[0] as u32, f[k] as u32, f[k + 1] as u32])
            })
            .collect()
    } else {
        r.faces
            .iter()
            .map(|f| f.iter().map(|&v| v as u32).collect())
            .collect()
    };
    let comment = format!(
        "convex realization of {} by {} ({})",
        input.display(),
        r.method,
        if certified {
            "certified"
        } else {
            "NOT certified"
        }
    );
    steinitz_io::write_mesh(
        output,
        &steinitz_io::MeshOut {
            positions: &positions,
            faces: &faces,
            comment: Some(&comment),
        },
        format,
    )?;
    Ok(())
}

/// Runs `realize`: exit 0 when certified (or written with --allow-uncertified), 1 when not certified.
pub fn run(
    input: &Path,
    output: &Path,
    method: Option<&str>,
    graph: Option<usize>,
    json: bool,
    allow_uncertified: bool,
) -> Result<ExitCode> {
    let t = std::time::Instant::now();
    let r = match realize_input(input, method, graph)? {
        Ok(r) => r,
        Err(e) => match e.into_uncertified() {
            Ok((details, r)) => {
                eprintln!(
                    "warning: {}: the result is NOT certified: {details}",
                    input.display()
                );
                r
            }
            Err(e) => return Err(e.into()),
        },
    };
    let elapsed = t.elapsed();
    let certified = r.certificate.certified;
    if json {
        let mut v = r.report_json();
        v["seconds"] = serde_json::json!(elapsed.as_secs_f64());
        v["file"] = serde_json::json!(input.display().to_string());
        println!("{}", serde_json::to_string(&v)?);
    } else {
        print_report(input, &r, elapsed);
    }
    if !certified && !allow_uncertified {
        eprintln!(
            "not writing {}: the result is not certified (--allow-uncertified writes it anyway)",
            output.display()
        );
        return Ok(ExitCode::from(1));
    }
    write_realization(output, input, &r)?;
    eprintln!("wrote {}", output.display());
    Ok(if certified {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}

/// Options of `morph`.
#[derive(clap::Args)]
pub struct MorphArgs {
    /// Number of frames for the frame files and pictures.
    #[arg(long, default_value_t = 9)]
    pub frames: usize,
    /// Write OFF frames into this folder.
    #[arg(long)]
    pub frames_dir: Option<PathBuf>,
    /// Write an animated GIF.
    #[arg(long)]
    pub gif: Option<PathBuf>,
    /// Write a contact sheet PNG of the frames.
    #[arg(long)]
    pub sheet: Option<PathBuf>,
    /// Realization method.
    #[arg(long, default_value = "shapiro-tal")]
    pub method: String,
    /// Ease in and out (smoothstep) instead of linear timing.
    #[arg(long)]
    pub smooth: bool,
}

/// Runs `morph`.
pub fn morph(a: &Path, b: &Path, output: &Path, args: MorphArgs) -> Result<ExitCode> {
    let schedule = if args.smooth {
        steinitz_morph::Schedule::Smooth
    } else {
        steinitz_morph::Schedule::Linear
    };
    let opts = steinitz_morph::MorphOptions {
        frames: args.frames,
        schedule,
        method: args.method.parse()?,
    };
    opts.check()?;
    let (name_a, name_b) = (a.display().to_string(), b.display().to_string());
    let (mesh_a, mesh_b) = (steinitz_files::read_mesh(a)?, steinitz_files::read_mesh(b)?);
    let m = steinitz_morph::morph_meshes(
        steinitz_morph::NamedMesh {
            name: &name_a,
            mesh: &mesh_a,
        },
        steinitz_morph::NamedMesh {
            name: &name_b,
            mesh: &mesh_b,
        },
        &opts,
    )?;
    println!("{}", m.stats);
    m.write_glb(output)?;
    eprintln!(
        "wrote {} (merged mesh at A with B as a morph target)",
        output.display()
    );
    if let Some(dir) = &args.frames_dir {
        let files = m.write_frames(dir, args.frames, steinitz_io::Format::Off)?;
        eprintln!("wrote {} frames into {}", files.len(), dir.display());
    }
    let view = steinitz_render::View {
        width: 320,
        height: 320,
        hidden_edges: steinitz_render::HiddenEdges::Removed,
        ..Default::default()
    };
    if let Some(g) = &args.gif {
        m.write_gif(g, args.frames, &view)?;
        eprintln!("wrote {}", g.display());
    }
    if let Some(s) = &args.sheet {
        m.write_contact_sheet(s, args.frames, &view)?;
        eprintln!("wrote {}", s.display());
    }
    Ok(ExitCode::SUCCESS)
}
