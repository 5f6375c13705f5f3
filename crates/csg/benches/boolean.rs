//! Boolean benchmark: sphere minus a moved sphere (exact polyhedra with
//! vertices on a dyadic grid), the union of a 10×10×10 grid of slightly
//! rotated cubes (all at once and one by one), and Menger sponges as one
//! n-ary difference. Each case runs in its own process so that its peak
//! memory is its own; seconds and peak memory are printed per case, and,
//! when `manifold3d` imports in python3, Manifold's time on the same
//! meshes (pinned to one core with `taskset -c 0`) and the ratio; when
//! `openscad` is installed, OpenSCAD's whole run on the same meshes
//! (`import` of OFF files and the Boolean, one core, stopped after
//! `STEINITZ_BENCH_OPENSCAD_TIMEOUT` seconds, default 300;
//! `STEINITZ_BENCH_NO_OPENSCAD=1` leaves it out).
//!
//! `cargo bench -p steinitz-csg --bench boolean` runs the default cases;
//! `STEINITZ_BENCH_LARGE=1` adds the 1M-triangle spheres and the depth-4
//! sponge; `... --bench boolean -- CASE` runs one case.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;
use steinitz_csg::{boolean, BooleanOp};
use steinitz_exact::{AffineMap, Int, Point, Rational};
use steinitz_solid::motion::ApplyToSolid;
use steinitz_solid::primitives::{cuboid, octahedral_sphere};
use steinitz_solid::triangulate::triangulate;
use steinitz_solid::{build_solid, BuildOptions, Solid, Soup};

fn q(n: i64, d: i64) -> Rational {
    Rational::from_parts_signed(Int::from(n), Int::from(d))
}

/// The octahedral sphere of frequency `n` (`8 n²` triangles) of radius 1,
/// vertices rounded to the grid `2^-24` and moved by `shift`.
fn sphere(n: usize, shift: [f64; 3]) -> Solid {
    let (pos, faces) = octahedral_sphere(n);
    let g = f64::from(1u32 << 24);
    let points = pos
        .iter()
        .map(|p| {
            let c = [0, 1, 2].map(|k| ((p[k] + shift[k]) * g).round() as i128);
            Point::from_i128([c[0], c[1], c[2], 1 << 24]).expect("w > 0")
        })
        .collect();
    build_solid(&Soup::new(points, faces), &BuildOptions::default())
        .expect("a closed sphere")
        .0
}

/// The 10×10×10 grid of unit cubes at spacing 4/5, each turned slightly
/// about its own centre by a rational quaternion.
fn cube_grid() -> Vec<Solid> {
    let mut out = Vec::with_capacity(1000);
    for x in 0..10i64 {
        for y in 0..10i64 {
            for z in 0..10i64 {
                let c = cuboid([q(-1, 2), q(-1, 2), q(-1, 2)], [q(1, 2), q(1, 2), q(1, 2)])
                    .expect("a cube");
                let i = x * 100 + y * 10 + z;
                let r = AffineMap::from_quaternion([
                    q(64, 1),
                    q(1 + i % 3, 1),
                    q(1 + i % 5, 2),
                    q(1 + i % 7, 3),
                ])
                .expect("a rotation");
                let t = AffineMap::translation([q(4 * x, 5), q(4 * y, 5), q(4 * z, 5)]);
                out.push(t.after(&r).apply_to_solid(&c).expect("moved"));
            }
        }
    }
    out
}

/// The cube `[0, 3^d]³` and the bars whose removal leaves the Menger
/// sponge of depth `d`: along each axis, the square tunnels of every level.
fn menger(d: u32) -> (Solid, Vec<Solid>) {
    let size = 3i64.pow(d);
    let cube = cuboid(
        [q(0, 1), q(0, 1), q(0, 1)],
        [q(size, 1), q(size, 1), q(size, 1)],
    )
    .expect("the cube");
    let mut bars = Vec::new();
    for level in 1..=d {
        let cell = 3i64.pow(d - level);
        let n = 3i64.pow(level);
        for a in 0..n {
            for b in 0..n {
                // the tunnel of this level: both digits 1 at this level
                if a % 3 != 1 || b % 3 != 1 {
                    continue;
                }
                let (lo_a, lo_b) = (a * cell, b * cell);
                for axis in 0..3 {
                    let mut lo = [q(lo_a, 1), q(lo_b, 1), q(-1, 1)];
                    let mut hi = [q(lo_a + cell, 1), q(lo_b + cell, 1), q(size + 1, 1)];
                    lo.rotate_right(axis);
                    hi.rotate_right(axis);
                    bars.push(cuboid(lo, hi).expect("a bar"));
                }
            }
        }
    }
    (cube, bars)
}

/// Peak resident memory of this process in MiB (`VmHWM`).
fn peak_mib() -> f64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap_or_default();
    s.lines()
        .find(|l| l.starts_with("VmHWM:"))
        .and_then(|l| l.split_whitespace().nth(1))
        .and_then(|k| k.parse::<f64>().ok())
        .map_or(f64::NAN, |k| k / 1024.0)
}

/// Writes the solid's triangles as an OFF file (coordinates as the
/// nearest doubles, printed to round-trip).
fn write_off(s: &Solid, path: &Path) {
    let tris = triangulate(s).expect("triangles");
    let mut f = std::io::BufWriter::new(std::fs::File::create(path).expect("file"));
    writeln!(f, "OFF\n{} {} 0", s.vertices().len(), tris.len()).unwrap();
    for p in s.vertices() {
        let c = p.to_f64();
        writeln!(f, "{:?} {:?} {:?}", c[0], c[1], c[2]).unwrap();
    }
    for (t, _) in &tris {
        writeln!(f, "3 {} {} {}", t[0], t[1], t[2]).unwrap();
    }
}

const MANIFOLD: &str = r#"
import sys, time, numpy as np
from manifold3d import Manifold, Mesh64, OpType
def load(p):
    with open(p) as f:
        f.readline(); nv, nf, _ = map(int, f.readline().split())
        v = np.array([list(map(float, f.readline().split())) for _ in range(nv)], dtype=np.float64)
        t = np.array([list(map(int, f.readline().split()))[1:] for _ in range(nf)], dtype=np.uint32)
    return Manifold(Mesh64(vert_properties=v, tri_verts=t))
mode, files = sys.argv[1], sys.argv[2:]
ms = [load(p) for p in files]
t0 = time.perf_counter()
if mode == "difference":
    r = ms[0] - Manifold.batch_boolean(ms[1:], OpType.Add) if len(ms) > 2 else ms[0] - ms[1]
elif mode == "union":
    r = Manifold.batch_boolean(ms, OpType.Add)
elif mode == "union_one_by_one":
    r = ms[0]
    for m in ms[1:]:
        r = r + m
r.num_vert()
print(time.perf_counter() - t0, r.num_tri(), r.volume())
"#;

/// Manifold's seconds on the operands (written as OFF files), or `None`
/// when `manifold3d` is not there.
fn manifold_seconds(mode: &str, solids: &[&Solid], dir: &Path) -> Option<f64> {
    let ok = Command::new("python3")
        .args(["-c", "import manifold3d"])
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        return None;
    }
    let script = dir.join("manifold_bench.py");
    std::fs::write(&script, MANIFOLD).ok()?;
    let mut files: Vec<PathBuf> = Vec::new();
    for (i, s) in solids.iter().enumerate() {
        let p = dir.join(format!("operand_{i}.off"));
        write_off(s, &p);
        files.push(p);
    }
    let mut cmd = Command::new("taskset");
    cmd.args(["-c", "0", "python3"])
        .arg(&script)
        .arg(mode)
        .args(&files);
    let out = cmd.output().ok()?;
    let text = String::from_utf8_lossy(&out.stdout);
    let secs = text.split_whitespace().next()?.parse().ok();
    for f in files {
        let _ = std::fs::remove_file(f);
    }
    secs
}

/// OpenSCAD's seconds (the whole run: importing the operands' OFF files,
/// the Boolean by CGAL's Nef polyhedra, writing the result), or `None` when
/// `openscad` is not installed; `Err` with a word when it failed or ran past
/// `STEINITZ_BENCH_OPENSCAD_TIMEOUT` seconds (default 300).
fn openscad_seconds(mode: &str, solids: &[&Solid], dir: &Path) -> Option<Result<f64, String>> {
    let ok = Command::new("openscad")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        return None;
    }
    let mut imports = Vec::new();
    for (i, s) in solids.iter().enumerate() {
        let p = dir.join(format!("openscad_operand_{i}.off"));
        write_off(s, &p);
        imports.push(format!("import(\"{}\");", p.display()));
    }
    let body = match mode {
        "difference" => format!("difference() {{ {} }}", imports.join(" ")),
        "union" => format!("union() {{ {} }}", imports.join(" ")),
        // one union per operand, innermost first
        _ => imports[1..].iter().fold(imports[0].clone(), |acc, m| {
            format!("union() {{ {acc} {m} }}")
        }),
    };
    let script = dir.join("bench.scad");
    std::fs::write(&script, body).ok()?;
    let timeout = std::env::var("STEINITZ_BENCH_OPENSCAD_TIMEOUT").unwrap_or_else(|_| "300".into());
    let start = Instant::now();
    let out = Command::new("timeout")
        .arg(&timeout)
        .args(["taskset", "-c", "0", "openscad", "-o"])
        .arg(dir.join("openscad_result.off"))
        .arg(&script)
        .output()
        .ok()?;
    let secs = start.elapsed().as_secs_f64();
    Some(match out.status.code() {
        Some(0) => Ok(secs),
        Some(124) => Err(format!("over {timeout} s")),
        _ => Err("failed".into()),
    })
}

/// Runs one case in this process and prints its line.
fn run_case(name: &str) {
    let dir = std::env::temp_dir().join(format!("steinitz-boolean-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch folder");
    let (op, operands, mode): (BooleanOp, Vec<Solid>, &str) = match name {
        "sphere-10k" | "sphere-100k" | "sphere-1m" => {
            let n = match name {
                "sphere-10k" => 35,
                "sphere-100k" => 112,
                _ => 354,
            };
            let a = sphere(n, [0.0; 3]);
            let b = sphere(n, [0.3, 0.2, 0.1]);
            (BooleanOp::Difference, vec![a, b], "difference")
        }
        "cubes-batched" | "cubes-one-by-one" => (
            BooleanOp::Union,
            cube_grid(),
            if name == "cubes-batched" {
                "union"
            } else {
                "union_one_by_one"
            },
        ),
        "menger-3" | "menger-4" => {
            let (c, mut bars) = menger(if name == "menger-3" { 3 } else { 4 });
            bars.insert(0, c);
            (BooleanOp::Difference, bars, "difference")
        }
        _ => panic!("unknown case {name}"),
    };
    let refs: Vec<&Solid> = operands.iter().collect();
    let tris: usize = operands
        .iter()
        .map(|s| triangulate(s).map_or(0, |t| t.len()))
        .sum();
    let start = Instant::now();
    let result = if mode == "union_one_by_one" {
        let mut acc = operands[0].clone();
        for s in &operands[1..] {
            acc = boolean(op, &[&acc, s])
                .expect("boolean")
                .solid
                .expect("not empty");
        }
        acc
    } else {
        boolean(op, &refs)
            .expect("boolean")
            .solid
            .expect("not empty")
    };
    let secs = start.elapsed().as_secs_f64();
    let peak = peak_mib();
    let vol = steinitz_solid::measure::volume(&result);
    let manifold = manifold_seconds(mode, &refs, &dir);
    let openscad = if std::env::var_os("STEINITZ_BENCH_NO_OPENSCAD").is_some() {
        None
    } else {
        openscad_seconds(mode, &refs, &dir)
    };
    let _ = std::fs::remove_dir_all(&dir);
    println!(
        "{name:18} operands {:5} input triangles {tris:8}  result V {:7} F {:7}  volume ≈ {:.6}  steinitz {secs:9.3} s  peak {peak:8.1} MiB  {}{}",
        operands.len(),
        result.vertices().len(),
        result.faces().len(),
        steinitz_exact::number::rational_to_f64(&vol),
        match manifold {
            Some(m) => format!("manifold {m:8.3} s  ratio {:7.2}", secs / m),
            None => "manifold: not installed".into(),
        },
        match openscad {
            Some(Ok(o)) => format!("  openscad {o:8.3} s  ratio {:7.3}", secs / o),
            Some(Err(why)) => format!("  openscad {why}"),
            None => "  openscad: not installed".into(),
        }
    );
}

fn main() {
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| !a.starts_with('-'))
        .collect();
    if let Some(case) = args.first() {
        run_case(case);
        return;
    }
    let mut cases = vec![
        "sphere-10k",
        "sphere-100k",
        "cubes-batched",
        "cubes-one-by-one",
        "menger-3",
    ];
    if std::env::var_os("STEINITZ_BENCH_LARGE").is_some() {
        cases.extend(["sphere-1m", "menger-4"]);
    }
    let exe = std::env::current_exe().expect("this program");
    for c in cases {
        let status = Command::new(&exe).arg(c).status().expect("a case");
        if !status.success() {
            println!("{c:18} failed ({status})");
        }
    }
}
