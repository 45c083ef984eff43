//! Errors of the input layer: each names the file, the field and the value.

use std::path::PathBuf;

/// A problem with an input file, printable as one line.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// The file could not be read.
    #[error("{file}: cannot read: {reason}")]
    Io { file: PathBuf, reason: String },
    /// The file is not valid TOML or does not match the schema.
    #[error("{file}: {reason}")]
    Parse { file: PathBuf, reason: String },
    /// A value is out of range or inconsistent.
    #[error("{file}: {field} = {value}: {reason}")]
    Invalid {
        file: PathBuf,
        field: String,
        value: String,
        reason: String,
    },
    /// A recorded vehicle motion that cannot drive the case.
    #[error(transparent)]
    Motion(#[from] crate::motion::cab::MotionError),
}

impl ModelError {
    /// Builds an [`ModelError::Invalid`] from anything printable.
    pub fn invalid(
        file: &std::path::Path,
        field: impl Into<String>,
        value: impl std::fmt::Debug,
        reason: impl Into<String>,
    ) -> Self {
        ModelError::Invalid {
            file: file.to_path_buf(),
            field: field.into(),
            value: format!("{value:?}"),
            reason: reason.into(),
        }
    }
}
