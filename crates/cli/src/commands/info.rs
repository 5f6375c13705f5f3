//! `steinitz info`: the report of a solid, or of what can be known of a
//! mesh that is not one.

use crate::InputOptions;
use anyhow::Result;
use serde_json::{json, Value};
use std::path::Path;
use std::process::ExitCode;
use steinitz_exact::number::{rational_to_f64, rational_to_string};
use steinitz_files::{FileError, Loaded};
use steinitz_solid::{diagnose, measure, SolidError};

/// The report as JSON.
pub fn report_json(path: &Path, l: &Loaded) -> Value {
    let s = &l.solid;
    let m = measure::measures(s);
    let rs = |r: &steinitz_exact::Rational| json!(rational_to_string(r));
    let mut v = json!({
        "file": path.display().to_string(),
        "format": l.kind.to_string(),
        "valid": true,
        "closed": true,
        "vertices": s.vertices().len(),
        "edges": s.edges().len(),
        "faces": s.faces().len(),
        "inner_loops": s.inner_loops(),
        "shells": s.shells().len(),
        "genus": s.shells().iter().map(|sh| sh.genus).collect::<Vec<_>>(),
        "euler_characteristic": s.euler_characteristic() + s.inner_loops() as i64,
        "euler_formula_holds": s.euler_holds(),
        "volume": rs(&m.volume),
        "volume_approx": rational_to_f64(&m.volume),
        "centroid": m.centroid.as_ref().map(|c| c.iter().map(rs).collect::<Vec<_>>()),
        "surface_area": m.area,
        "bbox_min": m.bbox_min.iter().map(rs).collect::<Vec<_>>(),
        "bbox_max": m.bbox_max.iter().map(rs).collect::<Vec<_>>(),
        "file_vertices": l.file_counts.0,
        "file_faces": l.file_counts.1,
        "face_sizes": face_size_histogram(s),
        "max_coordinate_bits": s.vertices().iter().map(steinitz_exact::Point::max_bits).max().unwrap_or(0),
        "canonical_fingerprint": steinitz_dual::canonical::fingerprint(&steinitz_dual::canonical::canonical_form(s)),
        "warnings": l.warnings.iter().map(ToString::to_string).collect::<Vec<_>>(),
    });
    if let Some(snap) = &l.snap {
        v["coordinates"] = json!({
            "exact": snap.exact,
            "snapped": snap.snapped,
            "max_snap_displacement": snap.max_displacement,
            "grid_step": snap.grid.as_ref().map(|g| rational_to_string(&g.step)),
        });
    }
    if let Some(b) = &l.build {
        v["build"] = json!({
            "welded_points": b.welded_points,
            "flipped_faces": b.flipped_faces,
            "merged_faces": b.merged_faces,
            "removed_vertices": b.removed_vertices,
            "triangulated_faces": b.triangulated_faces,
            "planarized": b.planarized.as_ref().map(|p| json!({
                "max_displacement": p.max_displacement,
                "relative_displacement": p.relative_displacement,
                "max_vertex_bits": p.max_vertex_bits,
                "max_plane_bits": p.max_plane_bits,
            })),
        });
        // only when something was repaired: reports of clean meshes stay as they were
        if b.repairs.any() {
            v["repairs"] = repairs_json(&b.repairs);
        }
    }
    v
}

/// The `repairs` object of a report.
fn repairs_json(r: &steinitz_solid::RepairCounts) -> Value {
    json!({
        "split_edges": r.split_edges,
        "split_vertices": r.split_vertices,
        "dissolved_slivers": r.dissolved_slivers,
        "split_faces": r.split_faces,
        "removed_duplicates": r.removed_duplicates,
        "removed_walls": r.removed_walls,
    })
}

/// What reading `path` changed or found, each naming the file, for commands
/// other than `info` (which reports it in full): the readers' warnings, the
/// repairs, a nearby exact realization, triangulated faces.
pub fn load_notes(path: &Path, l: &Loaded) -> Vec<String> {
    let mut out: Vec<String> = l.warnings.iter().map(ToString::to_string).collect();
    let Some(b) = &l.build else {
        return out;
    };
    let name = path.display();
    if b.repairs.any() {
        out.push(format!(
            "{name}: repaired: {}",
            repairs_text(&repairs_json(&b.repairs))
        ));
    }
    if let Some(p) = &b.planarized {
        out.push(format!(
            "{name}: faces were planar only to rounding: an exact nearby realization moved vertices by up to {:.3e} of the diameter",
            p.relative_displacement
        ));
    }
    if !b.triangulated_faces.is_empty() {
        out.push(format!(
            "{name}: {} non-planar faces were triangulated",
            b.triangulated_faces.len()
        ));
    }
    out
}

/// The text line of the repairs in a report's `repairs` object: each
/// repair made, with its count.
fn repairs_text(r: &Value) -> String {
    let n = |k: &str| r[k].as_u64().unwrap_or(0);
    [
        (
            "split_edges",
            "edge of more than two faces split",
            "edges of more than two faces split",
        ),
        (
            "split_vertices",
            "vertex where shells or sheets touch split",
            "vertices where shells or sheets touch split",
        ),
        (
            "dissolved_slivers",
            "zero-area face dissolved",
            "zero-area faces dissolved",
        ),
        (
            "split_faces",
            "face touching itself at a vertex split",
            "faces touching themselves at a vertex split",
        ),
        (
            "removed_duplicates",
            "duplicate face removed",
            "duplicate faces removed",
        ),
        (
            "removed_walls",
            "internal wall (opposite face pair) removed",
            "internal walls (opposite face pairs) removed",
        ),
    ]
    .iter()
    .filter(|(k, _, _)| n(k) > 0)
    .map(|(k, one, many)| format!("{} {}", n(k), if n(k) == 1 { one } else { many }))
    .collect::<Vec<_>>()
    .join(", ")
}

fn face_size_histogram(s: &steinitz_solid::Solid) -> Value {
    let mut h = std::collections::BTreeMap::new();
    for f in s.faces() {
        *h.entry(f.loops[0].len().to_string()).or_insert(0usize) += 1;
    }
    json!(h)
}

/// An exact rational for reading: itself when short, else its value to 10
/// digits with the size of the exact form (the JSON report has it whole).
fn short(exact: &str) -> String {
    if exact.len() <= 40 {
        return exact.to_string();
    }
    let value = steinitz_exact::number::parse_rational(exact)
        .map(|r| rational_to_f64(&r))
        .unwrap_or(f64::NAN);
    format!("≈{value:.10e} (exact: {} digits)", exact.len())
}

fn print_text(path: &Path, v: &Value) {
    println!(
        "{}  ({})",
        path.display(),
        v["format"].as_str().unwrap_or("")
    );
    for w in v["warnings"].as_array().into_iter().flatten() {
        println!("  warning: {}", w.as_str().unwrap_or(""));
    }
    println!(
        "  V {}  E {}  F {}  inner loops {}  shells {}  genus {}",
        v["vertices"], v["edges"], v["faces"], v["inner_loops"], v["shells"], v["genus"]
    );
    println!(
        "  Euler: v - e + f = {} = 2(s - h) + r: {}",
        v["euler_characteristic"],
        if v["euler_formula_holds"] == json!(true) {
            "holds"
        } else {
            "FAILS"
        }
    );
    let volume = v["volume"].as_str().unwrap_or("");
    if volume.len() <= 40 {
        println!("  volume    {volume} (≈ {})", v["volume_approx"]);
    } else {
        println!("  volume    {}", short(volume));
    }
    if let Some(c) = v["centroid"].as_array() {
        let c: Vec<String> = c.iter().filter_map(Value::as_str).map(short).collect();
        println!("  centroid  ({})", c.join(", "));
    }
    println!(
        "  area      ≈ {:.6}",
        v["surface_area"].as_f64().unwrap_or(0.0)
    );
    let b = |k: &str| {
        v[k].as_array()
            .map(|a| {
                a.iter()
                    .filter_map(Value::as_str)
                    .map(short)
                    .collect::<Vec<_>>()
                    .join(", ")
            })
            .unwrap_or_default()
    };
    println!("  bbox      ({}) .. ({})", b("bbox_min"), b("bbox_max"));
    println!("  faces by size {}", v["face_sizes"]);
    if let Some(c) = v.get("coordinates") {
        if c["snapped"].as_u64().unwrap_or(0) > 0 {
            println!(
                "  coordinates: {} exact, {} snapped to the grid {} (moved at most {:.3e})",
                c["exact"],
                c["snapped"],
                c["grid_step"].as_str().unwrap_or("?"),
                c["max_snap_displacement"].as_f64().unwrap_or(0.0)
            );
        } else {
            println!("  coordinates: all {} exact", c["exact"]);
        }
    }
    if let Some(r) = v.get("repairs") {
        println!("  repaired: {}", repairs_text(r));
    }
    if let Some(b) = v.get("build") {
        let n = |k: &str| b[k].as_u64().unwrap_or(0);
        if n("welded_points") + n("flipped_faces") + n("merged_faces") + n("removed_vertices") > 0 {
            println!(
                "  built: {} points welded, {} faces flipped, {} faces merged into coplanar neighbours, {} vertices dropped",
                n("welded_points"), n("flipped_faces"), n("merged_faces"), n("removed_vertices")
            );
        }
        if let Some(p) = b["planarized"].as_object() {
            println!(
                "  faces were planar only to rounding: exact nearby realization within {:.3e} of the diameter ({} bits per vertex at most)",
                p["relative_displacement"].as_f64().unwrap_or(0.0),
                p["max_vertex_bits"]
            );
        }
        if let Some(t) = b["triangulated_faces"].as_array() {
            if !t.is_empty() {
                println!("  {} non-planar faces were triangulated: {:?}", t.len(), t);
            }
        }
    }
    println!(
        "  canonical fingerprint {}",
        v["canonical_fingerprint"].as_str().unwrap_or("")
    );
}

/// The report of a file that is not a valid solid, as JSON: why (`error`,
/// the load's reason) and, for a mesh file, what can be known of it (see
/// [`steinitz_solid::diagnose`]).
pub fn invalid_report_json(path: &Path, error: &SolidError, opts: &InputOptions) -> Result<Value> {
    let mut v = json!({
        "file": path.display().to_string(),
        "valid": false,
        "closed": !matches!(error, SolidError::OpenEdge { .. }),
        "error": error.to_string(),
    });
    // the loader reads every file not named `.json` as a mesh
    let json_file = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("json"));
    if !json_file {
        let raw = steinitz_files::read_mesh(path)?;
        let grid = opts.grid.as_deref().map(crate::args::grid).transpose()?;
        let d = diagnose::diagnose_mesh(&raw, grid, diagnose::EXAMPLES)
            .map_err(|e| anyhow::anyhow!("{}: {e}", path.display()))?;
        v["format"] = json!(raw.format.to_string());
        v["closed"] = json!(d.faces > 0 && d.boundary_edges == 0);
        diagnosis_json(&d, &mut v);
    }
    Ok(v)
}

/// A source line as JSON: `null` when unknown (0).
fn line(l: usize) -> Value {
    if l == 0 {
        Value::Null
    } else {
        json!(l)
    }
}

/// A count and its examples as JSON.
fn found<T>(f: &diagnose::Found<T>, example: impl Fn(&T) -> Value) -> Value {
    json!({"count": f.count, "examples": f.examples.iter().map(example).collect::<Vec<_>>()})
}

/// The diagnosis's keys, added to `v`.
fn diagnosis_json(d: &diagnose::Diagnosis, v: &mut Value) {
    let component = |c: &diagnose::Component| json!({"faces": c.faces, "first_face": c.first_face, "line": line(c.line)});
    let keys = [
        ("file_vertices", json!(d.input_vertices)),
        ("file_faces", json!(d.input_faces)),
        ("vertices", json!(d.vertices)),
        ("welded_points", json!(d.input_vertices - d.vertices)),
        ("unused_vertices", json!(d.unused_vertices)),
        ("faces", json!(d.faces)),
        ("edges", json!(d.edges)),
        ("boundary_edges", json!(d.boundary_edges)),
        ("components", found(&d.components, component)),
        (
            "boundary_loops",
            found(&d.boundary_loops, |l| {
                json!({"length": l.length, "closed": l.closed, "vertices": l.vertices,
                    "face": l.face, "line": line(l.line)})
            }),
        ),
        (
            "non_manifold_edges",
            found(&d.non_manifold_edges, |e| {
                json!({"vertices": e.vertices, "uses": e.uses, "faces": e.faces,
                    "lines": e.lines.iter().map(|&l| line(l)).collect::<Vec<_>>()})
            }),
        ),
        (
            "non_manifold_vertices",
            found(
                &d.non_manifold_vertices,
                |x| json!({"vertex": x.vertex, "line": line(x.line), "fans": x.fans}),
            ),
        ),
        (
            "non_orientable_components",
            found(&d.non_orientable_components, component),
        ),
        (
            "degenerate_faces",
            found(
                &d.degenerate_faces,
                |x| json!({"face": x.face, "line": line(x.line), "reason": x.reason.to_string()}),
            ),
        ),
        (
            "duplicate_faces",
            found(&d.duplicate_faces, |x| {
                json!({"face": x.face, "line": line(x.line), "same_as": x.same_as,
                    "same_as_line": line(x.same_as_line)})
            }),
        ),
        (
            "crossing_pairs",
            found(
                &d.crossing_pairs,
                |x| json!({"faces": x.faces, "lines": x.lines.map(line), "at": x.at_text()}),
            ),
        ),
    ];
    for (k, x) in keys {
        v[k] = x;
    }
}

/// A face for reading: its number, and its line when known.
fn face_name(face: &Value, line: &Value) -> String {
    match line.as_u64() {
        Some(l) => format!("face {face} (line {l})"),
        None => format!("face {face}"),
    }
}

/// `n thing` or `n things`.
fn plural(n: &Value, thing: &str) -> String {
    if n.as_u64() == Some(1) {
        format!("1 {thing}")
    } else {
        format!("{n} {thing}s")
    }
}

/// The examples of one kind, one line each, and how many more there are;
/// `order` says how they are listed.
fn print_examples(v: &Value, what: &str, order: &str, example: impl Fn(&Value) -> String) {
    let count = v["count"].as_u64().unwrap_or(0);
    let examples = v["examples"].as_array().map_or(&[][..], Vec::as_slice);
    match count {
        0 => {
            println!("  {what}: none");
            return;
        }
        1 => println!("  {what}: 1"),
        _ => println!("  {what}: {count}{order}"),
    }
    for x in examples {
        println!("    {}", example(x));
    }
    if count > examples.len() as u64 {
        println!("    … and {} more", count - examples.len() as u64);
    }
}

fn print_invalid_text(message: &str, v: &Value) {
    // the whole message: the file once, "not a valid solid", the reason and the records of binary files
    println!("{message}");
    for w in v["warnings"].as_array().into_iter().flatten() {
        println!("  warning: {}", w.as_str().unwrap_or(""));
    }
    if v.get("components").is_none() {
        return;
    }
    println!(
        "  file: {} vertices, {} faces ({})",
        v["file_vertices"],
        v["file_faces"],
        v["format"].as_str().unwrap_or("")
    );
    println!(
        "  welded: {} distinct points ({} welded, {} unused), {} faces of 3 or more distinct vertices, {} edges",
        v["vertices"], v["welded_points"], v["unused_vertices"], v["faces"], v["edges"]
    );
    print_edge_defects(v);
    print_face_defects(v);
}

/// A list of integers for reading: separated by spaces.
fn ints(x: &Value) -> String {
    x.as_array()
        .map(|a| a.iter().map(Value::to_string).collect::<Vec<_>>().join(" "))
        .unwrap_or_default()
}

/// Components, boundary, non-manifold edges and vertices, orientability.
fn print_edge_defects(v: &Value) {
    print_examples(&v["components"], "components", " (largest first)", |c| {
        format!(
            "{}, from {}",
            plural(&c["faces"], "face"),
            face_name(&c["first_face"], &c["line"])
        )
    });
    println!("  boundary edges (on one face): {}", v["boundary_edges"]);
    print_examples(
        &v["boundary_loops"],
        "boundary loops",
        " (longest first)",
        |l| {
            let length = l["length"].as_u64().unwrap_or(0);
            let shown = l["vertices"].as_array().map_or(0, Vec::len) as u64;
            format!(
                "{}{}, along {}: vertices {}{}",
                plural(&l["length"], "edge"),
                if l["closed"] == json!(true) {
                    ""
                } else {
                    " (open chain)"
                },
                face_name(&l["face"], &l["line"]),
                ints(&l["vertices"]),
                if shown < length + u64::from(l["closed"] != json!(true)) {
                    " …"
                } else {
                    ""
                }
            )
        },
    );
    print_examples(
        &v["non_manifold_edges"],
        "non-manifold edges (on 3 or more faces)",
        "",
        |e| {
            format!(
                "edge {} on {} faces: faces {}",
                ints(&e["vertices"]).replace(' ', "-"),
                e["uses"],
                ints(&e["faces"])
            )
        },
    );
    print_examples(
        &v["non_manifold_vertices"],
        "non-manifold vertices",
        "",
        |x| {
            let at = x["line"]
                .as_u64()
                .map(|l| format!(" (line {l})"))
                .unwrap_or_default();
            format!(
                "vertex {}{at}: its faces form {} separate fans",
                x["vertex"], x["fans"]
            )
        },
    );
    print_examples(
        &v["non_orientable_components"],
        "non-orientable components",
        "",
        |c| {
            format!(
                "the component of {}",
                face_name(&c["first_face"], &c["line"])
            )
        },
    );
}

/// Degenerate, duplicate and crossing faces.
fn print_face_defects(v: &Value) {
    print_examples(&v["degenerate_faces"], "degenerate faces", "", |x| {
        format!(
            "{}: {}",
            face_name(&x["face"], &x["line"]),
            x["reason"].as_str().unwrap_or("")
        )
    });
    print_examples(&v["duplicate_faces"], "duplicate faces", "", |x| {
        format!(
            "{}: the vertices of {}",
            face_name(&x["face"], &x["line"]),
            face_name(&x["same_as"], &x["same_as_line"])
        )
    });
    print_examples(&v["crossing_pairs"], "crossing face pairs", "", |x| {
        let (f, l) = (&x["faces"], &x["lines"]);
        let (a, b) = (face_name(&f[0], &l[0]), face_name(&f[1], &l[1]));
        let at = x["at"].as_str().unwrap_or("");
        if f[0] == f[1] {
            format!("{a} meets itself at {at}")
        } else {
            format!("{a} and {b} at {at}")
        }
    });
}

/// Runs `info`.
pub fn run(path: &Path, json_out: bool, opts: &InputOptions) -> Result<ExitCode> {
    match super::load_quietly(path, opts) {
        Ok(l) => {
            let v = report_json(path, &l);
            if json_out {
                println!("{}", serde_json::to_string(&v)?);
            } else {
                print_text(path, &v);
            }
            Ok(ExitCode::SUCCESS)
        }
        Err(e) => {
            // an invalid solid still gets a report: why, and what can be known of it
            let Some(FileError::Solid { source, detail, .. }) = e.downcast_ref::<FileError>()
            else {
                return Err(e);
            };
            let mut v = invalid_report_json(path, source, opts)?;
            v["warnings"] = json!(detail
                .warnings
                .iter()
                .map(ToString::to_string)
                .collect::<Vec<_>>());
            if json_out {
                println!("{}", serde_json::to_string(&v)?);
            } else {
                print_invalid_text(&e.to_string(), &v);
            }
            Ok(ExitCode::from(1))
        }
    }
}
