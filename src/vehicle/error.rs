//! Errors of the vehicle-dynamics layer: each prints as one line.

use crate::model::ModelError;

/// Why a vehicle file could not be used or a manoeuvre could not be run.
#[derive(Debug, thiserror::Error)]
pub enum VehicleError {
    /// The data file could not be read, parsed or has a bad value (file, field, value).
    #[error(transparent)]
    File(#[from] ModelError),
    /// A run request is out of range (speed, passengers, step).
    #[error("{field} = {value}: {reason}")]
    Request {
        field: String,
        value: String,
        reason: String,
    },
    /// The calibration's optimiser failed.
    #[error("calibration: {0}")]
    Calibration(String),
    /// The integration produced a non-finite state.
    #[error("{manoeuvre} at {speed_m_s} m/s: the state became non-finite at t = {time_s} s")]
    Diverged {
        manoeuvre: String,
        speed_m_s: f64,
        time_s: f64,
    },
}

impl VehicleError {
    /// A [`VehicleError::Request`].
    pub fn request(
        field: impl Into<String>,
        value: impl std::fmt::Debug,
        reason: impl Into<String>,
    ) -> Self {
        VehicleError::Request {
            field: field.into(),
            value: format!("{value:?}"),
            reason: reason.into(),
        }
    }
}
