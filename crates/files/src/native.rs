//! The native lossless JSON form of a solid (`docs/formats.md`).

use serde_json::{json, Value};
use steinitz_dual::format::{int_json, read_plane, read_rat, FormatError};
use steinitz_exact::number::rational_to_string;
use steinitz_exact::Point;
use steinitz_solid::{Face, Solid};

/// The `format` field of a native solid file.
pub const SOLID_FORMAT: &str = "steinitz-solid";
/// The version written and read.
pub const VERSION: u64 = 1;

fn err(path: impl Into<String>, reason: impl Into<String>) -> FormatError {
    FormatError {
        path: path.into(),
        reason: reason.into(),
    }
}

/// The solid as a JSON document: exact vertices (rationals as strings),
/// faces with their planes and loops.
pub fn solid_to_json(solid: &Solid) -> Value {
    json!({
        "format": SOLID_FORMAT,
        "version": VERSION,
        "vertices": solid.vertices().iter().map(|p| p.coords().iter().map(|c| json!(rational_to_string(c))).collect::<Vec<_>>()).collect::<Vec<_>>(),
        "faces": solid.faces().iter().map(|f| {
            let c = f.plane.coefficients();
            json!({"plane": [int_json(&c[0]), int_json(&c[1]), int_json(&c[2]), int_json(&c[3])], "loops": f.loops})
        }).collect::<Vec<_>>(),
    })
}

/// Reads a native solid document and validates it (topology and geometry).
pub fn solid_from_json(v: &Value) -> Result<Solid, FormatError> {
    let ver = v.get("version").and_then(Value::as_u64).unwrap_or(0);
    if ver != VERSION {
        return Err(err("$.version", format!("version {ver} is not supported")));
    }
    let vs = v
        .get("vertices")
        .and_then(Value::as_array)
        .ok_or_else(|| err("$", "missing \"vertices\" array"))?;
    let mut points = Vec::with_capacity(vs.len());
    for (i, p) in vs.iter().enumerate() {
        let a = p
            .as_array()
            .filter(|a| a.len() == 3)
            .ok_or_else(|| err(format!("vertices[{i}]"), "expected 3 coordinates"))?;
        let mut c = Vec::with_capacity(3);
        for (j, x) in a.iter().enumerate() {
            let path = format!("vertices[{i}][{j}]");
            let r = read_rat(x, &path)?;
            c.push(r);
        }
        points.push(Point::from_rationals(&[
            c[0].clone(),
            c[1].clone(),
            c[2].clone(),
        ]));
    }
    let fs = v
        .get("faces")
        .and_then(Value::as_array)
        .ok_or_else(|| err("$", "missing \"faces\" array"))?;
    let mut faces = Vec::with_capacity(fs.len());
    for (i, f) in fs.iter().enumerate() {
        let path = format!("faces[{i}]");
        let plane = read_plane(
            f.get("plane").unwrap_or(&Value::Null),
            &format!("{path}.plane"),
        )?;
        let loops_v = f
            .get("loops")
            .and_then(Value::as_array)
            .ok_or_else(|| err(format!("{path}.loops"), "expected an array of loops"))?;
        let mut loops = Vec::new();
        for (j, l) in loops_v.iter().enumerate() {
            let l = l
                .as_array()
                .ok_or_else(|| err(format!("{path}.loops[{j}]"), "expected vertex indices"))?;
            let mut lp = Vec::new();
            for (k2, x) in l.iter().enumerate() {
                let idx = x
                    .as_u64()
                    .ok_or_else(|| err(format!("{path}.loops[{j}][{k2}]"), "expected an index"))?
                    as usize;
                if idx >= points.len() {
                    return Err(err(
                        format!("{path}.loops[{j}][{k2}]"),
                        format!("vertex {idx} out of range (0..{})", points.len()),
                    ));
                }
                lp.push(idx);
            }
            loops.push(lp);
        }
        if loops.is_empty() {
            return Err(err(format!("{path}.loops"), "a face needs an outer loop"));
        }
        faces.push(Face { plane, loops });
    }
    let solid = Solid::from_faces(points, faces).map_err(|e| err("$", e.to_string()))?;
    solid
        .check_geometry()
        .map_err(|e| err("$", e.to_string()))?;
    Ok(solid)
}
