//! `steinitz equal` and `steinitz congruent`.

use crate::InputOptions;
use anyhow::Result;
use std::path::Path;
use std::process::ExitCode;
use steinitz_dual::canonical::{canonical_form, fingerprint};

/// Runs `equal`: exit 0 when equal, 1 when not.
pub fn equal(a: &Path, b: &Path, opts: &InputOptions) -> Result<ExitCode> {
    let (la, lb) = (super::load(a, opts)?, super::load(b, opts)?);
    let (ca, cb) = (canonical_form(&la.solid), canonical_form(&lb.solid));
    if ca == cb {
        println!(
            "equal: the same solid in the same frame (canonical fingerprint {})",
            fingerprint(&ca)
        );
        Ok(ExitCode::SUCCESS)
    } else {
        let (sa, sb) = (&la.solid, &lb.solid);
        println!(
            "not equal: {} has V{} E{} F{}, {} has V{} E{} F{} (fingerprints {} vs {})",
            a.display(),
            sa.vertices().len(),
            sa.edges().len(),
            sa.faces().len(),
            b.display(),
            sb.vertices().len(),
            sb.edges().len(),
            sb.faces().len(),
            fingerprint(&ca),
            fingerprint(&cb)
        );
        Ok(ExitCode::from(1))
    }
}

/// Runs `congruent` (waits for the congruence module).
pub fn congruent(_a: &Path, _b: &Path, _mirror: bool, _opts: &InputOptions) -> Result<ExitCode> {
    Err(anyhow::anyhow!(
        "congruent is not available in this build yet"
    ))
}
