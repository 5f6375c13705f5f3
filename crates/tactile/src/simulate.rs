//! The simulator: the ideal area-weighted pressure image of a contact, then the pad's imperfections.

use crate::contact::{Contact, ContactError, Foundation, PressureLaw};
use crate::geometry::{
    add_loop_moments, add_point_moments, add_segment_moments, clip_loop, clip_segment, signed_area,
};
use crate::geometry::{HalfPlane, Moments};
use crate::image::{Calibration, ForcePlate, PressureMap, TactileImage};
use crate::rng::Rng;
use crate::sensor::{NoiseModel, Sensor, SensorError};

/// Why a simulation could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SimulateError {
    /// The sensor is not usable.
    #[error("bad sensor: {0}")]
    Sensor(#[from] SensorError),
    /// The contact has no pressure law.
    #[error("bad contact: {0}")]
    Contact(#[from] ContactError),
    /// A noise parameter is negative or not finite.
    #[error("the noise model's {0} must be a non-negative number")]
    Noise(&'static str),
}

/// The exact integrals of the pressure over each taxel: `[∫p, ∫x·p, ∫y·p]` over (taxel square ∩ contact), in
/// kPa·mm², kPa·mm³, kPa·mm³, row-major.
#[derive(Clone, Debug, PartialEq)]
pub struct TaxelIntegrals {
    /// The pad.
    pub sensor: Sensor,
    /// The law that was integrated.
    pub law: PressureLaw,
    /// Per taxel `[∫p, ∫x·p, ∫y·p]`.
    pub integrals: Vec<[f64; 3]>,
}

impl TaxelIntegrals {
    /// The area-weighted pressure of each taxel: its `∫p` over the taxel area.
    pub fn pressure(&self) -> PressureMap {
        let a = self.sensor.taxel_area_mm2();
        PressureMap {
            sensor: self.sensor,
            kpa: self.integrals.iter().map(|m| m[0] / a).collect(),
        }
    }
}

/// Integrates the contact's pressure law over every taxel in closed form.
///
/// Each polygon loop is first clipped to the half-plane where the law is positive, then to each row strip and
/// within it to each taxel square (see [`crate::geometry`]); the affine pressure is integrated over each piece from
/// the piece's moments. Edge contacts are clipped the same way and integrated as strips of the foundation's line
/// width; a vertex contact adds its patch to the taxel holding it. Taxels are half-open, so a segment lying on a
/// taxel boundary counts once, and parts off the pad are not read.
pub fn integrate(
    sensor: &Sensor,
    contact: &Contact,
    foundation: &Foundation,
) -> Result<TaxelIntegrals, SimulateError> {
    sensor.validate()?;
    let law = PressureLaw::solve(contact, foundation)?;
    Ok(integrate_law(sensor, contact, foundation, law))
}

/// [`integrate`] with a law already solved.
pub(crate) fn integrate_law(
    sensor: &Sensor,
    contact: &Contact,
    foundation: &Foundation,
    law: PressureLaw,
) -> TaxelIntegrals {
    let mut acc = vec![[0.0; 3]; sensor.len()];
    let p = sensor.pitch_mm;
    let support = law.support();
    let add = |acc: &mut Vec<[f64; 3]>, r: usize, c: usize, m: &Moments| {
        let t = &mut acc[r * sensor.cols + c];
        t[0] += law.alpha * m[0] + law.beta * m[1] + law.gamma * m[2];
        t[1] += law.alpha * m[1] + law.beta * m[3] + law.gamma * m[4];
        t[2] += law.alpha * m[2] + law.beta * m[4] + law.gamma * m[5];
    };
    integrate_polygons(sensor, contact, support, &mut |r, c, m| {
        add(&mut acc, r, c, m);
    });
    for &s in &contact.segments {
        let Some(s) = clip_segment(s, support) else {
            continue;
        };
        let Some((rows, cols)) = taxel_range(sensor, &s) else {
            continue;
        };
        for r in rows {
            for c in cols.clone() {
                let bx = [
                    c as f64 * p,
                    (c + 1) as f64 * p,
                    r as f64 * p,
                    (r + 1) as f64 * p,
                ];
                if let Some(piece) = segment_in_taxel(s, bx) {
                    let mut m = [0.0; 6];
                    add_segment_moments(piece, foundation.line_width_mm, &mut m);
                    add(&mut acc, r, c, &m);
                }
            }
        }
    }
    for &q in &contact.points {
        if support.value(q) > 0.0 {
            if let Some((r, c)) = sensor.taxel_at(q) {
                let mut m = [0.0; 6];
                add_point_moments(q, foundation.point_area_mm2, &mut m);
                add(&mut acc, r, c, &m);
            }
        }
    }
    TaxelIntegrals {
        sensor: *sensor,
        law,
        integrals: acc,
    }
}

/// Hands the moments of each piece (polygon loop ∩ support ∩ taxel) to `add` with the piece's taxel.
fn integrate_polygons(
    sensor: &Sensor,
    contact: &Contact,
    support: HalfPlane,
    add: &mut dyn FnMut(usize, usize, &Moments),
) {
    let p = sensor.pitch_mm;
    let (mut active, mut strip, mut piece, mut tmp) =
        (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for poly in &contact.polygons {
        for (li, lp) in poly.iter().enumerate() {
            clip_loop(lp, support, &mut active);
            if (li == 0) != (signed_area(&active) > 0.0) {
                active.reverse();
            }
            let Some((rows, _)) = taxel_range(sensor, &active) else {
                continue;
            };
            for r in rows {
                let (y0, y1) = (r as f64 * p, (r + 1) as f64 * p);
                clip_loop(
                    &active,
                    HalfPlane {
                        a: -y0,
                        b: 0.0,
                        c: 1.0,
                    },
                    &mut tmp,
                );
                clip_loop(
                    &tmp,
                    HalfPlane {
                        a: y1,
                        b: 0.0,
                        c: -1.0,
                    },
                    &mut strip,
                );
                let Some((_, cols)) = taxel_range(sensor, &strip) else {
                    continue;
                };
                for c in cols {
                    let (x0, x1) = (c as f64 * p, (c + 1) as f64 * p);
                    clip_loop(
                        &strip,
                        HalfPlane {
                            a: -x0,
                            b: 1.0,
                            c: 0.0,
                        },
                        &mut tmp,
                    );
                    clip_loop(
                        &tmp,
                        HalfPlane {
                            a: x1,
                            b: -1.0,
                            c: 0.0,
                        },
                        &mut piece,
                    );
                    let mut m = [0.0; 6];
                    add_loop_moments(&piece, &mut m);
                    if m[0] != 0.0 {
                        add(r, c, &m);
                    }
                }
            }
        }
    }
}

/// The rows and columns of the taxels the bounding box of `pts` meets, clamped to the pad; `None` when it misses.
fn taxel_range(
    sensor: &Sensor,
    pts: &[[f64; 2]],
) -> Option<(std::ops::Range<usize>, std::ops::Range<usize>)> {
    if pts.is_empty() {
        return None;
    }
    let (mut x0, mut x1, mut y0, mut y1) = (
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
    );
    for q in pts {
        x0 = x0.min(q[0]);
        x1 = x1.max(q[0]);
        y0 = y0.min(q[1]);
        y1 = y1.max(q[1]);
    }
    let span = |lo: f64, hi: f64, n: usize| {
        let a = (lo / sensor.pitch_mm).floor().max(0.0);
        let b = ((hi / sensor.pitch_mm).floor() + 1.0).min(n as f64);
        (a < b).then_some(a as usize..b as usize)
    };
    Some((span(y0, y1, sensor.rows)?, span(x0, x1, sensor.cols)?))
}

/// The part of segment `s` in the half-open box `[x0, x1) × [y0, y1)` (a piece lying on the far sides is left to
/// the next taxel).
fn segment_in_taxel(s: [[f64; 2]; 2], bx: [f64; 4]) -> Option<[[f64; 2]; 2]> {
    let [x0, x1, y0, y1] = bx;
    if (s[0][0] == x1 && s[1][0] == x1) || (s[0][1] == y1 && s[1][1] == y1) {
        return None;
    }
    let mut s = s;
    for h in [
        HalfPlane {
            a: -x0,
            b: 1.0,
            c: 0.0,
        },
        HalfPlane {
            a: x1,
            b: -1.0,
            c: 0.0,
        },
        HalfPlane {
            a: -y0,
            b: 0.0,
            c: 1.0,
        },
        HalfPlane {
            a: y1,
            b: 0.0,
            c: -1.0,
        },
    ] {
        s = clip_segment(s, h)?;
    }
    (s[0] != s[1]).then_some(s)
}

/// How to simulate: the pad's imperfections, the foundation and the seed of every random draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SimulationOptions {
    /// The imperfections.
    pub noise: NoiseModel,
    /// How edges and vertices press.
    pub foundation: Foundation,
    /// The seed: the same seed (and inputs) gives the same image.
    pub seed: u64,
}

impl Default for SimulationOptions {
    /// No noise, the default foundation, seed 0.
    fn default() -> SimulationOptions {
        SimulationOptions {
            noise: NoiseModel::NONE,
            foundation: Foundation::default(),
            seed: 0,
        }
    }
}

/// A simulated reading with what produced it.
#[derive(Clone, Debug, PartialEq)]
pub struct Simulation {
    /// The pressure law.
    pub law: PressureLaw,
    /// The ideal area-weighted pressure, before any imperfection.
    pub ideal: PressureMap,
    /// The raw reading.
    pub image: TactileImage,
    /// The pad's true gain, offset and dead taxels in this simulation (what a perfect calibration would find).
    pub calibration: Calibration,
}

/// Streams of the random draws, one per purpose.
mod stream {
    pub const GAIN: u64 = 1;
    pub const OFFSET: u64 = 2;
    pub const DEAD: u64 = 3;
    pub const READ: u64 = 4;
    pub const FORCE_PLATE: u64 = 5;
}

/// Simulates the reading of `contact` on the pad.
///
/// The ideal area-weighted pressure ([`integrate`]) is blurred (Gaussian, zero beyond the pad), then each taxel
/// reads `gain · p + offset + read noise`, the offset being the baseline plus a per-taxel part (gain `~ N(1, σ_g)`, offset `~ N(0, σ_o·F)`, read noise `~ N(0, σ_r·F)`,
/// F the full scale), rounded to counts and clamped to `[0, 2^bits − 1]` (saturation); dead taxels read 0. The
/// force plate, when the model has one, reads the weight and the centre of pressure with its own noise.
pub fn simulate(
    sensor: &Sensor,
    contact: &Contact,
    options: &SimulationOptions,
) -> Result<Simulation, SimulateError> {
    let n = &options.noise;
    for (v, name) in [
        (n.blur_taxels, "blur"),
        (n.gain, "gain"),
        (n.baseline, "baseline"),
        (n.offset, "offset"),
        (n.read, "read noise"),
        (n.dead, "dead fraction"),
        (
            n.force_plate.map_or(0.0, |f| f.fz_relative),
            "force plate's relative Fz noise",
        ),
        (
            n.force_plate.map_or(0.0, |f| f.fz_n),
            "force plate's Fz noise",
        ),
        (
            n.force_plate.map_or(0.0, |f| f.cop_mm),
            "force plate's centre of pressure noise",
        ),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(SimulateError::Noise(name));
        }
    }
    let integrals = integrate(sensor, contact, &options.foundation)?;
    let ideal = integrals.pressure();
    let blurred = blur(&ideal, n.blur_taxels);
    let fs = sensor.full_scale_kpa;
    let count = sensor.len();
    let seed = options.seed;
    let mut gains = Rng::stream(seed, stream::GAIN);
    let mut offsets = Rng::stream(seed, stream::OFFSET);
    let mut deads = Rng::stream(seed, stream::DEAD);
    let mut reads = Rng::stream(seed, stream::READ);
    let calibration = Calibration {
        gain: (0..count)
            .map(|_| (1.0 + n.gain * gains.normal()).max(0.0))
            .collect(),
        offset_kpa: (0..count)
            .map(|_| (n.baseline + n.offset * offsets.normal()) * fs)
            .collect(),
        dead: (0..count).map(|_| deads.unit() < n.dead).collect(),
    };
    let per_count = sensor.kpa_per_count();
    let max = f64::from(sensor.max_count());
    let counts = (0..count)
        .map(|i| {
            let noise = n.read * fs * reads.normal();
            if calibration.dead[i] {
                return 0;
            }
            let v = calibration.gain[i] * blurred.kpa[i] + calibration.offset_kpa[i] + noise;
            (v / per_count).round().clamp(0.0, max) as u16
        })
        .collect();
    let force_plate = n.force_plate.map(|fp| {
        let mut r = Rng::stream(seed, stream::FORCE_PLATE);
        let fz = contact.weight_n * (1.0 + fp.fz_relative * r.normal()) + fp.fz_n * r.normal();
        let c = contact.centre_of_pressure;
        ForcePlate {
            fz_n: fz,
            cop_mm: [c[0] + fp.cop_mm * r.normal(), c[1] + fp.cop_mm * r.normal()],
        }
    });
    Ok(Simulation {
        law: integrals.law,
        ideal,
        image: TactileImage {
            sensor: *sensor,
            counts,
            force_plate,
        },
        calibration,
    })
}

/// The map blurred by a Gaussian of σ = `sigma` taxels (separable, truncated at 3σ, nothing beyond the pad).
pub fn blur(map: &PressureMap, sigma: f64) -> PressureMap {
    if sigma <= 0.0 {
        return map.clone();
    }
    let reach = (3.0 * sigma).ceil() as isize;
    let mut kernel: Vec<f64> = (-reach..=reach)
        .map(|d| (-(d * d) as f64 / (2.0 * sigma * sigma)).exp())
        .collect();
    let total: f64 = kernel.iter().sum();
    kernel.iter_mut().for_each(|k| *k /= total);
    let (rows, cols) = (map.sensor.rows as isize, map.sensor.cols as isize);
    let mut tmp = vec![0.0; map.kpa.len()];
    for r in 0..rows {
        for c in 0..cols {
            let mut s = 0.0;
            for (k, d) in kernel.iter().zip(-reach..=reach) {
                let cc = c + d;
                if (0..cols).contains(&cc) {
                    s += k * map.kpa[(r * cols + cc) as usize];
                }
            }
            tmp[(r * cols + c) as usize] = s;
        }
    }
    let mut out = vec![0.0; map.kpa.len()];
    for r in 0..rows {
        for c in 0..cols {
            let mut s = 0.0;
            for (k, d) in kernel.iter().zip(-reach..=reach) {
                let rr = r + d;
                if (0..rows).contains(&rr) {
                    s += k * tmp[(rr * cols + c) as usize];
                }
            }
            out[(r * cols + c) as usize] = s;
        }
    }
    PressureMap {
        sensor: map.sensor,
        kpa: out,
    }
}
