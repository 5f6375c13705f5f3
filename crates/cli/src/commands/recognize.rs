//! `steinitz recognize`: which model of an index lies on the tactile pad, in which pose and where
//! (`docs/recognition.md`, "Recognition by touch").

use anyhow::{anyhow, Result};
use std::path::PathBuf;
use std::process::ExitCode;
use steinitz_pose::Index;
use steinitz_recognize::{recognize_touch, RecognizeOptions};
use steinitz_tactile::files::read_image_with;

/// The options of `steinitz recognize`.
#[derive(clap::Args, Debug)]
pub struct RecognizeArgs {
    /// The index file (`steinitz index`).
    #[arg(long)]
    index: PathBuf,
    /// The tactile image: a 16-bit grayscale PNG of raw counts (docs/tactile.md).
    #[arg(long, value_name = "T.png")]
    tactile: PathBuf,
    /// The image's JSON sidecar (the sensor and the force plate's reading).
    #[arg(long, value_name = "T.json")]
    sensor: PathBuf,
    /// How many candidates to print, best first.
    #[arg(long, value_name = "K", default_value_t = 5, value_parser = clap::value_parser!(u64).range(1..=1000))]
    top: u64,
    /// Print one JSON object instead of a table.
    #[arg(long)]
    json: bool,
}

/// Runs `steinitz recognize`: exit 0 with at least one candidate, 1 when no candidate could be placed, 2 on an
/// error (an unreadable file, an image that cannot be analysed, an empty pad).
pub fn run(args: &RecognizeArgs) -> Result<ExitCode> {
    let index = Index::read(&args.index)?;
    let image = read_image_with(&args.tactile, &args.sensor)?;
    let found = recognize_touch(&index, &image, None, &RecognizeOptions::default())
        .map_err(|e| anyhow!("{}: {e}", args.tactile.display()))?;
    let top = usize::try_from(args.top).unwrap_or(usize::MAX);
    let shown = &found.candidates[..found.candidates.len().min(top)];
    if args.json {
        let candidates: Vec<serde_json::Value> = shown
            .iter()
            .map(|c| {
                serde_json::json!({
                    "object": c.name,
                    "pose": c.pose,
                    "rotation": c.motion.rotation,
                    "translation_mm": c.motion.translation,
                    "score": c.score,
                    "confidence": c.confidence,
                })
            })
            .collect();
        let report = serde_json::json!({
            "candidates": candidates,
            "flags": found.flags,
            "force_n": found.force_n,
            "poses": found.poses,
            "short_listed": found.short_listed,
        });
        println!("{report}");
    } else {
        println!(
            "{}: {:.4} N; {} of {} poses short-listed{}",
            args.tactile.display(),
            found.force_n,
            found.short_listed,
            found.poses,
            if found.flags.is_empty() {
                String::new()
            } else {
                format!(
                    "; flags: {}",
                    found
                        .flags
                        .iter()
                        .map(|f| serde_json::to_value(f)
                            .ok()
                            .and_then(|v| v.as_str().map(String::from))
                            .unwrap_or_default())
                        .collect::<Vec<_>>()
                        .join(", ")
                )
            }
        );
        println!(
            "{:>4}  {:<32} {:>5} {:>9} {:>9} {:>8} {:>7} {:>10}",
            "rank", "object", "pose", "x mm", "y mm", "θ deg", "score", "confidence"
        );
        for (k, c) in shown.iter().enumerate() {
            println!(
                "{:>4}  {:<32} {:>5} {:>9.3} {:>9.3} {:>8.3} {:>7.4} {:>10.4}",
                k + 1,
                c.name,
                c.pose,
                c.placement.x_mm,
                c.placement.y_mm,
                c.placement.theta_rad.to_degrees(),
                c.score,
                c.confidence
            );
        }
    }
    Ok(if found.candidates.is_empty() {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}
