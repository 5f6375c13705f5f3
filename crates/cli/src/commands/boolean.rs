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
        let l = super::load_quietly(p, opts)?;
        warnings.extend(super::info::load_notes(p, &l));
        solids.push(l.solid);
    }
    let op: BooleanOp = op.into();
    let refs: Vec<&steinitz_solid::Solid> = solids.iter().collect();
    let start = Instant::now();
    let result = boolean(op, &refs).map_err(|e| anyhow!("{}: {e}", op.name()))?;
    let seconds = start.elapsed().as_secs_f64();
    let r = &result.report;
    if result.solid.is_none() {
        warnings.push(format!("the {} is empty; nothing was written", op.name()));
    }
    let solid = result.solid.as_ref();
    let mut v = super::csg::result_json(solid, seconds, &warnings);
    v["operation"] = json!(op.name());
    v["edges"] = json!(solid.map_or(0, |s| s.edges().len()));
    v["valid"] = json!(solid.is_none_or(|s| s.check_geometry().is_ok() && s.euler_holds()));
    v["cut_faces"] = json!(r.cut_faces);
    v["whole_faces"] = json!(r.whole_faces);
    v["split_edges"] = json!(r.split_edges);
    v["split_vertices"] = json!(r.split_vertices);
    v["output"] = json!(solid.map(|_| output.display().to_string()));
    if let Some(s) = solid {
        steinitz_files::save(output, s, Some("made by steinitz boolean"))?;
    }
    if json_out {
        println!("{v}");
    } else {
        for w in &warnings {
            eprintln!("warning: {w}");
        }
        if solid.is_some() {
            println!(
                "{} of {} solids: V {}  E {}  F {}  shells {}  genus {}  volume {}  ({seconds:.3} s)",
                op.name(),
                inputs.len(),
                v["vertices"],
                v["edges"],
                v["faces"],
                v["shells"],
                v["genus"],
                v["volume"].as_str().unwrap_or_default(),
            );
            eprintln!("wrote {}", output.display());
        }
    }
    Ok(if solid.is_some() {
        ExitCode::SUCCESS
    } else {
        ExitCode::from(1)
    })
}
