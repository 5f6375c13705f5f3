#![allow(missing_docs)]
mod common;
use steinitz_pose::Index;
use steinitz_recognize::{recognize_touch, RecognizeOptions};
use steinitz_testkit::data_files;
#[test]
fn debug() {
    let mut index = Index::new(0.1);
    for p in data_files("convex", "off")
        .iter()
        .chain(&data_files("openscad", "off"))
    {
        index.models.push(common::indexed(p).0);
    }
    for (name, pose, x, y, deg) in [
        ("johnson24", 11usize, 58.3, 69.1, 37.0f64),
        ("cone_on_box", 8, 64.0, 64.0, 0.0),
    ] {
        let m = index.models.iter().position(|m| m.name == name).unwrap();
        let image = common::image_of(&index.models[m], pose, x, y, deg.to_radians());
        let r = recognize_touch(&index, &image, None, &RecognizeOptions::default()).unwrap();
        eprintln!("{name} {pose}: obs {:?} flags {:?}", r.observed, r.flags);
        for c in &r.candidates {
            eprintln!(
                "   {} {} score {:.5} {:?}",
                c.name, c.pose, c.score, c.placement
            );
        }
        let mut opts = RecognizeOptions::default();
        opts.short_list = 200;
        let r = recognize_touch(&index, &image, None, &opts).unwrap();
        eprintln!("  with 200: short {} ", r.short_listed);
        for c in r.candidates.iter().take(4) {
            eprintln!(
                "   {} {} score {:.5} {:?}",
                c.name, c.pose, c.score, c.placement
            );
        }
    }
}
