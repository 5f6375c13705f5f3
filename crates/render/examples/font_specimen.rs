//! Draws every glyph of the built-in stroke font (as picture titles and labels) into PNG files
//! `PREFIX_0.png` … `PREFIX_3.png`, to check the font by eye.
//!
//! `cargo run -p steinitz-render --example font_specimen -- PREFIX`

use steinitz_render::{render_dual_png, DualImage, View};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args()
        .nth(1)
        .ok_or("usage: font_specimen PREFIX")?;
    let lines = [
        "ABCDEFGHIJKLMNOPQRSTUVWXYZ",
        "abcdefghijklmnopqrstuvwxyz",
        "0123456789 .,:;-+=()[]{}/\\|_#*'\"!?%<>^~&$@ \u{b0}\u{d7}\u{b7}",
    ];
    let dual = DualImage {
        points: vec![[0.0, 0.0, 1.0], [0.6, 0.0, 0.8], [0.0, 0.6, -0.8]],
        arcs: vec![[0, 1], [1, 2]],
        labels: lines.iter().map(ToString::to_string).collect(),
    };
    let view = View {
        width: 1000,
        height: 400,
        title: Some(lines.join(" ")),
        ..View::default()
    };
    std::fs::write(format!("{out}_0.png"), render_dual_png(&dual, &view)?)?;
    for (k, line) in lines.iter().enumerate() {
        let big = View {
            width: 1400,
            height: 1000,
            title: Some(line.to_string()),
            ..View::default()
        };
        std::fs::write(
            format!("{out}_{}.png", k + 1),
            render_dual_png(&dual, &big)?,
        )?;
    }
    Ok(())
}
