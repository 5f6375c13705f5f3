//! `steinitz transform`: exact motions, applied in the order scale, quaternion, rotate, translate.
//!
//! The solid moves in a fixed frame: its coordinates are mapped, the
//! coordinate system stays. For an SDR or ASDR written from an SDR or ASDR
//! that means the frame's origin keeps its coordinates and the dual points
//! move ([`steinitz_dual::Sdr::moved`]), so every SDR the format holds can be
//! moved, also those no method rebuilds.

use crate::args::{floats, rational, vector};
use crate::outputs::{check_file, Writes};
use crate::InputOptions;
use anyhow::{anyhow, Result};
use std::path::Path;
use std::process::ExitCode;
use steinitz_dual::format::{self, asdr_to_string, sdr_to_string};
use steinitz_dual::motion::MotionError;
use steinitz_dual::{Asdr, Sdr};
use steinitz_files::FileError;
use steinitz_solid::motion::{ApplyToSolid, Motion};

/// The requested steps, as given.
#[derive(clap::Args)]
pub struct Steps {
    /// Translation x,y,z (exact numbers).
    #[arg(long, value_name = "X,Y,Z", value_parser = crate::args::exact_vector, allow_hyphen_values = true)]
    pub translate: Option<String>,
    /// Rotation `AXIS_X,AXIS_Y,AXIS_Z,DEGREES`: a nonzero axis, -360 to 360 degrees (replaced by the nearest exact rational rotation).
    #[arg(
        long,
        value_name = "AX,AY,AZ,DEG",
        help = "Rotation AXIS_X,AXIS_Y,AXIS_Z,DEGREES: a nonzero axis, -360 to 360 degrees (replaced by the nearest exact rational rotation)",
        value_parser = crate::args::rotation,
        allow_hyphen_values = true
    )]
    pub rotate: Option<String>,
    /// Rotation by the rational quaternion w,x,y,z (exact numbers, not all 0).
    #[arg(long, value_name = "W,X,Y,Z", value_parser = crate::args::quaternion, allow_hyphen_values = true)]
    pub quaternion: Option<String>,
    /// Uniform scale factor (an exact number other than 0; negative mirrors through the origin).
    #[arg(long, value_parser = crate::args::nonzero_number, allow_hyphen_values = true)]
    pub scale: Option<String>,
}

/// The exact motion the steps ask for: scale, then quaternion, then rotate, then translate.
fn motion(steps: &Steps) -> Result<Motion> {
    let mut m = Motion::identity();
    if let Some(s) = &steps.scale {
        let s = rational(s)?;
        if s == steinitz_exact::Rational::ZERO {
            return Err(anyhow!("the scale factor must not be zero"));
        }
        m = Motion::scaling(s).after(&m);
    }
    if let Some(q) = &steps.quaternion {
        let parts: Vec<&str> = q.split(',').collect();
        if parts.len() != 4 {
            return Err(anyhow!("--quaternion takes w,x,y,z"));
        }
        let q = [
            rational(parts[0])?,
            rational(parts[1])?,
            rational(parts[2])?,
            rational(parts[3])?,
        ];
        let r = Motion::from_quaternion(q).ok_or_else(|| anyhow!("the quaternion is zero"))?;
        m = r.after(&m);
    }
    if let Some(r) = &steps.rotate {
        let v = floats(r, 4)?;
        let (rot, actual) = Motion::rotation([v[0], v[1], v[2]], v[3])
            .ok_or_else(|| anyhow!("--rotate needs a nonzero axis"))?;
        // the rotation turns by `actual` ≥ 0 about the axis pointing the angle's way
        let turned = actual.copysign(v[3]);
        if (turned - v[3]).abs() > 1e-12 {
            eprintln!(
                "note: rotating by the exact rational rotation nearest to {}°, which turns by {turned:.9}°",
                v[3]
            );
        }
        m = rot.after(&m);
    }
    if let Some(t) = &steps.translate {
        m = Motion::translation(vector(t)?).after(&m);
    }
    Ok(m)
}

/// A dual representation read from a file, not rebuilt.
enum Dual {
    Sdr(Sdr),
    Asdr(Asdr),
}

/// The SDR or ASDR in `path`, read and checked as a document but not
/// rebuilt; `None` when the file is not a JSON file or holds another kind
/// of document.
fn read_dual(path: &Path) -> Result<Option<Dual>> {
    let json = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    if !json {
        return Ok(None);
    }
    let file = || path.display().to_string();
    let bytes = steinitz_base::input::read_bounded(path).map_err(|source| FileError::Input {
        file: file(),
        source,
    })?;
    let text = steinitz_base::input::utf8_text(bytes).map_err(|source| FileError::NotText {
        file: file(),
        source,
    })?;
    let in_file = |source| FileError::Json {
        file: file(),
        source,
    };
    let format = steinitz_dual::format::document_format(&text).map_err(in_file)?;
    Ok(match format.as_deref() {
        Some(format::SDR_FORMAT) => Some(Dual::Sdr(format::sdr_from_str(&text).map_err(in_file)?)),
        Some(format::ASDR_FORMAT) => {
            Some(Dual::Asdr(format::asdr_from_str(&text).map_err(in_file)?))
        }
        _ => None,
    })
}

/// Runs `transform`.
///
/// An SDR or ASDR written from an SDR or ASDR of at least as much (SDR or
/// ASDR to SDR, ASDR to ASDR) is moved from its dual points, in its own
/// frame, with no rebuild; every other pair loads the solid (rebuilding a
/// dual input), moves it and writes it.
pub fn run(input: &Path, output: &Path, steps: Steps, opts: &InputOptions) -> Result<ExitCode> {
    let ext = check_file(output, "-o", Writes::Solid)?;
    // the input is read before the motion is made, so that its errors come first
    let dual = match ext {
        ".sdr.json" | ".asdr.json" => read_dual(input)?,
        _ => None,
    };
    let moved_text = |e: MotionError| anyhow!("{}: {e}", input.display());
    let text = match (dual, ext) {
        (Some(Dual::Sdr(sdr)), ".sdr.json") => Some(sdr_to_string(
            &sdr.moved(&motion(&steps)?).map_err(moved_text)?,
        )),
        (Some(Dual::Asdr(asdr)), ".sdr.json") => {
            let moved = asdr.moved(&motion(&steps)?).map_err(moved_text)?;
            Some(sdr_to_string(&Sdr {
                origin: moved.origin,
                fcg: moved.fcg,
            }))
        }
        (Some(Dual::Asdr(asdr)), _) => Some(asdr_to_string(
            &asdr.moved(&motion(&steps)?).map_err(moved_text)?,
        )),
        _ => None,
    };
    if let Some(text) = text {
        steinitz_files::write_text(output, &text)?;
        eprintln!("wrote {} (moved in the input's frame)", output.display());
        return Ok(ExitCode::SUCCESS);
    }
    let l = super::load(input, opts)?;
    let moved = motion(&steps)?.apply_to_solid(&l.solid)?;
    steinitz_files::save(output, &moved, Some("transformed by steinitz"))?;
    eprintln!("wrote {}", output.display());
    Ok(ExitCode::SUCCESS)
}
