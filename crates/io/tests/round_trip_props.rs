//! Any finite f64 coordinates survive writing and reading bitwise in the
//! f64 formats (OFF, OBJ, ASCII STL, PLY ASCII and binary), and as f32 in
//! binary STL.

use proptest::prelude::*;
use steinitz_io::{mesh_bytes, read_mesh_from, Format, MeshOut};

fn finite() -> impl Strategy<Value = f64> {
    prop_oneof![
        any::<f64>().prop_filter("finite", |x| x.is_finite()),
        prop::sample::select(vec![
            0.0,
            -0.0,
            1e-5,
            1e16 - 2.0,
            1e16,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            -f64::MAX,
            0.1,
            1.0 / 3.0
        ]),
        (-1000i32..1000).prop_map(|i| i as f64 / 8.0),
    ]
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn f64_formats_round_trip_bitwise(coords in prop::collection::vec([finite(), finite(), finite()], 3..12)) {
        // Distinct vertices so that STL welding keeps them apart.
        let mut positions: Vec<[f64; 3]> = Vec::new();
        for p in coords {
            if !positions.iter().any(|q| q.iter().zip(&p).all(|(a, b)| a == b)) {
                positions.push(p);
            }
        }
        prop_assume!(positions.len() >= 3);
        let faces: Vec<Vec<u32>> = (1..positions.len() as u32 - 1).map(|k| vec![0, k, k + 1]).collect();
        let mesh = MeshOut { positions: &positions, faces: &faces, comment: None };
        for format in [Format::Off, Format::Obj, Format::StlAscii, Format::PlyAscii, Format::PlyBinary] {
            let bytes = mesh_bytes(&mesh, format).unwrap();
            let back = read_mesh_from(&bytes, format, "p").unwrap();
            prop_assert_eq!(&back.faces, &faces, "{}", format);
            for (a, b) in positions.iter().zip(&back.positions) {
                prop_assert_eq!(a.map(f64::to_bits), b.map(f64::to_bits), "{}", format);
            }
        }
    }

    #[test]
    fn binary_stl_round_trips_f32(coords in prop::collection::vec([any::<f32>(), any::<f32>(), any::<f32>()], 3..3 + 1)) {
        prop_assume!(coords.iter().flatten().all(|x| x.is_finite()));
        let positions: Vec<[f64; 3]> = coords.iter().map(|p| p.map(f64::from)).collect();
        let faces = vec![vec![0, 1, 2]];
        let bytes = mesh_bytes(&MeshOut { positions: &positions, faces: &faces, comment: None }, Format::StlBinary).unwrap();
        let back = read_mesh_from(&bytes, Format::StlBinary, "p").unwrap();
        for (k, &i) in back.faces[0].iter().enumerate() {
            let q = back.positions[i as usize];
            // Welding may merge -0 with 0; otherwise the values are the same bits.
            prop_assert_eq!(q.map(|x| x + 0.0), positions[k].map(|x| x + 0.0));
        }
    }
}
