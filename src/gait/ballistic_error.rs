//! Faults in a ballistic-walking request: each names the value and its valid range, or what
//! the walker lacks.

use thiserror::Error;

/// A ballistic step or grid that cannot be posed.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum BallisticError {
    /// A step longer than the legs reach (or not positive).
    #[error(
        "step length {} m is outside (0, {}) m, the reach of legs of length {} m",
        crate::io::shortest(*.length), crate::io::shortest(2.0 * *.leg), crate::io::shortest(*.leg)
    )]
    Length { length: f64, leg: f64 },
    /// A step time that is not positive and finite.
    #[error("step time {} s must be positive", crate::io::shortest(*.time))]
    Time { time: f64 },
    /// A walker the kneed swing's geometry does not fit.
    #[error(
        "ballistic walking with a knee takes a kneed walker file with point feet, no torso and a knee that locks straight; '{model}' is not one: {reason}"
    )]
    NotKneed { model: String, reason: &'static str },
}
