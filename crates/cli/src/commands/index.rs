//! `steinitz index`: the model library of resting poses (`docs/recognition.md`).

use crate::InputOptions;
use anyhow::{bail, Context, Result};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use steinitz_exact::number::parse_rational;
use steinitz_pose::{index_solid, Index, Options};

/// The file endings `index` takes from a folder (ASCII case ignored).
const SOLID_ENDINGS: &[&str] = &[".off", ".obj", ".stl", ".ply", ".json"];

/// The options of `steinitz index`.
#[derive(clap::Args, Debug)]
pub struct IndexArgs {
    /// Solid files, and folders whose solid files (.off .obj .stl .ply .json, not .csg.json) are all indexed
    /// (not descending into subfolders).
    #[arg(required = true)]
    inputs: Vec<PathBuf>,
    /// The index file to write (JSON, docs/formats.md), atomically.
    #[arg(short, long)]
    output: PathBuf,
    /// Density in g/cm³ (an exact number; model units are millimetres).
    #[arg(long, value_name = "G_PER_CM3", default_value = "1", value_parser = crate::args::positive_number)]
    density: String,
    /// Poses whose stability margin over the centroid's height is below this are flagged marginal.
    #[arg(long, value_name = "REL", default_value_t = steinitz_pose::DEFAULT_MIN_MARGIN, value_parser = min_margin)]
    min_margin: f64,
    /// Print the summary as one JSON object.
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    opts: InputOptions,
}

/// A minimum margin: a finite number, at least 0.
fn min_margin(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(x) if x.is_finite() && x >= 0.0 => Ok(x),
        Ok(_) => Err("must be a finite number, at least 0".into()),
        Err(_) => Err("not a number".into()),
    }
}

/// Whether a file found in a folder is one `index` reads.
fn is_solid_file(path: &Path) -> bool {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_ascii_lowercase())
        .unwrap_or_default();
    !name.ends_with(".csg.json") && SOLID_ENDINGS.iter().any(|e| name.ends_with(e))
}

/// The files to index: each given file, and the solid files of each given folder, sorted.
fn collect(inputs: &[PathBuf]) -> Result<Vec<PathBuf>> {
    let mut files = Vec::new();
    for input in inputs {
        if input.is_dir() {
            let mut found: Vec<PathBuf> = std::fs::read_dir(input)
                .with_context(|| format!("{}: cannot list the folder", input.display()))?
                .filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.is_file() && is_solid_file(p))
                .collect();
            found.sort();
            files.extend(found);
        } else {
            files.push(input.clone());
        }
    }
    Ok(files)
}

/// The model name of a file: its name without the solid ending.
fn model_name(path: &Path) -> String {
    let name = path
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_default();
    let lower = name.to_ascii_lowercase();
    for ending in [".asdr.json", ".sdr.json"].iter().chain(SOLID_ENDINGS) {
        if lower.len() > ending.len() && lower.ends_with(ending) {
            return name[..name.len() - ending.len()].to_string();
        }
    }
    path.file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or(name)
}

/// Runs `steinitz index`: exit 0 when every file was indexed, 1 when some
/// were skipped (the index holds the others), 2 on an error.
pub fn run(args: &IndexArgs) -> Result<ExitCode> {
    steinitz_files::check_output_file(&args.output)?;
    let density = parse_rational(&args.density).context("the density")?;
    let options = Options {
        density,
        min_margin: args.min_margin,
    };
    let files = collect(&args.inputs)?;
    if files.is_empty() {
        bail!("no solid files found in the given folders");
    }
    let bar = if std::io::stderr().is_terminal() {
        indicatif::ProgressBar::new(files.len() as u64)
    } else {
        indicatif::ProgressBar::hidden()
    };
    let mut index = Index::new(args.min_margin);
    let mut skipped: Vec<(String, String)> = Vec::new();
    for path in &files {
        bar.set_message(path.display().to_string());
        let model = super::load(path, &args.opts)
            .map_err(|e| super::in_file(path, &e).to_string())
            .and_then(|loaded| {
                index_solid(
                    &model_name(path),
                    &path.display().to_string(),
                    &loaded.solid,
                    &options,
                )
                .map_err(|e| format!("{}: {e}", path.display()))
            });
        match model {
            Ok(m) => index.models.push(m),
            Err(reason) => {
                bar.suspend(|| eprintln!("warning: skipped {reason}"));
                skipped.push((path.display().to_string(), reason));
            }
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    if index.models.is_empty() {
        bail!("no file could be indexed ({} skipped)", skipped.len());
    }
    steinitz_files::write_text(&args.output, &index.to_json())?;
    let poses: usize = index.models.iter().map(|m| m.poses.len()).sum();
    let marginal: usize = index
        .models
        .iter()
        .flat_map(|m| &m.poses)
        .filter(|p| p.marginal)
        .count();
    if args.json {
        let report = serde_json::json!({
            "output": args.output.display().to_string(),
            "models": index.models.len(),
            "poses": poses,
            "marginal": marginal,
            "skipped": skipped
                .iter()
                .map(|(file, reason)| serde_json::json!({"file": file, "reason": reason}))
                .collect::<Vec<_>>(),
        });
        println!("{report}");
    } else {
        println!(
            "{}: {} models, {} poses ({} marginal){}",
            args.output.display(),
            index.models.len(),
            poses,
            marginal,
            if skipped.is_empty() {
                String::new()
            } else {
                format!("; {} files skipped", skipped.len())
            }
        );
    }
    Ok(if skipped.is_empty() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
