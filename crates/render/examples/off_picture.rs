//! Draws an OFF file (polygons; sides between coplanar faces are not drawn) as PNG and SVG.
//!
//! `cargo run -p steinitz-render --example off_picture -- INPUT.off OUT_PREFIX`
//! writes `OUT_PREFIX.png`, `OUT_PREFIX.svg` and, for solids around the origin, `OUT_PREFIX_pair.png`.

use std::collections::HashMap;

use steinitz_render::{
    auto_view, render_pair_png, render_png, render_svg, samples, RenderFace, RenderMesh, View,
};

fn read_off(text: &str) -> Result<RenderMesh, String> {
    let mut t = text
        .lines()
        .map(|l| l.split('#').next().unwrap_or(""))
        .flat_map(str::split_whitespace);
    if !t.next().is_some_and(|h| h.starts_with("OFF")) {
        return Err("not an OFF file".into());
    }
    let mut num = || -> Result<f64, String> {
        t.next()
            .ok_or("file ends early")?
            .parse::<f64>()
            .map_err(|e| e.to_string())
    };
    let (nv, nf) = (num()? as usize, num()? as usize);
    num()?;
    let positions: Vec<[f64; 3]> = (0..nv)
        .map(|_| Ok([num()?, num()?, num()?]))
        .collect::<Result<_, String>>()?;
    let mut faces = Vec::with_capacity(nf);
    for fi in 0..nf {
        let k = num()? as usize;
        let l: Vec<usize> = (0..k)
            .map(|_| num().map(|x| x as usize))
            .collect::<Result<_, _>>()?;
        let mut n = [0.0; 3];
        for i in 0..k {
            let (p, q) = (
                positions.get(l[i]).ok_or("bad index")?,
                positions.get(l[(i + 1) % k]).ok_or("bad index")?,
            );
            n[0] += (p[1] - q[1]) * (p[2] + q[2]);
            n[1] += (p[2] - q[2]) * (p[0] + q[0]);
            n[2] += (p[0] - q[0]) * (p[1] + q[1]);
        }
        faces.push(RenderFace {
            loops: vec![l],
            normal: n,
            label: Some(fi.to_string()),
            color: None,
        });
    }
    let unit = |v: [f64; 3]| {
        let n = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        v.map(|c| c / n)
    };
    let mut sides: HashMap<(usize, usize), Vec<usize>> = HashMap::new();
    for (fi, f) in faces.iter().enumerate() {
        let l = &f.loops[0];
        for i in 0..l.len() {
            let (a, b) = (l[i], l[(i + 1) % l.len()]);
            sides.entry((a.min(b), a.max(b))).or_default().push(fi);
        }
    }
    let mut edges: Vec<[usize; 2]> = sides
        .iter()
        .filter(|(_, fs)| {
            fs.len() != 2 || {
                let (a, b) = (unit(faces[fs[0]].normal), unit(faces[fs[1]].normal));
                a[0] * b[0] + a[1] * b[1] + a[2] * b[2] < 1.0 - 1e-9
            }
        })
        .map(|(&(a, b), _)| [a, b])
        .collect();
    edges.sort_unstable();
    Ok(RenderMesh {
        positions,
        faces,
        edges,
    })
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut args = std::env::args().skip(1);
    let (Some(input), Some(prefix)) = (args.next(), args.next()) else {
        return Err("usage: off_picture INPUT.off OUT_PREFIX".into());
    };
    let mesh = read_off(&std::fs::read_to_string(&input)?).map_err(|e| format!("{input}: {e}"))?;
    let name = std::path::Path::new(&input)
        .file_stem()
        .map(|s| s.to_string_lossy().to_string())
        .unwrap_or_default();
    let view = View {
        title: Some(name.clone()),
        show_face_labels: mesh.faces.len() <= 64,
        ..auto_view(&mesh)
    };
    std::fs::write(format!("{prefix}.png"), render_png(&mesh, &view)?)?;
    std::fs::write(format!("{prefix}.svg"), render_svg(&mesh, &view)?)?;
    let dual = samples::dual_image(&mesh);
    if dual.points.iter().all(|p| p.iter().all(|c| c.abs() < 1e3)) {
        let pair = View {
            width: 1200,
            height: 600,
            ..view
        };
        std::fs::write(
            format!("{prefix}_pair.png"),
            render_pair_png(&mesh, &dual, &pair)?,
        )?;
    }
    Ok(())
}
