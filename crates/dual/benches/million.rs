//! The million-triangle benchmark: a closed triangulated sphere of about a
//! million triangles, written as OFF, then imported and validated, turned into its
//! ASDR and rebuilt from it — each phase timed, peak memory measured — and
//! the same file loaded by Python's `trimesh` (load + `is_watertight` +
//! `euler_number`) for comparison.
//!
//! Run: `cargo bench -p steinitz-dual --bench million` (optional argument:
//! the subdivision frequency `n`, default 354, giving `8 n²` triangles).
//! Targets on the 2-core reference machine: import + validate ≤ 2 s,
//! ASDR + rebuild ≤ 1 s, peak memory ≤ 1.5 GB.
//!
//! The sphere is an octahedron whose faces are cut into `n²` triangles, the
//! grid points pushed out to the unit sphere and rounded to 6 decimals (so
//! the file holds exactly what is imported). The measured phases run in a
//! child process (this executable started again), so that its peak memory
//! (`VmHWM`) counts only the import, the ASDR and the rebuild, not the
//! generation of the sphere.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Instant;

use steinitz_dual::asdr::identical;
use steinitz_dual::Asdr;
use steinitz_io::{read_mesh, write_mesh, Format, MeshOut};
use steinitz_solid::{build_solid, BuildOptions, Soup};

/// Environment variable that makes this executable run the measured phases on a file.
const CHILD: &str = "STEINITZ_MILLION_CHILD";

/// Default frequency: `8 · 354²` = 1,002,528 triangles.
const DEFAULT_N: usize = 354;

/// The pure-Python-side measurement: load + `is_watertight` + `euler_number`.
const TRIMESH_SCRIPT: &str = r#"
import sys, time, resource
t0 = time.perf_counter()
import trimesh
t1 = time.perf_counter()
m = trimesh.load(sys.argv[1], force="mesh")
t2 = time.perf_counter()
w = m.is_watertight
e = m.euler_number
t3 = time.perf_counter()
print(f"load={t2 - t1}")
print(f"check={t3 - t2}")
print(f"watertight={w}")
print(f"euler={e}")
print(f"faces={len(m.faces)}")
print(f"vertices={len(m.vertices)}")
print(f"peak_kb={resource.getrusage(resource.RUSAGE_SELF).ru_maxrss}")
"#;

fn main() {
    if let Ok(path) = std::env::var(CHILD) {
        run_phases(Path::new(&path));
        return;
    }
    let n = std::env::args()
        .skip(1)
        .find_map(|a| a.parse::<usize>().ok())
        .unwrap_or(DEFAULT_N);
    let path = off_path(n);
    let t = Instant::now();
    let (positions, faces) = steinitz_solid::primitives::octahedral_sphere(n);
    let faces: Vec<Vec<u32>> = faces
        .iter()
        .map(|f| f.iter().map(|&v| v as u32).collect())
        .collect();
    let gen_time = t.elapsed().as_secs_f64();
    let t = Instant::now();
    write_mesh(
        &path,
        &MeshOut {
            positions: &positions,
            faces: &faces,
            comment: Some("octahedral sphere, 6-decimal coordinates (steinitz million benchmark)"),
        },
        Format::Off,
    )
    .expect("write the sphere");
    let write_time = t.elapsed().as_secs_f64();
    let bytes = std::fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
    println!(
        "sphere: n = {n}, {} vertices, {} triangles; generated in {gen_time:.2} s, \
         written in {write_time:.2} s to {} ({:.1} MB)",
        positions.len(),
        faces.len(),
        path.display(),
        bytes as f64 / 1e6
    );
    drop((positions, faces));

    let ours = child_run(&path);
    let theirs = trimesh_run(&path);
    print_table(&ours, theirs.as_ref());
}

/// Where the generated OFF file goes: beside the target directory's build outputs.
fn off_path(n: usize) -> PathBuf {
    let dir = std::env::current_exe()
        .ok()
        .and_then(|p| p.parent().and_then(Path::parent).map(Path::to_path_buf))
        .unwrap_or_else(std::env::temp_dir);
    dir.join(format!("million-sphere-n{n}.off"))
}

/// A wall clock and this thread's CPU clock (`/proc/thread-self/schedstat`):
/// on a machine shared with other work the CPU time is what the phase
/// itself cost.
#[derive(Clone, Copy)]
struct Clock {
    wall: Instant,
    cpu: f64,
}

impl Clock {
    fn start() -> Clock {
        Clock {
            wall: Instant::now(),
            cpu: cpu_seconds(),
        }
    }

    /// Seconds since the start: `(wall, cpu)`.
    fn elapsed(&self) -> (f64, f64) {
        (self.wall.elapsed().as_secs_f64(), cpu_seconds() - self.cpu)
    }
}

/// CPU time of the calling thread so far, in seconds (0 when unavailable).
fn cpu_seconds() -> f64 {
    std::fs::read_to_string("/proc/thread-self/schedstat")
        .ok()
        .and_then(|s| {
            s.split_whitespace()
                .next()
                .and_then(|v| v.parse::<f64>().ok())
        })
        .map_or(0.0, |ns| ns / 1e9)
}

/// Resident-set peak of this process in bytes (`VmHWM`).
fn peak_rss() -> u64 {
    status_kb("VmHWM:") * 1024
}

fn status_kb(key: &str) -> u64 {
    std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with(key))
                .and_then(|l| l.split_whitespace().nth(1))
                .and_then(|v| v.parse().ok())
        })
        .unwrap_or(0)
}

/// Resets `VmHWM` to the current resident size (Linux `clear_refs` 5);
/// false when the kernel does not allow it.
fn reset_peak() -> bool {
    std::fs::write("/proc/self/clear_refs", "5").is_ok()
}

/// The measured phases, in the child process; prints `key=value` lines.
fn run_phases(path: &Path) {
    let t = Clock::start();
    let raw = read_mesh(path).expect("read the sphere");
    let read = t.elapsed();

    let t = Clock::start();
    let (soup, snap) = Soup::from_mesh(&raw, None).expect("exact coordinates");
    drop(raw);
    let exact = t.elapsed();

    let t = Clock::start();
    let (solid, report) = build_solid(&soup, &BuildOptions::default()).expect("a valid solid");
    drop(soup);
    let build = t.elapsed();
    let peak_import = peak_rss();

    let resettable = reset_peak();
    let t = Clock::start();
    let asdr = Asdr::of_solid(&solid, None).expect("the ASDR");
    let of_solid = t.elapsed();
    let t = Clock::start();
    let rebuilt = asdr.rebuild().expect("the rebuild");
    let rebuild = t.elapsed();
    let peak_dual = peak_rss();

    let t = Instant::now();
    let same = identical(&solid, &rebuilt);
    let geometry = solid.check_geometry().is_ok() && rebuilt.check_geometry().is_ok();
    let check = t.elapsed().as_secs_f64();

    for (k, (wall, cpu)) in [
        ("read", read),
        ("exact", exact),
        ("build", build),
        ("of_solid", of_solid),
        ("rebuild", rebuild),
    ] {
        println!("{k}={wall}");
        println!("{k}_cpu={cpu}");
    }
    let shells = solid.shells();
    let genus: Vec<String> = shells.iter().map(|s| s.genus.to_string()).collect();
    for (k, v) in [
        ("check", check.to_string()),
        ("peak_import", peak_import.to_string()),
        ("peak_dual", peak_dual.to_string()),
        ("peak_resettable", resettable.to_string()),
        ("vertices", solid.vertices().len().to_string()),
        ("edges", solid.edges().len().to_string()),
        ("faces", solid.faces().len().to_string()),
        ("input_faces", report.input_faces.to_string()),
        ("merged_faces", report.merged_faces.to_string()),
        ("welded_points", report.welded_points.to_string()),
        ("flipped_faces", report.flipped_faces.to_string()),
        ("snapped", snap.snapped.to_string()),
        ("exact_coords", snap.exact.to_string()),
        ("shells", shells.len().to_string()),
        ("genus", genus.join(",")),
        ("euler", solid.euler_characteristic().to_string()),
        ("euler_holds", solid.euler_holds().to_string()),
        ("identical", same.to_string()),
        ("geometry_ok", geometry.to_string()),
        ("arcs", asdr.arcs.len().to_string()),
    ] {
        println!("{k}={v}");
    }
}

/// Runs the measured phases in a child process and collects its `key=value` lines.
fn child_run(path: &Path) -> HashMap<String, String> {
    let exe = std::env::current_exe().expect("own executable");
    let out = Command::new(exe)
        .env(CHILD, path)
        .output()
        .expect("start the measuring child");
    if !out.status.success() {
        eprintln!("{}", String::from_utf8_lossy(&out.stderr));
        panic!("the measuring child failed: {}", out.status);
    }
    key_values(&String::from_utf8_lossy(&out.stdout))
}

/// Times trimesh on the file; `None` (with a note) when Python or trimesh is missing.
fn trimesh_run(path: &Path) -> Option<HashMap<String, String>> {
    let out = Command::new("python3")
        .arg("-c")
        .arg(TRIMESH_SCRIPT)
        .arg(path)
        .output();
    match out {
        Ok(o) if o.status.success() => Some(key_values(&String::from_utf8_lossy(&o.stdout))),
        Ok(o) => {
            eprintln!(
                "trimesh not measured ({}): {}\n  install it with: python3 -m pip install trimesh numpy",
                o.status,
                String::from_utf8_lossy(&o.stderr).lines().last().unwrap_or("")
            );
            None
        }
        Err(e) => {
            eprintln!("trimesh not measured: cannot start python3: {e}");
            None
        }
    }
}

fn key_values(text: &str) -> HashMap<String, String> {
    text.lines()
        .filter_map(|l| l.split_once('='))
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

/// The figure `k` of a `key=value` listing (NaN when missing).
fn figure(m: &HashMap<String, String>, k: &str) -> f64 {
    m.get(k).and_then(|v| v.parse().ok()).unwrap_or(f64::NAN)
}

/// Bytes as MiB.
fn mb(b: f64) -> f64 {
    b / (1024.0 * 1024.0)
}

/// The verdict column of a row.
fn verdict(ok: bool) -> &'static str {
    if ok {
        "ok"
    } else {
        "OVER"
    }
}

/// Our figures (`ours`) and trimesh's (`theirs`, when measured) as the
/// benchmark's report.
fn print_table(ours: &HashMap<String, String>, theirs: Option<&HashMap<String, String>>) {
    let s = |k: &str| ours.get(k).cloned().unwrap_or_default();
    println!();
    println!(
        "solid: V = {}, E = {}, F = {} (from {} triangles, {} merged into coplanar neighbours), \
         shells = {}, genus = [{}], V − E + F = {} (Euler formula holds: {})",
        s("vertices"),
        s("edges"),
        s("faces"),
        s("input_faces"),
        s("merged_faces"),
        s("shells"),
        s("genus"),
        s("euler"),
        s("euler_holds"),
    );
    println!(
        "coordinates: {} exact, {} snapped; welded points {}, flipped faces {}; \
         ASDR arcs {}; rebuilt solid identical: {}, geometry exact: {} (checked in {:.2} s, untimed)",
        s("exact_coords"),
        s("snapped"),
        s("welded_points"),
        s("flipped_faces"),
        s("arcs"),
        s("identical"),
        s("geometry_ok"),
        figure(ours, "check"),
    );
    println!();
    print_phases(ours);
    println!();
    print_comparison(ours, theirs);
}

/// Loading and validating the same file with trimesh, beside our figures.
fn print_comparison(ours: &HashMap<String, String>, theirs: Option<&HashMap<String, String>>) {
    let f = figure;
    let import = f(ours, "read") + f(ours, "exact") + f(ours, "build");
    let peak = f(ours, "peak_import").max(f(ours, "peak_dual"));
    match theirs {
        Some(t) => {
            let (load, check) = (f(t, "load"), f(t, "check"));
            let total = load + check;
            println!(
                "| same file                       | steinitz  | trimesh   | trimesh / steinitz |"
            );
            println!(
                "|---------------------------------|-----------|-----------|--------------------|"
            );
            println!(
                "| load + validate                 | {import:>7.3} s | {total:>7.3} s | {:>17.2}× |",
                total / import
            );
            println!(
                "| peak memory                     | {:>5.0} MB  | {:>5.0} MB  |                    |",
                mb(peak),
                f(t, "peak_kb") / 1024.0
            );
            println!(
                "trimesh: load {load:.3} s, is_watertight + euler_number {check:.3} s; \
                 watertight = {}, euler = {}, {} vertices, {} faces \
                 (steinitz decides exactly and also builds planes, orientation, shells)",
                t.get("watertight").map_or("?", String::as_str),
                t.get("euler").map_or("?", String::as_str),
                t.get("vertices").map_or("?", String::as_str),
                t.get("faces").map_or("?", String::as_str),
            );
        }
        None => println!("trimesh: not measured"),
    }
}

/// The timing table: wall and CPU time of every phase, peak memory, verdicts.
fn print_phases(ours: &HashMap<String, String>) {
    let f = figure;
    let s = |k: &str| ours.get(k).cloned().unwrap_or_default();
    let (read, exact, build) = (f(ours, "read"), f(ours, "exact"), f(ours, "build"));
    let import = read + exact + build;
    let (of_solid, rebuild) = (f(ours, "of_solid"), f(ours, "rebuild"));
    let dual = of_solid + rebuild;
    let peak = f(ours, "peak_import").max(f(ours, "peak_dual"));
    let c = |k: &str| f(ours, &format!("{k}_cpu"));
    let import_cpu = c("read") + c("exact") + c("build");
    let dual_cpu = c("of_solid") + c("rebuild");
    println!("| phase                           | wall      | CPU       | target    |        |");
    println!("|---------------------------------|-----------|-----------|-----------|--------|");
    let row = |name: &str, wall: f64, cpu: f64, target: &str, verdict: &str| {
        println!("| {name:<31} | {wall:>7.3} s | {cpu:>7.3} s | {target:<9} | {verdict:<6} |");
    };
    row("  read OFF", read, c("read"), "", "");
    row("  exact coordinates (soup)", exact, c("exact"), "", "");
    row("  build + validate solid", build, c("build"), "", "");
    row(
        "import + validate",
        import,
        import_cpu,
        "≤ 2 s",
        verdict(import <= 2.0),
    );
    row("  ASDR of solid", of_solid, c("of_solid"), "", "");
    row("  rebuild from ASDR", rebuild, c("rebuild"), "", "");
    row(
        "ASDR + rebuild",
        dual,
        dual_cpu,
        "≤ 1 s",
        verdict(dual <= 1.0),
    );
    println!(
        "| peak memory (VmHWM)             | {:>7.0} MB |           | ≤ 1536 MB | {:<6} |",
        mb(peak),
        verdict(peak <= 1.5 * 1024.0 * 1024.0 * 1024.0)
    );
    println!(
        "|   peak during import            | {:>7.0} MB |           |           |        |",
        mb(f(ours, "peak_import"))
    );
    if s("peak_resettable") == "true" {
        println!(
            "|   peak during ASDR + rebuild    | {:>7.0} MB |           |           |        |",
            mb(f(ours, "peak_dual"))
        );
    }
    println!(
        "(wall = elapsed time; CPU = time the measuring thread ran: on a machine shared with \
         other jobs it is the better estimate of the unloaded time; verdicts use wall time)"
    );
}
