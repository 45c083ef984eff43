//! Channel names of the form `NAME (UNIT)` and unit conversion to the units
//! the criteria use: acceleration in g (1 g = 9.80665 m/s², ISO 80000-3),
//! force in N, moment in N·m, length in m, angle in degrees, angular
//! velocity in rad/s.

use super::SignalError;

/// Standard gravity (m/s²), the g of HIC and clip values.
pub const STANDARD_GRAVITY: f64 = 9.80665;

/// The physical quantity a channel is expected to carry.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Quantity {
    /// Converted to g.
    Acceleration,
    /// Converted to N.
    Force,
    /// Converted to N·m.
    Moment,
    /// Converted to m.
    Length,
    /// Converted to degrees.
    Angle,
    /// Converted to rad/s.
    AngularVelocity,
}

impl Quantity {
    fn name(self) -> &'static str {
        match self {
            Quantity::Acceleration => "acceleration (g or m/s2)",
            Quantity::Force => "force (N or kN)",
            Quantity::Moment => "moment (Nm or kNm)",
            Quantity::Length => "length (m or mm)",
            Quantity::Angle => "angle (deg or rad)",
            Quantity::AngularVelocity => "angular velocity (rad/s or deg/s)",
        }
    }
}

/// Splits `head_ax (m/s2)` into `("head_ax", Some("m/s2"))`; a header without a
/// trailing parenthesised unit is returned whole with `None`.
pub fn split_header(header: &str) -> (&str, Option<&str>) {
    let h = header.trim();
    match (h.strip_suffix(')'), h.rfind('(')) {
        (Some(body), Some(open)) if open > 0 => {
            (h[..open].trim_end(), Some(body[open + 1..].trim()))
        }
        _ => (h, None),
    }
}

/// Factor that converts values in `unit` to the base unit of `quantity`.
/// `path` and `column` name the channel in the error.
pub fn scale(unit: &str, quantity: Quantity, path: &str, column: &str) -> Result<f64, SignalError> {
    let u: String = unit
        .chars()
        .filter(|c| !c.is_whitespace())
        .collect::<String>()
        .to_lowercase();
    let factor = match (quantity, u.as_str()) {
        (Quantity::Acceleration, "g") => Some(1.0),
        (Quantity::Acceleration, "m/s2" | "m/s^2" | "m/s²" | "ms-2" | "m*s-2" | "m/(s*s)") => {
            Some(1.0 / STANDARD_GRAVITY)
        }
        (Quantity::Force, "n") => Some(1.0),
        (Quantity::Force, "kn") => Some(1000.0),
        (Quantity::Moment, "nm" | "n.m" | "n*m" | "n·m") => Some(1.0),
        (Quantity::Moment, "knm" | "kn.m" | "kn*m" | "kn·m") => Some(1000.0),
        (Quantity::Length, "m") => Some(1.0),
        (Quantity::Length, "mm") => Some(1e-3),
        (Quantity::Angle, "deg" | "°" | "degree") => Some(1.0),
        (Quantity::Angle, "rad") => Some(180.0 / std::f64::consts::PI),
        (Quantity::AngularVelocity, "rad/s" | "1/s" | "s-1") => Some(1.0),
        (Quantity::AngularVelocity, "deg/s" | "°/s") => Some(std::f64::consts::PI / 180.0),
        _ => None,
    };
    factor.ok_or_else(|| SignalError::Unit {
        path: path.to_string(),
        column: column.to_string(),
        unit: unit.to_string(),
        quantity: quantity.name(),
    })
}

/// The unit of a column: the `(unit)` suffix of its header, else a name suffix
/// (`_g`, `_ms2`, `_n`, `_kn`, `_nm`), else `None` (caller's default).
pub fn infer_unit(header: &str) -> Option<String> {
    let (name, unit) = split_header(header);
    if let Some(u) = unit {
        return Some(u.to_string());
    }
    let lower = name.to_lowercase();
    let suffix = lower.rsplit_once('_').map(|(_, s)| s)?;
    match suffix {
        "g" | "n" | "kn" | "nm" | "knm" => Some(suffix.to_string()),
        "ms2" | "mps2" => Some("m/s2".to_string()),
        _ => None,
    }
}
