//! Vehicle dynamics of the three-wheeler's rollover manoeuvres (DESIGN.md
//! decision 10): a 6-DOF rigid body on three unilateral corners with
//! magic-formula tyres, the SIS speed controller, prescribed handlebar steer
//! for the SIS, J-turn and road edge recovery, wheel-lift events inside the
//! step, the entrance-speed search, the SIS linear range and the calibration
//! of three bounded parameters; after a lift, the body–road contacts (the
//! shield's lower edge as an outrigger, sills, floor, roof frame) and the
//! run's outcome; a lateral impact pulse on the body and a pothole in the road. Separate from the multibody engine: a small
//! ODE system with its own fixed-step integrator.

pub mod body;
pub mod body_contact;
pub mod calibrate;
pub mod controller;
pub mod data;
pub mod error;
pub mod impact;
pub mod map;
pub mod map_png;
pub mod motion_file;
pub mod outcome;
pub mod report;
pub mod road;
pub mod run;
pub mod scenario;
pub mod search;
pub mod shield_edge;
pub mod sis;
pub mod steer;
pub mod table;
pub mod tyre;

pub use data::{DynamicsFile, Tuning, Vehicle, Wheel};
pub use error::VehicleError;
pub use scenario::Scenario;
pub use steer::{Manoeuvre, SteerScale};
pub use table::Inputs;

/// The data file, relative to the data root.
pub const DYNAMICS_FILE: &str = "vehicle_geometry/three_wheeler/dynamics.toml";
/// The body–road contact file, relative to the data root.
pub const BODY_CONTACT_FILE: &str = "vehicle_geometry/three_wheeler/body_contact.toml";
