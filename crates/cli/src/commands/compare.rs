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

/// Runs `congruent`: exit 0 when congruent, 1 when not.
pub fn congruent(a: &Path, b: &Path, mirror: bool, opts: &InputOptions) -> Result<ExitCode> {
    let (la, lb) = (super::load(a, opts)?, super::load(b, opts)?);
    let Some(c) = steinitz_dual::congruence::congruence(&la.solid, &lb.solid, mirror) else {
        println!(
            "not congruent{}",
            if mirror {
                ""
            } else {
                " by a proper motion (--mirror also allows reflections)"
            }
        );
        return Ok(ExitCode::from(1));
    };
    println!(
        "congruent by a{} motion x -> R x + t",
        if c.proper {
            " proper (orientation-preserving)"
        } else {
            "n improper (mirror)"
        }
    );
    for row in &c.rotation {
        println!("  R = [{:>12.8} {:>12.8} {:>12.8}]", row[0], row[1], row[2]);
    }
    println!(
        "  t = ({:.8}, {:.8}, {:.8})",
        c.translation[0], c.translation[1], c.translation[2]
    );
    if let Some(m) = &c.exact {
        let r = steinitz_exact::number::rational_to_string;
        println!("  exactly rational:");
        for row in &m.matrix {
            println!("    [{} {} {}]", r(&row[0]), r(&row[1]), r(&row[2]));
        }
        println!(
            "    t = ({}, {}, {})",
            r(&m.translation[0]),
            r(&m.translation[1]),
            r(&m.translation[2])
        );
    } else {
        println!("  (the rotation is irrational; the vertex correspondence and all squared distances match exactly)");
    }
    Ok(ExitCode::SUCCESS)
}
