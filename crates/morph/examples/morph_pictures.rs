//! Morphs two solids and writes the GLB, a contact sheet and a GIF.
//!
//! `cargo run --release -p steinitz-morph --example morph_pictures -- A.off B.off OUTDIR [FRAMES]`

use std::path::PathBuf;

use steinitz_morph::{morph_files, MorphOptions, Schedule, View};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().collect();
    if args.len() < 4 {
        eprintln!("usage: morph_pictures A B OUTDIR [FRAMES]");
        std::process::exit(2);
    }
    let out = PathBuf::from(&args[3]);
    std::fs::create_dir_all(&out)?;
    let frames = args.get(4).map(|s| s.parse()).transpose()?.unwrap_or(9);
    let opts = MorphOptions {
        frames,
        schedule: Schedule::Smooth,
        ..MorphOptions::default()
    };
    let m = morph_files(args[1].as_ref(), args[2].as_ref(), &opts)?;
    println!("{:?}", m.stats);
    m.write_glb(&out.join("morph.glb"))?;
    let view = View {
        width: 320,
        height: 320,
        ..View::default()
    };
    m.write_contact_sheet(&out.join("sheet.png"), frames, &view)?;
    m.write_gif(&out.join("morph.gif"), frames, &view)?;
    Ok(())
}
