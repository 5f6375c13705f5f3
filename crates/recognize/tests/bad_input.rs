//! Images that cannot be recognized are named errors, and doubtful ones are flagged with lower confidence;
//! nothing panics.

mod common;

use steinitz_pose::Index;
use steinitz_recognize::{recognize_touch, Flag, RecognizeError, RecognizeOptions};
use steinitz_tactile::analysis::AnalysisError;
use steinitz_testkit::{data_files, require_data};

/// An index of two OpenSCAD solids.
fn library() -> Index {
    let mut index = Index::new(steinitz_pose::DEFAULT_MIN_MARGIN);
    for name in ["genus2_plate", "fig5_steps"] {
        let path = data_files("openscad", "off")
            .into_iter()
            .find(|p| p.file_stem().unwrap() == name)
            .unwrap();
        index.models.push(common::indexed(&path).0);
    }
    index
}

#[test]
fn empty_index_empty_pad_and_wrong_size_are_named_errors() {
    let _data = require_data!("empty_index_empty_pad_and_wrong_size_are_named_errors");
    let index = library();
    let options = RecognizeOptions::default();
    let image = common::image_of(&index.models[0], 0, 64.0, 64.0, 0.3);
    let none = Index::new(0.1);
    assert_eq!(
        recognize_touch(&none, &image, None, &options).unwrap_err(),
        RecognizeError::EmptyIndex
    );
    let mut empty = image.clone();
    empty.counts.iter_mut().for_each(|c| *c = 0);
    empty.force_plate = None;
    assert_eq!(
        recognize_touch(&index, &empty, None, &options).unwrap_err(),
        RecognizeError::EmptyPad
    );
    let mut short = image.clone();
    short.counts.truncate(100);
    assert!(matches!(
        recognize_touch(&index, &short, None, &options).unwrap_err(),
        RecognizeError::Analysis(AnalysisError::ImageSize { len: 100, .. })
    ));
    let mut bad = image;
    bad.sensor.pitch_mm = f64::NAN;
    assert!(matches!(
        recognize_touch(&index, &bad, None, &options).unwrap_err(),
        RecognizeError::Analysis(AnalysisError::Sensor(_))
    ));
}

#[test]
fn saturation_two_objects_and_unknown_weights_are_flagged_with_lower_confidence() {
    let _data = require_data!(
        "saturation_two_objects_and_unknown_weights_are_flagged_with_lower_confidence"
    );
    let index = library();
    let options = RecognizeOptions::default();
    let image = common::image_of(&index.models[0], 0, 64.0, 64.0, 0.3);
    let clean = recognize_touch(&index, &image, None, &options).unwrap();
    assert!(clean.flags.is_empty(), "{:?}", clean.flags);
    let best = clean.candidates[0].confidence;
    assert!(best > 0.4, "{best}");

    let mut saturated = image.clone();
    let hot = saturated.counts.iter().position(|&c| c > 0).unwrap();
    saturated.counts[hot] = saturated.sensor.max_count();
    let got = recognize_touch(&index, &saturated, None, &options).unwrap();
    assert!(got.flags.contains(&Flag::Saturated), "{:?}", got.flags);
    assert!(
        got.candidates[0].confidence <= 0.5,
        "{}",
        got.candidates[0].confidence
    );

    let other = common::image_of(&index.models[1], 0, 30.0, 30.0, 1.0);
    let mut two = image.clone();
    for (c, d) in two.counts.iter_mut().zip(&other.counts) {
        *c = c.saturating_add(*d);
    }
    two.force_plate = None;
    let got = recognize_touch(&index, &two, None, &options).unwrap();
    assert!(
        got.flags.contains(&Flag::SeveralComponents),
        "{:?}",
        got.flags
    );
    assert!(
        got.candidates
            .first()
            .is_none_or(|c| c.confidence < best && c.score < 0.95),
        "one candidate cannot explain two objects: {:?}",
        got.candidates.first()
    );

    // the same footprint ten times heavier: no model weighs that much
    let mut heavy = image;
    heavy.force_plate = heavy.force_plate.map(|mut f| {
        f.fz_n *= 10.0;
        f
    });
    let got = recognize_touch(&index, &heavy, None, &options).unwrap();
    assert!(got.flags.contains(&Flag::WeightMismatch), "{:?}", got.flags);
    assert!(
        got.candidates.iter().all(|c| c.score < 0.1),
        "{:?}",
        got.candidates.first()
    );
}
