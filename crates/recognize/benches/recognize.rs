//! Time per recognition query against libraries of 20 and 100 shared convex solids (scaled to about 40 mm),
//! noise-free images on the 64 × 64 pad. Prints its figures; run with `cargo bench -p steinitz-recognize`.

#![allow(missing_docs)]

#[path = "../tests/common/mod.rs"]
mod common;

use std::time::Instant;
use steinitz_pose::Index;
use steinitz_recognize::{recognize_touch, RecognizeOptions};
use steinitz_testkit::data_files;

fn main() {
    let files = data_files("convex", "off");
    if files.len() < 100 {
        println!("recognize bench: skipped, the shared convex solids are not there");
        return;
    }
    let options = RecognizeOptions::default();
    for n in [20, 100] {
        let mut index = Index::new(steinitz_pose::DEFAULT_MIN_MARGIN);
        for path in &files[..n] {
            index.models.push(common::indexed(path).0);
        }
        let poses: usize = index.models.iter().map(|m| m.poses.len()).sum();
        let queries: Vec<_> = (0..n)
            .step_by(n / 10)
            .map(|m| common::image_of(&index.models[m], 0, 63.0, 65.0, 0.4))
            .collect();
        let started = Instant::now();
        for image in &queries {
            let got = recognize_touch(&index, image, None, &options).expect("a recognizable image");
            assert!(!got.candidates.is_empty());
        }
        let ms = 1e3 * started.elapsed().as_secs_f64() / queries.len() as f64;
        println!(
            "recognize: {n} models, {poses} poses: {ms:.1} ms per query ({} queries)",
            queries.len()
        );
    }
}
