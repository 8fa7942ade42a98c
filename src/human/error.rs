//! Typed errors of the human models.

use crate::biomech::BiomechError;
use crate::mech::multibody::{MultibodyError, TreeError};
use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum HumanError {
    #[error("cannot read {path}: {reason}")]
    Unreadable { path: String, reason: String },
    #[error("{what} = {value} is outside its valid range {range}")]
    OutOfRange { what: String, value: f64, range: String },
    #[error("{what}: {reason}")]
    Invalid { what: String, reason: String },
    #[error(transparent)]
    Biomech(#[from] BiomechError),
    #[error(transparent)]
    Multibody(#[from] MultibodyError),
    #[error(transparent)]
    Tree(#[from] TreeError),
}

pub type Result<T> = std::result::Result<T, HumanError>;

/// A value outside its valid range.
pub fn out_of_range(what: impl Into<String>, value: f64, range: impl Into<String>) -> HumanError {
    HumanError::OutOfRange { what: what.into(), value, range: range.into() }
}
