//! Parsing of exact numbers and vectors given on the command line.

use anyhow::{anyhow, Result};
use steinitz_exact::number::parse_rational;
use steinitz_exact::{Grid, Rational};

/// An exact rational from `"3"`, `"-1/2"` or `"0.25"`.
pub fn rational(s: &str) -> Result<Rational> {
    parse_rational(s).ok_or_else(|| anyhow!("\"{s}\" is not an exact number (use 3, -1/2 or 0.25)"))
}

/// An exact vector from `"x,y,z"`.
pub fn vector(s: &str) -> Result<[Rational; 3]> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(anyhow!("\"{s}\" is not a vector x,y,z"));
    }
    Ok([
        rational(parts[0])?,
        rational(parts[1])?,
        rational(parts[2])?,
    ])
}

/// Floats from `"a,b,c"` (exactly `n` of them).
pub fn floats(s: &str, n: usize) -> Result<Vec<f64>> {
    let v: Vec<f64> = s
        .split(',')
        .map(|x| {
            x.trim()
                .parse::<f64>()
                .map_err(|_| anyhow!("\"{x}\" is not a number"))
        })
        .collect::<Result<_>>()?;
    if v.len() != n || v.iter().any(|x| !x.is_finite()) {
        return Err(anyhow!(
            "\"{s}\": expected {n} finite numbers separated by commas"
        ));
    }
    Ok(v)
}

/// A snapping grid from its step (`--grid 0.001`).
pub fn grid(s: &str) -> Result<Grid> {
    Grid::new(rational(s)?).ok_or_else(|| anyhow!("the grid step must be positive"))
}
