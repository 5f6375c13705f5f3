//! GLB (binary glTF 2.0) writer: one mesh with one triangle primitive,
//! optional normals, morph targets (position displacements) with names and
//! default weights, and a material with a base colour.

use std::path::Path;

use serde_json::{json, Value};

use crate::atomic::write_atomically;
use crate::WriteError;

/// A triangle mesh for GLB export, in the f32 precision glTF stores.
#[derive(Debug, Clone, PartialEq)]
pub struct GlbMesh {
    /// Vertex positions.
    pub positions: Vec<[f32; 3]>,
    /// Unit vertex normals, one per position; `None` lets viewers compute flat normals.
    pub normals: Option<Vec<[f32; 3]>>,
    /// Triangle corners, three per triangle, 0-based into `positions`.
    pub indices: Vec<u32>,
    /// Morph targets: per target, one position displacement per vertex.
    pub morph_targets: Vec<Vec<[f32; 3]>>,
    /// Names of the morph targets (stored as `mesh.extras.targetNames`); empty or one per target.
    pub target_names: Vec<String>,
    /// Default morph weights (`mesh.weights`); empty (all zero) or one per target.
    pub weights: Vec<f32>,
    /// Base colour, linear RGBA in 0..=1 (alpha below 1 makes the material blended).
    pub color: [f32; 4],
}

const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
const FLOAT: u32 = 5126;
const UNSIGNED_INT: u32 = 5125;

fn invalid(reason: String) -> WriteError {
    WriteError::InvalidGlb(reason)
}

fn check(mesh: &GlbMesh) -> Result<(), WriteError> {
    let n = mesh.positions.len();
    if n == 0 || mesh.indices.is_empty() {
        return Err(invalid(
            "no vertices or no triangles (glTF accessors cannot be empty)".into(),
        ));
    }
    if n > u32::MAX as usize {
        return Err(invalid("more than 2^32 - 1 vertices".into()));
    }
    if !mesh.indices.len().is_multiple_of(3) {
        return Err(invalid(format!(
            "{} indices is not a multiple of 3",
            mesh.indices.len()
        )));
    }
    if let Some(i) = mesh.indices.iter().find(|&&i| i as usize >= n) {
        return Err(invalid(format!("index {i} out of range ({n} vertices)")));
    }
    let finite = |v: &[[f32; 3]]| v.iter().position(|p| p.iter().any(|x| !x.is_finite()));
    if let Some(v) = finite(&mesh.positions) {
        return Err(invalid(format!("position {v} is not finite")));
    }
    if let Some(normals) = &mesh.normals {
        if normals.len() != n {
            return Err(invalid(format!(
                "{} normals for {n} vertices",
                normals.len()
            )));
        }
        if let Some(v) = finite(normals) {
            return Err(invalid(format!("normal {v} is not finite")));
        }
    }
    for (t, target) in mesh.morph_targets.iter().enumerate() {
        if target.len() != n {
            return Err(invalid(format!(
                "morph target {t} has {} displacements for {n} vertices",
                target.len()
            )));
        }
        if let Some(v) = finite(target) {
            return Err(invalid(format!(
                "morph target {t}: displacement {v} is not finite"
            )));
        }
    }
    let k = mesh.morph_targets.len();
    if !mesh.target_names.is_empty() && mesh.target_names.len() != k {
        return Err(invalid(format!(
            "{} target names for {k} morph targets",
            mesh.target_names.len()
        )));
    }
    if !mesh.weights.is_empty() && mesh.weights.len() != k {
        return Err(invalid(format!(
            "{} weights for {k} morph targets",
            mesh.weights.len()
        )));
    }
    if mesh
        .weights
        .iter()
        .chain(&mesh.color)
        .any(|x| !x.is_finite())
    {
        return Err(invalid("weights and colour must be finite".into()));
    }
    Ok(())
}

/// Builds buffer views and accessors as the binary chunk grows.
struct Builder {
    bin: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
}

impl Builder {
    /// Appends a VEC3 float accessor; `bounds` adds min/max (required for POSITION).
    fn vec3(&mut self, data: &[[f32; 3]], bounds: bool) -> usize {
        let offset = self.bin.len();
        for p in data {
            for x in p {
                self.bin.extend_from_slice(&x.to_le_bytes());
            }
        }
        self.views.push(json!({
            "buffer": 0, "byteOffset": offset, "byteLength": data.len() * 12, "target": ARRAY_BUFFER
        }));
        let mut accessor = json!({
            "bufferView": self.views.len() - 1, "componentType": FLOAT, "count": data.len(), "type": "VEC3"
        });
        if bounds {
            let mut min = [f32::INFINITY; 3];
            let mut max = [f32::NEG_INFINITY; 3];
            for p in data {
                for k in 0..3 {
                    min[k] = min[k].min(p[k]);
                    max[k] = max[k].max(p[k]);
                }
            }
            accessor["min"] = json!(min.map(f64::from));
            accessor["max"] = json!(max.map(f64::from));
        }
        self.accessors.push(accessor);
        self.accessors.len() - 1
    }

    /// Appends the SCALAR unsigned-int index accessor.
    fn indices(&mut self, data: &[u32]) -> usize {
        let offset = self.bin.len();
        for i in data {
            self.bin.extend_from_slice(&i.to_le_bytes());
        }
        self.views.push(json!({
            "buffer": 0, "byteOffset": offset, "byteLength": data.len() * 4, "target": ELEMENT_ARRAY_BUFFER
        }));
        self.accessors.push(json!({
            "bufferView": self.views.len() - 1, "componentType": UNSIGNED_INT, "count": data.len(), "type": "SCALAR"
        }));
        self.accessors.len() - 1
    }
}

/// Encodes `mesh` as GLB bytes (12-byte header, JSON chunk padded with
/// spaces, BIN chunk padded with zeros, both to 4 bytes).
pub fn glb_bytes(mesh: &GlbMesh) -> Result<Vec<u8>, WriteError> {
    check(mesh)?;
    let mut b = Builder {
        bin: Vec::new(),
        views: Vec::new(),
        accessors: Vec::new(),
    };
    let mut attributes = json!({ "POSITION": b.vec3(&mesh.positions, true) });
    if let Some(normals) = &mesh.normals {
        attributes["NORMAL"] = json!(b.vec3(normals, false));
    }
    let targets: Vec<Value> = mesh
        .morph_targets
        .iter()
        .map(|t| json!({ "POSITION": b.vec3(t, true) }))
        .collect();
    let indices = b.indices(&mesh.indices);
    let mut primitive =
        json!({ "attributes": attributes, "indices": indices, "material": 0, "mode": 4 });
    let mut gl_mesh = json!({ "primitives": [] });
    if !targets.is_empty() {
        primitive["targets"] = json!(targets);
        let weights = if mesh.weights.is_empty() {
            vec![0.0; targets.len()]
        } else {
            mesh.weights.clone()
        };
        gl_mesh["weights"] = json!(weights.iter().map(|&w| f64::from(w)).collect::<Vec<_>>());
        if !mesh.target_names.is_empty() {
            gl_mesh["extras"] = json!({ "targetNames": mesh.target_names });
        }
    }
    gl_mesh["primitives"] = json!([primitive]);
    let mut material = json!({
        "pbrMetallicRoughness": {
            "baseColorFactor": mesh.color.map(f64::from),
            "metallicFactor": 0.0,
            "roughnessFactor": 0.8
        }
    });
    if mesh.color[3] < 1.0 {
        material["alphaMode"] = json!("BLEND");
    }
    let bin_len = b.bin.len();
    let doc = json!({
        "asset": { "version": "2.0", "generator": concat!("steinitz-io ", env!("CARGO_PKG_VERSION")) },
        "scene": 0,
        "scenes": [{ "nodes": [0] }],
        "nodes": [{ "mesh": 0 }],
        "meshes": [gl_mesh],
        "materials": [material],
        "buffers": [{ "byteLength": bin_len }],
        "bufferViews": b.views,
        "accessors": b.accessors,
    });
    let mut json_chunk = serde_json::to_vec(&doc).map_err(|e| invalid(e.to_string()))?;
    while !json_chunk.len().is_multiple_of(4) {
        json_chunk.push(b' ');
    }
    let mut bin = b.bin;
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let total = 12 + 8 + json_chunk.len() + 8 + bin.len();
    let total = u32::try_from(total).map_err(|_| invalid("GLB larger than 4 GiB".into()))?;
    let mut out = Vec::with_capacity(total as usize);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&total.to_le_bytes());
    out.extend_from_slice(&(json_chunk.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json_chunk);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&bin);
    Ok(out)
}

/// Writes `mesh` as a GLB file, atomically.
pub fn write_glb(path: &Path, mesh: &GlbMesh) -> Result<(), WriteError> {
    let bytes = glb_bytes(mesh)?;
    write_atomically(path, &bytes).map_err(|source| WriteError::Io {
        path: path.to_path_buf(),
        source,
    })
}
