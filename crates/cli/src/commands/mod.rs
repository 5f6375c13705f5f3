//! One module per command; shared input handling here.

pub mod boolean;
pub mod compare;
pub mod convert;
pub mod csg;
pub mod decompose;
pub mod demo;
pub mod dual;
pub mod graph;
pub mod index;
pub mod info;
pub mod primitive;
pub mod realize;
pub mod recognize;
pub mod render;
pub mod simulate;
pub mod transform;

use crate::InputOptions;
use anyhow::{anyhow, Result};
use std::path::Path;
use steinitz_files::{FileError, LoadOptions, Loaded};

/// Files larger than this get a progress spinner while they load.
const SPINNER_BYTES: u64 = 4 << 20;

/// Loads a solid with the command-line input options, showing a spinner for
/// large files, and says on stderr what reading changed or found (warnings,
/// repairs, a nearby exact realization), so that no command changes a solid
/// silently.
pub fn load(path: &Path, opts: &InputOptions) -> Result<Loaded> {
    let loaded = load_quietly(path, opts)?;
    for line in info::load_notes(path, &loaded) {
        eprintln!("warning: {line}");
    }
    Ok(loaded)
}

/// [`load`] without the notes (for `info`, whose report holds them).
pub fn load_quietly(path: &Path, opts: &InputOptions) -> Result<Loaded> {
    let mut lo = LoadOptions::default();
    if let Some(g) = &opts.grid {
        lo.grid = Some(crate::args::grid(g)?);
    }
    lo.build.merge_coplanar = !opts.no_merge;
    lo.build.repair = !opts.strict;
    let big = std::fs::metadata(path)
        .map(|m| m.len() > SPINNER_BYTES)
        .unwrap_or(false);
    let spinner = big.then(|| {
        let s = indicatif::ProgressBar::new_spinner();
        s.set_message(format!("reading and validating {}", path.display()));
        s.enable_steady_tick(std::time::Duration::from_millis(120));
        s
    });
    let loaded = steinitz_files::load(path, &lo);
    if let Some(s) = spinner {
        s.finish_and_clear();
    }
    Ok(loaded?)
}

/// An error about the file `path` that does not name it yet, prefixed with
/// it; errors of the files crate already name their file and pass as they are.
pub fn in_file(path: &Path, e: &anyhow::Error) -> anyhow::Error {
    if e.downcast_ref::<FileError>().is_some() {
        return anyhow!("{}", crate::describe(e));
    }
    anyhow!("{}: {}", path.display(), crate::describe(e))
}
