//! OFF (Object File Format, Geomview): reader and writer.
//!
//! Read: the header keyword `OFF` (or `COFF`, `NOFF`, `CNOFF`, `STOFF`, ...
//! and also no keyword at all), the counts `nV nF [nE]` on the keyword's line
//! (as OpenSCAD writes) or on the next line, `#` comments anywhere, blank
//! lines, `x y z` per vertex (extra values such as colours or normals are
//! ignored), `k i1 .. ik` per face (values after the indices, e.g. colours,
//! are ignored). Written: `OFF`, one `# comment` line per comment line,
//! `nV nF 0`, then vertices and faces.

use crate::error::{Ctx, ReadError, ReadErrorKind};
use crate::text::{
    capped_capacity, check_index, parse_coordinate, parse_count, parse_integer, push_f64, Lines,
};
use crate::{Format, MeshOut, Precision, RawMesh};

fn bad_header(reason: String) -> ReadErrorKind {
    ReadErrorKind::BadHeader {
        format: "OFF",
        reason,
    }
}

/// Whether `kw` is an OFF header keyword with optional 3D prefixes
/// (`ST` texture coordinates, `C` colours, `N` normals).
fn is_off_keyword(kw: &str) -> bool {
    match kw.strip_suffix("OFF") {
        Some(prefix) => {
            let prefix = prefix.strip_prefix("ST").unwrap_or(prefix);
            prefix.len() <= 2 && prefix.chars().all(|c| c == 'C' || c == 'N')
        }
        None => false,
    }
}

/// Reads an OFF file.
pub(crate) fn read(bytes: &[u8], ctx: Ctx<'_>) -> Result<RawMesh, ReadError> {
    let mut lines = Lines::new(bytes, Some(b'#'));
    let first = lines
        .next_line()
        .map_err(|e| ctx.line_err(e))?
        .ok_or_else(|| ctx.whole(ReadErrorKind::Empty))?;
    let mut tokens: Vec<&str> = first.text.split_ascii_whitespace().collect();
    let mut counts_line = first.number;
    if is_off_keyword(tokens[0]) {
        tokens.remove(0);
        if tokens.is_empty() {
            let next = lines
                .next_line()
                .map_err(|e| ctx.line_err(e))?
                .ok_or_else(|| {
                    ctx.at_line(
                        first.number,
                        bad_header("file ends before the counts nV nF nE".into()),
                    )
                })?;
            tokens = next.text.split_ascii_whitespace().collect();
            counts_line = next.number;
        }
    } else if tokens[0].ends_with("OFF") {
        return Err(ctx.at_line(
            first.number,
            bad_header(format!(
                "unsupported variant \"{}\" (only 3D OFF is read)",
                tokens[0]
            )),
        ));
    } else if tokens[0].parse::<u64>().is_err() {
        return Err(ctx.at_line(
            first.number,
            bad_header(format!("expected \"OFF\", found \"{}\"", tokens[0])),
        ));
    }
    if tokens.len() < 2 || tokens.len() > 3 {
        return Err(ctx.at_line(
            counts_line,
            bad_header(format!(
                "expected the counts \"nV nF nE\", found \"{}\"",
                tokens.join(" ")
            )),
        ));
    }
    let nv = parse_count(tokens[0], "vertex count").map_err(|k| ctx.at_line(counts_line, k))?;
    let nf = parse_count(tokens[1], "face count").map_err(|k| ctx.at_line(counts_line, k))?;
    if let Some(t) = tokens.get(2) {
        parse_count(t, "edge count").map_err(|k| ctx.at_line(counts_line, k))?;
    }
    if nv > u32::MAX as usize {
        return Err(ctx.at_line(counts_line, ReadErrorKind::TooManyVertices));
    }

    let mut positions = Vec::with_capacity(capped_capacity(nv, bytes.len(), 6));
    let mut vertex_lines = Vec::with_capacity(positions.capacity());
    for i in 0..nv {
        let line = lines
            .next_line()
            .map_err(|e| ctx.line_err(e))?
            .ok_or_else(|| {
                ctx.whole(ReadErrorKind::Truncated {
                    read: i,
                    declared: nv,
                    what: "vertices".into(),
                })
            })?;
        let mut p = [0.0; 3];
        let mut it = line.text.split_ascii_whitespace();
        for (k, c) in p.iter_mut().enumerate() {
            let token = it.next().ok_or_else(|| {
                ctx.at_line(
                    line.number,
                    ReadErrorKind::CoordinateCount {
                        expected: 3,
                        found: k,
                    },
                )
            })?;
            *c = parse_coordinate(token).map_err(|e| ctx.at_line(line.number, e))?;
        }
        positions.push(p);
        vertex_lines.push(line.number);
    }

    let mut faces = Vec::with_capacity(capped_capacity(nf, bytes.len(), 8));
    let mut face_lines = Vec::with_capacity(faces.capacity());
    for i in 0..nf {
        let line = lines
            .next_line()
            .map_err(|e| ctx.line_err(e))?
            .ok_or_else(|| {
                ctx.whole(ReadErrorKind::Truncated {
                    read: i,
                    declared: nf,
                    what: "faces".into(),
                })
            })?;
        let at = |k| ctx.at_line(line.number, k);
        let mut it = line.text.split_ascii_whitespace();
        let k = parse_count(it.next().unwrap_or_default(), "face vertex count").map_err(at)?;
        if k < 3 {
            return Err(at(ReadErrorKind::FaceTooShort(k)));
        }
        let mut face = Vec::with_capacity(k.min(line.text.len()));
        for found in 0..k {
            let token = it
                .next()
                .ok_or_else(|| at(ReadErrorKind::FaceIndexCount { declared: k, found }))?;
            let index = parse_integer(token, "vertex index").map_err(at)?;
            face.push(check_index(index, nv).map_err(at)?);
        }
        faces.push(face);
        face_lines.push(line.number);
    }
    if let Some(line) = lines.next_line().map_err(|e| ctx.line_err(e))? {
        return Err(ctx.at_line(
            line.number,
            ReadErrorKind::TrailingData(format!("{nf} declared faces")),
        ));
    }
    Ok(RawMesh {
        positions,
        faces,
        face_lines,
        vertex_lines,
        precision: Precision::F64,
        format: Format::Off,
    })
}

/// Writes an (already validated) mesh as OFF text.
pub(crate) fn write(mesh: &MeshOut<'_>) -> String {
    let mut out = String::from("OFF\n");
    if let Some(c) = mesh.comment {
        for l in c.lines() {
            out.push_str("# ");
            out.push_str(l);
            out.push('\n');
        }
    }
    out.push_str(&format!(
        "{} {} 0\n",
        mesh.positions.len(),
        mesh.faces.len()
    ));
    for p in mesh.positions {
        push_f64(&mut out, p[0]);
        out.push(' ');
        push_f64(&mut out, p[1]);
        out.push(' ');
        push_f64(&mut out, p[2]);
        out.push('\n');
    }
    for f in mesh.faces {
        out.push_str(&f.len().to_string());
        for i in f {
            out.push(' ');
            out.push_str(&i.to_string());
        }
        out.push('\n');
    }
    out
}
