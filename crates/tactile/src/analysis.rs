//! Reading a tactile image: pressure, segmentation, force and centre of pressure, sub-taxel outline and polygon.
//!
//! The steps ([`analyze`]):
//! 1. **Pressure**: counts to kPa; with a calibration, `(reading − offset) / gain`, dead taxels (or gain 0) filled
//!    with the mean of their live 4-neighbours.
//! 2. **Background, noise and threshold**: the background's median and spread are estimated from the lower part
//!    of the readings by an iteration that starts from the lowest quarter and keeps the readings below
//!    `median + 5σ` (σ from the 50 % and 84.1 % quantiles); the median (the zero-load reading) is subtracted
//!    from every taxel, and the threshold is `k·σ` (k = [`AnalysisOptions::noise_sigmas`]) but at least two
//!    counts. This assumes that at least a quarter of the pad is unloaded.
//! 3. **Segmentation**: 8-connected components of the taxels above the threshold, sorted by force; a component is
//!    an object when it carries at least 2 % of the largest one's force.
//! 4. **Force and centre of pressure** of each component from its taxels and the ring of taxels around them
//!    (which holds the load the threshold cut off), with the taxel centres as positions; fused with the force
//!    plate when there is one, each weighted by the inverse of its variance (see [`Fused`]).
//! 5. **Sub-taxel boundary**: the affine pressure law is fitted by least squares on the component's interior
//!    taxels; an edge taxel's coverage is its reading over the fitted pressure at its centre (area-weighted
//!    sampling makes the reading the covered fraction times the pressure). The area is Σ coverage × taxel area.
//! 6. **Outline**: the boundary is traced through the coverage field between taxel centres (marching squares),
//!    placing each crossing where the two taxels' coverages put a straight edge (`f₁ + f₂ − ½` taxels from the
//!    covered centre); the traced loops are simplified (Douglas–Peucker) into a polygon with few vertices, each
//!    side refitted as the least-squares line through the traced points it stands for.

use crate::geometry::{inside_loop, signed_area};
use crate::image::{Calibration, ForcePlate, PressureMap, TactileImage};
use crate::sensor::{ForcePlateNoise, Sensor, SensorError};

/// Choices of the analysis.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AnalysisOptions {
    /// A fixed segmentation threshold, kPa, instead of the estimated one.
    pub threshold_kpa: Option<f64>,
    /// The threshold in standard deviations of the background noise above its median.
    pub noise_sigmas: f64,
    /// The force plate's noise (for the fusion), when the image has a force plate reading.
    pub force_plate: ForcePlateNoise,
    /// The polygon fit's tolerance, taxels: traced points within it of the polygon are explained by it.
    pub polygon_tolerance_taxels: f64,
}

impl Default for AnalysisOptions {
    /// Estimated threshold at 5 σ, the realistic force plate, polygon tolerance 0.4 taxel.
    fn default() -> AnalysisOptions {
        AnalysisOptions {
            threshold_kpa: None,
            noise_sigmas: 5.0,
            force_plate: ForcePlateNoise {
                fz_relative: 0.01,
                fz_n: 0.02,
                cop_mm: 0.5,
            },
            polygon_tolerance_taxels: 0.4,
        }
    }
}

/// One connected region of loaded taxels.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Component {
    /// Its taxels above the threshold (row-major indices).
    pub taxels: Vec<usize>,
    /// Its force, N, from its taxels and the ring around them.
    pub force_n: f64,
    /// Its centre of pressure, mm.
    pub cop_mm: [f64; 2],
    /// The fitted affine pressure `[α, β, γ]` (kPa, kPa/mm), `p = α + β·x + γ·y`.
    pub law: [f64; 3],
    /// The covered fraction of each taxel it touches, (index, fraction in (0, 1]).
    pub coverage: Vec<(usize, f64)>,
    /// Its contact area, mm²: Σ coverage × taxel area.
    pub area_mm2: f64,
    /// The traced boundary: loops through the coverage field (outer counter-clockwise, holes clockwise).
    pub boundary: Vec<Vec<[f64; 2]>>,
    /// The fitted polygons, as in [`crate::Contact::polygons`]: each an outer loop (counter-clockwise) then its
    /// holes (clockwise).
    pub polygons: Vec<Vec<Vec<[f64; 2]>>>,
}

/// A force and centre of pressure with their standard deviations.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Fused {
    /// Force, N.
    pub force_n: f64,
    /// Standard deviation of the force, N.
    pub force_sd_n: f64,
    /// Centre of pressure, mm.
    pub cop_mm: [f64; 2],
    /// Standard deviation of each coordinate of the centre of pressure, mm.
    pub cop_sd_mm: f64,
}

/// What an image shows.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Analysis {
    /// The (calibrated) pressure.
    pub pressure: PressureMap,
    /// The estimated background noise, kPa (one standard deviation).
    pub noise_kpa: f64,
    /// The segmentation threshold, kPa.
    pub threshold_kpa: f64,
    /// Every component, largest force first.
    pub components: Vec<Component>,
    /// How many components are objects (at least 2 % of the largest's force).
    pub objects: usize,
    /// Nothing above the threshold.
    pub empty: bool,
    /// More than one object component (several objects, or one touching in separate places).
    pub several_objects: bool,
    /// Taxels at the largest count (their pressure is a lower bound).
    pub saturated: Vec<usize>,
    /// Force and centre of pressure of the objects from the image alone.
    pub image: Option<Fused>,
    /// The force plate's reading, when the image has one.
    pub force_plate: Option<ForcePlate>,
    /// The best estimate: the image and the force plate fused (the image alone without a plate; the plate alone
    /// for the force when taxels saturate).
    pub fused: Option<Fused>,
}

/// Why an image cannot be analysed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// The image's sensor is not usable.
    #[error("bad sensor: {0}")]
    Sensor(#[from] SensorError),
    /// The calibration's maps are not the image's size.
    #[error("the calibration's {map} has {len} values, the pad has {taxels} taxels")]
    CalibrationSize {
        /// Which map.
        map: &'static str,
        /// Its length.
        len: usize,
        /// The pad's taxels.
        taxels: usize,
    },
    /// The image has not one count per taxel.
    #[error("the image has {len} counts for {taxels} taxels")]
    ImageSize {
        /// Counts.
        len: usize,
        /// Taxels.
        taxels: usize,
    },
}

/// Analyses `image`, with its pad's `calibration` when known (see the module docs for the steps).
pub fn analyze(
    image: &TactileImage,
    calibration: Option<&Calibration>,
    options: &AnalysisOptions,
) -> Result<Analysis, AnalysisError> {
    let s = image.sensor;
    s.validate()?;
    let n = s.len();
    if image.counts.len() != n {
        return Err(AnalysisError::ImageSize {
            len: image.counts.len(),
            taxels: n,
        });
    }
    if let Some(c) = calibration {
        for (map, len) in [
            ("gain", c.gain.len()),
            ("offset_kpa", c.offset_kpa.len()),
            ("dead", c.dead.len()),
        ] {
            if len != 0 && len != n {
                return Err(AnalysisError::CalibrationSize {
                    map,
                    len,
                    taxels: n,
                });
            }
        }
    }
    let mut pressure = calibrated(image, calibration);
    let (median, sigma) = background(&pressure.kpa, s.kpa_per_count());
    // what the pad reads without load is not pressure
    pressure.kpa.iter_mut().for_each(|p| *p -= median);
    let threshold_kpa = options
        .threshold_kpa
        .unwrap_or((options.noise_sigmas * sigma).max(2.0 * s.kpa_per_count()));
    let dead = |i: usize| calibration.is_some_and(|c| c.is_dead(i) || c.gain_at(i) == 0.0);
    let saturated: Vec<usize> = (0..n)
        .filter(|&i| image.counts[i] == s.max_count() && !dead(i))
        .collect();
    let mut components: Vec<Component> = segments(&pressure, threshold_kpa)
        .into_iter()
        .map(|taxels| component(&pressure, taxels, threshold_kpa, sigma, options))
        .collect();
    components.sort_by(|a, b| b.force_n.total_cmp(&a.force_n));
    let top = components.first().map_or(0.0, |c| c.force_n);
    let objects = components
        .iter()
        .filter(|c| c.force_n >= 0.02 * top && c.force_n > 0.0)
        .count();
    let image_estimate = image_estimate(
        &pressure,
        &components[..objects],
        sigma,
        calibration.is_some(),
    );
    let saturating = !saturated.is_empty();
    let fused = fuse(
        image_estimate,
        image.force_plate,
        &options.force_plate,
        saturating,
    );
    Ok(Analysis {
        pressure,
        noise_kpa: sigma,
        threshold_kpa,
        empty: components.is_empty(),
        several_objects: objects > 1,
        objects,
        components,
        saturated,
        image: image_estimate,
        force_plate: image.force_plate,
        fused,
    })
}

/// The pressure the counts mean, corrected by the calibration.
fn calibrated(image: &TactileImage, calibration: Option<&Calibration>) -> PressureMap {
    let mut map = image.pressure();
    let Some(cal) = calibration else {
        return map;
    };
    let s = image.sensor;
    let mut dead = vec![false; s.len()];
    for (i, p) in map.kpa.iter_mut().enumerate() {
        let g = cal.gain_at(i);
        dead[i] = cal.is_dead(i) || g <= 0.0;
        if !dead[i] {
            *p = (*p - cal.offset_at(i)) / g;
        }
    }
    let before = map.kpa.clone();
    for i in (0..s.len()).filter(|&i| dead[i]) {
        let (r, c) = (i / s.cols, i % s.cols);
        let mut sum = 0.0;
        let mut k = 0;
        for (dr, dc) in [(-1isize, 0isize), (1, 0), (0, -1), (0, 1)] {
            let (rr, cc) = (r as isize + dr, c as isize + dc);
            if rr >= 0 && cc >= 0 && (rr as usize) < s.rows && (cc as usize) < s.cols {
                let j = rr as usize * s.cols + cc as usize;
                if !dead[j] {
                    sum += before[j];
                    k += 1;
                }
            }
        }
        map.kpa[i] = if k > 0 { sum / f64::from(k) } else { 0.0 };
    }
    map
}

/// The background's median and standard deviation (see the module docs), σ at least half a count.
fn background(values: &[f64], per_count: f64) -> (f64, f64) {
    let mut sorted: Vec<f64> = values.to_vec();
    sorted.sort_by(f64::total_cmp);
    let quantile = |v: &[f64], q: f64| v[((v.len() - 1) as f64 * q).round() as usize];
    let mut len = (sorted.len() / 4).max(1);
    let (mut median, mut sigma) = (0.0, 0.5 * per_count);
    for _ in 0..30 {
        let bg = &sorted[..len];
        median = quantile(bg, 0.5);
        sigma = (quantile(bg, 0.8413) - median).max(0.5 * per_count);
        let cut = median + 5.0 * sigma;
        let next = sorted.partition_point(|&v| v <= cut).max(1);
        if next == len {
            break;
        }
        len = next;
    }
    (median, sigma)
}

/// The 8-connected components of the taxels above `threshold`, each in row-major order.
fn segments(map: &PressureMap, threshold: f64) -> Vec<Vec<usize>> {
    let s = map.sensor;
    let mut label = vec![usize::MAX; s.len()];
    let mut out = Vec::new();
    for start in 0..s.len() {
        if label[start] != usize::MAX || map.kpa[start] <= threshold {
            continue;
        }
        let id = out.len();
        let mut members = vec![start];
        label[start] = id;
        let mut k = 0;
        while k < members.len() {
            let i = members[k];
            k += 1;
            for j in neighbours8(&s, i) {
                if label[j] == usize::MAX && map.kpa[j] > threshold {
                    label[j] = id;
                    members.push(j);
                }
            }
        }
        members.sort_unstable();
        out.push(members);
    }
    out
}

/// The up to eight neighbours of taxel `i`.
fn neighbours8(s: &Sensor, i: usize) -> impl Iterator<Item = usize> + '_ {
    let (r, c) = ((i / s.cols) as isize, (i % s.cols) as isize);
    (-1isize..=1)
        .flat_map(move |dr| (-1isize..=1).map(move |dc| (r + dr, c + dc)))
        .filter(move |&(rr, cc)| {
            (rr, cc) != (r, c)
                && rr >= 0
                && cc >= 0
                && (rr as usize) < s.rows
                && (cc as usize) < s.cols
        })
        .map(move |(rr, cc)| rr as usize * s.cols + cc as usize)
}

/// The taxels of `set` and every neighbour of one, sorted.
fn dilate(s: &Sensor, set: &[usize]) -> Vec<usize> {
    let mut inn = vec![false; s.len()];
    for &i in set {
        inn[i] = true;
        for j in neighbours8(s, i) {
            inn[j] = true;
        }
    }
    (0..s.len()).filter(|&i| inn[i]).collect()
}

/// The taxels of `set` whose eight neighbours are all in it.
fn erode(s: &Sensor, set: &[usize]) -> Vec<usize> {
    let mut inn = vec![false; s.len()];
    for &i in set {
        inn[i] = true;
    }
    set.iter()
        .copied()
        .filter(|&i| {
            let (r, c) = (i / s.cols, i % s.cols);
            r > 0 && c > 0 && r + 1 < s.rows && c + 1 < s.cols && neighbours8(s, i).all(|j| inn[j])
        })
        .collect()
}

fn component(
    map: &PressureMap,
    taxels: Vec<usize>,
    threshold: f64,
    sigma: f64,
    options: &AnalysisOptions,
) -> Component {
    let s = map.sensor;
    let area = s.taxel_area_mm2();
    let ring = dilate(&s, &taxels);
    let (mut f, mut fx, mut fy) = (0.0, 0.0, 0.0);
    for &i in &ring {
        let p = map.kpa[i].max(0.0);
        let [x, y] = s.taxel_centre(i / s.cols, i % s.cols);
        f += p;
        fx += p * x;
        fy += p * y;
    }
    let cop = if f > 0.0 {
        [fx / f, fy / f]
    } else {
        [0.0, 0.0]
    };
    let law = fit_law(map, &taxels);
    let mut in_set = vec![false; s.len()];
    for &i in &taxels {
        in_set[i] = true;
    }
    let coverage: Vec<(usize, f64)> = ring
        .iter()
        .filter_map(|&i| {
            let [x, y] = s.taxel_centre(i / s.cols, i % s.cols);
            let fit = law[0] + law[1] * x + law[2] * y;
            let p = map.kpa[i];
            let frac = if fit > threshold {
                (p / fit).clamp(0.0, 1.0)
            } else if in_set[i] {
                1.0
            } else {
                0.0
            };
            // outside the thresholded set, keep only readings clear of the noise
            let keep = in_set[i] || p > 2.0 * sigma;
            (keep && frac > 0.0).then_some((i, frac))
        })
        .collect();
    let area_mm2 = coverage.iter().map(|&(_, c)| c).sum::<f64>() * area;
    let boundary = trace(&s, &coverage);
    let polygons = fit_polygons(
        &boundary,
        options.polygon_tolerance_taxels * s.pitch_mm,
        s.pitch_mm,
    );
    Component {
        taxels,
        force_n: f * area * 1e-3,
        cop_mm: cop,
        law,
        coverage,
        area_mm2,
        boundary,
        polygons,
    }
}

/// The affine pressure fitted by least squares on the interior taxels (those two taxels, else one, deep inside
/// the set); a constant (the mean of the upper half of the readings) when too few interior taxels span a plane.
fn fit_law(map: &PressureMap, taxels: &[usize]) -> [f64; 3] {
    let s = map.sensor;
    let once = erode(&s, taxels);
    let twice = erode(&s, &once);
    for inner in [&twice, &once] {
        if inner.len() < 6 {
            continue;
        }
        // normal equations in coordinates centred on the mean, for conditioning
        let k = inner.len() as f64;
        let pts: Vec<([f64; 2], f64)> = inner
            .iter()
            .map(|&i| (s.taxel_centre(i / s.cols, i % s.cols), map.kpa[i]))
            .collect();
        let mx = pts.iter().map(|(p, _)| p[0]).sum::<f64>() / k;
        let my = pts.iter().map(|(p, _)| p[1]).sum::<f64>() / k;
        let (mut sxx, mut sxy, mut syy, mut sxp, mut syp, mut sp) = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0);
        for ([x, y], p) in &pts {
            let (u, v) = (x - mx, y - my);
            sxx += u * u;
            sxy += u * v;
            syy += v * v;
            sxp += u * p;
            syp += v * p;
            sp += p;
        }
        let det = sxx * syy - sxy * sxy;
        if det <= 1e-9 * (sxx * syy).max(f64::MIN_POSITIVE) {
            continue;
        }
        let b = (sxp * syy - syp * sxy) / det;
        let c = (syp * sxx - sxp * sxy) / det;
        let a = sp / k;
        return [a - b * mx - c * my, b, c];
    }
    let mut vals: Vec<f64> = taxels.iter().map(|&i| map.kpa[i]).collect();
    vals.sort_by(f64::total_cmp);
    let upper = &vals[vals.len() / 2..];
    [upper.iter().sum::<f64>() / upper.len() as f64, 0.0, 0.0]
}

/// The boundary loops of the coverage field at level ½ (see the module docs), in mm, outer loops
/// counter-clockwise and holes clockwise.
fn trace(s: &Sensor, coverage: &[(usize, f64)]) -> Vec<Vec<[f64; 2]>> {
    if coverage.is_empty() {
        return Vec::new();
    }
    let (mut r0, mut r1, mut c0, mut c1) = (usize::MAX, 0, usize::MAX, 0);
    for &(i, _) in coverage {
        let (r, c) = (i / s.cols, i % s.cols);
        r0 = r0.min(r);
        r1 = r1.max(r);
        c0 = c0.min(c);
        c1 = c1.max(c);
    }
    // a local grid with a ring of zeros, so every contour closes
    let (h, w) = (r1 - r0 + 3, c1 - c0 + 3);
    let mut g = vec![0.0; h * w];
    for &(i, f) in coverage {
        g[(i / s.cols - r0 + 1) * w + (i % s.cols - c0 + 1)] = f;
    }
    let p = s.pitch_mm;
    let pos = |gr: usize, gc: usize| {
        [
            (gc as f64 + c0 as f64 - 1.0 + 0.5) * p,
            (gr as f64 + r0 as f64 - 1.0 + 0.5) * p,
        ]
    };
    let inside = |gr: usize, gc: usize| g[gr * w + gc] >= 0.5;
    // crossing on the grid edge from corner a to corner b (one inside)
    let cross = |a: (usize, usize), b: (usize, usize)| {
        let (fa, fb) = (g[a.0 * w + a.1], g[b.0 * w + b.1]);
        let (inn, out, fi, fo) = if fa >= 0.5 {
            (a, b, fa, fb)
        } else {
            (b, a, fb, fa)
        };
        let t = (fi + fo - 0.5).clamp(0.0, 1.0);
        let (pi, po) = (pos(inn.0, inn.1), pos(out.0, out.1));
        [pi[0] + t * (po[0] - pi[0]), pi[1] + t * (po[1] - pi[1])]
    };
    // edge ids: horizontal (r, c)–(r, c+1) is 2·(r·w + c), vertical (r, c)–(r+1, c) is 2·(r·w + c) + 1
    let hid = |r: usize, c: usize| 2 * (r * w + c);
    let vid = |r: usize, c: usize| 2 * (r * w + c) + 1;
    let mut segs: Vec<[usize; 2]> = Vec::new();
    let mut point: std::collections::HashMap<usize, [f64; 2]> = std::collections::HashMap::new();
    for r in 0..h - 1 {
        for c in 0..w - 1 {
            let b = [
                inside(r, c),
                inside(r, c + 1),
                inside(r + 1, c + 1),
                inside(r + 1, c),
            ];
            let bottom = (b[0] != b[1]).then(|| (hid(r, c), cross((r, c), (r, c + 1))));
            let right = (b[1] != b[2]).then(|| (vid(r, c + 1), cross((r, c + 1), (r + 1, c + 1))));
            let top = (b[2] != b[3]).then(|| (hid(r + 1, c), cross((r + 1, c), (r + 1, c + 1))));
            let left = (b[3] != b[0]).then(|| (vid(r, c), cross((r, c), (r + 1, c))));
            let edges: Vec<(usize, [f64; 2])> =
                [bottom, right, top, left].into_iter().flatten().collect();
            for &(id, q) in &edges {
                point.insert(id, q);
            }
            match edges.len() {
                2 => segs.push([edges[0].0, edges[1].0]),
                4 => {
                    let centre = (g[r * w + c]
                        + g[r * w + c + 1]
                        + g[(r + 1) * w + c]
                        + g[(r + 1) * w + c + 1])
                        / 4.0;
                    let (bo, ri, to, le) = (edges[0].0, edges[1].0, edges[2].0, edges[3].0);
                    if b[0] == (centre >= 0.5) {
                        segs.push([bo, ri]);
                        segs.push([to, le]);
                    } else {
                        segs.push([le, bo]);
                        segs.push([ri, to]);
                    }
                }
                _ => {}
            }
        }
    }
    orient(chain(&segs, &point))
}

/// Joins segments between crossing points (named by their grid edge) into closed loops.
fn chain(
    segs: &[[usize; 2]],
    point: &std::collections::HashMap<usize, [f64; 2]>,
) -> Vec<Vec<[f64; 2]>> {
    let mut at: std::collections::HashMap<usize, Vec<usize>> = std::collections::HashMap::new();
    for (k, sg) in segs.iter().enumerate() {
        at.entry(sg[0]).or_default().push(k);
        at.entry(sg[1]).or_default().push(k);
    }
    let mut used = vec![false; segs.len()];
    let mut loops = Vec::new();
    for k0 in 0..segs.len() {
        if used[k0] {
            continue;
        }
        used[k0] = true;
        let start = segs[k0][0];
        let mut cur = segs[k0][1];
        let mut lp = vec![point[&start]];
        while cur != start {
            lp.push(point[&cur]);
            let Some(&next) = at[&cur].iter().find(|&&k| !used[k]) else {
                break;
            };
            used[next] = true;
            cur = if segs[next][0] == cur {
                segs[next][1]
            } else {
                segs[next][0]
            };
        }
        if lp.len() >= 3 {
            loops.push(lp);
        }
    }
    loops
}

/// Orients loops by nesting: a loop inside an even number of others is outer (counter-clockwise), else a hole.
fn orient(mut loops: Vec<Vec<[f64; 2]>>) -> Vec<Vec<[f64; 2]>> {
    let depth: Vec<usize> = (0..loops.len())
        .map(|i| {
            (0..loops.len())
                .filter(|&j| j != i && inside_loop(&loops[j], loops[i][0]))
                .count()
        })
        .collect();
    for (lp, d) in loops.iter_mut().zip(&depth) {
        if (signed_area(lp) > 0.0) != (d % 2 == 0) {
            lp.reverse();
        }
    }
    loops
}

/// Simplifies the traced loops into polygons (outer loop then its holes), dropping loops under half a taxel.
fn fit_polygons(boundary: &[Vec<[f64; 2]>], tolerance: f64, pitch: f64) -> Vec<Vec<Vec<[f64; 2]>>> {
    let simplified: Vec<Vec<[f64; 2]>> = boundary
        .iter()
        .filter(|lp| signed_area(lp).abs() >= 0.5 * pitch * pitch)
        .map(|lp| polygon_from_trace(lp, &simplify_closed(lp, tolerance), pitch))
        .filter(|lp| lp.len() >= 3)
        .collect();
    let mut polygons: Vec<Vec<Vec<[f64; 2]>>> = Vec::new();
    let outer: Vec<usize> = (0..simplified.len())
        .filter(|&i| signed_area(&simplified[i]) > 0.0)
        .collect();
    for &o in &outer {
        polygons.push(vec![simplified[o].clone()]);
    }
    for lp in &simplified {
        if signed_area(lp) < 0.0 {
            // the smallest outer loop holding the hole
            let holder = outer
                .iter()
                .enumerate()
                .filter(|(_, &o)| inside_loop(&simplified[o], lp[0]))
                .min_by(|a, b| {
                    signed_area(&simplified[*a.1]).total_cmp(&signed_area(&simplified[*b.1]))
                });
            if let Some((k, _)) = holder {
                polygons[k].push(lp.clone());
            }
        }
    }
    polygons
}

/// The indices of the vertices Douglas–Peucker keeps on a closed loop.
fn simplify_closed(lp: &[[f64; 2]], tolerance: f64) -> Vec<usize> {
    let n = lp.len();
    if n <= 3 {
        return (0..n).collect();
    }
    let far = (1..n)
        .max_by(|&a, &b| dist2(lp[0], lp[a]).total_cmp(&dist2(lp[0], lp[b])))
        .unwrap_or(1);
    let mut keep = vec![false; n];
    keep[0] = true;
    keep[far] = true;
    dp(lp, 0, far, tolerance, &mut keep);
    dp(lp, far, n, tolerance, &mut keep);
    (0..n).filter(|&i| keep[i]).collect()
}

/// Douglas–Peucker on the chain `lp[a..=b]` (index `n` meaning 0 again).
fn dp(lp: &[[f64; 2]], a: usize, b: usize, tolerance: f64, keep: &mut [bool]) {
    if b <= a + 1 {
        return;
    }
    let n = lp.len();
    let (pa, pb) = (lp[a], lp[b % n]);
    let (mut best, mut at) = (0.0, a);
    for (i, &q) in lp.iter().enumerate().take(b).skip(a + 1) {
        let d = segment_distance(q, pa, pb);
        if d > best {
            best = d;
            at = i;
        }
    }
    if best > tolerance {
        keep[at] = true;
        dp(lp, a, at, tolerance, keep);
        dp(lp, at, b, tolerance, keep);
    }
}

fn dist2(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)
}

fn segment_distance(q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
    let len2 = dx * dx + dy * dy;
    let t = if len2 > 0.0 {
        (((q[0] - a[0]) * dx + (q[1] - a[1]) * dy) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    dist2(q, [a[0] + t * dx, a[1] + t * dy]).sqrt()
}

/// A side of a fitted polygon: the traced points it stands for and the least-squares line through them.
struct Side {
    points: Vec<[f64; 2]>,
    line: Option<([f64; 2], [f64; 2])>,
}

impl Side {
    /// A side through `points` (its two ends included); the line is fitted away from the ends, where the
    /// traced boundary rounds the corners, when enough points remain.
    fn new(points: Vec<[f64; 2]>, pitch: f64) -> Side {
        let (a, b) = (points[0], points[points.len() - 1]);
        let inner: Vec<[f64; 2]> = points
            .iter()
            .copied()
            .filter(|&q| dist2(q, a).sqrt() > pitch && dist2(q, b).sqrt() > pitch)
            .collect();
        let line = if inner.len() >= 2 {
            line_fit(&inner)
        } else {
            line_fit(&points)
        };
        Side { points, line }
    }

    fn length(&self) -> f64 {
        dist2(self.points[0], self.points[self.points.len() - 1]).sqrt()
    }
}

/// Where two lines meet, unless they are within 10° of parallel.
fn meet(l0: ([f64; 2], [f64; 2]), l1: ([f64; 2], [f64; 2])) -> Option<[f64; 2]> {
    let cr = l0.1[0] * l1.1[1] - l0.1[1] * l1.1[0];
    if cr.abs() < 0.17 {
        return None;
    }
    let d = [l1.0[0] - l0.0[0], l1.0[1] - l0.0[1]];
    let t = (d[0] * l1.1[1] - d[1] * l1.1[0]) / cr;
    Some([l0.0[0] + t * l0.1[0], l0.0[1] + t * l0.1[1]])
}

/// The polygon of a traced loop from the vertices Douglas–Peucker kept: each side becomes the least-squares line
/// through its traced points; neighbouring sides within 10° of each other are merged; a side shorter than 1.5 taxels between two sides that meet near it is a rounded
/// corner and is dropped; each vertex is where its two sides' lines meet (the traced vertex where they are nearly
/// parallel or meet far from it).
fn polygon_from_trace(lp: &[[f64; 2]], kept: &[usize], pitch: f64) -> Vec<[f64; 2]> {
    let n = lp.len();
    let mut sides: Vec<Side> = (0..kept.len())
        .map(|k| {
            let (a, b) = (kept[k], kept[(k + 1) % kept.len()]);
            let len = (b + n - a) % n;
            Side::new((0..=len).map(|t| lp[(a + t) % n]).collect(), pitch)
        })
        .collect();
    // neighbouring sides within 10° of each other are one side
    let mut k = 0;
    while sides.len() > 3 && k < sides.len() {
        let m = sides.len();
        let next = (k + 1) % m;
        let parallel = match (sides[k].line, sides[next].line) {
            (Some(a), Some(b)) => {
                (a.1[0] * b.1[1] - a.1[1] * b.1[0]).abs() < 0.17
                    && a.1[0] * b.1[0] + a.1[1] * b.1[1] > 0.0
            }
            _ => false,
        };
        if parallel {
            let mut points = sides[k].points.clone();
            points.extend_from_slice(&sides[next].points[1..]);
            sides[k] = Side::new(points, pitch);
            sides.remove(next);
            if next < k {
                k -= 1;
            }
        } else {
            k += 1;
        }
    }
    loop {
        let m = sides.len();
        if m <= 3 {
            break;
        }
        let shortest = (0..m)
            .filter(|&k| sides[k].length() < 1.5 * pitch)
            .filter(|&k| {
                let (prev, next) = (&sides[(k + m - 1) % m], &sides[(k + 1) % m]);
                match (prev.line, next.line) {
                    (Some(l0), Some(l1)) => meet(l0, l1).is_some_and(|q| {
                        let s = &sides[k].points;
                        let mid = [
                            (s[0][0] + s[s.len() - 1][0]) / 2.0,
                            (s[0][1] + s[s.len() - 1][1]) / 2.0,
                        ];
                        dist2(q, mid).sqrt() < 2.0 * pitch
                    }),
                    _ => false,
                }
            })
            .min_by(|&a, &b| sides[a].length().total_cmp(&sides[b].length()));
        let Some(k) = shortest else { break };
        sides.remove(k);
    }
    let m = sides.len();
    (0..m)
        .map(|k| {
            let (prev, cur) = (&sides[(k + m - 1) % m], &sides[k]);
            let traced = cur.points[0];
            match (prev.line, cur.line) {
                (Some(l0), Some(l1)) => meet(l0, l1)
                    .filter(|&q| dist2(q, traced).sqrt() < 2.0 * pitch)
                    .unwrap_or(traced),
                _ => traced,
            }
        })
        .collect()
}

/// The total least-squares line through points: centroid and unit direction.
fn line_fit(pts: &[[f64; 2]]) -> Option<([f64; 2], [f64; 2])> {
    let k = pts.len() as f64;
    let cx = pts.iter().map(|p| p[0]).sum::<f64>() / k;
    let cy = pts.iter().map(|p| p[1]).sum::<f64>() / k;
    let (mut sxx, mut sxy, mut syy) = (0.0, 0.0, 0.0);
    for p in pts {
        let (u, v) = (p[0] - cx, p[1] - cy);
        sxx += u * u;
        sxy += u * v;
        syy += v * v;
    }
    if sxx + syy == 0.0 {
        return None;
    }
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    Some(([cx, cy], [angle.cos(), angle.sin()]))
}

/// Force and centre of pressure of the objects from the image, with standard deviations: the force's from the
/// noise of the taxels summed plus 5 % for the gain (1 % calibrated); the centre's a tenth of a taxel plus the
/// noise's lever.
fn image_estimate(
    map: &PressureMap,
    objects: &[Component],
    sigma: f64,
    calibrated: bool,
) -> Option<Fused> {
    let s = map.sensor;
    let area = s.taxel_area_mm2() * 1e-3;
    let force: f64 = objects.iter().map(|c| c.force_n).sum();
    if objects.is_empty() || force <= 0.0 {
        return None;
    }
    let cop = [
        objects.iter().map(|c| c.force_n * c.cop_mm[0]).sum::<f64>() / force,
        objects.iter().map(|c| c.force_n * c.cop_mm[1]).sum::<f64>() / force,
    ];
    let taxels: Vec<usize> = objects.iter().flat_map(|c| dilate(&s, &c.taxels)).collect();
    let k = taxels.len() as f64;
    let lever2 = taxels
        .iter()
        .map(|&i| dist2(s.taxel_centre(i / s.cols, i % s.cols), cop))
        .sum::<f64>()
        / k.max(1.0);
    let noise_n = sigma * area * k.sqrt();
    let gain = if calibrated { 0.01 } else { 0.05 };
    Some(Fused {
        force_n: force,
        force_sd_n: (noise_n * noise_n + (gain * force).powi(2)).sqrt(),
        cop_mm: cop,
        cop_sd_mm: 0.1 * s.pitch_mm + noise_n * lever2.sqrt() / force,
    })
}

/// The inverse-variance mean of the image's and the plate's estimates.
fn fuse(
    image: Option<Fused>,
    plate: Option<ForcePlate>,
    noise: &ForcePlateNoise,
    saturated: bool,
) -> Option<Fused> {
    let Some(fp) = plate else { return image };
    let plate_force_sd = (noise.fz_relative * fp.fz_n).hypot(noise.fz_n).max(1e-12);
    let plate_cop_sd = noise.cop_mm.max(1e-12);
    let Some(img) = image else {
        return Some(Fused {
            force_n: fp.fz_n,
            force_sd_n: plate_force_sd,
            cop_mm: fp.cop_mm,
            cop_sd_mm: plate_cop_sd,
        });
    };
    let mean = |a: f64, sa: f64, b: f64, sb: f64| {
        let (wa, wb) = (1.0 / (sa * sa), 1.0 / (sb * sb));
        ((a * wa + b * wb) / (wa + wb), (1.0 / (wa + wb)).sqrt())
    };
    let (force_n, force_sd_n) = if saturated {
        (fp.fz_n, plate_force_sd) // saturated taxels make the image's force a lower bound only
    } else {
        mean(img.force_n, img.force_sd_n, fp.fz_n, plate_force_sd)
    };
    let (x, cop_sd_mm) = mean(img.cop_mm[0], img.cop_sd_mm, fp.cop_mm[0], plate_cop_sd);
    let (y, _) = mean(img.cop_mm[1], img.cop_sd_mm, fp.cop_mm[1], plate_cop_sd);
    Some(Fused {
        force_n,
        force_sd_n,
        cop_mm: [x, y],
        cop_sd_mm,
    })
}
