//! `steinitz boolean`: exact regularized union, intersection and
//! difference of solids, all operands in one pass.

use crate::outputs::{check_file, Writes};
use crate::InputOptions;
use anyhow::{anyhow, Result};
use serde_json::json;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;
use steinitz_csg::{boolean, BooleanOp};
use steinitz_exact::number::rational_to_string;
use steinitz_solid::measure;

/// Which Boolean, as the command line names it.
#[derive(clap::ValueEnum, Clone, Copy, Debug)]
pub enum OpName {
    /// Points in any operand.
    Union,
    /// Points in every operand.
    Intersection,
    /// Points in the first operand and in no other.
    Difference,
}

impl From<OpName> for BooleanOp {
    fn from(o: OpName) -> BooleanOp {
        match o {
            OpName::Union => BooleanOp::Union,
            OpName::Intersection => BooleanOp::Intersection,
            OpName::Difference => BooleanOp::Difference,
        }
    }
}

/// Runs `boolean`: writes the result to `output`; an empty result is
/// reported, writes nothing and exits with 1.
pub fn run(
    op: OpName,
    inputs: &[PathBuf],
    output: &Path,
    json_out: bool,
    opts: &InputOptions,
) -> Result<ExitCode> {
    check_file(output, "-o", Writes::Solid)?;
    if inputs.len() < 2 {
        return Err(anyhow!("boolean needs at least two input solids"));
    }
    let mut warnings: Vec<String> = Vec::new();
    let mut solids = Vec::with_capacity(inputs.len());
    for p in inputs {
        let l = super::load(p, opts)?;
        warnings.extend(l.warnings.iter().map(|w| format!("{}: {w}", p.display())));
        solids.push(l.solid);
    }
    let op: BooleanOp = op.into();
    let refs: Vec<&steinitz_solid::Solid> = solids.iter().collect();
    let start = Instant::now();
    let result = boolean(op, &refs).map_err(|e| anyhow!("{}: {e}", op.name()))?;
    let seconds = start.elapsed().as_secs_f64();
    let r = &result.report;
    let Some(solid) = result.solid else {
        warnings.push(format!("the {} is empty; nothing was written", op.name()));
        if json_out {
            let v = json!({
                "operation": op.name(),
                "empty": true,
                "valid": true,
                "vertices": 0,
                "faces": 0,
                "shells": 0,
                "genus": Vec::<usize>::new(),
                "volume": "0",
                "seconds": seconds,
                "cut_faces": r.cut_faces,
                "whole_faces": r.whole_faces,
                "output": null,
                "warnings": warnings,
            });
            println!("{v}");
        } else {
            for w in &warnings {
                eprintln!("warning: {w}");
            }
        }
        return Ok(ExitCode::from(1));
    };
    let valid = solid.check_geometry().is_ok() && solid.euler_holds();
    steinitz_files::save(output, &solid, Some("made by steinitz boolean"))?;
    let volume = rational_to_string(&measure::volume(&solid));
    let genus: Vec<usize> = solid.shells().iter().map(|s| s.genus).collect();
    if json_out {
        let v = json!({
            "operation": op.name(),
            "empty": false,
            "valid": valid,
            "vertices": solid.vertices().len(),
            "edges": solid.edges().len(),
            "faces": solid.faces().len(),
            "shells": solid.shells().len(),
            "genus": genus,
            "volume": volume,
            "seconds": seconds,
            "cut_faces": r.cut_faces,
            "whole_faces": r.whole_faces,
            "output": output.display().to_string(),
            "warnings": warnings,
        });
        println!("{v}");
    } else {
        for w in &warnings {
            eprintln!("warning: {w}");
        }
        println!(
            "{} of {} solids: V {}  E {}  F {}  shells {}  genus {:?}  volume {}  ({seconds:.3} s)",
            op.name(),
            inputs.len(),
            solid.vertices().len(),
            solid.edges().len(),
            solid.faces().len(),
            solid.shells().len(),
            genus,
            volume,
        );
        eprintln!("wrote {}", output.display());
    }
    Ok(ExitCode::SUCCESS)
}
