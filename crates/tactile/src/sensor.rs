//! The pad: its taxel grid and range ([`Sensor`]) and what makes its readings imperfect ([`NoiseModel`]).

use serde::{Deserialize, Serialize};

/// A tactile pad: a grid of square taxels and the range of its readings.
///
/// Pad frame: origin at a pad corner, x along columns, y along rows, z up, the pad surface at z = 0, millimetres.
/// Taxel (row r, col c) covers x ∈ [c·p, (c+1)·p), y ∈ [r·p, (r+1)·p) for pitch p. A reading of `counts` means the
/// pressure `counts / (2^bits − 1) × full_scale_kpa`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Sensor {
    /// Number of taxel rows (along y).
    pub rows: usize,
    /// Number of taxel columns (along x).
    pub cols: usize,
    /// Side of a taxel, mm.
    pub pitch_mm: f64,
    /// The pressure of the largest count, kPa.
    pub full_scale_kpa: f64,
    /// Bits per reading, 1 to 16.
    pub bits: u32,
}

/// Why a [`Sensor`] is not usable.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SensorError {
    /// No rows or no columns, or more taxels than a PNG can hold.
    #[error("the taxel grid must have 1 to 65 535 rows and columns, not {rows} × {cols}")]
    Grid {
        /// Rows asked for.
        rows: usize,
        /// Columns asked for.
        cols: usize,
    },
    /// The pitch is not a positive finite number.
    #[error("the pitch must be a positive number of mm, not {0}")]
    Pitch(f64),
    /// The full scale is not a positive finite number.
    #[error("the full scale must be a positive number of kPa, not {0}")]
    FullScale(f64),
    /// Bits outside 1 to 16.
    #[error("bits per reading must be 1 to 16, not {0}")]
    Bits(u32),
}

impl Sensor {
    /// A small pad with the 10 × 16 sites of the LORD LTS-200 array of the 1980s: 1.8 mm pitch (18 × 28.8 mm),
    /// 8-bit readings, full scale 200 kPa (chosen values, typical of such pads).
    pub const LORD_LIKE: Sensor = Sensor {
        rows: 10,
        cols: 16,
        pitch_mm: 1.8,
        full_scale_kpa: 200.0,
        bits: 8,
    };

    /// A large-field pad: 64 × 64 taxels at 2 mm (128 × 128 mm), 12-bit readings, full scale 50 kPa (a 1 kg
    /// object on 10 cm² presses about 10 kPa).
    pub const LARGE_FIELD: Sensor = Sensor {
        rows: 64,
        cols: 64,
        pitch_mm: 2.0,
        full_scale_kpa: 50.0,
        bits: 12,
    };

    /// The preset of that name (`lord` or `large`), for command lines.
    pub fn preset(name: &str) -> Option<Sensor> {
        match name {
            "lord" => Some(Sensor::LORD_LIKE),
            "large" => Some(Sensor::LARGE_FIELD),
            _ => None,
        }
    }

    /// Checks the grid, pitch, full scale and bits.
    pub fn validate(&self) -> Result<(), SensorError> {
        if self.rows == 0 || self.cols == 0 || self.rows > 65_535 || self.cols > 65_535 {
            return Err(SensorError::Grid {
                rows: self.rows,
                cols: self.cols,
            });
        }
        if !(self.pitch_mm.is_finite() && self.pitch_mm > 0.0) {
            return Err(SensorError::Pitch(self.pitch_mm));
        }
        if !(self.full_scale_kpa.is_finite() && self.full_scale_kpa > 0.0) {
            return Err(SensorError::FullScale(self.full_scale_kpa));
        }
        if !(1..=16).contains(&self.bits) {
            return Err(SensorError::Bits(self.bits));
        }
        Ok(())
    }

    /// The largest count, `2^bits − 1` (bits taken in 1 to 16, so an unchecked sensor cannot overflow).
    pub fn max_count(&self) -> u16 {
        ((1u32 << self.bits.clamp(1, 16)) - 1) as u16
    }

    /// The pressure of one count, kPa.
    pub fn kpa_per_count(&self) -> f64 {
        self.full_scale_kpa / f64::from(self.max_count())
    }

    /// The area of one taxel, mm².
    pub fn taxel_area_mm2(&self) -> f64 {
        self.pitch_mm * self.pitch_mm
    }

    /// Number of taxels.
    pub fn len(&self) -> usize {
        self.rows * self.cols
    }

    /// Whether the grid has no taxel (never for a valid sensor).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The centre of taxel `(row, col)` in the pad frame, mm.
    pub fn taxel_centre(&self, row: usize, col: usize) -> [f64; 2] {
        [
            (col as f64 + 0.5) * self.pitch_mm,
            (row as f64 + 0.5) * self.pitch_mm,
        ]
    }

    /// The taxel holding the pad point `p`, if it is on the pad.
    pub fn taxel_at(&self, p: [f64; 2]) -> Option<(usize, usize)> {
        let c = (p[0] / self.pitch_mm).floor();
        let r = (p[1] / self.pitch_mm).floor();
        (c >= 0.0 && r >= 0.0 && (c as usize) < self.cols && (r as usize) < self.rows)
            .then_some((r as usize, c as usize))
    }

    /// Width (x) and height (y) of the pad, mm.
    pub fn size_mm(&self) -> [f64; 2] {
        [
            self.cols as f64 * self.pitch_mm,
            self.rows as f64 * self.pitch_mm,
        ]
    }
}

/// The force plate under the pad: its Fz and centre of pressure carry their own noise.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ForcePlateNoise {
    /// Standard deviation of Fz relative to the true force.
    pub fz_relative: f64,
    /// Standard deviation of Fz added on top, N.
    pub fz_n: f64,
    /// Standard deviation of each coordinate of the centre of pressure, mm.
    pub cop_mm: f64,
}

/// What makes a pad's readings differ from the ideal area-weighted pressure, applied in this order: blur, gain and
/// offset (baseline included), read noise, quantization with saturation, dead taxels. Offsets, read noise and the force plate's noise
/// are standard deviations; `gain` is the standard deviation of the per-taxel gain around 1.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NoiseModel {
    /// Gaussian blur of the pressure by the pad's cover, σ in taxels (0: none).
    pub blur_taxels: f64,
    /// Per-taxel gain: standard deviation around 1.
    pub gain: f64,
    /// The zero-load reading of every taxel as a fraction of full scale, so that negative noise still reads.
    pub baseline: f64,
    /// Per-taxel offset around the baseline: standard deviation as a fraction of full scale.
    pub offset: f64,
    /// Read noise of every reading: standard deviation as a fraction of full scale.
    pub read: f64,
    /// Fraction of taxels that always read 0.
    pub dead: f64,
    /// The force plate and its noise, if the pad has one.
    pub force_plate: Option<ForcePlateNoise>,
}

impl NoiseModel {
    /// An ideal pad (only quantization and saturation remain) with an ideal force plate.
    pub const NONE: NoiseModel = NoiseModel {
        blur_taxels: 0.0,
        gain: 0.0,
        baseline: 0.0,
        offset: 0.0,
        read: 0.0,
        dead: 0.0,
        force_plate: Some(ForcePlateNoise {
            fz_relative: 0.0,
            fz_n: 0.0,
            cop_mm: 0.0,
        }),
    };

    /// A good laboratory pad.
    pub const LOW: NoiseModel = NoiseModel {
        blur_taxels: 0.3,
        gain: 0.01,
        baseline: 0.002,
        offset: 0.001,
        read: 0.0005,
        dead: 0.0,
        force_plate: Some(ForcePlateNoise {
            fz_relative: 0.005,
            fz_n: 0.01,
            cop_mm: 0.1,
        }),
    };

    /// A typical pad in use.
    pub const REALISTIC: NoiseModel = NoiseModel {
        blur_taxels: 0.5,
        gain: 0.05,
        baseline: 0.005,
        offset: 0.003,
        read: 0.002,
        dead: 0.005,
        force_plate: Some(ForcePlateNoise {
            fz_relative: 0.01,
            fz_n: 0.02,
            cop_mm: 0.5,
        }),
    };

    /// A worn or cheap pad.
    pub const HIGH: NoiseModel = NoiseModel {
        blur_taxels: 0.8,
        gain: 0.1,
        baseline: 0.02,
        offset: 0.01,
        read: 0.005,
        dead: 0.02,
        force_plate: Some(ForcePlateNoise {
            fz_relative: 0.03,
            fz_n: 0.05,
            cop_mm: 1.5,
        }),
    };

    /// The preset of that name: `none`, `low`, `realistic` or `high`.
    pub fn preset(name: &str) -> Option<NoiseModel> {
        match name {
            "none" => Some(NoiseModel::NONE),
            "low" => Some(NoiseModel::LOW),
            "realistic" => Some(NoiseModel::REALISTIC),
            "high" => Some(NoiseModel::HIGH),
            _ => None,
        }
    }

    /// The same model without a force plate.
    pub fn without_force_plate(self) -> NoiseModel {
        NoiseModel {
            force_plate: None,
            ..self
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn presets_are_valid_and_taxels_follow_the_frame() {
        for s in [Sensor::LORD_LIKE, Sensor::LARGE_FIELD] {
            s.validate().unwrap();
        }
        let s = Sensor::LARGE_FIELD;
        assert_eq!(s.max_count(), 4095);
        assert!((s.kpa_per_count() - 50.0 / 4095.0).abs() < 1e-15);
        assert_eq!(s.taxel_at([3.9, 0.1]), Some((0, 1)));
        assert_eq!(s.taxel_at([4.0, 2.0]), Some((1, 2)));
        assert_eq!(s.taxel_at([128.0, 1.0]), None);
        assert_eq!(s.taxel_centre(1, 2), [5.0, 3.0]);
        assert!(Sensor { bits: 17, ..s }.validate().is_err());
        assert!(Sensor {
            pitch_mm: f64::NAN,
            ..s
        }
        .validate()
        .is_err());
        for n in ["none", "low", "realistic", "high"] {
            assert!(NoiseModel::preset(n).is_some());
        }
    }
}
