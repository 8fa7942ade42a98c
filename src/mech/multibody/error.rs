//! What an algorithm on a tree can report instead of a result.

use thiserror::Error;

/// A multibody algorithm's failure.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum MultibodyError {
    /// A state or input has the wrong length for the model.
    #[error("{what} has {found} entries, the model needs {expected}")]
    SizeMismatch { what: &'static str, expected: usize, found: usize },
    /// A matrix that must be symmetric positive definite is not (a pivot is not > 0).
    #[error("{what} is not positive definite: pivot {pivot} of {size} is {value:e}")]
    NotPositiveDefinite { what: &'static str, pivot: usize, size: usize, value: f64 },
    /// More constraint rows than the workspace holds.
    #[error("{rows} constraint rows, the workspace holds {max}")]
    TooManyConstraints { rows: usize, max: usize },
    /// A constraint names a contact or a velocity the model does not have.
    #[error("{what} {index} does not exist (the model has {count})")]
    NoSuchConstraint { what: &'static str, index: usize, count: usize },
}

/// Check that `what` has `expected` entries.
pub(crate) fn check_len<T>(what: &'static str, x: &[T], expected: usize) -> Result<(), MultibodyError> {
    if x.len() == expected {
        Ok(())
    } else {
        Err(MultibodyError::SizeMismatch { what, expected, found: x.len() })
    }
}
