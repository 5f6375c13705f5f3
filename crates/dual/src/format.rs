//! The versioned JSON forms of the SDR and the ASDR (see `docs/formats.md`).
//!
//! Exact numbers: integers that fit in 53 bits are JSON numbers, wider ones
//! are strings of decimal digits; rationals are strings `"p"` or `"p/q"`.
//! Readers accept either form for any integer.

use crate::asdr::{Asdr, AsdrArc, AsdrVertex};
use crate::fcg::{Fcg, FcgArc, FcgNode, Sdr};
use serde_json::{json, Value};
use steinitz_exact::number::{parse_rational, rational_to_string};
use steinitz_exact::{Int, Plane, Point, Rational};

/// The `format` field of an SDR file.
pub const SDR_FORMAT: &str = "steinitz-sdr";
/// The `format` field of an ASDR file.
pub const ASDR_FORMAT: &str = "steinitz-asdr";
/// The version written; readers accept this version only.
pub const VERSION: u64 = 1;

/// Why a JSON document is not a valid SDR/ASDR, naming the JSON path.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{path}: {reason}")]
pub struct FormatError {
    /// Where in the document, like `faces[3].dual[1]`.
    pub path: String,
    /// What is wrong there.
    pub reason: String,
}

fn err(path: impl Into<String>, reason: impl Into<String>) -> FormatError {
    FormatError {
        path: path.into(),
        reason: reason.into(),
    }
}

/// An integer as JSON: a number when it fits 53 bits, else a string.
pub fn int_json(v: &Int) -> Value {
    if steinitz_exact::number::bits(v) <= 53 {
        let x: i64 = i64::try_from(v).expect("53 bits fit i64");
        json!(x)
    } else {
        json!(v.to_string())
    }
}

fn rat_json(r: &Rational) -> Value {
    json!(rational_to_string(r))
}

/// An exact integer from a JSON number or a string of digits; errors name `path`.
pub fn read_int(v: &Value, path: &str) -> Result<Int, FormatError> {
    match v {
        Value::Number(n) => n
            .as_i64()
            .map(Int::from)
            .ok_or_else(|| err(path, "expected an integer")),
        Value::String(s) => s
            .parse()
            .map_err(|_| err(path, format!("\"{s}\" is not an integer"))),
        _ => Err(err(path, "expected an integer (number or string)")),
    }
}

/// A plane from a JSON array of its 4 integer coefficients `[A, B, C, D]`
/// (`A x + B y + C z = D`, normalized by [`Plane::new`]); errors name `path`.
pub fn read_plane(v: &Value, path: &str) -> Result<Plane, FormatError> {
    let a = v
        .as_array()
        .filter(|a| a.len() == 4)
        .ok_or_else(|| err(path, "expected 4 integers"))?;
    let k: Vec<Int> = a
        .iter()
        .enumerate()
        .map(|(j, x)| read_int(x, &format!("{path}[{j}]")))
        .collect::<Result<_, _>>()?;
    Plane::new(k[0].clone(), k[1].clone(), k[2].clone(), k[3].clone())
        .ok_or_else(|| err(path, "zero normal"))
}

/// An exact rational from a JSON integer or a `"p/q"` / decimal string; errors name `path`.
pub fn read_rat(v: &Value, path: &str) -> Result<Rational, FormatError> {
    match v {
        Value::Number(n) => n.as_i64().map(Rational::from).ok_or_else(|| {
            err(
                path,
                "expected an exact number: write non-integers as \"p/q\" strings",
            )
        }),
        Value::String(s) => {
            parse_rational(s).ok_or_else(|| err(path, format!("\"{s}\" is not an exact rational")))
        }
        _ => Err(err(path, "expected a rational \"p/q\"")),
    }
}

fn read_vec3(v: &Value, path: &str) -> Result<[Rational; 3], FormatError> {
    let a = v
        .as_array()
        .filter(|a| a.len() == 3)
        .ok_or_else(|| err(path, "expected 3 numbers"))?;
    Ok([
        read_rat(&a[0], &format!("{path}[0]"))?,
        read_rat(&a[1], &format!("{path}[1]"))?,
        read_rat(&a[2], &format!("{path}[2]"))?,
    ])
}

fn read_index(v: &Value, path: &str, bound: usize) -> Result<usize, FormatError> {
    let i = v
        .as_u64()
        .ok_or_else(|| err(path, "expected a non-negative index"))? as usize;
    if i >= bound {
        return Err(err(path, format!("index {i} out of range (0..{bound})")));
    }
    Ok(i)
}

/// The `faces` pair of an arc: two face indices below `bound`.
fn read_face_pair(arc: &Value, path: &str, bound: usize) -> Result<[usize; 2], FormatError> {
    let f = array(arc, "faces", path)?;
    if f.len() != 2 {
        return Err(err(format!("{path}.faces"), "expected 2 faces"));
    }
    Ok([
        read_index(&f[0], path, bound)?,
        read_index(&f[1], path, bound)?,
    ])
}

fn field<'a>(v: &'a Value, key: &str, path: &str) -> Result<&'a Value, FormatError> {
    v.get(key)
        .ok_or_else(|| err(path, format!("missing field \"{key}\"")))
}

fn array<'a>(v: &'a Value, key: &str, path: &str) -> Result<&'a Vec<Value>, FormatError> {
    field(v, key, path)?
        .as_array()
        .ok_or_else(|| err(format!("{path}.{key}"), "expected an array"))
}

fn header(v: &Value, want: &str) -> Result<(), FormatError> {
    let f = field(v, "format", "$")?.as_str().unwrap_or("");
    if f != want {
        return Err(err(
            "$.format",
            format!("expected \"{want}\", found \"{f}\""),
        ));
    }
    let ver = field(v, "version", "$")?.as_u64().unwrap_or(0);
    if ver != VERSION {
        return Err(err(
            "$.version",
            format!("version {ver} is not supported (this is version {VERSION})"),
        ));
    }
    Ok(())
}

fn nodes_json(fcg: &Fcg) -> Value {
    Value::Array(
        fcg.nodes
            .iter()
            .map(|n| {
                let c = n.plane.coefficients();
                let d = n.dual.coords();
                json!({
                    "plane": [int_json(&c[0]), int_json(&c[1]), int_json(&c[2]), int_json(&c[3])],
                    "dual": [rat_json(&d[0]), rat_json(&d[1]), rat_json(&d[2])],
                    "origin_inside": n.origin_inside,
                })
            })
            .collect(),
    )
}

fn read_nodes(v: &Value) -> Result<Vec<FcgNode>, FormatError> {
    array(v, "faces", "$")?
        .iter()
        .enumerate()
        .map(|(i, f)| {
            let path = format!("faces[{i}]");
            let dual = Point::from_rationals(&read_vec3(
                field(f, "dual", &path)?,
                &format!("{path}.dual"),
            )?);
            let inside = field(f, "origin_inside", &path)?
                .as_bool()
                .ok_or_else(|| err(format!("{path}.origin_inside"), "expected true or false"))?;
            let node = FcgNode::from_dual(dual, inside)
                .ok_or_else(|| err(format!("{path}.dual"), "the dual point is the origin"))?;
            if let Some(p) = f.get("plane") {
                let plane = read_plane(p, &format!("{path}.plane"))?;
                if plane != node.plane {
                    return Err(err(
                        format!("{path}.plane"),
                        "the plane disagrees with the dual point and side",
                    ));
                }
            }
            Ok(node)
        })
        .collect()
}

/// The SDR as a JSON document.
pub fn sdr_to_json(sdr: &Sdr) -> Value {
    json!({
        "format": SDR_FORMAT,
        "version": VERSION,
        "origin": sdr.origin.iter().map(rat_json).collect::<Vec<_>>(),
        "faces": nodes_json(&sdr.fcg),
        "arcs": sdr.fcg.arcs.iter().map(|a| json!({"faces": a.faces, "edges": a.edges})).collect::<Vec<_>>(),
    })
}

/// Reads an SDR document.
pub fn sdr_from_json(v: &Value) -> Result<Sdr, FormatError> {
    header(v, SDR_FORMAT)?;
    let origin = read_vec3(field(v, "origin", "$")?, "origin")?;
    let nodes = read_nodes(v)?;
    let n = nodes.len();
    let arcs = array(v, "arcs", "$")?
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let path = format!("arcs[{i}]");
            let faces = read_face_pair(a, &path, n)?;
            let edges = field(a, "edges", &path)?
                .as_u64()
                .filter(|&e| e > 0)
                .ok_or_else(|| err(format!("{path}.edges"), "expected a positive count"))?
                as usize;
            Ok(FcgArc { faces, edges })
        })
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Sdr {
        origin,
        fcg: Fcg { nodes, arcs },
    })
}

/// The ASDR as a JSON document.
pub fn asdr_to_json(asdr: &Asdr) -> Value {
    json!({
        "format": ASDR_FORMAT,
        "version": VERSION,
        "origin": asdr.origin.iter().map(rat_json).collect::<Vec<_>>(),
        "faces": nodes_json(&asdr.fcg),
        "vertices": asdr.vertices.iter().map(|v| json!({"cycle": v.cycle})).collect::<Vec<_>>(),
        "arcs": asdr.arcs.iter().map(|a| json!({"faces": a.faces, "edges": a.edges})).collect::<Vec<_>>(),
    })
}

/// Reads an ASDR document (and checks its internal consistency).
pub fn asdr_from_json(v: &Value) -> Result<Asdr, FormatError> {
    header(v, ASDR_FORMAT)?;
    let origin = read_vec3(field(v, "origin", "$")?, "origin")?;
    let nodes = read_nodes(v)?;
    let nf = nodes.len();
    let verts = array(v, "vertices", "$")?;
    let nv = verts.len();
    let vertices = verts
        .iter()
        .enumerate()
        .map(|(i, x)| {
            let path = format!("vertices[{i}].cycle");
            let c = array(x, "cycle", &format!("vertices[{i}]"))?;
            let cycle = c
                .iter()
                .enumerate()
                .map(|(j, f)| read_index(f, &format!("{path}[{j}]"), nf))
                .collect::<Result<Vec<_>, _>>()?;
            if cycle.len() < 3 {
                return Err(err(path, "a vertex needs at least 3 faces"));
            }
            Ok(AsdrVertex { cycle })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let arcs = array(v, "arcs", "$")?
        .iter()
        .enumerate()
        .map(|(i, a)| {
            let path = format!("arcs[{i}]");
            let faces = read_face_pair(a, &path, nf)?;
            let edges = array(a, "edges", &path)?
                .iter()
                .enumerate()
                .map(|(j, e)| {
                    let p = format!("{path}.edges[{j}]");
                    let e = e
                        .as_array()
                        .filter(|e| e.len() == 2)
                        .ok_or_else(|| err(&p, "expected [u, v]"))?;
                    Ok([read_index(&e[0], &p, nv)?, read_index(&e[1], &p, nv)?])
                })
                .collect::<Result<Vec<_>, FormatError>>()?;
            Ok(AsdrArc { faces, edges })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let fcg_arcs = arcs
        .iter()
        .map(|a| FcgArc {
            faces: a.faces,
            edges: a.edges.len(),
        })
        .collect();
    let asdr = Asdr {
        origin,
        fcg: Fcg {
            nodes,
            arcs: fcg_arcs,
        },
        vertices,
        arcs,
    };
    asdr.check().map_err(|e| err("$", e.to_string()))?;
    Ok(asdr)
}
