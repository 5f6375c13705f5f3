//! `steinitz dual` and `steinitz rebuild`.

use crate::InputOptions;
use anyhow::{anyhow, Result};
use std::path::Path;
use std::process::ExitCode;
use steinitz_dual::format::{asdr_to_json, sdr_to_json};
use steinitz_dual::motion::vector_to_string;
use steinitz_dual::{Asdr, Sdr};

/// Runs `dual`.
pub fn run(
    input: &Path,
    output: &Path,
    augmented: bool,
    origin: Option<&str>,
    opts: &InputOptions,
) -> Result<ExitCode> {
    let l = super::load(input, opts)?;
    let origin = origin.map(crate::args::vector).transpose()?;
    let asdr = Asdr::of_solid(&l.solid, origin)?;
    let v = if augmented {
        asdr_to_json(&asdr)
    } else {
        sdr_to_json(&Sdr {
            origin: asdr.origin.clone(),
            fcg: asdr.fcg.clone(),
        })
    };
    steinitz_files::write_text(output, &serde_json::to_string_pretty(&v)?)?;
    eprintln!(
        "wrote {} ({}): {} faces, {} arcs{}, origin {}",
        output.display(),
        if augmented { "ASDR" } else { "SDR" },
        asdr.fcg.nodes.len(),
        asdr.fcg.arcs.len(),
        if augmented {
            format!(", {} vertex colours", asdr.vertices.len())
        } else {
            String::new()
        },
        vector_to_string(&asdr.origin)
    );
    Ok(ExitCode::SUCCESS)
}

/// Runs `rebuild`.
pub fn rebuild(input: &Path, output: &Path) -> Result<ExitCode> {
    let v = steinitz_files::read_json(input)?;
    let from_sdr = v["format"] == steinitz_dual::format::SDR_FORMAT;
    let solid = if from_sdr {
        let sdr = steinitz_dual::format::sdr_from_json(&v)
            .map_err(|e| anyhow!("{}: {e}", input.display()))?;
        sdr.rebuild()
    } else {
        let asdr = steinitz_dual::format::asdr_from_json(&v)
            .map_err(|e| anyhow!("{}: {e}", input.display()))?;
        asdr.rebuild()
    }
    .map_err(|e| anyhow!("{}: {e}", input.display()))?;
    let source = if from_sdr { "an SDR" } else { "an ASDR" };
    steinitz_files::save(
        output,
        &solid,
        Some(&format!("rebuilt by steinitz from {source}")),
    )?;
    eprintln!(
        "rebuilt {} vertices, {} edges, {} faces into {}",
        solid.vertices().len(),
        solid.edges().len(),
        solid.faces().len(),
        output.display()
    );
    Ok(ExitCode::SUCCESS)
}
