//! Exact mass properties: volume, mass, centroid and the inertia tensor.
//!
//! Model units are millimetres and the density is in g/cm³, so the mass is
//! `volume · density / 1000` grams and the inertia tensor is in g·mm².

use steinitz_exact::construct::moments::polygon_second_moments;
use steinitz_exact::Rational;
use steinitz_solid::measure::measures;
use steinitz_solid::Solid;

/// The exact mass properties of a solid of uniform density.
#[derive(Clone, Debug, PartialEq)]
pub struct MassProperties {
    /// Enclosed volume in mm³ (cavities subtract).
    pub volume: Rational,
    /// Mass in grams.
    pub mass: Rational,
    /// Centre of mass in model coordinates (mm).
    pub centroid: [Rational; 3],
    /// The inertia tensor about the centroid in g·mm²:
    /// `I = ρ ∫ (|r|² δ − r rᵀ) dV` with `r` measured from the centroid.
    pub inertia: [[Rational; 3]; 3],
    /// Exact axis-aligned bounding box, minimum corner.
    pub bbox_min: [Rational; 3],
    /// Exact axis-aligned bounding box, maximum corner.
    pub bbox_max: [Rational; 3],
}

/// The mass properties of `solid` at `density` g/cm³; `None` when its
/// volume is not positive (no centroid).
pub fn mass_properties(solid: &Solid, density: &Rational) -> Option<MassProperties> {
    let m = measures(solid);
    let centroid = m.centroid?;
    if m.volume <= Rational::ZERO {
        return None;
    }
    let loops = solid
        .faces()
        .iter()
        .flat_map(|f| f.loops.iter().map(Vec::as_slice));
    let s120 = polygon_second_moments(solid.vertices(), loops);
    let per_mm3 = density / Rational::from(1000);
    // central second moments: ∫ r_i r_j = ∫ x_i x_j − V c_i c_j
    let central: [[Rational; 3]; 3] = [0, 1, 2].map(|i| {
        [0, 1, 2]
            .map(|j| &s120[i][j] / Rational::from(120) - &m.volume * &centroid[i] * &centroid[j])
    });
    let trace = &central[0][0] + &central[1][1] + &central[2][2];
    let inertia = [0, 1, 2].map(|i| {
        [0, 1, 2].map(|j| {
            let diag = if i == j {
                trace.clone()
            } else {
                Rational::ZERO
            };
            &per_mm3 * (diag - &central[i][j])
        })
    });
    Some(MassProperties {
        mass: &m.volume * &per_mm3,
        volume: m.volume,
        centroid,
        inertia,
        bbox_min: m.bbox_min,
        bbox_max: m.bbox_max,
    })
}
