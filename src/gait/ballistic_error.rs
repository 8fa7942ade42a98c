//! Faults in a ballistic-walking request: each names the value and its valid range, or what
//! the walker lacks.

use thiserror::Error;

/// A ballistic step or grid that cannot be posed.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum BallisticError {
    /// A step longer than the legs reach (or not positive).
    #[error(
        "step length {} m is outside (0, {}) m, the reach of legs of length {} m",
        crate::io::shortest(*.length), nanometres(2.0 * *.leg), nanometres(*.leg)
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

/// A length \[m\] to the nanometre, so that legs summed from segment fractions read as the
/// body's proportions (`1.802`, not `1.8019999999999998`).
fn nanometres(v: f64) -> String {
    crate::io::shortest((v * 1e9).round() / 1e9)
}
