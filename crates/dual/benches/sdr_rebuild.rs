//! Rebuilding a solid from its SDR alone (face planes and face graph) next
//! to rebuilding it from its ASDR (with vertex colours), on the octahedral
//! sphere of `8 n²` triangles (6-decimal coordinates, read exactly), and the phases of the SDR rebuild that the ASDR does not need.
//!
//! Run: `cargo bench -p steinitz-dual --bench sdr_rebuild` (optional
//! argument: `n`, default 354, about a million faces).

use std::time::Instant;
use steinitz_dual::canonical::canonical_form;
use steinitz_dual::{Asdr, Sdr};
use steinitz_graph::planarity::planar_embedding;
use steinitz_graph::spqr::is_triconnected;
use steinitz_solid::primitives::octahedral_sphere_solid;

fn main() {
    let n = std::env::args()
        .skip(1)
        .find_map(|a| a.parse::<usize>().ok())
        .unwrap_or(354);
    let solid = octahedral_sphere_solid(n);
    let sdr = Sdr::of_solid(&solid, None).expect("SDR");
    let asdr = Asdr::of_solid(&solid, Some(sdr.origin.clone())).expect("ASDR");
    println!(
        "sdr_rebuild: octahedral sphere n = {n}: {} faces, {} vertices",
        solid.faces().len(),
        solid.vertices().len()
    );
    let graph = sdr.fcg.to_graph();
    let t = Instant::now();
    let embedded = planar_embedding(&graph).is_some();
    let t_embed = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let triconnected = is_triconnected(&graph);
    let t_tri = t.elapsed().as_secs_f64();
    assert!(
        embedded && triconnected,
        "the sphere's face graph is polyhedral"
    );
    let t = Instant::now();
    let from_sdr = sdr.rebuild().expect("the face graph determines the sphere");
    let t_sdr = t.elapsed().as_secs_f64();
    let t = Instant::now();
    let from_asdr = asdr.rebuild().expect("ASDR rebuild");
    let t_asdr = t.elapsed().as_secs_f64();
    println!("  face graph: planar embedding {t_embed:.3} s, 3-connectivity {t_tri:.3} s");
    println!("  rebuild from the SDR alone  {t_sdr:.3} s");
    println!("  rebuild from the ASDR       {t_asdr:.3} s");
    // checked untimed: both give the original solid
    assert_eq!(canonical_form(&from_sdr), canonical_form(&solid));
    assert_eq!(canonical_form(&from_asdr), canonical_form(&solid));
    println!("  both rebuilt solids equal the original exactly");
}
