//! Input files: serde types of case, dummy and vehicle files, reading with
//! includes and overrides, and validation.
//!
//! Everything here is plain data as the user wrote it (SI units: m, kg, s, N,
//! rad). Names are resolved into typed indices later, by [`crate::assemble`].

mod error;
mod load;
mod prefix;
mod schema;
mod types;
mod validate;

pub use error::ModelError;
pub use load::{load_case, read_toml};
pub use schema::case_schema;
pub use types::*;
pub use validate::MAX_LENGTH;
