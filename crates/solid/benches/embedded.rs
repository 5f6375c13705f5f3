//! The cost of the embeddedness check on the octahedral sphere of about a
//! million triangles, in the import of the `million` benchmark
//! (`crates/dual/benches/million.rs`): the sphere written as OFF (untimed),
//! then read, made exact and built into a validated solid by
//! [`build_solid`], which ends with the check (the faster of two runs);
//! then the check ([`check_embedded`]) alone on the built solid, best of
//! three. Import + validate without the check is the import's time less
//! the check's.
//!
//! Run: `cargo bench -p steinitz-solid --bench embedded` (optional argument:
//! the subdivision frequency `n`, default 354, giving `8 n²` triangles).
//! Target: the check adds at most 50 % to import + validate.

use std::path::PathBuf;
use std::time::Instant;

use steinitz_io::{read_mesh, write_mesh, Format, MeshOut};
use steinitz_solid::embedded::check_embedded;
use steinitz_solid::primitives::octahedral_sphere;
use steinitz_solid::{build_solid, BuildOptions, Soup};

/// Default frequency: `8 · 354²` = 1,002,528 triangles.
const DEFAULT_N: usize = 354;

/// Where the sphere's OFF file goes: beside the target directory's build outputs.
fn off_path(n: usize) -> PathBuf {
    let dir = std::env::current_exe()
        .ok()
        .and_then(|p| {
            p.parent()
                .and_then(std::path::Path::parent)
                .map(std::path::Path::to_path_buf)
        })
        .unwrap_or_else(std::env::temp_dir);
    dir.join(format!("embedded-sphere-n{n}.off"))
}

fn main() {
    let n = std::env::args()
        .skip(1)
        .find_map(|a| a.parse::<usize>().ok())
        .unwrap_or(DEFAULT_N);
    let (positions, faces) = octahedral_sphere(n);
    let faces: Vec<Vec<u32>> = faces
        .iter()
        .map(|f| f.iter().map(|&v| v as u32).collect())
        .collect();
    let path = off_path(n);
    write_mesh(
        &path,
        &MeshOut {
            positions: &positions,
            faces: &faces,
            comment: Some("octahedral sphere, 6-decimal coordinates (steinitz embedded benchmark)"),
        },
        Format::Off,
    )
    .expect("write the sphere");
    println!(
        "sphere: n = {n}, {} points, {} triangles, {} threads",
        positions.len(),
        faces.len(),
        rayon::current_num_threads()
    );
    drop((positions, faces));

    let resettable = std::fs::write("/proc/self/clear_refs", "5").is_ok();
    // the import twice, the faster counted (the machine may be shared)
    let mut best: Option<([f64; 3], steinitz_solid::Solid)> = None;
    let mut peak = 0.0;
    for run in 0..2 {
        let t = Instant::now();
        let raw = read_mesh(&path).expect("read the sphere");
        let read = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let (soup, _) = Soup::from_mesh(&raw, None).expect("exact coordinates");
        drop(raw);
        let exact = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let (solid, _) = build_solid(&soup, &BuildOptions::default()).expect("a valid solid");
        let build = t.elapsed().as_secs_f64();
        drop(soup);
        if run == 0 {
            peak = peak_mb();
        }
        let total = read + exact + build;
        if best.as_ref().is_none_or(|(b, _)| total < b.iter().sum()) {
            best = Some(([read, exact, build], solid));
        }
    }
    let ([read, exact, build], solid) = best.expect("two imports");
    let checks: Vec<f64> = (0..3)
        .map(|_| {
            let t = Instant::now();
            check_embedded(&solid).expect("an embedded surface");
            t.elapsed().as_secs_f64()
        })
        .collect();
    let check = checks.iter().copied().fold(f64::INFINITY, f64::min);
    let with = read + exact + build;
    let without = with - check;
    println!("read OFF                          {read:>7.3} s");
    println!("exact coordinates (soup)          {exact:>7.3} s");
    println!("build + validate, with the check  {build:>7.3} s");
    println!("import + validate, with the check {with:>7.3} s");
    println!(
        "the check alone                   {check:>7.3} s (best of {})",
        checks
            .iter()
            .map(|c| format!("{c:.3} s"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    println!("import + validate, without        {without:>7.3} s");
    println!(
        "the check adds {:.0} % to import + validate (target ≤ 50 %)",
        100.0 * check / without
    );
    if resettable {
        println!("peak memory of the first import (VmHWM) {peak:.0} MB");
    }
}

/// The resident-set peak of this process (`VmHWM`) in MB, 0 when unknown.
fn peak_mb() -> f64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM:"))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|v| v.parse::<f64>().ok())
        })
        .map_or(0.0, |kb| kb / 1024.0)
}
