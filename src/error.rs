//! Typed errors of the library. Each variant carries the values that were wrong and, where
//! there is one, the valid range.

use thiserror::Error;

#[derive(Debug, Error, Clone, PartialEq)]
pub enum AmblerError {
    #[error("unknown model '{name}'; the built-in models are: {known}")]
    UnknownModel { name: String, known: String },
    #[error("model '{model}' has no parameter '{name}'; its parameters are: {valid}")]
    UnknownParameter { model: String, name: String, valid: String },
    #[error("'{text}' is not NAME=VALUE")]
    BadAssignment { text: String },
    #[error("parameter '{name}': '{value}' is not a number{hint}")]
    BadNumber { name: String, value: String, hint: String },
    #[error("parameter '{name}' = {} is outside its valid range {range}", crate::io::shortest(*.value))]
    OutOfRange { name: String, value: f64, range: String },
    #[error("parameter '{name}' is not an angle, so '{value}' cannot carry a unit suffix")]
    NotAnAngle { name: String, value: String },
    #[error("parameter '{name}' must be a whole number, got {}", crate::io::shortest(*.value))]
    NotAnInteger { name: String, value: f64 },
    #[error(
        "parameter '{name}' = {} is subnormal (nonzero but below {}, where floating point loses precision); use 0 or a value of at least that size",
        crate::io::shortest(*.value), crate::io::shortest(f64::MIN_POSITIVE)
    )]
    Subnormal { name: String, value: f64 },
    #[error("inconsistent parameters: {message}")]
    Inconsistent { message: String },
    #[error("model '{model}' has no state variable '{name}'; its state is: {valid}")]
    UnknownStateVariable { model: String, name: String, valid: String },
    #[error("the start state must give every state variable; missing: {missing}")]
    MissingStateVariables { missing: String },
    #[error("Newton's method did not converge after {iters} iterations (residual {residual:.3e})")]
    FixedPointNotConverged { iters: usize, residual: f64 },
    #[error("cannot compute the multipliers: {reason}")]
    EigenFailed { reason: String },
    #[error("the stride from the current guess failed: {reason}")]
    StrideFailed { reason: String },
    #[error(
        "the Riccati iteration did not converge after {iters} iterations (relative change {change:.3e}); is the gait stabilisable by this input?"
    )]
    RiccatiNotConverged { iters: usize, change: f64 },
    #[error("control input '{input}' has no effect on {what} (derivative {derivative:.3e})")]
    NoControlAuthority { input: String, what: String, derivative: f64 },
    #[error("footholds file, line {line}: '{text}' {reason}")]
    BadFoothold { line: usize, text: String, reason: String },
    #[error("terrain: {message}")]
    BadTerrain { message: String },
    #[error("contour grid, {axis}: {message}")]
    BadGrid { axis: String, message: String },
    #[error("cannot read the walker file '{path}': {reason}")]
    WalkerFileUnreadable { path: String, reason: String },
    #[error("{file}:{line}: field '{field}': {message}")]
    WalkerFile { file: String, line: usize, field: String, message: String },
}

pub type Result<T> = std::result::Result<T, AmblerError>;

/// An error in a walker file, with where it is.
pub fn walker_file_error(file: &str, line: usize, field: &str, message: impl Into<String>) -> AmblerError {
    AmblerError::WalkerFile { file: file.into(), line, field: field.into(), message: message.into() }
}
