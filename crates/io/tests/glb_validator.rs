//! GLB files written here pass the Khronos glTF validator with zero errors.
//!
//! The validator needs Node and the npm package `gltf-validator`, installed
//! with `npm install --prefix tools/node gltf-validator` from the repository
//! root (`tools/test.sh` does it); without them the validator test is skipped
//! and says so (under `STEINITZ_TEST_ALL=1` it fails).

mod glb_check;

use glb_check::validate;

use steinitz_io::{glb_bytes, read_mesh, write_glb, write_mesh, Format, GlbMesh, MeshOut};

/// A unit cube with flat normals (24 vertices) and one morph target that
/// stretches it to twice its height.
fn cube_with_morph() -> GlbMesh {
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let mut indices = Vec::new();
    for axis in 0..3 {
        for side in [0.0f32, 1.0] {
            let mut n = [0.0f32; 3];
            n[axis] = if side == 1.0 { 1.0 } else { -1.0 };
            let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
            let base = positions.len() as u32;
            for (a, b) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
                let mut p = [0.0f32; 3];
                p[axis] = side;
                p[u] = a;
                p[v] = b;
                positions.push(p);
                normals.push(n);
            }
            // Counter-clockwise seen from outside.
            let quad = if side == 1.0 {
                [0, 1, 2, 0, 2, 3]
            } else {
                [0, 2, 1, 0, 3, 2]
            };
            indices.extend(quad.iter().map(|k| base + k));
        }
    }
    let stretch = positions.iter().map(|p| [0.0, 0.0, p[2]]).collect();
    GlbMesh {
        positions,
        normals: Some(normals),
        indices,
        morph_targets: vec![stretch],
        target_names: vec!["stretch".into()],
        weights: vec![0.25],
        color: [0.2, 0.5, 0.9, 1.0],
    }
}

#[test]
fn glb_layout_is_aligned_and_self_consistent() {
    let bytes = glb_bytes(&cube_with_morph()).unwrap();
    let u32_at = |o: usize| u32::from_le_bytes(bytes[o..o + 4].try_into().unwrap()) as usize;
    assert_eq!(&bytes[0..4], b"glTF");
    assert_eq!(u32_at(4), 2);
    assert_eq!(u32_at(8), bytes.len());
    let json_len = u32_at(12);
    assert_eq!(&bytes[16..20], b"JSON");
    assert_eq!(json_len % 4, 0);
    let json: serde_json::Value = serde_json::from_slice(&bytes[20..20 + json_len]).unwrap();
    let bin_at = 20 + json_len;
    assert_eq!(&bytes[bin_at + 4..bin_at + 8], b"BIN\0");
    let bin_len = u32_at(bin_at);
    assert_eq!(bin_len % 4, 0);
    assert_eq!(bin_at + 8 + bin_len, bytes.len());
    // 24 positions + 24 normals + 24 displacements (12 bytes each) + 36 indices.
    assert_eq!(json["buffers"][0]["byteLength"], 3 * 24 * 12 + 36 * 4);
    let mesh = &json["meshes"][0];
    assert_eq!(mesh["weights"], serde_json::json!([0.25]));
    assert_eq!(
        mesh["extras"]["targetNames"],
        serde_json::json!(["stretch"])
    );
    let position = &json["accessors"][mesh["primitives"][0]["attributes"]["POSITION"]
        .as_u64()
        .unwrap() as usize];
    assert_eq!(position["min"], serde_json::json!([0.0, 0.0, 0.0]));
    assert_eq!(position["max"], serde_json::json!([1.0, 1.0, 1.0]));
    let target = &json["accessors"][mesh["primitives"][0]["targets"][0]["POSITION"]
        .as_u64()
        .unwrap() as usize];
    assert_eq!(target["max"], serde_json::json!([0.0, 0.0, 1.0]));
    assert_eq!(
        json["materials"][0]["pbrMetallicRoughness"]["baseColorFactor"][3],
        serde_json::json!(1.0)
    );
}

#[test]
fn khronos_validator_reports_no_errors() {
    let test = "khronos_validator_reports_no_errors";
    let data = steinitz_testkit::require_data!(test);
    let dir = steinitz_testkit::scratch("glb-validator");
    let cube = dir.join("cube_morph.glb");
    write_glb(&cube, &cube_with_morph()).unwrap();
    // A real solid through write_mesh (positions and triangles only).
    let ico = read_mesh(&data.join("convex/icosahedron.off")).unwrap();
    let plain = dir.join("icosahedron.glb");
    write_mesh(
        &plain,
        &MeshOut {
            positions: &ico.positions,
            faces: &ico.faces,
            comment: None,
        },
        Format::Glb,
    )
    .unwrap();
    let Some(reports) = validate(test, &[&cube, &plain]) else {
        return;
    };
    assert_eq!(reports.len(), 2);
    for r in &reports {
        assert_eq!(r["errors"], 0, "{r:#}");
        assert_eq!(r["warnings"], 0, "{r:#}");
    }
    let cube_info = &reports[0]["info"];
    assert_eq!(cube_info["hasMorphTargets"], true, "{cube_info:#}");
    assert_eq!(cube_info["totalTriangleCount"], 12, "{cube_info:#}");
    assert_eq!(cube_info["totalVertexCount"], 24, "{cube_info:#}");
    assert_eq!(reports[1]["info"]["totalTriangleCount"], 20);
    // The validator does see mistakes: a GLB whose declared length is wrong fails.
    let mut broken = std::fs::read(&cube).unwrap();
    broken[8] ^= 4;
    let bad = dir.join("broken.glb");
    std::fs::write(&bad, &broken).unwrap();
    let r = validate(test, &[&bad]).expect("the validator ran above");
    assert!(r[0]["errors"].as_u64().unwrap() > 0, "{:#}", r[0]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn inconsistent_glb_meshes_are_refused() {
    let mut m = cube_with_morph();
    m.indices.push(0);
    assert!(glb_bytes(&m)
        .unwrap_err()
        .to_string()
        .contains("not a multiple of 3"));
    let mut m = cube_with_morph();
    m.indices[5] = 99;
    assert!(glb_bytes(&m)
        .unwrap_err()
        .to_string()
        .contains("index 99 out of range"));
    let mut m = cube_with_morph();
    m.weights.push(1.0);
    assert!(glb_bytes(&m)
        .unwrap_err()
        .to_string()
        .contains("2 weights for 1 morph targets"));
    let mut m = cube_with_morph();
    m.morph_targets[0].pop();
    assert!(glb_bytes(&m)
        .unwrap_err()
        .to_string()
        .contains("morph target 0 has 23 displacements"));
    let mut m = cube_with_morph();
    m.positions[3][1] = f32::NAN;
    assert!(glb_bytes(&m)
        .unwrap_err()
        .to_string()
        .contains("position 3 is not finite"));
}
