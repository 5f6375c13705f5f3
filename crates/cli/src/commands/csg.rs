//! `steinitz csg` (a CSG tree from a `.csg.json` file, evaluated exactly)
//! and `steinitz hull` (the exact convex hull of solids), and the one
//! report both give.

use crate::outputs::{check_file, Writes};
use crate::InputOptions;
use anyhow::{anyhow, bail, Result};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Instant;
use steinitz_csg::{csg_from_str, evaluate, Csg};
use steinitz_exact::number::rational_to_string;
use steinitz_solid::{hull::convex_hull, measure, Solid};

/// The report of a constructed solid: counts, genus per shell, exact
/// volume, time and warnings. An empty result has zero counts and volume.
pub fn result_json(solid: Option<&Solid>, seconds: f64, warnings: &[String]) -> Value {
    let (vertices, faces, shells, genus, volume) = match solid {
        Some(s) => (
            s.vertices().len(),
            s.faces().len(),
            s.shells().len(),
            s.shells().iter().map(|sh| sh.genus).collect::<Vec<_>>(),
            rational_to_string(&measure::volume(s)),
        ),
        None => (0, 0, 0, Vec::new(), "0".to_string()),
    };
    json!({
        "vertices": vertices,
        "faces": faces,
        "shells": shells,
        "genus": genus,
        "volume": volume,
        "valid": solid.is_some(),
        "empty": solid.is_none(),
        "seconds": seconds,
        "warnings": warnings,
    })
}

/// Writes `solid` to `output` and prints the report (JSON or one line);
/// an empty result writes nothing and exits 1.
pub fn finish(
    solid: Option<&Solid>,
    output: &Path,
    started: Instant,
    warnings: &[String],
    json_out: bool,
) -> Result<ExitCode> {
    for w in warnings {
        eprintln!("warning: {w}");
    }
    if let Some(s) = solid {
        steinitz_files::save(output, s, Some("constructed by steinitz"))?;
    }
    let report = result_json(solid, started.elapsed().as_secs_f64(), warnings);
    if json_out {
        println!("{}", serde_json::to_string_pretty(&report)?);
    } else if solid.is_some() {
        println!(
            "V {}  F {}  shells {}  genus {}  volume {}",
            report["vertices"],
            report["faces"],
            report["shells"],
            report["genus"],
            report["volume"]
        );
    }
    if solid.is_some() {
        eprintln!("wrote {}", output.display());
        Ok(ExitCode::SUCCESS)
    } else {
        eprintln!("the result is empty; nothing written");
        Ok(ExitCode::from(1))
    }
}

/// Runs `csg`: reads a `.scad` program or a `.csg.json` tree and evaluates it.
pub fn run_csg(
    input: &Path,
    output: &Path,
    json_out: bool,
    defines: &[String],
    opts: &InputOptions,
) -> Result<ExitCode> {
    check_file(output, "-o", Writes::Solid)?;
    let started = Instant::now();
    let name = input.display().to_string();
    let has_ext = |ext: &str| {
        input
            .extension()
            .is_some_and(|e| e.eq_ignore_ascii_case(ext))
    };
    let (tree, mut warnings) = if has_ext("scad") {
        let defines = defines
            .iter()
            .map(|d| {
                d.split_once('=')
                    .map(|(n, v)| (n.trim().to_string(), v.to_string()))
                    .ok_or_else(|| anyhow!("-D takes NAME=VALUE, not {d:?}"))
            })
            .collect::<Result<Vec<_>>>()?;
        let program = steinitz_scad::evaluate_file(input, &defines).map_err(|e| anyhow!("{e}"))?;
        for echo in &program.echoes {
            eprintln!("{echo}");
        }
        let warnings = program.warnings.iter().map(ToString::to_string).collect();
        (program.tree, warnings)
    } else if has_ext("json") {
        if !defines.is_empty() {
            bail!("{name}: -D applies to .scad files only");
        }
        let doc = read_csg_json(input, opts)?;
        (doc.tree, doc.warnings)
    } else {
        bail!("{name}: csg reads .scad and .csg.json files");
    };
    let evaluated = with_progress(&tree, |progress| evaluate(&tree, progress))
        .map_err(|e| anyhow!("{name}: {}", crate::describe(&e.into())))?;
    warnings.extend(evaluated.warnings);
    finish(
        evaluated.solid.as_ref(),
        output,
        started,
        &warnings,
        json_out,
    )
}

/// Reads a `.csg.json` tree; its `file` leaves are loaded relative to it.
fn read_csg_json(input: &Path, opts: &InputOptions) -> Result<steinitz_csg::CsgDocument> {
    let name = input.display().to_string();
    let bytes = steinitz_base::input::read_bounded(input).map_err(|e| anyhow!("{name}: {e}"))?;
    let text = steinitz_base::input::utf8_text(bytes).map_err(|e| anyhow!("{name}: {e}"))?;
    let base = input.parent().map(Path::to_path_buf).unwrap_or_default();
    let load = |p: &str| -> std::result::Result<Csg, String> {
        let path: PathBuf = base.join(p);
        super::load(&path, opts)
            .map(|l| Csg::Solid(Box::new(l.solid)))
            .map_err(|e| crate::describe(&super::in_file(&path, &e)))
    };
    csg_from_str(&text, &load).map_err(|e| anyhow!("{name}: {e}"))
}

/// Runs `hull`: the exact convex hull of the vertices of every input.
pub fn run_hull(
    inputs: &[PathBuf],
    output: &Path,
    json_out: bool,
    opts: &InputOptions,
) -> Result<ExitCode> {
    check_file(output, "-o", Writes::Solid)?;
    let started = Instant::now();
    let mut points = Vec::new();
    let mut warnings = Vec::new();
    for path in inputs {
        let l = super::load_quietly(path, opts)?;
        warnings.extend(super::info::load_notes(path, &l));
        points.extend(l.solid.vertices().iter().cloned());
    }
    let hull = convex_hull(&points).map_err(|e| anyhow!("{e}"))?;
    finish(Some(&hull), output, started, &warnings, json_out)
}

/// Runs `f` with a progress bar over the tree's nodes when stderr is a
/// terminal and the tree is big enough to take a while.
fn with_progress<T>(tree: &Csg, f: impl FnOnce(&dyn Fn(usize, usize)) -> T) -> T {
    use std::io::IsTerminal;
    let total = steinitz_csg::eval::node_count(tree);
    if total < 16 || !std::io::stderr().is_terminal() {
        return f(&|_, _| {});
    }
    let bar = indicatif::ProgressBar::new(total as u64);
    bar.set_message("evaluating the CSG tree");
    let r = f(&|done, _| bar.set_position(done as u64));
    bar.finish_and_clear();
    r
}
