//! Tactile images on disk: a 16-bit grayscale PNG of raw counts and a JSON sidecar; calibration files.
//!
//! The PNG holds one sample per taxel, not rescaled: PNG row r, column c is taxel (r, c). The sidecar, beside the
//! PNG with the extension `.json` ([`sidecar_path`]), is
//! `{"sensor": {"rows", "cols", "pitch_mm", "full_scale_kpa", "bits"}, "force_plate": {"fz_n", "cop_mm": [x, y]}}`
//! with `force_plate` optional; other members are ignored. Both files are written all or none, each through a
//! temporary file and a rename.
//!
//! A calibration file is JSON: `{"rows": R, "cols": C, "gain": [[…C numbers…] × R], "offset_kpa": [[…] × R],
//! "dead": [[row, col], …]}`, every member but `rows` and `cols` optional; a reading means
//! `gain · pressure + offset_kpa`, and dead taxels are not read.

use crate::image::{Calibration, ForcePlate, TactileImage};
use crate::sensor::{Sensor, SensorError};
use serde::{Deserialize, Serialize};
use std::io::Cursor;
use std::path::{Path, PathBuf};
use steinitz_base::input::{read_bounded, InputError};
use steinitz_io::{StageError, StagedFiles};

/// A file that could not be read or written: the file, then the reason.
#[derive(Debug, thiserror::Error)]
#[error("{}: {kind}", .path.display())]
pub struct FileError {
    /// The file.
    pub path: PathBuf,
    /// What is wrong with it.
    #[source]
    pub kind: FileErrorKind,
}

/// What is wrong with a tactile image or calibration file.
#[derive(Debug, thiserror::Error)]
pub enum FileErrorKind {
    /// The file could not be read.
    #[error("cannot read: {0}")]
    Read(#[source] InputError),
    /// The bytes are not a PNG the decoder accepts.
    #[error("not a readable PNG: {0}")]
    Png(#[source] png::DecodingError),
    /// The PNG is not 16-bit grayscale.
    #[error("the PNG is {depth}-bit {color}; a tactile image is 16-bit grayscale")]
    NotSixteenBitGray {
        /// Its bit depth.
        depth: u8,
        /// Its colour type.
        color: String,
    },
    /// The PNG's size is not the sidecar's grid.
    #[error("the PNG is {width} × {height} pixels but the sidecar's sensor has {cols} columns × {rows} rows")]
    SizeMismatch {
        /// PNG width.
        width: u32,
        /// PNG height.
        height: u32,
        /// Sidecar columns.
        cols: usize,
        /// Sidecar rows.
        rows: usize,
    },
    /// A count larger than the sensor's bits allow.
    #[error("taxel (row {row}, col {col}) reads {count}, above the {bits}-bit maximum {max}")]
    CountTooLarge {
        /// Row.
        row: usize,
        /// Column.
        col: usize,
        /// The count.
        count: u16,
        /// The sensor's bits.
        bits: u32,
        /// `2^bits − 1`.
        max: u16,
    },
    /// The JSON is malformed or a member has the wrong type.
    #[error("line {line}, column {column}, at {json_path}: {message}")]
    Json {
        /// Line of the error.
        line: usize,
        /// Column of the error.
        column: usize,
        /// The JSON path of the bad member (`.` for the document).
        json_path: String,
        /// What is wrong.
        message: String,
    },
    /// The sidecar's sensor is not usable.
    #[error("at sensor: {0}")]
    Sensor(#[source] SensorError),
    /// A member of valid JSON has a value that cannot be.
    #[error("at {json_path}: {message}")]
    Value {
        /// The JSON path of the member.
        json_path: String,
        /// What is wrong.
        message: String,
    },
    /// The file could not be written.
    #[error("cannot write: {0}")]
    Write(#[source] std::io::Error),
    /// The PNG could not be encoded.
    #[error("cannot encode the PNG: {0}")]
    Encode(#[source] png::EncodingError),
}

fn err(path: &Path, kind: FileErrorKind) -> FileError {
    FileError {
        path: path.to_path_buf(),
        kind,
    }
}

/// The sidecar of a tactile PNG: the same path with the extension `.json`.
pub fn sidecar_path(png: &Path) -> PathBuf {
    png.with_extension("json")
}

#[derive(Serialize, Deserialize)]
struct Sidecar {
    sensor: Sensor,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    force_plate: Option<ForcePlate>,
}

/// Parses JSON into `T`, naming line, column and JSON path on failure.
fn parse_json<T: serde::de::DeserializeOwned>(bytes: &[u8]) -> Result<T, FileErrorKind> {
    let mut de = serde_json::Deserializer::from_slice(bytes);
    let parsed: Result<T, _> = serde_path_to_error::deserialize(&mut de);
    let value = parsed.map_err(|e| {
        let json_path = e.path().to_string();
        let inner = e.into_inner();
        FileErrorKind::Json {
            line: inner.line(),
            column: inner.column(),
            json_path,
            message: strip_position(&inner.to_string()),
        }
    })?;
    de.end().map_err(|e| FileErrorKind::Json {
        line: e.line(),
        column: e.column(),
        json_path: ".".into(),
        message: strip_position(&e.to_string()),
    })?;
    Ok(value)
}

/// The JSON error message without its own " at line L column C" (the error names the place once).
fn strip_position(m: &str) -> String {
    match m.rfind(" at line ") {
        Some(i) => m[..i].to_string(),
        None => m.to_string(),
    }
}

/// Writes `image` as `png` and its sidecar ([`sidecar_path`]), both or neither.
pub fn write_image(png: &Path, image: &TactileImage) -> Result<(), FileError> {
    let s = image.sensor;
    s.validate()
        .map_err(|e| err(png, FileErrorKind::Sensor(e)))?;
    if image.counts.len() != s.len() {
        return Err(err(
            png,
            FileErrorKind::Value {
                json_path: "counts".into(),
                message: format!("{} counts for {} taxels", image.counts.len(), s.len()),
            },
        ));
    }
    if let Some(i) = image.counts.iter().position(|&c| c > s.max_count()) {
        return Err(err(png, too_large(&s, i, image.counts[i])));
    }
    let mut bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut bytes, s.cols as u32, s.rows as u32);
        enc.set_color(png::ColorType::Grayscale);
        enc.set_depth(png::BitDepth::Sixteen);
        let mut w = enc
            .write_header()
            .map_err(|e| err(png, FileErrorKind::Encode(e)))?;
        let data: Vec<u8> = image.counts.iter().flat_map(|c| c.to_be_bytes()).collect();
        w.write_image_data(&data)
            .map_err(|e| err(png, FileErrorKind::Encode(e)))?;
        w.finish().map_err(|e| err(png, FileErrorKind::Encode(e)))?;
    }
    let side = sidecar_path(png);
    let mut json = serde_json::to_vec_pretty(&Sidecar {
        sensor: s,
        force_plate: image.force_plate,
    })
    .expect("the sidecar serializes");
    json.push(b'\n');
    let staged = |e: StageError| err(&e.path, FileErrorKind::Write(e.source));
    let mut files = StagedFiles::new();
    files.stage(png, &bytes).map_err(staged)?;
    files.stage(&side, &json).map_err(staged)?;
    files.commit().map_err(staged)?;
    Ok(())
}

fn too_large(s: &Sensor, i: usize, count: u16) -> FileErrorKind {
    FileErrorKind::CountTooLarge {
        row: i / s.cols,
        col: i % s.cols,
        count,
        bits: s.bits,
        max: s.max_count(),
    }
}

/// Reads a tactile image from `png` and its sidecar ([`sidecar_path`]).
pub fn read_image(png: &Path) -> Result<TactileImage, FileError> {
    read_image_with(png, &sidecar_path(png))
}

/// Reads a tactile image from `png` and the sidecar `sidecar`.
pub fn read_image_with(png: &Path, sidecar: &Path) -> Result<TactileImage, FileError> {
    let side_bytes = read_bounded(sidecar).map_err(|e| err(sidecar, FileErrorKind::Read(e)))?;
    let side: Sidecar = parse_json(&side_bytes).map_err(|k| err(sidecar, k))?;
    let s = side.sensor;
    s.validate()
        .map_err(|e| err(sidecar, FileErrorKind::Sensor(e)))?;
    if let Some(fp) = side.force_plate {
        if !(fp.fz_n.is_finite() && fp.cop_mm.iter().all(|v| v.is_finite())) {
            return Err(err(
                sidecar,
                FileErrorKind::Value {
                    json_path: "force_plate".into(),
                    message: "the force plate's values must be finite numbers".into(),
                },
            ));
        }
    }
    let bytes = read_bounded(png).map_err(|e| err(png, FileErrorKind::Read(e)))?;
    let counts = decode_counts(&bytes, &s).map_err(|k| err(png, k))?;
    Ok(TactileImage {
        sensor: s,
        counts,
        force_plate: side.force_plate,
    })
}

fn decode_counts(bytes: &[u8], s: &Sensor) -> Result<Vec<u16>, FileErrorKind> {
    let mut decoder = png::Decoder::new(Cursor::new(bytes));
    let info = decoder.read_header_info().map_err(FileErrorKind::Png)?;
    if info.bit_depth != png::BitDepth::Sixteen || info.color_type != png::ColorType::Grayscale {
        return Err(FileErrorKind::NotSixteenBitGray {
            depth: info.bit_depth as u8,
            color: format!("{:?}", info.color_type).to_lowercase(),
        });
    }
    if info.width as usize != s.cols || info.height as usize != s.rows {
        return Err(FileErrorKind::SizeMismatch {
            width: info.width,
            height: info.height,
            cols: s.cols,
            rows: s.rows,
        });
    }
    let mut reader = decoder.read_info().map_err(FileErrorKind::Png)?;
    let size = reader.output_buffer_size().unwrap_or(0);
    let mut buf = vec![0u8; size];
    reader.next_frame(&mut buf).map_err(FileErrorKind::Png)?;
    let counts: Vec<u16> = buf
        .chunks_exact(2)
        .take(s.len())
        .map(|b| u16::from_be_bytes([b[0], b[1]]))
        .collect();
    if let Some(i) = counts.iter().position(|&c| c > s.max_count()) {
        return Err(too_large(s, i, counts[i]));
    }
    Ok(counts)
}

#[derive(Serialize, Deserialize)]
struct CalibrationFile {
    rows: usize,
    cols: usize,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    gain: Option<Vec<Vec<f64>>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    offset_kpa: Option<Vec<Vec<f64>>>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    dead: Vec<[usize; 2]>,
}

/// Writes a calibration of a `sensor`-sized pad as JSON (atomically).
pub fn write_calibration(
    path: &Path,
    sensor: &Sensor,
    calibration: &Calibration,
) -> Result<(), FileError> {
    let rows = |m: &[f64]| -> Option<Vec<Vec<f64>>> {
        (!m.is_empty()).then(|| m.chunks(sensor.cols).map(<[f64]>::to_vec).collect())
    };
    let file = CalibrationFile {
        rows: sensor.rows,
        cols: sensor.cols,
        gain: rows(&calibration.gain),
        offset_kpa: rows(&calibration.offset_kpa),
        dead: (0..calibration.dead.len())
            .filter(|&i| calibration.dead[i])
            .map(|i| [i / sensor.cols, i % sensor.cols])
            .collect(),
    };
    let mut json = serde_json::to_vec(&file).expect("a calibration serializes");
    json.push(b'\n');
    steinitz_io::write_atomically(path, &json).map_err(|e| err(path, FileErrorKind::Write(e)))
}

/// Reads a calibration file for a `sensor`-sized pad; its grid must be the sensor's.
pub fn read_calibration(path: &Path, sensor: &Sensor) -> Result<Calibration, FileError> {
    let bytes = read_bounded(path).map_err(|e| err(path, FileErrorKind::Read(e)))?;
    let file: CalibrationFile = parse_json(&bytes).map_err(|k| err(path, k))?;
    let value =
        |json_path: String, message: String| err(path, FileErrorKind::Value { json_path, message });
    if file.rows != sensor.rows || file.cols != sensor.cols {
        return Err(value(
            "rows".into(),
            format!(
                "the calibration is for {} × {} taxels, the pad has {} × {}",
                file.rows, file.cols, sensor.rows, sensor.cols
            ),
        ));
    }
    let flat = |m: Option<Vec<Vec<f64>>>,
                name: &str,
                check: fn(f64) -> bool|
     -> Result<Vec<f64>, FileError> {
        let Some(m) = m else { return Ok(Vec::new()) };
        if m.len() != sensor.rows {
            return Err(value(
                name.into(),
                format!("{} rows, expected {}", m.len(), sensor.rows),
            ));
        }
        let mut out = Vec::with_capacity(sensor.len());
        for (r, row) in m.into_iter().enumerate() {
            if row.len() != sensor.cols {
                return Err(value(
                    format!("{name}[{r}]"),
                    format!("{} values, expected {}", row.len(), sensor.cols),
                ));
            }
            if let Some(c) = row.iter().position(|&v| !check(v)) {
                return Err(value(
                    format!("{name}[{r}][{c}]"),
                    format!("{} is not allowed here", row[c]),
                ));
            }
            out.extend(row);
        }
        Ok(out)
    };
    let gain = flat(file.gain, "gain", |v| v.is_finite() && v >= 0.0)?;
    let offset_kpa = flat(file.offset_kpa, "offset_kpa", f64::is_finite)?;
    let mut dead = Vec::new();
    if !file.dead.is_empty() {
        dead = vec![false; sensor.len()];
        for (k, &[r, c]) in file.dead.iter().enumerate() {
            if r >= sensor.rows || c >= sensor.cols {
                return Err(value(
                    format!("dead[{k}]"),
                    format!("taxel ({r}, {c}) is not on the pad"),
                ));
            }
            dead[r * sensor.cols + c] = true;
        }
    }
    Ok(Calibration {
        gain,
        offset_kpa,
        dead,
    })
}
