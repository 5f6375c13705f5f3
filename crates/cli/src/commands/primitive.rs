//! `steinitz primitive`: exact parameterized solids.

use crate::args::{rational, vector};
use anyhow::Result;
use clap::Subcommand;
use std::path::PathBuf;
use std::process::ExitCode;
use steinitz_solid::primitives;

/// The primitives.
#[derive(Subcommand)]
pub enum PrimitiveKind {
    /// Axis-aligned box between two corners.
    Box {
        /// Minimum corner x,y,z.
        #[arg(long, default_value = "0,0,0")]
        min: String,
        /// Maximum corner x,y,z.
        #[arg(long, default_value = "1,1,1")]
        max: String,
        /// Output file.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Regular tetrahedron with vertices (±s, ±s, ±s).
    Tetrahedron {
        /// Half the cube size s.
        #[arg(long, default_value = "1")]
        size: String,
        /// Output file.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// n-sided prism (the thesis' cylinder).
    Prism {
        /// Number of sides.
        #[arg(long, default_value_t = 8)]
        sides: usize,
        /// Circumradius.
        #[arg(long, default_value = "1")]
        radius: String,
        /// Height.
        #[arg(long, default_value = "1")]
        height: String,
        /// Output file.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// n-sided pyramid (the thesis' cone).
    Pyramid {
        /// Number of sides.
        #[arg(long, default_value_t = 8)]
        sides: usize,
        /// Base circumradius.
        #[arg(long, default_value = "1")]
        radius: String,
        /// Height.
        #[arg(long, default_value = "1")]
        height: String,
        /// Output file.
        #[arg(short, long)]
        output: PathBuf,
    },
    /// Frustum of an n-sided pyramid.
    Frustum {
        /// Number of sides.
        #[arg(long, default_value_t = 8)]
        sides: usize,
        /// Bottom circumradius.
        #[arg(long, default_value = "1")]
        bottom: String,
        /// Top circumradius.
        #[arg(long, default_value = "1/2")]
        top: String,
        /// Height.
        #[arg(long, default_value = "1")]
        height: String,
        /// Output file.
        #[arg(short, long)]
        output: PathBuf,
    },
}

/// Runs `primitive`.
pub fn run(kind: PrimitiveKind) -> Result<ExitCode> {
    let (solid, output) = match kind {
        PrimitiveKind::Box { min, max, output } => {
            (primitives::cuboid(vector(&min)?, vector(&max)?)?, output)
        }
        PrimitiveKind::Tetrahedron { size, output } => {
            (primitives::tetrahedron(rational(&size)?)?, output)
        }
        PrimitiveKind::Prism {
            sides,
            radius,
            height,
            output,
        } => (
            primitives::prism(sides, rational(&radius)?, rational(&height)?)?,
            output,
        ),
        PrimitiveKind::Pyramid {
            sides,
            radius,
            height,
            output,
        } => (
            primitives::pyramid(sides, rational(&radius)?, rational(&height)?)?,
            output,
        ),
        PrimitiveKind::Frustum {
            sides,
            bottom,
            top,
            height,
            output,
        } => (
            primitives::frustum(
                sides,
                rational(&bottom)?,
                rational(&top)?,
                rational(&height)?,
            )?,
            output,
        ),
    };
    steinitz_files::save(&output, &solid, Some("steinitz primitive"))?;
    eprintln!(
        "wrote {}: {} vertices, {} faces",
        output.display(),
        solid.vertices().len(),
        solid.faces().len()
    );
    Ok(ExitCode::SUCCESS)
}
