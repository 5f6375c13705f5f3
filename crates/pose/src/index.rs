//! The index file `LIB.index`: every model of a library with its mass
//! properties and stable poses (JSON, described in `docs/formats.md`).

use crate::footprint::Footprint;
use crate::frame::RestFrame;
use crate::serial;
use serde::{Deserialize, Serialize};
use std::path::Path;
use steinitz_exact::{Plane, Rational};

/// The `format` field of every index file.
pub const FORMAT: &str = "steinitz-index";
/// The version of the index format this crate writes and reads.
pub const VERSION: u32 = 1;

/// A library of models.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Index {
    /// Always [`FORMAT`].
    pub format: String,
    /// Always [`VERSION`].
    pub version: u32,
    /// The relative margin below which a pose is flagged `marginal`.
    pub min_margin: f64,
    /// The models, in the order they were indexed.
    pub models: Vec<Model>,
}

/// One solid of the library.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Model {
    /// The model's name: its file's stem.
    pub name: String,
    /// The file it was read from, as given.
    pub source: String,
    /// Density in g/cm³ (exact).
    #[serde(with = "serial::rational")]
    pub density: Rational,
    /// Mass in grams (exact; model units are millimetres).
    #[serde(with = "serial::rational")]
    pub mass: Rational,
    /// Volume in mm³ (exact).
    #[serde(with = "serial::rational")]
    pub volume: Rational,
    /// Centre of mass in model coordinates (exact).
    #[serde(with = "serial::rational3")]
    pub centroid: [Rational; 3],
    /// Inertia tensor about the centroid, g·mm² (exact, row major).
    #[serde(with = "serial::rational33")]
    pub inertia: [[Rational; 3]; 3],
    /// Bounding box, minimum corner (exact).
    #[serde(with = "serial::rational3")]
    pub bbox_min: [Rational; 3],
    /// Bounding box, maximum corner (exact).
    #[serde(with = "serial::rational3")]
    pub bbox_max: [Rational; 3],
    /// The number of faces of the convex hull (stable or not).
    pub hull_faces: usize,
    /// The stable poses, in hull face order.
    pub poses: Vec<Pose>,
}

/// The solid resting on one stable face of its convex hull.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// The hull face it rests on (its number among the hull's faces).
    pub hull_face: usize,
    /// The face's exact plane `A x + B y + C z = D` in model coordinates,
    /// normal out of the solid.
    #[serde(with = "serial::plane")]
    pub plane: Plane,
    /// Model coordinates to the rest frame.
    pub rest: RestFrame,
    /// Where the solid touches the plane, in the rest frame.
    pub footprint: Footprint,
    /// The centroid's height above the plane (mm).
    pub height: f64,
    /// The distance from the centre of pressure to the nearest edge line of
    /// the hull face (mm).
    pub margin: f64,
    /// `margin / height`: the tangent of the smallest tilt that tips the pose.
    pub relative_margin: f64,
    /// `relative_margin` is below the index's `min_margin`.
    pub marginal: bool,
    /// The quasi-static probability of coming to rest in this pose.
    pub probability: f64,
    /// The order of the rotations about the vertical through the centroid
    /// that map the solid onto itself (1 for none but the identity).
    pub symmetry: u32,
}

/// Why an index file could not be read.
#[derive(Debug, thiserror::Error)]
pub enum IndexError {
    /// The file could not be read.
    #[error("{file}: {source}")]
    Read {
        /// The file.
        file: String,
        /// Why.
        #[source]
        source: steinitz_base::input::InputError,
    },
    /// The file is not UTF-8 text.
    #[error("{file}: {source}")]
    Text {
        /// The file.
        file: String,
        /// Where the first bad byte is.
        #[source]
        source: steinitz_base::input::NotUtf8,
    },
    /// The file is not JSON, or a field is missing or malformed.
    #[error("{file}: line {line}, column {column}: at {path}: {reason}")]
    Json {
        /// The file.
        file: String,
        /// The line of the error (1-based).
        line: usize,
        /// The column of the error (1-based).
        column: usize,
        /// The JSON path of the bad value (`models[0].poses[2].plane`).
        path: String,
        /// What is wrong there.
        reason: String,
    },
    /// The file is JSON but not an index (`format` missing or other).
    #[error("{file}: not a steinitz index (its \"format\" is {found}, not \"{FORMAT}\")")]
    NotAnIndex {
        /// The file.
        file: String,
        /// The format field found, or `missing`.
        found: String,
    },
    /// The index has a version this crate does not read.
    #[error("{file}: index version {found} (this program reads version {VERSION})")]
    Version {
        /// The file.
        file: String,
        /// The version found.
        found: String,
    },
}

/// The first fields, read before the rest to name a wrong format or version.
#[derive(Deserialize)]
struct Header {
    format: Option<serde_json::Value>,
    version: Option<serde_json::Value>,
}

impl Index {
    /// An empty index with the given minimum relative margin.
    pub fn new(min_margin: f64) -> Index {
        Index {
            format: FORMAT.into(),
            version: VERSION,
            min_margin,
            models: Vec::new(),
        }
    }

    /// The index as JSON text (pretty-printed, ending in a newline).
    pub fn to_json(&self) -> String {
        let mut s = serde_json::to_string_pretty(self).expect("an index serializes");
        s.push('\n');
        s
    }

    /// Reads an index from JSON text; `file` names it in errors.
    ///
    /// # Errors
    /// [`IndexError::Json`], [`IndexError::NotAnIndex`] or [`IndexError::Version`].
    pub fn from_json(text: &str, file: &str) -> Result<Index, IndexError> {
        let json_error = |e: &serde_json::Error, path: String| IndexError::Json {
            file: file.into(),
            line: e.line(),
            column: e.column(),
            path,
            reason: strip_position(&e.to_string()),
        };
        let header: Header = serde_json::from_str(text).map_err(|e| json_error(&e, "$".into()))?;
        match &header.format {
            Some(serde_json::Value::String(s)) if s == FORMAT => {}
            other => {
                return Err(IndexError::NotAnIndex {
                    file: file.into(),
                    found: other.as_ref().map_or("missing".into(), ToString::to_string),
                })
            }
        }
        if header.version != Some(serde_json::Value::from(VERSION)) {
            return Err(IndexError::Version {
                file: file.into(),
                found: header
                    .version
                    .as_ref()
                    .map_or("missing".into(), ToString::to_string),
            });
        }
        let de = &mut serde_json::Deserializer::from_str(text);
        serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            json_error(e.inner(), path)
        })
    }

    /// Reads the index file `path`.
    ///
    /// # Errors
    /// [`IndexError::Read`] and [`IndexError::Text`] besides those of [`Index::from_json`].
    pub fn read(path: &Path) -> Result<Index, IndexError> {
        let file = path.display().to_string();
        let bytes =
            steinitz_base::input::read_bounded(path).map_err(|source| IndexError::Read {
                file: file.clone(),
                source,
            })?;
        let text = steinitz_base::input::utf8_text(bytes).map_err(|source| IndexError::Text {
            file: file.clone(),
            source,
        })?;
        Index::from_json(&text, &file)
    }
}

/// `serde_json`'s message without its trailing "at line L column C" (the
/// error names the place itself).
fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(i) => message[..i].to_string(),
        None => message.to_string(),
    }
}
