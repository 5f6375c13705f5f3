//! The data of a pad reading: raw counts ([`TactileImage`]), pressures ([`PressureMap`]), the force plate's
//! reading ([`ForcePlate`]) and a pad's calibration ([`Calibration`]).

use crate::sensor::Sensor;
use serde::{Deserialize, Serialize};

/// A pressure per taxel, kPa, row-major (`kpa[row · cols + col]`).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PressureMap {
    /// The pad.
    pub sensor: Sensor,
    /// Pressures, kPa, row-major.
    pub kpa: Vec<f64>,
}

impl PressureMap {
    /// An all-zero map.
    pub fn zeros(sensor: Sensor) -> PressureMap {
        PressureMap {
            sensor,
            kpa: vec![0.0; sensor.len()],
        }
    }

    /// The pressure at taxel `(row, col)`.
    pub fn get(&self, row: usize, col: usize) -> f64 {
        self.kpa[row * self.sensor.cols + col]
    }

    /// The total force, N: Σ pressure × taxel area (kPa·mm² = 10⁻³ N).
    pub fn total_force_n(&self) -> f64 {
        self.kpa.iter().sum::<f64>() * self.sensor.taxel_area_mm2() * 1e-3
    }

    /// The centre of pressure from the taxel centres, mm, or `None` for a map without positive total.
    pub fn centre_of_pressure(&self) -> Option<[f64; 2]> {
        let (mut s, mut sx, mut sy) = (0.0, 0.0, 0.0);
        for r in 0..self.sensor.rows {
            for c in 0..self.sensor.cols {
                let p = self.get(r, c);
                let [x, y] = self.sensor.taxel_centre(r, c);
                s += p;
                sx += p * x;
                sy += p * y;
            }
        }
        (s > 0.0).then(|| [sx / s, sy / s])
    }
}

/// The reading of the 6-axis force plate under the pad: normal force and centre of pressure.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ForcePlate {
    /// Normal force, N.
    pub fz_n: f64,
    /// Centre of pressure in the pad frame, mm.
    pub cop_mm: [f64; 2],
}

/// A raw pad reading: counts per taxel, row-major, each at most `2^bits − 1`, and the force plate's reading when
/// the pad has one.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TactileImage {
    /// The pad.
    pub sensor: Sensor,
    /// Raw counts, row-major (`counts[row · cols + col]`).
    pub counts: Vec<u16>,
    /// The force plate's reading, if any.
    pub force_plate: Option<ForcePlate>,
}

impl TactileImage {
    /// The pressures the counts mean (`counts / (2^bits − 1) × full_scale_kpa`), uncalibrated.
    pub fn pressure(&self) -> PressureMap {
        let k = self.sensor.kpa_per_count();
        PressureMap {
            sensor: self.sensor,
            kpa: self.counts.iter().map(|&c| f64::from(c) * k).collect(),
        }
    }
}

/// What is known of a pad's fixed imperfections: a reading means `gain · pressure + offset`, and dead taxels
/// read nothing useful. Each map is row-major; an empty map means gain 1, offset 0 or no dead taxel.
#[derive(Clone, Debug, PartialEq, Default, Serialize, Deserialize)]
pub struct Calibration {
    /// Per-taxel gain (dimensionless), or empty.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub gain: Vec<f64>,
    /// Per-taxel offset, kPa, or empty.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub offset_kpa: Vec<f64>,
    /// Per-taxel dead flag, or empty.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub dead: Vec<bool>,
}

impl Calibration {
    /// The gain of taxel `i`.
    pub fn gain_at(&self, i: usize) -> f64 {
        self.gain.get(i).copied().unwrap_or(1.0)
    }

    /// The offset of taxel `i`, kPa.
    pub fn offset_at(&self, i: usize) -> f64 {
        self.offset_kpa.get(i).copied().unwrap_or(0.0)
    }

    /// Whether taxel `i` is dead.
    pub fn is_dead(&self, i: usize) -> bool {
        self.dead.get(i).copied().unwrap_or(false)
    }
}
