//! Readers never panic: random bytes and random mutations of valid files,
//! fed to every reader, give a mesh or an error.

use proptest::prelude::*;
use steinitz_io::{detect_format, mesh_bytes, read_mesh_from, Format, MeshOut, RawMesh};

/// Copies of three shared data files, so that the fuzzing needs no data
/// folder: `convex/cube.off` (polymake's header with a comment line),
/// `openscad/lshape.off` (`OpenSCAD`'s one-line header, lines ending in a space)
/// and `convex/johnson01.off` (17-digit coordinates).
const CUBE_OFF: &str = r#"OFF
# cube (convex; coordinates from polymake 4.6, exact values rounded to double)
8 6 0
-1 -1 -1
1 -1 -1
-1 1 -1
1 1 -1
-1 -1 1
1 -1 1
-1 1 1
1 1 1
4 0 4 6 2
4 7 5 1 3
4 5 4 0 1
4 2 6 7 3
4 0 2 3 1
4 6 4 5 7
"#;
const LSHAPE_OFF: &str = r#"OFF 12 20 0
30 0 10 
30 10 0 
30 10 10 
30 0 0 
10 30 10 
0 30 10 
10 10 10 
0 0 10 
10 10 0 
0 0 0 
0 30 0 
10 30 0 
3 0 1 2
3 1 0 3
3 4 5 6
3 6 0 2
3 6 7 0
3 7 6 5
3 3 8 1
3 9 8 3
3 10 8 9
3 8 10 11
3 9 5 10
3 5 9 7
3 1 6 2
3 6 1 8
3 9 0 7
3 0 9 3
3 6 11 4
3 11 6 8
3 11 5 4
3 5 11 10
"#;
const JOHNSON01_OFF: &str = r#"OFF
# johnson01 (convex; coordinates from polymake 4.6, exact values rounded to double)
5 5 0
-1 -1 -0.28284271247461901
1 -1 -0.28284271247461901
-1 1 -0.28284271247461901
1 1 -0.28284271247461901
0 0 1.131370849898476
3 2 0 4
4 1 0 2 3
3 4 0 1
3 2 4 3
3 4 1 3
"#;

/// Valid files of every readable format.
fn seeds() -> Vec<Vec<u8>> {
    let mut seeds: Vec<Vec<u8>> = [CUBE_OFF, LSHAPE_OFF, JOHNSON01_OFF]
        .map(|t| t.as_bytes().to_vec())
        .to_vec();
    let cube = read_mesh_from(&seeds[0], Format::Off, "cube.off").unwrap();
    let lshape = read_mesh_from(&seeds[1], Format::Off, "lshape.off").unwrap();
    let quads = MeshOut {
        positions: &cube.positions,
        faces: &cube.faces,
        comment: Some("seed"),
    };
    let tris = MeshOut {
        positions: &lshape.positions,
        faces: &lshape.faces,
        comment: None,
    };
    for format in [Format::Obj, Format::PlyAscii, Format::PlyBinary] {
        seeds.push(mesh_bytes(&quads, format).unwrap());
    }
    for format in [Format::StlAscii, Format::StlBinary] {
        seeds.push(mesh_bytes(&tris, format).unwrap());
    }
    seeds
}

/// Reads `bytes` with every reader; checks the invariants of any success.
fn read_all(bytes: &[u8]) {
    for format in Format::ALL {
        if let Ok(m) = read_mesh_from(bytes, format, "fuzz") {
            check(&m);
        }
    }
    let _ = detect_format("fuzz", bytes);
    let _ = detect_format("fuzz.stl", bytes);
    let _ = detect_format("fuzz.ply", bytes);
}

fn check(m: &RawMesh) {
    assert_eq!(m.faces.len(), m.face_lines.len());
    assert_eq!(m.positions.len(), m.vertex_lines.len());
    assert!(m.positions.iter().flatten().all(|x| x.is_finite()));
    for f in &m.faces {
        assert!(f.len() >= 3);
        assert!(f.iter().all(|&i| (i as usize) < m.positions.len()));
    }
}

#[derive(Debug, Clone)]
enum Mutation {
    Set(usize, u8),
    Insert(usize, Vec<u8>),
    Delete(usize, usize),
    Truncate(usize),
    Duplicate(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), any::<u8>()).prop_map(|(i, b)| Mutation::Set(i, b)),
        (
            any::<usize>(),
            prop::sample::select(vec![
                b" ".to_vec(),
                b"\n".to_vec(),
                b"-".to_vec(),
                b"9999999999".to_vec(),
                b"nan".to_vec(),
                b"#".to_vec(),
                b"/".to_vec(),
                b"0".to_vec(),
                vec![0xff],
                vec![0, 0, 0, 0x7f]
            ])
        )
            .prop_map(|(i, s)| Mutation::Insert(i, s)),
        (any::<usize>(), 1usize..16).prop_map(|(i, n)| Mutation::Delete(i, n)),
        any::<usize>().prop_map(Mutation::Truncate),
        (any::<usize>(), 1usize..64).prop_map(|(i, n)| Mutation::Duplicate(i, n)),
    ]
}

fn apply(bytes: &mut Vec<u8>, m: &Mutation) {
    if bytes.is_empty() {
        return;
    }
    let len = bytes.len();
    match m {
        Mutation::Set(i, b) => bytes[i % len] = *b,
        Mutation::Insert(i, s) => {
            let at = i % (len + 1);
            bytes.splice(at..at, s.iter().copied());
        }
        Mutation::Delete(i, n) => {
            let at = i % len;
            bytes.drain(at..(at + n).min(len));
        }
        Mutation::Truncate(i) => bytes.truncate(i % len),
        Mutation::Duplicate(i, n) => {
            let at = i % len;
            let chunk: Vec<u8> = bytes[at..(at + n).min(len)].to_vec();
            bytes.splice(at..at, chunk);
        }
    }
}

#[test]
fn seeds_are_valid() {
    for (k, s) in seeds().iter().enumerate() {
        let format = detect_format("seed", s).unwrap_or_else(|| panic!("seed {k} undetected"));
        let m = read_mesh_from(s, format, "seed").unwrap_or_else(|e| panic!("seed {k}: {e}"));
        check(&m);
        assert!(!m.faces.is_empty());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 512, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
        read_all(&bytes);
    }

    #[test]
    fn random_text_never_panics(prefix in prop::sample::select(vec!["OFF\n", "OFF 3 1 0\n", "ply\nformat ascii 1.0\n", "ply\nformat binary_big_endian 1.0\nelement vertex 2\n", "solid x\n", "v 1 2 3\nf ", ""]),
                                body in "[ 0-9a-z.\\-+#/\n]{0,300}") {
        let text = format!("{prefix}{body}");
        read_all(text.as_bytes());
    }

    #[test]
    fn mutated_valid_files_never_panic(seed in 0usize..8, mutations in prop::collection::vec(mutation(), 1..6)) {
        let seeds = seeds();
        let mut bytes = seeds[seed % seeds.len()].clone();
        for m in &mutations {
            apply(&mut bytes, m);
        }
        read_all(&bytes);
    }
}
