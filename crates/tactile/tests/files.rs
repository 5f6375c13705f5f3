//! Tactile image files: the PNG + sidecar round trip, and each kind of bad file is a named error.

use std::path::Path;
use steinitz_tactile::files::{read_image_with, FileErrorKind};
use steinitz_tactile::{
    read_calibration, read_image, sidecar_path, simulate, write_calibration, write_image, Contact,
    NoiseModel, Sensor, SimulationOptions, TactileImage,
};

fn sample() -> (TactileImage, steinitz_tactile::Calibration) {
    let c = Contact {
        polygons: vec![vec![vec![
            [4.0, 3.0],
            [20.0, 3.0],
            [20.0, 12.0],
            [4.0, 12.0],
        ]]],
        segments: vec![],
        points: vec![],
        weight_n: 1.2,
        centre_of_pressure: [11.0, 8.0],
    };
    let opts = SimulationOptions {
        noise: NoiseModel::REALISTIC,
        seed: 5,
        ..SimulationOptions::default()
    };
    let s = simulate(&Sensor::LORD_LIKE, &c, &opts).unwrap();
    (s.image, s.calibration)
}

fn write_png(
    path: &Path,
    w: u32,
    h: u32,
    depth: png::BitDepth,
    color: png::ColorType,
    data: &[u8],
) {
    let mut bytes = Vec::new();
    let mut enc = png::Encoder::new(&mut bytes, w, h);
    enc.set_color(color);
    enc.set_depth(depth);
    let mut wr = enc.write_header().unwrap();
    wr.write_image_data(data).unwrap();
    wr.finish().unwrap();
    std::fs::write(path, bytes).unwrap();
}

#[test]
fn images_and_calibrations_read_back_as_written() {
    let dir = steinitz_testkit::scratch("tactile-files-round-trip");
    let (image, cal) = sample();
    let png = dir.join("pad.png");
    write_image(&png, &image).unwrap();
    assert!(sidecar_path(&png).is_file());
    assert_eq!(read_image(&png).unwrap(), image);
    // the sidecar is the documented JSON
    let side: serde_json::Value =
        serde_json::from_slice(&std::fs::read(dir.join("pad.json")).unwrap()).unwrap();
    assert_eq!(side["sensor"]["rows"], 10);
    assert_eq!(side["sensor"]["cols"], 16);
    assert_eq!(side["sensor"]["bits"], 8);
    assert!(side["force_plate"]["cop_mm"].as_array().unwrap().len() == 2);
    // raw counts, PNG row 0 = taxel row 0
    let decoder = png::Decoder::new(std::io::Cursor::new(std::fs::read(&png).unwrap()));
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size().unwrap()];
    reader.next_frame(&mut buf).unwrap();
    let i = image.counts.iter().position(|&c| c > 0).unwrap();
    assert_eq!(
        u16::from_be_bytes([buf[2 * i], buf[2 * i + 1]]),
        image.counts[i]
    );

    let cal_path = dir.join("cal.json");
    write_calibration(&cal_path, &image.sensor, &cal).unwrap();
    let back = read_calibration(&cal_path, &image.sensor).unwrap();
    for i in 0..image.sensor.len() {
        assert_eq!(back.is_dead(i), cal.is_dead(i));
    }
    for (a, b) in back.gain.iter().zip(&cal.gain) {
        assert!((a - b).abs() <= 1e-15 * b.abs());
    }
    // without a force plate the member is left out and reads back as none
    let plain = TactileImage {
        force_plate: None,
        ..image
    };
    write_image(&png, &plain).unwrap();
    assert_eq!(read_image(&png).unwrap().force_plate, None);
}

#[test]
fn bad_files_are_named_errors() {
    let dir = steinitz_testkit::scratch("tactile-files-bad");
    let (image, _) = sample();
    let png = dir.join("pad.png");
    write_image(&png, &image).unwrap();
    let side = dir.join("pad.json");
    let good_side = std::fs::read_to_string(&side).unwrap();

    // the image's size disagrees with the sidecar
    let other = dir.join("other.json");
    std::fs::write(&other, good_side.replace("\"rows\": 10", "\"rows\": 11")).unwrap();
    let e = read_image_with(&png, &other).unwrap_err();
    assert!(matches!(e.kind, FileErrorKind::SizeMismatch { .. }), "{e}");
    assert!(e.to_string().starts_with(&png.display().to_string()), "{e}");

    // a malformed sidecar names its file and the JSON path
    std::fs::write(
        &other,
        good_side.replace("\"pitch_mm\": 1.8", "\"pitch_mm\": \"wide\""),
    )
    .unwrap();
    let e = read_image_with(&png, &other).unwrap_err();
    assert!(e.to_string().contains("sensor.pitch_mm"), "{e}");
    assert!(
        e.to_string().starts_with(&other.display().to_string()),
        "{e}"
    );
    std::fs::write(&other, "{\"sensor\": {\"rows\": 10}").unwrap();
    let e = read_image_with(&png, &other).unwrap_err();
    assert!(matches!(e.kind, FileErrorKind::Json { .. }), "{e}");
    std::fs::write(&other, good_side.replace("\"bits\": 8", "\"bits\": 20")).unwrap();
    assert!(matches!(
        read_image_with(&png, &other).unwrap_err().kind,
        FileErrorKind::Sensor(_)
    ));

    // an 8-bit PNG
    write_png(
        &png,
        16,
        10,
        png::BitDepth::Eight,
        png::ColorType::Grayscale,
        &[0; 160],
    );
    let e = read_image(&png).unwrap_err();
    assert!(
        matches!(e.kind, FileErrorKind::NotSixteenBitGray { depth: 8, .. }),
        "{e}"
    );
    // a 16-bit RGB PNG
    write_png(
        &png,
        16,
        10,
        png::BitDepth::Sixteen,
        png::ColorType::Rgb,
        &[0; 960],
    );
    assert!(matches!(
        read_image(&png).unwrap_err().kind,
        FileErrorKind::NotSixteenBitGray { .. }
    ));

    // counts above 2^bits − 1 (the sidecar says 8 bits): taxel (row 2, col 3)
    let mut data = vec![0u8; 320];
    let i = 2 * 16 + 3;
    data[2 * i..2 * i + 2].copy_from_slice(&256u16.to_be_bytes());
    write_png(
        &png,
        16,
        10,
        png::BitDepth::Sixteen,
        png::ColorType::Grayscale,
        &data,
    );
    let e = read_image(&png).unwrap_err();
    assert!(
        matches!(
            e.kind,
            FileErrorKind::CountTooLarge {
                row: 2,
                col: 3,
                count: 256,
                ..
            }
        ),
        "{e}"
    );
    // not a PNG at all, and a missing sidecar
    std::fs::write(&png, b"not a png").unwrap();
    assert!(matches!(
        read_image(&png).unwrap_err().kind,
        FileErrorKind::Png(_)
    ));
    let e = read_image(&dir.join("missing.png")).unwrap_err();
    assert!(matches!(e.kind, FileErrorKind::Read(_)), "{e}");

    // a calibration for another grid, and a bad value
    let cal = dir.join("cal.json");
    std::fs::write(&cal, "{\"rows\": 3, \"cols\": 3}").unwrap();
    assert!(read_calibration(&cal, &Sensor::LORD_LIKE).is_err());
    std::fs::write(&cal, "{\"rows\": 10, \"cols\": 16, \"dead\": [[10, 0]]}").unwrap();
    let e = read_calibration(&cal, &Sensor::LORD_LIKE).unwrap_err();
    assert!(e.to_string().contains("dead[0]"), "{e}");
}
