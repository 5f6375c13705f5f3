//! Format features: OBJ corner forms and relative indices, OFF header
//! variants, PLY encodings and extra properties, STL welding, detection,
//! and writer checks.

use std::path::Path;

use steinitz_io::{
    detect_format, mesh_bytes, read_mesh_from, Format, MeshOut, Precision, WriteError,
};

#[test]
fn obj_corner_forms_and_relative_indices() {
    let text = "# two triangles and a quad\nmtllib m.mtl\no thing\nv 0 0 0\nv 1 0 0 1.0\nv 0 1 0\nvt 0 0\nvn 0 0 1\ng group\ns off\nusemtl red\nf -3 -2 -1\nv 1 1 0 0.5 0.5 0.5\nf 2/1 4/1/1 3//1\nl 1 2\nv 2 2 0\nv 3 2 0\nv 3 3 0\nv 2 3 0\nf -4 -3 -2 -1\nf 1/1/1 -5/1/1 -6/1/1\n";
    let m = read_mesh_from(text.as_bytes(), Format::Obj, "a.obj").unwrap();
    assert_eq!(m.positions.len(), 8);
    assert_eq!(m.positions[3], [1.0, 1.0, 0.0]);
    assert_eq!(
        m.faces,
        vec![
            vec![0, 1, 2],
            vec![1, 3, 2],
            vec![4, 5, 6, 7],
            vec![0, 3, 2]
        ]
    );
    assert_eq!(m.face_lines, vec![12, 14, 20, 21]);
    assert_eq!(m.vertex_lines, vec![4, 5, 6, 13, 16, 17, 18, 19]);
    assert_eq!(m.precision, Precision::F64);
}

#[test]
fn obj_forward_references_are_resolved_at_the_end() {
    let m = read_mesh_from(
        b"f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n",
        Format::Obj,
        "f.obj",
    )
    .unwrap();
    assert_eq!(m.faces, vec![vec![0, 1, 2]]);
}

#[test]
fn off_header_variants() {
    // OpenSCAD: counts on the header line, trailing spaces after coordinates.
    let scad = "OFF 4 4 0\n0 0 0 \n1 0 0 \n0 1 0 \n0 0 1 \n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    let a = read_mesh_from(scad.as_bytes(), Format::Off, "s.off").unwrap();
    assert_eq!(a.faces.len(), 4);
    assert_eq!(a.vertex_lines[0], 2);
    // COFF with vertex colours, face colours, comments everywhere, CRLF, no edge count.
    let coff = "# leading comment\r\nCOFF\r\n\r\n4 4 # counts\r\n0 0 0 255 0 0 255\r\n1 0 0 0 255 0 255\r\n# between\r\n0 1 0 0 0 255 255\r\n0 0 1 1 1 1 1\r\n3 0 2 1 1.0 0.0 0.0\r\n3 0 1 3\r\n3 0 3 2 0 1 0 1\r\n3 1 2 3\r\n\r\n";
    let b = read_mesh_from(coff.as_bytes(), Format::Off, "c.off").unwrap();
    assert_eq!(b.positions, a.positions);
    assert_eq!(b.faces, a.faces);
    assert_eq!(b.vertex_lines, vec![5, 6, 8, 9]);
    // No keyword at all, and NOFF normals after xyz.
    let bare = "4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    assert_eq!(
        read_mesh_from(bare.as_bytes(), Format::Off, "b.off")
            .unwrap()
            .faces,
        a.faces
    );
    let noff = "NOFF\n4 4 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n0 0 1 0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
    assert_eq!(
        read_mesh_from(noff.as_bytes(), Format::Off, "n.off")
            .unwrap()
            .positions,
        a.positions
    );
}

/// A big-endian PLY with extra vertex properties (colour, a list), an extra
/// face property on both sides of the index list, a `uint` index type and
/// an extra element in between.
fn big_endian_ply() -> Vec<u8> {
    let mut b = b"ply\nformat binary_big_endian 1.0\ncomment made by hand\nobj_info test\nelement vertex 4\nproperty double x\nproperty uchar red\nproperty double y\nproperty list uchar short tags\nproperty double z\nproperty float32 confidence\nelement edge 1\nproperty int vertex1\nproperty int vertex2\nelement face 2\nproperty uint8 flags\nproperty list uint8 uint32 vertex_indices\nproperty float quality\nend_header\n".to_vec();
    let pts: [[f64; 3]; 4] = [
        [0.1, 0.0, -0.0],
        [1.0, 0.2, 0.0],
        [0.0, 1.0, 0.3],
        [1e-300, 2.5e300, 7.0],
    ];
    for (i, p) in pts.iter().enumerate() {
        b.extend_from_slice(&p[0].to_be_bytes());
        b.push(200);
        b.extend_from_slice(&p[1].to_be_bytes());
        b.push(i as u8); // list of i shorts
        for k in 0..i {
            b.extend_from_slice(&(k as i16 - 7).to_be_bytes());
        }
        b.extend_from_slice(&f64::to_be_bytes(p[2]));
        b.extend_from_slice(&0.5f32.to_be_bytes());
    }
    b.extend_from_slice(&0i32.to_be_bytes());
    b.extend_from_slice(&1i32.to_be_bytes());
    for f in [[0u32, 1, 2], [3, 2, 1]] {
        b.push(9);
        b.push(3);
        for i in f {
            b.extend_from_slice(&i.to_be_bytes());
        }
        b.extend_from_slice(&1.5f32.to_be_bytes());
    }
    b
}

#[test]
fn ply_big_endian_with_extra_properties() {
    let b = big_endian_ply();
    assert_eq!(detect_format("x.ply", &b), Some(Format::PlyBinary));
    let m = read_mesh_from(&b, Format::PlyBinary, "x.ply").unwrap();
    assert_eq!(m.positions.len(), 4);
    assert_eq!(
        m.positions[0].map(f64::to_bits),
        [0.1f64, 0.0, -0.0].map(f64::to_bits)
    );
    assert_eq!(m.positions[3], [1e-300, 2.5e300, 7.0]);
    assert_eq!(m.faces, vec![vec![0, 1, 2], vec![3, 2, 1]]);
    assert_eq!(m.precision, Precision::F64);
    assert_eq!(m.face_lines, vec![0, 0]);
    // Cut anywhere inside the body: a truncation error, never a panic.
    let body = b.windows(11).position(|w| w == b"end_header\n").unwrap() + 11;
    for cut in body..b.len() {
        let e = read_mesh_from(&b[..cut], Format::PlyBinary, "x.ply").unwrap_err();
        assert!(e.to_string().contains("file ends after"), "{cut}: {e}");
    }
}

#[test]
fn ply_precision_follows_the_coordinate_types() {
    type Encoder<'a> = &'a dyn Fn(i32) -> Vec<u8>;
    let make = |ty: &str, encode: &dyn Fn(i32) -> Vec<u8>| {
        let mut b = format!(
            "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty {ty} x\nproperty {ty} y\nproperty {ty} z\nelement face 1\nproperty list uchar int vertex_index\nend_header\n"
        )
        .into_bytes();
        for v in [1, 0, 0, 0, 1, 0, 0, 0, 1] {
            b.extend(encode(v));
        }
        b.push(3);
        for i in [0i32, 1, 2] {
            b.extend_from_slice(&i.to_le_bytes());
        }
        b
    };
    let cases: [(&str, Encoder, Precision); 4] = [
        (
            "float",
            &|v| (v as f32).to_le_bytes().to_vec(),
            Precision::F32,
        ),
        (
            "short",
            &|v| (v as i16).to_le_bytes().to_vec(),
            Precision::F32,
        ),
        ("int", &|v| v.to_le_bytes().to_vec(), Precision::F64),
        (
            "float64",
            &|v| (v as f64).to_le_bytes().to_vec(),
            Precision::F64,
        ),
    ];
    for (ty, enc, precision) in cases {
        let m = read_mesh_from(&make(ty, enc), Format::PlyBinary, "p.ply").unwrap();
        assert_eq!(m.precision, precision, "{ty}");
        assert_eq!(
            m.positions,
            vec![[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]],
            "{ty}"
        );
        assert_eq!(m.faces, vec![vec![0, 1, 2]], "{ty}");
    }
}

#[test]
fn ply_ascii_reads_vertex_index_and_skips_other_elements() {
    let t = "ply\nformat ascii 1.0\ncomment x\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\nproperty list uchar float n\nelement material 1\nproperty uchar r\nelement face 1\nproperty list uchar int vertex_index\nproperty uchar flag\nend_header\n0.1 0 0 2 0.5 0.5\n1 0 0 0\n0 1 0 1 9\n\n7\n3 2 1 0 4\n";
    let m = read_mesh_from(t.as_bytes(), Format::PlyBinary, "a.ply").unwrap();
    assert_eq!(m.format, Format::PlyAscii);
    assert_eq!(m.positions[0][0], 0.1);
    assert_eq!(m.faces, vec![vec![2, 1, 0]]);
    assert_eq!(m.vertex_lines, vec![15, 16, 17]);
    assert_eq!(m.face_lines, vec![20]);
}

#[test]
fn stl_welds_equal_corners() {
    let ascii = "solid sq\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 1 1 0\nendloop\nendfacet\nfacet normal 0 0 1\nouter loop\nvertex -0 0 0\nvertex 1 1 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid sq\nsolid second\nfacet normal 0 0 0\nouter loop\nvertex 0.1 0 0\nvertex 1 0 0\nvertex 1e0 1 0\nendloop\nendfacet\nendsolid\n";
    let m = read_mesh_from(ascii.as_bytes(), Format::StlAscii, "sq.stl").unwrap();
    assert_eq!(m.positions.len(), 5);
    assert_eq!(m.faces, vec![vec![0, 1, 2], vec![0, 2, 3], vec![4, 1, 2]]);
    assert_eq!(m.face_lines, vec![2, 9, 18]);
    assert_eq!(m.vertex_lines, vec![4, 5, 6, 13, 20]);
    assert_eq!(m.positions[4][0], 0.1);
    assert_eq!(
        detect_format("sq.stl", ascii.as_bytes()),
        Some(Format::StlAscii)
    );
    assert_eq!(
        detect_format("noext", ascii.as_bytes()),
        Some(Format::StlAscii)
    );

    // The same in binary, with a header that starts with "solid".
    let mut b = b"solid looks like ascii".to_vec();
    b.resize(80, 0);
    b.extend_from_slice(&2u32.to_le_bytes());
    for t in [
        [[0.0f32, 0.0, 0.0], [1.0, 0.0, 0.0], [1.0, 1.0, 0.0]],
        [[-0.0, 0.0, 0.0], [1.0, 1.0, 0.0], [0.0, 1.0, 0.0]],
    ] {
        b.extend_from_slice(&[0; 12]);
        for p in t {
            for x in p {
                b.extend_from_slice(&x.to_le_bytes());
            }
        }
        b.extend_from_slice(&[0, 0]);
    }
    assert_eq!(detect_format("sq.stl", &b), Some(Format::StlBinary));
    let m = read_mesh_from(&b, Format::StlBinary, "sq.stl").unwrap();
    assert_eq!(m.positions.len(), 4);
    assert_eq!(m.faces, vec![vec![0, 1, 2], vec![0, 2, 3]]);
    assert_eq!(m.precision, Precision::F32);
    assert_eq!(m.vertex_lines, vec![0; 4]);
}

#[test]
fn format_names() {
    assert_eq!(Format::from_path(Path::new("a/B.OFF")), Some(Format::Off));
    assert_eq!(Format::from_path(Path::new("x.Obj")), Some(Format::Obj));
    assert_eq!(
        Format::from_path(Path::new("x.stl")),
        Some(Format::StlBinary)
    );
    assert_eq!(
        Format::from_path(Path::new("x.ply")),
        Some(Format::PlyBinary)
    );
    assert_eq!(Format::from_path(Path::new("x.glb")), Some(Format::Glb));
    assert_eq!(Format::from_path(Path::new("x.gltf")), None);
    assert_eq!(Format::from_path(Path::new("off")), None);
    for f in Format::ALL {
        assert!(!f.to_string().is_empty());
        assert_eq!(
            Format::from_path(Path::new(&format!("a.{}", f.extension()))).map(Format::extension),
            Some(f.extension())
        );
    }
    assert_eq!("stl-ascii".parse::<Format>(), Ok(Format::StlAscii));
    assert_eq!("PLY_ASCII".parse::<Format>(), Ok(Format::PlyAscii));
    assert!("vrml"
        .parse::<Format>()
        .unwrap_err()
        .to_string()
        .contains("unknown mesh format \"vrml\""));
    assert_eq!(Format::StlBinary.to_string(), "binary STL");
    let e = read_mesh_from(b"glTF", Format::Glb, "m.glb").unwrap_err();
    assert_eq!(e.to_string(), "m.glb: reading GLB files is not supported");
    assert_eq!(detect_format("noext", b"hello world"), None);
    let e = steinitz_io::read_mesh(Path::new("/nonexistent/dir/x.off")).unwrap_err();
    assert!(
        e.to_string()
            .starts_with("/nonexistent/dir/x.off: cannot read the file:"),
        "{e}"
    );
}

/// `mesh_bytes` of the mesh `positions`, `faces` without a comment.
fn encode(
    positions: &[[f64; 3]],
    faces: &[Vec<u32>],
    format: Format,
) -> Result<Vec<u8>, WriteError> {
    mesh_bytes(
        &MeshOut {
            positions,
            faces,
            comment: None,
        },
        format,
    )
}

const UNIT_SQUARE: [[f64; 3]; 4] = [
    [0.0, 0.0, 0.0],
    [1.0, 0.0, 0.0],
    [1.0, 1.0, 0.0],
    [0.0, 1.0, 0.0],
];

#[test]
fn writers_need_triangles_only_where_the_format_does() {
    let quad = [vec![0, 1, 2, 3]];
    for f in [Format::StlAscii, Format::StlBinary, Format::Glb] {
        let e = encode(&UNIT_SQUARE, &quad, f).unwrap_err();
        assert!(
            matches!(
                e,
                WriteError::NotTriangle {
                    face: 0,
                    len: 4,
                    ..
                }
            ),
            "{f}"
        );
        assert_eq!(
            e.to_string(),
            format!("{f} stores triangles only, but face 0 has 4 vertices (triangulate first)")
        );
    }
    for f in [
        Format::Off,
        Format::Obj,
        Format::PlyAscii,
        Format::PlyBinary,
    ] {
        assert!(encode(&UNIT_SQUARE, &quad, f).is_ok(), "{f}");
    }
}

#[test]
fn writers_check_indices_lengths_and_coordinates() {
    let e = encode(&UNIT_SQUARE, &[vec![0, 1, 9]], Format::Off).unwrap_err();
    assert_eq!(
        e.to_string(),
        "face 0 refers to vertex 9, but there are only 4 vertices"
    );
    let e = encode(&UNIT_SQUARE, &[vec![0, 1, 2], vec![0, 1]], Format::Obj).unwrap_err();
    assert_eq!(
        e.to_string(),
        "face 1 has 2 vertices, at least 3 are needed"
    );
    let nan = [[0.0, 0.0, 0.0], [f64::NAN, 0.0, 0.0], [1.0, 1.0, 0.0]];
    let tri = [vec![0, 1, 2]];
    let e = encode(&nan, &tri, Format::PlyAscii).unwrap_err();
    assert_eq!(
        e.to_string(),
        "vertex 1 has a coordinate that is not a finite number"
    );
    let huge = [[0.0, 0.0, 0.0], [1e300, 0.0, 0.0], [1.0, 1.0, 0.0]];
    let e = encode(&huge, &tri, Format::StlBinary).unwrap_err();
    assert_eq!(
        e.to_string(),
        "binary STL cannot hold this mesh: vertex 1 has a coordinate beyond the f32 range"
    );
    // ASCII STL keeps f64 exactly, even 1e300.
    let b = encode(&huge, &tri, Format::StlAscii).unwrap();
    assert_eq!(
        read_mesh_from(&b, Format::StlAscii, "h.stl")
            .unwrap()
            .positions[1][0],
        1e300
    );
}

#[test]
fn off_writer_layout() {
    let positions = [[0.1, -0.0, 1e-300], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0]];
    let faces = [vec![0, 1, 2]];
    let b = mesh_bytes(
        &MeshOut {
            positions: &positions,
            faces: &faces,
            comment: Some("made by a test"),
        },
        Format::Off,
    )
    .unwrap();
    assert_eq!(
        String::from_utf8(b).unwrap(),
        "OFF\n# made by a test\n3 1 0\n0.1 -0 1e-300\n1 0 0\n0 1 0\n3 0 1 2\n"
    );
}
