//! Typed errors of the human models.

use crate::biomech::BiomechError;
use crate::human::seven_link::SevenLinkError;
use crate::mech::multibody::{MultibodyError, TreeError};
use crate::num::NumError;
use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum HumanError {
    #[error("cannot read {path}: {reason}")]
    Unreadable { path: String, reason: String },
    #[error("{what} = {value} is outside its valid range {range}")]
    OutOfRange { what: String, value: f64, range: String },
    #[error("{what}: {reason}")]
    Invalid { what: String, reason: String },
    /// An option of a run with a bad value; the message names the option as the command line
    /// spells it (`--kp`), the value and what is valid.
    #[error("{message}")]
    BadOption { option: &'static str, message: String },
    /// A run of a model that failed (`what` says which) with the integrator's error.
    #[error("{what}: {error}")]
    Run { what: String, error: NumError },
    #[error(transparent)]
    SevenLink(#[from] SevenLinkError),
    #[error(transparent)]
    Biomech(#[from] BiomechError),
    #[error(transparent)]
    Multibody(#[from] MultibodyError),
    #[error(transparent)]
    Tree(#[from] TreeError),
}

pub type Result<T> = std::result::Result<T, HumanError>;

/// An option with a bad value, as [`HumanError::BadOption`].
pub fn bad_option(option: &'static str, message: impl Into<String>) -> HumanError {
    HumanError::BadOption { option, message: message.into() }
}

/// A value outside its valid range.
pub fn out_of_range(what: impl Into<String>, value: f64, range: impl Into<String>) -> HumanError {
    HumanError::OutOfRange { what: what.into(), value, range: range.into() }
}
