//! `steinitz simulate tactile`: the tactile image of an indexed model resting in one of its poses
//! (`docs/recognition.md`, "Recognition by touch").

use anyhow::{anyhow, bail, Context, Result};
use std::path::PathBuf;
use std::process::ExitCode;
use steinitz_pose::Index;
use steinitz_recognize::tactile_candidate;
use steinitz_tactile::{simulate, write_image, NoiseModel, Sensor, SimulationOptions};

/// What to simulate.
#[derive(clap::Subcommand, Debug)]
pub enum SimulateCommand {
    /// Writes the tactile image (16-bit PNG of raw counts and its JSON sidecar, docs/tactile.md) of a model of an
    /// index lying on the pad in one of its stable poses, placed at (x, y, θ): rest point q goes to R(θ)·q + (x, y).
    Tactile(TactileArgs),
}

/// The options of `steinitz simulate tactile`.
#[derive(clap::Args, Debug)]
pub struct TactileArgs {
    /// The index file (`steinitz index`).
    #[arg(long)]
    index: PathBuf,
    /// The model's name in the index (its file's stem).
    #[arg(long, value_name = "NAME")]
    object: String,
    /// The pose: its position (from 0) in the model's `poses` list in the index.
    #[arg(long, value_name = "K")]
    pose: usize,
    /// Where the centre of pressure goes on the pad, x in mm (the pad frame: origin at a corner).
    #[arg(long, value_name = "MM", value_parser = finite, allow_hyphen_values = true)]
    x: f64,
    /// Where the centre of pressure goes on the pad, y in mm.
    #[arg(long, value_name = "MM", value_parser = finite, allow_hyphen_values = true)]
    y: f64,
    /// The turn of the rest frame about the vertical, degrees counter-clockwise.
    #[arg(long, value_name = "DEG", value_parser = finite, allow_hyphen_values = true)]
    theta: f64,
    /// The image to write (.png; the sidecar goes beside it as .json), both atomically.
    #[arg(short, long)]
    output: PathBuf,
    /// The pad: `lord` (10 × 16 at 1.8 mm) or `large` (64 × 64 at 2 mm).
    #[arg(long, default_value = "large", value_parser = ["lord", "large"])]
    sensor: String,
    /// The pad's imperfections: `none`, `low`, `realistic` or `high`.
    #[arg(long, default_value = "none", value_parser = ["none", "low", "realistic", "high"])]
    noise: String,
    /// The seed of every random draw (the same seed gives the same image).
    #[arg(long, default_value_t = 0)]
    seed: u64,
}

/// A finite number.
fn finite(s: &str) -> Result<f64, String> {
    match s.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err("must be a finite number".into()),
    }
}

/// Runs `steinitz simulate`.
pub fn run(command: &SimulateCommand) -> Result<ExitCode> {
    match command {
        SimulateCommand::Tactile(args) => tactile(args),
    }
}

fn tactile(args: &TactileArgs) -> Result<ExitCode> {
    let is_png = args
        .output
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if !is_png {
        bail!(
            "{}: a tactile image is written as .png (with its .json sidecar)",
            args.output.display()
        );
    }
    steinitz_files::check_output_file(&args.output)?;
    let index = Index::read(&args.index)?;
    let model = index
        .models
        .iter()
        .find(|m| m.name == args.object)
        .ok_or_else(|| {
            anyhow!(
                "{}: no model named {:?} (the index has {})",
                args.index.display(),
                args.object,
                index
                    .models
                    .iter()
                    .map(|m| m.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            )
        })?;
    let pose = model.poses.get(args.pose).ok_or_else(|| {
        anyhow!(
            "{}: model {} has {} poses (0 to {}), not pose {}",
            args.index.display(),
            model.name,
            model.poses.len(),
            model.poses.len().saturating_sub(1),
            args.pose
        )
    })?;
    let sensor = Sensor::preset(&args.sensor).expect("clap checked the sensor");
    let noise = NoiseModel::preset(&args.noise).expect("clap checked the noise");
    let contact = tactile_candidate(model, pose).placed(args.x, args.y, args.theta.to_radians());
    let options = SimulationOptions {
        noise,
        seed: args.seed,
        ..SimulationOptions::default()
    };
    let sim = simulate(&sensor, &contact, &options)
        .with_context(|| format!("{} pose {}", model.name, args.pose))?;
    write_image(&args.output, &sim.image)?;
    println!(
        "{}: {} pose {} at ({}, {}) mm, {}°, {:.4} N on the {} pad",
        args.output.display(),
        model.name,
        args.pose,
        args.x,
        args.y,
        args.theta,
        contact.weight_n,
        args.sensor
    );
    Ok(ExitCode::SUCCESS)
}
