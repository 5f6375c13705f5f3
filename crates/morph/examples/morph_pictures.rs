//! Morphs two solids and writes the GLB, a contact sheet and a GIF.
//!
//! `cargo run --release -p steinitz-morph --example morph_pictures -- A.off B.off OUTDIR [FRAMES]`
//!
//! `MORPH_METHOD=tutte-lift` picks the realizer (default Shapiro–Tal).
//! `icosphere:F` for A or B stands for a geodesic sphere of frequency F (20 F² triangles).

use std::path::PathBuf;

use image::AnimationDecoder;
use steinitz_morph::{morph_meshes, MorphOptions, NamedMesh, Schedule, View};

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
        method: match std::env::var("MORPH_METHOD").as_deref() {
            Ok("tutte-lift") => steinitz_morph::Method::TutteLift,
            _ => steinitz_morph::Method::ShapiroTal,
        },
    };
    let input = |arg: &str| -> Result<PathBuf, Box<dyn std::error::Error>> {
        let Some(f) = arg.strip_prefix("icosphere:") else {
            return Ok(PathBuf::from(arg));
        };
        let (p, t) = steinitz_morph::icosphere(f.parse()?, 3.0);
        let faces: Vec<Vec<u32>> = t
            .iter()
            .map(|f| f.iter().map(|&i| i as u32).collect())
            .collect();
        let path = out.join(format!("icosphere{f}.off"));
        steinitz_io::write_mesh(
            &path,
            &steinitz_io::MeshOut {
                positions: &p,
                faces: &faces,
                comment: None,
            },
            steinitz_io::Format::Off,
        )?;
        Ok(path)
    };
    let (a, b) = (input(&args[1])?, input(&args[2])?);
    let (name_a, name_b) = (a.display().to_string(), b.display().to_string());
    let (mesh_a, mesh_b) = (steinitz_io::read_mesh(&a)?, steinitz_io::read_mesh(&b)?);
    let m = morph_meshes(
        NamedMesh {
            name: &name_a,
            mesh: &mesh_a,
        },
        NamedMesh {
            name: &name_b,
            mesh: &mesh_b,
        },
        &opts,
    )?;
    println!("{:?}", m.stats);
    m.write_glb(&out.join("morph.glb"))?;
    // Hidden edges removed: dense merged meshes read better without dashes.
    let view = View {
        width: 320,
        height: 320,
        hidden_edges: steinitz_render::HiddenEdges::Removed,
        ..View::default()
    };
    m.write_contact_sheet(&out.join("sheet.png"), frames, &view)?;
    m.write_gif(&out.join("morph.gif"), frames, &view)?;
    // The middle GIF frame as a PNG, to look at the GIF's palette quality.
    let gif = std::fs::File::open(out.join("morph.gif"))?;
    let decoded = image::codecs::gif::GifDecoder::new(std::io::BufReader::new(gif))?
        .into_frames()
        .collect_frames()?;
    decoded[frames / 2]
        .buffer()
        .save(out.join("gif_middle_frame.png"))?;
    Ok(())
}
