//! The `.csg.json` form of a CSG tree (documented in `docs/formats.md`).
//!
//! A document is one node. Every node is an object with an `"op"`:
//! operations (`union`, `intersection`, `difference`, `hull`) and motions
//! (`translate`, `scale`, `rotate`, `mirror`, `matrix`) take `children`
//! (several children of a motion are united); primitives (`cuboid`,
//! `prism`, `frustum`, `pyramid`, `tetrahedron`, `polyhedron`) and `file`
//! are leaves. Numbers are exact: JSON integers, or strings `"p/q"` and
//! decimals such as `"0.1"` (read exactly); JSON numbers with a fraction
//! or exponent are refused, as everywhere in steinitz' exact forms.

use crate::tree::Csg;
use serde::Deserialize;
use serde_json::Value;
use steinitz_dual::format::{document_from_value, read_document, JsonDocumentError, JsonRational};
use steinitz_exact::{AffineMap, Point, Rational};
use steinitz_solid::primitives::{self, PrimitiveError};
use steinitz_solid::{build_solid, BuildOptions, Solid, Soup};

/// Why a `.csg.json` document does not describe a tree.
#[derive(Debug, thiserror::Error)]
pub enum CsgJsonError {
    /// Not JSON, or not the expected fields.
    #[error(transparent)]
    Document(#[from] JsonDocumentError),
    /// A node's values are out of range (a zero size, two sides, …).
    #[error("{node}: {reason}")]
    Node {
        /// The node, as `op` and its place among its siblings, e.g.
        /// `union > 2: prism`.
        node: String,
        /// What is wrong.
        reason: String,
    },
    /// A `file` leaf could not be loaded.
    #[error("{node}: {reason}")]
    File {
        /// The node.
        node: String,
        /// The loader's message (it names the file).
        reason: String,
    },
}

/// What a `.csg.json` document says, and the warnings it gave.
#[derive(Debug)]
pub struct CsgDocument {
    /// The tree.
    pub tree: Csg,
    /// Notes on inexact input turned exact (a rotation by degrees replaced
    /// by the nearest rational rotation).
    pub warnings: Vec<String>,
}

/// Reads a `.csg.json` text. `load` turns a `file` leaf's path into a tree
/// (the caller resolves it, e.g. relative to the document).
///
/// # Errors
/// [`CsgJsonError`] naming the line, JSON path or node.
pub fn csg_from_str(
    text: &str,
    load: &dyn Fn(&str) -> Result<Csg, String>,
) -> Result<CsgDocument, CsgJsonError> {
    let root: Value = read_document(text)?;
    let mut warnings = Vec::new();
    let tree = to_tree(&root, "$", "", load, &mut warnings)?;
    Ok(CsgDocument { tree, warnings })
}

/// The tree of the node `v` at JSON path `path`; `parent` names the node's
/// parent for messages (`union > 2`).
fn to_tree(
    v: &Value,
    path: &str,
    parent: &str,
    load: &dyn Fn(&str) -> Result<Csg, String>,
    warnings: &mut Vec<String>,
) -> Result<Csg, CsgJsonError> {
    let at = |reason: String| {
        CsgJsonError::Document(JsonDocumentError {
            position: None,
            path: path.to_string(),
            reason,
        })
    };
    let Some(fields) = v.as_object() else {
        return Err(at("a node must be an object with an \"op\"".into()));
    };
    let mut fields = fields.clone();
    let children = match fields.remove("children") {
        None => Vec::new(),
        Some(Value::Array(c)) => c,
        Some(_) => return Err(at("\"children\" must be a list of nodes".into())),
    };
    let head: Head = document_from_value(&Value::Object(fields)).map_err(|e| at(e.reason))?;
    let here = if parent.is_empty() {
        head.op().to_string()
    } else {
        format!("{parent}: {}", head.op())
    };
    let takes_children = matches!(
        head,
        Head::Union {}
            | Head::Intersection {}
            | Head::Difference {}
            | Head::Hull {}
            | Head::Translate { .. }
            | Head::Scale { .. }
            | Head::Rotate { .. }
            | Head::Mirror { .. }
            | Head::Matrix { .. }
    );
    if !takes_children && !children.is_empty() {
        return Err(at(format!("{} takes no children", head.op())));
    }
    let mut kids = Vec::with_capacity(children.len());
    for (i, c) in children.iter().enumerate() {
        let child_path = format!("{path}.children[{i}]");
        kids.push(to_tree(
            c,
            &child_path,
            &format!("{here} > {}", i + 1),
            load,
            warnings,
        )?);
    }
    Ok(match head {
        Head::Union {} => Csg::Union(kids),
        Head::Intersection {} => Csg::Intersection(kids),
        Head::Difference {} => Csg::Difference(kids),
        Head::Hull {} => Csg::Hull(kids),
        Head::File { path } => load(&path).map_err(|reason| CsgJsonError::File {
            node: here.clone(),
            reason,
        })?,
        _ if takes_children => {
            let m = head.motion(&here, warnings)?;
            if m.determinant() == Rational::ZERO {
                return Err(node_error(&here, "the map is singular"));
            }
            Csg::Transform(Box::new(m), Box::new(Csg::Union(kids)))
        }
        _ => head.primitive(&here)?,
    })
}

type R = JsonRational;

#[derive(Deserialize)]
#[serde(tag = "op", rename_all = "snake_case", deny_unknown_fields)]
enum Head {
    Union {},
    Intersection {},
    Difference {},
    Hull {},
    Translate {
        by: [R; 3],
    },
    Scale {
        by: ScaleBy,
    },
    Rotate {
        #[serde(default)]
        quaternion: Option<[R; 4]>,
        #[serde(default)]
        axis: Option<[f64; 3]>,
        #[serde(default)]
        degrees: Option<f64>,
    },
    Mirror {
        normal: [R; 3],
    },
    Matrix {
        rows: Box<[[R; 4]; 3]>,
    },
    Cuboid {
        size: [R; 3],
        #[serde(default)]
        center: bool,
    },
    Prism {
        sides: usize,
        r: R,
        h: R,
        #[serde(default)]
        center: bool,
    },
    Frustum {
        sides: usize,
        r1: R,
        r2: R,
        h: R,
        #[serde(default)]
        center: bool,
    },
    Pyramid {
        sides: usize,
        r: R,
        h: R,
        #[serde(default)]
        center: bool,
    },
    Tetrahedron {
        size: R,
    },
    Polyhedron {
        points: Vec<[R; 3]>,
        faces: Vec<Vec<usize>>,
    },
    File {
        path: String,
    },
}

#[derive(Deserialize)]
#[serde(untagged)]
enum ScaleBy {
    Uniform(R),
    Axes([R; 3]),
}

fn rationals<const N: usize>(v: &[R; N]) -> [Rational; N] {
    std::array::from_fn(|i| v[i].0.clone())
}

impl Head {
    fn op(&self) -> &'static str {
        match self {
            Head::Union { .. } => "union",
            Head::Intersection { .. } => "intersection",
            Head::Difference { .. } => "difference",
            Head::Hull { .. } => "hull",
            Head::Translate { .. } => "translate",
            Head::Scale { .. } => "scale",
            Head::Rotate { .. } => "rotate",
            Head::Mirror { .. } => "mirror",
            Head::Matrix { .. } => "matrix",
            Head::Cuboid { .. } => "cuboid",
            Head::Prism { .. } => "prism",
            Head::Frustum { .. } => "frustum",
            Head::Pyramid { .. } => "pyramid",
            Head::Tetrahedron { .. } => "tetrahedron",
            Head::Polyhedron { .. } => "polyhedron",
            Head::File { .. } => "file",
        }
    }

    /// The map of a motion node.
    fn motion(&self, here: &str, warnings: &mut Vec<String>) -> Result<AffineMap, CsgJsonError> {
        Ok(match self {
            Head::Translate { by, .. } => AffineMap::translation(rationals(by)),
            Head::Scale { by, .. } => {
                let s = match by {
                    ScaleBy::Uniform(s) => [s.0.clone(), s.0.clone(), s.0.clone()],
                    ScaleBy::Axes(v) => rationals(v),
                };
                let mut m: [[Rational; 3]; 3] = Default::default();
                for (i, v) in s.into_iter().enumerate() {
                    m[i][i] = v;
                }
                AffineMap::linear(m)
            }
            Head::Rotate {
                quaternion,
                axis,
                degrees,
                ..
            } => match (quaternion, axis, degrees) {
                (Some(q), None, None) => AffineMap::from_quaternion(rationals(q))
                    .ok_or_else(|| node_error(here, "the quaternion is zero"))?,
                (None, Some(a), Some(d)) => {
                    let (m, actual) = AffineMap::rotation(*a, *d)
                        .ok_or_else(|| node_error(here, "the axis is zero"))?;
                    let turned = actual.copysign(*d);
                    if (turned - d).abs() > 1e-12 {
                        warnings.push(format!(
                            "{here}: rotating by the nearest exact rational rotation, which turns by {turned:.9}° instead of {d}°"
                        ));
                    }
                    m
                }
                _ => {
                    return Err(node_error(
                        here,
                        "give either \"quaternion\" or both \"axis\" and \"degrees\"",
                    ))
                }
            },
            Head::Mirror { normal, .. } => {
                let n = rationals(normal);
                let nn = &n[0] * &n[0] + &n[1] * &n[1] + &n[2] * &n[2];
                if nn == Rational::ZERO {
                    return Err(node_error(here, "the normal is zero"));
                }
                // reflection in the plane through the origin: I − 2 n nᵀ / (n·n)
                let m: [[Rational; 3]; 3] = std::array::from_fn(|i| {
                    std::array::from_fn(|j| {
                        let d = if i == j {
                            Rational::ONE
                        } else {
                            Rational::ZERO
                        };
                        d - Rational::from(2) * &n[i] * &n[j] / &nn
                    })
                });
                AffineMap::linear(m)
            }
            Head::Matrix { rows, .. } => {
                let m: [[Rational; 3]; 3] =
                    std::array::from_fn(|i| std::array::from_fn(|j| rows[i][j].0.clone()));
                let t: [Rational; 3] = std::array::from_fn(|i| rows[i][3].0.clone());
                AffineMap::translation(t).after(&AffineMap::linear(m))
            }
            _ => AffineMap::identity(),
        })
    }

    /// The solid of a primitive node.
    fn primitive(&self, here: &str) -> Result<Csg, CsgJsonError> {
        let built = |r: Result<Solid, PrimitiveError>| {
            r.map(|s| Csg::Solid(Box::new(s)))
                .map_err(|e| node_error(here, &e.to_string()))
        };
        let centred = |s: Csg, h: &Rational, center: bool| {
            if !center {
                return s;
            }
            let half = -(h / Rational::from(2));
            let t = AffineMap::translation([Rational::ZERO, Rational::ZERO, half]);
            Csg::Transform(Box::new(t), Box::new(s))
        };
        Ok(match self {
            Head::Cuboid { size, center } => {
                let size = rationals(size);
                let lo = if *center {
                    size.clone().map(|s| -(s / Rational::from(2)))
                } else {
                    [Rational::ZERO, Rational::ZERO, Rational::ZERO]
                };
                let hi: [Rational; 3] = std::array::from_fn(|i| &lo[i] + &size[i]);
                built(primitives::cuboid(lo, hi))?
            }
            Head::Prism {
                sides,
                r,
                h,
                center,
            } => centred(
                built(primitives::prism(*sides, r.0.clone(), h.0.clone()))?,
                &h.0,
                *center,
            ),
            Head::Frustum {
                sides,
                r1,
                r2,
                h,
                center,
            } => {
                let f = primitives::frustum(*sides, r1.0.clone(), r2.0.clone(), h.0.clone());
                centred(built(f)?, &h.0, *center)
            }
            Head::Pyramid {
                sides,
                r,
                h,
                center,
            } => centred(
                built(primitives::pyramid(*sides, r.0.clone(), h.0.clone()))?,
                &h.0,
                *center,
            ),
            Head::Tetrahedron { size } => built(primitives::tetrahedron(size.0.clone()))?,
            Head::Polyhedron { points, faces } => {
                let pts: Vec<Point> = points
                    .iter()
                    .map(|p| Point::from_rationals(&rationals(p)))
                    .collect();
                for (f, face) in faces.iter().enumerate() {
                    if face.len() < 3 {
                        return Err(node_error(
                            here,
                            &format!("face {f} has fewer than 3 points"),
                        ));
                    }
                    if let Some(&i) = face.iter().find(|&&i| i >= pts.len()) {
                        let n = pts.len();
                        let why = format!("face {f} uses point {i}, but there are {n} points");
                        return Err(node_error(here, &why));
                    }
                }
                let soup = Soup::new(pts, faces.clone());
                let (s, _) = build_solid(&soup, &BuildOptions::default())
                    .map_err(|e| node_error(here, &format!("not a valid solid: {e}")))?;
                Csg::Solid(Box::new(s))
            }
            _ => unreachable!("operations, motions and files are handled by `to_tree`"),
        })
    }
}

fn node_error(node: &str, reason: &str) -> CsgJsonError {
    CsgJsonError::Node {
        node: node.to_string(),
        reason: reason.to_string(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn no_files(p: &str) -> Result<Csg, String> {
        Err(format!("{p}: no files here"))
    }

    #[test]
    fn nodes_and_errors_are_named() {
        let d = csg_from_str(
            r#"{"op": "union", "children": [
                {"op": "cuboid", "size": [1, 2, "3/2"], "center": true},
                {"op": "translate", "by": ["0.5", 0, 0], "children": [{"op": "tetrahedron", "size": 1}]}
            ]}"#,
            &no_files,
        )
        .unwrap();
        match d.tree {
            Csg::Union(c) => {
                assert_eq!(c.len(), 2);
                assert!(matches!(c[0], Csg::Solid(_)));
                assert!(matches!(c[1], Csg::Transform(..)));
            }
            other => panic!("not a union: {other:?}"),
        }
        let e = csg_from_str(
            r#"{"op": "union", "children": [{"op": "prism", "sides": 2, "r": 1, "h": 1}]}"#,
            &no_files,
        )
        .unwrap_err();
        assert!(e.to_string().starts_with("union > 1: prism: "), "{e}");
        let e = csg_from_str(r#"{"op": "sphere", "r": 1}"#, &no_files).unwrap_err();
        assert!(e.to_string().contains("sphere"), "{e}");
        let e = csg_from_str(r#"{"op": "file", "path": "x.off"}"#, &no_files).unwrap_err();
        assert_eq!(e.to_string(), "file: x.off: no files here");
        let e = csg_from_str(
            r#"{"op": "polyhedron", "points": [[0,0,0],[1,0,0],[0,1,0]], "faces": [[0,1,3]]}"#,
            &no_files,
        )
        .unwrap_err();
        assert!(e.to_string().contains("face 0 uses point 3"), "{e}");
    }
}
