//! The versioned JSON forms of the SDR and the ASDR (see `docs/formats.md`).
//!
//! Exact numbers: integers that fit in 53 bits are JSON numbers, wider ones
//! are strings of decimal digits ([`JsonInt`]); rationals are strings `"p"`
//! or `"p/q"` ([`JsonRational`]). Readers accept either form for any
//! integer. Object keys are written in alphabetical order.
//!
//! The documents are read by serde into typed forms, then checked (indices
//! in range, planes agreeing with dual points). A [`JsonDocumentError`] says
//! where — the line and column of the text where reading stopped (for
//! problems found while reading), and the JSON path — and why.

use crate::asdr::{Asdr, AsdrArc, AsdrVertex};
use crate::fcg::{Fcg, FcgArc, FcgNode, Sdr};
use serde::de::{self, DeserializeOwned, Deserializer, Visitor};
use serde::{Deserialize, Serialize, Serializer};
use serde_json::Value;
use std::fmt;
use steinitz_exact::number::{parse_rational, rational_to_string};
use steinitz_exact::{Int, Plane, Point, Rational};

/// The `format` field of an SDR file.
pub const SDR_FORMAT: &str = "steinitz-sdr";
/// The `format` field of an ASDR file.
pub const ASDR_FORMAT: &str = "steinitz-asdr";
/// The version written; readers accept this version only.
pub const VERSION: u64 = 1;

/// A place in a JSON text.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct TextPosition {
    /// 1-based line.
    pub line: usize,
    /// 1-based column (in characters of the line).
    pub column: usize,
}

/// Why a JSON document (an SDR, an ASDR, or another exact JSON form read
/// with [`read_document`]) is not valid: where, and why.
///
/// Displays as `line 3, column 14: faces[2].dual[1]: "x/y" is not an exact
/// rational` when read from text, `faces[2].dual[1]: …` for a document
/// given as a [`Value`] or for a check made after reading, and
/// ``line 2, column 13: expected `:` `` for text that is not JSON.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub struct JsonDocumentError {
    /// Where in the text reading stopped, for problems found while reading
    /// text (not for checks made afterwards, such as an index beyond the
    /// faces).
    pub position: Option<TextPosition>,
    /// Where in the document, like `faces[3].dual[1]` (`$` is the whole
    /// document); empty when the text is not JSON.
    pub path: String,
    /// What is wrong there.
    pub reason: String,
}

impl fmt::Display for JsonDocumentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(p) = self.position {
            write!(f, "line {}, column {}: ", p.line, p.column)?;
        }
        if !self.path.is_empty() {
            write!(f, "{}: ", self.path)?;
        }
        f.write_str(&self.reason)
    }
}

/// An error found after reading, at `path`.
fn err(path: impl Into<String>, reason: impl Into<String>) -> JsonDocumentError {
    JsonDocumentError {
        position: None,
        path: path.into(),
        reason: reason.into(),
    }
}

/// A serde error found while reading text, with the path it was found at.
fn located(e: serde_path_to_error::Error<serde_json::Error>) -> JsonDocumentError {
    let path = e.path().to_string();
    in_text(path, e.into_inner())
}

/// A `serde_json` error found at `path` while reading text.
fn in_text(path: String, inner: serde_json::Error) -> JsonDocumentError {
    // serde_json ends its message with the place; it is said once, first
    let message = inner.to_string();
    let place = format!(" at line {} column {}", inner.line(), inner.column());
    let reason = message.strip_suffix(&place).unwrap_or(&message).to_string();
    let path = match inner.classify() {
        serde_json::error::Category::Data if path == "." => "$".to_string(),
        serde_json::error::Category::Data => path,
        // not JSON at all: no path to name
        _ => String::new(),
    };
    JsonDocumentError {
        position: (inner.line() > 0).then(|| TextPosition {
            line: inner.line(),
            column: inner.column(),
        }),
        path,
        reason,
    }
}

/// Reads a JSON text into `T` (any serde type), naming the line, column
/// and path of the first problem.
pub fn read_document<T: DeserializeOwned>(text: &str) -> Result<T, JsonDocumentError> {
    let mut de = serde_json::Deserializer::from_str(text);
    let value = serde_path_to_error::deserialize(&mut de).map_err(located)?;
    de.end().map_err(|e| in_text(String::new(), e))?;
    Ok(value)
}

/// Reads a JSON value into `T`, naming the path of the first problem.
pub fn document_from_value<T: DeserializeOwned>(v: &Value) -> Result<T, JsonDocumentError> {
    serde_path_to_error::deserialize(v).map_err(|e| {
        let path = e.path().to_string();
        err(
            if path == "." { "$".to_string() } else { path },
            e.into_inner().to_string(),
        )
    })
}

/// A document as text or as a parsed value.
#[derive(Clone, Copy)]
enum Source<'a> {
    Text(&'a str),
    Value(&'a Value),
}

impl Source<'_> {
    fn read<T: DeserializeOwned>(self) -> Result<T, JsonDocumentError> {
        match self {
            Source::Text(t) => read_document(t),
            Source::Value(v) => document_from_value(v),
        }
    }
}

/// An exact integer as JSON: a number when it fits 53 bits, else a string
/// of decimal digits; read from either (numbers must be integers).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JsonInt(pub Int);

impl Serialize for JsonInt {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        if steinitz_exact::number::bits(&self.0) <= 53 {
            s.serialize_i64(i64::try_from(&self.0).expect("53 bits fit i64"))
        } else {
            s.serialize_str(&self.0.to_string())
        }
    }
}

impl<'de> Deserialize<'de> for JsonInt {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<JsonInt, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = JsonInt;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("an integer (number or string)")
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<JsonInt, E> {
                Ok(JsonInt(Int::from(v)))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<JsonInt, E> {
                Ok(JsonInt(Int::from(v)))
            }
            fn visit_f64<E: de::Error>(self, _: f64) -> Result<JsonInt, E> {
                Err(E::custom("expected an integer"))
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<JsonInt, E> {
                s.parse()
                    .map(JsonInt)
                    .map_err(|_| E::custom(format!("\"{s}\" is not an integer")))
            }
        }
        d.deserialize_any(V)
    }
}

/// An exact rational as JSON: written as a string `"p"` or `"p/q"`; read
/// from such a string, a decimal string, or an integer number.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JsonRational(pub Rational);

impl Serialize for JsonRational {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&rational_to_string(&self.0))
    }
}

impl<'de> Deserialize<'de> for JsonRational {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<JsonRational, D::Error> {
        struct V;
        impl Visitor<'_> for V {
            type Value = JsonRational;
            fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
                f.write_str("a rational \"p/q\"")
            }
            fn visit_i64<E: de::Error>(self, v: i64) -> Result<JsonRational, E> {
                Ok(JsonRational(Rational::from(v)))
            }
            fn visit_u64<E: de::Error>(self, v: u64) -> Result<JsonRational, E> {
                Ok(JsonRational(Rational::from(Int::from(v))))
            }
            fn visit_f64<E: de::Error>(self, _: f64) -> Result<JsonRational, E> {
                Err(E::custom(
                    "expected an exact number: write non-integers as \"p/q\" strings",
                ))
            }
            fn visit_str<E: de::Error>(self, s: &str) -> Result<JsonRational, E> {
                parse_rational(s)
                    .map(JsonRational)
                    .ok_or_else(|| E::custom(format!("\"{s}\" is not an exact rational")))
            }
        }
        d.deserialize_any(V)
    }
}

/// A plane as JSON: the array of its 4 integer coefficients `[A, B, C, D]`
/// (`A x + B y + C z = D`, normalized by [`Plane::new`] when read; a zero
/// normal is an error).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct JsonPlane(pub Plane);

impl Serialize for JsonPlane {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let c = self.0.coefficients();
        [0, 1, 2, 3].map(|i| JsonInt(c[i].clone())).serialize(s)
    }
}

impl<'de> Deserialize<'de> for JsonPlane {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<JsonPlane, D::Error> {
        let [a, b, c, k] = exactly::<D, JsonInt, 4>(d, "expected 4 integers")?;
        Plane::new(a.0, b.0, c.0, k.0)
            .map(JsonPlane)
            .ok_or_else(|| de::Error::custom("zero normal"))
    }
}

/// Reads an array of exactly `N` elements; `message` says what else was
/// expected.
pub fn exactly<'de, D, T, const N: usize>(d: D, message: &str) -> Result<[T; N], D::Error>
where
    D: Deserializer<'de>,
    T: Deserialize<'de>,
{
    let items = Vec::<T>::deserialize(d)?;
    <[T; N]>::try_from(items).map_err(|_| de::Error::custom(message))
}

fn three_numbers<'de, D: Deserializer<'de>>(d: D) -> Result<[JsonRational; 3], D::Error> {
    exactly(d, "expected 3 numbers")
}

fn two_faces<'de, D: Deserializer<'de>>(d: D) -> Result<[usize; 2], D::Error> {
    exactly(d, "expected 2 faces")
}

fn positive_count<'de, D: Deserializer<'de>>(d: D) -> Result<usize, D::Error> {
    match u64::deserialize(d)? {
        0 => Err(de::Error::custom("expected a positive count")),
        n => Ok(n as usize),
    }
}

/// The two ends `[u, v]` of an ASDR arc edge.
struct EdgeEnds([usize; 2]);

impl Serialize for EdgeEnds {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.0.serialize(s)
    }
}

impl<'de> Deserialize<'de> for EdgeEnds {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<EdgeEnds, D::Error> {
        exactly(d, "expected [u, v]").map(EdgeEnds)
    }
}

/// The `format` and `version` of a document, read before the rest.
#[derive(Deserialize)]
#[serde(expecting = "a JSON object")]
struct Header {
    format: Option<String>,
    version: Option<u64>,
}

/// The `format` field of a JSON document, if it has one (to tell which
/// reader it needs).
pub fn document_format(text: &str) -> Result<Option<String>, JsonDocumentError> {
    Ok(read_document::<Header>(text)?.format)
}

/// Checks the header before anything else, so that another version is
/// named as such rather than by the first field it lacks.
fn check_header(source: Source<'_>, want: &str) -> Result<(), JsonDocumentError> {
    let h: Header = source.read()?;
    let Some(f) = h.format else {
        return Err(err("$", "missing field \"format\""));
    };
    if f != want {
        return Err(err(
            "$.format",
            format!("expected \"{want}\", found \"{f}\""),
        ));
    }
    let Some(ver) = h.version else {
        return Err(err("$", "missing field \"version\""));
    };
    if ver != VERSION {
        return Err(err(
            "$.version",
            format!("version {ver} is not supported (this is version {VERSION})"),
        ));
    }
    Ok(())
}

/// A face node: its dual point, which side of its plane the origin is on,
/// and (redundant, checked when read) the plane.
#[derive(Serialize, Deserialize)]
#[serde(expecting = "a face: its dual point, origin side and plane")]
struct FaceDoc {
    #[serde(deserialize_with = "three_numbers")]
    dual: [JsonRational; 3],
    origin_inside: bool,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    plane: Option<JsonPlane>,
}

#[derive(Serialize, Deserialize)]
#[serde(expecting = "an arc: its two faces and their number of common edges")]
struct SdrArcDoc {
    #[serde(deserialize_with = "positive_count")]
    edges: usize,
    #[serde(deserialize_with = "two_faces")]
    faces: [usize; 2],
}

#[derive(Serialize, Deserialize)]
#[serde(expecting = "an SDR document")]
struct SdrDoc {
    arcs: Vec<SdrArcDoc>,
    faces: Vec<FaceDoc>,
    format: String,
    #[serde(deserialize_with = "three_numbers")]
    origin: [JsonRational; 3],
    version: u64,
}

#[derive(Serialize, Deserialize)]
#[serde(expecting = "a vertex: its cycle of faces")]
struct VertexDoc {
    cycle: Vec<usize>,
}

#[derive(Serialize, Deserialize)]
#[serde(expecting = "an arc: its two faces and their common edges")]
struct AsdrArcDoc {
    edges: Vec<EdgeEnds>,
    #[serde(deserialize_with = "two_faces")]
    faces: [usize; 2],
}

#[derive(Serialize, Deserialize)]
#[serde(expecting = "an ASDR document")]
struct AsdrDoc {
    arcs: Vec<AsdrArcDoc>,
    faces: Vec<FaceDoc>,
    format: String,
    #[serde(deserialize_with = "three_numbers")]
    origin: [JsonRational; 3],
    version: u64,
    vertices: Vec<VertexDoc>,
}

fn origin_doc(origin: &[Rational; 3]) -> [JsonRational; 3] {
    origin.clone().map(JsonRational)
}

fn faces_doc(fcg: &Fcg) -> Vec<FaceDoc> {
    fcg.nodes
        .iter()
        .map(|n| FaceDoc {
            dual: n.dual.coords().map(JsonRational),
            origin_inside: n.origin_inside,
            plane: Some(JsonPlane(n.plane.clone())),
        })
        .collect()
}

fn read_nodes(faces: Vec<FaceDoc>) -> Result<Vec<FcgNode>, JsonDocumentError> {
    faces
        .into_iter()
        .enumerate()
        .map(|(i, f)| {
            if let Some(JsonPlane(plane)) = &f.plane {
                if plane.through_origin() {
                    return Err(err(
                        format!("faces[{i}].plane"),
                        "the plane passes through the frame's origin, which has no dual point: \
                         the origin of a frame lies on no face plane",
                    ));
                }
            }
            let dual = Point::from_rationals(&f.dual.map(|r| r.0));
            let node = FcgNode::from_dual(dual, f.origin_inside).ok_or_else(|| {
                err(
                    format!("faces[{i}].dual"),
                    "the dual point is the origin, which stands for no plane (a face plane \
                     through the frame's origin has no dual point)",
                )
            })?;
            if let Some(JsonPlane(plane)) = f.plane {
                if plane != node.plane {
                    return Err(err(
                        format!("faces[{i}].plane"),
                        "the plane disagrees with the dual point and side",
                    ));
                }
            }
            Ok(node)
        })
        .collect()
}

fn check_index(
    i: usize,
    path: impl FnOnce() -> String,
    bound: usize,
) -> Result<usize, JsonDocumentError> {
    if i >= bound {
        return Err(err(path(), format!("index {i} out of range (0..{bound})")));
    }
    Ok(i)
}

fn check_face_pair(
    faces: [usize; 2],
    arc: usize,
    bound: usize,
) -> Result<[usize; 2], JsonDocumentError> {
    for (k, &f) in faces.iter().enumerate() {
        check_index(f, || format!("arcs[{arc}].faces[{k}]"), bound)?;
    }
    Ok(faces)
}

/// Refuses an arc from a face to itself.
fn check_two_faces(faces: [usize; 2], arc: usize) -> Result<(), JsonDocumentError> {
    if faces[0] == faces[1] {
        return Err(err(
            format!("arcs[{arc}].faces"),
            format!(
                "an arc joins two different faces, not face {} with itself",
                faces[0]
            ),
        ));
    }
    Ok(())
}

/// The arcs' indices sorted by their unordered face pairs, stably; refuses
/// two arcs of one pair, naming both (each pair of adjacent faces has one
/// arc, listing or counting all their common edges).
fn arcs_by_pair(pairs: &[[usize; 2]]) -> Result<Vec<usize>, JsonDocumentError> {
    let key = |i: usize| {
        let [a, b] = pairs[i];
        [a.min(b), a.max(b)]
    };
    let mut order: Vec<usize> = (0..pairs.len()).collect();
    order.sort_by_key(|&i| key(i));
    for w in order.windows(2) {
        let (i, j) = (w[0].min(w[1]), w[0].max(w[1]));
        if key(i) == key(j) {
            let [a, b] = key(i);
            return Err(err(
                format!("arcs[{j}].faces"),
                format!(
                    "faces {a} and {b} already have an arc (arcs[{i}]): each pair of adjacent faces \
                     has one arc, with all their common edges"
                ),
            ));
        }
    }
    Ok(order)
}

/// Refuses a face on fewer than 3 edges (summed over its arcs): a face is
/// bounded by a polygon.
fn check_face_degrees(
    faces: usize,
    arcs: impl Iterator<Item = ([usize; 2], usize)>,
) -> Result<(), JsonDocumentError> {
    let mut degree = vec![0usize; faces];
    for (pair, edges) in arcs {
        for f in pair {
            degree[f] = degree[f].saturating_add(edges);
        }
    }
    if let Some(f) = degree.iter().position(|&d| d < 3) {
        return Err(err(
            format!("faces[{f}]"),
            format!(
                "face {f} has {} edge{} in the arcs, and a face needs at least 3 (its boundary is a polygon)",
                degree[f],
                if degree[f] == 1 { "" } else { "s" }
            ),
        ));
    }
    Ok(())
}

/// Refuses an SDR arc between two faces in one plane (equal dual points):
/// no line of the SDR separates them, so no edge between them can be told.
fn check_distinct_planes(
    nodes: &[FcgNode],
    arcs: &[FcgArc],
    index: &[usize],
) -> Result<(), JsonDocumentError> {
    for (a, &i) in arcs.iter().zip(index) {
        let [f, g] = a.faces;
        if nodes[f].dual == nodes[g].dual {
            return Err(err(
                format!("arcs[{i}]"),
                format!(
                    "faces {f} and {g} are adjacent but lie in one plane (their dual points are \
                     equal), so no edge between them can be told: adjacent faces in one plane are \
                     one face"
                ),
            ));
        }
    }
    Ok(())
}

/// Refuses an ASDR whose arcs and vertex cycles disagree on how many edges
/// two faces share: every edge has two ends, and at each its two faces are
/// side by side in the end's cycle, so faces `f` and `g` are side by side
/// in the cycles exactly twice as often as their arc lists edges.
fn check_edge_counts(vertices: &[AsdrVertex], arcs: &[AsdrArc]) -> Result<(), JsonDocumentError> {
    let mut sides: std::collections::HashMap<[usize; 2], (usize, usize)> =
        std::collections::HashMap::new();
    for (v, vx) in vertices.iter().enumerate() {
        let c = &vx.cycle;
        for k in 0..c.len() {
            let (f, g) = (c[k], c[(k + 1) % c.len()]);
            let e = sides.entry([f.min(g), f.max(g)]).or_insert((0, v));
            e.0 += 1;
        }
    }
    for (i, a) in arcs.iter().enumerate() {
        let [f, g] = a.faces;
        if a.edges.is_empty() {
            return Err(err(
                format!("arcs[{i}].edges"),
                format!(
                    "faces {f} and {g} have an arc but no edges: an arc lists at least one edge"
                ),
            ));
        }
        let found = sides.remove(&[f.min(g), f.max(g)]).map_or(0, |e| e.0);
        if found != 2 * a.edges.len() {
            return Err(err(
                format!("arcs[{i}].edges"),
                format!(
                    "faces {f} and {g} list {} edge{}, but the vertex cycles put them side by side \
                     {found} time{} (two per edge, one at each end)",
                    a.edges.len(),
                    if a.edges.len() == 1 { "" } else { "s" },
                    if found == 1 { "" } else { "s" }
                ),
            ));
        }
    }
    // side by side in some cycle with no arc at all: named by the first such vertex
    if let Some((pair, (_, v))) = sides.into_iter().min_by_key(|(_, (_, v))| *v) {
        return Err(err(
            format!("vertices[{v}].cycle"),
            format!(
                "faces {} and {} are side by side in the cycle, but no arc joins them",
                pair[0], pair[1]
            ),
        ));
    }
    Ok(())
}

fn sdr_doc(sdr: &Sdr) -> SdrDoc {
    SdrDoc {
        arcs: sdr
            .fcg
            .arcs
            .iter()
            .map(|a| SdrArcDoc {
                edges: a.edges,
                faces: a.faces,
            })
            .collect(),
        faces: faces_doc(&sdr.fcg),
        format: SDR_FORMAT.to_string(),
        origin: origin_doc(&sdr.origin),
        version: VERSION,
    }
}

fn asdr_doc(asdr: &Asdr) -> AsdrDoc {
    AsdrDoc {
        arcs: asdr
            .arcs
            .iter()
            .map(|a| AsdrArcDoc {
                edges: a.edges.iter().map(|&e| EdgeEnds(e)).collect(),
                faces: a.faces,
            })
            .collect(),
        faces: faces_doc(&asdr.fcg),
        format: ASDR_FORMAT.to_string(),
        origin: origin_doc(&asdr.origin),
        version: VERSION,
        vertices: asdr
            .vertices
            .iter()
            .map(|v| VertexDoc {
                cycle: v.cycle.clone(),
            })
            .collect(),
    }
}

/// The SDR as a JSON value.
pub fn sdr_to_json(sdr: &Sdr) -> Value {
    serde_json::to_value(sdr_doc(sdr)).expect("an SDR serializes")
}

/// The SDR as pretty-printed JSON text (what is written to files).
pub fn sdr_to_string(sdr: &Sdr) -> String {
    serde_json::to_string_pretty(&sdr_doc(sdr)).expect("an SDR serializes")
}

fn sdr_from(source: Source<'_>) -> Result<Sdr, JsonDocumentError> {
    check_header(source, SDR_FORMAT)?;
    let doc: SdrDoc = source.read()?;
    let nodes = read_nodes(doc.faces)?;
    let n = nodes.len();
    let listed = doc
        .arcs
        .into_iter()
        .enumerate()
        .map(|(i, a)| {
            let [f, g] = check_face_pair(a.faces, i, n)?;
            check_two_faces([f, g], i)?;
            Ok(FcgArc {
                faces: [f.min(g), f.max(g)],
                edges: a.edges,
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    // the FCG keeps its arcs sorted by their faces, as they are written
    let pairs: Vec<[usize; 2]> = listed.iter().map(|a| a.faces).collect();
    let index = arcs_by_pair(&pairs)?;
    check_face_degrees(n, listed.iter().map(|a| (a.faces, a.edges)))?;
    let arcs: Vec<FcgArc> = index.iter().map(|&i| listed[i].clone()).collect();
    check_distinct_planes(&nodes, &arcs, &index)?;
    Ok(Sdr {
        origin: doc.origin.map(|r| r.0),
        fcg: Fcg { nodes, arcs },
    })
}

/// Reads an SDR document from a JSON value.
pub fn sdr_from_json(v: &Value) -> Result<Sdr, JsonDocumentError> {
    sdr_from(Source::Value(v))
}

/// Reads an SDR document from JSON text.
pub fn sdr_from_str(text: &str) -> Result<Sdr, JsonDocumentError> {
    sdr_from(Source::Text(text))
}

/// The ASDR as a JSON value.
pub fn asdr_to_json(asdr: &Asdr) -> Value {
    serde_json::to_value(asdr_doc(asdr)).expect("an ASDR serializes")
}

/// The ASDR as pretty-printed JSON text (what is written to files).
pub fn asdr_to_string(asdr: &Asdr) -> String {
    serde_json::to_string_pretty(&asdr_doc(asdr)).expect("an ASDR serializes")
}

fn asdr_from(source: Source<'_>) -> Result<Asdr, JsonDocumentError> {
    check_header(source, ASDR_FORMAT)?;
    let doc: AsdrDoc = source.read()?;
    let nodes = read_nodes(doc.faces)?;
    let nf = nodes.len();
    let nv = doc.vertices.len();
    let vertices = doc
        .vertices
        .into_iter()
        .enumerate()
        .map(|(i, v)| {
            for (j, &f) in v.cycle.iter().enumerate() {
                check_index(f, || format!("vertices[{i}].cycle[{j}]"), nf)?;
            }
            if v.cycle.len() < 3 {
                return Err(err(
                    format!("vertices[{i}].cycle"),
                    "a vertex needs at least 3 faces",
                ));
            }
            Ok(AsdrVertex { cycle: v.cycle })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let arcs = doc
        .arcs
        .into_iter()
        .enumerate()
        .map(|(i, a)| {
            let faces = check_face_pair(a.faces, i, nf)?;
            check_two_faces(faces, i)?;
            let edges = a
                .edges
                .into_iter()
                .enumerate()
                .map(|(j, EdgeEnds(e))| {
                    for (k, &u) in e.iter().enumerate() {
                        check_index(u, || format!("arcs[{i}].edges[{j}][{k}]"), nv)?;
                    }
                    if e[0] == e[1] {
                        return Err(err(
                            format!("arcs[{i}].edges[{j}]"),
                            format!(
                                "an edge joins two different vertices, not vertex {} with itself",
                                e[0]
                            ),
                        ));
                    }
                    Ok(e)
                })
                .collect::<Result<Vec<_>, JsonDocumentError>>()?;
            Ok(AsdrArc { faces, edges })
        })
        .collect::<Result<Vec<_>, _>>()?;
    arcs_by_pair(&arcs.iter().map(|a| a.faces).collect::<Vec<_>>())?;
    check_face_degrees(nf, arcs.iter().map(|a| (a.faces, a.edges.len())))?;
    check_edge_counts(&vertices, &arcs)?;
    let fcg_arcs = arcs
        .iter()
        .map(|a| FcgArc {
            faces: a.faces,
            edges: a.edges.len(),
        })
        .collect();
    let asdr = Asdr {
        origin: doc.origin.map(|r| r.0),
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

/// Reads an ASDR document from a JSON value (and checks its internal
/// consistency).
pub fn asdr_from_json(v: &Value) -> Result<Asdr, JsonDocumentError> {
    asdr_from(Source::Value(v))
}

/// Reads an ASDR document from JSON text (and checks its internal
/// consistency).
pub fn asdr_from_str(text: &str) -> Result<Asdr, JsonDocumentError> {
    asdr_from(Source::Text(text))
}
