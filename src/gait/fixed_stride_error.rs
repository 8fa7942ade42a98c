//! Faults in a fixed-stride request (`--fix NAME=VALUE --solve PARAM`): each names what was
//! given and the valid choices.

use thiserror::Error;

/// A fixed-stride request that cannot run.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum FixedStrideError {
    /// A `--fix` that is not `NAME=VALUE`.
    #[error("--fix '{text}' is not NAME=VALUE (a state variable: {names})")]
    NotAssignment { text: String, names: String },
    /// A `--fix` of a variable the walker's state does not have.
    #[error("--fix: model '{model}' has no state variable '{name}'; its state variables are: {names}")]
    UnknownVariable { model: String, name: String, names: String },
    /// A `--fix` value that is not a number.
    #[error("--fix {name}: '{value}' is not a number")]
    NotNumber { name: String, value: String },
    /// A held value of zero or not finite.
    #[error(
        "--fix {name}={}: the held value must be finite and non-zero (a gait of zero stride does not walk)",
        crate::io::shortest(*.value)
    )]
    ZeroStride { name: String, value: f64 },
    /// A `--solve` parameter the walker does not have.
    #[error("--solve: model '{model}' has no parameter '{param}'; its parameters are: {valid}")]
    UnknownParameter { model: String, param: String, valid: String },
    /// A sweep of the very parameter the fixed stride solves for.
    #[error("--param {param} is the parameter solved for: sweep another one")]
    SweepOfSolved { param: String },
}
