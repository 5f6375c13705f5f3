//! From files to a morph: convex realization of both inputs by
//! `steinitz-realize`, then [`morph_shapes`].

use std::path::Path;
use std::time::{Duration, Instant};

use steinitz_realize::{realize_mesh_file, Method};

use crate::error::MorphError;
use crate::morph::{morph_shapes, Morph, Schedule};
use crate::shape::{fan, Shape};
use crate::sphere::{det_sign, Centred};
use steinitz_exact::Sign;

/// Options of [`morph_files`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct MorphOptions {
    /// Number of frames the writers produce by default (at least 2).
    pub frames: usize,
    /// The interpolation schedule.
    pub schedule: Schedule,
    /// The realization method for inputs that are not already convex.
    pub method: Method,
}

impl Default for MorphOptions {
    /// 9 frames, linear, Shapiro–Tal.
    fn default() -> Self {
        MorphOptions {
            frames: 9,
            schedule: Schedule::Linear,
            method: Method::ShapiroTal,
        }
    }
}

/// Whether the triangulated surface is its own realization for the overlay:
/// every triangle is seen counter-clockwise from the exact vertex centroid
/// (true for every convex solid, fan-triangulated or not).
pub fn is_own_realization(shape: &Shape) -> bool {
    let c = Centred::new(&shape.convex);
    shape
        .triangles
        .iter()
        .all(|t| det_sign(&c.dir[t[0]], &c.dir[t[1]], &c.dir[t[2]]) == Sign::Positive)
}

impl Shape {
    /// Reads a mesh file and gives it a convex realization: the solid
    /// itself when every triangle is seen from its vertex centroid
    /// ([`is_own_realization`], e.g. a convex solid), otherwise
    /// `steinitz_realize::realize_mesh_file` with `method` (certified, same
    /// vertex numbering). Polygon faces are fan-triangulated. Returns the
    /// shape and the time spent realizing.
    pub fn realized(path: &Path, method: Method) -> Result<(Shape, Duration), MorphError> {
        let start = Instant::now();
        let own = Shape::convex_from_file(path)?;
        if is_own_realization(&own) {
            return Ok((own, start.elapsed()));
        }
        let name = path.display().to_string();
        let r = realize_mesh_file(path, method).map_err(|e| MorphError::Realize {
            name: name.clone(),
            reason: e.to_string(),
        })?;
        if !r.certificate.certified {
            return Err(MorphError::Realize {
                name,
                reason: "the realization is not certified".into(),
            });
        }
        if r.positions.len() != own.original.len() {
            return Err(MorphError::Realize {
                name,
                reason: format!(
                    "the realization has {} vertices, the file {}",
                    r.positions.len(),
                    own.original.len()
                ),
            });
        }
        let shape = Shape {
            name,
            original: own.original,
            convex: r.positions,
            triangles: fan(&r.faces),
        };
        Ok((shape, start.elapsed()))
    }
}

/// Morphs the solid in file `a` into the solid in file `b`: realizes both
/// ([`Shape::realized`]), overlays them and induces the merged mesh onto
/// both. The morph's writers use `opts.schedule`.
pub fn morph_files(a: &Path, b: &Path, opts: &MorphOptions) -> Result<Morph, MorphError> {
    if opts.frames < 2 {
        return Err(MorphError::Option(format!(
            "{} frames: need at least 2",
            opts.frames
        )));
    }
    let (sa, ta) = Shape::realized(a, opts.method)?;
    let (sb, tb) = Shape::realized(b, opts.method)?;
    let mut m = morph_shapes(&sa, &sb)?;
    m.schedule = opts.schedule;
    m.stats.times.realize = ta + tb;
    Ok(m)
}
